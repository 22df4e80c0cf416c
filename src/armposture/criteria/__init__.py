"""Swivel-angle criteria of paper 004 section 3: Criterion I, Criterion II, their combination.

Public API:

* :func:`criterion_one` (closed form, eq 99) and :func:`criterion_one_brute_force`
  (eq 98 over the swivel angle with Pinocchio's Jacobian);
* :func:`mouth_target`, :func:`target_from_head_markers` (the virtual target);
* :func:`joint_work`, :func:`step_work` (eqs 101-103) and :func:`criterion_two`
  (minimum joint work per time step);
* :func:`trajectory_optimum` (Criterion II over the whole trajectory, casadi/IPOPT)
  and :class:`SymbolicArm` (the arm's dynamics in casadi);
* :func:`combine`, :func:`fit_weight` (weighted combination, Kim et al. 2012);
* :class:`SwivelStream` (one sample at a time, for a controller loop);
* the parameter files: :func:`load_criterion_one`, :func:`load_criterion_two`,
  :func:`load_combined`, :func:`criteria_dir`.
"""

from .config import (
    CombinedConfig,
    CriterionOneConfig,
    CriterionTwoConfig,
    criteria_dir,
    load_combined,
    load_criterion_one,
    load_criterion_two,
)
from .criterion_one import (
    BruteForceResult,
    criterion_one,
    criterion_one_brute_force,
    manipulability_projection,
)
from .filtering import SmoothedTrajectory, smooth_trajectory
from .symbolic_dynamics import SymbolicArm, check_against_pinocchio
from .target import mouth_target, target_from_head_markers

__all__ = [
    "BruteForceResult",
    "CombinedConfig",
    "CriterionOneConfig",
    "CriterionTwoConfig",
    "SmoothedTrajectory",
    "SymbolicArm",
    "check_against_pinocchio",
    "criteria_dir",
    "criterion_one",
    "criterion_one_brute_force",
    "load_combined",
    "load_criterion_one",
    "load_criterion_two",
    "manipulability_projection",
    "mouth_target",
    "smooth_trajectory",
    "target_from_head_markers",
]
