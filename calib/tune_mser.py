"""Tune the MSER hole detector's thresholds on sim tuning frames (coordinate descent).

    python -m calib.tune_mser [--seed 900000] [--count 40] [--cache DIR] [--workers 2] [--out FILE]

Frames are ``bench.hole_accuracy``'s plan (``sim.random_frame(seed + i)``, lighting
``LIGHTINGS[i % 5]``, every third tree healthy) with the true trunk mask and distance, so only
the hole detector is tuned. The objective is hole F1 minus ``--fp-penalty`` x the false holes per
healthy frame: a healthy tree's false holes are what turns it "unknown" or "infested" at tree
level, so F1 alone (which counts them like any other false positive) is not enough.

Keep the seeds away from the bench's test seeds (500000..) and from every training and
calibration seed. Each step tries every listed value of one parameter with the others fixed,
keeps the best, and sweeps again until a sweep changes nothing (or ``--sweeps``). Prints each
improvement and, at the end, the config as YAML (the ``holes.mser`` section).
"""

from __future__ import annotations

import argparse
import logging
import math
import multiprocessing as mp
import sys
from dataclasses import asdict
from pathlib import Path

import yaml

from bench.hole_accuracy import TUNING_SEEDS, TestFrame, load_frames, run_detector
from offline.evaluate import DEFAULT_TOLERANCE_PX
from runtime.stages.holes.mser import MserConfig, MserHoleDetector

log = logging.getLogger(__name__)

# the values each parameter may take (the current default is added when missing)
GRID: dict[str, list] = {
    "target_radius_px": [2.5, 3.0, 3.5, 4.0],
    "circularity_supersample": [1, 2, 4],
    "circularity_min": [0.3, 0.35, 0.4, 0.45, 0.5, 0.55],
    "dark_reference": ["trunk", "ring"],
    "dark_ratio": [0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7],
    "ring_contrast_min": [10.0, 14.0, 17.0, 20.0, 24.0, 28.0],
    "ring_inflation_px": [1.5, 2.0, 2.5, 3.0],
    "min_score": [0.2, 0.3, 0.35, 0.4, 0.45, 0.5],
    "isolation_level": [0.2, 0.3, 0.4, 0.5],
    "isolation_extent_max": [1.1, 1.3, 1.5, 1.8, 2.2, 100.0],
    "delta": [2, 3, 4, 6],
    "max_variation": [0.25, 0.5, 0.75, 1.0],
    "hist_intersection_max": [0.02, 0.05, 0.1, 0.2],
    "clahe_clip_limit": [0.0, 0.8, 1.5, 2.5],
}

_FRAMES: list[TestFrame] = []


def score(cfg: MserConfig, fp_penalty: float) -> tuple[float, float, float]:
    """(objective, F1, false holes per healthy frame) of ``cfg`` on the loaded frames."""
    r = run_detector("MSER", MserHoleDetector(cfg), _FRAMES, DEFAULT_TOLERANCE_PX, 1)
    f1 = r.by_lighting["all"].f1
    fp = 0.0 if math.isnan(r.fp_per_healthy_frame) else r.fp_per_healthy_frame  # NaN: no healthy frame
    return f1 - fp_penalty * fp, f1, fp


def _score_job(job: tuple[dict, float]) -> tuple[float, float, float]:
    changes, penalty = job
    return score(MserConfig(**changes), penalty)


def tune(start: MserConfig, fp_penalty: float, workers: int, sweeps: int, grid: dict[str, list]) -> MserConfig:
    base = {k: v for k, v in asdict(start).items() if k != "threads"}
    with mp.get_context("fork").Pool(workers) as pool:
        best, f1, fp = pool.map(_score_job, [(base, fp_penalty)])[0]
        log.info("start: objective %.4f (F1 %.3f, %.2f false holes per healthy frame)", best, f1, fp)
        for sweep in range(sweeps):
            changed = False
            for name, values in grid.items():
                values = sorted(set(values) | {base[name]}, key=lambda v: (isinstance(v, str), v))
                trials = [dict(base, **{name: v}) for v in values if v != base[name]]
                trials = [t for t in trials if _valid(t)]
                results = pool.map(_score_job, [(t, fp_penalty) for t in trials])
                for t, (obj, f1, fp) in zip(trials, results):
                    if obj > best + 1e-4:
                        best, base, changed = obj, t, True
                        log.info("sweep %d: %s = %r -> objective %.4f (F1 %.3f, %.2f fp/healthy frame)",
                                 sweep + 1, name, t[name], obj, f1, fp)
            if not changed:
                break
    return MserConfig(**base)


def _valid(changes: dict) -> bool:
    try:
        MserConfig(**changes)
        return True
    except ValueError:
        return False


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m calib.tune_mser", description=__doc__.split("\n\n")[0])
    p.add_argument("--seed", type=int, default=TUNING_SEEDS.start,
                   help=f"first frame seed (default {TUNING_SEEDS.start})")
    p.add_argument("--count", type=int, default=len(TUNING_SEEDS), help=f"frames (default {len(TUNING_SEEDS)})")
    p.add_argument("--cache", type=Path, help="folder of rendered frames (.npz), as bench.hole_accuracy --cache")
    p.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    p.add_argument("--sweeps", type=int, default=4, help="at most this many sweeps (default 4)")
    p.add_argument("--fp-penalty", type=float, default=0.02,
                   help="objective = F1 - this x false holes per healthy frame")
    p.add_argument("--out", type=Path, help="also write the tuned holes.mser section here (YAML)")
    args = p.parse_args(argv)
    if args.count < 1 or args.workers < 1 or args.sweeps < 1:
        p.error("--count, --workers and --sweeps must be >= 1")
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    import cv2

    cv2.setNumThreads(1)
    _FRAMES[:] = load_frames(args.seed, args.count, args.cache)
    cfg = tune(MserConfig(), args.fp_penalty, args.workers, args.sweeps, GRID)
    changed = {k: v for k, v in asdict(cfg).items() if getattr(MserConfig(), k) != v}
    text = yaml.safe_dump({"holes": {"mser": changed}}, sort_keys=False)
    print(text, end="")
    if args.out:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
