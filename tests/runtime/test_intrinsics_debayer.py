from __future__ import annotations

import cv2
import numpy as np
import pytest

from runtime.errors import ConfigError, FrameError
from runtime.intrinsics import for_frame, load_calibration
from runtime.records import Frame
from runtime.stages.debayer import BAYER_TO_RGB, debayer, mosaic, to_rgb


def test_blackfly_calibration_loads(project_root):
    cal = load_calibration(project_root / "calib" / "blackfly_s_25mm.yaml")
    assert (cal.intrinsics.width_px, cal.intrinsics.height_px) == (2048, 2448)
    assert cal.intrinsics.fx_px == pytest.approx(7246.4)
    assert cal.pixel_format == "BayerRG8"


def test_scaling_to_the_frame_and_refusing_other_aspect_ratios(project_root):
    intr = load_calibration(project_root / "calib" / "blackfly_s_25mm.yaml").intrinsics
    half = for_frame(intr, 1024, 1224)
    assert half.fx_px == pytest.approx(7246.4 / 2) and half.cy_px == pytest.approx(612)
    assert for_frame(intr, 2048, 2448) is intr
    with pytest.raises(FrameError, match="unexpected image size 2448x2048.*2048x2448"):
        for_frame(intr, 2448, 2048)  # landscape: not this (portrait) camera
    with pytest.raises(FrameError, match="unexpected image size 640x480"):
        for_frame(intr, 640, 480)


@pytest.mark.parametrize("text, match", [
    ("fx_px: 1\n", "fy_px: missing required key"),
    ("[1, 2]\n", "expected a mapping"),
    ("fx_px: 1\nfy_px: 1\ncx_px: 0\ncy_px: 0\nwidth_px: 10\nheight_px: ten\n", "height_px: expected a number"),
    ("fx_px: 1\nfy_px: 1\ncx_px: 0\ncy_px: 0\nwidth_px: 10\nheight_px: 10\nbayer_pattern: RGGB\n",
     "bayer_pattern: 'RGGB'"),
    ("fx_px: [\n", "not valid YAML"),
])
def test_bad_calibration_names_file_and_key(tmp_path, text, match):
    f = tmp_path / "cam.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError, match=match) as err:
        load_calibration(f)
    assert str(f) in str(err.value)
    with pytest.raises(ConfigError, match="not found"):
        load_calibration(tmp_path / "absent.yaml")


def _smooth_rgb(h=64, w=80):
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    return np.stack([40 + 2 * xx, 60 + 2 * yy, 200 - xx - yy], -1).clip(0, 255).astype(np.uint8)


@pytest.mark.parametrize("fmt", sorted(BAYER_TO_RGB))
def test_debayer_recovers_a_smooth_image_for_every_pattern(fmt):
    rgb = _smooth_rgb()
    back = to_rgb(mosaic(rgb, fmt), fmt)
    inner = (slice(2, -2), slice(2, -2))
    err = np.abs(back[inner].astype(int) - rgb[inner].astype(int))
    assert err.max() <= 3, f"{fmt}: max error {err.max()}"
    # and the wrong pattern does not
    other = "BayerBG8" if fmt != "BayerBG8" else "BayerRG8"
    wrong = to_rgb(mosaic(rgb, fmt), other)
    assert np.abs(wrong[inner].astype(int) - rgb[inner].astype(int)).max() > 20


def test_genicam_bayerrg8_is_opencv_rggb():
    assert BAYER_TO_RGB["BayerRG8"] == cv2.COLOR_BayerRGGB2RGB
    raw = np.zeros((4, 4), np.uint8)
    raw[0::2, 0::2] = 255  # top-left of every cell is red in BayerRG8
    assert to_rgb(raw, "BayerRG8")[1:3, 1:3, 0].mean() > 100
    assert to_rgb(raw, "BayerRG8")[1:3, 1:3, 2].mean() < 10


def test_debayer_stage_keeps_provenance():
    f = Frame("f0", "t0", mosaic(_smooth_rgb(), "BayerRG8"), "BayerRG8", 1.5, distance_m=1.0, source="x.png")
    g = debayer(f)
    assert g.pixel_format == "RGB8" and g.pixels.shape == (64, 80, 3)
    assert (g.frame_id, g.tree_id, g.distance_m, g.source) == ("f0", "t0", 1.0, "x.png")
    assert debayer(g) is g
    with pytest.raises(FrameError, match="at least 2x2"):
        to_rgb(np.zeros((1, 5), np.uint8), "BayerRG8")
