"""MSER hole detector, as in thesis ch. 4, made fast for 5 MP frames.

    RGB -> gray -> (crop to the trunk, resize to the working scale) -> CLAHE -> MSER (dark regions)
        -> circularity filter -> (a) ring contrast, (b) histogram intersection, (c) dark ratio
        -> (d) isolation (not the end of a longer shadow; blob_filters.grown_extent)
        -> nested duplicates merged -> detections outside the trunk mask dropped -> Holes

Working scale: the expected hole radius in full-frame px comes from physics
(``0.5 * 2.5 mm * fx / distance``); the crop is downsampled so that it becomes
``target_radius_px`` (never upsampled), and MSER's area bounds are the areas of the accepted hole
diameters (``hole_diameter_min_m`` .. ``hole_diameter_max_m``) at that scale.

Speed: filter (c) keeps a region only if its mean is below ``dark_ratio x trunk mean``, and
filter (a) only if its mean is below its ring's mean minus ``ring_contrast_min``; so the darkest
pixel of every region that can survive is a local minimum below both levels (the ring's mean is at
most the local maximum around it). MSER therefore runs only in small windows around such "seed"
pixels (dilated by the largest accepted hole diameter plus a margin), not on the whole trunk.
Regions are local, so this gives the same regions as a whole-image MSER up to regions that would
leave their window (far larger than any accepted hole).

The detector touches no global OpenCV state: the entry point pins ``cv2.setNumThreads``.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Literal

import cv2
import numpy as np

from runtime.errors import InputError
from runtime.records import Holes, TrunkMask
from runtime.stages.holes.blob_filters import grown_extent
from runtime.stages.holes.geometry import (
    IPS_HOLE_DIAMETER_M,
    BarkView,
    WorkingScale,
    bark_radii,
    choose_working_scale,
    circularity_upper_bound,
    merge_nested,
)

log = logging.getLogger(__name__)

# one MSER window: (its regions, each a point array in window coords; x, y of the window in the crop)
_Window = tuple[Sequence[Any], int, int]


@dataclass(frozen=True)
class MserConfig:
    """Every threshold of the MSER hole detector (thesis ch. 4, ``config_real_data.yml``).

    Pixel quantities are at the working scale unless the name says full-frame. Filters, as in the
    thesis: ``c = r_inscribed / r_enclosing >= circularity_min``; (a) the blob's moment ellipse
    inflated by ``ring_inflation_px`` minus the blob is its ring, keep if ``mean_ring - mean_blob >
    ring_contrast_min``; (b) keep if the intersection ``sum min(I_j, O_j) / sum O_j`` of the blob's
    and the ring's normalised ``hist_bins``-bin histograms is below ``hist_intersection_max``;
    (c) keep if ``mean_blob < dark_ratio x`` the trunk's mean. ``score`` is the mean of the four
    margins (0 at a threshold, 1 far past it); below ``min_score`` a blob is dropped.
    (d), beyond the thesis (its future work on false holes): grown ``isolation_level`` of the way
    up to the surrounding bark, the dark set holding the blob must span at most
    ``isolation_extent_max`` blob diameters; it is a pass/fail test and does not enter the score.
    Tuned like the rest on seeds 900000..900039 (level 0.5 / extent 1.3).

    Defaults: CLAHE 0.8 / 8x8 as in the thesis; the rest tuned by ``python -m calib.tune_mser``
    (coordinate descent on F1 minus 0.02 x false holes per healthy frame) on sim seeds
    900000..900039 (``sim.random_frame``, frame i lighting ``LIGHTINGS[i % 5]``, every third tree
    healthy), never on the bench's test seeds. Shapes are measured on the bark (foreshortening
    undone, ``bark_plane_shape``) and on a 4x finer grid (``circularity_supersample``), which is
    what lets the circularity threshold sit at 0.4 without admitting cracks. The thesis' 15 px
    ring and 0.3 dark ratio are at its own scale and for clean lab logs; here holes are 2-6 px in
    radius and blurred, so their darkest MSER region has a mean of 0.2-0.5 x the trunk's. With 256
    bins filter (b) barely acts on blobs of ~10-30 pixels.
    """

    # working scale
    # expected hole radius after downsampling
    target_radius_px: float = field(default=4.0, metadata={"min": 1.5, "max": 20.0})
    # full-frame, distance unknown
    nominal_hole_radius_px: float = field(default=3.6, metadata={"min": 0.5, "max": 200.0})
    # accepted equivalent diameter of a blob (Ips typographus: 2-3 mm; a blurred hole's darkest
    # MSER region is smaller); sets MSER's area bounds at the working scale
    hole_diameter_min_m: float = field(default=0.0015, metadata={"min": 0.0001, "max": 0.02})
    hole_diameter_max_m: float = field(default=0.003, metadata={"min": 0.0001, "max": 0.05})
    # CLAHE (thesis: clip limit 0.8, 8x8 tiles)
    clahe_clip_limit: float = field(default=0.8, metadata={"min": 0.0, "max": 40.0})
    clahe_tile: int = field(default=8, metadata={"min": 1, "max": 64})  # tiles across the FULL frame, each way
    # MSER
    delta: int = field(default=2, metadata={"min": 1, "max": 64})
    min_area_px: int = field(default=5, metadata={"min": 1, "max": 10000})  # floor under the physics bound
    max_area_px: int = field(default=2000, metadata={"min": 2, "max": 1000000})  # ceiling over it
    max_variation: float = field(default=0.5, metadata={"min": 0.0, "max": 10.0})
    # applied by us (OpenCV ignores it on gray)
    min_diversity: float = field(default=0.1, metadata={"min": 0.0, "max": 1.0})
    # circularity c = r_inscribed / r_enclosing
    circularity_min: float = field(default=0.4, metadata={"min": 0.0, "max": 1.0})
    # measure r_inscribed / r_enclosing on a grid this many times finer (the region as pixel
    # squares, not pixel centres: geometry.bark_radii); 1 = on pixel centres
    circularity_supersample: int = field(default=4, metadata={"min": 1, "max": 8})
    # intensity filters
    ring_inflation_px: float = field(default=1.5, metadata={"min": 1.0, "max": 100.0})  # thesis: 15 px at its scale
    ring_contrast_min: float = field(default=20.0, metadata={"min": 0.0, "max": 255.0})  # mean_ring - mean_blob
    hist_intersection_max: float = field(default=0.2, metadata={"min": 0.0, "max": 1.0})
    hist_bins: int = field(default=256, metadata={"min": 2, "max": 256})  # thesis: 256; a power of 2
    dark_ratio: float = field(default=0.5, metadata={"min": 0.01, "max": 1.0})  # mean_blob < ratio * reference
    # (c)'s reference level: "trunk" (thesis: the trunk's mean) or "ring" (the mean of (a)'s ring:
    # dark against the bark around it, whatever the light falling on that patch of bark)
    dark_reference: Literal["trunk", "ring"] = "trunk"
    min_score: float = field(default=0.4, metadata={"min": 0.0, "max": 1.0})
    # (d) isolation (blob_filters.grown_extent): grown isolation_level of the way from the blob's
    # mean up to the surrounding bark's median, the dark set holding the blob must stay within
    # isolation_extent_max blob diameters (a pit stays compact; a crack-shadow end joins its long
    # shadow). isolation_extent_max >= 10 turns the filter off.
    isolation_level: float = field(default=0.5, metadata={"min": 0.0, "max": 1.0})
    isolation_extent_max: float = field(default=1.3, metadata={"min": 0.5, "max": 100.0})
    # bark-plane shape: a round hole near the trunk's sides images as an ellipse squashed across
    # the trunk by cos(view angle) (geometry.BarkView, from the trunk mask); circularity, MSER's
    # lower area bound and the isolation extent are measured on the bark (unsquashed) when on.
    # view_cos_min floors the cos (holes seen more obliquely are slivers nobody can judge).
    bark_plane_shape: bool = True
    view_cos_min: float = field(default=0.25, metadata={"min": 0.05, "max": 1.0})
    # speed: MSER windows split over this many threads (OpenCV's own threads: cv2.setNumThreads);
    # 2, the companion computer's cores (same detections; the speed-up is in the bench notes)
    threads: int = field(default=2, metadata={"min": 1, "max": 16})

    def __post_init__(self) -> None:
        if self.hole_diameter_min_m >= self.hole_diameter_max_m:
            raise ValueError(
                f"hole_diameter_min_m ({self.hole_diameter_min_m}) must be below hole_diameter_max_m "
                f"({self.hole_diameter_max_m})"
            )
        if self.hist_bins & (self.hist_bins - 1):
            raise ValueError(f"hist_bins must be a power of 2 (2 .. 256), got {self.hist_bins}")
        if self.min_area_px >= self.max_area_px:
            raise ValueError(f"min_area_px ({self.min_area_px}) must be below max_area_px ({self.max_area_px})")


@dataclass(frozen=True)
class _Work:
    """The trunk crop at the working scale."""

    gray: np.ndarray  # CLAHE'd, uint8
    mask: np.ndarray  # uint8 0/1
    origin_xy: tuple[int, int]  # full-frame position of the crop's top-left corner
    scale: WorkingScale
    factor_xy: tuple[float, float]  # working px per full-frame px, as resized (close to scale.scale)
    trunk_mean: float
    bright: np.ndarray  # gray's maximum over `reach` px around each pixel (MserHoleDetector._reach)
    view: BarkView | None  # None: shapes measured in the image (bark_plane_shape off)

    def cos_view(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        if self.view is None:
            return np.ones(np.broadcast(np.asarray(x), np.asarray(y)).shape)
        return self.view.cos_view(x, y)


class MserHoleDetector:
    """``detector(rgb, trunk, hole_radius_px) -> Holes`` (source "mser", full-frame px)."""

    source = "mser"

    def __init__(self, config: MserConfig | None = None) -> None:
        self.config = config or MserConfig()
        self._threads = self.config.threads
        self._pool = ThreadPoolExecutor(self._threads) if self._threads > 1 else None

    def __call__(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None = None) -> Holes:
        _check_inputs(rgb, trunk, hole_radius_px)
        work = self._prepare(rgb, trunk, hole_radius_px)
        if work is None:
            return Holes.empty(self.source)
        return self._filter(work, self._regions(work))

    def near(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None, points: Holes,
             reach_px: float) -> Holes:
        """The holes this detector finds whose centre can lie within ``max(r, reach_px)`` of one of
        ``points`` (full-frame px; r: the point's radius), looking only there: MSER runs in windows
        around the dark seeds near the points instead of all of the trunk's. A hole found this way
        is found by ``__call__`` too; the fusion (``runtime/stages/holes/fusion.py``) pairs them."""
        _check_inputs(rgb, trunk, hole_radius_px)
        if not len(points):
            return Holes.empty(self.source)
        work = self._prepare(rgb, trunk, hole_radius_px)
        if work is None:
            return Holes.empty(self.source)
        fx, fy = work.factor_xy
        ox, oy = work.origin_xy
        f = (fx + fy) / 2
        xy = np.column_stack([(points.xy_px[:, 0] - ox + 0.5) * fx - 0.5, (points.xy_px[:, 1] - oy + 0.5) * fy - 0.5])
        # a hole pairs when its centre is within max(r, r_hole, reach_px) of the point, and its
        # darkest pixel (its seed) lies within its radius of that centre
        reach = np.maximum(np.asarray(points.radius_px, np.float64), reach_px) * f + 2 * work.scale.radius_max_px + 2
        allowed = np.zeros_like(work.mask)
        for (x, y), r in zip(xy, reach):
            cv2.circle(allowed, (int(round(x)), int(round(y))), int(math.ceil(r)), 1, -1)
        return self._filter(work, self._regions(work, allowed))

    # -- stages ---------------------------------------------------------------------------------

    def _prepare(self, rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None) -> _Work | None:
        cfg = self.config
        if trunk.empty or not trunk.mask.any():
            return None
        x0, y0, x1, y1 = _bbox(trunk)
        if x1 <= x0 or y1 <= y0:
            return None
        r_full = cfg.nominal_hole_radius_px if hole_radius_px is None else float(hole_radius_px)
        ws = choose_working_scale(
            r_full, cfg.target_radius_px, (cfg.hole_diameter_min_m, cfg.hole_diameter_max_m), IPS_HOLE_DIAMETER_M
        )
        gray = cv2.cvtColor(np.ascontiguousarray(rgb[y0:y1, x0:x1]), cv2.COLOR_RGB2GRAY)
        mask: np.ndarray = trunk.mask[y0:y1, x0:x1].view(np.uint8)
        if ws.scale != 1.0:
            size = (max(1, round((x1 - x0) * ws.scale)), max(1, round((y1 - y0) * ws.scale)))
            interp = cv2.INTER_AREA if ws.scale < 1.0 else cv2.INTER_LINEAR
            gray = cv2.resize(gray, size, interpolation=interp)
            mask = cv2.resize(mask, size, interpolation=cv2.INTER_NEAREST)
        else:
            mask = np.ascontiguousarray(mask)
        factor = (gray.shape[1] / (x1 - x0), gray.shape[0] / (y1 - y0))
        inside = mask.astype(bool)
        if not inside.any():
            return None
        # keep the background out of CLAHE's tile histograms: fill it with the trunk's median
        hist = cv2.calcHist([gray], [0], mask, [256], [0, 256]).ravel()
        gray = gray.copy()
        gray[~inside] = np.uint8(np.searchsorted(np.cumsum(hist), hist.sum() / 2))
        # CLAHE tiles are 1/clahe_tile of the full frame each way (thesis: an 8x8 grid over the
        # frame), so the clip limit acts the same whatever the crop size and the working scale
        fh, fw = rgb.shape[:2]
        grid = (max(1, round(cfg.clahe_tile * (x1 - x0) / fw)), max(1, round(cfg.clahe_tile * (y1 - y0) / fh)))
        gray = cv2.createCLAHE(clipLimit=cfg.clahe_clip_limit, tileGridSize=grid).apply(gray)
        view = None
        if cfg.bark_plane_shape:
            view = BarkView.of_mask(mask, trunk.width_px * factor[0], cfg.view_cos_min, cut_left=x0 == 0,
                                    cut_right=x1 == fw)
        bright = cv2.dilate(gray, _box(self._reach(ws)))
        return _Work(gray, mask, (x0, y0), ws, factor, float(cv2.mean(gray, mask)[0]), bright, view)

    def _reach(self, ws: WorkingScale) -> int:
        """How far from a region's darkest pixel its ring can reach (px at the working scale)."""
        return math.ceil(3 * ws.radius_max_px + self.config.ring_inflation_px + 2)

    def _mser(self, ws: WorkingScale) -> "cv2.MSER":
        cfg = self.config
        # a hole seen obliquely covers cos(view) of its face-on area: the lower bound allows the
        # most oblique view; the bark-plane area is checked per region in _filter
        squash = cfg.view_cos_min if cfg.bark_plane_shape else 1.0
        a_min = max(cfg.min_area_px, math.floor(ws.area_min_px * squash))
        a_max = min(cfg.max_area_px, max(a_min + 1, math.ceil(ws.area_max_px)))
        mser = cv2.MSER.create(
            delta=cfg.delta,
            min_area=int(a_min),
            max_area=int(a_max),
            max_variation=cfg.max_variation,
            min_diversity=cfg.min_diversity,
        )
        mser.setPass2Only(True)  # one pass over the inverted image: dark regions only
        return mser

    def _regions(self, work: _Work, allowed: np.ndarray | None = None) -> list[_Window]:
        """MSER regions in windows around dark seeds (only those where ``allowed``, uint8 0/1 at the
        working scale, is set): per window, (regions in window coords, x, y of the window in the
        crop)."""
        cfg = self.config
        inv = 255 - work.gray
        inv[work.mask == 0] = 0  # never part of a dark region before the very last level
        g = work.gray
        # seeds: the darkest pixel of every region that can survive. It is a 3x3 local minimum
        # (the region is a connected component of a level set); (c) puts it below dark_ratio x the
        # trunk mean (or x the ring's mean, which is at most the local maximum `bright`); (a) below
        # the ring's mean - ring_contrast_min, and the ring lies within `reach` px of it, so below
        # the local maximum over that reach - ring_contrast_min.
        r_max = work.scale.radius_max_px
        # OpenCV takes a scalar as the second operand; its stubs only list arrays
        below_ring = cv2.subtract(work.bright, int(cfg.ring_contrast_min))  # type: ignore[call-overload]
        seeds: np.ndarray = cv2.compare(g, below_ring, cv2.CMP_LT)
        seeds &= cv2.compare(g, cv2.erode(g, _box(1)), cv2.CMP_LE)
        if cfg.dark_reference == "trunk":
            seeds &= cv2.threshold(g, math.ceil(cfg.dark_ratio * work.trunk_mean) - 1, 255, cv2.THRESH_BINARY_INV)[1]
        else:
            # + 1: convertScaleAbs rounds, and the seeds must stay a superset of the darkest pixels
            seeds &= cv2.compare(g, cv2.convertScaleAbs(work.bright, alpha=cfg.dark_ratio, beta=1.0), cv2.CMP_LT)
        seeds &= work.mask * np.uint8(255)
        if allowed is not None:
            seeds &= allowed * np.uint8(255)
        if not cv2.countNonZero(seeds):
            return []
        half = math.ceil(2 * r_max) + 2
        grown = cv2.dilate(seeds, _box(half))
        n, _, stats, _ = cv2.connectedComponentsWithStats(grown, connectivity=8)
        boxes = [(int(x), int(y), int(w), int(h)) for x, y, w, h in stats[1:n, :4]]
        if stats[1:, 2].astype(np.int64) @ stats[1:, 3] > 0.5 * g.size:
            # the windows would cover most of the crop: one MSER over it, in horizontal bands that
            # overlap by more than any accepted region; at least one per thread, and at most
            # BAND_PX pixels each: OpenCV's MSER holds tens of bytes per pixel of its input, so a whole
            # crop in one piece raises the process' peak memory (docs/bench-2026-12-12-fusion.md)
            h, w = g.shape
            k = max(1, min(max(self._threads, math.ceil(h * w / BAND_PX)), h // (8 * half)))
            edges = [round(i * h / k) for i in range(k + 1)]
            boxes = [(0, max(0, a - 2 * half), w, min(h, b + 2 * half) - max(0, a - 2 * half))
                     for a, b in zip(edges, edges[1:])]

        def run(part: list[tuple[int, int, int, int]]) -> list[_Window]:
            mser = self._mser(work.scale)
            return [(mser.detectRegions(inv[y : y + h, x : x + w])[0], x, y) for x, y, w, h in part]

        if self._pool is None or len(boxes) < self._threads:
            found = run(boxes)
        else:
            parts = [boxes[i :: self._threads] for i in range(self._threads)]
            found = [f for part in self._pool.map(run, parts) for f in part]
        return [(regs, x, y) for regs, x, y in found if len(regs)]

    def _filter(self, work: _Work, regions: list[_Window]) -> Holes:
        """Filters (c), (a), (b) and (d) over the MSER regions: a cheap vectorised pass that keeps
        every region the exact filters could accept, then the exact filters, one detection per nest."""
        if not regions:
            return Holes.empty(self.source)
        t = _RegionTable.of(regions, work.gray, self._dark_bound(work))
        if not len(t.area):
            return Holes.empty(self.source)
        dark_thr = self._dark_thresholds(work, t)
        cos = work.cos_view(t.cx, t.cy)
        found = self._judge_nests(work, t, self._candidates(work, t, dark_thr, cos), dark_thr, cos)
        if not found:
            return Holes.empty(self.source)
        return self._to_frame(work, np.asarray(found, np.float64))

    def _dark_bound(self, work: _Work) -> float:
        """A level above every region's filter-(c) threshold: a region whose mean is not below it
        fails (c) whatever its shape (most MSER regions: it spares their moments)."""
        cfg = self.config
        if cfg.dark_reference == "trunk":
            return cfg.dark_ratio * work.trunk_mean
        return cfg.dark_ratio * float(work.bright.max())

    def _dark_thresholds(self, work: _Work, t: "_RegionTable") -> np.ndarray:
        """Per region, the level its mean must stay below (filter (c))."""
        cfg = self.config
        if cfg.dark_reference == "trunk":
            return np.full(len(t.area), cfg.dark_ratio * work.trunk_mean)
        # an upper bound here (the ring's mean is at most `bright`); exact in _judge
        ix = np.clip(np.round(t.cx).astype(int), 0, work.gray.shape[1] - 1)
        iy = np.clip(np.round(t.cy).astype(int), 0, work.gray.shape[0] - 1)
        return cfg.dark_ratio * work.bright[iy, ix].astype(np.float64)

    def _candidates(self, work: _Work, t: "_RegionTable", dark_thr: np.ndarray, cos: np.ndarray) -> list[int]:
        """The regions worth the exact filters, largest first (each once, though seen in two windows)."""
        cfg = self.config
        # cheap, vectorised: (c) the dark ratio, and an upper bound of the circularity (never drops
        # a region that the exact circularity filter would keep)
        k = 1.0 / cos  # across-trunk stretch to the bark plane
        bw, bh = t.bbox[:, 2] - t.bbox[:, 0], t.bbox[:, 3] - t.bbox[:, 1]
        extent = np.where(k > 1.02, np.maximum((bw + 1) * k - 1, bh), t.extent)
        c_bound = circularity_upper_bound(t.area * k, extent) * np.where(k > 1.02, 1.1, 1.0)  # slack: rasterising
        # and r_inscribed <= 2 sqrt(minor moment) (equality for a disc), moments on the bark; with
        # 10 % slack this never dropped a region that passes the exact measure (10 test frames,
        # 13567 regions judged, 3744 passing the exact circularity)
        sxx, syy, sxy = t.cov[:, 0] * k * k, t.cov[:, 1], t.cov[:, 2] * k
        minor = (sxx + syy) / 2 - np.sqrt(((sxx - syy) / 2) ** 2 + sxy**2)
        c_bound = np.minimum(c_bound, 1.1 * 2 * np.sqrt(np.maximum(minor, 0.0)) / ((extent + 1) / 2))
        area_min = max(cfg.min_area_px, math.floor(work.scale.area_min_px)) if cfg.bark_plane_shape else 0
        ok = (t.mean < dark_thr) & (c_bound >= cfg.circularity_min) & (t.area * k >= area_min)
        cand = np.flatnonzero(ok)
        # a region seen in two overlapping windows is one region
        key = np.column_stack([t.area[cand], np.round(t.cx[cand] * 16), np.round(t.cy[cand] * 16)])
        cand = cand[np.sort(np.unique(key, axis=0, return_index=True)[1])]
        return [int(i) for i in cand[np.lexsort((t.mean[cand], -t.area[cand]))]]  # largest first

    def _judge_nests(self, work: _Work, t: "_RegionTable", order: list[int], dark_thr: np.ndarray,
                     cos: np.ndarray) -> list[tuple[float, float, float, float]]:
        """The exact filters over ``order``, one detection per nest; (x, y, r, score) in working px."""
        cfg = self.config
        # exact filters, largest region first (of a nest, the largest that passes outlines the hole
        # best; the smaller ones are its darker cores). One detection per nest: a region whose centre lies within an
        # accepted detection (or it within the region) is its nested duplicate and is not judged; a
        # region whose area is within (1 + min_diversity) of a nested region already rejected is
        # that region's duplicate (MSER min_diversity; OpenCV ignores it for gray images).
        done_xy = np.empty((len(order), 2))
        done_r = np.empty(len(order))
        done_area = np.empty(len(order))
        done_ok = np.zeros(len(order), bool)
        n_done = 0
        found: list[tuple[float, float, float, float]] = []
        for i in order:
            if n_done:
                d = np.hypot(done_xy[:n_done, 0] - t.cx[i], done_xy[:n_done, 1] - t.cy[i])
                near = d <= np.maximum(done_r[:n_done], t.radius[i])
                if near.any():
                    ratio = np.maximum(done_area[:n_done], t.area[i]) / np.minimum(done_area[:n_done], t.area[i])
                    if np.any(near & (done_ok[:n_done] | (ratio < 1.0 + cfg.min_diversity))):
                        continue
            row = self._judge(work, t, i, float(dark_thr[i]), float(cos[i]))
            done_xy[n_done] = t.cx[i], t.cy[i]
            done_r[n_done], done_area[n_done] = t.radius[i], t.area[i]
            done_ok[n_done] = row is not None and row[3] >= cfg.min_score
            n_done += 1
            if row is not None and done_ok[n_done - 1]:
                found.append(row)
        return found

    def _to_frame(self, work: _Work, arr: np.ndarray) -> Holes:
        """Detections (x, y, r, score in working px) merged where nested, back to full-frame pixels;
        what lies outside the trunk mask is dropped."""
        arr = arr[merge_nested(arr[:, :2], arr[:, 2], arr[:, 3])]
        arr = arr[work.mask[arr[:, 1].round().astype(int), arr[:, 0].round().astype(int)] > 0]
        fx, fy = work.factor_xy
        ox, oy = work.origin_xy
        xy = np.column_stack([(arr[:, 0] + 0.5) / fx - 0.5 + ox, (arr[:, 1] + 0.5) / fy - 0.5 + oy])
        r = arr[:, 2] * 2 / (fx + fy)
        return Holes(xy.astype(np.float32), r.astype(np.float32), arr[:, 3].astype(np.float32), self.source)

    def _judge(self, work: _Work, t: "_RegionTable", i: int, dark_thr: float,
               cos_view: float = 1.0) -> tuple[float, float, float, float] | None:
        """Circularity and intensity filters (a), (b) for region ``i``; (x, y, r, score) in working
        px of the crop, or None when it fails. Shapes are measured on the bark: stretched across
        the trunk by ``1 / cos_view``."""
        cfg = self.config
        xy = t.points(i)
        c = self._circularity(t, i, xy, cos_view)
        if c < cfg.circularity_min:
            return None
        ring_vals = self._ring_values(work, t, i, xy)
        if ring_vals.size == 0:
            return None
        mean_blob = float(t.mean[i])
        mean_ring = float(ring_vals.mean())
        if cfg.dark_reference == "ring":
            dark_thr = cfg.dark_ratio * mean_ring
            if mean_blob >= dark_thr:
                return None
        contrast = mean_ring - mean_blob
        if contrast <= cfg.ring_contrast_min:
            return None
        inter = self._hist_intersection(t.values(i), ring_vals)
        if inter >= cfg.hist_intersection_max:
            return None
        # (d) isolation: a pit, not the end of a longer shadow
        if cfg.isolation_extent_max < 10.0:
            if self._grown_extent(work, t, i, mean_blob, cos_view) > cfg.isolation_extent_max:
                return None
        margins = (
            (c - cfg.circularity_min) / max(1e-6, 1.0 - cfg.circularity_min),
            (contrast - cfg.ring_contrast_min) / max(1e-6, mean_ring - cfg.ring_contrast_min),
            (cfg.hist_intersection_max - inter) / max(1e-6, cfg.hist_intersection_max),
            (dark_thr - mean_blob) / max(1e-6, dark_thr),
        )
        score = min(1.0, max(0.0, sum(min(1.0, max(0.0, m)) for m in margins) / 4))
        return float(t.cx[i]), float(t.cy[i]), float(t.radius[i]), score

    def _circularity(self, t: "_RegionTable", i: int, xy: np.ndarray, cos_view: float) -> float:
        """r_inscribed / r_enclosing of region ``i`` (points ``xy``), on the bark."""
        x0, y0, x1, y1 = (int(v) for v in t.bbox[i])
        blob = np.zeros((y1 - y0 + 3, x1 - x0 + 3), np.uint8)  # the region's bbox, +1 px border for the distance map
        blob[xy[:, 1] - (y0 - 1), xy[:, 0] - (x0 - 1)] = 1
        r_in, r_enc = bark_radii(blob, cos_view, self.config.circularity_supersample)
        return r_in / r_enc

    def _ring_values(self, work: _Work, t: "_RegionTable", i: int, xy: np.ndarray) -> np.ndarray:
        """Filter (a)'s ring: the gray values of the blob's ellipse inflated by ring_inflation_px,
        minus the blob, inside the trunk."""
        cfg = self.config
        gh, gw = work.gray.shape
        x0, y0, x1, y1 = (int(v) for v in t.bbox[i])
        pad = int(math.ceil(cfg.ring_inflation_px + t.semi_axes[i].max())) + 2
        px0, py0, px1, py1 = max(0, x0 - pad), max(0, y0 - pad), min(gw, x1 + pad + 1), min(gh, y1 + pad + 1)
        lx, ly = xy[:, 0] - px0, xy[:, 1] - py0
        ring = np.zeros((py1 - py0, px1 - px0), np.uint8)
        f = 16  # 4 bits of sub-pixel precision
        a, b = t.semi_axes[i] + cfg.ring_inflation_px
        centre = (round((t.cx[i] - px0) * f), round((t.cy[i] - py0) * f))
        cv2.ellipse(ring, centre, (round(a * f), round(b * f)), float(t.angle_deg[i]), 0, 360, 1, -1, cv2.LINE_8, 4)
        ring[ly, lx] = 0
        ring &= work.mask[py0:py1, px0:px1]
        return work.gray[py0:py1, px0:px1][ring.view(bool)]

    def _hist_intersection(self, blob_vals: np.ndarray, ring_vals: np.ndarray) -> float:
        """Filter (b): histogram intersection sum min(I, O) / sum O, both histograms normalised
        to 1; with the few pixels of a small blob, 256 bins rarely overlap at all, so fewer bins
        may be used."""
        nb = self.config.hist_bins
        shift = 8 - (nb.bit_length() - 1)  # 256 gray levels -> nb bins
        blob_vals = blob_vals >> shift
        h_in = np.bincount(blob_vals, minlength=nb) * (1.0 / blob_vals.size)
        h_out = np.bincount(ring_vals >> shift, minlength=nb) * (1.0 / ring_vals.size)
        return float(np.minimum(h_in, h_out).sum())

    def _grown_extent(self, work: _Work, t: "_RegionTable", i: int, mean_blob: float, cos_view: float) -> float:
        """Filter (d): the extent, in blob diameters, of the dark set grown from the blob's darkest pixel."""
        cfg = self.config
        seed = t.points(i)[int(np.argmin(t.values(i)))]
        return grown_extent(work.gray, work.mask, (int(seed[0]), int(seed[1])), (float(t.cx[i]), float(t.cy[i])),
                            float(t.radius[i]), mean_blob, cfg.isolation_level, cos_view)


@dataclass(frozen=True)
class _RegionTable:
    """Per-region statistics of all MSER regions at once (parallel arrays, working px)."""

    pts: np.ndarray  # all regions' (x, y), concatenated
    vals: np.ndarray  # gray value of each point
    start: np.ndarray
    area: np.ndarray
    mean: np.ndarray
    cx: np.ndarray
    cy: np.ndarray
    bbox: np.ndarray  # (N, 4) x0, y0, x1, y1 inclusive
    cov: np.ndarray  # (N, 3) second central moments sxx, syy, sxy of the pixel squares
    semi_axes: np.ndarray  # (N, 2) of the moment ellipse (a filled ellipse with the same 2nd moments)
    angle_deg: np.ndarray
    radius: np.ndarray  # equivalent radius sqrt(area / pi)

    @classmethod
    def of(cls, windows: list[_Window], gray: np.ndarray, mean_below: float = math.inf) -> "_RegionTable":
        """From (regions in window coords, x, y of the window) per window; only the regions whose
        mean gray value is below ``mean_below`` (the others' moments are never computed)."""
        regions = [r for regs, _, _ in windows for r in regs]
        area = np.fromiter(map(len, regions), np.int64, len(regions))
        per_window = np.fromiter((sum(map(len, regs)) for regs, _, _ in windows), np.int64, len(windows))
        offset = np.repeat(np.array([(x, y) for _, x, y in windows], np.int32), per_window, axis=0)
        pts = np.concatenate(regions).reshape(-1, 2) + offset
        vals = gray[pts[:, 1], pts[:, 0]]
        start = np.cumsum(area) - area
        mean = np.add.reduceat(vals.astype(np.float64), start) / area
        keep = mean < mean_below
        if not keep.all():
            inside = np.repeat(keep, area)
            pts, vals, area, mean = pts[inside], vals[inside], area[keep], mean[keep]
            start = np.cumsum(area) - area
        x, y = pts[:, 0].astype(np.float64), pts[:, 1].astype(np.float64)
        if not len(area):
            e = np.empty(0)
            return cls(pts, vals, start, area, e, e, e, np.empty((0, 4), np.int32), np.empty((0, 3)),
                       np.empty((0, 2)), e, e)
        sums = lambda v: np.add.reduceat(v, start)  # noqa: E731
        cx, cy = sums(x) / area, sums(y) / area
        sxx = sums(x * x) / area - cx * cx + 1 / 12  # + pixel extent
        syy = sums(y * y) / area - cy * cy + 1 / 12
        sxy = sums(x * y) / area - cx * cy
        half_diff = np.sqrt(((sxx - syy) / 2) ** 2 + sxy**2)
        lam1, lam2 = (sxx + syy) / 2 + half_diff, np.maximum((sxx + syy) / 2 - half_diff, 1 / 12)
        bbox = np.column_stack([
            np.minimum.reduceat(pts[:, 0], start), np.minimum.reduceat(pts[:, 1], start),
            np.maximum.reduceat(pts[:, 0], start), np.maximum.reduceat(pts[:, 1], start),
        ])
        return cls(
            pts, vals, start, area, mean, cx, cy, bbox,
            np.column_stack([sxx, syy, sxy]),
            np.column_stack([2 * np.sqrt(lam1), 2 * np.sqrt(lam2)]),
            np.degrees(0.5 * np.arctan2(2 * sxy, sxx - syy)),
            np.sqrt(area / math.pi),
        )

    @property
    def extent(self) -> np.ndarray:
        """Largest side of each region's pixel-centre bbox (max - min)."""
        return np.maximum(self.bbox[:, 2] - self.bbox[:, 0], self.bbox[:, 3] - self.bbox[:, 1])


    def points(self, i: int) -> np.ndarray:
        return self.pts[self.start[i] : self.start[i] + self.area[i]]

    def values(self, i: int) -> np.ndarray:
        return self.vals[self.start[i] : self.start[i] + self.area[i]]


BAND_PX = 400_000  # most pixels in one MSER call of the whole-crop fallback (see MserHoleDetector._regions)


def _box(r: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_RECT, (2 * r + 1, 2 * r + 1))


def _bbox(trunk: TrunkMask) -> tuple[int, int, int, int]:
    """The trunk's bbox (x0, y0, x1, y1 exclusive) grown by 1 px and clipped to the image; from the
    mask when the record's bbox is unset."""
    h, w = trunk.mask.shape
    x0, y0, x1, y1 = (int(v) for v in trunk.bbox_xyxy)
    if x1 <= x0 or y1 <= y0:
        ys, xs = np.nonzero(trunk.mask)
        x0, y0, x1, y1 = int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1
    return max(0, x0 - 1), max(0, y0 - 1), min(w, x1 + 1), min(h, y1 + 1)  # +-1: either bbox convention


def _check_inputs(rgb: np.ndarray, trunk: TrunkMask, hole_radius_px: float | None) -> None:
    if not isinstance(rgb, np.ndarray) or rgb.ndim != 3 or rgb.shape[2] != 3:
        shape = getattr(rgb, "shape", type(rgb).__name__)
        raise InputError(f"MSER hole detector: image must be an HxWx3 RGB array, got shape {shape}")
    if rgb.dtype != np.uint8:
        raise InputError(f"MSER hole detector: image must be uint8, got {rgb.dtype}")
    if trunk.mask.shape != rgb.shape[:2]:
        raise InputError(
            f"MSER hole detector: trunk mask is {trunk.mask.shape[1]}x{trunk.mask.shape[0]} px but the "
            f"image is {rgb.shape[1]}x{rgb.shape[0]} px"
        )
    if hole_radius_px is not None and not (math.isfinite(hole_radius_px) and hole_radius_px > 0):
        raise InputError(f"MSER hole detector: hole_radius_px must be a positive number, got {hole_radius_px}")
