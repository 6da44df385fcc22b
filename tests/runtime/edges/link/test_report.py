"""What the link says of a tree: STATUSTEXT lines that fit MAVLink's 50 bytes (runtime/edges/link/report.py)."""

from __future__ import annotations

import pytest

from runtime.edges.link.report import STATUSTEXT_MAX, clip_statustext, diagnosis_text
from tests.support.records import diag


@pytest.mark.parametrize("label,d,want", [
    ("7", diag(), "tree 7 INFESTED cm=0.92 hpa=18/m2 6img"),
    ("12", diag(0.05, 2.0, 4, "healthy"), "tree 12 HEALTHY cm=0.05 hpa=2/m2 4img"),
    ("3", diag(0.5, None, 0, "unknown"), "tree 3 UNKNOWN cm=0.50 hpa=- 0img"),
    ("123456", diag(1.0, 123456.0, 999), "tree 123456 INFESTED cm=1.00 hpa=123456/m2 999img"),
    ("x" * 30, diag(1.0, 123456.0, 999), "tree " + "x" * 30 + " INFESTED"),
])
def test_statustext_fits_50_chars(label, d, want):
    text = diagnosis_text(label, d)
    assert text == want and len(text) <= STATUSTEXT_MAX


def test_statustext_notices_are_clipped_to_50_bytes():
    assert clip_statustext("tree 7 no spray: out of range 4.5m") == "tree 7 no spray: out of range 4.5m"
    assert clip_statustext("x" * 60) == "x" * STATUSTEXT_MAX
    clipped = clip_statustext("tree " + "\u00e9" * 30)  # 2 bytes each: never half a character
    assert len(clipped.encode()) <= STATUSTEXT_MAX and clipped.endswith("\u00e9")
