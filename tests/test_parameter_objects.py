"""The parameter dataclasses check each field as its type says (``_validation.CheckedFields``).

A field typed ``Positive``, ``NonNegative``, ``Real``, ``Count``, ``NonNegativeInt``,
``Text`` (or ``... OrNone``) is checked on construction and by
``dataclasses.replace``. Every such class of the library is found by walking the
subclasses of ``CheckedFields``; each needs a good instance in ``GOOD`` below, so a
new parameter class cannot escape these tests. The bad values are what the kind
means (a count is an integer >= 1, ...), not what the code happens to do.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
import pkgutil

import numpy as np
import pytest

import armposture
from armposture._validation import CheckedFields, declared_kinds
from armposture.exceptions import InputError

_SKIP = (".cli", ".viz", ".report", ".studies", "__main__")
for _module in pkgutil.walk_packages(armposture.__path__, "armposture."):
    if not any(part in _module.name for part in _SKIP):
        importlib.import_module(_module.name)


def _subclasses(cls: type) -> set[type]:
    out: set[type] = set()
    for sub in cls.__subclasses__():
        out |= {sub} | _subclasses(sub)
    return out


PARAMETER_CLASSES = sorted((c for c in _subclasses(CheckedFields) if dataclasses.is_dataclass(c)),
                           key=lambda c: f"{c.__module__}.{c.__qualname__}")


def _good(cls: type):
    """A valid instance of each parameter class."""
    from armposture.criteria.config import load_criterion_one, load_criterion_two

    name = cls.__name__
    if name == "CriterionOneConfig":
        return load_criterion_one()
    if name == "CriterionTwoConfig":
        return load_criterion_two()
    if name == "FigureRequest":
        return cls(0.0, 0.3, 0.0, 0.08, [0.1, 0.35, -0.15])
    if name == "TrialSpec":
        return cls(0, 1, 3, 7)
    if name == "SimulatedSubject":
        return cls("s1", (0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    if name == "Condition":
        return cls("FC", False, 200.0)
    if name in ("AcromionOffset", "EpicondyleOffset"):
        return cls("RSHO")
    required = [f for f in dataclasses.fields(cls)
                if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if [f.name for f in required] == ["name"]:
        return cls("s1")
    if not required:
        return cls()
    raise AssertionError(f"add a good instance of {cls.__qualname__} to _good()")


NAN = float("nan")
BAD = {
    "positive": [0.0, -1.0, "1.0", NAN, math.inf, True, 1j, None],
    "non-negative": [-0.5, "0", NAN, True, None],
    "real": [NAN, -math.inf, "x", 1j, True, None],
    "count": [0, -2, 1.5, "3", True, None],
    "index": [-1, 0.5, "0", None],
    "text": [3, 2.5, None, b"bytes"],
}


def _cases():
    for cls in PARAMETER_CLASSES:
        for field, kind in declared_kinds(cls).items():
            yield pytest.param(cls, field, kind, id=f"{cls.__qualname__}.{field}")


def test_every_parameter_class_is_found_and_has_checked_fields():
    names = {c.__qualname__ for c in PARAMETER_CLASSES}
    # the parameter classes of the algorithm packages that hold numbers a user types
    for expected in ("ClockGame", "SimulatedSubject", "Condition", "HumanImpedance",
                     "InMotion3Geometry", "PSAxisParameters", "DistalLoad", "WorkspaceGeometry",
                     "TrialSpec", "SubjectModel", "IndependentSubject", "CriterionOneConfig",
                     "CriterionTwoConfig", "FigureRequest", "EpicondyleOffset", "AcromionOffset"):
        assert expected in names
        cls = next(c for c in PARAMETER_CLASSES if c.__qualname__ == expected)
        assert declared_kinds(cls), expected


#: What the fields are, from their meaning: lengths, rates, durations and cut-offs
#: are > 0, counts >= 1, indices >= 0, SDs and stiffnesses >= 0.
SPEC = {
    "ClockGame": {"n_targets": "count", "movement_time": "positive", "dwell": "non-negative",
                  "rate": "positive"},
    "InMotion3Geometry": dict.fromkeys("abcdl", "positive"),
    "HumanImpedance": {"stiffness": "non-negative", "damping": "non-negative"},
    "WorkspaceGeometry": {"radius": "positive", "spacing": "positive", "grid_size": "count",
                          "fingertip_offset": "positive"},
    "TrialSpec": {"session": "index", "repeat": "index", "start": "count", "end": "count"},
    "SubjectModel": {"height": "positive", "body_mass": "positive", "rate": "positive",
                     "marker_noise": "non-negative", "trial_sd": "non-negative",
                     "upper_arm_length": "positive or None"},
    "IndependentSubject": {"height": "positive", "trial_sd_deg": "non-negative"},
    "CriterionTwoConfig": {"cutoff_hz": "positive", "order": "count", "resolution": "positive"},
    "CriterionOneConfig": {"resolution": "positive"},
    "EpicondyleOffset": {"half_width": "positive"},
    "AcromionOffset": {"fraction": "positive"},
    "SimulatedSubject": {"noise_bandwidth": "positive", "thickness_deg": "non-negative"},
}


@pytest.mark.parametrize("name", sorted(SPEC))
def test_the_fields_are_checked_as_their_meaning_says(name):
    cls = next(c for c in PARAMETER_CLASSES if c.__qualname__ == name)
    kinds = declared_kinds(cls)
    for field, kind in SPEC[name].items():
        assert kinds.get(field) == kind, (name, field, kinds.get(field))


@pytest.mark.parametrize(("cls", "field", "kind"), list(_cases()))
def test_a_bad_value_of_a_typed_field_is_refused_and_names_the_field(cls, field, kind):
    good = _good(cls)
    base = kind.removesuffix(" or None")
    for bad in BAD[base]:
        if bad is None and base != kind:
            continue  # "... or None" takes None
        with pytest.raises(InputError) as info:
            dataclasses.replace(good, **{field: bad})
        assert f"{cls.__name__}.{field}" in str(info.value), (bad, str(info.value))


@pytest.mark.parametrize(("cls", "field", "kind"), list(_cases()))
def test_a_good_value_is_stored_as_a_plain_python_value(cls, field, kind):
    good = _good(cls)
    value = getattr(good, field)
    base = kind.removesuffix(" or None")
    if value is None:
        assert base != kind
        value = {"positive": 0.25, "count": 3}[base]
    if base == "text":
        got = getattr(dataclasses.replace(good, **{field: np.str_(value)}), field)
        assert type(got) is str and got == value
        return
    if base in ("count", "index"):
        got = getattr(dataclasses.replace(good, **{field: float(value)}), field)
        assert type(got) is int and got == value
        return
    got = getattr(dataclasses.replace(good, **{field: np.float32(value)}), field)
    assert type(got) is float and got == float(np.float32(value))


def test_or_none_fields_take_none():
    from armposture.reaching import SubjectModel
    from armposture.wrist.force_control import Condition

    assert SubjectModel("s", upper_arm_length=None).upper_arm_length is None
    assert Condition("GC", True, None).force_gain is None


def test_the_kinds_are_read_from_the_declaring_dataclass_not_a_mixin():
    """``SubjectLengths`` (a mixin, not a dataclass) annotates ``height: float`` for the
    type checker; the field is ``SubjectBody.height: Positive`` and stays checked."""
    from armposture.reaching import SubjectModel

    with pytest.raises(InputError, match=r"SubjectModel\.height"):
        SubjectModel("s", height=-1.75)


def test_marker_fields_are_the_fields_typed_as_names():
    jc = importlib.import_module("armposture.mocap.joint_centres")

    assert jc.Marker("RWRA").markers() == ("RWRA",)
    assert jc.Midpoint(("RWRA", "RWRB")).markers() == ("RWRA", "RWRB")
    assert jc.EpicondyleOffset("RELB", 0.04).markers() == ("RELB",)  # half_width is a number
    assert jc.AcromionOffset("RSHO", 0.2).markers() == ("RSHO",)
    assert jc.FunctionalSphere(("H1", "H2", "H3"), ("S1", "S2", "S3")).markers() == (
        "H1", "H2", "H3", "S1", "S2", "S3")
    assert jc.ThoraxMarkers("IJ", "C7", "PX", "T8").markers() == ("IJ", "C7", "PX", "T8")
    assert jc.StaticClusterTrunk((("A1", "A2", "A3"), ("B1", "B2", "B3"))).markers() == (
        "A1", "A2", "A3", "B1", "B2", "B3")
    with pytest.raises(InputError, match=r"EpicondyleOffset\.half_width"):
        jc.EpicondyleOffset("RELB", 0.0)
    with pytest.raises(InputError, match=r"Midpoint\.names"):
        jc.Midpoint(())
    with pytest.raises(InputError, match=r"Marker\.name"):
        jc.Marker(3)


def test_every_preset_reads_markers_only_from_its_name_fields():
    """The presets' required markers are text, and none is a number of a rule."""
    from armposture.mocap.joint_centres import PRESETS

    for name, mapping in PRESETS.items():
        markers = mapping.required_markers()
        assert markers, name
        assert all(isinstance(m, str) and m and not m.replace(".", "").isdigit()
                   for m in markers), (name, markers)
