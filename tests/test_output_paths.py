"""Output paths (issue 14): links followed, special files refused, file-system errors clear.

Every write of the library goes through :mod:`armposture.io_utils`; the command line
turns its :class:`~armposture.exceptions.OutputError` into one line and exit code 2.
"""

from __future__ import annotations

import errno
import os
import stat
import subprocess
import sys

import pytest

from armposture.cli import main
from armposture.exceptions import ArmPostureError, OutputError
from armposture.io_utils import (
    RECORD_FILE,
    atomic_folder,
    atomic_write_csv,
    atomic_write_json,
    atomic_write_text,
    csv_text,
    jsonable,
    read_record,
    remove_stale,
    verify_folder,
)


def test_a_symlink_is_written_through_and_stays_a_link(tmp_path):
    target = tmp_path / "data" / "table.csv"
    target.parent.mkdir()
    target.write_text("old\n")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    atomic_write_text(link, "new\n")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new\n"
    assert sorted(p.name for p in target.parent.iterdir()) == ["table.csv"]  # no temporary


def test_a_dangling_symlink_creates_its_target(tmp_path):
    link = tmp_path / "link.txt"
    link.symlink_to(tmp_path / "made.txt")
    atomic_write_text(link, "x")
    assert link.is_symlink() and (tmp_path / "made.txt").read_text() == "x"


def _device(tmp_path):
    path = tmp_path / "full"
    try:  # a character device like /dev/full, made here, never the system's own
        os.mknod(path, stat.S_IFCHR | 0o600, os.makedev(1, 7))
    except (PermissionError, OSError):
        pytest.skip("cannot create a device node here (not root)")
    return path


@pytest.mark.parametrize("kind", ["fifo", "device", "folder"])
def test_a_special_file_is_refused_by_name_and_left_alone(tmp_path, kind):
    path = tmp_path / "out"
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "device":
        path = _device(tmp_path)
    else:
        path.mkdir()
    mode = path.lstat().st_mode
    with pytest.raises(OutputError, match="not a regular file") as info:
        atomic_write_text(path, "x")
    assert info.value.path == str(path) and str(path) in str(info.value)
    assert path.lstat().st_mode == mode
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]


@pytest.mark.parametrize("kind", ["fifo", "device", "file"])
def test_an_output_folder_onto_a_special_file_is_refused(tmp_path, kind):
    path = tmp_path / "out"
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "device":
        path = _device(tmp_path)
    else:
        path.write_text("mine")
    mode = path.lstat().st_mode
    with pytest.raises(OutputError, match="not a folder"), atomic_folder(path) as build:
        (build / "x.txt").write_text("x")
    assert path.lstat().st_mode == mode
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]


def test_a_foreign_non_empty_folder_is_never_replaced(tmp_path):
    out = tmp_path / "thesis"
    out.mkdir()
    (out / "chapter1.tex").write_text("precious")
    with pytest.raises(OutputError, match="not armposture output"), atomic_folder(out):
        pass
    assert (out / "chapter1.tex").read_text() == "precious"


def test_a_folder_is_swapped_in_whole_with_its_record(tmp_path):
    out = tmp_path / "out"
    with atomic_folder(out, record={"command": "first", "seed": 1}) as build:
        (build / "a.csv").write_text("1\n")
        (build / "sub").mkdir()
        (build / "sub" / "b.png").write_bytes(b"png")
    assert verify_folder(out)["seed"] == 1
    with pytest.raises(RuntimeError), atomic_folder(out, record={"seed": 2}) as build:
        (build / "a.csv").write_text("2\n")
        raise RuntimeError("the study failed")
    assert (out / "a.csv").read_text() == "1\n" and read_record(out)["seed"] == 1
    with atomic_folder(out, record={"seed": 2}) as build:
        (build / "c.csv").write_text("3\n")
    assert sorted(p.name for p in out.iterdir()) == [RECORD_FILE, "c.csv"]
    assert set(read_record(out)["files"]) == {"c.csv"}  # the previous files are gone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # nothing left aside
    (out / "c.csv").write_text("edited")
    with pytest.raises(OutputError, match="changed"):
        verify_folder(out)


def test_the_record_hash_is_the_sha256_of_the_file(tmp_path):
    import hashlib

    out = tmp_path / "out"
    with atomic_folder(out) as build:
        (build / "c.csv").write_bytes(b"3\n")
    entry = read_record(out)["files"]["c.csv"]
    assert entry == {"bytes": 2, "sha256": hashlib.sha256(b"3\n").hexdigest()}


def test_leftovers_of_dead_writers_go_those_of_live_ones_stay(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    pid = int(dead.stdout)  # a process that has exited
    stale = [tmp_path / f".t.csv.{pid}-00ff.tmp", tmp_path / f".out.building-{pid}-00ff",
             tmp_path / ".out.building-ab12cd"]  # the name of builds before pids
    stale[0].write_text("half")
    stale[1].mkdir()
    stale[2].mkdir()
    live = tmp_path / f".t.csv.{os.getpid()}-00ff.tmp"
    live.write_text("being written")
    other = tmp_path / f".other.csv.{pid}-00ff.tmp"
    other.write_text("not ours to clean now")
    atomic_write_text(tmp_path / "t.csv", "x")
    with atomic_folder(tmp_path / "out"):
        pass
    assert not any(p.exists() for p in stale)
    assert live.exists() and other.exists()
    assert remove_stale(tmp_path) == [other]


def test_a_full_file_system_is_a_clear_error_and_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "t.csv"
    atomic_write_text(path, "old")

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputError, match="full") as info:
        atomic_write_text(path, "new")
    assert isinstance(info.value, ArmPostureError) and isinstance(info.value, OSError)
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv"]


def test_a_file_in_the_way_of_the_folder_is_a_clear_error(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="file, not a folder") as info:
        atomic_write_text(tmp_path / "file" / "t.csv", "x")
    assert "t.csv" in str(info.value)


def test_json_and_csv_helpers(tmp_path):
    import numpy as np

    assert jsonable({"a": np.float64("nan"), 2: np.arange(2), "p": tmp_path / "x"}) == {
        "a": None, "2": [0, 1], "p": (tmp_path / "x").as_posix()}
    atomic_write_json(tmp_path / "m.json", {"x": float("inf")})
    assert (tmp_path / "m.json").read_text() == '{\n  "x": null\n}\n'
    assert csv_text([{"a": 1.23456789, "b": "x,y"}], float_format=".3g") == 'a,b\r\n1.23,"x,y"\r\n'
    assert csv_text([[np.float32(0.5), True, 3]], ["f", "b", "i"], float_format=".2f",
                    lineterminator="\n") == "f,b,i\n0.50,True,3\n"
    atomic_write_csv(tmp_path / "t.csv", [[1.0]], ["x"])
    assert (tmp_path / "t.csv").read_text() == "x\n1.0\n"


@pytest.mark.parametrize("where", ["folder", "proc", "file-in-the-way", "device", "fifo"])
def test_cli_output_errors_are_one_line_with_exit_code_2(tmp_path, capsys, where):
    if where == "folder":
        out = tmp_path
    elif where == "proc":
        out = "/proc/armposture-cannot-write-here/x.urdf"
    elif where == "file-in-the-way":
        (tmp_path / "f").write_text("x")
        out = tmp_path / "f" / "x.urdf"
    elif where == "device":
        out = _device(tmp_path)
    else:
        out = tmp_path / "pipe"
        os.mkfifo(out)
    code = main(["urdf", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("armposture urdf: error:") and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and str(out) in err


@pytest.mark.parametrize("where", ["proc", "file", "fifo", "foreign"])
def test_cli_output_folder_errors_are_one_line_with_exit_code_2(tmp_path, capsys, where):
    out = {"proc": "/proc/armposture-cannot-write-here", "file": tmp_path / "file",
           "fifo": tmp_path / "fifo", "foreign": tmp_path / "foreign"}[where]
    if where == "file":
        out.write_text("x")
    elif where == "fifo":
        os.mkfifo(out)
    elif where == "foreign":
        out.mkdir()
        (out / "notes.txt").write_text("mine")
    code = main(["drawing", "--quick", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("armposture drawing: error:") and "Traceback" not in err
    assert str(out) in err


def test_cli_negative_seed_is_refused_by_the_parser(capsys):
    with pytest.raises(SystemExit) as info:
        main(["reaching", "--quick", "--seed", "-1", "-o", "x"])
    assert info.value.code == 2
    assert "seed >= 0" in capsys.readouterr().err


def test_a_symlinked_output_folder_is_replaced_behind_the_link(tmp_path):
    real = tmp_path / "real"
    with atomic_folder(real, record={"seed": 1}) as build:
        (build / "a.txt").write_text("1")
    link = tmp_path / "link"
    link.symlink_to(real)
    with atomic_folder(link, record={"seed": 2}) as build:
        (build / "a.txt").write_text("2")
    assert link.is_symlink() and (real / "a.txt").read_text() == "2"
    assert read_record(real)["seed"] == 2


def test_without_an_atomic_exchange_two_renames_and_a_later_run_restores(tmp_path, monkeypatch):
    from armposture import io_utils

    monkeypatch.setattr(io_utils, "_exchange", lambda a, b: False)  # not Linux
    out = tmp_path / "out"
    for seed in (1, 2):
        with atomic_folder(out, record={"seed": seed}) as build:
            (build / "a.txt").write_text(str(seed))
    assert verify_folder(out)["seed"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    # a run killed between its two renames: the previous folder aside, none in place
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    aside = tmp_path / f".out.old-{int(dead.stdout)}-00ff"
    os.replace(out, aside)
    with pytest.raises(RuntimeError), atomic_folder(out, record={"seed": 3}):
        raise RuntimeError("this run fails")
    assert verify_folder(out)["seed"] == 2  # put back by the next run
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


@pytest.mark.parametrize(("code", "words"), [(errno.EROFS, "read-only"),
                                             (errno.EACCES, "no permission")])
def test_a_read_only_or_forbidden_place_is_a_clear_error(tmp_path, monkeypatch, capsys, code,
                                                         words):
    real_open = os.open

    def refused(path, flags, *args, **kwargs):
        if str(path).startswith(str(tmp_path)) and flags & os.O_CREAT:
            raise OSError(code, os.strerror(code), str(path))
        return real_open(path, flags, *args, **kwargs)

    monkeypatch.setattr(os, "open", refused)  # as root a chmod would not stop the write
    out = tmp_path / "x.urdf"
    assert main(["urdf", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert words in err and str(out) in err and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("name", ["", "  "])
def test_an_empty_path_is_refused_not_taken_as_the_working_directory(tmp_path, monkeypatch,
                                                                       name):
    # Path("") is "."; export_c("") used to write armposture_swivel.c/.h into the working
    # directory, and "  " made a folder named by two spaces.
    from armposture.criteria import export_c
    from armposture.exceptions import InputError

    monkeypatch.chdir(tmp_path)
    with pytest.raises(InputError, match="directory is an empty name"):
        export_c(name)
    assert list(tmp_path.iterdir()) == []
