"""A classifier fit names the hole model it was made with (and since 2026-12-25 the digests of the
hole and trunk model files); a pipeline running another hole model, or other weights under the same
name, with that fit warns once, naming both (its counting cut and false-hole rates belong to the
other model)."""

from __future__ import annotations

import dataclasses
import logging
import shutil
from pathlib import Path

import pytest
import yaml

pytest.importorskip("onnx")
from runtime.inference import contract  # noqa: E402
from runtime.pipeline import Pipeline  # noqa: E402
from runtime.stages.diagnosis import fitted_hole_model, fitted_record  # noqa: E402
from tests.runtime.stages.holes.test_yolo_detector import HOLE, dark_square_detector  # noqa: E402
from tests.support.pipeline import test_config, write_classifier  # noqa: E402


def _calibration(path, hole_model):
    write_classifier(path, detectors=("mser", "yolov7", "fusion"))
    data = yaml.safe_load(path.read_text())
    if hole_model:
        for d in ("yolov7", "fusion"):
            data["detectors"][d]["fitted"] = {"detector": d, "hole_model": hole_model}
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.fixture
def setup(tmp_path, monkeypatch):
    monkeypatch.setattr(contract, "_WARNED", set())  # warn_once remembers files per process
    model = dark_square_detector(tmp_path / "squares.onnx")

    def cfg(hole_model):
        calib = _calibration(tmp_path / f"classifier-{hole_model}.yaml", hole_model)
        return test_config(tmp_path, classifier={"calibration": str(calib)},
                           holes={"yolov7": {"model": str(model), "model_hole_px": HOLE}})
    return cfg


@pytest.mark.parametrize("detector", ["yolov7", "fusion"])
def test_a_fit_made_with_another_hole_model_warns_naming_both(setup, caplog, detector):
    cfg = setup("holes-yolov7-tiny.onnx")
    assert fitted_hole_model(cfg.classifier, detector) == "holes-yolov7-tiny.onnx"
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(cfg, detector)
        Pipeline.from_config(cfg, detector)
    warned = [r.getMessage() for r in caplog.records if "was fitted with the hole model" in r.getMessage()]
    assert len(warned) == 1
    assert "holes-yolov7-tiny.onnx" in warned[0] and "squares.onnx" in warned[0]
    assert f"--detector {detector}" in warned[0]


@pytest.mark.parametrize("hole_model", ["squares.onnx", None])
def test_the_same_model_or_a_fit_that_names_none_is_quiet(setup, caplog, hole_model):
    cfg = setup(hole_model)
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(cfg, "yolov7")
        Pipeline.from_config(cfg, "mser")
    assert not [r for r in caplog.records if "was fitted with the hole model" in r.getMessage()]


def test_the_shipped_fits_name_the_shipped_hole_model(project_root):
    from runtime.config import load_config

    cfg = load_config(None)
    assert fitted_hole_model(cfg.classifier, "yolov7") == "holes-yolov7-tiny-p3-int8.onnx"
    assert fitted_hole_model(cfg.classifier, "fusion") == "holes-yolov7-tiny.onnx"  # holes.fusion.yolov7_model
    assert fitted_hole_model(cfg.classifier, "mser") is None


def test_the_fusions_own_file_is_the_one_checked(setup, caplog, tmp_path):
    """With holes.fusion.yolov7_model set, the fusion runs that file, and its fit is checked against it."""
    own = tmp_path / "fusion-own.onnx"
    shutil.copy(tmp_path / "squares.onnx", own)
    cfg = setup("fusion-own.onnx")
    cfg_own = dataclasses.replace(cfg, holes=dataclasses.replace(
        cfg.holes, fusion=dataclasses.replace(cfg.holes.fusion, yolov7_model=own)))
    assert cfg_own.holes.yolo_model("fusion") == own and cfg_own.holes.yolo_model("yolov7") != own
    with caplog.at_level(logging.WARNING):
        pipe = Pipeline.from_config(cfg_own, "fusion")
    assert not [r for r in caplog.records if "was fitted with the hole model" in r.getMessage()]
    assert pipe.detector.yolo.config.model == own
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(cfg_own, "yolov7")  # the yolov7 detector runs squares.onnx: the fit names another
    warned = [r.getMessage() for r in caplog.records if "was fitted with the hole model" in r.getMessage()]
    assert len(warned) == 1 and "holes.yolov7.model is squares.onnx" in warned[0]


def _with_digests(cfg, tmp_path, hole_sha: str, seg_sha: str):
    path = tmp_path / f"classifier-sha-{hole_sha[:4]}-{seg_sha[:4]}.yaml"
    data = yaml.safe_load(Path(cfg.classifier.calibration).read_text())
    for d in ("yolov7", "fusion", "mser"):
        data["detectors"][d]["fitted"] = {"detector": d, "hole_model": "squares.onnx",
                                          "hole_model_sha256": hole_sha, "segmentation_model_sha256": seg_sha}
    path.write_text(yaml.safe_dump(data))
    return dataclasses.replace(cfg, classifier=dataclasses.replace(cfg.classifier, calibration=path))


def test_other_weights_under_the_same_name_warn_for_the_hole_and_the_trunk_model(setup, caplog, tmp_path):
    base = setup("squares.onnx")
    hole_sha = contract.file_sha256(base.holes.yolov7.model)
    seg_sha = contract.file_sha256(base.segmentation.model)
    assert len(hole_sha) == 64 and hole_sha != seg_sha
    same = _with_digests(base, tmp_path, hole_sha, seg_sha)
    assert fitted_record(same.classifier, "yolov7")["segmentation_model_sha256"] == seg_sha
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(same, "yolov7")
    assert not [r for r in caplog.records if "fitted with" in r.getMessage()]  # the very files: quiet

    other_seg = _with_digests(base, tmp_path, hole_sha, "0" * 64)
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(other_seg, "yolov7")
        Pipeline.from_config(other_seg, "yolov7")
    warned = [r.getMessage() for r in caplog.records if "another trunk model" in r.getMessage()]
    assert len(warned) == 1 and "segmentation.model" in warned[0] and "000000000000" in warned[0]
    assert seg_sha[:12] in warned[0] and "--detector yolov7" in warned[0]
    # MSER runs no YOLOv7 file, but its fit still depends on the trunk
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(other_seg, "mser")
    assert len([r for r in caplog.records if "another trunk model" in r.getMessage()]) == 2

    caplog.clear()
    other_hole = _with_digests(base, tmp_path, "f" * 64, seg_sha)
    with caplog.at_level(logging.WARNING):
        Pipeline.from_config(other_hole, "yolov7")
    warned = [r.getMessage() for r in caplog.records if "fitted with other weights" in r.getMessage()]
    assert len(warned) == 1 and "holes.yolov7.model" in warned[0] and hole_sha[:12] in warned[0]
    assert not [r for r in caplog.records if "another trunk model" in r.getMessage()]


def test_file_sha256_is_the_files_digest_and_follows_a_rewrite(tmp_path):
    import hashlib
    import os

    f = tmp_path / "m.onnx"
    f.write_bytes(b"weights one")
    assert contract.file_sha256(f) == hashlib.sha256(b"weights one").hexdigest()
    f.write_bytes(b"weights two, longer")
    os.utime(f, ns=(1, 2))  # a new mtime (and size): not the remembered digest
    assert contract.file_sha256(f) == hashlib.sha256(b"weights two, longer").hexdigest()


@pytest.mark.parametrize("calibration", ["classifier.yaml", "p3/classifier.yaml", "tiny/classifier.yaml",
                                         "int8/classifier.yaml"])
def test_every_shipped_fit_was_made_with_the_shipped_files_byte_for_byte(project_root, calibration):
    """A model retrained under its old name without refitting every calibration fails here."""
    from runtime.stages.diagnosis import ClassifierConfig

    cfg = ClassifierConfig(calibration=project_root / "calib" / calibration)
    trunk = contract.file_sha256(project_root / "models" / "trunk-lraspp-mnv3.onnx")
    for detector in ("mser", "yolov7", "fusion"):
        fitted = fitted_record(cfg, detector)
        assert fitted.get("segmentation_model") == "trunk-lraspp-mnv3.onnx", detector
        assert fitted.get("segmentation_model_sha256") == trunk, f"{calibration} {detector}: refit with the trunk"
        if detector != "mser":
            hole = project_root / "models" / fitted["hole_model"]
            assert fitted.get("hole_model_sha256") == contract.file_sha256(hole), f"{calibration} {detector}"
