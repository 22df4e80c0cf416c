"""Identification of the PS-axis dynamics of the InMotion3 (paper 001, eqs 6-7).

Everything here runs on SIMULATED tests: the simulated robot's true parameters
are the paper's identified values, so the results are parameter-recovery tests
(:func:`recover_parameters`, :class:`ParameterRecovery`) -- how well the
procedure recovers parameters it is not told -- not an identification of the
real robot. :func:`recovery_robustness` repeats the recovery under more noise,
other loop latencies and friction the model of eq 7 does not have (Coulomb,
Stribeck).

Two procedures:

* **Gravity** (section III-B): the PS axis is held by a PD position loop at 10
  angles from -0.6 to +0.6 rad; the holding torque is regressed on
  ``sin(q_PS)``: ``tau = g_PS sin(q) + c``. The steady state of the PD-held axis
  is solved exactly; each hold's recorded torque carries a random scatter (SD
  0.05 N m: R^2 about 0.995, Fig 6 reports 0.98) and a stiction offset.
* **Inertia and friction** (section III-C, eq 7): with gravity compensated the
  user back-drives the axis with rapid oscillations; the load cell reads a
  six-axis wrench (with off-axis forces of 5 N and moments of 0.3 N m SD that
  load only the locked AA/FE axes), eq 6 maps it to the PS torque, which is
  regressed on velocity and acceleration:
  ``tau_sens = tau_0 + b_PS q' + B_PS q''``.

Signal processing: the encoder angle and the load-cell torque go through the
same zero-phase low-pass filter (Butterworth, ``filtfilt``) and the derivatives
of the filtered angle are central differences. Filtering both sides of the
linear relation with the same filter keeps the regression unbiased (a
Savitzky-Golay derivative and a Savitzky-Golay smoothing are different filters
and bias ``B`` by several percent).

Controller latency: the gravity compensation ``g_hat sin q`` is computed from a
sample and held (zero-order hold) for ``delay_steps`` + 1/2 periods on average,
which adds ``g_hat * latency`` of apparent viscous friction (0.017 N m s/rad at
200 Hz with one sample of delay, 31 % of ``b_PS``). Paper 001 does not mention
it; :func:`fit_inertia_friction` reports the raw regression and
:func:`identify_ps_axis` subtracts this known term (``latency_damping``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import (
    as_array,
    as_float,
    as_generator,
    as_int,
    as_int_list,
    check_instance,
)
from ..exceptions import DegenerateFitError, InputError, ShapeError
from .force_control import GC, Condition, HumanImpedance, UnmodelledFriction, simulate_ps_axis
from .inmotion3 import (
    CONTROL_RATE,
    PAPER_PS_AXIS,
    PSAxisParameters,
    handle_wrench_for_ps_torque,
    joint_torques_from_sensor_wrench,
)

__all__ = [
    "GravityFit",
    "InertiaFrictionFit",
    "PSIdentification",
    "fit_gravity",
    "fit_inertia_friction",
    "filtered_derivatives",
    "simulate_static_test",
    "backdriving_plan",
    "simulate_backdriven_test",
    "latency_damping",
    "identify_ps_axis",
    "ParameterRecovery",
    "recover_parameters",
    "ROBUSTNESS_CASES",
    "recovery_robustness",
]


@dataclass(frozen=True)
class GravityFit:
    """``tau = g sin(q) + offset`` (Fig 6).

    Attributes:
        gravity: slope ``g_PS`` [N m].
        offset: intercept [N m].
        r2: coefficient of determination.
    """

    gravity: float
    offset: float
    r2: float


@dataclass(frozen=True)
class InertiaFrictionFit:
    """Eq 7: ``tau = tau_0 + b q' + B q''``.

    Attributes:
        offset: ``tau_0`` [N m].
        damping: ``b_PS`` [N m s/rad].
        inertia: ``B_PS`` [kg m^2].
        r2: coefficient of determination.
    """

    offset: float
    damping: float
    inertia: float
    r2: float


def _ols(A: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, float]:
    if A.shape[0] <= A.shape[1]:
        raise DegenerateFitError(f"regression needs more than {A.shape[1]} samples, got {len(y)}.")
    if np.linalg.matrix_rank(A) < A.shape[1]:
        raise DegenerateFitError("regressors are collinear (no excitation); the fit is undefined.")
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    res = y - A @ coef
    ss = np.sum((y - y.mean()) ** 2)
    return coef, float(1.0 - np.sum(res**2) / ss) if ss > 0 else float("nan")


def fit_gravity(q_static, tau_static) -> GravityFit:
    """Linear regression of holding torque on ``sin(q)`` (section III-B).

    Args:
        q_static: held PS angles [rad], shape ``(n,)``.
        tau_static: holding torques [N m], shape ``(n,)``.

    Returns:
        A :class:`GravityFit`.
    """
    q = as_array(q_static, "q_static").ravel()
    tau = as_array(tau_static, "tau_static").ravel()
    if q.shape != tau.shape:
        raise ShapeError(f"q_static {q.shape} and tau_static {tau.shape} differ.")
    coef, r2 = _ols(np.c_[np.sin(q), np.ones_like(q)], tau)
    return GravityFit(gravity=float(coef[0]), offset=float(coef[1]), r2=r2)


def fit_inertia_friction(tau, qd, qdd) -> InertiaFrictionFit:
    """Multivariable regression of eq 7: ``tau = tau_0 + b qd + B qdd``.

    Args:
        tau: load-cell torque on the PS axis (eq 6) [N m], shape ``(n,)``.
        qd: PS velocity [rad/s], shape ``(n,)``.
        qdd: PS acceleration [rad/s^2], shape ``(n,)``.

    Returns:
        An :class:`InertiaFrictionFit`.
    """
    tau = as_array(tau, "tau").ravel()
    qd = as_array(qd, "qd").ravel()
    qdd = as_array(qdd, "qdd").ravel()
    if not tau.shape == qd.shape == qdd.shape:
        raise ShapeError(f"tau {tau.shape}, qd {qd.shape} and qdd {qdd.shape} must match.")
    coef, r2 = _ols(np.c_[np.ones_like(qd), qd, qdd], tau)
    return InertiaFrictionFit(float(coef[0]), float(coef[1]), float(coef[2]), r2)


def filtered_derivatives(
    q, tau, rate: float, *, cutoff: float = 8.0, order: int = 4
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Zero-phase low-pass of angle and torque, derivatives by central differences.

    Args:
        q: angle samples [rad], shape ``(..., n)``.
        tau: torque samples [N m], shape ``(..., n)``.
        rate: sampling rate [Hz].
        cutoff: low-pass cut-off [Hz].
        order: Butterworth order (applied forwards and backwards).

    Returns:
        ``(q_f, qd, qdd, tau_f)``, each shape ``(..., n)``.
    """
    from scipy.signal import butter, filtfilt

    rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
    cutoff = as_float(cutoff, "cutoff", low=0.0, low_open=True, high=rate / 2.0,
                      high_open=True, unit="Hz")
    order = as_int(order, "order", low=1)
    b, a = butter(order, cutoff / (rate / 2.0))
    q_f = filtfilt(b, a, as_array(q, "q"), axis=-1)
    tau_f = filtfilt(b, a, as_array(tau, "tau"), axis=-1)
    qd = np.gradient(q_f, 1.0 / rate, axis=-1)
    qdd = np.gradient(qd, 1.0 / rate, axis=-1)
    return q_f, qd, qdd, tau_f


def simulate_static_test(
    rng: np.random.Generator,
    *,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    positions=None,
    pd_stiffness: float = 40.0,
    torque_scatter: float = 0.05,
    static_friction: float = 0.05,
    encoder_noise: float = 1e-4,
) -> tuple[np.ndarray, np.ndarray]:
    """One gravity test: PD-held angles and recorded holding torques.

    Args:
        rng: random generator.
        robot: true PS dynamics.
        positions: commanded angles [rad] (default 10 from -0.6 to 0.6).
        pd_stiffness: proportional gain of the position loop [N m/rad].
        torque_scatter: SD of each hold's recorded torque [N m].
        static_friction: constant offset of the holds (all approached from
            below, so stiction adds the same sign) [N m]; it goes into the
            intercept, not the slope.
        encoder_noise: SD of the recorded angle [rad].

    Returns:
        ``(q_measured, tau_measured)``, each shape ``(n_positions,)``.
    """
    as_generator(rng, "rng")
    check_instance(robot, "robot", PSAxisParameters)
    pd_stiffness = as_float(pd_stiffness, "pd_stiffness", low=0.0, low_open=True, unit="N m/rad")
    torque_scatter = as_float(torque_scatter, "torque_scatter", low=0.0, unit="N m")
    static_friction = as_float(static_friction, "static_friction", low=0.0, unit="N m")
    encoder_noise = as_float(encoder_noise, "encoder_noise", low=0.0, unit="rad")
    q_ref = np.linspace(-0.6, 0.6, 10) if positions is None else as_array(positions, "positions")
    q = q_ref.copy()
    for _ in range(50):  # Newton on pd (q_ref - q) = g sin q + tau_0
        f = pd_stiffness * (q_ref - q) - robot.gravity * np.sin(q) - robot.offset
        q = q + f / (pd_stiffness + robot.gravity * np.cos(q))
    tau = pd_stiffness * (q_ref - q) + static_friction
    return (
        q + rng.normal(0.0, encoder_noise, q.shape),
        tau + rng.normal(0.0, torque_scatter, q.shape),
    )


def backdriving_plan(rng: np.random.Generator, duration: float, rate: float) -> np.ndarray:
    """Rapid oscillations a person imposes by hand: a random multi-sine, 0.8-3 Hz.

    Args:
        rng: random generator (amplitudes, frequencies, phases).
        duration: [s].
        rate: sampling rate [Hz].

    Returns:
        Planned PS angle [rad], shape ``(n,)``, starting and ending at rest.
    """
    as_generator(rng, "rng")
    duration = as_float(duration, "duration", low=0.0, low_open=True, unit="s")
    rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
    t = np.arange(0.0, duration, 1.0 / rate)
    freqs = rng.uniform(0.8, 3.0, 3)
    amps = rng.uniform(0.08, 0.2, 3)
    phases = rng.uniform(0, 2 * np.pi, 3)
    plan = np.sum(amps[:, None] * np.sin(2 * np.pi * freqs[:, None] * t + phases[:, None]), 0)
    ramp = np.clip(np.minimum(t, duration - t) / 1.0, 0.0, 1.0)
    # Smooth 1 s fade in and out: the minimum-jerk profile written out, not through
    # armposture.trajectories.minimum_jerk, because its ``6 * ramp**2`` rounds
    # differently from the shared ``6.0 * t * t``: the fitted parameters of
    # identify_ps_axis moved by up to 7e-14 relative (seed 0, 3 trials of 4 s).
    window = ramp**3 * (10 - 15 * ramp + 6 * ramp**2)
    return plan * window


def simulate_backdriven_test(
    rng: np.random.Generator,
    condition: Condition = GC,
    *,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
    duration: float = 10.0,
    rate: float = CONTROL_RATE,
    delay_steps: int = 1,
    sensor_noise: float = 0.01,
    sensor_bias: float | None = None,
    encoder_noise: float = 1e-4,
    human: HumanImpedance | None = None,
    friction: UnmodelledFriction | None = None,
):
    """One back-driving test (Fig 7 / Fig 9) in closed loop.

    Args:
        rng: random generator.
        condition: GC for section III-C, FC3 for section IV-A.
        robot: true PS dynamics.
        estimates: controller's estimates.
        duration: [s].
        rate: control and sampling rate [Hz].
        delay_steps: controller delay [samples].
        sensor_noise: load-cell noise SD [N m].
        sensor_bias: load-cell offset [N m] (default: random, SD 0.05).
        encoder_noise: [rad].
        human: the user's impedance.
        friction: friction of the simulated robot that eq 7 does not model.

    Returns:
        The :class:`~armposture.wrist.force_control.PSSimulation`.
    """
    as_generator(rng, "rng")
    check_instance(condition, "condition", Condition)
    check_instance(estimates, "estimates", PSAxisParameters)
    duration, rate, delay_steps, sensor_noise, encoder_noise = _check_loop(
        robot, duration, rate, delay_steps, sensor_noise, encoder_noise, friction)
    if human is not None:
        check_instance(human, "human", HumanImpedance)
    if sensor_bias is not None:
        sensor_bias = as_float(sensor_bias, "sensor_bias", unit="N m")
    bias = rng.normal(0.0, 0.05) if sensor_bias is None else sensor_bias
    return simulate_ps_axis(
        backdriving_plan(rng, duration, rate),
        condition,
        control_rate=rate,
        robot=robot,
        estimates=estimates,
        human=human,
        delay_steps=delay_steps,
        sensor_noise=sensor_noise,
        sensor_bias=bias,
        encoder_noise=encoder_noise,
        rng=rng,
        friction=friction,
    )


#: Most samples of one simulated experiment (``duration * rate``): 1e8 samples is
#: a day at 1 kHz; more exceeds the memory of the arrays it needs.
MAX_SAMPLES = 1e8


def _check_loop(
    robot: PSAxisParameters,
    duration: float,
    rate: float,
    delay_steps: int,
    sensor_noise: float,
    encoder_noise: float,
    friction: UnmodelledFriction | None,
) -> tuple[float, float, int, float, float]:
    """The checks of the simulated loop shared by the back-driven test and the identification.

    Returns:
        ``(duration [s], rate [Hz], delay_steps, sensor_noise [N m], encoder_noise [rad])``
        as clean numbers.
    """
    check_instance(robot, "robot", PSAxisParameters)
    if friction is not None:
        check_instance(friction, "friction", UnmodelledFriction)
    duration = as_float(duration, "duration", low=0.0, low_open=True, unit="s")
    rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
    if duration * rate > MAX_SAMPLES:
        raise InputError(f"duration x rate must be at most {MAX_SAMPLES:g} samples, got "
                         f"{duration:g} s at {rate:g} Hz; shorten the experiment.",
                         argument="duration")
    return (
        duration,
        rate,
        as_int(delay_steps, "delay_steps", low=0),
        as_float(sensor_noise, "sensor_noise", low=0.0, unit="N m"),
        as_float(encoder_noise, "encoder_noise", low=0.0, unit="rad"),
    )



def latency_damping(g_hat: float, rate: float, delay_steps: int) -> float:
    """Apparent viscous friction of a sampled gravity compensation [N m s/rad].

    ``g_hat * (delay_steps + 1/2) / rate``: the compensation lags the angle by
    the delay plus half a zero-order-hold period.

    Args:
        g_hat: compensated gravity term [N m].
        rate: control rate [Hz].
        delay_steps: controller delay [samples].

    Returns:
        The damping to subtract from a regression made under GC.
    """
    g_hat = as_float(g_hat, "g_hat", unit="N m")
    rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
    delay_steps = as_int(delay_steps, "delay_steps", low=0)
    return g_hat * (delay_steps + 0.5) / rate


@dataclass(frozen=True)
class PSIdentification:
    """The identification of section III on simulated tests.

    Attributes:
        gravity_fits: one per static trial.
        gc_fits: raw eq 7 fits, one per back-driven trial (gravity compensated).
        gravity: mean ``g_PS`` [N m].
        damping: mean ``b_PS``, latency-corrected [N m s/rad].
        damping_raw: mean ``b_PS`` of the raw regression [N m s/rad].
        inertia: mean ``B_PS`` [kg m^2].
        offset: mean ``tau_0`` [N m].
    """

    gravity_fits: tuple[GravityFit, ...]
    gc_fits: tuple[InertiaFrictionFit, ...]
    gravity: float
    damping: float
    damping_raw: float
    inertia: float
    offset: float

    @property
    def parameters(self) -> PSAxisParameters:
        """The identified dynamics as :class:`PSAxisParameters`."""
        return PSAxisParameters(inertia=self.inertia, damping=self.damping, gravity=self.gravity)


def identify_ps_axis(
    rng: np.random.Generator,
    *,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    n_trials: int = 5,
    duration: float = 10.0,
    rate: float = CONTROL_RATE,
    delay_steps: int = 1,
    cutoff: float = 8.0,
    sensor_noise: float = 0.01,
    encoder_noise: float = 1e-4,
    torque_scatter: float = 0.05,
    friction: UnmodelledFriction | None = None,
    assumed_delay_steps: int | None = None,
) -> PSIdentification:
    """Run the gravity and the inertia/friction procedures, ``n_trials`` each.

    The back-driven tests compensate gravity with the ``g_PS`` identified by the
    static tests (as in the paper); ``b_hat`` and ``B_hat`` are not used under GC.

    Args:
        rng: random generator.
        robot: the true (simulated) dynamics to recover.
        n_trials: trials per procedure (5 in the paper).
        duration: length of each back-driven trial [s].
        rate: sampling and control rate [Hz].
        delay_steps: controller delay of the simulated loop [samples].
        cutoff: low-pass cut-off for the derivatives [Hz].
        sensor_noise: load-cell noise SD of the back-driven tests [N m].
        encoder_noise: encoder noise SD [rad].
        torque_scatter: SD of each static hold's recorded torque [N m].
        friction: friction of the simulated robot that eq 7 does not model.
        assumed_delay_steps: the delay the latency correction assumes (default:
            the true ``delay_steps``; a different value models a latency known
            wrongly).

    Returns:
        A :class:`PSIdentification`.
    """
    as_generator(rng, "rng")
    duration, rate, delay_steps, sensor_noise, encoder_noise = _check_loop(
        robot, duration, rate, delay_steps, sensor_noise, encoder_noise, friction)
    n_trials = as_int(n_trials, "n_trials", low=1)
    cutoff = as_float(cutoff, "cutoff", low=0.0, low_open=True, unit="Hz")
    torque_scatter = as_float(torque_scatter, "torque_scatter", low=0.0, unit="N m")
    if assumed_delay_steps is not None:
        assumed_delay_steps = as_int(assumed_delay_steps, "assumed_delay_steps", low=0)
    kept = len(np.arange(0.0, duration, 1.0 / rate)) - 2 * int(rate)
    if kept < 4:
        raise InputError(
            f"duration must be longer than 2 s plus a few samples (the fit drops 1 s of "
            f"filter transient at each end), got {duration:g} s at {rate:g} Hz."
        )
    gfits = tuple(fit_gravity(*simulate_static_test(rng, robot=robot,
                                                    torque_scatter=torque_scatter,
                                                    encoder_noise=encoder_noise))
                  for _ in range(n_trials))
    g_hat = float(np.mean([f.gravity for f in gfits]))
    est = PSAxisParameters(inertia=robot.inertia, damping=robot.damping, gravity=g_hat)
    fits = []
    for _ in range(n_trials):
        sim = simulate_backdriven_test(
            rng, GC, robot=robot, estimates=est, duration=duration, rate=rate,
            delay_steps=delay_steps, sensor_noise=sensor_noise, encoder_noise=encoder_noise,
            friction=friction,
        )
        # The load cell reads a full wrench (the hand also pushes on the locked AA/FE
        # axes); eq 6 maps it back to the PS torque.
        q3 = np.stack([sim.q_measured, 0 * sim.q, 0 * sim.q], axis=-1)
        wrench = handle_wrench_for_ps_torque(q3, sim.tau_sensed, rng, force_sd=5.0,
                                             moment_sd=0.3)
        tau_eq6 = joint_torques_from_sensor_wrench(q3, wrench)[..., 0]
        _, qd, qdd, tau = filtered_derivatives(sim.q_measured, tau_eq6, rate, cutoff=cutoff)
        edge = int(rate)  # drop the filter's edge transients (1 s each side)
        fits.append(fit_inertia_friction(tau[edge:-edge], qd[edge:-edge], qdd[edge:-edge]))
    raw = float(np.mean([f.damping for f in fits]))
    assumed = delay_steps if assumed_delay_steps is None else assumed_delay_steps
    return PSIdentification(
        gravity_fits=gfits,
        gc_fits=tuple(fits),
        gravity=g_hat,
        damping=raw - latency_damping(g_hat, rate, assumed),
        damping_raw=raw,
        inertia=float(np.mean([f.inertia for f in fits])),
        offset=float(np.mean([f.offset for f in fits])),
    )


@dataclass(frozen=True)
class ParameterRecovery:
    """A parameter-recovery test: identification run on a SIMULATED robot of known truth.

    The simulated robot's true parameters are the paper's identified values
    (:data:`~armposture.wrist.inmotion3.PAPER_PS_AXIS`), so "recovered 2.28 vs
    paper 2.254" compares the method's output with its own input: it measures how
    well the procedure of section III recovers parameters, not the real robot.

    Attributes:
        truth: the simulated robot's parameters.
        recovered: what the procedure returned (``offset`` is ``tau_0`` of eq 7).
        identification: the full result (per-trial fits).
    """

    truth: PSAxisParameters
    recovered: PSAxisParameters
    identification: PSIdentification

    def errors_pct(self) -> dict[str, float]:
        """Relative error ``100 (recovered - truth) / truth`` of each parameter [%]."""
        out = {}
        for name in ("gravity", "damping", "inertia", "offset"):
            t = getattr(self.truth, name)
            out[name] = 100.0 * (getattr(self.recovered, name) - t) / t if t else float("nan")
        return out


def recover_parameters(
    rng: np.random.Generator, truth: PSAxisParameters = PAPER_PS_AXIS, **kwargs
) -> ParameterRecovery:
    """Simulate the robot with ``truth``, run the identification, compare.

    Args:
        rng: random generator.
        truth: the simulated robot's parameters (default: the paper's values).
        **kwargs: settings of :func:`identify_ps_axis` (noise, latency, friction...).

    Returns:
        A :class:`ParameterRecovery`.
    """
    check_instance(truth, "truth", PSAxisParameters)
    ident = identify_ps_axis(rng, robot=truth, **kwargs)
    rec = PSAxisParameters(inertia=ident.inertia, damping=ident.damping,
                           gravity=ident.gravity, offset=ident.offset)
    return ParameterRecovery(truth=truth, recovered=rec, identification=ident)


#: The robustness cases: label -> keyword arguments of :func:`identify_ps_axis`.
ROBUSTNESS_CASES: dict[str, dict] = {
    "baseline (load cell 0.01 N m, encoder 1e-4 rad, 1 sample delay)": {},
    "load-cell noise 0.05 N m": {"sensor_noise": 0.05},
    "load-cell noise 0.2 N m": {"sensor_noise": 0.2},
    "encoder noise 1e-3 rad": {"encoder_noise": 1e-3},
    "static-hold scatter 0.2 N m": {"torque_scatter": 0.2},
    "delay 0 samples": {"delay_steps": 0},
    "delay 3 samples": {"delay_steps": 3},
    "delay 3 samples, correction assumes 1": {"delay_steps": 3, "assumed_delay_steps": 1},
    "Coulomb 0.05 N m (not modelled)": {"friction": UnmodelledFriction(0.05, 0.05)},
    "Coulomb 0.1 N m (not modelled)": {"friction": UnmodelledFriction(0.1, 0.1)},
    "Coulomb 0.1 + Stribeck 0.2 N m (not modelled)": {
        "friction": UnmodelledFriction(0.1, 0.2, stribeck_velocity=0.1)},
}


def recovery_robustness(
    seeds=(0, 1, 2), *, cases: dict[str, dict] | None = None, n_trials: int = 5,
    duration: float = 10.0, truth: PSAxisParameters = PAPER_PS_AXIS,
) -> list[dict]:
    """Parameter errors of the identification under noise, latency and unmodelled friction.

    Args:
        seeds: one recovery per seed and case (``default_rng([seed, 100])``).
        cases: label -> settings (default :data:`ROBUSTNESS_CASES`).
        n_trials: trials per procedure.
        duration: back-driven trial length [s].
        truth: the simulated robot's parameters.

    Returns:
        One row per case: ``case``, and for each of ``gravity, damping, inertia,
        offset`` the mean and the largest absolute error over the seeds
        (``<name>_error_pct``, ``<name>_max_abs_error_pct``), plus
        ``damping_raw_error_pct`` (before the latency correction).
    """
    seeds = list(as_int_list(seeds, "seeds", low=0))
    cases = ROBUSTNESS_CASES if cases is None else check_instance(cases, "cases", dict)
    n_trials = as_int(n_trials, "n_trials", low=1)
    duration = as_float(duration, "duration", low=0.0, low_open=True, unit="s")
    check_instance(truth, "truth", PSAxisParameters)
    rows = []
    for label, kw in cases.items():
        errs: dict[str, list[float]] = {}
        for seed in seeds:
            rec = recover_parameters(np.random.default_rng([seed, 100]), truth,
                                     n_trials=n_trials, duration=duration, **kw)
            e = rec.errors_pct()
            e["damping_raw"] = 100.0 * (rec.identification.damping_raw / truth.damping - 1.0)
            for k, v in e.items():
                errs.setdefault(k, []).append(v)
        row: dict = {"case": label, "seeds": len(tuple(seeds))}
        for k, values in errs.items():
            row[f"{k}_error_pct"] = float(np.mean(values))
            row[f"{k}_max_abs_error_pct"] = float(np.max(np.abs(values)))
        rows.append(row)
    return rows
