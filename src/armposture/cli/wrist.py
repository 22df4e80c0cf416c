"""``armposture wrist``: the wrist-pointing study (Donders surfaces, InMotion3 force control).

Runs the clock-game protocol hand-held and on the simulated robot, the
identification of the PS axis, the force-control study (perceived inertia,
Table I) and the real recordings, and writes CSV/JSON tables and PNG figures to
``-o DIR`` (built aside and swapped in whole; the command and seed recorded in
``.armposture-output.json``).
"""

from __future__ import annotations

import argparse

from ._common import add_study_subcommand, folder

DESCRIPTION = """\
The wrist studies of Campolo et al. and Tagliamonte et al.: Donders surfaces of
simulated subjects playing the clock game hand-held and attached to a simulated
InMotion3 wrist robot (motors off, gravity compensation, force control), the
identification of the robot's PS axis, its perceived inertia and Table I, and
the Donders fits of the real recordings (wheelchair racing, drill postures)
when the data folder is found. A folder without those recordings runs the study
without real data: the output says so and no wrist_real_data.csv is written.

Output (DIR, a folder): CSV tables (Donders coefficients C1-C6 without unit,
for the rotation vector tan(theta/2) * axis of the hand in the forearm; torques
in N m; inertias in kg m^2), a JSON summary (wrist_results.json) and PNG
figures. Prints the main numbers next to the papers', then a one-line summary
on standard error."""

EXAMPLES = """\
armposture wrist -o out/wrist --quick
armposture wrist -o out/wrist --data ../shared/data --seed 2"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``wrist`` subcommand."""
    p = add_study_subcommand(
        subparsers, "wrist",
        help="wrist pointing: Donders surfaces, InMotion3 identification and force control",
        description=DESCRIPTION, examples=EXAMPLES,
        quick_help="small settings (a few seconds)")
    p.add_argument("--data", default=None, metavar="DIR", type=folder,
                   help="folder of the real recordings (default: $ARMPOSTURE_DATA or "
                        "../shared/data; a folder, so not '-'); a folder holding none "
                        "of them runs the study without real data, and says so")
    p.add_argument("--no-figures", action="store_true", help="tables only, no PNG figures")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study and print its main numbers."""
    from pathlib import Path

    from ..exceptions import DataFileError
    from ..studies.wrist import REAL_RECORDINGS, run_study
    from ._common import output_folder, progress, summary

    if args.data and not Path(args.data).is_dir():
        raise DataFileError(f"--data {args.data}: no such folder of recordings.")
    with output_folder(args, args.out) as build:
        res = run_study(
            build, quick=args.quick, seed=args.seed,
            data_dir=Path(args.data) if args.data else None, figures=not args.no_figures,
            progress=progress,
        )
    cg, idr = res["clock_game"], res["identification"]
    print(f"Fick C5 = {res['fick_C5']:+.12f}, Helmholtz C5 = {res['helmholtz_C5']:+.12f}, "
          f"thickness {max(res['fick_thickness'], res['helmholtz_thickness']):.1e}")
    print(f"clock game mean C5: hand-held {cg['hand-held']['C5_mean']:+.3f}, motors off "
          f"{cg['MO']['C5_mean']:+.3f}, GC {cg['GC']['C5_mean']:+.3f}, "
          f"FC3 {cg['FC3']['C5_mean']:+.3f}")
    print(f"identified g_PS {idr['g_PS']:.4f} N m ({idr['g_PS_error_pct']:+.1f} %), "
          f"b_PS {idr['b_PS']:.4f} N m s/rad ({idr['b_PS_error_pct']:+.1f} %; raw "
          f"{idr['b_PS_raw']:.4f}), B_PS {idr['B_PS']:.5f} kg m^2 ({idr['B_PS_error_pct']:+.1f} %)")
    for c, p in res["perceived_inertia"].items():
        print(f"perceived inertia {c} (K_P {p['K_P']:.0f}): {p['simulated']:.5f} kg m^2, eq 3 "
              f"{p['theory']:.5f} ({p['deviation_pct']:+.1f} %), "
              f"vs B_PS {p['reduction_pct']:+.0f} %")
    print("Table I        peak PS  peak 3DOF  mean PS  mean 3DOF  [N m]")
    for c, r in res["table_I"].items():
        keys = ("peak_ps", "peak_3dof", "mean_ps", "mean_3dof")
        print(f"  {c:4s}  " + "  ".join(f"{r[k][0]:.3f}+-{r[k][1]:.3f}" for k in keys))
    real = res.get("real_data")
    if not real:  # no folder, or none of the recordings in it: no real-data table
        where = f" in {args.data}" if args.data else ""
        print(f"real recordings: not found{where} (the study reads "
              f"{', '.join(REAL_RECORDINGS)}; set ARMPOSTURE_DATA or pass --data); skipped, "
              "no wrist_real_data.csv written")
    if real and "racing" in real:
        rc = real["racing"]
        print(f"racing hand-in-forearm: thickness {rc['thickness']:.4f} (x along the forearm), "
              f"{rc['thickness_least_spread_x']:.4f} (x along the least-spread axis); "
              f"{rc['n_missing']} frames with a missing marker left out")
    if real and "drill" in real:
        wr = [e for e in real["drill"] if e["joint"] == "Wrist" and "thickness" in e]
        print(f"drill wrist: thickness {min(e['thickness'] for e in wr):.4f}-"
              f"{max(e['thickness'] for e in wr):.4f} over {len(wr)} subjects; "
              f"{real['drill_missing']} of {real['drill_rows']} rows are NaN "
              "(reported, not used)")
    n_fig = len(res.get("figures", []))
    summary("wrist", f"{len(res['files'])} tables and {n_fig} figures written to {args.out} "
                     f"(seed {args.seed}{', quick' if args.quick else ''})")
    return 0
