"""sim/visibility.py: a hole's contrast to the bark around it, on drawn pits with known contrast and
on rendered frames (where the truth's holes of a bright overcast frame are mostly visible and those
of the same scene under-exposed less so)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim.visibility import VISIBLE, hole_contrast, visible


def _pit(level: float, depth: float, noise: float, r: float = 3.0, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    g = np.full((64, 64), level) + rng.normal(0.0, noise, (64, 64))
    yy, xx = np.mgrid[0:64, 0:64]
    g[np.hypot(xx - 32, yy - 32) <= r] -= depth
    return np.clip(g, 0, 255).astype(np.uint8)


@settings(max_examples=30, deadline=None)
@given(level=st.floats(60, 200), depth=st.floats(0, 50), noise=st.floats(0.5, 8), seed=st.integers(0, 999))
def test_contrast_is_the_depth_over_the_ring_variation(level, depth, noise, seed):
    c = hole_contrast(_pit(level, depth, noise, seed=seed), np.array([[32.0, 32.0]]), np.array([3.0]))[0]
    want = depth / (noise + 2.0)  # estimated from ~50 ring and ~7 pit pixels: a few tenths either way
    assert c == pytest.approx(want, abs=0.6 + 0.3 * want)


def test_a_deep_pit_is_visible_a_pit_in_noise_is_not():
    xy, r = np.array([[32.0, 32.0]]), np.array([3.0])
    assert visible(_pit(120, 40, 3), xy, r)[0]
    assert not visible(_pit(20, 3, 4), xy, r)[0]  # a backlit trunk: 3 grey levels under noise of 4


def test_holes_off_the_frame_or_without_size_are_not_judged():
    img = _pit(120, 40, 3)
    c = hole_contrast(img, np.array([[1.0, 1.0], [32.0, 32.0], [32.0, 32.0], [math.nan, 3.0]]),
                      np.array([3.0, 0.0, 3.0, 3.0]))
    assert math.isnan(c[0]) and math.isnan(c[1]) and c[2] > VISIBLE and math.isnan(c[3])
    assert visible(img, np.zeros((0, 2)), np.zeros(0)).shape == (0,)
    with pytest.raises(ValueError, match="2 hole centres but 1 radii"):
        hole_contrast(img, np.zeros((2, 2)), np.zeros(1))


def test_rendered_holes_are_mostly_visible_in_soft_light_and_less_so_under_exposed():
    from dataclasses import replace

    from sim.render import render_frame
    from sim.specs import sample_frame, sample_tree

    rng = np.random.default_rng(4242)
    tree = sample_tree(rng, "tree_4242", "infested")
    frame = sample_frame(rng, tree, "overcast")
    bright = render_frame(tree, frame, scale=0.5)
    dark = render_frame(tree, replace(frame, exposure_gain=frame.exposure_gain * 0.12), scale=0.5)
    share = [visible(f.rgb, f.holes[:, :2], f.holes[:, 2]).mean() for f in (bright, dark)]
    assert len(bright.holes) >= 5
    assert share[0] > 0.6 and share[1] < share[0], share
