"""The reaching experiment of experiments/, run small."""


def test_reaching_posture_consistency_runs_small(experiment, tmp_path):
    s = experiment("reaching_posture_consistency").main(
        ["-o", str(tmp_path), "--quick", "--no-criterion-two"])
    assert s["data"].startswith("SIMULATED")
    assert set(s["criterion_one_median_deg"]) == {"S1", "S2"}
    assert (tmp_path / "reaching_fig12_consistency_criterion_one.png").is_file()
