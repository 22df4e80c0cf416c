"""The virtual target of Criterion I: the mouth, relative to the shoulder.

Two sources:

* :func:`mouth_target`: a fixed point relative to the shoulder centre from body
  height and the anthropometric proportions in ``criteria/criterion_one.toml``
  (right arm; the left arm is the mirror image about the sagittal plane);
* :func:`target_from_head_markers`: from head markers of a recording, the centroid
  of the markers (the head centre of paper 004, Fig 5a) plus an optional offset,
  frame by frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .._validation import as_vectors
from ..exceptions import InputError, MarkerError, NonFiniteError, ShapeError
from .config import CriterionOneConfig, load_criterion_one

__all__ = ["mouth_target", "target_from_head_markers"]


def mouth_target(
    height: float, side: str | None = "right", config: CriterionOneConfig | None = None
) -> np.ndarray:
    """The mouth relative to the shoulder centre, EXO-UL7 base frame.

    Args:
        height: body height [m].
        side: ``"right"``, ``"left"`` (x mirrored) or None (as the right arm).
        config: Criterion I parameters; default ``criteria/criterion_one.toml``.

    Returns:
        ``P_m - S``, shape ``(3,)`` [m]. For the right arm x < 0 (medial), y > 0
        (forward) and z > 0 (up).

    Raises:
        InputError: a height outside (0.5, 2.5) m or an unknown side.

    Example:
        >>> from armposture.criteria import mouth_target
        >>> [round(float(v), 4) for v in mouth_target(1.75)]  # 1.75 x (-0.1295, 0.046, 0.074)
        [-0.2266, 0.0805, 0.1295]
    """
    height = float(height)
    if not (0.5 < height < 2.5):
        raise InputError(f"height must be a body height in metres in (0.5, 2.5), got {height}.")
    if side not in ("right", "left", None):
        raise InputError(f"side must be 'right', 'left' or None, got {side!r}.")
    config = config or load_criterion_one()
    return config.target_in_shoulder(height, side)


def target_from_head_markers(
    markers: Mapping[str, Any],
    names: Sequence[str],
    shoulder: Any,
    offset: Any = (0.0, 0.0, 0.0),
) -> np.ndarray:
    """Virtual target per frame from head markers, relative to the shoulder centre.

    The target is the centroid of the named head markers plus ``offset`` (for
    example from the head centre down and forward to the mouth), minus the
    shoulder centre, so that it can be passed with ``shoulder = 0`` to
    :func:`~armposture.criteria.criterion_one`. The markers must already be in the
    arm's base frame orientation (x right, y forward, z up); see
    :mod:`armposture.mocap` for axis conversions.

    Args:
        markers: marker name -> trajectory ``(frames, 3)`` [m] (a
            :class:`~armposture.mocap.recording.MarkerSet` or a dict).
        names: head markers to average (at least one).
        shoulder: shoulder centre, shape ``(frames, 3)`` or ``(3,)`` [m].
        offset: added to the centroid, shape ``(3,)`` [m].

    Returns:
        ``P_m - S`` per frame, shape ``(frames, 3)`` [m].

    Raises:
        MarkerError: a named marker is missing.
        NonFiniteError: a head marker or the shoulder has a gap (NaN) in some frame;
            nothing is filled here (fill gaps first, :mod:`armposture.mocap`).
        ShapeError: trajectories of different lengths.
    """
    if len(names) == 0:
        raise InputError("give at least one head marker name.")
    trajectories = []
    for name in names:
        try:
            arr = markers[name]
        except KeyError:
            raise MarkerError(
                f"no head marker {name!r}; available: {', '.join(map(str, markers))}"
            ) from None
        arr = as_vectors(arr, f"marker {name!r}", finite=False)
        if arr.ndim != 2:
            raise ShapeError(f"marker {name!r} must have shape (frames, 3), got {arr.shape}.")
        trajectories.append(arr)
    frames = {a.shape[0] for a in trajectories}
    if len(frames) != 1:
        raise ShapeError(f"head markers have different numbers of frames: {sorted(frames)}.")
    stacked = np.stack(trajectories)
    bad = ~np.isfinite(stacked).all(axis=(0, 2))
    if bad.any():
        raise NonFiniteError(
            f"head markers have gaps (NaN) in {int(bad.sum())} frame(s), the first at frame "
            f"{int(np.flatnonzero(bad)[0])}; fill or cut them before computing the target."
        )
    s = as_vectors(shoulder, "shoulder")
    centroid = stacked.mean(axis=0) + as_vectors(offset, "offset")
    try:
        return centroid - s
    except ValueError:
        raise ShapeError(
            f"shoulder shape {s.shape} does not match the head markers {centroid.shape}."
        ) from None
