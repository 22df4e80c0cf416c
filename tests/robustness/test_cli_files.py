"""CLI commands given bad file CONTENTS (not options rejected at parse time): a CSV in
millimetres declared as metres, missing columns, NaN rows, empty files, header-only
files, a folder where a file is expected, binary garbage; for ``swivel``,
``reaching --recording``, ``reaching --static``, ``view --csv``, ``wrist --data`` and
``humans`` (the other commands read no file: ``urdf``, ``export-c``, ``drawing`` and
``reproduce`` only write).

Each case: a non-zero exit with one line on standard error that names the file (or
the folder) and the problem, no traceback, no output written; or the documented
result (NaN rows of a recording are gaps: reported and left out of the analysis; a
trial the humans study cannot read is listed in ``unprocessable.csv`` with its
reason).
"""

from __future__ import annotations

import csv
import json
import shutil

import numpy as np
import pytest

#: Case classes of this module and their counts, for docs/robustness.md.
CASE_CLASSES: dict[str, int] = {}

_WRIST_ROWS = "0,0.15,0.35,-0.2\n0.01,0.151,0.35,-0.2\n0.02,0.152,0.35,-0.2\n"
SWIVEL_FILES = {
    "mm as m": ("time,wrist_x,wrist_y,wrist_z\n0,150,350,-200\n0.01,151,350,-200\n",
                "millimetres"),
    "missing column": ("time,wrist_x,wrist_y\n0,0.15,0.35\n", "wrist_z"),
    "NaN row": ("time,wrist_x,wrist_y,wrist_z\n0,0.15,0.35,-0.2\n0.01,nan,0.35,-0.2\n",
                "NaN"),
    "empty": ("", "data row"),
    "header only": ("time,wrist_x,wrist_y,wrist_z\n", "data row"),
    "text in a number": ("time,wrist_x,wrist_y,wrist_z\n0,abc,0.35,-0.2\n", "abc"),
    "binary": (b"\x00\xff\xfe garbage \x80\x81", "in.csv"),
    "folder": (None, "in.csv"),
}
CASE_CLASSES["CLI bad file contents: swivel (criteria one and two)"] = 2 * len(SWIVEL_FILES)


def _run(argv, capsys):
    from armposture.cli import main

    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _refused(code, err, words, file_name):
    assert code not in (0, None), "a bad file was accepted"
    assert "Traceback" not in err
    lines = [x for x in err.strip().splitlines() if x.strip()]
    assert lines, "no message"
    assert file_name in lines[-1], f"the message does not name the file: {lines[-1]}"
    assert words.lower() in lines[-1].lower(), f"{words!r} not in {lines[-1]!r}"


def _write(path, content):
    if content is None:
        path.mkdir()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)


@pytest.mark.parametrize("criterion", ["one", "two"])
@pytest.mark.parametrize("case", sorted(SWIVEL_FILES))
def test_swivel_bad_file(case, criterion, tmp_path, capsys):
    content, words = SWIVEL_FILES[case]
    src = tmp_path / "in.csv"
    _write(src, content)
    out = tmp_path / "out.csv"
    code, _, err = _run(["swivel", "--criterion", criterion, src, "-o", out], capsys)
    name = "in.csv" if case != "mm as m" else "row 1"  # the row of the first far wrist
    if case == "mm as m" and criterion == "two":
        name = "wrist"
    _refused(code, err, words, name)
    assert not out.exists()


def test_swivel_good_file_is_accepted(tmp_path, capsys):
    # the control: the same command with a good file succeeds, so the cases above can fail
    src = tmp_path / "in.csv"
    src.write_text("time,wrist_x,wrist_y,wrist_z\n" + _WRIST_ROWS)
    code, _, err = _run(["swivel", src, "-o", tmp_path / "out.csv"], capsys)
    assert code == 0, err
    assert (tmp_path / "out.csv").read_text().count("\n") == 4


# ---- reaching --recording: a real recording (pyomeca box lifting) turned bad -----------

REACHING_CASES = ("mm as m", "missing marker", "all NaN", "header only", "empty", "folder",
                  "binary")
CASE_CLASSES["CLI bad file contents: reaching --recording (real recording made bad)"] = (
    len(REACHING_CASES) + 1
)


@pytest.fixture(scope="module")
def box_csv(shared_data, tmp_path_factory):
    from armposture.mocap import read_c3d, write_marker_csv

    rec = read_c3d(shared_data / "pyomeca" / "markers_analogs.c3d")
    path = tmp_path_factory.mktemp("box") / "box.csv"
    write_marker_csv(path, rec, units="mm")
    return path


def _rows(path):
    lines = path.read_text().splitlines()
    return lines[0], list(csv.reader(lines[1:]))


def _make_bad(box_csv, case, dest):
    units, rows = _rows(box_csv)
    header, data = rows[0], rows[1:]
    if case == "mm as m":
        units = "# units: m"
    elif case == "missing marker":
        keep = [i for i, h in enumerate(header) if not h.startswith("EPICl_")]
        header, data = [header[i] for i in keep], [[r[i] for i in keep] for r in data]
    elif case == "all NaN":
        data = [[r[0]] + ["nan"] * (len(r) - 1) for r in data]
    elif case == "header only":
        data = []
    elif case == "NaN rows":
        data = [[r[0]] + ["nan"] * (len(r) - 1) if 100 <= k < 150 else r
                for k, r in enumerate(data)]
    if case == "empty":
        dest.write_bytes(b"")
    elif case == "folder":
        dest.mkdir()
    elif case == "binary":
        dest.write_bytes(bytes(range(256)) * 4)
    else:
        dest.write_text("\n".join([units, ",".join(header)] + [",".join(r) for r in data])
                        + "\n")
    return dest


REACHING_WORDS = {
    "mm as m": "'mm'",
    "missing marker": "EPICl",
    "all NaN": "frame",
    "header only": "no data rows",
    "empty": "empty",
    "folder": "folder",
    "binary": "box_binary.csv",
}


@pytest.mark.parametrize("case", REACHING_CASES)
def test_reaching_recording_bad_file(case, box_csv, tmp_path, capsys):
    src = _make_bad(box_csv, case, tmp_path / f"box_{case.replace(' ', '_')}.csv")
    out = tmp_path / "r"
    code, _, err = _run(["reaching", "--recording", src, "--markers", "pyomeca_box_lifting",
                         "--quick", "--no-criterion-two", "-o", out], capsys)
    name = src.name if case != "all NaN" else "upper_arm"
    if case == "all NaN":  # the segment that cannot be measured, and why
        _refused(code, err, "0 frame(s)", name)
    else:
        _refused(code, err, REACHING_WORDS[case], name)
    assert not out.exists()


def test_reaching_recording_nan_rows_are_gaps_left_out(box_csv, tmp_path, capsys):
    src = _make_bad(box_csv, "NaN rows", tmp_path / "box_nan.csv")
    out = tmp_path / "r"
    code, _, err = _run(["reaching", "--recording", src, "--markers", "pyomeca_box_lifting",
                         "--quick", "--no-criterion-two", "-o", out], capsys)
    assert code == 0, err
    summary = json.loads((out / "box_nan" / "summary.json").read_text())
    # the 50 NaN rows (100-149) lie inside the analysed frames: reported, not analysed
    assert summary["frames"] >= 150
    assert summary["frames_with_swivel"] <= summary["frames"] - 50
    gap = {g["marker"]: g for g in summary["gaps"]}["ACRO_tip"]
    assert gap["missing"] >= 50 and gap["still_missing"] + gap["filled"] == gap["missing"]
    frames = np.genfromtxt(out / "box_nan" / "frames.csv", delimiter=",", names=True)
    phi = frames["measured_swivel_deg"]
    # exactly the NaN rows have no swivel (NaN, documented), the others are finite
    nan_rows = (frames["time_s"] >= 1.0 - 1e-9) & (frames["time_s"] < 1.5 - 1e-9)
    assert nan_rows.sum() == 50
    assert np.all(np.isnan(phi[nan_rows]))
    assert np.isfinite(phi[~nan_rows]).sum() == summary["frames_with_swivel"]


# ---- view --csv -----------------------------------------------------------------------------

VIEW_FILES = {
    "missing columns": ("q1,q2,q3\n0,0,0\n", "expected columns"),
    "NaN row": ("q1,q2,q3,q4,q5,q6,q7\n0,0,0,0.5,0,0,0\n0,nan,0,0.5,0,0,0\n", "data row 2"),
    "text": ("q1,q2,q3,q4,q5,q6,q7\n0,abc,0,0.5,0,0,0\n", "not a number"),
    "empty": ("", "no data rows"),
    "header only": ("q1,q2,q3,q4,q5,q6,q7\n", "no data rows"),
    "folder": (None, "q.csv"),
}
CASE_CLASSES["CLI bad file contents: view --csv"] = len(VIEW_FILES) + 1


@pytest.mark.parametrize("case", sorted(VIEW_FILES))
def test_view_bad_csv(case, tmp_path, capsys):
    content, words = VIEW_FILES[case]
    src = tmp_path / "q.csv"
    _write(src, content)
    page = tmp_path / "v.html"
    code, _, err = _run(["view", "--csv", src, "--export", page], capsys)
    _refused(code, err, words, "q.csv")
    assert not page.exists()


def test_view_degrees_in_radian_columns_warn(tmp_path, capsys):
    src = tmp_path / "q.csv"
    src.write_text("q1,q2,q3,q4,q5,q6,q7\n0,0,0,90,0,0,0\n")
    code, _, err = _run(["view", "--csv", src, "--export", tmp_path / "v.html"], capsys)
    assert code == 0
    assert "joint4 = 5156.6 deg" in err and "q1_deg" in err


# ---- reaching --static (the wheelchair trunk calibration) ------------------------------------

STATIC_FILES = {
    "empty": (b"", "empty", "static.c3d"),
    "binary": (bytes(range(256)) * 8, "malformed", "static.c3d"),
    "missing": ("missing", "not found", "static.c3d"),
    "folder": (None, "folder", "static.c3d"),
    "header only": ("# units: mm\ntime,A_x,A_y,A_z\n", "no data rows", "static.csv"),
    "no unit line": ("time,A_x,A_y,A_z\n0,1,2,3\n", "units", "static.csv"),
    "other marker set": ("tennis", "ScapulaL1", "kinematics_tennis_serve.c3d"),
}
CASE_CLASSES["CLI bad file contents: reaching --static (wheelchair calibration)"] = len(
    STATIC_FILES)


@pytest.mark.parametrize("case", sorted(STATIC_FILES))
def test_reaching_static_bad_file(case, shared_data, tmp_path, capsys):
    recording = shared_data / "kineticstoolkit" / "kinematics_racing_propulsion.c3d"
    if not recording.is_file():
        pytest.skip("kineticstoolkit wheelchair recording not in ../shared/data")
    content, words, name = STATIC_FILES[case]
    static = tmp_path / name
    if content == "tennis":
        static = shared_data / "kineticstoolkit" / name
    elif content != "missing":
        _write(static, content)
    out = tmp_path / "r"
    code, _, err = _run(["reaching", "--recording", recording, "--markers",
                         "kineticstoolkit_wheelchair", "--static", static, "--quick",
                         "--no-criterion-two", "-o", out], capsys)
    _refused(code, err, words, name)
    assert not out.exists()


# ---- wrist --data ---------------------------------------------------------------------------

CASE_CLASSES["CLI bad file contents: wrist --data (a file, a missing folder)"] = 2
CASE_CLASSES["CLI documented result: wrist --data, a folder without the recordings"] = 1


@pytest.mark.parametrize("case", ["a file", "missing"])
def test_wrist_bad_data_folder(case, tmp_path, capsys):
    data = tmp_path / "recordings"
    if case == "a file":
        data.write_text("x")
    out = tmp_path / "w"
    code, _, err = _run(["wrist", "--quick", "--no-figures", "--data", data, "-o", out], capsys)
    _refused(code, err, "no such folder", "recordings")
    assert not out.exists()


def test_wrist_data_folder_without_recordings(tmp_path, capsys):
    """The study runs without real data and says why; no empty real-data table."""
    data = tmp_path / "recordings"
    (data / "rotations").mkdir(parents=True)
    (data / "notes.txt").write_text("x")
    out = tmp_path / "w"
    code, stdout, err = _run(["wrist", "--quick", "--no-figures", "--data", data, "-o", out],
                             capsys)
    assert code == 0, err
    line = next(x for x in stdout.splitlines() if x.startswith("real recordings:"))
    assert "not found in" in line and "recordings" in line and "drill.csv" in line
    assert not (out / "wrist_real_data.csv").exists()
    assert json.loads((out / "wrist_results.json").read_text())["real_data"] is None


# ---- humans DATA_DIR ------------------------------------------------------------------------

CASE_CLASSES["CLI bad file contents: humans DATA_DIR (folder, files, trials)"] = 4


def test_humans_missing_folder_and_file_as_folder(tmp_path, capsys):
    code, _, err = _run(["humans", tmp_path / "nowhere", "-o", tmp_path / "h"], capsys)
    _refused(code, err, "not found", "nowhere")
    (tmp_path / "f.csv").write_text("x")
    code, _, err = _run(["humans", tmp_path / "f.csv", "-o", tmp_path / "h"], capsys)
    _refused(code, err, "is a file", "f.csv")
    (tmp_path / "empty").mkdir()
    code, _, err = _run(["humans", tmp_path / "empty", "-o", tmp_path / "h"], capsys)
    _refused(code, err, "subjects.csv", "empty")
    assert not (tmp_path / "h").exists()


def test_humans_unreadable_trials_are_listed_with_their_reason(shared_data, tmp_path, capsys):
    real = shared_data / "ue_adl"
    if not (real / "ADL001" / "ADL001_static.csv").is_file():
        pytest.skip("UE-ADL ADL001 not in ../shared/data")
    data = tmp_path / "ue"
    (data / "ADL001").mkdir(parents=True)
    shutil.copy(real / "subjects.csv", data / "subjects.csv")
    shutil.copy(real / "ADL001" / "ADL001_static.csv", data / "ADL001")
    (data / "ADL001" / "ADL001FR1.csv").write_bytes(b"")
    (data / "ADL001" / "ADL001DR1.csv").write_bytes(b"garbage\x00\x01\n")
    first = (real / "ADL001" / "ADL001AL1.csv").read_bytes()[:3000]  # cut mid-row
    (data / "ADL001" / "ADL001AL1.csv").write_bytes(first)
    out = tmp_path / "h"
    code, _, err = _run(["humans", data, "-o", out, "--no-criterion-two", "--no-progress"],
                        capsys)
    assert code == 0, err
    with open(out / "unprocessable.csv", newline="") as fh:
        reasons = {r["item"]: r["reason"] for r in csv.DictReader(fh)}
    assert set(reasons) == {"ADL001FR1", "ADL001DR1", "ADL001AL1"}
    assert "empty" in reasons["ADL001FR1"]
    assert "Trajectories" in reasons["ADL001DR1"]
    assert "truncated" in reasons["ADL001AL1"]
    assert all(r.startswith("DataFileError") for r in reasons.values())
