"""The swivel criteria against real humans: UE-ADL trials, measured vs estimated.

For every task trial (:func:`process_trial`): the measured swivel angle (shoulder,
elbow, wrist centres of :mod:`.ue_adl`, base frame, left arms mirrored), and

* ``one``: Criterion I (closed form), virtual target = the anthropometric mouth
  (:func:`armposture.criteria.mouth_target` for the subject's height);
* ``one_mouth``: Criterion I with the mouth *measured*: the fingertip at the cup at
  the mouth in the subject's drinking trials of the same arm (median over them);
* ``two``: Criterion II (greedy minimum work), started from the measured posture at
  the first frame of every run of usable frames, on ``load_exo_ul7`` scaled to the
  subject's height, mass and sex, with the segment lengths measured in the static
  trial (the forearm lengthened to reach the trial's farthest wrist when needed);
* ``combined``: ``combine(one, two)`` with the default weight (0.5, not fitted);
* fitted estimators, scored leave-one-subject-out (:func:`leave_one_subject_out`):
  ``combined_fit`` (the combination with its weight fitted by
  :func:`armposture.criteria.fit_weight`, restricted to [0, 1]), ``offset``
  (Criterion I plus a ridge regression of its error on the wrist position relative
  to the shoulder) and ``ridge`` (a ridge regression of the swivel angle on that
  position).

Statistics (:func:`trial_metrics`, :func:`summaries`): RMS and median absolute
error over the usable frames, p_TJ along the movement (paper 004 section 5.2,
:func:`armposture.reaching.statistics.trajectory_slope`), the error at the key
posture (reach end, cup at the mouth, hand on the head), and the posture consistency
over the five repeats: the paper's average posture difference
``|mean start posture - mean end posture|`` at the start position (the drinking and
combing trials leave it and return to it; the reaches end at their target), and the
SD over the repeats of the key posture.

Nothing is tuned to the five subjects: the criteria use their published form and
the library's defaults, the fitted estimators have a fixed ridge penalty
(:data:`RIDGE_ALPHA`, chosen before looking at any error) and every fitted number is
scored on a subject left out of the fit.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validation import (
    as_flag,
    as_float,
    as_instances,
    as_int,
    as_names,
    as_path,
    check_instance,
)
from ..exceptions import ArmPostureError, InputError, TrajectoryError
from ..kinematics import wrap_angle
from .ue_adl import (
    ArmCentres,
    SubjectCalibration,
    SubjectInfo,
    TrialName,
    arm_centres,
    parse_trial_name,
    read_trial,
)

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "ESTIMATORS",
    "FITTED",
    "RIDGE_ALPHA",
    "POSTURE_WINDOW_S",
    "TrialResult",
    "process_trial",
    "measured_mouth",
    "apply_mouth",
    "wrist_features",
    "RidgeModel",
    "fit_ridge",
    "leave_one_subject_out",
    "key_window",
    "trial_metrics",
    "consistency",
    "summaries",
    "wrap",
]

#: Estimators computed for every trial, in output order.
ESTIMATORS: tuple[str, ...] = ("one", "two", "combined", "one_mouth", "combined_fit", "offset",
                               "ridge")
#: The estimators fitted leave-one-subject-out.
FITTED: tuple[str, ...] = ("combined_fit", "offset", "ridge")
#: Ridge penalty on standardised features (fixed a priori, not tuned on the data).
RIDGE_ALPHA = 1.0
#: Window of the start, end and key postures [s] (as armposture.reaching).
POSTURE_WINDOW_S = 0.1
#: Shortest run of usable frames given to Criterion II.
MIN_RUN = 20


def wrap(x):
    """Wrap angles into ``(-pi, pi]`` [rad]: :func:`~armposture.kinematics.wrap_angle`."""
    return wrap_angle(np.asarray(x, dtype=np.float64))


def _cmean(x: np.ndarray) -> float:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(np.arctan2(np.sin(x).mean(), np.cos(x).mean())) if x.size else math.nan


@dataclass
class TrialResult:
    """One processed trial (angles [rad], positions [m], base frame, right-arm convention).

    Attributes:
        trial: the parsed name.
        time: ``(n,)`` [s] from the first frame.
        wrist, elbow, fingertip: ``(n, 3)`` relative to the shoulder.
        usable: ``(n,)`` frames with every centre defined and no cluster flagged.
        swivel: estimator (and ``"measured"``) -> ``(n,)``; NaN where undefined.
        lengths: ``{"upper_arm", "forearm"}`` medians over the usable frames [m].
        arm_lengths: ``(L1, L2)`` of the Criterion II arm [m].
        reach: ``L1 + L2`` of the static trial, the feature scale [m].
        height: the subject's stature [m].
        residual_mm: cluster -> median residual [mm].
        trunk_excursion_mm: sternum excursion [mm].
        notes: what the reader must know about this trial.
    """

    trial: TrialName
    time: np.ndarray
    wrist: np.ndarray
    elbow: np.ndarray
    fingertip: np.ndarray
    usable: np.ndarray
    swivel: dict[str, np.ndarray]
    lengths: dict[str, float]
    arm_lengths: tuple[float, float]
    reach: float
    height: float
    residual_mm: dict[str, float] = field(default_factory=dict)
    trunk_excursion_mm: float = float("nan")
    notes: list[str] = field(default_factory=list)


def _arm(info: SubjectInfo, l1: float, l2: float) -> Arm:
    from ..arm import load_exo_ul7

    return load_exo_ul7("right", body_mass=info.mass, height=info.height,
                        upper_arm_length=round(l1, 3), forearm_length=round(l2, 3),
                        sex=info.sex)


def _runs(mask: np.ndarray, min_length: int) -> list[tuple[int, int]]:
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return [(int(a), int(b)) for a, b in zip(starts, stops, strict=True) if b - a >= min_length]


def _failing_sample(exc: ArmPostureError) -> int | None:
    """The sample a Criterion II error is about (its ``index``), or None."""
    index = exc.index
    if isinstance(index, tuple):
        index = index[0] if index else None
    return int(index) if isinstance(index, int | np.integer) else None


def _criterion_two(arm: Arm, t: np.ndarray, w: np.ndarray, meas: np.ndarray, usable: np.ndarray,
                  notes: list[str]) -> np.ndarray:
    """Criterion II on every run of usable frames, started from the measured swivel.

    Where the greedy search fails at a sample (a wrist whose posture has no swivel
    angle inside the EXO-UL7 joint limits, or out of reach after smoothing; the
    error's ``index``), the frames before it are kept, that sample stays NaN, and the
    estimate restarts from the measured swivel at the next sample. Restarts and
    frames left NaN are counted in the notes (each restart resets the error to zero).
    """
    from ..criteria import criterion_two
    from ..reaching.estimators import feasible_start

    out = np.full(len(t), np.nan)
    pending = _runs(usable, MIN_RUN)
    restarts = 0
    while pending:
        a, b = pending.pop(0)
        try:
            phi0 = feasible_start(arm, t[a:b], w[a:b], float(meas[a]))
        except ArmPostureError:  # no feasible posture at the first sample: skip it
            k = 0
        else:
            try:
                out[a:b] = criterion_two(arm, t[a:b], w[a:b], phi0).swivel
                continue
            except ArmPostureError as exc:
                found = _failing_sample(exc)
                if found is None:
                    notes.append(f"Criterion II failed on frames {a}-{b} "
                                 f"({type(exc).__name__}: {exc}); left NaN")
                    continue
                k = found
        if k >= MIN_RUN:
            try:
                phi0 = feasible_start(arm, t[a:a + k], w[a:a + k], float(meas[a]))
                out[a:a + k] = criterion_two(arm, t[a:a + k], w[a:a + k], phi0).swivel
            except ArmPostureError as exc:
                notes.append(f"Criterion II failed on frames {a}-{a + k} "
                             f"({type(exc).__name__}); left NaN")
        restarts += 1
        if b - (a + k + 1) >= MIN_RUN:
            pending.insert(0, (a + k + 1, b))
    if restarts:
        missing = int((usable & ~np.isfinite(out)).sum())
        notes.append(f"Criterion II: {restarts} restart(s) from the measured swivel after a "
                     "sample with no swivel angle inside the EXO-UL7 joint limits (or out of "
                     f"reach); {missing} usable frames left NaN")
    return out


def key_window(result: TrialResult) -> tuple[np.ndarray, str]:
    """Frames of the task's key posture and its name.

    ``forward``/``across``: the reach end (last :data:`POSTURE_WINDOW_S`, finger on the
    target); ``drink``: the cup at the mouth (the window centred on the highest
    fingertip); ``comb``: the hand on the head (centred on the highest wrist).

    Returns:
        ``(mask (n,), label)``.
    """
    t = result.time
    task = result.trial.task
    if task in ("forward", "across"):
        return t >= t[-1] - POSTURE_WINDOW_S - 1e-9, "reach end"
    z = result.fingertip[:, 2] if task == "drink" else result.wrist[:, 2]
    z = np.where(result.usable, z, np.nan)
    if not np.isfinite(z).any():
        return np.zeros(len(t), bool), "undefined"
    k = int(np.nanargmax(z))
    label = "cup at the mouth" if task == "drink" else "hand on the head"
    return np.abs(t - t[k]) <= POSTURE_WINDOW_S / 2 + 1e-9, label


def process_trial(
    path: str | Path,
    calibration: SubjectCalibration,
    info: SubjectInfo,
    *,
    stride: int = 1,
    criterion_two: bool = True,
) -> TrialResult:
    """Measured swivel, Criterion I, II and combined for one UE-ADL trial.

    Args:
        path: the trial file.
        calibration: the subject's calibration for the trial's arm.
        info: the subject's row of ``subjects.csv``.
        stride: keep every ``stride``-th frame (2 gives 50 Hz from 100 Hz).
        criterion_two: run Criterion II (about 1 ms per frame).

    Returns:
        The result; the fitted estimators and ``one_mouth`` are filled later
        (:func:`apply_mouth`, :func:`leave_one_subject_out`).

    Raises:
        DataFileError: unreadable file.
        MarkerError: a cluster with fewer than three markers seen.
        TrajectoryError: no frame with every joint centre defined.
    """
    from ..criteria import combine, criterion_one, mouth_target
    from ..swivel import swivel_angle

    path = as_path(path, "path")
    check_instance(calibration, "calibration", SubjectCalibration)
    check_instance(info, "info", SubjectInfo)
    stride = as_int(stride, "stride", low=1)
    criterion_two = as_flag(criterion_two, "criterion_two")
    name = parse_trial_name(path.name)
    rec = read_trial(path)
    centres: ArmCentres = arm_centres(rec, calibration)
    sl = slice(None, None, stride)
    t = rec.time[sl]
    e, w = centres.base["elbow"][sl], centres.base["wrist"][sl]
    ftp = centres.base["fingertip"][sl]
    usable = centres.usable[sl].copy()
    notes = list(centres.notes)
    if stride > 1:
        notes.append(f"subsampled to {rec.rate / stride:g} Hz (every {stride}th frame)")
    n = len(t)
    meas = np.full(n, np.nan)
    one = np.full(n, np.nan)
    if usable.any():
        phi, degenerate = swivel_angle(np.zeros(3), e[usable], w[usable], return_degenerate=True)
        phi = np.where(degenerate, np.nan, phi)
        meas[usable] = phi
        if np.any(degenerate):
            notes.append(f"{int(np.sum(degenerate))} frames with a straight arm: no swivel")
        usable &= np.isfinite(meas)
    if not usable.any():
        raise TrajectoryError(f"{name.name}: no usable frame (every frame has a joint centre "
                              "undefined or a cluster flagged)")
    mouth = mouth_target(info.height, "right")
    one[usable] = criterion_one(np.zeros(3), w[usable], mouth)
    l1 = float(np.median(np.linalg.norm(e[usable], axis=1)))
    l2 = float(np.median(np.linalg.norm(w[usable] - e[usable], axis=1)))
    c = calibration.static_centres
    l1_static = float(np.linalg.norm(c["shoulder"] - c["elbow"]))
    l2_static = float(np.linalg.norm(c["elbow"] - c["wrist"]))
    reach = float(np.nanmax(np.linalg.norm(w[usable], axis=1)))
    arm_l2 = max(l2_static, reach - l1_static + 0.01)
    if arm_l2 > l2_static + 1e-9:
        notes.append(f"Criterion II arm: forearm {1e3 * l2_static:.0f} mm (static trial) "
                     f"lengthened to {1e3 * arm_l2:.0f} mm to reach the farthest wrist")
    two = np.full(n, np.nan)
    if criterion_two:
        arm = _arm(info, l1_static, arm_l2)
        two = _criterion_two(arm, t, w, meas, usable, notes)
    both = np.isfinite(one) & np.isfinite(two)
    combined = np.full(n, np.nan)
    if both.any():
        combined[both] = combine(one[both], two[both])
    swivel = {"measured": meas, "one": one, "two": two, "combined": combined}
    residual = {p.calibration.name: float(p.summary()["residual_median_mm"])
                for p in centres.poses.values()}
    return TrialResult(name, t, w, e, ftp, usable, swivel, {"upper_arm": l1, "forearm": l2},
                       (l1_static, arm_l2), l1_static + l2_static, info.height, residual,
                       centres.trunk_excursion_mm, notes)


def measured_mouth(results: Sequence[TrialResult]) -> dict[tuple[str, str], np.ndarray]:
    """The mouth per (subject, side): median fingertip at the cup at the mouth [m].

    Uses the drinking trials only (the fingertip at its highest point, the cup at the
    lips: the target is the fingertip there, a few centimetres in front of the mouth).

    Returns:
        ``{(subject, side): (3,)}`` relative to the shoulder, base frame (mirrored).
    """
    points: dict[tuple[str, str], list[np.ndarray]] = defaultdict(list)
    for r in results:
        if r.trial.task != "drink":
            continue
        mask, _ = key_window(r)
        mask &= r.usable
        if mask.any():
            points[(r.trial.subject, r.trial.side)].append(np.nanmean(r.fingertip[mask], axis=0))
    return {k: np.median(v, axis=0) for k, v in points.items()}


def apply_mouth(results: Sequence[TrialResult], mouths: dict[tuple[str, str], np.ndarray],
                notes: list[str]) -> None:
    """Fill ``swivel["one_mouth"]``: Criterion I toward the measured mouth (in place)."""
    from ..criteria import criterion_one

    for r in results:
        key = (r.trial.subject, r.trial.side)
        out = np.full(len(r.time), np.nan)
        if key in mouths:
            u = r.usable
            out[u] = criterion_one(np.zeros(3), r.wrist[u], mouths[key])
        else:
            r.notes.append("no drinking trial of this arm: no measured mouth")
        r.swivel["one_mouth"] = out


def wrist_features(wrist: np.ndarray, reach: float) -> np.ndarray:
    """Quadratic features of the wrist relative to the shoulder, scaled by the reach.

    Args:
        wrist: ``(n, 3)`` [m], base frame, right-arm convention.
        reach: ``L1 + L2`` [m].

    Returns:
        ``(n, 9)``: ``x, y, z, x^2, y^2, z^2, xy, xz, yz`` of ``wrist / reach``.
    """
    p = np.asarray(wrist, float) / reach
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    return np.stack([x, y, z, x * x, y * y, z * z, x * y, x * z, y * z], axis=1)


@dataclass(frozen=True)
class RidgeModel:
    """``y = b + ((X - mean) / scale) @ coef`` (features of :func:`wrist_features`)."""

    mean: np.ndarray
    scale: np.ndarray
    coef: np.ndarray
    intercept: float

    def predict(self, features: np.ndarray) -> np.ndarray:
        """Predictions ``(n,)`` for features ``(n, k)``."""
        return self.intercept + ((features - self.mean) / self.scale) @ self.coef


def fit_ridge(features: np.ndarray, target: np.ndarray, weights: np.ndarray,
              alpha: float = RIDGE_ALPHA) -> RidgeModel:
    """Weighted ridge regression on standardised features (closed form).

    Minimises ``sum_i w_i (y_i - b - x_i.c)^2 / sum w + alpha |c|^2``.

    Args:
        features: ``(n, k)``.
        target: ``(n,)``.
        weights: ``(n,)`` non-negative.
        alpha: the penalty.
    """
    w = np.asarray(weights, float) / np.sum(weights)
    mean = w @ features
    scale = np.sqrt(w @ (features - mean) ** 2)
    scale = np.where(scale > 0, scale, 1.0)
    xs = (features - mean) / scale
    ym = float(w @ target)
    a = xs.T @ (w[:, None] * xs) + alpha * np.eye(xs.shape[1])
    coef = np.linalg.solve(a, xs.T @ (w * (target - ym)))
    return RidgeModel(mean, scale, coef, ym)


def _training(results: Sequence[TrialResult], step: int = 10):
    feats, resid, meas, weights = [], [], [], []
    for r in results:
        u = np.flatnonzero(r.usable & np.isfinite(r.swivel["one"]))[::step]
        if u.size == 0:
            continue
        feats.append(wrist_features(r.wrist[u], r.reach))
        resid.append(wrap(r.swivel["measured"][u] - r.swivel["one"][u]))
        meas.append(r.swivel["measured"][u])
        weights.append(np.full(u.size, 1.0 / u.size))  # every trial counts once
    return (np.concatenate(feats), np.concatenate(resid), np.concatenate(meas),
            np.concatenate(weights))


def _weight(results: Sequence[TrialResult], step: int = 10) -> float:
    from ..criteria import fit_weight

    m, a, b = [], [], []
    for r in results:
        ok = np.flatnonzero(r.usable & np.isfinite(r.swivel["one"]) &
                            np.isfinite(r.swivel["two"]))[::step]
        m.append(r.swivel["measured"][ok])
        a.append(r.swivel["one"][ok])
        b.append(r.swivel["two"][ok])
    try:
        return fit_weight(np.concatenate(m), np.concatenate(a), np.concatenate(b)).weight
    except ArmPostureError:  # no Criterion II in the training set
        return math.nan


def leave_one_subject_out(results: Sequence[TrialResult],
                          alpha: float = RIDGE_ALPHA) -> dict[str, dict[str, object]]:
    """Fill the fitted estimators of :data:`FITTED`, each fitted without the subject.

    For every subject, the models are fitted on the trials of the *other* subjects
    (one frame in ten; the ridge models weight every trial equally) and predict that
    subject's trials. With a single subject nothing can be held out: they stay NaN.

    Returns:
        Per held-out subject, the training size and the fitted coefficients.
    """
    results = as_instances(results, "results", TrialResult)
    alpha = as_float(alpha, "alpha", low=0.0)
    subjects = sorted({r.trial.subject for r in results})
    info: dict[str, dict[str, object]] = {}
    for s in subjects:
        train = [r for r in results if r.trial.subject != s]
        test = [r for r in results if r.trial.subject == s]
        if not train:
            for r in test:
                for k in FITTED:
                    r.swivel[k] = np.full(len(r.time), np.nan)
                r.notes.append("fitted estimators undefined: no other subject to fit on")
            continue
        x, resid, meas, w = _training(train)
        offset = fit_ridge(x, resid, w, alpha)
        centre = math.atan2(float(w @ np.sin(meas)), float(w @ np.cos(meas)))
        ridge = fit_ridge(x, wrap(meas - centre), w, alpha)
        weight = _weight(train)
        for r in test:
            both = np.isfinite(r.swivel["one"]) & np.isfinite(r.swivel["two"])
            comb = np.full(len(r.time), np.nan)
            if both.any() and math.isfinite(weight):
                comb[both] = wrap(r.swivel["one"][both] + (1.0 - weight) * wrap(
                    r.swivel["two"][both] - r.swivel["one"][both]))
            r.swivel["combined_fit"] = comb
            u = r.usable
            f = wrist_features(r.wrist[u], r.reach)
            off = np.full(len(r.time), np.nan)
            rid = np.full(len(r.time), np.nan)
            off[u] = wrap(r.swivel["one"][u] + offset.predict(f))
            rid[u] = wrap(centre + ridge.predict(f))
            r.swivel["offset"], r.swivel["ridge"] = off, rid
        info[s] = {"trained_on": sorted({r.trial.subject for r in train}),
                   "trials": len(train), "frames": int(x.shape[0]),
                   "combination_weight": None if not math.isfinite(weight) else round(weight, 4),
                   "offset_coef": offset.coef.tolist(), "ridge_coef": ridge.coef.tolist()}
    return info


def _deg(x: float) -> float | None:
    return round(math.degrees(x), 3) if math.isfinite(x) else None


def trial_metrics(r: TrialResult, estimators: Sequence[str] = ESTIMATORS) -> dict[str, object]:
    """Errors of every estimator on one trial (degrees; JSON-ready).

    Returns:
        ``task``, ``side``, ``subject``, ``repeat``, ``frames``, ``rms_deg``,
        ``median_abs_deg``, ``p_TJ``, ``key_posture`` (its name), ``key_error_deg``,
        ``start_deg``/``end_deg``/``key_deg`` (postures per source), lengths, notes.
    """
    from ..exceptions import DegenerateFitError
    from ..reaching.statistics import trajectory_slope

    check_instance(r, "r", TrialResult)
    estimators = as_names(estimators, "estimators", ESTIMATORS)
    meas = r.swivel["measured"]
    key, label = key_window(r)
    t = r.time
    first = t <= t[0] + POSTURE_WINDOW_S + 1e-9
    last = t >= t[-1] - POSTURE_WINDOW_S - 1e-9
    out: dict[str, Any] = {
        "task": r.trial.task, "side": r.trial.side, "subject": r.trial.subject,
        "repeat": r.trial.repeat, "frames": int(len(t)), "frames_usable": int(r.usable.sum()),
        "rms_deg": {}, "median_abs_deg": {}, "p_TJ": {}, "key_error_deg": {},
        "key_posture": label, "start_deg": {}, "end_deg": {}, "key_deg": {},
        "segment_mm": {k: round(1e3 * v, 1) for k, v in r.lengths.items()},
        "criterion_two_arm_mm": [round(1e3 * v, 1) for v in r.arm_lengths],
        "cluster_residual_median_mm": {k: round(v, 3) for k, v in r.residual_mm.items()},
        "trunk_excursion_mm": round(r.trunk_excursion_mm, 1),
        "notes": r.notes,
    }
    for k in ("measured", *estimators):
        if k not in r.swivel:
            continue
        s = r.swivel[k]
        for name, mask in (("start_deg", first), ("end_deg", last), ("key_deg", key)):
            out[name][k] = _deg(_cmean(np.where(r.usable & mask, s, np.nan)))
        if k == "measured":
            continue
        both = np.isfinite(meas) & np.isfinite(s)
        if both.sum() < 3:
            out["rms_deg"][k] = None
            out["median_abs_deg"][k] = None
            out["p_TJ"][k] = None
            out["key_error_deg"][k] = None
            continue
        d = wrap(s[both] - meas[both])
        out["rms_deg"][k] = _deg(float(np.sqrt(np.mean(d * d))))
        out["median_abs_deg"][k] = _deg(float(np.median(np.abs(d))))
        try:
            p = trajectory_slope(meas[both], s[both])
        except DegenerateFitError:
            p = math.nan
        out["p_TJ"][k] = round(p, 4) if math.isfinite(p) else None
        ke, km = out["key_deg"][k], out["key_deg"]["measured"]
        out["key_error_deg"][k] = (None if ke is None or km is None else
                                   round(math.degrees(float(wrap(math.radians(ke - km)))), 3))
    return out


def _circ_sd_deg(values_deg: list[float]) -> float | None:
    v = np.radians([x for x in values_deg if x is not None])
    if v.size < 2:
        return None
    m = math.atan2(float(np.sin(v).mean()), float(np.cos(v).mean()))
    return _deg(float(np.std(wrap(v - m), ddof=1)))


def consistency(metrics: dict[str, dict], estimators: Sequence[str] = ESTIMATORS
                ) -> list[dict[str, object]]:
    """Posture consistency over the repeats, per (subject, task, side).

    Per source (measured and each estimator): the paper's average posture
    difference at the start position, ``|circular mean of the start postures -
    circular mean of the end postures|`` over the repeats (drinking and combing
    only: the reaches do not return; None for them), and the SD over the repeats of
    the key posture [deg].
    """
    metrics, estimators = _check_metrics(metrics, estimators)
    groups: dict[tuple[str, str, str], list[dict]] = defaultdict(list)
    for m in metrics.values():
        groups[(m["subject"], m["task"], m["side"])].append(m)
    rows = []
    for (subj, task, side), ms in sorted(groups.items()):
        row: dict[str, object] = {"subject": subj, "task": task, "side": side,
                                  "repeats": len(ms)}
        for k in ("measured", *estimators):
            starts = [m["start_deg"].get(k) for m in ms]
            ends = [m["end_deg"].get(k) for m in ms]
            keys = [m["key_deg"].get(k) for m in ms]
            diff = None
            if task in ("drink", "comb"):
                a = _cmean(np.radians([x for x in starts if x is not None]))
                b = _cmean(np.radians([x for x in ends if x is not None]))
                diff = _deg(abs(float(wrap(a - b)))) if math.isfinite(a - b) else None
            row[f"{k}_posture_difference_deg"] = diff
            row[f"{k}_key_sd_deg"] = _circ_sd_deg(keys)
        rows.append(row)
    return rows


def _check_metrics(metrics: Any, estimators: Any) -> tuple[dict[str, dict], tuple[str, ...]]:
    """The per-trial metrics (trial name -> :func:`trial_metrics` output) and estimators."""
    check_instance(metrics, "metrics", dict)
    for key, m in metrics.items():
        if not isinstance(m, dict) or not {"subject", "task", "side"} <= m.keys():
            raise InputError(f"metrics[{key!r}] must be the dict of trial_metrics for one "
                             f"trial, got {type(m).__name__} {m!r:.60}.")
    return metrics, as_names(estimators, "estimators", ESTIMATORS)


def _stats(values: Sequence[float | None]) -> dict[str, float | int | None]:
    v = np.array([x for x in values if x is not None], float)
    if v.size == 0:
        return {"n": 0, "mean": None, "median": None, "sd": None, "min": None, "max": None}
    return {"n": int(v.size), "mean": round(float(v.mean()), 3),
            "median": round(float(np.median(v)), 3),
            "sd": round(float(v.std(ddof=1)), 3) if v.size > 1 else None,
            "min": round(float(v.min()), 3), "max": round(float(v.max()), 3)}


def summaries(metrics: dict[str, dict], estimators: Sequence[str] = ESTIMATORS
              ) -> dict[str, Any]:
    """Summaries of the per-trial metrics.

    Returns:
        ``by_task``: task -> estimator -> statistics over trials of ``rms_deg``,
        ``median_abs_deg``, ``key_error_abs_deg``, ``p_TJ`` and the share of trials with
        ``p_TJ > 0.6``; ``by_subject``: subject -> estimator -> mean RMS; ``gain_over_one``:
        estimator -> per subject the mean RMS of Criterion I minus its own (positive =
        better than Criterion I) with the mean, SD, min and max over subjects;
        ``mouth``: per task the mean RMS of Criterion I with the default and with the
        measured mouth.
    """
    metrics, estimators = _check_metrics(metrics, estimators)
    by_task: dict[str, dict[str, Any]] = {}
    tasks = sorted({m["task"] for m in metrics.values()})
    for task in [*tasks, "all"]:
        ms = [m for m in metrics.values() if task == "all" or m["task"] == task]
        by_task[task] = {}
        for k in estimators:
            p = [m["p_TJ"].get(k) for m in ms]
            pv = [x for x in p if x is not None]
            by_task[task][k] = {
                "trials": len(ms),
                "rms_deg": _stats([m["rms_deg"].get(k) for m in ms]),
                "median_abs_deg": _stats([m["median_abs_deg"].get(k) for m in ms]),
                "key_error_abs_deg": _stats([abs(x) if x is not None else None
                                             for x in (m["key_error_deg"].get(k) for m in ms)]),
                "p_TJ": _stats(p),
                "p_TJ_above_0.6_fraction": round(sum(x > 0.6 for x in pv) / len(pv), 3)
                if pv else None,
            }
    subjects = sorted({m["subject"] for m in metrics.values()})
    by_subject = {
        s: {k: _stats([m["rms_deg"].get(k) for m in metrics.values() if m["subject"] == s])
            for k in estimators}
        for s in subjects
    }
    gain: dict[str, Any] = {}
    for k in estimators:
        if k == "one":
            continue
        per: dict[str, float | None] = {}
        for s in subjects:
            a, b = by_subject[s]["one"]["mean"], by_subject[s][k]["mean"]
            per[s] = None if a is None or b is None else round(a - b, 3)
        gain[k] = {"per_subject_deg": per, **_stats(list(per.values()))}
    mouth = {task: {"default": by_task[task]["one"]["rms_deg"]["mean"],
                    "measured": by_task[task].get("one_mouth", {}).get("rms_deg", {}).get("mean")}
             for task in by_task}
    return {"by_task": by_task, "by_subject": by_subject, "gain_over_one": gain,
            "mouth_rms_deg": mouth}


ProgressFn = Callable[[str], None]
