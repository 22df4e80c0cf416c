"""Help written for users: what each command reads (format, frame, units), what it writes.

The columns and files a help text promises are checked against what the command
writes, so the help cannot drift from the code.
"""

from __future__ import annotations

import csv

import pytest

from armposture.cli import SUBCOMMANDS, build_parser, main

from ._helpers import reach, wrist_csv

COMMANDS = [name.replace("_", "-") for name in SUBCOMMANDS]
#: commands whose inputs or outputs are positions in the arm's base frame
WITH_POSITIONS = ["swivel", "view", "urdf", "export-c", "drawing", "reaching", "humans"]


def parser_of(command: str):
    return build_parser()._subparsers._group_actions[0].choices[command]


def help_of(command: str) -> str:
    return " ".join(parser_of(command).format_help().split())  # lines joined


@pytest.mark.parametrize("command", COMMANDS)
def test_the_help_says_what_the_command_writes(command):
    text = help_of(command)
    assert "Output" in text or "Prints" in text or "Write" in text, text[:300]
    assert "summary on standard error" in text or "one-line summary" in text or \
        command == "view" and "Prints" in text


@pytest.mark.parametrize("command", WITH_POSITIONS)
def test_the_help_states_the_frame_of_the_positions(command):
    text = help_of(command)
    assert "x right, y forward, z up" in text, command
    assert "origin at the shoulder" in text, command


@pytest.mark.parametrize("command", COMMANDS)
def test_every_file_option_says_how_to_use_standard_streams(command):
    for action in parser_of(command)._actions:
        metavar = action.metavar if isinstance(action.metavar, str) else ""
        if metavar in ("FILE", "INPUT.csv", "OUTPUT.csv", "FILE.html"):
            assert "-" in action.help and ("standard" in action.help), (command, action.dest)


def test_the_swivel_help_names_every_column_it_writes(tmp_path):
    t, w = reach()
    src = wrist_csv(tmp_path / "in.csv", t, w)
    assert main(["swivel", str(src), "-o", str(tmp_path / "o.csv")]) == 0
    with open(tmp_path / "o.csv", newline="") as f:
        header = next(csv.reader(f))
    text = help_of("swivel")
    for column in header:
        if column[0] == "q" and column[1:].isdigit():
            assert "q1 ... q7" in text
        else:
            assert f" {column} " in text, column
    for column in ("time", "wrist_x", "wrist_y", "wrist_z", "shoulder_x", "elbow_x"):
        assert column in text


def test_the_humans_help_names_the_files_of_its_output():
    # the file names of studies.humans' module docstring, which lists what it writes
    import re

    from armposture.studies import humans

    written = set(re.findall(r"``([\w<>]+\.(?:csv|json))``", humans.__doc__ or ""))
    assert {"metrics.json", "summary_by_task.csv"} <= written
    text = help_of("humans")
    for name in written:
        assert name.replace("<trial>", "") in text.replace("<trial>", ""), name


@pytest.mark.parametrize("command", COMMANDS)
def test_the_help_fits_in_80_columns_above_its_examples(command, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")  # argparse wraps the options to the terminal
    text = parser_of(command).format_help().split("\nexamples:\n")[0]
    long = [line for line in text.splitlines() if len(line) > 80]
    assert not long, long
