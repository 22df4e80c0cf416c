"""The swivel angle of the arm: its definition, measurement and inverse.

Definition (Li, Kim, Milutinović, Rosen, section 2.3, after Badler and Tolani):

* ``n = (W - S) / ||W - S||``, the unit vector from the shoulder centre ``S`` to the
  wrist centre ``W`` (eq 67);
* ``u`` is the reference vector ``a`` projected on the plane orthogonal to ``n`` and
  normalised (eq 68). ``a = (0, 0, -1)`` **expressed in the arm's base frame** (z up
  for the EXO-UL7), so that ``phi = 0`` puts the elbow at its lowest point;
* ``v = n x u`` completes the right-handed frame ``(n, u, v)``;
* the elbow circle has its centre ``C = S + L1 cos(alpha) n`` and radius
  ``R = L1 sin(alpha)`` (eqs 71-72), where ``alpha`` is the angle at the shoulder
  between the upper arm and ``n``, from the law of cosines
  ``cos(alpha) = (L1^2 + ||W - S||^2 - L2^2) / (2 L1 ||W - S||)``. The printed eq 69
  has the signs and a factor wrong and eq 70 drops a square; this is the geometric
  form (tested against the triangle's side lengths);
* ``E = C + R (cos(phi) u + sin(phi) v)`` (eq 73), so the swivel angle of a measured
  elbow is ``phi = atan2((E - S) . v, (E - S) . u)``, in ``(-pi, pi]``.

Sign: positive ``phi`` turns the elbow about ``n`` by the right-hand rule. In the
EXO-UL7 base frame (x right, y forward, z up), for a right arm reaching forward
``v`` points to the subject's left, so a laterally raised right elbow has a
**negative** swivel angle; the left arm is the mirror image and a laterally raised
left elbow is positive (``phi_left = -phi_right`` for mirrored postures).

The geometric kernels below are written once, in components, over a math backend
(Python floats with :mod:`math`, or NumPy arrays), so that a batch returns exactly
what a loop of single calls returns and a single call costs microseconds.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Literal, NamedTuple, overload

import numpy as np

from .._validation import as_array, as_broadcast_vectors, as_flag, as_float, as_vectors
from ..conventions import SWIVEL_REFERENCE
from ..exceptions import InputError, SingularConfigurationError
from .reach import check_reach, first_index

__all__ = [
    "BATCH",
    "DEFAULT_REFERENCE",
    "FAST_SCALAR",
    "GEOMETRY_TOLERANCE",
    "SCALAR",
    "angle_kernel",
    "check_frame",
    "cos_alpha",
    "elbow_kernel",
    "frame_kernel",
    "unit_reference",
    "SwivelFrame",
    "swivel_angle",
    "elbow_position",
    "elbow_circle",
    "swivel_frame",
]

#: The swivel reference vector ``a`` of Badler and Tolani, in the arm's base frame.
DEFAULT_REFERENCE: tuple[float, float, float] = SWIVEL_REFERENCE

#: Relative tolerance for degenerate geometry (lengths relative to the arm's scale).
GEOMETRY_TOLERANCE = 1e-9


def _numpy_atan2(y: float, x: float) -> float:
    return float(np.arctan2(y, x))


class _MathBackend:
    """Scalar backend: Python floats.

    ``atan2`` comes from NumPy, whose result can differ from :func:`math.atan2` in the
    last bit, so that scalar and batched calls agree exactly; ``sqrt``, ``sin`` and
    ``cos`` give the same bits in both on this platform (tested).
    """

    sqrt = staticmethod(math.sqrt)
    sin = staticmethod(math.sin)
    cos = staticmethod(math.cos)
    ceil = staticmethod(math.ceil)
    atan2: Callable[[float, float], float] = staticmethod(_numpy_atan2)


class _NumpyBackend:
    """Batch backend: NumPy arrays (element-wise, the same arithmetic)."""

    sqrt = staticmethod(np.sqrt)
    ceil = staticmethod(np.ceil)
    sin = staticmethod(np.sin)
    cos = staticmethod(np.cos)
    atan2 = staticmethod(np.arctan2)


class _FastMathBackend(_MathBackend):
    """Scalar backend with :func:`math.atan2` (faster; may differ from the batch's bits)."""

    atan2 = staticmethod(math.atan2)


SCALAR = _MathBackend()
BATCH = _NumpyBackend()
#: Python floats with ``math.atan2``: for a controller's hot path that does not need
#: the batch's bits.
FAST_SCALAR = _FastMathBackend()


class SwivelFrame(NamedTuple):
    """The frame ``(n, u, v)`` of the elbow circle, in components.

    Each field is a float (single sample) or an array of shape ``(...)``.
    ``d`` is ``||W - S||`` [m] and ``u_norm`` the norm of the projected reference
    before normalisation (0 when ``n`` is parallel to the reference).
    """

    nx: Any
    ny: Any
    nz: Any
    ux: Any
    uy: Any
    uz: Any
    vx: Any
    vy: Any
    vz: Any
    d: Any
    u_norm: Any


def frame_kernel(xp, sx, sy, sz, wx, wy, wz, ax, ay, az) -> SwivelFrame:
    """Frame of the elbow circle; valid when ``d > 0`` and ``u_norm > 0``."""
    dx = wx - sx
    dy = wy - sy
    dz = wz - sz
    d = xp.sqrt(dx * dx + dy * dy + dz * dz)
    nx = dx / d
    ny = dy / d
    nz = dz / d
    an = ax * nx + ay * ny + az * nz
    ux = ax - an * nx
    uy = ay - an * ny
    uz = az - an * nz
    un = xp.sqrt(ux * ux + uy * uy + uz * uz)
    ux = ux / un
    uy = uy / un
    uz = uz / un
    vx = ny * uz - nz * uy
    vy = nz * ux - nx * uz
    vz = nx * uy - ny * ux
    return SwivelFrame(nx, ny, nz, ux, uy, uz, vx, vy, vz, d, un)


def angle_kernel(xp, f: SwivelFrame, sx, sy, sz, ex, ey, ez):
    """Swivel angle of the elbow ``E`` in the frame ``f``; returns (phi, radius)."""
    px = ex - sx
    py = ey - sy
    pz = ez - sz
    cu = px * f.ux + py * f.uy + pz * f.uz
    cv = px * f.vx + py * f.vy + pz * f.vz
    return xp.atan2(cv, cu), xp.sqrt(cu * cu + cv * cv)


def cos_alpha(d, upper_arm_length, forearm_length):
    """Law of cosines at the shoulder (the corrected eq 69)."""
    return (upper_arm_length * upper_arm_length + d * d - forearm_length * forearm_length) / (
        2.0 * upper_arm_length * d
    )


def elbow_kernel(xp, f: SwivelFrame, sx, sy, sz, l1, cos_alpha, cphi, sphi):
    """Elbow position on the circle (eqs 71-73) for a valid ``cos_alpha``."""
    sin_alpha = xp.sqrt(1.0 - cos_alpha * cos_alpha)
    r = l1 * sin_alpha
    c = l1 * cos_alpha
    ex = sx + c * f.nx + r * (cphi * f.ux + sphi * f.vx)
    ey = sy + c * f.ny + r * (cphi * f.uy + sphi * f.vy)
    ez = sz + c * f.nz + r * (cphi * f.uz + sphi * f.vz)
    return ex, ey, ez


def check_frame(f: SwivelFrame, scale: float, tolerance: float) -> None:
    """Raise for the two degenerate cases of the frame (batched or scalar)."""
    d = np.asarray(f.d)
    bad = d <= tolerance * scale
    if np.any(bad):
        idx = first_index(bad)
        raise SingularConfigurationError(
            f"the wrist is at the shoulder (||W - S|| = {float(d[idx]):.3g} m at index "
            f"{idx}): the swivel angle is undefined there.", index=idx, argument="wrist"
        )
    un = np.asarray(f.u_norm)
    bad = un <= tolerance
    if np.any(bad):
        idx = first_index(bad)
        raise SingularConfigurationError(
            "the shoulder-wrist axis is parallel to the swivel reference vector "
            f"(|a - (a.n) n| = {float(un[idx]):.3g} at index "
            f"{idx}): the swivel angle is undefined there; "
            "choose another reference vector for movements along it.", index=idx,
            argument="wrist"
        )


def unit_reference(reference: Any) -> tuple[float, float, float]:
    """The swivel reference vector, validated and normalised, as a 3-tuple.

    Raises:
        InputError: not one non-zero vector of shape (3,).
    """
    a = as_vectors(reference, "reference")
    if a.shape != (3,):
        raise InputError(f"reference must be one vector of shape (3,), got shape {a.shape}.",
                         argument="reference")
    norm = float(np.linalg.norm(a))
    if norm == 0.0:
        raise InputError("reference must be a non-zero vector, got (0, 0, 0).",
                         argument="reference")
    return (float(a[0]) / norm, float(a[1]) / norm, float(a[2]) / norm)


def swivel_frame(
    shoulder: Any, wrist: Any, reference: Any = DEFAULT_REFERENCE
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The unit vectors ``(n, u, v)`` of the elbow circle.

    Args:
        shoulder: shoulder centre ``S``, shape ``(..., 3)`` [m].
        wrist: wrist centre ``W``, shape ``(..., 3)`` [m], broadcast with ``shoulder``.
        reference: the reference vector ``a`` in the same frame, shape ``(3,)``.

    Returns:
        ``(n, u, v)``, each of shape ``(..., 3)`` (empty for an empty batch).

    Raises:
        ShapeError: ``shoulder`` and ``wrist`` do not broadcast together.
        SingularConfigurationError: the wrist at the shoulder, or ``n`` parallel to ``a``.
    """
    s = as_vectors(shoulder, "shoulder")
    w = as_vectors(wrist, "wrist")
    if s.shape != w.shape:  # one sample against a batch, or shapes that do not broadcast
        s, w = as_broadcast_vectors(shoulder=s, wrist=w)
    ax, ay, az = unit_reference(reference)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate cases raise below
        f = frame_kernel(BATCH, s[..., 0], s[..., 1], s[..., 2], w[..., 0], w[..., 1],
                          w[..., 2], ax, ay, az)
    scale = float(np.max(np.abs(w - s))) if w.size else 1.0
    check_frame(f, max(scale, 1.0), GEOMETRY_TOLERANCE)
    return (
        np.stack([f.nx, f.ny, f.nz], axis=-1),
        np.stack([f.ux, f.uy, f.uz], axis=-1),
        np.stack([f.vx, f.vy, f.vz], axis=-1),
    )


@overload
def swivel_angle(shoulder: Any, elbow: Any, wrist: Any, reference: Any = ..., *,
                 return_degenerate: Literal[False] = ...) -> np.ndarray: ...


@overload
def swivel_angle(shoulder: Any, elbow: Any, wrist: Any, reference: Any = ..., *,
                 return_degenerate: Literal[True]) -> tuple[np.ndarray, np.ndarray]: ...


@overload
def swivel_angle(shoulder: Any, elbow: Any, wrist: Any, reference: Any = ..., *,
                 return_degenerate: bool) -> np.ndarray | tuple[np.ndarray, np.ndarray]: ...


def swivel_angle(
    shoulder: Any,
    elbow: Any,
    wrist: Any,
    reference: Any = DEFAULT_REFERENCE,
    *,
    return_degenerate: bool = False,
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Swivel angle of measured shoulder, elbow and wrist centres.

    ``phi = atan2((E - S) . v, (E - S) . u)`` with the frame of section 2.3 (see the
    module docstring). Segment lengths need not be constant (measured data): only
    the direction of the elbow about the shoulder-wrist axis matters.

    Args:
        shoulder: ``S``, shape ``(..., 3)`` [m].
        elbow: ``E``, shape ``(..., 3)`` [m].
        wrist: ``W``, shape ``(..., 3)`` [m]; the three broadcast together.
        reference: the reference vector ``a`` in the same frame, shape ``(3,)``.
        return_degenerate: if true, return ``(phi, degenerate)`` where ``degenerate``
            flags samples whose elbow lies on the shoulder-wrist axis (stretched arm,
            within 1e-9 of the segment scale): their angle is undefined and is
            returned as 0.0. If false, such samples raise.

    Returns:
        The swivel angle [rad] in ``(-pi, pi]``, shape ``(...)`` (a float array of
        shape ``()`` for single points), and the flags if requested.

    Raises:
        SingularConfigurationError: wrist at the shoulder, shoulder-wrist axis
            parallel to the reference, or (unless ``return_degenerate``) a
            stretched arm.
        ShapeError, NonFiniteError: malformed input.

    Example:
        >>> import armposture
        >>> float(armposture.swivel_angle([0, 0, 0], [0.0, 0.1, -0.25], [0, 0.5, 0]))
        0.0
    """
    return_degenerate = as_flag(return_degenerate, "return_degenerate")
    s, e, w = as_broadcast_vectors(shoulder=shoulder, elbow=elbow, wrist=wrist)
    big = float(max(np.max(np.abs(s)), np.max(np.abs(e)), np.max(np.abs(w)))) if s.size else 0.0
    if big > 1e100:  # the angle is scale-invariant; products would overflow
        s, e, w = s / big, e / big, w / big
    ax, ay, az = unit_reference(reference)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate cases raise below
        f = frame_kernel(BATCH, s[..., 0], s[..., 1], s[..., 2], w[..., 0], w[..., 1],
                          w[..., 2], ax, ay, az)
    scale = max(float(np.max(np.abs(w - s))) if w.size else 1.0, 1e-3)
    check_frame(f, scale, GEOMETRY_TOLERANCE)
    with np.errstate(invalid="ignore"):
        phi, radius = angle_kernel(BATCH, f, s[..., 0], s[..., 1], s[..., 2],
                                    e[..., 0], e[..., 1], e[..., 2])
    degenerate = radius <= GEOMETRY_TOLERANCE * scale
    if np.any(degenerate):
        if not return_degenerate:
            idx = first_index(degenerate)
            raise SingularConfigurationError(
                f"the elbow lies on the shoulder-wrist axis (stretched arm) at index {idx}: "
                "the swivel angle is undefined; pass return_degenerate=True to flag such "
                "samples instead of raising.", index=idx, argument="elbow"
            )
        phi = np.where(degenerate, 0.0, phi)
    phi = np.asarray(phi, dtype=np.float64)
    if return_degenerate:
        return phi, np.asarray(degenerate)
    return phi


def elbow_circle(
    shoulder: Any,
    wrist: Any,
    upper_arm_length: float,
    forearm_length: float,
    reference: Any = DEFAULT_REFERENCE,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Centre, radius and frame of the circle the elbow can occupy.

    Args:
        shoulder: ``S``, shape ``(..., 3)`` [m].
        wrist: ``W``, shape ``(..., 3)`` [m].
        upper_arm_length: ``L1`` [m].
        forearm_length: ``L2`` [m].
        reference: ``a``, shape ``(3,)``.

    Returns:
        ``(centre, radius, n, u, v)``: centre ``(..., 3)`` [m], radius ``(...)`` [m],
        and the unit vectors, each ``(..., 3)``.

    Raises:
        UnreachableError: ``||W - S||`` outside ``[|L1 - L2|, L1 + L2]``.
        SingularConfigurationError: wrist at the shoulder or axis parallel to ``a``.
    """
    s, w, l1, l2, ref = _elbow_inputs(shoulder, wrist, upper_arm_length, forearm_length,
                                      reference)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate cases raise below
        f = frame_kernel(BATCH, s[..., 0], s[..., 1], s[..., 2], w[..., 0], w[..., 1],
                          w[..., 2], *ref)
    check_frame(f, l1 + l2, GEOMETRY_TOLERANCE)
    ca = _checked_cos_alpha(f.d, l1, l2)
    radius = l1 * np.sqrt(1.0 - ca * ca)
    n = np.stack([f.nx, f.ny, f.nz], axis=-1)
    centre = s + (l1 * ca)[..., None] * n
    return (centre, radius, n, np.stack([f.ux, f.uy, f.uz], axis=-1),
            np.stack([f.vx, f.vy, f.vz], axis=-1))


def _elbow_inputs(shoulder, wrist, upper_arm_length, forearm_length, reference):
    s, w = as_broadcast_vectors(shoulder=shoulder, wrist=wrist)
    l1 = as_float(upper_arm_length, "upper_arm_length", unit="m")
    l2 = as_float(forearm_length, "forearm_length", unit="m")
    if l1 <= 0.0 or l2 <= 0.0:
        raise InputError(
            f"segment lengths must be positive, got upper_arm_length={l1} m and "
            f"forearm_length={l2} m.",
            argument="upper_arm_length" if l1 <= 0.0 else "forearm_length"
        )
    return s, w, l1, l2, unit_reference(reference)


def _checked_cos_alpha(d, l1: float, l2: float, tolerance: float = GEOMETRY_TOLERANCE):
    """``cos(alpha)`` after checking reach.

    Values within ``tolerance`` of the shell are snapped onto it (stretched or fully
    folded arm); anything beyond raises :class:`UnreachableError`.
    """
    check_reach(d, l1, l2, tolerance=tolerance)
    ca = cos_alpha(d, l1, l2)
    return np.clip(ca, -1.0, 1.0)  # only rounding is removed here: reach was checked above


def elbow_position(
    shoulder: Any,
    wrist: Any,
    swivel: Any,
    upper_arm_length: float,
    forearm_length: float,
    reference: Any = DEFAULT_REFERENCE,
) -> np.ndarray:
    """Elbow centre for a swivel angle (eqs 67-73 with the law of cosines corrected).

    Args:
        shoulder: ``S``, shape ``(..., 3)`` [m].
        wrist: ``W``, shape ``(..., 3)`` [m].
        swivel: ``phi`` [rad], shape ``(...)``, broadcast with the points.
        upper_arm_length: ``L1`` [m].
        forearm_length: ``L2`` [m].
        reference: ``a``, shape ``(3,)``.

    Returns:
        The elbow centre, shape ``(..., 3)`` [m]. A wrist exactly at ``L1 + L2`` (within
        1e-9 relative) gives the elbow on the axis: every swivel angle maps to it.

    Raises:
        UnreachableError: the wrist outside the reachable shell.
        SingularConfigurationError: wrist at the shoulder or axis parallel to ``a``.

    Example:
        >>> import armposture
        >>> armposture.elbow_position([0, 0, 0], [0, 0.5, 0], 0.0, 0.3, 0.3).round(3)
        array([ 0.   ,  0.25 , -0.166])
    """
    s, w, l1, l2, ref = _elbow_inputs(shoulder, wrist, upper_arm_length, forearm_length,
                                      reference)
    phi = as_array(swivel, "swivel")
    try:
        shape = np.broadcast_shapes(s.shape[:-1], phi.shape)
    except ValueError:
        raise InputError(
            f"swivel shape {phi.shape} does not broadcast with the points {s.shape[:-1]}."
        ) from None
    s = np.broadcast_to(s, shape + (3,))
    w = np.broadcast_to(w, shape + (3,))
    phi = np.broadcast_to(phi, shape)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate cases raise below
        f = frame_kernel(BATCH, s[..., 0], s[..., 1], s[..., 2], w[..., 0], w[..., 1],
                          w[..., 2], *ref)
    check_frame(f, l1 + l2, GEOMETRY_TOLERANCE)
    ca = _checked_cos_alpha(f.d, l1, l2)
    ex, ey, ez = elbow_kernel(BATCH, f, s[..., 0], s[..., 1], s[..., 2], l1, ca,
                               np.cos(phi), np.sin(phi))
    return np.stack([ex, ey, ez], axis=-1)
