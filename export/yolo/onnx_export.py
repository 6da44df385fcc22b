"""ONNX export of a trained YOLOv7(-tiny) in the official layouts, with barkscan's contract.

Layouts (docs/interop.md section 1; the same files the official ``export.py`` writes):

========== =========================== ==============================================
layout     official flags              outputs
========== =========================== ==============================================
raw        (none)                      ``output`` [B,3,H/8,W/8,5+nc], ``output_p4``, ``output_p5`` (P3 only: ``output``)
grid       ``--grid``                  ``output`` [B,N,5+nc]  cx,cy,w,h px, obj, cls (sigmoid)
end2end    ``--grid --end2end --max-wh`` ``output`` [num_det,7] batch,x0,y0,x1,y1,cls,score
========== =========================== ==============================================

TorchScript exporter (``dynamo=False``), opset 12, input ``images`` float32 RGB / 255.
``quantize_int8`` writes a static QDQ int8 copy calibrated on real tiles (``export.quantize``).
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import warnings
from pathlib import Path

import numpy as np
import torch

from export.provenance import git_revision
from runtime.inference.contract import ModelContract

from .decode import End2EndExport, GridExport, RawExport

log = logging.getLogger(__name__)
LAYOUTS = {"raw": "yolov7_raw", "grid": "yolov7_grid", "end2end": "yolov7_end2end"}
OPSET = 12


def contract_for(model, layout: str, image_hw: tuple[int, int], hole_px: float | None, training_data: str,
                 end2end: dict | None = None) -> ModelContract:
    head = model.head
    anchors = head.anchors.reshape(head.nl, -1).tolist()
    extra = {"anchors": json.dumps([[round(v, 3) for v in row] for row in anchors]), "letterbox_pad": "114",
             "strides": json.dumps([int(s) for s in head.stride.tolist()])}
    if hole_px:
        extra["hole_px"] = f"{hole_px:.2f}"
    gain = getattr(model, "input_gain", None)
    if gain is not None:  # in the graph already; recorded so a rebuild puts it back (export/yolo/shading.py)
        extra["input_gain"] = json.dumps(gain.as_dict())
    for k, v in (end2end or {}).items():
        extra[f"end2end_{k}"] = str(v)
    return ModelContract(task="holes", output_kind=LAYOUTS[layout], input_name="images", output_name="output",
                         input_hw=(image_hw[0], image_hw[1]), stride=32, color="RGB", scale=1.0 / 255.0,
                         class_names=tuple(model.names), architecture=model.arch, training_data=training_data,
                         git_revision=git_revision(), date=_dt.date.today().isoformat(), extra=extra)


def write_metadata(path: Path, meta: dict[str, str]) -> None:
    import onnx

    m = onnx.load(str(path))
    del m.metadata_props[:]
    for k, v in meta.items():
        m.metadata_props.add(key=k, value=v)
    onnx.save(m, str(path))


def export_onnx(model, path: str | Path, layout: str = "grid", image_hw: tuple[int, int] = (256, 256),
                batch: int | None = 1, hole_px: float | None = None, training_data: str = "",
                max_wh: int = 640, conf: float = 0.25, iou: float = 0.45, max_det: int = 100,
                metadata: bool = True, dynamic_size: bool = False) -> Path:
    """Export ``model`` to ``path``; ``batch`` None gives a dynamic batch dimension, ``dynamic_size``
    a dynamic input height and width (any multiple of 32 runs; ``image_hw`` is the traced size and
    the contract's ``input_hw``, the tile side the runtime caps a fitted tile at)."""
    if layout not in LAYOUTS:
        raise ValueError(f"unknown layout {layout!r}; choose from {', '.join(LAYOUTS)}")
    h, w = image_hw
    if h % 32 or w % 32:
        raise ValueError(f"input {h}x{w} must be a multiple of 32")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    was_training = model.training
    model.eval()
    e2e = None
    wrapper: torch.nn.Module
    if layout == "raw":
        wrapper, outputs = RawExport(model), ["output", "output_p4", "output_p5"][:model.head.nl]
    elif layout == "grid":
        wrapper, outputs = GridExport(model), ["output"]
    else:
        wrapper, outputs = End2EndExport(model, max_det=max_det, iou=iou, conf=conf, max_wh=max_wh), ["output"]
        e2e = {"conf": conf, "iou": iou, "max_det": max_det, "max_wh": max_wh}
    dynamic = None
    if batch is None:
        dynamic = {"images": {0: "batch"}}
        if layout != "end2end":
            dynamic.update({o: {0: "batch"} for o in outputs})
    if dynamic_size:
        dynamic = dynamic or {}
        dynamic["images"] = {**dynamic.get("images", {}), 2: "height", 3: "width"}
        if layout == "raw":  # [B, 3, ny, nx, 5+nc] per level
            for o in outputs:
                dynamic[o] = {**dynamic.get(o, {}), 2: f"ny_{o}", 3: f"nx_{o}"}
        elif layout == "grid":  # [B, N, 5+nc]: N rows follow the input size
            dynamic["output"] = {**dynamic.get("output", {}), 1: "rows"}
    if layout == "end2end":
        dynamic = dict(dynamic or {}, output={0: "num_det"})
    wrapper.eval()  # the exporter restores the wrapper's mode afterwards, and with it the model's
    dummy = torch.zeros(batch or 1, 3, h, w)
    # the TorchScript exporter (as the official export.py) warns that it is legacy and about traced
    # shapes; both are expected here
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(wrapper, (dummy,), str(path), opset_version=OPSET, input_names=["images"],
                          output_names=outputs, dynamic_axes=dynamic, do_constant_folding=True, dynamo=False)
    model.train(was_training)
    if metadata:
        write_metadata(path, contract_for(model, layout, image_hw, hole_px, training_data, e2e).to_metadata())
    shape = [batch or "batch", 3] + (["height", "width"] if dynamic_size else [h, w])
    log.info("wrote %s (%s layout, input %s)", path, layout, shape)
    return path


class _TileReader:
    def __init__(self, name: str, tiles: list[np.ndarray]):
        self.name, self.tiles = name, list(tiles)

    def get_next(self):
        if not self.tiles:
            return None
        t = self.tiles.pop(0)
        return {self.name: (t.transpose(2, 0, 1)[None].astype(np.float32) / 255.0)}

    def rewind(self):  # pragma: no cover - ORT may call it
        pass


def _head_and_tail(m, head_channels: int) -> list[str]:
    """The 1x1 detection convs, one per level (their outputs are the box/objectness logits) and every node
    after them (sigmoid, grid, anchors, the concat of px boxes with 0..1 scores): kept float."""
    weights = {t.name: tuple(t.dims) for t in m.graph.initializer}
    head = [n.name for n in m.graph.node if n.op_type == "Conv" and len(n.input) > 1
            and weights.get(n.input[1], (0, 0, 0, 0))[0] == head_channels and weights[n.input[1]][2:] == (1, 1)]
    tail, frontier = set(head), {o for n in m.graph.node if n.name in head for o in n.output}
    while frontier:
        nxt = set()
        for n in m.graph.node:
            if n.name not in tail and frontier.intersection(n.input):
                tail.add(n.name)
                nxt.update(n.output)
        frontier = nxt
    return sorted(tail)


def _shading_gain(m) -> list[str]:
    """The input's shading gain (export/yolo/shading.py: a blur of the luma and a division): kept float,
    an 8-bit blur of a dark tile would lose the few grey levels the gain is there to stretch."""
    return [n.name for n in m.graph.node if "/gain/" in n.name]


def quantize_int8(src: str | Path, dst: str | Path, calibration_tiles: list[np.ndarray]) -> Path:
    """Static QDQ int8 (``export.quantize``) of the backbone and neck; the detection convs and the
    decode / NMS tail stay float. ``calibration_tiles`` are RGB uint8 at the model input size."""
    import onnx

    from export.quantize import quantize_qdq

    src, dst = Path(src), Path(dst)
    fp32 = onnx.load(str(src))
    meta = {p.key: p.value for p in fp32.metadata_props}
    head_channels = 3 * (5 + len(json.loads(meta.get("barkscan.class_names", '["hole"]'))))
    quantize_qdq(src, dst, _TileReader(fp32.graph.input[0].name, calibration_tiles),
                 op_types=["Conv", "MaxPool", "Concat", "LeakyRelu"],
                 exclude=lambda m: _head_and_tail(m, head_channels) + _shading_gain(m))
    if meta:
        meta["barkscan.extra.quantization"] = "int8 static QDQ, per-channel"
        write_metadata(dst, meta)
    return dst
