"""Errors name the flag that fixes them and hint at the likely unit mistake."""

from __future__ import annotations

import argparse
import re

import pytest

from armposture.cli import cli_message, main, unit_hint
from armposture.exceptions import JointLimitError, TrajectoryError, UnreachableError

from ._helpers import reach, wrist_csv, write_csv


def error_of(capsys, argv) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("criterion, extra", [("one", []), ("two", []),
                                              ("two", ["--initial-swivel-deg", "0"]),
                                              ("combined", [])])
def test_a_trajectory_in_millimetres_gets_the_unit_hint(tmp_path, capsys, criterion, extra):
    t, w = reach()
    src = wrist_csv(tmp_path / "mm.csv", t, 1000.0 * w)
    err = error_of(capsys, ["swivel", str(src), "--criterion", criterion, *extra,
                            "-o", str(tmp_path / "o.csv")])
    assert "millimetres" in err and "divide them by 1000" in err, err
    assert "data row 1" in err


def test_a_trajectory_in_centimetres_gets_the_centimetre_hint(tmp_path, capsys):
    t, w = reach()
    src = wrist_csv(tmp_path / "cm.csv", t, 100.0 * w)
    err = error_of(capsys, ["swivel", str(src), "-o", str(tmp_path / "o.csv")])
    assert "centimetres" in err and "divide them by 100." in err, err


def test_a_wrist_just_out_of_reach_gets_no_unit_hint(tmp_path, capsys):
    t, w = reach()
    w[10] = [0.45, 0.45, 0.0]  # 0.64 m: out of reach, but metres
    src = wrist_csv(tmp_path / "far.csv", t, w)
    err = error_of(capsys, ["swivel", str(src), "-o", str(tmp_path / "o.csv")])
    assert "out of reach" in err and "Hint" not in err


def test_unit_hint_for_joint_angles_in_degrees_read_as_radians():
    exc = JointLimitError("joint4 = 160 rad outside its limits", value=160.0, lower=0.0,
                          upper=2.4)
    assert "degrees" in unit_hint(exc) and "q1_deg" in unit_hint(exc)
    assert unit_hint(JointLimitError("joint4 outside", value=2.6, lower=0.0, upper=2.4)) == ""
    assert "millimetres" in unit_hint(UnreachableError("far", value=400.0, lower=0.01,
                                                       upper=0.55))


def test_view_within_limits_with_degrees_in_radian_columns_hints_at_degrees(tmp_path, capsys):
    src = write_csv(tmp_path / "q.csv", [f"q{i}" for i in range(1, 8)],
                    [[10, -20, 30, 160, 0, 0, 0]])  # degrees under the radian columns
    err = error_of(capsys, ["view", "--csv", str(src), "--within-limits",
                            "--export", str(tmp_path / "v.html")])
    assert "degrees" in err and "q1_deg" in err, err


def test_a_short_trajectory_names_the_window_flag_and_that_flag_fixes_it(tmp_path, capsys):
    t, w = reach(n=8)
    src = wrist_csv(tmp_path / "short.csv", t, w)
    out = tmp_path / "o.csv"
    err = error_of(capsys, ["swivel", str(src), "--criterion", "two", "-o", str(out)])
    assert "--window-s" in err, err
    # the flag the message names: 0.05 s at 100 Hz is 5 samples, fewer than the 8 rows
    assert main(["swivel", str(src), "--criterion", "two", "--window-s", "0.05",
                 "-o", str(out)]) == 0
    assert len(out.read_text().splitlines()) == 1 + len(t)


def test_a_config_key_becomes_the_flag_only_where_a_flag_sets_it():
    parser = argparse.ArgumentParser()
    action = parser.add_argument("--window-s")
    exc = TrajectoryError("the window is too long; shorten filter.window_s.")
    assert "filter.window_s" in cli_message(exc) and "--window-s" not in cli_message(exc)
    action.config_key = "filter.window_s"
    assert "shorten --window-s" in cli_message(exc, parser)


def test_an_unknown_marker_preset_names_the_flag_and_the_presets(tmp_path, capsys):
    src = write_csv(tmp_path / "m.csv", ["time", "A_x", "A_y", "A_z"], [[0, 1, 2, 3]])
    err = error_of(capsys, ["reaching", "-o", str(tmp_path / "r"), "--recording", str(src),
                            "--markers", "nope"])
    assert "--markers nope" in err and "pyomeca_box_lifting" in err
    assert not (tmp_path / "r").exists()


def test_an_unknown_study_names_the_flag_and_the_studies(tmp_path, capsys):
    err = error_of(capsys, ["reproduce", "-o", str(tmp_path / "r"), "--only", "drawing,nope"])
    assert "--only" in err and "nope" in err and "humans" in err
    assert not (tmp_path / "r").exists()


def test_a_python_only_remedy_of_the_library_is_printed_as_the_flag(tmp_path, capsys):
    # Criterion II's initial swivel angle 180 deg (elbow up) has no posture inside the
    # joint limits at this wrist; refused, the library suggests limits='ignore', a
    # keyword of the Python API: the command line names its own flag instead
    t, w = reach()
    src = wrist_csv(tmp_path / "in.csv", t, w)
    err = error_of(capsys, ["swivel", str(src), "--criterion", "two", "--initial-swivel-deg",
                            "180", "--on-infeasible", "raise", "-o", str(tmp_path / "o.csv")])
    assert "data row 1" in err and "--on-infeasible nearest" in err, err
    assert "limits=" not in err and "Arm." not in err, err


@pytest.mark.parametrize("argv, flag", [
    (["urdf", "--mass", "-5", "-o", "{tmp}/a.urdf"], "--mass must be > 0"),
    (["urdf", "--upper-arm", "300", "-o", "{tmp}/a.urdf"], "--upper-arm 300.0 m is outside"),
    (["urdf", "--height", "175", "-o", "{tmp}/a.urdf"], "--height 175.0 m is outside"),
    (["export-c", "--height", "0", "-o", "{tmp}/fw"], "--height must be > 0"),
    (["swivel", "{tmp}/in.csv", "--mass", "0", "-o", "{tmp}/o.csv"], "--mass must be > 0"),
    (["swivel", "{tmp}/in.csv", "--criterion", "combined", "--weight", "2", "-o", "{tmp}/o.csv"],
     "--weight must be in [0, 1]"),
])
def test_a_bad_option_value_is_named_by_its_flag(argv, flag, tmp_path, capsys):
    t, w = reach()
    wrist_csv(tmp_path / "in.csv", t, w)
    err = error_of(capsys, [a.replace("{tmp}", str(tmp_path)) for a in argv])
    # the library's own argument names, not preceded by the flag's dashes
    assert not re.search(r"(?<!-)\b(?:body_mass|upper_arm_length|height =|weight must)", err), err
    assert flag in err, err


@pytest.mark.parametrize("library, printed", [
    ("x has no time column (or a single row); pass rate=... [Hz]",
     "x has no time column (or a single row)"),
    ("x: duplicate marker names ['a']; pass keep_prefix=True", "x: duplicate marker names ['a']"),
    ("x has no POINT:UNITS parameter; pass units='mm' or units='m'.",
     "x has no POINT:UNITS parameter."),
    ("x: add a first line '# units: mm' or pass units='mm' / units='m'.",
     "x: add a first line '# units: mm'."),
    ("choose another angle (see Arm.feasible_swivel, Arm.nearest_feasible) or pass "
     "limits='ignore'.", "choose another angle."),
])
def test_python_only_remedies_without_a_flag_are_left_out(library, printed):
    from armposture.exceptions import DataFileError

    assert cli_message(DataFileError(library), argparse.ArgumentParser()) == printed
