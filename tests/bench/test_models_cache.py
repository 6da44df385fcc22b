"""The speed bench times the hole model the runtime runs by default, and its int8 copy."""

from __future__ import annotations

from pathlib import Path

from bench.models_cache import PROJECT_ROOT, SHIPPED_YOLO, SHIPPED_YOLO_INT8
from runtime.stages.holes.yolo import YoloConfig


def test_bench_times_the_runtimes_default_hole_model_and_its_int8_copy():
    assert Path(SHIPPED_YOLO) == Path(YoloConfig().model)
    assert (PROJECT_ROOT / SHIPPED_YOLO).is_file()
    assert any((PROJECT_ROOT / f).is_file() for f in SHIPPED_YOLO_INT8)
