"""InMotion3 PS axis: identification (eqs 6-7), perceived inertia (eq 3) and Table I.

    python experiments/wrist_force_control.py [--quick] [-o out/wrist_force]

1. Identifies g_PS, b_PS, B_PS from 5 simulated noisy static and back-driven
   tests (paper 001 section III) and prints the errors.
2. Measures the perceived inertia under force control (K_P = 150..300) by the
   same back-driving regression, against eq 3, at 200 Hz and at higher control
   rates (the gap is the sampled loop's latency).
3. Simulates the PS and clock-game tasks under MO, GC, FC1-FC4 (Table I).
Writes ``force_control.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("-o", "--out", default="out/wrist_force")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    import numpy as np

    from armposture.io_utils import atomic_write_text
    from armposture.wrist.force_control import FC3, TABLE_I_CONDITIONS, perceived_inertia_theory
    from armposture.wrist.identification import (
        filtered_derivatives,
        fit_inertia_friction,
        identify_ps_axis,
        simulate_backdriven_test,
    )
    from armposture.wrist.torque_tables import PAPER_TABLE_I, torque_table

    quick = args.quick
    res = identify_ps_axis(np.random.default_rng(args.seed), n_trials=2 if quick else 5,
                           duration=5.0 if quick else 10.0)
    out: dict = {"identified": {"g_PS": res.gravity, "b_PS": res.damping,
                                "b_PS_raw": res.damping_raw, "B_PS": res.inertia,
                                "tau_0": res.offset}}
    for name, val, true in (("g_PS", res.gravity, 2.254), ("b_PS", res.damping, 0.055),
                            ("B_PS", res.inertia, 0.012)):
        print(f"{name}: {val:.5f} (true {true}, error {100 * (val / true - 1):+.2f} %)")
    print(f"b_PS of the raw eq 7 regression: {res.damping_raw:.4f} (controller latency)")

    rates = ((200.0, 1),) if quick else ((200.0, 1), (200.0, 0), (1000.0, 1), (2000.0, 1))
    pi = {}
    for rate, delay in rates:
        sim = simulate_backdriven_test(np.random.default_rng([args.seed, 1]), FC3, rate=rate,
                                       delay_steps=delay, duration=5.0 if quick else 10.0)
        _, qd, qdd, tau = filtered_derivatives(sim.q_measured, sim.tau_sensed, rate)
        e = int(rate)
        fit = fit_inertia_friction(tau[e:-e], qd[e:-e], qdd[e:-e])
        theory = perceived_inertia_theory(250.0)
        pi[f"{rate:.0f}Hz_delay{delay}"] = fit.inertia
        print(f"perceived inertia K_P 250 at {rate:.0f} Hz, delay {delay}: {fit.inertia:.5f} "
              f"kg m^2 (eq 3: {theory:.5f}, {100 * (fit.inertia / theory - 1):+.1f} %; "
              f"paper 0.0037)")
    out["perceived_inertia_FC3"] = pi

    conds = TABLE_I_CONDITIONS if not quick else TABLE_I_CONDITIONS[:3]
    rows = torque_table(np.random.default_rng([args.seed, 2]), conditions=conds,
                        n_pairs=1 if quick else 3)
    print("        peak PS        peak 3-DOF     mean PS        mean 3-DOF   (paper in brackets)")
    for r in rows:
        p = PAPER_TABLE_I[r.condition]
        cells = [r.peak_ps, r.peak_3dof, r.mean_ps, r.mean_3dof]
        print(f"{r.condition:4s} " + "  ".join(
            f"{c[0]:.3f} [{pp[0]:.3f}]" for c, pp in zip(cells, p, strict=True)))
    out["table_I"] = {r.condition: [r.peak_ps, r.peak_3dof, r.mean_ps, r.mean_3dof]
                      for r in rows}
    atomic_write_text(Path(args.out) / "force_control.json", json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
