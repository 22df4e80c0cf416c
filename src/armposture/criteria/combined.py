"""Combined estimator: a weighted combination of Criterion I and Criterion II.

In the manner of Kim, Li and Rosen (2012), the kinematic (Criterion I) and the
dynamic (Criterion II) swivel estimates are mixed with one weight ``w`` in
``[0, 1]`` (``criteria/combined.toml``)::

    phi = phi_I + (1 - w) * wrap(phi_II - phi_I)

the weighted mean taken along the shorter arc, so that angles near +-pi combine
correctly (``w = 1``: Criterion I alone; ``w = 0``: Criterion II alone).

:func:`fit_weight` fits ``w`` to a recording by least squares on the wrapped
residuals ``wrap(phi_measured - phi)``; the problem is a one-parameter linear
least squares with the closed-form solution
``1 - w = sum(b d) / sum(d^2)``, ``b = wrap(phi_measured - phi_I)``,
``d = wrap(phi_II - phi_I)``. The unconstrained value is reported next to the
value restricted to ``[0, 1]`` (for a convex quadratic, the restricted optimum
is the unconstrained one moved to the nearer bound).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validation import as_array, as_broadcast_arrays, as_float, as_vectors
from ..exceptions import DegenerateFitError, InputError, ShapeError
from ..kinematics.angles import wrap_angle
from ..kinematics.geometry import check_arm
from ..kinematics.swivel import swivel_angle
from .config import CriterionTwoConfig, load_combined

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["combine", "fit_weight", "WeightFit", "fit_weight_to_recording"]


def combine(swivel_one: Any, swivel_two: Any, weight: float | None = None) -> np.ndarray:
    """Weighted combination of the two estimates along the shorter arc.

    Args:
        swivel_one: Criterion I swivel angles [rad], shape ``(...)``.
        swivel_two: Criterion II swivel angles [rad], broadcast with ``swivel_one``.
        weight: weight of Criterion I in ``[0, 1]``; default ``criteria/combined.toml``.

    Returns:
        Combined swivel angles [rad] in ``(-pi, pi]``
        (:func:`~armposture.kinematics.wrap_angle`), shape of the broadcast.

    Raises:
        ShapeError: ``swivel_one`` and ``swivel_two`` do not broadcast together.

    Example:
        >>> from armposture.criteria import combine
        >>> float(combine(0.2, -0.4, 0.25))
        -0.25
    """
    w = load_combined().weight if weight is None else as_float(weight, "weight")
    if not (0.0 <= w <= 1.0):
        raise InputError(f"weight must be in [0, 1], got {w}.", argument="weight")
    a, b = as_broadcast_arrays(swivel_one=swivel_one, swivel_two=swivel_two)
    return wrap_angle(a + (1.0 - w) * wrap_angle(b - a))


@dataclass(frozen=True)
class WeightFit:
    """Least-squares weight of the combined estimator.

    Attributes:
        weight: the weight restricted to ``[0, 1]``.
        unconstrained: the unconstrained least-squares value (may lie outside).
        rms: root-mean-square wrapped residual at ``weight`` [rad].
        rms_one: the same with Criterion I alone [rad].
        rms_two: the same with Criterion II alone [rad].
        samples: number of samples used.
    """

    weight: float
    unconstrained: float
    rms: float
    rms_one: float
    rms_two: float
    samples: int


def fit_weight(measured: Any, swivel_one: Any, swivel_two: Any) -> WeightFit:
    """Fit the weight of :func:`combine` to measured swivel angles by least squares.

    Args:
        measured: measured swivel angles [rad], shape ``(n,)``.
        swivel_one: Criterion I estimates, shape ``(n,)``.
        swivel_two: Criterion II estimates, shape ``(n,)``.

    Returns:
        A :class:`WeightFit`.

    Raises:
        DegenerateFitError: fewer than 2 samples, or the two criteria agree
            everywhere (the weight is then undetermined).
        ShapeError, NonFiniteError: malformed input.
    """
    m = as_array(measured, "measured").reshape(-1)
    a = as_array(swivel_one, "swivel_one").reshape(-1)
    b = as_array(swivel_two, "swivel_two").reshape(-1)
    if not (m.shape == a.shape == b.shape):
        raise ShapeError(f"measured, swivel_one and swivel_two have shapes {m.shape}, "
                         f"{a.shape}, {b.shape}; they must be equal.")
    if m.size < 2:
        raise DegenerateFitError(f"the weight fit needs at least 2 samples, got {m.size}.")
    d = wrap_angle(b - a)
    r = wrap_angle(m - a)
    dd = float(d @ d)
    if dd <= 1e-12 * m.size:
        raise DegenerateFitError(
            "Criterion I and Criterion II agree on every sample (sum of squared differences "
            f"{dd:.3g} rad^2): the weight is undetermined."
        )
    unconstrained = 1.0 - float(r @ d) / dd
    weight = min(max(unconstrained, 0.0), 1.0)

    def rms(w):
        return float(np.sqrt(np.mean(wrap_angle(m - (a + (1.0 - w) * d)) ** 2)))

    return WeightFit(weight, unconstrained, rms(weight), rms(1.0), rms(0.0), int(m.size))


def fit_weight_to_recording(
    arm: Arm,
    time: Any,
    shoulder: Any,
    elbow: Any,
    wrist: Any,
    target: Any,
    *,
    config: CriterionTwoConfig | None = None,
) -> tuple[WeightFit, dict[str, np.ndarray]]:
    """Fit the weight to a recording of shoulder, elbow and wrist centres.

    The measured swivel angle comes from the three centres
    (:func:`armposture.swivel_angle`); Criterion I from the closed form with the
    target; Criterion II from :func:`~armposture.criteria.criterion_two` started at
    the measured swivel angle of the first sample, on the wrist positions relative
    to the shoulder (moved to ``arm.shoulder``). The centres must be in the arm's
    base-frame orientation (x right, y forward, z up), and the wrist must be in
    reach of ``arm`` (build it with the subject's segment lengths).

    Args:
        arm: an :class:`armposture.Arm`.
        time: time stamps ``(frames,)`` [s].
        shoulder: shoulder centres ``(frames, 3)`` [m].
        elbow: elbow centres ``(frames, 3)`` [m].
        wrist: wrist centres ``(frames, 3)`` [m].
        target: the mouth relative to the shoulder, ``(3,)`` or ``(frames, 3)`` [m].
        config: Criterion II parameters.

    Returns:
        ``(fit, series)`` with the series ``measured``, ``one``, ``two``,
        ``combined`` (swivel angles [rad], ``(frames,)``).
    """
    from .criterion_one import criterion_one
    from .criterion_two import criterion_two

    check_arm(arm)
    s = as_vectors(shoulder, "shoulder")
    e = as_vectors(elbow, "elbow")
    w = as_vectors(wrist, "wrist")
    measured = np.asarray(swivel_angle(s, e, w, arm.reference))
    rel = w - s + np.asarray(arm.shoulder)
    one = criterion_one(arm.shoulder, rel, np.asarray(arm.shoulder) + as_vectors(target, "target"),
                        arm.reference)
    two = criterion_two(arm, time, rel, float(measured[0]), config=config).swivel
    fit = fit_weight(measured, one, two)
    series = {"measured": measured, "one": one, "two": two,
              "combined": combine(one, two, fit.weight)}
    return fit, series
