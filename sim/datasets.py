"""Training datasets: trunk segmentation (COCO) and entrance holes (YOLO txt).

Segmentation: OUT/images/000000.jpg..., OUT/annotations.json (COCO as annotation tools export
it: only the foreground trunk, category 1 "trunk", polygons; each image entry also names its
"families": bark, background, lighting), OUT/truth.json (lighting and families per image).
Holes: OUT/images/{train,val,test}/*.png, OUT/labels/{train,val,test}/*.txt ("0 cx cy w h",
normalised, one line per hole: the box of its foreshortened ellipse), OUT/data.yaml, OUT/truth.json,
OUT/families.csv (split, file, bark, background, lighting per tile); tiles cut from
full-resolution renders on and around the trunk (or, with ``hole_px``, from renders resized so
that holes are that many px across), split 80/10/10.

``families`` (a ``sim.families.FamilyMix``; None or classic: today's single look, the same
images) says which appearance families the scenes are drawn from.
"""

from __future__ import annotations

import csv
import dataclasses
import datetime as _dt
import json
import logging
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

from .camera import LIGHTINGS, SimCamera
from .families import FamilyMix, frame_families
from .render import SimFrame, render_frame
from .sensor import to_mosaic_u8
from .specs import sample_frame, sample_tree
from .visibility import hole_contrast

log = logging.getLogger(__name__)

SPLITS = ("train", "val", "test")
# the runtime sizes hole search by a nominal 2.5 mm hole (runtime.stages.holes.geometry
# IPS_HOLE_DIAMETER_M, the median of the classic 2-3 mm): ``hole_px`` resizes by the same
NOMINAL_HOLE_DIAMETER_M = 0.0025
PAD_GREY = 114  # a tile larger than its (resized) render is padded with YOLO's letterbox grey


def _lighting_cycle(rng: np.random.Generator, count: int, lightings: tuple[str, ...] = LIGHTINGS) -> list[str]:
    """Every lighting equally often, in random order."""
    reps = -(-count // len(lightings))
    lights = list(lightings) * reps
    order = rng.permutation(len(lights))
    return [lights[i] for i in order[:count]]


def mask_polygons(mask: np.ndarray, min_area_px: float = 16.0) -> list[list[float]]:
    """Outer contours of a binary mask as COCO polygons [x0, y0, x1, y1, ...]."""
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    polys = []
    for c in contours:
        if cv2.contourArea(c) < min_area_px or len(c) < 3:
            continue
        polys.append([round(float(v), 1) for v in c.reshape(-1, 2).ravel()])
    return polys


def segmentation_frames(count: int, seed: int, scale: float, families: FamilyMix | None = None):
    """The frames ``write_segmentation_dataset`` writes, in order (every lighting of the mix equally often)."""
    rng = np.random.default_rng([seed, 0x5E6])
    lights = _lighting_cycle(rng, count, families.lighting if families is not None else LIGHTINGS)
    for i in range(count):
        tree = sample_tree(rng, f"seg_{i:06d}", families=families)
        frame = sample_frame(rng, tree, lights[i], families=families)
        yield render_frame(tree, frame, SimCamera(), scale=scale)


def write_segmentation_dataset(out: Path, count: int, seed: int, scale: float = 0.25,
                               families: FamilyMix | None = None) -> Path:
    """``count`` trunk images (JPEG) with their foreground-trunk polygons in COCO format; each
    image entry names its families (bark, background, lighting)."""
    out = Path(out)
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    (out / "images").mkdir(parents=True, exist_ok=True)
    images: list[dict] = []
    annotations: list[dict] = []
    truth: list[dict] = []
    frames = tqdm(segmentation_frames(count, seed, scale, families), total=count, desc="segmentation images",
                  unit="img", disable=None)  # disable=None: quiet when stderr is not a terminal
    for i, f in enumerate(frames):
        tree, frame = f.tree, f.frame
        name = f"{i:06d}.jpg"
        fams = frame_families(tree, frame)
        if not cv2.imwrite(str(out / "images" / name), cv2.cvtColor(f.rgb, cv2.COLOR_RGB2BGR),
                           [cv2.IMWRITE_JPEG_QUALITY, 92]):
            raise OSError(f"could not write image {out / 'images' / name}")
        h, w = f.trunk_mask.shape
        images.append({"id": i + 1, "file_name": name, "width": w, "height": h, "families": fams})
        polys = mask_polygons(f.trunk_mask)
        if polys:
            ys, xs = np.nonzero(f.trunk_mask)
            x0, y0 = int(xs.min()), int(ys.min())
            annotations.append({
                "id": len(annotations) + 1, "image_id": i + 1, "category_id": 1, "segmentation": polys,
                "area": float(f.trunk_mask.sum()),
                "bbox": [x0, y0, int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1], "iscrowd": 0,
            })
        truth.append({"image_id": i + 1, "file_name": name, "lighting": f.lighting, "state": tree.state,
                      "distance_m": f.distance_m, "tree_seed": tree.seed, "frame_seed": frame.seed,
                      "families": fams, "scan_texture": tree.scan_texture,
                      "camera_look": frame.camera_look.as_dict()})
    coco = {
        "info": {"description": "barkscan synthetic spruce trunks", "version": "1.0", "year": 2026,
                 "contributor": "barkscan sim", "date_created": _dt.date(2026, 1, 1).isoformat()},
        "licenses": [],
        "images": images,
        "annotations": annotations,
        "categories": [{"id": 1, "name": "trunk", "supercategory": "tree"}],
    }
    (out / "annotations.json").write_text(json.dumps(coco))
    (out / "truth.json").write_text(json.dumps({"seed": seed, "scale": scale, "families": _mix_text(families),
                                                "images": truth}, indent=1))
    return out


def _mix_text(families: FamilyMix | None) -> str:
    return str(families if families is not None else FamilyMix.classic())


def _split_names(count: int, rng: np.random.Generator) -> list[str]:
    n_val = int(round(0.1 * count))
    n_test = int(round(0.1 * count))
    splits = ["val"] * n_val + ["test"] * n_test + ["train"] * (count - n_val - n_test)
    return [splits[i] for i in rng.permutation(count)]


def _tile_origins(f: SimFrame, rng: np.random.Generator, n: int, tile: int) -> list[tuple[int, int]]:
    """Tile corners on and around the trunk: some centred on holes, some on distractors, the rest
    anywhere on the bark."""
    h, w = f.trunk_mask.shape
    ys, xs = np.nonzero(f.trunk_mask[::8, ::8])
    origins = []
    for _ in range(n):
        u = rng.random()
        if u < 0.4 and len(f.holes):
            cx, cy = f.holes[int(rng.integers(len(f.holes)))][:2]
        elif u < 0.6 and len(f.distractors):
            cx, cy = f.distractors[int(rng.integers(len(f.distractors)))][:2]
        elif len(xs):
            k = int(rng.integers(len(xs)))
            cx, cy = xs[k] * 8.0, ys[k] * 8.0
        else:
            cx, cy = w / 2, h / 2
        cx += rng.uniform(-0.4, 0.4) * tile
        cy += rng.uniform(-0.4, 0.4) * tile
        x0 = int(np.clip(round(cx - tile / 2), 0, max(0, w - tile)))
        y0 = int(np.clip(round(cy - tile / 2), 0, max(0, h - tile)))
        origins.append((x0, y0))
    return origins


def _check_hole_args(count: int, tile_px: int, lightings: tuple[str, ...], healthy_fraction: float,
                     tiles_per_render: int, hole_px: float | None = None) -> None:
    cam = SimCamera()
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    if not 32 <= tile_px <= min(cam.width_px, cam.height_px):
        raise ValueError(f"tile_px must be within 32..{min(cam.width_px, cam.height_px)}, got {tile_px}")
    unknown = [name for name in lightings if name not in LIGHTINGS]
    if not lightings or unknown:
        raise ValueError(f"lightings must be some of {', '.join(LIGHTINGS)}, got {', '.join(lightings) or 'none'}")
    if not 0.0 <= healthy_fraction <= 1.0:
        raise ValueError(f"healthy_fraction must be within 0..1, got {healthy_fraction}")
    if tiles_per_render < 1:
        raise ValueError(f"tiles_per_render must be >= 1, got {tiles_per_render}")
    if hole_px is not None and not 1.0 <= hole_px <= 64.0:
        raise ValueError(f"hole_px must be within 1..64 (px across a hole), got {hole_px}")


# camera-to-bark distances of hole renders at full resolution: holes 2-3 mm come out 5-20 px across
FULL_RES_DISTANCE_M = (1.1, 2.9)
# at a working hole size (``hole_px``): the runtime's whole envelope, because the resize to that size
# averages the sensor's noise, blur and JPEG blocks away by the factor it shrinks: a near frame ends
# up clean, a frame at 4 m (factor ~1) keeps all of it, and the runtime sees both
WORKING_SIZE_DISTANCE_M = (1.0, 4.0)


def hole_distance_range(hole_px: float | None, distance_m: tuple[float, float] | None) -> tuple[float, float]:
    """The distances hole renders are drawn over: ``distance_m`` if given, else the default for the
    dataset's kind (``FULL_RES_DISTANCE_M`` / ``WORKING_SIZE_DISTANCE_M``). ValueError when outside
    0.3-20 m or not increasing."""
    lo, hi = distance_m if distance_m is not None else (
        FULL_RES_DISTANCE_M if hole_px is None else WORKING_SIZE_DISTANCE_M)
    if not (0.3 <= lo < hi <= 20.0):
        raise ValueError(f"distance range must be two increasing distances within 0.3-20 m, got {lo}-{hi}")
    return float(lo), float(hi)


def _hole_render(rng: np.random.Generator, frame_no: int, healthy_fraction: float, lightings: tuple[str, ...],
                 cam: SimCamera, families: FamilyMix | None = None,
                 distance_m: tuple[float, float] = FULL_RES_DISTANCE_M) -> SimFrame:
    """Render ``frame_no`` of a hole dataset: a fresh tree, the lightings in turn, the frame's
    distance (drawn over the 1-4 m envelope) mapped linearly onto ``distance_m``."""
    state = "healthy" if rng.random() < healthy_fraction else "infested"
    tree = sample_tree(rng, f"holes_{frame_no:05d}", state, families=families)
    frame = sample_frame(rng, tree, lightings[frame_no % len(lightings)], families=families)
    frame = dataclasses.replace(frame, distance_m=round(float(np.interp(frame.distance_m, [1.0, 4.0], distance_m)), 4))
    return render_frame(tree, frame, cam, scale=1.0)


def _hole_labels(f: SimFrame, x0: int, y0: int, tile_px: int, keep: np.ndarray | None = None) -> list[str]:
    """YOLO label lines ("0 cx cy w h", normalised) of the holes whose centre lies in the tile at
    (x0, y0): the box of each (foreshortened) hole, >= 2 px, clipped to the tile; ``keep`` (one
    bool per hole) leaves the others out."""
    lines = []
    for k, ((x, y, _), (ex, ey)) in enumerate(zip(f.holes, f.hole_extent_px)):
        lx, ly = x - x0, y - y0
        if keep is not None and not keep[k]:
            continue
        if 0 <= lx < tile_px and 0 <= ly < tile_px:
            ex, ey = max(float(ex), 1.0), max(float(ey), 1.0)
            bx0, by0 = max(lx - ex, 0.0), max(ly - ey, 0.0)
            bx1, by1 = min(lx + ex, tile_px), min(ly + ey, tile_px)
            lines.append(f"0 {(bx0 + bx1) / 2 / tile_px:.6f} {(by0 + by1) / 2 / tile_px:.6f} "
                         f"{(bx1 - bx0) / tile_px:.6f} {(by1 - by0) / tile_px:.6f}")
    return lines


def _write_tile(out: Path, split: str, name: str, crop: np.ndarray, lines: list[str]) -> None:
    if not cv2.imwrite(str(out / "images" / split / f"{name}.png"), cv2.cvtColor(crop, cv2.COLOR_RGB2BGR),
                       [cv2.IMWRITE_PNG_COMPRESSION, 1]):
        raise OSError(f"could not write image {out / 'images' / split / name}.png")
    (out / "labels" / split / f"{name}.txt").write_text("".join(line + "\n" for line in lines))


def resize_frame(f: SimFrame, factor: float) -> SimFrame:
    """``f`` resized by ``factor`` as the runtime resizes (cv2.INTER_AREA), its truth mapped
    exactly: pixel centres go x' = (x + 0.5) * sx - 0.5 with sx the actual width ratio (sizes are
    rounded), hole radii and extents and distractor radii scale by sx (sy along y), the camera's
    intrinsics follow, the mask is the resized coverage >= 1/2 and the Bayer mosaic is re-sampled
    from the resized RGB (sizes kept even)."""
    if not factor > 0:
        raise ValueError(f"resize factor must be > 0, got {factor}")
    h, w = f.trunk_mask.shape
    nw, nh = max(2, 2 * round(w * factor / 2)), max(2, 2 * round(h * factor / 2))
    sx, sy = nw / w, nh / h
    rgb = cv2.resize(f.rgb, (nw, nh), interpolation=cv2.INTER_AREA)
    mask = cv2.resize(f.trunk_mask.astype(np.float32), (nw, nh), interpolation=cv2.INTER_AREA) >= 0.5
    holes = f.holes.copy()
    holes[:, 0] = (holes[:, 0] + 0.5) * sx - 0.5
    holes[:, 1] = (holes[:, 1] + 0.5) * sy - 0.5
    holes[:, 2] *= sy  # the radius along the trunk axis (about vertical)
    extent = f.hole_extent_px * np.array([sx, sy], np.float32)
    dis = f.distractors.copy()
    dis[:, 0] = (dis[:, 0] + 0.5) * sx - 0.5
    dis[:, 1] = (dis[:, 1] + 0.5) * sy - 0.5
    dis[:, 2] *= sy
    c = f.camera
    cam = SimCamera(width_px=nw, height_px=nh, fx_px=c.fx_px * sx, fy_px=c.fy_px * sy,
                    cx_px=(c.cx_px + 0.5) * sx - 0.5, cy_px=(c.cy_px + 0.5) * sy - 0.5)
    rows = np.count_nonzero(mask, axis=1)
    covered = rows > 0
    return dataclasses.replace(
        f, rgb=rgb, bayer=to_mosaic_u8(rgb), trunk_mask=mask, holes=holes.astype(np.float32), camera=cam,
        distractors=dis.astype(np.float32), hole_extent_px=extent.astype(np.float32),
        trunk_width_px=float(rows[covered].mean()) if covered.any() else 0.0, trunk_height_px=float(covered.sum()))


def hole_resize_factor(f: SimFrame, hole_px: float) -> float:
    """The factor that makes a nominal 2.5 mm hole at the frame's distance ``hole_px`` across."""
    return hole_px / (NOMINAL_HOLE_DIAMETER_M * f.camera.fx_px / f.distance_m)


def _crop(rgb: np.ndarray, x0: int, y0: int, tile_px: int) -> np.ndarray:
    crop = rgb[y0:y0 + tile_px, x0:x0 + tile_px]
    if crop.shape[0] == tile_px and crop.shape[1] == tile_px:
        return crop
    out = np.full((tile_px, tile_px, 3), PAD_GREY, np.uint8)
    out[:crop.shape[0], :crop.shape[1]] = crop
    return out


def write_hole_dataset(out: Path, count: int, seed: int, tile_px: int = 640,
                       lightings: tuple[str, ...] = LIGHTINGS, healthy_fraction: float = 0.3,
                       tiles_per_render: int = 16, families: FamilyMix | None = None,
                       hole_px: float | None = None, label_min_contrast: float | None = None,
                       distance_m: tuple[float, float] | None = None) -> Path:
    """``count`` tiles of ``tile_px`` from full-resolution renders, with YOLO hole labels.

    ``lightings`` cycles over the renders (all five by default; e.g. only ``direct_sun`` and
    ``dappled`` to add the hard-light cases a detector misses), ``healthy_fraction`` is the share of
    healthy trees (their tiles are the hard negatives: bark, cracks, resin, lichen and no hole),
    ``tiles_per_render`` caps the tiles cut from one render (fewer = more trees per tile).
    ``families`` draws the scenes from a family mix (its lightings narrow ``lightings``);
    ``hole_px`` resizes each render (INTER_AREA) so that a nominal 2.5 mm hole at its distance is
    ``hole_px`` across before tiles are cut (tiles past the resized image's edge are padded grey).
    ``label_min_contrast`` labels only the holes at least that visible in the (resized) render
    (``sim.visibility.hole_contrast``: pit below its surroundings in units of their variation; a hole
    whose surroundings leave the render keeps its label): a pit the light and the noise hide is bark
    to any detector, and a label there teaches the model to fire on bark. Each tile's truth entry
    counts the holes left unlabelled (``faint``). ``distance_m`` (lo, hi): the camera-to-bark
    distances of the renders; by default 1.1-2.9 m at full resolution (holes 5-20 px across) and,
    with ``hole_px``, the runtime's 1-4 m (``WORKING_SIZE_DISTANCE_M``: what the resize leaves of
    the sensor's noise and blur depends on the distance, and the model must see all of it).
    """
    out = Path(out)
    cam = SimCamera()
    lightings = tuple(lightings)
    _check_hole_args(count, tile_px, lightings, healthy_fraction, tiles_per_render, hole_px)
    distances = hole_distance_range(hole_px, distance_m)
    if label_min_contrast is not None and not (0.0 < label_min_contrast <= 20.0):
        raise ValueError(f"label_min_contrast must be within (0, 20] (contrast to the bark around), "
                         f"got {label_min_contrast}")
    if families is not None:
        lightings = tuple(name for name in lightings if name in families.lighting)
        if not lightings:
            raise ValueError(f"no lighting left: the mix {families} has none of the lightings asked for")
    for split in SPLITS:
        (out / "images" / split).mkdir(parents=True, exist_ok=True)
        (out / "labels" / split).mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng([seed, 0x401E])
    splits = _split_names(count, rng)
    # a few tiles per render (more when they are small): a full-res render costs ~0.4 s
    tiles_per_frame = int(np.clip(round(0.25 * cam.width_px * cam.height_px / tile_px**2), 1, 16))
    tiles_per_frame = max(min(tiles_per_frame, tiles_per_render), min(4, tiles_per_render))
    truth: list[dict] = []
    i = 0
    frame_no = 0
    bar = tqdm(total=count, desc="hole tiles", unit="tile", disable=None)  # quiet when not on a terminal
    while i < count:
        f = _hole_render(rng, frame_no, healthy_fraction, lightings, cam, families, distances)
        frame_no += 1
        factor = 1.0
        if hole_px is not None:
            factor = hole_resize_factor(f, hole_px)
            f = resize_frame(f, factor)
        fams = frame_families(f.tree, f.frame)
        keep = None
        if label_min_contrast is not None:
            contrast = hole_contrast(f.rgb, f.holes[:, :2], f.holes[:, 2]) if len(f.holes) else np.zeros(0)
            keep = np.isnan(contrast) | (contrast >= label_min_contrast)
        for x0, y0 in _tile_origins(f, rng, min(tiles_per_frame, count - i), tile_px):
            split, name = splits[i], f"{i:06d}"
            lines = _hole_labels(f, x0, y0, tile_px, keep)
            _write_tile(out, split, name, _crop(f.rgb, x0, y0, tile_px), lines)
            entry = {"file": f"images/{split}/{name}.png", "split": split, "lighting": f.lighting,
                     "state": f.tree.state, "holes": len(lines), "distance_m": f.distance_m,
                     "origin_px": [x0, y0], "tree_seed": f.tree.seed, "frame_seed": f.frame.seed,
                     "families": fams, "scan_texture": f.tree.scan_texture}
            if hole_px is not None:
                entry["resize"] = round(factor, 6)
            if keep is not None:
                entry["faint"] = len(_hole_labels(f, x0, y0, tile_px)) - len(lines)
            truth.append(entry)
            i += 1
            bar.update(1)
    bar.close()
    (out / "data.yaml").write_text(
        f"path: {out.resolve()}\ntrain: images/train\nval: images/val\ntest: images/test\nnc: 1\nnames: ['hole']\n"
    )
    with open(out / "families.csv", "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(["split", "file", "bark", "background", "lighting"])
        for t in truth:
            writer.writerow([t["split"], t["file"], t["families"]["bark"], t["families"]["background"],
                             t["families"]["lighting"]])
    (out / "truth.json").write_text(json.dumps({"seed": seed, "tile_px": tile_px, "lightings": list(lightings),
                                                "healthy_fraction": healthy_fraction, "families": _mix_text(families),
                                                "hole_px": hole_px, "distance_m": list(distances),
                                                **({"label_min_contrast": label_min_contrast}
                                                   if label_min_contrast is not None else {}),
                                                "tiles": truth}, indent=1))
    return out
