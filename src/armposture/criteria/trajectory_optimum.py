"""Beyond the paper: Criterion II over the whole trajectory instead of step by step.

Paper 004 (after Kang et al. 2005) minimises the absolute joint work of each step
given the previous step's choice: a greedy policy. Here the sum of the same step
costs (eq 103) over the whole trajectory is minimised at once, with casadi and
IPOPT:

* decision variables: joints 1-4 at every sample after the first (the first
  sample's angles, velocities and torques are those of the greedy solution, so
  both start from the same state);
* constraints: the wrist centre (:class:`SymbolicArm.frame_position`, the arm's
  kinematics in casadi) on the smoothed wrist sample, and the joint limits;
* velocities and accelerations: the same backward differences as the greedy
  search; torques: the casadi RNEA (:mod:`~armposture.criteria.symbolic_dynamics`,
  checked against Pinocchio to 1e-9 N m);
* cost: ``sum_k sum_i |W_i|``, with eqs 101-102 written as one expression,
  ``|W_i| = |dq| (|a| + |b| - 2 max(0, -ab) / (|a| + |b|)) / 2`` for the torques
  ``a = T_k``, ``b = T_k+1`` (both branches of eq 102 give this; at a zero of the
  torque they meet). IPOPT needs derivatives, so ``|x|`` is replaced by
  ``sqrt(x^2 + eps^2)`` and ``max(0, x)`` by ``(x + sqrt(x^2 + eps^4))/2``, with
  small ``eps`` (:data:`SMOOTHING_STAGES`); the answer is then **re-evaluated
  with the exact eqs 101-103 and Pinocchio's RNEA**, so the reported totals of
  both methods are the same exact cost.

IPOPT starts from the greedy solution and finds a local optimum of the smoothed
problem: not worse than the greedy start in the smoothed cost (both values are
returned). In the exact cost it can be slightly worse than the greedy answer
(measured: up to 0.7 % on simulated reaches, where the greedy answer already sits
in the kinks of the exact cost, ``dq_i = 0`` or a torque zero) or clearly better
(up to 9 %); both exact totals are returned and reported as measured. Smaller
smoothing made IPOPT slower and less reliable (iteration limit reached, exact cost
higher), hence one stage at ``(1e-2 N m, 1e-3 rad)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ArmPostureError
from ..kinematics.angles import wrap_angle_closed_below
from .config import CriterionTwoConfig, load_criterion_two
from .criterion_two import CriterionTwoResult, LockedWristDynamics, criterion_two, step_work
from .symbolic_dynamics import SymbolicArm

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["TrajectoryOptimum", "trajectory_optimum", "path_costs"]

#: Smoothing of |x| in the IPOPT cost: (torque [N m], joint step [rad]) per stage of a
#: continuation; each stage starts from the previous answer (the first from the greedy
#: one). One stage: on a 51-sample reach, a second stage at (1e-2, 1e-4) took three
#: times the iterations and changed the exact cost by 0.07 %.
SMOOTHING_STAGES: tuple[tuple[float, float], ...] = ((1e-2, 1e-3),)


@dataclass
class TrajectoryOptimum:
    """Criterion II optimised over the whole trajectory, next to the greedy answer.

    Attributes:
        greedy: the per-step answer (:func:`criterion_two`).
        swivel: optimal swivel angles, shape ``(frames,)`` [rad].
        q: joint angles, shape ``(frames, 7)`` [rad].
        work: exact step costs (eq 103 with Pinocchio torques), ``(frames - 1,)`` [J].
        greedy_work: the greedy step costs, recomputed the same way, ``(frames - 1,)``.
        solver_status: IPOPT's return status of the last stage.
        iterations: IPOPT iterations, summed over the smoothing stages.
        max_wrist_error: largest distance of the optimum's wrist from the samples [m].
        smoothed_cost: IPOPT's objective (the smoothed cost of the last stage) at the
            optimum [J].
        greedy_smoothed_cost: the same objective at the greedy answer [J].
    """

    greedy: CriterionTwoResult
    swivel: np.ndarray
    q: np.ndarray
    work: np.ndarray
    greedy_work: np.ndarray
    solver_status: str
    iterations: int
    max_wrist_error: float
    smoothed_cost: float = float("nan")
    greedy_smoothed_cost: float = float("nan")

    @property
    def total_work(self) -> float:
        """Exact total absolute work of the trajectory optimum [J]."""
        return float(self.work.sum())

    @property
    def greedy_total_work(self) -> float:
        """Exact total absolute work of the greedy answer [J]."""
        return float(self.greedy_work.sum())

    def swivel_difference(self) -> np.ndarray:
        """Optimum minus greedy swivel angle, wrapped to ``[-pi, pi)``, ``(frames,)`` [rad].

        (:func:`~armposture.kinematics.wrap_angle_closed_below`: the stored reference
        numbers keep the bits of this convention.)
        """
        return wrap_angle_closed_below(self.swivel - self.greedy.swivel)


def path_costs(
    time: np.ndarray, q4: np.ndarray, qd0: np.ndarray, tau0: np.ndarray,
    dynamics: LockedWristDynamics,
) -> tuple[np.ndarray, np.ndarray]:
    """Exact step costs (eqs 101-103, Pinocchio RNEA) of a joint path.

    Velocities and accelerations are the backward differences of
    :mod:`~armposture.criteria.criterion_two`; the first sample's velocity and torque
    are given (the common initial state).

    Args:
        time: shape ``(frames,)`` [s].
        q4: joints 1-4, shape ``(frames, 4)`` [rad].
        qd0: velocity at the first sample, shape ``(4,)`` [rad/s].
        tau0: torques at the first sample, shape ``(n,)`` [N m].
        dynamics: the locked-wrist RNEA.

    Returns:
        ``(costs (frames - 1,) [J], torques (frames, n) [N m])``.

    Raises:
        InputError, ShapeError, NonFiniteError, TrajectoryError: an argument of the
            wrong type, shape or value (the message names it).
    """
    from .._validation import as_array, as_vectors, check_instance
    from ..exceptions import ShapeError, TrajectoryError

    check_instance(dynamics, "dynamics", LockedWristDynamics)
    time = as_array(time, "time")
    if time.ndim != 1 or time.size < 2 or not np.all(np.diff(time) > 0):
        raise TrajectoryError(f"time must be strictly increasing, shape (frames,) with "
                              f"frames >= 2 [s], got shape {time.shape}.")
    q4 = as_vectors(q4, "q4", 4)
    qd0 = as_vectors(qd0, "qd0", 4)
    tau0 = as_array(tau0, "tau0")
    if q4.shape != (time.size, 4) or qd0.shape != (4,) or tau0.shape != (len(dynamics.index),):
        raise ShapeError(f"with {time.size} samples in time, q4 must have shape "
                         f"({time.size}, 4), qd0 (4,) and tau0 ({len(dynamics.index)},); "
                         f"got {q4.shape}, {qd0.shape}, {tau0.shape}.")
    dt = np.diff(time)
    qd = np.empty_like(q4)
    qd[0] = qd0
    qd[1:] = np.diff(q4, axis=0) / dt[:, None]
    qdd = np.empty_like(q4)
    qdd[1:] = np.diff(qd, axis=0) / dt[:, None]
    tau = np.empty((q4.shape[0], len(dynamics.index)))
    tau[0] = tau0
    tau[1:] = dynamics.torques(q4[1:], qd[1:], qdd[1:])
    dq = np.diff(q4, axis=0)[:, dynamics.index]
    return step_work(tau[:-1], tau[1:], dq), tau


def trajectory_optimum(
    arm: Arm,
    time: Any,
    wrist: Any,
    initial_swivel: float,
    *,
    config: CriterionTwoConfig | None = None,
    greedy: CriterionTwoResult | None = None,
    max_iter: int = 1000,
    tol: float = 1e-8,
    verbose: bool = False,
) -> TrajectoryOptimum:
    """Minimise the total absolute joint work of a trajectory with IPOPT.

    Args:
        arm: an :class:`armposture.Arm`.
        time: time stamps, shape ``(frames,)`` [s].
        wrist: wrist centres, shape ``(frames, 3)`` [m].
        initial_swivel: swivel angle at the first sample [rad].
        config: Criterion II parameters (filter, joints, locked wrist).
        greedy: an already computed :func:`criterion_two` answer for the same input
            (computed if None); it is the initial guess and the comparison.
        max_iter: IPOPT iteration limit.
        tol: IPOPT tolerance.
        verbose: print IPOPT's log.

    Returns:
        A :class:`TrajectoryOptimum`.

    Raises:
        ArmPostureError: IPOPT fails without a usable point (the message gives its
            status).
    """
    import casadi as ca

    from .._validation import as_flag, as_float, as_int, check_instance

    if config is not None:
        check_instance(config, "config", CriterionTwoConfig)
    if greedy is not None:
        check_instance(greedy, "greedy", CriterionTwoResult)
    max_iter = as_int(max_iter, "max_iter", low=1, high=1_000_000)
    tol = as_float(tol, "tol", low=0.0, low_open=True)
    verbose = as_flag(verbose, "verbose")
    config = config or load_criterion_two()
    greedy = greedy or criterion_two(arm, time, wrist, initial_swivel, config=config)
    t = greedy.time
    target = greedy.wrist
    frames = t.shape[0]
    dyn = LockedWristDynamics(arm, config.joints, config.locked_wrist)
    sym = SymbolicArm(arm.model, frame="wrist")
    frame_position = sym.frame_position
    if frame_position is None:  # SymbolicArm raises first for a model without "wrist"
        raise ArmPostureError("the arm's model has no wrist frame.")
    sel = [j - 1 for j in config.joints]
    locked = ca.DM(np.asarray(config.locked_wrist))
    zeros3 = ca.DM.zeros(3)

    n_var = frames - 1
    x = ca.SX.sym("x", 4 * n_var)
    eps = ca.SX.sym("eps", 2)
    eps_t2, eps_a2 = eps[0] ** 2, eps[1] ** 2
    q_all = [ca.DM(greedy.q[0, :4])] + [x[4 * k: 4 * k + 4] for k in range(n_var)]
    qd_prev: Any = ca.DM(greedy.qd[0])
    tau_prev: Any = ca.DM(greedy.torque[0])
    cost: Any = 0
    g: list[Any] = []
    for k in range(1, frames):
        dt = float(t[k] - t[k - 1])
        qk = q_all[k]
        qd = (qk - q_all[k - 1]) / dt
        qdd = (qd - qd_prev) / dt
        tau_full = sym.rnea(ca.vertcat(qk, locked), ca.vertcat(qd, zeros3),
                            ca.vertcat(qdd, zeros3))
        tau = ca.vertcat(*[tau_full[i] for i in sel])
        dq = ca.vertcat(*[qk[i] - q_all[k - 1][i] for i in sel])
        a, b = tau_prev, tau
        abs_a = ca.sqrt(a * a + eps_t2)
        abs_b = ca.sqrt(b * b + eps_t2)
        neg = -a * b
        pos_part = 0.5 * (neg + ca.sqrt(neg * neg + eps_t2 * eps_t2))
        gfun = abs_a + abs_b - 2.0 * pos_part / (abs_a + abs_b)
        abs_dq = ca.sqrt(dq * dq + eps_a2)
        cost = cost + ca.sum1(0.5 * abs_dq * gfun)
        g.append(frame_position(ca.vertcat(qk, locked)) - ca.DM(target[k]))
        qd_prev, tau_prev = qd, tau
    nlp = {"x": x, "p": eps, "f": cost, "g": ca.vertcat(*g)}
    opts: dict[str, Any] = {
        "ipopt.max_iter": max_iter,
        "ipopt.tol": tol,
        "ipopt.print_level": 5 if verbose else 0,
        "print_time": verbose,
        "ipopt.sb": "yes",
    }
    solver = ca.nlpsol("criterion_two_trajectory", "ipopt", nlp, opts)
    lower = np.asarray(arm.lower_limits, dtype=float)[:4]
    upper = np.asarray(arm.upper_limits, dtype=float)[:4]
    x_opt = greedy.q[1:, :4].reshape(-1)
    x_greedy = x_opt.copy()
    objective = ca.Function("objective", [x, eps], [cost])
    iterations = 0
    for stage in SMOOTHING_STAGES:
        sol = solver(x0=x_opt, p=list(stage), lbx=np.tile(lower, n_var),
                     ubx=np.tile(upper, n_var), lbg=0.0, ubg=0.0)
        stats = solver.stats()
        status = str(stats.get("return_status", "unknown"))
        iterations += int(stats.get("iter_count", 0))
        if not stats.get("success", False) and status not in (
            "Maximum_Iterations_Exceeded",
            "Solved_To_Acceptable_Level",
            "Search_Direction_Becomes_Too_Small",
        ):
            raise ArmPostureError(f"IPOPT failed on the trajectory optimum: {status}.")
        x_opt = np.asarray(sol["x"]).reshape(-1)
    q4 = np.vstack([greedy.q[0, :4], x_opt.reshape(n_var, 4)])
    q = dyn.full(q4)
    wrist_err = max(
        float(np.linalg.norm(np.asarray(frame_position(qk)).ravel() - target[k]))
        for k, qk in enumerate(q)
    )
    work, _ = path_costs(t, q4, greedy.qd[0], greedy.torque[0], dyn)
    greedy_work, _ = path_costs(t, greedy.q[:, :4], greedy.qd[0], greedy.torque[0], dyn)
    swivel = np.asarray(arm.swivel(q), dtype=float)
    last = list(SMOOTHING_STAGES[-1])
    return TrajectoryOptimum(greedy, swivel, q, work, greedy_work, status, iterations,
                             wrist_err, float(objective(x_opt, last)),
                             float(objective(x_greedy, last)))
