"""Checkpoint -> ONNX with the model's contract in ``metadata_props``, then a parity check.

The graph: input ``images`` float32 [B,3,H,W] RGB normalised as the contract says, output
``out`` logits [B,1,H,W]; opset 18, batch, H and W dynamic (the contract's ``input_hw`` is the
size it was trained at and the runtime feeds). The file is written beside its destination and
moved into place only when torch and ONNX Runtime agree on real images (max |logit diff| and
mask IoU), so a broken export never replaces a working model.
"""

from __future__ import annotations

import datetime as dt
import logging
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import onnx
import torch

from export.provenance import git_revision
from runtime.errors import ModelError
from runtime.inference.contract import ModelContract
from runtime.inference.session import open_session
from runtime.stages.segmentation import Preprocessing, preprocess

from .evaluate import mask_iou
from .models import ARCHS, LogitsOnly, arch_of_state_dict, build_model, load_weights
from .train import CHECKPOINT_FORMAT, IMAGENET_MEAN, IMAGENET_STD, load_checkpoint

log = logging.getLogger(__name__)

OPSET = 18


@dataclass(frozen=True)
class Parity:
    images: int
    max_abs_diff: float
    min_mask_iou: float
    mean_mask_iou: float

    def ok(self, max_abs: float, min_iou: float) -> bool:
        return self.max_abs_diff <= max_abs and self.min_mask_iou >= min_iou


def model_from_checkpoint(path: Path, arch: str | None = None, input_hw: tuple[int, int] | None = None):
    """(model in eval mode, info dict). Accepts our checkpoints and bare torchvision state_dicts."""
    ckpt = load_checkpoint(path)
    if not isinstance(ckpt, dict):
        raise ModelError(f"{path}: checkpoint is a {type(ckpt).__name__}, expected a dict")
    if ckpt.get("format") == CHECKPOINT_FORMAT:
        state, info = ckpt["model"], {k: v for k, v in ckpt.items() if k not in ("model", "optimizer", "scheduler")}
        found = info["arch"]
    else:  # a bare state_dict, e.g. torch.save(torchvision_model.state_dict())
        state = ckpt.get("state_dict", ckpt.get("model", ckpt))
        if not isinstance(state, dict) or not all(torch.is_tensor(v) for v in state.values()):
            raise ModelError(f"{path}: neither a barkscan checkpoint nor a state_dict")
        found = arch_of_state_dict(state)
        if found is None and arch is None:
            raise ModelError(f"{path}: cannot tell the architecture from the keys; pass --arch ({', '.join(ARCHS)})")
        info = {"arch": found or arch, "arch_kwargs": {}, "input_hw": list(input_hw or (520, 520)),
                "mean": list(IMAGENET_MEAN), "std": list(IMAGENET_STD), "category": "trunk", "data": ""}
    if arch is not None and found is not None and arch != found:
        raise ModelError(f"{path}: checkpoint holds a {found!r} model, not {arch!r}")
    if input_hw is not None:
        info["input_hw"] = list(input_hw)
    kwargs = dict(info.get("arch_kwargs") or {})
    kwargs.pop("aux_loss", None)
    model = build_model(info["arch"], **kwargs)
    load_weights(model, info["arch"], state, str(path))
    return model.eval(), info


def _hw(values: list) -> tuple[int, int]:
    """A checkpoint's ``[h, w]`` as the contract's (h, w)."""
    h, w = values
    return int(h), int(w)


def _rgb(values: list) -> tuple[float, float, float]:
    """A checkpoint's per-channel ``[r, g, b]`` as the contract's triple."""
    r, g, b = values
    return float(r), float(g), float(b)


def contract_for(info: dict, training_data: str) -> ModelContract:
    extra = {k: str(info[k]) for k in ("epoch", "best_val_miou") if k in info}
    return ModelContract(
        task="segmentation", output_kind="binary_logits", input_name="images", output_name="out",
        input_hw=_hw(info["input_hw"]), stride=8, color="RGB", scale=1.0 / 255.0,
        mean=_rgb(info["mean"]), std=_rgb(info["std"]),
        class_names=(str(info.get("category") or "trunk"),), architecture=ARCHS[info["arch"]],
        training_data=training_data, git_revision=git_revision(),
        date=dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"), extra=extra)


def write_metadata(path: Path, contract: ModelContract, doc: str = "") -> None:
    model = onnx.load(str(path))
    keep = [p for p in model.metadata_props if not p.key.startswith("barkscan.")]
    del model.metadata_props[:]
    model.metadata_props.extend(keep)
    onnx.helper.set_model_props(model, {**{p.key: p.value for p in keep}, **contract.to_metadata()})
    if doc:
        model.doc_string = doc
    onnx.save(model, str(path))


def to_onnx(model: torch.nn.Module, path: Path, input_hw: tuple[int, int], opset: int = OPSET) -> None:
    wrapped = LogitsOnly(model).eval()
    example = torch.zeros(1, 3, *input_hw)
    dims = {0: torch.export.Dim("batch", min=1, max=64), 2: torch.export.Dim("height", min=32, max=4096),
            3: torch.export.Dim("width", min=32, max=4096)}
    try:
        with warnings.catch_warnings():  # the exporter's own deprecation chatter is not ours to fix
            warnings.simplefilter("ignore")
            torch.onnx.export(wrapped, (example,), str(path), input_names=["images"], output_names=["out"],
                              opset_version=opset, dynamo=True, external_data=False,
                              dynamic_shapes={"images": dims}, verbose=False)
    except Exception as err:  # exporter errors come in many types
        raise ModelError(f"{path}: ONNX export failed ({type(err).__name__}: {str(err).splitlines()[0]})") from err
    onnx.checker.check_model(str(path))


@torch.no_grad()
def check_parity(model: torch.nn.Module, onnx_path: Path, images: list[np.ndarray], prep: Preprocessing) -> Parity:
    """torch vs ONNX Runtime on the same preprocessed images (runtime.stages.segmentation.preprocess)."""
    loaded = open_session(onnx_path, threads=2)
    diffs, ious = [], []
    for rgb in images:
        x = preprocess(rgb, prep)
        ref = model(torch.from_numpy(x))["out"].numpy()
        got = loaded.session.run(["out"], {"images": x})[0]
        if got.shape != ref.shape:
            raise ModelError(f"{onnx_path}: ONNX output {got.shape} differs from torch {ref.shape}")
        diffs.append(float(np.abs(got - ref).max()))
        ious.append(mask_iou(got > 0, ref > 0))
    return Parity(len(images), max(diffs), min(ious), float(np.mean(ious)))


def parity_gate(model: torch.nn.Module, candidate: Path, out: Path, images: list[np.ndarray], prep: Preprocessing,
                max_abs: float = 1e-3, min_iou: float = 0.999) -> Parity:
    """Move ``candidate`` to ``out`` only if torch and ONNX Runtime agree; else delete it and raise."""
    try:
        parity = check_parity(model, candidate, images, prep)
        log.info("parity on %d images: max |diff| %.2e, mask IoU min %.5f", parity.images, parity.max_abs_diff,
                 parity.min_mask_iou)
        if not parity.ok(max_abs, min_iou):
            raise ModelError(f"{out}: parity check failed: max |logit diff| {parity.max_abs_diff:.3g} (limit "
                             f"{max_abs}), mask IoU min {parity.min_mask_iou:.5f} (limit {min_iou})")
        Path(candidate).replace(out)
    finally:
        Path(candidate).unlink(missing_ok=True)
    return parity


def export_model(model: torch.nn.Module, info: dict, out: Path, images: list[np.ndarray], training_data: str,
                 max_abs: float = 1e-3, min_iou: float = 0.999) -> tuple[ModelContract, Parity]:
    """Export, write the contract, check parity; only then move the file to ``out``."""
    if not images:
        raise ModelError("parity check needs at least one image")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.stem + ".partial.onnx")
    hw = _hw(info["input_hw"])
    contract = contract_for(info, training_data)
    try:
        to_onnx(model, tmp, hw)
        write_metadata(tmp, contract, doc=f"barkscan trunk segmentation: {contract.architecture}")
        parity = parity_gate(model, tmp, out, images, Preprocessing.from_contract(contract), max_abs, min_iou)
    finally:
        tmp.unlink(missing_ok=True)
    return contract, parity
