"""Criterion II keeps going when the branch continuous with the previous posture
leaves the joint limits while another branch stays inside (found on the wheelchair
propulsion recording: it stopped at wrist sample 3 with "no swivel angle inside
the joint limits" although the exact feasible set there spans about 160 deg)."""

from __future__ import annotations

import numpy as np

import armposture
from armposture.criteria import criterion_two
from armposture.mocap import read_c3d
from armposture.mocap.analysis import analyse_recording


def test_search_restarts_from_the_exact_feasible_set(shared_data):
    folder = shared_data / "kineticstoolkit"
    rec = analyse_recording(read_c3d(folder / "kinematics_racing_propulsion.c3d"),
                            static=read_c3d(folder / "kinematics_racing_static.c3d"),
                            criterion_two=False)
    arm = armposture.load_exo_ul7("right", upper_arm_length=0.2905, forearm_length=0.335)
    wrist = rec.base["wrist"][:40]
    result = criterion_two(arm, rec.time[:40], wrist, rec.swivel["measured"][0])
    assert result.swivel.shape == (40,)
    # every chosen posture respects the limits and puts the wrist where asked
    assert arm.within_limits(result.q[1:]).all()
    _, _, w = arm.joint_centres(result.q)
    np.testing.assert_allclose(w, result.wrist, atol=1e-9)
    inside = [arm.feasible_swivel(w).contains(p, tolerance=1e-6)
              for w, p in zip(result.wrist[1:], result.swivel[1:], strict=True)]
    assert all(inside)
