"""Marker gaps: where a marker was not seen (NaN), reported, and optionally filled.

Nothing here changes data silently. :func:`gap_report` lists every gap of every
marker; :func:`fill_gaps` fills only interior gaps no longer than
``max_gap_frames`` by a cubic spline through the visible samples of that marker
(:class:`scipy.interpolate.CubicSpline`, not-a-knot ends, each coordinate
separately) and returns, next to the filled recording, the report of what was
filled and what was left NaN (gaps at the ends, gaps too long, markers never seen).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validation import as_array, as_int, as_names, check_instance
from ..exceptions import InputError, NonFiniteError, ShapeError
from .recording import Recording

__all__ = ["Gap", "MarkerGaps", "GapReport", "find_gaps", "gap_report", "fill_gaps"]


@dataclass(frozen=True)
class Gap:
    """A run of frames where a marker is missing.

    Attributes:
        start: first missing frame (0-based).
        length: number of missing frames.
        filled: whether :func:`fill_gaps` filled it.
    """

    start: int
    length: int
    filled: bool = False

    @property
    def stop(self) -> int:
        """One past the last missing frame."""
        return self.start + self.length


@dataclass(frozen=True)
class MarkerGaps:
    """Gaps of one marker.

    Attributes:
        name: marker name.
        n_frames: frames in the recording.
        gaps: the gaps in order.
    """

    name: str
    n_frames: int
    gaps: tuple[Gap, ...]

    @property
    def missing(self) -> int:
        """Frames missing (before filling)."""
        return sum(g.length for g in self.gaps)

    @property
    def still_missing(self) -> int:
        """Frames missing after filling."""
        return sum(g.length for g in self.gaps if not g.filled)

    @property
    def longest(self) -> int:
        """Longest gap [frames]."""
        return max((g.length for g in self.gaps), default=0)

    @property
    def never_seen(self) -> bool:
        """The marker is missing in every frame."""
        return self.missing == self.n_frames and self.n_frames > 0


@dataclass
class GapReport:
    """Gaps of every marker of a recording, and what filling did.

    Attributes:
        markers: name -> :class:`MarkerGaps`.
        method: how gaps were filled (``"none"`` when only reported).
        max_gap_frames: longest gap that was allowed to be filled.
        rate: sampling rate [Hz] (to give gap lengths in seconds).
    """

    markers: dict[str, MarkerGaps]
    method: str = "none"
    max_gap_frames: int = 0
    rate: float = float("nan")
    notes: list[str] = field(default_factory=list)

    def summary_rows(self) -> list[dict[str, object]]:
        """One row per marker: missing, filled, still missing, longest gap, never seen."""
        return [
            {
                "marker": g.name,
                "frames": g.n_frames,
                "missing": g.missing,
                "filled": g.missing - g.still_missing,
                "still_missing": g.still_missing,
                "gaps": len(g.gaps),
                "longest_gap_frames": g.longest,
                "longest_gap_s": g.longest / self.rate if self.rate == self.rate else "",
                "never_seen": g.never_seen,
            }
            for g in self.markers.values()
        ]

    def text(self, *, only_with_gaps: bool = True) -> str:
        """Human-readable report."""
        lines = [f"gap filling: {self.method} (max gap {self.max_gap_frames} frames)"]
        for row in self.summary_rows():
            if only_with_gaps and not row["missing"]:
                continue
            state = (
                "NEVER SEEN"
                if row["never_seen"]
                else (
                    f"{row['missing']} missing in {row['gaps']} gap(s), longest "
                    f"{row['longest_gap_frames']}, filled {row['filled']}, "
                    f"left NaN {row['still_missing']}"
                )
            )
            lines.append(f"  {row['marker']}: {state}")
        return "\n".join(lines + self.notes)


def find_gaps(values: np.ndarray) -> list[Gap]:
    """Runs of frames where any coordinate is NaN.

    Args:
        values: trajectory, shape ``(frames, 3)`` (or ``(frames,)``).

    Returns:
        The gaps, in order.
    """
    values = as_array(values, "values", finite=False)
    if values.ndim not in (1, 2) or (values.ndim == 2 and values.shape[1] != 3):
        raise ShapeError(f"values must have shape (frames, 3) or (frames,), got {values.shape}.")
    if np.isinf(values).any():
        raise NonFiniteError("values holds an infinite value; a gap is NaN, never inf.")
    bad = np.isnan(values)
    if bad.ndim == 2:
        bad = bad.any(axis=1)
    edges = np.diff(np.concatenate([[0], bad.astype(np.int8), [0]]))
    starts = np.flatnonzero(edges == 1)
    stops = np.flatnonzero(edges == -1)
    return [Gap(int(a), int(b - a)) for a, b in zip(starts, stops, strict=True)]


def gap_report(recording: Recording) -> GapReport:
    """Report the gaps of every marker (no filling).

    Raises:
        InputError: ``recording`` is not a :class:`~armposture.mocap.Recording`.
    """
    check_instance(recording, "recording", Recording)
    n = recording.n_frames
    return GapReport(
        {m: MarkerGaps(m, n, tuple(find_gaps(v))) for m, v in recording.markers.items()},
        rate=recording.rate,
    )


def fill_gaps(
    recording: Recording,
    *,
    max_gap_frames: int = 10,
    markers: list[str] | None = None,
) -> tuple[Recording, GapReport]:
    """Fill short interior gaps by cubic-spline interpolation; report every gap.

    Only gaps with visible samples on both sides and at most ``max_gap_frames`` long
    are filled; gaps at the start or end of the recording and longer gaps stay NaN.

    Args:
        recording: the recording.
        max_gap_frames: longest gap to fill [frames] (>= 0; 0 fills nothing).
        markers: markers to fill (all by default); the others are copied unchanged.

    Returns:
        ``(filled recording, report)``; the recording's metadata history says what
        was done.

    Raises:
        InputError: ``max_gap_frames`` is negative.
    """
    from scipy.interpolate import CubicSpline

    max_gap_frames = as_int(max_gap_frames, "max_gap_frames", low=0)
    if not isinstance(recording, Recording):
        raise InputError(
            f"recording must be an armposture.mocap.Recording, got {type(recording).__name__}"
        )
    names = (list(recording.markers) if markers is None
             else list(as_names(markers, "markers", recording.markers)))
    n = recording.n_frames
    frames = np.arange(n)
    out: dict[str, np.ndarray] = {}
    report: dict[str, MarkerGaps] = {}
    for name, values in recording.markers.items():
        gaps = find_gaps(values)
        arr = np.array(values)
        done: list[Gap] = []
        seen = np.all(np.isfinite(arr), axis=1)
        spline = None
        for g in gaps:
            fillable = (
                name in names
                and g.start > 0
                and g.stop < n
                and g.length <= max_gap_frames
                and seen.sum() >= 4
            )
            if fillable:
                if spline is None:
                    spline = CubicSpline(frames[seen], arr[seen], axis=0)
                arr[g.start : g.stop] = spline(frames[g.start : g.stop])
            done.append(Gap(g.start, g.length, fillable))
        out[name] = arr
        report[name] = MarkerGaps(name, n, tuple(done))
    method = "cubic spline (scipy CubicSpline, not-a-knot) through the visible samples"
    rep = GapReport(report, method, max_gap_frames, recording.rate)
    filled = sum(m.missing - m.still_missing for m in report.values())
    rec = recording.with_markers(
        out, note=f"fill_gaps: {filled} marker-frames filled by {method}, max {max_gap_frames}"
    )
    return rec, rep
