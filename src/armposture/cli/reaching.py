"""``armposture reaching``: the reaching study (simulated protocol, or recordings).

Without ``--recording`` it simulates the protocol of paper 004 section 4 (clearly
labelled SIMULATED) and writes the section 5 statistics as CSV/JSON tables and PNG
figures to ``-o DIR``. With ``--recording FILE`` (C3D, TRC or CSV of markers; one
of the presets of :data:`armposture.mocap.PRESETS` chosen with ``--markers``) it
computes joint centres, the measured swivel angle per frame, the segment lengths,
Criterion I and II and their errors, and the consistency at repeated hand
positions (:mod:`armposture.mocap.analysis`, written by :mod:`armposture.studies.mocap`).

The folder is built aside and swapped in whole when the run succeeds; it records the
command and the seed in ``.armposture-output.json``.
"""

from __future__ import annotations

import argparse

from ._common import add_study_subcommand

DESCRIPTION = """\
Posture statistics of paper 004 (posture consistency, systematic error, p_TJ,
MEAN_target) for the measured swivel angle and for Criterion I, Criterion II
and their combination.

Without --recording: simulates the 8-session, 44-target reaching protocol of
paper 004 section 4 with simulated subjects (everything labelled SIMULATED).
With --recording FILE: analyses marker recordings instead. Input formats: C3D,
TRC (OpenSim) or CSV with columns time,<marker>_x,<marker>_y,<marker>_z (first
line "# units: mm" or m); positions in the lab frame of the file, turned into
the arm's base frame (origin at the shoulder, x right, y forward, z up) by the
marker preset (--markers).

With --recording - the recording is read from standard input (DIR/stdin/).

Output (DIR, a folder): simulated, CSV tables (per target and trial, angles in
deg), a JSON summary and PNG figures in the form of paper 004 Figs 9-17;
recordings, DIR/<file name>/frames.csv (per frame: time [s], elbow and wrist
[m, base frame], measured and estimated swivel angles [deg]), summary.json
(errors, segment lengths, consistency) and swivel.png. Prints the statistics,
then a one-line summary on standard error."""

EXAMPLES = """\
armposture reaching -o out/reaching --quick          # simulated, 2 subjects at 25 Hz
armposture reaching -o out/reaching                  # 5 subjects x 280 trials at 200 Hz
armposture reaching -o out/box --recording markers_analogs.c3d --markers pyomeca_box_lifting
armposture reaching -o out/box --recording - --markers pyomeca_box_lifting < trial.c3d"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``reaching`` subcommand."""
    p = add_study_subcommand(
        subparsers, "reaching",
        help="posture statistics of the reaching protocol (simulated) or of recordings",
        description=DESCRIPTION, examples=EXAMPLES,
        quick_help="small version (2 subjects, 1 repeat; recordings: the first 200 frames)",
        seed_help="seed of the simulated subjects (default 0)")
    p.add_argument("--recording", nargs="+", metavar="FILE", default=None,
                   help="marker recordings (C3D, TRC or CSV) to analyse instead of the "
                        "simulation; '-' reads one from standard input")
    markers = p.add_argument(
        "--markers", default=None, metavar="PRESET",
        help="marker map preset for the recordings, e.g. pyomeca_box_lifting, "
             "kineticstoolkit_wheelchair (default: guessed from the marker names; an "
             "unknown name lists the presets)")
    markers.remedy_for = {"; pass one of ": "; give --markers, one of "}  # type: ignore[attr-defined]
    p.add_argument("--static", default=None, metavar="FILE",
                   help="static trial for trunk calibration (wheelchair marker set; "
                        "'-': standard input, if --recording does not read it)")
    units = p.add_argument(
        "--units", choices=("mm", "m"), default=None,
        help="recordings: the unit of the marker positions, for a file that does not say "
             "(default: the file's own, e.g. POINT:UNITS of a C3D or a '# units: mm' line)")
    units.remedy_for = {"or pass units='mm' / units='m'": "or give --units mm or --units m",  # type: ignore[attr-defined]
                        "pass units='mm' or units='m'": "give --units mm or --units m",
                        "pass units='mm' or 'm'": "give --units mm or --units m",
                        "pass units='mm' (the file's unit)": "give --units mm",
                        "pass units='m' (the file's unit)": "give --units m"}
    frame_rate = p.add_argument(
        "--frame-rate", type=float, default=None, metavar="HZ",
        help="CSV recordings: the sampling rate [Hz], for a file without a time column (or "
             "to ignore it)")
    frame_rate.remedy_for = {"pass rate=... [Hz]": "give --frame-rate HZ",  # type: ignore[attr-defined]
                             "pass rate=...": "give --frame-rate HZ"}
    p.add_argument("--no-criterion-two", action="store_true",
                   help="skip Criterion II (slow: about a millisecond per sample)")
    p.add_argument("--subject", choices=("soechting_flanders", "criterion_one"),
                   default="soechting_flanders",
                   help="simulated subject: the independent Soechting-Flanders model "
                        "(default) or the Criterion I-based one")
    p.add_argument("--rate", type=simulation_rate, default=None, metavar="HZ",
                   help="sampling rate of the simulation [Hz], in (0, 10000] (default 200, "
                        "quick 25)")
    p.set_defaults(func=run)


#: The highest simulation rate accepted [Hz]: beyond any motion-capture system, and the
#: simulation's time and memory grow with the rate.
MAX_RATE_HZ = 10_000.0


def simulation_rate(text: str) -> float:
    """An ``argparse`` type: the simulation's sampling rate, in (0, MAX_RATE_HZ] Hz."""
    from ._common import positive_number

    value = positive_number(text)
    if value > MAX_RATE_HZ:
        raise argparse.ArgumentTypeError(
            f"{text!r}: at most {MAX_RATE_HZ:g} Hz (the default is 200 Hz, where Criterion II "
            "has converged)")
    return value


def run(args: argparse.Namespace) -> int:
    """Run the study and print where the outputs are."""
    from pathlib import Path

    from ._common import output_folder, progress, summary

    out = Path(args.out)
    if args.recording:
        return _run_recordings(args, out)
    from ..studies.reaching import run_study, summary_dict

    with output_folder(args, out) as build:
        analysis, tables, figures = run_study(build, quick=args.quick, seed=args.seed,
                                              progress=progress,
                                              criterion_two=not args.no_criterion_two,
                                              subject=args.subject, rate=args.rate)
    s = summary_dict(analysis)
    print(s["data"])
    for key in ("measured", "criterion_one", "criterion_two", "combined"):
        if f"{key}_median_deg" in s:
            med = s[f"{key}_median_deg"]
            mx = s[f"{key}_max_deg"]
            print(f"  {key:14s} posture difference: median per subject "
                  f"{', '.join(f'{v:.2f}' for v in med.values())} deg; "
                  f"max {', '.join(f'{v:.2f}' for v in mx.values())} deg")
    for note in analysis.notes:
        print(f"  note: {note}")
    summary("reaching", f"SIMULATED protocol ({args.subject} subjects, seed {args.seed}"
                        f"{', quick' if args.quick else ''}): {len(tables)} tables and "
                        f"{len(figures)} figures written to {out}")
    return 0


def _run_recordings(args: argparse.Namespace, out) -> int:
    """Analyse each recording (``-``: standard input) into ``out/<name>/``."""
    import contextlib
    from pathlib import Path

    from ..exceptions import InputError
    from ._common import output_folder, stdin_to_file, summary

    if [*args.recording, args.static].count("-") > 1:
        raise InputError("standard input ('-') can be read once: give at most one of "
                         "--recording and --static as '-', the others as files.")
    if args.markers is not None:
        from ..mocap import PRESETS

        if args.markers not in PRESETS:
            raise InputError(f"--markers {args.markers}: no such marker preset; give one of "
                             f"{', '.join(PRESETS)} (or leave it out to guess it from the "
                             "marker names).", argument="markers")
    names = [("stdin" if path == "-" else Path(path).stem) for path in args.recording]
    if len(set(names)) < len(names):
        raise InputError("two --recording files have the same name; each writes the folder "
                         "named after its file: rename one.", argument="recording")
    with contextlib.ExitStack() as stack:
        static = (stack.enter_context(stdin_to_file(args.static))
                  if args.static is not None else None)
        from ..studies.mocap import analyse_recording_file

        with output_folder(args, out) as build:
            texts = []
            for path, name in zip(args.recording, names, strict=True):
                with stdin_to_file(path) as readable:
                    result = analyse_recording_file(
                        readable, build / name, preset=args.markers, quick=args.quick,
                        criterion_two=not args.no_criterion_two, static=static,
                        read_options=_read_options(args, readable, static),
                    )
                texts.append(result.text())
    for text in texts:
        print(text)
    summary("reaching", f"{len(texts)} recording(s) analysed"
                        f"{' (first 200 frames, quick)' if args.quick else ''}; outputs in "
                        + ", ".join(str(out / name) for name in names))
    return 0


def _read_options(args: argparse.Namespace, path: str, static: str | None) -> dict:
    """The reader options of ``--units`` and ``--frame-rate`` for this recording.

    Raises:
        InputError: ``--frame-rate`` with a C3D or TRC file (they carry their rate).
    """
    from pathlib import Path

    from ..exceptions import InputError

    options: dict = {}
    if args.units is not None:
        options["units"] = args.units
    if args.frame_rate is not None:
        files = [path] + ([static] if static is not None else [])
        if any(Path(f).suffix.lower() != ".csv" for f in files):
            raise InputError("--frame-rate applies to CSV recordings only (a C3D or TRC file "
                             "carries its own rate); leave it out for this file.",
                             argument="frame_rate")
        options["rate"] = args.frame_rate
    return options
