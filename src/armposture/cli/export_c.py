"""``armposture export-c``: Criterion I with the nearest feasible posture as C99 for firmware.

Examples::

    armposture export-c -o firmware/
    armposture export-c -o firmware/ --side left --mass 60 --height 1.62

Writes ``armposture_swivel.h`` and ``armposture_swivel.c`` (dependency-free C99:
``math.h`` only, no allocation), the arm's parameters built in, exposing::

    int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);

Returns 0, 1 when the angle was moved to the nearest feasible one, -1 out of reach,
-2 no posture inside the joint limits, -3 singular (see the header). Compile with
``cc -O2 -std=c99 -c armposture_swivel.c`` and link with ``-lm``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ._common import add_arm_options, add_subcommand, folder

DESCRIPTION = """\
Write Criterion I with the exact nearest feasible posture as dependency-free
C99 for a controller: DIR/armposture_swivel.h and DIR/armposture_swivel.c
(math.h only, no allocation), the arm's parameters built in. The function

  int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);

takes the wrist centre [m] in the arm's base frame (origin at the shoulder, x
right, y forward, z up) and returns the swivel angle [rad] and the four arm
joint angles [rad]. Return codes: 0 ok, 1 the angle was moved to the nearest
feasible one, -1 out of reach, -2 no posture inside the joint limits, -3
singular. Prints the paths of the two files, then a one-line summary on
standard error."""

EXAMPLES = """\
armposture export-c -o firmware/
armposture export-c -o firmware/ --side left --mass 60 --height 1.62
cc -O2 -std=c99 -c firmware/armposture_swivel.c     # then link with -lm"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``export-c`` subcommand."""
    p = add_subcommand(
        subparsers, "export-c",
        aliases=("export_c",),  # the module's name, as the registry of cli/__init__ lists it
        help="write Criterion I + nearest feasible posture as dependency-free C99",
        description=DESCRIPTION, examples=EXAMPLES)
    p.add_argument("-o", "--output", required=True, metavar="DIR", type=folder,
                   help="output folder of the two files (a folder, so not '-'; a previous "
                        "armposture output there is replaced)")
    add_arm_options(p, height_help="body height [m]: segment lengths and mouth target (1.75)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the two files and print their paths."""
    from ..criteria.export_c import export_c
    from ._common import final_path, output_folder, summary

    # the folder is built aside and swapped in whole (the C file and its header together)
    with output_folder(args, args.output) as build:
        paths = export_c(build, side=args.side, body_mass=args.mass, height=args.height)
    for path in paths:
        print(final_path(path, build, args.output))
    summary("export-c", f"{', '.join(Path(p).name for p in paths)} for the {args.side} arm "
                        f"({args.mass:g} kg, {args.height:g} m) written to {args.output}")
    return 0
