"""The report in headless Chromium: every figure loads, the 3D view equals Pinocchio FK."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from armposture.report import Comparison, Section
from armposture.report.reproduce import _default_scenes, reproduce
from armposture.viz.browser import image_spread, scene_world_positions

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]


def _study(out_dir: Path, *, quick: bool, progress=None) -> Section:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = []
    for k in range(2):
        fig, ax = plt.subplots(figsize=(4, 3))
        ax.plot(np.arange(10), np.arange(10) ** (k + 1), "o-")
        ax.set_title(f"figure {k}")
        path = out_dir / f"fig{k}.png"
        fig.savefig(path)
        plt.close(fig)
        figures.append((path, f"caption {k}"))
    return Section("demo", "Demo study", "two figures", figures=figures,
                   comparisons=[Comparison("x", 1.0, "< 2", "deg")])


def test_report_shows_every_figure_and_the_3d_scene(page, tmp_path):
    report = reproduce(tmp_path / "report", quick=True, show_progress=False,
                       studies={"demo": _study, "missing": "armposture._nope"})
    page.goto(report.index.as_uri())
    page.wait_for_load_state("load")
    images = page.evaluate("""() => Array.from(document.images).map(
        (im) => [im.getAttribute('src'), im.complete && im.naturalWidth > 0])""")
    assert images == [["demo/fig0.png", True], ["demo/fig1.png", True]]
    assert page.evaluate("document.querySelector('meta[name=armposture-report]').content") \
        == "complete"
    png = page.screenshot(path=str(tmp_path / "report.png"))
    std, colours = image_spread(png)
    assert std > 5 and colours > 50, (std, colours)
    # the still Criterion I view: the arm as drawn equals Pinocchio's FK
    from armposture import load_exo_ul7

    scene = next(sc for sc in _default_scenes(True)
                 if all(np.ndim(q) == 1 for q in sc.postures.values()))
    iframe = page.query_selector(f'iframe.scene[title="{scene.title}"]')
    iframe.scroll_into_view_if_needed()
    frame = iframe.content_frame()
    frame.wait_for_function("window.armposture_scene_ready === true", timeout=30000)
    arm = scene.arm if scene.arm is not None else load_exo_ul7(scene.side)
    q = scene.postures["criterion_1"]
    data = arm.model.createData()
    pin.forwardKinematics(arm.model, data, q)
    pin.updateFramePlacements(arm.model, data)
    paths = {}
    for f in ("shoulder", "elbow", "wrist", "hand"):
        joint = arm.model.names[arm.model.frames[arm.model.getFrameId(f)].parentJoint]
        paths[f] = ["meshcat", "armposture", "postures", "criterion_1", "joints", joint,
                    f"frame_{f}"]
    got = scene_world_positions(frame, paths)
    for f in paths:
        np.testing.assert_allclose(got[f], data.oMf[arm.model.getFrameId(f)].translation,
                                   atol=1e-6, err_msg=f)
    # every 3D view of the report is there, the simulated trial with all four estimates
    titles = page.eval_on_selector_all("iframe.scene", "els => els.map(e => e.title)")
    assert scene.title in titles and len(titles) >= 2
    shot = iframe.screenshot()
    assert image_spread(shot)[0] > 5


def test_screenshots_experiment_writes_small_pngs(page, tmp_path):
    spec = importlib.util.spec_from_file_location("screenshots",
                                                  ROOT / "experiments" / "screenshots.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    written = module.main(["--out-dir", str(tmp_path), "--skip-report"], page=page)
    png = written["viewer"].read_bytes()
    assert 5_000 < len(png) < 300_000
    assert image_spread(png)[0] > 5
