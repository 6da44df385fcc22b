"""Shape-of-the-surroundings filters for dark blobs (the thesis' future work on false holes).

Isolation: an entrance hole is a compact pit, a dark spot with bark all round it. Raising the
grey level a little above the blob's own, the dark set that contains the blob stays about the
blob's size. In direct sun, crack and scale-edge shadows end in round near-black spots that pass
every thesis filter; raised the same way they merge with the shadow they end, which is long and
thin, so the grown set's extent is several blob diameters. The test does not care which way the
light comes from or how dark the shadow is, only whether the dark spot is a separate pit.
"""

from __future__ import annotations

import math

import cv2
import numpy as np


def grown_extent(gray: np.ndarray, mask: np.ndarray, seed_xy: tuple[int, int], centre_xy: tuple[float, float],
                 radius: float, blob_mean: float, level: float, cos_view: float = 1.0) -> float:
    """Extent of the blob grown ``level`` of the way up to the surrounding bark, in blob diameters.

    The bark's level is the median of the trunk pixels in an annulus of 1.5..2.5 blob radii
    (at least 1.5..3.5 px beyond the blob): a median, so a shadow on one side does not lower it.
    The grown set is the 8-connected component of ``gray <= blob_mean + level x (bark - blob_mean)``
    (inside the trunk) that contains ``seed_xy`` (the blob's darkest pixel), looked at within
    ``3.5 r + 4`` px of the centre; its extent is the larger side of its pixel-centre bbox over
    the blob's equivalent diameter ``2 r``. A set that reaches the window's edge is clipped there
    (already far above any threshold worth using). ``cos_view`` < 1 (the bark seen obliquely,
    ``geometry.BarkView``) measures both on the bark: widths across the trunk (x) are divided by
    it, and ``r`` by its square root."""
    cx, cy = centre_xy
    h, w = gray.shape
    reach = int(math.ceil(3.5 * radius + 4))
    x0, y0 = max(0, int(cx) - reach), max(0, int(cy) - reach)
    x1, y1 = min(w, int(cx) + reach + 1), min(h, int(cy) + reach + 1)
    patch = gray[y0:y1, x0:x1]
    inside = mask[y0:y1, x0:x1] > 0
    ys, xs = np.ogrid[y0:y1, x0:x1]
    rho2 = (xs - cx) ** 2 + (ys - cy) ** 2
    r_in, r_out = max(1.5 * radius, radius + 1.5), max(2.5 * radius, radius + 3.5)
    annulus = (rho2 >= r_in * r_in) & (rho2 <= r_out * r_out) & inside
    if not annulus.any():
        return 0.0  # nothing to compare with: leave the decision to the other filters
    bark = float(np.median(patch[annulus]))
    thr = blob_mean + level * max(0.0, bark - blob_mean)
    dark = ((patch <= thr) & inside).view(np.uint8)
    sx, sy = seed_xy[0] - x0, seed_xy[1] - y0
    if not dark[sy, sx]:
        return 0.0
    _, labels, stats, _ = cv2.connectedComponentsWithStats(dark, connectivity=8)
    _, _, bw, bh, _ = stats[labels[sy, sx]]
    c = min(1.0, max(float(cos_view), 1e-3))
    return max((bw - 1) / c, bh - 1) / (2.0 * radius / math.sqrt(c))
