"""Atomic file output: a file is either absent, the old one, or completely written."""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO

__all__ = ["atomic_write", "atomic_write_text", "atomic_write_bytes", "atomic_write_figure"]


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike[str], mode: str = "w", **kwargs) -> Iterator[IO]:
    """Open a temporary file next to ``path`` and move it into place on success.

    If the block raises, the temporary file is removed and ``path`` is untouched.

    Args:
        path: final file name.
        mode: ``"w"`` (text) or ``"wb"`` (binary).
        **kwargs: passed to :func:`open` (for example ``newline=""`` for CSV).

    Yields:
        The open temporary file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode, **kwargs) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual mode
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_write(path, "w", encoding=encoding) as handle:
        handle.write(text)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_write(path, "wb") as handle:
        handle.write(data)


def atomic_write_figure(
    path: str | os.PathLike[str], figure, *, format: str = "png", **savefig_kwargs
) -> Path:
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
