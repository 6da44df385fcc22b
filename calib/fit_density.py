"""Fit the detector's recall and false-hole rate (per light class) that turn a tree's counted holes
into an estimate of its true hole density (``runtime.stages.density``), and measure how often the
90 % interval covers the truth on held-out trees.

    python -m calib.fit_density [calib/classifier.yaml] [--detector D ...] [--check]

From the labelled trees of a calibration's evidence file (simulated: their true density is known;
holes counted at the detector's ``min_hole_score``), per detector and light class
(``runtime.stages.density.light_class``: ``sun`` from ``HARD_LIGHT_PCT`` of hard-shadow pixels on,
else ``soft``):

* ``false_per_m2``: the healthy trees' counted holes over their bark area, with half a hole
  added (a class with no false hole seen still allows a few);
* ``recall`` and ``shape``: maximum likelihood of N ~ NegBin((recall * D + false_per_m2) * A,
  shape) over the infested trees (D their true density); the recall's own standard error (from
  the observed information) is folded into the shape, 1/shape = 1/shape_trees + var(log recall),
  so that a recall fitted on 13 trees is not taken for a known one. A class with fewer than
  ``MIN_TREES`` infested (or healthy) trees is fitted on all of them (both classes pooled), and
  says so.

``fit_density`` is called by ``calib.fit_classifier.fit`` (every fit and refit writes the block);
this module's ``main`` writes only the density blocks into an existing calibration, from its
evidence, without touching the classifier fits. ``coverage`` is the measure: the share of
held-out infested trees whose interval holds their true density, by detector, light class and
the simulator's lighting.
"""

from __future__ import annotations

import logging
import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from offline.classifier_evidence import LabelledTree
from runtime.errors import InputError
from runtime.stages.density import (
    LEVEL,
    LIGHT_CLASSES,
    DensityModel,
    DetectionRate,
    density_to_plain,
    estimate,
    light_class,
)

log = logging.getLogger(__name__)

# The evidence's direct-sun trees have an area-weighted hard-shadow share of 0.48-2.4 %, every other
# lighting (overcast, dappled, under- and over-exposed) 0-0.42 % (calib/classifier_evidence.json, 180 trees)
HARD_LIGHT_PCT = 0.45
MIN_TREES = 5  # fewer infested (or healthy) trees in a light class: that class is fitted on all trees
PSEUDO_HOLES = 0.5


def _nb_loglik(n: np.ndarray, mu: np.ndarray, k: float) -> float:
    from scipy import special

    return float(np.sum(special.gammaln(n + k) - special.gammaln(k) - special.gammaln(n + 1)
                        + k * np.log(k / (k + mu)) + n * np.log(mu / (k + mu))))


def fit_rate(healthy: Sequence[LabelledTree], infested: Sequence[LabelledTree]) -> tuple[DetectionRate, dict]:
    """One light class' ``DetectionRate`` (module doc) and what the fit saw (trees, recall's
    standard error of its log, the trees' own shape)."""
    from scipy import optimize

    h = [t for t in healthy if t.area_m2 > 0]
    i = [t for t in infested if t.area_m2 > 0 and (t.density_per_m2 or 0) > 0]
    if not h or not i:
        raise InputError(f"density fit needs healthy and infested trees with bark seen and a true density; have "
                         f"{len(h)} healthy, {len(i)} infested")
    false = (sum(t.holes for t in h) + PSEUDO_HOLES) / sum(t.area_m2 for t in h)
    n = np.array([t.holes for t in i], float)
    a = np.array([t.area_m2 for t in i], float)
    d = np.array([float(t.density_per_m2 or 0.0) for t in i])

    def nll(theta: np.ndarray) -> float:
        r, k = math.exp(theta[0]), math.exp(theta[1])
        return -_nb_loglik(n, (r * d + false) * a, k)

    r0 = max(float(n.sum() - false * a.sum()), 1.0) / float((d * a).sum())
    best = None
    for k0 in (0.5, 2.0, 10.0):
        res = optimize.minimize(nll, np.array([math.log(r0), math.log(k0)]), method="Nelder-Mead",
                                options={"xatol": 1e-7, "fatol": 1e-9, "maxiter": 4000})
        if best is None or res.fun < best.fun:
            best = res
    assert best is not None
    theta = np.clip(best.x, [math.log(1e-4), math.log(1e-2)], [math.log(10.0), math.log(1e4)])
    recall, k_trees = math.exp(theta[0]), math.exp(theta[1])
    eps = 1e-4  # observed information of (log recall, log shape), by central differences
    hess = np.zeros((2, 2))
    for p in range(2):
        for q in range(2):
            ep, eq = np.eye(2)[p] * eps, np.eye(2)[q] * eps
            hess[p, q] = (nll(theta + ep + eq) - nll(theta + ep - eq) - nll(theta - ep + eq)
                          + nll(theta - ep - eq)) / (4 * eps * eps)
    try:
        var_log_r = float(np.linalg.inv(hess)[0, 0])
    except np.linalg.LinAlgError:
        var_log_r = math.inf
    if not (math.isfinite(var_log_r) and var_log_r > 0):  # a flat or odd likelihood: a wide recall
        var_log_r = 1.0
    shape = 1.0 / (1.0 / k_trees + var_log_r)
    seen = {"healthy_trees": len(h), "infested_trees": len(i), "trees_shape": round(k_trees, 4),
            "recall_log_se": round(math.sqrt(var_log_r), 4)}
    return DetectionRate(recall, false, shape), seen


def fit_density(trees: Sequence[LabelledTree], hard_light_pct: float = HARD_LIGHT_PCT) -> dict[str, Any]:
    """The ``density`` block (``density_to_plain``) from labelled trees counted at one cut."""
    by: dict[str, tuple[list[LabelledTree], list[LabelledTree]]] = {c: ([], []) for c in LIGHT_CLASSES}
    for t in trees:
        c = light_class(t.frame_area_m2 or (t.area_m2,), t.frame_shadow or (0.0,), hard_light_pct)
        by[c][0 if t.state == "healthy" else 1].append(t)
    rates: dict[str, DetectionRate] = {}
    extra: dict[str, dict[str, Any]] = {}
    for c in LIGHT_CLASSES:
        h, i = by[c]
        pooled = len(h) < MIN_TREES or len(i) < MIN_TREES
        if pooled:
            h = [t for t in trees if t.state == "healthy"]
            i = [t for t in trees if t.state == "infested"]
            log.warning("density fit, %s light: %d healthy and %d infested trees, fewer than %d: fitted on all "
                        "trees", c, len(by[c][0]), len(by[c][1]), MIN_TREES)
        rates[c], seen = fit_rate(h, i)
        extra[c] = {**seen, **({"pooled": f"fewer than {MIN_TREES} trees in this class: fitted on all"}
                               if pooled else {})}
    model = DensityModel(rates["soft"], rates["sun"], hard_light_pct)
    return density_to_plain(model, extra)


def coverage(model: DensityModel, trees: Sequence[LabelledTree]) -> dict[str, Any]:
    """How often the 90 % interval holds the true density, over the infested ``trees``: overall,
    per light class and per simulated lighting ("covered/trees"), with how the misses fell (true
    density below the interval or above it) and the median interval (hi / lo ratio, estimate /
    truth)."""
    hit: Counter[str] = Counter()
    tot: Counter[str] = Counter()
    below = above = 0
    ratios, errs = [], []
    for t in trees:
        if t.state != "infested" or not t.area_m2 > 0 or t.density_per_m2 is None:
            continue
        c = light_class(t.frame_area_m2 or (t.area_m2,), t.frame_shadow or (0.0,), model.hard_light_pct)
        est, lo, hi = estimate(t.holes, t.area_m2, model.rate(c))
        truth = float(t.density_per_m2)
        ok = lo <= truth <= hi
        below += truth < lo
        above += truth > hi
        for key in ("all", f"light={c}", f"lighting={t.lighting}"):
            hit[key] += ok
            tot[key] += 1
        if lo > 0:
            ratios.append(hi / lo)
        errs.append(est / truth)
    out: dict[str, Any] = {k: f"{hit[k]}/{tot[k]}" for k in sorted(tot, key=lambda k: (k != "all", k))}
    out["truth_below_interval"] = int(below)
    out["truth_above_interval"] = int(above)
    if ratios:
        out["median_hi_over_lo"] = round(float(np.median(ratios)), 2)
    if errs:
        out["median_estimate_over_truth"] = round(float(np.median(errs)), 3)
    return out


def covered_share(cov: dict[str, Any], key: str = "all") -> float:
    hit, tot = (int(x) for x in str(cov[key]).split("/"))
    return hit / tot if tot else math.nan


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m calib.fit_density [CALIBRATION]``: fit the density blocks of a calibration from its
    evidence file (the classifier fits are kept as they are) and print the held-out coverage;
    ``--check`` prints the coverage of the blocks already in the file, writing nothing."""
    import argparse

    import yaml

    from calib.fit_classifier import HEADER, fit_density_entry
    from offline.classifier_evidence import load_evidence
    from runtime.stages.density import density_from_plain

    p = argparse.ArgumentParser(prog="python -m calib.fit_density", description=main.__doc__)
    p.add_argument("calibration", nargs="?", default="calib/classifier.yaml")
    p.add_argument("--detector", nargs="*", help="detectors (default: every one with evidence)")
    p.add_argument("--check", action="store_true", help="only measure the file's density blocks on its held-out trees")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    path = Path(args.calibration)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as err:
        raise InputError(f"{path}: classifier calibration unreadable ({err})") from err
    from runtime.stages.diagnosis import CALIBRATION_FORMAT

    if not isinstance(data, dict) or data.get("format") != CALIBRATION_FORMAT:
        raise InputError(f"{path}: not a classifier calibration (format must be {CALIBRATION_FORMAT!r})")
    evidence = load_evidence(path, data)
    entries = data.get("detectors") or {}
    for det in args.detector or list(evidence):
        if det not in evidence or det not in entries:
            raise InputError(f"{path}: no fits or no evidence for detector {det!r}")
        ev, entry = evidence[det], entries[det]
        if args.check:
            if "density" not in entry:
                raise InputError(f"{path}: detectors.{det}.density: missing (fit it: python -m calib.fit_density)")
            block = entry["density"]
        else:
            block, cov = fit_density_entry(ev.trees, ev.heldout)
            entry["density"] = block
            entry.setdefault("fitted", {})["density_heldout_coverage_90"] = cov
        model = density_from_plain(block, f"{path}: detectors.{det}.density")
        print(f"{det}: " + ", ".join(f"{c} recall {model.rate(c).recall:.3f} false {model.rate(c).false_per_m2:.3g}/m2 "
                                     f"shape {model.rate(c).shape:.2f}" for c in LIGHT_CLASSES))
        print(f"  held-out infested trees, {LEVEL:.0%} interval covers the true density: "
              f"{coverage(model, ev.heldout)}")
    if not args.check:
        from calib.fit_classifier import CALIBRATION_VERSION

        data["version"] = CALIBRATION_VERSION
        path.write_text(HEADER + yaml.safe_dump(data, sort_keys=False, width=120), encoding="utf-8")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
