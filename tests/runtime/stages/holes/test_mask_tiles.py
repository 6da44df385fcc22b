"""Tiling only the trunk mask: the dropped tiles own no mask pixel, and the detector finds exactly
the holes it finds when it tiles the trunk's whole bounding box, with fewer tiles."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.stages.holes.tiling import tile_grid, tiles_on_mask

pytest.importorskip("onnx")
from tests.runtime.stages.holes.test_yolo_detector import HOLE, _detector, _frame, _trunk  # noqa: E402


def _owned_pixels(t, w, h):
    """Pixels that can hold the centre of a detection tile ``t`` keeps: pixel p spans [p, p + 1),
    the tile owns [o0, o1) (the merge then looks the centre up in pixel int(c))."""
    ox0, oy0, ox1, oy1 = t.owned_xyxy
    xs = [x for x in range(w) if x + 1 > ox0 and x < ox1]
    ys = [y for y in range(h) if y + 1 > oy0 and y < oy1]
    return xs, ys


@settings(max_examples=60, deadline=None)
@given(w=st.integers(40, 160), h=st.integers(40, 160), tile=st.sampled_from([16, 24, 32]),
       blobs=st.lists(st.tuples(st.floats(0, 1), st.floats(0, 1), st.integers(0, 12)), min_size=1, max_size=4),
       margin=st.integers(0, 6))
def test_kept_tiles_are_those_owning_a_mask_pixel(w, h, tile, blobs, margin):
    mask = np.zeros((h, w), bool)
    for fx, fy, r in blobs:
        cx, cy = int(fx * (w - 1)), int(fy * (h - 1))
        mask[max(0, cy - r):cy + r + 1, max(0, cx - r):cx + r + 1] = True
    ys, xs = np.nonzero(mask)
    tiles = tile_grid((xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), (w, h), tile, tile // 4)
    kept = tiles_on_mask(tiles, mask, margin)
    assert kept == [t for t in tiles if t in kept]  # order kept
    for t in tiles:
        ox, oy = _owned_pixels(t, w, h)
        x0, y0, x1, y1 = t.xyxy
        near_x = [x for x in ox if x0 - margin <= x < x1 + margin]
        near_y = [y for y in oy if y0 - margin <= y < y1 + margin]
        owns_mask = bool(near_x and near_y and mask[np.ix_(near_y, near_x)].any())
        assert (t in kept) == owns_mask
    # every mask pixel is still owned by a kept tile
    for y, x in zip(ys, xs):
        assert any(t.owns(np.array([[x + 0.5, y + 0.5]]))[0] for t in kept)


@pytest.fixture(scope="module")
def squares_model(tmp_path_factory):
    from tests.runtime.stages.holes.test_yolo_detector import dark_square_detector

    return dark_square_detector(tmp_path_factory.mktemp("mask-tiles") / "squares.onnx")


def test_mask_tiles_find_the_same_holes_with_fewer_tiles(squares_model):
    h, w = 320, 420
    yy, xx = np.mgrid[0:h, 0:w]
    mask = np.abs(xx - (60 + 0.9 * yy)) < 45  # a slanted trunk: its bounding box is mostly background
    rng = np.random.default_rng(3)
    squares = []
    for x, y in zip(rng.integers(5, w - 20, 80), rng.integers(5, h - 20, 80)):
        if all(max(abs(int(x) - a), abs(int(y) - b)) > 16 for a, b in squares):
            squares.append((int(x), int(y)))
    frame, trunk = _frame(h, w, squares), _trunk(mask)
    every, steps_every = _detector(squares_model, mask_tiles=False).run(frame, trunk)
    masked, steps_masked = _detector(squares_model, mask_tiles=True).run(frame, trunk)
    assert steps_masked.n_tiles < steps_every.n_tiles
    assert len(every) > 5  # the frame has holes on the trunk to find
    np.testing.assert_array_equal(masked.xy_px, every.xy_px)
    np.testing.assert_array_equal(masked.score, every.score)
    on_trunk = [(x + HOLE / 2, y + HOLE / 2) for x, y in squares
                if mask[int(y + HOLE / 2), int(x + HOLE / 2)]]
    assert len(masked) <= len(on_trunk) and math.isfinite(float(masked.radius_px.sum()))
