"""``armposture drawing``: the Soechting-Terzuolo drawing study and its inverse.

Runs the simulation of Figs 8-11 (24^3 phase combinations x 100 random draws; a
30 degree grid x 20 draws with ``--quick``) and the inverse (requested planes to
EXO-UL7 joint trajectories), and writes CSV/JSON tables and PNG figures in ``-o DIR``
(built aside and swapped in whole; the command and seed recorded in
``.armposture-output.json``).
"""

from __future__ import annotations

import argparse

from ._common import add_side_option, add_study_subcommand

DESCRIPTION = """\
The drawing study of Soechting and Terzuolo (1986): random sinusoidal arm-angle
motions (24^3 phase combinations x 100 draws; a 30-deg grid x 20 draws with
--quick) and the orientation of their planes (Figs 8-11), then the inverse: the
EXO-UL7 joint trajectories that draw requested planes (azimuth, elevation,
slant).

Output (DIR, a folder): CSV tables (angles in deg, positions in m, base frame:
origin at the shoulder, x right, y forward, z up), a JSON summary
(drawing_metrics.json) and PNG figures. Prints the main numbers next to the
paper's and the files written, then a one-line summary on standard error."""

EXAMPLES = """\
armposture drawing -o out/drawing --quick       # a few seconds
armposture drawing -o out/drawing --side left --seed 3"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``drawing`` subcommand."""
    p = add_study_subcommand(
        subparsers, "drawing",
        help="drawing movements: simulation of Figs 8-11 and the inverse to EXO-UL7 joints",
        description=DESCRIPTION, examples=EXAMPLES,
        quick_help="small version: a 30-deg phase grid x 20 draws (a few seconds)",
        seed_help="seed of the random draws (default 0)")
    add_side_option(p, "drawing arm for the inverse")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study and the inverse; print the main numbers."""
    from pathlib import Path

    from ..studies.drawing import PAPER_FIG8_DEG, run_inverse_study, run_study
    from ._common import final_path, output_folder, progress, summary

    out = Path(args.out)
    with output_folder(args, out) as build:
        sr = run_study(build, quick=args.quick, seed=args.seed, progress=progress)
        inv = run_inverse_study(build, quick=args.quick, side=args.side, progress=progress)
    m = sr.metrics
    print(f"mean |Psi|, beta 180 deg out of phase: "
          f"{m['fig8_mean_abs_elevation_out_of_phase_deg']:.1f} deg "
          f"(paper {PAPER_FIG8_DEG['out_of_phase']:g})")
    print(f"mean |Psi|, beta in phase:             "
          f"{m['fig8_mean_abs_elevation_in_phase_deg']:.1f} deg "
          f"(paper {PAPER_FIG8_DEG['in_phase']:g})")
    print(f"mean |chi| same / opposite yaw half-cycles (beta 180): "
          f"{m['fig9_same_sign_mean_abs_azimuth_out_of_phase_deg']:.1f} / "
          f"{m['fig9_opposite_sign_mean_abs_azimuth_out_of_phase_deg']:.1f} deg")
    print(f"r(delta3, slant), beta 180 / in phase: {m['fig11_r_out_of_phase']:.3f} / "
          f"{m['fig11_r_in_phase']:.3f}")
    im = inv.metrics
    print(f"inverse: largest plane error for |Psi| < 45 deg: "
          f"{im['inverse_max_plane_error_low_deg']:.3g} deg "
          f"(rules alone: median {im['inverse_median_rules_plane_error_low_deg']:.1f}, "
          f"max {im['inverse_max_rules_plane_error_low_deg']:.1f} deg); "
          f"{int(im['inverse_requests_with_limit_rejections'])} of "
          f"{int(im['inverse_requests'])} requests with postures outside the joint limits")
    for path, _ in sr.figures + inv.figures:
        print(f"wrote {final_path(path, build, out)}")
    tables = list(sr.tables.values()) + list(inv.tables.values())
    for path in tables:
        print(f"wrote {final_path(path, build, out)}")
    summary("drawing", f"{len(tables)} tables and {len(sr.figures) + len(inv.figures)} figures "
                       f"written to {out} ({args.side} arm, seed {args.seed}"
                       f"{', quick' if args.quick else ''})")
    return 0
