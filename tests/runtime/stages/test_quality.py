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
def test_smear_of_a_low_noise_image_lowers_sharpness_and_an_enabled_gate_refuses_it(lighting, length):
    rendered = _frame(lighting)
    kernel = np.full((1, length), 1.0 / length, np.float32)  # sideways smear: the drone moving
    smeared = cv2.filter2D(rendered.rgb, -1, kernel)
    gate = QualityConfig(min_sharpness=0.45)
    sharp = measure_exposure(rendered.rgb, rendered.trunk_mask, gate).sharpness
    stats = measure_exposure(smeared, rendered.trunk_mask, gate)
    assert stats.sharpness < 0.75 * sharp
    assert "blurred" in check_exposure(stats, gate)
    assert check_exposure(stats, QualityConfig()) is None  # the default gates do not read it


def test_sharp_coarse_bark_far_away_passes_the_default_gates():
    """A sharp (no motion blur, no camera jitter) furrowed trunk at 3.9 m reads a low sharpness
    (coarse ridges, little fine detail): the old default gate (0.45) refused such frames, which
    left infested trees of that bark without a usable frame (docs/quality-2026-12-25-sharpness-gate.md)."""
    mix = sim.FamilyMix(bark=("furrowed",), background=("forest",), lighting=("overcast",), camera_jitter=False)
    f = sim.random_frame(3, state="healthy", lighting="overcast", families=mix, scale=0.5)
    assert f.distance_m > 3.5
    stats = measure_exposure(f.rgb, f.trunk_mask, QualityConfig())
    assert stats.sharpness < 0.45  # what the old default refused
    assert "blurred" in check_exposure(stats, QualityConfig(min_sharpness=0.45))
    assert check_exposure(stats, QualityConfig()) is None


def test_exposure_gates():
    cfg = QualityConfig()
    mask = np.ones((64, 64), bool)
    dark = np.full((64, 64, 3), 8, np.uint8)
    assert "too dark" in check_exposure(measure_exposure(dark, mask, cfg), cfg)
    white = np.full((64, 64, 3), 255, np.uint8)
    assert "clipped highlights: 100%" in check_exposure(measure_exposure(white, mask, cfg), cfg)
