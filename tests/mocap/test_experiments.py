"""The mocap experiments of experiments/, run small on the shared recordings."""


def test_mocap_real_recordings_runs_small(experiment, shared_data, monkeypatch, tmp_path):
    monkeypatch.setenv("ARMPOSTURE_DATA", str(shared_data))
    out = experiment("mocap_real_recordings").main(["-o", str(tmp_path), "--quick"])
    assert {"box_lifting", "wheelchair_propulsion", "tennis_serve"} <= set(out)
    assert all(r["max_deviation_mm"] < 5 for r in out["wheelchair_cluster_rigidity"])
    assert out["box_lifting"]["frames"] == 200
    assert (tmp_path / "wheelchair_propulsion" / "summary.json").is_file()


def test_mocap_marker_choices(experiment, shared_data, monkeypatch):
    monkeypatch.setenv("ARMPOSTURE_DATA", str(shared_data))
    out = experiment("mocap_marker_choices").main([])
    lateral = out["elbow = lateral epicondyle only"]["mean_deg"]
    corrected = out["elbow = lateral epicondyle moved 35 mm medially (EpicondyleOffset)"]
    # the medial correction removes most of the lateral-marker bias
    assert abs(corrected["mean_deg"]) < 0.5 * abs(lateral)
