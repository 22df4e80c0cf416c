"""The wrist study: every wrist and InMotion3 result in one run, with figures and tables.

:func:`run_study` runs, in order: the gimbal identities (eq 7 and C5 = -+1/2),
the clock game hand-held and on the robot with the motors off (Figs 3, 5, 6 of
paper 000), the identification of the PS axis (paper 001 section III), the
perceived inertia under force control (section IV-A, eq 3), the torques of
Table I, the Donders surfaces of the subjects under MO, GC and FC1-FC4 (closing
the loop between the two papers) and the real recordings. It writes CSV/JSON
tables and PNG figures atomically and returns every number.
:func:`report_section` wraps it for ``armposture reproduce``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..datasets import local_folder
from ..exceptions import ArmPostureError
from ..report.section import ONE_SEED, Comparison, Progress, Section, over_seeds
from ..wrist.clock_game import (
    PAPER_LIKE_SUBJECTS,
    ClockGame,
    robot_torsional_stiffness,
    simulate_trials,
    twist_sensitivity,
)
from ..wrist.donders import donders_surface, fit_donders
from ..wrist.force_control import (
    GC,
    MO,
    TABLE_I_CONDITIONS,
    perceived_dynamics,
    perceived_inertia_theory,
)
from ..wrist.gimbals import fick_matrix, helmholtz_matrix
from ..wrist.identification import (
    ROBUSTNESS_CASES,
    filtered_derivatives,
    fit_inertia_friction,
    identify_ps_axis,
    recovery_robustness,
    simulate_backdriven_test,
)
from ..wrist.inmotion3 import CONTROL_RATE, PAPER_PS_AXIS
from ..wrist.pointing import matrix_relative_to_primary, primary_from_samples
from ..wrist.recordings import hand_in_forearm_rotvecs, read_quaternion_csv
from ..wrist.rotations import matrix_from_quat_wxyz, rotvec_from_matrix, rotvec_from_quat_wxyz
from ..wrist.torque_tables import (
    PAPER_TABLE_I,
    compare_with_paper,
    coupling_sensitivity,
    mo_to_gc_change,
    spread_over_seeds,
    torque_table,
)
from ._output import csv_text, pyplot, save_figure, write_json, write_text

__all__ = ["run_study", "report_section", "real_data_results", "default_data_dir"]

COEFS = ("C1", "C2", "C3", "C4", "C5", "C6")

#: What each figure of the study shows and what to look at (the report's captions).
FIGURE_CAPTIONS: dict[str, str] = {
    "wrist_fig3_trial.png": (
        "Fig 3 (cf. paper 000): one SIMULATED hand-held clock-game trial. Crosses: the "
        "rotation vectors r = tan(theta/2) axis of the hand, one per sample; circles: the "
        "pointing vectors; green: the fitted Donders surface r_x = f(r_y, r_z). Look for the "
        "crosses lying on a thin curved sheet: its thickness (title) is the scatter off the "
        "surface, 1-3 deg for a real subject."),
    "wrist_fig5_hand_held.png": (
        "Fig 5 (cf. paper 000): Donders surfaces of 4 trials (colours) for each SIMULATED "
        "subject, hand-held. Top: the surfaces (torsion r_x over r_y, r_z, in deg); bottom: "
        "their six coefficients C1-C6. Dotted lines: C5 = -1/2 (Fick gimbal) and +1/2 "
        "(Helmholtz gimbal). Look for each subject keeping a personal surface across trials, "
        "of either twist sign."),
    "wrist_fig6_robot_motors_off.png": (
        "Fig 6 (cf. paper 000): the same SIMULATED subjects attached to the InMotion3 with "
        "the motors off (MO). Dotted lines: C5 = -1/2 (Fick) and +1/2 (Helmholtz). Look for "
        "C5 moving toward +1/2: the robot's gimbal makes every subject Helmholtz-like."),
    "wrist_twist_by_condition.png": (
        "Twist C5 of the Donders surface (mean over trials) per SIMULATED subject and robot "
        "condition: hand-held, motors off (MO), gravity compensation (GC) and force control "
        "(FC1-FC4). Dotted line: C5 = +1/2, the Helmholtz gimbal. Look for motors off "
        "(MO) pulling C5 toward +1/2, and gravity compensation and force control taking "
        "most of that pull away."),
    "wrist_table_I.png": (
        "Table I (paper 001) as bars: peak (left) and mean (right) PS interaction torque "
        "|tau_sens^PS| per condition, for the PS-only task (blue) and the 3-DOF task (orange); "
        "solid: the SIMULATED robot and subject, pale: the paper's measurements. Look for "
        "the torque falling from MO to FC4 in both, and where solid and pale bars part."),
    "wrist_kw_sensitivity.png": (
        "Sensitivity of the loading model: mean C5 against its free parameter K_w (the "
        "stiffness of the subject's torsion preference, log scale), per condition, error "
        "bars one SD over trials. Dashed grey: our default K_w = 0.3 N m/rad; dotted: C5 = "
        "+1/2 (Helmholtz). Look at how far the robot conditions' C5 moves with K_w: this "
        "parameter is our choice, not the paper's."),
    "wrist_coupling_sensitivity.png": (
        "Table I against the size of the AA/FE coupling (fraction of the PS terms g_PS, B_PS; "
        "0.1 is our reading of the paper's 'one order of magnitude'), mean over seeds, error "
        "bars one SD over seeds. Left: the MO -> GC change of the 3-DOF peak (solid) and mean "
        "(dashed); markers: levers l of the distal centre of mass at a fixed gravity moment, "
        "dotted: at a fixed mass (moment proportional to l); grey lines: the paper's -5.6 % and "
        "-5.4 %, band: +-15 points around -5.6 %. Middle, right: the 3-DOF peak and mean per "
        "condition (lever 0.1 m), dotted: the paper's. Look at which trends keep their sign "
        "over the plausible range of the coupling."),
}

#: Seeds of the Table I MO -> GC statistic and of the coupling sensitivity (from the
#: study's seed on).
N_TABLE_I_SEEDS = 4

#: Seeds of the rows whose spread over seeds the study adds at a small cost (the clock
#: game's |C4|, |C6|, the perceived inertia, the recovery robustness, the K_w curve and,
#: in quick runs, the force-control cells of Table I), from the study's seed on.
N_SPREAD_SEEDS = 3


#: The real recordings the study reads, relative to the data folder.
REAL_RECORDINGS = ("kineticstoolkit/kinematics_racing_propulsion.c3d", "rotations/drill.csv")


def default_data_dir() -> Path | None:
    """``$ARMPOSTURE_DATA`` or ``<repo>/../shared/data`` if it exists, else None."""
    env = local_folder()  # the one place that reads ARMPOSTURE_DATA
    path = env if env is not None else Path(__file__).resolve().parents[4] / "shared" / "data"
    return path if path.is_dir() else None


def _csv_text(header, rows) -> str:
    return csv_text(rows, header, float_format=".6g", lineterminator="\n")


def _note(progress: Progress | None, msg: str) -> None:
    if progress is not None:
        progress(msg)


def real_data_results(data_dir: Path) -> dict:
    """Donders fits of the real recordings (racing propulsion, drill postures).

    Args:
        data_dir: the folder of the shared recordings.

    Returns:
        ``{"racing": {...}, "drill": [ {...}, ... ], "drill_rows": int,
        "drill_missing": int}``; entries absent when their file is.
    """
    out: dict = {}
    racing = data_dir / REAL_RECORDINGS[0]
    if racing.is_file():
        h = hand_in_forearm_rotvecs(racing, "R")
        fit = fit_donders(h.rotvec)
        fit_deg = fit_donders(h.rotvec, degrees=True)
        ang = np.degrees(2 * np.arctan(np.linalg.norm(h.rotvec, axis=1)))
        # Variant: x along the direction of least spread of the rotation vectors (the
        # normal of their best plane, how the oculomotor literature finds the primary
        # direction); rotation vectors change frame as vectors (r' = Q r).
        _, _, vt = np.linalg.svd(h.rotvec - h.rotvec.mean(0), full_matrices=False)
        Q = vt[::-1]
        Q = Q * np.sign(np.linalg.det(Q))
        fit_pca = fit_donders(h.rotvec @ Q.T)
        out["racing"] = {
            "coefficients_least_spread_x": fit_pca.coefficients.tolist(),
            "thickness_least_spread_x": float(fit_pca.thickness),
            "least_spread_axis_in_forearm": Q[0].tolist(),
            "rotation_sd_deg_xyz": np.degrees(
                np.std(2 * np.arctan(np.linalg.norm(h.rotvec, axis=1, keepdims=True))
                       * h.rotvec / np.maximum(np.linalg.norm(h.rotvec, axis=1,
                                                              keepdims=True), 1e-300), axis=0)
            ).tolist(),
            "n_frames": h.n_frames,
            "n_missing": h.n_missing,
            "max_angle_deg": float(ang.max()),
            "coefficients": fit.coefficients.tolist(),
            "thickness": float(fit.thickness),
            "coefficients_deg_form": fit_deg.coefficients.tolist(),
            "thickness_deg_form": float(fit_deg.thickness),
        }
    drill = data_dir / REAL_RECORDINGS[1]
    if drill.is_file():
        tab = read_quaternion_csv(drill)
        out["drill_rows"] = tab.n_rows
        out["drill_missing"] = len(tab.missing_rows)
        res = []
        for joint in ("Wrist", "Elbow", "Shoulder"):
            for subj in sorted(set(tab.keys["Subject"]), key=int):
                sel = (tab.keys["Subject"] == subj) & (tab.keys["Joint"] == joint)
                entry: dict[str, Any] = {"joint": joint, "subject": int(subj),
                                         "n": int(sel.sum())}
                try:
                    if sel.sum() <= 6:
                        fit_donders(np.zeros((int(sel.sum()), 3)))  # raises, with the count
                    # Reset to the primary position, here the mean posture of the
                    # subject's joint (the data's own reference frame is kept as the
                    # fixed frame): R_rel = R_p^T R.
                    R = matrix_from_quat_wxyz(tab.quat_wxyz[sel])
                    R_rel = matrix_relative_to_primary(R, primary_from_samples(R))
                    r = rotvec_from_matrix(R_rel)
                    entry["max_angle_as_given_deg"] = float(np.degrees(
                        2 * np.arctan(np.linalg.norm(rotvec_from_quat_wxyz(tab.quat_wxyz[sel]),
                                                     axis=1))).max())
                    fit = fit_donders(r)
                    entry.update(
                        coefficients=fit.coefficients.tolist(),
                        thickness=float(fit.thickness),
                        thickness_deg_form=float(fit_donders(r, degrees=True).thickness),
                        max_angle_deg=float(
                            np.degrees(2 * np.arctan(np.linalg.norm(r, axis=1))).max()
                        ),
                    )
                except ArmPostureError as exc:  # too few or degenerate samples: reported per fit
                    entry["error"] = f"{type(exc).__name__}: {exc}"
                res.append(entry)
        out["drill"] = res
    return out


def run_study(
    out_dir, *, quick: bool = False, seed: int = 0, progress: Progress | None = None,
    data_dir: Path | None = None, figures: bool = True,
) -> dict:
    """Run the whole wrist study and write its tables and figures in ``out_dir``.

    Args:
        out_dir: output folder (created).
        quick: small settings (a few seconds).
        seed: seed of every random generator of the study.
        progress: callback for progress messages.
        data_dir: folder of the real recordings (default :func:`default_data_dir`;
            the real-data part is skipped, and said so, when absent).
        figures: write the PNG figures.

    Returns:
        A dictionary of every number of the study (also written as
        ``wrist_results.json``).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    res: dict = {"quick": quick, "seed": seed}
    files: dict[str, str] = {}

    # 1. Gimbals.
    _note(progress, "wrist: gimbal identities")
    rng = np.random.default_rng(seed)
    v, h = rng.uniform(-0.6, 0.6, (2, 2000))
    for name, M in (("fick", fick_matrix), ("helmholtz", helmholtz_matrix)):
        fit = fit_donders(rotvec_from_matrix(M(v, h)))
        res[f"{name}_C5"] = float(fit.coefficients[4])
        res[f"{name}_max_other"] = float(np.abs(np.delete(fit.coefficients, 4)).max())
        res[f"{name}_thickness"] = float(fit.thickness)

    # 2. Clock game, hand-held and robot with motors off.
    _note(progress, "wrist: clock game, hand-held and robot (motors off)")
    conds = {"hand-held": None, **{c.name: c for c in TABLE_I_CONDITIONS}}
    k_r = {
        name: robot_torsional_stiffness(None if c is None else perceived_dynamics(c))
        for name, c in conds.items()
    }
    res["robot_stiffness"] = k_r

    def clock_session(s: int, si: int, name: str) -> dict[str, np.ndarray]:
        """Subject ``si``'s trials under ``name`` (number ``c`` in ``conds``) at seed ``s``.

        The draws are ``default_rng([s, si, c])``; hand-held at 100 Hz, robot at 200 Hz.
        """
        game = ClockGame() if name == "hand-held" else ClockGame(rate=CONTROL_RATE)
        rng = np.random.default_rng([s, si, list(conds).index(name)])
        return simulate_trials(PAPER_LIKE_SUBJECTS[si], rng, robot_stiffness=k_r[name],
                               game=game)

    clock_rows, sessions = [], {}
    for si, subj in enumerate(PAPER_LIKE_SUBJECTS):
        for name in conds:
            sim = clock_session(seed, si, name)
            fit = fit_donders(sim["rotvec"])
            fit_deg = fit_donders(sim["rotvec"], degrees=True)
            sessions[(subj.name, name)] = (sim, fit)
            for t in range(fit.coefficients.shape[0]):
                clock_rows.append(
                    [subj.name, name, t + 1, *map(float, fit.coefficients[t]),
                     float(fit.thickness[t]), float(np.degrees(fit.thickness[t])),
                     float(fit_deg.thickness[t])]
                )
    files["wrist_donders_clock_game.csv"] = _csv_text(
        ["subject", "condition", "trial", *COEFS, "thickness", "thickness_deg_paper",
         "thickness_deg_footnote1"], clock_rows,
    )
    summary = {}
    for name in conds:
        C = np.array([r[3:9] for r in clock_rows if r[1] == name])
        th = np.array([r[10] for r in clock_rows if r[1] == name])
        summary[name] = {
            "C4_mean": float(C[:, 3].mean()), "C5_mean": float(C[:, 4].mean()),
            "C5_min": float(C[:, 4].min()), "C5_max": float(C[:, 4].max()),
            "C6_mean": float(C[:, 5].mean()),
            "C4_abs_mean": float(np.abs(C[:, 3]).mean()),
            "C6_abs_mean": float(np.abs(C[:, 5]).mean()),
            "C5_between_subject_sd": float(
                np.std([C[i * 4:(i + 1) * 4, 4].mean() for i in range(len(PAPER_LIKE_SUBJECTS))])
            ),
            "thickness_deg_mean": float(th.mean()),
        }
    # Distance of each condition's surfaces from the subject's own (hand-held) surfaces:
    # RMS over the disk of the 30-degree targets of the difference of eq 9 [deg of r units].
    g = np.linspace(-1, 1, 21) * np.tan(np.radians(15.0))
    Y, Z = np.meshgrid(g, g)
    disk = Y**2 + Z**2 <= np.tan(np.radians(15.0)) ** 2
    for name in conds:
        d = []
        for subj in PAPER_LIKE_SUBJECTS:
            own = sessions[(subj.name, "hand-held")][1].coefficients.mean(axis=0)
            cur = sessions[(subj.name, name)][1].coefficients.mean(axis=0)
            diff = donders_surface(cur, Y[disk], Z[disk]) - donders_surface(own, Y[disk], Z[disk])
            d.append(np.sqrt(np.mean(diff**2)))
        summary[name]["surface_distance_from_hand_held_deg"] = float(np.degrees(np.mean(d)))
    res["clock_game"] = summary
    # |C4|, |C6| hand-held and motors off over seeds: the same draws the loop above makes
    # for a seed (clock_session), for those two conditions only.
    spread_seeds = list(range(seed, seed + N_SPREAD_SEEDS))
    res["clock_game_seeds"] = {"seeds": spread_seeds, **{
        name: {"C4_abs_mean": [summary[name]["C4_abs_mean"]],
               "C6_abs_mean": [summary[name]["C6_abs_mean"]]} for name in ("hand-held", "MO")}}
    for s in spread_seeds[1:]:
        for name in ("hand-held", "MO"):
            c46 = [fit_donders(clock_session(s, si, name)["rotvec"]).coefficients[:, [3, 5]]
                   for si in range(len(PAPER_LIKE_SUBJECTS))]
            c46_abs = np.abs(np.concatenate(c46)).mean(axis=0)
            res["clock_game_seeds"][name]["C4_abs_mean"].append(float(c46_abs[0]))
            res["clock_game_seeds"][name]["C6_abs_mean"].append(float(c46_abs[1]))

    # 3. Identification.
    _note(progress, "wrist: parameter recovery of the simulated PS axis (truth: paper values)")
    # The study's seed and the next ones (the report gives the mean and spread).
    ident_seeds = list(range(seed, seed + N_TABLE_I_SEEDS))
    idents = [identify_ps_axis(np.random.default_rng([s, 100]), n_trials=2 if quick else 5,
                               duration=5.0 if quick else 10.0) for s in ident_seeds]
    ident = idents[0]
    truth = PAPER_PS_AXIS
    res["identification"] = {
        "g_PS": ident.gravity, "b_PS": ident.damping, "b_PS_raw": ident.damping_raw,
        "B_PS": ident.inertia, "tau_0": ident.offset,
        "tau_0_error_pct": 100 * (ident.offset / truth.offset - 1),
        "g_PS_error_pct": 100 * (ident.gravity / truth.gravity - 1),
        "b_PS_error_pct": 100 * (ident.damping / truth.damping - 1),
        "b_PS_raw_error_pct": 100 * (ident.damping_raw / truth.damping - 1),
        "B_PS_error_pct": 100 * (ident.inertia / truth.inertia - 1),
        "gravity_r2_mean": float(np.mean([f.r2 for f in ident.gravity_fits])),
        "gc_r2_mean": float(np.mean([f.r2 for f in ident.gc_fits])),
    }
    idr = res["identification"]
    res["identification_seeds"] = {
        "seeds": ident_seeds,
        **{k: [getattr(i, attr) for i in idents] for k, attr in (
            ("g_PS", "gravity"), ("b_PS", "damping"), ("B_PS", "inertia"),
            ("tau_0", "offset"))}}
    files["wrist_identification.csv"] = _csv_text(
        ["parameter (parameter recovery: simulated robot, truth = paper values)",
         "true_simulated", "recovered", "error_pct", "paper"],
        [["g_PS [N m]", truth.gravity, ident.gravity, idr["g_PS_error_pct"], "2.254 +- 0.009"],
         ["b_PS [N m s/rad] (latency-corrected)", truth.damping, ident.damping,
          idr["b_PS_error_pct"], "0.055 +- 0.005"],
         ["b_PS [N m s/rad] (raw eq 7)", truth.damping, ident.damping_raw,
          idr["b_PS_raw_error_pct"], "0.055 +- 0.005"],
         ["B_PS [kg m^2]", truth.inertia, ident.inertia, idr["B_PS_error_pct"],
          "0.012 +- 0.001"],
         ["tau_0 [N m] (+ load-cell offset)", truth.offset, ident.offset,
          idr["tau_0_error_pct"], "0.219 +- 0.049"]],
    )
    # 3b. Robustness of the recovery: noise, latency, friction the model lacks.
    _note(progress, "wrist: recovery robustness (noise, latency, unmodelled friction)")
    cases = ROBUSTNESS_CASES if not quick else {
        k: ROBUSTNESS_CASES[k] for k in list(ROBUSTNESS_CASES)[:1] + [
            "delay 3 samples, correction assumes 1", "Coulomb 0.1 N m (not modelled)"]}
    rob = recovery_robustness(tuple(spread_seeds), cases=cases,
                              n_trials=2 if quick else 5, duration=5.0 if quick else 10.0)
    res["recovery_robustness"] = rob
    names = ("gravity", "damping", "damping_raw", "inertia", "offset")
    files["wrist_recovery_robustness.csv"] = _csv_text(
        ["case", "seeds", *[f"{n}_{k}" for n in names
                            for k in ("error_pct", "max_abs_error_pct")]],
        [[r["case"], r["seeds"], *[r[f"{n}_{k}"] for n in names
                                    for k in ("error_pct", "max_abs_error_pct")]]
         for r in rob],
    )

    # 4. Perceived inertia under force control.
    _note(progress, "wrist: perceived inertia under force control")
    pi_rows = []
    n_tests, test_duration = (1, 5.0) if quick else (5, 10.0)
    for cond in TABLE_I_CONDITIONS[2:]:
        fits = _backdriven_fits(seed, cond, ident.parameters, n_tests, test_duration)
        B = float(np.mean([f.inertia for f in fits]))
        B_sd = float(np.std([f.inertia for f in fits], ddof=1)) if len(fits) > 1 else 0.0
        if cond.force_gain is None:  # TABLE_I_CONDITIONS[2:] are the force-control ones
            raise ArmPostureError(f"condition {cond.name} has no force gain.")
        theory = perceived_inertia_theory(cond.force_gain, truth.inertia, ident.inertia)
        pi_rows.append([cond.name, cond.force_gain, theory, B, 100 * (B / theory - 1),
                        float(np.mean([f.damping for f in fits])),
                        100 * (B / truth.inertia - 1), B_sd, len(fits)])
    res["perceived_inertia"] = {
        r[0]: {"K_P": r[1], "theory": r[2], "simulated": r[3], "deviation_pct": r[4],
               "damping": r[5], "reduction_pct": r[6], "simulated_sd": r[7], "tests": r[8]}
        for r in pi_rows
    }
    # FC3 (the row the report compares) over seeds, each seed with its own recovered
    # estimates (the identification's seeds above).
    fc3 = next(c for c in TABLE_I_CONDITIONS if c.name == "FC3")
    res["perceived_inertia_seeds"] = {
        "seeds": spread_seeds, "tests_per_seed": n_tests,
        "FC3": [res["perceived_inertia"]["FC3"]["simulated"], *(
            float(np.mean([f.inertia for f in _backdriven_fits(
                s, fc3, idents[s - seed].parameters, n_tests, test_duration)]))
            for s in spread_seeds[1:])]}
    files["wrist_perceived_inertia.csv"] = _csv_text(
        ["condition", "K_P", "theory_eq3", "simulated", "deviation_pct", "perceived_damping",
         "change_vs_B_PS_pct", "simulated_sd_over_tests", "tests"], pi_rows,
    )

    # 5. Table I.
    _note(progress, "wrist: Table I (MO, GC, FC1-FC4)")
    rows = torque_table(np.random.default_rng([seed, 300]), n_pairs=1 if quick else 3,
                        n_targets=4 if quick else 8)
    t_rows = []
    for r in rows:
        p = PAPER_TABLE_I[r.condition]
        t_rows.append([r.condition, *r.peak_ps, *r.peak_3dof, *r.mean_ps, *r.mean_3dof,
                       *(x for pair in p for x in pair)])
    res["table_I"] = {
        r.condition: {"peak_ps": r.peak_ps, "peak_3dof": r.peak_3dof, "mean_ps": r.mean_ps,
                      "mean_3dof": r.mean_3dof} for r in rows
    }
    files["wrist_table_I.csv"] = _csv_text(
        ["condition", "peak_ps", "peak_ps_sd", "peak_3dof", "peak_3dof_sd", "mean_ps",
         "mean_ps_sd", "mean_3dof", "mean_3dof_sd", "paper_peak_ps", "paper_peak_ps_sd",
         "paper_peak_3dof", "paper_peak_3dof_sd", "paper_mean_ps", "paper_mean_ps_sd",
         "paper_mean_3dof", "paper_mean_3dof_sd"], t_rows,
    )
    cells = compare_with_paper(rows)
    res["table_I_cells"] = [c.__dict__ for c in cells]
    files["wrist_table_I_cells.csv"] = _csv_text(
        ["condition", "column", "model", "model_sd", "paper", "paper_sd", "difference",
         "relative_pct"],
        [[c.condition, c.column, c.model, c.model_sd, c.paper, c.paper_sd, c.difference,
          c.relative_pct] for c in cells],
    )
    res["table_I_mo_to_gc_pct"] = {"model": mo_to_gc_change(rows), "paper": mo_to_gc_change()}

    # 5a. The MO -> GC change over seeds, and the AA/FE coupling's size and lever.
    _note(progress, f"wrist: Table I MO -> GC over {N_TABLE_I_SEEDS} seeds, AA/FE coupling "
                    "sensitivity")
    seeds = tuple(range(seed, seed + N_TABLE_I_SEEDS))
    if quick:
        cs = coupling_sensitivity(seeds, levers=(0.1,), holds=("moment",), conditions=(MO, GC),
                                  n_pairs=1, n_targets=4)
    else:
        cs = coupling_sensitivity(seeds)
    res["table_I_mo_to_gc_seeds"] = _mo_to_gc_seeds(cs, quick)
    # every Table I cell the sensitivity ran, over its seeds, at the default coupling
    # (seed 0 has the draws of the study's own Table I)
    a, b = cs.scales.index(0.1), cs.levers.index(0.1)
    res["table_I_cells_seeds"] = {
        "seeds": list(cs.seeds),
        **{f"{cond}_{col}": [float(x) for x in cs.cell(cond, col)[:, a, b]]
           for cond in cs.conditions for col in ("peak_ps", "peak_3dof", "mean_ps",
                                                 "mean_3dof")}}
    if quick:  # the quick sensitivity runs MO and GC only: the FC cells from the next seeds
        fc = tuple(c for c in TABLE_I_CONDITIONS if c.name not in cs.conditions)
        cs_fc = coupling_sensitivity(spread_seeds[1:], scales=(0.1,), levers=(0.1,),
                                     holds=("moment",), conditions=fc, n_pairs=1, n_targets=4)
        first = {(c.condition, c.column): c.model for c in cells}
        res["table_I_cells_seeds"].update({
            f"{cond}_{col}": [float(first[(cond, col)]),
                              *(float(x) for x in cs_fc.cell(cond, col)[:, 0, 0])]
            for cond in cs_fc.conditions for col in ("peak_ps", "peak_3dof", "mean_ps",
                                                     "mean_3dof")})
    files["wrist_table_I_mo_to_gc_seeds.csv"] = _csv_text(
        ["seed", "peak_3dof_change_pct", "mean_3dof_change_pct", "paper_peak_3dof_pct",
         "paper_mean_3dof_pct", "quick"],
        [[sd_, pk, mn, res["table_I_mo_to_gc_pct"]["paper"]["peak_3dof"],
          res["table_I_mo_to_gc_pct"]["paper"]["mean_3dof"], quick]
         for sd_, pk, mn in zip(seeds, res["table_I_mo_to_gc_seeds"]["peak_3dof"]["values"],
                                res["table_I_mo_to_gc_seeds"]["mean_3dof"]["values"],
                                strict=True)],
    )
    res["coupling_sensitivity"], sens_rows = _coupling_rows(cs)
    files["wrist_coupling_sensitivity.csv"] = _csv_text(
        ["hold", "scale_of_PS_terms", "lever_m", "quantity", "condition", "mean_over_seeds",
         "sd_over_seeds", "min", "max", "n_seeds", "paper"], sens_rows)

    # 5b. The loading model's free parameter K_w.
    _note(progress, "wrist: C5 against the free parameter K_w of the loading model")
    kw_values = (0.1, 0.3, 1.0) if quick else (0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 3.0)
    sens = twist_sensitivity(kw_values, {n: k_r[n] for n in ("hand-held", "MO", "GC", "FC3")},
                             seed=seed, n_trials=2 if quick else 4)
    res["kw_sensitivity"] = {k: np.asarray(v).tolist() for k, v in sens.items()}
    # the motors-off curve over seeds (the next seeds run MO alone, so their draws are
    # default_rng([seed, subject, 0]))
    res["kw_sensitivity_seeds"] = {"seeds": spread_seeds, "MO": [sens["MO"].tolist(), *(
        twist_sensitivity(kw_values, {"MO": k_r["MO"]}, seed=s,
                          n_trials=2 if quick else 4)["MO"].tolist()
        for s in spread_seeds[1:])]}
    files["wrist_kw_sensitivity.csv"] = _csv_text(
        ["K_w [N m/rad]", "C5 hand-held", "C5 MO", "C5 GC", "C5 FC3", "K_r/K_w MO"],
        [[float(kw), float(sens["hand-held"][i]), float(sens["MO"][i]), float(sens["GC"][i]),
          float(sens["FC3"][i]), float(k_r["MO"] / kw)] for i, kw in enumerate(kw_values)],
    )

    # 6. Real data.
    data_dir = data_dir if data_dir is not None else default_data_dir()
    if data_dir is not None:
        _note(progress, "wrist: real recordings")
        real = real_data_results(Path(data_dir))
        res["real_data"] = real or None  # a folder without the recordings: no table
        real_rows = []
        if "racing" in real:
            rc = real["racing"]
            real_rows.append(["racing propulsion, right hand in forearm", rc["n_frames"] -
                              rc["n_missing"], rc["n_missing"], *rc["coefficients"],
                              rc["thickness"], rc["thickness_deg_form"], rc["max_angle_deg"]])
        for e in real.get("drill", []):
            label = f"drill {e['joint']} subject {e['subject']}"
            if "error" in e:
                real_rows.append([label, e["n"], "", *[""] * 6, "", "", e["error"]])
            else:
                real_rows.append([label, e["n"], "", *e["coefficients"], e["thickness"],
                                  e["thickness_deg_form"], e["max_angle_deg"]])
        if real_rows:
            files["wrist_real_data.csv"] = _csv_text(
                ["recording", "n_used", "n_missing", *COEFS, "thickness",
                 "thickness_deg_footnote1", "max_angle_deg_or_error"], real_rows,
            )
    else:
        res["real_data"] = None

    for name, text in files.items():
        write_text(out / name, text)
    write_json(out / "wrist_results.json", res)
    res["files"] = sorted(files) + ["wrist_results.json"]
    if figures:
        _note(progress, "wrist: figures")
        res["figures"] = _figures(out, sessions, summary, res)
    return res


def _backdriven_fits(seed: int, cond, estimates, n_tests: int, duration: float) -> list:
    """Inertia-friction fits of ``n_tests`` simulated back-driving tests under ``cond``.

    Test ``k`` draws from ``default_rng([seed, 200, k])``; ``estimates`` are the
    controller's (recovered) PS parameters; ``duration`` [s] is each test's length.
    """
    fits = []
    for k in range(n_tests):
        sim = simulate_backdriven_test(np.random.default_rng([seed, 200, k]), cond,
                                       estimates=estimates, duration=duration)
        _, qd, qdd, tau = filtered_derivatives(sim.q_measured, sim.tau_sensed, CONTROL_RATE)
        edge = int(CONTROL_RATE)  # drop the filter's edge transients (1 s each side)
        fits.append(fit_inertia_friction(tau[edge:-edge], qd[edge:-edge], qdd[edge:-edge]))
    return fits


def _trial_range(summary: dict) -> str:
    """The spread of a condition's C5 over its trials (one seed)."""
    n = len(PAPER_LIKE_SUBJECTS) * 4
    return (f"min to max over the {n} trials ({len(PAPER_LIKE_SUBJECTS)} subjects x 4, one "
            f"seed): {summary['C5_min']:+.3f} to {summary['C5_max']:+.3f}")


def _table_I_why(condition: str, column: str, tau_0: float) -> str:
    """What sets a Table I cell of the model (a specific cause, for the report)."""
    gains = {c.name: c.force_gain for c in TABLE_I_CONDITIONS}
    gain = gains.get(condition)
    if column.startswith("mean") and gain is not None:
        floor = PAPER_PS_AXIS.offset / (PAPER_PS_AXIS.inertia * gain)
        return (f"under force control the residual torque tau_0 of eq 7, which eq 5 does not "
                f"compensate, is divided by B_hat K_P: a floor of {floor:.3f} N m under the "
                "mean; the paper's FC rows look as if less of tau_0 remained under force "
                "control (section IV-A measured tau_0 = -0.059 +- 0.043 N m under FC3, of "
                "the other sign: not explained)")
    if column.startswith("mean") and condition == "GC":
        return (f"gravity compensation leaves the residual torque tau_0 = "
                f"{PAPER_PS_AXIS.offset:.3f} N m of eq 7 (recovered {tau_0:.3f}), felt whole: "
                "the model's mean cannot fall below it, the paper's does")
    if column == "peak_3dof" and gain is not None:
        return ("the AA/FE coupling into the sensed PS torque (0.1 of g_PS and B_PS, our "
                "reading of the paper's 'one order of magnitude') adds to every 3-DOF peak; "
                "no single size of it fits the MO, GC and FC peaks together "
                "(wrist_coupling_sensitivity.csv)")
    if condition == "MO":
        return ("motors off: the subject back-drives the whole PS dynamics (gravity g_PS "
                "sin q, inertia, friction and tau_0); the simulated PS task (0.6 rad in "
                "0.5 s, +-10 % per subject) and clock game are ours, the paper gives the "
                "tasks, not these amplitudes and speeds")
    return ("the simulated tasks (PS: 0.6 rad in 0.5 s, +-10 % per subject; the clock game "
            "with the subjects' Donders styles) through eqs 1-5 with tau_0 and the AA/FE "
            "coupling; the paper gives the tasks, not these amplitudes and speeds")


def _robustness_why(case: str) -> str:
    """What moves the recovered parameters in one case of the robustness study."""
    offset = ("tau_0 also takes the simulated load-cell offset (SD 0.05 N m), which eq 7's "
              "constant term cannot tell from it")
    if case.startswith("baseline"):
        return f"{offset}; g, b and B come back within a few percent"
    if "correction assumes" in case:
        return ("the gravity compensation lags the angle by the controller delay plus half a "
                "sample, which reads as a damping g_hat (delay + 1/2) / rate; the correction "
                "removes one sample of it while the simulated loop has three, so b keeps "
                "the other two")
    if case.startswith("delay"):
        return (f"the latency correction knows this delay, so b is corrected; {offset}")
    if "Stribeck" in case:
        return ("eq 7 has no dry friction: the Coulomb part is absorbed by the viscous b, "
                "the Stribeck peak changes little because the back-driving oscillations "
                "rarely stop")
    if case.startswith("Coulomb"):
        return ("eq 7 has no Coulomb term: the dry friction, which opposes the velocity, is "
                "absorbed by the viscous damping b")
    if case.startswith("load-cell noise"):
        return (f"noise on the sensed torque averages out in the regressions of eqs 6-7; "
                f"{offset}")
    if case.startswith("encoder noise"):
        return ("noise on the angle is amplified in the filtered velocity and acceleration, "
                "the regressors of eq 7, which flattens the fit of b and B")
    if case.startswith("static-hold"):
        return ("the scatter of the static holds enters the fit of g_PS sin q + tau_0 "
                "(Fig 6) directly")
    return f"a disturbance outside eq 7's model; {offset}"


def _mo_to_gc_seeds(cs, quick: bool) -> dict:
    """The MO -> GC change of the 3-DOF columns over seeds at the default coupling."""
    a, b = cs.scales.index(0.1), cs.levers.index(0.1)
    paper = mo_to_gc_change()
    out: dict = {"seeds": list(cs.seeds), "quick": quick}
    for col in ("peak_3dof", "mean_3dof"):
        sp = spread_over_seeds(cs.mo_to_gc_change(col)[:, a, b])
        out[col] = {"values": list(sp.values), "mean": sp.mean, "sd": sp.sd, "min": sp.low,
                    "max": sp.high, "paper": paper[col],
                    "mean_minus_paper": sp.mean - paper[col],
                    "within_15_points_on_mean": bool(abs(sp.mean - paper[col]) <= 15.0),
                    "seeds_within_15_points": int(np.sum(
                        np.abs(np.asarray(sp.values) - paper[col]) <= 15.0))}
    return out


def _coupling_rows(cs) -> tuple[dict, list]:
    """JSON summary and CSV rows of a :class:`CouplingSensitivity` (3-DOF columns)."""
    paper = mo_to_gc_change()
    rows, summary = [], {"scales": list(cs.scales), "levers": list(cs.levers),
                         "holds": list(cs.holds), "seeds": list(cs.seeds),
                         "conditions": list(cs.conditions)}

    def add(values, key: str, h, quantity: str, cond: str, paper_value) -> None:
        """Mean/SD over the seeds of ``values`` (seeds, scales, levers) and its CSV rows."""
        summary[f"{key}_mean"] = values.mean(axis=0).tolist()
        summary[f"{key}_sd"] = (values.std(axis=0, ddof=1) if len(cs.seeds) > 1
                                else 0 * values[0]).tolist()
        for i, sc in enumerate(cs.scales):
            for j, lv in enumerate(cs.levers):
                v = values[:, i, j]
                rows.append([h, sc, lv, quantity, cond, float(v.mean()),
                             float(v.std(ddof=1)) if v.size > 1 else 0.0, float(v.min()),
                             float(v.max()), v.size, paper_value])

    for h in cs.holds:
        for q in ("peak_3dof", "mean_3dof"):
            add(cs.mo_to_gc_change(q, h), f"{h}_change_{q}", h, f"MO->GC change {q} [%]", "",
                paper[q])
            for cond in cs.conditions:
                add(cs.cell(cond, q, h), f"{h}_{cond}_{q}", h, f"{q} [N m]", cond,
                    PAPER_TABLE_I[cond][1 if q == "peak_3dof" else 3][0])
    return summary, rows


def _coupling_figure(plt, out: Path, cs: dict) -> str:
    """The coupling sensitivity figure (``wrist_coupling_sensitivity.png``)."""
    paper = mo_to_gc_change()
    sc = np.asarray(cs["scales"])
    j0 = cs["levers"].index(0.1)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.9))
    ax = axes[0]
    ax.axhspan(paper["peak_3dof"] - 15, paper["peak_3dof"] + 15, color="0.9")
    for q, ls in (("peak_3dof", "-"), ("mean_3dof", "--")):
        ax.axhline(paper[q], color="0.4", ls=ls, lw=0.8)
        for j, lv in enumerate(cs["levers"]):
            m = np.asarray(cs[f"moment_change_{q}_mean"])[:, j]
            e = np.asarray(cs[f"moment_change_{q}_sd"])[:, j]
            ax.errorbar(sc + 0.003 * (j - j0), m, yerr=e, ls=ls if j == j0 else "none",
                        marker="osd"[j % 3], capsize=2, color=f"C{j}",
                        label=f"l = {lv:g} m, fixed moment" if q == "peak_3dof" else None)
            if "mass" in cs["holds"] and j != j0:
                ax.plot(sc, np.asarray(cs[f"mass_change_{q}_mean"])[:, j], ":", color=f"C{j}",
                        label=f"l = {lv:g} m, fixed mass" if q == "peak_3dof" else None)
    ax.text(0.02, 0.97, "upper: mean (dashed), lower: peak (solid)", transform=ax.transAxes,
            va="top")
    ax.set_xlabel("coupling size [fraction of g_PS, B_PS]")
    ax.set_ylabel("MO -> GC change, 3-DOF task [%]")
    ax.set_title(f"MO -> GC change ({len(cs['seeds'])} seeds)")
    ax.legend(loc="lower right")
    for ax, q, title in ((axes[1], "peak_3dof", "Peak"), (axes[2], "mean_3dof", "Mean")):
        for k, cond in enumerate(cs["conditions"]):
            m = np.asarray(cs[f"moment_{cond}_{q}_mean"])[:, j0]
            e = np.asarray(cs[f"moment_{cond}_{q}_sd"])[:, j0]
            ax.errorbar(sc, m, yerr=e, marker="o", capsize=2, color=f"C{k}", label=cond)
            ax.axhline(PAPER_TABLE_I[cond][1 if q == "peak_3dof" else 3][0], color=f"C{k}",
                       ls=":", lw=0.8)
        ax.set_xlabel("coupling size [fraction of g_PS, B_PS]")
        ax.set_ylabel("|tau_sens^PS| [N m]")
        ax.set_title(f"{title} PS torque, 3-DOF task (l = 0.1 m)")
        ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "wrist_coupling_sensitivity.png")
    plt.close(fig)
    return "wrist_coupling_sensitivity.png"


def _surface_axes(ax, fit_coefs, lim_deg: float = 20.0, color="C0", alpha=0.25):
    g = np.linspace(-np.tan(np.radians(lim_deg)), np.tan(np.radians(lim_deg)), 15)
    Y, Z = np.meshgrid(g, g)
    X = donders_surface(fit_coefs, Y, Z)
    # Plot in degrees of rotation vector units (paper convention).
    ax.plot_surface(np.degrees(Y), np.degrees(Z), np.degrees(X), color=color, alpha=alpha,
                    linewidth=0)


def _figures(out: Path, sessions, summary, res) -> list[str]:
    plt = pyplot()

    from ..wrist.pointing import pointing_vector
    from ..wrist.rotations import matrix_from_rotvec

    names = []
    # Fig 3: one hand-held trial.
    sim, fit = sessions[(PAPER_LIKE_SUBJECTS[0].name, "hand-held")]
    r = sim["rotvec"][0]
    n = pointing_vector(matrix_from_rotvec(r))
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(projection="3d")
    ax.scatter(r[::4, 1], r[::4, 2], r[::4, 0], marker="x", s=6, label="rotation vectors r")
    ax.scatter(n[::8, 1], n[::8, 2], n[::8, 0], facecolors="none", edgecolors="C1", s=8,
               label="pointing vectors n")
    g = np.linspace(-0.28, 0.28, 12)
    Y, Z = np.meshgrid(g, g)
    ax.plot_surface(Y, Z, donders_surface(fit.coefficients[0], Y, Z), alpha=0.3, color="C2")
    ax.set_xlabel("r_y, n_y (left) [tan(theta/2)]")
    ax.set_ylabel("r_z, n_z (up) [tan(theta/2)]")
    ax.set_zlabel("r_x (torsion) [tan(theta/2)]")
    ax.set_title(f"Simulated trial: thickness {fit.thickness[0]:.3f} "
                 f"({np.degrees(fit.thickness[0]):.2f} deg)")
    ax.legend(loc="upper left")
    save_figure(fig, out / "wrist_fig3_trial.png")
    plt.close(fig)
    names.append("wrist_fig3_trial.png")

    for tag, cond in (("fig5_hand_held", "hand-held"), ("fig6_robot_motors_off", "MO")):
        fig = plt.figure(figsize=(11, 6.5))
        for i, subj in enumerate(PAPER_LIKE_SUBJECTS):
            _, f = sessions[(subj.name, cond)]
            ax = fig.add_subplot(2, 3, i + 1, projection="3d")
            for t in range(f.coefficients.shape[0]):
                _surface_axes(ax, f.coefficients[t], color=f"C{t}")
            ax.set_title(f"{subj.name} ({cond})")
            ax.set_xlabel("r_y [deg]")
            ax.set_ylabel("r_z [deg]")
            ax.set_zlabel("r_x [deg]")
            ax.set_zlim(-15, 15)
            ax2 = fig.add_subplot(2, 3, i + 4)
            w = 0.2
            for t in range(f.coefficients.shape[0]):
                ax2.bar(np.arange(6) + (t - 1.5) * w, f.coefficients[t], width=w, color=f"C{t}")
            ax2.axhline(0.5, color="k", ls=":", lw=0.8)
            ax2.axhline(-0.5, color="k", ls=":", lw=0.8)
            ax2.set_xticks(range(6), COEFS)
            ax2.set_ylim(-0.8, 0.8)
            ax2.set_ylabel("coefficient [-]")
        fig.suptitle(f"Donders surfaces of 4 trials per simulated subject: {cond} "
                     "(dotted: C5 = -1/2 Fick, +1/2 Helmholtz)")
        fig.tight_layout()
        save_figure(fig, out / f"wrist_{tag}.png")
        plt.close(fig)
        names.append(f"wrist_{tag}.png")

    # Closing the loop: C5 per condition.
    fig, ax = plt.subplots(figsize=(7, 4))
    labels = list(summary)
    for i, subj in enumerate(PAPER_LIKE_SUBJECTS):
        c5 = [sessions[(subj.name, c)][1].coefficients[:, 4].mean() for c in labels]
        ax.plot(labels, c5, "o-", label=subj.name, color=f"C{i}")
    ax.axhline(0.5, color="k", ls=":", label="Helmholtz")
    ax.set_ylabel("C5 (twist) [-]")
    ax.set_xlabel("condition")
    ax.set_title("Twist of the Donders surface by robot condition (loading model)")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "wrist_twist_by_condition.png")
    plt.close(fig)
    names.append("wrist_twist_by_condition.png")

    # Table I bars.
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    conds = list(res["table_I"])
    for ax, key, title in ((axes[0], "peak", "Peak"), (axes[1], "mean", "Mean")):
        for j, task in enumerate(("ps", "3dof")):
            ours = [res["table_I"][c][f"{key}_{task}"][0] for c in conds]
            paper = [PAPER_TABLE_I[c][(0 if key == "peak" else 2) + j][0] for c in conds]
            x = np.arange(len(conds)) + (j - 0.5) * 0.4
            ax.bar(x, ours, width=0.18, color=f"C{j}", label=f"{task} (simulated)")
            ax.bar(x + 0.18, paper, width=0.18, color=f"C{j}", alpha=0.4,
                   label=f"{task} (paper)")
        ax.set_xticks(range(len(conds)), conds)
        ax.set_ylabel("|tau_sens^PS| [N m]")
        ax.set_xlabel("condition")
        ax.set_title(f"{title} PS interaction torque (Table I)")
        ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "wrist_table_I.png")
    plt.close(fig)
    names.append("wrist_table_I.png")
    sens = res["kw_sensitivity"]
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    for i, cond in enumerate(("hand-held", "MO", "GC", "FC3")):
        ax.errorbar(sens["K_w"], sens[cond], yerr=sens[cond + "_sd"], marker="o", capsize=3,
                    color=f"C{i}", label=cond)
    ax.axvline(0.3, color="grey", ls="--", lw=0.8, label="default K_w = 0.3")
    ax.axhline(0.5, color="k", ls=":", lw=0.8, label="Helmholtz")
    ax.set_xscale("log")
    ax.set_xlabel("K_w, stiffness of the torsion preference [N m/rad] (free parameter)")
    ax.set_ylabel("mean C5 (twist) [-]")
    ax.set_title("Loading model: C5 against its free parameter K_w")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "wrist_kw_sensitivity.png")
    plt.close(fig)
    names.append("wrist_kw_sensitivity.png")
    names.append(_coupling_figure(plt, out, res["coupling_sensitivity"]))
    return names


def report_section(out_dir: Path, *, quick: bool, progress: Progress | None = None) -> Section:
    """The wrist study (:func:`run_study`) as a report section.

    A :class:`~armposture.report.section.ReportSection` (its arguments are documented
    there).
    """
    out_dir = Path(out_dir)
    res = run_study(out_dir, quick=quick, progress=progress)
    cg = res["clock_game"]
    idr = res["identification"]
    pi = res["perceived_inertia"]["FC3"]
    seeds_id = res["identification_seeds"]
    n_id = len(seeds_id["seeds"])

    def recovered(key: str, digits: int) -> tuple[float | str, str]:
        return over_seeds(seeds_id[key], digits=digits)

    g_ours, g_spread = recovered("g_PS", 4)
    b_ours, b_spread = recovered("b_PS", 4)
    bb_ours, bb_spread = recovered("B_PS", 5)
    t0_ours, t0_spread = recovered("tau_0", 3)
    seed_errors = {k: 100 * (np.mean(seeds_id[k]) / v - 1) for k, v in (
        ("g_PS", PAPER_PS_AXIS.gravity), ("b_PS", PAPER_PS_AXIS.damping),
        ("B_PS", PAPER_PS_AXIS.inertia))}
    cgs = res["clock_game_seeds"]
    c46_ours, c46_spread = over_seeds(
        np.transpose([cgs["MO"]["C4_abs_mean"], cgs["MO"]["C6_abs_mean"]]), digits=3)
    pis = res["perceived_inertia_seeds"]
    pi_ours, pi_spread = over_seeds(pis["FC3"], digits=5)
    comps = [
        Comparison("C5 of the Fick gimbal", round(res["fick_C5"], 12), -0.5, "",
                   "exact: eq 7 of the Fick gimbal", "000 eq 7"),
        Comparison("C5 of the Helmholtz gimbal", round(res["helmholtz_C5"], 12), 0.5, "",
                   "exact: eq 7 of the Helmholtz gimbal", "000 eq 7"),
        Comparison("mean C5, hand-held (simulated subjects)", round(cg["hand-held"]["C5_mean"], 3),
                   "personal, either sign", "", "styles set by the simulated subjects",
                   "000 Fig 5", _trial_range(cg["hand-held"])),
        Comparison("mean C5, robot motors off", round(cg["MO"]["C5_mean"], 3), "> 0, near +1/2",
                   "", "loading model of armposture.wrist.clock_game", "000 Fig 6",
                   _trial_range(cg["MO"])),
        Comparison("mean |C4|, |C6| per trial, robot motors off",
                   c46_ours, "small", "",
                   f"hand-held: {np.mean(cgs['hand-held']['C4_abs_mean']):.3f} / "
                   f"{np.mean(cgs['hand-held']['C6_abs_mean']):.3f} (mean over "
                   f"{len(cgs['seeds'])} seeds)", "000 section V", c46_spread),
        Comparison("g_PS recovered from simulated tests (simulated truth = paper value)",
                   g_ours, 2.254, "N m",
                   f"{seed_errors['g_PS']:+.1f} % on the mean over {n_id} seeds: parameter "
                   "recovery, the simulated robot's truth is the paper's value", "001 III-B",
                   g_spread),
        Comparison("b_PS recovered (simulated truth = paper value)", b_ours, 0.055,
                   "N m s/rad",
                   f"{seed_errors['b_PS']:+.1f} % after the controller-latency correction "
                   f"(raw eq 7 at the first seed: {idr['b_PS_raw']:.4f}, the one-sample delay "
                   "read as damping)", "001 III-C", b_spread),
        Comparison("B_PS recovered (simulated truth = paper value)", bb_ours, 0.012,
                   "kg m^2", f"{seed_errors['B_PS']:+.1f} % on the mean: the regression of eq 7 "
                   "on the back-driven tests", "001 III-C", bb_spread),
        Comparison("tau_0 recovered (simulated truth = paper value)", t0_ours, 0.219, "N m",
                   "each seed's simulated load cell has its own constant offset (SD 0.05 N m), "
                   "which the constant term of eq 7 cannot tell from tau_0: the recovered "
                   "tau_0 is 0.219 plus that offset, so it scatters by about 0.05 N m between "
                   "seeds", "001 III-C", t0_spread),
        Comparison("perceived inertia, K_P = 250", pi_ours, 0.0037, "kg m^2",
                   f"eq 3 (continuous time) gives {pi['theory']:.5f}, above the paper's "
                   "measurement already; the simulated sampled loop (200 Hz, one sample of "
                   "controller delay) adds about 5 % to eq 3, so the model cannot reach the "
                   f"paper's lower value (change {pi['reduction_pct']:+.0f} % at the first "
                   f"seed, paper -70 %); each seed's value is the mean of {pis['tests_per_seed']} "
                   "simulated back-driving test(s) under the controller estimates recovered at "
                   "that seed" + (f" (SD over the first seed's tests {pi['simulated_sd']:.5f})"
                                  if pi["tests"] > 1 else ""),
                   "001 IV-A", pi_spread),
    ]
    cells_seeds = res["table_I_cells_seeds"]
    for c in res["table_I_cells"]:
        values = cells_seeds.get(f"{c['condition']}_{c['column']}")
        ours, spread = (over_seeds(values, digits=3) if values is not None
                        else (round(c["model"], 3), ONE_SEED))
        comps.append(Comparison(
            f"Table I {c['condition']} {c['column'].replace('_', ' ')}",
            ours, f"{c['paper']} +- {c['paper_sd']}", "N m",
            _table_I_why(c["condition"], c["column"], idr["tau_0"])
            + f"; the model's SD over the {len(PAPER_LIKE_SUBJECTS)} simulated subjects "
            f"{c['model_sd']:.3f} N m at the first seed", "001 Table I", spread))
    ms = res["table_I_mo_to_gc_seeds"]
    trend_why = {
        "peak_3dof": "the fall of the 3-DOF peak from MO to GC is set by how much torsional "
                     "scatter of the subject (paper 000's hand-held thickness, not a "
                     "measurement on the robot) passes through g_PS sin q_PS, and by the size "
                     "of the AA/FE coupling (our reading of 'one order of magnitude')",
        "mean_3dof": "the model's 3-DOF mean cannot fall below the uncompensated tau_0 under "
                     "GC, so it rises from MO to GC where the paper's falls",
    }
    for col in ("peak_3dof", "mean_3dof"):
        st = ms[col]
        verdict = "within" if st["within_15_points_on_mean"] else "NOT within"
        if st["mean"] * st["paper"] < 0:
            verdict = "opposite sign to the paper's, " + verdict
        size = ("QUICK run (1 PS pair, 4 clock-game targets): NOISY, judge the full-size run; "
                if quick else "")
        ours, spread = over_seeds(st["values"], digits=1)
        comps.append(Comparison(
            f"Table I MO -> GC change, {col.replace('_', ' ')} (mean over {len(ms['seeds'])} "
            "seeds)", ours, f"{st['paper']:+.1f} %", "%",
            f"{size}{trend_why[col]}; {verdict} 15 points of the paper (judged on the mean; "
            f"{st['seeds_within_15_points']} of {len(ms['seeds'])} seeds within); seeds "
            f"{ms['seeds'][0]}-{ms['seeds'][-1]}, coupling 0.1 of the PS terms at l = 0.1 m",
            "001 IV-B2", spread))
    csr = res["coupling_sensitivity"]
    j0 = csr["levers"].index(0.1)
    comps.append(Comparison(
        "Table I MO -> GC change, peak 3dof, against the AA/FE coupling size (l = 0.1 m)",
        ", ".join(f"{s:g}: {v[j0]:+.1f} %" for s, v in
                  zip(csr["scales"], csr["moment_change_peak_3dof_mean"], strict=True)),
        f"{mo_to_gc_change()['peak_3dof']:+.1f} %", "",
        "the paper gives the coupling's size only as 'one order of magnitude' below the PS "
        "terms: the larger the coupling, the more of its gravity moment adds to the GC peak "
        "and the less the peak falls; within 15 points of the paper for sizes "
        + (", ".join(f"{s:g}" for s, v in zip(csr["scales"], csr["moment_change_peak_3dof_mean"],
                                              strict=True)
                     if abs(v[j0] - mo_to_gc_change()["peak_3dof"]) <= 15) or "none")
        + "; wrist_coupling_sensitivity.csv has the levers and every 3-DOF cell"
        + (" (QUICK: MO and GC only, one lever)" if quick else ""),
        "001 II-III, IV-B2",
        ", ".join(f"{s:g}: ± {v[j0]:.1f}" for s, v in
                  zip(csr["scales"], csr["moment_change_peak_3dof_sd"], strict=True))
        + f" (SD over {len(csr['seeds'])} seeds)"))
    for r in res["recovery_robustness"]:
        why = _robustness_why(r["case"])
        spread = (ONE_SEED if r["seeds"] == 1 else
                  f"largest |error| over {r['seeds']} seeds: g "
                  f"{r['gravity_max_abs_error_pct']:.1f}, b {r['damping_max_abs_error_pct']:.1f}"
                  f", B {r['inertia_max_abs_error_pct']:.1f}, tau_0 "
                  f"{r['offset_max_abs_error_pct']:.1f} %")
        comps.append(Comparison(
            f"recovery robustness: {r['case']}",
            f"g {r['gravity_error_pct']:+.1f}, b {r['damping_error_pct']:+.1f}, "
            f"B {r['inertia_error_pct']:+.1f}, tau_0 {r['offset_error_pct']:+.1f} %",
            "0 (exact recovery)", "% error",
            f"{why}; mean over {r['seeds']} seed(s); raw b {r['damping_raw_error_pct']:+.1f} %",
            "001 III (method)", spread))
    sens = res["kw_sensitivity"]
    kws = np.asarray(res["kw_sensitivity_seeds"]["MO"])  # (seeds, K_w values)
    comps.append(Comparison(
        "C5 with the motors off against the free K_w",
        ", ".join(f"{k:g}: {v:+.2f}" for k, v in zip(sens["K_w"], kws.mean(axis=0),
                                                       strict=True)),
        "> 0, near +1/2", "",
        "Helmholtz-like by construction (q_PS = 0 is Helmholtz); K_w = 0.3 is our choice; "
        f"mean over {kws.shape[0]} seeds",
        "000 Fig 6",
        ", ".join(f"{k:g}: ± {v:.2f}" for k, v in zip(sens["K_w"], kws.std(axis=0, ddof=1),
                                                       strict=True))
        + f" (SD over {kws.shape[0]} seeds; min to max "
        + ", ".join(f"{k:g}: {lo:+.2f} to {hi:+.2f}" for k, lo, hi in zip(
            sens["K_w"], kws.min(axis=0), kws.max(axis=0), strict=True)) + ")"))
    real = res.get("real_data") or {}
    if "racing" in real:
        rc = real["racing"]
        comps.append(Comparison(
            "thickness, real hand-in-forearm (wheelchair racing)", round(rc["thickness"], 4),
            "0.017-0.05 (1-3 deg)", "tan(theta/2)",
            "Donders' law (a thin surface) is the paper's finding for pointing, where the "
            "torsion is free to follow the pointing direction; wheelchair propulsion is a "
            "power grip on the push rim that turns the hand through up to "
            f"{rc['max_angle_deg']:.0f} deg, beyond the 30-deg targets the quadratic "
            "surface of eq 9 is fitted on, and has no instructed primary position (ours is "
            "the recording's mean)", "000 III-B"))
    figs = [(out_dir / f, FIGURE_CAPTIONS.get(f, f.replace("wrist_", "").replace(".png", "")
                                              .replace("_", " ")))
            for f in res.get("figures", [])]
    metrics = {
        "fick_C5": res["fick_C5"], "helmholtz_C5": res["helmholtz_C5"],
        "handheld_C5_mean": cg["hand-held"]["C5_mean"], "MO_C5_mean": cg["MO"]["C5_mean"],
        "g_PS": idr["g_PS"], "b_PS": idr["b_PS"], "B_PS": idr["B_PS"],
        "perceived_inertia_FC3": pi["simulated"],
        "tau_0": idr["tau_0"],
        "table_I_MO_to_GC_peak_3dof_pct": res["table_I_mo_to_gc_pct"]["model"]["peak_3dof"],
        "table_I_MO_to_GC_mean_3dof_pct": res["table_I_mo_to_gc_pct"]["model"]["mean_3dof"],
        "table_I_MO_to_GC_peak_3dof_pct_seed_mean": ms["peak_3dof"]["mean"],
        "table_I_MO_to_GC_peak_3dof_pct_seed_sd": ms["peak_3dof"]["sd"],
        "table_I_MO_to_GC_mean_3dof_pct_seed_mean": ms["mean_3dof"]["mean"],
        **{f"table_I_{c['condition']}_{c['column']}": c["model"]
           for c in res["table_I_cells"]},
        **{f"{k}_seed_mean": float(np.mean(v)) for k, v in seeds_id.items() if k != "seeds"},
        **{f"table_I_{k}_seed_mean": float(np.mean(v)) for k, v in cells_seeds.items()
           if k != "seeds"},
        "perceived_inertia_FC3_seed_mean": float(np.mean(pis["FC3"])),
        "perceived_inertia_FC3_seed_sd": float(np.std(pis["FC3"], ddof=1)),
        **{f"MO_{k}_seed_{stat}": float(f(cgs["MO"][k]))
           for k in ("C4_abs_mean", "C6_abs_mean")
           for stat, f in (("mean", np.mean), ("sd", lambda v: np.std(v, ddof=1)))},
    }
    return Section(
        key="wrist",
        title="Wrist pointing: Donders surfaces and the InMotion3 robot",
        summary=(
            "Simulated subjects (personal Donders surfaces, thickness 1-3 deg) play the clock "
            "game hand-held and attached to a simulated InMotion3 PS axis (with the residual "
            "torque tau_0 of eq 7 and the AA/FE coupling into the sensed PS torque); the "
            "identification of section III is a parameter-recovery test (the simulated robot's "
            "truth is the paper's values) with a robustness study, and the PS axis is "
            "force-controlled (eqs 2-5). "
            "All subject and robot data are simulated; the real recordings are a wheelchair "
            "racing trial (hand in forearm from marker clusters) and the drill postures."
        ),
        figures=figs,
        tables={f: out_dir / f for f in res["files"] if f.endswith(".csv")},
        comparisons=comps,
        metrics={k: float(v) for k, v in metrics.items()},
    )
