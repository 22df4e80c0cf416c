"""``armposture swivel --criterion one`` at scale: 1,000,000 rows in
<= 8 s and <= 500 MB.

The input is a smooth wrist trajectory at 1 kHz (``time,wrist_x,wrist_y,wrist_z``,
about 60 MB of text). Each run is a child process, as a user runs the command
(interpreter start, imports, read, Criterion I, write): the wall time is measured by
the parent, the peak resident memory two ways: ``ru_maxrss`` of that child
(``os.wait4``, the per-child form of ``getrusage(RUSAGE_CHILDREN)``) and ``VmHWM``
of ``/proc/self/status`` read by the child at its end (the peak of the process image
after ``exec``; ``ru_maxrss`` can carry the parent's peak across a ``vfork``).
The baseline is the untouched pre-session package (``/work/baseline/src``, or
``$ARMPOSTURE_BASELINE_SRC``) run the same way in the same run; it writes 9 columns
(no ``moved,wrist_moved,singular``) and its Criterion I is the per-row stream.

``python benchmarks/run.py swivel_cli`` (``--quick``: 100,000 rows).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import Result

LIMIT_SECONDS = 8.0  # for 1,000,000 rows
LIMIT_MB = 500.0
BASELINE_SRC = Path(os.environ.get("ARMPOSTURE_BASELINE_SRC", "/work/baseline/src"))

_CHILD = r"""
import json, sys
from armposture.cli import main
code = main(["swivel", "--criterion", "one", sys.argv[1], "-o", sys.argv[2]])
with open("/proc/self/status") as fh:
    hwm = next(int(x.split()[1]) for x in fh if x.startswith("VmHWM:"))
print(json.dumps({"code": code, "hwm_kb": hwm}))
"""


def _write_input(path: Path, rows: int) -> None:
    """A smooth wrist trajectory inside the reach of the default right arm [s, m]."""
    t = np.arange(rows) / 1000.0
    w = np.column_stack([0.12 + 0.05 * np.sin(2 * np.pi * 0.3 * t),
                         0.35 + 0.04 * np.sin(2 * np.pi * 0.2 * t + 1.0),
                         -0.18 + 0.06 * np.sin(2 * np.pi * 0.25 * t + 2.0)])
    with open(path, "w") as fh:
        fh.write("time,wrist_x,wrist_y,wrist_z\n")
        np.savetxt(fh, np.column_stack([t, w]), fmt="%.10g", delimiter=",")


def _run(path: Path, out: Path, pythonpath: str | None) -> dict:
    env = dict(os.environ)
    if pythonpath is not None:
        env["PYTHONPATH"] = pythonpath
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", _CHILD, str(path), str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, text=True)
    stdout, stderr = proc.communicate()
    seconds = time.perf_counter() - start
    # communicate() has reaped the child; its rusage went into RUSAGE_CHILDREN
    if proc.returncode != 0:
        raise RuntimeError(f"swivel child failed ({proc.returncode}): {stderr[-2000:]}")
    got = json.loads(stdout.strip().splitlines()[-1])
    assert got["code"] == 0, stderr
    got["seconds"] = seconds
    return got


def _measured(path: Path, out: Path, pythonpath: str | None) -> dict:
    """One run in a fresh intermediate process, so RUSAGE_CHILDREN is this run's alone."""
    code = (
        "import json, resource, sys; sys.path.insert(0, sys.argv[4]); "
        "import bench_swivel_cli as b; from pathlib import Path; "
        "pp = None if sys.argv[3] == '-' else sys.argv[3]; "
        "r = b._run(Path(sys.argv[1]), Path(sys.argv[2]), pp); "
        "r['maxrss_kb'] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss; "
        "print(json.dumps(r))"
    )
    res = subprocess.run([sys.executable, "-c", code, str(path), str(out),
                          pythonpath or "-", str(Path(__file__).parent)],
                         capture_output=True, text=True, check=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def run(quick: bool = False) -> list[Result]:
    rows = 100_000 if quick else 1_000_000
    repeat = 1 if quick else 2
    with tempfile.TemporaryDirectory(prefix="armposture-bench-") as tmp:
        src = Path(tmp) / "wrist.csv"
        _write_input(src, rows)
        new = [_measured(src, Path(tmp) / "new.csv", None) for _ in range(repeat)]
        lines = (Path(tmp) / "new.csv").read_text().count("\n")
        assert lines == rows + 1, lines
        base = None
        if (BASELINE_SRC / "armposture").is_dir():
            base = [_measured(src, Path(tmp) / "old.csv", str(BASELINE_SRC))
                    for _ in range(repeat)]
            # the same swivel angles (the baseline's Criterion I kernels predate this
            # session's rewrites: equal to a few ulp, not bit for bit)
            import pandas as pd

            a = pd.read_csv(Path(tmp) / "old.csv")["swivel_rad"].to_numpy()
            b = pd.read_csv(Path(tmp) / "new.csv")["swivel_rad"].to_numpy()
            assert np.allclose(a, b, rtol=0, atol=1e-12), np.abs(a - b).max()
    best = min(new, key=lambda r: r["seconds"])
    memory = (f"peak RSS {best['maxrss_kb'] / 1024:.0f} MB (ru_maxrss; VmHWM "
              f"{best['hwm_kb'] / 1024:.0f} MB); limit {LIMIT_MB:.0f} MB")
    if base is not None:
        old = min(base, key=lambda r: r["seconds"])
        memory += (f"; baseline {old['maxrss_kb'] / 1024:.0f} MB (VmHWM "
                   f"{old['hwm_kb'] / 1024:.0f} MB)")
    return [
        Result(
            f"armposture swivel --criterion one, {rows:,} rows, whole command per row "
            f"({memory})",
            best["seconds"] / rows,
            rows,
            "pre-session package (/work/baseline/src), same command" if base else "",
            min(r["seconds"] for r in base) / rows if base else float("nan"),
            LIMIT_SECONDS / 1_000_000,
        ),
    ]
