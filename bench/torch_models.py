"""Our models and the thesis' model run in PyTorch eager (torch CPU) instead of ONNX Runtime, with
the runtime's own pre- and post-processing, so only the inference engine differs.

* ``TorchSegmenter``: ``runtime.stages.segmentation.preprocess`` -> torch module -> ``postprocess``
  (given the LiDAR distance and the intrinsics, as ``TrunkSegmenter``); records its own
  preprocess / infer / postprocess milliseconds per call.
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

from runtime.records import Intrinsics, TrunkMask
from runtime.stages.segmentation import Preprocessing, SegmentationConfig, check_rgb, postprocess, preprocess


class TorchSegmenter:
    """The trunk stage with torch inference: ``TrunkSegmenter``'s preprocessing and postprocessing
    (the trunk at the LiDAR distance when ``distance_m`` and ``intrinsics`` are given, else the
    largest component), called by the pipeline as ``TrunkSegmenter`` is (``uses_distance``)."""

    uses_distance = True  # Pipeline.process passes the LiDAR distance and the frame's intrinsics

    def __init__(self, arch: str, input_hw: tuple[int, int], config: SegmentationConfig | None = None) -> None:
        from export.segmentation.models import build_model
        from export.segmentation.train import IMAGENET_MEAN, IMAGENET_STD

        torch.manual_seed(0)
        self.model = build_model(arch).eval()
        self.prep = Preprocessing(input_hw=(input_hw[0], input_hw[1]), mean=IMAGENET_MEAN, std=IMAGENET_STD)
        self.config = config or SegmentationConfig()
        self.steps: list[dict[str, float]] = []

    @classmethod
    def of_module(cls, module: torch.nn.Module, prep: Preprocessing,
                  config: SegmentationConfig | None = None) -> TorchSegmenter:
        """A segmenter around ``module`` (a [B,3,H,W] batch in, ``{"out": [B,1,H,W] logits}`` out,
        as the torchvision segmentation models) with ``prep`` (e.g. an ONNX model's contract)."""
        self = cls.__new__(cls)
        self.model = module.eval()
        self.prep = prep
        self.config = config or SegmentationConfig()
        self.steps = []
        return self

    def __call__(self, rgb: np.ndarray, distance_m: float | None = None,
                 intrinsics: Intrinsics | None = None) -> TrunkMask:
        check_rgb(rgb)
        t0 = time.perf_counter()
        x = preprocess(rgb, self.prep)
        t1 = time.perf_counter()
        with torch.inference_mode():
            logits = self.model(torch.from_numpy(x))["out"][0, 0].numpy()
        t2 = time.perf_counter()
        mask = postprocess(logits, (rgb.shape[0], rgb.shape[1]), self.config, distance_m, intrinsics, rgb)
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
