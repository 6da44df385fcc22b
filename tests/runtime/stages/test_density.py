"""The true-density estimate (runtime/stages/density.py): closed-form cases, properties and the
calibration block (the shipped fits' coverage: tests/calib/test_fit_density.py)."""

from __future__ import annotations

import math

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.errors import ConfigError
from runtime.stages.density import (
    DensityModel,
    DetectionRate,
    density_from_plain,
    density_to_plain,
    estimate,
    estimate_tree,
    light_class,
    shadow_pct,
)
from runtime.stages.diagnosis import ClassifierConfig, diagnose, load_classifier
from runtime.stages.tree import TreeEvidence


def test_hand_computed_shape_one_no_hole():
    """k = 1, N = 0, recall * A = 1, no false holes: the likelihood is 1 / (1 + mu) and Jeffreys'
    prior (mu (mu + 1))^-1/2; with mu = tan^2 t the posterior is cos t dt, its CDF sin t, so the
    q-quantile is mu = q^2 / (1 - q^2): median 1/3, 5 % 0.0025063, 95 % 9.2564."""
    est, lo, hi = estimate(0, 1.0, DetectionRate(recall=1.0, false_per_m2=1e-12, shape=1.0))
    assert est == pytest.approx(1 / 3, rel=1e-4)
    assert lo == pytest.approx(0.05 ** 2 / (1 - 0.05 ** 2), rel=1e-3)
    assert hi == pytest.approx(0.95 ** 2 / (1 - 0.95 ** 2), rel=1e-3)


def test_hand_computed_poisson_limit():
    """A very large shape is Poisson; Jeffreys' posterior of its mean after N counts is
    Gamma(N + 1/2), i.e. chi-square with 2N + 1 degrees of freedom over 2. N = 10: chi2(21)
    quantiles 11.591, 20.337, 32.671 (tables), so mu = 5.7955, 10.1685, 16.3355; recall 0.5 on
    2 m2 makes D = mu."""
    est, lo, hi = estimate(10, 2.0, DetectionRate(recall=0.5, false_per_m2=1e-9, shape=1e4))
    assert (est, lo, hi) == pytest.approx((10.1685, 5.7955, 16.3355), rel=1.5e-3)


def test_false_holes_are_taken_off_and_recall_divided_out():
    """40 holes on 2 m2, a detector finding 40 % of the holes and 2 false ones per m2: about
    (20 - 2) / 0.4 = 45 true holes per m2, never 20 (the detected density)."""
    est, lo, hi = estimate(40, 2.0, DetectionRate(recall=0.4, false_per_m2=2.0, shape=1e4))
    assert lo < 45 < hi and est == pytest.approx(45, rel=0.03)


rates = st.builds(DetectionRate, recall=st.floats(0.02, 1.5), false_per_m2=st.floats(1e-4, 5.0),
                  shape=st.floats(0.3, 200.0))


@pytest.mark.parametrize("shape", [1e-4, 1e-3, 0.01, 0.05])
def test_a_tiny_shape_from_a_few_trees_gives_finite_numbers_without_overflow(shape):
    """A fit from a handful of trees can give a shape far below 1; the posterior grid must stay in
    float range (the suite turns numpy's overflow warnings into errors)."""
    for n in (0, 1, 5, 200):
        est, lo, hi = estimate(n, 0.5, DetectionRate(recall=0.3, false_per_m2=0.5, shape=shape))
        assert all(math.isfinite(v) for v in (est, lo, hi))
        assert 0.0 <= lo <= est <= hi


@settings(max_examples=80, deadline=None)
@given(rates, st.integers(0, 2000), st.floats(0.02, 50.0))
def test_interval_holds_the_estimate(rate, n, area):
    est, lo, hi = estimate(n, area, rate)
    assert all(math.isfinite(x) for x in (est, lo, hi))
    assert 0.0 <= lo <= est <= hi


@settings(max_examples=60, deadline=None)
@given(rates, st.integers(0, 1000), st.floats(0.05, 20.0))
def test_more_holes_never_lower_the_estimate_or_its_bounds(rate, n, area):
    a, b = estimate(n, area, rate), estimate(n + 1, area, rate)
    for x, y in zip(a, b):
        assert y >= x * (1 - 1e-6) - 1e-9


@settings(max_examples=60, deadline=None)
@given(rates, st.integers(0, 500), st.floats(0.05, 20.0))
def test_the_same_holes_on_less_bark_give_a_wider_interval(rate, n, area):
    _, lo_big, hi_big = estimate(n, area, rate)
    _, lo_small, hi_small = estimate(n, area / 2, rate)
    assert hi_small - lo_small > hi_big - lo_big


@pytest.mark.parametrize("bad", [dict(n_holes=-1), dict(n_holes=1.5), dict(area_m2=0.0), dict(area_m2=math.nan),
                                 dict(level=1.0)])
def test_bad_input_is_an_error_naming_it(bad):
    args = {"n_holes": 3, "area_m2": 1.0, "level": 0.9} | bad
    with pytest.raises(ValueError, match=next(iter(bad))):
        estimate(args["n_holes"], args["area_m2"], DetectionRate(0.5, 0.1, 2.0), level=args["level"])


def test_light_class_reads_the_area_weighted_shadow_share():
    assert shadow_pct([1.0, 3.0], [0.02, 0.0]) == pytest.approx(0.5)
    assert light_class([1.0, 3.0], [0.02, 0.0], 0.45) == "sun"
    assert light_class([1.0, 3.0], [0.01, 0.0], 0.45) == "soft"
    assert light_class([], [], 0.45) == "soft"  # no exposure measures: soft


MODEL = DensityModel(DetectionRate(0.5, 0.02, 1.7), DetectionRate(0.3, 1.0, 2.3), 0.45)


def test_sun_class_uses_its_own_recall():
    soft = estimate_tree(20, 2.0, [1.0, 1.0], [0.0, 0.0], MODEL)
    sun = estimate_tree(20, 2.0, [1.0, 1.0], [0.02, 0.02], MODEL)
    assert soft is not None and sun is not None
    assert (soft.light, sun.light) == ("soft", "sun")
    assert sun.est_per_m2 > soft.est_per_m2  # a lower recall: more true holes behind the same count
    assert estimate_tree(20, 0.0, [], [], MODEL) is None and estimate_tree(20, 2.0, [], [], None) is None


def test_block_round_trips_and_bad_blocks_name_the_key():
    assert density_from_plain(density_to_plain(MODEL), "x") == MODEL
    block = density_to_plain(MODEL)
    block["sun"]["recall"] = -0.1
    with pytest.raises(ValueError, match="x.sun: DetectionRate.recall"):
        density_from_plain(block, "x")
    del block["soft"]["shape"]
    with pytest.raises(ValueError, match="x.soft.shape: missing"):
        density_from_plain(block, "x")


def _fits():
    return {"min_hole_score": 0.5,
            "poisson-gamma": {"healthy": {"shape": 5.0, "rate_m2": 100.0}, "infested": {"shape": 1.0, "rate_m2": 0.03},
                              "sun_gain": 1.0, "sun_cap_pct": 2.0}}


def _ev(holes, area):
    return TreeEvidence("t", 4, 4, holes, area, holes / area, (), "mser", None, (area,), (0.0,))


def test_a_calibration_without_the_block_loads_and_gives_no_estimate(tmp_path):
    f = tmp_path / "c.yaml"
    for version in (3, 4):
        f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": version,
                                     "detectors": {"mser": _fits()}}))
        cfg = ClassifierConfig(calibration=f)
        clf = load_classifier(cfg, "mser")
        assert clf.density is None  # type: ignore[attr-defined]
        d = diagnose(_ev(30, 2.0), clf, cfg)
        assert (d.density_est_per_m2, d.density_lo90_per_m2, d.density_hi90_per_m2) == (None, None, None)


def test_a_calibration_with_the_block_estimates_and_a_bad_block_is_one_error(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 4,
                                 "detectors": {"mser": {**_fits(), "density": density_to_plain(MODEL)}}}))
    cfg = ClassifierConfig(calibration=f)
    d = diagnose(_ev(30, 2.0), load_classifier(cfg, "mser"), cfg)
    assert d.density_est_per_m2 is not None and d.density_lo90_per_m2 is not None
    assert d.density_lo90_per_m2 <= d.density_est_per_m2 <= (d.density_hi90_per_m2 or 0.0)
    assert d.density_est_per_m2 > d.hpa_per_m2  # the detector misses half: more than it found
    block = density_to_plain(MODEL)
    block["hard_light_pct"] = "sunny"
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 4,
                                 "detectors": {"mser": {**_fits(), "density": block}}}))
    with pytest.raises(ConfigError, match=r"detectors\.mser\.density\.hard_light_pct: expected a finite number"):
        load_classifier(cfg, "mser")
