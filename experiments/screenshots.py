"""The README screenshots: ``docs/images/viewer.png`` and ``docs/images/report.png``.

Drives Debian's Chromium headless through playwright (no browser download):

* ``viewer.png``: the offline meshcat page of one wrist position, with the Criterion I
  posture toward the mouth, the lowest elbow (phi = 0) and a laterally raised elbow,
  their elbow circle, the swivel angle and the manipulability ellipsoid;
* ``report.png``: the top of ``index.html`` of ``armposture reproduce --quick``.

The PNGs are reduced to 256 colours to stay small (< 300 KB).

    python experiments/screenshots.py                 # writes docs/images/*.png
"""

from __future__ import annotations

import argparse
import io
import math
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _small_png(png: bytes, path: Path, crop_height: int | None = None) -> Path:
    from PIL import Image

    from armposture.io_utils import atomic_write_bytes

    image = Image.open(io.BytesIO(png)).convert("RGB")
    if crop_height is not None and image.height > crop_height:
        image = image.crop((0, 0, image.width, crop_height))
    buffer = io.BytesIO()
    image.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(buffer, "PNG",
                                                                     optimize=True)
    atomic_write_bytes(path, buffer.getvalue())
    return path


def viewer_scene(path: Path) -> Path:
    """Write the offline page shown in ``viewer.png``."""
    from armposture import load_exo_ul7
    from armposture.criteria import criterion_one, mouth_target
    from armposture.viz import ArmViewer, PostureStyle

    arm = load_exo_ul7("right")
    mouth = arm.shoulder + mouth_target(1.75, "right")
    reach = arm.upper_arm_length + arm.forearm_length
    wrist = arm.shoulder + 0.8 * reach * np.array([0.3, 0.8, -0.52]) / np.linalg.norm(
        [0.3, 0.8, -0.52])
    phi = float(criterion_one(arm.shoulder, wrist, mouth))
    viewer = ArmViewer(arm, serve=False)
    viewer.add_posture("lowest_elbow", arm.inverse(wrist, 0.0, limits="ignore"),
                       style=PostureStyle("lowest elbow (phi = 0)", 0x3C3C3C))
    viewer.add_posture("criterion_1", arm.inverse(wrist, phi, limits="ignore"),
                       elbow_circle=True, swivel=True, manipulability=True)
    viewer.add_posture("raised", arm.inverse(wrist, math.radians(-110), limits="ignore"),
                       style=PostureStyle("elbow raised (phi = -110 deg)", 0xFF7F0E))
    viewer.add_target(mouth)
    return viewer.save_html(
        path, title="armposture view: EXO-UL7 right arm",
        caption=f"Criterion I swivel angle {math.degrees(phi):.0f} deg toward the mouth; "
        "elbow circle, swivel sector and manipulability ellipsoid")


def main(argv=None, page=None):
    """Write the screenshots; ``page`` reuses an open playwright page (tests)."""
    import contextlib

    from armposture.viz.browser import headless_page, image_spread

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out-dir", type=Path, default=ROOT / "docs" / "images")
    parser.add_argument("--skip-report", action="store_true")
    args = parser.parse_args(argv)
    written = {}
    browser = contextlib.nullcontext(page) if page is not None else headless_page(900, 560)
    with tempfile.TemporaryDirectory() as tmp, browser as page:
        page.set_viewport_size({"width": 900, "height": 560})
        scene = viewer_scene(Path(tmp) / "viewer.html")
        page.goto(scene.as_uri())
        page.wait_for_function("window.armposture_scene_ready === true")
        page.wait_for_timeout(800)
        png = page.screenshot()
        written["viewer"] = _small_png(png, args.out_dir / "viewer.png")
        if not args.skip_report:
            from armposture.report.reproduce import reproduce

            report = reproduce(Path(tmp) / "report", quick=True, show_progress=False,
                               command="armposture reproduce --quick")
            page.set_viewport_size({"width": 1100, "height": 1300})
            page.goto(report.index.as_uri())
            page.wait_for_timeout(1500)
            png = page.screenshot()
            written["report"] = _small_png(png, args.out_dir / "report.png")
    for name, path in written.items():
        std, colours = image_spread(path.read_bytes())
        print(f"{name}: {path} ({path.stat().st_size // 1024} KB, grey std {std:.0f})")
    return written


if __name__ == "__main__":
    main()
