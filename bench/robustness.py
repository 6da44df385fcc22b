"""Robustness across looks: the trunk and hole models scored per simulator family.

    python -m bench.robustness --frames 25 --seed 700000 --out docs/robustness \\
        --seg shipped=models/trunk-lraspp-mnv3.onnx --seg new=out/seg/all.onnx \\
        --seg-heldout bark:flakes=out/seg/no-flakes.onnx \\
        --yolo shipped=models/holes-yolov7-tiny.onnx --yolo new=out/holes/new.onnx

The frames form a balanced design over the three family axes of ``sim.families`` (bark,
background, lighting): frame ``i`` gets ``BARK[i % nb]``, ``LIGHTING[(i + i // nb) % nl]`` and
``BACKGROUND[(i + 2 * (i // nb)) % ng]``, camera jitter on, every third tree healthy. Seeds start at
``--seed`` and must stay away from every seed used for training (the dataset writers use small
seeds; the other benches 500000.. and 900000..).

Scores, each per family value:

* **trunk**: mIoU (thesis ch. 3.3) of the runtime stage's mask (``TrunkSegmenter``, given the
  frame's LiDAR distance) against the simulator's exact mask, and the bark-area ratio
  (runtime mask / true mask pixels; 1.6 means a background trunk merged in).
* **holes**: precision / recall / F1 at the classifier's counting cut (``min_hole_score`` of the
  detector in ``calib/classifier.yaml``), with the TRUE trunk mask and the physics hole radius,
  so this is the hole detector alone; matching as ``offline.evaluate``.
* **hard negatives**: false holes per m2 of bark on the held-out real bark scans
  (``sim.families`` textures marked heldout), rendered hole-free at their physical scale.
* **frame gates**: what the runtime's exposure gates (``runtime.stages.quality``: clipped, too
  dark, holes vs noise, blurred; the defaults, ``--min-sharpness`` / ``--min-hole-cnr`` to try a
  gate) refuse per family on the true trunk mask, with the medians of the two measures: a gate
  that refuses one bark's sharp, well-exposed frames is a robustness bug
  (``docs/quality-2026-12-25-sharpness-gate.md``).

``--heldout-photo-frames N`` adds N frames before the real panoramas of role ``heldout``
(``sim.scans.PHOTO_BACKGROUNDS``: never drawn into training data), a row of their own
(``background:photo (heldout panoramas)``) beside ``background:photo`` (the train panoramas); their
``scan`` trees wear the held-out bark scans, so the row ``real and unseen: ...`` is a frame made of
real material only (photo-scanned bark before a photographed background), none of it seen in
training: the nearest the project comes to a real photo.

``--seg-heldout AXIS:FAMILY=MODEL`` names a model trained without that family (leave one family
out); the held-out table then puts its score on that family beside the in-family score of the
first ``--seg`` model (trained on all families) and the gap. ``--yolo-heldout`` likewise.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import logging
import math
import statistics
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import yaml

from offline.evaluate import DEFAULT_TOLERANCE_PX, MatchCounts, match_holes
from runtime.records import Holes, TrunkMask
from runtime.stages.holes.geometry import expected_hole_radius_px
from runtime.stages.quality import EXPOSURE_GATES
from sim.visibility import VISIBLE, hole_contrast

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parent.parent
CALIBRATION = ROOT / "calib" / "classifier.yaml"
DEFAULT_SEED = 700000
AXES = ("bark", "background", "lighting")
CALIB_NAME = {"MSER": "mser", "YOLOv7": "yolov7", "YOLOv7+MSER": "fusion"}


@dataclass(frozen=True)
class PlannedFrame:
    seed: int
    bark: str
    background: str
    lighting: str
    state: str
    photos: str = "train"  # the panoramas a photo background draws from: the train or the heldout ones

    def family(self, axis: str) -> str:
        return str(getattr(self, axis))


def frame_plan(seed: int, count: int) -> list[PlannedFrame]:
    """The balanced design (module docstring)."""
    from sim.camera import LIGHTINGS
    from sim.families import BACKGROUND_FAMILIES, BARK_FAMILIES

    nb = len(BARK_FAMILIES)
    plan = []
    for i in range(count):
        plan.append(PlannedFrame(
            seed + i,
            BARK_FAMILIES[i % nb],
            BACKGROUND_FAMILIES[(i + 2 * (i // nb)) % len(BACKGROUND_FAMILIES)],
            LIGHTINGS[(i + i // nb) % len(LIGHTINGS)],
            "healthy" if i % 3 == 2 else "infested",
        ))
    return plan


@dataclass(frozen=True)
class TestFrame:
    plan: PlannedFrame
    rgb: np.ndarray
    mask: np.ndarray
    truth: Holes
    distance_m: float
    fx_px: float
    fy_px: float

    @property
    def hole_radius_px(self) -> float:
        return expected_hole_radius_px(self.fx_px, self.distance_m)

    @functools.cached_property
    def contrast(self) -> np.ndarray:
        """Per true hole: its contrast to the bark around it (``sim.visibility.hole_contrast``; NaN where
        it cannot be measured), once per frame for every detector."""
        return hole_contrast(self.rgb, np.asarray(self.truth.xy_px, float), np.asarray(self.truth.radius_px, float))

    @property
    def visible(self) -> np.ndarray:
        """Per true hole: visible in the frame (contrast >= ``VISIBLE``, as ``sim.visibility.visible``)."""
        return np.nan_to_num(self.contrast, nan=-np.inf) >= VISIBLE


def classic_plan(seed: int, count: int) -> list[PlannedFrame]:
    """Frames of today's look (``FamilyMix.classic()``: plates, forest, no jitter), lightings in turn:
    a model trained for robustness must not lose what the shipped one could do."""
    from sim.camera import LIGHTINGS

    return [PlannedFrame(seed + i, "classic", "classic", LIGHTINGS[i % len(LIGHTINGS)],
                         "healthy" if i % 3 == 2 else "infested") for i in range(count)]


HELDOUT_PHOTOS = "background:photo (heldout panoramas)"  # the key of the --heldout-photo-frames frames
ALL_REAL = "real and unseen: heldout scan bark before a heldout panorama"  # their scan trees


def heldout_photo_plan(seed: int, count: int) -> list[PlannedFrame]:
    """Frames before the real panoramas that no model was trained with (``sim.scans`` role heldout):
    photo background, bark and lighting balanced as ``frame_plan``, every third tree healthy; their
    scan trees wear the held-out bark scans."""
    from sim.camera import LIGHTINGS
    from sim.families import BARK_FAMILIES

    nb = len(BARK_FAMILIES)
    return [PlannedFrame(seed + i, BARK_FAMILIES[i % nb], "photo", LIGHTINGS[(i + i // nb) % len(LIGHTINGS)],
                         "healthy" if i % 3 == 2 else "infested", photos="heldout") for i in range(count)]


def render(p: PlannedFrame) -> TestFrame:
    from sim import random_frame
    from sim.families import FamilyMix, heldout_photos, heldout_textures, train_photos, train_textures

    if p.bark == "classic":
        mix = None
    else:
        mix = FamilyMix(bark=(p.bark,), background=(p.background,), lighting=(p.lighting,), camera_jitter=True,
                        photos=heldout_photos() if p.photos == "heldout" else train_photos(),
                        textures=heldout_textures() if p.photos == "heldout" else train_textures())
    f = random_frame(p.seed, state=p.state, lighting=p.lighting, families=mix)
    return TestFrame(p, f.rgb, f.trunk_mask.astype(bool), Holes.from_circles(f.holes, "truth"), f.distance_m,
                     f.camera.fx_px, f.camera.fy_px)


def load_frames(plan: list[PlannedFrame], cache: Path | None) -> list[TestFrame]:
    frames = []
    for p in plan:
        tag = "" if p.photos == "train" else "_heldout-photos-and-scans"
        path = cache / f"{p.seed}_{p.bark}_{p.background}_{p.lighting}_{p.state}{tag}.npz" if cache else None
        if path is not None and path.exists():
            z = np.load(path)
            frames.append(TestFrame(p, z["rgb"], z["mask"], Holes.from_circles(z["holes"], "truth"),
                                    float(z["distance_m"]), float(z["fx_px"]), float(z["fy_px"])))
            continue
        t0 = time.perf_counter()
        f = render(p)
        log.info("rendered %s in %.2f s", p, time.perf_counter() - t0)
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            np.savez_compressed(path, rgb=f.rgb, mask=f.mask, holes=f.truth.circles, distance_m=f.distance_m,
                                fx_px=f.fx_px, fy_px=f.fy_px)
        frames.append(f)
    return frames


# ---------------------------------------------------------------------------------------- trunk


@dataclass
class SegScores:
    iou: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    area_ratio: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))

    def add(self, keys: list[str], iou: float, ratio: float) -> None:
        for k in keys:
            self.iou[k].append(iou)
            self.area_ratio[k].append(ratio)

    def miou(self, key: str) -> float:
        v = self.iou.get(key, [])
        return float(np.mean(v)) if v else math.nan


def _keys(p: PlannedFrame) -> list[str]:
    if p.bark == "classic":
        return ["classic", f"classic:{p.lighting}"]
    if p.photos == "heldout":  # not part of the balanced design's rows
        return [HELDOUT_PHOTOS] + ([ALL_REAL] if p.bark == "scan" else [])
    return ["all"] + [f"{axis}:{p.family(axis)}" for axis in AXES]


def mask_iou(pred: np.ndarray, truth: np.ndarray) -> float:
    union = np.logical_or(pred, truth).sum()
    return float(np.logical_and(pred, truth).sum() / union) if union else 1.0


def segment(segmenter, f: TestFrame) -> TrunkMask:
    """The runtime stage, given what the frame knows: the LiDAR distance and the intrinsics."""
    from runtime.records import Intrinsics

    h, w = f.rgb.shape[:2]
    intr = Intrinsics(fx_px=f.fx_px, fy_px=f.fy_px, cx_px=w / 2, cy_px=h / 2, width_px=w, height_px=h)
    return segmenter(f.rgb, f.distance_m, intr)


def score_segmenter(model: Path, frames: list[TestFrame], threads: int) -> SegScores:
    from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter

    seg = TrunkSegmenter(SegmentationConfig(model=model, threads=threads))
    out = SegScores()
    for f in frames:
        m = segment(seg, f).mask.astype(bool)
        if m.shape != f.mask.shape:
            m = cv2.resize(m.astype(np.uint8), f.mask.shape[::-1], interpolation=cv2.INTER_NEAREST).astype(bool)
        ratio = float(m.sum() / max(1, f.mask.sum()))
        out.add(_keys(f.plan), mask_iou(m, f.mask), ratio)
    return out


# ---------------------------------------------------------------------------------------- holes


def counting_cut(detector: str, calibration: Path = CALIBRATION) -> float:
    data = yaml.safe_load(calibration.read_text())
    fits = (data.get("detectors") or {}).get(CALIB_NAME[detector]) or {}
    return float(fits.get("min_hole_score", 0.0))


def true_trunk(f: TestFrame) -> TrunkMask:
    from bench.hole_accuracy import trunk_from_mask

    rows = np.count_nonzero(f.mask.any(axis=1))
    width = f.mask.sum() / max(1, rows)
    return trunk_from_mask(f.mask, float(width), float(rows))


def make_detector(name: str, yolo: Path | None, threads: int, downscale: str = "linear"):
    """``downscale``: holes.yolov7.downscale of the YOLOv7 (and fusion) detector."""
    from bench.hole_accuracy import DETECTORS, YOLO_MODEL

    det = DETECTORS[name](threads, yolo or YOLO_MODEL)
    yolo_det: Any = getattr(det, "yolo", det) if name != "MSER" else None
    if yolo_det is not None and downscale != yolo_det.config.downscale:
        yolo_det.config = dataclasses.replace(yolo_det.config, downscale=downscale)
    return det


@dataclass
class HoleScores:
    counts: dict[str, MatchCounts] = field(default_factory=lambda: defaultdict(MatchCounts))  # at the counting cut
    uncut: dict[str, MatchCounts] = field(default_factory=lambda: defaultdict(MatchCounts))  # every detection
    ms: list[float] = field(default_factory=list)
    # visible holes (sim/visibility.py): [found at the cut, found by any detection, how many]
    vis: dict[str, list[int]] = field(default_factory=lambda: defaultdict(lambda: [0, 0, 0]))
    # the same per contrast band (CONTRAST_BANDS), keyed "families" / "classic" then the band's label
    by_contrast: dict[str, list[int]] = field(default_factory=lambda: defaultdict(lambda: [0, 0, 0]))

    def add(self, keys: list[str], c: MatchCounts, uncut: MatchCounts | None = None,
            vis: tuple[int, int, int] = (0, 0, 0)) -> None:
        for k in keys:
            self.counts[k] = self.counts[k] + c
            if uncut is not None:
                self.uncut[k] = self.uncut[k] + uncut
            self.vis[k] = [a + b for a, b in zip(self.vis[k], vis)]

    def visible_recall(self, key: str, uncut: bool = False) -> float:
        found_cut, found_any, n = self.vis.get(key, [0, 0, 0])
        return (found_any if uncut else found_cut) / n if n else float("nan")

    def band_recall(self, key: str, uncut: bool = False) -> float:
        found_cut, found_any, n = self.by_contrast.get(key, [0, 0, 0])
        return (found_any if uncut else found_cut) / n if n else float("nan")


# contrast bands of the visible holes (label, lower bound inclusive, upper bound exclusive): where the misses are
CONTRAST_BANDS: tuple[tuple[str, float, float], ...] = (
    ("1-2", 1.0, 2.0), ("2-3", 2.0, 3.0), ("3-5", 3.0, 5.0), (">=5", 5.0, math.inf))


def band_counts(contrast: np.ndarray, hit_cut: np.ndarray, hit_any: np.ndarray) -> dict[str, tuple[int, int, int]]:
    """Per contrast band: (found at the cut, found by any detection, holes in the band); NaN contrast is in none."""
    c = np.nan_to_num(contrast, nan=-np.inf)
    out = {}
    for label, lo, hi in CONTRAST_BANDS:
        sel = (c >= lo) & (c < hi)
        out[label] = (int((hit_cut & sel).sum()), int((hit_any & sel).sum()), int(sel.sum()))
    return out


def score_detector(detector, frames: list[TestFrame], cut: float, tolerance_px: float) -> HoleScores:
    out = HoleScores()
    for f in frames:
        t0 = time.perf_counter()
        found = detector(f.rgb, true_trunk(f), f.hole_radius_px)
        out.ms.append((time.perf_counter() - t0) * 1000)
        counted = found[found.score >= cut]
        at_cut, every = match_holes(counted, f.truth, tolerance_px), match_holes(found, f.truth, tolerance_px)
        seen = f.visible
        hit_cut, hit_any = (np.zeros(len(seen), bool) for _ in range(2))
        hit_cut[at_cut.pairs[:, 1]] = True
        hit_any[every.pairs[:, 1]] = True
        out.add(_keys(f.plan), at_cut.counts, every.counts,
                (int((hit_cut & seen).sum()), int((hit_any & seen).sum()), int(seen.sum())))
        group = ("classic" if f.plan.bark == "classic" else
                 "heldout photos" if f.plan.photos == "heldout" else "families")
        for label, counts in band_counts(f.contrast, hit_cut, hit_any).items():
            key = f"{group} {label}"
            out.by_contrast[key] = [a + b for a, b in zip(out.by_contrast[key], counts)]
    return out


def hard_negative_rate(detector, cut: float, seed: int, frames_per_texture: int) -> dict[str, float]:
    """False holes per m2 of real hole-free bark, per held-out texture (and 'all'), at the counting cut
    and, as 'TEXTURE (uncut)', every detection."""
    from sim.families import hard_negative_frames, heldout_textures

    holes: dict[str, int] = defaultdict(int)
    area: dict[str, float] = defaultdict(float)
    for tex in heldout_textures():
        for k, f in enumerate(hard_negative_frames(tex, count=frames_per_texture, seed=seed)):
            mask = f.trunk_mask.astype(bool)
            rows = np.count_nonzero(mask.any(axis=1))
            width = mask.sum() / max(1, rows)
            trunk = TrunkMask(mask, _bbox(mask), float(width), float(rows), float(mask.mean()))
            found = detector(f.rgb, trunk, expected_hole_radius_px(f.camera.fx_px, f.distance_m))
            n = int((found.score >= cut).sum())
            a = 0.5 * math.pi * f.distance_m**2 * width * rows / (f.camera.fx_px * f.camera.fy_px)
            for key in (tex, "all"):
                holes[key] += n
                holes[key + " (uncut)"] += len(found)
                area[key] += a
                area[key + " (uncut)"] += a
            log.info("hard negative %s #%d: %d holes on %.2f m2", tex, k, n, a)
    return {k: holes[k] / area[k] for k in area if area[k] > 0}


def output_path(out: Path, suffix: str) -> Path:
    """OUT + suffix: a dot inside OUT's name is part of the name (``p3-at-0.65`` -> ``p3-at-0.65.md``,
    where ``with_suffix`` wrote ``p3-at-0.md``); an OUT already ending in .md or .json loses that end."""
    name = out.name
    for known in (".md", ".json"):
        if name.endswith(known):
            name = name[: -len(known)]
            break
    return out.with_name(name + suffix)


GATE_KINDS = EXPOSURE_GATES  # the reasons check_exposure gives, in its order


@dataclass
class GateCounts:
    """Frames of one family and how many each exposure gate refused (first failing gate)."""

    frames: int = 0
    refused: dict[str, int] = field(default_factory=lambda: dict.fromkeys(GATE_KINDS, 0))
    sharpness: list[float] = field(default_factory=list)
    hole_cnr: list[float] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        return {"frames": self.frames, **self.refused, "sharpness_median": _median(self.sharpness),
                "hole_cnr_median": _median(self.hole_cnr)}


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else math.nan


def score_gates(frames: list[TestFrame], min_sharpness: float | None = None,
                min_hole_cnr: float | None = None) -> dict[str, GateCounts]:
    """The runtime's exposure gates on each frame's true trunk mask (with its expected hole radius),
    per family key (``_keys``); ``min_sharpness`` / ``min_hole_cnr`` replace the default blur and
    noise gates (None: the runtime defaults)."""
    from runtime.stages.quality import QualityConfig, check_exposure, measure_exposure

    cfg = QualityConfig()
    if min_sharpness is not None:
        cfg = dataclasses.replace(cfg, min_sharpness=min_sharpness)
    if min_hole_cnr is not None:
        cfg = dataclasses.replace(cfg, min_hole_cnr=min_hole_cnr)
    out: dict[str, GateCounts] = defaultdict(GateCounts)
    for f in frames:
        stats = measure_exposure(f.rgb, f.mask, cfg, f.hole_radius_px)
        reason = check_exposure(stats, cfg)
        kind = next((k for k in GATE_KINDS if reason is not None and reason.startswith(k)), None)
        if reason is not None and kind is None:
            raise ValueError(f"frame {f.plan.seed}: exposure gate reason {reason!r} is none of {GATE_KINDS}")
        for key in _keys(f.plan):
            g = out[key]
            g.frames += 1
            g.sharpness.append(stats.sharpness)
            g.hole_cnr.append(stats.hole_cnr)
            if kind is not None:
                g.refused[kind] += 1
    return dict(out)


def gate_table(gates: dict[str, GateCounts], keys: list[str]) -> list[str]:
    out = ["| family | frames | " + " | ".join(f"refused: {k}" for k in GATE_KINDS)
           + " | sharpness median | hole CNR median |", "| --- | ---: |" + " ---: |" * (len(GATE_KINDS) + 2)]
    for k in ["all"] + keys:
        g = gates.get(k, GateCounts())
        out.append(f"| {k} | {g.frames} | " + " | ".join(str(g.refused[n]) for n in GATE_KINDS)
                   + f" | {_median(g.sharpness):.2f} | {_median(g.hole_cnr):.0f} |")
    return out


def _bbox(mask: np.ndarray) -> tuple[int, int, int, int]:
    ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if len(xs) == 0:
        return (0, 0, 0, 0)
    return (int(xs[0]), int(ys[0]), int(xs[-1]) + 1, int(ys[-1]) + 1)


# ---------------------------------------------------------------------------------------- report


def _named(values: list[str], what: str) -> list[tuple[str, Path]]:
    out = []
    for v in values:
        name, sep, path = v.partition("=")
        if not sep or not name or not path:
            raise SystemExit(f"{what} {v!r}: expected NAME=PATH")
        if not Path(path).is_file():
            raise SystemExit(f"{what} {v!r}: no such file {path}")
        out.append((name, Path(path)))
    return out


def _family_keys(frames: list[TestFrame]) -> list[str]:
    keys = []
    fam = [f for f in frames if f.plan.bark != "classic" and f.plan.photos == "train"]
    for axis in AXES:
        keys += sorted({f"{axis}:{f.plan.family(axis)}" for f in fam})
    if any(f.plan.photos == "heldout" for f in frames):
        keys.append(HELDOUT_PHOTOS)
    if any(f.plan.photos == "heldout" and f.plan.bark == "scan" for f in frames):
        keys.append(ALL_REAL)
    if any(f.plan.bark == "classic" for f in frames):
        keys += ["classic"] + sorted({f"classic:{f.plan.lighting}" for f in frames if f.plan.bark == "classic"})
    return keys


def seg_table(results: dict[str, SegScores], keys: list[str]) -> list[str]:
    names = list(results)
    out = ["| family | frames | " + " | ".join(f"{n} mIoU | {n} area ratio" for n in names) + " |",
           "| --- | --- |" + " --- | --- |" * len(names)]
    for k in ["all"] + keys:
        n = len(next(iter(results.values())).iou.get(k, []))
        cells = []
        for r in results.values():
            ratio = r.area_ratio.get(k, [])
            cells.append(f"{r.miou(k):.3f} | {statistics.median(ratio) if ratio else math.nan:.2f}")
        out.append(f"| {k} | {n} | " + " | ".join(cells) + " |")
    return out


def hole_table(results: dict[str, HoleScores], keys: list[str], uncut: bool = False) -> list[str]:
    names = list(results)
    out = ["| family | holes | " + " | ".join(f"{n} P / R / F1" for n in names) + " |",
           "| --- | --- |" + " --- |" * len(names)]
    for k in ["all"] + keys:
        first = next(iter(results.values())).counts.get(k, MatchCounts())
        cells = []
        for r in results.values():
            c = (r.uncut if uncut else r.counts).get(k, MatchCounts())
            cells.append(f"{c.precision:.2f} / {c.recall:.2f} / {c.f1:.2f}")
        out.append(f"| {k} | {first.tp + first.fn} | " + " | ".join(cells) + " |")
    return out


def heldout_seg_table(base: SegScores, heldout: dict[str, SegScores]) -> list[str]:
    out = ["| held-out family | frames | in-family mIoU (all-family model) | held-out mIoU (model without it) | gap |",
           "| --- | --- | --- | --- | --- |"]
    for key, r in heldout.items():
        a, b = base.miou(key), r.miou(key)
        out.append(f"| {key} | {len(r.iou.get(key, []))} | {a:.3f} | {b:.3f} | {a - b:+.3f} |")
    return out


def heldout_hole_table(base: HoleScores, heldout: dict[str, HoleScores], uncut: bool = False) -> list[str]:
    out = ["| held-out family | holes | in-family P / R / F1 | held-out P / R / F1 | F1 gap | "
           "visible holes: in-family R / held-out R |",
           "| --- | --- | --- | --- | --- | --- |"]
    for key, r in heldout.items():
        a, b = ((x.uncut if uncut else x.counts).get(key, MatchCounts()) for x in (base, r))
        out.append(f"| {key} | {b.tp + b.fn} | {a.precision:.2f} / {a.recall:.2f} / {a.f1:.2f} | "
                   f"{b.precision:.2f} / {b.recall:.2f} / {b.f1:.2f} | {a.f1 - b.f1:+.2f} | "
                   f"{base.visible_recall(key, uncut):.2f} / {r.visible_recall(key, uncut):.2f} |")
    return out


def visible_table(results: dict[str, HoleScores], keys: list[str]) -> list[str]:
    """Recall on the holes that can be seen (contrast >= 1 to their surroundings, sim/visibility.py)."""
    names = list(results)
    out = ["| family | visible holes / all | " + " | ".join(f"{n} R at the cut / uncut" for n in names) + " |",
           "| --- | --- |" + " --- |" * len(names)]
    first = next(iter(results.values()))
    for k in ["all"] + keys:
        c = first.counts.get(k, MatchCounts())
        cells = [f"{r.visible_recall(k):.2f} / {r.visible_recall(k, uncut=True):.2f}" for r in results.values()]
        out.append(f"| {k} | {first.vis.get(k, [0, 0, 0])[2]} / {c.tp + c.fn} | " + " | ".join(cells) + " |")
    return out


def contrast_table(results: dict[str, HoleScores]) -> list[str]:
    """Recall of the visible holes per contrast band, the families' frames and the first look's apart:
    whether a detector misses faint holes or clear ones too."""
    names = list(results)
    first = next(iter(results.values()))
    out = ["| frames | contrast | visible holes (share) | " + " | ".join(f"{n} R at the cut / uncut" for n in names)
           + " |", "| --- | --- | --- |" + " --- |" * len(names)]
    for group in ("families", "heldout photos", "classic"):
        total = sum(first.by_contrast.get(f"{group} {label}", [0, 0, 0])[2] for label, _, _ in CONTRAST_BANDS)
        if not total:
            continue
        for label, _, _ in CONTRAST_BANDS:
            key = f"{group} {label}"
            n = first.by_contrast.get(key, [0, 0, 0])[2]
            cells = [f"{r.band_recall(key):.2f} / {r.band_recall(key, uncut=True):.2f}" for r in results.values()]
            out.append(f"| {group} | {label} | {n} ({n / total:.0%}) | " + " | ".join(cells) + " |")
    return out


def _heldout_arg(values: list[str], what: str) -> list[tuple[str, Path]]:
    out = []
    for key, path in _named(values, what):
        axis, sep, fam = key.partition(":")
        if not sep or axis not in AXES:
            raise SystemExit(f"{what} {key!r}: expected AXIS:FAMILY with AXIS one of {', '.join(AXES)}")
        out.append((key, path))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.robustness", description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=25, help="test frames (default 25: 5 per family value)")
    p.add_argument("--seed", type=int, default=DEFAULT_SEED, help=f"first frame seed (default {DEFAULT_SEED})")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seg", action="append", default=[], metavar="NAME=ONNX", help="trunk model to score (repeat)")
    p.add_argument("--seg-heldout", action="append", default=[], metavar="AXIS:FAMILY=ONNX")
    p.add_argument("--yolo", action="append", default=[], metavar="NAME=ONNX", help="YOLOv7 hole model (repeat)")
    p.add_argument("--yolo-heldout", action="append", default=[], metavar="AXIS:FAMILY=ONNX")
    p.add_argument("--mser", action="store_true", help="also score MSER and the fusion (with the first --yolo)")
    p.add_argument("--classic-frames", type=int, default=0, metavar="N",
                   help="also score N frames of today's look (no families, no jitter; seeds from --seed + 100000)")
    p.add_argument("--heldout-photo-frames", type=int, default=0, metavar="N",
                   help="also score N frames before the held-out real panoramas (no model saw them; seeds from "
                        "--seed + 200000), a row of their own")
    p.add_argument("--hard-negatives", type=int, default=0, metavar="N",
                   help="also render N hole-free frames per held-out real bark scan (default 0 = skip)")
    p.add_argument("--calibration", type=Path, default=CALIBRATION, help="where the counting cuts come from")
    p.add_argument("--min-sharpness", type=float, metavar="X",
                   help="blur gate for the frame-gate table (default: the runtime's, quality.min_sharpness)")
    p.add_argument("--min-hole-cnr", type=float, metavar="X",
                   help="noise gate for the frame-gate table (default: the runtime's, quality.min_hole_cnr)")
    p.add_argument("--tolerance-px", type=float, default=DEFAULT_TOLERANCE_PX)
    p.add_argument("--cache", type=Path, help="keep rendered frames here (.npz) for the next run")
    p.add_argument("--downscale", choices=("linear", "area"), default="linear",
                   help="holes.yolov7.downscale for the YOLOv7 and fusion detectors (default linear)")
    p.add_argument("--out", type=Path, required=True,
                   help="writes OUT.md and OUT.json (a dot in OUT stays: p3-at-0.65 -> p3-at-0.65.md)")
    args = p.parse_args(argv)
    if args.frames < 1 or args.threads < 1:
        p.error("--frames and --threads must be >= 1")
    if args.classic_frames < 0 or args.heldout_photo_frames < 0 or args.hard_negatives < 0:
        p.error("--classic-frames, --heldout-photo-frames and --hard-negatives must be >= 0")
    if args.min_sharpness is not None and not 0.0 <= args.min_sharpness <= 10.0:
        p.error(f"--min-sharpness must be within 0..10, got {args.min_sharpness:g}")
    if args.min_hole_cnr is not None and not 0.0 <= args.min_hole_cnr <= 1000.0:
        p.error(f"--min-hole-cnr must be within 0..1000, got {args.min_hole_cnr:g}")
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    cv2.setNumThreads(args.threads)
    segs, yolos = _named(args.seg, "--seg"), _named(args.yolo, "--yolo")
    seg_ho, yolo_ho = _heldout_arg(args.seg_heldout, "--seg-heldout"), _heldout_arg(args.yolo_heldout, "--yolo-heldout")

    frames = load_frames(frame_plan(args.seed, args.frames) + classic_plan(args.seed + 100000, args.classic_frames)
                         + heldout_photo_plan(args.seed + 200000, args.heldout_photo_frames), args.cache)
    keys = _family_keys(frames)
    md = [f"# Robustness per family ({args.frames} sim frames, seeds {args.seed}..{args.seed + args.frames - 1}, "
          f"camera jitter on; {args.classic_frames} frames of today's look; "
          f"{sum(len(f.truth) for f in frames)} true holes)", ""]
    js: dict = {"frames": len(frames), "seed": args.seed}

    seg_res = {name: score_segmenter(path, frames, args.threads) for name, path in segs}
    seg_ho_res = {key: score_segmenter(path, frames, args.threads) for key, path in seg_ho}
    if seg_res:
        md += ["## Trunk segmentation (runtime stage mask vs exact mask)", ""] + seg_table(seg_res, keys) + [""]
        js["seg"] = {n: {k: r.miou(k) for k in ["all"] + keys} for n, r in seg_res.items()}
    if seg_ho_res and seg_res:
        md += ["### Held-out families (leave one family out)", ""]
        md += heldout_seg_table(next(iter(seg_res.values())), seg_ho_res) + [""]
        js["seg_heldout"] = {k: r.miou(k) for k, r in seg_ho_res.items()}

    hole_res: dict[str, HoleScores] = {}
    cut_y = counting_cut("YOLOv7", args.calibration)
    for name, path in yolos:
        det = make_detector("YOLOv7", path, args.threads, args.downscale)
        hole_res[f"YOLOv7 {name}"] = score_detector(det, frames, cut_y, args.tolerance_px)
    if args.mser:
        hole_res["MSER"] = score_detector(make_detector("MSER", None, args.threads), frames,
                                          counting_cut("MSER", args.calibration), args.tolerance_px)
        first = yolos[0][1] if yolos else None
        hole_res["fusion"] = score_detector(make_detector("YOLOv7+MSER", first, args.threads, args.downscale), frames,
                                            counting_cut("YOLOv7+MSER", args.calibration), args.tolerance_px)
    yolo_ho_res = {key: score_detector(make_detector("YOLOv7", path, args.threads, args.downscale), frames, cut_y,
                                       args.tolerance_px)
                   for key, path in yolo_ho}
    if hole_res:
        md += [f"## Holes at the counting cut (YOLOv7 score >= {cut_y}), true trunk mask", ""]
        md += hole_table(hole_res, keys) + [""]
        md += ["### Every detection (the detector's own score threshold, no counting cut)", ""]
        md += ["A new model's counting cut comes from its calibration (`barkscan calib classifier`); until it has "
               "one, compare models here.", ""]
        md += hole_table(hole_res, keys, uncut=True) + [""]
        md += [f"### Visible holes (contrast >= {VISIBLE:g} to the bark around them, `sim/visibility.py`)", ""]
        md += ["The truth lists every hole on the visible side of the trunk, also those the light and the noise "
               "hide; here only the holes a person sees in the frame.", ""]
        md += visible_table(hole_res, keys) + [""]
        md += ["#### Visible holes by contrast (the bark ring's median minus the pit's mean, over the ring's spread "
               "+ 2 grey levels, `sim/visibility.py`; first look: `classic`)", ""]
        md += contrast_table(hole_res) + [""]
        md += ["Median ms per frame (detector call): "
               + ", ".join(f"{n} {statistics.median(r.ms):.0f}" for n, r in hole_res.items()), ""]
        js["holes"] = {n: {k: vars(c) for k, c in r.counts.items()} for n, r in hole_res.items()}
        js["holes_uncut"] = {n: {k: vars(c) for k, c in r.uncut.items()} for n, r in hole_res.items()}
        js["holes_visible"] = {n: {k: dict(zip(("found_at_cut", "found_uncut", "visible"), v))
                                   for k, v in r.vis.items()} for n, r in hole_res.items()}
        js["holes_by_contrast"] = {n: {k: dict(zip(("found_at_cut", "found_uncut", "visible"), v))
                                       for k, v in r.by_contrast.items()} for n, r in hole_res.items()}
    if yolo_ho_res and yolos:
        md += ["### Held-out families (leave one family out)", ""]
        md += [f"At the counting cut (score >= {cut_y}):", ""]
        md += heldout_hole_table(hole_res[f"YOLOv7 {yolos[0][0]}"], yolo_ho_res) + [""]
        md += ["Every detection:", ""]
        md += heldout_hole_table(hole_res[f"YOLOv7 {yolos[0][0]}"], yolo_ho_res, uncut=True) + [""]
        js["holes_heldout"] = {k: vars(r.counts.get(k, MatchCounts())) for k, r in yolo_ho_res.items()}

    if args.hard_negatives > 0:
        rates: dict[str, dict[str, float]] = {}
        dets: list[tuple[str, str, Path | None]] = [(f"YOLOv7 {n}", "YOLOv7", path) for n, path in yolos]
        if args.mser:
            dets += [("MSER", "MSER", None), ("fusion", "YOLOv7+MSER", yolos[0][1] if yolos else None)]
        for label, kind, model in dets:
            rates[label] = hard_negative_rate(make_detector(kind, model, args.threads, args.downscale),
                                              counting_cut(kind, args.calibration), args.seed + 50000,
                                              args.hard_negatives)
        textures = sorted({t for r in rates.values() for t in r})
        md += ["## False holes per m2 on held-out real bark scans (hole-free, physical scale, counting cut)", ""]
        md += ["| texture | " + " | ".join(rates) + " |", "| --- |" + " --- |" * len(rates)]
        md += [f"| {t} | " + " | ".join(f"{r.get(t, math.nan):.2f}" for r in rates.values()) + " |" for t in textures]
        md.append("")
        js["hard_negatives_per_m2"] = rates

    gates = score_gates(frames, args.min_sharpness, args.min_hole_cnr)
    tried = [f"{n} {v:g}" for n, v in (("min_sharpness", args.min_sharpness), ("min_hole_cnr", args.min_hole_cnr))
             if v is not None]
    md += [f"## Frame gates on the true trunk mask (runtime exposure gates; {', '.join(tried) or 'defaults'})", ""]
    md += gate_table(gates, keys) + [""]
    js["gates"] = {k: g.as_dict() for k, g in gates.items()}

    args.out.parent.mkdir(parents=True, exist_ok=True)
    output_path(args.out, ".md").write_text("\n".join(md) + "\n")
    output_path(args.out, ".json").write_text(json.dumps(js, indent=1, default=float) + "\n")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
