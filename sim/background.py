"""What lies behind the inspected trunk: out-of-focus trunks, green and brown vegetation, sky gaps.

Rendered as linear RGB radiance on a coarse grid (1/8 of the image or less) and blurred: at
1-4 m focus everything 5-30 m behind is far out of focus, so nothing finer is needed.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import cv2
import numpy as np

from .lighting import Light
from .textures import smooth_noise

_TRUNK_RGB = np.array([0.15, 0.12, 0.10], np.float32)
_GREEN_RGB = np.array([0.05, 0.10, 0.035], np.float32)
_BROWN_RGB = np.array([0.13, 0.09, 0.05], np.float32)
_SKY_RGB = np.array([0.85, 0.92, 1.0], np.float32)


def render_background(rng: np.random.Generator, shape: tuple[int, int], light: Light, blur_px: float) -> np.ndarray:
    """(h, w, 3) float32 linear radiance of the scene behind the trunk."""
    h, w = shape
    level = light.ambient + 0.25 * light.sun
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    # canopy layer: green/brown mix with sky gaps, more sky towards the top
    veg = smooth_noise(rng, shape, cell_px=max(3.0, w / 6), octaves=4, persistence=0.55)
    mix = np.clip(0.5 + 0.6 * smooth_noise(rng, shape, cell_px=max(3.0, w / 4), octaves=2), 0.0, 1.0)
    base = (_GREEN_RGB * mix[..., None] + _BROWN_RGB * (1.0 - mix[..., None])) * (0.7 + 0.3 * veg[..., None])
    img = base * level
    sky_amount = float(rng.uniform(0.0, 0.35))
    sky_field = veg + 1.4 * (0.5 - ys / h) + rng.normal(0.0, 0.3)
    sky = np.clip((sky_field - (1.6 - 2.0 * sky_amount)) * 3.0, 0.0, 1.0)
    img = img * (1.0 - sky[..., None]) + (_SKY_RGB * rng.uniform(1.6, 3.0)) * sky[..., None]
    # background trunks at several depths: darker and bluer with distance, nearer ones wider
    n_trunks = int(rng.integers(3, 9))
    depths = np.sort(rng.uniform(0.0, 1.0, n_trunks))[::-1]
    for depth in depths:
        width = (0.03 + 0.12 * (1.0 - depth)) * w * rng.uniform(0.6, 1.4)
        cx = rng.uniform(-0.1, 1.1) * w
        angle = rng.normal(0.0, 0.04)
        dist = np.abs(xs - cx - (ys - h / 2) * math.tan(angle))
        cover = np.clip((width / 2 - dist) / max(1.0, 0.1 * width), 0.0, 1.0)
        shade = 0.55 + 0.45 * np.clip(1.0 - (dist / max(width / 2, 1.0)) ** 2, 0.0, 1.0)
        shade = shade * (1.0 + 0.25 * smooth_noise(rng, (1, w), cell_px=max(1.5, width / 4), octaves=2))
        shade = shade * (1.0 + 0.15 * smooth_noise(rng, (h, 1), cell_px=max(1.5, h / 12), octaves=2))
        colour = _TRUNK_RGB * (0.5 + 0.9 * rng.random()) * (1.0 - 0.3 * depth) + 0.04 * depth * _SKY_RGB
        lit = level * (1.0 + (0.25 * light.sun * rng.random() if light.cast_shadows else 0.0))
        img = img * (1.0 - cover[..., None]) + (colour * lit)[None, None, :] * (shade * cover)[..., None]
    # foreground undergrowth at the bottom sometimes
    if rng.random() < 0.5:
        grass = np.clip((ys / h - rng.uniform(0.75, 0.95)) * 8.0 + 0.6 * veg, 0.0, 1.0)
        img = img * (1.0 - grass[..., None]) + (_GREEN_RGB * 1.4 * level)[None, None, :] * grass[..., None]
    return cv2.GaussianBlur(img.astype(np.float32), (0, 0), max(0.5, blur_px))


# ---------------------------------------------------------------- families other than the classic forest

_APERTURE_M = 0.025 / 4.0  # 25 mm lens at about f/4
_PIXEL_M = 3.45e-6


def defocus_sigma_px(focus_m: float, object_m: float, px_scale: float = 1.0) -> float:
    """Gaussian sigma (image px) of the thin-lens blur circle of an object at ``object_m`` when the
    lens is focused at ``focus_m`` (25 mm, f/4, 3.45 um pixels; ``px_scale`` image px per sensor px)."""
    f = 0.025
    c = _APERTURE_M * f / max(focus_m - f, 1e-3) * abs(object_m - focus_m) / max(object_m, 1e-3)
    return c / _PIXEL_M * px_scale / 2.4


def render_background_family(family: str, rng: np.random.Generator, shape: tuple[int, int], light: Light,
                             blur_px: float, ctx: dict) -> np.ndarray:
    """(h, w, 3) float32 linear radiance behind the trunk for a background family other than forest."""
    if family == "open_sky":
        return _open_sky(rng, shape, light, blur_px)
    if family == "photo":
        return _photo(rng, shape, light, blur_px, ctx.get("photo_backgrounds"))
    if family == "bark_trunks":
        return _bark_trunks(rng, shape, light, blur_px, ctx)
    raise ValueError(f"no background renderer for family {family!r}")


def _open_sky(rng: np.random.Generator, shape: tuple[int, int], light: Light, blur_px: float) -> np.ndarray:
    """Bright open sky filling most of the view (the trunk is backlit against it): a gradient,
    soft clouds, a few thin far trunks and branch silhouettes, sometimes a dark band of ground."""
    h, w = shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    level = float(rng.uniform(2.5, 6.0))  # many times the bark's radiance: it clips
    grad = 1.0 - 0.25 * ys / h
    clouds = np.clip(0.5 + 0.5 * smooth_noise(rng, shape, cell_px=max(3.0, w / 3), octaves=3), 0.0, 1.0)
    sky = _SKY_RGB[None, None, :] * (grad * (0.85 + 0.3 * clouds))[..., None] * level
    img = sky.astype(np.float32)
    for _ in range(int(rng.integers(0, 5))):  # far thin trunks, dark against the sky
        cx, width = rng.uniform(0, w), rng.uniform(0.01, 0.05) * w
        cover = np.clip((width / 2 - np.abs(xs - cx)) / max(1.0, 0.2 * width), 0.0, 1.0)[..., None]
        img = img * (1.0 - cover) + _TRUNK_RGB * (light.ambient + 0.1) * cover
    if rng.random() < 0.5:  # a branch silhouette across the sky
        angle, c = rng.uniform(-0.6, 0.6), rng.uniform(0.1, 0.6) * h
        dist = np.abs(ys - c - (xs - w / 2) * math.tan(angle))
        cover = np.clip(1.0 - dist / max(0.6, rng.uniform(0.003, 0.012) * h), 0.0, 1.0)[..., None]
        img = img * (1.0 - cover) + _BROWN_RGB * light.ambient * cover
    if rng.random() < 0.4:  # ground and undergrowth at the bottom
        g = np.clip((ys / h - rng.uniform(0.8, 0.95)) * 10.0, 0.0, 1.0)[..., None]
        img = img * (1.0 - g) + _GREEN_RGB * (light.ambient + 0.25 * light.sun) * g
    return cv2.GaussianBlur(img.astype(np.float32), (0, 0), max(0.5, blur_px))


def _checked_photo_names(names: Iterable[str]) -> tuple[str, ...]:
    from .scans import PHOTO_BACKGROUNDS, photo_background_entry

    if isinstance(names, str):
        raise ValueError(f"photo backgrounds: expected a tuple of names, got the string {names!r}")
    names = tuple(names)
    for n in names:
        photo_background_entry(n)  # a ValueError naming an unknown one
    if not names:
        raise ValueError(f"photo backgrounds: needs at least one of {', '.join(PHOTO_BACKGROUNDS)}")
    return names


def choose_photo_background(rng: np.random.Generator, names: Iterable[str]) -> str:
    """The panorama a ``photo`` frame shows: one of ``names`` (catalogue names, ``sim.scans``), drawn
    from ``rng`` (one integer draw, also when there is a single name)."""
    names = _checked_photo_names(names)
    return names[int(rng.integers(len(names)))]


def photo_background_choices(names: Iterable[str] | None = None) -> tuple[str, ...]:
    """The panoramas a ``photo`` frame draws from: ``names`` when given (a frame's
    ``FrameSpec.photo_backgrounds``, from its mix's ``FamilyMix.photos``), else the train-role ones."""
    from .scans import photo_background_names

    return _checked_photo_names(photo_background_names("train") if names is None else names)


def _photo(rng: np.random.Generator, shape: tuple[int, int], light: Light, blur_px: float,
           names: Iterable[str] | None = None) -> np.ndarray:
    """A crop of a real (CC0) outdoor panorama, out of focus: 20-70 degrees of it across the frame,
    about the horizon, sometimes mirrored; its radiance follows the frame's light. The panorama is
    one of ``photo_background_choices(names)``, drawn last so that every other draw is the same
    whichever it is (frames that draw forest_slope look as before there were several)."""
    from .scans import photo_background

    choices = photo_background_choices(names)
    h, w = shape
    crop_frac = float(rng.uniform(0.055, 0.2))  # of the panorama's width
    x_frac = float(rng.uniform(0.0, 1.0))  # pw * this == rng.uniform(0, pw), bit for bit
    up = float(rng.uniform(0.25, 0.85))
    mirror = rng.random() < 0.5
    gain = float(rng.uniform(0.5, 1.4))
    pano = photo_background(choose_photo_background(rng, choices))
    ph, pw = pano.shape[:2]
    crop_w = crop_frac * pw
    crop_h = crop_w * h / w
    x0 = x_frac * pw
    y0 = float(np.clip(ph * 0.5 - crop_h * up, 0.0, ph - crop_h - 1))
    mx = (x0 + (np.arange(w, dtype=np.float32) + 0.5) * crop_w / w) % pw
    if mirror:
        mx = mx[::-1].copy()
    my = y0 + (np.arange(h, dtype=np.float32) + 0.5) * crop_h / h
    map_x = np.broadcast_to(mx[None, :], (h, w)).astype(np.float32)
    map_y = np.broadcast_to(my[:, None], (h, w)).astype(np.float32)
    img = cv2.remap(pano, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)
    level = (light.ambient + 0.35 * light.sun) * gain
    return cv2.GaussianBlur((img * level).astype(np.float32), (0, 0), max(0.5, 0.6 * blur_px))


def _bark_trunks(rng: np.random.Generator, shape: tuple[int, int], light: Light, blur_px: float,
                 ctx: dict) -> np.ndarray:
    """Other trunks of bark colour and texture 0.3-4 m behind the inspected one, each blurred by its
    own defocus (the nearest fairly sharp), over a blurred forest; some stand right beside the
    inspected trunk's outline (the case that merges into a segmentation mask)."""
    from .textures import TILE_PX

    h, w = shape
    cam, d = ctx["camera"], float(ctx["distance_m"])
    px_scale = w / cam.width_px  # grid px per image px
    sensor_scale = cam.width_px / 2048.0  # image px per sensor px
    far = render_background(rng, (max(4, h // 4), max(4, w // 4)), light, blur_px=max(0.5, blur_px / 4))
    img = cv2.resize(far, (w, h), interpolation=cv2.INTER_LINEAR)
    look = ctx["bark"]
    n = int(rng.integers(2, 6))
    behind = np.sort(rng.uniform(0.3, 4.0, n))[::-1]  # far first: nearer trunks cover them
    for k, extra in enumerate(behind):
        dist = d + float(extra)
        diam = float(rng.uniform(0.12, 0.6))
        width = diam * cam.fx_px / dist * px_scale
        if k >= n - 2 and rng.random() < 0.6:  # one of the nearest next to the inspected trunk's outline
            side = rng.choice([-1.0, 1.0])
            gap_px = rng.uniform(-0.2, 0.5) * width / px_scale
            cx = (ctx["trunk_x_px"] + side * (0.5 * ctx["trunk_w_px"] + gap_px)) * px_scale
        else:
            cx = rng.uniform(-0.1, 1.1) * w
        tilt = rng.normal(0.0, 0.05)
        sigma = max(0.3, defocus_sigma_px(d, dist, sensor_scale) * px_scale)
        # only the columns this trunk (and its blur) can reach
        reach = width / 2 + 3.5 * sigma + abs(math.tan(tilt)) * h / 2 + 2
        x0, x1 = max(0, int(cx - reach)), min(w, int(math.ceil(cx + reach)) + 1)
        if x1 - x0 < 2:
            continue
        ys, xs = np.mgrid[0:h, x0:x1].astype(np.float32)
        u = (xs - cx - (ys - h / 2) * math.tan(tilt)) / max(width / 2, 0.5)  # -1..1 across the trunk
        cover = np.clip((1.0 - np.abs(u)) * width / 2 + 0.5, 0.0, 1.0)
        # bark texture at this trunk's scale: arc length around it, height along it
        foot_m = dist / cam.fx_px / px_scale  # metres of bark per grid px (at the trunk's centre)
        texel0 = look.tile_m / TILE_PX
        level = int(np.clip(math.floor(math.log2(max(foot_m / texel0, 1e-9))), 0, len(look.levels) - 1))
        tile = look.levels[level]
        tpx = tile.shape[0]
        arc = np.arcsin(np.clip(u, -1.0, 1.0)) * diam / 2
        sx = np.mod((arc / texel0 / 2**level + rng.uniform(0, tpx)), tpx).astype(np.float32)
        sy = np.mod(ys * foot_m / texel0 / 2**level + rng.uniform(0, tpx), tpx).astype(np.float32)
        tex = cv2.remap(tile, sx, sy, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP).astype(np.float32)
        albedo = tex[..., :3] * (2.0 / 255.0) * look.rgb[None, None, :] * float(rng.uniform(0.6, 1.3))
        relief = 0.55 + 0.45 * tex[..., 3:] / 255.0
        shade = 0.45 + 0.55 * np.sqrt(np.clip(1.0 - u * u, 0.0, 1.0))[..., None]
        sun = light.sun * float(rng.uniform(0.2, 1.0)) * np.clip(0.3 + 0.7 * u[..., None] * rng.choice([-1, 1]), 0, 1)
        colour = albedo * relief * shade * (light.ambient + sun) * cover[..., None]  # premultiplied
        colour = cv2.GaussianBlur(colour.astype(np.float32), (0, 0), sigma, borderType=cv2.BORDER_CONSTANT)
        a = cv2.GaussianBlur(cover.astype(np.float32), (0, 0), sigma, borderType=cv2.BORDER_CONSTANT)[..., None]
        band = img[:, x0:x1]
        img[:, x0:x1] = band * (1.0 - a) + colour
    return img.astype(np.float32)
