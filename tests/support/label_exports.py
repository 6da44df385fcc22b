"""Sim images laid out as the labelling tools export them (the layouts of export/labels/*).

Each writer takes a source dataset the simulator wrote (``sim.write_segmentation_dataset``: COCO
polygons of the trunk; ``sim.write_hole_dataset``: YOLO boxes) and writes the same images and
labels in one tool's layout, with that tool's quirks; the truth stays the source's.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import yaml

from export.labels import rle

LS_PREFIX = "3f2a9c1e"  # Label Studio's upload prefix: <8 hex>-<original name>


def source_masks(src: Path) -> dict[str, np.ndarray]:
    """file name -> the trunk mask of the sim COCO dataset ``src`` (its polygons filled)."""
    coco = json.loads((src / "annotations.json").read_text())
    out = {}
    for img in coco["images"]:
        m = np.zeros((img["height"], img["width"]), np.uint8)
        for ann in coco["annotations"]:
            if ann["image_id"] == img["id"]:
                pts = [np.round(np.asarray(p).reshape(-1, 2) * 8).astype(np.int32) for p in ann["segmentation"]]
                cv2.fillPoly(m, pts, 1, lineType=cv2.LINE_8, shift=3)
        out[img["file_name"]] = m.astype(bool)
    return out


def _mask_to_polygons(mask: np.ndarray) -> list[list[float]]:
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    return [[float(v) for v in c.reshape(-1, 2).ravel()] for c in contours if len(c) >= 3]


def _split_object(mask: np.ndarray) -> list[list[float]]:
    """One object as two polygons: the trunk cut by a branch across its middle (CVAT and Label
    Studio keep an occluded object as one annotation with several polygons)."""
    cut = mask.copy()
    mid = mask.shape[0] // 2
    cut[mid - 2:mid + 2] = False
    return _mask_to_polygons(cut)


def write_cvat_coco(src: Path, out: Path, empty: int = 1) -> dict[str, np.ndarray]:
    """CVAT "COCO 1.0" with images: annotations/instances_default.json, images/default/<name>;
    category ids from 1 (a second label "branch"); odd images' trunks as masks (uncompressed RLE
    counts, iscrowd 1), even ones as polygons, the one at index 2 (if any) as two polygons; the
    last ``empty`` images have no annotation. Returns the truth masks by file name."""
    masks = source_masks(src)
    (out / "annotations").mkdir(parents=True, exist_ok=True)
    (out / "images" / "default").mkdir(parents=True, exist_ok=True)
    images, anns, truth = [], [], {}
    names = sorted(masks)
    for i, name in enumerate(names):
        new = f"frame_{i:06d}.jpg"
        shutil.copy(src / "images" / name, out / "images" / "default" / new)
        h, w = masks[name].shape
        images.append({"id": i + 1, "width": w, "height": h, "file_name": new, "license": 0, "flickr_url": "",
                       "coco_url": "", "date_captured": 0})
        if i >= len(names) - empty:
            truth[new] = np.zeros((h, w), bool)
            continue
        m = masks[name]
        if i == 2:
            seg: list | dict = _split_object(m)
            truth[new] = _fill(seg, m.shape)
        elif i % 2:
            seg = rle.encode(m)
            truth[new] = m
        else:
            seg = _mask_to_polygons(m)
            truth[new] = _fill(seg, m.shape)
        ys, xs = np.nonzero(m)
        anns.append({"id": len(anns) + 1, "image_id": i + 1, "category_id": 1, "segmentation": seg,
                     "area": float(m.sum()), "bbox": [float(xs.min()), float(ys.min()), float(np.ptp(xs)),
                                                       float(np.ptp(ys))],
                     "iscrowd": int(isinstance(seg, dict)), "attributes": {"occluded": False}})
    coco = {"licenses": [{"name": "", "id": 0, "url": ""}], "info": {"contributor": "", "description": ""},
            "categories": [{"id": 1, "name": "trunk", "supercategory": ""}, {"id": 2, "name": "branch",
                                                                             "supercategory": ""}],
            "images": images, "annotations": anns}
    (out / "annotations" / "instances_default.json").write_text(json.dumps(coco))
    return truth


def _fill(polys: list, shape) -> np.ndarray:
    m = np.zeros(shape, np.uint8)
    pts = [np.round(np.asarray(p).reshape(-1, 2) * 8).astype(np.int32) for p in polys]
    cv2.fillPoly(m, pts, 1, lineType=cv2.LINE_8, shift=3)
    return m.astype(bool)


def write_label_studio_coco(src: Path, out: Path, upload_paths: bool = False) -> dict[str, np.ndarray]:
    """Label Studio's "COCO" export: result.json + images/<8 hex>-<name>, category ids from 0,
    file_name "images/<8 hex>-<name>" (or, ``upload_paths``, "/data/upload/1/<8 hex>-<name>" as
    the JSON-only export writes them, with the images given beside it under their original names);
    polygons, and one mask as a compressed RLE string (iscrowd 1). Returns the truth masks by
    the file name on disk."""
    masks = source_masks(src)
    (out / "images").mkdir(parents=True, exist_ok=True)
    images, anns, truth = [], [], {}
    for i, name in enumerate(sorted(masks)):
        disk = name if upload_paths else f"{LS_PREFIX}-{name}"
        shutil.copy(src / "images" / name, out / "images" / disk)
        file_name = f"/data/upload/1/{LS_PREFIX}-{name}" if upload_paths else f"images/{LS_PREFIX}-{name}"
        h, w = masks[name].shape
        images.append({"width": w, "height": h, "id": i, "file_name": file_name})
        m = masks[name]
        if i == 1:
            enc = rle.encode(m)
            seg: list | dict = {"size": enc["size"], "counts": rle.compress(enc["counts"])}
            truth[disk] = m
        else:
            seg = _mask_to_polygons(m)
            truth[disk] = _fill(seg, m.shape)
        anns.append({"id": i, "image_id": i, "category_id": 0, "segmentation": seg, "bbox": [0, 0, 1, 1],
                     "ignore": 0, "iscrowd": int(isinstance(seg, dict)), "area": float(m.sum())})
    coco = {"images": images, "categories": [{"id": 0, "name": "Trunk"}], "annotations": anns,
            "info": {"year": 2026, "version": "1.0", "description": "", "contributor": "Label Studio",
                     "url": "", "date_created": "2026-12-18 10:00:00.000000"}}
    (out / "result.json").write_text(json.dumps(coco))
    return truth


def write_roboflow_coco(src: Path, out: Path) -> dict[str, np.ndarray]:
    """Roboflow's "COCO" export, train folder: train/_annotations.coco.json beside the images,
    category 0 the dataset's name (a placeholder, the supercategory of the real class), the class
    (named "bark-trunk" here, no "trunk" by name) id 1."""
    masks = source_masks(src)
    d = out / "train"
    d.mkdir(parents=True, exist_ok=True)
    images, anns, truth = [], [], {}
    for i, name in enumerate(sorted(masks)):
        new = f"{Path(name).stem}_jpg.rf.0123456789abcdef.jpg"
        shutil.copy(src / "images" / name, d / new)
        h, w = masks[name].shape
        images.append({"id": i, "license": 1, "file_name": new, "height": h, "width": w,
                       "date_captured": "2026-12-18T10:00:00+00:00"})
        seg = _mask_to_polygons(masks[name])
        truth[new] = _fill(seg, masks[name].shape)
        anns.append({"id": i, "image_id": i, "category_id": 1, "bbox": [0, 0, 1, 1], "area": 1.0,
                     "segmentation": seg, "iscrowd": 0})
    coco = {"info": {"year": "2026"}, "licenses": [{"id": 1, "name": "CC BY 4.0"}],
            "categories": [{"id": 0, "name": "trunks-x1y2", "supercategory": "none"},
                           {"id": 1, "name": "bark-trunk", "supercategory": "trunks-x1y2"}],
            "images": images, "annotations": anns}
    (d / "_annotations.coco.json").write_text(json.dumps(coco))
    return truth


# --------------------------------------------------------------------------------------- YOLO


def source_boxes(src: Path) -> dict[tuple[str, str], np.ndarray]:
    """(split, stem) -> [n, 5] class cx cy w h normalised, of the sim YOLO dataset ``src``."""
    out = {}
    for split in ("train", "val", "test"):
        for img in sorted((src / "images" / split).glob("*.png")):
            lab = src / "labels" / split / (img.stem + ".txt")
            rows = [[float(v) for v in line.split()] for line in lab.read_text().splitlines() if line.strip()] \
                if lab.is_file() else []
            out[(split, img.stem)] = np.asarray(rows, np.float64).reshape(-1, 5)
    return out


def _copy_tile(src: Path, split: str, stem: str, img_dst: Path, lab_dst: Path | None, rows: np.ndarray,
               name: str) -> None:
    img_dst.mkdir(parents=True, exist_ok=True)
    shutil.copy(src / "images" / split / f"{stem}.png", img_dst / f"{name}.png")
    if lab_dst is not None:
        lab_dst.mkdir(parents=True, exist_ok=True)
        (lab_dst / f"{name}.txt").write_text("".join(f"{int(r[0])} {r[1]:.6f} {r[2]:.6f} {r[3]:.6f} {r[4]:.6f}\n"
                                                     for r in rows))


def write_roboflow_yolo(src: Path, out: Path) -> dict[str, np.ndarray]:
    """Roboflow's "YOLOv7 PyTorch" export: data.yaml with ``train: ../train/images`` (relative to a
    folder above it), ``val: ../valid/images``, ``nc``, ``names`` as a list and a roboflow block;
    train/ valid/ test/ each with images/ and labels/. Returns name -> rows."""
    truth = {}
    for (split, stem), rows in source_boxes(src).items():
        folder = {"train": "train", "val": "valid", "test": "test"}[split]
        name = f"{split}_{stem}_png.rf.{stem[-3:]}ab"
        _copy_tile(src, split, stem, out / folder / "images", out / folder / "labels", rows, name)
        truth[name] = rows
    (out / "data.yaml").write_text(yaml.safe_dump({
        "train": "../train/images", "val": "../valid/images", "test": "../test/images", "nc": 1, "names": ["hole"],
        "roboflow": {"workspace": "forest-lab", "project": "bark-holes", "version": 3, "license": "CC BY 4.0",
                     "url": "https://universe.roboflow.com/forest-lab/bark-holes/dataset/3"}}, sort_keys=False))
    return truth


def write_cvat_yolo11(src: Path, out: Path) -> dict[str, np.ndarray]:
    """CVAT's "YOLO 1.1" export: obj.data (``train = data/train.txt``, ``names = data/obj.names``),
    obj.names, train.txt listing ``data/obj_train_data/<name>.png``, the images and their label
    txt side by side in obj_train_data/ (an image without holes has an empty txt). No val split."""
    truth = {}
    lines = []
    for (split, stem), rows in source_boxes(src).items():
        name = f"frame_{split}_{stem}"
        _copy_tile(src, split, stem, out / "obj_train_data", out / "obj_train_data", rows, name)
        lines.append(f"data/obj_train_data/{name}.png")
        truth[name] = rows
    (out / "obj.data").write_text("classes = 1\ntrain = data/train.txt\nnames = data/obj.names\nbackup = backup/\n")
    (out / "obj.names").write_text("hole\n")
    (out / "train.txt").write_text("\n".join(lines) + "\n")
    return truth


def write_ultralytics_yolo(src: Path, out: Path) -> dict[str, np.ndarray]:
    """CVAT's "Ultralytics YOLO Detection 1.0" export: data.yaml with ``path: .``, ``names`` as a
    mapping {0: hole}, ``train: train.txt`` (a list of images/train/<name>.png) and ``val:
    images/val``; images/<split>/ and labels/<split>/."""
    truth = {}
    listed = []
    for (split, stem), rows in source_boxes(src).items():
        sub = "val" if split == "val" else "train"
        name = f"{split}_{stem}"
        _copy_tile(src, split, stem, out / "images" / sub, out / "labels" / sub, rows, name)
        if sub == "train":
            listed.append(f"images/train/{name}.png")
        truth[name] = rows
    (out / "train.txt").write_text("\n".join(listed) + "\n")
    (out / "data.yaml").write_text("path: .\ntrain: train.txt\nval: images/val\nnames:\n  0: hole\n")
    return truth


def write_hole_tiles(root: Path, counts=(8, 2), size=64, seed=0) -> Path:
    """A small YOLO dataset in the simulator's layout (images/<split>, labels/<split>) without the
    render cost: bark-grey noise with dark round holes of 6-12 px; one training tile has no hole."""
    rng = np.random.default_rng(seed)
    for split, n in zip(("train", "val"), counts):
        (root / "images" / split).mkdir(parents=True)
        (root / "labels" / split).mkdir(parents=True)
        for i in range(n):
            img = np.clip(rng.normal(150, 12, (size, size, 3)), 0, 255).astype(np.uint8)
            lines = []
            for _ in range(0 if (split, i) == ("train", 0) else 3):
                r = rng.uniform(3, 6)
                cx, cy = rng.uniform(r + 2, size - r - 2, 2)
                cv2.circle(img, (int(cx), int(cy)), int(round(r)), (40, 30, 25), -1)
                lines.append(f"0 {cx / size:.6f} {cy / size:.6f} {2 * r / size:.6f} {2 * r / size:.6f}")
            cv2.imwrite(str(root / "images" / split / f"{i:03d}.png"), img)
            (root / "labels" / split / f"{i:03d}.txt").write_text("".join(f"{line}\n" for line in lines))
    (root / "data.yaml").write_text("path: .\ntrain: images/train\nval: images/val\nnames: [hole]\n")
    return root


def write_label_studio_yolo(src: Path, out: Path) -> dict[str, np.ndarray]:
    """Label Studio's "YOLO" export: classes.txt, notes.json, images/ and labels/ (one folder, no
    data.yaml, no splits)."""
    truth = {}
    for (split, stem), rows in source_boxes(src).items():
        name = f"{LS_PREFIX}-{split}_{stem}"
        _copy_tile(src, split, stem, out / "images", out / "labels", rows, name)
        truth[name] = rows
    (out / "classes.txt").write_text("hole\n")
    (out / "notes.json").write_text(json.dumps({"categories": [{"id": 0, "name": "hole"}],
                                                "info": {"year": 2026, "version": "1.0",
                                                         "contributor": "Label Studio"}}))
    return truth
