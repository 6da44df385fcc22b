"""Shapes measured on the bark: foreshortening across the trunk, and circularity of few-pixel regions."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.records import TrunkMask
from runtime.stages.holes.blob_filters import grown_extent
from runtime.stages.holes.geometry import BarkView, bark_radii, inscribed_enclosing
from runtime.stages.holes.mser import MserConfig, MserHoleDetector
from tests.support.bark import bark, to_rgb


def band(h: int, w: int, x0: int, x1: int) -> np.ndarray:
    m = np.zeros((h, w), bool)
    m[:, x0:x1] = True
    return m


def c_of(blob: np.ndarray, cos_view: float = 1.0, supersample: int = 1) -> float:
    r_in, r_enc = bark_radii(np.pad(np.asarray(blob, np.uint8), 1), cos_view, supersample)
    return r_in / r_enc


def test_cos_view_of_a_cylinder_seen_from_the_front():
    view = BarkView.of_mask(band(10, 300, 50, 251), 201.0, 0.25)  # axis at x = 150, half-width 100.5
    assert view.cos_view(150.0, 5.0) == pytest.approx(1.0)
    u = 80.4 / 100.5
    assert view.cos_view(150.0 + 80.4, 5.0) == pytest.approx(math.sqrt(1 - u * u), abs=1e-6)
    assert view.cos_view(150.0 - 80.4, 5.0) == pytest.approx(math.sqrt(1 - u * u), abs=1e-6)
    assert view.cos_view(250.0, 5.0) == pytest.approx(0.25)  # floored at the silhouette


def test_cos_view_where_the_trunk_runs_off_the_image():
    # cut on the left: the image edge is not the silhouette; the right edge and the width place the axis
    view = BarkView.of_mask(band(4, 120, 0, 100), 160.0, 0.1, cut_left=True)
    assert view.cos_view(99.5 - 80.0, 1.0) == pytest.approx(1.0, abs=1e-9)  # axis 80 px in from the right edge (99.5)
    # cut on both sides: seen face-on
    both = BarkView.of_mask(band(4, 120, 0, 120), 300.0, 0.1, cut_left=True, cut_right=True)
    assert np.allclose(both.cos_view(np.array([0.0, 60.0, 119.0]), 2.0), 1.0)
    # a row with no trunk at all
    empty = np.zeros((4, 50), bool)
    empty[0, 10:40] = True
    assert BarkView.of_mask(empty, 30.0, 0.2).cos_view(5.0, 3.0) == pytest.approx(1.0)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(0, 60), st.integers(1, 80), st.floats(0.05, 1.0),
       st.lists(st.tuples(st.floats(-50, 200), st.floats(-5, 50)), min_size=1, max_size=20))
def test_cos_view_stays_within_its_floor_and_one(rows, x0, width, cos_min, points):
    mask = band(rows, 160, x0, min(160, x0 + width))
    view = BarkView.of_mask(mask, float(width), cos_min, cut_left=x0 == 0, cut_right=x0 + width >= 160)
    xs, ys = np.array(points).T
    cos = view.cos_view(xs, ys)
    assert cos.shape == xs.shape
    assert np.all((cos >= cos_min - 1e-12) & (cos <= 1.0))


def test_circularity_of_few_pixel_regions_on_a_finer_grid():
    yy, xx = np.mgrid[-6:7, -6:7]
    disk = (xx**2 + yy**2 <= 25).astype(np.uint8)
    assert c_of(np.ones((2, 2))) == pytest.approx(0.414, abs=0.01)  # on pixel centres
    assert c_of(np.ones((2, 2)), supersample=4) == pytest.approx(0.64, abs=0.02)  # as pixel squares
    assert c_of(disk, supersample=4) > 0.75 and c_of(disk) > 0.8
    assert c_of(np.ones((1, 10)), supersample=4) < 0.12
    # the plain measure is inscribed_enclosing
    p = np.pad(disk, 1)
    r_in, r_enc = inscribed_enclosing(p, np.argwhere(p)[:, ::-1])
    assert bark_radii(p) == pytest.approx((r_in, r_enc))


@pytest.mark.parametrize("cos_view", [0.35, 0.5, 0.7])
def test_a_foreshortened_disc_is_round_on_the_bark(cos_view):
    r = 8.0
    blob = np.zeros((40, 40), np.uint8)
    cv2.ellipse(blob, (20, 20), (max(1, round(r * cos_view)), round(r)), 0, 0, 360, 1, -1)
    assert c_of(blob) < cos_view + 0.12  # in the image: as squashed as the view
    assert c_of(blob, cos_view) > 0.7  # on the bark: a disc again


def test_grown_extent_on_the_bark():
    """An oblique pit (squashed across the trunk) is compact on the bark; judged in the image, its
    height over its equivalent diameter looks like a short shadow."""
    g = np.full((60, 60), 150, np.uint8)
    cv2.ellipse(g, (30, 30), (2, 5), 0, 0, 360, 30, -1)
    r = math.sqrt(np.count_nonzero(g == 30) / math.pi)
    args = (g, np.ones_like(g), (30, 30), (30.0, 30.0), r, 30.0, 0.3)
    assert grown_extent(*args) > 1.3
    assert grown_extent(*args, cos_view=0.4) == pytest.approx(1.0, abs=0.2)


@pytest.mark.parametrize("seed", [0, 1])
def test_finds_a_hole_near_the_trunk_side_only_when_measured_on_the_bark(seed):
    """A 4 px hole seen at cos 0.3 near the silhouette: an ellipse 3 x 9 px in the image."""
    h, w = 160, 240
    img = bark(seed, h, w)
    mask = band(h, w, 20, 221)  # axis at x = 120, half-width 100.5
    u = math.sqrt(1 - 0.3**2)
    x = round(120 + u * 100.5)
    cv2.ellipse(img, (x, 80), (1, 4), 0, 0, 360, 35, -1)
    trunk = TrunkMask(mask, (20, 0, 221, h), 201.0, float(h), float(mask.mean()))
    rgb = to_rgb(img)
    on = MserHoleDetector()(rgb, trunk, hole_radius_px=4.0)
    off = MserHoleDetector(MserConfig(bark_plane_shape=False))(rgb, trunk, hole_radius_px=4.0)
    near = lambda holes: np.hypot(holes.xy_px[:, 0] - x, holes.xy_px[:, 1] - 80) <= 4  # noqa: E731
    assert near(on).sum() == 1 and len(on) == 1, on.circles
    assert near(off).sum() == 0, off.circles


@pytest.mark.parametrize("seed", [0, 1])
def test_dark_against_the_bark_around_it_in_a_sunlit_patch(seed):
    """A hole in a sunlit patch is darker than the bark around it but not than half the trunk's
    mean (most of the trunk is in shade): only the "ring" reference finds it."""
    img = bark(seed)
    img[:, :100] -= 70  # shaded half: ~60
    img[:, 100:] += 60  # sunlit half: ~190
    plain = img.copy()
    cv2.circle(img, (150, 80), 4, 70, -1)  # dark against its sunlit ring, not against the trunk's mean
    cv2.circle(plain, (150, 80), 4, 50, -1)  # dark against both
    rgb = to_rgb(img)
    full = TrunkMask(np.ones(img.shape, bool), (0, 0, img.shape[1], img.shape[0]), float(img.shape[1]),
                     float(img.shape[0]), 1.0)
    trunk_ref = MserHoleDetector(MserConfig(bark_plane_shape=False))(rgb, full, hole_radius_px=4.0)
    ring_ref = MserHoleDetector(MserConfig(bark_plane_shape=False, dark_reference="ring"))(rgb, full,
                                                                                         hole_radius_px=4.0)
    near = lambda holes: np.hypot(holes.xy_px[:, 0] - 150, holes.xy_px[:, 1] - 80) <= 4  # noqa: E731
    assert near(trunk_ref).sum() == 0, trunk_ref.circles
    assert near(ring_ref).sum() == 1 and len(ring_ref) == 1, ring_ref.circles
    for ref in ("trunk", "ring"):
        detector = MserHoleDetector(MserConfig(bark_plane_shape=False, dark_reference=ref))
        holes = detector(to_rgb(plain), full, hole_radius_px=4.0)
        assert near(holes).sum() == 1 and len(holes) == 1, (ref, holes.circles)
