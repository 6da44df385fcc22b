"""int8 static quantization (QDQ) of an exported trunk model with ONNX Runtime's tools.

Activations are calibrated on real images (min-max over their preprocessed tensors, as the
runtime preprocesses them); weights are per-channel int8, activations uint8. The contract is
copied over, with the quantization recorded in ``extra``.
"""

from __future__ import annotations

import logging
import tempfile
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_static
from onnxruntime.quantization.shape_inference import quant_pre_process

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
    prep = Preprocessing.from_contract(contract)
    with tempfile.TemporaryDirectory() as tmp:
        pre = Path(tmp) / "pre.onnx"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # the quantizer's deprecation chatter
                quant_pre_process(str(fp32_path), str(pre), skip_symbolic_shape=True)
                quantize_static(str(pre), str(out_path), _Reader(images, prep), quant_format=QuantFormat.QDQ,
                                activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8, per_channel=True)
        except Exception as err:  # the quantizer raises assorted errors
            raise ModelError(f"{out_path}: int8 quantization failed ({type(err).__name__}: {err})") from err
    q = replace(contract, extra={**contract.extra, "quantization": f"int8 static QDQ, per-channel weights, "
                                 f"calibrated on {len(images)} images"})
    write_metadata(out_path, q, doc=f"barkscan trunk segmentation (int8): {contract.architecture}")
    return q
