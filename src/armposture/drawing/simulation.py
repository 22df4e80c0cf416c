"""The simulation study of the paper's Figs 8-11, vectorised.

For ``draws`` random sets of means and amplitudes (drawn uniformly over
:class:`RandomRanges`) and every combination of the phase lags ``delta1, delta2,
delta3`` in steps of 15 degrees (24^3 combinations), the wrist trajectory of the
sinusoidal model (second eq 15, through eq 14, arm and forearm of equal length) is
analysed exactly as a recording is (:func:`~armposture.drawing.plane_of_motion`):
normal from the cycle average of ``V x A``, azimuth and elevation (eq 12), slant
from the fundamentals rotated by eq 13a, planarity (first eq 15).

Speed: the wrist is the sum of an elbow term, which depends on ``theta`` and
``eta`` (``delta1``), and a forearm term, which depends on ``beta`` and ``alpha``
(``delta2, delta3``). Every quantity of the analysis is linear (fundamental) or
bilinear (``mean(V x A)``, ``mean(V V^T)``) in the trajectory, so the 24^3 x draws
analyses reduce to matrix products of the two small sets of terms; nothing of size
``24^3 x draws x samples`` is ever formed. A test checks the result against
:func:`~armposture.drawing.plane_of_motion` run trajectory by trajectory.

The random ranges: the paper's table of ranges is lost from the text. The defaults
of :data:`PAPER_RANGES_DEG` are chosen to encompass the experimental values the
paper reports; see :class:`RandomRanges`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .._validation import as_float, as_int, check_instance
from ..exceptions import InputError
from .kinematics import derivatives_from_spectrum
from .plane import (
    DEGENERATE_NORMAL_RTOL,
    planarity_from_moments,
    plane_from_normal,
    primed_from_st,
    slant_from_fundamentals,
)
from .sinusoids import SinusoidParameters

__all__ = [
    "PAPER_RANGES_DEG",
    "EQUAL_AMPLITUDE_RANGES_DEG",
    "fig8_mean_abs_elevation_deg",
    "RandomRanges",
    "SimulationResult",
    "draw_parameters",
    "phase_grid",
    "simulate",
]

#: The four angles of the sinusoidal model, each with the ``(low, high)`` range [deg]
#: of its mean (``theta0``, ...) and of its amplitude (``theta1``, ...): the table
#: behind :data:`PAPER_RANGES_DEG`, with its reasons there.
_PAPER_ANGLE_RANGES_DEG: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {
    "theta": ((10.0, 70.0), (10.0, 35.0)),
    "eta": ((0.0, 60.0), (3.0, 25.0)),
    "beta": ((45.0, 120.0), (10.0, 35.0)),
    "alpha": ((-60.0, 0.0), (3.0, 25.0)),
}

#: The ranges used by default, in degrees: ``name -> (low, high)``, for the eight
#: names ``theta0, theta1, eta0, eta1, beta0, beta1, alpha0, alpha1`` (mean, amplitude).
#:
#: The paper's table is lost; these encompass what its text and figures report and
#: reproduce Fig 8 (mean |Psi| 16.1-17.2 deg out of phase, 46.5-48.9 deg in phase
#: over seeds 0-3 at full size; the paper: 17 and 49):
#:
#: * elevation amplitudes ``theta1, beta1`` 10-35 deg: the modulations of Fig 3
#:   (a frontal ellipse, scale 45 deg per division) and of the trials of Table 1
#:   (|Psi| < 45 deg, whose elevation fundamentals had distortion below 30 %);
#:   below 10 deg the paper's only example is the near-horizontal Fig 5 (a 3 deg,
#:   61 %-distorted forearm elevation), the kind of trial Table 1 left out;
#: * yaw amplitudes ``eta1, alpha1`` 3-25 deg: smaller than the elevations in
#:   Figs 3 and 5; with a yaw range as wide as the elevation range the
#:   out-of-phase mean rises above 19 deg (``docs/drawing.md``);
#: * ``theta0`` 10-70 deg: the upper arm between near-vertical (the Appendix:
#:   subjects lowered it, "decrease theta0", for horizontal figures) and raised well
#:   in front (figures drawn at shoulder height);
#: * ``beta0`` 45-120 deg: "beta0 was usually less than 90" for near-vertical planes,
#:   "approximately 90 (the forearm horizontal)" for horizontal ones;
#: * ``eta0`` 0-60 deg and ``alpha0`` -60-0 deg: "the mean value eta0 of arm yaw is
#:   generally positive, while that of forearm yaw alpha0 is usually negative".
#:
#: :data:`EQUAL_AMPLITUDE_RANGES_DEG` keeps the former defaults (all amplitudes
#: 3-30 deg: 20.8 and 46.7 deg at seed 0).
PAPER_RANGES_DEG: Mapping[str, tuple[float, float]] = MappingProxyType({
    f"{angle}{i}": bounds
    for angle, mean_and_amplitude in _PAPER_ANGLE_RANGES_DEG.items()
    for i, bounds in enumerate(mean_and_amplitude)
})

#: The defaults of earlier releases: every amplitude 3-30 deg (equal ranges).
EQUAL_AMPLITUDE_RANGES_DEG: Mapping[str, tuple[float, float]] = MappingProxyType({
    **PAPER_RANGES_DEG, **{f"{angle}1": (3.0, 30.0) for angle in _PAPER_ANGLE_RANGES_DEG}
})

_NAMES = tuple(PAPER_RANGES_DEG)


@dataclass(frozen=True)
class RandomRanges:
    """Uniform ranges of the random means and amplitudes [rad].

    Attributes:
        bounds: ``name -> (low, high)`` for the eight names ``theta0, theta1, eta0,
            eta1, beta0, beta1, alpha0, alpha1`` [rad].
    """

    bounds: Mapping[str, tuple[float, float]] = field(
        default_factory=lambda: {k: (float(np.deg2rad(a)), float(np.deg2rad(b)))
                                 for k, (a, b) in PAPER_RANGES_DEG.items()})

    def __post_init__(self) -> None:
        check_instance(self.bounds, "bounds", Mapping)
        missing = [n for n in _NAMES if n not in self.bounds]
        extra = [n for n in self.bounds if n not in _NAMES]
        if missing or extra:
            raise InputError(f"ranges need exactly {_NAMES}; missing {missing}, unknown {extra}.")
        for name, (lo, hi) in self.bounds.items():
            if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
                raise InputError(f"range of {name} must be finite with low <= high, "
                                 f"got ({lo!r}, {hi!r}).")
            if name.endswith("1") and lo < 0.0:
                raise InputError(f"{name} is an amplitude: its range must be >= 0.")

    @classmethod
    def from_degrees(cls, bounds_deg: Mapping[str, tuple[float, float]]) -> RandomRanges:
        """Build from ``name -> (low_deg, high_deg)``."""
        return cls({k: (float(np.deg2rad(a)), float(np.deg2rad(b)))
                    for k, (a, b) in bounds_deg.items()})

    def degrees(self) -> dict[str, tuple[float, float]]:
        """The ranges in degrees (for tables), rounded to 1e-9 deg."""
        return {k: (round(float(np.rad2deg(a)), 9), round(float(np.rad2deg(b)), 9))
                for k, (a, b) in self.bounds.items()}


def draw_parameters(ranges: RandomRanges, draws: int, seed: int) -> dict[str, np.ndarray]:
    """Random means and amplitudes, uniform over ``ranges``.

    Args:
        ranges: the ranges.
        draws: number of random combinations (100 in the paper).
        seed: seed of ``numpy.random.default_rng``.

    Returns:
        ``name -> array (draws,)`` [rad] for the eight names.

    Raises:
        InputError: ``ranges`` not a :class:`RandomRanges`, ``draws`` not a positive
            integer or ``seed`` not a non-negative integer.
    """
    check_instance(ranges, "ranges", RandomRanges)
    draws = as_int(draws, "draws", low=1)
    rng = np.random.default_rng(as_int(seed, "seed", low=0))
    return {n: rng.uniform(*ranges.bounds[n], size=draws) for n in _NAMES}


def phase_grid(step_deg: float = 15.0) -> np.ndarray:
    """Phase lags ``0, step, ..., 360 - step`` [rad] (24 values for 15 degrees)."""
    step_deg = as_float(step_deg, "step_deg", low=0.0, low_open=True, unit="deg")
    count = 360.0 / step_deg
    if abs(count - round(count)) >= 1e-9:
        raise InputError(f"step_deg must divide 360, got {step_deg!r}.")
    return np.deg2rad(step_deg * np.arange(round(count)))


@dataclass(frozen=True)
class SimulationResult:
    """The analysed wrist motions of the study.

    Arrays are indexed ``[i1, i2, i3, k]``: phase lags ``phases[i1]`` of ``eta``,
    ``phases[i2]`` of ``beta``, ``phases[i3]`` of ``alpha`` (all behind ``theta``), and
    random draw ``k``.

    Attributes:
        phases: shape ``(P,)`` [rad].
        azimuth: chi, shape ``(P, P, P, draws)`` [rad].
        elevation: Psi, same shape [rad].
        slant: sigma, same shape [rad].
        planarity: epsilon, same shape.
        degenerate: where no plane exists (``mean(V x A) = 0``), same shape, bool;
            the angles are NaN there.
        parameters: the random means and amplitudes, ``name -> (draws,)`` [rad].
        ranges: the ranges they were drawn from.
        seed: the seed.
    """

    phases: np.ndarray
    azimuth: np.ndarray
    elevation: np.ndarray
    slant: np.ndarray
    planarity: np.ndarray
    degenerate: np.ndarray
    parameters: dict[str, np.ndarray]
    ranges: RandomRanges
    seed: int

    def sinusoids(self, i1: int, i2: int, i3: int, k: int) -> SinusoidParameters:
        """The sinusoid parameters of one simulated motion."""
        p = {n: self.parameters[n][k] for n in _NAMES}
        ph = self.phases
        return SinusoidParameters(**p, delta1=ph[i1], delta2=ph[i2], delta3=ph[i3])


def _spectral(x: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Velocity, acceleration (spectral) and complex fundamental of x (..., N, 3)."""
    n = x.shape[-2]
    spec = np.fft.rfft(x, axis=-2)
    vel, acc = derivatives_from_spectrum(spec, n, period)
    return vel, acc, (2.0 / n) * spec[..., 1, :]


def simulate(
    ranges: RandomRanges | None = None,
    *,
    draws: int = 100,
    seed: int = 0,
    step_deg: float = 15.0,
    samples: int = 32,
    upper_arm_length: float = 1.0,
    forearm_length: float = 1.0,
) -> SimulationResult:
    """Run the simulation of Figs 8-11.

    Args:
        ranges: ranges of the random means and amplitudes (default
            :data:`PAPER_RANGES_DEG`).
        draws: random combinations of means and amplitudes (100 in the paper; at
            most 100000).
        seed: seed of the random draws.
        step_deg: phase step [deg] (15 in the paper: 24 values of each lag).
        samples: samples per cycle, 8 to 4096 (32 resolves every harmonic that matters for
            amplitudes up to 35 degrees).
        upper_arm_length: l1 (equal to l2 in the paper; the angles do not depend on
            the common scale) [m].
        forearm_length: l2 [m].

    Returns:
        The analysed motions.

    Raises:
        InputError: ``ranges`` is not a :class:`RandomRanges` (or None), or a size,
            seed or length out of range.
    """
    ranges = RandomRanges() if ranges is None else check_instance(ranges, "ranges", RandomRanges)
    samples = as_int(samples, "samples", low=8, high=4096)
    draws = as_int(draws, "draws", low=1, high=100_000)
    seed = as_int(seed, "seed", low=0)
    step_deg = as_float(step_deg, "step_deg", low=0.1, high=360.0, unit="deg")
    upper_arm_length = as_float(upper_arm_length, "upper_arm_length", low=0.0,
                                low_open=True, unit="m")
    forearm_length = as_float(forearm_length, "forearm_length", low=0.0, low_open=True,
                              unit="m")
    par = draw_parameters(ranges, draws, seed)
    phases = phase_grid(step_deg)
    nph = phases.size
    pt = 2.0 * np.pi * np.arange(samples) / samples  # period 1 s
    l1, l2 = float(upper_arm_length), float(forearm_length)

    def wave(name: str, lags: np.ndarray) -> np.ndarray:  # (P, draws, N)
        mean = par[f"{name}0"][None, :, None]
        amp = par[f"{name}1"][None, :, None]
        return mean + amp * np.cos(pt[None, None, :] - lags[:, None, None])

    theta = wave("theta", np.zeros(1))[0]          # (K, N)
    eta = wave("eta", phases)                      # (P, K, N)
    beta = wave("beta", phases)
    alpha = wave("alpha", phases)
    st = np.sin(theta)
    elbow = l1 * np.stack(np.broadcast_arrays(st * np.cos(eta), st * np.sin(eta),
                                              np.cos(theta)[None]), axis=-1)   # (P,K,N,3)
    sb = np.sin(beta)[:, None]
    fore = l2 * np.stack(np.broadcast_arrays(sb * np.cos(alpha)[None], sb * np.sin(alpha)[None],
                                             -np.cos(beta)[:, None]), axis=-1)  # (P,P,K,N,3)
    fore = fore.reshape(nph * nph, *fore.shape[2:])                              # (J,K,N,3)
    ve, ae, ce = _spectral(elbow, 1.0)
    vf, af, cf = _spectral(fore, 1.0)

    def cross_mean(v: np.ndarray, a: np.ndarray) -> np.ndarray:
        return np.cross(v, a).mean(axis=-2)

    def pair(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """G[i, j, k, a, b] = mean_n x[i, k, n, a] y[j, k, n, b]."""
        xk = np.moveaxis(x, 1, 0)            # (K, I, N, 3)
        yk = np.moveaxis(y, 1, 0)            # (K, J, N, 3)
        kk, ii, nn, _ = xk.shape
        jj = yk.shape[1]
        xm = np.moveaxis(xk, 2, 3).reshape(kk, ii * 3, nn)
        ym = np.moveaxis(yk, 2, 3).reshape(kk, jj * 3, nn)
        g = np.matmul(xm, np.swapaxes(ym, 1, 2)) / nn      # (K, I*3, J*3)
        return g.reshape(kk, ii, 3, jj, 3).transpose(1, 3, 0, 2, 4)

    g1 = pair(ve, af)      # mean Ve_a Af_b
    g2 = pair(ae, vf)      # mean Ae_a Vf_b
    gab = g1 + np.swapaxes(g2, -1, -2)  # mean (Ve_a Af_b + Vf_a Ae_b)
    cross_terms = np.stack([gab[..., 1, 2] - gab[..., 2, 1],
                            gab[..., 2, 0] - gab[..., 0, 2],
                            gab[..., 0, 1] - gab[..., 1, 0]], axis=-1)  # (I, J, K, 3)
    del g1, g2, gab
    mean_cross = (cross_mean(ve, ae)[:, None] + cross_mean(vf, af)[None] + cross_terms)
    g3 = pair(ve, vf)
    moments = (np.einsum("iknA,iknB->ikAB", ve, ve)[:, None] / samples
               + np.einsum("jknA,jknB->jkAB", vf, vf)[None] / samples
               + g3 + np.swapaxes(g3, -1, -2))
    del g3
    # scale of the degeneracy test: mean |V| |A| <= sqrt(mean|V|^2 mean|A|^2)
    vv = (np.sum(ve**2, -1).mean(-1)[:, None] + np.sum(vf**2, -1).mean(-1)[None]) * 2.0
    aa = (np.sum(ae**2, -1).mean(-1)[:, None] + np.sum(af**2, -1).mean(-1)[None]) * 2.0
    degenerate = np.linalg.norm(mean_cross, axis=-1) <= DEGENERATE_NORMAL_RTOL * np.sqrt(vv * aa)
    safe = np.where(degenerate[..., None], np.array([1.0, 0.0, 0.0]), mean_cross)
    b, chi, psi = plane_from_normal(safe)
    rot = primed_from_st(chi, psi)
    coef = ce[:, None] + cf[None]
    sigma = slant_from_fundamentals(coef, rot)
    eps = planarity_from_moments(moments, b)

    def shaped(x: np.ndarray) -> np.ndarray:
        x = np.where(degenerate, np.nan, x) if x.dtype != bool else x
        return x.reshape(nph, nph, nph, -1)

    return SimulationResult(
        phases=phases,
        azimuth=shaped(chi),
        elevation=shaped(psi),
        slant=shaped(sigma),
        planarity=shaped(eps),
        degenerate=degenerate.reshape(nph, nph, nph, -1),
        parameters=par,
        ranges=ranges,
        seed=int(seed),
    )


def fig8_mean_abs_elevation_deg(result: SimulationResult) -> tuple[float, float]:
    """Mean ``|Psi|`` [deg] with ``beta`` 180 degrees out of phase and in phase (Fig 8).

    Over every yaw lag and draw, degenerate motions excluded.

    Returns:
        ``(out_of_phase, in_phase)`` [deg]; the paper: 17 and 49.
    """
    ph = np.rad2deg(result.phases)
    i180 = int(np.argmin(np.abs(ph - 180.0)))
    if abs(ph[i180] - 180.0) > 1e-9:
        raise InputError("the phase grid has no 180-degree lag (use a step dividing 180).")
    a = np.abs(np.rad2deg(result.elevation))
    return float(np.nanmean(a[:, i180])), float(np.nanmean(a[:, 0]))
