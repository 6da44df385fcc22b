"""The model card (``models/<name>.md``) of an exported trunk model, from measured numbers only."""

from __future__ import annotations

import logging
import platform
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2

from runtime.errors import ModelError
from runtime.inference.contract import ModelContract
from runtime.inference.session import open_session

from .coco import Sample, read_rgb
from .evaluate import Scores, evaluate_onnx, latency_ms, size_table, stage_latency_ms
from .onnx_export import Parity

log = logging.getLogger(__name__)


def _scores_table(rows: list[tuple[str, Scores]]) -> list[str]:
    tags = sorted({t for _, s in rows for t in s.by_lighting})
    head = "| split | images | mIoU | " + " | ".join(f"{t} (n)" for t in tags) + " |"
    lines = [head, "|" + "---|" * (3 + len(tags))]
    for name, s in rows:
        cells = [f"{s.by_lighting[t][1]:.4f} ({s.by_lighting[t][0]})" if t in s.by_lighting else "-" for t in tags]
        lines.append(f"| {name} | {s.n} | **{s.miou:.4f}** | " + " | ".join(cells) + " |")
    return lines


def _source_lines(s: Scores) -> list[str]:
    if not s.by_source:
        return []
    return ["Test mIoU per dataset: " + "; ".join(f"{k}: {m:.4f} ({n} images)" for k, (n, m) in s.by_source.items()),
            ""]


def _sizes(samples) -> str:
    return ", ".join(f"{w}x{h}" for w, h in sorted({(x.width, x.height) for x in samples})) + " px (WxH)"


def _mb(path: Path) -> str:
    return f"{path.stat().st_size / 1e6:.2f} MB"


@dataclass(frozen=True)
class _Measured:
    """What the card reports of the fp32 model: scores per split and its latencies."""

    val: Scores
    test: Scores
    extra: list[tuple[str, Scores]]
    model_ms: float  # the model alone at its input size
    stage_ms: float  # the whole trunk stage on a 5 MP frame


def _measure(onnx_path: Path, hw: tuple[int, int], val: tuple[Sample, ...], test: tuple[Sample, ...],
             extra: Sequence[tuple[str, tuple[Sample, ...]]]) -> _Measured:
    log.info("scoring %s on %d val + %d test images at full resolution", onnx_path, len(val), len(test))
    s_val, s_test = evaluate_onnx(onnx_path, val), evaluate_onnx(onnx_path, test)
    s_extra = [(name, evaluate_onnx(onnx_path, samples)) for name, samples in extra]
    lat = latency_ms(onnx_path, hw)
    # the stage's cost is set by the camera's frame size, not by the dataset's: time it on a 5 MP frame
    frame = cv2.resize(read_rgb(test[0].path), (2048, 2448), interpolation=cv2.INTER_LINEAR) if test else None
    stage = stage_latency_ms(onnx_path, frame) if frame is not None else float("nan")
    return _Measured(s_val, s_test, s_extra, lat, stage)


def _what_it_is(onnx_path: Path, info: dict, contract: ModelContract, parity: Parity,
                hw: tuple[int, int]) -> list[str]:
    """Title, the synthetic-data warning, and the model's contract and training."""
    hist = info.get("history") or []
    cfg = info.get("config") or {}
    return [
        f"# {onnx_path.name}: trunk segmentation ({info['arch']})", "",
        "**Trained on SYNTHETIC images only** (barkscan's simulator, `sim/`); no real forest image was used "
        "for training or for the scores below. Expect lower scores on real photographs until it is "
        "fine-tuned on real annotated data (the thesis reached mIoU 0.92 with DeepLabV3-ResNet50 on 343 real "
        "images).", "",
        "## What it is", "",
        f"- Architecture: {contract.architecture}; one output channel (trunk logit; sigmoid > 0.5 = trunk), "
        "trained with BCE" + (f" + {cfg.get('dice_weight')} x soft Dice" if cfg.get("dice_weight") else "") + ".",
        f"- Input `{contract.input_name}`: float32 [B,3,H,W] RGB, the whole frame resized to "
        f"{hw[0]}x{hw[1]} (HxW) with INTER_AREA, x/255, mean {list(contract.mean)}, std {list(contract.std)}. "
        "H/W are dynamic in the graph, the runtime feeds the trained size.",
        f"- Output `{contract.output_name}`: logits [B,1,H,W] (`binary_logits`); class {list(contract.class_names)}.",
        "- Contract (all of the above) in the ONNX `metadata_props` (`barkscan.*`), checked by "
        "`runtime.stages.segmentation.TrunkSegmenter` at load.",
        f"- Training data: {contract.training_data}.",
        f"- Training: {len(hist)} epochs, batch {cfg.get('batch')}, AdamW lr {cfg.get('lr')} one-cycle, "
        f"seed {info.get('seed')}, {_init_text(cfg.get('init'))}; "
        f"best val mIoU during training (input resolution) {info.get('best_val_miou', float('nan')):.4f} at "
        f"epoch {info.get('epoch')}.",
        f"- Exported from git {contract.git_revision} on {contract.date}; opset 18; "
        f"parity torch vs ONNX Runtime on {parity.images} held-out images: max |logit diff| "
        f"{parity.max_abs_diff:.2e}, mask IoU min {parity.min_mask_iou:.5f}.", "",
    ]


def _scores_section(m: _Measured, test: tuple[Sample, ...],
                    extra: Sequence[tuple[str, tuple[Sample, ...]]]) -> list[str]:
    extra_sets = ", ".join(f"{n} ({_sizes(smp)})" for n, smp in extra)
    return [
        "## Scores (held-out sim images, through the runtime stage)", "",
        "mIoU = mean over images of the trunk IoU (thesis ch. 3.3), of the mask `TrunkSegmenter` returns "
        "(main component, holes filled, upsampled to the image size), against the simulator's exact mask, at "
        f"the dataset's image size ({_sizes(test)}).", "",
        *_scores_table([("val", m.val), ("test", m.test), *m.extra]), "",
        *([f"Extra test sets (whole datasets, never trained on): {extra_sets}.", ""] if extra else []),
        *_source_lines(m.test),
    ]


def _speed_section(onnx_path: Path, hw: tuple[int, int], m: _Measured, test: tuple[Sample, ...]) -> list[str]:
    """Latency of the model and of the stage, file size, and the input-size table (measured here)."""
    return [
        "## Speed and size", "",
        f"- ONNX Runtime {_ort_version()}, CPU, 2 intra-op threads ({platform.processor() or platform.machine()}, "
        "a machine shared with other jobs, so upper bounds):",
        f"  - model alone at {hw[0]}x{hw[1]}: **{m.model_ms:.1f} ms** median",
        f"  - whole trunk stage on a 2048x2448 (5 MP) frame (resize, model, component, upsample): "
        f"{m.stage_ms:.1f} ms median",
        f"- File size: {_mb(onnx_path)}",
        "", "## Input size", "",
        "Latency of this graph (dynamic H/W) per input size on 2 threads, and the resolution ceiling: the "
        "test mIoU a perfect network would reach at that size (true mask downsampled, upsampled back "
        "bilinearly as the runtime does). Training cost grows with the pixels; the size was chosen where "
        "the ceiling no longer limits the score and the CPU budget allowed enough training steps.", "",
        "| input HxW | latency ms | resolution ceiling mIoU |", "|---|---|---|",
        *[f"| {h}x{w}{' (shipped)' if (h, w) == hw else ''} | {ms:.1f} | {ceil:.4f} |"
          for (h, w), ms, ceil in size_table(onnx_path, test, _candidate_sizes(hw))],
    ]


def _int8_section(onnx_path: Path, int8_path: Path, hw: tuple[int, int], s_test: Scores,
                  test: tuple[Sample, ...]) -> list[str]:
    """The int8 variant against fp32: test mIoU, latency (best of interleaved rounds), size."""
    s8 = evaluate_onnx(int8_path, test)
    rounds = [(latency_ms(onnx_path, hw), latency_ms(int8_path, hw)) for _ in range(3)]  # interleaved
    lat, lat8 = min(r[0] for r in rounds), min(r[1] for r in rounds)
    int8_contract = open_session(int8_path, threads=1).contract
    quant = ((int8_contract.extra if int8_contract else None) or {}).get("quantization", "static QDQ")
    return ["", "## int8 variant", "",
            f"`{Path(int8_path).name}`: {quant}; {_mb(Path(int8_path))}. Latencies: best of 3 "
            "interleaved rounds of fp32 and int8.", "",
            "| model | test mIoU | latency 2 threads (ms) | size |", "|---|---|---|---|",
            f"| fp32 | {s_test.miou:.4f} | {lat:.1f} | {_mb(onnx_path)} |",
            f"| int8 | {s8.miou:.4f} | {lat8:.1f} | {_mb(Path(int8_path))} |", "",
            f"int8 loses {s_test.miou - s8.miou:.4f} test mIoU; speed-up x{lat / lat8:.2f}."]


def _reproduce_section(onnx_path: Path, info: dict, hw: tuple[int, int], int8: bool) -> list[str]:
    cfg = info.get("config") or {}
    return ["", "## Reproduce", "", "```",
            "barkscan train segmentation --data DATA --arch " + info["arch"] + f" --size {hw[0]}x{hw[1]} "
            f"--epochs {cfg.get('epochs')} --threads 2 --seed {info.get('seed')} --out CKPT_DIR",
            f"barkscan export segmentation CKPT_DIR/best.pt --out {onnx_path.name} --card"
            + (" --int8" if int8 else ""), "```", ""]


def write_card(onnx_path: Path, info: dict, contract: ModelContract, parity: Parity, val: tuple[Sample, ...],
               test: tuple[Sample, ...], int8_path: Path | None = None,
               extra: Sequence[tuple[str, tuple[Sample, ...]]] = ()) -> Path:
    """Score and time the exported model (and its int8 variant) and write ``<model>.md`` beside it.

    ``info`` is the training checkpoint's metadata; ``val`` and ``test`` the held-out splits,
    ``extra`` whole datasets scored as further test sets."""
    onnx_path = Path(onnx_path)
    if contract.input_hw is None:
        raise ModelError(f"{onnx_path}: the contract declares no input size")
    hw = (contract.input_hw[0], contract.input_hw[1])
    measured = _measure(onnx_path, hw, val, test, extra)
    lines = _what_it_is(onnx_path, info, contract, parity, hw) + _scores_section(measured, test, extra)
    lines += _speed_section(onnx_path, hw, measured, test)
    if int8_path is not None:
        lines += _int8_section(onnx_path, int8_path, hw, measured.test, test)
    lines += _reproduce_section(onnx_path, info, hw, bool(int8_path))
    card = onnx_path.with_suffix(".md")
    card.write_text("\n".join(lines))
    return card


def _candidate_sizes(hw: tuple[int, int]) -> list[tuple[int, int]]:
    sizes = {(128, 104), (160, 128), (192, 160), (256, 208), (320, 256), hw}
    return sorted(sizes)


def _ort_version() -> str:
    import onnxruntime

    return onnxruntime.__version__


def _init_text(init: str | None) -> str:
    """Where the weights started: random, or a first training phase (described from its checkpoint)."""
    if not init or init == "None":
        return "from random init (no pretrained weights: nothing is downloaded)"
    try:
        import torch

        first = torch.load(init, map_location="cpu", weights_only=False)
        hist, cfg = first.get("history") or [], first.get("config") or {}
        return (f"fine-tuned from a first phase of {len(hist)} epochs at lr {cfg.get('lr')} on {first.get('data')} "
                f"({first.get('n_images', {}).get('total', '?')} images; that phase from random init)")
    except Exception:  # the first phase's checkpoint may be gone; say what is known
        return f"fine-tuned from {init}"
