"""Roofline inputs: a model's FLOPs per run, counted from its ONNX graph, and the fp32 GEMM peak
of the cores the bench runs on (numpy matmul, large square, median).

FLOPs = 2 x MACs of Conv, ConvTranspose, MatMul and Gemm nodes, from the shapes ONNX shape
inference gives with the input fixed to [batch, 3, H, W]. Element-wise ops, pooling, resize and
activations are not counted (they are memory-bound, and small next to the convolutions), so
the fraction of peak is a slight under-estimate of what the engine achieves.
"""

from __future__ import annotations

import math
import statistics
import time

import numpy as np


def _dims(vi) -> list[int | None]:
    return [d.dim_value if d.HasField("dim_value") else None for d in vi.type.tensor_type.shape.dim]


def _known(dim: int | None) -> int:
    """The dimension; TypeError where shape inference left it open."""
    if dim is None:
        raise TypeError("dimension not resolved by shape inference")
    return dim


def _prod(dims: list[int | None]) -> int:
    """Product of the dimensions; TypeError where one is open (as ``math.prod`` raises on None)."""
    return math.prod(_known(d) for d in dims)


def onnx_flops(path: str, input_hw: tuple[int, int], batch: int = 1) -> dict:
    """{"gflops": total, "by_op": {op: gflops}, "nodes": counted}; raises ImportError without onnx."""
    import onnx
    from onnx import shape_inference

    model = onnx.load(path)
    graph = model.graph
    inits = {i.name: list(i.dims) for i in graph.initializer}
    inp = next(i for i in graph.input if i.name not in inits)
    want = [batch, 3, int(input_hw[0]), int(input_hw[1])]
    for d, v in zip(inp.type.tensor_type.shape.dim, want):
        d.ClearField("dim_param")
        d.dim_value = v
    model = shape_inference.infer_shapes(model, data_prop=True)
    shapes: dict[str, list[int | None]] = dict(inits)
    for vi in list(model.graph.value_info) + list(model.graph.input) + list(model.graph.output):
        shapes[vi.name] = _dims(vi)
    by_op: dict[str, float] = {}
    counted = 0
    for node in model.graph.node:
        op = node.op_type
        if op not in ("Conv", "ConvTranspose", "MatMul", "Gemm"):
            continue
        try:
            if op in ("Conv", "ConvTranspose"):
                w = shapes[node.input[1]]
                out = shapes[node.output[0]] if op == "Conv" else shapes[node.input[0]]
                # Conv: out elements x (Cin/group x kh x kw); ConvTranspose: in elements x (Cout/group x k)
                macs = _prod(out) * _prod(w[1:])
            elif op == "MatMul":
                a, b = shapes[node.input[0]], shapes[node.input[1]]
                macs = _prod(a) * _known(b[-1])
            else:
                a, b = shapes[node.input[0]], shapes[node.input[1]]
                trans_b = any(at.name == "transB" and at.i for at in node.attribute)
                macs = _prod(a) * _known(b[0] if trans_b else b[-1])
        except (KeyError, TypeError):
            continue  # a shape inference could not resolve; left out of the count
        counted += 1
        by_op[op] = by_op.get(op, 0.0) + 2.0 * macs / 1e9
    return {"gflops": round(sum(by_op.values()), 4), "by_op": {k: round(v, 4) for k, v in by_op.items()},
            "nodes": counted}


def torch_flops(module, example) -> float:
    """GFLOPs of a torch module's Conv2d / Linear layers on ``example`` (forward hooks)."""
    import torch

    total = [0.0]

    def conv_hook(m, inp, out):
        total[0] += 2.0 * out.numel() * (m.in_channels // m.groups) * math.prod(m.kernel_size)

    def lin_hook(m, inp, out):
        total[0] += 2.0 * out.numel() * m.in_features

    hooks = []
    for m in module.modules():
        if isinstance(m, torch.nn.Conv2d):
            hooks.append(m.register_forward_hook(conv_hook))
        elif isinstance(m, torch.nn.Linear):
            hooks.append(m.register_forward_hook(lin_hook))
    with torch.inference_mode():
        module(example)
    for h in hooks:
        h.remove()
    return total[0] / 1e9


def gemm_peak_gflops(n: int = 2048, repeats: int = 7) -> dict:
    """fp32 numpy matmul of two n x n matrices: median and best GFLOP/s over ``repeats`` runs."""
    rng = np.random.default_rng(0)
    a = rng.standard_normal((n, n), dtype=np.float32)
    b = rng.standard_normal((n, n), dtype=np.float32)
    a @ b  # warm-up (thread pool, page faults)
    rates, cpu_rates = [], []
    for _ in range(repeats):
        c = time.process_time()
        t = time.perf_counter()
        a @ b
        wall, cpu = time.perf_counter() - t, time.process_time() - c
        rates.append(2.0 * n**3 / wall / 1e9)
        cpu_rates.append(2.0 * n**3 / max(cpu, 1e-9) / 1e9)
    # per CPU-second (one core busy for one second): hardly depends on how loaded the machine is
    return {"n": n, "repeats": repeats, "median_gflops": round(statistics.median(rates), 2),
            "best_gflops": round(max(rates), 2), "gflops_per_cpu_s": round(statistics.median(cpu_rates), 2)}
