from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from runtime.errors import ConfigError
from runtime.records import FrameResult, Holes
from runtime.stages.diagnosis import (
    ClassifierConfig,
    FoldedNormal,
    FoldedNormalClassifier,
    GammaRate,
    PoissonGammaClassifier,
    diagnose,
    fits_to_plain,
    load_classifier,
)
from runtime.stages.tree import TreeEvidence, pool

# healthy bark: the detector's false positives, ~1 per m2; infested: ~40 detected holes per m2
HEALTHY = GammaRate(shape=2.0, rate_m2=2.0)
INFESTED = GammaRate(shape=3.0, rate_m2=3.0 / 40.0)
PG = PoissonGammaClassifier(HEALTHY, INFESTED)
FN = FoldedNormalClassifier(FoldedNormal(0.5, 0.0, 1.5), FoldedNormal(1.0, 10.0, 20.0))
CFG = ClassifierConfig()


def ev(holes: int, area: float, images: int = 4) -> TreeEvidence:
    return TreeEvidence("t", images, images, holes, area, holes / area if area > 0 else None, (), "mser", None)


@pytest.mark.parametrize("holes, area, state", [
    (0, 0.05, "unknown"),   # a glimpse of bark: no evidence either way
    (0, 2.0, "healthy"),    # lots of clean bark
    (1, 2.0, "healthy"),    # one false positive on a big healthy trunk is expected
    (2, 0.05, "infested"),  # 40 holes/m2 on a small patch
    (40, 1.0, "infested"),
    (3, 0.5, "unknown"),    # 6/m2: between the classes
])
def test_poisson_gamma_is_area_aware(holes, area, state):
    assert diagnose(ev(holes, area), PG, CFG).state == state


def test_folded_normal_cannot_tell_little_from_much_bark():
    small, large = diagnose(ev(0, 0.05), FN, CFG), diagnose(ev(0, 2.0), FN, CFG)
    assert small.confidence == pytest.approx(large.confidence)  # same hpa (0), same CM
    assert large.state == "healthy"
    # ... so the "enough evidence" gate must keep the glimpse from reading healthy
    assert small.state == "unknown"


def test_healthy_needs_usable_images_and_area():
    assert diagnose(ev(0, 2.0, images=0), PG, CFG).state == "unknown"
    # one usable frame (the others refused) does not clear a tree by default: a single frame's failure
    # (over-exposure, a smear) would read an infested tree healthy; the evidence is the same, only the call waits
    one, two = diagnose(ev(0, 2.0, images=1), PG, CFG), diagnose(ev(0, 2.0, images=2), PG, CFG)
    assert one.state == "unknown" and two.state == "healthy"
    assert one.confidence == pytest.approx(two.confidence) and one.confidence <= CFG.cm_healthy
    assert diagnose(ev(0, 2.0, images=1), PG, ClassifierConfig(min_images=1)).state == "healthy"
    assert diagnose(ev(40, 1.0, images=1), PG, CFG).state == "infested"  # an infested call needs no second frame
    assert diagnose(TreeEvidence("t", 0, 3, 0, 0.0, None, (), "mser", None), FN, CFG).state == "unknown"
    assert diagnose(ev(0, 2.0), PG, ClassifierConfig(min_area_m2=3.0)).state == "unknown"


def test_poisson_gamma_cm_stays_near_the_prior_on_little_bark():
    assert 0.3 < PG(ev(0, 0.005)).confidence < 0.5
    assert PG(ev(0, 2.0)).confidence < 0.01


def test_cm_monotone_in_holes_and_probabilities_are_likelihoods():
    cms = [PG(ev(n, 0.5)).confidence for n in range(0, 30)]
    assert all(b >= a for a, b in zip(cms, cms[1:]))
    v = PG(ev(0, 1.0))
    assert v.p_healthy == pytest.approx((2.0 / 3.0) ** 2)  # NB: (rate / (rate + A))^shape
    assert v.confidence == pytest.approx(v.p_infested / (v.p_infested + v.p_healthy))


def test_prior_shifts_the_posterior():
    lo = PoissonGammaClassifier(HEALTHY, INFESTED, prior_infested=0.1)(ev(3, 0.5)).confidence
    assert lo < PG(ev(3, 0.5)).confidence


def test_gamma_fit_recovers_rates_and_floors_a_perfect_detector():
    rng = np.random.default_rng(1)
    areas = rng.uniform(0.3, 1.5, 400)
    lam = rng.gamma(4.0, 25.0 / 4.0, 400)  # mean 25 holes/m2
    counts = rng.poisson(lam * areas)
    fit = GammaRate.fit(counts, areas)
    assert fit.mean_per_m2 == pytest.approx(25.0, rel=0.1)
    assert fit.shape == pytest.approx(4.0, rel=0.35)
    zero = GammaRate.fit(np.zeros(20), np.ones(20))  # never a false positive in training
    assert 0 < zero.mean_per_m2 < 0.1


def test_no_hard_light_term_without_false_holes_to_support_it():
    """Healthy training trees with no false hole at all (a precise detector) say nothing about
    hard light: the fit keeps gain 0 and a soft-light rate from its floor, instead of the largest
    gain, which would shrink that floor to ~0 and turn one false hole into an infested verdict."""
    from runtime.stages.diagnosis import fit_sun_gain

    rng = np.random.default_rng(4)
    frames = [[(float(rng.uniform(0.3, 0.8)), float(rng.choice([0.0, 0.02]))) for _ in range(4)] for _ in range(50)]
    fit, gain, _ = fit_sun_gain(np.zeros(50), frames)
    assert gain == 0.0 and 1e-3 < fit.mean_per_m2 < 0.1
    one = [1] + [0] * 49  # one false hole, in whatever light: still no evidence for a light term
    assert fit_sun_gain(np.array(one), frames)[1] == 0.0


def test_hard_light_term_is_fitted_with_its_cap_and_read_back(tmp_path):
    """Healthy trees whose false-positive rate is 40x higher on frames in hard light, whatever
    their shadow share (0.5-3 %): the fit finds a low cap (a switch, not a ramp) and a gain worth
    about that factor; the calibration file carries both to the onboard classifier."""
    from runtime.stages.diagnosis import fit_sun_gain

    rng = np.random.default_rng(3)
    counts, frames = [], []
    for _ in range(120):
        sunny = rng.random() < 0.5
        tz = [(float(rng.uniform(0.3, 0.8)), float(rng.uniform(0.005, 0.03)) if sunny else 0.0) for _ in range(4)]
        lam = rng.gamma(3.0, 0.05 / 3.0)  # mean 0.05 false holes per m2 in soft light
        counts.append(rng.poisson(lam * sum(a * (40.0 if z > 0 else 1.0) for a, z in tz)))
        frames.append(tz)
    fit, gain, cap = fit_sun_gain(counts, frames)
    assert cap <= 1.0 and 10.0 < np.exp(gain * cap) < 160.0
    # the grid's factors near 40 are 20 and 55: the soft rate takes up the difference
    assert 0.02 < fit.mean_per_m2 < 0.125 and fit.mean_per_m2 * np.exp(gain * cap) == pytest.approx(2.0, rel=0.35)
    flat, g0, _ = fit_sun_gain(counts, frames, gains=(0.0,))
    assert g0 == 0.0 and flat.mean_per_m2 > 5 * fit.mean_per_m2  # without the term the soft rate is inflated
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 1,
                                 "detectors": {"mser": fits_to_plain((FN.healthy, FN.infested), (fit, INFESTED),
                                                                     gain, cap)}}))
    pg = load_classifier(ClassifierConfig(calibration=f), "mser")
    assert (pg.sun_gain, pg.sun_cap_pct) == (gain, cap)
    sunny = TreeEvidence("t", 2, 2, 3, 1.0, 3.0, (), "mser", None, (0.5, 0.5), (0.02, 0.01))
    shade = TreeEvidence("t", 2, 2, 3, 1.0, 3.0, (), "mser", None, (0.5, 0.5), (0.0, 0.0))
    assert pg(sunny).confidence < pg(shade).confidence  # 3 holes in hard light are likelier false


def test_folded_normal_fit_and_degenerate_sample():
    rng = np.random.default_rng(2)
    x = np.abs(rng.normal(5.0, 2.0, 500))
    f = FoldedNormal.fit(x)
    assert np.exp(f.logpdf(5.0)) == pytest.approx(0.2, rel=0.2)
    z = FoldedNormal.fit(np.zeros(8))
    assert z.scale > 0 and np.isfinite(z.logpdf(0.0))


def test_pool_uses_usable_frames_only():
    def fr(fid, usable, n, a):
        return FrameResult(fid, "t", 0.0, usable, None if usable else "too dark", 1.0, 10, 10, a, n,
                           n / a if usable else None, Holes.empty(), "mser")
    e = pool("t", [fr("a", True, 2, 0.1), fr("b", True, 0, 0.3), fr("c", False, 0, 0.2)])
    assert (e.images, e.frames_total, e.holes_total) == (2, 3, 2)
    assert e.area_m2 == pytest.approx(0.4) and e.hpa_per_m2 == pytest.approx(5.0)
    assert e.frame_hpa_per_m2 == pytest.approx((20.0, 0.0))


def test_load_classifier_from_yaml_and_errors(tmp_path):
    f = tmp_path / "c.yaml"
    fits = fits_to_plain((FN.healthy, FN.infested), (HEALTHY, INFESTED))
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 1, "detectors": {"mser": fits}}))
    pg = load_classifier(ClassifierConfig(calibration=f), "mser")
    assert pg.name == "poisson-gamma" and pg(ev(0, 2.0)).confidence == pytest.approx(PG(ev(0, 2.0)).confidence)
    fn = load_classifier(ClassifierConfig(kind="folded-normal", calibration=f), "mser")
    assert fn.name == "folded-normal"
    with pytest.raises(ConfigError, match="detectors.yolov7: no fit for this detector \\(have: mser\\)"):
        load_classifier(ClassifierConfig(calibration=f), "yolov7")
    with pytest.raises(ConfigError, match="classifier calibration not found"):
        load_classifier(ClassifierConfig(calibration=tmp_path / "nope.yaml"), "mser")
    f.write_text("format: other\n")
    with pytest.raises(ConfigError, match="not a classifier calibration"):
        load_classifier(ClassifierConfig(calibration=f), "mser")
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 5, "detectors": {"mser": fits}}))
    with pytest.raises(ConfigError, match=f"{f}: classifier calibration version 5 is not one this barkscan reads"):
        load_classifier(ClassifierConfig(calibration=f), "mser")


@pytest.mark.parametrize("name", ["classifier_evidence.json", "evidence.yaml"])
def test_the_evidence_file_given_as_calibration_is_one_clear_error(tmp_path, name):
    f = tmp_path / name
    f.write_text('{"format": "barkscan-classifier-evidence", "version": 1, "detectors": {}}\n')
    with pytest.raises(ConfigError) as err:
        load_classifier(ClassifierConfig(calibration=f), "mser")
    assert str(err.value).startswith(f"{f}: this is a classifier's training evidence, not its calibration")


# --- the onboard closed forms agree with SciPy (which the runtime no longer imports in flight) ---
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=200, derandomize=True, deadline=None)
@given(x=st.floats(-5, 500), c=st.floats(0, 20), loc=st.floats(-5, 50), scale=st.floats(0.05, 100))
def test_foldnorm_logpdf_matches_scipy(x, c, loc, scale):
    from scipy import stats

    from runtime.stages.diagnosis import foldnorm_logpdf

    want = float(stats.foldnorm.logpdf(x, c, loc=loc, scale=scale))
    got = foldnorm_logpdf(x, c, loc, scale)
    if want == float("-inf"):  # outside the support, or SciPy's pdf underflowed (ours stays finite)
        assert got == float("-inf") or got < -700
    else:
        assert got == pytest.approx(want, rel=1e-9, abs=1e-9)


def test_runtime_diagnosis_does_not_import_scipy():
    import subprocess
    import sys

    code = "import sys, runtime.pipeline; print(any(m == 'scipy' or m.startswith('scipy.') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def _fits_file(tmp_path, edit=None, name="c.yaml"):
    """A calibration with the test fits for mser, after ``edit(data)``."""
    import copy

    data = {"format": "barkscan-classifier", "version": 2,
            "detectors": {"mser": copy.deepcopy(fits_to_plain((FN.healthy, FN.infested), (HEALTHY, INFESTED)))}}
    data["detectors"]["mser"]["min_hole_score"] = 0.5
    if edit is not None:
        edit(data)
    f = tmp_path / name
    f.write_text(yaml.safe_dump(data))
    return f


def _set(path: str, value):
    def edit(data):
        node = data
        *parents, leaf = path.split(".")
        for p in parents:
            node = node[p]
        node[leaf] = value
    return edit


def _drop(path: str):
    def edit(data):
        node = data
        *parents, leaf = path.split(".")
        for p in parents:
            node = node[p]
        del node[leaf]
    return edit


PG_AT, FN_AT = "detectors.mser.poisson-gamma", "detectors.mser.folded-normal"
# (case, edit of the file's data or raw bytes, kind, what the one line says after the file name)
BAD_CALIBRATIONS = [
    ("binary", bytes(range(256)) * 4, "poisson-gamma", "classifier calibration is not a text (UTF-8) file: byte 128"),
    ("latin-1 text", "format: barkscan-classifier # caf\xe9\n".encode("latin-1"), "poisson-gamma",
     "not a text (UTF-8) file"),
    ("control characters", b"format: barkscan-classifier\x00\x01\n", "poisson-gamma",
     "classifier calibration is not valid YAML"),
    ("bad YAML", b"detectors: [unclosed\n", "poisson-gamma", "classifier calibration is not valid YAML at line 2"),
    ("a list", b"- barkscan-classifier\n", "poisson-gamma", "not a classifier calibration"),
    ("a string", b"barkscan-classifier\n", "poisson-gamma", "not a classifier calibration"),
    ("empty", b"", "poisson-gamma", "not a classifier calibration"),
    ("detectors a list", _set("detectors", ["mser"]), "poisson-gamma", "detectors: expected a mapping"),
    ("no detector", _drop("detectors.mser"), "poisson-gamma", "detectors.mser: no fit for this detector (have: none)"),
    ("no kind", _drop(PG_AT), "poisson-gamma", f"{PG_AT}: missing; allowed kinds"),
    ("no class", _drop(f"{PG_AT}.healthy"), "poisson-gamma", f"{PG_AT}.healthy: missing"),
    ("no parameter", _drop(f"{PG_AT}.infested.rate_m2"), "poisson-gamma", f"{PG_AT}.infested.rate_m2: missing"),
    ("shape nan", _set(f"{PG_AT}.healthy.shape", math.nan), "poisson-gamma",
     f"{PG_AT}.healthy.shape: expected a finite number, got nan"),
    ("shape 0", _set(f"{PG_AT}.healthy.shape", 0.0), "poisson-gamma", f"{PG_AT}.healthy.shape: must be above 0"),
    ("shape negative", _set(f"{PG_AT}.infested.shape", -1.0), "poisson-gamma",
     f"{PG_AT}.infested.shape: must be above 0.0, got -1.0"),
    ("rate 0", _set(f"{PG_AT}.infested.rate_m2", 0), "poisson-gamma", f"{PG_AT}.infested.rate_m2: must be above 0"),
    ("rate text", _set(f"{PG_AT}.infested.rate_m2", "fast"), "poisson-gamma",
     f"{PG_AT}.infested.rate_m2: expected a number, got 'fast'"),
    ("rate huge integer", _set(f"{PG_AT}.infested.rate_m2", 10 ** 400), "poisson-gamma",
     f"{PG_AT}.infested.rate_m2: expected a finite number, got an integer of more than 60 digits"),
    ("sun gain negative", _set(f"{PG_AT}.sun_gain", -1.0), "poisson-gamma", f"{PG_AT}.sun_gain: -1.0 is below"),
    ("sun cap 0", _set(f"{PG_AT}.sun_cap_pct", 0.0), "poisson-gamma", f"{PG_AT}.sun_cap_pct: must be above 0"),
    ("healthy shape below 1", _set(f"{PG_AT}.healthy.shape", 0.5), "poisson-gamma",
     f"{PG_AT}.healthy.shape: 0.5 is below 1.0 (a false-hole count that spread lets P(infested) fall as holes grow)"),
    ("healthy below its floor", _set(f"{PG_AT}.healthy.rate_m2", 2.0 / 1e-5), "poisson-gamma",
     f"{PG_AT}.healthy: false-hole rate 1e-05/m2 is below its floor"),
    ("floor raised by hand", _set(f"{PG_AT}.healthy_floor_per_m2", 5.0), "poisson-gamma",
     f"{PG_AT}.healthy: false-hole rate 1/m2 is below its floor 5/m2 (one counted hole on 2 m2"),
    ("floor negative", _set(f"{PG_AT}.healthy_floor_per_m2", -1.0), "poisson-gamma",
     f"{PG_AT}.healthy_floor_per_m2: -1.0 is below the minimum 0"),
    ("folded normal refused when fitted", _set(FN_AT, {"refused": "the infested scale 1 is below ..."}),
     "folded-normal", f"{FN_AT}: refused when fitted (the infested scale 1 is below ...); use classifier.kind "
                      f"poisson-gamma"),
    ("folded normal that would invert", _set(f"{FN_AT}.healthy.scale", 30.0), "folded-normal",
     f"{FN_AT}: refused: the infested scale 20 is below the healthy scale 30"),
    ("folded normal healthy starts above 0", _set(f"{FN_AT}.healthy.loc", 0.5), "folded-normal",
     f"{FN_AT}: refused: the healthy fit starts at hpa 0.5 > 0"),
    ("min score above 1", _set("detectors.mser.min_hole_score", 2.0), "poisson-gamma",
     "detectors.mser.min_hole_score: 2.0 is above the maximum 1"),
    ("scale 0", _set(f"{FN_AT}.healthy.scale", 0.0), "folded-normal", f"{FN_AT}.healthy.scale: must be above 0"),
    ("scale inf", _set(f"{FN_AT}.infested.scale", math.inf), "folded-normal",
     f"{FN_AT}.infested.scale: expected a finite number, got inf"),
    ("c negative", _set(f"{FN_AT}.healthy.c", -0.5), "folded-normal",
     f"{FN_AT}.healthy.c: -0.5 is below the minimum 0"),
    ("loc nan", _set(f"{FN_AT}.healthy.loc", math.nan), "folded-normal",
     f"{FN_AT}.healthy.loc: expected a finite number, got nan"),
]


@pytest.mark.parametrize("case, bad, kind, says", BAD_CALIBRATIONS, ids=[c[0] for c in BAD_CALIBRATIONS])
def test_a_bad_calibration_is_one_line_naming_file_and_key(tmp_path, case, bad, kind, says):
    if isinstance(bad, bytes):
        f = tmp_path / "c.yaml"
        f.write_bytes(bad)
    else:
        f = _fits_file(tmp_path, bad)
    with pytest.raises(ConfigError) as err:
        load_classifier(ClassifierConfig(kind=kind, calibration=f), "mser")
    msg = str(err.value)
    assert msg.startswith(f"{f}: ") and says in msg and "\n" not in msg, msg


def test_a_good_calibration_and_a_json_one_still_load(tmp_path):
    import json

    f = _fits_file(tmp_path)
    assert load_classifier(ClassifierConfig(calibration=f), "mser").min_hole_score == 0.5
    j = tmp_path / "c.json"
    j.write_text(json.dumps(yaml.safe_load(f.read_text())))
    assert load_classifier(ClassifierConfig(kind="folded-normal", calibration=j), "mser").name == "folded-normal"
    j.write_text("{not json")
    with pytest.raises(ConfigError, match=r"c\.json: classifier calibration unreadable \(Expecting property name"):
        load_classifier(ClassifierConfig(calibration=j), "mser")


def test_the_shipped_calibration_loads_for_every_detector_and_kind(project_root):
    """Every detector's poisson-gamma fit (the default) loads; a folded-normal fit loads or was refused
    when fitted, and asking for a refused one is one ConfigError naming why and what to use (the
    default YOLOv7 block's, since the 2026-12-25 refit: one stray hole on 2 m2 would flip a healthy tree)."""
    cal = project_root / "calib" / "classifier.yaml"
    for det in ("mser", "yolov7", "fusion"):
        load_classifier(ClassifierConfig(kind="poisson-gamma", calibration=cal), det)
        fitted = yaml.safe_load(cal.read_text())["detectors"][det]["folded-normal"]
        if "refused" in fitted:
            with pytest.raises(ConfigError, match=f"detectors.{det}.folded-normal: refused when fitted.*poisson-gamma"):
                load_classifier(ClassifierConfig(kind="folded-normal", calibration=cal), det)
        else:
            load_classifier(ClassifierConfig(kind="folded-normal", calibration=cal), det)
    for det in ("mser", "fusion"):  # the thesis model stays available with these
        assert "refused" not in yaml.safe_load(cal.read_text())["detectors"][det]["folded-normal"], det


# --- the model: false holes (with their hard light) in both classes, the floor, the fits ---


def test_recurrence_matches_the_closed_form():
    for g in (HEALTHY, INFESTED, GammaRate(0.3, 0.01), GammaRate(5.0, 700.0)):
        for area in (0.0, 0.01, 1.0, 7.5):
            upto = g.logpmf_upto(120, area)
            want = [g.logpmf(k, area) for k in range(121)]
            assert np.allclose(upto, want, rtol=1e-10, atol=1e-9, equal_nan=False), (g, area)


def test_infested_likelihood_is_the_false_and_true_holes_convolved():
    """P(N | infested) = sum_k P(k false | exposure) P(N - k true | area), checked by simulation."""
    rng = np.random.default_rng(5)
    healthy, true = GammaRate(2.0, 2.0 / 3.0), GammaRate(1.5, 1.5 / 4.0)  # 3 false, 4 true holes/m2
    clf = PoissonGammaClassifier(healthy, true, sun_gain=1.0, sun_cap_pct=2.0)
    exposure = 0.5 + 0.5 * math.exp(2.0)  # two frames of 0.5 m2, the second in hard light (2 % shadow)
    m = 400_000
    n = rng.poisson(rng.gamma(2.0, 3.0 / 2.0, m) * exposure) + rng.poisson(rng.gamma(1.5, 4.0 / 1.5, m) * 1.0)
    for k in (0, 3, 10, 25):
        v = clf(TreeEvidence("t", 2, 2, k, 1.0, float(k), (), "mser", None, (0.5, 0.5), (0.0, 0.02)))
        assert v.p_infested == pytest.approx(np.mean(n == k), rel=0.05, abs=2e-4), k
        assert v.p_healthy == pytest.approx(math.exp(healthy.logpmf(k, exposure)), rel=1e-9)
    assert exposure == pytest.approx(TreeEvidence("t", 2, 2, 0, 1.0, 0.0, (), "", None, (0.5, 0.5),
                                                  (0.0, 0.02)).exposure_m2(1.0, 2.0))


def test_true_rate_fit_does_not_count_the_false_holes_of_sunlit_infested_trees():
    """Infested trees in hard light hold many false holes too: a plain fit of their counts takes
    them for true holes, the fit given the false-hole class does not."""
    from runtime.stages.diagnosis import fit_true_rate

    rng = np.random.default_rng(6)
    false = GammaRate(5.0, 5.0 / 0.05)  # 0.05/m2 in soft light, x 400 in hard light: 20/m2
    counts, areas, exposures = [], [], []
    for _ in range(300):
        area = float(rng.uniform(0.5, 3.0))
        sunny = rng.random() < 0.5
        exposure = area * (400.0 if sunny else 1.0)
        lam_false, lam_true = rng.gamma(5.0, 0.05 / 5.0) * exposure, rng.gamma(2.0, 10.0 / 2.0) * area
        counts.append(rng.poisson(lam_false) + rng.poisson(lam_true))
        areas.append(area)
        exposures.append(exposure)
    fit = fit_true_rate(counts, areas, exposures, false)
    assert fit.mean_per_m2 == pytest.approx(10.0, rel=0.15)
    assert fit.shape == pytest.approx(2.0, rel=0.35)
    assert GammaRate.fit(np.array(counts), np.array(areas)).mean_per_m2 > 18.0  # the plain fit: ~10 + 10


def test_the_fit_applies_the_floor_and_its_result_loads(tmp_path):
    """A detector that never finds a false hole on the healthy training trees: the healthy rate is
    lifted to the floor of the infested fit, so that the fits load and one hole on 2 m2 stays at
    or below the prior."""
    from runtime.stages.diagnosis import FLOOR_AREA_M2, fit_poisson_gamma, healthy_floor_per_m2

    rng = np.random.default_rng(7)
    hf = [[(float(rng.uniform(0.3, 0.8)), 0.0) for _ in range(4)] for _ in range(200)]  # 400 m2: pseudo 0.00125/m2
    inf = [[(float(rng.uniform(0.3, 0.8)), 0.0) for _ in range(4)] for _ in range(50)]
    ic = [int(rng.poisson(rng.gamma(0.8, 40.0 / 0.8) * sum(a for a, _ in tz))) for tz in inf]
    pg = fit_poisson_gamma([0] * 200, hf, ic, inf)
    assert pg.healthy_floor_per_m2 == pytest.approx(healthy_floor_per_m2(pg.infested))
    assert pg.healthy.mean_per_m2 == pytest.approx(pg.healthy_floor_per_m2, rel=1e-4)  # the floor binds
    assert pg.healthy.shape >= 1.0 and pg.sun_gain == 0.0
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump({"format": "barkscan-classifier", "version": 3, "detectors": {"mser": fits_to_plain(
        (FN.healthy, FN.infested), (pg.healthy, pg.infested), pg.sun_gain, pg.sun_cap_pct)}}))
    clf = load_classifier(ClassifierConfig(calibration=f), "mser")
    one = TreeEvidence("t", 4, 4, 1, FLOOR_AREA_M2, 0.5, (), "mser", None, (0.5,) * 4, (0.0,) * 4)
    assert clf(one).confidence <= 0.5 + 1e-9
    unfloored = PoissonGammaClassifier(GammaRate(pg.healthy.shape, pg.healthy.shape / 0.00125), pg.infested)
    assert unfloored(one).confidence > 0.5  # what the floor prevents


def test_folded_normal_fit_is_refused_where_it_would_invert():
    from runtime.stages.diagnosis import fit_folded_normal

    rng = np.random.default_rng(8)
    ok = fit_folded_normal(np.abs(rng.normal(0.0, 0.3, 50)), np.abs(rng.normal(30.0, 20.0, 50)))
    assert isinstance(ok, tuple)
    # healthy trees spread wider than infested ones: far out in hpa CM would fall
    bad = fit_folded_normal(np.abs(rng.normal(0.0, 40.0, 50)), rng.normal(8.0, 1.0, 50))
    assert isinstance(bad, str) and "below the healthy scale" in bad
    plain = fits_to_plain(bad, (HEALTHY, INFESTED))
    assert plain["folded-normal"] == {"refused": bad}
