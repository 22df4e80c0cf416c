"""The one manipulability of armposture: the SVD of a frame's position Jacobian.

The manipulability ellipsoid of a point (the wrist centre) is the image of the
unit ball of joint rates by its position Jacobian ``J`` (``3 x n``): semi-axes
``sigma_i U[:, i]`` from ``J = U diag(sigma) V^T``. Used by Criterion I (its major
axis ``u1``) and by the viewer (the drawn ellipsoid).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_array, as_int, as_vectors
from ..exceptions import InputError, ShapeError

__all__ = ["frame_jacobian_and_position", "frame_position_jacobian", "manipulability"]


def frame_position_jacobian(model: Any, data: Any, q: Any, frame_id: int) -> np.ndarray:
    """Position Jacobian of a frame, base-frame axes (``LOCAL_WORLD_ALIGNED``).

    Args:
        model: a ``pinocchio.Model``.
        data: its ``pinocchio.Data`` (updated in place).
        q: joint angles, shape ``(nq,)`` [rad].
        frame_id: the frame's id in ``model``.

    Returns:
        ``J``, shape ``(3, nv)`` [m/rad].

    Raises:
        InputError: ``model`` is not a ``pinocchio.Model``, ``data`` not a
            ``pinocchio.Data``, or ``frame_id`` not the id of one of its frames.
        ShapeError, NonFiniteError: ``q`` is not ``nq`` finite angles.
    """
    q, frame_id = _check_frame_call(model, data, q, frame_id)
    return position_jacobian_kernel(model, data, q, frame_id)


def _check_frame_call(model: Any, data: Any, q: Any, frame_id: Any) -> tuple[np.ndarray, int]:
    import pinocchio as pin

    for value, name, cls in ((model, "model", pin.Model), (data, "data", pin.Data)):
        if not isinstance(value, cls):
            what = "None" if value is None else type(value).__name__
            raise InputError(f"{name} must be a pinocchio.{cls.__name__} (for an Arm: "
                             f"arm.{name}), got {what}.", argument=name)
    qa = as_vectors(q, "q", model.nq)
    if qa.shape != (model.nq,):
        raise ShapeError(f"q must be one configuration of shape ({model.nq},), got shape "
                         f"{qa.shape}.", argument="q")
    fid = as_int(frame_id, "frame_id", low=0, high=model.nframes - 1)
    return qa, fid


def position_jacobian_kernel(model: Any, data: Any, q: np.ndarray, frame_id: int) -> np.ndarray:
    """:func:`frame_position_jacobian` without checks (the criteria's per-sample loops).

    Args:
        model: a ``pinocchio.Model``.
        data: its ``pinocchio.Data`` (updated in place).
        q: joint angles, a float64 array of shape ``(nq,)`` [rad].
        frame_id: a valid frame id of ``model``.

    Returns:
        ``J``, shape ``(3, nv)`` [m/rad].
    """
    import pinocchio as pin

    return pin.computeFrameJacobian(model, data, q, frame_id,
                                    pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:3]


def frame_jacobian_and_position(model: Any, data: Any, q: Any,
                                frame_id: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`frame_position_jacobian` and the frame's position, from one kinematics pass.

    Returns:
        ``(J, position)``: ``J`` shape ``(3, nv)`` [m/rad] and the frame's position
        ``(3,)`` [m], base frame.

    Raises:
        InputError, ShapeError, NonFiniteError: as :func:`frame_position_jacobian`.
    """
    import pinocchio as pin

    q, frame_id = _check_frame_call(model, data, q, frame_id)
    jac = position_jacobian_kernel(model, data, q, frame_id)
    pin.updateFramePlacement(model, data, frame_id)
    return jac, data.oMf[frame_id].translation.copy()


def manipulability(jacobian: Any) -> tuple[np.ndarray, np.ndarray]:
    """Axes and semi-axes of the manipulability ellipsoid of position Jacobians.

    Args:
        jacobian: shape ``(..., 3, n)`` [m/rad].

    Returns:
        ``(U, sigma)``: ``U`` shape ``(..., 3, 3)``, the unit axes as columns (the
        major axis ``u1 = U[..., :, 0]``), right-handed (``det U = +1``: the sign of
        the last column is chosen; the others are LAPACK's); ``sigma`` shape
        ``(..., 3)`` [m/rad] in decreasing order.

    Raises:
        InputError, ShapeError, NonFiniteError: ``jacobian`` is not an array of finite
            numbers of shape ``(..., 3, n)``.
    """
    jac = as_array(jacobian, "jacobian")
    if jac.ndim < 2 or jac.shape[-2] != 3 or jac.shape[-1] < 1:
        raise ShapeError(f"jacobian must have shape (..., 3, n) (a position Jacobian, for "
                         f"example frame_position_jacobian(...)), got shape {jac.shape}.",
                         argument="jacobian")
    u_axes, sigma, _ = np.linalg.svd(jac)
    flip = np.linalg.det(u_axes) < 0
    if np.any(flip):
        u_axes = u_axes.copy()
        u_axes[..., :, 2] = np.where(flip[..., None], -u_axes[..., :, 2], u_axes[..., :, 2])
    return u_axes, sigma
