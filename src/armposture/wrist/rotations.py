"""Rotation vectors (Gibbs / Rodrigues vectors), rotation matrices and quaternions.

Conventions (written once here, tested in ``tests/wrist/test_rotations.py``):

* **Rotation vector** ``r = tan(theta/2) * axis`` (paper 000, eq 1; the Gibbs or
  Rodrigues vector used in the oculomotor literature, Haslwanter 1995). This is
  **not** scipy's ``Rotation.as_rotvec`` (``theta * axis``); use
  :func:`angle_axis_from_rotvec` / :func:`rotvec_from_scipy_rotvec` to convert.
  ``|r| = tan(theta/2)`` so rotations of 90 degrees have ``|r| = 1`` and a rotation
  of exactly 180 degrees has no finite rotation vector.
* **Matrices** are active (they rotate vectors, ``v' = R v``), right-handed,
  ``R`` in SO(3). A matrix of a moving frame holds its axes as columns.
* **Quaternions** are ``(w, x, y, z)``, scalar first (``quat_wxyz``), of unit norm.
  ``q`` and ``-q`` are the same rotation; functions that return quaternions return
  the one with ``w >= 0`` (rotation angle in ``[0, pi]``).
* Composition: ``matrix(r_a (*) r_b) = matrix(r_a) @ matrix(r_b)`` with the
  Rodrigues formula ``(a + b + a x b) / (1 - a.b)``.

Behaviour near 180 degrees: every conversion goes through the quaternion, which
is well conditioned everywhere (Shepperd's method picks the largest of
``w, x, y, z`` to divide by), so a rotation of ``pi - 1e-8`` rad gives a rotation
vector of norm about ``2e8`` whose direction and norm are exact to machine
precision, and converting it back gives the matrix to 1e-15. A rotation of
exactly ``pi`` (``w == 0`` in the quaternion) raises
:class:`~armposture.exceptions.SingularConfigurationError`: nothing is clipped
and no infinity or NaN is returned. Eq 1 of paper 000 (``vee(R - R^T) /
(1 + trace R)``) is the same map away from ``pi`` but loses all precision near it
(0/0); it is kept as :func:`rotvec_from_matrix_eq1` for reference and tests.

Why not only scipy: ``scipy.spatial.transform.Rotation.from_matrix`` silently
projects a non-orthonormal matrix onto SO(3) and ``from_quat`` silently
normalises a non-unit quaternion; here both raise
:class:`~armposture.exceptions.RotationError` (measured data that is not a
rotation is a bug upstream, not rounding). The tests check that both libraries
agree on valid input (scalar-first quaternions, active matrices).
"""

from __future__ import annotations

import numpy as np

from .._validation import (
    as_array,
    as_broadcast_vectors,
    as_flag,
    as_rotation_matrices,
    as_vectors,
    check_tolerance,
)
from ..exceptions import RotationError, ShapeError, SingularConfigurationError

__all__ = [
    "ORTHONORMAL_ATOL",
    "UNIT_ATOL",
    "check_matrix",
    "check_quat_wxyz",
    "quat_wxyz_from_matrix",
    "matrix_from_quat_wxyz",
    "rotvec_from_quat_wxyz",
    "quat_wxyz_from_rotvec",
    "rotvec_from_matrix",
    "rotvec_from_matrix_eq1",
    "matrix_from_rotvec",
    "angle_axis_from_rotvec",
    "rotvec_from_angle_axis",
    "rotvec_from_scipy_rotvec",
    "scipy_rotvec_from_rotvec",
    "compose_rotvec",
    "inverse_rotvec",
    "angle_vector_from_rotvec",
    "mean_quat_wxyz",
]

#: Default tolerance on ``max |R^T R - I|`` for a matrix to count as a rotation.
ORTHONORMAL_ATOL = 1e-6
#: Default tolerance on ``| |q| - 1 |`` for a quaternion to count as unit.
UNIT_ATOL = 1e-6


def check_matrix(R, name: str = "R", *, atol: float = ORTHONORMAL_ATOL) -> np.ndarray:
    """Validate rotation matrices and return them as float64.

    Args:
        R: array-like, shape ``(..., 3, 3)``.
        name: argument name used in error messages.
        atol: tolerance on ``max |R^T R - I|``.

    Returns:
        ``R`` as float64, shape ``(..., 3, 3)``.

    Raises:
        ShapeError: if the shape is not ``(..., 3, 3)``.
        NonFiniteError: if ``R`` holds NaN or inf.
        RotationError: if a matrix is not orthonormal within ``atol`` or has
            ``det < 0`` (a reflection). Nothing is re-orthonormalised silently.
    """
    return as_rotation_matrices(R, name, atol=atol)


def check_quat_wxyz(q, name: str = "quat_wxyz", *, atol: float = UNIT_ATOL) -> np.ndarray:
    """Validate unit quaternions ``(w, x, y, z)`` and return them as float64.

    Args:
        q: array-like, shape ``(..., 4)``, scalar first.
        name: argument name used in error messages.
        atol: tolerance on ``| |q| - 1 |``.

    Returns:
        ``q`` as float64, shape ``(..., 4)`` (not renormalised).

    Raises:
        ShapeError: if the last axis is not of length 4.
        NonFiniteError: if ``q`` holds NaN or inf.
        RotationError: if a quaternion is not of unit norm within ``atol``.
    """
    atol = check_tolerance(atol, "atol")
    q = as_array(q, name)
    if q.ndim == 0 or q.shape[-1] != 4:
        raise ShapeError(f"{name} must have shape (..., 4) as (w, x, y, z), got {q.shape}.")
    norm = np.linalg.norm(q, axis=-1)
    bad = np.abs(norm - 1.0) > atol
    if np.any(bad):
        raise RotationError(
            f"{name} holds {int(np.count_nonzero(bad))} quaternion(s) whose norm is not 1 "
            f"(worst norm {float(norm.flat[np.argmax(np.abs(norm - 1.0))]):.6g}, tolerance "
            f"{atol:g}); normalise them (q / |q|) if the deviation is rounding only."
        )
    return q


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Shepperd's method, vectorised; returns quaternions with ``w >= 0``."""
    batch = R.shape[:-2]
    R = R.reshape(-1, 3, 3)
    m00, m11, m22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    trace = m00 + m11 + m22
    # Four candidate pivots: 4w^2, 4x^2, 4y^2, 4z^2 (each >= 0 for a rotation).
    cand = np.stack([1 + trace, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22])
    pivot = np.argmax(cand, axis=0)
    d21 = R[..., 2, 1] - R[..., 1, 2]
    d02 = R[..., 0, 2] - R[..., 2, 0]
    d10 = R[..., 1, 0] - R[..., 0, 1]
    s01 = R[..., 0, 1] + R[..., 1, 0]
    s02 = R[..., 0, 2] + R[..., 2, 0]
    s12 = R[..., 1, 2] + R[..., 2, 1]
    big = np.sqrt(np.maximum(np.take_along_axis(cand, pivot[None], axis=0)[0], 0.0))
    # Unnormalised quaternion times (2 * big) for each pivot choice.
    q = np.empty((R.shape[0], 4))
    rows = [
        (cand[0], d21, d02, d10),
        (d21, cand[1], s01, s02),
        (d02, s01, cand[2], s12),
        (d10, s02, s12, cand[3]),
    ]
    for k in range(4):
        sel = pivot == k
        if np.any(sel):
            for j in range(4):
                q[sel, j] = rows[k][j][sel]
    q /= 2.0 * big[..., None]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0, -q, q).reshape(batch + (4,))


def quat_wxyz_from_matrix(R, *, atol: float = ORTHONORMAL_ATOL) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` of rotation matrices (Shepperd's method).

    Args:
        R: rotation matrices, shape ``(..., 3, 3)``.
        atol: orthonormality tolerance (see :func:`check_matrix`).

    Returns:
        Quaternions, shape ``(..., 4)``, with ``w >= 0``.

    Example:
        >>> import numpy as np
        >>> quat_wxyz_from_matrix(np.eye(3))
        array([1., 0., 0., 0.])
    """
    return _quat_from_matrix(check_matrix(R, atol=atol))


def _matrix_from_quat(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def matrix_from_quat_wxyz(quat_wxyz, *, atol: float = UNIT_ATOL) -> np.ndarray:
    """Rotation matrices of unit quaternions ``(w, x, y, z)``.

    Args:
        quat_wxyz: shape ``(..., 4)``, scalar first, unit norm within ``atol``.
        atol: unit-norm tolerance (see :func:`check_quat_wxyz`).

    Returns:
        Rotation matrices, shape ``(..., 3, 3)``.
    """
    q = check_quat_wxyz(quat_wxyz, atol=atol)
    return _matrix_from_quat(q / np.linalg.norm(q, axis=-1, keepdims=True))


def _rotvec_from_quat(q: np.ndarray, name: str) -> np.ndarray:
    w = np.abs(q[..., 0])
    sign = np.where(q[..., 0] < 0, -1.0, 1.0)
    if np.any(w == 0.0):
        idx = tuple(int(i) for i in np.argwhere(w == 0.0)[0])
        raise SingularConfigurationError(
            f"{name} holds {int(np.count_nonzero(w == 0.0))} rotation(s) of exactly 180 degrees "
            f"(w = 0), the first at index {idx}: the rotation vector tan(theta/2)*axis is "
            "infinite there. Re-express the orientations relative to a primary position "
            "closer to the data (armposture.wrist.matrix_relative_to_primary)."
        )
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        r = q[..., 1:] * (sign / w)[..., None]
    over = ~np.all(np.isfinite(r), axis=-1)
    if np.any(over):
        idx = tuple(int(i) for i in np.argwhere(over)[0])
        w_bad = float(np.asarray(w)[idx])
        raise SingularConfigurationError(
            f"{name} holds {int(np.count_nonzero(over))} rotation(s) so close to 180 degrees "
            f"(|w| = {w_bad:.3g}) that the rotation vector tan(theta/2)*axis overflows, the "
            f"first at index {idx}. Re-express the orientations relative to a primary position "
            "closer to the data (armposture.wrist.matrix_relative_to_primary)."
        )
    return r


def rotvec_from_quat_wxyz(quat_wxyz, *, atol: float = UNIT_ATOL) -> np.ndarray:
    """Rotation vector ``r = tan(theta/2) * axis`` of unit quaternions ``(w, x, y, z)``.

    ``r = (x, y, z) / w``; ``q`` and ``-q`` give the same ``r``.

    Args:
        quat_wxyz: shape ``(..., 4)``, scalar first.
        atol: unit-norm tolerance (see :func:`check_quat_wxyz`).

    Returns:
        Rotation vectors, shape ``(..., 3)`` (dimensionless, ``|r| = tan(theta/2)``).

    Raises:
        RotationError: for a non-unit quaternion.
        SingularConfigurationError: for a rotation of exactly 180 degrees (``w = 0``).

    Example:
        >>> import numpy as np
        >>> np.round(rotvec_from_quat_wxyz([2**-0.5, 2**-0.5, 0.0, 0.0]), 12)
        array([1., 0., 0.])
    """
    q = check_quat_wxyz(quat_wxyz, atol=atol)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return _rotvec_from_quat(q, "quat_wxyz")


def _quat_from_rotvec(r: np.ndarray) -> np.ndarray:
    # |r| without overflow for huge r (1e200): scale by the largest component
    big = np.max(np.abs(r), axis=-1, keepdims=True)
    safe = np.where(big > 0, big, 1.0)
    norm = (safe * np.sqrt(np.sum((r / safe) ** 2, axis=-1, keepdims=True)))[..., 0]
    w = 1.0 / np.hypot(1.0, norm)
    return np.concatenate([w[..., None], r * w[..., None]], axis=-1)


def quat_wxyz_from_rotvec(rotvec) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` of rotation vectors ``tan(theta/2) * axis``.

    ``w = 1 / sqrt(1 + |r|^2)``, ``(x, y, z) = w r``; exact for any finite ``r``
    (rotations up to, but excluding, 180 degrees).

    Args:
        rotvec: shape ``(..., 3)``.

    Returns:
        Quaternions, shape ``(..., 4)``, with ``w > 0``.
    """
    r = as_array(rotvec, "rotvec")
    if r.ndim == 0 or r.shape[-1] != 3:
        raise ShapeError(f"rotvec must have shape (..., 3), got {r.shape}.")
    return _quat_from_rotvec(r)


def rotvec_from_matrix(R, *, atol: float = ORTHONORMAL_ATOL) -> np.ndarray:
    """Rotation vector ``r = tan(theta/2) * axis`` of rotation matrices (paper 000, eq 1).

    Computed through the quaternion (Shepperd's method), which equals eq 1 away
    from 180 degrees and stays exact near it (see the module docstring).

    Args:
        R: rotation matrices, shape ``(..., 3, 3)``.
        atol: orthonormality tolerance (see :func:`check_matrix`).

    Returns:
        Rotation vectors, shape ``(..., 3)``.

    Raises:
        RotationError: if a matrix is not orthonormal or is a reflection.
        SingularConfigurationError: for a rotation of exactly 180 degrees.

    Example:
        >>> import numpy as np
        >>> Rz90 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        >>> np.round(rotvec_from_matrix(Rz90), 12)
        array([0., 0., 1.])
    """
    q = _quat_from_matrix(check_matrix(R, atol=atol))
    return _rotvec_from_quat(q, "R")


def rotvec_from_matrix_eq1(R) -> np.ndarray:
    """Eq 1 of paper 000 as printed: ``vee(R - R^T) / (1 + trace R)``.

    Reference implementation only: it loses precision near 180 degrees (0/0);
    use :func:`rotvec_from_matrix`.

    Args:
        R: rotation matrices, shape ``(..., 3, 3)`` (validated).

    Returns:
        Rotation vectors, shape ``(..., 3)``.
    """
    R = check_matrix(R)
    num = np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )
    return num / (1.0 + np.trace(R, axis1=-2, axis2=-1))[..., None]


def matrix_from_rotvec(rotvec) -> np.ndarray:
    """Rotation matrices of rotation vectors ``tan(theta/2) * axis``.

    Equals ``I + 2 ([r]x + [r]x^2) / (1 + |r|^2)``; computed through the unit
    quaternion so that huge ``|r|`` (near 180 degrees) stays exact.

    Args:
        rotvec: shape ``(..., 3)``.

    Returns:
        Rotation matrices, shape ``(..., 3, 3)``.
    """
    return _matrix_from_quat(quat_wxyz_from_rotvec(rotvec))


def angle_axis_from_rotvec(rotvec) -> tuple[np.ndarray, np.ndarray]:
    """Angle ``theta = 2 atan(|r|)`` in ``[0, pi)`` [rad] and unit axis of rotation vectors.

    Args:
        rotvec: shape ``(..., 3)``.

    Returns:
        ``(theta, axis)``: shapes ``(...)`` and ``(..., 3)``; the axis of the
        identity is returned as ``(1, 0, 0)`` (any axis is valid there).
    """
    r = as_array(rotvec, "rotvec")
    if r.ndim == 0 or r.shape[-1] != 3:
        raise ShapeError(f"rotvec must have shape (..., 3), got {r.shape}.")
    norm = np.linalg.norm(r, axis=-1)
    safe = np.where(norm > 0, norm, 1.0)
    axis = np.where((norm > 0)[..., None], r / safe[..., None], np.array([1.0, 0.0, 0.0]))
    return 2.0 * np.arctan(norm), axis


def rotvec_from_angle_axis(angle, axis) -> np.ndarray:
    """Rotation vector ``tan(angle/2) * axis`` (axis normalised here).

    Args:
        angle: rotation angle [rad], shape ``(...)``, with ``|angle| < pi``.
        axis: rotation axis, shape ``(..., 3)``, non-zero.

    Returns:
        Rotation vectors, shape broadcast of ``(..., 3)``.

    Raises:
        SingularConfigurationError: if ``|angle| >= pi`` would make ``r`` infinite
            or wrap (give an angle in ``(-pi, pi)``).
        ShapeError: if an axis is zero.
    """
    angle = as_array(angle, "angle")
    axis = as_array(axis, "axis")
    if np.any(np.abs(angle) >= np.pi):
        raise SingularConfigurationError(
            "angle must lie in (-pi, pi): tan(angle/2) is infinite at pi and the rotation "
            f"vector is defined for the equivalent angle in (-pi, pi); got max |angle| = "
            f"{float(np.max(np.abs(angle))):.6g} rad."
        )
    norm = np.linalg.norm(axis, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise ShapeError("axis must be non-zero.")
    return np.tan(np.asarray(angle)[..., None] / 2.0) * axis / norm


def rotvec_from_scipy_rotvec(scipy_rotvec) -> np.ndarray:
    """Convert scipy's rotation vector ``theta * axis`` to ``tan(theta/2) * axis``.

    Args:
        scipy_rotvec: shape ``(..., 3)``, norm ``theta`` [rad] in ``[0, pi)``.

    Returns:
        Rotation vectors ``tan(theta/2) * axis``, shape ``(..., 3)``.
    """
    v = as_vectors(scipy_rotvec, "scipy_rotvec")
    theta = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(theta >= np.pi):
        raise SingularConfigurationError("scipy_rotvec of norm >= pi has no finite tan(theta/2).")
    # tan(theta/2)/theta -> 1/2 as theta -> 0.
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(theta > 1e-8, np.tan(theta / 2.0) / theta, 0.5 + theta**2 / 24.0)
    return v * scale


def scipy_rotvec_from_rotvec(rotvec) -> np.ndarray:
    """Convert ``tan(theta/2) * axis`` to scipy's rotation vector ``theta * axis`` [rad].

    Args:
        rotvec: shape ``(..., 3)``.

    Returns:
        ``theta * axis`` [rad], shape ``(..., 3)``.
    """
    theta, axis = angle_axis_from_rotvec(rotvec)
    return theta[..., None] * axis


def angle_vector_from_rotvec(rotvec, *, degrees: bool = False) -> np.ndarray:
    """Vectors of length ``theta`` along the rotation axis (paper 000, footnote 1).

    Paper 000 plots (and fits, Figs 5-6) vectors of length ``theta`` instead of
    ``tan(theta/2)``, so that the amount of rotation can be read off directly.

    Args:
        rotvec: rotation vectors ``tan(theta/2) * axis``, shape ``(..., 3)``.
        degrees: if true, the length is ``theta`` in degrees.

    Returns:
        ``theta * axis``, shape ``(..., 3)``, in rad (or deg).
    """
    degrees = as_flag(degrees, "degrees")
    v = scipy_rotvec_from_rotvec(rotvec)
    return np.degrees(v) if degrees else v


def compose_rotvec(rotvec_a, rotvec_b) -> np.ndarray:
    """Rotation vector of ``matrix(a) @ matrix(b)``: ``(a + b + a x b) / (1 - a.b)``.

    Args:
        rotvec_a: shape ``(..., 3)`` (applied second, as the left factor).
        rotvec_b: shape ``(..., 3)`` (applied first, as the right factor).

    Returns:
        Rotation vectors, shape ``(..., 3)``.

    Raises:
        SingularConfigurationError: where the composition is a 180-degree rotation.
    """
    a, b = as_broadcast_vectors(rotvec_a=rotvec_a, rotvec_b=rotvec_b)
    qa, qb = _quat_from_rotvec(a), _quat_from_rotvec(b)
    return _rotvec_from_quat(_quat_multiply(qa, qb), "composition")


def inverse_rotvec(rotvec) -> np.ndarray:
    """Rotation vector of the inverse rotation (``-r``).

    Args:
        rotvec: shape ``(..., 3)``.

    Returns:
        ``-r``, shape ``(..., 3)``.
    """
    return -as_vectors(rotvec, "rotvec")


def _quat_multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    pw, pv = p[..., :1], p[..., 1:]
    qw, qv = q[..., :1], q[..., 1:]
    w = pw * qw - np.sum(pv * qv, axis=-1, keepdims=True)
    v = pw * qv + qw * pv + np.cross(pv, qv)
    return np.concatenate([w, v], axis=-1)


def mean_quat_wxyz(quat_wxyz, *, atol: float = UNIT_ATOL) -> np.ndarray:
    """Chordal L2 mean of unit quaternions (Markley et al. 2007), sign-invariant.

    The mean is the eigenvector of the largest eigenvalue of ``sum q q^T``, so
    ``q`` and ``-q`` count alike.

    Args:
        quat_wxyz: shape ``(n, 4)`` with ``n >= 1``.
        atol: unit-norm tolerance.

    Returns:
        The mean quaternion, shape ``(4,)``, with ``w >= 0``.
    """
    q = check_quat_wxyz(quat_wxyz, atol=atol)
    if q.ndim != 2 or q.shape[0] < 1:
        raise ShapeError(f"quat_wxyz must have shape (n, 4) with n >= 1, got {q.shape}.")
    _, vecs = np.linalg.eigh(q.T @ q)
    m = vecs[:, -1]
    return -m if m[0] < 0 else m
