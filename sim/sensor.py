"""The camera end: Bayer colour filter, defocus, noise, tone curve, 8-bit quantisation.

The scene is formed directly as a BayerRG8 mosaic (R at (0,0), G at (0,1) and (1,0), B at
(1,1)), so noise and blur act per photosite as on the real sensor, and the RGB image is what
OpenCV's debayering (cv2.COLOR_BayerRGGB2RGB) makes of the raw frame.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from .camera import IDEAL_LOOK, CameraLook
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


def to_mosaic_u8(rgb: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 RGB -> (H, W) RGGB mosaic sampled from it (H, W even)."""
    out = np.empty(rgb.shape[:2], np.uint8)
    out[0::2, 0::2] = rgb[0::2, 0::2, 0]
    out[0::2, 1::2] = rgb[0::2, 1::2, 1]
    out[1::2, 0::2] = rgb[1::2, 0::2, 1]
    out[1::2, 1::2] = rgb[1::2, 1::2, 2]
    return out


def _blur_planes(mosaic: np.ndarray, sigma_px: float) -> None:
    """Gaussian defocus applied in place to each of the four Bayer planes (colours never mix)."""
    if sigma_px < 0.3:
        return
    s = max(sigma_px / 2.0, 0.2)
    for dy in (0, 1):
        for dx in (0, 1):
            plane = np.ascontiguousarray(mosaic[dy::2, dx::2])
            mosaic[dy::2, dx::2] = cv2.GaussianBlur(plane, (0, 0), s)


def expose(signal: np.ndarray, blur_px: float, rng: np.random.Generator, noise_gain: float = 1.0,
           look: CameraLook = IDEAL_LOOK, px_scale: float = 1.0) -> np.ndarray:
    """Linear signal mosaic (exposure applied; 1.0 = full well) -> uint8 BayerRG8 frame. Modifies ``signal``.

    Noise is added after the gamma-2 tone curve, where shot noise is signal-independent
    (sqrt is its variance-stabilising transform): std sqrt(SHOT_NOISE)/2, plus the read noise
    as it appears at a mid-dark level. Same statistics as adding it before, four passes fewer.

    ``look`` (default: the ideal camera, nothing changes) scales the Bayer planes by its white
    balance and exposure jitter, smears them along its motion blur (``px_scale``: render px per
    full-resolution px), bends the tone curve to its gamma and scales the noise."""
    gains = np.asarray(look.wb_gains, np.float64) * look.exposure_jitter
    if not np.all(gains == 1.0):
        for (dy, dx), g in zip(((0, 0), (0, 1), (1, 0), (1, 1)), (gains[0], gains[1], gains[1], gains[2])):
            signal[dy::2, dx::2] *= np.float32(g)
    _blur_planes(signal, blur_px)
    if look.motion_blur_px * px_scale >= 0.5:
        _smear_planes(signal, look.motion_blur_px * px_scale, look.motion_blur_angle_rad)
    np.clip(signal, 0.0, 1.0, out=signal)
    if look.gamma == 2.0:
        np.sqrt(signal, out=signal)  # tone curve: gamma 2
    else:
        cv2.pow(signal, 1.0 / look.gamma, dst=signal)
    noise = noise_view(rng, signal.shape)
    noise_gain = noise_gain * look.noise_gain
    if noise_gain != 1.0:
        noise = noise * np.float32(noise_gain)
    signal += noise
    return cv2.convertScaleAbs(signal, alpha=255.0)


def motion_kernel(length_px: float, angle_rad: float) -> np.ndarray:
    """A normalised linear smear of ``length_px`` at image angle ``angle_rad``, centred (odd size)."""
    n = 2 * int(math.ceil(length_px / 2)) + 1
    k = np.zeros((n, n), np.float32)
    c = n // 2
    dx, dy = math.cos(angle_rad), math.sin(angle_rad)
    for t in np.linspace(-length_px / 2, length_px / 2, 4 * n):
        x, y = c + t * dx, c + t * dy
        x0, y0 = int(math.floor(x)), int(math.floor(y))
        fx, fy = x - x0, y - y0
        for ox, oy, w in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)), (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
            if 0 <= x0 + ox < n and 0 <= y0 + oy < n:
                k[y0 + oy, x0 + ox] += w
    return k / k.sum()


def _smear_planes(mosaic: np.ndarray, length_px: float, angle_rad: float) -> None:
    """Motion blur in place on each Bayer plane (half the length in plane pixels)."""
    k = motion_kernel(max(length_px / 2.0, 0.25), angle_rad)
    for dy in (0, 1):
        for dx in (0, 1):
            plane = np.ascontiguousarray(mosaic[dy::2, dx::2])
            mosaic[dy::2, dx::2] = cv2.filter2D(plane, -1, k, borderType=cv2.BORDER_REFLECT)


NOISE_STD_GAMMA = float(np.sqrt(SHOT_NOISE + (READ_NOISE / 0.15) ** 2) / 2.0)
