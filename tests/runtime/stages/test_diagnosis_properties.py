"""The classifier cannot invert (issue 13, item 5): properties of P(infested | N holes, bark area,
hard light) on every shipped calibration (every detector, both kinds) and on random plausible fits.

* CM never falls as the counted holes N grow.
* With N = 0, CM is at or below the prior, whatever the light; more bark seen without a hole never
  raises it.
* More hard light on the same holes never raises CM (poisson-gamma; the folded normal ignores light).
* One stray hole on a large tree (``FLOOR_AREA_M2`` of bark or more, in any light) stays at or below
  the prior: it cannot flip a healthy tree to infested.

A tree is a list of frames (bark area m2, shadow fraction): the quality stage's hard-light measure
is a share of the frame's pixels, 0-20 % here (rough real bark: 1-9 %, the independent renderer 1-11 %).
"""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.errors import ConfigError
from runtime.stages.diagnosis import (
    FLOOR_AREA_M2,
    KINDS,
    ClassifierConfig,
    FoldedNormal,
    FoldedNormalClassifier,
    GammaRate,
    PoissonGammaClassifier,
    folded_normal_problem,
    healthy_floor_per_m2,
    load_classifier,
)
from runtime.stages.tree import TreeEvidence

TOL = 1e-12  # float rounding of a CM in [0, 1]
DETECTORS = ("mser", "yolov7", "fusion")
FAST = settings(max_examples=60, derandomize=True, deadline=None)

Frames = list[tuple[float, float]]


def tree(holes: int, frames: Frames) -> TreeEvidence:
    area = sum(a for a, _ in frames)
    return TreeEvidence("t", len(frames), len(frames), holes, area, holes / area if area > 0 else None, (), "",
                        None, tuple(a for a, _ in frames), tuple(z for _, z in frames))


def cm(clf, holes: int, frames: Frames) -> float:
    return clf(tree(holes, frames)).confidence


def shipped() -> list[tuple[str, str, object]]:
    """(detector, kind, classifier) of the committed calibrations: calib/classifier.yaml (the
    default; every detector, by name) and each calib/NAME/classifier.yaml (another hole model's,
    e.g. int8 or p3; the detectors it holds, as ``DETECTOR@NAME``); every entry must load (a refused
    folded-normal fit would be one clear line, checked in test_every_shipped_fit_loads)."""
    from pathlib import Path

    import yaml

    calib = Path(__file__).resolve().parents[3] / "calib"
    files = [(calib / "classifier.yaml", "", DETECTORS)]
    for cal in sorted(calib.glob("*/classifier.yaml")):
        held = (yaml.safe_load(cal.read_text()) or {}).get("detectors") or {}
        files.append((cal, "@" + cal.parent.name, tuple(d for d in DETECTORS if d in held)))
    out = []
    for cal, suffix, detectors in files:
        for det in detectors:
            for kind in KINDS:
                try:
                    clf = load_classifier(ClassifierConfig(kind=kind, calibration=cal), det)
                    out.append((det + suffix, kind, clf))
                except ConfigError as err:
                    out.append((det + suffix, kind, err))
    return out


SHIPPED = shipped()
IDS = [f"{d}-{k}" for d, k, _ in SHIPPED]


def _loaded(clf):
    if isinstance(clf, ConfigError):
        pytest.skip(f"refused at load: {clf}")
    return clf


# ----------------------------------------------------------------------------- strategies

shadow = st.one_of(st.just(0.0), st.floats(0.0, 0.2), st.sampled_from([0.005, 0.01, 0.02, 0.03, 0.1]))
frame = st.tuples(st.floats(0.01, 1.5), shadow)
frames = st.lists(frame, min_size=1, max_size=8)
prior = st.floats(0.02, 0.98)


@st.composite
def pg_fits(draw) -> PoissonGammaClassifier:
    """A plausible poisson-gamma fit: true holes 1-200 per m2 of any spread, false holes from the
    floor up to 2 per m2 (shape 1-5), any hard-light term of the fit's grid range."""
    i_shape = draw(st.floats(0.05, 5.0))
    i_mean = draw(st.floats(1.0, 200.0))
    infested = GammaRate(i_shape, i_shape / i_mean)
    floor = healthy_floor_per_m2(infested)
    h_shape = draw(st.floats(1.0, 5.0))
    h_mean = max(floor, draw(st.floats(1e-4, 2.0)))
    return PoissonGammaClassifier(GammaRate(h_shape, h_shape / h_mean), infested, draw(prior), 0.0,
                                  draw(st.floats(0.0, 8.0)), draw(st.floats(0.5, 3.0)))


@st.composite
def fn_pairs(draw) -> tuple[FoldedNormal, FoldedNormal]:
    """Folded normals of hpa around what the fits give: healthy near 0, infested wide."""
    h = FoldedNormal(draw(st.floats(0.0, 3.0)), draw(st.floats(-1.0, 0.5)), draw(st.floats(0.05, 10.0)))
    i = FoldedNormal(draw(st.floats(0.0, 5.0)), draw(st.floats(-1.0, 20.0)), draw(st.floats(0.05, 100.0)))
    return h, i


# ----------------------------------------------------------------------------- the properties


def check_monotone_in_holes(clf, fr: Frames, top: int = 60) -> None:
    if isinstance(clf, FoldedNormalClassifier):  # in log space: far out in hpa the pdfs' logs reach -1e9
        area = sum(a for a, _ in fr)
        check_folded_normal_monotone(clf, [n / area for n in range(top + 1)])
        return
    cms = [cm(clf, n, fr) for n in range(top + 1)]
    for n in range(top):
        assert cms[n + 1] >= cms[n] - TOL, f"CM fell from {cms[n]} at N={n} to {cms[n + 1]} at N={n + 1} on {fr}"


def check_folded_normal_monotone(clf: FoldedNormalClassifier, hpa: list[float]) -> None:
    """log p_i - log p_h never falls along ``hpa`` (ascending), up to the rounding of the logs."""
    last = None
    for x in hpa:
        lh, li = clf.healthy.logpdf(x), clf.infested.logpdf(x)
        if li == -math.inf:  # below the infested start: CM 0 (the healthy pdf covers hpa >= 0)
            assert last is None or last == -math.inf, f"CM fell to 0 at hpa {x}"
            last = -math.inf
            continue
        assert lh > -math.inf, f"healthy pdf 0 at hpa {x}"
        r = li - lh
        if last is not None and last > -math.inf:
            assert r >= last - 1e-12 * (1.0 + abs(lh) + abs(li)), f"log likelihood ratio fell to {r} at hpa {x}"
        last = r


def check_no_holes_at_most_prior(clf, fr: Frames) -> None:
    c = cm(clf, 0, fr)
    assert c <= clf.prior_infested + TOL, f"0 holes on {fr}: CM {c} above the prior {clf.prior_infested}"


def check_more_clean_bark_not_higher(clf, fr: Frames, extra: tuple[float, float]) -> None:
    before, after = cm(clf, 0, fr), cm(clf, 0, [*fr, extra])
    assert after <= before + TOL, f"0 holes: CM rose from {before} to {after} when {extra} was seen too"


def check_stray_hole(clf, fr: Frames) -> None:
    """One hole on at least FLOOR_AREA_M2 of bark: at most the prior, so never infested."""
    area = sum(a for a, _ in fr)
    if area < FLOOR_AREA_M2:
        fr = [(a * FLOOR_AREA_M2 / area, z) for a, z in fr]
    c = cm(clf, 1, fr)
    assert c <= clf.prior_infested + TOL, f"1 hole on {fr}: CM {c} above the prior {clf.prior_infested}"


def check_hard_light_not_higher(clf, holes: int, fr: Frames, k: int, z: float) -> None:
    k %= len(fr)
    a, z0 = fr[k]
    lit = [*fr[:k], (a, max(z0, z)), *fr[k + 1:]]
    before, after = cm(clf, holes, fr), cm(clf, holes, lit)
    assert after <= before + TOL, f"{holes} holes: CM rose from {before} to {after} with more shadow {lit}"


# ----------------------------------------------------------------------------- shipped calibration


def test_every_shipped_fit_loads():
    """The committed fits pass the load-time checks (floor, healthy shape, folded-normal
    monotonicity), or are refused with one line that says why."""
    for det, kind, clf in SHIPPED:
        if isinstance(clf, ConfigError):
            msg = str(clf)
            assert kind == "folded-normal" and "refused" in msg and "\n" not in msg, msg
        else:
            assert clf.name == kind, (det, kind)


@pytest.mark.parametrize("det, kind, clf", SHIPPED, ids=IDS)
@FAST
@given(fr=frames, extra=frame, holes=st.integers(0, 300), k=st.integers(0, 7), z=shadow, p=prior)
def test_shipped_calibration_cannot_invert(det, kind, clf, fr, extra, holes, k, z, p):
    clf = dataclasses.replace(_loaded(clf), prior_infested=p)
    check_monotone_in_holes(clf, fr, top=40)
    check_no_holes_at_most_prior(clf, fr)
    check_more_clean_bark_not_higher(clf, fr, extra)
    check_stray_hole(clf, fr)
    check_hard_light_not_higher(clf, holes, fr, k, z)


@pytest.mark.parametrize("det, kind, clf", SHIPPED, ids=IDS)
def test_shipped_calibration_on_a_grid(det, kind, clf):
    """The grid of the issue: counts 0-200, 0.05-8 m2 of bark, shadow 0-20 % on every frame."""
    clf = _loaded(clf)
    for area in (0.05, 0.2, 0.5, 1.0, 2.0, 4.0, 8.0):
        for z in (0.0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2):
            fr = [(area / 4, z)] * 4
            cms = [cm(clf, n, fr) for n in range(201)]
            assert all(b >= a - TOL for a, b in zip(cms, cms[1:])), (area, z)
            assert cms[0] <= clf.prior_infested + TOL, (area, z, cms[0])
            if area >= FLOOR_AREA_M2:
                assert cms[1] <= clf.prior_infested + TOL, (area, z, cms[1])


@pytest.mark.parametrize("det", DETECTORS)
def test_shipped_no_holes_in_hard_light_reads_as_in_soft_light(det):
    """The inversion of issue 13: 0 holes with 2-10 % shadow read infested (MSER CM 0.87-0.999)."""
    clf = _loaded(next(c for d, k, c in SHIPPED if d == det and k == "poisson-gamma"))
    soft = cm(clf, 0, [(0.5, 0.0)] * 4)
    for z in (0.02, 0.05, 0.1):
        assert cm(clf, 0, [(0.5, z)] * 4) == pytest.approx(soft, abs=1e-12)
    assert soft <= 0.2  # 2 m2 of clean bark: healthy


# ----------------------------------------------------------------------------- random plausible fits


@FAST
@given(clf=pg_fits(), fr=frames, extra=frame, holes=st.integers(0, 300), k=st.integers(0, 7), z=shadow)
def test_random_poisson_gamma_fits_cannot_invert(clf, fr, extra, holes, k, z):
    check_monotone_in_holes(clf, fr)
    check_no_holes_at_most_prior(clf, fr)
    check_more_clean_bark_not_higher(clf, fr, extra)
    check_stray_hole(clf, fr)
    check_hard_light_not_higher(clf, holes, fr, k, z)


@settings(max_examples=30, derandomize=True, deadline=None)
@given(clf=pg_fits(), fr=frames, n=st.integers(200, 1500))
def test_random_poisson_gamma_fits_monotone_at_many_holes(clf, fr, n):
    """Far out in N (a heavily infested tree): still never falling."""
    a, b = cm(clf, n, fr), cm(clf, n + 1, fr)
    assert b >= a - TOL


@settings(max_examples=200, derandomize=True, deadline=None)
@given(pair=fn_pairs(), fr=frames, extra=frame, p=prior)
def test_random_folded_normal_fits_are_accepted_only_where_they_cannot_invert(pair, fr, extra, p):
    h, i = pair
    problem = folded_normal_problem(h, i)
    if problem is not None:
        with pytest.raises(ValueError, match="folded-normal fits refused"):
            FoldedNormalClassifier(h, i, p)
        return
    clf = FoldedNormalClassifier(h, i, p)
    check_monotone_in_holes(clf, fr)
    check_no_holes_at_most_prior(clf, fr)
    check_more_clean_bark_not_higher(clf, fr, extra)
    check_stray_hole(clf, fr)
    check_folded_normal_monotone(clf, [0.0, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 1e4])


def test_a_folded_normal_fit_with_infested_trees_at_hpa_0_is_accepted():
    """Infested training trees with no hole counted put the infested start at 0: the shipped MSER
    healthy fit (c 0.0072) still passes, by the bound that uses c^2 y, and does not invert."""
    h, i = FoldedNormal(0.0072397892367013755, -1.67e-11, 2.488893111691741), FoldedNormal(0.0115, 0.0, 49.83)
    assert folded_normal_problem(h, i) is None
    clf = FoldedNormalClassifier(h, i)
    check_folded_normal_monotone(clf, [0.0, 1e-3, 0.1, 0.5, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4])
    assert clf(TreeEvidence("t", 1, 1, 0, 1.0, 0.0, (), "", None)).confidence <= 0.5


def test_a_folded_normal_pair_that_would_invert_is_refused():
    """A healthy pdf wider than the infested one: far out, CM would fall as holes grow."""
    h, i = FoldedNormal(0.0, 0.0, 30.0), FoldedNormal(0.0, 1.0, 10.0)
    assert "below the healthy scale" in (folded_normal_problem(h, i) or "")
    log_lr = [i.logpdf(x) - h.logpdf(x) for x in (20.0, 200.0)]  # what the check keeps out:
    assert log_lr[1] < log_lr[0]  # such a pair does invert
    with pytest.raises(ValueError, match="folded-normal fits refused"):
        FoldedNormalClassifier(h, i)


def test_a_fit_below_the_floor_is_one_stray_hole_from_infested():
    """Why the floor: without it (YOLOv7's 2026-12-13 healthy rate 0.0074/m2 against its
    infested fit of then), one counted false hole on 2 m2 of healthy bark read CM 0.57; with the
    fusion's 0.0023/m2, 0.82 = infested. At the floor it is the prior at most."""
    infested = GammaRate(0.7950039719029751, 0.02084111641337636)  # the fusion's fit of 2026-12-13
    floor = healthy_floor_per_m2(infested)
    fr = [(0.5, 0.0)] * 4
    below = PoissonGammaClassifier(GammaRate(5.0, 5.0 / 0.002349), infested)
    at = PoissonGammaClassifier(GammaRate(5.0, 5.0 / floor), infested)
    assert cm(below, 1, fr) > 0.8 >= 0.5 >= cm(at, 1, fr)
    assert cm(at, 1, fr) == pytest.approx(0.5, abs=0.02)  # the floor is the least rate that holds
    # true holes as rare as false ones (1e-4 per m2): the floor is far above the true rate, the fit refuses it
    assert healthy_floor_per_m2(GammaRate(5.0, 5.0 / 1e-4)) > 1000.0


def test_a_healthy_shape_below_one_is_refused():
    """An over-spread false-hole count (shape < 1) is log-convex: there, more holes can lower CM."""
    with pytest.raises(ValueError, match="below 1.0"):
        PoissonGammaClassifier(GammaRate(0.5, 20.0), GammaRate(2.0, 0.02))
    with pytest.raises(ValueError, match="sun gain"):
        PoissonGammaClassifier(GammaRate(1.0, 40.0), GammaRate(2.0, 0.02), sun_gain=-1.0)
