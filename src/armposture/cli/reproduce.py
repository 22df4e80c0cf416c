"""``armposture reproduce``: run every study and write the report (the main job)."""

from __future__ import annotations

import argparse
import sys

from ._common import add_subcommand, folder

DESCRIPTION = """\
Run the reaching, criteria, drawing, wrist and humans studies and write one
report: DIR/index.html (a summary of what is reproduced, every figure, our
numbers next to the papers' with their differences, 3D views) and
DIR/metrics.json (every number). The real recordings are read from
$ARMPOSTURE_DATA or ../shared/data when present; everything else is simulated
and labelled so. A report appears only when complete; an interrupted run leaves
the previous one.

Prints the status of each study and the report's path, then a one-line summary
on standard error. Exit code 1 when a study failed (the report still says why)."""

EXAMPLES = """\
armposture reproduce --quick -o report  # every study small
armposture reproduce -o report          # default size (about 5 minutes on 2 cores)
armposture reproduce --only drawing,wrist -o report"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``reproduce`` subcommand."""
    p = add_subcommand(subparsers, "reproduce",
                       help="run every study and write DIR/index.html and DIR/metrics.json",
                       description=DESCRIPTION, examples=EXAMPLES)
    p.add_argument("-o", "--out", default="report", metavar="DIR", type=folder,
                   help="report folder (default: ./report; a folder, so not '-')")
    p.add_argument("--quick", action="store_true",
                   help="run every study small (fewer subjects, draws and seeds, lower "
                        "rates: its numbers are less precise than the default run's)")
    p.add_argument("--only", default=None, metavar="KEYS",
                   help="comma-separated studies to run: reaching, criteria, drawing, wrist, "
                        "humans (default: all)")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--no-scenes", action="store_true", help="skip the 3D scene export")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the report; exit code 1 when a study failed (the report is still written)."""
    from ..report.reproduce import reproduce
    from ._common import summary

    only = [k.strip() for k in args.only.split(",") if k.strip()] if args.only else None
    if only:
        from ..exceptions import InputError
        from ..report.reproduce import STUDIES

        unknown = [k for k in only if k not in STUDIES]
        if unknown:
            raise InputError(f"--only {args.only}: no study named {', '.join(unknown)}; give "
                             f"a comma-separated list of {', '.join(STUDIES)}.",
                             argument="only")
    command = getattr(args, "command_line", "") or (
        "armposture reproduce -o " + str(args.out) + (" --quick" if args.quick else ""))
    report = reproduce(args.out, quick=args.quick, only=only,
                       show_progress=not args.no_progress, scenes=not args.no_scenes,
                       command=command)
    for o in report.outcomes:
        line = f"  {o.key:<10} {o.status}"
        if o.status in ("not available", "failed") and o.error:
            line += f": {o.error.splitlines()[0]}"
        print(line)
    if report.warnings:  # collected during the run, printed once here
        print(f"armposture reproduce: {len(report.warnings)} distinct warning(s) during the "
              "run (also in the report):", file=sys.stderr)
        for line in report.warnings:
            print(f"  {line}", file=sys.stderr)
    print(f"report: {report.index} ({report.seconds:.1f} s)")
    counts: dict[str, int] = {}
    for o in report.outcomes:
        counts[o.status] = counts.get(o.status, 0) + 1
    states = ", ".join(f"{n} {status}" for status, n in counts.items())
    if not report.ok:
        print(f"armposture reproduce: some studies failed ({states}); the report says why: "
              f"{report.index}", file=sys.stderr)
        return 1
    summary("reproduce", f"report written to {report.index} ({states}; "
                         f"{report.seconds:.0f} s{', quick' if args.quick else ''})")
    return 0
