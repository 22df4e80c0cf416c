"""What each study contributes to the ``armposture reproduce`` report.

Every study package (``reaching``, ``drawing``, ``wrist``, ``criteria``) exposes
``report_section(out_dir, *, quick, progress=None) -> Section``: it runs the study,
writes its figures (PNG) and tables (CSV) inside ``out_dir`` and returns a
:class:`Section` that the report renders.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["Comparison", "Section", "Progress", "ReportSection", "PostureScene", "PaperValue",
           "AGREEMENT_TOLERANCE", "ONE_SEED", "over_seeds", "paper_values", "our_values",
           "has_paper_value", "compare"]

#: A progress callback: called with a short message as a study advances.
Progress = Callable[[str], None]


class ReportSection(Protocol):
    """What every study module exposes as ``report_section`` (its arguments, once)."""

    def __call__(self, out_dir: Path, *, quick: bool,
                 progress: Progress | None = None) -> Section:
        """Run the study and return its part of the report.

        Args:
            out_dir: the study's own folder inside the report (created by the caller);
                every figure (PNG) and table (CSV, JSON) of the study is written there.
            quick: the small version (a few seconds: fewer draws, subjects, trials and
                seeds), for ``armposture reproduce --quick``.
            progress: called with short messages as the study advances (a count such
                as ``"12/40"`` moves the report's progress bar); None runs silently.

        Returns:
            The study's :class:`Section`: figures, tables, paper comparisons, metrics.
        """
        ...


@dataclass(frozen=True)
class Comparison:
    """One reproduced number next to the paper's.

    Attributes:
        quantity: what is compared, for example ``"Criterion I median posture
            difference"``.
        ours: the value this library computed (number or short text).
        paper: the paper's value (number or short text, for example ``"< 3"``).
        unit: unit of both values, for example ``"deg"``.
        note: why they differ, or under which assumption they agree.
        source: where the paper gives it, for example ``"004 Fig 12"``.
        spread: how ``ours`` varies where it comes from random draws: the spread over
            seeds of :func:`over_seeds` (``"± 3.1 (SD over 5 seeds; min to max 13.3 to
            21.5)"``), another named spread (``"min to max over the 12 trials ..."``),
            or :data:`ONE_SEED` where the run drew one sample only; ``""`` for a number
            without randomness (a closed form, real recordings).
    """

    quantity: str
    ours: float | str
    paper: float | str
    unit: str = ""
    note: str = ""
    source: str = ""
    spread: str = ""


#: The spread cell of a number from one random draw only (its spread not estimated).
ONE_SEED = "one seed: from random draws, its spread over seeds not estimated in this run"


def _mean_text(x: float, digits: int) -> str:
    return f"{x:.{digits}f}"


def over_seeds(values: Any, *, digits: int = 1) -> tuple[float | str, str]:
    """Our value over seeds: the mean (the ``ours`` cell) and its spread.

    Args:
        values: one value per seed, shape ``(n_seeds,)``, or for a cell of several
            ``" / "`` parts one value per seed and part, shape ``(n_seeds, n_parts)``;
            finite numbers, at least one seed.
        digits: decimals of the numbers shown.

    Returns:
        ``(ours, spread)``. ``ours`` is the mean over the seeds (a float rounded to
        ``digits`` for one part, ``"m1 / m2"`` text for several); ``spread`` says
        ``"± SD (SD over n seeds; min to max lo to hi)"`` (per part, ``" / "``
        separated; the SD with ``ddof=1``), or :data:`ONE_SEED` for one seed.

    Raises:
        InputError: no seed, a ragged or non-finite ``values``.

    Example:
        >>> over_seeds([13.3, 21.5, 17.0])
        (17.3, '± 4.1 (SD over 3 seeds; min to max 13.3 to 21.5)')
    """
    import numpy as np

    from ..exceptions import InputError

    try:
        v = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"values must be numbers per seed (and part): {exc}") from None
    parts = v.ndim == 2
    if v.ndim == 1:
        v = v[:, None]
    if v.ndim != 2 or v.shape[0] < 1 or v.shape[1] < 1 or not np.all(np.isfinite(v)):
        raise InputError(f"values must be finite numbers, shape (n_seeds,) or (n_seeds, "
                         f"n_parts) with n_seeds >= 1, got shape {np.shape(values)}")
    mean = v.mean(axis=0)
    ours: float | str = (" / ".join(_mean_text(m, digits) for m in mean) if parts
                         else round(float(mean[0]), digits))
    n = v.shape[0]
    if n == 1:
        return ours, ONE_SEED
    sd = v.std(axis=0, ddof=1)
    lo, hi = v.min(axis=0), v.max(axis=0)
    spread = (" / ".join(f"± {_mean_text(x, digits)}" for x in sd)
              + f" (SD over {n} seeds; min to max "
              + " / ".join(f"{_mean_text(a, digits)} to {_mean_text(b, digits)}"
                           for a, b in zip(lo, hi, strict=True)) + ")")
    return ours, spread


@dataclass
class PostureScene:
    """Arm postures for the report's 3D view (exported as an offline meshcat page).

    Attributes:
        title: heading of the view, for example ``"Target 12: measured and predicted"``.
        postures: posture name to joint angles [rad], shape ``(nq,)`` for a still
            posture or ``(frames, nq)`` for an animation. The names ``"measured"``,
            ``"criterion_1"``, ``"criterion_2"`` and ``"combined"`` get the standard
            colours and labels.
        side: ``"right"`` or ``"left"``: which EXO-UL7 arm the angles are for.
        target: the virtual target (mouth) in the base frame, shape ``(3,)`` [m], or None.
        caption: one line saying what is shown.
        fps: frames per second of animations [1/s].
        arm: the :class:`armposture.Arm` the angles are for (a subject's own segment
            lengths); None takes ``armposture.load_exo_ul7(side)``.
    """

    title: str
    postures: dict[str, Any]
    side: str = "right"
    target: Any = None
    caption: str = ""
    fps: float = 30.0
    arm: Arm | None = None


@dataclass
class Section:
    """A study's part of the report.

    Attributes:
        key: short identifier (``"reaching"``), used for anchors and file names.
        title: heading shown in the report.
        summary: a paragraph (plain text) saying what was run and on what data;
            simulated data must be said to be simulated.
        figures: PNG files written inside the report folder, in display order,
            each with a caption.
        tables: CSV files written inside the report folder, caption to path.
        comparisons: reproduced numbers next to the paper's.
        metrics: every number of the study, name to value (goes into the JSON).
        scenes: arm postures to show in 3D (optional; the report exports each one
            as an offline meshcat page).
    """

    key: str
    title: str
    summary: str
    figures: list[tuple[Path, str]] = field(default_factory=list)
    tables: dict[str, Path] = field(default_factory=dict)
    comparisons: list[Comparison] = field(default_factory=list)
    metrics: dict[str, float] = field(default_factory=dict)
    scenes: list[PostureScene] = field(default_factory=list)


# --- comparing our numbers with the paper's ----------------------------------------

#: Two numbers agree when they differ by at most this fraction of the paper's value
#: (when the paper gives a standard deviation, ``"1.31 +- 0.04"``: within 2 SD instead).
AGREEMENT_TOLERANCE = 0.10

_NUM = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"
_PAREN = re.compile(r"\([^()]*\)")
_BOUND_RE = re.compile(rf"^(<=|>=|<|>|≤|≥)\s*({_NUM})\b")
_RANGE_RE = re.compile(rf"^({_NUM})\s*(?:-|\.\.|to|–)\s*({_NUM})\b")
_APPROX_RE = re.compile(rf"^(?:~|about|near|approximately|≈)\s*({_NUM})(?:/({_NUM}))?\b")
_NUMBER_RE = re.compile(rf"^({_NUM})(?:/({_NUM}))?(?![\w.])")
_LEADING_WORD = re.compile(r"^(?:max|min|median|mean|largest|smallest)\s+")
_SD_RE = re.compile(rf"^({_NUM})\s*(?:\+-|±|\+/-)\s*({_NUM})")
_LABEL = re.compile(r"^[A-Za-z_][\w]*\s+(?=[-+.\d])")


@dataclass(frozen=True)
class PaperValue:
    """One paper value read from a comparison cell.

    Attributes:
        kind: ``"number"`` (also ``"near 90"``, ``"about 2"``), ``"bound"`` or
            ``"range"``.
        low, high: the number (``low == high``), the bound (the other end infinite)
            or the range ends.
        op: the bound's operator (``"<"``, ``"<="``, ``">"``, ``">="``), else ``""``.
        sd: the spread the paper gives with a number (``"1.306 +- 0.04"``), else 0.
    """

    kind: str
    low: float
    high: float
    op: str = ""
    sd: float = 0.0


def _parts(value: Any) -> list[str]:
    """A cell split into its ``" / "``-separated parts (text), parentheses removed."""
    if isinstance(value, bool) or value is None:
        return []
    if isinstance(value, int | float):
        return [repr(float(value))]
    text = str(value)
    while _PAREN.search(text):
        text = _PAREN.sub("", text)
    return [p.strip() for p in text.split(" / ")]


def _fraction(num: str, den: str | None) -> float:
    return float(num) / float(den) if den else float(num)


def paper_values(paper: Any) -> list[PaperValue | None]:
    """The paper's values of a cell, one per ``" / "`` part (None for a text part).

    Understood: numbers (``0.0037``, ``-1/2``), approximate numbers (``near 90``,
    ``about 2``), bounds (``< 15``, ``>= 0``; text after the number is ignored) and
    ranges (``0.017-0.05``). Text in parentheses is a comment and is ignored.
    """
    out: list[PaperValue | None] = []
    for part in _parts(paper):
        part = _LEADING_WORD.sub("", part.replace("−", "-"))
        if m := _BOUND_RE.match(part):
            op = {"≤": "<=", "≥": ">="}.get(m.group(1), m.group(1))
            b = float(m.group(2))
            out.append(PaperValue("bound", -math.inf, b, op) if op.startswith("<")
                       else PaperValue("bound", b, math.inf, op))
        elif m := _SD_RE.match(part):
            v = float(m.group(1))
            out.append(PaperValue("number", v, v, sd=abs(float(m.group(2)))))
        elif m := _RANGE_RE.match(part):
            lo, hi = sorted((float(m.group(1)), float(m.group(2))))
            out.append(PaperValue("range", lo, hi))
        elif (m := _APPROX_RE.match(part)) or (m := _NUMBER_RE.match(part)):
            v = _fraction(m.group(1), m.group(2))
            out.append(PaperValue("number", v, v))
        else:
            out.append(None)
    return out


def our_values(ours: Any) -> list[float | None]:
    """Our numbers of a cell, one per ``" / "`` part (``"max 0.24"`` gives 0.24)."""
    out: list[float | None] = []
    for part in _parts(ours):
        part = _LEADING_WORD.sub("", part.replace("−", "-"))
        if ": " in part:  # "K_w 0.3: +0.42" -> the value after the label
            part = part.rsplit(": ", 1)[1]
        part = _LABEL.sub("", part)  # "g +1.2" -> "+1.2"
        m = re.match(rf"^({_NUM})", part)
        out.append(float(m.group(1)) if m else None)
    return out


def _our_ranges(ours: Any) -> list[tuple[float, float] | None]:
    """Per part, ``(low, high)`` when our cell gives a range (``"15.8-21.5"``), else None."""
    out: list[tuple[float, float] | None] = []
    for part in _parts(ours):
        m = _RANGE_RE.match(_LEADING_WORD.sub("", part.replace("−", "-")))
        if m:
            lo, hi = sorted((float(m.group(1)), float(m.group(2))))
            out.append((lo, hi))
        else:
            out.append(None)
    return out


def _range_holds(span: tuple[float, float], p: PaperValue) -> tuple[str, bool]:
    """Our range (over seeds, say) against the paper's number: inside it, or how far."""
    lo, hi = span
    target = p.low
    if lo - 2 * p.sd <= target <= hi + 2 * p.sd:
        return f"paper's {_g(target)} inside our {_g(lo)} to {_g(hi)}", True
    end = lo if target < lo else hi
    d = end - target
    rel = f" ({100 * d / abs(target):+.0f} %)" if target else ""
    close = bool(target) and abs(d) <= AGREEMENT_TOLERANCE * abs(target)
    return f"our range {_g(lo)} to {_g(hi)} misses {_g(target)} by {d:+.3g}{rel}", close


def has_paper_value(paper: Any) -> bool:
    """True when the paper cell holds a number, a bound or a range (not only text)."""
    return any(v is not None for v in paper_values(paper))


def _g(x: float) -> str:
    return f"{x:.3g}" if abs(x) < 1e5 else f"{x:.3e}"


def _part_difference(o: float, p: PaperValue) -> tuple[str, bool]:
    """Text and agreement of one part."""
    if p.kind == "number":
        d = o - p.low
        within_sd = abs(d) <= 2 * p.sd
        sd = f", {abs(d) / p.sd:.1f} SD" if p.sd > 0 else ""
        if p.low == 0:
            return f"{d:+.3g}{sd}", d == 0 or within_sd
        rel = d / abs(p.low)
        agree = within_sd if p.sd > 0 else abs(rel) <= AGREEMENT_TOLERANCE
        return f"{d:+.3g} ({100 * rel:+.0f} %{sd})", agree
    if p.kind == "bound":
        bound = p.high if p.op.startswith("<") else p.low
        inside = {"<": o < bound, "<=": o <= bound, ">": o > bound, ">=": o >= bound}[p.op]
        d = o - bound
        side = "above" if d > 0 else "below"
        share = f" ({100 * abs(d) / abs(bound):.0f} % of it)" if bound else ""
        if inside:
            return f"inside: {abs(d):.3g} {side} the bound{share}", True
        return f"OUTSIDE: {abs(d):.3g} {side} the bound{share}", False
    inside = p.low <= o <= p.high
    if inside:
        return f"inside ({_g(p.low)} to {_g(p.high)})", True
    end = p.low if o < p.low else p.high
    d = o - end
    pct = f" ({100 * d / abs(end):+.0f} %)" if end else ""
    return f"OUTSIDE: {d:+.3g} beyond {_g(end)}{pct} (range {_g(p.low)} to {_g(p.high)})", False


def compare(ours: Any, paper: Any) -> tuple[str, str]:
    """Difference text and verdict of one comparison row.

    Args:
        ours: our value (number, or text such as ``"0.49 / 0.41"`` or ``"max 0.24"``).
        paper: the paper's value (number, or text: ``"< 15"``, ``"0.017-0.05"``,
            ``"near 0 / near 90"``).

    Returns:
        ``(difference, verdict)``. ``difference`` is ``ours - paper`` absolute and
        relative per part (``"-0.5 (-17 %)"``), or for a bound or a range whether ours
        is inside and by how much. ``verdict`` is ``"reproduced"`` (every part inside
        its bound or range, or within :data:`AGREEMENT_TOLERANCE` of the number, or
        within 2 SD when the paper gives one),
        ``"not reproduced"`` (a part outside a bound or range), ``"differs"`` (a
        number further than the tolerance), or ``""`` when the paper gives no value
        (or ours has none to compare).
    """
    papers, mine = paper_values(paper), our_values(ours)
    if not any(p is not None for p in papers):
        return "", ""
    if len(papers) == 1 and len(mine) == 1 and ", " in str(ours):  # "g +1.2, b -1.2" vs "0"
        mine = [v for piece in str(ours).split(", ") for v in our_values(piece)]
    if len(papers) == 1 and len(mine) > 1:
        papers = papers * len(mine)
    if len(mine) != len(papers):
        return "", ""
    texts, agree, outside, compared = [], True, False, 0
    spans = _our_ranges(ours) if len(_parts(ours)) == len(mine) else [None] * len(mine)
    for o, p, span in zip(mine, papers, spans, strict=True):
        if p is None or o is None or not math.isfinite(o):
            texts.append("-")
            continue
        if span is not None and p.kind == "number":  # ours is a range (over seeds, say)
            text, ok = _range_holds(span, p)
        else:
            text, ok = _part_difference(o, p)
        compared += 1
        texts.append(text)
        agree &= ok
        outside |= (not ok and p.kind != "number")
    if not compared:
        return "", ""
    verdict = "reproduced" if agree else ("not reproduced" if outside else "differs")
    return " / ".join(texts), verdict
