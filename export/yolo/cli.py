"""`barkscan train holes` and `barkscan export holes`: argument parsing only; torch is imported in run."""

from __future__ import annotations

import argparse
import json
import logging
import tempfile
from pathlib import Path

from runtime.errors import BarkscanError, InputError

log = logging.getLogger(__name__)


def add_train_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", required=True, help="YOLO dataset: data.yaml or the folder holding it")
    p.add_argument("--out", default="out/train-holes", help="folder for last.pt, best.pt, history.json")
    p.add_argument("--arch", default="yolov7-tiny", choices=("yolov7-tiny", "yolov7", "yolov7-tiny-p3"),
                   help="yolov7-tiny-p3: the tiny model's detection head on P3/8 only (about 3/4 of its time per "
                        "tile); --init with yolov7-tiny weights carries their layers over")
    p.add_argument("--img", type=int, default=256, help="training crop size in px (multiple of 32)")
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--epochs", type=int, default=30)
    p.add_argument("--iters-per-epoch", type=int, default=0, help="0 = one pass over the training images")
    p.add_argument("--lr0", type=float, default=0.01, help="0.01 for sgd, 0.001 for adam (official)")
    p.add_argument("--optimizer", choices=("sgd", "adam"), default="sgd")
    p.add_argument("--warmup-iters", type=int, default=100)
    p.add_argument("--threads", type=int, default=2, help="torch threads (at most 2)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--anchors", choices=("kmeans", "official"), default="kmeans")
    p.add_argument("--mosaic", type=float, default=0.5, help="probability of a mosaic sample")
    p.add_argument("--max-minutes", type=float, default=0.0, help="stop after the epoch that reaches this time")
    p.add_argument("--val-limit", type=int, default=0, help="validate on the first N val images (0 = all)")
    p.add_argument("--resume", default=None, help="checkpoint (last.pt) to continue from")
    p.add_argument("--exclude-family", action="append", default=[], metavar="AXIS:FAMILY",
                   help="never train or validate on tiles of this simulator family (families.csv; repeat), "
                        "e.g. bark:flakes: the model for a leave-one-family-out score")
    p.add_argument("--input-gain", action="store_true",
                   help="divide out the local shading in the model's first step (export/yolo/shading.py): "
                        "exposure, backlight, shadows and dark bark look alike to the layers after it")
    p.add_argument("--obj-iou-ratio", type=float, default=1.0, metavar="R",
                   help="objectness target (1 - R) + R x IoU of the assigned box (official: 1.0, the IoU): "
                        "a lower R keeps a found hole's score from saturating at its box's IoU (export/yolo/loss.py)")
    p.add_argument("--init", default=None, metavar="CKPT|ONNX|NAME",
                   help="fine-tune from a checkpoint (best.pt / last.pt), a shipped ONNX file (rebuilt in memory, as "
                        "`barkscan export rebuild` does) or its models/ name, e.g. holes-yolov7-tiny: its "
                        "architecture, classes and anchors, a fresh schedule, optimiser and EMA (an official YOLOv7 "
                        "best.pt: convert it first with `barkscan export holes --from-official`)")


def run_train(args) -> int:
    from .dataset import Augment
    from .train import TrainSettings, train

    if args.img % 32:
        raise InputError(f"--img {args.img} must be a multiple of 32")
    if not 0.0 <= args.obj_iou_ratio <= 1.0:
        raise InputError(f"--obj-iou-ratio {args.obj_iou_ratio} must be within [0, 1]")
    s = TrainSettings(data=args.data, out=args.out, arch=args.arch, image_px=args.img, batch=args.batch,
                      epochs=args.epochs, iters_per_epoch=args.iters_per_epoch, lr0=args.lr0, threads=args.threads,
                      optimizer=args.optimizer, warmup_iters=args.warmup_iters,
                      seed=args.seed, anchors=args.anchors, max_minutes=args.max_minutes, val_limit=args.val_limit,
                      augment=Augment(mosaic=args.mosaic), exclude=tuple(args.exclude_family),
                      input_gain=args.input_gain, obj_iou_ratio=args.obj_iou_ratio)
    result = train(s, resume=args.resume, init=args.init)
    print(json.dumps({"out": result["out"], "best_map50": round(result["best_map50"], 4),
                      "epochs": len(result["history"]), "stopped_early": result["stopped_early"]}))
    return 0


def add_export_arguments(p: argparse.ArgumentParser) -> None:
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--weights", help="training checkpoint (best.pt / last.pt)")
    src.add_argument("--from-official", metavar="BEST_PT",
                     help="an official WongKinYiu/yolov7 checkpoint (cfg/training/yolov7-tiny.yaml, e.g. runs/train/"
                          "exp/weights/best.pt) instead of --weights: its 'ema' (else 'model') weights, read without "
                          "the official code (docs/interop.md section 6)")
    p.add_argument("--out", help="ONNX file to write (optional with --official-checkpoint / --checkpoint-out)")
    p.add_argument("--official-checkpoint", metavar="OUT_PT",
                   help="with --weights: also write a checkpoint that the official repository's export.py, detect.py "
                        "and train.py --weights load (yolov7-tiny)")
    p.add_argument("--checkpoint-out", metavar="OUT_PT",
                   help="with --from-official: also write our trainer's checkpoint (for barkscan train holes --init)")
    p.add_argument("--hole-px", type=float, default=None,
                   help="trained hole diameter in px for the contract, where the checkpoint does not know it (an "
                        "official best.pt); without it the runtime warns and runs at native resolution")
    p.add_argument("--img-size", type=int, nargs="+", default=[320], help="input H [W], multiples of 32")
    p.add_argument("--batch-size", type=int, default=1)
    p.add_argument("--dynamic-batch", action="store_true", help="dynamic batch dimension (batched tiles)")
    p.add_argument("--dynamic-size", action="store_true",
                   help="dynamic input height and width (tiles fitted to the trunk: holes.yolov7.fit_tiles)")
    p.add_argument("--grid", action="store_true", help="decoded [B,N,5+nc] output, as the official --grid")
    p.add_argument("--end2end", action="store_true", help="with --grid and --max-wh: ONNX NMS, [num_det,7]")
    p.add_argument("--max-wh", type=int, default=None, help="class offset for NMS (end2end), e.g. 640")
    p.add_argument("--topk-all", type=int, default=100)
    p.add_argument("--iou-thres", type=float, default=0.45)
    p.add_argument("--conf-thres", type=float, default=0.25)
    p.add_argument("--no-metadata", action="store_true", help="write no barkscan contract (as official files)")
    p.add_argument("--int8", default=None, help="also write a static int8 copy to this path")
    p.add_argument("--calib-data", default=None, help="dataset for int8 calibration (default: the training data)")
    p.add_argument("--calib-count", type=int, default=64)
    p.add_argument("--training-data", default="", help="what the model was trained on, for the contract")


def layout_from_flags(grid: bool, end2end: bool, max_wh: int | None) -> str:
    if end2end and not grid:
        raise BarkscanError("--end2end needs --grid (the official export.py silently ignores it otherwise)")
    if end2end and max_wh is None:
        raise BarkscanError("--end2end without --max-wh is the TensorRT EfficientNMS_TRT layout, which ONNX Runtime "
                            "cannot run; add --max-wh 640")
    return "end2end" if end2end else ("grid" if grid else "raw")


def _official_steps(args) -> tuple[Path, dict[str, Path], tempfile.TemporaryDirectory | None]:
    """The checkpoint to export from and what the official-format options wrote: --from-official is
    imported into our format (a temporary file unless --checkpoint-out names one)."""
    if args.official_checkpoint and not args.weights:
        raise InputError("--official-checkpoint needs --weights (our checkpoint to convert)")
    if args.checkpoint_out and not args.from_official:
        raise InputError("--checkpoint-out needs --from-official (the official checkpoint to import)")
    if not (args.out or args.official_checkpoint or args.checkpoint_out):
        raise InputError("nothing to write: give --out (ONNX), --official-checkpoint or --checkpoint-out")
    if args.hole_px is not None and not args.hole_px > 0:
        raise InputError(f"--hole-px {args.hole_px} must be > 0")
    if args.hole_px is not None and args.weights:
        raise InputError("--hole-px is for --from-official; a barkscan checkpoint knows its trained hole size")
    if args.int8 and args.from_official and not args.calib_data:
        raise InputError("--int8 with --from-official needs --calib-data (an official checkpoint names no dataset)")
    import torch

    from .official import import_official, write_official

    written: dict[str, Path] = {}
    if args.weights:
        weights = Path(args.weights)
        if args.official_checkpoint:
            written["official_checkpoint"] = write_official(weights, args.official_checkpoint)
        return weights, written, None
    ckpt = import_official(args.from_official, hole_px=args.hole_px)
    tmp = None
    if args.checkpoint_out:
        weights = Path(args.checkpoint_out)
        weights.parent.mkdir(parents=True, exist_ok=True)
    else:
        tmp = tempfile.TemporaryDirectory()
        weights = Path(tmp.name) / "imported.pt"
    torch.save(ckpt, weights)
    if args.checkpoint_out:
        written["checkpoint"] = weights
    return weights, written, tmp


def run_export(args) -> int:
    layout = layout_from_flags(args.grid, args.end2end, args.max_wh)
    weights, written, tmp = _official_steps(args)
    try:
        if args.out:
            written.update(_export_onnx(args, weights, layout))
    finally:
        if tmp is not None:
            tmp.cleanup()
    print(json.dumps({k: str(v) for k, v in written.items()}))
    return 0


def _export_onnx(args, weights: Path, layout: str) -> dict[str, Path]:
    from .export_tools import export_checkpoint

    hw = tuple(args.img_size * 2)[:2] if len(args.img_size) == 1 else tuple(args.img_size[:2])
    return export_checkpoint(weights, Path(args.out), layout, hw,
                             batch=None if args.dynamic_batch else args.batch_size, max_wh=args.max_wh or 640,
                             conf=args.conf_thres, iou=args.iou_thres, max_det=args.topk_all,
                             metadata=not args.no_metadata, int8=Path(args.int8) if args.int8 else None,
                             calib_data=args.calib_data, calib_count=args.calib_count,
                             training_data=args.training_data, dynamic_size=args.dynamic_size)
