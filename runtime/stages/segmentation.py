"""The trunk stage (thesis ch. 3): an RGB frame in, the inspected trunk's mask and extent out.

``TrunkSegmenter(config)`` opens the ONNX model once and checks its contract (task
``segmentation``, output kind ``binary_logits``, input and output names); calling it with an
HxWx3 uint8 RGB image, and what the frame knows (the LiDAR ``distance_m`` and the frame's
``intrinsics``), returns a ``TrunkMask`` at the image's full resolution:

1. ``preprocess``: resize to the contract's input size (INTER_AREA), scale, normalise, NCHW;
   the export parity check (``export.segmentation``) uses this very function.
2. run the model, threshold the logits (sigmoid(logit) > threshold  <=>  logit > logit(threshold)).
3. ``select_trunk``: the inspected trunk is the one at the LiDAR distance. Its expected apparent
   width follows from the distance, ``fx`` and the diameter range of the config
   (``expected_trunk_width_px``: a cylinder's silhouette); the LiDAR looks along the optical axis
   (not modelled otherwise), i.e. at the principal point. Among the model's components the one
   whose width across its own axis (``axis_width_px``: median chord, robust to tilt) fits that
   range and that lies nearest the LiDAR point is chosen, the sharpest among equally near ones
   (``sharpness_map``: the inspected trunk is in focus, a trunk behind it is not). That component
   is then clipped where it is not one trunk (``clip_at_valleys``): the model's probability,
   median along the trunk's axis, drops into a valley and rises again (a bark-coloured trunk
   behind, merged into the mask), or the profile ends while the component goes on through a few
   rows. A component still wider than the widest plausible trunk
   at that distance, or one that spans the whole frame width (the "everything is trunk"
   failure), is cut at its sharpness edges (``clip_at_sharpness``: columns far less sharp than
   the trunk at the LiDAR point); one that stays implausibly wide is ``selection="unusable"``
   with the reason and an empty mask, so that no frame pools an unbelievable bark area. A
   whole-frame mask that a trunk of the configured diameters could fill at that distance, with
   no sharpness edge, is kept. Without a usable distance (None, NaN, out of range) or
   intrinsics, today's rule applies (``choose_trunk``: the largest component, or among nearly as
   large ones the one nearest the centre) and the record says so (``note``).
   Holes inside the trunk are filled (a trunk has none; bright highlights can punch them).
4. upsample to full resolution from the logits (bilinear, as the network's own output layer),
   restricted to the chosen component, so edges keep sub-pixel precision.
5. ``trunk_extent``: ``height_px`` = rows the trunk covers, ``width_px`` = mask pixels /
   ``height_px`` (the mean row width), so ``width_px * height_px`` is the trunk area in pixels as
   the bark-area formula ``a = 0.5*pi*d^2*w*h/(fx*fy)`` needs.

No trunk (nothing above threshold, or less than ``min_coverage`` of the image) gives an empty
``TrunkMask`` (width = height = 0), never an exception.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import cv2
import numpy as np

from runtime.errors import FrameError, ModelError
from runtime.inference.contract import ModelContract
from runtime.inference.session import open_session
from runtime.intrinsics import for_frame
from runtime.records import Intrinsics, TrunkMask, TrunkSelection
from runtime.stages.resample import area_downscale

log = logging.getLogger(__name__)

_OUTSIDE_LOGIT = -30.0  # logit given to pixels far from the chosen component before upsampling


@dataclass(frozen=True)
class SegmentationConfig:
    """``segmentation:`` section. The model file carries its own preprocessing (contract)."""

    model: Path = Path("models/trunk-lraspp-mnv3.onnx")
    threads: int = field(default=2, metadata={"min": 1, "max": 64})
    threshold: float = field(default=0.5, metadata={"min": 0.01, "max": 0.99})  # trunk probability
    min_coverage: float = field(default=0.01, metadata={"min": 0.0, "max": 1.0})  # of the image, else empty
    close_area_ratio: float = field(default=0.7, metadata={"min": 0.0, "max": 1.0})  # "nearly as large"
    fill_holes: bool = True
    # (height, width) in px, only for models whose contract has no fixed input size
    input_hw: tuple[int, int] | None = field(default=None, metadata={"min": 32, "max": 8192})
    # the inspected trunk is the one at the LiDAR distance (module doc, step 3); false: the largest component
    select_by_distance: bool = True
    trunk_diameter_min_m: float = field(default=0.1, metadata={"above": 0.0, "max": 5.0})  # spruce at breast height
    trunk_diameter_max_m: float = field(default=0.9, metadata={"above": 0.0, "max": 5.0})
    width_tolerance: float = field(default=0.1, metadata={"min": 0.0, "max": 1.0})  # slack on that width range
    # a dip of the trunk probability to this or below between two plateaus (each >= valley_rise_logit
    # higher) is where two trunks meet; sigmoid(2.5) = 0.924, a trunk's own shading dips stay above
    valley_probability: float = field(default=0.92, metadata={"min": 0.5, "max": 0.999})
    valley_rise_logit: float = field(default=1.0, metadata={"above": 0.0, "max": 20.0})
    # columns below this fraction of the trunk's sharpness at the LiDAR point are not that trunk (0: off)
    sharpness_edge_ratio: float = field(default=0.6, metadata={"min": 0.0, "max": 1.0})
    sharpness_width_px: int = field(default=512, metadata={"min": 32, "max": 16384})  # sharpness measured here

    def __post_init__(self) -> None:
        if self.trunk_diameter_min_m >= self.trunk_diameter_max_m:
            raise ValueError(f"trunk_diameter_min_m ({self.trunk_diameter_min_m}) must be below "
                             f"trunk_diameter_max_m ({self.trunk_diameter_max_m})")


@dataclass(frozen=True)
class Preprocessing:
    """What the model expects, read from its contract."""

    input_hw: tuple[int, int]
    scale: float = 1.0 / 255.0
    mean: tuple[float, float, float] = (0.485, 0.456, 0.406)
    std: tuple[float, float, float] = (0.229, 0.224, 0.225)
    color: str = "RGB"

    @classmethod
    def from_contract(cls, contract: ModelContract, input_hw: tuple[int, int] | None = None) -> "Preprocessing":
        hw = tuple(contract.input_hw) if contract.input_hw is not None else input_hw
        if hw is None:
            raise ModelError("model contract has no input_hw; set segmentation.input_hw in the config")
        return cls(input_hw=(int(hw[0]), int(hw[1])), scale=float(contract.scale),
                   mean=_per_channel(contract.mean, "mean"), std=_per_channel(contract.std, "std"),
                   color=contract.color)


def _per_channel(values: tuple[float, ...], name: str) -> tuple[float, float, float]:
    """A contract's per-channel ``mean`` or ``std`` as three floats; ModelError for another count."""
    if len(values) != 3:
        raise ModelError(f"model contract: {name} must have 3 values (one per colour channel), got {len(values)}")
    return float(values[0]), float(values[1]), float(values[2])


def check_rgb(rgb: np.ndarray, where: str = "image") -> None:
    if not isinstance(rgb, np.ndarray) or rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        got = f"{rgb.dtype} {rgb.shape}" if isinstance(rgb, np.ndarray) else type(rgb).__name__
        raise FrameError(f"{where}: trunk segmentation needs an HxWx3 uint8 RGB image, got {got}")
    if rgb.shape[0] < 2 or rgb.shape[1] < 2:
        raise FrameError(f"{where}: image of {rgb.shape[1]}x{rgb.shape[0]} px is too small")


def preprocess(rgb: np.ndarray, prep: Preprocessing) -> np.ndarray:
    """HxWx3 uint8 RGB -> [1, 3, h, w] float32 as the model wants (pure function)."""
    check_rgb(rgb)
    h, w = prep.input_hw
    small = area_downscale(rgb, (w, h))  # INTER_AREA, through exact halvings (runtime.stages.resample)
    if prep.color == "BGR":
        small = small[:, :, ::-1]
    x = small.astype(np.float32) * np.float32(prep.scale)
    x -= np.asarray(prep.mean, np.float32)
    x /= np.asarray(prep.std, np.float32)
    return np.ascontiguousarray(x.transpose(2, 0, 1)[None])


def fill_mask_holes(mask: np.ndarray) -> np.ndarray:
    """Fill background regions of a bool mask that do not touch the image border."""
    n, labels = cv2.connectedComponents((~mask).astype(np.uint8), connectivity=4)
    if n <= 1:
        return mask.copy()
    border = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    return ~np.isin(labels, border[border > 0])


def choose_trunk(foreground: np.ndarray, close_area_ratio: float = 0.7) -> np.ndarray:
    """The inspected trunk among the foreground components (bool mask, same shape; may be empty).

    The largest component wins unless others reach ``close_area_ratio`` of its area; among those
    the one whose centroid is nearest the image centre (distances relative to the image size).
    """
    n, labels, stats, centroids = cv2.connectedComponentsWithStats(foreground.astype(np.uint8), connectivity=8)
    if n <= 1:
        return np.zeros(foreground.shape, bool)
    areas = stats[1:, cv2.CC_STAT_AREA].astype(np.float64)
    candidates = np.flatnonzero(areas >= close_area_ratio * areas.max()) if close_area_ratio > 0 else \
        np.arange(len(areas))
    h, w = foreground.shape
    d = np.hypot((centroids[1:, 0] - (w - 1) / 2) / w, (centroids[1:, 1] - (h - 1) / 2) / h)
    best = candidates[np.argmin(d[candidates])] if len(candidates) > 1 else int(np.argmax(areas))
    return labels == best + 1


def trunk_extent(mask: np.ndarray) -> tuple[tuple[int, int, int, int], float, float]:
    """(bbox_xyxy with exclusive x1, y1), width_px (mean row width), height_px (rows covered)."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return (0, 0, 0, 0), 0.0, 0.0
    cols = np.flatnonzero(mask.any(axis=0))
    height = float(rows.size)
    width = float(np.count_nonzero(mask)) / height
    return (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1), width, height


def empty_trunk(shape_hw: tuple[int, int], selection: TrunkSelection = "largest", note: str | None = None,
                expected_width_px: tuple[float, float] | None = None, model_coverage: float = 0.0) -> TrunkMask:
    return TrunkMask(mask=np.zeros(shape_hw, bool), bbox_xyxy=(0, 0, 0, 0), width_px=0.0, height_px=0.0,
                     coverage=0.0, selection=selection, note=note, expected_width_px=expected_width_px,
                     model_coverage=model_coverage)


# ----------------------------------------------------------------------------- trunk geometry

MIN_DISTANCE_M = 0.05  # a LiDAR distance outside these is no reading to choose a trunk by
MAX_DISTANCE_M = 100.0
_MAX_TILT_RAD = math.radians(45.0)  # a component's axis further from vertical is not taken as its axis
_CANDIDATE_AREA_RATIO = 0.1  # components smaller than this share of the largest are not candidates
_NEAR_TIE = 0.5  # when the LiDAR point misses them all: components this many minimum widths from the nearest tie
_MIN_CUT_SHARE = 0.03  # a cut that would remove less than this share of the component is its ragged edge


def expected_trunk_width_px(distance_m: float, diameter_m: float, fx_px: float) -> float:
    """Apparent width in pixels of a trunk (a cylinder) of ``diameter_m`` whose nearest bark is
    ``distance_m`` away (what the LiDAR reads): its silhouette ``2*fx*r / sqrt(A^2 - r^2)`` with the
    axis at ``A = d + r``, i.e. ``fx*D / sqrt(d^2 + d*D)``. Falls with the distance, grows with the
    diameter; ValueError for a non-positive or non-finite argument."""
    for name, v in (("distance_m", distance_m), ("diameter_m", diameter_m), ("fx_px", fx_px)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"expected_trunk_width_px: {name} must be a positive finite number, got {v}")
    return fx_px * diameter_m / math.sqrt(distance_m * distance_m + distance_m * diameter_m)


class AxisWidth(NamedTuple):
    """A component's width across its own axis (median chord), the axis' angle from vertical
    (radians, positive: the top leans left, i.e. x grows with y) and the component's length along it."""

    width_px: float
    tilt_rad: float
    length_px: float


def axis_width_px(mask: np.ndarray, scale_xy: tuple[float, float] = (1.0, 1.0),
                  max_tilt_rad: float = math.pi / 2) -> AxisWidth:
    """The width of the (elongated) region ``mask`` across its axis, in pixels of an image
    ``scale_xy`` times larger than ``mask`` (the model's grid -> the frame).

    The second moments say whether the axis runs within 45 degrees of vertical (then each grid row
    crosses it) or not (each column). The axis is the least-squares line through the crossings'
    midpoints (for a trunk cut off by the frame's top and bottom, a parallelogram, this is its
    true axis where the moments are not); each crossing's chord times the cosine of the angle
    between the axis and the crossing's normal is the width there, and the median over crossings
    is robust to ragged edges and partial ends. An axis more than ``max_tilt_rad`` from vertical
    is replaced by the vertical. Zero for fewer than 3 pixels."""
    ys, xs = np.nonzero(mask)
    if xs.size < 3:
        return AxisWidth(0.0, 0.0, 0.0)
    sx, sy = float(scale_xy[0]), float(scale_xy[1])
    px, py = xs * sx, ys * sy
    dx, dy = px - px.mean(), py - py.mean()
    cxx, cyy, cxy = float(np.mean(dx * dx)), float(np.mean(dy * dy)), float(np.mean(dx * dy))
    moments_tilt = 0.5 * math.atan2(2.0 * cxy, cyy - cxx)  # 0: vertical; tan(tilt) = dx/dy along the axis
    by_rows = abs(moments_tilt) <= math.pi / 4 or abs(moments_tilt) > max_tilt_rad
    index, along, across = (ys, py, px) if by_rows else (xs, px, py)
    counts = np.bincount(index)
    used = np.flatnonzero(counts)
    mid_across = np.bincount(index, weights=across)[used] / counts[used]
    mid_along = np.bincount(index, weights=along)[used] / counts[used]
    slope = 0.0
    if used.size >= 2 and np.ptp(mid_along) > 0:
        slope = float(np.polyfit(mid_along, mid_across, 1)[0])  # d(across)/d(along) of the midpoints
    if by_rows:
        tilt = math.atan(slope)
        if abs(tilt) > max_tilt_rad:
            tilt = 0.0
        chords = counts[used] * (sx * math.cos(tilt))
        length = used.size * sy / max(math.cos(tilt), 1e-6)
    else:  # the axis runs along x: its angle from vertical is atan(dx/dy) = atan(1/slope)
        tilt = math.atan2(1.0, slope) if slope >= 0 else -math.atan2(1.0, -slope)
        chords = counts[used] * (sy * abs(math.sin(tilt)))
        length = used.size * sx / max(abs(math.sin(tilt)), 1e-6)
    return AxisWidth(float(np.median(chords)), float(tilt), float(length))


def sharpness_map(rgb: np.ndarray, out_hw: tuple[int, int], work_width_px: int = 512) -> np.ndarray:
    """Local sharpness on an ``out_hw`` grid (the model's): the local standard deviation of the
    finest detail (grey level after a 1.2-px Gaussian minus its 4-px blur, at ``work_width_px``
    width) over the local mean grey level + 8. Focused bark is high, a defocused trunk or sky
    behind is low; dark and bright exposures of the same bark read alike."""
    h, w = rgb.shape[:2]
    grey = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)  # before the resize: a third of its work
    if w > work_width_px:
        grey = area_downscale(grey, (work_width_px, max(8, round(h * work_width_px / w))))
    g = grey.astype(np.float32)
    smooth = np.asarray(cv2.GaussianBlur(g, (0, 0), 1.2), np.float32)
    fine = smooth - np.asarray(cv2.GaussianBlur(smooth, (0, 0), 4.0), np.float32)
    size = (out_hw[1], out_hw[0])
    energy = cv2.resize(fine * fine, size, interpolation=cv2.INTER_AREA)
    level = cv2.resize(g, size, interpolation=cv2.INTER_AREA)
    return np.sqrt(np.maximum(energy, 0.0)) / (level + 8.0)


@dataclass(frozen=True)
class TrunkGeometry:
    """What the frame knows about its inspected trunk, in full-frame pixels: the apparent width
    range (min, max) of a trunk of the configured diameters at the LiDAR distance, widened by
    ``width_tolerance``, and where the LiDAR points (the principal point)."""

    distance_m: float
    width_range_px: tuple[float, float]
    lidar_xy_px: tuple[float, float]


def trunk_geometry(distance_m: float | None, intrinsics: Intrinsics | None, full_hw: tuple[int, int],
                   config: SegmentationConfig) -> TrunkGeometry | str:
    """The frame's ``TrunkGeometry``, or the reason there is none (no distance, NaN, out of range,
    no intrinsics). FrameError when the intrinsics are not of this frame's camera (aspect ratio)."""
    if distance_m is None:
        return "no LiDAR distance"
    try:
        d = float(distance_m)
    except (TypeError, ValueError):
        d = math.nan
    if not math.isfinite(d):
        return f"LiDAR distance is not a number ({distance_m!r})"
    if not MIN_DISTANCE_M <= d <= MAX_DISTANCE_M:
        return f"LiDAR distance {d:g} m outside {MIN_DISTANCE_M:g}-{MAX_DISTANCE_M:g} m"
    if intrinsics is None:
        return "no camera intrinsics"
    intr = for_frame(intrinsics, full_hw[1], full_hw[0])
    tol = config.width_tolerance
    lo = expected_trunk_width_px(d, config.trunk_diameter_min_m, intr.fx_px) * (1.0 - tol)
    hi = expected_trunk_width_px(d, config.trunk_diameter_max_m, intr.fx_px) * (1.0 + tol)
    return TrunkGeometry(d, (lo, hi), (intr.cx_px, intr.cy_px))


# ----------------------------------------------------------------------------- choosing the trunk

@dataclass(frozen=True)
class _Component:
    label: int
    area: int
    width: AxisWidth
    touches: tuple[bool, bool]  # reaches the left / right image border
    lidar_px: float  # distance from the LiDAR point, full-frame px
    sharpness: float


@dataclass(frozen=True)
class Selection:
    """``select_trunk``'s answer on the model's grid: the kept mask (empty when unusable), how it
    was chosen and why, and its width across its axis in full-frame pixels."""

    mask: np.ndarray
    selection: TrunkSelection
    note: str | None
    axis_width_px: float


class _Grid(NamedTuple):
    """The model's grid in frame pixels: scale per axis and the LiDAR point on the grid."""

    sx: float
    sy: float
    lidar_x: float
    lidar_y: float


def _grid(shape_hw: tuple[int, int], full_hw: tuple[int, int], geo: TrunkGeometry) -> _Grid:
    sx, sy = full_hw[1] / shape_hw[1], full_hw[0] / shape_hw[0]
    return _Grid(sx, sy, geo.lidar_xy_px[0] / sx - 0.5, geo.lidar_xy_px[1] / sy - 0.5)


def _measure(labels: np.ndarray, label: int, area: int, grid: _Grid, sharp: np.ndarray | None) -> _Component:
    m = labels == label
    h = m.shape[0]
    ys, xs = np.nonzero(m)
    near_row = np.abs(ys - grid.lidar_y) <= max(2.0, 0.05 * h)
    if near_row.any():  # the LiDAR row crosses it: horizontal distance on that row
        d = float(np.min(np.abs(xs[near_row] - grid.lidar_x))) * grid.sx
    else:
        d = float(np.min(np.hypot((xs - grid.lidar_x) * grid.sx, (ys - grid.lidar_y) * grid.sy)))
    s = float(sharp[m].mean()) if sharp is not None else 0.0
    touches = (bool(m[:, 0].any()), bool(m[:, -1].any()))
    return _Component(label, area, axis_width_px(m, (grid.sx, grid.sy), _MAX_TILT_RAD), touches, d, s)


def _plausible(c: _Component, lo: float, hi: float) -> bool:
    """Its width can be a trunk's: not wider than the widest, and not narrower than the narrowest
    unless the frame border cuts it (then the true width is larger than measured)."""
    return c.width.width_px <= hi and (c.width.width_px >= lo or any(c.touches))


def select_trunk(logits: np.ndarray, threshold_logit: float, geo: TrunkGeometry, full_hw: tuple[int, int],
                 config: SegmentationConfig,
                 sharpness: Callable[[], np.ndarray | None] = lambda: None) -> Selection:
    """The inspected trunk among the model's components (module doc, step 3), on the model's grid.

    ``sharpness`` gives the ``sharpness_map`` on that grid when asked (it costs a pass over the
    frame: asked only when there is a choice to make or a mask to cut), or None without one."""
    fg = logits > threshold_logit
    n, labels, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
    if n <= 1:
        return Selection(np.zeros(fg.shape, bool), "lidar", None, 0.0)
    lo, hi = geo.width_range_px
    grid = _grid(fg.shape, full_hw, geo)
    areas = stats[1:, cv2.CC_STAT_AREA]
    labels_kept = [i + 1 for i in range(n - 1) if areas[i] >= _CANDIDATE_AREA_RATIO * areas.max()]
    cache: list[np.ndarray | None] = []

    def sharp() -> np.ndarray | None:
        if not cache:
            cache.append(sharpness())
        return cache[0]

    comps = [_measure(labels, i, int(areas[i - 1]), grid, sharp() if len(labels_kept) > 1 else None)
             for i in labels_kept]
    pool = [c for c in comps if _plausible(c, lo, hi)] or comps
    nearest = min(c.lidar_px for c in pool)  # 0: the LiDAR point is on it, and it wins
    near = [c for c in pool if c.lidar_px <= nearest + (_NEAR_TIE * lo if nearest > 0 else 0.0)]
    best = max(near, key=lambda c: (c.sharpness, c.area))
    chosen = labels == best.label
    notes: list[str] = []
    if len(comps) > 1:
        notes.append(f"component {sorted(comps, key=lambda c: -c.area).index(best) + 1} of {len(comps)} by size")
    tilt = best.width.tilt_rad
    cut, where = clip_at_valleys(logits, chosen, threshold_logit, tilt, grid, config)
    if where:
        notes.append(f"cut at a probability valley ({where})")
    width = axis_width_px(cut, (grid.sx, grid.sy), _MAX_TILT_RAD).width_px
    whole_width = bool(cut[:, 0].any() and cut[:, -1].any())
    if config.sharpness_edge_ratio > 0 and (width > hi or whole_width):
        s = sharp()
        if s is not None:
            sharp_cut, side = clip_at_sharpness(s, cut, tilt, grid, lo, config.sharpness_edge_ratio)
            sharp_width = axis_width_px(sharp_cut, (grid.sx, grid.sy), _MAX_TILT_RAD).width_px
            if side and sharp_width >= lo:
                notes.append(f"cut at sharpness edges ({side}): {width:.0f} -> {sharp_width:.0f} px")
                cut, width = sharp_cut, sharp_width
    if width > hi:
        why = (f"{width:.0f} px wide at {geo.distance_m:.2f} m, wider than a "
               f"{config.trunk_diameter_max_m:g} m trunk ({hi:.0f} px); no believable edge")
        return Selection(np.zeros(fg.shape, bool), "unusable", why, 0.0)
    selection: TrunkSelection = "clipped" if any(k.startswith("cut") for k in notes) else "lidar"
    return Selection(cut, selection, "; ".join(notes) or None, width)


def _shear(img: np.ndarray, tan_tilt: float, y0: float, fill: float, inverse: bool = False) -> np.ndarray:
    """``img`` with rows shifted so that a trunk tilted by ``tan_tilt`` (dx/dy) through row ``y0``
    stands vertical (``inverse``: back). Nearest neighbour: labels and masks stay exact."""
    h, w = img.shape
    m = np.array([[1.0, tan_tilt, -tan_tilt * y0], [0.0, 1.0, 0.0]], np.float32)
    flags = cv2.INTER_NEAREST | (0 if inverse else cv2.WARP_INVERSE_MAP)
    return cv2.warpAffine(img, m, (w, h), flags=flags, borderMode=cv2.BORDER_CONSTANT, borderValue=float(fill))


def _seed_column(profile_above: np.ndarray, x: float) -> int | None:
    """The column where the walk starts: the LiDAR column if the trunk is there, else the nearest one that is."""
    cols = np.flatnonzero(profile_above)
    if cols.size == 0:
        return None
    return int(cols[np.argmin(np.abs(cols - x))])


_TIE_LOGIT = 1e-3  # logits closer than this are one value to the valley cut (float noise is ~1e-5)


def clip_at_valleys(logits: np.ndarray, comp: np.ndarray, threshold_logit: float, tilt_rad: float, grid: _Grid,
                    config: SegmentationConfig, search_px: int = 3) -> tuple[np.ndarray, str]:
    """``comp`` cut where it stops being one trunk, and which sides were cut ('' if none).

    The profile across the (deskewed) trunk is the median logit along its axis (outside ``comp``:
    far below threshold). Walking out from the LiDAR column, the trunk ends at the first valley
    (a local minimum at most ``logit(valley_probability)`` with ``valley_rise_logit`` of rise on
    both sides: another trunk merged in), else where the profile falls to the threshold while
    the component goes on beyond (joined through a few rows). A cut that would remove less than
    ``_MIN_CUT_SHARE`` of the component is not made. Each row is cut at its own lowest logit
    within ``search_px`` of that column, so the cut follows the boundary the model drew."""
    h, w = comp.shape
    tan_t = math.tan(tilt_rad)
    floor = -10.0
    clipped = np.clip(logits, floor, -floor).astype(np.float32)
    sheared = _shear(np.where(comp, clipped, floor).astype(np.float32), tan_t, grid.lidar_y, floor)
    raw = _shear(clipped, tan_t, grid.lidar_y, floor)
    inside = sheared > floor
    rows = inside.any(axis=1)
    if not rows.any():
        return comp, ""
    profile = np.median(sheared[rows], axis=0)
    profile = np.convolve(np.pad(profile, 1, mode="edge"), np.ones(3) / 3.0, mode="valid")
    above = profile > threshold_logit
    seed = _seed_column(above, grid.lidar_x)
    if seed is None:
        return comp, ""
    valley = math.log(config.valley_probability / (1.0 - config.valley_probability))
    rise = config.valley_rise_logit
    keep = inside.copy()
    area = int(np.count_nonzero(inside))
    cols = np.arange(w)[None, :]
    sides = []
    for step, name in ((-1, "left"), (1, "right")):
        end = seed
        while 0 <= end + step < w and above[end + step]:
            end += step
        run = profile[np.arange(seed, end + step, step)]  # from the seed out to the run's last column
        cut: int | None = end + step if 0 <= end + step < w else None
        for k in range(1, len(run) - 1):
            v = run[k]
            if v > valley or v > run[k - 1] + _TIE_LOGIT or v > run[k + 1] + _TIE_LOGIT:
                continue
            j = k + 1  # a flat stretch is a valley only if the profile rises after it, not falls on
            while j < len(run) and abs(run[j] - v) <= _TIE_LOGIT:
                j += 1
            if j < len(run) and run[j] < v:
                continue
            if run[k + 1:].max() - v >= rise and run[:k].max() - v >= rise:
                cut = seed + step * k
                break
        beyond = inside[:, cut + 1:] if cut is not None and step > 0 else inside[:, :cut]
        if cut is None or np.count_nonzero(beyond) < _MIN_CUT_SHARE * area:
            continue  # the trunk ends there (what goes on beyond is at most its ragged edge)
        lo_c, hi_c = max(0, cut - search_px), min(w, cut + search_px + 1)
        # each row's lowest logit near the cut; columns within _TIE_LOGIT of it count as equally low and
        # the one nearest the profile's valley wins, so that float noise (ORT vs torch, threads) does
        # not move the boundary along a flat stretch (an 8-bit input gives many equal logits)
        near = raw[:, lo_c:hi_c]
        tied = near <= near.min(axis=1, keepdims=True) + _TIE_LOGIT
        dist = np.abs(np.arange(lo_c, hi_c) - cut)[None, :]
        at = (lo_c + np.argmin(np.where(tied, dist, w + 1), axis=1)).astype(np.float32)
        if h >= 5:
            at = cv2.medianBlur(at.reshape(-1, 1), 5).ravel()
        keep &= (cols < at[:, None]) if step > 0 else (cols > at[:, None])
        sides.append(name)
    if not sides:
        return comp, ""
    out = _shear(keep.astype(np.uint8), tan_t, grid.lidar_y, 0, inverse=True).astype(bool) & comp
    return _largest(out), "+".join(sides)


def clip_at_sharpness(sharp: np.ndarray, comp: np.ndarray, tilt_rad: float, grid: _Grid, min_width_px: float,
                      ratio: float) -> tuple[np.ndarray, str]:
    """``comp`` cut at its sharpness edges, and which sides were cut ('' if none).

    The profile across the (deskewed) trunk is the median ``sharpness_map`` along its axis; the
    reference is its median over the narrowest plausible trunk width around the LiDAR column.
    Walking out, the trunk ends at the first run of columns (3 or 3 % of the width) all below
    ``ratio`` times the reference: the trunk at the LiDAR distance is in focus, what lies behind
    it is not."""
    h, w = comp.shape
    tan_t = math.tan(tilt_rad)
    inside = _shear(comp.astype(np.uint8), tan_t, grid.lidar_y, 0).astype(bool)
    s = _shear(sharp.astype(np.float32), tan_t, grid.lidar_y, 0.0)
    rows = inside.any(axis=1)
    if not rows.any():
        return comp, ""
    vals = np.where(inside[rows], s[rows], np.nan)
    present: np.ndarray = np.asarray(inside[rows].any(axis=0), bool)
    profile = np.full(w, np.nan)
    profile[present] = np.nanmedian(vals[:, present], axis=0)
    seed = _seed_column(present, grid.lidar_x)
    if seed is None:
        return comp, ""
    half = max(1, int(min_width_px / grid.sx / 2))
    ref = float(np.nanmedian(profile[max(0, seed - half):seed + half + 1]))
    if not ref > 0:
        return comp, ""
    low = ~(profile >= ratio * ref)  # NaN (no trunk there) counts as low
    run_len = max(3, round(0.03 * w))
    left, right, sides = 0, w, []
    for step, name in ((-1, "left"), (1, "right")):
        v = seed
        while 0 <= v < w:
            stretch = low[v:v + run_len] if step > 0 else low[max(0, v - run_len + 1):v + 1]
            if stretch.size == run_len and stretch.all():
                if present[v]:  # the component goes on into blurred columns (else it ended there)
                    sides.append(name)
                    if step > 0:
                        right = v
                    else:
                        left = v + 1
                break
            v += step
    if not sides:
        return comp, ""
    band = np.zeros((h, w), np.uint8)
    band[:, left:right] = 1
    out = _shear(band, tan_t, grid.lidar_y, 0, inverse=True).astype(bool) & comp
    return _largest(out), "+".join(sides)


def _largest(mask: np.ndarray) -> np.ndarray:
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n <= 2:
        return mask
    return labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))


def postprocess(logits: np.ndarray, full_hw: tuple[int, int], config: SegmentationConfig,
                distance_m: float | None = None, intrinsics: Intrinsics | None = None,
                rgb: np.ndarray | None = None) -> TrunkMask:
    """[h, w] logits at model resolution -> the chosen trunk at ``full_hw`` (pure function).

    With a usable ``distance_m`` and the frame's ``intrinsics`` the trunk is chosen by the LiDAR
    geometry (``select_trunk``; ``rgb``, the frame, gives the sharpness); without, by today's rule
    (``choose_trunk``), flagged in the record's ``note``."""
    t = math.log(config.threshold / (1.0 - config.threshold))
    logits = np.asarray(logits, np.float32)
    model_coverage = float(np.count_nonzero(logits > t)) / logits.size
    geo = trunk_geometry(distance_m, intrinsics, full_hw, config) if config.select_by_distance else \
        "selection by distance is off"
    expected = None
    if isinstance(geo, str):
        chosen = choose_trunk(logits > t, config.close_area_ratio)
        selection: TrunkSelection = "largest"
        note: str | None = f"{geo}: the largest component kept"
        axis = None
    else:
        expected = geo.width_range_px

        def sharpness() -> np.ndarray | None:
            return None if rgb is None else sharpness_map(rgb, logits.shape, config.sharpness_width_px)

        picked = select_trunk(logits, t, geo, full_hw, config, sharpness)
        if picked.selection == "unusable":
            return empty_trunk(full_hw, "unusable", picked.note, expected, model_coverage)
        chosen, selection, note, axis = picked.mask, picked.selection, picked.note, picked.axis_width_px
    if not chosen.any():
        return empty_trunk(full_hw, selection, note, expected, model_coverage)
    if config.fill_holes:
        chosen = fill_mask_holes(chosen)
    # inside: at least just above threshold; a 2-px band outside keeps its logits (for the edge);
    # beyond: far below threshold, so bilinear upsampling reproduces the network's own edge
    band = cv2.dilate(chosen.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    score = np.where(chosen, np.maximum(logits, t + 1.0), np.where(band, np.minimum(logits, t - 1e-3), _OUTSIDE_LOGIT))
    full = cv2.resize(score.astype(np.float32), (full_hw[1], full_hw[0]), interpolation=cv2.INTER_LINEAR) > t
    coverage = float(np.count_nonzero(full)) / (full_hw[0] * full_hw[1])
    if coverage < config.min_coverage or coverage == 0.0:
        return empty_trunk(full_hw, selection, note, expected, model_coverage)
    bbox, width, height = trunk_extent(full)
    if axis is None:
        scale = (full_hw[1] / logits.shape[1], full_hw[0] / logits.shape[0])
        axis = axis_width_px(chosen, scale, _MAX_TILT_RAD).width_px
    return TrunkMask(mask=full, bbox_xyxy=bbox, width_px=width, height_px=height, coverage=coverage,
                     selection=selection, note=note, expected_width_px=expected, axis_width_px=axis,
                     model_coverage=model_coverage)


def check_contract(contract: ModelContract | None, path: str, input_names: tuple[str, ...],
                   output_names: tuple[str, ...]) -> ModelContract:
    if contract is None:
        raise ModelError(f"{path}: no barkscan model contract in the ONNX metadata (export it with "
                         "`barkscan export segmentation`)")
    if contract.task != "segmentation":
        raise ModelError(f"{path}: contract task is {contract.task!r}, the trunk stage needs 'segmentation'")
    if contract.output_kind != "binary_logits":
        raise ModelError(f"{path}: contract output_kind is {contract.output_kind!r}, need 'binary_logits'")
    if contract.input_name not in input_names:
        raise ModelError(f"{path}: contract input {contract.input_name!r} is not a model input {input_names}")
    if contract.output_name not in output_names:
        raise ModelError(f"{path}: contract output {contract.output_name!r} is not a model output {output_names}")
    return contract


class TrunkSegmenter:
    """Callable trunk stage; the ONNX session is opened once, at construction."""

    uses_distance = True  # the pipeline passes it the LiDAR distance and the frame's intrinsics

    def __init__(self, config: SegmentationConfig | None = None) -> None:
        self.config = config or SegmentationConfig()
        loaded = open_session(self.config.model, threads=self.config.threads)
        self.path = loaded.path
        self.contract = check_contract(loaded.contract, loaded.path, loaded.input_names, loaded.output_names)
        self.prep = Preprocessing.from_contract(self.contract, self.config.input_hw)
        self._session = loaded.session
        shape = self._session.get_inputs()[loaded.input_names.index(self.contract.input_name)].shape
        if len(shape) != 4 or shape[1] not in (3, "3"):
            raise ModelError(f"{self.path}: input {self.contract.input_name!r} has shape {shape}, need [B,3,H,W]")
        for dim, want in zip(shape[2:], self.prep.input_hw):
            if isinstance(dim, int) and dim != want:
                raise ModelError(f"{self.path}: input shape {shape} disagrees with contract input_hw "
                                 f"{self.prep.input_hw}")
        log.info("trunk model %s: %s, input %s", self.path, self.contract.architecture or "?", self.prep.input_hw)

    def logits(self, rgb: np.ndarray) -> np.ndarray:
        """The raw [h, w] logits at model resolution."""
        x = preprocess(rgb, self.prep)
        try:
            out = self._session.run([self.contract.output_name], {self.contract.input_name: x})[0]
        except Exception as err:  # ORT raises private exception types
            raise ModelError(f"{self.path}: inference failed ({str(err).strip().splitlines()[0]})") from err
        if out.ndim != 4 or out.shape[:2] != (1, 1):
            raise ModelError(f"{self.path}: output {self.contract.output_name!r} has shape {out.shape}, "
                             "need [1,1,H,W] logits")
        return out[0, 0]

    def __call__(self, rgb: np.ndarray, distance_m: float | None = None,
                 intrinsics: Intrinsics | None = None) -> TrunkMask:
        """The trunk in ``rgb``; ``distance_m`` (LiDAR) and ``intrinsics`` (of the camera, scaled
        to this frame's size if they are not) choose it (module doc); without them, the largest."""
        check_rgb(rgb)
        return postprocess(self.logits(rgb), (rgb.shape[0], rgb.shape[1]), self.config, distance_m, intrinsics, rgb)
