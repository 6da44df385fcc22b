"""The committed calibration (calib/classifier.yaml) behaves as the design says."""

from __future__ import annotations

import pytest
import yaml

from offline.classifier_evidence import load_evidence
from runtime.config import load_config
from runtime.stages.diagnosis import ClassifierConfig, diagnose, load_classifier
from runtime.stages.tree import TreeEvidence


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


def test_shipped_fits_and_their_evidence_agree(project_root):
    """The service's file holds the fits only; every detector's training trees and held-out rows
    are in the evidence file it names, as many as the fit says it used."""
    cal = project_root / "calib" / "classifier.yaml"
    data = yaml.safe_load(cal.read_text())
    assert (cal.parent / data["evidence"]).is_file()
    evidence = load_evidence(cal, data)
    assert set(evidence) == set(data["detectors"])
    for name, entry in data["detectors"].items():
        assert not {"trees", "evaluation"} & set(entry)
        trees, counts = evidence[name].trees, entry["fitted"]["train_trees"]
        assert (sum(t.state == "healthy" for t in trees), sum(t.state == "infested" for t in trees)) == \
            (counts["healthy"], counts["infested"])
        held = {r["campaign"] for r in evidence[name].evaluation["poisson-gamma"]["per_tree"]}
        assert held == set(entry["fitted"]["heldout_campaigns"])


@pytest.mark.slow
def test_calib_score_scores_the_shipped_fits_unchanged(project_root, tmp_path):
    """`barkscan calib score`: the calibration file as it is, on a labelled campaign it never saw;
    the file is not rewritten, and a detector it has no fit for is one clear line."""
    import hashlib
    import os
    import subprocess
    import sys

    import sim

    camp = sim.write_campaign(tmp_path / "camp", trees=2, frames=1, seed=245, scale=0.5, infested_fraction=0.5)
    cal = project_root / "calib" / "classifier.yaml"
    before = hashlib.sha256(cal.read_bytes()).hexdigest()
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    run = [sys.executable, "-m", "barkscan", "calib", "score", "--heldout", str(camp), "--detector", "mser",
           "--store", str(tmp_path / "frames.sqlite")]
    proc = subprocess.run(run, capture_output=True, text=True, timeout=300, cwd=project_root, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "detector mser, 2 held-out trees, fits unchanged" in proc.stdout
    assert sum(line.startswith("camp ") for line in proc.stdout.splitlines()) == 4  # 2 trees x 2 models
    assert hashlib.sha256(cal.read_bytes()).hexdigest() == before
    other = tmp_path / "other.yaml"
    other.write_text("format: barkscan-classifier\nversion: 1\ndetectors: {}\n")
    cfg = tmp_path / "cfg.yml"
    cfg.write_text(f"intrinsics: {project_root / 'calib' / 'blackfly_s_25mm.yaml'}\n"
                   f"segmentation:\n  model: {project_root / 'models' / 'trunk-lraspp-mnv3.onnx'}\n"
                   f"classifier:\n  calibration: {other}\n")
    proc = subprocess.run([*run, "--config", str(cfg)], capture_output=True, text=True, timeout=300, cwd=project_root,
                          env=env)
    assert proc.returncode != 0 and "detectors.mser: no fit for this detector" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_shipped_fits_are_the_model_that_cannot_invert(project_root):
    """Version 4 (version 3's model, false holes and their hard light in both classes, with each
    detector's density block), every healthy rate at or above the floor of its infested fit; the
    properties themselves are checked on these fits in tests/runtime/stages/test_diagnosis_properties.py."""
    from runtime.stages.diagnosis import CALIBRATION_VERSION, GammaRate, healthy_floor_per_m2

    data = yaml.safe_load((project_root / "calib" / "classifier.yaml").read_text())
    assert data["version"] == CALIBRATION_VERSION == 4
    assert all("density" in entry for entry in data["detectors"].values())
    for name, entry in data["detectors"].items():
        pg = entry["poisson-gamma"]
        floor = healthy_floor_per_m2(GammaRate(pg["infested"]["shape"], pg["infested"]["rate_m2"]))
        assert pg["healthy_floor_per_m2"] == pytest.approx(floor, rel=1e-9), name
        assert pg["healthy"]["mean_per_m2"] >= floor * (1 - 1e-9) and pg["healthy"]["shape"] >= 1.0, name


def test_shipped_held_out_scores_are_reproduced_from_the_evidence(project_root):
    """The held-out trees are stored with their frames' areas and shadow shares: the shipped fits
    scored on them again give the evaluation stored beside them, tree by tree."""
    from calib.fit_classifier import evaluate

    cal = project_root / "calib" / "classifier.yaml"
    data = yaml.safe_load(cal.read_text())
    evidence = load_evidence(cal, data)
    for name, entry in data["detectors"].items():
        held = evidence[name].heldout
        assert len(held) == 80 and all(len(t.frame_shadow) == t.images for t in held), name
        fits = {k: v for k, v in entry.items() if k != "fitted"}
        assert evaluate(fits, held, ClassifierConfig()) == evidence[name].evaluation, name
