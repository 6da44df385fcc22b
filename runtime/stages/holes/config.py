"""Config of the hole-detection stage: which detector runs, and each detector's parameters."""

from __future__ import annotations

from dataclasses import dataclass, field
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
