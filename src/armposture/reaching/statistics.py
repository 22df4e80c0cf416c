"""Posture statistics of paper 004, section 5, for any swivel-angle estimator.

Every function takes the trials (:class:`~armposture.reaching.subject.Trial`, real
or simulated) and, per trial, a swivel-angle array (radians, one value per sample):
the measured one (``trial.swivel``) or an estimator's. Definitions:

* **Start posture** of a trial: the swivel angle "when he/she moves away from the
  target", the mean over the first ``window`` seconds (the finger held on the start
  target); **end posture**: mean over the last ``window`` seconds (steady on the
  end target). Chosen ``window`` = 0.1 s; the paper does not say how many samples.
* **Average posture difference** at a target (Figs 10-13):
  ``|mean(start postures at the target) - mean(end postures at the target)|`` over
  all trials of a subject that start, respectively end, there; per subject the
  median and the maximum over the eight targets.
* **Systematic error** (Fig 14): per target, mean estimated minus mean measured
  start posture, and the same for end postures.
* **Slope p_TJ** (Figs 15-17): the slope of the first-order least-squares regression
  of the measured swivel angle on the estimated swivel angle along one trajectory,
  ``p = cov(est, meas) / var(est)`` (section 5.2: "regression of the measured swivel
  angles with respect to the estimated swivel angles"). Categories: green
  ``p > 0.6``, red ``p < -0.6``, yellow otherwise. **Chosen:** a trajectory whose
  estimate hardly varies (SD along the trajectory below :data:`FLAT_ESTIMATE_SD_DEG`
  = 0.5 deg, of the order of the measurement noise) has no meaningful slope (a
  near-zero variance in the denominator makes ``p`` explode): NaN, category
  ``"undefined"``, counted separately. The paper does not discuss this case.
* **MEAN_target** (Figs 16-17): the mean absolute estimation error of the postures at
  a target (the start postures of the trials leaving it and the end postures of the
  trials reaching it). Categories: green < 10 deg, red > 20 deg, yellow between.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validation import as_array, as_float, check_instance
from ..exceptions import DegenerateFitError, InputError, ShapeError
from ..kinematics.angles import wrap_angle
from .subject import Trial

__all__ = [
    "POSTURE_WINDOW_S",
    "FLAT_ESTIMATE_SD_DEG",
    "SLOPE_THRESHOLD",
    "MEAN_TARGET_THRESHOLDS_DEG",
    "TargetPostures",
    "start_end",
    "target_postures",
    "posture_differences",
    "consistency_summary",
    "systematic_errors",
    "trajectory_slope",
    "slope_category",
    "trajectory_slopes",
    "mean_target_errors",
    "mean_target_category",
    "path_fraction",
    "forward_backward_symmetry",
    "pair_symmetries",
    "wrap_angle",
]

#: Averaging window of start and end postures [s].
POSTURE_WINDOW_S = 0.1
#: |p_TJ| threshold between the categories of Figs 16-17.
SLOPE_THRESHOLD = 0.6
#: MEAN_target thresholds of Figs 16-17 [deg].
MEAN_TARGET_THRESHOLDS_DEG = (10.0, 20.0)
#: Below this SD of the estimate along a trajectory, p_TJ is undefined [deg].
FLAT_ESTIMATE_SD_DEG = 0.5
_MIN_VAR = math.radians(FLAT_ESTIMATE_SD_DEG) ** 2


def _check(trials: Sequence[Trial], swivels: Sequence[np.ndarray],
           name: str = "swivels") -> list[np.ndarray]:
    """Check one swivel array per trial; return them as float64 arrays (NaN allowed)."""
    for arg, value in (("trials", trials), (name, swivels)):
        if isinstance(value, str | bytes) or not isinstance(value, Sequence | np.ndarray) or (
                isinstance(value, np.ndarray) and value.ndim == 0):
            raise InputError(f"{arg} must be a list (one entry per trial), got "
                             f"{type(value).__name__} {value!r:.60}")
    for i, t in enumerate(trials):
        if not isinstance(t, Trial):
            raise InputError(f"trials[{i}] must be a Trial, got {type(t).__name__}")
    if len(trials) != len(swivels):
        raise InputError(f"{len(trials)} trials but {len(swivels)} arrays in {name}")
    arrays = []
    for i, (t, s) in enumerate(zip(trials, swivels, strict=True)):
        arrays.append(as_array(s, f"{name}[{i}]", finite=False))  # NaN: no estimate
        if np.shape(s) != t.time.shape:
            raise InputError(
                f"trial {t.subject} {t.spec}: swivel shape {np.shape(s)} != time {t.time.shape}"
            )
    return arrays


def _check_window(window: object) -> float:
    return as_float(window, "window", low=0.0, low_open=True, unit="s")


def start_end(
    trial: Trial, swivel: np.ndarray, window: float = POSTURE_WINDOW_S
) -> tuple[float, float]:
    """Start and end posture of one trial [rad] (circular means over the windows).

    Args:
        trial: the trial (its ``time`` [s], shape ``(frames,)``).
        swivel: the trial's swivel angles [rad], shape ``(frames,)``, NaN where
            undefined.
        window: length of the start and end windows [s].

    NaN samples are ignored; a window with no finite sample gives NaN.

    Raises:
        InputError: ``trial`` is not a :class:`Trial`, or ``window`` not > 0.
        ShapeError: ``swivel`` does not have one value per frame of the trial.
    """
    check_instance(trial, "trial", Trial)
    window = _check_window(window)
    t = trial.time
    phi = as_array(swivel, "swivel", finite=False)
    if phi.shape != t.shape:
        raise ShapeError(
            f"swivel must have one angle per frame of the trial, shape {t.shape}, "
            f"got shape {phi.shape}.",
            argument="swivel",
        )
    return _start_end(t, phi, window)


def _start_end(t: np.ndarray, phi: np.ndarray, window: float) -> tuple[float, float]:
    """:func:`start_end` of checked times, swivels (same shape) and window."""
    first = t <= t[0] + window + 1e-12
    last = t >= t[-1] - window - 1e-12

    def cmean(x: np.ndarray) -> float:
        x = x[np.isfinite(x)]
        return float(np.arctan2(np.sin(x).mean(), np.cos(x).mean())) if x.size else math.nan

    return cmean(phi[first]), cmean(phi[last])


@dataclass(frozen=True)
class TargetPostures:
    """Start and end postures of one subject at one target [rad].

    Attributes:
        subject: subject label.
        target: target number.
        start: start postures (one per trial leaving the target).
        end: end postures (one per trial reaching the target).
    """

    subject: str
    target: int
    start: np.ndarray
    end: np.ndarray

    @property
    def start_mean(self) -> float:
        """Mean start posture [rad]."""
        return float(np.nanmean(self.start)) if self.start.size else math.nan

    @property
    def end_mean(self) -> float:
        """Mean end posture [rad]."""
        return float(np.nanmean(self.end)) if self.end.size else math.nan

    @property
    def difference(self) -> float:
        """Average posture difference ``|mean start - mean end|`` [rad]."""
        return abs(float(wrap_angle(self.start_mean - self.end_mean)))


def target_postures(
    trials: Sequence[Trial], swivels: Sequence[np.ndarray], window: float = POSTURE_WINDOW_S
) -> dict[tuple[str, int], TargetPostures]:
    """Start and end postures per (subject, target) for one swivel source."""
    arrays = _check(trials, swivels)
    return _target_postures(trials, arrays, _check_window(window))


def _target_postures(
    trials: Sequence[Trial], swivels: Sequence[np.ndarray], window: float
) -> dict[tuple[str, int], TargetPostures]:
    """:func:`target_postures` of checked trials, float64 swivels and window."""
    starts: dict[tuple[str, int], list[float]] = defaultdict(list)
    ends: dict[tuple[str, int], list[float]] = defaultdict(list)
    for trial, sw in zip(trials, swivels, strict=True):
        a, b = _start_end(trial.time, sw, window)
        starts[(trial.subject, trial.spec.start)].append(a)
        ends[(trial.subject, trial.spec.end)].append(b)
    keys = sorted(set(starts) | set(ends))
    return {
        k: TargetPostures(k[0], k[1], np.array(starts.get(k, [])), np.array(ends.get(k, [])))
        for k in keys
    }


def posture_differences(
    trials: Sequence[Trial], swivels: Sequence[np.ndarray], window: float = POSTURE_WINDOW_S
) -> dict[str, dict[int, float]]:
    """Average posture difference per subject and target [rad] (Figs 11-13)."""
    out: dict[str, dict[int, float]] = defaultdict(dict)
    for (subj, tgt), tp in target_postures(trials, swivels, window).items():
        if tp.start.size and tp.end.size:
            out[subj][tgt] = tp.difference
    return dict(out)


def consistency_summary(differences: dict[str, dict[int, float]]) -> dict[str, dict[str, float]]:
    """Per subject: median and maximum of the average posture differences [rad].

    Args:
        differences: subject -> target -> average posture difference [rad], as
            :func:`posture_differences` returns.

    Raises:
        InputError: not such a mapping, or a subject without targets.
    """
    check_instance(differences, "differences", dict)
    for subject, d in differences.items():
        if not isinstance(d, dict) or not d:
            raise InputError(f"differences[{subject!r}] must map targets to posture "
                             f"differences [rad], got {type(d).__name__} {d!r:.60}.")
        for target, v in d.items():
            as_float(v, f"differences[{subject!r}][{target!r}]", finite=False, unit="rad")
    return {
        s: {"median": float(np.median(list(d.values()))), "max": float(np.max(list(d.values())))}
        for s, d in differences.items()
    }


def systematic_errors(
    trials: Sequence[Trial],
    measured: Sequence[np.ndarray],
    estimated: Sequence[np.ndarray],
    window: float = POSTURE_WINDOW_S,
) -> dict[tuple[str, int], dict[str, float]]:
    """Per (subject, target): mean est - mean measured, start and end postures [rad]."""
    measured = _check(trials, measured, "measured")
    estimated = _check(trials, estimated, "estimated")
    window = _check_window(window)
    m = _target_postures(trials, measured, window)
    e = _target_postures(trials, estimated, window)
    return {
        k: {
            "start": float(wrap_angle(e[k].start_mean - m[k].start_mean)),
            "end": float(wrap_angle(e[k].end_mean - m[k].end_mean)),
            "measured_start": m[k].start_mean,
            "measured_end": m[k].end_mean,
            "estimated_start": e[k].start_mean,
            "estimated_end": e[k].end_mean,
        }
        for k in m
    }


def trajectory_slope(measured: np.ndarray, estimated: np.ndarray) -> float:
    """Slope p_TJ of the regression ``measured = p * estimated + c`` along a trajectory.

    Args:
        measured: shape ``(n,)`` [rad].
        estimated: shape ``(n,)`` [rad] (unwrapped with respect to ``measured``).

    Returns:
        The slope [-], NaN when the estimate does not vary.

    Raises:
        DegenerateFitError: fewer than 3 samples with both values finite.
    """
    m = as_array(measured, "measured", finite=False)
    e = as_array(estimated, "estimated", finite=False)
    if m.shape != e.shape:
        raise InputError(f"measured {m.shape} and estimated {e.shape} differ in shape.")
    ok = np.isfinite(m) & np.isfinite(e)
    if ok.sum() < 3:
        raise DegenerateFitError(f"p_TJ needs >= 3 finite samples, got {int(ok.sum())}")
    m, e = m[ok], e[ok]
    e = m + wrap_angle(e - m)  # remove 2 pi jumps between the two
    ve = float(np.var(e))
    if ve < _MIN_VAR:
        return math.nan
    return float(np.mean((e - e.mean()) * (m - m.mean())) / ve)


def slope_category(p: float) -> str:
    """``"green"`` (p > 0.6), ``"red"`` (p < -0.6), ``"yellow"``, or ``"undefined"``."""
    p = as_float(p, "p", finite=False)
    if not math.isfinite(p):
        return "undefined"
    if p > SLOPE_THRESHOLD:
        return "green"
    if p < -SLOPE_THRESHOLD:
        return "red"
    return "yellow"


def trajectory_slopes(
    trials: Sequence[Trial], measured: Sequence[np.ndarray], estimated: Sequence[np.ndarray]
) -> list[float]:
    """p_TJ of every trial, in order (NaN for a trial whose estimate failed, all NaN)."""
    _check(trials, measured, "measured")
    _check(trials, estimated, "estimated")
    out = []
    for m, e in zip(measured, estimated, strict=True):
        try:
            out.append(trajectory_slope(m, e))
        except DegenerateFitError:
            out.append(math.nan)
    return out


def mean_target_errors(
    trials: Sequence[Trial],
    measured: Sequence[np.ndarray],
    estimated: Sequence[np.ndarray],
    window: float = POSTURE_WINDOW_S,
) -> dict[tuple[str, int], float]:
    """MEAN_target per (subject, target): mean |est - measured| of the target postures [rad]."""
    measured = _check(trials, measured, "measured")
    estimated = _check(trials, estimated, "estimated")
    window = _check_window(window)
    errs: dict[tuple[str, int], list[float]] = defaultdict(list)
    for trial, m, e in zip(trials, measured, estimated, strict=True):
        ma, mb = _start_end(trial.time, m, window)
        ea, eb = _start_end(trial.time, e, window)
        errs[(trial.subject, trial.spec.start)].append(abs(float(wrap_angle(ea - ma))))
        errs[(trial.subject, trial.spec.end)].append(abs(float(wrap_angle(eb - mb))))
    return {k: float(np.nanmean(v)) for k, v in sorted(errs.items())}


def mean_target_category(error_rad: float) -> str:
    """``"green"`` (< 10 deg), ``"red"`` (> 20 deg) or ``"yellow"`` for MEAN_target."""
    deg = math.degrees(as_float(error_rad, "error_rad", finite=False, unit="rad"))
    lo, hi = MEAN_TARGET_THRESHOLDS_DEG
    if not math.isfinite(deg):
        return "undefined"
    return "green" if deg < lo else ("red" if deg > hi else "yellow")


def path_fraction(trial: Trial) -> np.ndarray:
    """Fraction of the straight-line distance covered by the wrist, per sample [-].

    ``|W(t) - W(0)| / |W(end) - W(0)|``, made non-decreasing (running maximum) so
    that it can serve as the abscissa of a profile; shape ``(n,)``.

    Raises:
        DegenerateFitError: the wrist ends where it started.
    """
    w = np.asarray(trial.wrist, dtype=np.float64)
    total = float(np.linalg.norm(w[-1] - w[0]))
    if not total > 0.0:
        raise DegenerateFitError(f"trial {trial.subject} {trial.spec}: the wrist does not move")
    return np.maximum.accumulate(np.linalg.norm(w - w[0], axis=-1) / total)


def forward_backward_symmetry(
    forward: Trial, forward_swivel: np.ndarray, backward: Trial, backward_swivel: np.ndarray,
    *, lo: float = 0.05, hi: float = 0.95, samples: int = 91,
) -> float:
    """RMS difference of the forward and the reversed backward swivel profile [rad] (Fig 9).

    Section 5 of paper 004 (Fig 9): the measured swivel angle of a reach from
    target A to target B and of the reach back from B to A is "approximately
    symmetric". **Chosen** measure (the paper gives none): both profiles as functions
    of the wrist's path fraction ``s`` (:func:`path_fraction`) between ``lo`` and
    ``hi`` (the holds at the targets left out), the backward one read at ``1 - s``,
    and the RMS of their difference over ``samples`` equally spaced values of ``s``.
    0 for a posture that depends on the wrist position only.

    Args:
        forward: the trial A -> B.
        forward_swivel: its swivel angles, shape ``(n,)`` [rad].
        backward: the trial B -> A.
        backward_swivel: shape ``(m,)`` [rad].
        lo: lower end of the path fraction compared [-].
        hi: upper end [-].
        samples: number of comparison points.

    Returns:
        The RMS difference [rad] (NaN when an estimate is NaN).

    Raises:
        InputError: the trials are not each other's reverse.
    """
    if (forward.spec.start, forward.spec.end) != (backward.spec.end, backward.spec.start):
        raise InputError(f"not a forward/backward pair: {forward.spec.start}->"
                         f"{forward.spec.end} and {backward.spec.start}->{backward.spec.end}")
    _check([forward, backward], [forward_swivel, backward_swivel])
    grid = np.linspace(lo, hi, samples)

    def profile(trial: Trial, sw: np.ndarray, at: np.ndarray) -> np.ndarray:
        s = path_fraction(trial)
        keep = np.concatenate([[True], np.diff(s) > 0])
        unwrapped = np.unwrap(np.asarray(sw, dtype=np.float64)[keep])
        return np.interp(at, s[keep], unwrapped)

    f = profile(forward, forward_swivel, grid)
    b = profile(backward, backward_swivel, 1.0 - grid)
    return float(np.sqrt(np.mean(wrap_angle(f - b) ** 2)))


def pair_symmetries(
    trials: Sequence[Trial], swivels: Sequence[np.ndarray],
    pair: tuple[int, int] | None = None,
) -> dict[tuple[str, int, int, int], float]:
    """:func:`forward_backward_symmetry` of every forward/backward pair of trials [rad].

    A trial ``A -> B`` (repeat r) is paired with the trial ``B -> A`` of the same
    subject and repeat.

    Args:
        trials: the trials.
        swivels: one array per trial [rad].
        pair: only the reaches between these two targets (``(25, 88)``: paper 004
            Fig 9, targets 1 and 7); None: every pair.

    Returns:
        ``(subject, A, B, repeat) -> RMS [rad]`` with ``A < B``.
    """
    _check(trials, swivels)
    index = {(t.subject, t.spec.start, t.spec.end, t.spec.repeat): i
             for i, t in enumerate(trials)}
    out = {}
    for (subj, a, b, r), i in sorted(index.items()):
        if a > b or (pair is not None and {a, b} != set(pair)):
            continue
        j = index.get((subj, b, a, r))
        if j is not None:
            out[(subj, a, b, r)] = forward_backward_symmetry(trials[i], swivels[i],
                                                             trials[j], swivels[j])
    return out
