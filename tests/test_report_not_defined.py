"""The report never shows a bare NaN to the reader: a value that is not defined (NaN in
a study's CSV or JSON file, or in a metric) reads "n/a" with a line saying what it means.

Found by a reviewer on the quick report: the reaching table of the combined estimator
(no paper bounds) and the drawing tables of Figs 10-11 (motions with no plane) showed
"nan" cells.
"""

from __future__ import annotations

import html as html_lib
import json
import re
from pathlib import Path

from armposture.report import Section
from armposture.report.html import NOT_DEFINED, format_value, render_report
from armposture.report.reproduce import StudyOutcome

NAN_WORD = re.compile(r"\b[-+]?nan\b", re.I)


def _visible(page: str) -> str:
    page = re.sub(r"<(style|script)\b.*?</\1>", " ", page, flags=re.S)
    return " ".join(html_lib.unescape(re.sub(r"<[^>]+>", " ", page)).split())


def _render(tmp_path: Path, metrics: dict[str, float]) -> str:
    (tmp_path / "demo").mkdir()
    (tmp_path / "demo" / "bounds.csv").write_text(
        "estimator,median_deg,bound_deg\none,1.5,5.0\ncombined,2.5,nan\n", encoding="utf-8")
    (tmp_path / "demo" / "same.csv").write_text(
        "estimator,bound_deg\none,NaN\ntwo,NaN\n", encoding="utf-8")
    (tmp_path / "demo" / "summary.json").write_text(
        json.dumps({"median_deg": 1.5, "plane": {"azimuth_deg": float("nan")}}),
        encoding="utf-8")
    section = Section("demo", "Demo", "simulated", metrics=metrics, tables={
        "bounds per estimator": Path("demo/bounds.csv"),
        "a column not defined": Path("demo/same.csv"),
        "summary (JSON)": Path("demo/summary.json")})
    return render_report([StudyOutcome("demo", "ok", 1.0, section=section)], {"quick": True},
                         root=tmp_path)


def test_format_value_names_undefined_and_infinite_values():
    assert format_value(float("nan")) == NOT_DEFINED == "n/a"
    assert format_value(float("inf")) == "infinite"
    assert format_value(float("-inf")) == "-infinite"
    assert format_value(0.123456) == "0.1235"


def test_no_nan_reaches_the_reader(tmp_path):
    page = _render(tmp_path, {"median_deg": 1.5, "azimuth_deg": float("nan")})
    text = _visible(page)
    assert NAN_WORD.search(text) is None, NAN_WORD.search(text)
    # the CSV cell, the constant column and the metric all read n/a ...
    assert "combined 2.5 n/a" in text
    assert "bound_deg = n/a" in text
    assert "azimuth_deg n/a" in text
    # ... and the reader is told what n/a means; JSON shows null with its meaning
    assert text.count("n/a: not defined for this row") == 2
    assert '"azimuth_deg": null' in text
    assert "null: not defined (the file holds no number there)" in text


def test_tables_without_nan_carry_no_note(tmp_path):
    (tmp_path / "demo").mkdir()
    (tmp_path / "demo" / "t.csv").write_text("a,b\n1,2\n3,4\n", encoding="utf-8")
    section = Section("demo", "Demo", "simulated", tables={"t": Path("demo/t.csv")})
    page = render_report([StudyOutcome("demo", "ok", 1.0, section=section)], {"quick": True},
                         root=tmp_path)
    assert "not defined" not in _visible(page)


def test_a_statement_row_says_why_its_difference_is_empty(tmp_path):
    from armposture.report import Comparison
    from armposture.report.html import STATEMENT_DIFFERENCE

    section = Section("demo", "Demo", "simulated", comparisons=[
        Comparison("symmetry", 0.26, "approximately symmetric", "deg", "", "004 Fig 9"),
        Comparison("error", 0.4, "< 5", "deg", "", "004 Fig 12")])
    text = _visible(render_report([StudyOutcome("demo", "ok", 1.0, section=section)],
                                  {"quick": True}, root=tmp_path))
    assert text.count(STATEMENT_DIFFERENCE) == 1
    assert "inside: 4.6 below the bound" in text


def test_a_paper_spread_is_written_as_the_report_writes_its_own():
    assert format_value("0.181 +- 0.048") == "0.181 ± 0.048"
    assert format_value("1.306+-0.04") == "1.306 ± 0.04"
    assert format_value("< 5") == "< 5"


def test_the_missing_data_block_says_which_folder_was_looked_at(tmp_path, monkeypatch):
    from armposture.report.reproduce import _data_folder

    empty = tmp_path / "empty"
    empty.mkdir()
    monkeypatch.setenv("ARMPOSTURE_DATA", str(empty))
    folder, why = _data_folder()
    assert folder is None
    assert why == (f"the folder named by ARMPOSTURE_DATA, {empty}, holds none of the "
                   "subfolders pyomeca/, kineticstoolkit/, rotations/, ue_adl/")
    monkeypatch.setenv("ARMPOSTURE_DATA", str(tmp_path / "nowhere"))
    folder, why_nowhere = _data_folder()
    assert folder is None
    assert why_nowhere.endswith(f"{tmp_path / 'nowhere'}, does not exist")
    page = render_report([], {"quick": True, "data_folder": None, "data_folder_why": why},
                         root=tmp_path)
    text = _visible(page)
    assert f"Why: {why}, so the rows and figures" in text
    # without the reason (an older caller) the general sentence stays
    text = _visible(render_report([], {"quick": True, "data_folder": None}, root=tmp_path))
    assert "Why: neither the folder named by ARMPOSTURE_DATA nor ../shared/data" in text
