"""A SIMULATED subject for the reaching protocol (the paper's recordings are not public).

Everything this module produces is a simulation and is labelled so
(:data:`SIMULATED_LABEL`). The model, and why:

* **Segments** from stature (Drillis and Contini 1966, as tabulated by Winter 2009):
  upper arm 0.186 H, forearm 0.146 H, hand (wrist to fingertip) 0.108 H, unless
  given.
* **Fingertip path**: minimum-jerk point-to-point motion (Flash and Hogan 1985),
  ``s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5`` on the straight line between the start
  and end targets, of duration ``0.6 s + 1.6 s/m x distance`` (self-paced reaches of
  0.1-0.5 m take 0.8-1.4 s), with 0.2 s of holding on the start target before and
  0.3 s on the end target after (the trial files of the paper start with the finger
  on the start target and end after it is steady). The fingertip lands within
  ``pointing_sd`` (3 mm) of the target centre.
* **Posture model** (subject-specific). The preferred swivel angle at a fingertip
  position ``T`` is Criterion I's closed form evaluated at ``T`` (the virtual target at
  the mouth from the subject's stature) plus a subject-specific lowering of the
  elbow ``delta(T) = d0 + dx x + dz z`` (gravity pulls the elbow below the kinematic
  optimum; section 5.1 reports that Criterion I expects a higher elbow than measured).
  A reach from ``A`` to ``B`` ends at the preferred posture of ``B`` plus a fraction
  ``hysteresis`` of the difference between the preferred postures of ``A`` and ``B``
  (final posture depends on the start, Desmurget et al. 1998, the paper's ref 9),
  with a smooth transport excursion ``bump x 4 s (1 - s)`` scaled by the reach
  distance. Each start and end posture has an independent trial-to-trial deviation
  of SD ``trial_sd`` (3.75 deg: the 3.5-4 deg reported for human arm postures),
  blended along the reach by ``s``.
* **Arm geometry**: the elbow lies on the circle of the triangle shoulder - elbow -
  fingertip (forearm and hand in line, as the subjects were instructed), and the
  wrist on the segment elbow-fingertip at the forearm's length from the elbow. The
  shoulder is fixed at the origin (subjects strapped to the chair back).
* **Measurement noise**: white Gaussian noise of ``marker_noise`` (2 mm) on each
  coordinate of the measured elbow and wrist centres, sampled at ``rate`` = 50 Hz
  (the paper does not give its capture rate; 50 Hz resolves reaches whose power is
  below 6 Hz and keeps Criterion II, about 2 ms per sample, at a few minutes for the
  1,400 trials of the full protocol).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from .._validation import (
    NonNegative,
    Real,
    as_generator,
    as_int,
    as_vectors,
    check_instance,
)
from ..exceptions import InputError
from ..trajectories import minimum_jerk
from ._subject_fields import (
    SubjectBody,
    SubjectMeasurement,
    seeded_bodies,
)
from ._subject_fields import SubjectLengths as SubjectLengths  # still importable from here
from .protocol import PROTOCOL_TARGETS, TrialSpec, WorkspaceGeometry, protocol_targets, sessions

__all__ = [
    "SIMULATED_LABEL",
    "HOLD_START_S",
    "HOLD_END_S",
    "PostureSubject",
    "SubjectModel",
    "reach_duration",
    "Trial",
    "default_subjects",
    "minimum_jerk",
    "simulate_trial",
    "simulate_subject",
]

#: Label carried by every simulated output (tables, figures, reports).
SIMULATED_LABEL = "SIMULATED subject (armposture.reaching.subject), not a human recording"


class PostureSubject(Protocol):
    """What :func:`simulate_trial` needs of a subject other than :class:`SubjectModel`.

    Attributes and methods: ``name``, ``height`` [m], ``body_mass`` [kg], ``sex``,
    ``rate`` [Hz], ``marker_noise`` [m], ``pointing_sd`` [m], ``l1``, ``l2``,
    ``hand`` [m], ``mouth()`` (Criterion I's target, for the estimators), and
    ``reach_swivel(tip, s, rng)``: the swivel angle about the shoulder-fingertip axis
    along a fingertip path ``tip`` ``(n, 3)`` [m] with path fraction ``s`` ``(n,)``,
    drawing its trial-level random values from ``rng`` [rad], shape ``(n,)``.
    """

    name: str
    height: float
    body_mass: float
    sex: str
    rate: float
    marker_noise: float
    pointing_sd: float

    @property
    def l1(self) -> float: ...  # noqa: D102

    @property
    def l2(self) -> float: ...  # noqa: D102

    @property
    def hand(self) -> float: ...  # noqa: D102

    def mouth(self) -> np.ndarray: ...  # noqa: D102

    def reach_swivel(self, tip: np.ndarray, s: np.ndarray,  # noqa: D102
                     rng: np.random.Generator) -> np.ndarray: ...


@dataclass(frozen=True)
class _LoweredCriterionOne(SubjectBody):
    """The posture fields of :class:`SubjectModel` (after the body fields)."""

    lowering: tuple[float, float, float] = (math.radians(20.0), 0.0, 0.0)
    hysteresis: NonNegative = 0.15
    bump: Real = math.radians(10.0)
    trial_sd: NonNegative = math.radians(3.75)


@dataclass(frozen=True)
class SubjectModel(SubjectMeasurement, _LoweredCriterionOne):
    """Parameters of one simulated subject (lengths [m], angles [rad], times [s]).

    Attributes:
        name: subject label.
        height: stature [m].
        body_mass: body mass [kg].
        sex: ``"male"`` or ``"female"``.
        lowering: ``(d0, dx, dz)``: elbow lowering relative to Criterion I,
            ``d0 + dx x + dz z`` [rad, rad/m, rad/m], positive = lower elbow.
        hysteresis: fraction of the start-end preferred-posture difference kept at the
            end of a reach [-].
        bump: transport excursion of the swivel angle per metre of reach [rad/m].
        trial_sd: trial-to-trial SD of start and end postures [rad].
        marker_noise: measurement noise SD per coordinate [m].
        pointing_sd: fingertip scatter about the target centre, per coordinate [m].
        rate: sampling rate [Hz].
        upper_arm_length, forearm_length, hand_length: segments [m] (None: from
            height, Drillis and Contini).
    """



@dataclass
class Trial:
    """One simulated (or recorded) reaching trial, base frame.

    Attributes:
        subject: subject label.
        spec: session, repeat, start and end targets.
        time: shape ``(n,)`` [s].
        shoulder: shape ``(n, 3)`` [m].
        elbow: measured elbow centre, shape ``(n, 3)`` [m].
        wrist: measured wrist centre, shape ``(n, 3)`` [m].
        fingertip: fingertip, shape ``(n, 3)`` [m].
        swivel: measured swivel angle from the measured centres, shape ``(n,)`` [rad].
        true_swivel: the model's swivel angle before measurement noise (simulation
            only), shape ``(n,)`` [rad].
        simulated: True for simulated trials.
    """

    subject: str
    spec: TrialSpec
    time: np.ndarray
    shoulder: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray
    fingertip: np.ndarray
    swivel: np.ndarray
    true_swivel: np.ndarray | None = None
    simulated: bool = True
    info: dict = field(default_factory=dict)


def default_subjects(seed: int = 0, n: int = 5) -> list[SubjectModel]:
    """Five simulated subjects like the paper's (three men, two women, 22-38 years).

    Statures and masses are fixed; the posture parameters are drawn with
    ``numpy.random.default_rng(seed)``: lowering d0 in 12-28 deg, dx and dz in
    +-25 deg/m, hysteresis 0.05-0.3, transport bump +-20 deg/m.
    """
    rng, bodies = seeded_bodies(seed, n)
    out = []
    for i, (h, m, sex) in enumerate(bodies):
        out.append(
            SubjectModel(
                name=f"S{i + 1}",
                height=h,
                body_mass=m,
                sex=sex,
                lowering=(
                    math.radians(rng.uniform(12.0, 28.0)),
                    math.radians(rng.uniform(-25.0, 25.0)),
                    math.radians(rng.uniform(-25.0, 25.0)),
                ),
                hysteresis=float(rng.uniform(0.05, 0.3)),
                bump=math.radians(rng.uniform(-20.0, 20.0)),
            )
        )
    return out


#: Holding time on the start target before the reach, and on the end target after [s].
HOLD_START_S, HOLD_END_S = 0.2, 0.3


def reach_duration(distance: float) -> float:
    """Duration of a self-paced reach of ``distance`` [m]: 0.6 s + 1.6 s/m x distance [s]."""
    return 0.6 + 1.6 * float(distance)


def _fingertip_path(a: np.ndarray, b: np.ndarray,
                    rate: float) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """Minimum-jerk fingertip path from ``a`` to ``b`` between the holds.

    Returns:
        ``(distance [m], time (n,) [s], progress s (n,) [-], fingertip (n, 3) [m])``.
    """
    dist = float(np.linalg.norm(b - a))
    duration = reach_duration(dist)
    hold_start, hold_end = HOLD_START_S, HOLD_END_S
    dt = 1.0 / rate
    time = np.arange(0.0, hold_start + duration + hold_end + 0.5 * dt, dt)
    s = minimum_jerk((time - hold_start) / duration)
    tip = a + s[:, None] * (b - a)
    return dist, time, s, tip


def _arm_points(subject: SubjectModel | PostureSubject, tip: np.ndarray, phi: np.ndarray,
                noise_rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    """The arm of a fingertip path at swivel ``phi``, true and measured.

    Returns:
        ``(shoulder, elbow, wrist, elbow_measured, wrist_measured, swivel,
        true_swivel)``: the shoulder at the origin, points ``(n, 3)`` [m] (the
        measured ones with marker noise drawn from ``noise_rng``), swivels ``(n,)``
        [rad].
    """
    from ..kinematics.swivel import elbow_position, swivel_angle

    shoulder = np.zeros_like(tip)
    reach = subject.l2 + subject.hand
    elbow = elbow_position(shoulder, tip, phi, subject.l1, reach)
    wrist = elbow + (subject.l2 / reach) * (tip - elbow)
    true_swivel = swivel_angle(shoulder, elbow, wrist)
    noise = noise_rng.normal(scale=subject.marker_noise, size=(2,) + tip.shape)
    elbow_m, wrist_m = elbow + noise[0], wrist + noise[1]
    swivel = swivel_angle(shoulder, elbow_m, wrist_m)
    return shoulder, elbow, wrist, elbow_m, wrist_m, swivel, true_swivel


def _preferred(subject: SubjectModel, fingertip: np.ndarray, mouth: np.ndarray) -> np.ndarray:
    from ..criteria.criterion_one import criterion_one

    phi_k = criterion_one(np.zeros(3), fingertip, mouth)
    d0, dx, dz = subject.lowering
    # positive lowering moves the elbow down: toward phi = 0 from the lateral side.
    # For the right arm the lateral elbow is negative, so lowering adds.
    return phi_k + d0 + dx * fingertip[..., 0] + dz * fingertip[..., 2]


def _check_subject(subject: object) -> None:
    """The subject at the boundary: a SubjectModel or an object with its posture-model fields."""
    if not isinstance(subject, SubjectModel) and not all(
            hasattr(subject, k) for k in ("reach_swivel", "mouth", "l1", "l2", "rate")):
        raise InputError(f"subject must be a SubjectModel or a PostureSubject, got "
                         f"{type(subject).__name__} {subject!r:.60}")


def simulate_trial(
    subject: SubjectModel | PostureSubject,
    spec: TrialSpec,
    rng: np.random.Generator,
    geometry: WorkspaceGeometry | None = None,
    *,
    mouth: np.ndarray | None = None,
) -> Trial:
    """Simulate one trial (see the module docstring for the model).

    Args:
        subject: the subject.
        spec: start and end targets.
        rng: the random generator (the caller creates it from a seed).
        geometry: workspace geometry (default :class:`WorkspaceGeometry`).
        mouth: Criterion I's virtual target (default from the subject's height).

    Returns:
        The trial, labelled simulated.
    """
    _check_subject(subject)
    check_instance(spec, "spec", TrialSpec)
    as_generator(rng, "rng")
    if geometry is not None:
        check_instance(geometry, "geometry", WorkspaceGeometry)
    if mouth is not None:
        mouth = as_vectors(mouth, "mouth")
        if mouth.shape != (3,):
            raise InputError(f"mouth must have shape (3,) [m], got shape {mouth.shape}.")
    if not isinstance(subject, SubjectModel):
        return _simulate_posture_trial(subject, spec, rng, geometry)
    geometry = geometry or WorkspaceGeometry(fingertip_offset=subject.hand)
    targets = protocol_targets(geometry)
    mouth = subject.mouth() if mouth is None else mouth
    a = targets[spec.start].position + rng.normal(scale=subject.pointing_sd, size=3)
    b = targets[spec.end].position + rng.normal(scale=subject.pointing_sd, size=3)
    dist, time, s, tip = _fingertip_path(a, b, subject.rate)
    pa, pb = _preferred(subject, np.stack([a, b]), mouth)
    eps_a, eps_b = rng.normal(scale=subject.trial_sd, size=2)
    phi = (
        _preferred(subject, tip, mouth)
        + subject.hysteresis * (pa - pb) * s
        + subject.bump * dist * 4.0 * s * (1.0 - s)
        + eps_a + (eps_b - eps_a) * s
    )
    shoulder, elbow, wrist, elbow_m, wrist_m, swivel, true_swivel = _arm_points(
        subject, tip, phi, rng)
    return Trial(
        subject.name, spec, time, shoulder, elbow_m, wrist_m, tip, swivel, true_swivel,
        simulated=True, info={"label": SIMULATED_LABEL},
    )


def _simulate_posture_trial(subject: PostureSubject, spec: TrialSpec, rng: np.random.Generator,
                            geometry: WorkspaceGeometry | None) -> Trial:
    """One trial of a subject with a ``reach_swivel(tip, s, rng)`` posture model.

    The fingertip path and its timing are those of :class:`SubjectModel`
    (minimum jerk, :func:`minimum_jerk`); the random draws of a trial (pointing
    scatter, then a seed for the marker noise, then the posture model's) take the
    same number of values from ``rng`` whatever the sampling rate, so that the same
    seed gives the same movements at every rate (only the marker noise differs).
    """
    geometry = geometry or WorkspaceGeometry(fingertip_offset=subject.hand)
    targets = protocol_targets(geometry)
    a = targets[spec.start].position + rng.normal(scale=subject.pointing_sd, size=3)
    b = targets[spec.end].position + rng.normal(scale=subject.pointing_sd, size=3)
    noise_rng = np.random.default_rng(int(rng.integers(2**63)))
    dist, time, s, tip = _fingertip_path(a, b, subject.rate)
    phi = subject.reach_swivel(tip, s, rng)
    shoulder, elbow, wrist, elbow_m, wrist_m, swivel, true_swivel = _arm_points(
        subject, tip, phi, noise_rng)
    return Trial(
        subject.name, spec, time, shoulder, elbow_m, wrist_m, tip, swivel, true_swivel,
        simulated=True, info={"label": SIMULATED_LABEL,
                              "model": getattr(subject, "model", type(subject).__name__),
                              "true_elbow": elbow, "true_wrist": wrist},
    )


def simulate_subject(
    subject: SubjectModel | PostureSubject,
    seed: int,
    *,
    repeats: int = 5,
    targets: tuple[int, ...] = PROTOCOL_TARGETS,
    geometry: WorkspaceGeometry | None = None,
) -> list[Trial]:
    """Simulate the whole protocol (8 sessions x 7 starts x ``repeats``) for a subject.

    Args:
        subject: the subject.
        seed: seed of ``numpy.random.default_rng`` (created here).
        repeats: repeats per start target (5 in the paper).
        targets: protocol targets.
        geometry: workspace geometry (default: :class:`WorkspaceGeometry` with the
            subject's hand length as fingertip offset).

    Returns:
        The trials, session by session.
    """
    _check_subject(subject)
    rng = np.random.default_rng(as_int(seed, "seed", low=0))
    mouth = subject.mouth()
    return [
        simulate_trial(subject, spec, rng, geometry, mouth=mouth)
        for spec in sessions(repeats, targets)
    ]
