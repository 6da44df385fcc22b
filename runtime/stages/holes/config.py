"""Config of the hole-detection stage: which detector runs, and each detector's parameters."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from runtime.stages.holes.fusion import FusionConfig
from runtime.stages.holes.mser import MserConfig
from runtime.stages.holes.yolo import YoloConfig


@dataclass(frozen=True)
class HolesConfig:
    detector: Literal["mser", "yolov7", "fusion"] = "yolov7"
    mser: MserConfig = field(default_factory=MserConfig)
    yolov7: YoloConfig = field(default_factory=YoloConfig)
    fusion: FusionConfig = field(default_factory=FusionConfig)

    def yolo_model(self, detector: str) -> Path | None:
        """The YOLOv7 file ``detector`` runs (the fusion's own where ``holes.fusion.yolov7_model``
        names one), or None for a detector without YOLOv7 (MSER)."""
        if detector == "yolov7":
            return self.yolov7.model
        if detector == "fusion":
            return self.fusion.yolo(self.yolov7).model
        return None
