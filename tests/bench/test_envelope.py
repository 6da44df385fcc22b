"""The envelope bench: its frame plan covers the flight envelope, its per-band arithmetic is right,
and a --quick run writes the per-band table with one row per configuration and band.

No timed assertions: speeds are whatever the machine gives; what is checked is the structure and
that every figure follows from the per-frame records the run kept.
"""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from bench.envelope import (
    BANDS,
    DIAMETER_RANGE_M,
    MEDIAN_WINDOW_M,
    band_name,
    band_of,
    band_rows,
    envelope_plan,
    frames_per_hover,
)


def test_plan_covers_every_band_lighting_and_diameter():
    from sim import LIGHTINGS

    plan = envelope_plan(32, seed=7)
    assert len(plan) == 32 and plan == envelope_plan(32, seed=7)  # seeded
    assert plan != envelope_plan(32, seed=8)
    for b, (lo, hi) in enumerate(BANDS):
        in_band = [p for p in plan if p.band == b]
        assert len(in_band) == 8
        assert all(lo <= p.distance_m < hi for p in in_band)
        assert {p.lighting for p in in_band} == set(LIGHTINGS)  # every light at every distance
    diameters = sorted({p.diameter_m for p in plan})
    lo_d, hi_d = DIAMETER_RANGE_M
    assert len(diameters) == 8 and lo_d <= diameters[0] < lo_d + 0.05 and hi_d - 0.05 < diameters[-1] <= hi_d
    assert {p.state for p in plan} == {"healthy", "infested"}
    assert envelope_plan(5, seed=7)[-1].tree == 1  # rounded up to whole trees


def test_diameter_range_is_the_sims():
    import numpy as np

    from sim import sample_tree

    rng = np.random.default_rng(0)
    d = [sample_tree(rng, "t").diameter_m for _ in range(300)]
    assert DIAMETER_RANGE_M[0] <= min(d) < DIAMETER_RANGE_M[0] + 0.02
    assert DIAMETER_RANGE_M[1] - 0.02 < max(d) <= DIAMETER_RANGE_M[1]


@given(st.floats(BANDS[0][0], BANDS[-1][1], allow_nan=False))
def test_band_of_finds_the_band_holding_the_distance(d):
    lo, hi = BANDS[band_of(d)]
    assert lo <= d <= hi


@pytest.mark.parametrize("d", [0.99, 4.01, float("nan")])
def test_distance_outside_the_envelope_is_refused(d):
    with pytest.raises(ValueError, match="outside the flight envelope"):
        band_of(d)


def _run(frame, band, distance, wall, cpu, area, usable=True, tiles=None, match=None):
    return {"frame": frame, "band": band, "distance_m": distance, "usable": usable, "e2e_ms": wall,
            "cpu_ms": {"e2e": cpu}, "tiles": tiles, "bark_m2": area, "match": match}


def test_band_rows_arithmetic():
    runs = [
        _run("a", 0, 1.2, 200.0, 300.0, 0.2, tiles=10, match={"tp": 8, "fp": 2, "fn": 2}),
        _run("b", 0, 1.6, 400.0, 500.0, 0.4, tiles=20, match={"tp": 2, "fp": 0, "fn": 8}),
        _run("b", 0, 1.6, 600.0, 700.0, 0.4, tiles=20),  # a second pass of b: no match record
        _run("c", 1, 2.4, 1000.0, 1500.0, 1.0, tiles=30, match={"tp": 5, "fp": 5, "fn": 0}),
        _run("d", 2, 2.6, 0.5, 0.5, 1.2, usable=False, match={"tp": 0, "fp": 0, "fn": 7}),
    ]
    rows = {r["band"]: r for r in band_rows(runs)}
    assert list(rows) == [band_name(b) for b in range(len(BANDS))] + [
        f"median {MEDIAN_WINDOW_M[0]:g}-{MEDIAN_WINDOW_M[1]:g} m", "all"]
    b0 = rows[band_name(0)]
    assert b0["frames"] == 3 and b0["frames_all"] == 3 and b0["distinct_frames"] == 2
    assert b0["wall_ms_median"] == 400.0 and b0["cpu_ms_median"] == 500.0
    assert b0["tiles_mean"] == pytest.approx(50 / 3, abs=0.01)
    assert b0["m2_per_s"] == pytest.approx(1.0 / 1.2, abs=1e-3)  # sum of m2 over sum of wall s
    assert b0["m2_per_cpu_s"] == pytest.approx(1.0 / 1.5, abs=1e-3)
    assert (b0["tp"], b0["fp"], b0["fn"]) == (10, 2, 10)  # summed counts, first pass only
    assert b0["precision"] == pytest.approx(10 / 12, abs=1e-3) and b0["recall"] == 0.5
    assert b0["f1"] == pytest.approx(2 * (10 / 12) * 0.5 / (10 / 12 + 0.5), abs=1e-3)
    b2 = rows[band_name(2)]  # only a refused frame: no speed, its holes missed
    assert b2["frames"] == 0 and b2["frames_all"] == 1 and b2["wall_ms_median"] is None and b2["m2_per_s"] is None
    assert b2["recall"] == 0.0 and b2["f1"] == 0.0
    med = rows[f"median {MEDIAN_WINDOW_M[0]:g}-{MEDIAN_WINDOW_M[1]:g} m"]  # c (2.4 m) and d (2.6 m)
    assert med["frames_all"] == 2 and med["frames"] == 1 and med["m2_per_s"] == 1.0
    assert (med["tp"], med["fp"], med["fn"]) == (5, 5, 7)
    everything = rows["all"]
    assert everything["frames"] == 4 and everything["frames_all"] == 5
    assert everything["m2_per_s"] == pytest.approx(2.0 / 2.2, abs=1e-3)
    assert everything["bark_m2_mean"] == pytest.approx(0.5, abs=1e-4)


def test_frames_per_hover():
    assert frames_per_hover(800.0, 8.0) == 10
    assert frames_per_hover(800.0, 8.0, interval_s=2.0) == 4  # the capture interval is the slower
    assert frames_per_hover(1000.0, 0.5) == 0
    assert frames_per_hover(None, 8.0) is None


@pytest.mark.slow
def test_quick_bench_writes_the_per_band_table(tiny_bench):
    """The tiny run (--quick is its other name) of tests/bench/conftest.py."""
    from bench.report import ENVELOPE_COLUMNS

    out = tiny_bench
    configs = ("mser", "yolov7-fp32", "thesis-torch")
    res = json.loads((out / "bench.json").read_text())
    assert res["campaign"]["frames_per_band"] == [1, 1, 1, 1]
    md = (out / "bench.md").read_text()
    assert "## Over the flight envelope (per distance band)" in md
    assert "| " + " | ".join(ENVELOPE_COLUMNS) + " |" in md
    for name in configs:
        cfg = res["configs"][name]
        assert cfg["status"] == "ok", cfg.get("reason")
        assert [b["band"] for b in cfg["bands"]] == [r["band"] for r in band_rows([])]
        # the table follows from the per-frame records the run kept
        assert cfg["bands"] == band_rows([{**f, "cpu_ms": {"e2e": f["cpu_e2e_ms"]},
                                           "match": cfg["detections"].get(f["frame"]) if f["pass"] == 0 else None}
                                          for f in cfg["frames"]])
        for b in cfg["bands"]:
            assert f"| {name} | {b['band']} | {b['frames_all']} ({b['frames']}) |" in md
        every = cfg["bands"][-1]
        assert every["frames_all"] == cfg["frames_timed"]
        usable = [f for f in cfg["frames"] if f["usable"]]
        if usable:
            expect = sum(f["bark_m2"] for f in usable) / (sum(f["e2e_ms"] for f in usable) / 1e3)
            assert math.isclose(every["m2_per_s"], expect, rel_tol=2e-3)
        assert cfg["counting_cut"] >= 0 and len(cfg["detections"]) == 4
        assert sum(m["true"] for m in cfg["detections"].values()) == every["tp"] + every["fn"]
    assert all(f["tiles"] for f in res["configs"]["yolov7-fp32"]["frames"] if f["usable"])
    assert "thesis-torch" in md and "x |" in md  # ratios against the baseline of the same run
