"""Run every benchmark: ``python benchmarks/run.py [--quick] [NAME ...]``.

Each ``benchmarks/bench_<name>.py`` exposes ``run(quick: bool) -> list[Result]``.
The table printed gives the time per item, the target, and the ratio
against a baseline measured in the same run.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def _fmt(seconds: float) -> str:
    if seconds != seconds:
        return "-"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def main(argv: list[str] | None = None) -> int:
    """Run the benchmarks named (all by default) and print the table."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("names", nargs="*", help="benchmark modules (without bench_)")
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args(argv)
    names = args.names or sorted(p.stem[6:] for p in HERE.glob("bench_*.py"))
    failed = 0
    print(f"{'benchmark':58s} {'per item':>10s} {'target':>10s} {'ratio':>10s}  baseline")
    for name in names:
        module = importlib.import_module(f"bench_{name}")
        for res in module.run(quick=args.quick):
            ok = res.within_limit
            failed += ok is False
            ratio = "-" if res.baseline == "" else f"{res.ratio:.3g}x"
            flag = "" if ok is None else (" ok" if ok else " OVER TARGET")
            print(
                f"{res.name:58s} {_fmt(res.seconds):>10s} {_fmt(res.limit_seconds):>10s} "
                f"{ratio:>10s}  {res.baseline}{flag}"
            )
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
