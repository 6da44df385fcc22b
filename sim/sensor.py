"""The camera end: Bayer colour filter, defocus, noise, tone curve, 8-bit quantisation.

The scene is formed directly as a BayerRG8 mosaic (R at (0,0), G at (0,1) and (1,0), B at
(1,1)), so noise and blur act per photosite as on the real sensor, and the RGB image is what
OpenCV's debayering (cv2.COLOR_BayerRGGB2RGB) makes of the raw frame.
"""

from __future__ import annotations

import cv2
import numpy as np

from .textures import noise_view

READ_NOISE = 0.003  # std, fraction of full scale
SHOT_NOISE = 0.0008  # variance per unit signal (fraction of full scale)


def to_mosaic(half_rgb: np.ndarray) -> np.ndarray:
    """(H/2, W/2, 3) per-cell colour -> (H, W) RGGB mosaic."""
    h2, w2, _ = half_rgb.shape
    out = np.empty((h2, 2, w2, 2), np.float32)
    out[:, 0, :, 0] = half_rgb[..., 0]
    out[:, 0, :, 1] = half_rgb[..., 1]
    out[:, 1, :, 0] = half_rgb[..., 1]
    out[:, 1, :, 1] = half_rgb[..., 2]
    return out.reshape(2 * h2, 2 * w2)


def _blur_planes(mosaic: np.ndarray, sigma_px: float) -> None:
    """Gaussian defocus applied in place to each of the four Bayer planes (colours never mix)."""
    if sigma_px < 0.3:
        return
    s = max(sigma_px / 2.0, 0.2)
    for dy in (0, 1):
        for dx in (0, 1):
            plane = np.ascontiguousarray(mosaic[dy::2, dx::2])
            mosaic[dy::2, dx::2] = cv2.GaussianBlur(plane, (0, 0), s)


def expose(signal: np.ndarray, blur_px: float, rng: np.random.Generator, noise_gain: float = 1.0) -> np.ndarray:
    """Linear signal mosaic (exposure applied; 1.0 = full well) -> uint8 BayerRG8 frame. Modifies ``signal``.

    Noise is added after the gamma-2 tone curve, where shot noise is signal-independent
    (sqrt is its variance-stabilising transform): std sqrt(SHOT_NOISE)/2, plus the read noise
    as it appears at a mid-dark level. Same statistics as adding it before, four passes fewer."""
    _blur_planes(signal, blur_px)
    np.clip(signal, 0.0, 1.0, out=signal)
    np.sqrt(signal, out=signal)  # tone curve: gamma 2
    noise = noise_view(rng, signal.shape)
    if noise_gain != 1.0:
        noise = noise * np.float32(noise_gain)
    signal += noise
    return cv2.convertScaleAbs(signal, alpha=255.0)


NOISE_STD_GAMMA = float(np.sqrt(SHOT_NOISE + (READ_NOISE / 0.15) ** 2) / 2.0)
