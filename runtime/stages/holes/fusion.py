"""YOLOv7 + MSER hole fusion (thesis future work, ch. 6.1): two detectors that fail differently.

Its settings are ``holes.fusion`` (``FusionConfig``); YOLOv7 and MSER keep their own sections, except
that the fusion may run its own YOLOv7 file (``holes.fusion.yolov7_model``; null: ``holes.yolov7.model``),
so that the YOLOv7 detector and the fusion each run the file their classifier fit was made with.
YOLOv7 runs down to ``yolov7_low``; its candidates are paired with the MSER detector's holes
(CLAHE, circularity and intensity filters) lying within ``max(r_yolo, r_mser, pair_px)`` of them.
``rule``:

* ``agree`` (default): a hole is kept only when both detectors found it, one-to-one (``pair_holes``),
  scored by the noisy-OR ``1 - (1 - s_yolo)(1 - s_mser)``, at YOLOv7's position and size. The two
  detectors' false positives rarely coincide (a YOLOv7 texture false alarm is seldom round and dark
  enough for MSER's filters, MSER's sunlit shadow pits seldom look like a hole to YOLOv7), so the
  kept holes are purer than either detector's alone, which is what the tree classifier needs
  (measured precision and recall: ``models/holes-yolov7-tiny.md``).
* ``confirm``: a YOLOv7 candidate at or above ``conf_threshold`` is kept alone, a weaker one only
  when an MSER hole confirms it (noisy-OR with the best such hole). It adds MSER-confirmed weak holes
  to YOLOv7; kept for comparison (the model card has its scores).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from runtime.records import DetectorSteps, Holes, TrunkMask
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector


def pair_holes(a: Holes, b: Holes, min_px: float) -> tuple[np.ndarray, np.ndarray]:
    """One-to-one pairs (indices into ``a``, into ``b``) of holes whose centres lie within
    ``max(r_a, r_b, min_px)`` of each other; closest pairs first, ties broken by position and
    radius, so the result does not depend on the order of either list."""
    if not len(a) or not len(b):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    axy, bxy = np.asarray(a.xy_px, np.float64), np.asarray(b.xy_px, np.float64)
    d = np.linalg.norm(axy[:, None, :] - bxy[None, :, :], axis=2)
    limit = np.maximum(np.maximum(np.asarray(a.radius_px, np.float64)[:, None],
                                  np.asarray(b.radius_px, np.float64)[None, :]), min_px)
    ia, ib = np.nonzero(d <= limit)
    ar, br = np.asarray(a.radius_px, np.float64), np.asarray(b.radius_px, np.float64)
    order = np.lexsort((br[ib], bxy[ib, 1], bxy[ib, 0], ar[ia], axy[ia, 1], axy[ia, 0], d[ia, ib]))
    used_a, used_b = np.zeros(len(a), bool), np.zeros(len(b), bool)
    out_a, out_b = [], []
    for i, j in zip(ia[order], ib[order]):
        if not used_a[i] and not used_b[j]:
            used_a[i] = used_b[j] = True
            out_a.append(i)
            out_b.append(j)
    return np.asarray(out_a, np.int64), np.asarray(out_b, np.int64)


def noisy_or(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return (1.0 - (1.0 - np.asarray(p, np.float64)) * (1.0 - np.asarray(q, np.float64))).astype(np.float32)


@dataclass(frozen=True)
class FusionConfig:
    """``holes.fusion``: how YOLOv7's and MSER's holes are combined (``holes.detector: fusion``)."""

    rule: Literal["agree", "confirm"] = "agree"  # agree: both found it; confirm: MSER confirms weak YOLOv7 holes
    yolov7_low: float = field(default=0.25, metadata={"min": 0.0, "max": 1.0})  # YOLOv7 candidates from this score
    pair_px: float = field(default=3.0, metadata={"min": 0.0, "max": 100.0})  # pairing distance floor, px
    # the fusion's own YOLOv7 ONNX file: the three-head file its shipped fit was made with; null: holes.yolov7.model
    yolov7_model: Path | None = Path("models/holes-yolov7-tiny.onnx")

    def yolo(self, yolo: YoloConfig) -> YoloConfig:
        """The YOLOv7 section the fusion runs: ``yolo`` with the fusion's own file, where it names one."""
        return yolo if self.yolov7_model is None else dataclasses.replace(yolo, model=self.yolov7_model)


class FusionHoleDetector:
    """``detector(rgb, trunk, hole_radius_px) -> Holes`` by ``fusion.rule`` (module doc)."""

    source = "fusion"

    def __init__(self, yolo: YoloConfig, fusion: FusionConfig,
                 mser: Callable[[np.ndarray, TrunkMask, float | None], Holes]) -> None:
        yolo = fusion.yolo(yolo)
        self.yolo_config, self.config = yolo, fusion
        self.yolo = YoloHoleDetector(dataclasses.replace(yolo, conf_threshold=min(fusion.yolov7_low,
                                                                                   yolo.conf_threshold)))
        self.mser = mser

    def __call__(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> Holes:
        return self.run(rgb, trunk, hole_radius_px)[0]

    def run(self, rgb: np.ndarray, trunk: TrunkMask,
            hole_radius_px: float | None = None) -> tuple[Holes, DetectorSteps]:
        """Holes and what the call did: YOLOv7's own steps (tiles, preprocess, infer, postprocess),
        then ``mser_ms`` and ``pair_ms``; ``total_ms`` covers all of them."""
        t0 = time.perf_counter()
        cand, steps = self.yolo.run(rgb, trunk, hole_radius_px)
        mser_ms = pair_ms = 0.0
        if not len(cand):
            holes = Holes.empty(self.source)
        else:
            t1 = time.perf_counter()
            near = getattr(self.mser, "near", None) if self.config.rule == "agree" else None
            blobs = (near(rgb, trunk, hole_radius_px, cand, self.config.pair_px) if near is not None
                     else self.mser(rgb, trunk, hole_radius_px))  # agree: MSER only where YOLOv7 saw something
            t2 = time.perf_counter()
            holes = self._agree(cand, blobs) if self.config.rule == "agree" else self._confirm(cand, blobs)
            mser_ms, pair_ms = (t2 - t1) * 1e3, (time.perf_counter() - t2) * 1e3
        total_ms = (time.perf_counter() - t0) * 1e3
        return holes, dataclasses.replace(steps, mser_ms=mser_ms, pair_ms=pair_ms, total_ms=total_ms)

    def _agree(self, cand: Holes, blobs: Holes) -> Holes:
        iy, im = pair_holes(cand, blobs, self.config.pair_px)
        score = noisy_or(cand.score[iy], blobs.score[im])
        order = np.argsort(-score, kind="stable")
        iy = iy[order]
        return Holes(cand.xy_px[iy], cand.radius_px[iy], score[order], self.source)

    def _confirm(self, cand: Holes, blobs: Holes) -> Holes:
        score = cand.score.copy()
        keep = score >= self.yolo_config.conf_threshold
        if len(blobs):
            d = np.linalg.norm(cand.xy_px[:, None, :] - blobs.xy_px[None, :, :], axis=2)
            near = d <= np.maximum(cand.radius_px, self.config.pair_px)[:, None]
            confirmed = near.any(1)
            best = np.where(near, blobs.score[None, :], 0.0).max(1)
            score = np.where(confirmed, noisy_or(score, best), score).astype(np.float32)
            keep |= confirmed
        return Holes(cand.xy_px[keep], cand.radius_px[keep], score[keep], self.source)
