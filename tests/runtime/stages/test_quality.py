"""Quality gates on simulated frames (real renders, fixed seeds)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from runtime.stages.quality import QualityConfig, check_exposure, measure_exposure

sim = pytest.importorskip("sim")


_CACHE: dict = {}


def _frame(lighting):
    if lighting not in _CACHE:
        _CACHE[lighting] = sim.random_frame(7, state="healthy", lighting=lighting, scale=0.5)
    return _CACHE[lighting]


@pytest.fixture(params=["overcast", "direct_sun", "underexposed"])
def rendered(request):
    return _frame(request.param)


def test_sim_frames_pass_every_gate(rendered):
    stats = measure_exposure(rendered.rgb, rendered.trunk_mask, QualityConfig())
    assert check_exposure(stats, QualityConfig()) is None, stats


# (not underexposed: a smear applied after the sensor noise leaves that noise's fine detail)
@pytest.mark.parametrize("lighting", ["overcast", "direct_sun"])
@pytest.mark.parametrize("length", [15, 31])
def test_motion_blur_is_caught(lighting, length):
    rendered = _frame(lighting)
    kernel = np.full((1, length), 1.0 / length, np.float32)  # sideways smear: the drone moving
    smeared = cv2.filter2D(rendered.rgb, -1, kernel)
    sharp = measure_exposure(rendered.rgb, rendered.trunk_mask, QualityConfig()).sharpness
    stats = measure_exposure(smeared, rendered.trunk_mask, QualityConfig())
    assert stats.sharpness < 0.75 * sharp
    assert "blurred" in check_exposure(stats, QualityConfig())


def test_exposure_gates():
    cfg = QualityConfig()
    mask = np.ones((64, 64), bool)
    dark = np.full((64, 64, 3), 8, np.uint8)
    assert "too dark" in check_exposure(measure_exposure(dark, mask, cfg), cfg)
    white = np.full((64, 64, 3), 255, np.uint8)
    assert "clipped highlights: 100%" in check_exposure(measure_exposure(white, mask, cfg), cfg)
