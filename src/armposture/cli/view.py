"""``armposture view``: show measured and predicted postures in a meshcat viewer.

Postures come from one of:

* ``--wrist X Y Z`` [m] (base frame): the Criterion I prediction toward the mouth,
  and with ``--swivel-deg`` further postures at given swivel angles;
* ``--q-deg Q1 ... Q7``: one posture from joint angles;
* ``--csv FILE``: joint angles, one row per frame, columns ``q1..q7`` [rad] or
  ``q1_deg..q7_deg`` [deg], with an optional ``posture`` column (``measured``,
  ``criterion_1``, ...) that groups the rows into arms; several rows play as an
  animation.

The viewer listens on 127.0.0.1 only. ``--export FILE.html`` writes an offline page
instead of serving.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

from ._common import (
    add_arm_options,
    add_subcommand,
    finite_number,
    positive_number,
    read_failure,
)

DESCRIPTION = """\
Show arm postures in a 3D viewer (meshcat in the browser, served on 127.0.0.1
only): each posture is an arm in its own colour with a legend, with its elbow
circle (all elbow positions for that wrist) and swivel angle, the mouth target
and, on request, the manipulability ellipsoid. Positions are in the arm's base
frame: origin at the shoulder centre, x right, y forward, z up, in metres.

Postures come from one of:
  --wrist X Y Z   the Criterion I prediction toward the mouth for this wrist
                  centre [m] (default 0.15 0.4 -0.2), and with --swivel-deg
                  further postures at given swivel angles [deg];
  --q-deg Q1..Q7  one posture from its joint angles [deg];
  --csv FILE      joint angles, one row per frame (- for standard input):
                  columns q1..q7 [rad] or q1_deg..q7_deg [deg], optional column
                  posture (measured, criterion_1, criterion_2, combined or any
                  name) grouping the rows into arms; several rows of one arm
                  play as an animation (the output of armposture swivel works).

Joint limits: a posture outside the arm's joint limits (a criterion may predict
one) is still drawn, labelled "... (outside the joint limits)" in the legend,
and one warning per joint goes to standard error with the joint, its angle and
its limits [deg]. With --within-limits such a posture is refused instead (an
error, non-zero exit).

Prints the viewer's address (or the page written with --export)."""

EXAMPLES = """\
armposture view --wrist 0.2 0.3 -0.2 --swivel-deg -30 0
armposture view --csv postures.csv --fps 100 --export postures.html
armposture view --q-deg 30 -20 10 70 0 0 0 --manipulability --seconds 60
armposture swivel reach.csv -o - | armposture view --csv - --export - > reach.html"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``view`` subcommand."""
    p = add_subcommand(
        subparsers, "view",
        help="show predicted and measured arm postures (meshcat, 127.0.0.1 only)",
        description=DESCRIPTION, examples=EXAMPLES)
    add_arm_options(p, height_help="body height [m]: segment lengths and the mouth target "
                                   "(1.75)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--wrist", type=finite_number, nargs=3, metavar=("X", "Y", "Z"),
                     help="wrist centre in the base frame [m] (default 0.15 0.4 -0.2)")
    src.add_argument("--q-deg", type=finite_number, nargs="+", metavar="Q",
                     help="joint angles q1..q7 of one posture [deg]")
    src.add_argument("--csv", metavar="FILE",
                     help="CSV of joint angles (see above), or - for standard input")
    p.add_argument("--swivel-deg", type=finite_number, nargs="*", default=[], metavar="PHI",
                   help="with --wrist: also show these swivel angles [deg]")
    p.add_argument("--within-limits", action="store_true",
                   help="refuse (error, non-zero exit) a posture outside the joint "
                        "limits instead of drawing it with a warning and a label")
    p.add_argument("--fps", type=positive_number, default=30.0,
                   help="animation frame rate [frames per second] (30)")
    p.add_argument("--no-mouth", action="store_true", help="do not draw the mouth target")
    p.add_argument("--manipulability", action="store_true",
                   help="draw the manipulability ellipsoid of each still posture")
    p.add_argument("--export", metavar="FILE.html",
                   help="write an offline page (or - for standard output) and exit")
    p.add_argument("--seconds", type=positive_number, default=None,
                   help="serve for this long [s] then exit (default: until Ctrl-C)")
    p.set_defaults(func=run)


def _read_csv(path: str, nq: int):
    """Joint angles by posture name from a CSV file (``-``: standard input).

    Returns:
        ``{name: (q, rows)}``: the joint angles ``(frames, nq)`` [rad] and, per frame,
        its 1-based data row in the file (the first row below the header is 1).
    """
    import csv

    import numpy as np

    from ..exceptions import DataFileError

    shown = "standard input" if path == "-" else path

    def read(handle) -> tuple[list[dict], list[int]]:
        # the data row of each row as the file has it: its line, minus the header's
        # (csv skips blank lines; a spreadsheet numbers them)
        reader = csv.DictReader(handle)
        got, lines = [], []
        for row in reader:
            got.append(row)
            lines.append(reader.line_num - 1)
        return got, lines

    try:
        if path == "-":
            rows, lines = read(sys.stdin)
        else:
            with open(path, newline="", encoding="utf-8") as handle:
                rows, lines = read(handle)
    except OSError as exc:
        raise DataFileError(read_failure(shown, exc, "a CSV file of joint angles")) from exc
    if not rows:
        raise DataFileError(f"{shown} has no data rows (a header line, then one row per frame)")
    header = list(rows[0])
    rad = [f"q{i}" for i in range(1, nq + 1)]
    deg = [f"q{i}_deg" for i in range(1, nq + 1)]
    if all(c in header for c in rad):
        cols, factor = rad, 1.0
    elif all(c in header for c in deg):
        cols, factor = deg, math.pi / 180.0
    else:
        raise DataFileError(
            f"{shown}: expected columns {', '.join(rad)} [rad] or {', '.join(deg)} [deg], "
            f"found {header}"
        )
    groups: dict[str, list[list[float]]] = {}
    numbers: dict[str, list[int]] = {}
    for k, row in zip(lines, rows, strict=True):
        try:
            values = [float(row[c]) * factor for c in cols]
        except (TypeError, ValueError) as exc:
            raise DataFileError(f"{shown}, data row {k} (the first row below the header is "
                                f"1): not a number ({exc})") from exc
        if not all(math.isfinite(v) for v in values):
            raise DataFileError(f"{shown}, data row {k} (the first row below the header is "
                                f"1): NaN or infinity in a joint angle; remove or fill the row")
        name = row.get("posture") or "measured"
        groups.setdefault(name, []).append(values)
        numbers.setdefault(name, []).append(k)
    return {name: (np.array(v), numbers[name]) for name, v in groups.items()}


def _check_limits(arm, name: str, q, refuse: bool, rows=None) -> bool:
    """Warn about (or refuse) joints of ``q`` outside the arm's limits.

    Args:
        arm: the :class:`armposture.Arm`.
        name: the posture's name.
        q: joint angles, shape ``(nq,)`` or ``(frames, nq)`` [rad].
        refuse: raise instead of warning.
        rows: the 1-based data row of each frame in the input CSV (None: not from a
            file; frames are then numbered from 1).

    Returns:
        Whether a joint is outside its limits (warned on standard error).

    Raises:
        JointLimitError: ``refuse`` and a joint outside its limits (the farthest one).
    """
    import numpy as np

    from ..exceptions import JointLimitError
    from ..kinematics import LIMIT_TOLERANCE

    q = np.atleast_2d(np.asarray(q, dtype=float))
    lo, hi = arm.lower_limits, arm.upper_limits
    excess = np.maximum(lo - q, q - hi)  # > 0 outside, shape (frames, nq)
    outside = excess > LIMIT_TOLERANCE
    if not outside.any():
        return False
    lines = []
    for j in np.flatnonzero(outside.any(axis=0)):
        k = int(np.argmax(excess[:, j]))
        row = f"data row {rows[k]}" if rows is not None else f"frame {k + 1}"
        where = (f" ({row}; {int(outside[:, j].sum())} of {len(q)} frames outside)"
                 if len(q) > 1 else (f" ({row})" if rows is not None else ""))
        lines.append((float(excess[k, j]), j, float(q[k, j]),
                      f"posture '{name}' is outside the joint limits: "
                      f"{arm.joint_names[j]} = {math.degrees(q[k, j]):.1f} deg, limits "
                      f"[{math.degrees(lo[j]):.1f}, {math.degrees(hi[j]):.1f}] deg{where}"))
    if refuse:
        _, j, value, text = max(lines)
        raise JointLimitError(text + "; drop --within-limits to draw it with a warning",
                              joint=arm.joint_names[j], value=value,
                              lower=float(lo[j]), upper=float(hi[j]))
    for *_, text in lines:
        print(f"armposture view: warning: {text}", file=sys.stderr)
    if np.max(np.abs(q)) > 2.0 * math.pi:
        print("armposture view: warning: joint angles beyond 360 deg; are degrees given in "
              "columns q1..q7 [rad]? Name the columns q1_deg..q7_deg for degrees.",
              file=sys.stderr)
    return True


def _outside_style(viewer, name: str, outside: bool):
    """The posture's own style labelled "... (outside the joint limits)", or None."""
    if not outside:
        return None
    from ..viz import PostureStyle

    st = viewer.style(name)
    return PostureStyle(f"{st.label} (outside the joint limits)", st.colour, st.opacity)


def run(args: argparse.Namespace) -> int:
    """Build the scene, then serve it (or export it)."""
    import numpy as np

    from .. import load_exo_ul7
    from ..exceptions import InputError
    from ..viz import ArmViewer
    from ._common import summary as say

    arm = load_exo_ul7(args.side, body_mass=args.mass, height=args.height)
    mouth = None
    if not args.no_mouth:
        try:
            from ..criteria import mouth_target

            mouth = arm.shoulder + mouth_target(args.height, args.side)
        except ImportError:  # criteria not installed: no target
            mouth = None
    viewer = ArmViewer(arm, serve=args.export is None)
    try:
        still: dict[str, np.ndarray] = {}
        moving: dict[str, np.ndarray] = {}
        rows: dict[str, list[int]] = {}
        if args.q_deg is not None:
            if len(args.q_deg) != arm.nq:
                raise InputError(f"--q-deg needs {arm.nq} angles, got {len(args.q_deg)}")
            still["measured"] = np.radians(args.q_deg)
        elif args.csv is not None:
            for name, (q, numbers) in _read_csv(args.csv, arm.nq).items():
                (still if len(q) == 1 else moving)[name] = q[0] if len(q) == 1 else q
                rows[name] = numbers
        else:
            wrist = np.array(args.wrist if args.wrist is not None else (0.15, 0.4, -0.2))
            if mouth is not None:
                from ..criteria import criterion_one

                phi = float(criterion_one(arm.shoulder, wrist, mouth))
                still["criterion_1"] = arm.inverse(wrist, phi, limits="ignore")
                print(f"Criterion I swivel angle: {math.degrees(phi):.1f} deg",
                      file=sys.stderr if args.export == "-" else sys.stdout)
            for deg in args.swivel_deg:
                still[f"swivel {deg:+g} deg"] = arm.inverse(wrist, math.radians(deg),
                                                           limits="ignore")
            if not still:
                still["lowest elbow"] = arm.inverse(wrist, 0.0, limits="ignore")
        outside = {name: _check_limits(arm, name, q, args.within_limits, rows.get(name))
                   for name, q in {**still, **moving}.items()}
        for name, q in still.items():
            viewer.add_posture(name, q, elbow_circle=True, swivel=True,
                               manipulability=args.manipulability,
                               style=_outside_style(viewer, name, outside[name]))
        for name, q in moving.items():
            if outside[name]:  # the label, set before the animation
                viewer.add_posture(name, q[0], style=_outside_style(viewer, name, True))
        if mouth is not None:
            viewer.add_target(mouth)
        if moving:
            viewer.animate(moving, fps=args.fps, repetitions=1000)
        n_frames = max([len(q) for q in moving.values()], default=1)
        summary = (f"{len(still) + len(moving)} posture(s) of the {args.side} arm"
                   + (f", {n_frames} frames at {args.fps:g} per second" if moving else ""))
        if args.export == "-":
            sys.stdout.write(viewer.static_html(title=f"armposture view ({args.side} arm)"))
            sys.stdout.flush()
            say("view", f"{summary} written to standard output")
            return 0
        if args.export:
            path = viewer.save_html(args.export, title=f"armposture view ({args.side} arm)")
            say("view", f"{summary} written to {path}")
            return 0
        print(f"viewer: {viewer.url}  (127.0.0.1 only; Ctrl-C to stop)", flush=True)
        deadline = None if args.seconds is None else time.monotonic() + args.seconds
        while deadline is None or time.monotonic() < deadline:
            time.sleep(0.2)
        say("view", f"{summary} served at {viewer.url} for {args.seconds:g} s")
        return 0
    finally:
        viewer.close()
