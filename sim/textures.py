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
TILE_PLATES = 14  # scales across one tile
TILE_ALBEDO_SCALE = 2.0  # tile value 255 means 2x the tree's bark colour (room for resin, dust)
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


def _voronoi(rng: np.random.Generator, size: int, cells_x: int, cells_y: int, stretch: float, warp: float):
    """Periodic jittered-grid Voronoi on domain-warped coordinates (wavy plate borders):
    nearest/second-nearest distances, cell index and the position relative to the cell's seed
    (vertical, in cell heights) per pixel. Vertical distances are divided by ``stretch``."""
    cw, ch = size / cells_x, size / cells_y
    jitter = rng.uniform(0.15, 0.85, size=(cells_y, cells_x, 2))
    px = (np.arange(cells_x)[None, :] + jitter[..., 0]) * cw
    py = (np.arange(cells_y)[:, None] + jitter[..., 1]) * ch
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float32)
    xs = np.mod(xs + warp * periodic_noise(rng, size, beta=1.8, lo_cut=3.0), size)
    ys = np.mod(ys + warp * periodic_noise(rng, size, beta=1.8, lo_cut=3.0), size)
    ci = np.minimum((xs // cw).astype(np.int32), cells_x - 1)
    cj = np.minimum((ys // ch).astype(np.int32), cells_y - 1)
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
    """A periodic spruce-bark tile and its mip levels, each HxWx4 uint8: linear albedo detail
    R, G, B (255 = 1.0 times the tree's bark colour) and height (0 deep crack .. 255 lifted
    scale edge). It spans ``TILE_PLATES`` scales across; the renderer scales it to the tree's
    plate size. Spruce bark: thin rounded scales whose lower edges lift off, reddish where
    fresh, grey where weathered, with thin dark cracks between them."""
    rng = np.random.default_rng([_TILE_SALT, variant])
    size = TILE_PX
    cells_x, cells_y = TILE_PLATES, TILE_PLATES - 2
    f1, f2, idx, rel_y = _voronoi(rng, size, cells_x, cells_y, stretch=1.25, warp=0.18 * size / cells_x)
    n_cells = cells_x * cells_y
    cell_bright = rng.uniform(0.6, 1.0, n_cells).astype(np.float32)
    cell_hue = rng.beta(1.2, 1.6, n_cells).astype(np.float32)  # 0 grey weathered .. 1 fresh red-brown
    cell_lift = rng.uniform(0.2, 1.0, n_cells).astype(np.float32)
    cell_crack = rng.uniform(1.5, 6.0, n_cells).astype(np.float32)  # crack half-width in texels
    grain = periodic_noise(rng, size, beta=0.5, lo_cut=30.0)
    mid = periodic_noise(rng, size, beta=1.5, lo_cut=5.0)
    fibre = periodic_noise(rng, size, beta=1.0, lo_cut=8.0, y_stretch=6.0)
    flake = periodic_noise(rng, size, beta=1.1, lo_cut=24.0)
    edge = f2 - f1  # 0 on a plate boundary
    crack_w = cell_crack[idx] * (1.0 + 0.6 * np.clip(mid, -1, 2))
    crack = np.clip(1.0 - edge / np.maximum(crack_w, 0.5), 0.0, 1.0) ** 1.3
    # scales overlap like roof tiles: a border at the bottom of a scale is an open, shadowed gap
    # under its lifted edge; at the top it is tucked under the scale above (a faint seam only)
    crack *= 0.25 + 0.75 * np.clip(0.5 + 1.5 * rel_y, 0.0, 1.0)
    # a scale is lifted at its lower edge (rel_y > 0) and tucked under the one above at its top
    lift = np.clip(0.55 + 0.9 * rel_y, 0.0, 1.3) * cell_lift[idx]
    flakes = np.clip((flake - 0.6) * 2.0, 0.0, 1.0)  # thin flakes peeling on the scale surface
    height = 0.3 + 0.5 * lift + 0.07 * mid + 0.03 * grain + 0.1 * flakes
    height = np.clip(height * (1.0 - 0.97 * crack), 0.0, 1.0)
    rim = np.clip(1.0 - edge / 5.0, 0.0, 1.0) * (rel_y > 0.1) * (1.0 - crack)  # bright broken edge of a lifted scale
    bright = cell_bright[idx] * (0.86 + 0.07 * mid + 0.05 * fibre + 0.04 * grain) * (1.0 - 0.8 * crack)
    bright *= 1.0 + 0.25 * rim + 0.12 * flakes
    hue = np.clip(cell_hue[idx] + 0.25 * rim + 0.15 * mid - 0.2 * flakes, 0.0, 1.0)
    hue = hue * (1.0 - crack) + 0.2 * crack
    red, blue = 1.0 + 0.32 * (hue - 0.4), 1.0 - 0.3 * (hue - 0.4)
    planes = [bright * red, bright, bright * blue, height]
    level0 = np.dstack([np.clip(p * 255.0 / (TILE_ALBEDO_SCALE if k < 3 else 1.0), 0, 255)
                        for k, p in enumerate(planes)])
    return _mip_levels(level0.astype(np.uint8), 4)



def _mip_levels(level0: np.ndarray, n: int) -> tuple[np.ndarray, ...]:
    """``level0`` and ``n`` successive 2x INTER_AREA reductions, all read-only (shared caches)."""
    levels = [level0]
    for _ in range(n):
        prev = levels[-1]
        levels.append(cv2.resize(prev, (prev.shape[1] // 2, prev.shape[0] // 2), interpolation=cv2.INTER_AREA))
    for lv in levels:
        lv.setflags(write=False)
    return tuple(levels)


GRAIN_PX = 512
GRAIN_PER_TEXEL = 4  # grain texels per level-0 bark texel


@lru_cache(maxsize=1)
def grain_tile_levels() -> tuple[np.ndarray, ...]:
    """Periodic micro-texture of the bark surface (fibres, flakes, pits ~0.05-0.5 mm), uint8
    around 128, with mip levels; multiplies the albedo at close range."""
    rng = np.random.default_rng([_TILE_SALT, 99])
    g = 0.6 * periodic_noise(rng, GRAIN_PX, beta=0.8, lo_cut=6.0, y_stretch=2.5)
    g += 0.4 * periodic_noise(rng, GRAIN_PX, beta=0.2, lo_cut=60.0)
    return _mip_levels(np.clip(128.0 + 42.0 * g, 0, 255).astype(np.uint8), 3)


@lru_cache(maxsize=2)
def noise_field(shape: tuple[int, int], margin: int = 256) -> np.ndarray:
    """Sensor noise (in the gamma domain) larger than ``shape`` by ``margin``; frames take views at random offsets."""
    from .sensor import NOISE_STD_GAMMA

    field = np.random.default_rng([_TILE_SALT, 7, *shape]).standard_normal(
        (shape[0] + margin, shape[1] + margin), dtype=np.float32)
    field *= NOISE_STD_GAMMA
    field.setflags(write=False)
    return field


def noise_view(rng: np.random.Generator, shape: tuple[int, int]) -> np.ndarray:
    """Sensor noise for one frame: a view into the cached field at a random even offset."""
    margin = 256
    field = noise_field(tuple(shape), margin)
    oy, ox = 2 * rng.integers(0, margin // 2, size=2)
    return field[oy:oy + shape[0], ox:ox + shape[1]]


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
