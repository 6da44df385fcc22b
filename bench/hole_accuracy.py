"""Hole-level accuracy of every hole detector on held-out sim frames (thesis table 4.2 layout).

    python -m bench.hole_accuracy --count 25 --seed 500000 [--threads 1] [--json out.json]

Frame ``i`` is ``sim.random_frame(seed + i)`` at full resolution, with lighting
``LIGHTINGS[i % 5]`` and every third frame a healthy tree (the rest infested), so each lighting
gets its share and precision is also judged on trees that have no holes at all. The detectors get
the TRUE trunk mask and the true distance (hole radius from physics), so this measures the hole
detector alone. Matching: ``offline.evaluate`` (one-to-one, greedy by score, a detection
matches a true hole when its centre lies within max(r_true, 3 px)).

Held out: the MSER defaults were tuned on seeds 900000..900039 (the same plan, ``--seed 900000
--count 40``); keep the test seeds (default 500000..) away from any seed used for tuning or
training. Timings are of the detector call alone (median over frames of the median of
``--repeats`` calls); on a shared machine they move with its load, so compare detectors within one
run.

``DETECTORS`` maps a name to a factory ``(threads) -> detector``; a detector is called as
``detector(rgb, trunk, hole_radius_px) -> Holes``.
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from offline.evaluate import DEFAULT_TOLERANCE_PX, MatchCounts, aggregate, match_holes
from runtime.records import Holes, TrunkMask
from runtime.stages.holes.fusion import FusionConfig, FusionHoleDetector
from runtime.stages.holes.geometry import expected_hole_radius_px
from runtime.stages.holes.mser import MserConfig, MserHoleDetector
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector

log = logging.getLogger(__name__)

Detector = Callable[[np.ndarray, TrunkMask, "float | None"], Holes]

YOLO_MODEL = Path(__file__).resolve().parent.parent / "models" / "holes-yolov7-tiny.onnx"
DETECTORS: dict[str, Callable[[int, Path], Detector]] = {  # (threads, YOLOv7 model) -> detector
    "MSER": lambda threads, model: MserHoleDetector(MserConfig(threads=threads)),
    "YOLOv7": lambda threads, model: YoloHoleDetector(YoloConfig(model=model, threads=threads)),
    "YOLOv7+MSER": lambda threads, model: FusionHoleDetector(YoloConfig(model=model, threads=threads),
                                                             FusionConfig(yolov7_model=None),  # runs --yolo-model
                                                             MserHoleDetector(MserConfig(threads=threads))),
}

DEFAULT_SEED = 500000
TUNING_SEEDS = range(900000, 900040)


@dataclass(frozen=True)
class TestFrame:
    seed: int
    rgb: np.ndarray
    trunk: TrunkMask
    truth: Holes
    lighting: str
    state: str
    hole_radius_px: float  # from physics: 0.5 * 2.5 mm * fx / distance


def trunk_from_mask(mask: np.ndarray, width_px: float, height_px: float) -> TrunkMask:
    ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if len(xs) == 0:
        return TrunkMask(mask, (0, 0, 0, 0), 0.0, 0.0, 0.0)
    bbox = (int(xs[0]), int(ys[0]), int(xs[-1]) + 1, int(ys[-1]) + 1)
    return TrunkMask(mask, bbox, float(width_px), float(height_px), float(mask.mean()))


def frame_plan(seed: int, count: int) -> list[tuple[int, str, str]]:
    """(frame seed, lighting, tree state) of each test frame."""
    from sim import LIGHTINGS

    return [(seed + i, LIGHTINGS[i % len(LIGHTINGS)], "healthy" if i % 3 == 2 else "infested") for i in range(count)]


def render(seed: int, lighting: str, state: str) -> TestFrame:
    from sim import random_frame

    f = random_frame(seed, state=state, lighting=lighting)
    trunk = trunk_from_mask(f.trunk_mask, f.trunk_width_px, f.trunk_height_px)
    r = expected_hole_radius_px(f.camera.fx_px, f.distance_m)
    return TestFrame(seed, f.rgb, trunk, Holes.from_circles(f.holes, "truth"), f.lighting, f.tree.state, r)


def load_frames(seed: int, count: int, cache: Path | None = None) -> list[TestFrame]:
    """Render the test frames (or read them from ``cache``, a folder of .npz per frame)."""
    frames = []
    for s, lighting, state in frame_plan(seed, count):
        path = cache / f"frame_{s}_{lighting}_{state}.npz" if cache else None
        if path is not None and path.exists():
            z = np.load(path)
            mask = z["mask"]
            frames.append(TestFrame(
                s, z["rgb"], trunk_from_mask(mask, float(z["width_px"]), float(z["height_px"])),
                Holes.from_circles(z["holes"], "truth"), str(z["lighting"]), str(z["state"]),
                float(z["hole_radius_px"]),
            ))
            continue
        t0 = time.perf_counter()
        f = render(s, lighting, state)
        log.info("rendered frame %d (%s, %s) in %.1f s", s, lighting, state, time.perf_counter() - t0)
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            np.savez(path, rgb=f.rgb, mask=f.trunk.mask, holes=f.truth.circles, lighting=f.lighting, state=f.state,
                     hole_radius_px=f.hole_radius_px, width_px=f.trunk.width_px, height_px=f.trunk.height_px)
        frames.append(f)
    return frames


@dataclass(frozen=True)
class DetectorResult:
    name: str
    by_lighting: dict[str, MatchCounts]
    ms_median: float
    fp_per_healthy_frame: float
    frames: list[dict]


def run_detector(
    name: str, detector: Detector, frames: list[TestFrame], tolerance_px: float, repeats: int = 1
) -> DetectorResult:
    per_frame, rows, times, healthy_fp = [], [], [], []
    for f in frames:
        calls = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            found = detector(f.rgb, f.trunk, f.hole_radius_px)
            calls.append((time.perf_counter() - t0) * 1000)
        times.append(statistics.median(calls))
        counts = match_holes(found, f.truth, tolerance_px).counts
        per_frame.append((f.lighting, counts))
        if f.state == "healthy":
            healthy_fp.append(counts.fp)
        rows.append({"seed": f.seed, "lighting": f.lighting, "state": f.state, "holes": len(f.truth),
                     "detected": len(found), "tp": counts.tp, "fp": counts.fp, "fn": counts.fn,
                     "hole_radius_px": round(f.hole_radius_px, 2), "ms": round(times[-1], 1)})
    fp_h = statistics.mean(healthy_fp) if healthy_fp else float("nan")
    return DetectorResult(name, aggregate(per_frame), statistics.median(times), fp_h, rows)


def markdown(results: list[DetectorResult], frames: list[TestFrame], threads: int) -> str:
    names = [r.name for r in results]
    out = [f"Hole detection on {len(frames)} sim test frames ({sum(len(f.truth) for f in frames)} true holes, "
           f"{sum(f.state == 'healthy' for f in frames)} healthy), true trunk mask, {threads} thread(s)", ""]
    out += ["| Metric | " + " | ".join(names) + " |", "| --- |" + " --- |" * len(names)]
    for label, key in (("Precision", "precision"), ("Recall", "recall"), ("F1 score", "f1")):
        out.append(f"| {label} | " + " | ".join(f"{getattr(r.by_lighting['all'], key):.2f}" for r in results) + " |")
    out.append("| FP per healthy frame | " + " | ".join(f"{r.fp_per_healthy_frame:.2f}" for r in results) + " |")
    out.append("| ms per frame (median) | " + " | ".join(f"{r.ms_median:.0f}" for r in results) + " |")
    out += ["", "By lighting (P / R / F1):", ""]
    out += ["| Lighting | frames | holes | " + " | ".join(names) + " |", "| --- | --- | --- |" + " --- |" * len(names)]
    groups = sorted({f.lighting for f in frames})
    for g in groups:
        n = sum(f.lighting == g for f in frames)
        holes = sum(len(f.truth) for f in frames if f.lighting == g)
        cells = []
        for r in results:
            c = r.by_lighting.get(g, MatchCounts())
            cells.append(f"{c.precision:.2f} / {c.recall:.2f} / {c.f1:.2f}")
        out.append(f"| {g} | {n} | {holes} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.hole_accuracy", description=__doc__.split("\n\n")[0])
    p.add_argument("--count", type=int, default=25, help="number of test frames (default 25)")
    p.add_argument("--seed", type=int, default=DEFAULT_SEED, help=f"first frame seed (default {DEFAULT_SEED})")
    p.add_argument("--threads", type=int, default=1, help="OpenCV and detector threads (default 1)")
    p.add_argument("--detectors", default=",".join(DETECTORS), help=f"comma-separated, from {', '.join(DETECTORS)}")
    p.add_argument("--tolerance-px", type=float, default=DEFAULT_TOLERANCE_PX, help="matching floor in px (default 3)")
    p.add_argument("--repeats", type=int, default=3, help="detector calls per frame, for the median time (default 3)")
    p.add_argument("--cache", type=Path, help="folder to keep rendered frames in (.npz), reused on the next run")
    p.add_argument("--json", type=Path, help="also write the results to this JSON file")
    p.add_argument("--yolo-model", type=Path, default=YOLO_MODEL,
                   help="YOLOv7 hole model to score, e.g. a retrained candidate (default: the shipped one)")
    args = p.parse_args(argv)
    if args.count < 1 or args.threads < 1 or args.repeats < 1:
        p.error("--count, --threads and --repeats must be >= 1")
    unknown = [d for d in args.detectors.split(",") if d not in DETECTORS]
    if unknown:
        p.error(f"unknown detector {unknown[0]!r}; known: {', '.join(DETECTORS)}")
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    cv2.setNumThreads(args.threads)
    frames = load_frames(args.seed, args.count, args.cache)
    if not args.yolo_model.is_file() and any(d.startswith("YOLOv7") for d in args.detectors.split(",")):
        p.error(f"--yolo-model {args.yolo_model}: no such file")
    results = [run_detector(n, DETECTORS[n](args.threads, args.yolo_model), frames, args.tolerance_px, args.repeats)
               for n in args.detectors.split(",")]
    print(markdown(results, frames, args.threads))
    if args.json:
        args.json.write_text(json.dumps({
            "seed": args.seed, "count": args.count, "threads": args.threads, "tolerance_px": args.tolerance_px,
            "yolo_model": str(args.yolo_model),
            "detectors": {r.name: {
                "ms_median": r.ms_median, "fp_per_healthy_frame": r.fp_per_healthy_frame,
                "by_lighting": {g: {"tp": c.tp, "fp": c.fp, "fn": c.fn, "precision": c.precision, "recall": c.recall,
                                    "f1": c.f1} for g, c in r.by_lighting.items()},
                "frames": r.frames} for r in results},
        }, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
