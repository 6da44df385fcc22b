from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runtime.edges.frames import SkippedFrame
from runtime.errors import ModelError
from runtime.pipeline import Pipeline
from runtime.records import Frame, Pose, StageTimings
from runtime.stages.debayer import mosaic
from runtime.stages.tree import pool
from tests.support.pipeline import FX, H, W, test_config, trunk_frame


@pytest.fixture(scope="module")
def pipe(tmp_path_factory):
    return Pipeline.from_config(test_config(tmp_path_factory.mktemp("pipe")))


def frame(rgb, distance=0.6, fmt="RGB8", fid="f0", age=0.0):
    pixels = rgb if fmt == "RGB8" else mosaic(rgb, fmt)
    return Frame(fid, "t0", pixels, fmt, 0.0, distance_m=distance, distance_age_s=age)


def test_counts_holes_and_computes_area(pipe):
    rgb, xy = trunk_frame(12, seed=3, distance_m=0.6)
    r = pipe.process(frame(rgb))
    assert r.usable and r.reason is None
    assert r.n_holes == 12
    found = r.holes.xy_px
    assert all(np.min(np.hypot(*(found - p).T)) < 3 for p in xy)
    # trunk 256 px wide (half the frame), all 612 rows: a = 0.5 pi d^2 w h / fx^2
    assert r.trunk_width_px == pytest.approx(256, abs=3) and r.trunk_height_px == H
    assert r.area_m2 == pytest.approx(0.5 * np.pi * 0.36 * 256 * H / FX**2, rel=0.02)
    assert r.hpa_per_m2 == pytest.approx(12 / r.area_m2)
    t = r.timings
    assert None not in (t.debayer_ms, t.segment_ms, t.quality_ms, t.holes_ms, t.total_ms)


def test_bayer_frame_gives_the_same_answer(pipe):
    rgb, _ = trunk_frame(8, seed=4, distance_m=0.6)
    a, b = pipe.process(frame(rgb)), pipe.process(frame(rgb, fmt="BayerRG8"))
    assert b.usable and b.n_holes == a.n_holes == 8


@pytest.mark.parametrize("make, reason", [
    (lambda: frame(trunk_frame(3)[0], distance=None), "no distance"),
    (lambda: frame(trunk_frame(3)[0], age=2.0), "stale distance: 2.00 s old"),
    (lambda: frame(trunk_frame(3)[0], distance=25.0), "distance 25.00 m outside"),
    (lambda: frame(trunk_frame(3, w=640, h=480)[0]), "unexpected image size 640x480"),
    (lambda: frame(np.full((H, W, 3), (60, 120, 50), np.uint8)), "no trunk found"),
    (lambda: frame(trunk_frame(3, level=0.12)[0]), "too dark"),
    (lambda: frame(np.clip(trunk_frame(3)[0].astype(int) + [110, 0, 0], 0, 255).astype(np.uint8)),
     "clipped highlights"),
])
def test_unusable_frames_are_kept_with_a_reason(pipe, make, reason):
    r = pipe.process(make())
    assert not r.usable and reason in r.reason
    assert r.n_holes == 0 and r.hpa_per_m2 is None


def test_process_never_raises_and_skipped_files_become_results(pipe):
    r = pipe.process(Frame("odd", "t0", np.zeros((1, 1), np.uint8), "BayerRG8", 0.0, distance_m=1.0))
    assert not r.usable and r.reason
    s = pipe.skipped(SkippedFrame("notes.txt", "t0", "/x/notes.txt", "not an image file (notes.txt)"))
    assert not s.usable and s.reason == "not an image file (notes.txt)"


def test_timings_and_exposure_say_which_stages_ran(pipe):
    """A stage that did not run has no milliseconds; exposure measures exist once measured."""
    ok = pipe.process(frame(trunk_frame(3, seed=5)[0]))
    assert ok.exposure is not None and ok.exposure == ok.exposure.rounded()  # at the store's precision
    assert pool("t0", [ok]).frame_shadow == (ok.exposure.shadow_fraction,)  # the sun term reads the record
    t = pipe.process(frame(trunk_frame(3)[0], distance=None)).timings
    assert (t.segment_ms, t.quality_ms, t.holes_ms) == (None, None, None) and None not in (t.debayer_ms, t.total_ms)
    bare = pipe.process(frame(np.full((H, W, 3), (60, 120, 50), np.uint8)))
    assert bare.reason == "no trunk found" and bare.exposure is None
    assert bare.timings.quality_ms is not None and bare.timings.holes_ms is None
    dark = pipe.process(frame(trunk_frame(3, level=0.12)[0]))
    assert "too dark" in dark.reason and dark.exposure is not None and dark.exposure.mean_level < 20
    assert dark.timings.holes_ms is None and dark.area_m2 > 0
    s = pipe.skipped(SkippedFrame("notes.txt", "t0", "/x/notes.txt", "not an image file (notes.txt)"))
    assert (s.timings, s.exposure) == (StageTimings(), None)


def test_a_frame_smeared_by_the_drone_is_refused_before_segmentation(pipe):
    """Exposure time x velocity across the line of sight over half a hole diameter: kept with the reason,
    no segmentation or detection run; the same frame hovering counts its holes."""
    rgb, _ = trunk_frame(6, seed=7, distance_m=0.6)
    hole_px = 2 * 2.5e-3 / 2 * FX / 0.6
    fast = 1.0 * hole_px * 0.6 / (FX * 0.004)  # m/s sideways for one hole diameter in 4 ms at 0.6 m
    moving = dataclasses.replace(frame(rgb), exposure_s=0.004, pose=Pose(velocity_ned_mps=(0.0, fast, 0.0)))
    r = pipe.process(moving)
    assert not r.usable and r.reason.startswith("motion smear:") and "= 1.00 hole diameters (max 0.5)" in r.reason
    assert (r.timings.segment_ms, r.timings.holes_ms) == (None, None) and r.pose.velocity_ned_mps[1] == fast
    assert r.exposure_s == 0.004 and r.motion_smear_px == pytest.approx(hole_px, abs=1e-3)  # kept with the frame
    hover = pipe.process(dataclasses.replace(moving, pose=Pose(velocity_ned_mps=(0.0, fast / 10, 0.0))))
    assert hover.usable and hover.n_holes == 6 and hover.motion_smear_px == pytest.approx(hole_px / 10, abs=1e-3)
    assert pipe.process(frame(rgb)).motion_smear_px is None  # no exposure time or velocity: unknown


def test_a_stage_that_raises_ends_the_frame_with_what_ran_before(pipe):
    def broken(rgb, trunk, radius):
        raise RuntimeError("boom")

    r = dataclasses.replace(pipe, detector=broken).process(frame(trunk_frame(3, seed=6)[0]))
    assert not r.usable and r.reason == "holes stage failed: RuntimeError: boom"
    assert r.exposure is not None and r.trunk_bbox_xyxy is not None and r.area_m2 > 0 and r.n_holes == 0
    assert r.timings.segment_ms is not None and r.timings.holes_ms is None and r.timings.total_ms is not None


def test_diagnose_pools_frames(pipe):
    results = [pipe.process(frame(trunk_frame(10, seed=s)[0], fid=f"f{s}")) for s in range(3)]
    results.append(pipe.process(frame(trunk_frame(3)[0], distance=None, fid="nod")))
    d = pipe.diagnose("t0", results)
    assert (d.images, d.frames_total, d.holes_total) == (3, 4, 30)
    assert d.hpa_per_m2 == pytest.approx(30 / sum(r.area_m2 for r in results[:3]))
    assert d.state == "infested" and d.confidence >= 0.8
    clean = [pipe.process(frame(trunk_frame(0, seed=s)[0], fid=f"c{s}", distance=1.5)) for s in range(4)]
    h = pipe.diagnose("t1", clean)
    assert h.holes_total == 0 and h.area_m2 > 0.1 and h.state == "healthy"


def test_missing_and_corrupt_model_are_model_errors(tmp_path):
    cfg = test_config(tmp_path, segmentation={"model": str(tmp_path / "absent.onnx")})
    with pytest.raises(ModelError, match="model file not found: .*absent.onnx"):
        Pipeline.from_config(cfg)
    bad = tmp_path / "corrupt.onnx"
    bad.write_bytes((tmp_path / "trunk.onnx").read_bytes()[:200])
    with pytest.raises(ModelError, match="corrupt.onnx: not a loadable ONNX model"):
        Pipeline.from_config(test_config(tmp_path, segmentation={"model": str(bad)}))
