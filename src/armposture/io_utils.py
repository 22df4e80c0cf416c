"""Atomic output: a file or a folder is either absent, the old one, or completely written.

The one place where armposture writes files:

* :func:`atomic_write` (and :func:`atomic_write_text`, :func:`atomic_write_bytes`,
  :func:`atomic_write_json`, :func:`atomic_write_csv`, :func:`atomic_write_figure`)
  writes a temporary file next to the target and renames it into place. A symlink
  is followed deliberately: the file it points to is replaced atomically and the
  link stays. A target that is not a regular file (a FIFO, a device, a folder, a
  socket) is refused with :class:`~armposture.exceptions.OutputError` naming it.
* :func:`atomic_folder` builds a whole output folder aside (a hidden sibling
  ``.<name>.building-<pid>-<random>``), writes a record of the run into it
  (:data:`RECORD_FILE`: command, seed, every file with its size and SHA-256) and
  swaps it into place in one step (``renameat2(RENAME_EXCHANGE)`` on Linux), so a
  reader never sees files of two runs mixed.
* Temporary files and build folders carry the writer's process id; the next write
  into the same place removes those whose process is gone (a run killed by
  SIGKILL leaves them behind), never those of a run still going.
* Every ``OSError`` of the file system (missing or read-only folder, full file
  system, no permission, ``/proc``) becomes an ``OutputError`` with the path and
  what to do.

This module imports nothing heavy (matplotlib is used only through a figure
object handed in).
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import errno
import hashlib
import io
import json
import math
import os
import re
import secrets
import shutil
import stat
from collections.abc import Iterable, Iterator, Mapping, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import IO, Any

from .exceptions import OutputError

__all__ = [
    "RECORD_FILE",
    "OUTPUT_MARKERS",
    "atomic_write",
    "atomic_write_text",
    "atomic_write_bytes",
    "atomic_write_json",
    "atomic_write_csv",
    "atomic_write_figure",
    "atomic_folder",
    "csv_text",
    "jsonable",
    "output_file",
    "read_record",
    "remove_stale",
    "verify_folder",
]

#: File written into every folder built by :func:`atomic_folder`: what made it.
RECORD_FILE = ".armposture-output.json"

#: Files whose presence marks a folder as armposture output (so that a later run
#: may replace it; other non-empty folders are never replaced).
OUTPUT_MARKERS: tuple[str, ...] = (RECORD_FILE, ".armposture-report")

_TMP = re.compile(r"^\.(?P<name>.+)\.(?P<pid>\d+)-[0-9a-f]+\.tmp$")
_BUILD = re.compile(r"^\.(?P<name>.+)\.(?:building|old)-(?P<pid>\d+)-[0-9a-f]+$")
_OLD_BUILD = re.compile(r"^\.(?P<name>.+)\.(?:building|old)-[A-Za-z0-9_]+$")  # before pids


# ----------------------------------------------------------------------- errors


def _hint(exc: OSError) -> str:
    code = exc.errno
    if code == errno.ENOSPC or code == errno.EDQUOT:
        return "the file system is full; free space or choose another place"
    if code in (errno.EROFS,):
        return "the file system is read-only; choose a writable place"
    if code in (errno.EACCES, errno.EPERM):
        return "no permission to write there; choose a folder you can write to"
    if code == errno.ENOENT:
        return "a folder on the way does not exist and cannot be created there"
    if code == errno.ENOTDIR:
        return "a part of the path is a file, not a folder"
    if code == errno.EISDIR:
        return "it is a folder; give a file name"
    return "choose another output path"


def _error(what: str, path: str | os.PathLike[str], exc: OSError) -> OutputError:
    reason = exc.strerror or type(exc).__name__
    return OutputError(f"cannot write {what} {path}: {reason} ({_hint(exc)})", path=str(path))


# ----------------------------------------------------------------------- stale files


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    return True


def remove_stale(folder: str | os.PathLike[str], name: str | None = None) -> list[Path]:
    """Remove temporary files and build folders of writers that no longer run.

    Args:
        folder: the folder to clean (its direct entries only).
        name: only the leftovers of this output name (None: every name).

    Returns:
        The paths removed.
    """
    folder = Path(folder)
    removed: list[Path] = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        m = _TMP.match(entry.name) or _BUILD.match(entry.name)
        if m is None:
            m = _OLD_BUILD.match(entry.name)
            pid = None
        else:
            pid = int(m.group("pid"))
        if m is None or (name is not None and m.group("name") != name):
            continue
        if pid is not None and _alive(pid):
            continue
        path = Path(entry.path)
        with contextlib.suppress(OSError):
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(path)
            else:
                path.unlink()
            removed.append(path)
    return removed


def _token() -> str:
    return f"{os.getpid()}-{secrets.token_hex(4)}"


# ----------------------------------------------------------------------- files


def output_file(path: str | os.PathLike[str]) -> Path:
    """The regular file that a write to ``path`` replaces (a symlink followed).

    Args:
        path: the output file named by the caller.

    Returns:
        The absolute path of the file to replace (the target of a symlink, even a
        dangling one).

    Raises:
        OutputError: the target exists and is not a regular file (folder, FIFO,
            device, socket), or ``path`` is empty.
    """
    if not isinstance(path, str | os.PathLike):
        raise OutputError(f"output path must be a str or pathlib.Path, got "
                          f"{type(path).__name__}; give a file name", argument="path")
    if str(path) == "":
        raise OutputError("output path is empty; give a file name", path="")
    target = Path(path).absolute()
    with contextlib.suppress(OSError):
        if target.is_symlink():
            target = target.resolve()  # deliberate: write through the link
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return target
    except OSError as exc:
        raise _error("the file", path, exc) from None
    if stat.S_ISREG(mode):
        return target
    kind = ("a folder" if stat.S_ISDIR(mode) else "a FIFO (named pipe)" if stat.S_ISFIFO(mode)
            else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode)
            else "a socket" if stat.S_ISSOCK(mode) else "not a regular file")
    raise OutputError(f"output {path} is {kind}, not a regular file: give the path of a "
                      "file to write (it is never replaced)", path=str(path))


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike[str], mode: str = "w", **kwargs: Any) -> Iterator[IO]:
    """Open a temporary file next to ``path`` and move it into place on success.

    If the block raises, the temporary file is removed and ``path`` is untouched.
    A symlink is followed (its target is replaced, the link stays); leftovers of
    killed writers next to the target are removed first.

    Args:
        path: final file name (its folder is created).
        mode: ``"w"`` (text) or ``"wb"`` (binary).
        **kwargs: passed to :func:`open` (for example ``newline=""`` for CSV).

    Yields:
        The open temporary file.

    Raises:
        OutputError: the target is not a regular file, or the file system refused.
    """
    target = output_file(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _error("the folder of", path, exc) from None
    remove_stale(target.parent, target.name)
    tmp = target.parent / f".{target.name}.{_token()}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # umask applies
    except OSError as exc:
        raise _error("the file", path, exc) from None
    try:
        try:
            with os.fdopen(fd, mode, **kwargs) as handle:
                yield handle
                handle.flush()
                os.fsync(handle.fileno())
            os.replace(tmp, target)
        except OSError as exc:
            if isinstance(exc, OutputError):
                raise
            raise _error("the file", path, exc) from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def atomic_write_text(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_write(path, "w", encoding=encoding) as handle:
        handle.write(text)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_write(path, "wb") as handle:
        handle.write(data)


def jsonable(value: Any) -> Any:
    """Numbers and containers as JSON values; NaN and infinity become None.

    NumPy arrays and scalars become lists and Python numbers, paths POSIX strings,
    anything else its ``str``.
    """
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if hasattr(value, "tolist") and hasattr(value, "dtype"):  # numpy array or scalar
        return jsonable(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Path):
        return value.as_posix()
    if value is None or isinstance(value, bool | int | float | str):
        return value
    return str(value)


def atomic_write_json(path: str | os.PathLike[str], value: Any, *, indent: int = 2,
                      sort_keys: bool = False) -> Path:
    """Write ``value`` as JSON (through :func:`jsonable`: NaN as null) atomically.

    Returns:
        ``path`` as a :class:`~pathlib.Path`.
    """
    text = json.dumps(jsonable(value), indent=indent, sort_keys=sort_keys, allow_nan=False)
    atomic_write_text(path, text + "\n")
    return Path(path)


def csv_text(rows: Iterable[Sequence[Any] | Mapping[str, Any]],
             header: Sequence[str] | None = None, *, float_format: str | None = None,
             lineterminator: str = "\r\n") -> str:
    r"""A CSV table as text (:mod:`csv` quoting).

    Args:
        rows: sequences, or mappings (then ``header`` defaults to the first row's keys
            and missing keys are written empty).
        header: the column names (None: none, or the first mapping's keys).
        float_format: format of floats, for example ``".6g"`` (None: ``str``).
        lineterminator: line end (``"\r\n"``, as :mod:`csv` writes by default).

    Returns:
        The table.
    """
    import csv

    rows = list(rows)
    if header is None and rows and isinstance(rows[0], Mapping):
        header = list(rows[0])

    def cell(v: Any) -> Any:
        if float_format is not None and isinstance(v, float) and not isinstance(v, bool):
            return format(v, float_format)
        if float_format is not None and type(v).__module__ == "numpy" and hasattr(v, "dtype") \
                and v.dtype.kind == "f":
            return format(float(v), float_format)
        return v

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator=lineterminator)
    if header is not None:
        w.writerow(header)
    for r in rows:
        values = [r.get(k, "") for k in header or ()] if isinstance(r, Mapping) else r
        w.writerow([cell(v) for v in values])
    return buf.getvalue()


def atomic_write_csv(path: str | os.PathLike[str], rows: Iterable[Sequence[Any] | Mapping],
                     header: Sequence[str] | None = None, *,
                     float_format: str | None = None, lineterminator: str = "\r\n") -> Path:
    """Write a CSV table (see :func:`csv_text`) atomically; returns ``path``."""
    atomic_write_text(path, csv_text(rows, header, float_format=float_format,
                                     lineterminator=lineterminator))
    return Path(path)


def atomic_write_figure(path: str | os.PathLike[str], figure: Any, *, format: str = "png",
                        **savefig_kwargs: Any) -> Path:
    """Render a matplotlib figure in memory, then write it to ``path`` atomically.

    The figure is neither shown nor closed; matplotlib is not imported here.

    Args:
        path: final file name.
        figure: a ``matplotlib.figure.Figure``.
        format: image format given to ``Figure.savefig`` (``"png"``).
        **savefig_kwargs: passed to ``Figure.savefig`` (``dpi``, ``bbox_inches``, ...).

    Returns:
        ``path`` as a :class:`~pathlib.Path`.
    """
    buf = io.BytesIO()
    figure.savefig(buf, format=format, **savefig_kwargs)
    atomic_write_bytes(path, buf.getvalue())
    return Path(path)


# ----------------------------------------------------------------------- folders


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _manifest(folder: Path) -> dict[str, dict[str, Any]]:
    out = {}
    for p in sorted(folder.rglob("*")):
        if p.is_file() and p.name != RECORD_FILE:
            out[p.relative_to(folder).as_posix()] = {"bytes": p.stat().st_size,
                                                     "sha256": _sha256(p)}
    return out


def read_record(folder: str | os.PathLike[str]) -> dict[str, Any] | None:
    """The record written by :func:`atomic_folder` into ``folder`` (None: none there)."""
    try:
        return json.loads((Path(folder) / RECORD_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def verify_folder(folder: str | os.PathLike[str]) -> dict[str, Any]:
    """Check that ``folder`` holds exactly the files its record lists, unchanged.

    Returns:
        The record.

    Raises:
        OutputError: no record, or a file missing, extra or different.
    """
    folder = Path(folder)
    record = read_record(folder)
    if record is None or "files" not in record:
        raise OutputError(f"{folder} has no readable {RECORD_FILE}", path=str(folder))
    found = _manifest(folder)
    if found != record["files"]:
        missing = sorted(set(record["files"]) - set(found))
        extra = sorted(set(found) - set(record["files"]))
        changed = sorted(k for k in set(found) & set(record["files"])
                         if found[k] != record["files"][k])
        raise OutputError(f"{folder} does not match its record: missing {missing}, extra "
                          f"{extra}, changed {changed}", path=str(folder))
    return record


_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux ``renameat2``); False when not supported."""
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError, TypeError):
        return False
    at_fdcwd = -100
    res = renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE)
    if res == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _restore_aside(out: Path) -> None:
    """Put back a previous folder moved aside by a two-rename swap that was killed."""
    for entry in sorted(out.parent.glob(f".{out.name}.old-*")):
        m = _BUILD.match(entry.name)
        if m and not _alive(int(m.group("pid"))) and _is_ours(entry):
            with contextlib.suppress(OSError):
                os.replace(entry, out)
                return


def _is_ours(folder: Path) -> bool:
    return any((folder / m).exists() for m in OUTPUT_MARKERS)


@contextlib.contextmanager
def atomic_folder(path: str | os.PathLike[str], *, record: Mapping[str, Any] | None = None,
                  what: str = "output folder") -> Iterator[Path]:
    """Build an output folder aside and swap it into place when the block succeeds.

    The block writes into the yielded build folder (a hidden sibling of ``path``).
    On success the record (:data:`RECORD_FILE`: ``record`` plus the time, and every
    file with its size and SHA-256) is written, and the build replaces ``path`` in
    one atomic exchange; the previous folder is then removed. If the block raises,
    or the process is killed, ``path`` is left as it was (the next run removes the
    leftovers).

    Args:
        path: the output folder. A symlink to a folder is followed. An existing
            non-empty folder is replaced only when it is armposture output (it holds
            one of :data:`OUTPUT_MARKERS`).
        record: what made the folder (command, seed, settings); JSON values.
        what: how errors name the folder (``"report folder"``).

    Yields:
        The build folder.

    Raises:
        OutputError: ``path`` is a file, FIFO or device, a non-empty folder that is
            not armposture output, or the file system refused.
    """
    if str(path) == "":
        raise OutputError(f"{what} path is empty; give a folder", path="")
    out = Path(path).absolute()
    with contextlib.suppress(OSError):
        if out.is_symlink():
            out = out.resolve()
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise OutputError(f"{what} {path} exists and is not a folder: give a folder path "
                              "(a file, FIFO or device is never replaced)", path=str(path))
        try:
            non_empty = any(out.iterdir())
        except OSError as exc:
            raise _error(f"the {what}", path, exc) from None
        if non_empty and not _is_ours(out):
            raise OutputError(f"{what} {path} is a non-empty folder that is not armposture "
                              "output; choose another -o DIR or empty it", path=str(path))
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _error(f"the {what}", path, exc) from None
    if not out.exists():
        _restore_aside(out)
    remove_stale(out.parent, out.name)
    build = out.parent / f".{out.name}.building-{_token()}"
    try:
        build.mkdir(mode=0o777)
    except OSError as exc:
        raise _error(f"the {what}", path, exc) from None
    done = False
    try:
        yield build
        rec = {**jsonable(dict(record or {})),
               "finished_utc": datetime.now(UTC).isoformat(timespec="seconds"),
               "files": _manifest(build), "complete": True}
        try:
            with open(build / RECORD_FILE, "w", encoding="utf-8") as fh:
                fh.write(json.dumps(rec, indent=2, allow_nan=False) + "\n")
                fh.flush()
                os.fsync(fh.fileno())
            mask = _umask()
            for p in [build, *build.rglob("*")]:
                if not p.is_symlink():
                    p.chmod((0o777 if p.is_dir() else 0o666) & ~mask)
            if out.exists():
                if not _exchange(build, out):  # not Linux: two renames
                    old = out.parent / f".{out.name}.old-{_token()}"
                    os.replace(out, old)
                    os.replace(build, out)
                    build = old
                shutil.rmtree(build, ignore_errors=True)  # now the previous folder
            else:
                os.replace(build, out)
        except OSError as exc:
            if isinstance(exc, OutputError):
                raise
            raise _error(f"the {what}", path, exc) from None
        done = True
    finally:
        if not done:
            shutil.rmtree(build, ignore_errors=True)
