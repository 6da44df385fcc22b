"""YOLOv7 ONNX hole detector. PLACEHOLDER: owned by the YOLOv7 work."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class YoloConfig:
    model: Path = Path("models/holes-yolov7-tiny.onnx")
    threads: int = 2
