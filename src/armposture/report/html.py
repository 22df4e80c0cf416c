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
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["render_report", "format_value", "difference"]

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
figure { margin: 0.5em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
.scroll { overflow-x: auto; max-width: 100%; }
figcaption { color: #444; font-size: 13.5px; }
pre.error { background: #fff5f5; border: 1px solid #f3c4c4; padding: 0.6em; overflow-x: auto;
  font-size: 12px; }
iframe.scene { width: 100%; height: 520px; border: 1px solid #ccc; }
.toc a { margin-right: 1em; }
details.table { margin: 0.3em 0; }
"""

_MAX_TABLE_ROWS = 10


def format_value(value: Any) -> str:
    """A number (4 significant digits) or text, for a table cell."""
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        return f"{value:.4g}"
    return str(value)


_BOUND = re.compile(r"^\s*(<=|>=|<|>|≤|≥)\s*([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*$")


def difference(ours: Any, paper: Any) -> str:
    """``ours - paper`` when both are numbers; for a bound (``"< 5"``) whether ours is inside.

    Returns:
        For example ``"-0.5 (-17 %)"``, ``"inside (2.16 < 5)"``, or ``""`` when the two
        cannot be compared as numbers.
    """
    numbers = (int, float)
    if isinstance(ours, numbers) and not isinstance(ours, bool) and isinstance(paper, str):
        match = _BOUND.match(paper)
        if match and math.isfinite(float(ours)):
            op, bound = match.group(1), float(match.group(2))
            inside = {"<": ours < bound, "<=": ours <= bound, "≤": ours <= bound,
                      ">": ours > bound, ">=": ours >= bound, "≥": ours >= bound}[op]
            verdict = "inside" if inside else "OUTSIDE"
            return f"{verdict} ({format_value(float(ours))} {op} {bound:g})"
    if isinstance(ours, numbers) and isinstance(paper, numbers) and not isinstance(
        ours, bool
    ) and not isinstance(paper, bool):
        d = float(ours) - float(paper)
        if math.isfinite(d):
            rel = f" ({100 * d / abs(paper):+.0f} %)" if paper else ""
            return f"{d:+.4g}{rel}"
    return ""


def _esc(text: Any) -> str:
    return html.escape(str(text))


def _status_class(status: str) -> str:
    return "status-" + status.replace(" ", "-")


def _comparisons_table(section) -> str:
    if not section.comparisons:
        return ""
    rows = []
    for c in section.comparisons:
        rows.append(
            "<tr>"
            f"<td>{_esc(c.quantity)}</td>"
            f'<td class="num">{_esc(format_value(c.ours))}</td>'
            f'<td class="num">{_esc(format_value(c.paper))}</td>'
            f"<td>{_esc(c.unit)}</td>"
            f'<td class="num">{_esc(difference(c.ours, c.paper))}</td>'
            f"<td>{_esc(c.note)}</td>"
            f"<td>{_esc(c.source)}</td>"
            "</tr>"
        )
    return (
        "<h3>Our numbers next to the paper's</h3><div class='scroll'>"
        "<table><tr><th>Quantity</th><th>Ours</th><th>Paper</th><th>Unit</th>"
        "<th>Difference (ours &minus; paper)</th><th>Why they differ</th><th>Source</th></tr>"
        + "".join(rows)
        + "</table></div>"
    )


def _json_preview(path: Path, rel: Path) -> str:
    try:
        text = json.dumps(json.loads(path.read_text(encoding="utf-8")), indent=1)
    except (OSError, ValueError) as exc:
        return f"<p>{_esc(rel)} cannot be read: {_esc(exc)}</p>"
    lines = text.splitlines()
    more = f"\n... {len(lines) - 40} more lines" if len(lines) > 40 else ""
    shown = _esc("\n".join(lines[:40]) + more)
    return f"<pre>{shown}</pre>"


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
    shown = body[:_MAX_TABLE_ROWS]
    more = (
        f"<p class='meta'>{len(body) - len(shown)} more rows in the CSV file.</p>"
        if len(body) > len(shown) else ""
    )
    return (
        "<div class='scroll'><table><tr>" + "".join(f"<th>{_esc(h)}</th>" for h in head)
        + "</tr>"
        + "".join("<tr>" + "".join(f"<td>{_esc(v)}</td>" for v in r) + "</tr>" for r in shown)
        + "</table></div>" + more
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
            "<p>This study is not available in this installation, so its results are "
            f"missing from the report.</p><pre class='error'>{_esc(outcome.error)}</pre>"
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
                parts.append(
                    f'<figure><img src="{_esc(Path(rel).as_posix())}" alt="{_esc(caption)}">'
                    f"<figcaption>{_esc(caption)}</figcaption></figure>"
                )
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
    body = "\n".join(_section_html(o, root) for o in outcomes)
    return head + body + "</body></html>\n"
