"""The criteria study (paper 004 section 3) for the ``armposture reproduce`` report.

Three measurements, all on the EXO-UL7 right arm (75 kg, 1.75 m) and simulated
wrist positions (no recording of the paper's experiment is public):

1. Criterion I, closed form (eq 99) against the brute force of eq 98 with
   Pinocchio's Jacobian, for the paper's ellipsoid (shoulder angular velocity,
   Lemma 1) and for the EXO-UL7's raw joint-rate ellipsoid;
2. the fraction of reachable wrist positions where the unrestricted brute force
   with ``|u1 . d|`` prefers the mirror elbow;
3. Criterion II greedy per step (the paper) against the whole-trajectory optimum
   (casadi/IPOPT) on simulated minimum-jerk reaches, with the casadi dynamics
   checked against Pinocchio's RNEA.

The functions are also used by ``experiments/criteria_*.py`` and the tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..kinematics import wrap_angle
from ..report.section import Comparison, Progress, Section
from ._output import ESTIMATOR_COLOURS, pyplot, save_figure, write_csv

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "REACHES",
    "reachable_wrists",
    "minimum_jerk_reach",
    "closed_vs_brute_force",
    "mirror_fraction",
    "greedy_vs_optimum",
    "report_section",
]

#: Simulated reaches (start, end) of the right wrist in the base frame [m]: across
#: the workspace in front of the shoulder, inside the joint limits.
REACHES: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (
    ((0.15, 0.25, -0.25), (-0.05, 0.40, 0.05)),
    ((0.25, 0.30, -0.05), (0.00, 0.35, -0.20)),
    ((0.10, 0.45, 0.00), (0.20, 0.20, -0.30)),
)


def reachable_wrists(arm: Arm, count: int, rng: np.random.Generator) -> np.ndarray:
    """Wrist positions uniform in the volume of the reachable shell.

    The shell is ``|L1 - L2| <= ||W - S|| <= L1 + L2`` (joint limits not applied);
    directions within 2.6 degrees of the vertical (where the swivel angle with
    ``a = (0, 0, -1)`` is undefined) are redrawn.

    Args:
        arm: the arm.
        count: number of positions.
        rng: the random generator (seeded by the caller).

    Returns:
        Shape ``(count, 3)`` [m], base frame.
    """
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    out = np.empty((0, 3))
    while out.shape[0] < count:
        r = rng.uniform(abs(l1 - l2) ** 3, (l1 + l2) ** 3, count) ** (1.0 / 3.0)
        d = rng.normal(size=(count, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        keep = np.abs(d[:, 2]) < 0.999
        out = np.vstack([out, r[keep, None] * d[keep] + np.asarray(arm.shoulder)])
    return out[:count]


def minimum_jerk_reach(start, end, duration: float = 1.0, rate: float = 100.0):
    """A simulated reach: straight line, minimum-jerk timing (Flash and Hogan 1985).

    Args:
        start: wrist at ``t = 0``, shape ``(3,)`` [m].
        end: wrist at ``t = duration``, shape ``(3,)`` [m].
        duration: movement time [s].
        rate: sampling rate [Hz]; the samples are ``0, 1/rate, ...`` up to ``duration``.

    Returns:
        ``(time (n,), wrist (n, 3))`` [s, m].
    """
    t = np.arange(0.0, duration + 0.5 / rate, 1.0 / rate)
    s = t / duration
    # The profile of armposture.trajectories.minimum_jerk written in another order:
    # through that function the path moves in its last bits (up to ~1 ulp) and the
    # IPOPT optimum of REACHES[1] lands elsewhere (RMS greedy-optimum difference
    # moved by 0.88 deg, 12 more iterations; the other two reaches by < 1e-11 deg),
    # so the documented greedy-vs-optimum numbers keep this expression.
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    a, b = np.asarray(start, float), np.asarray(end, float)
    return t, a + p[:, None] * (b - a)


def _angle(a, b):
    # kept (not kinematics.angle_distance): the stored closed-vs-brute-force statistics
    # keep this formula's last bits (angle_distance moves the max, median and p99)
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))


def closed_vs_brute_force(arm: Arm, count: int, resolution: float, jacobian: str,
                          seed: int = 0) -> dict[str, Any]:
    """Closed form against brute force on random reachable wrists.

    Returns:
        A dict with ``wrist``, ``closed``, ``brute`` (angles [rad]) and the
        statistics of the absolute difference [deg]: ``max``, ``median``, ``p99``.
    """
    from ..criteria.criterion_one import criterion_one, criterion_one_brute_force
    from ..criteria.target import mouth_target

    rng = np.random.default_rng(seed)
    wrist = reachable_wrists(arm, count, rng)
    target = np.asarray(arm.shoulder) + mouth_target(1.75, arm.side)
    bf = criterion_one_brute_force(arm, wrist, target, resolution=resolution, jacobian=jacobian)
    cf = criterion_one(arm.shoulder, wrist, target, arm.reference)
    diff = np.degrees(_angle(bf.swivel, cf))
    return {"wrist": wrist, "closed": cf, "brute": bf.swivel, "max": float(diff.max()),
            "median": float(np.median(diff)), "p99": float(np.percentile(diff, 99)),
            "resolution_deg": math.degrees(resolution)}


def mirror_fraction(arm: Arm, count: int, resolution: float, seed: int = 2026) -> dict[str, Any]:
    """Fraction of reachable wrists where ``max |u1 . d|`` picks the mirror elbow.

    Returns:
        A dict with ``fraction``, ``count``, ``mirror`` (mask), ``wrist`` and
        ``rule_agreement`` (the closed-form rule of ``"max_abs_projection"``
        against the brute force).
    """
    from ..criteria.criterion_one import criterion_one, criterion_one_brute_force
    from ..criteria.target import mouth_target

    rng = np.random.default_rng(seed)
    wrist = reachable_wrists(arm, count, rng)
    target = np.asarray(arm.shoulder) + mouth_target(1.75, arm.side)
    bf = criterion_one_brute_force(arm, wrist, target, resolution=resolution, absolute=True,
                                   jacobian="shoulder_angular_velocity")
    away = criterion_one(arm.shoulder, wrist, target, arm.reference)
    rule = criterion_one(arm.shoulder, wrist, target, arm.reference,
                         elbow="max_abs_projection", upper_arm_length=arm.upper_arm_length,
                         forearm_length=arm.forearm_length)
    mirror = _angle(bf.swivel, away) > math.pi / 2
    predicted = _angle(rule, away) > math.pi / 2
    return {"fraction": float(mirror.mean()), "count": int(count), "mirror": mirror,
            "wrist": wrist, "rule_agreement": float(np.mean(mirror == predicted)),
            "resolution_deg": math.degrees(resolution)}


@dataclass
class ReachComparison:
    """Greedy against trajectory optimum on one reach (exact costs, J)."""

    time: np.ndarray
    swivel_one: np.ndarray
    greedy: np.ndarray
    optimum: np.ndarray
    greedy_work: float
    optimum_work: float
    max_difference_deg: float
    rms_difference_deg: float
    iterations: int
    status: str
    wrist_error: float


def greedy_vs_optimum(arm: Arm, reaches=REACHES, rate: float = 50.0, duration: float = 1.0,
                      progress: Progress | None = None) -> list[ReachComparison]:
    """Criterion II greedy (per step) against the trajectory optimum on simulated reaches.

    The initial swivel angle of each reach is Criterion I's at the start (moved to
    the nearest feasible angle if needed).
    """
    from ..criteria.criterion_one import criterion_one
    from ..criteria.criterion_two import criterion_two
    from ..criteria.swivel_fan import postures
    from ..criteria.target import mouth_target
    from ..criteria.trajectory_optimum import trajectory_optimum

    target = np.asarray(arm.shoulder) + mouth_target(1.75, arm.side)
    out = []
    for i, (a, b) in enumerate(reaches):
        if progress:
            progress(f"criteria: reach {i + 1}/{len(reaches)}, greedy and IPOPT")
        t, w = minimum_jerk_reach(np.asarray(a) + arm.shoulder, np.asarray(b) + arm.shoulder,
                                  duration, rate)
        one = criterion_one(arm.shoulder, w, target, arm.reference)
        _, phi0, _ = postures(arm, w[:1], one[:1], on_infeasible="nearest")
        greedy = criterion_two(arm, t, w, float(phi0[0]))
        opt = trajectory_optimum(arm, t, w, float(phi0[0]), greedy=greedy)
        d = np.degrees(opt.swivel_difference())
        out.append(ReachComparison(t, criterion_one(arm.shoulder, greedy.wrist, target,
                                                    arm.reference),
                                   greedy.swivel, opt.swivel, opt.greedy_total_work,
                                   opt.total_work, float(np.max(np.abs(d))),
                                   float(np.sqrt(np.mean(d**2))), opt.iterations,
                                   opt.solver_status, opt.max_wrist_error))
    return out


def _csv(path: Path, header: list[str], rows) -> Path:
    return write_csv(path, rows, header, float_format=".10g", lineterminator="\n")


def report_section(out_dir: Path, *, quick: bool, progress: Progress | None = None) -> Section:
    """The criteria study as a report section.

    Criterion I closed form against brute force, the mirror elbow, Criterion II greedy
    against the trajectory optimum and the symbolic dynamics; a
    :class:`~armposture.report.section.ReportSection` (its arguments are documented
    there).
    """
    from .. import load_exo_ul7
    from ..criteria.symbolic_dynamics import SymbolicArm, check_against_pinocchio

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    say = progress or (lambda _m: None)
    arm = load_exo_ul7("right")
    n_cmp, n_mirror = (60, 1000) if quick else (1000, 10000)
    say("criteria: closed form against brute force")
    lemma = closed_vs_brute_force(arm, n_cmp, math.radians(0.5), "shoulder_angular_velocity")
    rates = closed_vs_brute_force(arm, n_cmp, math.radians(0.5), "joint_rates")
    say("criteria: mirror-elbow fraction")
    mirror = mirror_fraction(arm, n_mirror, math.radians(10.0))
    say("criteria: casadi dynamics against Pinocchio")
    rnea_err = check_against_pinocchio(arm.model, SymbolicArm(arm.model), samples=50, seed=1)
    reaches = greedy_vs_optimum(arm, REACHES[:1] if quick else REACHES,
                                rate=25.0 if quick else 50.0, progress=progress)

    plt = pyplot()
    figures = []
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, res, title in ((axes[0], lemma, "ellipsoid of Lemma 1 (shoulder angular velocity)"),
                           (axes[1], rates, "EXO-UL7 joint-rate ellipsoid")):
        # the brute force unwrapped next to the closed form (+-180 deg is one angle)
        brute = res["closed"] + wrap_angle(res["brute"] - res["closed"])
        ax.plot(np.degrees(res["closed"]), np.degrees(brute), ".", ms=3)
        ax.plot([-180, 180], [-180, 180], "k-", lw=0.5)
        ax.set(xlabel="closed form, eq 99 [deg]", ylabel="brute force, eq 98 [deg]", title=title)
    fig.tight_layout()
    figures.append((save_figure(fig, out_dir / "criteria_closed_vs_brute.png"),
                    f"Criterion I: swivel angle of the closed form (x) against the brute-force "
                    f"maximisation (y) for {n_cmp} random reachable wrists (0.5 deg grid); the "
                    "black line is equality. Left: with the paper's ellipsoid (Lemma 1) every "
                    "point is on the line, within half a grid step; right: with the raw "
                    "joint-rate ellipsoid of the EXO-UL7 gimbal the points scatter, because "
                    "its shoulder axes are not orthonormal."))
    fig, ax = plt.subplots(figsize=(4.5, 4))
    w, m = mirror["wrist"], mirror["mirror"]
    ax.plot(w[~m, 0], w[~m, 2], ".", ms=1, color="0.8")
    ax.plot(w[m, 0], w[m, 2], ".", ms=3, color="C3", label="mirror elbow preferred")
    ax.set(xlabel="x (right) [m]", ylabel="z (up) [m]", aspect="equal")
    ax.plot([], [], ".", color="0.8", label="closed-form elbow preferred")
    ax.legend()
    figures.append((save_figure(fig, out_dir / "criteria_mirror_elbow.png"),
                    f"Random reachable wrists seen from the front (x right, z up; grey), in red "
                    f"those where maximising |u1.(P_m - W)| over the whole elbow circle picks "
                    f"the mirror elbow, 180 deg away from the closed form: "
                    f"{100 * mirror['fraction']:.2f} % of {mirror['count']}."))
    fig, axes = plt.subplots(1, len(reaches), figsize=(4.2 * len(reaches), 3.6), squeeze=False)
    for ax, rc in zip(axes[0], reaches, strict=True):
        ax.plot(rc.time, np.degrees(rc.swivel_one), label="Criterion I",
                color=ESTIMATOR_COLOURS["criterion_one"])
        ax.plot(rc.time, np.degrees(rc.greedy), label="Criterion II greedy (paper)",
                color=ESTIMATOR_COLOURS["criterion_two"])
        ax.plot(rc.time, np.degrees(rc.optimum), "--", label="Criterion II trajectory optimum",
                color="#8c564b")
        ax.set(xlabel="time [s]", ylabel="swivel [deg]",
               title=f"work {rc.greedy_work:.3g} J (greedy) -> {rc.optimum_work:.3g} J")
    axes[0][0].legend()
    fig.tight_layout()
    figures.append((save_figure(fig, out_dir / "criteria_greedy_vs_optimum.png"),
                    "Simulated minimum-jerk reaches: swivel angle of Criterion I, of Criterion "
                    "II step by step, and of Criterion II optimised over the whole trajectory "
                    "(IPOPT, started from the greedy answer; both scored with the exact eqs "
                    "101-103). The step-by-step answer can zigzag from one sample to the next: "
                    "with backward differences a step that saves work now leaves a velocity "
                    "the next step pays for."))

    tables = {
        "Criterion I closed form vs brute force": _csv(
            out_dir / "criteria_closed_vs_brute.csv",
            ["wrist_x", "wrist_y", "wrist_z", "closed_rad", "brute_lemma_rad", "brute_rates_rad"],
            [(*map(float, lemma["wrist"][i]), float(lemma["closed"][i]),
              float(lemma["brute"][i]), float(rates["brute"][i]))
             for i in range(len(lemma["closed"]))]),
        "Criterion II greedy vs trajectory optimum": _csv(
            out_dir / "criteria_greedy_vs_optimum.csv",
            ["reach", "greedy_work_J", "optimum_work_J", "saving_percent", "max_diff_deg",
             "rms_diff_deg", "ipopt_iterations", "ipopt_status"],
            [(i + 1, rc.greedy_work, rc.optimum_work,
              100.0 * (1 - rc.optimum_work / rc.greedy_work), rc.max_difference_deg,
              rc.rms_difference_deg, rc.iterations, rc.status) for i, rc in enumerate(reaches)]),
    }
    saving = [100.0 * (1 - rc.optimum_work / rc.greedy_work) for rc in reaches]
    metrics = {
        "closed_vs_brute_lemma_max_deg": lemma["max"],
        "closed_vs_brute_lemma_median_deg": lemma["median"],
        "closed_vs_brute_rates_median_deg": rates["median"],
        "closed_vs_brute_rates_p99_deg": rates["p99"],
        "mirror_fraction": mirror["fraction"],
        "mirror_rule_agreement": mirror["rule_agreement"],
        "casadi_rnea_max_error_Nm": rnea_err,
        "optimum_saving_percent_mean": float(np.mean(saving)),
        "optimum_max_swivel_difference_deg": float(max(rc.max_difference_deg for rc in reaches)),
    }
    comparisons = [
        Comparison("Criterion I closed form vs brute force (Lemma 1 ellipsoid)",
                   f"max {lemma['max']:.3f}", "equal (eq 99 from eq 98)", "deg",
                   "within half the 0.5 deg grid step once eq 99 uses v = n x u and u1 is "
                   "oriented away from the elbow", "004 eqs 98-99"),
        Comparison("Criterion I with the EXO-UL7 joint-rate ellipsoid vs closed form",
                   f"median {rates['median']:.1f}", "not studied", "deg",
                   "the gimbal's joint-rate Jacobian is not isotropic at the shoulder: Lemma 1 "
                   "assumes orthonormal shoulder axes", "004 Lemma 1"),
        Comparison("Reachable wrists where max |u1.d| prefers the mirror elbow",
                   f"{100 * mirror['fraction']:.2f}", "not discussed", "%",
                   "the library returns the elbow along f' (away from the mouth) by "
                   "default; another random sample of wrists gave about 2 %", "004 eq 98"),
        Comparison("casadi RNEA vs Pinocchio RNEA, 50 random states", f"{rnea_err:.1e}",
                   "(not in the paper; our target < 1e-9)", "N m",
                   "the symbolic dynamics used by the trajectory optimum equal Pinocchio's "
                   "to rounding", "004 eqs 101-103 (dynamics)"),
        Comparison("Criterion II: work saved by the trajectory optimum over greedy",
                   f"{np.mean(saving):.1f}", "(beyond the paper)", "%",
                   "exact eqs 101-103 on both; IPOPT from the greedy answer", "004 eq 103"),
    ]
    summary = (
        "Simulated data only (the paper's recordings are not public): random reachable wrist "
        "positions and minimum-jerk reaches of the EXO-UL7 right arm (75 kg, 1.75 m, de Leva "
        "inertias), mouth target from body-height proportions (criteria/criterion_one.toml). "
        "Criterion I's closed form is checked against the brute-force maximisation of eq 98 "
        "with Pinocchio's Jacobian; Criterion II step by step (the paper) is compared with the "
        "same cost minimised over the whole trajectory by IPOPT."
    )
    return Section(key="criteria", title="Swivel-angle criteria (paper 004, section 3)",
                   summary=summary, figures=figures, tables=tables, comparisons=comparisons,
                   metrics={k: float(v) for k, v in metrics.items()})
