"""calib.tune_mser: coordinate descent finds the threshold that the drawn scenes call for."""

from __future__ import annotations

import cv2
import numpy as np

from bench import hole_accuracy
from calib import tune_mser
from runtime.records import Holes
from runtime.stages.holes.mser import MserConfig
from tests.support.bark import FULL, bark, to_rgb


def scene(seed: int, state: str) -> "hole_accuracy.TestFrame":
    img = bark(seed)
    circles = []
    if state == "infested":
        for x, y in ((60, 50), (140, 60), (100, 120)):
            cv2.circle(img, (x, y), 4, 35, -1)
            circles.append((x, y, 4.0))
    else:
        cv2.line(img, (40, 40), (45, 120), 30, 2)  # a crack: nothing to find
    truth = Holes.from_circles(np.array(circles, np.float32).reshape(-1, 3), "truth")
    return hole_accuracy.TestFrame(seed, to_rgb(img), FULL, truth, "overcast", state, 4.0)


def test_tune_recovers_a_threshold_that_was_set_too_strict():
    tune_mser._FRAMES[:] = [scene(0, "infested"), scene(1, "infested"), scene(2, "healthy")]
    strict = MserConfig(circularity_min=0.95)
    obj_strict, f1_strict, _ = tune_mser.score(strict, 0.02)
    assert f1_strict < 0.5  # nothing is that round
    tuned = tune_mser.tune(strict, 0.02, workers=1, sweeps=2, grid={"circularity_min": [0.4, 0.95]})
    assert tuned.circularity_min == 0.4
    obj, f1, fp = tune_mser.score(tuned, 0.02)
    assert f1 == 1.0 and fp == 0.0 and obj > obj_strict
