"""The statistics of the reaching study, for every swivel source (paper 004 section 5).

:func:`simulate_protocol` runs the SIMULATED subjects of :mod:`.subject` through the
protocol, :func:`estimate` computes the criteria's swivel angles for the trials
(:mod:`.estimators`), and :func:`analyse` every statistic of section 5
(:mod:`.statistics`). Arrays and numbers only: the tables, figures and the report
section are in :mod:`armposture.studies.reaching`.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .._validation import as_flag, as_instances, as_int, check_instance
from ..exceptions import ArmPostureError, InputError
from .statistics import (
    consistency_summary,
    mean_target_errors,
    posture_differences,
    systematic_errors,
    target_postures,
    trajectory_slopes,
)
from .subject import SubjectModel, Trial, default_subjects, simulate_subject

__all__ = ["Analysis", "analyse", "simulate_protocol", "estimate", "arm_for"]


@dataclass
class Analysis:
    """All statistics of one study, for every swivel source.

    Attributes:
        trials: the trials.
        swivels: source name -> one array per trial [rad] (``"measured"`` first).
        simulated: whether the trials are simulated.
        subjects: subject labels in order.
        postures: source -> (subject, target) -> :class:`TargetPostures`.
        differences: source -> subject -> target -> average posture difference [rad].
        summary: source -> subject -> {"median", "max"} [rad].
        systematic: estimator -> (subject, target) -> errors [rad].
        slopes: estimator -> p_TJ per trial.
        pair_slopes: estimator -> (subject, start, end) -> median p_TJ over repeats.
        mean_target: estimator -> (subject, target) -> MEAN_target [rad].
        notes: anything the reader must know (failures, missing estimators).
    """

    trials: list[Trial]
    swivels: dict[str, list[np.ndarray]]
    simulated: bool
    subjects: list[str] = field(default_factory=list)
    postures: dict = field(default_factory=dict)
    differences: dict = field(default_factory=dict)
    summary: dict = field(default_factory=dict)
    systematic: dict = field(default_factory=dict)
    slopes: dict = field(default_factory=dict)
    pair_slopes: dict = field(default_factory=dict)
    mean_target: dict = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def analyse(trials: Sequence[Trial], swivels: dict[str, list[np.ndarray]], *,
            simulated: bool, notes: Sequence[str] = ()) -> Analysis:
    """Compute every statistic of section 5 for each swivel source.

    Args:
        trials: the trials.
        swivels: ``{"measured": [...], "criterion_one": [...], ...}``, one array per trial.
        simulated: label of the data.
        notes: carried into :attr:`Analysis.notes`.
    """
    trials = as_instances(trials, "trials", Trial)
    check_instance(swivels, "swivels", dict)
    if "measured" not in swivels:
        raise InputError("swivels must hold the 'measured' source (one array per trial), "
                         f"got the sources {sorted(swivels)}.")
    simulated = as_flag(simulated, "simulated")
    if not isinstance(notes, list | tuple) or not all(isinstance(n, str) for n in notes):
        raise InputError(f"notes must be a list of texts, got {type(notes).__name__} "
                         f"{notes!r:.60}.", argument="notes")
    a = Analysis(list(trials), dict(swivels), simulated, notes=list(notes))
    a.subjects = sorted({t.subject for t in trials}, key=lambda s: (len(s), s))
    measured = swivels["measured"]
    for src, sw in swivels.items():
        a.postures[src] = target_postures(trials, sw)
        a.differences[src] = posture_differences(trials, sw)
        a.summary[src] = consistency_summary(a.differences[src])
        if src == "measured":
            continue
        a.systematic[src] = systematic_errors(trials, measured, sw)
        a.slopes[src] = trajectory_slopes(trials, measured, sw)
        groups: dict[tuple[str, int, int], list[float]] = defaultdict(list)
        for t, p in zip(trials, a.slopes[src], strict=True):
            groups[(t.subject, t.spec.start, t.spec.end)].append(p)
        a.pair_slopes[src] = {
            k: float(np.nanmedian(v)) if np.isfinite(v).any() else math.nan
            for k, v in groups.items()
        }
        a.mean_target[src] = mean_target_errors(trials, measured, sw)
    return a


def simulate_protocol(seed: int, *, n_subjects: int = 5, repeats: int = 5,
                      subjects: list[SubjectModel] | None = None) -> tuple[list[SubjectModel],
                                                                           list[Trial]]:
    """Simulate the protocol for ``n_subjects`` default subjects (seeded)."""
    seed = as_int(seed, "seed", low=0)
    n_subjects = as_int(n_subjects, "n_subjects", low=1)
    if subjects is not None:
        subjects = as_instances(subjects, "subjects", object)  # each checked when simulated
    subjects = subjects or default_subjects(seed, n_subjects)
    trials: list[Trial] = []
    for i, s in enumerate(subjects):
        trials.extend(simulate_subject(s, seed * 1000 + i + 1, repeats=repeats))
    return subjects, trials


def arm_for(subject: SubjectModel):
    """The EXO-UL7 right arm of a simulated subject (its body, segment lengths)."""
    from ..arm import load_exo_ul7

    return load_exo_ul7("right", body_mass=subject.body_mass, height=subject.height,
                        sex=subject.sex, upper_arm_length=subject.l1, forearm_length=subject.l2)


def estimate(trials: Sequence[Trial], subjects: Sequence[SubjectModel], *,
             criterion_two: bool = True,
             progress: Callable[[str], None] | None = None) -> tuple[dict, list[str]]:
    """Swivel estimates of Criterion I, Criterion II and their combination for the trials.

    Returns:
        ``(swivels, notes)``: sources as in :func:`analyse`, and notes on what failed
        or was not available.
    """
    from .estimators import combined_swivels, criterion_one_swivels, criterion_two_swivels

    notes: list[str] = []
    sw = {"measured": [t.swivel for t in trials]}
    mouths = {s.name: s.mouth() for s in subjects}
    sw["criterion_one"] = criterion_one_swivels(trials, mouths)
    if criterion_two:
        try:
            arms = {s.name: arm_for(s) for s in subjects}
            two, failures = criterion_two_swivels(trials, arms, progress=progress)
        except ArmPostureError as exc:  # e.g. no arm model for a subject: reported
            # (failures of single trials are caught and counted inside; a bug propagates)
            notes.append(f"Criterion II could not run "
                         f"({type(exc).__name__}: {exc}); its statistics are missing")
        else:
            sw["criterion_two"] = two
            sw["combined"] = combined_swivels(sw["criterion_one"], two)
            if failures:
                notes.append(f"Criterion II failed on {len(failures)} of {len(trials)} trials "
                             f"(NaN, excluded from its statistics); first: {failures[0]}")
    else:
        notes.append("Criterion II skipped (criterion_two=False)")
    return sw, notes
