"""Branches and needles between the camera and the inspected trunk (background family
``foliage_front``): spruce twigs close to the lens, far out of focus, and dry dead twigs
sticking out of the trunk itself, in focus. They cover the trunk, so the trunk mask loses
the pixels they hide (coverage >= 1/2) and holes there are not reported.

Drawn on a grid of 1/4 of the image (anti-aliased lines), blurred by each layer's defocus,
upsampled and laid over the mosaic like the background.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from .background import defocus_sigma_px
from .camera import SimCamera
from .lighting import Light
from .sensor import to_mosaic

_NEEDLE_RGB = np.array([0.035, 0.075, 0.025], np.float32)
_DEAD_RGB = np.array([0.20, 0.16, 0.12], np.float32)
_COARSE = 4


def _twig(rng: np.random.Generator, start: tuple[float, float], angle: float, length: float, thick: float,
          needles: bool, strokes: list[tuple[np.ndarray, int]], depth: int = 0) -> None:
    """A twig as a random polyline with side shoots, spruce needles as short strokes along it;
    appends (polylines (K, 2, 2) in 1/16 px, thickness) to ``strokes``."""
    steps = max(2, int(length / max(2.0, thick * 2)))
    seg = length / steps
    angles = angle + np.cumsum(rng.normal(0.0, 0.12, steps))
    pts = np.vstack([np.array(start, np.float64)[None, :],
                     start + np.cumsum(seg * np.stack([np.cos(angles), np.sin(angles)], axis=1), axis=0)])
    strokes.append((np.stack([pts[:-1], pts[1:]], axis=1), max(1, int(round(thick)))))
    if needles:  # two needles per segment, to both sides, angled forward
        t = rng.uniform(0.0, 1.0, (steps, 2))
        base = pts[:-1, None, :] + t[..., None] * (pts[1:] - pts[:-1])[:, None, :]
        na = angles[:, None] + rng.choice([-1.0, 1.0], (steps, 2)) * rng.uniform(0.6, 1.2, (steps, 2))
        nl = rng.uniform(0.7, 1.2, (steps, 2)) * thick * 4
        tip = base + nl[..., None] * np.stack([np.cos(na), np.sin(na)], axis=-1)
        strokes.append((np.stack([base.reshape(-1, 2), tip.reshape(-1, 2)], axis=1), max(1, int(round(thick * 0.5)))))
    if depth < 2:  # a few side shoots (about 4 per twig, fewer on shoots)
        for i in np.nonzero(rng.random(steps) < min(0.18, (4.0 - depth * 1.5) / steps))[0]:
            _twig(rng, (float(pts[i + 1, 0]), float(pts[i + 1, 1])),
                  float(angles[i] + rng.choice([-1, 1]) * rng.uniform(0.4, 1.0)),
                  length * float(rng.uniform(0.2, 0.5)), thick * 0.7, needles, strokes, depth + 1)


def _draw(canvas: np.ndarray, strokes: list[tuple[np.ndarray, int]]) -> None:
    for lines, thickness in strokes:
        fixed = [seg.reshape(2, 1, 2) for seg in np.round(lines * 16).astype(np.int32)]
        cv2.polylines(canvas, fixed, False, 255, thickness, cv2.LINE_AA, shift=4)


def foliage_front(rng: np.random.Generator, fg: np.ndarray, mask: np.ndarray, light: Light, gain: float,
                  cam: SimCamera, distance_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Lay twigs over the mosaic ``fg`` (in place) and take what they hide out of ``mask``."""
    H, W = mask.shape
    h, w = -(-H // _COARSE), -(-W // _COARSE)
    sensor_scale = cam.width_px / 2048.0
    alpha_total = np.zeros((h, w), np.float32)
    colour_total = np.zeros((h, w, 3), np.float32)
    cols = np.nonzero(mask.any(axis=0))[0]
    x_lo, x_hi = (cols[0] / _COARSE, cols[-1] / _COARSE) if len(cols) else (0.0, float(w))
    layers = []
    if rng.random() < 0.75:  # green spruce twigs close to the lens, far out of focus
        layers.append(("near", float(rng.uniform(0.3, 0.6)) * distance_m))
    if rng.random() < 0.7:  # dead twigs on the trunk, in focus
        layers.append(("dead", distance_m))
    if not layers:
        layers.append(("near", 0.5 * distance_m))
    for kind, depth_m in layers:
        canvas = np.zeros((h, w), np.uint8)
        if kind == "near":
            for _ in range(int(rng.integers(1, 3))):
                edge = rng.integers(4)  # come into view from an edge of the frame
                start = [(rng.uniform(0, w), -2.0), (rng.uniform(0, w), h + 2.0), (-2.0, rng.uniform(0, h)),
                         (w + 2.0, rng.uniform(0, h))][edge]
                towards = math.atan2(h / 2 - start[1] + rng.normal(0, h / 4), w / 2 - start[0] + rng.normal(0, w / 4))
                strokes: list[tuple[np.ndarray, int]] = []
                _twig(rng, start, towards, rng.uniform(0.3, 0.8) * max(h, w), rng.uniform(0.8, 1.8) * w / 512,
                      True, strokes)
                _draw(canvas, strokes)
            rgb = _NEEDLE_RGB * float(rng.uniform(0.7, 1.6))
        else:
            for _ in range(int(rng.integers(1, 5))):
                side = rng.choice([-1.0, 1.0])
                y0 = rng.uniform(0.05, 0.95) * h
                x0 = x_lo + rng.uniform(0.1, 0.9) * (x_hi - x_lo)
                angle = (0.0 if side > 0 else math.pi) + rng.uniform(0.1, 0.6)  # sideways and down
                strokes = []
                _twig(rng, (x0, y0), angle, rng.uniform(0.3, 1.0) * (x_hi - x_lo + 20),
                      rng.uniform(0.8, 2.0) * w / 512, False, strokes)
                _draw(canvas, strokes)
            rgb = _DEAD_RGB * float(rng.uniform(0.6, 1.4))
        a: np.ndarray = canvas.astype(np.float32) / 255.0
        sigma = defocus_sigma_px(distance_m, depth_m, sensor_scale) / _COARSE
        if sigma > 0.3:
            a = cv2.GaussianBlur(a, (0, 0), sigma)
        a = np.clip(a * (float(rng.uniform(0.6, 1.2)) if kind == "near" else 1.0), 0.0, 1.0)
        shade = (light.ambient + 0.5 * light.sun * float(rng.uniform(0.2, 1.0))) * gain
        colour_total = colour_total * (1.0 - a[..., None]) + (rgb * shade)[None, None, :] * a[..., None]
        alpha_total = alpha_total + a * (1.0 - alpha_total)
    cover = cv2.resize(alpha_total, (W, H), interpolation=cv2.INTER_LINEAR)
    fg *= 1.0 - cover
    fg += to_mosaic(cv2.resize(colour_total, (W // 2, H // 2), interpolation=cv2.INTER_LINEAR))
    return fg, mask & (cover < 0.5)
