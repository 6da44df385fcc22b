"""Our models and the thesis' model run in PyTorch eager (torch CPU) instead of ONNX Runtime, with
the runtime's own pre- and post-processing, so only the inference engine differs.

* ``TorchSegmenter``: ``runtime.stages.segmentation.preprocess`` -> torch module -> ``postprocess``;
  records its own preprocess / infer / postprocess milliseconds per call.
* ``torch_yolo_detector``: the runtime's ``YoloHoleDetector`` (tiling, letterbox, decoding, NMS)
  whose session is replaced by a torch module wrapped in the ONNX file's layout.

Weights are random (seeded): speed does not depend on them. torch is imported here, and this
module is imported only by configurations that need it.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import torch

from runtime.records import TrunkMask
from runtime.stages.segmentation import Preprocessing, SegmentationConfig, check_rgb, postprocess, preprocess


class TorchSegmenter:
    def __init__(self, arch: str, input_hw: tuple[int, int], config: SegmentationConfig | None = None) -> None:
        from export.segmentation.models import build_model
        from export.segmentation.train import IMAGENET_MEAN, IMAGENET_STD

        torch.manual_seed(0)
        self.model = build_model(arch).eval()
        self.prep = Preprocessing(input_hw=(input_hw[0], input_hw[1]), mean=IMAGENET_MEAN, std=IMAGENET_STD)
        self.config = config or SegmentationConfig()
        self.steps: list[dict[str, float]] = []

    def __call__(self, rgb: np.ndarray) -> TrunkMask:
        check_rgb(rgb)
        t0 = time.perf_counter()
        x = preprocess(rgb, self.prep)
        t1 = time.perf_counter()
        with torch.inference_mode():
            logits = self.model(torch.from_numpy(x))["out"][0, 0].numpy()
        t2 = time.perf_counter()
        mask = postprocess(logits, (rgb.shape[0], rgb.shape[1]), self.config)
        t3 = time.perf_counter()
        self.steps.append({"preprocess": (t1 - t0) * 1e3, "infer": (t2 - t1) * 1e3, "postprocess": (t3 - t2) * 1e3})
        return mask


class _TorchSession:
    """The one method of an ORT session that YoloHoleDetector.run uses."""

    def __init__(self, module: torch.nn.Module) -> None:
        self.module = module

    def run(self, output_names, feeds):
        (x,) = feeds.values()
        with torch.inference_mode():
            out = self.module(torch.from_numpy(np.ascontiguousarray(x)))
        outs = out if isinstance(out, (tuple, list)) else (out,)
        return [o.numpy() for o in outs][: len(output_names)]


def torch_yolo_detector(onnx_path: str, config):
    """A YoloHoleDetector for ``onnx_path`` (its layout, tiling, decoding) inferring in torch."""
    from export.yolo.decode import End2EndExport, GridExport, RawExport
    from runtime.stages.holes.yolo import YoloHoleDetector

    from .models_cache import random_yolo

    det = YoloHoleDetector(dataclasses.replace(config, model=onnx_path))
    model = random_yolo(det.layout.input_hw[0])
    wrap = {"yolov7_raw": RawExport, "yolov7_grid": GridExport}.get(det.layout.kind)
    module = wrap(model) if wrap else End2EndExport(model)
    det.model = dataclasses.replace(det.model, session=_TorchSession(module.eval()))
    return det
