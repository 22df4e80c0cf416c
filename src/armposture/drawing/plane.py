"""The plane of motion of a closed wrist trajectory: eqs 6, 12, 13a and the first eq 15.

Everything is computed in the ST frame of :mod:`armposture.drawing.angles`
(X anterior, Y lateral, Z down); :func:`plane_of_motion` takes positions in the
EXO-UL7 base frame by default and converts them.

* **Normal** ``b``: the time average of ``V x A`` over whole cycles (eq 6, "averaging
  several cycles"), normalised, and turned so that ``b_x > 0`` (anterior), the
  paper's convention; this limits ``|azimuth|`` to 90 degrees.
* **Azimuth** ``chi = atan2(b_y, b_x)`` and **elevation**
  ``Psi = atan2(-b_z, sqrt(b_x^2 + b_y^2))`` (eq 12): both zero for the frontal plane;
  ``chi > 0`` puts the medial part of the figure anterior to its lateral part;
  ``Psi > 0`` (with Z down) puts its lower part anterior, ``Psi < 0`` its upper part
  (as the paper says of Fig 2); ``|Psi| = 90`` degrees is the horizontal plane.
* **Rotation into the frontal plane** (eq 13a): ``r' = R(chi, Psi) r`` with rows
  ``(cPsi cchi, cPsi schi, -sPsi)``, ``(-schi, cchi, 0)``, ``(sPsi cchi, sPsi schi, cPsi)``;
  ``x'`` is along ``b``, ``y'`` lateral and ``z'`` downward in the plane.
* **Slant** ``sigma``: the phase difference between the ``z'`` and ``y'`` fundamentals,
  ``sigma = lag(y') - lag(z')`` in ``(-pi, pi]``. The sign follows the paper's Fig 2
  text: a circle drawn clockwise (as the subject sees it) in the frontal plane has
  ``sigma = -90`` degrees, counter-clockwise ``+90``; an ellipse whose upper part is
  medial has ``|sigma| < 90``, upper part lateral ``|sigma| > 90``.
* **Planarity** ``epsilon`` (the first eq 15):
  ``sqrt(sum v_x'^2 / sum (v_y'^2 + v_z'^2))``, 0 for a planar figure.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from .._validation import as_broadcast_arrays, as_choice, as_vectors
from ..exceptions import DegenerateFitError, InputError
from ._trajectory import Closed, check_closed
from .angles import Side, base_from_st, st_from_base
from .fourier import fundamental_coefficients
from .kinematics import spectral_derivatives

__all__ = [
    "PlaneOfMotion",
    "plane_of_motion",
    "plane_from_normal",
    "normal_from_plane",
    "primed_from_st",
    "slant_from_fundamentals",
    "planarity_from_moments",
]

#: |mean(V x A)| below this fraction of mean(|V| |A|) means no plane (a straight line).
DEGENERATE_NORMAL_RTOL = 1e-9


def plane_from_normal(normal: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit normal with ``b_x >= 0``, azimuth and elevation from any normal (eq 12).

    Args:
        normal: shape ``(..., 3)`` in the ST frame, non-zero.

    Returns:
        ``(b, azimuth, elevation)``: ``b`` shape ``(..., 3)``; angles shape ``(...)``
        [rad], azimuth in ``[-pi/2, pi/2]``, elevation in ``[-pi/2, pi/2]``.
    """
    m = as_vectors(normal, "normal")
    norm = np.linalg.norm(m, axis=-1, keepdims=True)
    if not np.all(norm > 0.0):
        raise InputError("normal must be non-zero: a plane needs a direction.")
    b = m / norm
    flip = (b[..., 0] < 0.0) | ((b[..., 0] == 0.0) & (b[..., 1] < 0.0))
    b = np.where(flip[..., None], -b, b)
    azimuth = np.arctan2(b[..., 1], b[..., 0])
    elevation = np.arctan2(-b[..., 2], np.hypot(b[..., 0], b[..., 1]))
    return b, azimuth, elevation


def normal_from_plane(azimuth: Any, elevation: Any) -> np.ndarray:
    """Unit normal ``b = (cPsi cchi, cPsi schi, -sPsi)`` of a plane (from eq 13b).

    Args:
        azimuth: chi, shape ``(...)`` [rad].
        elevation: Psi, shape ``(...)`` [rad].

    Returns:
        Shape ``(..., 3)``, ST frame.
    """
    chi, psi = as_broadcast_arrays(azimuth=azimuth, elevation=elevation)
    return np.stack(np.broadcast_arrays(np.cos(psi) * np.cos(chi), np.cos(psi) * np.sin(chi),
                                        -np.sin(psi)), axis=-1)


def primed_from_st(azimuth: Any, elevation: Any) -> np.ndarray:
    """The rotation of eq 13a, ``r' = R r``, from the ST frame to the plane's frame.

    Args:
        azimuth: chi, shape ``(...)`` [rad].
        elevation: Psi, shape ``(...)`` [rad].

    Returns:
        Shape ``(..., 3, 3)``; its first row is the normal ``b``.
    """
    chi, psi = as_broadcast_arrays(azimuth=azimuth, elevation=elevation)
    cc, sc, cp, sp = np.cos(chi), np.sin(chi), np.cos(psi), np.sin(psi)
    zero = np.zeros_like(cc * cp)
    rows = [
        [cp * cc, cp * sc, -sp + zero],
        [-sc + zero, cc + zero, zero],
        [sp * cc, sp * sc, cp + zero],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def slant_from_fundamentals(coefficients: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Slant from the complex fundamental of the wrist position.

    Args:
        coefficients: complex fundamental ``a - i b`` of X, Y, Z (ST frame), shape
            ``(..., 3)``, as from :func:`.fourier.fundamental_coefficients`.
        rotation: :func:`primed_from_st`, shape ``(..., 3, 3)``.

    Returns:
        ``sigma = lag(y') - lag(z')``, shape ``(...)`` [rad] in ``(-pi, pi]``.
    """
    primed = np.einsum("...ij,...j->...i", rotation, coefficients)
    return np.angle(primed[..., 2] * np.conj(primed[..., 1]))


def planarity_from_moments(velocity_moments: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Out-of-plane deviation ``epsilon`` (first eq 15) from ``sum V V^T``.

    Args:
        velocity_moments: ``sum_t V V^T`` (or its mean), shape ``(..., 3, 3)``.
        normal: unit normal ``b``, shape ``(..., 3)``.

    Returns:
        ``sqrt(b^T M b / (trace M - b^T M b))``, shape ``(...)``. The quadratic form
        carries rounding of order ``1e-16``, so a planar figure gives ``epsilon`` of
        order ``1e-8`` here; :func:`plane_of_motion` projects each velocity instead.
    """
    out = np.einsum("...i,...ij,...j->...", normal, velocity_moments, normal)
    total = np.trace(velocity_moments, axis1=-2, axis2=-1)
    return np.sqrt(np.maximum(out, 0.0) / (total - out))


@dataclass(frozen=True)
class PlaneOfMotion:
    """Plane of motion and figure parameters of a closed wrist trajectory.

    Attributes:
        azimuth: chi [rad], in ``[-pi/2, pi/2]`` (eq 12).
        elevation: planar elevation Psi [rad], in ``[-pi/2, pi/2]`` (eq 12).
        slant: sigma [rad], in ``(-pi, pi]``.
        planarity: out-of-plane deviation epsilon (first eq 15), 0 for a planar figure.
        normal: unit normal ``b`` in the ST frame (X anterior, Y lateral, Z down),
            ``b_x >= 0``, shape ``(3,)``.
        normal_in_base: the same normal in the EXO-UL7 base frame, shape ``(3,)``.
        lateral_amplitude: amplitude of the ``y'`` fundamental [m].
        vertical_amplitude: amplitude of the ``z'`` fundamental [m].
        centre: mean position, in the frame of the input, shape ``(3,)`` [m].
        period: period of one cycle [s].
        cycles: whole cycles analysed.
    """

    azimuth: float
    elevation: float
    slant: float
    planarity: float
    normal: np.ndarray
    normal_in_base: np.ndarray
    lateral_amplitude: float
    vertical_amplitude: float
    centre: np.ndarray
    period: float
    cycles: int


def plane_of_motion(
    time: Any,
    positions: Any,
    *,
    frame: Literal["base", "st"] = "base",
    side: Side = "right",
    cycles: int | None = None,
    max_harmonic: int | None = None,
    closure_tolerance: float = 0.05,
) -> PlaneOfMotion:
    """Azimuth, elevation, slant and planarity of a closed wrist trajectory.

    Args:
        time: sample times, shape ``(frames,)`` [s], strictly increasing.
        positions: wrist positions, shape ``(frames, 3)`` [m], whole cycles of the
            figure (the first sample may be repeated at the end).
        frame: ``"base"`` (EXO-UL7 base frame: x right, y anterior, z up) or ``"st"``
            (X anterior, Y lateral, Z down).
        side: the drawing arm (sets the lateral direction of the base frame).
        cycles: whole cycles in the recording (None: the strongest harmonic).
        max_harmonic: low-pass for the derivatives of recordings (harmonics kept, as
            multiples of the fundamental); None keeps all.
        closure_tolerance: largest gap between the two ends, as a fraction of the
            figure's extent, on top of one sampling step.

    Returns:
        The plane of motion.

    Raises:
        ShapeError: ``positions`` not ``(frames, 3)`` or ``time`` of another length.
        NonFiniteError: NaN or inf in the input.
        TrajectoryError: fewer than 16 samples, time not increasing, or the
            trajectory not closed.
        DegenerateFitError: no plane: the wrist does not move, or moves on a line.

    Example:
        >>> import numpy as np
        >>> t = np.linspace(0.0, 1.0, 64, endpoint=False)
        >>> w = 2 * np.pi * t          # clockwise circle, as seen by the subject
        >>> p = np.stack([0.1 * np.cos(w), 0.4 + 0 * w, -0.1 * np.sin(w)], axis=1)
        >>> plane = plane_of_motion(t, p)   # base frame, right arm
        >>> [round(float(np.degrees(v)), 6) + 0.0 for v in (plane.azimuth, plane.elevation,
        ...                                         plane.slant)]
        [0.0, 0.0, -90.0]
    """
    as_choice(frame, "frame", ("base", "st"))
    closed = check_closed(time, positions, cycles=cycles, closure_tolerance=closure_tolerance)
    p_in = closed.values
    p = st_from_base(p_in, side) if frame == "base" else p_in
    if closed.uniform:
        vel, acc = spectral_derivatives(
            Closed(closed.time, p, False, closed.span, closed.cycles, True), max_harmonic)
        weights = np.full(p.shape[0], 1.0 / p.shape[0])
    else:
        t = closed.time
        vel = np.gradient(p, t, axis=0, edge_order=2)
        acc = np.gradient(vel, t, axis=0, edge_order=2)
        dt = np.diff(t, append=t[0] + closed.span)
        weights = dt / closed.span
    cross = np.cross(vel, acc)
    mean_cross = weights @ cross
    scale = float(weights @ (np.linalg.norm(vel, axis=1) * np.linalg.norm(acc, axis=1)))
    if not np.linalg.norm(mean_cross) > DEGENERATE_NORMAL_RTOL * scale:
        raise DegenerateFitError(
            "the plane of motion is undetermined: the mean of V x A vanishes (the wrist "
            "moves along a straight line or encloses no area)."
        )
    b, chi, psi = plane_from_normal(mean_cross)
    rot = primed_from_st(chi, psi)
    _, coef, _ = fundamental_coefficients(closed.time, p, closed.omega)
    sigma = slant_from_fundamentals(coef, rot)
    out_of_plane = vel @ b  # v_x' of eq 15, projected directly (exact 0 when planar)
    eps = np.sqrt((weights @ out_of_plane**2)
                  / (weights @ (np.sum(vel**2, axis=1) - out_of_plane**2)))
    primed = rot @ coef
    return PlaneOfMotion(
        azimuth=float(chi),
        elevation=float(psi),
        slant=float(sigma),
        planarity=float(eps),
        normal=b,
        normal_in_base=base_from_st(b, side),
        lateral_amplitude=float(np.abs(primed[1])),
        vertical_amplitude=float(np.abs(primed[2])),
        centre=p_in.mean(axis=0) if closed.uniform else weights @ p_in,
        period=closed.period,
        cycles=closed.cycles,
    )
