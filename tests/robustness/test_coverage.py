"""Every public callable has bad-input cases in the robustness tables.

The public API is every callable named in the ``__all__`` of armposture and of each
of its packages (:data:`PACKAGES`), plus the functions of submodules that the
studies call directly (:data:`SUBMODULE_FUNCTIONS`). A callable is covered when a
:class:`~._cases.Spec` calls it (its ``call`` is the callable, or its name is the
callable's public name, for methods and lambdas). Anything else must be in
:data:`EXEMPT` with the reason why a bad-input case does not apply; the test also
fails when an exemption is stale (the name no longer public, or now covered).
"""

from __future__ import annotations

import importlib
import inspect

import pytest

from ._cases import specs

PACKAGES = (
    "armposture",
    "armposture.kinematics",
    "armposture.criteria",
    "armposture.reaching",
    "armposture.mocap",
    "armposture.drawing",
    "armposture.wrist",
    "armposture.model",
    "armposture.humans",
    "armposture.viz",
    "armposture.datasets",
    "armposture.trajectories",
)

#: Public functions of submodules outside their package's ``__all__``.
SUBMODULE_FUNCTIONS = (
    "armposture.wrist.identification.recover_parameters",
    "armposture.wrist.identification.recovery_robustness",
    "armposture.wrist.identification.simulate_backdriven_test",
    "armposture.wrist.torque_tables.torque_table",
    "armposture.wrist.torque_tables.torque_table_loads",
    "armposture.wrist.torque_tables.coupling_sensitivity",
    "armposture.drawing.statistics.fig8_statistics",
    "armposture.drawing.statistics.fig9_maps",
    "armposture.drawing.statistics.fig10_curves",
    "armposture.drawing.statistics.fig11_curves",
    "armposture.drawing.statistics.phase_index",
)

_RESULT = "a result record the library builds from checked inputs (not built by users)"
_EXC = "an exception class: its argument is the message"
_NO_ARGS = "takes no argument (nothing to give badly)"

#: Public callables without bad-input cases, each with the reason.
EXEMPT: dict[str, str] = {
    **{f"armposture.{n}": _EXC for n in (
        "ArmPostureError", "ConfigError", "DataFileError", "DegenerateFitError",
        "InputError", "JointLimitError", "MarkerError", "ModelError", "NonFiniteError",
        "OptionalDependencyError", "RotationError", "ShapeError",
        "SingularConfigurationError", "TrajectoryError", "UnreachableError")},
    **{n: _RESULT for n in (
        "armposture.IKSolutions",
        "armposture.kinematics.ArmGeometry",
        "armposture.kinematics.FeasiblePosture",
        "armposture.kinematics.SwivelSet",
        "armposture.kinematics.SwivelFrame",
        "armposture.criteria.BruteForceResult",
        "armposture.criteria.ClosedForm",
        "armposture.criteria.CriterionTwoResult",
        "armposture.criteria.SmoothedTrajectory",
        "armposture.criteria.StreamSample",
        "armposture.criteria.StreamState",
        "armposture.criteria.TrajectoryOptimum",
        "armposture.criteria.WeightFit",
        "armposture.reaching.Analysis",
        "armposture.reaching.Target",
        "armposture.reaching.Trial",
        "armposture.mocap.GapReport",
        "armposture.mocap.JointCentres",
        "armposture.mocap.SegmentLengthStats",
        "armposture.drawing.FigureSolution",
        "armposture.drawing.Fundamental",
        "armposture.drawing.JointTrajectory",
        "armposture.drawing.PlaneOfMotion",
        "armposture.drawing.PowerLawFit",
        "armposture.drawing.SimulationResult",
        "armposture.wrist.DondersFit",
        "armposture.model.ModifiedDH",
        "armposture.model.SegmentInertia",
        "armposture.humans.ArmCentres",
        "armposture.humans.SubjectCalibration",
        "armposture.humans.SubjectInfo",
        "armposture.humans.TrialName",
        "armposture.humans.TrialResult",
        "armposture.datasets.Sample",
    )},
    "armposture.kinematics.ArmKinematics": "a typing Protocol (no constructor)",
    "armposture.criteria.closed_form_kernel": (
        "the array-API kernel (xp, a SwivelFrame and coordinate arrays) that criterion_one "
        "and the C export call with checked inputs; its cases are criterion_one's"),
    "armposture.criteria.criteria_dir": _NO_ARGS,
    "armposture.datasets.local_folder": _NO_ARGS,
    "armposture.datasets.data_folder": _NO_ARGS,
    "armposture.datasets.ue_adl_folder": _NO_ARGS,
}

#: Public callables still without cases: gaps of the suite, listed here so that the
#: list cannot grow unnoticed (a new public callable without a case fails the test).
PENDING: dict[str, str] = {}


def _public() -> dict[str, object]:
    """Qualified public name -> callable (each object once, under its first name)."""
    out: dict[str, object] = {}
    seen: set[int] = set()
    for package in PACKAGES:
        module = importlib.import_module(package)
        for name in module.__all__:
            obj = getattr(module, name)
            if callable(obj) and id(obj) not in seen:
                seen.add(id(obj))
                out[f"{package}.{name}"] = obj
    for qualified in SUBMODULE_FUNCTIONS:
        module_name, name = qualified.rsplit(".", 1)
        obj = getattr(importlib.import_module(module_name), name)
        if id(obj) not in seen:
            seen.add(id(obj))
            out[qualified] = obj
    return out


def _covered() -> tuple[set[int], set[str]]:
    ids = {id(inspect.unwrap(sp.call)) for sp in specs()} | {id(sp.call) for sp in specs()}
    names = {sp.name.split("(")[0] for sp in specs()}
    return ids, names


def _is_covered(qualified: str, obj: object, ids: set[int], names: set[str]) -> bool:
    short = qualified.rsplit(".", 1)[-1]
    package_short = ".".join(qualified.split(".")[-2:])
    return (id(obj) in ids or id(inspect.unwrap(obj)) in ids  # type: ignore[arg-type]
            or short in names or package_short in names)


def test_every_public_callable_has_bad_input_cases():
    ids, names = _covered()
    missing = [q for q, obj in _public().items()
               if q not in EXEMPT and q not in PENDING and not _is_covered(q, obj, ids, names)]
    assert not missing, (
        f"{len(missing)} public callable(s) without a bad-input case in "
        f"tests/robustness/_cases*.py (add a Spec, or an EXEMPT entry with the reason): "
        f"{missing}"
    )


def test_exemptions_are_not_stale():
    public = _public()
    ids, names = _covered()
    stale = [q for q in EXEMPT if q not in public]
    covered = [q for q in (*EXEMPT, *PENDING)
               if q in public and _is_covered(q, public[q], ids, names)]
    assert not stale, f"exempt but not public (remove): {stale}"
    assert not covered, f"exempt or pending but covered by a spec (remove): {covered}"


@pytest.mark.parametrize("qualified", sorted(EXEMPT))
def test_each_exemption_gives_a_reason(qualified):
    assert len(EXEMPT[qualified]) > 10
