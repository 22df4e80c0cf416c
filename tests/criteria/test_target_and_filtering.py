import numpy as np
import pytest

from armposture.criteria import mouth_target, smooth_trajectory, target_from_head_markers
from armposture.criteria.config import load_criterion_two
from armposture.exceptions import InputError, MarkerError, NonFiniteError, TrajectoryError


def test_mouth_target_scales_with_height_and_mirrors():
    r = mouth_target(1.75, "right")
    assert r == pytest.approx(np.array([-0.1295, 0.046, 0.074]) * 1.75)
    assert mouth_target(1.60, "left") == pytest.approx(r * np.array([-1, 1, 1]) * 1.60 / 1.75)
    with pytest.raises(InputError):
        mouth_target(175.0)


def test_target_from_head_markers_is_the_centroid_relative_to_the_shoulder():
    head = {"H1": np.array([[0.0, 0.1, 0.5], [0.0, 0.2, 0.5]]),
            "H2": np.array([[0.2, 0.1, 0.5], [0.2, 0.2, 0.7]])}
    shoulder = np.array([[0.2, 0.0, 0.3], [0.2, 0.0, 0.3]])
    t = target_from_head_markers(head, ["H1", "H2"], shoulder, offset=(0.0, 0.05, -0.1))
    assert t == pytest.approx(np.array([[-0.1, 0.15, 0.1], [-0.1, 0.25, 0.2]]))
    with pytest.raises(MarkerError, match="H3"):
        target_from_head_markers(head, ["H3"], shoulder)
    head["H1"] = head["H1"].copy()
    head["H1"][1, 0] = np.nan
    with pytest.raises(NonFiniteError, match="frame 1"):
        target_from_head_markers(head, ["H1", "H2"], shoulder)


def test_savgol_differentiates_a_cubic_exactly():
    t = np.arange(50) * 0.01
    p = np.stack([t**3, 2 * t**2, -t], axis=1)
    sm = smooth_trajectory(t, p)
    assert np.allclose(sm.position, p, atol=1e-12)
    assert np.allclose(sm.velocity, np.stack([3 * t**2, 4 * t, -np.ones_like(t)], 1),
                       atol=1e-9)
    assert np.allclose(sm.acceleration, np.stack([6 * t, 4 + 0 * t, 0 * t], 1), atol=1e-7)


def test_butterworth_removes_high_frequency_noise():
    from dataclasses import replace

    cfg = replace(load_criterion_two(), filter_method="butterworth")
    t = np.arange(400) * 0.01
    slow = np.stack([np.sin(2 * np.pi * 0.5 * t)] * 3, axis=1) * 0.1
    noisy = slow + 0.005 * np.sin(2 * np.pi * 30 * t)[:, None]
    sm = smooth_trajectory(t, noisy, cfg)
    inner = slice(50, -50)
    assert np.max(np.abs(sm.position[inner] - slow[inner])) < 5e-4


def test_filter_errors():
    t = np.arange(20) * 0.01
    p = np.zeros((20, 3))
    with pytest.raises(TrajectoryError, match="increase"):
        smooth_trajectory(t[::-1], p)
    p2 = p.copy()
    p2[3, 1] = np.nan
    with pytest.raises(NonFiniteError, match="sample 3"):
        smooth_trajectory(t, p2)


def test_target_from_the_head_markers_of_a_real_recording(shared_data):
    """Tennis serve (Plug-in-Gait): the head centre is 15-30 cm from the right acromion."""
    from armposture.mocap.c3d import read_c3d

    path = shared_data / "kineticstoolkit" / "kinematics_tennis_serve.c3d"
    if not path.is_file():
        pytest.skip(f"{path} not present")
    rec = read_c3d(path)
    head = ["LFHD", "RFHD", "LBHD", "RBHD"]
    target = target_from_head_markers(rec.markers, head, rec.markers["RSHO"])
    assert target.shape == (rec.n_frames, 3)
    distance = np.linalg.norm(target, axis=1)
    assert 0.12 < distance.min() and distance.max() < 0.35
    # the head is medial of the right shoulder: closer to the left acromion's side
    to_left = np.linalg.norm(rec.markers["LSHO"] - rec.markers["RSHO"], axis=1)
    assert np.all(distance < to_left)
