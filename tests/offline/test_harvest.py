"""`barkscan harvest`: the ranking (scores near the cut, trees near CM 0.5, YOLOv7/MSER disagreement),
the exported task's structure (Label Studio tasks with predictions, COCO), bad input. Real SQLite
stores, real image folders, the real evidence writer, the real pipeline for the disagreement check."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from offline.harvest import Candidate, hole_uncertainty, rank, tree_uncertainty
from runtime.edges.store import Store
from runtime.records import Frame, FrameResult, Holes, TreeDiagnosis
from tests.support.pipeline import trunk_frame

ROOT = Path(__file__).resolve().parents[2]
CUT = 0.7


# ----------------------------------------------------------------------------- the ranking
@given(st.floats(0, 1), st.floats(0, 1), st.floats(0.01, 0.5), st.floats(0, 1))
def test_a_score_nearer_the_cut_never_ranks_lower(a, b, band, cut):
    ua, ub = hole_uncertainty(a, cut, band), hole_uncertainty(b, cut, band)
    assert 0.0 <= ua <= 1.0 and 0.0 <= ub <= 1.0
    if abs(a - cut) < abs(b - cut):
        assert ua >= ub
    assert hole_uncertainty(cut, cut, band) == 1.0


@given(st.floats(0, 1), st.floats(0, 1))
def test_a_tree_nearer_cm_half_never_ranks_lower(a, b):
    if abs(a - 0.5) < abs(b - 0.5):
        assert tree_uncertainty(a) >= tree_uncertainty(b)
    assert tree_uncertainty(0.5) == 1.0 and tree_uncertainty(0.0) == tree_uncertainty(1.0) == 0.0


@given(st.lists(st.tuples(st.sampled_from(["t0", "t1"]), st.sampled_from(["f0", "f1"]), st.integers(0, 5),
                          st.floats(0, 1)), max_size=12))
def test_rank_is_a_deterministic_order_by_priority(items):
    cands = [Candidate("hole", "k", t, f, str(i), p) for t, f, i, p in items]
    ranked = rank(cands)
    assert rank(list(reversed(cands))) == ranked  # input order does not matter
    assert [c.priority for c in ranked] == sorted((c.priority for c in ranked), reverse=True)
    assert len({c.key for c in ranked}) == len(ranked)  # one item per hole, the highest priority kept
    for c in ranked:
        assert c.priority == max(p for t, f, i, p in items if (t, f, str(i)) == (c.tree_id, c.frame_id, c.hole))


# ----------------------------------------------------------------------------- a crafted store
def _result(tree: str, frame: str, xy, scores, t: float, bbox=(128, 0, 384, 612), usable=True) -> FrameResult:
    xy = np.asarray(xy, np.float32).reshape(-1, 2)
    holes = Holes(xy, np.full(len(xy), 2.5, np.float32), np.asarray(scores, np.float32), "yolov7")
    return FrameResult(frame_id=frame, tree_id=tree, capture_time_s=t, usable=usable, reason=None if usable else "x",
                       distance_m=1.0, trunk_width_px=256.0, trunk_height_px=612.0, area_m2=0.4, n_holes=len(xy),
                       hpa_per_m2=len(xy) / 0.4, holes=holes, detector="yolov7", trunk_bbox_xyxy=bbox)


def _diag(tree: str, cm: float) -> TreeDiagnosis:
    return TreeDiagnosis(tree, 1, 1, 1, 0.4, 2.5, 0.1, 0.1, cm, "unknown", "poisson-gamma", "yolov7")


@pytest.fixture
def crafted(tmp_path):
    """A campaign folder of three trees (one image each) and a store as `diagnose` leaves it, with
    the holes' scores chosen: tree_a's four holes at 0.70 (the cut), 0.62, 0.95 and 0.30; tree_b
    (CM 0.5) one at 0.99; tree_c (CM 0.99) one at 0.98."""
    camp = tmp_path / "camp"
    scores = {"tree_a": [0.70, 0.62, 0.95, 0.30], "tree_b": [0.99], "tree_c": [0.98]}
    key = f"{camp.resolve()}|yolov7|0123456789ab"
    store = Store.open(tmp_path / "barkscan.sqlite")
    xys = {}
    for n, (tree, s) in enumerate(scores.items()):
        rgb, xy = trunk_frame(len(s), seed=n, distance_m=0.6)
        (camp / tree).mkdir(parents=True)
        cv2.imwrite(str(camp / tree / "f0.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        xys[tree] = xy
        store.record_frame(key, _result(tree, "f0", xy, s, float(n)))
    store.record_diagnosis(_diag("tree_a", 0.999), key)
    store.record_diagnosis(_diag("tree_b", 0.5), key)
    store.record_diagnosis(_diag("tree_c", 0.99), key)
    store.close()
    return tmp_path, camp, xys


def _harvest(*args) -> int:
    from barkscan.cli import main

    return main(["harvest", *map(str, args)])


def _rows(out: Path) -> list[dict]:
    with open(out / "harvest.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_items_near_the_cut_and_near_cm_half_rank_first(crafted, capsys):
    d, camp, xys = crafted
    out = d / "task"
    assert _harvest(d / "barkscan.sqlite", "--out", out, "--cut", CUT, "--recheck", 0) == 0
    rows = _rows(out)
    got = [(r["kind"], r["tree_id"], r["hole"]) for r in rows]
    # tree_b (CM 0.5: priority 1), the hole at the cut (1), the one at 0.62 (0.47); 0.95 and 0.30 are
    # more than the band (0.15) from the cut, tree_a and tree_c are sure (CM 0.999, 0.99)
    assert got == [("frame", "tree_b", ""), ("hole", "tree_a", "0"), ("hole", "tree_a", "1")]
    assert [float(r["priority"]) for r in rows] == pytest.approx([1.0, 1.0, 1 - 0.08 / 0.15], abs=1e-3)
    assert rows[0]["reasons"] == "tree CM 0.500 near 0.5" and float(rows[0]["cm"]) == 0.5
    assert rows[1]["reasons"] == "hole score 0.700 near the counting cut 0.70"
    assert all(r["pixels_from"] == str(camp.resolve() / r["tree_id"] / "f0.png") for r in rows)
    assert [r["rank"] for r in rows] == ["1", "2", "3"]
    assert "3 items (1 frames, 2 hole crops)" in capsys.readouterr().out
    assert _harvest(d / "barkscan.sqlite", "--out", d / "task2", "--cut", CUT, "--recheck", 0, "--budget", 2) == 0
    assert [(r["kind"], r["tree_id"], r["hole"]) for r in _rows(d / "task2")] == got[:2]


def test_the_task_is_valid_label_studio_and_coco(crafted):
    d, camp, xys = crafted
    out = d / "task"
    assert _harvest(d / "barkscan.sqlite", "--out", out, "--cut", CUT, "--recheck", 0,
                    "--url-prefix", "/data/local-files/?d=task/") == 0
    rows = _rows(out)
    # Label Studio: a list of tasks; data.image a URL; predictions of RectangleLabels fitting label_config.xml
    view = ET.fromstring((out / "label_config.xml").read_text())
    image, labels = view.find("Image"), view.find("RectangleLabels")
    assert image is not None and labels is not None and labels.get("toName") == image.get("name")
    names = {lab.get("value") for lab in labels.findall("Label")}
    tasks = json.loads((out / "tasks.json").read_text())
    assert isinstance(tasks, list) and len(tasks) == len(rows)
    for task, row in zip(tasks, rows):
        assert task["data"][image.get("value").lstrip("$")] == "/data/local-files/?d=task/" + row["image"]
        assert (out / row["image"]).is_file() and task["data"]["reasons"] == row["reasons"]
        h, w = cv2.imread(str(out / row["image"])).shape[:2]
        (pred,) = task["predictions"]
        assert pred["result"], "every item carries the models' holes"
        for res in pred["result"]:
            assert res["type"] == "rectanglelabels" and res["from_name"] == labels.get("name")
            assert res["to_name"] == image.get("name") and set(res["value"]["rectanglelabels"]) <= names
            assert (res["original_width"], res["original_height"]) == (w, h)
            v = res["value"]
            assert 0 <= v["x"] and 0 <= v["y"]
            assert v["x"] + v["width"] <= 100 + 1e-6 and v["y"] + v["height"] <= 100 + 1e-6
    # the hole crop's box is on the hole: the crop is centred on it (away from the frame's edges)
    hole_task = tasks[1]
    x0, y0 = xys["tree_a"][0]
    v = next(r["value"] for r in hole_task["predictions"][0]["result"] if abs(r["score"] - CUT) < 1e-4)
    cx, cy = (v["x"] + v["width"] / 2) / 100 * 96, (v["y"] + v["height"] / 2) / 100 * 96
    assert abs(cx - 48) <= 1 and abs(cy - 48) <= 1, (cx, cy, x0, y0)
    # COCO as CVAT imports it: annotations/instances_default.json beside images/
    coco = json.loads((out / "annotations" / "instances_default.json").read_text())
    assert coco["categories"] == [{"id": 1, "name": "hole", "supercategory": ""}]
    ids = {im["id"] for im in coco["images"]}
    assert len(ids) == len(coco["images"]) == len(rows)
    for im in coco["images"]:
        h, w = cv2.imread(str(out / "images" / im["file_name"])).shape[:2]
        assert (im["width"], im["height"]) == (w, h)
    assert len({a["id"] for a in coco["annotations"]}) == len(coco["annotations"]) > 0
    for a in coco["annotations"]:
        im = next(i for i in coco["images"] if i["id"] == a["image_id"])
        x, y, bw, bh = a["bbox"]
        assert a["category_id"] == 1 and a["iscrowd"] == 0 and bw > 0 and bh > 0
        assert x >= 0 and y >= 0 and x + bw <= im["width"] + 1e-6 and y + bh <= im["height"] + 1e-6
    coco_api = pytest.importorskip("pycocotools.coco", reason="pycocotools is not installed (test extra)")
    api = coco_api.COCO(str(out / "annotations" / "instances_default.json"))
    assert sorted(api.getImgIds()) == sorted(ids) and len(api.getAnnIds()) == len(coco["annotations"])


def test_a_missing_image_is_skipped_and_the_next_item_takes_its_place(crafted, caplog):
    d, camp, _ = crafted
    (camp / "tree_b" / "f0.png").unlink()
    out = d / "task"
    assert _harvest(d / "barkscan.sqlite", "--out", out, "--cut", CUT, "--recheck", 0, "--budget", 2) == 0
    assert [(r["kind"], r["tree_id"], r["hole"]) for r in _rows(out)] == [("hole", "tree_a", "0"),
                                                                          ("hole", "tree_a", "1")]
    assert any("tree_b/f0: frame item skipped" in m and "image not found" in m for m in caplog.messages)


def test_bad_input_is_one_clear_line(crafted, tmp_path, capsys):
    d, camp, _ = crafted
    assert _harvest(tmp_path / "nope.sqlite", "--out", tmp_path / "o") == 2
    assert capsys.readouterr().err.strip() == f"barkscan: error: {tmp_path / 'nope.sqlite'}: no such store file"
    Store.open(tmp_path / "empty.sqlite").close()
    assert _harvest(tmp_path / "empty.sqlite", "--out", tmp_path / "o") == 2
    assert "empty.sqlite: no frame results stored: nothing to harvest" in capsys.readouterr().err
    for tree in ("tree_a", "tree_b", "tree_c"):
        (camp / tree / "f0.png").unlink()
    assert _harvest(d / "barkscan.sqlite", "--out", tmp_path / "o", "--cut", CUT, "--recheck", 0) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("barkscan:")]
    assert len(err) == 1 and "nothing to harvest (3 candidates, none with pixels)" in err[0]
    assert f"{camp.resolve() / 'tree_b' / 'f0'}.*: image not found ({camp.resolve()}: no images found" in err[0]
    p = subprocess.run([sys.executable, "-m", "barkscan", "harvest", str(d / "barkscan.sqlite"), "--out",
                        str(tmp_path / "o"), "--budget", "0"], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and "--budget: must be >= 1, got 0" in p.stderr


def test_a_flight_store_harvests_its_evidence_crops(tmp_path):
    """A flight store has no image folders: hole items come from the counted holes' patches, the
    others and the frames from the trunk crops, scaled as the writer scaled them."""
    from runtime.edges.evidence import EvidenceConfig, EvidenceWriter

    store = Store.open(tmp_path / "flight.sqlite")
    rgb, xy = trunk_frame(3, seed=5, distance_m=0.6)
    frame = Frame("f7", "tree_9", rgb, "RGB8", 1.0, distance_m=1.0)
    r = _result("tree_9", "f7", xy, [0.72, 0.64, 0.99], 1.0, bbox=(128, 0, 384, 612))
    store.record_frame("flight-1", r)
    store.record_diagnosis(_diag("tree_9", 0.55), "flight-1")
    writer = EvidenceWriter(EvidenceConfig(trunk_crop_max_side_px=306), store, min_hole_score=CUT)
    assert writer.record("flight-1", frame, r, 0, 1) >= 3  # the trunk crop, the holes at 0.72 and 0.99
    store.close()
    out = tmp_path / "task"
    assert _harvest(tmp_path / "flight.sqlite", "--out", out, "--cut", CUT) == 0
    rows = {(r["kind"], r["hole"]): r for r in _rows(out)}
    assert set(rows) == {("frame", ""), ("hole", "0"), ("hole", "1")}
    ev = tmp_path / "evidence"
    assert rows[("hole", "0")]["pixels_from"].endswith("f7-hole0.png")  # counted: its own patch
    assert rows[("hole", "1")]["pixels_from"].endswith("f7-trunk.jpg")  # below the cut: cut from the trunk crop
    assert rows[("frame", "")]["pixels_from"].startswith(str(ev))
    tasks = {t["data"]["hole"]: t for t in json.loads((out / "tasks.json").read_text())}
    for hole in ("0", "1"):  # each crop's prediction lies on its hole
        t = tasks[hole]
        w, h = t["predictions"][0]["result"][0]["original_width"], t["predictions"][0]["result"][0]["original_height"]
        centres = [((v["x"] + v["width"] / 2) * w / 100, (v["y"] + v["height"] / 2) * h / 100)
                   for v in (res["value"] for res in t["predictions"][0]["result"])]
        assert min(abs(cx - w / 2) + abs(cy - h / 2) for cx, cy in centres) <= 2, (hole, centres, w, h)


# ----------------------------------------------------------------------------- a real diagnose store
HAVE_MODELS = (ROOT / "models" / "trunk-lraspp-mnv3.onnx").is_file() and \
    (ROOT / "models" / "holes-yolov7-tiny.onnx").is_file() and (ROOT / "calib" / "classifier.yaml").is_file()


@pytest.mark.slow
@pytest.mark.skipif(not HAVE_MODELS, reason="needs the shipped models and calib/classifier.yaml")
def test_harvest_of_a_diagnose_store_finds_where_the_detectors_disagree(tmp_path):
    """An MSER diagnose store; harvest re-runs YOLOv7 on the frame ranked highest (a YOLOv7 or
    fusion store gets MSER re-run: the same code with the detectors swapped; YOLOv7 is the slow one
    on half-size frames, so it is the one re-run here, on one frame)."""
    sim = pytest.importorskip("sim")
    camp = sim.write_campaign(tmp_path / "camp", trees=2, frames=2, seed=3, scale=0.5, infested_fraction=0.5)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    p = subprocess.run([sys.executable, "-m", "barkscan", "diagnose", str(camp), "--out", str(tmp_path / "rep"),
                        "--detector", "mser"], capture_output=True, text=True, cwd=ROOT, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    out = tmp_path / "task"
    p = subprocess.run([sys.executable, "-m", "barkscan", "harvest", str(tmp_path / "rep" / "barkscan.sqlite"),
                        "--out", str(out), "--budget", "40", "--recheck", "1"], capture_output=True, text=True,
                       cwd=ROOT, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "1 frames re-checked by the other detector" in p.stdout
    rows = _rows(out)
    truth = json.loads((camp / "truth" / "trees.json").read_text())
    assert {r["tree_id"] for r in rows} <= {t["tree_id"] for t in truth["trees"]}
    lone = [r for r in rows if "only (score" in r["reasons"]]
    assert lone and any("MSER and YOLOv7 disagree on" in r["reasons"] for r in rows if r["kind"] == "frame")
    assert all(float(r["priority"]) >= 0.5 for r in lone)
    assert len({(r["tree_id"], r["frame_id"]) for r in rows if r["disagreement"]}) == 1
    assert [float(r["priority"]) for r in rows] == sorted((float(r["priority"]) for r in rows), reverse=True)
    cut = float(rows[0]["cut"])  # the shipped calibration's MSER cut
    near = [r for r in rows if r["kind"] == "hole" and "near the counting cut" in r["reasons"]]
    assert near and all(abs(float(r["score"]) - cut) <= 0.15 + 1e-9 for r in near)
    # the image files as diagnose recorded them (table frame_files)
    assert all(r["pixels_from"] == str((camp / r["tree_id"] / f"{r['frame_id']}.png").resolve()) for r in rows)
    coco = json.loads((out / "annotations" / "instances_default.json").read_text())
    # each pre-annotation names the detector that found it: MSER's (the store's) and those only the re-run
    # YOLOv7 found, when it found any on the re-checked frame
    yolo_only = any("found by YOLOv7 only" in r["reasons"] for r in rows)
    assert {a["attributes"]["detector"] for a in coco["annotations"]} == {"mser"} | ({"yolov7"} if yolo_only else set())
