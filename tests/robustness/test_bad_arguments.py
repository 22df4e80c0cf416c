"""Every public function refuses every kind of bad argument clearly (issue 14).

For each (function, argument, variant) of :mod:`._cases`, hypothesis draws concrete
bad values (seeded: ``derandomize=True``) and the call must raise a specific
:class:`~armposture.ArmPostureError` subclass (not the root, not a generic Python
exception) whose message names the argument. The good call of each spec must
succeed and return finite numbers, so that each case tests the one bad argument.
"""

from __future__ import annotations

import os
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from armposture.exceptions import ArmPostureError

from ._cases import argument_cases, specs

SETTINGS = settings(
    max_examples=4,
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
SPECS = {sp.name: sp for sp in specs()}
TEXT = st.text(alphabet="abcxyz_ ", min_size=1, max_size=6)


def _shape_of(good) -> tuple[int, ...]:
    return np.shape(good)


def _wrong_shapes(kind: str, good) -> list[tuple[int, ...]]:
    shape = _shape_of(good)
    lead = shape[:-1] if kind in ("points", "vector7", "vector6", "quaternion") else shape[:-2]
    if kind == "points":
        return [lead + (2,), lead + (4,), ()]
    if kind == "vector7":
        return [lead + (6,), lead + (8,), ()]
    if kind == "vector6":
        return [(5,), (7,), ()]
    if kind == "quaternion":
        return [lead + (3,), lead + (5,), ()]
    if kind == "rotation":
        return [(3,), (2, 2), (3, 4)]
    return [(2,)]


def bad_values(kind: str, variant: str, good, tmp_path) -> st.SearchStrategy:
    """Strategy of bad values of one variant for an argument whose good value is ``good``."""
    try:
        arr = np.asarray(good, dtype=float) if not isinstance(good, str) else None
    except (TypeError, ValueError):  # an object argument (an Arm, a model, a recording)
        arr = None
    if variant == "None":
        return st.just(None)
    if variant == "text":
        return TEXT
    if variant in ("complex",):
        return st.floats(0.1, 10.0).map(lambda im: np.asarray(arr) + 1j * im)
    if variant in ("nan", "inf"):
        size = max(arr.size, 1)

        def put(args):
            index, sign = args
            out = (
                np.array(arr, dtype=float, copy=True).reshape(-1)
                if arr.ndim
                else np.array([float(arr)])
            )
            out[index % size] = np.nan if variant == "nan" else sign * np.inf
            return out.reshape(arr.shape) if arr.ndim else float(out[0])

        return st.tuples(st.integers(0, size - 1), st.sampled_from([1.0, -1.0])).map(put)
    if variant == "wrong shape":
        return st.sampled_from(_wrong_shapes(kind, good)).map(lambda s: np.full(s, 0.1))
    if variant == "ragged":
        return st.just([[0.1, 0.2, 0.3], [0.1, 0.2]])
    if variant == "array":
        return st.integers(2, 5).map(lambda n: np.full(n, 0.1))
    if variant == "zero or negative":
        return st.floats(max_value=0.0, allow_nan=False, allow_infinity=False)
    if variant == "negative" and kind.endswith("tolerance"):
        return st.floats(max_value=-1e-300, allow_nan=False, allow_infinity=False)
    if variant == "bool":
        return st.booleans()
    if variant == "fraction":
        return st.floats(0.1, 50.0).filter(lambda v: v != int(v))
    if variant == "negative":
        return st.integers(-100, -1)
    if variant == "not orthonormal":
        return st.floats(1.1, 5.0).map(lambda k: np.asarray(arr) * k)
    if variant == "reflection":
        return st.just(np.asarray(arr) * np.array([1.0, 1.0, -1.0]))
    if variant == "not unit":
        return st.floats(1.5, 10.0).map(lambda k: np.asarray(arr) * k)
    if variant == "unknown text":
        return st.sampled_from(["up", "middle", "RIGHTT", "", "lft"])
    if variant == "number":
        return st.integers(0, 5)
    if variant == "wrong items":
        return st.sampled_from([["abc"], [b"x"], [[None]]])
    if variant == "unknown items":
        return st.sampled_from([["no_such_name"], ["one", "zzz"]])
    if variant == "empty list":
        return st.just([])
    if variant == "off grid":
        return st.sampled_from([7.5, 181.0, -0.5])
    if variant == "decreasing":
        return st.just(np.asarray(arr)[::-1].copy())
    if variant == "wrong length":
        return st.integers(1, 5).map(lambda k: np.asarray(arr)[:-k].copy())
    if kind == "folder":
        if variant == "missing":
            return st.just(tmp_path / "no_such_folder")
        if variant == "a file":
            path = tmp_path / "a_file.csv"
            path.write_text("x\n")
            return st.just(path)
    if kind.endswith("path"):
        suffix = "." + str(good).rsplit(".", 1)[-1]
        if variant == "missing":
            return st.just(tmp_path / f"missing{suffix}")
        if variant == "directory":
            folder = tmp_path / f"folder{suffix}"
            folder.mkdir(exist_ok=True)
            return st.just(folder)
        if variant == "empty":
            path = tmp_path / f"empty{suffix}"
            path.write_bytes(b"")
            return st.just(path)
        if variant == "garbage":

            def write(data: bytes):
                path = tmp_path / f"garbage{suffix}"
                path.write_bytes(data)
                return path

            return st.binary(min_size=1, max_size=3000).map(write)
    raise AssertionError(f"no strategy for {kind}/{variant}")


def _message_names(exc: BaseException, spec, argument: str) -> bool:
    text = str(exc).lower()
    words = (argument, *spec.names.get(argument, ()))
    return any(w.lower() in text for w in words)


@pytest.mark.parametrize("spec_name", sorted(SPECS))
def test_good_call_succeeds_with_finite_numbers(spec_name, tmp_path):
    spec = SPECS[spec_name]
    kwargs = spec.good()
    if any(k.endswith(("path", "folder")) for k in spec.kinds.values()):
        pytest.skip("readers: the good call is tested with real files in tests/mocap")
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        out = spec.call(**kwargs)
    leaves = out if isinstance(out, tuple) else (out,)
    for leaf in leaves:
        if isinstance(leaf, np.ndarray) and leaf.dtype.kind == "f":
            assert np.all(np.isfinite(leaf)), f"{spec_name} gave non-finite numbers"


@pytest.mark.parametrize(("spec_name", "argument", "variant"), argument_cases())
def test_bad_argument_raises_specific_error_naming_it(spec_name, argument, variant, tmp_path):
    spec = SPECS[spec_name]
    known = spec.known.get((argument, variant))
    if known and not os.environ.get("ARMPOSTURE_RUN_KNOWN_GAPS"):  # set it to re-check gaps
        pytest.xfail(known)
    kwargs = spec.good()
    kind = spec.kinds[argument]
    good = kwargs.get(argument, _DEFAULTS.get(kind))

    documented = spec.documented.get((argument, variant))

    @SETTINGS
    @given(bad=bad_values(kind, variant, good, tmp_path))
    def check(bad):
        call = dict(kwargs, **{argument: bad})
        if documented is not None:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                out = spec.call(**call)
            assert documented[1](bad, out), f"{spec_name}: not the documented result"
            return
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a numpy ComplexWarning or RuntimeWarning fails
            with pytest.raises(ArmPostureError) as info:
                spec.call(**call)
        assert type(info.value) is not ArmPostureError, "raise a specific subclass"
        assert _message_names(info.value, spec, argument), (
            f"{spec_name}: the message does not name {argument!r}: {info.value}"
        )

    check()


#: Good values of optional arguments that the good call leaves at their default.
_DEFAULTS = {
    "points": np.array([0.0, 0.0, -1.0]),
    "tolerance": 0.05,
    "optional tolerance": 0.05,
    "count": 10,
    "optional count": 10,
    "optional angle": 0.5,
    "positive": 100.0,
    "optional positive": 100.0,
    "text": "m",
    "optional text": "m",
    "side": "right",
    "non-negative": 0.01,
    "optional points": np.array([0.0, 0.3, 0.2]),
    "lag": 180.0,
}
