"""The arm's inverse dynamics written symbolically in casadi, from a Pinocchio model.

This Pinocchio build has no ``pinocchio.casadi`` bindings, so the recursive
Newton-Euler algorithm (Featherstone 2008, Table 5.1; the conventions of
Pinocchio's ``rnea``) is written here over casadi ``SX`` expressions, reading the
joint placements, axes and link inertias of a fixed-base ``pinocchio.Model`` with
revolute joints. :func:`check_against_pinocchio` compares it with ``pin.rnea`` at
random states (the tests require agreement to 1e-9 N m).

Conventions (as Pinocchio): the pose of joint ``i`` in its parent is
``jointPlacements[i] * joint_motion(q_i)``; spatial velocities ``(v, w)`` and forces
``(f, n)`` are expressed in the joint's frame at its origin; gravity enters as the
base acceleration ``-model.gravity``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..exceptions import InputError, ModelError

__all__ = ["SymbolicArm", "check_against_pinocchio", "joint_axis"]


def joint_axis(joint) -> np.ndarray:
    """Unit axis of a Pinocchio revolute joint model in its own frame, shape ``(3,)``."""
    name = joint.shortname()
    if name in ("JointModelRX", "JointModelRevoluteUnboundedX"):
        return np.array([1.0, 0.0, 0.0])
    if name in ("JointModelRY", "JointModelRevoluteUnboundedY"):
        return np.array([0.0, 1.0, 0.0])
    if name in ("JointModelRZ", "JointModelRevoluteUnboundedZ"):
        return np.array([0.0, 0.0, 1.0])
    if name == "JointModelRevoluteUnaligned":
        axis = np.asarray(joint.axis, dtype=float).reshape(3)
        return axis / np.linalg.norm(axis)
    raise ModelError(
        f"symbolic dynamics supports revolute joints only (nq = nv = 1), got {name}; "
        "pass a model of revolute joints."
    )


def _rotation(ca, axis: np.ndarray, angle):
    """Rodrigues' formula as casadi expressions: ``R = I + sin K + (1 - cos) K^2``."""
    k = ca.DM(_skew_np(axis))
    return ca.DM.eye(3) + ca.sin(angle) * k + (1 - ca.cos(angle)) * (k @ k)


def _skew_np(r: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


class SymbolicArm:
    """casadi functions of a fixed-base Pinocchio model of revolute joints.

    Attributes:
        nq: number of joints.
        rnea: ``casadi.Function`` ``(q, v, a) -> tau``, each ``(nq,)``: the joint
            torques ``M(q) a + C(q, v) v + G(q)`` with gravity ``model.gravity``.
        frame_position: ``casadi.Function`` ``q -> p`` of the frame given to the
            constructor, ``(3,)`` [m] in the base frame (or None).

    Args:
        model: the Pinocchio model (``nq == nv``, revolute joints, fixed base).
        frame: name of a frame whose position is also made symbolic (for
            example ``"wrist"``), or None.
    """

    def __init__(self, model: Any, frame: str | None = None) -> None:
        import casadi as ca

        if not all(hasattr(model, k) for k in ("nq", "nv", "joints", "inertias")):
            raise InputError(f"model must be a pinocchio.Model (arm.model), got "
                             f"{type(model).__name__} {model!r:.60}.")
        if model.nq != model.nv:
            raise ModelError(f"the model must have nq == nv, got nq={model.nq}, nv={model.nv}.")
        self.nq = int(model.nq)
        q = ca.SX.sym("q", self.nq)
        v = ca.SX.sym("v", self.nq)
        a = ca.SX.sym("a", self.nq)
        tau, poses = self._rnea(ca, model, q, v, a)
        self.rnea = ca.Function("rnea", [q, v, a], [tau], ["q", "v", "a"], ["tau"])
        #: casadi Function q -> position of ``frame`` [m], or None without a frame.
        self.frame_position: Any | None = None
        if frame is not None:
            if not isinstance(frame, str):
                raise InputError(f"frame must be a frame name (str) or None, got "
                                 f"{type(frame).__name__}.", argument="frame")
            if not model.existFrame(frame):
                raise ModelError(f"the model has no frame {frame!r}.")
            fr = model.frames[model.getFrameId(frame)]
            parent = int(fr.parentJoint)
            rot, pos = poses[parent]
            p = pos + rot @ ca.DM(np.asarray(fr.placement.translation))
            self.frame_position = ca.Function("frame_position", [q], [p], ["q"], ["p"])

    @staticmethod
    def _rnea(ca, model, q, v, a):
        nj = model.njoints
        g = np.asarray(model.gravity.linear, dtype=float)
        rot = [None] * nj  # parent_R_i
        trans = [None] * nj  # parent_p_i
        world = [(ca.DM.eye(3), ca.DM.zeros(3, 1))] + [None] * (nj - 1)
        vel = [(ca.DM.zeros(3, 1), ca.DM.zeros(3, 1))] + [None] * (nj - 1)  # (linear, angular)
        acc = [(ca.DM(-g), ca.DM.zeros(3, 1))] + [None] * (nj - 1)
        forces = [None] * nj
        axes = [None] * nj
        for i in range(1, nj):
            joint = model.joints[i]
            if joint.nq != 1 or joint.nv != 1:
                raise ModelError(f"joint {model.names[i]!r} is not a 1-DOF revolute joint.")
            axis = joint_axis(joint)
            axes[i] = axis
            k = joint.idx_q
            placement = model.jointPlacements[i]
            r = ca.DM(np.asarray(placement.rotation)) @ _rotation(ca, axis, q[k])
            p = ca.DM(np.asarray(placement.translation))
            rot[i], trans[i] = r, p
            parent = model.parents[i]
            wr, wp = world[parent]
            world[i] = (wr @ r, wp + wr @ p)
            # motion of the parent seen in frame i: w' = R^T w, v' = R^T (v - p x w)
            vp, wp_ = vel[parent]
            ap, alp = acc[parent]
            s = ca.DM(axis)
            w_i = r.T @ wp_ + s * v[k]
            v_i = r.T @ (vp - ca.cross(p, wp_))
            al_i = r.T @ alp + s * a[k] + ca.cross(w_i, s * v[k])
            a_i = r.T @ (ap - ca.cross(p, alp))
            # v_i has no joint term (revolute about the origin); the cross-term of the
            # linear part: (v, w) x (0, s qd) = (v x s qd, w x s qd)
            a_i = a_i + ca.cross(v_i, s * v[k])
            vel[i] = (v_i, w_i)
            acc[i] = (a_i, al_i)
            inertia = model.inertias[i]
            m = float(inertia.mass)
            c = ca.DM(np.asarray(inertia.lever))
            ic = ca.DM(np.asarray(inertia.inertia))
            # I * (v, w): h = m (v + w x c), n = Ic w + c x h; plus (v, w) x* I (v, w)
            h_a = m * (a_i + ca.cross(al_i, c))
            n_a = ic @ al_i + ca.cross(c, h_a)
            h_v = m * (v_i + ca.cross(w_i, c))
            n_v = ic @ w_i + ca.cross(c, h_v)
            f = h_a + ca.cross(w_i, h_v)
            n = n_a + ca.cross(w_i, n_v) + ca.cross(v_i, h_v)
            forces[i] = [f, n]
        tau = [None] * model.nv
        for i in range(nj - 1, 0, -1):
            f, n = forces[i]
            tau[model.joints[i].idx_v] = ca.dot(ca.DM(axes[i]), n)
            parent = model.parents[i]
            if parent > 0:
                r, p = rot[i], trans[i]
                fp = r @ f
                forces[parent][0] = forces[parent][0] + fp
                forces[parent][1] = forces[parent][1] + r @ n + ca.cross(p, fp)
        return ca.vertcat(*tau), world


def check_against_pinocchio(
    model: Any, symbolic: SymbolicArm | None = None, *, samples: int = 20, seed: int = 0
) -> float:
    """Largest ``|tau_casadi - pin.rnea|`` over random states [N m].

    Args:
        model: the Pinocchio model.
        symbolic: its :class:`SymbolicArm` (built if None).
        samples: number of random states ``q, v, a`` (uniform in the joint limits
            where finite, else in ``[-pi, pi]``; ``v, a`` standard normal x 3).
        seed: seed of ``numpy.random.default_rng``.

    Returns:
        The largest absolute difference of a torque [N m].
    """
    import pinocchio as pin

    from .._validation import as_int

    samples = as_int(samples, "samples", low=1)
    rng = np.random.default_rng(as_int(seed, "seed", low=0))
    if symbolic is None:
        symbolic = SymbolicArm(model)
    elif not isinstance(symbolic, SymbolicArm):
        raise InputError(f"symbolic must be a SymbolicArm or None, got "
                         f"{type(symbolic).__name__}.", argument="symbolic")
    data = model.createData()
    low = np.where(np.isfinite(model.lowerPositionLimit), model.lowerPositionLimit, -np.pi)
    high = np.where(np.isfinite(model.upperPositionLimit), model.upperPositionLimit, np.pi)
    low, high = np.maximum(low, -np.pi), np.minimum(high, np.pi)
    worst = 0.0
    for _ in range(samples):
        q = rng.uniform(low, high)
        v = 3.0 * rng.standard_normal(model.nv)
        a = 3.0 * rng.standard_normal(model.nv)
        ref = pin.rnea(model, data, q, v, a)
        ours = np.asarray(symbolic.rnea(q, v, a)).reshape(-1)
        worst = max(worst, float(np.max(np.abs(ours - ref))))
    return worst
