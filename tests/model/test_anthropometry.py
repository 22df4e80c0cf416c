"""de Leva (1996) Table 4 segment parameters."""

from __future__ import annotations

import numpy as np
import pytest

from armposture.exceptions import InputError, NonFiniteError, ShapeError
from armposture.model import segment_inertias, segment_lengths
from armposture.model.anthropometry import DE_LEVA_1996_TABLE4


@pytest.mark.parametrize("sex", ["male", "female"])
def test_arm_is_about_4_8_percent_of_body_mass(sex):
    """Paper 004 section 2.4: 'the human arm contributes 4.8% of the total body weight'.

    de Leva gives 4.94 % (male) and 4.49 % (female); tolerance 0.35 percentage points.
    """
    segs = segment_inertias(100.0, 1.75, sex)
    total_percent = sum(s.mass for s in segs.values())
    assert total_percent == pytest.approx(4.8, abs=0.35)


def test_male_values_at_reference_stature():
    """At de Leva's mean male stature the lengths are Table 4's, 281.7 / 268.9 / 86.2 mm."""
    lengths = segment_lengths(1.741, "male")
    assert lengths["upper_arm"] == pytest.approx(0.2817, abs=1e-12)
    assert lengths["forearm"] == pytest.approx(0.2689, abs=1e-12)
    assert lengths["hand"] == pytest.approx(0.0862, abs=1e-12)
    segs = segment_inertias(73.0, 1.741, "male")
    ua = segs["upper_arm"]
    assert ua.mass == pytest.approx(0.0271 * 73.0)
    assert ua.com_distance == pytest.approx(0.5772 * 0.2817)
    # I = m (r L)^2 about the CoM, r = 28.5 / 26.9 / 15.8 % of the length.
    np.testing.assert_allclose(
        ua.principal_inertia, 0.0271 * 73.0 * (np.array([0.285, 0.269, 0.158]) * 0.2817) ** 2
    )


def test_lengths_scale_with_height_and_masses_with_body_mass():
    a = segment_inertias(60.0, 1.60)
    b = segment_inertias(90.0, 1.92)
    for name in ("upper_arm", "forearm", "hand"):
        assert b[name].length / a[name].length == pytest.approx(1.92 / 1.60)
        assert b[name].mass / a[name].mass == pytest.approx(1.5)
        # Inertia scales as m L^2.
        np.testing.assert_allclose(
            b[name].principal_inertia / a[name].principal_inertia, 1.5 * (1.2**2)
        )


def test_explicit_lengths_move_com_and_inertia():
    segs = segment_inertias(75.0, 1.75, upper_arm_length=0.33, forearm_length=0.24)
    assert segs["upper_arm"].length == 0.33
    assert segs["upper_arm"].com_distance == pytest.approx(0.5772 * 0.33)
    assert segs["forearm"].com_distance == pytest.approx(0.4574 * 0.24)
    assert segs["hand"].length == pytest.approx(0.0862 * 1.75 / 1.741)


@pytest.mark.parametrize("sex", ["male", "female"])
def test_inertias_are_physically_valid(sex):
    for seg in segment_inertias(75.0, 1.75, sex).values():
        i = seg.principal_inertia
        assert np.all(i > 0)
        assert i[0] + i[1] >= i[2] and i[0] + i[2] >= i[1] and i[1] + i[2] >= i[0]
        # The CoM lies on the segment.
        assert 0.0 < seg.com_distance < seg.length


def test_table_is_complete_and_fractions_are_sane():
    for sex, rows in DE_LEVA_1996_TABLE4.items():
        assert set(rows) == {"upper_arm", "forearm", "hand"}, sex
        for row in rows.values():
            assert 0 < row.mass_fraction < 0.05
            assert 0 < row.com_fraction < 1
            assert 0 < row.r_longitudinal < min(row.r_sagittal, row.r_transverse)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"body_mass": float("nan")}, NonFiniteError, "body_mass"),
        ({"body_mass": -70.0}, InputError, "body_mass"),
        ({"body_mass": 75000.0}, InputError, "body_mass"),  # grams
        ({"body_mass": [75.0, 80.0]}, ShapeError, "body_mass"),
        ({"body_mass": "heavy"}, ShapeError, "body_mass"),
        ({"body_mass": True}, ShapeError, "body_mass"),
        ({"height": float("inf")}, NonFiniteError, "height"),
        ({"height": 175.0}, InputError, "height"),  # centimetres
        ({"height": 0.0}, InputError, "height"),
        ({"sex": "x"}, InputError, "sex"),
        ({"upper_arm_length": 30.0}, InputError, "upper_arm_length"),
        ({"forearm_length": -0.25}, InputError, "forearm_length"),
    ],
)
def test_bad_inputs_raise_specific_errors(kwargs, error, match):
    args = {"body_mass": 75.0, "height": 1.75, **kwargs}
    with pytest.raises(error, match=match):
        segment_inertias(**args)
