"""Browser fixtures: Debian's Chromium driven by playwright (never a downloaded browser)."""

from __future__ import annotations

import pytest

from armposture.viz.browser import chromium_executable, headless_page


@pytest.fixture(scope="session")
def page():
    """One headless Chromium page (fresh profile) for the browser tests; closed after."""
    if chromium_executable() is None:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium); "
                    "the browser tests need /usr/bin/chromium")
    # playwright is a dev dependency: if it is missing the test errors, it does not skip
    with headless_page(1000, 700) as p:
        yield p
