"""Shared helpers of the segmentation tests: a tiny COCO dataset on disk and an RLE encoder."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np


def rle_encode(mask: np.ndarray, compressed: bool) -> dict:
    """COCO RLE of a bool mask (column-major runs, starting with a background run)."""
    flat = mask.T.ravel().astype(np.uint8)
    change = np.flatnonzero(np.diff(flat)) + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    counts = np.diff(bounds).tolist()
    if flat[0]:
        counts = [0] + counts
    if not compressed:
        return {"size": list(mask.shape), "counts": counts}
    out = []
    for i, x in enumerate(counts):  # pycocotools' string form: delta vs i-2, 5-bit groups, +48
        if i > 2:
            x -= counts[i - 2]
        more = True
        while more:
            c = x & 0x1F
            x >>= 5
            more = (x != -1) if (c & 0x10) else (x != 0)
            if more:
                c |= 0x20
            out.append(chr(c + 48))
    return {"size": list(mask.shape), "counts": "".join(out)}


def write_dataset(root: Path, n: int = 10, kind: str = "polygon", hw=(72, 60), layout: str = "flat") -> Path:
    """``n`` images of a vertical band ("trunk") with its annotation; returns the dataset folder."""
    rng = np.random.default_rng(0)
    img_dir = root / "images"
    img_dir.mkdir(parents=True, exist_ok=True)
    images, anns, truth = [], [], []
    for i in range(n):
        h, w = hw
        img = np.full((h, w, 3), (40, 110, 40), np.uint8)
        x0 = int(rng.integers(5, w // 2))
        x1 = x0 + int(rng.integers(10, w // 2))
        img[:, x0:x1] = (140, 90, 60)
        name = f"{i:03d}.png"
        cv2.imwrite(str(img_dir / name), img)
        mask = np.zeros((h, w), bool)
        mask[:, x0:x1] = True
        seg: list | dict
        if kind == "polygon":
            seg = [[x0, 0, x1, 0, x1, h, x0, h]]
        else:
            seg = rle_encode(mask, compressed=(kind == "rle") and i % 2 == 0)
        images.append({"id": 100 + i, "file_name": f"images/{name}" if layout == "nested" else name,
                       "width": w, "height": h})
        anns.append({"id": i + 1, "image_id": 100 + i, "category_id": 3, "segmentation": seg,
                     "iscrowd": int(kind != "polygon")})
        truth.append({"file_name": name, "lighting": ("overcast", "direct_sun")[i % 2]})
    coco = {"images": images, "annotations": anns,
            "categories": [{"id": 3, "name": "trunk"}, {"id": 4, "name": "branch"}]}
    json_dir = root if layout == "flat" else root / "annotations"
    json_dir.mkdir(exist_ok=True)
    (json_dir / ("annotations.json" if layout == "flat" else "instances_default.json")).write_text(json.dumps(coco))
    (json_dir / "truth.json").write_text(json.dumps({"images": truth}))
    return root
