"""`barkscan inspect` on each shipped model and on a metadata-free copy of the shipped hole model (as
the official export.py writes them: no barkscan.* keys); the once-per-file WARNING for an unknown
trained hole size; raw-layout files without anchors refused, and decoded with holes.yolov7.anchors."""

from __future__ import annotations

import json
import logging
import shutil
from pathlib import Path

import numpy as np
import pytest

from barkscan.cli import main
from runtime.config import load_config
from runtime.errors import ConfigError, ModelError
from runtime.records import TrunkMask
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector

onnx = pytest.importorskip("onnx")
from onnx import TensorProto, helper, numpy_helper  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
HOLES = ROOT / "models" / "holes-yolov7-tiny.onnx"
HOLES_INT8 = ROOT / "models" / "holes-yolov7-tiny-int8.onnx"
TRUNK = ROOT / "models" / "trunk-lraspp-mnv3.onnx"
TINY_ANCHORS = [[10, 13, 16, 30, 33, 23], [30, 61, 62, 45, 59, 119], [116, 90, 156, 198, 373, 326]]


def _inspect(capsys, *argv) -> tuple[int, dict]:
    rc = main(["inspect", *map(str, argv), "--json"])
    return rc, json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module")
def bare_grid(tmp_path_factory) -> Path:
    """The shipped hole model with its barkscan metadata stripped: what the official export.py
    --grid writes from the same weights."""
    out = tmp_path_factory.mktemp("bare") / "official-grid.onnx"
    m = onnx.load(str(HOLES))
    del m.metadata_props[:]
    onnx.save(m, str(out))
    return out


def _raw_file(path: Path, nc: int = 1, hw: int = 64, logits: np.ndarray | None = None) -> Path:
    """A raw-layout (official export.py, no --grid) file without metadata: three constant
    [1, 3, ny, nx, 5 + nc] logit maps, P3 first, whatever the input."""
    nodes, outputs = [], []
    rng = np.random.default_rng(0)
    for i, s in enumerate((8, 16, 32)):
        n = hw // s
        value = (rng.normal(size=(1, 3, n, n, 5 + nc)) - 4).astype(np.float32) if logits is None or i else logits
        name = ["output", "onnx::Sigmoid_p4", "onnx::Sigmoid_p5"][i]
        nodes.append(helper.make_node("Constant", [], [name], value=numpy_helper.from_array(value)))
        outputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, list(value.shape)))
    graph = helper.make_graph(nodes, "raw", [helper.make_tensor_value_info("images", TensorProto.FLOAT,
                                                                         [1, 3, hw, hw])], outputs)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)])
    model.ir_version = 7
    onnx.save(model, str(path))
    return path


def _dynamic_size_grid(path: Path) -> Path:
    """A grid-layout file of dynamic input height and width (as ``--dynamic-size`` exports): one row
    [B, N, 6] per input pixel; inspect runs no inference, so the values do not matter."""
    shape = numpy_helper.from_array(np.array([1, -1, 1], np.int64), "shape")
    nodes = [helper.make_node("ReduceMean", ["images"], ["gray"], axes=[1], keepdims=1),
             helper.make_node("Reshape", ["gray", "shape"], ["col"]),
             helper.make_node("Concat", ["col"] * 6, ["output"], axis=2)]
    graph = helper.make_graph(nodes, "dyn", [helper.make_tensor_value_info("images", TensorProto.FLOAT,
                                                                           [1, 3, "height", "width"])],
                              [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, "rows", 6])], [shape])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)])
    model.ir_version = 7
    onnx.save(model, str(path))
    return path


# ---------------------------------------------------------------------------------- shipped files

@pytest.mark.parametrize("path", [HOLES, HOLES_INT8], ids=["fp32", "int8"])
def test_inspect_shipped_hole_models(capsys, path):
    rc, info = _inspect(capsys, path)
    assert rc == 0 and info["contract"] and info["task"] == "holes"
    rt = info["runtime"]
    assert (rt["layout"], rt["official_flags"], rt["input_hw"], rt["batch"]) == ("yolov7_grid", "--grid", [320, 320],
                                                                               "dynamic")
    assert rt["anchors_from"] == "metadata"
    np.testing.assert_allclose(rt["anchors_px"], json.loads(info["metadata"]["barkscan.extra.anchors"]), atol=1e-3)
    assert (rt["hole_px"], rt["hole_px_from"]) == (6.9, "metadata") and "warning" not in rt
    plan = rt["plan"]
    # 2.5 mm holes at 2 m with the Blackfly S + 25 mm (fx 7246.4 px): 9.06 px, brought to the trained 6.9 px
    assert plan["frame_wh"] == [2048, 2448] and plan["expected_hole_px"] == pytest.approx(9.06, abs=0.01)
    assert plan["scale"] == pytest.approx(6.9 / 9.058, abs=1e-3)
    ycfg = load_config().holes.yolov7
    if plan["fitted_tiles"]:  # a dynamic-size file with holes.yolov7.fit_tiles: one fitted tile per run
        assert ycfg.fit_tiles and plan["source_tile_px"] <= round(320 / plan["scale"])
        assert plan["tiles"] == 28 and plan["tiles_per_run"] == 1 and plan["runs"] == 28
    else:
        step = ycfg.batch  # tiles per run of a dynamic-batch file
        assert plan["source_tile_px"] == round(320 / plan["scale"])
        assert plan["tiles"] == 28 and plan["tiles_per_run"] == step and plan["runs"] == -(-28 // step)
    assert plan["model_mpx"] <= 28 * 320 * 320 / 1e6 + 1e-9  # fitted tiles never cost more than squares
    assert rt["cut"] == {"conf_threshold": 0.4, "iou_threshold": 0.45, "score": "obj"}


def test_inspect_plans_fitted_tiles_for_a_dynamic_size_file(capsys, tmp_path):
    """A file exported with --dynamic-size and holes.yolov7.fit_tiles: the plan names its fitted tiles
    and their model pixels, fewer than the same tiles as 320 px squares."""
    dyn = _dynamic_size_grid(tmp_path / "dyn.onnx")
    cfg = tmp_path / "fit.yml"
    cfg.write_text("holes:\n  yolov7:\n    fit_tiles: true\n    model_hole_px: 6.9\n")
    rc, info = _inspect(capsys, dyn, "--config", str(cfg), "--trunk-m", "0.3")
    plan = info["runtime"]["plan"]
    assert rc == 0 and plan["fitted_tiles"] and plan["runs"] == plan["tiles"]
    assert plan["model_mpx"] < plan["tiles"] * 320 * 320 / 1e6
    assert plan["source_tile_px"] < round(320 / plan["scale"])


def test_inspect_shipped_trunk_model(capsys):
    rc, info = _inspect(capsys, TRUNK)
    assert rc == 0 and info["task"] == "segmentation"
    rt = info["runtime"]
    assert rt["layout"] == "binary_logits" and rt["input_hw"] == [160, 128]
    assert rt["preprocessing"]["mean"] == [0.485, 0.456, 0.406] and rt["cut"] == {"threshold": 0.5}


def test_inspect_text_names_layout_plan_and_warning(capsys, bare_grid):
    assert main(["inspect", str(bare_grid)]) == 0
    text = capsys.readouterr().out
    assert "barkscan contract: none" in text and "layout: yolov7_grid (--grid)" in text
    assert "trained hole size: 0.00 px (unknown)" in text
    ycfg = load_config().holes.yolov7
    if ycfg.fit_tiles:  # the shipped file has a dynamic input size: tiles fitted to the trunk's 1449 px
        assert "scale 1.0, source tile 274 px, 54 tiles in 54 runs of 1 (fitted to the trunk), 4.977 model Mpx" in text
    else:
        assert (f"scale 1.0, source tile 320 px, 54 tiles in {-(-54 // ycfg.batch)} runs of {ycfg.batch}, 5.53 "
                "model Mpx") in text
    assert "WARNING: trained hole size unknown" in text and "holes.yolov7.model_hole_px" in text


# ----------------------------------------------------------------------- files without metadata

def test_inspect_metadata_free_grid_export(capsys, bare_grid, tmp_path):
    rc, info = _inspect(capsys, bare_grid)
    assert rc == 0 and not info["contract"] and info["metadata"] == {}
    rt = info["runtime"]
    assert rt["layout"] == "yolov7_grid" and rt["input_hw"] == [320, 320]
    assert rt["anchors_px"] is None and "not needed" in rt["anchors_from"]
    assert (rt["hole_px"], rt["hole_px_from"]) == (0.0, "unknown") and "model_hole_px" in rt["warning"]
    assert rt["plan"]["scale"] == 1.0 and rt["plan"]["tiles"] == 54  # native resolution: about 2x the tiles
    cfg = tmp_path / "hole-size.yml"
    cfg.write_text("holes:\n  yolov7:\n    model_hole_px: 6.9\n")
    rc, info = _inspect(capsys, bare_grid, "--config", cfg)
    rt = info["runtime"]
    assert rc == 0 and (rt["hole_px"], rt["hole_px_from"]) == (6.9, "holes.yolov7.model_hole_px")
    assert rt["plan"]["tiles"] == 28 and "warning" not in rt  # the shipped file's plan


def test_unknown_hole_size_warns_once_per_file_naming_the_key(caplog, bare_grid, tmp_path):
    copy = tmp_path / "copy.onnx"
    shutil.copy(bare_grid, copy)
    with caplog.at_level(logging.INFO):
        YoloHoleDetector(YoloConfig(model=copy))
        YoloHoleDetector(YoloConfig(model=copy))
        YoloHoleDetector(YoloConfig(model=copy, model_hole_px=6.9))
    warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1
    assert str(copy) in warnings[0].getMessage() and "holes.yolov7.model_hole_px" in warnings[0].getMessage()
    caplog.clear()
    with caplog.at_level(logging.WARNING):
        YoloHoleDetector(YoloConfig(model=HOLES))  # the trained size is in the file's metadata
    assert not [r for r in caplog.records if r.levelno == logging.WARNING]


def test_raw_file_without_anchors_is_refused(tmp_path, capsys):
    raw = _raw_file(tmp_path / "official-raw.onnx")
    with pytest.raises(ModelError, match=r"raw-layout YOLOv7 file .* carries no anchors .* set holes\.yolov7\.anchors"):
        YoloHoleDetector(YoloConfig(model=raw))
    assert main(["inspect", str(raw)]) == 1
    assert "the runtime REFUSES this file" in capsys.readouterr().out


def test_raw_file_decodes_with_the_configured_anchors(tmp_path):
    hw = 64
    logits = np.full((1, 3, hw // 8, hw // 8, 6), -9.0, np.float32)
    logits[0, 1, 3, 5] = [0.0, 0.0, 0.0, 0.0, 4.0, 4.0]  # one box: cell (5, 3), anchor 1 of P3
    raw = _raw_file(tmp_path / "one-box.onnx", hw=hw, logits=logits)
    anchors = ((4.0, 5.0, 6.0, 8.0, 10.0, 12.0), (20.0, 20.0, 30.0, 30.0, 40.0, 40.0),
               (60.0, 60.0, 80.0, 80.0, 100.0, 100.0))
    det = YoloHoleDetector(YoloConfig(model=raw, anchors=anchors, model_hole_px=8.0, conf_threshold=0.5))
    assert det.layout.kind == "yolov7_raw" and det.layout.anchors_from == "holes.yolov7.anchors"
    np.testing.assert_allclose(det.layout.anchors.reshape(3, 6), anchors)
    rgb = np.full((hw, hw, 3), 128, np.uint8)
    holes = det(rgb, TrunkMask(np.ones((hw, hw), bool), (0, 0, hw, hw), float(hw), float(hw), 1.0), 4.0)
    # sigmoid(0) = 0.5: xy = (2 * 0.5 - 0.5 + cell) * 8, wh = (2 * 0.5) ** 2 * anchor = (6, 8) px
    assert len(holes) == 1
    np.testing.assert_allclose(holes.circles[0], [(5 + 0.5) * 8, (3 + 0.5) * 8, (6 + 8) / 4], atol=1e-3)


@pytest.mark.parametrize("bad, why", [([[10, 13, 16, 30, 33, 23]] * 4, "1-3 levels x 3"),
                                      ([[1, 2, 3, 4, 5, 6]] * 2 + [[1, 2, 3, 4, 5]], "1-3 levels x 3"),
                                      ([[1, 2, 3, 4, 5, 6]] * 2 + [[1, 2, 3, 4, 5, 0]], "not above 0"),
                                      ("10,13", "expected a list")])
def test_configured_anchors_are_validated(tmp_path, bad, why):
    with pytest.raises(ConfigError, match=why) as err:
        load_config(overrides={"holes": {"yolov7": {"anchors": bad}}})
    assert "holes.yolov7" in str(err.value)
    assert load_config(overrides={"holes": {"yolov7": {"anchors": TINY_ANCHORS}}}).holes.yolov7.anchors[2][4] == 373


@pytest.mark.parametrize("anchors", ["[[1, 2], [3]]", "[[1, 2, 3, 4, 5, 6]]", '"x"',
                                     "[[1,2,3,4,5,6],[1,2,3,4,5,6],[0,2,3,4,5,6]]"])
def test_malformed_metadata_anchors_are_refused(tmp_path, anchors):
    path = _raw_file(tmp_path / "raw-meta.onnx")
    m = onnx.load(str(path))
    for k, v in {"contract_version": "1", "task": "holes", "output_kind": "yolov7_raw",
                 "extra.anchors": anchors}.items():
        m.metadata_props.add(key=f"barkscan.{k}", value=v)
    onnx.save(m, str(path))
    with pytest.raises(ModelError, match=r"anchors .*\(metadata\) are not 3 row\(s\) of positive"):
        YoloHoleDetector(YoloConfig(model=path, anchors=tuple(tuple(r) for r in TINY_ANCHORS)))
