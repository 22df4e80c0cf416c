"""The simulation study of Figs 8-11: statistics, figures, tables and report section.

Statistics over the random draws, for each phase combination:

* elevation (Fig 8): mean and SD of ``|Psi|`` over every ``delta1, delta3`` and draw,
  as a function of the lag ``delta2`` of ``beta`` behind ``theta``;
* azimuth (Figs 9-10): ``chi`` is an *axial* quantity (the normal is a line; with the
  ``b_x > 0`` convention ``chi = +90`` and ``-90`` degrees are the same sagittal
  plane), so its mean is the axial mean ``arg(mean(exp(2 i chi))) / 2`` and its SD the
  circular SD of ``2 chi`` halved. The contour maps show the mean of ``|chi|``
  (0: frontal plane, 90 degrees: sagittal plane);
* slant (Fig 11): circular mean of ``sigma``. The slant jumps where the figure
  degenerates to a line or its plane passes through the sagittal plane (the normal
  flips with the ``b_x > 0`` convention, the ambiguity the paper itself notes), so
  it is shown on the branch nearest to the rule line ``sigma = delta3 - 180 deg``
  (the frontal-plane linearisation of eq 14 with ``delta2 = 180``); its relation to
  the lag ``delta3`` of ``alpha`` is the Pearson r of ``delta3`` with that ``sigma``,
  and the RMS circular residual from the rule line.

The 8 phase combinations with every lag 0 or 180 degrees move the wrist back and
forth along one arc: they enclose no area, have no plane, and are excluded (and
counted) from every statistic.
"""

from __future__ import annotations

import csv
import json
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..io_utils import atomic_write, atomic_write_figure, atomic_write_text
from ..report import Comparison, Progress, Section
from .simulation import RandomRanges, SimulationResult, simulate

__all__ = [
    "PAPER_FIG8_DEG",
    "StudyResult",
    "fig8_statistics",
    "fig9_maps",
    "fig10_curves",
    "fig11_curves",
    "correlations",
    "run_study",
    "report_section",
]

#: The paper's Fig 8 statistic: mean |Psi| with beta and theta 180 degrees out of
#: phase, and in phase [deg].
PAPER_FIG8_DEG = {"out_of_phase": 17.0, "in_phase": 49.0}


def _quiet(func: Any) -> Any:
    """Run a NumPy nan-reduction without the 'Mean of empty slice' warning.

    The empty slices are the degenerate phase combinations (no plane), which stay NaN.
    """
    def wrapped(*args: Any, **kwargs: Any) -> Any:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return func(*args, **kwargs)

    return wrapped


def _index(result: SimulationResult, lag_deg: float) -> int:
    deg = np.rad2deg(result.phases)
    i = int(np.argmin(np.abs(((deg - lag_deg + 180.0) % 360.0) - 180.0)))
    if abs(((deg[i] - lag_deg + 180.0) % 360.0) - 180.0) > 1e-9:
        raise ValueError(f"lag {lag_deg} deg is not on the phase grid {deg.tolist()}")
    return i


def _wrap(x: np.ndarray) -> np.ndarray:
    return (x + np.pi) % (2.0 * np.pi) - np.pi


@_quiet
def _axial_mean_sd(chi: np.ndarray, axis: Any) -> tuple[np.ndarray, np.ndarray]:
    z = np.exp(2j * chi)
    with np.errstate(invalid="ignore"):
        m = np.nanmean(z, axis=axis)
    r = np.clip(np.abs(m), 1e-300, 1.0)
    return np.angle(m) / 2.0, np.sqrt(-2.0 * np.log(r)) / 2.0


@_quiet
def _circular_mean(x: np.ndarray, axis: Any) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return np.angle(np.nanmean(np.exp(1j * x), axis=axis))


@_quiet
def fig8_statistics(result: SimulationResult) -> dict[str, np.ndarray]:
    """Mean and SD of ``|Psi|`` against the lag of ``beta`` behind ``theta`` (Fig 8).

    Returns:
        ``delta2_deg``, ``mean_abs_elevation_deg``, ``sd_abs_elevation_deg``, each
        ``(P,)``, and ``motions`` (analysed motions per lag, degenerate excluded).
    """
    a = np.abs(np.rad2deg(result.elevation))
    with np.errstate(invalid="ignore"):
        return {
            "delta2_deg": np.rad2deg(result.phases),
            "mean_abs_elevation_deg": np.nanmean(a, axis=(0, 2, 3)),
            "sd_abs_elevation_deg": np.nanstd(a, axis=(0, 2, 3)),
            "motions": np.sum(np.isfinite(a), axis=(0, 2, 3)),
        }


@_quiet
def fig9_maps(result: SimulationResult, delta2_deg: float) -> dict[str, np.ndarray]:
    """Azimuth over the yaw lags ``(delta1, delta3)`` for one lag of ``beta`` (Fig 9).

    Returns:
        ``mean_abs_azimuth_deg`` and ``axial_mean_azimuth_deg``, each ``(P, P)``
        indexed ``[i1, i3]``, and ``phases_deg`` ``(P,)``.
    """
    chi = result.azimuth[:, _index(result, delta2_deg)]
    with np.errstate(invalid="ignore"):
        mean_abs = np.rad2deg(np.nanmean(np.abs(chi), axis=-1))
    axial, _ = _axial_mean_sd(chi, axis=-1)
    return {"phases_deg": np.rad2deg(result.phases), "mean_abs_azimuth_deg": mean_abs,
            "axial_mean_azimuth_deg": np.rad2deg(axial)}


@_quiet
def fig10_curves(result: SimulationResult, delta3_deg: float,
                 delta2_deg: float = 180.0) -> dict[str, np.ndarray]:
    """Azimuth against the lag of ``eta`` for one lag of ``alpha`` (Fig 10).

    Returns:
        ``delta1_deg``, ``axial_mean_azimuth_deg``, ``axial_sd_azimuth_deg``,
        ``mean_abs_azimuth_deg``, each ``(P,)``.
    """
    chi = result.azimuth[:, _index(result, delta2_deg), _index(result, delta3_deg)]
    mean, sd = _axial_mean_sd(chi, axis=-1)
    with np.errstate(invalid="ignore"):
        mabs = np.rad2deg(np.nanmean(np.abs(chi), axis=-1))
    return {"delta1_deg": np.rad2deg(result.phases), "axial_mean_azimuth_deg": np.rad2deg(mean),
            "axial_sd_azimuth_deg": np.rad2deg(sd), "mean_abs_azimuth_deg": mabs}


@_quiet
def fig11_curves(result: SimulationResult, delta1_deg: Sequence[float] = (0, 60, 120, 180),
                 delta2_deg: float = 180.0) -> dict[str, np.ndarray]:
    """Circular mean slant against the lag of ``alpha``, one curve per lag of ``eta``.

    Returns:
        ``delta3_deg`` ``(P,)``, ``delta1_deg`` ``(C,)``, ``mean_slant_deg`` ``(C, P)``
        (circular mean, on the branch nearest to ``delta3 - 180``) and
        ``residual_deg`` ``(C, P)`` (circular difference from that line).
    """
    i2 = _index(result, delta2_deg)
    rule = result.phases - np.pi
    rows, res = [], []
    for d1 in delta1_deg:
        m = _circular_mean(result.slant[_index(result, d1), i2], axis=-1)
        r = _wrap(m - rule)
        res.append(np.rad2deg(r))
        rows.append(np.rad2deg(rule + r))
    return {"delta3_deg": np.rad2deg(result.phases), "delta1_deg": np.asarray(delta1_deg, float),
            "mean_slant_deg": np.array(rows), "residual_deg": np.array(res)}


def _pearson(x: np.ndarray, y: np.ndarray) -> float:
    ok = np.isfinite(x) & np.isfinite(y)
    return float(np.corrcoef(x[ok], y[ok])[0, 1])


@_quiet
def correlations(result: SimulationResult) -> dict[str, float]:
    """The relations the paper states for Figs 8-11, as numbers.

    Returns:
        A flat mapping; angles in degrees (``_deg``), correlations without unit:

        * ``fig8_*``: mean ``|Psi|`` with ``beta`` 180 degrees out of phase / in phase;
        * ``fig9_r_*``: Pearson r over the ``(delta1, delta3)`` grid between the yaw
          phase difference ``|wrap(delta1 - delta3)|`` and the mean ``|chi|``, with
          ``beta`` lagging 180 and 120 degrees; ``fig9_same_sign_*`` and
          ``fig9_opposite_sign_*``: mean ``|chi|`` where ``sin(delta1)`` and
          ``sin(delta3)`` have the same / opposite signs (the Appendix's quadrants);
        * ``fig10_*``: mean ``|chi|`` with ``eta`` in phase and 180 degrees out of
          phase with ``alpha`` (``alpha`` lagging 60 and 240 degrees);
        * ``fig11_r_*``: r between ``delta3`` and the mean slant (branch nearest the
          rule line), pooled over the ``eta`` lags 0, 60, 120, 180; ``fig11_rms_*``: RMS
          circular residual from ``sigma = delta3 - 180``; ``fig11_slope``: slant
          degrees per degree of ``delta3``; ``fig11_eta_spread_*``: mean over
          ``delta3`` of the largest circular difference of the mean slant between
          those ``eta`` lags, with ``beta`` out of phase and in phase.
    """
    out: dict[str, float] = {}
    f8 = fig8_statistics(result)
    out["fig8_mean_abs_elevation_out_of_phase_deg"] = float(
        f8["mean_abs_elevation_deg"][_index(result, 180.0)])
    out["fig8_sd_abs_elevation_out_of_phase_deg"] = float(
        f8["sd_abs_elevation_deg"][_index(result, 180.0)])
    out["fig8_mean_abs_elevation_in_phase_deg"] = float(
        f8["mean_abs_elevation_deg"][_index(result, 0.0)])
    out["fig8_sd_abs_elevation_in_phase_deg"] = float(
        f8["sd_abs_elevation_deg"][_index(result, 0.0)])
    ph = result.phases
    diff = np.rad2deg(np.abs(_wrap(ph[:, None] - ph[None, :])))
    same = np.sign(np.round(np.sin(ph), 12))[:, None] * np.sign(np.round(np.sin(ph), 12))[None]
    for d2, tag in ((180.0, "out_of_phase"), (120.0, "lag120")):
        m = fig9_maps(result, d2)["mean_abs_azimuth_deg"]
        out[f"fig9_r_{tag}"] = _pearson(diff.ravel(), m.ravel())
        out[f"fig9_same_sign_mean_abs_azimuth_{tag}_deg"] = float(np.nanmean(m[same > 0]))
        out[f"fig9_opposite_sign_mean_abs_azimuth_{tag}_deg"] = float(np.nanmean(m[same < 0]))
    for d3 in (60.0, 240.0):
        c = fig10_curves(result, d3)
        i_in = _index(result, d3)
        i_out = _index(result, (d3 + 180.0) % 360.0)
        out[f"fig10_alpha{int(d3)}_in_phase_mean_abs_azimuth_deg"] = float(
            c["mean_abs_azimuth_deg"][i_in])
        out[f"fig10_alpha{int(d3)}_out_of_phase_mean_abs_azimuth_deg"] = float(
            c["mean_abs_azimuth_deg"][i_out])
    for d2, tag in ((180.0, "out_of_phase"), (0.0, "in_phase")):
        c = fig11_curves(result, delta2_deg=d2)
        x = np.broadcast_to(c["delta3_deg"], c["mean_slant_deg"].shape)
        out[f"fig11_r_{tag}"] = _pearson(x.ravel(), c["mean_slant_deg"].ravel())
        ok = np.isfinite(c["mean_slant_deg"])
        out[f"fig11_rms_residual_{tag}_deg"] = float(np.sqrt(np.nanmean(c["residual_deg"] ** 2)))
        if tag == "out_of_phase":
            out["fig11_slope"] = float(np.polyfit(x[ok], c["mean_slant_deg"][ok], 1)[0])
        raw = np.deg2rad(c["mean_slant_deg"])
        spread = np.nanmax(np.abs(_wrap(raw[:, None] - raw[None, :])), axis=(0, 1))
        out[f"fig11_eta_spread_{tag}_deg"] = float(np.rad2deg(np.nanmean(spread)))
    out["degenerate_motions"] = float(np.count_nonzero(result.degenerate))
    out["motions"] = float(result.degenerate.size)
    with np.errstate(invalid="ignore"):
        out["mean_planarity_out_of_phase"] = float(
            np.nanmean(result.planarity[:, _index(result, 180.0)]))
    return out


# ----------------------------------------------------------------------------- plots


def _save_png(fig: Any, path: Path) -> Path:
    atomic_write_figure(path, fig, dpi=120, bbox_inches="tight")
    return path


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_fig8(result: SimulationResult, path: Path) -> Path:
    """Fig 8: mean and SD of ``|Psi|`` against the lag of ``beta``; PNG at ``path``."""
    plt = _pyplot()
    s = fig8_statistics(result)
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.errorbar(s["delta2_deg"], s["mean_abs_elevation_deg"], yerr=s["sd_abs_elevation_deg"],
                fmt="o-", capsize=3, label="simulation (this library)")
    ax.plot([180, 0, 360], [PAPER_FIG8_DEG["out_of_phase"], PAPER_FIG8_DEG["in_phase"],
                            PAPER_FIG8_DEG["in_phase"]], "s", color="C3", label="paper (text)")
    ax.set_xlabel("lag of beta behind theta, delta2 [deg]")
    ax.set_ylabel("|planar elevation Psi| [deg]")
    ax.set_xticks(range(0, 361, 60))
    ax.legend(fontsize=8)
    ax.set_title("Fig 8: planar elevation against the elevation phase")
    try:
        return _save_png(fig, path)
    finally:
        plt.close(fig)


def plot_fig9(result: SimulationResult, path: Path) -> Path:
    """Fig 9: contour maps of mean ``|chi|`` over the yaw lags; PNG at ``path``."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.3), sharey=True)
    for ax, d2 in zip(axes, (180.0, 120.0), strict=True):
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
    axes[0].set_ylabel("lag of alpha behind theta, delta3 [deg]")
    fig.colorbar(cs, ax=axes, label="mean |azimuth chi| [deg]")
    fig.suptitle("Fig 9: azimuth against the yaw phases (0 = frontal, 90 = sagittal)")
    try:
        return _save_png(fig, path)
    finally:
        plt.close(fig)


def plot_fig10(result: SimulationResult, path: Path) -> Path:
    """Fig 10: axial mean and SD of ``chi`` against ``delta1``; PNG at ``path``."""
    plt = _pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(5.5, 6), sharex=True)
    for ax, d3 in zip(axes, (60.0, 240.0), strict=True):
        c = fig10_curves(result, d3)
        ax.errorbar(c["delta1_deg"], c["axial_mean_azimuth_deg"], yerr=c["axial_sd_azimuth_deg"],
                    fmt="o-", capsize=3, label="axial mean +- SD")
        ax.plot(c["delta1_deg"], c["mean_abs_azimuth_deg"], "k.--", lw=0.8, label="mean |chi|")
        ax.axvline(d3, color="C3", lw=0.8)
        ax.set_ylabel("azimuth chi [deg]")
        ax.set_ylim(-95, 95)
        ax.set_title(f"alpha lags theta by {d3:.0f} deg, beta by 180 deg", fontsize=9)
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("lag of eta behind theta, delta1 [deg]")
    axes[1].set_xticks(range(0, 361, 60))
    try:
        return _save_png(fig, path)
    finally:
        plt.close(fig)


def plot_fig11(result: SimulationResult, path: Path) -> Path:
    """Fig 11: mean slant against ``delta3`` for four lags of ``eta``; PNG at ``path``."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, d2 in zip(axes, (180.0, 0.0), strict=True):
        c = fig11_curves(result, delta2_deg=d2)
        for d1, row, mk in zip(c["delta1_deg"], c["mean_slant_deg"], "o^v+", strict=True):
            ax.plot(c["delta3_deg"], row, mk + "-", ms=5, lw=0.8, label=f"eta lag {d1:.0f}")
        ax.set_xlabel("lag of alpha behind theta, delta3 [deg]")
        ax.set_title(f"beta lags theta by {d2:.0f} deg")
        ax.set_xticks(range(0, 361, 60))
    axes[0].set_ylabel("circular mean slant sigma [deg]")
    for ax in axes:
        ax.plot([0, 360], [-180, 180], "k:", lw=0.8)
    axes[0].legend(fontsize=8)
    fig.suptitle("Fig 11: slant against the phase of forearm yaw")
    try:
        return _save_png(fig, path)
    finally:
        plt.close(fig)


# ----------------------------------------------------------------------------- tables


def write_csv(path: Path, header: Sequence[str], rows: Sequence[Sequence[Any]]) -> Path:
    """Write a CSV table atomically."""
    with atomic_write(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for row in rows:
            w.writerow([f"{v:.6g}" if isinstance(v, float | np.floating) else v for v in row])
    return path


@dataclass
class StudyResult:
    """Everything the study wrote and measured.

    Attributes:
        metrics: numbers of :func:`correlations` plus the run settings.
        figures: PNG paths with captions.
        tables: caption to CSV/JSON path.
        ranges_deg: the random ranges used [deg].
    """

    metrics: dict[str, float]
    figures: list[tuple[Path, str]] = field(default_factory=list)
    tables: dict[str, Path] = field(default_factory=dict)
    ranges_deg: Mapping[str, tuple[float, float]] = field(default_factory=dict)


def run_study(
    out_dir: Path,
    *,
    quick: bool = False,
    seed: int = 0,
    ranges: RandomRanges | None = None,
    progress: Progress | None = None,
) -> StudyResult:
    """Run the simulation study and write its figures and tables in ``out_dir``.

    Args:
        out_dir: output folder (created).
        quick: 20 draws on a 30 degree phase grid instead of 100 on 15 degrees.
        seed: seed of the random draws.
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
    sr.figures = [
        (plot_fig8(result, out_dir / "drawing_fig8_elevation.png"),
         "Fig 8: mean and SD of |Psi| against the lag of beta behind theta (paper: 17 and "
         "49 deg out of phase / in phase)."),
        (plot_fig9(result, out_dir / "drawing_fig9_azimuth_maps.png"),
         "Fig 9: mean |chi| over the lags of eta and alpha; beta lagging 180 (left) and "
         "120 deg (right)."),
        (plot_fig10(result, out_dir / "drawing_fig10_azimuth.png"),
         "Fig 10: azimuth against the lag of eta, alpha lagging 60 and 240 deg."),
        (plot_fig11(result, out_dir / "drawing_fig11_slant.png"),
         "Fig 11: slant against the lag of alpha for eta lags 0, 60, 120, 180 deg; beta "
         "out of phase (left) and in phase (right)."),
    ]
    f8 = fig8_statistics(result)
    sr.tables["Fig 8: |Psi| against delta2"] = write_csv(
        out_dir / "drawing_fig8.csv",
        ["delta2_deg", "mean_abs_elevation_deg", "sd_abs_elevation_deg", "motions"],
        list(zip(*(f8[k].tolist() for k in ("delta2_deg", "mean_abs_elevation_deg",
                                            "sd_abs_elevation_deg", "motions")), strict=True)))
    rows = []
    for d2 in (180.0, 120.0):
        m = fig9_maps(result, d2)
        for i, d1 in enumerate(m["phases_deg"]):
            for j, d3 in enumerate(m["phases_deg"]):
                rows.append([d2, float(d1), float(d3), float(m["mean_abs_azimuth_deg"][i, j]),
                             float(m["axial_mean_azimuth_deg"][i, j])])
    sr.tables["Fig 9: azimuth over the yaw lags"] = write_csv(
        out_dir / "drawing_fig9.csv",
        ["delta2_deg", "delta1_deg", "delta3_deg", "mean_abs_azimuth_deg",
         "axial_mean_azimuth_deg"], rows)
    rows = []
    for d3 in (60.0, 240.0):
        c = fig10_curves(result, d3)
        for k in range(c["delta1_deg"].size):
            rows.append([d3, float(c["delta1_deg"][k]), float(c["axial_mean_azimuth_deg"][k]),
                         float(c["axial_sd_azimuth_deg"][k]), float(c["mean_abs_azimuth_deg"][k])])
    sr.tables["Fig 10: azimuth against delta1"] = write_csv(
        out_dir / "drawing_fig10.csv",
        ["delta3_deg", "delta1_deg", "axial_mean_azimuth_deg", "axial_sd_azimuth_deg",
         "mean_abs_azimuth_deg"], rows)
    rows = []
    for d2 in (180.0, 0.0):
        c = fig11_curves(result, delta2_deg=d2)
        for a, d1 in enumerate(c["delta1_deg"]):
            for k, d3 in enumerate(c["delta3_deg"]):
                rows.append([d2, float(d1), float(d3), float(c["mean_slant_deg"][a, k])])
    sr.tables["Fig 11: slant against delta3"] = write_csv(
        out_dir / "drawing_fig11.csv", ["delta2_deg", "delta1_deg", "delta3_deg",
                                        "mean_slant_deg"], rows)
    sr.tables["random ranges"] = write_csv(
        out_dir / "drawing_ranges.csv", ["parameter", "low_deg", "high_deg"],
        [[k, lo, hi] for k, (lo, hi) in sr.ranges_deg.items()])
    sr.tables["study metrics (JSON)"] = out_dir / "drawing_metrics.json"
    atomic_write_text(out_dir / "drawing_metrics.json",
                      json.dumps({"metrics": metrics, "ranges_deg": sr.ranges_deg}, indent=2))
    return sr


def _comparisons(m: Mapping[str, float], ranges_deg: Mapping[str, tuple[float, float]]) -> list[
        Comparison]:
    rng_txt = ", ".join(f"{k} {lo:g}..{hi:g}" for k, (lo, hi) in ranges_deg.items())
    return [
        Comparison("mean |Psi|, beta and theta 180 deg out of phase",
                   round(m["fig8_mean_abs_elevation_out_of_phase_deg"], 1), 17.0, "deg",
                   f"random ranges (deg; the paper's table is lost): {rng_txt}", "002 Fig 8"),
        Comparison("mean |Psi|, beta and theta in phase",
                   round(m["fig8_mean_abs_elevation_in_phase_deg"], 1), 49.0, "deg",
                   "same ranges", "002 Fig 8"),
        Comparison("mean |chi|, yaw lags in the same / opposite half-cycles (beta 180)",
                   f"{m['fig9_same_sign_mean_abs_azimuth_out_of_phase_deg']:.0f} / "
                   f"{m['fig9_opposite_sign_mean_abs_azimuth_out_of_phase_deg']:.0f}",
                   "near 0 / near 90", "deg", "quadrants of the Appendix (sign of sin delta)",
                   "002 Fig 9, A2"),
        Comparison("r(|eta-alpha phase difference|, mean |chi|), beta lag 180 / 120",
                   f"{m['fig9_r_out_of_phase']:.2f} / {m['fig9_r_lag120']:.2f}",
                   "correlated / no such correlation", "", "Pearson r over the 24x24 grid",
                   "002 Fig 9"),
        Comparison("mean |chi|, eta in phase / out of phase with alpha (alpha lag 60)",
                   f"{m['fig10_alpha60_in_phase_mean_abs_azimuth_deg']:.0f} / "
                   f"{m['fig10_alpha60_out_of_phase_mean_abs_azimuth_deg']:.0f}",
                   "near 0 / near 90", "deg", "", "002 Fig 10"),
        Comparison("r(delta3, slant), beta 180 / in phase",
                   f"{m['fig11_r_out_of_phase']:.3f} / {m['fig11_r_in_phase']:.3f}",
                   "-0.977 (experiment, Fig 7)", "",
                   "delta3 is a lag; the paper's negative sign corresponds to the phase taken "
                   "as a lead", "002 Figs 7, 11"),
        Comparison("RMS slant residual from sigma = delta3 - 180, beta 180 / in phase",
                   f"{m['fig11_rms_residual_out_of_phase_deg']:.0f} / "
                   f"{m['fig11_rms_residual_in_phase_deg']:.0f}", "small / larger", "deg",
                   "", "002 Fig 11"),
        Comparison("spread of slant across eta lags, beta 180 / in phase",
                   f"{m['fig11_eta_spread_out_of_phase_deg']:.0f} / "
                   f"{m['fig11_eta_spread_in_phase_deg']:.0f}",
                   "little dependence / stronger", "deg", "", "002 Fig 11"),
    ]


def report_section(out_dir: Path, *, quick: bool, progress: Progress | None = None) -> Section:
    """Run the drawing study (and the inverse) and return its report section.

    Args:
        out_dir: folder where the figures and tables are written.
        quick: a small version (a few seconds).
        progress: called with short messages.

    Returns:
        The section, with the paper comparisons.
    """
    from .inverse import run_inverse_study

    out_dir = Path(out_dir)
    sr = run_study(out_dir, quick=quick, progress=progress)
    inv = run_inverse_study(out_dir, quick=quick, progress=progress)
    metrics = dict(sr.metrics)
    metrics.update(inv.metrics)
    comparisons = _comparisons(sr.metrics, sr.ranges_deg) + inv.comparisons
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
        from ..report import PostureScene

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
