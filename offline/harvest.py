"""``barkscan harvest STORE --out DIR [--budget N]``: active learning from flights and re-analyses.
The frames and hole crops the models were least sure about, exported as a labelling task that
Label Studio and CVAT import with the models' holes as pre-annotations, so that the next hour of
labelling goes where it helps most.

Why an item is chosen (its ``priority`` in [0, 1]; the highest first, ties by tree, frame, hole):

* **a hole scored near the counting cut** (the classifier's ``min_hole_score`` for the detector,
  or ``--cut``): ``1 - |score - cut| / band`` (``--band``, default 0.15); a hole item is a square
  crop (``--patch-px``) around it.
* **a tree near CM 0.5**: ``1 - 2 |CM - 0.5|``; its frames (``--frames-per-tree``, those with the
  most holes) become frame items, the trunk's box at full resolution.
* **YOLOv7 and MSER disagree**: for a ``diagnose`` store (frames from image folders) the other
  detector (MSER for a YOLOv7 or fusion store, YOLOv7 for an MSER store) runs again on the
  ``--recheck`` frames ranked highest so far; the frame's priority is the share of counted holes
  that only one detector found, and each such hole becomes a hole item (priority at least 0.5).
  The fusion stores only the holes both found, so its disagreement is the MSER holes it dropped.

Where the pixels come from: a ``diagnose`` store records each frame's image file (table
``frame_files``); for an older store the file is found from the run key (the campaign folder) and
the frame id (the image's stem), as ``diagnose`` read it. A flight store has the evidence the
service kept (``runtime.edges.evidence``: trunk crops, patches of the counted holes); an item whose
pixels are nowhere is skipped with a warning, and the next one in rank takes its place.

Written to DIR: ``images/`` (one file per item), ``tasks.json`` (Label Studio tasks, the holes as
``predictions`` of RectangleLabels ``hole``; image URLs ``--url-prefix`` + ``images/NAME``),
``label_config.xml`` (the labelling interface those tasks fit), ``annotations/instances_default.json``
(COCO: CVAT's "COCO 1.0" import takes the folder, ``images/`` beside ``annotations/``), and
``harvest.csv``: the ranked items, each with its reasons.
"""

from __future__ import annotations

import csv
import json
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from runtime.errors import BarkscanError, InputError

if TYPE_CHECKING:
    from runtime.records import Frame, FrameResult, Holes

log = logging.getLogger(__name__)

Kind = Literal["frame", "hole"]
KIND_ORDER = {"frame": 0, "hole": 1}
LABEL = "hole"
CSV_COLUMNS = ("rank", "item", "kind", "priority", "reasons", "image", "run_key", "tree_id", "frame_id", "hole",
               "score", "cut", "cm", "disagreement", "pixels_from")
DISAGREE_FLOOR = 0.5  # a hole only one detector found ranks at least this high
MIN_PRIORITY = 0.1  # below this an item is not uncertain enough to be a candidate (e.g. CM < 0.05)


def add_arguments(p) -> None:
    p.add_argument("store", metavar="STORE", help="the SQLite result store of `barkscan diagnose` or of a flight")
    p.add_argument("--out", required=True, metavar="DIR", help="where the labelling task goes")
    p.add_argument("--budget", type=_positive_int, default=100, metavar="N", help="items to export (default 100)")
    p.add_argument("--run-key", metavar="KEY", help="only this run (default: every run in the store)")
    p.add_argument("--config", metavar="FILE", help="config YAML (the classifier's cut, the detectors re-run)")
    p.add_argument("--cut", type=_unit, metavar="S", help="counting cut (default: the classifier's min_hole_score)")
    p.add_argument("--band", type=_unit, default=0.15, metavar="W",
                   help="a hole within W of the cut is uncertain (default 0.15)")
    p.add_argument("--frames-per-tree", type=_positive_int, default=2, metavar="K",
                   help="frames exported for an uncertain tree (default 2)")
    p.add_argument("--recheck", type=_count, default=20, metavar="N",
                   help="frames the other detector re-runs on, to find disagreement (default 20; 0: none)")
    p.add_argument("--patch-px", type=_positive_int, default=96, metavar="PX", help="hole crop side (default 96)")
    p.add_argument("--evidence-dir", metavar="DIR", help="a flight store's evidence folder "
                   "(default: evidence.dir, else <folder of the store>/evidence)")
    p.add_argument("--url-prefix", default="", metavar="PREFIX",
                   help="prefix of the image URLs in tasks.json, e.g. '/data/local-files/?d=harvest/' for Label "
                   "Studio's local file storage (default: none, paths relative to DIR)")


def _count(text: str) -> int:
    import argparse

    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if n < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {n}")
    return n


def _positive_int(text: str) -> int:
    import argparse

    n = _count(text)
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n


def _unit(text: str) -> float:
    import argparse

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not 0.0 <= v <= 1.0:
        raise argparse.ArgumentTypeError(f"must be within 0..1, got {v}")
    return v


# ----------------------------------------------------------------------------- the ranking (pure)
def hole_uncertainty(score: float, cut: float, band: float) -> float:
    """1 at the cut, falling linearly to 0 at ``band`` from it."""
    if band <= 0:
        return 1.0 if score == cut else 0.0
    return max(0.0, 1.0 - abs(float(score) - cut) / band)


def tree_uncertainty(cm: float) -> float:
    """1 at CM 0.5, 0 at CM 0 or 1."""
    return max(0.0, 1.0 - 2.0 * abs(float(cm) - 0.5))


@dataclass(frozen=True)
class Disagreement:
    """Counted holes of the stored detector (a) and of the other one (b) on one frame: the indices
    found by one only, and the share of all holes that are."""

    a_only: tuple[int, ...]
    b_only: tuple[int, ...]
    pairs: int

    @property
    def lone(self) -> int:
        return len(self.a_only) + len(self.b_only)

    @property
    def share(self) -> float:
        """Lone holes / (all holes + 1): 1 lone hole of 1 (0.5) ranks below 6 of 10 (0.55)."""
        return self.lone / (self.pairs + self.lone + 1)


def disagreement(a: Holes, b: Holes, pair_px: float) -> Disagreement:
    """Pair ``a``'s holes with ``b``'s (one-to-one, the fusion's rule) and name the lone ones."""
    from runtime.stages.holes.fusion import pair_holes

    ia, ib = pair_holes(a, b, pair_px)
    return Disagreement(tuple(sorted(set(range(len(a))) - set(ia.tolist()))),
                        tuple(sorted(set(range(len(b))) - set(ib.tolist()))), len(ia))


@dataclass(frozen=True)
class HoleMark:
    """A hole drawn as a pre-annotation: frame pixels, its score and which detector found it."""

    x_px: float
    y_px: float
    radius_px: float
    score: float
    detector: str


@dataclass(frozen=True)
class Candidate:
    """An item that may be exported. ``hole`` is the hole's id in its frame (the stored hole's
    index, or ``<detector>:<index>`` for a hole only the re-run detector found); '' for a frame."""

    kind: Kind
    run_key: str
    tree_id: str
    frame_id: str
    hole: str = ""
    priority: float = 0.0
    reasons: tuple[str, ...] = ()
    mark: HoleMark | None = None
    cm: float | None = None
    disagreement: float | None = None

    @property
    def key(self) -> tuple[str, str, str, str, str]:
        return (self.kind, self.run_key, self.tree_id, self.frame_id, self.hole)

    def sort_key(self) -> tuple:
        hole = (0, int(self.hole), "") if self.hole.isdigit() else (1, 0, self.hole)
        return (-self.priority, KIND_ORDER[self.kind], self.run_key, self.tree_id, self.frame_id, hole)


def merge(cands: Iterable[Candidate]) -> list[Candidate]:
    """One candidate per item: the highest priority, every reason, the known CM and disagreement."""
    out: dict[tuple, Candidate] = {}
    for c in cands:
        old = out.get(c.key)
        if old is None:
            out[c.key] = c
            continue
        out[c.key] = replace(old, priority=max(old.priority, c.priority),
                             reasons=old.reasons + tuple(r for r in c.reasons if r not in old.reasons),
                             mark=old.mark or c.mark, cm=old.cm if old.cm is not None else c.cm,
                             disagreement=old.disagreement if old.disagreement is not None else c.disagreement)
    return list(out.values())


def rank(cands: Iterable[Candidate]) -> list[Candidate]:
    """Merged, highest priority first; ties in a fixed order (frames before holes, then by run,
    tree, frame and hole), so that the same store always gives the same task."""
    return sorted(merge(cands), key=Candidate.sort_key)


def _marks(holes: Holes, detector: str) -> list[HoleMark]:
    return [HoleMark(float(x), float(y), float(r), float(s), detector)
            for (x, y), r, s in zip(holes.xy_px, holes.radius_px, holes.score)]


def hole_candidates(run_key: str, r: FrameResult, cut: float, band: float) -> list[Candidate]:
    """The frame's stored holes scored within ``band`` of ``cut``."""
    out = []
    for i, m in enumerate(_marks(r.holes, r.detector)):
        u = hole_uncertainty(m.score, cut, band)
        if u >= MIN_PRIORITY:
            out.append(Candidate("hole", run_key, r.tree_id, r.frame_id, str(i), u,
                                 (f"hole score {m.score:.3f} near the counting cut {cut:.2f}",), m))
    return out


def tree_candidates(run_key: str, cm: float, tree_id: str, frames: Sequence[FrameResult],
                    per_tree: int) -> list[Candidate]:
    """An uncertain tree's usable frames with the most holes (then by frame id)."""
    u = tree_uncertainty(cm)
    if u < MIN_PRIORITY:
        return []
    usable = sorted((r for r in frames if r.usable), key=lambda r: (-r.n_holes, r.frame_id))[:per_tree]
    return [Candidate("frame", run_key, tree_id, r.frame_id, "", u, (f"tree CM {cm:.3f} near 0.5",), cm=cm)
            for r in usable]


def disagreement_candidates(run_key: str, r: FrameResult, counted: Holes, other: Holes, other_name: str,
                            pair_px: float, cut: float, band: float) -> list[Candidate]:
    """The frame (priority: the share of lone holes) and each hole only one detector found."""
    d = disagreement(counted, other, pair_px)
    if d.share <= 0:
        return []
    idx = np.flatnonzero(np.asarray(r.holes.score) >= cut) if len(r.holes) else np.zeros(0, np.int64)
    lone = d.lone
    why = (f"{_title(r.detector)} and {_title(other_name)} disagree on {lone} of {lone + d.pairs} holes "
           f"({len(d.a_only)} {_title(r.detector)} only, {len(d.b_only)} {_title(other_name)} only)")
    out = [Candidate("frame", run_key, r.tree_id, r.frame_id, "", d.share, (why,), disagreement=d.share)]
    marks = _marks(r.holes, r.detector)
    for i in d.a_only:
        j = int(idx[i])
        m = marks[j]
        out.append(Candidate("hole", run_key, r.tree_id, r.frame_id, str(j),
                             max(DISAGREE_FLOOR, hole_uncertainty(m.score, cut, band)),
                             (f"found by {_title(r.detector)} only (score {m.score:.3f})",), m))
    for i in d.b_only:
        m = _marks(other[[i]], other_name)[0]
        out.append(Candidate("hole", run_key, r.tree_id, r.frame_id, f"{other_name}:{i}", DISAGREE_FLOOR,
                             (f"found by {_title(other_name)} only (score {m.score:.3f})",), m))
    return out


def _title(detector: str) -> str:
    return {"yolov7": "YOLOv7", "mser": "MSER", "fusion": "the fusion"}.get(detector, detector)


# ----------------------------------------------------------------------------- pixels
@dataclass
class Pixels:
    """An item's image: RGB, where its (0, 0) lies in frame pixels and its scale (image px per
    frame px), and where it came from."""

    rgb: np.ndarray
    origin: tuple[float, float]
    scale: float
    source: str


@dataclass
class FolderFrames:
    """Frames of a ``diagnose`` store, read again from their image folders."""

    cfg: Any
    files: dict[tuple[str, str, str], Path]
    default_pixel_format: str | None
    _campaigns: dict[str, Any] = field(default_factory=dict)
    _problems: dict[str, str] = field(default_factory=dict)  # campaign folder -> why it cannot be read

    def campaign(self, run_key: str):
        """The campaign of a run key (``<campaign folder>|detector|digest``), or None."""
        from runtime.edges.frames import open_campaign

        root = run_key.split("|", 1)[0]
        if root not in self._campaigns:
            try:
                self._campaigns[root] = open_campaign(root, self.cfg.frames, self.default_pixel_format) \
                    if root and Path(root).is_dir() else None
                self._problems[root] = "" if self._campaigns[root] else f"{root}: no such folder"
            except InputError as err:
                self._campaigns[root], self._problems[root] = None, str(err)
        return self._campaigns[root]

    def frame(self, run_key: str, tree_id: str, frame_id: str) -> tuple[Frame | None, str]:
        """The frame as ``diagnose`` read it, or None and why not."""
        from runtime.edges.frames import FolderSource
        from runtime.records import Frame

        path = self.files.get((run_key, tree_id, frame_id))
        camp = self.campaign(run_key)
        trees = [t for t in (camp.trees if camp else []) if t.tree_id == tree_id]
        if not trees and path is not None and path.parent.is_dir():
            trees = [FolderSource(path.parent, tree_id, self.cfg.frames,
                                  camp.pixel_format if camp else self.default_pixel_format)]
        where = str(path) if path is not None else f"{run_key.split('|', 1)[0]}/{tree_id}/{frame_id}.*"
        if not trees:
            root = run_key.split("|", 1)[0]
            why = self._problems.get(root) or f"no folder {tree_id} in {root}"
            return None, f"{where}: image not found ({why})"
        item = next(iter(trees[0].items(only={frame_id})), None)
        if isinstance(item, Frame):
            return item, item.source
        if item is None:
            return None, f"{where}: image not found"
        return None, f"{item.source}: {item.reason}"

    def calibration(self, run_key: str):
        camp = self.campaign(run_key)
        return camp.calibration if camp is not None else None


def _rgb(frame: Frame) -> np.ndarray:
    from runtime.stages.debayer import to_rgb

    return to_rgb(frame.pixels, frame.pixel_format)


def _read_rgb(path: Path) -> np.ndarray | None:
    from runtime.edges.frames import read_image

    try:
        img = read_image(path)
    except InputError as err:
        log.warning("%s", err)
        return None
    return img if img.ndim == 3 else np.repeat(img[:, :, None], 3, axis=2)


def box_crop(rgb: np.ndarray, box: tuple[int, int, int, int]) -> tuple[np.ndarray, tuple[float, float]]:
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(rgb.shape[1], box[2]), min(rgb.shape[0], box[3])
    return np.ascontiguousarray(rgb[y0:y1, x0:x1]), (float(x0), float(y0))


def patch_around(x: float, y: float, size: int, width: int, height: int) -> tuple[int, int, int, int]:
    from runtime.edges.evidence import patch_box

    return patch_box(x, y, size, width, height)


# ----------------------------------------------------------------------------- output
def mark_boxes(marks: Sequence[HoleMark], px: Pixels, min_side: float = 4.0) -> list[tuple[list[float], HoleMark]]:
    """Each hole inside the item's image as an (x, y, w, h) box in image pixels (a square around
    the hole, at least ``min_side``), clipped to the image."""
    h, w = px.rgb.shape[:2]
    out = []
    for m in marks:
        cx, cy = (m.x_px - px.origin[0]) * px.scale, (m.y_px - px.origin[1]) * px.scale
        half = max(min_side / 2, 1.5 * m.radius_px * px.scale)
        x0, y0, x1, y1 = max(0.0, cx - half), max(0.0, cy - half), min(float(w), cx + half), min(float(h), cy + half)
        if not (0 <= cx < w and 0 <= cy < h) or x1 <= x0 or y1 <= y0:
            continue
        out.append(([round(x0, 2), round(y0, 2), round(x1 - x0, 2), round(y1 - y0, 2)], m))
    return out


def label_studio_task(task_id: int, url: str, width: int, height: int, boxes, data: dict, model: str) -> dict:
    """One Label Studio task: the image, the item's facts, the holes as a prediction."""
    result = []
    for k, (b, m) in enumerate(boxes):
        result.append({
            "id": f"t{task_id}h{k}", "type": "rectanglelabels", "from_name": "label", "to_name": "image",
            "original_width": width, "original_height": height, "image_rotation": 0,
            "value": {"x": 100.0 * b[0] / width, "y": 100.0 * b[1] / height, "width": 100.0 * b[2] / width,
                      "height": 100.0 * b[3] / height, "rotation": 0, "rectanglelabels": [LABEL]},
            "score": round(m.score, 4), "meta": {"text": [f"{m.detector} {m.score:.3f}"]}})
    scores = [m.score for _, m in boxes]
    return {"id": task_id, "data": {"image": url, **data},
            "predictions": [{"model_version": model, "score": round(float(np.mean(scores)), 4) if scores else 0.0,
                             "result": result}]}


LABEL_CONFIG = """<View>
  <Image name="image" value="$image" zoom="true" zoomControl="true"/>
  <RectangleLabels name="label" toName="image">
    <Label value="hole" background="#ff00ff"/>
  </RectangleLabels>
  <Header value="$reasons"/>
</View>
"""


def _safe(part: str) -> str:
    out = "".join(c if c.isalnum() or c in "-_." else "_" for c in part).strip(".")
    return out or "_"


def _write_image(path: Path, rgb: np.ndarray) -> None:
    import cv2

    ext = path.suffix.lower()
    params = [cv2.IMWRITE_JPEG_QUALITY, 95] if ext == ".jpg" else [cv2.IMWRITE_PNG_COMPRESSION, 3]
    ok, buf = cv2.imencode(ext, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), params)
    if not ok:
        raise BarkscanError(f"{path}: cannot encode a {rgb.shape} image")
    path.write_bytes(buf.tobytes())


# ----------------------------------------------------------------------------- the command
@dataclass
class Harvest:
    """What a harvest chose and wrote."""

    ranked: list[Candidate]
    exported: list[tuple[Candidate, str, str]]  # candidate, image file (relative to DIR), pixels' source
    skipped: list[tuple[Candidate, str]]  # candidate, why its pixels could not be had
    rechecked: int = 0


def _cut_for(cfg, detector: str, override: float | None, cache: dict[str, float]) -> float:
    if override is not None:
        return override
    if detector not in cache:
        from runtime.stages.diagnosis import load_classifier

        cache[detector] = float(getattr(load_classifier(cfg.classifier, detector), "min_hole_score", 0.0))
    return cache[detector]


def counted(holes: Holes, cut: float) -> Holes:
    return holes[np.flatnonzero(np.asarray(holes.score) >= cut)] if len(holes) else holes


def harvest(store, out: Path, cfg, budget: int = 100, run_key: str | None = None, cut: float | None = None,
            band: float = 0.15, frames_per_tree: int = 2, recheck: int = 20, patch_px: int = 96,
            evidence_dir: Path | None = None, url_prefix: str = "") -> Harvest:
    """Rank the store's items, export the first ``budget`` that have pixels (module doc)."""
    from offline.diagnose import frame_files
    from runtime.intrinsics import load_calibration

    by_frame: dict[tuple[str, str, str], FrameResult] = {}
    diags = {}
    for k in _run_keys(store, run_key):
        for r in store.frames(run_key=k):
            by_frame[(k, r.tree_id, r.frame_id)] = r
        for d in store.diagnoses(run_key=k):
            diags[(k, d.tree_id)] = d
    if not by_frame:
        which = f" under run key {run_key!r}" if run_key else ""
        raise InputError(f"{store.path}: no frame results stored{which}: nothing to harvest")
    camera = load_calibration(cfg.intrinsics)
    folders = FolderFrames(cfg, frame_files(store), camera.pixel_format)
    evidence = _evidence(store, run_key, evidence_dir or getattr(getattr(cfg, "evidence", None), "dir", None))
    cuts: dict[str, float] = {}
    other_marks: dict[tuple[str, str, str], list[HoleMark]] = {}

    cands: list[Candidate] = []
    for (k, _t, _f), r in by_frame.items():
        if r.usable:
            cands += hole_candidates(k, r, _cut_for(cfg, r.detector, cut, cuts), band)
    for (k, tree_id), d in diags.items():
        frames = [r for (kk, t, _f), r in by_frame.items() if kk == k and t == tree_id]
        cands += tree_candidates(k, d.confidence, tree_id, frames, frames_per_tree)

    # disagreement: the other detector on the frames ranked highest so far (image folders only)
    rechecked = 0
    if recheck > 0:
        first = rank(cands)
        order = [c for c in first] + [Candidate("frame", k, t, f) for (k, t, f), r in sorted(by_frame.items())
                                      if r.usable]
        seen: set[tuple[str, str, str]] = set()
        pipes: dict[tuple[str, str], Any] = {}
        for c in order:
            fk = (c.run_key, c.tree_id, c.frame_id)
            if fk in seen or not by_frame[fk].usable or (c.run_key, c.tree_id, c.frame_id) in evidence.frames:
                continue
            seen.add(fk)
            if len(seen) > recheck:
                break
            r = by_frame[fk]
            frame, _why = folders.frame(*fk)
            if frame is None:
                continue
            other = "yolov7" if r.detector == "mser" else "mser"
            pipe = pipes.get((other, c.run_key))
            if pipe is None:
                from runtime.pipeline import Pipeline

                base = pipes.get((other, "")) or Pipeline.from_config(cfg, other)
                pipes[(other, "")] = base
                pipe = pipes[(other, c.run_key)] = base.with_camera(folders.calibration(c.run_key))
            o = pipe.process(frame)
            rechecked += 1
            if not o.usable:
                continue
            my_cut = _cut_for(cfg, r.detector, cut, cuts)
            cands += disagreement_candidates(c.run_key, r, counted(r.holes, my_cut),
                                             counted(o.holes, _cut_for(cfg, other, cut, cuts)), other,
                                             cfg.holes.fusion.pair_px, my_cut, band)
            other_marks.setdefault(fk, []).extend(_marks(counted(o.holes, _cut_for(cfg, other, cut, cuts)), other))
    ranked = rank(cands)

    images = out / "images"
    images.mkdir(parents=True, exist_ok=True)
    (out / "annotations").mkdir(exist_ok=True)
    exported: list[tuple[Candidate, str, str]] = []
    skipped: list[tuple[Candidate, str]] = []
    tasks: list[dict] = []
    coco_images: list[dict] = []
    coco_anns: list[dict] = []
    frame_cache: dict[tuple[str, str, str], tuple[np.ndarray | None, str]] = {}
    w_cam, h_cam = camera.intrinsics.width_px, camera.intrinsics.height_px
    for c in ranked:
        if len(exported) >= budget:
            break
        fk = (c.run_key, c.tree_id, c.frame_id)
        r = by_frame[fk]
        px, why = _pixels(c, r, folders, evidence, frame_cache, patch_px, (w_cam, h_cam))
        if px is None:
            log.warning("%s/%s: %s item skipped: %s", c.tree_id, c.frame_id, c.kind, why)
            skipped.append((c, why))
            continue
        n = len(exported) + 1
        name = f"{n:04d}-{c.kind}-{_safe(c.tree_id)}-{_safe(c.frame_id)}" + \
            (f"-h{_safe(c.hole)}" if c.hole else "") + (".jpg" if c.kind == "frame" else ".png")
        _write_image(images / name, px.rgb)
        rel = f"images/{name}"
        exported.append((c, rel, px.source))
        marks = _marks(r.holes, r.detector) + other_marks.get(fk, [])
        if c.mark is not None and c.mark not in marks:
            marks.append(c.mark)
        boxes = mark_boxes(marks, px)
        hgt, wid = px.rgb.shape[:2]
        data = {"item": name.rsplit(".", 1)[0], "kind": c.kind, "rank": n, "priority": round(c.priority, 4),
                "reasons": "; ".join(c.reasons), "run_key": c.run_key, "tree_id": c.tree_id,
                "frame_id": c.frame_id, "hole": c.hole, "pixels_from": px.source}
        tasks.append(label_studio_task(n, url_prefix + rel, wid, hgt, boxes, data, f"barkscan-{r.detector}"))
        coco_images.append({"id": n, "file_name": name, "width": wid, "height": hgt})
        for b, m in boxes:
            coco_anns.append({"id": len(coco_anns) + 1, "image_id": n, "category_id": 1, "bbox": b,
                              "area": round(b[2] * b[3], 2), "iscrowd": 0, "segmentation": [],
                              "score": round(m.score, 4),
                              "attributes": {"detector": m.detector, "score": round(m.score, 4)}})
    if not ranked:
        raise InputError(f"{store.path}: nothing to harvest: no hole within {band:g} of the cut, no tree with CM "
                         f"within {0.5 * (1 - MIN_PRIORITY):.2f} of 0.5, no disagreement on the {rechecked} frames "
                         "re-checked")
    if not exported:
        raise InputError(f"{store.path}: nothing to harvest ({len(ranked)} candidates, none with pixels): "
                         f"{skipped[0][1]}")
    (out / "tasks.json").write_text(json.dumps(tasks, indent=1), encoding="utf-8")
    (out / "label_config.xml").write_text(LABEL_CONFIG, encoding="utf-8")
    coco = {"info": {"description": f"barkscan harvest of {store.path}", "version": "1.0"},
            "licenses": [], "categories": [{"id": 1, "name": LABEL, "supercategory": ""}],
            "images": coco_images, "annotations": coco_anns}
    (out / "annotations" / "instances_default.json").write_text(json.dumps(coco, indent=1), encoding="utf-8")
    with open(out / "harvest.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for n, (c, rel, source) in enumerate(exported, start=1):
            cut_c = _cut_for(cfg, by_frame[(c.run_key, c.tree_id, c.frame_id)].detector, cut, cuts)
            w.writerow([n, Path(rel).stem, c.kind, f"{c.priority:.4f}", "; ".join(c.reasons), rel, c.run_key,
                        c.tree_id, c.frame_id, c.hole, "" if c.mark is None else f"{c.mark.score:.4f}",
                        f"{cut_c:.3f}", "" if c.cm is None else f"{c.cm:.4f}",
                        "" if c.disagreement is None else f"{c.disagreement:.4f}", source])
    return Harvest(ranked, exported, skipped, rechecked)



def _run_keys(store, run_key: str | None) -> list[str]:
    if run_key is not None:
        return [run_key]
    with store.lock:
        return [k for (k,) in store.connection.execute("SELECT DISTINCT run_key FROM frames ORDER BY run_key")]


@dataclass
class Evidence:
    """A flight store's evidence files, by (run_key, tree_id, frame_id) and kind."""

    by_frame: dict[tuple[str, str, str], dict[tuple[str, int], Any]] = field(default_factory=dict)

    @property
    def frames(self) -> set[tuple[str, str, str]]:
        return set(self.by_frame)


def _evidence(store, run_key: str | None, evidence_dir) -> Evidence:
    try:
        from runtime.edges.evidence import read_evidence
    except ImportError:  # a build without onboard evidence
        return Evidence()
    ev = Evidence()
    for rec in read_evidence(store, run_key, Path(evidence_dir) if evidence_dir else None):
        ev.by_frame.setdefault((rec.run_key, rec.tree_id, rec.frame_id), {})[(rec.kind, rec.idx)] = rec
    return ev


def _pixels(c: Candidate, r: FrameResult, folders: FolderFrames, evidence: Evidence,
            cache: dict, patch_px: int, frame_wh: tuple[int, int]) -> tuple[Pixels | None, str]:
    """The item's image: from the frame's image file, else from the flight's evidence."""
    fk = (c.run_key, c.tree_id, c.frame_id)
    ev = evidence.by_frame.get(fk)
    if ev is None:
        if fk not in cache:
            frame, why = folders.frame(*fk)
            cache.clear()  # one frame at a time: 5 MP frames are large
            cache[fk] = (_rgb(frame), why) if frame is not None else (None, why)
        rgb, source = cache[fk]
        if rgb is None:
            return None, source
        if c.kind == "frame":
            box = r.trunk_bbox_xyxy or (0, 0, rgb.shape[1], rgb.shape[0])
            crop, origin = box_crop(rgb, box)
            return Pixels(crop, origin, 1.0, source), source
        assert c.mark is not None
        crop, origin = box_crop(rgb, patch_around(c.mark.x_px, c.mark.y_px, patch_px, rgb.shape[1], rgb.shape[0]))
        return Pixels(crop, origin, 1.0, source), source
    # a flight store: evidence files
    full = ev.get(("frame", 0))
    trunk = ev.get(("trunk", 0))
    if c.kind == "hole" and c.hole.isdigit() and ("hole", int(c.hole)) in ev:
        rec = ev[("hole", int(c.hole))]
        img = _read_rgb(rec.path)
        if img is not None:
            x0, y0, _x1, _y1 = patch_around(rec.x_px, rec.y_px, max(img.shape[:2]), *frame_wh)
            return Pixels(img, (float(x0), float(y0)), 1.0, str(rec.path)), str(rec.path)
    if full is not None:
        img = _read_rgb(full.path)
        if img is not None:
            if c.kind == "frame":
                crop, origin = box_crop(img, r.trunk_bbox_xyxy or (0, 0, img.shape[1], img.shape[0]))
            else:
                assert c.mark is not None
                crop, origin = box_crop(img, patch_around(c.mark.x_px, c.mark.y_px, patch_px, img.shape[1],
                                                          img.shape[0]))
            return Pixels(crop, origin, 1.0, str(full.path)), str(full.path)
    if trunk is not None and r.trunk_bbox_xyxy is not None:
        img = _read_rgb(trunk.path)
        if img is not None:
            bx0, by0, bx1, _by1 = r.trunk_bbox_xyxy
            s = img.shape[1] / max(1, bx1 - bx0)
            origin = (float(trunk.x_px if trunk.x_px is not None else bx0),
                      float(trunk.y_px if trunk.y_px is not None else by0))
            if c.kind == "frame":
                return Pixels(img, origin, s, str(trunk.path)), str(trunk.path)
            assert c.mark is not None
            side = max(8, int(round(patch_px * s)))
            cx, cy = (c.mark.x_px - origin[0]) * s, (c.mark.y_px - origin[1]) * s
            crop, o = box_crop(img, patch_around(cx, cy, side, img.shape[1], img.shape[0]))
            return Pixels(crop, (origin[0] + o[0] / s, origin[1] + o[1] / s), s, str(trunk.path)), str(trunk.path)
    return None, (f"no evidence file for this {c.kind} in the flight store (evidence folder: "
                  f"{next(iter(ev.values())).path.parents[2] if ev else '?'})")


def run(args) -> int:
    from runtime.config import load_config
    from runtime.edges.store import Store

    path = Path(args.store)
    if not path.is_file():
        raise InputError(f"{path}: no such store file")
    cfg = load_config(args.config)
    out = Path(args.out)
    with Store.open(path, cfg.store.busy_timeout_s) as store:
        h = harvest(store, out, cfg, budget=args.budget, run_key=args.run_key, cut=args.cut, band=args.band,
                    frames_per_tree=args.frames_per_tree, recheck=args.recheck, patch_px=args.patch_px,
                    evidence_dir=Path(args.evidence_dir) if args.evidence_dir else None, url_prefix=args.url_prefix)
    kinds = {k: sum(1 for c, _, _ in h.exported if c.kind == k) for k in ("frame", "hole")}
    print(f"{len(h.exported)} items ({kinds['frame']} frames, {kinds['hole']} hole crops) of {len(h.ranked)} "
          f"candidates, {h.rechecked} frames re-checked by the other detector"
          + (f", {len(h.skipped)} skipped without pixels" if h.skipped else "") + f"; wrote {out / 'tasks.json'}, "
          f"{out / 'annotations' / 'instances_default.json'}, {out / 'harvest.csv'}")
    for n, (c, rel, _src) in enumerate(h.exported[:10], start=1):
        print(f"{n:4d}  {c.priority:.3f}  {rel}  {'; '.join(c.reasons)}")
    if len(h.exported) > 10:
        print(f"   ... {len(h.exported) - 10} more in harvest.csv")
    return 0
