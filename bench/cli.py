"""``barkscan bench``: per-stage speed, memory and start-up of each configuration on 2 cores.

    barkscan bench --out out/bench                  # the full bench (make bench): 32 frames over the envelope
    barkscan bench --quick --out /tmp/b             # 4 frames (one per distance band) at 1/2 size (tests)
    barkscan bench --compare out/bench/old.json     # also print the change per row

Writes ``OUT/bench.json`` and ``OUT/bench.md``; per-configuration logs and stores in ``OUT/work``.
The campaign (frames over the flight envelope, ``bench.envelope``: per distance band 1-1.75,
1.75-2.5, 2.5-3.25, 3.25-4 m, every lighting and trunk diameter of the sim) and the stand-in models
are generated once into ``--cache`` (default ``out/bench-cache``). Exit status 1 when a
configuration failed to run (skipped ones, e.g. a model that is not shipped or torch not
installed, are reported, not failures). The per-band table (wall and CPU ms, tiles, m2 of bark
per second, hole P / R / F1 at the counting cut, ratios against the thesis-style baseline) leads
``bench.md``.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
from pathlib import Path

from runtime.errors import InputError

log = logging.getLogger(__name__)

# the names of bench.speed.CONFIGS (repeated here: parsing the command line must not import it)
CONFIG_NAMES = ("mser", "yolov7-fp32", "yolov7-int8", "yolov7-p3", "yolov7-p3-int8", "fusion", "deeplabv3-ort",
                "thesis-torch", "mser-torch", "yolov7-torch")


QUICK_SCALE = 0.5  # --quick renders at half size: holes stay >= 1 px to 4 m, so every band is usable


def _positive(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {v}")
    return v


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, default=Path("out/bench"), help="folder for bench.json, bench.md, work/")
    p.add_argument("--cache", type=Path, default=None,
                   help="folder for the generated campaign and stand-in models (default out/bench-cache)")
    p.add_argument("--frames", type=_positive, default=None,
                   help="frames over the envelope, rounded up to whole trees of one frame per band (default 32; "
                        "--quick 4)")
    p.add_argument("--repeats", type=_positive, default=None,
                   help="passes over the frames per configuration, within --budget-s (default 3; --tiny 1)")
    p.add_argument("--budget-s", type=float, default=None,
                   help="time per configuration after which no new pass starts (default 90; at least one pass)")
    p.add_argument("--seed", type=int, default=7, help="seed of the sim campaign")
    p.add_argument("--threads", type=_positive, default=2, help="cores to pin to (default 2, the companion computer)")
    p.add_argument("--only", default="", help=f"comma-separated configurations ({', '.join(CONFIG_NAMES)})")
    p.add_argument("--quick", "--tiny", dest="tiny", action="store_true",
                   help="4 frames (one per band) at 1/2 size, 1 pass, tiny stand-in models (tests)")
    p.add_argument("--compare", type=Path, default=None, metavar="OLD.json", help="print the change against OLD.json")
    p.add_argument("--from-json", type=Path, default=None, metavar="RESULT.json",
                   help="run nothing: recompute ratios and targets of an earlier result and write its tables to --out")


def run(args: argparse.Namespace) -> int:
    from .envelope import FRAMES_PER_TREE
    from .speed import Settings, run_bench

    only = tuple(x.strip() for x in args.only.split(",") if x.strip())
    unknown = [x for x in only if x not in CONFIG_NAMES]
    if unknown:
        raise InputError(f"--only: unknown configuration {unknown[0]!r}; choose from {', '.join(CONFIG_NAMES)}")
    old = _read_result(args.compare) if args.compare is not None else None
    if args.from_json is not None:
        from .speed import checks, ratios, roofline

        res = _read_result(args.from_json)
        res["ratios"] = ratios(res["configs"])
        res["roofline"] = roofline(res)
        res["checks"] = checks(res)
        return _write(args, res, old)
    frames = args.frames or (4 if args.tiny else 32)
    per_tree = FRAMES_PER_TREE
    cache = args.cache or (args.out / "cache" if args.tiny else Path("out/bench-cache"))
    settings = Settings(
        out=args.out, cache=cache, trees=math.ceil(frames / per_tree), frames_per_tree=per_tree, seed=args.seed,
        scale=QUICK_SCALE if args.tiny else 1.0, repeats=args.repeats or (1 if args.tiny else 3),
        budget_s=args.budget_s if args.budget_s is not None else (5.0 if args.tiny else 90.0), threads=args.threads,
        only=only, tiny=args.tiny, gemm_n=512 if args.tiny else 2048,
        extra={"argv": _argv(args)},
    )
    return _write(args, run_bench(settings), old)


def _read_result(path: Path) -> dict:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise InputError(f"{path}: not a readable bench JSON ({err})") from err
    if not isinstance(data, dict) or data.get("format") != "barkscan-bench":
        raise InputError(f"{path}: not a barkscan bench result (format must be 'barkscan-bench')")
    return data


def _write(args: argparse.Namespace, res: dict, old: dict | None) -> int:
    from .report import compare, markdown

    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(res, indent=1) + "\n")
    md = markdown(res)
    (args.out / "bench.md").write_text(md)
    print(md)
    if old is not None:
        text = compare(res, old)
        (args.out / "compare.md").write_text(text)
        print(text)
    failed = [n for n, c in res["configs"].items() if c.get("status") == "failed"]
    for n in failed:
        log.error("configuration %s failed: %s", n, res["configs"][n]["reason"])
    return 1 if failed else 0


def _argv(args: argparse.Namespace) -> list[str]:
    out = ["--out", str(args.out)]
    for flag, value in (("--cache", args.cache), ("--frames", args.frames), ("--repeats", args.repeats),
                        ("--budget-s", args.budget_s), ("--only", args.only or None), ("--compare", args.compare)):
        if value is not None:
            out += [flag, str(value)]
    if args.seed != 7:
        out += ["--seed", str(args.seed)]
    if args.tiny:
        out.append("--quick")
    return out
