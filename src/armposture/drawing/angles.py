"""Orientation angles of the arm and forearm (Soechting-Terzuolo Fig 1) and eq 14.

The angles, all in radians:

* ``theta`` - **elevation of the upper arm**, the angle between the upper arm
  (shoulder to elbow) and the **downward** vertical: 0 with the arm hanging,
  pi/2 with the arm horizontal.
* ``eta`` - **yaw of the upper arm**, the azimuth of its horizontal projection,
  measured in the horizontal plane from the anterior direction, positive towards
  the lateral side (``tan(eta) = Y / X`` in the ST frame below).
* ``beta`` - **elevation of the forearm** (elbow to wrist), the angle between the
  forearm and the **upward** vertical: pi/2 with the forearm horizontal, smaller
  when the hand is raised above the elbow.
* ``alpha`` - **yaw of the forearm**, like ``eta``; negative when the forearm points
  medially (across the body).

The paper's frame ("ST frame" in this package): **X anterior, Y lateral (towards the
side of the moving arm), Z downward**, origin at the shoulder centre. The text of
the paper calls Z "the vertical"; its eq 14, ``z_w = l1 cos(theta) - l2 cos(beta)``,
and its statement that a negative planar elevation puts the upper part of the figure
anterior (Fig 2) both require Z to point **down**, which also makes the frame
right-handed for the right arm and makes a circle drawn clockwise (as the subject
sees it) in the frontal plane have ``b_x = +1``, as the paper says. With Z down and
the two elevations measured from opposite ends of the vertical (the convention of
Soechting and Flanders), eq 14 holds exactly as printed:

    x_w = l1 sin(theta) cos(eta) + l2 sin(beta) cos(alpha)
    y_w = l1 sin(theta) sin(eta) + l2 sin(beta) sin(alpha)
    z_w = l1 cos(theta)          - l2 cos(beta)

Relation to the EXO-UL7 base frame of armposture (x to the subject's right, y
anterior, z up, origin at the shoulder):

* right arm: ``(X, Y, Z) = (y, x, -z)``;
* left arm:  ``(X, Y, Z) = (y, -x, -z)`` (mirror image about x = 0),

so mirrored postures of the two arms have the same orientation angles and every
quantity of the analysis (azimuth, elevation, slant) is the same for both arms.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from .._validation import as_broadcast_arrays, as_float, as_vectors, side_sign
from ..exceptions import InputError, ShapeError

__all__ = [
    "Side",
    "st_from_base",
    "base_from_st",
    "elbow_from_angles",
    "wrist_from_angles",
    "angles_from_positions",
]

Side = Literal["right", "left"]


def st_from_base(points_in_base: Any, side: Side = "right") -> np.ndarray:
    """Express points (or vectors) of the EXO-UL7 base frame in the ST frame.

    Args:
        points_in_base: shape ``(..., 3)``, base frame (x right, y anterior, z up) [m].
        side: the moving arm, ``"right"`` or ``"left"``; sets the lateral direction.

    Returns:
        Shape ``(..., 3)``, ST frame (X anterior, Y lateral, Z down) [m].

    Example:
        >>> st_from_base([0.1, 0.2, 0.3], "right").tolist()
        [0.2, 0.1, -0.3]
    """
    p = as_vectors(points_in_base, "points_in_base")
    s = side_sign(side)
    return np.stack([p[..., 1], s * p[..., 0], -p[..., 2]], axis=-1)


def base_from_st(points_in_st: Any, side: Side = "right") -> np.ndarray:
    """Express points (or vectors) of the ST frame in the EXO-UL7 base frame.

    Inverse of :func:`st_from_base`.

    Args:
        points_in_st: shape ``(..., 3)``, ST frame (X anterior, Y lateral, Z down) [m].
        side: the moving arm, ``"right"`` or ``"left"``.

    Returns:
        Shape ``(..., 3)``, base frame (x right, y anterior, z up) [m].
    """
    p = as_vectors(points_in_st, "points_in_st")
    s = side_sign(side)
    return np.stack([s * p[..., 1], p[..., 0], -p[..., 2]], axis=-1)


def _lengths(upper_arm_length: float, forearm_length: float) -> tuple[float, float]:
    l1 = as_float(upper_arm_length, "upper_arm_length", unit="m")
    l2 = as_float(forearm_length, "forearm_length", unit="m")
    if not (np.isfinite(l1) and np.isfinite(l2) and l1 > 0.0 and l2 > 0.0):
        raise InputError(
            f"segment lengths must be finite and positive [m], got upper_arm_length={l1!r}, "
            f"forearm_length={l2!r}."
        )
    return l1, l2


def elbow_from_angles(theta: Any, eta: Any, upper_arm_length: float) -> np.ndarray:
    """Elbow centre from the upper-arm elevation and yaw (first terms of eq 14).

    Args:
        theta: upper-arm elevation from the downward vertical, shape ``(...)`` [rad].
        eta: upper-arm yaw from anterior towards lateral, shape ``(...)`` [rad].
        upper_arm_length: shoulder-elbow distance l1 [m].

    Returns:
        Elbow centre in the ST frame, shape ``(..., 3)`` [m].

    Raises:
        ShapeError: ``theta`` and ``eta`` do not broadcast together.
    """
    th, et = as_broadcast_arrays(theta=theta, eta=eta)
    l1, _ = _lengths(upper_arm_length, 1.0)
    st = np.sin(th)
    return l1 * np.stack(np.broadcast_arrays(st * np.cos(et), st * np.sin(et), np.cos(th)), -1)


def wrist_from_angles(
    theta: Any,
    eta: Any,
    beta: Any,
    alpha: Any,
    upper_arm_length: float,
    forearm_length: float,
) -> np.ndarray:
    """Wrist centre from the four orientation angles (eq 14), batched.

    Args:
        theta: upper-arm elevation from the downward vertical, shape ``(...)`` [rad].
        eta: upper-arm yaw, shape ``(...)`` [rad].
        beta: forearm elevation from the upward vertical, shape ``(...)`` [rad].
        alpha: forearm yaw, shape ``(...)`` [rad].
        upper_arm_length: l1 [m].
        forearm_length: l2 [m].

    Returns:
        Wrist centre in the ST frame (X anterior, Y lateral, Z down), shape
        ``(..., 3)`` [m]; the four angle arrays broadcast together.

    Example:
        >>> import numpy as np
        >>> w = wrist_from_angles(0.0, 0.0, np.pi / 2, 0.0, 0.3, 0.25)
        >>> np.round(w, 12).tolist()  # arm hanging, forearm horizontal forward
        [0.25, 0.0, 0.3]
    """
    th, et, be, al = as_broadcast_arrays(theta=theta, eta=eta, beta=beta, alpha=alpha)
    l1, l2 = _lengths(upper_arm_length, forearm_length)
    st, sb = np.sin(th), np.sin(be)
    x = l1 * st * np.cos(et) + l2 * sb * np.cos(al)
    y = l1 * st * np.sin(et) + l2 * sb * np.sin(al)
    z = l1 * np.cos(th) - l2 * np.cos(be)
    return np.stack(np.broadcast_arrays(x, y, z), axis=-1)


def angles_from_positions(
    elbow: Any, wrist: Any, shoulder: Any = (0.0, 0.0, 0.0)
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Orientation angles of measured elbow and wrist positions (inverse of eq 14).

    Args:
        elbow: elbow centres in the ST frame, shape ``(..., 3)`` [m].
        wrist: wrist centres in the ST frame, shape ``(..., 3)`` [m].
        shoulder: shoulder centre in the ST frame, shape ``(..., 3)`` [m].

    Returns:
        ``(theta, eta, beta, alpha)``, each of shape ``(...)`` [rad]; elevations in
        ``[0, pi]``, yaws in ``(-pi, pi]`` (a vertical segment has yaw 0).

    Raises:
        ShapeError: if the arrays do not broadcast.
        InputError: if a segment has zero length.
    """
    s = as_vectors(shoulder, "shoulder")
    e = as_vectors(elbow, "elbow")
    w = as_vectors(wrist, "wrist")
    try:
        upper = e - s
        fore = w - e
    except ValueError as exc:
        raise ShapeError(f"shoulder, elbow and wrist must broadcast: {exc}") from None
    lu = np.linalg.norm(upper, axis=-1)
    lf = np.linalg.norm(fore, axis=-1)
    if np.any(lu == 0.0) or np.any(lf == 0.0):
        raise InputError("a segment has zero length (elbow at the shoulder or wrist at the elbow).")
    theta = np.arccos(np.clip(upper[..., 2] / lu, -1.0, 1.0))
    beta = np.arccos(np.clip(-fore[..., 2] / lf, -1.0, 1.0))
    eta = np.arctan2(upper[..., 1], upper[..., 0])
    alpha = np.arctan2(fore[..., 1], fore[..., 0])
    return theta, eta, beta, alpha
