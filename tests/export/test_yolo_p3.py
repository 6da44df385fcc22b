"""yolov7-tiny-p3: yolov7-tiny with its detection head on P3/8 only. Its layers are the tiny model's
own, so carried-over weights compute the tiny model's P3 map exactly; it exports in the official
layouts (one raw output, or 3 x (H/8) x (W/8) grid rows), the runtime reads both, and a rebuild of
its ONNX file computes the file."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

from export.yolo.model import build, levels, transfer  # noqa: E402
from export.yolo.onnx_export import export_onnx  # noqa: E402
from export.yolo.shading import ShadingGain  # noqa: E402
from runtime.errors import ModelError  # noqa: E402
from runtime.records import TrunkMask  # noqa: E402
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector  # noqa: E402

pytestmark = [pytest.mark.torch, pytest.mark.slow]

INPUT = 64
ANCHORS = ((4, 5, 6, 6, 8, 7), (9, 9, 11, 12, 13, 13), (15, 16, 18, 18, 22, 21))


def _tiny(gain: ShadingGain | None = None):
    torch.manual_seed(5)
    m = build("yolov7-tiny", nc=1, anchors=ANCHORS, image_px=INPUT, input_gain=gain)
    for bn in (mod for mod in m.modules() if isinstance(mod, torch.nn.BatchNorm2d)):
        bn.reset_running_stats()
        bn.momentum = None
    with torch.no_grad():  # batch-norm statistics from random images, so the output depends on the input
        m.train()
        for k in range(3):
            m(torch.rand(4, 3, INPUT, INPUT, generator=torch.Generator().manual_seed(k)))
        for conv in m.head.m:  # some cells above the runtime's threshold
            conv.bias.view(3, -1)[:, 4] += 1.0
    return m.eval()


def _image(seed=0):
    rng = np.random.default_rng(seed)
    img = rng.integers(60, 200, (INPUT, INPUT, 3), dtype=np.uint8)
    for _ in range(5):
        y, x = rng.integers(4, INPUT - 4, 2)
        img[y - 3:y + 3, x - 3:x + 3] = 20
    return img


def test_levels_of_each_architecture():
    assert (levels("yolov7-tiny"), levels("yolov7"), levels("yolov7-tiny-p3")) == (3, 3, 1)
    with pytest.raises(ValueError, match="unknown architecture"):
        levels("yolov7-nano")


def test_p3_model_has_one_level_and_refuses_three_rows_of_anchors():
    m = build("yolov7-tiny-p3", nc=1, anchors=ANCHORS[:1], image_px=INPUT).eval()
    with torch.no_grad():
        maps = m(torch.rand(2, 3, INPUT, INPUT))
    assert [tuple(t.shape) for t in maps] == [(2, 3, INPUT // 8, INPUT // 8, 6)]
    assert m.head.stride.tolist() == [8.0]
    with pytest.raises(ValueError, match="needs 1 rows of anchors"):
        build("yolov7-tiny-p3", anchors=ANCHORS)
    # fewer parameters: the strided P4/P5 path and its two detection convs are gone
    n_p3 = sum(p.numel() for p in m.parameters())
    n_tiny = sum(p.numel() for p in build("yolov7-tiny", anchors=ANCHORS).parameters())
    assert n_p3 < 0.75 * n_tiny


@pytest.mark.parametrize("gain", [None, ShadingGain()])
def test_carried_over_weights_compute_the_tiny_models_p3_map_exactly(gain):
    tiny = _tiny(gain)
    p3 = transfer(tiny, "yolov7-tiny-p3").eval()
    assert p3.input_gain == tiny.input_gain and p3.names == tiny.names
    assert p3.head.anchors.tolist() == tiny.head.anchors[:1].tolist()
    x = torch.rand(2, 3, INPUT, INPUT, generator=torch.Generator().manual_seed(9))
    with torch.no_grad():
        assert torch.equal(p3(x)[0], tiny(x)[0])


def test_transfer_refuses_weights_of_another_architecture():
    with pytest.raises(ValueError, match="cannot carry yolov7-tiny-p3 weights into yolov7-tiny-p3"):
        transfer(build("yolov7-tiny-p3", anchors=ANCHORS[:1]), "yolov7-tiny-p3")


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    d = tmp_path_factory.mktemp("p3")
    tiny = _tiny()
    p3 = transfer(tiny, "yolov7-tiny-p3").eval()
    out = {"tiny": tiny, "p3": p3}
    for layout in ("raw", "grid", "end2end"):
        out[layout] = export_onnx(p3, d / f"{layout}.onnx", layout, (INPUT, INPUT), batch=1, hole_px=9.0, conf=0.001)
    out["tiny_grid"] = export_onnx(tiny, d / "tiny.onnx", "grid", (INPUT, INPUT), batch=1, hole_px=9.0)
    return out


def test_exports_in_the_official_layouts_with_one_level(exports):
    import onnxruntime as ort

    raw = ort.InferenceSession(str(exports["raw"]), providers=["CPUExecutionProvider"])
    assert [o.name for o in raw.get_outputs()] == ["output"]
    assert raw.get_outputs()[0].shape == [1, 3, INPUT // 8, INPUT // 8, 6]
    grid = ort.InferenceSession(str(exports["grid"]), providers=["CPUExecutionProvider"])
    assert grid.get_outputs()[0].shape[1] == 3 * (INPUT // 8) ** 2
    meta = grid.get_modelmeta().custom_metadata_map
    assert meta["barkscan.architecture"] == "yolov7-tiny-p3"
    assert meta["barkscan.extra.strides"] == "[8]"
    assert len(__import__("json").loads(meta["barkscan.extra.anchors"])) == 1
    # the grid rows are the tiny file's P3 rows (its first 3 x 8 x 8), to float precision
    x = np.random.default_rng(1).random((1, 3, INPUT, INPUT), np.float32)
    tiny = ort.InferenceSession(str(exports["tiny_grid"]), providers=["CPUExecutionProvider"])
    np.testing.assert_allclose(grid.run(None, {"images": x})[0], tiny.run(None, {"images": x})[0][:, :3 * 64],
                               rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("layout", ["raw", "grid", "end2end"])
def test_runtime_reads_every_layout_to_the_same_holes(exports, layout):
    img = _image()
    trunk = TrunkMask(np.ones((INPUT, INPUT), bool), (0, 0, INPUT, INPUT), float(INPUT), float(INPUT), 1.0)
    cut = 0.5  # fewer holes than the end2end file's 100 detections at most
    ref = YoloHoleDetector(YoloConfig(model=str(exports["grid"]), threads=1, conf_threshold=cut))(img, trunk)
    got = YoloHoleDetector(YoloConfig(model=str(exports[layout]), threads=1, conf_threshold=cut))(img, trunk)
    assert 0 < len(ref) < 100
    assert len(got) == len(ref)
    np.testing.assert_allclose(np.sort(got.circles, 0), np.sort(ref.circles, 0), atol=0.05)


def test_raw_p3_file_with_three_rows_of_configured_anchors_is_refused(exports, tmp_path):
    stripped = tmp_path / "raw-no-meta.onnx"
    m = onnx.load(str(exports["raw"]))
    del m.metadata_props[:]
    onnx.save(m, str(stripped))
    with pytest.raises(ModelError, match=r"are not 1 row\(s\) of positive"):
        YoloHoleDetector(YoloConfig(model=str(stripped), threads=1, anchors=ANCHORS))
    det = YoloHoleDetector(YoloConfig(model=str(stripped), threads=1, anchors=ANCHORS[:1], model_hole_px=9.0))
    assert det.layout.anchors.shape == (1, 3, 2)


def test_rebuilt_p3_file_computes_the_file(exports):
    import onnxruntime as ort

    from export.rebuild import rebuild

    r = rebuild(exports["grid"])
    assert r.model.arch == "yolov7-tiny-p3" and r.model.head.nl == 1
    sess = ort.InferenceSession(str(exports["grid"]), providers=["CPUExecutionProvider"])
    x = np.random.default_rng(2).random((1, 3, INPUT, INPUT), np.float32)
    with torch.no_grad():
        ours = r.family.forward(r.model, r.shipped, x)[0]
    np.testing.assert_allclose(ours, sess.run(None, {"images": x})[0], rtol=1e-4, atol=1e-3)


def test_fine_tuning_a_p3_model_from_tiny_weights_starts_from_their_p3_map(tmp_path):
    from export.yolo.dataset import Augment
    from export.yolo.train import TrainSettings, load_checkpoint, model_from_checkpoint, train
    from runtime.errors import InputError
    from tests.export.test_yolo_train import write_dataset

    data = write_dataset(tmp_path / "ds")

    def settings(out, arch, epochs=1):
        return TrainSettings(data=str(data), out=str(tmp_path / out), arch=arch, image_px=64, batch=2, epochs=epochs,
                             iters_per_epoch=2, warmup_iters=2, log_every=1, augment=Augment(mosaic=0.5))

    train(settings("tiny", "yolov7-tiny"))
    tiny_ckpt = tmp_path / "tiny" / "last.pt"
    result = train(settings("p3", "yolov7-tiny-p3"), init=str(tiny_ckpt))
    assert len(result["history"]) == 1
    ckpt = load_checkpoint(tmp_path / "p3" / "last.pt")
    kw = ckpt["model_kwargs"]
    assert kw["arch"] == "yolov7-tiny-p3" and len(kw["anchors"]) == 1
    assert list(kw["anchors"][0]) == list(load_checkpoint(tiny_ckpt)["model_kwargs"]["anchors"][0])
    model = model_from_checkpoint(ckpt)
    assert model.head.nl == 1
    # a p3 checkpoint does not go back into the three-level model
    with pytest.raises(InputError, match="--init weights are yolov7-tiny-p3, not --arch yolov7-tiny"):
        train(settings("back", "yolov7-tiny"), init=str(tmp_path / "p3" / "last.pt"))
