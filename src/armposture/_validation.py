"""Checks at the public boundary: type, shape, finiteness, ranges, tolerances.

Each helper returns a clean value (a ``float64`` array, a ``float``, an ``int`` or a
``str``) or raises a specific :class:`~armposture.exceptions.ArmPostureError`
subclass whose message names the argument, what was wrong with it and how to fix
it. Internal code trusts what these return. They are the one set of validators of
the library: every public function checks its arguments through them.

The rules, in the order they are checked:

* ``None`` is reported as missing ("is None"), never as "non-finite".
* Text (``str``/``bytes``) where a number is expected is refused with its value.
* Complex numbers are refused (their imaginary part would be silently lost by a
  conversion to float), even with a zero imaginary part.
* ``bool`` is not a number here (``True`` as a length is a mistake).
* NaN and infinity are refused unless the argument documents them (``finite=False``).
* Tolerances must be finite and positive: ``atol=nan`` would switch off the check
  it sets, since every comparison with NaN is false.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import numbers
import operator
import os
import sys
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Annotated, Any

import numpy as np

from .exceptions import InputError, NonFiniteError, RotationError, ShapeError

__all__ = [
    "as_array",
    "as_vectors",
    "as_broadcast_vectors",
    "as_float",
    "as_int",
    "as_choice",
    "as_text",
    "check_finite",
    "check_tolerance",
    "as_path",
    "as_rotation_matrices",
    "side_sign",
    "check_fields",
    "CheckedFields",
    "declared_kinds",
    "FieldKind",
    "Positive",
    "NonNegative",
    "Real",
    "Count",
    "NonNegativeInt",
    "Text",
    "PositiveOrNone",
    "CountOrNone",
    "check_instance",
    "as_generator",
    "as_flag",
    "as_instances",
    "as_names",
    "as_number_list",
    "as_int_list",
]


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _refuse_non_numeric(value: Any, name: str, what: str) -> None:
    """Raise for None, text and complex values (shared by the array and scalar checks)."""
    if value is None:
        raise InputError(f"{name} is None; pass {what}.")
    if isinstance(value, str | bytes):
        raise InputError(f"{name} must be {what}, got the text {_describe(value)}.")
    if isinstance(value, complex | np.complexfloating) or (
        isinstance(value, np.ndarray) and np.iscomplexobj(value)
    ):
        raise InputError(
            f"{name} must be real, got a complex value ({_describe(value)}); pass the real "
            f"part explicitly (numpy.real) if the imaginary part is meant to be dropped."
        )


def check_finite(value: np.ndarray, name: str) -> np.ndarray:
    """Raise :class:`NonFiniteError` if ``value`` holds NaN or inf.

    Args:
        value: array to check.
        name: argument name used in the message.

    Returns:
        ``value`` unchanged.
    """
    finite = np.isfinite(value)
    if not np.all(finite):
        bad = np.argwhere(~finite)
        first = tuple(int(i) for i in bad[0]) if bad.size else ()
        sample = float(np.asarray(value)[first]) if bad.size else float(np.asarray(value))
        raise NonFiniteError(
            f"{name} holds {max(len(bad), 1)} non-finite value(s) (NaN or inf), the first "
            f"({sample}) at index {first}; remove or fill the gaps before calling "
            f"(armposture never guesses them)."
        )
    return value


def as_array(value: Any, name: str, *, finite: bool = True) -> np.ndarray:
    """Convert to a float64 array, optionally checking it is finite.

    Args:
        value: array-like input (nested lists, tuples or arrays of real numbers).
        name: argument name used in messages.
        finite: if true, NaN and inf raise :class:`NonFiniteError`.

    Returns:
        The array as ``float64`` (a new array or ``value`` itself when already float64).

    Raises:
        InputError: ``value`` is None, text, complex or boolean.
        ShapeError: ``value`` is ragged or holds non-numbers.
        NonFiniteError: NaN or inf with ``finite=True``.
    """
    _refuse_non_numeric(value, name, "an array of real numbers")
    if isinstance(value, list | tuple) and any(
        v is None or isinstance(v, str | bytes | complex) for v in _flat(value)
    ):
        bad = next(v for v in _flat(value) if v is None or isinstance(v, str | bytes | complex))
        raise InputError(
            f"{name} must hold real numbers only, it holds {_describe(bad)}; "
            f"use NaN (float('nan')) for a missing value where NaN is allowed."
        )
    if isinstance(value, np.ndarray) and value.dtype == object:
        try:
            value = np.asarray(value.tolist())
        except ValueError:
            pass
        _refuse_non_numeric(value, name, "an array of real numbers")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(
            f"{name} must be a numeric array of one regular shape, got "
            f"{type(value).__name__}: {exc}"
        ) from None
    if finite:
        check_finite(arr, name)
    return arr


def _flat(value: Iterable[Any]) -> Iterable[Any]:
    for v in value:
        if isinstance(v, list | tuple):
            yield from _flat(v)
        else:
            yield v


def as_broadcast_arrays(**named: Any) -> list[np.ndarray]:
    """Check several arrays (finite float64) and that they broadcast together.

    Args:
        **named: the arrays, by argument name (the names appear in messages).

    Returns:
        The float64 arrays, in the order given, not broadcast (callers broadcast).

    Raises:
        InputError, ShapeError, NonFiniteError: a malformed array (see :func:`as_array`).
        ShapeError: the shapes do not broadcast together (``argument`` names the first).
    """
    arrays = [as_array(value, name) for name, value in named.items()]
    try:
        np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(named, arrays, strict=True))
        raise ShapeError(
            f"the arrays must broadcast together (one value per sample, or a single "
            f"value for all), got {shapes}.",
            argument=next(iter(named)),
        ) from None
    return arrays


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


def as_broadcast_vectors(size: int = 3, *, finite: bool = True, **named: Any) -> list[np.ndarray]:
    """Check several ``(..., size)`` arrays and broadcast them together.

    Args:
        size: required length of the last axis.
        finite: if true, NaN and inf raise :class:`NonFiniteError`.
        **named: the arrays, by argument name (the names appear in messages).

    Returns:
        The float64 arrays, broadcast to one shape, in the order given.

    Raises:
        ShapeError, NonFiniteError: a malformed array.
        InputError: the shapes do not broadcast.
    """
    arrays = [as_vectors(value, name, size, finite=finite) for name, value in named.items()]
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(named, arrays, strict=True))
        raise ShapeError(f"shapes do not broadcast: {shapes}.") from None


def as_float(
    value: Any,
    name: str,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
    finite: bool = True,
    unit: str = "",
) -> float:
    """Check a real scalar and return it as a Python ``float``.

    Args:
        value: a real number (int, float, numpy scalar or 0-d array).
        name: argument name used in messages.
        low: lower bound (None: unbounded).
        high: upper bound (None: unbounded).
        low_open: exclude ``low`` itself.
        high_open: exclude ``high`` itself.
        finite: refuse NaN and inf (a NaN would pass every range check silently).
        unit: unit written after the numbers in messages (``"m"``, ``"Hz"``).

    Returns:
        The value as ``float``.

    Raises:
        InputError: None, text, complex, bool, an array of more than one value, or
            a value out of range.
        NonFiniteError: NaN or inf with ``finite=True``.
    """
    what = "a real number" + (f" [{unit}]" if unit else "")
    _refuse_non_numeric(value, name, what)
    if isinstance(value, bool | np.bool_):
        raise InputError(f"{name} must be {what}, got the boolean {value!r}.")
    if isinstance(value, np.ndarray):
        if value.size != 1 or value.ndim > 1:
            raise ShapeError(
                f"{name} must be a single number, got an array of shape {value.shape}."
            )
        value = value.reshape(()).item()
    if not isinstance(value, numbers.Real):
        raise InputError(f"{name} must be {what}, got {type(value).__name__} {_describe(value)}.")
    out = float(value)
    if finite and not np.isfinite(out):
        raise NonFiniteError(f"{name} must be a finite number, got {out!r}.")
    if np.isnan(out) and (low is not None or high is not None):
        raise NonFiniteError(f"{name} must be a number, got NaN.")
    u = f" {unit}" if unit else ""
    if low is not None and (out < low or (low_open and out == low)):
        rel = ">" if low_open else ">="
        raise InputError(f"{name} must be {rel} {low:g}{u}, got {out:g}{u}.")
    if high is not None and (out > high or (high_open and out == high)):
        rel = "<" if high_open else "<="
        raise InputError(f"{name} must be {rel} {high:g}{u}, got {out:g}{u}.")
    return out


def check_tolerance(value: Any, name: str, *, unit: str = "") -> float:
    """A tolerance: finite and > 0 (``nan`` would silently disable the check it sets).

    Args:
        value: the tolerance.
        name: argument name used in messages.
        unit: unit used in messages.

    Returns:
        The tolerance as ``float``.

    Raises:
        InputError, NonFiniteError: not a finite positive number.
    """
    return as_float(value, name, low=0.0, low_open=True, unit=unit)


def check_instance(value: Any, name: str, cls: type | tuple[type, ...]) -> Any:
    """Check that an object argument (an arm, a recording, parameters) has its type.

    Args:
        value: the object.
        name: argument name used in messages.
        cls: the expected class (or classes).

    Returns:
        ``value`` unchanged.

    Raises:
        InputError: None or another type (the message names both).
    """
    if not isinstance(value, cls):
        names = " or ".join(c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,)))
        raise InputError(f"{name} must be a {names}, got {_what(value)}.")
    return value


def as_generator(value: Any, name: str = "rng") -> np.random.Generator:
    """Check a random generator argument (seeded by the caller for reproducibility).

    Args:
        value: a :class:`numpy.random.Generator`.
        name: argument name used in messages.

    Returns:
        The generator.

    Raises:
        InputError: anything else (a seed, None, a legacy ``RandomState``).
    """
    if not isinstance(value, np.random.Generator):
        raise InputError(
            f"{name} must be a numpy.random.Generator, for example "
            f"numpy.random.default_rng(seed), got {_what(value)}."
        )
    return value


def check_fields(obj: Any, **kinds: str) -> None:
    """Validate (and convert) the fields of a parameter dataclass, frozen or not.

    Meant for ``__post_init__``: each named field is checked as its kind says and
    replaced by the clean value (a ``float``, ``int`` or ``str``), so that a
    parameter object holds no text, complex, boolean, NaN or out-of-range number.

    Args:
        obj: the dataclass instance.
        **kinds: field name -> ``"positive"`` (finite, > 0), ``"non-negative"``,
            ``"real"`` (finite), ``"count"`` (integer >= 1), ``"index"`` (integer
            >= 0), ``"text"``, or the same followed by ``" or None"``.

    Raises:
        InputError, NonFiniteError, ShapeError: a field of the wrong type or range;
            the message names the class and the field.
    """
    field_kinds: dict[str, tuple[Any, dict[str, Any]]] = {
        "positive": (as_float, {"low": 0.0, "low_open": True}),
        "non-negative": (as_float, {"low": 0.0}),
        "real": (as_float, {}),
        "count": (as_int, {"low": 1}),
        "index": (as_int, {"low": 0}),
        "text": (as_text, {}),
    }
    cls = type(obj).__name__
    for field_name, kind in kinds.items():
        value = getattr(obj, field_name)
        base = kind.removesuffix(" or None")
        if value is None and base != kind:
            continue
        check, options = field_kinds[base]
        object.__setattr__(obj, field_name, check(value, f"{cls}.{field_name}", **options))


class FieldKind(str):
    """A :func:`check_fields` kind carried by an ``Annotated`` field type."""


#: Field types of the parameter dataclasses (:class:`CheckedFields`): the type a
#: type checker sees, and the kind :func:`check_fields` checks on construction.
Positive = Annotated[float, FieldKind("positive")]
NonNegative = Annotated[float, FieldKind("non-negative")]
Real = Annotated[float, FieldKind("real")]
Count = Annotated[int, FieldKind("count")]
NonNegativeInt = Annotated[int, FieldKind("index")]
Text = Annotated[str, FieldKind("text")]
PositiveOrNone = Annotated[float | None, FieldKind("positive or None")]
CountOrNone = Annotated[int | None, FieldKind("count or None")]


def _annotation(cls: type, name: str) -> Any:
    """The type of field ``name``, resolved where a dataclass of ``cls``'s MRO declares it.

    Only a plain or dotted name is resolved (in the declaring module's globals);
    anything else (``"tuple[float, ...]"``) is returned as written. A class that is
    not a dataclass (a mixin annotating attributes for a type checker) declares no
    field and is passed over.
    """
    for klass in cls.__mro__:
        if "__dataclass_fields__" not in vars(klass):
            continue
        declared = inspect.get_annotations(klass)
        if name in declared:
            value = declared[name]
            if not isinstance(value, str):
                return value
            namespace: Any = vars(sys.modules[klass.__module__])
            for part in value.split("."):
                if not part.isidentifier():
                    return value
                namespace = (namespace.get(part) if isinstance(namespace, dict)
                             else getattr(namespace, part, None))
                if namespace is None:
                    return value
            return namespace
    return None


_DECLARED_KINDS: dict[type, dict[str, str]] = {}


def declared_kinds(cls: type) -> dict[str, str]:
    """Field name -> :func:`check_fields` kind of the dataclass ``cls``, in field order.

    A field has a kind when its type is one of :data:`Positive`, :data:`NonNegative`,
    :data:`Real`, :data:`Count`, :data:`NonNegativeInt`, :data:`Text`,
    :data:`PositiveOrNone`, :data:`CountOrNone` (or any ``Annotated[..., FieldKind(k)]``).
    """
    kinds = _DECLARED_KINDS.get(cls)
    if kinds is None:
        kinds = {}
        for f in dataclasses.fields(cls):
            for meta in getattr(_annotation(cls, f.name), "__metadata__", ()):
                if isinstance(meta, FieldKind):
                    kinds[f.name] = str(meta)
        _DECLARED_KINDS[cls] = kinds
    return kinds


class CheckedFields:
    """Base of the parameter dataclasses: each field is checked as its type says.

    A field typed :data:`Positive` (``float``, finite, > 0), :data:`NonNegative`,
    :data:`Real`, :data:`Count` (``int`` >= 1), :data:`NonNegativeInt`, :data:`Text`,
    :data:`PositiveOrNone` or :data:`CountOrNone` is checked by :func:`check_fields`
    on construction (and by :func:`dataclasses.replace`) and replaced by its clean
    value. A subclass with more checks calls ``super().__post_init__()``.
    """

    def __post_init__(self) -> None:
        check_fields(self, **declared_kinds(type(self)))


def as_int(value: Any, name: str, *, low: int | None = None, high: int | None = None) -> int:
    """Check an integer argument (a float with an integer value is accepted).

    Args:
        value: the number.
        name: argument name used in messages.
        low: smallest allowed value (None: unbounded).
        high: largest allowed value (None: unbounded).

    Returns:
        The value as ``int``.

    Raises:
        InputError: None, text, bool, a non-integer or an out-of-range value.
    """
    _refuse_non_numeric(value, name, "an integer")
    if isinstance(value, bool | np.bool_):
        raise InputError(f"{name} must be an integer, got the boolean {value!r}.")
    if isinstance(value, np.ndarray) and value.size == 1 and value.ndim <= 1:
        value = value.reshape(()).item()
    try:
        out = operator.index(value)
    except TypeError:
        if (
            isinstance(value, numbers.Real)
            and np.isfinite(float(value))
            and float(value) == math.trunc(value)
        ):
            out = int(math.trunc(value))
        else:
            raise InputError(
                f"{name} must be an integer, got {type(value).__name__} {_describe(value)}."
            ) from None
    if low is not None and out < low:
        raise InputError(f"{name} must be >= {low}, got {out}.")
    if high is not None and out > high:
        raise InputError(f"{name} must be <= {high}, got {out}.")
    return int(out)


def as_text(value: Any, name: str) -> str:
    """Check a text argument (a ``str``, not None, not bytes).

    Args:
        value: the text.
        name: argument name used in messages.

    Returns:
        The text as a plain ``str`` (a ``numpy.str_`` or other subclass is converted).
    """
    if value is None:
        raise InputError(f"{name} is None; pass a text value.")
    if not isinstance(value, str):
        raise InputError(
            f"{name} must be text (str), got {type(value).__name__} {_describe(value)}."
        )
    return str(value)


def as_choice(value: Any, name: str, choices: Iterable[str]) -> str:
    """Check that ``value`` is one of ``choices`` (exact text).

    Args:
        value: the text.
        name: argument name used in messages.
        choices: the allowed values.

    Returns:
        The value.
    """
    options = list(choices)
    text = as_text(value, name)
    if text not in options:
        raise InputError(
            f"{name} must be one of {', '.join(repr(c) for c in options)}; got {text!r}."
        )
    return text


def as_path(value: Any, name: str = "path") -> Path:
    """Check a file-system path argument (``str`` or ``os.PathLike``, not None).

    Args:
        value: the path.
        name: argument name used in messages.

    Returns:
        The path as :class:`pathlib.Path`.
    """
    if value is None:
        raise InputError(f"{name} is None; pass the path of a file.")
    if not isinstance(value, str | os.PathLike):
        raise InputError(
            f"{name} must be a path (str or pathlib.Path), got {type(value).__name__} "
            f"{_describe(value)}."
        )
    if not os.fspath(value).strip():
        # Path("") is the working directory: an empty name is a mistake, not a request to
        # write there.
        raise InputError(f"{name} is an empty name {_describe(value)}; pass the path of a "
                         "file or folder (\".\" for the working directory).")
    return Path(value)


def as_rotation_matrices(value: Any, name: str = "R", *, atol: float = 1e-6) -> np.ndarray:
    """Check rotation matrices ``(..., 3, 3)``: orthonormal within ``atol``, det = +1.

    Args:
        value: array-like, shape ``(..., 3, 3)``.
        name: argument name used in messages.
        atol: tolerance on ``max |R^T R - I|`` (finite, > 0).

    Returns:
        The matrices as float64 (not re-orthonormalised).

    Raises:
        ShapeError, NonFiniteError, InputError: malformed input.
        RotationError: a matrix is not orthonormal, or is a reflection.
    """
    atol = check_tolerance(atol, "atol")
    R = as_array(value, name)
    if R.ndim < 2 or R.shape[-2:] != (3, 3):
        raise ShapeError(f"{name} must have shape (..., 3, 3), got shape {R.shape}.")
    err = np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max(axis=(-2, -1))
    bad = err > atol
    if np.any(bad):
        idx = tuple(int(i) for i in np.argwhere(bad)[0]) if err.ndim else ()
        raise RotationError(
            f"{name} is not orthonormal: max |R^T R - I| = {float(np.max(err)):.3g} "
            f"(tolerance {atol:g}) for {int(np.count_nonzero(bad))} matrix(ces), the first at "
            f"index {idx}; re-orthonormalise it (for example with an SVD) before calling."
        )
    det = np.linalg.det(R)
    if np.any(det < 0):
        raise RotationError(
            f"{name} holds {int(np.count_nonzero(det < 0))} reflection(s) (det = -1); "
            "a rotation matrix must have det = +1 (check the handedness of your frames)."
        )
    return R


def side_sign(side: object) -> float:
    """The mirror sign of an arm: ``+1.0`` for ``"right"``, ``-1.0`` for ``"left"``.

    Raises:
        InputError: for any other value.
    """
    if isinstance(side, str) and side == "right":
        return 1.0
    if isinstance(side, str) and side == "left":
        return -1.0
    raise InputError(f"side must be 'right' or 'left', got {side!r}.")


def _what(value: Any) -> str:
    return "None" if value is None else f"{type(value).__name__} {_describe(value)}"


def as_flag(value: Any, name: str) -> bool:
    """Check a yes/no argument: ``True`` or ``False`` (a numpy bool too).

    Text such as ``"no"`` and numbers such as ``0`` are refused: as truth values they
    would pass silently (``bool("no")`` is true).

    Args:
        value: the flag.
        name: argument name used in messages.

    Returns:
        The flag as ``bool``.

    Raises:
        InputError: anything else.
    """
    if isinstance(value, bool | np.bool_):
        return bool(value)
    raise InputError(f"{name} must be True or False, got {_what(value)}.")


def _as_list(value: Any, name: str, what: str, *, empty: bool) -> list[Any]:
    """A list, tuple or 1-d array as a list (not text, not a mapping, not a scalar)."""
    if value is None:
        raise InputError(f"{name} is None; pass a list of {what}.")
    if isinstance(value, str | bytes | Mapping) or not isinstance(value, Sequence | np.ndarray) or (
            isinstance(value, np.ndarray) and value.ndim == 0):
        raise InputError(f"{name} must be a list of {what}, got {_what(value)}.")
    items = list(value)
    if not items and not empty:
        raise InputError(f"{name} is empty; pass at least one of {what}.")
    return items


def as_instances(
    value: Any, name: str, cls: type | tuple[type, ...], *, empty: bool = True
) -> list[Any]:
    """Check a list (or tuple) of objects of one type: trials, subjects, conditions.

    Args:
        value: the sequence.
        name: argument name used in messages (``name[i]`` for an item).
        cls: the type of every item (or a tuple of types).
        empty: allow an empty sequence.

    Returns:
        The items as a list.

    Raises:
        InputError: None, text, a mapping or a scalar; an item of another type; an
            empty sequence with ``empty=False``.
    """
    names = " or ".join(c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,)))
    items = _as_list(value, name, names, empty=empty)
    for i, item in enumerate(items):
        check_instance(item, f"{name}[{i}]", cls)
    return items


def as_names(
    value: Any, name: str, choices: Iterable[str], *, empty: bool = True
) -> tuple[str, ...]:
    """Check a list of names, each one of ``choices`` (estimators, hold modes).

    A bare text is refused (``"one"`` would be read letter by letter).

    Args:
        value: the names.
        name: argument name used in messages.
        choices: the allowed names.
        empty: allow an empty list.

    Returns:
        The names as a tuple.

    Raises:
        InputError: not a list of text, or a name not among ``choices``.
    """
    options = list(choices)
    items = _as_list(value, name, "names (" + ", ".join(map(repr, options)) + ")", empty=empty)
    return tuple(as_choice(item, f"{name}[{i}]", options) for i, item in enumerate(items))


def as_number_list(
    value: Any, name: str, *, low: float | None = None, low_open: bool = False, unit: str = ""
) -> tuple[float, ...]:
    """Check a non-empty list of finite real numbers (scales, lever arms).

    Args:
        value: the numbers (a list, tuple or 1-d array).
        name: argument name used in messages (``name[i]`` for an item).
        low: smallest allowed value (None: unbounded).
        low_open: exclude ``low`` itself.
        unit: unit used in messages.

    Returns:
        The numbers as a tuple of ``float``.
    """
    items = _as_list(value, name, "numbers", empty=False)
    return tuple(as_float(v, f"{name}[{i}]", low=low, low_open=low_open, unit=unit)
                 for i, v in enumerate(items))


def as_int_list(value: Any, name: str, *, low: int | None = None) -> tuple[int, ...]:
    """Check a non-empty list of integers (seeds, target numbers).

    Args:
        value: the integers (a list, tuple or 1-d array).
        name: argument name used in messages (``name[i]`` for an item).
        low: smallest allowed value (None: unbounded).

    Returns:
        The integers as a tuple of ``int``.
    """
    items = _as_list(value, name, "integers", empty=False)
    return tuple(as_int(v, f"{name}[{i}]", low=low) for i, v in enumerate(items))
