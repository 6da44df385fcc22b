"""Fit the tree classifiers from labelled (simulated) campaigns, and measure them on held-out ones.

    barkscan calib classifier --campaign out/campaigns/train_* --heldout out/campaigns/test_* \
        --out calib/classifier.yaml [--detector mser] [--config FILE]

1. Every training campaign goes through the runtime pipeline (the shipped trunk model, the
   configured hole detector, the quality gates) exactly as ``barkscan diagnose`` runs it; frame
   results are cached in an SQLite store (``--store``), so a re-run only fits.
2. Labels come from each campaign's ``truth/trees.json`` (the runtime never reads it).
3. The detector's operating point for counting (``min_hole_score``: detections below it are not
   evidence) is chosen by leave-one-out log loss of the poisson-gamma fit over the training trees.
   Both models are then fitted per detector at that cut: folded normals to the healthy /
   infested trees' hpa (thesis ch. 5; stored as refused, with the reason, where they cannot be
   shown to give a CM that grows with hpa) and the poisson-gamma model
   (``runtime.stages.diagnosis.fit_poisson_gamma``): the false-hole rate with its hard-light term
   from the healthy trees (Gamma shape >= 1, soft-light mean at least the floor), the true-hole
   rate from the infested trees given their false holes.
4. On the held-out campaigns both are scored per tree: Brier score, AUC, log loss, reliability
   bins, states (infested / healthy / unknown vs truth), split by the tree's main lighting.
5. The calibration YAML (the fits the service loads at boot) keeps other detectors' fits already
   in it; the training trees and held-out scores go to its evidence file
   (``classifier_evidence.json``, ``offline.classifier_evidence``), where other detectors'
   evidence is kept too; a plot like thesis Fig. 5.1 and a reliability diagram are written next
   to them (``classifier_<detector>.png``, ``_reliability.png``).

``python -m calib.fit_classifier --refit [calib/classifier.yaml]`` (``refit``) fits the models
again from the evidence alone, no detector run, in seconds: the stored training trees at their
stored cut, scored on the stored held-out trees (their frames' areas and shadow shares are kept
for that). Choosing the cut again needs the detections' scores: a full run as above.
"""

from __future__ import annotations

import datetime as dt
import json
import logging
import math
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from offline.classifier_evidence import (
    INLINE_KEYS,
    DetectorEvidence,
    LabelledTree,
    evidence_name,
    load_evidence,
    write_evidence,
)
from runtime.errors import InputError
from runtime.stages.density import density_from_plain
from runtime.stages.diagnosis import (
    CALIBRATION_FORMAT,
    CALIBRATION_VERSION,
    MIN_HEALTHY_SHAPE,
    SAME_MODEL_VERSIONS,
    FoldedNormal,
    FoldedNormalClassifier,
    GammaRate,
    PoissonGammaClassifier,
    PoissonGammaFit,
    Verdict,
    diagnose,
    fit_folded_normal,
    fit_poisson_gamma,
    fit_true_rate,
    fits_to_plain,
)
from runtime.stages.tree import SHADOW_CAP_PCT, TreeEvidence, sun_exposure_m2

log = logging.getLogger(__name__)


class _Undecided:
    """Stand-in classifier while collecting training evidence (no calibration exists yet)."""

    name = "none"
    min_hole_score = 0.0  # every detection is collected; the cut is chosen later

    def __call__(self, ev: TreeEvidence) -> Verdict:
        return Verdict(0.0, 0.0, 0.5)


@dataclass(frozen=True)
class TruthLabel:
    """A simulated tree's truth (``truth/trees.json``): what the fits learn and are scored against."""

    state: str
    lighting: str  # the most common lighting of its frames ("?" when none is recorded)
    density_per_m2: float | None


def read_truth(campaign: Path) -> dict[str, TruthLabel]:
    path = Path(campaign) / "truth" / "trees.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise InputError(f"{path}: labelled campaign needs truth/trees.json ({err})") from err
    out = {}
    for t in data.get("trees", []):
        lights = t.get("lighting") or []
        main = Counter(lights).most_common(1)[0][0] if lights else "?"
        out[t["tree_id"]] = TruthLabel(t["state"], main, t.get("density_per_m2"))
    return out


def collect(campaigns, pipe, store, progress=None) -> list[LabelledTree]:
    """Per tree of every campaign: evidence from the pipeline + the truth label."""
    from offline.diagnose import diagnose_campaign, run_key_for
    from runtime.edges.frames import open_campaign

    trees = []
    for root in campaigns:
        root = Path(root)
        truth = read_truth(root)
        campaign = open_campaign(root, pipe.cfg.frames, default_pixel_format=pipe.calibration.pixel_format)
        p = pipe.with_camera(campaign.calibration)
        run = diagnose_campaign(p, campaign, store, run_key_for(campaign.root, pipe.cfg, pipe.detector_name),
                                on_frame=progress, keep_crops=0)
        for d in run.diagnoses:
            t = truth.get(d.tree_id)
            if t is None:
                log.warning("%s: %s has no truth label, left out", root, d.tree_id)
                continue
            usable = [r for r in run.frames[d.tree_id] if r.usable and r.area_m2 > 0]
            trees.append(LabelledTree(
                root.name, d.tree_id, t.state, t.lighting, t.density_per_m2, d.images, d.frames_total,
                round(d.area_m2, 6), frame_area_m2=tuple(round(r.area_m2, 6) for r in usable),
                frame_shadow=tuple(round(r.exposure.shadow_fraction if r.exposure else 0.0, 5) for r in usable),
                hole_scores=tuple(np.asarray(r.holes.score, float) for r in usable)))
        log.info("%s: %d trees, %d frames processed, %d from the store", root, len(run.diagnoses), run.processed,
                 run.resumed)
    return trees


def at_score(trees: Sequence[LabelledTree], min_score: float) -> list[LabelledTree]:
    """The trees' evidence counting detections with score >= ``min_score`` (what pool() does);
    the per-frame scores are dropped."""
    out = []
    for t in trees:
        n = int(sum(int((s >= min_score).sum()) if min_score > 0 else len(s) for s in t.hole_scores))
        a = t.area_m2
        out.append(replace(t, holes=n, hpa_per_m2=round(n / a, 4) if a > 0 else None, hole_scores=()))
    return out


SCORE_CANDIDATES = (0.0, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9)


def choose_min_score(trees: Sequence[LabelledTree], prior: float = 0.5) -> tuple[float, dict[float, float]]:
    """The detector operating point: the score cut whose poisson-gamma fit predicts held-out
    training trees best (leave-one-out log loss). Returns (cut, {cut: loss}). Leaving a tree out
    refits only its own class, with the full fit's hard-light term, floor and other class kept
    (a full refit per tree costs the light-term grid each time)."""
    from tqdm import tqdm

    losses = {}
    for cut in tqdm(SCORE_CANDIDATES, desc="score cut (leave-one-out)", unit="cut", disable=None):
        ts = [t for t in at_score(trees, cut) if t.area_m2 > 0]
        h, i = [t for t in ts if t.state == "healthy"], [t for t in ts if t.state == "infested"]
        if not h or not i:
            losses[cut] = math.inf
            continue
        try:
            full = fit_gamma(ts)
        except InputError:  # e.g. no hole counted on any infested tree at this cut
            losses[cut] = math.inf
            continue
        ll = []
        for t in ts:
            own = h if t.state == "healthy" else i
            rest = [u for u in own if u is not t]
            if not rest:
                continue
            if own is h:
                gh, gi = _loo_healthy(rest, full), full.infested
            else:
                gh, gi = full.healthy, _loo_infested(rest, full)
            clf = PoissonGammaClassifier(gh, gi, prior, 0.0, full.sun_gain, full.sun_cap_pct)
            cm = min(max(clf(_evidence(t)).confidence, 1e-6), 1 - 1e-6)
            ll.append(-math.log(cm if t.state == "infested" else 1 - cm))
        losses[cut] = round(float(np.mean(ll)), 5) if ll else math.inf
    best = min(losses, key=lambda c: (losses[c], -c))
    return best, losses


def _classes(trees: Sequence[LabelledTree]) -> tuple[list[LabelledTree], list[LabelledTree]]:
    h = [t for t in trees if t.state == "healthy" and t.area_m2 > 0]
    i = [t for t in trees if t.state == "infested" and t.area_m2 > 0]
    if not h or not i:
        raise InputError(f"need healthy and infested training trees with bark seen; have {len(h)} healthy, "
                         f"{len(i)} infested")
    return h, i


def _frames(t: LabelledTree) -> list[tuple[float, float]]:
    """The tree's usable frames as (area, shadow); a tree without per-frame values counts as one
    frame of its whole area in soft light."""
    return list(zip(t.frame_area_m2 or (t.area_m2,), t.frame_shadow or (0.0,)))


def fit_gamma(trees: Sequence[LabelledTree]) -> PoissonGammaFit:
    """The poisson-gamma model (``fit_poisson_gamma``): false holes with their hard-light term
    from the healthy trees, the true-hole rate from the infested ones, the healthy floor."""
    h, i = _classes(trees)
    try:
        return fit_poisson_gamma([t.holes for t in h], [_frames(t) for t in h], [t.holes for t in i],
                                 [_frames(t) for t in i])
    except ValueError as err:
        raise InputError(f"poisson-gamma fit: {err}") from err


def _loo_healthy(rest: Sequence[LabelledTree], full: PoissonGammaFit) -> GammaRate:
    exposure = np.array([sun_exposure_m2(_frames(t), full.sun_gain, full.sun_cap_pct) for t in rest])
    return GammaRate.fit(np.array([t.holes for t in rest]), exposure,
                         floor_area_m2=sum(sun_exposure_m2(_frames(t), 0.0) for t in rest),
                         min_shape=MIN_HEALTHY_SHAPE, min_mean_per_m2=full.healthy_floor_per_m2)


def _loo_infested(rest: Sequence[LabelledTree], full: PoissonGammaFit) -> GammaRate:
    return fit_true_rate([t.holes for t in rest], [sun_exposure_m2(_frames(t), 0.0) for t in rest],
                         [sun_exposure_m2(_frames(t), full.sun_gain, full.sun_cap_pct) for t in rest], full.healthy,
                         start=full.infested)


def fit(trees: Sequence[LabelledTree]) -> dict:
    """Both models' fits (``fits_to_plain``) on trees counted at one score cut (``at_score``);
    the folded normals as the reason they are refused where they cannot be shown monotone; and the
    true-density estimate's recall and false holes per light class (``calib.fit_density``) when
    the trees carry their true density."""
    from calib.fit_density import fit_density

    h, i = _classes(trees)
    fn = fit_folded_normal(np.array([t.hpa_per_m2 for t in h]), np.array([t.hpa_per_m2 for t in i]))
    if isinstance(fn, str):
        log.warning("folded-normal fits refused: %s", fn)
    pg = fit_gamma(trees)
    out = fits_to_plain(fn, (pg.healthy, pg.infested), pg.sun_gain, pg.sun_cap_pct)
    try:  # labelled trees without a true density (not simulated) give no density block, and no estimate
        out["density"] = fit_density(trees)
    except InputError as err:
        log.warning("no density fit (the runtime will give no true-density estimate): %s", err)
    return out


def fit_density_entry(train: Sequence[LabelledTree], heldout: Sequence[LabelledTree]) -> tuple[dict, dict]:
    """The density block from ``train`` and its 90 % coverage on ``heldout`` (``calib.fit_density``)."""
    from calib.fit_density import coverage, fit_density

    block = fit_density(train)
    return block, coverage(density_from_plain(block, "density"), heldout)


def density_coverage(fits: dict, heldout: Sequence[LabelledTree]) -> dict | None:
    """The held-out coverage of the fits' density block (None without a block or held-out trees)."""
    from calib.fit_density import coverage

    if "density" not in fits or not heldout:
        return None
    return coverage(density_from_plain(fits["density"], "density"), heldout)


def _evidence(t: LabelledTree) -> TreeEvidence:
    return TreeEvidence(t.tree_id, t.images, t.frames, t.holes, t.area_m2, t.hpa_per_m2, (), "", None,
                        t.frame_area_m2, t.frame_shadow)


def classifiers(fits: dict, prior: float = 0.5) -> dict:
    """The fits' classifiers by kind; a refused folded-normal fit has none."""
    fn, pg = fits["folded-normal"], fits["poisson-gamma"]
    out: dict = {}
    if "refused" not in fn:
        out["folded-normal"] = FoldedNormalClassifier(FoldedNormal(**fn["healthy"]), FoldedNormal(**fn["infested"]),
                                                      prior)
    out["poisson-gamma"] = PoissonGammaClassifier(GammaRate(pg["healthy"]["shape"], pg["healthy"]["rate_m2"]),
                                                  GammaRate(pg["infested"]["shape"], pg["infested"]["rate_m2"]), prior,
                                                  fits.get("min_hole_score", 0.0), pg.get("sun_gain", 0.0),
                                                  pg.get("sun_cap_pct", SHADOW_CAP_PCT))
    return out


def auc(p: np.ndarray, y: np.ndarray) -> float | None:
    """Mann-Whitney AUC (ties count half); None without both classes."""
    pos, neg = p[y == 1], p[y == 0]
    if not len(pos) or not len(neg):
        return None
    wins = (pos[:, None] > neg[None, :]).sum() + 0.5 * (pos[:, None] == neg[None, :]).sum()
    return float(wins / (len(pos) * len(neg)))


def score(cms: np.ndarray, y: np.ndarray, states: list[str], labels: list[str], bins: int = 5) -> dict:
    eps = 1e-6
    c = np.clip(cms, eps, 1 - eps)
    rel = []
    idx = np.minimum((cms * bins).astype(int), bins - 1)
    for b in range(bins):
        sel = idx == b
        if sel.any():
            rel.append({"bin": f"{b / bins:.1f}-{(b + 1) / bins:.1f}", "trees": int(sel.sum()),
                        "mean_cm": round(float(cms[sel].mean()), 4),
                        "infested_fraction": round(float(y[sel].mean()), 4)})
    a = auc(cms, y)
    return {
        "trees": int(len(y)),
        "brier": round(float(np.mean((cms - y) ** 2)), 5),
        "log_loss": round(float(-np.mean(y * np.log(c) + (1 - y) * np.log(1 - c))), 5),
        "auc": None if a is None else round(a, 4),
        "states": dict(Counter(f"{lab}->{st}" for lab, st in zip(labels, states))),
        "wrong": int(sum(st in ("healthy", "infested") and st != lab for lab, st in zip(labels, states))),
        "unknown": int(sum(st == "unknown" for st in states)),
        "reliability": rel,
    }


def evaluate(fits: dict, trees: Sequence[LabelledTree], cfg) -> dict:
    """Per model: scores on ``trees``, overall and per main lighting; and each tree's CM."""
    out = {}
    for name, clf in classifiers(fits, cfg.prior_infested).items():
        rows = []
        for t in trees:
            d = diagnose(_evidence(t), clf, cfg)
            rows.append((t, d))
        res: dict[str, Any] = {"all": _score_rows(rows)}
        for light in sorted({t.lighting for t in trees}):
            res[light] = _score_rows([r for r in rows if r[0].lighting == light])
        res["per_tree"] = [{"campaign": t.campaign, "tree_id": t.tree_id, "truth": t.state, "lighting": t.lighting,
                            "images": d.images, "holes": d.holes_total, "area_m2": round(d.area_m2, 4),
                            "hpa_per_m2": None if d.hpa_per_m2 is None else round(d.hpa_per_m2, 3),
                            "p_healthy": float(f"{d.p_healthy:.4g}"), "p_infested": float(f"{d.p_infested:.4g}"),
                            "cm": round(d.confidence, 4), "state": d.state} for t, d in rows]
        out[name] = res
    return out


def _score_rows(rows) -> dict:
    cms = np.array([d.confidence for _, d in rows], float)
    y = np.array([1.0 if t.state == "infested" else 0.0 for t, _ in rows])
    return score(cms, y, [d.state for _, d in rows], [t.state for t, _ in rows])


HEADER = ("# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).\n"
          "# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma\n"
          "# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with\n"
          "# their hard-light term and floor; infested = the true holes of an infested tree), as the service\n"
          "# loads them at boot; density = the detector's recall and false holes per light class, from which\n"
          "# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The\n"
          "# training and held-out trees and scores they came from are in the evidence file named below.\n")


def read_calibration(path: Path) -> tuple[dict[str, dict], dict[str, DetectorEvidence]]:
    """The fits per detector in the calibration file ``path`` and their evidence; both empty when
    there is no such file or it is not a calibration."""
    if not path.is_file():
        return {}, {}
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or data.get("format") != CALIBRATION_FORMAT:
        return {}, {}
    fits = {name: {k: v for k, v in entry.items() if k not in INLINE_KEYS}
            for name, entry in (data.get("detectors") or {}).items() if isinstance(entry, dict)}
    version = data.get("version", 1)
    if fits and version not in SAME_MODEL_VERSIONS:  # another model's fits: a file of one version holds one model
        log.warning("%s: version %s fits of %s are of an older model and are not carried into version %d; their "
                    "evidence is kept: refit them (python -m calib.fit_classifier --refit %s)", path, version,
                    ", ".join(fits), CALIBRATION_VERSION, path)
        fits = {}
    return fits, load_evidence(path, data)


def write_calibration(path: Path, detectors: dict[str, dict], evidence: str) -> Path:
    """The fits file the service loads: per detector its fits and ``fitted`` metadata;
    ``evidence`` names the evidence file beside it."""
    data = {"format": CALIBRATION_FORMAT, "version": CALIBRATION_VERSION, "evidence": evidence, "detectors": detectors}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + yaml.safe_dump(data, sort_keys=False, width=120), encoding="utf-8")
    return path


def write(out: Path, detector: str, fits: dict, train: Sequence[LabelledTree], evaluation: dict | None,
          meta: dict, heldout: Sequence[LabelledTree] = ()) -> list[Path]:
    """Merge this detector's fits into the calibration ``out`` and its training trees, held-out
    trees and scores into the evidence file beside it (other detectors kept in both, but fits
    of an older calibration version only in the evidence); draw the plots. Returns the
    calibration, the evidence file and the plots."""
    from offline.charts import BLUE, RED, classifier_plot, reliability_plot

    out = Path(out)
    detectors, evidence = read_calibration(out)
    detectors[detector] = {**fits, "fitted": meta}
    evidence[detector] = DetectorEvidence(tuple(train), evaluation, tuple(heldout))
    evidence_path = out.with_name(evidence_name(out))
    write_calibration(out, detectors, evidence_path.name)
    write_evidence(evidence_path, evidence, out.name)
    import cv2

    written = [out, evidence_path]
    plot = out.with_name(f"{out.stem}_{detector}.png")
    cv2.imwrite(str(plot), classifier_plot(fits, [t.to_plain() for t in train],
                                           title=f"{detector}: hpa of training trees, fitted densities"))
    written.append(plot)
    if evaluation is not None:
        rows = []
        for name, color in (("folded-normal", BLUE), ("poisson-gamma", RED)):
            if name not in evaluation:  # a refused folded-normal fit
                continue
            per = evaluation[name]["per_tree"]
            rows.append((name, np.array([r["cm"] for r in per]),
                         np.array([r["truth"] == "infested" for r in per], float), color))
        rel = out.with_name(f"{out.stem}_{detector}_reliability.png")
        cv2.imwrite(str(rel), reliability_plot(rows))
        written.append(rel)
    return written


def summary(evaluation: dict) -> str:
    lines = [f"{'model':<14} {'subset':<13} {'trees':>5} {'Brier':>7} {'AUC':>6} {'logloss':>8} {'wrong':>5} "
             f"{'unknown':>7}"]
    for name, res in evaluation.items():
        for subset, s in res.items():
            if subset == "per_tree":
                continue
            auc_s = "-" if s["auc"] is None else f"{s['auc']:.3f}"
            lines.append(f"{name:<14} {subset:<13} {s['trees']:>5} {s['brier']:>7.4f} {auc_s:>6} {s['log_loss']:>8.3f} "
                         f"{s['wrong']:>5} {s['unknown']:>7}")
    return "\n".join(lines)



def print_evaluation(evaluation: dict | None) -> None:
    """The held-out summary and one per-tree table per classifier kind, as the CLIs print them."""
    if not evaluation:
        return
    print(summary(evaluation))
    for model in evaluation:
        print()
        print(per_tree_table(evaluation, model))


def per_tree_table(evaluation: dict, model: str) -> str:
    """Held-out trees of one model, thesis table 5.1 style, with whether each meets the aim:
    an infested tree CM >= 0.8, a healthy one CM <= 0.2."""
    lines = [f"{model}: held-out trees",
             f"{'campaign':<12} {'tree':<8} {'truth':<9} {'lighting':<13} {'images':>6} {'holes':>5} {'area_m2':>7} "
             f"{'hpa':>7} {'CM':>6} {'state':<9} aim"]
    met = 0
    rows = evaluation[model]["per_tree"]
    for r in rows:
        ok = r["cm"] >= 0.8 if r["truth"] == "infested" else r["cm"] <= 0.2
        met += ok
        hpa = "-" if r["hpa_per_m2"] is None else f"{r['hpa_per_m2']:.2f}"
        lines.append(f"{r['campaign']:<12} {r['tree_id']:<8} {r['truth']:<9} {r['lighting']:<13} {r['images']:>6} "
                     f"{r['holes']:>5} {r['area_m2']:>7.3f} {hpa:>7} {r['cm']:>6.3f} {r['state']:<9} "
                     f"{'yes' if ok else 'NO'}")
    lines.append(f"aim met by {met} of {len(rows)} trees")
    return "\n".join(lines)


def fit_and_evaluate(train: Sequence[LabelledTree], test: Sequence[LabelledTree], ccfg):
    """Choose the score cut (unless configured), fit both models, score them on ``test``."""
    losses: dict[float, float] = {}
    if ccfg.min_hole_score is not None:
        cut = ccfg.min_hole_score
    else:
        cut, losses = choose_min_score(train, ccfg.prior_infested)
    train, test = at_score(train, cut), at_score(test, cut)
    fits = {"min_hole_score": cut, **fit(train)}
    evaluation = evaluate(fits, test, ccfg) if test else None
    return fits, evaluation, train, test, losses


def run_fit(campaigns, heldout, out, config=None, detector=None, store_path=None, progress=None,
            overrides=None) -> dict:
    from runtime.config import load_config
    from runtime.edges.store import Store
    from runtime.inference.contract import file_sha256
    from runtime.pipeline import Pipeline

    cfg = load_config(config, overrides)  # overrides: config keys over the file (e.g. a candidate model)
    pipe = Pipeline.from_config(cfg, detector, classifier=_Undecided())
    store_path = Path(store_path or "out/calib/frames.sqlite")
    with Store.open(store_path) as store:
        train = collect(campaigns, pipe, store, progress)
        test = collect(heldout, pipe, store, progress) if heldout else []
    fits, evaluation, train, test, losses = fit_and_evaluate(train, test, cfg.classifier)
    meta = {"date": dt.date.today().isoformat(), "detector": pipe.detector_name,
            "segmentation_model": Path(cfg.segmentation.model).name,
            "segmentation_model_sha256": file_sha256(cfg.segmentation.model),
            **({"hole_model": Path(model).name, "hole_model_sha256": file_sha256(model)}
               if (model := cfg.holes.yolo_model(pipe.detector_name)) is not None else {}),
            "train_campaigns": [Path(c).name for c in campaigns],
            "heldout_campaigns": [Path(c).name for c in heldout or []],
            "min_hole_score_loo_log_loss": {str(k): v for k, v in losses.items()},
            "train_trees": {"healthy": sum(t.state == "healthy" for t in train),
                            "infested": sum(t.state == "infested" for t in train)}}
    cov = density_coverage(fits, test)
    if cov is not None:
        meta["density_heldout_coverage_90"] = cov
    files = write(Path(out), pipe.detector_name, fits, train, evaluation, meta, test)
    return {"fits": fits, "evaluation": evaluation, "train": train, "test": test, "files": files}


def refit(calibration: Path, detectors: Sequence[str] | None = None,
          heldout: Mapping[str, Sequence[LabelledTree]] | None = None, config=None) -> dict[str, dict]:
    """Refit detectors' fits (default: every detector with evidence) from the evidence beside
    ``calibration``, with no detector run: the training trees as stored, counted at the cut each
    was fitted at (the cut is kept: choosing it again needs the detections' scores, which only
    ``run_fit`` has); scored on the held-out trees of the evidence, or ``heldout[detector]``
    (trees with their frames' areas and shadow shares). Writes the calibration, the evidence and
    the plots (``write``). Returns per detector what ``run_fit`` returns."""
    from runtime.config import load_config

    ccfg = load_config(config).classifier
    path = Path(calibration)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as err:
        raise InputError(f"{path}: classifier calibration unreadable ({err})") from err
    if not isinstance(data, dict) or data.get("format") != CALIBRATION_FORMAT:
        raise InputError(f"{path}: not a classifier calibration (format must be {CALIBRATION_FORMAT!r})")
    entries = data.get("detectors") or {}
    evidence = load_evidence(path, data)
    out = {}
    for det in detectors or list(evidence):
        if det not in evidence or not evidence[det].trees:
            raise InputError(f"{path}: no training trees for detector {det!r} in its evidence (have: "
                             f"{', '.join(sorted(evidence)) or 'none'}); fit it with barkscan calib classifier")
        found = entries.get(det) if isinstance(entries, dict) else None
        entry: dict[str, Any] = found if isinstance(found, dict) else {}
        if "min_hole_score" not in entry:
            raise InputError(f"{path}: detectors.{det}.min_hole_score: missing; the stored trees are counted at it")
        cut = float(entry["min_hole_score"])
        train = list(evidence[det].trees)
        test = list(heldout[det]) if heldout and det in heldout else list(evidence[det].heldout)
        if not test:
            log.warning("%s: no held-out trees for %s in the evidence: the refit is not scored", path, det)
        fits = {"min_hole_score": cut, **fit(train)}
        evaluation = evaluate(fits, test, ccfg) if test else None
        meta = {**(entry.get("fitted") or {}), "date": dt.date.today().isoformat(),
                "refit": f"from {evidence_name(path)} (no detector run); training trees counted at min_hole_score "
                         f"{cut:g}, the cut of the fit before (its min_hole_score_loo_log_loss, if any, is of that "
                         f"fit's model)",
                "train_trees": {"healthy": sum(t.state == "healthy" for t in train),
                                "infested": sum(t.state == "infested" for t in train)}}
        cov = density_coverage(fits, test)
        if cov is not None:
            meta["density_heldout_coverage_90"] = cov
        files = write(path, det, fits, train, evaluation, meta, test)
        out[det] = {"fits": fits, "evaluation": evaluation, "train": train, "test": test, "files": files}
    return out


def run_score(heldout, config=None, detector=None, store_path=None, progress=None, overrides=None) -> dict:
    """Score the configured calibration file's fits for ``detector``, unchanged, on labelled
    ``heldout`` campaigns (frames from the store where it has them); ``overrides``: config keys
    over the file."""
    import dataclasses

    from runtime.config import load_config
    from runtime.edges.store import Store
    from runtime.pipeline import Pipeline
    from runtime.stages.diagnosis import KINDS, load_classifier

    cfg = load_config(config, overrides)
    name = detector or cfg.holes.detector
    load_classifier(cfg.classifier, name)  # the runtime's own checks of the file: format, detector, the fit in use
    path = Path(cfg.classifier.calibration)
    entry = yaml.safe_load(path.read_text(encoding="utf-8"))["detectors"][name]
    for kind in KINDS:  # and every other kind's numbers, except a fit refused when it was made (scored as refused)
        if kind != cfg.classifier.kind and not (isinstance(entry.get(kind), dict) and "refused" in entry[kind]):
            load_classifier(dataclasses.replace(cfg.classifier, kind=kind), name)
    fits = {k: v for k, v in entry.items() if k not in INLINE_KEYS}  # a calibration from before the split
    pipe = Pipeline.from_config(cfg, name, classifier=_Undecided())  # models load once the fits are known good
    with Store.open(Path(store_path or "out/calib/frames.sqlite")) as store:
        test = collect(heldout, pipe, store, progress)
    cut = cfg.classifier.min_hole_score
    if cut is None:
        cut = fits.get("min_hole_score", 0.0)
    test = at_score(test, cut)
    return {"calibration": str(path), "detector": pipe.detector_name, "fits": {**fits, "min_hole_score": cut},
            "test": test, "evaluation": evaluate({**fits, "min_hole_score": cut}, test, cfg.classifier)}


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m calib.fit_classifier --refit [CALIBRATION] [--detector D ...]``: refit from the
    evidence (``refit``) and print the scores."""
    import argparse

    p = argparse.ArgumentParser(prog="python -m calib.fit_classifier", description=main.__doc__)
    p.add_argument("--refit", nargs="?", const="calib/classifier.yaml", metavar="CALIBRATION", required=True,
                   help="calibration to refit from its evidence file (default calib/classifier.yaml)")
    p.add_argument("--detector", nargs="*", help="detectors to refit (default: every one with evidence)")
    p.add_argument("--config", help="config YAML (prior, CM thresholds; default: the embedded default)")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    for det, res in refit(Path(args.refit), args.detector, config=args.config).items():
        pg = res["fits"]["poisson-gamma"]
        h, i = pg["healthy"], pg["infested"]
        print(f"{det}: min_hole_score {res['fits']['min_hole_score']}; false holes {h['mean_per_m2']:.4g}/m2 "
              f"(shape {h['shape']:.3g}, floor {pg['healthy_floor_per_m2']:.4g}), x exp({pg['sun_gain']:g} x "
              f"min(shadow%, {pg['sun_cap_pct']:g})) in hard light; true holes {i['mean_per_m2']:.4g}/m2 "
              f"(shape {i['shape']:.3g})")
        print_evaluation(res["evaluation"])
        cov = density_coverage(res["fits"], res["test"])
        if cov is not None:
            print(f"{det}: true density, 90 % interval covers held-out infested trees: {cov}")
        print("wrote " + ", ".join(str(f) for f in res["files"]))
    return 0


__all__ = ["LabelledTree", "TruthLabel", "run_fit", "run_score", "fit", "evaluate", "score", "auc", "collect",
           "read_truth", "read_calibration", "write", "write_calibration", "summary", "per_tree_table", "refit"]


if __name__ == "__main__":
    raise SystemExit(main())
