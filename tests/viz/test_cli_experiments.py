"""``armposture view`` and the viewer experiments, run small."""

from __future__ import annotations

import re
import socket
import subprocess
import sys

import numpy as np
import pytest
import umsgpack

from armposture.cli import main as cli_main


def _commands(page: str) -> list[dict]:
    encoded = re.search(r"var commands = (\[.*?\]);", page, re.S).group(1)
    import base64
    import json

    return [umsgpack.unpackb(base64.b64decode(c)) for c in json.loads(encoded)]


def test_view_export_wrist_draws_criterion_one_and_the_mouth(tmp_path, capsys):
    out = tmp_path / "view.html"
    code = cli_main(["view", "--wrist", "0.1", "0.4", "-0.2", "--swivel-deg", "-30",
                     "--export", str(out)])
    assert code == 0
    printed = capsys.readouterr().out
    phi = float(re.search(r"Criterion I swivel angle: (-?[\d.]+) deg", printed).group(1))
    from armposture.criteria import criterion_one, mouth_target

    expected = np.degrees(criterion_one([0, 0, 0], [0.1, 0.4, -0.2], mouth_target(1.75)))
    assert phi == pytest.approx(float(expected), abs=0.05)
    paths = {c["path"] for c in _commands(out.read_text(encoding="utf-8"))}
    assert any(p.startswith("/meshcat/armposture/postures/criterion_1/") for p in paths)
    assert any(p.startswith("/meshcat/armposture/postures/swivel -30 deg/") for p in paths)
    assert "/meshcat/armposture/targets/mouth" in paths


def test_view_csv_groups_rows_into_animated_postures(tmp_path):
    csv = tmp_path / "q.csv"
    rows = ["posture,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,q7_deg"]
    rows += [f"measured,0,{10 + k},0,{30 + 5 * k},0,0,0" for k in range(4)]
    rows += [f"criterion_1,5,{10 + k},0,{30 + 5 * k},0,0,0" for k in range(4)]
    csv.write_text("\n".join(rows) + "\n", encoding="utf-8")
    out = tmp_path / "anim.html"
    assert cli_main(["view", "--csv", str(csv), "--export", str(out), "--no-mouth"]) == 0
    anim = [c for c in _commands(out.read_text(encoding="utf-8"))
            if c["type"] == "set_animation"]
    assert len(anim) == 1
    clips = {a["path"] for a in anim[0]["animations"]}
    assert any("/postures/measured/joints/" in p for p in clips)
    assert any("/postures/criterion_1/joints/" in p for p in clips)


def test_view_rejects_bad_input(tmp_path, capsys):
    assert cli_main(["view", "--q-deg", "1", "2", "--export", str(tmp_path / "x.html")]) == 2
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n", encoding="utf-8")
    assert cli_main(["view", "--csv", str(bad), "--export", str(tmp_path / "y.html")]) == 2
    assert "expected columns" in capsys.readouterr().err


def test_view_serves_on_loopback_then_stops():
    proc = subprocess.run([sys.executable, "-m", "armposture", "view", "--seconds", "0.5"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    url = re.search(r"viewer: (http://\S+)", proc.stdout).group(1)
    assert url.startswith("http://127.0.0.1:")
    port = int(url.split(":")[2].split("/")[0])
    with pytest.raises(OSError), socket.create_connection(("127.0.0.1", port), timeout=1):
        pass


def test_view_criteria_experiment(experiment, tmp_path):
    result = experiment("view_criteria").main(["--targets", "2", "--out", str(tmp_path / "c.html")])
    assert result["path"].stat().st_size > 500_000
    assert all(-180 < s <= 180 for s in result["swivel_deg"]) and len(result["swivel_deg"]) == 2


def test_view_reach_experiment(experiment, tmp_path):
    result = experiment("view_reach").main(["--frames", "5", "--out", str(tmp_path / "r.html")])
    commands = _commands(result["path"].read_text(encoding="utf-8"))
    anim = next(c for c in commands if c["type"] == "set_animation")
    ellipsoid = [a for a in anim["animations"] if a["path"].endswith("/manipulability")]
    assert len(ellipsoid) == 2  # both arms, with a scale track
    assert {t["name"] for t in ellipsoid[0]["clip"]["tracks"]} == {
        ".position", ".quaternion", ".scale"}
