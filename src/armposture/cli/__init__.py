"""The ``armposture`` command line.

Each subcommand lives in its own module of this package and exposes
``add_parser(subparsers)``, which registers an :mod:`argparse` sub-parser whose
``func`` default is called with the parsed arguments and returns an exit code.
Subcommand modules import nothing heavy at module level, so ``armposture --help``
stays fast; the work is imported inside their ``run`` functions.
"""

from __future__ import annotations

import argparse
import importlib
import math
import re
import sys
from collections.abc import Sequence

from ..exceptions import ArmPostureError

__all__ = ["main", "build_parser", "SUBCOMMANDS", "plain_text", "cli_message", "unit_hint"]

#: Subcommand modules, in the order ``--help`` lists them.
SUBCOMMANDS: tuple[str, ...] = (
    "reproduce",
    "urdf",
    "swivel",
    "reaching",
    "drawing",
    "wrist",
    "view",
    "export_c",
    "humans",
)


def build_parser() -> argparse.ArgumentParser:
    """Build the top-level parser with every subcommand registered."""
    from .. import __version__

    parser = argparse.ArgumentParser(
        prog="armposture",
        description="Swivel-angle redundancy resolution of the human arm for the EXO-UL7.",
        epilog="Every command: positions in metres in the arm's base frame (origin at the "
               "shoulder centre, x right, y forward, z up), angles in degrees where typed; "
               "'-' is standard input or output wherever one file is read or written; "
               "errors name the input's data row (1 = the first row below the header) and "
               "the flag that fixes them; a one-line summary on standard error on "
               "success. 'armposture COMMAND --help' for each.",
    )
    parser.add_argument("--version", action="version", version=f"armposture {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in SUBCOMMANDS:
        module = importlib.import_module(f"{__name__}.{name}")
        module.add_parser(sub)
    for command in sub.choices.values():  # help for users: no reST markup
        command.description = plain_text(command.description)
        command.epilog = plain_text(command.epilog)
        for action in command._actions:
            action.help = plain_text(action.help)
    for action in sub._choices_actions:
        action.help = plain_text(action.help)
    return parser


_ROLE = re.compile(r":(?:func|data|class|mod|meth|attr|obj|exc):`~?([^`]+)`")


def plain_text(text: str | None) -> str | None:
    """Help text without reST markup: ````x```` -> ``x``, ``:func:`~a.b``` -> ``a.b``."""
    if not text:
        return text
    text = _ROLE.sub(lambda m: m.group(1).rsplit(".", 1)[-1] if "`~" in m.group(0)
                     else m.group(1), text)
    return text.replace("``", "")


_KWARG = re.compile(r"""\b([a-z_]+)\s*=\s*['"]([\w-]+)['"]""")
#: "body_mass must be > 0 kg", "height = 175.0 m is outside ...": the argument named first
_LEADING_NAME = re.compile(r"([a-z][a-z_]*)( = | must | is )")
#: library argument names whose flag is not the name itself
_LIBRARY_NAMES = {"body_mass": "mass", "upper_arm_length": "upper_arm",
                  "forearm_length": "forearm"}
#: "or pass limits='ignore'" (a keyword of the Python API that no flag sets)
_VALUE = r"""(?:'[^']*'|"[^"]*"|\.\.\.|[\w.]+)"""
_PYTHON_REMEDY = re.compile(
    rf"""[,;]?\s*(?:or )?pass [a-z_]+\s*=\s*{_VALUE}(?:\s*(?:/|or)\s*(?:[a-z_]+\s*=\s*)?"""
    rf"""{_VALUE})*(?: \[\w+\])?"""
    # and what it is for ("... to flag such samples instead of raising"): Python only too
    r"""(?: (?:to|for|so that) [^.;]*)?""")
#: "(see Arm.feasible_swivel, Arm.nearest_feasible)" (the Python API)
_API_REFERENCE = re.compile(r"\s*\(see (?:[A-Za-z_]+\.[a-z_]+(?:, )?)+\)")


def cli_message(exc: BaseException, parser: argparse.ArgumentParser | None = None) -> str:
    """The one-line error of the command line for a library error.

    * A Python keyword remedy (``on_infeasible='nearest'``) is given as the flag of the
      subcommand that sets it (``--on-infeasible nearest``) when there is one, or as
      the flag an option declares for it (its ``remedy_for``: ``limits='ignore'`` ->
      ``--on-infeasible nearest``); "pass x='y'" remedies that no flag sets and
      references to the Python API ("(see Arm.nearest_feasible)") are left out. A
      parameter-file key that a flag sets (``filter.window_s``, the option's
      ``config_key``) names that flag, and so does a message that starts with the
      library's argument name (``body_mass must be > 0`` -> ``--mass must be > 0``).
    * A 0-based sample index that the error carries (``exc.index``) and names in its
      text (``sample 43``, ``index (43,)``) becomes the 1-based data row of the input
      (``data row 44``: the spreadsheet row below the header).
    * An unreachable distance about 1000 times the arm's reach gets a unit hint.
    """
    from ._common import flat_index, name_rows

    message = str(exc)
    flags: set[str] = set()
    keys: dict[str, str] = {}
    if parser is not None:
        for action in parser._actions:
            flags.update(action.option_strings)
            key = getattr(action, "config_key", None)
            if key and action.option_strings:
                keys[key] = action.option_strings[-1]

    def flag(match: re.Match) -> str:
        option = "--" + match.group(1).replace("_", "-")
        return f"{option} {match.group(2)}" if option in flags else match.group(0)

    for action in parser._actions if parser is not None else ():
        for remedy, replacement in getattr(action, "remedy_for", {}).items():
            message = message.replace(remedy, replacement)
    message = _KWARG.sub(flag, message)
    # the message starts with the library's argument name: the flag that sets it
    named = _LEADING_NAME.match(message)
    if named:
        option = "--" + _LIBRARY_NAMES.get(named.group(1), named.group(1)).replace("_", "-")
        if option in flags:
            message = option + (" " if named.group(2) == " = " else named.group(2)) + \
                message[named.end():]
    # what is left of the library's Python-only remedies: no flag sets them
    message = _PYTHON_REMEDY.sub("", message)
    message = _API_REFERENCE.sub("", message)
    for key, option in keys.items():
        message = re.sub(rf"(?<![\w.-]){re.escape(key)}\b",
                         f"{option} (the key {key} of the package's parameter file)", message)
    index = flat_index(exc)
    if index is not None:
        message = name_rows(message, index)
    hint = unit_hint(exc)
    if not hint:
        # a flag of the command that turns this error into a flagged answer (its
        # ``remedy_for_error``: error class -> sentence); not when the unit is suspect
        for action in parser._actions if parser is not None else ():
            for kind, remedy in getattr(action, "remedy_for_error", {}).items():
                if isinstance(exc, kind) and remedy not in message:
                    hint = " " + remedy
    if hint and not message.rstrip().endswith((".", "!", "?")):
        message = message.rstrip() + "."  # the hint is a sentence of its own
    return message + hint


def unit_hint(exc: BaseException) -> str:
    """A hint at the likely unit mistake behind an error ("" when none is likely).

    * An unreachable distance (:class:`UnreachableError` ``value``, ``upper``) that is
      within reach once divided by 1000 or 100: millimetres or centimetres given where
      metres are read; any distance over 100 times the reach: millimetres.
    * A joint angle (:class:`JointLimitError` ``value``) beyond one turn: degrees given
      where radians are read.
    """
    from ..exceptions import JointLimitError, UnreachableError

    value = getattr(exc, "value", None)
    if not isinstance(value, int | float) or isinstance(value, bool):
        return ""
    if isinstance(exc, UnreachableError):
        lower, upper = getattr(exc, "lower", None) or 0.0, getattr(exc, "upper", None)
        if not isinstance(upper, int | float) or upper <= 0 or value <= 10 * upper:
            return ""
        fits = [(factor, unit) for factor, unit in ((1000, "millimetres"), (100, "centimetres"))
                if lower <= value / factor <= upper]
        if not fits and value <= 100 * upper:
            return ""
        # both may fit: the one that puts the wrist where it usually is, at 0.7 of the reach
        fits.sort(key=lambda fu: abs(math.log(value / fu[0] / (0.7 * upper))))
        factor, unit = fits[0] if fits else (1000, "millimetres")
        return (f" Hint: that is about {value / upper:.0f} times the arm's reach; are the "
                f"positions in {unit}? The command line reads metres: divide them by "
                f"{factor}.")
    if isinstance(exc, JointLimitError) and abs(value) > 2 * math.pi:
        return (f" Hint: {value:.4g} rad is {abs(value) / (2 * math.pi):.1f} turns; are the "
                "angles in degrees where radians are read? Columns q1..q7 are read in "
                "radians; name them q1_deg..q7_deg for degrees.")
    return ""


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the process exit code.

    Library errors (:class:`~armposture.exceptions.ArmPostureError`) and file-system
    errors (``OSError``: a path that cannot be read or written) are printed as one
    line on standard error with exit code 2; anything else is a bug and keeps its
    traceback.
    """
    import shlex

    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    args.command_line = shlex.join(["armposture", *argv])
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 1
    try:
        return int(args.func(args) or 0)
    except ArmPostureError as exc:
        choices = (getattr(parser._subparsers._group_actions[0], "choices", None)
                   if parser._subparsers is not None else None)
        command = choices.get(args.command) if isinstance(choices, dict) else None
        print(f"armposture {args.command}: error: {cli_message(exc, command)}",
              file=sys.stderr)
        return 2
    except OSError as exc:  # a path the library did not wrap: still one clear line
        where = f" {exc.filename}" if exc.filename else ""
        print(f"armposture {args.command}: error:{where}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"armposture {args.command}: interrupted", file=sys.stderr)
        return 130
