"""The unit hint is a sentence of its own: the message before it ends with a full stop
(a reviewer saw "... drop --within-limits to draw it with a warning Hint: 70 rad ...")."""

from __future__ import annotations

from armposture.cli import cli_message, main
from armposture.exceptions import JointLimitError

from ._helpers import write_csv


def test_the_message_before_a_hint_ends_with_a_full_stop():
    exc = JointLimitError("joint4 = 160 rad outside its limits", value=160.0, lower=0.0,
                          upper=2.4)
    assert "outside its limits. Hint: " in cli_message(exc)
    exc = JointLimitError("joint4 = 160 rad outside its limits.", value=160.0, lower=0.0,
                          upper=2.4)
    assert "outside its limits. Hint: " in cli_message(exc)  # no double full stop
    # no hint, no full stop added
    assert cli_message(JointLimitError("joint4 outside", value=2.6, lower=0.0,
                                       upper=2.4)) == "joint4 outside"


def test_view_within_limits_error_reads_as_sentences(tmp_path, capsys):
    src = write_csv(tmp_path / "q.csv", [f"q{i}" for i in range(1, 8)],
                    [[30, -20, 10, 70, 0, 0, 0]])  # degrees under the radian columns
    assert main(["view", "--csv", str(src), "--within-limits",
                 "--export", str(tmp_path / "v.html")]) == 2
    err = capsys.readouterr().err
    assert "draw it with a warning. Hint: 70 rad is 11.1 turns" in err, err


def test_swivel_help_states_the_defaults_of_the_repair_flags(capsys):
    import pytest

    with pytest.raises(SystemExit):
        main(["swivel", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    # the default is named as a default, not as if it were the error's name
    assert "or raise, an error (default: nearest)" in text, text
    assert "(column 'wrist_moved', counted on stderr) (default: raise)" in text, text


def test_an_unreachable_wrist_names_the_flag_that_answers_it(tmp_path, capsys):
    from ._helpers import reach, wrist_csv

    t, w = reach()
    w[10] = [0.45, 0.45, 0.0]  # 0.64 m: out of reach, in metres
    src = wrist_csv(tmp_path / "far.csv", t, w)
    assert main(["swivel", str(src), "-o", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err
    assert "data row 11" in err and "out of reach" in err
    assert "). Give --on-unreachable nearest to move such wrists onto the reachable" in err
    # in millimetres the advice is the unit, not moving the wrist
    src = wrist_csv(tmp_path / "mm.csv", t, 1000 * reach()[1])
    assert main(["swivel", str(src), "-o", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err
    assert "millimetres" in err and "--on-unreachable" not in err
    # the flag does what the message says
    assert main(["swivel", str(tmp_path / "far.csv"), "--on-unreachable", "nearest",
                 "-o", str(tmp_path / "o.csv")]) == 0
