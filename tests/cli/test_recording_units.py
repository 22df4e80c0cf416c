"""A recording read in the wrong length unit is refused with the flag that fixes it.

Found by a reviewer: ``armposture reaching --recording markers_analogs.c3d --units m``
(a C3D in millimetres) analysed a 282 m upper arm, printed Criterion I errors of
90 deg, wrote its outputs and exited 0 (only Criterion II noticed, in a note).
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from armposture.cli import main
from armposture.exceptions import InputError
from armposture.studies.mocap import check_segment_units

BOX = "pyomeca/markers_analogs.c3d"


def _analysis(upper_arm: float, forearm: float = 0.27) -> SimpleNamespace:
    return SimpleNamespace(segments={"upper_arm": SimpleNamespace(mean=upper_arm),
                                     "forearm": SimpleNamespace(mean=forearm)})


def test_plausible_arms_pass():
    check_segment_units(_analysis(0.28), "trial.c3d")
    check_segment_units(_analysis(0.12, 0.55), "trial.c3d")
    check_segment_units(_analysis(float("nan")), "trial.c3d")  # no frame: reported elsewhere


@pytest.mark.parametrize("upper_arm, forearm, hint", [
    (282.5, 262.5, "millimetres read as metres: pass units='mm'"),
    (0.28, 270.0, "millimetres read as metres: pass units='mm'"),
    (0.00028, 0.00027, "metres read as millimetres: pass units='m'"),
    (5.0, 0.27, "Check the file's length unit and the marker map"),
])
def test_implausible_arms_are_refused_with_a_unit_hint(upper_arm, forearm, hint):
    with pytest.raises(InputError, match="outside the range of human arms") as info:
        check_segment_units(_analysis(upper_arm, forearm), "/data/trial.c3d")
    assert hint in str(info.value) and "trial.c3d" in str(info.value)
    assert info.value.argument == "units"


def test_cli_names_the_units_flag_and_writes_nothing(shared_data, tmp_path, capsys):
    out = tmp_path / "box"
    code = main(["reaching", "-o", str(out), "--quick", "--no-criterion-two",
                 "--recording", str(shared_data / BOX), "--units", "m"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "upper arm length 282" in err and "give --units mm" in err, err
    assert "units='" not in err  # the flag, not the Python argument
    assert not out.exists()
    # the file's own unit (POINT:UNITS mm) still works
    assert main(["reaching", "-o", str(out), "--quick", "--no-criterion-two",
                 "--recording", str(shared_data / BOX)]) == 0
