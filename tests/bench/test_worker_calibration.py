"""The bench reads each hole model's counts with the fit made for that model: the int8 file with
calib/int8/, the default file with the default calibration, an unknown file with the default."""

from __future__ import annotations

import pytest

from bench.worker import calibration_for
from runtime.config import PROJECT_ROOT, load_config
from runtime.stages.diagnosis import fitted_hole_model, load_classifier


@pytest.mark.parametrize("detector", ["yolov7", "fusion"])
def test_each_shipped_hole_model_gets_the_fit_made_with_it(detector):
    default = load_config(None)
    assert calibration_for(default, detector) is None  # the default calibration names the default file
    int8 = load_config(None, overrides={"holes": {"yolov7": {"model": "models/holes-yolov7-tiny-int8.onnx"}}})
    own = calibration_for(int8, detector)
    assert own == str(PROJECT_ROOT / "calib" / "int8" / "classifier.yaml")
    cfg = load_config(None, overrides={"holes": {"yolov7": {"model": "models/holes-yolov7-tiny-int8.onnx"}},
                                       "classifier": {"calibration": own}})
    assert fitted_hole_model(cfg.classifier, detector) == "holes-yolov7-tiny-int8.onnx"
    assert load_classifier(cfg.classifier, detector).min_hole_score > 0


def test_a_model_no_calibration_names_keeps_the_configured_one(tmp_path):
    cfg = load_config(None, overrides={"holes": {"yolov7": {"model": str(tmp_path / "mine.onnx")}}})
    assert calibration_for(cfg, "yolov7") is None
