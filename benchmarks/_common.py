"""Shared timing helpers for the benchmarks.

Benchmarks report ratios against a baseline measured in the same run, so that a
loaded machine slows both sides alike. Absolute times are printed for the README
but are never asserted in tests.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass
class Result:
    """One benchmark line.

    Attributes:
        name: what was measured.
        seconds: best time per item (per sample, per call, per step) [s].
        items: how many items one timed run processes.
        baseline: name of the baseline measured in the same run (or "").
        baseline_seconds: the baseline's time per item [s] (or nan).
        limit_seconds: the target per item [s] (or nan).
    """

    name: str
    seconds: float
    items: int = 1
    baseline: str = ""
    baseline_seconds: float = float("nan")
    limit_seconds: float = float("nan")

    @property
    def ratio(self) -> float:
        """Baseline time over this time (how many times faster than the baseline)."""
        return self.baseline_seconds / self.seconds

    @property
    def within_limit(self) -> bool | None:
        """Whether the time per item is within the target (None if no target)."""
        if self.limit_seconds != self.limit_seconds:  # nan
            return None
        return self.seconds <= self.limit_seconds


def best_time(func: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls of ``func`` over ``repeat`` runs, per call [s]."""
    func()  # warm up (imports, caches)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            func()
        best = min(best, (time.perf_counter() - start) / number)
    return best
