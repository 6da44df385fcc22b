"""Quality gates on simulated frames (real renders, fixed seeds)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.stages.quality import QualityConfig, check_exposure, hole_contrast_to_noise, measure_exposure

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


def _noisy(level: float, noise: float, size: int = 256, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    grey = np.clip(level + rng.normal(0.0, noise, (size, size)), 0, 255).astype(np.uint8)
    return np.dstack([grey] * 3)


@settings(max_examples=40, deadline=None)
@given(level=st.floats(20, 200), noise=st.floats(1.0, 20.0), radius=st.floats(0.5, 12.0), seed=st.integers(0, 99))
def test_hole_cnr_rises_with_level_and_hole_size_and_falls_with_noise(level, noise, radius, seed):
    mask = np.ones((256, 256), bool)
    base = hole_contrast_to_noise(_noisy(level, noise, seed=seed), mask, (128, 128), radius)
    assert np.isfinite(base) and base > 0
    assert hole_contrast_to_noise(_noisy(level, 2 * noise, seed=seed), mask, (128, 128), radius) < base
    assert hole_contrast_to_noise(_noisy(level, noise, seed=seed), mask, (128, 128), radius + 2.0) > base
    assert hole_contrast_to_noise(_noisy(min(255.0, level + 40), noise, seed=seed), mask, (128, 128), radius) > base


@given(cx=st.integers(-500, 900), cy=st.integers(-500, 900), window=st.integers(64, 600))
def test_hole_cnr_window_is_clipped_to_the_frame_and_needs_trunk(cx, cy, window):
    rgb = _noisy(100, 5, size=300)
    mask = np.zeros((300, 300), bool)
    assert hole_contrast_to_noise(rgb, mask, (cx, cy), 3.0, window) == 0.0  # no trunk: not measured
    mask[:, 100:200] = True
    v = hole_contrast_to_noise(rgb, mask, (cx, cy), 3.0, window)
    assert v == 0.0 or 10 < v < 1000


def test_dark_noisy_far_frames_are_refused_when_the_gate_is_on():
    gate = QualityConfig(min_hole_cnr=30.0)
    mask = np.ones((512, 512), bool)
    dark = measure_exposure(_noisy(25, 6, size=512), mask, gate, hole_radius_px=2.5)
    bright = measure_exposure(_noisy(110, 3, size=512), mask, gate, hole_radius_px=2.5)
    assert dark.hole_cnr < 30 < bright.hole_cnr
    assert "holes not resolvable against the noise" in check_exposure(dark, gate)
    assert check_exposure(bright, gate) is None
    assert check_exposure(dark, QualityConfig()) is None  # off by default
    unmeasured = measure_exposure(_noisy(25, 6, size=512), mask, gate)  # no hole radius: 0, never refused
    assert unmeasured.hole_cnr == 0.0 and check_exposure(unmeasured, gate) is None


def test_an_underexposed_sim_frame_reads_a_lower_hole_cnr_than_the_same_tree_in_soft_light():
    from runtime.stages.holes.geometry import expected_hole_radius_px

    cnr = {}
    for lighting in ("overcast", "underexposed"):
        f = _frame(lighting)
        r = expected_hole_radius_px(f.camera.fx_px, f.distance_m)
        cnr[lighting] = measure_exposure(f.rgb, f.trunk_mask, QualityConfig(), r).hole_cnr
    assert 0 < cnr["underexposed"] < 0.7 * cnr["overcast"]
