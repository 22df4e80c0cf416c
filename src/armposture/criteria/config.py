"""Parameter files of the criteria: locate, load and validate the TOML in ``criteria/``.

The files live in ``<repo>/criteria/`` in a checkout and in
``armposture/_data/criteria/`` in an installed wheel (``pyproject.toml``
force-includes the folder); :func:`criteria_dir` finds either. Every value is
checked on loading: a missing key, a wrong type or an out-of-range value raises
:class:`~armposture.exceptions.ConfigError` naming the file, the key and the value.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .._validation import (
    CheckedFields,
    Count,
    CountOrNone,
    NonNegativeInt,
    Positive,
    PositiveOrNone,
    Text,
    as_choice,
    as_float,
    as_instances,
    as_int,
    as_path,
    as_text,
    as_vectors,
)
from ..exceptions import ConfigError, InputError

__all__ = [
    "ELBOW_CHOICES",
    "JACOBIAN_CHOICES",
    "FILTER_METHODS",
    "CriterionOneConfig",
    "CriterionTwoConfig",
    "CombinedConfig",
    "criteria_dir",
    "load_criterion_one",
    "load_criterion_two",
    "load_combined",
]

#: Elbow choices in the plane through shoulder, wrist and target (see criterion_one.toml).
ELBOW_CHOICES = ("away_from_target", "toward_target", "max_abs_projection")
#: Manipulability ellipsoids of the brute force (see criterion_one.toml).
JACOBIAN_CHOICES = ("shoulder_angular_velocity", "joint_rates")
#: Filters of measured wrist trajectories (see criterion_two.toml).
FILTER_METHODS = ("savgol", "butterworth", "none")


def criteria_dir() -> Path:
    """Folder holding the criteria TOML files.

    Returns:
        ``<repo>/criteria`` in an editable checkout, else the copy packaged in the
        wheel (``armposture/_data/criteria``).

    Raises:
        ConfigError: neither folder exists (broken installation).
    """
    package = Path(__file__).resolve().parents[1]  # .../armposture
    candidates = (package.parents[1] / "criteria", package / "_data" / "criteria")
    for folder in candidates:
        if (folder / "criterion_one.toml").is_file():
            return folder
    raise ConfigError(
        "criteria parameter files not found in "
        + " or ".join(str(c) for c in candidates)
        + "; reinstall armposture or pass the file path explicitly."
    )


#: Parsed TOML by file content (parsing is ~0.1 ms, reading a few us): the loaders
#: run at the start of every Criterion II call and stream. The dicts are read only.
_PARSED: dict[bytes, dict[str, Any]] = {}


def _read(path: Path | str | None, default_name: str) -> tuple[dict[str, Any], Path]:
    path = as_path(path, "path") if path is not None else criteria_dir() / default_name
    if path.is_dir():
        raise ConfigError(f"{path}: a folder, not a parameter file (path: a .toml file).")
    try:
        with open(path, "rb") as handle:
            raw = handle.read()
        data = _PARSED.get(raw)
        if data is None:
            data = tomllib.loads(raw.decode("utf-8"))
            if len(_PARSED) >= 64:
                _PARSED.clear()
            _PARSED[raw] = data
        return data, path
    except FileNotFoundError:
        raise ConfigError(f"{path}: parameter file not found.") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not valid TOML (UTF-8 text): {exc}") from None


def _get(data: dict[str, Any], path: Path, key: str) -> Any:
    node: Any = data
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ConfigError(f"{path}: missing key {key!r}.")
        node = node[part]
    return node


def _number(data, path, key, *, low=-math.inf, high=math.inf, low_open=False) -> float:
    value = _get(data, path, key)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ConfigError(f"{path}: key {key!r} must be a finite number, got {value!r}.")
    value = float(value)
    too_low = value <= low if low_open else value < low
    if too_low or value > high:
        bracket = "(" if low_open else "["
        raise ConfigError(
            f"{path}: key {key!r} = {value!r} is outside {bracket}{low}, {high}]."
        )
    return value


def _integer(data, path, key, *, low: int) -> int:
    value = _get(data, path, key)
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ConfigError(f"{path}: key {key!r} must be an integer >= {low}, got {value!r}.")
    return int(value)


def _vector(data, path, key, size: int = 3) -> tuple[float, ...]:
    value = _get(data, path, key)
    if (
        not isinstance(value, list)
        or len(value) != size
        or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
            for v in value
        )
    ):
        raise ConfigError(f"{path}: key {key!r} must be a list of {size} finite numbers, "
                          f"got {value!r}.")
    return tuple(float(v) for v in value)


def _vector3(data, path, key) -> tuple[float, float, float]:
    x, y, z = _vector(data, path, key, 3)
    return x, y, z


def _choice(data, path, key, choices: tuple[str, ...]) -> str:
    value = _get(data, path, key)
    if value not in choices:
        raise ConfigError(f"{path}: key {key!r} = {value!r} is not one of {', '.join(choices)}.")
    return str(value)


@dataclass(frozen=True)
class CriterionOneConfig(CheckedFields):
    """Parameters of Criterion I (``criteria/criterion_one.toml``).

    Attributes:
        target_per_height: mouth relative to the right shoulder centre, base frame,
            as a fraction of body height, shape ``(3,)`` [m/m].
        reference: swivel reference vector ``a``, shape ``(3,)``.
        elbow_choice: one of :data:`ELBOW_CHOICES`.
        resolution: brute-force grid step [rad].
        jacobian: one of :data:`JACOBIAN_CHOICES`.
        source: the file it was read from.
    """

    target_per_height: tuple[float, float, float]
    reference: tuple[float, float, float]
    elbow_choice: str
    resolution: Positive
    jacobian: str
    source: Text = ""

    def __post_init__(self) -> None:
        put = object.__setattr__
        for name in ("target_per_height", "reference"):
            put(self, name, _three(getattr(self, name), f"CriterionOneConfig.{name}"))
        as_choice(self.elbow_choice, "CriterionOneConfig.elbow_choice", ELBOW_CHOICES)
        as_choice(self.jacobian, "CriterionOneConfig.jacobian", JACOBIAN_CHOICES)
        super().__post_init__()  # the typed fields

    def target_in_shoulder(self, height: float, side: str | None = "right"):
        """Target relative to the shoulder centre for a subject [m], shape ``(3,)``.

        Args:
            height: body height [m].
            side: ``"right"`` or ``"left"`` (x mirrored) or None (as the right arm).
        """
        import numpy as np

        t = np.asarray(self.target_per_height, dtype=np.float64) * float(height)
        if side == "left":
            t[0] = -t[0]
        return t


@dataclass(frozen=True)
class CriterionTwoConfig(CheckedFields):
    """Parameters of Criterion II (``criteria/criterion_two.toml``).

    Attributes:
        filter_method: one of :data:`FILTER_METHODS`.
        window_length: Savitzky-Golay window [samples], odd, the same at every
            sampling rate; None when the window is given in seconds (``window_s``).
        polyorder: Savitzky-Golay polynomial order (< window_length).
        cutoff_hz: Butterworth cut-off frequency [Hz].
        order: Butterworth order.
        resolution: swivel grid step of the global search [rad].
        local_resolution: step of the local grids around the best angle [rad].
        joints: 1-based joints whose work enters eq 103.
        locked_wrist: q5..q7 during reaching [rad].
        source: the file it was read from.
        window_s: Savitzky-Golay window [s] (key ``filter.window_s``), or None when it
            is given in samples (``window_length``); the count at a sampling rate is
            :meth:`window_samples`.
    """

    filter_method: str
    window_length: CountOrNone
    polyorder: NonNegativeInt
    cutoff_hz: Positive
    order: Count
    resolution: Positive
    local_resolution: Positive
    joints: tuple[int, ...]
    locked_wrist: tuple[float, float, float]
    source: Text = ""
    window_s: PositiveOrNone = None

    def __post_init__(self) -> None:
        as_choice(self.filter_method, "CriterionTwoConfig.filter_method", FILTER_METHODS)
        super().__post_init__()  # the typed fields
        joints = as_instances(self.joints, "CriterionTwoConfig.joints", object, empty=False)
        object.__setattr__(self, "joints", tuple(
            as_int(j, f"CriterionTwoConfig.joints[{i}]", low=1, high=7)
            for i, j in enumerate(joints)))
        object.__setattr__(self, "locked_wrist",
                           _three(self.locked_wrist, "CriterionTwoConfig.locked_wrist"))

    def window_samples(self, rate: float) -> int:
        """The Savitzky-Golay window [samples] at a sampling rate.

        ``window_length`` when the window is given in samples; else the odd number
        of samples nearest ``window_s x rate``, ``2 floor(window_s rate / 2) + 1``, at
        least the smallest odd number above ``polyorder + 1`` (11 samples for the
        packaged 0.11 s at 100 Hz, 5 at 50 Hz; 22 samples, at 200 Hz, give 23).

        Args:
            rate: sampling rate [Hz], positive.

        Returns:
            The window length [samples], odd.
        """
        if self.window_s is None:
            if self.window_length is None:
                raise ConfigError(f"{self.source or 'CriterionTwoConfig'}: give "
                                  "filter.window_s [s] or filter.window_length [samples].")
            return self.window_length
        n = 2 * int(math.floor(self.window_s * rate / 2.0)) + 1
        return max(n, self.polyorder + 2 + (self.polyorder + 3) % 2)


@dataclass(frozen=True)
class CombinedConfig:
    """Parameters of the combined estimator (``criteria/combined.toml``).

    Attributes:
        weight: weight of Criterion I in ``[0, 1]``.
        source: the file it was read from.
    """

    weight: float
    source: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "weight", as_float(self.weight, "CombinedConfig.weight",
                                                    low=0.0, high=1.0))
        as_text(self.source, "CombinedConfig.source")


def _three(value: Any, name: str) -> tuple[float, float, float]:
    """A finite 3-vector field as a tuple of floats."""
    v = as_vectors(value, name)
    if v.shape != (3,):
        raise InputError(f"{name} must have shape (3,), got shape {v.shape}.")
    return (float(v[0]), float(v[1]), float(v[2]))


def load_criterion_one(path: Path | str | None = None) -> CriterionOneConfig:
    """Load and validate ``criterion_one.toml`` (the packaged file by default).

    Args:
        path: another TOML file with the keys ``target.position_per_height``,
            ``swivel.reference``, ``elbow.choice``, ``brute_force.resolution`` and
            ``brute_force.jacobian``.

    Returns:
        The :class:`CriterionOneConfig`.

    Raises:
        ConfigError: missing file or key, wrong type, a zero reference vector, an
            unknown choice, a resolution outside ``(0, pi/4]``.
    """
    data, path = _read(path, "criterion_one.toml")
    reference = _vector3(data, path, "swivel.reference")
    if math.hypot(*reference) == 0.0:
        raise ConfigError(f"{path}: key 'swivel.reference' must be non-zero, got {reference}.")
    return CriterionOneConfig(
        target_per_height=_vector3(data, path, "target.position_per_height"),
        reference=reference,
        elbow_choice=_choice(data, path, "elbow.choice", ELBOW_CHOICES),
        resolution=_number(data, path, "brute_force.resolution", low=0.0, high=math.pi / 4,
                           low_open=True),
        jacobian=_choice(data, path, "brute_force.jacobian", JACOBIAN_CHOICES),
        source=str(path),
    )


def load_criterion_two(path: Path | str | None = None) -> CriterionTwoConfig:
    """Load and validate ``criterion_two.toml`` (the packaged file by default).

    Args:
        path: another TOML file with the ``filter``, ``search`` and ``dynamics``
            tables of the packaged one. The Savitzky-Golay window is either
            ``filter.window_s`` [s] (the packaged file: the count follows the sampling
            rate, :meth:`CriterionTwoConfig.window_samples`) or ``filter.window_length``
            [samples] (the same count at every rate), not both.

    Returns:
        The :class:`CriterionTwoConfig`.

    Raises:
        ConfigError: missing file or key, wrong type, both or neither window key, an
            even window, a window in seconds that is not positive, a polynomial order
            not in ``[2, window)``, joints not distinct among 1..4.
    """
    data, path = _read(path, "criterion_two.toml")
    filt = data.get("filter")
    given = [k for k in ("window_s", "window_length") if isinstance(filt, dict) and k in filt]
    if len(given) == 2:
        raise ConfigError(f"{path}: give one of 'filter.window_s' [s] and "
                          "'filter.window_length' [samples], not both.")
    window: int | None = None
    window_s: float | None = None
    polyorder = _integer(data, path, "filter.polyorder", low=0)
    if given == ["window_s"]:
        window_s = _number(data, path, "filter.window_s", low=0.0, low_open=True)
    else:
        window = _integer(data, path, "filter.window_length", low=3)
        if window % 2 == 0:
            raise ConfigError(f"{path}: key 'filter.window_length' must be odd, got {window}.")
        if polyorder >= window:
            raise ConfigError(
                f"{path}: key 'filter.polyorder' = {polyorder} must be below "
                f"filter.window_length = {window}."
            )
    if polyorder < 2:
        raise ConfigError(
            f"{path}: key 'filter.polyorder' = {polyorder} must be >= 2 (accelerations are "
            "taken from the smoothed positions)."
        )
    joints = _get(data, path, "dynamics.joints")
    if (
        not isinstance(joints, list)
        or not joints
        or not all(isinstance(j, int) and not isinstance(j, bool) and 1 <= j <= 4 for j in joints)
        or len(set(joints)) != len(joints)
    ):
        raise ConfigError(
            f"{path}: key 'dynamics.joints' must list distinct joints among 1..4, got {joints!r}."
        )
    return CriterionTwoConfig(
        filter_method=_choice(data, path, "filter.method", FILTER_METHODS),
        window_length=window,
        polyorder=polyorder,
        cutoff_hz=_number(data, path, "filter.cutoff_hz", low=0.0, low_open=True),
        order=_integer(data, path, "filter.order", low=1),
        resolution=_number(data, path, "search.resolution", low=0.0, high=math.pi / 4,
                           low_open=True),
        local_resolution=_number(data, path, "search.local_resolution", low=0.0,
                                 high=math.pi / 4, low_open=True),
        joints=tuple(int(j) for j in joints),
        locked_wrist=_vector3(data, path, "dynamics.locked_wrist"),
        source=str(path),
        window_s=window_s,
    )


def load_combined(path: Path | str | None = None) -> CombinedConfig:
    """Load and validate ``combined.toml`` (the packaged file by default).

    Args:
        path: another TOML file with the key ``weight``.

    Returns:
        The :class:`CombinedConfig`.

    Raises:
        ConfigError: a missing file or key, or a weight outside ``[0, 1]``.
    """
    data, path = _read(path, "combined.toml")
    return CombinedConfig(weight=_number(data, path, "weight", low=0.0, high=1.0),
                          source=str(path))
