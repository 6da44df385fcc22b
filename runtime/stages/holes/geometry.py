"""Pure geometry of the hole detectors: expected hole size from physics, the working scale, and
the shape measures of one pixel region (thesis ch. 4: circularity ``c = r_inscribed / r_enclosing``).

Pixel conventions: a region is a set of integer pixel centres. Its inscribed radius is the largest
distance from a region pixel to the nearest non-region pixel centre, minus half a pixel; its
enclosing radius is OpenCV's minimum enclosing circle of the pixel centres plus half a pixel. With
these, a digital disk of any radius has ``c`` close to 1 and a one-pixel-wide line ``c`` close to 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

IPS_HOLE_DIAMETER_M = 0.0025  # Ips typographus entrance holes are 2-3 mm across


def expected_hole_radius_px(fx_px: float, distance_m: float, diameter_m: float = IPS_HOLE_DIAMETER_M) -> float:
    """Radius in full-frame pixels of a hole of ``diameter_m`` seen face-on at ``distance_m``."""
    if not (fx_px > 0 and distance_m > 0 and diameter_m > 0):
        raise ValueError(f"need fx_px, distance_m, diameter_m > 0, got {fx_px}, {distance_m}, {diameter_m}")
    return 0.5 * diameter_m * fx_px / distance_m


@dataclass(frozen=True)
class WorkingScale:
    """How one frame is processed: ``scale`` (working px per full-frame px, <= 1) and the radius
    range, in working px, that a hole's region may have."""

    scale: float
    hole_radius_px: float  # expected hole radius at the working scale
    radius_min_px: float
    radius_max_px: float

    @property
    def area_min_px(self) -> float:
        return math.pi * self.radius_min_px**2

    @property
    def area_max_px(self) -> float:
        return math.pi * self.radius_max_px**2


def choose_working_scale(
    hole_radius_px: float,
    target_radius_px: float,
    diameter_range_m: tuple[float, float],
    nominal_diameter_m: float = IPS_HOLE_DIAMETER_M,
) -> WorkingScale:
    """Downsample (never upsample) so the expected hole radius becomes ``target_radius_px``.

    ``hole_radius_px`` is the full-frame radius of a hole of ``nominal_diameter_m``; the accepted
    region radii follow from ``diameter_range_m`` in proportion.
    """
    if not (hole_radius_px > 0 and target_radius_px > 0):
        raise ValueError(f"radii must be > 0, got hole {hole_radius_px}, target {target_radius_px}")
    scale = min(1.0, target_radius_px / hole_radius_px)
    r = hole_radius_px * scale
    lo, hi = diameter_range_m
    return WorkingScale(scale, r, r * lo / nominal_diameter_m, r * hi / nominal_diameter_m)


@dataclass(frozen=True)
class RegionShape:
    """Shape of one region: centroid (x, y), pixel count, inscribed and enclosing radii (px)."""

    cx: float
    cy: float
    area_px: int
    r_inscribed: float
    r_enclosing: float

    @property
    def circularity(self) -> float:
        return self.r_inscribed / self.r_enclosing if self.r_enclosing > 0 else 0.0

    @property
    def equivalent_radius(self) -> float:
        """Radius of the disk with the region's area."""
        return math.sqrt(self.area_px / math.pi)


def region_shape(xy: np.ndarray) -> RegionShape:
    """Shape measures of the region made of the integer pixel centres ``xy`` (N, 2: x, y)."""
    xy = np.asarray(xy)
    if xy.ndim != 2 or xy.shape[1] != 2 or len(xy) == 0:
        raise ValueError(f"region must be a non-empty (N, 2) array of x, y, got shape {xy.shape}")
    x0, y0 = xy.min(axis=0)
    x1, y1 = xy.max(axis=0)
    patch = np.zeros((int(y1 - y0) + 3, int(x1 - x0) + 3), np.uint8)
    patch[xy[:, 1] - y0 + 1, xy[:, 0] - x0 + 1] = 1
    r_in, r_enc = inscribed_enclosing(patch, xy)
    cx, cy = xy.mean(axis=0)
    return RegionShape(float(cx), float(cy), int(len(xy)), r_in, r_enc)


def inscribed_enclosing(blob: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(r_inscribed, r_enclosing) of a region given as a 0/1 uint8 ``blob`` patch with a background
    border of at least one pixel, and as its pixel centres ``xy`` (any offset)."""
    dist = cv2.distanceTransform(blob, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    r_in = max(float(dist.max()) - 0.5, 0.0)
    _, r_mec = cv2.minEnclosingCircle(xy.astype(np.float32).reshape(-1, 1, 2))
    return r_in, float(r_mec) + 0.5


def circularity_upper_bound(area_px: np.ndarray, extent_px: np.ndarray) -> np.ndarray:
    """A cheap upper bound of ``r_inscribed / r_enclosing`` from the pixel count and the largest
    side of the pixel-centre bounding box (``max - min``): r_inscribed <= sqrt(area / pi) and
    r_enclosing >= extent / 2 + 0.5. Regions below the circularity threshold by this bound can be
    dropped without measuring them."""
    return np.sqrt(np.asarray(area_px, np.float64) / math.pi) / (np.asarray(extent_px, np.float64) / 2 + 0.5)


def merge_nested(xy: np.ndarray, radius: np.ndarray, score: np.ndarray) -> np.ndarray:
    """Indices to keep so that no kept centre lies within another kept detection's radius.

    Greedy by score (ties: lower index first): MSER reports the same hole at several nested
    threshold levels; the best-scoring one stands for all whose centres fall inside it or it in them.
    """
    order = np.lexsort((np.arange(len(score)), -np.asarray(score)))
    kept: list[int] = []
    for i in order:
        if kept:
            k = np.asarray(kept)
            d = np.hypot(xy[k, 0] - xy[i, 0], xy[k, 1] - xy[i, 1])
            if np.any(d <= np.maximum(radius[k], radius[i])):
                continue
        kept.append(int(i))
    return np.asarray(sorted(kept), dtype=np.int64)


@dataclass(frozen=True)
class BarkView:
    """How obliquely each image point of the trunk is seen, from the trunk mask alone.

    The trunk is a cylinder: a point at lateral offset ``u`` (in trunk half-widths) from its axis
    is seen at ``cos(view angle) = sqrt(1 - u^2)``, and a round hole there images as an ellipse
    squashed across the trunk by that factor (the sim draws holes exactly so). Per mask row, the
    axis is the middle of the row's first and last trunk pixel, the half-width half their span.
    Where the trunk runs off the image on one side (``cut_left`` / ``cut_right``: the mask's edge
    there is the image's, not the silhouette), the other edge and ``width_px / 2`` place the axis;
    cut on both sides, the row is taken as seen face-on. ``cos`` is floored at ``cos_min``.
    """

    centre: np.ndarray  # per row: x of the trunk's axis (NaN: no trunk in that row)
    half_width: np.ndarray  # per row, px
    cos_min: float

    @classmethod
    def of_mask(cls, mask: np.ndarray, width_px: float, cos_min: float, cut_left: bool = False,
                cut_right: bool = False) -> "BarkView":
        m = np.asarray(mask) > 0
        h, w = m.shape
        has = m.any(axis=1)
        left = np.argmax(m, axis=1).astype(np.float64)
        right = (w - 1 - np.argmax(m[:, ::-1], axis=1)).astype(np.float64)
        half = (right - left + 1) / 2
        centre = (left + right) / 2
        at_left, at_right = cut_left & (left <= 0), cut_right & (right >= w - 1)
        hw = max(float(width_px) / 2, 0.5)
        centre = np.where(at_left & ~at_right, right + 0.5 - hw, centre)
        centre = np.where(at_right & ~at_left, left - 0.5 + hw, centre)
        half = np.where(at_left ^ at_right, hw, half)
        half = np.where(at_left & at_right, np.inf, half)  # face-on
        centre = np.where(has, centre, np.nan)
        return cls(centre, np.maximum(half, 0.5), float(cos_min))

    def cos_view(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """cos of the view angle at image points (x, y) (1 where the row has no trunk)."""
        x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
        row = np.clip(np.round(y).astype(np.int64), 0, len(self.centre) - 1)
        c, hw = self.centre[row], self.half_width[row]
        u = np.where(np.isnan(c), 0.0, (x - np.nan_to_num(c)) / hw)
        return np.sqrt(np.clip(1.0 - u * u, self.cos_min**2, 1.0))


def bark_radii(blob: np.ndarray, cos_view: float = 1.0, supersample: int = 1) -> tuple[float, float]:
    """(r_inscribed, r_enclosing) of a 0/1 region patch (with a background border of >= 1 px) as
    it lies on the bark: stretched across the trunk (x) by ``1 / cos_view`` and measured on a
    ``supersample``-times finer grid, in the patch's row pixels.

    With ``supersample`` 1 and a face-on view this is ``inscribed_enclosing``. A finer grid
    treats the region as the union of its pixel squares instead of its pixel centres: the
    inscribed circle may then sit on a pixel corner and the enclosing one holds whole pixels, so
    the few-pixel regions of small holes (a 2x2 block: 0.41 on pixel centres) are not judged
    on the grid's quantisation (0.64 at 4x; a digital disk stays close to 1, a line close to 0).
    """
    s = max(1, int(supersample))
    k = 1.0 / max(float(cos_view), 1e-3)
    if k < 1.02 and s == 1:
        return inscribed_enclosing(blob, cv2.findNonZero(blob))
    h, w = blob.shape
    size = (max(1, round(w * s * (k if k >= 1.02 else 1.0))), h * s)
    if k < 1.02:
        fine = cv2.resize(blob, size, interpolation=cv2.INTER_NEAREST)
    else:  # stretched: area-true linear interpolation of the 0/1 patch, cut at one half
        fine = (cv2.resize(blob * np.uint8(255), size, interpolation=cv2.INTER_LINEAR) >= 128).view(np.uint8)
    pts = cv2.findNonZero(fine)
    if pts is None:
        return 0.0, 1.0
    r_in, r_enc = inscribed_enclosing(fine, pts)
    return r_in / s, r_enc / s
