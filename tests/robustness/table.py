"""The table of case classes of the robustness suite, for ``docs/robustness.md``.

``python -m tests.robustness.table --write`` rewrites the table in the docs;
``test_docs_table.py`` fails when the docs differ from what the suite holds.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

if __package__ in (None, ""):  # run as a script
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    __package__ = "tests.robustness"

from . import test_c3d_fuzz, test_cli_files, test_issue_cases, test_wrist_c3d  # noqa: E402
from ._cases import BAD_VARIANTS, argument_cases, specs  # noqa: E402
from .test_bad_arguments import SETTINGS  # noqa: E402

DOC = Path(__file__).resolve().parents[2] / "docs" / "robustness.md"
START, END = "<!-- robustness-table:start -->", "<!-- robustness-table:end -->"

_TYPES = "text where a number is expected, numbers where text is expected, unknown choices"
#: Argument variants grouped into the classes shown in the docs.
VARIANT_CLASSES = {
    "None": "None where a value is required",
    "text": _TYPES,
    "number": _TYPES,
    "unknown text": _TYPES,
    "complex": "complex numbers (imaginary part would be lost)",
    "nan": "NaN",
    "inf": "infinity",
    "wrong shape": "wrong shapes (last axis, ragged, array for a scalar, length)",
    "ragged": "wrong shapes (last axis, ragged, array for a scalar, length)",
    "array": "wrong shapes (last axis, ragged, array for a scalar, length)",
    "wrong length": "wrong shapes (last axis, ragged, array for a scalar, length)",
    "zero or negative": "out of range (zero, negative, fractional counts, booleans)",
    "negative": "out of range (zero, negative, fractional counts, booleans)",
    "fraction": "out of range (zero, negative, fractional counts, booleans)",
    "bool": "out of range (zero, negative, fractional counts, booleans)",
    "not orthonormal": "invalid rotations (not orthonormal, reflections, non-unit quaternions)",
    "reflection": "invalid rotations (not orthonormal, reflections, non-unit quaternions)",
    "not unit": "invalid rotations (not orthonormal, reflections, non-unit quaternions)",
    "missing": "bad files (None, missing, a folder, empty, random bytes)",
    "directory": "bad files (None, missing, a folder, empty, random bytes)",
    "empty": "bad files (None, missing, a folder, empty, random bytes)",
    "garbage": "bad files (None, missing, a folder, empty, random bytes)",
    "decreasing": "time columns that decrease",
    "a file": "bad files (None, missing, a folder, empty, random bytes)",
    "wrong items": _TYPES,
    "unknown items": _TYPES,
    "empty list": "empty sequences (no trials, no loads, no seeds)",
    "off grid": "out of range (zero, negative, fractional counts, booleans)",
}


#: The row of the cases that fail today (run as xfail; not counted in the total).
GAPS = "known gaps: cases that fail today (xfail, not in the total)"


def rows() -> list[tuple[str, int, str]]:
    """(class, number of distinct cases, where it is tested)."""
    by_class: dict[str, int] = {}
    kinds = {sp.name: sp.kinds for sp in specs()}
    known = {sp.name: sp.known for sp in specs()}
    gaps = 0
    for name, arg, variant in argument_cases():
        if (arg, variant) in known[name]:
            gaps += 1  # runs as xfail: a gap, not a passing case
            continue
        cls = VARIANT_CLASSES[variant]
        if variant == "None" and kinds[name][arg].endswith(("path", "folder")):
            cls = VARIANT_CLASSES["missing"]
        by_class[cls] = by_class.get(cls, 0) + 1
    out = [(cls, n, "test_bad_arguments.py (hypothesis)") for cls, n in sorted(by_class.items())]
    out.append((GAPS, gaps, "test_bad_arguments.py (hypothesis)"))
    out += [(c, n, "test_issue_cases.py") for c, n in test_issue_cases.CASE_CLASSES.items()]
    out += [(c, n, "test_c3d_fuzz.py") for c, n in test_c3d_fuzz.CASE_CLASSES.items()]
    out += [(c, n, "test_wrist_c3d.py") for c, n in test_wrist_c3d.CASE_CLASSES.items()]
    out += [(c, n, "test_cli_files.py") for c, n in test_cli_files.CASE_CLASSES.items()]
    return out


def table() -> str:
    """The markdown table (between the markers of the docs)."""
    lines = [
        "| class of cases | distinct cases | test module |",
        "|---|---:|---|",
    ]
    total = 0
    for cls, n, where in rows():
        lines.append(f"| {cls} | {n} | `{where}` |")
        total += 0 if cls == GAPS else n
    lines.append(f"| **total** | **{total}** | |")
    n_specs = len(specs())
    n_args = sum(len(sp.kinds) for sp in specs())
    lines += [
        "",
        f"The argument cases cover {n_specs} public callables and {n_args} of their "
        f"arguments ({len(BAD_VARIANTS)} argument kinds); hypothesis draws up to "
        f"{SETTINGS.max_examples} concrete values for each (derandomized, so every run "
        f"draws the same values).",
    ]
    return "\n".join(lines)


def current_section(text: str) -> str:
    """The part of ``text`` between the markers."""
    a, b = text.index(START) + len(START), text.index(END)
    return text[a:b].strip("\n")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--write", action="store_true", help="rewrite docs/robustness.md")
    args = parser.parse_args(argv)
    text = DOC.read_text(encoding="utf-8")
    a, b = text.index(START) + len(START), text.index(END)
    new = text[:a] + "\n" + table() + "\n" + text[b:]
    if args.write:
        DOC.write_text(new, encoding="utf-8")
        return 0
    print(table())
    return 0 if new == text else 1


if __name__ == "__main__":
    raise SystemExit(main())
