"""Arm models for the viewer tests: the EXO-UL7 when the foundation has it, else a stand-in."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

L1, L2, HAND = 0.30, 0.28, 0.08


def stand_in_arm_model() -> pin.Model:
    """A 7-DOF arm with the EXO-UL7 conventions (base x right, y forward, z up).

    Three shoulder joints at the origin, the elbow at (0, 0, -L1) flexing about +x,
    three wrist joints at (0, 0, -L1-L2); frames shoulder, elbow, wrist, hand.
    """
    model = pin.Model()
    axes = ["RZ", "RX", "RY", "RX", "RZ", "RX", "RY"]
    offsets = [np.zeros(3), np.zeros(3), np.zeros(3), np.array([0, 0, -L1]),
               np.array([0, 0, -L2]), np.zeros(3), np.zeros(3)]
    parent = 0
    for i, (axis, off) in enumerate(zip(axes, offsets, strict=True), start=1):
        joint = getattr(pin, f"JointModel{axis}")()
        parent = model.addJoint(parent, joint, pin.SE3(np.eye(3), off), f"q{i}")
        inertia = pin.Inertia(0.5, np.zeros(3), np.eye(3) * 1e-3)
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    for name, joint, off in [("shoulder", 1, np.zeros(3)), ("elbow", 4, np.zeros(3)),
                             ("wrist", 5, np.zeros(3)), ("hand", 7, np.array([0, 0, -HAND]))]:
        model.addFrame(pin.Frame(name, joint, 0, pin.SE3(np.eye(3), off), pin.FrameType.OP_FRAME))
    return model


def arm_or_model():
    """The EXO-UL7 right arm if ``armposture.load_exo_ul7`` exists, else the stand-in model."""
    try:
        from armposture import load_exo_ul7

        return load_exo_ul7("right")
    except (ImportError, AttributeError):
        return stand_in_arm_model()
