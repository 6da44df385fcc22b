"""The density fit (calib/fit_density.py) and the shipped density blocks in calib/classifier.yaml."""

from __future__ import annotations

import pytest
import yaml

from calib.fit_density import coverage, covered_share, fit_density, fit_rate
from offline.classifier_evidence import LabelledTree, load_evidence
from runtime.stages.density import DensityModel, density_from_plain

DETECTORS = ("mser", "yolov7", "fusion")


@pytest.fixture(scope="module")
def shipped(project_root):
    cal = project_root / "calib" / "classifier.yaml"
    data = yaml.safe_load(cal.read_text())
    return data, load_evidence(cal, data)


@pytest.mark.parametrize("detector", DETECTORS)
def test_shipped_fits_cover_the_true_density_of_held_out_infested_trees(shipped, detector):
    """The shipped density fits on the evidence's 40 held-out infested trees (campaigns 221-228,
    not fitted on): the 90 % interval holds the simulator's true density for at least 34 (85 %);
    37-38 at the commit of this change (calib/classifier.yaml, fitted.density_heldout_coverage_90)."""
    data, evidence = shipped
    model = density_from_plain(data["detectors"][detector]["density"], detector)
    cov = coverage(model, evidence[detector].heldout)
    assert cov["all"].endswith("/40")
    assert covered_share(cov) >= 0.85, cov
    assert 0.7 < cov["median_estimate_over_truth"] < 1.4  # unbiased, where hpa is 2-8x low


@pytest.mark.parametrize("detector", DETECTORS)
def test_the_shipped_block_is_what_the_evidence_fits(shipped, detector):
    data, evidence = shipped
    """Refitting from the evidence file, with no detector run, gives the shipped numbers."""
    refit = density_from_plain(fit_density(evidence[detector].trees), "refit")
    assert _close(refit, density_from_plain(data["detectors"][detector]["density"], detector))


def _close(a: DensityModel, b: DensityModel) -> bool:
    return all(abs(getattr(a.rate(c), k) - getattr(b.rate(c), k)) <= 1e-6 * abs(getattr(b.rate(c), k))
               for c in ("soft", "sun") for k in ("recall", "false_per_m2", "shape"))


def _tree(i: int, state: str, holes: int, area: float, density: float) -> LabelledTree:
    return LabelledTree("c", f"t{i}", state, "overcast", density, 4, 4, area, (area,), (0.0,), holes,
                        holes / area)


def test_fit_recovers_the_recall_of_a_known_detector():
    """Trees whose counts are exactly 40 % of their true holes plus none false: recall 0.4, and a
    large shape (the trees agree), up to the half pseudo-hole of the false-hole rate."""
    healthy = [_tree(i, "healthy", 0, 2.0, 0.0) for i in range(10)]
    infested = [_tree(10 + i, "infested", round(0.4 * d * 2.0), 2.0, d) for i, d in enumerate(range(20, 220, 20))]
    rate, seen = fit_rate(healthy, infested)
    assert rate.recall == pytest.approx(0.4, rel=0.02)
    assert rate.false_per_m2 == pytest.approx(0.5 / 20.0)
    assert rate.shape > 50 and seen["infested_trees"] == 10


def test_fit_needs_both_classes():
    from runtime.errors import InputError

    with pytest.raises(InputError, match="needs healthy and infested"):
        fit_rate([], [_tree(0, "infested", 10, 1.0, 30.0)])


def test_the_command_adds_the_blocks_to_a_version_3_file_and_keeps_its_fits(project_root, tmp_path, capsys):
    """``barkscan calib density`` on a copy of the shipped calibration as it was before (version 3,
    no density blocks): the blocks come back from the evidence alone, the classifier fits stay."""
    import argparse
    import shutil

    from calib.cli import add_arguments, run
    from runtime.stages.diagnosis import ClassifierConfig, load_classifier

    shutil.copy(project_root / "calib" / "classifier_evidence.json", tmp_path / "classifier_evidence.json")
    data = yaml.safe_load((project_root / "calib" / "classifier.yaml").read_text())
    data["version"] = 3
    for entry in data["detectors"].values():
        del entry["density"]
    cal = tmp_path / "classifier.yaml"
    cal.write_text(yaml.safe_dump(data, sort_keys=False))
    assert load_classifier(ClassifierConfig(calibration=cal), "yolov7").density is None  # type: ignore[attr-defined]
    p = argparse.ArgumentParser()
    add_arguments(p)
    assert run(p.parse_args(["density", "--calibration", str(cal)])) == 0
    assert "yolov7: soft recall" in capsys.readouterr().out
    new = yaml.safe_load(cal.read_text())
    shipped = yaml.safe_load((project_root / "calib" / "classifier.yaml").read_text())
    assert new["version"] == 4
    for det, entry in new["detectors"].items():
        assert entry["poisson-gamma"] == shipped["detectors"][det]["poisson-gamma"]
        want = density_from_plain(shipped["detectors"][det]["density"], det)
        assert _close(density_from_plain(entry["density"], det), want)
        assert load_classifier(ClassifierConfig(calibration=cal), det).density is not None  # type: ignore[attr-defined]
