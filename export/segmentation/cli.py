"""``barkscan train segmentation`` and ``barkscan export segmentation``.

Only argparse here at import time; torch and onnx are imported inside ``run_*`` so that
``barkscan --help`` stays fast and works without the train extra.
"""

from __future__ import annotations

import argparse
import logging
import os
from pathlib import Path

from runtime.errors import InputError

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff")


def parse_hw(text: str) -> tuple[int, int]:
    try:
        h, w = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be HxW, e.g. 256x208, got {text!r}") from None
    if h < 32 or w < 32 or h % 8 or w % 8:
        raise argparse.ArgumentTypeError(f"size {text!r}: H and W must be multiples of 8 and >= 32")
    return h, w


def add_train_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", type=Path, required=True, nargs="+",
                   help="COCO dataset folder or annotation JSON; several are trained on as one")
    p.add_argument("--arch", choices=("lraspp", "deeplabv3"), default="lraspp",
                   help="lraspp = LR-ASPP MobileNetV3-Large (edge), deeplabv3 = DeepLabV3-ResNet50 (thesis)")
    p.add_argument("--out", type=Path, required=True, help="checkpoint folder (last.pt, best.pt, history.json)")
    p.add_argument("--epochs", type=int, default=30)
    p.add_argument("--size", type=parse_hw, default=None,
                   help="network input HxW (default: the --init weights' size, e.g. 160x128 for the shipped "
                        "model, else 256x208)")
    p.add_argument("--batch", type=int, default=8)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--dice-weight", type=float, default=0.5, help="soft-Dice term beside BCE (0 = BCE only)")
    p.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="torch threads (default: all cores)")
    p.add_argument("--seed", type=int, default=0, help="seed of the 80/10/10 split, init and augmentation")
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument("--category", default=None, help="COCO category of the trunk (default: 'trunk' or the only one)")
    p.add_argument("--width-mult", type=float, default=1.0, help="lraspp channel multiplier")
    p.add_argument("--init", default=None, metavar="CKPT|ONNX|NAME",
                   help="fine-tune (e.g. sim -> real, fresh schedule) from a checkpoint, a shipped ONNX file (rebuilt "
                        "in memory, as `barkscan export rebuild` does) or its models/ name, e.g. trunk-lraspp-mnv3")
    p.add_argument("--steps-per-epoch", type=int, default=None, help="cap steps per epoch (smoke runs)")
    p.add_argument("--exclude-family", action="append", default=[], metavar="AXIS:FAMILY",
                   help="never train or validate on images of this simulator family (repeat), e.g. bark:flakes: "
                        "the model for a leave-one-family-out score")


def run_train(args) -> int:
    from .train import TrainConfig, train

    for name in ("epochs", "batch", "threads"):
        if getattr(args, name) < 1:
            raise InputError(f"--{name} must be >= 1, got {getattr(args, name)}")
    cfg = TrainConfig(data=tuple(args.data), out=args.out, arch=args.arch, epochs=args.epochs, input_hw=args.size,
                      batch=args.batch, lr=args.lr, dice_weight=args.dice_weight, threads=args.threads,
                      seed=args.seed, resume=args.resume, category=args.category, width_mult=args.width_mult,
                      max_steps_per_epoch=args.steps_per_epoch, init=args.init,
                      exclude=tuple(args.exclude_family))
    result = train(cfg)
    print(f"best val mIoU {result['best_val_miou']:.4f}; checkpoints in {result['out']}")
    return 0


def add_export_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("checkpoint", type=Path, metavar="CKPT", help="best.pt / last.pt, or a torchvision state_dict")
    p.add_argument("--out", type=Path, required=True, help="ONNX file to write, e.g. models/trunk-lraspp-mnv3.onnx")
    p.add_argument("--arch", choices=("lraspp", "deeplabv3"), default=None,
                   help="architecture of a bare state_dict (checked against the checkpoint otherwise)")
    p.add_argument("--size", type=parse_hw, default=None, help="input HxW (default: the trained size)")
    p.add_argument("--data", type=Path, default=None, nargs="+",
                   help="COCO dataset(s) for parity and scores (default: the checkpoint's training data)")
    p.add_argument("--parity-images", type=int, default=6)
    p.add_argument("--int8", action="store_true", help="also write OUT-int8.onnx (static QDQ)")
    p.add_argument("--calib-data", type=Path, default=None, help="images for int8 calibration (default: train split)")
    p.add_argument("--calib-images", type=int, default=32)
    p.add_argument("--card", action="store_true", help="score val/test at full resolution and write OUT.md")
    p.add_argument("--training-data", default=None, help="training-data text for the contract")
    p.add_argument("--extra-test", type=Path, nargs="*", default=(),
                   help="with --card: also score these whole COCO datasets (never trained on)")


def _images_in(folder: Path, limit: int) -> list:
    from .coco import read_rgb

    if not folder.exists():
        raise InputError(f"calibration data not found: {folder}")
    paths = sorted(p for p in folder.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES)
    if not paths:
        raise InputError(f"{folder}: no images ({', '.join(IMAGE_SUFFIXES)})")
    return [read_rgb(p) for p in paths[:limit]]


def run_export(args) -> int:
    from .coco import load_datasets, read_rgb, split_samples
    from .onnx_export import export_model, model_from_checkpoint

    model, info = model_from_checkpoint(args.checkpoint, args.arch, args.size)
    data = args.data or info.get("data") or None
    if not data:
        raise InputError(f"{args.checkpoint}: no dataset recorded; pass --data DIR for the parity images")
    dataset = load_datasets(data, info.get("category"))
    train_s, val_s, test_s = split_samples(dataset.samples, int(info.get("seed", 0)))
    held_out = (test_s + val_s) or train_s
    parity_imgs = [read_rgb(s.path) for s in held_out[:max(1, args.parity_images)]]
    n = info.get("n_images", {}).get("total", len(dataset))
    training_data = args.training_data or (
        f"{n} images of {', '.join(str(d) for d in ([data] if isinstance(data, (str, Path)) else data))} "
        f"(category {dataset.category!r}), split 80/10/10 "
        f"seed {info.get('seed', 0)}")
    contract, parity = export_model(model, info, args.out, parity_imgs, training_data)
    print(f"wrote {args.out}: parity on {parity.images} images max |diff| {parity.max_abs_diff:.2e}, "
          f"mask IoU min {parity.min_mask_iou:.5f}")
    int8_path = None
    if args.int8:
        from .quantize import quantize_int8

        if args.calib_data is not None:
            calib = _images_in(args.calib_data, args.calib_images)
        else:
            calib = [read_rgb(s.path) for s in train_s[:args.calib_images]]
        int8_path = args.out.with_name(args.out.stem + "-int8.onnx")
        quantize_int8(args.out, int8_path, calib, contract)
        print(f"wrote {int8_path} (calibrated on {len(calib)} images)")
    if args.card:
        from .card import write_card

        extra = [(Path(d).name, load_datasets(d, info.get("category")).samples) for d in args.extra_test]
        card = write_card(args.out, info, contract, parity, val_s, test_s, int8_path, extra)
        print(f"wrote {card}")
    return 0
