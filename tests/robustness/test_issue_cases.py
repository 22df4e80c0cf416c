"""Each bad input and fault listed in issue 14 (the parts owned by the library, not the
output folders), one test each, plus every CLI command given bad options.

Expected answers are a specific ArmPostureError subclass naming the problem, or the
documented result computed independently (a scale-invariant angle, an exact round
trip). Cases that another developer's module still fails are marked xfail with the
owner, so the suite shows them instead of hiding them.
"""

from __future__ import annotations

import re
import warnings

import numpy as np
import pytest

import armposture
from armposture.exceptions import (
    DataFileError,
    InputError,
    ModelError,
    NonFiniteError,
    SingularConfigurationError,
)
from armposture.mocap import Recording, read_marker_csv, read_trc, write_marker_csv, write_trc

#: Case classes of this module and their counts, for docs/robustness.md.
CASE_CLASSES: dict[str, int] = {}


def _count(name: str, n: int = 1) -> None:
    CASE_CLASSES[name] = CASE_CLASSES.get(name, 0) + n


@pytest.fixture(scope="module")
def arm():
    return armposture.load_exo_ul7("right")


# ---- physical validation of loaded models --------------------------------------------

URDF_MUTATIONS = {
    "negative mass": (r'<mass value="([0-9.]+)"', r'<mass value="-\1"', "negative mass"),
    "zero inertia": (r'ixx="([0-9.e-]+)"', 'ixx="0"', "not positive definite"),
    "negative inertia": (r'iyy="([0-9.e-]+)"', r'iyy="-\1"', "not positive definite"),
    "triangle inequality": (r'izz="([0-9.e-]+)"', 'izz="10"', "triangle inequality"),
    "lower > upper": (
        r'lower="(-?[0-9.e-]+)" upper="(-?[0-9.e-]+)"',
        r'lower="\2" upper="\1"',
        "lower limit",
    ),
    "non-finite origin": (r'<origin xyz="([^"]+)"', '<origin xyz="nan 0 0"', "not finite"),
}
_count("URDF physical validation (mass, inertia, limits, origins)", len(URDF_MUTATIONS))


@pytest.mark.parametrize("case", sorted(URDF_MUTATIONS))
def test_physically_impossible_urdf_is_refused_naming_link_or_joint(tmp_path, case):
    pattern, repl, words = URDF_MUTATIONS[case]
    text = armposture.model.default_urdf_path("right").read_text()
    bad = re.sub(pattern, repl, text, count=3 if case == "negative mass" else 1)
    assert bad != text
    path = tmp_path / "bad.urdf"
    path.write_text(bad)
    with pytest.raises(ModelError, match=words) as info:
        armposture.load_arm(
            path, shoulder_frame="shoulder", elbow_frame="elbow", wrist_frame="wrist"
        )
    assert re.search(r"(link|joint) '", str(info.value))


# ---- readers -------------------------------------------------------------------------

_count("readers: issue cases (BOM, mm as m, TRC fields and time, CSV round trip, inf)", 9)


def test_csv_with_byte_order_mark_reads(tmp_path):
    path = tmp_path / "bom.csv"
    path.write_text(
        "# units: m\ntime,A_x,A_y,A_z\n0,0.1,0.2,0.3\n0.01,0.1,0.2,0.4\n", encoding="utf-8-sig"
    )
    rec = read_marker_csv(path)
    np.testing.assert_array_equal(rec.markers["A"][1], [0.1, 0.2, 0.4])
    assert rec.rate == pytest.approx(100.0)


def test_one_marker_csv_in_mm_declared_as_m_is_refused(tmp_path):
    rows = "".join(f"{i / 100},{300 + i},{420},{-180}\n" for i in range(50))
    path = tmp_path / "wrist.csv"
    path.write_text("# units: m\ntime,W_x,W_y,W_z\n" + rows)
    with pytest.raises(DataFileError, match="'mm'"):
        read_marker_csv(path)
    rec = read_marker_csv(path, units="mm")  # the override the message names
    assert rec.markers["W"][0, 0] == pytest.approx(0.3)


@pytest.mark.parametrize("rate", [3000.0, 7000.0, 100.0 / 3.0])
def test_written_csv_reads_back_exactly_at_any_rate(tmp_path, rate):
    rng = np.random.default_rng(5)
    m = rng.normal(size=(500, 3))
    m[7] = np.nan
    rec = Recording({"A": m, "B": m * 2}, rate)
    write_marker_csv(tmp_path / "r.csv", rec)
    back = read_marker_csv(tmp_path / "r.csv")
    assert back.rate == pytest.approx(rate, rel=1e-12)
    np.testing.assert_array_equal(back.markers["A"], rec.markers["A"])


def _trc(tmp_path, rows: list[str], n_frames: int, rate: float = 100.0):
    head = (
        "PathFileType\t4\t(X/Y/Z)\tx.trc\n"
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
        f"{rate:g}\t{rate:g}\t{n_frames}\t1\tmm\n"
        "Frame#\tTime\tW\t\t\n\t\tX1\tY1\tZ1\n\n"
    )
    path = tmp_path / "x.trc"
    path.write_text(head + "".join(rows))
    return path


def test_trc_extra_fields_are_refused(tmp_path):
    rows = [f"{i + 1}\t{i / 100}\t300\t400\t-200\t999\n" for i in range(5)]
    with pytest.raises(DataFileError, match="coordinate fields"):
        read_trc(_trc(tmp_path, rows, 5))


def test_trc_reversed_time_is_refused(tmp_path):
    rows = [f"{i + 1}\t{(4 - i) / 100}\t300\t400\t-200\n" for i in range(5)]
    with pytest.raises(DataFileError, match="does not increase"):
        read_trc(_trc(tmp_path, rows, 5))


def test_trc_round_trip_is_exact(tmp_path):
    m = np.random.default_rng(2).normal(size=(30, 3)) * 0.3
    rec = Recording({"A": m}, 250.0)
    write_trc(tmp_path / "r.trc", rec, units="mm")
    np.testing.assert_allclose(read_trc(tmp_path / "r.trc").markers["A"], m, rtol=1e-15)


def test_infinite_marker_coordinates_are_refused():
    m = np.zeros((10, 3))
    m[4, 1] = np.inf
    with pytest.raises(NonFiniteError, match="infinite"):
        Recording({"A": m}, 100.0)  # so fill_gaps can never keep an inf as "NaN"


# ---- numbers at the edges ------------------------------------------------------------

_count("numbers at the edges (tiny w, 1e200 points, NaN tolerances, huge fits)", 7)


def test_quaternion_with_tiny_w_raises_instead_of_inf():
    with pytest.raises(SingularConfigurationError, match="180 degrees"):
        armposture.wrist.rotvec_from_quat_wxyz([-1e-320, 1.0, 0.0, 0.0])


def test_swivel_angle_is_scale_invariant_up_to_1e200():
    s, e, w = np.zeros(3), np.array([0.05, 0.1, -0.25]), np.array([0.0, 0.5, 0.0])
    # independent value: the angle of (E - S) about n = (W - S)/|W - S| from the
    # projection of a = (0, 0, -1); here n = y, u = -z, v = n x u = -x
    expected = np.arctan2(-0.05, 0.25)
    for k in (1.0, 1e-3, 1e100, 1e200, 1e300):
        assert armposture.swivel_angle(s * k, e * k, w * k) == pytest.approx(expected)


@pytest.mark.parametrize("atol", [float("nan"), float("inf"), -1e-6, 0.0])
def test_nan_or_non_positive_atol_is_refused(atol):
    with pytest.raises(InputError, match="atol"):
        armposture.wrist.rotvec_from_matrix(np.eye(3) * 2.0, atol=atol)


def test_nan_closure_tolerance_is_refused():
    t = np.linspace(0, 1, 50, endpoint=False)
    p = np.stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t), 0 * t], 1) * 0.1
    with pytest.raises(InputError, match="closure_tolerance"):
        armposture.drawing.plane_of_motion(t, p, closure_tolerance=float("nan"))


def test_fit_donders_of_huge_values_names_the_argument():
    v, h = np.meshgrid(np.linspace(-0.4, 0.4, 5), np.linspace(-0.4, 0.4, 4))
    r = armposture.wrist.fick_rotvec(v.ravel(), h.ravel()) * 1e80
    with pytest.raises(InputError, match="rotvecs"):
        armposture.wrist.fit_donders(r)


# ---- messages that name the real problem ---------------------------------------------

_count("messages naming the real problem (folded arm, max_harmonic=0, None)", 4)


def test_folded_arm_is_not_reported_as_stretched(arm):
    d = abs(arm.upper_arm_length - arm.forearm_length)
    with pytest.raises(SingularConfigurationError, match="folded") as info:
        arm.inverse(np.array([0.0, 0.6 * d, -0.8 * d]), 0.0)
    assert "stretched" not in str(info.value)


def test_max_harmonic_zero_names_the_argument():
    t = np.linspace(0, 1, 64, endpoint=False)
    p = np.stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t), 0 * t], 1) * 0.1
    with pytest.raises(InputError, match="max_harmonic") as info:
        armposture.drawing.plane_of_motion(t, p, max_harmonic=0)
    assert "straight line" not in str(info.value)


@pytest.mark.parametrize("call", ["swivel_angle", "segment_inertias"])
def test_none_is_reported_as_none_not_non_finite(call):
    with pytest.raises(InputError, match="is None") as info:
        if call == "swivel_angle":
            armposture.swivel_angle(None, [0, 0.1, -0.2], [0, 0.5, 0])
        else:
            armposture.model.segment_inertias(None, 1.75)
    assert "non-finite" not in str(info.value)


# ---- generic exceptions of the issue -------------------------------------------------

_count("generic exceptions of the issue (lengths, shapes, None, stream)", 8)


def test_elbow_position_with_a_list_length():
    with pytest.raises(InputError, match="upper_arm_length"):
        armposture.elbow_position([0, 0, 0], [0.15, 0.35, -0.2], 0.3, [0.3], 0.27)


def test_criterion_one_with_a_string_length():
    with pytest.raises(InputError, match="upper_arm_length"):
        armposture.criteria.criterion_one(
            [0, 0, 0],
            [0.15, 0.35, -0.2],
            [0, 0.2, 0.3],
            upper_arm_length="0.3",
            forearm_length=0.27,
        )


def test_brute_force_with_mismatched_shapes(arm):
    with pytest.raises(InputError, match="wrist"):
        armposture.criteria.criterion_one_brute_force(
            arm, np.zeros((3, 3)) + [0.15, 0.35, -0.2], np.zeros((2, 3)), resolution=0.1
        )


def test_load_arm_none():
    with pytest.raises(InputError, match="urdf_path"):
        armposture.load_arm(None, shoulder_frame="a", elbow_frame="b", wrist_frame="c")


@pytest.mark.parametrize(
    ("kwargs", "word"), [({"rate": float("nan")}, "rate"), ({"weight": "abc"}, "weight")]
)
def test_swivel_stream_bad_options(arm, kwargs, word):
    with pytest.raises(InputError, match=word):
        armposture.criteria.SwivelStream(arm, **kwargs)


def test_swivel_stream_none_arm_and_string_time(arm):
    with pytest.raises(InputError, match="arm"):
        armposture.criteria.SwivelStream(None)
    with pytest.raises(InputError, match="time"):
        armposture.criteria.SwivelStream(arm).update("0.1", [0.15, 0.35, -0.2])


def test_complex_input_is_refused_not_truncated():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(InputError, match="complex"):
            armposture.swivel_angle([0, 0, 0], np.array([0.05, 0.1, -0.25]) + 1e-3j, [0, 0.5, 0])


# ---- answers that must equal the closed form -----------------------------------------

_count("brute force where the closed form raises; Criterion II wrapping", 3)


@pytest.mark.parametrize("where", ["target at the wrist", "target on the shoulder-wrist line"])
def test_brute_force_raises_where_the_closed_form_raises(arm, where):
    w = np.array([0.15, 0.35, -0.2])
    target = w if where == "target at the wrist" else 0.5 * (w - arm.shoulder) + arm.shoulder
    with pytest.raises(SingularConfigurationError) as closed:
        armposture.criteria.criterion_one(
            arm.shoulder,
            w,
            target,
            arm.reference,
            upper_arm_length=arm.upper_arm_length,
            forearm_length=arm.forearm_length,
        )
    with pytest.raises(SingularConfigurationError) as brute:
        armposture.criteria.criterion_one_brute_force(arm, w, target, resolution=0.05)
    words = "at the wrist" if where == "target at the wrist" else "on the line"
    assert words in str(closed.value) and words in str(brute.value)
    assert brute.value.argument == "target"
    # a target just off the line is not singular: the brute force answers
    off = target + 1e-3 * np.cross(w - arm.shoulder, [0.0, 0.0, 1.0])
    res = armposture.criteria.criterion_one_brute_force(arm, w, off, resolution=0.05)
    assert np.isfinite(res.swivel)


def test_criterion_two_first_swivel_is_wrapped(arm):
    t = np.linspace(0.0, 0.2, 21)
    wrist = np.array([0.15, 0.35, -0.2]) + np.outer(t, [0.1, 0.0, 0.05])
    res = armposture.criteria.criterion_two(arm, t, wrist, 1e6)
    assert np.all(np.abs(res.swivel) <= np.pi)
    assert np.all(np.isfinite(res.swivel))


# ---- every CLI command given bad options ---------------------------------------------

CLI_CASES = [
    ["urdf", "--mass", "nan", "-o", "{tmp}/a.urdf"],
    ["urdf", "--mass", "-70", "-o", "{tmp}/a.urdf"],
    ["urdf", "--height", "abc", "-o", "{tmp}/a.urdf"],
    ["urdf", "--side", "up", "-o", "{tmp}/a.urdf"],
    ["urdf", "--upper-arm", "0", "-o", "{tmp}/a.urdf"],
    ["swivel", "{tmp}/missing.csv", "-o", "{tmp}/out.csv"],
    ["swivel", "{tmp}/rec.c3d", "-o", "{tmp}/out.csv"],
    ["swivel", "{tmp}/bom.csv", "-o", "{tmp}/out.csv", "--mass", "nan"],
    ["swivel", "{tmp}/bom.csv", "-o", "{tmp}/out.csv", "--weight", "abc"],
    ["swivel", "{tmp}/bom.csv", "-o", "{tmp}/out.csv", "--criterion", "three"],
    ["reaching", "--seed", "-1", "-o", "{tmp}/r"],
    ["reaching", "--seed", "abc", "-o", "{tmp}/r"],
    ["reaching", "--recording", "{tmp}/rec.c3d", "--quick", "-o", "{tmp}/r"],
    ["drawing", "--seed", "-1", "-o", "{tmp}/d"],
    ["drawing", "--side", "up", "-o", "{tmp}/d"],
    ["wrist", "--seed", "-1", "-o", "{tmp}/w"],
    ["view", "--height", "-1", "--export", "{tmp}/v.html"],
    ["view", "--q-deg", "nan", "0", "0", "0", "0", "0", "0", "--export", "{tmp}/v.html"],
    ["view", "--wrist", "5", "5", "5", "--export", "{tmp}/v.html"],
    ["humans", "--subjects", "ADL999", "-o", "{tmp}/h"],
    ["reproduce", "--only", "nonsense", "-o", "{tmp}/rep"],
    ["export_c", "--nonsense"],
]
_count("CLI commands with bad options (every subcommand)", len(CLI_CASES))


@pytest.mark.parametrize("argv", CLI_CASES, ids=[" ".join(a[:3]) for a in CLI_CASES])
def test_cli_bad_option_gives_one_line_error_no_traceback(argv, tmp_path, capsys):
    from armposture.cli import main

    (tmp_path / "rec.c3d").write_bytes(b"\x02\x50" + bytes(range(256)) * 8)
    (tmp_path / "bom.csv").write_text(
        "time,wrist_x,wrist_y,wrist_z\n0,0.15,0.35,-0.2\n", encoding="utf-8-sig"
    )
    args = [a.format(tmp=tmp_path) for a in argv]
    try:
        code = main(args)
    except SystemExit as exc:  # argparse: exit 2 with a usage line
        code = exc.code
    err = capsys.readouterr().err
    assert code not in (0, None), f"{args} succeeded"
    assert "Traceback" not in err
    assert err.strip(), "no message on standard error"


_count("armposture view of a posture outside the joint limits", 4)


def _view(args, tmp_path, capsys):
    from armposture.cli import main

    page = tmp_path / "v.html"
    code = main(["view", *args, "--export", str(page)])
    err = capsys.readouterr().err
    return code, err, page.read_text() if page.exists() else ""


def test_view_warns_and_labels_a_posture_outside_the_joint_limits(tmp_path, capsys):
    lower, upper = armposture.model.joint_limits("right")
    q_deg = np.zeros(7)
    q_deg[3] = np.degrees(upper[3]) + 20.0  # elbow flexion past its limit
    code, err, page = _view(["--q-deg", *map(str, q_deg)], tmp_path, capsys)
    assert code == 0
    line = next(x for x in err.splitlines() if "outside the joint limits" in x)
    assert "joint4" in line and f"{q_deg[3]:.1f} deg" in line
    assert f"[{np.degrees(lower[3]):.1f}, {np.degrees(upper[3]):.1f}] deg" in line
    assert "Measured (outside the joint limits)" in page
    # inside the limits: no warning, no label
    code, err, page = _view(["--q-deg", "0", "0", "0", "30", "0", "0", "0"], tmp_path, capsys)
    assert code == 0 and "limits" not in err and "outside the joint limits" not in page


def test_view_criterion_one_outside_the_limits_is_labelled(tmp_path, capsys):
    # the case: the Criterion I posture of this wrist has joint2 below -60 deg
    code, err, page = _view(["--wrist", "0.116", "0.103", "-0.187"], tmp_path, capsys)
    assert code == 0
    assert re.search(r"'criterion_1' is outside the joint limits: joint2 = -\d+\.\d deg", err)
    assert "Criterion I (outside the joint limits)" in page


def test_view_within_limits_refuses_a_posture_outside_them(tmp_path, capsys):
    code, err, page = _view(["--q-deg", "0", "0", "0", "160", "0", "0", "0", "--within-limits"],
                            tmp_path, capsys)
    assert code not in (0, None) and page == ""
    assert "joint4 = 160.0 deg" in err and "Traceback" not in err


def test_view_animation_outside_the_limits_names_the_frame(tmp_path, capsys):
    csv = tmp_path / "q.csv"
    csv.write_text("q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,q7_deg\n"
                   "0,0,0,10,0,0,0\n0,0,0,150,0,0,0\n0,0,0,160,0,0,0\n")
    code, err, page = _view(["--csv", str(csv)], tmp_path, capsys)
    assert code == 0
    # the frame as the CSV's 1-based data row (the third row below the header)
    assert "joint4 = 160.0 deg" in err and "data row 3; 2 of 3 frames outside" in err
    assert "Measured (outside the joint limits)" in page
