"""What lies behind the inspected trunk: out-of-focus trunks, green and brown vegetation, sky gaps.

Rendered as linear RGB radiance on a coarse grid (1/8 of the image or less) and blurred: at
1-4 m focus everything 5-30 m behind is far out of focus, so nothing finer is needed.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from .lighting import Light
from .textures import smooth_noise

_TRUNK_RGB = np.array([0.15, 0.12, 0.10], np.float32)
_GREEN_RGB = np.array([0.05, 0.10, 0.035], np.float32)
_BROWN_RGB = np.array([0.13, 0.09, 0.05], np.float32)
_SKY_RGB = np.array([0.85, 0.92, 1.0], np.float32)


def render_background(rng: np.random.Generator, shape: tuple[int, int], light: Light, blur_px: float) -> np.ndarray:
    """(h, w, 3) float32 linear radiance of the scene behind the trunk."""
    h, w = shape
    level = light.ambient + 0.25 * light.sun
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    # canopy layer: green/brown mix with sky gaps, more sky towards the top
    veg = smooth_noise(rng, shape, cell_px=max(3.0, w / 6), octaves=4, persistence=0.55)
    mix = np.clip(0.5 + 0.6 * smooth_noise(rng, shape, cell_px=max(3.0, w / 4), octaves=2), 0.0, 1.0)
    base = (_GREEN_RGB * mix[..., None] + _BROWN_RGB * (1.0 - mix[..., None])) * (0.7 + 0.3 * veg[..., None])
    img = base * level
    sky_amount = float(rng.uniform(0.0, 0.35))
    sky_field = veg + 1.4 * (0.5 - ys / h) + rng.normal(0.0, 0.3)
    sky = np.clip((sky_field - (1.6 - 2.0 * sky_amount)) * 3.0, 0.0, 1.0)
    img = img * (1.0 - sky[..., None]) + (_SKY_RGB * rng.uniform(1.6, 3.0)) * sky[..., None]
    # background trunks at several depths: darker and bluer with distance, nearer ones wider
    n_trunks = int(rng.integers(3, 9))
    depths = np.sort(rng.uniform(0.0, 1.0, n_trunks))[::-1]
    for depth in depths:
        width = (0.03 + 0.12 * (1.0 - depth)) * w * rng.uniform(0.6, 1.4)
        cx = rng.uniform(-0.1, 1.1) * w
        angle = rng.normal(0.0, 0.04)
        dist = np.abs(xs - cx - (ys - h / 2) * math.tan(angle))
        cover = np.clip((width / 2 - dist) / max(1.0, 0.1 * width), 0.0, 1.0)
        shade = 0.55 + 0.45 * np.clip(1.0 - (dist / max(width / 2, 1.0)) ** 2, 0.0, 1.0)
        shade = shade * (1.0 + 0.25 * smooth_noise(rng, (1, w), cell_px=max(1.5, width / 4), octaves=2))
        shade = shade * (1.0 + 0.15 * smooth_noise(rng, (h, 1), cell_px=max(1.5, h / 12), octaves=2))
        colour = _TRUNK_RGB * (0.5 + 0.9 * rng.random()) * (1.0 - 0.3 * depth) + 0.04 * depth * _SKY_RGB
        lit = level * (1.0 + (0.25 * light.sun * rng.random() if light.cast_shadows else 0.0))
        img = img * (1.0 - cover[..., None]) + (colour * lit)[None, None, :] * (shade * cover)[..., None]
    # foreground undergrowth at the bottom sometimes
    if rng.random() < 0.5:
        grass = np.clip((ys / h - rng.uniform(0.75, 0.95)) * 8.0 + 0.6 * veg, 0.0, 1.0)
        img = img * (1.0 - grass[..., None]) + (_GREEN_RGB * 1.4 * level)[None, None, :] * grass[..., None]
    return cv2.GaussianBlur(img.astype(np.float32), (0, 0), max(0.5, blur_px))
