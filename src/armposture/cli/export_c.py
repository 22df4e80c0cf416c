"""``armposture export-c``: Criterion I (and/or one Criterion II step) as C99 for firmware.

Examples::

    armposture export-c -o firmware/
    armposture export-c -o firmware/ --side left --mass 60 --height 1.62
    armposture export-c -o firmware/ --criterion both

``--criterion one`` (the default) writes ``armposture_swivel.h`` and
``armposture_swivel.c`` (:func:`armposture.criteria.export_c.export_c`), exposing::

    int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);

It returns 0, 1 when the angle was moved to the nearest feasible one, -1 out of
reach, -2 no posture inside the joint limits, -3 singular (see the header).
``--criterion two`` writes ``armposture_c2.h`` and ``armposture_c2.c``
(:func:`armposture.criteria.export_c2.export_criterion_two_c`), one greedy
Criterion II step with its state in a caller-owned struct::

    int armposture_c2_update(armposture_c2_state *state, const double wrist[3], double dt,
                             armposture_c2_scratch *scratch, double result[18]);

returning 0 (state advanced), 1 no swivel angle of the continuous branch inside the
limits, 2 a degenerate wrist. ``--criterion both`` writes the four files. All are
dependency-free C99 (``math.h`` only, no allocation); compile with
``cc -O2 -std=c99 -c`` and link with ``-lm``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ._common import add_arm_options, add_subcommand, folder

DESCRIPTION = """\
Write the swivel-angle estimators as dependency-free C99 for a controller
(math.h only, no allocation, no global state), the arm's parameters built in.
Which ones: --criterion one (default), two or both.

Criterion I with the exact nearest feasible posture (--criterion one):
DIR/armposture_swivel.h and DIR/armposture_swivel.c with

  int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);

It takes the wrist centre [m] in the arm's base frame (origin at the shoulder,
x right, y forward, z up) and returns the swivel angle [rad] and the four arm
joint angles [rad]. Return codes: 0 ok, 1 the angle was moved to the nearest
feasible one, -1 out of reach, -2 no posture inside the joint limits, -3
singular.

One greedy Criterion II step, least joint work (--criterion two):
DIR/armposture_c2.h and DIR/armposture_c2.c with

  int armposture_c2_update(armposture_c2_state *state, const double wrist[3],
                           double dt, armposture_c2_scratch *scratch,
                           double result[18]);

The caller owns the state (the previous swivel angle and the one before it,
has_before, the previous joints q1..q4 [rad], rates [rad/s] and torques [N m];
start it from the first sample's posture) and the scratch memory. Each call
takes the smoothed wrist centre [m] of the next sample (same frame) and the
time step dt [s], and writes the swivel angle [rad] in [-pi, pi), the cost [J],
q1..q4 and their rates, accelerations and torques (18 values). Return codes: 0
ok (the state advanced), 1 no swivel angle of the branch continuous with the
previous posture is inside the joint limits, 2 a degenerate wrist; on a nonzero
code the state is unchanged.

--criterion both writes the four files. Prints the paths of the files, then a
one-line summary on standard error."""

EXAMPLES = """\
armposture export-c -o firmware/
armposture export-c -o firmware/ --side left --mass 60 --height 1.62
armposture export-c -o firmware/ --criterion both
cc -O2 -std=c99 -c firmware/armposture_swivel.c     # then link with -lm
cc -O2 -std=c99 -c firmware/armposture_c2.c         # then link with -lm"""

def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``export-c`` subcommand."""
    p = add_subcommand(
        subparsers, "export-c",
        aliases=("export_c",),  # the module's name, as the registry of cli/__init__ lists it
        help="write Criterion I + nearest feasible posture (and/or one Criterion II step) "
             "as dependency-free C99",
        description=DESCRIPTION, examples=EXAMPLES)
    p.add_argument("-o", "--output", required=True, metavar="DIR", type=folder,
                   help="output folder of the files (a folder, so not '-'; a previous "
                        "armposture output there is replaced)")
    p.add_argument("--criterion", choices=("one", "two", "both"), default="one",
                   help="one: Criterion I, armposture_swivel.h/.c (default); two: one greedy "
                        "Criterion II step, armposture_c2.h/.c; both: the four files")
    add_arm_options(p, height_help="body height [m]: segment lengths and mouth target (1.75)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the files of ``--criterion`` and print their paths."""
    from ._common import final_path, output_folder, summary

    # the folder is built aside and swapped in whole (the C files and headers together)
    with output_folder(args, args.output) as build:
        paths: list[Path] = []
        if args.criterion in ("one", "both"):
            from ..criteria.export_c import export_c

            paths += export_c(build, side=args.side, body_mass=args.mass, height=args.height)
        if args.criterion in ("two", "both"):
            from ..criteria.export_c2 import export_criterion_two_c

            paths += export_criterion_two_c(build, side=args.side, body_mass=args.mass,
                                            height=args.height)
    for path in paths:
        print(final_path(path, build, args.output))
    summary("export-c", f"{', '.join(Path(p).name for p in paths)} for the {args.side} arm "
                        f"({args.mass:g} kg, {args.height:g} m) written to {args.output}")
    return 0
