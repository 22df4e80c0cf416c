"""Validation of closed (periodic) trajectories, shared by the analysis modules.

A trajectory is **closed** when its last sample comes back to its first, either
exactly (the first sample repeated at the end) or within one more step (the
samples cover whole cycles with the end point left out, as in ``numpy.linspace(...,
endpoint=False)``). A recording of several cycles is closed when its ends meet
within ``closure_tolerance`` times the size of the figure.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validation import as_array, as_float, as_int
from ..exceptions import DegenerateFitError, ShapeError, TrajectoryError

#: Fewest samples accepted for a closed trajectory (per whole recording).
MIN_FRAMES = 16
#: Relative spread of the time steps below which sampling counts as uniform.
UNIFORM_RTOL = 1e-6


@dataclass(frozen=True)
class Closed:
    """A validated closed trajectory.

    Attributes:
        time: sample times without a repeated end point, shape ``(n,)`` [s].
        values: samples, shape ``(n, d)``.
        repeated_end: whether the input repeated its first sample at the end.
        span: duration of the whole cycles covered [s].
        cycles: number of cycles in ``span``.
        uniform: whether the sampling is uniform.
    """

    time: np.ndarray
    values: np.ndarray
    repeated_end: bool
    span: float
    cycles: int
    uniform: bool

    @property
    def period(self) -> float:
        """Period of one cycle [s]."""
        return self.span / self.cycles

    @property
    def omega(self) -> float:
        """Angular frequency of the fundamental [rad/s]."""
        return 2.0 * np.pi * self.cycles / self.span


def check_time_values(time: Any, values: Any, name: str, width: int | None) -> tuple[
        np.ndarray, np.ndarray]:
    """Check ``time`` (frames,) and ``values`` (frames,) or (frames, d); NaN refused."""
    v = as_array(values, name)
    t = as_array(time, "time")
    if v.ndim == 1:
        v = v[:, None]
    if v.ndim != 2 or (width is not None and v.shape[1] != width):
        want = f"(frames, {width})" if width is not None else "(frames,) or (frames, d)"
        raise ShapeError(f"{name} must have shape {want}, got {np.shape(values)}.")
    if t.ndim != 1 or t.shape[0] != v.shape[0]:
        raise ShapeError(
            f"time must have shape (frames,) = ({v.shape[0]},) like {name}, got {t.shape}."
        )
    if v.shape[0] < MIN_FRAMES:
        raise TrajectoryError(
            f"{name} has {v.shape[0]} samples; at least {MIN_FRAMES} are needed to analyse "
            "a cycle (sample the figure more densely)."
        )
    dt = np.diff(t)
    if np.any(dt <= 0.0):
        i = int(np.argmax(dt <= 0.0))
        raise TrajectoryError(
            f"time must increase strictly; time[{i + 1}] = {t[i + 1]!r} <= time[{i}] = {t[i]!r}."
        )
    return t, v


#: Most cycles :func:`count_cycles` considers in a recording of non-uniform samples.
MAX_COUNTED_CYCLES = 256


def count_cycles(time: np.ndarray, values: np.ndarray, span: float) -> int:
    """Whole cycles in ``span``: the harmonic of the span with the most power.

    Uniform samples use the FFT; non-uniform ones a direct Fourier sum over at most
    :data:`MAX_COUNTED_CYCLES` harmonics (pass ``cycles`` for longer recordings).
    """
    n = values.shape[0]
    centred = values - values.mean(axis=0)
    dt = np.diff(time)
    if np.ptp(dt) <= UNIFORM_RTOL * dt.mean():
        power = np.sum(np.abs(np.fft.rfft(centred, axis=0)[1:]) ** 2, axis=1)
        return int(np.argmax(power[: max(1, n // 4)]) + 1)
    k = np.arange(1, min(max(1, n // 4), MAX_COUNTED_CYCLES) + 1)
    power = np.zeros(k.size)
    for start in range(0, k.size, 32):  # bounded memory: 32 harmonics at a time
        kk = k[start:start + 32]
        phase = np.exp(-2j * np.pi * np.outer(kk, time - time[0]) / span)
        power[start:start + 32] = np.sum(np.abs(phase @ centred) ** 2, axis=1)
    return int(k[np.argmax(power)])


def check_closed(
    time: Any,
    values: Any,
    *,
    name: str = "positions",
    width: int | None = 3,
    cycles: int | None = None,
    closure_tolerance: float = 0.05,
) -> Closed:
    """Validate a closed trajectory and find its cycles.

    Args:
        time: sample times, shape ``(frames,)`` [s], strictly increasing.
        values: samples, shape ``(frames, width)`` (or ``(frames,)`` if width is None).
        name: argument name used in messages.
        width: required number of columns (None for any).
        cycles: whole cycles in the recording; None estimates it from the spectrum.
        closure_tolerance: largest gap between the ends, as a fraction of the figure's
            extent, on top of one sampling step.

    Returns:
        The validated trajectory.

    Raises:
        ShapeError: wrong shapes. NonFiniteError: NaN or inf.
        TrajectoryError: too short, time not increasing, or not closed.
        DegenerateFitError: no motion at all.
    """
    closure_tolerance = as_float(closure_tolerance, "closure_tolerance", low=0.0)
    t, v = check_time_values(time, values, name, width)
    extent = float(np.max(np.ptp(v, axis=0)))
    if extent == 0.0:
        raise DegenerateFitError(f"{name} does not move: the figure has zero extent.")
    gap = float(np.linalg.norm(v[-1] - v[0]))
    steps = np.linalg.norm(np.diff(v, axis=0), axis=1)
    dt = np.diff(t)
    repeated = gap <= 1e-9 * extent
    if repeated:
        span = float(t[-1] - t[0])
        t, v = t[:-1], v[:-1]
        dt = dt[:-1]
    else:
        allowed = closure_tolerance * extent + 2.0 * float(np.max(steps))
        if gap > allowed:
            raise TrajectoryError(
                f"{name} is not closed: its ends are {gap:.4g} apart, more than {allowed:.4g} "
                f"({closure_tolerance:g} of the extent {extent:.4g} plus two steps); pass whole "
                "cycles of the figure (or raise closure_tolerance for a noisy recording)."
            )
        span = float(t[-1] - t[0] + dt.mean())
    uniform = bool(np.ptp(dt) <= UNIFORM_RTOL * dt.mean())
    if cycles is None:
        cycles = count_cycles(t, v, span)
    else:
        cycles = as_int(cycles, "cycles", low=1)
        if t.shape[0] < 4 * cycles:
            raise TrajectoryError(
                f"{t.shape[0]} samples for {cycles} cycles: at least 4 per cycle are needed."
            )
    return Closed(t, v, repeated, span, cycles, uniform)
