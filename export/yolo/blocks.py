"""Building blocks of YOLOv7 in plain torch (no torchvision), named as in the official configs.

``Conv`` is conv + batch-norm + activation (LeakyReLU(0.1) in yolov7-tiny, SiLU in yolov7);
``MP`` a 2x2 max-pool; ``SP`` a stride-1 max-pool that keeps the size; ``SPPCSPC`` the spatial
pyramid pooling block of yolov7; ``RepConv`` the 3x3 + 1x1 re-parameterisable conv of yolov7's
head; ``ImplicitA`` / ``ImplicitM`` the learned add / multiply vectors of the IDetect head.
"""

from __future__ import annotations

import torch
from torch import nn


def autopad(k: int, p: int | None = None) -> int:
    return k // 2 if p is None else p


def make_act(name: str) -> nn.Module:
    if name == "leaky":
        return nn.LeakyReLU(0.1, inplace=True)
    if name == "silu":
        return nn.SiLU(inplace=True)
    raise ValueError(f"unknown activation {name!r}")


class Conv(nn.Module):
    def __init__(self, c1: int, c2: int, k: int = 1, s: int = 1, p: int | None = None, act: str = "silu"):
        super().__init__()
        self.conv = nn.Conv2d(c1, c2, k, s, autopad(k, p), bias=False)
        self.bn = nn.BatchNorm2d(c2, eps=1e-3, momentum=0.03)
        self.act = make_act(act)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.act(self.bn(self.conv(x)))


class MP(nn.Module):
    def __init__(self, k: int = 2):
        super().__init__()
        self.m = nn.MaxPool2d(kernel_size=k, stride=k)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.m(x)


class SP(nn.Module):
    def __init__(self, k: int = 3):
        super().__init__()
        self.m = nn.MaxPool2d(kernel_size=k, stride=1, padding=k // 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.m(x)


class Concat(nn.Module):
    def forward(self, xs: list[torch.Tensor]) -> torch.Tensor:
        return torch.cat(xs, 1)


class Upsample(nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return nn.functional.interpolate(x, scale_factor=2.0, mode="nearest")


class SPPCSPC(nn.Module):
    """CSP spatial pyramid pooling (yolov7): pools 5/9/13 on one branch, a 1x1 shortcut on the other."""

    def __init__(self, c1: int, c2: int, e: float = 0.5, k: tuple[int, ...] = (5, 9, 13), act: str = "silu"):
        super().__init__()
        c_ = int(2 * c2 * e)
        self.cv1 = Conv(c1, c_, 1, act=act)
        self.cv2 = Conv(c1, c_, 1, act=act)
        self.cv3 = Conv(c_, c_, 3, act=act)
        self.cv4 = Conv(c_, c_, 1, act=act)
        self.m = nn.ModuleList(SP(x) for x in k)
        self.cv5 = Conv(4 * c_, c_, 1, act=act)
        self.cv6 = Conv(c_, c_, 3, act=act)
        self.cv7 = Conv(2 * c_, c2, 1, act=act)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x1 = self.cv4(self.cv3(self.cv1(x)))
        y1 = self.cv6(self.cv5(torch.cat([x1] + [m(x1) for m in self.m], 1)))
        return self.cv7(torch.cat((y1, self.cv2(x)), 1))


class RepConv(nn.Module):
    """3x3 conv-bn plus 1x1 conv-bn (plus identity-bn when shapes allow), summed, then SiLU."""

    def __init__(self, c1: int, c2: int, k: int = 3, s: int = 1, act: str = "silu"):
        super().__init__()
        self.dense = nn.Sequential(nn.Conv2d(c1, c2, k, s, k // 2, bias=False),
                                   nn.BatchNorm2d(c2, eps=1e-3, momentum=0.03))
        self.point = nn.Sequential(nn.Conv2d(c1, c2, 1, s, 0, bias=False), nn.BatchNorm2d(c2, eps=1e-3, momentum=0.03))
        self.identity = nn.BatchNorm2d(c2, eps=1e-3, momentum=0.03) if c1 == c2 and s == 1 else None
        self.act = make_act(act)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.dense(x) + self.point(x)
        if self.identity is not None:
            y = y + self.identity(x)
        return self.act(y)


class ImplicitA(nn.Module):
    def __init__(self, c: int):
        super().__init__()
        self.implicit = nn.Parameter(torch.zeros(1, c, 1, 1))
        nn.init.normal_(self.implicit, std=0.02)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.implicit + x


class ImplicitM(nn.Module):
    def __init__(self, c: int):
        super().__init__()
        self.implicit = nn.Parameter(torch.ones(1, c, 1, 1))
        nn.init.normal_(self.implicit, mean=1.0, std=0.02)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.implicit * x
