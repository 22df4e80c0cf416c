"""The stereographic SEW angle (Elias and Wen, arXiv 2307.13122) and its exact
conversion to and from the swivel angle."""

from __future__ import annotations

import math

import numpy as np
import pytest

import armposture
from armposture.criteria import SwivelStream
from armposture.criteria.sew import StereographicSEW, exo_ul7_sew
from armposture.exceptions import InputError, SingularConfigurationError


def _paper_fwd_kin(R, V, S, E, W):
    """``sew_stereo.fwd_kin`` of the authors' ik-geo repository, transcribed."""
    E, W = E - S, W - S
    w_hat = W / np.linalg.norm(W)
    n_sew = np.cross(W, E)
    n_sew /= np.linalg.norm(n_sew)
    n_ref = np.cross(w_hat - R, V)
    n_ref /= np.linalg.norm(n_ref)
    return math.atan2(n_sew @ np.cross(w_hat, n_ref), n_sew @ n_ref)


def test_conversion_to_and_from_the_swivel_angle_is_exact():
    rng = np.random.default_rng(4)
    for _ in range(300):
        r = rng.normal(size=3)
        r /= np.linalg.norm(r)
        v = np.cross(r, rng.normal(size=3))
        v /= np.linalg.norm(v)
        sew = StereographicSEW(r, v)
        s, e, w = rng.normal(size=(3, 3))
        psi_paper = _paper_fwd_kin(r, v, s, e, w)
        assert float(sew.angle(s, e, w)) == pytest.approx(psi_paper, abs=1e-12)
        phi = float(armposture.swivel_angle(s, e, w))
        assert abs(math.remainder(float(sew.from_swivel(phi, s, w)) - psi_paper,
                                  2 * math.pi)) < 1e-12
        assert abs(math.remainder(float(sew.to_swivel(psi_paper, s, w)) - phi,
                                  2 * math.pi)) < 1e-12
        # inv_kin: the elbow direction orthogonal to the shoulder-wrist line
        n = (w - s) / np.linalg.norm(w - s)
        p = (e - s) - ((e - s) @ n) * n
        assert np.allclose(sew.elbow_direction(s, w, psi_paper), p / np.linalg.norm(p),
                           atol=1e-12)


def test_singular_only_on_its_half_line_not_on_the_hanging_arm():
    arm = armposture.load_exo_ul7("right")
    sew = exo_ul7_sew("right")
    # the hanging arm: the swivel angle is undefined, the SEW angle is not
    s, w = arm.shoulder, arm.shoulder + [0.0, 0.0, -0.45]
    e = arm.shoulder + [0.05, 0.1, -0.25]
    with pytest.raises(SingularConfigurationError):
        armposture.swivel_angle(s, e, w)
    assert np.isfinite(float(sew.angle(s, e, w)))
    with pytest.raises(SingularConfigurationError):  # on the half-line
        sew.angle(s, e, s + 0.3 * sew.R)
    assert np.isfinite(float(sew.angle(s, e, s - 0.3 * sew.R)))  # the other half is fine
    # the half-line points medially at shoulder height (through the neck)
    assert np.allclose(sew.R, [-1.0, 0.0, 0.0]) and np.allclose(exo_ul7_sew("left").R,
                                                               [1.0, 0.0, 0.0])
    # reaching forward, the two angles have the same zero
    fwd = arm.shoulder + [0.0, 0.45, 0.0]
    assert float(sew.offset(s, fwd)) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(InputError):
        StereographicSEW([1, 0, 0], [1, 1, 0])


def test_stream_reports_a_continuous_sew_angle_through_the_hanging_pose():
    arm = armposture.load_exo_ul7("right")
    stream = SwivelStream(arm, "one", sew=exo_ul7_sew("right"))
    outs = [stream.update(0.01 * k, [0.05 * (1 - k / 40), 0.0, -0.45]) for k in range(41)]
    assert outs[-1].singular and outs[-1].sew is not None
    psi = np.array([o.sew for o in outs])
    assert np.max(np.abs(np.diff(np.unwrap(psi)))) < 0.05  # no jump into the pose
    for o in outs[:-1]:
        assert abs(math.remainder(float(exo_ul7_sew().from_swivel(
            o.swivel, arm.shoulder, o.wrist)) - o.sew, 2 * math.pi)) < 1e-9
