"""Scoring an exported trunk model as the runtime runs it: ONNX Runtime, full resolution.

``evaluate_onnx`` runs ``runtime.stages.segmentation.TrunkSegmenter`` (preprocess, model, choice of the
trunk, hole filling, upsampling) on each image of a COCO split and compares the mask with the
truth at the image's full resolution: mIoU as the thesis (mean over images of the trunk IoU),
overall and per lighting tag.

Which trunk the stage keeps depends on what it is told, as onboard: with the LiDAR distance and
the camera's intrinsics it keeps the trunk at that distance (``select_trunk``), without them the
largest component. The simulator's COCO sets know each image's distance (``distance_m`` per image
in the ``truth.json`` beside ``annotations.json``, ``sim.datasets.write_segmentation_dataset``);
they are scored with it and with the simulator's camera (``sim.SimCamera``, the Blackfly S of
``calib/blackfly_s_25mm.yaml``; no truth file records another) scaled to the image, so the scores
are the runtime's. Real annotated data knows no distance: those images are scored by the
largest-component rule, and ``Scores.label`` says which rule gave the numbers.
``latency_ms`` times the bare model on 2 threads.
"""

from __future__ import annotations

import math
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np

from runtime.errors import FrameError, InputError
from runtime.inference.session import open_session
from runtime.intrinsics import for_frame
from runtime.records import Intrinsics
from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter

from .coco import Sample, _tags_from_truth, decode_mask, read_rgb

LIDAR_RULE = "trunk at the LiDAR distance (the runtime's rule)"
LARGEST_RULE = "largest component"


@dataclass(frozen=True)
class Scores:
    n: int
    miou: float
    by_lighting: dict[str, tuple[int, float]] = field(default_factory=dict)  # tag -> (n, mIoU)
    by_source: dict[str, tuple[int, float]] = field(default_factory=dict)  # dataset -> (n, mIoU), when several
    ious: tuple[float, ...] = ()
    label: str = ""  # which trunk rule gave these numbers (module doc), e.g. for the model card
    n_by_distance: int = 0  # images scored at their LiDAR distance; the other n - n_by_distance: largest component
    selections: dict[str, int] = field(default_factory=dict)  # TrunkMask.selection -> images


@dataclass(frozen=True)
class ImageGeometry:
    """What the runtime would know of an image's capture: the LiDAR distance and the intrinsics
    of the camera at the image's size."""

    distance_m: float
    intrinsics: Intrinsics


def mask_iou(pred: np.ndarray, truth: np.ndarray) -> float:
    """Intersection over union of two masks (nonzero = trunk); 1.0 when both are empty."""
    union = np.count_nonzero(np.logical_or(pred, truth))
    return 1.0 if union == 0 else float(np.count_nonzero(np.logical_and(pred, truth)) / union)


def sim_camera() -> Intrinsics:
    """The simulator's camera (full resolution), the one its COCO sets are rendered with."""
    from sim import SimCamera

    c = SimCamera()
    return Intrinsics(fx_px=c.fx_px, fy_px=c.fy_px, cx_px=c.cx_px, cy_px=c.cy_px, width_px=c.width_px,
                      height_px=c.height_px)


def _truth_dirs(image: Path) -> tuple[Path, ...]:
    """Where a truth.json describing ``image`` lies: beside the COCO file, which is the image's
    folder, its parent (the simulator's OUT/images/*.jpg) or that parent's annotations/."""
    return (image.parent, image.parent.parent, image.parent.parent / "annotations")


def _distance(value: object, where: str) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{where}: distance_m must be a number, got {str(value)[:40]!r}")
    d = float(value)
    return d if math.isfinite(d) and d > 0 else None  # as the runtime, an unusable distance is no distance


def image_geometry(samples: tuple[Sample, ...], camera: Intrinsics | None = None) -> tuple[ImageGeometry | None, ...]:
    """Per sample, its ``ImageGeometry`` or None where no distance is known.

    The distance is the sample's ``distance_m`` tag, else the ``distance_m`` its truth.json
    records (``_truth_dirs``; the file is matched by name, as ``coco.load_coco`` matches tags);
    None, NaN or a distance <= 0 is none. The intrinsics are ``camera`` (default: ``sim_camera``)
    scaled to the image (``runtime.intrinsics.for_frame``); an image of another aspect ratio is an
    InputError naming it, as such a frame is not the camera's."""
    truths: dict[Path, dict[str, dict]] = {}
    out: list[ImageGeometry | None] = []
    cam = None
    for s in samples:
        raw = s.tags.get("distance_m")
        where = f"{s.path}: tag"
        if raw is None:
            for folder in _truth_dirs(Path(s.path)):
                if folder not in truths:
                    truths[folder] = _tags_from_truth(folder)
                entry = truths[folder].get(Path(s.path).name)
                if entry is not None:
                    raw, where = entry.get("distance_m"), f"{folder / 'truth.json'}: {Path(s.path).name}"
                    break
        d = _distance(raw, where)
        if d is None:
            out.append(None)
            continue
        cam = cam or camera or sim_camera()
        try:
            intr = for_frame(cam, s.width, s.height)
        except FrameError as err:
            raise InputError(f"{s.path}: {err}") from err
        out.append(ImageGeometry(d, intr))
    return tuple(out)


def rule_label(n: int, n_by_distance: int, config: SegmentationConfig | None = None) -> str:
    """Which trunk rule scored ``n`` images, ``n_by_distance`` of them at their distance."""
    if config is not None and not config.select_by_distance:
        return f"{LARGEST_RULE} (segmentation.select_by_distance is off)"
    if n_by_distance == n and n > 0:
        return f"{LIDAR_RULE}, distances from the sim truth"
    if n_by_distance == 0:
        return f"{LARGEST_RULE}: no image's distance known (e.g. real data), not the runtime's LiDAR rule"
    return (f"{LIDAR_RULE} on {n_by_distance} of {n} images (sim truth); {LARGEST_RULE} on the "
            f"{n - n_by_distance} without a known distance")


def evaluate_onnx(model_path: Path, samples: tuple[Sample, ...], threads: int = 2,
                  config: SegmentationConfig | None = None, *, by_distance: bool = True,
                  camera: Intrinsics | None = None) -> Scores:
    """Scores of the trunk stage with ``model_path`` on ``samples``, each image segmented as the
    runtime segments it: at its distance where one is known (``image_geometry``; ``camera``: the
    intrinsics, default the simulator's), else by the largest component. ``by_distance=False``
    scores every image by the largest component (the rule before the LiDAR selection)."""
    cfg = replace(config or SegmentationConfig(), model=Path(model_path), threads=threads)
    seg = TrunkSegmenter(cfg)
    geometry = image_geometry(samples, camera) if by_distance else (None,) * len(samples)
    ious, groups, sources = [], defaultdict(list), defaultdict(list)
    picks: Counter[str] = Counter()
    for s, geo in zip(samples, geometry):
        rgb = read_rgb(s.path, (s.width, s.height))
        trunk = seg(rgb) if geo is None else seg(rgb, geo.distance_m, geo.intrinsics)
        picks[trunk.selection] += 1
        v = mask_iou(trunk.mask, decode_mask(s))
        ious.append(v)
        groups[str(s.tags.get("lighting", "untagged"))].append(v)
        if "source" in s.tags:
            sources[str(s.tags["source"])].append(v)
    by = {k: (len(v), float(np.mean(v))) for k, v in sorted(groups.items())}
    by_src = {k: (len(v), float(np.mean(v))) for k, v in sorted(sources.items())}
    n_dist = sum(g is not None for g in geometry) if cfg.select_by_distance else 0
    return Scores(len(ious), float(np.mean(ious)) if ious else float("nan"), by, by_src, tuple(ious),
                  rule_label(len(ious), n_dist, cfg), n_dist, dict(sorted(picks.items())))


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


def stage_latency_ms(model_path: Path, rgb: np.ndarray, threads: int = 2, runs: int = 10, *,
                     distance_m: float | None = None, intrinsics: Intrinsics | None = None) -> float:
    """Median latency of the whole trunk stage on one full frame (ms); with ``distance_m`` and
    ``intrinsics`` (the camera's, scaled to the frame if they are not) the stage picks the trunk at
    that distance, as onboard; without, by the largest component."""
    seg = TrunkSegmenter(SegmentationConfig(model=Path(model_path), threads=threads))
    seg(rgb, distance_m, intrinsics)
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        seg(rgb, distance_m, intrinsics)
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
