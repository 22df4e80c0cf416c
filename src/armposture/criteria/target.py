"""The virtual target of Criterion I: the mouth, relative to the shoulder.

Three sources:

* :func:`mouth_target`: a fixed point relative to the shoulder centre from body
  height and the anthropometric proportions in ``criteria/criterion_one.toml``
  (right arm; the left arm is the mirror image about the sagittal plane). The mouth
  is on the body's **midline**: medial of the shoulder joint centre by half the
  shoulder breadth, :data:`SHOULDER_BREADTH_PER_HEIGHT` / 2 = 0.1295 H (0.227 m
  for H = 1.75 m). 0.259 H is the whole shoulder breadth of Drillis and Contini's
  proportions (Winter 2009, Fig 4.1), from one shoulder to the other; the distance
  from a shoulder to the midline is half of it, not all of it;
* :func:`mouth_on_midline`: the same point, with the midline taken from thorax
  markers of a recording (sternum, C7, T8, ... all lie on the midline) or from the
  other shoulder centre when the recording has them, frame by frame;
* :func:`target_from_head_markers`: from head markers of a recording, the centroid
  of the markers (the head centre of paper 004, Fig 5a) plus an optional offset,
  frame by frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .._validation import as_float, as_vectors, check_instance
from ..exceptions import InputError, MarkerError, NonFiniteError, ShapeError
from .config import CriterionOneConfig, load_criterion_one

__all__ = ["SHOULDER_BREADTH_PER_HEIGHT", "mouth_target", "mouth_on_midline",
           "target_from_head_markers"]

#: Shoulder breadth (one shoulder to the other) as a fraction of body height:
#: Drillis and Contini (1966) as drawn in Winter (2009, Fig 4.1). The midline is
#: half of it medial of each shoulder.
SHOULDER_BREADTH_PER_HEIGHT = 0.259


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
    height = as_float(height, "height", unit="m")
    if config is not None:
        check_instance(config, "config", CriterionOneConfig)
    if not (0.5 < height < 2.5):
        raise InputError(f"height must be a body height in metres in (0.5, 2.5), got {height}.")
    if side is not None and (not isinstance(side, str) or side not in ("right", "left")):
        raise InputError(f"side must be 'right', 'left' or None, got {side!r}.")
    config = config or load_criterion_one()
    return config.target_in_shoulder(height, side)


def mouth_on_midline(
    height: float,
    shoulder: Any,
    *,
    midline_points: Any = None,
    other_shoulder: Any = None,
    side: str = "right",
    config: CriterionOneConfig | None = None,
) -> np.ndarray:
    """The mouth relative to the shoulder centre, on the body's midline, frame by frame.

    The forward and upward offsets are those of :func:`mouth_target` (body height
    proportions). The medial offset is the distance from the shoulder to the
    midline: from the recording when it has the markers, else from the anthropometry
    (:data:`SHOULDER_BREADTH_PER_HEIGHT` / 2, :func:`mouth_target`):

    * ``midline_points``: markers on the midline (for example ``IJ``/``STER``,
      ``XP``/``XIPH``, ``C7``, ``T8``), the midline at their mean x;
    * ``other_shoulder``: the other shoulder joint centre, the midline halfway
      between the two shoulders.

    Args:
        height: body height [m].
        shoulder: the arm's shoulder centre, shape ``(3,)`` or ``(frames, 3)`` [m],
            in the arm's base-frame orientation (x to the subject's right).
        midline_points: shape ``(k, 3)`` or ``(frames, k, 3)`` [m], same frame.
        other_shoulder: shape ``(3,)`` or ``(frames, 3)`` [m], same frame.
        side: the arm, ``"right"`` or ``"left"``.
        config: Criterion I parameters (default ``criteria/criterion_one.toml``).

    Returns:
        ``P_m - S``, shape ``(3,)`` or ``(frames, 3)`` [m].

    Raises:
        InputError: both ``midline_points`` and ``other_shoulder`` given, or a
            midline on the wrong side of the shoulder (markers or shoulders swapped).
        NonFiniteError: NaN in a marker or shoulder (fill gaps first).

    Example:
        >>> import numpy as np
        >>> s = np.array([0.20, 0.0, 1.40])      # right shoulder, x right
        >>> m = mouth_on_midline(1.75, s, other_shoulder=np.array([-0.18, 0.0, 1.40]))
        >>> [round(float(v), 4) for v in m]      # midline at x = 0.01: 0.19 m medial
        [-0.19, 0.0805, 0.1295]
    """
    base = mouth_target(height, side, config)
    s = as_vectors(shoulder, "shoulder")
    if midline_points is not None and other_shoulder is not None:
        raise InputError("give midline_points or other_shoulder, not both.")
    if midline_points is None and other_shoulder is None:
        return np.broadcast_to(base, s.shape).copy()
    if midline_points is not None:
        pts = as_vectors(midline_points, "midline_points")
        if pts.ndim < 2:
            raise ShapeError(f"midline_points must have shape (k, 3) or (frames, k, 3), got "
                             f"{pts.shape}.")
        mid_x = pts[..., 0].mean(axis=-1)
    else:
        mid_x = 0.5 * (as_vectors(other_shoulder, "other_shoulder")[..., 0] + s[..., 0])
    try:
        medial = mid_x - s[..., 0]
    except ValueError:
        raise ShapeError(f"shoulder {s.shape} and the midline {np.shape(mid_x)} have different "
                         "numbers of frames.") from None
    wrong = medial * np.sign(base[0]) <= 0.0
    if np.any(wrong):
        raise InputError(
            f"the midline is not medial of the {side} shoulder in "
            f"{int(np.count_nonzero(wrong))} frame(s) (x to the subject's right expected): "
            "check the side and the marker names.")
    out = np.broadcast_to(base, np.broadcast(medial[..., None], base).shape).copy()
    out[..., 0] = medial
    return out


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
    from .._validation import as_instances

    check_instance(markers, "markers", Mapping)
    if len(as_instances(names, "names", str)) == 0:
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
