"""Read and write marker trajectories as CSV.

Layout: one header row, one row per frame. A ``time`` column [s] and three columns
per marker named ``<marker>_x``, ``<marker>_y``, ``<marker>_z`` (``.x`` and ``:X``
spellings are accepted too). Empty fields and ``nan`` are missing samples. CSV has
no unit field, so the unit is given either by a first comment line
``# units: mm`` or by the ``units`` argument; without either the reader refuses
to guess.
"""

from __future__ import annotations

import csv as _csv
import os
import re
from pathlib import Path

import numpy as np

from ..exceptions import DataFileError
from ..io_utils import atomic_write
from ._units import check_plausible_size
from .recording import MarkerSet, Recording, scale_to_metres

__all__ = ["read_marker_csv", "write_marker_csv"]

_COLUMN = re.compile(r"^(?P<name>.+?)[_.:](?P<axis>[xyzXYZ])$")


def read_marker_csv(
    path: str | os.PathLike[str],
    *,
    units: str | None = None,
    rate: float | None = None,
    axes: str = "unknown",
) -> Recording:
    """Read a marker CSV file.

    Args:
        path: the file.
        units: length unit of the coordinates (overrides a ``# units:`` line).
        rate: sampling rate [Hz]; by default from the ``time`` column (which must
            then be uniformly spaced).
        axes: declared axis convention of the laboratory frame.

    Returns:
        The recording, markers in metres.

    Raises:
        DataFileError: missing file, no unit, no time column and no rate, columns
            that do not come in x/y/z triples, non-numeric fields.
    """
    path = Path(path)
    if not path.is_file():
        raise DataFileError(f"CSV file not found: {path}")
    text = path.read_text(encoding="utf-8", errors="replace").splitlines()
    declared = None
    while text and text[0].startswith("#"):
        m = re.match(r"#\s*units\s*[:=]\s*(\S+)", text[0], re.IGNORECASE)
        if m:
            declared = m.group(1)
        text = text[1:]
    unit = units or declared
    if not unit:
        raise DataFileError(
            f"CSV file {path} does not say its length unit: add a first line '# units: mm' "
            f"or pass units='mm' / units='m'."
        )
    scale = scale_to_metres(unit, source=str(path))
    rows = list(_csv.reader(text))
    if len(rows) < 2:
        raise DataFileError(f"CSV file {path} has no data rows")
    header = [h.strip() for h in rows[0]]
    try:
        table = np.array(
            [[float(v) if v.strip() else np.nan for v in row] for row in rows[1:] if row],
            dtype=np.float64,
        )
    except ValueError as exc:
        raise DataFileError(f"CSV file {path} has a non-numeric field: {exc}") from None
    if table.ndim != 2 or table.shape[1] != len(header):
        raise DataFileError(f"CSV file {path}: rows do not all have {len(header)} fields")
    columns = {h: table[:, i] for i, h in enumerate(header)}
    names: list[str] = []
    axes_of: dict[str, dict[str, str]] = {}
    for h in header:
        if h.lower() in ("time", "t", "frame"):
            continue
        m = _COLUMN.match(h)
        if not m:
            raise DataFileError(f"CSV file {path}: column {h!r} is not <marker>_x/_y/_z")
        name, ax = m.group("name"), m.group("axis").lower()
        if name not in axes_of:
            names.append(name)
            axes_of[name] = {}
        axes_of[name][ax] = h
    markers = {}
    for name in names:
        if set(axes_of[name]) != {"x", "y", "z"}:
            raise DataFileError(f"CSV file {path}: marker {name!r} lacks one of x, y, z")
        markers[name] = np.stack([columns[axes_of[name][a]] for a in "xyz"], axis=1) * scale
    if rate is None:
        tcol = next((columns[h] for h in header if h.lower() in ("time", "t")), None)
        if tcol is None or len(tcol) < 2:
            raise DataFileError(f"CSV file {path} has no time column; pass rate=...")
        dt = np.diff(tcol)
        if not np.all(dt > 0) or np.ptp(dt) > 1e-3 * float(np.mean(dt)):
            raise DataFileError(f"CSV file {path}: time column is not uniformly increasing")
        rate = 1.0 / float(np.mean(dt))
    if units is None:
        check_plausible_size(markers, unit, str(path))
    return Recording(MarkerSet(markers, source=str(path)), float(rate), unit, str(path), axes)


def write_marker_csv(
    path: str | os.PathLike[str], recording: Recording, *, units: str = "m"
) -> None:
    """Write ``recording`` as marker CSV (atomically), with a ``# units:`` line."""
    scale = 1.0 / scale_to_metres(units)
    names = recording.marker_names()
    with atomic_write(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(f"# units: {units}\n")
        w = _csv.writer(fh)
        w.writerow(["time"] + [f"{n}_{a}" for n in names for a in "xyz"])
        cols = np.concatenate([recording.markers[n] * scale for n in names], axis=1)
        for t, row in zip(recording.time, cols, strict=True):
            w.writerow([f"{t:.6f}"] + ["" if not np.isfinite(v) else f"{v:.6f}" for v in row])
