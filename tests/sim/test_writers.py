"""Campaign, COCO and YOLO layouts: written, then parsed back and checked against the renders."""

from __future__ import annotations

import csv
import json

import cv2
import numpy as np
import pytest

from sim import random_frame, write_campaign, write_hole_dataset, write_segmentation_dataset
from sim.campaign import SIDECAR_FIELDS
from sim.datasets import mask_polygons, segmentation_frames


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    out = tmp_path_factory.mktemp("campaign")
    return write_campaign(out, trees=6, frames=2, seed=3, scale=0.1)


def test_campaign_layout(campaign):
    meta = json.loads((campaign / "campaign.json").read_text())
    assert meta["format"] == "barkscan-campaign" and meta["version"] == 1 and meta["seed"] == 3
    assert meta["pixel_format"] == "BayerRG8"
    assert meta["trees"] == [f"tree_{i:02d}" for i in range(6)]
    cam = meta["camera"]
    assert set(cam) == {"width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px"}
    for tree_id in meta["trees"]:
        with open(campaign / tree_id / "frames.csv", newline="") as fh:
            reader = csv.DictReader(fh)
            assert tuple(reader.fieldnames) == SIDECAR_FIELDS
            rows = list(reader)
        assert [r["file"] for r in rows] == ["frame_000.png", "frame_001.png"]
        times = [float(r["timestamp_s"]) for r in rows]
        assert times == sorted(times)
        for r in rows:
            assert 1.0 <= float(r["distance_m"]) <= 4.0
            assert abs(float(r["lat_deg"]) - 49.05) < 0.01 and abs(float(r["lon_deg"]) - 13.78) < 0.01
            img = cv2.imread(str(campaign / tree_id / r["file"]), cv2.IMREAD_UNCHANGED)
            assert img.ndim == 2 and img.shape == (cam["height_px"], cam["width_px"]) and img.dtype == np.uint8
            truth = json.loads((campaign / "truth" / tree_id / r["file"].replace(".png", ".json")).read_text())
            assert truth["distance_m"] == pytest.approx(float(r["distance_m"]), abs=1e-4)
            mask_path = campaign / "truth" / tree_id / r["file"].replace(".png", "_mask.png")
            mask = cv2.imread(str(mask_path), cv2.IMREAD_UNCHANGED)
            assert mask.shape == img.shape
            rows_px = (mask > 0).sum(axis=1)
            assert truth["trunk_height_px"] == pytest.approx((rows_px > 0).sum())
            for x, y, _ in truth["holes"]:
                assert mask[round(y), round(x)] > 0


def test_campaign_truth_has_both_states_in_direct_sun(campaign):
    trees = json.loads((campaign / "truth" / "trees.json").read_text())["trees"]
    assert len(trees) == 6
    states = {t["state"] for t in trees}
    assert states == {"healthy", "infested"}
    for t in trees:
        assert len(t["lighting"]) == 2
        assert (t["density_per_m2"] > 0) == (t["state"] == "infested")
    for state in ("healthy", "infested"):
        assert any("direct_sun" in t["lighting"] for t in trees if t["state"] == state)
    # no truth next to the images
    assert not list(campaign.glob("tree_*/*.json"))


def test_rgb_campaign(tmp_path):
    out = write_campaign(tmp_path, trees=1, frames=1, seed=1, pixel_format="RGB8", scale=0.1)
    img = cv2.imread(str(out / "tree_00" / "frame_000.png"), cv2.IMREAD_UNCHANGED)
    assert img.ndim == 3 and img.shape[2] == 3
    assert json.loads((out / "campaign.json").read_text())["pixel_format"] == "RGB8"


def test_campaign_is_reproducible(tmp_path):
    a = write_campaign(tmp_path / "a", trees=2, frames=1, seed=9, scale=0.1)
    b = write_campaign(tmp_path / "b", trees=2, frames=1, seed=9, scale=0.1)
    for rel in ("tree_01/frame_000.png", "tree_01/frames.csv", "truth/trees.json", "truth/tree_01/frame_000.json"):
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel


def test_polygons_rasterise_back_to_the_mask():
    f = random_frame(21, scale=0.25)
    polys = mask_polygons(f.trunk_mask)
    canvas = np.zeros(f.trunk_mask.shape, np.uint8)
    for p in polys:
        cv2.fillPoly(canvas, [np.round(np.array(p).reshape(-1, 2)).astype(np.int32)], 1)
    inter = np.logical_and(canvas > 0, f.trunk_mask).sum()
    union = np.logical_or(canvas > 0, f.trunk_mask).sum()
    assert inter / union > 0.97


def test_coco_segmentation_dataset(tmp_path):
    out = write_segmentation_dataset(tmp_path, count=5, seed=2, scale=0.1)
    coco = json.loads((out / "annotations.json").read_text())
    assert coco["categories"] == [{"id": 1, "name": "trunk", "supercategory": "tree"}]
    assert [im["file_name"] for im in coco["images"]] == [f"{i:06d}.jpg" for i in range(5)]
    masks = [f.trunk_mask for f in segmentation_frames(5, 2, 0.1)]  # the same renders, again
    by_image = {a["image_id"]: a for a in coco["annotations"]}
    assert len(by_image) == len(coco["annotations"])  # one trunk per image
    for im, mask in zip(coco["images"], masks):
        img = cv2.imread(str(out / "images" / im["file_name"]))
        assert img.shape[:2] == (im["height"], im["width"]) == mask.shape
        a = by_image[im["id"]]
        assert a["category_id"] == 1 and a["iscrowd"] == 0
        assert all(len(p) >= 6 and len(p) % 2 == 0 for p in a["segmentation"])
        x, y, w, h = a["bbox"]
        assert w > 0 and h > 0 and 0 < a["area"] <= w * h
        canvas = np.zeros(mask.shape, np.uint8)
        for p in a["segmentation"]:
            pts = np.array(p).reshape(-1, 2)
            assert pts[:, 0].min() >= x - 1 and pts[:, 0].max() <= x + w and pts[:, 1].max() <= y + h
            cv2.fillPoly(canvas, [np.round(pts).astype(np.int32)], 1)
        iou = np.logical_and(canvas > 0, mask).sum() / np.logical_or(canvas > 0, mask).sum()
        assert iou > 0.95, iou
    truth = json.loads((out / "truth.json").read_text())
    assert len(truth["images"]) == 5 and len({t["lighting"] for t in truth["images"]}) == 5


def test_yolo_hole_dataset(tmp_path):
    out = write_hole_dataset(tmp_path, count=10, seed=4, tile_px=320)
    data = dict(line.split(": ", 1) for line in (out / "data.yaml").read_text().splitlines())
    assert data["train"] == "images/train" and data["val"] == "images/val" and data["test"] == "images/test"
    assert data["nc"] == "1" and data["names"] == "['hole']"
    truth = {t["file"]: t for t in json.loads((out / "truth.json").read_text())["tiles"]}
    counts = {s: len(list((out / "images" / s).glob("*.png"))) for s in ("train", "val", "test")}
    assert counts == {"train": 8, "val": 1, "test": 1}
    n_boxes = 0
    for split in counts:
        for img_path in (out / "images" / split).glob("*.png"):
            img = cv2.imread(str(img_path))
            assert img.shape == (320, 320, 3)
            lines = (out / "labels" / split / (img_path.stem + ".txt")).read_text().splitlines()
            assert len(lines) == truth[f"images/{split}/{img_path.name}"]["holes"]
            for line in lines:
                cls, *vals = line.split()
                assert cls == "0" and len(vals) == 4
                cx, cy, w, h = map(float, vals)
                assert 0 <= cx <= 1 and 0 <= cy <= 1 and 0 < w < 0.1 and 0 < h < 0.1
                inside = min(cx - w / 2, cy - h / 2) > 0 and max(cx + w / 2, cy + h / 2) < 1
                if inside:  # holes of 2-3 mm from 1.1-2.9 m: 5-20 px across at full resolution
                    # (along the trunk; across it they are foreshortened on the flanks)
                    assert 4.5 <= max(w, h) * 320 <= 20.5 and min(w, h) * 320 >= 2.0, (w * 320, h * 320)
                n_boxes += 1
    assert n_boxes > 0
    assert {t["state"] for t in truth.values()} <= {"healthy", "infested"}


def test_hole_dataset_for_hard_light_and_hard_negatives(tmp_path):
    """The options that add what a detector misses: only the lightings asked for, the share of
    healthy trees asked for (their tiles have no hole label), and at most N tiles per render."""
    out = write_hole_dataset(tmp_path / "sun", count=9, seed=5, tile_px=320, lightings=("direct_sun",),
                             healthy_fraction=1.0, tiles_per_render=3)
    tiles = json.loads((out / "truth.json").read_text())["tiles"]
    assert len(tiles) == 9
    assert {t["lighting"] for t in tiles} == {"direct_sun"} and {t["state"] for t in tiles} == {"healthy"}
    assert all(t["holes"] == 0 for t in tiles)
    assert all((out / t["file"].replace("images/", "labels/", 1)).with_suffix(".txt").read_text() == "" for t in tiles)
    assert len({t["tree_seed"] for t in tiles}) == 3  # 3 tiles from each of 3 renders
    sick = json.loads((write_hole_dataset(tmp_path / "sick", count=4, seed=5, tile_px=320, healthy_fraction=0.0,
                                          tiles_per_render=4) / "truth.json").read_text())["tiles"]
    assert {t["state"] for t in sick} == {"infested"}


@pytest.mark.parametrize("kwargs, says", [
    ({"lightings": ("moonlight",)}, "lightings"),
    ({"lightings": ()}, "lightings"),
    ({"healthy_fraction": -0.1}, "healthy_fraction"),
    ({"tiles_per_render": 0}, "tiles_per_render"),
])
def test_hole_dataset_rejects_bad_options(tmp_path, kwargs, says):
    with pytest.raises(ValueError, match=says):
        write_hole_dataset(tmp_path, count=2, seed=1, tile_px=320, **kwargs)
