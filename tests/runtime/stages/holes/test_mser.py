"""MSER hole detector (thesis ch. 4) on drawn scenes: what it must find, what it must reject."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from runtime.configschema import build
from runtime.errors import ConfigError, InputError
from runtime.stages.holes.blob_filters import grown_extent
from runtime.stages.holes.geometry import (
    choose_working_scale,
    circularity_upper_bound,
    expected_hole_radius_px,
    merge_nested,
    region_shape,
)
from runtime.stages.holes.mser import MserConfig, MserHoleDetector
from tests.support.bark import CENTRE, FULL, H, W, bark, to_rgb, trunk


def draw(kind: str, img: np.ndarray) -> None:
    x, y = CENTRE
    if kind == "dark disc":
        cv2.circle(img, (x, y), 4, 35, -1)
    elif kind == "small dark disc":
        cv2.circle(img, (x, y), 3, 35, -1)
    elif kind == "dark disc with boring dust":  # reddish-brown halo: a lighter ring around the hole
        cv2.circle(img, (x, y), 7, 95, -1)
        cv2.circle(img, (x, y), 4, 30, -1)
    elif kind == "crack":
        cv2.line(img, (x, y - 20), (x + 3, y + 20), 30, 2)
    elif kind == "elongated blob":
        cv2.ellipse(img, (x, y), (12, 3), 30, 0, 360, 30, -1)
    elif kind == "bright blob":
        cv2.circle(img, (x, y), 4, 230, -1)
    elif kind == "low-contrast spot":
        cv2.circle(img, (x, y), 4, 115, -1)
    elif kind == "wide dark patch":  # a shadowed bark plate, far larger than a hole
        cv2.circle(img, (x, y), 25, 40, -1)
    elif kind != "plain bark":
        raise AssertionError(kind)


@pytest.mark.parametrize(
    "kind, found",
    [
        ("dark disc", True),
        ("small dark disc", True),
        ("dark disc with boring dust", True),
        ("plain bark", False),
        ("crack", False),
        ("elongated blob", False),
        ("bright blob", False),
        ("low-contrast spot", False),
        ("wide dark patch", False),
    ],
)
@pytest.mark.parametrize("seed", [0, 1])
def test_finds_dark_discs_and_rejects_lookalikes(kind, found, seed):
    img = bark(seed)
    draw(kind, img)
    holes = MserHoleDetector()(to_rgb(img), FULL, hole_radius_px=4.0)
    near = np.hypot(holes.xy_px[:, 0] - CENTRE[0], holes.xy_px[:, 1] - CENTRE[1]) <= 4
    assert near.sum() == (1 if found else 0), (kind, holes.circles, holes.score)
    assert not (~near).any(), holes.circles[~near]  # nothing else on plain bark
    if found:
        assert holes.source == "mser"
        assert 0 < holes.score[0] <= 1 and 2 <= holes.radius_px[0] <= 6


@pytest.mark.parametrize("seed", [0, 1])
def test_crack_shadow_end_is_not_a_hole(seed):
    """A round near-black spot at the end of a long dark crack shadow (direct sun) passes every
    thesis filter; the isolation filter sees that, grown a little, it joins the crack."""
    img = bark(seed)
    x, y = CENTRE
    cv2.line(img, (x - 40, y - 25), (x - 4, y - 2), 45, 2)
    cv2.circle(img, (x, y), 4, 30, -1)
    rgb = to_rgb(img)
    assert len(MserHoleDetector(MserConfig(isolation_extent_max=100.0))(rgb, FULL, hole_radius_px=4.0)) == 1
    assert len(MserHoleDetector()(rgb, FULL, hole_radius_px=4.0)) == 0


@pytest.mark.parametrize("seed", [0, 1])
def test_neighbouring_holes_are_each_isolated(seed):
    """Holes of a cluster a few px apart are separate pits: both found."""
    img = bark(seed)
    x, y = CENTRE
    cv2.circle(img, (x, y), 4, 35, -1)
    cv2.circle(img, (x + 12, y + 3), 4, 35, -1)
    holes = MserHoleDetector()(to_rgb(img), FULL, hole_radius_px=4.0)
    assert len(holes) == 2, holes.circles
    d = np.hypot(holes.xy_px[:, None, 0] - [x, x + 12], holes.xy_px[:, None, 1] - [y, y + 3]).min(axis=0)
    assert np.all(d <= 2), holes.circles


def test_grown_extent_of_a_pit_and_of_a_shadow_end():
    g = np.full((60, 60), 150, np.uint8)
    mask = np.ones_like(g)
    cv2.circle(g, (30, 30), 3, 30, -1)
    r = math.sqrt(np.count_nonzero(g == 30) / math.pi)
    assert grown_extent(g, mask, (30, 30), (30.0, 30.0), r, 30.0, 0.3) == pytest.approx(1.0, abs=0.15)
    cv2.line(g, (0, 5), (27, 28), 40, 2)
    assert grown_extent(g, mask, (30, 30), (30.0, 30.0), r, 30.0, 0.3) > 2.5  # clipped at 3.5 r + 4 px
    assert grown_extent(g, mask, (30, 30), (30.0, 30.0), r, 30.0, 0.0) == pytest.approx(1.0, abs=0.15)


def test_full_frame_coordinates_at_a_reduced_working_scale():
    """A 12 px hole (close-up) is processed downsampled; the result is in full-frame px."""
    img = bark(3, 400, 480)
    pts = [(120, 100), (300, 250), (400, 330)]
    for x, y in pts:
        cv2.circle(img, (x, y), 12, 30, -1)
    mask = np.zeros((400, 480), bool)
    mask[40:380, 60:460] = True
    holes = MserHoleDetector()(to_rgb(img), trunk(mask), hole_radius_px=12.0)
    assert len(holes) == 3
    got = holes.xy_px[np.argsort(holes.xy_px[:, 0])]
    assert np.abs(got - np.asarray(pts, np.float32)).max() <= 3.0  # a quarter of the radius
    assert np.all(np.abs(holes.radius_px - 12) <= 4)  # the MSER region, not the drawn disc


def test_respects_the_trunk_mask():
    img = bark(4)
    inside, outside = (60, 80), (160, 80)
    for x, y in (inside, outside):
        cv2.circle(img, (x, y), 4, 35, -1)
    mask = np.zeros((H, W), bool)
    mask[:, 20:120] = True
    holes = MserHoleDetector()(to_rgb(img), trunk(mask), 4.0)
    assert len(holes) == 1 and np.hypot(*(holes.xy_px[0] - inside)) <= 2


def test_nested_regions_give_one_detection():
    """A hole with a darker core and a dark rim is one MSER region inside another: one hole."""
    img = bark(5)
    x, y = CENTRE
    cv2.circle(img, (x, y), 5, 60, -1)
    cv2.circle(img, (x, y), 3, 35, -1)
    cv2.circle(img, (x, y), 1, 10, -1)
    holes = MserHoleDetector()(to_rgb(img), FULL, 4.0)
    assert len(holes) == 1


def test_many_holes_none_doubled():
    img = bark(6, 300, 300)
    rng = np.random.default_rng(6)
    pts = [(40 + 45 * i + int(rng.integers(-5, 5)), 40 + 45 * j + int(rng.integers(-5, 5)))
           for i in range(5) for j in range(5)]
    for p in pts:
        cv2.circle(img, p, 4, 35, -1)
    holes = MserHoleDetector()(to_rgb(img), trunk(np.ones((300, 300), bool)), 4.0)
    assert len(holes) == len(pts)
    d = np.hypot(holes.xy_px[:, None, 0] - np.asarray(pts)[None, :, 0],
                 holes.xy_px[:, None, 1] - np.asarray(pts)[None, :, 1])
    assert (d.min(axis=1) <= 2).all() and (d.argmin(axis=1) == d.argmin(axis=1)).all()
    assert len(set(d.argmin(axis=1))) == len(pts)


def test_near_looks_only_around_the_given_points_and_finds_the_same_holes_there():
    from runtime.records import Holes

    img = bark(6, 300, 300)
    pts = [(40 + 55 * i, 40 + 55 * j) for i in range(5) for j in range(5)]
    for p in pts:
        cv2.circle(img, p, 4, 35, -1)
    rgb, tr, det = to_rgb(img), trunk(np.ones((300, 300), bool)), MserHoleDetector()
    everywhere = det(rgb, tr, 4.0)
    asked = np.asarray([(p[0] + 1.5, p[1] - 1.0) for p in pts[::3]], np.float32)  # every third hole, a bit off
    candidates = Holes(asked, np.full(len(asked), 4.0, np.float32), np.ones(len(asked), np.float32), "yolov7")
    got = det.near(rgb, tr, 4.0, candidates, 3.0)
    assert len(got) == len(asked)
    for xy, s in zip(got.xy_px, got.score):  # the very holes (and scores) the full search finds there
        k = np.argmin(np.hypot(*(everywhere.xy_px - xy).T))
        assert np.allclose(everywhere.xy_px[k], xy, atol=1e-3) and everywhere.score[k] == pytest.approx(s, abs=1e-5)
    off_px = np.hypot(got.xy_px[:, None, 0] - asked[None, :, 0], got.xy_px[:, None, 1] - asked[None, :, 1])
    assert off_px.min(1).max() <= 4
    assert len(det.near(rgb, tr, 4.0, Holes.empty("yolov7"), 3.0)) == 0


def test_whole_crop_fallback_finds_the_same_holes_in_small_bands(monkeypatch):
    """Where dark seeds are everywhere MSER runs over the whole crop in overlapping bands; bands
    of at most BAND_PX pixels (bounding OpenCV's per-pixel memory) find exactly what one band does."""
    import runtime.stages.holes.mser as mser_mod

    img = bark(8, 600, 400)
    rng = np.random.default_rng(8)
    for _ in range(60):
        cv2.circle(img, (int(rng.integers(10, 390)), int(rng.integers(10, 590))), 4, 35, -1)
    rgb, tr = to_rgb(img), trunk(np.ones((600, 400), bool))
    cfg = MserConfig(ring_contrast_min=0.0, dark_ratio=1.0, threads=1)  # seeds everywhere: the fallback
    parts = []
    real = mser_mod.MserHoleDetector._regions

    def spy(self, work, allowed=None):
        out = real(self, work, allowed)
        parts.append(len(out))
        return out

    monkeypatch.setattr(mser_mod.MserHoleDetector, "_regions", spy)
    monkeypatch.setattr(mser_mod, "BAND_PX", 10**9)
    one = MserHoleDetector(cfg)(rgb, tr, 4.0)
    monkeypatch.setattr(mser_mod, "BAND_PX", 30_000)
    many = MserHoleDetector(cfg)(rgb, tr, 4.0)
    assert parts[0] == 1 and parts[1] >= 6  # one band over the crop (the fallback), then small ones
    assert len(one) >= 40 and np.array_equal(one.xy_px, many.xy_px)
    assert np.allclose(one.score, many.score, atol=1e-5)


def test_region_table_drops_bright_regions_before_their_moments():
    """Regions whose mean fails filter (c) are dropped before the moments: the kept rows are those
    of the full table, to the bit; a detector with the early cut finds exactly what one without finds."""
    import runtime.stages.holes.mser as mser_mod

    img = bark(9, 300, 300)
    rng = np.random.default_rng(9)
    for _ in range(20):
        cv2.circle(img, (int(rng.integers(10, 290)), int(rng.integers(10, 290))), 4, 35, -1)
    rgb, tr, det = to_rgb(img), trunk(np.ones((300, 300), bool)), MserHoleDetector(MserConfig(threads=1))
    work = det._prepare(rgb, tr, 4.0)
    windows = det._regions(work)
    full = mser_mod._RegionTable.of(windows, work.gray)
    bound = det._dark_bound(work)
    cut = mser_mod._RegionTable.of(windows, work.gray, bound)
    keep = full.mean < bound
    assert 0 < len(cut.area) < len(full.area) and len(cut.area) == keep.sum()
    for name in ("area", "mean", "cx", "cy", "bbox", "cov", "semi_axes", "angle_deg", "radius"):
        assert np.array_equal(getattr(cut, name), getattr(full, name)[keep]), name
    for j, i in enumerate(np.flatnonzero(keep)[:50]):
        assert np.array_equal(cut.points(j), full.points(i)) and np.array_equal(cut.values(j), full.values(i))
    none = mser_mod._RegionTable.of(windows, work.gray, -1.0)
    assert len(none.area) == 0 and none.bbox.shape == (0, 4)


def test_unknown_distance_uses_the_nominal_radius():
    img = bark(7)
    draw("dark disc", img)
    cfg = MserConfig(nominal_hole_radius_px=4.0)
    assert len(MserHoleDetector(cfg)(to_rgb(img), FULL, None)) == 1


def test_empty_trunk_gives_empty_holes():
    img = bark(8)
    draw("dark disc", img)
    holes = MserHoleDetector()(to_rgb(img), trunk(np.zeros((H, W), bool)), 4.0)
    assert len(holes) == 0 and holes.source == "mser"


@pytest.mark.parametrize(
    "image, message",
    [
        (np.zeros((H, W), np.uint8), "HxWx3"),
        (np.zeros((H, W, 4), np.uint8), "HxWx3"),
        (np.zeros((H, W, 3), np.float32), "uint8"),
        (np.zeros((H + 1, W, 3), np.uint8), "trunk mask is 200x160 px but the image is 200x161"),
    ],
)
def test_bad_input_is_a_clear_error(image, message):
    with pytest.raises(InputError, match=message):
        MserHoleDetector()(image, FULL, 4.0)


@pytest.mark.parametrize("radius", [0.0, -1.0, math.nan])
def test_bad_radius_is_a_clear_error(radius):
    with pytest.raises(InputError, match="hole_radius_px"):
        MserHoleDetector()(np.zeros((H, W, 3), np.uint8), FULL, radius)


@pytest.mark.parametrize(
    "data, message",
    [
        ({"circularity_min": 1.5}, "holes.mser.circularity_min: 1.5 is above the maximum 1.0"),
        ({"delta": "five"}, "holes.mser.delta: expected an integer"),
        ({"hole_diameter_min_m": 0.004, "hole_diameter_max_m": 0.003}, "must be below hole_diameter_max_m"),
        ({"min_area": 5}, "holes.mser.min_area: unknown key"),
        ({"hist_bins": 12}, "hist_bins must be a power of 2"),
        ({"isolation_level": 1.5}, "holes.mser.isolation_level: 1.5 is above the maximum 1.0"),
    ],
)
def test_config_errors_name_the_key(data, message):
    with pytest.raises(ConfigError, match=message):
        build(MserConfig, data, "c.yml", "holes.mser")


def test_config_defaults_pass_their_own_bounds():
    assert build(MserConfig, {}, "c.yml", "holes.mser") == MserConfig()


# -- geometry ------------------------------------------------------------------------------------


def test_expected_radius_from_physics():
    assert expected_hole_radius_px(7246.4, 2.0) == pytest.approx(4.53, abs=0.01)
    with pytest.raises(ValueError):
        expected_hole_radius_px(7246.4, 0.0)


@pytest.mark.parametrize(
    "hole_r, target, scale",
    [(12.0, 3.0, 0.25), (3.0, 3.0, 1.0), (2.0, 3.0, 1.0), (6.0, 3.0, 0.5)],
)
def test_working_scale_downsamples_only(hole_r, target, scale):
    ws = choose_working_scale(hole_r, target, (0.0015, 0.0045), 0.0025)
    assert ws.scale == pytest.approx(scale)
    assert ws.radius_min_px == pytest.approx(ws.hole_radius_px * 0.6)
    assert ws.radius_max_px == pytest.approx(ws.hole_radius_px * 1.8)


@pytest.mark.parametrize(
    "shape, c_min, c_max",
    [("disc r=2", 0.6, 0.8), ("disc r=6", 0.85, 1.0), ("line 1x15", 0.0, 0.1), ("ellipse 8x2", 0.2, 0.45),
     ("square 5", 0.65, 0.8)],
)
def test_circularity_of_digital_shapes(shape, c_min, c_max):
    img = np.zeros((40, 40), np.uint8)
    if shape.startswith("disc"):
        cv2.circle(img, (20, 20), int(shape[-1]), 1, -1)
    elif shape == "line 1x15":
        img[20, 10:25] = 1
    elif shape == "ellipse 8x2":
        cv2.ellipse(img, (20, 20), (8, 2), 0, 0, 360, 1, -1)
    else:
        img[10:15, 10:15] = 1
    ys, xs = np.nonzero(img)
    s = region_shape(np.column_stack([xs, ys]))
    assert c_min <= s.circularity <= c_max
    ext = max(xs.max() - xs.min(), ys.max() - ys.min())
    assert circularity_upper_bound(np.array([len(xs)]), np.array([ext]))[0] >= s.circularity


def test_merge_nested_keeps_the_best_of_each_nest():
    xy = np.array([[10, 10], [10.5, 10], [30, 30], [11, 9.5]], float)
    r = np.array([3, 1.5, 3, 4], float)
    score = np.array([0.4, 0.9, 0.5, 0.1])
    assert merge_nested(xy, r, score).tolist() == [1, 2]
