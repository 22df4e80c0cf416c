"""The fields the simulated reaching subjects share, declared once.

:class:`~armposture.reaching.SubjectModel` and
:class:`~armposture.reaching.soechting_flanders.IndependentSubject` are both
``(SubjectMeasurement, <posture fields>)`` with the posture fields' dataclass
derived from :class:`SubjectBody`: a dataclass orders the fields of its bases from
the last base to the first, so each subject's fields read body, posture, then
measurement and segment lengths.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import CheckedFields, NonNegative, Positive, PositiveOrNone, Text
from ..model.anthropometry import DEFAULT_BODY_MASS, DEFAULT_HEIGHT, DEFAULT_SEX

__all__ = ["PAPER_BODIES", "SubjectBody", "SubjectLengths", "SubjectMeasurement",
           "seeded_bodies"]


class SubjectLengths:
    """Segment lengths and mouth target of a simulated subject, from its stature.

    Mixed into the subject dataclasses (:class:`~armposture.reaching.SubjectModel`,
    :class:`~armposture.reaching.soechting_flanders.IndependentSubject`), which hold
    ``height`` and the optional ``upper_arm_length``, ``forearm_length`` and
    ``hand_length`` [m] (None: Drillis and Contini's fraction of the height).
    """

    height: float
    upper_arm_length: float | None
    forearm_length: float | None
    hand_length: float | None

    @property
    def l1(self) -> float:
        """Upper-arm length [m]."""
        return self.upper_arm_length or 0.186 * self.height

    @property
    def l2(self) -> float:
        """Forearm length [m]."""
        return self.forearm_length or 0.146 * self.height

    @property
    def hand(self) -> float:
        """Wrist-to-fingertip length [m]."""
        return self.hand_length or 0.108 * self.height

    def mouth(self) -> np.ndarray:
        """Criterion I's virtual target for this subject (base frame) [m]."""
        from ..criteria.target import mouth_target

        return np.asarray(mouth_target(self.height, "right"), dtype=np.float64)


#: Statures [m], body masses [kg] and sexes of the paper's five subjects (three men,
#: two women), the bodies of :func:`~armposture.reaching.default_subjects` and
#: :func:`~armposture.reaching.soechting_flanders.default_independent_subjects`.
PAPER_BODIES: tuple[tuple[float, float, str], ...] = (
    (1.80, 80.0, "male"), (1.75, 72.0, "male"), (1.70, 66.0, "male"),
    (1.66, 58.0, "female"), (1.60, 54.0, "female"))


def seeded_bodies(seed: int, n: int
                  ) -> tuple[np.random.Generator, tuple[tuple[float, float, str], ...]]:
    """The generator and the first ``n`` bodies of a default subject set (checked).

    Args:
        seed: seed of ``numpy.random.default_rng`` (an integer >= 0).
        n: number of subjects, 1 to ``len(PAPER_BODIES)``.

    Returns:
        ``(rng, bodies)``: ``bodies[i] = (height [m], mass [kg], sex)``.

    Raises:
        InputError: a seed or ``n`` of the wrong type or range.
    """
    from .._validation import as_int

    rng = np.random.default_rng(as_int(seed, "seed", low=0))
    n = as_int(n, "n", low=1, high=len(PAPER_BODIES))
    return rng, PAPER_BODIES[:n]


@dataclass(frozen=True)
class SubjectBody(CheckedFields):
    """The first fields of every simulated subject: its label and body."""

    name: Text
    height: Positive = DEFAULT_HEIGHT
    body_mass: Positive = DEFAULT_BODY_MASS
    sex: Text = DEFAULT_SEX


@dataclass(frozen=True)
class SubjectMeasurement(SubjectLengths, CheckedFields):
    """The last fields of every simulated subject: measurement and segment lengths.

    A subject class lists it first among its bases, after the posture fields'
    class, so that these fields come after the posture fields (a dataclass orders
    the fields of its bases from the last base to the first).
    """

    marker_noise: NonNegative = 0.002
    pointing_sd: NonNegative = 0.003
    rate: Positive = 50.0
    upper_arm_length: PositiveOrNone = None
    forearm_length: PositiveOrNone = None
    hand_length: PositiveOrNone = None
