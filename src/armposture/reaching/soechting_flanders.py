"""A SIMULATED subject that uses neither criterion: the Soechting-Flanders transformation.

Soechting and Flanders (1989) found that the orientation angles of the arm with
which subjects point at a target are, to a good approximation, **linear functions
of the target's spherical coordinates** about the shoulder: its distance ``R``, its
elevation ``psi`` and its azimuth ``chi``. This module turns that published
regression into a posture model for the reaching protocol of paper 004, so that the
study has a simulated subject whose elbow owes nothing to Criterion I
(manipulability toward the mouth) or Criterion II (minimum joint work).

**Source of the coefficients.** J. F. Soechting and M. Flanders, "Errors in pointing
are due to approximations in sensorimotor transformations", J. Neurophysiol.
62(2):595-608, 1989 (the companion of "Sensorimotor representations for pointing
to targets in three-dimensional space", 62(2):582-594). We could not read the
original article's table; the coefficients below are the ones reproduced from it
by Koga, Kondo, Kuffner and Latombe, "Planning motions with intentions", SIGGRAPH
1994, **eq. 2** (R in cm, angles in degrees)::

    theta (upper-arm elevation) = -4.0  + 1.10 R + 0.90 psi
    beta  (forearm elevation)   = 39.4  + 0.54 R - 1.06 psi
    eta   (upper-arm yaw)       = 13.2  + 0.86 chi + 0.11 psi
    alpha (forearm yaw)         = -10.0 + 1.08 chi - 0.35 psi

Angle conventions (those of Soechting's laboratory, the same as paper 002 Fig 1 and
:mod:`armposture.drawing.angles`): ``theta`` from the **downward** vertical,
``beta`` from the **upward** vertical, yaws in the horizontal plane from straight
ahead, positive toward the side of the pointing arm; ``psi`` positive above the
shoulder, ``chi`` positive toward the side of the pointing arm.

**Variability: not published in what we could read.** The residual scatter of the
regression is not given in the transcription. **Chosen** (labelled as ours, not
published): a trial-to-trial SD of :data:`DEFAULT_TRIAL_SD_DEG` (3 deg) on each
of the four angles, independently for the start and the end posture of a trial,
and a per-subject offset of each intercept drawn with SD
:data:`DEFAULT_SUBJECT_SD_DEG` (4 deg) by :func:`default_independent_subjects`.

**From four angles to a swivel angle on the EXO-UL7 geometry.** The regression
predicts an arm whose fingertip is not exactly on the target (that is the
point of the 1989 paper: pointing errors of several centimetres). The model
keeps the **plane of the arm** it predicts and puts the fingertip on the target:
the predicted elbow ``E'`` and fingertip ``F' = E' + (l2 + hand) u_forearm``
give a swivel angle ``phi' = swivel_angle(S, E', F')`` about the shoulder-fingertip
axis; the simulated elbow is the point of the exact elbow circle of the real
fingertip at ``phi'`` (forearm and hand in line, as paper 004 instructed its
subjects), and the wrist lies on the segment elbow-fingertip at the forearm's
length. The subject's posture depends on the **target position only** (no
hysteresis): its posture consistency at the targets is perfect up to the
variability above **by construction**.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validation import NonNegative, as_vectors, side_sign
from ..exceptions import InputError
from ..kinematics.swivel import swivel_angle
from ..model.anthropometry import check_height
from ._subject_fields import (
    SubjectBody,
    SubjectMeasurement,
    seeded_bodies,
)

__all__ = [
    "SOECHTING_FLANDERS_1989_DEG",
    "SOECHTING_FLANDERS_SOURCE",
    "DEFAULT_TRIAL_SD_DEG",
    "DEFAULT_SUBJECT_SD_DEG",
    "INDEPENDENT_MODEL",
    "target_spherical",
    "orientation_angles",
    "arm_from_angles",
    "fingertip_axis_swivel",
    "IndependentSubject",
    "default_independent_subjects",
]

#: Name of the independent posture model (the study's default subject).
INDEPENDENT_MODEL = "soechting_flanders"

#: Regression of each orientation angle on the target's spherical coordinates:
#: ``angle [deg] = c0 + cR R [cm] + cpsi psi [deg] + cchi chi [deg]``, as
#: ``(c0, cR, cpsi, cchi)``. Soechting and Flanders 1989 (J Neurophysiol 62:595),
#: as reproduced by Koga et al. 1994, eq 2 (see the module docstring).
SOECHTING_FLANDERS_1989_DEG: dict[str, tuple[float, float, float, float]] = {
    "theta": (-4.0, 1.10, 0.90, 0.0),
    "beta": (39.4, 0.54, -1.06, 0.0),
    "eta": (13.2, 0.0, 0.11, 0.86),
    "alpha": (-10.0, 0.0, -0.35, 1.08),
}
#: Where the coefficients come from (carried into tables and reports).
SOECHTING_FLANDERS_SOURCE = (
    "Soechting and Flanders 1989 (J Neurophysiol 62:595-608), linear arm-orientation "
    "regression as reproduced by Koga et al. 1994 (SIGGRAPH, eq 2)"
)
#: Trial-to-trial SD of each of the four angles [deg]. OUR CHOICE, not published.
DEFAULT_TRIAL_SD_DEG = 3.0
#: Between-subject SD of each intercept [deg]. OUR CHOICE, not published.
DEFAULT_SUBJECT_SD_DEG = 4.0
_ORDER = ("theta", "eta", "beta", "alpha")


def target_spherical(
    target: Any, side: str = "right"
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distance, elevation and azimuth of targets about the shoulder.

    Args:
        target: target (fingertip) positions relative to the shoulder centre, EXO-UL7
            base frame (x right, y forward, z up), shape ``(..., 3)`` [m].
        side: the pointing arm; the azimuth is positive toward its side.

    Returns:
        ``(R [m], psi [rad], chi [rad])``, each of shape ``(...)``: ``psi`` positive
        above the shoulder, ``chi = atan2(lateral, forward)``.
    """
    p = as_vectors(target, "target")
    s = side_sign(side)
    horizontal = np.hypot(p[..., 0], p[..., 1])
    return (np.linalg.norm(p, axis=-1), np.arctan2(p[..., 2], horizontal),
            np.arctan2(s * p[..., 0], p[..., 1]))


def orientation_angles(
    target: Any, side: str = "right", offsets_deg: Any = (0.0, 0.0, 0.0, 0.0),
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The four orientation angles predicted for pointing at ``target`` (the regression).

    Args:
        target: shape ``(..., 3)`` [m], relative to the shoulder, base frame.
        side: the pointing arm.
        offsets_deg: added to ``(theta, eta, beta, alpha)``, shape ``(4,)`` or
            ``(..., 4)`` [deg] (subject offsets, trial deviations).

    Returns:
        ``(theta, eta, beta, alpha)`` [rad], each of shape ``(...)``.

    Example:
        >>> import numpy as np
        >>> th, et, be, al = orientation_angles([0.0, 0.5, 0.0])  # 50 cm straight ahead
        >>> [round(float(np.degrees(a)), 2) for a in (th, et, be, al)]  # -4+55, 13.2, 39.4+27, -10
        [51.0, 13.2, 66.4, -10.0]
    """
    r, psi, chi = target_spherical(target, side)
    r_cm, psi_deg, chi_deg = 100.0 * r, np.degrees(psi), np.degrees(chi)
    off = np.asarray(offsets_deg, dtype=np.float64)
    if off.shape[-1:] != (4,):
        raise InputError(f"offsets_deg must have a last axis of 4, got shape {off.shape}.")
    out = []
    for i, name in enumerate(_ORDER):
        c0, c_r, c_psi, c_chi = SOECHTING_FLANDERS_1989_DEG[name]
        out.append(np.radians(c0 + c_r * r_cm + c_psi * psi_deg + c_chi * chi_deg
                              + off[..., i]))
    return out[0], out[1], out[2], out[3]


def arm_from_angles(
    theta: Any, eta: Any, beta: Any, alpha: Any, upper_arm_length: float,
    distal_length: float, side: str = "right",
) -> tuple[np.ndarray, np.ndarray]:
    """Elbow and distal end of an arm with the given orientation angles (paper 002 eq 14).

    Args:
        theta: upper-arm elevation from the downward vertical, shape ``(...)`` [rad].
        eta: upper-arm yaw, positive toward the arm's side, shape ``(...)`` [rad].
        beta: forearm elevation from the upward vertical, shape ``(...)`` [rad].
        alpha: forearm yaw, shape ``(...)`` [rad].
        upper_arm_length: shoulder-elbow distance [m].
        distal_length: elbow to the distal point along the forearm (the forearm, or
            forearm plus hand for the fingertip) [m].
        side: the arm; the lateral direction is +x for the right arm, -x for the left.

    Returns:
        ``(elbow, distal)``, each of shape ``(..., 3)`` [m], relative to the shoulder,
        base frame (x right, y forward, z up).
    """
    s = side_sign(side)
    th, et, be, al = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64)
                                           for v in (theta, eta, beta, alpha)))
    up = np.stack([s * np.sin(th) * np.sin(et), np.sin(th) * np.cos(et), -np.cos(th)], -1)
    fore = np.stack([s * np.sin(be) * np.sin(al), np.sin(be) * np.cos(al), np.cos(be)], -1)
    elbow = float(upper_arm_length) * up
    return elbow, elbow + float(distal_length) * fore


def fingertip_axis_swivel(
    target: Any, upper_arm_length: float, distal_length: float, side: str = "right",
    offsets_deg: Any = (0.0, 0.0, 0.0, 0.0),
) -> np.ndarray:
    """Swivel angle of the predicted arm about its shoulder-fingertip axis [rad].

    The plane of the arm predicted by :func:`orientation_angles` for pointing at
    ``target``, as the swivel angle (paper 004 section 2.3, reference ``(0, 0, -1)``)
    of the predicted elbow about the axis from the shoulder to the predicted
    fingertip.

    Args:
        target: shape ``(..., 3)`` [m], relative to the shoulder, base frame.
        upper_arm_length: [m].
        distal_length: elbow to fingertip (forearm plus hand, in line) [m].
        side: the pointing arm.
        offsets_deg: added to ``(theta, eta, beta, alpha)`` [deg], shape ``(4,)`` or
            ``(..., 4)``.

    Returns:
        Shape ``(...)`` [rad].
    """
    angles = orientation_angles(target, side, offsets_deg)
    elbow, tip = arm_from_angles(*angles, upper_arm_length, distal_length, side)
    return swivel_angle(np.zeros(3), elbow, tip)


@dataclass(frozen=True)
class _SoechtingFlandersPosture(SubjectBody):
    """The posture fields of :class:`IndependentSubject` (after the body fields)."""

    offsets_deg: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    trial_sd_deg: NonNegative = DEFAULT_TRIAL_SD_DEG


@dataclass(frozen=True)
class IndependentSubject(SubjectMeasurement, _SoechtingFlandersPosture):
    """A SIMULATED subject whose posture follows Soechting and Flanders (1989).

    Fields in the order ``name, height, body_mass, sex, offsets_deg, trial_sd_deg,
    marker_noise, pointing_sd, rate, upper_arm_length, forearm_length, hand_length``;
    all but the two below are those of :class:`~armposture.reaching.SubjectModel`.

    Attributes:
        offsets_deg: subject offsets of ``(theta, eta, beta, alpha)`` [deg] (our choice).
        trial_sd_deg: trial-to-trial SD of each angle, start and end postures [deg]
            (our choice, see the module docstring).
    """

    def __post_init__(self) -> None:
        super().__post_init__()
        check_height(self.height)

    model = INDEPENDENT_MODEL


    def preferred_swivel(self, fingertip: Any, deviation_deg: Any = 0.0) -> np.ndarray:
        """Swivel angle about the shoulder-fingertip axis at ``fingertip`` [rad].

        Args:
            fingertip: shape ``(..., 3)`` [m], relative to the shoulder.
            deviation_deg: trial deviations of the four angles added to the subject's
                offsets, shape ``(4,)`` or ``(..., 4)`` [deg].
        """
        off = np.asarray(self.offsets_deg, dtype=np.float64) + np.asarray(deviation_deg)
        return fingertip_axis_swivel(fingertip, self.l1, self.l2 + self.hand, "right", off)

    def reach_swivel(self, tip: np.ndarray, s: np.ndarray, rng: np.random.Generator
                     ) -> np.ndarray:
        """Swivel angle about the shoulder-fingertip axis along one reach [rad].

        The regression applied at every sample of the fingertip path ``tip`` (shape
        ``(n, 3)`` [m]), with the start and end deviations of the four angles
        (drawn here, SD :attr:`trial_sd_deg`) blended by the path fraction ``s``
        (shape ``(n,)``).
        """
        eps = rng.normal(scale=self.trial_sd_deg, size=(2, 4))
        dev = eps[0] + (eps[1] - eps[0]) * np.asarray(s)[:, None]
        return self.preferred_swivel(tip, dev)


def default_independent_subjects(seed: int = 0, n: int = 5) -> list[IndependentSubject]:
    """Five SIMULATED Soechting-Flanders subjects (bodies of the paper's five).

    Statures, masses and sexes as :func:`~armposture.reaching.default_subjects`;
    each subject's four intercept offsets are drawn with SD
    :data:`DEFAULT_SUBJECT_SD_DEG` from ``numpy.random.default_rng(seed)`` (our
    choice: the sources give no between-subject spread).
    """
    rng, bodies = seeded_bodies(seed, n)
    out = []
    for i, (h, m, sex) in enumerate(bodies):
        o = [float(v) for v in rng.normal(scale=DEFAULT_SUBJECT_SD_DEG, size=4)]
        out.append(IndependentSubject(f"S{i + 1}", h, m, sex, (o[0], o[1], o[2], o[3])))
    return out

