"""Process test: `barkscan diagnose` with the shipped models on a seeded sim campaign, trees.csv
checked against the simulator's truth (which the diagnosis never reads)."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = [f for f in sorted(os.listdir(os.path.join(ROOT, "models")))
          if f.startswith("trunk-") and f.endswith(".onnx")] if os.path.isdir(os.path.join(ROOT, "models")) else []

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not MODELS or not os.path.isfile(os.path.join(ROOT, "calib", "classifier.yaml")),
                       reason="needs the shipped trunk model (models/trunk-*.onnx) and calib/classifier.yaml"),
]

SEED, TREES, FRAMES = 4242, 4, 2


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    sim = pytest.importorskip("sim")
    out = tmp_path_factory.mktemp("simcamp") / "campaign"
    sim.write_campaign(out, trees=TREES, frames=FRAMES, seed=SEED, infested_fraction=0.5)
    return out


def test_diagnose_sim_campaign_matches_truth(campaign, tmp_path):
    report = tmp_path / "report"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    p = subprocess.run([sys.executable, "-m", "barkscan", "diagnose", str(campaign), "--out", str(report)],
                       capture_output=True, text=True, timeout=600, cwd=ROOT, env=env)
    assert p.returncode == 0, p.stderr
    truth = {t["tree_id"]: t for t in json.loads((campaign / "truth" / "trees.json").read_text())["trees"]}
    with open(report / "trees.csv", newline="") as fh:
        rows = {r["tree_id"]: r for r in csv.DictReader(fh)}
    assert set(rows) == set(truth)
    for tree_id, r in rows.items():
        assert 0 < int(r["images"]) <= FRAMES, r
        assert r["state"] in ("healthy", "infested", "unknown")
        assert r["state"] in (truth[tree_id]["state"], "unknown"), (tree_id, r, truth[tree_id])
    decided = [r for r in rows.values() if r["state"] != "unknown"]
    assert len(decided) >= TREES // 2
    assert (report / "report.html").stat().st_size > 10_000 and (report / "trees.geojson").is_file()
