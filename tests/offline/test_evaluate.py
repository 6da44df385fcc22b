"""Hole matching (offline.evaluate): properties that must hold for any detections and truth."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from offline.evaluate import MatchCounts, aggregate, match_holes
from runtime.records import Holes

coord = st.floats(0, 200, allow_nan=False, width=32)
circle = st.tuples(coord, coord, st.floats(0.5, 8, width=32))
circles = st.lists(circle, max_size=25)
scores = st.floats(0, 1, allow_nan=False, width=32)


def holes(cs, sc=None) -> Holes:
    arr = np.asarray(cs, np.float32).reshape(-1, 3)
    return Holes.from_circles(arr, "t", None if sc is None else np.asarray(sc, np.float32))


@st.composite
def scene(draw):
    truth = draw(circles)
    det = draw(circles)
    # some detections near true holes, so that matching has work to do
    near = draw(st.lists(st.tuples(st.integers(0, max(0, len(truth) - 1)), st.floats(-4, 4), st.floats(-4, 4)),
                         max_size=10))
    if truth:
        det += [(truth[j][0] + dx, truth[j][1] + dy, 3.0) for j, dx, dy in near]
    sc = draw(st.lists(scores, min_size=len(det), max_size=len(det)))
    return holes(det, sc), holes(truth)


@settings(max_examples=150, deadline=None)
@given(scene(), st.randoms(use_true_random=False))
def test_counts_do_not_depend_on_order(sc, rnd):
    det, truth = sc
    pd = list(range(len(det)))
    pt = list(range(len(truth)))
    rnd.shuffle(pd)
    rnd.shuffle(pt)
    a = match_holes(det, truth).counts
    b = match_holes(det[np.asarray(pd, int)], truth[np.asarray(pt, int)]).counts
    assert a == b


@settings(max_examples=150, deadline=None)
@given(scene())
def test_one_to_one_and_counts_add_up(sc):
    det, truth = sc
    m = match_holes(det, truth, tolerance_px=2.0)
    assert len(set(m.pairs[:, 0])) == len(m.pairs) and len(set(m.pairs[:, 1])) == len(m.pairs)
    assert m.counts.tp + m.counts.fp == len(det)
    assert m.counts.tp + m.counts.fn == len(truth)
    for i, j in m.pairs:
        d = np.hypot(*(det.xy_px[i] - truth.xy_px[j]))
        assert d <= max(float(truth.radius_px[j]), 2.0) + 1e-4


@settings(max_examples=150, deadline=None)
@given(circles, st.data())
def test_perfect_detections_give_f1_one(truth_c, data):
    truth = holes(truth_c)
    sc = data.draw(st.lists(scores, min_size=len(truth), max_size=len(truth)))
    m = match_holes(holes(truth_c, sc), truth)
    assert m.counts == MatchCounts(len(truth), 0, 0)
    assert m.counts.f1 == 1.0


def test_rule_radius_with_a_pixel_floor():
    truth = holes([(100, 100, 6.0), (200, 100, 1.0)])
    hit = holes([(105.9, 100, 2.0), (202.9, 100, 2.0)])
    miss = holes([(106.2, 100, 2.0), (203.1, 100, 2.0)])
    assert match_holes(hit, truth, tolerance_px=3.0).counts == MatchCounts(2, 0, 0)
    assert match_holes(miss, truth, tolerance_px=3.0).counts == MatchCounts(0, 2, 2)


def test_greedy_by_score_gives_the_hole_to_the_better_detection():
    truth = holes([(50, 50, 4.0)])
    det = holes([(52, 50, 3.0), (51, 50, 3.0)], [0.9, 0.2])
    m = match_holes(det, truth)
    assert m.pairs.tolist() == [[0, 0]] and m.counts == MatchCounts(1, 1, 0)


def test_empty_sides_and_metric_conventions():
    none = Holes.empty()
    two = holes([(1, 1, 2), (9, 9, 2)])
    assert match_holes(none, none).counts.f1 == 1.0
    assert match_holes(two, none).counts == MatchCounts(0, 2, 0)
    c = match_holes(none, two).counts
    assert c == MatchCounts(0, 0, 2) and c.precision == 1.0 and c.recall == 0.0 and c.f1 == 0.0
    with pytest.raises(ValueError, match="tolerance_px"):
        match_holes(two, two, tolerance_px=-1)


def test_aggregate_sums_per_group_and_overall():
    got = aggregate([("sun", MatchCounts(3, 1, 0)), ("overcast", MatchCounts(2, 0, 2)), ("sun", MatchCounts(1, 1, 1))])
    assert got["sun"] == MatchCounts(4, 2, 1)
    assert got["all"] == MatchCounts(6, 2, 3)
    assert got["all"].precision == pytest.approx(0.75) and got["all"].recall == pytest.approx(6 / 9)
    with pytest.raises(ValueError, match="reserved"):
        aggregate([("all", MatchCounts(1, 0, 0))])
