"""Controller-grade estimation: per-update and per-step times, against the
previous implementation timed in the same run.

The previous implementation is the untouched source tree of the previous release
(``$ARMPOSTURE_BASELINE_SRC``, default ``/work/baseline/src``), imported in a
subprocess with ``PYTHONPATH`` set to it; its rows are skipped (ratio "-") when that
tree is absent. Targets: streaming Criterion I at most 10 us per update, Criterion II
and combined streaming at most 200 us per update, batched Criterion II at most 100 us
per step, the exported C function at most 1 us per call.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import Result, best_time

BASELINE_SRC = Path(os.environ.get("ARMPOSTURE_BASELINE_SRC", "/work/baseline/src"))

#: The workloads, run by this process and by the baseline's (same code, other tree).
WORKLOAD = r"""
import json, sys, time, math
import numpy as np
import armposture
from armposture.criteria import SwivelStream, criterion_two

def best(f, repeat, number):
    f()
    b = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        b = min(b, (time.perf_counter() - t0) / number)
    return b

def reach(a, b, duration, rate):
    t = np.arange(0.0, duration + 0.5 / rate, 1.0 / rate)
    s = t / duration
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    return t, np.asarray(a) + p[:, None] * (np.asarray(b) - np.asarray(a))

quick = sys.argv[1] == "1"
arm = armposture.load_exo_ul7("right")
out = {}
for crit, rate, number in (("one", 1000.0, 400 if quick else 2000),
                           ("two", 100.0, 20 if quick else 60),
                           ("combined", 100.0, 20 if quick else 60)):
    t, w = reach([0.15, 0.25, -0.25], [0.0, 0.40, 0.0], 1.0, rate)
    stream = SwivelStream(arm, crit)
    k = [0]
    def update():
        i = k[0] % len(t)
        if i == 0:
            stream.reset()
        stream.update(t[i], w[i])
        k[0] += 1
    for _ in range(5):
        update()
    out["stream_" + crit] = best(update, 5 if quick else 7, number)
t2, w2 = reach([0.15, 0.25, -0.25], [-0.05, 0.40, 0.05], 0.5 if quick else 1.0, 100.0)
out["batch_two"] = best(lambda: criterion_two(arm, t2, w2, -0.3), 2 if quick else 9, 1) / (
    len(t2) - 1)
print(json.dumps(out))
"""


def _measure(pythonpath: Path | None, quick: bool, env_extra: dict | None = None) -> dict:
    env = dict(os.environ)
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    env.update(env_extra or {})
    proc = subprocess.run([sys.executable, "-c", WORKLOAD, "1" if quick else "0"],
                          capture_output=True, text=True, env=env, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _c_timing(quick: bool) -> tuple[float, float] | None:
    """ns per call of the exported C function (Criterion I angle feasible / moved)."""
    cc = shutil.which("cc")
    if cc is None:
        return None
    from armposture.criteria.export_c import export_c

    bench = r"""
#include <stdio.h>
#include <time.h>
#include "armposture_swivel.h"
static double run(const double w0[3], int n) {
    double w[3], phi, q[4], acc = 0.0;
    struct timespec a, b;
    int i;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (i = 0; i < n; ++i) {
        w[0] = w0[0] + 1e-9 * (i % 64); w[1] = w0[1]; w[2] = w0[2];
        armposture_swivel_one(w, &phi, q);
        acc += phi;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    if (acc == 12345.0) printf("!");
    return ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / n;
}
int main(int argc, char **argv) {
    const double feasible[3] = {0.1, 0.35, -0.2}, moved[3] = {-0.237, -0.19, 0.2};
    int n = argc > 1 ? 20000 : 200000, k;
    double best_f = 1e30, best_m = 1e30, x;
    for (k = 0; k < 15; ++k) { /* the best of 15 rounds: the machine is shared */
        x = run(feasible, n); if (x < best_f) best_f = x;
        x = run(moved, n / 4); if (x < best_m) best_m = x;
    }
    printf("%.3f %.3f\n", best_f, best_m);
    return 0;
}
"""
    with tempfile.TemporaryDirectory() as tmp:
        export_c(tmp)
        src = Path(tmp) / "bench.c"
        src.write_text(bench)
        exe = Path(tmp) / "bench"
        subprocess.run([cc, "-O2", "-std=c99", "-D_POSIX_C_SOURCE=199309L", "-o", str(exe),
                        str(src), str(Path(tmp) / "armposture_swivel.c"), "-lm"], check=True,
                       capture_output=True)
        args = [str(exe)] + (["quick"] if quick else [])
        f, m = subprocess.run(args, capture_output=True, text=True,
                              check=True).stdout.split()
    return float(f) * 1e-9, float(m) * 1e-9


def run(quick: bool = False) -> list[Result]:
    import armposture
    from armposture.criteria import criterion_one, mouth_target
    from armposture.criteria.criterion_two import CandidateDynamics, LockedWristDynamics
    from armposture.kinematics import Fan

    new = _measure(None, quick)
    numpy_only = _measure(None, quick, {"ARMPOSTURE_NATIVE": "0"})
    old = _measure(BASELINE_SRC, quick) if (BASELINE_SRC / "armposture").is_dir() else {}
    base = "previous implementation (same run)"
    nan = float("nan")
    rows = [
        Result("streaming Criterion I, per update", new["stream_one"], 1, base,
               old.get("stream_one", nan), 10e-6),
        Result("streaming Criterion II (Butterworth), per update", new["stream_two"], 1, base,
               old.get("stream_two", nan), 200e-6),
        Result("streaming Criterion II, NumPy path only", numpy_only["stream_two"], 1, base,
               old.get("stream_two", nan), 200e-6),
        Result("streaming combined, per update", new["stream_combined"], 1, base,
               old.get("stream_combined", nan), 200e-6),
        Result("batched Criterion II, per time step", new["batch_two"], 1, base,
               old.get("batch_two", nan), 100e-6),
        Result("batched Criterion II, NumPy path only", numpy_only["batch_two"], 1, base,
               old.get("batch_two", nan), 100e-6),
    ]
    # the vectorised dynamics against a loop of pinocchio.rnea over the same candidates
    arm = armposture.load_exo_ul7("right")
    w = np.array([0.1, 0.35, -0.2])
    q0 = arm.inverse(w, -0.5)
    phi = -math.pi + np.arange(120) * (2 * math.pi / 120)
    q = Fan(arm, w, q0, -0.5).angles(phi)[0][:, :4]
    rng = np.random.default_rng(0)
    qd, qdd = rng.standard_normal(q.shape), 30 * rng.standard_normal(q.shape)
    dyn, pin_dyn = CandidateDynamics(arm), LockedWristDynamics(arm)
    ctx = dyn.constants(w, float(phi[0]), q[0])
    n = 20 if quick else 100
    t_vec = best_time(lambda: dyn.torques(ctx, phi, q, qd, qdd), repeat=5, number=n) / 120
    t_pin = best_time(lambda: pin_dyn.torques(q, qd, qdd), repeat=5, number=max(n // 5, 2)) / 120
    rows.append(Result("Newton-Euler vectorised over 120 candidates (per candidate)", t_vec,
                       120, "pinocchio.rnea loop (LockedWristDynamics)", t_pin))
    # the exported C function next to the Python call of the same estimator
    target = arm.shoulder + mouth_target(1.75)

    def python_call():
        phi1 = float(criterion_one(arm.shoulder, w, target))
        arm.nearest_feasible(w, phi1)

    t_py = best_time(python_call, repeat=5, number=50 if quick else 200)
    c = _c_timing(quick)
    if c is not None:
        rows.append(Result("C armposture_swivel_one, angle feasible (per call)", c[0], 1,
                           "Python criterion_one + Arm.nearest_feasible", t_py, 1e-6))
        rows.append(Result("C armposture_swivel_one, moved to nearest (per call)", c[1], 1,
                           "Python criterion_one + Arm.nearest_feasible", t_py, 1e-6))
    return rows


if __name__ == "__main__":
    for r in run(quick="--quick" in sys.argv):
        print(r)
