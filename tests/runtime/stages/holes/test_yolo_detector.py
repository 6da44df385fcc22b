"""The YOLOv7 hole detector on hand-built ONNX files (no torch): TensorRT layouts are refused with
the documented message, a hole on a tile border is found once, bad input is a clear error."""

from __future__ import annotations

import numpy as np
import pytest

onnx = pytest.importorskip("onnx")
from onnx import TensorProto, helper, numpy_helper  # noqa: E402

from runtime.errors import InputError, ModelError  # noqa: E402
from runtime.records import TrunkMask  # noqa: E402
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector  # noqa: E402

SIZE = 64
HOLE = 10  # px, the dark squares the hand-built detector finds


def _save(model, path):
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


def dark_square_detector(path, size=SIZE, box=HOLE):
    """An official-style --grid file (no metadata): obj = share of dark pixels in a 9x9 window,
    one row per pixel with a box of ``box`` px centred on it."""
    n = size * size
    ys, xs = np.mgrid[0:size, 0:size]
    xy = np.stack([xs.ravel() + 0.5, ys.ravel() + 0.5], 1).astype(np.float32)[None]
    inits = [numpy_helper.from_array(xy, "xy"), numpy_helper.from_array(np.full((1, n, 2), box, np.float32), "wh"),
             numpy_helper.from_array(np.ones((1, n, 1), np.float32), "cls"),
             numpy_helper.from_array(np.array(0.3, np.float32), "thr"),
             numpy_helper.from_array(np.array([1, n, 1], np.int64), "shape")]
    nodes = [helper.make_node("ReduceMean", ["images"], ["gray"], axes=[1], keepdims=1),
             helper.make_node("Less", ["gray", "thr"], ["dark_b"]),
             helper.make_node("Cast", ["dark_b"], ["dark"], to=TensorProto.FLOAT),
             helper.make_node("AveragePool", ["dark"], ["obj4"], kernel_shape=[9, 9], pads=[4, 4, 4, 4],
                              count_include_pad=1),
             helper.make_node("Reshape", ["obj4", "shape"], ["obj"]),
             helper.make_node("Concat", ["xy", "wh", "obj", "cls"], ["output"], axis=2)]
    images = helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])
    graph = helper.make_graph(nodes, "dark_squares", [images],
                              [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, n, 6])], inits)
    return _save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)]), path)


def _frame(h, w, squares):
    img = np.full((h, w, 3), 150, np.uint8)
    for x, y in squares:
        img[y:y + HOLE, x:x + HOLE] = 30
    return img


def _trunk(mask):
    ys, xs = np.nonzero(mask)
    return TrunkMask(mask, (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1),
                     float(xs.max() - xs.min() + 1), float(ys.max() - ys.min() + 1), float(mask.mean()))


@pytest.fixture(scope="module")
def squares_model(tmp_path_factory):
    return dark_square_detector(tmp_path_factory.mktemp("yolo-rt") / "squares.onnx")


def _detector(path, **kw):
    cfg = dict(model=path, conf_threshold=0.9, overlap_px=16, model_hole_px=HOLE, expected_hole_px=HOLE) | kw
    return YoloHoleDetector(YoloConfig(**cfg))


def test_official_grid_file_without_metadata_is_recognised(squares_model):
    det = _detector(squares_model)
    assert (det.layout.kind, det.layout.input_hw, det.layout.batch) == ("yolov7_grid", (SIZE, SIZE), 1)
    assert det.model.contract is None and det.layout.hole_px == HOLE


@pytest.mark.parametrize("x", range(34, 72, 3))
def test_a_hole_on_a_tile_border_is_found_once(squares_model, x):
    det = _detector(squares_model)
    h, w = 120, 200
    _, tiles = det.plan((w, h), (0, 0, w, h), None)
    assert [t.xyxy[0] for t in tiles][:2] == [0, 45]  # the first border overlap is x in [45, 64)
    holes = det(_frame(h, w, [(x, 50)]), _trunk(np.ones((h, w), bool)))
    assert len(holes) == 1
    np.testing.assert_allclose(holes.xy_px[0], [x + HOLE / 2, 50 + HOLE / 2], atol=1.0)
    assert holes.radius_px[0] == pytest.approx(HOLE / 2)


def test_holes_across_a_frame_are_each_found_once_and_outside_the_mask_dropped(squares_model):
    h, w = 300, 400
    rng = np.random.default_rng(1)
    squares = [(int(x), int(y)) for x, y in zip(rng.integers(5, w - 20, 40), rng.integers(5, h - 20, 40))]
    squares = [s for i, s in enumerate(squares)
               if all(max(abs(s[0] - t[0]), abs(s[1] - t[1])) > 16 for t in squares[:i])
               and min(abs(s[0] + HOLE / 2 - 60), abs(s[0] + HOLE / 2 - 320)) > 2]  # not ambiguous at the mask edge
    mask = np.zeros((h, w), bool)
    mask[:, 60:320] = True
    holes = _detector(squares_model)(_frame(h, w, squares), _trunk(mask))
    want = sorted((x + HOLE / 2, y + HOLE / 2) for x, y in squares if 60 <= x + HOLE / 2 < 320)
    got = sorted(map(tuple, holes.xy_px))
    assert len(got) == len(want)
    np.testing.assert_allclose(np.array(got), np.array(want), atol=1.0)


@pytest.mark.parametrize("workers, threads", [(2, 2), (3, 3), (2, 4)])
def test_tiles_run_at_once_give_the_same_holes_as_one_after_another(squares_model, workers, threads):
    """holes.yolov7.tile_workers: several tiles in flight on one session (ORT runs concurrently),
    the detections bit for bit those of the sequential run, whatever finishes first."""
    h, w = 300, 400
    rng = np.random.default_rng(4)
    squares = [(int(x), int(y)) for x, y in zip(rng.integers(5, w - 20, 30), rng.integers(5, h - 20, 30))]
    img, trunk = _frame(h, w, squares), _trunk(np.ones((h, w), bool))
    one, steps_one = _detector(squares_model, tile_workers=1).run(img, trunk)
    det = _detector(squares_model, tile_workers=workers, threads=threads)
    assert det.workers == workers
    assert det.model.session.get_session_options().intra_op_num_threads == threads // workers
    for _ in range(3):
        many, steps = det.run(img, trunk)
        assert steps.n_tiles == steps_one.n_tiles > workers
        for field_ in ("xy_px", "radius_px", "score"):
            assert np.array_equal(getattr(many, field_), getattr(one, field_)), field_
    assert len(one) > 10


def test_tile_workers_never_use_more_threads_than_asked(squares_model):
    one = _detector(squares_model, tile_workers=2, threads=1)  # e.g. a calibration run pinned to one core
    assert one.workers == 1 and one.model.session.get_session_options().intra_op_num_threads == 1


def test_scale_follows_the_expected_hole_size(squares_model):
    det = _detector(squares_model)
    h, w = 200, 300
    img = np.full((h, w, 3), 150, np.uint8)
    img[100:120, 150:170] = 30  # a 20 px hole: the detector resizes by 0.5 to its 10 px
    holes = det(img, _trunk(np.ones((h, w), bool)), hole_radius_px=10.0)
    assert len(holes) == 1
    np.testing.assert_allclose(holes.xy_px[0], [160, 110], atol=2.0)
    assert holes.radius_px[0] == pytest.approx(10.0, abs=1.0)
    scale, tiles = det.plan((w, h), (0, 0, w, h), 10.0)
    assert scale == 0.5 and tiles[0].width_px == 128
    # working_hole_px: scale to another hole size than the trained one (fewer tiles when smaller)
    small = _detector(squares_model, working_hole_px=HOLE * 0.8)
    s2, tiles2 = small.plan((w, h), (0, 0, w, h), 10.0)
    assert s2 == pytest.approx(0.4) and tiles2[0].width_px == 160
    big = (1000, 800)
    assert len(small.plan(big, (0, 0, *big), 10.0)[1]) < len(det.plan(big, (0, 0, *big), 10.0)[1])
    # (the hand-built model finds only its own 10 px squares: at 8 px this hole is not one)
    assert len(small(img, _trunk(np.ones((h, w), bool)), hole_radius_px=10.0)) == 0


def _trt_plugin_file(path):
    boxes = helper.make_tensor_value_info("det_boxes", TensorProto.FLOAT, [1, 100, 4])
    node = helper.make_node("EfficientNMS_TRT", ["images"], ["num_dets", "det_boxes", "det_scores", "det_classes"],
                            domain="TRT", background_class=-1, max_output_boxes=100)
    images = helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, 64, 64])
    graph = helper.make_graph([node], "trt", [images],
                              [helper.make_tensor_value_info("num_dets", TensorProto.INT32, [1, 1]), boxes,
                               helper.make_tensor_value_info("det_scores", TensorProto.FLOAT, [1, 100]),
                               helper.make_tensor_value_info("det_classes", TensorProto.INT32, [1, 100])])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12), helper.make_opsetid("TRT", 1)])
    model.ir_version = 8
    onnx.save(model, str(path))
    return path


def _four_named_outputs_file(path):
    """Loads in ONNX Runtime (plain ops) but has the TensorRT layout's four outputs."""
    nodes = [helper.make_node("ReduceMax", ["images"], ["num_dets_f"], axes=[1, 2, 3], keepdims=0),
             helper.make_node("Cast", ["num_dets_f"], ["num_dets"], to=TensorProto.INT32),
             helper.make_node("Identity", ["images"], ["det_boxes"]),
             helper.make_node("Identity", ["images"], ["det_scores"]),
             helper.make_node("Identity", ["images"], ["det_classes"])]
    x = [1, 3, 64, 64]
    graph = helper.make_graph(nodes, "trt_names", [helper.make_tensor_value_info("images", TensorProto.FLOAT, x)],
                              [helper.make_tensor_value_info("num_dets", TensorProto.INT32, [1])] +
                              [helper.make_tensor_value_info(n, TensorProto.FLOAT, x)
                               for n in ("det_boxes", "det_scores", "det_classes")])
    return _save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)]), path)


@pytest.mark.parametrize("build", [_trt_plugin_file, _four_named_outputs_file])
def test_tensorrt_layouts_are_refused_with_the_flags_to_use(tmp_path, build):
    path = build(tmp_path / "trt.onnx")
    with pytest.raises(ModelError) as err:
        YoloHoleDetector(YoloConfig(model=path))
    msg = str(err.value)
    assert str(path) in msg and "TensorRT" in msg
    assert "`--grid`" in msg and "`--grid --end2end --max-wh 640`" in msg


def test_missing_and_corrupt_models_are_model_errors(tmp_path):
    with pytest.raises(ModelError, match="not found"):
        YoloHoleDetector(YoloConfig(model=tmp_path / "none.onnx"))
    bad = tmp_path / "bad.onnx"
    bad.write_bytes(b"not a model")
    with pytest.raises(ModelError, match="bad.onnx"):
        YoloHoleDetector(YoloConfig(model=bad))


def test_bad_input_is_a_clear_error(squares_model):
    det = _detector(squares_model)
    mask = np.ones((50, 60), bool)
    with pytest.raises(InputError, match="RGB"):
        det(np.zeros((50, 60), np.uint8), _trunk(mask))
    with pytest.raises(InputError, match="does not match"):
        det(np.zeros((40, 60, 3), np.uint8), _trunk(mask))


def test_an_empty_trunk_gives_no_holes(squares_model):
    det = _detector(squares_model)
    empty = TrunkMask(np.zeros((50, 60), bool), (0, 0, 0, 0), 0.0, 0.0, 0.0)
    holes = det(_frame(50, 60, [(10, 10)]), empty)
    assert len(holes) == 0 and holes.source == "yolov7"


@pytest.mark.parametrize("bad, key", [(dict(tile_px=100), "multiple of 32"), (dict(overlap_px=320), "below tile_px"),
                                      (dict(min_scale=2.0, max_scale=1.0), "min_scale")])
def test_config_rejects_inconsistent_values(bad, key):
    with pytest.raises(ValueError, match=key):
        YoloConfig(**bad)


class _Blobs:
    """Stands in for the MSER detector: returns fixed holes (the fusion rule is what is tested)."""

    def __init__(self, circles):
        self.circles = np.asarray(circles, np.float32).reshape(-1, 3)

    def __call__(self, rgb, trunk, hole_radius_px=None):
        from runtime.records import Holes

        return Holes.from_circles(self.circles, "mser", score=np.full(len(self.circles), 0.5, np.float32))


def test_fusion_keeps_confident_yolo_holes_and_weak_ones_only_when_mser_confirms(squares_model):
    from runtime.stages.holes.fusion import FusionConfig, FusionHoleDetector

    h, w = 120, 160
    img = _frame(h, w, [(20, 20)])  # a 10 px square: score 1.0
    img[70:78, 100:108] = 30  # an 8 px square: score 64/81, a weak candidate
    img[70:78, 30:38] = 30  # another weak one, that MSER does not confirm
    cfg = YoloConfig(model=squares_model, conf_threshold=0.9, overlap_px=16, model_hole_px=HOLE, expected_hole_px=HOLE)
    fusion = FusionConfig(rule="confirm", yolov7_low=0.75, yolov7_model=None)  # runs cfg.model
    trunk = _trunk(np.ones((h, w), bool))
    fused = FusionHoleDetector(cfg, fusion, _Blobs([(104.5, 74.0, 4.0)]))(img, trunk)
    assert fused.source == "fusion"
    got = sorted(map(tuple, fused.xy_px.round()))
    assert len(got) == 2 and got[0] == pytest.approx((25, 25), abs=1) and got[1] == pytest.approx((104, 74), abs=1)
    weak = fused.score[np.argmin(np.abs(fused.xy_px[:, 0] - 104))]
    assert weak == pytest.approx(1 - (1 - 64 / 81) * 0.5, abs=0.02)
    alone = FusionHoleDetector(cfg, fusion, _Blobs([]))(img, trunk)
    assert len(alone) == 1


def test_fusion_agree_keeps_only_holes_both_detectors_found(squares_model):
    from runtime.stages.holes.fusion import FusionConfig, FusionHoleDetector

    h, w = 120, 160
    img = _frame(h, w, [(20, 20)])  # a 10 px square: YOLOv7 score 1.0, but MSER does not see it
    img[70:78, 100:108] = 30  # a weak YOLOv7 candidate that MSER also found
    img[70:78, 30:38] = 30  # a weak one that MSER did not find
    cfg = YoloConfig(model=squares_model, conf_threshold=0.9, overlap_px=16, model_hole_px=HOLE, expected_hole_px=HOLE)
    fusion = FusionConfig(rule="agree", yolov7_low=0.75, yolov7_model=None)
    trunk = _trunk(np.ones((h, w), bool))
    # MSER: the weak square (2 px off centre) and a blob YOLOv7 does not see at all
    fused = FusionHoleDetector(cfg, fusion, _Blobs([(106.0, 75.0, 4.0), (140.0, 100.0, 4.0)]))(img, trunk)
    assert fused.source == "fusion" and len(fused) == 1
    assert tuple(fused.xy_px[0].round()) == pytest.approx((104, 74), abs=1)  # YOLOv7's position
    assert fused.score[0] == pytest.approx(1 - (1 - 64 / 81) * 0.5, abs=0.02)
    assert len(FusionHoleDetector(cfg, fusion, _Blobs([]))(img, trunk)) == 0
    again, steps = FusionHoleDetector(cfg, fusion, _Blobs([(106.0, 75.0, 4.0), (140.0, 100.0, 4.0)])).run(img, trunk)
    assert np.array_equal(again.xy_px, fused.xy_px) and np.array_equal(again.score, fused.score)
    # the bench's breakdown: YOLOv7's own steps, then the MSER and the pairing, inside the total
    assert steps.mser_ms is not None and steps.pair_ms is not None  # the fusion's own steps
    assert steps.n_tiles >= 1 and min(steps.infer_ms, steps.mser_ms, steps.pair_ms) >= 0
    assert steps.total_ms >= steps.preprocess_ms + steps.infer_ms + steps.mser_ms + steps.pair_ms
