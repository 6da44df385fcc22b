"""Campaign layout: what the drone would bring home from one flight along a forest path.

    OUT/campaign.json                 format, version, seed, pixel_format, camera, trees
    OUT/tree_00/frame_000.png ...     BayerRG8 (1-channel mosaic) or RGB8 frames
    OUT/tree_00/frames.csv            file,timestamp_s,distance_m,north_m,east_m,down_m,roll_rad,pitch_rad,
                                      yaw_rad,lat_deg,lon_deg,exposure_s,vn_mps,ve_mps,vd_mps,yaw_rate_rps
    OUT/truth/trees.json              per tree: state, density, diameter, lighting per frame, bark family,
                                      scan texture, hole looks, background per frame; the family mix
    OUT/truth/tree_00/frame_000.json  holes [[x, y, r]], distance_m, lighting, trunk_width_px, trunk_height_px,
                                      families (bark, background, lighting), camera_look
    OUT/truth/tree_00/frame_000_mask.png

``families`` (a ``sim.families.FamilyMix``; None or classic: today's campaign, the same images)
draws the trees' and frames' looks from a family mix.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from .camera import LIGHTINGS, SimCamera
from .families import FamilyMix, frame_families
from .render import SimFrame, render_frame
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree

log = logging.getLogger(__name__)

PIXEL_FORMATS = ("BayerRG8", "RGB8")
SIDECAR_FIELDS = ("file", "timestamp_s", "distance_m", "north_m", "east_m", "down_m",
                  "roll_rad", "pitch_rad", "yaw_rad", "lat_deg", "lon_deg",
                  "exposure_s", "vn_mps", "ve_mps", "vd_mps", "yaw_rate_rps")
EXPOSURE_S = 0.002  # the camera's exposure time in every campaign frame (CameraConfig.exposure_us default)
ORIGIN_LAT_DEG, ORIGIN_LON_DEG = 49.05, 13.78  # Sumava, near Vimperk
PNG_FAST = [cv2.IMWRITE_PNG_COMPRESSION, 1]
# per-tree lighting mix (the frames of a tree mostly share its light; auto exposure sometimes misses)
TREE_LIGHTING_WEIGHTS = {"overcast": 0.3, "direct_sun": 0.3, "dappled": 0.2, "underexposed": 0.1, "overexposed": 0.1}


def _json(path: Path, obj) -> None:
    path.write_text(json.dumps(obj, indent=1) + "\n")


def write_png(path: Path, image: np.ndarray, rgb: bool) -> None:
    ok = cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR) if rgb else image, PNG_FAST)
    if not ok:
        raise OSError(f"could not write image {path}")


def frame_truth(f: SimFrame) -> dict:
    return {
        "tree_id": f.tree.tree_id,
        "state": f.tree.state,
        "holes": [[round(float(x), 2), round(float(y), 2), round(float(r), 3)] for x, y, r in f.holes],
        "distance_m": f.distance_m,
        "lighting": f.lighting,
        "trunk_width_px": round(f.trunk_width_px, 2),
        "trunk_height_px": round(f.trunk_height_px, 2),
        "camera": f.camera.as_dict(),
        "distractors": [[round(float(x), 2), round(float(y), 2), round(float(r), 3), int(k)]
                        for x, y, r, k in f.distractors],
        "families": frame_families(f.tree, f.frame),
        "scan_texture": f.tree.scan_texture,
        "camera_look": f.frame.camera_look.as_dict(),
    }


def _tree_states(rng: np.random.Generator, trees: int, infested_fraction: float) -> list[str]:
    n_inf = int(round(trees * infested_fraction))
    if trees >= 2 and 0 < infested_fraction < 1:
        n_inf = min(max(n_inf, 1), trees - 1)
    states = ["infested"] * n_inf + ["healthy"] * (trees - n_inf)
    return [states[i] for i in rng.permutation(trees)]


def _tree_lightings(rng: np.random.Generator, states: list[str], seed: int = 0,
                    families: FamilyMix | None = None) -> list[str]:
    names = list(TREE_LIGHTING_WEIGHTS)
    p = np.array([TREE_LIGHTING_WEIGHTS[n] for n in names])
    lights = [names[int(rng.choice(len(names), p=p / p.sum()))] for _ in states]
    if len(states) >= 6:  # the thesis' hard case must be present for both states
        for state in ("healthy", "infested"):
            idx = [i for i, s in enumerate(states) if s == state]
            if idx and not any(lights[i] == "direct_sun" for i in idx):
                lights[idx[int(rng.integers(len(idx)))]] = "direct_sun"
    if families is not None and set(families.lighting) != set(LIGHTINGS):  # only the mix's lightings
        own = np.random.default_rng([seed, 0xCA, 0x11])
        allowed = [n for n in names if n in families.lighting]
        q = np.array([TREE_LIGHTING_WEIGHTS[n] for n in allowed])
        lights = [light if light in allowed else allowed[int(own.choice(len(allowed), p=q / q.sum()))]
                  for light in lights]
    return lights


@dataclass(frozen=True)
class _Layout:
    """How a campaign is written: where, how many frames per tree, in which pixel format, at which render scale."""

    out: Path
    frames: int
    pixel_format: str
    scale: float
    families: FamilyMix | None = None


@dataclass(frozen=True)
class _TreeVisit:
    """One tree beside the path and how the drone scans it."""

    tree: TreeSpec
    lighting: str  # the tree's own light
    north_m: float
    east_m: float
    bearing_rad: float  # from the tree towards the drone at the first frame
    scan_height_m: float  # the drone circles the trunk at about this height


def _check_campaign(trees: int, frames: int, pixel_format: str, infested_fraction: float) -> None:
    if trees < 0 or frames < 0:
        raise ValueError(f"trees and frames must be >= 0, got trees={trees}, frames={frames}")
    if pixel_format not in PIXEL_FORMATS:
        raise ValueError(f"pixel_format must be one of {PIXEL_FORMATS}, got {pixel_format!r}")
    if not 0.0 <= infested_fraction <= 1.0:
        raise ValueError(f"infested_fraction must be within 0..1, got {infested_fraction}")


def write_campaign(out: Path, trees: int, frames: int, seed: int, pixel_format: str = "BayerRG8",
                   scale: float = 1.0, infested_fraction: float = 0.4, families: FamilyMix | None = None) -> Path:
    """Render ``trees`` x ``frames`` frames along a forest path into ``out`` (see module doc)."""
    out = Path(out)
    _check_campaign(trees, frames, pixel_format, infested_fraction)
    rng = np.random.default_rng([seed, 0xCA])
    camera = SimCamera().scaled(scale) if scale != 1.0 else SimCamera()
    states = _tree_states(rng, trees, infested_fraction)
    lights = _tree_lightings(rng, states, seed, families)
    (out / "truth").mkdir(parents=True, exist_ok=True)
    tree_ids = [f"tree_{i:02d}" for i in range(trees)]
    _json(out / "campaign.json", {
        "format": "barkscan-campaign", "version": 1, "seed": seed, "pixel_format": pixel_format,
        "camera": camera.as_dict(), "trees": tree_ids,
    })
    layout = _Layout(out, frames, pixel_format, scale, families)
    # a path heading roughly north-east; trees every 4-9 m, alternating sides
    heading = float(rng.uniform(0.3, 1.2))
    along = 0.0
    clock = 0.0
    truth_trees = []
    for t_idx, tree_id in enumerate(tree_ids):
        tree = sample_tree(rng, tree_id, states[t_idx], families=families)
        along += float(rng.uniform(4.0, 9.0))
        side = 1.0 if t_idx % 2 == 0 else -1.0
        lateral = side * float(rng.uniform(1.5, 4.0))
        tree_n = along * math.cos(heading) - lateral * math.sin(heading)
        tree_e = along * math.sin(heading) + lateral * math.cos(heading)
        clock += float(rng.uniform(8.0, 20.0))
        bearing = float(rng.uniform(-math.pi, math.pi))
        scan_height = float(rng.uniform(1.0, 2.8))
        visit = _TreeVisit(tree, lights[t_idx], tree_n, tree_e, bearing, scan_height)
        clock, frame_lights, backgrounds = _write_tree(layout, visit, rng, clock)
        truth_trees.append(_tree_truth(tree, frame_lights, lights[t_idx], backgrounds))
        log.info("tree %s (%s, %s): %d frames", tree_id, tree.state, lights[t_idx], frames)
    mix = families if families is not None else FamilyMix.classic()
    _json(out / "truth" / "trees.json", {"seed": seed, "families": str(mix), "trees": truth_trees})
    return out


def _write_tree(layout: _Layout, visit: _TreeVisit, rng: np.random.Generator,
                clock: float) -> tuple[float, list[str], list[str]]:
    """Render and write one tree's frames, their truth and its sidecar, starting at ``clock``;
    returns the clock after its last frame, each frame's lighting and each frame's background."""
    tree_id = visit.tree.tree_id
    tdir, tdir_truth = layout.out / tree_id, layout.out / "truth" / tree_id
    tdir.mkdir(exist_ok=True)
    tdir_truth.mkdir(exist_ok=True)
    rows, frame_lights, backgrounds = [], [], []
    for f_idx in range(layout.frames):
        # facing the bark at bearing b: consecutive frames overlap and see the same holes
        b = visit.bearing_rad + 0.15 * f_idx
        frame = _scan_frame(rng, visit, f_idx, b, layout.families)
        sim = render_frame(visit.tree, frame, SimCamera(), scale=layout.scale)
        name = f"frame_{f_idx:03d}.png"
        if layout.pixel_format == "BayerRG8":
            write_png(tdir / name, sim.bayer, rgb=False)
        else:
            write_png(tdir / name, sim.rgb, rgb=True)
        _json(tdir_truth / f"frame_{f_idx:03d}.json", frame_truth(sim))
        write_png(tdir_truth / f"frame_{f_idx:03d}_mask.png", sim.trunk_mask.astype(np.uint8) * 255, rgb=False)
        frame_lights.append(frame.lighting)
        backgrounds.append(frame.background)
        rows.append(_sidecar_row(name, clock, frame, visit, b))
        clock += float(rng.uniform(0.4, 1.2))
    with open(tdir / "frames.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=SIDECAR_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
    return clock, frame_lights, backgrounds


def _scan_frame(rng: np.random.Generator, visit: _TreeVisit, f_idx: int, bearing_rad: float,
                families: FamilyMix | None = None) -> FrameSpec:
    """Frame ``f_idx`` of the scan: in the tree's light (auto exposure sometimes misses), facing the
    bark at ``bearing_rad``, about the scan height."""
    light = visit.lighting
    # auto exposure sometimes misses (never on a tree's first frame: its light is its own)
    if f_idx > 0 and light in ("overcast", "direct_sun", "dappled") and rng.random() < 0.1:
        missed = str(rng.choice(["underexposed", "overexposed"]))
        light = missed if families is None or missed in families.lighting else light
    frame = sample_frame(rng, visit.tree, light, families=families)
    return dataclasses.replace(frame, azimuth_rad=math.remainder(bearing_rad, 2 * math.pi),
                               height_m=visit.scan_height_m + float(rng.normal(0.0, 0.08)))


def _sidecar_row(name: str, clock: float, frame: FrameSpec, visit: _TreeVisit, bearing_rad: float) -> dict[str, str]:
    """The frames.csv row of one frame: the drone faces the trunk from distance + radius, at the frame's height."""
    rng_c = frame.distance_m + visit.tree.diameter_m / 2
    north = visit.north_m + rng_c * math.cos(bearing_rad)
    east = visit.east_m + rng_c * math.sin(bearing_rad)
    yaw = math.atan2(-math.sin(bearing_rad), -math.cos(bearing_rad))
    lat = ORIGIN_LAT_DEG + north / 111_320.0
    lon = ORIGIN_LON_DEG + east / (111_320.0 * math.cos(math.radians(ORIGIN_LAT_DEG)))
    vn, ve, vd = smear_velocity_ned(frame, yaw)
    return {
        "file": name, "timestamp_s": f"{clock:.3f}", "distance_m": f"{frame.distance_m:.4f}",
        "north_m": f"{north:.3f}", "east_m": f"{east:.3f}", "down_m": f"{-frame.height_m:.3f}",
        "roll_rad": f"{frame.roll_rad:.5f}", "pitch_rad": f"{frame.pitch_rad:.5f}", "yaw_rad": f"{yaw:.5f}",
        "lat_deg": f"{lat:.8f}", "lon_deg": f"{lon:.8f}", "exposure_s": f"{EXPOSURE_S:g}",
        "vn_mps": f"{vn:.5f}", "ve_mps": f"{ve:.5f}", "vd_mps": f"{vd:.5f}", "yaw_rate_rps": "0",
    }


def smear_velocity_ned(frame: FrameSpec, yaw_rad: float, camera: SimCamera | None = None,
                       exposure_s: float = EXPOSURE_S) -> tuple[float, float, float]:
    """The drone's velocity (north, east, down, m/s) that explains the frame's rendered motion smear
    (``camera_look.motion_blur_px`` full-resolution pixels at ``motion_blur_angle_rad`` in the image)
    in ``exposure_s``: sideways and vertical to the level line of sight at bearing ``yaw_rad``, as the
    runtime's ``motion_smear_px`` reads it back; 0 for a sharp frame."""
    camera = camera or SimCamera()
    look = frame.camera_look
    length = look.motion_blur_px
    if length <= 0.0:
        return 0.0, 0.0, 0.0
    a = look.motion_blur_angle_rad
    v_right = length * math.cos(a) * frame.distance_m / (camera.fx_px * exposure_s)
    v_down = length * math.sin(a) * frame.distance_m / (camera.fy_px * exposure_s)
    return -math.sin(yaw_rad) * v_right, math.cos(yaw_rad) * v_right, v_down


def _tree_truth(tree: TreeSpec, lightings: list[str], tree_lighting: str, backgrounds: list[str]) -> dict:
    return {
        "tree_id": tree.tree_id,
        "state": tree.state,
        "density_per_m2": tree.density_per_m2,
        "diameter_m": tree.diameter_m,
        "lighting": lightings,
        "tree_lighting": tree_lighting,
        "seed": tree.seed,
        "bark_family": tree.bark_family,
        "scan_texture": tree.scan_texture,
        "hole_looks": tree.hole_looks,
        "background": backgrounds,
    }
