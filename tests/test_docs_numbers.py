"""Numbers in the docs are the report's: each tagged number is checked against it.

A number that comes from the report carries a tag right after it, invisible on the
rendered page, naming where the report has it:

* ``13.3<!-- full report: reaching_summary/criterion_two_max_deg/S5 -->``: a number
  of the default-size run, read from ``tests/reference/metrics_full.json`` (made
  from one ``armposture reproduce`` run, see :func:`full_reference`); the path goes
  down its keys (list items by their index). ``*100`` after a path scales it
  (a fraction shown in %), ``max(P1, P2, ...)`` is the largest of several values and
  ``range(P)`` the smallest and largest of a mapping or list, shown as ``a-b``.
  Two expressions for two numbers shown as ``a-b`` (or ``a to b``).
* ``0.37<!-- quick report: criteria.optimum_max_swivel_difference_deg -->``: a number of
  the quick run, read from ``tests/reference/metrics_quick.json`` (the numbers
  ``tests/test_reproduce.py`` keeps equal to ``armposture reproduce --quick``);
  `` percent`` after the key scales it by 100.
* A comment line ``<!-- full report table: PATH; rows: R1, R2, -; cols: C1, C2 -->``
  right above a Markdown table tags every number in its body: the cell of row ``i``
  (not counting the header) and column ``j + 1`` (the first column holds the labels)
  is ``PATH`` with ``{row}`` and ``{col}`` replaced by the ``i``-th row and ``j``-th
  column name; a row or column named ``-`` is not checked. ``P1 & P2`` for cells of
  two numbers (``29.4 (7.9)``: a mean and its SD; a cell of one number is ``P1``).

The shown number must equal the report's value rounded to the shown decimals, so a
doc cannot drift from the report. The expected values are never typed here: the
test reads the number from the doc and the value from the stored report.

The full reference is regenerated from a run of the default-size report with
``python tests/test_docs_numbers.py DIR`` (``DIR`` from ``armposture reproduce -o
DIR``; about 5 minutes on 2 cores), which also prints every tagged number that moved.
"""

from __future__ import annotations

import csv
import json
import math
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FULL = ROOT / "tests" / "reference" / "metrics_full.json"
QUICK = ROOT / "tests" / "reference" / "metrics_quick.json"

NUMBER = r"[-+]?\d+(?:\.\d+)?"
UNIT = r"\s*(?:%|°|deg|N m|kg m\^2)?\s*"
FULL_TAG = re.compile(r"<!-- full report: (.*?) -->")
QUICK_TAG = re.compile(rf"({NUMBER})\s*<!-- quick report: (\w+)\.(\w+)( percent)? -->")
TABLE_TAG = re.compile(r"^[ \t]*<!-- full report table: (.*?); rows: (.*?); cols: (.*?) -->\n"
                       r"((?:[ \t]*\|.*\|\n)+)", re.M)
ONE = re.compile(rf"({NUMBER}){UNIT}$")
TWO = re.compile(rf"({NUMBER}){UNIT}(?:-|–| to ){UNIT}({NUMBER}){UNIT}$")


def lookup(reference: dict, path: str):
    """The value at ``a/b/3/c`` in the reference (list items by index)."""
    value = reference
    for key in path.strip().split("/"):
        if isinstance(value, list):
            value = value[int(key)]
        elif key in value:
            value = value[key]
        else:
            raise KeyError(f"{path}: no key {key!r} (there are {sorted(value)[:12]} ...)")
    return value


def evaluate(reference: dict, expression: str) -> list[float]:
    """The number(s) a tag expression names: ``P``, ``P*100``, ``max(P, ...)``, ``range(P)``."""
    expression = expression.strip()
    if expression.startswith("range(") and expression.endswith(")"):
        values = lookup(reference, expression[6:-1])
        values = list(values.values()) if isinstance(values, dict) else list(values)
        return [float(min(values)), float(max(values))]
    if expression.startswith("max(") and expression.endswith(")"):
        return [max(float(lookup(reference, p)) for p in expression[4:-1].split(","))]
    path, _, scale = expression.partition("*")
    return [float(lookup(reference, path)) * (float(scale) if scale else 1.0)]


def split_expressions(body: str) -> list[str]:
    """The tag's expressions, split at spaces outside parentheses."""
    parts, depth, current = [], 0, ""
    for char in body.strip():
        depth += (char == "(") - (char == ")")
        if char == " " and depth == 0:
            if current:
                parts.append(current)
            current = ""
        else:
            current += char
    return parts + ([current] if current else [])


def decimals(shown: str) -> int:
    return len(shown.split(".")[1]) if "." in shown else 0


def same_at_shown_precision(shown: str, value: float) -> bool:
    """Whether ``value`` printed with the decimals of ``shown`` is ``shown``."""
    if not math.isfinite(value):
        return False
    return float(f"{value:.{decimals(shown)}f}") == float(shown)


def full_tags() -> list[tuple[str, int, list[str], list[str]]]:
    """``(file, line, shown numbers, expressions)`` of every inline full-report tag."""
    found = []
    for path in DOCS:
        text = path.read_text(encoding="utf-8")
        for m in FULL_TAG.finditer(text):
            before = text[max(0, m.start() - 60):m.start()]
            expressions = split_expressions(m.group(1))
            numbers = sum(2 if e.startswith("range(") else 1 for e in expressions)
            shown = (TWO if numbers == 2 else ONE).search(before)
            line = text.count("\n", 0, m.start()) + 1
            found.append((path.name, line, list(shown.groups()) if shown else [], expressions))
    return found


def table_tags() -> list[tuple[str, int, str, str]]:
    """``(file, line, shown cell, path)`` of every number in a tagged table."""
    found = []
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        for m in TABLE_TAG.finditer(text):
            path = m.group(1).strip()
            rows = [r.strip() for r in m.group(2).split(",")]
            cols = [c.strip() for c in m.group(3).split(",")]
            lines = m.group(4).splitlines()[2:]  # below the header and its rule
            first = text.count("\n", 0, m.start()) + 4
            assert len(lines) == len(rows), f"{doc.name}:{first}: {len(lines)} rows, " \
                                            f"the tag names {len(rows)}"
            paths = [p.strip() for p in path.split("&")]
            for i, (line, row) in enumerate(zip(lines, rows, strict=True)):
                if row == "-":
                    continue
                cells = [c.strip().strip("*") for c in line.strip().strip("|").split("|")][1:]
                for cell, col in zip(cells, cols, strict=False):
                    shown = re.findall(NUMBER, cell)
                    if not shown or col == "-":
                        continue
                    assert len(shown) <= len(paths), (
                        f"{doc.name}:{first + i}: cell {cell!r} has {len(shown)} numbers, "
                        f"the tag names {len(paths)} ({' & '.join(paths)})")
                    for number, one in zip(shown, paths, strict=False):
                        found.append((doc.name, first + i, number,
                                      one.replace("{row}", row).replace("{col}", col)))
    return found


def quick_tags() -> list[tuple[str, str, str, str, bool]]:
    """``(file, shown, study, key, percent)`` of every quick-report tag."""
    return [(p.name, m.group(1), m.group(2), m.group(3), bool(m.group(4)))
            for p in DOCS for m in QUICK_TAG.finditer(p.read_text(encoding="utf-8"))]


def test_the_docs_tag_the_numbers_they_take_from_the_report():
    # the checks below are not vacuous: the README's results and the reaching,
    # humans and criteria docs carry tags
    tagged = {name for name, *_ in full_tags()} | {name for name, *_ in table_tags()}
    assert {"README.md", "reaching.md", "humans.md"} <= tagged, tagged
    assert len(full_tags()) + len(table_tags()) >= 300
    assert len(quick_tags()) >= 4


def test_every_table_tag_stands_right_above_its_table():
    for path in DOCS:
        text = path.read_text(encoding="utf-8")
        assert text.count("<!-- full report table:") == len(TABLE_TAG.findall(text)), path.name


def test_every_full_report_tag_follows_the_numbers_it_names():
    bad = [f"{name}:{line}: tag {exprs} follows no number" for name, line, shown, exprs
           in full_tags() if not shown]
    assert not bad, "\n".join(bad)


@pytest.fixture(scope="module")
def full() -> dict:
    return json.loads(FULL.read_text(encoding="utf-8"))


def test_the_full_reference_comes_from_a_complete_default_size_run(full):
    assert full["quick"] is False and full["complete"] is True
    assert full["command"].startswith("armposture reproduce")
    assert all(s == "ok" for s in full["status"].values()), full["status"]


def test_numbers_in_the_docs_equal_the_full_report(full):
    wrong = []
    for name, line, shown, expressions in full_tags():
        values = [v for e in expressions for v in evaluate(full, e)]
        if len(values) != len(shown):
            wrong.append(f"{name}:{line}: {len(shown)} numbers shown, {len(values)} named")
            continue
        for s, v in zip(shown, values, strict=True):
            if not same_at_shown_precision(s, v):
                wrong.append(f"{name}:{line}: {s} for {' '.join(expressions)}; the full "
                             f"report has {v:.{decimals(s)}f} ({v!r})")
    for name, line, shown, path in table_tags():
        value = float(lookup(full, path))
        if not same_at_shown_precision(shown, value):
            wrong.append(f"{name}:{line}: {shown} for {path}; the full report has "
                         f"{value:.{decimals(shown)}f} ({value!r})")
    assert not wrong, "\n".join(wrong)


def test_quick_numbers_in_the_docs_equal_the_stored_quick_report():
    quick = json.loads(QUICK.read_text(encoding="utf-8"))
    wrong = []
    for name, shown, study, key, percent in quick_tags():
        value = quick["studies"][study]["metrics"][key] * (100.0 if percent else 1.0)
        if not same_at_shown_precision(shown, value):
            wrong.append(f"{name}: {shown} for {study}.{key}; the quick report has "
                         f"{value:.{decimals(shown)}f}")
    assert not wrong, "\n".join(wrong)


def test_the_checks_tell_a_drifted_number_from_a_rounded_one():
    assert same_at_shown_precision("13.3", 13.270916906846212)
    assert same_at_shown_precision("+0.42", 0.4239649084382789)
    assert not same_at_shown_precision("13.2", 13.270916906846212)
    assert not same_at_shown_precision("-0.42", 0.4239649084382789)
    assert not same_at_shown_precision("27.2", 28.27773573801219)  # the drift
    assert evaluate({"a": {"x": 2.0, "y": 1.0}}, "range(a)") == [1.0, 2.0]
    assert evaluate({"a": [0.5, 0.25]}, "a/1*100") == [25.0]
    assert evaluate({"a": 1.0, "b": {"c": 3.0}}, "max(a, b/c)") == [3.0]
    assert split_expressions("max(a, b) c") == ["max(a, b)", "c"]
    assert TWO.search("medians 11.7-13.3").groups() == ("11.7", "13.3")
    assert ONE.search("gains 18.5 deg ").group(1) == "18.5"


# -- the reference: what one default-size run of the report holds -----------------------

#: The CSV tables of the report kept in the reference: {name: (file, key columns)}.
TABLES = {
    "criteria_greedy_vs_optimum": ("criteria/criteria_greedy_vs_optimum.csv", ("reach",)),
    "humans_by_task": ("humans/summary_by_task.csv", ("task", "estimator")),
}


def _number(text: str):
    try:
        return float(text)
    except ValueError:
        return text


def full_reference(report: Path) -> dict:
    """The numbers of a default-size report folder that the docs may cite.

    ``metrics`` and ``comparisons`` per study from ``metrics.json``; the study
    summaries ``reaching_summary`` (reaching/reaching_summary.json),
    ``drawing_metrics``, ``wrist_results``, ``humans`` (its ``summary`` and
    ``trials`` count); the CSV tables of :data:`TABLES` keyed by their key columns.
    """
    metrics = json.loads((report / "metrics.json").read_text(encoding="utf-8"))
    record = json.loads((report / ".armposture-output.json").read_text(encoding="utf-8"))
    studies = metrics["studies"]
    out: dict = {
        "about": "numbers of one default-size run of the report, for tests/test_docs_numbers.py",
        "command": metrics["command"], "quick": metrics["quick"],
        "complete": metrics["complete"], "finished_utc": record.get("finished_utc"),
        "status": {k: v["status"] for k, v in studies.items()},
        "metrics": {k: v.get("metrics", {}) for k, v in studies.items()},
        "comparisons": {k: {c["quantity"]: {"ours": c["ours"], "paper": c["paper"]}
                            for c in v.get("comparisons", [])} for k, v in studies.items()},
    }
    for name, file in (("reaching_summary", "reaching/reaching_summary.json"),
                       ("drawing_metrics", "drawing/drawing_metrics.json"),
                       ("wrist_results", "wrist/wrist_results.json")):
        out[name] = json.loads((report / file).read_text(encoding="utf-8"))
    humans = json.loads((report / "humans" / "metrics.json").read_text(encoding="utf-8"))
    out["humans"] = {"summary": humans["summary"], "trials": len(humans["trials"]),
                     "subjects": len(humans["summary"]["by_subject"])}
    for name, (file, keys) in TABLES.items():
        with open(report / file, newline="", encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
        table: dict = {}
        for row in rows:
            node = table
            for key in keys[:-1]:
                node = node.setdefault(row[key], {})
            node[row[keys[-1]]] = {k: _number(v) for k, v in row.items() if k not in keys}
        out[name] = table
    return out


def main(argv: list[str] | None = None) -> int:
    """Write tests/reference/metrics_full.json from a report folder; print what moved."""
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python tests/test_docs_numbers.py REPORT_DIR  (a default-size "
              "'armposture reproduce -o REPORT_DIR')", file=sys.stderr)
        return 2
    new = full_reference(Path(argv[0]))
    if new["quick"] or not new["complete"]:
        print("the report is a quick or incomplete run; run 'armposture reproduce -o DIR'",
              file=sys.stderr)
        return 2
    moved = []
    for name, line, shown, expressions in full_tags():
        values = [v for e in expressions for v in evaluate(new, e)]
        moved += [f"{name}:{line}: {s} -> {v:.{decimals(s)}f}" for s, v in
                  zip(shown, values, strict=False) if not same_at_shown_precision(s, v)]
    from armposture.io_utils import atomic_write

    with atomic_write(FULL, "w") as handle:
        handle.write(json.dumps(new, indent=1, sort_keys=True) + "\n")
    print(f"wrote {FULL}; {len(moved)} tagged number(s) of the docs differ from it")
    for line in moved:
        print(f"  {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
