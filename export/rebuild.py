"""Rebuild a trainable torch checkpoint from a shipped ONNX model (``barkscan export rebuild``).

The exporters fold every BatchNorm into the conv before it: the file holds the fused weight
``W' = W * g / sqrt(v + eps)`` and bias ``b' = beta - m * g / sqrt(v + eps)``, not ``W, g, beta, m, v``,
which cannot be recovered. An equivalent can: conv weight ``W'``, BatchNorm ``g = 1, beta = b',
m = 0, v = 1 - eps``. In eval mode that model computes exactly the file's function, and it keeps
its BatchNorms, so it stays trainable (which statistics they get: see below).

The TorchScript exporter names folded tensors ``onnx::Conv_123``, so the file's tensors are not
found by name but by building the same graph again:

1. build the architecture the ``barkscan.*`` metadata names (the family module, by task);
2. give every parameter and float buffer of that instance distinct random values and every
   BatchNorm the identity statistics above, so that a fused conv's weight equals the torch conv's
   weight and its bias the BatchNorm's ``beta``;
3. export it with the same exporter and settings as the shipped file (a temporary reference ONNX);
4. walk both graphs node by node: same op types, attributes and tensor shapes (the first
   difference is the architecture-mismatch error), and identify each reference initializer by its
   value with one torch tensor (or one row of a buffer, e.g. a level of the YOLO anchors); the
   shipped initializer in the same place is written there. Initializers that are no torch tensor
   (shape constants) must be equal in both files.

Which BatchNorm statistics: the identity ones make the eval forward exact, but training runs
BatchNorm on batch statistics, and a conv's output is no unit-variance signal, so in train mode that
model is another function: in train mode, the shipped YOLOv7-tiny's box loss on sim crops rose from
0.065 (eval) to 0.112, the trunk model's loss on four batches of 8 sim frames from 0.055-0.071 to
0.104-0.160. ``calibrate_batchnorms`` (the default) therefore sets each folded BatchNorm, in place,
to the mean ``m`` and variance ``v`` of its input over sim inputs, with ``g = sqrt(v + eps)`` and
``beta = b' + m``: the eval forward is the same function (to float rounding), and the train forward
on similar batches nearly so (box loss 0.062; trunk loss 0.059-0.075). With the original running
statistics for ``m, v`` this is the original model exactly, train mode included.

A family module (``export.yolo.rebuild``, ``export.segmentation.rebuild``; ``FAMILIES`` also lists
the metadata each reads) provides ``FAMILY``, a :class:`Family`: how to build, export and run the
model, sim inputs for the calibration and the parity check, and the checkpoint its trainer reads.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib
import json
import logging
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, cast

import numpy as np

from runtime.errors import ModelError

if TYPE_CHECKING:  # torch and onnx are imported where used: the parser and the error checks need neither
    import onnx
    from torch import nn

log = logging.getLogger(__name__)

PREFIX = "barkscan."
# task -> (family module, the metadata keys it reads); the keys live here so that a file without
# them is refused before the family module (and torch) is imported
FAMILIES: dict[str, tuple[str, tuple[str, ...]]] = {
    "holes": ("export.yolo.rebuild", ("task", "output_kind", "architecture", "input_hw", "class_names",
                                      "extra.anchors")),
    "segmentation": ("export.segmentation.rebuild", ("task", "architecture", "input_hw", "mean", "std",
                                                     "class_names")),
}


@dataclass(frozen=True)
class ShippedModel:
    """A shipped ONNX file: its graph and its ``barkscan.*`` metadata (keys without the prefix)."""

    path: Path
    proto: onnx.ModelProto
    meta: dict[str, str]
    sha256: str

    def json(self, key: str):
        """The metadata value ``key`` parsed as JSON; a clear error when it is not."""
        try:
            return json.loads(self.meta[key])
        except (KeyError, json.JSONDecodeError) as err:
            raise ModelError(f"{self.path}: metadata {PREFIX}{key}={self.meta.get(key)!r} is not valid JSON") from err

    def input_dims(self) -> list[int | str]:
        """The first graph input's dimensions: ints, or the name of a dynamic one."""
        dims = self.proto.graph.input[0].type.tensor_type.shape.dim
        return [d.dim_value if d.HasField("dim_value") else (d.dim_param or "?") for d in dims]


@dataclass(frozen=True)
class Family:
    """What the rebuild needs to know about one model family."""

    task: str
    build: Callable  # (ShippedModel) -> torch module (train mode, fresh init)
    export: Callable  # (module, ShippedModel, Path) -> None: the shipped file's exporter and settings
    forward: Callable  # (module, ShippedModel, np.ndarray NCHW float32) -> list[np.ndarray], the ONNX outputs' order
    inputs: Callable  # (ShippedModel, seed, count) -> list[np.ndarray] network inputs from sim images
    checkpoint: Callable  # (module, ShippedModel) -> dict in the family trainer's format


@dataclass(frozen=True)
class Match:
    """One shipped initializer written into the torch model."""

    node: int  # index of the node in the graph
    node_name: str
    onnx_name: str  # the initializer's name in the shipped file
    target: str  # state_dict key
    row: int | None  # the row of ``target`` (a buffer holding several of the graph's constants), or None


@dataclass(frozen=True)
class Rebuilt:
    family: Family
    shipped: ShippedModel
    model: nn.Module  # in eval mode, computing the shipped file's function
    matches: tuple[Match, ...]
    fused: tuple[str, ...]  # the BatchNorms the file had folded into their conv (module names)
    batchnorm: str  # how their statistics were set: "identity" or "calibrated on N sim inputs (seed S)"


@dataclass(frozen=True)
class Parity:
    inputs: int
    max_abs_diff: float
    max_abs_output: float  # the largest |value| in the ONNX outputs, for scale


# ---------------------------------------------------------------------------------------- reading


def read_onnx(path: str | Path) -> ShippedModel:
    """Load ``path``; a clear ModelError for a missing, corrupt or contract-free file."""
    import onnx

    path = Path(path)
    if not path.is_file():
        raise ModelError(f"{path}: ONNX file not found")
    data = path.read_bytes()
    try:
        proto = onnx.load_model_from_string(data)
    except Exception as err:  # protobuf DecodeError and friends
        raise ModelError(f"{path}: not a readable ONNX model ({type(err).__name__}: {err})") from err
    if not len(proto.graph.node) or not len(proto.graph.input):
        raise ModelError(f"{path}: not a readable ONNX model (no graph nodes or inputs; truncated or not ONNX?)")
    meta = {p.key[len(PREFIX):]: p.value for p in proto.metadata_props if p.key.startswith(PREFIX)}
    if not meta:
        raise ModelError(f"{path}: no barkscan metadata (no {PREFIX}* metadata_props; needs at least "
                         f"{PREFIX}task and {PREFIX}architecture, as barkscan's exporters write them); "
                         "a file exported without the contract cannot be rebuilt")
    return ShippedModel(path, proto, meta, hashlib.sha256(data).hexdigest())


def family_of(shipped: ShippedModel) -> Family:
    task = shipped.meta.get("task")
    if task not in FAMILIES:
        what = f"{PREFIX}task={task!r}" if task is not None else f"no {PREFIX}task"
        raise ModelError(f"{shipped.path}: {what}; rebuild knows {', '.join(FAMILIES)}")
    module, required = FAMILIES[task]
    missing = [PREFIX + k for k in required if k not in shipped.meta]
    if missing:
        raise ModelError(f"{shipped.path}: barkscan metadata lacks {', '.join(missing)} (needed to rebuild a "
                         f"{task} model)")
    family: Family = importlib.import_module(module).FAMILY
    return family


# ------------------------------------------------------------------------------- the two graphs


def _arrays(graph) -> dict[str, np.ndarray]:
    from onnx import numpy_helper

    return {t.name: numpy_helper.to_array(t) for t in graph.initializer}


def _nodes(graph, inits: dict[str, np.ndarray]) -> list:
    """The graph's nodes without Identity copies of initializers (the TorchScript exporter writes
    those for tensors of equal value); their outputs are renamed to the initializer in ``inits``."""
    nodes = []
    for n in graph.node:
        if n.op_type == "Identity" and n.input[0] in inits:
            inits[n.output[0]] = inits[n.input[0]]
            continue
        nodes.append(n)
    return nodes


def _attributes(node) -> dict:
    from onnx import helper, numpy_helper

    out = {}
    for a in node.attribute:
        v = helper.get_attribute_value(a)
        if hasattr(v, "dims"):  # TensorProto
            v = numpy_helper.to_array(v)
        out[a.name] = v
    return out


def _same_value(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.array_equal(a, b))
    return a == b


def _io_dims(values) -> list[tuple[str, list]]:
    return [(v.name, [d.dim_value if d.HasField("dim_value") else "dynamic" for d in v.type.tensor_type.shape.dim])
            for v in values]


def _where(i: int, node) -> str:
    return f"node {i} {node.name or '(unnamed)'!r} ({node.op_type})"


class _Index:
    """The torch tensors a reference initializer can be: every float state_dict entry, and every
    row of the float buffers with two or more dimensions (the graph may split those, e.g. the YOLO
    anchors, one constant per level)."""

    def __init__(self, model):
        self.by_size: dict[int, list[tuple[str, int | None, np.ndarray]]] = {}
        for name, t in model.state_dict().items():
            if t.dtype.is_floating_point:
                self._add(name, None, t.detach().cpu().numpy())
        for name, t in model.named_buffers():
            if t.dtype.is_floating_point and t.ndim >= 2 and t.shape[0] > 1:  # a single row is the whole buffer
                for r in range(t.shape[0]):
                    self._add(name, r, t[r].detach().cpu().numpy())

    def _add(self, name: str, row: int | None, a: np.ndarray) -> None:
        self.by_size.setdefault(a.size, []).append((name, row, a.ravel()))

    def find(self, value: np.ndarray) -> list[tuple[str, int | None]]:
        if value.dtype.kind != "f":
            return []
        v = value.ravel().astype(np.float32)
        return [(name, row) for name, row, a in self.by_size.get(v.size, ())
                if np.allclose(a, v, rtol=1e-5, atol=1e-7)]


def _module_of(key: str) -> str:
    return key.rsplit(".", 1)[0]


def match_graphs(shipped: ShippedModel, reference, index: _Index) -> list[Match]:
    """Pair the shipped graph with the reference export node by node; returns where each shipped
    initializer goes. Raises ModelError naming the first node or shape that differs."""
    g_s, g_r = shipped.proto.graph, reference.graph
    where = shipped.path
    for kind, a, b in (("inputs", g_s.input, g_r.input), ("outputs", g_s.output, g_r.output)):
        da, db = _io_dims(a), _io_dims(b)
        if da != db:
            raise ModelError(f"{where}: architecture mismatch: graph {kind} {da}, the model built from the "
                             f"metadata exports {db}")
    init_s, init_r = _arrays(g_s), _arrays(g_r)
    nodes_s, nodes_r = _nodes(g_s, init_s), _nodes(g_r, init_r)
    matches: list[Match] = []
    for i, (ns, nr) in enumerate(zip(nodes_s, nodes_r)):
        if ns.op_type != nr.op_type or len(ns.input) != len(nr.input):
            raise ModelError(f"{where}: architecture mismatch at {_where(i, ns)} with {len(ns.input)} inputs: the "
                             f"model built from the metadata has a {nr.op_type} with {len(nr.input)} inputs there")
        att_s, att_r = _attributes(ns), _attributes(nr)
        diff = sorted(k for k in set(att_s) | set(att_r) if not _same_value(att_s.get(k), att_r.get(k)))
        if diff:
            k = diff[0]
            raise ModelError(f"{where}: architecture mismatch at {_where(i, ns)}: attribute {k}={att_s.get(k)!r}, "
                             f"the model built from the metadata has {att_r.get(k)!r}")
        node_matches: list[tuple[int, list[tuple[str, int | None]]]] = []
        for j, (xs, xr) in enumerate(zip(ns.input, nr.input)):
            if (xs in init_s) != (xr in init_r):
                raise ModelError(f"{where}: architecture mismatch at {_where(i, ns)} input {j} {xs!r}: a "
                                 f"{'constant' if xs in init_s else 'computed value'} in the file, a "
                                 f"{'constant' if xr in init_r else 'computed value'} in the rebuilt model")
            if xs not in init_s:
                continue
            vs, vr = init_s[xs], init_r[xr]
            if vs.shape != vr.shape or vs.dtype != vr.dtype:
                raise ModelError(f"{where}: architecture mismatch at {_where(i, ns)} input {j} {xs!r}: shape "
                                 f"{list(vs.shape)} {vs.dtype}, the model built from the metadata has "
                                 f"{list(vr.shape)} {vr.dtype}")
            found = index.find(vr)
            if not found:
                if not _same_value(vs, vr):
                    raise ModelError(f"{where}: architecture mismatch at {_where(i, ns)} input {j} {xs!r}: the "
                                     f"constant {vs.ravel()[:6].tolist()} differs from the rebuilt model's "
                                     f"{vr.ravel()[:6].tolist()}")
                continue
            node_matches.append((j, found))
        # several candidates (equal BatchNorm statistics): the one in the same module as a unique sibling
        anchors = {_module_of(c[0][0]) for _, c in node_matches if len(c) == 1}
        for j, found in node_matches:
            chosen = found if len(found) == 1 else [c for c in found if _module_of(c[0]) in anchors]
            if len(chosen) != 1:
                raise ModelError(f"{where}: cannot tell which tensor {ns.input[j]!r} of {_where(i, ns)} is "
                                 f"({', '.join(c[0] for c in found[:4])} fit)")
            matches.append(Match(i, ns.name, ns.input[j], chosen[0][0], chosen[0][1]))
    if len(nodes_s) != len(nodes_r):
        longer, n = (nodes_s, "file") if len(nodes_s) > len(nodes_r) else (nodes_r, "rebuilt model")
        k = min(len(nodes_s), len(nodes_r))
        raise ModelError(f"{where}: architecture mismatch: the file has {len(nodes_s)} nodes, the model built "
                         f"from the metadata {len(nodes_r)}; the {n} goes on with {_where(k, longer[k])}")
    return matches


# -------------------------------------------------------------------------------------- rebuild


def _fingerprint(model, seed: int) -> None:
    """Distinct random values in every float tensor of the state_dict (parameters and persistent
    buffers; a non-persistent buffer is a constant of the architecture, as the shading gain's kernel,
    and stays); BatchNorms get g = 1, m = 0, v = 1 - eps (so that a fused conv keeps the conv's
    weight and takes the BatchNorm's beta)."""
    import torch

    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for t in model.state_dict(keep_vars=True).values():
            if t.dtype.is_floating_point:
                t.copy_(torch.rand(t.shape, generator=gen) + 0.5)
        for bn in _batchnorms(model):
            _identity_stats(bn)
            bn.bias.copy_(torch.randn(bn.bias.shape, generator=gen))


def _batchnorms(model) -> list:
    from torch import nn

    return [m for m in model.modules() if isinstance(m, nn.modules.batchnorm._BatchNorm)]


def _identity_stats(bn) -> None:
    """g = 1, m = 0, v = 1 - eps, so that v + eps is exactly 1 in float32."""
    import torch

    with torch.no_grad():
        bn.weight.fill_(1.0)
        bn.running_mean.zero_()
        var = torch.tensor(1.0, dtype=torch.float32) - torch.tensor(bn.eps, dtype=torch.float32)
        bn.running_var.fill_(float(var))


# The reference exports of this process: (family, contract, graph inputs, state_dict shapes) -> ONNX bytes.
# The reference is the fingerprinted model (seed 17) built from exactly that, so equal keys export equal files.
_REFERENCES: dict[tuple, bytes] = {}
_DESCRIPTIVE = {"date", "git_revision", "training_data", "extra.hole_px", "extra.quantization"}


def _reference_key(family: Family, shipped: ShippedModel, model) -> tuple:
    meta = tuple(sorted((k, v) for k, v in shipped.meta.items() if k not in _DESCRIPTIVE))
    inputs = tuple((i.name, tuple(d.dim_param or d.dim_value for d in i.type.tensor_type.shape.dim))
                   for i in shipped.proto.graph.input)
    shapes = tuple((k, tuple(v.shape), str(v.dtype)) for k, v in model.state_dict().items())
    return family.task, meta, inputs, shapes


def rebuild(path: str | Path, work_dir: Path | None = None) -> Rebuilt:
    """The torch model whose eval forward is the shipped file's, from ``path`` alone."""
    import onnx
    import torch

    shipped = read_onnx(path)
    family = family_of(shipped)
    reference_model = family.build(shipped).eval()
    _fingerprint(reference_model, seed=17)
    key = _reference_key(family, shipped, reference_model)
    if key not in _REFERENCES:  # an export takes ~30 s (the trunk's dynamo exporter); its input is fixed by the key
        with tempfile.TemporaryDirectory(dir=work_dir) as tmp:
            ref_path = Path(tmp) / "reference.onnx"
            family.export(reference_model, shipped, ref_path)
            if len(_REFERENCES) >= 4:
                _REFERENCES.pop(next(iter(_REFERENCES)))
            _REFERENCES[key] = ref_path.read_bytes()
    reference = onnx.load_from_string(_REFERENCES[key])
    index = _Index(reference_model)
    matches = match_graphs(shipped, reference, index)

    model = family.build(shipped).eval()
    state = {k: v.clone() for k, v in model.state_dict().items()}
    init_s = _arrays(shipped.proto.graph)
    _nodes(shipped.proto.graph, init_s)  # Identity aliases
    written: dict[tuple[str, int | None], str] = {}
    for m in matches:
        value = torch.from_numpy(init_s[m.onnx_name].copy())
        key = (m.target, m.row)
        if key in written:  # the same tensor used twice must be the same value
            prev = state[m.target] if m.row is None else state[m.target][m.row]
            if not torch.equal(prev.reshape(-1), value.reshape(-1).to(prev.dtype)):
                raise ModelError(f"{shipped.path}: {m.onnx_name!r} and {written[key]!r} both map to {m.target} "
                                 "but differ")
            continue
        dst = state[m.target] if m.row is None else state[m.target][m.row]
        dst.copy_(value.reshape(dst.shape).to(dst.dtype))
        written[key] = m.onnx_name
    targets = {m.target for m in matches}
    params = {k for k, _ in model.named_parameters()}
    bns = {id(m) for m in _batchnorms(model)}
    fused = [name for name, mod in model.named_modules()
             if id(mod) in bns and f"{name}.bias" in targets and f"{name}.weight" not in targets]
    missing = sorted(params - targets - {f"{n}.weight" for n in fused})
    if missing:
        raise ModelError(f"{shipped.path}: {len(missing)} parameters of the rebuilt model are not in the file, "
                         f"e.g. {missing[:3]}")
    model.load_state_dict(state)
    for name in fused:
        _identity_stats(model.get_submodule(name))
    log.info("%s: %d tensors matched, %d BatchNorms folded in the file set to identity statistics", shipped.path,
             len(written), len(fused))
    return Rebuilt(family, shipped, model.eval(), tuple(matches), tuple(fused), "identity")


def calibrate_batchnorms(rebuilt: Rebuilt, inputs: list[np.ndarray], how: str) -> Rebuilt:
    """Set each folded BatchNorm of ``rebuilt.model`` (in place) to its input's mean and variance over
    ``inputs`` (network inputs), keeping the eval forward (see the module doc); returns the record
    with ``batchnorm=how``."""
    import torch

    model = rebuilt.model
    model.eval()
    sums: dict[str, list] = {}

    def hook(name):
        def record(_mod, args, _out):
            x = args[0].detach().double()
            acc = sums.setdefault(name, [0, 0.0, 0.0])
            acc[0] += x.numel() // x.shape[1]
            acc[1] = acc[1] + x.sum((0, 2, 3))
            acc[2] = acc[2] + (x * x).sum((0, 2, 3))
        return record

    handles = [model.get_submodule(n).register_forward_hook(hook(n)) for n in rebuilt.fused]
    try:
        with torch.no_grad():
            for x in inputs:
                model(torch.from_numpy(x))
    finally:
        for h in handles:
            h.remove()
    with torch.no_grad():
        for name in rebuilt.fused:
            n, s1, s2 = sums[name]
            mean = s1 / n
            var = (s2 / n - mean * mean).clamp_min(0.0)
            bn = cast("nn.BatchNorm2d", model.get_submodule(name))
            assert bn.running_mean is not None and bn.running_var is not None  # track_running_stats
            bn.running_mean.copy_(mean.float())
            bn.running_var.copy_(var.float())
            bn.bias.add_(mean.float())
            bn.weight.copy_(torch.sqrt(var + bn.eps).float())
    return Rebuilt(rebuilt.family, rebuilt.shipped, model.eval(), rebuilt.matches, rebuilt.fused, how)


# --------------------------------------------------------------------------------------- checks


def parity(model, family: Family, shipped: ShippedModel, onnx_path: str | Path, inputs: list[np.ndarray]) -> Parity:
    """Torch ``model`` (eval) against ONNX Runtime on ``onnx_path``, output by output."""
    import onnxruntime as ort
    import torch

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 2
    sess = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])
    name = sess.get_inputs()[0].name
    worst, scale = 0.0, 0.0
    model.eval()
    with torch.no_grad():
        for x in inputs:
            got = sess.run(None, {name: x})
            ref = family.forward(model, shipped, x)
            for g, r in zip(got, ref):
                if g.shape != r.shape:
                    raise ModelError(f"{onnx_path}: ONNX output {g.shape} differs from torch {r.shape}")
                worst = max(worst, float(np.abs(g - r).max()))
                scale = max(scale, float(np.abs(g).max()))
    return Parity(len(inputs), worst, scale)


def write_checkpoint(rebuilt: Rebuilt, out: str | Path) -> Path:
    import torch

    from export.provenance import git_revision

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    ckpt = rebuilt.family.checkpoint(rebuilt.model, rebuilt.shipped)
    ckpt["rebuilt_from"] = {"onnx": str(rebuilt.shipped.path), "sha256": rebuilt.shipped.sha256,
                            "metadata": dict(rebuilt.shipped.meta), "tensors": len(rebuilt.matches),
                            "fused_batchnorms": len(rebuilt.fused), "batchnorm": rebuilt.batchnorm,
                            "by": git_revision()}
    tmp = out.with_name(out.name + ".partial")
    torch.save(ckpt, tmp)
    tmp.replace(out)
    return out


# ------------------------------------------------------------------------------------------ CLI


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--onnx", type=Path, required=True, help="a shipped model, e.g. models/holes-yolov7-tiny.onnx")
    p.add_argument("--out", type=Path, required=True, help="checkpoint to write, e.g. out/rebuilt/holes.pt")
    p.add_argument("--batchnorm", choices=("calibrated", "identity"), default="calibrated",
                   help="statistics of the BatchNorms the file folded: their inputs' over sim inputs (trains "
                        "as the shipped model behaves), or mean 0 / variance 1 - eps (eval-exact only)")
    p.add_argument("--calib-inputs", type=int, default=16, help="sim inputs for the calibrated statistics")
    p.add_argument("--calib-seed", type=int, default=900, help="sim seed of the calibration inputs")
    p.add_argument("--parity-inputs", type=int, default=4, help="sim inputs for the torch vs ONNX check")
    p.add_argument("--seed", type=int, default=500, help="sim seed of the parity inputs")
    p.add_argument("--max-diff", type=float, default=1e-3, help="largest |torch - ONNX| accepted")
    p.add_argument("--threads", type=int, default=2, help="torch threads")


def rebuild_checked(onnx_path: Path, batchnorm: str = "calibrated", calib_inputs: int = 16, calib_seed: int = 900,
                    parity_inputs: int = 4, seed: int = 500) -> tuple[Rebuilt, Parity]:
    """``rebuild``, the BatchNorm statistics, and the parity check against the file."""
    rebuilt = rebuild(onnx_path)
    if batchnorm == "calibrated":
        calib = rebuilt.family.inputs(rebuilt.shipped, calib_seed, max(1, calib_inputs))
        rebuilt = calibrate_batchnorms(rebuilt, calib, f"calibrated on {len(calib)} sim inputs (seed {calib_seed})")
    elif batchnorm != "identity":
        raise ValueError(f"batchnorm {batchnorm!r} must be calibrated or identity")
    inputs = rebuilt.family.inputs(rebuilt.shipped, seed, max(1, parity_inputs))
    return rebuilt, parity(rebuilt.model, rebuilt.family, rebuilt.shipped, onnx_path, inputs)


def run(args) -> int:
    family_of(read_onnx(args.onnx))  # a bad file is refused before torch is imported
    import torch

    torch.set_num_threads(max(1, args.threads))
    rebuilt, check = rebuild_checked(args.onnx, args.batchnorm, args.calib_inputs, args.calib_seed,
                                     args.parity_inputs, args.seed)
    if check.max_abs_diff > args.max_diff:
        raise ModelError(f"{args.onnx}: rebuilt model differs from the file by {check.max_abs_diff:.3g} "
                         f"(limit {args.max_diff}); nothing written")
    out = write_checkpoint(rebuilt, args.out)
    print(json.dumps({"out": str(out), "task": rebuilt.family.task, "tensors": len(rebuilt.matches),
                      "fused_batchnorms": len(rebuilt.fused), "batchnorm": rebuilt.batchnorm,
                      "parity_inputs": check.inputs, "max_abs_diff": float(f"{check.max_abs_diff:.3g}"),
                      "max_abs_output": float(f"{check.max_abs_output:.4g}")}))
    return 0
