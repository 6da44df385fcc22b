"""YOLOv7 + MSER hole fusion (thesis future work, ch. 6.1): two detectors that fail differently.

YOLOv7 runs down to ``holes.yolov7.fusion_low``; its candidates are paired with the MSER detector's
holes (CLAHE, circularity and intensity filters) lying within ``max(r_yolo, r_mser,
fusion_confirm_px)`` of them. ``fusion_rule``:

* ``agree`` (default): a hole is kept only when both detectors found it, one-to-one (``pair_holes``),
  scored by the noisy-OR ``1 - (1 - s_yolo)(1 - s_mser)``, at YOLOv7's position and size. The two
  detectors' false positives rarely coincide (a YOLOv7 texture false alarm is seldom round and dark
  enough for MSER's filters, MSER's sunlit shadow pits seldom look like a hole to YOLOv7), so the
  kept holes are nearly all true: on the 25 held-out bench frames precision 1.00 at recall 0.70 with
  the retrained YOLOv7 (F1 0.82 against YOLOv7's 0.84), no false hole on a healthy frame (see
  ``models/holes-yolov7-tiny.md``). That purity is what the tree classifier needs.
* ``confirm``: a YOLOv7 candidate at or above ``conf_threshold`` is kept alone, a weaker one only
  when an MSER hole confirms it (noisy-OR with the best such hole). It adds MSER-confirmed weak holes
  to YOLOv7 and measured worse than YOLOv7 alone; kept for comparison.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from runtime.records import Holes, TrunkMask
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


class FusionHoleDetector:
    """``detector(rgb, trunk, hole_radius_px) -> Holes`` by ``config.fusion_rule`` (module doc)."""

    source = "fusion"

    def __init__(self, config: YoloConfig, mser) -> None:
        self.config = config
        self.yolo = YoloHoleDetector(dataclasses.replace(config, conf_threshold=min(config.fusion_low,
                                                                                     config.conf_threshold)))
        self.mser = mser

    def __call__(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> Holes:
        return self.run(rgb, trunk, hole_radius_px)[0]

    def run(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> tuple[Holes, dict]:
        """Holes and per-step milliseconds: YOLOv7's own steps (tiles, preprocess, infer,
        postprocess), then ``mser_ms`` and ``pair_ms``; ``total_ms`` covers all of them."""
        t0 = time.perf_counter()
        cand, timings = self.yolo.run(rgb, trunk, hole_radius_px)
        timings = {**timings, "mser_ms": 0.0, "pair_ms": 0.0}
        if not len(cand):
            holes = Holes.empty(self.source)
        else:
            t1 = time.perf_counter()
            near = getattr(self.mser, "near", None) if self.config.fusion_rule == "agree" else None
            blobs = (near(rgb, trunk, hole_radius_px, cand, self.config.fusion_confirm_px) if near is not None
                     else self.mser(rgb, trunk, hole_radius_px))  # agree: MSER only where YOLOv7 saw something
            t2 = time.perf_counter()
            holes = self._agree(cand, blobs) if self.config.fusion_rule == "agree" else self._confirm(cand, blobs)
            timings["mser_ms"], timings["pair_ms"] = (t2 - t1) * 1e3, (time.perf_counter() - t2) * 1e3
        timings["total_ms"] = (time.perf_counter() - t0) * 1e3
        return holes, timings

    def _agree(self, cand: Holes, blobs: Holes) -> Holes:
        iy, im = pair_holes(cand, blobs, self.config.fusion_confirm_px)
        score = noisy_or(cand.score[iy], blobs.score[im])
        order = np.argsort(-score, kind="stable")
        iy = iy[order]
        return Holes(cand.xy_px[iy], cand.radius_px[iy], score[order], self.source)

    def _confirm(self, cand: Holes, blobs: Holes) -> Holes:
        score = cand.score.copy()
        keep = score >= self.config.conf_threshold
        if len(blobs):
            d = np.linalg.norm(cand.xy_px[:, None, :] - blobs.xy_px[None, :, :], axis=2)
            near = d <= np.maximum(cand.radius_px, self.config.fusion_confirm_px)[:, None]
            confirmed = near.any(1)
            best = np.where(near, blobs.score[None, :], 0.0).max(1)
            score = np.where(confirmed, noisy_or(score, best), score).astype(np.float32)
            keep |= confirmed
        return Holes(cand.xy_px[keep], cand.radius_px[keep], score[keep], self.source)
