import shutil

import pytest

from armposture import datasets
from armposture.exceptions import DataFileError, InputError


def test_registry_matches_shared_readme(shared_data):
    text = (shared_data / "README.md").read_text()
    for sample in datasets.SAMPLES.values():
        assert f"{sample.sha256}  {sample.path}" in text


@pytest.mark.parametrize("name", sorted(datasets.SAMPLES))
def test_fetch_offline_from_env(shared_data, monkeypatch, name):
    monkeypatch.setenv(datasets.ENV_VAR, str(shared_data))
    path = datasets.fetch(name, download=False)
    assert path.is_file() and datasets.sha256(path) == datasets.SAMPLES[name].sha256


def test_load_reads_recording(shared_data):
    rec = datasets.load("box_lifting", folder=shared_data, download=False)
    assert rec.n_frames == 580


def test_checksum_mismatch_raises(shared_data, tmp_path):
    sample = datasets.SAMPLES["box_lifting"]
    copy = tmp_path / sample.path
    copy.parent.mkdir(parents=True)
    shutil.copy(shared_data / sample.path, copy)
    with open(copy, "r+b") as fh:
        fh.seek(5000)
        fh.write(b"\x00\x01\x02")
    with pytest.raises(DataFileError, match="SHA-256"):
        datasets.fetch("box_lifting", folder=tmp_path, download=False)


def test_fetch_finds_shared_data_without_the_environment_variable(shared_data, monkeypatch):
    # The rest of the library finds ../shared/data by itself; fetch does the same.
    monkeypatch.delenv(datasets.ENV_VAR, raising=False)
    assert datasets.data_folder().resolve() == shared_data.resolve()
    path = datasets.fetch("box_lifting", download=False)
    assert path.resolve() == (shared_data / datasets.SAMPLES["box_lifting"].path).resolve()


def test_unavailable_offline_is_clear(tmp_path, monkeypatch):
    monkeypatch.delenv(datasets.ENV_VAR, raising=False)
    monkeypatch.setattr(datasets, "data_folder", lambda: None)   # no ../shared/data either
    with pytest.raises(DataFileError, match="ARMPOSTURE_DATA"):
        datasets.fetch("tennis_serve", download=False)
    with pytest.raises(DataFileError, match="not found"):
        datasets.fetch("tennis_serve", folder=tmp_path, download=False)
    with pytest.raises(InputError, match="available"):
        datasets.fetch("nope")


def test_an_explicit_data_folder_is_used_as_given_by_every_lookup(tmp_path, monkeypatch):
    # ARMPOSTURE_DATA names an empty folder: neither lookup falls back to ../shared/data.
    empty = tmp_path / "empty"
    empty.mkdir()
    monkeypatch.setenv(datasets.ENV_VAR, str(empty))
    assert datasets.data_folder() == empty
    assert datasets.ue_adl_folder() is None
    (empty / "ue_adl").mkdir()
    assert datasets.ue_adl_folder() == empty / "ue_adl"
    monkeypatch.setenv(datasets.ENV_VAR, str(tmp_path / "missing"))
    assert datasets.data_folder() == tmp_path / "missing"
    assert datasets.ue_adl_folder() is None
