"""The contract between an exported model and the runtime, stored in ONNX ``metadata_props``.

The training side (``export/``) writes it; the runtime reads and checks it at load, so a model
carries its own preprocessing and output meaning. Keys are prefixed ``barkscan.``; values are
strings (JSON for lists). Files exported by other tools (e.g. the official YOLOv7 export.py)
carry no contract: loaders then fall back to documented defaults for that model family, or to
config keys, and say so once per file (:func:`warn_once`); docs/interop.md section 1 lists what
such files hold.
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
import os
from dataclasses import asdict, dataclass, field, fields

from runtime.errors import ModelError

log = logging.getLogger(__name__)
_WARNED: set[tuple[str, str]] = set()

PREFIX = "barkscan."
CONTRACT_VERSION = "1"

TASKS = ("segmentation", "holes")
OUTPUT_KINDS = (
    "binary_logits",  # segmentation: [B,1,H,W] logits, sigmoid > 0.5 is trunk
    "yolov7_raw",  # holes: official default layout, per-scale raw logits
    "yolov7_grid",  # holes: [B,N,5+nc] decoded boxes
    "yolov7_end2end",  # holes: [num_det,7] with ONNX NonMaxSuppression
)


@dataclass(frozen=True)
class ModelContract:
    task: str
    output_kind: str
    input_name: str = "images"
    output_name: str = "out"
    input_hw: tuple[int, int] | None = None  # None = dynamic H, W (any multiple of ``stride``)
    stride: int = 1
    color: str = "RGB"
    scale: float = 1.0 / 255.0
    mean: tuple[float, float, float] = (0.0, 0.0, 0.0)
    std: tuple[float, float, float] = (1.0, 1.0, 1.0)
    class_names: tuple[str, ...] = ()
    architecture: str = ""
    training_data: str = ""
    git_revision: str = ""
    date: str = ""
    extra: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.task not in TASKS:
            raise ModelError(f"model contract: task {self.task!r} not in {TASKS}")
        if self.output_kind not in OUTPUT_KINDS:
            raise ModelError(f"model contract: output_kind {self.output_kind!r} not in {OUTPUT_KINDS}")
        if self.color not in ("RGB", "BGR"):
            raise ModelError(f"model contract: color {self.color!r} must be RGB or BGR")

    def to_metadata(self) -> dict[str, str]:
        out = {PREFIX + "contract_version": CONTRACT_VERSION}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "extra":
                for k, v in value.items():
                    out[PREFIX + "extra." + k] = str(v)
                continue
            out[PREFIX + f.name] = value if isinstance(value, str) else json.dumps(value)
        return out

    @classmethod
    def from_metadata(cls, meta: dict[str, str], where: str = "model") -> "ModelContract | None":
        """Parse a contract from ONNX metadata; None when the file carries none."""
        if PREFIX + "contract_version" not in meta:
            return None
        version = meta[PREFIX + "contract_version"]
        if version != CONTRACT_VERSION:
            raise ModelError(f"{where}: contract version {version!r} is not supported (want {CONTRACT_VERSION})")
        kwargs: dict = {}
        extra = {k[len(PREFIX) + 6 :]: v for k, v in meta.items() if k.startswith(PREFIX + "extra.")}
        for f in fields(cls):
            key = PREFIX + f.name
            if f.name == "extra" or key not in meta:
                continue
            raw = meta[key]
            if f.type in ("str",) or f.name in ("task", "output_kind", "input_name", "output_name", "color",
                                                   "architecture", "training_data", "git_revision", "date"):
                kwargs[f.name] = raw
                continue
            try:
                value = json.loads(raw)
            except json.JSONDecodeError as err:
                raise ModelError(f"{where}: metadata {key}={raw!r} is not valid JSON") from err
            if isinstance(value, list):
                value = tuple(value)
            kwargs[f.name] = value
        missing = [n for n in ("task", "output_kind") if n not in kwargs]
        if missing:
            raise ModelError(f"{where}: metadata lacks {', '.join(PREFIX + m for m in missing)}")
        return cls(**kwargs, extra=extra)

    def as_dict(self) -> dict:
        return asdict(self)


def file_sha256(path: str | os.PathLike) -> str:
    """The file's SHA-256 (hex): which weights a calibration was fitted with, whatever the file is
    called. Remembered per (real path, size, mtime), so a process hashes each model once."""
    real = os.path.realpath(os.fspath(path))
    st = os.stat(real)
    return _sha256(real, st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=32)
def _sha256(real: str, size: int, mtime_ns: int) -> str:
    h = hashlib.sha256()
    with open(real, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def warn_once(path: str | os.PathLike, key: str, message: str) -> bool:
    """Log ``path: message`` as a WARNING the first time a process meets this file (by its real path)
    without what config ``key`` would supply; True when it was logged now. The service opens a model
    once, but tests, benchmarks and offline runs open the same file many times."""
    token = (os.path.realpath(os.fspath(path)), key)
    if token in _WARNED:
        return False
    _WARNED.add(token)
    log.warning("%s: %s", os.fspath(path), message)
    return True
