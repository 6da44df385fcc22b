"""The hole size a model was trained at, in the caller's units.

The runtime scales frames so that holes get the size the model saw in training. Callers give the
expected hole radius from physics (``0.5 * diameter * fx / distance``); for sim datasets, whose
``truth.json`` records each tile's distance, the trained size is expressed in those units (the
median physics diameter of the labelled holes, times the tile's ``resize`` when the dataset was
written at a working hole size, ``--hole-px``), so a frame at any distance is brought to it. For
datasets without distances it is the median label box size (the caller then passes box radii).
"""

from __future__ import annotations

import json
import logging

import numpy as np

from runtime.errors import InputError

from .dataset import DataSpec, label_path, list_images, read_labels

log = logging.getLogger(__name__)


def label_box_px(spec: DataSpec, split: str = "train") -> float:
    sizes = []
    for folder in spec.splits[split]:
        for f in list_images(folder):
            lab = read_labels(label_path(f), spec.nc)
            if len(lab):
                import cv2

                img = cv2.imread(str(f), cv2.IMREAD_UNCHANGED)
                if img is None:
                    raise InputError(f"{f}: not a readable image")
                h, w = img.shape[:2]
                sizes += list((lab[:, 3] * w + lab[:, 4] * h) / 2)
    return float(np.median(sizes)) if sizes else 0.0


def physics_hole_px(spec: DataSpec, split: str = "train") -> float | None:
    """Median physics hole diameter (px) of the labelled holes, from sim ``truth.json`` files; None
    when the dataset records no distances."""
    try:
        from runtime.stages.holes.geometry import expected_hole_radius_px
        from sim import SimCamera
    except ImportError:  # pragma: no cover - sim is part of this repository
        return None
    fx = SimCamera().fx_px
    diameters = []
    for folder in spec.splits[split]:
        root = folder.parent.parent
        truth = root / "truth.json"
        if not truth.is_file():  # e.g. an interrupted sim run: its tiles are not counted
            continue
        for tile in json.loads(truth.read_text()).get("tiles", []):
            if tile.get("split") != split or not tile.get("holes") or not tile.get("distance_m"):
                continue
            # tiles written with --hole-px were resized by tile["resize"] before they were cut
            resize = float(tile.get("resize", 1.0))
            diameters += [2 * expected_hole_radius_px(fx, tile["distance_m"]) * resize] * int(tile["holes"])
    return float(np.median(diameters)) if diameters else None


def trained_hole_px(spec: DataSpec) -> tuple[float, str]:
    phys = physics_hole_px(spec)
    if phys:
        return phys, "physics diameter (sim truth.json distances)"
    return label_box_px(spec), "median label box"
