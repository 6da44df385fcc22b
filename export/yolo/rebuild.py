"""The YOLOv7 family of ``barkscan export rebuild`` (``export.rebuild``): a shipped holes ONNX back
to a checkpoint that ``barkscan train holes --init`` (and ``--resume``) reads.

From the metadata: ``architecture`` (yolov7-tiny / yolov7), ``class_names``, ``output_kind`` (the
layout), ``input_hw``, ``extra.anchors`` (rounded to 1e-3 px: the exact anchors come from the
graph's constants, one per level, which are rows of the head's ``anchors`` buffer). The exporter
is :func:`export.yolo.onnx_export.export_onnx` with the file's layout and batch (dynamic or fixed).
The IDetect implicit add / multiply stay separate Add / Mul nodes in these exports (constant
folding does not move them into the conv) and are matched as tensors of their own.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from export.rebuild import Family, ShippedModel
from runtime.errors import ModelError

from .decode import End2EndExport, GridExport, RawExport
from .model import ARCHITECTURES, YoloModel, build, levels
from .onnx_export import LAYOUTS, export_onnx
from .shading import ShadingGain
from .train import TrainSettings, param_groups


def _layout(shipped: ShippedModel) -> str:
    kinds = {v: k for k, v in LAYOUTS.items()}
    kind = shipped.meta["output_kind"]
    if kind not in kinds:
        raise ModelError(f"{shipped.path}: barkscan.output_kind={kind!r} is no YOLOv7 layout "
                         f"({', '.join(kinds)})")
    return kinds[kind]


def _hw(shipped: ShippedModel) -> tuple[int, int]:
    hw = shipped.json("input_hw")
    if not (isinstance(hw, list) and len(hw) == 2 and all(isinstance(v, int) and v > 0 for v in hw)):
        raise ModelError(f"{shipped.path}: barkscan.input_hw={shipped.meta['input_hw']!r} is not [H, W]")
    return hw[0], hw[1]


def build_from(shipped: ShippedModel) -> YoloModel:
    arch = shipped.meta["architecture"]
    if arch not in ARCHITECTURES:
        raise ModelError(f"{shipped.path}: barkscan.architecture={arch!r}; the YOLOv7 family builds "
                         f"{', '.join(ARCHITECTURES)}")
    names = shipped.json("class_names")
    anchors = np.asarray(shipped.json("extra.anchors"), np.float64)
    nl = levels(arch)
    if anchors.shape != (nl, 6):
        raise ModelError(f"{shipped.path}: barkscan.extra.anchors has shape {list(anchors.shape)}, want {nl} rows "
                         f"of 6 for {arch} (w, h of 3 anchors per level, px)")
    gain = None
    if "extra.input_gain" in shipped.meta:
        try:
            gain = ShadingGain.from_dict(shipped.json("extra.input_gain"))
        except (TypeError, ValueError) as err:
            raise ModelError(f"{shipped.path}: barkscan.extra.input_gain={shipped.meta['extra.input_gain']!r}: "
                             f"{err}") from err
    return build(arch, nc=len(names), anchors=anchors.tolist(), names=tuple(names), image_px=_hw(shipped)[0],
                 input_gain=gain)


def _wrapper(model: YoloModel, shipped: ShippedModel) -> torch.nn.Module:
    layout = _layout(shipped)
    if layout == "raw":
        return RawExport(model)
    if layout == "grid":
        return GridExport(model)
    e = shipped.meta
    return End2EndExport(model, max_det=int(e.get("extra.end2end_max_det", 100)),
                         iou=float(e.get("extra.end2end_iou", 0.45)), conf=float(e.get("extra.end2end_conf", 0.25)),
                         max_wh=int(e.get("extra.end2end_max_wh", 640)))


def export_like(model: YoloModel, shipped: ShippedModel, path: Path) -> None:
    dims = shipped.input_dims()
    batch = dims[0]
    e = shipped.meta
    export_onnx(model, path, _layout(shipped), _hw(shipped), batch=batch if isinstance(batch, int) else None,
                metadata=False, max_wh=int(e.get("extra.end2end_max_wh", 640)),
                conf=float(e.get("extra.end2end_conf", 0.25)), iou=float(e.get("extra.end2end_iou", 0.45)),
                max_det=int(e.get("extra.end2end_max_det", 100)),
                dynamic_size=not all(isinstance(d, int) for d in dims[2:]))


def forward(model: YoloModel, shipped: ShippedModel, x: np.ndarray) -> list[np.ndarray]:
    out = _wrapper(model, shipped).eval()(torch.from_numpy(x))
    return [t.numpy() for t in (out if isinstance(out, tuple) else (out,))]


def sim_tiles(shipped: ShippedModel, seed: int, count: int) -> list[np.ndarray]:
    """``count`` network inputs [1,3,H,W] (RGB / 255) cut from full-resolution sim frames of
    infested trees: every other tile centred on a hole, the others anywhere on the trunk."""
    from sim.render import random_frame

    h, w = _hw(shipped)
    rng = np.random.default_rng(seed)
    out: list[np.ndarray] = []
    k = 0
    while len(out) < count:
        frame = random_frame(seed + k, state="infested")
        k += 1
        ys, xs = np.nonzero(frame.trunk_mask)
        for on_hole in (True, False):
            if on_hole and len(frame.holes):
                cx, cy = frame.holes[rng.integers(len(frame.holes)), :2]
            else:
                j = rng.integers(len(xs))
                cx, cy = xs[j], ys[j]
            H, W = frame.rgb.shape[:2]
            y0 = int(np.clip(cy - h // 2, 0, H - h))
            x0 = int(np.clip(cx - w // 2, 0, W - w))
            tile = frame.rgb[y0:y0 + h, x0:x0 + w]
            out.append(np.ascontiguousarray(tile.transpose(2, 0, 1)[None], np.float32) / np.float32(255.0))
    return out[:count]


def checkpoint(model: YoloModel, shipped: ShippedModel) -> dict:
    """The trainer's checkpoint (``export.yolo.train``): weights as both ``model`` and ``ema``, a fresh
    SGD state, no epochs done; the anchors are the graph's exact ones."""
    anchors = model.head.anchors.reshape(model.head.nl, -1).tolist()
    kwargs = dict(arch=model.arch, nc=model.nc, anchors=[tuple(float(v) for v in row) for row in anchors],
                  names=tuple(model.names), image_px=_hw(shipped)[0])
    state = {k: v.clone() for k, v in model.state_dict().items()}
    hole_px = shipped.meta.get("extra.hole_px")
    settings = TrainSettings(data="")  # the trainer's defaults: SGD, as --resume expects its state
    sgd = torch.optim.SGD(param_groups(model, settings.weight_decay), lr=settings.lr0, momentum=settings.momentum,
                          nesterov=True)
    return {"model_kwargs": kwargs, "model": state, "ema": {k: v.clone() for k, v in state.items()},
            "ema_updates": 0, "optimizer": sgd.state_dict(), "epoch": -1,
            "best_map50": -1.0, "history": [], "hole_px": float(hole_px) if hole_px else None,
            "settings": {"optimizer": settings.optimizer},
            "data": f"rebuilt from {shipped.path} ({shipped.meta.get('training_data', '')})", "elapsed_s": 0.0}


FAMILY = Family(task="holes", build=build_from, export=export_like, forward=forward,
                inputs=sim_tiles, checkpoint=checkpoint)
