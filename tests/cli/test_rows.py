"""One way of numbering rows: the 1-based data row, as a spreadsheet shows it.

Every error of the command line about one input row names it "data row N", where
data row 1 is the first row below the header, whatever layer of the library raised
it (the file reader, the time check, Criterion I, Criterion II's smoothing). The
rows are chosen by the tests; the expected numbers are where the tests put the bad
values, never read from the code.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import armposture
from armposture.cli import cli_message, main
from armposture.cli._common import at_data_row, name_rows
from armposture.exceptions import JointLimitError, UnreachableError

from ._helpers import HEADER, reach, wrist_csv, write_csv

OTHER_NUMBERING = [r"(?<!data )\brow \d", r"\bsample \d", r"\bindex \(?\d", r"\bframe \d",
                   r"time\[\d"]


def only_data_rows(err: str) -> None:
    """No other way of naming a row than "data row N" in the message."""
    for pattern in OTHER_NUMBERING:
        assert not re.search(pattern, err), f"{pattern!r} in {err!r}"


def swivel_error(tmp_path, capsys, src, *extra) -> str:
    code = main(["swivel", str(src), "-o", str(tmp_path / "out.csv"), *extra])
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "out.csv").exists()
    return err


def test_name_rows_renames_only_the_sample_the_error_is_about():
    assert name_rows("sample 43 is outside", 43) == "data row 44 is outside"
    assert name_rows("wrist sample 9 at 0.9 m", 9) == "wrist of data row 10 at 0.9 m"
    assert name_rows("at index (54,): outside", 54) == "at data row 55: outside"
    assert name_rows("at index 54: outside", 54) == "at data row 55: outside"
    assert name_rows("sample 3 of 10", 7) == "sample 3 of 10"


def test_at_data_row_prefixes_the_row_once_and_keeps_the_data():
    exc = UnreachableError("wrist at 0.9 m is out of reach", index=(), value=0.9,
                           lower=0.01, upper=0.55)
    moved = at_data_row(exc, 12)
    assert str(moved) == "data row 12: wrist at 0.9 m is out of reach"
    assert (moved.index, moved.value, moved.upper) == (11, 0.9, 0.55)
    assert str(at_data_row(moved, 12)) == str(moved)
    named = at_data_row(JointLimitError("sample 11: no posture", index=11), 12)
    assert str(named) == "data row 12: no posture"


def test_the_cli_message_turns_the_carried_index_into_the_data_row():
    exc = JointLimitError("no posture at index (6,) inside the limits", index=(6,))
    assert cli_message(exc) == "no posture at data row 7 inside the limits"


def test_swivel_criterion_one_names_the_data_row_of_an_unreachable_wrist(tmp_path, capsys):
    t, w = reach()
    w[6] = [0.9, 0.9, 0.0]  # the 7th row below the header
    err = swivel_error(tmp_path, capsys, wrist_csv(tmp_path / "in.csv", t, w))
    assert "data row 7:" in err and "out of reach" in err
    only_data_rows(err)


@pytest.mark.parametrize("criterion", ["two", "combined"])
def test_swivel_criterion_two_names_the_data_row_of_the_first_smoothed_wrist_out_of_reach(
        tmp_path, capsys, criterion):
    from armposture.criteria import smooth_trajectory

    arm = armposture.load_exo_ul7("right")
    t, w = reach()
    w[45:] = [0.6, 0.5, 0.0]  # beyond the reach of 0.55 m from row 46 on
    smoothed = smooth_trajectory(t, w).position
    far = np.linalg.norm(smoothed - arm.shoulder, axis=1) > (
        arm.upper_arm_length + arm.forearm_length)
    first_row = int(np.flatnonzero(far)[0]) + 1
    err = swivel_error(tmp_path, capsys, wrist_csv(tmp_path / "in.csv", t, w),
                       "--criterion", criterion)
    assert f"data row {first_row} " in err and "out of reach" in err, err
    only_data_rows(err)


@pytest.mark.parametrize("criterion", ["one", "two"])
def test_swivel_names_the_data_row_where_time_stops_increasing(tmp_path, capsys, criterion):
    t, w = reach()
    t[4] = t[2]  # data row 5 goes back in time
    err = swivel_error(tmp_path, capsys, wrist_csv(tmp_path / "in.csv", t, w),
                       "--criterion", criterion)
    assert err.count("data row 5") == 1 and "data row 4" in err and "increase" in err
    only_data_rows(err)


def test_swivel_names_the_data_row_of_an_empty_cell_and_of_text(tmp_path, capsys):
    t, w = reach()
    rows = np.column_stack([t, w]).astype(str).tolist()
    rows[2][2] = ""  # data row 3, wrist_y
    err = swivel_error(tmp_path, capsys, write_csv(tmp_path / "gap.csv", HEADER, rows))
    assert "data row 3" in err
    only_data_rows(err)
    rows = np.column_stack([t, w]).astype(str).tolist()
    rows[3][1] = "abc"  # data row 4, wrist_x
    err = swivel_error(tmp_path, capsys, write_csv(tmp_path / "text.csv", HEADER, rows))
    assert "data row 4" in err and "'abc'" in err
    only_data_rows(err)


def test_view_names_the_csv_data_row_of_a_frame_outside_the_limits(tmp_path, capsys):
    # two arms interleaved: the third data row is the second frame of 'measured'
    header = ["posture", *(f"q{i}_deg" for i in range(1, 8))]
    rows = [["measured", 0, 0, 0, 30, 0, 0, 0], ["other", 0, 0, 0, 40, 0, 0, 0],
            ["measured", 0, 0, 0, 160, 0, 0, 0], ["other", 0, 0, 0, 50, 0, 0, 0]]
    src = write_csv(tmp_path / "q.csv", header, rows)
    code = main(["view", "--csv", str(src), "--export", str(tmp_path / "v.html"), "--no-mouth"])
    err = capsys.readouterr().err
    assert code == 0
    warning = next(line for line in err.splitlines() if "'measured'" in line)
    assert "joint4 = 160.0 deg" in warning and "data row 3;" in warning, warning
    only_data_rows(warning)


def test_view_names_the_data_row_of_a_value_that_is_not_a_number(tmp_path, capsys):
    header = [f"q{i}" for i in range(1, 8)]
    src = write_csv(tmp_path / "q.csv", header, [[0] * 7, [0, 0, "x", 0, 1, 0, 0]])
    code = main(["view", "--csv", str(src), "--export", str(tmp_path / "v.html")])
    err = capsys.readouterr().err
    assert code == 2 and "data row 2" in err
    only_data_rows(err)


def _text_csv(path, lines):
    path.write_text("time,wrist_x,wrist_y,wrist_z\n" + "".join(f"{x}\n" for x in lines),
                    encoding="utf-8")
    return path


def test_swivel_names_the_data_row_of_a_row_with_too_many_values(tmp_path, capsys):
    rows = ["0,0.15,0.25,-0.25", "0.01,0.15,0.25,-0.25", "0.02,0.15,0.25,-0.25,7",
            "0.03,0.15,0.25,-0.25"]
    err = swivel_error(tmp_path, capsys, _text_csv(tmp_path / "rag.csv", rows))
    assert "data row 3 has 5" in err, err
    only_data_rows(err)


def test_a_blank_line_inside_the_data_is_named_and_numbered_as_the_spreadsheet_shows_it(
        tmp_path, capsys):
    t, w = reach(n=12)
    rows = [",".join(repr(float(v)) for v in (tt, *ww)) for tt, ww in zip(t, w, strict=True)]
    err = swivel_error(tmp_path, capsys, _text_csv(tmp_path / "gap.csv",
                                                   rows[:4] + [""] + rows[4:]))
    # the fifth line below the header, not "data row 4" of the numbers read
    assert "data row 5 is empty" in err, err


def test_blank_lines_at_the_end_of_the_file_are_ignored(tmp_path):
    t, w = reach(n=12)
    rows = [",".join(repr(float(v)) for v in (tt, *ww)) for tt, ww in zip(t, w, strict=True)]
    src = _text_csv(tmp_path / "trail.csv", rows + ["", ""])
    assert main(["swivel", str(src), "-o", str(tmp_path / "o.csv")]) == 0
    assert len((tmp_path / "o.csv").read_text().splitlines()) == 1 + len(t)


def test_view_counts_blank_lines_in_the_data_row_numbers(tmp_path, capsys):
    src = tmp_path / "q.csv"
    src.write_text("q1,q2,q3,q4,q5,q6,q7\n0,0,0,1,0,0,0\n\n0,0,x,1,0,0,0\n", encoding="utf-8")
    code = main(["view", "--csv", str(src), "--export", str(tmp_path / "v.html")])
    err = capsys.readouterr().err
    assert code == 2 and "data row 3" in err, err  # the blank line is data row 2
