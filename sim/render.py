"""Render one frame of a tree: a pure function of (TreeSpec, FrameSpec, SimCamera).

Speed: everything smooth (geometry, light, colour, background) is computed on a coarse grid
and upsampled with cv2.resize; the bark detail comes from a cached periodic tile sampled with
one fixed-point cv2.remap; colour is formed directly as the BayerRG8 mosaic (one value per
pixel), and the RGB image is the camera's own debayering of it (cv2.COLOR_BayerRGGB2RGB).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from .background import render_background
from .camera import SimCamera
from .geometry import coarse_maps, trunk_pose
from .lighting import light_for, sun_direction, sun_visibility
from .marks import DISTRACTOR_KINDS, place_marks, stamp_marks
from .sensor import expose, times_colour, to_mosaic
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree
from .textures import BARK_VARIANTS, TILE_PX, bark_tile_levels, smooth_noise

log = logging.getLogger(__name__)

_COARSE = 4  # geometry / light grid: 1/4 of the image
_BG_COARSE = 8  # background grid: 1/8 of the image
_PROFILE_STEP_M = 0.004
_GREY_BARK = np.array([0.40, 0.35, 0.31], np.float32)
_RED_BARK = np.array([0.50, 0.32, 0.22], np.float32)
_LICHEN = np.array([0.55, 0.60, 0.50], np.float32)
_MOSS = np.array([0.16, 0.26, 0.07], np.float32)


@dataclass(frozen=True)
class SimFrame:
    """A rendered frame with its ground truth.

    ``holes``: (N, 3) float32 x, y, r in pixels of the visible entrance holes (centre inside the
    mask, not fully hidden); r = hole radius * fx / depth (the radius along the trunk axis; the
    circumferential one is shorter by the foreshortening cosine).
    ``distractors``: (M, 4) float32 x, y, r, kind index into ``DISTRACTOR_KINDS``.
    """

    rgb: np.ndarray
    bayer: np.ndarray
    trunk_mask: np.ndarray
    holes: np.ndarray
    tree: TreeSpec
    frame: FrameSpec
    camera: SimCamera
    lighting: str
    distance_m: float
    trunk_width_px: float
    trunk_height_px: float
    distractors: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.float32))
    hidden: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # per hole: half under a plate


def _up(a: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    return cv2.resize(a, size, interpolation=cv2.INTER_LINEAR)


def _rng(tree: TreeSpec, frame: FrameSpec, part: int) -> np.random.Generator:
    return np.random.default_rng([tree.seed, frame.seed, part])


def _edge_profile(tree: TreeSpec) -> np.ndarray:
    """Radius deviation (m) along the trunk: plates and flakes stick out of the outline."""
    rng = np.random.default_rng([tree.seed, 11])
    n = 4096
    coarse = rng.standard_normal(n // 4)
    prof = np.interp(np.arange(n) / 4.0, np.arange(n // 4), coarse, period=n // 4)
    prof += 0.5 * rng.standard_normal(n)
    return (prof * 0.0015 * (tree.plate_size_m / 0.025)).astype(np.float64)


def _visible_h_range(tree: TreeSpec, frame: FrameSpec, camera: SimCamera) -> tuple[float, float]:
    """Axial extent of the trunk in view, from a fixed small grid (independent of scale)."""
    maps = coarse_maps(tree, frame, camera, (62, 52))
    inside = maps.edge_px > -50.0 * camera.width_px / 2048.0
    h = maps.h_m[inside] if inside.any() else maps.h_m.ravel()
    pad = 0.02
    return float(h.min()) - pad, float(h.max()) + pad


def render_frame(tree: TreeSpec, frame: FrameSpec, camera: SimCamera = SimCamera(), scale: float = 1.0) -> SimFrame:
    cam = camera if scale == 1.0 else camera.scaled(scale)
    W, H = cam.width_px, cam.height_px
    size = (W, H)
    light = light_for(frame)
    trunk = trunk_pose(tree, frame)
    R = trunk.radius_m
    coarse_shape = (max(8, -(-H // _COARSE)), max(8, -(-W // _COARSE)))
    maps = coarse_maps(tree, frame, cam, coarse_shape, _edge_profile(tree), _PROFILE_STEP_M)
    px_per_m_coarse = cam.fx_px / frame.distance_m / (W / coarse_shape[1])

    # ---- bark texture coordinates (m on the surface) -> tile texels, mip level by footprint
    variant = tree.seed % BARK_VARIANTS
    tile_m = tree.plate_size_m * 12.0
    footprint_m = frame.distance_m / cam.fx_px
    level = int(np.clip(math.floor(math.log2(max(footprint_m / (tile_m / TILE_PX), 1e-9)) + 0.3), 0, 4))
    tile = bark_tile_levels(variant)[level]
    tpx = tile.shape[0]
    trng = np.random.default_rng([tree.seed, 12])
    off_s, off_h = trng.uniform(0, tile_m, 2)
    arc = (maps.theta + frame.azimuth_rad) * R
    up_m = frame.height_m - maps.h_m  # height above ground, m
    mx = _up(((arc + off_s) * (tpx / tile_m)).astype(np.float32), size)
    my = _up(((off_h - up_m) * (tpx / tile_m)).astype(np.float32), size)
    m1, m2 = cv2.convertMaps(np.mod(mx, tpx), np.mod(my, tpx), cv2.CV_16SC2)
    tex = cv2.remap(tile, m1, m2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)
    del mx, my, m1, m2

    # ---- bark albedo (luminance part), relief height, plate hue
    vrng = _rng(tree, frame, 1)
    var = 1.0 + 0.18 * smooth_noise(vrng, coarse_shape, cell_px=max(2.0, 0.15 * px_per_m_coarse), octaves=3)
    lich = smooth_noise(vrng, coarse_shape, cell_px=max(2.0, 0.05 * px_per_m_coarse), octaves=3, persistence=0.6)
    lich_thr = float(np.quantile(lich, 1.0 - tree.lichen_cover)) if tree.lichen_cover > 0 else 1e9
    moss_field = smooth_noise(vrng, coarse_shape, cell_px=max(2.0, 0.08 * px_per_m_coarse), octaves=2)
    moss_bias = tree.moss_cover * 3.0 * np.clip(1.2 - up_m, 0.0, 1.2)  # moss grows near the ground
    moss = np.clip((moss_field + moss_bias - 1.2) * 2.0, 0.0, 1.0).astype(np.float32)
    grain = tex[..., 3].astype(np.float32) * (1.0 / 255.0)
    lich_soft = _up(np.clip((lich - lich_thr) * 2.5, -1.0, 1.0).astype(np.float32), size)
    lichen_a = np.clip(lich_soft * 2.0 + (grain - 0.5) * 2.5, 0.0, 1.0)
    albedo = tex[..., 0].astype(np.float32) * (tree.bark_brightness / 255.0)
    albedo *= _up(var.astype(np.float32), size)
    albedo += lichen_a * (0.95 * (0.8 + 0.4 * grain) - albedo)
    moss_a = _up(moss, size)
    albedo *= 1.0 - 0.4 * moss_a
    height = tex[..., 1].astype(np.float32) * (1.0 / 255.0)
    height += lichen_a * (0.55 - height) * 0.8
    hue = tex[..., 2].astype(np.float32) * (1.0 / 255.0)
    hue *= 1.0 - lichen_a

    # ---- marks: holes and distractors, placed in metres, stamped in pixels
    marks = place_marks(_rng(tree, frame, 2), tree, trunk, cam, _visible_h_range(tree, frame, cam))
    hidden: dict[int, bool] = {}
    stamp_marks(marks, albedo, height, hue, tree, hidden)

    # ---- light: ambient + sun (cast shadows, dapples) on the coarse grid, relief at full res
    n = maps.normal
    amb_c = light.ambient * (0.72 + 0.28 * maps.cos_view) * (1.0 - 0.2 * moss)
    sun_c = np.zeros(coarse_shape, np.float32)
    L = sun_direction(trunk, frame)
    if light.sun > 0:
        vis = sun_visibility(_rng(tree, frame, 3), coarse_shape, light, px_per_m_coarse)
        sun_c = light.sun * np.clip(n @ L.astype(np.float32), 0.0, 1.0) * vis
    amb = _up(amb_c.astype(np.float32), size)
    ao = 0.4 + 0.6 * np.sqrt(np.clip(height, 0.0, 1.0))
    l_amb = albedo * amb * ao
    if light.sun > 0:
        sun = _up(sun_c.astype(np.float32), size)
        lx, ly = float(L[0]), float(L[1])
        norm = math.hypot(lx, ly) or 1.0
        k = max(1, round(2.0 * max(W / 2048.0, 0.25) / 0.5))
        sx, sy = int(round(lx / norm * k)), int(round(ly / norm * k))
        shifted = np.roll(height, (sy, sx), axis=(0, 1))
        relief = np.clip(1.0 + light.bump * 3.0 * (height - shifted), 0.15, 2.5)
        relief *= np.clip(height * 3.0, 0.1, 1.0)  # cracks and holes stay out of the sun
        l_sun = albedo * sun * relief
    else:
        l_sun = None

    # ---- colour, as the Bayer mosaic directly
    half = (W // 2, H // 2)
    tone = tree.bark_tone
    bark_rgb = (1.0 - tone) * _GREY_BARK + tone * _RED_BARK
    crng = _rng(tree, frame, 4)
    cvar = smooth_noise(crng, coarse_shape, cell_px=max(2.0, 0.2 * px_per_m_coarse), octaves=2)
    chroma_c = bark_rgb[None, None, :] * (1.0 + 0.06 * cvar[..., None] * np.array([1.0, 0.0, -1.0], np.float32))
    lich_c = np.clip((lich - lich_thr) * 2.5 + 0.3, 0.0, 1.0)[..., None]
    chroma_c = chroma_c * (1 - 0.7 * lich_c) + _LICHEN * 0.7 * lich_c
    chroma_c = chroma_c * (1 - moss[..., None]) + (_MOSS / 0.45) * 0.45 * moss[..., None]
    chroma = to_mosaic(_up(chroma_c.astype(np.float32), half))
    chroma *= 1.0 + times_colour(hue - 0.5, (0.35, 0.0, -0.28))
    fg = times_colour(l_amb, light.ambient_rgb)
    if l_sun is not None:
        fg += times_colour(l_sun, light.sun_rgb)
    fg *= chroma

    bg_shape = (max(4, -(-H // _BG_COARSE)), max(4, -(-W // _BG_COARSE)))
    bg_c = render_background(_rng(tree, frame, 5), bg_shape, light, blur_px=float(_rng(tree, frame, 6).uniform(1.5, 4.0)))
    bg = to_mosaic(_up(bg_c, half))
    edge = _up(maps.edge_px, size)
    mask = edge > 0.0
    alpha = np.clip(edge + 0.5, 0.0, 1.0)
    radiance = bg + alpha * (fg - bg)

    bayer = expose(radiance, frame.exposure_gain, frame.focus_blur_px * W / 2048.0, _rng(tree, frame, 7))
    rgb = cv2.cvtColor(bayer, cv2.COLOR_BayerRGGB2RGB)

    # ---- ground truth
    is_hole = marks.kind == "hole"
    hx, hy, hr = marks.x[is_hole], marks.y[is_hole], marks.r_px[is_hole]
    hole_idx = np.nonzero(is_hole)[0]
    xi, yi = np.round(hx).astype(int), np.round(hy).astype(int)
    in_img = (xi >= 0) & (yi >= 0) & (xi < W) & (yi < H)
    ok = np.zeros(len(hx), bool)
    ok[in_img] = mask[yi[in_img], xi[in_img]]
    holes = np.stack([hx[ok], hy[ok], hr[ok]], axis=1).astype(np.float32).reshape(-1, 3)
    hidden_arr = np.array([hidden.get(int(i), False) for i in hole_idx[ok]], bool)
    dis = ~is_hole
    kinds = np.array([DISTRACTOR_KINDS.index(k) for k in marks.kind[dis]], np.float32)
    distractors = np.stack([marks.x[dis], marks.y[dis], marks.r_px[dis], kinds], axis=1).astype(np.float32).reshape(-1, 4)
    rows = mask.sum(axis=1)
    covered = rows > 0
    width_px = float(rows[covered].mean()) if covered.any() else 0.0
    height_px = float(covered.sum())
    return SimFrame(
        rgb=rgb, bayer=bayer, trunk_mask=mask, holes=holes, tree=tree, frame=frame, camera=cam,
        lighting=frame.lighting, distance_m=frame.distance_m, trunk_width_px=width_px, trunk_height_px=height_px,
        distractors=distractors, hidden=hidden_arr,
    )


def random_frame(seed: int, *, state: str | None = None, lighting: str | None = None, scale: float = 1.0) -> SimFrame:
    """One random tree and one random frame of it, all from ``seed``."""
    rng = np.random.default_rng(seed)
    tree = sample_tree(rng, f"tree_{seed}", state)
    frame = sample_frame(rng, tree, lighting)
    return render_frame(tree, frame, scale=scale)
