"""Shared sim fixtures: a handful of small renders, made once per session."""

from __future__ import annotations

import numpy as np
import pytest

from sim import LIGHTINGS, FrameSpec, SimCamera, render_frame, sample_frame, sample_tree

SCALE = 0.25


def _frame_at(tree, lighting: str, seed: int, distance_m: float) -> FrameSpec:
    base = sample_frame(np.random.default_rng(seed), tree, lighting)
    return FrameSpec(**{**base.__dict__, "distance_m": distance_m})


@pytest.fixture(scope="session")
def small_frames():
    """One infested tree per lighting, close enough (1.2-1.8 m) that holes are >= 1 px at scale 0.25."""
    frames = []
    for i, lighting in enumerate(LIGHTINGS):
        rng = np.random.default_rng(100 + i)
        tree = sample_tree(rng, f"t{i}", "infested")
        tree = type(tree)(**{**tree.__dict__, "density_per_m2": 250.0})
        frames.append(render_frame(tree, _frame_at(tree, lighting, 200 + i, 1.2 + 0.15 * i), SimCamera(), SCALE))
    return frames
