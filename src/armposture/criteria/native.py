"""Criterion II's candidate evaluation compiled to native code (optional accelerator).

The greedy step of Criterion II evaluates about 130 candidate swivel angles per time
step: inverse kinematics on one branch, joint rates by backward differences, the
torques (recursive Newton-Euler), and the work of eqs 101-103. In NumPy that costs a
fixed number of array operations whatever the number of candidates, which is what
limits a step to a few hundred microseconds. Here the same per-candidate arithmetic
is written once as casadi ``SX`` expressions -- the library's IK kernels over a casadi
backend (:func:`armposture.criteria.export_c.posture_branches`), the arm's RNEA of
:class:`~armposture.criteria.symbolic_dynamics.SymbolicArm` with the wrist locked, and
eqs 101-103 -- generated as C by ``casadi.CodeGenerator``, compiled once with the
system C compiler (``cc -O2 -shared -fPIC``) into a cache folder
(``$ARMPOSTURE_CACHE``, default ``~/.cache/armposture``; the file name carries a
hash of the source) and called through :mod:`ctypes`.

It is optional: without a C compiler, or with ``ARMPOSTURE_NATIVE=0``,
:func:`candidate_evaluator` returns None and Criterion II uses NumPy
(:class:`~armposture.criteria.criterion_two.CandidateDynamics`); both give the same
numbers (tested to 1e-10).
"""

from __future__ import annotations

import ctypes
import hashlib
import math
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from ..kinematics import ik_kernel as K
from .export_c import LIMIT_TOLERANCE, CasadiBackend, arm_constants, posture_branches

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["CandidateEvaluator", "candidate_evaluator", "cache_dir", "OUTPUTS",
           "StepWorkspace", "SwivelOne", "swivel_one"]

#: Values per candidate: cost, q (4), qd (4), qdd (4), tau (4).
OUTPUTS = 17
#: Parameters: elbow sign, shoulder sign, q_ref (4), q_prev (4), qd_prev (4),
#: tau_prev (4), dt.
PARAMETERS = 19
#: Values of ``armposture_c2_state``: phi_prev, phi_before, has_before, q (4), qd (4),
#: tau (4).
STATE = 15

_LOOP = r"""
/* once: the parts of the posture that do not depend on the candidate (casadi_f3);
   per candidate: the posture (casadi_f0: ok, q, qd, qdd), then the torques and the
   work (casadi_f2) only when the posture is inside the limits (else cost inf, tau 0) */
int armposture_c2_many(int n, const double *wrist, const double *phi, const double *p,
                       double *out) {
    const casadi_real *arg[AP_SZ_ARG];
    casadi_real *res[AP_SZ_RES];
    casadi_int iw[AP_SZ_IW + 1];
    casadi_real w[AP_SZ_W + 1];
    double posture[13], dyn[5], fixed[AP_N_FIXED + 1];
    int i, j;
    arg[0] = wrist;
    arg[1] = p;
    res[0] = fixed;
    if (casadi_f3(arg, res, iw, w, 0)) return 1;
    for (i = 0; i < n; ++i) {
        double *o = out + 17 * i;
        arg[0] = wrist;
        arg[1] = phi + i;
        arg[2] = p;
        arg[3] = fixed;
        res[0] = posture;
        if (casadi_f0(arg, res, iw, w, 0)) return 1;
        for (j = 0; j < 12; ++j) o[1 + j] = posture[1 + j];
        if (posture[0] > 0.5) {
            arg[0] = posture + 1;
            arg[1] = p;
            res[0] = dyn;
            if (casadi_f2(arg, res, iw, w, 0)) return 1;
            o[0] = dyn[0];
            for (j = 0; j < 4; ++j) o[13 + j] = dyn[1 + j];
        } else {
            o[0] = HUGE_VAL;
            for (j = 0; j < 4; ++j) o[13 + j] = 0.0;
        }
    }
    return 0;
}

/* Python's float x % y for y > 0 (fmod, then into [0, y); +0 for a zero remainder) */
static double ap_pymod(double x, double y) {
    double m = fmod(x, y);
    if (m != 0.0) {
        if (m < 0.0) m += y;
    } else {
        m = 0.0;
    }
    return m;
}

/* The step's parameters (PARAMETERS) from in = wrist (3), q_prev (4), qd_prev (4),
   tau_prev (4), phi_prev, dt: the branch of the four at phi_prev (casadi_f1) of
   smallest squared wrapped distance to q_prev, first on ties, and its joints unwrapped
   to within pi of q_prev. 1 (p unchanged) when a branch is not finite. */
int armposture_c2_prepare(const double *in, double *p) {
    const casadi_real *arg[AP_SZ_ARG];
    casadi_real *res[AP_SZ_RES];
    casadi_int iw[AP_SZ_IW + 1];
    casadi_real w[AP_SZ_W + 1];
    const double pi = 3.141592653589793, two_pi = 2.0 * 3.141592653589793;
    const double *q_prev = in + 3;
    double b[20], dist, d, best_d = HUGE_VAL;
    int k, j, best = 0;
    arg[0] = in;
    arg[1] = in + 15;
    res[0] = b;
    if (casadi_f1(arg, res, iw, w, 0)) return 1;
    for (k = 0; k < 16; ++k) {
        if (!isfinite(b[k])) return 1;
    }
    for (k = 0; k < 4; ++k) {
        dist = 0.0;
        for (j = 0; j < 4; ++j) {
            d = ap_pymod(b[4 * k + j] - q_prev[j] + pi, two_pi) - pi;
            dist = j == 0 ? d * d : dist + d * d;
        }
        if (dist < best_d) {
            best = k;
            best_d = dist;
        }
    }
    p[0] = 1.0 - 2.0 * (best / 2);
    p[1] = 1.0 - 2.0 * (best % 2);
    for (j = 0; j < 4; ++j) {
        p[2 + j] = q_prev[j] + (ap_pymod(b[4 * best + j] - q_prev[j] + pi, two_pi) - pi);
        p[6 + j] = q_prev[j];
        p[10 + j] = in[7 + j];
        p[14 + j] = in[11 + j];
    }
    p[18] = in[16];
    return 0;
}

/* The state of a Criterion II stream between two steps, owned by the caller: the
   swivel angle at the previous sample and the one before it (has_before 0 at the
   first step), the previous joints q1..q4 [rad], their rates [rad/s] and torques
   [N m] (by joint, 0 for the joints outside the cost). */
#ifndef ARMPOSTURE_C2_STATE_DEFINED
#define ARMPOSTURE_C2_STATE_DEFINED
typedef struct {
    double phi_prev, phi_before, has_before;
    double q[4], qd[4], tau[4];
} armposture_c2_state;
#endif

/* numpy.argmin over n values at the given stride: the first minimum, or the first NaN */
static int ap_argmin(const double *c, int n, int stride) {
    int i, b = 0;
    double v = c[0];
    if (isnan(v)) return 0;
    for (i = 1; i < n; ++i) {
        const double x = c[i * stride];
        if (isnan(x)) return i;
        if (x < v) {
            v = x;
            b = i;
        }
    }
    return b;
}

/* A refinement of the search: the n candidates centre + offsets[i] into phi and rows
   (OUTPUTS values each); when the least of their costs (the first minimum) is below
   (*row)[0], *best_phi and *row become that candidate's. Returns the index of the least
   cost, or -1 when the evaluation failed. */
static int ap_refine(const double *in, const double *p, double centre, const double *offsets,
                     int n, double *phi, double *rows, double *best_phi, const double **row) {
    int i, k;
    for (i = 0; i < n; ++i) phi[i] = centre + offsets[i];
    if (armposture_c2_many(n, in, phi, p, rows)) return -1;
    k = ap_argmin(rows, n, 17);
    if (rows[17 * k] < (*row)[0]) {
        *best_phi = phi[k];
        *row = rows + 17 * k;
    }
    return k;
}

/* One greedy step of Criterion II, the search of GreedyStepper._search: the whole-circle
   grid, the previous angle and a local grid around 2 phi_prev - phi_before; a local grid
   around the best when it is not in that one; a fine grid; one parabolic step. grids:
   the local offsets (n_local), the whole-circle grid (n_grid), the fine offsets (n_fine).
   phi and out: room for n_local + n_grid + 1 + n_local + n_fine + 1 candidates (rows of
   OUTPUTS values). result: the wrapped angle in [-pi, pi), then the chosen row (cost, q,
   qd, qdd, tau). tau_mask: 1 for the joints of the cost. Returns 0 (the state advanced
   to the new sample), 1 no candidate of the branch continuous with the previous
   posture inside the limits, 2 a branch not finite at the previous angle (a degenerate
   wrist); the state is unchanged on a nonzero return. */
int armposture_c2_step(armposture_c2_state *st, const double *wrist, double dt,
                       const double *grids, int n_local, int n_grid, int n_fine,
                       const double *tau_mask, double *phi, double *out, double *result) {
    const double pi = 3.141592653589793, two_pi = 2.0 * 3.141592653589793;
    const double *offsets = grids, *grid = grids + n_local, *fine_offsets = grid + n_grid;
    double in[17], p[19], best_phi, x;
    const double *row;
    int i, j, best, n = n_local + n_grid + 1, used;
    for (j = 0; j < 3; ++j) in[j] = wrist[j];
    for (j = 0; j < 4; ++j) {
        in[3 + j] = st->q[j];
        in[7 + j] = st->qd[j];
        in[11 + j] = st->tau[j];
    }
    in[15] = st->phi_prev;
    in[16] = dt;
    if (armposture_c2_prepare(in, p)) return 2;
    {
        const double predicted = st->has_before > 0.5 ? 2.0 * st->phi_prev - st->phi_before
                                                       : st->phi_prev;
        for (i = 0; i < n_local; ++i) phi[i] = predicted + offsets[i];
        for (i = 0; i < n_grid; ++i) phi[n_local + i] = grid[i];
        phi[n - 1] = st->phi_prev;
    }
    if (armposture_c2_many(n, in, phi, p, out)) return 2;
    best = ap_argmin(out, n, 17);
    if (!isfinite(out[17 * best])) return 1;
    best_phi = phi[best];
    row = out + 17 * best;
    used = n;
    if (best >= n_local) {
        if (ap_refine(in, p, best_phi, offsets, n_local, phi + used, out + 17 * used,
                      &best_phi, &row) < 0) return 2;
        used += n_local;
    }
    {
        double *fine = phi + used, *frows = out + 17 * used;
        const int kf = ap_refine(in, p, best_phi, fine_offsets, n_fine, fine, frows,
                                 &best_phi, &row);
        if (kf < 0) return 2;
        used += n_fine;
        /* the vertex of the parabola through the fine grid's best and its neighbours
           (_parabola_vertex, not periodic) */
        if (kf > 0 && kf < n_fine - 1) {
            const double lo = frows[17 * (kf - 1)], hi = frows[17 * (kf + 1)];
            const double mid = frows[17 * kf];
            if (isfinite(lo) && isfinite(hi)) {
                const double curvature = lo - 2.0 * mid + hi;
                if (curvature > 0.0) {
                    const double h = fine[1] - fine[0];
                    double *one = phi + used, *xrow = out + 17 * used;
                    x = fine[kf] + 0.5 * h * (lo - hi) / curvature;
                    one[0] = x;
                    if (armposture_c2_many(1, in, one, p, xrow)) return 2;
                    if (xrow[0] < row[0]) {
                        best_phi = x;
                        row = xrow;
                    }
                }
            }
        }
    }
    result[0] = ap_pymod(best_phi + pi, two_pi) - pi;
    for (j = 0; j < 17; ++j) result[1 + j] = row[j];
    st->phi_before = st->phi_prev;
    st->has_before = 1.0;
    st->phi_prev = result[0];
    for (j = 0; j < 4; ++j) {
        st->q[j] = row[1 + j];
        st->qd[j] = row[5 + j];
        st->tau[j] = tau_mask[j] > 0.5 ? row[13 + j] : 0.0;
    }
    return 0;
}
"""


def cache_dir() -> Path:
    """The folder of compiled libraries (``$ARMPOSTURE_CACHE`` or ``~/.cache/armposture``)."""
    env = os.environ.get("ARMPOSTURE_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "armposture"


def kernel_expressions(arm: Arm, joints, locked_wrist) -> tuple[Any, Any, Any, Any]:
    """The per-candidate posture, the four-branch, the dynamics and the set-up functions.

    The candidate is split in two so that the C skips the torques of postures outside
    the limits: ``posture (wrist, phi, p, fixed) -> [ok, q (4), qd (4), qdd (4)]`` and
    ``dynamics ([q, qd, qdd] (12), p) -> [cost, tau (4)]`` (the cost before the
    limit mask; the C sets inf outside the limits). ``setup (wrist, p) -> fixed`` is
    the part of the posture that does not depend on the candidate's swivel angle
    (the wrist's frame, the elbow angle and its sine and cosine, the branch choices),
    evaluated once per call of the C loop.
    """
    import casadi as ca

    from .symbolic_dynamics import SymbolicArm

    xp = CasadiBackend()
    c = arm_constants(arm)
    wv = ca.SX.sym("wrist", 3)
    w = (wv[0], wv[1], wv[2])
    phi = ca.SX.sym("phi")
    p = ca.SX.sym("p", PARAMETERS)
    qs, oks, _, _, _ = posture_branches(xp, c, w, phi)
    branches = ca.Function("branches", [wv, phi],
                           [ca.vertcat(*[v for q in qs for v in q], *oks)])
    # one branch per candidate: the elbow root and shoulder root of the parameters,
    # the same kernels as Arm.inverse (posture_branches evaluates all four)
    ch = c["chain"]
    ws = K.wrist_setup(xp, ch, c["reference"], w[0], w[1], w[2])
    elbow = K.elbow_point(xp, ch, ws, ca.cos(phi), ca.sin(phi))
    q4 = K.elbow_angle(ch, ws.half, ca.if_else(p[0] > 0, 1.0, -1.0))
    _, _, _, rc, rt = K.shoulder_setup(xp, ch, q4, w[0], w[1], w[2], elbow)
    first, second = K.euler3_pair(xp, ch.shoulder_euler, rc, rt)
    raw = [ca.if_else(p[1] > 0, first[j], second[j]) for j in range(3)] + [q4]
    lo, hi = c["lo"], c["hi"]
    q = [K.wrap_into(xp, v, float(lo[j]), float(hi[j])) for j, v in enumerate(raw)]
    ok = 1
    for j in range(4):
        ok = ok * (q[j] >= lo[j] - LIMIT_TOLERANCE) * (q[j] <= hi[j] + LIMIT_TOLERANCE)
    q_ref, q_prev, qd_prev, tau_prev, dt = p[2:6], p[6:10], p[10:14], p[14:18], p[18]
    two_pi = 2.0 * math.pi
    qv = []
    for j in range(4):
        x = q[j] - q_ref[j] + math.pi
        r = ca.fmod(x, two_pi)
        r = r + two_pi * (r < 0)
        qv.append(q_ref[j] + r - math.pi)
    qv = ca.vertcat(*qv)
    qd = (qv - q_prev) / dt
    qdd = (qd - qd_prev) / dt
    # the parts that depend on the wrist and the parameters only, computed once per
    # evaluation (casadi's extract_parametric: the same operations on the same values)
    body, fixed_sym, fixed_expr = ca.extract_parametric(ca.vertcat(ok, qv, qd, qdd),
                                                        ca.vertcat(wv, p))
    fixed = ca.vertcat(*fixed_sym)
    setup = ca.Function("candidate_setup", [wv, p], [ca.vertcat(*fixed_expr)])
    posture = ca.Function("candidate_posture", [wv, phi, p, fixed], [body])
    state = ca.SX.sym("state", 12)  # q, qd, qdd: the posture's outputs
    q_s, qd_s, qdd_s = state[0:4], state[4:8], state[8:12]
    model = arm.model
    if model.nq > 4:  # the locked wrist joints merged into link 4 (Pinocchio's reduction)
        import pinocchio as pin

        q_lock = np.concatenate([np.zeros(4), np.asarray(locked_wrist, float)[: model.nq - 4]])
        model = pin.buildReducedModel(model, list(range(5, model.njoints)), q_lock)
    tau = SymbolicArm(model).rnea(q_s, qd_s, qdd_s)
    dq = q_s - q_prev
    cost: Any = 0
    for j in joints:
        i = j - 1
        t0, t1 = tau_prev[i], tau[i]
        adq = ca.fabs(dq[i])
        den = ca.fabs(t1 - t0)
        h = ca.if_else(den > 0, ca.fabs(t0) * adq / (den + (den <= 0)), 0)
        work = ca.if_else(t0 * t1 >= 0, 0.5 * (t0 + t1) * dq[i],
                          0.5 * (adq - h) * t1 - 0.5 * h * t0)
        cost = cost + ca.fabs(work)
    dynamics = ca.Function("candidate_dynamics", [state, p], [ca.vertcat(cost, tau)])
    return posture, branches, dynamics, setup


def kernel_source(posture: Any, branches: Any, dynamics: Any, setup: Any) -> str:
    import casadi as ca

    from .export_c import strip_exported_api

    cg = ca.CodeGenerator("armposture_c2.c", {"with_header": False, "casadi_int": "int"})
    fns = (posture, branches, dynamics, setup)  # casadi_f0 .. casadi_f3
    for f in fns:
        cg.add(f)
    sizes = "".join(
        f"#define {k} {max(int(getattr(f, a)()) for f in fns)}\n"
        for k, a in (("AP_SZ_ARG", "sz_arg"), ("AP_SZ_RES", "sz_res"), ("AP_SZ_IW", "sz_iw"),
                     ("AP_SZ_W", "sz_w")))
    sizes += f"#define AP_N_FIXED {int(setup.numel_out(0))}\n"
    return "#include <math.h>\n" + sizes + strip_exported_api(cg.dump()) + _LOOP


class CandidateEvaluator:
    """The compiled candidate evaluation of one arm and Criterion II configuration.

    Args:
        library: path of the compiled shared library.
    """

    def __init__(self, library: Path) -> None:
        lib = ctypes.CDLL(str(library))
        vp = ctypes.c_void_p  # array addresses passed as integers: the cheapest ctypes call
        lib.armposture_c2_many.argtypes = [ctypes.c_int, vp, vp, vp, vp]
        lib.armposture_c2_many.restype = ctypes.c_int
        lib.armposture_c2_prepare.argtypes = [vp, vp]
        lib.armposture_c2_prepare.restype = ctypes.c_int
        lib.armposture_c2_step.argtypes = [vp, vp, ctypes.c_double, vp, ctypes.c_int,
                                           ctypes.c_int, ctypes.c_int, vp, vp, vp, vp]
        lib.armposture_c2_step.restype = ctypes.c_int
        self._lib = lib
        self.library = library

    def workspace(self, capacity: int) -> StepWorkspace:
        """Buffers of one caller for :class:`StepWorkspace` (``capacity`` candidates)."""
        return StepWorkspace(self._lib, capacity)


class StepWorkspace:
    """One caller's buffers for the compiled kernel: a whole greedy step without copies.

    :attr:`inputs` holds the step's ``wrist (3), q_prev (4), qd_prev (4), tau_prev
    (4, by joint), phi_prev, dt`` [m, rad, rad/s, N m, rad, s]; :meth:`prepare` turns
    them into the parameters of the branch continuous with ``q_prev`` (in C: the four
    branches at ``phi_prev``, the nearest by squared wrapped distance, first on ties).
    The candidates of one evaluation are written into :meth:`slot` and evaluated by
    :meth:`run` into the rows of :attr:`out` at the same place, so that the several
    evaluations of one step keep their results side by side. The addresses are taken
    once. Not for sharing between threads (the caller holds its own lock).

    Args:
        library: the loaded library of a :class:`CandidateEvaluator`.
        capacity: candidates of one step (grown on demand).
    """

    def __init__(self, library: ctypes.CDLL, capacity: int) -> None:
        self._many = library.armposture_c2_many
        self._prepare = library.armposture_c2_prepare
        self._step = library.armposture_c2_step
        self.inputs = np.zeros(17)
        self.params = np.zeros(PARAMETERS)
        #: ``armposture_c2_state``: phi_prev, phi_before, has_before (0/1), q (4),
        #: qd (4), tau (4, by joint) [rad, rad/s, N m]
        self.state = np.zeros(STATE)
        #: the wrapped angle and the chosen row of the last :meth:`step`
        self.result = np.zeros(1 + OUTPUTS)
        self._in_at = self.inputs.ctypes.data
        self._p_at = self.params.ctypes.data
        self._state_at = self.state.ctypes.data
        self._result_at = self.result.ctypes.data
        self._search: tuple | None = None
        self.phi = np.zeros(0)
        self.out = np.zeros((0, OUTPUTS))
        self._grow(capacity)

    def search(self, offsets: np.ndarray, grid: np.ndarray, fine_offsets: np.ndarray,
               tau_mask: np.ndarray) -> None:
        """Set the grids of :meth:`step` [rad] and the joints of the cost (1/0 by joint)."""
        grids = np.concatenate([offsets, grid, fine_offsets]).astype(np.float64)
        mask = np.asarray(tau_mask, np.float64).reshape(4).copy()
        self._grow(2 * offsets.size + grid.size + fine_offsets.size + 2)
        self._search = (grids, mask, grids.ctypes.data, mask.ctypes.data,
                        offsets.size, grid.size, fine_offsets.size)

    def step(self, dt: float) -> int:
        """One greedy step in C from :attr:`state` to the wrist in ``inputs[:3]`` [m].

        The search of :meth:`GreedyStepper._search` (same grids, same arithmetic), and
        the state advanced to the new sample. Returns 0 (:attr:`result` written), 1 no
        candidate of the continuous branch inside the limits, 2 a degenerate wrist (the
        state unchanged on a nonzero return).
        """
        if self._search is None:
            raise RuntimeError("StepWorkspace.search() sets the grids before step().")
        _, _, grids_at, mask_at, n_local, n_grid, n_fine = self._search
        return self._step(self._state_at, self._in_at, dt, grids_at, n_local, n_grid, n_fine,
                          mask_at, self._phi_at, self._out_at, self._result_at)

    def _grow(self, n: int) -> None:
        phi, out = np.zeros(n), np.zeros((n, OUTPUTS))
        phi[: self.phi.size] = self.phi
        out[: self.out.shape[0]] = self.out
        self.phi, self.out = phi, out
        self._phi_at = phi.ctypes.data
        self._out_at = out.ctypes.data

    def prepare(self) -> bool:
        """The parameters from :attr:`inputs`; False when a branch is not finite."""
        return self._prepare(self._in_at, self._p_at) == 0

    def slot(self, start: int, n: int) -> np.ndarray:
        """The candidates ``phi[start:start + n]`` (a view to write into), grown if needed."""
        if start + n > self.phi.size:
            self._grow(2 * (start + n))
        return self.phi[start:start + n]

    def run(self, start: int, n: int) -> np.ndarray:
        """Evaluate the candidates of :meth:`slot` ``(start, n)``: rows ``out[start:start + n]``.

        Each row is cost (inf outside the limits), q (4), qd (4), qdd (4), tau (4)
        (:data:`OUTPUTS`); a view, valid until the slot is evaluated again.
        """
        self._many(n, self._in_at, self._phi_at + 8 * start, self._p_at,
                   self._out_at + 8 * OUTPUTS * start)
        return self.out[start:start + n]


def _compile(source: str, target: Path) -> bool:
    cc = shutil.which("cc")
    if cc is None:
        return False
    target.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
        src = Path(tmp) / "armposture_c2.c"
        src.write_text(source)
        lib = Path(tmp) / target.name
        try:
            subprocess.run([cc, "-O2", "-std=c99", "-shared", "-fPIC", "-o", str(lib), str(src),
                            "-lm"], check=True, capture_output=True, timeout=300)
        except (OSError, subprocess.SubprocessError):
            return False
        os.replace(lib, target)  # atomic: a concurrent process sees the old or the new file
    return True


_LOADED: dict[str, CandidateEvaluator] = {}
_SOURCE_DIGEST: list[bytes] = []  # the digest of this code, read once per process
_COMPILER: dict[str, str | None] = {}  # PATH -> the C compiler found on it


def _compiler() -> str | None:
    """``shutil.which("cc")``, looked up once per value of ``PATH``."""
    path = os.environ.get("PATH", "")
    if path not in _COMPILER:
        _COMPILER[path] = shutil.which("cc")
    return _COMPILER[path]


def _key(arm: Arm, joints, locked_wrist, extra: tuple = ()) -> str:
    """A digest of everything the compiled kernel depends on (arm, options, this code)."""
    model = arm.model
    h = hashlib.sha256()
    for i in range(1, model.njoints):
        h.update(np.asarray(model.jointPlacements[i].homogeneous, float).tobytes())
        h.update(np.asarray(model.inertias[i].toDynamicParameters(), float).tobytes())
        h.update(model.joints[i].shortname().encode())
    g = arm.geometry
    for v in (g.lower, g.upper, g.reference, tuple(joints), tuple(locked_wrist),
              tuple(model.gravity.linear), *extra):
        h.update(np.asarray(v, float).tobytes())
    if not _SOURCE_DIGEST:
        here = Path(__file__).parent
        code = hashlib.sha256()
        for name in ("native.py", "export_c.py", "criterion_one.py", "symbolic_dynamics.py",
                     "../kinematics/_ik_kernel.py", "../kinematics/swivel.py"):
            code.update((here / name).read_bytes())
        _SOURCE_DIGEST.append(code.digest())
    h.update(_SOURCE_DIGEST[0])
    return h.hexdigest()[:20]


def candidate_evaluator(arm: Arm, joints=(1, 2, 3, 4),
                        locked_wrist=(0.0, 0.0, 0.0)) -> CandidateEvaluator | None:
    """The compiled evaluator for this arm, compiled on first use; None if unavailable.

    Unavailable: ``ARMPOSTURE_NATIVE=0``, no ``cc`` on the PATH, a failed compilation,
    or an arm the expressions do not cover (not 4 or 7 revolute joints). The library
    is cached on disk and, once loaded, in the process.
    """
    if os.environ.get("ARMPOSTURE_NATIVE", "1") == "0" or _compiler() is None:
        return None

    try:
        key = _key(arm, joints, locked_wrist)
    except (AttributeError, OSError, TypeError, ValueError):
        return None
    return _cached(_LOADED, key, f"armposture_c2_{key}.so",
                   lambda: kernel_source(*kernel_expressions(arm, tuple(joints), locked_wrist)),
                   CandidateEvaluator)


class SwivelOne:
    """The exported C function of :mod:`armposture.criteria.export_c`, loaded in-process.

    :meth:`__call__` returns ``(code, swivel, q4)`` as ``armposture_swivel_one`` does
    (0, 1 moved, -1 out of reach, -2 no posture, -3 singular).

    Args:
        library: path of the compiled shared library.
    """

    def __init__(self, library: Path) -> None:
        lib = ctypes.CDLL(str(library))
        self._w = (ctypes.c_double * 3)()
        self._phi = ctypes.c_double()
        self._q = (ctypes.c_double * 4)()
        fn = lib.armposture_swivel_one
        fn.restype = ctypes.c_int
        self._fn = fn
        self._lib = lib
        self.library = library

    def __call__(self, wrist) -> tuple[int, float, list[float]]:
        """``(code, swivel [rad], q1..q4 [rad])`` for a wrist ``(3,)`` [m]."""
        w = self._w
        w[0], w[1], w[2] = wrist[0], wrist[1], wrist[2]
        code = self._fn(w, ctypes.byref(self._phi), self._q)
        return code, self._phi.value, self._q[:]


_SWIVEL_ONE: dict[str, SwivelOne] = {}


def swivel_one(arm: Arm, mouth: Any, elbow: str) -> SwivelOne | None:
    """The compiled Criterion I estimator of this arm and mouth target, or None.

    The C of :func:`armposture.criteria.export_c.export_c` (the same expressions),
    compiled once with ``cc`` into the cache; None without a compiler, with
    ``ARMPOSTURE_NATIVE=0`` or for an arm the export does not cover.
    """
    if os.environ.get("ARMPOSTURE_NATIVE", "1") == "0" or _compiler() is None:
        return None
    from .export_c import SwivelExpressions, generate_sources

    m = np.asarray(mouth, float).reshape(3)
    try:
        key = _key(arm, (), (), (tuple(m), tuple(elbow.encode())))
    except (AttributeError, OSError, TypeError, ValueError):
        return None

    def build() -> str:
        header, source = generate_sources(SwivelExpressions(arm, m, elbow), "in-process")
        return header + source.replace('#include "armposture_swivel.h"', "")

    return _cached(_SWIVEL_ONE, key, f"armposture_swivel_{key}.so", build, SwivelOne)


_T = TypeVar("_T")


def _cached(loaded: dict[str, _T], key: str, name: str, source: Callable[[], str],
            load: Callable[[Path], _T]) -> _T | None:
    """The library ``name`` in the cache: loaded once per process, compiled if absent.

    Args:
        loaded: this process's loaded libraries by key (updated).
        key: the cache key.
        name: the file name in :func:`cache_dir`.
        source: builds the C source (only when the file is absent).
        load: opens the compiled library.

    Returns:
        ``loaded[key]``, or None when the source cannot be built (an arm the
        expressions do not cover), the compilation fails or the library cannot be
        loaded.
    """
    from ..exceptions import ArmPostureError

    if key in loaded:
        return loaded[key]
    target = cache_dir() / name
    if not target.exists():
        try:
            text = source()
        except (ArmPostureError, RuntimeError, NotImplementedError):
            return None
        if not _compile(text, target):
            return None
    try:
        got = load(target)
    except OSError:
        return None
    loaded[key] = got
    return got
