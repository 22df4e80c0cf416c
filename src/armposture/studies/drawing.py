"""The drawing study (Soechting and Terzuolo 1986, Figs 8-11) and the inverse study.

Figures, tables and the report section of the simulation study (the statistics are
computed by :mod:`armposture.drawing.statistics`, see there for their definitions)
and of the inverse, from requested figures to EXO-UL7 joint trajectories
(:mod:`armposture.drawing.inverse`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..drawing.angles import Side
from ..drawing.inverse import (
    FigureRequest,
    JointTrajectory,
    joint_trajectory,
    solve_figure,
)
from ..drawing.kinematics import fit_power_law, fit_speed_curvature
from ..drawing.simulation import (
    RandomRanges,
    SimulationResult,
    simulate,
)
from ..drawing.sinusoids import wrist_trajectory
from ..drawing.statistics import (
    PAPER_FIG8_DEG,
    correlations,
    fig8_statistics,
    fig9_maps,
    fig10_curves,
    fig11_curves,
)
from ..exceptions import ArmPostureError
from ..kinematics.angles import wrap_angle
from ..report.section import Comparison, Progress, Section, over_seeds
from ._output import pyplot, save_figure, write_json
from ._output import write_csv as _write_table

__all__ = [
    "PAPER_FIG8_DEG",
    "CENTRES",
    "N_SEEDS_QUICK",
    "N_SEEDS_DEFAULT",
    "InverseStudy",
    "StudyResult",
    "correlations",
    "plot_fig8",
    "plot_fig9",
    "plot_fig10",
    "plot_fig11",
    "plot_inverse",
    "plot_joint_trajectory",
    "run_inverse_study",
    "run_study",
    "report_section",
    "write_csv",
]

# ----------------------------------------------------------------------------- plots


def plot_fig8(result: SimulationResult, path: Path) -> Path:
    """Fig 8: mean and SD of ``|Psi|`` against the lag of ``beta``; PNG at ``path``."""
    plt = pyplot()
    s = fig8_statistics(result)
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.errorbar(s["delta2_deg"], s["mean_abs_elevation_deg"], yerr=s["sd_abs_elevation_deg"],
                fmt="o-", capsize=3, label="simulation (this library)")
    ax.plot([180, 0, 360], [PAPER_FIG8_DEG["out_of_phase"], PAPER_FIG8_DEG["in_phase"],
                            PAPER_FIG8_DEG["in_phase"]], "s", color="C3", label="paper (text)")
    ax.set_xlabel("lag of beta behind theta, delta2 [deg]")
    ax.set_ylabel("|planar elevation Psi| [deg]")
    ax.set_xticks(range(0, 361, 60))
    ax.legend()
    ax.set_title("Fig 8: planar elevation against the elevation phase")
    return save_figure(fig, path)


def _panels_by_lag(lags: Sequence[float], draw: Callable[[Any, float], Any], *,
                   figsize: tuple[float, float], stacked: bool = False
                   ) -> tuple[Any, Any, list[Any]]:
    """A figure of one panel per lag, each drawn by ``draw(ax, lag)``.

    Args:
        lags: the lag [deg] of each panel, in order.
        draw: draws one panel; what it returns is kept (a contour set, say).
        figsize: figure size [inch].
        stacked: panels one above the other (shared x axis) instead of side by side
            (shared y axis).

    Returns:
        ``(figure, axes, [what draw returned, per panel])``.
    """
    plt = pyplot()
    shape, share = ((len(lags), 1), {"sharex": True}) if stacked else ((1, len(lags)),
                                                                        {"sharey": True})
    fig, axes = plt.subplots(*shape, figsize=figsize, **share)
    return fig, axes, [draw(ax, lag) for ax, lag in zip(axes, lags, strict=True)]


def plot_fig9(result: SimulationResult, path: Path) -> Path:
    """Fig 9: contour maps of mean ``|chi|`` over the yaw lags; PNG at ``path``."""

    def panel(ax: Any, d2: float) -> Any:
        m = fig9_maps(result, d2)
        ph = np.append(m["phases_deg"], 360.0)  # periodic: repeat the first lag at 360
        z = m["mean_abs_azimuth_deg"]
        z = np.vstack([z, z[:1]])
        z = np.hstack([z, z[:, :1]]).T
        cs = ax.contourf(ph, ph, z, levels=np.arange(0, 91, 10), cmap="viridis")
        ax.contour(ph, ph, z, levels=[20, 45, 70], colors="w", linewidths=0.8)
        ax.plot([0, 360], [0, 360], "w--", lw=0.8)
        ax.set_xlabel("lag of eta behind theta, delta1 [deg]")
        ax.set_title(f"beta lags theta by {d2:.0f} deg")
        return cs

    fig, axes, contours = _panels_by_lag((180.0, 120.0), panel, figsize=(10, 4.3))
    axes[0].set_ylabel("lag of alpha behind theta, delta3 [deg]")
    fig.colorbar(contours[-1], ax=axes, label="mean |azimuth chi| [deg]")
    fig.suptitle("Fig 9: azimuth against the yaw phases (0 = frontal, 90 = sagittal)")
    return save_figure(fig, path)


def plot_fig10(result: SimulationResult, path: Path) -> Path:
    """Fig 10: axial mean and SD of ``chi`` against ``delta1``; PNG at ``path``."""

    def panel(ax: Any, d3: float) -> None:
        c = fig10_curves(result, d3)
        ax.errorbar(c["delta1_deg"], c["axial_mean_azimuth_deg"], yerr=c["axial_sd_azimuth_deg"],
                    fmt="o-", capsize=3, label="axial mean +- SD")
        ax.plot(c["delta1_deg"], c["mean_abs_azimuth_deg"], "k.--", lw=0.8, label="mean |chi|")
        ax.axvline(d3, color="C3", lw=0.8)
        ax.set_ylabel("azimuth chi [deg]")
        ax.set_ylim(-95, 95)
        ax.set_title(f"alpha lags theta by {d3:.0f} deg, beta by 180 deg")

    fig, axes, _ = _panels_by_lag((60.0, 240.0), panel, figsize=(5.5, 6), stacked=True)
    axes[0].legend()
    axes[1].set_xlabel("lag of eta behind theta, delta1 [deg]")
    axes[1].set_xticks(range(0, 361, 60))
    return save_figure(fig, path)


def plot_fig11(result: SimulationResult, path: Path) -> Path:
    """Fig 11: mean slant against ``delta3`` for four lags of ``eta``; PNG at ``path``."""

    def panel(ax: Any, d2: float) -> None:
        c = fig11_curves(result, delta2_deg=d2)
        d3 = np.asarray(c["delta3_deg"], float)
        rule = d3 - 180.0  # the paper's rule sigma = delta3 - 180 deg
        for d1, row, mk in zip(c["delta1_deg"], c["mean_slant_deg"], "o^v+", strict=True):
            # an angle: unwrapped along delta3 (no 360-deg jumps), then moved by whole
            # turns so that the curve lies nearest the rule on average
            row = np.asarray(row, float)
            shown = np.full_like(row, np.nan)
            ok = np.isfinite(row)
            if ok.any():
                shown[ok] = np.rad2deg(np.unwrap(np.deg2rad(row[ok])))
                shown -= 360.0 * np.round(np.nanmean(shown - rule) / 360.0)
            ax.plot(d3, shown, mk + "-", ms=5, lw=0.8, label=f"eta lag {d1:.0f} deg")
        ax.set_xlabel("lag of alpha behind theta, delta3 [deg]")
        ax.set_title(f"beta lags theta by {d2:.0f} deg")
        ax.set_xticks(range(0, 361, 60))

    fig, axes, _ = _panels_by_lag((180.0, 0.0), panel, figsize=(10, 4))
    axes[0].set_ylabel("circular mean slant sigma [deg]")
    for ax in axes:
        ax.plot([0, 360], [-180, 180], "k:", lw=0.8, label="paper's rule sigma = delta3 - 180")
    axes[0].legend()
    fig.suptitle("Fig 11: slant against the phase of forearm yaw")
    return save_figure(fig, path)


# ----------------------------------------------------------------------------- tables


def write_csv(path: Path, header: Sequence[str], rows: Sequence[Sequence[Any]]) -> Path:
    """Write a CSV table atomically (floats with 6 significant digits)."""
    return _write_table(path, rows, header, float_format=".6g")


#: Seeds of the simulation over which the report gives its statistics (mean, SD and
#: min to max, from the study's seed on): in a quick run (20 draws on a 30-degree
#: grid, a fraction of a second a seed) and at the default size (100 draws on 15
#: degrees, seconds a seed).
N_SEEDS_QUICK, N_SEEDS_DEFAULT = 5, 4

#: The numbers of the report's comparison rows that come from the random draws: each
#: is computed for every seed (``StudyResult.per_seed``).
SEED_KEYS: tuple[str, ...] = (
    "fig8_mean_abs_elevation_out_of_phase_deg", "fig8_mean_abs_elevation_in_phase_deg",
    "power_law_beta_vetted_simulated_median", "power_law_beta_legacy_simulated_median",
    "fig9_same_sign_mean_abs_azimuth_out_of_phase_deg",
    "fig9_opposite_sign_mean_abs_azimuth_out_of_phase_deg",
    "fig9_r_out_of_phase", "fig9_r_lag120",
    "fig10_alpha60_in_phase_mean_abs_azimuth_deg",
    "fig10_alpha60_out_of_phase_mean_abs_azimuth_deg",
    "fig11_r_out_of_phase", "fig11_r_in_phase",
    "fig11_rms_residual_out_of_phase_deg", "fig11_rms_residual_in_phase_deg",
    "fig11_eta_spread_out_of_phase_deg", "fig11_eta_spread_in_phase_deg",
)


#: Caption of each figure of the simulation (what it shows and what to look at).
FIGURE_CAPTIONS: dict[str, str] = {
    "drawing_fig8_elevation.png": (
        "Fig 8: mean and SD (error bars) of the planar elevation |Psi| against the lag of "
        "beta behind theta; red squares: the paper's 17 deg (out of phase, 180) and 49 deg "
        "(in phase, 0 and 360). Look for a minimum at 180 deg. The figures show the first "
        "seed; the comparison rows give the mean over the seeds."),
    "drawing_fig9_azimuth_maps.png": (
        "Fig 9: mean azimuth |chi| (colour, 0 = frontal plane, 90 = sagittal) over the lags "
        "of eta and alpha behind theta; beta lagging 180 (left) and 120 deg (right). White "
        "lines: the 20, 45 and 70 deg contours; dashed: equal lags. Look for low |chi| "
        "where the two yaw lags are in the same half-cycle."),
    "drawing_fig10_azimuth.png": (
        "Fig 10: azimuth chi (axial mean +- SD, blue; mean |chi|, black dots) against the "
        "lag of eta behind theta, alpha lagging 60 (top) and 240 deg (bottom); the red "
        "vertical line marks eta in phase with alpha, where the plane is most frontal."),
    "drawing_fig11_slant.png": (
        "Fig 11: circular mean slant sigma against the lag of alpha, for eta lags 0, 60, "
        "120, 180 deg; beta out of phase (left) and in phase (right). Dotted: the paper's "
        "rule sigma = delta3 - 180 deg. Slant is an angle: each curve is unwrapped along "
        "delta3 (no 360-deg jumps) and moved by whole turns to lie nearest the rule, so "
        "values beyond +-180 deg are the same planes as 360 deg lower or higher."),
}


@dataclass
class StudyResult:
    """Everything the study wrote and measured.

    Attributes:
        metrics: numbers of :func:`correlations` plus the run settings (of the first
            seed), and the mean and SD over the seeds of each of :data:`SEED_KEYS`
            (``<key>_seed_mean``, ``<key>_seed_sd``).
        figures: PNG paths with captions.
        tables: caption to CSV/JSON path.
        ranges_deg: the random ranges used [deg].
        per_seed: for every seed (the first is the study's), the numbers of
            :data:`SEED_KEYS`.
    """

    metrics: dict[str, float]
    figures: list[tuple[Path, str]] = field(default_factory=list)
    tables: dict[str, Path] = field(default_factory=dict)
    ranges_deg: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    per_seed: list[dict[str, float]] = field(default_factory=list)


def run_study(
    out_dir: Path,
    *,
    quick: bool = False,
    seed: int = 0,
    ranges: RandomRanges | None = None,
    progress: Progress | None = None,
) -> StudyResult:
    """Run the simulation study and write its figures and tables in ``out_dir``.

    The figures and tables are those of ``seed``; the statistics of the comparison rows
    (:data:`SEED_KEYS`) are also computed for the next seeds (:data:`N_SEEDS_QUICK` or
    :data:`N_SEEDS_DEFAULT` seeds in all), for their spread.

    Args:
        out_dir: output folder (created).
        quick: 20 draws on a 30 degree phase grid instead of 100 on 15 degrees.
        seed: seed of the random draws (the first seed).
        ranges: random ranges (default :data:`~.simulation.PAPER_RANGES_DEG`).
        progress: called with short messages.

    Returns:
        The metrics and the files written.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    say = progress or (lambda _msg: None)
    draws, step = (20, 30.0) if quick else (100, 15.0)
    say(f"drawing: simulating {int(360 / step)}^3 phase combinations x {draws} draws")
    result = simulate(ranges, draws=draws, seed=seed, step_deg=step)
    metrics = correlations(result)
    metrics.update({"draws": float(draws), "phase_step_deg": step, "seed": float(seed)})
    say("drawing: figures and tables")
    sr = StudyResult(metrics, ranges_deg=result.ranges.degrees())
    plots = ((plot_fig8, "drawing_fig8_elevation.png"),
             (plot_fig9, "drawing_fig9_azimuth_maps.png"),
             (plot_fig10, "drawing_fig10_azimuth.png"), (plot_fig11, "drawing_fig11_slant.png"))
    sr.figures = [(plot(result, out_dir / name), FIGURE_CAPTIONS[name]) for plot, name in plots]
    f8 = fig8_statistics(result)
    sr.tables["Fig 8: |Psi| against delta2"] = write_csv(
        out_dir / "drawing_fig8.csv",
        ["delta2_deg", "mean_abs_elevation_deg", "sd_abs_elevation_deg", "motions"],
        list(zip(*(f8[k].tolist() for k in ("delta2_deg", "mean_abs_elevation_deg",
                                            "sd_abs_elevation_deg", "motions")), strict=True)))
    sr.tables.update(_curve_tables(result, out_dir))
    sr.tables["random ranges"] = write_csv(
        out_dir / "drawing_ranges.csv", ["parameter", "low_deg", "high_deg"],
        [[k, lo, hi] for k, (lo, hi) in sr.ranges_deg.items()])
    say("drawing: power-law exponent, legacy and vetted fits")
    fits = 20 if quick else 100
    metrics.update(power_law_exponents(result, n=fits, seed=seed))
    # The statistics of the report's rows over more seeds (their spread).
    seeds = [seed + k for k in range(N_SEEDS_QUICK if quick else N_SEEDS_DEFAULT)]
    say(f"drawing: the statistics over seeds {seeds[0]}-{seeds[-1]}")
    sr.per_seed = [{k: float(metrics[k]) for k in SEED_KEYS}]
    for s in seeds[1:]:
        other = simulate(ranges, draws=draws, seed=s, step_deg=step)
        m_s = {**correlations(other),
               **simulated_power_law(other, n=fits, rng=np.random.default_rng([s, 15]))}
        sr.per_seed.append({k: float(m_s[k]) for k in SEED_KEYS})
    for tag in ("out_of_phase", "in_phase"):
        fig8 = [m_s[f"fig8_mean_abs_elevation_{tag}_deg"] for m_s in sr.per_seed]
        metrics[f"fig8_{tag}_seed_min_deg"] = float(min(fig8))
        metrics[f"fig8_{tag}_seed_max_deg"] = float(max(fig8))
    for name in SEED_KEYS:
        over = np.array([m_s[name] for m_s in sr.per_seed])
        metrics[f"{name}_seed_mean"] = float(over.mean())
        metrics[f"{name}_seed_sd"] = float(over.std(ddof=1)) if len(over) > 1 else 0.0
    metrics["seeds"] = float(len(seeds))
    sr.tables["the report's statistics over seeds"] = write_csv(
        out_dir / "drawing_seeds.csv", ["seed", *SEED_KEYS],
        [[s, *(m_s[k] for k in SEED_KEYS)] for s, m_s in zip(seeds, sr.per_seed,
                                                             strict=True)])
    sr.tables["study metrics (JSON)"] = write_json(
        out_dir / "drawing_metrics.json", {"metrics": metrics, "ranges_deg": sr.ranges_deg})
    return sr


def _curve_tables(result: SimulationResult, out_dir: Path) -> dict[str, Path]:
    """The CSV tables of Figs 9-11: one block of rows per lag of each figure's panels."""

    def fig9(d2: float) -> list[list[float]]:
        m = fig9_maps(result, d2)
        return [[d2, float(d1), float(d3), float(m["mean_abs_azimuth_deg"][i, j]),
                 float(m["axial_mean_azimuth_deg"][i, j])]
                for i, d1 in enumerate(m["phases_deg"]) for j, d3 in enumerate(m["phases_deg"])]

    def fig10(d3: float) -> list[list[float]]:
        c = fig10_curves(result, d3)
        return [[d3, float(c["delta1_deg"][k]), float(c["axial_mean_azimuth_deg"][k]),
                 float(c["axial_sd_azimuth_deg"][k]), float(c["mean_abs_azimuth_deg"][k])]
                for k in range(c["delta1_deg"].size)]

    def fig11(d2: float) -> list[list[float]]:
        c = fig11_curves(result, delta2_deg=d2)
        return [[d2, float(d1), float(d3), float(c["mean_slant_deg"][a, k])]
                for a, d1 in enumerate(c["delta1_deg"]) for k, d3 in enumerate(c["delta3_deg"])]

    specs = (
        ("Fig 9: azimuth over the yaw lags", "drawing_fig9.csv", (180.0, 120.0), fig9,
         ["delta2_deg", "delta1_deg", "delta3_deg", "mean_abs_azimuth_deg",
          "axial_mean_azimuth_deg"]),
        ("Fig 10: azimuth against delta1", "drawing_fig10.csv", (60.0, 240.0), fig10,
         ["delta3_deg", "delta1_deg", "axial_mean_azimuth_deg", "axial_sd_azimuth_deg",
          "mean_abs_azimuth_deg"]),
        ("Fig 11: slant against delta3", "drawing_fig11.csv", (180.0, 0.0), fig11,
         ["delta2_deg", "delta1_deg", "delta3_deg", "mean_slant_deg"]),
    )
    return {caption: write_csv(out_dir / name, header,
                               [row for lag in lags for row in block(lag)])
            for caption, name, lags, block, header in specs}


def simulated_power_law(result: SimulationResult, *, n: int,
                        rng: np.random.Generator) -> dict[str, float]:
    """The power-law exponent ``beta`` of ``n`` simulated drawings, both fits.

    The drawings have beta and theta 180 deg out of phase and random yaw lags and
    draws (from ``rng``), noise-free, 256 samples per cycle; see
    :func:`power_law_exponents`.

    Returns:
        ``power_law_beta_{legacy,vetted}_simulated_{median,sd}`` and
        ``power_law_simulated_fitted`` (drawings with an exponent).
    """
    i180 = int(np.argmin(np.abs(np.rad2deg(result.phases) - 180.0)))
    t = np.linspace(0.0, 1.0, 256, endpoint=False)
    leg, vet = [], []
    shape = result.elevation.shape
    for _ in range(n):
        i1, i3, k = (int(rng.integers(0, m)) for m in (shape[0], shape[2], shape[3]))
        if result.degenerate[i1, i180, i3, k]:
            continue
        pos = wrist_trajectory(result.sinusoids(i1, i180, i3, k), t, 1.0, 1.0, 1.0)
        try:
            leg.append(1.0 - fit_power_law(t, pos).exponent)
            vet.append(fit_speed_curvature(t, pos).beta)
        except ArmPostureError:  # a straight or circular path: no exponent
            continue
    return {"power_law_beta_legacy_simulated_median": float(np.median(leg)),
            "power_law_beta_vetted_simulated_median": float(np.median(vet)),
            "power_law_beta_legacy_simulated_sd": float(np.std(leg)),
            "power_law_beta_vetted_simulated_sd": float(np.std(vet)),
            "power_law_simulated_fitted": float(len(vet))}


def power_law_exponents(result: SimulationResult, *, n: int = 100,
                        seed: int = 0) -> dict[str, float]:
    """The power-law exponent ``beta`` (speed form, 1/3 for the 2/3 law), two fits.

    Legacy: least squares of ``log omega`` on ``log kappa``
    (:func:`~armposture.drawing.fit_power_law`); vetted: ``v`` on ``kappa`` by bisquare
    IRLS (:func:`~armposture.drawing.kinematics.fit_speed_curvature`, Fraser et al.
    2025). On ``n`` simulated drawings with beta and theta 180 deg out of phase (random
    yaw lags and draws, noise-free, 256 samples per cycle), and on the paper's ellipse
    (Figs 2-3: period 1.22 s, 40-120 cm/s, so semi-axes 23.3 and 7.8 cm) sampled at
    100 Hz over 5 cycles, noise-free and with 1 mm white noise (20 repetitions;
    Butterworth 10 Hz + finite differences for the legacy fit, Savitzky-Golay for the
    vetted one).

    Returns:
        ``power_law_beta_*`` medians and SDs (:func:`simulated_power_law`), and the
        ellipse's means and SDs over the noise draws.
    """
    from scipy.signal import butter, filtfilt

    rng = np.random.default_rng([seed, 15])
    out = simulated_power_law(result, n=n, rng=rng)
    w = 2 * np.pi / 1.22
    te = np.arange(0.0, 5 * 1.22, 0.01)
    ell = np.stack([1.2 / w * np.cos(w * te), 0.4 / w * np.sin(w * te), 0 * te], axis=1)
    out["power_law_beta_vetted_paper_ellipse"] = fit_speed_curvature(te, ell).beta
    out["power_law_beta_legacy_paper_ellipse"] = 1.0 - fit_power_law(te, ell).exponent
    bb, aa = butter(2, 10.0 / 50.0)
    leg_n, vet_n = [], []
    for _ in range(20):
        noisy = ell + rng.normal(0.0, 0.001, ell.shape)
        f = filtfilt(bb, aa, noisy, axis=0)
        leg_n.append(1.0 - fit_power_law(te[17:-17], f[17:-17], method="gradient").exponent)
        vet_n.append(fit_speed_curvature(te, noisy, derivatives="savgol").beta)
    out["power_law_beta_legacy_paper_ellipse_1mm"] = float(np.mean(leg_n))
    out["power_law_beta_vetted_paper_ellipse_1mm"] = float(np.mean(vet_n))
    out["power_law_beta_legacy_paper_ellipse_1mm_sd"] = float(np.std(leg_n, ddof=1))
    out["power_law_beta_vetted_paper_ellipse_1mm_sd"] = float(np.std(vet_n, ddof=1))
    return out


def _over_seeds(per_seed: Sequence[Mapping[str, float]], keys: Sequence[str], digits: int,
                sign: float = 1.0) -> tuple[float | str, str]:
    """The ``ours`` cell and its spread over the seeds, for one or more metrics."""
    values = [[sign * m[k] for k in keys] for m in per_seed]
    return over_seeds(values if len(keys) > 1 else [v[0] for v in values], digits=digits)


def _comparisons(m: Mapping[str, float], ranges_deg: Mapping[str, tuple[float, float]],
                 per_seed: Sequence[Mapping[str, float]]) -> list[Comparison]:
    """The simulation's rows: each number the mean over the seeds, with its spread."""
    rng_txt = ", ".join(f"{k} {lo:g}..{hi:g}" for k, (lo, hi) in ranges_deg.items())
    ranges_why = (
        "the paper's table of the random ranges is missing from its text (only the 17 "
        "and 49 deg survive), so the ranges are ours, chosen to encompass its "
        f"experimental values (Figs 3, 5, Table 1): {rng_txt} deg; mean |Psi| follows the "
        "elevation amplitudes theta1, beta1 and the mean beta0, so other ranges move it")
    quadrant_why = (
        "the paper states the limits of the Appendix (A2: planes frontal or sagittal for "
        "small yaw amplitudes); ours is the mean over the whole quadrant and over the "
        "random draws, where lags near the quadrant's edges (sin delta near 0) and the "
        "random yaw means eta0, alpha0 give planes in between, so the mean cannot reach "
        "0 or 90")

    def row(quantity: str, keys: Sequence[str], digits: int, paper: float | str, unit: str,
            note: str, source: str, sign: float = 1.0) -> Comparison:
        ours, spread = _over_seeds(per_seed, keys, digits, sign)
        return Comparison(quantity, ours, paper, unit, note, source, spread)

    return [
        row("mean |Psi|, beta and theta 180 deg out of phase",
            ["fig8_mean_abs_elevation_out_of_phase_deg"], 1, 17.0, "deg", ranges_why,
            "002 Fig 8"),
        row("mean |Psi|, beta and theta in phase", ["fig8_mean_abs_elevation_in_phase_deg"],
            1, 49.0, "deg", "the same ranges as the row above", "002 Fig 8"),
        row("power-law beta (v ~ kappa^-beta), simulated drawings, vetted / legacy fit",
            ["power_law_beta_vetted_simulated_median", "power_law_beta_legacy_simulated_median"],
            3, "1/3 (2/3 law)", "",
            f"median of {int(m['power_law_simulated_fitted'])} motions a seed, beta 180 deg. "
            "The 2/3 law is exact for an ellipse drawn by sinusoids (the noise-free ellipse "
            "row below gives 0.333); the simulated wrist paths are sinusoids of the "
            "orientation angles mapped through the arm's geometry (eq 14), so they are "
            "distorted ellipses whose speed does not follow kappa^-1/3 exactly. The legacy "
            "fit (least squares of log omega on log kappa, eq 1) flattens its slope where "
            "log kappa varies little against the scatter about the law, which raises "
            "beta = 1 - slope; the vetted fit (v on kappa, bisquare IRLS, Fraser et al. "
            "2025) is robust to that scatter", "002 eq 1"),
        Comparison("power-law beta, the paper's ellipse (Figs 2-3), 1 mm noise, vetted / "
                   "legacy", f"{m['power_law_beta_vetted_paper_ellipse_1mm']:.3f} / "
                   f"{m['power_law_beta_legacy_paper_ellipse_1mm']:.3f}", "1/3", "",
                   f"noise-free: {m['power_law_beta_vetted_paper_ellipse']:.3f} / "
                   f"{m['power_law_beta_legacy_paper_ellipse']:.3f}, the law exactly; 1 mm "
                   "of white noise on the positions reaches the curvature through the "
                   "second derivatives and biases both fits low", "002 eq 1, Fig 3",
                   f"± {m['power_law_beta_vetted_paper_ellipse_1mm_sd']:.3f} / ± "
                   f"{m['power_law_beta_legacy_paper_ellipse_1mm_sd']:.3f} (SD over the 20 "
                   "noise draws)"),
        row("mean |chi|, yaw lags in the same / opposite half-cycles (beta 180)",
            ["fig9_same_sign_mean_abs_azimuth_out_of_phase_deg",
             "fig9_opposite_sign_mean_abs_azimuth_out_of_phase_deg"], 0, "near 0 / near 90",
            "deg", quadrant_why + " (quadrants: the sign of sin delta1 and sin delta3)",
            "002 Fig 9, A2"),
        row("r(|eta-alpha phase difference|, mean |chi|), beta lag 180 / 120",
            ["fig9_r_out_of_phase", "fig9_r_lag120"], 2, "correlated / no such correlation",
            "", "Pearson r over the grid of the two yaw lags", "002 Fig 9"),
        row("mean |chi|, eta in phase / out of phase with alpha (alpha lag 60)",
            ["fig10_alpha60_in_phase_mean_abs_azimuth_deg",
             "fig10_alpha60_out_of_phase_mean_abs_azimuth_deg"], 0, "near 0 / near 90", "deg",
            "the paper's limits are those of the Appendix for small yaw amplitudes; ours "
            "is the mean over the random draws at these lags, whose random yaw means "
            "(eta0 0..60, alpha0 -60..0 deg) and amplitudes up to 25 deg tilt each plane "
            "away from the limit, so the mean lies between 0 and 90 (Fig 10's error bars "
            "show the same spread of the planes)", "002 Fig 10"),
        row("r(phase of alpha as a lead, slant), beta 180 / in phase",
            ["fig11_r_out_of_phase", "fig11_r_in_phase"], 3,
            "-0.977 (experiment, Fig 7) / (no number: the rule fails in phase)", "",
            "our delta3 is the lag of alpha behind theta and the paper plots the phase as a "
            "lead, so r is taken with the lead (-delta3), which flips only its sign. The "
            "paper's r is of its experiments (Fig 7), ours of the simulation (Fig 11), "
            "whose random yaw amplitudes and means scatter the slant about the rule; in "
            "phase the paper gives no number, only that the rule no longer holds",
            "002 Figs 7, 11", sign=-1.0),
        row("RMS slant residual from sigma = delta3 - 180, beta 180 / in phase",
            ["fig11_rms_residual_out_of_phase_deg", "fig11_rms_residual_in_phase_deg"], 0,
            "small / larger", "deg", "circular residual, over the grid and the eta lags",
            "002 Fig 11"),
        row("spread of slant across eta lags, beta 180 / in phase",
            ["fig11_eta_spread_out_of_phase_deg", "fig11_eta_spread_in_phase_deg"], 0,
            "little dependence / stronger", "deg",
            "largest circular difference of the mean slant between the eta lags 0, 60, "
            "120, 180 deg, mean over delta3", "002 Fig 11"),
    ]


def report_section(out_dir: Path, *, quick: bool, progress: Progress | None = None) -> Section:
    """The drawing simulation and the inverse as a report section.

    A :class:`~armposture.report.section.ReportSection` (its arguments are documented
    there): :func:`run_study` and :func:`run_inverse_study` in ``out_dir``.
    """
    out_dir = Path(out_dir)
    sr = run_study(out_dir, quick=quick, progress=progress)
    inv = run_inverse_study(out_dir, quick=quick, progress=progress)
    metrics = dict(sr.metrics)
    metrics.update(inv.metrics)
    comparisons = _comparisons(sr.metrics, sr.ranges_deg, sr.per_seed) + inv.comparisons
    summary = (
        "Simulated data only. Sinusoidal orientation angles (the second eq 15 of "
        "Soechting and Terzuolo 1986) with random means and amplitudes, arm and forearm "
        f"of equal length, {int(metrics['draws'])} random draws for every combination of "
        f"the three phase lags in {metrics['phase_step_deg']:g} degree steps; each wrist "
        "motion analysed like a recording (normal from the cycle average of V x A, eq 12, "
        "eq 13a). The paper's table of random ranges is lost; the ranges used are listed "
        "in the comparisons and in drawing_ranges.csv. The inverse builds sinusoid "
        "parameters for requested planes by the paper's rules and maps them to EXO-UL7 "
        "joint trajectories."
    )
    scenes = []
    if inv.example is not None:
        from ..report.section import PostureScene

        scenes.append(PostureScene(
            title="EXO-UL7 drawing a circle (chi = 20, Psi = -20 deg)",
            postures={"drawing": inv.example.q}, side="right",
            caption="joint angles from the inverse: the paper's rules refined, swivel-angle "
                    "IK, one branch along the figure; period 1.2 s",
            fps=100.0))
    return Section(key="drawing", title="Drawing movements (Soechting and Terzuolo 1986)",
                   summary=summary, figures=sr.figures + inv.figures,
                   tables={**sr.tables, **inv.tables}, comparisons=comparisons,
                   metrics={k: float(v) for k, v in metrics.items()}, scenes=scenes)


# ------------------------------------------------------------------- the inverse study


@dataclass
class InverseStudy:
    """The inverse run over a grid of requested planes.

    Attributes:
        rows: one dict per request (angles in degrees, ``_deg``).
        metrics: summary numbers.
        comparisons: report comparisons.
        figures: PNG paths with captions.
        tables: caption to path.
        example: the EXO-UL7 joint trajectory of the example circle (chi = 20,
            Psi = -20 deg, period 1.2 s, 120 samples).
    """

    rows: list[dict[str, Any]]
    metrics: dict[str, float]
    comparisons: list[Comparison] = field(default_factory=list)
    figures: list[tuple[Path, str]] = field(default_factory=list)
    tables: dict[str, Path] = field(default_factory=dict)
    example: JointTrajectory | None = None


#: Centres of the requested figures, right arm, base frame [m] (x mirrored for the left).
CENTRES: dict[str, tuple[float, float, float]] = {
    "front": (0.05, 0.32, -0.12),
    "high lateral": (0.25, 0.25, 0.20),
    "across the body": (-0.25, 0.30, -0.05),
    "near full reach": (0.05, 0.49, 0.0),
    "behind the trunk": (0.10, -0.20, -0.30),
    "far lateral": (0.45, 0.0, 0.10),
    "out of reach": (0.05, 0.56, 0.0),
}


def _requests(quick: bool, side: Side) -> list[tuple[str, FigureRequest]]:
    """The grid of requests: every plane at the front centre, fewer at the others."""
    sx = 1.0 if side == "right" else -1.0
    out = []
    chis: tuple[float, ...] = (-30.0, 0.0, 30.0) if quick else (-60.0, -30.0, 0.0, 30.0, 60.0)
    psis: tuple[float, ...] = ((-30.0, 0.0, 30.0, 60.0) if quick else
                               (-75.0, -60.0, -45.0, -30.0, -15.0, 0.0, 15.0, 30.0, 45.0,
                                60.0, 75.0))
    for name, c in CENTRES.items():
        if name != "front":
            if quick:
                continue
            chis, psis = (-30.0, 0.0, 30.0), (-30.0, 0.0, 60.0)
        centre = np.array([sx * c[0], c[1], c[2]])
        out += [(name, FigureRequest(np.deg2rad(a), np.deg2rad(p), -np.pi / 2, 0.05, centre,
                                     side)) for a in chis for p in psis]
    return out


def run_inverse_study(out_dir: Path, *, quick: bool = False, side: Side = "right",
                      progress: Progress | None = None) -> InverseStudy:
    """Run the inverse for a grid of requested planes and map it to the EXO-UL7.

    Args:
        out_dir: folder for the table (``drawing_inverse.csv``), the JSON summary and
            the figure.
        quick: a small grid.
        side: the drawing arm.
        progress: called with short messages.

    Returns:
        The rows, metrics and comparisons.
    """
    from .. import load_exo_ul7

    out_dir = Path(out_dir)
    say = progress or (lambda _msg: None)
    arm = load_exo_ul7(side)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    reqs = _requests(quick, side)
    say(f"drawing: inverse for {len(reqs)} requested figures")
    rows: list[dict[str, Any]] = []
    t = np.linspace(0.0, 1.0, 50, endpoint=False)
    for centre_name, req in reqs:
        row: dict[str, Any] = {
            "centre": centre_name, "centre_x_m": req.centre[0], "centre_y_m": req.centre[1],
            "centre_z_m": req.centre[2], "azimuth_deg": np.rad2deg(req.azimuth),
            "elevation_deg": np.rad2deg(req.elevation),
            "slant_deg": np.rad2deg(req.slant), "size_m": req.size}
        try:
            s = solve_figure(req, l1, l2)
        except ArmPostureError as exc:
            row.update(status=f"failed: {type(exc).__name__}")
            rows.append(row)
            continue
        jt = joint_trajectory(arm, s.parameters, t, 1.0, side)
        row.update(
            status="ok" if s.converged else "not converged",
            rules_azimuth_deg=np.rad2deg(s.rules_achieved[0]),
            rules_elevation_deg=np.rad2deg(s.rules_achieved[1]),
            rules_slant_deg=np.rad2deg(s.rules_achieved[2]),
            rules_plane_error_deg=np.rad2deg(s.rules_plane_error),
            rules_slant_error_deg=abs(np.rad2deg(wrap_angle(
                float(s.rules_achieved[2] - req.slant)))),
            azimuth_achieved_deg=np.rad2deg(s.achieved[0]),
            elevation_achieved_deg=np.rad2deg(s.achieved[1]),
            plane_error_deg=np.rad2deg(s.plane_error), slant_error_deg=np.rad2deg(s.slant_error),
            size_error=s.size_error, centre_error_m=s.centre_error,
            delta1_deg=np.rad2deg(float(s.parameters.delta1)) % 360,
            delta3_deg=np.rad2deg(float(s.parameters.delta3)) % 360,
            theta1_deg=np.rad2deg(float(s.parameters.theta1)),
            beta1_deg=np.rad2deg(float(s.parameters.beta1)),
            rejected_by_limits=jt.rejected_fraction,
            max_joint_step_deg=_max_step_deg(jt.q[:, :4]),
            swivel_min_deg=np.rad2deg(jt.swivel.min()), swivel_max_deg=np.rad2deg(jt.swivel.max()))
        rows.append(row)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    table = write_csv(out_dir / "drawing_inverse.csv", keys,
                      [[r.get(k, "") for k in keys] for r in rows])

    def sel(cond: Any, key: str) -> np.ndarray:
        return np.array([r[key] for r in rows if key in r and cond(r)], float)

    def low(r: dict[str, Any]) -> bool:
        return abs(r["elevation_deg"]) < 45.0 and r["centre"] != "out of reach"

    def high(r: dict[str, Any]) -> bool:
        return abs(r["elevation_deg"]) >= 45.0 and r["centre"] != "out of reach"
    m = {
        "inverse_requests": float(len(rows)),
        "inverse_max_plane_error_low_deg": float(np.max(sel(low, "plane_error_deg"))),
        "inverse_max_rules_plane_error_low_deg": float(np.max(sel(low, "rules_plane_error_deg"))),
        "inverse_median_rules_plane_error_low_deg": float(np.median(sel(low,
                                                          "rules_plane_error_deg"))),
        "inverse_median_rules_slant_error_low_deg": float(np.median(sel(low,
                                                          "rules_slant_error_deg"))),
        "inverse_failed_low": float(sum(1 for r in rows if low(r) and r["status"] != "ok")),
        "inverse_failed_high": float(sum(1 for r in rows if high(r) and r["status"] != "ok")),
        "inverse_rules_within_5deg_low": float(np.mean(sel(low, "rules_plane_error_deg") < 5)),
        "inverse_rules_within_5deg_high": float(np.mean(sel(high, "rules_plane_error_deg") < 5)),
        "inverse_requests_with_limit_rejections": float(np.sum(sel(lambda r: True,
                                                        "rejected_by_limits") > 0)),
        "inverse_max_joint_step_front_deg": float(np.max(sel(
            lambda r: r["centre"] == "front", "max_joint_step_deg"))),
        "inverse_out_of_reach_failed": float(sum(1 for r in rows if r["centre"] == "out of reach"
                                                 and r["status"] != "ok")),
        "inverse_out_of_reach_requests": float(sum(1 for r in rows
                                                   if r["centre"] == "out of reach")),
    }
    atomic = write_json(out_dir / "drawing_inverse.json", {"metrics": m, "rows": rows})
    comps = [
        Comparison("inverse: largest plane error, requested |Psi| < 45 deg",
                   round(m["inverse_max_plane_error_low_deg"], 3),
                   "(not in the paper; our target < 5)", "deg",
                   "rules then refinement on eq 14 with delta2 = 180 deg fixed", "002 A1-A3"),
        Comparison("inverse: plane error of the rules alone, |Psi| < 45 deg (median / max)",
                   f"{m['inverse_median_rules_plane_error_low_deg']:.1f} / "
                   f"{m['inverse_max_rules_plane_error_low_deg']:.1f}", "(not in paper)", "deg",
                   "linear rules of Figs 6-7 and eqs A2-A3", "002"),
        Comparison("inverse: slant error of the rules alone, |Psi| < 45 deg (median)",
                   round(m["inverse_median_rules_slant_error_low_deg"], 1), "(not in paper)",
                   "deg", "rule sigma = delta3 - 180 deg (frontal linearisation)", "002 Fig 7"),
        Comparison("inverse: requests with postures outside the EXO-UL7 joint limits",
                   f"{int(m['inverse_requests_with_limit_rejections'])} of "
                   f"{int(m['inverse_requests'])}", "(not in paper)", "",
                   f"{int(m['inverse_out_of_reach_failed'])} requests with the centre out of "
                   "reach fail with UnreachableError", ""),
    ]
    figures = [(plot_inverse(rows, out_dir / "drawing_inverse_planes.png"),
                "Inverse: achieved against requested planar elevation (left) and azimuth "
                "(right), by the paper's rules alone (open circles) and after refinement "
                "(dots; delta2 = 180 deg kept). Dotted: achieved = requested. Grey bands: "
                "|Psi| > 45 deg, left out of the report's plane-error rows (they are for "
                "|Psi| < 45 deg). Look for the dots on the dotted line outside the bands.")]
    example = FigureRequest(np.deg2rad(20.0), np.deg2rad(-20.0), np.deg2rad(-90.0), 0.05,
                            reqs[0][1].centre, side)
    sol = solve_figure(example, l1, l2)
    jt = joint_trajectory(arm, sol.parameters, np.linspace(0.0, 1.2, 120, endpoint=False), 1.2,
                          side)
    figures.append((plot_joint_trajectory(jt, out_dir / "drawing_inverse_joints.png"),
                    "Inverse: EXO-UL7 joint angles q1-q4 (solid) and swivel angle (black "
                    "dashed) along one period of a circle drawn in the plane chi = 20, Psi = "
                    "-20 deg (period 1.2 s); red crosses would mark samples outside the joint "
                    "limits. Look for smooth, closed curves: the motion can repeat."))
    joints = write_csv(out_dir / "drawing_inverse_joints.csv",
                       ["time_s", *(f"q{i + 1}_rad" for i in range(jt.q.shape[1])),
                        "swivel_rad", "within_limits"],
                       [[float(t_), *map(float, q_), float(s_), bool(ok)] for t_, q_, s_, ok in
                        zip(jt.time, jt.q, jt.swivel, jt.within_limits, strict=True)])
    return InverseStudy(rows, m, comps, figures, {
        "inverse: requested vs achieved planes": table, "inverse summary (JSON)": atomic,
        "inverse: example EXO-UL7 joint trajectory": joints}, example=jt)


def _max_step_deg(q: np.ndarray) -> float:
    """Largest change of a joint angle between consecutive samples, the cycle closed."""
    step = np.diff(q, axis=0, append=q[:1])
    # kept (not kinematics.wrap_angle): the stored max_joint_step_deg keeps its bits
    return float(np.rad2deg(np.max(np.abs(np.angle(np.exp(1j * step))))))


def plot_inverse(rows: list[dict[str, Any]], path: Path) -> Path:
    """Achieved against requested elevation and azimuth (rules and refined); PNG."""
    plt = pyplot()
    ok = [r for r in rows if "rules_elevation_deg" in r]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, key, ach in ((axes[0], "elevation_deg", "elevation_achieved_deg"),
                         (axes[1], "azimuth_deg", "azimuth_achieved_deg")):
        req = np.array([r[key] for r in ok])
        ax.plot(req, [r["rules_" + key] for r in ok], "o", mfc="none", label="rules alone")
        ax.plot(req, [r[ach] for r in ok], "k.", label="refined")
        lim = [-90, 90]
        ax.plot(lim, lim, "k:", lw=0.8)
        ax.set_xlabel(f"requested {key.replace('_deg', '')} [deg]")
        ax.set_ylabel(f"achieved {key.replace('_deg', '')} [deg]")
        ax.axvspan(-90, -45, color="0.9") if key == "elevation_deg" else None
        ax.axvspan(45, 90, color="0.9") if key == "elevation_deg" else None
    axes[0].legend()
    fig.suptitle("Inverse: the paper's rules (delta2 = 180 deg) and their refinement")
    return save_figure(fig, path)


def plot_joint_trajectory(jt: JointTrajectory, path: Path) -> Path:
    """EXO-UL7 joint angles and swivel angle of a drawing motion; PNG."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for i in range(4):
        ax.plot(jt.time, np.rad2deg(jt.q[:, i]), label=f"q{i + 1}")
    ax.plot(jt.time, np.rad2deg(jt.swivel), "k--", label="swivel")
    bad = ~jt.within_limits
    if bad.any():
        ax.plot(jt.time[bad], np.zeros(bad.sum()), "rx", label="outside limits")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angle [deg]")
    ax.legend(ncol=3)
    return save_figure(fig, path)
