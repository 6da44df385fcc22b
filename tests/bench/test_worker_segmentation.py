"""The bench measures the trunk stage that flies: its wrappers (``CpuTimed``, ``TruthTrunk``) and
its torch segmenter are called by ``Pipeline.process`` with the LiDAR distance and the frame's
intrinsics, as ``TrunkSegmenter`` is, and give exactly the runtime's mask.

The scene: a rendered sim frame (scale 0.25) with a second, defocused bark-coloured trunk
composited against the inspected one (``composite`` of the runtime's selection tests), segmented
by a model that calls every pixel trunk (the failure an outside check found on real photos; the
shipped model of 2026-12-18 no longer merges these composites). The largest-component rule then
keeps the whole frame and the rule at the LiDAR distance cuts it at the sharpness edges, so a
wrapper that dropped the distance would give another mask and fail here.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bench.worker import CpuTimed, TruthTrunk, process_timed
from runtime.config import load_config
from runtime.edges.store import Store
from runtime.intrinsics import for_frame, load_intrinsics
from runtime.pipeline import Pipeline
from runtime.records import Frame, Intrinsics, TrunkMask
from runtime.stages.segmentation import TrunkSegmenter, trunk_extent
from tests.runtime.stages.test_segmentation_selection import composite, constant_model, iou

ROOT = Path(__file__).resolve().parents[2]
SEED = 8  # a composite the LiDAR rule cuts well (IoU 0.95 against 0.45 for the whole frame)


@dataclasses.dataclass(frozen=True)
class Scene:
    rgb: np.ndarray
    truth: np.ndarray
    distance_m: float
    intrinsics: Intrinsics  # the calibration scaled to the frame, as the pipeline scales it

    def frame(self) -> Frame:
        return Frame("f1", "t1", self.rgb, "RGB8", 0.0, distance_m=self.distance_m, distance_age_s=0.0)


@pytest.fixture(scope="module")
def scene() -> Scene:
    a, img, behind = composite(SEED)
    truth = a.trunk_mask.astype(bool)
    assert behind.sum() > 0.3 * truth.sum()  # a second trunk is there to merge
    intr = for_frame(load_intrinsics(ROOT / "calib" / "blackfly_s_25mm.yaml"), img.shape[1], img.shape[0])
    return Scene(img, truth, a.distance_m, intr)


@pytest.fixture(scope="module")
def pipe(tmp_path_factory) -> Pipeline:
    """The runtime pipeline with an everything-is-trunk model; a scale-0.25 frame resolves no 2.5 mm
    hole (about 0.9 px radius), so the hole gate is lowered for the frame to reach the trunk stage."""
    model = constant_model(tmp_path_factory.mktemp("model") / "everything.onnx")
    cfg = load_config(None, overrides={"segmentation": {"threads": 1, "model": str(model)},
                                       "quality": {"min_hole_radius_px": 0.5}})
    return Pipeline.from_config(cfg)


def truth_record(mask: np.ndarray) -> TrunkMask:
    bbox, w, h = trunk_extent(mask)
    return TrunkMask(mask=mask, bbox_xyxy=bbox, width_px=w, height_px=h, coverage=float(mask.mean()))


def test_wrappers_say_what_the_stage_they_wrap_says():
    class Plain:
        def __call__(self, rgb):
            return rgb

    assert not CpuTimed(Plain()).uses_distance and not TruthTrunk(Plain()).uses_distance
    assert CpuTimed(TruthTrunk(CpuTimed(Plain()))).uses_distance is False
    assert CpuTimed(Plain())(7) == 7  # a stage without the distance is still called with the image alone


@pytest.mark.slow
def test_runtime_rule_differs_from_the_largest_component_here(pipe, scene):
    """The premise: on this composite the two rules disagree, and the LiDAR rule is right."""
    seg = pipe.segmenter
    today, at_lidar = seg(scene.rgb), seg(scene.rgb, scene.distance_m, scene.intrinsics)
    assert at_lidar.selection in ("lidar", "clipped") and today.selection == "largest"
    assert iou(at_lidar.mask, scene.truth) > iou(today.mask, scene.truth) + 0.2
    assert abs(at_lidar.width_px - today.width_px) > 10


@pytest.mark.slow
def test_cpu_timed_trunk_segmenter_gives_the_runtimes_frame_result(pipe, scene, tmp_path):
    """The bench's pipeline (stages wrapped in CpuTimed, timed by ``process_timed``) gives the
    runtime pipeline's result on the frame: the same trunk, bark area, holes."""
    seg = pipe.segmenter
    assert isinstance(seg, TrunkSegmenter)
    timed = CpuTimed(seg)
    assert timed.uses_distance
    want = seg(scene.rgb, scene.distance_m, scene.intrinsics)
    got = timed(scene.rgb, scene.distance_m, scene.intrinsics)
    assert np.array_equal(got.mask, want.mask) and got.selection == want.selection and len(timed.cpu_ms) == 1

    runtime = pipe.process(scene.frame())
    bench = dataclasses.replace(pipe, segmenter=CpuTimed(seg), detector=CpuTimed(pipe.detector))
    store = Store.open(tmp_path / "bench.db")
    try:
        r, times = process_timed("test", bench, scene.frame(), [], store)
    finally:
        store.close()
    assert runtime.timings.segment_ms is not None and r.timings.segment_ms is not None  # the trunk stage ran
    assert times.cpu_ms["segmentation"] is not None and times.cpu_ms["segmentation"] > 0
    assert r.trunk_width_px == runtime.trunk_width_px == want.width_px
    assert r.trunk_height_px == runtime.trunk_height_px == want.height_px
    assert r.trunk_bbox_xyxy == runtime.trunk_bbox_xyxy == want.bbox_xyxy
    assert (r.usable, r.reason, r.area_m2, r.n_holes) == (runtime.usable, runtime.reason, runtime.area_m2,
                                                          runtime.n_holes)
    today = seg(scene.rgb)
    assert r.trunk_width_px != today.width_px or r.trunk_bbox_xyxy != today.bbox_xyxy


@pytest.mark.slow
def test_truth_trunk_times_the_runtime_stage_and_hands_on_the_truth(pipe, scene):
    """As the worker builds it for a random-weight model: CpuTimed(TruthTrunk(segmenter)). The
    segmenter's own run, through the pipeline, is the runtime's run with the distance (its mask,
    kept in ``last_run``, is the runtime's exactly); the later stages get the truth trunk."""
    seg = pipe.segmenter
    truth_trunk = TruthTrunk(seg)
    truth_trunk.current = truth_record(scene.truth)
    bench = dataclasses.replace(pipe, segmenter=CpuTimed(truth_trunk))
    assert bench.segmenter.uses_distance
    r = bench.process(scene.frame())
    want = seg(scene.rgb, scene.distance_m, scene.intrinsics)
    assert truth_trunk.last_run is not None and np.array_equal(truth_trunk.last_run.mask, want.mask)
    assert truth_trunk.last_run.selection == want.selection
    assert r.trunk_bbox_xyxy == truth_trunk.current.bbox_xyxy and r.trunk_width_px == truth_trunk.current.width_px


@pytest.mark.slow
@pytest.mark.torch
def test_torch_segmenter_picks_the_trunk_as_the_onnx_stage(scene, trunk_model):
    """TorchSegmenter runs the runtime's pre- and postprocessing around torch inference: with the
    same function as an ONNX model (``trunk_model``: logit = 100 (R - G) - 2, a 1x1 conv), called
    through the pipeline's wrappers with the distance, its mask is the ONNX stage's mask."""
    torch = pytest.importorskip("torch")
    from bench.torch_models import TorchSegmenter

    ort = TrunkSegmenter(dataclasses.replace(load_config(None).segmentation, model=trunk_model, threads=1))

    class Conv(torch.nn.Module):  # the ONNX graph's one node, in torch
        def __init__(self) -> None:
            super().__init__()
            self.conv = torch.nn.Conv2d(3, 1, 1)
            with torch.no_grad():
                self.conv.weight.copy_(torch.tensor([100.0, -100.0, 0.0]).reshape(1, 3, 1, 1))
                self.conv.bias.fill_(-2.0)

        def forward(self, x):
            return {"out": self.conv(x)}

    torch_seg = TorchSegmenter.of_module(Conv(), ort.prep, ort.config)
    assert torch_seg.uses_distance and CpuTimed(TruthTrunk(torch_seg)).uses_distance
    args = (scene.rgb, scene.distance_m, scene.intrinsics)
    want, today = ort(*args), ort(scene.rgb)
    assert want.selection != "largest" and not np.array_equal(want.mask, today.mask)  # the rules disagree here
    wrapped = TruthTrunk(torch_seg)
    CpuTimed(wrapped)(*args)
    got = wrapped.last_run
    assert got is not None and got.selection == want.selection and got.note == want.note
    # torch and ONNX Runtime round differently; a pixel on the valley cut may fall either side
    assert iou(got.mask, want.mask) > 0.99
    assert np.array_equal(torch_seg(scene.rgb).mask, today.mask)  # no distance: the largest component, as ORT
    assert set(torch_seg.steps[0]) == {"preprocess", "infer", "postprocess"}
