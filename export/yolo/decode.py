"""Torch decoding of the raw head maps, and the export wrappers for the official ONNX layouts.

Raw map rows are logits ``[x, y, w, h, obj, cls...]``; decoding (as the official Detect head):
``xy = (2*sigmoid - 0.5 + grid) * stride``, ``wh = (2*sigmoid)**2 * anchor``, obj and cls sigmoid.

* :class:`RawExport`   -> three outputs ``output`` [B,3,H/8,W/8,no], ``output_p4``, ``output_p5``
* :class:`GridExport`  -> ``output`` [B,N,no]: cx, cy, w, h (letterboxed px), obj, cls (sigmoids)
* :class:`End2EndExport` -> ``output`` [num_det,7]: batch_id, x0, y0, x1, y1, class_id, score
  via ONNX NonMaxSuppression (score = obj * cls), as ``export.py --grid --end2end --max-wh``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import torch
from torch import nn

if TYPE_CHECKING:
    from .model import YoloModel


def decode_maps(raw: list[torch.Tensor], anchors: torch.Tensor, strides=(8, 16, 32)) -> torch.Tensor:
    """Raw maps -> [B, N, no] (cx, cy, w, h in input px, obj, cls), P3 rows first."""
    out = []
    for i, x in enumerate(raw):
        b, na, ny, nx, no = x.shape
        yv, xv = torch.meshgrid(torch.arange(ny, dtype=x.dtype), torch.arange(nx, dtype=x.dtype), indexing="ij")
        grid = torch.stack((xv, yv), 2).view(1, 1, ny, nx, 2)
        y = x.sigmoid()
        xy = (y[..., 0:2] * 2.0 - 0.5 + grid) * float(strides[i])
        wh = (y[..., 2:4] * 2.0) ** 2 * anchors[i].view(1, na, 1, 1, 2)
        out.append(torch.cat((xy, wh, y[..., 4:]), -1).view(b, -1, no))
    return torch.cat(out, 1)


class RawExport(nn.Module):
    def __init__(self, model: nn.Module):
        super().__init__()
        self.model = model

    def forward(self, images: torch.Tensor):
        return tuple(self.model(images))


class GridExport(nn.Module):
    def __init__(self, model: YoloModel):
        super().__init__()
        self.model = model

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        return decode_maps(self.model(images), self.model.head.anchors)


class _OrtNms(torch.autograd.Function):
    """Emits ONNX NonMaxSuppression; the eager forward returns a plausible shape for tracing only."""

    @staticmethod
    def forward(ctx, boxes, scores, max_output, iou, score_threshold):
        b, _, n = scores.shape
        k = min(n, 100)
        batch = torch.arange(b).repeat_interleave(k)
        idx = torch.arange(k).repeat(b)
        return torch.stack((batch, torch.zeros_like(idx), idx), 1).to(torch.int64)

    @staticmethod
    def symbolic(g, boxes, scores, max_output, iou, score_threshold):
        return g.op("NonMaxSuppression", boxes, scores, max_output, iou, score_threshold)


class End2EndExport(nn.Module):
    """Grid decode + class-offset boxes (``max_wh``) + ONNX NMS, as the official ONNX_ORT module."""

    convert: torch.Tensor  # buffer, registered in __init__

    def __init__(self, model: YoloModel, max_det: int = 100, iou: float = 0.45, conf: float = 0.25,
                 max_wh: int = 640):
        super().__init__()
        self.model = model
        self.max_det, self.iou, self.conf, self.max_wh = max_det, iou, conf, max_wh
        self.register_buffer("convert", torch.tensor([[1, 0, 1, 0], [0, 1, 0, 1], [-0.5, 0, 0.5, 0], [0, -0.5, 0, 0.5]],
                                                     dtype=torch.float32))

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        x = decode_maps(self.model(images), self.model.head.anchors)
        boxes = x[:, :, :4] @ self.convert  # cxcywh -> xyxy
        scores = x[:, :, 5:] * x[:, :, 4:5]
        best, category = scores.max(2, keepdim=True)
        offset = boxes + category.float() * float(self.max_wh)
        keep = _OrtNms.apply(offset, best.transpose(1, 2).contiguous(),
                             torch.tensor([self.max_det]), torch.tensor([self.iou]), torch.tensor([self.conf]))
        b_idx, d_idx = keep[:, 0], keep[:, 2]
        sel_boxes = boxes[b_idx, d_idx]
        sel_cat = category[b_idx, d_idx].float()
        sel_score = best[b_idx, d_idx]
        return torch.cat((b_idx.unsqueeze(1).float(), sel_boxes, sel_cat, sel_score), 1)
