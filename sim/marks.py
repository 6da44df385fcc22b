"""Small things on the bark: beetle entrance holes and the distractors that look like them.

Marks belong to the tree: placed once on its whole surface (azimuth, height above ground) from
its seed, so frames that look at the same bark see the same holes. Per frame they are projected
with the pinhole model (so size in pixels follows distance and fx, and holes near the trunk's
sides are foreshortened into ellipses), then stamped into the full-resolution albedo, height
and hue maps before shading. Holes: 2-3 mm across, clustered (Thomas process).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .camera import SimCamera
from .geometry import Trunk, project
from .specs import TreeSpec

MIN_COS_VIEW = 0.25  # holes seen more obliquely than ~75 deg are slivers: not drawn, not reported
HOLE_DIAMETER_M = (0.002, 0.003)
DISTRACTOR_KINDS = ("knot", "resin", "lichen_dot", "crack", "bark_patch")  # bark_patch: varied looks only


@dataclass(frozen=True)
class Marks:
    """Parallel arrays, one row per mark, in image coordinates (full-res pixels of ``camera``)."""

    kind: np.ndarray  # str: "hole" or a distractor kind
    x: np.ndarray
    y: np.ndarray
    size_m: np.ndarray  # radius along the axis direction (m)
    aspect: np.ndarray  # circumferential / axial size on the bark
    r_px: np.ndarray  # radius in pixels along the axis direction (r_m * fx / depth)
    squash: np.ndarray  # foreshortening of the circumferential axis (cos of view angle)
    phi: np.ndarray  # image angle of the circumferential direction (rad)
    seed: np.ndarray  # per-mark seed for its own details
    cos_view: np.ndarray

    def __len__(self) -> int:
        return len(self.x)

    def select(self, keep: np.ndarray) -> "Marks":
        return Marks(**{k: getattr(self, k)[keep] for k in self.__dataclass_fields__})


BAND_M = 1.0  # marks are generated per 1 m band of trunk height, on the whole circumference


@lru_cache(maxsize=96)
def _band_marks(tree: TreeSpec, band: int) -> tuple[np.ndarray, ...]:
    """Every mark of ``tree`` whose cluster (or itself) lies between heights band and band+1 m:
    (kind, azimuth_rad, up_m, size_m, aspect, seed), fixed by the tree's seed. Frames of the same
    tree that look at the same bark see the same holes."""
    rng = np.random.default_rng([tree.seed, 21, band + 10_000])
    radius = tree.diameter_m / 2
    circ = 2 * math.pi * radius
    u0, u1 = band * BAND_M, (band + 1) * BAND_M
    area = circ * BAND_M
    kinds, ss, us, sizes, aspects = [], [], [], [], []

    def add(kind, s, u, size, aspect):
        kinds.append(np.full(len(s), kind, dtype=object))
        ss.append(np.mod(s, circ))
        us.append(u)
        sizes.append(np.broadcast_to(size, len(s)).astype(float))
        aspects.append(np.broadcast_to(aspect, len(s)).astype(float))

    if tree.density_per_m2 > 0:  # Thomas cluster process (80 %) plus scattered holes (20 %)
        spread, per = tree.cluster_spread_m, tree.holes_per_cluster
        n_clusters = rng.poisson(0.8 * tree.density_per_m2 / per * area)
        cs, cu = rng.uniform(0, circ, n_clusters), rng.uniform(u0, u1, n_clusters)
        kids = rng.poisson(per, n_clusters)
        s = np.repeat(cs, kids) + rng.normal(0.0, spread, kids.sum())
        u = np.repeat(cu, kids) + rng.normal(0.0, spread * 1.3, kids.sum())  # galleries run along the trunk
        n_scatter = rng.poisson(0.2 * tree.density_per_m2 * area)
        s = np.concatenate([s, rng.uniform(0, circ, n_scatter)])
        u = np.concatenate([u, rng.uniform(u0, u1, n_scatter)])
        add("hole", s, u, 0.5 * rng.uniform(*tree.hole_diameter_m, len(s)), rng.uniform(0.85, 1.15, len(s)))
    for kind, per_m2, size, aspect in (
        ("knot", tree.knots_per_m2, (0.003, 0.014), (1.0, 1.8)),
        ("resin", tree.resin_per_m2, (0.0008, 0.0028), (0.7, 1.3)),
        ("lichen_dot", tree.lichen_dots_per_m2, (0.0006, 0.002), (0.6, 1.6)),
        ("crack", tree.crack_marks_per_m2, (0.003, 0.013), (0.06, 0.2)),
    ):
        n = rng.poisson(per_m2 * area)
        add(kind, rng.uniform(0, circ, n), rng.uniform(u0, u1, n), rng.uniform(*size, n), rng.uniform(*aspect, n))
    if tree.hole_looks == "varied":  # dark and bright bark spots of hole size and larger, with no hole
        prng = np.random.default_rng([tree.seed, 22, band + 10_000])
        n = prng.poisson(prng.uniform(10.0, 80.0) * area)
        add("bark_patch", prng.uniform(0, circ, n), prng.uniform(u0, u1, n), prng.uniform(0.003, 0.012, n),
            prng.uniform(0.6, 1.6, n))
    out = (np.concatenate(kinds), np.concatenate(ss) / radius, np.concatenate(us), np.concatenate(sizes),
           np.concatenate(aspects), rng.integers(0, 2**31 - 1, sum(len(k) for k in kinds)))
    for a in out:
        a.setflags(write=False)
    return out


def place_marks(tree: TreeSpec, trunk: Trunk, camera: SimCamera, height_m: float, azimuth_rad: float,
                h_range: tuple[float, float]) -> Marks:
    """The tree's marks on the camera-facing half of the trunk between axial positions ``h_range``
    (h down the trunk from the optical axis, which meets it ``height_m`` above ground)."""
    up_lo, up_hi = height_m - h_range[1], height_m - h_range[0]
    bands = range(math.floor(up_lo / BAND_M) - 1, math.floor(up_hi / BAND_M) + 2)
    parts = [_band_marks(tree, b) for b in bands]
    kind, az, up, size, aspect, seed = (np.concatenate([p[k] for p in parts]) for k in range(6))
    theta = np.mod(az - azimuth_rad + math.pi, 2 * math.pi) - math.pi
    keep = (up >= up_lo) & (up <= up_hi) & (np.abs(theta) <= 0.5 * math.pi)
    kind, theta, size, aspect, seed = kind[keep], theta[keep], size[keep], aspect[keep], seed[keep]
    h = height_m - up[keep]
    pts = trunk.surface_point(theta, h)
    x, y, z = project(camera, pts)
    n = trunk.normal(theta)
    view = -pts / np.linalg.norm(pts, axis=-1, keepdims=True)
    cos_view = np.einsum("ij,ij->i", n, view) if len(theta) else np.zeros(0)
    # image direction of the circumferential tangent
    eps = 1e-3
    x2, y2, _ = project(camera, pts + eps * trunk.tangent(theta))
    phi = np.arctan2(y2 - y, x2 - x)
    r_px = size * camera.fx_px / np.maximum(z, 1e-6)
    marks = Marks(
        kind=kind, x=x, y=y, size_m=size, aspect=aspect, r_px=r_px, squash=np.clip(cos_view, 0.0, 1.0), phi=phi,
        seed=seed, cos_view=cos_view,
    )
    margin = 4.0 * np.maximum(r_px, 1.0) * np.maximum(aspect, 1.0)
    inside = (x > -margin) & (y > -margin) & (x < camera.width_px + margin) & (y < camera.height_px + margin)
    visible = cos_view > np.where(kind == "hole", MIN_COS_VIEW, 0.08)
    return marks.select(inside & visible)


# ---------------------------------------------------------------- stamping into full-res maps


def _patch(cx: float, cy: float, reach: float, shape: tuple[int, int]):
    r = int(math.ceil(reach)) + 1
    x0, x1 = max(0, int(cx) - r), min(shape[1], int(cx) + r + 2)
    y0, y1 = max(0, int(cy) - r), min(shape[0], int(cy) + r + 2)
    if x0 >= x1 or y0 >= y1:
        return None
    ys, xs = np.mgrid[y0:y1, x0:x1].astype(np.float32)
    return (slice(y0, y1), slice(x0, x1)), xs - cx, ys - cy


def _ellipse_rho(dx, dy, phi, semi_t, semi_a):
    c, s = math.cos(phi), math.sin(phi)
    u = dx * c + dy * s  # along the circumferential direction
    v = -dx * s + dy * c  # along the axis
    return np.sqrt((u / semi_t) ** 2 + (v / semi_a) ** 2), u, v


def _alpha(rho, semi_min):
    """Coverage of an ellipse with a ~1 px soft edge (sub-pixel marks stay faint but present)."""
    return np.clip((1.0 - rho) * max(semi_min, 0.5) + 0.5, 0.0, 1.0)


# absolute linear colours of the marks (the renderer's albedo = tile value x bark colour)
_DUST_RGB = np.array([0.50, 0.28, 0.15], np.float32)  # reddish-brown boring dust
_RESIN_RGB = np.array([0.62, 0.52, 0.30], np.float32)  # fresh / crystallised resin
_AMBER_RGB = np.array([0.30, 0.16, 0.05], np.float32)  # old dark resin
_KNOT_RGB = np.array([0.16, 0.10, 0.07], np.float32)
# patch half-size / semi-axis
_REACH = {"hole": 5.5, "knot": 1.7, "resin": 2.4, "lichen_dot": 3.5, "crack": 1.1, "bark_patch": 1.3}
_LICHEN_DOT_RGB = np.array([0.07, 0.07, 0.065], np.float32)  # black crustose lichen fruit bodies


@dataclass(frozen=True)
class _Patch:
    """One mark's patch of the maps, to draw into: pixel offsets from its centre, its
    (foreshortened) ellipse and soft coverage, views of the patch's colour (tile units, 0..1)
    and height, and the mark's own generator for its details."""

    dx: np.ndarray
    dy: np.ndarray
    phi: float  # image angle of the circumferential direction (rad)
    r: float  # radius along the axis direction (px)
    semi_t: float  # circumferential semi-axis (px)
    semi_a: float  # axial semi-axis (px)
    rho: np.ndarray  # elliptic radius (1 on the outline)
    a: np.ndarray  # coverage
    col: np.ndarray  # view: HxWx3 colour factors
    hgt: np.ndarray  # view: HxW height
    to_tex: np.ndarray  # absolute colour -> tile units
    rng: np.random.Generator


def _stamp_hole(p: _Patch, tree: TreeSpec) -> bool:
    """An entrance hole: dark, slightly lobed, sometimes with boring dust below, a chewed rim, or
    partly under a bark scale. Returns whether it is half hidden."""
    rng, dx, dy, phi, r, col, hgt = p.rng, p.dx, p.dy, p.phi, p.r, p.col, p.hgt
    semi_t, semi_a = p.semi_t, p.semi_a
    hidden = bool(rng.random() < tree.hidden_fraction)
    if rng.random() < tree.dust_fraction:  # reddish-brown boring dust, mostly below the hole
        rho_d, _, _ = _ellipse_rho(dx, dy - 1.3 * r, phi, semi_t * rng.uniform(1.8, 3.0),
                                   semi_a * rng.uniform(2.0, 3.8))
        grain = rng.uniform(0.5, 1.0, rho_d.shape).astype(np.float32)
        ad = (np.clip(1.0 - rho_d, 0.0, 1.0) ** 0.6 * grain * rng.uniform(0.6, 1.0))[..., None]
        col += ad * (_DUST_RGB * p.to_tex * rng.uniform(0.8, 1.2) - col)
    # not a perfect circle: a few lobes of +-8 %, and a rim of chewed lighter bark on some
    ang_px = np.arctan2(dy, dx)
    lobes = int(rng.integers(2, 6))
    rho = p.rho * (1.0 + rng.uniform(0.03, 0.09) * np.sin(lobes * ang_px + rng.uniform(0, 2 * math.pi)))
    a = _alpha(rho, min(semi_t, semi_a))
    if rng.random() < 0.5:
        ring = np.clip(1.0 - np.abs(rho - 1.2) / 0.25, 0.0, 1.0)
        col *= 1.0 + rng.uniform(0.1, 0.3) * ring[..., None]
    dark = rng.uniform(0.03, 0.08)
    inner = (dark * (0.5 + 0.5 * np.clip(rho, 0.0, 1.0)))[..., None]
    if hidden:  # a bark scale lies over part of the hole: cut 0.15-0.6 r from the centre
        ang = phi + math.pi / 2 + rng.normal(0.0, 0.5)  # scales overlap from above (axis direction)
        off = rng.uniform(0.3, 0.7) * r  # at most ~1/3 of the hole is covered; its centre shows
        w = -(dx * math.cos(ang) + dy * math.sin(ang))  # > 0 towards the scale above
        plate = np.clip(w - off + 0.5, 0.0, 1.0)
        a = a * (1.0 - plate)
        rim = np.clip(1.0 - (w - off) / 1.2, 0.0, 1.0) * (w >= off) * (rho < 1.6)  # the scale's edge
        col *= 1.0 + 0.3 * rim[..., None]
        hgt += (1.0 - hgt) * rim * 0.8
    col *= 1.0 - a[..., None] * (1.0 - inner)
    hgt *= 1.0 - a
    return hidden


HOLE_STYLES = ("disc", "rim", "dust", "crack", "hidden")
_HOLE_STYLE_P = np.array([0.25, 0.2, 0.2, 0.15, 0.2])


def _stamp_hole_varied(p: _Patch, tree: TreeSpec) -> bool:
    """An entrance hole from the full mix of looks (trees of a non-classic family mix): a plain
    dark disc, a pit with a lighter chewed rim, one under boring dust, one in a crack, or one half
    hidden under a bark scale; how dark it is varies (shallow or dust-filled ones less). The tree's
    ``hidden_fraction`` and ``dust_fraction`` tilt the mix. Returns whether it is half hidden."""
    rng, dx, dy, phi, r, col, hgt = p.rng, p.dx, p.dy, p.phi, p.r, p.col, p.hgt
    semi_t, semi_a = p.semi_t, p.semi_a
    w = _HOLE_STYLE_P * np.array([1.0, 1.0, 0.5 + tree.dust_fraction / 0.4, 1.0, 0.5 + tree.hidden_fraction / 0.2])
    style = HOLE_STYLES[int(rng.choice(len(HOLE_STYLES), p=w / w.sum()))]
    lobed = style != "disc" and rng.random() < 0.7
    rho = p.rho
    if lobed:
        ang_px = np.arctan2(dy, dx)
        lobes = int(rng.integers(2, 6))
        rho = rho * (1.0 + rng.uniform(0.03, 0.1) * np.sin(lobes * ang_px + rng.uniform(0, 2 * math.pi)))
    a = _alpha(rho, min(semi_t, semi_a))
    dark = float(np.exp(rng.uniform(math.log(0.02), math.log(0.22))))
    inner = (dark * (0.6 + 0.4 * np.clip(rho, 0.0, 1.0) ** 2))[..., None]  # a pit: darkest in the middle
    if style == "rim":  # chewed lighter bark around the pit
        ring = np.clip(1.0 - np.abs(rho - rng.uniform(1.1, 1.35)) / rng.uniform(0.15, 0.35), 0.0, 1.0)
        col *= 1.0 + rng.uniform(0.3, 0.8) * ring[..., None]
        hgt += (1.0 - hgt) * 0.5 * ring
    elif style == "dust":  # boring dust around and below; some of it in the hole, which shows less dark
        rho_d, _, _ = _ellipse_rho(dx, dy - rng.uniform(0.3, 1.6) * r, phi, semi_t * rng.uniform(1.5, 3.2),
                                   semi_a * rng.uniform(1.6, 4.0))
        grain = rng.uniform(0.4, 1.0, rho_d.shape).astype(np.float32)
        ad = (np.clip(1.0 - rho_d, 0.0, 1.0) ** 0.6 * grain * rng.uniform(0.5, 1.0))[..., None]
        dust = np.array([0.50, 0.28, 0.15], np.float32) * rng.uniform(0.5, 1.4) * np.array(
            [1.0, rng.uniform(0.85, 1.2), rng.uniform(0.8, 1.3)], np.float32)
        col += ad * (dust * p.to_tex - col)
        inner = inner * rng.uniform(1.0, 2.5)
    elif style == "crack":  # the hole sits in a crack between plates: dark all along the axis
        c_ang = phi + math.pi / 2 + rng.normal(0.0, 0.25)
        across = np.abs(-dx * math.sin(c_ang) + dy * math.cos(c_ang))
        cw = rng.uniform(0.35, 1.0) * r
        crack = np.clip(1.0 - across / max(cw, 0.5), 0.0, 1.0)
        col *= 1.0 - rng.uniform(0.4, 0.8) * crack[..., None]
        hgt *= 1.0 - 0.8 * crack
    u = rng.random()
    if u < 0.4:  # on a dark (0.25-0.6) or a bright (1.3-1.7) bit of bark, a few hole radii across
        _tint(col, p.rho, rng.uniform(2.0, 4.5), rng.uniform(0.25, 0.6) if u < 0.25 else rng.uniform(1.3, 1.7))
    hidden = style == "hidden"
    if hidden:  # a bark scale lies over part of the hole; its centre still shows
        ang = phi + math.pi / 2 + rng.normal(0.0, 0.5)
        off = rng.uniform(0.3, 0.7) * r
        wgt = -(dx * math.cos(ang) + dy * math.sin(ang))
        plate = np.clip(wgt - off + 0.5, 0.0, 1.0)
        a = a * (1.0 - plate)
        rim = np.clip(1.0 - (wgt - off) / 1.2, 0.0, 1.0) * (wgt >= off) * (rho < 1.6)
        col *= 1.0 + 0.3 * rim[..., None]
        hgt += (1.0 - hgt) * rim * 0.8
    col *= 1.0 - a[..., None] * (1.0 - np.minimum(inner, 1.0))
    hgt *= 1.0 - a
    return hidden


def _tint(col: np.ndarray, rho: np.ndarray, radius: float, factor: float) -> None:
    """Scale the colour by ``factor`` inside ``radius`` (in units of the mark's ellipse), soft edged."""
    w = np.clip((radius - rho) / (0.35 * radius), 0.0, 1.0)[..., None]
    col *= 1.0 + (factor - 1.0) * w


def _stamp_bark_patch(p: _Patch) -> None:
    """A dark or bright bit of bark (a shaded dip, a fresh or weathered spot) with no hole: it
    keeps a detector from taking a hole's surroundings for the hole."""
    dark = p.rng.random() < 0.6
    _tint(p.col, p.rho, 1.0, p.rng.uniform(0.25, 0.6) if dark else p.rng.uniform(1.3, 1.7))


def _stamp_knot(p: _Patch) -> None:
    """A branch stub: dark, oval, with a raised lighter collar."""
    rho, a, col, hgt = p.rho, p.a, p.col, p.hgt
    ring = np.clip(1.0 - np.abs(rho - 1.25) / 0.35, 0.0, 1.0)
    knot = _KNOT_RGB * p.to_tex * p.rng.uniform(0.7, 1.5) * (0.6 + 0.4 * rho)[..., None]
    col += a[..., None] * (knot - col)
    col *= 1.0 + 0.2 * ring[..., None]
    hgt[:] = hgt * (1 - a) + a * (0.45 + 0.2 * rho) + 0.3 * ring * (1 - a)


def _stamp_resin(p: _Patch) -> None:
    """A resin drop: fresh or crystallised (bright, glossy, running down) or old dark amber."""
    rng, dx, dy, r, a, col, hgt = p.rng, p.dx, p.dy, p.r, p.a, p.col, p.hgt
    semi_t, semi_a = p.semi_t, p.semi_a
    if rng.random() < 0.6:  # fresh or crystallised resin: bright, glossy, a drop running down
        rho_r, _, _ = _ellipse_rho(dx, dy - 0.4 * r, p.phi, semi_t, semi_a * rng.uniform(1.0, 1.8))
        a = np.maximum(a, _alpha(rho_r, min(semi_t, semi_a)))
        glint = np.clip(1.0 - np.hypot(dx + 0.3 * semi_t, dy + 0.3 * semi_a) / max(0.35 * r, 0.6), 0.0, 1.0)
        tint = _RESIN_RGB * p.to_tex * rng.uniform(0.6, 1.2) * (0.75 + 0.25 * rho_r.clip(0, 1))[..., None]
        col += a[..., None] * (tint - col)
        col += glint[..., None] * 1.5
        hgt += (1.0 - hgt) * a
    else:  # old dark amber drop: round and fairly dark, a classic false positive
        col += a[..., None] * (_AMBER_RGB * p.to_tex * rng.uniform(0.8, 1.6) - col)
        hgt += (0.9 - hgt) * a


def _stamp_lichen_dot(p: _Patch) -> None:
    """A cluster of tiny black lichen fruit bodies."""
    rng, semi_t, semi_a = p.rng, p.semi_t, p.semi_a
    total = p.a * rng.uniform(0.5, 0.9)
    for _ in range(int(rng.integers(1, 4))):
        ox, oy = rng.normal(0.0, 1.0, 2) * semi_a
        rho2, _, _ = _ellipse_rho(p.dx - ox, p.dy - oy, p.phi, semi_t * 0.6, semi_a * 0.6)
        total = np.maximum(total, _alpha(rho2, 0.6 * min(semi_t, semi_a)) * rng.uniform(0.4, 0.8))
    col = p.col
    col += total[..., None] * (_LICHEN_DOT_RGB * p.to_tex * rng.uniform(0.8, 2.0) - col)


def _stamp_crack(p: _Patch) -> None:
    """A deep short crack in shadow: long, thin, dark."""
    col, hgt = p.col, p.hgt
    ac = _alpha(p.rho, 0.6)
    col *= 1.0 - ac[..., None] * p.rng.uniform(0.6, 0.85)
    hgt *= 1.0 - ac


_STAMP_DISTRACTOR = {"knot": _stamp_knot, "resin": _stamp_resin, "lichen_dot": _stamp_lichen_dot,
                     "crack": _stamp_crack, "bark_patch": _stamp_bark_patch}


def stamp_marks(marks: Marks, tex: np.ndarray, bark_albedo: np.ndarray, tree: TreeSpec) -> dict[int, bool]:
    """Draw every mark in place into ``tex`` (HxWx4 uint8: albedo factors R, G, B and height);
    ``bark_albedo`` is the absolute linear colour of one tile unit (bark colour x tile albedo
    scale). Returns, per hole index, whether it is half hidden under a plate."""
    shape = tex.shape[:2]
    to_tex = 1.0 / bark_albedo  # absolute colour -> tile units
    hidden: dict[int, bool] = {}
    order = np.argsort(marks.kind == "hole", kind="stable")  # distractors first, holes on top
    for i in order:
        kind = marks.kind[i]
        rng = np.random.default_rng(int(marks.seed[i]))
        r = float(marks.r_px[i])
        semi_a = r
        semi_t = max(r * float(marks.aspect[i]) * float(marks.squash[i]), 0.35)
        reach = _REACH[kind] * max(semi_a, semi_t) + 2
        got = _patch(float(marks.x[i]), float(marks.y[i]), reach, shape)
        if got is None:
            continue
        sl, dx, dy = got
        phi = float(marks.phi[i])
        rho, _, _ = _ellipse_rho(dx, dy, phi, semi_t, semi_a)
        px = tex[sl].astype(np.float32) * (1.0 / 255.0)
        patch = _Patch(dx=dx, dy=dy, phi=phi, r=r, semi_t=semi_t, semi_a=semi_a, rho=rho,
                       a=_alpha(rho, min(semi_t, semi_a)), col=px[..., :3], hgt=px[..., 3], to_tex=to_tex, rng=rng)
        if kind == "hole":
            hidden[int(i)] = (_stamp_hole if tree.hole_looks == "classic" else _stamp_hole_varied)(patch, tree)
        else:
            _STAMP_DISTRACTOR[kind](patch)
        tex[sl] = np.clip(px * 255.0 + 0.5, 0.0, 255.0).astype(np.uint8)
    return hidden
