"""MSER hole detector against the simulator's truth, on half-resolution sim frames.

Floors, not targets: the held-out accuracy is measured by ``python -m bench.hole_accuracy`` at
full resolution. These seeds are not among the bench's test seeds nor the tuning seeds.
"""

from __future__ import annotations

import numpy as np
import pytest

from bench.hole_accuracy import trunk_from_mask
from offline.evaluate import match_holes
from runtime.records import Holes
from runtime.stages.holes.geometry import expected_hole_radius_px
from runtime.stages.holes.mser import MserHoleDetector

sim = pytest.importorskip("sim")


def detect(frame):
    trunk = trunk_from_mask(frame.trunk_mask, frame.trunk_width_px, frame.trunk_height_px)
    radius = expected_hole_radius_px(frame.camera.fx_px, frame.distance_m)
    return MserHoleDetector()(frame.rgb, trunk, radius)


@pytest.mark.slow
@pytest.mark.parametrize("seed, precision_min, recall_min", [(15, 0.8, 0.4), (16, 0.8, 0.4)])  # direct sun, dappled
def test_infested_frame_precision_and_recall_floor(seed, precision_min, recall_min):
    frame = sim.random_frame(seed, state="infested", scale=0.5)
    holes = detect(frame)
    counts = match_holes(holes, Holes.from_circles(frame.holes, "truth")).counts
    assert counts.precision >= precision_min and counts.recall >= recall_min, counts
    inside = frame.trunk_mask[holes.xy_px[:, 1].round().astype(int), holes.xy_px[:, 0].round().astype(int)]
    assert inside.all()


@pytest.mark.slow
@pytest.mark.parametrize(
    "seed, lighting, max_false",
    [
        (3, "overcast", 1),
        # direct sun is the known weak spot: crack shadows end in round dark spots that pass every
        # thesis filter. The isolation filter rejects most (this frame: 12 false holes without it).
        # At half resolution holes are ~1.8 px in radius, below the 4 px the defaults are tuned
        # for: shapes measured on the bark and on a finer grid doubled half-resolution recall
        # (0.17 -> 0.33 on 20 tuning frames) and this frame went from 3 false holes to 6, all
        # scored < 0.5. The ceiling guards against a regression beyond that
        (2, "direct_sun", 6),
    ],
)
def test_healthy_frame_false_holes_ceiling(seed, lighting, max_false):
    frame = sim.random_frame(seed, state="healthy", lighting=lighting, scale=0.5)
    assert len(frame.holes) == 0
    holes = detect(frame)
    assert len(holes) <= max_false, holes.circles
    assert np.all((holes.score >= 0.4) & (holes.score <= 1))
