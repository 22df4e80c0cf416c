"""The viewer in headless Chromium: the three.js arm equals Pinocchio's forward kinematics."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from armposture.viz import ArmViewer
from armposture.viz.browser import image_spread, scene_world_positions
from viz._models import arm_or_model  # tests/ is on sys.path (rootdir packages)

pytestmark = pytest.mark.browser

TARGET = (-0.23, 0.08, 0.13)


def _postures(model, seed=4):
    rng = np.random.default_rng(seed)
    lo = np.maximum(np.where(np.isfinite(model.lowerPositionLimit), model.lowerPositionLimit,
                             -math.pi), -math.pi)
    hi = np.minimum(np.where(np.isfinite(model.upperPositionLimit), model.upperPositionLimit,
                             math.pi), math.pi)
    names = ("measured", "criterion_1", "criterion_2", "combined")
    return {n: lo + (hi - lo) * rng.uniform(0.25, 0.75, model.nq) for n in names}


def _expected(model, postures, frames):
    """Frame positions from Pinocchio directly (not through the viewer)."""
    data = model.createData()
    out = {}
    for name, q in postures.items():
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        for f in frames:
            out[f"{name}/{f}"] = data.oMf[model.getFrameId(f)].translation.copy()
    return out


def _paths(model, postures, frames):
    paths = {}
    for name in postures:
        for f in frames:
            joint = model.names[model.frames[model.getFrameId(f)].parentJoint]
            paths[f"{name}/{f}"] = ["meshcat", "armposture", "postures", name, "joints",
                                    joint, f"frame_{f}"]
    paths["target"] = ["meshcat", "armposture", "targets", "mouth", "sphere"]
    return paths


def _read_scene(page, paths, timeout_s=30.0):
    """Poll until every object is drawn and the target (sent last) is in place."""
    deadline = page.evaluate("Date.now()") + 1000 * timeout_s
    while True:
        got = scene_world_positions(page, paths)
        ready = all(v is not None for v in got.values()) and np.allclose(
            got["target"], TARGET, atol=1e-9)
        if ready or page.evaluate("Date.now()") > deadline:
            return got
        page.wait_for_timeout(100)


def _build(viewer, postures):
    for name, q in postures.items():
        viewer.add_posture(name, q, elbow_circle=True, swivel=name == "measured")
    viewer.show_manipulability("measured")
    viewer.add_target(TARGET)  # last: the page has everything once it is there


def _check(page, model, postures, frames, tmp_path, name):
    got = _read_scene(page, _paths(model, postures, frames))
    expected = _expected(model, postures, frames)
    assert set(frames) == {"shoulder", "elbow", "wrist", "hand"}
    for key, value in expected.items():
        assert got[key] is not None, f"{key} not drawn"
        np.testing.assert_allclose(got[key], value, atol=1e-6, err_msg=key)
    png = page.screenshot(path=str(tmp_path / f"{name}.png"))
    std, colours = image_spread(png)
    assert std > 5 and colours > 50, f"screenshot looks blank (std {std:.1f}, {colours} colours)"


def test_live_viewer_arm_equals_pinocchio_forward_kinematics(page, tmp_path):
    viewer = ArmViewer(arm_or_model())
    try:
        postures = _postures(viewer.model)
        _build(viewer, postures)
        assert viewer.url.startswith("http://127.0.0.1:")
        page.goto(viewer.url)
        _check(page, viewer.model, postures, viewer.frames, tmp_path, "live")
        # a posture moved after the page connected is moved in the page too
        moved = {"criterion_2": postures["criterion_2"] + 0.2}
        viewer.add_posture("criterion_2", moved["criterion_2"])
        viewer.add_target(TARGET)
        expected = _expected(viewer.model, moved, viewer.frames)
        paths = {k: v for k, v in _paths(viewer.model, moved, viewer.frames).items()
                 if k != "target"}
        for _ in range(300):
            got = scene_world_positions(page, paths)
            if all(np.allclose(got[k], expected[k], atol=1e-6) for k in expected):
                break
            page.wait_for_timeout(100)
        for k in expected:
            np.testing.assert_allclose(got[k], expected[k], atol=1e-6, err_msg=k)
    finally:
        viewer.close()


def test_offline_export_arm_equals_pinocchio_forward_kinematics(page, tmp_path):
    viewer = ArmViewer(arm_or_model(), serve=False)
    postures = _postures(viewer.model, seed=9)
    _build(viewer, postures)
    path = viewer.save_html(tmp_path / "scene.html", title="browser test")
    blocked = []
    page.route("http*://**", lambda route: (blocked.append(route.request.url), route.abort()))
    try:
        page.goto(path.as_uri())
        page.wait_for_function("window.armposture_scene_ready === true", timeout=30000)
        _check(page, viewer.model, postures, viewer.frames, tmp_path, "offline")
    finally:
        page.unroute("http*://**")
    assert blocked == [], f"the offline page asked the network for {blocked}"
    legend = page.inner_text("#armposture-legend")
    for label in ("Measured", "Criterion I", "Criterion II", "Combined"):
        assert label in legend
