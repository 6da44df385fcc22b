"""The truth a frame reports matches its pixels; renders are reproducible."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim import LIGHTINGS, SimCamera, random_frame, render_frame, sample_frame, sample_tree
from sim.marks import HOLE_DIAMETER_M


def _gray(f) -> np.ndarray:
    return cv2.cvtColor(f.rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)


def _contrast(f, x, y, r):
    """(mean inside 0.7 r, mean of the ring 1.8 r .. 3 r within the mask) around one hole."""
    g = _gray(f)
    h, w = g.shape
    rr = int(np.ceil(3 * r)) + 2
    x0, x1, y0, y1 = max(0, int(x) - rr), min(w, int(x) + rr + 1), max(0, int(y) - rr), min(h, int(y) + rr + 1)
    ys, xs = np.mgrid[y0:y1, x0:x1]
    d = np.hypot(xs - x, ys - y)
    inner = d <= max(0.7 * r, 0.75)
    ring = (d >= 1.8 * r + 1) & (d <= 3 * r + 2) & f.trunk_mask[y0:y1, x0:x1]
    patch = g[y0:y1, x0:x1]
    return float(patch[inner].mean()), float(np.median(patch[ring])) if ring.any() else np.nan


def test_every_lighting_renders_holes(small_frames):
    assert [f.lighting for f in small_frames] == list(LIGHTINGS)
    for f in small_frames:
        assert len(f.holes) >= 5, f.lighting


def test_holes_are_darker_than_their_ring(small_frames):
    for f in small_frames:
        darker = []
        for x, y, r in f.holes:
            inner, ring = _contrast(f, x, y, r)
            if not np.isnan(ring):
                darker.append(inner < ring - 3)
        assert np.mean(darker) >= 0.9, (f.lighting, np.mean(darker))


def test_hole_centres_inside_image_and_mask(small_frames):
    for f in small_frames:
        h, w = f.trunk_mask.shape
        x, y = f.holes[:, 0], f.holes[:, 1]
        assert ((x >= -0.5) & (y >= -0.5) & (x < w - 0.5) & (y < h - 0.5)).all()
        assert f.trunk_mask[np.round(y).astype(int), np.round(x).astype(int)].all()


def test_hole_radius_follows_distance_and_focal_length(small_frames):
    for f in small_frames:
        fx, d, radius_m = f.camera.fx_px, f.distance_m, f.tree.diameter_m / 2
        r = f.holes[:, 2]
        lo = 0.5 * HOLE_DIAMETER_M[0] * fx / (d + radius_m)  # a hole on the flank is farther away
        hi = 0.5 * HOLE_DIAMETER_M[1] * fx / d
        assert (r >= lo * 0.97).all() and (r <= hi * 1.03).all(), (f.lighting, r.min(), r.max(), lo, hi)


def test_hole_boxes_follow_foreshortening(small_frames):
    for f in small_frames:
        ex, ey = f.hole_extent_px[:, 0], f.hole_extent_px[:, 1]
        r = f.holes[:, 2]
        assert f.hole_extent_px.shape == (len(f.holes), 2)
        assert (ex <= r * 1.2 + 0.5).all() and (ey <= r * 1.2 + 0.5).all()  # never larger than the circle
        assert (np.maximum(ex, ey) >= 0.95 * r * 0.85).all()  # the axial extent is not foreshortened
        # holes on the flanks (far from the trunk's middle column) are narrower than tall
        cols = np.nonzero(f.trunk_mask.any(axis=0))[0]
        middle = (cols[0] + cols[-1]) / 2
        flank = np.abs(f.holes[:, 0] - middle) > 0.4 * (cols[-1] - cols[0])
        if flank.sum() >= 3:
            assert np.median(ex[flank] / ey[flank]) < 0.9


def test_mask_extent_matches_truth(small_frames):
    for f in small_frames:
        rows = f.trunk_mask.sum(axis=1)
        assert f.trunk_height_px == pytest.approx((rows > 0).sum())
        assert f.trunk_width_px == pytest.approx(rows[rows > 0].mean())
        # the mask is about as wide as the trunk's diameter seen from its distance
        expect = f.tree.diameter_m * f.camera.fx_px / (f.distance_m + f.tree.diameter_m / 2)
        assert f.trunk_width_px == pytest.approx(min(expect, f.camera.width_px), rel=0.12)


def test_healthy_tree_has_no_holes_but_has_distractors():
    rng = np.random.default_rng(5)
    tree = sample_tree(rng, "h", "healthy")
    f = render_frame(tree, sample_frame(rng, tree, "direct_sun"), scale=0.25)
    assert f.holes.shape == (0, 3)
    assert len(f.distractors) > 0


def test_same_seed_same_bytes():
    a = random_frame(7, lighting="dappled", scale=0.25)
    b = random_frame(7, lighting="dappled", scale=0.25)
    assert a.bayer.tobytes() == b.bayer.tobytes()
    assert a.rgb.tobytes() == b.rgb.tobytes()
    assert np.array_equal(a.holes, b.holes) and np.array_equal(a.trunk_mask, b.trunk_mask)
    c = random_frame(8, lighting="dappled", scale=0.25)
    assert a.bayer.tobytes() != c.bayer.tobytes()


def test_bayer_mosaic_debayers_to_the_rgb(small_frames):
    for f in small_frames:
        h, w = f.bayer.shape
        assert f.bayer.dtype == np.uint8 and f.rgb.shape == (h, w, 3) and f.rgb.dtype == np.uint8
        back = cv2.cvtColor(f.bayer, cv2.COLOR_BayerRGGB2RGB)
        assert np.abs(back.astype(int) - f.rgb.astype(int)).mean() < 1.0
        # R at (0, 0), B at (1, 1): the native samples survive debayering
        assert np.abs(f.rgb[0::2, 0::2, 0].astype(int) - f.bayer[0::2, 0::2]).mean() < 2.0
        assert np.abs(f.rgb[1::2, 1::2, 2].astype(int) - f.bayer[1::2, 1::2]).mean() < 2.0


def test_scaled_render_is_the_same_scene():
    rng = np.random.default_rng(3)
    tree = sample_tree(rng, "s", "infested")
    frame = sample_frame(rng, tree, "overcast")
    small = render_frame(tree, frame, scale=0.125)
    big = render_frame(tree, frame, scale=0.25)
    assert small.camera == SimCamera().scaled(0.125)
    assert small.rgb.shape == (306, 256, 3)
    assert small.trunk_width_px * 2 == pytest.approx(big.trunk_width_px, rel=0.05)
    if len(big.holes):
        # the same holes, at half the coordinates (some may drop out at the mask edge)
        assert abs(len(small.holes) - len(big.holes)) <= max(2, 0.1 * len(big.holes))


@pytest.mark.slow
@settings(max_examples=12, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31 - 1), lighting=st.sampled_from(LIGHTINGS))
def test_any_seed_gives_holes_inside_image_and_mask(seed, lighting):
    f = random_frame(seed, state="infested", lighting=lighting, scale=0.1)
    h, w = f.trunk_mask.shape
    assert f.trunk_mask.any()
    xi, yi = np.round(f.holes[:, 0]).astype(int), np.round(f.holes[:, 1]).astype(int)
    assert ((xi >= 0) & (yi >= 0) & (xi < w) & (yi < h)).all()
    assert f.trunk_mask[yi, xi].all()
    assert (f.holes[:, 2] > 0).all()


def test_frames_of_a_tree_share_its_holes():
    rng = np.random.default_rng(12)
    tree = sample_tree(rng, "same", "infested")
    tree = type(tree)(**{**tree.__dict__, "density_per_m2": 200.0})
    frame = sample_frame(rng, tree, "overcast")
    a = render_frame(tree, frame, scale=0.25)
    # another exposure of the same pose (other light, other noise): the very same holes
    b = render_frame(tree, type(frame)(**{**frame.__dict__, "seed": frame.seed + 1, "lighting": "dappled"}), scale=0.25)
    assert len(a.holes) > 0 and np.array_equal(a.holes, b.holes)
    # turning the trunk a little moves the holes sideways: most are seen again
    c = render_frame(tree, type(frame)(**{**frame.__dict__, "azimuth_rad": frame.azimuth_rad + 0.05}), scale=0.25)
    assert abs(len(c.holes) - len(a.holes)) <= max(3, 0.2 * len(a.holes))


def test_hole_density_on_the_bark_matches_the_tree():
    from sim.marks import BAND_M, _band_marks

    rng = np.random.default_rng(13)
    tree = sample_tree(rng, "dense", "infested")
    tree = type(tree)(**{**tree.__dict__, "density_per_m2": 150.0, "cluster_spread_m": 0.05})
    counts = [int((_band_marks(tree, b)[0] == "hole").sum()) for b in range(40)]
    area = np.pi * tree.diameter_m * BAND_M
    assert np.mean(counts) / area == pytest.approx(150.0, rel=0.2)
    healthy = type(tree)(**{**tree.__dict__, "state": "healthy", "density_per_m2": 0.0})
    assert not (_band_marks(healthy, 0)[0] == "hole").any()
