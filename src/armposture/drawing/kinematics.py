"""Tangential velocity, curvature and the 2/3 power law (eqs 1-5 of the paper).

For a wrist trajectory ``r(t)`` with velocity ``V`` and acceleration ``A``:

* tangential velocity ``v = |V|`` [m/s];
* curvature ``kappa = |V x A| / v^3`` [1/m] (eq 5: ``V x A = v^3 kappa b``);
* angular velocity ``omega = v kappa = |V x A| / v^2`` [rad/s] (eq 2);
* the power law ``omega = K kappa^(2/3)`` (eq 1), fitted as a straight line in
  ``log omega`` against ``log kappa``.

Derivatives of a closed, uniformly sampled trajectory are taken spectrally (exact
for trigonometric polynomials, so an exact harmonic ellipse gives the exponent 2/3
to rounding); otherwise by second-order finite differences (``numpy.gradient``).

Two fits. :func:`fit_power_law` is the legacy one: ordinary least squares of
``log omega`` on ``log kappa``. Angular speed contains the curvature
(``omega = v kappa``), so that regression is partly trivial, and with noise and
filtering such legacy protocols pull the exponent towards the value noise itself
produces (``beta = 1/3`` in the speed form; Maoz et al. 2005; Fraser, Di Luca and
Cook 2025, Exp Brain Res, "a detailed review of the velocity-curvature power law
calculation"). :func:`fit_speed_curvature` follows the protocol those authors
vetted: tangential speed against curvature, ``v = gain kappa^(-beta)``, fitted
in the original (not log) scale by iteratively reweighted least squares with
bisquare weights, derivatives from a Savitzky-Golay filter of the positions for
recordings (order 4, 17 samples, their choice) or spectral for exact closed
trajectories. ``beta = 1 - exponent`` (1/3 for the 2/3 law).

Example, both fits of an exact harmonic ellipse (the 2/3 law holds exactly):

    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 200, endpoint=False)
    >>> w = 2 * np.pi * t
    >>> ellipse = np.stack([0.2 * np.cos(w), 0.1 * np.sin(w), 0 * w], axis=1)
    >>> round(fit_power_law(t, ellipse).exponent, 9)
    0.666666667
    >>> round(fit_speed_curvature(t, ellipse).beta, 9)
    0.333333333
"""

from __future__ import annotations

from typing import Any, Literal, NamedTuple, TypedDict, Unpack

import numpy as np

from .._validation import as_choice, as_float, as_int
from ..exceptions import DegenerateFitError, InputError, TrajectoryError
from ._trajectory import Closed, check_closed, check_time_values

__all__ = [
    "PowerLawFit",
    "DerivativeOptions",
    "velocity_acceleration",
    "tangential_velocity",
    "curvature",
    "angular_velocity",
    "fit_power_law",
    "SpeedCurvatureFit",
    "fit_speed_curvature",
]

Method = Literal["auto", "spectral", "gradient"]


class DerivativeOptions(TypedDict, total=False):
    """The keywords of :func:`velocity_acceleration`, for the functions built on it.

    Each is optional, with the meaning and default of :func:`velocity_acceleration`:
    ``method`` (``"auto"``), ``max_harmonic`` (None), ``cycles`` (None).
    """

    method: Method
    max_harmonic: int | None
    cycles: int | None


class _PowerLawFields(NamedTuple):
    exponent: float
    gain: float


class PowerLawFit(_PowerLawFields):
    """The fitted power law ``omega = gain * kappa ** exponent``.

    A named tuple ``(exponent, gain)`` of finite floats (checked when built).

    Attributes:
        exponent: the exponent (2/3 for the law of eq 1).
        gain: ``K`` [rad/s * m**exponent].

    Raises:
        InputError, NonFiniteError: ``exponent`` or ``gain`` not a finite real number.
    """

    __slots__ = ()

    def __new__(cls, exponent: float, gain: float) -> PowerLawFit:
        """Build the fit from its exponent and gain (finite real numbers)."""
        return super().__new__(cls, as_float(exponent, "exponent"), as_float(gain, "gain"))


def derivatives_from_spectrum(spectrum: np.ndarray, n: int, span: float) -> tuple[
        np.ndarray, np.ndarray]:
    """First and second time derivatives of periodic samples, from their spectrum.

    Args:
        spectrum: ``numpy.fft.rfft`` along axis -2 of ``n`` uniform samples covering
            one period, shape ``(..., n // 2 + 1, d)``.
        n: number of samples.
        span: the period [s].

    Returns:
        ``(velocity, acceleration)``, each of shape ``(..., n, d)`` [unit/s, unit/s^2].
    """
    k = np.fft.rfftfreq(n, d=1.0 / n)[:, None]  # integer harmonics of the span
    iw = 1j * (2.0 * np.pi / span) * k
    first = iw * spectrum
    if n % 2 == 0:
        first[..., -1, :] = 0.0  # the Nyquist term of an odd derivative is not real
    vel = np.fft.irfft(first, n=n, axis=-2)
    acc = np.fft.irfft(iw * iw * spectrum, n=n, axis=-2)
    return vel, acc


def spectral_derivatives(closed: Closed, max_harmonic: int | None) -> tuple[
        np.ndarray, np.ndarray]:
    """First and second time derivatives of a closed, uniformly sampled trajectory."""
    if max_harmonic is not None:
        max_harmonic = as_int(max_harmonic, "max_harmonic", low=1)  # 0 would keep no motion
    n = closed.values.shape[0]
    spectrum = np.fft.rfft(closed.values, axis=0)
    if max_harmonic is not None:
        k = np.fft.rfftfreq(n, d=1.0 / n)
        spectrum[k > max_harmonic * closed.cycles] = 0.0
    return derivatives_from_spectrum(spectrum, n, closed.span)


def velocity_acceleration(
    time: Any,
    positions: Any,
    *,
    method: Method = "auto",
    max_harmonic: int | None = None,
    cycles: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Velocity and acceleration of a sampled trajectory.

    Args:
        time: sample times, shape ``(frames,)`` [s], strictly increasing.
        positions: shape ``(frames, 3)`` [m], any frame.
        method: ``"spectral"`` (closed and uniformly sampled trajectories only),
            ``"gradient"`` (second-order finite differences), or ``"auto"`` (spectral
            when the trajectory is closed and uniformly sampled).
        max_harmonic: spectral only: keep harmonics up to this multiple of the
            fundamental (a low-pass filter for recordings); None keeps all.
        cycles: whole cycles in the recording (spectral; None estimates it).

    Returns:
        ``(velocity, acceleration)``, each of shape ``(frames, 3)`` [m/s], [m/s^2].

    Raises:
        TrajectoryError: too short, time not increasing; for ``"spectral"`` also not
            closed or not uniformly sampled.
    """
    as_choice(method, "method", ("auto", "spectral", "gradient"))
    t, p = check_time_values(time, positions, "positions", 3)
    if method != "gradient":
        try:
            closed = check_closed(t, p, cycles=cycles)
        except TrajectoryError:
            if method == "spectral":
                raise
            closed = None
        if closed is not None and not closed.uniform and method == "spectral":
            raise TrajectoryError("spectral derivatives need uniform sampling; resample first "
                                  "or use method='gradient'.")
        if closed is not None and closed.uniform:
            vel, acc = spectral_derivatives(closed, max_harmonic)
            if closed.repeated_end:
                vel, acc = np.vstack([vel, vel[:1]]), np.vstack([acc, acc[:1]])
            return vel, acc
    vel = np.gradient(p, t, axis=0, edge_order=2)
    return vel, np.gradient(vel, t, axis=0, edge_order=2)


def _speed_and_cross(time: Any, positions: Any, **options: Unpack[DerivativeOptions]
                     ) -> tuple[np.ndarray, np.ndarray]:
    vel, acc = velocity_acceleration(time, positions, **options)
    return np.linalg.norm(vel, axis=1), np.linalg.norm(np.cross(vel, acc), axis=1)


def _defined_log_curvature(
    v: np.ndarray, cross: np.ndarray, why: str
) -> tuple[np.ndarray, np.ndarray]:
    """Samples where the power law is defined, and their log curvature.

    Args:
        v: speed ``|V|``, shape ``(frames,)`` [m/s].
        cross: ``|V x A|``, shape ``(frames,)`` [m^2/s^3].
        why: text put in the message before "no power law to fit" (ends with "; "
            or is empty).

    Returns:
        ``(ok, log_k)``: the mask of samples with non-zero speed and curvature
        (relative to their maxima), shape ``(frames,)``, and ``log(kappa)`` [log 1/m]
        on them.

    Raises:
        DegenerateFitError: fewer than ``max(3, frames // 2)`` samples are defined,
            or the curvature is constant (a circle).
    """
    scale = np.max(cross)
    ok = (v > 1e-12 * np.max(v)) & (cross > 1e-12 * scale) if scale > 0 else np.zeros_like(v,
                                                                                         bool)
    if np.count_nonzero(ok) < max(3, v.size // 2):
        raise DegenerateFitError(
            f"only {np.count_nonzero(ok)} of {v.size} samples have a defined, non-zero "
            f"curvature: {why}no power law to fit."
        )
    log_k = np.log(cross[ok] / v[ok] ** 3)
    if np.ptp(log_k) < 1e-9:
        raise DegenerateFitError(
            "the curvature is constant along the path (a circle): the exponent of the "
            "power law is undetermined."
        )
    return ok, log_k


def tangential_velocity(time: Any, positions: Any, **options: Unpack[DerivativeOptions]
                        ) -> np.ndarray:
    """Tangential velocity (speed along the path) ``v = |V|``.

    Args:
        time: shape ``(frames,)`` [s].
        positions: shape ``(frames, 3)`` [m].
        **options: ``method``, ``max_harmonic``, ``cycles`` of
            :func:`velocity_acceleration`.

    Returns:
        Shape ``(frames,)`` [m/s].
    """
    vel, _ = velocity_acceleration(time, positions, **options)
    return np.linalg.norm(vel, axis=1)


def curvature(time: Any, positions: Any, **options: Unpack[DerivativeOptions]) -> np.ndarray:
    """Curvature ``kappa = |V x A| / |V|^3`` of the path.

    Args:
        time: shape ``(frames,)`` [s].
        positions: shape ``(frames, 3)`` [m].
        **options: see :func:`tangential_velocity`.

    Returns:
        Shape ``(frames,)`` [1/m]; ``inf`` where the speed is zero (a cusp).
    """
    v, cross = _speed_and_cross(time, positions, **options)
    with np.errstate(divide="ignore", invalid="ignore"):
        return cross / v**3


def angular_velocity(time: Any, positions: Any, **options: Unpack[DerivativeOptions]
                     ) -> np.ndarray:
    """Angular velocity of the tangent, ``omega = v kappa = |V x A| / |V|^2``.

    Args:
        time: shape ``(frames,)`` [s].
        positions: shape ``(frames, 3)`` [m].
        **options: see :func:`tangential_velocity`.

    Returns:
        Shape ``(frames,)`` [rad/s].
    """
    v, cross = _speed_and_cross(time, positions, **options)
    with np.errstate(divide="ignore", invalid="ignore"):
        return cross / v**2


def fit_power_law(
    time: Any, positions: Any, **options: Unpack[DerivativeOptions]
) -> PowerLawFit:
    """Fit ``omega = gain * kappa ** exponent`` (eq 1) by least squares in log-log.

    Samples where the law is undefined (zero speed or zero curvature: a stop or an
    inflection point) are left out of the fit; at least half the samples must remain.

    Args:
        time: sample times, shape ``(frames,)`` [s].
        positions: wrist positions, shape ``(frames, 3)`` [m], any frame.
        **options: how the derivatives are taken: ``method``, ``max_harmonic`` (a
            low-pass for spectral derivatives) and ``cycles`` of
            :func:`velocity_acceleration`.

    Returns:
        ``(exponent, gain)``; gain in rad/s * m**exponent.

    Raises:
        DegenerateFitError: the curvature does not vary (a circle, a straight line)
            or too few samples have a defined curvature.
        TrajectoryError, NonFiniteError, ShapeError: bad input.

    Example:
        In the module docstring (an ellipse, exponent 2/3).
    """
    v, cross = _speed_and_cross(time, positions, **options)
    ok, log_k = _defined_log_curvature(v, cross, "the path is (nearly) straight or stops; ")
    log_w = np.log(cross[ok] / v[ok] ** 2)
    design = np.stack([log_k, np.ones_like(log_k)], axis=1)
    (exponent, log_gain), *_ = np.linalg.lstsq(design, log_w, rcond=None)
    return PowerLawFit(float(exponent), float(np.exp(log_gain)))


class SpeedCurvatureFit(NamedTuple):
    """The fitted speed form ``v = gain * kappa ** (-beta)`` (module docstring).

    Attributes:
        beta: the exponent (1/3 for the law of eq 1).
        gain: velocity gain factor [m/s * m**(-beta)].
        exponent: the equivalent exponent of eq 1, ``1 - beta`` (2/3).
        iterations: IRLS iterations used.
    """

    beta: float
    gain: float
    exponent: float
    iterations: int


def fit_speed_curvature(
    time: Any,
    positions: Any,
    *,
    derivatives: Literal["auto", "spectral", "gradient", "savgol"] = "auto",
    window: int = 17,
    order: int = 4,
    max_iterations: int = 50,
) -> SpeedCurvatureFit:
    """Fit ``v = gain kappa^(-beta)`` by bisquare IRLS in the original scale.

    The protocol vetted by Fraser, Di Luca and Cook (2025): tangential speed (not
    angular speed) against curvature, a non-linear fit (not log-log least squares),
    robust bisquare weights (tuning 4.685 times the MAD scale), started from the
    log-log fit.

    Args:
        time: sample times, shape ``(frames,)`` [s].
        positions: shape ``(frames, 3)`` [m].
        derivatives: ``"savgol"`` (Savitzky-Golay derivatives of the positions,
            uniform sampling; for recordings), ``"spectral"``, ``"gradient"``, or
            ``"auto"`` (as :func:`velocity_acceleration`).
        window: Savitzky-Golay window [samples], odd.
        order: Savitzky-Golay polynomial order.
        max_iterations: IRLS iterations at most.

    Returns:
        A :class:`SpeedCurvatureFit`.

    Raises:
        DegenerateFitError: constant curvature (a circle) or too few defined samples.

    Example:
        In the module docstring (an ellipse, beta 1/3).
    """
    from scipy.optimize import least_squares

    if derivatives == "savgol":
        from scipy.signal import savgol_filter

        t, p = check_time_values(time, positions, "positions", 3)
        dt = np.diff(t)
        if not np.allclose(dt, dt[0], rtol=1e-6):
            raise TrajectoryError("Savitzky-Golay derivatives need uniform sampling.")
        if int(window) != window or window % 2 == 0 or window <= order or window > t.size:
            raise InputError(f"window must be an odd integer > order and <= frames, "
                             f"got {window!r}.")
        vel = savgol_filter(p, window, order, deriv=1, delta=dt[0], axis=0)
        acc = savgol_filter(p, window, order, deriv=2, delta=dt[0], axis=0)
        half = window // 2
        vel, acc = vel[half:-half], acc[half:-half]  # drop the filter's edges
        v = np.linalg.norm(vel, axis=1)
        cross = np.linalg.norm(np.cross(vel, acc), axis=1)
    else:
        v, cross = _speed_and_cross(time, positions, method=derivatives)
    ok, log_k = _defined_log_curvature(v, cross, "")
    kappa, speed = cross[ok] / v[ok] ** 3, v[ok]
    slope, intercept = np.polyfit(log_k, np.log(speed), 1)
    x = np.array([np.exp(intercept), -slope])  # (gain, beta) start: the log-log fit
    ks = kappa / np.exp(np.mean(log_k))        # normalised curvature (conditioning)
    x[0] *= np.exp(np.mean(log_k)) ** (-x[1])
    w = np.ones_like(speed)
    used = 0
    for iteration in range(1, int(max_iterations) + 1):
        used = iteration
        def resid(z: np.ndarray, w: np.ndarray = w) -> np.ndarray:
            return np.sqrt(w) * (speed - z[0] * ks ** (-z[1]))

        x_new = least_squares(resid, x, method="lm").x
        r = speed - x_new[0] * ks ** (-x_new[1])
        mad = np.median(np.abs(r - np.median(r)))
        u = r / (4.685 * max(mad / 0.6745, 1e-12 * np.max(speed)))
        w = np.where(np.abs(u) < 1.0, (1.0 - u**2) ** 2, 0.0)
        done = np.allclose(x_new, x, rtol=1e-10, atol=1e-14)
        x = x_new
        if done:
            break
    beta = float(x[1])
    gain = float(x[0] * np.exp(np.mean(log_k)) ** beta)
    return SpeedCurvatureFit(beta, gain, 1.0 - beta, used)
