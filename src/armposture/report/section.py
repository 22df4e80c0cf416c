"""What each study contributes to the ``armposture reproduce`` report.

Every study package (``reaching``, ``drawing``, ``wrist``, ``criteria``) exposes
``report_section(out_dir, *, quick, progress=None) -> Section``: it runs the study,
writes its figures (PNG) and tables (CSV) inside ``out_dir`` and returns a
:class:`Section` that the report renders.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

__all__ = ["Comparison", "Section", "Progress", "PostureScene"]

#: A progress callback: called with a short message as a study advances.
Progress = Callable[[str], None]


@dataclass(frozen=True)
class Comparison:
    """One reproduced number next to the paper's.

    Attributes:
        quantity: what is compared, for example ``"Criterion I median posture
            difference"``.
        ours: the value this library computed (number or short text).
        paper: the paper's value (number or short text, for example ``"< 3"``).
        unit: unit of both values, for example ``"deg"``.
        note: why they differ, or under which assumption they agree.
        source: where the paper gives it, for example ``"004 Fig 12"``.
    """

    quantity: str
    ours: float | str
    paper: float | str
    unit: str = ""
    note: str = ""
    source: str = ""


@dataclass
class PostureScene:
    """Arm postures for the report's 3D view (exported as an offline meshcat page).

    Attributes:
        title: heading of the view, for example ``"Target 12: measured and predicted"``.
        postures: posture name to joint angles [rad], shape ``(nq,)`` for a still
            posture or ``(frames, nq)`` for an animation. The names ``"measured"``,
            ``"criterion_1"``, ``"criterion_2"`` and ``"combined"`` get the standard
            colours and labels.
        side: ``"right"`` or ``"left"``: which EXO-UL7 arm the angles are for.
        target: the virtual target (mouth) in the base frame, shape ``(3,)`` [m], or None.
        caption: one line saying what is shown.
        fps: frames per second of animations [1/s].
        arm: the :class:`armposture.Arm` the angles are for (a subject's own segment
            lengths); None takes ``armposture.load_exo_ul7(side)``.
    """

    title: str
    postures: dict[str, Any]
    side: str = "right"
    target: Any = None
    caption: str = ""
    fps: float = 30.0
    arm: Any = None


@dataclass
class Section:
    """A study's part of the report.

    Attributes:
        key: short identifier (``"reaching"``), used for anchors and file names.
        title: heading shown in the report.
        summary: a paragraph (plain text) saying what was run and on what data;
            simulated data must be said to be simulated.
        figures: PNG files written inside the report folder, in display order,
            each with a caption.
        tables: CSV files written inside the report folder, caption to path.
        comparisons: reproduced numbers next to the paper's.
        metrics: every number of the study, name to value (goes into the JSON).
        scenes: arm postures to show in 3D (optional; the report exports each one
            as an offline meshcat page).
    """

    key: str
    title: str
    summary: str
    figures: list[tuple[Path, str]] = field(default_factory=list)
    tables: dict[str, Path] = field(default_factory=dict)
    comparisons: list[Comparison] = field(default_factory=list)
    metrics: dict[str, float] = field(default_factory=dict)
    scenes: list[PostureScene] = field(default_factory=list)
