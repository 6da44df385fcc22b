"""Tile geometry, the detect.py letterbox and NMS, table-driven (NMS also as a property)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.stages.holes.tiling import (
    axis_starts,
    fitted_tile_px,
    hole_scale,
    letterbox,
    letterbox_geometry,
    nms,
    owned_intervals,
    source_tile_px,
    tile_grid,
    undo_letterbox,
)


@pytest.mark.parametrize(
    "lo, hi, tile, overlap, limit, want",
    [
        (0, 100, 320, 32, 100, (0,)),  # axis shorter than a tile: one tile at 0 (cut to the axis)
        (100, 200, 320, 32, 2448, (0,)),  # short range near the start: centred, clamped to 0
        (1000, 1100, 320, 32, 2448, (890,)),  # short range: one tile centred on it
        (2400, 2448, 320, 32, 2448, (2128,)),  # at the far edge: clamped inside the image
        (0, 640, 320, 0, 640, (0, 320)),  # exact fit without overlap
        (0, 608, 320, 32, 640, (0, 288)),  # exact fit with overlap
        (0, 609, 320, 32, 640, (0, 144, 289)),  # one pixel more needs a third tile
        (0, 200, 64, 16, 200, (0, 45, 91, 136)),
    ],
)
def test_axis_starts_table(lo, hi, tile, overlap, limit, want):
    assert axis_starts(lo, hi, tile, overlap, limit) == want


@pytest.mark.parametrize("lo, hi, tile, overlap, limit", [
    (0, 2448, 320, 32, 2448), (300, 1900, 320, 32, 2448), (17, 2047, 256, 24, 2048), (5.5, 999.2, 100, 30, 1000),
    (0, 5000, 333, 100, 5000),
])
def test_axis_starts_cover_with_overlap(lo, hi, tile, overlap, limit):
    starts = axis_starts(lo, hi, tile, overlap, limit)
    assert starts[0] <= math.floor(lo) and starts[-1] + tile >= math.ceil(hi)  # covers the range
    assert all(0 <= s <= limit - tile for s in starts)  # stays inside the image
    assert all(b - a <= tile - overlap for a, b in zip(starts, starts[1:]))  # overlap at least `overlap`
    assert list(starts) == sorted(set(starts))


@pytest.mark.parametrize("bad", [dict(tile=0), dict(overlap=320), dict(overlap=-1), dict(lo=50, hi=50)])
def test_axis_starts_rejects_bad_arguments(bad):
    args = dict(lo=0, hi=100, tile=320, overlap=32, limit=1000) | bad
    with pytest.raises(ValueError):
        axis_starts(**args)


def test_owned_intervals_partition_the_axis():
    starts, tile = (0, 45, 91, 136), 64
    owned = owned_intervals(starts, tile)
    assert owned[0][0] == -math.inf and owned[-1][1] == math.inf
    for (_a_lo, a_hi), (b_lo, _b_hi) in zip(owned, owned[1:]):
        assert a_hi == b_lo  # no gap, no double ownership
    for s, (o_lo, o_hi) in zip(starts, owned):  # an owned point is at least overlap/2 from the tile's inner edges
        assert o_lo == -math.inf or o_lo - s >= (64 - 45) / 2 - 1
        assert o_hi == math.inf or s + tile - o_hi >= (64 - 46) / 2 - 1


def test_tile_grid_covers_the_bbox_and_each_point_has_one_owner():
    tiles = tile_grid((700, 100, 1500, 2000), (2448, 2048), 320, 32)
    assert len({t.xyxy for t in tiles}) == len(tiles)
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.uniform(700, 1500, 2000), rng.uniform(100, 2000, 2000)])
    owners = np.stack([t.owns(pts) for t in tiles]).sum(0)
    assert (owners == 1).all()
    covering = np.stack([(pts[:, 0] >= t.xyxy[0]) & (pts[:, 0] < t.xyxy[2]) & (pts[:, 1] >= t.xyxy[1])
                         & (pts[:, 1] < t.xyxy[3]) for t in tiles]).sum(0)
    assert (covering >= 1).all()


def test_a_hole_on_a_tile_border_lies_whole_inside_its_owner():
    overlap, radius = 32, 15.0
    tiles = tile_grid((0, 0, 1000, 300), (1000, 300), 320, overlap)
    for x in np.arange(250, 350, 0.5):  # sweep a hole across the first border
        owner = [t for t in tiles if t.owns(np.array([[x, 150.0]]))[0]]
        assert len(owner) == 1
        x0, _, x1, _ = owner[0].xyxy
        assert x0 <= x - radius and x + radius <= x1


@pytest.mark.parametrize(
    "src_hw, dst_hw, max_ratio, ratio, new_wh, pad_ltrb, dwdh",
    [
        ((640, 640), (640, 640), None, 1.0, (640, 640), (0, 0, 0, 0), (0.0, 0.0)),
        ((480, 640), (640, 640), None, 1.0, (640, 480), (0, 80, 0, 80), (0.0, 80.0)),
        # pads round(d -/+ 0.1)
        ((2048, 2448), (640, 640), None, 640 / 2448, (640, 535), (0, 52, 0, 53), (0.0, (640 - 2048 * 640 / 2448) / 2)),
        ((40, 56), (64, 64), 0.8, 0.8, (45, 32), (9, 16, 10, 16), (9.6, 16.0)),
        ((100, 50), (64, 64), None, 0.64, (32, 64), (16, 0, 16, 0), (16.0, 0.0)),
        ((30, 30), (64, 64), None, 64 / 30, (64, 64), (0, 0, 0, 0), (0.0, 0.0)),  # scales up like detect.py
    ],
)
def test_letterbox_geometry_table(src_hw, dst_hw, max_ratio, ratio, new_wh, pad_ltrb, dwdh):
    g = letterbox_geometry(src_hw, dst_hw, max_ratio)
    assert g.ratio == pytest.approx(ratio)
    assert g.new_wh == new_wh
    assert g.pad_ltrb == pad_ltrb
    assert g.dwdh == pytest.approx(dwdh)


def test_letterbox_pads_with_114_and_undo_maps_back():
    img = np.zeros((40, 56, 3), np.uint8)
    out, g = letterbox(img, (64, 64), max_ratio=0.8)
    assert out.shape == (64, 64, 3)
    left, top, right, bottom = g.pad_ltrb
    assert (out[:top] == 114).all() and (out[64 - bottom:] == 114).all()
    assert (out[:, :left] == 114).all() and (out[:, 64 - right:] == 114).all()
    assert (out[top:64 - bottom, left:64 - right] == 0).all()
    src = np.array([[10.0, 5.0, 20.0, 30.0]])
    dw, dh = g.dwdh
    boxed = src * g.ratio + [dw, dh, dw, dh]
    np.testing.assert_allclose(undo_letterbox(boxed, g, (40, 56)), src, atol=1e-9)
    assert undo_letterbox(np.array([[-50.0, -50.0, 500.0, 500.0]]), g, (40, 56)).tolist() == [[0, 0, 56, 40]]


@pytest.mark.parametrize("expected, model, lo, hi, want", [
    (10, 10, 0.25, 4, 1.0), (5, 10, 0.25, 4, 2.0), (15, 10, 0.25, 4, 10 / 15), (1, 10, 0.25, 4, 4.0),
    (100, 10, 0.25, 4, 0.25),
])
def test_hole_scale_table(expected, model, lo, hi, want):
    assert hole_scale(expected, model, lo, hi) == pytest.approx(want)


def test_hole_scale_rejects_non_positive_sizes():
    with pytest.raises(ValueError):
        hole_scale(0, 10)


@pytest.mark.parametrize("input_px, scale, want", [(320, 1.0, 320), (320, 2.0, 160), (320, 0.5, 640), (256, 1.5, 171)])
def test_source_tile_px_table(input_px, scale, want):
    assert source_tile_px(input_px, scale) == want


B = np.array


@pytest.mark.parametrize("xyxy, score, iou, group, want", [
    (np.zeros((0, 4)), B([], np.float32), 0.5, None, []),  # nothing in, nothing out
    (B([[0, 0, 10, 10], [1, 1, 11, 11], [50, 50, 60, 60]], float), B([0.5, 0.9, 0.7]), 0.45, None, [1, 2]),
    (B([[0, 0, 10, 10], [0, 0, 10, 5]], float), B([0.9, 0.8]), 0.5, None, [0, 1]),  # IoU == threshold: kept
    (B([[0, 0, 10, 10], [0, 0, 10, 5]], float), B([0.9, 0.8]), 0.49, None, [0]),
    (B([[0, 0, 10, 10], [0, 0, 10, 10], [0, 0, 10, 10]], float), B([0.5, 0.5, 0.5]), 0.5, None, [0]),  # ties: first
    (B([[0, 0, 10, 10], [50, 50, 60, 60]], float), B([0.9, 0.0]), 0.5, None, [0, 1]),  # a zero score is kept
    (B([[5, 5, 5, 5], [5, 5, 5, 5]], float), B([0.9, 0.8]), 0.45, None, [0, 1]),  # empty boxes never overlap
    # with groups (tiles), a box suppresses only boxes of other groups
    (B([[0, 0, 10, 10], [1, 1, 11, 11], [0, 0, 10, 10]], float), B([0.9, 0.8, 0.7]), 0.45, B([0, 0, 1]), [0, 1]),
    (B([[0, 0, 10, 10], [1, 1, 11, 11]], float), B([0.9, 0.8]), 0.45, B([3, 3]), [0, 1]),
])
def test_nms_table(xyxy, score, iou, group, want):
    assert nms(xyxy, score, iou, group).tolist() == want


def _greedy_reference(xyxy: np.ndarray, score: np.ndarray, iou: float, group: np.ndarray | None) -> list[int]:
    """Greedy NMS written the textbook way, as the training side's copy did: the pairwise IoU
    matrix first (in the boxes' dtype), then one pass in score order."""
    lt = np.maximum(xyxy[:, None, :2], xyxy[None, :, :2])
    rb = np.minimum(xyxy[:, None, 2:], xyxy[None, :, 2:])
    inter = np.clip(rb - lt, 0, None).prod(2)
    area = (xyxy[:, 2] - xyxy[:, 0]) * (xyxy[:, 3] - xyxy[:, 1])
    ious = inter / np.maximum(area[:, None] + area[None, :] - inter, 1e-9)
    removed = np.zeros(len(xyxy), bool)
    keep = []
    for i in np.argsort(-score, kind="stable"):
        if removed[i]:
            continue
        keep.append(int(i))
        hit = ious[i] > iou
        if group is not None:
            hit &= group != group[i]
        removed |= hit
    return keep


@st.composite
def _boxes(draw):
    """Boxes on a coarse grid (exact ties, IoU exactly at a threshold) or anywhere, float64 or
    float32 (the in-tile boxes), scores with ties and zeros, a few groups."""
    n = draw(st.integers(0, 20))
    grid = draw(st.booleans())
    value = st.integers(0, 12).map(float) if grid else st.floats(0, 100, width=32)
    size = st.integers(0, 6).map(float) if grid else st.floats(0, 30, width=32)
    rows = draw(st.lists(st.tuples(value, value, size, size), min_size=n, max_size=n))
    xywh = np.asarray(rows, np.float64).reshape(-1, 4)
    xyxy = np.column_stack([xywh[:, :2], xywh[:, :2] + xywh[:, 2:]])
    if draw(st.booleans()):
        xyxy = xyxy.astype(np.float32)
    score = np.asarray(draw(st.lists(st.sampled_from([0.0, 0.3, 0.5, 0.9]) | st.floats(0, 1, width=32),
                                     min_size=n, max_size=n)), np.float32)
    group = np.asarray(draw(st.lists(st.integers(0, 3), min_size=n, max_size=n)), np.int64)
    iou = draw(st.sampled_from([0.0, 0.25, 0.45, 0.5, 1.0]) | st.floats(0, 1))
    return xyxy, score, group, iou


@settings(max_examples=300, deadline=None)
@given(_boxes(), st.booleans())
def test_nms_keeps_exactly_what_greedy_nms_keeps(boxes, grouped):
    """Same kept indices, in the same order, as the textbook formulation: with and without groups,
    on float64 and float32 boxes, through ties, zero scores, empty boxes and IoU at the threshold."""
    xyxy, score, group, iou = boxes
    g = group if grouped else None
    assert nms(xyxy, score, iou, g).tolist() == _greedy_reference(xyxy, score, iou, g)


@pytest.mark.parametrize("src, ratio", [((640, 640), 0.5), ((533, 533), 0.6), ((1280, 900), 0.25), ((300, 200), 0.9)])
def test_letterbox_shrinks_by_the_box_average_when_asked(src, ratio):
    import cv2

    from runtime.stages.resample import area_downscale

    rng = np.random.default_rng(5)
    img = cv2.GaussianBlur(rng.integers(0, 256, (*src, 3), np.uint8), (0, 0), 1.5)
    linear, g_lin = letterbox(img, (320, 320), max_ratio=ratio)
    area, g_area = letterbox(img, (320, 320), max_ratio=ratio, downscale=cv2.INTER_AREA)
    assert g_lin == g_area  # the geometry (and so the undo) does not depend on the interpolation
    left, top, right, bottom = g_area.pad_ltrb
    content = area[top:320 - bottom, left:320 - right]
    assert np.array_equal(content, area_downscale(img, g_area.new_wh))
    assert np.array_equal(linear[top:320 - bottom, left:320 - right],
                          cv2.resize(img, g_lin.new_wh, interpolation=cv2.INTER_LINEAR))


def test_letterbox_enlarges_linearly_whatever_the_downscale():
    import cv2

    img = np.random.default_rng(6).integers(0, 256, (100, 120, 3), np.uint8)
    a, _ = letterbox(img, (320, 320), max_ratio=2.0, downscale=cv2.INTER_AREA)
    b, _ = letterbox(img, (320, 320), max_ratio=2.0)
    assert np.array_equal(a, b)


@settings(max_examples=300, deadline=None)
@given(lo=st.integers(0, 3000), span=st.floats(1, 3000), tile=st.integers(40, 700), overlap=st.integers(0, 39),
       limit=st.integers(50, 5000))
def test_fitted_tiles_are_as_few_as_squares_and_no_longer_than_the_span_needs(lo, span, tile, overlap, limit):
    lo = min(lo, limit - 1)
    hi = min(lo + span, limit)
    length = fitted_tile_px(hi - lo, tile, overlap, limit)
    assert 1 <= length <= min(tile, limit)
    fitted = axis_starts(lo, hi, length, min(overlap, length - 1), limit)
    square = axis_starts(lo, hi, tile, overlap, limit)
    assert len(fitted) <= len(square)  # never more tiles (runs) than squares
    assert fitted[0] <= math.floor(lo) and fitted[-1] + length >= math.ceil(hi)  # covers the range
    n = len(fitted)  # and is the shortest length that covers it in n tiles, to a px of rounding per tile
    assert n * length <= math.ceil(hi) - math.floor(lo) + (n - 1) * overlap + n + 1


@pytest.mark.parametrize("span, tile, overlap, limit, want", [
    (250, 320, 32, 2448, 250), (320, 320, 32, 2448, 320), (321, 320, 32, 2448, 177), (900, 320, 32, 2448, 249),
    (896, 320, 32, 2448, 320),
    (5000, 320, 32, 2448, 301), (3000, 4000, 32, 2448, 2448)])
def test_fitted_tile_px_table(span, tile, overlap, limit, want):
    assert fitted_tile_px(span, tile, overlap, limit) == want


def test_fitted_tile_px_rejects_an_overlap_as_long_as_the_tile():
    with pytest.raises(ValueError, match="must exceed the overlap"):
        fitted_tile_px(500, 32, 32, 1000)
