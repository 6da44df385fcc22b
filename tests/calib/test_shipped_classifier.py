"""The committed calibration (calib/classifier.yaml) behaves as the design says."""

from __future__ import annotations

import pytest

from runtime.config import load_config
from runtime.diagnosis import ClassifierConfig, diagnose, load_classifier
from runtime.tree import TreeEvidence


@pytest.fixture(scope="module")
def cfg(project_root):
    if not (project_root / "calib" / "classifier.yaml").is_file():
        pytest.fail("calib/classifier.yaml is missing: run barkscan calib classifier (see calib/fit_classifier.py)")
    return load_config(None).classifier


def ev(holes, area):
    return TreeEvidence("t", 4, 4, holes, area, holes / area, (), "mser", None)


def test_default_is_the_area_aware_model(cfg):
    assert cfg.kind == "poisson-gamma"
    assert load_classifier(cfg, "mser").name == "poisson-gamma"


def test_area_aware_unknown_on_a_glimpse_healthy_on_much_clean_bark(cfg):
    pg = load_classifier(cfg, "mser")
    glimpse, clean = diagnose(ev(0, 0.05), pg, cfg), diagnose(ev(0, 2.0), pg, cfg)
    assert glimpse.state == "unknown" and 0.2 < glimpse.confidence < 0.8
    assert clean.state == "healthy" and clean.confidence <= 0.2
    assert diagnose(ev(60, 1.0), pg, cfg).state == "infested"


def test_thesis_model_cannot_tell_a_glimpse_from_much_bark(cfg):
    import dataclasses

    fn_cfg = dataclasses.replace(cfg, kind="folded-normal")
    fn = load_classifier(fn_cfg, "mser")
    a, b = fn(ev(0, 0.05)), fn(ev(0, 2.0))
    assert a.confidence == pytest.approx(b.confidence)
    assert isinstance(fn_cfg, ClassifierConfig)
