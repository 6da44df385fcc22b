"""Noise and bark tiles, built once per process from fixed seeds and reused by every frame.

Everything here is a pure function of its arguments (cached with lru_cache), so the cache
never changes what a seed renders. Tiles are periodic: the renderer samples them with
cv2.remap(..., BORDER_WRAP) at any offset and scale.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

TILE_PX = 1024
BARK_VARIANTS = 6
_TILE_SALT = 0x5EED_BA4C


def periodic_noise(rng: np.random.Generator, size: int, beta: float, lo_cut: float = 1.0,
                   y_stretch: float = 1.0) -> np.ndarray:
    """Periodic 1/f^beta noise on a size x size grid, zero mean, unit std (float32).
    ``y_stretch`` > 1 elongates features vertically (bark fibres)."""
    white = rng.standard_normal((size, size))
    fy = np.fft.fftfreq(size)[:, None] * size
    fx = np.fft.rfftfreq(size)[None, :] * size
    f = np.sqrt(fx * fx + (fy * y_stretch) ** 2)
    amp = 1.0 / np.maximum(f, lo_cut) ** beta
    amp[0, 0] = 0.0
    out = np.fft.irfft2(np.fft.rfft2(white) * amp, s=(size, size))
    out -= out.mean()
    out /= out.std() + 1e-12
    return out.astype(np.float32)


def _voronoi(rng: np.random.Generator, size: int, cells_x: int, cells_y: int, stretch: float):
    """Periodic jittered-grid Voronoi: nearest/second-nearest distances and cell index per pixel.
    Distances in pixels with the vertical axis divided by ``stretch`` (plates taller than wide)."""
    cw, ch = size / cells_x, size / cells_y
    jitter = rng.uniform(0.1, 0.9, size=(cells_y, cells_x, 2))
    px = (np.arange(cells_x)[None, :] + jitter[..., 0]) * cw
    py = (np.arange(cells_y)[:, None] + jitter[..., 1]) * ch
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float32)
    ci = (xs // cw).astype(np.int32)
    cj = (ys // ch).astype(np.int32)
    f1 = np.full((size, size), np.inf, np.float32)
    f2 = np.full((size, size), np.inf, np.float32)
    idx = np.zeros((size, size), np.int32)
    dy1 = np.zeros((size, size), np.float32)
    for oj in (-1, 0, 1):
        for oi in (-1, 0, 1):
            nj, ni = cj + oj, ci + oi
            wj, wi = np.mod(nj, cells_y), np.mod(ni, cells_x)
            sx = px[wj, wi] + (ni - wi) * cw
            sy = py[wj, wi] + (nj - wj) * ch
            ddx = xs - sx
            ddy = (ys - sy) / stretch
            dist = np.sqrt(ddx * ddx + ddy * ddy)
            closer = dist < f1
            f2 = np.where(closer, f1, np.minimum(f2, dist))
            f1 = np.where(closer, dist, f1)
            idx = np.where(closer, wj * cells_x + wi, idx)
            dy1 = np.where(closer, ys - sy, dy1)
    return f1, f2, idx, dy1 / ch


@lru_cache(maxsize=BARK_VARIANTS)
def bark_tile_levels(variant: int) -> tuple[np.ndarray, ...]:
    """A periodic spruce-bark tile and its mip levels, each HxWx4 uint8:
    0 plate brightness, 1 height (0 deep crack .. 255 lifted plate edge), 2 plate hue, 3 fine grain.
    The tile spans 12 plates across; the renderer scales it to the tree's plate size."""
    rng = np.random.default_rng([_TILE_SALT, variant])
    size = TILE_PX
    cells_x, cells_y = 12, 8
    f1, f2, idx, rel_y = _voronoi(rng, size, cells_x, cells_y, stretch=1.5)
    n_cells = cells_x * cells_y
    cell_bright = rng.uniform(0.55, 1.0, n_cells).astype(np.float32)
    cell_hue = rng.uniform(0.0, 1.0, n_cells).astype(np.float32)
    cell_lift = rng.uniform(0.3, 1.0, n_cells).astype(np.float32)
    cell_crack = rng.uniform(2.0, 9.0, n_cells).astype(np.float32)  # crack half-width in texels
    grain = periodic_noise(rng, size, beta=0.6, lo_cut=20.0)
    mid = periodic_noise(rng, size, beta=1.4, lo_cut=6.0)
    fibre = periodic_noise(rng, size, beta=1.0, lo_cut=8.0, y_stretch=8.0)
    edge = f2 - f1  # 0 on a plate boundary
    crack_w = cell_crack[idx] * (1.0 + 0.5 * mid)
    crack = np.clip(1.0 - edge / np.maximum(crack_w, 0.5), 0.0, 1.0) ** 1.5
    # a scale is lifted at its lower edge (rel_y > 0) and tucked under the one above at its top
    lift = np.clip(0.5 + rel_y, 0.0, 1.2) * cell_lift[idx]
    height = 0.25 + 0.55 * lift + 0.08 * mid + 0.04 * grain
    height = height * (1.0 - 0.95 * crack)
    # fresh inner bark shows reddish at lifted edges; old plate surfaces are greyer and flaky
    bright = cell_bright[idx] * (0.85 + 0.08 * mid + 0.07 * fibre) * (1.0 - 0.55 * crack)
    bright *= 0.9 + 0.2 * np.clip(lift - 0.6, 0.0, 1.0)
    hue = np.clip(cell_hue[idx] * 0.7 + 0.3 * np.clip(rel_y + 0.3, 0, 1) + 0.1 * mid, 0.0, 1.0)
    planes = [
        np.clip(bright * 230.0, 0, 255),
        np.clip(height * 255.0, 0, 255),
        np.clip(hue * 255.0, 0, 255),
        np.clip(128.0 + 40.0 * grain, 0, 255),
    ]
    level0 = np.dstack(planes).astype(np.uint8)
    levels = [level0]
    for _ in range(4):
        prev = levels[-1]
        levels.append(cv2.resize(prev, (prev.shape[1] // 2, prev.shape[0] // 2), interpolation=cv2.INTER_AREA))
    for lv in levels:
        lv.setflags(write=False)
    return tuple(levels)


@lru_cache(maxsize=2)
def sensor_noise_tile(size: int = 512) -> np.ndarray:
    """Standard-normal noise tile (float32) reused, at a random offset, for every frame."""
    tile = np.random.default_rng([_TILE_SALT, 7]).standard_normal((size, size)).astype(np.float32)
    tile.setflags(write=False)
    return tile


def tiled_noise(rng: np.random.Generator, shape: tuple[int, int]) -> np.ndarray:
    """A full-size noise field from the cached tile: random roll and flips per frame."""
    tile = sensor_noise_tile()
    n = tile.shape[0]
    oy, ox = rng.integers(0, n, size=2)
    t = np.roll(tile, (int(oy), int(ox)), axis=(0, 1))
    if rng.random() < 0.5:
        t = t[::-1]
    if rng.random() < 0.5:
        t = t.T
    reps = (-(-shape[0] // n), -(-shape[1] // n))
    return np.tile(t, reps)[: shape[0], : shape[1]]


def smooth_noise(rng: np.random.Generator, shape: tuple[int, int], cell_px: float, octaves: int = 3,
                 persistence: float = 0.5) -> np.ndarray:
    """Non-periodic fractal value noise of ``shape`` with features ~``cell_px`` pixels, ~unit std."""
    h, w = shape
    out = np.zeros(shape, np.float32)
    amp, total = 1.0, 0.0
    cell = float(cell_px)
    for _ in range(octaves):
        gh, gw = max(2, int(h / cell) + 2), max(2, int(w / cell) + 2)
        coarse = rng.standard_normal((gh, gw)).astype(np.float32)
        out += amp * cv2.resize(coarse, (w, h), interpolation=cv2.INTER_CUBIC)
        total += amp * amp
        amp *= persistence
        cell /= 2.0
        if cell < 1.0:
            break
    return out / np.sqrt(total)
