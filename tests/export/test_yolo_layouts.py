"""Our YOLOv7-tiny, exported in every supported ONNX layout, decodes to the same holes in the runtime
as an independent reference decode of the torch model's raw maps (sigmoid, grid, anchors, letterbox undo)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

from export.yolo.decode import decode_maps  # noqa: E402
from export.yolo.model import OFFICIAL_ANCHORS, build  # noqa: E402
from export.yolo.onnx_export import export_onnx  # noqa: E402
from runtime.records import TrunkMask  # noqa: E402
from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector  # noqa: E402

pytestmark = [pytest.mark.torch, pytest.mark.slow]  # every test uses the module's ONNX exports (`files`)

INPUT = 64
HOLE_PX = 9.0
ANCHORS = ((4, 5, 6, 6, 8, 7), (9, 9, 11, 12, 13, 13), (15, 16, 18, 18, 22, 21))


def _model(anchors):
    torch.manual_seed(3)
    m = build("yolov7-tiny", nc=1, anchors=anchors, image_px=INPUT)
    # random weights with default batch-norm statistics give a nearly constant output: calibrate
    # the statistics on a few random images so that the output depends on the input
    for bn in (mod for mod in m.modules() if isinstance(mod, torch.nn.BatchNorm2d)):
        bn.reset_running_stats()
        bn.momentum = None
    with torch.no_grad():
        m.train()
        for k in range(3):
            m(torch.rand(4, 3, INPUT, INPUT, generator=torch.Generator().manual_seed(k)))
    m.eval()
    with torch.no_grad():  # spread the objectness so that some cells pass a threshold, keep boxes small
        for conv in m.head.m:  # (random giant boxes make NMS order-sensitive to the last float bit)
            conv.bias.view(3, -1)[:, 4] += 4.0
            conv.bias.view(3, -1)[:, 2:4] -= 1.0
    return m


def _image(h, w, seed=0):
    rng = np.random.default_rng(seed)
    img = rng.integers(60, 200, (h, w, 3), dtype=np.uint8)
    for _ in range(6):
        y, x = rng.integers(4, h - 4), rng.integers(4, w - 4)
        img[y - 3:y + 3, x - 3:x + 3] = 20
    return img


def _trunk(h, w):
    return TrunkMask(np.ones((h, w), bool), (0, 0, w, h), float(w), float(h), 1.0)


def _sigmoid(x):
    return 1 / (1 + np.exp(-x))


def _reference(model, img, ratio, conf, iou=0.45, score_kind="obj", hw=(INPUT, INPUT)):
    """Independent decode of one image that fits a single tile of input ``hw``: letterbox, raw maps,
    decode, NMS, undo."""
    h, w = img.shape[:2]
    H, W = hw
    r = min(H / h, W / w, ratio)
    nw, nh = int(round(w * r)), int(round(h * r))
    import cv2

    resized = cv2.resize(img, (nw, nh), interpolation=cv2.INTER_LINEAR)
    canvas = np.full((H, W, 3), 114, np.uint8)
    top, left = int(round((H - nh) / 2 - 0.1)), int(round((W - nw) / 2 - 0.1))
    canvas[top:top + nh, left:left + nw] = resized
    x = torch.from_numpy(canvas.transpose(2, 0, 1)[None].astype(np.float32) / 255.0)
    assert not model.training
    with torch.no_grad():
        maps = [t.numpy() for t in model(x)]
    anchors = model.head.anchors.numpy()
    rows = []
    for i, m in enumerate(maps):
        stride = H // m.shape[2]
        for a in range(m.shape[1]):
            for gy in range(m.shape[2]):
                for gx in range(m.shape[3]):
                    v = _sigmoid(m[0, a, gy, gx])
                    cx = (v[0] * 2 - 0.5 + gx) * stride
                    cy = (v[1] * 2 - 0.5 + gy) * stride
                    bw = (v[2] * 2) ** 2 * anchors[i, a, 0]
                    bh = (v[3] * 2) ** 2 * anchors[i, a, 1]
                    score = v[4] if score_kind == "obj" else v[4] * v[5]
                    rows.append((cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2, score))
    rows = np.array(rows)
    rows = rows[rows[:, 4] >= conf]
    rows = rows[np.argsort(-rows[:, 4], kind="stable")]
    kept = []
    for row in rows:
        if all(_iou(row, k) <= iou for k in kept):
            kept.append(row)
    kept = np.array(kept).reshape(-1, 5)
    dw, dh = (W - w * r) / 2, (H - h * r) / 2
    x0 = np.clip((kept[:, 0] - dw) / r, 0, w)
    x1 = np.clip((kept[:, 2] - dw) / r, 0, w)
    y0 = np.clip((kept[:, 1] - dh) / r, 0, h)
    y1 = np.clip((kept[:, 3] - dh) / r, 0, h)
    return np.column_stack(((x0 + x1) / 2, (y0 + y1) / 2, ((x1 - x0) + (y1 - y0)) / 4)), kept[:, 4]


def _iou(a, b):
    iw = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    ih = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = iw * ih
    return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter)


def _sorted(circles, score):
    order = np.lexsort((circles[:, 1], circles[:, 0]))
    return circles[order], score[order]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("yolo-layouts")
    ours, official = _model(ANCHORS), _model(OFFICIAL_ANCHORS["yolov7-tiny"])
    out = {"model": ours, "official_model": official}
    for layout in ("raw", "grid", "end2end"):
        out[layout] = export_onnx(ours, d / f"{layout}.onnx", layout, (INPUT, INPUT), batch=1, hole_px=HOLE_PX,
                                  conf=0.001, max_det=100)
        out[f"official_{layout}"] = export_onnx(official, d / f"official-{layout}.onnx", layout, (INPUT, INPUT),
                                                batch=1, conf=0.001, max_det=100, metadata=False)
    out["grid_dynamic"] = export_onnx(ours, d / "grid-dyn.onnx", "grid", (INPUT, INPUT), batch=None, hole_px=HOLE_PX)
    out["grid_size"] = export_onnx(ours, d / "grid-size.onnx", "grid", (INPUT, INPUT), hole_px=HOLE_PX,
                                   dynamic_size=True)
    out["raw_size"] = export_onnx(ours, d / "raw-size.onnx", "raw", (INPUT, INPUT), hole_px=HOLE_PX,
                                  dynamic_size=True)
    out["end2end_dynamic"] = export_onnx(ours, d / "e2e-dyn.onnx", "end2end", (INPUT, INPUT), batch=None,
                                         hole_px=HOLE_PX, conf=0.001)

    class GridPlusRaw(torch.nn.Module):  # the official --grid file also carries the raw maps as outputs
        def __init__(self, m):
            super().__init__()
            self.m = m

        def forward(self, x):
            raw = self.m(x)
            return (decode_maps(raw, self.m.head.anchors), *raw)

    path = d / "official-grid-4outputs.onnx"
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(GridPlusRaw(official).eval(), (torch.zeros(1, 3, INPUT, INPUT),), str(path), opset_version=12,
                          input_names=["images"], output_names=["output", "aux_p3", "aux_p4", "aux_p5"], dynamo=False)
    out["official_grid4"] = path
    return out


def _detector(path, conf, **kw):
    if path.name == "official-raw.onnx":  # no metadata: a raw file's anchors come from holes.yolov7.anchors
        kw.setdefault("anchors", OFFICIAL_ANCHORS["yolov7-tiny"])
    return YoloHoleDetector(YoloConfig(model=path, conf_threshold=conf, overlap_px=16, model_hole_px=HOLE_PX, **kw))


@pytest.mark.parametrize("layout, kind", [("raw", "yolov7_raw"), ("grid", "yolov7_grid"), ("end2end", "yolov7_end2end"),
                                          ("official_raw", "yolov7_raw"), ("official_grid", "yolov7_grid"),
                                          ("official_end2end", "yolov7_end2end"), ("official_grid4", "yolov7_grid"),
                                          ("grid_dynamic", "yolov7_grid"), ("end2end_dynamic", "yolov7_end2end")])
def test_layout_is_recognised(files, layout, kind):
    det = _detector(files[layout], 0.5)
    assert det.layout.kind == kind
    assert det.layout.input_hw == (INPUT, INPUT)
    assert det.layout.hole_px == HOLE_PX
    assert det.layout.batch == (None if "dynamic" in layout else 1)


@pytest.mark.parametrize("layout", ["raw", "grid", "end2end", "official_raw", "official_grid", "official_end2end",
                                    "official_grid4"])
def test_runtime_decode_matches_independent_reference(files, layout):
    model = files["official_model"] if layout.startswith("official") else files["model"]
    img = _image(40, 56)
    ratio = 0.8  # letterbox resizes and pads asymmetrically
    radius = HOLE_PX / ratio / 2
    kind = "obj_cls" if layout.endswith("end2end") else "obj"  # end2end files bake score = obj x cls
    probe, probe_score = _reference(model, img, ratio, conf=0.0, score_kind=kind)
    conf = float(np.sort(probe_score)[-8]) - 1e-6  # about eight holes survive
    want, want_score = _reference(model, img, ratio, conf, score_kind=kind)
    assert 3 <= len(want) <= 20
    holes = _detector(files[layout], conf)(img, _trunk(40, 56), hole_radius_px=radius)
    got, got_score = _sorted(holes.circles, holes.score)
    want, want_score = _sorted(want.astype(np.float32), want_score)
    assert holes.source == "yolov7"
    assert len(got) == len(want)
    np.testing.assert_allclose(got, want, atol=0.02)
    np.testing.assert_allclose(got_score, want_score, atol=1e-4)


@pytest.mark.parametrize("other", ["raw", "grid_dynamic", "end2end_dynamic"])
def test_tiled_frame_gives_the_same_holes_in_every_layout_and_batching(files, other):
    img = _image(150, 230, seed=1)
    trunk = _trunk(150, 230)
    base = _detector(files["grid"], 0.55)
    ref = base(img, trunk, hole_radius_px=HOLE_PX / 2)
    assert len(base.plan((230, 150), trunk.bbox_xyxy, HOLE_PX / 2)[1]) >= 6  # several tiles
    assert len(ref) >= 3
    holes = _detector(files[other], 0.55, batch=4)(img, trunk, hole_radius_px=HOLE_PX / 2)
    if other.startswith("end2end"):  # score = obj x cls there; compare positions of the confident ones
        grid_cfg = YoloConfig(model=files["grid"], conf_threshold=0.0, overlap_px=16)
        ref = base.__class__(grid_cfg)(img, trunk, HOLE_PX / 2)
        top = holes.circles[holes.score >= 0.6]
        for c in top:
            assert np.min(np.abs(ref.circles - c).max(1)) < 0.02
        return
    a, sa = _sorted(ref.circles, ref.score)
    b, sb = _sorted(holes.circles, holes.score)
    np.testing.assert_allclose(b, a, atol=0.02)
    np.testing.assert_allclose(sb, sa, atol=1e-4)


def test_detections_outside_the_trunk_mask_are_dropped(files):
    img = _image(40, 56)
    full = _detector(files["grid"], 0.3)(img, _trunk(40, 56), HOLE_PX / 2)
    mask = np.zeros((40, 56), bool)
    mask[:, :28] = True
    half = _detector(files["grid"], 0.3)(img, TrunkMask(mask, (0, 0, 56, 40), 28.0, 40.0, 0.5), HOLE_PX / 2)
    assert len(full) > len(half) > 0
    assert (half.xy_px[:, 0] < 28).all()
    assert set(map(tuple, half.circles.round(3))) == {tuple(c) for c in full.circles.round(3) if c[0] < 28}


def test_metadata_carries_the_contract(files):
    det = _detector(files["raw"], 0.5)
    c = det.model.contract
    assert (c.task, c.output_kind, c.input_hw, c.stride, c.class_names) == (
        "holes", "yolov7_raw", (64, 64), 32, ("hole",))
    assert c.scale == pytest.approx(1 / 255)
    np.testing.assert_allclose(det.layout.anchors.reshape(3, 6), np.array(ANCHORS, np.float32))
    assert _detector(files["official_raw"], 0.5).model.contract is None


@pytest.mark.parametrize("layout", ["grid_size", "raw_size"])
def test_dynamic_size_file_decodes_a_fitted_tile_as_the_reference(files, layout):
    """A file exported with a dynamic height and width runs a tile fitted to the image (here 40 x 56 px
    at ratio 0.8: a 32 x 64 input, not the traced 64 x 64) and decodes it as the reference does."""
    img = _image(40, 56)
    ratio = 0.8
    det = _detector(files[layout], 0.5, fit_tiles=True)
    assert det.layout.dynamic_hw and det.fits_tiles and det.layout.input_hw == (INPUT, INPUT)
    scale, tiles = det.plan((56, 40), (0, 0, 56, 40), HOLE_PX / ratio / 2)
    assert scale == pytest.approx(ratio) and len(tiles) == 1
    assert det.input_hw(tiles[0], scale) == (32, 64)
    probe, probe_score = _reference(files["model"], img, ratio, conf=0.0, hw=(32, 64))
    conf = float(np.sort(probe_score)[-8]) - 1e-6
    want, want_score = _reference(files["model"], img, ratio, conf, hw=(32, 64))
    holes = _detector(files[layout], conf, fit_tiles=True)(img, _trunk(40, 56), hole_radius_px=HOLE_PX / ratio / 2)
    got, got_score = _sorted(holes.circles, holes.score)
    want, want_score = _sorted(want.astype(np.float32), want_score)
    assert len(got) == len(want) >= 3
    np.testing.assert_allclose(got, want, atol=0.02)
    np.testing.assert_allclose(got_score, want_score, atol=1e-4)


def test_fixed_size_files_ignore_fit_tiles_and_dynamic_files_run_squares_without_it(files):
    img, trunk = _image(150, 230, seed=1), _trunk(150, 230)
    fixed = _detector(files["grid"], 0.55, fit_tiles=True)
    assert not fixed.layout.dynamic_hw and not fixed.fits_tiles
    square = _detector(files["grid_size"], 0.55, fit_tiles=False)
    assert not square.fits_tiles
    assert [t.xyxy for t in square.plan((230, 150), trunk.bbox_xyxy, HOLE_PX / 2)[1]] == [
        t.xyxy for t in fixed.plan((230, 150), trunk.bbox_xyxy, HOLE_PX / 2)[1]]
    want, got = fixed(img, trunk, HOLE_PX / 2), square(img, trunk, HOLE_PX / 2)
    a, sa = _sorted(want.circles, want.score)
    b, sb = _sorted(got.circles, got.score)
    np.testing.assert_allclose(b, a, atol=0.02)
    np.testing.assert_allclose(sb, sa, atol=1e-4)


@pytest.mark.parametrize("wh, box, radius", [((230, 150), (0, 0, 230, 150), HOLE_PX / 2),
                                             ((230, 150), (37.5, 12.0, 121.0, 149.0), HOLE_PX / 2),
                                             ((500, 300), (100.0, 0.0, 260.0, 300.0), HOLE_PX / 0.6 / 2),
                                             ((90, 70), (0, 0, 90, 70), HOLE_PX / 1.7 / 2)])
def test_fitted_tiles_cover_the_box_with_fewer_model_pixels(files, wh, box, radius):
    fitted = _detector(files["grid_size"], 0.5, fit_tiles=True)
    square = _detector(files["grid_size"], 0.5, fit_tiles=False)
    scale, tiles = fitted.plan(wh, box, radius)
    _, squares = square.plan(wh, box, radius)
    inputs = [fitted.input_hw(t, scale) for t in tiles]
    for (h, w), t in zip(inputs, tiles):
        assert h % 32 == 0 and w % 32 == 0 and max(h, w) <= INPUT
        assert t.height_px * scale <= h + 1e-6 and t.width_px * scale <= w + 1e-6  # the tile fits its input
    assert len(tiles) <= len(squares)
    assert sum(h * w for h, w in inputs) <= len(squares) * INPUT * INPUT
    x0, y0, x1, y1 = (int(np.floor(box[0])), int(np.floor(box[1])), int(np.ceil(box[2])), int(np.ceil(box[3])))
    ys, xs = np.mgrid[y0:y1, x0:x1]
    centres = np.column_stack([xs.ravel() + 0.5, ys.ravel() + 0.5])
    owners = sum(t.owns(centres).astype(int) for t in tiles)  # each pixel of the box: exactly one tile
    assert (owners == 1).all()
    for t in tiles:  # and a tile holds what it owns
        mine = centres[t.owns(centres)]
        assert (mine >= t.xyxy[:2]).all() and (mine < t.xyxy[2:]).all()
