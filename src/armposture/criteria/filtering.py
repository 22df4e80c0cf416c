"""Smoothing and differentiation of measured wrist trajectories (Criterion II input).

Criterion II needs joint velocities and accelerations; from measured positions
they are only as good as the filter. The wrist trajectory is smoothed here, once,
with the method of ``criteria/criterion_two.toml``:

* ``"savgol"``: Savitzky-Golay, a local least-squares polynomial of order
  ``polyorder`` over ``window_s`` seconds (the odd number of samples nearest
  ``window_s`` x rate) or ``window_length`` samples; positions, velocities and
  accelerations are the polynomial's value and derivatives (the end windows are
  fitted, not padded: ``scipy.signal.savgol_filter``'s mode ``"interp"``). The three
  derivatives are computed together by :func:`savgol_derivatives`, which does
  ``savgol_filter``'s arithmetic once per trajectory instead of three times (its
  coefficients cached per window, order and step; one edge fit per end);
* ``"butterworth"``: zero-phase low-pass (scipy.signal.butter, second-order
  sections, sosfiltfilt) at ``cutoff_hz``, then second-order central differences
  (numpy.gradient, one-sided at the ends);
* ``"none"``: positions as given, central differences.

Both filters assume uniform sampling: time stamps must increase strictly and the
steps may not differ by more than 1e-3 relative (else
:class:`~armposture.exceptions.TrajectoryError`; resample first). NaN gaps raise
:class:`~armposture.exceptions.NonFiniteError`: nothing is filled here.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np

from .._validation import as_array, as_vectors, check_instance
from ..exceptions import NonFiniteError, ShapeError, TrajectoryError
from .config import CriterionTwoConfig, load_criterion_two

__all__ = ["SmoothedTrajectory", "check_time", "savgol_derivatives", "smooth_trajectory"]

#: Largest relative spread of the time steps accepted as uniform sampling.
UNIFORM_TOLERANCE = 1e-3


class SmoothedTrajectory(NamedTuple):
    """A filtered trajectory.

    Attributes:
        time: time stamps, shape ``(frames,)`` [s].
        position: smoothed positions, shape ``(frames, 3)`` [m].
        velocity: shape ``(frames, 3)`` [m/s].
        acceleration: shape ``(frames, 3)`` [m/s^2].
    """

    time: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


def check_time(time: Any, frames: int | None = None, *, uniform: bool = False) -> np.ndarray:
    """Validate time stamps: finite, 1-D, strictly increasing (optionally uniform).

    Args:
        time: time stamps, shape ``(frames,)`` [s].
        frames: required length (the number of samples of the trajectory).
        uniform: also require a uniform step (relative spread below 1e-3).

    Returns:
        The time stamps as float64.

    Raises:
        TrajectoryError: not increasing, not uniform, or wrong length.
        NonFiniteError: NaN or inf.
    """
    t = as_array(time, "time")
    if t.ndim != 1:
        raise ShapeError(f"time must have shape (frames,), got {t.shape}.")
    if frames is not None and t.shape[0] != frames:
        raise TrajectoryError(f"time has {t.shape[0]} samples, the trajectory {frames}.")
    if t.shape[0] >= 2:
        dt = np.diff(t)
        if np.any(dt <= 0):
            k = int(np.flatnonzero(dt <= 0)[0])
            raise TrajectoryError(
                f"time stamps must increase strictly: time[{k + 1}] = {t[k + 1]!r} s follows "
                f"time[{k}] = {t[k]!r} s."
            )
        if uniform:
            spread = (dt.max() - dt.min()) / dt.mean()
            if spread > UNIFORM_TOLERANCE:
                raise TrajectoryError(
                    f"the filter needs uniform sampling; the time steps range from {dt.min():.6g} "
                    f"to {dt.max():.6g} s (relative spread {spread:.2g} > {UNIFORM_TOLERANCE:g}). "
                    "Resample the trajectory, or use filter method 'none'."
                )
    return t


def smooth_trajectory(
    time: Any, position: Any, config: CriterionTwoConfig | None = None
) -> SmoothedTrajectory:
    """Smooth a measured trajectory and differentiate it (method in the module docstring).

    Args:
        time: time stamps, shape ``(frames,)`` [s], strictly increasing.
        position: positions, shape ``(frames, 3)`` [m].
        config: Criterion II parameters; default ``criteria/criterion_two.toml``.

    Returns:
        A :class:`SmoothedTrajectory`.

    Raises:
        TrajectoryError: time not increasing or not uniform, or fewer samples than
            the filter needs.
        NonFiniteError: NaN gaps in the positions.
    """
    if config is None:
        config = load_criterion_two()
    else:
        check_instance(config, "config", CriterionTwoConfig)
    p = as_vectors(position, "position", finite=False)
    if p.ndim != 2:
        raise ShapeError(f"position must have shape (frames, 3), got {p.shape}.")
    if not np.all(np.isfinite(p)):
        rows = np.flatnonzero(~np.isfinite(p).all(axis=1))
        raise NonFiniteError(
            f"the trajectory has NaN gaps in {len(rows)} sample(s), the first at sample "
            f"{int(rows[0])}; fill them (armposture.mocap) or cut the trajectory first."
        )
    method = config.filter_method
    t = check_time(time, p.shape[0], uniform=method != "none")
    if p.shape[0] < 3:
        raise TrajectoryError(f"a trajectory needs at least 3 samples, got {p.shape[0]}.")
    dt = float(np.mean(np.diff(t)))
    if method == "savgol":
        window = config.window_samples(1.0 / dt)  # window_s [s] at this rate, or samples
        if p.shape[0] < window:
            key = "filter.window_length" if config.window_s is None else "filter.window_s"
            raise TrajectoryError(
                f"the Savitzky-Golay window ({window} samples) is longer than the "
                f"trajectory ({p.shape[0]} samples); shorten {key}."
            )
        pos, vel, acc = savgol_derivatives(p, window, config.polyorder, dt)
        return SmoothedTrajectory(t, pos, vel, acc)
    if method == "butterworth":
        from scipy.signal import butter, sosfiltfilt

        nyquist = 0.5 / dt
        if config.cutoff_hz >= nyquist:
            raise TrajectoryError(
                f"cut-off {config.cutoff_hz} Hz is not below the Nyquist frequency "
                f"{nyquist:.6g} Hz of the trajectory."
            )
        sos = butter(config.order, config.cutoff_hz / nyquist, output="sos")
        pad = 3 * (2 * len(sos) + 1)
        if p.shape[0] <= pad:
            raise TrajectoryError(
                f"the Butterworth filter of order {config.order} needs more than {pad} samples, "
                f"got {p.shape[0]}."
            )
        pos = sosfiltfilt(sos, p, axis=0)
    else:
        pos = p.copy()
    vel = np.gradient(pos, t, axis=0, edge_order=2)
    acc = np.gradient(vel, t, axis=0, edge_order=2)
    return SmoothedTrajectory(t, pos, vel, acc)


@lru_cache(maxsize=64)
def _savgol_plan(window: int, polyorder: int, delta: float) -> tuple:
    """The constant parts of :func:`savgol_derivatives` for one window, order and step.

    Returns ``(coefficients, lhs, scale, rcond)``: the convolution coefficients of
    derivatives 0, 1, 2 (``scipy.signal.savgol_coeffs``, derivative 0 with the step
    1 as ``savgol_filter`` without ``delta``), and the scaled Vandermonde matrix of
    the edge fit with its column scales and ``rcond`` (those of ``savgol_filter``'s
    ``polyfit``). The arrays are read-only (shared by every call).
    """
    from scipy.signal import savgol_coeffs

    coefficients = tuple(
        savgol_coeffs(window, polyorder, deriv=d, delta=delta if d else 1.0) for d in range(3)
    )
    x = np.arange(0, window, dtype=np.float64)
    powers = np.flip(np.arange(polyorder + 1, dtype=np.float64))
    lhs = x[:, None] ** powers[None, :]
    scale = np.sqrt(np.sum(lhs * lhs, axis=0))
    lhs /= scale
    for a in (*coefficients, lhs, scale):
        a.flags.writeable = False
    return coefficients, lhs, scale, window * np.finfo(np.float64).eps


def savgol_derivatives(
    x: np.ndarray, window: int, polyorder: int, delta: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Savitzky-Golay value, first and second derivative along axis 0 (mode ``"interp"``).

    The results of ``scipy.signal.savgol_filter(x, window, polyorder, deriv=d,
    delta=delta, axis=0, mode="interp")`` for ``d = 0, 1, 2`` (derivative 0 without
    ``delta``), with its arithmetic: the interior is ``scipy.ndimage.convolve1d``
    with the ``savgol_coeffs`` of each derivative; the first and last ``window // 2``
    samples are the least-squares polynomial of the first and last window (fitted
    once per end for the three derivatives, by the same scaled-Vandermonde
    ``lstsq``), differentiated and evaluated by Horner's rule, divided by
    ``delta ** d``.

    Args:
        x: samples, shape ``(frames, ...)``, float64, finite.
        window: window length [samples], at most ``frames`` (odd for a centred fit).
        polyorder: polynomial order, below ``window``.
        delta: sample spacing [s] (the unit of the derivatives' time).

    Returns:
        ``(value, first derivative, second derivative)``, each the shape of ``x``
        (units of ``x``, per ``delta``, per ``delta**2``).

    Raises:
        TrajectoryError: ``window`` longer than the signal, or ``polyorder`` not
            below ``window``.
    """
    from scipy.linalg import lstsq
    from scipy.ndimage import convolve1d

    x = np.asarray(x, dtype=np.float64)
    n = x.shape[0]
    if not 0 <= polyorder < window:
        raise TrajectoryError(
            f"polyorder ({polyorder}) must be below the window length ({window}); "
            "lower filter.polyorder or widen the window."
        )
    if window > n:
        raise TrajectoryError(
            f"the Savitzky-Golay window ({window} samples) is longer than the signal "
            f"({n} samples); shorten the window."
        )
    coefficients, lhs, scale, rcond = _savgol_plan(int(window), int(polyorder), float(delta))
    half = window // 2
    flat = x.reshape(n, -1)
    outs = [convolve1d(x, c, axis=0, mode="constant") for c in coefficients]
    # the two end windows: one polynomial fit each, its derivatives for the three outputs
    for start, lo, hi in ((0, 0, half), (n - window, n - half, n)):
        fit = lstsq(lhs, flat[start:start + window], cond=rcond, check_finite=False)[0]
        fit = (fit.T / scale).T
        at = np.arange(lo - start, hi - start, dtype=np.float64).reshape(-1, 1)
        for d, out in enumerate(outs):
            poly = _polyder(fit, d)
            values = np.zeros_like(at)
            for j in range(poly.shape[0]):
                values = values * at + poly[j, ...]
            out.reshape(n, -1)[lo:hi] = values / (delta ** d if d else 1.0)
    return outs[0], outs[1], outs[2]


def _polyder(p: np.ndarray, m: int) -> np.ndarray:
    """The ``m``-th derivative of polynomials in the columns of ``p`` (highest power first)."""
    if m == 0:
        return p
    n = p.shape[0]
    if n <= m:
        return np.zeros_like(p[:1, ...])
    dp = p[:-m, ...].copy()
    for k in range(m):
        dp *= np.arange(n - k - 1, m - k - 1, -1, dtype=p.dtype).reshape(-1, 1)
    return dp
