"""The reaching study: simulate the protocol, compute the statistics, write outputs.

:func:`run_study` is what ``armposture reaching`` and :func:`report_section` call.
With no recordings it runs the **simulated** protocol of
:mod:`armposture.reaching.subject` (five subjects, eight sessions of 35 trials), and
every table, figure and summary says SIMULATED. The statistics themselves are
computed by :mod:`armposture.reaching.analysis`; this module writes the tables, the
figures (:mod:`.reaching_figures`) and the report section.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..reaching.analysis import Analysis, analyse, arm_for, estimate, simulate_protocol
from ..reaching.protocol import PAPER_LABELS
from ..reaching.soechting_flanders import (
    INDEPENDENT_MODEL,
    SOECHTING_FLANDERS_SOURCE,
    default_independent_subjects,
)
from ..reaching.statistics import (
    mean_target_category,
    pair_symmetries,
    slope_category,
    start_end,
)
from ..reaching.subject import SIMULATED_LABEL, default_subjects
from ..report.section import ONE_SEED, Comparison, Section, over_seeds
from ._output import write_csv, write_json

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["Analysis", "analyse", "estimate", "simulate_protocol", "run_study",
           "report_section", "summary_dict", "write_tables", "write_figures",
           "PAPER_CONSISTENCY_DEG", "SUBJECT_MODELS", "CONVERGED_RATE_HZ", "QUICK_RATE_HZ",
           "N_SEEDS_QUICK", "N_SEEDS_DEFAULT", "subject_note"]

#: The simulated subjects available by name; the first is the default.
SUBJECT_MODELS: dict[str, Callable] = {
    INDEPENDENT_MODEL: default_independent_subjects,  # uses neither criterion
    "criterion_one": default_subjects,  # Criterion I lowered by 12-28 deg (the former default)
}
#: Sampling rate of the full study [Hz]: Criterion II's statistics have converged there
#: (experiments/reaching_convergence.py; docs/reaching.md, "Criterion II and the rate").
CONVERGED_RATE_HZ = 200.0
#: Sampling rate of the quick study [Hz]: NOT converged for Criterion II (cost).
QUICK_RATE_HZ = 25.0
#: Seeds of the simulated protocol (from seed 0) over which the report gives every
#: number (mean and spread), quick and default size. Criterion II costs about 1.3 s a
#: seed in a quick run (25 Hz) and about two minutes at the default size (200 Hz).
N_SEEDS_QUICK, N_SEEDS_DEFAULT = 5, 3


def subject_note(model: str) -> str:
    """What the simulated subject's numbers owe to its construction (for every table)."""
    if model == INDEPENDENT_MODEL:
        return ("SIMULATED Soechting-Flanders subjects (" + SOECHTING_FLANDERS_SOURCE + "; "
                "trial and subject variability our choice): posture a function of the target "
                "position only, so the measured consistency follows from the construction")
    return ("SIMULATED Criterion I-based subjects (Criterion I lowered by 12-28 deg, with "
            "hysteresis): Criterion I's consistency, slopes and higher elbow follow from the "
            "construction")

#: The paper's bounds on the per-subject median and maximum posture difference [deg].
PAPER_CONSISTENCY_DEG: dict[str, tuple[float, float]] = {
    "measured": (5.0, 10.0),  # Fig 11
    "criterion_one": (3.0, 5.0),  # Fig 12
    "criterion_two": (15.0, 35.0),  # Fig 13
}


def _csv(path: Path, rows: list[dict]) -> Path:
    return write_csv(path, rows)


def _deg(x: float) -> float:
    return round(math.degrees(x), 4) if math.isfinite(x) else math.nan


def write_tables(a: Analysis, out: Path) -> dict[str, Path]:
    """Write the CSV tables and the JSON summary; returns caption -> path."""
    out.mkdir(parents=True, exist_ok=True)
    label = SIMULATED_LABEL if a.simulated else "recorded data"
    tables: dict[str, Path] = {}
    rows = []
    for src, per in a.postures.items():
        for (subj, tgt), tp in sorted(per.items()):
            rows.append({"data": label, "source": src, "subject": subj, "target": tgt,
                         "paper_label": PAPER_LABELS.get(tgt, ""), "n_start": tp.start.size,
                         "n_end": tp.end.size, "start_mean_deg": _deg(tp.start_mean),
                         "end_mean_deg": _deg(tp.end_mean),
                         "difference_deg": _deg(tp.difference)})
    tables["start/end postures and average posture differences per target (Figs 10-13)"] = _csv(
        out / "reaching_posture_differences.csv", rows)
    rows = []
    for src, per in a.summary.items():
        pm = PAPER_CONSISTENCY_DEG.get(src, (math.nan, math.nan))
        for subj, d in per.items():
            rows.append({"data": label, "source": src, "subject": subj,
                         "median_deg": _deg(d["median"]), "max_deg": _deg(d["max"]),
                         "paper_median_below_deg": pm[0], "paper_max_below_deg": pm[1]})
    tables["per-subject median and maximum posture difference vs the paper"] = _csv(
        out / "reaching_consistency.csv", rows)
    rows = []
    for src, per in a.systematic.items():
        for (subj, tgt), e in sorted(per.items()):
            rows.append({"data": label, "source": src, "subject": subj, "target": tgt,
                         "paper_label": PAPER_LABELS.get(tgt, ""),
                         "start_error_deg": _deg(e["start"]), "end_error_deg": _deg(e["end"])})
    tables["systematic error per target (Fig 14)"] = _csv(out / "reaching_systematic.csv", rows)
    rows = []
    for src, per in a.mean_target.items():
        for (subj, tgt), e in sorted(per.items()):
            rows.append({"data": label, "source": src, "subject": subj, "target": tgt,
                         "mean_abs_error_deg": _deg(e), "category": mean_target_category(e)})
    tables["MEAN_target per target and category (Figs 16-17)"] = _csv(
        out / "reaching_mean_target.csv", rows)
    rows = []
    for i, t in enumerate(a.trials):
        row = {"data": label, "subject": t.subject, "session": t.spec.session,
               "repeat": t.spec.repeat, "start": t.spec.start, "end": t.spec.end,
               "samples": t.time.size, "duration_s": round(float(t.time[-1] - t.time[0]), 3)}
        for src, sw in a.swivels.items():
            s0, s1 = start_end(t, sw[i])
            row[f"{src}_start_deg"] = _deg(s0)
            row[f"{src}_end_deg"] = _deg(s1)
            if src in a.slopes:
                p = a.slopes[src][i]
                row[f"{src}_p_TJ"] = round(p, 4) if math.isfinite(p) else math.nan
                row[f"{src}_category"] = slope_category(p)
        rows.append(row)
    tables["every trial: start/end postures, p_TJ and category per source"] = _csv(
        out / "reaching_trials.csv", rows)
    rows = [{"data": label, "source": src, "fig9_pair_25_88_rms_deg": round(v["fig9_pair"], 4),
             "all_pairs_rms_deg": round(v["all_pairs"], 4)}
            for src, v in symmetry_summary(a).items()]
    tables["forward/backward symmetry of the swivel profiles (cf. Fig 9)"] = _csv(
        out / "reaching_fig9_symmetry.csv", rows)
    write_json(out / "reaching_summary.json", summary_dict(a), sort_keys=True)
    tables["summary (JSON)"] = out / "reaching_summary.json"
    return tables


def summary_dict(a: Analysis) -> dict:
    """Headline numbers (degrees) as a JSON-ready dict."""
    out: dict = {"data": SIMULATED_LABEL if a.simulated else "recorded data",
                 "subjects": a.subjects, "trials": len(a.trials), "notes": a.notes}
    for src, per in a.summary.items():
        out[f"{src}_median_deg"] = {s: _deg(d["median"]) for s, d in per.items()}
        out[f"{src}_max_deg"] = {s: _deg(d["max"]) for s, d in per.items()}
    for src, v in symmetry_summary(a).items():
        out[f"{src}_fig9_symmetry_rms_deg"] = v["fig9_pair"]
        out[f"{src}_pair_symmetry_rms_deg"] = v["all_pairs"]
    for src, slopes in a.slopes.items():
        cats = Counter(slope_category(p) for p in slopes)
        out[f"{src}_trajectory_categories"] = dict(cats)
        out[f"{src}_median_p_TJ"] = float(np.nanmedian(slopes)) if np.isfinite(slopes).any() \
            else math.nan
        mt = Counter(mean_target_category(e) for e in a.mean_target[src].values())
        out[f"{src}_target_categories"] = dict(mt)
        out[f"{src}_mean_target_median_deg"] = _deg(float(np.nanmedian(
            list(a.mean_target[src].values()))))
    return out


def write_figures(a: Analysis, out: Path, arms: dict | None = None) -> list[tuple[Path, str]]:
    """Write the figures of Figs 9-17; returns (path, caption) in order.

    Args:
        a: the analysis.
        out: output folder.
        arms: subject -> :class:`armposture.Arm` (Fig 9's joint angles; optional).
    """
    from . import reaching_figures as figures

    figs: list[tuple[Path, str]] = []
    model = next((n.split(": ", 1)[1] for n in a.notes if n.startswith("subject model: ")),
                 None)
    sim = (f"SIMULATED ({model} subject): " if model else "SIMULATED: ") if a.simulated else ""
    figs.append((figures.plot_start_end(a, out / "reaching_fig10_start_end.png"),
                 f"{sim}Fig 10: measured swivel angle at the start (blue) and the end (red) "
                 "of the reaches to each target, mean +- SD over repeats, one panel per "
                 "subject. Look for blue and red close together: a target is reached with "
                 "the same posture whatever the movement."))
    for src, fig in (("measured", 11), ("criterion_one", 12), ("criterion_two", 13),
                     ("combined", 13)):
        if src in a.differences:
            pm, px = PAPER_CONSISTENCY_DEG.get(src, (None, None))
            figs.append((figures.plot_consistency(
                a, out / f"reaching_fig{fig}_consistency_{src}.png", source=src,
                paper_median=pm, paper_max=px),
                f"{sim}Fig {fig}"
                + (" (the combination: not in the paper)" if src == "combined" else "")
                + f": posture consistency of {src}: "
                "per subject, the difference between the mean start and mean end posture "
                "at each target (dots; box: quartiles, whiskers: min and max). Dashed lines: "
                "the paper's bounds on the median and the maximum (where it gives them). "
                "Look for the points below the lines."))
    figs.append((figures.plot_systematic(a, out / "reaching_fig14_systematic.png"),
                 f"{sim}Fig 14: systematic error, mean estimated minus mean measured swivel "
                 "angle per target at the start (top) and end (bottom) posture, one bar per "
                 "subject. Criterion II's start panel is empty by construction: it starts "
                 "from the measured posture."))
    for src in ("criterion_one", "criterion_two"):
        if src not in a.slopes:
            continue
        slopes = np.asarray(a.slopes[src])
        if not np.isfinite(slopes).any():
            continue
        # the trials closest to the paper's two examples, p_TJ = 0.92 and -0.66 (Fig 15)
        for tag, goal in (("a_good", 0.92), ("b_bad", -0.66)):
            i = int(np.nanargmin(np.abs(slopes - goal)))
            figs.append((figures.plot_trajectory_example(
                a.trials[i], a.swivels["measured"][i], a.swivels[src][i], float(slopes[i]),
                out / f"reaching_fig15{tag}_{src}.png", source=src, simulated=a.simulated),
                f"{sim}Fig 15: the trial whose p_TJ is closest to the paper's example "
                f"{goal:g}, {src}. Left: swivel angle along the reach, measured and "
                "estimated; right: measured against estimated with the regression line, "
                "whose slope is p_TJ (> 0.6: the estimate follows the measured trend, "
                "< -0.6: it moves the other way)."))
    fig9 = plot_fig9(a, out / "reaching_fig9_forward_backward.png",
                     (arms or {}).get(a.subjects[0]))
    if fig9 is not None:
        figs.append((fig9, f"{sim}Fig 9: the reaches 1 -> 7 and 7 -> 1 (targets 25 <-> 88) "
                           "of the first subject: swivel angle (top, per estimator; legend: "
                           "forward/backward RMS difference) and the joint angles q1-q4 of "
                           "the measured posture (bottom). Look for the backward profile "
                           "mirroring the forward one."))
    for src, fig in (("criterion_one", 16), ("criterion_two", 17), ("combined", 17)):
        if src in a.pair_slopes:
            figs.append((figures.plot_categories(a, out / f"reaching_fig{fig}_categories_{src}.png",
                                                 source=src),
                         f"{sim}Fig {fig}: {src}, seen from the front (x right, z up, cm). "
                         "Arrows: one per reach, from start to end target, coloured by p_TJ "
                         "(green > 0.6: follows the measured trend; yellow in between; red "
                         "< -0.6); the two directions of a pair run side by side. Circles: "
                         "targets coloured by MEAN_target, the mean posture error there "
                         "(green < 10 deg, yellow 10-20, red > 20)."))
    return figs


def symmetry_summary(a: Analysis) -> dict[str, dict[str, float]]:
    """Forward/backward symmetry per source [deg]: Fig 9's pair and every pair.

    Returns:
        source -> ``{"fig9_pair": mean RMS over the 25 <-> 88 reaches, "all_pairs":
        mean RMS over every forward/backward pair}`` (NaN when absent).
    """
    out = {}
    for src, sw in a.swivels.items():
        every = pair_symmetries(a.trials, sw)
        fig9 = [v for k, v in every.items() if (k[1], k[2]) == (25, 88)]
        out[src] = {"fig9_pair": math.degrees(float(np.nanmean(fig9))) if fig9 else math.nan,
                    "all_pairs": math.degrees(float(np.nanmean(list(every.values()))))
                    if every else math.nan}
    return out


def plot_fig9(a: Analysis, path: Path, arm: Arm | None = None) -> Path | None:
    """Fig 9: the first subject's reaches 25 -> 88 and 88 -> 25, swivel and joint angles.

    Args:
        a: the analysis.
        path: PNG file.
        arm: the first subject's :class:`armposture.Arm` for the joint-angle panels
            (None: the swivel panels only).

    Returns:
        The PNG path, or None when the trials lack the pair.
    """
    from ._output import ESTIMATOR_COLOURS, pyplot, save_figure

    plt = pyplot()
    subj = a.subjects[0]
    index = {(t.subject, t.spec.start, t.spec.end): i for i, t in enumerate(a.trials)}
    fwd, bwd = index.get((subj, 25, 88)), index.get((subj, 88, 25))
    if fwd is None or bwd is None:
        return None
    colours = {k: ESTIMATOR_COLOURS[k] for k in ("measured", "criterion_one", "criterion_two")}
    sym = symmetry_summary(a)
    fig, axes = plt.subplots(2 if arm is not None else 1, 2, figsize=(10, 7), sharex="col",
                             squeeze=False)
    for col, (idx, title) in enumerate(((fwd, "1 -> 7 (25 -> 88)"), (bwd, "7 -> 1 (88 -> 25)"))):
        t = a.trials[idx]
        for src, colour in colours.items():
            sw = a.swivels.get(src)
            if sw is not None and np.isfinite(sw[idx]).any():
                axes[0, col].plot(t.time, np.degrees(sw[idx]), color=colour,
                                  label=f"{src} (fwd/bwd RMS {sym[src]['fig9_pair']:.1f} deg)")
        axes[0, col].set_title(("SIMULATED " if a.simulated else "") + f"{subj}, {title}")
        if arm is not None:
            q = np.asarray(arm.inverse(t.wrist - t.shoulder, a.swivels["measured"][idx],
                                       limits="ignore"))
            for k in range(4):
                axes[1, col].plot(t.time, np.degrees(q[:, k]), label=f"q{k + 1}")
            axes[1, 0].set_ylabel("joint angles, measured posture [deg]")
        axes[-1, col].set_xlabel("time [s]")
    axes[0, 0].set_ylabel("swivel angle [deg]")
    for ax in axes[:, 1]:
        ax.legend()
    return save_figure(fig, path)


def _simulate_and_analyse(seed: int, *, subject: str, rate: float, n_subjects: int,
                          repeats: int, criterion_two: bool,
                          progress: Callable[[str], None] | None = None) -> tuple[Analysis, list]:
    """The simulated protocol of one seed, its estimates and statistics (no files).

    Returns:
        ``(analysis, subjects)``.
    """
    subjects = [replace(s, rate=rate) for s in SUBJECT_MODELS[subject](seed, n_subjects)]
    subjects, trials = simulate_protocol(seed, subjects=subjects, repeats=repeats)
    sw, notes = estimate(trials, subjects, criterion_two=criterion_two, progress=progress)
    notes = [subject_note(subject) + ".",
             f"Sampled at {rate:g} Hz; Criterion II's Savitzky-Golay window 0.2 s"
             + (" (NOT converged at this rate: quick run)." if rate < CONVERGED_RATE_HZ
                else " (converged: docs/reaching.md).")] + list(notes)
    a = analyse(trials, sw, simulated=True, notes=notes)
    a.notes.append(f"subject model: {subject}")
    return a, subjects


def _row_numbers(a: Analysis) -> dict[str, float]:
    """The report's numbers of one analysis [deg]: ``<source>.median``, ``.max``, ``.sym``.

    ``median``: the largest per-subject median posture difference; ``max``: the largest
    posture difference at any target; ``sym``: the RMS forward/backward difference of
    the 25 <-> 88 swivel profiles (Fig 9).
    """
    out = {}
    for src in PAPER_CONSISTENCY_DEG:
        if src in a.summary:
            out[f"{src}.median"] = math.degrees(max(d["median"] for d in a.summary[src].values()))
            out[f"{src}.max"] = math.degrees(max(d["max"] for d in a.summary[src].values()))
    for src, sym in symmetry_summary(a).items():
        if math.isfinite(sym["fig9_pair"]):
            out[f"{src}.sym"] = sym["fig9_pair"]
    return out


def _run_size(quick: bool) -> tuple[int, int, float]:
    """``(n_subjects, repeats, rate)`` of a quick or a default-size run (rate [Hz])."""
    return (2, 1, QUICK_RATE_HZ) if quick else (5, 5, CONVERGED_RATE_HZ)


def run_study(out_dir: Path, *, quick: bool = False, seed: int = 0,
              progress: Callable[[str], None] | None = None,
              criterion_two: bool = True, subject: str = INDEPENDENT_MODEL,
              rate: float | None = None, n_subjects: int | None = None,
              repeats: int | None = None) -> tuple[Analysis, dict[str, Path],
                                                  list[tuple[Path, str]]]:
    """Simulate the protocol, estimate, analyse, and write tables and figures.

    Args:
        out_dir: output folder (created).
        quick: two subjects, one repeat per start target, sampled at
            :data:`QUICK_RATE_HZ` (25 Hz, where Criterion II has NOT converged)
            instead of :data:`CONVERGED_RATE_HZ` (200 Hz).
        seed: seed of the simulation.
        progress: optional progress callback.
        criterion_two: run Criterion II (and the combination).
        subject: the simulated subject, a key of :data:`SUBJECT_MODELS`
            (``"soechting_flanders"``, the default, or ``"criterion_one"``).
        rate: sampling rate [Hz] (default as above).
        n_subjects: number of subjects (default 5, quick 2).
        repeats: repeats per start target (default 5, quick 1).

    Returns:
        ``(analysis, tables, figures)``.

    Raises:
        InputError: an unknown subject model.
    """
    from ..exceptions import InputError

    if subject not in SUBJECT_MODELS:
        raise InputError(f"subject must be one of {', '.join(SUBJECT_MODELS)}, got {subject!r}")
    out_dir = Path(out_dir)
    default_subjects, default_repeats, default_rate = _run_size(quick)
    n_subjects = n_subjects or default_subjects
    repeats = repeats or default_repeats
    rate = float(rate or default_rate)
    if not (math.isfinite(rate) and rate > 0):
        raise InputError(f"rate must be a positive sampling rate [Hz], got {rate!r}")
    if progress:
        progress(f"simulating {n_subjects} {subject} subjects x 8 sessions x 7 starts x "
                 f"{repeats} at {rate:g} Hz")
    a, subjects = _simulate_and_analyse(seed, subject=subject, rate=rate, n_subjects=n_subjects,
                                        repeats=repeats, criterion_two=criterion_two,
                                        progress=progress)
    tables = write_tables(a, out_dir)
    figs = write_figures(a, out_dir, {subjects[0].name: arm_for(subjects[0])})
    return a, tables, figs


def report_section(out_dir: Path, *, quick: bool, progress=None, criterion_two: bool = True,
                   subject: str = INDEPENDENT_MODEL):
    """The reaching study's section of the ``armposture reproduce`` report.

    Args:
        out_dir: folder for the figures and tables.
        quick: small run (see :func:`run_study`; Criterion II NOT converged at 25 Hz).
        progress: optional progress callback.
        criterion_two: include Criterion II and the combination (the slow part).
        subject: the simulated subject model (:data:`SUBJECT_MODELS`).
    """
    a, tables, figs = run_study(Path(out_dir), quick=quick, progress=progress,
                                criterion_two=criterion_two, subject=subject)
    n_subjects, repeats, rate = _run_size(quick)
    n_seeds = N_SEEDS_QUICK if quick else N_SEEDS_DEFAULT
    if progress:
        progress(f"every estimator again on seeds 1-{n_seeds - 1} (the spread over seeds)")
    # every number over more seeds (Criterion II too: its verdict near the paper's bound
    # may flip from one seed to another)
    per_seed = [_row_numbers(a)] + [
        _row_numbers(_simulate_and_analyse(
            s, subject=subject, rate=rate, n_subjects=n_subjects, repeats=repeats,
            criterion_two=criterion_two)[0])
        for s in range(1, n_seeds)]
    # what each number owes to the construction of the simulated subject
    why = {
        "measured": ("by construction: the simulated posture depends on the target position "
                     "only, plus 3 deg trial noise (our choice)")
        if subject == INDEPENDENT_MODEL else
        "by construction: Criterion I-based subject with 5-30 % hysteresis",
        "criterion_one": "Criterion I is a function of the wrist position: consistent by its "
                         "construction, whatever the subject",
        "criterion_two": (
            "Criterion II started at the measured posture; its greedy minimum-work step per "
            "sample makes the end posture depend on where the reach started, and on the "
            "sampling rate: at 25 Hz (a quick run) the path has NOT converged and drifts "
            "further than at 200 Hz (the default-size run, converged), which is what puts "
            "it outside the paper's bounds here (a median about 10 deg larger at 25 Hz than "
            "at 800 Hz)" if quick else
            "Criterion II started at the measured posture, 200 Hz (converged); its greedy "
            "minimum-work path ends at a posture that depends on where the reach started, "
            "so the same target gets different end postures; against a simulated subject "
            "that has none of Criterion II's path dependence"),
    }
    comps = []
    metrics: dict[str, float] = {}

    def ours(key: str) -> tuple[float | str, str]:
        # one seed only: over_seeds gives the value and ONE_SEED (no spread)
        return over_seeds([m[key] for m in per_seed if key in m], digits=2)

    first = per_seed[0]
    for src, (pm, px) in PAPER_CONSISTENCY_DEG.items():
        if f"{src}.median" not in first:
            continue
        metrics[f"reaching.{src}.worst_subject_median_deg"] = first[f"{src}.median"]
        metrics[f"reaching.{src}.max_deg"] = first[f"{src}.max"]
        fig = {"measured": "11", "criterion_one": "12", "criterion_two": "13"}[src]
        note = f"SIMULATED {subject} subjects; {why[src]}"
        for key, kind, bound in (("median", "largest per-subject median posture difference",
                                  pm), ("max", "largest posture difference at any target", px)):
            value, spread = ours(f"{src}.{key}")
            if spread != ONE_SEED:
                metrics[f"reaching.{src}.{key}_deg_seed_mean"] = float(value)
            comps.append(Comparison(f"{src}: {kind}", value, f"< {bound:g}", "deg", note,
                                    f"004 Fig {fig}", spread))
    for src in ("measured", "criterion_one", "criterion_two"):
        if f"{src}.sym" in first:
            metrics[f"reaching.{src}.fig9_symmetry_rms_deg"] = first[f"{src}.sym"]
            value, spread = ours(f"{src}.sym")
            comps.append(Comparison(
                f"{src}: forward/backward RMS difference of the swivel profile, 25 <-> 88",
                value, "measured 'approximately symmetric', "
                "better followed by Criterion I than by II", "deg",
                f"SIMULATED {subject} subjects; {why[src]}", "004 Fig 9", spread))
    metrics["reaching.seeds_measured_and_criterion_one"] = float(n_seeds)
    if criterion_two:
        metrics["reaching.seeds_criterion_two"] = float(n_seeds)
    metrics["reaching.rate_hz"] = rate
    summary = (
        f"{SIMULATED_LABEL}. {len(a.subjects)} simulated subjects, {len(a.trials)} trials of "
        "the 8-session protocol of paper 004 section 4 (44-target spherical workspace; eq 104 "
        "corrected to eight sessions of 7 starts x repeats). Statistics exactly as section 5 "
        "defines them. " + " ".join(a.notes)
    )
    return Section("reaching", f"Reaching: posture consistency and criteria (SIMULATED, "
                               f"{subject} subject)", summary,
                   figures=figs, tables=tables, comparisons=comps, metrics=metrics)
