"""Seconds per full-resolution (5 MP) frame on one core.

    OMP_NUM_THREADS=1 python -m sim.timing [--frames 10] [--scale 1.0]

Prints the median wall time (time.perf_counter) and the median CPU time of this process
(time.process_time): on a shared machine the second is the honest one-core number.
The bark tiles are built first (once per process, ~1 s each) and not counted.
"""

from __future__ import annotations

import argparse
import os
import time

import cv2
import numpy as np

from .camera import LIGHTINGS
from .render import random_frame
from .textures import BARK_VARIANTS, bark_tile_levels


def measure(frames: int = 10, scale: float = 1.0) -> tuple[float, float]:
    cv2.setNumThreads(1)
    for v in range(BARK_VARIANTS):
        bark_tile_levels(v)
    random_frame(10_000, scale=scale)  # warm caches (noise field)
    wall, cpu = [], []
    for i in range(frames):
        t, c = time.perf_counter(), time.process_time()
        random_frame(i, lighting=LIGHTINGS[i % len(LIGHTINGS)], scale=scale)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return float(np.median(wall)), float(np.median(cpu))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="seconds per simulated frame on one core")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--scale", type=float, default=1.0)
    args = parser.parse_args(argv)
    wall, cpu = measure(args.frames, args.scale)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"{args.frames} frames at scale {args.scale}: median {wall:.3f} s wall, {cpu:.3f} s CPU "
          f"(load average {load:.1f} on {os.cpu_count()} cores)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
