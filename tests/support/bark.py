"""Drawn bark for the hole-detector tests: a smooth, grainy grey background and a trunk mask."""

from __future__ import annotations

import cv2
import numpy as np

from runtime.records import TrunkMask

H, W = 160, 200
CENTRE = (100, 80)


def bark(seed: int = 0, h: int = H, w: int = W) -> np.ndarray:
    """Float gray bark-like background: mean ~130, smooth variation and fine grain."""
    rng = np.random.default_rng(seed)
    low = cv2.resize(rng.normal(0, 1, (h // 16, w // 16)).astype(np.float32), (w, h), interpolation=cv2.INTER_CUBIC)
    return 130 + 12 * low + rng.normal(0, 4, (h, w))


def to_rgb(gray: np.ndarray) -> np.ndarray:
    g = np.clip(cv2.GaussianBlur(gray.astype(np.float32), (0, 0), 0.7), 0, 255)
    return np.dstack([g, 0.85 * g, 0.7 * g]).astype(np.uint8)


def trunk(mask: np.ndarray) -> TrunkMask:
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return TrunkMask(mask, (0, 0, 0, 0), 0.0, 0.0, 0.0)
    return TrunkMask(mask, (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1),
                     float(xs.max() - xs.min() + 1), float(ys.max() - ys.min() + 1), float(mask.mean()))


FULL = trunk(np.ones((H, W), bool))
