"""int8 static quantization (QDQ) with ONNX Runtime's tools, the one recipe both model kinds use.

Weights are per-channel int8, activations uint8, calibrated min-max on the batches a
``CalibrationDataReader`` hands out (real inputs, preprocessed as the runtime preprocesses them).
Per-channel DequantizeLinear needs opset 13: an older graph is converted first. The caller
copies the model's contract onto the result.
"""

from __future__ import annotations

import tempfile
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path

import onnx
from onnxruntime.quantization import CalibrationDataReader, CalibrationMethod, QuantFormat, QuantType, quantize_static
from onnxruntime.quantization.shape_inference import quant_pre_process

from runtime.errors import ModelError

MIN_OPSET = 13  # per-channel DequantizeLinear (its axis attribute)


def quantize_qdq(src: Path, dst: Path, reader: CalibrationDataReader, op_types: Sequence[str] | None = None,
                 exclude: Callable[[onnx.ModelProto], list[str]] | None = None) -> None:
    """Write the int8 QDQ copy of ``src`` to ``dst``. ``op_types`` limits the quantized operators
    (None: all); ``exclude(model)`` names nodes of the prepared graph that stay float."""
    with tempfile.TemporaryDirectory() as tmp:
        pre = Path(tmp) / "pre.onnx"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # the quantizer's deprecation chatter
                quant_pre_process(str(src), str(pre), skip_symbolic_shape=True)
                model = onnx.load(str(pre))
                if model.opset_import[0].version < MIN_OPSET:
                    from onnx import version_converter

                    model = version_converter.convert_version(model, MIN_OPSET)
                    onnx.save(model, str(pre))
                quantize_static(str(pre), str(dst), reader, quant_format=QuantFormat.QDQ, per_channel=True,
                                activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
                                op_types_to_quantize=list(op_types) if op_types is not None else None,
                                nodes_to_exclude=exclude(model) if exclude is not None else None,
                                calibrate_method=CalibrationMethod.MinMax)
        except Exception as err:  # the quantizer raises assorted errors
            raise ModelError(f"{dst}: int8 quantization failed ({type(err).__name__}: {err})") from err
