import math

import numpy as np
import pytest

from armposture.exceptions import InputError
from armposture.reaching import (
    PROTOCOL_TARGETS,
    SIMULATED_LABEL,
    SubjectModel,
    WorkspaceGeometry,
    default_subjects,
    minimum_jerk,
    protocol_targets,
    sessions,
    simulate_subject,
    simulate_trial,
    workspace_targets,
)
from armposture.reaching.protocol import TrialSpec


def test_44_targets_with_the_eight_of_the_protocol():
    g = WorkspaceGeometry()
    t = workspace_targets(g)
    assert len(t) == 44
    assert set(PROTOCOL_TARGETS) <= set(t)
    for tg in t.values():
        assert np.linalg.norm(tg.position) == pytest.approx(g.radius)  # on the sphere
        assert tg.position[1] > 0  # in front of the shoulder
        assert tg.number == 10 * tg.row + tg.column
    xs = sorted({round(tg.position[0] / g.spacing, 9) for tg in t.values()})
    zs = sorted({round(tg.position[2] / g.spacing, 9) for tg in t.values()})
    assert np.allclose(np.diff(xs), 1.0) and np.allclose(np.diff(zs), 1.0)  # even spacing


def test_protocol_targets_layout_as_section_5_describes():
    p = protocol_targets()
    x = {k: v.position[0] for k, v in p.items()}
    z = {k: v.position[2] for k, v in p.items()}
    # left/right pairs at the same height are mirror images
    for left, right in ((33, 38), (52, 59), (83, 88)):
        assert x[left] == pytest.approx(-x[right]) and z[left] == pytest.approx(z[right])
        assert x[left] < 0 < x[right]
    # 25 and 96 near the shoulder's sagittal plane, above and below
    assert abs(x[25]) < 0.05 and abs(x[96]) < 0.05 and z[25] > 0.2 > -0.2 > z[96]
    # 52 and 59 near shoulder height
    assert abs(z[52]) < 0.05 and abs(z[59]) < 0.05


def test_geometry_is_configurable_and_checked():
    bigger = WorkspaceGeometry(circle_radius_spacings=math.sqrt(14.5))
    assert len(workspace_targets(bigger)) == 52
    with pytest.raises(InputError):
        protocol_targets(WorkspaceGeometry(circle_radius_spacings=2.0))
    with pytest.raises(InputError):
        WorkspaceGeometry(radius=0.2)  # circle does not fit on the sphere


def test_eight_sessions_of_35():
    trials = sessions()
    assert len(trials) == 280
    for end in PROTOCOL_TARGETS:
        mine = [t for t in trials if t.end == end]
        assert len(mine) == 35 and len({t.session for t in mine}) == 1
        starts = sorted(t.start for t in mine)
        assert starts == sorted([s for s in PROTOCOL_TARGETS if s != end] * 5)


def test_minimum_jerk_profile():
    tau = np.linspace(0, 1, 2001)
    s = minimum_jerk(tau)
    assert s[0] == 0 and s[-1] == pytest.approx(1.0) and minimum_jerk(np.array(0.5)) == 0.5
    v = np.gradient(s, tau)
    a = np.gradient(v, tau)
    assert abs(v[0]) < 1e-3 and abs(v[-1]) < 1e-3 and abs(a[1]) < 0.05
    assert v.max() == pytest.approx(1.875, rel=1e-3)  # peak speed of minimum jerk


def test_simulated_trial_geometry_and_label():
    subj = SubjectModel("T", marker_noise=0.0, pointing_sd=0.0)
    rng = np.random.default_rng(1)
    tr = simulate_trial(subj, TrialSpec(1, 1, 33, 25), rng)
    assert tr.simulated and tr.info["label"] == SIMULATED_LABEL
    np.testing.assert_allclose(np.linalg.norm(tr.elbow, axis=1), subj.l1, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(tr.wrist - tr.elbow, axis=1), subj.l2, atol=1e-9)
    # fingertip in line with the forearm at the hand length from the wrist
    np.testing.assert_allclose(np.linalg.norm(tr.fingertip - tr.wrist, axis=1), subj.hand,
                               atol=1e-9)
    p = protocol_targets()
    np.testing.assert_allclose(tr.fingertip[0], p[33].position, atol=1e-12)
    np.testing.assert_allclose(tr.fingertip[-1], p[25].position, atol=1e-12)
    np.testing.assert_allclose(tr.swivel, tr.true_swivel, atol=1e-12)  # no noise


def test_simulate_trial_refuses_a_missing_spec_or_generator():
    subj = SubjectModel("T")
    with pytest.raises(InputError, match=r"^spec must be a TrialSpec, got None"):
        simulate_trial(subj, None, None)
    with pytest.raises(InputError, match=r"^rng must be a numpy.random.Generator"):
        simulate_trial(subj, TrialSpec(1, 1, 33, 25), None)
    with pytest.raises(InputError, match=r"^geometry must be a WorkspaceGeometry"):
        simulate_trial(subj, TrialSpec(1, 1, 33, 25), np.random.default_rng(0), "wide")


def test_trial_to_trial_variability_matches_parameter():
    subj = SubjectModel("T", marker_noise=0.0, pointing_sd=0.0, hysteresis=0.0, bump=0.0)
    rng = np.random.default_rng(5)
    ends = [simulate_trial(subj, TrialSpec(1, r, 33, 25), rng).true_swivel[-1]
            for r in range(300)]
    assert np.std(ends, ddof=1) == pytest.approx(subj.trial_sd, rel=0.15)


def test_simulation_reproducible_by_seed():
    s = default_subjects(0, 1)[0]
    a = simulate_subject(s, 7, repeats=1)
    b = simulate_subject(s, 7, repeats=1)
    c = simulate_subject(s, 8, repeats=1)
    assert np.array_equal(a[3].swivel, b[3].swivel)
    assert not np.array_equal(a[3].swivel, c[3].swivel)
