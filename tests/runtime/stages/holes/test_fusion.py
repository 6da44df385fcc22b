"""Pairing of two detectors' holes for the agreement fusion (runtime/stages/holes/fusion.py)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.records import Holes
from runtime.stages.holes.fusion import noisy_or, pair_holes

coord = st.floats(0, 60, allow_nan=False, width=32)
circle = st.tuples(coord, coord, st.floats(0.5, 6, width=32))
circles = st.lists(circle, max_size=12)


def holes(cs, source="x"):
    return Holes.from_circles(np.asarray(cs, np.float32).reshape(-1, 3), source)


@settings(max_examples=150, deadline=None)
@given(circles, circles, st.floats(0, 5), st.randoms(use_true_random=False))
def test_pairs_are_one_to_one_within_the_limit_and_independent_of_order(a, b, min_px, rnd):
    ha, hb = holes(a), holes(b)
    ia, ib = pair_holes(ha, hb, min_px)
    assert len(set(ia.tolist())) == len(ia) and len(set(ib.tolist())) == len(ib) == len(ia)
    for i, j in zip(ia, ib):
        d = np.hypot(*(ha.xy_px[i] - hb.xy_px[j]))
        assert d <= max(ha.radius_px[i], hb.radius_px[j], min_px) + 1e-4
    pa, pb = list(range(len(a))), list(range(len(b)))
    rnd.shuffle(pa)
    rnd.shuffle(pb)
    ja, jb = pair_holes(holes([a[k] for k in pa]), holes([b[k] for k in pb]), min_px)
    got = {(pa[i], pb[j]) for i, j in zip(ja, jb)}
    if len({tuple(c) for c in a}) == len(a) and len({tuple(c) for c in b}) == len(b):  # no exact duplicates
        assert got == set(zip(ia.tolist(), ib.tolist()))


def test_closest_pair_wins_and_far_holes_stay_unpaired():
    a = holes([(10, 10, 2), (30, 10, 2)])
    b = holes([(11, 10, 2), (10.5, 10, 2), (50, 50, 2)])
    ia, ib = pair_holes(a, b, 3.0)
    assert list(zip(ia.tolist(), ib.tolist())) == [(0, 1)]  # (30, 10) has nobody within 3 px
    assert pair_holes(a, holes([]), 3.0)[0].size == 0


def test_noisy_or_is_at_least_either_score():
    p, q = np.array([0.25, 0.5, 0.9]), np.array([0.4, 0.5, 0.0])
    r = noisy_or(p, q)
    assert np.all(r >= np.maximum(p, q) - 1e-6) and r[1] == np.float32(0.75)
