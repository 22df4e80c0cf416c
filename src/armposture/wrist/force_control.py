"""Direct force control of the InMotion3 PS axis (paper 001, eqs 2-5) in closed loop.

Sign convention. Eq 1 reads ``B q'' + b q' + g(q) + J^T F_int = tau``: ``F_int``
(and the sensor's ``F_sens`` in eq 2) is the wrench of the robot **on the user**.
Here every torque is expressed as the user's torque on the PS axis,
``tau_user = -(J^T F_sens)_PS`` (positive accelerates ``q_PS``), which is what
the load cell measures through eq 6 up to the sign of the sensor frame; Table I
reports magnitudes. In these terms eq 5 with ``F_d = 0`` is::

    tau_motor = b_hat q' + g_hat sin q + (B_hat K_P - 1) tau_user

and the closed loop with the PS dynamics ``B q'' + b q' + g sin q = tau_motor +
tau_user`` gives::

    tau_user = B/(B_hat K_P) q'' + (b - b_hat)/(B_hat K_P) q' + (g - g_hat)/(B_hat K_P) sin q

so with perfect estimates the user feels a free body of inertia ``M = 1/K_P``
(eq 3): 0.004 kg m^2 for ``K_P = 250 kg^-1 m^-2``, -67 % of ``B_PS = 0.012``
(the paper measured 0.0037, -70 %; the simulated sampled loop gives about 5 %
more than eq 3, not less, so the gap to 0.0037 is not explained here). An
overestimated friction (``b_hat > b``) gives the negative perceived friction the
paper reports (-0.002 N m s/rad). The residual torque ``tau_0`` of the robot
(:class:`~armposture.wrist.inmotion3.PSAxisParameters` ``offset``) is not in
eq 5: it is felt whole under MO and GC and as ``tau_0 / (B_hat K_P)`` under FC,
with its sign whether it is a torque of the mechanism or a load-cell offset
(:func:`eq7_fit_prediction`; the paper's negative ``tau_0`` under FC is not explained).

Conditions of Table I: MO (motors off, ``tau_motor = 0``), GC (gravity
compensation only, ``tau_motor = g_hat sin q``), FC1-FC4 (eq 5 with
``K_P = 150, 200, 250, 300``).

The closed-loop simulation (:func:`simulate_ps_axis`) integrates the PS axis
with a semi-implicit Euler step at ``control_rate * substeps`` (2 kHz), the
controller sampling the load cell and the encoder at ``control_rate`` (200 Hz,
as the robot) and applying its torque with a zero-order hold after
``delay_steps`` samples. The user is an impedance that tracks a planned PS
trajectory (:class:`HumanImpedance`); its torque is what the load cell measures.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .._validation import (
    CheckedFields,
    NonNegative,
    PositiveOrNone,
    Text,
    as_array,
    as_flag,
    as_float,
)
from ..exceptions import InputError, TrajectoryError
from .inmotion3 import CONTROL_RATE, PAPER_PS_AXIS, PSAxisParameters

__all__ = [
    "Condition",
    "MO",
    "GC",
    "FC1",
    "FC2",
    "FC3",
    "FC4",
    "TABLE_I_CONDITIONS",
    "HumanImpedance",
    "UnmodelledFriction",
    "PSSimulation",
    "control_torque",
    "perceived_dynamics",
    "perceived_inertia_theory",
    "perceived_impedance_with_latency",
    "eq7_fit_prediction",
    "simulate_ps_axis",
]


@dataclass(frozen=True)
class Condition(CheckedFields):
    """A control condition of Table I.

    Attributes:
        name: ``"MO"``, ``"GC"``, ``"FC1"``...
        gravity_compensation: whether the motor adds ``g_hat sin q``.
        force_gain: ``K_P`` of eq 5 [1/(kg m^2)], or None without force control.
    """

    name: Text
    gravity_compensation: bool
    force_gain: PositiveOrNone = None

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "gravity_compensation",
                           as_flag(self.gravity_compensation, "Condition.gravity_compensation"))


MO = Condition("MO", gravity_compensation=False)
GC = Condition("GC", gravity_compensation=True)
FC1 = Condition("FC1", True, 150.0)
FC2 = Condition("FC2", True, 200.0)
FC3 = Condition("FC3", True, 250.0)
FC4 = Condition("FC4", True, 300.0)
#: The six rows of Table I of paper 001.
TABLE_I_CONDITIONS: tuple[Condition, ...] = (MO, GC, FC1, FC2, FC3, FC4)


def control_torque(
    condition: Condition,
    q,
    qd,
    tau_user_measured,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
) -> np.ndarray:
    """PS motor torque of a condition (eq 5 for force control) [N m].

    Args:
        condition: MO, GC or FC.
        q: measured PS angle [rad], shape ``(...)``.
        qd: measured PS velocity [rad/s], shape ``(...)``.
        tau_user_measured: user's torque on the PS axis from the load cell
            (eq 6) [N m], shape ``(...)``.
        estimates: ``B_hat, b_hat, g_hat`` used by the controller.

    Returns:
        Motor torque [N m], broadcast shape.
    """
    q, qd, tau = np.asarray(q, float), np.asarray(qd, float), np.asarray(tau_user_measured, float)
    out = np.zeros(np.broadcast_shapes(q.shape, qd.shape, tau.shape))
    if condition.gravity_compensation:
        out = out + estimates.gravity * np.sin(q)
    if condition.force_gain is not None:
        out = out + estimates.damping * qd + (estimates.inertia * condition.force_gain - 1.0) * tau
    return out


def perceived_dynamics(
    condition: Condition,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
) -> PSAxisParameters:
    """Continuous-time dynamics the user feels on the PS axis under a condition.

    ``tau_user = B' q'' + b' q' + g' sin q + tau_0'`` with (MO) ``B, b, g, tau_0``;
    (GC) ``B, b, g - g_hat, tau_0``; (FC) ``(B, b - b_hat, g - g_hat, tau_0) /
    (B_hat K_P)`` (``tau_0`` is never compensated: eq 5 has no such term).

    Args:
        condition: MO, GC or FC.
        robot: the true PS dynamics.
        estimates: the controller's estimates.

    Returns:
        The perceived ``PSAxisParameters``.
    """
    if condition.force_gain is None:
        g = robot.gravity - (estimates.gravity if condition.gravity_compensation else 0.0)
        return replace(robot, gravity=g)
    k = estimates.inertia * condition.force_gain
    return PSAxisParameters(
        inertia=robot.inertia / k,
        damping=(robot.damping - estimates.damping) / k,
        gravity=(robot.gravity - estimates.gravity) / k,
        offset=robot.offset / k,
    )


def eq7_fit_prediction(
    condition: Condition,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
    *,
    sensor_offset: float = 0.0,
    controller_sign: float = 1.0,
) -> PSAxisParameters:
    """What the load cell reads under a condition, as eq 7's regression would fit it.

    Linear, continuous-time analysis of eq 5 (``F_d = 0``) with the two places a
    constant can sit and the sign the controller gives the reading. The load cell
    reads ``r = u + s`` (``u`` the user's torque, ``s`` = ``sensor_offset``); the
    robot carries ``c`` = ``robot.offset``; the controller feeds back
    ``(B_hat K_P - 1) kappa r`` with ``kappa`` = ``controller_sign``. Then
    ``D u = B q'' + (b - b_hat) q' + (g - g_hat) sin q + c - kappa (B_hat K_P - 1) s``
    with ``D = 1 + kappa (B_hat K_P - 1)``, and the reading is::

        r = (B q'' + (b - b_hat) q' + (g - g_hat) sin q + c + s) / D

    The intercept ``(c + s) / D`` has the sign of the GC intercept ``c + s``
    whenever the felt inertia ``B / D`` is positive: no placement of ``tau_0``
    (mechanism or load cell) and no sign convention of the reading turns
    ``+0.219 / 3`` into a negative ``tau_0`` while keeping a positive perceived
    inertia (a reading of the opposite sign flips all three coefficients of eq 7
    together; ``kappa = -1`` gives ``D = 2 - B_hat K_P = -1`` at ``K_P = 250``,
    a negative inertia, an unstable loop with the user).

    Args:
        condition: MO, GC or FC.
        robot: true PS dynamics (``offset`` = ``c``).
        estimates: the controller's estimates.
        sensor_offset: constant offset ``s`` of the load cell [N m].
        controller_sign: ``kappa``, 1 or -1.

    Returns:
        The coefficients of the reading: ``inertia`` = ``B / D``, ``damping``,
        ``gravity`` and ``offset`` = ``(c + s) / D`` (under MO and GC ``D = 1``).

    Raises:
        InputError: ``controller_sign`` not 1 or -1, or ``D = 0``.
    """
    if controller_sign not in (1.0, -1.0):
        raise InputError(f"controller_sign must be 1 or -1, got {controller_sign}.")
    g = robot.gravity - (estimates.gravity if condition.gravity_compensation else 0.0)
    if condition.force_gain is None:
        return PSAxisParameters(robot.inertia, robot.damping, g, robot.offset + sensor_offset)
    d = 1.0 + controller_sign * (estimates.inertia * condition.force_gain - 1.0)
    if d == 0.0:
        raise InputError("controller_sign=-1 with B_hat K_P = 2 leaves the loop undefined "
                         "(D = 0).")
    return PSAxisParameters(
        inertia=robot.inertia / d,
        damping=(robot.damping - estimates.damping) / d,
        gravity=g / d,
        offset=(robot.offset + sensor_offset) / d,
    )


def perceived_inertia_theory(
    force_gain: float, robot_inertia: float = 0.012, estimated_inertia: float | None = None
) -> float:
    """Eq 3: perceived inertia ``B / (B_hat K_P)`` [kg m^2] (``1/K_P`` if ``B_hat = B``).

    Args:
        force_gain: ``K_P`` [1/(kg m^2)].
        robot_inertia: true ``B_PS`` [kg m^2].
        estimated_inertia: ``B_hat`` [kg m^2] (default: the true value).

    Returns:
        Perceived inertia [kg m^2].
    """
    force_gain = as_float(force_gain, "force_gain", unit="1/(kg m^2)")
    if force_gain == 0.0:
        raise InputError("force_gain must be non-zero (K_P = 0 is no force control), got 0.")
    robot_inertia = as_float(robot_inertia, "robot_inertia", low=0.0, low_open=True,
                             unit="kg m^2")
    b_hat = (robot_inertia if estimated_inertia is None
             else as_float(estimated_inertia, "estimated_inertia", low=0.0, low_open=True,
                           unit="kg m^2"))
    return robot_inertia / (b_hat * force_gain)


def perceived_impedance_with_latency(
    omega,
    condition: Condition,
    latency: float,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
) -> np.ndarray:
    """Impedance ``Z = tau_user / q`` felt at ``omega``, linearised, with controller latency.

    Eq 3 extended with the controller's latency ``tau`` (delay plus half a
    zero-order-hold period), modelled as ``exp(-s tau)`` on the motor torque::

        Z(s) = (B s^2 + b s + g - (b_hat s + g_hat) e^{-s tau}) / (1 + (B_hat K_P - 1) e^{-s tau})

    (the gravity and friction compensation terms present only under GC/FC).
    ``-Re Z / omega^2`` is the inertia a regression like eq 7 sees; at
    ``tau = 0`` it is eq 3's ``B / (B_hat K_P)``.

    Args:
        omega: angular frequencies [rad/s], shape ``(...)``.
        condition: MO, GC or FC.
        latency: ``tau`` [s] (``(delay_steps + 1/2) / rate``).
        robot: true PS dynamics.
        estimates: controller's estimates.

    Returns:
        Complex impedance [N m/rad], shape ``(...)``.
    """
    s = 1j * np.asarray(omega, float)
    e = np.exp(-s * latency)
    comp: float | np.ndarray = 0.0
    if condition.gravity_compensation:
        comp = comp + estimates.gravity
    gain: float | np.ndarray = 1.0
    if condition.force_gain is not None:
        comp = comp + estimates.damping * s
        gain = 1.0 + (estimates.inertia * condition.force_gain - 1.0) * e
    return (robot.inertia * s**2 + robot.damping * s + robot.gravity - comp * e) / gain


@dataclass(frozen=True)
class UnmodelledFriction:
    """Friction of the simulated robot that the identified model (eq 7) does not have.

    ``tau_f = (F_c + (F_s - F_c) exp(-(q'/v_s)^2)) tanh(q'/v_eps)``: Coulomb
    friction ``F_c`` with a Stribeck peak ``F_s`` at rest, smoothed over
    ``v_eps`` so that the integration stays stable. Used only to test how the
    identification copes with friction it does not model.

    Attributes:
        coulomb: ``F_c`` [N m].
        static: ``F_s`` [N m] (``>= F_c``; equal: no Stribeck effect).
        stribeck_velocity: ``v_s`` [rad/s].
        smoothing_velocity: ``v_eps`` [rad/s].
    """

    coulomb: float = 0.0
    static: float = 0.0
    stribeck_velocity: float = 0.1
    smoothing_velocity: float = 0.01

    def __post_init__(self) -> None:
        if self.coulomb < 0 or self.static < 0:
            raise InputError(f"friction levels must be >= 0 [N m], got coulomb={self.coulomb}, "
                             f"static={self.static}.")
        if not (self.stribeck_velocity > 0 and self.smoothing_velocity > 0):
            raise InputError("stribeck_velocity and smoothing_velocity must be > 0 [rad/s].")

    def torque(self, qd) -> np.ndarray:
        """Friction torque opposing the velocity ``qd`` [rad/s], in N m (load sign)."""
        qd = np.asarray(qd, float)
        level = self.coulomb + (max(self.static, self.coulomb) - self.coulomb) * np.exp(
            -((qd / self.stribeck_velocity) ** 2))
        return level * np.tanh(qd / self.smoothing_velocity)


@dataclass(frozen=True)
class HumanImpedance(CheckedFields):
    """The user as an impedance tracking a planned PS trajectory.

    ``tau_user = K (q_plan - q) + D (q_plan' - q')``.

    Attributes:
        stiffness: ``K`` [N m/rad].
        damping: ``D`` [N m s/rad].
    """

    stiffness: NonNegative = 30.0
    damping: NonNegative = 1.0


@dataclass(frozen=True)
class PSSimulation:
    """Samples at the control rate of a closed-loop PS simulation.

    Attributes:
        t: time [s], shape ``(n,)``.
        q: PS angle [rad], shape ``(..., n)`` (true; the encoder adds noise).
        q_measured: encoder reading [rad], shape ``(..., n)``.
        qd: PS velocity [rad/s], shape ``(..., n)``.
        qdd: PS acceleration [rad/s^2], shape ``(..., n)``.
        tau_user: user's torque on the PS axis [N m], shape ``(..., n)``.
        tau_sensed: load-cell reading of it (noise, bias) [N m], ``(..., n)``.
        tau_motor: motor torque [N m], shape ``(..., n)``.
    """

    t: np.ndarray
    q: np.ndarray
    q_measured: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau_user: np.ndarray
    tau_sensed: np.ndarray
    tau_motor: np.ndarray


def simulate_ps_axis(
    q_plan,
    condition: Condition,
    *,
    control_rate: float = CONTROL_RATE,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
    human: HumanImpedance | None = None,
    substeps: int = 10,
    delay_steps: int = 1,
    sensor_noise: float = 0.0,
    sensor_bias=0.0,
    encoder_noise: float = 0.0,
    rng: np.random.Generator | None = None,
    load_torque=None,
    friction: UnmodelledFriction | None = None,
    sensor_noise_draws=None,
    controller_sign: float = 1.0,
) -> PSSimulation:
    """Closed-loop simulation of the PS axis with a user and a controller.

    Args:
        q_plan: the user's planned PS trajectory sampled at ``control_rate``
            [rad], shape ``(..., n)`` (leading axes are simulated together).
        condition: MO, GC or FC (Table I).
        control_rate: controller and sensor rate [Hz] (200 on the InMotion3).
        robot: true PS dynamics.
        estimates: controller's estimates (eq 2 hats).
        human: the user's impedance (default :class:`HumanImpedance`).
        substeps: integration steps per control period.
        delay_steps: control periods between a measurement and its torque.
        sensor_noise: SD of the load-cell torque noise [N m].
        sensor_bias: load-cell torque offset [N m], scalar or shape ``(...)``.
        encoder_noise: SD of the encoder noise [rad].
        rng: generator for the noise (required if any noise is non-zero).
        load_torque: extra load on the PS axis sampled at ``control_rate`` [N m],
            shape ``(..., n)`` like ``q_plan`` (e.g. the AA/FE coupling of
            :func:`~armposture.wrist.inmotion3.ps_coupling_torque`); the user must
            supply it, the controller does not know it. None: no extra load.
        friction: friction of the robot that the controller's model lacks
            (None: none). The robot's ``offset`` (``tau_0``) always acts.
        sensor_noise_draws: the load-cell noise itself [N m], broadcastable to the
            shape of ``q_plan`` (instead of ``sensor_noise``: several loads can then
            be simulated with the same noise; the draws of ``rng.normal(0, sd, (m, n))``
            with ``m`` the product of the leading axes reproduce ``sensor_noise=sd``).
        controller_sign: the sign the controller gives the load-cell reading in
            eq 5 (``1``: the reading is the user's torque, as eq 5 needs; ``-1``: the
            opposite convention, to test what a sign error would do).

    Returns:
        A :class:`PSSimulation`.

    Raises:
        TrajectoryError: if the plan has fewer than 3 samples.
    """
    plan = as_array(q_plan, "q_plan")
    if plan.ndim == 0 or plan.shape[-1] < 3:
        raise TrajectoryError(f"q_plan needs at least 3 samples, got shape {plan.shape}.")
    if controller_sign not in (1.0, -1.0):
        raise InputError(f"controller_sign must be 1 or -1, got {controller_sign}.")
    if sensor_noise and sensor_noise_draws is not None:
        raise InputError("give sensor_noise (an SD) or sensor_noise_draws (the noise), not both.")
    if (sensor_noise or encoder_noise) and rng is None:
        raise InputError("pass rng=numpy.random.default_rng(seed) when noise is non-zero.")
    human = human or HumanImpedance()
    n = plan.shape[-1]
    dt_c = 1.0 / control_rate
    dt = dt_c / substeps
    t = np.arange(n) * dt_c
    t_fine = np.arange((n - 1) * substeps + 1) * dt
    flat = plan.reshape(-1, n)
    m = flat.shape[0]
    plan_fine = np.stack([np.interp(t_fine, t, row) for row in flat])
    plan_vel = np.gradient(plan_fine, dt, axis=-1)
    bias = np.broadcast_to(np.asarray(sensor_bias, float), plan.shape[:-1]).reshape(m)
    if load_torque is None:
        load_fine = np.zeros((m, t_fine.size))
    else:
        lt = np.broadcast_to(as_array(load_torque, "load_torque"), plan.shape).reshape(m, n)
        load_fine = np.stack([np.interp(t_fine, t, row) for row in lt])

    def load(j: int, vel: np.ndarray) -> np.ndarray:
        out_ = robot.offset + load_fine[:, j]
        return out_ if friction is None else out_ + friction.torque(vel)

    # rng is not None whenever a noise is non-zero (checked above).
    enc = (rng.normal(0.0, encoder_noise, (m, n)) if encoder_noise and rng is not None
           else np.zeros((m, n)))
    if sensor_noise_draws is not None:
        sen = np.broadcast_to(as_array(sensor_noise_draws, "sensor_noise_draws"),
                              plan.shape).reshape(m, n)
    else:
        sen = (rng.normal(0.0, sensor_noise, (m, n)) if sensor_noise and rng is not None
               else np.zeros((m, n)))

    # Start at rest in static equilibrium: the user already holds the constant loads
    # (tau_0, the initial coupling torque) felt under this condition.
    felt = eq7_fit_prediction(condition, robot, estimates, controller_sign=controller_sign)
    scale = 1.0 if condition.force_gain is None else 1.0 / (
        1.0 + controller_sign * (estimates.inertia * condition.force_gain - 1.0))
    hold = felt.gravity * np.sin(plan_fine[:, 0]) + felt.offset + scale * load_fine[:, 0]
    q = plan_fine[:, 0] - hold / human.stiffness
    qd = np.zeros(m)
    out = {k: np.zeros((m, n)) for k in ("q", "qm", "qd", "qdd", "tu", "ts", "tm")}
    pending = [np.zeros(m) for _ in range(max(delay_steps, 0))]
    tau_m = np.zeros(m)
    q_prev_meas = q + enc[:, 0]
    for k in range(n):
        j = k * substeps
        tau_u = human.stiffness * (plan_fine[:, j] - q) + human.damping * (plan_vel[:, j] - qd)
        q_meas = q + enc[:, k]
        qd_meas = (q_meas - q_prev_meas) / dt_c if k else np.zeros(m)
        q_prev_meas = q_meas
        tau_meas = tau_u + sen[:, k] + bias
        command = control_torque(condition, q_meas, qd_meas, controller_sign * tau_meas,
                                 estimates)
        if pending:
            pending.append(command)
            tau_m = pending.pop(0)
        else:
            tau_m = command
        qdd = (tau_m + tau_u - robot.damping * qd - robot.gravity * np.sin(q)
               - load(j, qd)) / robot.inertia
        out["q"][:, k], out["qm"][:, k], out["qd"][:, k], out["qdd"][:, k] = q, q_meas, qd, qdd
        out["tu"][:, k], out["ts"][:, k], out["tm"][:, k] = tau_u, tau_meas, tau_m
        if k == n - 1:
            break
        for s in range(substeps):
            js = j + s
            tau_u = human.stiffness * (plan_fine[:, js] - q) + human.damping * (
                plan_vel[:, js] - qd
            )
            acc = (tau_m + tau_u - robot.damping * qd - robot.gravity * np.sin(q)
                   - load(js, qd)) / robot.inertia
            qd = qd + acc * dt
            q = q + qd * dt
    shape = plan.shape
    return PSSimulation(
        t=t,
        q=out["q"].reshape(shape),
        q_measured=out["qm"].reshape(shape),
        qd=out["qd"].reshape(shape),
        qdd=out["qdd"].reshape(shape),
        tau_user=out["tu"].reshape(shape),
        tau_sensed=out["ts"].reshape(shape),
        tau_motor=out["tm"].reshape(shape),
    )
