"""Flag values a command cannot use are refused by the flag's name, and a flag the chosen
criterion ignores is refused instead of being ignored silently.

Found by a reviewer: ``view --fps 0`` / ``--fps nan`` wrote a page, ``view --seconds -1``
served "for -1 s", ``reaching --rate 0`` ran the full default study, ``--rate 1e9``
started a simulation at 1 GHz, ``swivel --window-s 0`` named
``CriterionTwoConfig.window_s``, ``--initial-swivel-deg nan`` named ``initial_swivel``,
and ``swivel --fit-weight`` / ``--weight`` with Criterion I were ignored.
"""

from __future__ import annotations

import pytest

from armposture.cli import main

from ._helpers import reach, wrist_csv


def refused(capsys, argv) -> str:
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    return capsys.readouterr().err


@pytest.mark.parametrize("argv, flag, says", [
    (["view", "--fps", "0", "--export", "a.html"], "--fps", "give a number > 0"),
    (["view", "--fps", "nan", "--export", "a.html"], "--fps", "give a finite number"),
    (["view", "--seconds", "-1"], "--seconds", "give a number > 0"),
    (["view", "--swivel-deg", "inf", "--export", "a.html"], "--swivel-deg", "finite"),
    (["view", "--wrist", "0.2", "nan", "0.1", "--export", "a.html"], "--wrist", "finite"),
    (["view", "--q-deg", "0", "x", "0", "0", "0", "0", "0"], "--q-deg", "is not a number"),
    (["reaching", "-o", "r", "--rate", "0"], "--rate", "give a number > 0"),
    (["reaching", "-o", "r", "--rate", "1e9"], "--rate", "at most 10000 Hz"),
    (["swivel", "in.csv", "-o", "o.csv", "--window-s", "0"], "--window-s", "> 0"),
    (["swivel", "in.csv", "-o", "o.csv", "--initial-swivel-deg", "nan"],
     "--initial-swivel-deg", "finite"),
])
def test_an_unusable_value_is_refused_by_its_flag(tmp_path, capsys, monkeypatch, argv, flag,
                                                  says):
    monkeypatch.chdir(tmp_path)
    err = refused(capsys, argv)
    assert f"argument {flag}" in err and says in err, err
    assert list(tmp_path.iterdir()) == []  # nothing written


@pytest.mark.parametrize("criterion, extra, flag", [
    ("one", ["--fit-weight"], "--fit-weight"),
    ("one", ["--weight", "0.5"], "--weight"),
    ("two", ["--weight", "0.5"], "--weight"),
    ("one", ["--window-s", "0.1"], "--window-s"),
    ("one", ["--initial-swivel-deg", "10"], "--initial-swivel-deg"),
])
def test_a_flag_the_criterion_ignores_is_refused(tmp_path, capsys, criterion, extra, flag):
    t, w = reach()
    src = wrist_csv(tmp_path / "in.csv", t, w)
    out = tmp_path / "o.csv"
    code = main(["swivel", str(src), "--criterion", criterion, *extra, "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2, err
    assert f"{flag} applies to --criterion" in err and f"drop {flag}" in err, err
    assert not out.exists()


def test_the_flags_of_the_chosen_criterion_still_work(tmp_path, capsys):
    t, w = reach()
    src = wrist_csv(tmp_path / "in.csv", t, w)
    out = tmp_path / "o.csv"
    assert main(["swivel", str(src), "--criterion", "combined", "--weight", "0.3",
                 "--window-s", "0.1", "--initial-swivel-deg", "-60", "-o", str(out)]) == 0
    assert out.read_text().count("\n") == len(t) + 1
