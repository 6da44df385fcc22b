"""Where a fine-tune starts (``barkscan train segmentation|holes --init X``).

``X`` is a training checkpoint (``best.pt`` / ``last.pt``, or one that ``barkscan export rebuild``
wrote), a shipped ONNX file (``models/holes-yolov7-tiny.onnx``), or its name in ``models/`` with or
without the suffix (``models/holes-yolov7-tiny``, ``holes-yolov7-tiny``). An ONNX file is rebuilt
into the trainer's checkpoint in memory, exactly as ``barkscan export rebuild`` does it (the
weights from the file's initialisers, the BatchNorms the file folded calibrated on sim inputs; see
``export.rebuild``), and checked against the file on a sim input before training starts: a
rebuilt model that differs from the file is refused.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from runtime.errors import InputError, ModelError

log = logging.getLogger(__name__)

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
MAX_PARITY_DIFF = 1e-3  # as `barkscan export rebuild --max-diff`
CALIB_INPUTS = 8  # sim inputs for the folded BatchNorms' statistics


def resolve(init: str | Path) -> Path:
    """The file ``--init`` names: the path as given, with ``.onnx`` added, or in ``models/``."""
    text = str(init)
    given = Path(text)
    candidates = [given, given.with_name(given.name + ".onnx"), MODELS_DIR / given.name,
                  MODELS_DIR / (given.name + ".onnx")]
    for cand in candidates:
        if cand.is_file():
            return cand
    shipped = ", ".join(sorted(p.stem for p in MODELS_DIR.glob("*.onnx"))) or "none"
    raise InputError(f"--init {text}: no such checkpoint or ONNX file (nor {text}.onnx, nor in {MODELS_DIR}: "
                     f"shipped models are {shipped})")


def is_onnx(path: Path) -> bool:
    if path.suffix.lower() == ".onnx":
        return True
    with path.open("rb") as fh:  # a torch checkpoint is a zip (PK) or a pickle; ONNX is a protobuf
        head = fh.read(2)
    return head not in (b"PK", b"\x80\x02", b"\x80\x03", b"\x80\x04", b"\x80\x05")


@dataclass(frozen=True)
class Start:
    """What ``--init`` names: a checkpoint file (read) or a shipped ONNX file (rebuilt later, on
    the trainer's own images)."""

    path: Path
    checkpoint: dict | None  # the checkpoint file's content; None for an ONNX file
    input_hw: tuple[int, int] | None  # the weights' input size, where recorded


def open_start(init: str | Path, task: str, load_checkpoint: Callable[[Path], dict]) -> Start:
    """``--init`` resolved; a checkpoint is read (``load_checkpoint``, the trainer's reader), an
    ONNX file only checked (its metadata: a ``task`` model with what the rebuild needs)."""
    from export.rebuild import family_of, read_onnx

    path = resolve(init)
    if not is_onnx(path):
        ckpt = load_checkpoint(path)
        hw = ckpt.get("input_hw") if isinstance(ckpt, dict) else None
        return Start(path, ckpt, (int(hw[0]), int(hw[1])) if hw else None)
    shipped = read_onnx(path)
    family = family_of(shipped)
    if family.task != task:
        raise InputError(f"--init {path}: a {family.task} model; this trainer fine-tunes {task} models")
    hw = shipped.json("input_hw")
    return Start(path, None, (int(hw[0]), int(hw[1])))


def _rebuild(path: Path, task: str):
    from export.rebuild import family_of, read_onnx, rebuild

    if task == "segmentation":  # the dynamo export keeps torch names: no reference export needed
        from export.segmentation.rebuild import rebuild_by_name

        by_name = rebuild_by_name(read_onnx(path))
        if by_name is not None:
            return by_name, True
    family_of(read_onnx(path))
    return rebuild(path), False


def start_weights(start: Start, task: str, inputs: Callable[[tuple[int, int]], list[np.ndarray]]) -> dict:
    """The trainer's checkpoint to fine-tune from. For an ONNX file: rebuilt (``export.rebuild``),
    the BatchNorms the file folded calibrated on ``inputs(hw)`` (network inputs [1,3,H,W] at the
    file's size from the training images, so that training, which runs them on batch statistics,
    starts from the file's function on this data; sim inputs when there are none), then checked
    against the file on the first input."""
    if start.checkpoint is not None:
        return start.checkpoint
    from export.rebuild import calibrate_batchnorms, parity, rebuild

    assert start.input_hw is not None
    xs = inputs(start.input_hw)
    rebuilt, by_name = _rebuild(start.path, task)
    if xs:
        how = f"calibrated on {len(xs)} training images"
    else:
        xs = rebuilt.family.inputs(rebuilt.shipped, 900, CALIB_INPUTS)
        how = f"calibrated on {len(xs)} sim inputs (seed 900)"
    rebuilt = calibrate_batchnorms(rebuilt, xs, how)
    check = parity(rebuilt.model, rebuilt.family, rebuilt.shipped, start.path, xs[:1])
    if check.max_abs_diff > MAX_PARITY_DIFF and by_name:
        log.info("--init %s: the by-name rebuild differs from the file by %.3g; matching the graphs instead",
                 start.path, check.max_abs_diff)
        rebuilt = calibrate_batchnorms(rebuild(start.path), xs, how)
        check = parity(rebuilt.model, rebuilt.family, rebuilt.shipped, start.path, xs[:1])
    if check.max_abs_diff > MAX_PARITY_DIFF:
        raise ModelError(f"--init {start.path}: the model rebuilt from the file differs from it by "
                         f"{check.max_abs_diff:.3g} (limit {MAX_PARITY_DIFF})")
    log.info("--init %s: rebuilt from the ONNX file (%d folded BatchNorms %s; max |torch - ONNX| %.2g)",
             start.path, len(rebuilt.fused), how, check.max_abs_diff)
    ckpt = rebuilt.family.checkpoint(rebuilt.model, rebuilt.shipped)
    ckpt["rebuilt_from"] = {"onnx": str(start.path), "sha256": rebuilt.shipped.sha256, "batchnorm": how,
                            "max_abs_diff": check.max_abs_diff}
    return ckpt
