"""ArmViewer: scene contents against Pinocchio, annotations against geometry, export."""

from __future__ import annotations

import math
import re
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest
import umsgpack

from armposture.exceptions import InputError, ModelError, OptionalDependencyError, ShapeError
from armposture.viz import POSTURE_STYLES, ArmViewer

from ._models import arm_or_model, stand_in_arm_model


@pytest.fixture()
def viewer():
    v = ArmViewer(arm_or_model(), serve=False)
    try:
        yield v
    finally:
        v.close()


def _model(v: ArmViewer) -> pin.Model:
    return v.model


def _random_q(model, rng):
    lo = np.where(np.isfinite(model.lowerPositionLimit), model.lowerPositionLimit, -math.pi)
    hi = np.where(np.isfinite(model.upperPositionLimit), model.upperPositionLimit, math.pi)
    lo, hi = np.maximum(lo, -math.pi), np.minimum(hi, math.pi)
    return lo + (hi - lo) * rng.uniform(0.2, 0.8, size=model.nq)


def _fk_frames(model, q, names):
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    return {n: data.oMf[model.getFrameId(n)].translation.copy() for n in names}


def _node(tree, path):
    for p in path.strip("/").split("/"):
        if p not in tree:
            raise KeyError(path)
        tree = tree[p]
    return tree


def _transform(tree, path) -> np.ndarray:
    data = umsgpack.unpackb(_node(tree, path).transform)
    return np.array(data["matrix"], dtype=float).reshape(4, 4).T


def _world(tree, path) -> np.ndarray:
    """World transform of a scene path: product of the transforms along it."""
    parts = path.strip("/").split("/")
    t = np.eye(4)
    node = tree
    for p in parts:
        node = node[p]
        if node.transform is not None:
            t = t @ np.array(umsgpack.unpackb(node.transform)["matrix"]).reshape(4, 4).T
    return t


def test_recorded_frames_equal_pinocchio_forward_kinematics(viewer):
    rng = np.random.default_rng(7)
    model = _model(viewer)
    for name in ("measured", "criterion_1", "criterion_2", "combined"):
        q = _random_q(model, rng)
        viewer.add_posture(name, q)
        expected = _fk_frames(model, q, viewer.frames)
        for fname in viewer.frames:
            frame = model.frames[model.getFrameId(fname)]
            joint = model.names[frame.parentJoint]
            path = f"meshcat/armposture/postures/{name}/joints/{joint}/frame_{fname}"
            got = _world(viewer.recorder.tree, path)[:3, 3]
            np.testing.assert_allclose(got, expected[fname], atol=1e-12)
        assert set(viewer.frames) == {"shoulder", "elbow", "wrist", "hand"}


def test_links_join_consecutive_joint_origins(viewer):
    model = _model(viewer)
    q = _random_q(model, np.random.default_rng(3))
    viewer.add_posture("measured", q)
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    # every cylinder's two end caps are at the origins of its joint and of its child
    for j in range(1, model.njoints):
        children = [c for c in range(1, model.njoints) if model.parents[c] == j]
        joint_node = f"meshcat/armposture/postures/measured/joints/{model.names[j]}"
        for k, c in enumerate(c for c in children
                              if np.linalg.norm(model.jointPlacements[c].translation) > 1e-6):
            t = _world(viewer.recorder.tree, f"{joint_node}/link_{k}")
            cmd = umsgpack.unpackb(_node(viewer.recorder.tree, f"{joint_node}/link_{k}").object)
            height = cmd["object"]["geometries"][0]["height"]
            ends = [t @ np.array([0, s * height / 2, 0, 1]) for s in (-1, 1)]
            np.testing.assert_allclose(ends[0][:3], data.oMi[j].translation, atol=1e-12)
            np.testing.assert_allclose(ends[1][:3], data.oMi[c].translation, atol=1e-12)


def test_standard_postures_have_distinct_colours_and_labels(viewer):
    model = _model(viewer)
    for name in POSTURE_STYLES:
        viewer.add_posture(name, np.zeros(model.nq) + 0.1)
    colours = {viewer.style(n).colour for n in POSTURE_STYLES}
    assert len(colours) == 4
    labels = [label for label, _ in viewer.legend()]
    assert labels == ["Measured", "Criterion I", "Criterion II", "Combined"]
    # the link material carries the posture's colour
    joint = model.names[model.frames[model.getFrameId("elbow")].parentJoint]
    for name, st in POSTURE_STYLES.items():
        path = f"meshcat/armposture/postures/{name}/joints/{joint}/frame_elbow"
        cmd = umsgpack.unpackb(_node(viewer.recorder.tree, path).object)
        assert cmd["object"]["materials"][0]["color"] == st.colour, name


def _swivel_by_contract(s, e, w, a=(0.0, 0.0, -1.0)):
    n = (w - s) / np.linalg.norm(w - s)
    a = np.asarray(a, float)
    u = a - a.dot(n) * n
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    return math.atan2((e - s).dot(v), (e - s).dot(u)), n, u, v


def test_elbow_circle_and_swivel_sector_match_the_geometry(viewer):
    model = _model(viewer)
    q = _random_q(model, np.random.default_rng(11))
    viewer.add_posture("criterion_1", q, elbow_circle=True)
    phi_drawn = viewer.show_swivel("criterion_1")
    p = _fk_frames(model, q, viewer.frames)
    s, e, w = p["shoulder"], p["elbow"], p["wrist"]
    phi, n, u, v = _swivel_by_contract(s, e, w)
    assert phi_drawn == pytest.approx(phi, abs=1e-9)
    circle = _world(viewer.recorder.tree, "meshcat/armposture/annotations/criterion_1/elbow_circle")
    for t in np.linspace(0, 2 * math.pi, 13):
        point = (circle @ np.array([math.cos(t), math.sin(t), 0.0, 1.0]))[:3]
        # every point of the circle keeps both segment lengths
        assert np.linalg.norm(point - s) == pytest.approx(np.linalg.norm(e - s), abs=1e-9)
        assert np.linalg.norm(point - w) == pytest.approx(np.linalg.norm(w - e), abs=1e-9)
    # phi = 0 of the drawing is the lowest elbow, the drawn angle ends at the elbow
    lowest = (circle @ np.array([1.0, 0.0, 0.0, 1.0]))[:3]
    centre = circle[:3, 3]
    np.testing.assert_allclose((lowest - centre) / np.linalg.norm(lowest - centre), u, atol=1e-9)
    sector = _world(viewer.recorder.tree, "meshcat/armposture/annotations/criterion_1/swivel")
    end = (sector @ np.array([math.cos(phi), math.sin(phi), 0.0, 1.0]))[:3]
    np.testing.assert_allclose(end, e, atol=1e-9)


def test_manipulability_ellipsoid_is_the_svd_of_the_position_jacobian(viewer):
    model = _model(viewer)
    q = _random_q(model, np.random.default_rng(5))
    viewer.add_posture("measured", q)
    scale = 0.3
    u_axes, sigma = viewer.show_manipulability("measured", scale=scale)
    # finite differences of the wrist position, independent of pinocchio's Jacobian
    h = 1e-6
    jac = np.empty((3, model.nq))
    for i in range(model.nq):
        dq = np.zeros(model.nq)
        dq[i] = h
        jac[:, i] = (_fk_frames(model, q + dq, ["wrist"])["wrist"]
                     - _fk_frames(model, q - dq, ["wrist"])["wrist"]) / (2 * h)
    np.testing.assert_allclose(u_axes @ np.diag(sigma**2) @ u_axes.T, jac @ jac.T, atol=1e-7)
    t = _world(viewer.recorder.tree, "meshcat/armposture/annotations/measured/manipulability")
    shape = t[:3, :3]  # maps the unit sphere onto the drawn ellipsoid
    np.testing.assert_allclose(shape @ shape.T, scale**2 * jac @ jac.T, atol=1e-6)
    np.testing.assert_allclose(t[:3, 3], _fk_frames(model, q, ["wrist"])["wrist"], atol=1e-12)


def test_target_is_drawn_where_asked(viewer):
    viewer.add_target([-0.23, 0.08, 0.13])
    t = _transform(viewer.recorder.tree, "meshcat/armposture/targets/mouth")
    np.testing.assert_allclose(t[:3, 3], [-0.23, 0.08, 0.13])
    assert any("mouth" in label for label, _ in viewer.legend())


def test_animation_has_one_key_per_frame_and_ends_at_the_last_posture(viewer):
    model = _model(viewer)
    rng = np.random.default_rng(2)
    q0, q1 = _random_q(model, rng), _random_q(model, rng)
    traj = np.linspace(q0, q1, 9)
    viewer.animate({"measured": traj, "criterion_2": traj[::-1]}, fps=10)
    anim = umsgpack.unpackb(viewer.recorder.tree.animation)["animations"]
    paths = {a["path"]: a["clip"] for a in anim}
    joint = model.names[4]
    clip = paths[f"/meshcat/armposture/postures/measured/joints/{joint}"]
    position = next(t for t in clip["tracks"] if t["name"] == ".position")
    assert [k["time"] for k in position["keys"]] == list(range(9))
    data = model.createData()
    pin.forwardKinematics(model, data, q1)
    np.testing.assert_allclose(position["keys"][-1]["value"], data.oMi[4].translation, atol=1e-12)
    assert clip["fps"] == 10


def test_static_html_is_self_contained(viewer, tmp_path):
    viewer.add_posture("measured", np.zeros(_model(viewer).nq) + 0.2, elbow_circle=True)
    path = viewer.save_html(tmp_path / "scene.html", title="test scene")
    page = path.read_text(encoding="utf-8")
    assert "MeshCat.Viewer" in page and "handle_command_bytearray" in page
    # no script, style or image comes from elsewhere
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "<script src" not in page
    assert len(page) > 500_000  # the three.js bundle is inline


def test_bad_inputs_raise_library_errors(viewer):
    nq = _model(viewer).nq
    with pytest.raises(ShapeError):
        viewer.add_posture("measured", np.zeros(nq + 1))
    with pytest.raises(InputError):
        viewer.add_posture("measured", np.full(nq, np.nan))
    with pytest.raises(ShapeError):
        viewer.add_target([0.0, 1.0])
    with pytest.raises(ShapeError):
        viewer.animate({"a": np.zeros((3, nq)), "b": np.zeros((4, nq))})
    with pytest.raises(ModelError):
        ArmViewer(stand_in_arm_model(), frames=("no_such_frame",), serve=False)
    with pytest.raises(ModelError):
        ArmViewer(object(), serve=False)


def test_generic_model_without_named_frames_draws_joints_only():
    v = ArmViewer(pin.buildSampleModelManipulator(), serve=False)
    v.add_posture("measured", np.full(v.model.nq, 0.3))
    assert v.frames == ()
    with pytest.raises(ModelError):
        v.show_elbow_circle("measured")


def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)


def test_meshcat_is_not_imported_with_the_package():
    r = _run("import sys, armposture, armposture.viz, armposture.report, armposture.cli; "
             "print('meshcat' in sys.modules, 'playwright' in sys.modules)")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["False", "False"]


def test_missing_meshcat_names_the_install_command():
    r = _run("import sys; sys.modules['meshcat'] = None\n"
             "from armposture.viz import ArmViewer\n"
             "from armposture.exceptions import OptionalDependencyError\n"
             "try:\n    ArmViewer(serve=False)\nexcept OptionalDependencyError as e:\n"
             "    print('OK', e)\n")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("OK") and "pip install" in r.stdout
    assert issubclass(OptionalDependencyError, ImportError)


def test_labels_stand_in_a_column_facing_the_camera_each_with_a_line_to_its_elbow():
    """Readable labels: one row per posture, no two on the same spot of the screen."""
    import armposture

    arm = armposture.load_exo_ul7("right")
    wrist = arm.shoulder + np.array([0.15, 0.4, -0.2])
    viewer = ArmViewer(arm, serve=False)
    names = ["measured", "criterion_1", "criterion_2", "combined"]
    for k, name in enumerate(names):  # elbows 10 deg apart: the old labels sat on each other
        viewer.add_posture(name, arm.inverse(wrist, math.radians(-60.0 + 10.0 * k),
                                             limits="ignore"))
    position, target = viewer.camera_for_postures()
    forward = (target - position) / np.linalg.norm(target - position)
    tree = viewer.recorder.tree
    screen = []
    for name in names:
        label = _world(tree, f"meshcat/armposture/postures/{name}/label")
        # the text plane's normal (local z) points back at the camera
        normal = label[:3, 2] / np.linalg.norm(label[:3, 2])
        assert np.dot(normal, -forward) > 0.99, name
        p = label[:3, 3] - position
        screen.append(p - np.dot(p, forward) * forward)  # on the image plane
        # the leader line runs from beside the label to the posture's elbow
        leader = _world(tree, f"meshcat/armposture/postures/{name}/leader")
        elbow = arm.joint_centres(viewer.postures[name])[1]
        np.testing.assert_allclose(leader[:3, 3] + leader[:3, 0], elbow, atol=1e-9)
        assert np.linalg.norm(leader[:3, 3] - label[:3, 3]) < 0.2
    gaps = [np.linalg.norm(a - b) for i, a in enumerate(screen) for b in screen[i + 1:]]
    assert min(gaps) > 0.08  # apart by more than a line of text [m at the target's depth]
    # each still posture says its swivel angle; the axes say their length
    value = umsgpack.unpackb(_node(tree, "meshcat/armposture/postures/criterion_1/label_value")
                             .object)
    texts = re.findall(r'"text": "([^"]+)"', str(value).replace("'", '"'))
    assert texts == ["φ = -50°"], texts
    units = str(umsgpack.unpackb(_node(tree, "meshcat/armposture/axes/units").object))
    assert "10 cm" in units
