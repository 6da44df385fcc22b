"""``barkscan inspect MODEL.onnx``: what a model file holds and what the runtime will do with it.

Prints the inputs and outputs, the ``barkscan.*`` contract (or that there is none, as in every
official YOLOv7 export), and for a hole model the layout the runtime recognises (docs/interop.md
section 1), the anchors and trained hole size with where each comes from (the file's metadata or
the config keys ``holes.yolov7.anchors`` / ``holes.yolov7.model_hole_px``), and the plan for one
frame of the configured camera (5 MP) at ``--distance-m`` (2 m) with a trunk ``--trunk-m`` (0.4 m)
wide: the scale, the source tile, the tiles, the batch, and the cut (score and NMS thresholds). A
file the runtime refuses is reported with the reason and exit status 1. ``--json``: the same as one
JSON object. The runtime's own code decides each answer (``recognise_layout``, ``plan``), so the
printout cannot drift from what a flight does.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from runtime.config import Config
    from runtime.stages.holes.yolo import YoloHoleDetector

log = logging.getLogger(__name__)

OFFICIAL_FLAGS = {"yolov7_raw": "official export.py without --grid", "yolov7_grid": "--grid",
                  "yolov7_end2end": "--grid --end2end --max-wh N"}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("model", type=Path, help="an ONNX model file (holes or segmentation)")
    parser.add_argument("--config", type=Path, default=None,
                        help="barkscan YAML config over the defaults (its holes.yolov7 / segmentation keys apply)")
    parser.add_argument("--distance-m", type=float, default=2.0, help="camera-trunk distance of the example frame")
    parser.add_argument("--trunk-m", type=float, default=0.4, help="trunk diameter of the example frame, m")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def _io(values: list[Any]) -> list[dict]:
    return [{"name": v.name, "shape": [d if isinstance(d, int) else str(d) for d in v.shape], "type": v.type}
            for v in values]


def _holes(path: Path, cfg: Config, distance_m: float, trunk_m: float) -> dict:
    from runtime.errors import ModelError
    from runtime.intrinsics import load_intrinsics
    from runtime.stages.area import expected_hole_radius_px
    from runtime.stages.holes.tiling import tiles_on_mask
    from runtime.stages.holes.yolo import YoloHoleDetector

    ycfg = dataclasses.replace(cfg.holes.yolov7, model=path)
    try:
        det = YoloHoleDetector(ycfg)
    except ModelError as err:
        return {"refused": str(err)}
    lay = det.layout
    intr = load_intrinsics(cfg.intrinsics)
    radius = expected_hole_radius_px(distance_m, intr, cfg.quality.hole_diameter_m)
    wh = (intr.width_px, intr.height_px)
    trunk_px = trunk_m * intr.fx_px / distance_m
    cx = intr.width_px / 2
    bbox = (max(0.0, cx - trunk_px / 2), 0.0, min(float(intr.width_px), cx + trunk_px / 2), float(intr.height_px))
    scale, tiles = det.plan(wh, bbox, radius)
    if ycfg.mask_tiles:  # as the run does: only the tiles that own a pixel of the trunk (a vertical band)
        mask = np.zeros((intr.height_px, intr.width_px), bool)
        mask[:, int(round(bbox[0])):int(round(bbox[2]))] = True
        tiles = tiles_on_mask(tiles, mask, int(np.ceil(ycfg.overlap_px / scale)))
    step = 1 if det.fits_tiles else (lay.batch or ycfg.batch)
    model_px = sum(h * w for h, w in (det.input_hw(t, scale) for t in tiles))  # what the runs cost
    score = ("the file's score (obj x cls, after its own NMS)" if lay.kind == "yolov7_end2end"
             else "obj" if _nc(det) <= 1 else "obj x best cls")
    out: dict[str, Any] = {
        "layout": lay.kind, "official_flags": OFFICIAL_FLAGS.get(lay.kind, ""), "input": lay.input_name,
        "input_hw": list(lay.input_hw), "batch": lay.batch or "dynamic",
        "preprocessing": {"color": lay.color, "scale": lay.scale, "mean": lay.mean.tolist(), "std": lay.std.tolist(),
                          "letterbox_pad": 114},
        "anchors_px": [[round(float(v), 3) for v in row] for row in lay.anchors.reshape(len(lay.anchors), -1)]
        if lay.anchors.size else None,
        "anchors_from": lay.anchors_from or ("not needed (decoded in the graph)" if lay.kind != "yolov7_raw" else ""),
        "hole_px": lay.hole_px, "hole_px_from": lay.hole_px_from or "unknown",
        "plan": {"frame_wh": list(wh), "distance_m": distance_m, "trunk_m": trunk_m,
                 "expected_hole_px": round(2 * radius, 2), "target_hole_px": ycfg.working_hole_px or lay.hole_px,
                 "scale": round(scale, 4), "source_tile_px": tiles[0].xyxy[2] - tiles[0].xyxy[0] if tiles else 0,
                 "tiles": len(tiles), "runs": -(-len(tiles) // step), "tiles_per_run": step,
                 "fitted_tiles": det.fits_tiles, "model_mpx": round(model_px / 1e6, 3)},
        "cut": {"conf_threshold": ycfg.conf_threshold, "iou_threshold": ycfg.iou_threshold, "score": score},
    }
    if not lay.hole_px and not ycfg.working_hole_px:
        out["warning"] = ("trained hole size unknown: frames run at native resolution (scale 1); set "
                          "holes.yolov7.model_hole_px to the hole diameter in px the model was trained at")
    if lay.kind == "yolov7_end2end" and det.model.contract is not None:
        e = det.model.contract.extra
        out["cut"]["baked_in_file"] = {k: e[f"end2end_{k}"] for k in ("conf", "iou", "max_det", "max_wh")
                                       if f"end2end_{k}" in e}
    return out


def _nc(det: YoloHoleDetector) -> int:
    """Classes of a raw / grid file from its last output dimension (5 + nc)."""
    shape = det.model.session.get_outputs()[0].shape
    last = shape[-1] if shape else None
    return last - 5 if isinstance(last, int) and last > 5 else 1


def _segmentation(path: Path, cfg: Config) -> dict:
    from runtime.errors import ModelError
    from runtime.inference.session import open_session
    from runtime.stages.segmentation import Preprocessing, check_contract

    m = open_session(path, 1)
    try:
        c = check_contract(m.contract, m.path, m.input_names, m.output_names)
        prep = Preprocessing.from_contract(c, cfg.segmentation.input_hw)
    except ModelError as err:
        return {"refused": str(err)}
    return {"layout": c.output_kind, "input": c.input_name, "input_hw": list(prep.input_hw),
            "preprocessing": {"color": prep.color, "scale": prep.scale, "mean": list(map(float, prep.mean)),
                              "std": list(map(float, prep.std))},
            "plan": {"resize": f"frame resized to {prep.input_hw[1]}x{prep.input_hw[0]} (INTER_AREA), one run"},
            "cut": {"threshold": cfg.segmentation.threshold}}


def describe(path: Path, config: Path | None = None, distance_m: float = 2.0, trunk_m: float = 0.4) -> dict:
    """Everything ``inspect`` prints, as a dict (pure apart from opening the file)."""
    from runtime.config import load_config
    from runtime.errors import InputError
    from runtime.inference.contract import PREFIX
    from runtime.inference.session import open_session

    if not distance_m > 0 or not trunk_m > 0:
        raise InputError(f"--distance-m {distance_m} and --trunk-m {trunk_m} must be > 0")
    cfg = load_config(config)
    m = open_session(path, 1)
    meta = dict(sorted(m.metadata.items()))
    info: dict = {"file": str(path), "bytes": path.stat().st_size,
                  "inputs": _io(m.session.get_inputs()), "outputs": _io(m.session.get_outputs()),
                  "contract": m.contract is not None,
                  "metadata": {k: v for k, v in meta.items() if k.startswith(PREFIX)},
                  "other_metadata": {k: v for k, v in meta.items() if not k.startswith(PREFIX)}}
    task = m.contract.task if m.contract is not None else None
    if task == "segmentation":
        info["task"] = "segmentation"
        info["runtime"] = _segmentation(path, cfg)
    else:  # holes, or a file without contract: the hole stage recognises official YOLOv7 exports
        info["task"] = task or "holes (no contract: recognised by the YOLOv7 hole stage, if at all)"
        info["runtime"] = _holes(path, cfg, distance_m, trunk_m)
    return info


def render(info: dict) -> str:
    lines = [f"{info['file']} ({info['bytes']} bytes)"]
    for kind in ("inputs", "outputs"):
        for v in info[kind]:
            lines.append(f"  {kind[:-1]:6} {v['name']}: {v['shape']} {v['type']}")
    if info["contract"]:
        lines.append(f"  barkscan contract: {len(info['metadata'])} keys")
        lines += [f"    {k} = {v if len(v) <= 100 else v[:97] + '...'}" for k, v in info["metadata"].items()]
    else:
        lines.append("  barkscan contract: none (e.g. an official export.py file): the runtime uses its defaults "
                     "and the config")
    lines += [f"  other metadata: {k} = {v}" for k, v in info["other_metadata"].items()]
    lines.append(f"task: {info['task']}")
    rt = info["runtime"]
    if "refused" in rt:
        lines.append(f"the runtime REFUSES this file: {rt['refused']}")
        return "\n".join(lines)
    lines.append(f"layout: {rt['layout']}" + (f" ({rt['official_flags']})" if rt.get("official_flags") else ""))
    lines.append(f"input: {rt['input']} {rt['input_hw'][0]}x{rt['input_hw'][1]}"
                 + (f", batch {rt['batch']}" if "batch" in rt else ""))
    p = rt["preprocessing"]
    lines.append(f"preprocessing: {p['color']} x {p['scale']:.6g}, mean {p['mean']}, std {p['std']}"
                 + (f", letterbox pad {p['letterbox_pad']}" if "letterbox_pad" in p else ""))
    if "anchors_from" in rt:
        lines.append(f"anchors: {rt['anchors_px']} px ({rt['anchors_from']})" if rt["anchors_px"]
                     else f"anchors: {rt['anchors_from'] or 'none'}")
        lines.append(f"trained hole size: {rt['hole_px']:.2f} px ({rt['hole_px_from']})")
    plan = rt["plan"]
    if "tiles" in plan:
        w, h = plan["frame_wh"]
        lines.append(f"plan for a {w}x{h} frame at {plan['distance_m']} m, trunk {plan['trunk_m']} m: holes "
                     f"{plan['expected_hole_px']} px -> {plan['target_hole_px']} px, scale {plan['scale']}, source "
                     f"tile {plan['source_tile_px']} px, {plan['tiles']} tiles in {plan['runs']} runs of "
                     f"{plan['tiles_per_run']}" + (" (fitted to the trunk)" if plan.get("fitted_tiles") else "")
                     + (f", {plan['model_mpx']} model Mpx" if "model_mpx" in plan else ""))
    else:
        lines.append(f"plan: {plan['resize']}")
    lines.append("cut: " + ", ".join(f"{k} {v}" for k, v in rt["cut"].items()))
    if rt.get("warning"):
        lines.append(f"WARNING: {rt['warning']}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from runtime.errors import InputError

    if not args.model.is_file():
        raise InputError(f"model file not found: {args.model}")
    info = describe(args.model, args.config, args.distance_m, args.trunk_m)
    print(json.dumps(info, indent=1) if args.json else render(info))
    return 1 if "refused" in info["runtime"] else 0
