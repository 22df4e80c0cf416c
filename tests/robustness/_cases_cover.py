"""Bad-input specs of the public callables the first rounds left out: the humans
study, the reaching simulation and statistics, the wrist identification and torque
tables, the drawing statistics, criteria filtering and the remaining functions of
the packages' ``__all__`` (found by ``test_coverage.py``).

Each :class:`~._cases.Spec` has the same meaning as in :mod:`._cases`.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np

from ._cases import Spec, arm


def _rng() -> np.random.Generator:
    return np.random.default_rng(0)


@cache
def _ue_adl():
    """(static recording, calibration, subject info, trial path) of subject ADL001."""
    import pytest

    from armposture import datasets, humans

    folder = datasets.ue_adl_folder()
    if folder is None or not (folder / "ADL001").is_dir():
        pytest.skip("UE-ADL recordings not found (../shared/data/ue_adl)")
    static = humans.read_trial(humans.static_path(folder / "ADL001"))
    calibration = humans.calibrate_subject(static, "right")
    info = humans.read_subjects(folder)["ADL001"]
    trial = next(p for p in humans.list_trials(folder / "ADL001")
                 if humans.parse_trial_name(p.name).side == "right")
    return static, calibration, info, trial


@cache
def _ue_result():
    from armposture import humans

    _, calibration, info, trial = _ue_adl()
    return humans.process_trial(trial, calibration, info, stride=5, criterion_two=False)


def _ue_metrics() -> dict:
    from armposture import humans

    r = _ue_result()
    return {r.trial.name: humans.trial_metrics(r)}


@cache
def _protocol():
    from armposture import reaching

    subjects, trials = reaching.simulate_protocol(0, n_subjects=1, repeats=1)
    return subjects, trials


def _swivels() -> list[np.ndarray]:
    return [np.asarray(t.swivel) for t in _protocol()[1]]


@cache
def _drawing_result():
    from armposture import drawing

    return drawing.simulate(draws=2, seed=0, samples=16)


def _ellipse(n: int = 64) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 2.0, n, endpoint=False)
    p = np.stack([0.1 * np.cos(np.pi * t), 0.4 + 0.04 * np.sin(np.pi * t), 0 * t], 1)
    return t, p


def _arm_class():
    import armposture

    return armposture.Arm


@cache
def _out_dir():
    import atexit
    import shutil
    import tempfile
    from pathlib import Path

    path = Path(tempfile.mkdtemp(prefix="armposture-robustness-out-"))  # removed at exit
    atexit.register(shutil.rmtree, path, True)
    return path


def _sphere_points() -> np.ndarray:
    rng = np.random.default_rng(5)
    v = rng.normal(size=(30, 3))
    return 0.3 * v / np.linalg.norm(v, axis=1, keepdims=True) + [0.1, 0.2, 1.0]


@cache
def _recording_box():
    import pytest

    from armposture import datasets
    from armposture.mocap import read_c3d

    folder = datasets.data_folder()
    if folder is None or not (folder / "pyomeca" / "markers_analogs.c3d").is_file():
        pytest.skip("pyomeca recording not found (../shared/data)")
    return read_c3d(folder / "pyomeca" / "markers_analogs.c3d")


def _recording_arrays() -> dict[str, np.ndarray]:
    """A short reach of the EXO-UL7 right arm: time, shoulder, elbow, wrist, target."""
    t = np.linspace(0.0, 0.4, 41)
    wrist = np.array([0.15, 0.35, -0.2]) + np.outer(t, [0.1, 0.0, 0.05])
    q = np.stack([arm().inverse(w, 0.3 + 0.2 * k) for w, k in zip(wrist, t, strict=True)])
    centres = arm().joint_centres(q)
    shoulder, elbow = (np.asarray(c) for c in centres[:2])
    return dict(time=t, shoulder=shoulder, elbow=elbow, wrist=wrist,
                target=np.array([0.05, 0.2, 0.35]))


def _ue_adl_kwargs(kwargs: dict) -> dict:
    _ue_adl()  # skips without the UE-ADL recordings
    return kwargs


def _path_costs_kwargs() -> dict:
    from armposture import criteria

    t = np.linspace(0.0, 0.1, 11)
    q4 = np.outer(np.linspace(0.0, 0.1, 11), [1.0, 0.5, -0.5, 1.0]) + [0.2, 0.3, 0.1, 1.0]
    return dict(time=t, q4=q4, qd0=np.zeros(4), tau0=np.zeros(4),
                dynamics=criteria.LockedWristDynamics(arm()))


def _finite(bad: Any, out: Any) -> bool:
    return bool(np.all(np.isfinite(np.asarray(out, dtype=float))))


def _cover_specs() -> list[Spec]:  # noqa: PLR0915 (one table)
    from armposture import criteria, drawing, humans, reaching, wrist
    from armposture.drawing import statistics as dstats
    from armposture.wrist import clock_game, force_control, identification, torque_tables

    s: list[Spec] = []
    add = s.append
    # ---- humans (the UE-ADL recordings; skipped without them) ---------------------------
    add(Spec("humans.calibrate_subject", "H8", humans.calibrate_subject,
             lambda: dict(static=_ue_adl()[0], side="right"),
             {"static": "object", "side": "side"}))
    add(Spec("humans.process_trial", "H8", humans.process_trial,
             lambda: dict(path=_ue_adl()[3], calibration=_ue_adl()[1], info=_ue_adl()[2],
                          stride=5, criterion_two=False),
             {"calibration": "object", "info": "object", "stride": "count",
              "criterion_two": "flag"}))
    add(Spec("humans.process_trial(path)", "H8", humans.process_trial,
             lambda: dict(path=_ue_adl()[3], calibration=_ue_adl()[1], info=_ue_adl()[2],
                          stride=5, criterion_two=False),
             {"path": "path"}, names={"path": ("file", ".csv", "trial")}))
    add(Spec("humans.leave_one_subject_out", "H8", humans.leave_one_subject_out,
             lambda: dict(results=[_ue_result()], alpha=1.0),
             {"results": "sequence", "alpha": "non-negative"}))
    add(Spec("humans.arm_centres", "H8", humans.arm_centres,
             lambda: dict(recording=_ue_adl()[0], calibration=_ue_adl()[1]),
             {"recording": "object", "calibration": "object", "threshold": "tolerance"}))
    add(Spec("humans.trial_metrics", "H8", humans.trial_metrics,
             lambda: dict(r=_ue_result()), {"r": "object", "estimators": "choices"}))
    for fname in ("summaries", "consistency"):
        add(Spec(f"humans.{fname}", "H8", getattr(humans, fname),
                 lambda: dict(metrics=_ue_metrics()),
                 {"metrics": "object", "estimators": "choices"}))
    # ---- reaching simulation and statistics ---------------------------------------------
    add(Spec("reaching.simulate_trial", "H4", reaching.simulate_trial,
             lambda: dict(subject=_protocol()[0][0], spec=reaching.TrialSpec(1, 1, 25, 33),
                          rng=_rng()),
             {"subject": "object", "spec": "object", "rng": "generator",
              "geometry": "optional object", "mouth": "optional points"}))
    add(Spec("reaching.analyse", "H4", reaching.analyse,
             lambda: dict(trials=_protocol()[1], swivels={"measured": _swivels(),
                                                          "est": [0.9 * x for x in _swivels()]},
                          simulated=True),
             {"trials": "object", "swivels": "object", "simulated": "flag"}))
    add(Spec("reaching.systematic_errors", "H4", reaching.systematic_errors,
             lambda: dict(trials=_protocol()[1], measured=_swivels(),
                          estimated=[x + 0.1 for x in _swivels()]),
             {"trials": "object", "measured": "object", "estimated": "object",
              "window": "positive"}))
    add(Spec("reaching.consistency_summary", "H4", reaching.consistency_summary,
             lambda: dict(differences=reaching.posture_differences(_protocol()[1], _swivels())),
             {"differences": "object"}))
    add(Spec("reaching.simulate_protocol", "H4", reaching.simulate_protocol,
             lambda: dict(seed=0, n_subjects=1, repeats=1),
             {"seed": "count", "n_subjects": "count", "repeats": "count",
              "subjects": "optional object"}))
    for fname in ("protocol_targets", "workspace_targets"):
        add(Spec(f"reaching.{fname}", "H4", getattr(reaching, fname), dict,
                 {"geometry": "optional object"}))
    add(Spec("reaching.default_independent_subjects", "H4",
             reaching.default_independent_subjects, lambda: dict(seed=0, n=2),
             {"seed": "count", "n": "count"}))
    # ---- wrist identification and torque tables -----------------------------------------
    add(Spec("identification.identify_ps_axis", "H6", identification.identify_ps_axis,
             lambda: dict(rng=_rng(), n_trials=1, duration=4.0),
             {"rng": "generator", "robot": "object", "n_trials": "count",
              "duration": "positive", "rate": "positive", "delay_steps": "count",
              "cutoff": "positive", "sensor_noise": "non-negative",
              "encoder_noise": "non-negative", "torque_scatter": "non-negative",
              "friction": "optional object", "assumed_delay_steps": "optional count"}))
    add(Spec("identification.recover_parameters", "H6", identification.recover_parameters,
             lambda: dict(rng=_rng(), n_trials=1, duration=4.0),
             {"rng": "generator", "truth": "object"}))
    add(Spec("identification.recovery_robustness", "H6", identification.recovery_robustness,
             lambda: dict(seeds=(0,), cases={"base": {}}, n_trials=1, duration=4.0),
             {"seeds": "sequence", "cases": "optional object", "n_trials": "count",
              "duration": "positive", "truth": "object"}))
    add(Spec("identification.simulate_backdriven_test", "H6",
             identification.simulate_backdriven_test,
             lambda: dict(rng=_rng(), duration=1.0),
             {"rng": "generator", "condition": "object", "robot": "object",
              "estimates": "object", "duration": "positive", "rate": "positive",
              "delay_steps": "count", "sensor_noise": "non-negative",
              "sensor_bias": "optional angle", "encoder_noise": "non-negative",
              "human": "optional object", "friction": "optional object"}))
    small = lambda: dict(subjects=clock_game.PAPER_LIKE_SUBJECTS[:1],  # noqa: E731
                         conditions=force_control.TABLE_I_CONDITIONS[:1], n_pairs=1,
                         n_targets=2)
    table_kinds = {"rng": "generator", "subjects": "sequence", "conditions": "sequence",
                   "robot": "object", "estimates": "object", "rate": "positive",
                   "sensor_noise": "non-negative", "n_pairs": "count", "n_targets": "count",
                   "human": "optional object"}
    add(Spec("torque_tables.torque_table", "H6", torque_tables.torque_table,
             lambda: dict(rng=_rng(), **small()),
             {**table_kinds, "distal": "optional object"}))
    add(Spec("torque_tables.torque_table_loads", "H6", torque_tables.torque_table_loads,
             lambda: dict(rng=_rng(), loads=[None], **small()),
             {**table_kinds, "loads": "non-empty sequence"}))
    add(Spec("torque_tables.coupling_sensitivity", "H6", torque_tables.coupling_sensitivity,
             lambda: dict(seeds=[0], scales=(0.0,), levers=(0.1,), holds=("moment",),
                          **small()),
             {"seeds": "non-empty sequence", "scales": "numbers", "levers": "numbers",
              "holds": "choices", "conditions": "sequence", "robot": "object"}))
    add(Spec("wrist.rotvec_from_scipy_rotvec", "H3", wrist.rotvec_from_scipy_rotvec,
             lambda: dict(scipy_rotvec=[0.1, 0.2, 0.0]), {"scipy_rotvec": "points"}))
    add(Spec("wrist.scipy_rotvec_from_rotvec", "H3", wrist.scipy_rotvec_from_rotvec,
             lambda: dict(rotvec=[0.1, 0.2, 0.0]), {"rotvec": "points"}))
    add(Spec("wrist.Condition", "H6", wrist.Condition,
             lambda: dict(name="FC", gravity_compensation=True, force_gain=100.0),
             {"name": "text", "gravity_compensation": "flag",
              "force_gain": "optional positive"}))
    # ---- drawing statistics and kinematics ----------------------------------------------
    for fname in ("correlations", "fig8_statistics", "fig11_curves"):
        add(Spec(f"drawing.{fname}", "H6", getattr(dstats, fname),
                 lambda: dict(result=_drawing_result()), {"result": "object"}))
    add(Spec("drawing.fig9_maps", "H6", dstats.fig9_maps,
             lambda: dict(result=_drawing_result(), delta2_deg=180.0),
             {"result": "object", "delta2_deg": "lag"}))
    add(Spec("drawing.fig10_curves", "H6", dstats.fig10_curves,
             lambda: dict(result=_drawing_result(), delta3_deg=0.0),
             {"result": "object", "delta3_deg": "lag", "delta2_deg": "lag"}))
    add(Spec("drawing.fig11_curves(lags)", "H6", dstats.fig11_curves,
             lambda: dict(result=_drawing_result()),
             {"delta2_deg": "lag", "delta1_deg": "numbers"}))
    add(Spec("drawing.phase_index", "H6", dstats.phase_index,
             lambda: dict(result=_drawing_result(), lag_deg=30.0),
             {"result": "object", "lag_deg": "lag"}))
    for fname in ("angular_velocity", "tangential_velocity"):
        add(Spec(f"drawing.{fname}", "H6", getattr(drawing, fname),
                 lambda: dict(time=_ellipse()[0], positions=_ellipse()[1]),
                 {"time": "times", "positions": "points"}))
    add(Spec("drawing.SinusoidParameters", "H6", drawing.SinusoidParameters,
             lambda: dict(theta0=1.0, theta1=0.1, eta0=0.5, eta1=0.1, beta0=1.2, beta1=0.1,
                          alpha0=0.3, alpha1=0.1, delta1=0.0, delta2=np.pi, delta3=0.0),
             {"theta0": "angles", "theta1": "angles", "beta1": "angles", "delta2": "angles"}))
    add(Spec("drawing.RandomRanges", "H6", drawing.RandomRanges,
             lambda: dict(bounds=dict(drawing.RandomRanges().bounds)), {"bounds": "object"},
             names={"bounds": ("ranges",)}))
    # ---- criteria filtering (read only here) --------------------------------------------
    add(Spec("criteria.smooth_trajectory", "H5", criteria.smooth_trajectory,
             lambda: dict(time=np.linspace(0, 1, 101),
                          position=np.outer(np.linspace(0, 1, 101), [0.1, 0.2, 0.0]) + 0.3),
             {"time": "times", "position": "points", "config": "optional object"},
             names={"position": ("trajectory",)}))
    s += [_with_gaps(sp) for sp in _package_specs()]
    return s


#: A missing angle (NaN) stays NaN, at its place; the other angles are wrapped.
_NAN_ANGLE = (
    "NaN marks a missing angle and stays NaN (an infinite angle is refused)",
    lambda bad, out: bool(np.array_equal(np.isnan(np.asarray(bad, dtype=float)),
                                         np.isnan(np.asarray(out, dtype=float)))),
)


def _with_gaps(sp: Spec) -> Spec:
    from dataclasses import replace

    gaps = KNOWN_GAPS.get(sp.name, ())
    return replace(sp, known={**sp.known, **{g: _gap_reason(sp.name) for g in gaps}})


def _package_specs() -> list[Spec]:
    """The remaining functions of the packages' ``__all__`` (kinematics, criteria, model,
    mocap, viz, reaching records)."""
    from armposture import criteria, datasets, kinematics, mocap, model, reaching, viz

    s: list[Spec] = []
    add = s.append
    for fname in ("angle_distance",):
        add(Spec(f"kinematics.{fname}", "H1", getattr(kinematics, fname),
                 lambda: dict(a=0.3, b=-2.0), {"a": "angles", "b": "angles"},
                 documented={(a, "nan"): _NAN_ANGLE for a in ("a", "b")}))
    for fname in ("wrap_angle", "wrap_angle_closed_below"):
        add(Spec(f"kinematics.{fname}", "H1", getattr(kinematics, fname),
                 lambda: dict(x=np.array([0.3, 7.0])), {"x": "angles"},
                 documented={("x", "nan"): _NAN_ANGLE}))
    add(Spec("kinematics.reach_bounds", "H1", kinematics.reach_bounds,
             lambda: dict(upper_arm_length=0.3, forearm_length=0.27),
             {"upper_arm_length": "positive", "forearm_length": "positive",
              "tolerance": "tolerance"}))
    add(Spec("kinematics.in_reach", "H1", kinematics.in_reach,
             lambda: dict(distance=np.array([0.2, 0.4]), lower=0.03, upper=0.57),
             {"distance": "angles", "lower": "angle", "upper": "angle"},
             documented={("distance", "nan"): (
                 "NaN (a missing distance) is not in reach",
                 lambda bad, out: bool(np.array_equal(~np.asarray(out), np.isnan(bad))))}))
    add(Spec("kinematics.check_reach", "H1", kinematics.check_reach,
             lambda: dict(distance=np.array([0.2, 0.4]), upper_arm_length=0.3,
                          forearm_length=0.27),
             {"distance": "angles", "upper_arm_length": "positive",
              "forearm_length": "positive", "tolerance": "tolerance"}))
    add(Spec("kinematics.manipulability", "H1", kinematics.manipulability,
             lambda: dict(jacobian=np.eye(3)[:, :3] + 0.1), {"jacobian": "object"}))
    add(Spec("kinematics.feasible_swivel", "H1", kinematics.feasible_swivel,
             lambda: dict(arm=arm(), wrist=np.array([0.15, 0.35, -0.2])),
             {"arm": "object", "wrist": "points"}))
    add(Spec("kinematics.feasible_swivels", "H1", kinematics.feasible_swivels,
             lambda: dict(arm=arm(), wrists=np.array([[0.15, 0.35, -0.2]])),
             {"arm": "object", "wrists": "points"}))
    add(Spec("kinematics.nearest_feasible", "H1", kinematics.nearest_feasible,
             lambda: dict(arm=arm(), wrist=np.array([0.15, 0.35, -0.2]), swivel=0.3),
             {"arm": "object", "wrist": "points", "swivel": "angle"}))
    for fname in ("base_rotation", "base_transform", "hand_distal_axis", "hand_palmar_axis",
                  "default_urdf_path"):
        add(Spec(f"model.{fname}", "H3", getattr(model, fname), lambda: dict(side="right"),
                 {"side": "side"}))
    add(Spec("model.modified_dh_transform", "H3", model.modified_dh_transform,
             lambda: dict(alpha=0.1, a=0.2, theta=0.3, d=0.1),
             {"alpha": "angle", "a": "angle", "theta": "angle", "d": "angle"}))
    add(Spec("criteria.mouth_target", "H1", criteria.mouth_target,
             lambda: dict(height=1.75), {"height": "positive", "config": "optional object"}))
    for fname in ("joint_work", "step_work"):
        add(Spec(f"criteria.{fname}", "H5", getattr(criteria, fname),
                 lambda: dict(torque_start=np.ones(4), torque_end=np.ones(4) * 2,
                              delta_q=np.full(4, 0.01)),
                 {"torque_start": "angles", "torque_end": "angles", "delta_q": "angles"}))
    add(Spec("criteria.fit_weight", "H1", criteria.fit_weight,
             lambda: dict(measured=np.linspace(0, 1, 10), swivel_one=np.linspace(0, 0.8, 10),
                          swivel_two=np.linspace(0.1, 1.2, 10)),
             {"measured": "angles", "swivel_one": "angles", "swivel_two": "angles"}))
    add(Spec("criteria.exo_ul7_sew", "H1", criteria.exo_ul7_sew, lambda: dict(side="right"),
             {"side": "side"}))
    add(Spec("criteria.criterion_two", "H5", criteria.criterion_two,
             lambda: dict(arm=arm(), time=np.linspace(0, 0.2, 21),
                          wrist=np.array([0.15, 0.35, -0.2]) + np.outer(
                              np.linspace(0, 0.2, 21), [0.1, 0.0, 0.05]),
                          initial_swivel=0.3),
             {"arm": "object", "time": "times", "wrist": "points", "initial_swivel": "angle",
              "config": "optional object", "on_infeasible": "text"},
             names={"wrist": ("trajectory",)}))
    add(Spec("criteria.criterion_one_scalar", "H1", criteria.criterion_one_scalar,
             lambda: dict(shoulder=(0.0, 0.0, 0.0), wrist=(0.15, 0.35, -0.2),
                          target=(0.05, 0.2, 0.35)),
             {"shoulder": "points", "wrist": "points", "target": "points"}))
    add(Spec("mocap.gap_report", "H3", mocap.gap_report,
             lambda: dict(recording=mocap.Recording({"A": np.ones((5, 3))}, 100.0)),
             {"recording": "object"}))
    add(Spec("mocap.segment_length_stats", "H3", mocap.segment_length_stats,
             lambda: dict(name="upper arm", proximal=np.zeros((5, 3)),
                          distal=np.ones((5, 3)) * 0.2),
             {"name": "text", "proximal": "points", "distal": "points"},
             documented={(a, "nan"): ("NaN marks a missing frame (counted in n_missing)",
                                      lambda bad, out: out.n_missing >= 1)
                         for a in ("proximal", "distal")}))
    add(Spec("viz.PostureStyle", "H9", viz.PostureStyle,
             lambda: dict(label="measured", colour=0x3366CC, opacity=0.5),
             {"label": "text", "colour": "count", "opacity": "positive"}))
    add(Spec("kinematics.Fan", "H1", kinematics.Fan,
             lambda: dict(arm=arm(), wrist=np.array([0.15, 0.35, -0.2]),
                          q_reference=arm().inverse(np.array([0.15, 0.35, -0.2]), 0.3)),
             {"arm": "object", "wrist": "points", "q_reference": "vector7",
              "swivel_reference": "optional angle"}))
    add(Spec("Arm", "H1", _arm_class(),
             lambda: dict(model=arm().model, shoulder_frame="shoulder", elbow_frame="elbow",
                          wrist_frame="wrist", hand_frame="hand", side="right"),
             {"model": "object", "shoulder_frame": "text", "reference": "points",
              "side": "optional text"}))
    add(Spec("criteria.CombinedConfig", "H1", criteria.CombinedConfig,
             lambda: dict(weight=0.5), {"weight": "angle", "source": "text"}))
    add(Spec("criteria.GreedyStepper", "H5", criteria.GreedyStepper,
             lambda: dict(arm=arm(), config=criteria.load_criterion_two()),
             {"arm": "object", "config": "object"}))
    add(Spec("criteria.LockedWristDynamics", "H5", criteria.LockedWristDynamics,
             lambda: dict(arm=arm()), {"arm": "object"}))
    add(Spec("criteria.StereographicSEW", "H1", criteria.StereographicSEW,
             lambda: dict(singular_direction=[0.0, 0.0, -1.0], reference=[0.0, 1.0, 0.0]),
             {"singular_direction": "points", "reference": "points"}))
    add(Spec("criteria.SwivelFan", "H1", criteria.SwivelFan, lambda: dict(arm=arm()),
             {"arm": "object"}))
    add(Spec("criteria.manipulability_projection", "H1", criteria.manipulability_projection,
             lambda: dict(arm=arm(), q=np.full(7, 0.2), target=[0.05, 0.2, 0.35]),
             {"arm": "object", "q": "vector7", "target": "points", "jacobian": "text"}))
    add(Spec("criteria.target_from_head_markers", "H1", criteria.target_from_head_markers,
             lambda: dict(markers={"H1": np.array([[0.0, 0.1, 0.3]]),
                                   "H2": np.array([[0.02, 0.1, 0.3]])},
                          names=["H1", "H2"], shoulder=np.array([[0.0, 0.0, 0.0]])),
             {"markers": "object", "names": "sequence", "shoulder": "points",
              "offset": "points"}, names={"names": ("marker",)}))
    add(Spec("criteria.export_c", "H1", criteria.export_c,
             lambda: dict(directory=_out_dir()),
             {"directory": "output folder", "side": "side", "body_mass": "positive",
              "height": "positive"}, names={"directory": ("folder", "directory")}))
    for cls, good, kinds in (
        (mocap.Marker, dict(name="ELB"), {"name": "text"}),
        (mocap.Midpoint, dict(names=("A", "B")), {"names": "names"}),
        (mocap.AcromionOffset, dict(acromion="ACR"), {"acromion": "text",
                                                      "fraction": "positive"}),
        (mocap.EpicondyleOffset, dict(lateral="EPL"), {"lateral": "text",
                                                       "half_width": "positive"}),
        (mocap.ThoraxMarkers, dict(ij="IJ", c7="C7", px="PX", t8="T8"),
         {"ij": "text", "c7": "text"}),
        (mocap.StaticClusterTrunk, dict(clusters=(("A", "B", "C"),)), {"clusters": "names"}),
        (mocap.FunctionalSphere, dict(moving=("A", "B", "C"), reference=("D", "E", "F")),
         {"moving": "names", "reference": "names"}),
    ):
        add(Spec(f"mocap.{cls.__name__}", "H3", cls, lambda g=good: dict(g), kinds))
    add(Spec("mocap.MarkerSet", "H3", mocap.MarkerSet,
             lambda: dict(markers={"A": np.zeros((4, 3))}),
             {"markers": "object", "source": "text", "copy": "flag"}))
    add(Spec("mocap.fit_sphere_centre", "H3", mocap.fit_sphere_centre,
             lambda: dict(points=[_sphere_points()]), {"points": "sequence"}))
    add(Spec("mocap.joint_centres", "H3", mocap.joint_centres,
             lambda: dict(recording=_recording_box(), mapping="pyomeca_box_lifting"),
             {"recording": "object", "mapping": "dataset name", "static": "optional object"},
             names={"mapping": ("map", "preset")}))
    add(Spec("model.dh_frames", "H3", model.dh_frames,
             lambda: dict(params=model.dh_parameters("right", 0.3, 0.27), q=np.zeros(7)),
             {"params": "object", "q": "vector7", "base": "optional object"}))
    add(Spec("model.write_exo_ul7_urdf", "H3", model.write_exo_ul7_urdf,
             lambda: dict(path=str(_out_dir() / "arm.urdf")),
             {"path": "output path", "side": "side", "body_mass": "positive",
              "height": "positive"}, names={"path": ("folder", "path", "urdf")}))
    add(Spec("kinematics.frame_position_jacobian", "H1", kinematics.frame_position_jacobian,
             lambda: dict(model=arm().model, data=arm().data, q=np.full(7, 0.2), frame_id=1),
             {"model": "object", "q": "vector7", "frame_id": "count"}))
    add(Spec("kinematics.frame_jacobian_and_position", "H1",
             kinematics.frame_jacobian_and_position,
             lambda: dict(model=arm().model, data=arm().data, q=np.full(7, 0.2), frame_id=1),
             {"model": "object", "q": "vector7", "frame_id": "count"}))
    add(Spec("criteria.CriterionOneConfig", "H1", criteria.CriterionOneConfig,
             lambda: dict(target_per_height=(-0.1295, 0.046, 0.074), reference=(0.0, 0.0, -1.0),
                          elbow_choice="away_from_target", resolution=0.0087,
                          jacobian="shoulder_angular_velocity"),
             {"target_per_height": "points", "reference": "points", "elbow_choice": "text",
              "resolution": "tolerance", "jacobian": "text"}))
    add(Spec("criteria.CriterionTwoConfig", "H5", criteria.CriterionTwoConfig,
             lambda: dict(filter_method="savgol", window_length=None, polyorder=3, cutoff_hz=6.0,
                          order=4, resolution=0.07, local_resolution=0.0087,
                          joints=(1, 2, 3, 4), locked_wrist=(0.0, 0.0, 0.0), window_s=0.11),
             {"filter_method": "text", "polyorder": "count", "cutoff_hz": "positive",
              "order": "count", "resolution": "tolerance", "local_resolution": "tolerance",
              "window_s": "optional positive"}))
    add(Spec("criteria.check_against_pinocchio", "H5", criteria.check_against_pinocchio,
             lambda: dict(model=arm().model, samples=2),
             {"model": "object", "samples": "count", "seed": "count"}))
    add(Spec("criteria.fit_weight_to_recording", "H1", criteria.fit_weight_to_recording,
             lambda: dict(arm=arm(), **_recording_arrays()),
             {"arm": "object", "time": "times", "wrist": "points", "target": "points",
              "config": "optional object"}, names={"wrist": ("trajectory",)}))
    add(Spec("mocap.ArmMarkerMap", "H3", mocap.ArmMarkerMap,
             lambda: dict(name="m", side="right", shoulder=mocap.Marker("S"),
                          elbow=mocap.Marker("E"), wrist=mocap.Marker("W")),
             {"name": "text", "side": "side", "shoulder": "object", "elbow": "object",
              "wrist": "object", "lab_axes": "text"}))
    add(Spec("datasets.fetch_ue_adl", "H8", datasets.fetch_ue_adl,
             lambda: _ue_adl_kwargs(dict(subject="ADL001", download=False)),
             {"subject": "dataset name", "download": "flag"}))
    add(Spec("criteria.path_costs", "H5", criteria.path_costs,
             lambda: _path_costs_kwargs(),
             {"time": "times", "q4": "object", "qd0": "object", "tau0": "object",
              "dynamics": "object"}))
    add(Spec("reaching.TrialSpec", "H4", reaching.TrialSpec,
             lambda: dict(session=1, repeat=1, start=25, end=33),
             {"session": "count", "repeat": "count", "start": "count", "end": "count"}))
    add(Spec("reaching.IndependentSubject", "H4", reaching.IndependentSubject,
             lambda: dict(name="S1", height=1.75, body_mass=75.0),
             {"name": "text", "height": "positive", "body_mass": "positive",
              "trial_sd_deg": "non-negative", "rate": "positive"}))
    return s

#: Cases that fail today (run as xfail and counted apart in the docs), by spec name:
#: ``(argument, variant)`` pairs. Empty: every case of the suite passes.
KNOWN_GAPS: dict[str, tuple[tuple[str, str], ...]] = {}


def _gap_reason(spec: str) -> str:
    return (f"gap: {spec} does not check this argument at its boundary yet "
            "(the module belongs to another helper; listed in the report)")
