"""The fixed sim campaign the benchmark runs on, generated once into a cache folder.

``ensure_campaign(cache, trees, frames, seed, scale)`` writes ``sim.write_campaign`` (BayerRG8, as
from the camera) into ``cache/campaign-<key>/`` once, then reads every frame back through the
runtime's own reader (``runtime.edges.frames.open_campaign``) and stores it as a raw ``.npy`` Bayer
array beside a ``frames.json`` index (distance, pose-free metadata, truth-mask file). Workers
load one frame at a time from these arrays (memory-mapped), so PNG decoding is never timed and
never inflates a configuration's peak RSS.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)

INDEX = "frames.json"


@dataclass(frozen=True)
class CachedFrame:
    frame_id: str
    tree_id: str
    raw_npy: str  # HxW uint8 Bayer mosaic
    pixel_format: str
    distance_m: float | None
    capture_time_s: float
    truth_mask_png: str  # the simulator's trunk mask (used only where a stand-in model has random weights)
    truth_holes: int
    # the envelope campaign (``ensure_envelope``) only: truth file, distance band, light, trunk, bark m2
    truth_json: str = ""
    band: int | None = None
    lighting: str = ""
    diameter_m: float | None = None
    bark_m2: float | None = None  # visible bark of the true trunk mask (thesis eq. 5.1, the pipeline's formula)


def campaign_key(trees: int, frames: int, seed: int, scale: float) -> str:
    return f"t{trees}-f{frames}-s{seed}-x{scale:g}"


def ensure_campaign(
    cache: Path, trees: int, frames: int, seed: int, scale: float = 1.0
) -> tuple[Path, list[CachedFrame]]:
    """(campaign folder, frames) generating them when the cache does not hold them yet."""
    folder = Path(cache) / f"campaign-{campaign_key(trees, frames, seed, scale)}"
    index = folder / INDEX
    if index.is_file():
        data = json.loads(index.read_text())
        return folder, [CachedFrame(**f) for f in data["frames"]]
    from sim.campaign import write_campaign

    tmp = folder.with_name(folder.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    log.info("rendering the bench campaign (%d trees x %d frames, seed %d, scale %g) into %s",
             trees, frames, seed, scale, folder)
    write_campaign(tmp, trees=trees, frames=frames, seed=seed, pixel_format="BayerRG8", scale=scale)
    out = _index(tmp, {"trees": trees, "frames_per_tree": frames, "seed": seed, "scale": scale})
    return _publish(tmp, folder), out


def ensure_envelope(cache: Path, frames: int, seed: int, scale: float = 1.0) -> tuple[Path, list[CachedFrame]]:
    """(campaign folder, frames) of the flight-envelope campaign (``bench.envelope``), rendered
    into ``cache`` once."""
    from .envelope import band_of, envelope_plan, render_envelope

    plan = envelope_plan(frames, seed)
    folder = Path(cache) / f"envelope-n{len(plan)}-s{seed}-x{scale:g}"
    index = folder / INDEX
    if index.is_file():
        data = json.loads(index.read_text())
        return folder, [CachedFrame(**f) for f in data["frames"]]
    tmp = folder.with_name(folder.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    log.info("rendering the bench's envelope campaign (%d frames, seed %d, scale %g) into %s", len(plan), seed,
             scale, folder)
    render_envelope(tmp, plan, seed, scale)
    out = _index(tmp, {"envelope": True, "frames": len(plan), "seed": seed, "scale": scale})
    by_key = {(f"tree_{p.tree:02d}", f"frame_{p.band:03d}"): p for p in plan}
    out = [dataclasses.replace(f, band=band_of(float(f.distance_m or 0.0)), lighting=by_key[(f.tree_id, f.frame_id)]
                               .lighting, diameter_m=by_key[(f.tree_id, f.frame_id)].diameter_m) for f in out]
    _write_index(tmp, {"envelope": True, "frames": len(plan), "seed": seed, "scale": scale}, out)
    return _publish(tmp, folder), out


def _index(tmp: Path, header: dict) -> list[CachedFrame]:
    """Read the campaign at ``tmp`` back through the runtime's reader; raw arrays and the index."""
    from runtime.edges.frames import SkippedFrame, open_campaign
    from runtime.intrinsics import for_frame
    from runtime.stages.area import bark_area_m2

    campaign = open_campaign(tmp)
    out: list[CachedFrame] = []
    raw_dir = tmp / "raw"
    raw_dir.mkdir()
    for tree in campaign.trees:
        for item in tree.items():
            if isinstance(item, SkippedFrame):
                raise RuntimeError(f"bench campaign frame {item.tree_id}/{item.frame_id} unreadable: {item.reason}")
            name = f"{item.tree_id}_{item.frame_id}.npy"
            np.save(raw_dir / name, np.ascontiguousarray(item.pixels))
            truth_rel = f"truth/{item.tree_id}/{item.frame_id}.json"
            truth = json.loads((tmp / truth_rel).read_text())
            area = None
            if campaign.calibration is not None and item.distance_m:
                intr = for_frame(campaign.calibration.intrinsics, item.width_px, item.height_px)
                area = round(bark_area_m2(item.distance_m, truth["trunk_width_px"], truth["trunk_height_px"], intr), 5)
            out.append(CachedFrame(item.frame_id, item.tree_id, f"raw/{name}", item.pixel_format, item.distance_m,
                                   float(item.capture_time_s), f"truth/{item.tree_id}/{item.frame_id}_mask.png",
                                   len(truth.get("holes", [])), truth_json=truth_rel, bark_m2=area))
    _write_index(tmp, header, out)
    return out


def _write_index(folder: Path, header: dict, frames: list[CachedFrame]) -> None:
    (folder / INDEX).write_text(json.dumps({**header, "frames": [f.__dict__ for f in frames]}, indent=1) + "\n")


def _publish(tmp: Path, folder: Path) -> Path:
    if folder.exists():
        shutil.rmtree(folder)
    tmp.rename(folder)
    return folder


def load_truth_holes(folder: Path, frame: CachedFrame) -> np.ndarray:
    """The frame's true holes, (N, 3) x, y, r px (empty where the frame has no truth file)."""
    if not frame.truth_json:
        return np.zeros((0, 3), np.float32)
    holes = json.loads((Path(folder) / frame.truth_json).read_text()).get("holes", [])
    return np.asarray(holes, np.float32).reshape(-1, 3)


def load_raw(folder: Path, frame: CachedFrame) -> np.ndarray:
    return np.load(Path(folder) / frame.raw_npy, mmap_mode="r")


def load_truth_mask(folder: Path, frame: CachedFrame) -> np.ndarray:
    import cv2

    m = cv2.imread(str(Path(folder) / frame.truth_mask_png), cv2.IMREAD_GRAYSCALE)
    if m is None:
        raise RuntimeError(f"{folder / frame.truth_mask_png}: truth mask unreadable")
    return m > 127
