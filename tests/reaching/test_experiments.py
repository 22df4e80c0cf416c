import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "experiments" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_reaching_posture_consistency_runs_small(tmp_path):
    s = _load("reaching_posture_consistency").main(
        ["-o", str(tmp_path), "--quick", "--no-criterion-two"])
    assert s["data"].startswith("SIMULATED")
    assert set(s["criterion_one_median_deg"]) == {"S1", "S2"}
    assert (tmp_path / "reaching_fig12_consistency_criterion_one.png").is_file()
