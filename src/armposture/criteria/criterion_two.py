"""Criterion II: the swivel angle of least absolute joint work, step by step.

Paper 004, section 3.2 (after Kang, He and Helms Tillery 2005). For the interval
``[t_k, t_k+1]`` the work of joint ``i`` is the area under its torque, taken
linear in the joint angle between the torques ``T_i,k`` and ``T_i,k+1`` at the two
ends (eq 100: ``T = M(q) q'' + C(q, q') + G(q)``, here Pinocchio's RNEA with
gravity ``(0, 0, -9.81)`` on the anthropometric arm, wrist joints locked):

* eq 101, no sign change (``T_k T_k+1 >= 0``): ``W_i = (T_k + T_k+1) dq / 2``;
* eq 102, a zero crossing (``T_k T_k+1 < 0``):
  ``W_i = (|dq| - h) T_k+1 / 2 - h T_k / 2`` with
  ``h = |T_k| |dq| / |T_k+1 - T_k|`` the angle from ``q_k`` to the zero of the
  torque. Its magnitude is ``|dq| (T_k^2 + T_k+1^2) / (2 |T_k+1 - T_k|)``: the
  positive and the negative parts of the work both count (no cancellation).

The cost of the step is ``C = sum_i |W_i|`` over joints 1-4 (eq 103). At each step
:func:`criterion_two` picks the swivel angle of the next wrist sample that
minimises ``C``, searching the **whole** swivel circle on a grid (step
``search.resolution`` of ``criteria/criterion_two.toml``, 2 degrees) plus the
previous angle itself and a local grid (``search.local_resolution``, 0.5 degree,
over +-1 global step) around the constant-rate prediction
``2 phi_k - phi_k-1``; every candidate whose posture violates a joint limit is
excluded. If the best candidate lies outside the local grid, a local grid around
it is evaluated too; then a grid five times finer (0.1 degree) over +-1 local
step, and a final parabolic-interpolation step through its best point, each kept
if it lowers the cost.
No local minimum can trap the search: the answer is the global minimum over the
feasible set up to the grid step (a minimum narrower than a grid step can be
missed). The postures are those of the inverse-kinematics branch continuous
with the previous step (:mod:`~armposture.criteria.swivel_fan`); for the EXO-UL7
the other branches (elbow hyper-extension, the mirrored shoulder solution) are
outside the joint limits over the workspace.

Joint velocities and accelerations along the chosen path are backward
differences, ``q'_k+1 = (q_k+1 - q_k)/dt`` and ``q''_k+1 = (q'_k+1 - q'_k)/dt``, of
joint angles computed from the **smoothed** wrist trajectory
(:mod:`armposture.criteria.filtering`, Savitzky-Golay by default): the noise of
raw marker data would otherwise dominate the inertial torques. The state at the
first sample is the smoothed wrist velocity and acceleration mapped through the
inverse kinematics at the initial swivel angle (central differences of
``Arm.inverse`` along the wrist path, swivel held).
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validation import (
    as_broadcast_arrays,
    as_flag,
    as_float,
    as_vectors,
    check_instance,
)
from ..exceptions import (
    InputError,
    JointLimitError,
    SingularConfigurationError,
    UnreachableError,
)
from ..kinematics import wrap_angle, wrap_angle_closed_below
from ..kinematics.geometry import check_arm
from .config import CriterionTwoConfig, load_criterion_two
from .filtering import SmoothedTrajectory, check_time, smooth_trajectory

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = [
    "joint_work",
    "step_work",
    "LockedWristDynamics",
    "CriterionTwoResult",
    "criterion_two",
    "initial_state",
    "CandidateDynamics",
    "GreedyStepper",
]


def joint_work(torque_start: Any, torque_end: Any, delta_q: Any) -> np.ndarray:
    """Work of each joint over one step, eqs 101-102 (signed as printed).

    Args:
        torque_start: ``T_k`` [N m], shape ``(..., n)``.
        torque_end: ``T_k+1`` [N m], broadcast with ``torque_start``.
        delta_q: ``q_k+1 - q_k`` [rad], broadcast.

    Returns:
        ``W_i`` [J], shape of the broadcast. With a zero crossing its sign is that
        of ``T_k+1`` and its magnitude the total area under ``|T|`` (eq 102).

    Raises:
        InputError, ShapeError, NonFiniteError: an argument that is not an array of
            finite real numbers, or shapes that do not broadcast.
    """
    return _joint_work(*_work_arrays(torque_start, torque_end, delta_q))


def _work_arrays(torque_start: Any, torque_end: Any,
                 delta_q: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t0, t1, dq = as_broadcast_arrays(torque_start=torque_start, torque_end=torque_end,
                                     delta_q=delta_q)
    return t0, t1, dq


def _joint_work(t0: np.ndarray, t1: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """:func:`joint_work` of float64 arrays (the stepper's hot path: no checks)."""
    same = t0 * t1 >= 0.0
    w_same = 0.5 * (t0 + t1) * dq
    adq = np.abs(dq)
    den = np.abs(t1 - t0)
    # h is only used where t0 t1 < 0, so that t1 != t0 there
    h = np.divide(np.abs(t0) * adq, den, out=np.zeros(np.broadcast(t0, t1, dq).shape),
                  where=den > 0.0)
    w_cross = 0.5 * (adq - h) * t1 - 0.5 * h * t0
    return np.where(same, w_same, w_cross)


def step_work(torque_start: Any, torque_end: Any, delta_q: Any) -> np.ndarray:
    """Cost of one step, eq 103: ``sum_i |W_i|`` over the last axis [J].

    Args:
        torque_start: ``T_k`` [N m], shape ``(..., n)`` (one column per joint).
        torque_end: ``T_k+1`` [N m], broadcast with ``torque_start``.
        delta_q: ``q_k+1 - q_k`` [rad], broadcast.

    Returns:
        ``sum_i |W_i|`` [J], the broadcast shape without its last axis.

    Raises:
        InputError, ShapeError, NonFiniteError: as :func:`joint_work`.
    """
    return _step_work(*_work_arrays(torque_start, torque_end, delta_q))


def _step_work(t0: np.ndarray, t1: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """:func:`step_work` of float64 arrays (NaN torques of failed candidates allowed)."""
    return np.sum(np.abs(_joint_work(t0, t1, dq)), axis=-1)


class LockedWristDynamics:
    """Joint torques of the arm with the wrist joints locked (paper 004 section 2.4).

    The model is the arm's Pinocchio model (7 joints); ``q5..q7`` are held at
    ``locked_wrist`` with zero velocity and acceleration, and the torques of the
    joints in ``joints`` (1-based) are returned. One ``pinocchio.Data`` is
    allocated here and reused on every call.

    Args:
        arm: an :class:`armposture.Arm` (``arm.model``, nq = 7).
        joints: 1-based joints whose torques are returned.
        locked_wrist: ``q5..q7`` [rad].
    """

    def __init__(self, arm: Arm, joints=(1, 2, 3, 4), locked_wrist=(0.0, 0.0, 0.0)) -> None:
        import pinocchio as pin

        if not hasattr(arm, "model"):  # only the Pinocchio model is read
            check_arm(arm)

        self._pin = pin
        self.model = arm.model
        self.data = self.model.createData()
        self.index = np.asarray(joints, dtype=int) - 1
        self.locked = np.asarray(locked_wrist, dtype=np.float64)
        self._q = np.zeros(self.model.nq)
        self._v = np.zeros(self.model.nv)
        self._a = np.zeros(self.model.nv)

    def full(self, q4: np.ndarray) -> np.ndarray:
        """Joint vectors ``(..., 7)`` from the first four joints ``(..., 4)``."""
        q4 = np.asarray(q4, dtype=np.float64)
        out = np.empty(q4.shape[:-1] + (7,))
        out[..., :4] = q4
        out[..., 4:] = self.locked
        return out

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """RNEA torques of the selected joints.

        Args:
            q: joints 1-4 [rad], shape ``(..., 4)``.
            qd: velocities [rad/s], same shape.
            qdd: accelerations [rad/s^2], same shape.

        Returns:
            Torques [N m], shape ``(..., len(joints))``.
        """
        q = np.asarray(q, dtype=np.float64)
        shape = q.shape[:-1]
        n = int(np.prod(shape)) if shape else 1
        qf = np.empty((n, self.model.nq))
        qf[:, :4] = q.reshape(-1, 4)
        qf[:, 4:] = self.locked
        vf = np.zeros((n, self.model.nv))
        vf[:, :4] = np.asarray(qd, dtype=np.float64).reshape(-1, 4)
        af = np.zeros((n, self.model.nv))
        af[:, :4] = np.asarray(qdd, dtype=np.float64).reshape(-1, 4)
        rnea, model, data = self._pin.rnea, self.model, self.data
        full = np.array([rnea(model, data, qk, vk, ak) for qk, vk, ak in zip(qf, vf, af,
                                                                             strict=True)])
        out = full[:, self.index]
        return out.reshape(shape + (len(self.index),))


@dataclass
class CriterionTwoResult:
    """Criterion II along a trajectory.

    Attributes:
        time: shape ``(frames,)`` [s].
        wrist: smoothed wrist positions used, shape ``(frames, 3)`` [m].
        swivel: chosen swivel angles, shape ``(frames,)`` [rad] (the first is the
            initial swivel angle).
        q: joint angles, shape ``(frames, 7)`` [rad] (wrist joints locked).
        qd: joint velocities, shape ``(frames, 4)`` [rad/s].
        qdd: joint accelerations, shape ``(frames, 4)`` [rad/s^2].
        torque: torques of the selected joints, shape ``(frames, n)`` [N m].
        work: cost of each step (eq 103), shape ``(frames - 1,)`` [J].
        moved: shape ``(frames,)``: True where the swivel angle was moved to the
            nearest feasible one (only the first sample can be: the initial swivel
            angle outside the feasible set; every later step searches the feasible
            set itself).
    """

    time: np.ndarray
    wrist: np.ndarray
    swivel: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    torque: np.ndarray
    work: np.ndarray
    moved: np.ndarray | None = None

    @property
    def total_work(self) -> float:
        """Sum of the step costs [J]."""
        return float(np.sum(self.work))


def _check_reach(arm: Arm, wrist: np.ndarray) -> None:
    d = np.linalg.norm(wrist - np.asarray(arm.shoulder), axis=-1)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    bad = (d > (l1 + l2) * (1 + 1e-9)) | (d < abs(l1 - l2) * (1 - 1e-9))
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise UnreachableError(
            f"wrist sample {k} at {d[k]:.6g} m from the shoulder is out of reach: it must lie in "
            f"[{abs(l1 - l2):.6g}, {l1 + l2:.6g}] m (after smoothing; {int(bad.sum())} sample(s) "
            "out of reach).", index=k, argument="wrist", value=float(d[k]),
            lower=abs(l1 - l2), upper=l1 + l2
        )


def initial_state(
    arm: Arm, smoothed: SmoothedTrajectory, swivel: float, dynamics: LockedWristDynamics,
    *, limits: str = "raise",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles, velocities and accelerations at the first sample.

    The wrist path near ``t_0`` is ``W(t0 + s) = W + s W' + s^2 W''/2`` (from the
    filter); the joint trajectory at the constant swivel angle is differentiated by
    central differences with ``s = +-dt``.

    Args:
        arm: an :class:`armposture.Arm`.
        smoothed: the filtered wrist trajectory (uniform time step ``dt`` [s]).
        swivel: the swivel angle held over the three points [rad].
        dynamics: the locked-wrist model (its joints give the 4 columns).
        limits: ``"raise"`` or ``"ignore"`` for the two neighbouring points (as
            :meth:`Arm.inverse`); the middle point is always inside the limits. When
            the neighbours have no posture (out of reach, outside the limits) the
            state starts at rest (zero velocity and acceleration).

    Returns:
        ``(q (4,), qd (4,), qdd (4,))`` of ``q1..q4`` [rad, rad/s, rad/s^2].
    """
    dt = float(smoothed.time[1] - smoothed.time[0])
    w, wd, wdd = smoothed.position[0], smoothed.velocity[0], smoothed.acceleration[0]
    pts = np.stack([w - dt * wd + 0.5 * dt * dt * wdd, w, w + dt * wd + 0.5 * dt * dt * wdd])
    try:
        q0 = np.asarray(arm.inverse(w, swivel))[:4]
    except JointLimitError as exc:
        raise JointLimitError(
            f"initial swivel angle {swivel:.4f} rad: no posture inside the joint limits at the "
            f"first wrist sample ({exc})", index=0, argument="swivel"
        ) from None
    try:
        # two single calls (the same bits as one batch of the three points, whose
        # fixed cost is many times theirs)
        q_minus = np.asarray(arm.inverse(pts[0], swivel, limits=limits))[:4]
        q_plus = np.asarray(arm.inverse(pts[2], swivel, limits=limits))[:4]
    except (JointLimitError, UnreachableError, SingularConfigurationError):
        # the extrapolated neighbours leave the reach or the limits (a wrist trajectory
        # that is not smooth at its start): start at rest
        return q0, np.zeros(4), np.zeros(4)
    q_minus, q_plus = _unwrap_to(q_minus, q0), _unwrap_to(q_plus, q0)
    return q0, (q_plus - q_minus) / (2 * dt), (q_plus - 2 * q0 + q_minus) / (dt * dt)


def _unwrap_to(q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """``q`` shifted by multiples of 2 pi to lie within pi of ``ref``."""
    return ref + wrap_angle_closed_below(q - ref)


def _parabola_vertex(
    grid: np.ndarray, cost: np.ndarray, best: int, *, periodic: bool = True
) -> float | None:
    """Vertex of the parabola through the best point of a uniform grid and its neighbours.

    Returns None when a neighbour is missing (an end of a non-periodic grid) or
    infeasible, or when the three points are not convex.
    """
    n = grid.size
    if not periodic and not (0 < best < n - 1):
        return None
    lo, hi = float(cost[(best - 1) % n]), float(cost[(best + 1) % n])
    mid = float(cost[best])
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None
    curvature = lo - 2.0 * mid + hi
    if curvature <= 0.0:
        return None
    h = float(grid[1] - grid[0])
    return float(grid[best] + 0.5 * h * (lo - hi) / curvature)


class CandidateDynamics:
    """Joint torques of many postures of one wrist on one IK branch, vectorised.

    Every candidate posture of a wrist (one IK branch, the elbow angle fixed) is one
    posture turned about the shoulder-wrist axis ``n`` (``R3(phi) = Rot(n, phi -
    phi_r) R3(phi_r)`` for the upper arm, the same for the forearm). In the frame
    turned with the arm (coordinates ``Q = Rot(n, -(phi - phi_r))``) the bodies'
    positions and inertias are constant; only the first two joint axes and gravity
    turn. Newton-Euler about the shoulder centre (the upper arm turns about it) and
    about the elbow (the forearm and the locked hand, lumped into one body) then
    costs a fixed number of NumPy operations on arrays of the candidates:

    * ``w3 = z1 qd1 + z2 qd2 + z3 qd3``, ``w4 = w3 + z4 qd4``;
      ``a3 = sum z_i qdd_i + (z1 qd1) x (z2 qd2) + (z1 qd1 + z2 qd2) x z3 qd3``,
      ``a4 = a3 + z4 qdd4 + w3 x z4 qd4`` (the axes move with the links before them);
    * upper arm: ``M_S = I_S a3 + w3 x I_S w3 + m r x g0`` (``g0 = -gravity``);
    * forearm and hand about the elbow ``E``: ``a_E = g0 + a3 x e + w3 x (w3 x e)``,
      ``M_E = I_E a4 + w4 x I_E w4 + m rho x a_E``,
      ``F = m (a_E + a4 x rho + w4 x (w4 x rho))``;
    * ``tau_i = z_i . (M_S + M_E + e x F)`` for the shoulder joints, ``tau_4 = z4 . M_E``.

    These are the recursive Newton-Euler equations of Pinocchio's ``rnea`` for this
    chain (the constants come from the Pinocchio model at one reference posture);
    a test checks them against ``pinocchio.rnea`` to 1e-10 N m. The first two links
    must be massless (the EXO-UL7 with the anthropometric arm: the shoulder's three
    joints are one ball joint), else :class:`~armposture.exceptions.ModelError`.

    Args:
        arm: an :class:`armposture.Arm` with 4 or 7 joints (revolute).
        locked_wrist: ``q5..q7`` [rad] (ignored for a 4-joint arm).
    """

    def __init__(self, arm: Arm, locked_wrist=(0.0, 0.0, 0.0)) -> None:
        import pinocchio as pin

        from ..exceptions import ModelError
        from .symbolic_dynamics import joint_axis

        model = arm.model
        if model.nq != model.nv or model.nq not in (4, 7) or model.njoints != model.nq + 1:
            raise ModelError("CandidateDynamics needs a chain of 4 or 7 revolute joints.")
        for i in (1, 2):
            inertia = model.inertias[i]
            if inertia.mass > 1e-12 or np.abs(inertia.inertia).max() > 1e-12:
                raise ModelError(f"CandidateDynamics needs massless shoulder links 1 and 2; "
                                 f"link {i} has mass {inertia.mass:.3g} kg.")
        self._pin = pin
        self.model = model
        self.data = model.createData()
        self.axes = [joint_axis(model.joints[i]) for i in range(1, model.njoints)]
        self.locked = np.asarray(locked_wrist, float)[: model.nq - 4]
        self.g0 = -np.asarray(model.gravity.linear, float)
        # joint 2's axis in the coordinates of frame 3 before joint 3 turns
        p3 = np.asarray(model.jointPlacements[3].rotation)
        a, v = self.axes[2], p3.T @ self.axes[1]
        self._v2 = (v - a * float(a @ v), -np.cross(a, v), a * float(a @ v))
        self.shoulder = np.asarray(arm.shoulder, float)
        # the bodies in their joint frames: the upper arm, and the forearm with the
        # locked hand lumped into frame 4 (constant while the wrist is locked)
        zero = np.concatenate([np.zeros(4), self.locked])
        pin.forwardKinematics(model, self.data, zero)
        o4 = self.data.oMi[4]
        fore = model.inertias[4]
        for j in range(5, model.njoints):
            fore = fore + (o4.inverse() * self.data.oMi[j]).act(model.inertias[j])
        up = model.inertias[3]
        self._m3, self._c3, self._i3 = float(up.mass), np.array(up.lever), np.array(up.inertia)
        rho = np.array(fore.lever)
        self._m4, self._rho = float(fore.mass), rho
        self._i4e = np.array(fore.inertia) + self._m4 * (rho @ rho * np.eye(3)
                                                         - np.outer(rho, rho))
        self.axis3, self.axis4 = self.axes[2], self.axes[3]
        self.axis1 = self.axes[0]

    def constants(self, wrist: np.ndarray, swivel_r: float, q_r: np.ndarray) -> tuple:
        """Per-wrist constants from one reference posture ``q_r`` (4,) at ``swivel_r``."""
        q = np.concatenate([np.asarray(q_r, float)[:4], self.locked])
        self._pin.forwardKinematics(self.model, self.data, q)
        o = self.data.oMi
        s = self.shoulder
        r3, r4 = o[3].rotation, o[4].rotation
        z1 = o[1].rotation @ self.axis1
        z3 = r3 @ self.axis3
        z4 = r4 @ self.axis4
        e = o[4].translation - s
        m3 = self._m3
        c3 = o[3].translation - s + r3 @ self._c3
        i3s = r3 @ self._i3 @ r3.T + m3 * (c3 @ c3 * np.eye(3) - np.outer(c3, c3))
        rho = r4 @ self._rho
        i4e = r4 @ self._i4e @ r4.T
        d = np.asarray(wrist, float) - s
        n = d / math.sqrt(float(d @ d))
        # Q v = (v - n (n.v)) cos(delta) - (n x v) sin(delta) + n (n.v), for z1 and g0
        rot = np.stack([z1, self.g0])
        nv = rot @ n
        coef = np.stack([rot - nv[:, None] * n, -(rot @ _skew(n).T), nv[:, None] * n])
        # z2 in the turning frame: R3_r Rot(a3, q3)^T v2 = A cos q3 + B sin q3 + C
        z2c = np.stack([r3 @ v for v in self._v2])
        return (swivel_r, coef.transpose(1, 2, 0), z2c.T, z3, z4, e,
                m3 * c3, i3s, self._m4, self._m4 * rho, rho, i4e)

    def torques(self, ctx: tuple, swivels: np.ndarray, q: np.ndarray, qd: np.ndarray,
                qdd: np.ndarray) -> np.ndarray:
        """Torques of joints 1-4 [N m], shape ``(N, 4)``, for candidates ``(N,)``.

        Args:
            ctx: :meth:`constants` of the wrist (a posture on the same branch).
            swivels: the candidates' swivel angles ``(N,)`` [rad].
            q: joints 1-4 ``(N, 4)`` [rad].
            qd: their velocities ``(N, 4)`` [rad/s].
            qdd: their accelerations ``(N, 4)`` [rad/s^2].
        """
        phi_r, coef, z2c, z3, z4, e, mc3, i3s, m4, mrho, rho, i4e = ctx
        delta = np.asarray(swivels, float) - phi_r
        basis = np.stack([np.cos(delta), np.sin(delta), np.ones_like(delta)])  # (3, N)
        z1, g0 = coef @ basis  # (3, N) each
        q3 = q[:, 2]
        z2 = z2c @ np.stack([np.cos(q3), np.sin(q3), np.ones_like(q3)])
        qd_t, qdd_t = qd.T, qdd.T
        u1 = z1 * qd_t[0]
        u2 = z2 * qd_t[1]
        w2 = u1 + u2
        w3 = w2 + np.outer(z3, qd_t[2])
        w4 = w3 + np.outer(z4, qd_t[3])
        a3 = (z1 * qdd_t[0] + z2 * qdd_t[1] + np.outer(z3, qdd_t[2]) + _cross(u1, u2)
              - (_skew(z3) @ w2) * qd_t[2])
        a4 = a3 + np.outer(z4, qdd_t[3]) - (_skew(z4) @ w3) * qd_t[3]
        se = _skew(e)
        m_s = i3s @ a3 + _cross(w3, i3s @ w3) + _skew(mc3) @ g0
        a_e = g0 - se @ a3 + _cross(w3, -(se @ w3))
        srho = _skew(rho)
        m_e = i4e @ a4 + _cross(w4, i4e @ w4) + _skew(mrho) @ a_e
        force = m4 * (a_e - srho @ a4 + _cross(w4, -(srho @ w4)))
        m_s = m_s + m_e + se @ force
        out = np.empty((q.shape[0], 4))
        out[:, 0] = np.einsum("ij,ij->j", z1, m_s)
        out[:, 1] = np.einsum("ij,ij->j", z2, m_s)
        out[:, 2] = z3 @ m_s
        out[:, 3] = z4 @ m_e
        return out


_EPS = np.zeros((3, 9))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, 3 * _j + _k], _EPS[_i, 3 * _k + _j] = 1.0, -1.0


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products of vectors stored in columns, ``(3, N)`` each (Levi-Civita form)."""
    return _EPS @ (a[:, None, :] * b[None, :, :]).reshape(9, -1)


def _skew(r: np.ndarray) -> np.ndarray:
    """``[r]x`` with ``[r]x b = r x b``, shape ``(3, 3)``."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


#: Candidate counts from which the vectorised dynamics beats a loop of ``pinocchio.rnea``.
VECTORISE_FROM = 24


class GreedyStepper:
    """One greedy step of Criterion II (the search of :func:`criterion_two`).

    The candidates' postures come from :class:`armposture.kinematics.Fan` on the
    branch continuous with the previous posture, their torques from
    :class:`CandidateDynamics` (many candidates) or ``pinocchio.rnea`` (a few, and
    for arms :class:`CandidateDynamics` does not cover); no state is kept between
    calls.

    With ``native`` (default: when a C compiler is available) the candidates are
    evaluated by the compiled kernel of :mod:`armposture.criteria.native` (the same
    arithmetic, tested equal to the NumPy path), and the whole search of a step runs
    in C (``armposture_c2_step``, its state in this stepper's
    :class:`~armposture.criteria.native.StepWorkspace`; tested bit-equal to
    :meth:`_search` on the same kernel); a step it cannot take (a degenerate wrist,
    no feasible candidate on the continuous branch) falls back to NumPy. A stepper
    holds buffers: one per thread (a lock keeps concurrent calls apart).

    Args:
        arm: an :class:`armposture.Arm`.
        config: Criterion II parameters.
        native: use the compiled candidate evaluation (None: when available).
    """

    def __init__(self, arm: Arm, config: CriterionTwoConfig, *,
                 native: bool | None = None) -> None:
        from ..exceptions import ModelError

        check_arm(arm)
        check_instance(config, "config", CriterionTwoConfig)

        self.native = None
        if native is not False:
            from .native import candidate_evaluator

            native = None if native is None else as_flag(native, "native")
            self.native = candidate_evaluator(arm, config.joints, config.locked_wrist)
            if native and self.native is None:
                raise ModelError("the compiled Criterion II kernel is not available (no C "
                                 "compiler 'cc', ARMPOSTURE_NATIVE=0, or a failed build).")
        self.arm = arm
        self.config = config
        self.dynamics = LockedWristDynamics(arm, config.joints, config.locked_wrist)
        self.sel = self.dynamics.index
        sel = [int(i) for i in np.asarray(self.sel).reshape(-1)]
        # the torque columns of the compiled output: a slice when the joints are
        # consecutive (a view, no fancy-index copy per evaluation)
        self._tau_columns: Any = (slice(13 + sel[0], 14 + sel[-1])
                                  if sel == list(range(sel[0], sel[-1] + 1))
                                  else [13 + i for i in sel])
        self._vectorised: list[CandidateDynamics | None] = []  # built on first use
        g = arm.geometry
        self._lo = np.asarray(g.lower[:4])
        self._hi = np.asarray(g.upper[:4])
        n = int(math.ceil(2.0 * math.pi / config.resolution - 1e-9))
        self.grid = -math.pi + np.arange(n) * (2.0 * math.pi / n)
        self.step_size = 2.0 * math.pi / n
        half = max(int(round(self.step_size / config.local_resolution)), 1)
        self.offsets = config.local_resolution * np.arange(-half, half + 1)
        self.fine_offsets = config.local_resolution / 5.0 * np.arange(-5, 6)
        self._candidates = np.concatenate([self.offsets, self.grid, [0.0]])
        # the compiled path's buffers: [local, grid, previous] of the whole-circle
        # evaluation (the grid written once), then the local, fine and parabola ones
        self._lock = threading.Lock()
        self._ws = None
        if self.native is not None:
            n_local = self.offsets.size
            self._ws = self.native.workspace(self._candidates.size + n_local
                                             + self.fine_offsets.size + 1)
            self._ws.phi[n_local:n_local + self.grid.size] = self.grid
            mask = np.zeros(4)
            mask[self.sel] = 1.0
            self._ws.search(self.offsets, self.grid, self.fine_offsets, mask)
        self._tau_by_joint = sel == [0, 1, 2, 3]

    @property
    def vectorised(self) -> CandidateDynamics | None:
        """The NumPy candidate dynamics, or None for an arm it does not cover.

        Built on first use: the compiled path needs it only to restart on another branch.
        """
        if not self._vectorised:
            from ..exceptions import ModelError

            try:
                self._vectorised.append(CandidateDynamics(self.arm, self.config.locked_wrist))
            except ModelError:
                self._vectorised.append(None)
        return self._vectorised[0]

    def torques(self, q: Any, qd: Any, qdd: Any) -> np.ndarray:
        """Torques of the selected joints for one or many states (``LockedWristDynamics``)."""
        return self.dynamics.torques(np.asarray(q, float), np.asarray(qd, float),
                                     np.asarray(qdd, float))

    def wrap_into_limits(self, q: np.ndarray) -> np.ndarray:
        """Joints 1-4 shifted by multiples of 2 pi into the limits where possible."""
        shifted = self._lo + np.mod(q - self._lo + 1e-9, 2.0 * math.pi) - 1e-9
        return np.where(shifted <= self._hi + 1e-9, shifted, q)

    def _fan(self, wrist, q_ref, phi_ref, index):
        from ..kinematics import Fan

        try:
            return Fan(self.arm, wrist, self.dynamics.full(q_ref), phi_ref), q_ref
        except UnreachableError as exc:
            raise UnreachableError(f"wrist sample {index}: {exc}", index=index,
                                   argument="wrist") from None

    def evaluate(self, context, swivels, q_prev, qd_prev, tau_prev, dt):
        """Cost (inf outside the limits), q, qd, qdd, tau for candidates ``(N,)``.

        ``context``: a compiled one of :meth:`_native_context` or a NumPy one
        ``(fan, q_ref, [None], wrist)``. New arrays (not views of the buffers).
        """
        if context[0] == "native":
            with self._lock:
                swivels = np.asarray(swivels, float).reshape(-1)
                self._ws.slot(0, swivels.size)[:] = swivels
                rows = self._ws.run(0, swivels.size).copy()
            return (rows[:, 0], rows[:, 1:5], rows[:, 5:9], rows[:, 9:13],
                    rows[:, self._tau_columns])
        fan, q_ref, consts, wrist = context
        q, ok = fan.angles(swivels)
        q = q[:, :4]
        q = q_ref + np.remainder(q - q_ref + math.pi, 2.0 * math.pi) - math.pi
        qd = (q - q_prev) / dt
        qdd = (qd - qd_prev) / dt
        tau = np.zeros((q.shape[0], len(self.sel)))
        if ok.any():
            if self.vectorised is not None and q.shape[0] >= VECTORISE_FROM:
                if consts[0] is None:
                    k = int(np.argmax(ok))
                    consts[0] = self.vectorised.constants(wrist, float(swivels[k]), q[k])
                full = self.vectorised.torques(consts[0], swivels, q, qd, qdd)
                tau = np.where(ok[:, None], full[:, self.sel], 0.0)
            else:
                tau[ok] = self.dynamics.torques(q[ok], qd[ok], qdd[ok])
        cost = np.where(ok, _step_work(tau_prev, tau, (q - q_prev)[:, self.sel]), np.inf)
        return cost, q, qd, qdd, tau

    def _rows(self, context, start: int, swivels, args) -> np.ndarray:
        """:meth:`evaluate` as rows ``[cost, q (4), qd (4), qdd (4), tau]``.

        The compiled path's layout; there a view of the buffer rows from ``start``.
        """
        if context[0] == "native":
            return context[1].run(start, swivels.size)
        cost, q, qd, qdd, tau = self.evaluate(context, swivels, *args)
        return np.column_stack([cost, q, qd, qdd, tau])

    def _candidates_at(self, context, start: int, n: int) -> np.ndarray:
        """Where to write ``n`` candidates: the buffer slot, or a new array (NumPy)."""
        if context[0] == "native":
            return context[1].slot(start, n)
        return np.empty(n)

    def step(self, wrist, phi_prev, q_prev, qd_prev, tau_prev, dt, index: int,
             phi_before: float | None = None):
        """Best swivel angle of the next sample and its state.

        Candidates: the whole-circle grid, the previous angle, and a local grid
        around the constant-rate prediction ``2 phi_prev - phi_before`` (where the
        minimum usually is: the inertial torques make the cost sharp). If the best
        candidate is not inside that local grid, a local grid around it is
        evaluated too; then a grid five times finer over +-1 local step, and one
        parabolic step through its best point. When no candidate of the branch
        continuous with the previous posture is inside the limits, the search
        restarts on the branch of the exact nearest feasible posture
        (:meth:`Arm.nearest_feasible`).

        Returns:
            ``(phi, cost, q (4,), qd (4,), qdd (4,), tau)``.

        Raises:
            JointLimitError: no swivel angle of the wrist has a posture inside the
                limits (``index``).
        """
        wrist = np.asarray(wrist, float)
        q_prev = np.asarray(q_prev, float)
        ws = self._ws
        if ws is not None:
            # the whole search in C (armposture_c2_step: the search of _search on the
            # compiled kernel, the same bits), from the state written here
            with self._lock:
                st = ws.state
                st[0] = phi_prev
                st[1], st[2] = (0.0, 0.0) if phi_before is None else (phi_before, 1.0)
                if self._tau_by_joint:
                    np.concatenate((q_prev, qd_prev, tau_prev), out=st[3:15])
                else:
                    np.concatenate((q_prev, qd_prev), out=st[3:11])
                    st[11:15] = 0.0
                    st[11:15][self.sel] = tau_prev
                ws.inputs[:3] = wrist
                if ws.step(dt) == 0:
                    r = ws.result.copy()
                    row = r[1:]
                    return (float(r[0]), row[0], row[1:5], row[5:9], row[9:13],
                            row[self._tau_columns])
        fan, q_ref = self._fan(wrist, self.reference(wrist, phi_prev, q_prev, index),
                               phi_prev, index)
        ctx = (fan, q_ref, [None], wrist)
        return self._search(ctx, wrist, phi_prev, q_prev, qd_prev, tau_prev, dt, phi_before,
                            restart=True, index=index)

    def reference(self, wrist, phi_prev, q_prev, index: int) -> np.ndarray:
        """One IK solution at the new wrist, continuous with the previous joints.

        The branch closest to ``q_prev`` (limits ignored, :meth:`Arm.inverse`), unwrapped
        to lie within pi of it: it picks the branch of the search and unwraps its
        candidates.
        """
        try:
            q = self.arm.inverse(wrist, phi_prev, q_reference=self.dynamics.full(q_prev),
                                 limits="ignore")
        except UnreachableError as exc:
            raise UnreachableError(f"wrist sample {index}: {exc}", index=index,
                                   argument="wrist") from None
        q = np.asarray(q, dtype=float)[:4]
        return q_prev + wrap_angle_closed_below(q - q_prev)

    def _native_context(self, wrist, phi_prev, q_prev, qd_prev, tau_prev, dt):
        """The compiled path's context: the branch of :meth:`reference`, from the kernel.

        The four branches at ``phi_prev`` come from the compiled kernel; the one of
        smallest squared wrapped distance to ``q_prev`` (the rule of
        :meth:`Arm.inverse` with ``q_reference``, first on ties) is the branch of the
        search and its unwrapped joints the reference (both in C,
        :meth:`~armposture.criteria.native.StepWorkspace.prepare`). None without the
        compiled kernel or when a branch is not finite (a degenerate wrist). The
        context lives in this stepper's buffers: valid until the next call.
        """
        ws = self._ws
        if ws is None:
            return None
        inputs = ws.inputs
        if self._tau_by_joint:
            np.concatenate((wrist, q_prev, qd_prev, tau_prev), out=inputs[:15])
        else:
            np.concatenate((wrist, q_prev, qd_prev), out=inputs[:11])
            tau = np.zeros(4)
            tau[self.sel] = tau_prev
            inputs[11:15] = tau
        inputs[15] = phi_prev
        inputs[16] = dt
        if not ws.prepare():
            return None
        return ("native", ws)

    def _search(self, ctx, wrist, phi_prev, q_prev, qd_prev, tau_prev, dt, phi_before, *,
                restart: bool, index: int = 0):
        """The search of :meth:`step` with one evaluation context (None: no feasible one)."""
        args = (q_prev, qd_prev, tau_prev, dt)
        predicted = phi_prev if phi_before is None else 2.0 * phi_prev - phi_before
        n_local = self.offsets.size
        # [local grid, whole-circle grid, previous angle]; in the compiled path's
        # buffer the grid part is written once
        n = self._candidates.size
        if ctx[0] == "native":
            candidates = ctx[1].slot(0, n)
        else:
            candidates = self._candidates.copy()
        np.add(predicted, self.offsets, out=candidates[:n_local])
        candidates[-1] = phi_prev
        rows = self._rows(ctx, 0, candidates, args)
        used = n
        best = int(rows[:, 0].argmin())
        if not math.isfinite(rows[best, 0]) and not restart:
            return None
        tau_columns = self._tau_columns if ctx[0] == "native" else slice(13, None)
        if not math.isfinite(rows[best, 0]):
            # The branch continuous with the previous posture may leave the limits
            # everywhere while another branch stays inside: restart from the exact
            # nearest feasible posture (over every branch).
            try:
                got = self.arm.nearest_feasible(wrist, phi_prev, self.dynamics.full(q_prev))
            except JointLimitError:
                raise JointLimitError(
                    f"wrist sample {index} at {np.round(wrist, 4).tolist()} m has no swivel "
                    "angle inside the joint limits (the exact feasible set is empty).",
                    index=index, argument="wrist") from None
            q_f = np.asarray(got.q, float)[:4]
            fan, q_ref = self._fan(wrist, q_prev + wrap_angle_closed_below(q_f - q_prev),
                                   got.swivel, index)
            ctx = (fan, q_ref, [None], wrist)
            candidates = np.concatenate([candidates[:n_local], self.grid, [phi_prev],
                                         [got.swivel]])
            rows = self._rows(ctx, 0, candidates, args)
            best = int(rows[:, 0].argmin())
            if not math.isfinite(rows[best, 0]):
                raise JointLimitError(
                    f"wrist sample {index} at {np.round(wrist, 4).tolist()} m: no candidate of "
                    "the nearest feasible branch is inside the joint limits.", index=index,
                    argument="wrist")
        phi = float(candidates[best])
        row = rows[best]
        if best >= n_local:
            local = np.add(phi, self.offsets, out=self._candidates_at(ctx, used, n_local))
            lrows = self._rows(ctx, used, local, args)
            used += n_local
            k = int(lrows[:, 0].argmin())
            if lrows[k, 0] < row[0]:
                phi, row = float(local[k]), lrows[k]
        # a finer grid over +-1 local step: the cost can have kinks (zero crossings of
        # the torques) narrower than the local step
        fine = np.add(phi, self.fine_offsets,
                      out=self._candidates_at(ctx, used, self.fine_offsets.size))
        frows = self._rows(ctx, used, fine, args)
        used += fine.size
        fc = frows[:, 0]
        kf = int(fc.argmin())
        if fc[kf] < row[0]:
            phi, row = float(fine[kf]), frows[kf]
        x = _parabola_vertex(fine, fc, kf, periodic=False)
        if x is not None:
            one = self._candidates_at(ctx, used, 1)
            one[0] = x
            xrows = self._rows(ctx, used, one, args)
            if xrows[0, 0] < row[0]:
                phi, row = x, xrows[0]
        row = row.copy()  # the buffers are reused by the next step
        # in Python floats (float % is NumPy's remainder: the same bits)
        return (wrap_angle_closed_below(float(phi)), row[0], row[1:5], row[5:9], row[9:13],
                row[tau_columns])


def criterion_two(
    arm: Arm,
    time: Any,
    wrist: Any,
    initial_swivel: float,
    *,
    config: CriterionTwoConfig | None = None,
    on_infeasible: str = "nearest",
) -> CriterionTwoResult:
    """Criterion II along a wrist trajectory, greedily step by step (eqs 100-103).

    Args:
        arm: an :class:`armposture.Arm`.
        time: time stamps, shape ``(frames,)`` [s], strictly increasing (uniform for
            the Savitzky-Golay and Butterworth filters).
        wrist: wrist centres, shape ``(frames, 3)`` [m], base frame.
        initial_swivel: swivel angle at the first sample [rad].
        config: parameters; default ``criteria/criterion_two.toml``.
        on_infeasible: ``"nearest"`` (an initial swivel angle without a posture
            inside the limits is moved to the exact nearest feasible one, flagged in
            ``moved``) or ``"raise"``.

    Returns:
        A :class:`CriterionTwoResult`.

    Raises:
        TrajectoryError: time stamps not increasing (or not uniform for a filter),
            too few samples.
        NonFiniteError: NaN gaps in the wrist trajectory.
        UnreachableError: a (smoothed) wrist sample out of reach.
        JointLimitError: a wrist sample with no feasible swivel angle, or (with
            ``on_infeasible="raise"``) an initial swivel angle outside the feasible
            set of the first sample; by default it is moved to the nearest feasible
            angle (``result.moved[0]``).
    """
    check_arm(arm)
    if config is not None:
        check_instance(config, "config", CriterionTwoConfig)
    config = config or load_criterion_two()
    w = as_vectors(wrist, "wrist", finite=False)
    if w.ndim != 2:
        raise InputError(f"wrist must have shape (frames, 3), got {w.shape}.")
    check_time(time, w.shape[0])
    smoothed = smooth_trajectory(time, w, config)
    _check_reach(arm, smoothed.position)
    phi0 = as_float(initial_swivel, "initial_swivel", unit="rad")
    if not -math.pi < phi0 <= math.pi:  # wrapped into (-pi, pi]; in-range values as given
        phi0 = wrap_angle(float(phi0))
    stepper = GreedyStepper(arm, config)
    frames = w.shape[0]
    if not isinstance(on_infeasible, str) or on_infeasible not in ("nearest", "raise"):
        raise InputError(f"on_infeasible must be 'nearest' or 'raise', got {on_infeasible!r}.",
                         argument="on_infeasible")
    moved = np.zeros(w.shape[0], dtype=bool)
    try:
        q0, qd0, qdd0 = initial_state(arm, smoothed, phi0, stepper.dynamics)
    except JointLimitError:
        if on_infeasible == "raise":
            raise
        got = arm.nearest_feasible(smoothed.position[0], phi0)  # raises if none exists
        phi0, moved[0] = float(got.swivel), bool(got.moved)
        q0, qd0, qdd0 = initial_state(arm, smoothed, phi0, stepper.dynamics, limits="ignore")
    tau0 = stepper.dynamics.torques(q0, qd0, qdd0)
    swivel = np.empty(frames)
    qs = np.empty((frames, 4))
    qds = np.empty((frames, 4))
    qdds = np.empty((frames, 4))
    taus = np.empty((frames, len(config.joints)))
    work = np.empty(frames - 1)
    swivel[0], qs[0], qds[0], qdds[0], taus[0] = phi0, q0, qd0, qdd0, tau0
    t = smoothed.time
    for k in range(frames - 1):
        dt = float(t[k + 1] - t[k])
        phi, c, q, qd, qdd, tau = stepper.step(smoothed.position[k + 1], swivel[k], qs[k],
                                               qds[k], taus[k], dt, k + 1,
                                               swivel[k - 1] if k > 0 else None)
        swivel[k + 1], work[k] = phi, c
        qs[k + 1], qds[k + 1], qdds[k + 1], taus[k + 1] = q, qd, qdd, tau
    q_out = stepper.dynamics.full(stepper.wrap_into_limits(qs))
    return CriterionTwoResult(t, smoothed.position, swivel, q_out, qds, qdds, taus, work, moved)
