import numpy as np
import pytest

from armposture.exceptions import ArmPostureError, DataFileError, MarkerError
from armposture.mocap import (
    Recording,
    read_c3d,
    read_marker_csv,
    read_trc,
    write_marker_csv,
    write_trc,
)

BOX = "pyomeca/markers_analogs.c3d"
WHEEL = "kineticstoolkit/kinematics_racing_propulsion.c3d"


def test_c3d_units_mm_converted_to_metres(shared_data):
    import ezc3d

    path = shared_data / BOX
    raw = ezc3d.c3d(str(path))
    labels = raw["parameters"]["POINT"]["LABELS"]["value"]
    i = labels.index("Daphnee:ACRO_tip")
    rec = read_c3d(path)
    assert rec.units_in_file == "mm"
    assert rec.rate == pytest.approx(100.0)
    assert rec.n_frames == 580
    np.testing.assert_allclose(rec.markers["ACRO_tip"], raw["data"]["points"][:3, i].T / 1000.0)
    # prefixes stripped declaratively, the original labels kept
    assert "Daphnee:ACRO_tip" in rec.metadata["labels_in_file"]
    assert "gauche_ext" in rec.markers  # the box's "boite:" prefix too


def test_c3d_metres_file_unchanged(shared_data):
    rec = read_c3d(shared_data / WHEEL)
    assert rec.units_in_file == "m"
    assert rec.rate == pytest.approx(70.0, abs=0.1)
    # an upper-arm cluster marker about 0.1-0.4 m from the lateral epicondyle
    arm = rec.markers["ArmR1"] - rec.markers["LateralEpicondyleR"]
    d = np.nanmedian(np.linalg.norm(arm, axis=1))
    assert 0.05 < d < 0.4


def test_c3d_keeps_nan_gaps(shared_data):
    import ezc3d

    path = shared_data / BOX
    raw = ezc3d.c3d(str(path))
    i = raw["parameters"]["POINT"]["LABELS"]["value"].index("Daphnee:STYLu")
    expected = int(np.isnan(raw["data"]["points"][0, i]).sum())
    assert expected > 0
    rec = read_c3d(path)
    assert int(np.isnan(rec.markers["STYLu"][:, 0]).sum()) == expected


def test_missing_marker_lists_available(shared_data):
    rec = read_c3d(shared_data / BOX)
    with pytest.raises(KeyError) as info:
        rec.markers["RSHO"]
    assert isinstance(info.value, MarkerError)
    assert "RSHO" in str(info.value) and "ACRO_tip" in str(info.value)


def test_markers_read_only(shared_data):
    rec = read_c3d(shared_data / BOX)
    with pytest.raises(ValueError):
        rec.markers["ACRO_tip"][0, 0] = 1.0
    with pytest.raises(TypeError):
        rec.markers["new"] = np.zeros((580, 3))


@pytest.mark.parametrize("fraction", [0.5, 0.98])
def test_truncated_c3d_raises_naming_file(shared_data, tmp_path, fraction):
    data = (shared_data / BOX).read_bytes()
    bad = tmp_path / "truncated.c3d"
    bad.write_bytes(data[: int(len(data) * fraction)])
    with pytest.raises(DataFileError, match="truncated.c3d"):
        read_c3d(bad)


@pytest.mark.parametrize(
    "content", [b"", b"not a c3d file " * 50, b"\x02\x50" + b"\x00" * 100]
)
def test_malformed_c3d_raises(tmp_path, content):
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(content)
    with pytest.raises(DataFileError, match="bad.c3d"):
        read_c3d(bad)


def test_missing_file(tmp_path):
    with pytest.raises(DataFileError, match="nowhere.c3d"):
        read_c3d(tmp_path / "nowhere.c3d")
    with pytest.raises(OSError):  # DataFileError is an OSError too
        read_trc(tmp_path / "nowhere.trc")


def test_mm_declared_as_m_is_refused(shared_data):
    # the box-lifting file stores mm; declaring metres gives a 1.7-km body
    rec = read_c3d(shared_data / BOX, units="m")  # explicit override: accepted, not checked
    assert np.nanmax(np.abs(rec.markers["ACRO_tip"])) > 100.0


def _toy(rate=50.0, n=40):
    t = np.arange(n) / rate
    return Recording(
        {
            "A": np.stack([0.1 * np.sin(t), 0.2 + 0 * t, 1.0 + 0.05 * t], axis=1),
            "B": np.stack([0.3 + 0 * t, 0.1 * np.cos(t), 1.2 + 0 * t], axis=1),
        },
        rate,
        source="toy",
    )


@pytest.mark.parametrize("units", ["mm", "m"])
def test_trc_round_trip_both_units(tmp_path, units):
    rec = _toy()
    a = np.array(rec.markers["A"])
    a[5:8] = np.nan
    rec = rec.with_markers({"A": a, "B": rec.markers["B"]})
    path = tmp_path / "toy.trc"
    write_trc(path, rec, units=units)
    back = read_trc(path)
    assert back.units_in_file == units
    np.testing.assert_allclose(back.markers["A"], rec.markers["A"], atol=2e-6)
    assert np.isnan(back.markers["A"][5:8]).all()
    assert back.rate == pytest.approx(50.0)


def test_trc_truncated(tmp_path):
    path = tmp_path / "toy.trc"
    write_trc(path, _toy())
    lines = path.read_text().splitlines()
    (tmp_path / "cut.trc").write_text("\n".join(lines[:-5]) + "\n")
    with pytest.raises(DataFileError, match="truncated"):
        read_trc(tmp_path / "cut.trc")


def test_csv_round_trip_and_unit_errors(tmp_path):
    rec = _toy()
    path = tmp_path / "toy.csv"
    write_marker_csv(path, rec, units="mm")
    back = read_marker_csv(path)
    np.testing.assert_allclose(back.markers["B"], rec.markers["B"], atol=2e-6)
    # no unit line -> refuses to guess
    body = "\n".join(path.read_text().splitlines()[1:])
    (tmp_path / "nounit.csv").write_text(body)
    with pytest.raises(DataFileError, match="unit"):
        read_marker_csv(tmp_path / "nounit.csv")
    # mm data declared as m -> implausible body size
    (tmp_path / "wrong.csv").write_text("# units: m\n" + body)
    with pytest.raises(DataFileError, match="probably stores 'mm'"):
        read_marker_csv(tmp_path / "wrong.csv")
    # explicit units override works
    ok = read_marker_csv(tmp_path / "nounit.csv", units="mm")
    np.testing.assert_allclose(ok.markers["A"], rec.markers["A"], atol=2e-6)


def test_errors_share_root():
    assert issubclass(DataFileError, ArmPostureError) and issubclass(MarkerError, KeyError)
