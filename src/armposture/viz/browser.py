"""Headless Chromium (Debian's package) driven by playwright: screenshots and scene reads.

Used by the browser tests and by ``experiments/screenshots.py``. It never downloads a
browser: it drives the system Chromium (``/usr/bin/chromium`` from Debian's
``chromium`` package, or ``ARMPOSTURE_CHROMIUM``) through playwright's Python
package.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from ..exceptions import OptionalDependencyError

__all__ = [
    "CHROMIUM_FLAGS",
    "chromium_executable",
    "headless_page",
    "scene_world_positions",
    "image_spread",
]

#: Flags that work on these machines (no GPU, no sandbox as root, closed network).
CHROMIUM_FLAGS: tuple[str, ...] = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-dev-shm-usage",  # containers often have a small /dev/shm
)

_CANDIDATES = ("/usr/bin/chromium", "/usr/bin/chromium-browser")


def chromium_executable() -> str | None:
    """Path of the system Chromium, or None when it is not installed."""
    env = os.environ.get("ARMPOSTURE_CHROMIUM")
    if env:
        return env if Path(env).exists() else None
    for candidate in _CANDIDATES:
        if Path(candidate).exists():
            return candidate
    found = shutil.which("chromium")
    return found


@contextlib.contextmanager
def headless_page(width: int = 1000, height: int = 700) -> Iterator[Any]:
    """A playwright page in a fresh headless Chromium profile; closed on exit.

    Args:
        width: viewport width [px].
        height: viewport height [px].

    Yields:
        ``playwright.sync_api.Page``.

    Raises:
        OptionalDependencyError: playwright or Chromium is missing (the message names
            the install command).
    """
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:
        raise OptionalDependencyError(
            "the browser tools need playwright's Python package: `pip install playwright` "
            "(no browser download: it drives Debian's chromium)"
        ) from exc
    executable = chromium_executable()
    if executable is None:
        raise OptionalDependencyError(
            "Chromium is not installed: `apt-get install chromium` (Debian's package)"
        )
    profile = tempfile.mkdtemp(prefix="armposture-chromium-")
    try:
        with sync_playwright() as pw:
            context = pw.chromium.launch_persistent_context(
                profile,
                executable_path=executable,
                headless=True,
                args=list(CHROMIUM_FLAGS),
                viewport={"width": width, "height": height},
            )
            try:
                page = context.new_page()
                yield page
            finally:
                context.close()
    finally:
        shutil.rmtree(profile, ignore_errors=True)


_POSITIONS_JS = """
(request) => {
  const root = viewer.scene_tree.find(["meshcat"]).object;
  viewer.scene.updateMatrixWorld(true);
  const inverse = root.matrixWorld.clone().invert();
  const out = {};
  for (const [key, path] of Object.entries(request)) {
    let node = viewer.scene_tree;
    let ok = true;
    for (const part of path) {
      if (!(part in node.children)) { ok = false; break; }
      node = node.children[part];
    }
    let drawn = false;  // the node's object is the mesh, or holds it (live viewer)
    if (ok) node.object.traverse((o) => { if (o.type === "Mesh") drawn = true; });
    if (!drawn) { out[key] = null; continue; }
    const m = inverse.clone().multiply(node.object.matrixWorld).elements;
    out[key] = [m[12], m[13], m[14]];
  }
  return out;
}
"""


def scene_world_positions(page: Any, paths: dict[str, Sequence[str]]) -> dict[str, Any]:
    """World positions of three.js objects of a meshcat page, in meshcat's frame.

    Reads ``viewer.scene_tree`` of the page (meshcat exposes ``viewer`` on
    ``window``), updates the world matrices and returns the translation of each
    object's ``matrixWorld`` relative to the ``/meshcat`` node (meshcat turns its
    scene to z up; positions come back in the frame the Python side used).

    Args:
        page: a playwright page showing a meshcat viewer.
        paths: key to scene path below the root, for example
            ``["meshcat", "armposture", "postures", "measured", "joints", "q4",
            "frame_elbow"]``.

    Returns:
        Key to ``[x, y, z]`` [m], or None where the object is missing or holds no mesh yet.
    """
    return page.evaluate(_POSITIONS_JS, {k: list(v) for k, v in paths.items()})


def image_spread(png: bytes) -> tuple[float, int]:
    """How far an image is from blank: grey-level standard deviation and colour count.

    Args:
        png: PNG bytes.

    Returns:
        ``(std, colours)``: standard deviation of the grey levels (0-255) and the
        number of distinct RGB colours.
    """
    import io

    from PIL import Image, ImageStat

    image = Image.open(io.BytesIO(png)).convert("RGB")
    std = float(ImageStat.Stat(image.convert("L")).stddev[0])
    colours = image.getcolors(maxcolors=1 << 24)
    return std, len(colours) if colours else 1 << 24
