"""``armposture urdf``: write the URDF of the EXO-UL7 left or right arm.

Examples::

    armposture urdf --side right --mass 75 --height 1.75 -o exo_ul7_right.urdf
    armposture urdf --side left --upper-arm 0.30 --forearm 0.26 -o -   # to stdout

The committed default models are regenerated with::

    armposture urdf --side right -o urdf/exo_ul7_right.urdf
    armposture urdf --side left -o urdf/exo_ul7_left.urdf
"""

from __future__ import annotations

import argparse
import sys

from ._common import add_arm_options, add_subcommand

DESCRIPTION = """\
Write the URDF of one EXO-UL7 arm (kinematics of paper 004, 7 joints). Segment
lengths come from the height (de Leva 1996) unless --upper-arm and --forearm
are given; masses and inertias from the body mass. Base frame: origin at the
shoulder centre, x right, y forward, z up [m]; the fixed frames shoulder,
elbow, wrist and hand name the joint centres for armposture.load_arm.

Output: one URDF (XML) file, or standard output with -o -; a one-line summary
on standard error."""

EXAMPLES = """\
armposture urdf --side right --mass 75 --height 1.75 -o exo_ul7_right.urdf
armposture urdf --side left --upper-arm 0.30 --forearm 0.26 -o -   # to standard output"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``urdf`` subcommand."""
    p = add_subcommand(
        subparsers, "urdf",
        help="write the URDF of the EXO-UL7 arm (kinematics of paper 004, de Leva inertias)",
        description=DESCRIPTION, examples=EXAMPLES)
    add_arm_options(p, height_help="body height [m]: segment lengths (1.75)")
    p.add_argument("--upper-arm", type=float, default=None, metavar="L1",
                   help="upper-arm length, shoulder to elbow centre [m] (default: from the "
                        "height)")
    p.add_argument("--forearm", type=float, default=None, metavar="L2",
                   help="forearm length, elbow to wrist centre [m] (default: from the height)")
    p.add_argument("--sex", choices=("male", "female"), default="male",
                   help="de Leva table of segment masses and inertias (male)")
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="output URDF file, or - for standard output")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Generate the URDF and write it to ``args.output`` (``-``: standard output)."""
    from .._validation import as_path
    from ..io_utils import atomic_write_text
    from ..model.anthropometry import segment_inertias
    from ..model.urdf import exo_ul7_urdf
    from ._common import summary

    text = exo_ul7_urdf(args.side, body_mass=args.mass, height=args.height,
                        upper_arm_length=args.upper_arm, forearm_length=args.forearm,
                        sex=args.sex)
    # the lengths the URDF was built with (its arguments are checked by now)
    segs = segment_inertias(args.mass, args.height, args.sex,
                            upper_arm_length=args.upper_arm, forearm_length=args.forearm)
    if args.output == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
        where = "standard output"
    else:
        path = as_path(args.output, "path")
        atomic_write_text(path, text)
        where = str(path)
    summary("urdf", f"{args.side} arm for {args.mass:g} kg, {args.height:g} m (L1 "
                    f"{segs['upper_arm'].length:.4f} m, L2 {segs['forearm'].length:.4f} m), "
                    f"written to {where}")
    return 0
