"""The shipped trunk model (models/trunk-lraspp-mnv3.onnx) on fresh sim frames, through the runtime stage.

Seeds here were never used for training (the training sets are seeds 1 and 2 of the dataset
writer, drawn from other generators); a loose floor, the model card has the real scores.
"""

from __future__ import annotations

import numpy as np
import pytest

from runtime.config import load_config
from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter
from sim import random_frame


@pytest.fixture(scope="module")
def shipped(project_root) -> TrunkSegmenter:
    cfg = load_config(None).segmentation
    assert cfg.model == project_root / "models" / "trunk-lraspp-mnv3.onnx"
    return TrunkSegmenter(SegmentationConfig(model=cfg.model, threads=1))


def test_shipped_model_carries_its_contract(shipped):
    c = shipped.contract
    assert c.task == "segmentation" and c.output_kind == "binary_logits" and c.class_names == ("trunk",)
    assert "SYNTHETIC" in c.training_data and c.git_revision and c.input_hw == shipped.prep.input_hw


@pytest.mark.parametrize("seed, lighting", [(9101, "overcast"), (9102, "direct_sun"), (9103, "dappled")])
def test_shipped_model_finds_the_sim_trunk(shipped, seed, lighting):
    f = random_frame(seed, lighting=lighting, scale=0.25)
    t = shipped(f.rgb)
    truth = f.trunk_mask.astype(bool)
    iou = (t.mask & truth).sum() / (t.mask | truth).sum()
    assert iou > 0.85, f"IoU {iou:.3f}"
    assert abs(t.height_px - f.trunk_height_px) <= 0.1 * f.trunk_height_px
    assert abs(t.width_px - f.trunk_width_px) <= 0.1 * f.trunk_width_px
    assert np.isclose(t.width_px * t.height_px, t.mask.sum())
