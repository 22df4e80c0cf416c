"""Segment-length constancy: how rigid the upper arm and forearm look in a recording.

Joint centres computed from skin markers move with the skin, so the distances
shoulder-elbow and elbow-wrist are not constant. The swivel angle assumes a rigid
triangle; :func:`segment_length_report` says how far from rigid the data are.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass

import numpy as np

from .._validation import as_text, as_vectors
from ..exceptions import DegenerateFitError, NonFiniteError, ShapeError

__all__ = [
    "SegmentLengthStats",
    "cluster_rigidity",
    "segment_lengths",
    "segment_length_stats",
]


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
    for value, name in ((p, "proximal"), (d, "distal")):
        if np.isinf(value).any():
            raise NonFiniteError(f"{name} holds an infinite value; a missing sample is NaN.")
    try:
        return np.linalg.norm(d - p, axis=-1)
    except ValueError:
        raise ShapeError(
            f"proximal {p.shape} and distal {d.shape} must have the same number of frames."
        ) from None


def segment_length_stats(name: str, proximal: np.ndarray, distal: np.ndarray) -> SegmentLengthStats:
    """Constancy statistics of the segment ``proximal -> distal``.

    Args:
        name: segment name used in the statistics and in error messages.
        proximal: proximal joint centre, shape ``(frames, 3)`` [m], NaN where missing.
        distal: distal joint centre, shape ``(frames, 3)`` [m], NaN where missing.

    Returns:
        The statistics of the lengths [m] over the frames where both ends are seen.

    Raises:
        DegenerateFitError: fewer than two frames with both ends seen, or both ends
            at the same place in every such frame (a zero mean length).
        InputError: ``name`` is not text.
    """
    name = as_text(name, "name")
    lengths = segment_lengths(proximal, distal)
    ok = np.isfinite(lengths)
    if ok.sum() < 2:
        raise DegenerateFitError(
            f"segment {name!r}: only {int(ok.sum())} frame(s) with both ends seen"
        )
    seg = lengths[ok]
    mean = float(seg.mean())
    if mean == 0.0:
        raise DegenerateFitError(
            f"segment {name!r}: proximal and distal coincide in every frame (length 0 m); "
            f"pass the two ends of the segment, not the same marker twice.",
            argument="distal",
        )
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


def cluster_rigidity(
    static: Mapping[str, np.ndarray], moving: Mapping[str, np.ndarray], names: tuple[str, ...]
) -> list[dict[str, float | str]]:
    """Inter-marker distances of a rigid cluster: static trial against the movement.

    A cluster whose distances change between the static calibration trial and the
    movement has a loose or swapped marker (or the static trial calibrates a
    different placement).

    Args:
        static: markers of the static trial (name -> ``(frames, 3)`` [m]).
        moving: markers of the movement trial.
        names: the cluster's markers.

    Returns:
        One row per marker pair: static median distance, movement mean and SD, and the
        largest deviation from the static distance [mm].
    """
    rows: list[dict[str, float | str]] = []
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            d0 = np.linalg.norm(static[a] - static[b], axis=1)
            d1 = np.linalg.norm(moving[a] - moving[b], axis=1)
            d0, d1 = d0[np.isfinite(d0)], d1[np.isfinite(d1)]
            if not (d0.size and d1.size):
                rows.append(
                    {
                        "pair": f"{a}-{b}",
                        "static_mm": float("nan"),
                        "movement_mean_mm": float("nan"),
                        "movement_sd_mm": float("nan"),
                        "max_deviation_mm": float("nan"),
                    }
                )
                continue
            ref = float(np.median(d0))
            rows.append(
                {
                    "pair": f"{a}-{b}",
                    "static_mm": round(1e3 * ref, 2),
                    "movement_mean_mm": round(1e3 * float(d1.mean()), 2),
                    "movement_sd_mm": round(1e3 * float(d1.std()), 2),
                    "max_deviation_mm": round(1e3 * float(np.max(np.abs(d1 - ref))), 2),
                }
            )
    return rows
