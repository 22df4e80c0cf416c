"""Rendering of the ``armposture reproduce`` report as one static HTML page.

The page links its figures (PNG) and tables (CSV) by relative paths, so the report
folder can be moved or served as it is; the 3D scenes are offline meshcat pages in
``scenes/``, embedded with ``<iframe>``. Nothing is loaded from the network.
"""

from __future__ import annotations

import csv
import html
import json
import math
import re
import struct
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .section import AGREEMENT_TOLERANCE, ONE_SEED, compare, has_paper_value

__all__ = ["render_report", "format_value", "difference", "NO_DATA_FOLDER"]

_CSS = """
body { font: 15px/1.5 system-ui, sans-serif; margin: 0 auto; max-width: 1100px;
  padding: 1em 2em 4em; color: #1d1d1f; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ddd; padding-bottom: 0.2em;
  margin-top: 2em; }
.meta { color: #555; font-size: 13px; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 13.5px; }
th, td { border: 1px solid #ccc; padding: 4px 8px; text-align: left; vertical-align: top; }
th { background: #f3f3f5; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.status-ok { color: #1a7f37; font-weight: 600; }
.status-failed { color: #cf222e; font-weight: 600; }
.status-not-available, .status-skipped { color: #9a6700; font-weight: 600; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(440px, 1fr));
  gap: 1em; }
figure { margin: 0.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; cursor: zoom-in; }
figure.wide { grid-column: 1 / -1; }
.summary { background: #f6f8fa; border: 1px solid #d0d7de; padding: 0.6em 1.2em; }
.summary li { margin: 0.2em 0; } .summary h2 { margin-top: 0.4em; }
.missing { background: #fff8e5; border: 1px solid #e7c66b; padding: 0.5em 1em; }
.verdict-reproduced { color: #1a7f37; } .verdict-not-reproduced { color: #cf222e; }
.verdict-differs { color: #9a6700; }
.spread { display: block; color: #57606a; font-size: 11.5px; }
.spread.one-seed { color: #9a6700; }
.constant { color: #555; font-size: 13px; margin: 0.3em 0; }
table.comparisons { width: 100%; }
table.comparisons td.num { white-space: normal; min-width: 5em; }
table.comparisons td:first-child { min-width: 12em; }
table.comparisons td.why { min-width: 16em; }
table.comparisons td.diff { min-width: 9em; white-space: normal; }
.scroll { overflow-x: auto; max-width: 100%; }
figcaption { color: #444; font-size: 13.5px; }
pre.error { background: #fff5f5; border: 1px solid #f3c4c4; padding: 0.6em; overflow-x: auto;
  font-size: 12px; }
iframe.scene { width: 100%; height: 520px; border: 1px solid #ccc; }
.toc a { margin-right: 1em; }
details.table { margin: 0.3em 0; }
"""

_MAX_TABLE_ROWS = 10

#: The difference cell of a row whose paper value is a statement, not a number.
STATEMENT_DIFFERENCE = "none to compute: the paper states it in words"

#: What a table cell shows for a value that is not defined (NaN in a CSV or JSON file).
NOT_DEFINED = "n/a"
_NOT_DEFINED_NOTE = (
    "<p class='meta'>n/a: not defined for this row (the file holds no number there), "
    "for example a plane of a motion that has none or a row with no paper value.</p>"
)


def _is_nan_text(cell: str) -> bool:
    """True for a CSV cell that spells a NaN (``nan``, ``NaN``, ``-nan``)."""
    return cell.strip().lower() in ("nan", "-nan", "+nan")


def _cell_text(cell: str) -> str:
    """A CSV cell as shown: :data:`NOT_DEFINED` for a NaN, else the cell."""
    return NOT_DEFINED if _is_nan_text(cell) else cell


def _without_nan(value: Any) -> tuple[Any, bool]:
    """``value`` with every float NaN replaced by None, and whether there was one."""
    if isinstance(value, float) and math.isnan(value):
        return None, True
    if isinstance(value, dict):
        found = False
        out: dict[Any, Any] = {}
        for key, item in value.items():
            out[key], hit = _without_nan(item)
            found = found or hit
        return out, found
    if isinstance(value, list):
        pairs = [_without_nan(item) for item in value]
        return [item for item, _ in pairs], any(hit for _, hit in pairs)
    return value, False


def format_value(value: Any) -> str:
    """A number (4 significant digits) or text, for a table cell."""
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return NOT_DEFINED
        if not math.isfinite(value):
            return "infinite" if value > 0 else "-infinite"
        return f"{value:.4g}"
    # one notation for a spread: the papers' "x +- sd" as the report's "x ± sd"
    return re.sub(r"\s*\+-\s*", " ± ", str(value))


def difference(ours: Any, paper: Any) -> str:
    """``ours - paper``, absolute and relative, from the two cells' numbers.

    Computed by :func:`armposture.report.section.compare` (numbers, ``" / "`` pairs,
    bounds such as ``"< 5"``, ranges, ``"x +- sd"``).

    Returns:
        For example ``"-0.5 (-17 %)"``, ``"inside: 2.84 below the bound (57 % of it)"``,
        or ``""`` when the paper gives no number.
    """
    return compare(ours, paper)[0]


def _esc(text: Any) -> str:
    return html.escape(str(text))


def _status_class(status: str) -> str:
    return "status-" + status.replace(" ", "-")


def _spread_html(c) -> str:
    """The spread of our number over seeds (or its one-seed warning), under the number."""
    spread = getattr(c, "spread", "")
    if not spread:
        return ""
    kind = "spread one-seed" if spread == ONE_SEED else "spread"
    return f'<span class="{kind}">{_esc(spread)}</span>'


def _comparisons_table(section) -> str:
    if not section.comparisons:
        return ""
    rows = []
    for c in section.comparisons:
        diff, verdict = compare(c.ours, c.paper)
        if has_paper_value(c.paper) and not diff:
            diff = "not comparable as numbers"
        elif not diff and str(c.paper).strip():
            diff = STATEMENT_DIFFERENCE
        noisy = _spread_html(c)
        why = c.note or ("not explained yet" if verdict in ("differs", "not reproduced") else "")
        verdict_html = (f'<br><span class="verdict-{verdict.replace(" ", "-")}">'
                        f"{_esc(verdict)}</span>" if verdict else "")
        rows.append(
            "<tr>"
            f"<td>{_esc(c.quantity)}</td>"
            f'<td class="num">{_esc(format_value(c.ours))}{noisy}</td>'
            f'<td class="num">{_esc(format_value(c.paper))}</td>'
            f"<td>{_esc(c.unit)}</td>"
            f'<td class="num diff">{_esc(diff)}{verdict_html}</td>'
            f"<td class='why'>{_esc(why)}</td>"
            f"<td>{_esc(c.source)}</td>"
            "</tr>"
        )
    return (
        "<h3>Our numbers next to the paper's</h3><div class='scroll'>"
        "<table class='comparisons'><tr><th>Quantity</th><th>Ours</th><th>Paper</th><th>Unit</th>"
        "<th>Difference (ours &minus; paper)</th><th>Why they differ</th><th>Source</th></tr>"
        + "".join(rows)
        + "</table></div>"
    )


def _png_size(path: Path) -> tuple[int, int] | None:
    """Width and height [px] of a PNG file, from its header (None if not a PNG)."""
    try:
        with open(path, "rb") as handle:
            head = handle.read(24)
    except OSError:
        return None
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    width, height = struct.unpack(">II", head[16:24])
    return int(width), int(height)


def _is_wide(path: Path) -> bool:
    """A multi-panel figure: wider than 1.6 x its height or than 900 px."""
    size = _png_size(path)
    return size is not None and (size[0] > 1.6 * size[1] or size[0] > 900)


def _figure_html(root: Path, rel: Any, caption: str) -> str:
    src = _esc(Path(rel).as_posix())
    wide = " class='wide'" if _is_wide(root / rel) else ""
    return (
        f'<figure{wide}><a href="{src}" target="_blank" title="open full size">'
        f'<img src="{src}" alt="{_esc(caption)}"></a>'
        f"<figcaption>{_esc(caption)} <a class='meta' href=\"{src}\" target='_blank'>"
        "(full size)</a></figcaption></figure>"
    )


def _json_preview(path: Path, rel: Path) -> str:
    try:
        data, had_nan = _without_nan(json.loads(path.read_text(encoding="utf-8")))
        text = json.dumps(data, indent=1)
    except (OSError, ValueError) as exc:
        return f"<p>{_esc(rel)} cannot be read: {_esc(exc)}</p>"
    lines = text.splitlines()
    more = f"\n... {len(lines) - 40} more lines" if len(lines) > 40 else ""
    shown = _esc("\n".join(lines[:40]) + more)
    note = ("<p class='meta'>null: not defined (the file holds no number there).</p>"
            if had_nan else "")
    return f"<pre>{shown}</pre>{note}"


def _table_preview(root: Path, rel: Path) -> str:
    path = root / rel
    if path.suffix.lower() == ".json":
        return _json_preview(path, rel)
    if path.suffix.lower() not in (".csv", ".txt"):
        return ""
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            rows = list(csv.reader(handle))
    except OSError as exc:
        return f"<p>table {_esc(rel)} cannot be read: {_esc(exc)}</p>"
    if not rows:
        return "<p>(empty table)</p>"
    head, body = rows[0], rows[1:]
    constant = ""
    if len(body) > 1:
        same = [i for i in range(len(head))
                if len({r[i] if i < len(r) else "" for r in body}) == 1]
        if same and len(same) < len(head):
            constant = ("<p class='constant'>Every row: " + "; ".join(
                f"{_esc(head[i])} = {_esc(_cell_text(body[0][i] if i < len(body[0]) else ''))}"
                for i in same) + "</p>")
            keep = [i for i in range(len(head)) if i not in same]
            head = [head[i] for i in keep]
            body = [[r[i] if i < len(r) else "" for i in keep] for r in body]
    shown = [[_cell_text(v) for v in r] for r in body[:_MAX_TABLE_ROWS]]
    any_nan = any(NOT_DEFINED in r for r in shown) or f"= {NOT_DEFINED}" in constant
    undefined = _NOT_DEFINED_NOTE if any_nan else ""
    more = (
        f"<p class='meta'>{len(body) - len(shown)} more rows in the CSV file.</p>"
        if len(body) > len(shown) else ""
    )
    return (
        constant + "<div class='scroll'><table><tr>" + "".join(f"<th>{_esc(h)}</th>" for h in head)
        + "</tr>"
        + "".join("<tr>" + "".join(f"<td>{_esc(v)}</td>" for v in r) + "</tr>" for r in shown)
        + "</table></div>" + undefined + more
    )


def _section_html(outcome, root: Path) -> str:
    key = _esc(outcome.key)
    section = outcome.section
    title = _esc(section.title if section else outcome.key.capitalize())
    parts = [
        f'<section id="{key}"><h2>{title}</h2>',
        f'<p class="meta">study <code>{key}</code>: '
        f'<span class="{_status_class(outcome.status)}">{_esc(outcome.status)}</span>'
        + (f", {outcome.seconds:.1f} s" if outcome.seconds else "")
        + "</p>",
    ]
    if outcome.status == "not available":
        parts.append(
            "<div class='missing'><p><b>Not available.</b> Why: this study could not be "
            "loaded in this installation, so its results are missing from the report. "
            "How to get it: install armposture with its dependencies "
            "(<code>pip install -e \".[dev]\"</code>) and run "
            "<code>armposture reproduce</code> again.</p>"
            f"<pre class='error'>{_esc(outcome.error)}</pre></div>"
        )
    elif outcome.status == "failed":
        parts.append(f"<p>This study failed:</p><pre class='error'>{_esc(outcome.error)}</pre>")
    elif outcome.status == "skipped":
        parts.append(f"<p>{_esc(outcome.error)}</p>")
    if section is not None:
        parts.append(f"<p>{_esc(section.summary)}</p>")
        parts.append(_comparisons_table(section))
        if section.figures:
            parts.append("<div class='figures'>")
            for rel, caption in section.figures:
                parts.append(_figure_html(root, rel, caption))
            parts.append("</div>")
        if section.tables:
            parts.append("<h3>Tables</h3>")
        for caption, rel in section.tables.items():
            link = _esc(Path(rel).as_posix())
            parts.append(
                f'<details class="table"><summary>{_esc(caption)}: <a href="{link}">{link}</a>'
                "</summary>" + _table_preview(root, Path(rel)) + "</details>"
            )
        if section.metrics:
            rows = "".join(
                f'<tr><td>{_esc(k)}</td><td class="num">{_esc(format_value(v))}</td></tr>'
                for k, v in section.metrics.items()
            )
            parts.append(
                "<details><summary>All metrics of this study "
                f"({len(section.metrics)})</summary><div class='scroll'><table>{rows}</table>"
                "</div></details>"
            )
    for rel, scene_title in outcome.scene_files:
        parts.append(
            f"<h3>3D view: {_esc(scene_title)}</h3>"
            f'<p class="meta">Offline meshcat page: <a href="{_esc(rel)}">{_esc(rel)}</a> '
            "(drag to rotate, scroll to zoom).</p>"
            f'<iframe class="scene" src="{_esc(rel)}" title="{_esc(scene_title)}"></iframe>'
        )
    if outcome.status == "ok" and outcome.error:
        parts.append(f"<pre class='error'>{_esc(outcome.error.strip())}</pre>")
    if getattr(outcome, "warnings", None):
        parts.append(
            f"<details><summary>Python warnings during this study ({len(outcome.warnings)})"
            "</summary><pre class='error'>" + _esc("\n".join(outcome.warnings))
            + "</pre></details>")
    parts.append("</section>")
    return "\n".join(parts)


def render_report(outcomes: Sequence, meta: dict, root: Path | None = None) -> str:
    """The report page.

    Args:
        outcomes: :class:`~armposture.report.reproduce.StudyOutcome` per study.
        meta: run information (version, quick, command, start time, seconds).
        root: folder the relative figure and table paths refer to (for the CSV
            previews); defaults to the current folder.

    Returns:
        The HTML page. It carries ``<meta name="armposture-report" content="complete">``.
    """
    root = Path(root) if root is not None else Path(".")
    rows = "".join(
        f'<tr><td><a href="#{_esc(o.key)}">{_esc(o.section.title if o.section else o.key)}'
        f'</a></td><td class="{_status_class(o.status)}">{_esc(o.status)}</td>'
        f'<td class="num">{o.seconds:.1f}</td>'
        f'<td class="num">{len(o.section.figures) if o.section else 0}</td>'
        f'<td class="num">{len(o.section.comparisons) if o.section else 0}</td></tr>'
        for o in outcomes
    )
    size = "quick (small settings)" if meta.get("quick") else "default size"
    head = (
        "<!DOCTYPE html><html><head><meta charset='utf-8'>"
        '<meta name="armposture-report" content="complete">'
        "<title>armposture: reproduced results</title>"
        f"<style>{_CSS}</style></head><body>"
        "<h1>armposture: reproduced results</h1>"
        f"<p class='meta'>armposture {_esc(meta.get('armposture_version', ''))}, {size}, "
        f"started {_esc(meta.get('started_utc', ''))}, "
        f"{format_value(meta.get('seconds', 0.0))} s"
        + (f", <code>{_esc(meta['command'])}</code>" if meta.get("command") else "")
        + ". All numbers are also in <a href='metrics.json'>metrics.json</a>.</p>"
        "<table><tr><th>Study</th><th>Status</th><th>Time [s]</th><th>Figures</th>"
        f"<th>Paper comparisons</th></tr>{rows}</table>"
    )
    quick = bool(meta.get("quick"))
    body = "\n".join(_section_html(o, root) for o in outcomes)
    return (head + _data_block(meta) + _summary_block(outcomes, quick) + body
            + "</body></html>\n")


#: Why the report has no real recordings when no data folder is found at all.
NO_DATA_FOLDER = ("neither the folder named by ARMPOSTURE_DATA nor ../shared/data (beside the "
                  "working folder or the repository) exists")


def _data_block(meta: dict) -> str:
    """Where the real recordings came from, or a "not available" block saying how to get them."""
    if "data_folder" not in meta:
        return ""
    folder = meta.get("data_folder")
    if folder:
        return (f"<p class='meta'>Real recordings read from <code>{_esc(folder)}</code>; "
                "everything else is simulated and labelled so.</p>")
    why = meta.get("data_folder_why") or NO_DATA_FOLDER
    return (
        "<div class='missing'><p><b>Not available: the real recordings.</b> Why: "
        f"{_esc(why)}, so the rows and figures "
        "computed from recorded motion (the wrist study's wheelchair-racing and drill "
        "recordings) are left out and only simulated results are shown. How to get them: "
        "place the recordings in <code>../shared/data</code> (layout in its README: "
        "<code>pyomeca/</code>, <code>kineticstoolkit/</code>, <code>rotations/</code>, "
        "<code>ue_adl/</code>) or set <code>ARMPOSTURE_DATA=/path/to/data</code>; "
        "<code>armposture.datasets.fetch(name)</code> downloads the public samples "
        "(checked by SHA-256). Then run <code>armposture reproduce</code> again.</p></div>"
    )


def _summary_block(outcomes: Sequence, quick: bool) -> str:
    """The short summary at the top: which paper results are reproduced, which not, why."""
    groups: dict[str, list[str]] = {"reproduced": [], "differs": [], "not reproduced": []}
    qualitative = 0
    for o in outcomes:
        if o.section is None:
            continue
        for c in o.section.comparisons:
            diff, verdict = compare(c.ours, c.paper)
            if not verdict:
                qualitative += 1
                continue
            label = (f"<a href='#{_esc(o.key)}'>{_esc(o.section.title.split(':')[0])}</a>: "
                     f"{_esc(c.quantity)}")
            if verdict == "reproduced":
                groups[verdict].append(label)
            else:
                why = c.note.strip() or "not explained yet"
                spread = f" ({_esc(c.spread)})" if getattr(c, "spread", "") else ""
                groups[verdict].append(
                    f"{label}: ours {_esc(format_value(c.ours))} {_esc(c.unit)}{spread}, paper "
                    f"{_esc(format_value(c.paper))} ({_esc(diff)}). Why: {_esc(why)}")
    total = sum(len(v) for v in groups.values())
    missing = [o for o in outcomes if o.status in ("failed", "not available")]
    if not total and not missing:
        return ""
    items = [
        f"<p><b>{total}</b> of our numbers have a value in the papers: "
        f"<b class='verdict-reproduced'>{len(groups['reproduced'])} reproduced</b> (inside "
        f"the paper's bound or range, or within {100 * AGREEMENT_TOLERANCE:.0f} % of its "
        "number, or within 2 SD where it gives one), "
        f"<b class='verdict-differs'>{len(groups['differs'])} differ</b> by more than that, "
        f"<b class='verdict-not-reproduced'>{len(groups['not reproduced'])} not reproduced"
        f"</b> (outside the paper's bound or range); {qualitative} further rows compare "
        "with a statement of the paper, not a number.</p>"
    ]
    items.append(
        "<p><b>Numbers from random draws</b> (simulated subjects, draws of the simulation, "
        "sensor noise) are the mean over several seeds where the run afforded it, with their "
        "spread under the number: &plusmn; the SD over the seeds and their min to max; the "
        "verdict is on the mean. Where a run drew one sample only, the cell says "
        f"<span class='verdict-differs'>{_esc(ONE_SEED)}</span>: such a number moves "
        "between seeds, so a verdict near its limit may flip.</p>")
    if quick:
        items.append(
            "<p><b>Quick run</b>: every study ran small (fewer subjects, draws, trials and "
            "seeds). The default-size run (<code>armposture reproduce</code>) gives the "
            "numbers to cite.</p>")
    if groups["not reproduced"]:
        items.append("<p><b>Not reproduced, and why:</b></p><ul>" + "".join(
            f"<li>{x}</li>" for x in groups["not reproduced"]) + "</ul>")
    if groups["differs"]:
        items.append("<details><summary><b>Differ by more than the tolerance</b> "
                     f"({len(groups['differs'])}), each with its why</summary><ul>"
                     + "".join(f"<li>{x}</li>" for x in groups["differs"]) + "</ul></details>")
    if groups["reproduced"]:
        items.append("<details><summary><b>Reproduced</b> "
                     f"({len(groups['reproduced'])})</summary><ul>"
                     + "".join(f"<li>{x}</li>" for x in groups["reproduced"])
                     + "</ul></details>")
    for o in missing:
        items.append(f"<p><b>{_esc(o.key)}</b>: {_esc(o.status)}; see "
                     f"<a href='#{_esc(o.key)}'>its section</a>.</p>")
    return "<div class='summary'><h2>Summary</h2>" + "".join(items) + "</div>"
