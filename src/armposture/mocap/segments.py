"""Segment-length constancy: how rigid the upper arm and forearm look in a recording.

Joint centres computed from skin markers move with the skin, so the distances
shoulder-elbow and elbow-wrist are not constant. The swivel angle assumes a rigid
triangle; :func:`segment_length_report` says how far from rigid the data are.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from .._validation import as_vectors
from ..exceptions import DegenerateFitError

__all__ = ["SegmentLengthStats", "segment_lengths", "segment_length_stats"]


@dataclass(frozen=True)
class SegmentLengthStats:
    """Statistics of one segment length over the frames where both ends are seen.

    Attributes:
        name: segment name (``"upper_arm"``).
        n_frames: frames with both ends finite.
        n_missing: frames with an end missing.
        mean: mean length [m].
        sd: standard deviation [m].
        minimum: shortest [m].
        maximum: longest [m].
        cv_percent: coefficient of variation, 100 sd / mean [%].
        range_percent: 100 (max - min) / mean [%].
    """

    name: str
    n_frames: int
    n_missing: int
    mean: float
    sd: float
    minimum: float
    maximum: float
    cv_percent: float
    range_percent: float

    def as_dict(self) -> dict[str, float | int | str]:
        """The fields as a dict (for tables)."""
        return asdict(self)


def segment_lengths(proximal: np.ndarray, distal: np.ndarray) -> np.ndarray:
    """Distance between two joint centres per frame [m], NaN where one is missing.

    Args:
        proximal: shape ``(frames, 3)`` [m].
        distal: shape ``(frames, 3)`` [m].

    Returns:
        Shape ``(frames,)``.
    """
    p = as_vectors(proximal, "proximal", finite=False)
    d = as_vectors(distal, "distal", finite=False)
    return np.linalg.norm(d - p, axis=-1)


def segment_length_stats(name: str, proximal: np.ndarray, distal: np.ndarray) -> SegmentLengthStats:
    """Constancy statistics of the segment ``proximal -> distal``.

    Raises:
        DegenerateFitError: fewer than two frames with both ends seen.
    """
    lengths = segment_lengths(proximal, distal)
    ok = np.isfinite(lengths)
    if ok.sum() < 2:
        raise DegenerateFitError(
            f"segment {name!r}: only {int(ok.sum())} frame(s) with both ends seen"
        )
    seg = lengths[ok]
    mean = float(seg.mean())
    sd = float(seg.std(ddof=1))
    return SegmentLengthStats(
        name,
        int(ok.sum()),
        int((~ok).sum()),
        mean,
        sd,
        float(seg.min()),
        float(seg.max()),
        100.0 * sd / mean,
        100.0 * float(seg.max() - seg.min()) / mean,
    )
