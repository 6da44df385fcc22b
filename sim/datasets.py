"""Training datasets: trunk segmentation (COCO) and entrance holes (YOLO txt).

Segmentation: OUT/images/000000.jpg..., OUT/annotations.json (COCO as annotation tools export
it: only the foreground trunk, category 1 "trunk", polygons), OUT/truth.json (lighting per image).
Holes: OUT/images/{train,val,test}/*.png, OUT/labels/{train,val,test}/*.txt ("0 cx cy w h",
normalised, one line per hole: the box of its foreshortened ellipse), OUT/data.yaml, OUT/truth.json;
tiles cut from full-resolution renders on and around the trunk, split 80/10/10.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import json
import logging
from pathlib import Path

import cv2
import numpy as np

from .camera import LIGHTINGS, SimCamera
from .render import SimFrame, render_frame
from .specs import sample_frame, sample_tree

log = logging.getLogger(__name__)

SPLITS = ("train", "val", "test")


def _lighting_cycle(rng: np.random.Generator, count: int) -> list[str]:
    """Every lighting equally often, in random order."""
    reps = -(-count // len(LIGHTINGS))
    lights = list(LIGHTINGS) * reps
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


def segmentation_frames(count: int, seed: int, scale: float):
    """The frames ``write_segmentation_dataset`` writes, in order (every lighting equally often)."""
    rng = np.random.default_rng([seed, 0x5E6])
    lights = _lighting_cycle(rng, count)
    for i in range(count):
        tree = sample_tree(rng, f"seg_{i:06d}")
        frame = sample_frame(rng, tree, lights[i])
        yield render_frame(tree, frame, SimCamera(), scale=scale)


def write_segmentation_dataset(out: Path, count: int, seed: int, scale: float = 0.25) -> Path:
    """``count`` trunk images (JPEG) with their foreground-trunk polygons in COCO format."""
    out = Path(out)
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    (out / "images").mkdir(parents=True, exist_ok=True)
    images: list[dict] = []
    annotations: list[dict] = []
    truth: list[dict] = []
    for i, f in enumerate(segmentation_frames(count, seed, scale)):
        tree, frame = f.tree, f.frame
        name = f"{i:06d}.jpg"
        if not cv2.imwrite(str(out / "images" / name), cv2.cvtColor(f.rgb, cv2.COLOR_RGB2BGR),
                           [cv2.IMWRITE_JPEG_QUALITY, 92]):
            raise OSError(f"could not write image {out / 'images' / name}")
        h, w = f.trunk_mask.shape
        images.append({"id": i + 1, "file_name": name, "width": w, "height": h})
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
                      "distance_m": f.distance_m, "tree_seed": tree.seed, "frame_seed": frame.seed})
    coco = {
        "info": {"description": "barkscan synthetic spruce trunks", "version": "1.0", "year": 2026,
                 "contributor": "barkscan sim", "date_created": _dt.date(2026, 1, 1).isoformat()},
        "licenses": [],
        "images": images,
        "annotations": annotations,
        "categories": [{"id": 1, "name": "trunk", "supercategory": "tree"}],
    }
    (out / "annotations.json").write_text(json.dumps(coco))
    (out / "truth.json").write_text(json.dumps({"seed": seed, "scale": scale, "images": truth}, indent=1))
    return out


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
                     tiles_per_render: int) -> None:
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


def _hole_render(rng: np.random.Generator, frame_no: int, healthy_fraction: float, lightings: tuple[str, ...],
                 cam: SimCamera) -> SimFrame:
    """Render ``frame_no`` of a hole dataset: a fresh tree, the lightings in turn, close enough for holes to show."""
    state = "healthy" if rng.random() < healthy_fraction else "infested"
    tree = sample_tree(rng, f"holes_{frame_no:05d}", state)
    frame = sample_frame(rng, tree, lightings[frame_no % len(lightings)])
    # 1.1-2.9 m: holes 2-3 mm come out 5-20 px across at full resolution
    frame = dataclasses.replace(frame, distance_m=round(float(np.interp(frame.distance_m, [1.0, 4.0], [1.1, 2.9])), 4))
    return render_frame(tree, frame, cam, scale=1.0)


def _hole_labels(f: SimFrame, x0: int, y0: int, tile_px: int) -> list[str]:
    """YOLO label lines ("0 cx cy w h", normalised) of the holes whose centre lies in the tile at
    (x0, y0): the box of each (foreshortened) hole, >= 2 px, clipped to the tile."""
    lines = []
    for (x, y, _), (ex, ey) in zip(f.holes, f.hole_extent_px):
        lx, ly = x - x0, y - y0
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


def write_hole_dataset(out: Path, count: int, seed: int, tile_px: int = 640,
                       lightings: tuple[str, ...] = LIGHTINGS, healthy_fraction: float = 0.3,
                       tiles_per_render: int = 16) -> Path:
    """``count`` tiles of ``tile_px`` from full-resolution renders, with YOLO hole labels.

    ``lightings`` cycles over the renders (all five by default; e.g. only ``direct_sun`` and
    ``dappled`` to add the hard-light cases a detector misses), ``healthy_fraction`` is the share of
    healthy trees (their tiles are the hard negatives: bark, cracks, resin, lichen and no hole),
    ``tiles_per_render`` caps the tiles cut from one render (fewer = more trees per tile).
    """
    out = Path(out)
    cam = SimCamera()
    lightings = tuple(lightings)
    _check_hole_args(count, tile_px, lightings, healthy_fraction, tiles_per_render)
    for split in SPLITS:
        (out / "images" / split).mkdir(parents=True, exist_ok=True)
        (out / "labels" / split).mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng([seed, 0x401E])
    splits = _split_names(count, rng)
    # a few tiles per render (more when they are small): a full-res render costs ~0.4 s
    tiles_per_frame = int(np.clip(round(0.25 * cam.width_px * cam.height_px / tile_px**2), 1, 16))
    tiles_per_frame = max(min(tiles_per_frame, tiles_per_render), min(4, tiles_per_render))
    truth = []
    i = 0
    frame_no = 0
    while i < count:
        f = _hole_render(rng, frame_no, healthy_fraction, lightings, cam)
        frame_no += 1
        for x0, y0 in _tile_origins(f, rng, min(tiles_per_frame, count - i), tile_px):
            split, name = splits[i], f"{i:06d}"
            lines = _hole_labels(f, x0, y0, tile_px)
            _write_tile(out, split, name, f.rgb[y0:y0 + tile_px, x0:x0 + tile_px], lines)
            truth.append({"file": f"images/{split}/{name}.png", "split": split, "lighting": f.lighting,
                          "state": f.tree.state, "holes": len(lines), "distance_m": f.distance_m,
                          "origin_px": [x0, y0], "tree_seed": f.tree.seed, "frame_seed": f.frame.seed})
            i += 1
    (out / "data.yaml").write_text(
        f"path: {out.resolve()}\ntrain: images/train\nval: images/val\ntest: images/test\nnc: 1\nnames: ['hole']\n"
    )
    (out / "truth.json").write_text(json.dumps({"seed": seed, "tile_px": tile_px, "lightings": list(lightings),
                                                "healthy_fraction": healthy_fraction, "tiles": truth}, indent=1))
    return out
