"""Public sample recordings by name, fetched with checksums (pooch) or read offline.

Each sample is a file published by another laboratory under an open licence (see
:data:`SAMPLES`), identified by the SHA-256 of the file. :func:`fetch` returns a
local path, in this order:

1. ``<folder>/<path>`` in the local data folder (:func:`data_folder`: the folder
   named by the environment variable ``ARMPOSTURE_DATA``, else ``../shared/data``),
   laid out as ``../shared/data`` (``pyomeca/markers_analogs.c3d``,
   ``kineticstoolkit/...``); the file's checksum is verified, a mismatch raises;
2. the pooch cache (``pooch.os_cache("armposture")`` unless ``cache_dir`` is given),
   downloading from the source repository at the pinned commit when absent;
3. otherwise :class:`~armposture.exceptions.DataFileError` saying what was tried.

No data file is part of the armposture repository.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from ._validation import as_flag, as_path, as_text
from .exceptions import DataFileError, InputError, OptionalDependencyError

__all__ = [
    "Sample", "SAMPLES", "ENV_VAR", "fetch", "sha256", "local_folder", "data_folder", "load",
    "UE_ADL_REPOSITORY", "UE_ADL_COMMIT", "UE_ADL_URL", "ue_adl_folder", "read_manifest",
    "fetch_ue_adl",
]

#: Environment variable naming a local folder of samples (offline use, tests).
ENV_VAR = "ARMPOSTURE_DATA"


@dataclass(frozen=True)
class Sample:
    """One public sample file.

    Attributes:
        name: short name used by :func:`fetch`.
        path: relative path in a local samples folder.
        url: download URL (raw file of the source repository at a pinned commit).
        sha256: checksum of the file.
        licence: the licence and credit.
        description: what the recording is.
        marker_map: preset of :data:`armposture.mocap.PRESETS` for it (or "").
    """

    name: str
    path: str
    url: str
    sha256: str
    licence: str
    description: str
    marker_map: str = ""


_PYOMECA = "https://raw.githubusercontent.com/pyomeca/pyomeca/3594512b142e4fa029902cc0ea3e74e4f1ef783e"
_KTK = (
    "https://raw.githubusercontent.com/kineticstoolkit/kineticstoolkit/"
    "169a99d7998cbb7c06548487da030ca64b99f90f"
)

#: The registry: name -> :class:`Sample`.
SAMPLES: dict[str, Sample] = {
    s.name: s
    for s in (
        Sample(
            "box_lifting",
            "pyomeca/markers_analogs.c3d",
            f"{_PYOMECA}/tests/data/markers_analogs.c3d",
            "bda1adf05508194dcc543b6eec2bc73991f9208d60bec5e7c6fdb03b7bfd6c15",
            "Apache-2.0 (pyomeca)",
            "box lifting, 51 markers, 100 Hz, 580 frames, mm",
            "pyomeca_box_lifting",
        ),
        Sample(
            "wheelchair_propulsion",
            "kineticstoolkit/kinematics_racing_propulsion.c3d",
            f"{_KTK}/data/kinematics_racing_propulsion.c3d",
            "7c0a9550faeadd8abd559c56b4dda568167903d0d22a595d478784bc56282d4c",
            "Apache-2.0 (kineticstoolkit)",
            "wheelchair racing propulsion, ~18 strokes, 41 markers, 70 Hz, m",
            "kineticstoolkit_wheelchair",
        ),
        Sample(
            "wheelchair_static",
            "kineticstoolkit/kinematics_racing_static.c3d",
            f"{_KTK}/data/kinematics_racing_static.c3d",
            "dffe18c16d89cc3bfa1960dd3da9335e8461d3c711cdae8a65454705201642d7",
            "Apache-2.0 (kineticstoolkit)",
            "static trial of the wheelchair marker set",
            "kineticstoolkit_wheelchair",
        ),
        Sample(
            "tennis_serve",
            "kineticstoolkit/kinematics_tennis_serve.c3d",
            f"{_KTK}/data/kinematics_tennis_serve.c3d",
            "c03d21bf53a8d09a567f0b26fdc76414afd29b484554bf94e68309632312ff7d",
            "Apache-2.0 (kineticstoolkit; data by Watson, Taylor and Gaokuang, UCL Aspire CREATe)",
            "four tennis serves, Plug-in-Gait, 50 Hz, m",
            "kineticstoolkit_tennis_serve",
        ),
    )
}


def sha256(path: str | os.PathLike[str]) -> str:
    """SHA-256 of a file (hex)."""
    path = as_path(path, "path")
    if not path.is_file():
        raise DataFileError(f"cannot hash {path}: not a file (path)")
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def local_folder() -> Path | None:
    """The folder named by ``ARMPOSTURE_DATA``, or None when unset."""
    value = os.environ.get(ENV_VAR)
    return Path(value) if value else None


def data_folder() -> Path | None:
    """The folder of the real recordings, as the rest of the library finds it.

    ``$ARMPOSTURE_DATA`` when set, used as given (no fallback, even when it does
    not exist or is empty: an explicit choice is never overridden); otherwise
    ``../shared/data`` next to the working directory or next to the repository (the
    folder beside the one holding ``src/``), the first that exists. None when none
    does. :func:`ue_adl_folder` and :func:`fetch` follow the same rule.
    """
    env = local_folder()
    if env is not None:
        return env
    for candidate in (Path.cwd().parent / "shared" / "data",
                      Path(__file__).resolve().parents[3] / "shared" / "data"):
        if candidate.is_dir():
            return candidate
    return None


def _sample(name: str) -> Sample:
    name = as_text(name, "name")
    if name not in SAMPLES:
        raise InputError(f"unknown sample {name!r}; available: {', '.join(SAMPLES)}")
    return SAMPLES[name]


def fetch(
    name: str,
    *,
    folder: str | os.PathLike[str] | None = None,
    cache_dir: str | os.PathLike[str] | None = None,
    download: bool = True,
) -> Path:
    """Local path of the sample ``name``, verified against its SHA-256.

    Args:
        name: a key of :data:`SAMPLES`.
        folder: local samples folder (default: :func:`data_folder`, that is
            ``$ARMPOSTURE_DATA`` or ``../shared/data``).
        cache_dir: pooch cache folder (default: the user cache of ``armposture``).
        download: allow downloading when the file is not found locally.

    Returns:
        Path of the verified file.

    Raises:
        InputError: unknown name.
        DataFileError: a local file with a wrong checksum, or no local file and the
            download is disabled or fails (the message lists what was tried).
    """
    sample = _sample(name)
    download = as_flag(download, "download")
    tried: list[str] = []
    folder = as_path(folder, "folder") if folder is not None else data_folder()
    if folder is not None:
        candidate = folder / sample.path
        if candidate.is_file():
            digest = sha256(candidate)
            if digest != sample.sha256:
                raise DataFileError(
                    f"{candidate}: SHA-256 {digest} does not match the registry's "
                    f"{sample.sha256}; the file is corrupt or a different version."
                )
            return candidate
        tried.append(f"{candidate} (not found)")
    else:
        tried.append(f"{ENV_VAR} not set and no ../shared/data folder")
    if not download:
        raise DataFileError(f"sample {name!r} not available offline; tried: {'; '.join(tried)}")
    try:
        import pooch
    except ImportError as exc:  # pragma: no cover - pooch is a dependency
        raise OptionalDependencyError("downloading samples needs pooch: pip install pooch") from exc
    cache = Path(cache_dir) if cache_dir is not None else Path(pooch.os_cache("armposture"))
    try:
        path = pooch.retrieve(
            sample.url,
            known_hash=f"sha256:{sample.sha256}",
            fname=sample.path.replace("/", "__"),
            path=cache,
            progressbar=False,
        )
    except Exception as exc:  # network errors, hash mismatch (ValueError)
        tried.append(f"download {sample.url} into {cache}: {type(exc).__name__}: {exc}")
        raise DataFileError(
            f"sample {name!r} could not be obtained; tried: {'; '.join(tried)}. Set "
            f"{ENV_VAR} to a folder holding {sample.path}."
        ) from None
    return Path(path)


def load(name: str, **kwargs):
    """Fetch the sample ``name`` and read it as a :class:`~armposture.mocap.Recording`.

    Args:
        name: a key of :data:`SAMPLES`.
        **kwargs: passed to :func:`fetch`.
    """
    from .mocap import read_c3d

    return read_c3d(fetch(name, **kwargs))


# --- UE-ADL ------------------------------------------------------------------------

#: The upstream repository of the UE-ADL database (MIT licence).
UE_ADL_REPOSITORY = "MiaH-kin/UE_ADLdatabase"
#: The commit the manifest (``ue_adl/MANIFEST.csv``) describes.
UE_ADL_COMMIT = "d196e59b49d6"
#: Raw files of the repository at that commit.
UE_ADL_URL = f"https://raw.githubusercontent.com/{UE_ADL_REPOSITORY}/{UE_ADL_COMMIT}"


def ue_adl_folder() -> Path | None:
    """The local UE-ADL folder: ``ue_adl/`` in the data folder (:func:`data_folder`).

    The same rule as :func:`data_folder`: ``$ARMPOSTURE_DATA/ue_adl`` when the
    variable is set (used as given, no fallback), otherwise ``../shared/data/ue_adl``.
    None when that folder does not exist.
    """
    root = data_folder()
    if root is None:
        return None
    folder = root / "ue_adl"
    return folder if folder.is_dir() else None


def read_manifest(path: str | os.PathLike[str]) -> dict[str, tuple[int, str]]:
    """``MANIFEST.csv`` of UE-ADL: relative path -> (bytes, SHA-256).

    Raises:
        DataFileError: missing file or a row without the three fields.
    """
    import csv

    path = as_path(path, "path")
    if not path.is_file():
        raise DataFileError(f"UE-ADL manifest not found: {path}")
    out: dict[str, tuple[int, str]] = {}
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            reader = csv.DictReader(fh)
            if not {"path", "bytes", "sha256"} <= set(reader.fieldnames or ()):
                raise DataFileError(f"UE-ADL manifest {path}: expected the header line "
                                    f"path,bytes,sha256, got {reader.fieldnames}")
            for i, row in enumerate(reader):
                try:
                    out[row["path"]] = (int(row["bytes"]), row["sha256"].strip().lower())
                except (KeyError, TypeError, ValueError, AttributeError):
                    raise DataFileError(
                        f"{path}, row {i + 2}: expected path,bytes,sha256") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise DataFileError(f"UE-ADL manifest {path} is not a UTF-8 CSV file: {exc}") from None
    return out


def fetch_ue_adl(
    subject: str,
    *,
    dest: str | os.PathLike[str] | None = None,
    manifest: str | os.PathLike[str] | None = None,
    base_url: str = UE_ADL_URL,
    download: bool = True,
) -> Path:
    """A UE-ADL subject folder with every file verified against the manifest.

    Each file of ``<subject>/`` listed in the manifest (and ``ADLinfo.xlsx``, which
    holds the heights and masses) is taken from the local folder
    (:func:`ue_adl_folder`) when it is there with the right SHA-256, otherwise
    downloaded from ``base_url`` (the upstream repository at :data:`UE_ADL_COMMIT`)
    into ``dest`` with pooch, which checks the SHA-256.

    Args:
        subject: ``"ADL007"``.
        dest: download folder (default: pooch's user cache ``armposture/ue_adl``).
        manifest: ``MANIFEST.csv`` (default: the local folder's).
        base_url: where the files are (tests serve a temporary folder locally).
        download: allow downloading.

    Returns:
        The dataset folder holding ``<subject>/`` (the local folder when every file
        was there, else ``dest``).

    Raises:
        InputError: the subject is not in the manifest.
        DataFileError: no manifest, a local file with a wrong checksum, or a file that
            cannot be obtained (the message says which and what was tried).
    """
    download = as_flag(download, "download")
    local = ue_adl_folder()
    if manifest is None:
        if local is None or not (local / "MANIFEST.csv").is_file():
            raise DataFileError("no UE-ADL manifest: pass manifest=... (MANIFEST.csv lists "
                                "every upstream file with its SHA-256) or set " + ENV_VAR)
        manifest = local / "MANIFEST.csv"
    entries = read_manifest(manifest)
    files = {p: v for p, v in entries.items() if p.startswith(f"{subject}/")}
    if not files:
        subjects = sorted({p.split("/")[0] for p in entries if "/" in p})
        raise InputError(f"subject {subject!r} is not in {manifest}; listed: "
                         f"{', '.join(subjects)}", argument="subject")
    if "ADLinfo.xlsx" in entries:
        files["ADLinfo.xlsx"] = entries["ADLinfo.xlsx"]
    if local is not None and all((local / p).is_file() for p in files):
        for p, (_, digest) in files.items():
            got = sha256(local / p)
            if got != digest:
                raise DataFileError(f"{local / p}: SHA-256 {got} does not match the manifest's "
                                    f"{digest}; the file is corrupt or a different version")
        return local
    if not download:
        raise DataFileError(f"UE-ADL subject {subject} is not complete in "
                            f"{local or 'no local folder'} and downloading is disabled")
    try:
        import pooch
    except ImportError as exc:  # pragma: no cover - pooch is a dependency
        raise OptionalDependencyError("downloading needs pooch: pip install pooch") from exc
    root = Path(dest) if dest is not None else Path(pooch.os_cache("armposture")) / "ue_adl"
    for p, (_, digest) in sorted(files.items()):
        target = root / p
        try:
            pooch.retrieve(f"{base_url.rstrip('/')}/{p}", known_hash=f"sha256:{digest}",
                           fname=target.name, path=target.parent, progressbar=False)
        except Exception as exc:  # network errors, hash mismatch (ValueError)
            raise DataFileError(f"UE-ADL file {p} could not be obtained from {base_url} into "
                                f"{target.parent}: {type(exc).__name__}: {exc}") from None
    return root
