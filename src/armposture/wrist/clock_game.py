"""The clock-game pointing protocol, simulated subjects and the robot's loading effect.

**Protocol** (paper 000, section III-A; the "clock game" of paper 001): from the
central target to each of 8 peripheral targets and back, targets 1..8 in order;
each peripheral target needs a 30-degree rotation of the pointing vector. Target
``k`` lies at the clock angle ``beta_k = (k - 1) * 45`` degrees, clockwise from
"up" as the subject sees the screen (up is +z, right is -y since y points left):
``n_k = (cos a, -sin a sin beta_k, sin a cos beta_k)`` with ``a = 30`` deg. Each
movement follows a minimum-jerk profile of the pointing angle along the great
circle, then dwells. One trial is the 8 out-and-back movements; 4 trials per
session (the familiarisation trial is not simulated).

**Simulated subjects** hold a personal Donders surface (``C1..C6``, their
"style": curvature ``C4, C6`` and twist ``C5``), vary it slightly from trial to
trial (``style_sd``), and scatter about it with a smooth torsional noise whose SD
is the thickness (1 to 3 degrees, in the paper's convention of quoting
rotation-vector units as radians, Fig 3).

**Loading model** (ours; the papers give the observation, not a model). When
attached to the robot, the subject chooses, for each pointing direction, the
torsion ``psi`` that minimises::

    J(psi) = 1/2 K_w (psi - psi_pref)^2 + 1/2 K_r q_PS(psi)^2

``psi_pref`` is the torsion on the subject's own surface, ``K_w`` the stiffness
of that preference (a model parameter, default 0.3 N m/rad, of the order of the
passive pronation/supination stiffness of the forearm), ``q_PS(psi)`` the robot's
PS angle for that orientation (eq 10 inverted) and ``K_r`` the effective
torsional impedance of the robot's PS axis for the movement: the RMS torque per
RMS excursion of the clock-game movement profile ``s(t)`` felt through the PS
dynamics, ``K_r = sqrt(<(B s'' + b s' + g s)^2> / <s^2>)``
(:func:`robot_torsional_stiffness`). The orientations with ``q_PS = 0`` are
exactly the Helmholtz gimbal ``Ry(AA) Rz(FE)``, so as ``K_r / K_w`` grows the
surface tends to ``C5 = +1/2, C4 = C6 = 0`` (section V of paper 000). With the
motors off the gravity term ``g_PS = 2.254 N m`` dominates ``K_r``; gravity
compensation and force control lower ``K_r`` and let the personal style back.
Hand-held: ``K_r = 0``.

**What is built in, not found.** The model has two free parameters that the
papers do not give: ``K_w`` (``SimulatedSubject.preference_stiffness``, 0.3 N m/rad)
and the form of ``K_r``. The C5 values on the robot depend on them through
``K_r / K_w`` only, and "Helmholtz-like with the motors off" is a consequence of
the construction: ``q_PS = 0`` is exactly the Helmholtz gimbal, and at
``K_w = 0.3`` the motors-off ratio ``K_r / K_w`` is about 7, so the surfaces are
pulled most of the way to ``C5 = +1/2``. It reproduces the observation of paper
000 (Fig 6) by design; it does not explain it. :func:`twist_sensitivity` gives
C5 against ``K_w`` (a smaller ``K_w`` makes every robot condition Helmholtz-like,
a larger one leaves the personal styles even with the motors off).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .._validation import (
    CheckedFields,
    Count,
    NonNegative,
    Positive,
    Real,
    Text,
    as_array,
    as_flag,
    as_float,
    as_generator,
    as_int,
    as_vectors,
    check_instance,
)
from ..exceptions import InputError
from ..trajectories import minimum_jerk as min_jerk  # the library's one profile, old name kept
from .donders import torsion_on_surface
from .gimbals import robot_angles_from_matrix, robot_matrix
from .inmotion3 import CONTROL_RATE, PSAxisParameters
from .pointing import rotvec_with_torsion
from .rotations import matrix_from_rotvec, rotvec_from_matrix

__all__ = [
    "ClockGame",
    "SimulatedSubject",
    "PAPER_LIKE_SUBJECTS",
    "clock_targets",
    "min_jerk",
    "movement_profile",
    "robot_torsional_stiffness",
    "loaded_torsion",
    "simulate_trials",
    "twist_sensitivity",
]


def clock_targets(n_targets: int = 8, amplitude: float = np.radians(30.0)) -> np.ndarray:
    """Pointing vectors of the peripheral targets, shape ``(n_targets, 3)``.

    Args:
        n_targets: number of targets on the circle.
        amplitude: rotation from the centre to a target [rad].

    Returns:
        Unit vectors in the primary frame (x forward, y left, z up).
    """
    n_targets = as_int(n_targets, "n_targets", low=1)
    amplitude = as_float(amplitude, "amplitude", unit="rad")
    beta = np.arange(n_targets) * 2 * np.pi / n_targets
    sa = np.sin(amplitude)
    return np.stack(
        [np.full(n_targets, np.cos(amplitude)), -sa * np.sin(beta), sa * np.cos(beta)], axis=-1
    )


@dataclass(frozen=True)
class ClockGame(CheckedFields):
    """Timing of the clock game.

    Attributes:
        n_targets: peripheral targets (8).
        amplitude: centre-to-target rotation [rad] (30 deg).
        movement_time: duration of each out or back movement [s].
        dwell: pause at each target and at the centre [s].
        rate: sampling rate [Hz] (100 hand-held IMU, 200 robot).
    """

    n_targets: Count = 8
    amplitude: Real = float(np.radians(30.0))
    movement_time: Positive = 0.8
    dwell: NonNegative = 0.3
    rate: Positive = 100.0

    def out_and_back(self) -> np.ndarray:
        """Profile ``s(t)`` in ``[0, 1]`` of one out-and-back movement, shape ``(m,)``."""
        dt = 1.0 / self.rate
        t_move = np.arange(0.0, self.movement_time, dt) / self.movement_time
        n_dwell = int(round(self.dwell * self.rate))
        return np.concatenate(
            [min_jerk(t_move), np.ones(n_dwell), 1.0 - min_jerk(t_move), np.zeros(n_dwell)]
        )

    def pointing(self) -> np.ndarray:
        """Pointing vectors of one trial, shape ``(n_samples, 3)``."""
        s = self.out_and_back()
        targets = clock_targets(self.n_targets, self.amplitude)
        ex = np.array([1.0, 0.0, 0.0])
        parts = []
        for n_k in targets:
            # Great circle from e_x to n_k: angle a * s about the axis e_x x n_k.
            axis = np.cross(ex, n_k)
            axis /= np.linalg.norm(axis)
            ang = self.amplitude * s
            perp = np.cross(axis, ex)
            parts.append(np.cos(ang)[:, None] * ex + np.sin(ang)[:, None] * perp)
        return np.concatenate(parts)


def movement_profile(game: ClockGame | None = None) -> tuple[np.ndarray, float]:
    """The unit out-and-back profile ``s(t)`` and its sampling rate [Hz]."""
    game = game or ClockGame()
    return game.out_and_back(), game.rate


def robot_torsional_stiffness(
    perceived: PSAxisParameters | None, game: ClockGame | None = None
) -> float:
    """Effective PS impedance ``K_r`` felt over a clock-game movement [N m/rad].

    ``sqrt(<(B s'' + b s' + g s)^2> / <s^2>)`` for the out-and-back profile
    ``s(t)`` (linearised ``sin``); 0 for ``None`` (hand-held, no robot).

    Args:
        perceived: the PS dynamics the user feels
            (:func:`~armposture.wrist.force_control.perceived_dynamics`).
        game: protocol timing.

    Returns:
        ``K_r`` [N m/rad].
    """
    if perceived is None:
        return 0.0
    s, rate = movement_profile(game)
    sd = np.gradient(s, 1.0 / rate)
    sdd = np.gradient(sd, 1.0 / rate)
    tau = perceived.inertia * sdd + perceived.damping * sd + perceived.gravity * s
    return float(np.sqrt(np.mean(tau**2) / np.mean(s**2)))


@dataclass(frozen=True)
class SimulatedSubject(CheckedFields):
    """A simulated subject with a personal Donders surface.

    Attributes:
        name: label.
        coefficients: ``C1..C6`` of the personal surface (rotation-vector units).
        thickness_deg: SD of the torsional scatter [deg, paper's convention:
            ``radians(thickness_deg)`` in rotation-vector units].
        style_sd: SD of the trial-to-trial change of ``C4, C5, C6``.
        preference_stiffness: ``K_w`` of the loading model [N m/rad].
        noise_bandwidth: cut-off of the torsional noise [Hz]. Slow (1.5 Hz):
            the scatter is a torsional drift, not a tremor; a 5 Hz noise of the
            same SD would make the PS-axis torques of the clock game noise-driven
            (several N m through the robot's inertia) while steadying the per-trial
            coefficients (C5 SD per trial 0.12 at 1.5 Hz, 0.08 at 5 Hz).
    """

    name: Text
    coefficients: tuple[float, ...]
    thickness_deg: NonNegative = 2.0
    style_sd: NonNegative = 0.03
    preference_stiffness: NonNegative = 0.3
    noise_bandwidth: Positive = 1.5

    def __post_init__(self) -> None:
        super().__post_init__()
        if len(self.coefficients) != 6:
            raise InputError(f"coefficients must be C1..C6 (6 values), got {self.coefficients}.")
        if not 0 <= self.thickness_deg < 20:
            raise InputError(f"thickness_deg must be in [0, 20), got {self.thickness_deg}.")
        if not self.preference_stiffness > 0:
            raise InputError("preference_stiffness must be positive.")


#: Three subjects with distinct styles (curvature and twist), thickness 1-3 deg.
PAPER_LIKE_SUBJECTS: tuple[SimulatedSubject, ...] = (
    SimulatedSubject("S1", (0.005, 0.04, -0.03, 0.35, -0.30, -0.15), thickness_deg=1.5),
    SimulatedSubject("S2", (-0.01, -0.06, 0.02, -0.25, 0.10, 0.40), thickness_deg=2.5),
    SimulatedSubject("S3", (0.0, 0.02, 0.05, 0.10, -0.05, -0.45), thickness_deg=1.0),
)


def _ps_angle(t: np.ndarray, n: np.ndarray) -> np.ndarray:
    """PS angle of eq 10 for ``r = rotvec_with_torsion(n, t)``, in closed form.

    With ``R`` from ``r`` (unit quaternion ``w = 1/sqrt(1+|r|^2)``, ``v = w r``),
    ``q_PS = atan2(-R12, R22) = atan2(2 (r_x - r_y r_z), 1 - r_x^2 - r_y^2 + r_z^2)``.
    """
    r = rotvec_with_torsion(n, t)
    rx, ry, rz = r[..., 0], r[..., 1], r[..., 2]
    return np.arctan2(2.0 * (rx - ry * rz), 1.0 - rx * rx - ry * ry + rz * rz)


def loaded_torsion(n, t_pref, stiffness_ratio: float, *, iterations: int = 8) -> np.ndarray:
    """Torsion chosen under the loading model: argmin of ``J(psi)`` (module docstring).

    Args:
        n: pointing vectors, shape ``(..., 3)``.
        t_pref: preferred ``tan(psi/2)``, shape ``(...)``.
        stiffness_ratio: ``K_r / K_w`` (0: no robot).
        iterations: Newton iterations (vectorised, finite-difference derivatives).

    Returns:
        Chosen ``tan(psi/2)``, shape ``(...)``.
    """
    n = as_vectors(n, "n")
    t_pref = as_array(t_pref, "t_pref")
    stiffness_ratio = as_float(stiffness_ratio, "stiffness_ratio", low=0.0)
    iterations = as_int(iterations, "iterations", low=1)
    if stiffness_ratio == 0:
        return t_pref.copy()
    psi_pref = 2 * np.arctan(t_pref)
    psi = psi_pref.copy()
    h = 1e-6
    for _ in range(iterations):
        q0 = _ps_angle(np.tan(psi / 2), n)
        qp = _ps_angle(np.tan((psi + h) / 2), n)
        qm = _ps_angle(np.tan((psi - h) / 2), n)
        dq = (qp - qm) / (2 * h)
        grad = (psi - psi_pref) + stiffness_ratio * q0 * dq
        hess = 1.0 + stiffness_ratio * dq * dq  # Gauss-Newton (always positive)
        psi = psi - grad / hess
    return np.tan(psi / 2)


def _smooth_noise(rng: np.random.Generator, shape, rate: float, bandwidth: float) -> np.ndarray:
    """Low-pass Gaussian noise of unit SD (filtered with a margin, then cropped)."""
    from scipy.signal import butter, sosfiltfilt

    pad = int(5 * rate / bandwidth)
    white = rng.normal(size=tuple(shape[:-1]) + (shape[-1] + 2 * pad,))
    x = sosfiltfilt(butter(2, bandwidth / (rate / 2), output="sos"), white, axis=-1)
    x = x[..., pad:-pad]
    return (x - x.mean(axis=-1, keepdims=True)) / x.std(axis=-1, keepdims=True)


def simulate_trials(
    subject: SimulatedSubject,
    rng: np.random.Generator,
    *,
    robot_stiffness: float = 0.0,
    n_trials: int = 4,
    game: ClockGame | None = None,
    through_robot: bool | None = None,
) -> dict[str, np.ndarray]:
    """Rotation vectors of ``n_trials`` clock-game trials of a subject.

    The orientations go through the measurement chain of the paper: hand-held,
    the (reset) IMU matrix ``R`` and eq 1; on the robot, the joint angles
    ``(q_PS, q_AA, q_FE)`` the robot senses, eq 10 and eq 1.

    Args:
        subject: the simulated subject.
        rng: random generator (style changes and torsional noise).
        robot_stiffness: ``K_r`` [N m/rad] (0 hand-held).
        n_trials: trials (4 in the paper).
        game: protocol timing (default :class:`ClockGame`).
        through_robot: measure through the robot's joint angles (default: when
            ``robot_stiffness > 0``).

    Returns:
        ``{"rotvec": (n_trials, n, 3), "pointing": (n, 3), "q_robot":
        (n_trials, n, 3) joint angles [rad], "t": (n,) [s]}``.
    """
    check_instance(subject, "subject", SimulatedSubject)
    as_generator(rng, "rng")
    robot_stiffness = as_float(robot_stiffness, "robot_stiffness", low=0.0, unit="N m/rad")
    n_trials = as_int(n_trials, "n_trials", low=1)
    if game is not None:
        check_instance(game, "game", ClockGame)
    if through_robot is not None:
        through_robot = as_flag(through_robot, "through_robot")
    game = game or ClockGame()
    n = game.pointing()
    m = len(n)
    base = np.asarray(subject.coefficients, float)
    C = np.repeat(base[None], n_trials, axis=0)
    C[:, 3:] += rng.normal(0.0, subject.style_sd, (n_trials, 3))
    t_pref = torsion_on_surface(C[:, None, :], n[None])
    ratio = robot_stiffness / subject.preference_stiffness
    t_choice = loaded_torsion(np.broadcast_to(n, (n_trials, m, 3)), t_pref, ratio)
    noise = _smooth_noise(rng, (n_trials, m), game.rate, subject.noise_bandwidth)
    t_final = t_choice + np.radians(subject.thickness_deg) * noise
    r_true = rotvec_with_torsion(np.broadcast_to(n, (n_trials, m, 3)), t_final)
    R = matrix_from_rotvec(r_true)
    q_robot = np.stack(robot_angles_from_matrix(R), axis=-1)
    if through_robot if through_robot is not None else robot_stiffness > 0:
        R = robot_matrix(q_robot[..., 0], q_robot[..., 1], q_robot[..., 2])
    return {
        "rotvec": rotvec_from_matrix(R),
        "pointing": n,
        "q_robot": q_robot,
        "t": np.arange(m) / game.rate,
    }



def twist_sensitivity(
    preference_stiffness, robot_stiffness: dict[str, float], *,
    subjects: tuple[SimulatedSubject, ...] = PAPER_LIKE_SUBJECTS, seed: int = 0,
    n_trials: int = 4, game: ClockGame | None = None,
) -> dict[str, np.ndarray]:
    """Mean C5 of the loaded surfaces against the free parameter ``K_w``.

    Args:
        preference_stiffness: values of ``K_w`` [N m/rad], shape ``(k,)``.
        robot_stiffness: condition name -> ``K_r`` [N m/rad] (0: hand-held).
        subjects: simulated subjects (their own ``K_w`` is replaced).
        seed: the same random draws for every ``K_w`` (``default_rng([seed, i, j])``
            for subject ``i``, condition ``j``), so the curves differ by ``K_w`` only.
        n_trials: trials per subject and condition.
        game: protocol timing (default :class:`ClockGame` at 200 Hz).

    Returns:
        ``{"K_w": (k,), name: (k,) mean C5 over subjects and trials, name + "_sd":
        (k,) SD over subjects of their mean C5}`` for each condition.
    """
    from .donders import fit_donders

    kw = np.asarray(preference_stiffness, float).ravel()
    if kw.size == 0 or not np.all(kw > 0):
        raise InputError("preference_stiffness must be positive values [N m/rad].")
    game = game or ClockGame(rate=CONTROL_RATE)
    out: dict[str, np.ndarray] = {"K_w": kw}
    for j, (name, k_r) in enumerate(robot_stiffness.items()):
        means = np.zeros((kw.size, len(subjects)))
        for a, k in enumerate(kw):
            for i, subj in enumerate(subjects):
                sim = simulate_trials(replace(subj, preference_stiffness=float(k)),
                                      np.random.default_rng([seed, i, j]),
                                      robot_stiffness=k_r, n_trials=n_trials, game=game)
                means[a, i] = fit_donders(sim["rotvec"]).coefficients[:, 4].mean()
        out[name] = means.mean(axis=1)
        out[name + "_sd"] = means.std(axis=1)
    return out
