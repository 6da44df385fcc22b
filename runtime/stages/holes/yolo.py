"""YOLOv7 ONNX hole detector: tiles over the trunk, ONNX Runtime, NMS across tiles -> ``Holes``.

Runs files exported by barkscan (``export/yolo``, with a contract in the metadata) and files
exported by the official WongKinYiu/yolov7 ``export.py`` unchanged. The layout is recognised
from the file's outputs (docs/interop.md section 1):

* raw (default export): three [B,3,ny,nx,5+nc] logit maps; decoded here with the anchors
  (contract ``extra.anchors``, else ``holes.yolov7.anchors``; a raw file with neither is refused:
  guessed anchors decode wrong boxes without a sign);
* grid (``--grid``): ``output`` [B,N,5+nc], cx,cy,w,h letterboxed px, obj and cls sigmoids;
* end2end (``--grid --end2end --max-wh N``): ``output`` [num_det,7] after ONNX NonMaxSuppression.

TensorRT-plugin files (``EfficientNMS_TRT`` nodes or the outputs ``num_dets, det_boxes,
det_scores, det_classes``) cannot run in ONNX Runtime and are refused with the flags to use.
Score: raw/grid as detect.py (one class: obj; else obj x best cls); end2end: the file's score.
A file that does not say its trained hole size (every official export) runs at native resolution
unless ``holes.yolov7.model_hole_px`` is set; that is logged once per file as a WARNING.
"""

from __future__ import annotations

import json
import logging
import math
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import cv2
import numpy as np

from runtime.errors import InputError, ModelError
from runtime.inference.contract import warn_once
from runtime.inference.session import LoadedModel, open_session
from runtime.records import DetectorSteps, Holes, TrunkMask
from runtime.stages.holes.tiling import (
    Letterbox,
    Tile,
    fitted_tile_px,
    hole_scale,
    letterbox,
    nms,
    source_tile_px,
    tile_grid,
    tiles_on_mask,
    undo_letterbox,
)

log = logging.getLogger(__name__)

TRT_OUTPUTS = ("num_dets", "det_boxes", "det_scores", "det_classes")
TRT_MESSAGE = ("is a TensorRT-plugin export (EfficientNMS_TRT; outputs num_dets/det_boxes/det_scores/det_classes) "
               "that ONNX Runtime cannot run; re-export with the official export.py using `--grid` "
               "or `--grid --end2end --max-wh 640`")


@dataclass(frozen=True)
class YoloConfig:
    """YOLOv7 hole detector settings (section ``holes.yolov7``)."""

    model: Path = Path("models/holes-yolov7-tiny-p3-int8.onnx")  # P3 head only, 4.5 px holes, int8 (model card)
    threads: int = field(default=2, metadata={"min": 1, "max": 16})
    # chosen for the shipped model on its validation tiles (model card; detect.py's default is 0.25)
    conf_threshold: float = field(default=0.4, metadata={"min": 0.0, "max": 1.0})
    iou_threshold: float = field(default=0.45, metadata={"min": 0.0, "max": 1.0})
    # Scale: frames are resized by trained / expected hole diameter, so holes get the size the model
    # was trained at. expected = 2 x the caller's hole radius (physics: 0.5 * 2.5 mm * fx / distance),
    # else this value; trained = the file's barkscan.extra.hole_px, else model_hole_px. 0 = unknown:
    # run at native resolution (scale 1).
    expected_hole_px: float = field(default=0.0, metadata={"min": 0.0, "max": 500.0})
    model_hole_px: float = field(default=0.0, metadata={"min": 0.0, "max": 500.0})
    # > 0: bring holes to this size instead of the trained one: a speed knob, fewer tiles for a
    # smaller working scale (its measured cost in accuracy: models/holes-yolov7-tiny.md)
    working_hole_px: float = field(default=0.0, metadata={"min": 0.0, "max": 500.0})
    min_scale: float = field(default=0.25, metadata={"min": 0.01, "max": 16.0})
    max_scale: float = field(default=4.0, metadata={"min": 0.01, "max": 16.0})
    tile_px: int = field(default=320, metadata={"min": 32, "max": 4096})  # input size of dynamic-shape files
    overlap_px: int = field(default=32, metadata={"min": 0, "max": 1024})  # in model-input px, >= hole size
    # tiles per run where the batch is dynamic; 1 measured fastest on 2 cores (docs/bench-2026-12-18-envelope.md)
    batch: int = field(default=1, metadata={"min": 1, "max": 64})
    # tiles run at once (at most ``threads``), each on threads // tile_workers ONNX Runtime threads:
    # small tiles keep 2 threads of one run waiting on each other (2 on 2 cores: 0.83x the detector's
    # wall time, 0.95x its CPU, `python -m bench.levers --frames 32 --variants mask-seq,mask-par2`); 1 =
    # one run at a time on every thread. The detections are the same (tile order is kept)
    tile_workers: int = field(default=2, metadata={"min": 1, "max": 16})
    # run only the tiles that own a trunk-mask pixel (the others cannot add a kept detection);
    # false: every tile of the trunk's bounding box
    mask_tiles: bool = True
    # how a tile shrinks where the frame is scaled down (scale < 1): linear (detect.py's letterbox) or
    # area (a box average, as YOLOv7's training loader and `barkscan sim dataset --hole-px` shrink)
    downscale: Literal["linear", "area"] = "linear"
    # files with a dynamic input size (`barkscan export holes --dynamic-size`, as the shipped fp32 file):
    # rectangular tiles fitted to the trunk's box, each side at most the file's input side and rounded
    # up to a multiple of 32, one tile per run, so that fewer pixels run twice or as padding (0.88x the
    # detector's CPU on the envelope frames); false (and every fixed-size file): squares
    fit_tiles: bool = True
    # anchors of raw-layout files without barkscan metadata: one row of three (w, h) pairs in input px
    # per level (P3/8, P4/16, P5/32; P3 first), e.g. [[10,13, 16,30, 33,23], ...] from the model's cfg;
    # [] = none
    anchors: tuple[tuple[float, ...], ...] = field(default=(), metadata={"above": 0.0, "max": 4096.0})

    def __post_init__(self) -> None:
        if self.anchors and (len(self.anchors) > 3 or any(len(row) != 6 for row in self.anchors)):
            raise ValueError(f"anchors {[list(r) for r in self.anchors]} must be 1-3 levels x 3 (w, h) pairs in px "
                             "(a row of six numbers per level, P3 first)")
        if self.tile_px % 32:
            raise ValueError(f"tile_px {self.tile_px} must be a multiple of 32")
        if self.overlap_px >= self.tile_px:
            raise ValueError(f"overlap_px {self.overlap_px} must be below tile_px {self.tile_px}")
        if self.min_scale > self.max_scale:
            raise ValueError(f"min_scale {self.min_scale} must not exceed max_scale {self.max_scale}")


@dataclass(frozen=True)
class YoloLayout:
    kind: str  # yolov7_raw | yolov7_grid | yolov7_end2end
    input_name: str
    input_hw: tuple[int, int]
    batch: int | None  # None = dynamic
    outputs: tuple[str, ...]  # the outputs to fetch, raw ones P3 first
    anchors: np.ndarray  # [levels, na, 2] px (raw only; [levels, 0, 2] when the file and the config give none)
    hole_px: float
    color: str
    scale: float
    mean: np.ndarray
    std: np.ndarray
    anchors_from: str = ""  # "metadata", "holes.yolov7.anchors" or "" (none)
    hole_px_from: str = ""  # "metadata", "holes.yolov7.model_hole_px" or "" (unknown)
    dynamic_hw: bool = False  # the file's input height and width are symbolic (any multiple of 32 runs)


def _dim(d: object) -> int | None:
    return d if isinstance(d, int) and d > 0 else None


def _refuse_trt(path: Path) -> None:
    try:
        blob = path.read_bytes()
    except OSError as err:
        raise ModelError(f"model file not readable: {path} ({err.strerror})") from err
    if b"EfficientNMS_TRT" in blob:
        raise ModelError(f"{path} {TRT_MESSAGE}")


def _output_kind(m: LoadedModel, outs: dict, rank: dict[str, int]) -> str:
    """The contract's output kind, else the YOLOv7 export layout the outputs' ranks match."""
    if m.contract is not None:
        return m.contract.output_kind
    if len(outs) == 1 and rank[next(iter(outs))] == 2:
        return "yolov7_end2end"
    if any(r == 3 for r in rank.values()):
        return "yolov7_grid"
    if 1 <= sum(r == 5 for r in rank.values()) <= 3:
        return "yolov7_raw"
    raise ModelError(f"{m.path}: outputs {outs} match no YOLOv7 layout (raw, --grid, --grid --end2end --max-wh)")


def _fetch_names(m: LoadedModel, kind: str, outs: dict, rank: dict[str, int]) -> tuple[str, ...]:
    """The outputs to fetch for ``kind``, checked against their shapes."""
    if kind == "yolov7_end2end":
        name = "output" if "output" in outs else next(iter(outs))
        if rank[name] != 2 or _dim(outs[name][1]) not in (7, None):
            raise ModelError(f"{m.path}: end2end output {name} has shape {outs[name]}, want [num_det, 7]")
        return (name,)
    if kind == "yolov7_grid":
        grid = [n for n, r in rank.items() if r == 3]
        if not grid:
            raise ModelError(f"{m.path}: grid layout needs an output [B, N, 5+nc], got {outs}")
        return ("output",) if "output" in grid else (grid[0],)
    if kind == "yolov7_raw":
        raw = [n for n, r in rank.items() if r == 5]
        if not 1 <= len(raw) <= 3:
            raise ModelError(f"{m.path}: raw layout needs one [B, 3, ny, nx, 5+nc] output per level (1-3: P3, "
                             f"P4, P5), got {outs}")
        return tuple(raw)  # ordered by map size at decode time
    raise ModelError(f"{m.path}: output kind {kind!r} is not a YOLOv7 hole layout")


def _anchors_and_hole_px(m: LoadedModel, cfg: YoloConfig) -> tuple[object, str, float, str]:
    """Anchors and trained hole size, each with where it came from: the contract's extra metadata,
    else ``cfg.anchors`` / ``cfg.model_hole_px``; none: anchors None, hole size 0."""
    anchors: object = [list(r) for r in cfg.anchors] if cfg.anchors else None
    anchors_from = "holes.yolov7.anchors" if cfg.anchors else ""
    hole_px, hole_from = cfg.model_hole_px, "holes.yolov7.model_hole_px" if cfg.model_hole_px > 0 else ""
    c = m.contract
    if c is not None:
        try:
            if "anchors" in c.extra:
                anchors, anchors_from = json.loads(c.extra["anchors"]), "metadata"
            if "hole_px" in c.extra and float(c.extra["hole_px"]) > 0:
                hole_px, hole_from = float(c.extra["hole_px"]), "metadata"
        except (ValueError, TypeError) as err:
            raise ModelError(f"{m.path}: metadata barkscan.extra.anchors/hole_px is malformed") from err
        if anchors_from == "metadata" and cfg.anchors:
            log.warning("%s: holes.yolov7.anchors ignored: the file's metadata names its anchors", m.path)
    return anchors, anchors_from, hole_px, hole_from


def recognise_layout(m: LoadedModel, cfg: YoloConfig) -> YoloLayout:
    """Work out the output layout and preprocessing of a loaded YOLOv7 file (pure; no inference)."""
    outs = {o.name: o.shape for o in m.session.get_outputs()}
    if all(n in outs for n in TRT_OUTPUTS):
        raise ModelError(f"{m.path} {TRT_MESSAGE}")
    inp = m.session.get_inputs()[0]
    if len(inp.shape) != 4:
        raise ModelError(f"{m.path}: input {inp.name} has shape {inp.shape}, want [B, 3, H, W]")
    c = m.contract
    if c is not None and c.task != "holes":
        raise ModelError(f"{m.path}: model task is {c.task!r}, want 'holes'")
    h, w = _dim(inp.shape[2]), _dim(inp.shape[3])
    input_hw = (h, w) if h and w else (cfg.tile_px, cfg.tile_px)
    rank = {n: len(s) for n, s in outs.items()}
    kind = _output_kind(m, outs, rank)
    fetch = _fetch_names(m, kind, outs, rank)
    anchors, anchors_from, hole_px, hole_from = _anchors_and_hole_px(m, cfg)
    if anchors is None and kind == "yolov7_raw":
        raise ModelError(f"{m.path}: raw-layout YOLOv7 file (the official export.py without --grid) carries no "
                         "anchors (no barkscan.extra.anchors metadata), and the raw maps cannot be decoded without "
                         "them; set holes.yolov7.anchors to the model's anchors (a row of 3 (w, h) px pairs per "
                         "level, P3 first, as in its cfg .yaml), or re-export with --grid (the anchors are then in the "
                         "graph)")
    color, scale, mean, std = "RGB", 1.0 / 255.0, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0)
    if c is not None:
        color, scale, mean, std = c.color, c.scale, c.mean, c.std
        if c.input_hw and (h is None or w is None):
            input_hw = (int(c.input_hw[0]), int(c.input_hw[1]))
    nl = len(fetch) if kind == "yolov7_raw" else None  # grid and end2end files decode in their graph
    try:
        a = np.zeros((nl or 3, 0, 2), np.float32) if anchors is None else np.asarray(anchors, np.float32)
    except (ValueError, TypeError):  # ragged rows or not numbers
        a = np.zeros(0, np.float32)
    if (a.ndim < 1 or a.size % 6 or not 1 <= a.shape[0] <= 3 or (nl and a.shape[0] != nl)
            or not (a > 0).all()):
        want = f"{nl} row(s)" if nl else "one row per level (1-3)"
        raise ModelError(f"{m.path}: anchors {anchors} ({anchors_from}) are not {want} of positive (w, h) pairs")
    if input_hw[0] % 32 or input_hw[1] % 32:
        raise ModelError(f"{m.path}: input {input_hw} is not a multiple of 32")
    return YoloLayout(kind, inp.name, input_hw, _dim(inp.shape[0]), fetch, a.reshape(a.shape[0], -1, 2), hole_px,
                      color, float(scale), np.asarray(mean, np.float32), np.asarray(std, np.float32),
                      anchors_from=anchors_from, hole_px_from=hole_from, dynamic_hw=h is None and w is None)


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


def _score(rows: np.ndarray) -> np.ndarray:
    """detect.py: one class -> obj; several -> obj x best class."""
    return rows[:, 4] if rows.shape[1] <= 6 else rows[:, 4] * rows[:, 5:].max(1)


def decode_raw(maps: list[np.ndarray], anchors: np.ndarray, input_hw: tuple[int, int]) -> list[np.ndarray]:
    """Raw logit maps of one batch -> per image [N, 5+nc] grid rows (cx, cy, w, h px, obj, cls)."""
    maps = sorted(maps, key=lambda t: -t.shape[2])
    per_scale = []
    for i, x in enumerate(maps):
        b, na, ny, nx, no = x.shape
        stride = input_hw[0] / ny
        gy, gx = np.meshgrid(np.arange(ny, dtype=np.float32), np.arange(nx, dtype=np.float32), indexing="ij")
        y = _sigmoid(x.astype(np.float32))
        xy = (y[..., 0:2] * 2 - 0.5 + np.stack((gx, gy), -1)[None, None]) * stride
        wh = (y[..., 2:4] * 2) ** 2 * anchors[i].reshape(1, na, 1, 1, 2)
        per_scale.append(np.concatenate((xy, wh, y[..., 4:]), -1).reshape(b, -1, no))
    return list(np.concatenate(per_scale, 1))


class YoloHoleDetector:
    """``detector(rgb, trunk, hole_radius_px) -> Holes`` (source "yolov7")."""

    source = "yolov7"

    def __init__(self, config: YoloConfig = YoloConfig()):
        self.config = config
        path = Path(config.model)
        if not path.is_file():
            raise ModelError(f"model file not found: {path}")
        _refuse_trt(path)
        self.workers = max(1, min(config.tile_workers, config.threads))  # never more threads than asked
        self.model = open_session(path, max(1, config.threads // self.workers))
        self.layout = recognise_layout(self.model, config)
        self._pool: ThreadPoolExecutor | None = None
        log.info("%s: %s layout, input %s, batch %s, trained hole size %.1f px (0 = unknown)", path, self.layout.kind,
                 self.layout.input_hw, self.layout.batch or "dynamic", self.layout.hole_px)
        if not self.layout.hole_px and not config.working_hole_px:
            warn_once(path, "holes.yolov7.model_hole_px",
                      "trained hole size unknown (no barkscan.extra.hole_px metadata, as in every official "
                      "export, and holes.yolov7.model_hole_px is 0): frames run at native resolution, with more "
                      "tiles and other holes than at the trained size; set holes.yolov7.model_hole_px to the hole "
                      "diameter in px the model was trained at (`barkscan inspect FILE` shows the plan)")

    def __call__(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> Holes:
        return self.run(rgb, trunk, hole_radius_px)[0]

    def plan(self, image_wh: tuple[int, int], bbox_xyxy: tuple[float, float, float, float],
             hole_radius_px: float | None) -> tuple[float, list[Tile]]:
        """Scale and tiles for one frame (pure)."""
        cfg, lay = self.config, self.layout
        expected = 2.0 * hole_radius_px if hole_radius_px else cfg.expected_hole_px
        target = cfg.working_hole_px or lay.hole_px
        scale = hole_scale(expected, target, cfg.min_scale, cfg.max_scale) if expected > 0 and target > 0 else 1.0
        tile = source_tile_px(min(lay.input_hw), scale)  # a fitted tile's longest side
        overlap = min(int(np.ceil(cfg.overlap_px / scale)), tile - 1)
        # widen the box by half the overlap so that a hole centred on the trunk's edge is seen whole
        m = overlap / 2
        x0, y0, x1, y1 = bbox_xyxy
        box = (max(0, x0 - m), max(0, y0 - m), min(image_wh[0], x1 + m), min(image_wh[1], y1 + m))
        if not self.fits_tiles:
            return scale, tile_grid(box, image_wh, tile, overlap)
        tw = fitted_tile_px(box[2] - math.floor(box[0]), tile, overlap, image_wh[0])
        th = fitted_tile_px(box[3] - math.floor(box[1]), tile, overlap, image_wh[1])
        return scale, tile_grid(box, image_wh, (tw, th), overlap)

    @property
    def fits_tiles(self) -> bool:
        """Tiles fitted to the trunk (``fit_tiles`` on a file of dynamic input size)."""
        return self.config.fit_tiles and self.layout.dynamic_hw

    def input_hw(self, tile: Tile, scale: float) -> tuple[int, int]:
        """The model input (height, width) a tile runs at: the file's, or fitted to the tile at
        ``scale``, each side rounded up to a multiple of 32 (the letterbox pads the rest)."""
        if not self.fits_tiles:
            return self.layout.input_hw

        def side(px: int) -> int:
            return max(32, 32 * math.ceil(math.ceil(px * scale - 1e-6) / 32))

        return side(tile.height_px), side(tile.width_px)

    def run(self, rgb: np.ndarray, trunk: TrunkMask,
            hole_radius_px: float | None = None) -> tuple[Holes, DetectorSteps]:
        """Holes and what the call did: tiles, scale, preprocess / infer / postprocess ms."""
        t0 = time.perf_counter()
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise InputError(f"yolov7 hole detector needs an HxWx3 uint8 RGB image, got {rgb.dtype} {rgb.shape}")
        if trunk.mask.shape != rgb.shape[:2]:
            raise InputError(f"trunk mask {trunk.mask.shape} does not match the image {rgb.shape[:2]}")
        if trunk.empty:
            return Holes.empty(self.source), DetectorSteps(total_ms=(time.perf_counter() - t0) * 1e3)
        scale, tiles = self.plan((rgb.shape[1], rgb.shape[0]), trunk.bbox_xyxy, hole_radius_px)
        if self.config.mask_tiles:  # a centre may fall half a stride (<= the overlap) outside its tile
            tiles = tiles_on_mask(tiles, trunk.mask, int(np.ceil(self.config.overlap_px / scale)))
        step = 1 if self.fits_tiles else (self.layout.batch or self.config.batch)
        starts = range(0, len(tiles), step)
        t_runs = time.perf_counter()
        if self.workers > 1 and len(starts) > 1:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(self.workers, thread_name_prefix="yolo-tile")
            runs = list(self._pool.map(lambda k: self._run_chunk(rgb, tiles, k, step, scale), starts))
        else:
            runs = [self._run_chunk(rgb, tiles, k, step, scale) for k in starts]
        found = [f for chunk_found, _, _ in runs for f in chunk_found]  # in tile order, whoever ran them
        preprocess_ms, infer_ms = sum(r[1] for r in runs), sum(r[2] for r in runs)
        if self.workers > 1 and preprocess_ms + infer_ms > 0:  # runs overlapped: their share of the wall time
            share = (time.perf_counter() - t_runs) * 1e3 / (preprocess_ms + infer_ms)
            preprocess_ms, infer_ms = preprocess_ms * share, infer_ms * share
        t4 = time.perf_counter()
        holes = self._merge(found, trunk)
        t5 = time.perf_counter()
        return holes, DetectorSteps(n_tiles=len(tiles), scale=scale, preprocess_ms=preprocess_ms, infer_ms=infer_ms,
                                    postprocess_ms=(t5 - t4) * 1e3, total_ms=(t5 - t0) * 1e3)

    def _run_chunk(self, rgb: np.ndarray, tiles: list[Tile], k: int, step: int,
                   scale: float) -> tuple[list[tuple[np.ndarray, np.ndarray, np.ndarray]], float, float]:
        """The tiles ``k:k+step`` through the model: their detections (frame px, scores, tile index)
        that each tile owns, and the preprocess and inference ms. Safe to call from several threads
        (an ONNX Runtime session runs concurrently)."""
        lay = self.layout
        chunk = tiles[k:k + step]
        t1 = time.perf_counter()
        hw = self.input_hw(chunk[0], scale)
        batch, boxes = self._prepare(rgb, chunk, scale, step if lay.batch else len(chunk), hw)
        t2 = time.perf_counter()
        outputs = self.model.session.run(list(lay.outputs), {lay.input_name: batch})
        t3 = time.perf_counter()
        found = []
        for j, (rows, sc) in enumerate(self._detections(outputs, len(chunk), hw)):
            tile, g = chunk[j], boxes[j]
            x0, y0 = tile.xyxy[:2]
            xyxy = undo_letterbox(rows, g, None) + [x0, y0, x0, y0]  # frame px, clipped to the frame
            xyxy[:, [0, 2]] = xyxy[:, [0, 2]].clip(0, rgb.shape[1])
            xyxy[:, [1, 3]] = xyxy[:, [1, 3]].clip(0, rgb.shape[0])
            centre = np.column_stack(((xyxy[:, 0] + xyxy[:, 2]) / 2, (xyxy[:, 1] + xyxy[:, 3]) / 2))
            own = tile.owns(centre)
            found.append((xyxy[own], sc[own], np.full(int(own.sum()), k + j)))
        return found, (t2 - t1) * 1e3, (t3 - t2) * 1e3

    def _prepare(self, rgb: np.ndarray, tiles: list[Tile], scale: float, n: int,
                 hw: tuple[int, int]) -> tuple[np.ndarray, list[Letterbox]]:
        lay = self.layout
        H, W = hw
        batch = np.full((n, 3, H, W), 114, np.float32)
        geoms = []
        interp = cv2.INTER_AREA if self.config.downscale == "area" else cv2.INTER_LINEAR
        for j, t in enumerate(tiles):
            x0, y0, x1, y1 = t.xyxy
            img, g = letterbox(rgb[y0:y1, x0:x1], (H, W), max_ratio=scale, downscale=interp)
            if lay.color == "BGR":
                img = img[..., ::-1]
            batch[j] = img.transpose(2, 0, 1)
            geoms.append(g)
        batch *= lay.scale
        if lay.mean.any() or (lay.std != 1).any():
            batch = (batch - lay.mean.reshape(1, 3, 1, 1)) / lay.std.reshape(1, 3, 1, 1)
        return batch, geoms

    def _detections(self, outputs: list[np.ndarray], n: int,
                    hw: tuple[int, int]) -> Iterator[tuple[np.ndarray, np.ndarray]]:
        """Per tile: (xyxy letterboxed px [k, 4], score [k]) after the confidence threshold and NMS."""
        lay, cfg = self.layout, self.config
        if lay.kind == "yolov7_end2end":
            det = np.asarray(outputs[0], np.float32).reshape(-1, 7)
            for j in range(n):
                d = det[(det[:, 0] == j) & (det[:, 6] >= cfg.conf_threshold)]
                yield d[:, 1:5], d[:, 6]
            return
        if lay.kind == "yolov7_raw":
            per_image = decode_raw(outputs, lay.anchors, hw)
        else:
            per_image = list(np.asarray(outputs[0], np.float32))
        for j in range(n):
            rows = per_image[j]
            sc = _score(rows)
            rows, sc = rows[sc >= cfg.conf_threshold], sc[sc >= cfg.conf_threshold]
            xyxy = np.column_stack((rows[:, 0] - rows[:, 2] / 2, rows[:, 1] - rows[:, 3] / 2,
                                    rows[:, 0] + rows[:, 2] / 2, rows[:, 1] + rows[:, 3] / 2))
            keep = nms(xyxy, sc, cfg.iou_threshold) if len(sc) else np.zeros(0, np.int64)
            yield xyxy[keep], sc[keep]

    def _merge(self, found: list[tuple[np.ndarray, np.ndarray, np.ndarray]], trunk: TrunkMask) -> Holes:
        """The tiles' detections (xyxy frame px, score, tile index) merged: NMS across tiles, then
        those centred outside the trunk mask dropped, best first."""
        if not found:
            return Holes.empty(self.source)
        xyxy = np.concatenate([f[0] for f in found]).reshape(-1, 4)
        score = np.concatenate([f[1] for f in found]).astype(np.float32)
        tile = np.concatenate([f[2] for f in found])
        if len(score):  # within a tile NMS already ran (as detect.py); here only across tiles
            keep = nms(xyxy, score, self.config.iou_threshold, tile)
            xyxy, score = xyxy[keep], score[keep]
        cx, cy = (xyxy[:, 0] + xyxy[:, 2]) / 2, (xyxy[:, 1] + xyxy[:, 3]) / 2
        h, w = trunk.mask.shape
        inside = trunk.mask[np.clip(cy.astype(int), 0, h - 1), np.clip(cx.astype(int), 0, w - 1)]
        radius = ((xyxy[:, 2] - xyxy[:, 0]) + (xyxy[:, 3] - xyxy[:, 1])) / 4
        order = np.argsort(-score[inside], kind="stable")
        return Holes(np.column_stack((cx, cy))[inside][order].astype(np.float32),
                     radius[inside][order].astype(np.float32), score[inside][order], self.source)
