"""Before / after of a speed lever of the YOLOv7 hole stage, interleaved on the envelope's frames.

    python -m bench.levers --frames 8 --repeats 3 --variants base,mask,mask-b8 [--json out.json]

One process pinned to 2 cores (as ``bench.worker``). Each frame of the envelope campaign
(``bench.campaign_cache.ensure_envelope``) is debayered and segmented once by the runtime's trunk
model (untimed); then, per repeat, every variant's detector runs on it in a fresh random order,
so that a change of the machine's load falls on all variants alike. Per variant: the median over
frames of wall and process-CPU ms of the detector call, the median per-frame ratio against the
first variant, tiles, whether its detections equal the first variant's (same centres, radii and
scores, bit for bit) and hole P / R / F1 at the counting cut against the sim's truth.

Variants (``VARIANTS``): YoloConfig changes (``mask_tiles``, ``batch``) and ONNX Runtime session
options (the session is reopened with them; the runtime's own options otherwise). ``--model
NAME=ONNX[:CUT]`` adds a variant ``NAME`` that runs another hole model (trunk-mask tiles), scored at
its own counting cut ``CUT`` (its calibration's ``min_hole_score``; default the shipped one's); a
NAME with ``+area`` shrinks its tiles by the box average (``holes.yolov7.downscale: area``), with
``+fit`` its tiles are fitted to the trunk (``holes.yolov7.fit_tiles``, files of dynamic input size),
with ``+ovN`` its tiles overlap by N model px (``holes.yolov7.overlap_px``, default 32), with ``+whPX``
holes are scaled to PX px instead of the model's trained size (``holes.yolov7.working_hole_px``):

    python -m bench.levers --frames 16 --variants mask,p3,p3+area --model p3=out/holes/p3.onnx:0.6 \
        --model p3+area=out/holes/p3.onnx:0.6
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import os
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)

# name -> (YoloConfig changes, session option changes)
VARIANTS: dict[str, tuple[dict, dict]] = {
    "base": ({"mask_tiles": False}, {}),
    "mask": ({"mask_tiles": True}, {}),
    "mask-b1": ({"mask_tiles": True, "batch": 1}, {}),
    "mask-b2": ({"mask_tiles": True, "batch": 2}, {}),
    "mask-b8": ({"mask_tiles": True, "batch": 8}, {}),
    "mask-b16": ({"mask_tiles": True, "batch": 16}, {}),
    "mask-spin": ({"mask_tiles": True}, {"session.intra_op.allow_spinning": "1"}),
    "mask-noarena": ({"mask_tiles": True}, {"enable_cpu_mem_arena": False}),
    "mask-daz": ({"mask_tiles": True}, {"session.set_denormal_as_zero": "1"}),
    "mask-extended": ({"mask_tiles": True}, {"graph_optimization_level": "ORT_ENABLE_EXTENDED"}),
    "mask-1thread": ({"mask_tiles": True}, {"intra_op_num_threads": 1}),
    "mask-area": ({"mask_tiles": True, "downscale": "area"}, {}),
    "mask-par2": ({"mask_tiles": True, "tile_workers": 2}, {}),  # two tiles at once, one ORT thread each
    "mask-seq": ({"mask_tiles": True, "tile_workers": 1}, {}),  # one tile at a time on both ORT threads
}


def _session(path: str, threads: int, changes: dict):
    """An ONNX Runtime session as ``runtime.inference.session.open_session`` opens it, with ``changes``."""
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = int(changes.get("intra_op_num_threads", threads))
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    opts.graph_optimization_level = getattr(ort.GraphOptimizationLevel,
                                            changes.get("graph_optimization_level", "ORT_ENABLE_ALL"))
    opts.enable_cpu_mem_arena = bool(changes.get("enable_cpu_mem_arena", True))
    opts.add_session_config_entry("session.intra_op.allow_spinning",
                                  changes.get("session.intra_op.allow_spinning", "0"))
    for key, value in changes.items():
        if key.startswith("session.") and key != "session.intra_op.allow_spinning":
            opts.add_session_config_entry(key, value)
    opts.log_severity_level = 3
    return ort.InferenceSession(path, sess_options=opts, providers=["CPUExecutionProvider"])


def parse_model(text: str) -> tuple[str, str, float | None]:
    """``NAME=ONNX[:CUT]`` -> (name, path, cut or None)."""
    name, sep, rest = text.partition("=")
    if not sep or not name or not rest:
        raise ValueError(f"--model {text!r}: expected NAME=ONNX or NAME=ONNX:CUT")
    path, cut = rest, None
    head, colon, tail = rest.rpartition(":")
    if colon and head:
        try:
            path, cut = head, float(tail)
        except ValueError:
            path, cut = rest, None  # a ':' of the path itself
    if cut is not None and not 0.0 <= cut <= 1.0:
        raise ValueError(f"--model {text!r}: counting cut {cut} must be within 0-1")
    if name in VARIANTS:
        raise ValueError(f"--model {text!r}: {name!r} is a built-in variant; choose another name")
    model_changes(name)  # an unknown +option is refused here, before anything runs
    return name, path, cut


def _positive_float(text: str) -> bool:
    try:
        return float(text) > 0
    except ValueError:
        return False


def model_changes(name: str) -> dict:
    """The YoloConfig changes a ``--model`` name asks for after its ``+``: ``area`` (downscale),
    ``fit`` (fit_tiles), ``ovN`` (overlap_px N), ``whPX`` (working_hole_px PX: holes scaled to PX
    instead of the model's trained size), e.g. ``p3+area+ov16``, ``p3+fit+wh4.0``."""
    changes: dict = {}
    for part in name.split("+")[1:]:
        if part == "area":
            changes["downscale"] = "area"
        elif part == "fit":
            changes["fit_tiles"] = True
        elif part.startswith("ov") and part[2:].isdigit():
            changes["overlap_px"] = int(part[2:])
        elif part.startswith("wh") and _positive_float(part[2:]):
            changes["working_hole_px"] = float(part[2:])
        else:
            raise ValueError(f"--model {name!r}: unknown option +{part} (known: +area, +fit, +ovN, +whPX)")
    return changes


def make_detector(base_cfg, name: str, threads: int, models: dict | None = None):
    from runtime.stages.holes.yolo import YoloHoleDetector

    if models and name in models:
        return YoloHoleDetector(dataclasses.replace(base_cfg, model=models[name][0], mask_tiles=True,
                                                    **model_changes(name)))
    cfg_changes, sess_changes = VARIANTS[name]
    det = YoloHoleDetector(dataclasses.replace(base_cfg, **cfg_changes))
    if sess_changes:
        det.model = dataclasses.replace(det.model, session=_session(det.model.path, threads, sess_changes))
    return det


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.levers", description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=8, help="envelope frames, spread over the bands (default 8)")
    p.add_argument("--skip", type=int, default=0, help="leave out the first SKIP frames of the band round robin")
    p.add_argument("--campaign-frames", type=int, default=32, help="size of the envelope campaign (default 32)")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--variants", default="base,mask",
                   help=f"comma-separated, the first is the reference; of {', '.join(VARIANTS)}")
    p.add_argument("--cache", type=Path, default=Path("out/bench-cache"))
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--model", action="append", default=[], metavar="NAME=ONNX[:CUT]",
                   help="a variant NAME running another hole model, counted at CUT (repeat)")
    args = p.parse_args(argv)
    try:
        args.models = {n: (path, cut) for n, path, cut in map(parse_model, args.model)}
    except ValueError as err:
        p.error(str(err))
    for name, (path, _) in args.models.items():
        if not Path(path).is_file():
            p.error(f"--model {name}={path}: no such file")
    names = [v.strip() for v in args.variants.split(",") if v.strip()]
    unknown = [v for v in names if v not in VARIANTS and v not in args.models]
    if unknown or not names:
        p.error(f"unknown variant {unknown[0] if unknown else '(none)'}; known: {', '.join([*VARIANTS, *args.models])}")
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, set(sorted(os.sched_getaffinity(0))[: args.threads]))
    import cv2

    cv2.setNumThreads(args.threads)
    res = measure(args, names)
    print(table(res))
    if args.json:
        args.json.write_text(json.dumps(res, indent=1) + "\n")
    return 0


def _frames(args):
    from runtime.config import load_config
    from runtime.edges.frames import open_campaign
    from runtime.intrinsics import for_frame
    from runtime.pipeline import Pipeline
    from runtime.stages.area import expected_hole_radius_px
    from runtime.stages.debayer import to_rgb

    from .campaign_cache import ensure_envelope, load_raw, load_truth_holes

    folder, frames = ensure_envelope(args.cache, args.campaign_frames, args.seed)
    # spread over the bands: frame k of every tree, round robin over the bands
    by_band = [[f for f in frames if f.band == b] for b in range(4)]
    chosen = [by_band[i % 4][i // 4] for i in range(args.skip, min(args.skip + args.frames, len(frames)))]
    cfg = load_config(None)
    pipe = Pipeline.from_config(cfg, detector="mser").with_camera(open_campaign(folder).calibration)
    out = []
    for f in chosen:
        rgb = to_rgb(np.array(load_raw(folder, f)), f.pixel_format)
        intr = for_frame(pipe.intrinsics, rgb.shape[1], rgb.shape[0])
        distance = float(f.distance_m or 0.0)  # the envelope's frames all have one
        trunk = pipe.segmenter(rgb, distance, intr)
        radius = expected_hole_radius_px(distance, intr, cfg.quality.hole_diameter_m)
        out.append((f, rgb, trunk, radius, load_truth_holes(folder, f)))
    return cfg, out


def measure(args, names: list[str]) -> dict:
    from offline.evaluate import MatchCounts, match_holes
    from runtime.records import Holes
    from runtime.stages.diagnosis import load_classifier

    load_start = os.getloadavg()
    cfg, frames = _frames(args)
    cut = float(getattr(load_classifier(cfg.classifier, "yolov7"), "min_hole_score", 0.0) or 0.0)
    models = getattr(args, "models", {})
    cuts = {n: models[n][1] if n in models and models[n][1] is not None else cut for n in names}
    dets = {n: make_detector(cfg.holes.yolov7, n, args.threads, models) for n in names}
    rng = random.Random(args.seed)
    wall: dict[str, list[list[float]]] = {n: [[] for _ in frames] for n in names}
    cpu: dict[str, list[list[float]]] = {n: [[] for _ in frames] for n in names}
    tiles: dict[str, list[int]] = {n: [0] * len(frames) for n in names}
    holes: dict[str, list] = {n: [None] * len(frames) for n in names}
    for i, (f, rgb, trunk, radius, _) in enumerate(frames):
        if trunk.empty:
            continue
        for n in names:  # warm-up: first call of each session at this frame's shapes
            dets[n].run(rgb, trunk, radius)
        for _ in range(args.repeats):
            order = names[:]
            rng.shuffle(order)
            for n in order:
                c0, t0 = time.process_time(), time.perf_counter()
                h, steps = dets[n].run(rgb, trunk, radius)
                wall[n][i].append((time.perf_counter() - t0) * 1e3)
                cpu[n][i].append((time.process_time() - c0) * 1e3)
                tiles[n][i] = steps.n_tiles
                holes[n][i] = h
        log.info("frame %s/%s (%.2f m): %s", f.tree_id, f.frame_id, f.distance_m,
                 ", ".join(f"{n} {statistics.median(wall[n][i]):.0f} ms" for n in names))
    ref = names[0]
    used = [i for i in range(len(frames)) if holes[ref][i] is not None]
    names_used = [f"{frames[i][0].tree_id}/{frames[i][0].frame_id}" for i in used]
    out: dict = {"load": [round(v, 2) for v in load_start], "frames": names_used,
                 "repeats": args.repeats, "counting_cut": cut, "variants": {}}
    for n in names:
        mw = [statistics.median(wall[n][i]) for i in used]
        mc = [statistics.median(cpu[n][i]) for i in used]
        rw = [statistics.median(wall[n][i]) / statistics.median(wall[ref][i]) for i in used]
        rc = [statistics.median(cpu[n][i]) / statistics.median(cpu[ref][i]) for i in used]
        same = all(_same(holes[n][i], holes[ref][i]) for i in used)
        diff = _difference([holes[n][i] for i in used], [holes[ref][i] for i in used], cuts[n], cuts[ref])
        counts = MatchCounts()
        for i in used:
            h = holes[n][i]
            counts = counts + match_holes(h[h.score >= cuts[n]] if len(h) else h,
                                          Holes.from_circles(frames[i][4], "truth")).counts
        out["variants"][n] = {"wall_ms_median": round(statistics.median(mw), 1),
                              "cpu_ms_median": round(statistics.median(mc), 1),
                              "wall_ms_sum": round(sum(mw), 1), "cpu_ms_sum": round(sum(mc), 1),
                              "wall_ratio_median": round(statistics.median(rw), 3),
                              "cpu_ratio_median": round(statistics.median(rc), 3),
                              "tiles_mean": round(float(np.mean([tiles[n][i] for i in used])), 2),
                              "identical_to_ref": same, "vs_ref": diff,
                              "tp": counts.tp, "fp": counts.fp, "fn": counts.fn,
                              "counting_cut": cuts[n], "model": models[n][0] if n in models else None,
                              "f1": round(counts.f1, 4), "precision": round(counts.precision, 4),
                              "recall": round(counts.recall, 4)}
    out["load_end"] = [round(v, 2) for v in os.getloadavg()]
    return out


def _difference(mine: list, refs: list, cut: float, ref_cut: float, within_px: float = 1.0) -> dict:
    """How a variant's detections differ from the reference's, over all frames: detections paired one
    to one (greedy by distance) where their centres lie within ``within_px``; the unpaired ones on
    each side, the largest score difference of a pair, and the pairs (or unpaired detections) on
    different sides of the counting cut, so a "no" in the equality column can be read."""
    paired = only_here = only_ref = flips = 0
    worst = 0.0
    for a, b in zip(mine, refs):
        d = (np.hypot(a.xy_px[:, None, 0] - b.xy_px[None, :, 0], a.xy_px[:, None, 1] - b.xy_px[None, :, 1])
             if len(a) and len(b) else np.zeros((len(a), len(b))))
        used_a, used_b = set(), set()
        for k in np.argsort(d, axis=None, kind="stable"):
            i, j = divmod(int(k), len(b))
            if d[i, j] > within_px:
                break
            if i in used_a or j in used_b:
                continue
            used_a.add(i)
            used_b.add(j)
            worst = max(worst, abs(float(a.score[i]) - float(b.score[j])))
            flips += (a.score[i] >= cut) != (b.score[j] >= ref_cut)
        rest_a = [i for i in range(len(a)) if i not in used_a]
        rest_b = [j for j in range(len(b)) if j not in used_b]
        paired += len(used_a)
        only_here, only_ref = only_here + len(rest_a), only_ref + len(rest_b)
        flips += int(sum(a.score[i] >= cut for i in rest_a) + sum(b.score[j] >= ref_cut for j in rest_b))
    return {"paired": paired, "only_here": only_here, "only_ref": only_ref, "max_score_diff": round(worst, 4),
            "cut_flips": int(flips)}


def _same(a, b) -> bool:
    return (len(a) == len(b) and np.array_equal(a.xy_px, b.xy_px) and np.array_equal(a.radius_px, b.radius_px)
            and np.array_equal(a.score, b.score))


def _equality(v: dict) -> str:
    if v["identical_to_ref"]:
        return "yes"
    d = v.get("vs_ref")
    if not d:
        return "no"
    return (f"no: {d['paired']} paired (max score diff {d['max_score_diff']:g}), {d['only_here']} / {d['only_ref']} "
            f"unpaired here / in ref, {d['cut_flips']} across the cut")


def table(res: dict) -> str:
    names = list(res["variants"])
    lines = [f"{len(res['frames'])} frames x {res['repeats']} interleaved repeats; load {res['load']} -> "
             f"{res['load_end']}; counting cut {res['counting_cut']}", "",
             "| variant | wall ms (median frame) | CPU ms (median frame) | wall / ref (median) | CPU / ref (median) "
             "| tiles | detections = ref | P / R / F1 at the cut |", "| --- |" + " ---: |" * 7]
    for n in names:
        v = res["variants"][n]
        own = v.get("counting_cut", res["counting_cut"])
        lines.append(f"| {n} | {v['wall_ms_median']} | {v['cpu_ms_median']} | {v['wall_ratio_median']} | "
                     f"{v['cpu_ratio_median']} | {v['tiles_mean']} | {_equality(v)} | "
                     f"{v['precision']:.3f} / {v['recall']:.3f} / {v['f1']:.3f}"
                     + (f" (cut {own})" if own != res["counting_cut"] else "") + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
