"""The bench reads each hole model's counts with the fit made for that model: the int8 file with
calib/int8/, the three-head file with calib/tiny/ (but the fusion, whose default file it is, with the
default calibration), the default file with the default calibration, an unknown file with the default."""

from __future__ import annotations

import pytest

from bench.worker import calibration_for
from runtime.config import PROJECT_ROOT, load_config
from runtime.stages.diagnosis import fitted_hole_model, load_classifier


def _running(detector: str, model: str) -> dict:
    """Overrides that make ``detector`` run ``model`` (the fusion has its own key)."""
    key = ("fusion", "yolov7_model") if detector == "fusion" else ("yolov7", "model")
    return {"holes": {key[0]: {key[1]: model}}}


@pytest.mark.parametrize("detector", ["yolov7", "fusion"])
def test_each_shipped_hole_model_gets_the_fit_made_with_it(detector):
    default = load_config(None)
    assert calibration_for(default, detector) is None  # the default calibration names each default file
    int8 = load_config(None, overrides=_running(detector, "models/holes-yolov7-tiny-int8.onnx"))
    own = calibration_for(int8, detector)
    assert own == str(PROJECT_ROOT / "calib" / "int8" / "classifier.yaml")
    cfg = load_config(None, overrides={**_running(detector, "models/holes-yolov7-tiny-int8.onnx"),
                                       "classifier": {"calibration": own}})
    assert fitted_hole_model(cfg.classifier, detector) == "holes-yolov7-tiny-int8.onnx"
    assert load_classifier(cfg.classifier, detector).min_hole_score > 0


def test_a_model_no_calibration_names_keeps_the_configured_one(tmp_path):
    cfg = load_config(None, overrides={"holes": {"yolov7": {"model": str(tmp_path / "mine.onnx")}}})
    assert calibration_for(cfg, "yolov7") is None


def test_the_three_head_and_p3_files_get_their_own_fits():
    three = "models/holes-yolov7-tiny.onnx"
    cfg = load_config(None, overrides=_running("yolov7", three))
    assert calibration_for(cfg, "yolov7") == str(PROJECT_ROOT / "calib" / "tiny" / "classifier.yaml")
    assert calibration_for(load_config(None, overrides=_running("fusion", three)), "fusion") is None
    p3 = load_config(None, overrides=_running("yolov7", "models/holes-yolov7-tiny-p3.onnx"))
    assert calibration_for(p3, "yolov7") == str(PROJECT_ROOT / "calib" / "p3" / "classifier.yaml")
    p3 = load_config(None, overrides=_running("fusion", "models/holes-yolov7-tiny-p3.onnx"))
    assert calibration_for(p3, "fusion") is None  # no shipped fusion fit was made with the P3 file: keep the default
