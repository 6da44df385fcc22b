"""Re-analysis at scale: `barkscan diagnose A B` serial, with `--jobs 2` (process pool), with
`--engine ray` (a local Ray instance) and after a SIGKILL mid-run give the same report, on tiny
seeded sim campaigns, the shipped trunk model and MSER (fast on half-size frames)."""

from __future__ import annotations

import argparse
import csv
import io
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HAVE_MODELS = (ROOT / "models" / "trunk-lraspp-mnv3.onnx").is_file() and (ROOT / "calib" / "classifier.yaml").is_file()
TIMING = {"debayer_ms", "segment_ms", "quality_ms", "holes_ms", "total_ms"}

needs_models = pytest.mark.skipif(not HAVE_MODELS, reason="needs the shipped trunk model and calib/classifier.yaml")


def _env() -> dict:
    return {**os.environ, "OMP_NUM_THREADS": "1"}


def _diagnose(*args, timeout=120) -> subprocess.CompletedProcess:
    p = subprocess.run([sys.executable, "-m", "barkscan", "diagnose", *map(str, args), "--detector", "mser"],
                       capture_output=True, text=True, timeout=timeout, cwd=ROOT, env=_env())
    assert p.returncode == 0, p.stderr
    return p


def _frames_without_timings(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return [{k: v for k, v in row.items() if k not in TIMING} for row in csv.DictReader(fh)]


@pytest.fixture(scope="module")
def campaigns(tmp_path_factory):
    sim = pytest.importorskip("sim")
    d = tmp_path_factory.mktemp("jobs")
    a = sim.write_campaign(d / "A", trees=2, frames=2, seed=1501, scale=0.5, infested_fraction=0.5)
    b = sim.write_campaign(d / "B", trees=2, frames=1, seed=1502, scale=0.5, infested_fraction=0.5)
    return d, a, b


@pytest.fixture(scope="module")
def serial(campaigns):
    d, a, b = campaigns
    out = d / "serial"
    p = _diagnose(a, b, "--out", out)
    assert "4 trees, 6 frames" in p.stdout and "6 processed, 0 resumed" in p.stdout
    return out


@pytest.mark.slow
@needs_models
def test_serial_report_names_each_campaigns_trees(serial):
    rows = list(csv.DictReader(io.StringIO((serial / "trees.csv").read_text())))
    assert [r["tree_id"] for r in rows] == ["A/tree_00", "A/tree_01", "B/tree_00", "B/tree_01"]
    frames = _frames_without_timings(serial / "frames.csv")
    assert [f["tree_id"] for f in frames] == ["A/tree_00", "A/tree_00", "A/tree_01", "A/tree_01", "B/tree_00",
                                              "B/tree_01"]
    db = sqlite3.connect(serial / "barkscan.sqlite")  # the store keeps the plain ids under each campaign's key
    keys = db.execute("SELECT DISTINCT run_key FROM diagnoses ORDER BY run_key").fetchall()
    assert len(keys) == 2 and keys[0][0].split("|")[0].endswith("/A") and keys[1][0].split("|")[0].endswith("/B")
    assert db.execute("SELECT COUNT(*) FROM frame_files").fetchone()[0] == 6
    db.close()


@pytest.mark.slow
@needs_models
def test_jobs_2_gives_the_serial_report(campaigns, serial):
    d, a, b = campaigns
    out = d / "jobs2"
    p = _diagnose(a, b, "--out", out, "--jobs", "2")
    assert "6 processed, 0 resumed" in p.stdout
    assert (out / "trees.csv").read_bytes() == (serial / "trees.csv").read_bytes()
    assert _frames_without_timings(out / "frames.csv") == _frames_without_timings(serial / "frames.csv")
    p = _diagnose(a, b, "--out", out, "--jobs", "2")  # everything stored: resumed, nothing processed
    assert "0 processed, 6 resumed" in p.stdout
    assert (out / "trees.csv").read_bytes() == (serial / "trees.csv").read_bytes()


@pytest.mark.slow
@needs_models
def test_ray_engine_gives_the_serial_report(campaigns, serial, tmp_path):
    ray = pytest.importorskip("ray", reason="ray is not installed (pip install 'barkscan[ray]')")
    from offline.diagnose import add_arguments, run

    d, a, b = campaigns
    out = tmp_path / "ray"
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        p = argparse.ArgumentParser()
        add_arguments(p)
        args = p.parse_args([str(a), str(b), "--out", str(out), "--detector", "mser", "--engine", "ray"])
        assert run(args) == 0
        assert len({n["NodeID"] for n in ray.nodes()}) == 1  # the test's own local instance was used
    finally:
        ray.shutdown()
    assert (out / "trees.csv").read_bytes() == (serial / "trees.csv").read_bytes()
    assert _frames_without_timings(out / "frames.csv") == _frames_without_timings(serial / "frames.csv")


@pytest.mark.slow
@needs_models
def test_a_killed_jobs_run_resumes_from_the_store(campaigns, serial):
    d, a, b = campaigns
    out = d / "killed"
    db_path = out / "barkscan.sqlite"
    proc = subprocess.Popen([sys.executable, "-m", "barkscan", "diagnose", str(a), str(b), "--out", str(out),
                             "--detector", "mser", "--jobs", "2"], cwd=ROOT, env=_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    trees_at_kill = 0
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                if db_path.exists():
                    db = sqlite3.connect(db_path, timeout=5)
                    trees_at_kill = db.execute("SELECT COUNT(*) FROM diagnoses").fetchone()[0]
                    db.close()
            except sqlite3.OperationalError:  # not created yet
                trees_at_kill = 0
            if trees_at_kill >= 1:
                break
            time.sleep(0.02)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the command and its pool workers, mid-way
        proc.wait()
    assert 1 <= trees_at_kill < 4, f"{trees_at_kill} trees stored when killed (need a kill mid-way)"
    db = sqlite3.connect(db_path)
    frames_kept = db.execute("SELECT COUNT(*) FROM frames").fetchone()[0]
    db.close()
    p = _diagnose(a, b, "--out", out, "--jobs", "2")
    assert f"{6 - frames_kept} processed, {frames_kept} resumed" in p.stdout
    assert (out / "trees.csv").read_bytes() == (serial / "trees.csv").read_bytes()
    assert _frames_without_timings(out / "frames.csv") == _frames_without_timings(serial / "frames.csv")
    db = sqlite3.connect(db_path)
    assert db.execute("SELECT COUNT(*) FROM frames").fetchone()[0] == 6
    assert db.execute("SELECT COUNT(*) FROM diagnoses").fetchone()[0] == 4
    db.close()


def test_workers_share_the_cores_and_keep_the_run_key():
    from offline.diagnose import run_key_for
    from offline.reanalysis import worker_config
    from runtime.config import load_config

    cfg = load_config(None)
    w = worker_config(cfg, 1)
    assert (w.segmentation.threads, w.holes.yolov7.threads, w.holes.mser.threads) == (1, 1, 1)
    assert dict_without_threads(w) == dict_without_threads(cfg)
    assert run_key_for(Path("/x"), cfg, "mser") == run_key_for(Path("/x"), load_config(None), "mser")
    # onboard evidence settings do not change frame results: a re-analysis resumes across them
    ev = load_config(None, {"evidence": {"budget_mb": 5.0}})
    assert run_key_for(Path("/x"), ev, "yolov7") == run_key_for(Path("/x"), cfg, "yolov7")


def dict_without_threads(cfg) -> dict:
    from runtime.configschema import to_plain

    plain = to_plain(cfg)
    for section in (plain["segmentation"], plain["holes"]["yolov7"], plain["holes"]["mser"]):
        section.pop("threads")
    return plain


def test_campaign_labels_stay_unique(tmp_path):
    from offline.diagnose import campaign_labels

    (tmp_path / "x" / "camp").mkdir(parents=True)
    (tmp_path / "y" / "camp").mkdir(parents=True)
    (tmp_path / "z").mkdir()
    labels = campaign_labels([tmp_path / "x" / "camp", tmp_path / "y" / "camp", tmp_path / "z"])
    assert labels == [str(tmp_path / "x" / "camp"), str(tmp_path / "y" / "camp"), "z"]
