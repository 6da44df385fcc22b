"""Anchor estimation: k-means on the training boxes' (w, h) with 1 - IoU as the distance.

Returns anchors sorted by area, three per scale (nine for P3/8, P4/16, P5/32; three for a P3-only
head), in pixels of the training input; holes are small, so all are far below the official COCO anchors.
"""

from __future__ import annotations

import numpy as np


def wh_iou(wh: np.ndarray, centres: np.ndarray) -> np.ndarray:
    inter = np.minimum(wh[:, None, 0], centres[None, :, 0]) * np.minimum(wh[:, None, 1], centres[None, :, 1])
    area = wh[:, 0:1] * wh[:, 1:2] + (centres[:, 0] * centres[:, 1])[None]
    return inter / (area - inter)


def kmeans_anchors(wh: np.ndarray, n: int = 9, seed: int = 0, iterations: int = 100) -> np.ndarray:
    """[n, 2] anchors (w, h) in px sorted by area, from boxes ``wh`` [m, 2] (px)."""
    wh = np.asarray(wh, np.float64).reshape(-1, 2)
    wh = wh[(wh > 1.0).all(1)]
    if len(wh) == 0:
        raise ValueError("no boxes (> 1 px) to estimate anchors from")
    rng = np.random.default_rng(seed)
    if len(np.unique(wh, axis=0)) < n:  # too few distinct boxes: spread them by +-10 %
        wh = np.concatenate([wh * s for s in np.linspace(0.8, 1.25, n)])
    centres = wh[rng.choice(len(wh), 1)]
    while len(centres) < n:  # k-means++ initialisation
        d = (1 - wh_iou(wh, centres)).min(1) ** 2
        centres = np.concatenate([centres, wh[rng.choice(len(wh), 1, p=d / d.sum())]])
    for _ in range(iterations):
        assign = np.argmax(wh_iou(wh, centres), 1)
        new = np.array([np.median(wh[assign == k], 0) if np.any(assign == k) else centres[k] for k in range(n)])
        if np.allclose(new, centres):
            break
        centres = new
    return centres[np.argsort(centres.prod(1))]


def anchor_fitness(wh: np.ndarray, anchors: np.ndarray, thr: float = 4.0) -> float:
    """Fraction of boxes that some anchor can be assigned to (ratio below ``thr``), as the official check."""
    r = np.asarray(wh, np.float64)[:, None] / np.asarray(anchors, np.float64)[None]
    best = np.minimum(r, 1 / r).min(2).max(1)
    return float((best > 1 / thr).mean())


def as_rows(anchors: np.ndarray) -> tuple[tuple[float, ...], ...]:
    """3 x levels (w, h) anchors -> one row of six values per level, rounded to 0.1 px."""
    a = np.round(np.asarray(anchors, np.float64).reshape(-1, 6), 1)
    return tuple(tuple(float(v) for v in row) for row in a)
