"""The offline page's caption reads as sentences: the scene's own caption and the note
on the axes were joined with a space only ("... the elbow follows Criterion I Axes: the
base-frame directions ..."), found by a reviewer on the quick report's 3D views."""

from __future__ import annotations

import numpy as np
import pytest

from armposture.viz.viewer import AXES_NOTE, join_sentences


def test_join_sentences_adds_the_missing_full_stop():
    assert join_sentences("the elbow follows Criterion I", "Axes: x right.") == (
        "the elbow follows Criterion I. Axes: x right.")
    assert join_sentences("Done.", "Next") == "Done. Next"
    assert join_sentences("  ", "only one") == "only one"
    assert join_sentences("", "") == ""
    assert join_sentences("(target 33 to 25)", "Axes") == "(target 33 to 25). Axes"


def test_the_page_caption_has_a_full_stop_before_the_axes_note(tmp_path):
    pytest.importorskip("meshcat")
    import armposture
    from armposture.viz import ArmViewer

    viewer = ArmViewer(armposture.load_exo_ul7("right"))
    viewer.add_posture("criterion_1", np.radians([30, -20, 10, 70, 0, 0, 0]))
    page = viewer.static_html(title="t", caption="the elbow follows Criterion I")
    assert "the elbow follows Criterion I. " + AXES_NOTE.split(";")[0] in page
    assert "Criterion I Axes" not in page
