"""Read C3D files into a :class:`~armposture.mocap.recording.Recording`, in pure Python.

The header, the parameter section and the point data are decoded here with
``struct`` and NumPy (Intel, DEC and MIPS processor types; integer and float data),
every offset checked against the file before it is used. No native library sees the
file: ezc3d crashes the process (SIGSEGV) on some damaged parameter sections, so it
is used only by the tests, as an independent reader to compare with.

* Units come from the ``POINT:UNITS`` parameter and are converted to metres
  (``"mm"`` -> x 0.001). A unit that gives a marker cloud of impossible size
  (millimetres declared as metres, or the reverse) raises, see
  :func:`armposture.mocap._units.check_plausible_size`.
* Label prefixes written by Vicon Nexus (``"Daphnee:ACRO_tip"``) are handled
  declaratively with ``prefix``: ``"auto"`` strips ``"<subject>:"`` whenever the
  stripped names stay unique, a string strips exactly that prefix, ``None`` keeps
  the labels. The original labels are kept in ``metadata["labels_in_file"]``.
* Frames the camera system did not see (residual < 0) are NaN; nothing is filled or
  dropped here.
* A missing, empty, truncated or malformed file raises
  :class:`~armposture.exceptions.DataFileError` naming the file. Completeness is
  checked against the file's own declared size (``TRIAL:ACTUAL_END_FIELD``, else
  ``POINT:FRAMES``, else the header), including files of more than 65535 frames
  whose 16-bit counters saturate (see :func:`c3d_layout`).
"""

from __future__ import annotations

import os
import struct
from pathlib import Path
from typing import TypedDict

import numpy as np

from .._validation import as_path, as_text
from ..exceptions import DataFileError, InputError
from ._units import check_plausible_size
from .csv import check_data_file
from .recording import MarkerSet, Recording, scale_to_metres

__all__ = ["read_c3d", "strip_label_prefixes", "c3d_layout", "C3DLayout", "FRAME_COUNTER_CAP"]

#: What :func:`c3d_layout` returns (a plain ``dict`` at run time; the key ``float``
#: is the data format, hence the functional form).
C3DLayout = TypedDict("C3DLayout", {  # noqa: UP013 (a key named float)
    "processor": str,
    "points": int,
    "analog_per_frame": int,
    "analog_channels": int,
    "first_frame": int,
    "frames": int,
    "capped": bool,
    "data_start": int,
    "frame_bytes": int,
    "float": bool,
    "scale": float,
    "rate": float,
    "parameters": dict[str, dict[str, object]],
})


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


#: Processor types of the parameter section (byte 4): Intel, DEC, MIPS (SGI).
_PROCESSORS = {84: "intel", 85: "dec", 86: "mips"}
#: The 16-bit frame counters of the header and of POINT:FRAMES saturate here.
FRAME_COUNTER_CAP = 65535


def _dec_to_ieee(raw: bytes | np.ndarray) -> np.ndarray:
    """DEC F-floating values (4 bytes each) as float32.

    A DEC float is two little-endian 16-bit words, the high word first, with an
    exponent biased by 128 instead of 127: swap the words, read as IEEE, divide by 4.
    """
    u = np.frombuffer(raw, dtype="<u4") if isinstance(raw, bytes) else raw.view("<u4")
    swapped = ((u & 0xFFFF) << 16) | (u >> 16)
    return (swapped.astype("<u4").view("<f4") / np.float32(4.0)).astype(np.float32)


class _Layout:
    """Byte order helpers for one processor type."""

    def __init__(self, processor: str) -> None:
        self.processor = processor
        self.end = ">" if processor == "mips" else "<"

    def ints(self, raw: bytes) -> np.ndarray:
        return np.frombuffer(raw, dtype=f"{self.end}i2")

    def floats(self, raw: bytes) -> np.ndarray:
        if self.processor == "dec":
            return _dec_to_ieee(raw)
        return np.frombuffer(raw, dtype=f"{self.end}f4")


def _signed(byte: int) -> int:
    """A byte read as int8."""
    return byte - 256 if byte > 127 else byte


def _parse_parameters(block: bytes, layout: _Layout, where: str) -> dict[str, dict[str, object]]:
    """Group name -> parameter name -> value, from the bytes of the parameter section.

    Every offset and size is checked against the section before it is used, so a
    damaged section raises instead of reading outside it.
    """
    groups: dict[int, str] = {}
    params: dict[int, dict[str, object]] = {}
    pos = 4
    n = len(block)
    count = 0
    while pos + 2 <= n:
        nchars = _signed(block[pos])
        gid = _signed(block[pos + 1])
        if nchars == 0 or gid == 0:
            break
        count += 1
        if count > 20000:
            raise DataFileError(f"{where}: the parameter section does not end")
        length = abs(nchars)
        name_end = pos + 2 + length
        if name_end + 2 > n:
            raise DataFileError(f"{where}: a parameter name runs past the parameter section")
        try:
            name = block[pos + 2 : name_end].decode("ascii").strip().upper()
        except UnicodeDecodeError:
            raise DataFileError(f"{where}: a parameter name is not ASCII text") from None
        (offset,) = struct.unpack(f"{layout.end}h", block[name_end : name_end + 2])
        body = name_end + 2
        nxt = name_end + offset if offset > 0 else n
        if offset < 0 or nxt > n:
            raise DataFileError(
                f"{where}: the parameter {name!r} points outside the parameter section"
            )
        if gid < 0:
            groups[-gid] = name
        else:
            if body + 2 > nxt:
                raise DataFileError(f"{where}: parameter {name!r} is cut short")
            ptype = _signed(block[body])
            ndims = block[body + 1]
            if ptype not in (-1, 1, 2, 4):
                raise DataFileError(f"{where}: parameter {name!r} has unknown type {ptype}")
            dims_end = body + 2 + ndims
            if dims_end > nxt:
                raise DataFileError(f"{where}: parameter {name!r} is cut short")
            dims = list(block[body + 2 : dims_end])
            size = abs(ptype) * int(np.prod(dims, dtype=np.int64)) if dims else abs(ptype)
            raw = block[dims_end : dims_end + size]
            if dims_end + size > nxt:
                raise DataFileError(
                    f"{where}: parameter {name!r} announces {size} bytes of data, "
                    f"more than its entry holds"
                )
            value: object
            if ptype == -1:
                text = raw.decode("latin-1")
                if len(dims) <= 1:
                    value = [text]
                else:
                    width = dims[0]
                    count = int(np.prod(dims[1:], dtype=np.int64))
                    value = [text[i * width : (i + 1) * width] for i in range(count)]
            elif ptype == 1:
                value = np.frombuffer(raw, dtype=np.int8).astype(np.int64)
            elif ptype == 2:
                value = layout.ints(raw).astype(np.int64)
            else:
                value = layout.floats(raw).astype(np.float64)
            params.setdefault(gid, {})[name] = value
        if offset == 0:
            break
        pos = nxt
    out: dict[str, dict[str, object]] = {}
    for gid, gname in groups.items():
        out[gname] = params.get(gid, {})
    return out


def _first_number(group: dict[str, object], key: str) -> float | None:
    value = group.get(key)
    if isinstance(value, np.ndarray) and value.size:
        return float(value.flat[0])
    return None


def _texts(group: dict[str, object], key: str) -> list[str]:
    value = group.get(key)
    return [str(v).rstrip("\x00 ") for v in value] if isinstance(value, list) else []


def _as_count(value: float | None) -> int | None:
    """A 16-bit count stored as a signed int16 (values above 32767 wrap negative)."""
    if value is None or not np.isfinite(value):
        return None
    count = int(value)
    return count + 65536 if count < 0 else count


def c3d_layout(path: str | os.PathLike[str]) -> C3DLayout:
    """Validate the header and parameter section of a C3D file, in pure Python.

    Nothing here calls a native library, so a damaged file raises
    :class:`DataFileError` instead of crashing the process. The frame count is the
    file's own declaration: ``TRIAL:ACTUAL_START_FIELD``/``ACTUAL_END_FIELD`` when
    present (32-bit), else ``POINT:FRAMES``, else the header's frame range. When the
    declared count sits at the 16-bit cap (65535: files of more frames), the count is
    the number of whole frames the data section holds, which must be at least 65535.

    Args:
        path: the ``.c3d`` file.

    Returns:
        A dictionary: ``processor``, ``points``, ``analog_per_frame``,
        ``analog_channels``, ``first_frame`` (1-based, as in the file), ``frames``,
        ``data_start`` (byte offset), ``float`` (data format), ``scale``, ``rate``
        [Hz], ``parameters`` (group -> name -> value).

    Raises:
        DataFileError: the file is not a C3D file, is damaged, or is truncated.
    """
    path = Path(path)
    where = f"C3D file {path}"
    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(512)
        if len(head) < 512 or head[1] != 0x50:
            raise DataFileError(f"{where} is malformed: no C3D header (byte 2 != 0x50)")
        first_block = head[0]
        if first_block < 2:
            raise DataFileError(f"{where} is malformed: parameter section at block {first_block}")
        fh.seek((first_block - 1) * 512)
        par_head = fh.read(4)
        if len(par_head) < 4:
            raise DataFileError(f"{where} is truncated: the parameter section is missing")
        processor = _PROCESSORS.get(par_head[3])
        if processor is None:
            raise DataFileError(
                f"{where} is malformed: unknown processor type {par_head[3]} (84-86 expected)"
            )
        n_blocks = par_head[2]
        if n_blocks < 1:
            raise DataFileError(f"{where} is malformed: the parameter section has 0 blocks")
        fh.seek((first_block - 1) * 512)
        block = fh.read(n_blocks * 512)
    if len(block) < n_blocks * 512:
        raise DataFileError(f"{where} is truncated inside its parameter section")
    layout = _Layout(processor)
    words = struct.unpack(f"{layout.end}12H", head[:24])
    h_scale = float(layout.floats(head[12:16])[0])
    h_rate = float(layout.floats(head[20:24])[0])
    params = _parse_parameters(block, layout, where)
    point = params.get("POINT", {})
    trial = params.get("TRIAL", {})
    analog = params.get("ANALOG", {})

    points = _as_count(_first_number(point, "USED"))
    if points is None:
        points = words[1]
    elif points != words[1]:
        raise DataFileError(
            f"{where} is malformed: the header announces {words[1]} points, POINT:USED {points}"
        )
    analog_per_frame = int(words[2])
    analog_channels = _as_count(_first_number(analog, "USED")) or 0
    if analog_channels and (
        analog_per_frame < analog_channels or analog_per_frame % analog_channels
    ):
        raise DataFileError(
            f"{where} is malformed: {analog_per_frame} analog samples per frame do not fit "
            f"ANALOG:USED = {analog_channels} channels"
        )
    data_block = words[8]
    p_start = _as_count(_first_number(point, "DATA_START"))
    if p_start is not None and p_start != data_block:
        raise DataFileError(
            f"{where} is malformed: the header puts the data at block {data_block}, "
            f"POINT:DATA_START at {p_start}"
        )
    if data_block < first_block + n_blocks:
        raise DataFileError(
            f"{where} is malformed: data block {data_block} overlaps the parameter section"
        )
    scale = _first_number(point, "SCALE")
    scale = h_scale if scale is None else scale
    if not np.isfinite(scale) or scale == 0.0 and points:
        raise DataFileError(f"{where} is malformed: POINT:SCALE is {scale}")
    is_float = scale < 0
    rate = h_rate if np.isfinite(h_rate) and h_rate > 0 else _first_number(point, "RATE")
    if rate is None or not np.isfinite(rate) or rate <= 0:
        raise DataFileError(f"{where} has no positive frame rate (header or POINT:RATE)")

    first, last = int(words[3]), int(words[4])
    start_field = trial.get("ACTUAL_START_FIELD")
    end_field = trial.get("ACTUAL_END_FIELD")
    declared: int | None = None
    if isinstance(end_field, np.ndarray) and end_field.size == 2:
        s_ = start_field if isinstance(start_field, np.ndarray) and start_field.size == 2 else None
        lo = (int(s_[0]) & 0xFFFF) + ((int(s_[1]) & 0xFFFF) << 16) if s_ is not None else first
        hi = (int(end_field[0]) & 0xFFFF) + ((int(end_field[1]) & 0xFFFF) << 16)
        declared = hi - lo + 1
        first = lo
    if declared is None:
        declared = _as_count(_first_number(point, "FRAMES"))
    if declared is None:
        declared = last - first + 1
    if declared < 0:
        raise DataFileError(f"{where} is malformed: it announces {declared} frames")
    per_value = 4 if is_float else 2
    frame_bytes = (4 * points + analog_per_frame) * per_value
    data_start = (data_block - 1) * 512
    available = max(size - data_start, 0)
    capped = declared >= FRAME_COUNTER_CAP and last >= FRAME_COUNTER_CAP - 1 and (end_field is None)
    if frame_bytes == 0:
        frames = 0 if declared == 0 else declared
        if declared and points == 0 and analog_per_frame == 0:
            raise DataFileError(f"{where} holds neither points nor analog channels")
    elif capped:
        frames = available // frame_bytes
        if frames < FRAME_COUNTER_CAP:
            raise DataFileError(
                f"{where} is truncated: its frame counter is at the 16-bit cap "
                f"({FRAME_COUNTER_CAP}, so at least that many frames), the data section holds "
                f"{frames} whole frame(s). Re-export or re-download the file."
            )
    else:
        frames = declared
        if available < declared * frame_bytes:
            raise DataFileError(
                f"{where} is truncated: it announces {declared} frames "
                f"({data_start + declared * frame_bytes} bytes), the file has {size} bytes "
                f"({available // frame_bytes} whole frame(s)). Re-export or re-download the file."
            )
    return {
        "processor": processor,
        "points": points,
        "analog_per_frame": analog_per_frame,
        "analog_channels": analog_channels,
        "first_frame": first,
        "frames": int(frames),
        "capped": bool(capped),
        "data_start": data_start,
        "frame_bytes": frame_bytes,
        "float": is_float,
        "scale": abs(scale),
        "rate": float(rate),
        "parameters": params,
    }


def _read_points(path: Path, info: C3DLayout) -> np.ndarray:
    """Point data ``(markers, frames, 3)`` in file units, NaN where the residual is < 0."""
    frames = int(info["frames"])
    points = int(info["points"])
    frame_bytes = int(info["frame_bytes"])
    layout = _Layout(str(info["processor"]))
    with open(path, "rb") as fh:
        fh.seek(int(info["data_start"]))
        raw = fh.read(frames * frame_bytes)
    per_value = 4 if info["float"] else 2
    with np.errstate(invalid="ignore", over="ignore"):  # NaN in the file: a missing sample
        values = (layout.floats(raw) if info["float"] else layout.ints(raw)).astype(np.float64)
    values = values.reshape(frames, frame_bytes // per_value)
    pts = values[:, : 4 * points].reshape(frames, points, 4)
    if info["capped"]:
        # a file padded to a whole 512-byte block: all-zero frames in its last block
        # beyond the 16-bit cap are padding, not data
        size = path.stat().st_size
        start = int(info["data_start"])
        while (
            frames > FRAME_COUNTER_CAP
            and start + (frames - 1) * frame_bytes >= size - 512
            and not np.any(values[frames - 1])
        ):
            frames -= 1
        pts = pts[:frames]
    xyz = pts[..., :3] * (1.0 if info["float"] else float(info["scale"]))
    invalid = pts[..., 3] < 0
    xyz[invalid] = np.nan
    return xyz.transpose(1, 0, 2)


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

    Example:
        >>> rec = read_c3d("markers_analogs.c3d")  # doctest: +SKIP
        >>> rec.markers["ACRO_tip"].shape, rec.rate, rec.units_in_file  # doctest: +SKIP
        ((580, 3), 100.0, 'mm')
    """
    path = as_path(path, "path")
    if prefix is not None:
        as_text(prefix, "prefix")
    if units is not None:
        scale_to_metres(units)  # an unknown unit argument is the caller's error
    axes = as_text(axes, "axes")
    check_data_file(path, "C3D", "pass the path of a .c3d file in it.", "")
    try:
        info = c3d_layout(path)
    except (struct.error, ValueError, IndexError, OverflowError) as exc:
        raise DataFileError(f"C3D file {path} is malformed: {exc}") from None
    params: dict[str, dict[str, object]] = info["parameters"]
    point = params.get("POINT", {})
    labels = _texts(point, "LABELS")
    if not labels and info["points"]:
        raise DataFileError(f"C3D file {path} has no POINT:LABELS parameter")
    # Long marker lists continue in LABELS2, LABELS3...
    for k in range(2, 100):
        if f"LABELS{k}" not in point:
            break
        labels.extend(_texts(point, f"LABELS{k}"))
    n_markers = int(info["points"])
    if n_markers == 0:
        raise DataFileError(f"C3D file {path} holds no marker trajectories (POINT:USED = 0)")
    if len(labels) < n_markers:
        raise DataFileError(
            f"C3D file {path} has {n_markers} point channels but {len(labels)} labels"
        )
    labels = [lab.strip() for lab in labels[:n_markers]]
    points = _read_points(path, info)  # (markers, frames, 3) in file units
    if np.isinf(points).any():
        raise DataFileError(f"C3D file {path} holds infinite coordinates (a damaged data section)")

    if units is None:
        unit_values = _texts(point, "UNITS")
        if not unit_values or not unit_values[0].strip():
            raise DataFileError(
                f"C3D file {path} has no POINT:UNITS parameter; pass units='mm' or units='m'."
            )
        unit = str(unit_values[0]).strip()
        check = True
    else:
        unit, check = units, False
    try:
        scale = scale_to_metres(unit, source=str(path))
    except InputError as exc:
        if units is not None:
            raise
        raise DataFileError(str(exc)) from None

    rate = float(info["rate"])
    names = strip_label_prefixes(labels, prefix)
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise DataFileError(f"C3D file {path} has duplicate marker labels: {dup}")
    xyz = points * scale  # (markers, frames, 3) [m]
    markers = {name: xyz[i] for i, name in enumerate(names)}
    if check:
        check_plausible_size(markers, unit, str(path))
    n_analog = int(info["analog_channels"])
    per_frame = int(info["analog_per_frame"])
    meta = {
        "labels_in_file": labels,
        "analog_rate": rate * per_frame / n_analog if n_analog else 0.0,
        "n_analog_channels": n_analog,
        "processor": info["processor"],
    }
    return Recording(
        MarkerSet(markers, source=str(path)),
        rate,
        unit,
        str(path),
        axes,
        int(info["first_frame"]) - 1,
        meta,
    )
