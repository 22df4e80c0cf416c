"""A motion-capture recording: named marker trajectories in metres.

A :class:`Recording` is what every reader of :mod:`armposture.mocap` returns. Its
marker trajectories are in metres whatever the file stored (the unit found in the
file is kept in :attr:`Recording.units_in_file`), in the laboratory frame of the
file (its axis convention is declared in :attr:`Recording.axes`, see
:mod:`armposture.mocap.axes`). Missing samples stay NaN: nothing is filled or
dropped on reading (see :mod:`armposture.mocap.gaps`).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._validation import as_array, as_flag, as_float, as_text
from ..exceptions import InputError, MarkerError, NonFiniteError, ShapeError

__all__ = ["Recording", "MarkerSet", "UNIT_SCALE_TO_METRES", "scale_to_metres"]

#: Length units found in motion-capture files and their factor to metres.
UNIT_SCALE_TO_METRES: dict[str, float] = {
    "m": 1.0,
    "mm": 1e-3,
    "cm": 1e-2,
    "dm": 1e-1,
    "in": 0.0254,
    "ft": 0.3048,
    "meters": 1.0,
    "metres": 1.0,
    "millimeters": 1e-3,
    "millimetres": 1e-3,
    "centimeters": 1e-2,
    "centimetres": 1e-2,
}


def scale_to_metres(unit: str, *, source: str = "") -> float:
    """Factor that converts lengths in ``unit`` to metres.

    Args:
        unit: a unit string as found in a file (``"mm"``, ``"m"``, ``"cm"``...; case and
            surrounding spaces are ignored).
        source: file name used in the error message.

    Returns:
        The factor [m / unit].

    Raises:
        InputError: the unit is not a known length unit.
    """
    key = as_text(unit, "units").strip().lower()
    if key not in UNIT_SCALE_TO_METRES:
        where = f" in {source}" if source else ""
        raise InputError(
            f"unknown length unit {unit!r}{where}; known units: "
            f"{', '.join(sorted(UNIT_SCALE_TO_METRES))}. Pass units=... to the reader to override."
        )
    return UNIT_SCALE_TO_METRES[key]


class MarkerSet(Mapping[str, np.ndarray]):
    """Read-only mapping marker name -> trajectory of shape ``(frames, 3)`` [m].

    The arrays handed out are read-only. Coordinates are finite or NaN (a sample
    not seen); infinity is refused. ``copy=False`` lets a reader hand over arrays it
    owns without a copy (they are made read-only). A missing name raises
    :class:`~armposture.exceptions.MarkerError` (a :class:`KeyError`) whose message
    lists the available names.
    """

    def __init__(
        self, markers: Mapping[str, np.ndarray], *, source: str = "", copy: bool = True
    ) -> None:
        if not isinstance(markers, Mapping):
            raise InputError(
                f"markers must be a mapping name -> (frames, 3) array, got {type(markers).__name__}"
            )
        source = as_text(source, "source")
        copy = as_flag(copy, "copy")
        self._data: dict[str, np.ndarray] = {}
        frames = None
        for name, value in markers.items():
            if not isinstance(name, str) or not name:
                raise InputError(f"marker names must be non-empty text, got {name!r}")
            arr = as_array(value, f"marker {name!r}", finite=False)
            if copy:
                arr = np.array(arr, dtype=np.float64)  # private copy
            if arr.ndim != 2 or arr.shape[1] != 3:
                raise ShapeError(f"marker {name!r} must have shape (frames, 3), got {arr.shape}")
            if np.isinf(arr).any():
                frame = int(np.argwhere(np.isinf(arr))[0][0])
                raise NonFiniteError(
                    f"marker {name!r} holds an infinite coordinate (frame {frame}); a sample "
                    f"not seen is NaN, never inf. Replace it with NaN."
                )
            if frames is None:
                frames = arr.shape[0]
            elif arr.shape[0] != frames:
                raise ShapeError(
                    f"marker {name!r} has {arr.shape[0]} frames, the others have {frames}"
                )
            arr.setflags(write=False)
            self._data[str(name)] = arr
        self._source = source

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._data[name]
        except KeyError:
            where = f" in {self._source}" if self._source else ""
            raise MarkerError(
                f"no marker {name!r}{where}; available markers ({len(self._data)}): "
                f"{', '.join(self._data)}"
            ) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __repr__(self) -> str:
        return f"MarkerSet({len(self)} markers: {', '.join(list(self._data)[:6])}...)"


@dataclass(frozen=True)
class Recording:
    """Marker trajectories of one trial.

    Attributes:
        markers: marker name -> array ``(frames, 3)`` [m], read-only, NaN where the
            marker was not seen.
        rate: sampling rate [Hz].
        units_in_file: length unit the file stored (``"mm"``, ``"m"``...); the data in
            :attr:`markers` are always in metres.
        source: where the data came from (file path or a description).
        axes: declared axis convention of the laboratory frame, for example
            ``"x right, y forward, z up"`` or ``"unknown"`` (see
            :mod:`armposture.mocap.axes`).
        first_frame: index of the first frame in the original file.
        metadata: anything else the reader found (read-only use).
    """

    markers: MarkerSet
    rate: float
    units_in_file: str = "m"
    source: str = ""
    axes: str = "unknown"
    first_frame: int = 0
    metadata: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.markers, MarkerSet):
            object.__setattr__(self, "markers", MarkerSet(self.markers, source=self.source))
        rate = as_float(self.rate, "rate", low=0.0, low_open=True, unit="Hz")
        object.__setattr__(self, "rate", rate)

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        for arr in self.markers.values():
            return int(arr.shape[0])
        return 0

    @property
    def time(self) -> np.ndarray:
        """Time of each frame from the first one, shape ``(frames,)`` [s]."""
        return np.arange(self.n_frames) / self.rate

    @property
    def name(self) -> str:
        """File name of the source (or the source text)."""
        return Path(self.source).name if self.source else "recording"

    def marker_names(self) -> list[str]:
        """Names of the markers, in file order."""
        return list(self.markers)

    def select(self, names: list[str] | tuple[str, ...]) -> Recording:
        """A recording with only the markers ``names`` (missing names raise)."""
        return Recording(
            MarkerSet({n: self.markers[n] for n in names}, source=self.source),
            self.rate,
            self.units_in_file,
            self.source,
            self.axes,
            self.first_frame,
            dict(self.metadata),
        )

    def with_markers(self, markers: Mapping[str, np.ndarray], *, note: str = "") -> Recording:
        """A copy with ``markers`` replacing the marker set (same rate, units, axes)."""
        meta = dict(self.metadata)
        if note:
            meta.setdefault("history", []).append(note)
        return Recording(
            MarkerSet(markers, source=self.source),
            self.rate,
            self.units_in_file,
            self.source,
            self.axes,
            self.first_frame,
            meta,
        )

    def __repr__(self) -> str:
        return (
            f"Recording({self.name!r}, {len(self.markers)} markers, {self.n_frames} frames, "
            f"{self.rate:g} Hz, file units {self.units_in_file!r}, axes {self.axes!r})"
        )
