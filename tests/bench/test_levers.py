"""The lever bench's detector variants run the real detector with the changed setting or session
option, and find what the reference finds on a hand-built model (bit for bit where exact)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

pytest.importorskip("onnx")
from bench.levers import VARIANTS, _difference, _same, make_detector, parse_model  # noqa: E402
from runtime.records import Holes  # noqa: E402
from runtime.stages.holes.yolo import YoloConfig  # noqa: E402
from tests.runtime.stages.holes.test_yolo_detector import HOLE, _frame, _trunk, dark_square_detector  # noqa: E402


def test_variants_apply_their_settings_and_find_the_same_holes(tmp_path):
    model = dark_square_detector(tmp_path / "squares.onnx")
    cfg = YoloConfig(model=model, conf_threshold=0.9, overlap_px=16, model_hole_px=HOLE, expected_hole_px=HOLE)
    h, w = 200, 300
    mask = np.zeros((h, w), bool)
    mask[:, 40:260] = True
    frame = _frame(h, w, [(60, 50), (150, 120), (230, 30)])
    ref = make_detector(cfg, "base", 2)
    assert ref.config.mask_tiles is False
    want = ref(frame, _trunk(mask))
    assert len(want) == 3
    for name in ("mask", "mask-b1", "mask-spin", "mask-1thread", "mask-area"):
        det = make_detector(cfg, name, 2)
        changes, session = VARIANTS[name]
        assert dataclasses.asdict(det.config) | changes == dataclasses.asdict(det.config)
        if "intra_op_num_threads" in session:
            assert det.model.session.get_session_options().intra_op_num_threads == 1
        assert _same(det(frame, _trunk(mask)), want), name


def test_a_model_variant_runs_its_own_file_with_trunk_mask_tiles(tmp_path):

    model = dark_square_detector(tmp_path / "squares.onnx")
    other = dark_square_detector(tmp_path / "other.onnx")
    cfg = YoloConfig(model=model, conf_threshold=0.9, overlap_px=16, model_hole_px=HOLE, expected_hole_px=HOLE)
    det = make_detector(cfg, "other", 2, {"other": (str(other), 0.6)})
    assert det.config.model == str(other) and det.config.mask_tiles is True
    h, w = 200, 300
    mask = np.zeros((h, w), bool)
    mask[:, 40:260] = True
    frame = _frame(h, w, [(60, 50), (150, 120)])
    assert _same(det(frame, _trunk(mask)), make_detector(cfg, "mask", 2)(frame, _trunk(mask)))
    area = make_detector(cfg, "other+area+ov24", 2, {"other+area+ov24": (str(other), 0.6)})
    assert area.config.downscale == "area" and det.config.downscale == "linear"
    assert (area.config.overlap_px, det.config.overlap_px) == (24, 16)
    fit = make_detector(cfg, "other+fit", 2, {"other+fit": (str(other), 0.6)})
    assert fit.config.fit_tiles  # +fit asks for it (the default has it too; a fixed-size file ignores it)
    wh = make_detector(cfg, "other+wh4.0", 2, {"other+wh4.0": (str(other), 0.6)})
    assert wh.config.working_hole_px == 4.0 and det.config.working_hole_px == cfg.working_hole_px
    with pytest.raises(ValueError, match=r"\+fast"):
        parse_model("x+fast=m.onnx")


@pytest.mark.parametrize("text, want", [("p3=out/p3.onnx:0.6", ("p3", "out/p3.onnx", 0.6)),
                                        ("p3=out/p3.onnx", ("p3", "out/p3.onnx", None)),
                                        ("c=C:/m.onnx", ("c", "C:/m.onnx", None))])
def test_model_variant_argument_is_parsed(text, want):
    from bench.levers import parse_model

    assert parse_model(text) == want


@pytest.mark.parametrize("text, why", [("p3", "expected NAME=ONNX"), ("=x.onnx", "expected NAME=ONNX"),
                                       ("p3=x.onnx:1.5", "must be within 0-1"), ("mask=x.onnx", "built-in variant"),
                                       ("p3+fast=x.onnx", "unknown option"), ("p3+wh0=x.onnx", "unknown option"),
                                       ("p3+whx=x.onnx", "unknown option")])
def test_bad_model_variant_argument_says_why(text, why):
    from bench.levers import parse_model

    with pytest.raises(ValueError, match=why):
        parse_model(text)


def test_the_difference_to_the_reference_pairs_counts_and_flags_the_cut():
    """Two frames: the variant moves one detection by 0.5 px (score 0.60 -> 0.50: across the cut 0.55),
    drops one the reference found above the cut, and adds one below it; the second frame is empty on
    both sides."""
    ref = Holes.from_circles(np.array([[10, 10, 2], [40, 40, 2], [70, 70, 2]]), "ref", np.array([0.6, 0.9, 0.8]))
    mine = Holes.from_circles(np.array([[10.5, 10, 2], [40, 40, 2], [100, 5, 2]]), "v", np.array([0.5, 0.9, 0.3]))
    empty = Holes.from_circles(np.zeros((0, 3)), "v")
    d = _difference([mine, empty], [ref, empty], 0.55, 0.55)
    assert d == {"paired": 2, "only_here": 1, "only_ref": 1, "max_score_diff": 0.1, "cut_flips": 2}
    assert _difference([ref], [ref], 0.55, 0.55) == {"paired": 3, "only_here": 0, "only_ref": 0,
                                                     "max_score_diff": 0.0, "cut_flips": 0}
