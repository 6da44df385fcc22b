"""Bark looks per family: the tile a tree's bark detail is sampled from, its scale and colour.

``plates`` is the classic spruce tile of ``sim.textures`` (scales across a tile:
``TILE_PLATES``); ``flakes``, ``furrowed`` and ``smooth`` are procedural tiles of their own (same
format: HxWx4 uint8, linear albedo R, G, B relative to the tree's bark colour, 255 =
``TILE_ALBEDO_SCALE`` x, and height 0 deep .. 255 raised; periodic, with mip levels, built once
per process from fixed seeds); ``scan`` is a photo-scanned texture (``sim.scans``) at its
physical width times the tree's ``texture_scale``, its own mean colour as the bark colour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from .scans import bark_scan, scan_tile_levels
from .specs import TreeSpec
from .textures import (
    BARK_VARIANTS,
    TILE_ALBEDO_SCALE,
    TILE_PLATES,
    TILE_PX,
    _mip_levels,
    _voronoi,
    bark_tile_levels,
    periodic_noise,
)

_GREY_BARK = np.array([0.30, 0.25, 0.20], np.float32)
_RED_BARK = np.array([0.40, 0.22, 0.13], np.float32)
# features (plates, flakes, ridges, lenticel rows) across one tile; plate_size_m is their size
TILE_FEATURES = {"plates": TILE_PLATES, "flakes": 40, "furrowed": 9, "smooth": 12}
FAMILY_VARIANTS = 3
_SALT = 0xBA2C_F4


@dataclass(frozen=True)
class BarkLook:
    """What the renderer needs of a tree's bark: the tile's mip levels, metres of bark across
    the tile, the bark colour (linear RGB of tile value 255 / TILE_ALBEDO_SCALE), and how much
    the relief darkens crevices in sky light (``ao``) and in the sun (``crack``): a photo
    already holds its own crevice shading, so a scan gets a lighter touch."""

    levels: tuple[np.ndarray, ...]
    tile_m: float
    rgb: np.ndarray
    ao: float
    crack: float


def classic_rgb(tree: TreeSpec) -> np.ndarray:
    return (1.0 - tree.bark_tone) * _GREY_BARK + tree.bark_tone * _RED_BARK


def bark_look(tree: TreeSpec) -> BarkLook:
    if tree.bark_family == "plates":
        return BarkLook(bark_tile_levels(tree.seed % BARK_VARIANTS), tree.plate_size_m * TILE_PLATES,
                        classic_rgb(tree), 1.0, 1.0)
    if tree.bark_family == "scan":
        assert tree.scan_texture is not None  # TreeSpec checks it
        levels, mean = scan_tile_levels(tree.scan_texture)
        if levels[0].shape[0] != TILE_PX:
            raise ValueError(f"bark scan {tree.scan_texture}: tile must be {TILE_PX} px, got {levels[0].shape[0]}")
        return BarkLook(levels, bark_scan(tree.scan_texture).width_m * tree.texture_scale, mean, 0.35, 0.4)
    levels = family_tile_levels(tree.bark_family, tree.seed % FAMILY_VARIANTS)
    return BarkLook(levels, tree.plate_size_m * TILE_FEATURES[tree.bark_family], classic_rgb(tree), 1.0, 1.0)


def _pack(bright: np.ndarray, hue: np.ndarray, height: np.ndarray) -> tuple[np.ndarray, ...]:
    """Brightness, hue (0 grey .. 1 fresh red-brown) and height (0..1) -> tile mip levels."""
    red, blue = 1.0 + 0.32 * (hue - 0.4), 1.0 - 0.3 * (hue - 0.4)
    planes = [bright * red, bright, bright * blue]
    level0 = np.dstack([np.clip(p * 255.0 / TILE_ALBEDO_SCALE, 0, 255) for p in planes]
                       + [np.clip(height * 255.0, 0, 255)])
    return _mip_levels(level0.astype(np.uint8), 4)


def _flakes(rng: np.random.Generator, size: int) -> tuple[np.ndarray, ...]:
    """Fine thin flakes: many small, thin scales peeling at their lower edge, overlapping like
    shingles, with bright broken edges and shallow gaps (little dark crack)."""
    n = TILE_FEATURES["flakes"]
    f1, f2, idx, rel_y = _voronoi(rng, size, n, n - 10, stretch=1.8, warp=0.35 * size / n)
    cells = n * (n - 10)
    edge = f2 - f1
    gap = np.clip(1.0 - edge / rng.uniform(0.6, 1.6, cells)[idx], 0.0, 1.0) * np.clip(0.3 + 1.4 * rel_y, 0.0, 1.0)
    lift = np.clip(0.4 + 1.1 * rel_y, 0.0, 1.3) * rng.uniform(0.2, 0.9, cells)[idx]
    grain = periodic_noise(rng, size, beta=0.6, lo_cut=40.0)
    mid = periodic_noise(rng, size, beta=1.6, lo_cut=4.0)
    fibre = periodic_noise(rng, size, beta=1.0, lo_cut=10.0, y_stretch=5.0)
    height = np.clip((0.4 + 0.4 * lift + 0.06 * mid + 0.05 * grain) * (1.0 - 0.6 * gap), 0.0, 1.0)
    rim = np.clip(1.0 - edge / 3.5, 0.0, 1.0) * (rel_y > 0.15) * (1.0 - gap)
    bright = rng.uniform(0.65, 1.05, cells)[idx] * (0.88 + 0.07 * mid + 0.05 * fibre + 0.05 * grain)
    bright *= (1.0 - 0.45 * gap) * (1.0 + 0.45 * rim)
    hue = np.clip(rng.beta(1.5, 1.5, cells)[idx] + 0.2 * mid - 0.35 * rim + 0.1 * gap, 0.0, 1.0)
    return _pack(bright, hue, height)


def _furrowed(rng: np.random.Generator, size: int) -> tuple[np.ndarray, ...]:
    """Ridged and furrowed: long vertical ridges split by deep dark furrows, cross-cracked."""
    ridge_n = periodic_noise(rng, size, beta=1.7, lo_cut=TILE_FEATURES["furrowed"] * 0.6, y_stretch=9.0)
    fine = periodic_noise(rng, size, beta=1.2, lo_cut=30.0, y_stretch=4.0)
    cross = periodic_noise(rng, size, beta=1.0, lo_cut=20.0)
    ridge = np.clip(0.5 + 0.9 * ridge_n + 0.15 * fine, 0.0, 1.0)
    furrow = np.clip(1.0 - ridge * 2.2, 0.0, 1.0) ** 1.5
    # ridges break into long plates along short horizontal cracks
    ys = np.arange(size, dtype=np.float32)[:, None]
    breaks = np.abs(np.sin(ys / size * math.pi * rng.integers(6, 14) + 2.0 * cross)) < 0.05
    height = np.clip(0.15 + 0.8 * ridge ** 0.7 - 0.35 * breaks * ridge + 0.04 * fine, 0.0, 1.0)
    bright = (0.95 + 0.08 * fine) * (1.0 - 0.75 * furrow) * (1.0 - 0.3 * breaks)
    bright *= 1.0 + 0.15 * np.clip(ridge - 0.7, 0.0, 1.0)  # weathered grey tops
    hue = np.clip(0.35 + 0.5 * furrow - 0.25 * np.clip(ridge - 0.6, 0, 1) + 0.1 * cross, 0.0, 1.0)
    return _pack(bright, hue, height)


def _smooth(rng: np.random.Generator, size: int) -> tuple[np.ndarray, ...]:
    """Smooth young bark: low relief, soft colour patches, horizontal lenticels, a few fine cracks."""
    patches = periodic_noise(rng, size, beta=1.8, lo_cut=3.0)
    fine = periodic_noise(rng, size, beta=0.7, lo_cut=60.0)
    height = 0.6 + 0.05 * patches + 0.02 * fine
    bright = 1.0 + 0.08 * patches + 0.03 * fine
    hue = np.clip(0.3 + 0.15 * patches, 0.0, 1.0)
    lent = np.zeros((size, size), np.uint8)
    n_len = int(rng.integers(300, 700))
    xs, ys = rng.uniform(0, size, n_len), rng.uniform(0, size, n_len)
    half_w = rng.uniform(2.0, 9.0, n_len)
    for x, y, w in zip(xs, ys, half_w):
        for ox in (-size, 0, size):  # wrap: the tile stays periodic
            for oy in (-size, 0, size):
                cv2.ellipse(lent, (int(x + ox), int(y + oy)), (int(w), max(1, int(w / 4))), 0, 0, 360, 255, -1)
    lent_f = cv2.GaussianBlur(lent.astype(np.float32) / 255.0, (0, 0), 0.8)
    dark = rng.random() < 0.5  # lenticels darker or lighter than the bark, per tile
    bright = bright * (1.0 - 0.35 * lent_f) if dark else bright * (1.0 + 0.3 * lent_f)
    height = height - 0.25 * lent_f
    cr = np.abs(periodic_noise(rng, size, beta=1.4, lo_cut=6.0, y_stretch=3.0)) < 0.03
    bright = bright * (1.0 - 0.4 * cr)
    height = height - 0.3 * cr
    return _pack(bright.astype(np.float32), hue.astype(np.float32), np.clip(height, 0.0, 1.0).astype(np.float32))


_BUILDERS = {"flakes": _flakes, "furrowed": _furrowed, "smooth": _smooth}


@lru_cache(maxsize=3 * FAMILY_VARIANTS)
def family_tile_levels(family: str, variant: int) -> tuple[np.ndarray, ...]:
    """The periodic tile (mip levels) of a procedural bark family other than plates."""
    if family not in _BUILDERS:
        raise ValueError(f"no procedural tile for bark family {family!r}; have {', '.join(_BUILDERS)}")
    rng = np.random.default_rng([_SALT, list(_BUILDERS).index(family), variant])
    return _BUILDERS[family](rng, TILE_PX)
