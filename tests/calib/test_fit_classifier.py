from __future__ import annotations

import cv2
import numpy as np
import pytest
import yaml

from calib.fit_classifier import (
    at_score,
    auc,
    choose_min_score,
    fit,
    fit_and_evaluate,
    per_tree_table,
    read_calibration,
    score,
    summary,
    write,
)
from offline.classifier_evidence import LabelledTree, load_evidence, read_evidence
from runtime.errors import ConfigError
from runtime.stages.diagnosis import ClassifierConfig, load_classifier


def _trees(seed: int, n: int = 16) -> list[LabelledTree]:
    """Synthetic per-tree evidence: healthy trees carry low-score false positives, infested trees
    add high-score true holes (what the MSER detector does on sunlit bark)."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        state = "infested" if k % 2 else "healthy"
        frames = []
        area = 0.0
        for _ in range(4):
            a = float(rng.uniform(0.2, 0.6))
            area += a
            fp = rng.uniform(0.3, 0.5, rng.poisson(15 * a))
            tp = rng.uniform(0.35, 0.7, rng.poisson(rng.gamma(3, 20) * a)) if state == "infested" else np.zeros(0)
            frames.append(np.concatenate([fp, tp]))
        out.append(LabelledTree(f"c{seed}", f"t{k:02d}", state, "direct_sun" if k % 3 else "overcast", 0.0, 4, 4, area,
                                hole_scores=tuple(frames)))
    return out


def test_auc_and_brier():
    assert auc(np.array([0.9, 0.8, 0.1]), np.array([1, 1, 0])) == 1.0
    assert auc(np.array([0.5, 0.5]), np.array([1, 0])) == 0.5
    assert auc(np.array([0.5]), np.array([1])) is None
    s = score(np.array([1.0, 0.0, 0.5]), np.array([1.0, 0.0, 1.0]), ["infested", "healthy", "unknown"],
              ["infested", "healthy", "infested"])
    assert s["brier"] == pytest.approx(0.25 / 3, abs=1e-5) and s["wrong"] == 0 and s["unknown"] == 1


@pytest.mark.slow
def test_score_cut_is_chosen_where_false_positives_end():
    train = _trees(1, 24)
    cut, losses = choose_min_score(train)
    assert cut >= 0.45 and losses[cut] < losses[0.0]
    counted = at_score(train, 0.5)
    assert all(t.holes == 0 for t in counted if t.state == "healthy")
    assert all(t.hole_scores == () for t in counted)  # counted at the cut: the scores are not carried on


@pytest.mark.slow
def test_fit_evaluate_write_and_load(tmp_path):
    fits, ev, train, test, _ = fit_and_evaluate(_trees(1, 24), _trees(2, 16), ClassifierConfig())
    pg, fn = ev["poisson-gamma"]["all"], ev["folded-normal"]["all"]
    assert pg["auc"] > 0.9 and pg["brier"] < 0.1 and pg["wrong"] == 0
    assert {"auc", "brier", "log_loss", "reliability"} <= set(fn)
    assert "poisson-gamma" in summary(ev)
    table = per_tree_table(ev, "poisson-gamma").splitlines()
    per = ev["poisson-gamma"]["per_tree"]
    assert len(table) == len(per) + 3
    met = sum((r["cm"] >= 0.8) if r["truth"] == "infested" else (r["cm"] <= 0.2) for r in per)
    assert table[-1] == f"aim met by {met} of {len(per)} trees"
    assert sum(line.endswith(" NO") for line in table) == len(per) - met
    out = tmp_path / "classifier.yaml"
    files = write(out, "mser", fits, train, ev, {"test": True})
    write(out, "yolov7", fits, train, None, {"test": True})  # a second detector keeps the first
    data = yaml.safe_load(out.read_text())
    assert set(data["detectors"]) == {"mser", "yolov7"}
    assert data["detectors"]["mser"]["min_hole_score"] == fits["min_hole_score"]
    assert data["evidence"] == "classifier_evidence.json" and files[1] == tmp_path / "classifier_evidence.json"
    assert not {"trees", "evaluation"} & set(data["detectors"]["mser"])  # the fits file holds the fits only
    for f in files[2:]:
        img = cv2.imread(str(f))
        assert img is not None and img.shape[2] == 3 and img.std() > 5
    clf = load_classifier(ClassifierConfig(calibration=out), "mser")
    assert clf.min_hole_score == fits["min_hole_score"]
    evidence = read_evidence(files[1])
    assert set(evidence) == {"mser", "yolov7"} and evidence["mser"].trees == tuple(train)
    assert evidence["mser"].evaluation == ev and evidence["yolov7"].evaluation is None
    with pytest.raises(ConfigError, match="training evidence, not its calibration"):
        load_classifier(ClassifierConfig(calibration=files[1]), "mser")


@pytest.mark.slow
def test_a_calibration_from_before_the_split_is_read_and_split_on_the_next_fit(tmp_path):
    """A single-file calibration (fits with their trees and evaluation inline, version 1) still
    loads; a fit into it moves the other detectors' evidence to the evidence file, numbers kept,
    and leaves their fits (of an older model) out of the version 4 file: a refit brings them back."""
    fits, ev, train, _, _ = fit_and_evaluate(_trees(1, 24), _trees(2, 16), ClassifierConfig())
    old = tmp_path / "classifier.yaml"
    entry = {**fits, "fitted": {"date": "2026-01-01"}, "trees": [t.to_plain() for t in train], "evaluation": ev}
    old.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 1, "detectors": {"yolov7": entry}},
                                  sort_keys=False))
    assert load_classifier(ClassifierConfig(calibration=old), "yolov7").min_hole_score == fits["min_hole_score"]
    assert load_evidence(old)["yolov7"].trees == tuple(train)
    write(old, "mser", fits, train, None, {"test": True})
    detectors, evidence = read_calibration(old)
    assert list(detectors) == ["mser"] and yaml.safe_load(old.read_text())["version"] == 4
    assert evidence["yolov7"].trees == tuple(train) and evidence["yolov7"].evaluation == ev


def test_fit_needs_both_classes():
    from runtime.errors import InputError

    with pytest.raises(InputError, match="need healthy and infested"):
        fit([t for t in at_score(_trees(3), 0.0) if t.state == "healthy"])


@pytest.mark.slow
def test_refit_from_the_evidence_alone(tmp_path, capsys):
    """``python -m calib.fit_classifier --refit``: the fits again from the stored training trees at
    the stored cut, scored on the stored held-out trees (their frames' areas and shadow shares
    kept), with no detector run: the same numbers as the fit that wrote them."""
    from calib.fit_classifier import main, refit
    from runtime.errors import InputError

    fits, ev, train, test, _ = fit_and_evaluate(_trees(1, 24), _trees(2, 16), ClassifierConfig())
    out = tmp_path / "classifier.yaml"
    write(out, "mser", fits, train, ev, {"test": True}, test)
    assert read_evidence(tmp_path / "classifier_evidence.json")["mser"].heldout == tuple(test)
    res = refit(out)["mser"]
    assert res["fits"] == fits and res["evaluation"] == ev and res["test"] == list(test)
    data = yaml.safe_load(out.read_text())
    assert data["version"] == 4 and "from classifier_evidence.json (no detector run)" in \
        data["detectors"]["mser"]["fitted"]["refit"]
    assert data["detectors"]["mser"]["fitted"]["test"] is True  # the fit's record is kept
    assert main(["--refit", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "mser: min_hole_score" in printed and "aim met by" in printed
    with pytest.raises(InputError, match="no training trees for detector 'yolov7' in its evidence \\(have: mser\\)"):
        refit(out, ["yolov7"])
