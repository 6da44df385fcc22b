"""The speed bench times the hole model the runtime runs by default, the fusion's own file and its
int8 copy."""

from __future__ import annotations

from pathlib import Path

from bench.models_cache import PROJECT_ROOT, SHIPPED_YOLO, SHIPPED_YOLO_INT8, SHIPPED_YOLO_TINY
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
    assert (PROJECT_ROOT / SHIPPED_YOLO).is_file() and (PROJECT_ROOT / SHIPPED_YOLO_TINY).is_file()
    assert any((PROJECT_ROOT / f).is_file() for f in SHIPPED_YOLO_INT8)
