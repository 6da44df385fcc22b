"""The camera end: Bayer colour filter, defocus, exposure, noise, tone curve, 8-bit quantisation.

The scene is formed directly as a BayerRG8 mosaic (R at (0,0), G at (0,1) and (1,0), B at
(1,1)), so noise and blur act per photosite as on the real sensor, and the RGB image is what
OpenCV's debayering (cv2.COLOR_BayerRGGB2RGB) makes of the raw frame.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

from .textures import tiled_noise

READ_NOISE = 0.0035  # std, fraction of full scale
SHOT_NOISE = 0.0009  # variance per unit signal (fraction of full scale): ~1100 e- full well


def to_mosaic(half_rgb: np.ndarray) -> np.ndarray:
    """(H/2, W/2, 3) per-cell colour -> (H, W) RGGB mosaic."""
    h2, w2, _ = half_rgb.shape
    out = np.empty((h2, 2, w2, 2), np.float32)
    out[:, 0, :, 0] = half_rgb[..., 0]
    out[:, 0, :, 1] = half_rgb[..., 1]
    out[:, 1, :, 0] = half_rgb[..., 1]
    out[:, 1, :, 1] = half_rgb[..., 2]
    return out.reshape(2 * h2, 2 * w2)


def times_colour(a: np.ndarray, rgb) -> np.ndarray:
    """``a`` (H, W) times a constant colour laid out as the RGGB mosaic (new array)."""
    h, w = a.shape
    r, g, b = (float(c) for c in rgb)
    cell = np.array([[r, g], [g, b]], np.float32)[None, :, None, :]
    return (a.reshape(h // 2, 2, w // 2, 2) * cell).reshape(h, w)


@lru_cache(maxsize=1)
def _tone_lut() -> np.ndarray:
    """Linear [0, 1] in 4096 steps -> 8-bit: sRGB-like gamma with a soft shoulder."""
    x = np.linspace(0.0, 1.0, 4096)
    y = np.where(x < 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    y = y * (1.0 + 0.05) - 0.05 * y * y
    lut = np.clip(np.round(y * 255.0), 0, 255).astype(np.uint8)
    lut.setflags(write=False)
    return lut


def _blur_planes(mosaic: np.ndarray, sigma_px: float) -> np.ndarray:
    """Gaussian defocus applied to each of the four Bayer planes (colours never mix)."""
    if sigma_px < 0.3:
        return mosaic
    out = np.empty_like(mosaic)
    s = sigma_px / 2.0
    for dy in (0, 1):
        for dx in (0, 1):
            plane = np.ascontiguousarray(mosaic[dy::2, dx::2])
            out[dy::2, dx::2] = cv2.GaussianBlur(plane, (0, 0), max(s, 0.2))
    return out


def expose(radiance: np.ndarray, gain: float, blur_px: float, rng: np.random.Generator) -> np.ndarray:
    """Linear radiance mosaic -> uint8 BayerRG8 frame."""
    sig = _blur_planes(radiance, blur_px)
    sig *= gain
    np.clip(sig, 0.0, 1.0, out=sig)
    noise = tiled_noise(rng, sig.shape)
    sig += noise * np.sqrt(READ_NOISE**2 + SHOT_NOISE * sig)
    idx = np.clip(sig * 4095.0, 0.0, 4095.0).astype(np.uint16)
    return _tone_lut()[idx]
