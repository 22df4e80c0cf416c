"""Files are never overwritten half-written."""

from __future__ import annotations

import os

import pytest

from armposture.io_utils import atomic_write, atomic_write_figure, atomic_write_text


def test_interrupted_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "table.csv"
    atomic_write_text(path, "old\n")
    with pytest.raises(RuntimeError), atomic_write(path) as handle:
        handle.write("half a ta")
        raise RuntimeError("interrupted")
    assert path.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]  # no temporary left


def test_written_file_has_the_umask_mode(tmp_path):
    path = tmp_path / "out.txt"
    atomic_write_text(path, "x")
    mask = os.umask(0)
    os.umask(mask)
    assert (path.stat().st_mode & 0o777) == (0o666 & ~mask)


class _Figure:
    """Stands for a matplotlib figure: ``savefig`` writes bytes, or fails half-way."""

    def __init__(self, fail: bool = False):
        self.fail = fail
        self.kwargs: dict = {}

    def savefig(self, handle, **kwargs):
        self.kwargs = kwargs
        handle.write(b"\x89PNG half")
        if self.fail:
            raise ValueError("renderer failed")
        handle.write(b" and the rest")


def test_figure_is_written_whole_or_not_at_all(tmp_path):
    path = tmp_path / "fig.png"
    fig = _Figure()
    assert atomic_write_figure(path, fig, dpi=110) == path
    assert path.read_bytes() == b"\x89PNG half and the rest"
    assert fig.kwargs == {"format": "png", "dpi": 110}
    with pytest.raises(ValueError):
        atomic_write_figure(path, _Figure(fail=True))
    assert path.read_bytes() == b"\x89PNG half and the rest"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]
