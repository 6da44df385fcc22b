"""YOLOv7-tiny and YOLOv7 as layer tables that follow the official ``cfg/training/*.yaml``.

Each row is ``(from, module, args)`` as in the official configs (``from`` -1 = previous layer,
a list = several layers concatenated); :func:`build` turns a table into a ``YoloModel`` whose
``forward`` returns the raw head maps ``[B, na, ny, nx, 5 + nc]``, P3 first (logits, the training
layout and the official default export layout). Decoding to boxes lives in :mod:`.decode`.

``yolov7-tiny-p3`` is yolov7-tiny with its detection head on the P3/8 map only: every entrance hole
is a few pixels wide, so the strided P4/P5 path after the P3 output (layers 58-73 and their two
detection convs, about a quarter of the tiny model's time per tile) finds nothing that P3 cannot.
The backbone and the top-down path that feed P3 are the tiny model's own, layer for layer, so a
trained yolov7-tiny hands its weights on (:func:`transfer`). It is still a YOLOv7 the official code
describes: a cfg whose ``IDetect`` reads one layer and has one row of anchors.
"""

from __future__ import annotations

import math
from typing import cast

import torch
from torch import nn

from .blocks import MP, SP, SPPCSPC, Concat, Conv, ImplicitA, ImplicitM, RepConv, Upsample
from .shading import LocalGain, ShadingGain

OFFICIAL_ANCHORS = {
    "yolov7-tiny": ((10, 13, 16, 30, 33, 23), (30, 61, 62, 45, 59, 119), (116, 90, 156, 198, 373, 326)),
    "yolov7": ((12, 16, 19, 36, 40, 28), (36, 75, 76, 55, 72, 146), (142, 110, 192, 243, 459, 401)),
}
STRIDES = (8, 16, 32)
# one layer: (from: -1 previous, an absolute index, or a list of them), module name, its arguments
Row = tuple[int | list[int], str, tuple[int, ...]]


def _elan_tiny(c: int, out: int) -> list[Row]:
    """yolov7-tiny ELAN: two 1x1 branches, two 3x3 on the second, concat of four, 1x1."""
    return [(-1, "Conv", (c, 1, 1)), (-2, "Conv", (c, 1, 1)), (-1, "Conv", (c, 3, 1)), (-1, "Conv", (c, 3, 1)),
            ([-1, -2, -3, -4], "Concat", ()), (-1, "Conv", (out, 1, 1))]


def _elan(c: int, out: int) -> list[Row]:
    """yolov7 backbone ELAN: 1x1, 1x1 + four 3x3, concat of -1, -3, -5, -6, 1x1."""
    return [(-1, "Conv", (c, 1, 1)), (-2, "Conv", (c, 1, 1))] + [(-1, "Conv", (c, 3, 1))] * 4 + [
        ([-1, -3, -5, -6], "Concat", ()), (-1, "Conv", (out, 1, 1))]


def _elan_head(c: int, c3: int, out: int) -> list[Row]:
    """yolov7 head ELAN-H: concat of all six branch outputs."""
    return [(-1, "Conv", (c, 1, 1)), (-2, "Conv", (c, 1, 1))] + [(-1, "Conv", (c3, 3, 1))] * 4 + [
        ([-1, -2, -3, -4, -5, -6], "Concat", ()), (-1, "Conv", (out, 1, 1))]


def _mp_down(c: int) -> list[Row]:
    """yolov7 transition: max-pool branch + strided-conv branch, concatenated."""
    return [(-1, "MP", ()), (-1, "Conv", (c, 1, 1)), (-3, "Conv", (c, 1, 1)), (-1, "Conv", (c, 3, 2)),
            ([-1, -3], "Concat", ())]


def tiny_table() -> list[Row]:
    t: list[Row] = [(-1, "Conv", (32, 3, 2)), (-1, "Conv", (64, 3, 2))]  # 0-P1/2, 1-P2/4
    t += _elan_tiny(32, 64)  # 7
    t += [(-1, "MP", ())] + _elan_tiny(64, 128)  # 8-P3/8 .. 14
    t += [(-1, "MP", ())] + _elan_tiny(128, 256)  # 15-P4/16 .. 21
    t += [(-1, "MP", ())] + _elan_tiny(256, 512)  # 22-P5/32 .. 28
    # head: SPPCSPC written out as in yolov7-tiny.yaml (29..37)
    t += [(-1, "Conv", (256, 1, 1)), (-2, "Conv", (256, 1, 1)), (-1, "SP", (5,)), (-2, "SP", (9,)), (-3, "SP", (13,)),
          ([-1, -2, -3, -4], "Concat", ()), (-1, "Conv", (256, 1, 1)), ([-1, -7], "Concat", ()),
          (-1, "Conv", (256, 1, 1))]  # 37
    t += [(-1, "Conv", (128, 1, 1)), (-1, "Upsample", ()), (21, "Conv", (128, 1, 1)), ([-1, -2], "Concat", ())]
    t += _elan_tiny(64, 128)  # 47
    t += [(-1, "Conv", (64, 1, 1)), (-1, "Upsample", ()), (14, "Conv", (64, 1, 1)), ([-1, -2], "Concat", ())]
    t += _elan_tiny(32, 64)  # 57
    t += [(-1, "Conv", (128, 3, 2)), ([-1, 47], "Concat", ())]
    t += _elan_tiny(64, 128)  # 65
    t += [(-1, "Conv", (256, 3, 2)), ([-1, 37], "Concat", ())]
    t += _elan_tiny(128, 256)  # 73
    t += [(57, "Conv", (128, 3, 1)), (65, "Conv", (256, 3, 1)), (73, "Conv", (512, 3, 1))]  # 74, 75, 76
    t += [([74, 75, 76], "IDetect", ())]
    return t


def yolov7_table() -> list[Row]:
    t: list[Row] = [(-1, "Conv", (32, 3, 1)), (-1, "Conv", (64, 3, 2)), (-1, "Conv", (64, 3, 1)),
                    (-1, "Conv", (128, 3, 2))]
    t += _elan(64, 256)  # 11
    t += _mp_down(128) + _elan(128, 512)  # 16-P3/8, 24
    t += _mp_down(256) + _elan(256, 1024)  # 29-P4/16, 37
    t += _mp_down(512) + _elan(256, 1024)  # 42-P5/32, 50
    t += [(-1, "SPPCSPC", (512,))]  # 51
    t += [(-1, "Conv", (256, 1, 1)), (-1, "Upsample", ()), (37, "Conv", (256, 1, 1)), ([-1, -2], "Concat", ())]
    t += _elan_head(256, 128, 256)  # 63
    t += [(-1, "Conv", (128, 1, 1)), (-1, "Upsample", ()), (24, "Conv", (128, 1, 1)), ([-1, -2], "Concat", ())]
    t += _elan_head(128, 64, 128)  # 75
    t += [(-1, "MP", ()), (-1, "Conv", (128, 1, 1)), (-3, "Conv", (128, 1, 1)), (-1, "Conv", (128, 3, 2)),
          ([-1, -3, 63], "Concat", ())]
    t += _elan_head(256, 128, 256)  # 88
    t += [(-1, "MP", ()), (-1, "Conv", (256, 1, 1)), (-3, "Conv", (256, 1, 1)), (-1, "Conv", (256, 3, 2)),
          ([-1, -3, 51], "Concat", ())]
    t += _elan_head(512, 256, 512)  # 101
    t += [(75, "RepConv", (256, 3, 1)), (88, "RepConv", (512, 3, 1)), (101, "RepConv", (1024, 3, 1))]
    t += [([102, 103, 104], "IDetect", ())]
    return t


def tiny_p3_table() -> list[Row]:
    """yolov7-tiny up to its P3 output (layer 57), then its P3 detection conv (74 there) and the head."""
    return tiny_table()[:58] + [(57, "Conv", (128, 3, 1)), ([58], "IDetect", ())]


ARCHITECTURES = {"yolov7-tiny": (tiny_table, "leaky"), "yolov7": (yolov7_table, "silu"),
                 "yolov7-tiny-p3": (tiny_p3_table, "leaky")}
# an architecture whose layers are a subset of another's: (parent, {own layer: parent layer} where they differ)
PARENTS: dict[str, tuple[str, dict[int, int]]] = {"yolov7-tiny-p3": ("yolov7-tiny", {58: 74, 59: 77})}


def levels(arch: str) -> int:
    """How many detection levels (P3, P4, P5 in turn) ``arch`` has."""
    if arch not in ARCHITECTURES:
        raise ValueError(f"unknown architecture {arch!r}; choose from {', '.join(ARCHITECTURES)}")
    src = ARCHITECTURES[arch][0]()[-1][0]
    return len(src) if isinstance(src, list) else 1


class IDetect(nn.Module):
    """Detection head (P3, P4, P5 or fewer levels, one row of anchors each) with implicit add/multiply;
    returns raw maps [B, na, ny, nx, no]."""

    anchors: torch.Tensor  # buffers, registered in __init__
    stride: torch.Tensor

    def __init__(self, nc: int, anchors: torch.Tensor, ch: list[int]):
        super().__init__()
        self.nc, self.no, self.nl, self.na = nc, nc + 5, anchors.shape[0], anchors.shape[1]
        self.register_buffer("anchors", anchors.float().clone())  # [nl, na, 2] pixels
        self.register_buffer("stride", torch.tensor(STRIDES[:self.nl], dtype=torch.float32))
        self.m = nn.ModuleList(nn.Conv2d(c, self.no * self.na, 1) for c in ch)
        self.ia = nn.ModuleList(ImplicitA(c) for c in ch)
        self.im = nn.ModuleList(ImplicitM(self.no * self.na) for _ in ch)

    def init_biases(self, image_px: int = 640) -> None:
        for conv, s in zip(cast("list[nn.Conv2d]", self.m), STRIDES):
            assert conv.bias is not None  # nn.Conv2d has one by default
            b = conv.bias.detach().view(self.na, -1)
            b[:, 4] += math.log(8 / (image_px / s) ** 2)
            b[:, 5:] += math.log(0.6 / max(self.nc - 0.99, 0.01))
            conv.bias = nn.Parameter(b.view(-1))

    def forward(self, xs: list[torch.Tensor]) -> list[torch.Tensor]:
        out = []
        for i, x in enumerate(xs):
            y = self.im[i](self.m[i](self.ia[i](x)))
            b, _, ny, nx = y.shape
            out.append(y.view(b, self.na, self.no, ny, nx).permute(0, 1, 3, 4, 2).contiguous())
        return out


class YoloModel(nn.Module):
    def __init__(self, arch: str, layers: nn.ModuleList, sources: list, nc: int, names: tuple[str, ...],
                 input_gain: ShadingGain | None = None):
        super().__init__()
        self.arch, self.nc, self.names = arch, nc, names
        self.gain = LocalGain(input_gain) if input_gain is not None else None  # first step, in the graph
        self.layers = layers
        self.sources = sources
        self.keep = {j for s in sources for j in (s if isinstance(s, list) else [s]) if j >= 0}

    @property
    def head(self) -> IDetect:
        return cast(IDetect, self.layers[-1])

    @property
    def input_gain(self) -> ShadingGain | None:
        return self.gain.settings if self.gain is not None else None

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        if self.gain is not None:
            x = self.gain(x)
        saved: dict[int, torch.Tensor] = {}
        inp: torch.Tensor | list[torch.Tensor]
        for i, (layer, src) in enumerate(zip(self.layers, self.sources)):
            if isinstance(src, list):
                inp = [x if j == -1 else saved[j] for j in src]
            else:
                inp = x if src == -1 else saved[src]
            x = layer(inp)
            if i in self.keep:
                saved[i] = x
        return cast("list[torch.Tensor]", x)  # the head's output


def build(arch: str = "yolov7-tiny", nc: int = 1, anchors=None, names: tuple[str, ...] = ("hole",),
          image_px: int = 640, input_gain: dict | ShadingGain | None = None) -> YoloModel:
    """Build ``arch`` for ``nc`` classes; ``anchors`` as one row of 6 pixel values per level (P3, P4,
    P5; ``levels(arch)`` rows); ``input_gain`` (settings of :mod:`.shading`, a dict as checkpoints
    keep them) puts the local shading gain in front of the first layer."""
    nl = levels(arch)
    table_fn, act = ARCHITECTURES[arch]
    anchors = OFFICIAL_ANCHORS[PARENTS.get(arch, (arch,))[0]][:nl] if anchors is None else anchors
    anchor_t = torch.tensor(anchors, dtype=torch.float32)
    if anchor_t.ndim != 2 or anchor_t.shape[0] != nl or anchor_t.shape[1] % 2 or not anchor_t.shape[1]:
        raise ValueError(f"{arch} needs {nl} rows of anchors (w, h pairs in px, P3 first), got {anchors}")
    anchor_t = anchor_t.view(nl, -1, 2)
    channels: list[int] = []
    layers: list[nn.Module] = []
    sources: list[int | list[int]] = []
    for i, (src, kind, args) in enumerate(table_fn()):
        # absolute layer indices, so forward needs no relative arithmetic
        absolute = [i + j if j < 0 else j for j in src] if isinstance(src, list) else (i + src if src < 0 else src)
        # input channels per source; the first layer reads the image
        cins = [channels[j] for j in (absolute if isinstance(absolute, list) else [absolute])] if i else [3]
        layer: nn.Module
        if kind == "Conv":
            layer, cout = Conv(cins[0], args[0], args[1], args[2], act=act), args[0]
        elif kind == "RepConv":
            layer, cout = RepConv(cins[0], args[0], args[1], args[2], act=act), args[0]
        elif kind == "SPPCSPC":
            layer, cout = SPPCSPC(cins[0], args[0], act=act), args[0]
        elif kind == "MP":
            layer, cout = MP(), cins[0]
        elif kind == "SP":
            layer, cout = SP(args[0]), cins[0]
        elif kind == "Upsample":
            layer, cout = Upsample(), cins[0]
        elif kind == "Concat":
            layer, cout = Concat(), sum(cins)
        elif kind == "IDetect":
            layer, cout = IDetect(nc, anchor_t, cins), 0
        else:  # pragma: no cover - tables are fixed above
            raise ValueError(kind)
        if i == 0:
            absolute = -1
        layers.append(layer)
        sources.append(absolute if isinstance(absolute, list) or absolute != i - 1 else -1)
        channels.append(cout)
    gain = ShadingGain.from_dict(input_gain) if isinstance(input_gain, dict) else input_gain
    model = YoloModel(arch, nn.ModuleList(layers), sources, nc, tuple(names), gain)
    model.head.init_biases(image_px)
    return model


def transfer(source: YoloModel, arch: str) -> YoloModel:
    """A new ``arch`` model (a subset of ``source``'s architecture, ``PARENTS``) carrying ``source``'s
    weights, classes, input gain and the anchors of the levels it keeps: its outputs are exactly
    ``source``'s first ``levels(arch)`` maps. Every tensor of the new model must come from the source."""
    parent, moved = PARENTS.get(arch, (arch, {}))
    if source.arch != parent:
        raise ValueError(f"cannot carry {source.arch} weights into {arch} (its layers are those of {parent})")
    nl = levels(arch)
    anchors = source.head.anchors[:nl].reshape(nl, -1).tolist()
    target = build(arch, nc=source.nc, anchors=anchors, names=source.names, input_gain=source.input_gain)
    old = source.state_dict()
    state = {}
    head = f"layers.{len(target.layers) - 1}."
    for key, value in target.state_dict().items():
        if key in (head + "anchors", head + "stride"):  # the kept levels' own, set by build
            state[key] = value
            continue
        _, index, rest = key.split(".", 2) if key.startswith("layers.") else ("", "", key)
        src_key = f"layers.{moved.get(int(index), int(index))}.{rest}" if index else key
        if src_key not in old or old[src_key].shape != value.shape:
            raise ValueError(f"{source.arch} has no tensor {src_key} of shape {list(value.shape)} for {arch}'s {key}")
        state[key] = old[src_key]
    target.load_state_dict(state)
    return target
