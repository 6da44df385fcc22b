"""``barkscan sim``: generate campaigns and training datasets.

    barkscan sim campaign --trees 12 --frames 6 --seed 1 --out DIR [--format bayer|rgb] [--scale S]
    barkscan sim dataset --kind segmentation|holes --count N --out DIR [--seed S]

Bad arguments give one line on stderr and exit status 2 (sim imports nothing of the runtime).
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
from pathlib import Path

log = logging.getLogger(__name__)


def _count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def _float_within(lo: float, hi: float):
    """An argparse type: a number within [lo, hi]."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"must be within {lo:g}..{hi:g}, got {value}")
        return value

    return parse


_scale = _float_within(0.05, 1.0)
_fraction = _float_within(0.0, 1.0)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="sim_command", metavar="WHAT")
    sub.required = True
    c = sub.add_parser("campaign", help="a flight's worth of frames: one folder per tree, truth apart",
                       description="Render a campaign: OUT/tree_NN/frame_NNN.png + frames.csv, OUT/truth/.")
    c.add_argument("--trees", type=_count, default=12, help="number of trees (default 12)")
    c.add_argument("--frames", type=_count, default=6, help="frames per tree (default 6)")
    c.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    c.add_argument("--out", type=Path, required=True, help="output folder")
    c.add_argument("--format", choices=("bayer", "rgb"), default="bayer", help="BayerRG8 raw (default) or RGB8")
    c.add_argument("--scale", type=_scale, default=1.0, help="image scale, 1 = full 2048x2448 (default 1)")
    c.add_argument("--infested-fraction", type=_fraction, default=0.4, help="share of infested trees (default 0.4)")
    d = sub.add_parser("dataset", help="a training dataset: COCO trunk segmentation or YOLO holes",
                       description="Render a training dataset with exact labels.")
    d.add_argument("--kind", choices=("segmentation", "holes"), required=True)
    d.add_argument("--count", type=_count, required=True, help="images (segmentation) or tiles (holes)")
    d.add_argument("--out", type=Path, required=True, help="output folder")
    d.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    d.add_argument("--scale", type=_scale, default=0.25, help="segmentation image scale (default 0.25)")
    d.add_argument("--tile-px", type=int, default=640, help="hole tile size in pixels (default 640)")


def _error(message: str) -> int:
    print(f"barkscan sim: error: {message}", file=sys.stderr)
    return 2


def _check_out(out: Path) -> str | None:
    """None when ``out`` is (or can be made) a writable folder, else why not."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        return f"cannot create output folder {out}: {err.strerror or err}"
    if not out.is_dir():
        return f"output path {out} is not a folder"
    if not os.access(out, os.W_OK | os.X_OK):
        return f"output folder {out} is not writable"
    return None


def run(args: argparse.Namespace) -> int:
    problem = _check_out(args.out)
    if problem:
        return _error(problem)
    import sim  # heavy-ish (OpenCV) only when chosen

    t0 = time.perf_counter()
    try:
        if args.sim_command == "campaign":
            pixel_format = "BayerRG8" if args.format == "bayer" else "RGB8"
            sim.write_campaign(args.out, args.trees, args.frames, args.seed, pixel_format=pixel_format,
                               scale=args.scale, infested_fraction=args.infested_fraction)
            log.info("campaign of %d trees x %d frames in %s (%.1f s)", args.trees, args.frames, args.out,
                     time.perf_counter() - t0)
        elif args.kind == "segmentation":
            sim.write_segmentation_dataset(args.out, args.count, args.seed, scale=args.scale)
            log.info("segmentation dataset of %d images in %s (%.1f s)", args.count, args.out, time.perf_counter() - t0)
        else:
            sim.write_hole_dataset(args.out, args.count, args.seed, tile_px=args.tile_px)
            log.info("hole dataset of %d tiles in %s (%.1f s)", args.count, args.out, time.perf_counter() - t0)
    except ValueError as err:
        return _error(str(err))
    except OSError as err:
        return _error(f"writing to {args.out} failed: {err.strerror or err}")
    return 0
