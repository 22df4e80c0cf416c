"""Wrist pointing: rotation vectors, Donders surfaces, gimbals and the InMotion3 wrist robot.

Papers 000 (Campolo et al., kinematics of the wrist during pointing) and 001
(Tagliamonte et al., force control of the InMotion3). Conventions, written once
in the modules and tested:

* rotation vector ``r = tan(theta/2) * axis`` (eq 1), **not** scipy's
  ``theta * axis`` (:mod:`armposture.wrist.rotations`);
* quaternions ``(w, x, y, z)``, scalar first;
* frame of the primary position: x forward along the forearm (pointing and PS
  axis), y left, z up (handle); angles positive by the right-hand rule
  (:mod:`armposture.wrist.gimbals`);
* Donders surface (eq 9): ``r_x = C1 + C2 r_y + C3 r_z + C4 r_y^2 + 2 C5 r_y r_z
  + C6 r_z^2``; Fick ``C5 = -1/2``, Helmholtz ``C5 = +1/2``
  (:mod:`armposture.wrist.donders`).

Submodules: ``rotations``, ``gimbals``, ``pointing``, ``donders``, ``clock_game``,
``inmotion3``, ``force_control``, ``identification``, ``torque_tables``,
``recordings``, ``study``.
"""

from .clock_game import ClockGame, SimulatedSubject, simulate_trials
from .donders import DondersFit, donders_surface, fit_donders, torsion_on_surface
from .force_control import TABLE_I_CONDITIONS, Condition, perceived_inertia_theory
from .gimbals import (
    fick_matrix,
    fick_rotvec,
    helmholtz_matrix,
    helmholtz_rotvec,
    robot_angles_from_matrix,
    robot_matrix,
    rot_x,
    rot_y,
    rot_z,
)
from .identification import identify_ps_axis
from .inmotion3 import CONTROL_RATE, PAPER_PS_AXIS, PSAxisParameters, spatial_jacobian
from .pointing import (
    listing_rotvec,
    matrix_relative_to_primary,
    pointing_vector,
    primary_from_samples,
    rotvec_with_torsion,
)
from .rotations import (
    angle_axis_from_rotvec,
    angle_vector_from_rotvec,
    compose_rotvec,
    matrix_from_quat_wxyz,
    matrix_from_rotvec,
    quat_wxyz_from_matrix,
    quat_wxyz_from_rotvec,
    rotvec_from_matrix,
    rotvec_from_quat_wxyz,
    rotvec_from_scipy_rotvec,
    scipy_rotvec_from_rotvec,
)

__all__ = [
    "rotvec_from_matrix",
    "matrix_from_rotvec",
    "rotvec_from_quat_wxyz",
    "quat_wxyz_from_rotvec",
    "quat_wxyz_from_matrix",
    "matrix_from_quat_wxyz",
    "angle_axis_from_rotvec",
    "angle_vector_from_rotvec",
    "compose_rotvec",
    "rotvec_from_scipy_rotvec",
    "scipy_rotvec_from_rotvec",
    "rot_x",
    "rot_y",
    "rot_z",
    "fick_matrix",
    "fick_rotvec",
    "helmholtz_matrix",
    "helmholtz_rotvec",
    "robot_matrix",
    "robot_angles_from_matrix",
    "pointing_vector",
    "listing_rotvec",
    "rotvec_with_torsion",
    "matrix_relative_to_primary",
    "primary_from_samples",
    "DondersFit",
    "fit_donders",
    "donders_surface",
    "torsion_on_surface",
    "ClockGame",
    "SimulatedSubject",
    "simulate_trials",
    "PSAxisParameters",
    "PAPER_PS_AXIS",
    "CONTROL_RATE",
    "spatial_jacobian",
    "Condition",
    "TABLE_I_CONDITIONS",
    "perceived_inertia_theory",
    "identify_ps_axis",
]
