"""``armposture reproduce``: run every study and write one report of the paper results.

Each study module of :mod:`armposture.studies` exposes
``report_section(out_dir, *, quick, progress=None)`` (:mod:`armposture.report.section`).
:func:`reproduce` calls them in turn, each in its own sub-folder, exports the 3D scenes
of predicted postures as offline meshcat pages,
and writes ``index.html`` (every figure, the paper comparisons) and ``metrics.json``
(every number).

A run never leaves a half-written report that looks complete: everything is built
in a hidden sibling folder (``.<name>.building-<pid>-*``, by
:func:`armposture.io_utils.atomic_folder`), ``index.html`` is written last, and only
a finished build is swapped into place in one atomic exchange (the previous report
is then removed). An interrupted or failed run removes its build folder and leaves
the previous report as it was; a run killed by SIGKILL leaves its build folder,
which the next run into the same place removes. ``metrics.json`` carries
``"complete": true`` and the page a ``<meta name="armposture-report" content="complete">``
marker, both written only at the end.
"""

from __future__ import annotations

import importlib
import json
import os
import re
import sys
import time
import traceback
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from ..exceptions import InputError
from ..io_utils import atomic_folder, atomic_write_text, jsonable
from ..studies import STUDY_MODULES
from .section import PostureScene, Section

__all__ = ["STUDIES", "MARKER_FILE", "EXPECTED_SECONDS", "StudyOutcome", "Report",
           "reproduce"]

#: The studies, in report order: key to module exposing ``report_section``.
STUDIES: dict[str, str] = dict(STUDY_MODULES)

#: File in a finished report folder that marks it as an armposture report (so that a
#: later run may replace it; other non-empty folders are never overwritten).
MARKER_FILE = ".armposture-report"

SectionFunction = Callable[..., Section]

#: Expected wall time of each study [s], ``(quick, default size)``: the weights of the
#: progress bar (measured on a shared 2-core machine; a study not listed counts
#: :data:`DEFAULT_EXPECTED_SECONDS`). Only their ratios matter: the bar shows the share
#: of the expected work done, and the time left is extrapolated from the average rate
#: over the whole run, so it converges as the run proceeds.
EXPECTED_SECONDS: dict[str, tuple[float, float]] = {
    "reaching": (32.0, 600.0),
    "criteria": (8.0, 60.0),
    "drawing": (12.0, 60.0),
    "wrist": (24.0, 90.0),
    "humans": (20.0, 120.0),
    "scenes": (2.0, 5.0),
}
DEFAULT_EXPECTED_SECONDS: tuple[float, float] = (20.0, 120.0)

_FRACTION = re.compile(r"\b(\d+)\s*/\s*(\d+)\b")


class _WeightedProgress:
    """One bar over the whole run; each study fills its share of the expected work.

    A study's messages that carry a count (``"Criterion II: 50/112 trials"``) move
    the bar inside that study's share (never past 95 % of it before it ends).
    """

    def __init__(self, bar, weights: dict[str, float]):
        self.bar, self.weights = bar, weights
        self.done = 0.0
        self.current = ""
        self.index = 0

    def start(self, key: str) -> None:
        self.current = key
        self.index += 1
        self.describe(key)

    def describe(self, text: str) -> None:
        n = len(self.weights)
        self.bar.set_description(f"[{min(self.index, n)}/{n}] {text}"[:70], refresh=False)
        self.bar.refresh()

    def message(self, text: str) -> None:
        match = _FRACTION.search(text)
        if match and int(match.group(2)) > 0:
            fraction = min(int(match.group(1)) / int(match.group(2)), 0.95)
            here = self.done + fraction * self.weights.get(self.current, 0.0)
            if here > self.bar.n:
                self.bar.n = here
        self.describe(text)

    def finish(self, key: str) -> None:
        self.done += self.weights.get(key, 0.0)
        self.bar.n = self.done
        self.bar.refresh()


def _collect_all_warnings() -> None:
    """Inside ``catch_warnings(record=True)``: every warning, each occurrence counted.

    Deprecation warnings of other packages (a dependency's own imports, not something
    the run can fix) stay hidden, as Python hides them by default; ours are kept.
    """
    warnings.simplefilter("always")
    for category in (DeprecationWarning, PendingDeprecationWarning):
        warnings.filterwarnings("ignore", category=category)
        warnings.filterwarnings("always", category=category, module=r"armposture(\.|$)")


def _record_warnings(key: str, caught: list, into: list[str]) -> list[str]:
    """Each distinct warning once (``category at file:line: message (xN)``)."""
    counts: dict[str, int] = {}
    for w in caught:
        text = (f"{w.category.__name__} at {Path(w.filename).name}:{w.lineno}: "
                f"{str(w.message).strip()}")
        counts[text] = counts.get(text, 0) + 1
    lines = [f"{key}: {t}" + (f" (x{c})" if c > 1 else "") for t, c in counts.items()]
    into.extend(lines)
    return lines


@dataclass
class StudyOutcome:
    """What happened to one study.

    Attributes:
        key: study key (``"reaching"``).
        status: ``"ok"``, ``"not available"`` (module or ``report_section`` missing)
            or ``"failed"`` (it raised; ``error`` has the message).
        seconds: wall time [s].
        section: the section returned, when ``status == "ok"``.
        error: why it is not available or how it failed.
        scene_files: offline meshcat pages written for its scenes (report-relative).
        warnings: the distinct Python warnings it raised (collected, shown once).
    """

    key: str
    status: str
    seconds: float = 0.0
    section: Section | None = None
    error: str = ""
    scene_files: list[tuple[str, str]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


@dataclass
class Report:
    """A finished report.

    Attributes:
        out_dir: the report folder.
        index: ``out_dir / "index.html"``.
        metrics_file: ``out_dir / "metrics.json"``.
        outcomes: one per study, in report order.
        seconds: wall time of the whole run [s].
        warnings: every distinct warning of the run, ``"study: category at file:line:
            message"`` (collected instead of printed between the progress bars).
    """

    out_dir: Path
    index: Path
    metrics_file: Path
    outcomes: list[StudyOutcome]
    seconds: float
    warnings: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when no available study failed."""
        return all(o.status != "failed" for o in self.outcomes)


def _resolve(target: str | SectionFunction) -> SectionFunction:
    """The ``report_section`` function of a module name (or the callable itself)."""
    if callable(target):
        return target
    module = importlib.import_module(target)
    return module.report_section


def _relative(path: Path, build: Path, study_dir: Path) -> Path:
    """A section's file path relative to the build folder (relative paths are the study's)."""
    path = Path(path)
    if not path.is_absolute():
        candidate = study_dir / path
        path = candidate if candidate.exists() else build / path
    return path.resolve().relative_to(build.resolve())


def _check_section(section: Any, key: str) -> Section:
    if not isinstance(section, Section):
        raise TypeError(f"{key}.report_section returned {type(section).__name__}, not Section")
    return section


def _export_scene(scene: PostureScene, path: Path) -> None:
    """Write an offline meshcat page of a scene's postures."""
    from .. import load_exo_ul7
    from ..viz import ArmViewer

    viewer = ArmViewer(scene.arm if scene.arm is not None else load_exo_ul7(scene.side),
                       serve=False)
    still = {k: np.asarray(v, float) for k, v in scene.postures.items()}
    moving = {k: v for k, v in still.items() if v.ndim == 2}
    first = True
    for name, q in still.items():
        if q.ndim == 1:
            # one elbow circle (the postures of a scene share the wrist: the circles
            # coincide), a swivel sector per posture
            viewer.add_posture(name, q, elbow_circle=first, swivel=True)
            first = False
    if scene.target is not None:
        viewer.add_target(np.asarray(scene.target, float))
    if moving:
        viewer.animate(moving, fps=scene.fps, repetitions=1000)
    viewer.save_html(path, title=scene.title, caption=scene.caption)


def _reaching_trial_scene() -> PostureScene:
    """One simulated reaching trial: measured against Criterion I, II and combined.

    Uses the reaching package's own simulation and estimators (subject 1, seed 0,
    the first trial of the protocol), so the arms are what its statistics compare.
    """
    from .. import load_exo_ul7
    from ..reaching import simulate_protocol
    from ..reaching.analysis import estimate

    subjects, trials = simulate_protocol(0, n_subjects=1, repeats=1)
    subject, trial = subjects[0], trials[0]
    swivels, notes = estimate([trial], [subject])
    arm = load_exo_ul7("right", body_mass=subject.body_mass, height=subject.height,
                       sex=subject.sex, upper_arm_length=subject.l1,
                       forearm_length=subject.l2)
    wrist = trial.wrist - trial.shoulder + arm.shoulder
    names = {"measured": "measured", "criterion_one": "criterion_1",
             "criterion_two": "criterion_2", "combined": "combined"}
    postures = {}
    for key, name in names.items():
        phi = np.asarray(swivels.get(key, [np.full(len(wrist), np.nan)])[0], float)
        if np.all(np.isfinite(phi)):
            postures[name] = np.stack([np.asarray(arm.inverse(w, p, limits="ignore"), float)
                                       for w, p in zip(wrist, phi, strict=True)])
        else:
            notes.append(f"{name} not drawn (no estimate at every sample)")
    duration = float(trial.time[-1] - trial.time[0])
    return PostureScene(
        title=f"SIMULATED reaching trial: measured, Criterion I, II and combined "
        f"(target {trial.spec.start} to {trial.spec.end})",
        postures=postures, arm=arm, target=arm.shoulder + subject.mouth(),
        fps=max((len(wrist) - 1) / duration, 1.0) if duration > 0 else 30.0,
        caption=" ".join([f"simulated subject {subject.name} (armposture.reaching), played "
                          "in real time.", *notes]),
    )


def _default_scenes(quick: bool) -> list[PostureScene]:
    """The 3D views made by the report itself when no study supplies postures.

    A simulated reaching trial with every estimate (:func:`_reaching_trial_scene`),
    when the reaching package is there; then Criterion I
    (:func:`armposture.criteria.criterion_one`, the closed form toward the mouth
    target of :func:`armposture.criteria.mouth_target`) on the EXO-UL7 right arm
    of the default subject (1.75 m): one still posture next to the lowest elbow
    (``phi = 0``), and an animation along a straight reach from a rest position to a
    target in front of the shoulder.
    """
    from .. import load_exo_ul7
    from ..criteria import criterion_one, mouth_target

    arm = load_exo_ul7("right")
    mouth = arm.shoulder + mouth_target(1.75, "right")
    reach = arm.upper_arm_length + arm.forearm_length
    wrist = arm.shoulder + 0.8 * reach * np.array([0.35, 0.75, -0.56]) / np.linalg.norm(
        [0.35, 0.75, -0.56])
    phi = float(criterion_one(arm.shoulder, wrist, mouth))
    still = PostureScene(
        title="Criterion I prediction for one wrist position (EXO-UL7 right arm)",
        postures={"criterion_1": np.asarray(arm.inverse(wrist, phi, limits="ignore"), float),
                  "lowest elbow (φ = 0)": np.asarray(
                      arm.inverse(wrist, 0.0, limits="ignore"), float)},
        target=mouth,
        caption=f"Criterion I swivel angle {np.degrees(phi):.1f} deg; the sector shows it, "
        "measured from the lowest elbow on the elbow circle",
    )
    frames = 20 if quick else 60
    start = arm.shoulder + np.array([0.05, 0.12, -0.9 * reach])
    end = arm.shoulder + 0.85 * reach * np.array([0.2, 0.95, 0.0])
    s = np.linspace(0.0, 1.0, frames)
    path = start + (end - start) * (10 * s**3 - 15 * s**4 + 6 * s**5)[:, None]  # min-jerk
    swivel = np.asarray(criterion_one(arm.shoulder, path, mouth), float)
    traj = np.stack([np.asarray(arm.inverse(w, p, limits="ignore"), float)
                     for w, p in zip(path, swivel, strict=True)])
    moving = PostureScene(
        title="Criterion I along a reach (animation)",
        postures={"criterion_1": traj}, target=mouth, fps=frames / 2.0,
        caption="minimum-jerk straight wrist path; the elbow follows Criterion I",
    )
    try:
        return [_reaching_trial_scene(), still, moving]
    except Exception as exc:  # noqa: BLE001 - reaching missing or changed: say so, go on
        still.caption += (f" (the simulated reaching trial could not be shown: "
                          f"{type(exc).__name__}: {exc})")
        return [still, moving]


def _prepare_destination(out: Path) -> None:
    """Refuse to replace a non-empty folder that is not an armposture report."""
    if out.exists():
        if not out.is_dir():
            raise InputError(f"report destination {out} exists and is not a folder (a file "
                             "is never replaced by a report); choose another -o DIR")
        if any(out.iterdir()) and not (out / MARKER_FILE).exists():
            raise InputError(
                f"report destination {out} is a non-empty folder that is not an armposture "
                "report; choose another -o DIR or empty it"
            )


def reproduce(
    out_dir: str | os.PathLike[str],
    *,
    quick: bool = False,
    studies: Mapping[str, str | SectionFunction] | None = None,
    only: Sequence[str] | None = None,
    show_progress: bool = True,
    scenes: bool = True,
    command: str = "",
) -> Report:
    """Run the studies and write the report into ``out_dir``.

    Args:
        out_dir: report folder (created; a previous report there is replaced, any other
            non-empty folder is refused).
        quick: run every study small (the whole run in well under a minute).
        studies: key to module name (or ``report_section`` callable); default
            :data:`STUDIES`.
        only: run only these keys (the others are listed as skipped).
        show_progress: draw a progress bar on standard error (one bar, each study
            weighted by :data:`EXPECTED_SECONDS`).
        scenes: export the 3D scenes (offline meshcat pages).
        command: the command line, shown in the report.

    Returns:
        The finished :class:`Report`.

    Raises:
        InputError: ``out_dir`` is a non-empty folder that is not a report, or
            ``only`` names an unknown study.
        KeyboardInterrupt: the run was interrupted (nothing is left behind).
    """
    from tqdm.auto import tqdm

    from . import html

    studies = dict(STUDIES if studies is None else studies)
    if only:
        unknown = sorted(set(only) - set(studies))
        if unknown:
            raise InputError(f"unknown studies {unknown}; choose from {sorted(studies)}")
    out = Path(out_dir).absolute()
    _prepare_destination(out)
    started = time.perf_counter()
    started_at = datetime.now(UTC)
    record = {"command": command, "seed": None, "quick": bool(quick), "only": list(only or []),
              "started_utc": started_at.isoformat(timespec="seconds"),
              "armposture_version": _version()}
    selected = [k for k in studies if not only or k in only]
    weights = {k: EXPECTED_SECONDS.get(k, DEFAULT_EXPECTED_SECONDS)[0 if quick else 1]
               for k in [*selected, "scenes"]}
    all_warnings: list[str] = []
    with atomic_folder(out, record=record, what="report folder") as build:
        outcomes: list[StudyOutcome] = []
        bar = tqdm(total=sum(weights.values()), desc="armposture reproduce", file=sys.stderr,
                   disable=not show_progress, dynamic_ncols=True, smoothing=0.0,
                   bar_format="{desc} {percentage:3.0f}%|{bar}| [{elapsed}, "
                   "about {remaining} left]")
        tracker = _WeightedProgress(bar, weights)
        with bar:
            for key, target in studies.items():
                if only and key not in only:
                    outcomes.append(StudyOutcome(key, "skipped", error="not selected (--only)"))
                    continue
                tracker.start(key)
                outcome = _run_study(key, target, build, quick, tracker)
                all_warnings.extend(outcome.warnings)
                outcomes.append(outcome)
                tracker.finish(key)
            tracker.start("3D scenes and the page")
            if scenes:
                with warnings.catch_warnings(record=True) as caught:
                    _collect_all_warnings()
                    _export_scenes(outcomes, build, quick)
                _record_warnings("scenes", caught, all_warnings)
            elapsed = time.perf_counter() - started
            meta = {
                "armposture_version": _version(),
                "quick": bool(quick),
                "command": command,
                "started_utc": started_at.isoformat(timespec="seconds"),
                "seconds": round(elapsed, 2),
            }
            metrics = _metrics(outcomes, meta)
            # shown in the page, not a metric
            meta["data_folder"], why = _data_folder()
            if meta["data_folder"] is None:
                meta["data_folder_why"] = why
            atomic_write_text(build / "metrics.json",
                              json.dumps(metrics, indent=2, allow_nan=False) + "\n")
            atomic_write_text(build / MARKER_FILE, "armposture report\n")
            # Written last: a folder with index.html is a finished report.
            atomic_write_text(build / "index.html", html.render_report(outcomes, meta, root=build))
            tracker.finish("scenes")
    return Report(out, out / "index.html", out / "metrics.json", outcomes,
                  time.perf_counter() - started, all_warnings)


def _run_study(key: str, target, build: Path, quick: bool, tracker) -> StudyOutcome:
    """Run one study's ``report_section``; a missing study is "not available".

    Its warnings are collected (each distinct one once) into the outcome instead of
    being printed between the progress bar's updates.
    """
    t0 = time.perf_counter()
    try:
        func = _resolve(target)
    except (ImportError, AttributeError) as exc:
        return StudyOutcome(key, "not available", error=f"{type(exc).__name__}: {exc}")
    study_dir = build / key
    study_dir.mkdir(parents=True, exist_ok=True)

    def progress(message: str) -> None:
        tracker.message(message if message.startswith(f"{key}:") else f"{key}: {message}")

    with warnings.catch_warnings(record=True) as caught:
        _collect_all_warnings()
        try:
            section = _check_section(func(study_dir, quick=quick, progress=progress), key)
            section.figures = [(_relative(p, build, study_dir), c) for p, c in section.figures]
            section.tables = {c: _relative(p, build, study_dir)
                              for c, p in section.tables.items()}
        except Exception as exc:  # a study's bug is reported, the others still run
            detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            tb = traceback.format_exc(limit=-3)
            outcome = StudyOutcome(key, "failed", time.perf_counter() - t0,
                                   error=f"{detail}\n{tb}")
        else:
            outcome = StudyOutcome(key, "ok", time.perf_counter() - t0, section=section)
    _record_warnings(key, caught, outcome.warnings)
    return outcome


def _export_scenes(outcomes: list[StudyOutcome], build: Path, quick: bool) -> None:
    t0 = time.perf_counter()
    scenes_dir = build / "scenes"
    # the studies' own scenes appear in their sections; the report adds its own views
    supplied = [(o, s) for o in outcomes if o.section for s in o.section.scenes]
    holder = StudyOutcome("scene", "ok")
    holder.section = Section(
        "scene", "3D views of predicted postures",
        "Offline meshcat pages made by the report: a SIMULATED reaching trial of the "
        "reaching package with the measured arm against Criterion I, Criterion II and "
        "their combination, then Criterion I toward the mouth on the EXO-UL7 right arm of "
        "the default subject (1.75 m).")
    try:
        supplied += [(holder, scene) for scene in _default_scenes(quick)]
    except (ImportError, AttributeError) as exc:  # no arm model in this installation
        holder.status = "not available"
        holder.error = f"no scene could be made: {type(exc).__name__}: {exc}"
    except Exception as exc:  # noqa: BLE001 - a bug: shown in the report
        holder.status = "failed"
        holder.error = f"no scene could be made: {type(exc).__name__}: {exc}"
    outcomes.append(holder)
    counts: dict[str, int] = {}
    for outcome, scene in supplied:
        i = counts[outcome.key] = counts.get(outcome.key, -1) + 1
        path = scenes_dir / f"{outcome.key}_{i}.html"
        try:
            _export_scene(scene, path)
        except Exception as exc:  # noqa: BLE001 - a scene's failure must not hide the report
            outcome.error += f"\nscene {scene.title!r} not exported: {type(exc).__name__}: {exc}"
            continue
        outcome.scene_files.append((path.relative_to(build).as_posix(), scene.title))
    holder.seconds = time.perf_counter() - t0


#: Sub-folders of a data folder laid out as ``../shared/data`` (at least one must be there).
DATA_SUBFOLDERS = ("pyomeca", "kineticstoolkit", "rotations", "ue_adl")


def _data_folder() -> tuple[str | None, str]:
    """The folder of the real recordings when it holds them, else None and why not.

    Returns:
        ``(folder, "")``, or ``(None, why)`` with ``why`` in words for the report's
        reader (the page shows it).
    """
    import os

    from ..datasets import ENV_VAR, data_folder
    from .html import NO_DATA_FOLDER

    folder = data_folder()
    if folder is None:
        return None, NO_DATA_FOLDER
    named = f"the folder named by {ENV_VAR}" if os.environ.get(ENV_VAR) else "the folder"
    if not folder.is_dir():
        return None, f"{named}, {folder}, does not exist"
    if not any((folder / s).is_dir() for s in DATA_SUBFOLDERS):
        return None, (f"{named}, {folder}, holds none of the subfolders "
                      f"{', '.join(s + '/' for s in DATA_SUBFOLDERS)}")
    return str(folder), ""


def _version() -> str:
    from .. import __version__

    return __version__


def _metrics(outcomes: list[StudyOutcome], meta: dict) -> dict:
    studies = {}
    for o in outcomes:
        entry: dict[str, Any] = {"status": o.status, "seconds": round(o.seconds, 3)}
        if o.error:
            entry["error"] = o.error.splitlines()[0]
        if o.section is not None:
            entry["metrics"] = jsonable(dict(o.section.metrics))
            entry["comparisons"] = [jsonable(asdict(c)) for c in o.section.comparisons]
            entry["figures"] = [p.as_posix() for p, _ in o.section.figures]
            entry["tables"] = {c: p.as_posix() for c, p in o.section.tables.items()}
        if o.scene_files:
            entry["scenes"] = [p for p, _ in o.scene_files]
        studies[o.key] = entry
    return {**jsonable(meta), "studies": studies, "complete": True}

