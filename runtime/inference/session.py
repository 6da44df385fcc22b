"""Opening ONNX Runtime sessions, the one place ONNX Runtime errors are mapped to ModelError.

Sessions are pinned to a fixed number of intra-op threads (default 2, the companion computer's
cores) and one inter-op thread, with spinning off so an idle session does not burn a core that
the camera or MAVLink threads need.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass

import onnxruntime as ort

from runtime.errors import ModelError
from runtime.inference.contract import ModelContract

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class LoadedModel:
    path: str
    session: ort.InferenceSession
    contract: ModelContract | None
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    metadata: dict[str, str]


def open_session(path: str | os.PathLike, threads: int = 2) -> LoadedModel:
    """Open ``path`` on the CPU; raise ModelError naming the file if it is missing or corrupt."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ModelError(f"model file not found: {path}")
    if threads < 1:
        raise ModelError(f"{path}: threads must be >= 1, got {threads}")
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    opts.add_session_config_entry("session.intra_op.allow_spinning", "0")
    opts.log_severity_level = 3
    try:
        sess = ort.InferenceSession(path, sess_options=opts, providers=["CPUExecutionProvider"])
    except Exception as err:  # ORT raises several private exception types
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise ModelError(f"{path}: not a loadable ONNX model ({first})") from err
    meta = dict(sess.get_modelmeta().custom_metadata_map)
    contract = ModelContract.from_metadata(meta, where=path)
    return LoadedModel(
        path=path,
        session=sess,
        contract=contract,
        input_names=tuple(i.name for i in sess.get_inputs()),
        output_names=tuple(o.name for o in sess.get_outputs()),
        metadata=meta,
    )
