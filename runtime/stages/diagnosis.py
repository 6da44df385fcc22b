"""Tree classifiers: the evidence of one tree (holes, bark area) -> P(infested), CM, state.

Two models, both fitted by ``calib/fit_classifier.py`` from labelled trees and stored in one
small YAML (``calib/classifier.yaml``, the fits only: the training trees and held-out scores they
came from are in an evidence file beside it, which the service never reads), one fit per hole
detector:

* ``folded-normal`` (thesis ch. 5): folded-normal pdfs fitted to the holes-per-area (hpa) of
  healthy and of infested training trees; p_h, p_i are the pdfs at the tree's hpa and
  CM = p_i / (p_i + p_h). It ignores how much bark was seen: 0 holes on 0.05 m2 and on 2 m2 give
  the same hpa (0) and the same CM.
* ``poisson-gamma`` (default): the tree's pooled hole count N on bark area A is Poisson(lambda*A);
  the rate lambda (holes/m2, true holes times recall plus the detector's false positives on
  bark) varies between trees of a class as Gamma(shape, rate). The marginal of N is negative
  binomial, p_c = P(N | A, class c); CM = P(infested | N, A) by Bayes with ``prior_infested``.
  Little bark seen gives likelihoods close to each other, so CM stays near the prior: unknown.
  The healthy class' rate *is* the detector's false-positive rate on healthy bark, so a stray
  detection on a large healthy trunk is expected and does not flip the verdict; that rate grows
  with hard light (direct sun, the thesis' failure case) as exp(sun_gain * min(shadow%, sun_cap_pct))
  per frame, the frame's shadow share measured by the quality stage, with sun_gain (0 = none) and
  the cap fitted. The cap matters: the shadow share of a sunlit frame (0.5-3 %) says little about
  how many false holes it holds, so a low cap (hard light or not) beats an exponential ramp.

State: infested if CM >= cm_infested; healthy if CM <= cm_healthy and the tree has at least
``min_images`` usable frames and ``min_area_m2`` of bark; otherwise unknown.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol

import numpy as np
import yaml

from runtime.errors import ConfigError
from runtime.records import TreeDiagnosis
from runtime.stages.tree import SHADOW_CAP_PCT, TreeEvidence, sun_exposure_m2

CALIBRATION_FORMAT = "barkscan-classifier"
# 1: each detector's fits with its training trees and evaluation inline; 2: the fits alone
CALIBRATION_VERSIONS = (1, 2)
EVIDENCE_FORMAT = "barkscan-classifier-evidence"  # the fits' training evidence (calib/, offline/), never loaded here
ClassifierKind = Literal["poisson-gamma", "folded-normal"]
KINDS: tuple[ClassifierKind, ...] = ("poisson-gamma", "folded-normal")


@dataclass(frozen=True)
class ClassifierConfig:
    kind: ClassifierKind = "poisson-gamma"
    calibration: Path = Path("calib/classifier.yaml")
    cm_infested: float = field(default=0.8, metadata={"min": 0.5, "max": 1.0})
    cm_healthy: float = field(default=0.2, metadata={"min": 0.0, "max": 0.5})
    prior_infested: float = field(default=0.5, metadata={"min": 1e-6, "max": 1 - 1e-6})
    min_images: int = field(default=1, metadata={"min": 0, "max": 10000})  # usable frames needed to call a tree healthy
    min_area_m2: float = field(default=0.1, metadata={"min": 0.0, "max": 1000.0})  # bark needed to call a tree healthy
    # holes count as evidence from this detector score on; None = the calibration's fitted value
    min_hole_score: float | None = field(default=None, metadata={"min": 0.0, "max": 1.0})

    def __post_init__(self) -> None:
        if not self.cm_healthy < self.cm_infested:
            raise ValueError(f"cm_healthy ({self.cm_healthy}) must be below cm_infested ({self.cm_infested}): "
                             f"a confidence cannot call a tree both healthy and infested")


@dataclass(frozen=True)
class Verdict:
    p_healthy: float
    p_infested: float
    confidence: float


class Classifier(Protocol):
    @property
    def name(self) -> str: ...

    @property
    def min_hole_score(self) -> float: ...  # detections below this score are not counted as holes

    def __call__(self, ev: TreeEvidence) -> Verdict: ...


# The onboard evaluation uses closed forms from ``math`` only; SciPy (~70 MiB RSS and most of
# the runtime's import time) is imported lazily by the fits, which run in calib/, not in flight.
_LOG_SQRT_2PI = 0.5 * math.log(2.0 * math.pi)


def _expit(x: float) -> float:
    if x >= 0:
        return 1.0 / (1.0 + math.exp(-x))
    e = math.exp(x)
    return e / (1.0 + e)


def foldnorm_logpdf(x: float, c: float, loc: float, scale: float) -> float:
    """log pdf of scipy.stats.foldnorm(c, loc, scale) at x: (phi(y-c) + phi(y+c)) / scale, y >= 0."""
    y = (x - loc) / scale
    if y < 0:
        return -math.inf
    a, b = -0.5 * (y - c) ** 2, -0.5 * (y + c) ** 2
    hi = max(a, b)
    return hi + math.log(math.exp(a - hi) + math.exp(b - hi)) - _LOG_SQRT_2PI - math.log(scale)


def _posterior(log_h: float, log_i: float, prior_infested: float) -> float:
    a = log_i + math.log(prior_infested)
    b = log_h + math.log(1.0 - prior_infested)
    if a == -math.inf and b == -math.inf:
        return prior_infested
    if a == -math.inf or b == math.inf:
        return 0.0
    if b == -math.inf or a == math.inf:
        return 1.0
    return _expit(a - b)


@dataclass(frozen=True)
class FoldedNormal:
    """scipy.stats.foldnorm(c, loc, scale) of a class' hpa."""

    c: float
    loc: float
    scale: float

    def logpdf(self, hpa: float) -> float:
        return foldnorm_logpdf(float(hpa), self.c, self.loc, self.scale)

    @classmethod
    def fit(cls, hpa: np.ndarray, min_scale: float = 0.05) -> "FoldedNormal":
        """Maximum-likelihood fit; degenerate samples (all equal, e.g. every healthy tree at 0)
        get a folded normal at their value with ``min_scale`` spread."""
        x = np.asarray(hpa, float)
        if x.size == 0:
            raise ValueError("no trees to fit")
        if x.size < 3 or np.ptp(x) < 1e-9:
            return cls(0.0, float(x.min()) if x.size else 0.0, max(min_scale, float(x.std())))
        from scipy import stats

        c, loc, scale = stats.foldnorm.fit(x)
        return cls(float(c), float(loc), max(min_scale, float(scale)))


@dataclass(frozen=True)
class GammaRate:
    """Gamma(shape, rate) over a class' hole rate lambda in holes/m2 (mean shape/rate)."""

    shape: float
    rate_m2: float  # Gamma rate parameter, in m2 (1 / (holes/m2))

    @property
    def mean_per_m2(self) -> float:
        return self.shape / self.rate_m2

    def logpmf(self, n: int, area_m2: float) -> float:
        """log P(N=n | area) of the negative-binomial marginal."""
        a, b = self.shape, self.rate_m2
        if area_m2 <= 0:
            return 0.0 if n == 0 else -math.inf
        return float(math.lgamma(n + a) - math.lgamma(a) - math.lgamma(n + 1)
                     + a * (math.log(b) - math.log(b + area_m2)) + n * (math.log(area_m2) - math.log(b + area_m2)))

    @classmethod
    def fit(cls, counts: np.ndarray, areas: np.ndarray, pseudo_holes: float = 0.5, max_shape: float = 5.0,
            floor_area_m2: float | None = None) -> "GammaRate":
        """Maximum likelihood over trees (count, area), with ``pseudo_holes`` spread over the
        class' total area (``floor_area_m2``, default the sum of ``areas``) as a floor, so that a
        class never seen with a hole (a perfect detector on healthy bark) still allows a small
        false-positive rate instead of rate 0. The shape is
        capped at ``max_shape`` (rates vary by at least ~1/sqrt(20) = 22 % between trees): a few
        training trees that happen to agree must not make the model certain."""
        from scipy import optimize, special

        n = np.asarray(counts, float)
        a = np.asarray(areas, float)
        keep = a > 0
        n, a = n[keep], a[keep]
        if n.size == 0:
            raise ValueError("no trees with bark area to fit")
        n_fit = np.append(n, pseudo_holes)
        a_fit = np.append(a, a.sum() if floor_area_m2 is None else max(float(floor_area_m2), 1e-9))

        lo, hi = math.log(0.05), math.log(max_shape)

        def nll(theta: np.ndarray) -> tuple[float, np.ndarray]:
            sh, rt = math.exp(min(max(theta[0], lo), hi)), math.exp(min(max(theta[1], -25.0), 25.0))
            lb, lba = np.log(rt), np.log(rt + a_fit)
            ll = (special.gammaln(n_fit + sh) - special.gammaln(sh) - special.gammaln(n_fit + 1)
                  + sh * (lb - lba) + n_fit * (np.log(a_fit) - lba))
            d_sh = special.digamma(n_fit + sh) - special.digamma(sh) + lb - lba
            d_rt = sh / rt - (sh + n_fit) / (rt + a_fit)
            inside = lo < theta[0] < hi
            return -float(ll.sum()), -np.array([sh * d_sh.sum() if inside else 0.0, rt * d_rt.sum()])

        mean = max(n_fit.sum() / a_fit.sum(), 1e-6)
        rates = n_fit / a_fit
        excess = float(np.var(rates) - mean * np.mean(1.0 / a_fit))  # between-tree variance of the rate
        sh0 = min(max_shape, max(0.1, mean * mean / excess)) if excess > 0 else max_shape
        best = None
        for start in (sh0, 1.0):  # BFGS in log parameters; the shape is clipped to [0.05, max_shape]
            res = optimize.minimize(nll, x0=np.log([start, start / mean]), jac=True, method="BFGS")
            if best is None or res.fun < best.fun:
                best = res
        assert best is not None  # two starts were tried
        sh = math.exp(min(max(best.x[0], lo), hi))
        rt = math.exp(min(max(best.x[1], -25.0), 25.0))
        return cls(float(sh), float(rt))


@dataclass(frozen=True)
class FoldedNormalClassifier:
    healthy: FoldedNormal
    infested: FoldedNormal
    prior_infested: float = 0.5
    min_hole_score: float = 0.0
    name: str = "folded-normal"

    def __call__(self, ev: TreeEvidence) -> Verdict:
        if ev.hpa_per_m2 is None:
            return Verdict(0.0, 0.0, self.prior_infested)
        lh, li = self.healthy.logpdf(ev.hpa_per_m2), self.infested.logpdf(ev.hpa_per_m2)
        return Verdict(math.exp(lh), math.exp(li), _posterior(lh, li, self.prior_infested))


SUN_GAINS = (0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
SUN_CAPS_PCT = (0.5, 1.0, 2.0, 3.0)
SUN_TERM_PENALTY = 2.0  # log-likelihood a hard-light term must earn: AIC's 1 per parameter (gain, cap)


def fit_sun_gain(counts: Sequence[float] | np.ndarray, trees_area_shadow: Sequence[Sequence[tuple[float, float]]],
                 gains: Sequence[float] = SUN_GAINS,
                 caps: Sequence[float] = SUN_CAPS_PCT) -> tuple[GammaRate, float, float]:
    """Healthy class with a hard-light term: its false-positive rate on a frame is
    lambda * exp(gain * min(shadow%, cap)), so the tree's count is NB over the sun-weighted area.
    (gain, cap) is the grid point of largest likelihood, less ``SUN_TERM_PENALTY`` for a non-zero
    gain (AIC: a light term must earn its two parameters; one false hole in the sun does not). The
    fit's pseudo-count floor is spread over the trees' plain bark area, not the sun-weighted
    exposure: over the exposure a large gain shrinks the floor, and healthy trees with no false
    hole at all would pick the largest gain and a soft-light rate of ~0, so that one false hole
    onboard reads infested. Returns (fit, gain, cap)."""
    counts = np.asarray(counts, float)
    bark_m2 = sum(sun_exposure_m2(tz, 0.0) for tz in trees_area_shadow)
    best = None
    for g in gains:
        for cap in caps[:1] if g == 0.0 else caps:
            exp_area = np.array([sun_exposure_m2(tz, g, cap) for tz in trees_area_shadow])
            fit = GammaRate.fit(counts, exp_area, floor_area_m2=bark_m2)
            ll = sum(fit.logpmf(int(n), float(e)) for n, e in zip(counts, exp_area))
            score = ll - (SUN_TERM_PENALTY if g != 0.0 else 0.0)
            if best is None or score > best[0] + 1e-9:
                best = (score, fit, g, cap)
    assert best is not None, "no sun gain to try"
    return best[1], float(best[2]), float(best[3])


@dataclass(frozen=True)
class PoissonGammaClassifier:
    healthy: GammaRate
    infested: GammaRate
    prior_infested: float = 0.5
    min_hole_score: float = 0.0
    sun_gain: float = 0.0  # healthy false positives grow as exp(sun_gain * min(shadow%, cap)) in hard light
    sun_cap_pct: float = SHADOW_CAP_PCT
    name: str = "poisson-gamma"

    def __call__(self, ev: TreeEvidence) -> Verdict:
        lh = self.healthy.logpmf(ev.holes_total, ev.exposure_m2(self.sun_gain, self.sun_cap_pct))
        li = self.infested.logpmf(ev.holes_total, ev.area_m2)
        return Verdict(math.exp(lh), math.exp(li), _posterior(lh, li, self.prior_infested))


def state_of(cm: float, ev: TreeEvidence, cfg: ClassifierConfig) -> str:
    if cm >= cfg.cm_infested:
        return "infested"
    if cm <= cfg.cm_healthy and ev.images >= max(1, cfg.min_images) and ev.area_m2 >= cfg.min_area_m2:
        return "healthy"
    return "unknown"


def diagnose(ev: TreeEvidence, classifier: Classifier, cfg: ClassifierConfig) -> TreeDiagnosis:
    v = classifier(ev)
    return TreeDiagnosis(
        tree_id=ev.tree_id,
        images=ev.images,
        frames_total=ev.frames_total,
        holes_total=ev.holes_total,
        area_m2=ev.area_m2,
        hpa_per_m2=ev.hpa_per_m2,
        p_healthy=v.p_healthy,
        p_infested=v.p_infested,
        confidence=v.confidence,
        state=state_of(v.confidence, ev, cfg),  # type: ignore[arg-type]
        classifier=classifier.name,
        detector=ev.detector,
        position=ev.position,
    )


# ----------------------------------------------------------------------------- calibration file


def fits_to_plain(folded: tuple[FoldedNormal, FoldedNormal], gamma: tuple[GammaRate, GammaRate],
                  sun_gain: float = 0.0, sun_cap_pct: float = SHADOW_CAP_PCT) -> dict:
    h, i = folded
    gh, gi = gamma
    return {
        "folded-normal": {"healthy": {"c": h.c, "loc": h.loc, "scale": h.scale},
                          "infested": {"c": i.c, "loc": i.loc, "scale": i.scale}},
        "poisson-gamma": {"healthy": {"shape": gh.shape, "rate_m2": gh.rate_m2, "mean_per_m2": gh.mean_per_m2},
                          "infested": {"shape": gi.shape, "rate_m2": gi.rate_m2, "mean_per_m2": gi.mean_per_m2},
                          "sun_gain": sun_gain, "sun_cap_pct": sun_cap_pct},
    }


def _num(d: Any, key: str, where: str, lo: float | None = None, above: float | None = None,
         hi: float | None = None) -> float:
    """``d[key]`` as a finite float within the bounds (``lo``, ``hi`` inclusive, ``above``
    exclusive); ConfigError naming ``where.key`` otherwise."""
    if d is None:
        raise ConfigError(f"{where}: missing")
    if not isinstance(d, dict):
        raise ConfigError(f"{where}: expected a mapping with {key!r}, got {_short(d)}")
    if key not in d:
        raise ConfigError(f"{where}.{key}: missing")
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ConfigError(f"{where}.{key}: expected a number, got {_short(v)}")
    try:
        x = float(v)
    except OverflowError:  # an integer beyond any float
        x = math.inf
    if not math.isfinite(x):
        raise ConfigError(f"{where}.{key}: expected a finite number, got {_short(v)}")
    if lo is not None and x < lo:
        raise ConfigError(f"{where}.{key}: {x!r} is below the minimum {lo}")
    if above is not None and not x > above:
        raise ConfigError(f"{where}.{key}: must be above {above}, got {x!r}")
    if hi is not None and x > hi:
        raise ConfigError(f"{where}.{key}: {x!r} is above the maximum {hi}")
    return x


def _short(value: Any, limit: int = 60) -> str:
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10 ** limit:
        return f"an integer of more than {limit} digits"
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _read_calibration(path: str) -> Any:
    """The parsed calibration file (JSON by its suffix, else YAML); ConfigError in one line."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError as err:
        raise ConfigError(f"{path}: classifier calibration not found (fit one: barkscan calib classifier)") from err
    except UnicodeDecodeError as err:
        raise ConfigError(f"{path}: classifier calibration is not a text (UTF-8) file: byte {err.start} "
                          f"cannot be decoded") from err
    except OSError as err:
        raise ConfigError(f"{path}: classifier calibration unreadable ({err.strerror or err})") from err
    try:
        return json.loads(text) if path.endswith(".json") else yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or getattr(err, "reason", None)
        why = f" ({' '.join(str(problem).split())})" if problem else ""
        raise ConfigError(f"{path}: classifier calibration is not valid YAML{at}{why}") from err
    except RecursionError as err:
        raise ConfigError(f"{path}: classifier calibration is not valid YAML (nested too deep)") from err
    except ValueError as err:  # JSON syntax, or an integer of thousands of digits
        raise ConfigError(f"{path}: classifier calibration unreadable ({' '.join(str(err).split())})") from err


def load_classifier(cfg: ClassifierConfig, detector: str) -> Classifier:
    """The configured classifier with its fit for ``detector`` from ``cfg.calibration``. Every
    problem of the file (unreadable, not a calibration, no fit for the detector, a fit parameter
    missing, not finite or outside its domain) is one ConfigError line naming the file and key."""
    path = os.fspath(cfg.calibration)
    data = _read_calibration(path)
    if isinstance(data, dict) and data.get("format") == EVIDENCE_FORMAT:
        raise ConfigError(f"{path}: this is a classifier's training evidence, not its calibration; "
                          f"classifier.calibration names the fits file (e.g. calib/classifier.yaml)")
    if not isinstance(data, dict) or data.get("format") != CALIBRATION_FORMAT:
        raise ConfigError(f"{path}: not a classifier calibration (format must be {CALIBRATION_FORMAT!r})")
    if data.get("version", 1) not in CALIBRATION_VERSIONS:
        raise ConfigError(f"{path}: classifier calibration version {data.get('version')!r} is not one this "
                          f"barkscan reads ({', '.join(map(str, CALIBRATION_VERSIONS))})")
    detectors = data.get("detectors") or {}
    if not isinstance(detectors, dict):
        raise ConfigError(f"{path}: detectors: expected a mapping of detector name to fits, got {_short(detectors)}")
    fits = detectors.get(detector)
    if not isinstance(fits, dict):
        have = ", ".join(sorted(map(str, detectors))) or "none"
        raise ConfigError(f"{path}: detectors.{detector}: no fit for this detector (have: {have}); "
                          f"fit one with barkscan calib classifier --detector {detector}")
    where = f"{path}: detectors.{detector}.{cfg.kind}"
    model = fits.get(cfg.kind)
    if not isinstance(model, dict):
        raise ConfigError(f"{where}: missing; allowed kinds: {', '.join(KINDS)}")
    score = cfg.min_hole_score
    if score is None:
        score = (_num(fits, "min_hole_score", f"{path}: detectors.{detector}", lo=0.0, hi=1.0)
                 if "min_hole_score" in fits else 0.0)
    if cfg.kind == "folded-normal":  # scipy.stats.foldnorm's domain: c >= 0, scale > 0
        fh, fi = (FoldedNormal(_num(model.get(k), "c", f"{where}.{k}", lo=0.0),
                               _num(model.get(k), "loc", f"{where}.{k}"),
                               _num(model.get(k), "scale", f"{where}.{k}", above=0.0)) for k in ("healthy", "infested"))
        return FoldedNormalClassifier(fh, fi, cfg.prior_infested, score)
    h, i = (GammaRate(_num(model.get(k), "shape", f"{where}.{k}", above=0.0),  # a Gamma needs shape, rate > 0
                      _num(model.get(k), "rate_m2", f"{where}.{k}", above=0.0)) for k in ("healthy", "infested"))
    gain = _num(model, "sun_gain", where, lo=0.0) if "sun_gain" in model else 0.0
    cap = _num(model, "sun_cap_pct", where, above=0.0) if "sun_cap_pct" in model else SHADOW_CAP_PCT
    return PoissonGammaClassifier(h, i, cfg.prior_infested, score, gain, cap)
