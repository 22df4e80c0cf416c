"""Swivel-angle estimates per trial from the criteria of :mod:`armposture.criteria`.

Each function returns one array per trial (radians, one value per sample), the form
the statistics of :mod:`armposture.reaching.statistics` take. Criterion II is
started from the measured start posture (the mean swivel angle over the first
:data:`~armposture.reaching.statistics.POSTURE_WINDOW_S` of the trial, clipped into
the feasible set of the first wrist sample), as the paper does. A trial on which an
estimator fails (for example a posture outside the joint limits) gives NaN and is
counted in the returned failure list, never dropped silently.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..exceptions import ArmPostureError
from .statistics import POSTURE_WINDOW_S, start_end, wrap_angle
from .subject import Trial

__all__ = ["criterion_one_swivels", "criterion_two_swivels", "combined_swivels"]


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


def _clip_into(phi: float, feasible) -> float:
    """``phi`` if feasible, else the nearest feasible angle (on the circle)."""
    if hasattr(feasible, "nearest"):  # armposture.feasible.SwivelSet
        return float(phi) if bool(feasible.contains(phi)) else float(feasible.nearest(phi))
    best, dist = phi, np.inf
    for lo, hi in feasible:
        if lo <= phi <= hi:
            return phi
        for edge in (lo, hi):
            d = abs(float(wrap_angle(phi - edge)))
            if d < dist:
                best, dist = edge, d
    return float(best)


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
            phi0 = _clip_into(phi0, arm.feasible_swivel(t.wrist[0] - t.shoulder[0]))
            res = criterion_two(arm, t.time, t.wrist - t.shoulder, phi0)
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
