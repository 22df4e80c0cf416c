"""The report a reviewer reads (``armposture reproduce --quick``): no internal references,
every figure captioned, every comparison with a paper value has its difference, every
row outside the paper's range says specifically why, numbers from random draws carry
their spread over seeds.

The checks are plain functions (:func:`problems`), first shown to catch each fault on a
page rendered from a synthetic study, then run on the real quick report.
"""

from __future__ import annotations

import html as html_lib
import re
import subprocess
import sys
from pathlib import Path

import pytest

from armposture.exceptions import InputError
from armposture.report import Comparison, Section
from armposture.report.html import render_report
from armposture.report.reproduce import StudyOutcome
from armposture.report.section import ONE_SEED, compare, has_paper_value, over_seeds

INTERNAL = re.compile(r"\bissues?\b|seeds README|\(issue target\)", re.I)
FIGURE = re.compile(r"<figure\b[^>]*>(.*?)</figure>", re.S)
CAPTION = re.compile(r"<figcaption>(.*?)</figcaption>", re.S)
ROW = re.compile(r"<tr>(.*?)</tr>", re.S)
CELL = re.compile(r"<td[^>]*>(.*?)</td>", re.S)
COMPARISONS = re.compile(r"<table class='comparisons'>(.*?)</table>", re.S)
VERDICT = re.compile(r'class="verdict-([a-z-]+)"')
#: Words that say nothing about a cause: a why made of these and numbers restates the
#: difference (``"diff +0.05 N m (+48 %); model SD 0.01 over 3 seeds"``).
NO_CAUSE = frozenset("""
    the and for from with over under per its our ours paper paper's model mean median sd
    seed seeds diff difference percent percentage points within not deg above below bound
    outside inside range exact recovery error errors differs differ reproduced value values
    simulated subjects subject quick run noisy full size trial trials raw gives change
    number numbers this that than are was were has have""".split())


def why_problem(quantity: str, why: str, difference: str) -> str | None:
    """Why an out-of-range row's why-cell is not a specific cause (None when it is one).

    An honest heuristic: the cell must not be empty, must hold at least six distinct
    words that are neither numbers, units nor generic report words (:data:`NO_CAUSE`),
    and must not repeat the difference (the difference column says it already).
    """
    if not why or why == "not explained yet":
        return f"{quantity!r}: outside the paper's range with no why"
    words = {w.lower() for w in re.findall(r"[A-Za-z][A-Za-z_'-]{2,}", why)}
    cause = words - NO_CAUSE
    if len(cause) < 6:
        return (f"{quantity!r}: the why {why!r} only restates numbers (words beyond them: "
                f"{sorted(cause)})")
    head = difference.split(" (")[0].strip()
    if (head and re.search(r"\d", head) and head in why) or re.search(
            r"\bdiff(erence)?\s*[-+]?\d", why, re.I):
        return f"{quantity!r}: the why {why!r} repeats the difference {difference!r}"
    return None


def text_of(fragment: str) -> str:
    return " ".join(html_lib.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())


def problems(page: str) -> list[str]:
    """Everything a reviewer should not find in the report page."""
    found = []
    visible = text_of(re.sub(r"<(style|script)\b.*?</\1>", " ", page, flags=re.S))
    for m in INTERNAL.finditer(visible):
        around = visible[max(0, m.start() - 60):m.end() + 40]
        found.append(f"internal reference {m.group(0)!r}: ...{around}...")
    for m in FIGURE.finditer(page):
        cap = CAPTION.search(m.group(1))
        words = text_of(cap.group(1)).replace("(full size)", "").split() if cap else []
        src = re.search(r'src="([^"]+)"', m.group(1))
        stem = Path(src.group(1)).stem.replace("_", " ") if src else ""
        if len(words) < 6 or " ".join(words).lower() in (stem.lower(), stem.lower()[6:]):
            found.append(f"figure {src.group(1) if src else '?'} without a real caption: "
                         f"{' '.join(words)!r}")
    out_of_range: list[tuple[str, str]] = []
    for table in COMPARISONS.findall(page):
        for row in ROW.findall(table):
            raw = CELL.findall(row)
            cells = [text_of(c) for c in raw]
            if len(cells) < 6:
                continue  # the header row
            quantity, paper, diff, why = cells[0], cells[2], cells[4], cells[5]
            if has_paper_value(paper) and (not diff or diff.startswith("not comparable")):
                found.append(f"comparison {quantity!r}: paper {paper!r} but no difference")
            verdict = VERDICT.search(raw[4])
            if verdict and verdict.group(1) in ("differs", "not-reproduced"):
                difference = text_of(re.sub(r"<br>.*", "", raw[4], flags=re.S))
                if problem := why_problem(quantity, why, difference):
                    found.append(problem)
                out_of_range.append((quantity, why))
    # one sentence pasted on many rows explains none of them
    whys = [w for _, w in out_of_range if w]
    for why in sorted(set(whys)):
        if whys.count(why) >= 3:
            found.append(f"the same why on {whys.count(why)} rows outside the paper's range "
                         f"(not specific to any): {why!r}")
    return found


def _fig(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    # a minimal valid PNG header is enough for the page (never opened here)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 32)
    return path


def _page(tmp_path: Path, *, caption: str, paper, note: str = "", ours="0.4 / 0.5",
          rows: int = 1) -> str:
    section = Section("demo", "Demo", "simulated", figures=[
        (Path("demo/fig_one.png"), caption)],
        comparisons=[Comparison(f"error {k}", ours, paper, "deg", note, "004 Fig 12")
                     for k in range(rows)])
    _fig(tmp_path / "demo" / "fig_one.png")
    return render_report([StudyOutcome("demo", "ok", 1.0, section=section)],
                         {"quick": True}, root=tmp_path)


def test_the_checks_catch_each_fault_on_a_synthetic_page(tmp_path):
    good = _page(tmp_path, caption="Swivel angle against time for the two estimators, "
                 "look for the blue curve below the red one", paper="0.4 / 0.5")
    assert problems(good) == []
    assert any("without a real caption" in p for p in
               problems(_page(tmp_path, caption="fig one", paper="0.5 / 0.5")))
    assert any("internal reference" in p for p in problems(_page(
        tmp_path, caption="a long enough caption that says what to look at",
        paper="0.5 / 0.5", note="see issue 3")))
    assert any("seeds README" in p for p in problems(_page(
        tmp_path, caption="a long enough caption that says what to look at",
        paper="about 2 (seeds README)", note="")))
    # a paper value the difference cannot be computed for is flagged
    assert any("no difference" in p for p in problems(_page(
        tmp_path, caption="a long enough caption that says what to look at",
        paper="0.5 / 0.5 / 0.7")))


def test_an_out_of_range_row_needs_a_specific_why(tmp_path):
    caption = "a long enough caption that says what to look at"

    def found(note: str, rows: int = 1) -> list[str]:
        return problems(_page(tmp_path, caption=caption, paper="< 0.2", ours=0.4, note=note,
                              rows=rows))

    cause = ("the simulated load cell has a constant offset which the regression's "
             "intercept cannot tell from the residual torque")
    assert found(cause) == []
    assert any("no why" in p for p in found(""))
    for restating in ("diff +0.2 deg (+100 %); model SD 0.01 over 3 simulated subjects",
                      "mean over 1 seed(s); raw b +29.9 %", "0 (exact recovery)",
                      "OUTSIDE: 0.2 above the bound"):
        assert any("restates" in p or "repeats" in p for p in found(restating)), restating
    # words enough, but the difference pasted in
    assert any("repeats the difference" in p for p in found(
        f"{cause}: OUTSIDE: 0.2 above the bound"))
    # the same sentence on every row explains none
    assert any("same why on 3 rows" in p for p in found(cause, rows=3))
    # a row inside the paper's range needs no why
    assert problems(_page(tmp_path, caption=caption, paper="< 5", ours=0.4, note="")) == []


def test_numbers_over_seeds_show_their_mean_sd_and_range(tmp_path):
    # independent arithmetic: mean 17.27, SD sqrt((3.967^2 + 4.233^2 + 0.267^2) / 2) = 4.11
    assert over_seeds([13.3, 21.5, 17.0]) == (
        17.3, "± 4.1 (SD over 3 seeds; min to max 13.3 to 21.5)")
    assert over_seeds([[1.0, 10.0], [3.0, 14.0]], digits=0) == (
        "2 / 12", "± 1 / ± 3 (SD over 2 seeds; min to max 1 to 3 / 10 to 14)")
    assert over_seeds([2.5]) == (2.5, ONE_SEED)
    with pytest.raises(InputError, match="finite"):
        over_seeds([1.0, float("nan")])
    with pytest.raises(InputError, match="n_seeds"):
        over_seeds([])
    section = Section("demo", "Demo", "simulated", comparisons=[
        Comparison("a", 17.3, 17.0, "deg", "", "", "± 4.1 (SD over 3 seeds; min to max 13.3 "
                   "to 21.5)"),
        Comparison("b", 2.5, 3.0, "deg", "", "", ONE_SEED)])
    page = render_report([StudyOutcome("demo", "ok", 1.0, section=section)], {"quick": True},
                         root=tmp_path)
    rows = [CELL.findall(r) for r in ROW.findall(COMPARISONS.search(page).group(1))][1:]
    assert "SD over 3 seeds" in rows[0][1] and "13.3 to 21.5" in text_of(rows[0][1])
    assert "one-seed" in rows[1][1] and "not estimated" in text_of(rows[1][1])


def test_differences_are_computed_from_the_numbers():
    # independent arithmetic: 25.26 - 15 = 10.26 above a bound of 15 (68 % of it)
    assert compare(25.26, "< 15") == ("OUTSIDE: 10.3 above the bound (68 % of it)",
                                      "not reproduced")
    assert compare(1.71, "< 5")[1] == "reproduced"
    assert compare(2.5, 3.0) == ("-0.5 (-17 %)", "differs")
    assert compare(0.0543, 0.055)[1] == "reproduced"          # -1.3 %
    assert compare("1.356 / 0.483", "1.306 / 0.553")[0] == "+0.05 (+4 %) / -0.07 (-13 %)"
    assert compare(0.1632, "0.017-0.05 (1-3 deg)")[1] == "not reproduced"
    assert compare(0.03, "0.017-0.05")[1] == "reproduced"
    assert compare(1.20, "1.306 +- 0.04")[1] == "differs"    # 2.65 SD away
    assert compare(1.25, "1.306 +- 0.04")[1] == "reproduced"  # 1.4 SD
    assert compare(0.2, "small") == ("", "")
    # our range over seeds against the paper's number: inside it, or how far
    assert compare("15.8-21.5 / 45.9-51.9", "17 / 49")[1] == "reproduced"
    assert compare("12.0-14.0", "17") == ("our range 12 to 14 misses 17 by -3 (-18 %)",
                                          "differs")
    assert not has_paper_value("(not in the paper; our target < 5)")


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("content") / "report"
    r = subprocess.run([sys.executable, "-m", "armposture", "reproduce", "--quick", "-o",
                        str(out), "--no-progress"], capture_output=True, text=True,
                       timeout=900)
    assert (out / "index.html").is_file(), r.stderr[-2000:]
    return out


def test_the_quick_report_has_no_internal_reference_uncaptioned_figure_or_empty_difference(
        quick_report):
    page = (quick_report / "index.html").read_text(encoding="utf-8")
    assert len(FIGURE.findall(page)) >= 10 and len(COMPARISONS.findall(page)) >= 3
    found = problems(page)
    assert not found, "\n".join(found)


def test_the_quick_report_gives_the_spread_over_seeds_of_the_simulated_studies(quick_report):
    page = (quick_report / "index.html").read_text(encoding="utf-8")
    for key in ("reaching", "drawing", "wrist"):
        section = page[page.index(f'<section id="{key}">'):]
        section = section[:section.index("</section>")]
        seeds = [int(n) for n in re.findall(r"SD over (\d+) seeds", section)]
        assert seeds and max(seeds) >= 3, f"{key}: no number with its spread over seeds"
    # the drawing study's Fig 8 row: mean over the seeds, its SD and range beside it
    drawing = page[page.index('<section id="drawing">'):]
    row = next(r for r in ROW.findall(drawing) if "180 deg out of phase" in r)
    assert re.search(r"± [\d.]+ \(SD over [3-9] seeds; min to max", text_of(row))


def test_the_quick_report_summary_lists_what_is_not_reproduced_and_why(quick_report):
    page = (quick_report / "index.html").read_text(encoding="utf-8")
    summary = re.search(r"<div class='summary'>(.*?)</div>", page, re.S)
    assert summary, "no summary at the top"
    text = text_of(summary.group(1))
    assert re.search(r"\d+ of our numbers have a value in the papers", text)
    # every row that is outside the paper's bound appears in the summary with its why
    for table in COMPARISONS.findall(page):
        for row in ROW.findall(table):
            cells = [text_of(c) for c in CELL.findall(row)]
            if len(cells) >= 6 and cells[4].startswith("OUTSIDE"):
                assert cells[0] in text and "Why:" in text, cells[0]
                assert cells[5], f"{cells[0]}: outside the paper's range with no why"


DOCS = [Path(__file__).resolve().parents[1] / "README.md",
        *sorted((Path(__file__).resolve().parents[1] / "docs").glob("*.md"))]
TAG = re.compile(r"([-+]?\d+(?:\.\d+)?)\s*<!-- quick report: (\w+)\.(\w+)( percent)? -->")


def tagged_numbers() -> list[tuple[str, float, int, str, str, bool]]:
    """``(file, shown value, decimals, study, metric, percent)`` of every tagged number."""
    out = []
    for path in DOCS:
        for m in TAG.finditer(path.read_text(encoding="utf-8")):
            shown = m.group(1)
            decimals = len(shown.split(".")[1]) if "." in shown else 0
            out.append((path.name, float(shown), decimals, m.group(2), m.group(3),
                        bool(m.group(4))))
    return out


def test_the_docs_tag_numbers_of_the_report():
    assert len(tagged_numbers()) >= 4  # the check below is not vacuous


def test_numbers_in_the_docs_equal_the_quick_report(quick_report):
    import json

    metrics = json.loads((quick_report / "metrics.json").read_text(encoding="utf-8"))
    wrong = []
    for name, shown, decimals, study, key, percent in tagged_numbers():
        value = metrics["studies"][study]["metrics"][key] * (100.0 if percent else 1.0)
        if round(value, decimals) != shown:
            wrong.append(f"{name}: {shown} for {study}.{key}, the report has "
                         f"{round(value, decimals)}")
    assert not wrong, "\n".join(wrong)


def _tiny(out_dir: Path, *, quick: bool, progress=None) -> Section:
    return Section("tiny", "Tiny", "simulated")


def test_without_the_recordings_the_report_says_what_is_missing_and_how_to_get_it(
        tmp_path, monkeypatch):
    from armposture.report.reproduce import reproduce

    empty = tmp_path / "no_data"
    empty.mkdir()
    monkeypatch.setenv("ARMPOSTURE_DATA", str(empty))
    report = reproduce(tmp_path / "r", quick=True, scenes=False, show_progress=False,
                       studies={"tiny": _tiny})
    text = text_of(report.index.read_text(encoding="utf-8"))
    assert "Not available: the real recordings" in text
    assert "Why:" in text and "How to get them" in text and "ARMPOSTURE_DATA" in text


def test_with_the_recordings_the_report_names_their_folder(tmp_path, monkeypatch):
    from armposture.report.reproduce import reproduce

    data = tmp_path / "data"
    (data / "pyomeca").mkdir(parents=True)
    monkeypatch.setenv("ARMPOSTURE_DATA", str(data))
    report = reproduce(tmp_path / "r", quick=True, scenes=False, show_progress=False,
                       studies={"tiny": _tiny})
    text = text_of(report.index.read_text(encoding="utf-8"))
    assert f"Real recordings read from {data}" in text
    assert "Not available" not in text


def test_figures_open_full_size_and_multi_panel_figures_take_the_full_width(quick_report):
    import struct

    page = (quick_report / "index.html").read_text(encoding="utf-8")
    figures = re.findall(r"<figure( class='wide')?><a href=\"([^\"]+)\"[^>]*>"
                         r"<img src=\"([^\"]+)\"", page)
    assert len(figures) == len(FIGURE.findall(page)) >= 10  # every figure is a link
    for wide, link, src in figures:
        assert link == src
        with open(quick_report / src, "rb") as handle:
            width, height = struct.unpack(">II", handle.read(24)[16:24])
        # independent of the renderer's rule: a figure twice as wide as high is multi-panel
        if width >= 2 * height:
            assert wide, f"{src} ({width} x {height} px) is not shown full width"
