"""int8 static quantization (QDQ) of an exported trunk model (``export.quantize``'s recipe).

Activations are calibrated on real images (min-max over their preprocessed tensors, as the
runtime preprocesses them); every operator is quantized. The contract is copied over, with the
quantization recorded in ``extra``.
"""

from __future__ import annotations

import logging
from dataclasses import replace
from pathlib import Path

import numpy as np
from onnxruntime.quantization import CalibrationDataReader

from export.quantize import quantize_qdq
from runtime.errors import ModelError
from runtime.inference.contract import ModelContract
from runtime.stages.segmentation import Preprocessing, preprocess

from .onnx_export import write_metadata

log = logging.getLogger(__name__)


class _Reader(CalibrationDataReader):
    def __init__(self, images: list[np.ndarray], prep: Preprocessing) -> None:
        self._it = iter([{"images": preprocess(im, prep)} for im in images])

    def get_next(self):
        return next(self._it, None)


def quantize_int8(fp32_path: Path, out_path: Path, images: list[np.ndarray], contract: ModelContract) -> ModelContract:
    if not images:
        raise ModelError("int8 quantization needs calibration images (--calib-data)")
    quantize_qdq(Path(fp32_path), Path(out_path), _Reader(images, Preprocessing.from_contract(contract)))
    q = replace(contract, extra={**contract.extra, "quantization": f"int8 static QDQ, per-channel weights, "
                                 f"calibrated on {len(images)} images"})
    write_metadata(out_path, q, doc=f"barkscan trunk segmentation (int8): {contract.architecture}")
    return q
