"""``armposture reproduce``: the report, missing and failing studies, interrupted runs."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from armposture.exceptions import InputError
from armposture.report import Comparison, Section
from armposture.report.reproduce import MARKER_FILE, STUDIES, reproduce
from conftest import shared_data_dir


def _figure(path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot([0, 1, 2], [0, 1, 4])
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def good_study(out_dir: Path, *, quick: bool, progress=None) -> Section:
    if progress:
        progress("drawing the figure")
    fig = _figure(out_dir / "curve.png")
    table = out_dir / "numbers.csv"
    table.write_text("target,swivel_deg\n1,-30.5\n2,-12.0\n", encoding="utf-8")
    return Section(
        key="good", title="A good study", summary=f"simulated data, quick={quick}",
        figures=[(fig, "the curve")], tables={"numbers": table},
        comparisons=[Comparison("median error", 2.5, 3.0, "deg", "fewer targets", "004 Fig 12"),
                     Comparison("trend", "yes", "yes")],
        metrics={"median_error_deg": 2.5, "undefined": float("nan")},
    )


def failing_study(out_dir: Path, *, quick: bool, progress=None) -> Section:
    raise ValueError("a bug in this study")


def interrupted_study(out_dir: Path, *, quick: bool, progress=None) -> Section:
    _figure(out_dir / "half.png")
    raise KeyboardInterrupt


def not_a_section(out_dir: Path, *, quick: bool, progress=None):
    return {"title": "wrong type"}


def _leftovers(parent: Path) -> list[str]:
    return [p.name for p in parent.iterdir() if ".building-" in p.name or ".old-" in p.name]


def test_report_has_every_figure_table_and_comparison(tmp_path, capsys):
    out = tmp_path / "report"
    report = reproduce(out, quick=True, scenes=False, studies={
        "good": good_study, "missing": "armposture._no_such_study", "broken": failing_study,
        "wrong": not_a_section})
    status = {o.key: o.status for o in report.outcomes}
    assert status == {"good": "ok", "missing": "not available", "broken": "failed",
                      "wrong": "failed"}
    assert not report.ok
    page = (out / "index.html").read_text(encoding="utf-8")
    assert '<meta name="armposture-report" content="complete">' in page
    images = re.findall(r'<img src="([^"]+)"', page)
    assert images == ["good/curve.png"]
    assert all((out / rel).stat().st_size > 1000 for rel in images)
    assert "the curve" in page and "-30.5" in page  # caption and CSV preview
    assert "-0.5 (-17 %)" in page  # our 2.5 against the paper's 3.0
    assert "fewer targets" in page and "004 Fig 12" in page
    assert "not available" in page and "a bug in this study" in page
    metrics = json.loads((out / "metrics.json").read_text(encoding="utf-8"))
    assert metrics["complete"] is True and metrics["quick"] is True
    good = metrics["studies"]["good"]
    assert good["metrics"] == {"median_error_deg": 2.5, "undefined": None}
    assert good["comparisons"][0]["paper"] == 3.0
    assert metrics["studies"]["broken"]["status"] == "failed"
    assert (out / MARKER_FILE).exists()
    assert _leftovers(tmp_path) == []
    # progress is shown while it runs
    assert "good" in capsys.readouterr().err


def test_interrupted_run_leaves_nothing_that_looks_complete(tmp_path):
    out = tmp_path / "report"
    with pytest.raises(KeyboardInterrupt):
        reproduce(out, quick=True, scenes=False, show_progress=False,
                  studies={"good": good_study, "interrupted": interrupted_study})
    assert not out.exists()
    assert _leftovers(tmp_path) == []


def test_interrupted_rerun_keeps_the_previous_report(tmp_path):
    out = tmp_path / "report"
    reproduce(out, quick=True, scenes=False, show_progress=False, studies={"good": good_study})
    before = (out / "index.html").read_bytes()
    with pytest.raises(KeyboardInterrupt):
        reproduce(out, quick=True, scenes=False, show_progress=False,
                  studies={"interrupted": interrupted_study})
    assert (out / "index.html").read_bytes() == before
    assert not (out / "interrupted").exists()
    assert _leftovers(tmp_path) == []
    # a finished rerun replaces it
    reproduce(out, quick=False, scenes=False, show_progress=False, studies={"good": good_study})
    assert "default size" in (out / "index.html").read_text(encoding="utf-8")


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL], ids=["ctrl-c", "kill"])
def test_a_signalled_run_leaves_no_report(tmp_path, sig):
    """Ctrl-C removes the build; SIGKILL cannot be cleaned up after, but leaves no index."""
    script = tmp_path / "slow.py"
    script.write_text(textwrap.dedent(f"""
        import time, sys
        sys.path.insert(0, {str(Path(__file__).parent)!r})
        from armposture.report.reproduce import reproduce
        from test_reproduce import good_study
        def slow(out_dir, *, quick, progress=None):
            (out_dir / "started").write_text("x")
            time.sleep(60)
        reproduce({str(tmp_path / "report")!r}, scenes=False, show_progress=False,
                  studies={{"good": good_study, "slow": slow}})
    """), encoding="utf-8")
    proc = subprocess.Popen([sys.executable, str(script)])
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if list(tmp_path.glob(".report.building-*/slow/started")):
                break
            time.sleep(0.05)
        else:
            pytest.fail("the slow study never started")
    finally:
        os.kill(proc.pid, sig)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    assert not (tmp_path / "report").exists()
    builds = list(tmp_path.glob(".report.building-*"))
    if sig == signal.SIGINT:
        assert proc.returncode != 0 and builds == []
    else:
        assert len(builds) == 1 and (builds[0] / "good" / "curve.png").exists()
        assert not (builds[0] / "index.html").exists()


def test_refuses_to_overwrite_a_folder_that_is_not_a_report(tmp_path):
    out = tmp_path / "thesis"
    out.mkdir()
    (out / "chapter1.tex").write_text("precious", encoding="utf-8")
    with pytest.raises(InputError, match="not an armposture report"):
        reproduce(out, quick=True, scenes=False, show_progress=False,
                  studies={"good": good_study})
    assert (out / "chapter1.tex").read_text(encoding="utf-8") == "precious"
    with pytest.raises(InputError, match="unknown studies"):
        reproduce(tmp_path / "r", only=["nope"], studies={"good": good_study})


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    """``armposture reproduce --quick`` once, shared by the tests that read it."""
    out = tmp_path_factory.mktemp("quick") / "report"
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "armposture", "reproduce", "-o", str(out),
                        "--quick"], capture_output=True, text=True, timeout=600)
    return out, r, time.perf_counter() - t0


def test_cli_quick_run_of_the_real_studies(quick_run):
    """The main job on the embedded defaults: every study runs, small, and succeeds."""
    out, r, elapsed = quick_run
    assert r.returncode in (0, 1), r.stderr  # 1: a study failed (checked below)
    page = (out / "index.html").read_text(encoding="utf-8")
    metrics = json.loads((out / "metrics.json").read_text(encoding="utf-8"))
    assert set(STUDIES) <= set(metrics["studies"])
    # every dependency of the studies is a dependency of the package: none may be
    # "not available" or "failed" in a full install
    not_ok = {k: (e["status"], e.get("error")) for k, e in metrics["studies"].items()
              if e["status"] != "ok"}
    assert not not_ok, not_ok
    # the reaching study really ran Criterion II (not only noted that it could not)
    assert "reaching.criterion_two.max_deg" in metrics["studies"]["reaching"]["metrics"]
    for entry in metrics["studies"].values():
        for fig in entry.get("figures", []):
            assert (out / fig).is_file(), fig
            assert f'src="{fig}"' in page
        for scene in entry.get("scenes", []):
            assert (out / scene).is_file()
    assert r.returncode == 0, r.stdout
    assert "report:" in r.stdout
    print(f"reproduce --quick: {elapsed:.1f} s, studies "
          f"{ {k: e['status'] for k, e in metrics['studies'].items()} }")


REFERENCE = Path(__file__).parent / "reference" / "metrics_quick.json"


def test_quick_run_numbers_equal_the_stored_reference(quick_run):
    """Every number of metrics.json as at the reference commit (timings, dates, paths aside).

    The reference was first ``armposture reproduce --quick`` at fe50643, before the
    layout change of the package; it was regenerated when intended moves had landed
    (each regeneration's commit lists the numbers that moved and why; the last: the
    report's numbers from random draws became means over seeds with their spread). A
    change that moves a number fails here and prints each one;
    when the move is intended, regenerate the reference and say why in the commit
    (``python -m armposture.report.compare_metrics`` compares two files by hand).
    """
    from armposture.report.compare_metrics import compare_metrics, numbers

    out, r, _ = quick_run
    assert (out / "metrics.json").is_file(), r.stderr
    reference = json.loads(REFERENCE.read_text(encoding="utf-8"))
    new = json.loads((out / "metrics.json").read_text(encoding="utf-8"))
    # The real-humans section runs only where the UE-ADL recordings are; without them it
    # says NOT RUN and has no numbers, so it is compared only when both runs had the data.
    if "humans" in reference["studies"] and not new["studies"].get("humans", {}).get(
            "metrics", {}).get("trials"):
        assert shared_data_dir() is None or not (shared_data_dir() / "ue_adl").is_dir(), (
            "the UE-ADL recordings are present but the humans section has no trials")
        print("humans section not compared: the UE-ADL recordings are absent")
        reference["studies"].pop("humans")
        new["studies"].pop("humans", None)
    assert len(dict(numbers(reference))) > 80  # the comparison really has numbers to compare
    diffs = compare_metrics(reference, new, rtol=1e-9)
    if shared_data_dir() is None:
        # Without ../shared/data the rows computed from real recordings (their names say
        # "real") are absent from the new run; only those may be missing.
        skipped = [d for d in diffs if d.b is None and "real" in d.key]
        for d in skipped:
            print("not compared (real recordings absent):", d.key)
        diffs = [d for d in diffs if d not in skipped]
    for d in diffs:
        print(d)
    assert not diffs, f"{len(diffs)} numbers differ from {REFERENCE.name}:\n" + "\n".join(
        map(str, diffs))


def test_metrics_comparison_finds_a_moved_missing_or_extra_number(tmp_path, capsys):
    from armposture.report.compare_metrics import compare_metrics, main

    a = {"seconds": 1.0, "command": "x", "studies": {"s": {
        "metrics": {"m": 1.0, "gone": 2.0, "nan": None, "zero": 0.0},
        "comparisons": [{"quantity": "q", "ours": 3.5, "paper": "< 4"}],
        "figures": ["s/a.png"]}}}
    b = {"seconds": 9.0, "command": "y", "studies": {"s": {
        "metrics": {"m": 1.0 + 1e-12, "nan": 5.0, "zero": 1e-300, "new": 1.0},
        "comparisons": [{"quantity": "q", "ours": 3.6, "paper": "< 4"}],
        "figures": ["s/b.png"]}}}
    keys = [d.key for d in compare_metrics(a, b)]
    assert keys == ["studies/s/metrics/gone", "studies/s/metrics/nan", "studies/s/metrics/zero",
                    "studies/s/comparisons[q]/ours", "studies/s/metrics/new"]
    assert compare_metrics(a, a) == []
    assert [d.key for d in compare_metrics(a, b, atol=1e-200)][2] != "studies/s/metrics/zero"
    pa, pb = tmp_path / "a.json", tmp_path / "b.json"
    pa.write_text(json.dumps(a))
    pb.write_text(json.dumps(b))
    assert main([str(pa), str(pb)]) == 1
    printed = capsys.readouterr().out
    assert "studies/s/metrics/gone: 2.0 != None" in printed and "5 of 5 numbers differ" in printed
    assert main([str(pa), str(pa)]) == 0


def test_report_scene_of_a_reaching_trial_has_every_estimate():
    """The report's 3D view of a simulated trial: four arms, each on its own swivel angle."""
    import numpy as np

    from armposture.reaching import simulate_protocol
    from armposture.report.reproduce import _reaching_trial_scene

    scene = _reaching_trial_scene()
    assert set(scene.postures) == {"measured", "criterion_1", "criterion_2", "combined"}
    _, trials = simulate_protocol(0, n_subjects=1, repeats=1)
    trial = trials[0]
    arm = scene.arm
    for name, q in scene.postures.items():
        assert q.shape == (len(trial.time), 7), name
        _, _, wrist = arm.joint_centres(q)
        np.testing.assert_allclose(wrist, trial.wrist - trial.shoulder, atol=1e-9, err_msg=name)
    np.testing.assert_allclose(arm.swivel(scene.postures["measured"]), trial.swivel, atol=1e-9)
    spread = np.ptp(arm.swivel(scene.postures["criterion_1"]) - trial.swivel)
    assert spread > 0  # a prediction, not a copy of the measurement


def test_a_study_scene_is_exported_in_its_section(tmp_path):
    import numpy as np

    from armposture.report import PostureScene

    def with_scene(out_dir: Path, *, quick: bool, progress=None) -> Section:
        q = np.radians([10.0, 20.0, 0.0, 60.0, 0.0, 0.0, 0.0])
        return Section("s", "Study with a scene", "simulated",
                       scenes=[PostureScene("my postures", {"measured": q,
                                                            "criterion_1": q + 0.1})])

    report = reproduce(tmp_path / "r", quick=True, show_progress=False,
                       studies={"s": with_scene})
    outcome = report.outcomes[0]
    assert outcome.status == "ok" and outcome.scene_files == [("scenes/s_0.html", "my postures")]
    scene_page = (tmp_path / "r" / "scenes" / "s_0.html").read_text(encoding="utf-8")
    assert "Criterion I" in scene_page and "Measured" in scene_page  # the legend
    page = (tmp_path / "r" / "index.html").read_text(encoding="utf-8")
    section = page[page.index('<section id="s">'):page.index("</section>")]
    assert 'src="scenes/s_0.html"' in section
    # the report's own views come after the studies
    assert report.outcomes[-1].key == "scene" and report.outcomes[-1].scene_files
