"""Render one frame of a tree: a pure function of (TreeSpec, FrameSpec, SimCamera).

Speed: everything smooth (geometry, light, bark colour, lichen, moss, background) is computed on
a coarse grid and upsampled with cv2.resize; bark detail comes from a cached periodic tile
sampled with one fixed-point cv2.remap; colour is formed directly as the BayerRG8 mosaic (one
value per photosite) and the RGB image is OpenCV's debayering of it (COLOR_BayerRGGB2RGB), as
the runtime does with the real camera. About 25 full-resolution passes in all.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from scipy.special import ndtri

from . import optics
from .background import render_background, render_background_family
from .barks import BarkLook, bark_look
from .camera import SimCamera
from .families import FamilyMix
from .foliage import foliage_front
from .geometry import CoarseMaps, Trunk, coarse_maps, trunk_pose
from .lighting import Light, light_for, sun_direction, sun_visibility
from .marks import DISTRACTOR_KINDS, Marks, place_marks, stamp_marks
from .sensor import expose, to_mosaic
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree
from .textures import (
    GRAIN_PER_TEXEL,
    TILE_ALBEDO_SCALE,
    TILE_PX,
    grain_tile_levels,
    smooth_noise,
)

log = logging.getLogger(__name__)

_COARSE = 4  # geometry / light grid: 1/4 of the image
_BG_COARSE = 16  # background grid: 1/16 of the image (it is far out of focus)
_PROFILE_STEP_M = 0.004
_LICHEN = np.array([0.42, 0.46, 0.36], np.float32)  # grey-green foliose / crustose lichen
_MOSS = np.array([0.12, 0.20, 0.05], np.float32)
_AO_LUT = (0.35 + 0.65 * np.sqrt(np.arange(256) / 255.0)).astype(np.float32).reshape(1, 256)
_SHADOW_LUT = (1.0 - 0.85 * np.clip(((128.0 - np.arange(256)) * 2 / 255.0 - 0.06) * 6.0, 0.0, 1.0)).astype(
    np.float32).reshape(1, 256)  # occluder higher than the point by > 6 % of the relief -> shadow
_CRACK_LUT = np.clip(np.arange(256) / 255.0 * 3.5, 0.08, 1.0).astype(np.float32).reshape(1, 256)
_BLACKFLY = SimCamera()  # the default camera (a frozen record)


@dataclass(frozen=True)
class SimFrame:
    """A rendered frame with its ground truth.

    ``holes``: (N, 3) float32 x, y, r in pixels of the visible entrance holes (centre inside the
    mask, not fully hidden); r = hole radius * fx / depth (the radius along the trunk axis; the
    circumferential one is shorter by the foreshortening cosine).
    ``distractors``: (M, 4) float32 x, y, r, kind index into ``DISTRACTOR_KINDS``.
    ``hidden``: (N,) bool, per hole: partly under a bark scale.
    ``hole_extent_px``: (N, 2) half width and half height of each hole's (foreshortened) ellipse.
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
    hidden: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    hole_extent_px: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.float32))  # per hole: box half w, h


def _up(a: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    return cv2.resize(a, size, interpolation=cv2.INTER_LINEAR)


def _rng(tree: TreeSpec, frame: FrameSpec, part: int) -> np.random.Generator:
    return np.random.default_rng([tree.seed, frame.seed, part])


def _edge_profile(tree: TreeSpec) -> np.ndarray:
    """Radius deviation (m) along the trunk: scales and flakes stick out of the outline."""
    rng = np.random.default_rng([tree.seed, 11])
    n = 4096
    coarse = rng.standard_normal(n // 4)
    prof = np.interp(np.arange(n) / 4.0, np.arange(n // 4), coarse, period=n // 4)
    prof += 0.3 * np.interp(np.arange(n) / 1.5, np.arange(n), rng.standard_normal(n), period=n)
    return prof * 0.0012 * (tree.plate_size_m / 0.025)


def _visible_h_range(tree: TreeSpec, frame: FrameSpec, camera: SimCamera) -> tuple[float, float]:
    """Axial extent of the trunk in view, from a fixed small grid (the same at every scale)."""
    maps = coarse_maps(tree, frame, camera, (62, 52))
    inside = maps.edge_px > -50.0 * camera.width_px / 2048.0
    h = maps.h_m[inside] if inside.any() else maps.h_m.ravel()
    return float(h.min()) - 0.02, float(h.max()) + 0.02


def _wrapped_remap(tile: np.ndarray, mx: np.ndarray, my: np.ndarray) -> np.ndarray:
    """Sample a periodic power-of-two tile at texel coordinates (>= 0, < 32000)."""
    m1, m2 = cv2.convertMaps(mx, my, cv2.CV_16SC2)
    # wrap the integer texel coordinates into the tile: remap's fast in-range path instead of
    # its per-pixel BORDER_WRAP path (5x slower); the fraction table (m2) is unchanged
    np.bitwise_and(m1, tile.shape[0] - 1, out=m1)
    return cv2.remap(tile, m1, m2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)


def _bark_texture(tree: TreeSpec, frame: FrameSpec, cam: SimCamera, maps, size,
                  look: BarkLook) -> tuple[np.ndarray, np.ndarray | None]:
    """Full-resolution bark detail: HxWx4 uint8 from the tile at the mip level of the pixel
    footprint, and (close up, where it is resolved) HxW uint8 micro-texture, else None."""
    tile_m = look.tile_m
    footprint_m = frame.distance_m / cam.fx_px
    texel0_m = tile_m / TILE_PX
    level = int(np.clip(math.floor(math.log2(max(footprint_m / texel0_m, 1e-9)) + 0.3), 0, 4))
    tile = look.levels[level]
    tpx = tile.shape[0]
    off_s, off_h = np.random.default_rng([tree.seed, 12]).uniform(0, tile_m, 2)
    arc = (maps.theta + frame.azimuth_rad) * (tree.diameter_m / 2)
    up_m = frame.height_m - maps.h_m
    coarse = []
    for c in ((arc + off_s) / texel0_m, (off_h - up_m) / texel0_m):  # level-0 texels
        coarse.append(c - TILE_PX * math.floor(float(c.min()) / TILE_PX))  # whole tiles: the same texels
    grain = None
    grain_ratio = footprint_m / (texel0_m / GRAIN_PER_TEXEL)  # image px per grain texel
    if grain_ratio < 2.5:
        g_level = int(np.clip(math.floor(math.log2(max(grain_ratio, 1e-9)) + 0.3), 0, 3))
        g_tile = grain_tile_levels()[g_level]
        k = GRAIN_PER_TEXEL / 2**g_level
        n = g_tile.shape[0]
        gx, gy = (c * k - n * math.floor(float(c.min()) * k / n) for c in coarse)
        if max(float(gx.max()), float(gy.max())) < 32000:  # close up the trunk in view is small: always
            grain = _wrapped_remap(g_tile, _up(gx.astype(np.float32), size), _up(gy.astype(np.float32), size))
    scale = 2.0**-level
    maps_full = []
    for c in coarse:
        c = c * scale
        if float(c.max()) > 32000:  # fixed-point maps hold int16 coordinates
            c = np.mod(c, tpx)
        maps_full.append(_up(c.astype(np.float32), size))
    return _wrapped_remap(tile, maps_full[0], maps_full[1]), grain


def _bark_colour(tree: TreeSpec, frame: FrameSpec, maps, coarse_shape, px_per_m: float,
                 bark: np.ndarray) -> np.ndarray:
    """Coarse (h, w, 3) linear bark colour: tree tone, patchy variation, lichen, moss near the ground.
    Computed on a grid half as fine again and upsampled (all of it is smooth)."""
    rng = _rng(tree, frame, 1)
    full_shape = coarse_shape
    coarse_shape = (max(4, coarse_shape[0] // 2), max(4, coarse_shape[1] // 2))
    px_per_m = px_per_m * coarse_shape[1] / full_shape[1]
    h_m = cv2.resize(maps.h_m, coarse_shape[::-1], interpolation=cv2.INTER_AREA)
    var = 1.0 + 0.16 * smooth_noise(rng, coarse_shape, cell_px=max(2.0, 0.15 * px_per_m), octaves=3)
    cvar = smooth_noise(rng, coarse_shape, cell_px=max(2.0, 0.25 * px_per_m), octaves=2)
    colour = bark[None, None, :] * var[..., None] * (1.0 + 0.07 * cvar[..., None] * np.array([1, 0, -1], np.float32))
    lich = smooth_noise(rng, coarse_shape, cell_px=max(2.0, 0.08 * px_per_m), octaves=4, persistence=0.6)
    if tree.lichen_cover > 0:
        thr = float(ndtri(1.0 - tree.lichen_cover))  # the noise is ~standard normal
        a_l = np.clip((lich - thr) * 3.0, 0.0, 0.85)[..., None]
        colour = colour * (1.0 - a_l) + _LICHEN * (0.8 + 0.2 * var[..., None]) * a_l
    up_m = frame.height_m - h_m
    moss_field = smooth_noise(rng, coarse_shape, cell_px=max(2.0, 0.08 * px_per_m), octaves=3)
    moss_bias = tree.moss_cover * 3.0 * np.clip(1.2 - up_m, 0.0, 1.2)  # moss grows near the ground
    a_m = np.clip((moss_field + moss_bias - 1.2) * 2.0, 0.0, 1.0)[..., None]
    colour = colour * (1.0 - a_m) + _MOSS * a_m
    return cv2.resize(colour.astype(np.float32), full_shape[::-1], interpolation=cv2.INTER_LINEAR)


@dataclass(frozen=True)
class _Scene:
    """What every step of one render shares: the records, the camera at render scale, the light,
    the trunk's pose and its geometry on the coarse grid."""

    tree: TreeSpec
    frame: FrameSpec
    cam: SimCamera
    light: Light
    trunk: Trunk
    maps: CoarseMaps
    coarse_shape: tuple[int, int]
    px_per_m: float  # coarse pixels per metre of bark
    bark: BarkLook  # the tree's bark family: tile, scale, colour

    @property
    def size(self) -> tuple[int, int]:
        return self.cam.width_px, self.cam.height_px

    @property
    def half(self) -> tuple[int, int]:
        return self.cam.width_px // 2, self.cam.height_px // 2


@dataclass(frozen=True)
class _MarkedBark:
    """Full-resolution bark detail with the holes and distractors stamped in."""

    albedo_u8: np.ndarray  # HxW: the tile channel each photosite sees
    height_u8: np.ndarray  # HxW relief height
    grain: np.ndarray | None  # HxW micro-texture close up, else None
    marks: Marks
    hidden: dict[int, bool]  # per hole index: partly under a bark scale


def _scene(tree: TreeSpec, frame: FrameSpec, cam: SimCamera) -> _Scene:
    W, H = cam.width_px, cam.height_px
    coarse_shape = (max(8, -(-H // _COARSE)), max(8, -(-W // _COARSE)))
    maps = coarse_maps(tree, frame, cam, coarse_shape, _edge_profile(tree), _PROFILE_STEP_M)
    px_per_m = cam.fx_px / frame.distance_m / (W / coarse_shape[1])
    return _Scene(tree, frame, cam, light_for(frame), trunk_pose(tree, frame), maps, coarse_shape, px_per_m,
                  bark_look(tree))


def _marked_bark(sc: _Scene) -> _MarkedBark:
    """Bark detail from the tile, the tree's marks placed and stamped in, the albedo as the mosaic sees it."""
    tree, frame, cam = sc.tree, sc.frame, sc.cam
    W, H = sc.size
    tex, grain = _bark_texture(tree, frame, cam, sc.maps, sc.size, sc.bark)
    bark_rgb = sc.bark.rgb
    marks = place_marks(tree, sc.trunk, cam, frame.height_m, frame.azimuth_rad, _visible_h_range(tree, frame, cam))
    hidden = stamp_marks(marks, tex, bark_rgb * TILE_ALBEDO_SCALE, tree)
    albedo_u8 = np.empty((H // 2, 2, W // 2, 2), np.uint8)  # the tile channel each photosite sees
    albedo_u8[:, 0, :, 0] = tex[0::2, 0::2, 0]
    albedo_u8[:, 0, :, 1] = tex[0::2, 1::2, 1]
    albedo_u8[:, 1, :, 0] = tex[1::2, 0::2, 1]
    albedo_u8[:, 1, :, 1] = tex[1::2, 1::2, 2]
    height_u8 = np.ascontiguousarray(tex[..., 3])
    return _MarkedBark(albedo_u8.reshape(H, W), height_u8, grain, marks, hidden)


def _toward_sun(height_u8: np.ndarray, L: np.ndarray, dist_px: float, lut: np.ndarray) -> np.ndarray:
    """``lut`` of the height here minus the height ``dist_px`` (at least 1 px) towards the sun."""
    norm = math.hypot(float(L[0]), float(L[1])) or 1.0
    k = max(1.0, dist_px)
    sx, sy = int(round(float(L[0]) / norm * k)), int(round(float(L[1]) / norm * k))
    toward = np.roll(height_u8, (-sy, -sx), axis=(0, 1))  # height k px towards the sun
    diff = cv2.addWeighted(height_u8, 0.5, toward, -0.5, 128.0)
    return cv2.LUT(diff, lut)


def _sun_relief(sc: _Scene, height_u8: np.ndarray, L: np.ndarray) -> np.ndarray:
    """Bark relief in the sun: a slope facing the sun (height falling towards it) is lit, the
    other side dark; a lifted scale edge a few px towards the sun casts a short hard shadow;
    cracks and holes stay out of the sun. Full-resolution factor, HxW float32."""
    step = max(sc.cam.width_px / 2048.0, 0.25)
    slope = _toward_sun(height_u8, L, 2.0 * step, _relief_lut(sc.light.bump))
    shadow = _toward_sun(height_u8, L, (7.0 + 6.0 * math.cos(sc.frame.sun_elevation_rad)) * step, _SHADOW_LUT)
    relief: np.ndarray = cv2.multiply(slope, shadow, dst=slope)
    relief *= cv2.LUT(height_u8, _CRACK_LUT if sc.bark.crack == 1.0 else _crack_lut(sc.bark.crack))
    return relief


def _lit_bark(sc: _Scene, bark: _MarkedBark) -> np.ndarray:
    """Light on the bark at each photosite: ambient sky light and sun with cast shadows / dapples,
    shaded on the coarse grid, exposure folded in; times the albedo and micro-texture."""
    tree, frame, light, maps = sc.tree, sc.frame, sc.light, sc.maps
    vignette = _vignette(sc.coarse_shape, frame.camera_look.vignetting)
    colour = _bark_colour(tree, frame, maps, sc.coarse_shape, sc.px_per_m, sc.bark.rgb) * vignette[..., None] * (
        frame.exposure_gain * TILE_ALBEDO_SCALE * brightness_scale(tree) / 255.0)
    amb_c = light.ambient * (0.72 + 0.28 * maps.cos_view)
    ao_lut = _AO_LUT if sc.bark.ao == 1.0 else _ao_lut(sc.bark.ao)
    fg: np.ndarray = cv2.LUT(bark.height_u8, ao_lut)  # crevices get less sky
    fg *= to_mosaic(_up((colour * amb_c[..., None] * light.ambient_rgb).astype(np.float32), sc.half))
    if light.sun > 0:
        L = sun_direction(sc.trunk, frame)
        vis = sun_visibility(_rng(tree, frame, 3), sc.coarse_shape, light, sc.px_per_m)
        sun_c = light.sun * np.clip(maps.normal @ L.astype(np.float32), 0.0, 1.0) * vis
        relief = _sun_relief(sc, bark.height_u8, L)
        relief *= to_mosaic(_up((colour * sun_c[..., None] * light.sun_rgb).astype(np.float32), sc.half))
        fg += relief
        del relief
    fg *= bark.albedo_u8
    if bark.grain is not None:  # micro-texture, strongest in grazing sun
        fg *= cv2.LUT(bark.grain, _grain_lut(0.45 if light.sun > 0 else 0.3))
    return fg


def _over_background(sc: _Scene, fg: np.ndarray) -> np.ndarray:
    """The out-of-focus scene behind, then the trunk over it (in place in ``fg``, anti-aliased
    outline); returns the trunk mask."""
    tree, frame = sc.tree, sc.frame
    W, H = sc.size
    coarse = _BG_COARSE if frame.background in ("forest", "foliage_front") else _BG_FAMILY_COARSE[frame.background]
    bg_shape = (max(4, -(-H // coarse)), max(4, -(-W // coarse)))
    blur = float(_rng(tree, frame, 6).uniform(1.5, 4.0)) * bg_shape[1] / 256.0
    if frame.background in ("forest", "foliage_front"):
        bg_c = render_background(_rng(tree, frame, 5), bg_shape, sc.light, blur_px=blur)
    else:
        bg_c = render_background_family(frame.background, _rng(tree, frame, 5), bg_shape, sc.light, blur,
                                        _bg_context(sc))
    bg_c *= (frame.exposure_gain * _vignette(bg_shape, frame.camera_look.vignetting))[..., None]
    bg = to_mosaic(_up(bg_c.astype(np.float32), sc.half))
    edge = _up(sc.maps.edge_px, sc.size)
    mask = edge > 0.0
    edge += 0.5
    np.clip(edge, 0.0, 1.0, out=edge)  # coverage of the trunk (anti-aliased outline)
    fg -= bg
    fg *= edge
    fg += bg
    if frame.background == "open_sky":  # veiling glare of the bright sky over everything
        strength = float(_rng(tree, frame, 8).uniform(0.005, 0.025))
        glare = cv2.GaussianBlur(bg_c, (0, 0), max(1.0, bg_shape[1] / 8.0)) * strength
        fg += to_mosaic(_up(glare.astype(np.float32), sc.half))
    return mask


def render_frame(tree: TreeSpec, frame: FrameSpec, camera: SimCamera = _BLACKFLY, scale: float = 1.0) -> SimFrame:
    """Render ``frame`` of ``tree``; ``scale`` < 1 renders the same scene smaller (camera.scaled(scale))."""
    cam = camera if scale == 1.0 else camera.scaled(scale)
    sc = _scene(tree, frame, cam)
    bark = _marked_bark(sc)
    fg = _lit_bark(sc, bark)
    mask = _over_background(sc, fg)
    if frame.background == "foliage_front":  # twigs and needles between the camera and the trunk
        fg, mask = foliage_front(_rng(tree, frame, 9), fg, mask, sc.light, frame.exposure_gain, cam,
                                 frame.distance_m)
    look = frame.camera_look
    if look.lens_k1 != 0.0:  # the lens bends the whole scene: image, mask and marks alike
        fg, mask = optics.distort(fg, mask, cam, look.lens_k1)
        bark = _MarkedBark(bark.albedo_u8, bark.height_u8, bark.grain,
                           optics.distort_marks(bark.marks, cam, look.lens_k1), bark.hidden)
    # short exposures (under-exposed frames) are read-noise limited: relatively noisier
    noise_gain = float(np.clip(math.sqrt(0.5 / frame.exposure_gain), 1.0, 2.5))
    bayer = expose(fg, frame.focus_blur_px * cam.width_px / 2048.0, _rng(tree, frame, 7), noise_gain, look,
                   cam.width_px / 2048.0)
    rgb = cv2.cvtColor(bayer, cv2.COLOR_BayerRGGB2RGB)
    if look.jpeg_quality is not None:  # the frame went through JPEG: the raw is what the JPEG holds
        bayer = optics.jpeg_mosaic(rgb, look.jpeg_quality)
        rgb = cv2.cvtColor(bayer, cv2.COLOR_BayerRGGB2RGB)
    return _with_truth(sc, bark, rgb, bayer, mask)


def _grain_lut(contrast: float) -> np.ndarray:
    return np.clip(1.0 + contrast * (np.arange(256) - 128.0) / 128.0, 0.3, 2.0).astype(np.float32).reshape(1, 256)


def _vignette(shape: tuple[int, int], strength: float = 0.18) -> np.ndarray:
    """Lens falloff: 1 on the axis, 1 - ``strength`` in the corners (0.18: 25 mm lens, 2/3\" sensor, f/4-ish)."""
    h, w = shape
    ys = (np.arange(h, dtype=np.float32) + 0.5) / h * 2 - 1
    xs = (np.arange(w, dtype=np.float32) + 0.5) / w * 2 - 1
    r2 = (xs[None, :] ** 2 * (w / h) ** 2 + ys[:, None] ** 2) / (1 + (w / h) ** 2)
    return 1.0 - strength * r2


def _ao_lut(strength: float) -> np.ndarray:
    """Sky light in crevices: ``strength`` 1 is the classic darkening (a lighter one for photos)."""
    return (1.0 - strength * 0.65 * (1.0 - np.sqrt(np.arange(256) / 255.0))).astype(np.float32).reshape(1, 256)


def _crack_lut(strength: float) -> np.ndarray:
    return (1.0 - strength * (1.0 - _CRACK_LUT)).astype(np.float32)


# backgrounds other than the classic forest: grid (1/N of the image) they are drawn on
_BG_FAMILY_COARSE = {"open_sky": 16, "photo": 8, "bark_trunks": 4}


def _bg_context(sc: _Scene) -> dict:
    """What a background family needs of the scene: the camera, the distance, the trunk's image
    column and width, the tree's bark (texture and colour) for trunks that look like it, and the
    panoramas a photo background may show (None: the train ones)."""
    rows = sc.maps.edge_px > 0
    cols = np.nonzero(rows.any(axis=0))[0]
    scale = sc.cam.width_px / sc.coarse_shape[1]
    centre = float(cols.mean() * scale) if len(cols) else sc.cam.width_px / 2
    width = float((cols[-1] - cols[0] + 1) * scale) if len(cols) else 0.0
    return {"camera": sc.cam, "distance_m": sc.frame.distance_m, "trunk_x_px": centre, "trunk_w_px": width,
            "bark": sc.bark, "seed": sc.tree.seed, "photo_backgrounds": sc.frame.photo_backgrounds or None}


def _relief_lut(bump: float) -> np.ndarray:
    slope = (np.arange(256) - 128.0) * 2 / 255.0  # height here minus height towards the sun
    return np.clip(1.0 + bump * 3.0 * slope, 0.1, 2.5).astype(np.float32).reshape(1, 256)


def brightness_scale(tree: TreeSpec) -> float:
    return float(tree.bark_brightness)


def _with_truth(sc: _Scene, bark: _MarkedBark, rgb: np.ndarray, bayer: np.ndarray, mask: np.ndarray) -> SimFrame:
    """The frame with its ground truth: the visible holes (centre inside the mask), their
    ellipses' extents, the distractors and the trunk's size in pixels."""
    tree, frame, cam, marks, hidden = sc.tree, sc.frame, sc.cam, bark.marks, bark.hidden
    H, W = mask.shape
    is_hole = marks.kind == "hole"
    hx, hy, hr = marks.x[is_hole], marks.y[is_hole], marks.r_px[is_hole]
    hole_idx = np.nonzero(is_hole)[0]
    xi, yi = np.round(hx).astype(int), np.round(hy).astype(int)
    in_img = (xi >= 0) & (yi >= 0) & (xi < W) & (yi < H)
    ok = np.zeros(len(hx), bool)
    ok[in_img] = mask[yi[in_img], xi[in_img]]
    holes = np.stack([hx[ok], hy[ok], hr[ok]], axis=1).astype(np.float32).reshape(-1, 3)
    hidden_arr = np.array([hidden.get(int(i), False) for i in hole_idx[ok]], bool)
    # the foreshortened ellipse's bounding box: semi-axis r*aspect*cos(view) along the trunk's
    # circumference (image angle phi), r along its axis
    sel = hole_idx[ok]
    semi_t = np.maximum(marks.r_px[sel] * marks.aspect[sel] * marks.squash[sel], 0.35)
    semi_a = marks.r_px[sel]
    c, s_ = np.cos(marks.phi[sel]), np.sin(marks.phi[sel])
    extent = np.stack([np.hypot(semi_t * c, semi_a * s_), np.hypot(semi_t * s_, semi_a * c)], axis=1)
    dis = ~is_hole
    kinds = np.array([DISTRACTOR_KINDS.index(k) for k in marks.kind[dis]], np.float32)
    distractors = np.stack([marks.x[dis], marks.y[dis], marks.r_px[dis], kinds], axis=1)
    distractors = distractors.astype(np.float32).reshape(-1, 4)
    rows = np.count_nonzero(mask, axis=1)
    covered = rows > 0
    return SimFrame(
        rgb=rgb, bayer=bayer, trunk_mask=mask, holes=holes, tree=tree, frame=frame, camera=cam,
        lighting=frame.lighting, distance_m=frame.distance_m,
        trunk_width_px=float(rows[covered].mean()) if covered.any() else 0.0,
        trunk_height_px=float(covered.sum()), distractors=distractors, hidden=hidden_arr,
        hole_extent_px=extent.astype(np.float32).reshape(-1, 2),
    )


def random_frame(seed: int, *, state: str | None = None, lighting: str | None = None, scale: float = 1.0,
                 families: FamilyMix | None = None) -> SimFrame:
    """One random tree and one random frame of it, all from ``seed`` (looks from ``families``)."""
    rng = np.random.default_rng(seed)
    tree = sample_tree(rng, f"tree_{seed}", state, families=families)
    frame = sample_frame(rng, tree, lighting, families=families)
    return render_frame(tree, frame, scale=scale)
