"""Pointing vector (eq 8), the reset to the primary position, and rotations by pointing.

Frame: the fixed frame of the primary position, x forward along the forearm, y
left, z up (see :mod:`armposture.wrist.gimbals`). After the reset the moving
frame coincides with the fixed one at the primary position and the pointing
vector is the moving x-axis, ``n = R e_x`` (eq 8). The cursor of the video game
is the projection of ``n`` on the screen plane y0-z0: ``(n_y, n_z)``.

Every orientation that points along ``n`` is ``R_L(n) @ Rx(psi)``: the Listing
rotation ``R_L(n)`` (the smallest rotation taking ``e_x`` to ``n``, whose
rotation vector ``(e_x x n) / (1 + e_x . n)`` has ``r_x = 0``) followed by a
torsion ``psi`` about the pointing axis. In rotation vectors, with
``a = r_L(n) = (0, a_y, a_z)`` and ``t = tan(psi/2)``::

    r(t) = (t, a_y + t a_z, a_z - t a_y)

(:func:`rotvec_with_torsion`). This one-parameter family is the redundancy that
Donders' law removes.
"""

from __future__ import annotations

import numpy as np

from .._validation import as_array, as_float, as_vectors
from ..exceptions import InputError, SingularConfigurationError
from .rotations import (
    check_matrix,
    check_quat_wxyz,
    matrix_from_quat_wxyz,
    mean_quat_wxyz,
    quat_wxyz_from_matrix,
)

__all__ = [
    "pointing_vector",
    "cursor_from_pointing",
    "listing_rotvec",
    "rotvec_with_torsion",
    "torsion_from_rotvec",
    "matrix_relative_to_primary",
    "primary_from_samples",
]


def pointing_vector(R) -> np.ndarray:
    """Pointing vector ``n = R e_x`` (eq 8), the first column of ``R``.

    Args:
        R: orientations relative to the primary position, shape ``(..., 3, 3)``.

    Returns:
        Unit vectors, shape ``(..., 3)``.
    """
    return check_matrix(R)[..., :, 0].copy()


def cursor_from_pointing(n) -> np.ndarray:
    """Cursor position on the screen plane y0-z0: ``(n_y, n_z)``.

    Args:
        n: pointing vectors, shape ``(..., 3)``.

    Returns:
        Cursor coordinates (left, up), shape ``(..., 2)``, in units of the
        pointing-vector length (``sin`` of the pointing angle).
    """
    n = as_vectors(n, "n")
    return n[..., 1:].copy()


def listing_rotvec(n, *, min_cos: float = -1.0 + 1e-12) -> np.ndarray:
    """Rotation vector of the smallest rotation taking ``e_x`` to ``n`` (``r_x = 0``).

    ``r = (e_x x n) / (1 + e_x . n) = (0, -n_z, n_y) / (1 + n_x)``.

    Args:
        n: unit pointing vectors, shape ``(..., 3)`` (normalised here).
        min_cos: pointing vectors with ``n_x`` below this (pointing backwards)
            raise.

    Returns:
        Rotation vectors, shape ``(..., 3)``.

    Raises:
        SingularConfigurationError: for ``n = -e_x`` (pointing backwards), where
            the smallest rotation is not unique.
    """
    n = as_vectors(n, "n")
    min_cos = as_float(min_cos, "min_cos", low=-1.0, high=1.0)
    norm = np.linalg.norm(n, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise InputError("n must be non-zero pointing vectors.")
    n = n / norm
    if np.any(n[..., 0] <= min_cos):
        raise SingularConfigurationError(
            "pointing vector n = -e_x (backwards): the Listing rotation is not unique there."
        )
    d = 1.0 + n[..., 0]
    return np.stack([np.zeros_like(d), -n[..., 2] / d, n[..., 1] / d], axis=-1)


def rotvec_with_torsion(n, torsion_tan) -> np.ndarray:
    """Rotation vector of ``R_L(n) @ Rx(psi)`` with ``torsion_tan = tan(psi/2)``.

    Args:
        n: pointing vectors, shape ``(..., 3)``.
        torsion_tan: ``tan(psi/2)`` of the torsion about the pointing axis,
            shape ``(...)``.

    Returns:
        Rotation vectors ``(t, a_y + t a_z, a_z - t a_y)``, shape ``(..., 3)``.
    """
    a = listing_rotvec(n)
    t = as_array(torsion_tan, "torsion_tan")
    return np.stack([t + 0 * a[..., 1], a[..., 1] + t * a[..., 2], a[..., 2] - t * a[..., 1]], -1)


def torsion_from_rotvec(rotvec) -> np.ndarray:
    """Inverse of :func:`rotvec_with_torsion`: ``tan(psi/2)`` of the torsion about ``n``.

    The torsion of ``R = R_L(n) Rx(psi)`` is the x-component of the rotation
    vector of ``R_L(n)^T R``; equivalently ``t = r_x`` of the composition with the
    Listing rotation removed. For the family above, ``t`` is simply ``r_x``.

    Args:
        rotvec: rotation vectors, shape ``(..., 3)``.

    Returns:
        ``tan(psi/2)``, shape ``(...)``.
    """
    r = as_vectors(rotvec, "rotvec")
    return r[..., 0].copy()


def matrix_relative_to_primary(R, R_primary) -> np.ndarray:
    """The reset procedure of paper 000: orientations relative to the primary position.

    For a sensor whose output ``R`` is the orientation of its frame in some
    fixed (earth) frame, the reset defines the fixed frame as the sensor frame at
    the primary position and returns ``R_primary^T @ R``: the coordinates of the
    moving axes in the primary frame (identity at the primary position).

    Args:
        R: orientations, shape ``(..., 3, 3)``.
        R_primary: orientation at the primary position, shape ``(3, 3)`` or
            broadcastable to ``R``.

    Returns:
        Relative orientations, shape ``(..., 3, 3)``.
    """
    R = check_matrix(R, "R")
    R0 = check_matrix(R_primary, "R_primary")
    return np.swapaxes(R0, -1, -2) @ R


def primary_from_samples(R=None, *, quat_wxyz=None) -> np.ndarray:
    """A primary position estimated as the mean orientation of samples.

    The chordal L2 mean (:func:`~armposture.wrist.rotations.mean_quat_wxyz`):
    the orientation about which the excursions are balanced, the counterpart of
    the paper's instruction "a posture allowing equal positive and negative
    excursions".

    Args:
        R: orientations, shape ``(n, 3, 3)`` (give this or ``quat_wxyz``).
        quat_wxyz: orientations as quaternions, shape ``(n, 4)``.

    Returns:
        The mean orientation as a matrix, shape ``(3, 3)``.
    """
    if (R is None) == (quat_wxyz is None):
        raise InputError("give exactly one of R or quat_wxyz.")
    q = quat_wxyz_from_matrix(R) if R is not None else check_quat_wxyz(quat_wxyz)
    return matrix_from_quat_wxyz(mean_quat_wxyz(q.reshape(-1, 4)))
