"""Area downscaling of full frames, fast.

OpenCV's INTER_AREA is an exact box average, but for a factor that is not an integer it runs a
generic weighted loop: a 5 MP RGB frame to 160x128 costs about 35 ms on one core, to 512 px wide
about 39 ms, and every frame went through three such resizes (the trunk model's input, the
exposure sample, the sharpness map) before a hole was looked for. An exact factor of 2 runs a SIMD
path instead (3.4 ms for the same frame, 0.7 ms for the next halving). :func:`area_downscale`
therefore halves while the half still covers the target, then does the last, small step with
INTER_AREA: the same box average up to the rounding of the intermediate levels (each halving
rounds to the image's dtype) and to weighting the partly covered boxes of the last step by whole
2^k x 2^k blocks. A constant region stays exactly constant.
"""

from __future__ import annotations

import cv2
import numpy as np


def area_downscale(img: np.ndarray, size_wh: tuple[int, int]) -> np.ndarray:
    """``img`` resized to ``size_wh`` (width, height) by area averaging: halvings by an exact
    factor 2 while the result stays at least ``size_wh``, then ``cv2.INTER_AREA``. A target
    larger than the image on either axis is resized by INTER_LINEAR, as before (no halving)."""
    w, h = int(size_wh[0]), int(size_wh[1])
    if w <= 0 or h <= 0:
        raise ValueError(f"target size {w}x{h} must be positive")
    if img.shape[1] < w or img.shape[0] < h:
        return cv2.resize(img, (w, h), interpolation=cv2.INTER_LINEAR)
    while img.shape[1] % 2 == 0 and img.shape[0] % 2 == 0 and img.shape[1] // 2 >= w and img.shape[0] // 2 >= h:
        img = cv2.resize(img, (img.shape[1] // 2, img.shape[0] // 2), interpolation=cv2.INTER_AREA)
    if (img.shape[1], img.shape[0]) == (w, h):
        return img
    return cv2.resize(img, (w, h), interpolation=cv2.INTER_AREA)
