"""Tree classifiers: the evidence of one tree (holes, bark area, hard light) -> P(infested), CM, state.

Two models, both fitted by ``calib/fit_classifier.py`` from labelled trees and stored in one
small YAML (``calib/classifier.yaml``, the fits only: the training trees and held-out scores they
came from are in an evidence file beside it, which the service never reads), one fit per hole
detector:

* ``poisson-gamma`` (default). The tree's pooled hole count N on bark area A is the sum of two
  Poisson counts: the detector's **false holes**, which every tree has, healthy or infested, and
  the **true holes** it finds, which only an infested tree has.

  - False holes come at a rate lambda per m2 of bark in soft light that varies between trees as
    Gamma(shape >= 1, rate) (the ``healthy`` fit: on a healthy tree the false holes are all there
    is). Hard light (direct sun, the thesis' failure case) raises that rate on every tree: a frame
    of area A_f and shadow share z_f counts A_f * exp(sun_gain * min(100 z_f, sun_cap_pct)) of
    bark, so the false holes see the exposure E = A + hard-light excess >= A
    (``TreeEvidence.exposure_m2``; sun_gain 0 = no light term). The cap matters: the shadow share
    of a sunlit frame (0.5-3 %) says little about how many false holes it holds.
  - True holes come at a rate mu per m2 of (plain) bark area, Gamma(shape, rate) between infested
    trees (the ``infested`` fit).

  With f(k) = P(k false holes | E) and t(j) = P(j true holes | A), both negative binomial:
  P(N | healthy) = f(N) and P(N | infested) = sum_k f(k) t(N - k); CM = P(infested | N, A, E) by
  Bayes with ``prior_infested``. What follows holds for every fit and every tree, by the model's
  form, not by clamping (``tests/runtime/stages/test_diagnosis_properties.py`` checks it on every
  shipped calibration and on random fits):

  - N = 0: P(0 | infested) = f(0) t(0) <= f(0), so CM <= prior whatever the light; the light
    term cancels, and more bark seen without a hole only lowers CM (t(0) falls with A).
  - CM never falls as N grows: f is log-concave when its shape is >= 1 (refused otherwise), and
    then sum_k t(N - k) f(k) / f(N) is non-decreasing in N.
  - More hard light at the same N never raises CM: f(k) / f(N), k < N, falls as E grows.
  - One stray hole cannot flip a large healthy tree: the healthy soft-light rate has a floor,
    ``healthy_floor_per_m2(infested)``, the rate from which on one counted hole on
    ``FLOOR_AREA_M2`` (2 m2) of bark or more, in any light, leaves CM at or below the prior (a
    likelihood ratio <= 1; a calibration value ``healthy_floor_per_m2`` can only raise it). The
    fit applies it; loading refuses a fit below it. Little bark seen gives likelihoods close to
    each other, so CM stays near the prior: unknown.

* ``folded-normal`` (thesis ch. 5): folded-normal pdfs fitted to the holes-per-area (hpa) of
  healthy and of infested training trees; p_h, p_i are the pdfs at the tree's hpa and
  CM = p_i / (p_i + p_h). It ignores how much bark was seen (0 holes on 0.05 m2 and on 2 m2 give
  the same hpa, 0, and the same CM) and hard light. Two folded normals need not give a CM that
  grows with hpa, so a pair is accepted only where a sufficient condition shows it does
  (``folded_normal_problem``: the healthy pdf covers hpa 0, the infested one is at least as wide,
  and its start and width leave the healthy pdf's fold no room to turn the likelihood ratio
  down) and where one hole on ``FLOOR_AREA_M2`` (hpa 0.5) is not above the prior; then hpa 0
  is not above the prior either. A fit that fails is stored refused, with
  the reason, and loading it is one clear error (the poisson-gamma kind has no such limit). Being
  blind to area, an accepted pair can still read one hole on a smaller tree as infested: the
  shipped YOLOv7 fit does on 1 m2 and the fusion's on 1.5 m2 (hpa above their infested starts,
  0.83 and 0.56), where the poisson-gamma reads 0.60-0.79 (unknown).

State: infested if CM >= cm_infested; healthy if CM <= cm_healthy and the tree has at least
``min_images`` usable frames and ``min_area_m2`` of bark; otherwise unknown.

Calibration versions: 4 (version 3 and, per detector, a ``density`` block: the detector's recall
and false-hole rate per light class, from which ``runtime.stages.density`` estimates the tree's
true hole density with a 90 % interval; a file without the block loads, and its trees get no
estimate); 3 (the model above, ``infested`` = the true-hole rate); 1 and 2 (fitted
with hard light in the healthy class only, ``infested`` = all counted holes of an infested tree)
still load under this model, their infested fit read as the true-hole rate (it overstates it by
the false-hole rate, ~0.01-0.04 per m2 against ~40), and are held to the same checks: the shipped
2026-12-13 fits for YOLOv7 and the fusion are below the floor and refused.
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
from runtime.stages.density import DensityModel, density_from_plain, estimate_tree
from runtime.stages.tree import SHADOW_CAP_PCT, TreeEvidence, sun_exposure_m2

CALIBRATION_FORMAT = "barkscan-classifier"
# 1: each detector's fits with its training trees and evaluation inline; 2: the fits alone;
# 3: false holes (with their hard light) in both classes, infested = the true-hole rate;
# 4: version 3 with each detector's ``density`` block (recall and false holes per light class)
CALIBRATION_VERSIONS = (1, 2, 3, 4)
CALIBRATION_VERSION = 4  # what the fit writes
SAME_MODEL_VERSIONS = (3, 4)  # classifier fits of these versions are of one model (4 only adds the density block)
# The floor rule's "large healthy tree": 4 frames of ~0.5 m2 each, a trunk seen from one side. One
# counted hole on this much bark, or more, in soft light or hard, never takes CM above the prior.
FLOOR_AREA_M2 = 2.0
MIN_HEALTHY_SHAPE = 1.0  # a false-hole count of Gamma shape >= 1 is log-concave: CM grows with N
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
    # usable frames needed to call a tree healthy: two, so that one frame's failure (exposure, a wrong trunk, a
    # smear no image measure sees) cannot clear an infested tree; a tree with fewer stays unknown (take more frames)
    min_images: int = field(default=2, metadata={"min": 0, "max": 10000})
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

    # optional: ``density`` (a DensityModel or None), the true-density estimate's fit; read with getattr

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
    def fit(cls, hpa: np.ndarray, min_scale: float = 0.05, max_loc: float | None = None) -> "FoldedNormal":
        """Maximum-likelihood fit, with loc at most ``max_loc`` when given (refitted with loc
        fixed there when the free fit lands above it); degenerate samples (all equal, e.g. every
        healthy tree at 0) get a folded normal at their value with ``min_scale`` spread."""
        x = np.asarray(hpa, float)
        if x.size == 0:
            raise ValueError("no trees to fit")
        if x.size < 3 or np.ptp(x) < 1e-9:
            loc = float(x.min())
            return cls(0.0, loc if max_loc is None else min(loc, max_loc), max(min_scale, float(x.std())))
        from scipy import stats

        c, loc, scale = stats.foldnorm.fit(x)
        if max_loc is not None and loc > max_loc:
            c, loc, scale = stats.foldnorm.fit(x, floc=max_loc)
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
                     - a * math.log1p(area_m2 / b) - n * math.log1p(b / area_m2))

    def logpmf_upto(self, n: int, area_m2: float) -> np.ndarray:
        """log P(N=k | area) for k = 0..n, by the negative binomial's recurrence
        P(k) = P(k-1) (k - 1 + shape) / k * area / (rate + area)."""
        out = np.full(n + 1, -np.inf)
        if area_m2 <= 0:
            out[0] = 0.0
            return out
        a, b = self.shape, self.rate_m2
        out[0] = -a * math.log1p(area_m2 / b)
        if n > 0:
            k = np.arange(1, n + 1, dtype=float)
            out[1:] = out[0] + np.cumsum(np.log((k - 1.0 + a) / k) - math.log1p(b / area_m2))
        return out

    @classmethod
    def fit(cls, counts: np.ndarray, areas: np.ndarray, pseudo_holes: float = 0.5, max_shape: float = 5.0,
            floor_area_m2: float | None = None, min_shape: float = 0.05,
            min_mean_per_m2: float = 0.0) -> "GammaRate":
        """Maximum likelihood over trees (count, area), with ``pseudo_holes`` spread over the
        class' total area (``floor_area_m2``, default the sum of ``areas``) as a floor, so that a
        class never seen with a hole (a perfect detector on healthy bark) still allows a small
        false-positive rate instead of rate 0. The shape is kept within [``min_shape``,
        ``max_shape``] (at most 5: rates vary by at least ~1/sqrt(20) = 22 % between trees, a
        few training trees that happen to agree must not make the model certain) and the mean
        rate at or above ``min_mean_per_m2`` (the healthy floor): a bounded fit in (log shape,
        log mean)."""
        from scipy import optimize, special

        n = np.asarray(counts, float)
        a = np.asarray(areas, float)
        keep = a > 0
        n, a = n[keep], a[keep]
        if n.size == 0:
            raise ValueError("no trees with bark area to fit")
        if not 0 < min_shape <= max_shape:
            raise ValueError(f"shape bounds [{min_shape}, {max_shape}] are empty")
        n_fit = np.append(n, pseudo_holes)
        a_fit = np.append(a, a.sum() if floor_area_m2 is None else max(float(floor_area_m2), 1e-9))
        log_a = np.log(a_fit)

        def nll(theta: np.ndarray) -> tuple[float, np.ndarray]:
            sh = math.exp(theta[0])
            rt = sh / math.exp(theta[1])
            lb, lba = math.log(rt), np.log(rt + a_fit)
            ll = (special.gammaln(n_fit + sh) - special.gammaln(sh) - special.gammaln(n_fit + 1)
                  + sh * (lb - lba) + n_fit * (log_a - lba))
            d_sh = special.digamma(n_fit + sh) - special.digamma(sh) + lb - lba  # d ll / d shape at fixed rate
            d_rt = sh / rt - (sh + n_fit) / (rt + a_fit)  # d ll / d rate
            # theta = (log shape, log mean), rate = shape / mean
            g_u = sh * d_sh.sum() + rt * d_rt.sum()
            g_v = -rt * d_rt.sum()
            return -float(ll.sum()), -np.array([g_u, g_v])

        mean = max(n_fit.sum() / a_fit.sum(), 1e-6)
        rates = n_fit / a_fit
        excess = float(np.var(rates) - mean * np.mean(1.0 / a_fit))  # between-tree variance of the rate
        sh0 = min(max_shape, max(min_shape, mean * mean / excess)) if excess > 0 else max_shape
        lo_v = math.log(max(min_mean_per_m2, 1e-12))
        bounds = [(math.log(min_shape), math.log(max_shape)), (lo_v, max(lo_v, math.log(1e6)))]
        best = None
        for start in (sh0, max(min_shape, min(1.0, max_shape))):
            x0 = np.array([math.log(start), min(max(math.log(mean), bounds[1][0]), bounds[1][1])])
            res = optimize.minimize(nll, x0=x0, jac=True, method="L-BFGS-B", bounds=bounds)
            if best is None or res.fun < best.fun:
                best = res
        assert best is not None  # two starts were tried
        sh = math.exp(min(max(best.x[0], bounds[0][0]), bounds[0][1]))
        mean_fit = math.exp(max(best.x[1], lo_v))
        return cls(float(sh), float(sh / mean_fit))


def folded_normal_problem(healthy: FoldedNormal, infested: FoldedNormal, area_m2: float = FLOOR_AREA_M2) -> str | None:
    """Why this pair of folded normals cannot be shown to give a CM that never falls as hpa
    grows, and never exceeds the prior at one hole on ``area_m2`` (hpa 1 / area_m2) nor at hpa 0;
    None when it can.

    d/dx log pdf = (-y + c tanh(c y)) / scale with y = (x - loc) / scale, and
    0 <= c tanh(c y) <= min(c, c^2 y). With the healthy pdf covering every hpa >= 0 (loc_h <= 0),
    the slope of the log likelihood ratio on x >= x0 = max(loc_i, 0) is at least
    (A) (x - loc_h) / s_h^2 - (x - loc_i) / s_i^2 - c_h / s_h, or
    (B) (x - loc_h) (1 - c_h^2) / s_h^2 - (x - loc_i) / s_i^2,
    both linear in x: either one non-negative at x0 with a non-negative slope (A: s_i >= s_h;
    B: s_i^2 (1 - c_h^2) >= s_h^2) is enough. Below loc_i the infested pdf is 0 (CM 0)."""
    h, i = healthy, infested
    if h.loc > 0:
        return (f"the healthy fit starts at hpa {h.loc:.4g} > 0: below it neither class has any density "
                f"and CM would jump back to the prior")
    if i.scale < h.scale:
        return (f"the infested scale {i.scale:.4g} is below the healthy scale {h.scale:.4g}: far out in "
                f"hpa the healthy tail is the heavier one and CM would fall as holes grow")
    x0 = max(i.loc, 0.0)
    ok_a = (x0 - h.loc) / h.scale ** 2 - (x0 - i.loc) / i.scale ** 2 - h.c / h.scale >= 0.0
    shrink = 1.0 - h.c ** 2
    ok_b = (shrink > 0.0 and i.scale ** 2 * shrink >= h.scale ** 2
            and (x0 - h.loc) * shrink / h.scale ** 2 - (x0 - i.loc) / i.scale ** 2 >= 0.0)
    if not (ok_a or ok_b):
        return (f"CM cannot be shown never to fall as holes grow: the healthy fit's c {h.c:.4g} is too large "
                f"for an infested fit starting at hpa {i.loc:.4g} with scale {i.scale:.4g} (healthy: start "
                f"{h.loc:.4g}, scale {h.scale:.4g})")
    x = 1.0 / area_m2
    if i.logpdf(x) > h.logpdf(x):
        return (f"one hole on {area_m2:g} m2 (hpa {x:g}) would read above the prior (healthy pdf "
                f"{math.exp(h.logpdf(x)):.3g} < infested pdf {math.exp(i.logpdf(x)):.3g}): "
                f"one stray detection would flip a large healthy tree")
    return None


@dataclass(frozen=True)
class FoldedNormalClassifier:
    """The thesis model; only pairs that pass ``folded_normal_problem`` (ValueError otherwise)."""

    healthy: FoldedNormal
    infested: FoldedNormal
    prior_infested: float = 0.5
    min_hole_score: float = 0.0
    name: str = "folded-normal"
    density: DensityModel | None = None  # the true-density estimate's fit (None: no estimate)

    def __post_init__(self) -> None:
        problem = folded_normal_problem(self.healthy, self.infested)
        if problem is not None:
            raise ValueError(f"folded-normal fits refused: {problem}")

    def __call__(self, ev: TreeEvidence) -> Verdict:
        if ev.hpa_per_m2 is None:
            return Verdict(0.0, 0.0, self.prior_infested)
        lh, li = self.healthy.logpdf(ev.hpa_per_m2), self.infested.logpdf(ev.hpa_per_m2)
        return Verdict(math.exp(lh), math.exp(li), _posterior(lh, li, self.prior_infested))


def fit_folded_normal(healthy_hpa: np.ndarray, infested_hpa: np.ndarray) -> tuple[FoldedNormal, FoldedNormal] | str:
    """The thesis fits (maximum likelihood per class; the healthy one starting at hpa 0 or below,
    so that a tree without a hole has a healthy density), or why they are refused
    (``folded_normal_problem``)."""
    h, i = FoldedNormal.fit(healthy_hpa, max_loc=0.0), FoldedNormal.fit(infested_hpa)
    problem = folded_normal_problem(h, i)
    return (h, i) if problem is None else problem


def healthy_floor_per_m2(true_holes: GammaRate, area_m2: float = FLOOR_AREA_M2) -> float:
    """The least soft-light false-hole rate (per m2) of the healthy class at which one counted
    hole on ``area_m2`` of bark leaves CM at or below the prior, given the infested class'
    true-hole fit; inf when no rate can (true holes that almost never number more than one).

    With t0, t1 = P(0, 1 true holes | area) and f1 / f0 = P(1) / P(0) false holes, the
    likelihood ratio of one hole is t0 + t1 f0 / f1, at most 1 when f1 / f0 >= k = t1 / (1 - t0).
    For a false-hole Gamma of mean m and shape >= 1 on exposure E >= area,
    f1 / f0 = m E / (1 + m E / shape) >= m area / (1 + m area), so m >= k / ((1 - k) area) is
    enough, in any light. On more bark the ratio only falls (t0 falls, f1 / f0 grows)."""
    lt = true_holes.logpmf_upto(1, area_m2)
    miss = -math.expm1(float(lt[0]))  # 1 - t0
    if miss <= 0.0:
        return math.inf
    k = math.exp(float(lt[1])) / miss
    return math.inf if k >= 1.0 else k / ((1.0 - k) * area_m2)


SUN_GAINS = (0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
SUN_CAPS_PCT = (0.5, 1.0, 2.0, 3.0)
SUN_TERM_PENALTY = 2.0  # log-likelihood a hard-light term must earn: AIC's 1 per parameter (gain, cap)
AreaShadow = Sequence[tuple[float, float]]  # a tree's usable frames: (bark area m2, shadow fraction)


def fit_sun_gain(counts: Sequence[float] | np.ndarray, trees_area_shadow: Sequence[AreaShadow],
                 gains: Sequence[float] = SUN_GAINS, caps: Sequence[float] = SUN_CAPS_PCT,
                 min_mean_per_m2: float = 0.0) -> tuple[GammaRate, float, float]:
    """The false-hole class (healthy trees) with its hard-light term: its rate on a frame is
    lambda * exp(gain * min(shadow%, cap)), so the tree's count is NB over the sun-weighted area,
    with the Gamma shape >= ``MIN_HEALTHY_SHAPE`` and the soft-light mean >= ``min_mean_per_m2``.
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
            fit = GammaRate.fit(counts, exp_area, floor_area_m2=bark_m2, min_shape=MIN_HEALTHY_SHAPE,
                                min_mean_per_m2=min_mean_per_m2)
            ll = sum(fit.logpmf(int(n), float(e)) for n, e in zip(counts, exp_area))
            score = ll - (SUN_TERM_PENALTY if g != 0.0 else 0.0)
            if best is None or score > best[0] + 1e-9:
                best = (score, fit, g, cap)
    assert best is not None, "no sun gain to try"
    return best[1], float(best[2]), float(best[3])


def fit_true_rate(counts: Sequence[int] | np.ndarray, areas: Sequence[float] | np.ndarray,
                  exposures: Sequence[float] | np.ndarray, false_holes: GammaRate,
                  max_shape: float = 5.0, start: GammaRate | None = None) -> GammaRate:
    """The infested class' true-hole rate: maximum likelihood of Gamma(shape, rate) over infested
    trees whose count N is their false holes (``false_holes`` on their ``exposures``) plus true
    holes on their plain ``areas``: P(N) = sum_k f(k) t(N - k). Shape in [0.05, ``max_shape``];
    ``start`` (default: a plain fit of the counts) seeds the search."""
    from scipy import optimize, special

    n = np.asarray(counts, int)
    a = np.asarray(areas, float)
    e = np.asarray(exposures, float)
    keep = a > 0
    n, a, e = n[keep], a[keep], e[keep]
    if n.size == 0:
        raise ValueError("no infested trees with bark area to fit")
    if (n < 0).any():
        raise ValueError("hole counts must be >= 0")
    size = n + 1
    starts = np.concatenate([[0], np.cumsum(size)[:-1]])
    j = np.concatenate([np.arange(k + 1, dtype=float) for k in n])  # true holes 0..N per tree
    area_el = np.repeat(a, size)
    log_f = np.concatenate([false_holes.logpmf_upto(int(k), float(x))[::-1] for k, x in zip(n, e)])  # f(N - j)
    lg_j1 = special.gammaln(j + 1.0)

    def nll(theta: np.ndarray) -> float:
        sh = math.exp(theta[0])
        rt = sh / math.exp(theta[1])
        log_t = (special.gammaln(j + sh) - special.gammaln(sh) - lg_j1
                 - sh * np.log1p(area_el / rt) - j * np.log1p(rt / area_el))
        x = log_f + log_t
        m = np.maximum.reduceat(x, starts)
        tot = np.add.reduceat(np.exp(x - np.repeat(m, size)), starts)
        return -float(np.sum(m + np.log(tot)))

    s0 = start or GammaRate.fit(n, a, max_shape=max_shape)
    lo = math.log(0.05)
    x0 = np.array([min(max(math.log(s0.shape), lo), math.log(max_shape)), math.log(max(s0.mean_per_m2, 1e-6))])
    res = optimize.minimize(nll, x0=x0, method="L-BFGS-B",
                            bounds=[(lo, math.log(max_shape)), (math.log(1e-6), math.log(1e6))])
    sh = math.exp(float(res.x[0]))
    return GammaRate(sh, sh / math.exp(float(res.x[1])))


@dataclass(frozen=True)
class PoissonGammaFit:
    healthy: GammaRate  # false holes per m2 of bark in soft light, on every tree
    infested: GammaRate  # true holes per m2 the detector counts on an infested tree
    sun_gain: float
    sun_cap_pct: float
    healthy_floor_per_m2: float  # healthy_floor_per_m2(infested): the fitted healthy mean is at least this


def fit_poisson_gamma(healthy_counts: Sequence[int], healthy_frames: Sequence[AreaShadow],
                      infested_counts: Sequence[int], infested_frames: Sequence[AreaShadow]) -> PoissonGammaFit:
    """Both classes of the poisson-gamma model from labelled trees (each tree: its count and its
    usable frames' (area, shadow) pairs): the false holes and their hard-light term from the
    healthy trees (``fit_sun_gain``), the true-hole rate from the infested ones given those false
    holes (``fit_true_rate``), and the healthy floor from that true-hole rate. The floor depends on
    the infested fit, which depends on the healthy one: when the floor binds, the healthy class is
    refitted with it and the infested class once more; the last healthy fit always has the floor
    of the infested fit it is stored with."""
    gh, gain, cap = fit_sun_gain(healthy_counts, healthy_frames)
    areas = [sun_exposure_m2(tz, 0.0) for tz in infested_frames]
    gi: GammaRate | None = None
    floor = 0.0
    for _ in range(3):
        exposures = [sun_exposure_m2(tz, gain, cap) for tz in infested_frames]
        gi = fit_true_rate(infested_counts, areas, exposures, gh, start=gi)
        floor = healthy_floor_per_m2(gi)
        if not floor < gi.mean_per_m2:
            raise ValueError(f"the infested trees' true-hole rate ({gi.mean_per_m2:.3g}/m2) is too low to tell one "
                             f"hole on {FLOOR_AREA_M2:g} m2 from a false one: the healthy floor would be "
                             f"{floor:.3g}/m2")
        if gh.mean_per_m2 >= floor:
            break
        gh, gain, cap = fit_sun_gain(healthy_counts, healthy_frames, min_mean_per_m2=floor * (1.0 + 1e-6))
    assert gi is not None  # three rounds were tried
    return PoissonGammaFit(gh, gi, gain, cap, floor)


@dataclass(frozen=True)
class PoissonGammaClassifier:
    """The default model (module docstring): false holes on the hard-light exposure in both
    classes, true holes on the plain area in the infested one. ValueError for a healthy shape
    below ``MIN_HEALTHY_SHAPE`` or a negative sun gain, under which CM could fall as holes grow
    or one hole in hard light could read infested; the healthy floor is checked where fits are
    loaded (``load_classifier``)."""

    healthy: GammaRate  # false holes per m2 in soft light, every tree
    infested: GammaRate  # true holes per m2, infested trees
    prior_infested: float = 0.5
    min_hole_score: float = 0.0
    sun_gain: float = 0.0  # false holes grow as exp(sun_gain * min(shadow%, cap)) in hard light
    sun_cap_pct: float = SHADOW_CAP_PCT
    name: str = "poisson-gamma"
    density: DensityModel | None = None  # the true-density estimate's fit (None: no estimate)

    def __post_init__(self) -> None:
        if not self.healthy.shape >= MIN_HEALTHY_SHAPE:
            raise ValueError(f"healthy (false-hole) shape {self.healthy.shape!r} is below {MIN_HEALTHY_SHAPE}: "
                             f"P(infested) could fall as holes grow")
        if not self.sun_gain >= 0.0:
            raise ValueError(f"sun gain {self.sun_gain!r} is below 0: hard light would lower the false-hole rate")

    def __call__(self, ev: TreeEvidence) -> Verdict:
        n = ev.holes_total
        if n < 0:
            raise ValueError(f"{ev.tree_id}: holes_total {n} is below 0")
        log_f = self.healthy.logpmf_upto(n, ev.exposure_m2(self.sun_gain, self.sun_cap_pct))  # false holes 0..n
        log_t = self.infested.logpmf_upto(n, ev.area_m2)  # true holes 0..n
        lh = float(log_f[n])
        li = _logsumexp(log_f + log_t[::-1])
        return Verdict(math.exp(lh), math.exp(li), _posterior(lh, li, self.prior_infested))


def _logsumexp(x: np.ndarray) -> float:
    m = float(np.max(x))
    if m == -math.inf:
        return -math.inf
    return m + math.log(float(np.sum(np.exp(x - m))))


def state_of(cm: float, ev: TreeEvidence, cfg: ClassifierConfig) -> str:
    if cm >= cfg.cm_infested:
        return "infested"
    if cm <= cfg.cm_healthy and ev.images >= max(1, cfg.min_images) and ev.area_m2 >= cfg.min_area_m2:
        return "healthy"
    return "unknown"


def diagnose(ev: TreeEvidence, classifier: Classifier, cfg: ClassifierConfig) -> TreeDiagnosis:
    """The classifier's verdict on the tree and, when its calibration has a density fit, the
    estimated true hole density with its 90 % interval (``runtime.stages.density``)."""
    v = classifier(ev)
    dens = estimate_tree(ev.holes_total, ev.area_m2, ev.frame_area_m2, ev.frame_shadow,
                         getattr(classifier, "density", None))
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
        density_est_per_m2=None if dens is None else dens.est_per_m2,
        density_lo90_per_m2=None if dens is None else dens.lo90_per_m2,
        density_hi90_per_m2=None if dens is None else dens.hi90_per_m2,
    )


# ----------------------------------------------------------------------------- calibration file


def fits_to_plain(folded: tuple[FoldedNormal, FoldedNormal] | str, gamma: tuple[GammaRate, GammaRate],
                  sun_gain: float = 0.0, sun_cap_pct: float = SHADOW_CAP_PCT) -> dict:
    """Both models' fits as the calibration file holds them; ``folded`` is the pair or the reason
    it was refused (``fit_folded_normal``). The poisson-gamma entry records the healthy floor of
    its infested fit (``healthy_floor_per_m2``), which loading enforces."""
    gh, gi = gamma
    if isinstance(folded, str):
        fn: dict[str, Any] = {"refused": folded}
    else:
        h, i = folded
        fn = {"healthy": {"c": h.c, "loc": h.loc, "scale": h.scale},
              "infested": {"c": i.c, "loc": i.loc, "scale": i.scale}}
    return {
        "folded-normal": fn,
        "poisson-gamma": {"healthy": {"shape": gh.shape, "rate_m2": gh.rate_m2, "mean_per_m2": gh.mean_per_m2},
                          "infested": {"shape": gi.shape, "rate_m2": gi.rate_m2, "mean_per_m2": gi.mean_per_m2},
                          "sun_gain": sun_gain, "sun_cap_pct": sun_cap_pct,
                          "healthy_floor_per_m2": healthy_floor_per_m2(gi)},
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


def fitted_record(cfg: ClassifierConfig, detector: str) -> dict[str, Any]:
    """What the calibration's fit for ``detector`` says it was made with (its ``fitted`` block:
    ``hole_model`` / ``segmentation_model`` file names, and since 2026-12-25 their
    ``*_sha256`` digests), or {} when the file has none."""
    data = _read_calibration(os.fspath(cfg.calibration))
    fits = (data.get("detectors") or {}).get(detector) if isinstance(data, dict) else None
    fitted = fits.get("fitted") if isinstance(fits, dict) else None
    return dict(fitted) if isinstance(fitted, dict) else {}


def fitted_hole_model(cfg: ClassifierConfig, detector: str) -> str | None:
    """The hole model file name the calibration's fit for ``detector`` was made with
    (``fitted.hole_model``, written by ``barkscan calib classifier`` since 2026-12-18), or None."""
    name = fitted_record(cfg, detector).get("hole_model")
    return str(name) if name else None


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
    refit = "refit with barkscan calib classifier"
    density = None
    if "density" in fits:  # version 4; older files (or a fit without it) give no density estimate
        try:
            density = density_from_plain(fits["density"], f"{path}: detectors.{detector}.density")
        except ValueError as err:
            raise ConfigError(f"{err}; refit with python -m calib.fit_density {path}") from err
    if cfg.kind == "folded-normal":  # scipy.stats.foldnorm's domain: c >= 0, scale > 0
        if "refused" in model:
            raise ConfigError(f"{where}: refused when fitted ({' '.join(str(model['refused']).split())}); "
                              f"use classifier.kind poisson-gamma")
        fh, fi = (FoldedNormal(_num(model.get(k), "c", f"{where}.{k}", lo=0.0),
                               _num(model.get(k), "loc", f"{where}.{k}"),
                               _num(model.get(k), "scale", f"{where}.{k}", above=0.0)) for k in ("healthy", "infested"))
        problem = folded_normal_problem(fh, fi)
        if problem is not None:
            raise ConfigError(f"{where}: refused: {problem}; use classifier.kind poisson-gamma")
        return FoldedNormalClassifier(fh, fi, cfg.prior_infested, score, density=density)
    h, i = (GammaRate(_num(model.get(k), "shape", f"{where}.{k}", above=0.0),  # a Gamma needs shape, rate > 0
                      _num(model.get(k), "rate_m2", f"{where}.{k}", above=0.0)) for k in ("healthy", "infested"))
    if h.shape < MIN_HEALTHY_SHAPE:
        raise ConfigError(f"{where}.healthy.shape: {h.shape!r} is below {MIN_HEALTHY_SHAPE} (a false-hole count "
                          f"that spread lets P(infested) fall as holes grow); {refit}")
    floor = healthy_floor_per_m2(i)
    if "healthy_floor_per_m2" in model:  # the fit's record; a larger value set by hand is a stricter floor
        floor = max(floor, _num(model, "healthy_floor_per_m2", where, lo=0.0))
    if not h.mean_per_m2 >= floor * (1.0 - 1e-9):
        raise ConfigError(f"{where}.healthy: false-hole rate {h.mean_per_m2:.4g}/m2 is below its floor "
                          f"{floor:.4g}/m2 (one counted hole on {FLOOR_AREA_M2:g} m2 of healthy bark would read "
                          f"above the prior); {refit}")
    gain = _num(model, "sun_gain", where, lo=0.0) if "sun_gain" in model else 0.0
    cap = _num(model, "sun_cap_pct", where, above=0.0) if "sun_cap_pct" in model else SHADOW_CAP_PCT
    return PoissonGammaClassifier(h, i, cfg.prior_infested, score, gain, cap, density=density)
