"""The InMotion3 wrist robot (paper 001): kinematics, Jacobian, F/T adjoint, PS dynamics.

Joints ``q = (q_PS, q_AA, q_FE)`` [rad]; the orientation of the handle is
``Rx(q_PS) Ry(q_AA) Rz(q_FE)`` (paper 000 eq 10), in the base frame {0} of the
primary position: **x0 along the forearm (pronation/supination axis), y0 to the
left, z0 up (along the handle at rest)**.

Placement of the Fig 4 lengths (``a = 0.062, b = 0.158, c = 0.022, d = 0.120,
l = 0.100`` m). The figure itself is not reproduced in the text, so this is our
reading of it, written once here; the orientation (eq 10) does not depend on it,
the linear rows of the Jacobian and the adjoint do:

* the PS axis is x0 through the origin O (the centre of the curved guide, of
  radius ``b``, on which the differential housing slides; ``b`` is used only
  as the housing's lever arm in :func:`housing_mass_from_gravity`);
* the AA axis is parallel to y1, at distance ``a`` along x1 from O;
* the FE axis is parallel to z2, at a further ``c`` along x2;
* the F/T sensor frame S (axes of frame 3) sits at ``l`` along x3 from the FE
  axis and ``d`` below it (``-d`` along z3): the base of the vertical handle.

Twists are ordered ``(v, omega)`` and wrenches ``(f, m)`` (Murray, Li, Sastry
1994, which paper 001 cites for the adjoint). :func:`spatial_jacobian` gives the
spatial Jacobian ``J_s`` (columns ``(-omega_i x q_i, omega_i)``), and a wrench
measured in sensor coordinates maps to the base as
``F_0 = Ad_{g_0S}^{-T} F_S = (R f_S, p x R f_S + R m_S)``; then
``tau = J_s^T F_0`` (eq 6), the torque of that wrench about each joint axis.

PS dynamics (eq 1 restricted to PS with AA and FE locked)::

    B_PS q'' + b_PS q' + g_PS sin(q) = tau_motor + tau_user

with the identified ``g_PS = 2.254 N m, b_PS = 0.055 N m s/rad,
B_PS = 0.012 kg m^2`` (section III of paper 001). ``tau_user`` is the torque the
user's hand applies to the PS axis (positive accelerates ``q_PS``); eq 1 writes
``+J^T F_int`` on the left-hand side, so its ``F_int`` is the wrench of the robot
on the user, ``tau_user = -(J^T F_int)_PS``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_array, as_vectors
from ..exceptions import InputError
from .gimbals import rot_x, rot_y, rot_z

__all__ = [
    "InMotion3Geometry",
    "PSAxisParameters",
    "PAPER_PS_AXIS",
    "joint_frames",
    "sensor_pose",
    "spatial_jacobian",
    "wrench_in_base",
    "sensor_wrench_from_base",
    "handle_wrench_for_ps_torque",
    "joint_torques_from_sensor_wrench",
    "ps_axis_torque",
    "housing_mass_from_gravity",
]

GRAVITY = 9.81


@dataclass(frozen=True)
class InMotion3Geometry:
    """Lengths of Fig 4 of paper 001 [m] (placement: see the module docstring)."""

    a: float = 0.062
    b: float = 0.158
    c: float = 0.022
    d: float = 0.120
    l: float = 0.100  # noqa: E741 (the paper's name)


@dataclass(frozen=True)
class PSAxisParameters:
    """Dynamics of the pronation/supination axis (eq 1 restricted to PS).

    Attributes:
        inertia: ``B_PS`` [kg m^2].
        damping: viscous friction ``b_PS`` [N m s/rad].
        gravity: ``g_PS`` of ``tau_g = g_PS sin(q_PS)`` [N m].
    """

    inertia: float = 0.012
    damping: float = 0.055
    gravity: float = 2.254


#: The values identified in paper 001 (section III-B, III-C).
PAPER_PS_AXIS = PSAxisParameters()


def _transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.zeros(R.shape[:-2] + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def joint_frames(q, geometry: InMotion3Geometry | None = None) -> dict[str, np.ndarray]:
    """Axes and points of the three joints and the sensor pose, in the base frame.

    Args:
        q: joint angles ``(q_PS, q_AA, q_FE)`` [rad], shape ``(..., 3)``.
        geometry: lengths of Fig 4 (default: the paper's).

    Returns:
        ``{"axes": (..., 3, 3) unit axes as rows, "points": (..., 3, 3) a point of
        each axis as rows [m], "T_0S": (..., 4, 4) sensor pose}``.
    """
    g = geometry or InMotion3Geometry()
    q = as_vectors(q, "q")
    R1 = rot_x(q[..., 0])
    R2 = R1 @ rot_y(q[..., 1])
    R3 = R2 @ rot_z(q[..., 2])
    zero = np.zeros(q.shape[:-1] + (3,))
    p1 = zero
    p2 = p1 + R1 @ np.array([g.a, 0.0, 0.0])
    p3 = p2 + R2 @ np.array([g.c, 0.0, 0.0])
    pS = p3 + R3 @ np.array([g.l, 0.0, -g.d])
    axes = np.stack([R1[..., :, 0], R2[..., :, 1], R3[..., :, 2]], axis=-2)
    points = np.stack([p1, p2, p3], axis=-2)
    return {"axes": axes, "points": points, "T_0S": _transform(R3, pS)}


def sensor_pose(q, geometry: InMotion3Geometry | None = None) -> np.ndarray:
    """Pose ``T_0S`` of the F/T sensor frame in the base frame, shape ``(..., 4, 4)``.

    Args:
        q: joint angles [rad], shape ``(..., 3)``.
        geometry: lengths of Fig 4.

    Returns:
        Homogeneous transforms, shape ``(..., 4, 4)`` [m].
    """
    return joint_frames(q, geometry)["T_0S"]


def spatial_jacobian(q, geometry: InMotion3Geometry | None = None) -> np.ndarray:
    """Spatial Jacobian ``J_s(q)`` (Murray et al.), twists ``(v, omega)``, shape ``(..., 6, 3)``.

    Column i is ``(-omega_i x q_i, omega_i)`` with ``omega_i`` the unit axis and
    ``q_i`` a point of joint i, both in the base frame at configuration ``q``.

    Args:
        q: joint angles [rad], shape ``(..., 3)``.
        geometry: lengths of Fig 4.

    Returns:
        ``J_s``, shape ``(..., 6, 3)``.
    """
    f = joint_frames(q, geometry)
    w, p = f["axes"], f["points"]
    v = -np.cross(w, p)
    return np.swapaxes(np.concatenate([v, w], axis=-1), -1, -2)


def wrench_in_base(wrench_sensor, T_0S) -> np.ndarray:
    """Map a wrench from sensor coordinates to a spatial wrench in the base frame.

    ``F_0 = Ad_{g_0S}^{-T} F_S``: ``f_0 = R f_S``, ``m_0 = p x (R f_S) + R m_S``
    (moment about the base origin), with ``T_0S = (R, p)``.

    Args:
        wrench_sensor: ``(f, m)`` measured in the sensor frame at its origin
            [N, N m], shape ``(..., 6)``.
        T_0S: sensor pose, shape ``(..., 4, 4)``.

    Returns:
        Spatial wrench ``(f_0, m_0)``, shape ``(..., 6)``.
    """
    F = as_vectors(wrench_sensor, "wrench_sensor", size=6)
    T = as_array(T_0S, "T_0S")
    R, p = T[..., :3, :3], T[..., :3, 3]
    f0 = (R @ F[..., :3, None])[..., 0]
    m0 = np.cross(p, f0) + (R @ F[..., 3:, None])[..., 0]
    return np.concatenate([f0, m0], axis=-1)


def joint_torques_from_sensor_wrench(
    q, wrench_sensor, geometry: InMotion3Geometry | None = None
) -> np.ndarray:
    """Joint torques of a wrench measured by the handle sensor (eq 6, all joints).

    ``tau = J_s(q)^T Ad_{g_0S}^{-T} F_S``; its first component is
    ``tau_sens^PS`` of eq 6.

    Args:
        q: joint angles [rad], shape ``(..., 3)``.
        wrench_sensor: ``(f, m)`` in the sensor frame [N, N m], shape ``(..., 6)``.
        geometry: lengths of Fig 4.

    Returns:
        Torques ``(tau_PS, tau_AA, tau_FE)`` [N m], shape ``(..., 3)``.
    """
    f = joint_frames(q, geometry)
    w, p = f["axes"], f["points"]
    J = np.swapaxes(np.concatenate([-np.cross(w, p), w], axis=-1), -1, -2)
    F0 = wrench_in_base(wrench_sensor, f["T_0S"])
    return (np.swapaxes(J, -1, -2) @ F0[..., None])[..., 0]


def ps_axis_torque(q, qd, qdd, params: PSAxisParameters = PAPER_PS_AXIS) -> np.ndarray:
    """Torque needed to move the PS axis: ``B q'' + b q' + g sin q`` [N m].

    Args:
        q: PS angle [rad], shape ``(...)``.
        qd: PS velocity [rad/s], shape ``(...)``.
        qdd: PS acceleration [rad/s^2], shape ``(...)``.
        params: PS dynamics.

    Returns:
        Torque [N m], broadcast shape.
    """
    q, qd, qdd = (as_array(x, n) for x, n in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
    return params.inertia * qdd + params.damping * qd + params.gravity * np.sin(q)


def housing_mass_from_gravity(
    params: PSAxisParameters = PAPER_PS_AXIS, geometry: InMotion3Geometry | None = None
) -> float:
    """Mass [kg] at the guide radius ``b`` that gives ``g_PS``: ``g_PS / (9.81 b)``.

    An order-of-magnitude reading of the identified gravity term (2.254 N m at
    b = 0.158 m is 1.45 kg), not used by the simulations.
    """
    g = geometry or InMotion3Geometry()
    return params.gravity / (GRAVITY * g.b)


def sensor_wrench_from_base(wrench_base, T_0S) -> np.ndarray:
    """Inverse of :func:`wrench_in_base`: a spatial wrench expressed in sensor coordinates.

    ``f_S = R^T f_0``, ``m_S = R^T (m_0 - p x f_0)``.

    Args:
        wrench_base: spatial wrench ``(f_0, m_0)`` (moment about the base origin),
            shape ``(..., 6)``.
        T_0S: sensor pose, shape ``(..., 4, 4)``.

    Returns:
        ``(f_S, m_S)`` at the sensor origin in sensor axes, shape ``(..., 6)``.
    """
    F = as_vectors(wrench_base, "wrench_base", size=6)
    T = as_array(T_0S, "T_0S")
    R, p = T[..., :3, :3], T[..., :3, 3]
    Rt = np.swapaxes(R, -1, -2)
    f_s = (Rt @ F[..., :3, None])[..., 0]
    m_s = (Rt @ (F[..., 3:] - np.cross(p, F[..., :3]))[..., None])[..., 0]
    return np.concatenate([f_s, m_s], axis=-1)


def handle_wrench_for_ps_torque(
    q, tau_ps, rng: np.random.Generator | None = None, *, force_sd: float = 0.0,
    moment_sd: float = 0.0, geometry: InMotion3Geometry | None = None,
) -> np.ndarray:
    """A load-cell reading (sensor frame) whose PS torque (eq 6) is ``tau_ps``.

    The user's hand also pushes and twists the handle in ways that load only the
    (locked) AA and FE axes or the structure: random forces and moments with the
    given SDs are added in the base frame, keeping the moment about the PS axis
    equal to ``tau_ps``. Used to run the identification through eq 6.

    Args:
        q: joint angles [rad], shape ``(..., 3)``.
        tau_ps: user's torque about the PS axis [N m], shape ``(...)``.
        rng: generator for the off-axis components (required if an SD > 0).
        force_sd: SD of the off-axis force components [N].
        moment_sd: SD of the moment components about y0 and z0 [N m].
        geometry: lengths of Fig 4.

    Returns:
        Wrenches ``(f_S, m_S)`` in the sensor frame, shape ``(..., 6)``.
    """
    q = as_vectors(q, "q")
    tau = np.broadcast_to(as_array(tau_ps, "tau_ps"), q.shape[:-1])
    F0 = np.zeros(q.shape[:-1] + (6,))
    if force_sd or moment_sd:
        if rng is None:
            raise InputError("pass rng=numpy.random.default_rng(seed) for off-axis components.")
        F0[..., :3] = rng.normal(0.0, force_sd, q.shape[:-1] + (3,))
        F0[..., 4:] = rng.normal(0.0, moment_sd, q.shape[:-1] + (2,))
    # The PS axis is x0 through the base origin: its torque is m_0x (spatial moment).
    F0[..., 3] = tau
    return sensor_wrench_from_base(F0, sensor_pose(q, geometry))
