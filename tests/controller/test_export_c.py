"""The exported C function against the Python estimator.

Compiled with the system C compiler (``cc -O2 -std=c99 ... -lm``); skipped with a
reason when there is none. The Python side is the library's Criterion I closed form
and the exact nearest feasible posture of the kinematics core, computed here
independently of the exported expressions.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import armposture
from armposture.criteria import criterion_one, mouth_target
from armposture.exceptions import (
    InputError,
    JointLimitError,
    SingularConfigurationError,
    UnreachableError,
)

README = Path(__file__).resolve().parents[2] / "README.md"
CC = shutil.which("cc")
pytestmark = pytest.mark.skipif(CC is None, reason="no C compiler 'cc' on PATH "
                                "(.ci/run installs gcc when absent)")

DRIVER = r"""
#include <stdio.h>
#include "armposture_swivel.h"
int main(void) {
    double w[3], phi, q[4];
    while (scanf("%lf %lf %lf", &w[0], &w[1], &w[2]) == 3) {
        int r;
        phi = 0.0; q[0] = q[1] = q[2] = q[3] = 0.0;
        r = armposture_swivel_one(w, &phi, q);
        printf("%d %.17g %.17g %.17g %.17g %.17g\n", r, phi, q[0], q[1], q[2], q[3]);
    }
    return 0;
}
"""


def _build(folder: Path, main_source: str, *args: str) -> Path:
    from armposture.cli import main

    assert main(["export-c", "-o", str(folder), *args]) == 0
    (folder / "main.c").write_text(main_source)
    exe = folder / "main"
    subprocess.run([CC, "-O2", "-std=c99", "-o", str(exe), str(folder / "main.c"),
                    str(folder / "armposture_swivel.c"), "-lm"], check=True,
                   capture_output=True, text=True)
    return exe


def _python_estimate(arm, wrist, mouth):
    """(code, swivel, q4) of the Python estimator: Criterion I, then the nearest feasible."""
    try:
        phi = float(criterion_one(arm.shoulder, wrist, mouth, arm.reference,
                                  upper_arm_length=arm.upper_arm_length,
                                  forearm_length=arm.forearm_length))
    except UnreachableError:
        return -1, None, None
    except SingularConfigurationError:
        return -3, None, None
    try:
        got = arm.nearest_feasible(wrist, phi)
    except JointLimitError:
        return -2, None, None
    return int(got.moved), got.swivel, np.asarray(got.q)[:4]


@pytest.mark.parametrize("side", ["right", "left"])
def test_c_function_equals_the_python_estimator_on_10000_wrists(tmp_path, side):
    height = 1.75 if side == "right" else 1.62
    exe = _build(tmp_path, DRIVER, "--side", side, "--height", str(height), "--mass", "60")
    arm = armposture.load_exo_ul7(side, body_mass=60.0, height=height)
    mouth = arm.shoulder + mouth_target(height, side)
    rng = np.random.default_rng(11)
    n = 10_000 if side == "right" else 2_000
    reach = arm.upper_arm_length + arm.forearm_length
    wrists = arm.shoulder + rng.uniform(-1.05, 1.05, (n, 3)) * reach
    text = "\n".join(" ".join(repr(float(v)) for v in w) for w in wrists)
    lines = subprocess.run([str(exe)], input=text, capture_output=True, text=True,
                           check=True).stdout.splitlines()
    assert len(lines) == n
    counts: dict[int, int] = {}
    for w, line in zip(wrists, lines, strict=True):
        parts = line.split()
        code_c, phi_c = int(parts[0]), float(parts[1])
        q_c = np.array([float(v) for v in parts[2:6]])
        code, phi, q = _python_estimate(arm, w, mouth)
        counts[code] = counts.get(code, 0) + 1
        assert code_c == code, (w.tolist(), code_c, code)
        if code < 0:
            continue
        assert abs(math.remainder(phi_c - phi, 2 * math.pi)) <= 1e-9
        assert np.max(np.abs(q_c - q)) <= 1e-9
        full_c, full_p = np.zeros(7), np.zeros(7)
        full_c[:4], full_p[:4] = q_c, q
        for p_c, p_p in zip(arm.joint_centres(full_c), arm.joint_centres(full_p), strict=True):
            assert np.max(np.abs(np.asarray(p_c) - np.asarray(p_p))) <= 1e-12
        # independent of the Python estimator: the posture reaches the wrist, inside limits
        assert np.max(np.abs(np.asarray(arm.joint_centres(full_c)[2]) - w)) <= 1e-9
        assert bool(arm.within_limits(full_c))
    # every return class occurs (Criterion I's angle, moved, out of reach, no posture)
    assert all(counts.get(k, 0) > 0 for k in (0, 1, -1, -2)), counts


def test_c_function_handles_singular_and_non_finite_wrists(tmp_path):
    exe = _build(tmp_path, DRIVER)
    arm = armposture.load_exo_ul7("right")
    reach = arm.upper_arm_length + arm.forearm_length
    cases = {
        "nan nan nan": -1,
        "0 0 -0.4": -3,  # arm hanging along the reference: swivel angle undefined
        f"0 {reach * 1.001!r} 0": -1,
        "0 0 0": -1,  # the wrist at the shoulder is out of the reachable shell
    }
    text = "\n".join(cases)
    lines = subprocess.run([str(exe)], input=text, capture_output=True, text=True,
                           check=True).stdout.splitlines()
    assert [int(line.split()[0]) for line in lines] == list(cases.values())


def test_generated_source_is_c99_with_math_h_only(tmp_path):
    from armposture.cli import main

    assert main(["export-c", "-o", str(tmp_path)]) == 0
    source = (tmp_path / "armposture_swivel.c").read_text()
    header = (tmp_path / "armposture_swivel.h").read_text()
    includes = set(re.findall(r"#include\s*[<\"]([^>\"]+)[>\"]", source + header))
    assert includes == {"math.h", "armposture_swivel.h"}
    assert "malloc" not in source and "free(" not in source
    assert ("int armposture_swivel_one(const double wrist[3], double *swivel, double q[4]);"
            in header)
    # strict compile of the library part alone
    subprocess.run([CC, "-O2", "-std=c99", "-pedantic", "-Werror=implicit-function-declaration",
                    "-c", str(tmp_path / "armposture_swivel.c"), "-o",
                    str(tmp_path / "a.o")], check=True, capture_output=True, text=True)


def test_readme_c_example_compiles_and_runs(tmp_path):
    blocks = re.findall(r"```c\n(.*?)```", README.read_text(), flags=re.S)
    example = [b for b in blocks if "armposture_swivel_one" in b and "main" in b]
    if not example:
        pytest.fail("README.md has no C example calling armposture_swivel_one")
    exe = _build(tmp_path, example[0])
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    code, swivel = out.split()[:2]
    assert int(code) in (0, 1)
    arm = armposture.load_exo_ul7("right")
    wrist = [float(v) for v in re.search(r"wrist\[3\]\s*=\s*\{([^}]*)\}",
                                         example[0]).group(1).split(",")]
    expected = _python_estimate(arm, np.array(wrist), arm.shoulder + mouth_target(1.75))
    assert abs(float(swivel) - expected[1]) < 1e-6  # printed with %.6f


def test_skipping_roots_without_a_possible_posture_changes_no_answer(tmp_path):
    """The driver skips the boundary roots where no branch can be inside the limits
    (a joint outside at Criterion I's angle with no root of its own on the way). Built
    with AP_PRUNE=0 it evaluates a posture at every root: the answers must be the same
    bits, on 20,000 wrists of which about a tenth are moved."""
    from armposture.cli import main

    assert main(["export-c", "-o", str(tmp_path)]) == 0
    (tmp_path / "main.c").write_text(DRIVER)
    exes = []
    for prune in ("1", "0"):
        exe = tmp_path / f"main{prune}"
        subprocess.run([CC, "-O2", "-std=c99", f"-DAP_PRUNE={prune}", "-o", str(exe),
                        str(tmp_path / "main.c"), str(tmp_path / "armposture_swivel.c"),
                        "-lm"], check=True, capture_output=True, text=True)
        exes.append(exe)
    arm = armposture.load_exo_ul7("right")
    rng = np.random.default_rng(23)
    reach = arm.upper_arm_length + arm.forearm_length
    wrists = arm.shoulder + rng.uniform(-1.0, 1.0, (20_000, 3)) * reach
    text = "\n".join(" ".join(repr(float(v)) for v in w) for w in wrists)
    pruned, full = (subprocess.run([str(e)], input=text, capture_output=True, text=True,
                                   check=True).stdout.splitlines() for e in exes)
    assert len(pruned) == len(wrists)
    assert pruned == full
    moved = sum(line.split()[0] == "1" for line in full)
    assert moved > 1500, moved


C2_DRIVER = r"""
#include <stdio.h>
#include "armposture_c2.h"
int main(void) {
    armposture_c2_state st;
    armposture_c2_scratch scratch;
    double w[3], dt, r[18];
    int j;
    if (scanf("%lf %lf", &st.phi_prev, &st.phi_before) != 2) return 1;
    st.has_before = 0.0;
    for (j = 0; j < 4; ++j) if (scanf("%lf", &st.q[j]) != 1) return 1;
    for (j = 0; j < 4; ++j) if (scanf("%lf", &st.qd[j]) != 1) return 1;
    for (j = 0; j < 4; ++j) if (scanf("%lf", &st.tau[j]) != 1) return 1;
    while (scanf("%lf %lf %lf %lf", &w[0], &w[1], &w[2], &dt) == 4) {
        int code = armposture_c2_update(&st, w, dt, &scratch, r);
        printf("%d", code);
        for (j = 0; j < 18; ++j) printf(" %.17g", r[j]);
        printf("\n");
    }
    return 0;
}
"""


def _reach(side: str = "right"):
    """A 0.6 s minimum-jerk reach sampled at 100 Hz: (t, wrist [m]), mirrored for the left."""
    t = np.arange(0.0, 0.605, 0.01)
    s = t / 0.6
    a, b = np.array([0.15, 0.25, -0.25]), np.array([-0.05, 0.40, 0.05])
    if side == "left":
        a, b = a * [-1, 1, 1], b * [-1, 1, 1]
    return t, a + (10 * s**3 - 15 * s**4 + 6 * s**5)[:, None] * (b - a)


def _step_c2_along(exe: Path, ref, t) -> np.ndarray:
    """Run the C2_DRIVER program from the first row of ``ref`` along its wrists."""
    first = [ref.swivel[0], 0.0, *ref.q[0, :4], *ref.qd[0], *ref.torque[0]]
    lines = [" ".join(repr(float(v)) for v in first)]
    lines += [" ".join(repr(float(v)) for v in (*ref.wrist[k], t[k] - t[k - 1]))
              for k in range(1, len(t))]
    out = subprocess.run([str(exe)], input="\n".join(lines), capture_output=True, text=True,
                         check=True).stdout.splitlines()
    return np.array([[float(v) for v in line.split()] for line in out])


def _assert_rows_follow(rows: np.ndarray, ref, n: int) -> None:
    """The C rows (code, swivel, cost, q, qd, qdd, tau) against criterion_two's rows 1.."""
    assert rows.shape == (n - 1, 19)
    assert np.all(rows[:, 0] == 0)
    np.testing.assert_allclose(rows[:, 1], ref.swivel[1:], rtol=0, atol=1e-10)
    np.testing.assert_allclose(rows[:, 2], ref.work, rtol=1e-9, atol=1e-12)
    dq = np.remainder(rows[:, 3:7] - ref.q[1:, :4] + np.pi, 2 * np.pi) - np.pi
    assert np.max(np.abs(dq)) <= 1e-10
    np.testing.assert_allclose(rows[:, 7:11], ref.qd[1:], rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(rows[:, 11:15], ref.qdd[1:], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(rows[:, 15:19], ref.torque[1:], rtol=1e-8, atol=1e-8)


def test_criterion_two_step_in_c_follows_the_numpy_criterion_two(tmp_path, monkeypatch):
    """The exported Criterion II step (state in the caller's struct), stepped along a
    reach from the first sample's state, against criterion_two on its NumPy path
    (Fan + the vectorised Newton-Euler: other arithmetic)."""
    from armposture.criteria import criterion_two
    from armposture.criteria.export_c2 import export_criterion_two_c

    export_criterion_two_c(tmp_path)
    (tmp_path / "main.c").write_text(C2_DRIVER)
    exe = tmp_path / "main"
    subprocess.run([CC, "-O2", "-std=c99", "-o", str(exe), str(tmp_path / "main.c"),
                    str(tmp_path / "armposture_c2.c"), "-lm"], check=True,
                   capture_output=True, text=True)
    arm = armposture.load_exo_ul7("right")
    t, wrist = _reach()
    monkeypatch.setenv("ARMPOSTURE_NATIVE", "0")
    ref = criterion_two(arm, t, wrist, -0.3)
    _assert_rows_follow(_step_c2_along(exe, ref, t), ref, len(t))


def test_cli_criterion_both_compiles_pedantic_and_the_step_follows_criterion_two(tmp_path):
    """``armposture export-c --criterion both`` for a left arm of 60 kg and 1.62 m: the
    four files, compiled into one program with -pedantic-errors (the two exports link
    together), the Criterion II step stepped along a reach against criterion_two of
    the same subject (its default path: the in-process compiled kernel, NumPy without
    one); the subject's options reach the export (75 kg inertias would move the
    torques)."""
    from armposture.cli import main
    from armposture.criteria import criterion_two

    out = tmp_path / "fw"
    assert main(["export-c", "-o", str(out), "--criterion", "both", "--side", "left",
                 "--mass", "60", "--height", "1.62"]) == 0
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith(".")) == [
        "armposture_c2.c", "armposture_c2.h", "armposture_swivel.c", "armposture_swivel.h"]
    (out / "main.c").write_text(C2_DRIVER.replace(
        '#include "armposture_c2.h"', '#include "armposture_c2.h"\n#include "armposture_swivel.h"'))
    exe = out / "main"
    subprocess.run([CC, "-O2", "-std=c99", "-pedantic-errors", "-o", str(exe),
                    str(out / "main.c"), str(out / "armposture_c2.c"),
                    str(out / "armposture_swivel.c"), "-lm"], check=True,
                   capture_output=True, text=True)
    arm = armposture.load_exo_ul7("left", body_mass=60.0, height=1.62)
    t, wrist = _reach("left")
    ref = criterion_two(arm, t, wrist, 0.3)
    _assert_rows_follow(_step_c2_along(exe, ref, t), ref, len(t))


@pytest.mark.parametrize("criterion, files", [
    (None, ["armposture_swivel.c", "armposture_swivel.h"]),
    ("one", ["armposture_swivel.c", "armposture_swivel.h"]),
    ("two", ["armposture_c2.c", "armposture_c2.h"]),
])
def test_cli_criterion_chooses_the_files(tmp_path, capsys, criterion, files):
    """The default is Criterion I alone (as before the option); each file is printed,
    then the one summary line names the files."""
    from armposture.cli import main

    out = tmp_path / "fw"
    extra = [] if criterion is None else ["--criterion", criterion]
    assert main(["export-c", "-o", str(out), *extra]) == 0
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith(".")) == files
    captured = capsys.readouterr()
    assert sorted(Path(line).name for line in captured.out.splitlines()) == files
    assert captured.err.strip().splitlines()[-1].startswith(
        f"armposture export-c: {files[1].replace('.h', '.h, ')}{files[0]} for the right arm")


def test_cli_criterion_two_is_compiled_like_criterion_one_and_the_same_as_the_library(tmp_path):
    """The CLI's Criterion II files are those of export_criterion_two_c, byte for byte."""
    from armposture.cli import main
    from armposture.criteria.export_c2 import export_criterion_two_c

    assert main(["export-c", "-o", str(tmp_path / "cli"), "--criterion", "two",
                 "--mass", "82"]) == 0
    lib = export_criterion_two_c(tmp_path / "lib", body_mass=82.0)
    for path in lib:
        assert (tmp_path / "cli" / path.name).read_bytes() == path.read_bytes()


def test_cli_a_bad_criterion_is_named_by_its_flag(tmp_path, capsys):
    from armposture.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["export-c", "-o", str(tmp_path / "fw"), "--criterion", "combined"])
    err = capsys.readouterr().err
    assert stop.value.code == 2
    assert "--criterion" in err and "'combined'" in err and "two" in err, err
    assert not (tmp_path / "fw").exists()


def test_cli_help_documents_the_criterion_two_step():
    from armposture.cli import build_parser

    sub = build_parser()._subparsers._group_actions[0].choices["export-c"]
    text = " ".join(sub.format_help().split())
    for needed in ("--criterion", "armposture_c2.h", "armposture_c2_update(", "dt",
                   "armposture_c2_state", "0 ok (the state advanced)", "2 a degenerate wrist",
                   "--criterion both"):
        assert needed in text, needed


def test_readme_criterion_two_example_compiles_and_follows_the_python_stepper(tmp_path):
    """The README's C example of the Criterion II step (its state in the caller's
    struct, started at Criterion I's posture with zero rates and torques), built from
    ``export-c --criterion both`` with -pedantic-errors, against the library's
    GreedyStepper on its NumPy path stepped from the same state along the same wrists."""
    from armposture.cli import main
    from armposture.criteria.config import load_criterion_two
    from armposture.criteria.criterion_two import GreedyStepper

    blocks = re.findall(r"```c\n(.*?)```", README.read_text(), flags=re.S)
    example = [b for b in blocks if "armposture_c2_update" in b and "main" in b]
    if not example:
        pytest.fail("README.md has no C example calling armposture_c2_update")
    source = example[0]
    path = re.search(r"k <= (\d+);.*?wrist\[1\] = ([-\d.]+) \+ ([-\d.]+) \* s \* s \* "
                     r"\(3\.0 - 2\.0 \* s\);.*?armposture_c2_update\(&state, wrist, ([\d.]+),",
                     source, flags=re.S)
    if path is None:
        pytest.fail("the README's Criterion II example no longer moves the wrist as this "
                    "test replays it (wrist[1] = a + b * s * s * (3.0 - 2.0 * s), dt)")
    steps, start, distance, dt = int(path[1]), float(path[2]), float(path[3]), float(path[4])
    out = tmp_path / "fw"
    assert main(["export-c", "-o", str(out), "--criterion", "both"]) == 0
    (tmp_path / "main.c").write_text(source)
    exe = tmp_path / "main"
    subprocess.run([CC, "-O2", "-std=c99", "-pedantic-errors", f"-I{out}", "-o", str(exe),
                    str(tmp_path / "main.c"), str(out / "armposture_swivel.c"),
                    str(out / "armposture_c2.c"), "-lm"], check=True,
                   capture_output=True, text=True)
    code, swivel = subprocess.run([str(exe)], capture_output=True, text=True,
                                  check=True).stdout.split()
    assert int(code) == 0
    arm = armposture.load_exo_ul7("right")
    wrist = np.array([float(v) for v in re.search(r"wrist\[3\]\s*=\s*\{([^}]*)\}",
                                                  source).group(1).split(",")])
    first, phi0, q0 = _python_estimate(arm, wrist, arm.shoulder + mouth_target(1.75))
    assert first == 0
    stepper = GreedyStepper(arm, load_criterion_two(), native=False)
    phi, before, q, qd, tau = phi0, None, q0, np.zeros(4), np.zeros(len(stepper.sel))
    for k in range(1, steps + 1):
        s = k / steps
        wrist[1] = start + distance * s * s * (3.0 - 2.0 * s)
        got = stepper.step(wrist.copy(), phi, q, qd, tau, dt, k, before)
        before, phi, q, qd, tau = phi, got[0], got[2], got[3], got[5]
    assert abs(math.remainder(float(swivel) - phi, 2 * math.pi)) < 1e-6  # printed with %.6f
    assert abs(phi - phi0) > 0.005  # the reach moves the angle (the test would see a stuck step)


def test_c_export_of_a_subject_with_measured_segment_lengths(tmp_path):
    """``export_c`` takes the subject keywords of ``load_exo_ul7`` (measured L1, L2, sex):
    the C answers as the Python estimator of that arm, and its postures put the elbow
    L1 from the shoulder and the wrist L2 from the elbow (the measured lengths)."""
    from armposture.criteria.export_c import export_c

    l1, l2 = 0.312, 0.281
    body = {"body_mass": 68.0, "height": 1.70, "upper_arm_length": l1,
            "forearm_length": l2, "sex": "female"}
    header, source = export_c(tmp_path, side="left", **body)
    text = header.read_text()
    assert f"L1 = {l1:.6f} m" in text and f"L2 = {l2:.6f} m" in text and "female" in text
    (tmp_path / "main.c").write_text(DRIVER)
    exe = tmp_path / "main"
    subprocess.run([CC, "-O2", "-std=c99", "-o", str(exe), str(tmp_path / "main.c"),
                    str(source), "-lm"], check=True, capture_output=True, text=True)
    arm = armposture.load_exo_ul7("left", **body)
    mouth = arm.shoulder + mouth_target(1.70, "left")
    wrists = arm.shoulder + np.random.default_rng(5).uniform(-0.9, 0.9, (400, 3)) * (l1 + l2)
    text_in = "\n".join(" ".join(repr(float(v)) for v in w) for w in wrists)
    lines = subprocess.run([str(exe)], input=text_in, capture_output=True, text=True,
                           check=True).stdout.splitlines()
    answered = 0
    for w, line in zip(wrists, lines, strict=True):
        parts = line.split()
        code, phi, q = _python_estimate(arm, w, mouth)
        assert int(parts[0]) == code
        if code < 0:
            continue
        answered += 1
        q_c = np.zeros(7)
        q_c[:4] = [float(v) for v in parts[2:6]]
        assert np.max(np.abs(q_c[:4] - q)) <= 1e-9
        s, e, wc = (np.asarray(p) for p in arm.joint_centres(q_c)[:3])
        assert abs(np.linalg.norm(e - s) - l1) <= 1e-9
        assert abs(np.linalg.norm(wc - e) - l2) <= 1e-9
        assert np.max(np.abs(wc - w)) <= 1e-9
    assert answered > 100


@pytest.mark.parametrize("function", ["export_c", "export_criterion_two_c"])
def test_an_unknown_subject_keyword_is_refused_before_any_file(tmp_path, function):
    import importlib

    module = "export_c" if function == "export_c" else "export_c2"
    export = getattr(importlib.import_module(f"armposture.criteria.{module}"), function)
    with pytest.raises(InputError, match="bodymass") as info:
        export(tmp_path / "out", bodymass=80.0)
    assert info.value.argument == "bodymass"
    assert "body_mass" in str(info.value)  # names the keyword meant
    assert not (tmp_path / "out").exists()
