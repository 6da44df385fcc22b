"""The trunk stage on real ONNX Runtime sessions (no torch): component choice, extent, errors.

The test model is a 1x1 convolution built with onnx.helper whose logit is +10 where the red
channel is 255 and -10 where it is 0, so painted red shapes are exact "trunks".
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runtime.config import load_config
from runtime.errors import ConfigError, FrameError, ModelError
from runtime.inference.contract import ModelContract
from runtime.stages.segmentation import (
    Preprocessing,
    SegmentationConfig,
    TrunkSegmenter,
    choose_trunk,
    fill_mask_holes,
    preprocess,
    trunk_extent,
)

onnx = pytest.importorskip("onnx")
from onnx import TensorProto, helper  # noqa: E402

HW = (96, 80)  # model input (H, W)


def red_model(path: Path, contract: ModelContract | None = None, hw=HW, fixed: bool = True) -> Path:
    shape = [1, 3, *hw] if fixed else [1, 3, "h", "w"]
    out_shape = [1, 1, *hw] if fixed else [1, 1, "h", "w"]
    graph = helper.make_graph(
        [helper.make_node("Conv", ["images", "w", "b"], ["out"])], "red",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, shape)],
        [helper.make_tensor_value_info("out", TensorProto.FLOAT, out_shape)],
        [helper.make_tensor("w", TensorProto.FLOAT, [1, 3, 1, 1], [20.0, 0.0, 0.0]),
         helper.make_tensor("b", TensorProto.FLOAT, [1], [-10.0])])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    if contract is None:
        contract = ModelContract(task="segmentation", output_kind="binary_logits", input_hw=hw, scale=1 / 255,
                                 class_names=("trunk",), architecture="test conv1x1")
    if contract is not False:
        for k, v in contract.to_metadata().items():
            model.metadata_props.add(key=k, value=v)
    onnx.checker.check_model(model)
    path.write_bytes(model.SerializeToString())
    return path


@pytest.fixture(scope="module")
def segmenter(tmp_path_factory) -> TrunkSegmenter:
    path = red_model(tmp_path_factory.mktemp("m") / "red.onnx")
    return TrunkSegmenter(SegmentationConfig(model=path, threads=1))


def frame(h: int = 960, w: int = 800) -> np.ndarray:
    img = np.zeros((h, w, 3), np.uint8)
    img[..., 1] = 90  # green background, red channel 0
    return img


def paint(img: np.ndarray, x0: int, x1: int, y0: int = 0, y1: int | None = None) -> np.ndarray:
    img[y0:y1, x0:x1, 0] = 255
    return img


def test_vertical_trunk_extent_at_full_resolution(segmenter):
    img = paint(frame(), 300, 500)  # 200 px wide, all 960 rows
    t = segmenter(img)
    assert t.mask.shape == (960, 800) and t.mask.dtype == np.bool_
    assert t.height_px == 960
    assert abs(t.width_px - 200) <= 4
    assert abs(t.width_px * t.height_px - t.mask.sum()) < 1e-6 * t.mask.sum() + 1  # w*h = area in px
    x0, y0, x1, y1 = t.bbox_xyxy
    assert (y0, y1) == (0, 960) and abs(x0 - 300) <= 3 and abs(x1 - 500) <= 3
    assert abs(t.coverage - 200 / 800) < 0.01
    truth = np.zeros((960, 800), bool)
    truth[:, 300:500] = True
    assert (t.mask & truth).sum() / (t.mask | truth).sum() > 0.98


def test_slanted_trunk_width_is_mean_row_width(segmenter):
    img = frame()
    for y in range(960):  # parallelogram, 240 px wide per row, leaning
        x = 150 + y // 4
        img[y, x:x + 240, 0] = 255
    t = segmenter(img)
    assert t.height_px == 960
    assert abs(t.width_px - 240) <= 5


def test_largest_component_wins_over_centred_small_one(segmenter):
    img = paint(paint(frame(), 40, 300), 380, 440)  # big one at the left, thin one in the centre
    t = segmenter(img)
    assert t.mask[:, 150].all() and not t.mask[:, 410].any()
    assert abs(t.width_px - 260) <= 5


def test_nearly_equal_components_pick_the_one_nearest_the_centre(segmenter):
    img = paint(paint(frame(), 20, 200), 330, 500)  # 180 px at the edge, 170 px near the centre
    t = segmenter(img)
    assert t.mask[:, 415].all() and not t.mask[:, 100].any()


def test_holes_inside_the_trunk_are_filled(segmenter):
    img = paint(frame(), 250, 550)
    img[400:520, 350:450, 0] = 0  # a blown-out patch the model misses
    t = segmenter(img)
    assert t.mask[460, 400] and t.mask[400:520, 350:450].all()
    assert abs(t.width_px - 300) <= 5
    cfg = SegmentationConfig(model=Path(segmenter.path), threads=1, fill_holes=False)
    assert not TrunkSegmenter(cfg)(img).mask[460, 400]


def test_no_trunk_gives_an_empty_mask(segmenter):
    t = segmenter(frame())
    assert t.empty and t.width_px == 0 and t.height_px == 0 and not t.mask.any()
    assert t.mask.shape == (960, 800) and t.bbox_xyxy == (0, 0, 0, 0)


def test_tiny_blob_below_min_coverage_is_no_trunk(segmenter):
    img = paint(frame(), 390, 410, 400, 440)  # 0.1 % of the frame
    assert segmenter(img).empty
    cfg = SegmentationConfig(model=Path(segmenter.path), threads=1, min_coverage=0.0)
    assert not TrunkSegmenter(cfg)(img).empty


def test_any_frame_size_works(segmenter):
    img = paint(frame(2448, 2048), 824, 1224)
    t = segmenter(img)
    assert t.mask.shape == (2448, 2048) and t.height_px == 2448
    assert abs(t.width_px - 400) <= 15


def test_preprocess_follows_the_contract():
    prep = Preprocessing(input_hw=(4, 6), scale=1 / 255, mean=(0.5, 0.5, 0.5), std=(0.25, 0.5, 1.0))
    img = np.full((40, 60, 3), 255, np.uint8)
    x = preprocess(img, prep)
    assert x.shape == (1, 3, 4, 6) and x.dtype == np.float32 and x.flags.c_contiguous
    np.testing.assert_allclose(x[0, :, 0, 0], [2.0, 1.0, 0.5], rtol=1e-6)
    img[..., 0] = 0
    assert np.allclose(preprocess(img, prep)[0, 0], -2.0)


def test_pure_helpers():
    m = np.zeros((20, 20), bool)
    m[2:18, 5:15] = True
    m[8:10, 8:10] = False
    assert fill_mask_holes(m)[8:10, 8:10].all()
    open_notch = m.copy()
    open_notch[0:10, 9] = False  # a notch reaching the border is not a hole
    assert not fill_mask_holes(open_notch)[0, 9]
    assert trunk_extent(m) == ((5, 2, 15, 18), (m.sum() / 16), 16.0)
    assert trunk_extent(np.zeros((5, 5), bool)) == ((0, 0, 0, 0), 0.0, 0.0)
    assert not choose_trunk(np.zeros((5, 5), bool)).any()


@pytest.mark.parametrize("bad", [np.zeros((50, 40), np.uint8), np.zeros((50, 40, 3), np.float32),
                                 np.zeros((50, 40, 4), np.uint8), np.zeros((1, 1, 3), np.uint8)])
def test_bad_images_are_frame_errors(segmenter, bad):
    with pytest.raises(FrameError, match="HxWx3 uint8|too small"):
        segmenter(bad)


def test_missing_model_names_the_path(tmp_path):
    path = tmp_path / "absent.onnx"
    with pytest.raises(ModelError, match=str(path)):
        TrunkSegmenter(SegmentationConfig(model=path))


def test_corrupt_model_names_the_path(tmp_path):
    path = tmp_path / "corrupt.onnx"
    path.write_bytes(b"\x08\x07not an onnx file at all" * 10)
    with pytest.raises(ModelError, match=f"{path}.*not a loadable"):
        TrunkSegmenter(SegmentationConfig(model=path))


def test_model_without_contract_is_refused(tmp_path):
    path = red_model(tmp_path / "plain.onnx", contract=False)
    with pytest.raises(ModelError, match=f"{path}.*no barkscan model contract"):
        TrunkSegmenter(SegmentationConfig(model=path))


@pytest.mark.parametrize("change, message", [
    ({"task": "holes", "output_kind": "yolov7_grid"}, "task is 'holes'"),
    ({"output_kind": "yolov7_raw"}, "output_kind is 'yolov7_raw'"),
    ({"input_name": "pixels"}, "input 'pixels' is not a model input"),
    ({"output_name": "logits"}, "output 'logits' is not a model output"),
    ({"input_hw": (64, 64)}, "disagrees with contract input_hw"),
])
def test_contract_mismatch_is_refused(tmp_path, change, message):
    base = dict(task="segmentation", output_kind="binary_logits", input_hw=HW, scale=1 / 255)
    path = red_model(tmp_path / "m.onnx", contract=ModelContract(**{**base, **change}))
    with pytest.raises(ModelError, match=message) as err:
        TrunkSegmenter(SegmentationConfig(model=path))
    assert str(path) in str(err.value)


def test_dynamic_model_without_size_needs_config(tmp_path):
    contract = ModelContract(task="segmentation", output_kind="binary_logits", input_hw=None, scale=1 / 255)
    path = red_model(tmp_path / "dyn.onnx", contract=contract, fixed=False)
    with pytest.raises(ModelError, match="input_hw"):
        TrunkSegmenter(SegmentationConfig(model=path))
    seg = TrunkSegmenter(SegmentationConfig(model=path, input_hw=(64, 48)))
    assert abs(seg(paint(frame(), 300, 500)).width_px - 200) <= 6


def test_config_section_validates(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("segmentation:\n  threshold: 1.5\n")
    with pytest.raises(ConfigError, match="segmentation.threshold"):
        load_config(f)
    f.write_text("segmentation:\n  model: m.onnx\n  input_hw: [256, 208]\n  threads: 1\n")
    cfg = load_config(f).segmentation
    assert isinstance(cfg, SegmentationConfig)
    assert cfg.model == tmp_path / "m.onnx" and cfg.input_hw == (256, 208) and cfg.threads == 1
