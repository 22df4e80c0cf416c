"""``armposture humans``: the swivel criteria against real humans (UE-ADL database).

The work is :func:`armposture.studies.humans.run_humans`; its module docstring lists
the outputs.
"""

from __future__ import annotations

import argparse

from ._common import add_subcommand, folder

DESCRIPTION = """\
The measured swivel angles of real humans (the UE-ADL motion-capture database:
activities of daily living, Vicon Nexus) against Criterion I, Criterion II,
their combination and fitted estimators, per trial and per task.

Input (DATA_DIR, a folder, so not '-'): the upstream layout, ADLxxx/ folders of
Vicon Nexus CSV trials (marker positions in mm, lab frame) with
ADLxxx_static.csv, and subjects.csv (or the upstream ADLinfo.xlsx) with the
segment lengths. The shoulder, elbow and wrist centres are computed from the
markers and expressed in the arm's base frame (origin at the shoulder centre, x
right, y forward, z up, in metres; a left arm mirrored to the right-arm
convention).

Output (OUT_DIR, a folder):
  trials/<trial>.csv   time [s], measured and estimated swivel angles
                       (swivel_<estimator>_rad [rad]), wrist_x,y,z [m, base
                       frame]
  metrics.json         per trial: task, side, RMS error per estimator [deg];
                       summaries per task, estimator and subject; the trials not
                       processed, with their reasons
  summary_by_task.csv, consistency.csv, unprocessable.csv, PNG figures
Prints the RMS error per task and estimator (mean and SD over trials, deg),
then a one-line summary on standard error.

--quick keeps every second frame (50 Hz, for Criterion II's speed) and repeats
1 and 2 only."""

EXAMPLES = """\
armposture humans ../shared/data/ue_adl -o out/humans --quick
armposture humans ../shared/data/ue_adl -o out/humans --subjects ADL001 ADL002
armposture humans ../shared/data/ue_adl -o out/humans --no-criterion-two   # fast"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``humans`` subcommand."""
    p = add_subcommand(
        subparsers, "humans",
        help="measured swivel angles of the UE-ADL database against the criteria",
        description=DESCRIPTION, examples=EXAMPLES)
    p.add_argument("data_dir", metavar="DATA_DIR", type=folder,
                   help="UE-ADL folder (ADLxxx/, subjects.csv or ADLinfo.xlsx)")
    p.add_argument("-o", "--out", required=True, metavar="OUT_DIR", type=folder,
                   help="output folder (a folder, so not '-'; a previous armposture output "
                        "there is replaced whole when the run succeeds)")
    p.add_argument("--subjects", nargs="+", metavar="ADLxxx", default=None,
                   help="only these subjects (default: every ADLxxx folder)")
    p.add_argument("--quick", action="store_true",
                   help="50 Hz (every second frame) and repeats 1-2 only")
    p.add_argument("--no-criterion-two", action="store_true",
                   help="skip Criterion II (about a millisecond per frame)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study and print the table per task and where the outputs are."""
    from ..studies.humans import run_humans, table_markdown
    from ._common import summary

    doc = run_humans(args.data_dir, args.out, subjects=args.subjects, quick=args.quick,
                     progress=not args.no_progress, criterion_two=not args.no_criterion_two)
    n = len(doc["trials"])
    print(f"{n} trials processed, {len(doc['unprocessable'])} not processed "
          f"(see {args.out}/unprocessable.csv)")
    if doc.get("summary"):
        print("RMS error per trial [deg], mean (SD) over trials:")
        print(table_markdown(doc["summary"]))
    for item in doc["unprocessable"]:
        print(f"not processed: {item['item']}: {item['reason']}")
    summary("humans", f"{n} trial(s) processed, {len(doc['unprocessable'])} not"
                      f"{' (quick: 50 Hz, repeats 1-2)' if args.quick else ''}; written to "
                      f"{args.out} (metrics.json, trials/)")
    return 0
