"""The command line: subcommands registered, library errors as one line, exit 2."""

from __future__ import annotations

import subprocess
import sys

from armposture.cli import SUBCOMMANDS, build_parser, main


def test_every_subcommand_is_registered():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert set(SUBCOMMANDS) <= set(sub.choices)


def test_library_error_is_one_line_with_exit_code_2(tmp_path, capsys):
    code = main(["urdf", "--side", "right", "--mass", "-5", "-o", str(tmp_path / "a.urdf")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("armposture urdf: error:") and "Traceback" not in err
    assert not (tmp_path / "a.urdf").exists()


def test_module_entry_point_runs():
    out = subprocess.run([sys.executable, "-m", "armposture", "--version"],
                         capture_output=True, text=True, check=True)
    assert out.stdout.startswith("armposture ")
