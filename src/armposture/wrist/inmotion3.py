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

PS dynamics (eq 1 restricted to PS with AA and FE locked, plus the constant of eq 7)::

    B_PS q'' + b_PS q' + g_PS sin(q) + tau_0 = tau_motor + tau_user

with the values identified in paper 001: ``g_PS = 2.254 N m`` (section III-B,
Fig 6), ``b_PS = 0.055 N m s/rad``, ``B_PS = 0.012 kg m^2`` and the residual
torque ``tau_0 = 0.219 N m`` (section III-C, eq 7, Fig 8: the intercept of the
regression made under gravity compensation). The control law (eq 5) has no
``tau_0`` term, so the controller never compensates it: under GC the user feels
it whole, under force control divided by ``B_hat K_P`` (0.219 / 3 = 0.073 N m at
``K_P = 250``; section IV-A measured ``tau_0 = -0.059 +- 0.043``: the same size,
the opposite sign, which no placement of ``tau_0`` and no sign convention of
eqs 2-7 explains, see :func:`~armposture.wrist.force_control.eq7_fit_prediction`
and docs/wrist.md; the model keeps +0.073). Whether ``tau_0`` is a
torque of the mechanism or a load-cell offset does not matter for anything the
load cell reports: a sensor offset ``c`` under eq 5 also reads ``c / (B_hat K_P)``
(tested). ``tau_user`` is the torque the user's hand applies to the PS axis
(positive accelerates ``q_PS``); eq 1 writes ``+J^T F_int`` on the left-hand
side, so its ``F_int`` is the wrench of the robot on the user,
``tau_user = -(J^T F_int)_PS``.

AA/FE coupling into the sensed PS torque (:class:`DistalLoad`,
:func:`ps_coupling_torque`). The load cell reads the moment of the hand's wrench
about the PS axis x0 (eq 6), which balances everything the PS joint carries:
besides ``g_PS sin q_PS`` (identified with AA and FE locked at 0, section III-B:
"neglecting the contribution of changes in AA and FE configurations on the PS
gravity term"), the gravity moment about x0 of the parts that AA and FE move
changes with ``q_AA, q_FE``, and their angular momentum about x0 changes when
they rotate. Paper 001 leaves AA/FE out of the control law (eqs 4-5), not out of
the sensed torque. Torques of the AA/FE motors and friction are internal to what
PS carries and cancel about x0. The size comes from the paper's one statement on
it (sections II and III, citing its ref [13]): the AA/FE inertia, friction and
gravity terms are "one order of magnitude" below the PS ones; read literally,
``B_PS / 10`` and ``g_PS / 10``, the latter as the gravity moment of the distal
parts about the FE-axis point, with their centre of mass placed ``l = 0.100 m``
(Fig 4) along x3 (our placement). How Table I depends on that size and lever:
:func:`~armposture.wrist.torque_tables.coupling_sensitivity`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import (
    CheckedFields,
    Positive,
    Real,
    as_array,
    as_vectors,
    check_instance,
)
from ..exceptions import InputError
from .gimbals import rot_x, rot_y, rot_z

__all__ = [
    "InMotion3Geometry",
    "PSAxisParameters",
    "PAPER_PS_AXIS",
    "CONTROL_RATE",
    "DistalLoad",
    "PAPER_DISTAL_LOAD",
    "ps_coupling_torque",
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

CONTROL_RATE = 200.0
"""Rate of the robot's control software [Hz]: the F/T sensor is sampled and the control
law runs at 200 Hz (paper 001, section II). The default sampling rate of every
simulated robot trial."""


@dataclass(frozen=True)
class InMotion3Geometry(CheckedFields):
    """Lengths of Fig 4 of paper 001 [m] (placement: see the module docstring)."""

    a: Positive = 0.062
    b: Positive = 0.158
    c: Positive = 0.022
    d: Positive = 0.120
    l: Positive = 0.100  # noqa: E741 (the paper's name)


@dataclass(frozen=True)
class PSAxisParameters(CheckedFields):
    """Dynamics of the pronation/supination axis (eq 1 restricted to PS).

    Attributes:
        inertia: ``B_PS`` [kg m^2].
        damping: viscous friction ``b_PS`` [N m s/rad].
        gravity: ``g_PS`` of ``tau_g = g_PS sin(q_PS)`` [N m].
        offset: the constant residual torque ``tau_0`` of eq 7 [N m] (0 by
            default; :data:`PAPER_PS_AXIS` carries the paper's 0.219). As a
            controller's estimate it is unused: eq 5 has no such term.
    """

    inertia: Real = 0.012
    damping: Real = 0.055
    gravity: Real = 2.254
    offset: Real = 0.0


#: The values identified in paper 001: g_PS (III-B, Fig 6); tau_0, b_PS, B_PS
#: (III-C, eq 7, Fig 8).
PAPER_PS_AXIS = PSAxisParameters(offset=0.219)


@dataclass(frozen=True)
class DistalLoad(CheckedFields):
    """The parts moved by AA and FE, as seen from the PS axis (module docstring).

    Attributes:
        gravity_moment: ``m g r`` of the distal parts about the FE-axis point [N m]
            (default ``g_PS / 10``: "one order of magnitude" below PS, paper 001
            sections II-III).
        inertia: their inertia about the FE axis [kg m^2] (default ``B_PS / 10``).
        com_distance: distance of their centre of mass along x3 from the FE axis [m]
            (default ``l`` of Fig 4; our placement).
    """

    gravity_moment: Real = 2.254 / 10.0
    inertia: Real = 0.012 / 10.0
    com_distance: Real = 0.100


#: The coupling read from paper 001 (one tenth of the PS terms; module docstring).
PAPER_DISTAL_LOAD = DistalLoad()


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
    if geometry is not None:
        check_instance(geometry, "geometry", InMotion3Geometry)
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
    """Torque needed to move the PS axis: ``B q'' + b q' + g sin q + tau_0`` [N m].

    Args:
        q: PS angle [rad], shape ``(...)``.
        qd: PS velocity [rad/s], shape ``(...)``.
        qdd: PS acceleration [rad/s^2], shape ``(...)``.
        params: PS dynamics.

    Returns:
        Torque [N m], broadcast shape.
    """
    q, qd, qdd = (as_array(x, n) for x, n in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
    return (params.inertia * qdd + params.damping * qd + params.gravity * np.sin(q)
            + params.offset)


def ps_coupling_torque(
    q, qd, qdd, load: DistalLoad = PAPER_DISTAL_LOAD,
    geometry: InMotion3Geometry | None = None,
) -> np.ndarray:
    """Torque about the PS axis x0 that the AA/FE configuration and motion add [N m].

    The user's share of the PS torque (what eq 6 senses) grows by this amount
    whatever the PS controller does (eqs 4-5 leave AA/FE out):

    * gravity: a point mass ``m = gravity_moment / (9.81 com_distance)`` at
      ``p3 + com_distance x3`` (frame 3, :func:`joint_frames`) loads x0 with
      ``m g p_y`` (z0 up; the same sign convention as ``g_PS sin q_PS``, which a
      mass below the axis gives); its value at ``q_AA = q_FE = 0`` is part of
      ``g_PS sin q_PS`` and is subtracted;
    * inertia: the angular momentum about x0 of a body spinning about the FE axis
      is ``I q_FE' (x0 . z2) = I q_FE' sin q_AA``; its rate is added.

    Args:
        q: joint angles ``(q_PS, q_AA, q_FE)`` [rad], shape ``(..., 3)``.
        qd: joint velocities [rad/s], shape ``(..., 3)``.
        qdd: joint accelerations [rad/s^2], shape ``(..., 3)``.
        load: the distal parts.
        geometry: lengths of Fig 4.

    Returns:
        Torque the user must add about x0 [N m], shape ``(...)``; 0 with AA and FE at 0.
    """
    q = as_vectors(q, "q")
    qd = as_vectors(qd, "qd")
    qdd = as_vectors(qdd, "qdd")
    if geometry is not None:
        check_instance(geometry, "geometry", InMotion3Geometry)
    g = geometry or InMotion3Geometry()
    if not load.com_distance > 0:
        raise InputError(f"load.com_distance must be > 0 [m], got {load.com_distance}.")
    mass = load.gravity_moment / (GRAVITY * load.com_distance)

    def lateral(qq: np.ndarray) -> np.ndarray:
        R1 = rot_x(qq[..., 0])
        R2 = R1 @ rot_y(qq[..., 1])
        R3 = R2 @ rot_z(qq[..., 2])
        p = R1 @ np.array([g.a, 0.0, 0.0]) + R2 @ np.array([g.c, 0.0, 0.0])
        p = p + R3 @ np.array([load.com_distance, 0.0, 0.0])
        return p[..., 1]

    locked = np.zeros_like(q)
    locked[..., 0] = q[..., 0]
    grav = mass * GRAVITY * (lateral(q) - lateral(locked))
    inert = load.inertia * (qdd[..., 2] * np.sin(q[..., 1])
                            + qd[..., 2] * qd[..., 1] * np.cos(q[..., 1]))
    return grav + inert


def housing_mass_from_gravity(
    params: PSAxisParameters = PAPER_PS_AXIS, geometry: InMotion3Geometry | None = None
) -> float:
    """Mass [kg] at the guide radius ``b`` that gives ``g_PS``: ``g_PS / (9.81 b)``.

    An order-of-magnitude reading of the identified gravity term (2.254 N m at
    b = 0.158 m is 1.45 kg), not used by the simulations.
    """
    if geometry is not None:
        check_instance(geometry, "geometry", InMotion3Geometry)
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
