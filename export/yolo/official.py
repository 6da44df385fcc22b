"""Checkpoints of the official WongKinYiu/yolov7 repository, both ways (docs/interop.md section 6).

The official ``export.py``, ``detect.py`` and ``train.py --weights`` do ``ckpt = torch.load(w)`` and
use ``ckpt['ema']`` (when present) or ``ckpt['model']`` as a pickled ``models.yolo.Model``; they read
its ``yaml`` (train.py rebuilds the model from it), ``stride``, ``names``, ``model`` (an
``nn.Sequential`` whose layers carry ``i``, ``f``, ``type``, ``np``) and the head's ``nc``, ``no``,
``nl``, ``na``, ``anchors`` (divided by the stride), ``anchor_grid`` (pixels), ``m``, ``stride``, and
take ``.float().state_dict()``. Pickle stores a class by its module path, so such a file is written
here without the official code: the model is built from placeholder classes named
``models.yolo.Model``, ``models.common.Conv`` and so on (registered in ``sys.modules`` only while
``torch.save`` runs) that carry the instance attributes the official classes read; the official code
then unpickles them into its own classes.

Reading an official ``best.pt`` goes through :class:`_Unpickler`, which maps every ``models.*`` /
``utils.*`` class to an inert placeholder and allows only torch, collections and numpy
reconstructors: anything else in the pickle is refused, nothing in it is executed.

Our ``YoloModel`` (``layers.N``) and the official ``cfg/training/yolov7-tiny.yaml`` model
(``model.N``) share every state_dict key but one: ours keeps the anchors in pixels with a
``stride`` buffer, the official head keeps ``anchors`` / stride and ``anchor_grid`` in pixels.
Only yolov7-tiny is converted (our yolov7's RepConv names its branches differently).
"""

from __future__ import annotations

import copy
import importlib
import pickle
import sys
import types
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, cast

import torch
from torch import nn

from runtime.errors import ModelError

from .model import STRIDES, YoloModel, build, tiny_table
from .train import load_checkpoint, model_from_checkpoint

ARCH = "yolov7-tiny"
HEAD = 77  # index of yolov7-tiny's IDetect layer
BACKBONE_LAYERS = 29  # rows 0..28 of the cfg are its backbone, the rest its head
TINY_ACT = "nn.LeakyReLU(0.1)"
BARKSCAN_KEY = "barkscan"  # our extra entry in the official checkpoint (hole size, anchors); ignored there


# ------------------------------------------------------------------------------------- anchors

def anchors_to_official(anchors_px: torch.Tensor, strides=STRIDES) -> tuple[torch.Tensor, torch.Tensor]:
    """Our [nl, na, 2] pixel anchors -> the official head's ``anchors`` (divided by each level's
    stride, [nl, na, 2]) and ``anchor_grid`` (pixels, [nl, 1, na, 1, 1, 2])."""
    a = anchors_px.detach().float().clone()
    s = torch.tensor(strides, dtype=torch.float32).view(-1, 1, 1)
    return a / s, a.view(a.shape[0], 1, a.shape[1], 1, 1, 2).clone()


def anchors_from_official(anchors: torch.Tensor, anchor_grid: torch.Tensor | None = None, strides=STRIDES,
                          where: str = "checkpoint") -> torch.Tensor:
    """The official head's buffers -> our [nl, na, 2] pixel anchors. ``anchor_grid`` is the pixel
    copy; when both are there they must agree (half-precision checkpoints: to 1e-3 relative)."""
    a = anchors.detach().float()
    if a.ndim != 3 or a.shape[0] != len(strides) or a.shape[2] != 2:
        raise ModelError(f"{where}: head anchors have shape {list(a.shape)}, want [{len(strides)}, na, 2]")
    px = a * torch.tensor(strides, dtype=torch.float32).view(-1, 1, 1)
    if anchor_grid is not None:
        g = anchor_grid.detach().float().reshape(a.shape)
        if not torch.allclose(g, px, rtol=1e-3, atol=1e-3):
            raise ModelError(f"{where}: anchor_grid {g.reshape(len(strides), -1).tolist()} px is not anchors x "
                             f"stride {px.reshape(len(strides), -1).tolist()} px: not a yolov7-tiny head with strides "
                             f"{list(strides)}")
        px = g
    return px


# -------------------------------------------------------------------------------- placeholders

class _Placeholder(nn.Module):
    """Base of the stand-ins for the official classes: a container of attributes and submodules."""

    def forward(self, *args, **kwargs):
        raise ModelError(f"{type(self).__module__}.{type(self).__name__} is a stand-in for the official class; "
                         "run it with the official repository's code, or import it with export.yolo.official")


_PLACEHOLDERS: dict[tuple[str, str], type] = {}


def placeholder(module: str, name: str) -> type:
    """The stand-in class pickled (and unpickled) as ``module.name``."""
    key = (module, name)
    if key not in _PLACEHOLDERS:
        _PLACEHOLDERS[key] = type(name, (_Placeholder,), {"__module__": module, "__qualname__": name})
    return _PLACEHOLDERS[key]


def _new(module: str, name: str, **attrs: Any) -> nn.Module:
    m = placeholder(module, name)()
    for k, v in attrs.items():
        setattr(m, k, v)
    return m


@contextmanager
def _official_modules() -> Iterator[None]:
    """``models``, ``models.yolo`` and ``models.common`` in ``sys.modules`` holding the stand-ins,
    while pickling; whatever was there before is put back."""
    names = ("models", "models.yolo", "models.common")
    before = {n: sys.modules.get(n) for n in names}
    pkg = types.ModuleType("models")
    pkg.__path__ = []  # a package, as the official one
    mods = {"models": pkg, "models.yolo": types.ModuleType("models.yolo"),
            "models.common": types.ModuleType("models.common")}
    for (module, name), cls in _PLACEHOLDERS.items():
        if module in mods:
            setattr(mods[module], name, cls)
    pkg.yolo, pkg.common = mods["models.yolo"], mods["models.common"]  # type: ignore[attr-defined]
    sys.modules.update(mods)
    try:
        yield
    finally:
        for n, m in before.items():
            if m is None:
                sys.modules.pop(n, None)
            else:
                sys.modules[n] = m


# ----------------------------------------------------------------------- ours -> official format

def official_yaml(nc: int, anchors_px: torch.Tensor) -> dict:
    """The model dict of ``cfg/training/yolov7-tiny.yaml`` for ``nc`` classes and our anchors (in
    pixels, as the cfg writes them): what ``train.py`` rebuilds the model from (``ckpt['model'].yaml``)."""
    rows: list[list] = []
    for src, kind, args in tiny_table():
        f = list(src) if isinstance(src, list) else src
        if kind == "Conv":
            rows.append([f, 1, "Conv", [args[0], args[1], args[2], None, 1, TINY_ACT]])
        elif kind == "MP":
            rows.append([f, 1, "MP", []])
        elif kind == "SP":
            rows.append([f, 1, "SP", [args[0]]])
        elif kind == "Concat":
            rows.append([f, 1, "Concat", [1]])
        elif kind == "Upsample":
            rows.append([f, 1, "nn.Upsample", [None, 2, "nearest"]])
        elif kind == "IDetect":
            rows.append([f, 1, "IDetect", ["nc", "anchors"]])
        else:  # pragma: no cover - the tiny table holds only the kinds above
            raise ModelError(f"yolov7-tiny table row {kind!r} has no official module")
    anchors = [[round(float(v), 4) for v in row] for row in anchors_px.reshape(len(STRIDES), -1).tolist()]
    return {"nc": nc, "depth_multiple": 1.0, "width_multiple": 1.0, "anchors": anchors,
            "backbone": rows[:BACKBONE_LAYERS], "head": rows[BACKBONE_LAYERS:], "ch": 3}


def _save_list(rows: list[list]) -> list[int]:
    """The official ``Model.save``: every layer some later layer reads by index (parse_model)."""
    save: list[int] = []
    for i, (f, *_rest) in enumerate(rows):
        save.extend(x % i for x in ([f] if isinstance(f, int) else f) if x != -1)
    return sorted(save)


def _implicit(kind: str, tensor: torch.Tensor, mean: float) -> nn.Module:
    m = _new("models.common", kind, channel=int(tensor.shape[1]), mean=mean, std=0.02)
    m.implicit = nn.Parameter(tensor.detach().clone())
    return m


def _official_layer(i: int, row: list, ours: nn.Module, model: YoloModel) -> nn.Module:
    kind = row[2]
    m: nn.Module
    if kind == "Conv":
        m = _new("models.common", "Conv", conv=copy.deepcopy(ours.conv), bn=copy.deepcopy(ours.bn),
                 act=nn.LeakyReLU(0.1, inplace=True))
    elif kind in ("MP", "SP"):
        m = _new("models.common", kind, m=copy.deepcopy(ours.m))
    elif kind == "Concat":
        m = _new("models.common", "Concat", d=1)
    elif kind == "nn.Upsample":
        m = nn.Upsample(None, 2, "nearest")
    elif kind == "IDetect":
        head = model.head
        anchors, grid = anchors_to_official(head.anchors)
        m = _new("models.yolo", "IDetect", nc=head.nc, no=head.no, nl=head.nl, na=head.na,
                 grid=[torch.zeros(1)] * head.nl, m=copy.deepcopy(head.m))
        m.register_buffer("anchors", anchors)
        m.register_buffer("anchor_grid", grid)
        m.ia = nn.ModuleList(_implicit("ImplicitA", cast(torch.Tensor, ia.implicit), 0.0) for ia in head.ia)
        m.im = nn.ModuleList(_implicit("ImplicitM", cast(torch.Tensor, im.implicit), 1.0) for im in head.im)
        m.stride = torch.tensor(STRIDES, dtype=torch.float32)
    else:  # pragma: no cover
        raise ModelError(f"layer {i}: no official module for {kind!r}")
    # the attributes parse_model attaches (``type`` shadows nn.Module.type there too)
    for k, v in (("i", i), ("f", row[0]), ("type", f"{type(m).__module__}.{type(m).__qualname__}"),
                 ("np", sum(p.numel() for p in m.parameters()))):
        setattr(m, k, v)
    return m


def to_official(model: YoloModel) -> nn.Module:
    """Our yolov7-tiny as an official ``models.yolo.Model`` built from stand-ins (eval mode, float32)."""
    if model.arch != ARCH:
        raise ModelError(f"official checkpoints are written for {ARCH} only, this model is {model.arch}")
    if model.input_gain is not None:
        raise ModelError("this model divides out the local shading in its first step (export/yolo/shading.py), "
                         "which official YOLOv7 has no layer for; its official checkpoint would see other inputs")
    cfg = official_yaml(model.nc, model.head.anchors)
    rows = cfg["backbone"] + cfg["head"]
    layers = [_official_layer(i, row, ours, model) for i, (row, ours) in enumerate(zip(rows, model.layers))]
    top = _new("models.yolo", "Model", traced=False, yaml=cfg, yaml_file=f"{ARCH}.yaml",
               model=nn.Sequential(*layers), save=_save_list(rows), names=list(model.names),
               stride=torch.tensor(STRIDES, dtype=torch.float32), nc=model.nc)
    for p in top.parameters():  # as the official ModelEMA and strip_optimizer leave them: IDetect.fuse
        p.requires_grad_(False)  # (attempt_load) changes the head's conv in place
    return top.float().eval()


def official_state_dict(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Our state_dict keys and anchors -> the official model's (``layers.`` -> ``model.``)."""
    out = {}
    for k, v in state.items():
        if k == f"layers.{HEAD}.stride":
            continue
        if k == f"layers.{HEAD}.anchors":
            out[f"model.{HEAD}.anchors"], out[f"model.{HEAD}.anchor_grid"] = anchors_to_official(v)
            continue
        if not k.startswith("layers."):
            raise ModelError(f"state_dict key {k!r} is not under layers.")
        out["model." + k[len("layers."):]] = v
    return out


def write_official_checkpoint(ckpt: dict, out: str | Path) -> Path:
    """Our trainer checkpoint (``export.yolo.train``) -> an official-format ``best.pt``: ``model`` from
    our ``model`` weights, ``ema`` from our ``ema`` weights (what the official detect/export use),
    ``optimizer`` None (train.py --weights then starts a fresh run at epoch 0)."""
    model = model_from_checkpoint(ckpt, "model")
    ema = model_from_checkpoint(ckpt, "ema" if "ema" in ckpt else "model")
    hole_px = ckpt.get("hole_px")
    state = {"epoch": -1, "best_fitness": None, "training_results": None,
             "model": to_official(model), "ema": to_official(ema), "updates": int(ckpt.get("ema_updates", 0)),
             "optimizer": None, "wandb_id": None,
             BARKSCAN_KEY: {"hole_px": float(hole_px) if hole_px else None, "names": list(model.names),
                            "anchors_px": model.head.anchors.reshape(len(STRIDES), -1).tolist(),
                            "data": str(ckpt.get("data", ""))}}
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".partial")
    with _official_modules():
        torch.save(state, tmp)
    tmp.replace(out)
    return out


def write_official(weights: str | Path, out: str | Path) -> Path:
    return write_official_checkpoint(load_checkpoint(weights), out)


# ----------------------------------------------------------------------- official format -> ours

_ALLOWED = {
    ("collections", "OrderedDict"), ("builtins", "set"), ("builtins", "frozenset"),
    ("__builtin__", "set"), ("__builtin__", "frozenset"),  # protocol 2 names them so
    ("_codecs", "encode"),  # protocol 2 writes bytes (numpy arrays' data) as _codecs.encode(str, 'latin1')
    ("torch._utils", "_rebuild_tensor"), ("torch._utils", "_rebuild_tensor_v2"),
    ("torch._utils", "_rebuild_tensor_v3"), ("torch._utils", "_rebuild_parameter"),
    ("torch._utils", "_rebuild_parameter_with_state"), ("torch", "Size"), ("torch", "device"),
    ("torch.nn.parameter", "Parameter"),
    ("numpy.core.multiarray", "_reconstruct"), ("numpy._core.multiarray", "_reconstruct"),
    ("numpy.core.multiarray", "scalar"), ("numpy._core.multiarray", "scalar"),
    ("numpy", "ndarray"), ("numpy", "dtype"),
}


class _Unpickler(pickle.Unpickler):
    """Official ``models.*`` / ``utils.*`` classes -> stand-ins; torch, collections and numpy
    reconstructors as themselves; anything else refused (``where`` names the file)."""

    where = "checkpoint"

    def find_class(self, module: str, name: str):
        if module == "models" or module.startswith(("models.", "utils.")):
            return placeholder(module, name)
        if (module, name) in _ALLOWED:
            return super().find_class(module, name)
        if module == "torch" and isinstance(getattr(torch, name, None), torch.dtype):
            return getattr(torch, name)
        if module.startswith("numpy.dtypes") and name.endswith("DType"):
            return super().find_class(module, name)
        if module.startswith("torch.nn.modules."):
            obj = getattr(importlib.import_module(module), name, None)
            if isinstance(obj, type) and issubclass(obj, nn.Module):
                return obj
        raise ModelError(f"{self.where}: refusing to load the global {module}.{name}: an official YOLOv7 checkpoint "
                         "holds only models.*/utils.* classes, torch modules and tensors, collections and numpy "
                         "arrays; nothing else in a pickle is loaded")


def _pickle_module(where: str) -> types.ModuleType:
    mod = types.ModuleType("barkscan_official_pickle")
    unpickler = type("Unpickler", (_Unpickler,), {"where": where})
    mod.Unpickler = unpickler  # type: ignore[attr-defined]
    mod.load = lambda f, **kw: unpickler(f, **kw).load()  # type: ignore[attr-defined]  # legacy (non-zip) files
    return mod


def read_official(path: str | Path) -> dict:
    """An official checkpoint's dict, its models as stand-ins (never the official code, never other globals)."""
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"{path}: checkpoint not found")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=False, pickle_module=_pickle_module(str(path)))
    except ModelError:
        raise
    except Exception as err:  # zip / pickle errors of a file that is not a checkpoint
        raise ModelError(f"{path}: not a readable torch checkpoint ({type(err).__name__}: {err})") from err
    return ckpt if isinstance(ckpt, dict) else {"model": ckpt}


def _weights(ckpt: dict, where: str) -> tuple[dict[str, torch.Tensor], Any]:
    """(state_dict, the model object or None) of ``ema`` if present, else ``model``; a plain state_dict too."""
    if all(isinstance(v, torch.Tensor) for v in ckpt.values()) and ckpt:
        return dict(ckpt), None
    for key in ("ema", "model"):
        m = ckpt.get(key)
        if m is None or (isinstance(m, dict) and not m):
            continue
        if isinstance(m, nn.Module):
            return {k: v for k, v in m.float().state_dict().items()}, m
        if isinstance(m, dict) and all(isinstance(v, torch.Tensor) for v in m.values()):
            return dict(m), None
        raise ModelError(f"{where}: ckpt[{key!r}] is a {type(m).__name__}, neither a model nor a state_dict")
    raise ModelError(f"{where}: no 'ema' or 'model' entry (keys: {sorted(map(str, ckpt))[:8]})")


def our_state_dict(official: dict[str, torch.Tensor], where: str = "checkpoint") -> dict[str, torch.Tensor]:
    """Official state_dict keys and anchors -> ours; the anchors in pixels."""
    out: dict[str, torch.Tensor] = {}
    head = f"model.{HEAD}."
    for k, v in official.items():
        if not k.startswith("model."):
            raise ModelError(f"{where}: state_dict key {k!r} is not under model. (not an official YOLOv7 model)")
        if k in (head + "anchors", head + "anchor_grid"):
            continue
        out["layers." + k[len("model."):]] = v.detach().float() if v.is_floating_point() else v.detach()
    if head + "anchors" not in official:
        raise ModelError(f"{where}: no {head}anchors: not a yolov7-tiny model (its head is layer {HEAD})")
    out[f"layers.{HEAD}.anchors"] = anchors_from_official(official[head + "anchors"],
                                                          official.get(head + "anchor_grid"), where=where)
    out[f"layers.{HEAD}.stride"] = torch.tensor(STRIDES, dtype=torch.float32)
    return out


def _check_against(model: YoloModel, state: dict[str, torch.Tensor], where: str) -> None:
    want = model.state_dict()
    missing = sorted(set(want) - set(state))
    extra = sorted(set(state) - set(want))
    shapes = [k for k in want if k in state and tuple(state[k].shape) != tuple(want[k].shape)]
    if missing or extra or shapes:
        bits = []
        if missing:
            bits.append(f"{len(missing)} missing (e.g. {', '.join(missing[:3])})")
        if extra:
            bits.append(f"{len(extra)} unexpected (e.g. {', '.join(extra[:3])})")
        if shapes:
            k = shapes[0]
            bits.append(f"{len(shapes)} of another shape (e.g. {k}: {list(state[k].shape)}, "
                        f"want {list(want[k].shape)})")
        raise ModelError(f"{where}: not the cfg/training/{ARCH}.yaml architecture: " + "; ".join(bits))


def import_official(path: str | Path, hole_px: float | None = None) -> dict:
    """An official checkpoint (``ckpt['ema']`` or ``ckpt['model']``: a pickled official Model, or a state_dict;
    or a bare state_dict) -> our trainer checkpoint (``export.yolo.train`` format: ``model`` and ``ema``
    the same weights, a fresh schedule) for ``barkscan export holes`` and ``barkscan train holes --init``.
    ``hole_px``: the trained hole size, else the one our own official-format checkpoints carry."""
    where = str(path)
    ckpt = read_official(path)
    official, obj = _weights(ckpt, where)
    state = our_state_dict(official, where)
    w = state.get(f"layers.{HEAD}.m.0.weight")
    if w is None:
        raise ModelError(f"{where}: no model.{HEAD}.m.0.weight (the head's first output conv)")
    na = state[f"layers.{HEAD}.anchors"].shape[1]
    nc = int(w.shape[0]) // na - 5
    if nc < 1 or int(w.shape[0]) % na:
        raise ModelError(f"{where}: head conv has {w.shape[0]} outputs, not na x (5 + nc) with na = {na}")
    raw_extra = ckpt.get(BARKSCAN_KEY)
    extra: dict = raw_extra if isinstance(raw_extra, dict) else {}
    names_obj = getattr(obj, "names", None) if obj is not None else None
    names = [str(n) for n in names_obj] if isinstance(names_obj, (list, tuple)) and len(names_obj) == nc \
        else (list(extra["names"]) if extra.get("names") and len(extra["names"]) == nc else [str(i) for i in range(nc)])
    anchors = [tuple(float(v) for v in row) for row in state[f"layers.{HEAD}.anchors"].reshape(3, -1).tolist()]
    kwargs = dict(arch=ARCH, nc=nc, anchors=anchors, names=tuple(names), image_px=640)
    model = build(**cast(dict, kwargs))
    _check_against(model, state, where)
    model.load_state_dict(state)
    hole = hole_px if hole_px else extra.get("hole_px")
    from .train import TrainSettings, param_groups  # the trainer's fresh SGD state, as --resume expects

    s = TrainSettings(data="")
    sgd = torch.optim.SGD(param_groups(model, s.weight_decay), lr=s.lr0, momentum=s.momentum, nesterov=True)
    weights = {k: v.clone() for k, v in model.state_dict().items()}
    return {"model_kwargs": kwargs, "model": weights, "ema": {k: v.clone() for k, v in weights.items()},
            "ema_updates": 0, "optimizer": sgd.state_dict(), "epoch": -1, "best_map50": -1.0, "history": [],
            "hole_px": float(hole) if hole else None, "settings": {"optimizer": s.optimizer},
            "data": f"official YOLOv7 checkpoint {path}" + (f" ({extra['data']})" if extra.get("data") else ""),
            "elapsed_s": 0.0, "imported_from": {"path": where, "weights": "ema" if ckpt.get("ema") else "model"}}
