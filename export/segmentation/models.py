"""The trunk-segmentation architectures by name, and loading weights into them.

``build_model(arch)`` gives a plain-torch module whose ``forward(images)`` returns
``{"out": [B,1,H,W] logits}`` (torchvision's segmentation convention). ``load_weights`` accepts
our checkpoints and bare torchvision-format state_dicts alike and names what does not fit.
"""

from __future__ import annotations

import torch
from torch import nn

from runtime.errors import ModelError

from .deeplabv3 import DeepLabV3
from .lraspp import LRASPP

ARCHS: dict[str, str] = {
    "lraspp": "LR-ASPP MobileNetV3-Large (dilated), torchvision lraspp_mobilenet_v3_large names",
    "deeplabv3": "DeepLabV3 ResNet50 (output stride 8, ASPP 12/24/36), torchvision deeplabv3_resnet50 names",
}

# Per architecture, the cheapest keys that tell it apart in a state_dict.
_SIGNATURE = {"lraspp": "classifier.cbr.0.weight", "deeplabv3": "classifier.0.project.0.weight"}


def build_model(arch: str, num_classes: int = 1, **kwargs) -> nn.Module:
    if arch == "lraspp":
        return LRASPP(num_classes=num_classes, **kwargs)
    if arch == "deeplabv3":
        return DeepLabV3(num_classes=num_classes, **kwargs)
    raise ModelError(f"unknown segmentation architecture {arch!r}; choose one of {', '.join(ARCHS)}")


def arch_of_state_dict(state: dict) -> str | None:
    for arch, key in _SIGNATURE.items():
        if key in state:
            return arch
    return None


def load_weights(model: nn.Module, arch: str, state: dict, where: str) -> None:
    """``strict`` load of ``state`` into ``model``; a wrong architecture is a clear ModelError.

    The auxiliary head (``aux_classifier.*``) is dropped when the model has none: it is a training
    aid of torchvision's DeepLabV3 and never part of the exported graph.
    """
    found = arch_of_state_dict(state)
    if found is not None and found != arch:
        raise ModelError(f"{where}: checkpoint holds a {found!r} model, not {arch!r}")
    own = model.state_dict()
    if not any(k.startswith("aux_classifier.") for k in own):
        state = {k: v for k, v in state.items() if not k.startswith("aux_classifier.")}
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    if missing or unexpected:
        raise ModelError(f"{where}: weights do not fit architecture {arch!r} ({len(missing)} missing, e.g. "
                         f"{missing[:2]}; {len(unexpected)} unexpected, e.g. {unexpected[:2]})")
    wrong = [(k, tuple(v.shape), tuple(own[k].shape)) for k, v in state.items()
             if tuple(v.shape) != tuple(own[k].shape)]
    if wrong:
        k, got, want = wrong[0]
        raise ModelError(f"{where}: {len(wrong)} tensors have the wrong shape for {arch!r}, e.g. {k} {got} "
                         f"(want {want}; other num_classes or width?)")
    model.load_state_dict(state, strict=True)


class LogitsOnly(nn.Module):
    """Wraps a torchvision-style model so ``forward`` returns the ``out`` tensor (for ONNX export)."""

    def __init__(self, model: nn.Module) -> None:
        super().__init__()
        self.model = model

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        return self.model(images)["out"]
