"""Helpers for the pipeline tests: a tiny real ONNX trunk model (built with onnx.helper, with the
barkscan contract) and synthetic trunk frames with known holes. Not a test module."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from runtime.inference.contract import ModelContract

# A 1/4-scale Blackfly S frame (the calibration is 2048 x 2448).
W, H = 512, 612
FX = 7246.4 * W / 2048


def write_trunk_model(path: Path, hw: tuple[int, int] = (96, 80)) -> Path:
    """logit = 100 * (R - G) - 2 over [0, 1] RGB: reddish-brown bark is trunk, green is not."""
    import onnx
    from onnx import TensorProto, helper

    weight = helper.make_tensor("w", TensorProto.FLOAT, [1, 3, 1, 1], [100.0, -100.0, 0.0])
    bias = helper.make_tensor("b", TensorProto.FLOAT, [1], [-2.0])
    node = helper.make_node("Conv", ["images", "w", "b"], ["out"])
    graph = helper.make_graph(
        [node], "trunk",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, hw[0], hw[1]])],
        [helper.make_tensor_value_info("out", TensorProto.FLOAT, [1, 1, hw[0], hw[1]])],
        [weight, bias],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    contract = ModelContract(task="segmentation", output_kind="binary_logits", input_name="images",
                             output_name="out", input_hw=hw, scale=1 / 255, mean=(0.0, 0.0, 0.0),
                             std=(1.0, 1.0, 1.0), architecture="test-conv1x1")
    for k, v in contract.to_metadata().items():
        model.metadata_props.add(key=k, value=v)
    onnx.checker.check_model(model)
    path.write_bytes(model.SerializeToString())
    return path


def trunk_frame(n_holes: int, seed: int = 0, distance_m: float = 0.6, w: int = W, h: int = H,
                trunk_frac: float = 0.5, level: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """An RGB frame: green background, a vertical reddish-brown trunk with fine bark noise and
    ``n_holes`` dark round holes of the Ips size at ``distance_m``; returns (rgb, hole xy).

    The holes lie on the middle 70 % of the trunk's width: a trunk is a cylinder, and the detector
    measures shapes on the bark, so a hole drawn round near the silhouette (where the cylinder is
    seen at a grazing angle) would be a long slot on the bark. There the view is within 45 deg of
    face-on (cos >= 0.71) and a round drawing is close to what a camera sees."""
    rng = np.random.default_rng(seed)
    img = np.empty((h, w, 3), np.float32)
    img[:] = (60, 120, 50)
    x0, x1 = int(w * (0.5 - trunk_frac / 2)), int(w * (0.5 + trunk_frac / 2))
    bark = np.array([150, 95, 60], np.float32) + rng.normal(0, 8, (h, x1 - x0, 1)).astype(np.float32)
    img[:, x0:x1] = bark
    xc, half = (x0 + x1) / 2, (x1 - x0) / 2
    fx = FX * w / W
    r = 0.5 * 2.5e-3 * fx / distance_m
    xy: list[tuple[float, float]] = []
    k = int(math.ceil(r)) + 1
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    while len(xy) < n_holes:
        c = (rng.uniform(xc - 0.7 * half, xc + 0.7 * half), rng.uniform(12, h - 12))
        if all(math.hypot(c[0] - a, c[1] - b) > 6 * r for a, b in xy):
            xy.append(c)
            cx, cy = int(round(c[0])), int(round(c[1]))
            inside = np.hypot(xx + cx - c[0], yy + cy - c[1]) <= r
            patch = img[cy - k:cy + k + 1, cx - k:cx + k + 1]
            patch[inside] = (25, 15, 10)
    img = np.clip(img * level, 0, 255).astype(np.uint8)
    return img, np.array(xy, np.float32).reshape(-1, 2)


def write_classifier(path: Path, detectors=("mser",)) -> Path:
    """A calibration file: healthy ~1 false positive per m2, infested ~40 detected holes per m2."""
    import yaml

    from runtime.stages.diagnosis import FoldedNormal, GammaRate, fits_to_plain

    fits = fits_to_plain((FoldedNormal(0.5, 0.0, 1.5), FoldedNormal(1.0, 10.0, 20.0)),
                         (GammaRate(2.0, 2.0), GammaRate(3.0, 3.0 / 40.0)))
    path.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 1,
                                    "detectors": {d: fits for d in detectors}}))
    return path


def test_config(tmp_path: Path, **sections):
    """The embedded default config with the tiny trunk model, the test calibration and the MSER
    detector (the fixtures draw dark discs on flat bark: MSER's job, calibrated for it)."""
    from runtime.config import load_config

    model = tmp_path / "trunk.onnx"
    if not model.exists():
        write_trunk_model(model)
    calib = tmp_path / "classifier.yaml"
    if not calib.exists():
        write_classifier(calib)
    over = {"segmentation": {"model": str(model)}, "classifier": {"calibration": str(calib)},
            "holes": {"detector": "mser"}}
    for k, v in sections.items():
        over[k] = {**over.get(k, {}), **v}
    holes = over["holes"]
    if "model" in holes.get("yolov7", {}) and "yolov7_model" not in holes.get("fusion", {}):
        holes["fusion"] = {**holes.get("fusion", {}), "yolov7_model": None}  # the fixture's model serves both
    return load_config(None, overrides=over)


test_config.__test__ = False  # type: ignore[attr-defined]  # a helper: pytest must not collect it where imported
