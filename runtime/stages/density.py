"""The tree's true hole density, estimated from its detected holes, with a 90 % interval.

``hpa_per_m2`` counts what the detector found: on held-out simulated trees 4-30x fewer holes than
there are, and in hard light more false ones. This stage turns a tree's counted holes N on its
bark area A into an estimate of the true density D (holes per m2) from the detector's recall and
false-hole rate, fitted per detector and per light class in calibration
(``calib/fit_density.py``, stored in the ``density`` block of ``calib/classifier.yaml``):

    N | D ~ NegBin(mean mu = (recall * D + false_per_m2) * A, shape k)

The shape k carries everything that makes one tree's count stray from recall * D * A beyond
Poisson noise: holes clustered where the camera did not look, a detector that finds more on one
bark than on another, and the uncertainty of the fitted recall itself (fit: 1/k = 1/k_trees +
var(log recall)). The posterior of D under Jeffreys' prior for the count's mean (uniform in the
variance-stabilised scale phi = 2 sqrt(k) asinh(sqrt(mu / k)), proper near D = 0, and its tail
falls as mu^-(k+1), so the interval does not depend on an upper cut) gives the estimate (its
median) and the 90 % interval (its 5 % and 95 % quantiles). Properties (tested): the interval
holds the estimate, all three grow with N, and the same N on less bark gives a wider interval.

The light class is what the runtime can measure: ``sun`` when the tree's bark-area-weighted share
of hard-shadow pixels (``ExposureStats.shadow_fraction``, the quality stage's direct-sun measure,
the one the poisson-gamma classifier's sun term reads) reaches the calibration's
``hard_light_pct``, else ``soft``. The simulator's other lightings (overcast, dappled, under- and
over-exposed) are not told apart onboard: they share the ``soft`` class's recall. A tree without
exposure measures (a store from before they were kept) reads as ``soft``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

LightClass = Literal["soft", "sun"]
LIGHT_CLASSES: tuple[LightClass, ...] = ("soft", "sun")
LEVEL = 0.90  # the interval's probability
_GRID = 4001  # posterior grid points over phi; the posterior's spread in phi is ~1, the step ~0.005-0.02


@dataclass(frozen=True)
class DetectionRate:
    """How one detector counts holes in one light class: the share of true holes it finds, the
    false holes per m2 of bark it adds, and the negative-binomial shape of a tree's count given
    its true density (small: trees stray far from recall * D * A)."""

    recall: float
    false_per_m2: float
    shape: float

    def __post_init__(self) -> None:
        for name, lo in (("recall", 0.0), ("false_per_m2", 0.0), ("shape", 0.0)):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > lo):
                raise ValueError(f"DetectionRate.{name} must be a finite number above {lo:g}, got {v!r}")
        if self.recall > 10.0:
            raise ValueError(f"DetectionRate.recall {self.recall!r} is above 10: not a share of true holes")


@dataclass(frozen=True)
class DensityModel:
    """A detector's ``DetectionRate`` per light class and the hard-light cut between them."""

    soft: DetectionRate
    sun: DetectionRate
    hard_light_pct: float  # a tree whose area-weighted shadow share (%) is at least this is in "sun"

    def rate(self, light: str) -> DetectionRate:
        return self.sun if light == "sun" else self.soft


@dataclass(frozen=True)
class DensityEstimate:
    """Estimated true holes per m2 (posterior median) and its 90 % interval; ``light`` the class
    whose recall was used."""

    est_per_m2: float
    lo90_per_m2: float
    hi90_per_m2: float
    light: LightClass


def shadow_pct(frame_area_m2: Sequence[float], frame_shadow: Sequence[float]) -> float:
    """The tree's hard-light measure: its frames' shadow share, weighted by their bark area, in %;
    0 without frames (or without exposure measures)."""
    pairs = [(float(a), float(z)) for a, z in zip(frame_area_m2, frame_shadow) if a > 0]
    total = sum(a for a, _ in pairs)
    return 100.0 * sum(a * z for a, z in pairs) / total if total > 0 else 0.0


def light_class(frame_area_m2: Sequence[float], frame_shadow: Sequence[float], hard_light_pct: float) -> LightClass:
    return "sun" if shadow_pct(frame_area_m2, frame_shadow) >= hard_light_pct else "soft"


_MU_MAX = 1e9  # the largest count mean the posterior grid reaches (holes on the tree's bark)


def _phi(mu: np.ndarray | float, k: float) -> np.ndarray:
    return 2.0 * math.sqrt(k) * np.arcsinh(np.sqrt(np.asarray(mu, float) / k))


def _mu(phi: np.ndarray, k: float) -> np.ndarray:
    return k * np.sinh(phi / (2.0 * math.sqrt(k))) ** 2


def estimate(n_holes: int, area_m2: float, rate: DetectionRate, level: float = LEVEL) -> tuple[float, float, float]:
    """(estimate, lower, upper) of the true density in holes per m2 for ``n_holes`` counted on
    ``area_m2`` of bark: the posterior median and the central ``level`` interval (module doc).
    ValueError for a negative count, a non-positive or non-finite area or a level outside (0, 1)."""
    if isinstance(n_holes, bool) or int(n_holes) != n_holes or n_holes < 0:
        raise ValueError(f"n_holes must be a whole number >= 0, got {n_holes!r}")
    if not (math.isfinite(area_m2) and area_m2 > 0):
        raise ValueError(f"area_m2 must be a finite number above 0, got {area_m2!r}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must be in (0, 1), got {level!r}")
    n, k = int(n_holes), rate.shape
    mu0 = rate.false_per_m2 * area_m2  # the count's mean at D = 0: false holes only
    per_d = rate.recall * area_m2  # d mu / d D
    lo_phi = float(_phi(mu0, k))
    # the likelihood in phi peaks near phi(n) with a spread of ~1 and falls as exp(-sqrt(k) phi)
    # above it (~mu^-k): 40 / min(1, sqrt(k)) beyond the peak leaves less than e^-40 of the mass
    hi_phi = float(_phi(max(float(n), mu0, 1.0), k)) + 40.0 / min(1.0, math.sqrt(k)) + 10.0
    # a very small shape (a fit from a handful of trees) puts that bound past sinh's float range: no
    # tree shows 1e9 holes, so the grid stops at a count mean of max(1e9, 1e3 n) (a tail cut at most)
    hi_phi = min(hi_phi, float(_phi(max(_MU_MAX, 1e3 * n, 10.0 * mu0), k)))
    phi = np.linspace(lo_phi, hi_phi, _GRID)
    mu = np.maximum(_mu(phi, k), 1e-300)
    loglik = k * np.log(k / (k + mu)) + (n * np.log(mu / (k + mu)) if n else 0.0)  # NB log pmf up to a constant
    w = np.exp(loglik - loglik.max())
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]))])  # trapezoid, uniform prior in phi
    cdf /= cdf[-1]
    tail = 0.5 * (1.0 - level)
    q = np.interp([0.5, tail, 1.0 - tail], cdf, phi)
    d = np.maximum(0.0, (_mu(q, k) - mu0) / per_d)
    est, lo, hi = (float(x) for x in d)
    return est, min(lo, est), max(hi, est)


def estimate_tree(holes_total: int, area_m2: float, frame_area_m2: Sequence[float], frame_shadow: Sequence[float],
                  model: DensityModel | None) -> DensityEstimate | None:
    """The tree's estimate, or None without a density model or without bark seen."""
    if model is None or not area_m2 > 0:
        return None
    light = light_class(frame_area_m2, frame_shadow, model.hard_light_pct)
    est, lo, hi = estimate(holes_total, area_m2, model.rate(light))
    return DensityEstimate(est, lo, hi, light)


# ----------------------------------------------------------------------------- calibration file


def density_to_plain(model: DensityModel, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """The ``density`` block of a detector's calibration entry (``extra``: per class, what the fit
    records beside the numbers, e.g. how many trees it saw)."""
    out: dict[str, Any] = {"hard_light_pct": model.hard_light_pct}
    for light in LIGHT_CLASSES:
        r = model.rate(light)
        out[light] = {"recall": r.recall, "false_per_m2": r.false_per_m2, "shape": r.shape,
                      **((extra or {}).get(light) or {})}
    return out


def density_from_plain(block: Any, where: str) -> DensityModel:
    """A ``density`` block read back; ValueError naming ``where``.key for anything missing, not a
    finite number or outside its domain."""
    if not isinstance(block, dict):
        raise ValueError(f"{where}: expected a mapping with hard_light_pct, soft and sun, got {block!r:.60}")

    def num(d: Any, key: str, at: str) -> float:
        if not isinstance(d, dict) or key not in d:
            raise ValueError(f"{at}.{key}: missing")
        v = d[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
            raise ValueError(f"{at}.{key}: expected a finite number, got {v!r:.60}")
        return float(v)

    cut = num(block, "hard_light_pct", where)
    if not cut > 0:
        raise ValueError(f"{where}.hard_light_pct: must be above 0, got {cut!r}")
    rates = {}
    for light in LIGHT_CLASSES:
        at = f"{where}.{light}"
        vals = [num(block.get(light), key, at) for key in ("recall", "false_per_m2", "shape")]
        try:
            rates[light] = DetectionRate(*vals)
        except ValueError as err:
            raise ValueError(f"{at}: {err}") from err
    return DensityModel(rates["soft"], rates["sun"], cut)
