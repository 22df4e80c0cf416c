"""The generated URDF: Pinocchio and yourdfpy load it and agree with the DH model."""

from __future__ import annotations

import io
from contextlib import redirect_stdout
from pathlib import Path

import numpy as np
import pytest

from armposture.exceptions import InputError, NonFiniteError
from armposture.model import (
    FRAME_NAMES,
    default_urdf_path,
    exo_ul7_urdf,
    joint_limits,
    segment_inertias,
    write_exo_ul7_urdf,
)
from armposture.model.urdf import matrix_from_rpy, rpy_from_matrix

from . import _helpers as h

pin = pytest.importorskip("pinocchio")
yourdfpy = pytest.importorskip("yourdfpy")

SIDES = ("right", "left")
REPO = Path(__file__).resolve().parents[2]
REGENERATE = (
    "regenerate with: armposture urdf --side right -o urdf/exo_ul7_right.urdf && "
    "armposture urdf --side left -o urdf/exo_ul7_left.urdf"
)
LINKS = ["base_link"] + [f"link{i}" for i in range(1, 8)]


@pytest.fixture(scope="module", params=SIDES)
def arm(request, tmp_path_factory):
    side = request.param
    path = tmp_path_factory.mktemp("urdf") / f"{side}.urdf"
    write_exo_ul7_urdf(path, side)
    model = pin.buildModelFromUrdf(str(path))
    return side, path, model


def test_pinocchio_loads_seven_joints_and_named_frames(arm):
    side, _, model = arm
    assert model.nq == 7 and model.nv == 7
    assert [model.names[i] for i in range(1, 8)] == [f"joint{i}" for i in range(1, 8)]
    for name in (*FRAME_NAMES, *LINKS):
        assert model.existFrame(name), name
    lower, upper = joint_limits(side)
    np.testing.assert_array_equal(model.lowerPositionLimit, lower)
    np.testing.assert_array_equal(model.upperPositionLimit, upper)


def _random_configurations(side: str, n: int, seed: int) -> np.ndarray:
    lower, upper = joint_limits(side)
    return np.random.default_rng(seed).uniform(lower, upper, size=(n, 7))


def test_pinocchio_and_yourdfpy_agree_over_1000_configurations(arm):
    side, path, model = arm
    data = model.createData()
    robot = yourdfpy.URDF.load(str(path), load_meshes=False, build_scene_graph=True)
    assert list(robot.actuated_joint_names) == [f"joint{i}" for i in range(1, 8)]
    frames = (*FRAME_NAMES, *LINKS)
    ids = [model.getFrameId(f) for f in frames]
    worst_pos = worst_rot = 0.0
    for q in _random_configurations(side, 1000, seed=31 if side == "right" else 37):
        pin.framesForwardKinematics(model, data, q)
        robot.update_cfg(q)
        for name, fid in zip(frames, ids, strict=True):
            t_y = robot.get_transform(name, "base_link")
            t_p = data.oMf[fid]
            worst_pos = max(worst_pos, np.abs(t_y[:3, 3] - t_p.translation).max())
            worst_rot = max(worst_rot, np.abs(t_y[:3, :3] - t_p.rotation).max())
    assert worst_pos < 1e-12, worst_pos
    assert worst_rot < 1e-12, worst_rot


def test_independent_dh_product_equals_pinocchio(arm):
    side, _, model = arm
    data = model.createData()
    segs = segment_inertias(75.0, 1.75)
    l1, l2 = segs["upper_arm"].length, segs["forearm"].length
    for q in _random_configurations(side, 300, seed=41):
        pin.framesForwardKinematics(model, data, q)
        ref = h.frames(side, q, l1, l2)
        for i in range(1, 8):
            got = data.oMf[model.getFrameId(f"link{i}")].homogeneous
            np.testing.assert_allclose(got, ref[i], atol=1e-12)
        np.testing.assert_allclose(data.oMf[model.getFrameId("shoulder")].translation, 0.0)
        np.testing.assert_allclose(
            data.oMf[model.getFrameId("elbow")].translation, ref[3][:3, 3], atol=1e-12
        )
        np.testing.assert_allclose(
            data.oMf[model.getFrameId("wrist")].translation, ref[5][:3, 3], atol=1e-12
        )
        np.testing.assert_allclose(
            data.oMf[model.getFrameId("hand")].homogeneous, ref[7], atol=1e-12
        )
        # The elbow and wrist centres are L1 and L2 apart whatever q is.
        e = data.oMf[model.getFrameId("elbow")].translation
        w = data.oMf[model.getFrameId("wrist")].translation
        assert abs(np.linalg.norm(e) - l1) < 1e-12 and abs(np.linalg.norm(w - e) - l2) < 1e-12


def test_zero_posture_in_pinocchio(arm):
    side, _, model = arm
    data = model.createData()
    pin.framesForwardKinematics(model, data, np.zeros(7))
    segs = segment_inertias(75.0, 1.75)
    l1, l2 = segs["upper_arm"].length, segs["forearm"].length
    e = data.oMf[model.getFrameId("elbow")].translation
    w = data.oMf[model.getFrameId("wrist")].translation
    # Rounded printed offsets: 2e-4 rad of direction error at most.
    np.testing.assert_allclose(e, [0, 0, -l1], atol=2e-4 * l1)
    np.testing.assert_allclose(w, [0, 0, -l1 - l2], atol=2e-4 * (l1 + l2))


def test_segment_masses_and_arm_centre_of_mass(arm):
    """Pinocchio's arm CoM at q = 0 equals the de Leva CoMs stacked down the hanging arm."""
    side, _, model = arm
    data = model.createData()
    segs = segment_inertias(75.0, 1.75)
    masses = {i: model.inertias[i].mass for i in range(1, 8)}
    assert masses[3] == pytest.approx(0.0271 * 75.0, rel=1e-12)
    assert masses[4] == pytest.approx(0.0162 * 75.0, rel=1e-12)
    assert masses[7] == pytest.approx(0.0061 * 75.0, rel=1e-12)
    assert masses[1] == masses[2] == masses[5] == masses[6] == 0.0
    l1, l2, lh = (segs[k].length for k in ("upper_arm", "forearm", "hand"))
    heights = [-0.5772 * l1, -l1 - 0.4574 * l2, -l1 - l2 - 0.7900 * lh]
    weights = [0.0271, 0.0162, 0.0061]
    expected_z = np.dot(weights, heights) / sum(weights)
    com = pin.centerOfMass(model, data, np.zeros(7))
    np.testing.assert_allclose(com, [0.0, 0.0, expected_z], atol=2e-4)


def test_link_inertias_are_physical(arm):
    _, _, model = arm
    for i in (3, 4, 7):
        inertia = model.inertias[i].inertia  # about the CoM, in the link frame
        eig = np.linalg.eigvalsh(inertia)
        assert np.all(eig > 0)
        a, b, c = eig
        assert a + b >= c and a + c >= b and b + c >= a


def test_principal_axes_are_anatomical_at_zero(arm):
    """At q = 0 the link inertias, seen in the base frame, have the anatomical axes.

    x (mediolateral): transverse moment, y (anteroposterior): sagittal, z (along the
    hanging arm): longitudinal; the hand's palm faces medially at q = 0, so its two
    transverse moments are swapped (sagittal about x, transverse about y).
    """
    side, _, model = arm
    data = model.createData()
    pin.framesForwardKinematics(model, data, np.zeros(7))
    segs = segment_inertias(75.0, 1.75)
    for link, name in ((3, "upper_arm"), (4, "forearm"), (7, "hand")):
        rot = data.oMf[model.getFrameId(f"link{link}")].rotation
        in_base = rot @ model.inertias[link].inertia @ rot.T
        s = segs[name]
        if name == "hand":
            expected = np.diag([s.inertia_sagittal, s.inertia_transverse, s.inertia_longitudinal])
        else:
            expected = np.diag([s.inertia_transverse, s.inertia_sagittal, s.inertia_longitudinal])
        # The links are aligned with the base axes to ~1e-4 rad at q = 0.
        np.testing.assert_allclose(in_base, expected, atol=1e-3 * expected.max())


def test_gravity_torque_of_horizontal_forearm_is_m_g_r(arm):
    """Elbow flexed 90 deg, upper arm hanging: the elbow holds forearm + hand horizontally."""
    side, _, model = arm
    data = model.createData()
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    segs = segment_inertias(75.0, 1.75)
    q = np.zeros(7)
    q[3] = np.pi / 2
    tau = pin.computeGeneralizedGravity(model, data, q)
    fa, ha = segs["forearm"], segs["hand"]
    moment = 9.81 * (fa.mass * fa.com_distance + ha.mass * (fa.length + ha.com_distance))
    # Gravity pulls the forearm down, i.e. toward q4 < 0: generalized gravity
    # (torque needed to hold) is +moment (rounded offsets: 1e-3 relative).
    assert tau[3] == pytest.approx(moment, rel=1e-3)


def test_hand_distal_axis_points_down_at_zero(arm):
    side, _, model = arm
    from armposture.model import hand_distal_axis

    data = model.createData()
    pin.framesForwardKinematics(model, data, np.zeros(7))
    rot = data.oMf[model.getFrameId("hand")].rotation
    np.testing.assert_allclose(rot @ hand_distal_axis(side), [0, 0, -1], atol=2e-4)


@pytest.mark.parametrize("side", SIDES)
def test_committed_files_equal_generator(side):
    committed = REPO / "urdf" / f"exo_ul7_{side}.urdf"
    assert committed.is_file(), f"{committed} is missing; {REGENERATE}"
    assert committed.read_text(encoding="utf-8") == exo_ul7_urdf(side), (
        f"{committed} differs from exo_ul7_urdf({side!r}); {REGENERATE}"
    )
    assert default_urdf_path(side).read_text(encoding="utf-8") == committed.read_text(
        encoding="utf-8"
    )


def test_generator_is_deterministic_and_floats_round_trip():
    a = exo_ul7_urdf("left", body_mass=61.3, height=1.62, sex="female")
    b = exo_ul7_urdf("left", body_mass=61.3, height=1.62, sex="female")
    assert a == b
    assert a != exo_ul7_urdf("left", body_mass=61.3, height=1.63, sex="female")


def test_explicit_segment_lengths_override_height(tmp_path):
    path = write_exo_ul7_urdf(
        tmp_path / "custom.urdf", "right", height=1.60, upper_arm_length=0.31, forearm_length=0.27
    )
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    q = _random_configurations("right", 1, seed=47)[0]
    pin.framesForwardKinematics(model, data, q)
    e = data.oMf[model.getFrameId("elbow")].translation
    w = data.oMf[model.getFrameId("wrist")].translation
    assert np.linalg.norm(e) == pytest.approx(0.31, abs=1e-14)
    assert np.linalg.norm(w - e) == pytest.approx(0.27, abs=1e-14)


def test_rpy_round_trip_including_gimbal_lock():
    rng = np.random.default_rng(43)
    cases = [rng.uniform(-np.pi, np.pi, 3) for _ in range(200)]
    cases += [np.array([0.3, np.pi / 2, -1.1]), np.array([0.3, -np.pi / 2, 2.0])]
    for rpy in cases:
        rot = matrix_from_rpy(rpy)
        np.testing.assert_allclose(matrix_from_rpy(rpy_from_matrix(rot)), rot, atol=1e-15)
        # URDF's rpy convention: Rz(yaw) Ry(pitch) Rx(roll).
        ref = h.rz(rpy[2]) @ h.ry(rpy[1]) @ h.rx(rpy[0])
        np.testing.assert_allclose(rot, ref[:3, :3], atol=1e-15)


def test_write_is_atomic_and_returns_path(tmp_path):
    out = write_exo_ul7_urdf(tmp_path / "sub" / "arm.urdf", "left", body_mass=80.0)
    assert out.read_text(encoding="utf-8") == exo_ul7_urdf("left", body_mass=80.0)
    assert [p.name for p in out.parent.iterdir()] == ["arm.urdf"]


def test_cli_writes_file_and_stdout(tmp_path):
    from armposture.cli import main

    out = tmp_path / "left.urdf"
    code = main(["urdf", "--side", "left", "--mass", "68", "--height", "1.70", "-o", str(out)])
    assert code == 0
    assert out.read_text(encoding="utf-8") == exo_ul7_urdf("left", body_mass=68.0, height=1.70)
    buf = io.StringIO()
    with redirect_stdout(buf):
        code = main(
            ["urdf", "--side", "right", "--upper-arm", "0.3", "--forearm", "0.25", "-o", "-"]
        )
    assert code == 0
    assert buf.getvalue() == exo_ul7_urdf("right", upper_arm_length=0.3, forearm_length=0.25)


def test_cli_bad_mass_is_a_one_line_error(tmp_path, capsys):
    from armposture.cli import main

    out = tmp_path / "x.urdf"
    assert main(["urdf", "--mass", "-5", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--mass must be > 0" in err and "-5" in err  # the flag, not the Python name
    assert not out.exists()


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"body_mass": float("nan")}, NonFiniteError, "body_mass"),
        ({"body_mass": 0.0}, InputError, "body_mass"),
        ({"height": 175.0}, InputError, "height"),
        ({"height": -1.0}, InputError, "height"),
        ({"upper_arm_length": 0.0}, InputError, "upper_arm_length"),
        ({"forearm_length": float("inf")}, NonFiniteError, "forearm_length"),
        ({"forearm_length": 27.0}, InputError, "forearm_length"),
        ({"sex": "m"}, InputError, "sex"),
    ],
)
def test_generator_rejects_bad_inputs(kwargs, error, match):
    with pytest.raises(error, match=match):
        exo_ul7_urdf("right", **kwargs)


def test_generator_rejects_bad_side():
    with pytest.raises(InputError, match="side"):
        exo_ul7_urdf("middle")


def test_default_path_is_found_in_a_wheel_layout_and_in_a_checkout(tmp_path):
    from armposture.model.urdf import _urdf_candidates

    wheel_pkg = tmp_path / "site-packages" / "armposture"
    checkout_pkg = tmp_path / "repo" / "src" / "armposture"
    wheel_file, _ = _urdf_candidates(wheel_pkg, "exo_ul7_left.urdf")
    _, checkout_file = _urdf_candidates(checkout_pkg, "exo_ul7_left.urdf")
    assert wheel_file == tmp_path / "site-packages" / "armposture" / "_data" / "urdf" / (
        "exo_ul7_left.urdf"
    )
    assert checkout_file == tmp_path / "repo" / "urdf" / "exo_ul7_left.urdf"
    # ... and that wheel folder is where pyproject.toml puts <repo>/urdf.
    import tomllib

    config = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    force = config["tool"]["hatch"]["build"]["targets"]["wheel"]["force-include"]
    assert force["urdf"] == "armposture/_data/urdf"
    # In this checkout, the committed file is the one found.
    assert default_urdf_path("left") == REPO / "urdf" / "exo_ul7_left.urdf"
