"""Seconds per full-resolution (5 MP) frame on one core.

    OMP_NUM_THREADS=1 python -m sim.timing [--frames 10] [--scale 1.0] [--families MIX]

Prints the median wall time (time.perf_counter) and the median CPU time of this process
(time.process_time): on a shared machine the second is the honest one-core number.
The bark tiles are built first (once per process, ~1 s each) and not counted. ``--families``
times frames drawn from a family mix (``sim.families``), e.g. ``bark=scan`` or ``all``.
"""

from __future__ import annotations

import argparse
import os
import time

import cv2
import numpy as np

from .barks import FAMILY_VARIANTS, family_tile_levels
from .camera import LIGHTINGS
from .families import FamilyMix
from .render import random_frame
from .scans import scan_tile_levels
from .textures import BARK_VARIANTS, bark_tile_levels


def measure(frames: int = 10, scale: float = 1.0, families: FamilyMix | None = None) -> tuple[float, float]:
    cv2.setNumThreads(1)
    for v in range(BARK_VARIANTS):
        bark_tile_levels(v)
    if families is not None:
        for fam in families.bark:
            if fam == "scan":
                for name in families.textures:
                    scan_tile_levels(name)
            elif fam != "plates":
                for v in range(FAMILY_VARIANTS):
                    family_tile_levels(fam, v)
    random_frame(10_000, scale=scale, families=families)  # warm caches (noise field, photo)
    wall, cpu = [], []
    for i in range(frames):
        t, c = time.perf_counter(), time.process_time()
        random_frame(i, lighting=LIGHTINGS[i % len(LIGHTINGS)], scale=scale, families=families)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return float(np.median(wall)), float(np.median(cpu))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="seconds per simulated frame on one core")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--families", type=FamilyMix.parse, default=None, metavar="MIX",
                        help="draw the frames from this family mix (default: the classic look)")
    args = parser.parse_args(argv)
    wall, cpu = measure(args.frames, args.scale, args.families)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    mix = f", families {args.families}" if args.families is not None else ""
    print(f"{args.frames} frames at scale {args.scale}{mix}: median {wall:.3f} s wall, {cpu:.3f} s CPU "
          f"(load average {load:.1f} on {os.cpu_count()} cores)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
