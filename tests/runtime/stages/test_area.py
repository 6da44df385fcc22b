from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from runtime.intrinsics import for_frame
from runtime.records import Intrinsics
from runtime.stages.area import bark_area_m2, expected_hole_radius_px, holes_per_area

BFS = Intrinsics(7246.4, 7246.4, 1024.0, 1224.0, 2048, 2448)


@pytest.mark.parametrize(
    "d, w, h, fx, fy, expected",
    [
        # a = 0.5 * pi * d^2 * w * h / (fx * fy)
        (1.0, 1000, 1000, 1000, 1000, 0.5 * math.pi),
        (2.0, 1000, 1000, 1000, 1000, 2.0 * math.pi),  # 4x the area at 2x the distance
        (1.0, 500, 2000, 1000, 1000, 0.5 * math.pi),
        (1.0, 1000, 1000, 2000, 1000, 0.25 * math.pi),
        (1.5, 700, 2448, 7246.4, 7246.4, 0.5 * math.pi * 2.25 * 700 * 2448 / 7246.4**2),  # ~0.115 m2
        (1.0, 0, 1000, 1000, 1000, 0.0),  # no trunk, no area
    ],
)
def test_area_formula_table(d, w, h, fx, fy, expected):
    intr = Intrinsics(fx, fy, 0.0, 0.0, 2000, 2000)
    assert bark_area_m2(d, w, h, intr) == pytest.approx(expected, rel=1e-12)


def test_area_matches_half_cylinder_of_a_real_trunk():
    # a 0.30 m trunk at 1.5 m, seen 1.2 m high: projected width d*w/fx = 0.30 m
    d, diameter, height = 1.5, 0.30, 1.2
    w = diameter * BFS.fx_px / d
    h = height * BFS.fy_px / d
    assert bark_area_m2(d, w, h, BFS) == pytest.approx(0.5 * math.pi * diameter * height)


@pytest.mark.parametrize("d", [0.0, -1.0, float("nan"), float("inf")])
def test_area_rejects_bad_distance(d):
    with pytest.raises(ValueError, match="distance"):
        bark_area_m2(d, 100, 100, BFS)


def test_hpa_and_hole_radius_table():
    assert holes_per_area(10, 0.5) == 20.0
    assert holes_per_area(0, 0.0) is None
    # 2.5 mm hole at 1 m with fx 7246 px: 9.06 px across, radius 4.53 px
    assert expected_hole_radius_px(1.0, BFS) == pytest.approx(0.5 * 2.5e-3 * 7246.4)
    assert expected_hole_radius_px(2.0, BFS) == pytest.approx(expected_hole_radius_px(1.0, BFS) / 2)


distances = st.floats(0.2, 20.0)
sizes = st.floats(1.0, 4000.0)
scales = st.sampled_from([0.125, 0.25, 0.5, 1.0])


@given(distances, sizes, sizes, scales)
def test_area_does_not_depend_on_the_image_scale(d, w, h, k):
    """Resizing the frame by k scales the trunk's w, h and the intrinsics alike: same area."""
    intr = for_frame(BFS, round(BFS.width_px * k), round(BFS.height_px * k))
    assert bark_area_m2(d, w * k, h * k, intr) == pytest.approx(bark_area_m2(d, w, h, BFS), rel=1e-9)


@given(distances, sizes, sizes, st.floats(1.01, 5.0))
def test_area_grows_with_the_square_of_distance_and_linearly_in_w_h(d, w, h, k):
    a = bark_area_m2(d, w, h, BFS)
    assert bark_area_m2(d * k, w, h, BFS) == pytest.approx(a * k * k, rel=1e-9)
    assert bark_area_m2(d, w * k, h, BFS) == pytest.approx(a * k, rel=1e-9)
    assert a > 0


@given(distances, scales)
def test_hole_radius_scales_with_the_frame_and_inverse_distance(d, k):
    intr = for_frame(BFS, round(BFS.width_px * k), round(BFS.height_px * k))
    assert expected_hole_radius_px(d, intr) == pytest.approx(k * expected_hole_radius_px(d, BFS), rel=1e-3)
