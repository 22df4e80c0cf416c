"""Marker CSV reading at scale: 1,000,000 rows in <= 2 s and <= 300 MB.

The file holds a time column and three markers (shoulder, elbow, wrist: 10 columns,
about 200 MB of text), written by :func:`armposture.mocap.write_marker_csv`. The
baseline is the previous reader's parsing loop (``csv.reader`` and ``float`` per
field), timed on the same file in the same run. Peak memory is measured in a child
process (``VmHWM`` of ``/proc/self/status`` after the read, and the part above the
same after the imports alone) and with ``tracemalloc`` (Python and NumPy allocations
of the read).

``python benchmarks/run.py mocap_csv`` (``--quick``: 100,000 rows).
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import Result

LIMIT_SECONDS = 2.0  # for 1,000,000 rows
LIMIT_MB = 300.0

_CHILD = r"""
import json, sys, time, tracemalloc
import armposture.mocap as mocap
import pandas  # imported by the reader; counted with the imports


def high_water_kb():
    # VmHWM: peak resident set of this process image (ru_maxrss survives exec on
    # Linux and would report the parent's peak)
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1])


base = high_water_kb()
tracemalloc.start()
t = time.perf_counter()
rec = mocap.read_marker_csv(sys.argv[1])
seconds = time.perf_counter() - t
traced = tracemalloc.get_traced_memory()[1]
tracemalloc.stop()
peak = high_water_kb()
print(json.dumps({"seconds": seconds, "frames": rec.n_frames, "rss_kb": peak,
                  "rss_imports_kb": base, "traced_bytes": traced}))
"""


def _write(path: Path, rows: int) -> None:
    from armposture.mocap import Recording, write_marker_csv

    rng = np.random.default_rng(13)
    t = np.arange(rows)[:, None] / 100.0
    markers = {
        name: 0.3 * rng.standard_normal((rows, 3)) + 0.01 * np.sin(t) + k
        for k, name in enumerate(("SHO", "ELB", "WRI"))
    }
    write_marker_csv(path, Recording(markers, 100.0))


def _old_parse(path: Path) -> np.ndarray:
    """The parsing of the previous reader (csv module, one float() per field)."""
    text = path.read_text(encoding="utf-8").splitlines()
    rows = list(csv.reader(text[1:]))
    return np.array([[float(v) if v.strip() else np.nan for v in r] for r in rows[1:] if r])


def run(quick: bool = False) -> list[Result]:
    rows = 100_000 if quick else 1_000_000
    with tempfile.TemporaryDirectory(prefix="armposture-bench-") as tmp:
        path = Path(tmp) / "markers.csv"
        _write(path, rows)
        runs = [
            json.loads(
                subprocess.run(
                    [sys.executable, "-c", _CHILD, str(path)],
                    capture_output=True,
                    text=True,
                    check=True,
                ).stdout
            )
            for _ in range(1 if quick else 3)
        ]
        best = min(runs, key=lambda r: r["seconds"])
        assert best["frames"] == rows
        start = time.perf_counter()
        old = _old_parse(path)
        old_seconds = time.perf_counter() - start
        assert old.shape == (rows, 10)
        del old
        start = time.perf_counter()
        from armposture.mocap import read_marker_csv

        rec = read_marker_csv(path)
        start = time.perf_counter()
        _write(Path(tmp) / "copy.csv", rows)
        write_seconds = time.perf_counter() - start
        del rec
    rss_mb = best["rss_kb"] / 1024.0
    read_mb = (best["rss_kb"] - best["rss_imports_kb"]) / 1024.0
    traced_mb = best["traced_bytes"] / 2**20
    memory = (
        f"peak RSS {rss_mb:.0f} MB of which the read {read_mb:.0f} MB, "
        f"tracemalloc {traced_mb:.0f} MB; limit {LIMIT_MB:.0f} MB"
    )
    return [
        Result(
            f"read_marker_csv, {rows:,} rows x 10 columns, per row ({memory})",
            best["seconds"] / rows,
            rows,
            "csv.reader + float() loop (previous reader)",
            old_seconds / rows,
            LIMIT_SECONDS / 1_000_000,
        ),
        Result(
            f"write_marker_csv, {rows:,} rows x 10 columns, per row",
            write_seconds / rows,
            rows,
        ),
    ]
