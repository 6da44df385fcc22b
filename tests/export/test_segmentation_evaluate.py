"""The model card's scores are the runtime's: ``evaluate_onnx`` segments each image as the trunk
stage does onboard, at the image's LiDAR distance where the dataset knows it (the simulator's
truth.json), by the largest component where it does not (real data), and says which.

No torch needed: ONNX Runtime and the runtime stage only. The datasets are written here in the
simulator's layout (OUT/images/*.png, OUT/annotations.json, OUT/truth.json); the fast tests use
drawn bands and the tiny colour model of tests/support/pipeline.py, the slow one a rendered sim
frame with a second, defocused bark-coloured trunk composited against the inspected one, and the
shipped model.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from export.segmentation.coco import Sample, load_coco, read_rgb
from export.segmentation.evaluate import LARGEST_RULE, LIDAR_RULE, evaluate_onnx, image_geometry, mask_iou, sim_camera
from runtime.config import load_config
from runtime.errors import InputError
from runtime.intrinsics import for_frame, load_intrinsics
from runtime.records import Intrinsics
from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter
from tests.support.segmentation_data import rle_encode

ROOT = Path(__file__).resolve().parents[2]
HW = (192, 160)  # the camera's aspect ratio (2448 x 2048 within 0.4 %), fx = 566 px
BARK, GREEN = (150, 95, 60), (60, 120, 50)  # RGB: the tiny model calls R - G > 0.02 trunk


def write_sim_layout(root: Path, images: list[tuple[np.ndarray, np.ndarray, float | None]]) -> Path:
    """(RGB, truth mask, distance or None) per image as the simulator writes a COCO set: PNG (lossless)
    images, RLE masks, truth.json with the distance (left out where None) and a lighting tag."""
    (root / "images").mkdir(parents=True)
    entries, anns, truth = [], [], []
    for i, (rgb, mask, distance) in enumerate(images):
        name = f"{i:06d}.png"
        cv2.imwrite(str(root / "images" / name), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        h, w = mask.shape
        entries.append({"id": i + 1, "file_name": name, "width": w, "height": h})
        anns.append({"id": i + 1, "image_id": i + 1, "category_id": 1, "iscrowd": 1,
                     "segmentation": rle_encode(mask, compressed=True)})
        row = {"image_id": i + 1, "file_name": name, "lighting": "overcast"}
        if distance is not None:
            row["distance_m"] = distance
        truth.append(row)
    coco = {"images": entries, "annotations": anns, "categories": [{"id": 1, "name": "trunk"}]}
    (root / "annotations.json").write_text(json.dumps(coco))
    (root / "truth.json").write_text(json.dumps({"seed": 0, "scale": 0.078125, "images": truth}))
    return root


def two_bands(main: tuple[int, int], other: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Green frame with two bark bands (x0, x1); the truth is ``main``."""
    rgb = np.empty((*HW, 3), np.uint8)
    rgb[:] = GREEN
    mask = np.zeros(HW, bool)
    for (x0, x1), is_main in ((main, True), (other, False)):
        rgb[:, x0:x1] = BARK
        if is_main:
            mask[:, x0:x1] = True
    return rgb, mask


def runtime_ious(model: Path, samples: tuple[Sample, ...], distances: list[float | None], truths: list[np.ndarray],
                 camera: Intrinsics) -> list[float]:
    """The IoUs of the runtime stage itself, called as the pipeline calls it, against the truth."""
    seg = TrunkSegmenter(SegmentationConfig(model=model, threads=1))
    out = []
    for s, d, truth in zip(samples, distances, truths):
        rgb = read_rgb(s.path)
        trunk = seg(rgb) if d is None else seg(rgb, d, for_frame(camera, s.width, s.height))
        out.append(mask_iou(trunk.mask, truth))
    return out


@dataclasses.dataclass(frozen=True)
class Bands:
    root: Path
    distances: list[float | None]
    truths: list[np.ndarray]


@pytest.fixture
def bands(tmp_path) -> Bands:
    """Three images: the inspected trunk at the principal point (x = 80) with a larger bark band
    beside it (the largest component is the wrong one), one trunk alone, and the first again
    without a distance."""
    imgs = [two_bands((62, 98), (103, 160)), two_bands((60, 100), (0, 0)), two_bands((62, 98), (103, 160))]
    distances: list[float | None] = [2.0, 2.5, None]
    root = write_sim_layout(tmp_path / "sim", [(rgb, m, d) for (rgb, m), d in zip(imgs, distances)])
    return Bands(root, distances, [m for _, m in imgs])


def test_with_distances_the_score_is_the_runtime_stages(bands, trunk_model):
    samples = load_coco(bands.root).samples
    got = evaluate_onnx(trunk_model, samples, threads=1)
    want = runtime_ious(trunk_model, samples, bands.distances, bands.truths, sim_camera())
    assert list(got.ious) == want and got.miou == float(np.mean(want))
    assert want[0] > 0.95 and want[1] > 0.95 and want[2] == 0.0  # the distance picks the right band
    assert got.n_by_distance == 2 and got.label.startswith(f"{LIDAR_RULE} on 2 of 3 images")
    assert got.selections.get("largest") == 1 and sum(got.selections.values()) == 3
    assert got.by_lighting == {"overcast": (3, got.miou)}
    all_known = evaluate_onnx(trunk_model, samples[:2], threads=1)
    assert all_known.label == f"{LIDAR_RULE}, distances from the sim truth" and all_known.n_by_distance == 2
    assert list(all_known.ious) == want[:2]


def test_the_old_rule_is_kept_and_named_where_no_distance_is_known(bands, trunk_model):
    samples = load_coco(bands.root).samples
    old = runtime_ious(trunk_model, samples, [None] * len(samples), bands.truths, sim_camera())
    off = evaluate_onnx(trunk_model, samples, threads=1, by_distance=False)
    assert list(off.ious) == old and old[0] == 0.0  # the larger band wins without the distance
    assert off.n_by_distance == 0 and off.label.startswith(f"{LARGEST_RULE}: no image's distance known")
    config_off = evaluate_onnx(trunk_model, samples, threads=1, config=SegmentationConfig(select_by_distance=False))
    assert config_off.ious == off.ious and config_off.n_by_distance == 0
    assert "select_by_distance is off" in config_off.label
    (bands.root / "truth.json").write_text(json.dumps({"images": [{"file_name": s.path.name} for s in samples]}))
    real = evaluate_onnx(trunk_model, load_coco(bands.root).samples, threads=1)  # as real data: no distances
    assert real.ious == off.ious and real.label == off.label and real.selections == {"largest": 3}
    (bands.root / "truth.json").unlink()
    assert evaluate_onnx(trunk_model, load_coco(bands.root).samples, threads=1).ious == off.ious


def test_the_simulators_camera_is_the_calibrated_blackfly():
    """Sim sets record no camera: the one they are rendered with is the runtime's default calibration."""
    assert sim_camera() == load_intrinsics(ROOT / "calib" / "blackfly_s_25mm.yaml")


@settings(max_examples=60, deadline=None)
@given(distance=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 50), st.none()),
       width=st.integers(64, 4096))
def test_image_geometry_takes_a_usable_distance_and_scales_the_camera(distance, width):
    height = round(width * 2448 / 2048)
    s = Sample(1, Path("/nowhere/images/x.png"), width, height, (), {"distance_m": distance})
    (geo,) = image_geometry((s,))
    usable = distance is not None and math.isfinite(distance) and distance > 0
    assert (geo is not None) == usable
    if geo is not None:
        assert geo.distance_m == float(distance)
        assert (geo.intrinsics.width_px, geo.intrinsics.height_px) == (width, height)
        assert math.isclose(geo.intrinsics.fx_px, 7246.4 * width / 2048)


@pytest.mark.parametrize("bad", ["2.5", True, [2.0], {"m": 2}])
def test_a_distance_that_is_no_number_is_an_error_naming_the_image(tmp_path, bad):
    rgb, m = two_bands((62, 98), (0, 0))
    root = write_sim_layout(tmp_path / "sim", [(rgb, m, 2.0)])
    truth = json.loads((root / "truth.json").read_text())
    truth["images"][0]["distance_m"] = bad
    (root / "truth.json").write_text(json.dumps(truth))
    samples = load_coco(root).samples
    if isinstance(bad, (list, dict)):  # not a scalar: the truth loader drops it, as for any tag
        assert image_geometry(samples) == (None,)
        return
    with pytest.raises(InputError, match=r"truth\.json: 000000\.png: distance_m must be a number"):
        image_geometry(samples)


def test_an_image_of_another_aspect_ratio_is_an_error_naming_it(tmp_path):
    s = Sample(1, tmp_path / "wide.png", 320, 160, (), {"distance_m": 2.0})
    with pytest.raises(InputError, match=r"wide\.png: unexpected image size 320x160"):
        image_geometry((s,))
    assert image_geometry((dataclasses.replace(s, tags={}),)) == (None,)  # no distance: no camera needed


@pytest.mark.slow
def test_on_a_sim_frame_with_a_trunk_behind_the_card_score_is_the_runtimes(tmp_path):
    """A model that calls every pixel trunk (as the 2026-12-12 model did on real photos) keeps the
    whole frame by the largest-component rule; the score is the runtime's at the LiDAR distance
    (calibration scaled to the frame, as Pipeline.process does), which cuts it at the sharpness
    edges, not the largest component's."""
    from tests.runtime.stages.test_segmentation_selection import composite, constant_model

    a, img, _ = composite(8)
    truth = a.trunk_mask.astype(bool)
    root = write_sim_layout(tmp_path / "sim", [(img, truth, a.distance_m), (a.rgb, truth, a.distance_m)])
    samples = load_coco(root).samples
    model = constant_model(tmp_path / "everything.onnx")
    got = evaluate_onnx(model, samples, threads=1)
    seg = TrunkSegmenter(dataclasses.replace(load_config(None).segmentation, threads=1, model=model))
    intr = for_frame(load_intrinsics(ROOT / "calib" / "blackfly_s_25mm.yaml"), img.shape[1], img.shape[0])
    want = [mask_iou(seg(x, a.distance_m, intr).mask, truth) for x in (img, a.rgb)]
    old = [mask_iou(seg(x).mask, truth) for x in (img, a.rgb)]
    assert list(got.ious) == want and got.n_by_distance == 2
    assert want[0] > old[0] + 0.2  # the composite: the rules disagree, the runtime's is right
    assert list(evaluate_onnx(model, samples, threads=1, by_distance=False).ious) == old
