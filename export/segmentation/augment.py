"""Training augmentation for trunk images: geometry (flip, scale/crop) and light (colour jitter,
gamma, exposure, strong highlights and blown-out patches as in direct sunlight, thesis table 5.1).

Pure numpy/OpenCV on uint8 RGB with a float mask in [0, 1]; every draw comes from the
``numpy.random.Generator`` passed in, so a seed reproduces a batch exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class AugmentConfig:
    p_full_frame: float = 0.25  # keep the whole frame (as the runtime sees it)
    min_area: float = 0.45  # smallest crop, as a fraction of the frame area
    aspect_jitter: float = 0.15  # log-uniform range around the target aspect
    p_flip: float = 0.5
    brightness: float = 0.45  # log gain range
    contrast: float = 0.3
    saturation: float = 0.4
    white_balance: float = 0.12
    gamma: tuple[float, float] = (0.6, 1.7)
    p_highlights: float = 0.35
    p_overexpose: float = 0.12
    p_blur: float = 0.15
    noise_std: float = 4.0  # in uint8 levels, drawn up to this


def random_crop_box(h: int, w: int, out_hw: tuple[int, int], cfg: AugmentConfig, rng: np.random.Generator):
    if rng.random() < cfg.p_full_frame:
        return 0, 0, w, h
    target = out_hw[1] / out_hw[0]
    for _ in range(10):
        area = rng.uniform(cfg.min_area, 1.0) * h * w
        aspect = target * np.exp(rng.uniform(-cfg.aspect_jitter, cfg.aspect_jitter))
        cw, ch = int(round(np.sqrt(area * aspect))), int(round(np.sqrt(area / aspect)))
        if 8 <= cw <= w and 8 <= ch <= h:
            x0, y0 = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
            return x0, y0, x0 + cw, y0 + ch
    return 0, 0, w, h


def geometric(rgb: np.ndarray, mask: np.ndarray, out_hw: tuple[int, int], cfg: AugmentConfig,
              rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    x0, y0, x1, y1 = random_crop_box(rgb.shape[0], rgb.shape[1], out_hw, cfg, rng)
    size = (out_hw[1], out_hw[0])
    img = cv2.resize(rgb[y0:y1, x0:x1], size, interpolation=cv2.INTER_AREA)
    m = cv2.resize(mask[y0:y1, x0:x1].astype(np.float32), size, interpolation=cv2.INTER_LINEAR)
    if rng.random() < cfg.p_flip:
        img, m = img[:, ::-1], m[:, ::-1]
    return np.ascontiguousarray(img), np.ascontiguousarray(m)


def _highlights(x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Add 1-6 soft bright blobs (sun flecks through the canopy), saturating where strong."""
    h, w = x.shape[:2]
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    light = np.zeros((h, w), np.float32)
    for _ in range(int(rng.integers(1, 7))):
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        sx, sy = rng.uniform(0.03, 0.3) * w, rng.uniform(0.03, 0.3) * h
        light += rng.uniform(0.4, 1.6) * np.exp(-(((xx - cx) / sx) ** 2 + ((yy - cy) / sy) ** 2))
    tint = np.array([1.0, 0.97, rng.uniform(0.8, 0.95)], np.float32)
    return x * (1.0 + light[..., None]) + 0.35 * light[..., None] * tint


def photometric(rgb: np.ndarray, cfg: AugmentConfig, rng: np.random.Generator) -> np.ndarray:
    x = rgb.astype(np.float32) / 255.0
    gray = x.mean(axis=2, keepdims=True)
    x = gray + (x - gray) * np.exp(rng.uniform(-cfg.saturation, cfg.saturation))
    x = x * np.exp(rng.uniform(-cfg.white_balance, cfg.white_balance, 3)).astype(np.float32)
    mean = x.mean()
    x = mean + (x - mean) * np.exp(rng.uniform(-cfg.contrast, cfg.contrast))
    x = x * np.exp(rng.uniform(-cfg.brightness, cfg.brightness))
    if rng.random() < cfg.p_highlights:
        x = _highlights(x, rng)
    if rng.random() < cfg.p_overexpose:
        x = x * rng.uniform(1.6, 3.0)
    x = np.clip(x, 0.0, 1.0) ** rng.uniform(*cfg.gamma)
    if rng.random() < cfg.p_blur:
        x = cv2.GaussianBlur(x, (0, 0), rng.uniform(0.5, 1.5))
    out = x * 255.0 + rng.normal(0.0, rng.uniform(0, cfg.noise_std), x.shape).astype(np.float32)
    return np.clip(out + 0.5, 0, 255).astype(np.uint8)


def augment(rgb: np.ndarray, mask: np.ndarray, out_hw: tuple[int, int], cfg: AugmentConfig,
            rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(uint8 RGB at out_hw, bool mask at out_hw)."""
    img, m = geometric(rgb, mask, out_hw, cfg, rng)
    return photometric(img, cfg, rng), m > 0.5
