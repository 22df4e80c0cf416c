import numpy as np
import pytest

import armposture


@pytest.fixture(scope="session")
def arm():
    return armposture.load_exo_ul7("right")


def minimum_jerk(start, end, duration=1.0, rate=100.0):
    """Wrist path of a reach: minimum-jerk profile on a straight line (simulated)."""
    t = np.arange(0.0, duration + 0.5 / rate, 1.0 / rate)
    s = t / duration
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    start, end = np.asarray(start, float), np.asarray(end, float)
    return t, start + p[:, None] * (end - start)


@pytest.fixture()
def reach():
    return minimum_jerk([0.15, 0.25, -0.25], [-0.05, 0.40, 0.05])
