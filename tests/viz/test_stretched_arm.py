"""A stretched arm (q = 0: hanging straight down, the EXO-UL7's rest posture) can be
drawn: its swivel angle is undefined, so its label says so and no sector is drawn, and
its elbow circle is a point. A reviewer found ``armposture view --q-deg 0 0 0 0 0 0 0``
refused with "the swivel angle is undefined to flag such samples instead of raising"
(the Python-only remedy cut out of the middle of the sentence)."""

from __future__ import annotations

import numpy as np
import pytest

from armposture.cli import cli_message, main
from armposture.exceptions import SingularConfigurationError

pytest.importorskip("meshcat")


def test_the_viewer_draws_a_stretched_arm_and_says_its_angle_is_undefined():
    import armposture
    from armposture.viz import ArmViewer

    viewer = ArmViewer(armposture.load_exo_ul7("right"), serve=False)
    viewer.add_posture("measured", np.zeros(7), elbow_circle=True, swivel=True)
    assert viewer._value_text("measured", np.zeros(7)) == "φ undefined"
    q = np.zeros(7)
    q[3] = 0.5
    viewer.add_posture("criterion_1", q, elbow_circle=True, swivel=True)
    assert viewer._value_text("criterion_1", q).startswith("φ = ")
    # an animation that starts stretched
    frames = np.zeros((3, 7))
    frames[:, 3] = [0.0, 0.1, 0.2]
    viewer.animate({"combined": frames}, fps=30)


@pytest.mark.parametrize("rows", [[[0] * 7], [[0, 0, 0, a, 0, 0, 0] for a in (0, 0.1, 0.2)],
                                  [[0, 0, 0, a, 0, 0, 0] for a in (0.2, 0.1, 0)]])
def test_view_exports_stretched_postures(tmp_path, capsys, rows):
    src = tmp_path / "q.csv"
    src.write_text("q1,q2,q3,q4,q5,q6,q7\n" + "".join(",".join(map(str, r)) + "\n"
                                                      for r in rows), encoding="utf-8")
    out = tmp_path / "v.html"
    assert main(["view", "--csv", str(src), "--export", str(out)]) == 0, capsys.readouterr()
    assert out.stat().st_size > 100_000
    assert main(["view", "--q-deg", *["0"] * 7, "--export", str(out)]) == 0


def test_a_python_remedy_is_cut_with_what_it_is_for():
    exc = SingularConfigurationError(
        "the elbow lies on the shoulder-wrist axis (stretched arm): the swivel angle is "
        "undefined; pass return_degenerate=True to flag such samples instead of raising.")
    assert cli_message(exc) == ("the elbow lies on the shoulder-wrist axis (stretched arm): "
                                "the swivel angle is undefined.")
