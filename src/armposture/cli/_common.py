"""Helpers shared by the subcommands: parsers, argument types, output, summaries.

Every subcommand that writes a folder builds it aside and swaps it in whole
(:func:`armposture.io_utils.atomic_folder`), with a record of the command and the
seed inside (``.armposture-output.json``), so a folder never mixes two runs.

The conventions of the command line, set up here once:

* every subcommand's help has a description (what it does, the input format and
  frame, the outputs) and an ``examples:`` epilog;
* ``-`` names standard input or output wherever a single file is read or written;
  an output *folder* cannot be ``-`` and says so (:func:`folder`);
* rows are numbered as a spreadsheet shows them: the first data row below the
  header is data row 1 (:func:`at_data_row`);
* a command that succeeds ends with one summary line on standard error
  (:func:`summary`), so that standard output stays data.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

__all__ = [
    "add_subcommand",
    "add_arm_options",
    "add_study_subcommand",
    "add_side_option",
    "at_data_row",
    "errors_at_data_row",
    "folder",
    "final_path",
    "finite_number",
    "flat_index",
    "name_rows",
    "output_folder",
    "positive_number",
    "progress",
    "read_failure",
    "record_of",
    "seed",
    "stdin_to_file",
    "summary",
]

_T = TypeVar("_T")


def add_subcommand(subparsers: argparse._SubParsersAction, name: str, *, help: str,
                   description: str, examples: str,
                   aliases: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """Register a subcommand whose help keeps its line breaks and ends with examples.

    Args:
        subparsers: the top-level parser's sub-parsers.
        name: the subcommand (``"swivel"``).
        help: the one line of ``armposture --help``.
        description: what the command does, its input (format, frame, units) and its
            outputs, in plain text wrapped at 80 columns.
        examples: command lines, one a line (indented by two spaces in the help).
        aliases: other names of the subcommand.

    Returns:
        The sub-parser, for its arguments.
    """
    lines = "\n".join(f"  {line}" for line in examples.strip("\n").splitlines())
    return subparsers.add_parser(
        name, aliases=list(aliases), help=help, description=description,
        epilog=f"examples:\n{lines}", formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def add_side_option(p: argparse.ArgumentParser, help: str) -> None:
    """``--side right|left`` (default right); ``help`` says what the side is of."""
    p.add_argument("--side", choices=("right", "left"), default="right",
                   help=f"{help} (default right)")


def add_arm_options(p: argparse.ArgumentParser, *, height_help: str = "body height [m] "
                    "(1.75)") -> None:
    """``--side``, ``--mass`` and ``--height``: which EXO-UL7 arm, scaled to whom."""
    add_side_option(p, "which EXO-UL7 arm")
    p.add_argument("--mass", type=float, default=75.0,
                   help="body mass [kg]: segment masses and inertias (75)")
    p.add_argument("--height", type=float, default=1.75, help=height_help)


def add_study_subcommand(subparsers: argparse._SubParsersAction, name: str, *, help: str,
                         description: str, examples: str, quick_help: str,
                         seed_help: str = "seed of every random generator (default 0)",
                         ) -> argparse.ArgumentParser:
    """A study's subcommand: :func:`add_subcommand` with ``-o DIR``, ``--quick``, ``--seed``.

    ``-o/--out`` is required and not ``-``: the folder of the study's tables and figures.
    """
    p = add_subcommand(subparsers, name, help=help, description=description,
                       examples=examples)
    p.add_argument("-o", "--out", required=True, metavar="DIR", type=folder,
                   help="output folder of the tables and figures (a folder, so not '-'; a "
                        "previous armposture output there is replaced whole when the run "
                        "succeeds)")
    p.add_argument("--quick", action="store_true", help=quick_help)
    p.add_argument("--seed", type=seed, default=0, help=seed_help)
    return p


def _parsed(text: str, parse: Callable[[str], _T], refusal: str) -> _T:
    """``parse(text)``, or the ``argparse`` error ``refusal`` when the text does not parse."""
    try:
        return parse(text)
    except ValueError:
        raise argparse.ArgumentTypeError(refusal) from None


def seed(text: str) -> int:
    """An ``argparse`` type: a seed of NumPy's generators, an integer >= 0."""
    value = _parsed(text, int, f"{text!r} is not an integer; give a seed >= 0")
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is negative; give a seed >= 0")
    return value


def finite_number(text: str) -> float:
    """An ``argparse`` type: a finite real number (``nan``, ``inf`` and text refused)."""
    import math

    value = _parsed(text, float, f"{text!r} is not a number")
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r}: give a finite number")
    return value


def positive_number(text: str) -> float:
    """An ``argparse`` type: a finite real number > 0 (a rate, a duration, a window)."""
    value = finite_number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: give a number > 0")
    return value


def folder(text: str) -> str:
    """An ``argparse`` type: an output or data folder; ``-`` (a stream) is refused."""
    if text == "-":
        raise argparse.ArgumentTypeError(
            "'-' (standard input/output) cannot be a folder: this command reads or writes "
            "several files; give a folder name such as out/run1")
    return text


def read_failure(shown: str, exc: OSError, what: str = "a CSV file") -> str:
    """What to tell a user whose input file cannot be opened, without Python's errno text.

    Args:
        shown: the input as the message names it (its path, or ``standard input``).
        exc: the error of ``open``.
        what: what the command reads, for the fix (``"a CSV file"``).

    Returns:
        For example ``"data is a folder, not a file: give the path of a CSV file (or -
        for standard input)."``
    """
    if isinstance(exc, IsADirectoryError):
        return (f"{shown} is a folder, not a file: give the path of {what} (or - for "
                "standard input).")
    if isinstance(exc, FileNotFoundError):
        return f"{shown} does not exist: check the path (or give - for standard input)."
    if isinstance(exc, PermissionError):
        return f"{shown} cannot be read: permission denied (check the file's permissions)."
    return f"cannot read {shown}: {exc.strerror or exc}."


def progress(message: str) -> None:
    """A progress line of a study (on standard error, as the summary)."""
    print(message, file=sys.stderr, flush=True)


def summary(command: str, text: str) -> None:
    """The one line a command prints when it succeeds (on standard error)."""
    print(f"armposture {command}: {text}", file=sys.stderr, flush=True)


#: How the library names a sample in its messages: ``sample 43``, ``wrist sample 43``,
#: ``index (43,)``, ``at index 43``, ``frame 43`` (0-based).
_SAMPLE = re.compile(r"\b(?:(wrist|elbow|target|shoulder) )?(?:sample|index|frame)"
                     r"(?:\s*\((\d+),?\)|\s+(\d+)\b)")


def flat_index(exc: BaseException) -> int | None:
    """The 0-based sample an error is about (its ``index``: an int or a 1-tuple), or None."""
    index = getattr(exc, "index", None)
    if isinstance(index, tuple) and len(index) == 1:
        index = index[0]
    if isinstance(index, int) and not isinstance(index, bool):
        return index
    return None


def name_rows(text: str, index: int) -> str:
    """``text`` with its mentions of the 0-based sample ``index`` as ``data row index+1``.

    Other numbers (``sample 3 of 10`` about another sample) are left alone.
    """
    def row(match: re.Match) -> str:
        if int(match.group(2) or match.group(3)) != index:
            return match.group(0)
        part = match.group(1)
        return f"{part} of data row {index + 1}" if part else f"data row {index + 1}"

    return _SAMPLE.sub(row, text)


def at_data_row(exc: Any, row: int) -> Any:
    """The same library error, about the 1-based data row ``row`` of the input.

    Where the message names the sample (``sample 4``, ``index (4,)``; when the error's
    ``index`` is that sample) it says ``data row <row>`` instead; otherwise the
    message starts with ``data row <row>:``. ``index`` becomes the 0-based sample
    ``row - 1``; the other data attributes are kept.
    """
    data = exc.data() if hasattr(exc, "data") else {}
    text = str(exc)
    if flat_index(exc) == row - 1:
        text = name_rows(text, row - 1)
    data["index"] = row - 1
    if f"data row {row}" not in text:
        text = f"data row {row}: {text}"
    return type(exc)(text, **data)


@contextlib.contextmanager
def errors_at_data_row(row: int | None = None) -> Iterator[None]:
    """Re-raise a library error of the block as :func:`at_data_row` of its input row.

    Args:
        row: the 1-based data row the block is about; None: the row of the sample
            the error names (its ``index``); an error that names none passes unchanged.

    (Per-row loops keep a plain ``try``: this is for whole-trajectory calls.)
    """
    from ..exceptions import ArmPostureError

    try:
        yield
    except ArmPostureError as exc:
        if row is None:
            index = flat_index(exc)
            if index is None:
                raise
            row = index + 1
        raise at_data_row(exc, row) from None


@contextlib.contextmanager
def stdin_to_file(path: str, suffix: str = "") -> Iterator[str]:
    """``path`` itself, or for ``-`` a temporary copy of standard input.

    For readers that need a file (a C3D is read by seeking): standard input is copied
    to a temporary file, removed afterwards. The file name ends with ``suffix``, or
    with the format guessed from its first bytes (``.c3d``, ``.trc``, else ``.csv``).
    """
    if path != "-":
        yield path
        return
    import tempfile

    data = sys.stdin.buffer.read()
    if not suffix:
        if len(data) > 1 and data[1] == 0x50:
            suffix = ".c3d"  # a C3D header: the parameter section pointer, then 0x50
        elif data.lstrip()[:12].lower().startswith(b"pathfiletype"):
            suffix = ".trc"
        else:
            suffix = ".csv"
    handle, name = tempfile.mkstemp(prefix="armposture-stdin-", suffix=suffix)
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        yield name
    finally:
        with contextlib.suppress(OSError):
            os.unlink(name)


def record_of(args: argparse.Namespace) -> dict[str, Any]:
    """What made an output folder: the command line, the seed and every option."""
    options = {k: v for k, v in vars(args).items() if k not in ("func", "command_line")}
    return {"command": getattr(args, "command_line", ""), "seed": options.get("seed"),
            "options": options}


@contextlib.contextmanager
def output_folder(args: argparse.Namespace, out: str | os.PathLike[str]) -> Iterator[Path]:
    """Build the folder ``out`` aside; swap it in when the command succeeds.

    Yields:
        The build folder to write into.

    Raises:
        OutputError: ``out`` is not a folder, a non-empty folder that is not
            armposture output, or cannot be written.
    """
    from ..io_utils import atomic_folder

    with atomic_folder(out, record=record_of(args)) as build:
        yield build


def final_path(path: str | os.PathLike[str], build: Path, out: str | os.PathLike[str]) -> Path:
    """Where a file written into ``build`` is after the swap (for messages)."""
    path = Path(path)
    try:
        return Path(out) / path.relative_to(build)
    except ValueError:
        return path
