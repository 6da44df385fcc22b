"""bench.robustness: the balanced family design, the held-out arguments, and one small real run
(real sim frames, the shipped ONNX models through the runtime stages) whose tables agree with
the ground truth counts."""

from __future__ import annotations

import itertools
import json
from collections import Counter

import numpy as np
import pytest

from bench import robustness
from sim.camera import LIGHTINGS
from sim.families import BACKGROUND_FAMILIES, BARK_FAMILIES

ROOT = robustness.ROOT


def test_plan_is_balanced_over_bark_x_lighting_and_bark_x_background():
    plan = robustness.frame_plan(700000, 25)
    assert Counter((p.bark, p.lighting) for p in plan) == Counter(itertools.product(BARK_FAMILIES, LIGHTINGS))
    assert Counter((p.bark, p.background) for p in plan) == Counter(
        itertools.product(BARK_FAMILIES, BACKGROUND_FAMILIES))
    assert [p.seed for p in plan] == list(range(700000, 700025))
    assert {p.state for p in plan} == {"healthy", "infested"}


def test_heldout_photo_frames_are_photo_frames_of_every_bark_in_a_row_of_their_own():
    plan = robustness.heldout_photo_plan(900000, 10)
    assert {p.background for p in plan} == {"photo"} and {p.photos for p in plan} == {"heldout"}
    assert Counter(p.bark for p in plan) == Counter({b: 2 for b in BARK_FAMILIES})
    # not in "all" or the axes; the scan trees (held-out bark scans) also in the all-real row
    assert all(robustness._keys(p) == [robustness.HELDOUT_PHOTOS] + ([robustness.ALL_REAL] if p.bark == "scan" else [])
               for p in plan)


@pytest.mark.parametrize("arg, message", [
    ("bark:flakes", "expected NAME=PATH"),
    ("flakes=models/trunk-lraspp-mnv3.onnx", "expected AXIS:FAMILY"),
    ("bark:flakes=/no/such.onnx", "no such file"),
])
def test_heldout_arguments_are_checked(arg, message):
    with pytest.raises(SystemExit, match=message):
        robustness._heldout_arg([arg], "--seg-heldout")


@pytest.mark.parametrize("out, md, js", [
    ("out/p3-at-0.65", "out/p3-at-0.65.md", "out/p3-at-0.65.json"),
    ("out/plain", "out/plain.md", "out/plain.json"),
    ("out/named.md", "out/named.md", "out/named.json"),
    ("out/named.json", "out/named.md", "out/named.json"),
])
def test_output_paths_keep_dots_in_the_name(out, md, js):
    from pathlib import Path
    assert robustness.output_path(Path(out), ".md") == Path(md)
    assert robustness.output_path(Path(out), ".json") == Path(js)


def _flat_frame(bark: str, level: int, seed: int = 1) -> robustness.TestFrame:
    import numpy as np

    from runtime.records import Holes

    rng = np.random.default_rng(seed)
    grey = np.clip(level + rng.normal(0, 12, (96, 96)), 0, 255).astype(np.uint8)
    plan = robustness.PlannedFrame(seed, bark, "forest", "overcast", "healthy")
    return robustness.TestFrame(plan, np.dstack([grey] * 3), np.ones((96, 96), bool),
                                Holes.from_circles(np.zeros((0, 3)), "truth"), 2.0, 7000.0, 7000.0)


def test_gate_table_counts_each_refusal_once_per_family_key():
    frames = [_flat_frame("plates", 255), _flat_frame("flakes", 5), _flat_frame("smooth", 120)]
    gates = robustness.score_gates(frames)
    assert gates["all"].frames == 3
    assert gates["bark:plates"].refused["clipped highlights"] == 1
    assert gates["bark:flakes"].refused["too dark"] == 1
    assert sum(gates["bark:smooth"].refused.values()) == 0  # noise on grey passes every default gate
    assert sum(gates["all"].refused.values()) == 2 and gates["background:forest"].frames == 3
    strict = robustness.score_gates(frames, min_sharpness=10.0)  # no frame is that sharp
    assert strict["bark:smooth"].refused["blurred"] == 1
    noisy = robustness.score_gates(frames, min_hole_cnr=1000.0)  # no frame's holes stand out that far
    assert noisy["bark:smooth"].refused["holes not resolvable"] == 1 and gates["all"].hole_cnr[2] > 0
    table = "\n".join(robustness.gate_table(gates, ["bark:plates", "bark:flakes", "bark:smooth"]))
    assert "| bark:plates | 1 | 1 | 0 | 0 | 0 |" in table


@pytest.mark.slow
def test_small_run_scores_against_truth(tmp_path):
    out = tmp_path / "r"
    seg = ROOT / "models" / "trunk-lraspp-mnv3.onnx"
    yolo = ROOT / "models" / "holes-yolov7-tiny.onnx"
    rc = robustness.main(["--frames", "3", "--heldout-photo-frames", "1", "--threads", "2", "--seg", f"shipped={seg}",
                          "--seg-heldout", f"bark:plates={seg}", "--yolo", f"shipped={yolo}",
                          "--cache", str(tmp_path / "cache"), "--out", str(out)])
    assert rc == 0
    js = json.loads(out.with_suffix(".json").read_text())
    frames = robustness.load_frames(robustness.frame_plan(robustness.DEFAULT_SEED, 3), tmp_path / "cache")
    assert js["frames"] == 4  # 3 of the design + 1 before a held-out panorama, a row of its own
    assert 0.0 <= js["seg"]["shipped"][robustness.HELDOUT_PHOTOS] <= 1.0
    assert 0.5 < js["seg"]["shipped"]["all"] <= 1.0
    # every true hole is a TP or a FN of the YOLOv7 table; per-family rows add up to "all"
    holes = js["holes"]["YOLOv7 shipped"]
    assert holes["all"]["tp"] + holes["all"]["fn"] == sum(len(f.truth) for f in frames)
    bark_rows = [v for k, v in holes.items() if k.startswith("bark:")]
    assert sum(r["tp"] + r["fn"] for r in bark_rows) == holes["all"]["tp"] + holes["all"]["fn"]
    # the same model as its own held-out stand-in: no gap
    assert js["seg_heldout"]["bark:plates"] == pytest.approx(js["seg"]["shipped"]["bark:plates"])
    assert "Held-out families" in out.with_suffix(".md").read_text()
    # visible holes are a subset of the true holes, found at the cut no more often than by any detection
    vis = js["holes_visible"]["YOLOv7 shipped"]["all"]
    assert 0 < vis["visible"] <= holes["all"]["tp"] + holes["all"]["fn"]
    assert vis["found_at_cut"] <= min(vis["found_uncut"], holes["all"]["tp"]) and vis["found_uncut"] <= vis["visible"]
    assert "Visible holes" in out.with_suffix(".md").read_text()
    # the contrast bands split the families' visible holes (no first-look frames here)
    bands = js["holes_by_contrast"]["YOLOv7 shipped"]
    assert sum(v["visible"] for k, v in bands.items() if k.startswith("families ")) == vis["visible"]
    assert all(v["found_at_cut"] <= v["found_uncut"] <= v["visible"] for v in bands.values())
    assert "by contrast" in out.with_suffix(".md").read_text()
    # the frame gates saw every frame of the design once per key
    assert js["gates"]["all"]["frames"] == 3
    assert sum(js["gates"][k]["frames"] for k in js["gates"] if k.startswith("bark:")) == 3


def test_band_counts_split_the_visible_holes_without_overlap():
    contrast = np.array([0.5, 1.0, 1.99, 2.0, 4.0, 5.0, 80.0, np.nan])
    hit_cut = np.array([1, 1, 0, 0, 1, 0, 1, 1], bool)
    hit_any = np.array([1, 1, 1, 0, 1, 1, 1, 1], bool)
    bands = robustness.band_counts(contrast, hit_cut, hit_any)
    assert robustness.CONTRAST_BANDS[0][1] == robustness.VISIBLE  # the first band starts where "visible" does
    assert list(bands) == [label for label, _, _ in robustness.CONTRAST_BANDS]
    assert bands == {"1-2": (1, 2, 2), "2-3": (0, 0, 1), "3-5": (1, 1, 1), ">=5": (1, 2, 2)}
    # every visible hole (contrast >= VISIBLE) is in exactly one band; faint and unmeasurable ones in none
    assert sum(n for _, _, n in bands.values()) == int((np.nan_to_num(contrast, nan=-1) >= robustness.VISIBLE).sum())
