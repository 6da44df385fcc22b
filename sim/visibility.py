"""How visible each true hole is in the rendered frame: its contrast to the bark around it.

The simulator's ground truth lists every hole whose centre lies on the trunk's visible side, also
those that the light, the bark colour and the noise leave invisible (a pit in a backlit trunk at grey
level 20, under noise of 4). A detector's recall over all of them mixes "missed" with "not there to
see". ``hole_contrast`` says, per hole, how far the pit is below its surroundings in units of their
own variation:

    contrast = (median grey of the ring 1.5 r - 2.5 r  -  mean grey within 0.6 r) / (std of the ring + 2)

on the frame's grey levels (0-255; the + 2 is about one grey level of sensor noise on each side).
A contrast of 1 or more is a pit darker than its surroundings by more than they vary among
themselves: ``VISIBLE`` holes, which a person looking at the frame sees and which the project's
robustness scores report apart (issue 13: the outside check missed "plainly visible" holes).
"""

from __future__ import annotations

import cv2
import numpy as np

VISIBLE = 1.0  # contrast at or above which a hole counts as visible


def hole_contrast(rgb: np.ndarray, xy_px: np.ndarray, radius_px: np.ndarray) -> np.ndarray:
    """Contrast of each hole (x, y, r in frame pixels) in the RGB (or grey) frame ``rgb``; NaN for a
    hole whose ring leaves the frame or whose radius is not positive."""
    grey = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY) if rgb.ndim == 3 else rgb
    h, w = grey.shape
    xy = np.asarray(xy_px, np.float64).reshape(-1, 2)
    rad = np.asarray(radius_px, np.float64).reshape(-1)
    if len(xy) != len(rad):
        raise ValueError(f"{len(xy)} hole centres but {len(rad)} radii")
    out = np.full(len(xy), np.nan)
    for i, ((x, y), r) in enumerate(zip(xy, rad)):
        if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(r)) or r <= 0:
            continue
        reach = int(np.ceil(2.5 * r)) + 1
        xi, yi = int(round(x)), int(round(y))
        if xi - reach < 0 or yi - reach < 0 or xi + reach >= w or yi + reach >= h:
            continue
        patch = grey[yi - reach:yi + reach + 1, xi - reach:xi + reach + 1].astype(np.float64)
        yy, xx = np.mgrid[-reach:reach + 1, -reach:reach + 1]
        d = np.hypot(xx - (x - xi), yy - (y - yi))
        inner = patch[d <= max(0.6 * r, 0.5)]
        ring = patch[(d >= 1.5 * r) & (d <= 2.5 * r)]
        if inner.size == 0 or ring.size < 4:
            continue
        out[i] = (np.median(ring) - inner.mean()) / (ring.std() + 2.0)
    return out


def visible(rgb: np.ndarray, xy_px: np.ndarray, radius_px: np.ndarray, threshold: float = VISIBLE) -> np.ndarray:
    """Boolean per hole: contrast >= ``threshold`` (a hole at the frame's edge counts as not visible)."""
    c = hole_contrast(rgb, xy_px, radius_px)
    return np.nan_to_num(c, nan=-np.inf) >= threshold
