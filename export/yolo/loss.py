"""YOLO loss with the YOLOv5/YOLOv7 label assignment (``ComputeLoss`` of the official repo, not OTA).

Assignment: a target is given to every anchor whose width/height ratio to it is below
``anchor_t`` (4.0) on every scale, and to the grid cell holding its centre plus the two nearest
neighbouring cells (offset 0.5). Box loss 1 - CIoU; objectness BCE against
``(1 - obj_iou_ratio) + obj_iou_ratio * IoU`` (detached; the official ``model.gr``, 1.0 = the IoU itself);
class BCE on the assigned anchors (also with one class, so that end2end ``obj * cls`` scores
stay meaningful).

Why the ratio is a setting: with the IoU as the target, a 4.5 px hole found one pixel off has an IoU
near 0.6, so the score of a plainly found hole saturates at 0.6-0.8 and a counting cut there throws
half of them away (the 2026-12-25 P3 file: median true-hole score 0.645, 99th percentile 0.81). For
entrance holes only the centre matters (matched within a tolerance), so a lower ratio lets the score say
"a hole is here" instead of "a hole is here and its box is exact".

Targets are ``[n, 6]``: image index, class, cx, cy, w, h in input pixels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import torch
from torch import nn

if TYPE_CHECKING:
    from .model import YoloModel


@dataclass(frozen=True)
class LossGains:
    box: float = 0.05
    obj: float = 1.0
    cls: float = 0.5
    anchor_t: float = 4.0
    balance: tuple[float, float, float] = (4.0, 1.0, 0.4)
    obj_iou_ratio: float = 1.0  # objectness target (1 - r) + r * IoU; 1.0 = the official default

    def __post_init__(self) -> None:
        if not 0.0 <= self.obj_iou_ratio <= 1.0:
            raise ValueError(f"obj_iou_ratio must be within [0, 1], got {self.obj_iou_ratio}")


def bbox_ciou(a: torch.Tensor, b: torch.Tensor, eps: float = 1e-7) -> torch.Tensor:
    """Complete IoU of matching rows of two [n, 4] cx, cy, w, h tensors."""
    a1, a2 = a[:, :2] - a[:, 2:] / 2, a[:, :2] + a[:, 2:] / 2
    b1, b2 = b[:, :2] - b[:, 2:] / 2, b[:, :2] + b[:, 2:] / 2
    inter = (torch.min(a2, b2) - torch.max(a1, b1)).clamp(0).prod(1)
    w1, h1, w2, h2 = a[:, 2], a[:, 3] + eps, b[:, 2], b[:, 3] + eps
    union = w1 * h1 + w2 * h2 - inter + eps
    iou = inter / union
    cw_ch = torch.max(a2, b2) - torch.min(a1, b1)
    c2 = (cw_ch ** 2).sum(1) + eps
    rho2 = ((a[:, :2] - b[:, :2]) ** 2).sum(1)
    v = (4 / math.pi ** 2) * (torch.atan(w2 / h2) - torch.atan(w1 / h1)) ** 2
    with torch.no_grad():
        alpha = v / (v - iou + (1 + eps))
    return iou - (rho2 / c2 + v * alpha)


class YoloLoss:
    def __init__(self, model: YoloModel, image_px: int, gains: LossGains = LossGains()):
        head = model.head
        self.na, self.nc, self.nl = head.na, head.nc, head.nl
        self.anchors = head.anchors  # pixels
        self.strides = [float(s) for s in head.stride]
        self.g = gains
        self.box_gain = gains.box * 3 / self.nl
        self.obj_gain = gains.obj * (image_px / 640) ** 2 * 3 / self.nl
        self.cls_gain = gains.cls * max(self.nc, 1) / 80 * 3 / self.nl
        self.bce = nn.BCEWithLogitsLoss()

    def __call__(self, preds: list[torch.Tensor], targets: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Total loss (times batch size, as the official trainer) and its parts [box, obj, cls]."""
        lbox = torch.zeros(1)
        lobj = torch.zeros(1)
        lcls = torch.zeros(1)
        for i, p in enumerate(preds):
            b, a, gj, gi, tbox, tcls, anch = self._assign(i, p, targets)
            tobj = torch.zeros(p.shape[:4], dtype=p.dtype)
            if b.numel():
                ps = p[b, a, gj, gi]
                pxy = ps[:, :2].sigmoid() * 2 - 0.5
                pwh = (ps[:, 2:4].sigmoid() * 2) ** 2 * anch
                iou = bbox_ciou(torch.cat((pxy, pwh), 1), tbox)
                lbox = lbox + (1.0 - iou).mean()
                r = self.g.obj_iou_ratio
                tobj[b, a, gj, gi] = ((1.0 - r) + r * iou.detach().clamp(0)).to(tobj.dtype)
                t = torch.zeros_like(ps[:, 5:])
                t[torch.arange(len(tcls)), tcls] = 1.0
                lcls = lcls + self.bce(ps[:, 5:], t)
            lobj = lobj + self.bce(p[..., 4], tobj) * self.g.balance[i]
        lbox, lobj, lcls = lbox * self.box_gain, lobj * self.obj_gain, lcls * self.cls_gain
        bs = preds[0].shape[0]
        return (lbox + lobj + lcls) * bs, torch.cat((lbox, lobj, lcls)).detach()

    def _assign(self, i: int, p: torch.Tensor, targets: torch.Tensor):
        _, na, ny, nx, _ = p.shape
        stride = self.strides[i]
        anchors = self.anchors[i] / stride  # grid units
        nt = targets.shape[0]
        empty = torch.zeros(0, dtype=torch.long)
        if nt == 0:
            return empty, empty, empty, empty, torch.zeros(0, 4), empty, torch.zeros(0, 2)
        t = targets.clone()
        t[:, 2:6] /= stride
        ai = torch.arange(na).float().view(na, 1).repeat(1, nt)
        t = torch.cat((t.repeat(na, 1, 1), ai[:, :, None]), 2)  # [na, nt, 7]
        r = t[:, :, 4:6] / anchors[:, None]
        keep = torch.max(r, 1 / r).max(2)[0] < self.g.anchor_t
        t = t[keep]
        if not len(t):
            return empty, empty, empty, empty, torch.zeros(0, 4), empty, torch.zeros(0, 2)
        g = 0.5
        off = torch.tensor([[0, 0], [1, 0], [0, 1], [-1, 0], [0, -1]], dtype=torch.float32) * g
        gxy = t[:, 2:4]
        gxi = torch.tensor([nx, ny], dtype=torch.float32) - gxy
        # also the neighbouring cell on the side of the centre: left, top, right, bottom
        left, top = ((gxy % 1 < g) & (gxy > 1)).T
        right, bottom = ((gxi % 1 < g) & (gxi > 1)).T
        sel = torch.stack((torch.ones_like(left), left, top, right, bottom))
        t = t.repeat((5, 1, 1))[sel]
        offsets = (torch.zeros_like(gxy)[None] + off[:, None])[sel]
        b, c = t[:, 0].long(), t[:, 1].long()
        gxy, gwh = t[:, 2:4], t[:, 4:6]
        gij = (gxy - offsets).long()
        gi = gij[:, 0].clamp(0, nx - 1)
        gj = gij[:, 1].clamp(0, ny - 1)
        a = t[:, 6].long()
        tbox = torch.cat((gxy - torch.stack((gi, gj), 1).float(), gwh), 1)
        # predictions are decoded in grid units here: pwh uses anchors in grid units
        return b, a, gj, gi, tbox, c, anchors[a]
