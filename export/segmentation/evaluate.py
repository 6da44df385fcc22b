"""Scoring an exported trunk model as the runtime runs it: ONNX Runtime, full resolution.

``evaluate_onnx`` runs ``runtime.stages.segmentation.TrunkSegmenter`` (preprocess, model, choice of the
main component, hole filling, upsampling) on each image of a COCO split and compares the mask
with the truth at the image's full resolution: mIoU as the thesis (mean over images of the
trunk IoU), overall and per lighting tag. ``latency_ms`` times the bare model on 2 threads.
"""

from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np

from runtime.inference.session import open_session
from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter

from .coco import Sample, decode_mask, read_rgb


@dataclass(frozen=True)
class Scores:
    n: int
    miou: float
    by_lighting: dict[str, tuple[int, float]] = field(default_factory=dict)  # tag -> (n, mIoU)
    by_source: dict[str, tuple[int, float]] = field(default_factory=dict)  # dataset -> (n, mIoU), when several
    ious: tuple[float, ...] = ()


def mask_iou(pred: np.ndarray, truth: np.ndarray) -> float:
    """Intersection over union of two masks (nonzero = trunk); 1.0 when both are empty."""
    union = np.count_nonzero(np.logical_or(pred, truth))
    return 1.0 if union == 0 else float(np.count_nonzero(np.logical_and(pred, truth)) / union)


def evaluate_onnx(model_path: Path, samples: tuple[Sample, ...], threads: int = 2,
                  config: SegmentationConfig | None = None) -> Scores:
    seg = TrunkSegmenter(replace(config or SegmentationConfig(), model=Path(model_path), threads=threads))
    ious, groups, sources = [], defaultdict(list), defaultdict(list)
    for s in samples:
        pred = seg(read_rgb(s.path, (s.width, s.height))).mask
        v = mask_iou(pred, decode_mask(s))
        ious.append(v)
        groups[str(s.tags.get("lighting", "untagged"))].append(v)
        if "source" in s.tags:
            sources[str(s.tags["source"])].append(v)
    by = {k: (len(v), float(np.mean(v))) for k, v in sorted(groups.items())}
    by_src = {k: (len(v), float(np.mean(v))) for k, v in sorted(sources.items())}
    return Scores(len(ious), float(np.mean(ious)) if ious else float("nan"), by, by_src, tuple(ious))


def latency_ms(model_path: Path, input_hw: tuple[int, int], threads: int = 2, runs: int = 30) -> float:
    """Median ONNX Runtime latency of one [1,3,H,W] inference (ms), after warm-up."""
    sess = open_session(model_path, threads=threads).session
    name = sess.get_inputs()[0].name
    x = np.random.default_rng(0).standard_normal((1, 3, *input_hw)).astype(np.float32)
    for _ in range(5):
        sess.run(None, {name: x})
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        sess.run(None, {name: x})
        times.append(time.perf_counter() - t)
    return 1000.0 * float(np.median(times))


def stage_latency_ms(model_path: Path, rgb: np.ndarray, threads: int = 2, runs: int = 10) -> float:
    """Median latency of the whole trunk stage on one full frame (ms)."""
    seg = TrunkSegmenter(SegmentationConfig(model=Path(model_path), threads=threads))
    seg(rgb)
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        seg(rgb)
        times.append(time.perf_counter() - t)
    return 1000.0 * float(np.median(times))


def resolution_ceiling(samples: tuple[Sample, ...], input_hw: tuple[int, int]) -> float:
    """mIoU a perfect network could reach at ``input_hw``: the true mask area-downsampled to the
    input size, upsampled back bilinearly (as the runtime upsamples logits) and thresholded."""
    ious = []
    for s in samples:
        m = decode_mask(s)
        soft = cv2.resize(m.astype(np.float32), (input_hw[1], input_hw[0]), interpolation=cv2.INTER_AREA)
        up = cv2.resize(soft - 0.5, (m.shape[1], m.shape[0]), interpolation=cv2.INTER_LINEAR) > 0
        ious.append(mask_iou(up, m))
    return float(np.mean(ious)) if ious else float("nan")


def size_table(model_path: Path, samples: tuple[Sample, ...], sizes) -> list[tuple[tuple[int, int], float, float]]:
    """(input HxW, ONNX Runtime latency on 2 threads in ms, resolution ceiling mIoU) per candidate size.
    The graph has dynamic H/W, so one exported model times every size."""
    return [(hw, latency_ms(model_path, hw), resolution_ceiling(samples, hw)) for hw in sizes]
