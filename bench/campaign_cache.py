"""The fixed sim campaign the benchmark runs on, generated once into a cache folder.

``ensure_campaign(cache, trees, frames, seed, scale)`` writes ``sim.write_campaign`` (BayerRG8, as
from the camera) into ``cache/campaign-<key>/`` once, then reads every frame back through the
runtime's own reader (``runtime.edges.frames.open_campaign``) and stores it as a raw ``.npy`` Bayer
array beside a ``frames.json`` index (distance, pose-free metadata, truth-mask file). Workers
load one frame at a time from these arrays (memory-mapped), so PNG decoding is never timed and
never inflates a configuration's peak RSS.
"""

from __future__ import annotations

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
    from runtime.edges.frames import SkippedFrame, open_campaign
    from sim.campaign import write_campaign

    tmp = folder.with_name(folder.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    log.info("rendering the bench campaign (%d trees x %d frames, seed %d, scale %g) into %s",
             trees, frames, seed, scale, folder)
    write_campaign(tmp, trees=trees, frames=frames, seed=seed, pixel_format="BayerRG8", scale=scale)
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
            truth = json.loads((tmp / "truth" / item.tree_id / f"{item.frame_id}.json").read_text())
            out.append(CachedFrame(item.frame_id, item.tree_id, f"raw/{name}", item.pixel_format, item.distance_m,
                                   float(item.capture_time_s), f"truth/{item.tree_id}/{item.frame_id}_mask.png",
                                   len(truth.get("holes", []))))
    (tmp / INDEX).write_text(json.dumps({"trees": trees, "frames_per_tree": frames, "seed": seed, "scale": scale,
                                         "frames": [f.__dict__ for f in out]}, indent=1) + "\n")
    if folder.exists():
        shutil.rmtree(folder)
    tmp.rename(folder)
    return folder, [CachedFrame(**{**f.__dict__}) for f in out]


def load_raw(folder: Path, frame: CachedFrame) -> np.ndarray:
    return np.load(Path(folder) / frame.raw_npy, mmap_mode="r")


def load_truth_mask(folder: Path, frame: CachedFrame) -> np.ndarray:
    import cv2

    m = cv2.imread(str(Path(folder) / frame.truth_mask_png), cv2.IMREAD_GRAYSCALE)
    if m is None:
        raise RuntimeError(f"{folder / frame.truth_mask_png}: truth mask unreadable")
    return m > 127
