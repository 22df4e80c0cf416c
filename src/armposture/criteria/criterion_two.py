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
minimises ``C``, searching the **whole** feasible swivel set (the exact intervals
of ``Arm.feasible_swivel``) on a grid, then refining in the best grid cell
(bounded Brent), so that no local minimum traps the search (up to minima
narrower than a grid step).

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
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validation import as_array, as_vectors
from ..exceptions import InputError, JointLimitError, UnreachableError
from .config import CriterionTwoConfig, load_criterion_two
from .filtering import SmoothedTrajectory, check_time, smooth_trajectory

__all__ = [
    "joint_work",
    "step_work",
    "LockedWristDynamics",
    "CriterionTwoResult",
    "criterion_two",
    "initial_state",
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
    """
    t0 = np.asarray(torque_start, dtype=np.float64)
    t1 = np.asarray(torque_end, dtype=np.float64)
    dq = np.asarray(delta_q, dtype=np.float64)
    same = t0 * t1 >= 0.0
    w_same = 0.5 * (t0 + t1) * dq
    with np.errstate(invalid="ignore", divide="ignore"):
        h = np.abs(t0) * np.abs(dq) / np.abs(t1 - t0)  # only used where t0 t1 < 0: t1 != t0
        w_cross = 0.5 * (np.abs(dq) - h) * t1 - 0.5 * h * t0
    return np.where(same, w_same, w_cross)


def step_work(torque_start: Any, torque_end: Any, delta_q: Any) -> np.ndarray:
    """Cost of one step, eq 103: ``sum_i |W_i|`` over the last axis [J]."""
    return np.sum(np.abs(joint_work(torque_start, torque_end, delta_q)), axis=-1)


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

    def __init__(self, arm: Any, joints=(1, 2, 3, 4), locked_wrist=(0.0, 0.0, 0.0)) -> None:
        import pinocchio as pin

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
        qf = q.reshape(-1, 4)
        vf = np.asarray(qd, dtype=np.float64).reshape(-1, 4)
        af = np.asarray(qdd, dtype=np.float64).reshape(-1, 4)
        out = np.empty((qf.shape[0], len(self.index)))
        rnea, model, data = self._pin.rnea, self.model, self.data
        qb, vb, ab = self._q, self._v, self._a
        qb[4:] = self.locked
        for k in range(qf.shape[0]):
            qb[:4] = qf[k]
            vb[:4] = vf[k]
            ab[:4] = af[k]
            out[k] = rnea(model, data, qb, vb, ab)[self.index]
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
    """

    time: np.ndarray
    wrist: np.ndarray
    swivel: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    torque: np.ndarray
    work: np.ndarray

    @property
    def total_work(self) -> float:
        """Sum of the step costs [J]."""
        return float(np.sum(self.work))


def _wrap(angle):
    return (np.asarray(angle) + math.pi) % (2.0 * math.pi) - math.pi


def _check_reach(arm: Any, wrist: np.ndarray) -> None:
    d = np.linalg.norm(wrist - np.asarray(arm.shoulder), axis=-1)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    bad = (d > (l1 + l2) * (1 + 1e-9)) | (d < abs(l1 - l2) * (1 - 1e-9))
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise UnreachableError(
            f"wrist sample {k} at {d[k]:.6g} m from the shoulder is out of reach: it must lie in "
            f"[{abs(l1 - l2):.6g}, {l1 + l2:.6g}] m (after smoothing; {int(bad.sum())} sample(s) "
            "out of reach)."
        )


def initial_state(
    arm: Any, smoothed: SmoothedTrajectory, swivel: float, dynamics: LockedWristDynamics
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles, velocities and accelerations at the first sample.

    The wrist path near ``t_0`` is ``W(t0 + s) = W + s W' + s^2 W''/2`` (from the
    filter); the joint trajectory at the constant swivel angle is differentiated by
    central differences with ``s = +-dt``.

    Returns:
        ``(q (4,), qd (4,), qdd (4,))``.
    """
    dt = float(smoothed.time[1] - smoothed.time[0])
    w, wd, wdd = smoothed.position[0], smoothed.velocity[0], smoothed.acceleration[0]
    pts = np.stack([w - dt * wd + 0.5 * dt * dt * wdd, w, w + dt * wd + 0.5 * dt * dt * wdd])
    q = np.asarray(arm.inverse(pts, np.full(3, swivel)))[:, :4]
    q_minus, q0, q_plus = _unwrap_to(q[0], q[1]), q[1], _unwrap_to(q[2], q[1])
    return q0, (q_plus - q_minus) / (2 * dt), (q_plus - 2 * q0 + q_minus) / (dt * dt)


def _unwrap_to(q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """``q`` shifted by multiples of 2 pi to lie within pi of ``ref``."""
    return ref + _wrap(q - ref)


def _grid(intervals, resolution: float) -> np.ndarray:
    pieces = []
    for low, high in intervals:
        n = max(int(math.ceil((high - low) / resolution)), 1)
        pieces.append(np.linspace(low, high, n + 1))
    return np.concatenate(pieces) if pieces else np.empty(0)


class _Stepper:
    """One greedy step of Criterion II, with buffers reused across steps."""

    def __init__(self, arm: Any, config: CriterionTwoConfig) -> None:
        self.arm = arm
        self.config = config
        self.dynamics = LockedWristDynamics(arm, config.joints, config.locked_wrist)
        self.sel = self.dynamics.index

    def evaluate(self, wrist, swivels, q_prev, qd_prev, tau_prev, dt):
        """Cost, q, qd, qdd, tau for candidate swivel angles ``(N,)``."""
        swivels = np.atleast_1d(swivels)
        q = np.asarray(self.arm.inverse(np.broadcast_to(wrist, swivels.shape + (3,)), swivels))
        q = q[..., :4]
        q = q_prev + _wrap(q - q_prev)  # no artificial 2 pi jumps in dq
        qd = (q - q_prev) / dt
        qdd = (qd - qd_prev) / dt
        tau = self.dynamics.torques(q, qd, qdd)
        cost = step_work(tau_prev, tau, (q - q_prev)[..., self.sel])
        return cost, q, qd, qdd, tau

    def step(self, wrist, q_prev, qd_prev, tau_prev, dt, index: int):
        try:
            intervals = self.arm.feasible_swivel(wrist)
        except UnreachableError as exc:
            raise UnreachableError(f"wrist sample {index}: {exc}") from None
        grid = _grid(intervals, self.config.resolution)
        if grid.size == 0:
            raise JointLimitError(
                f"wrist sample {index} at {np.round(wrist, 4).tolist()} m has no swivel angle "
                "inside the joint limits."
            )
        cost, q, qd, qdd, tau = self.evaluate(wrist, grid, q_prev, qd_prev, tau_prev, dt)
        best = int(np.argmin(cost))
        low, high = _cell(grid, best, intervals)
        phi = float(grid[best])
        if high > low:
            from scipy.optimize import minimize_scalar

            res = minimize_scalar(
                lambda x: float(self.evaluate(wrist, x, q_prev, qd_prev, tau_prev, dt)[0][0]),
                bounds=(low, high), method="bounded",
                options={"xatol": self.config.refine_tolerance},
            )
            if res.fun < cost[best]:
                phi = float(res.x)
                c, q1, qd1, qdd1, tau1 = self.evaluate(wrist, phi, q_prev, qd_prev, tau_prev, dt)
                return phi, float(c[0]), q1[0], qd1[0], qdd1[0], tau1[0]
        return phi, float(cost[best]), q[best], qd[best], qdd[best], tau[best]


def _cell(grid: np.ndarray, best: int, intervals) -> tuple[float, float]:
    """The grid cell around ``grid[best]``, clipped to its feasible interval."""
    phi = grid[best]
    for low, high in intervals:
        if low - 1e-12 <= phi <= high + 1e-12:
            lo = grid[best - 1] if best > 0 and grid[best - 1] >= low else phi
            hi = grid[best + 1] if best + 1 < len(grid) and grid[best + 1] <= high else phi
            return float(max(lo, low)), float(min(hi, high))
    return float(phi), float(phi)


def criterion_two(
    arm: Any,
    time: Any,
    wrist: Any,
    initial_swivel: float,
    *,
    config: CriterionTwoConfig | None = None,
) -> CriterionTwoResult:
    """Criterion II along a wrist trajectory, greedily step by step (eqs 100-103).

    Args:
        arm: an :class:`armposture.Arm`.
        time: time stamps, shape ``(frames,)`` [s], strictly increasing (uniform for
            the Savitzky-Golay and Butterworth filters).
        wrist: wrist centres, shape ``(frames, 3)`` [m], base frame.
        initial_swivel: swivel angle at the first sample [rad].
        config: parameters; default ``criteria/criterion_two.toml``.

    Returns:
        A :class:`CriterionTwoResult`.

    Raises:
        TrajectoryError: time stamps not increasing (or not uniform for a filter),
            too few samples.
        NonFiniteError: NaN gaps in the wrist trajectory.
        UnreachableError: a (smoothed) wrist sample out of reach.
        JointLimitError: a wrist sample with no feasible swivel angle, or an initial
            swivel angle outside the feasible set of the first sample.
    """
    config = config or load_criterion_two()
    w = as_vectors(wrist, "wrist", finite=False)
    if w.ndim != 2:
        raise InputError(f"wrist must have shape (frames, 3), got {w.shape}.")
    check_time(time, w.shape[0])
    smoothed = smooth_trajectory(time, w, config)
    _check_reach(arm, smoothed.position)
    phi0 = float(as_array(initial_swivel, "initial_swivel"))
    intervals = arm.feasible_swivel(smoothed.position[0])
    if not any(low - 1e-9 <= phi0 <= high + 1e-9 for low, high in intervals):
        raise JointLimitError(
            f"initial swivel angle {phi0:.4f} rad is outside the feasible set "
            f"{[(round(a, 4), round(b, 4)) for a, b in intervals]} of the first wrist sample."
        )
    stepper = _Stepper(arm, config)
    frames = w.shape[0]
    q0, qd0, qdd0 = initial_state(arm, smoothed, phi0, stepper.dynamics)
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
        phi, c, q, qd, qdd, tau = stepper.step(smoothed.position[k + 1], qs[k], qds[k], taus[k],
                                               dt, k + 1)
        swivel[k + 1], work[k] = phi, c
        qs[k + 1], qds[k + 1], qdds[k + 1], taus[k + 1] = q, qd, qdd, tau
    return CriterionTwoResult(t, smoothed.position, swivel, stepper.dynamics.full(qs), qds, qdds,
                              taus, work)
