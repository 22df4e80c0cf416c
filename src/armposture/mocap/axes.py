"""Axis conventions: from the laboratory frame of a recording to the arm's base frame.

The arm's base frame (docs/CONTRACT.md) has **x to the subject's right, y forward
(anterior), z up**, origin at the shoulder joint centre. Two ways to get there:

* a *declared* lab convention, a string such as ``"x forward, y up, z right"``
  (kineticstoolkit's wheelchair lab) or ``"x backward, y right, z up"``
  (the pyomeca box-lifting lab): :func:`base_from_lab_matrix` turns it into the
  constant rotation ``R`` with ``p_base = R @ (p_lab - shoulder)``;
* a *thorax frame from markers* (ISB recommendation, Wu et al. 2005, with the axes
  renamed to the base frame): z up from the midpoint of the xiphoid process and T8
  (or T10) to the midpoint of the incisura jugularis and C7 (or T1); x right,
  normal to the plane of IJ, C7 and that lower midpoint; y forward = z x x.
  :func:`thorax_rotation` gives one rotation per frame, so the swivel reference
  ``a = (0, 0, -1)`` is "down along the trunk" even when the subject leans.
"""

from __future__ import annotations

import numpy as np

from .._validation import (
    as_array,
    as_broadcast_vectors,
    as_rotation_matrices,
    as_text,
    as_vectors,
)
from ..exceptions import InputError, NonFiniteError, ShapeError, SingularConfigurationError

__all__ = [
    "BASE_AXES",
    "parse_axes",
    "base_from_lab_matrix",
    "thorax_rotation",
    "to_base_frame",
]

#: The base frame's axes, in words.
BASE_AXES = "x right, y forward, z up"

_DIRECTIONS: dict[str, np.ndarray] = {
    "right": np.array([1.0, 0.0, 0.0]),
    "left": np.array([-1.0, 0.0, 0.0]),
    "forward": np.array([0.0, 1.0, 0.0]),
    "anterior": np.array([0.0, 1.0, 0.0]),
    "backward": np.array([0.0, -1.0, 0.0]),
    "posterior": np.array([0.0, -1.0, 0.0]),
    "up": np.array([0.0, 0.0, 1.0]),
    "superior": np.array([0.0, 0.0, 1.0]),
    "down": np.array([0.0, 0.0, -1.0]),
    "inferior": np.array([0.0, 0.0, -1.0]),
}


def parse_axes(text: str) -> dict[str, str]:
    """Parse ``"x forward, y up, z right"`` into ``{"x": "forward", ...}``.

    Raises:
        InputError: not three axes with known, mutually orthogonal directions.
    """
    text = as_text(text, "text")
    out: dict[str, str] = {}
    for part in text.replace(";", ",").split(","):
        words = part.strip().lower().split()
        if len(words) != 2 or words[0] not in ("x", "y", "z") or words[1] not in _DIRECTIONS:
            raise InputError(
                f"cannot read axis convention {text!r}: write it as 'x <dir>, y <dir>, z <dir>' "
                f"with <dir> one of {', '.join(_DIRECTIONS)}"
            )
        out[words[0]] = words[1]
    if set(out) != {"x", "y", "z"}:
        raise InputError(f"axis convention {text!r} must name x, y and z once each")
    return out


def base_from_lab_matrix(text: str) -> np.ndarray:
    """Rotation ``R`` (3, 3) with ``p_base = R @ p_lab`` for a declared lab convention.

    Raises:
        InputError: unreadable convention, or one that is not a right-handed rotation
            (a mirror), which would turn the right arm into a left arm.
    """
    axes = parse_axes(text)
    # Column j of R is where lab axis j points, written in base coordinates.
    r = np.stack([_DIRECTIONS[axes[a]] for a in "xyz"], axis=1)
    det = np.linalg.det(r)
    if not np.isclose(det, 1.0):
        raise InputError(
            f"axis convention {text!r} is not a right-handed rotation of {BASE_AXES!r} "
            f"(determinant {det:+.0f}); check the file's axes."
        )
    return r


def thorax_rotation(ij: np.ndarray, c7: np.ndarray, px: np.ndarray, t8: np.ndarray) -> np.ndarray:
    """Per-frame rotation from the lab frame to the thorax-aligned base frame.

    Args:
        ij: incisura jugularis (sternal notch), shape ``(frames, 3)`` [m], lab frame.
        c7: spinous process of C7 (or T1), same shape.
        px: xiphoid process, same shape.
        t8: spinous process of T8 (or T10), same shape.

    Returns:
        ``R`` of shape ``(frames, 3, 3)`` with ``p_base = R @ p_lab`` (rows are the
        thorax axes right, forward, up in lab coordinates); NaN in frames where a
        marker is missing.

    Raises:
        SingularConfigurationError: the four markers are collinear in a frame.
    """
    ij, c7, px, t8 = (
        _no_inf(v, n) for v, n in zip(
            as_broadcast_vectors(finite=False, ij=ij, c7=c7, px=px, t8=t8),
            ("ij", "c7", "px", "t8"), strict=True)
    )
    upper = 0.5 * (ij + c7)
    lower = 0.5 * (px + t8)
    up = upper - lower
    forward_raw = ij - c7
    right = np.cross(forward_raw, up)
    with np.errstate(invalid="ignore", divide="ignore"):
        up = up / np.linalg.norm(up, axis=-1, keepdims=True)
        norm = np.linalg.norm(right, axis=-1, keepdims=True)
        if np.any(norm[np.isfinite(norm)] < 1e-9):
            raise SingularConfigurationError("thorax markers are collinear in some frame")
        right = right / norm
    forward = np.cross(up, right)
    return np.stack([right, forward, up], axis=-2)


def to_base_frame(points: np.ndarray, origin: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Express lab points in the base frame: ``R @ (p - origin)``.

    Args:
        points: shape ``(frames, 3)`` [m] in the lab frame.
        origin: shape ``(frames, 3)`` or ``(3,)``: the shoulder centre in the lab frame.
        rotation: ``(3, 3)`` or ``(frames, 3, 3)`` from :func:`base_from_lab_matrix` or
            :func:`thorax_rotation` (NaN in frames where the thorax was not seen).

    Returns:
        Shape ``(frames, 3)`` [m].
    """
    pts = _no_inf(as_vectors(points, "points", finite=False), "points")
    o = _no_inf(as_vectors(origin, "origin", finite=False), "origin")
    r = _no_inf(as_array(rotation, "rotation", finite=False), "rotation")
    if r.ndim < 2 or r.shape[-2:] != (3, 3):
        raise ShapeError(f"rotation must have shape (3, 3) or (frames, 3, 3), got {r.shape}.")
    seen = np.all(np.isfinite(r), axis=(-2, -1))  # NaN frames (markers missing) pass through
    if np.any(~seen & ~np.all(np.isnan(r), axis=(-2, -1))):
        raise NonFiniteError(
            "rotation holds a matrix that is partly NaN; a frame not seen is all NaN."
        )
    as_rotation_matrices(r[seen] if r.ndim > 2 else (r if seen else np.eye(3)), "rotation")
    try:
        p = pts - o
        return np.einsum("...ij,...j->...i", r, p)
    except ValueError:
        raise ShapeError(
            f"points {pts.shape}, origin {o.shape} and rotation {r.shape} do not broadcast "
            f"(one origin/rotation, or one per frame)."
        ) from None


def _no_inf(values: np.ndarray, name: str) -> np.ndarray:
    """NaN marks a missing sample and passes through; infinity is refused."""
    if np.isinf(values).any():
        raise NonFiniteError(f"{name} holds an infinite value; a missing sample is NaN, never inf.")
    return values
