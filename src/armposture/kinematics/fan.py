"""Joint angles of one wrist position for many swivel angles, on one IK branch.

For a fixed wrist centre the elbow angle does not depend on the swivel angle and the
shoulder rotation is ``R(phi) = Rot(n, phi) R(0)`` (the whole arm turns about the
shoulder-wrist axis ``n``). So the vectors ``R c`` and ``R t`` that the shoulder's
Paden-Kahan split needs (:mod:`armposture.kinematics._ik_kernel`) are linear in
``(cos phi, sin phi, 1)`` with coefficients computed once per wrist, and the joint
angles of a whole grid of swivel angles cost one vectorised split. This is what a
search over the elbow circle (Criterion I by brute force, Criterion II at every
time step) needs: the same kernel as :meth:`armposture.Arm.inverse`, without its
per-call set-up.

The branch is the one of a reference solution (continuity along a trajectory): the
elbow root and the shoulder root closest to ``q_reference``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .._validation import as_array, as_float, as_vectors
from ..exceptions import ShapeError
from . import _ik_kernel as K
from .angles import angle_distance
from .geometry import LIMIT_TOLERANCE, ArmKinematics, check_arm
from .swivel import BATCH, GEOMETRY_TOLERANCE, SCALAR

__all__ = ["Fan"]


class Fan:
    """Postures of one wrist position along the elbow circle.

    Args:
        arm: the arm.
        wrist: wrist centre, shape ``(3,)`` [m], base frame.
        q_reference: a solution at (or near) that wrist, shape ``(nq,)`` or its first
            four joints ``(4,)`` [rad]: it picks the elbow and shoulder roots.
        swivel_reference: the swivel angle of ``q_reference`` [rad], if known
            (otherwise computed from it).

    Raises:
        UnreachableError, SingularConfigurationError: see :meth:`Arm.inverse_all`.
        InputError, ShapeError, NonFiniteError: ``arm`` is not an arm, or a
            malformed ``wrist``, ``q_reference`` or ``swivel_reference``.
    """

    def __init__(self, arm: ArmKinematics, wrist: Any, q_reference: Any,
                 swivel_reference: float | None = None) -> None:
        check_arm(arm)
        if swivel_reference is not None and not (type(swivel_reference) is float
                                                 and math.isfinite(swivel_reference)):
            swivel_reference = as_float(swivel_reference, "swivel_reference", unit="rad")
        w = as_vectors(wrist, "wrist")
        if w.shape != (3,):
            raise ShapeError(f"wrist must have shape (3,), got {w.shape}.", argument="wrist")
        q_ref = as_array(q_reference, "q_reference")
        if q_ref.ndim != 1 or q_ref.size not in (4, arm.nq):
            raise ShapeError(
                f"q_reference must have shape (4,) or ({arm.nq},) (a posture or its "
                f"first four joints), got {q_ref.shape}.",
                argument="q_reference")
        self.arm = arm
        g = arm.geometry
        ch = g.chain
        self._chain = ch
        wx, wy, wz = w.tolist()
        try:
            ws = K.wrist_setup(SCALAR, ch, g.reference, wx, wy, wz)
            f = ws.frame
            ok = g.reachable(f.d) and f.u_norm > GEOMETRY_TOLERANCE
        except ZeroDivisionError:
            ok = False
        if not ok:
            arm.inverse_all(w, 0.0)  # raises the library's specific error
        self._n = (f.nx, f.ny, f.nz)
        elbow0 = K.elbow_point(SCALAR, ch, ws, 1.0, 0.0)
        lo, hi = g.lower, g.upper
        self._lo_t, self._hi_t = lo, hi
        roots = [K.elbow_angle(ch, ws.half, se) for se in (1.0, -1.0)]
        q4_raw = min(roots, key=lambda r: angle_distance(r, float(q_ref[3])))
        self._q4 = K.wrap_into(SCALAR, q4_raw, lo[3], hi[3])
        try:
            e, fr, stretch, rc0, rt0 = K.shoulder_setup(SCALAR, ch, q4_raw, wx, wy, wz, elbow0)
        except ZeroDivisionError:
            stretch = 0.0
        if not stretch > 1e-7:
            arm.inverse_all(w, 0.0)  # the stretched arm: raises its specific error
        self._coef_c = self._rotation_coefficients(rc0)
        self._coef_t = self._rotation_coefficients(rt0)
        if swivel_reference is None:
            full = np.zeros(arm.nq)
            full[: q_ref.size] = q_ref
            swivel_reference = float(arm.swivel(full))
        c, sn = math.cos(swivel_reference), math.sin(swivel_reference)
        rc = tuple(A * c + B * sn + C for A, B, C in self._coef_c)
        rt = tuple(A * c + B * sn + C for A, B, C in self._coef_t)
        pair = K.euler3_pair(SCALAR, ch.shoulder_euler, rc, rt)
        dist = [sum(angle_distance(t[j], float(q_ref[j])) for j in range(3)) for t in pair]
        self._sign = 1.0 if dist[0] <= dist[1] else -1.0
        self._lo_tol = np.array(lo) - LIMIT_TOLERANCE
        self._hi_tol = np.array(hi) + LIMIT_TOLERANCE

    def _rotation_coefficients(self, y):
        """``Rot(n, phi) y = A cos(phi) + B sin(phi) + C``, per component."""
        n = self._n
        ny = n[0] * y[0] + n[1] * y[1] + n[2] * y[2]
        k = K.cross(n, y)
        return tuple((y[i] - n[i] * ny, k[i], n[i] * ny) for i in range(3))

    def angles(self, swivels: Any) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles for swivel angles ``(N,)`` [rad].

        Returns:
            ``(q, within)``: ``q`` of shape ``(N, nq)`` [rad], wrapped by multiples
            of 2 pi into the limits where possible (the wrist joints are 0), and
            ``within`` of shape ``(N,)``: all joints inside their limits.
        """
        phi = np.atleast_1d(as_array(swivels, "swivels"))
        c, s = np.cos(phi), np.sin(phi)
        rc = tuple(A * c + B * s + C for A, B, C in self._coef_c)
        rt = tuple(A * c + B * s + C for A, B, C in self._coef_t)
        t1, t2, t3, _, _ = K.euler3(BATCH, self._chain.shoulder_euler, rc, rt, self._sign)
        q = np.zeros((phi.size, self.arm.nq))
        lo, hi = self._lo_t, self._hi_t
        for j, t in enumerate((t1, t2, t3)):
            q[:, j] = K.wrap_into(BATCH, t, lo[j], hi[j])
        q[:, 3] = self._q4
        within = np.all((q >= self._lo_tol) & (q <= self._hi_tol), axis=1)
        return q, within
