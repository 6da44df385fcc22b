"""Process tests: the real `barkscan diagnose` command on folders of frames, a real ONNX model,
a real SQLite store."""

from __future__ import annotations

import csv
import json
import os
import sqlite3
import subprocess
import sys

import cv2
import numpy as np
import pytest
import yaml

from offline.report import TREE_EXTRA_COLUMNS
from tests.support.pipeline import trunk_frame

TREES = {"tree_00": 14, "tree_01": 0, "tree_02": 10}  # holes per frame


def barkscan(*args, cwd=None, timeout=120):
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "barkscan", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd, env=env)


@pytest.fixture(scope="module")
def setup(tmp_path_factory, project_root, trunk_model, classifier_file):
    d = tmp_path_factory.mktemp("diag")
    model, calib = trunk_model, classifier_file
    cfg = d / "config.yml"
    cfg.write_text(yaml.safe_dump({
        "intrinsics": str(project_root / "calib" / "blackfly_s_25mm.yaml"),
        "segmentation": {"model": str(model)}, "classifier": {"calibration": str(calib)},
        "holes": {"detector": "mser"}}))  # the drawn dark discs and the test calibration are MSER's
    camp = d / "campaign"
    for t, (tree, n) in enumerate(TREES.items()):
        (camp / tree).mkdir(parents=True)
        rows = ["file,timestamp_s,distance_m,north_m,east_m,down_m,roll_rad,pitch_rad,yaw_rad,lat_deg,lon_deg"]
        for f in range(3):
            rgb, _ = trunk_frame(n, seed=10 * t + f, distance_m=1.0)
            cv2.imwrite(str(camp / tree / f"frame_{f:03d}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
            rows.append(f"frame_{f:03d}.png,{t * 10 + f},1.0,{t * 5},{f},-2,0,0,0,49.05,13.78")
        (camp / tree / "frames.csv").write_text("\n".join(rows) + "\n")
    # bad input in tree_02: a non-image file, an image of the wrong size, a frame with no distance
    (camp / "tree_02" / "notes.txt").write_text("pilot notes")
    cv2.imwrite(str(camp / "tree_02" / "frame_big.png"), np.zeros((480, 640, 3), np.uint8))
    cv2.imwrite(str(camp / "tree_02" / "frame_nodist.png"), cv2.cvtColor(trunk_frame(5, seed=99)[0], cv2.COLOR_RGB2BGR))
    return d, cfg, camp


def _csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.mark.slow
def test_diagnose_writes_report_and_keeps_bad_frames_with_reasons(setup):
    d, cfg, camp = setup
    out = d / "report"
    p = barkscan("diagnose", camp, "--out", out, "--config", cfg)
    assert p.returncode == 0, p.stderr
    assert "\r[" not in p.stderr  # no progress bar when stderr is not a terminal
    lines = p.stdout.splitlines()
    assert "not probabilities" in lines[0]  # the legend: P(inf) is a probability, L(h) and L(i) likelihoods
    assert lines[1].split()[:9] == ["tree", "imgs", "hpa", "true/m2", "[90%]", "P(inf)", "L(h)", "L(i)", "state"]
    with open(out / "trees.csv", newline="") as fh:
        assert fh.readline().startswith("tree_id,images,hpa_per_m2,p_healthy,p_infested,confidence,state,")
    trees = {r["tree_id"]: r for r in _csv(out / "trees.csv")}
    assert trees["tree_00"]["state"] == "infested" and float(trees["tree_00"]["confidence"]) >= 0.8
    assert trees["tree_01"]["state"] == "healthy" and float(trees["tree_01"]["confidence"]) <= 0.2
    assert trees["tree_02"]["state"] == "infested" and trees["tree_02"]["images"] == "3"
    frames = {(r["tree_id"], r["frame_id"]): r for r in _csv(out / "frames.csv")}
    assert len(frames) == 12
    assert frames[("tree_02", "notes.txt")]["reason"] == "not an image file (notes.txt)"
    assert "unexpected image size 640x480" in frames[("tree_02", "frame_big")]["reason"]
    assert "no distance" in frames[("tree_02", "frame_nodist")]["reason"]
    assert 11 <= int(frames[("tree_00", "frame_000")]["n_holes"]) <= 14  # 14 drawn, ~2 px radius
    html = (out / "report.html").read_text()
    assert html.count("data:image/png;base64,") >= 3 and "tree_02" in html and "unexpected image size" in html
    geo = json.loads((out / "trees.geojson").read_text())
    assert {f["properties"]["tree_id"] for f in geo["features"]} == set(TREES)


@pytest.mark.slow
def test_second_run_resumes_and_duplicates_nothing(setup):
    d, cfg, camp = setup
    out = d / "report2"
    assert barkscan("diagnose", camp, "--out", out, "--config", cfg).returncode == 0
    first = (out / "trees.csv").read_text()
    p = barkscan("diagnose", camp, "--out", out, "--config", cfg)
    assert p.returncode == 0 and "0 processed, 12 resumed" in p.stdout
    assert (out / "trees.csv").read_text() == first
    p = barkscan("diagnose", camp, "--out", out, "--config", cfg, "--fresh")
    assert p.returncode == 0 and "12 processed" in p.stdout
    db = sqlite3.connect(out / "barkscan.sqlite")
    assert db.execute("SELECT COUNT(*) FROM frames").fetchone()[0] == 12
    assert db.execute("SELECT COUNT(*) FROM diagnoses").fetchone()[0] == 3
    db.close()


@pytest.mark.slow
def test_killed_run_loses_nothing_and_rerun_completes(setup):
    """Kill `diagnose` after its first frames are stored; the rerun keeps them and finishes."""
    d, cfg, camp = setup
    out = d / "report3"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "barkscan", "diagnose", str(camp), "--out", str(out),
                             "--config", str(cfg)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    db_path = out / "barkscan.sqlite"
    stored = 0
    try:
        for _ in range(600):
            try:
                if db_path.exists():
                    db = sqlite3.connect(db_path, timeout=5)
                    stored = db.execute("SELECT COUNT(*) FROM frames").fetchone()[0]
                    db.close()
            except sqlite3.OperationalError:
                stored = 0
            if stored >= 2 or proc.poll() is not None:
                break
            subprocess.run([sys.executable, "-c", "import time; time.sleep(0.05)"])
        proc.kill()
    finally:
        proc.communicate()
    db = sqlite3.connect(db_path)
    kept = {r[0] for r in db.execute("SELECT tree_id || '/' || frame_id FROM frames")}
    db.close()
    assert len(kept) >= 2
    p = barkscan("diagnose", camp, "--out", out, "--config", cfg)
    assert p.returncode == 0, p.stderr
    db = sqlite3.connect(db_path)
    after = {r[0] for r in db.execute("SELECT tree_id || '/' || frame_id FROM frames")}
    assert kept <= after and len(after) == 12
    assert db.execute("SELECT COUNT(*) FROM frames").fetchone()[0] == 12
    db.close()


@pytest.mark.slow
@pytest.mark.parametrize("case", ["wrong_key", "missing_model", "corrupt_model", "empty_folder", "bad_store"])
def test_bad_input_is_one_clear_line(setup, tmp_path, case):
    d, cfg, camp = setup
    conf = yaml.safe_load(cfg.read_text())
    target, expect = camp, None
    if case == "wrong_key":
        conf["quality"] = {"max_distanse_m": 3}
        expect = ["quality.max_distanse_m", "unknown key", "max_distance_m"]
    elif case == "missing_model":
        conf["segmentation"]["model"] = str(tmp_path / "gone.onnx")
        expect = ["model file not found", "gone.onnx"]
    elif case == "corrupt_model":
        bad = tmp_path / "bad.onnx"
        bad.write_bytes(b"\x08\x07garbage" * 10)
        conf["segmentation"]["model"] = str(bad)
        expect = ["bad.onnx: not a loadable ONNX model"]
    elif case == "empty_folder":
        target = tmp_path / "nothing"
        target.mkdir()
        expect = ["nothing: no images found"]
    elif case == "bad_store":
        conf["store"] = {"path": str(tmp_path / "store.sqlite")}
        (tmp_path / "store.sqlite").write_bytes(b"not sqlite at all" * 64)
        expect = ["store.sqlite: not a usable SQLite result store"]
    c = tmp_path / "c.yml"
    c.write_text(yaml.safe_dump(conf))
    p = barkscan("diagnose", target, "--out", tmp_path / "r", "--config", c)
    assert p.returncode == 2
    err = [line for line in p.stderr.splitlines() if " INFO " not in line]
    assert len(err) == 1 and err[0].startswith("barkscan: error: "), p.stderr
    for e in expect:
        assert e in err[0]
    if case == "wrong_key":
        assert str(c) in err[0]


def test_run_key_changes_only_with_what_the_detector_uses(tmp_path):
    """A stored frame result is reused while nothing it depends on changed: MSER results survive a
    change of YOLOv7's threshold, YOLOv7's survive a change of the fusion's settings."""
    from pathlib import Path

    from offline.diagnose import run_key_for
    from runtime.config import load_config

    root = Path(tmp_path)
    base = load_config(None)

    def key(det, **holes):
        return run_key_for(root, load_config(None, {"holes": holes}) if holes else base, det)

    assert key("mser", yolov7={"conf_threshold": 0.3}) == key("mser")
    assert key("mser", mser={"delta": 3}) != key("mser")
    assert key("yolov7", fusion={"yolov7_low": 0.1}) == key("yolov7")
    assert key("yolov7", yolov7={"conf_threshold": 0.3}) != key("yolov7")
    assert key("fusion", fusion={"yolov7_low": 0.1}) != key("fusion")
    assert key("fusion", mser={"delta": 3}) != key("fusion")
    assert key("mser", detector="yolov7") == key("mser")
    assert len({key("mser"), key("yolov7"), key("fusion")}) == 3


def _tiny_campaign(root, listed, present, positions=True):
    """campaign.json listing ``listed``; one frame (3 holes, distance 1 m) in each of ``present``."""
    root.mkdir(parents=True)
    (root / "campaign.json").write_text(json.dumps({"format": "barkscan-campaign", "trees": list(listed)}))
    for t, tree in enumerate(present):
        (root / tree).mkdir()
        rgb, _ = trunk_frame(3, seed=t, distance_m=1.0)
        cv2.imwrite(str(root / tree / "f0.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        pos = f"{t * 5},0,-2,0,0,0,49.05,13.78" if positions else ",,,,,,,"
        (root / tree / "frames.csv").write_text("file,timestamp_s,distance_m,north_m,east_m,down_m,roll_rad,pitch_rad,"
                                                f"yaw_rad,lat_deg,lon_deg\nf0.png,{t},1.0,{pos}\n")
    return root


def _diagnose_in_process(tmp_path, camp, capsys):
    import argparse

    from offline.diagnose import add_arguments, run
    from tests.support.pipeline import test_config

    cfg = test_config(tmp_path)  # writes the tiny trunk model and the test calibration
    conf = tmp_path / "c.yml"
    conf.write_text(yaml.safe_dump({"segmentation": {"model": str(cfg.segmentation.model)},
                                    "classifier": {"calibration": str(cfg.classifier.calibration)},
                                    "holes": {"detector": "mser"}}))
    p = argparse.ArgumentParser()
    add_arguments(p)
    out = tmp_path / "report"
    assert run(p.parse_args([str(camp), "--out", str(out), "--config", str(conf)])) == 0
    return out, capsys.readouterr().out


def test_a_listed_tree_without_a_folder_is_reported_unknown_with_its_reason(tmp_path, capsys):
    camp = _tiny_campaign(tmp_path / "camp", ["tree_a", "tree_b", "tree_c"], ["tree_a", "tree_c"])
    out, stdout = _diagnose_in_process(tmp_path, camp, capsys)
    with open(out / "trees.csv", newline="") as fh:
        head = fh.readline().strip()
    assert head.startswith("tree_id,images,hpa_per_m2,p_healthy,p_infested,confidence,state,")
    assert head.endswith(",reason")
    rows = {r["tree_id"]: r for r in _csv(out / "trees.csv")}
    assert list(rows) == ["tree_a", "tree_c", "tree_b"]  # the diagnosed trees, then those that could not be
    assert rows["tree_b"] == {"tree_id": "tree_b", "images": "0", "hpa_per_m2": "", "p_healthy": "", "p_infested": "",
                              "confidence": "", "state": "unknown", "reason": "listed in campaign.json, folder missing",
                              **{c: "" for c in TREE_EXTRA_COLUMNS}}
    assert rows["tree_a"]["reason"] == "" and rows["tree_a"]["images"] == "1"
    assert {r["tree_id"] for r in _csv(out / "frames.csv")} == {"tree_a", "tree_c"}
    html = (out / "report.html").read_text()
    assert "tree_b" in html and "unknown: listed in campaign.json, folder missing" in html
    geo = json.loads((out / "trees.geojson").read_text())
    assert {f["properties"]["tree_id"] for f in geo["features"]} == {"tree_a", "tree_c"}  # no position: no point
    line = next(ln for ln in stdout.splitlines() if ln.startswith("tree_b"))
    assert line.split()[:2] == ["tree_b", "0"] and line.endswith("unknown: listed in campaign.json, folder missing")
    assert "2 trees (and 1 listed but missing, see trees.csv)" in stdout


def test_without_missing_trees_the_report_keeps_its_columns(tmp_path, capsys):
    camp = _tiny_campaign(tmp_path / "camp", ["tree_a"], ["tree_a"], positions=False)
    out, stdout = _diagnose_in_process(tmp_path, camp, capsys)
    with open(out / "trees.csv", newline="") as fh:
        head = fh.readline().strip()
    assert head.startswith("tree_id,images,hpa_per_m2,p_healthy,p_infested,confidence,state,") and "reason" not in head
    assert not (out / "trees.geojson").exists() and "listed but missing" not in stdout


def test_report_writers_take_missing_trees_alone(tmp_path):
    """A campaign whose diagnosed trees are none at all still writes every file (no crash on empties)."""
    from offline.report import format_table, write_geojson, write_html, write_trees_csv

    missing = {"tree_x": "listed in campaign.json, folder missing"}
    write_trees_csv(tmp_path / "t.csv", [], missing)
    assert _csv(tmp_path / "t.csv") == [{"tree_id": "tree_x", "images": "0", "hpa_per_m2": "", "p_healthy": "",
                                         "p_infested": "", "confidence": "", "state": "unknown",
                                         "reason": "listed in campaign.json, folder missing",
                                         **{c: "" for c in TREE_EXTRA_COLUMNS}}]
    write_html(tmp_path / "r.html", [], {}, {}, [], {"campaign": "x"}, missing)
    assert "tree_x" in (tmp_path / "r.html").read_text()
    assert write_geojson(tmp_path / "t.geojson", []) is False
    assert format_table([], missing).splitlines()[-1].startswith("tree_x")
