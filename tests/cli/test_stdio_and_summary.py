"""'-' for standard input and output, folders that refuse '-', one summary line on success.

A command that succeeds prints one line ``armposture COMMAND: ...`` on standard error
as its last line there, so that standard output stays data: a CSV, a URDF or a page
read back whole from standard output is exactly what the file output would be.
"""

from __future__ import annotations

import csv

import numpy as np
import pytest

from armposture.cli import main
from conftest import shared_data_dir

from ._helpers import reach, run, wrist_csv, write_csv

FOLDER_COMMANDS = [
    ["reaching", "-o", "-", "--quick"],
    ["drawing", "-o", "-", "--quick"],
    ["wrist", "-o", "-", "--quick"],
    ["wrist", "-o", "OUT", "--data", "-"],
    ["export-c", "-o", "-"],
    ["humans", "DATA", "-o", "-"],
    ["humans", "-", "-o", "OUT"],
    ["reproduce", "-o", "-", "--quick"],
]


def last_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    return lines[-1] if lines else ""


@pytest.mark.parametrize("argv", FOLDER_COMMANDS, ids=lambda a: " ".join(a))
def test_a_folder_argument_refuses_dash_with_a_clear_error(argv, tmp_path, capsys,
                                                           monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as stop:
        main(argv)
    err = capsys.readouterr().err
    assert stop.value.code == 2
    assert "'-' (standard input/output) cannot be a folder" in err and "give a folder" in err
    assert list(tmp_path.iterdir()) == []  # nothing written, no folder named '-'


def test_the_help_of_every_folder_option_says_it_is_not_dash():
    from armposture.cli import build_parser

    choices = build_parser()._subparsers._group_actions[0].choices
    for argv in FOLDER_COMMANDS:
        command = choices[argv[0]]
        flag = argv[argv.index("-") - 1] if argv.index("-") > 1 else None
        action = next(a for a in command._actions
                      if (flag in a.option_strings if flag and flag.startswith("-")
                          else a.dest == "data_dir"))
        assert "not '-'" in action.help or "so not '-'" in command.description, argv


def test_swivel_reads_standard_input_and_writes_standard_output(tmp_path):
    t, w = reach()
    src = wrist_csv(tmp_path / "in.csv", t, w)
    code, out, err = run(["swivel", "-", "-o", "-"], stdin=src.read_bytes())
    assert code == 0, err
    assert main(["swivel", str(src), "-o", str(tmp_path / "file.csv")]) == 0
    assert out == (tmp_path / "file.csv").read_bytes()  # stdout holds the CSV only
    summary = last_line(err)
    assert summary.startswith("armposture swivel: ") and f"{len(t)} row(s)" in summary
    assert "standard output" in summary


def test_urdf_to_standard_output_is_the_file_and_the_summary_goes_to_stderr(tmp_path):
    code, out, err = run(["urdf", "--side", "left", "-o", "-"])
    assert code == 0, err
    assert main(["urdf", "--side", "left", "-o", str(tmp_path / "a.urdf")]) == 0
    assert out == (tmp_path / "a.urdf").read_bytes()
    assert out.startswith(b"<?xml") and last_line(err).startswith("armposture urdf: left arm")


def test_swivel_output_piped_into_view_from_standard_input(tmp_path):
    t, w = reach(n=20)
    src = wrist_csv(tmp_path / "in.csv", t, w)
    _, table, _ = run(["swivel", str(src), "-o", "-"])
    code, page, err = run(["view", "--csv", "-", "--export", "-", "--no-mouth"], stdin=table)
    assert code == 0, err
    assert page.lstrip().lower().startswith(b"<!doctype html") or b"<html" in page[:500]
    summary = last_line(err)
    assert summary.startswith("armposture view: 1 posture(s)") and "20 frames" in summary


def test_view_csv_errors_name_standard_input(tmp_path):
    code, _, err = run(["view", "--csv", "-", "--export", str(tmp_path / "v.html")],
                       stdin=b"a,b\n1,2\n")
    assert code == 2 and "standard input: expected columns" in err


@pytest.mark.parametrize("argv, start", [
    (["export-c", "-o", "{tmp}/fw"], "armposture export-c: armposture_swivel.h"),
    (["urdf", "-o", "{tmp}/a.urdf"], "armposture urdf: right arm for 75 kg"),
    (["swivel", "{tmp}/in.csv", "--criterion", "two", "-o", "{tmp}/o.csv"],
     "armposture swivel: 60 row(s), criterion two"),
    (["view", "--wrist", "0.15", "0.4", "-0.2", "--export", "{tmp}/v.html"],
     "armposture view: 1 posture(s) of the right arm"),
])
def test_a_successful_command_ends_with_one_summary_line_on_stderr(argv, start, tmp_path,
                                                                   capsys):
    t, w = reach()
    wrist_csv(tmp_path / "in.csv", t, w)
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert last_line(err).startswith(start), err
    assert sum(line.startswith(start) for line in err.splitlines()) == 1


@pytest.mark.slow
def test_the_drawing_study_ends_with_its_summary_line(tmp_path, capsys):
    assert main(["drawing", "-o", str(tmp_path / "d"), "--quick"]) == 0
    captured = capsys.readouterr()
    summary = last_line(captured.err)
    assert summary.startswith("armposture drawing: ") and str(tmp_path / "d") in summary
    wrote = [line for line in captured.out.splitlines() if line.startswith("wrote ")]
    figures = [line for line in wrote if line.endswith(".png")]
    assert f"{len(wrote) - len(figures)} tables and {len(figures)} figures" in summary


def test_reproduce_ends_with_its_summary_line(tmp_path, capsys, monkeypatch):
    import armposture.report.reproduce as rep
    from armposture.report.section import Section

    def tiny(out_dir, *, quick, progress=None):
        return Section("tiny", "Tiny", "simulated")

    real = rep.reproduce
    monkeypatch.setattr(rep, "reproduce",
                        lambda *a, **k: real(*a, **{**k, "studies": {"tiny": tiny}}))
    assert main(["reproduce", "-o", str(tmp_path / "r"), "--quick", "--no-progress",
                 "--no-scenes"]) == 0
    captured = capsys.readouterr()
    assert "report:" in captured.out
    summary = last_line(captured.err)
    assert summary.startswith("armposture reproduce: report written to ")
    assert "1 ok" in summary and "index.html" in summary


def _box_lifting():
    data = shared_data_dir()
    path = data / "pyomeca" / "markers_analogs.c3d" if data else None
    if path is None or not path.is_file():
        pytest.skip("needs ../shared/data/pyomeca/markers_analogs.c3d")
    return path


def test_reaching_reads_a_recording_from_standard_input(tmp_path):
    path = _box_lifting()
    code, out, err = run(["reaching", "-o", str(tmp_path / "r"), "--quick",
                          "--no-criterion-two", "--recording", "-"], stdin=path.read_bytes())
    assert code == 0, err
    assert b"pyomeca_box_lifting" in out
    with open(tmp_path / "r" / "stdin" / "frames.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert len(rows) == 1 + 200  # --quick: the first 200 frames
    code, _, _ = run(["reaching", "-o", str(tmp_path / "f"), "--quick", "--no-criterion-two",
                      "--recording", str(path)])
    assert code == 0
    assert (tmp_path / "f" / path.stem / "frames.csv").read_bytes() == (
        tmp_path / "r" / "stdin" / "frames.csv").read_bytes()
    assert last_line(err).startswith("armposture reaching: 1 recording(s) analysed")


def test_reaching_reads_standard_input_once(tmp_path, capsys):
    src = write_csv(tmp_path / "m.csv", ["time", "A_x", "A_y", "A_z"], [[0, 1, 2, 3]])
    assert main(["reaching", "-o", str(tmp_path / "r"), "--recording", "-", str(src),
                 "--static", "-"]) == 2
    assert "standard input ('-') can be read once" in capsys.readouterr().err


def test_a_recording_without_units_names_the_units_flag_which_fixes_it(tmp_path, capsys):
    n = 30
    t = np.arange(n) / 50.0
    rows = [[f"{v:.4f}" for v in (tt, 100 + k, 200, 300)] for k, tt in enumerate(t)]
    src = write_csv(tmp_path / "m.csv", ["time", "A_x", "A_y", "A_z"], rows)
    assert main(["reaching", "-o", str(tmp_path / "r"), "--recording", str(src)]) == 2
    err = capsys.readouterr().err
    assert "--units mm or --units m" in err and "units=" not in err, err
    # with the flag the file is read (it then fails on its markers, a later step)
    assert main(["reaching", "-o", str(tmp_path / "r"), "--recording", str(src),
                 "--units", "mm"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("armposture reaching: error:") and "length unit" not in err, err
    # ... and that error names the flag that fixes it
    assert "--markers" in err and "pyomeca_box_lifting" in err, err


def test_the_simulated_reaching_study_ends_with_its_summary_line(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["reaching", "-o", str(out), "--quick", "--no-criterion-two"]) == 0
    captured = capsys.readouterr()
    # progress on standard error, results on standard output, not mixed
    progress = captured.err.splitlines()[:-1]
    assert progress and not set(progress) & set(captured.out.splitlines())
    assert "posture difference" in captured.out
    summary = last_line(captured.err)
    assert summary.startswith("armposture reaching: SIMULATED protocol") and str(out) in summary
    files = [p for p in out.iterdir() if not p.name.startswith(".")]  # not the record
    tables = [p for p in files if p.suffix in (".csv", ".json")]
    figures = [p for p in files if p.suffix == ".png"]
    assert f"{len(tables)} tables and {len(figures)} figures" in summary


@pytest.mark.slow
def test_the_wrist_study_ends_with_its_summary_line(tmp_path, capsys):
    out = tmp_path / "w"
    assert main(["wrist", "-o", str(out), "--quick", "--no-figures", "--seed", "1"]) == 0
    summary = last_line(capsys.readouterr().err)
    assert summary.startswith("armposture wrist: ") and "seed 1, quick" in summary
    tables = [p for p in out.iterdir() if p.suffix in (".csv", ".json")
              and not p.name.startswith(".")]  # not the folder's record
    assert f"{len(tables)} tables and 0 figures" in summary, (summary, tables)


def test_the_humans_command_ends_with_its_summary_line(tmp_path, capsys, monkeypatch):
    # the study itself is tested in tests/humans; here only what the command prints
    import armposture.studies.humans as study

    def fake(data_dir, out_dir, **options):
        return {"trials": {"ADL001FR1": {}, "ADL001FR2": {}},
                "unprocessable": [{"item": "ADL002", "reason": "no static trial"}],
                "summary": {}}

    monkeypatch.setattr(study, "run_humans", fake)
    assert main(["humans", str(tmp_path), "-o", str(tmp_path / "h"), "--quick"]) == 0
    captured = capsys.readouterr()
    assert "not processed: ADL002: no static trial" in captured.out
    summary = last_line(captured.err)
    assert summary.startswith("armposture humans: 2 trial(s) processed, 1 not")
    assert str(tmp_path / "h") in summary
