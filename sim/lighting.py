"""Light per frame: ambient sky light, sun (direct or through the canopy), exposure.

All maps here live on the coarse grid; the renderer upsamples them. Sun shadows have a soft
edge anyway (the sun's 0.5 deg disc seen from a few metres), so coarse maps lose nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from .specs import FrameSpec
from .textures import smooth_noise

# linear RGB colour of the light sources
SUN_RGB = np.array([1.0, 0.92, 0.80], np.float32)
SKY_RGB = np.array([0.86, 0.96, 1.12], np.float32)
OVERCAST_RGB = np.array([0.96, 0.99, 1.04], np.float32)


@dataclass(frozen=True)
class Light:
    ambient: float  # sky light on a surface facing the camera
    sun: float  # direct sun on a surface facing it
    bump: float  # how strongly bark relief shows (grazing sun: strong)
    ambient_rgb: np.ndarray
    sun_rgb: np.ndarray
    gain: float  # exposure: multiplies the sensor signal
    dappled: bool
    cast_shadows: bool


def light_for(frame: FrameSpec) -> Light:
    sunny = frame.lighting in ("direct_sun", "dappled")
    if frame.lighting == "direct_sun":
        amb, sun, bump = 0.22, 2.5, 1.6
    elif frame.lighting == "dappled":
        amb, sun, bump = 0.38, 1.5, 1.3
    else:  # overcast, and the two exposure cases (overcast-like light, exposure off)
        amb, sun, bump = 0.95, 0.0, 0.45
    return Light(
        ambient=amb,
        sun=sun,
        bump=bump,
        ambient_rgb=SKY_RGB if sunny else OVERCAST_RGB,
        sun_rgb=SUN_RGB,
        gain=frame.exposure_gain,
        dappled=frame.lighting == "dappled",
        cast_shadows=sunny,
    )


def sun_direction(trunk, frame: FrameSpec) -> np.ndarray:
    """Unit vector towards the sun in camera coordinates (azimuth about the trunk axis from the
    camera-facing side, elevation above the horizontal)."""
    az, el = frame.sun_azimuth_rad, frame.sun_elevation_rad
    horiz = math.cos(az) * trunk.front + math.sin(az) * trunk.side
    return math.cos(el) * horiz - math.sin(el) * trunk.axis


def sun_visibility(rng: np.random.Generator, shape: tuple[int, int], light: Light, px_per_m: float) -> np.ndarray:
    """Fraction of the sun reaching each coarse pixel: 1 in the open, 0 in a cast shadow.
    Direct sun: a few hard shadow bands of neighbouring trunks and branches. Dappled: canopy
    light spots of 3-30 cm."""
    h, w = shape
    vis = np.ones(shape, np.float32)
    if not light.cast_shadows:
        return vis
    if light.dappled:
        spot = smooth_noise(rng, shape, cell_px=max(2.0, 0.12 * px_per_m), octaves=3, persistence=0.6)
        thr = float(rng.uniform(-0.1, 0.6))
        vis = np.clip((spot - thr) * 4.0, 0.0, 1.0)
    # shadow bands: other trunks (wide, steep) and branches (thin, oblique); a band that would
    # leave less than 45 % of the middle of the image in the sun is left out (it is a sunny frame)
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    middle = (slice(None), slice(w // 4, max(w // 4 + 1, 3 * w // 4)))
    n_bands = int(rng.integers(0, 3)) if light.dappled else int(rng.integers(1, 4))
    for _ in range(n_bands):
        trunk_like = rng.random() < 0.4
        angle = rng.normal(0.0, 0.25) if trunk_like else rng.uniform(-1.2, 1.2)
        width = (rng.uniform(0.03, 0.14) if trunk_like else rng.uniform(0.008, 0.05)) * px_per_m
        c = rng.uniform(0.1, 0.9) * w
        dist = (xs - c - (ys - h / 2) * math.tan(angle)) * math.cos(angle)
        band = np.clip(np.abs(dist) / max(width / 2, 0.5) - 0.5, 0.0, 1.0)
        if float((vis * band)[middle].mean()) >= 0.45:
            vis *= band
    return cv2.GaussianBlur(vis, (0, 0), 0.8)
