"""COCO RLE without pycocotools (export/labels/rle.py): encode/decode round trips on any mask,
both count forms, pycocotools' string form worked by hand, and bad input named."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from export.labels import rle
from runtime.errors import InputError
from tests.support.segmentation_data import rle_encode as other_encoder

masks = st.tuples(st.integers(0, 24), st.integers(0, 24)).flatmap(
    lambda hw: arrays(np.bool_, hw, elements=st.booleans()))


@settings(max_examples=300, deadline=None)
@given(masks)
def test_mask_round_trips_through_both_forms(mask):
    enc = rle.encode(mask)
    assert enc["size"] == list(mask.shape) and sum(enc["counts"]) == mask.size
    assert np.array_equal(rle.decode(enc), mask)
    compressed = {"size": enc["size"], "counts": rle.compress(enc["counts"])}
    assert np.array_equal(rle.decode(compressed), mask)
    if mask.size:  # the tests' independent encoder (written for the segmentation loader) agrees
        assert rle.compress(enc["counts"]) == other_encoder(mask, compressed=True)["counts"]
        assert enc["counts"] == other_encoder(mask, compressed=False)["counts"]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.integers(0, 2**40), max_size=40))
def test_run_lengths_round_trip_through_the_string_form(counts):
    text = rle.compress(counts)
    assert all(48 <= ord(c) < 48 + 64 for c in text)
    assert rle.decompress(text) == counts


def test_string_form_by_hand():
    # 10 -> ':'; 20 -> 0x14 has the sign bit, so a second group: 'd' '0'; 3 -> '3'; the 4th run is coded
    # as its difference to the 2nd, 5 - 20 = -15 -> 17 with the sign bit -> 'A'
    assert rle.compress([10, 20, 3, 5]) == ":d03A"
    assert rle.decompress(":d03A") == [10, 20, 3, 5]
    # column-major: a 2x3 mask whose middle column is set is runs 2, 2, 2
    m = np.array([[0, 1, 0], [0, 1, 0]], bool)
    assert rle.encode(m) == {"size": [2, 3], "counts": [2, 2, 2]}
    assert rle.encode(np.ones((2, 2), bool))["counts"] == [0, 4]  # a leading empty background run


@pytest.mark.parametrize("bad, message", [
    ({"size": [2, 3], "counts": [2, 2, 1]}, r"where: RLE size 2x3 is 6 pixels but its run lengths sum to 5"),
    ({"size": [2, 3], "counts": [2, -2, 6]}, "negative run length"),
    ({"size": [2, 3], "counts": [2.5, 3.5]}, "counts must be integers"),
    ({"size": [2], "counts": [6]}, r"needs 'size': \[height, width\]"),
    ({"size": [2, 3]}, "needs 'counts'"),
    ({"size": [2, 3], "counts": "2~"}, r"hold '~' at position 1, outside '0'..'o'"),
    ({"size": [2, 3], "counts": "2d"}, "end inside a run"),
    ({"size": [2, 3], "counts": [1e300]}, "run length beyond any image"),
])
def test_bad_rle_is_named(bad, message):
    with pytest.raises(InputError, match=message):
        rle.decode(bad, "where")
