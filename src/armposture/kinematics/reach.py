"""The one reach check of armposture: is a wrist inside the arm's reachable shell?

A wrist at distance ``d`` from the shoulder centre is reachable when
``|L1 - L2| (1 - tol) <= d <= (L1 + L2) (1 + tol)`` (``tol`` the relative
:data:`~armposture.kinematics.swivel.GEOMETRY_TOLERANCE`: the shell's surfaces, a
stretched or fully folded arm, count as inside). Every module that checks reach
calls these functions.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_array, as_float
from ..exceptions import NonFiniteError, UnreachableError

__all__ = ["REACH_TOLERANCE", "reach_bounds", "in_reach", "check_reach", "first_index",
           "unreachable"]

#: Relative tolerance of the shell [-] (equal to ``GEOMETRY_TOLERANCE``).
REACH_TOLERANCE = 1e-9


def reach_bounds(upper_arm_length: float, forearm_length: float,
                 tolerance: float = REACH_TOLERANCE) -> tuple[float, float]:
    """The reachable distances ``(lower, upper)`` from the shoulder [m], tolerance included.

    Args:
        upper_arm_length: ``L1`` [m].
        forearm_length: ``L2`` [m].
        tolerance: relative tolerance [-], finite and >= 0.

    Raises:
        InputError, NonFiniteError: a length that is not a finite number > 0, or a
            tolerance that is not a finite number >= 0.
    """
    l1, l2, tol = _lengths(upper_arm_length, forearm_length, tolerance)
    return _bounds(l1, l2, tol)


def _lengths(upper_arm_length: Any, forearm_length: Any,
             tolerance: Any) -> tuple[float, float, float]:
    return (as_float(upper_arm_length, "upper_arm_length", low=0.0, low_open=True, unit="m"),
            as_float(forearm_length, "forearm_length", low=0.0, low_open=True, unit="m"),
            as_float(tolerance, "tolerance", low=0.0))


def _bounds(l1: float, l2: float, tolerance: float) -> tuple[float, float]:
    """:func:`reach_bounds` of checked numbers (the arm's construction)."""
    return (abs(l1 - l2) * (1.0 - tolerance), (l1 + l2) * (1.0 + tolerance))


def in_reach(distance: Any, lower: float, upper: float) -> Any:
    """Whether distances [m] (a float or an array ``(...)``) lie in ``[lower, upper]``.

    NaN (a missing distance) is not in reach. A float gives a bool, an array a
    boolean array.

    Args:
        distance: distances [m], a float or an array ``(...)``; NaN allowed.
        lower: the shell's inner radius [m], one finite number.
        upper: its outer radius [m], one finite number.

    Raises:
        InputError, ShapeError, NonFiniteError: ``distance`` not real numbers (or
            infinite), or a bound that is not one finite number.
    """
    lo = as_float(lower, "lower", unit="m")
    hi = as_float(upper, "upper", unit="m")
    d = distance if type(distance) is float else as_array(distance, "distance", finite=False)
    if np.isinf(d).any():
        raise NonFiniteError("distance holds an infinite value; pass finite distances [m] "
                             "(NaN marks a missing one).", argument="distance")
    return in_reach_kernel(d, lo, hi)


def in_reach_kernel(distance: Any, lower: float, upper: float) -> Any:
    """:func:`in_reach` without checks, for callers whose bounds are checked floats.

    The arm's hot path (one wrist at 1 kHz): no conversion, no validation.

    Args:
        distance: distances [m], a float or an array ``(...)``.
        lower: inner radius [m], a checked float.
        upper: outer radius [m], a checked float.
    """
    if type(distance) is float:
        return lower <= distance <= upper
    d = np.asarray(distance)
    return (d >= lower) & (d <= upper)


def first_index(mask: Any) -> tuple[int, ...]:
    """Index of the first true element of ``mask`` (``()`` for a 0-d mask)."""
    m = np.asarray(mask)
    if m.ndim == 0:
        return ()
    return tuple(int(i) for i in np.unravel_index(int(np.argmax(m)), m.shape))


def check_reach(distance: Any, upper_arm_length: float, forearm_length: float, *,
                tolerance: float = REACH_TOLERANCE, what: str = "wrist",
                index: tuple[int, ...] | None = None) -> None:
    """Raise :class:`UnreachableError` for the first distance outside the shell.

    Args:
        distance: distances from the shoulder [m], a float or an array ``(...)``.
        upper_arm_length: ``L1`` [m].
        forearm_length: ``L2`` [m].
        tolerance: relative tolerance [-].
        what: the name of the point, for the message (``"wrist"``).
        index: report this index instead of the position in ``distance``.

    Raises:
        UnreachableError: with ``index``, ``value`` (the distance [m]), ``lower`` and
            ``upper`` (the shell without tolerance, [m]).
        InputError, ShapeError, NonFiniteError: a malformed argument (a NaN distance
            is out of reach).
    """
    upper_arm_length, forearm_length, tolerance = _lengths(upper_arm_length, forearm_length,
                                                           tolerance)
    if type(distance) is not float:
        distance = as_array(distance, "distance", finite=False)
    check_reach_kernel(distance, upper_arm_length, forearm_length, tolerance=tolerance,
                       what=what, index=index)


def check_reach_kernel(distance: Any, upper_arm_length: float, forearm_length: float, *,
                       tolerance: float = REACH_TOLERANCE, what: str = "wrist",
                       index: tuple[int, ...] | None = None) -> None:
    """:func:`check_reach` without checks, for callers whose arguments are checked.

    Args:
        distance: distances [m], a float or a float array ``(...)``.
        upper_arm_length: ``L1`` [m], a checked float > 0.
        forearm_length: ``L2`` [m], a checked float > 0.
        tolerance: relative tolerance [-], a checked float >= 0.
        what: the name of the point, for the message.
        index: report this index instead of the position in ``distance``.

    Raises:
        UnreachableError: as :func:`check_reach`.
    """
    lo, hi = _bounds(upper_arm_length, forearm_length, tolerance)
    ok = in_reach_kernel(distance, lo, hi)
    if ok is True or np.all(ok):  # a float distance gives a bool: no numpy call
        return
    d = np.asarray(distance, dtype=float)
    i = first_index(~np.asarray(ok))
    raise unreachable(float(d[i]), upper_arm_length, forearm_length,
                      i if index is None else index, what)


def unreachable(distance: float, upper_arm_length: float, forearm_length: float,
                index: tuple[int, ...] | int | None = None,
                what: str = "wrist") -> UnreachableError:
    """The :class:`UnreachableError` of a point at ``distance`` [m] from the shoulder."""
    l1, l2 = upper_arm_length, forearm_length
    at = f" at index {index}" if index not in (None, ()) else ""
    return UnreachableError(
        f"{what} at distance {distance:.6g} m from the shoulder{at} is out of reach: it must "
        f"lie in [{abs(l1 - l2):.6g}, {l1 + l2:.6g}] m (L1 = {l1:.6g} m, L2 = {l2:.6g} m).",
        index=index, value=distance, lower=abs(l1 - l2), upper=l1 + l2)
