"""Criterion I with the exact nearest feasible posture, as dependency-free C99 for firmware.

:func:`export_c` writes ``armposture_swivel.h`` and ``armposture_swivel.c`` for one
arm (side, body mass, height; its parameters built in as constants), exposing::

    int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);

It returns 0 (``*swivel`` is Criterion I's angle), 1 (the angle was moved to the
nearest feasible one), or a negative code: -1 the wrist is out of reach (or not
finite), -2 no swivel angle has a posture inside the joint limits, -3 the swivel
angle or Criterion I is undefined at this wrist (shoulder-wrist axis along the
swivel reference, the mouth on the shoulder-wrist line, the fully stretched arm).
On a negative code the outputs are not written.

The arithmetic is casadi code generation (``casadi.CodeGenerator``) of casadi ``SX``
expressions built by running the library's own inverse-kinematics kernels
(:mod:`armposture.kinematics.ik_kernel`: ``wrist_setup``, ``elbow_point``,
``shoulder_setup``, ``euler3_pair``, ``wrap_into``, written over a math backend) with
a casadi backend, so that the C evaluates the same formulas as :meth:`Arm.inverse`: the four
branches ``(elbow, shoulder) = (+,+), (+,-), (-,+), (-,-)`` wrapped into the limits,
the default branch (closest to the middle of the joint ranges among those inside
the limits, tolerance 1e-9 rad). Criterion I is eq 99 with ``v = n x u``, the
kernel :func:`~armposture.criteria.criterion_one.closed_form_kernel` that
:func:`~armposture.criteria.criterion_one` and :class:`SwivelStream` evaluate too
(elbow choice of ``criteria/criterion_one.toml``).

Nearest feasible angle, exact: the feasible swivel set is bounded by roots of
``A cos(phi) + B sin(phi) + C = 0`` (a shoulder joint at a limit, or a gimbal lock;
the equations of :mod:`armposture.kinematics.feasible`, Shimizu et al. 2008),
written here over the same backend. When Criterion I's angle has no posture inside
the limits, the C evaluates the inverse kinematics at every root, nearest first on
the circle, and returns the first one with a posture inside the limits: an end of a
feasible interval, so the nearest feasible angle (a feasible set that touches the
limits at one isolated point is the only difference from
:meth:`SwivelSet.nearest`, which drops such points). A root needs no posture when
no branch can be inside the limits there: a joint outside its limits at Criterion
I's angle stays outside until a root of its own equations (or a gimbal lock) is
crossed, so a branch whose outside joints have no such root between the angle and
the root (1e-3 rad of margin beyond it) is outside there too. The parts of the
postures that do not depend on the swivel angle are evaluated once per wrist, and
the roots only of the equations that have roots.

The only hand-written C is the driver (reach check, the loop over the roots, the
branch choice); it uses ``math.h`` only, no allocation, no global state.

:func:`armposture.criteria.export_c2.export_criterion_two_c` writes ``armposture_c2.h``
and ``armposture_c2.c``: one greedy Criterion II step (``armposture_c2_update``) with
its state in a caller-owned ``armposture_c2_state``, the compiled kernel and search that
:func:`~armposture.criteria.criterion_two` runs in-process.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Unpack

import numpy as np

from ..exceptions import InputError
from ..io_utils import atomic_write
from ..kinematics import ik_kernel as K
from ..model.anthropometry import DEFAULT_BODY_MASS, DEFAULT_HEIGHT, DEFAULT_SEX
from ..model.urdf import ArmBody, check_arm_body
from .config import load_criterion_one
from .criterion_one import closed_form_kernel
from .target import mouth_target

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["SwivelExpressions", "export_c", "C_FUNCTION",
           "RETURN_CODES"]

#: The prototype of the exported function.
C_FUNCTION = "int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);"
#: Return codes of the exported function.
RETURN_CODES = {0: "Criterion I's angle", 1: "moved to the nearest feasible angle",
                -1: "out of reach", -2: "no posture inside the joint limits",
                -3: "singular: swivel angle or Criterion I undefined"}
#: Limit tolerance [rad] (as :meth:`Arm.inverse`).
LIMIT_TOLERANCE = 1e-9
#: Relative tolerance of degenerate geometry (as :mod:`armposture.kinematics.swivel`).
GEOMETRY_TOLERANCE = 1e-9
#: Relative tolerance of the mouth on the shoulder-wrist line (as Criterion I).
TARGET_TOLERANCE = 1e-9
TWO_PI = 2.0 * math.pi


class CasadiBackend:
    """The math backend of the kinematics kernels over casadi ``SX`` expressions."""

    def __init__(self) -> None:
        import casadi as ca

        self.sqrt = ca.sqrt
        self.sin = ca.sin
        self.cos = ca.cos
        self.atan2 = ca.atan2
        self.ceil = ca.ceil


def arm_constants(arm: Arm) -> dict[str, Any]:
    """The arm's constants the export needs, from its read-only ``arm.geometry``."""
    g = arm.geometry
    if not g.zero_wrist_within:
        raise InputError("the wrist joints at 0 are outside their limits: the export "
                         "solves joints 1-4 with the wrist joints at 0.", argument="arm")
    return dict(chain=g.chain, lo=np.array(g.lower[:4]), hi=np.array(g.upper[:4]),
                mid=np.array(g.middle[:4]), half=np.array(g.half_range[:4]),
                reference=tuple(g.reference), reach=(g.reach_lower, g.reach_upper))


def posture_branches(xp: Any, c: dict[str, Any], w: Any, phi: Any):
    """Joints 1-4 of the four IK branches at swivel ``phi`` (the kernels of ``Arm.inverse``).

    Returns:
        ``(q, ok, cost, stretch, gamma2)``: ``q[b]`` four joint angles of branch b,
        wrapped into the limits; ``ok[b]`` inside the limits; ``cost[b]`` the
        squared normalised distance to the middle of the ranges; the stretch norms
        per elbow root and the shoulder PK2 discriminants per branch.
    """
    ch = c["chain"]
    ws = K.wrist_setup(xp, ch, c["reference"], w[0], w[1], w[2])
    elbow = K.elbow_point(xp, ch, ws, xp.cos(phi), xp.sin(phi))
    lo, hi, mid, hw = c["lo"], c["hi"], c["mid"], c["half"]
    qs, oks, costs, stretch, g2s = [], [], [], [], []
    for se in (1.0, -1.0):
        q4 = K.elbow_angle(ch, ws.half, se)
        _, _, st, rc, rt = K.shoulder_setup(xp, ch, q4, w[0], w[1], w[2], elbow)
        stretch.append(st)
        for t1, t2, t3, g2, _ in K.euler3_pair(xp, ch.shoulder_euler, rc, rt):
            q = [K.wrap_into(xp, v, float(lo[j]), float(hi[j]))
                 for j, v in enumerate((t1, t2, t3, q4))]
            ok = 1.0
            cost = 0.0
            for j in range(4):
                ok = ok * (q[j] >= lo[j] - LIMIT_TOLERANCE) * (q[j] <= hi[j] + LIMIT_TOLERANCE)
                z = (q[j] - mid[j]) / hw[j]
                cost = cost + z * z
            qs.append(q)
            oks.append(ok)
            costs.append(cost)
            g2s.append(g2)
    return qs, oks, costs, stretch, g2s


def criterion_one_angle(xp: Any, c: dict[str, Any], mouth: np.ndarray, w: Any, elbow: str):
    """Criterion I's angle (eq 99 with ``v = n x u``) and the frame's diagnostics.

    Returns:
        ``(phi, d, u_norm, perp)``: the angle, ``||W - S||``, the norm of the
        projected reference and the distance of the mouth from the shoulder-wrist
        line (scaled as in :func:`~armposture.criteria.criterion_one`).
    """
    f = K.wrist_setup(xp, c["chain"], c["reference"], w[0], w[1], w[2]).frame
    sign = 1.0 if elbow == "away_from_target" else -1.0
    cf = closed_form_kernel(xp, f, w[0], w[1], w[2], mouth[0], mouth[1], mouth[2], sign)
    return cf.phi, f.d, f.u_norm, xp.sqrt(cf.fu * cf.fu + cf.fv * cf.fv)


def boundary_equations(xp: Any, c: dict[str, Any], w: Any) -> list[list[Any]]:
    """The equations ``A cos(phi) + B sin(phi) + C = 0`` bounding the feasible swivel set.

    One ``[A, B, C]`` per shoulder joint at each finite limit and per gimbal lock
    ``a . R c = +-1``, for the elbow root + then the elbow root - (the same number
    each; :mod:`armposture.kinematics.feasible`).
    """
    ch = c["chain"]
    ws = K.wrist_setup(xp, ch, c["reference"], w[0], w[1], w[2])
    f = ws.frame
    n = (f.nx, f.ny, f.nz)
    elbow0 = K.elbow_point(xp, ch, ws, 1.0, 0.0)
    a, b, cc = ch.axes[0], ch.axes[1], ch.axes[2]
    axb, cxb, bxc = K.cross(a, b), K.cross(cc, b), K.cross(b, cc)
    eqs = []
    for se in (1.0, -1.0):
        q4 = K.elbow_angle(ch, ws.half, se)
        e, fr, _, y, _ = K.shoulder_setup(xp, ch, q4, w[0], w[1], w[2], elbow0)  # y = R(0) c
        ny = K.dot(n, y)
        kc = K.cross(n, y)
        # R(phi) c = A cos + B sin + C, per component
        ell_c = ([y[i] - n[i] * ny for i in range(3)], list(kc), [n[i] * ny for i in range(3)])
        na = K.dot(n, a)
        ka = K.cross(n, a)
        # R(phi)^T a = R0^T Rot(n, -phi) a
        rows_a = ([a[i] - n[i] * na for i in range(3)], [-v for v in ka],
                  [n[i] * na for i in range(3)])
        ell_a = [K.apply_rt(e, fr, tuple(r)) for r in rows_a]

        def coef(ell, v):
            return [K.dot(tuple(r), v) for r in ell]

        rc_a, rc_b, rc_axb = coef(ell_c, a), coef(ell_c, b), coef(ell_c, axb)
        ra_b, ra_cxb = coef(ell_a, b), coef(ell_a, cxb)
        for j in range(3):
            lo, hi = float(c["lo"][j]), float(c["hi"][j])
            if hi - lo >= TWO_PI:
                continue
            for lam in (lo, hi):
                cl, sl = math.cos(lam), math.sin(lam)
                if j == 0:
                    eqs.append([-rc_b[i] * cl - rc_axb[i] * sl for i in range(3)])
                elif j == 1:
                    k = (K.dot(a, cc) * cl + K.dot(a, bxc) * sl
                         + K.dot(a, b) * K.dot(b, cc) * (1 - cl))
                    eqs.append([rc_a[0], rc_a[1], rc_a[2] - k])
                else:
                    eqs.append([-ra_b[i] * cl + ra_cxb[i] * sl for i in range(3)])
        eqs.append([rc_a[0], rc_a[1], rc_a[2] - 1.0])
        eqs.append([rc_a[0], rc_a[1], rc_a[2] + 1.0])
    return eqs


def boundary_labels(c: dict[str, Any]) -> list[int]:
    """The joints whose limit each equation of :func:`boundary_equations` puts at a root.

    A bit mask per equation (both elbow roots, in that order): ``1 << j`` for
    shoulder joint ``j`` (0-based) at a limit, ``0b111`` for a gimbal lock (the
    shoulder's branches may trade places there).
    """
    labels = []
    for _ in (1.0, -1.0):
        for j in range(3):
            if float(c["hi"][j]) - float(c["lo"][j]) >= TWO_PI:
                continue
            labels += [1 << j, 1 << j]  # at lo, at hi
        labels += [0b111, 0b111]
    return labels


class SwivelExpressions:
    """The casadi functions of the export, for one arm and mouth target.

    Attributes:
        phi: ``wrist (3) -> [phi, d, u_norm, perp, q4 (elbow root +), q4 (elbow root -)]``.
        branches_elbow: per elbow root (+, -), ``(wrist (3), phi) -> [q (8), ok (2),
            cost (2), stretch (1), gamma2 (2)]``: the joints 1-4 of that elbow root's
            two IK branches (:func:`posture_branches`), their within-limit flags and
            costs, the stretch norm and the shoulder discriminants.
        setup_elbow: per elbow root, ``wrist (3) -> fixed``: the part of
            ``branches_elbow`` that does not depend on the swivel angle (the wrist's
            frame, the elbow angle, its sine and cosine; casadi's
            ``extract_parametric``), evaluated once per wrist by the C.
        posture_elbow: per elbow root, ``(wrist (3), phi, fixed) -> `` the outputs of
            ``branches_elbow`` (the same operations on the same values; the C
            evaluates these at Criterion I's angle and at the boundary roots).
        equations_elbow: per elbow root, ``wrist (3) -> [A, B, C] x R/4`` of
            :func:`boundary_equations`; the C computes their two roots
            ``atan2(B, A) +- acos(-C / rho)`` (``rho = sqrt(A^2 + B^2)``), only for
            the equations that have roots.
        n_roots: the number ``R`` of candidate ends of the feasible swivel set (two
            per equation, both elbow roots).
        constants: the arm's constants (:func:`arm_constants`) and the mouth.

    Args:
        arm: an :class:`armposture.Arm` (EXO-UL7 or any arm with orthogonal
            consecutive shoulder axes).
        mouth: the virtual target in the base frame, shape ``(3,)`` [m].
        elbow: Criterion I's elbow choice, ``"away_from_target"`` or ``"toward_target"``.
    """

    def __init__(self, arm: Arm, mouth: Any, elbow: str = "away_from_target") -> None:
        import casadi as ca

        if elbow not in ("away_from_target", "toward_target"):
            raise InputError("the C export supports elbow 'away_from_target' or "
                             f"'toward_target', got {elbow!r}.")
        xp = CasadiBackend()
        c = arm_constants(arm)
        m = np.asarray(mouth, float).reshape(3)
        self.constants = dict(c, mouth=m, elbow=elbow)
        wv = ca.SX.sym("wrist", 3)
        w = (wv[0], wv[1], wv[2])
        p = ca.SX.sym("phi")
        phi, d, un, perp = criterion_one_angle(xp, c, m, w, elbow)
        # the elbow angle of each elbow root, wrapped into its limits as in
        # posture_branches (it does not depend on the swivel angle)
        ch = c["chain"]
        half_angle = K.wrist_setup(xp, ch, c["reference"], w[0], w[1], w[2]).half
        q4s = [K.wrap_into(xp, K.elbow_angle(ch, half_angle, se), float(c["lo"][3]),
                           float(c["hi"][3])) for se in (1.0, -1.0)]
        self.phi = ca.Function("armposture_internal_phi", [wv],
                               [ca.vertcat(phi, d, un, perp, *q4s)])
        qs, oks, costs, stretch, g2s = posture_branches(xp, c, w, p)
        # per elbow root (the driver evaluates only the elbow roots inside their limits
        # at the candidate ends)
        self.branches_elbow = tuple(
            ca.Function(f"armposture_internal_branches_{name}", [wv, p], [ca.vertcat(
                *[v for q in qs[2 * e:2 * e + 2] for v in q], *oks[2 * e:2 * e + 2],
                *costs[2 * e:2 * e + 2], stretch[e], *g2s[2 * e:2 * e + 2])])
            for e, name in enumerate(("plus", "minus")))
        setups, postures = [], []
        for f, name in zip(self.branches_elbow, ("plus", "minus"), strict=True):
            body, fixed_sym, fixed_expr = ca.extract_parametric(f(wv, p), wv)
            fixed = ca.vertcat(*fixed_sym)
            setups.append(ca.Function(f"armposture_internal_setup_{name}", [wv],
                                      [ca.vertcat(*fixed_expr)]))
            postures.append(ca.Function(f"armposture_internal_posture_{name}",
                                        [wv, p, fixed], [body]))
        self.setup_elbow, self.posture_elbow = tuple(setups), tuple(postures)
        eqs = boundary_equations(xp, c, w)
        self.n_roots = 2 * len(eqs)
        self.equations_elbow = tuple(
            ca.Function(f"armposture_internal_equations_{name}", [wv], [ca.vertcat(
                *[v for eq in eqs[e * len(eqs) // 2:(e + 1) * len(eqs) // 2] for v in eq])])
            for e, name in enumerate(("plus", "minus")))


def c_array(values: Any) -> str:
    return ", ".join(repr(float(v)) for v in np.asarray(values, float).reshape(-1))


_DRIVER = r"""
/* ---- hand-written driver (armposture.criteria.export_c) ---- */
#define AP_NR {n_roots}
#define AP_NE {n_equations}
#define AP_NF {n_fixed}
/* roots nearer to the angle than this beyond a candidate root count as crossed
   before it (a joint can enter its limits, within their tolerance, slightly before
   its own root) [rad] */
#define AP_CROSS_MARGIN 1e-3
/* 0: a posture at every root (the same answers, slower; for testing) */
#ifndef AP_PRUNE
#define AP_PRUNE 1
#endif
/* the shoulder joints whose limit each root (two per equation) lies on: 1 << j, or
   all three for a gimbal lock */
static const unsigned char ap_label[AP_NR] = {{{labels}}};
static const double ap_q_lo[4] = {{{q_lo}}};
static const double ap_q_hi[4] = {{{q_hi}}};
static const double ap_reach_lo = {reach_lo};
static const double ap_reach_hi = {reach_hi};
static const double ap_shoulder[3] = {{{shoulder}}};
static const double ap_scale_floor = 1e-3;
static const double ap_q4_lo = {q4_lo};
static const double ap_q4_hi = {q4_hi};

/* x - 2 pi k, the k nearest x / (2 pi) (as remainder(x, 2 pi)), for |x| <= 4 pi: the roots
   are atan2 +- acos, in (-2 pi, 2 pi], and their differences with an angle in [-pi, pi];
   each subtraction of 2 pi is exact (Sterbenz: pi <= |x| <= 4 pi) */
static double ap_wrap(double x) {{
    const double two_pi = 2.0 * M_PI_AP;
    if (x > M_PI_AP) {{
        x -= two_pi;
        if (x > M_PI_AP) x -= two_pi;
    }} else if (x < -M_PI_AP) {{
        x += two_pi;
        if (x < -M_PI_AP) x += two_pi;
    }}
    return x;
}}

static int ap_call(int (*f)(const casadi_real**, casadi_real**, casadi_int*, casadi_real*, int),
                   const double *in0, const double *in1, const double *in2, double *out) {{
    const casadi_real *arg[AP_SZ_ARG];
    casadi_real *res[AP_SZ_RES];
    casadi_int iw[AP_SZ_IW + 1];
    casadi_real w[AP_SZ_W + 1];
    arg[0] = in0;
    arg[1] = in1;
    arg[2] = in2;
    res[0] = out;
    return f(arg, res, iw, w, 0);
}}

/* the default branch at phi (the closest to the middle of the joint ranges among those
   inside the limits) over the elbow roots with elbow_ok set (the others are outside
   their limits whatever the swivel angle), from their swivel-independent parts fixed:
   1 and its joints, 0 if no branch is inside the limits, -3 if the arm is stretched
   (rotation about the arm undetermined) */
static int ap_posture_elbows(const double wrist[3], double phi, double q[4],
                             const int elbow_ok[2], const double fixed[2][AP_NF],
                             int outside[2][2]) {{
    double out[15];
    int e, s, j, best = -1;
    double best_cost = HUGE_VAL, best_q[4];
    for (e = 0; e < 2; ++e) {{
        if (!elbow_ok[e]) continue;
        ap_call(e == 0 ? casadi_f1 : casadi_f2, wrist, &phi, fixed[e], out);
        if (!(out[12] > 1e-7)) return -3;
        for (s = 0; s < 2; ++s) {{
            if (!(out[13 + s] >= -1e-9)) return -3;
            if (outside) {{ /* the joints of the branch outside their limits */
                int mask = 0;
                for (j = 0; j < 4; ++j) {{
                    const double v = out[4 * s + j];
                    if (!(v >= ap_q_lo[j] && v <= ap_q_hi[j])) mask |= 1 << j;
                }}
                /* -1: no pruning when this disagrees with the kernel's own flag */
                outside[e][s] = (mask == 0) == (out[8 + s] > 0.5) ? mask : -1;
            }}
            if (out[8 + s] > 0.5 && out[10 + s] < best_cost) {{
                best = 2 * e + s;
                best_cost = out[10 + s];
                for (j = 0; j < 4; ++j) best_q[j] = out[4 * s + j];
            }}
        }}
    }}
    if (best < 0) return 0;
    for (j = 0; j < 4; ++j) q[j] = best_q[j];
    return 1;
}}

/* the two roots of each equation A cos + B sin + C = 0 (eq = A, B, C per equation) that
   has roots: atan2(B, A) +- acos(-C / rho), rho = |(A, B)|;
   valid 1 where they exist (the roots of the others are not computed) */
static void ap_roots(const double *eq, double *roots, double *valid) {{
    int i;
    for (i = 0; i < AP_NE; ++i) {{
        const double A = eq[3 * i], B = eq[3 * i + 1], C = eq[3 * i + 2];
        const double rho = sqrt(A * A + B * B);
        double x, r, base, half;
        if (!(rho > 1e-15 && C * C <= rho * rho)) {{
            valid[2 * i] = valid[2 * i + 1] = 0.0;
            continue;
        }}
        base = atan2(B, A);
        x = -C / rho;
        r = x * (x * x <= 1.0) + 1.0 * (x > 1.0) - 1.0 * (x < -1.0);
        half = atan2(sqrt(1.0 - r * r), r);
        roots[2 * i] = base + half;
        roots[2 * i + 1] = base - half;
        valid[2 * i] = valid[2 * i + 1] = 1.0;
    }}
}}

/* Criterion I swivel angle [rad] and joint angles q1..q4 [rad] for a wrist position [m] in the
   base frame. Returns 0, 1 when the angle was moved to the nearest feasible one, or a negative
   code: -1 out of reach, -2 no posture inside the joint limits. */
int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]) {{
    double c1[6], roots[2 * AP_NR], dist[AP_NR], offset[AP_NR], qq[4], fixed[2][AP_NF];
    double dx, dy, dz, scale, phi;
    int i, j, k, r, nv, index[AP_NR], elbow_ok[2], outside[2][2] = {{{{-1, -1}}, {{-1, -1}}}};
    if (!(isfinite(wrist[0]) && isfinite(wrist[1]) && isfinite(wrist[2]))) return -1;
    dx = wrist[0] - ap_shoulder[0];
    dy = wrist[1] - ap_shoulder[1];
    dz = wrist[2] - ap_shoulder[2];
    ap_call(casadi_f0, wrist, 0, 0, c1);
    if (!(c1[1] >= ap_reach_lo && c1[1] <= ap_reach_hi)) return -1;
    if (!(c1[2] > {geometry_tolerance})) return -3;
    scale = fmax(fmax(fabs(dx), fabs(dy)), fabs(dz));
    if (scale < ap_scale_floor) scale = ap_scale_floor;
    if (!(c1[3] > {target_tolerance} * scale)) return -3;
    phi = c1[0];
    /* an elbow root outside its limits bounds no feasible interval: skip it */
    elbow_ok[0] = c1[4] >= ap_q4_lo && c1[4] <= ap_q4_hi;
    elbow_ok[1] = c1[5] >= ap_q4_lo && c1[5] <= ap_q4_hi;
    if (!elbow_ok[0] && !elbow_ok[1]) return -2;
    for (k = 0; k < 2; ++k) {{
        if (elbow_ok[k]) ap_call(k == 0 ? casadi_f5 : casadi_f6, wrist, 0, 0, fixed[k]);
    }}
    r = ap_posture_elbows(wrist, phi, qq, elbow_ok, (const double (*)[AP_NF])fixed, outside);
    if (r < 0) return r;
    if (r == 1) {{
        *swivel = phi;
        for (j = 0; j < 4; ++j) q[j] = qq[j];
        return 0;
    }}
    for (k = 0; k < 2; ++k) {{ /* roots[0 .. AP_NR): angles, then [AP_NR .. 2 AP_NR): valid */
        const int h = AP_NR / 2;
        if (elbow_ok[k]) {{
            double eq[3 * AP_NE];
            ap_call(k == 0 ? casadi_f3 : casadi_f4, wrist, 0, 0, eq);
            ap_roots(eq, roots + k * h, roots + AP_NR + k * h);
        }} else {{
            for (i = 0; i < h; ++i) roots[AP_NR + k * h + i] = 0.0;
        }}
    }}
    nv = 0; /* the valid roots, in their order (the first of equally near ones wins) */
    for (i = 0; i < AP_NR; ++i) {{
        if (roots[AP_NR + i] > 0.5) {{
            roots[i] = ap_wrap(roots[i]);
            offset[nv] = ap_wrap(roots[i] - phi);
            dist[nv] = fabs(offset[nv]);
            index[nv++] = i;
        }}
    }}
    for (k = 0; k < nv; ++k) {{ /* nearest valid root first */
        int m = -1, crossed[2] = {{0, 0}}, e, s, possible = 0;
        double dm = HUGE_VAL;
        for (i = 0; i < nv; ++i) {{
            if (dist[i] < dm) {{ dm = dist[i]; m = i; }}
        }}
        if (m < 0) break;
        dist[m] = HUGE_VAL;
        /* Between the angle and the root, a joint changes sides of its limits only at
           a root of its own equations (or at a gimbal lock, where the branches may
           trade places): a branch whose joints outside the limits at the angle have
           no root on the way stays outside, and the root needs no posture. */
        for (i = 0; i < nv; ++i) {{
            const double a = fabs(offset[i]);
            if (a <= AP_CROSS_MARGIN
                || ((offset[i] >= 0.0) == (offset[m] >= 0.0) && a <= dm + AP_CROSS_MARGIN))
                crossed[index[i] / (AP_NR / 2)] |= ap_label[index[i]];
        }}
        for (e = 0; e < 2; ++e) {{
            for (s = 0; s < 2 && elbow_ok[e]; ++s) {{
                if (outside[e][s] < 0 || (outside[e][s] & ~crossed[e]) == 0) possible = 1;
            }}
        }}
        if (!possible && AP_PRUNE) continue;
        r = ap_posture_elbows(wrist, roots[index[m]], qq, elbow_ok,
                              (const double (*)[AP_NF])fixed, 0);
        if (r < 0) return r;
        if (r == 1) {{
            *swivel = roots[index[m]];
            for (j = 0; j < 4; ++j) q[j] = qq[j];
            return 1;
        }}
    }}
    return -2;
}}
"""

_HEADER = """/* Generated by armposture {version} (armposture export-c): {description}.
   C99, math.h only, no allocation, no global state. */
#ifndef ARMPOSTURE_SWIVEL_H
#define ARMPOSTURE_SWIVEL_H
#ifdef __cplusplus
extern "C" {{
#endif

/* Criterion I swivel angle [rad] and joint angles q1..q4 [rad] for a wrist position [m] in the
   base frame. Returns 0, 1 when the angle was moved to the nearest feasible one, or a negative
   code: -1 out of reach, -2 no posture inside the joint limits. (-3: the swivel angle or
   Criterion I is undefined at this wrist: shoulder-wrist axis along the reference, the mouth
   on the shoulder-wrist line, or the fully stretched arm.) On a negative code the outputs
   are not written. */
{prototype}

#ifdef __cplusplus
}}
#endif
#endif
"""


def generate_sources(expressions: SwivelExpressions, description: str) -> tuple[str, str]:
    """The header and the source text of the export.

    Returns:
        ``(header, source)``.
    """
    import casadi as ca

    from .. import __version__

    cg = ca.CodeGenerator("armposture_swivel_gen.c", {"with_header": False, "casadi_int": "int"})
    # casadi_f0 .. casadi_f6: the angle, the postures (+, -), the boundary equations
    # (+, -), the swivel-independent set-ups (+, -)
    fns = (expressions.phi, *expressions.posture_elbow, *expressions.equations_elbow,
           *expressions.setup_elbow)
    for f in fns:
        cg.add(f)
    generated = cg.dump()
    sizes = {
        "AP_SZ_ARG": max(int(f.sz_arg()) for f in fns),
        "AP_SZ_RES": max(int(f.sz_res()) for f in fns),
        "AP_SZ_IW": max(int(f.sz_iw()) for f in fns),
        "AP_SZ_W": max(int(f.sz_w()) for f in fns),
    }
    c = expressions.constants
    defines = "".join(f"#define {k} {v}\n" for k, v in sizes.items())
    source = (
        f"/* Generated by armposture {__version__} (armposture export-c): {description}.\n"
        "   The arithmetic below is casadi code generation of the library's kinematics\n"
        "   kernels; the driver at the end is written by hand. C99, math.h only. */\n"
        "#ifndef _POSIX_C_SOURCE\n#define _POSIX_C_SOURCE 200112L\n#endif\n"
        "#include <math.h>\n#include \"armposture_swivel.h\"\n"
        "#define M_PI_AP 3.14159265358979323846\n"
        + defines
        + strip_exported_api(generated)
        + _DRIVER.format(
            n_roots=expressions.n_roots, n_equations=expressions.n_roots // 4,
            labels=", ".join(str(v) for v in boundary_labels(c) for _ in range(2)),
            q_lo=c_array(np.asarray(c["lo"], float) - LIMIT_TOLERANCE),
            q_hi=c_array(np.asarray(c["hi"], float) + LIMIT_TOLERANCE),
            n_fixed=max(int(f.numel_out(0)) for f in expressions.setup_elbow),
            reach_lo=repr(float(c["reach"][0])),
            reach_hi=repr(float(c["reach"][1])), shoulder=c_array(c["chain"].shoulder),
            geometry_tolerance=repr(GEOMETRY_TOLERANCE), target_tolerance=repr(TARGET_TOLERANCE),
            q4_lo=repr(float(c["lo"][3]) - LIMIT_TOLERANCE),
            q4_hi=repr(float(c["hi"][3]) + LIMIT_TOLERANCE))
    )
    header = _HEADER.format(version=__version__, description=description, prototype=C_FUNCTION)
    return header, source


def strip_exported_api(code: str) -> str:
    """Drop casadi's exported API (wrappers, sizes, names).

    The driver of :func:`export_c` calls the static functions ``casadi_f0`` (angle,
    diagnostics and the two elbow angles), ``casadi_f1``/``casadi_f2`` (the two
    branches of elbow root + / -), ``casadi_f3``/``casadi_f4`` (the boundary equations
    of elbow root + / -) and ``casadi_f5``/``casadi_f6`` (the swivel-independent
    set-up of elbow root + / -).
    """
    out, skip, depth = [], False, 0
    for line in code.splitlines():
        stripped = line.strip()
        if not skip and stripped.startswith("CASADI_SYMBOL_EXPORT"):
            skip, depth = True, 0
        if skip:
            depth += line.count("{") - line.count("}")
            if depth <= 0 and ("}" in line or stripped.endswith(";")):
                skip = False
            continue
        out.append(line)
    return "\n".join(out) + "\n"


def export_arm_sources(
    directory: str | os.PathLike[str],
    names: tuple[str, str],
    sources: Callable[[Arm, str], tuple[str, str]],
    side: str,
    body: ArmBody,
    exporter: str,
) -> tuple[Path, Path]:
    """Write a header and a C source generated for the EXO-UL7 of a subject.

    The part the C exporters share (:func:`export_c` and
    :func:`armposture.criteria.export_c2.export_criterion_two_c`): the folder is
    checked, the arm is loaded and described, ``sources`` builds the two texts, each
    file is written atomically (:func:`armposture.io_utils.atomic_write`).

    Args:
        directory: output folder (created if absent).
        names: the file names of the header and the source (``"x.h"``, ``"x.c"``).
        sources: ``sources(arm, subject) -> (header, source)``; ``subject`` reads
            ``"EXO-UL7 right arm, body mass 75 kg, height 1.75 m"``.
        side: ``"right"`` or ``"left"``.
        body: the subject's keywords of :func:`armposture.load_exo_ul7`
            (:class:`~armposture.model.urdf.ArmBody`), checked here.
        exporter: the public function's name, for the message of a bad keyword.

    Returns:
        The paths of the header and the source.

    Raises:
        InputError: a bad directory (None, not a path), side or body keyword.
    """
    from .._validation import as_path
    from ..kinematics import load_exo_ul7

    out = as_path(directory, "directory")
    check_arm_body(body, exporter)
    arm = load_exo_ul7(side, **body)
    subject = (f"EXO-UL7 {side} arm, body mass {body.get('body_mass', DEFAULT_BODY_MASS):g} kg, "
               f"height {body.get('height', DEFAULT_HEIGHT):g} m")
    if body.get("sex", DEFAULT_SEX) != DEFAULT_SEX:
        subject += f", {body.get('sex')}"
    texts = sources(arm, subject)
    out.mkdir(parents=True, exist_ok=True)
    paths = out / names[0], out / names[1]
    for path, text in zip(paths, texts, strict=True):
        with atomic_write(path, "w") as handle:
            handle.write(text)
    return paths


def export_c(
    directory: str | os.PathLike[str],
    *,
    side: str = "right",
    **body: Unpack[ArmBody],
) -> tuple[Path, Path]:
    """Write ``armposture_swivel.h`` and ``armposture_swivel.c`` for the EXO-UL7 of a subject.

    Args:
        directory: output folder (created if absent).
        side: ``"right"`` or ``"left"``.
        **body: the subject, as in :func:`armposture.load_exo_ul7`
            (:class:`~armposture.model.urdf.ArmBody`): ``body_mass`` [kg] (the
            model's inertias; the exported Criterion I does not depend on it, it is
            recorded in the header), ``height`` [m] (segment lengths and the mouth
            target), ``upper_arm_length`` and ``forearm_length`` [m] (measured
            segment lengths instead of those scaled from the height), ``sex``; the
            default subject is 75 kg, 1.75 m, male.

    Returns:
        The paths of the header and the source.

    Raises:
        InputError: a bad directory (None, not a path), side or body keyword.
    """
    height = body.get("height", DEFAULT_HEIGHT)

    def sources(arm: Arm, subject: str) -> tuple[str, str]:
        cfg = load_criterion_one()
        mouth = np.asarray(arm.shoulder, float) + mouth_target(height, side)
        expr = SwivelExpressions(arm, mouth, cfg.elbow_choice)
        description = (f"{subject}, L1 = {arm.upper_arm_length:.6f} m, "
                       f"L2 = {arm.forearm_length:.6f} m, mouth "
                       f"{np.round(mouth, 6).tolist()} m, elbow {cfg.elbow_choice}")
        return generate_sources(expr, description)

    return export_arm_sources(directory, ("armposture_swivel.h", "armposture_swivel.c"),
                              sources, side, body, "export_c")
