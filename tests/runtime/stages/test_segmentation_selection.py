"""The trunk at the LiDAR distance (issue 13): width geometry, the choice among components, the
clips (probability valley, sharpness edges), the unusable verdict, and today's rule without a
distance.

Geometry units run on synthetic masks and logits with exact ground truth; the end-to-end checks
run the shipped ONNX model (or a constant-logit ONNX model: the "everything is trunk" failure)
through the real ``TrunkSegmenter`` on rendered sim frames, and composites of two rendered frames
(the inspected trunk, and a second, bark-coloured, defocused trunk placed against it).

The measurement behind the defaults (``-m slow``, ``-s`` prints the table):
``pytest tests/runtime/stages/test_segmentation_selection.py -m slow -s -k measure``.
"""

from __future__ import annotations

import dataclasses
import math
from collections import Counter
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from runtime.config import load_config
from runtime.errors import FrameError
from runtime.inference.contract import ModelContract
from runtime.intrinsics import for_frame, load_intrinsics
from runtime.records import Frame, Intrinsics, TrunkMask
from runtime.stages.segmentation import (
    SegmentationConfig,
    TrunkSegmenter,
    axis_width_px,
    expected_trunk_width_px,
    postprocess,
    trunk_geometry,
)
from sim import render_frame, sample_frame, sample_tree

ROOT = Path(__file__).resolve().parents[3]
GRID = (160, 128)  # the shipped model's grid (H, W)
FULL = (612, 512)  # a scale-0.25 sim frame (H, W)


@pytest.fixture(scope="module")
def intr() -> Intrinsics:
    return for_frame(load_intrinsics(ROOT / "calib" / "blackfly_s_25mm.yaml"), FULL[1], FULL[0])


def iou(a: np.ndarray, b: np.ndarray) -> float:
    return float((a & b).sum() / max(1, (a | b).sum()))


# ----------------------------------------------------------------------------- width geometry

def strip(shape: tuple[int, int], width: float, angle_rad: float, length: float | None = None,
          centre: tuple[float, float] | None = None) -> np.ndarray:
    """Pixels whose centre lies in a strip ``width`` wide (``length`` long, None: endless) through
    ``centre``, its axis ``angle_rad`` from vertical."""
    h, w = shape
    cx, cy = centre if centre is not None else ((w - 1) / 2, (h - 1) / 2)
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    dx, dy = xs - cx, ys - cy
    along = dx * math.sin(angle_rad) + dy * math.cos(angle_rad)
    across = dx * math.cos(angle_rad) - dy * math.sin(angle_rad)
    inside = np.abs(across) <= width / 2
    if length is not None:
        inside &= np.abs(along) <= length / 2
    return inside


@settings(max_examples=60, deadline=None)
@given(width=st.floats(6.0, 60.0), angle=st.floats(-math.pi / 2, math.pi / 2))
def test_axis_width_is_the_strip_width_at_any_rotation(width, angle):
    m = strip((420, 420), width, angle, length=6 * width + 120)
    got = axis_width_px(m)
    assert abs(got.width_px - width) <= 1.5 + 0.03 * width, (got, width, math.degrees(angle))
    turned = axis_width_px(strip((420, 420), width, angle + math.pi / 3, length=6 * width + 120))
    assert abs(turned.width_px - got.width_px) <= 2.0 + 0.04 * width  # rotation invariance


@settings(max_examples=60, deadline=None)
@given(width=st.floats(8.0, 50.0), tilt=st.floats(-0.35, 0.35), sx=st.floats(1.0, 5.0), sy=st.floats(1.0, 5.0))
@example(width=9.0, tilt=0.001953125, sx=4.0, sy=1.0)  # both edges on cell centres: the midpoints step by a cell
def test_a_trunk_through_the_whole_frame_measures_its_width_across_its_tilt(width, tilt, sx, sy):
    """A tilted trunk running off the top and bottom of the frame (a parallelogram), drawn on a
    coarse grid (the model's) whose cells are sx x sy frame pixels: its width across its axis and
    its tilt, in frame pixels."""
    h, w = 160, 128
    want = width * max(sx, sy)
    assume(abs(math.tan(tilt)) * h * sy + want / math.cos(tilt) < 0.9 * w * sx)  # it stays inside the sides
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    fx, fy = (xs + 0.5) * sx, (ys + 0.5) * sy  # cell centres in frame pixels
    cx, cy = w * sx / 2, h * sy / 2
    across = (fx - cx) * math.cos(tilt) - (fy - cy) * math.sin(tilt)
    m = np.abs(across) <= want / 2
    got = axis_width_px(m, (sx, sy), max_tilt_rad=math.radians(45))
    assert abs(got.width_px - want) <= 1.5 * max(sx, sy) + 0.03 * want, (got, want)
    # The mask's edges sit within half a cell of the true ones, so the row midpoints do too (e = sx/2);
    # a least-squares line through points off by at most e over a length L tilts by at most 3e/L
    # (the worst case is a one-cell step halfway, which a near-vertical trunk on a cell boundary draws).
    assert abs(got.tilt_rad - tilt) <= 0.01 + 1.5 * max(sx, sy) / (h * sy), (got, tilt)


def test_axis_width_of_almost_nothing_is_zero():
    assert axis_width_px(np.zeros((10, 10), bool)).width_px == 0.0
    one = np.zeros((10, 10), bool)
    one[3, 3] = one[3, 4] = True
    assert axis_width_px(one) == (0.0, 0.0, 0.0)


@settings(max_examples=80, deadline=None)
@given(d=st.floats(0.3, 20.0), dd=st.floats(0.01, 5.0), diameter=st.floats(0.05, 1.5), fx=st.floats(100.0, 20000.0))
def test_expected_width_falls_with_distance_and_grows_with_diameter(d, dd, diameter, fx):
    w = expected_trunk_width_px(d, diameter, fx)
    assert 0 < w < fx * diameter / d  # the silhouette is narrower than the naive fx*D/d
    assert expected_trunk_width_px(d + dd, diameter, fx) < w
    assert expected_trunk_width_px(d, diameter * 1.1, fx) > w
    assert math.isclose(expected_trunk_width_px(d, diameter, 2 * fx), 2 * w)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf])
def test_expected_width_refuses_nonsense(bad):
    for args in ((bad, 0.3, 7000.0), (2.0, bad, 7000.0), (2.0, 0.3, bad)):
        with pytest.raises(ValueError, match="positive finite"):
            expected_trunk_width_px(*args)


@pytest.mark.parametrize("distance, diameter", [(1.2, 0.25), (2.5, 0.45), (3.8, 0.6)])
def test_expected_width_is_the_simulators_silhouette(intr, distance, diameter):
    """The simulator draws the trunk from its own 3-D geometry; an upright trunk on the optical
    axis, its nearest bark at the LiDAR distance, is as wide as the formula says."""
    rng = np.random.default_rng(7)
    tree = dataclasses.replace(sample_tree(rng, "t", "healthy"), diameter_m=diameter)
    frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=distance, tilt_rad=0.0,
                                lean_rad=0.0, offset_m=0.0, roll_rad=0.0, pitch_rad=0.0)
    f = render_frame(tree, frame, scale=0.25)
    want = expected_trunk_width_px(distance, diameter, intr.fx_px)
    assert abs(f.trunk_width_px - want) <= 0.01 * want + 1.0, (f.trunk_width_px, want)
    got = axis_width_px(f.trunk_mask.astype(bool))
    assert abs(got.width_px - want) <= 0.02 * want + 2.0, (got, want)


# ----------------------------------------------------------------------------- choice on synthetic logits

def band_logits(*bands: tuple[float, float, float], shape: tuple[int, int] = GRID, tilt: float = 0.0,
                background: float = -8.0) -> np.ndarray:
    """Logits on the model grid: ``background`` with vertical bands (x0, x1, level) in grid
    columns, tilted by ``tilt`` (dx/dy) about the middle row; later bands overwrite earlier ones."""
    h, w = shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    xs = xs - (ys - (h - 1) / 2) * tilt
    out = np.full(shape, background, np.float32)
    for x0, x1, level in bands:
        out[(xs >= x0) & (xs < x1)] = level
    return out


def full_mask(x0: float, x1: float, tilt: float = 0.0) -> np.ndarray:
    """The frame-resolution truth of a band of grid columns [x0, x1)."""
    sx = FULL[1] / GRID[1]
    ys, xs = np.mgrid[0:FULL[0], 0:FULL[1]].astype(np.float64)
    gx = (xs + 0.5) / sx - 0.5 - ((ys + 0.5) * GRID[0] / FULL[0] - 0.5 - (GRID[0] - 1) / 2) * tilt
    return (gx >= x0 - 0.5) & (gx < x1 - 0.5)


def width_cols(distance_m: float, diameter_m: float, intr: Intrinsics) -> float:
    """Grid columns a trunk of ``diameter_m`` spans at ``distance_m``."""
    return expected_trunk_width_px(distance_m, diameter_m, intr.fx_px) * GRID[1] / FULL[1]


CFG = SegmentationConfig()


def test_the_trunk_at_the_lidar_point_wins_over_a_larger_one_beside_it(intr):
    d = 4.0
    a = width_cols(d, 0.25, intr)  # ~27 columns around the optical axis
    logits = band_logits((64 - a / 2, 64 + a / 2, 8.0), (0, 44, 8.0))  # a wider trunk at the left edge
    today = postprocess(logits, FULL, CFG)
    assert today.selection == "largest" and today.mask[:, 10].all()  # today: the larger one
    t = postprocess(logits, FULL, CFG, d, intr)
    assert t.selection == "lidar" and not t.mask[:, :180].any()
    assert iou(t.mask, full_mask(64 - a / 2, 64 + a / 2)) > 0.95
    assert t.note is not None and "component 2 of 2" in t.note
    assert t.expected_width_px is not None
    lo, hi = t.expected_width_px
    assert lo < t.axis_width_px < hi and abs(t.axis_width_px - a * 4) <= 8


def test_a_thin_branch_at_the_lidar_point_loses_to_a_plausible_trunk_beside_it(intr):
    d = 3.0
    a = width_cols(d, 0.3, intr)
    branch = width_cols(d, 0.03, intr)  # a 3 cm stick crossing the optical axis
    logits = band_logits((64 - branch / 2, 64 + branch / 2, 8.0), (72, 72 + a, 8.0))
    t = postprocess(logits, FULL, CFG, d, intr)
    assert iou(t.mask, full_mask(72, 72 + a)) > 0.95


@settings(max_examples=30, deadline=None)
@given(d=st.floats(2.5, 4.5), diameter=st.floats(0.15, 0.6), shift=st.floats(-0.4, 0.4), gap=st.floats(4.0, 30.0),
       other=st.floats(0.15, 0.9), tilt=st.floats(-0.1, 0.1))
def test_the_component_through_the_lidar_point_is_kept_whatever_lies_beside_it(intr, d, diameter, shift, gap,
                                                                               other, tilt):
    """A plausible trunk through the optical axis and another, separate one of any width beside
    it: the one through the LiDAR point is kept, as drawn."""
    a = width_cols(d, diameter, intr)
    x0 = 64 - a / 2 + shift * a
    b = width_cols(d, other, intr)
    logits = band_logits((x0, x0 + a, 7.0), (x0 + a + gap, x0 + a + gap + b, 9.0), tilt=tilt)
    t = postprocess(logits, FULL, CFG, d, intr)
    truth = full_mask(x0, x0 + a, tilt)
    assert t.selection == "lidar" and iou(t.mask, truth) > 0.9, (t.note, iou(t.mask, truth))


def test_a_merged_trunk_behind_is_cut_at_the_probability_valley(intr):
    """The model's mask runs on into a bark-coloured trunk behind: a plateau, a valley (p ~ 0.6),
    a lower plateau. Today's rule keeps both; the cut follows the valley."""
    d = 3.0
    a = width_cols(d, 0.35, intr)
    x0 = 64 - a / 2
    logits = band_logits((x0, x0 + a, 9.0), (x0 + a, x0 + a + 3, 0.5), (x0 + a + 3, 128, 5.0), tilt=0.05)
    truth = full_mask(x0, x0 + a + 1.5, tilt=0.05)
    today = postprocess(logits, FULL, CFG)
    assert iou(today.mask, truth) < 0.6 and today.mask.sum() > 1.6 * truth.sum()
    t = postprocess(logits, FULL, CFG, d, intr)
    assert t.selection == "clipped" and "probability valley (right)" in str(t.note)
    assert iou(t.mask, truth) > 0.9 and abs(t.mask.sum() / truth.sum() - 1) < 0.08


def test_a_trunks_own_shading_dip_is_not_a_valley(intr):
    """Shading across one trunk lowers its logits (to 6 here, p = 0.998): no cut."""
    d = 2.0
    a = width_cols(d, 0.4, intr)
    x0 = 64 - a / 2
    logits = band_logits((x0, x0 + a, 9.0), (x0 + a / 3, x0 + a / 2, 6.0))
    t = postprocess(logits, FULL, CFG, d, intr)
    assert t.selection == "lidar" and t.note is None
    assert iou(t.mask, full_mask(x0, x0 + a)) > 0.97


def test_an_implausibly_wide_mask_without_edges_is_unusable_with_the_reason(intr):
    """The whole frame marked as trunk at 4 m, where no 0.9 m trunk is that wide, and nothing sharp
    to find the trunk by (no frame given): unusable, an empty mask and the reason."""
    logits = np.full(GRID, 8.0, np.float32)
    t = postprocess(logits, FULL, CFG, 4.0, intr)
    assert t.selection == "unusable" and t.empty and not t.mask.any() and t.coverage == 0.0
    assert t.model_coverage == 1.0
    assert t.unusable_reason is not None and t.unusable_reason.startswith("trunk: 512 px wide at 4.00 m")
    assert "wider than a 0.9 m trunk" in t.unusable_reason
    assert t.expected_width_px is not None and t.expected_width_px[1] < 512
    # the same mask at 1.5 m could be a trunk filling the frame: kept, as today
    close = postprocess(logits, FULL, CFG, 1.5, intr)
    assert close.selection == "lidar" and close.mask.all()


def test_an_unusable_trunk_record_is_consistent():
    with pytest.raises(ValueError, match="empty mask and a note"):
        TrunkMask(np.ones((4, 4), bool), (0, 0, 4, 4), 4.0, 4.0, 1.0, selection="unusable", note="x")
    with pytest.raises(ValueError, match="selection must be one of"):
        TrunkMask(np.zeros((4, 4), bool), (0, 0, 0, 0), 0.0, 0.0, 0.0, selection="biggest")  # type: ignore[arg-type]


@pytest.mark.parametrize("distance, says", [
    (None, "no LiDAR distance"),
    (math.nan, "not a number"),
    (math.inf, "not a number"),
    (-1.0, "outside 0.05-100 m"),
    (0.0, "outside 0.05-100 m"),
    (500.0, "outside 0.05-100 m"),
])
def test_without_a_usable_distance_todays_rule_applies_and_the_record_says_so(intr, distance, says):
    logits = band_logits((10, 60, 8.0), (70, 90, 8.0))
    today = postprocess(logits, FULL, dataclasses.replace(CFG, select_by_distance=False))
    t = postprocess(logits, FULL, CFG, distance, intr)
    assert np.array_equal(t.mask, today.mask) and t.selection == "largest"
    assert t.note is not None and says in t.note and t.note.endswith("the largest component kept")
    assert t.expected_width_px is None and t.unusable_reason is None


def test_a_numpy_or_integer_distance_is_a_distance(intr):
    logits = band_logits((64 - 15, 64 + 15, 8.0))
    for d in (np.float32(3.0), np.float64(3.0), 3):
        t = postprocess(logits, FULL, CFG, d, intr)  # type: ignore[arg-type]
        assert t.selection == "lidar" and t.expected_width_px is not None, (d, t.note)
    assert "not a number ('three')" in str(postprocess(logits, FULL, CFG, "three", intr).note)  # type: ignore[arg-type]


def test_without_intrinsics_todays_rule_applies(intr):
    logits = band_logits((10, 60, 8.0), (70, 90, 8.0))
    t = postprocess(logits, FULL, CFG, 2.0, None)
    assert t.selection == "largest" and "no camera intrinsics" in str(t.note)
    assert np.array_equal(t.mask, postprocess(logits, FULL, CFG).mask)


def test_intrinsics_of_another_camera_are_a_frame_error(intr):
    wrong = Intrinsics(fx_px=1000.0, fy_px=1000.0, cx_px=320.0, cy_px=240.0, width_px=640, height_px=480)
    with pytest.raises(FrameError, match="unexpected image size 512x612"):
        postprocess(band_logits((50, 80, 8.0)), FULL, CFG, 2.0, wrong)
    geo = trunk_geometry(2.0, intr.scaled(4.0), FULL, CFG)  # full-size intrinsics are scaled to the frame
    assert not isinstance(geo, str) and geo.lidar_xy_px == (intr.cx_px, intr.cy_px)


def test_nothing_above_threshold_is_an_empty_trunk_not_unusable(intr):
    t = postprocess(np.full(GRID, -8.0, np.float32), FULL, CFG, 2.0, intr)
    assert t.empty and t.selection == "lidar" and t.unusable_reason is None


def test_config_section_takes_the_selection_keys(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("segmentation:\n  trunk_diameter_min_m: 0.2\n  trunk_diameter_max_m: 0.6\n"
                 "  sharpness_edge_ratio: 0.0\n  select_by_distance: false\n")
    cfg = load_config(f).segmentation
    assert (cfg.trunk_diameter_min_m, cfg.trunk_diameter_max_m, cfg.sharpness_edge_ratio) == (0.2, 0.6, 0.0)
    assert cfg.select_by_distance is False
    f.write_text("segmentation:\n  trunk_diameter_min_m: 0.7\n  trunk_diameter_max_m: 0.6\n")
    from runtime.errors import ConfigError

    with pytest.raises(ConfigError, match="segmentation: trunk_diameter_min_m .* must be below"):
        load_config(f)


# ----------------------------------------------------------------------------- end to end, real renders

def constant_model(path: Path, logit: float = 8.0) -> Path:
    """An ONNX model with the shipped model's contract that calls every pixel trunk."""
    pytest.importorskip("onnx")
    from onnx import TensorProto, helper

    graph = helper.make_graph(
        [helper.make_node("Conv", ["images", "w", "b"], ["out"])], "everything",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, *GRID])],
        [helper.make_tensor_value_info("out", TensorProto.FLOAT, [1, 1, *GRID])],
        [helper.make_tensor("w", TensorProto.FLOAT, [1, 3, 1, 1], [0.0, 0.0, 0.0]),
         helper.make_tensor("b", TensorProto.FLOAT, [1], [logit])])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    contract = ModelContract(task="segmentation", output_kind="binary_logits", input_hw=GRID, scale=1 / 255,
                             class_names=("trunk",), architecture="test: everything is trunk")
    for k, v in contract.to_metadata().items():
        model.metadata_props.add(key=k, value=v)
    path.write_bytes(model.SerializeToString())
    return path


@pytest.fixture(scope="module")
def shipped() -> TrunkSegmenter:
    return TrunkSegmenter(dataclasses.replace(load_config(None).segmentation, threads=1))


@pytest.fixture(scope="module")
def everything(tmp_path_factory) -> TrunkSegmenter:
    return TrunkSegmenter(SegmentationConfig(model=constant_model(tmp_path_factory.mktemp("m") / "all.onnx"),
                                             threads=1))


def upright_frame(seed: int, distance: float, diameter: float, lighting: str = "overcast"):
    """A rendered scale-0.25 frame of an upright trunk on the optical axis."""
    rng = np.random.default_rng(seed)
    tree = dataclasses.replace(sample_tree(rng, f"t{seed}", "healthy"), diameter_m=diameter)
    frame = dataclasses.replace(sample_frame(rng, tree, lighting), distance_m=distance, offset_m=0.0)
    return render_frame(tree, frame, scale=0.25)


def composite(seed: int, sigma: float | None = None, widen: float | None = None, scale: float = 0.25):
    """(inspected frame, composite RGB, visible second trunk): a second rendered trunk, another tree,
    scaled by ``widen`` (0.8-1.5), defocused by ``sigma`` px (1.5-4) with sensor-like noise back on
    top, placed against the inspected trunk's left or right edge (a gap of up to 5 % of its width,
    or up to 30 % of it hidden behind), over the inspected frame's own background."""
    from sim import random_frame

    rng = np.random.default_rng(seed)
    a = random_frame(int(rng.integers(1 << 30)), scale=scale)
    b = random_frame(int(rng.integers(1 << 30)), scale=scale)
    h, w = a.trunk_mask.shape
    am = a.trunk_mask.astype(bool)
    k = float(rng.uniform(0.8, 1.5)) if widen is None else widen
    bw = cv2.resize(b.rgb, None, fx=k, fy=k, interpolation=cv2.INTER_LINEAR)
    bm = cv2.resize(b.trunk_mask.astype(np.uint8), None, fx=k, fy=k, interpolation=cv2.INTER_NEAREST)
    y0 = (bw.shape[0] - h) // 2
    bw, bm = bw[y0:y0 + h], bm[y0:y0 + h]
    cols_a, cols_b = np.flatnonzero(am.any(0)), np.flatnonzero(bm.any(0))
    side = 1 if rng.random() < 0.5 else -1
    overlap = int(rng.uniform(-0.05, 0.3) * (cols_b[-1] - cols_b[0] + 1))
    shift = (cols_a[-1] + 1 - overlap) - cols_b[0] if side > 0 else (cols_a[0] - 1 + overlap) - cols_b[-1]
    move = np.array([[1, 0, shift], [0, 1, 0]], np.float32)
    bw = cv2.warpAffine(bw, move, (w, h), borderMode=cv2.BORDER_REFLECT)
    bmask = cv2.warpAffine(bm, move, (w, h), flags=cv2.INTER_NEAREST) > 0
    s = (float(rng.uniform(1.5, 4.0)) if sigma is None else sigma) * scale / 0.25
    behind = cv2.GaussianBlur(bw.astype(np.float32), (0, 0), s) + rng.normal(0.0, 4.0, bw.shape)
    alpha = cv2.GaussianBlur(bmask.astype(np.float32), (0, 0), s)[..., None]
    out = a.rgb.astype(np.float32) * (1 - alpha) + behind * alpha
    out[am] = a.rgb[am]
    return a, np.clip(out, 0, 255).astype(np.uint8), bmask & ~am


@pytest.mark.slow
def test_shipped_model_keeps_the_trunk_at_the_lidar_distance_not_the_one_behind(shipped, intr):
    """A defocused bark-coloured trunk against the inspected one, on the composites of 16 seeds where
    it shows (10 of them); the shipped model merges part of it into its mask on some. The trunk at the
    LiDAR distance is kept: on at least 70 % of them the mask has IoU >= 0.9 with the inspected trunk
    and 0.85-1.1 of its area, and the LiDAR choice is never worse than today's rule. Measured on the 21
    composites of seeds 0-39 where the second trunk shows: the 2026-12-25 file keeps 17 (median IoU
    0.961; seed 13: it splits a dark trunk into two halves, IoU 0.43), the 2026-12-18 file 16 (median
    0.939, lowest 0.64); on seeds 0-15, 7 and 6 of 10."""
    good = tried = 0
    for seed in range(16):
        a, img, behind = composite(seed)
        truth = a.trunk_mask.astype(bool)
        if behind.sum() <= 0.3 * truth.sum():  # the second trunk is (mostly) hidden: nothing to merge
            continue
        tried += 1
        today = shipped(img)
        t = shipped(img, a.distance_m, intr)
        assert iou(t.mask, truth) >= iou(today.mask, truth) - 0.01, seed
        assert t.selection in ("lidar", "clipped") and t.expected_width_px is not None, seed
        good += iou(t.mask, truth) >= 0.9 and 0.85 < t.mask.sum() / truth.sum() < 1.1
    assert tried >= 10 and good >= 0.7 * tried, (good, tried)


@pytest.mark.slow
@pytest.mark.parametrize("seed, diameter", [(21, 0.3), (22, 0.45), (23, 0.25), (24, 0.35)])
def test_everything_is_trunk_is_clipped_at_the_sharp_trunk_or_unusable(everything, intr, seed, diameter):
    """A model that calls the whole frame trunk (the real-photo failure), on frames at 3.8 m where
    no 0.9 m trunk fills the frame: the mask is clipped to the sharp trunk at the optical axis, or
    the frame is unusable, never the whole frame."""
    f = upright_frame(seed, 3.8, diameter)
    truth = f.trunk_mask.astype(bool)
    assert everything(f.rgb).mask.all()  # today: 100 % bark
    t = everything(f.rgb, f.distance_m, intr)
    assert t.selection in ("clipped", "unusable"), t.note
    if t.selection == "clipped":
        assert "sharpness edges" in t.note and t.coverage < 0.9
        assert iou(t.mask, truth) > 0.8 and t.mask.sum() < 1.3 * truth.sum(), (iou(t.mask, truth), t.note)
    else:
        assert t.empty and t.unusable_reason.startswith("trunk: ")


@pytest.mark.slow
def test_a_trunk_filling_the_frame_up_close_is_kept_whole(shipped, everything, intr):
    """0.6 m of trunk 1 m away fills the frame: a whole-frame mask is right there, and kept."""
    f = upright_frame(31, 1.0, 0.6)
    truth = f.trunk_mask.astype(bool)
    assert truth[:, 0].all() and truth[:, -1].all()
    for seg in (shipped, everything):
        t = seg(f.rgb, f.distance_m, intr)
        assert t.selection == "lidar" and iou(t.mask, truth) > 0.95, t.note


@pytest.mark.slow
def test_the_pipeline_passes_distance_and_intrinsics_and_keeps_an_unusable_trunk_out(tmp_path):
    """Through ``Pipeline.process``: the segmenter gets the frame's distance; an implausible
    whole-frame mask ends the frame unusable with the trunk's reason, with no bark area."""
    from runtime.pipeline import Pipeline

    model = constant_model(tmp_path / "all.onnx")
    pipe = Pipeline.from_config(load_config(None, overrides={"segmentation": {"model": str(model), "threads": 1}}))
    grey = np.full((2448, 2048, 3), 90, np.uint8)  # a full camera frame with nothing sharp anywhere
    frame = Frame("f1", "t1", grey, "RGB8", 0.0, distance_m=4.0, distance_age_s=0.0)
    r = pipe.process(frame)
    assert not r.usable and str(r.reason).startswith("trunk: 2048 px wide at 4.00 m") and r.area_m2 == 0.0
    assert r.trunk_width_px == 0.0 and r.trunk_bbox_xyxy is None and r.timings.segment_ms is not None
    close = pipe.process(frame.replace(distance_m=1.2))  # a frame-filling trunk is possible at 1.2 m
    assert not (close.reason or "").startswith("trunk:") and close.trunk_width_px == 2048


# ----------------------------------------------------------------------------- the measurement

@pytest.mark.slow
def test_measure_sim_frames_and_composites(shipped, intr):
    """40 seeded sim frames: the mIoU of the runtime's mask must not drop; 20 composites with a
    defocused bark-coloured trunk beside the inspected one: IoU and bark-area ratio (kept / true)."""
    from sim import random_frame

    rows = []
    for seed in range(13000, 13040):
        f = random_frame(seed, scale=0.25)
        truth = f.trunk_mask.astype(bool)
        before, after = shipped(f.rgb), shipped(f.rgb, f.distance_m, intr)
        rows.append(("sim", iou(before.mask, truth), iou(after.mask, truth), before.mask.sum() / truth.sum(),
                     after.mask.sum() / truth.sum(), after.selection))
    for seed in range(20):
        a, img, _ = composite(seed)
        truth = a.trunk_mask.astype(bool)
        before, after = shipped(img), shipped(img, a.distance_m, intr)
        rows.append(("composite", iou(before.mask, truth), iou(after.mask, truth), before.mask.sum() / truth.sum(),
                     after.mask.sum() / truth.sum(), after.selection))
    for kind in ("sim", "composite"):
        r = np.array([x[1:5] for x in rows if x[0] == kind], float)
        picks = [x[5] for x in rows if x[0] == kind]
        print(f"\n{kind} ({len(r)}): mIoU before {r[:, 0].mean():.4f} after {r[:, 1].mean():.4f}; "
              f"min IoU {r[:, 0].min():.3f} -> {r[:, 1].min():.3f}; bark-area ratio max {r[:, 2].max():.2f} -> "
              f"{r[:, 3].max():.2f}, mean |ratio - 1| {np.abs(r[:, 2] - 1).mean():.3f} -> "
              f"{np.abs(r[:, 3] - 1).mean():.3f}; selections {dict(Counter(picks))}")
        # the selection never costs mIoU, and what it keeps is a believable trunk. How much it gains
        # depends on the model: the trunk model of 2026-12-12 merged the second trunk into most
        # composites (0.779 -> 0.913 with the selection, worst bark-area ratio 2.95 -> 1.29); the
        # family-trained one of 2026-12-18 rarely does (0.927 either way), which the constant-model
        # and synthetic-logit tests above cover instead
        assert r[:, 1].mean() >= r[:, 0].mean() - 0.001
        if kind == "composite":
            assert r[:, 1].mean() >= 0.9 and r[:, 3].max() <= max(1.6, r[:, 2].max())
