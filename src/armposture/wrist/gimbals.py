"""Elementary rotations, the Fick and Helmholtz gimbals and the wrist-robot mechanism.

Axes (paper 000, section III-A, the frame of the primary position): **x forward
along the forearm** (the pointing direction, and the pronation/supination axis of
the robot), **y horizontal to the left**, **z vertical, up** (along the robot's
handle). Angles are in radians, positive by the right-hand rule about the axis.

* ``rot_x``, ``rot_y``, ``rot_z``: eqs 2-4, active rotations.
* Fick gimbal (eq 5): ``R = Rz(theta_v) @ Ry(theta_h)``, the outer axis is the
  vertical z; its rotation vectors satisfy ``r_x = -r_y r_z`` (eq 7), that is
  ``C5 = -1/2`` in eq 9.
* Helmholtz gimbal (eq 6): ``R = Ry(theta_h) @ Rz(theta_v)``, the outer axis is
  the horizontal y; ``r_x = +r_y r_z`` (eq 7), ``C5 = +1/2``.
* Wrist robot (eq 10): ``R = Rx(q_PS) @ Ry(q_AA) @ Rz(q_FE)``; with the PS axis
  blocked (``q_PS = 0``) it is the Helmholtz gimbal (section V of paper 000).

The signs of eq 7 were checked against the geometry (quaternion products; tests
``test_gimbals.py``): the paper's printed signs are consistent with its axis
convention.
"""

from __future__ import annotations

import numpy as np

from .._validation import as_array, as_broadcast_arrays, check_tolerance
from ..exceptions import SingularConfigurationError
from .rotations import check_matrix

__all__ = [
    "rot_x",
    "rot_y",
    "rot_z",
    "fick_matrix",
    "helmholtz_matrix",
    "fick_angles_from_matrix",
    "helmholtz_angles_from_matrix",
    "robot_matrix",
    "robot_angles_from_matrix",
    "fick_rotvec",
    "helmholtz_rotvec",
]


def _elementary(theta, i: int, j: int, name: str = "theta") -> np.ndarray:
    t = as_array(theta, name)
    c, s = np.cos(t), np.sin(t)
    R = np.zeros(t.shape + (3, 3))
    k = 3 - i - j
    R[..., k, k] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., j, i] = s
    R[..., i, j] = -s
    return R


def rot_x(theta) -> np.ndarray:
    """Rotation about x by ``theta`` [rad] (eq 2), shape ``(...) -> (..., 3, 3)``."""
    return _elementary(theta, 1, 2)


def rot_y(theta) -> np.ndarray:
    """Rotation about y by ``theta`` [rad] (eq 3), shape ``(...) -> (..., 3, 3)``."""
    return _elementary(theta, 2, 0)


def rot_z(theta) -> np.ndarray:
    """Rotation about z by ``theta`` [rad] (eq 4), shape ``(...) -> (..., 3, 3)``."""
    return _elementary(theta, 0, 1)


def fick_matrix(theta_v, theta_h) -> np.ndarray:
    """Fick gimbal (eq 5): ``Rz(theta_v) @ Ry(theta_h)``.

    Args:
        theta_v: rotation about the vertical z axis [rad], shape ``(...)``.
        theta_h: rotation about the (rotated) horizontal y axis [rad], shape ``(...)``.

    Returns:
        Rotation matrices, shape ``(..., 3, 3)``.

    Raises:
        ShapeError: the angle arrays do not broadcast together.
    """
    rz, ry = _gimbal_factors(theta_v, theta_h)
    return rz @ ry


def helmholtz_matrix(theta_v, theta_h) -> np.ndarray:
    """Helmholtz gimbal (eq 6): ``Ry(theta_h) @ Rz(theta_v)``, the Fick factors swapped.

    Arguments, shapes and errors as :func:`fick_matrix`, except that here ``theta_h``
    turns about the fixed horizontal y axis and ``theta_v`` about the rotated vertical
    z axis.
    """
    rz, ry = _gimbal_factors(theta_v, theta_h)
    return ry @ rz


def _gimbal_factors(theta_v, theta_h) -> tuple[np.ndarray, np.ndarray]:
    """``Rz(theta_v)`` and ``Ry(theta_h)``, shapes ``(..., 3, 3)``, the angles checked."""
    theta_v, theta_h = as_broadcast_arrays(theta_v=theta_v, theta_h=theta_h)
    return _elementary(theta_v, 0, 1, "theta_v"), _elementary(theta_h, 2, 0, "theta_h")


def fick_rotvec(theta_v, theta_h) -> np.ndarray:
    """Closed-form rotation vector of the Fick gimbal: ``(-t_v t_h, t_h, t_v)``.

    With ``t = tan(theta/2)``; hence ``r_x = -r_y r_z`` (eq 7).

    Args:
        theta_v: [rad], shape ``(...)``.
        theta_h: [rad], shape ``(...)``.

    Returns:
        Rotation vectors, shape ``(..., 3)``.

    Raises:
        ShapeError: the angle arrays do not broadcast together.
    """
    theta_v, theta_h = as_broadcast_arrays(theta_v=theta_v, theta_h=theta_h)
    tv, th = np.broadcast_arrays(np.tan(theta_v / 2.0), np.tan(theta_h / 2.0))
    return np.stack([-tv * th, th, tv], axis=-1)


def helmholtz_rotvec(theta_v, theta_h) -> np.ndarray:
    """Closed-form rotation vector of the Helmholtz gimbal: ``(+t_v t_h, t_h, t_v)``.

    Args:
        theta_v: [rad], shape ``(...)``.
        theta_h: [rad], shape ``(...)``.

    Returns:
        Rotation vectors, shape ``(..., 3)``; ``r_x = +r_y r_z`` (eq 7).

    Raises:
        ShapeError: the angle arrays do not broadcast together.
    """
    theta_v, theta_h = as_broadcast_arrays(theta_v=theta_v, theta_h=theta_h)
    tv, th = np.broadcast_arrays(np.tan(theta_v / 2.0), np.tan(theta_h / 2.0))
    return np.stack([tv * th, th, tv], axis=-1)


def fick_angles_from_matrix(R) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fick angles of any rotation ``R = Rz(v) Ry(h) Rx(torsion)``.

    Args:
        R: rotation matrices, shape ``(..., 3, 3)``.

    Returns:
        ``(theta_v, theta_h, torsion)`` [rad], each shape ``(...)``; torsion is
        zero for orientations a Fick gimbal can reach.
    """
    R = check_matrix(R)
    theta_h = np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0))
    theta_v = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    torsion = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    return theta_v, theta_h, torsion


def helmholtz_angles_from_matrix(R) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Helmholtz angles of any rotation ``R = Ry(h) Rz(v) Rx(torsion)``.

    Args:
        R: rotation matrices, shape ``(..., 3, 3)``.

    Returns:
        ``(theta_v, theta_h, torsion)`` [rad], each shape ``(...)``.
    """
    R = check_matrix(R)
    theta_v = np.arcsin(np.clip(R[..., 1, 0], -1.0, 1.0))
    theta_h = np.arctan2(-R[..., 2, 0], R[..., 0, 0])
    torsion = np.arctan2(-R[..., 1, 2], R[..., 1, 1])
    return theta_v, theta_h, torsion


def robot_matrix(q_ps, q_aa, q_fe) -> np.ndarray:
    """Orientation of the wrist robot's handle (paper 000 eq 10).

    ``R_w = Rx(q_PS) @ Ry(q_AA) @ Rz(q_FE)``: pronation/supination about the
    forearm axis x, abduction/adduction about y, flexion/extension about the
    handle axis z, each positive by the right-hand rule, all zero at the primary
    position.

    Args:
        q_ps: [rad], shape ``(...)``.
        q_aa: [rad], shape ``(...)``.
        q_fe: [rad], shape ``(...)``.

    Returns:
        Rotation matrices, shape ``(..., 3, 3)``.

    Raises:
        ShapeError: the angle arrays do not broadcast together.
    """
    q_ps, q_aa, q_fe = as_broadcast_arrays(q_ps=q_ps, q_aa=q_aa, q_fe=q_fe)
    return (
        _elementary(q_ps, 1, 2, "q_ps")
        @ _elementary(q_aa, 2, 0, "q_aa")
        @ _elementary(q_fe, 0, 1, "q_fe")
    )


def robot_angles_from_matrix(R, *, singular_atol: float = 1e-9):
    """Joint angles ``(q_PS, q_AA, q_FE)`` of the wrist robot for orientations ``R``.

    Inverse of :func:`robot_matrix` on the branch ``|q_AA| < pi/2``.

    Args:
        R: rotation matrices, shape ``(..., 3, 3)``.
        singular_atol: ``cos(q_AA)`` below this raises (gimbal lock).

    Returns:
        ``(q_ps, q_aa, q_fe)`` [rad], each shape ``(...)``.

    Raises:
        SingularConfigurationError: at ``q_AA = +-pi/2``, where PS and FE align.
    """
    singular_atol = check_tolerance(singular_atol, "singular_atol")
    R = check_matrix(R)
    cos_aa = np.hypot(R[..., 1, 2], R[..., 2, 2])
    if np.any(cos_aa < singular_atol):
        raise SingularConfigurationError(
            "wrist-robot gimbal lock: q_AA = +-90 degrees makes the PS and FE axes parallel; "
            "their angles are not separately defined."
        )
    q_ps = np.arctan2(-R[..., 1, 2], R[..., 2, 2])
    q_aa = np.arctan2(R[..., 0, 2], cos_aa)
    q_fe = np.arctan2(-R[..., 0, 1], R[..., 0, 0])
    return q_ps, q_aa, q_fe
