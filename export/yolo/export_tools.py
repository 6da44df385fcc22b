"""Checkpoint -> ONNX (and int8) with calibration tiles from the dataset."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from .dataset import load_data_yaml, load_split
from .holesize import trained_hole_px
from .onnx_export import export_onnx, quantize_int8
from .train import load_checkpoint, model_from_checkpoint

log = logging.getLogger(__name__)


def calibration_tiles(data: str | Path, hw: tuple[int, int], count: int, split: str = "train") -> list[np.ndarray]:
    """``count`` RGB crops of ``hw`` (top-left, padded with 114) from a dataset split."""
    spec = load_data_yaml(data)
    images, _, _ = load_split(spec, split, count)
    tiles = []
    for img in images:
        t = np.full((hw[0], hw[1], 3), 114, np.uint8)
        h, w = min(hw[0], img.shape[0]), min(hw[1], img.shape[1])
        t[:h, :w] = img[:h, :w]
        tiles.append(t)
    return tiles


def export_checkpoint(weights: Path, out: Path, layout: str, hw: tuple[int, int], batch: int | None = 1,
                      max_wh: int = 640, conf: float = 0.25, iou: float = 0.45, max_det: int = 100,
                      metadata: bool = True, int8: Path | None = None, calib_data: str | None = None,
                      calib_count: int = 64, training_data: str = "", dynamic_size: bool = False) -> dict[str, Path]:
    ckpt = load_checkpoint(weights)
    model = model_from_checkpoint(ckpt)
    data = training_data or f"{ckpt.get('data', '')} ({len(ckpt.get('history', []))} epochs)"
    hole_px = ckpt.get("hole_px")
    data_yaml = ckpt.get("settings", {}).get("data")
    if data_yaml and Path(data_yaml).exists():
        hole_px, how = trained_hole_px(load_data_yaml(data_yaml))
        log.info("trained hole size %.2f px (%s)", hole_px, how)
    written = {"fp32": export_onnx(model, out, layout, hw, batch=batch, hole_px=hole_px,
                                   training_data=data, max_wh=max_wh, conf=conf, iou=iou, max_det=max_det,
                                   metadata=metadata, dynamic_size=dynamic_size)}
    if int8 is not None:
        tiles = calibration_tiles(calib_data or ckpt["data"], hw, calib_count)
        written["int8"] = quantize_int8(out, int8, tiles)
    return written
