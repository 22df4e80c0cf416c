"""The reaching protocol of paper 004, section 4.1: 44 targets on a sphere, 8 sessions.

What the paper gives, and what is chosen here (each choice is a field of
:class:`WorkspaceGeometry` and can be changed):

* "a part of the surface of a virtual sphere" centred at the shoulder (the right
  shoulder is aligned with the sphere's centre in height and in the front view):
  :attr:`WorkspaceGeometry.centre` = the shoulder, offset by
  :attr:`~WorkspaceGeometry.shoulder_height_offset` (0: aligned, as the paper says).
* "44 targets allocated with the same interval in both the vertical direction
  (z) and the horizontal direction (x)", "within a red circle", "each target is
  numbered by its row and column". **Chosen:** a square grid of rows and columns
  1-10, number = 10 x row + column, rows counted downward and columns to the
  subject's right, centred between rows 5 and 6 and columns 5 and 6 (so that no grid
  point lies on the centre), keeping the points within
  :attr:`~WorkspaceGeometry.circle_radius_spacings` = sqrt(12.5) = 3.536 spacings of
  the centre. This gives exactly 44 targets (rows and columns 2-9), and the eight
  targets of the protocol (25, 33, 38, 52, 59, 83, 88, 96) are then eight of the
  twelve targets on the outer ring, placed as section 5.1 describes them: 25 and 96
  (targets 1 and 8 of Figs 14-17) in the middle column pair above and below the
  shoulder, 52 and 59 (4, 5) in the row pair at shoulder height, 33/38 (2, 3) high
  left/right, 83/88 (6, 7) low left/right. Any other numbering that yields 44 targets
  containing all eight numbers would need a different grid; this one is the simplest
  we found and we could not check it against Fig 8 (the figure is not in the text).
* The target is at ``x = (column - 5.5) s``, ``z = (5.5 - row) s + offset`` and
  ``y = sqrt(R^2 - x^2 - z^2)`` (on the sphere, in front of the shoulder).
  **Chosen:** spacing ``s`` = 0.07 m and radius ``R`` = 0.55 m. The paper says only
  that the sphere's radius is "slightly larger than the width of the back frame"
  and that the subject points "with his/her elbow flexed to roughly 90 degrees":
  R = 0.55 m is the shoulder-fingertip distance of a 1.75 m subject with the elbow
  at 90 degrees (upper arm 0.30 m, forearm + hand 0.46 m), and the circle of 3.54
  spacings (0.25 m radius, 0.5 m wide) fits inside a frame slightly narrower than R.
* The subject points with the tip of the index finger, "keeping the pointing
  finger in line with the forearm": the wrist sits
  :attr:`~WorkspaceGeometry.fingertip_offset` behind the fingertip along the forearm
  (hand length; 0.19 m, Drillis-Contini 0.108 H for H = 1.75 m, or per subject).
* Eight sessions, one per end target, each of the other seven targets as start x 5
  repeats = 35 trials (the printed eq 104 lists seven garbled sessions; the text
  says eight, see ``../shared/seeds/README.md``). **Chosen:** within a session the
  seven start targets are visited in ascending order, five rounds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import (
    CheckedFields,
    Count,
    NonNegativeInt,
    Positive,
    Real,
    as_int,
    as_int_list,
    check_instance,
)
from ..exceptions import InputError

__all__ = [
    "WorkspaceGeometry",
    "Target",
    "TrialSpec",
    "PROTOCOL_TARGETS",
    "PAPER_LABELS",
    "workspace_targets",
    "protocol_targets",
    "sessions",
]

#: The eight targets of the protocol (paper 004 section 4.1, Fig 8).
PROTOCOL_TARGETS: tuple[int, ...] = (25, 33, 38, 52, 59, 83, 88, 96)
#: Label 1-8 used in Figs 14-17 for each protocol target (section 5.1 text).
PAPER_LABELS: dict[int, int] = {t: i + 1 for i, t in enumerate(PROTOCOL_TARGETS)}


@dataclass(frozen=True)
class WorkspaceGeometry(CheckedFields):
    """Geometry of the spherical workspace (lengths in metres, base frame).

    Attributes:
        radius: radius ``R`` of the virtual sphere of fingertip targets [m].
        spacing: horizontal and vertical interval ``s`` between targets [m].
        circle_radius_spacings: targets lie within this many spacings of the centre.
        grid_size: rows and columns numbered 1..grid_size.
        shoulder_height_offset: height of the sphere centre above the shoulder [m].
        fingertip_offset: wrist-to-index-fingertip distance along the forearm [m].
    """

    radius: Positive = 0.55
    spacing: Positive = 0.07
    circle_radius_spacings: Positive = math.sqrt(12.5)
    grid_size: Count = 10
    shoulder_height_offset: Real = 0.0
    fingertip_offset: Positive = 0.19

    def __post_init__(self) -> None:
        super().__post_init__()
        if not 2 <= self.grid_size <= 10:
            raise InputError("grid_size must be 2-10 (numbers are 10 x row + column)")
        reach = self.circle_radius_spacings * self.spacing
        if reach + abs(self.shoulder_height_offset) >= self.radius:
            raise InputError(
                f"the target circle ({reach:.3f} m) does not fit on the sphere of radius "
                f"{self.radius} m"
            )


@dataclass(frozen=True)
class Target:
    """One target.

    Attributes:
        number: 10 x row + column.
        row: row 1..10 from the top.
        column: column 1..10 from the subject's left.
        position: fingertip position in the base frame, shape ``(3,)`` [m].
    """

    number: int
    row: int
    column: int
    position: np.ndarray


@dataclass(frozen=True)
class TrialSpec(CheckedFields):
    """One trial of the protocol.

    Attributes:
        session: 1..8.
        repeat: 1..5.
        start: start target number.
        end: end target number.
    """

    session: NonNegativeInt
    repeat: NonNegativeInt
    start: Count
    end: Count


def workspace_targets(geometry: WorkspaceGeometry | None = None) -> dict[int, Target]:
    """All targets of the workspace (44 with the default geometry), by number.

    Raises:
        InputError: ``geometry`` is neither None nor a :class:`WorkspaceGeometry`.
    """
    if geometry is not None:
        check_instance(geometry, "geometry", WorkspaceGeometry)
    g = geometry or WorkspaceGeometry()
    c = (g.grid_size + 1) / 2.0
    out: dict[int, Target] = {}
    for row in range(1, g.grid_size + 1):
        for col in range(1, g.grid_size + 1):
            dx, dz = col - c, c - row
            if dx * dx + dz * dz > g.circle_radius_spacings**2 + 1e-9:
                continue
            x = dx * g.spacing
            z = dz * g.spacing + g.shoulder_height_offset
            y = math.sqrt(g.radius**2 - x * x - z * z)
            out[10 * row + col] = Target(10 * row + col, row, col, np.array([x, y, z]))
    return out


def protocol_targets(geometry: WorkspaceGeometry | None = None) -> dict[int, Target]:
    """The eight protocol targets.

    Raises:
        InputError: the geometry does not contain all eight.
    """
    all_targets = workspace_targets(geometry)
    missing = [t for t in PROTOCOL_TARGETS if t not in all_targets]
    if missing:
        raise InputError(f"the workspace geometry lacks protocol targets {missing}")
    return {t: all_targets[t] for t in PROTOCOL_TARGETS}


def sessions(repeats: int = 5, targets: tuple[int, ...] = PROTOCOL_TARGETS) -> list[TrialSpec]:
    """The trial list: for each end target (a session), each other target x ``repeats``.

    Args:
        repeats: repetitions of each start target per session (5 in the paper; at
            most 1000).
        targets: the targets (the eight protocol targets by default).

    Returns:
        ``len(targets) * (len(targets) - 1) * repeats`` trials (280), session by session.
    """
    repeats = as_int(repeats, "repeats", low=1, high=1000)
    targets = as_int_list(targets, "targets", low=1)
    trials: list[TrialSpec] = []
    for s, end in enumerate(targets, start=1):
        starts = [t for t in targets if t != end]
        for r in range(1, repeats + 1):
            trials.extend(TrialSpec(s, r, a, end) for a in starts)
    return trials
