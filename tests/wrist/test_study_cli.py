"""The whole study (report section), the ``armposture wrist`` command and the experiments."""

import json
from pathlib import Path

import pytest

from armposture.cli import main
from armposture.report import Section

ROOT = Path(__file__).resolve().parents[2]


def test_report_section_quick(tmp_path):
    from armposture.studies.wrist import report_section

    sec = report_section(tmp_path, quick=True)
    assert isinstance(sec, Section) and sec.key == "wrist"
    for path, _caption in sec.figures:
        assert path.is_file() and path.parent == tmp_path and path.stat().st_size > 1000
    for path in sec.tables.values():
        assert path.is_file()
    res = json.loads((tmp_path / "wrist_results.json").read_text())
    assert res["fick_C5"] == pytest.approx(-0.5, abs=1e-9)
    assert res["helmholtz_C5"] == pytest.approx(0.5, abs=1e-9)
    assert res["clock_game"]["MO"]["C5_mean"] > 0.3
    for key in ("g_PS_error_pct", "b_PS_error_pct", "B_PS_error_pct"):
        assert abs(res["identification"][key]) < 5
    if res["real_data"]:  # present when ../shared/data is (tests/wrist/test_recordings.py)
        assert res["real_data"]["drill_missing"] == 106
    names = {c.quantity for c in sec.comparisons}
    assert "perceived inertia, K_P = 250" in names
    # MO -> GC over 4 seeds: seed 0 is the study's own Table I (same draws), the mean
    # is the mean of the per-seed rows of the CSV, and the quick row says it is noisy.
    ms = res["table_I_mo_to_gc_seeds"]
    assert ms["seeds"] == [0, 1, 2, 3] and ms["quick"] is True
    assert ms["peak_3dof"]["values"][0] == pytest.approx(
        res["table_I_mo_to_gc_pct"]["model"]["peak_3dof"], rel=1e-12)
    rows = (tmp_path / "wrist_table_I_mo_to_gc_seeds.csv").read_text().splitlines()[1:]
    per_seed = [float(r.split(",")[1]) for r in rows]
    assert len(per_seed) == 4
    assert ms["peak_3dof"]["mean"] == pytest.approx(sum(per_seed) / 4, rel=1e-5)
    row = next(c for c in sec.comparisons if c.quantity.startswith(
        "Table I MO -> GC change, peak 3dof (mean over 4 seeds)"))
    assert "NOISY" in row.note and "judged on the mean" in row.note
    assert ("NOT within" in row.note) == (abs(ms["peak_3dof"]["mean"] + 5.6058) > 15)
    assert (tmp_path / "wrist_coupling_sensitivity.csv").is_file()
    assert (tmp_path / "wrist_coupling_sensitivity.png") in [f for f, _ in sec.figures]
    # The rows over seeds: the first seed is the study's own run, the next ones differ,
    # and no row of a random draw is left at one seed in a quick run.
    cgs, pis = res["clock_game_seeds"], res["perceived_inertia_seeds"]
    assert cgs["seeds"] == pis["seeds"] == [0, 1, 2]
    for name in ("hand-held", "MO"):
        for k in ("C4_abs_mean", "C6_abs_mean"):
            assert cgs[name][k][0] == res["clock_game"][name][k]
            assert len(set(cgs[name][k])) == 3
    assert pis["FC3"][0] == res["perceived_inertia"]["FC3"]["simulated"]
    assert len(set(pis["FC3"])) == 3
    assert res["kw_sensitivity_seeds"]["MO"][0] == res["kw_sensitivity"]["MO"]
    cells = {(c["condition"], c["column"]): c["model"] for c in res["table_I_cells"]}
    for (cond, col), model in cells.items():
        per_seed = res["table_I_cells_seeds"][f"{cond}_{col}"]
        assert len(per_seed) >= 3 and per_seed[0] == pytest.approx(model, rel=1e-12)
    assert all(r["seeds"] == 3 for r in res["recovery_robustness"])
    from armposture.report.section import ONE_SEED
    assert [c.quantity for c in sec.comparisons if c.spread == ONE_SEED] == []
    # docs/wrist.md shows the clock-game numbers, which --quick does not change.
    doc = (ROOT / "docs" / "wrist.md").read_text()
    for cond in ("hand-held", "MO", "GC", "FC3"):
        assert f"| {res['clock_game'][cond]['C5_mean']:+.3f} |" in doc, cond
    assert "106 of 720" in doc


def test_cli_wrist_quick_tables(tmp_path, capsys):
    empty = tmp_path / "no_recordings"
    empty.mkdir()
    dest = tmp_path / "out"  # beside the data folder: -o never replaces a foreign folder
    code = main(["wrist", "-o", str(dest), "--quick", "--no-figures", "--data", str(empty)])
    out = capsys.readouterr().out
    assert code == 0
    assert "real recordings: not found" in out
    assert "Helmholtz C5 = +0.500000000000" in out
    for name in ("wrist_table_I.csv", "wrist_identification.csv", "wrist_perceived_inertia.csv",
                 "wrist_donders_clock_game.csv", "wrist_results.json"):
        assert (dest / name).is_file()
    header = (dest / "wrist_table_I.csv").read_text().splitlines()[0]
    assert header.startswith("condition,peak_ps")
    assert len((dest / "wrist_table_I.csv").read_text().splitlines()) == 7


def test_cli_wrist_missing_data_folder_is_one_line_error(tmp_path, capsys):
    code = main(["wrist", "-o", str(tmp_path), "--quick", "--data", str(tmp_path / "absent")])
    assert code == 2
    assert capsys.readouterr().err.startswith("armposture wrist: error: --data")


def test_experiment_gimbals(experiment, tmp_path):
    out = experiment("wrist_gimbals_donders").main(["--quick", "-o", str(tmp_path)])
    assert out["fick"]["coefficients"][4] == pytest.approx(-0.5, abs=1e-12)
    assert out["round_trip_near_pi"] < 1e-12


def test_experiment_clock_game(experiment, tmp_path):
    out = experiment("wrist_clock_game").main(["--quick", "-o", str(tmp_path)])
    c5 = [float(line.split(",")[2]) for line in out["sweep"][1:]]
    assert c5[-1] > 0.4 and c5[-1] > c5[0]


def test_experiment_force_control(experiment, tmp_path):
    out = experiment("wrist_force_control").main(["--quick", "-o", str(tmp_path)])
    assert out["identified"]["b_PS"] == pytest.approx(0.055, rel=0.05)
    assert out["perceived_inertia_FC3"]["200Hz_delay1"] == pytest.approx(0.004, rel=0.07)


def test_experiment_real_recordings(experiment, tmp_path, shared_data):
    out = experiment("wrist_real_recordings").main(["--data", str(shared_data),
                                                     "-o", str(tmp_path)])
    assert out["drill_missing"] == 106
    assert (tmp_path / "real_data.json").is_file()
