"""LR-ASPP with a MobileNetV3-Large backbone (dilated last stage): the edge trunk model.

Plain torch; parameter names equal torchvision's ``lraspp_mobilenet_v3_large(num_classes=1)``:
``backbone.{0..16}.*`` (the MobileNetV3 feature layers), ``classifier.cbr``, ``classifier.scale``,
``classifier.low_classifier``, ``classifier.high_classifier``. The low-level branch taps the
output of layer 4 (stride 8, 40 ch), the high-level branch the last layer (stride 16, 960 ch).
``width_mult`` (< 1 for a lighter variant) scales every channel count as torchvision does.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import torch.nn.functional as F
from torch import Tensor, nn

BN_EPS = 0.001  # torchvision's MobileNetV3 BatchNorm eps (momentum is not part of the weights)


def make_divisible(v: float, divisor: int = 8) -> int:
    new_v = max(divisor, int(v + divisor / 2) // divisor * divisor)
    return new_v + divisor if new_v < 0.9 * v else new_v


@dataclass(frozen=True)
class Block:
    cin: int
    kernel: int
    expanded: int
    cout: int
    use_se: bool
    hardswish: bool
    stride: int
    dilation: int


def large_blocks(width_mult: float = 1.0, dilation: int = 2) -> list[Block]:
    """The 15 inverted-residual blocks of MobileNetV3-Large (paper table 1)."""
    rows = [
        (16, 3, 16, 16, False, False, 1, 1), (16, 3, 64, 24, False, False, 2, 1),
        (24, 3, 72, 24, False, False, 1, 1), (24, 5, 72, 40, True, False, 2, 1),
        (40, 5, 120, 40, True, False, 1, 1), (40, 5, 120, 40, True, False, 1, 1),
        (40, 3, 240, 80, False, True, 2, 1), (80, 3, 200, 80, False, True, 1, 1),
        (80, 3, 184, 80, False, True, 1, 1), (80, 3, 184, 80, False, True, 1, 1),
        (80, 3, 480, 112, True, True, 1, 1), (112, 3, 672, 112, True, True, 1, 1),
        (112, 5, 672, 160, True, True, 2, dilation), (160, 5, 960, 160, True, True, 1, dilation),
        (160, 5, 960, 160, True, True, 1, dilation),
    ]
    c = lambda n: make_divisible(n * width_mult)  # noqa: E731
    return [Block(c(a), k, c(e), c(o), se, hs, s, d) for a, k, e, o, se, hs, s, d in rows]


class ConvBNAct(nn.Sequential):
    def __init__(self, cin: int, cout: int, k: int = 1, stride: int = 1, groups: int = 1, dilation: int = 1,
                 act: type[nn.Module] | None = nn.Hardswish) -> None:
        pad = (k - 1) // 2 * dilation
        mods: list[nn.Module] = [nn.Conv2d(cin, cout, k, stride, pad, dilation=dilation, groups=groups, bias=False),
                                 nn.BatchNorm2d(cout, eps=BN_EPS)]
        if act is not None:
            mods.append(act(inplace=True))
        super().__init__(*mods)
        self.out_channels = cout


class SqueezeExcitation(nn.Module):
    def __init__(self, channels: int, squeeze: int) -> None:
        super().__init__()
        self.avgpool = nn.AdaptiveAvgPool2d(1)
        self.fc1 = nn.Conv2d(channels, squeeze, 1)
        self.fc2 = nn.Conv2d(squeeze, channels, 1)
        self.activation = nn.ReLU(inplace=True)
        self.scale_activation = nn.Hardsigmoid(inplace=True)

    def forward(self, x: Tensor) -> Tensor:
        s = self.scale_activation(self.fc2(self.activation(self.fc1(self.avgpool(x)))))
        return x * s


class InvertedResidual(nn.Module):
    def __init__(self, b: Block) -> None:
        super().__init__()
        act = nn.Hardswish if b.hardswish else nn.ReLU
        stride = 1 if b.dilation > 1 else b.stride
        self.use_res_connect = b.stride == 1 and b.cin == b.cout
        mods: list[nn.Module] = []
        if b.expanded != b.cin:
            mods.append(ConvBNAct(b.cin, b.expanded, 1, act=act))
        mods.append(ConvBNAct(b.expanded, b.expanded, b.kernel, stride, groups=b.expanded, dilation=b.dilation,
                              act=act))
        if b.use_se:
            mods.append(SqueezeExcitation(b.expanded, make_divisible(b.expanded // 4, 8)))
        mods.append(ConvBNAct(b.expanded, b.cout, 1, act=None))
        self.block = nn.Sequential(*mods)
        self.out_channels = b.cout
        self.is_downsampling = b.stride > 1

    def forward(self, x: Tensor) -> Tensor:
        y = self.block(x)
        return x + y if self.use_res_connect else y


def mobilenet_v3_large_features(width_mult: float = 1.0) -> nn.Sequential:
    blocks = large_blocks(width_mult)
    first = blocks[0].cin
    layers: list[nn.Module] = [ConvBNAct(3, first, 3, stride=2)]
    layers += [InvertedResidual(b) for b in blocks]
    layers.append(ConvBNAct(blocks[-1].cout, 6 * blocks[-1].cout, 1))
    for m in nn.Sequential(*layers).modules():
        if isinstance(m, nn.Conv2d):
            nn.init.kaiming_normal_(m.weight, mode="fan_out")
            if m.bias is not None:
                nn.init.zeros_(m.bias)
    return nn.Sequential(*layers)


class LRASPPHead(nn.Module):
    def __init__(self, low_channels: int, high_channels: int, num_classes: int, inter_channels: int = 128) -> None:
        super().__init__()
        self.cbr = nn.Sequential(nn.Conv2d(high_channels, inter_channels, 1, bias=False),
                                 nn.BatchNorm2d(inter_channels), nn.ReLU(inplace=True))
        self.scale = nn.Sequential(nn.AdaptiveAvgPool2d(1), nn.Conv2d(high_channels, inter_channels, 1, bias=False),
                                   nn.Sigmoid())
        self.low_classifier = nn.Conv2d(low_channels, num_classes, 1)
        self.high_classifier = nn.Conv2d(inter_channels, num_classes, 1)

    def forward(self, low: Tensor, high: Tensor) -> Tensor:
        x = self.cbr(high) * self.scale(high)
        x = F.interpolate(x, size=low.shape[-2:], mode="bilinear", align_corners=False)
        return self.low_classifier(low) + self.high_classifier(x)


class LRASPP(nn.Module):
    def __init__(self, num_classes: int = 1, width_mult: float = 1.0, inter_channels: int = 128) -> None:
        super().__init__()
        self.backbone = mobilenet_v3_large_features(width_mult)
        stages = [0] + [i for i, m in enumerate(self.backbone) if getattr(m, "is_downsampling", False)]
        stages.append(len(self.backbone) - 1)
        self.low_pos, self.high_pos = stages[-4], stages[-1]
        low, high = (cast("ConvBNAct | InvertedResidual", self.backbone[i]) for i in (self.low_pos, self.high_pos))
        self.classifier = LRASPPHead(low.out_channels, high.out_channels, num_classes, inter_channels)

    def forward(self, images: Tensor) -> dict[str, Tensor]:
        x, low = images, None
        for i, layer in enumerate(self.backbone):
            x = layer(x)
            if i == self.low_pos:
                low = x
        out = self.classifier(low, x)
        return {"out": F.interpolate(out, size=images.shape[-2:], mode="bilinear", align_corners=False)}


def lraspp_mobilenet_v3_large(num_classes: int = 1, width_mult: float = 1.0) -> LRASPP:
    return LRASPP(num_classes=num_classes, width_mult=width_mult)
