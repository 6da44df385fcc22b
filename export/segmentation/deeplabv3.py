"""DeepLabV3 with a ResNet50 backbone (output stride 8, ASPP): the thesis' trunk model (ch. 3).

Parameter names equal torchvision's ``deeplabv3_resnet50(num_classes=1, aux_loss=...)``:
``backbone.*``, ``classifier.0.convs.{0..4}``, ``classifier.0.project``, ``classifier.{1,2,4}``
and, with the auxiliary head, ``aux_classifier.{0,1,4}`` (362 keys without aux, 370 with).
``forward`` returns ``{"out": logits}`` (+ ``"aux"``), upsampled bilinearly to the input size.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from .resnet import ResNetFeatures


def _cbr(cin: int, cout: int, k: int = 1, dilation: int = 1) -> list[nn.Module]:
    pad = 0 if k == 1 else dilation
    return [nn.Conv2d(cin, cout, k, padding=pad, dilation=dilation, bias=False), nn.BatchNorm2d(cout),
            nn.ReLU(inplace=True)]


class ASPPPooling(nn.Sequential):
    """Image-level features: global average -> 1x1 conv -> broadcast back to the map size."""

    def __init__(self, cin: int, cout: int) -> None:
        super().__init__(nn.AdaptiveAvgPool2d(1), *_cbr(cin, cout))

    def forward(self, x: Tensor) -> Tensor:
        size = x.shape[-2:]
        for mod in self:
            x = mod(x)
        return F.interpolate(x, size=size, mode="bilinear", align_corners=False)


class ASPP(nn.Module):
    """Atrous spatial pyramid pooling: 1x1, three dilated 3x3, image pooling; concat; 1x1 project."""

    def __init__(self, cin: int, rates: tuple[int, int, int] = (12, 24, 36), cout: int = 256) -> None:
        super().__init__()
        branches: list[nn.Module] = [nn.Sequential(*_cbr(cin, cout))]
        branches += [nn.Sequential(*_cbr(cin, cout, 3, r)) for r in rates]
        branches.append(ASPPPooling(cin, cout))
        self.convs = nn.ModuleList(branches)
        self.project = nn.Sequential(*_cbr(len(branches) * cout, cout), nn.Dropout(0.5))

    def forward(self, x: Tensor) -> Tensor:
        return self.project(torch.cat([b(x) for b in self.convs], dim=1))


class DeepLabHead(nn.Sequential):
    def __init__(self, cin: int, num_classes: int, width: int = 256) -> None:
        super().__init__(ASPP(cin, cout=width), *_cbr(width, width, 3), nn.Conv2d(width, num_classes, 1))


class FCNHead(nn.Sequential):
    """The auxiliary head on layer3 (training aid only; not exported)."""

    def __init__(self, cin: int, num_classes: int) -> None:
        mid = cin // 4
        super().__init__(*_cbr(cin, mid, 3), nn.Dropout(0.1), nn.Conv2d(mid, num_classes, 1))


class DeepLabV3(nn.Module):
    def __init__(self, num_classes: int = 1, aux_loss: bool = False,
                 layers: tuple[int, int, int, int] = (3, 4, 6, 3), base: int = 64) -> None:
        super().__init__()
        self.backbone = ResNetFeatures(layers, dilate=(False, True, True), base=base)
        self.classifier = DeepLabHead(self.backbone.out_channels, num_classes, width=min(256, base * 4))
        self.aux_classifier = FCNHead(self.backbone.aux_channels, num_classes) if aux_loss else None

    def forward(self, images: Tensor) -> dict[str, Tensor]:
        size = images.shape[-2:]
        aux, feats = self.backbone(images)
        out = {"out": F.interpolate(self.classifier(feats), size=size, mode="bilinear", align_corners=False)}
        if self.aux_classifier is not None:
            out["aux"] = F.interpolate(self.aux_classifier(aux), size=size, mode="bilinear", align_corners=False)
        return out


def deeplabv3_resnet50(num_classes: int = 1, aux_loss: bool = False) -> DeepLabV3:
    return DeepLabV3(num_classes=num_classes, aux_loss=aux_loss)
