"""The trunk-segmentation family of ``barkscan export rebuild`` (``export.rebuild``): a shipped
trunk ONNX back to a checkpoint that ``barkscan train segmentation --init`` reads (and
``barkscan export segmentation`` exports).

From the metadata: ``architecture`` (the description ``export.segmentation.models.ARCHS`` writes),
``class_names`` (one channel per class), ``input_hw``, ``mean``, ``std``; the LR-ASPP width
multiplier from ``extra.width_mult`` when the file has it, else from the conv shapes. The exporter
is :func:`export.segmentation.onnx_export.to_onnx` (the dynamo exporter, opset 18, dynamic batch,
height and width), which folds each BatchNorm into its conv (``<conv>.weight`` and
``<conv>.weight_bias``); the head's scale branch (pool, 1x1 conv without bias, sigmoid) and the
two classifiers (convs with bias) are matched as they are.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import torch
from torch import nn

from export.rebuild import Family, ShippedModel
from runtime.errors import ModelError
from runtime.stages.segmentation import Preprocessing, preprocess

from .models import ARCHS, build_model
from .onnx_export import to_onnx
from .train import CHECKPOINT_FORMAT

WIDTHS = (1.0,) + tuple(k / 20 for k in range(4, 41) if k != 20)  # 0.2 .. 2.0 in steps of 0.05


def _arch(shipped: ShippedModel) -> str:
    text = shipped.meta["architecture"]
    for key, description in ARCHS.items():
        if text in (key, description):
            return key
    raise ModelError(f"{shipped.path}: barkscan.architecture={text!r} is none of the segmentation "
                     f"architectures ({', '.join(ARCHS)})")


def _conv_shapes(shipped: ShippedModel) -> list[tuple[int, ...]]:
    inits = {t.name: tuple(t.dims) for t in shipped.proto.graph.initializer}
    return sorted(inits[n.input[1]] for n in shipped.proto.graph.node
                  if n.op_type == "Conv" and len(n.input) > 1 and n.input[1] in inits)


def _width(shipped: ShippedModel, nc: int) -> float:
    if "extra.width_mult" in shipped.meta:
        return float(shipped.meta["extra.width_mult"])
    want = _conv_shapes(shipped)
    for w in WIDTHS:
        m = build_model("lraspp", num_classes=nc, width_mult=w)
        if sorted(tuple(c.weight.shape) for c in m.modules() if isinstance(c, nn.Conv2d)) == want:
            return w
    raise ModelError(f"{shipped.path}: no LR-ASPP width multiplier in 0.2..2.0 gives the file's {len(want)} "
                     "conv shapes (another architecture?)")


def _arch_kwargs(shipped: ShippedModel) -> dict:
    """As ``export.segmentation.train.arch_kwargs`` writes them into a checkpoint."""
    if _arch(shipped) == "lraspp":
        return {"width_mult": _width(shipped, len(shipped.json("class_names")))}
    return {"aux_loss": False}


def build_from(shipped: ShippedModel) -> nn.Module:
    kwargs = {k: v for k, v in _arch_kwargs(shipped).items() if k != "aux_loss"}
    return build_model(_arch(shipped), num_classes=len(shipped.json("class_names")), **kwargs)


def _hw(shipped: ShippedModel) -> tuple[int, int]:
    hw = shipped.json("input_hw")
    if not (isinstance(hw, list) and len(hw) == 2 and all(isinstance(v, int) and v >= 32 for v in hw)):
        raise ModelError(f"{shipped.path}: barkscan.input_hw={shipped.meta['input_hw']!r} is not [H, W] (>= 32)")
    return hw[0], hw[1]


def export_like(model: nn.Module, shipped: ShippedModel, path: Path) -> None:
    """``to_onnx`` at the file's size, without the dynamo exporter's INFO lines (one per pass)."""
    quiet = [logging.getLogger(n) for n in ("onnxscript", "onnx_ir", "torch.onnx")]
    levels = [q.level for q in quiet]
    for q in quiet:
        q.setLevel(logging.ERROR)
    try:
        to_onnx(model, path, _hw(shipped))
    finally:
        for q, level in zip(quiet, levels):
            q.setLevel(level)


def forward(model: nn.Module, shipped: ShippedModel, x: np.ndarray) -> list[np.ndarray]:
    return [model(torch.from_numpy(x))["out"].numpy()]


def sim_frames(shipped: ShippedModel, seed: int, count: int) -> list[np.ndarray]:
    """``count`` network inputs [1,3,H,W] from sim frames at the training data's scale (0.25),
    preprocessed as the runtime does (``runtime.stages.segmentation.preprocess``)."""
    from sim.render import random_frame

    prep = Preprocessing(input_hw=_hw(shipped), mean=tuple(shipped.json("mean")), std=tuple(shipped.json("std")))
    return [preprocess(random_frame(seed + k, scale=0.25).rgb, prep) for k in range(count)]


def checkpoint(model: nn.Module, shipped: ShippedModel) -> dict:
    """The trainer's checkpoint format (``export.segmentation.train``, as its ``best.pt``: no
    optimiser state), no epochs done."""
    names = shipped.json("class_names")
    return {"format": CHECKPOINT_FORMAT, "arch": _arch(shipped), "arch_kwargs": _arch_kwargs(shipped),
            "input_hw": list(_hw(shipped)), "mean": list(shipped.json("mean")), "std": list(shipped.json("std")),
            "category": names[0] if names else "trunk", "data": "", "seed": 0,
            "n_images": {"train": 0, "val": 0, "total": 0},
            "config": {"training_data": shipped.meta.get("training_data", "")},
            "model": {k: v.clone() for k, v in model.state_dict().items()}, "history": [],
            # the shipped file's training record, so that a re-export writes the same contract
            **{k: cast(shipped.meta[f"extra.{k}"]) for k, cast in (("epoch", int), ("best_val_miou", float))
               if f"extra.{k}" in shipped.meta}}


FAMILY = Family(task="segmentation", build=build_from, export=export_like, forward=forward,
                inputs=sim_frames, checkpoint=checkpoint)


def rebuild_by_name(shipped: ShippedModel):
    """The shipped file's model without the reference export (``export.rebuild.rebuild``'s step
    3), for files whose initialisers carry the torch names (the dynamo exporter keeps them, with
    a ``model.`` prefix): ``<conv>.weight`` is the folded conv weight, ``<conv>.weight_bias`` the
    folded bias, which goes to the BatchNorm after that conv (identity statistics, as the rebuild
    sets them). Returns the ``export.rebuild.Rebuilt`` record, or None when a name or shape does
    not fit (the caller then takes the graph-matching rebuild). The caller must still check it
    against the file (``export.rebuild.parity``): only that shows the names told the truth."""
    from onnx import numpy_helper

    from export.rebuild import Rebuilt

    model = build_from(shipped).eval()
    state = model.state_dict()
    after: dict[str, str] = {}  # conv module -> the BatchNorm that follows it in the same Sequential
    for name, mod in model.named_modules():
        if isinstance(mod, nn.Sequential):
            kids = list(mod.named_children())
            for (a, ma), (b, mb) in zip(kids, kids[1:]):
                if isinstance(ma, nn.Conv2d) and isinstance(mb, nn.BatchNorm2d):
                    after[f"{name}.{a}" if name else a] = f"{name}.{b}" if name else b
    written: set[str] = set()
    fused: list[str] = []
    with torch.no_grad():
        for t in shipped.proto.graph.initializer:
            key = t.name.removeprefix("model.")
            if key.endswith(".weight_bias") and key[:-len(".weight_bias")] in after:
                bn = after[key[:-len(".weight_bias")]]
                key = f"{bn}.bias"
                fused.append(bn)
            elif key not in state:
                continue
            value = numpy_helper.to_array(t)
            if tuple(value.shape) != tuple(state[key].shape):
                return None
            state[key].copy_(torch.from_numpy(value.copy()))
            written.add(key)
    bn_weights = {f"{bn}.weight" for bn in fused}
    missing = [k for k, _ in model.named_parameters() if k not in written and k not in bn_weights]
    if missing:
        return None
    for bn in fused:
        mod = model.get_submodule(bn)
        assert isinstance(mod, nn.BatchNorm2d) and mod.running_mean is not None and mod.running_var is not None
        with torch.no_grad():
            mod.weight.fill_(1.0)
            mod.running_mean.zero_()
            mod.running_var.fill_(float(torch.tensor(1.0) - torch.tensor(mod.eps)))
    return Rebuilt(FAMILY, shipped, model.eval(), (), tuple(fused), "identity")
