"""The hole model's local shading gain (export/yolo/shading.py): what it does to images, and that it
travels with the model through checkpoints, ONNX export, ONNX Runtime and rebuild.

A hole is a pit darker than the bark around it; the gain makes the same pit on bright bark, on dark
bark, in an under-exposed frame and under a shadow's edge reach the first layer alike.
"""

from __future__ import annotations

import json
import math

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

torch = pytest.importorskip("torch")
F = torch.nn.functional

from export.yolo.model import build  # noqa: E402
from export.yolo.shading import LocalGain, ShadingGain  # noqa: E402
from runtime.errors import ModelError  # noqa: E402

pytestmark = pytest.mark.torch
ANCHORS = ((4, 4, 5, 5, 6, 6), (5, 8, 6, 6, 7, 7), (8, 8, 10, 10, 15, 15))


def _bark(seed: int, hw: tuple[int, int] = (96, 96)) -> np.ndarray:
    """A bark-like RGB texture in [0.1, 0.6] (smoothed noise, brownish), [3, H, W] float32."""
    rng = np.random.default_rng(seed)
    g = rng.normal(0.0, 1.0, hw).astype(np.float32)
    k = np.exp(-0.5 * (np.arange(-6, 7) / 2.5) ** 2)
    k /= k.sum()
    g = np.apply_along_axis(lambda r: np.convolve(r, k, "same"), 0, g)
    g = np.apply_along_axis(lambda r: np.convolve(r, k, "same"), 1, g)
    g = 0.35 + 0.25 * g / (np.abs(g).max() + 1e-6)
    return np.clip(np.stack([g * 1.1, g, g * 0.8]), 0.0, 1.0).astype(np.float32)


def _with_hole(img: np.ndarray, cx: float, cy: float, r: float, depth: float = 0.75) -> np.ndarray:
    yy, xx = np.mgrid[0:img.shape[1], 0:img.shape[2]]
    inside = np.hypot(xx - cx, yy - cy) <= r
    out = img.copy()
    out[:, inside] *= 1.0 - depth
    return out


def _apply(settings_: ShadingGain, img: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return LocalGain(settings_)(torch.from_numpy(img)[None])[0].numpy()


def _contrast(img: np.ndarray, cx: float, cy: float, r: float) -> float:
    """Ring luma minus hole luma (what the first layer sees of a pit)."""
    y = 0.299 * img[0] + 0.587 * img[1] + 0.114 * img[2]
    yy, xx = np.mgrid[0:y.shape[0], 0:y.shape[1]]
    d = np.hypot(xx - cx, yy - cy)
    return float(y[(d >= 1.8 * r) & (d <= 3.0 * r)].mean() - y[d <= 0.6 * r].mean())


@settings(max_examples=25, deadline=None)
@given(exposure=st.floats(0.08, 1.5), seed=st.integers(0, 10_000))
def test_the_exposure_is_divided_out(exposure, seed):
    """Without the noise floor (eps) the output does not depend on the exposure (the texture stays
    below 0.66, so nothing clips up to 1.5x)."""
    s = ShadingGain(eps=1e-6, gain_min=0.05, gain_max=64.0)
    img = _bark(seed)
    assert img.max() * exposure <= 1.0
    base, scaled = _apply(s, img), _apply(s, img * np.float32(exposure))
    assert base.max() < 1.0 and np.abs(base - scaled).max() < 2e-4


def test_a_pit_on_dark_bark_reaches_the_model_as_one_on_bright_bark():
    """The measured failure (issue 13): pits where the local grey is below 25 were missed. After the
    gain a pit on bark at a fifth of the brightness has nearly the contrast of the bright one."""
    s = ShadingGain()
    bright = _with_hole(_bark(3), 48, 48, 2.5)
    dark = bright * 0.2  # local grey ~18 of 255: an under-exposed frame or a backlit trunk
    c_bright, c_dark = _contrast(_apply(s, bright), 48, 48, 2.5), _contrast(_apply(s, dark), 48, 48, 2.5)
    assert _contrast(dark, 48, 48, 2.5) < 0.07  # before: a fifth of the bright one's
    assert c_dark > 0.15 and abs(c_dark - c_bright) < 0.25 * c_bright, (c_dark, c_bright)


def test_a_shadow_edge_is_flattened_and_the_hole_in_it_kept():
    """Half the tile in the sun, half in shadow (4x darker): the step is mostly gone a few sigma
    away from it, and a pit in the shadow keeps its contrast."""
    s = ShadingGain()
    img = _bark(5, (96, 128))
    light = np.where(np.arange(128) < 64, 1.0, 0.25).astype(np.float32)
    shaded = _with_hole(img * light, 100, 48, 2.5)
    out = _apply(s, shaded)
    y_in = 0.299 * shaded[0] + 0.587 * shaded[1] + 0.114 * shaded[2]
    y_out = 0.299 * out[0] + 0.587 * out[1] + 0.114 * out[2]
    step_in = y_in[:, :30].mean() / y_in[:, 98:].mean()
    step_out = y_out[:, :30].mean() / y_out[:, 98:].mean()
    assert step_in > 3.0 and abs(step_out - 1.0) < 0.15, (step_in, step_out)
    assert _contrast(out, 100, 48, 2.5) > 0.15


def _conv_blur(t: torch.Tensor, sigma: float) -> torch.Tensor:
    """The blur as the gain first computed it: a separable zero-padded convolution."""
    from export.yolo.shading import _kernel

    k = _kernel(sigma)
    r = (k.numel() - 1) // 2
    return F.conv2d(F.conv2d(t, k.view(1, 1, 1, -1), padding=(0, r)), k.view(1, 1, -1, 1), padding=(r, 0))


@settings(max_examples=30, deadline=None)
@given(h=st.integers(1, 90), w=st.integers(1, 90), sigma=st.floats(0.5, 12.0), seed=st.integers(0, 1000))
def test_the_banded_blur_is_the_zero_padded_convolution(h, w, sigma, seed):
    """The banded products (the fast graph) compute the convolution's sums, at any tile size (also
    one smaller than the kernel) and any sigma; the gain then matches the convolution form."""
    g = LocalGain(ShadingGain(sigma_px=sigma))
    x = torch.from_numpy(np.random.default_rng(seed).random((2, 3, h, w), dtype=np.float32))
    y = (x * g.luma).sum(1, keepdim=True)
    ky, kx = g.band(h), g.band(w)
    assert torch.allclose(ky @ y @ kx, _conv_blur(y, sigma), atol=1e-6)
    assert torch.allclose(ky.sum(1).view(-1, 1) * kx.sum(0).view(1, -1), _conv_blur(torch.ones_like(y), sigma)[0, 0],
                          atol=1e-6)
    s = g.settings
    mean = _conv_blur(y, sigma) / _conv_blur(torch.ones_like(y), sigma)
    want = torch.clamp(x * torch.clamp(s.target / (mean + s.eps), s.gain_min, s.gain_max), 0.0, 1.0)
    with torch.no_grad():
        assert torch.allclose(g(x), want, atol=1e-5)


def test_the_gain_is_bounded_and_the_output_stays_in_range():
    s = ShadingGain()
    black = np.zeros((3, 40, 40), np.float32)
    white = np.ones((3, 40, 40), np.float32)
    assert np.allclose(_apply(s, black), 0.0)
    out = _apply(s, white)
    assert out.max() <= 1.0 and out.min() >= s.gain_min - 1e-6  # white is brought down no further than gain_min


@pytest.mark.parametrize("bad", [dict(sigma_px=0.1), dict(target=0.0), dict(gain_min=2.0), dict(gain_max=0.5),
                                 dict(eps=1.5)])
def test_bad_settings_are_refused(bad):
    with pytest.raises(ValueError):
        ShadingGain(**bad)
    with pytest.raises(ValueError, match="unknown keys"):
        ShadingGain.from_dict({"sigma": 3.0})


def test_weights_of_a_model_without_the_gain_load_into_one_with_it():
    """Fine-tuning a shipped model with --input-gain: the state_dicts have the same keys."""
    plain = build("yolov7-tiny", anchors=ANCHORS, image_px=320)
    gained = build("yolov7-tiny", anchors=ANCHORS, image_px=320, input_gain=ShadingGain().as_dict())
    gained.load_state_dict(plain.state_dict())  # strict
    assert plain.input_gain is None and gained.input_gain == ShadingGain()
    x = torch.rand(1, 3, 64, 64) * 0.2
    with torch.no_grad():
        assert not torch.allclose(plain.eval()(x)[0], gained.eval()(x)[0])  # the gain is in the path


@pytest.mark.slow
def test_onnx_export_runs_the_gain_in_the_graph_and_rebuild_puts_it_back(tmp_path):
    from export.rebuild import rebuild
    from export.yolo.official import to_official
    from export.yolo.onnx_export import export_onnx

    torch.manual_seed(0)
    model = build("yolov7-tiny", anchors=ANCHORS, image_px=320, input_gain=ShadingGain(sigma_px=6.0).as_dict())
    model.eval()
    path = export_onnx(model, tmp_path / "gain.onnx", "grid", (320, 320), batch=None, hole_px=4.5)
    meta = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    assert json.loads(meta["barkscan.extra.input_gain"])["sigma_px"] == 6.0
    from export.yolo.onnx_export import _shading_gain

    gain_nodes = _shading_gain(onnx.load(str(path)))  # what int8 quantisation keeps float
    ops = {n.op_type for n in onnx.load(str(path)).graph.node if n.name in gain_nodes}
    assert {"MatMul", "Div", "Clip"} <= ops and "Conv" not in ops  # the blur as banded products, not 1x49 convs
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    x = (np.stack([_bark(i, (320, 320)) for i in range(2)]) * np.float32(0.15)).astype(np.float32)
    got = sess.run(None, {"images": x})[0]
    from export.yolo.decode import GridExport

    with torch.no_grad():
        want = GridExport(model)(torch.from_numpy(x)).numpy()
    assert np.abs(got - want).max() < 1e-3
    r = rebuild(path)
    assert r.model.input_gain == ShadingGain(sigma_px=6.0)
    with torch.no_grad():
        again = GridExport(r.model.eval())(torch.from_numpy(x)).numpy()
    assert np.abs(again[..., :4] - want[..., :4]).max() < 1e-2 and math.isfinite(float(again.sum()))
    with pytest.raises(ModelError, match="shading"):
        to_official(model)
