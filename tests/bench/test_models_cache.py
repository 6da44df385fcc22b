"""The speed bench times the hole model the runtime runs by default (the P3 file's int8 copy), the
P3 file in fp32, the fusion's own file and its int8 copy."""

from __future__ import annotations

from pathlib import Path

from bench.models_cache import PROJECT_ROOT, SHIPPED_YOLO, SHIPPED_YOLO_INT8, SHIPPED_YOLO_P3, SHIPPED_YOLO_TINY
from runtime.config import load_config
from runtime.stages.holes.fusion import FusionConfig
from runtime.stages.holes.yolo import YoloConfig


def test_bench_times_the_runtimes_default_hole_model_the_fusions_file_and_its_int8_copy():
    assert Path(SHIPPED_YOLO) == Path(YoloConfig().model)
    assert Path(SHIPPED_YOLO_TINY) == Path(FusionConfig().yolov7_model)
    cfg = load_config(None)  # runtime/default.yml says the same (its paths resolved against the project)
    assert cfg.holes.yolo_model("yolov7") == PROJECT_ROOT / SHIPPED_YOLO
    assert cfg.holes.yolo_model("fusion") == PROJECT_ROOT / SHIPPED_YOLO_TINY
    assert cfg.holes.yolo_model("mser") is None
    assert all((PROJECT_ROOT / f).is_file() for f in (SHIPPED_YOLO, SHIPPED_YOLO_P3, SHIPPED_YOLO_TINY))
    assert any((PROJECT_ROOT / f).is_file() for f in SHIPPED_YOLO_INT8)
