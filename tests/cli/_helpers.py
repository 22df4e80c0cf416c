"""Helpers of the command-line tests: input files written by the test, runs in a process."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

HEADER = ["time", "wrist_x", "wrist_y", "wrist_z"]


def reach(n: int = 60, rate: float = 100.0) -> tuple[np.ndarray, np.ndarray]:
    """A short minimum-jerk reach well inside the workspace: time (n,) [s], wrist (n, 3) [m]."""
    t = np.arange(n) / rate
    s = t / t[-1]
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    a, b = np.array([0.15, 0.25, -0.25]), np.array([0.0, 0.40, 0.0])
    return t, a + p[:, None] * (b - a)


def write_csv(path: Path, header: list[str], rows) -> Path:
    """A CSV file with this header and these rows."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return path


def wrist_csv(path: Path, t, wrist) -> Path:
    """The input of ``armposture swivel``."""
    return write_csv(path, HEADER, np.column_stack([t, wrist]).tolist())


def run(args: list[str], stdin: bytes | None = None, timeout: float = 180):
    """``armposture ARGS`` in a fresh process: ``(returncode, stdout bytes, stderr text)``."""
    proc = subprocess.run([sys.executable, "-m", "armposture", *args], input=stdin,
                          capture_output=True, timeout=timeout)
    return proc.returncode, proc.stdout, proc.stderr.decode("utf-8", "replace")
