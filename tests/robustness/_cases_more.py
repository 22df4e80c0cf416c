"""More bad-input specs (issue 14, second round): reaching simulation and analysis,
criteria config loaders, trajectory optimum, SymbolicArm, datasets, viz, the wrist
modules of H6, humans and mocap clusters/Vicon, drawing.

Each :class:`~._cases.Spec` has the same meaning as in :mod:`._cases`.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np

from ._cases import Spec, arm


@cache
def _trial():
    from armposture import reaching

    subjects = reaching.default_subjects(seed=0, n=1)
    _, trials = reaching.simulate_protocol(0, subjects=subjects, repeats=1)
    return trials[0]


def _finite_float(bad: Any, out: Any) -> bool:
    return bool(np.isfinite(out))


def _more_specs() -> list[Spec]:
    from armposture import criteria, datasets, drawing, humans, reaching
    from armposture.criteria import config as cconfig
    from armposture.mocap import clusters, vicon
    from armposture.wrist import clock_game, force_control, identification, inmotion3, torque_tables

    s: list[Spec] = []
    add = s.append
    # ---- reaching simulation and analysis ----------------------------------------
    add(Spec("reaching.sessions", "H4", reaching.sessions, lambda: dict(repeats=2),
             {"repeats": "count"}))
    add(Spec("reaching.default_subjects", "H4", reaching.default_subjects,
             lambda: dict(seed=0, n=2), {"seed": "count", "n": "count"}))
    add(Spec("reaching.SubjectModel", "H4", reaching.SubjectModel,
             lambda: dict(name="S1", height=1.75, body_mass=75.0),
             {"height": "positive", "body_mass": "positive", "name": "text"}))
    add(Spec("reaching.WorkspaceGeometry", "H4", reaching.WorkspaceGeometry,
             lambda: dict(radius=0.55, spacing=0.07),
             {"radius": "positive", "spacing": "positive"}))
    add(Spec("reaching.start_end", "H4", reaching.start_end,
             lambda: dict(trial=_trial(), swivel=np.asarray(_trial().swivel["measured"])
                          if isinstance(_trial().swivel, dict) else _trial().swivel,
                          window=0.1),
             {"window": "positive"}))
    # ---- criteria config loaders, trajectory optimum, symbolic dynamics -----------
    for name, fn in (("load_criterion_one", cconfig.load_criterion_one),
                     ("load_criterion_two", cconfig.load_criterion_two),
                     ("load_combined", cconfig.load_combined)):
        add(Spec(f"criteria.config.{name}", "H1", fn,
                 lambda fn=fn, name=name: dict(
                     path=str(cconfig.criteria_dir() / _config_file(name))),
                 {"path": "config path"}, names={"path": ("toml", "config")}))
    add(Spec("criteria.trajectory_optimum", "H5", criteria.trajectory_optimum,
             lambda: dict(arm=arm(), time=np.linspace(0, 0.2, 21),
                          wrist=np.array([0.15, 0.35, -0.2]) + np.outer(
                              np.linspace(0, 0.2, 21), [0.1, 0.0, 0.05]),
                          initial_swivel=0.3),
             {"time": "times", "wrist": "points", "initial_swivel": "angle"},
             names={"wrist": ("trajectory",)}))
    add(Spec("criteria.SymbolicArm", "H5", criteria.symbolic_dynamics.SymbolicArm,
             lambda: dict(model=arm().model), {"model": "object"}))
    # ---- datasets -------------------------------------------------------------------
    add(Spec("datasets.fetch", "H3", datasets.fetch,
             lambda: _with_data(dict(name="wheelchair_static", download=False)),
             {"name": "dataset name"}, names={"name": ("sample",)}))
    add(Spec("datasets.load", "H3", datasets.load,
             lambda: _with_data(dict(name="wheelchair_static", download=False)),
             {"name": "dataset name"}, names={"name": ("sample",)}))
    add(Spec("datasets.sha256", "H3", datasets.sha256,
             lambda: dict(path=str(cconfig.criteria_dir() / "criterion_one.toml")),
             {"path": "hash path"}))
    add(Spec("datasets.read_manifest", "H3", datasets.read_manifest,
             lambda: dict(path=str(cconfig.criteria_dir() / "criterion_one.toml")),
             {"path": "path"}, names={"path": ("manifest",)}))
    # ---- viz (no browser: serve=False) ------------------------------------------------
    add(Spec("viz.ArmViewer", "H9", _viewer, lambda: dict(arm=arm(), link_radius=0.02),
             {"arm": "optional object", "link_radius": "positive"}))
    add(Spec("viz.ArmViewer.add_posture", "H9",
             lambda **k: _viewer(arm()).add_posture(**k),
             lambda: dict(name="measured", q=np.full(7, 0.2)),
             {"q": "vector7", "name": "text"}))
    add(Spec("viz.ArmViewer.add_target", "H9",
             lambda **k: _viewer(arm()).add_target(**k),
             lambda: dict(position=np.array([0.0, 0.2, 0.3])),
             {"position": "points"}))
    bent = np.array([0.2, 0.1, 0.1, 0.8, 0.0, 0.0, 0.0])
    add(Spec("viz.ArmViewer.animate", "H9", lambda **k: _viewer(arm()).animate(**k),
             lambda: dict(trajectories={"measured": np.stack([bent, bent + 0.05])}, fps=30.0,
                          repetitions=2),
             {"trajectories": "object", "fps": "positive", "repetitions": "count"}))
    from armposture import viz

    add(Spec("viz.save_html", "H9", viz.save_html,
             lambda: dict(path="page.html", page="<html></html>"),
             {"path": "output path", "page": "text"}, names={"path": ("folder",)}))
    # ---- wrist (H6) ---------------------------------------------------------------------
    q3 = np.array([0.1, 0.2, -0.1])
    add(Spec("inmotion3.joint_frames", "H6", inmotion3.joint_frames, lambda: dict(q=q3),
             {"q": "points"}))
    add(Spec("inmotion3.sensor_pose", "H6", inmotion3.sensor_pose, lambda: dict(q=q3),
             {"q": "points"}))
    add(Spec("inmotion3.spatial_jacobian", "H6", inmotion3.spatial_jacobian,
             lambda: dict(q=q3), {"q": "points"}))
    add(Spec("inmotion3.ps_coupling_torque", "H6", inmotion3.ps_coupling_torque,
             lambda: dict(q=q3, qd=0.5 * q3, qdd=2 * q3),
             {"q": "points", "qd": "points", "qdd": "points"}))
    add(Spec("inmotion3.ps_axis_torque", "H6", inmotion3.ps_axis_torque,
             lambda: dict(q=np.linspace(-1, 1, 5), qd=np.ones(5), qdd=np.zeros(5)),
             {"q": "angles", "qd": "angles", "qdd": "angles"}))
    add(Spec("inmotion3.wrench_in_base", "H6", inmotion3.wrench_in_base,
             lambda: dict(wrench_sensor=np.arange(6.0), T_0S=inmotion3.sensor_pose(q3)),
             {"wrench_sensor": "vector6"}))
    add(Spec("inmotion3.InMotion3Geometry", "H6", inmotion3.InMotion3Geometry,
             lambda: dict(a=0.062, b=0.158), {"a": "positive", "b": "positive"}))
    add(Spec("inmotion3.PSAxisParameters", "H6", inmotion3.PSAxisParameters,
             lambda: dict(inertia=0.012, damping=0.055),
             {"inertia": "angle", "damping": "angle"}))
    add(Spec("force_control.perceived_inertia_theory", "H6",
             force_control.perceived_inertia_theory,
             lambda: dict(force_gain=20.0, robot_inertia=0.012),
             {"force_gain": "angle", "robot_inertia": "positive"}))
    add(Spec("force_control.HumanImpedance", "H6", force_control.HumanImpedance,
             lambda: dict(stiffness=30.0, damping=1.0),
             {"stiffness": "non-negative", "damping": "non-negative"}))
    qs = np.linspace(-1.0, 1.0, 9)
    add(Spec("identification.fit_gravity", "H6", identification.fit_gravity,
             lambda: dict(q_static=qs, tau_static=2.0 * np.sin(qs) + 0.1),
             {"q_static": "angles", "tau_static": "angles"}))
    add(Spec("identification.fit_inertia_friction", "H6",
             identification.fit_inertia_friction,
             lambda: dict(tau=0.01 * np.cos(3 * qs) + 0.05 * np.sin(qs), qd=np.sin(qs),
                          qdd=np.cos(3 * qs)),
             {"tau": "angles", "qd": "angles", "qdd": "angles"}))
    t = np.linspace(0.0, 2.0, 201)
    add(Spec("identification.filtered_derivatives", "H6",
             identification.filtered_derivatives,
             lambda: dict(q=np.sin(2 * t), tau=np.cos(2 * t), rate=100.0),
             {"q": "angles", "tau": "angles", "rate": "positive", "cutoff": "positive"}))
    add(Spec("identification.latency_damping", "H6", identification.latency_damping,
             lambda: dict(g_hat=2.0, rate=200.0, delay_steps=1),
             {"g_hat": "angle", "rate": "positive", "delay_steps": "count"}))
    add(Spec("clock_game.clock_targets", "H6", clock_game.clock_targets,
             lambda: dict(n_targets=8, amplitude=0.5),
             {"n_targets": "count", "amplitude": "angle"}))
    add(Spec("clock_game.min_jerk", "H6", clock_game.min_jerk,
             lambda: dict(tau=np.linspace(0, 1, 11)), {"tau": "angles"}))
    add(Spec("clock_game.ClockGame", "H6", clock_game.ClockGame,
             lambda: dict(n_targets=8, rate=100.0),
             {"n_targets": "count", "rate": "positive", "movement_time": "positive"}))
    add(Spec("clock_game.loaded_torsion", "H6", clock_game.loaded_torsion,
             lambda: dict(n=clock_game.clock_targets(), t_pref=np.zeros(8),
                          stiffness_ratio=0.5),
             {"n": "points", "t_pref": "angles", "stiffness_ratio": "angle"}))
    add(Spec("torque_tables.spread_over_seeds", "H6", torque_tables.spread_over_seeds,
             lambda: dict(values=[1.0, 2.0, 3.0]), {"values": "angles"}))
    add(Spec("torque_tables.torque_statistics", "H6", torque_tables.torque_statistics,
             lambda: dict(tau=np.sin(np.linspace(0, 6, 50))), {"tau": "angles"}))
    add(Spec("torque_tables.ps_task_plan", "H6", torque_tables.ps_task_plan,
             lambda: dict(amplitude=0.6, movement_time=0.5, rate=200.0),
             {"amplitude": "angle", "movement_time": "positive", "rate": "positive",
              "n_pairs": "count"}))
    # ---- humans, mocap clusters and Vicon ---------------------------------------------------
    add(Spec("mocap.read_vicon_csv", "H3", vicon.read_vicon_csv,
             lambda: dict(path="vicon.csv"), {"path": "path"}, names={"path": ("file", ".csv")}))
    ref = np.array([[0.0, 0, 0], [0.1, 0, 0], [0, 0.08, 0], [0, 0, 0.05]])
    add(Spec("clusters.rigid_fit", "H3", clusters.rigid_fit,
             lambda: dict(reference=ref, observed=ref[None] + [0.3, 0.2, 0.1]),
             {"reference": "points"},
             names={"reference": ("observed",)},
             documented={("reference", "nan"): (
                 "NaN leaves that marker out of the fit (three remain: a finite pose)",
                 lambda bad, out: bool(np.all(np.isfinite(out[0]))))}))
    add(Spec("clusters.fit_cluster", "H3", clusters.fit_cluster,
             lambda: dict(recording=_cluster_recording(), calibration=_calibration(),
                          threshold=0.005),
             {"threshold": "tolerance", "recording": "object", "calibration": "object"}))
    add(Spec("clusters.calibrate_cluster", "H3", clusters.calibrate_cluster,
             lambda: dict(static=_cluster_recording(), name="arm",
                          markers=["C1", "C2", "C3", "C4"]),
             {"static": "object", "name": "text"}))
    add(Spec("humans.parse_trial_name", "H8", humans.parse_trial_name,
             lambda: dict(name="ADL003DR2"), {"name": "trial name"}))
    add(Spec("humans.read_trial", "H8", humans.read_trial, lambda: dict(path="t.csv"),
             {"path": "path"}, names={"path": ("file", ".csv")}))
    # ---- drawing ---------------------------------------------------------------------------
    add(Spec("drawing.FigureRequest", "H4", drawing.FigureRequest,
             lambda: dict(azimuth=0.0, elevation=0.3, slant=0.0, size=0.08,
                          centre=[0.1, 0.35, -0.15]),
             {"azimuth": "angle", "elevation": "angle", "slant": "angle",
              "size": "positive", "centre": "points", "side": "side"}))
    add(Spec("drawing.primed_from_st", "H4", drawing.primed_from_st,
             lambda: dict(azimuth=0.2, elevation=0.3),
             {"azimuth": "angles", "elevation": "angles"}))
    add(Spec("drawing.velocity_acceleration", "H4", drawing.velocity_acceleration,
             lambda: dict(time=_ellipse()[0], positions=_ellipse()[1]),
             {"time": "times", "positions": "points"}))
    add(Spec("drawing.simulate", "H4", drawing.simulate,
             lambda: dict(draws=2, seed=0, samples=16),
             {"draws": "count", "seed": "count", "samples": "count",
              "step_deg": "positive"}))
    # ---- third round: generators, simulations, trajectories ------------------------------
    rng = lambda: np.random.default_rng(0)  # noqa: E731
    add(Spec("identification.backdriving_plan", "H6", identification.backdriving_plan,
             lambda: dict(rng=rng(), duration=1.0, rate=100.0),
             {"rng": "generator", "duration": "positive", "rate": "positive"}))
    add(Spec("identification.simulate_static_test", "H6",
             identification.simulate_static_test, lambda: dict(rng=rng()),
             {"rng": "generator", "pd_stiffness": "positive",
              "torque_scatter": "non-negative", "encoder_noise": "non-negative"}))
    add(Spec("clock_game.simulate_trials", "H6", clock_game.simulate_trials,
             lambda: dict(subject=clock_game.PAPER_LIKE_SUBJECTS[0], rng=rng(), n_trials=1),
             {"rng": "generator", "subject": "object", "n_trials": "count",
              "robot_stiffness": "non-negative"}))
    add(Spec("clock_game.SimulatedSubject", "H6", clock_game.SimulatedSubject,
             lambda: dict(name="S", coefficients=(0.005, 0.04, -0.03, 0.35, -0.3, -0.15)),
             {"name": "text", "thickness_deg": "non-negative", "style_sd": "non-negative",
              "preference_stiffness": "non-negative", "noise_bandwidth": "positive"}))
    add(Spec("reaching.simulate_subject", "H4", reaching.simulate_subject,
             lambda: dict(subject=reaching.default_subjects(0, 1)[0], seed=0, repeats=1,
                          targets=(25, 33)),
             {"subject": "object", "seed": "count", "repeats": "count"}))
    par = lambda: drawing.SinusoidParameters(  # noqa: E731
        1.0, 0.1, 0.5, 0.1, 1.2, 0.1, 0.3, 0.1, 0.0, np.pi, 0.0)
    add(Spec("drawing.wrist_trajectory", "H4", drawing.wrist_trajectory,
             lambda: dict(params=par(), time=np.linspace(0, 1, 16), period=1.0,
                          upper_arm_length=0.3, forearm_length=0.27),
             {"params": "object", "time": "angles", "period": "positive",
              "upper_arm_length": "positive", "forearm_length": "positive"}))
    add(Spec("drawing.orientation_angles", "H4", drawing.orientation_angles,
             lambda: dict(params=par(), time=np.linspace(0, 1, 16), period=1.0),
             {"params": "object", "time": "angles", "period": "positive"}))
    add(Spec("drawing.joint_trajectory", "H4", drawing.joint_trajectory,
             lambda: dict(arm=arm(), params=par(), time=np.linspace(0, 1, 8), period=1.0),
             {"arm": "object", "params": "object", "time": "angles", "period": "positive"}))
    # ---- humans: the UE-ADL folder and subject folders -----------------------------------
    for fname in ("read_subjects", "list_subjects"):
        add(Spec(f"humans.{fname}", "H8", getattr(humans, fname),
                 lambda: dict(data_dir="ue_adl"), {"data_dir": "folder"},
                 names={"data_dir": ("folder", "ue-adl", "a_file")}))
    for fname in ("list_trials", "static_path"):
        add(Spec(f"humans.{fname}", "H8", getattr(humans, fname),
                 lambda: dict(subject_dir="ADL001"), {"subject_dir": "folder"},
                 names={"subject_dir": ("folder", "a_file", "no_such_folder")}))
    # ---- reaching analysis of simulated trials ---------------------------------------------
    def trials_and_swivels():
        tr = _trial()
        return [tr], [np.asarray(tr.swivel["measured"] if isinstance(tr.swivel, dict)
                                 else tr.swivel)]

    add(Spec("reaching.posture_differences", "H4", reaching.posture_differences,
             lambda: dict(zip(("trials", "swivels"), trials_and_swivels(), strict=True)),
             {"trials": "object", "swivels": "object", "window": "positive"}))
    add(Spec("reaching.target_postures", "H4", reaching.target_postures,
             lambda: dict(zip(("trials", "swivels"), trials_and_swivels(), strict=True)),
             {"trials": "object", "swivels": "object", "window": "positive"}))
    add(Spec("reaching.trajectory_slopes", "H4", reaching.trajectory_slopes,
             lambda: dict(trials=trials_and_swivels()[0], measured=trials_and_swivels()[1],
                          estimated=[0.9 * trials_and_swivels()[1][0]]),
             {"trials": "object", "measured": "object", "estimated": "object"}))
    add(Spec("reaching.mean_target_errors", "H4", reaching.mean_target_errors,
             lambda: dict(trials=trials_and_swivels()[0], measured=trials_and_swivels()[1],
                          estimated=[trials_and_swivels()[1][0] + 0.1]),
             {"trials": "object", "measured": "object", "estimated": "object",
              "window": "positive"}))
    return s


def _with_data(kwargs: dict) -> dict:
    """``kwargs``, or skip when the sample recordings (../shared/data) are absent."""
    import pytest

    from armposture import datasets

    folder = datasets.data_folder()  # an ARMPOSTURE_DATA that is set is used as given
    sample = datasets.SAMPLES[kwargs["name"]]
    if folder is None or not (folder / sample.path).is_file():
        pytest.skip(f"sample recording {sample.path} not found (../shared/data or "
                    "ARMPOSTURE_DATA)")
    return kwargs


def _ellipse(n: int = 64):
    t = np.linspace(0.0, 2.0, n, endpoint=False)
    p = np.stack([0.1 * np.cos(np.pi * t), 0.4 + 0.04 * np.sin(np.pi * t), 0 * t], 1)
    return t, p


def _config_file(name: str) -> str:
    return {"load_criterion_one": "criterion_one.toml",
            "load_criterion_two": "criterion_two.toml",
            "load_combined": "combined.toml"}[name]


def _viewer(arm=None, **kwargs):
    from armposture.viz import ArmViewer

    return ArmViewer(arm, serve=False, **kwargs)


@cache
def _cluster_recording():
    from armposture.mocap import Recording

    rng = np.random.default_rng(3)
    ref = np.array([[0.0, 0, 0], [0.1, 0, 0], [0, 0.08, 0], [0, 0, 0.05]]) + [0.3, 0.2, 1.0]
    n = 30
    markers = {f"C{i + 1}": ref[i] + 1e-4 * rng.normal(size=(n, 3)) for i in range(4)}
    return Recording(markers, 100.0)


@cache
def _calibration():
    from armposture.mocap import clusters

    return clusters.calibrate_cluster(_cluster_recording(), "arm", ["C1", "C2", "C3", "C4"])
