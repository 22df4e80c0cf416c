"""EXO-UL7 kinematic parameters: the base rotation (Table 1) and modified DH (Table 2).

Paper 004 (Li, Kim, Milutinovic, Rosen), section 2.1.1.

Base rotation
    ``T_base = Rx(theta_X) Ry(theta_Y) Rz(theta_Z)`` with Table 1's angles, left arm
    (132.5, 45, 90) deg, right arm (132.5, -45, 90) deg. ``T_base`` maps DH frame 0
    to the armposture base frame (origin at the shoulder centre, x to the subject's
    right, y forward, z up). **Departure from the printed eq 2**: it reads
    ``Rotx Rotz Rotz`` and its 4x4 factors carry stray 1s in the translation column;
    the printed numbers of eqs 3 and 4 are those of ``Rx Ry Rz`` with zero
    translation (tested to the printed 4 decimals in ``tests/model``).

Denavit-Hartenberg convention
    Modified DH (Craig, ref [8] of paper 004):
    ``T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + offset_i) Tz(d_i)``;
    the table's alpha column is alpha_{i-1}, every a is 0. Joint i turns about the
    z axis of DH frame i. The offsets and alphas are those of Table 2.

    **Departure from the printed Table 2**: the table puts L1 in row 4 and L2 in
    row 6. They sit one row off: with ``d3 = L1, d5 = L2`` (left) and
    ``d3 = -L1, d5 = -L2`` (right) the model has the structure the text describes
    and the equations it prints:

    * the elbow (origin of DH frame 3) does not move with theta_3 and, in frame 0,
      is exactly eq 13, ``L1 (c1 s2, c2, s1 s2)`` (c_i, s_i of the full DH angle
      ``theta_i + offset_i``);
    * the wrist (origin of DH frame 5) does not move with theta_5 and, in DH frame 2,
      is exactly eq 23 (left) and eq 24 (right).

    With the printed rows (``d4, d6``) none of these holds; ``tests/model`` checks
    both. :func:`dh_parameters` with ``as_printed=True`` gives the printed column
    for that comparison only.

Zero posture
    At ``q = 0`` both arms hang straight down (elbow at ``(0, 0, -L1)``, wrist at
    ``(0, 0, -L1 - L2)``), the elbow flexion axis is +x and ``q4 > 0`` moves the
    hand forward (+y). The printed offsets are rounded (0.01 deg for 32.94 and
    28.54, 0.1 deg for 53.6), so "straight down" holds to about 1e-4 rad, not to
    machine precision; armposture keeps the printed values so that the model is the
    paper's. The left arm is the mirror image of the right about x = 0: the same q
    gives mirrored joint centres.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .._validation import (
    as_array,
    as_flag,
    as_float,
    as_vectors,
    check_instance,
    side_sign,
)
from ..exceptions import ShapeError

__all__ = [
    "SIDES",
    "BASE_ROTATION_DEG",
    "ModifiedDH",
    "check_side",
    "rot_x",
    "rot_y",
    "rot_z",
    "base_rotation",
    "base_transform",
    "dh_parameters",
    "modified_dh_transform",
    "dh_frames",
]

#: The two arms of the EXO-UL7.
SIDES: tuple[str, str] = ("right", "left")

#: Table 1 of paper 004: base rotation (theta_X, theta_Y, theta_Z) [deg] per arm.
BASE_ROTATION_DEG: dict[str, tuple[float, float, float]] = {
    "left": (132.5, 45.0, 90.0),
    "right": (132.5, -45.0, 90.0),
}

_PI = math.pi
_HALF_PI = 0.5 * math.pi

#: Table 2 alpha_{i-1} [rad], rows 1..7.
_ALPHA: dict[str, tuple[float, ...]] = {
    "left": (_HALF_PI, _HALF_PI, _HALF_PI, _HALF_PI, -_HALF_PI, -_HALF_PI, _HALF_PI),
    "right": (_HALF_PI, _HALF_PI, -_HALF_PI, -_HALF_PI, _HALF_PI, -_HALF_PI, _HALF_PI),
}

#: Table 2 joint offsets [rad], rows 1..7 (theta_i^DH = q_i + offset_i).
_OFFSET: dict[str, tuple[float, ...]] = {
    "left": (
        _PI - math.radians(32.94),
        _HALF_PI - math.radians(28.54),
        _PI - math.radians(53.6),
        0.0,
        -_HALF_PI,
        _HALF_PI,
        _PI,
    ),
    "right": (
        -math.radians(32.94),
        -_HALF_PI - math.radians(28.54),
        -_PI - math.radians(53.6),
        0.0,
        _HALF_PI,
        _HALF_PI,
        _PI,
    ),
}


class ModifiedDH(NamedTuple):
    """Modified (Craig) DH parameters of a 7-joint chain, rows i = 1..7.

    ``T_{i-1,i} = Rx(alpha[i-1]) Tx(a[i-1]) Rz(q[i-1] + offset[i-1]) Tz(d[i-1])``.

    Attributes:
        alpha: alpha_{i-1} [rad], shape (7,).
        a: a_{i-1} [m], shape (7,).
        d: d_i [m], shape (7,).
        offset: joint offsets [rad], shape (7,).
    """

    alpha: np.ndarray
    a: np.ndarray
    d: np.ndarray
    offset: np.ndarray


def check_side(side: object) -> str:
    """Return ``side`` if it is ``"right"`` or ``"left"``, else raise :class:`InputError`."""
    side_sign(side)  # the InputError for anything but "right" or "left"
    return str(side)


def rot_x(angle: float) -> np.ndarray:
    """Homogeneous rotation about x by ``angle`` [rad], shape (4, 4)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], dtype=float)


def rot_y(angle: float) -> np.ndarray:
    """Homogeneous rotation about y by ``angle`` [rad], shape (4, 4)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], dtype=float)


def rot_z(angle: float) -> np.ndarray:
    """Homogeneous rotation about z by ``angle`` [rad], shape (4, 4)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)


def base_transform(side: str) -> np.ndarray:
    """``T_base``: DH frame 0 expressed in the armposture base frame, shape (4, 4).

    ``Rx(theta_X) Ry(theta_Y) Rz(theta_Z)`` with the angles of Table 1 and no
    translation (the printed eq 2 says ``Rotx Rotz Rotz``; eqs 3-4 show it is a typo).

    Args:
        side: ``"right"`` or ``"left"``.

    Returns:
        The homogeneous transform, shape (4, 4).
    """
    tx, ty, tz = (math.radians(v) for v in BASE_ROTATION_DEG[check_side(side)])
    return rot_x(tx) @ rot_y(ty) @ rot_z(tz)


def base_rotation(side: str) -> np.ndarray:
    """Rotation part of :func:`base_transform`, shape (3, 3).

    Example (eq 3 of paper 004, the left arm):
        >>> np.round(base_rotation("left"), 4)
        array([[ 0.    , -0.7071,  0.7071],
               [-0.6756, -0.5213, -0.5213],
               [ 0.7373, -0.4777, -0.4777]])
    """
    return base_transform(side)[:3, :3]


def dh_parameters(
    side: str, upper_arm_length: float, forearm_length: float, *, as_printed: bool = False
) -> ModifiedDH:
    """Modified DH parameters of one EXO-UL7 arm.

    Args:
        side: ``"right"`` or ``"left"``.
        upper_arm_length: L1, shoulder to elbow centre [m].
        forearm_length: L2, elbow to wrist centre [m].
        as_printed: if true, put L1 and L2 in rows 4 and 6 as Table 2 prints them.
            That model does not satisfy eqs 13, 23, 24 and exists only so that a test
            can show it; armposture never uses it.

    Returns:
        The parameters (copies; changing them does not change the model).
    """
    side = check_side(side)
    sign = 1.0 if side == "left" else -1.0
    d = np.zeros(7)
    rows = (3, 5) if as_flag(as_printed, "as_printed") else (2, 4)
    d[rows[0]] = sign * as_float(
        upper_arm_length, "upper_arm_length", low=0.0, low_open=True, unit="m"
    )
    d[rows[1]] = sign * as_float(forearm_length, "forearm_length", low=0.0, low_open=True, unit="m")
    return ModifiedDH(
        alpha=np.array(_ALPHA[side]),
        a=np.zeros(7),
        d=d,
        offset=np.array(_OFFSET[side]),
    )


def modified_dh_transform(alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """One modified DH link transform ``Rx(alpha) Tx(a) Rz(theta) Tz(d)``, shape (4, 4).

    Args:
        alpha: alpha_{i-1} [rad].
        a: a_{i-1} [m].
        theta: full joint angle theta_i (joint value plus offset) [rad].
        d: d_i [m].

    Raises:
        InputError, ShapeError, NonFiniteError: an argument that is not one finite
            real number.
    """
    return _dh_transform(as_float(alpha, "alpha", unit="rad"), as_float(a, "a", unit="m"),
                         as_float(theta, "theta", unit="rad"), as_float(d, "d", unit="m"))


def _dh_transform(alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """:func:`modified_dh_transform` of checked numbers."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    ct, st = math.cos(theta), math.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_frames(params: ModifiedDH, q: np.ndarray, base: np.ndarray | None = None) -> np.ndarray:
    """Poses of DH frames 0..7 for one configuration.

    Args:
        params: the chain's parameters.
        q: joint values [rad], shape (7,).
        base: pose of frame 0 in the output frame, shape (4, 4) (identity if None).

    Returns:
        Frame i in the output frame, shape (8, 4, 4).

    Raises:
        InputError: ``params`` is not a :class:`ModifiedDH`.
        ShapeError, NonFiniteError: ``q`` is not 7 finite angles, ``base`` not a
            finite (4, 4) matrix.
    """
    check_instance(params, "params", ModifiedDH)
    q = as_vectors(q, "q", 7)
    if q.shape != (7,):
        raise ShapeError(f"q must be one configuration of shape (7,) [rad], got shape "
                         f"{q.shape}.", argument="q")
    out = np.empty((8, 4, 4))
    if base is None:
        out[0] = np.eye(4)
    else:
        b = as_array(base, "base")
        if b.shape != (4, 4):
            raise ShapeError(f"base must be a homogeneous transform of shape (4, 4), got "
                             f"shape {b.shape}.", argument="base")
        out[0] = b
    for i in range(7):
        out[i + 1] = out[i] @ _dh_transform(
            params.alpha[i], params.a[i], q[i] + params.offset[i], params.d[i]
        )
    return out
