"""``armposture swivel --criterion one`` at scale: the batched path answers as the stream.

The CLI answers Criterion I rows from the compiled kernel on all rows at once and
enters :class:`~armposture.criteria.SwivelStream` only around the rows that path
cannot answer; these tests compare it with the row-by-row stream (the previous
implementation, kept as ``_stream_one``) bit for bit on trajectories with every kind
of row the stream treats specially, and check the reader and writer.
"""

from __future__ import annotations

import numpy as np
import pytest

import armposture
from armposture.cli import main
from armposture.cli import swivel as cli_swivel
from armposture.criteria import mouth_target
from armposture.criteria.native import swivel_one


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


def _smooth(n, a, b):
    s = np.linspace(0.0, 1.0, n)
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    return np.asarray(a) + p[:, None] * (np.asarray(b) - np.asarray(a))


def _jumps(arm, rng, n):
    """Random wrists in reach with a non-empty feasible set (each a jump)."""
    s = np.asarray(arm.shoulder, float)
    out = []
    while len(out) < n:
        w = s + rng.uniform(-0.4, 0.4, size=3)
        d = np.linalg.norm(w - s)
        if 0.15 < d < 0.5 and arm.feasible_swivel(w).intervals.size:
            out.append(w)
    return np.array(out)


def _special_trajectory(arm, seed=3):
    """Smooth reaches with moved, singular, stretched, far, inner and jumping rows."""
    rng = np.random.default_rng(seed)
    s = np.asarray(arm.shoulder, float)
    ref = np.asarray(arm.reference, float) / np.linalg.norm(arm.reference)
    mouth = mouth_target(1.75, arm.side)
    mouth_dir = mouth / np.linalg.norm(mouth)
    reach = arm.upper_arm_length + arm.forearm_length
    forward = np.array([0.0, 1.0, 0.0])
    parts = [
        _smooth(300, [0.15, 0.25, -0.25], [0.0, 0.40, 0.0]),
        np.array([[-0.237, -0.19, 0.2]] * 4),            # no posture at Criterion I's angle
        _smooth(200, [0.0, 0.40, 0.0], [0.1, 0.35, -0.2]),
        s + 0.4 * ref[None, :].repeat(3, axis=0),          # the arm hanging: swivel undefined
        _smooth(200, [0.1, 0.35, -0.2], [0.05, 0.3, -0.1]),
        s + np.array([0.3, 0.35, 0.4])[:, None] * mouth_dir,  # mouth on the line: I undefined
        _smooth(200, [0.05, 0.3, -0.1], [0.15, 0.35, -0.2]),
        s + reach * forward[None, :].repeat(2, axis=0),    # fully stretched
        s + 0.9 * forward[None, :].repeat(2, axis=0),      # out of reach
        _smooth(200, [0.15, 0.35, -0.2], [0.2, 0.2, -0.3]),
        _jumps(arm, rng, 300),                             # branch changes
        _smooth(200, [0.2, 0.2, -0.3], [0.15, 0.25, -0.25]),
    ]
    w = np.concatenate(parts)
    return np.arange(len(w)) / 1000.0, w


def _same(a, b):
    assert len(a) == len(b) == 5
    for name, x, y in zip(("q", "swivel", "moved", "wrist_moved", "singular"), a, b,
                          strict=True):
        assert x.dtype == y.dtype and np.array_equal(x, y), name


def test_native_kernel_present(arm):
    # the fast path needs the compiled kernel (cc); without it the comparison is moot
    s = np.asarray(arm.shoulder, float)
    if swivel_one(arm, s + mouth_target(1.75, arm.side), "away_from_target") is None:
        pytest.skip("no C compiler: the CLI uses the stream path only")


def test_fast_path_equals_stream_on_a_smooth_reach(arm):
    t = np.arange(5000) / 1000.0
    w = _smooth(5000, [0.15, 0.35, -0.2], [0.0, 0.40, 0.05])
    _same(cli_swivel._fast_one(arm, t, w, 1.75, "nearest", "raise"),
          cli_swivel._stream_one(arm, t, w, 1.75, "nearest", "raise"))


def test_fast_path_equals_stream_on_special_rows(arm):
    t, w = _special_trajectory(arm)
    fast = cli_swivel._fast_one(arm, t, w, 1.75, "nearest", "nearest")
    slow = cli_swivel._stream_one(arm, t, w, 1.75, "nearest", "nearest")
    _same(fast, slow)
    _, _, moved, wrist_moved, singular = slow
    # the trajectory has every kind of row (else the comparison proves less)
    assert moved.any() and wrist_moved.any() and singular.any()
    assert moved[300:304].all() and singular[504:507].all() and singular[707:710].all()
    assert singular[910:912].all() and wrist_moved[912:914].all()  # stretched, far
    # the jumps change branch: rows the compiled path leaves to the stream
    assert np.abs(np.diff(slow[0][1114:1414, :4], axis=0)).sum(axis=1).max() > 0.5


@pytest.mark.parametrize("on_infeasible", ["nearest", "raise"])
def test_fast_path_raises_where_the_stream_raises(arm, on_infeasible):
    t, w = _special_trajectory(arm)
    errors = []
    for fn in (cli_swivel._fast_one, cli_swivel._stream_one):
        with pytest.raises(armposture.ArmPostureError) as info:
            fn(arm, t, w, 1.75, on_infeasible, "raise")
        errors.append((type(info.value), str(info.value)))
    assert errors[0] == errors[1]
    assert errors[0][1].startswith("data row ")


def test_written_csv_reads_back_the_same_bits(tmp_path, arm):
    t, w = _special_trajectory(arm, seed=5)
    src = tmp_path / "in.csv"
    rows = "\n".join(",".join(repr(float(v)) for v in r) for r in np.column_stack([t, w]))
    src.write_text("time,wrist_x,wrist_y,wrist_z\n" + rows + "\n")
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "-o", str(out), "--on-unreachable", "nearest"]) == 0
    q, used, moved, wrist_moved, singular = cli_swivel._stream_one(
        arm, t, w, 1.75, "nearest", "nearest")
    lines = out.read_text().splitlines()
    header = lines[0].split(",")
    assert header == ["time", "swivel_rad", *(f"q{j}" for j in range(1, 8)), "moved",
                      "wrist_moved", "singular"]
    # read back with Python's float(), independent of the writer's library
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    assert data.shape == (len(t), 12)
    expected = np.column_stack([t, used, q, moved, wrist_moved, singular]).astype(float)
    assert np.array_equal(data.view(np.int64), expected.view(np.int64))


def test_reader_names_row_and_column_of_text(tmp_path, capsys):
    src = tmp_path / "in.csv"
    src.write_text("time,wrist_x,wrist_y,wrist_z\n0,0.15,0.35,-0.2\n0.01,0.15,0.35x,-0.2\n")
    assert main(["swivel", str(src), "-o", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err
    assert "'0.35x'" in err and "data row 2" in err and "column 3 (wrist_y)" in err


def test_reader_parses_as_python_float(tmp_path):
    # 17 significant digits, exponents, blanks around numbers: the values float() gives
    rng = np.random.default_rng(7)
    x = rng.normal(size=(2000, 4)) * 10.0 ** rng.integers(-6, 3, size=(2000, 4))
    x[:, 0] = np.cumsum(np.abs(x[:, 0])) + 1e-3
    texts = [[f"{v:.17g}" if k % 3 else f"{v:.20e}" for k, v in enumerate(r)] for r in x]
    src = tmp_path / "in.csv"
    src.write_text("time,wrist_x,wrist_y,wrist_z\n" + "\n".join(",".join(r) for r in texts))
    got = cli_swivel._read(str(src))
    ref = np.array([[float(v) for v in r] for r in texts])
    assert np.array_equal(got["time"], ref[:, 0]) and np.array_equal(got["wrist"], ref[:, 1:])


def test_dash_reads_standard_input_and_writes_standard_output(tmp_path):
    import subprocess
    import sys

    t = np.arange(20) / 100.0
    w = _smooth(20, [0.15, 0.25, -0.25], [0.0, 0.40, 0.0])
    text = "time,wrist_x,wrist_y,wrist_z\n" + "\n".join(
        ",".join(repr(float(v)) for v in r) for r in np.column_stack([t, w])) + "\n"
    src = tmp_path / "in.csv"
    src.write_text(text)
    out = tmp_path / "out.csv"
    assert main(["swivel", str(src), "-o", str(out)]) == 0
    code = "import sys; from armposture.cli import main; sys.exit(main(sys.argv[1:]))"
    got = subprocess.run([sys.executable, "-c", code, "swivel", "-", "-o", "-"], input=text,
                         capture_output=True, text=True, timeout=60)
    assert got.returncode == 0, got.stderr
    assert got.stdout == out.read_text()
    bad = subprocess.run([sys.executable, "-c", code, "swivel", "-", "-o", "-"],
                         input="time,wrist_x\n0,1\n", capture_output=True, text=True,
                         timeout=60)
    assert bad.returncode == 2 and "standard input: missing column(s)" in bad.stderr
    assert bad.stdout == ""
