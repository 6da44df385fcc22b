"""The models each bench configuration runs: the shipped ONNX files, else random-weight stand-ins.

Speed does not depend on the weights, only on the architecture and the input size, so where a
model is not shipped (yet) the bench exports the same architecture with random weights from
``export/`` into its cache folder and says so in the results (``weights: "random"``). The
thesis' DeepLabV3-ResNet50 is always such a stand-in, at the thesis input size (520 x 520,
torchvision's DeepLabV3 evaluation size). Where a stand-in's random output would decide what the
later stages see (the trunk mask), the worker hands those stages the simulator's truth mask
instead, so hole detection runs on a realistic trunk; the timed model run is real.

Everything that needs torch imports it inside the function; without torch the stand-ins are
missing and their configurations are reported as skipped.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import cast

log = logging.getLogger(__name__)

PROJECT_ROOT = Path(__file__).resolve().parent.parent
SHIPPED_SEG = ("models/trunk-lraspp-mnv3.onnx",)
# the runtime's default hole model (holes.yolov7.model of runtime/default.yml, which equals the code's
# default; tests/bench/test_models_cache.py keeps them in step): the P3-only file's int8 copy; the P3 file
# in fp32 (fits: calib/p3/); the three-head file (the fusion's holes.fusion.yolov7_model, the default hole
# model until 2026-12-25; calib/tiny/) and its int8 copy (calib/int8/)
SHIPPED_YOLO = "models/holes-yolov7-tiny-p3-int8.onnx"
SHIPPED_YOLO_P3 = "models/holes-yolov7-tiny-p3.onnx"
SHIPPED_YOLO_TINY = "models/holes-yolov7-tiny.onnx"
SHIPPED_YOLO_INT8 = ("models/holes-yolov7-tiny-int8.onnx", "models/holes-yolov7-tiny.int8.onnx")
EDGE_INPUT_HW = (256, 208)  # export.segmentation default training size (H x W, portrait)
THESIS_INPUT_HW = (520, 520)
YOLO_TILE = 320
TINY_INPUT_HW = (64, 64)


@dataclass(frozen=True)
class ModelFile:
    path: str | None  # None: not available (reason says why)
    weights: str  # "shipped" | "random"
    note: str = ""


def torch_available() -> bool:
    try:
        import torch  # noqa: F401
    except ImportError:
        return False
    return True


def _shipped(candidates) -> Path | None:
    for c in candidates:
        p = PROJECT_ROOT / c
        if p.is_file():
            return p
    return None


def _seg_info(arch: str, hw: tuple[int, int]) -> dict:
    from export.segmentation.train import IMAGENET_MEAN, IMAGENET_STD

    return {"arch": arch, "input_hw": list(hw), "mean": list(IMAGENET_MEAN), "std": list(IMAGENET_STD),
            "category": "trunk"}


def export_random_segmenter(arch: str, hw: tuple[int, int], out: Path, fast: bool = False) -> Path:
    """``arch`` ('lraspp' | 'deeplabv3') with random weights (seeded) -> ONNX with a contract.

    The export is ``export.segmentation``'s own (dynamo, as the shipped files); ``fast`` uses the
    TorchScript exporter instead (seconds, not a minute: for ``--tiny``)."""
    import torch

    from export.segmentation.models import LogitsOnly, build_model
    from export.segmentation.onnx_export import contract_for, to_onnx, write_metadata

    out.parent.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(0)
    model = build_model(arch).eval()
    tmp = out.with_name(out.stem + ".partial.onnx")
    if fast:
        import warnings

        with torch.no_grad(), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            torch.onnx.export(LogitsOnly(model).eval(), (torch.zeros(1, 3, *hw),), str(tmp), input_names=["images"],
                              output_names=["out"], opset_version=17, dynamo=False)
    else:
        to_onnx(model, tmp, hw)
    contract = contract_for(_seg_info(arch, hw), "none: random weights (bench speed stand-in)")
    write_metadata(tmp, contract, doc=f"bench stand-in, random weights: {arch} {hw[0]}x{hw[1]}")
    tmp.replace(out)
    return out


def random_yolo(tile: int = YOLO_TILE):
    """YOLOv7-tiny with random weights (seeded) whose detection convs have zero weights, so that
    it scores every anchor at its prior (far below the threshold) as a trained model does on bare
    bark: random heads would flood NMS with thousands of boxes, which no real model does. Dense
    convolutions cost the same with zero weights."""
    import torch

    from export.yolo.model import build

    torch.manual_seed(0)
    model = build("yolov7-tiny", image_px=tile).eval()
    with torch.no_grad():
        for conv in model.head.m:
            cast(torch.nn.Conv2d, conv).weight.zero_()
    return model


def export_random_yolo(out: Path, tile: int = YOLO_TILE) -> Path:
    from export.yolo.onnx_export import export_onnx

    model = random_yolo(tile)
    tmp = out.with_name(out.stem + ".partial.onnx")
    export_onnx(model, tmp, layout="grid", image_hw=(tile, tile), batch=None, hole_px=10.0,
                training_data="none: random weights (bench speed stand-in)")
    tmp.replace(out)
    return out


def segmenter_file(cache: Path, kind: str, tiny: bool = False) -> ModelFile:
    """kind 'edge' (the runtime's default trunk model) or 'thesis' (DeepLabV3-ResNet50 @ 520);
    ``tiny``: stand-ins at a small input size, exported fast (CI smoke runs only)."""
    if kind == "edge":
        shipped = _shipped(SHIPPED_SEG)
        if shipped is not None:
            return ModelFile(str(shipped), "shipped")
        arch, hw = "lraspp", TINY_INPUT_HW if tiny else EDGE_INPUT_HW
    else:
        arch, hw = "deeplabv3", TINY_INPUT_HW if tiny else THESIS_INPUT_HW
    out = Path(cache) / "models" / f"{arch}-{hw[0]}x{hw[1]}-random{'-fast' if tiny else ''}.onnx"
    if out.is_file():
        return ModelFile(str(out), "random", "stand-in with random weights (speed does not depend on weights)")
    if not torch_available():
        return ModelFile(None, "random", "not shipped and torch is not installed to export a stand-in")
    log.info("exporting a random-weight %s stand-in at %dx%d to %s", arch, hw[0], hw[1], out)
    return ModelFile(str(export_random_segmenter(arch, hw, out, fast=tiny)), "random",
                     "stand-in with random weights (speed does not depend on weights)")


def yolo_file(cache: Path, precision: str) -> ModelFile:
    """The hole model of a bench configuration: p3-int8 / p3 (the P3-only file's int8 copy, the
    runtime's default, and the file in fp32; fits in calib/, calib/p3/), fp32 / int8 (the three-head
    file, which the fusion runs, and its int8 copy; fits in calib/tiny/, calib/int8/)."""
    if precision in ("int8", "p3", "p3-int8"):
        files = {"int8": SHIPPED_YOLO_INT8, "p3": (SHIPPED_YOLO_P3,), "p3-int8": (SHIPPED_YOLO,)}[precision]
        shipped = _shipped(files)
        return ModelFile(str(shipped), "shipped") if shipped else ModelFile(None, "", "not shipped")
    shipped = _shipped((SHIPPED_YOLO_TINY,))
    if shipped is not None:
        return ModelFile(str(shipped), "shipped")
    out = Path(cache) / "models" / f"yolov7-tiny-{YOLO_TILE}-grid-random-quiet.onnx"
    if out.is_file():
        return ModelFile(str(out), "random", "stand-in with random weights (speed does not depend on weights)")
    if not torch_available():
        return ModelFile(None, "random", "not shipped and torch is not installed to export a stand-in")
    out.parent.mkdir(parents=True, exist_ok=True)
    log.info("exporting a random-weight yolov7-tiny stand-in (%d px tiles) to %s", YOLO_TILE, out)
    return ModelFile(str(export_random_yolo(out)), "random",
                     "stand-in with random weights (speed does not depend on weights)")
