"""area_downscale: the box average of cv2.INTER_AREA through exact halvings, on the sizes the
runtime asks for (5 MP frames to the trunk model's input and to the exposure sample) and on any
size hypothesis draws."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.stages.resample import area_downscale


def _smooth_frame(h: int, w: int, channels: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, (h, w, channels), np.uint8)
    return cv2.GaussianBlur(img, (0, 0), 2.0).reshape(h, w, channels).squeeze()


@pytest.mark.parametrize("size", [(160, 128), (512, 428), (612, 512), (306, 256), (2000, 1800)])
def test_frame_sizes_match_inter_area(size):
    img = _smooth_frame(2048, 2448, 3, 1)
    got = area_downscale(img, size)
    ref = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
    assert got.shape == ref.shape and got.dtype == np.uint8
    diff = np.abs(got.astype(int) - ref)
    # blurred noise is far busier than bark at 5 MP; the campaign frames' trunk masks and exposure
    # measures moved by less than 0.2 % (closing note of this change)
    assert diff.mean() < 2.0 and diff.max() <= 12


def test_halvings_are_the_box_average_exactly_on_block_constant_images():
    rng = np.random.default_rng(2)
    blocks = rng.integers(0, 256, (128, 153), np.uint8)
    img = np.kron(blocks, np.ones((16, 16), np.uint8))  # 2048 x 2448, constant on 16 x 16 blocks
    assert np.array_equal(area_downscale(img, (306, 256)), cv2.resize(img, (306, 256), interpolation=cv2.INTER_AREA))
    assert np.array_equal(area_downscale(img, (153, 128)), blocks)


def test_a_larger_target_is_resized_linearly_as_before():
    img = _smooth_frame(100, 120, 3, 3)
    for size in [(240, 200), (240, 50), (60, 200)]:
        assert np.array_equal(area_downscale(img, size), cv2.resize(img, size, interpolation=cv2.INTER_LINEAR))


def test_the_same_size_is_the_image_itself():
    img = _smooth_frame(64, 80, 3, 4)
    assert np.array_equal(area_downscale(img, (80, 64)), img)


@pytest.mark.parametrize("size", [(0, 10), (10, -1)])
def test_an_empty_target_is_refused(size):
    with pytest.raises(ValueError, match="must be positive"):
        area_downscale(np.zeros((8, 8), np.uint8), size)


@settings(max_examples=60, deadline=None)
@given(h=st.integers(1, 300), w=st.integers(1, 300), th=st.integers(1, 300), tw=st.integers(1, 300),
       value=st.integers(0, 255), channels=st.sampled_from([1, 3]), dtype=st.sampled_from([np.uint8, np.float32]))
def test_any_size_keeps_shape_dtype_and_constants(h, w, th, tw, value, channels, dtype):
    shape = (h, w) if channels == 1 else (h, w, channels)
    img = np.full(shape, value, dtype)
    out = area_downscale(img, (tw, th))
    assert out.shape[:2] == (th, tw) and out.dtype == img.dtype
    if dtype == np.uint8:
        assert np.all(out == value)
    else:  # float weights need not sum to exactly 1
        assert np.allclose(out, value, rtol=1e-5, atol=0)


@settings(max_examples=40, deadline=None)
@given(h=st.integers(16, 400), w=st.integers(16, 400), fx=st.floats(0.05, 1.0), fy=st.floats(0.05, 1.0),
       seed=st.integers(0, 2**16))
def test_any_downscale_is_close_to_inter_area(h, w, fx, fy, seed):
    img = _smooth_frame(h, w, 3, seed)
    size = (max(1, int(w * fx)), max(1, int(h * fy)))
    got = area_downscale(img, size).astype(int)
    ref = cv2.resize(img, size, interpolation=cv2.INTER_AREA).astype(int)
    assert np.abs(got - ref).mean() <= 1.0
