"""The clock game hand-held and on the robot: personal styles and the Helmholtz-like robot surfaces.

    python experiments/wrist_clock_game.py [--quick] [-o out/wrist_clock]

Three simulated subjects (distinct curvature and twist, thickness 1-3 deg) play 4
trials hand-held and attached to the InMotion3 under MO, GC and FC1-FC4 (the
loading model of :mod:`armposture.wrist.clock_game`). Also sweeps the ratio
``K_r / K_w`` of the loading model and shows C5 going from the personal value
to +1/2. Writes ``clock_game.csv`` and ``twist_sweep.csv``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("-o", "--out", default="out/wrist_clock")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    import numpy as np

    from armposture.io_utils import atomic_write_text
    from armposture.wrist import TABLE_I_CONDITIONS, fit_donders
    from armposture.wrist.clock_game import (
        PAPER_LIKE_SUBJECTS,
        ClockGame,
        robot_torsional_stiffness,
        simulate_trials,
    )
    from armposture.wrist.force_control import perceived_dynamics

    conds = {"hand-held": 0.0}
    conds.update({c.name: robot_torsional_stiffness(perceived_dynamics(c))
                  for c in TABLE_I_CONDITIONS})
    if args.quick:
        conds = {k: conds[k] for k in ("hand-held", "MO", "FC3")}
    lines = ["subject,condition,K_r,C1,C2,C3,C4,C5,C6,thickness_deg"]
    result: dict = {}
    for si, subj in enumerate(PAPER_LIKE_SUBJECTS):
        for ci, (name, k) in enumerate(conds.items()):
            game = ClockGame(rate=100.0 if k == 0 else 200.0)
            sim = simulate_trials(subj, np.random.default_rng([args.seed, si, ci]),
                                  robot_stiffness=k, game=game)
            fit = fit_donders(sim["rotvec"])
            C = fit.coefficients.mean(axis=0)
            result[(subj.name, name)] = C
            lines.append(",".join([subj.name, name, f"{k:.4g}", *(f"{c:.4f}" for c in C),
                                   f"{np.degrees(fit.thickness).mean():.3f}"]))
            print(f"{subj.name} {name:9s} K_r {k:6.3f} N m/rad  C4 {C[3]:+.3f}  C5 {C[4]:+.3f}  "
                  f"C6 {C[5]:+.3f}  thickness {np.degrees(fit.thickness).mean():.2f} deg")
    out = Path(args.out)
    atomic_write_text(out / "clock_game.csv", "\n".join(lines) + "\n")
    subj = PAPER_LIKE_SUBJECTS[0]
    sweep = ["ratio_Kr_over_Kw,C4,C5,C6"]
    ratios = (0, 0.3, 1, 3, 10, 100) if args.quick else (0, 0.1, 0.3, 1, 2, 3, 5, 10, 30, 100)
    for ratio in ratios:
        sim = simulate_trials(subj, np.random.default_rng([args.seed, 99]),
                              robot_stiffness=ratio * subj.preference_stiffness)
        C = fit_donders(sim["rotvec"]).coefficients.mean(axis=0)
        sweep.append(f"{ratio},{C[3]:.4f},{C[4]:.4f},{C[5]:.4f}")
    atomic_write_text(out / "twist_sweep.csv", "\n".join(sweep) + "\n")
    print("\n".join(sweep))
    return {"coefficients": result, "sweep": sweep}


if __name__ == "__main__":
    main()
