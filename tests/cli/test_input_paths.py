"""An input path that is a folder, missing or unreadable gets a sentence with the fix,
not Python's errno text ("cannot read data: [Errno 21] Is a directory: 'data'")."""

from __future__ import annotations

import os

import pytest

from armposture.cli import main


def error_of(capsys, argv) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err and "Errno" not in err, err
    return err


@pytest.mark.parametrize("command", [["swivel"], ["view", "--export", "page.html", "--csv"]])
def test_a_folder_as_the_input_file(tmp_path, capsys, command):
    folder = tmp_path / "data"
    folder.mkdir()
    argv = [*command, str(folder)] + (["-o", str(tmp_path / "o.csv")]
                                      if command == ["swivel"] else [])
    err = error_of(capsys, argv)
    assert f"{folder} is a folder, not a file: give the path of a CSV file" in err, err


@pytest.mark.parametrize("command", [["swivel"], ["view", "--export", "page.html", "--csv"]])
def test_a_missing_input_file(tmp_path, capsys, command):
    missing = tmp_path / "nothere.csv"
    argv = [*command, str(missing)] + (["-o", str(tmp_path / "o.csv")]
                                       if command == ["swivel"] else [])
    err = error_of(capsys, argv)
    assert f"{missing} does not exist: check the path" in err, err
    assert not (tmp_path / "o.csv").exists()


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0,
                    reason="root reads any file whatever its permissions")
def test_an_unreadable_input_file(tmp_path, capsys):
    locked = tmp_path / "locked.csv"
    locked.write_text("time,wrist_x,wrist_y,wrist_z\n0,0.1,0.3,-0.2\n", encoding="utf-8")
    locked.chmod(0)
    err = error_of(capsys, ["swivel", str(locked), "-o", str(tmp_path / "o.csv")])
    assert "permission denied" in err


@pytest.mark.parametrize("header, hint", [
    ("time;wrist_x;wrist_y;wrist_z", "separated by semicolons: save the file with commas"),
    ("time\twrist_x\twrist_y\twrist_z", "separated by tabs"),
    ("Time,Wrist_X,wrist_y,wrist_z", "rename Time -> time, Wrist_X -> wrist_x."),
    ("time,wrist x,wrist_y,wrist_z", "rename wrist x -> wrist_x."),
])
def test_a_header_mistake_gets_a_hint(tmp_path, capsys, header, hint):
    sep = ";" if ";" in header else "\t" if "\t" in header else ","
    src = tmp_path / "in.csv"
    src.write_text(header + "\n" + sep.join(["0", "0.1", "0.3", "-0.2"]) + "\n",
                   encoding="utf-8")
    err = error_of(capsys, ["swivel", str(src), "-o", str(tmp_path / "o.csv")])
    assert "missing column(s)" in err and hint in err, err


def test_a_plainly_missing_column_gets_no_hint(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text("time,wrist_x,wrist_y\n0,0.1,0.3\n", encoding="utf-8")
    err = error_of(capsys, ["swivel", str(src), "-o", str(tmp_path / "o.csv")])
    assert err.rstrip().endswith("missing column(s) wrist_z; the header is "
                                 "time,wrist_x,wrist_y."), err


def test_reproduce_onto_a_file_names_the_fix_and_keeps_the_file(tmp_path, capsys):
    target = tmp_path / "reach.csv"
    target.write_text("time,wrist_x,wrist_y,wrist_z\n", encoding="utf-8")
    err = error_of(capsys, ["reproduce", "--quick", "--only", "drawing", "-o", str(target)])
    assert "exists and is not a folder" in err and "choose another -o DIR" in err, err
    assert target.read_text(encoding="utf-8") == "time,wrist_x,wrist_y,wrist_z\n"
