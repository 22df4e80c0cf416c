import numpy as np

from armposture.criteria import criterion_two, trajectory_optimum

from .conftest import minimum_jerk


def test_trajectory_optimum_is_feasible_and_not_worse_than_greedy(arm):
    t, w = minimum_jerk([0.15, 0.25, -0.25], [-0.05, 0.40, 0.05], duration=0.6, rate=40.0)
    greedy = criterion_two(arm, t, w, -0.3)
    opt = trajectory_optimum(arm, t, w, -0.3, greedy=greedy)
    assert opt.max_wrist_error < 1e-6
    assert np.all(arm.within_limits(opt.q))
    assert opt.q[0].tolist() == greedy.q[0].tolist()
    # both totals are the exact eqs 101-103 with Pinocchio torques
    assert abs(opt.greedy_total_work - greedy.total_work) < 1e-9 * max(1.0, greedy.total_work)
    # IPOPT does not increase its own (smoothed) objective from the greedy start
    assert opt.smoothed_cost <= opt.greedy_smoothed_cost * (1 + 1e-9)
    # and the exact costs of both stay close (the smoothing is small)
    assert abs(opt.total_work - opt.greedy_total_work) < 0.2 * opt.greedy_total_work
    assert opt.swivel_difference().shape == t.shape
