"""The read-only geometry of an arm, and its discovery from a Pinocchio model.

:class:`ArmGeometry` is everything the analytic kinematics needs about an arm
(chain constants, joint limits, swivel reference, reach, branch structure, frame
ids), as immutable tuples. :class:`~armposture.kinematics.arm.Arm` exposes it as
``arm.geometry``; the fan, the feasible set and the criteria read it instead of the
arm's private state.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Protocol

import numpy as np

from .._validation import as_array
from ..exceptions import InputError, ModelError, RotationError, ShapeError
from . import _ik_kernel as K
from .reach import first_index, in_reach_kernel, reach_bounds

__all__ = [
    "ArmGeometry",
    "ArmKinematics",
    "Branch",
    "IKSolutions",
    "LIMIT_TOLERANCE",
    "ROTATION_TOLERANCE",
    "as_hand_rotation",
    "build_geometry",
]

#: Tolerance on joint limits [rad]: angles within it of a limit count as inside.
LIMIT_TOLERANCE = 1e-9

#: Tolerance of orthonormality for hand rotations given by the user.
ROTATION_TOLERANCE = 1e-6

#: Signs ``(elbow, shoulder, wrist)`` of one IK branch.
Branch = tuple[int, int, int]


@dataclass(frozen=True)
class IKSolutions:
    """Every branch of the inverse kinematics.

    Attributes:
        q: joint angles, shape ``(..., B, nq)`` [rad], each wrapped into the joint's
            limits where an equivalent angle (modulo 2 pi) lies inside them.
        within_limits: shape ``(..., B)``, all joints inside their limits.
        singular: shape ``(..., B)``, a gimbal lock of the shoulder (or wrist)
            axes: the solution is exact but ``q1``/``q3`` (``q5``/``q7``) are only
            determined in sum, and are returned with ``q1 = 0`` (``q5 = 0``) of the
            kernel's choice.
        branches: the signs ``(elbow, shoulder, wrist)`` of each branch, length B.
    """

    q: np.ndarray
    within_limits: np.ndarray
    singular: np.ndarray
    branches: tuple[tuple[int, int, int], ...]


@dataclass(frozen=True)
class ArmGeometry:
    """What the analytic kinematics knows about an arm (immutable).

    Attributes:
        chain: the zero-configuration constants of the IK (:class:`~._ik_kernel.Chain`).
        joint_names: names of the joints, in the order of ``q``.
        lower, upper: joint limits [rad], length ``nq``.
        middle, half_range: middle and half-width of each range [rad] (half-width at
            least 1e-6), the default branch's normalisation.
        reference: the unit swivel reference vector ``a`` in the base frame.
        reach_lower, reach_upper: reachable distances of the wrist from the
            shoulder [m], tolerance included (:func:`~.reach.reach_bounds`).
        branches: signs of the 4 branches without a hand rotation.
        branches_with_hand: signs of the 8 branches with one (7-joint arms).
        frame_ids: Pinocchio frame ids of ``"shoulder"``, ``"elbow"``, ``"wrist"``
            (and ``"hand"``) in the arm's reduced model.
        frame_names: the URDF names of those frames (``"hand"`` may be None).
        hand_rotation0: rotation of the hand frame at ``q = 0`` (3x3 nested tuple),
            or None.
        zero_wrist_within: whether ``q5 = q6 = q7 = 0`` is inside the limits (the
            wrist joints returned without a hand rotation).
        nq: number of joints (4 or 7).
        has_hand: whether the arm has three wrist joints and a hand frame.
        upper_arm_length: ``L1`` [m], shoulder centre to elbow centre.
        forearm_length: ``L2`` [m], elbow centre to wrist centre.
        shoulder: the shoulder centre [m], base frame.
    """

    chain: K.Chain
    joint_names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    middle: tuple[float, ...]
    half_range: tuple[float, ...]
    reference: tuple[float, float, float]
    reach_lower: float
    reach_upper: float
    branches: tuple[Branch, ...]
    branches_with_hand: tuple[Branch, ...]
    frame_ids: Mapping[str, int]
    frame_names: Mapping[str, str | None]
    hand_rotation0: tuple[tuple[float, float, float], ...] | None
    zero_wrist_within: bool
    nq: int
    has_hand: bool
    upper_arm_length: float
    forearm_length: float
    shoulder: tuple[float, float, float]

    def reachable(self, distance: Any) -> Any:
        """Whether wrist distances from the shoulder [m] are in reach (float or array)."""
        return in_reach_kernel(distance, self.reach_lower, self.reach_upper)

    def within_limits(self, q: Any, tolerance: float = LIMIT_TOLERANCE) -> np.ndarray:
        """Whether joint angles ``(..., nq)`` [rad] are inside the limits, ``(...)``."""
        arr = np.asarray(q, dtype=float)
        return np.all((arr >= np.array(self.lower) - tolerance)
                      & (arr <= np.array(self.upper) + tolerance), axis=-1)


def build_geometry(
    full: Any,
    *,
    shoulder_frame: str,
    elbow_frame: str,
    wrist_frame: str,
    hand_frame: str | None,
    reference: tuple[float, float, float],
    locked_configuration: Any = None,
) -> tuple[Any, ArmGeometry]:
    """Find the arm's chain in a Pinocchio model and precompute its geometry.

    The arm starts at the last run of three revolute joints whose axes meet at the
    shoulder frame, then the elbow joint (its axis through the elbow frame), then
    optionally three wrist joints through the wrist frame; every other joint is
    locked at ``locked_configuration`` (default the neutral one).

    Args:
        full: the ``pinocchio.Model``.
        shoulder_frame: a frame whose origin is the shoulder centre.
        elbow_frame: a frame whose origin is on the elbow axis.
        wrist_frame: a frame whose origin is the wrist centre.
        hand_frame: the hand frame (arms with three wrist joints), or None.
        reference: the unit swivel reference vector.
        locked_configuration: full-model configuration for the locked joints.

    Returns:
        ``(model, geometry)``: the reduced model (the arm's joints only) and its
        :class:`ArmGeometry`.

    Raises:
        ModelError: a frame is missing or the chain lacks the structure.
    """
    import pinocchio as pin

    names = [full.frames[i].name for i in range(len(full.frames))]
    for label, frame in (("shoulder_frame", shoulder_frame), ("elbow_frame", elbow_frame),
                         ("wrist_frame", wrist_frame), ("hand_frame", hand_frame)):
        if frame is not None and not full.existFrame(frame):
            raise ModelError(
                f"{label} {frame!r} is not a frame of the model; frames are: "
                f"{', '.join(sorted(set(names)))}"
            )
    last = hand_frame or wrist_frame
    chain = list(full.supports[full.frames[full.getFrameId(last)].parentJoint])[1:]
    q0 = (
        pin.neutral(full)
        if locked_configuration is None
        else as_array(locked_configuration, "locked_configuration")
    )
    if q0.shape != (full.nq,):
        raise ShapeError(f"locked_configuration must have shape ({full.nq},) (the full "
                         f"model's configuration), got shape {q0.shape}.",
                         argument="locked_configuration")
    fdata = full.createData()
    pin.computeJointJacobians(full, fdata, q0)
    pin.framesForwardKinematics(full, fdata, q0)
    s_pt = fdata.oMf[full.getFrameId(shoulder_frame)].translation.copy()
    # axis (unit, world) and a point of each chain joint at the locked configuration
    axes, points = {}, {}
    for j in chain:
        jm = full.joints[j]
        if jm.nq != 1 or jm.nv != 1:
            raise ModelError(
                f"joint {full.names[j]!r} is not a revolute joint with one coordinate "
                f"(nq={jm.nq}, nv={jm.nv}); give continuous joints limits in the URDF."
            )
        col = pin.getJointJacobian(full, fdata, j, pin.WORLD)[:, jm.idx_v]
        w = col[3:]
        if np.linalg.norm(w) < 0.5:
            raise ModelError(f"joint {full.names[j]!r} is not revolute (prismatic?).")
        w = w / np.linalg.norm(w)
        axes[j] = w
        points[j] = np.cross(w, col[:3])  # v = -w x p  =>  p_perp = w x v
    scale = max(1e-3, float(np.linalg.norm(
        fdata.oMf[full.getFrameId(wrist_frame)].translation - s_pt)))

    def through(j: int, p: np.ndarray) -> bool:
        d = p - points[j]
        return float(np.linalg.norm(d - np.dot(d, axes[j]) * axes[j])) <= 1e-9 * scale

    start = None
    for i in range(len(chain) - 2):
        if all(through(j, s_pt) for j in chain[i : i + 3]):
            start = i
    arm_joints = chain[start:] if start is not None else []
    if len(arm_joints) < 4:
        raise ModelError(
            "could not find three shoulder joints whose axes meet at the shoulder frame "
            f"{shoulder_frame!r}: joints from the root to {last!r} are "
            f"{[full.names[j] for j in chain]}"
        )
    if not all(through(j, s_pt) for j in arm_joints[:3]):
        raise ModelError(
            f"the first three arm joints {[full.names[j] for j in arm_joints[:3]]} do not "
            f"all pass through the shoulder centre {s_pt.tolist()}"
        )
    if through(arm_joints[3], s_pt):
        raise ModelError(
            f"more than three joints pass through the shoulder centre: "
            f"{[full.names[j] for j in arm_joints if through(j, s_pt)]}"
        )
    e_pt = fdata.oMf[full.getFrameId(elbow_frame)].translation.copy()
    w_pt = fdata.oMf[full.getFrameId(wrist_frame)].translation.copy()
    if not through(arm_joints[3], e_pt):
        raise ModelError(
            f"the elbow frame {elbow_frame!r} is not on the axis of the elbow joint "
            f"{full.names[arm_joints[3]]!r}: place it on the flexion axis."
        )
    wrist_joints = arm_joints[4:]
    for j in wrist_joints:
        if not through(j, w_pt):
            raise ModelError(
                f"joint {full.names[j]!r} after the elbow moves the wrist centre: only "
                "joints whose axes pass through the wrist frame may follow the elbow."
            )
    if hand_frame is not None and len(wrist_joints) != 3:
        raise ModelError(
            f"hand orientation needs exactly three wrist joints after the elbow, found "
            f"{[full.names[j] for j in wrist_joints]}"
        )
    if hand_frame is None and wrist_joints:
        raise ModelError(
            f"joints {[full.names[j] for j in wrist_joints]} follow the elbow; name the "
            "hand frame (hand_frame=...) so that the wrist joints are solved too."
        )
    keep = set(arm_joints)
    lock = [j for j in range(1, full.njoints) if j not in keep]
    model = pin.buildReducedModel(full, lock, q0) if lock else full
    if model.nq != len(arm_joints):
        raise ModelError("internal: reduced model does not have the arm's joints only")
    fid = {"shoulder": model.getFrameId(shoulder_frame),
           "elbow": model.getFrameId(elbow_frame),
           "wrist": model.getFrameId(wrist_frame)}
    if hand_frame is not None:
        fid["hand"] = model.getFrameId(hand_frame)
    # zero configuration of the reduced model = locked configuration of the full one
    data = model.createData()
    pin.forwardKinematics(model, data, np.zeros(model.nq))
    centres = [pin.updateFramePlacement(model, data, fid[k]).translation.copy()
               for k in ("shoulder", "elbow", "wrist")]
    hand0 = None
    if hand_frame is not None:
        hand0 = pin.updateFramePlacement(model, data, fid["hand"]).rotation.copy()
    ax = np.array([axes[j] for j in arm_joints])
    ch = K.make_chain(centres[0], ax, centres[1], centres[2], hand0)
    lo = np.array(model.lowerPositionLimit, dtype=float)
    hi = np.array(model.upperPositionLimit, dtype=float)
    mid = 0.5 * (lo + hi)
    half = np.maximum(0.5 * (hi - lo), 1e-6)
    b = [(e, s, 0) for e in (1, -1) for s in (1, -1)]
    geometry = ArmGeometry(
        chain=ch,
        joint_names=tuple(model.names[j] for j in range(1, model.njoints)),
        lower=tuple(float(v) for v in lo),
        upper=tuple(float(v) for v in hi),
        middle=tuple(float(v) for v in mid),
        half_range=tuple(float(v) for v in half),
        reference=reference,
        reach_lower=reach_bounds(ch.upper_arm_length, ch.forearm_length)[0],
        reach_upper=reach_bounds(ch.upper_arm_length, ch.forearm_length)[1],
        branches=tuple(b),
        branches_with_hand=tuple((e, s, w) for e, s, _ in b for w in (1, -1)),
        frame_ids=MappingProxyType(fid),
        frame_names=MappingProxyType({"shoulder": shoulder_frame, "elbow": elbow_frame,
                                      "wrist": wrist_frame, "hand": hand_frame}),
        hand_rotation0=None if hand0 is None else tuple(
            (float(r[0]), float(r[1]), float(r[2])) for r in hand0),
        zero_wrist_within=all(lo[j] - LIMIT_TOLERANCE <= 0.0 <= hi[j] + LIMIT_TOLERANCE
                              for j in range(4, model.nq)),
        nq=int(model.nq),
        has_hand=ch.has_wrist,
        upper_arm_length=ch.upper_arm_length,
        forearm_length=ch.forearm_length,
        shoulder=ch.shoulder,
    )
    return model, geometry


class ArmKinematics(Protocol):
    """What the satellites of the core (fan, feasible set, criteria) use of an arm.

    :class:`~armposture.kinematics.arm.Arm` implements it; the Protocol lets the
    modules that the arm itself imports be typed without an import circle.
    """

    @property
    def geometry(self) -> ArmGeometry:
        """The read-only geometry."""

    @property
    def nq(self) -> int:
        """Number of joints."""

    def inverse_all(self, wrist: Any, swivel: Any,
                    hand_rotation: Any = None) -> IKSolutions:
        """Every IK branch (:meth:`~armposture.kinematics.arm.Arm.inverse_all`)."""

    def inverse(self, wrist: Any, swivel: Any, hand_rotation: Any = None, *,
                q_reference: Any = None, limits: str = "raise") -> np.ndarray:
        """The default branch (:meth:`~armposture.kinematics.arm.Arm.inverse`)."""

    def swivel(self, q: Any) -> np.ndarray:
        """Swivel angle of configurations (:meth:`~armposture.kinematics.arm.Arm.swivel`)."""


def check_arm(arm: Any, name: str = "arm") -> None:
    """Refuse anything but an arm (an object with an :class:`ArmGeometry`), cheaply.

    Raises:
        InputError: ``arm`` is None, text, a number or another object; the message
            says how to build an arm.
    """
    if not isinstance(getattr(arm, "geometry", None), ArmGeometry):
        what = "None" if arm is None else f"{type(arm).__name__} {arm!r:.40}"
        raise InputError(f"{name} must be an Arm (armposture.load_exo_ul7(side) or "
                         f"armposture.load_arm(...)), got {what}.", argument=name)


def as_hand_rotation(hand_rotation: Any, has_hand: bool) -> np.ndarray | None:
    """Validate a hand rotation ``(..., 3, 3)`` (or None) for an arm.

    Raises:
        ModelError: the arm has no wrist joints.
        ShapeError: not of shape ``(..., 3, 3)``.
        RotationError: not orthonormal within :data:`ROTATION_TOLERANCE` with
            determinant +1 (``index`` is the first bad matrix).
    """
    if hand_rotation is None:
        return None
    if not has_hand:
        raise ModelError("this arm has no wrist joints: call inverse without hand_rotation.")
    h = as_array(hand_rotation, "hand_rotation")
    if h.shape[-2:] != (3, 3):
        raise ShapeError(f"hand_rotation must have shape (..., 3, 3), got {h.shape}.",
                         argument="hand_rotation")
    err = np.abs(np.einsum("...ji,...jk->...ik", h, h) - np.eye(3)).max(axis=(-1, -2))
    det = np.linalg.det(h)
    bad = (err > ROTATION_TOLERANCE) | (det < 0)
    if np.any(bad):
        raise RotationError(
            f"hand_rotation is not a rotation matrix (|R^T R - I| up to {float(err.max()):.3g},"
            f" det {float(np.min(det)):.6g}); orthonormalise it first "
            "(for example with scipy.spatial.transform.Rotation.from_matrix).",
            index=first_index(bad), argument="hand_rotation")
    return h
