"""Fourier fundamental of a periodic signal and its distortion, as the paper defines them.

For a signal ``x(t)`` sampled over whole cycles of angular frequency ``p``, the
fundamental is the least-squares fit (the discrete Fourier coefficients for
uniform sampling)

    x(t) ~ mean + amplitude cos(p (t - t0) - phase),     t0 = time[0],

so ``phase`` is a **lag**, as the ``delta`` of eq 15. The paper defines distortion
as "the root-mean-square difference between the fundamental component and the
experimental value, normalized by the latter's variance", ranging from 0 to 1. A
ratio of an RMS to a variance has units, so we read it as the dimensionless

    distortion = sqrt( sum (x - fit)^2 / sum (x - mean)^2 ),

the RMS residual over the RMS modulation: 0 for a pure sinusoid and 1 for a signal
with no power at the fundamental.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..exceptions import DegenerateFitError
from ._trajectory import check_closed

__all__ = ["Fundamental", "fundamental", "fundamental_coefficients"]


@dataclass(frozen=True)
class Fundamental:
    """The fundamental component of one or several signals.

    Attributes:
        mean: mean value, shape ``(d,)`` (signal units).
        amplitude: amplitude of the fundamental, shape ``(d,)``, >= 0.
        phase: lag of the fundamental, shape ``(d,)`` [rad] in ``(-pi, pi]``.
        distortion: RMS residual over RMS modulation, shape ``(d,)``, in [0, 1].
        period: period of one cycle [s].
        cycles: whole cycles in the recording.
    """

    mean: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    distortion: np.ndarray
    period: float
    cycles: int


def fundamental_coefficients(
    time: np.ndarray, values: np.ndarray, omega: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Least-squares fit ``mean + a cos(w t') + b sin(w t')`` with ``t' = t - t[0]``.

    Args:
        time: shape ``(n,)`` [s].
        values: shape ``(n, d)``.
        omega: angular frequency [rad/s].

    Returns:
        ``(mean, complex_coefficient, fit)``: mean ``(d,)``, ``a - i b`` ``(d,)``
        (so that ``abs`` is the amplitude and ``-angle`` the lag), fit ``(n, d)``.
    """
    wt = omega * (time - time[0])
    design = np.stack([np.ones_like(wt), np.cos(wt), np.sin(wt)], axis=1)
    coef, *_ = np.linalg.lstsq(design, values, rcond=None)
    return coef[0], coef[1] - 1j * coef[2], design @ coef


def fundamental(
    time: Any,
    signal: Any,
    *,
    cycles: int | None = None,
    closure_tolerance: float = 0.05,
) -> Fundamental:
    """Mean, amplitude, phase lag and distortion of the fundamental of a periodic signal.

    Args:
        time: sample times, shape ``(frames,)`` [s], strictly increasing.
        signal: shape ``(frames,)`` or ``(frames, d)``, whole cycles of a periodic
            signal (an orientation angle, a wrist coordinate, a velocity).
        cycles: whole cycles in the recording (None: the strongest harmonic).
        closure_tolerance: see :func:`armposture.drawing.plane_of_motion`.

    Returns:
        The fundamental of every column.

    Raises:
        TrajectoryError: too short, time not increasing, or not periodic.
        NonFiniteError: NaN or inf. ShapeError: wrong shapes.
        DegenerateFitError: a constant signal.

    Example:
        >>> import numpy as np
        >>> t = np.linspace(0.0, 2.0, 64, endpoint=False)
        >>> f = fundamental(t, 0.3 + 0.1 * np.cos(np.pi * t - 0.5))
        >>> [round(float(v), 6) for v in (f.mean[0], f.amplitude[0], f.phase[0])]
        [0.3, 0.1, 0.5]
    """
    closed = check_closed(time, signal, name="signal", width=None, cycles=cycles,
                          closure_tolerance=closure_tolerance)
    mean, c, fit = fundamental_coefficients(closed.time, closed.values, closed.omega)
    centred = np.sum((closed.values - mean) ** 2, axis=0)
    if np.any(centred == 0.0):
        raise DegenerateFitError("signal is constant: it has no fundamental.")
    distortion = np.sqrt(np.sum((closed.values - fit) ** 2, axis=0) / centred)
    return Fundamental(mean, np.abs(c), -np.angle(c), distortion,
                       closed.period, closed.cycles)
