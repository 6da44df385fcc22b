"""What to render: a tree (its bark and infestation) and a frame (where the camera is, the light).

Both are small frozen records drawn from a seeded numpy Generator; the renderer is a pure
function of them, so a record and its seed reproduce the same image bytes.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .camera import IDEAL_LOOK, LIGHTINGS, CameraLook
from .families import BACKGROUND_FAMILIES, BARK_FAMILIES, HOLE_LOOKS, FamilyMix, frame_look, tree_look
from .scans import BARK_SCANS, PHOTO_BACKGROUNDS

STATES: tuple[str, ...] = ("healthy", "infested")

# Lighting mix for a random frame (direct sun is frequent on purpose: the thesis' hard case).
LIGHTING_WEIGHTS: dict[str, float] = {
    "overcast": 0.3,
    "direct_sun": 0.25,
    "dappled": 0.2,
    "underexposed": 0.125,
    "overexposed": 0.125,
}


@dataclass(frozen=True)
class TreeSpec:
    """One Norway spruce. ``density_per_m2`` is the entrance-hole density on the bark (0 when healthy)."""

    tree_id: str
    state: str
    diameter_m: float
    density_per_m2: float
    seed: int
    # bark appearance
    plate_size_m: float = 0.025  # typical scale (plate) size
    bark_tone: float = 0.5  # 0 grey-brown .. 1 reddish-brown
    bark_brightness: float = 1.0
    lichen_cover: float = 0.15  # fraction of bark under lichen patches
    moss_cover: float = 0.05  # fraction under moss near the ground
    # distractors per m2 of bark
    knots_per_m2: float = 3.0
    resin_per_m2: float = 10.0
    lichen_dots_per_m2: float = 60.0
    crack_marks_per_m2: float = 40.0
    # infestation structure
    cluster_spread_m: float = 0.06  # std of a hole cluster around its centre
    holes_per_cluster: float = 8.0
    dust_fraction: float = 0.4  # share of holes with reddish-brown boring dust
    hidden_fraction: float = 0.2  # share of holes half hidden under a bark plate
    # appearance family (sim.families): the bark's look, the photo texture of a "scan" tree and
    # its scale (x its physical width), the hole looks ("classic" or the "varied" mix) and sizes
    bark_family: str = "plates"
    scan_texture: str | None = None
    texture_scale: float = 1.0
    hole_looks: str = "classic"
    hole_diameter_m: tuple[float, float] = (0.002, 0.003)

    def __post_init__(self) -> None:
        if self.bark_family not in BARK_FAMILIES:
            raise ValueError(f"bark_family must be one of {BARK_FAMILIES}, got {self.bark_family!r}")
        if (self.bark_family == "scan") != (self.scan_texture is not None):
            raise ValueError(f"scan_texture is needed by (and only by) bark_family 'scan', got "
                             f"bark_family={self.bark_family!r}, scan_texture={self.scan_texture!r}")
        if self.scan_texture is not None and self.scan_texture not in BARK_SCANS:
            raise ValueError(f"scan_texture must be one of {tuple(BARK_SCANS)}, got {self.scan_texture!r}")
        if not 0.2 <= self.texture_scale <= 5.0:
            raise ValueError(f"texture_scale out of range 0.2..5: {self.texture_scale}")
        if self.hole_looks not in HOLE_LOOKS:
            raise ValueError(f"hole_looks must be one of {HOLE_LOOKS}, got {self.hole_looks!r}")
        lo, hi = self.hole_diameter_m
        if not 0.0005 <= lo <= hi <= 0.01:
            raise ValueError(f"hole_diameter_m must be (lo, hi) with 0.5 mm <= lo <= hi <= 10 mm, "
                             f"got {self.hole_diameter_m}")
        if self.state not in STATES:
            raise ValueError(f"tree state must be one of {STATES}, got {self.state!r}")
        if not 0.05 <= self.diameter_m <= 2.0:
            raise ValueError(f"diameter_m out of range 0.05..2.0: {self.diameter_m}")
        if self.density_per_m2 < 0 or (self.state == "healthy" and self.density_per_m2 != 0):
            raise ValueError(f"density_per_m2 must be >= 0 and 0 for a healthy tree, got {self.density_per_m2}")


@dataclass(frozen=True)
class FrameSpec:
    """One exposure of a tree. Angles in radians, lengths in metres.

    ``distance_m`` is camera to the nearest bark surface (what the LiDAR reports);
    ``offset_m`` moves the trunk axis sideways from the optical axis; ``tilt_rad`` leans it in
    the image plane, ``lean_rad`` towards (+) or away from the camera; ``height_m`` is the height
    of the optical axis above ground; ``azimuth_rad`` which side of the trunk faces the camera.
    """

    distance_m: float
    lighting: str
    seed: int
    tilt_rad: float = 0.0
    lean_rad: float = 0.0
    offset_m: float = 0.0
    height_m: float = 2.0
    azimuth_rad: float = 0.0
    exposure_gain: float = 1.0
    sun_azimuth_rad: float = 0.8  # sun direction relative to the viewing direction, about the trunk axis
    sun_elevation_rad: float = 0.6
    focus_blur_px: float = 0.6  # defocus at full resolution (Gaussian sigma)
    roll_rad: float = 0.0  # camera pose, for the sidecar
    pitch_rad: float = 0.0
    yaw_rad: float = 0.0
    background: str = "forest"  # background family (sim.families.BACKGROUND_FAMILIES)
    camera_look: CameraLook = IDEAL_LOOK  # white balance, gamma, noise, blur, distortion, JPEG
    # the panoramas a "photo" background may show (sim.scans.PHOTO_BACKGROUNDS); () = the train ones
    photo_backgrounds: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.background not in BACKGROUND_FAMILIES:
            raise ValueError(f"background must be one of {BACKGROUND_FAMILIES}, got {self.background!r}")
        if isinstance(self.photo_backgrounds, str) or any(n not in PHOTO_BACKGROUNDS for n in self.photo_backgrounds):
            raise ValueError(f"photo_backgrounds must be a tuple of {tuple(PHOTO_BACKGROUNDS)}, "
                             f"got {self.photo_backgrounds!r}")
        if not isinstance(self.camera_look, CameraLook):
            raise ValueError(f"camera_look must be a CameraLook, got {type(self.camera_look).__name__}")
        if self.lighting not in LIGHTINGS:
            raise ValueError(f"lighting must be one of {LIGHTINGS}, got {self.lighting!r}")
        if not 0.3 <= self.distance_m <= 20.0:
            raise ValueError(f"distance_m out of range 0.3..20: {self.distance_m}")
        if not self.exposure_gain > 0:
            raise ValueError(f"exposure_gain must be > 0, got {self.exposure_gain}")


def _seed(rng: np.random.Generator) -> int:
    return int(rng.integers(0, 2**31 - 1))


def sample_tree(rng: np.random.Generator, tree_id: str, state: str | None = None,
                families: FamilyMix | None = None) -> TreeSpec:
    """A random spruce: diameter 0.2-0.6 m; infested trees get a log-uniform density of 15-400 holes/m2.

    ``families`` (a ``sim.families.FamilyMix``) other than None or classic changes the tree's
    look (bark family, scan texture, hole looks, tone range) with draws from a generator derived
    from the tree's seed: ``rng`` is drawn from exactly as without a mix."""
    if state is None:
        state = "infested" if rng.random() < 0.4 else "healthy"
    if state not in STATES:
        raise ValueError(f"tree state must be one of {STATES}, got {state!r}")
    diameter = float(rng.uniform(0.2, 0.6))
    density = float(math.exp(rng.uniform(math.log(15.0), math.log(400.0)))) if state == "infested" else 0.0
    tree = TreeSpec(
        tree_id=tree_id,
        state=state,
        diameter_m=round(diameter, 4),
        density_per_m2=round(density, 2),
        seed=_seed(rng),
        plate_size_m=float(rng.uniform(0.015, 0.022) + 0.03 * (diameter - 0.2)),
        bark_tone=float(rng.uniform(0.0, 1.0)),
        bark_brightness=float(rng.uniform(0.75, 1.2)),
        lichen_cover=float(rng.uniform(0.0, 0.25)),
        moss_cover=float(rng.uniform(0.0, 0.3)),
        knots_per_m2=float(rng.uniform(0.5, 6.0)),
        resin_per_m2=float(rng.uniform(2.0, 25.0)),
        lichen_dots_per_m2=float(rng.uniform(10.0, 150.0)),
        crack_marks_per_m2=float(rng.uniform(10.0, 80.0)),
        cluster_spread_m=float(rng.uniform(0.03, 0.12)),
        holes_per_cluster=float(rng.uniform(3.0, 20.0)),
        dust_fraction=float(rng.uniform(0.1, 0.7)),
        hidden_fraction=float(rng.uniform(0.05, 0.35)),
    )
    if families is None or families.is_classic:
        return tree
    return dataclasses.replace(tree, **tree_look(tree.seed, families, tree.diameter_m))  # type: ignore[arg-type]


def draw_lighting(rng: np.random.Generator) -> str:
    names = list(LIGHTING_WEIGHTS)
    p = np.array([LIGHTING_WEIGHTS[n] for n in names])
    return names[int(rng.choice(len(names), p=p / p.sum()))]


def sample_frame(rng: np.random.Generator, tree: TreeSpec, lighting: str | None = None,
                 families: FamilyMix | None = None) -> FrameSpec:
    """A random frame of ``tree``: 1-4 m away, slightly tilted, off centre, light drawn per frame.

    ``families`` other than None or classic draws the background family, the camera look (when
    the mix jitters it) and, when ``lighting`` is None and the classic draw is not in the mix, the
    lighting from a generator derived from the frame's seed (``rng`` is drawn from as without)."""
    lighting_given = lighting is not None
    if lighting is None:
        lighting = draw_lighting(rng)
    if lighting not in LIGHTINGS:
        raise ValueError(f"lighting must be one of {LIGHTINGS}, got {lighting!r}")
    distance = float(rng.uniform(1.0, 4.0))
    # keep the trunk inside the horizontal field of view: |offset| up to ~1/4 of the half width
    half_width_m = distance * 1024.0 / 7246.4
    offset = float(rng.uniform(-0.35, 0.35) * max(0.0, half_width_m - tree.diameter_m / 2))
    gain = {
        "overcast": rng.uniform(0.85, 1.15),
        "direct_sun": rng.uniform(0.9, 1.2),
        "dappled": rng.uniform(0.9, 1.15),
        "underexposed": rng.uniform(0.1, 0.25),
        "overexposed": rng.uniform(2.4, 4.5),
    }[lighting]
    frame = FrameSpec(
        distance_m=round(distance, 4),
        lighting=lighting,
        seed=_seed(rng),
        tilt_rad=float(rng.normal(0.0, 0.03)),
        lean_rad=float(rng.normal(0.0, 0.04)),
        offset_m=offset,
        height_m=float(rng.uniform(0.6, 3.5)),
        azimuth_rad=float(rng.uniform(-math.pi, math.pi)),
        exposure_gain=float(gain),
        sun_azimuth_rad=float(rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 1.25)),
        sun_elevation_rad=float(rng.uniform(0.25, 0.9)),
        focus_blur_px=float(rng.uniform(0.4, 1.1)),
        roll_rad=float(rng.normal(0.0, 0.02)),
        pitch_rad=float(rng.normal(0.0, 0.03)),
        yaw_rad=float(rng.uniform(-math.pi, math.pi)),
    )
    if families is None or families.is_classic:
        return frame
    look = frame_look(frame.seed, families, lighting_given, lighting)
    gain = frame.exposure_gain
    if "lighting" in look:  # the exposure follows the light (the same generator, derived)
        gain = _exposure_gain(np.random.default_rng([frame.seed, 0xE6]), str(look["lighting"]))
    look["exposure_gain"] = gain * float(look.pop("exposure_scale", 1.0))  # type: ignore[arg-type]
    return dataclasses.replace(frame, **look)  # type: ignore[arg-type]


def _exposure_gain(rng: np.random.Generator, lighting: str) -> float:
    lo, hi = {"overcast": (0.85, 1.15), "direct_sun": (0.9, 1.2), "dappled": (0.9, 1.15),
              "underexposed": (0.1, 0.25), "overexposed": (2.4, 4.5)}[lighting]
    return float(rng.uniform(lo, hi))
