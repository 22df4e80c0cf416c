"""The humans table says why its leave-one-subject-out rows are n/a (one subject: no other
subject to fit on); a reviewer ran ``armposture humans ... --subjects ADL001`` and got
three rows of n/a with no reason."""

from __future__ import annotations

from armposture.humans import benchmark as bm
from armposture.studies.humans import table_markdown


def _summary(fitted_mean):
    cell = {"rms_deg": {"mean": 12.0, "sd": 2.0}}
    by_task = {}
    for task in ("forward", "all"):
        by_task[task] = {k: ({"rms_deg": {"mean": fitted_mean, "sd": None}}
                             if k in bm.FITTED else cell) for k in bm.ESTIMATORS}
    return {"by_task": by_task}


def test_one_subject_explains_the_loso_rows():
    text = table_markdown(_summary(None))
    assert text.count("| n/a | n/a |") == len(bm.FITTED)
    assert "needs at least 2 subjects" in text.splitlines()[-1]


def test_fitted_rows_with_numbers_carry_no_note():
    text = table_markdown(_summary(9.5))
    assert "n/a" not in text and "needs at least 2 subjects" not in text
    assert "| 9.5 | 9.5 |" in text
