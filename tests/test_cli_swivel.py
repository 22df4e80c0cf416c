import csv

import numpy as np
import pytest

import armposture
from armposture.cli import main
from armposture.criteria import criterion_one, mouth_target, smooth_trajectory


def _write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def _reach(n=41, rate=100.0):
    t = np.arange(n) / rate
    s = t / t[-1]
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    a, b = np.array([0.15, 0.25, -0.25]), np.array([0.0, 0.40, 0.0])
    return t, a + p[:, None] * (b - a)


def _read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


def test_criterion_one_csv(tmp_path, arm):
    t, w = _reach()
    src = tmp_path / "in.csv"
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], np.column_stack([t, w]))
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "--criterion", "one", "-o", str(out)]) == 0
    header, data = _read(out)
    assert header == (["time", "swivel_rad"] + [f"q{j}" for j in range(1, 8)]
                      + ["moved", "wrist_moved", "singular"])
    assert data.shape == (len(t), 12)
    assert not data[:, 9:].any()  # Criterion I's angles are feasible along this reach
    expected = criterion_one(arm.shoulder, w, arm.shoulder + mouth_target(1.75))
    assert np.allclose(data[:, 1], expected, atol=1e-12)
    assert np.allclose(arm.joint_centres(data[:, 2:9])[2], w, atol=1e-9)


def test_criterion_two_and_combined_with_shoulder_and_elbow_columns(tmp_path, arm, capsys):
    t, w = _reach()
    shoulder = np.array([0.2, -0.1, 1.3])
    phi = np.linspace(-0.3, -0.5, len(t))
    q = arm.inverse(w, phi)
    _, e, wr = arm.joint_centres(q)
    header = ["time"] + [f"{p}_{a}" for p in ("wrist", "shoulder", "elbow") for a in "xyz"]
    rows = np.column_stack([t, shoulder + wr, np.broadcast_to(shoulder, w.shape),
                            shoulder + e])
    src = tmp_path / "in.csv"
    _write(src, header, rows)
    out2 = tmp_path / "two.csv"
    assert main(["swivel", str(src), "--criterion", "two", "-o", str(out2)]) == 0
    _, two = _read(out2)
    assert two[0, 1] == pytest.approx(-0.3, abs=1e-9)  # measured initial swivel
    out3 = tmp_path / "comb.csv"
    assert main(["swivel", str(src), "--criterion", "combined", "--weight", "1.0",
                 "-o", str(out3)]) == 0
    _, comb = _read(out3)
    smoothed = smooth_trajectory(t, w).position
    one = criterion_one(arm.shoulder, smoothed, arm.shoulder + mouth_target(1.75))
    # weight 1: Criterion I on the smoothed wrist that Criterion II used
    assert np.allclose(comb[:, 1], one, atol=1e-12)
    assert np.allclose(arm.joint_centres(comb[:, 2:9])[2], smoothed, atol=1e-9)
    out4 = tmp_path / "fit.csv"
    assert main(["swivel", str(src), "--criterion", "combined", "--fit-weight",
                 "-o", str(out4)]) == 0
    assert "fitted weight" in capsys.readouterr().err


def test_bad_input_exit_code_and_message(tmp_path, capsys):
    t, w = _reach()
    src = tmp_path / "in.csv"
    rows = np.column_stack([t, w])
    rows[5, 0] = rows[4, 0]
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], rows)
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "-o", str(out)]) == 2
    assert "increase strictly" in capsys.readouterr().err
    assert not out.exists()
    _write(src, ["time", "wrist_x", "wrist_y"], rows[:, :3])
    assert main(["swivel", str(src), "-o", str(out)]) == 2
    assert "wrist_z" in capsys.readouterr().err
    gap = [[*r] for r in np.column_stack([t, w]).astype(str)]
    gap[3][2] = ""
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], gap)
    assert main(["swivel", str(src), "-o", str(out)]) == 2
    assert "data row 4" in capsys.readouterr().err
    far = np.column_stack([t, w])
    far[10, 1:] = [0.0, 0.9, 0.0]
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], far)
    assert main(["swivel", str(src), "-o", str(out)]) == 2
    assert "out of reach" in capsys.readouterr().err


def test_moved_rows_are_flagged_and_counted(tmp_path, arm, capsys):
    # the hand up behind the shoulder: Criterion I's angle has no posture inside the
    # limits; the default moves it to the exact nearest feasible angle
    t = np.arange(5) / 100.0
    w = np.array([[-0.237, -0.19, 0.2]] * 3 + [[0.1, 0.35, -0.2]] * 2)
    src = tmp_path / "in.csv"
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], np.column_stack([t, w]))
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "-o", str(out)]) == 0
    assert "3 of 5 row(s) moved" in capsys.readouterr().err
    header, data = _read(out)
    assert data[:, header.index("moved")].tolist() == [1, 1, 1, 0, 0]
    assert arm.within_limits(data[:, 2:9]).all()
    assert np.allclose(arm.joint_centres(data[:, 2:9])[2], w, atol=1e-9)
    ends = arm.feasible_swivel(w[0]).intervals.reshape(-1)
    assert np.min(np.abs(ends - data[0, 1])) < 1e-8  # an end of the exact feasible set
    assert main(["swivel", str(src), "-o", str(out), "--on-infeasible", "raise"]) == 2
    assert "data row 1" in capsys.readouterr().err


def test_unreachable_rows_raise_or_move_onto_the_shell(tmp_path, arm, capsys):
    t, w = _reach()
    w = w.copy()
    w[10] = [0.0, 0.9, 0.0]
    src = tmp_path / "in.csv"
    _write(src, ["time", "wrist_x", "wrist_y", "wrist_z"], np.column_stack([t, w]))
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "-o", str(out)]) == 2
    assert "out of reach" in capsys.readouterr().err
    assert main(["swivel", str(src), "-o", str(out), "--on-unreachable", "nearest"]) == 0
    assert "1 row(s) with the wrist moved" in capsys.readouterr().err
    header, data = _read(out)
    assert data[:, header.index("wrist_moved")].tolist() == [int(k == 10) for k in range(len(t))]
    reached = arm.joint_centres(data[10, 2:9])[2]
    reach = arm.upper_arm_length + arm.forearm_length
    assert np.linalg.norm(reached - arm.shoulder) == pytest.approx(reach, rel=1e-8)
