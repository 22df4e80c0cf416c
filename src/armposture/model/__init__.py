"""The EXO-UL7 arm model: kinematic parameters, anthropometry, joint limits, URDF.

* :mod:`.dh`: base rotation (paper 004, Table 1) and modified DH parameters
  (Table 2, with the d column moved one row, as documented there);
* :mod:`.anthropometry`: segment lengths, masses, CoM and inertias from body mass
  and height (de Leva 1996, Table 4);
* :mod:`.limits`: joint limits in the model's coordinates (AAOS ranges);
* :mod:`.urdf`: the URDF generator and the committed default files.
"""

from __future__ import annotations

from .anthropometry import (
    DE_LEVA_1996_TABLE4,
    REFERENCE_STATURE,
    SegmentInertia,
    segment_inertias,
    segment_lengths,
)
from .dh import (
    BASE_ROTATION_DEG,
    SIDES,
    ModifiedDH,
    base_rotation,
    base_transform,
    dh_frames,
    dh_parameters,
    modified_dh_transform,
)
from .limits import JOINT_LIMITS_DEG, humerus_rotation, joint_limits
from .urdf import (
    FRAME_NAMES,
    JOINT_NAMES,
    LINK_NAMES,
    default_urdf_path,
    exo_ul7_urdf,
    hand_distal_axis,
    hand_palmar_axis,
    write_exo_ul7_urdf,
)

__all__ = [
    "BASE_ROTATION_DEG",
    "DE_LEVA_1996_TABLE4",
    "FRAME_NAMES",
    "JOINT_LIMITS_DEG",
    "JOINT_NAMES",
    "LINK_NAMES",
    "REFERENCE_STATURE",
    "SIDES",
    "ModifiedDH",
    "SegmentInertia",
    "base_rotation",
    "base_transform",
    "default_urdf_path",
    "dh_frames",
    "dh_parameters",
    "exo_ul7_urdf",
    "hand_distal_axis",
    "hand_palmar_axis",
    "humerus_rotation",
    "joint_limits",
    "modified_dh_transform",
    "segment_inertias",
    "segment_lengths",
    "write_exo_ul7_urdf",
]
