"""The motion-capture study: read a recording, analyse it, write its table, summary and figure.

The analysis itself (gaps, joint centres, swivel angles, Criterion I and II,
errors, consistency) is :func:`armposture.mocap.analysis.analyse_recording`, which
returns arrays and numbers only; this module writes them:

* ``frames.csv``: time, elbow and wrist in the base frame, every swivel source [deg];
* ``summary.json``: :meth:`~armposture.mocap.analysis.RecordingAnalysis.summary`;
* ``swivel.png``: the swivel angles and the segment lengths against time.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..exceptions import InputError
from ..mocap.analysis import RecordingAnalysis, analyse_recording
from ..mocap.recording import Recording
from ..mocap.segments import segment_lengths
from ..model.anthropometry import SEGMENT_RANGE
from ._output import pyplot, save_figure, write_csv, write_json

__all__ = ["RECORDING_READERS", "PLAUSIBLE_SEGMENT_M", "read_recording", "write_analysis",
           "plot_analysis", "analyse_recording_file", "check_segment_units"]

#: File suffix to the reader of :mod:`armposture.mocap` (module, function).
RECORDING_READERS: dict[str, tuple[str, str]] = {
    ".c3d": ("armposture.mocap.c3d", "read_c3d"),
    ".trc": ("armposture.mocap.trc", "read_trc"),
    ".csv": ("armposture.mocap.csv", "read_marker_csv"),
}


def read_recording(path: str | os.PathLike[str], *, what: str = "recording",
                   **options: Any) -> Recording:
    """Read a C3D, TRC or marker-CSV file by its suffix.

    Args:
        path: the file.
        what: how errors name it.
        **options: passed to the reader (``units``; ``rate`` [Hz] for a CSV).

    Raises:
        InputError: the suffix is none of :data:`RECORDING_READERS`.
        DataFileError: the file cannot be read.
    """
    import importlib

    suffix = Path(path).suffix.lower()
    if suffix not in RECORDING_READERS:
        raise InputError(f"unknown {what} type {suffix!r} ({path}); use .c3d, .trc or .csv",
                         argument=what)
    module, name = RECORDING_READERS[suffix]
    return getattr(importlib.import_module(module), name)(path, **options)


def write_analysis(analysis: RecordingAnalysis,
                   out_dir: str | os.PathLike[str]) -> dict[str, Path]:
    """Write the per-frame CSV, the JSON summary and the PNG figure (each atomically).

    Args:
        analysis: the result of :func:`~armposture.mocap.analysis.analyse_recording`.
        out_dir: the folder (created).

    Returns:
        ``{"frames": ..., "summary": ..., "figure": ...}`` paths.
    """
    out = Path(out_dir)
    cols = [k for k in ("measured", "criterion_one", "criterion_two") if k in analysis.swivel]
    header = (["time_s", "elbow_x", "elbow_y", "elbow_z", "wrist_x", "wrist_y", "wrist_z"]
              + [f"{k}_swivel_deg" for k in cols])
    e, wr = analysis.base["elbow"], analysis.base["wrist"]
    rows = ([f"{t:.4f}"] + [f"{v:.5f}" for v in (*e[i], *wr[i])]
            + [f"{math.degrees(analysis.swivel[k][i]):.3f}" for k in cols]
            for i, t in enumerate(analysis.time))
    files = {"frames": out / "frames.csv", "summary": out / "summary.json",
             "figure": out / "swivel.png"}
    write_csv(files["frames"], rows, header)
    write_json(files["summary"], analysis.summary())
    plot_analysis(analysis, files["figure"])
    return files


def plot_analysis(analysis: RecordingAnalysis, path: str | os.PathLike[str]) -> Path:
    """Swivel angles (every source) and segment lengths against time; PNG at ``path``."""
    plt = pyplot()
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for k, sw in analysis.swivel.items():
        a.plot(analysis.time, np.degrees(sw), label=k, lw=1)
    for s0, _ in analysis.cycles:
        a.axvline(analysis.time[s0], color="0.8", lw=0.5)
    a.set_ylabel("swivel [deg]")
    a.legend(fontsize=7)
    c = analysis.centres
    b.plot(analysis.time, 1e3 * segment_lengths(c.shoulder, c.elbow), label="upper arm")
    b.plot(analysis.time, 1e3 * segment_lengths(c.elbow, c.wrist), label="forearm")
    b.set_ylabel("length [mm]")
    b.set_xlabel("time [s]")
    b.legend(fontsize=7)
    a.set_title(f"{Path(analysis.source).name} ({analysis.preset})", fontsize=9)
    fig.tight_layout()
    return save_figure(fig, path)


def analyse_recording_file(path: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
                           preset: str | None = None, quick: bool = False,
                           criterion_two: bool = True,
                           static: str | os.PathLike[str] | None = None,
                           read_options: dict[str, Any] | None = None,
                           **options: Any) -> RecordingAnalysis:
    """Read a C3D, TRC or CSV file, analyse it and write the outputs to ``out_dir``.

    Args:
        path: the recording.
        out_dir: folder of :func:`write_analysis`.
        preset: marker map (None: guessed from the marker names).
        quick: only the first 200 frames.
        criterion_two: run Criterion II.
        static: an optional static-trial file (same formats) for trunk calibration.
        read_options: passed to the readers of both files (:func:`read_recording`).
        **options: passed to :func:`~armposture.mocap.analysis.analyse_recording`.

    Returns:
        The analysis.
    """
    rec = read_recording(path, **(read_options or {}))
    static_rec = (read_recording(static, what="static trial", **(read_options or {}))
                  if static is not None else None)
    result = analyse_recording(rec, preset, criterion_two=criterion_two,
                               max_frames=200 if quick else None, static=static_rec, **options)
    check_segment_units(result, path)
    write_analysis(result, out_dir)
    return result


#: Plausible mean human segment lengths [m] (upper arm and forearm, shoulder to elbow
#: and elbow to wrist centre), the range the arm models accept
#: (:data:`armposture.model.anthropometry.SEGMENT_RANGE`).
PLAUSIBLE_SEGMENT_M = SEGMENT_RANGE


def check_segment_units(analysis: RecordingAnalysis, path: str | os.PathLike[str]) -> None:
    """Refuse an analysis whose mean segment lengths no human arm has.

    A recording in millimetres read as metres (or the reverse) gives an upper arm of
    about 280 m (or 0.3 mm); every angle is then computed on that arm, Criterion I's
    mouth target is anthropometric (in metres) and its errors mean nothing.

    Args:
        analysis: the result of :func:`~armposture.mocap.analysis.analyse_recording`.
        path: the recording, for the message.

    Raises:
        InputError: a mean segment length outside :data:`PLAUSIBLE_SEGMENT_M`, with a
            hint at the unit when it is 1000 times too long or too short.
    """
    low, high = PLAUSIBLE_SEGMENT_M
    for name, seg in analysis.segments.items():
        mean = float(seg.mean)
        if not math.isfinite(mean) or low <= mean <= high:
            continue
        if low * 1e3 <= mean <= high * 1e3:
            hint = (" The positions look like millimetres read as metres: pass "
                    "units='mm' (the file's unit).")
        elif low * 1e-3 <= mean <= high * 1e-3:
            hint = (" The positions look like metres read as millimetres: pass "
                    "units='m' (the file's unit).")
        else:
            hint = " Check the file's length unit and the marker map."
        raise InputError(
            f"{Path(path).name}: mean {name.replace('_', ' ')} length {mean:.4g} m is "
            f"outside the range of human arms [{low}, {high}] m; no output written."
            + hint, argument="units")
