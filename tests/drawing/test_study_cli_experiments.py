"""The study, its report section, the CLI and the experiments, run small."""

import importlib.util
import json
from pathlib import Path

import pytest

from armposture.cli import main as cli_main
from armposture.report import Section

ROOT = Path(__file__).resolve().parents[2]


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "experiments" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_report_section_quick(tmp_path):
    from armposture.drawing.study import report_section

    sec = report_section(tmp_path, quick=True)
    assert isinstance(sec, Section) and sec.key == "drawing"
    assert len(sec.figures) >= 6
    for path, caption in sec.figures:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and caption
    for path in sec.tables.values():
        assert path.stat().st_size > 0
    quantities = [c.quantity for c in sec.comparisons]
    assert any("180 deg out of phase" in q for q in quantities)
    assert sec.metrics["inverse_max_plane_error_low_deg"] < 5.0
    (scene,) = sec.scenes
    assert scene.postures["drawing"].shape == (120, 7)
    data = json.loads((tmp_path / "drawing_metrics.json").read_text())
    assert data["ranges_deg"]["beta1"] == [3.0, 30.0]


def test_cli_quick(tmp_path, capsys):
    assert cli_main(["drawing", "-o", str(tmp_path), "--quick", "--seed", "2"]) == 0
    out = capsys.readouterr().out
    assert "paper 17" in out and "paper 49" in out
    assert (tmp_path / "drawing_fig9_azimuth_maps.png").exists()
    assert (tmp_path / "drawing_inverse_joints.csv").exists()


@pytest.mark.parametrize("name", ["drawing_simulation", "drawing_sensitivity",
                                  "drawing_inverse"])
def test_experiments_run_small(name, tmp_path):
    result = _load(name).main(["--quick", "-o", str(tmp_path)])
    assert result


def test_docs_example_runs_and_prints_two_thirds(capsys):
    text = (ROOT / "docs" / "drawing.md").read_text()
    code = text.split("```python", 1)[1].split("```", 1)[0]
    exec(compile(code, "docs/drawing.md", "exec"), {})
    out = capsys.readouterr().out.strip().splitlines()
    assert abs(float(out[-1]) - 2 / 3) < 1e-9
