"""Arm models this project did not write, loaded through the generic URDF path.

The Gepetto team's 36-DOF human model (``human_description``, BSD-2-Clause) ships
with ``example-robot-data``. Its arms are shoulder Z-X-Y, elbow flexion Z,
pronation Y along the forearm, wrist Z-X: three shoulder axes meeting at the
shoulder centre and three wrist axes (pronation and the two wrist joints) meeting
at the wrist centre, the structure :class:`~armposture.arm.Arm` needs. Its world
frame has **y up** (the arms hang along -y at the neutral configuration), so the
swivel reference "down" is ``(0, -1, 0)`` there.
"""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

from .arm import Arm, load_arm
from .exceptions import DataFileError, InputError, OptionalDependencyError

__all__ = ["example_robot_data_path", "load_gepetto_human_arm"]


def example_robot_data_path(relative: str) -> Path:
    """Path of a file of the installed ``example-robot-data`` package.

    Args:
        relative: path below its ``robots/`` folder, for example
            ``"human_description/robots/human.urdf"``.
    """
    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        raise OptionalDependencyError(
            "example-robot-data is not installed: pip install example-robot-data") from None
    path = Path(str(dist.locate_file(f"cmeel.prefix/share/example-robot-data/robots/{relative}")))
    if not path.is_file():
        raise DataFileError(f"{relative} not found in example-robot-data at {path}")
    return path


def load_gepetto_human_arm(side: str = "right") -> Arm:
    """One arm of the Gepetto human model, via :func:`~armposture.arm.load_arm`.

    Torso, clavicle, legs and the other arm are locked at their neutral angles.

    Args:
        side: ``"right"`` or ``"left"``.

    Returns:
        A 7-joint :class:`~armposture.arm.Arm` with the swivel reference ``(0, -1, 0)``.
    """
    if side not in ("right", "left"):
        raise InputError(f"side must be 'right' or 'left', got {side!r}.")
    return load_arm(
        example_robot_data_path("human_description/robots/human.urdf"),
        shoulder_frame=f"{side}_upperarm_virtual",
        elbow_frame=f"{side}_lowerarm_virtual",
        wrist_frame=f"{side}_hand_virtual",
        hand_frame=f"{side}_hand",
        reference=(0.0, -1.0, 0.0),
    )
