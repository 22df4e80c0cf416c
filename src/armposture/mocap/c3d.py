"""Read C3D files (with ezc3d) into a :class:`~armposture.mocap.recording.Recording`.

* Units come from the ``POINT:UNITS`` parameter and are converted to metres
  (``"mm"`` -> x 0.001). A unit that gives a marker cloud of impossible size
  (millimetres declared as metres, or the reverse) raises, see
  :func:`armposture.mocap._units.check_plausible_size`.
* Label prefixes written by Vicon Nexus (``"Daphnee:ACRO_tip"``) are handled
  declaratively with ``prefix``: ``"auto"`` strips ``"<subject>:"`` whenever the
  stripped names stay unique, a string strips exactly that prefix, ``None`` keeps
  the labels. The original labels are kept in ``metadata["labels_in_file"]``.
* Frames the camera system did not see are NaN (ezc3d already writes NaN for
  residual < 0); nothing is filled or dropped here.
* A missing, empty, truncated or malformed file raises
  :class:`~armposture.exceptions.DataFileError` naming the file. A truncated file
  is detected by comparing the frames read with the header's frame range (ezc3d
  itself returns the frames it could read without complaint).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..exceptions import DataFileError, OptionalDependencyError
from ._units import check_plausible_size
from .recording import MarkerSet, Recording, scale_to_metres

__all__ = ["read_c3d", "strip_label_prefixes"]


def strip_label_prefixes(labels: list[str], prefix: str | None = "auto") -> list[str]:
    """Marker names from C3D labels, with subject prefixes removed as declared.

    Args:
        labels: labels as stored in ``POINT:LABELS``.
        prefix: ``"auto"`` removes everything up to the last ``":"`` when the results
            stay unique (else keeps the labels whole); a string such as ``"Daphnee:"``
            removes exactly that prefix where present; ``None`` keeps the labels.

    Returns:
        The names, same order as ``labels``.
    """
    labels = [lab.strip() for lab in labels]
    if prefix is None:
        return labels
    if prefix == "auto":
        stripped = [lab.rsplit(":", 1)[-1] for lab in labels]
        return stripped if len(set(stripped)) == len(stripped) else labels
    return [lab[len(prefix) :] if lab.startswith(prefix) else lab for lab in labels]


def _raw_header(path: Path) -> dict[str, float]:
    """The frame range and data layout from the file's own 512-byte header.

    ezc3d rewrites its header dictionary to the frames it could read, so the
    announced size is read here from the bytes (processor type from the parameter
    section: 84 Intel, 85 DEC, 86 MIPS big-endian).
    """
    import struct

    with open(path, "rb") as fh:
        head = fh.read(512)
        if len(head) < 512 or head[1] != 0x50:
            raise DataFileError(f"C3D file {path} is malformed: no C3D header (byte 2 != 0x50)")
        fh.seek((head[0] - 1) * 512)
        par = fh.read(4)
    proc = par[3] if len(par) == 4 else 84
    end = ">" if proc == 86 else "<"
    words = struct.unpack(f"{end}12H", head[:24])
    scale = struct.unpack(f"{end}f", head[12:16])[0]
    if proc == 85:  # DEC float: same bytes as IEEE with the exponent offset by 2
        scale = scale / 4.0
    return {
        "points": words[1],
        "analog_per_frame": words[2],
        "first_frame": words[3],
        "last_frame": words[4],
        "data_start": words[8],
        "float": scale < 0,
    }


def _check_complete(path: Path, n_read: int) -> None:
    """Raise when the file holds fewer frames than its header announces."""
    h = _raw_header(path)
    announced = int(h["last_frame"]) - int(h["first_frame"]) + 1
    per_value = 4 if h["float"] else 2
    per_frame = (4 * int(h["points"]) + int(h["analog_per_frame"])) * per_value
    need = (int(h["data_start"]) - 1) * 512 + announced * per_frame
    size = path.stat().st_size
    if h["last_frame"] < 65535 and (n_read < announced or size < need):
        raise DataFileError(
            f"C3D file {path} is truncated: its header announces {announced} frames "
            f"({need} bytes), the file has {size} bytes and {n_read} complete frame(s) "
            f"could be read. Re-export or re-download the file."
        )


def read_c3d(
    path: str | os.PathLike[str],
    *,
    prefix: str | None = "auto",
    units: str | None = None,
    axes: str = "unknown",
) -> Recording:
    """Read the marker trajectories of a C3D file.

    Args:
        path: the ``.c3d`` file.
        prefix: how subject prefixes of labels are handled (see
            :func:`strip_label_prefixes`).
        units: override the unit of ``POINT:UNITS`` (``"mm"``, ``"m"``...); by default
            the file's unit is used and checked for plausibility.
        axes: declared axis convention of the laboratory frame (for example
            ``"x forward, y up, z right"``); kept in :attr:`Recording.axes`.

    Returns:
        The recording, markers in metres (NaN where not seen).

    Raises:
        DataFileError: the file is missing, empty, truncated or malformed, or its unit
            is missing or implausible.
        OptionalDependencyError: ezc3d is not installed.

    Example:
        >>> rec = read_c3d("markers_analogs.c3d")  # doctest: +SKIP
        >>> rec.markers["ACRO_tip"].shape, rec.rate, rec.units_in_file  # doctest: +SKIP
        ((580, 3), 100.0, 'mm')
    """
    path = Path(path)
    if not path.is_file():
        raise DataFileError(f"C3D file not found: {path}")
    if path.stat().st_size == 0:
        raise DataFileError(f"C3D file is empty: {path}")
    try:
        import ezc3d
    except ImportError as exc:  # pragma: no cover - ezc3d is a dependency
        raise OptionalDependencyError("reading C3D needs ezc3d: pip install ezc3d") from exc
    try:
        c3d = ezc3d.c3d(str(path))
    except Exception as exc:  # ezc3d raises RuntimeError / OSError with terse text
        raise DataFileError(
            f"C3D file {path} is malformed or truncated (ezc3d: {str(exc).strip()[:200]})"
        ) from None

    params = c3d["parameters"]
    header = c3d["header"]["points"]
    try:
        point = params["POINT"]
        labels = list(point["LABELS"]["value"])
    except KeyError:
        raise DataFileError(f"C3D file {path} has no POINT:LABELS parameter") from None
    # Long marker lists continue in LABELS2, LABELS3...
    for k in range(2, 100):
        extra = point.get(f"LABELS{k}")
        if extra is None:
            break
        labels.extend(extra["value"])
    points = np.asarray(c3d["data"]["points"], dtype=np.float64)  # (4, markers, frames)
    n_markers = points.shape[1]
    labels = labels[:n_markers]
    if len(labels) != n_markers:
        raise DataFileError(
            f"C3D file {path} has {n_markers} point channels but {len(labels)} labels"
        )

    n_frames = points.shape[2]
    _check_complete(path, n_frames)

    if units is None:
        unit_values = point.get("UNITS", {}).get("value", [])
        if not unit_values or not str(unit_values[0]).strip():
            raise DataFileError(
                f"C3D file {path} has no POINT:UNITS parameter; pass units='mm' or units='m'."
            )
        unit = str(unit_values[0]).strip()
        check = True
    else:
        unit, check = units, False
    scale = scale_to_metres(unit, source=str(path))

    rate = float(header.get("frame_rate", 0.0)) or float(point["RATE"]["value"][0])
    names = strip_label_prefixes(labels, prefix)
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise DataFileError(f"C3D file {path} has duplicate marker labels: {dup}")
    xyz = points[:3].transpose(1, 2, 0) * scale  # (markers, frames, 3) [m]
    markers = {name: xyz[i] for i, name in enumerate(names)}
    if check:
        check_plausible_size(markers, unit, str(path))
    meta = {
        "labels_in_file": labels,
        "analog_rate": float(c3d["header"]["analogs"].get("frame_rate", 0.0)),
        "n_analog_channels": int(np.asarray(c3d["data"]["analogs"]).shape[1]),
    }
    return Recording(
        MarkerSet(markers, source=str(path)),
        rate,
        unit,
        str(path),
        axes,
        int(header["first_frame"]),
        meta,
    )
