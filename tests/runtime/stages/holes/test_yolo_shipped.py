"""The shipped hole model: its contract, and that it finds the holes of a sim frame it never saw."""

from __future__ import annotations

import json

import numpy as np
import pytest

from offline.evaluate import match_holes
from runtime.records import Holes, TrunkMask
from runtime.stages.holes.geometry import expected_hole_radius_px
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector

MODELS = ("holes-yolov7-tiny.onnx", "holes-yolov7-tiny-int8.onnx", "holes-yolov7-tiny-p3.onnx",
          "holes-yolov7-tiny-p3-int8.onnx")


@pytest.mark.parametrize("name", MODELS)
def test_shipped_model_carries_its_contract(project_root, name):
    det = YoloHoleDetector(YoloConfig(model=project_root / "models" / name))
    c = det.model.contract
    assert (c.task, c.output_kind, c.input_hw, c.class_names) == ("holes", "yolov7_grid", (320, 320), ("hole",))
    assert det.layout.kind == "yolov7_grid" and det.layout.batch is None
    assert 4.0 < det.layout.hole_px < 8.0
    assert "SYNTHETIC" in c.training_data


def test_the_default_is_the_p3_files_int8_copy_and_the_fusion_keeps_the_three_head_file(project_root):
    """holes.yolov7.model is the P3-only file's int8 copy (stride 8 alone, 4.5 px holes); the default
    calibration holds the fit made with it, and the fusion runs (and is fitted with) the three-head
    file; calib/p3/ holds the fit for the P3 file in fp32, calib/tiny/ every fit for the three-head
    file. No fit warns of another model."""
    from pathlib import Path

    from runtime.config import load_config
    from runtime.stages.diagnosis import ClassifierConfig, fitted_hole_model, load_classifier

    cfg = load_config(None)
    assert Path(cfg.holes.yolo_model("yolov7")).name == "holes-yolov7-tiny-p3-int8.onnx"
    assert Path(cfg.holes.yolo_model("fusion")).name == "holes-yolov7-tiny.onnx"
    det = YoloHoleDetector(cfg.holes.yolov7)
    c = det.model.contract
    assert c.architecture == "yolov7-tiny-p3" and json.loads(c.extra["strides"]) == [8]
    assert det.layout.hole_px == pytest.approx(4.5) and det.layout.dynamic_hw
    assert c.extra["quantization"].startswith("int8")
    for detector in ("yolov7", "fusion"):
        assert fitted_hole_model(cfg.classifier, detector) == Path(cfg.holes.yolo_model(detector)).name
    assert load_classifier(cfg.classifier, "yolov7").min_hole_score == pytest.approx(0.65)
    tiny = ClassifierConfig(calibration=project_root / "calib" / "tiny" / "classifier.yaml")
    for detector in ("yolov7", "fusion"):
        assert fitted_hole_model(tiny, detector) == "holes-yolov7-tiny.onnx"
    assert load_classifier(tiny, "yolov7").min_hole_score == pytest.approx(0.65)
    p3 = ClassifierConfig(calibration=project_root / "calib" / "p3" / "classifier.yaml")
    assert fitted_hole_model(p3, "yolov7") == "holes-yolov7-tiny-p3.onnx"
    assert fitted_hole_model(p3, "fusion") == "holes-yolov7-tiny.onnx"  # the default's fusion block


def _band(f) -> tuple[TrunkMask, Holes]:
    """A 600-row band of a sim frame's trunk (keeps the tests short) and its true holes."""
    ys, _ = np.nonzero(f.trunk_mask)
    y0 = int(np.median(ys)) - 300
    mask = np.zeros_like(f.trunk_mask)
    mask[y0:y0 + 600] = f.trunk_mask[y0:y0 + 600]
    cols = np.nonzero(mask.any(0))[0]
    bbox_xyxy = (int(cols[0]), y0, int(cols[-1]) + 1, y0 + 600)
    trunk = TrunkMask(mask, bbox_xyxy, float(len(cols)), 600.0, float(mask.mean()))
    truth = f.holes[(f.holes[:, 1] >= y0) & (f.holes[:, 1] < y0 + 600)]
    return trunk, Holes.from_circles(truth[mask[truth[:, 1].astype(int), truth[:, 0].astype(int)]], "truth")


@pytest.mark.slow
@pytest.mark.parametrize("name", MODELS)
def test_shipped_model_finds_the_holes_of_a_held_out_sim_frame(project_root, name):
    sim = pytest.importorskip("sim")
    f = sim.random_frame(500001, state="infested", lighting="overcast")
    trunk, truth = _band(f)
    assert len(truth) >= 5
    det = YoloHoleDetector(YoloConfig(model=project_root / "models" / name))
    found = det(f.rgb, trunk, expected_hole_radius_px(f.camera.fx_px, f.distance_m))
    counts = match_holes(found, truth).counts
    assert counts.precision >= 0.6 and counts.recall >= 0.6, counts


@pytest.mark.slow
def test_shipped_fusion_keeps_only_true_holes_on_a_held_out_sim_frame(project_root):
    """The agreement rule with the shipped model and MSER defaults, as the pipeline builds it
    (holes.detector: fusion): on held-out frames its detections are nearly all true holes."""
    sim = pytest.importorskip("sim")
    from runtime.config import load_config
    from runtime.pipeline import make_detector

    det = make_detector(load_config(None), "fusion")
    assert det.source == "fusion" and det.config.rule == "agree"
    tp = fp = n = 0
    for seed, lighting in ((500001, "direct_sun"), (500004, "overexposed")):
        f = sim.random_frame(seed, state="infested", lighting=lighting)
        trunk, truth = _band(f)
        found = det(f.rgb, trunk, expected_hole_radius_px(f.camera.fx_px, f.distance_m))
        c = match_holes(found, truth).counts
        tp, fp, n = tp + c.tp, fp + c.fp, n + len(truth)
    print("fusion on two held-out frames: tp, fp, true holes", tp, fp, n)
    assert n >= 10 and tp >= 0.4 * n and fp <= max(1, 0.05 * (tp + fp)), (tp, fp, n)
