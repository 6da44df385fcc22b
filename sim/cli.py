"""``barkscan sim``: generate campaigns and training datasets.

    barkscan sim campaign --trees 12 --frames 6 --seed 1 --out DIR [--format bayer|rgb] [--scale S]
                          [--families MIX]
    barkscan sim dataset --kind segmentation|holes --count N --out DIR [--seed S]
                         [--lightings direct_sun,dappled] [--healthy-fraction F] [--tiles-per-render N]
                         [--families MIX] [--hole-px X] [--label-min-contrast C] [--distance-m LO,HI]

MIX is a ``sim.families.FamilyMix`` in text form, e.g. ``all``, ``classic`` (the default: today's
look) or ``bark=plates,flakes;background=all;lighting=-dappled`` (``-x``: all but x).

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


def _at_least_one(text: str) -> int:
    value = _count(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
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


def _lightings(text: str) -> tuple[str, ...]:
    from sim.camera import LIGHTINGS

    names = tuple(name.strip() for name in text.split(",") if name.strip())
    unknown = [name for name in names if name not in LIGHTINGS]
    if not names or unknown:
        raise argparse.ArgumentTypeError(f"expected some of {','.join(LIGHTINGS)}, got {text!r}")
    return names


def _families(text: str):
    from sim.families import FamilyMix

    try:
        return FamilyMix.parse(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


_FAMILIES_HELP = ("appearance families to draw from: classic (default, today's look), all, or e.g. "
                  "'bark=plates,flakes;background=all;lighting=-dappled;jitter=on;textures=train'")
_scale = _float_within(0.05, 1.0)
_fraction = _float_within(0.0, 1.0)


def _distance_range(text: str) -> tuple[float, float]:
    """``LO,HI`` in metres, checked by ``sim.datasets.hole_distance_range`` (0.3 <= LO < HI <= 20)."""
    from sim.datasets import hole_distance_range

    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError(text)
        return hole_distance_range(None, (float(parts[0]), float(parts[1])))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LO,HI in metres with 0.3 <= LO < HI <= 20, got {text!r}") from None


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
    c.add_argument("--families", type=_families, default="classic", metavar="MIX", help=_FAMILIES_HELP)
    d = sub.add_parser("dataset", help="a training dataset: COCO trunk segmentation or YOLO holes",
                       description="Render a training dataset with exact labels.")
    d.add_argument("--kind", choices=("segmentation", "holes"), required=True)
    d.add_argument("--count", type=_count, required=True, help="images (segmentation) or tiles (holes)")
    d.add_argument("--out", type=Path, required=True, help="output folder")
    d.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    d.add_argument("--scale", type=_scale, default=0.25, help="segmentation image scale (default 0.25)")
    d.add_argument("--tile-px", type=int, default=640, help="hole tile size in pixels (default 640)")
    d.add_argument("--lightings", type=_lightings, default=None,
                   help="holes: comma-separated lightings to render (default all five)")
    d.add_argument("--healthy-fraction", type=_fraction, default=0.3,
                   help="holes: share of healthy trees, the hard negatives (default 0.3)")
    d.add_argument("--tiles-per-render", type=_at_least_one, default=16,
                   help="holes: at most this many tiles from one render (default 16)")
    d.add_argument("--families", type=_families, default="classic", metavar="MIX", help=_FAMILIES_HELP)
    d.add_argument("--hole-px", type=_float_within(1.0, 64.0), default=None, metavar="X",
                   help="holes: resize each render (INTER_AREA) so a 2.5 mm hole is X px across before tiling")
    d.add_argument("--label-min-contrast", type=_float_within(0.01, 20.0), default=None, metavar="C",
                   help="holes: label only holes at least C visible (pit below the bark around it in units "
                        "of its variation, sim/visibility.py; 1 = visible): hidden pits are bark to a detector")
    d.add_argument("--distance-m", type=_distance_range, default=None, metavar="LO,HI",
                   help="holes: camera-to-bark distances of the renders in m (default 1.1,2.9; with --hole-px "
                        "1,4, the runtime's envelope)")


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


class _TreeProgress(logging.Handler):
    """A tqdm bar over a campaign's trees (quiet when stderr is not a terminal: ``disable=None``),
    advanced by the one ``tree ...`` record ``sim.campaign.write_campaign`` logs per tree written;
    the log's lines go through tqdm meanwhile, so they print above the bar, not through it."""

    def __init__(self, trees: int):
        super().__init__(logging.INFO)
        from tqdm import tqdm
        from tqdm.contrib.logging import logging_redirect_tqdm

        self.bar = tqdm(total=trees, desc="campaign trees", unit="tree", disable=None)
        self._redirect = logging_redirect_tqdm()

    def emit(self, record: logging.LogRecord) -> None:
        if isinstance(record.msg, str) and record.msg.startswith("tree "):
            self.bar.update(1)

    def __enter__(self) -> "_TreeProgress":
        self._redirect.__enter__()
        logging.getLogger("sim.campaign").addHandler(self)
        return self

    def __exit__(self, *exc: object) -> None:
        logging.getLogger("sim.campaign").removeHandler(self)
        self.bar.close()
        self._redirect.__exit__(None, None, None)


def run(args: argparse.Namespace) -> int:
    problem = _check_out(args.out)
    if problem:
        return _error(problem)
    import sim  # heavy-ish (OpenCV) only when chosen

    t0 = time.perf_counter()
    try:
        if args.sim_command == "campaign":
            pixel_format = "BayerRG8" if args.format == "bayer" else "RGB8"
            with _TreeProgress(args.trees):
                sim.write_campaign(args.out, args.trees, args.frames, args.seed, pixel_format=pixel_format,
                                   scale=args.scale, infested_fraction=args.infested_fraction,
                                   families=args.families)
            log.info("campaign of %d trees x %d frames in %s (%.1f s)", args.trees, args.frames, args.out,
                     time.perf_counter() - t0)
        elif args.kind == "segmentation":
            for flag, value in (("--hole-px", args.hole_px), ("--label-min-contrast", args.label_min_contrast),
                                ("--distance-m", args.distance_m)):
                if value is not None:
                    return _error(f"{flag} is for --kind holes only")
            sim.write_segmentation_dataset(args.out, args.count, args.seed, scale=args.scale, families=args.families)
            log.info("segmentation dataset of %d images in %s (%.1f s)", args.count, args.out, time.perf_counter() - t0)
        else:
            sim.write_hole_dataset(args.out, args.count, args.seed, tile_px=args.tile_px,
                                   lightings=args.lightings or sim.LIGHTINGS,
                                   healthy_fraction=args.healthy_fraction, tiles_per_render=args.tiles_per_render,
                                   families=args.families, hole_px=args.hole_px,
                                   label_min_contrast=args.label_min_contrast, distance_m=args.distance_m)
            log.info("hole dataset of %d tiles in %s (%.1f s)", args.count, args.out, time.perf_counter() - t0)
    except ValueError as err:
        return _error(str(err))
    except OSError as err:
        return _error(f"writing to {args.out} failed: {err.strerror or err}")
    return 0
