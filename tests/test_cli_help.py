"""The command line speaks to users: help without reST or implementation notes, with
examples; errors name the flag, the 1-based data row and the likely unit mistake."""

from __future__ import annotations

import argparse
import re
import subprocess
import sys

import pytest

from armposture.cli import SUBCOMMANDS, build_parser, cli_message, plain_text
from armposture.exceptions import JointLimitError, UnreachableError

COMMANDS = [name.replace("_", "-") for name in SUBCOMMANDS]


def help_of(command: str) -> str:
    parser = build_parser()
    sub = parser._subparsers._group_actions[0].choices[command]
    return sub.format_help()


@pytest.mark.parametrize("command", COMMANDS)
def test_help_has_no_markup_or_implementation_notes(command):
    text = help_of(command)
    for bad in ("``", ":func:", ":data:", ":mod:", ":class:", "imported inside",
                "issue "):
        assert bad not in text, f"{command} --help shows {bad!r}"


@pytest.mark.parametrize("command", COMMANDS)
def test_help_shows_examples_that_name_the_command(command):
    text = help_of(command)
    assert "examples:" in text
    examples = text.split("examples:", 1)[1]
    assert re.search(rf"^\s+armposture {command}\b", examples, re.M), examples


@pytest.mark.parametrize("command", COMMANDS)
def test_every_option_and_argument_has_help(command):
    sub = build_parser()._subparsers._group_actions[0].choices[command]
    missing = [a.option_strings or a.dest for a in sub._actions if not a.help]
    assert not missing, missing


def test_plain_text_removes_rest_roles_and_literals():
    assert plain_text("``armposture swivel`` and :func:`~armposture.criteria.criterion_one`"
                      " or :data:`armposture.mocap.PRESETS`") == (
        "armposture swivel and criterion_one or armposture.mocap.PRESETS")


def test_a_python_keyword_remedy_becomes_the_flag():
    parser = argparse.ArgumentParser()
    parser.add_argument("--on-infeasible")
    exc = JointLimitError("no posture inside the limits (on_infeasible='raise'; "
                          "'nearest' gives the nearest feasible one); or pass limits='ignore'")
    message = cli_message(exc, parser)
    assert "--on-infeasible raise" in message
    # no flag sets limits: the Python-only remedy is left out, not printed
    assert "limits=" not in message and message.endswith("nearest feasible one)")


def test_the_sample_an_error_carries_becomes_the_one_based_data_row():
    exc = JointLimitError("sample 43 is outside the joint limits", index=43)
    assert cli_message(exc) == "data row 44 is outside the joint limits"
    exc = JointLimitError("at index (54,): outside", index=(54,))
    assert cli_message(exc) == "at data row 55: outside"
    # a number that is not the carried index is left alone
    assert cli_message(JointLimitError("sample 3 of 10", index=7)) == "sample 3 of 10"


def test_a_distance_a_thousand_times_the_reach_hints_at_millimetres():
    exc = UnreachableError("wrist at 471.7 m is out of reach", value=471.7, lower=0.01,
                           upper=0.553)
    assert "millimetres" in cli_message(exc) and "1000" in cli_message(exc)
    near = UnreachableError("wrist at 0.6 m is out of reach", value=0.6, lower=0.01,
                            upper=0.553)
    assert "millimetres" not in cli_message(near)


def test_the_command_line_prints_the_unit_hint(tmp_path):
    r = subprocess.run([sys.executable, "-m", "armposture", "view", "--wrist", "150", "400",
                        "-200", "--export", str(tmp_path / "v.html")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "millimetres" in r.stderr, r.stderr
