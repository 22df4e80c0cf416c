"""Checks at the public boundary: shapes, finiteness, dtype.

Each helper returns a clean ``float64`` array or raises a specific
:class:`~armposture.exceptions.ArmPostureError` subclass whose message names the
argument, its shape and how to fix it. Internal code trusts what these return.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .exceptions import InputError, NonFiniteError, ShapeError

__all__ = ["as_array", "as_vectors", "as_broadcast_vectors", "check_finite"]


def check_finite(value: np.ndarray, name: str) -> np.ndarray:
    """Raise :class:`NonFiniteError` if ``value`` holds NaN or inf.

    Args:
        value: array to check.
        name: argument name used in the message.

    Returns:
        ``value`` unchanged.
    """
    if not np.all(np.isfinite(value)):
        bad = np.argwhere(~np.isfinite(value))
        first = tuple(int(i) for i in bad[0]) if bad.size else ()
        raise NonFiniteError(
            f"{name} holds {len(bad)} non-finite value(s) (NaN or inf), the first at index "
            f"{first}; remove or fill the gaps before calling (armposture never guesses them)."
        )
    return value


def as_array(value: Any, name: str, *, finite: bool = True) -> np.ndarray:
    """Convert to a float64 array, optionally checking it is finite.

    Args:
        value: array-like input.
        name: argument name used in messages.
        finite: if true, NaN and inf raise :class:`NonFiniteError`.

    Returns:
        The array as ``float64``.
    """
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(f"{name} must be numeric, got {type(value).__name__}: {exc}") from None
    if finite:
        check_finite(arr, name)
    return arr


def as_vectors(value: Any, name: str, size: int = 3, *, finite: bool = True) -> np.ndarray:
    """Convert to an array of shape ``(..., size)`` of float64.

    Args:
        value: array-like whose last axis has length ``size``.
        name: argument name used in messages.
        size: required length of the last axis (3 for points).
        finite: if true, NaN and inf raise :class:`NonFiniteError`.

    Returns:
        The array, shape ``(..., size)``.
    """
    arr = as_array(value, name, finite=finite)
    if arr.ndim == 0 or arr.shape[-1] != size:
        raise ShapeError(
            f"{name} must have shape (..., {size}) (last axis of length {size}), "
            f"got shape {arr.shape}."
        )
    return arr


def as_broadcast_vectors(size: int = 3, **named: Any) -> list[np.ndarray]:
    """Check several ``(..., size)`` arrays and broadcast them together.

    Args:
        size: required length of the last axis.
        **named: the arrays, by argument name (the names appear in messages).

    Returns:
        The float64 arrays, broadcast to one shape, in the order given.

    Raises:
        ShapeError, NonFiniteError: a malformed array.
        InputError: the shapes do not broadcast.
    """
    arrays = [as_vectors(value, name, size) for name, value in named.items()]
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(named, arrays, strict=True))
        raise InputError(f"shapes do not broadcast: {shapes}.") from None
