"""The one angle wrap of armposture."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .._validation import as_array
from ..exceptions import NonFiniteError, ShapeError

__all__ = ["TWO_PI", "wrap_angle", "wrap_angle_closed_below", "angle_distance"]

#: ``2 pi`` [rad].
TWO_PI = 2.0 * math.pi


def wrap_angle(x: Any) -> Any:
    """Wrap angles into ``(-pi, pi]`` [rad].

    Computed as ``-((pi - x) mod 2 pi - pi)``: ``pi`` maps to ``pi`` and ``-pi`` to
    ``pi``. Works element-wise on arrays of any shape and on Python floats (a float
    in gives a float out, with the bits of the array formula).

    Args:
        x: angles [rad], a float or an array of shape ``(...)``. NaN marks a missing
            angle and stays NaN; an infinite angle has no wrap and is refused.

    Returns:
        The wrapped angles [rad], same shape (a float for a float).

    Raises:
        InputError, ShapeError: ``x`` is None, text, complex or not numeric.
        NonFiniteError: ``x`` holds an infinity.
    """
    if type(x) is float:  # the hot path: one comparison (an infinity gives NaN here)
        r = -((-x + math.pi) % TWO_PI - math.pi)
        if r == r or x != x:
            return r
    return -((-_angles(x, "x") + np.pi) % TWO_PI - np.pi)


def wrap_angle_closed_below(x: Any) -> Any:
    """Wrap angles into ``[-pi, pi)`` [rad]: the other half-open convention.

    Computed as ``(x + pi) mod 2 pi - pi``: ``-pi`` maps to ``-pi`` and ``pi`` to
    ``-pi``. The angles are those of :func:`wrap_angle` except at ``-pi``, but the
    bits differ in the last place for about one angle in six; the drawing study,
    the trajectory optimum and Criterion II use this formula, and the numbers stored
    in ``tests/reference/metrics_quick.json`` keep its bits. New code uses
    :func:`wrap_angle`.

    Args:
        x: angles [rad], a float or an array of shape ``(...)``; NaN stays NaN, an
            infinity is refused (as for :func:`wrap_angle`).

    Returns:
        The wrapped angles [rad], same shape (a float for a float).

    Raises:
        InputError, ShapeError, NonFiniteError: as :func:`wrap_angle`.
    """
    if type(x) is float:
        r = (x + math.pi) % TWO_PI - math.pi
        if r == r or x != x:
            return r
    return (_angles(x, "x") + np.pi) % TWO_PI - np.pi


def angle_distance(a: Any, b: Any) -> Any:
    """Distance on the circle between angles ``a`` and ``b`` [rad], in ``[0, pi]``.

    Args:
        a: angles [rad], a float or an array (NaN: a missing angle, gives NaN).
        b: angles [rad], broadcast with ``a``.

    Returns:
        ``|wrap_angle(a - b)|`` [rad].

    Raises:
        InputError, ShapeError, NonFiniteError: as :func:`wrap_angle`, naming ``a``
            or ``b``.
    """
    if type(a) is float and type(b) is float:
        r = -((-(a - b) + math.pi) % TWO_PI - math.pi)  # wrap_angle(a - b), inlined
        if r == r:
            return abs(r)
    x, y = _angles(a, "a"), _angles(b, "b")
    try:
        d = x - y
    except ValueError:
        raise ShapeError(f"a {np.shape(x)} and b {np.shape(y)} must broadcast together.",
                         argument="b") from None
    return abs(wrap_angle(d))


_REAL_SCALARS = (np.floating, np.integer)


def _angles(x: Any, name: str) -> Any:
    """``x`` as a real array (or a float) without infinities; NaN passes through."""
    # a float (a finite one takes the callers' fast path) or a numpy scalar: no array
    # round trip
    if type(x) is float or isinstance(x, _REAL_SCALARS):
        if math.isinf(x):
            raise NonFiniteError(f"{name} must be a finite angle [rad] (or NaN for a missing "
                                 f"one), got {x!r}.", argument=name)
        return x
    if isinstance(x, np.ndarray) and x.dtype.kind in "fiu":
        arr = x  # already real: no conversion (the batched paths)
    else:
        arr = as_array(x, name, finite=False)
    if np.isinf(arr).any():
        raise NonFiniteError(f"{name} holds an infinite angle; pass finite angles [rad] "
                             "(NaN marks a missing one).", argument=name)
    return arr
