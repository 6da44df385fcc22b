"""Accuracy and speed of an exported hole model through the runtime detector (what ships is what is measured).

    python -m export.yolo.evaluate --model models/holes-yolov7-tiny.onnx --data DATA.yaml --split test \\
        [--frames 3] [--threads 2]

* tiles of a YOLO split, each a whole-tile trunk, matched with ``offline.evaluate`` (centre within
  max(r_true, 3 px)); P/R/F1 overall and by lighting when the split's ``truth.json`` records it;
* ``--frames N``: median ms per full 5 MP sim frame (true trunk mask, physics hole radius), tiled.
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import time
from pathlib import Path

import cv2
import numpy as np

from offline.evaluate import MatchCounts, match_holes
from runtime.errors import InputError
from runtime.records import Holes, TrunkMask
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector

from .dataset import label_path, list_images, load_data_yaml, read_labels

log = logging.getLogger(__name__)


def _truth_index(folder: Path) -> dict[str, dict]:
    truth = folder.parent.parent / "truth.json"
    if not truth.is_file():
        return {}
    tiles = json.loads(truth.read_text()).get("tiles", [])
    return {str((folder.parent.parent / t["file"]).resolve()): t for t in tiles}


def _counts_dict(c: MatchCounts) -> dict:
    return {"tp": c.tp, "fp": c.fp, "fn": c.fn, "precision": round(c.precision, 3), "recall": round(c.recall, 3),
            "f1": round(c.f1, 3)}


def evaluate_tiles(model: Path, data: str | Path, split: str = "test", threads: int = 2,
                   confs: tuple[float, ...] = (0.25,)) -> dict:
    """P/R/F1 per score threshold in ``confs`` (one detector pass at the lowest), overall and by lighting."""
    spec = load_data_yaml(data)
    det = YoloHoleDetector(YoloConfig(model=model, threads=threads, conf_threshold=min(confs)))
    fx = None
    try:
        from runtime.stages.holes.geometry import expected_hole_radius_px
        from sim import SimCamera

        fx = SimCamera().fx_px
    except ImportError:  # pragma: no cover
        pass
    groups: dict[float, dict[str, MatchCounts]] = {c: {} for c in confs}
    n = 0
    for folder in spec.splits[split]:
        index = _truth_index(folder)
        for f in list_images(folder):
            bgr = cv2.imread(str(f))
            if bgr is None:
                raise InputError(f"{f}: not a readable image")
            rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
            h, w = rgb.shape[:2]
            lab = read_labels(label_path(f), spec.nc)
            truth_radius_px = (lab[:, 3] * w + lab[:, 4] * h) / 4
            truth = Holes.from_circles(np.column_stack([lab[:, 1] * w, lab[:, 2] * h, truth_radius_px]))
            info = index.get(str(f.resolve()), {})
            radius = expected_hole_radius_px(fx, info["distance_m"]) if fx and info.get("distance_m") else None
            trunk = TrunkMask(np.ones((h, w), bool), (0, 0, w, h), float(w), float(h), 1.0)
            found = det(rgb, trunk, radius)
            for c in confs:
                counts = match_holes(found[found.score >= c], truth).counts
                for g in ("all", info.get("lighting")):
                    if g:
                        groups[c][g] = groups[c].get(g, MatchCounts()) + counts
            n += 1
    return {"tiles": n, "split": split, "by_conf": {str(c): {g: _counts_dict(v) for g, v in groups[c].items()}
                                                   for c in confs}}


def frame_latency(model: Path, frames: int = 3, threads: int = 2, seed: int = 700000) -> dict:
    """Median ms per full-resolution sim frame, tiled over the true trunk (after one warm-up call)."""
    from runtime.stages.holes.geometry import expected_hole_radius_px
    from sim import random_frame

    det = YoloHoleDetector(YoloConfig(model=model, threads=threads))
    times, tiles = [], []
    for i in range(frames):
        f = random_frame(seed + i)
        ys, xs = np.nonzero(f.trunk_mask)
        trunk = TrunkMask(f.trunk_mask, (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1),
                          float(f.trunk_width_px), float(f.trunk_height_px), float(f.trunk_mask.mean()))
        r = expected_hole_radius_px(f.camera.fx_px, f.distance_m)
        if i == 0:
            det(f.rgb, trunk, r)
        t0 = time.perf_counter()
        _, steps = det.run(f.rgb, trunk, r)
        times.append((time.perf_counter() - t0) * 1e3)
        tiles.append(steps.n_tiles)
    return {"frames": frames, "frame_hw": list(f.rgb.shape[:2]), "ms_median": round(statistics.median(times), 1),
            "ms_all": [round(t, 1) for t in times], "tiles_median": statistics.median(tiles), "threads": threads}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", type=Path, required=True)
    p.add_argument("--data", default=None)
    p.add_argument("--split", default="test")
    p.add_argument("--conf", type=float, nargs="+", default=[0.25], help="score thresholds to report")
    p.add_argument("--frames", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    out: dict[str, object] = {"model": str(args.model)}
    if args.data:
        out["accuracy"] = evaluate_tiles(args.model, args.data, args.split, args.threads, tuple(args.conf))
    if args.frames:
        out["latency"] = frame_latency(args.model, args.frames, args.threads)
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
