"""Real orientations: segment frames from markers, the racing trial and the drill quaternions."""

import numpy as np
import pytest

from armposture.exceptions import RotationError, SingularConfigurationError
from armposture.wrist import fit_donders, quat_wxyz_from_rotvec, rotvec_from_quat_wxyz
from armposture.wrist import recordings as rec
from armposture.wrist.rotations import mean_quat_wxyz


def test_frame_from_markers_is_right_handed_orthonormal():
    rng = np.random.default_rng(0)
    p = rng.normal(size=(3, 50, 3))
    F = rec.frame_from_markers(*p)
    np.testing.assert_allclose(np.swapaxes(F, -1, -2) @ F, np.broadcast_to(np.eye(3), F.shape),
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(F), 1.0)
    x = (p[1] - p[0]) / np.linalg.norm(p[1] - p[0], axis=1, keepdims=True)
    np.testing.assert_allclose(F[..., :, 0], x, atol=1e-14)
    with pytest.raises(SingularConfigurationError):
        rec.frame_from_markers([0, 0, 0], [1, 0, 0], [2, 0, 0])


def test_racing_hand_in_forearm(shared_data):
    path = shared_data / "kineticstoolkit" / "kinematics_racing_propulsion.c3d"
    if not path.is_file():
        pytest.skip("racing trial absent")
    h = rec.hand_in_forearm_rotvecs(path)
    assert h.n_frames == 700
    assert h.n_missing == int((~h.valid).sum()) > 0  # a glove marker has gaps: reported
    assert len(h.rotvec) == h.n_frames - h.n_missing
    # The primary position is the chordal mean: relative to it the mean is the identity.
    m = mean_quat_wxyz(quat_wxyz_from_rotvec(h.rotvec))
    np.testing.assert_allclose(m, [1, 0, 0, 0], atol=1e-9)
    fit = fit_donders(h.rotvec)
    assert np.all(np.isfinite(fit.coefficients)) and 0 < fit.thickness < 0.5


def test_drill_quaternions_nan_rows_reported(shared_data):
    path = shared_data / "rotations" / "drill.csv"
    if not path.is_file():
        pytest.skip("drill.csv absent")
    tab = rec.read_quaternion_csv(path)
    assert tab.n_rows == 720 and len(tab.missing_rows) == 106
    assert len(tab.quat_wxyz) == 720 - 106
    sel = (tab.keys["Joint"] == "Wrist") & (tab.keys["Subject"] == "1")
    fit = fit_donders(rotvec_from_quat_wxyz(tab.quat_wxyz[sel]))
    assert 0 < fit.thickness < 0.1


def test_quaternion_csv_rejects_non_unit(tmp_path):
    p = tmp_path / "q.csv"
    p.write_text("id,Q1,Q2,Q3,Q4\n1,1,0,0,0\n2,NA,NA,NA,NA\n3,0.9,0.1,0,0\n")
    with pytest.raises(RotationError):
        rec.read_quaternion_csv(p)
    p.write_text("id,Q1,Q2,Q3,Q4\n1,1,0,0,0\n2,NA,NA,NA,NA\n")
    tab = rec.read_quaternion_csv(p)
    assert tab.missing_rows == (2,) and tab.keys["id"].tolist() == ["1"]
