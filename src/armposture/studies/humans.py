"""The UE-ADL study: run the benchmark over a data folder, write tables, figures, JSON.

:func:`run_humans` is what ``armposture humans DATA_DIR -o OUT_DIR`` runs. It writes,
into a folder built aside and swapped into place when complete
(:func:`armposture.io_utils.atomic_folder`):

* ``trials/<trial>.csv``: ``time`` [s from the first frame], ``swivel_measured_rad``,
  ``swivel_one_rad``, ``swivel_two_rad``, ``swivel_combined_rad``, one
  ``swivel_<name>_rad`` per added estimator (``one_mouth``, ``offset``, ``ridge``),
  ``wrist_x``, ``wrist_y``, ``wrist_z`` [m, base frame, right-arm convention];
* ``metrics.json``: per trial ``task``, ``side``, ``rms_deg`` (estimator -> RMS error)
  and the other per-trial numbers; ``summary`` per task and estimator; per subject;
  the gain of each estimator over Criterion I per subject; the mouth comparison;
  the posture consistency; ``unprocessable`` (every trial or subject not processed,
  with its reason);
* ``summary_by_task.csv``, ``consistency.csv``, ``unprocessable.csv``;
* figures: ``rms_by_task.png``, ``example_<trial>.png`` (one per task), ``gain_loso.png``.

matplotlib is imported inside the figure functions only.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..exceptions import ArmPostureError, DataFileError, InputError
from ..humans import benchmark as bm
from ..humans import ue_adl

__all__ = ["TRIAL_COLUMNS", "collect", "run_humans", "report_section", "table_markdown"]

#: Estimator -> label in tables and figures.
LABELS = {
    "one": "Criterion I (default mouth)",
    "one_mouth": "Criterion I (measured mouth)",
    "two": "Criterion II (from measured)",
    "combined": "combined (w = 0.5)",
    "combined_fit": "combined, weight fitted (LOSO)",
    "offset": "Criterion I + fitted offset (LOSO)",
    "ridge": "ridge on wrist position (LOSO)",
}


#: Estimators of the gain figure, in order.
GAIN_ORDER = [k for k in bm.ESTIMATORS if k != "one"]

#: Columns of ``trials/<trial>.csv``, in order.
TRIAL_COLUMNS: list[str] = ["time", "swivel_measured_rad",
                            *[f"swivel_{k}_rad" for k in bm.ESTIMATORS],
                            "wrist_x", "wrist_y", "wrist_z"]


def collect(
    data_dir: str | os.PathLike[str],
    *,
    subjects: Sequence[str] | None = None,
    quick: bool = False,
    criterion_two: bool = True,
    progress: bool | Callable[[str], None] = False,
    trials: Sequence[str] | None = None,
    max_repeat: int | None = None,
) -> tuple[list[bm.TrialResult], list[dict[str, str]], dict[str, Any]]:
    """Process every trial of the subjects of a UE-ADL folder.

    Args:
        data_dir: folder with ``ADLxxx/`` and ``subjects.csv`` (or ``ADLinfo.xlsx``).
        subjects: the subjects to process (default: every ``ADLxxx`` folder).
        quick: 50 Hz (every second frame) and repeats 1 and 2 only.
        criterion_two: run Criterion II.
        progress: True for a tqdm bar on standard error, or a callback.
        trials: only these trial names (tests).
        max_repeat: only repeats up to this one (default: all; 2 with ``quick``).

    Returns:
        ``(results, unprocessable, info)``: the processed trials (fitted estimators
        filled), one ``{"item", "reason"}`` per trial or subject not processed, and
        the LOSO fit information and measured mouths.

    Raises:
        DataFileError: ``data_dir`` missing, or no subjects file.
        InputError: a requested subject has no folder.
    """
    data_dir = Path(data_dir)
    available = ue_adl.list_subjects(data_dir)
    info_rows = ue_adl.read_subjects(data_dir)
    if subjects:
        unknown = [s for s in subjects if s not in available]
        if unknown:
            raise InputError(f"no folder for subject(s) {', '.join(unknown)} in {data_dir}; "
                             f"available: {', '.join(available) or 'none'}", argument="subjects")
        chosen = list(subjects)
    else:
        chosen = available
    if not chosen:
        raise DataFileError(f"{data_dir} holds no ADLxxx subject folder")
    unprocessable: list[dict[str, str]] = []
    jobs: list[tuple[Path, ue_adl.SubjectCalibration, ue_adl.SubjectInfo]] = []
    for s in chosen:
        folder = data_dir / s
        files = ue_adl.list_trials(folder)
        if trials is not None:
            files = [f for f in files if f.stem in trials]
        last = max_repeat if max_repeat is not None else (2 if quick else None)
        if last is not None:
            files = [f for f in files if ue_adl.parse_trial_name(f.name).repeat <= last]
        if not files:
            unprocessable.append({"item": s, "reason": "no task trial (ADLxxx{F,A,D,C}{R,L}n.csv) "
                                  "in the subject folder"})
            continue
        if s not in info_rows:
            unprocessable.extend({"item": f.stem, "reason": f"subject {s} is not in subjects.csv "
                                  "(height and mass unknown)"} for f in files)
            continue
        try:
            static = ue_adl.read_trial(ue_adl.static_path(folder))
            cals = {}
            for side in sorted({ue_adl.parse_trial_name(f.name).side for f in files}):
                cals[side] = ue_adl.calibrate_subject(static, side)
        except ArmPostureError as exc:
            unprocessable.extend({"item": f.stem, "reason": f"{type(exc).__name__}: {exc}"}
                                 for f in files)
            continue
        jobs.extend((f, cals[ue_adl.parse_trial_name(f.name).side], info_rows[s]) for f in files)

    bar = None
    if progress is True:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="humans", unit="trial", leave=False)
    results: list[bm.TrialResult] = []
    for path, cal, info in jobs:
        try:
            results.append(bm.process_trial(path, cal, info, stride=2 if quick else 1,
                                            criterion_two=criterion_two))
        except ArmPostureError as exc:
            unprocessable.append({"item": path.stem, "reason": f"{type(exc).__name__}: {exc}"})
        if bar is not None:
            bar.update(1)
        elif callable(progress):
            progress(f"humans: {path.stem}")
    if bar is not None:
        bar.close()
    mouths = bm.measured_mouth(results)
    bm.apply_mouth(results, mouths, [])
    fit_info = bm.leave_one_subject_out(results)
    info_out = {"loso": fit_info,
                "measured_mouth_m": {f"{k[0]} {k[1]}": [round(float(v), 4) for v in m]
                                     for k, m in mouths.items()},
                "default_mouth_m": {s: [round(float(v), 4) for v in
                                        _mouth(info_rows[s].height)]
                                    for s in chosen if s in info_rows}}
    return results, unprocessable, info_out


def _mouth(height: float) -> np.ndarray:
    from ..criteria import mouth_target

    return mouth_target(height, "right")


def _trial_csv(r: bm.TrialResult) -> str:
    cols = [r.time, r.swivel["measured"], *[r.swivel[k] for k in bm.ESTIMATORS],
            r.wrist[:, 0], r.wrist[:, 1], r.wrist[:, 2]]
    lines = [",".join(TRIAL_COLUMNS)]
    data = np.stack(cols, axis=1)
    for row in data:
        lines.append(",".join("" if not math.isfinite(v) else f"{v:.6g}" for v in row))
    return "\n".join(lines) + "\n"


def table_markdown(summary: dict[str, Any], key: str = "rms_deg") -> str:
    """Markdown table: rows = estimators, columns = tasks, mean (SD) over trials [deg]."""
    by_task = summary["by_task"]
    tasks = [t for t in ("forward", "across", "drink", "comb", "all") if t in by_task]
    head = "| estimator | " + " | ".join(tasks) + " |"
    lines = [head, "|---" * (len(tasks) + 1) + "|"]
    unfitted = False
    for k in bm.ESTIMATORS:
        cells = []
        for t in tasks:
            s = by_task[t][k][key]
            if s["mean"] is None:
                cells.append("n/a")
            else:
                sd = f" ({s['sd']:.1f})" if s["sd"] is not None else ""
                cells.append(f"{s['mean']:.1f}{sd}")
        lines.append(f"| {LABELS[k]} | " + " | ".join(cells) + " |")
        unfitted = unfitted or (k in bm.FITTED and bool(cells) and set(cells) == {"n/a"})
    if unfitted:
        lines.append("")
        lines.append("n/a (LOSO rows): a leave-one-subject-out estimator is fitted on the other "
                     "subjects and scored on the one left out, so it needs at least 2 "
                     "subjects with processed trials.")
    return "\n".join(lines)


def _summary_rows(summary: dict[str, Any]) -> list[dict[str, Any]]:
    rows = []
    for task, per in summary["by_task"].items():
        for k, s in per.items():
            rows.append({"task": task, "estimator": k, "trials": s["trials"],
                         "rms_mean_deg": s["rms_deg"]["mean"], "rms_sd_deg": s["rms_deg"]["sd"],
                         "rms_median_deg": s["rms_deg"]["median"],
                         "median_abs_mean_deg": s["median_abs_deg"]["mean"],
                         "key_abs_error_mean_deg": s["key_error_abs_deg"]["mean"],
                         "p_TJ_median": s["p_TJ"]["median"],
                         "p_TJ_above_0.6_fraction": s["p_TJ_above_0.6_fraction"]})
    return rows


def _figures(out: Path, results: list[bm.TrialResult], summary: dict[str, Any]) -> list[
        tuple[Path, str]]:
    from ._output import pyplot, save_figure

    plt = pyplot()
    figs: list[tuple[Path, str]] = []
    tasks = [t for t in ("forward", "across", "drink", "comb") if t in summary["by_task"]]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    width = 0.8 / len(bm.ESTIMATORS)
    for i, k in enumerate(bm.ESTIMATORS):
        means = [summary["by_task"][t][k]["rms_deg"]["mean"] or np.nan for t in tasks]
        sds = [summary["by_task"][t][k]["rms_deg"]["sd"] or 0.0 for t in tasks]
        ax.bar(np.arange(len(tasks)) + (i - len(bm.ESTIMATORS) / 2 + 0.5) * width, means,
               width, yerr=sds, label=LABELS[k], capsize=2)
    ax.axhline(5.0, color="k", lw=0.8, ls="--", label='Kim et al.: "under 5 deg"')
    ax.set_xticks(np.arange(len(tasks)), tasks)
    ax.set_ylabel("RMS error over a trial [deg]")
    ax.legend(ncol=2)
    ax.set_title("UE-ADL: swivel-angle error per task (mean and SD over trials)")
    figs.append((save_figure(fig, out / "rms_by_task.png"),
                 "RMS error of each estimator per task (bars: mean, error bars: SD over "
                 "trials); fitted estimators scored on subjects left out of the fit. Dashed "
                 "line: the 5 deg Kim et al. report. Look for the estimators whose bars stay "
                 "below it, task by task."))
    for task in tasks:
        r = next((x for x in results if x.trial.task == task), None)
        if r is None:
            continue
        fig, ax = plt.subplots(figsize=(7, 3))
        ax.plot(r.time, np.degrees(r.swivel["measured"]), "k", lw=2, label="measured")
        for k in bm.ESTIMATORS:
            ax.plot(r.time, np.degrees(r.swivel[k]), lw=1, label=LABELS[k])
        ax.set_xlabel("time [s]")
        ax.set_ylabel("swivel [deg]")
        ax.legend(ncol=2)
        ax.set_title(f"{r.trial.name} ({task}, {r.trial.side} arm in the right-arm "
                     "convention)")
        figs.append((save_figure(fig, out / f"example_{r.trial.name}.png"),
                     f"Measured (black) and estimated swivel angle along the real trial "
                     f"{r.trial.name} ({task} task): how closely each estimator follows the "
                     "measured curve."))
    gain = summary["gain_over_one"]
    fig, ax = plt.subplots(figsize=(6, 3))
    subjects = sorted(summary["by_subject"])
    for i, k in enumerate(GAIN_ORDER):
        vals = [gain[k]["per_subject_deg"].get(s) for s in subjects]
        ax.scatter(np.full(len(vals), i), [np.nan if v is None else v for v in vals], s=14)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xticks(range(len(GAIN_ORDER)), GAIN_ORDER)
    ax.set_ylabel("mean RMS of Criterion I minus\nthe estimator's, per subject [deg]")
    ax.set_title("gain over Criterion I per subject (above 0 = better)")
    figs.append((save_figure(fig, out / "gain_loso.png"),
                 "Gain of each estimator over Criterion I: Criterion I's mean RMS error "
                 "minus the estimator's, one point per subject (fitted estimators: "
                 "leave-one-subject-out). Above the line at 0 the estimator beats Criterion I."))
    return figs


def write_outputs(build: Path, results: list[bm.TrialResult], unprocessable: list[dict],
                  info: dict[str, Any], *, quick: bool, figures: bool = True) -> dict[str, Any]:
    """Write the trial CSVs, tables, figures and ``metrics.json`` into ``build``."""
    from ._output import write_csv, write_json, write_text

    (build / "trials").mkdir(parents=True, exist_ok=True)
    metrics = {}
    for r in results:
        write_text(build / "trials" / f"{r.trial.name}.csv", _trial_csv(r))
        metrics[r.trial.name] = bm.trial_metrics(r)
    cons = bm.consistency(metrics) if metrics else []
    summary = bm.summaries(metrics) if metrics else {}
    doc = {
        "study": "UE-ADL (MiaH-kin/UE_ADLdatabase @ d196e59b49d6), real humans",
        "quick": quick,
        "rate_note": "every second frame (50 Hz) and repeats 1-2 only" if quick
        else "all frames (100 Hz), all repeats",
        "estimators": {k: LABELS[k] for k in bm.ESTIMATORS},
        "trials": metrics,
        "summary": summary,
        "consistency": cons,
        "unprocessable": unprocessable,
        **info,
        "kim_et_al": "errors under 5 deg (Kim et al., unpublished data)",
    }
    if summary:
        write_csv(build / "summary_by_task.csv", _summary_rows(summary))
        write_csv(build / "consistency.csv", cons)
        write_text(build / "table_rms_by_task.md", table_markdown(summary) + "\n")
        if figures:
            drawn = _figures(build, results, summary)
            doc["figures"] = [p.name for p, _ in drawn]
            doc["figure_captions"] = {p.name: c for p, c in drawn}
    write_csv(build / "unprocessable.csv", unprocessable or [{"item": "", "reason": ""}],
              header=["item", "reason"])
    write_json(build / "metrics.json", doc)
    return doc


def run_humans(
    data_dir: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    *,
    subjects: Sequence[str] | None = None,
    quick: bool = False,
    progress: bool | Callable[[str], None] = True,
    criterion_two: bool = True,
    figures: bool = True,
    trials: Sequence[str] | None = None,
) -> dict[str, Any]:
    """Run the benchmark and write ``out_dir`` atomically (see the module docstring).

    Returns:
        The content of ``metrics.json``.
    """
    from ..io_utils import atomic_folder

    results, unprocessable, info = collect(data_dir, subjects=subjects, quick=quick,
                                           criterion_two=criterion_two, progress=progress,
                                           trials=trials)
    record = {"command": "armposture humans", "data_dir": str(data_dir),
              "subjects": list(subjects or []), "quick": quick}
    with atomic_folder(out_dir, record=record, what="humans output folder") as build:
        doc = write_outputs(Path(build), results, unprocessable, info, quick=quick,
                            figures=figures)
    return doc


#: What each estimator's error on real humans owes to its method (the report's why).
WHY: dict[str, str] = {
    "one": ("Criterion I turns the elbow for manipulability toward a mouth target at a fixed "
            "place; these subjects hold the elbow lower than it expects in every task, the "
            "sign paper 004 reports for its own subjects (Fig 14)"),
    "one_mouth": ("the same criterion toward the mouth measured from the head markers: "
                  "the target moves with the head, which helps where the hand comes to the "
                  "face and not where it works away from it"),
    "two": ("Criterion II starts from the measured posture and takes the greedy "
            "minimum-work step at each sample: over a long movement its elbow drifts from "
            "the subject's and does not come back"),
    "combined": ("the two criteria err on opposite sides (Criterion I's elbow high, "
                 "Criterion II's low), so their average halves the error; what is left is "
                 "the misfit the two models share"),
    "combined_fit": ("the weight fitted on the other subjects (leave-one-subject-out) lands "
                     "near 0.5 and so does no better than 0.5"),
    "offset": ("Criterion I plus a ridge regression of its error on the wrist position, "
               "fitted on the other subjects and scored on the one left out: what differs "
               "between subjects, which so few subjects cannot teach, remains"),
    "ridge": ("a ridge regression of the swivel angle on the wrist position alone, scored on "
              "a subject left out of its fit: where the posture depends on more than the "
              "wrist position (the hand on the head) it errs most"),
}


def _why(estimator: str, by_task: dict[str, Any]) -> str:
    """The report's why of an estimator's row: its method, its worst task, Kim's bound."""
    rms = {t: per[estimator]["rms_deg"]["mean"] for t, per in by_task.items()
           if t != "all" and per.get(estimator, {}).get("rms_deg", {}).get("mean") is not None}
    worst = (f"; worst task: {max(rms, key=rms.__getitem__)} ({max(rms.values()):.1f} deg "
             f"RMS), best: {min(rms, key=rms.__getitem__)} ({min(rms.values()):.1f})"
             if rms else "")
    return (WHY.get(estimator, "an estimator of the benchmark") + worst + ". The bound "
            "'under 5 deg' is Kim et al.'s on their unpublished recordings, not a printed "
            "result of these methods on these tasks")


def report_section(out_dir: Path, *, quick: bool, progress=None):
    """The UE-ADL section of ``armposture reproduce`` (needs the data; says so if absent).

    The data folder is ``$ARMPOSTURE_DATA/ue_adl`` or ``../shared/data/ue_adl``
    (:func:`armposture.datasets.ue_adl_folder`).
    """
    from ..datasets import ue_adl_folder
    from ..report.section import Comparison, Section

    folder = ue_adl_folder()
    if folder is None:
        return Section("humans", "Real humans: UE-ADL",
                       "NOT RUN: the UE-ADL recordings were not found (set ARMPOSTURE_DATA to "
                       "a folder holding ue_adl/, or place them in ../shared/data/ue_adl).")
    out = Path(out_dir)  # the report gives each study its own folder already
    subjects = ue_adl.list_subjects(folder)[:2] if quick else None
    results, unprocessable, info = collect(folder, quick=quick, progress=progress or False,
                                           subjects=subjects, max_repeat=1 if quick else None)
    out.mkdir(parents=True, exist_ok=True)
    doc = write_outputs(out, results, unprocessable, info, quick=quick)
    s = doc.get("summary", {})
    comps = []
    if s:
        for k in bm.ESTIMATORS:
            v = s["by_task"]["all"][k]["rms_deg"]["mean"]
            comps.append(Comparison(f"{LABELS[k]}: mean RMS error over all trials",
                                    "n/a" if v is None else round(v, 1), "< 5", "deg",
                                    _why(k, s["by_task"]), "Kim et al., unpublished data"))
    captions = doc.get("figure_captions", {})
    figs = [(out / f, captions.get(f, f)) for f in doc.get("figures", [])]
    return Section(
        "humans", "Real humans: UE-ADL",
        f"Real recordings (UE-ADL, {len(results)} trials of "
        f"{len({r.trial.subject for r in results})} subjects"
        f"{', quick: 50 Hz, repeat 1, two subjects' if quick else ''}); "
        f"{len(unprocessable)} item(s) not processed (listed in unprocessable.csv).",
        figures=figs, tables={"summary by task": out / "summary_by_task.csv"},
        comparisons=comps,
        metrics={"trials": float(len(results))},
    )
