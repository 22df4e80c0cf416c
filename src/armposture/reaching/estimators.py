"""Swivel-angle estimates per trial from the criteria of :mod:`armposture.criteria`.

Each function returns one array per trial (radians, one value per sample), the form
the statistics of :mod:`armposture.reaching.statistics` take. Criterion II is
started from the measured start posture (the mean swivel angle over the first
:data:`~armposture.reaching.statistics.POSTURE_WINDOW_S` of the trial, moved to the
nearest feasible angle when it lies outside the joint limits, see
:func:`feasible_start`), as the paper does. A trial on which an
estimator fails (for example a posture outside the joint limits) gives NaN and is
counted in the returned failure list, never dropped silently.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..exceptions import ArmPostureError
from .statistics import POSTURE_WINDOW_S, start_end, wrap_angle
from .subject import Trial

__all__ = [
    "criterion_one_swivels",
    "criterion_two_swivels",
    "combined_swivels",
    "feasible_start",
]


def criterion_one_swivels(
    trials: Sequence[Trial], mouth_by_subject: dict[str, np.ndarray]
) -> list[np.ndarray]:
    """Criterion I (closed form) at every sample of every trial [rad].

    Args:
        trials: the trials (wrist and shoulder in the base frame).
        mouth_by_subject: the virtual target ``P_m - S`` per subject, shape ``(3,)`` or
            per sample ``(n, 3)`` relative to the shoulder [m].
    """
    from ..criteria import criterion_one

    out = []
    for t in trials:
        target = t.shoulder + np.asarray(mouth_by_subject[t.subject])
        out.append(np.asarray(criterion_one(t.shoulder, t.wrist, target), dtype=np.float64))
    return out


def feasible_start(arm, time: np.ndarray, wrist: np.ndarray, swivel: float) -> float:
    """The initial swivel angle for Criterion II: ``swivel`` if feasible, else the nearest.

    Feasibility is checked where Criterion II checks it: at the first sample of the
    wrist trajectory smoothed by Criterion II's own filter. An angle outside the
    feasible set is moved to the nearest feasible one (1e-6 rad inside the boundary).

    Args:
        arm: the :class:`armposture.Arm`.
        time: shape ``(n,)`` [s].
        wrist: shape ``(n, 3)`` [m], base frame.
        swivel: the measured start swivel angle [rad].

    Returns:
        The initial swivel angle [rad].
    """
    from ..criteria import smooth_trajectory

    first = smooth_trajectory(time, wrist).position[0]
    feasible = arm.feasible_swivel(first)
    if bool(feasible.contains(swivel)):
        return float(swivel)
    edge = float(feasible.nearest(swivel))
    for lo, hi in feasible.intervals:
        if lo - 1e-12 <= edge <= hi + 1e-12:
            return float(min(max(edge, lo + 1e-6), hi - 1e-6)) if hi - lo > 2e-6 else edge
    return edge


def criterion_two_swivels(
    trials: Sequence[Trial],
    arm_by_subject: dict[str, object],
    *,
    progress: Callable[[str], None] | None = None,
) -> tuple[list[np.ndarray], list[str]]:
    """Criterion II (greedy minimum work per step) started at the measured start posture.

    Args:
        trials: the trials.
        arm_by_subject: an :class:`armposture.Arm` per subject.
        progress: optional callback given a short message every 50 trials.

    Returns:
        ``(swivels, failures)``: one array per trial [rad] (NaN for a failed trial) and
        a message per failed trial.
    """
    from ..criteria.criterion_two import criterion_two

    out: list[np.ndarray] = []
    failures: list[str] = []
    for i, t in enumerate(trials):
        arm = arm_by_subject[t.subject]
        phi0, _ = start_end(t, t.swivel, POSTURE_WINDOW_S)
        try:
            wrist = t.wrist - t.shoulder
            phi0 = feasible_start(arm, t.time, wrist, phi0)
            res = criterion_two(arm, t.time, wrist, phi0)
            out.append(np.asarray(res.swivel, dtype=np.float64))
        except ArmPostureError as exc:
            failures.append(f"{t.subject} {t.spec.start}->{t.spec.end} r{t.spec.repeat}: {exc}")
            out.append(np.full(t.time.shape, np.nan))
        if progress is not None and (i + 1) % 50 == 0:
            progress(f"Criterion II: {i + 1}/{len(trials)} trials")
    return out, failures


def combined_swivels(
    one: Sequence[np.ndarray], two: Sequence[np.ndarray], weight: float | None = None
) -> list[np.ndarray]:
    """The weighted combination ``phi_I + (1 - w) wrap(phi_II - phi_I)`` per trial.

    Args:
        one: Criterion I per trial [rad].
        two: Criterion II per trial [rad].
        weight: ``w`` (default from ``criteria/combined.toml``).
    """
    if weight is None:
        from ..criteria import load_combined

        weight = load_combined().weight
    return [a + (1.0 - weight) * wrap_angle(b - a) for a, b in zip(one, two, strict=True)]
