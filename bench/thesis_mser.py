"""The thesis-style MSER hole detector (thesis ch. 4), as a speed baseline: no working-scale
reduction, no seed windows, everything at full camera resolution.

    RGB -> gray (full frame) -> CLAHE (clip 0.8, 8x8 tiles) -> OpenCV MSER over the whole frame
        -> per region: circularity r_in / r_enc, ring (ellipse inflated by 15 px) contrast,
           histogram intersection, mean_blob < 0.3 x mean_image -> Holes

Parameters follow the thesis text: CLAHE clip limit 0.8 with an 8x8 grid, ring inflation 15 px,
dark ratio 0.3 of the image mean; MSER keeps OpenCV's defaults (delta 5, max variation 0.25,
min diversity 0.2) with the area bounds set for 2-3 mm holes at full resolution. The filters
are applied cheapest first (dark ratio, then circularity, ring, histogram); they are all "and",
so the result is the thesis' and only the baseline gets faster, never slower.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from runtime.records import Holes, TrunkMask


@dataclass(frozen=True)
class ThesisMserConfig:
    clahe_clip_limit: float = 0.8
    clahe_tiles: int = 8
    delta: int = 5
    min_area_px: int = 30
    max_area_px: int = 3000
    max_variation: float = 0.25
    min_diversity: float = 0.2
    circularity_min: float = 0.5
    ring_inflation_px: float = 15.0
    ring_contrast_min: float = 30.0
    hist_intersection_max: float = 0.3
    dark_ratio: float = 0.3


class ThesisMserDetector:
    """``detector(rgb, trunk, hole_radius_px) -> Holes`` over the full-resolution frame."""

    source = "mser-thesis"

    def __init__(self, config: ThesisMserConfig | None = None) -> None:
        self.config = config or ThesisMserConfig()
        c = self.config
        self._mser = cv2.MSER.create(delta=c.delta, min_area=c.min_area_px, max_area=c.max_area_px,
                                     max_variation=c.max_variation, min_diversity=c.min_diversity)
        self._clahe = cv2.createCLAHE(clipLimit=c.clahe_clip_limit, tileGridSize=(c.clahe_tiles, c.clahe_tiles))

    def __call__(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> Holes:
        c = self.config
        if trunk.empty:
            return Holes.empty(self.source)
        gray = self._clahe.apply(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY))
        masked = gray.copy()
        masked[~trunk.mask] = 255  # the trunk only; white background holds no dark region
        regions, _ = self._mser.detectRegions(masked)
        image_mean = float(cv2.mean(gray, trunk.mask.view(np.uint8))[0])
        h, w = gray.shape
        found = []
        for region in regions:
            pts = np.asarray(region)  # [n, 2] x, y
            xs, ys = pts[:, 0], pts[:, 1]
            vals = gray[ys, xs]
            mean_blob = float(vals.mean())
            if mean_blob >= c.dark_ratio * image_mean:  # (c)
                continue
            x0, y0, x1, y1 = int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1
            blob = np.zeros((y1 - y0 + 2, x1 - x0 + 2), np.uint8)
            blob[ys - y0 + 1, xs - x0 + 1] = 1
            r_in = float(cv2.distanceTransform(blob, cv2.DIST_L2, 5).max())
            (cx, cy), r_enc = cv2.minEnclosingCircle(pts.astype(np.float32).reshape(-1, 1, 2))
            if r_enc <= 0 or r_in / r_enc < c.circularity_min:  # circularity
                continue
            if len(pts) < 5:
                continue
            (ex, ey), (ea, eb), angle = cv2.fitEllipse(pts.astype(np.float32).reshape(-1, 1, 2))
            pad = int(np.ceil(c.ring_inflation_px + max(ea, eb) / 2)) + 2
            px0, py0, px1, py1 = max(0, x0 - pad), max(0, y0 - pad), min(w, x1 + pad), min(h, y1 + pad)
            ring = np.zeros((py1 - py0, px1 - px0), np.uint8)
            axes = (int(round(ea / 2 + c.ring_inflation_px)), int(round(eb / 2 + c.ring_inflation_px)))
            cv2.ellipse(ring, (int(round(ex - px0)), int(round(ey - py0))), axes, angle, 0, 360, 1, -1)
            ring[ys - py0, xs - px0] = 0
            ring &= trunk.mask[py0:py1, px0:px1].view(np.uint8)
            ring_vals = gray[py0:py1, px0:px1][ring.view(bool)]
            if ring_vals.size == 0 or float(ring_vals.mean()) - mean_blob <= c.ring_contrast_min:  # (a)
                continue
            h_in = np.bincount(vals, minlength=256) / vals.size
            h_out = np.bincount(ring_vals, minlength=256) / ring_vals.size
            if float(np.minimum(h_in, h_out).sum()) >= c.hist_intersection_max:  # (b)
                continue
            found.append((cx, cy, r_enc))
        if not found:
            return Holes.empty(self.source)
        return Holes.from_circles(np.asarray(found, np.float32), self.source)
