"""COCO segmentation datasets: the simulator's output and real annotation-tool exports alike.

``load_coco(DIR or JSON)`` finds the annotation file (``annotations.json``, Roboflow's
``_annotations.coco.json``, Label Studio's ``result.json``, CVAT's ``annotations/*.json`` or the
only ``*.json`` in DIR), resolves every image and keeps the trunk category's annotations:
polygons (one object may have several) and RLE (compressed string or uncompressed counts,
column-major as pycocotools writes them). The tools' quirks (image paths, category ids,
placeholder categories, crowd masks, empty images) are handled by ``export.labels.coco``; a bad
annotation, a JSON that names absent images, or an unknown category is an ``InputError``
naming the file and the annotation.

``split_samples`` divides images 80/10/10 (thesis ch. 3.1) by a seeded permutation of image ids,
so a seed gives the same split on any machine.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np

from export.labels import rle as rle_codec
from export.labels.coco import (
    annotation_where,
    check_segmentation,
    image_bases,
    pick_category,
    polygon_points,
    resolve_image,
)
from runtime.errors import InputError

log = logging.getLogger(__name__)

ANNOTATION_NAMES = ("annotations.json", "_annotations.coco.json", "result.json", "instances.json", "coco.json")


@dataclass(frozen=True)
class Sample:
    image_id: int
    path: Path
    width: int
    height: int
    segmentations: tuple = ()  # each a polygon list or an RLE dict
    tags: dict = field(default_factory=dict)  # e.g. {"lighting": "direct_sun"}


@dataclass(frozen=True)
class CocoDataset:
    json_path: Path
    category: str
    samples: tuple[Sample, ...]

    def __len__(self) -> int:
        return len(self.samples)


def find_annotation_file(data: Path) -> Path:
    data = Path(data)
    if not data.exists():
        raise InputError(f"dataset not found: {data}")
    if data.is_file():
        return data
    for name in ANNOTATION_NAMES:
        if (data / name).is_file():
            return data / name
    def jsons(pattern: str) -> list[Path]:
        return sorted(p for p in data.glob(pattern) if p.name != "truth.json")

    candidates = jsons("annotations/*.json") or jsons("*.json")
    if len(candidates) == 1:
        return candidates[0]
    if not candidates:
        raise InputError(f"{data}: no COCO annotation file (looked for {', '.join(ANNOTATION_NAMES)}, "
                         "annotations/*.json, *.json)")
    raise InputError(f"{data}: several JSON files, pass one: {', '.join(p.name for p in candidates[:5])}")


def _tags_from_truth(json_dir: Path) -> dict[str, dict]:
    """Per-image tags (lighting, ...) from the simulator's truth.json beside the COCO file, if any."""
    path = json_dir / "truth.json"
    if not path.is_file():
        return {}
    try:
        truth = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise InputError(f"{path}: unreadable truth file ({err})") from err
    entries = truth.get("images", truth) if isinstance(truth, dict) else truth
    if isinstance(entries, dict):
        entries = [dict(v, file_name=k) if isinstance(v, dict) else {} for k, v in entries.items()]
    out: dict[str, dict] = {}
    for e in entries if isinstance(entries, list) else []:
        if not isinstance(e, dict):
            continue
        key = e.get("file_name") or e.get("image") or e.get("file")
        if key is not None:
            out[Path(str(key)).name] = {k: v for k, v in e.items() if isinstance(v, (str, int, float, bool))}
    return out


def _image_size(path: Path, img: dict, where: Path) -> tuple[int, int]:
    """(width, height) from the images entry, or from the file when the export left them out."""
    if img.get("width") and img.get("height"):
        return int(img["width"]), int(img["height"])
    im = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if im is None:
        raise InputError(f"{where}: image id {img.get('id')!r}: {path} is not a readable image")
    return int(im.shape[1]), int(im.shape[0])


def _trunk_segmentations(coco: dict, json_path: Path, cat: dict, images: dict) -> dict:
    """image id -> the trunk annotations' segmentations (checked, canonical); every annotation
    must name a known image and category."""
    cat_ids = {c.get("id") for c in coco.get("categories") or []}
    by_image: dict = {}
    for ann in coco.get("annotations") or []:
        image = images.get(ann.get("image_id"))
        where = annotation_where(json_path, ann, image)
        if image is None:
            raise InputError(f"{where}: image_id {ann.get('image_id')!r} is not in the file's images")
        if ann.get("category_id") not in cat_ids:
            known = ", ".join(f"{c.get('id')} {c.get('name')!r}" for c in coco.get("categories") or [])
            raise InputError(f"{where}: category_id {ann.get('category_id')!r} is no category of the file "
                             f"(categories: {known or 'none'})")
        if ann.get("category_id") != cat.get("id"):
            continue
        by_image.setdefault(ann["image_id"], []).append(check_segmentation(ann.get("segmentation"), image, where))
    return by_image


def load_coco(data: str | Path, category: str | None = None) -> CocoDataset:
    json_path = find_annotation_file(Path(data))
    try:
        coco = json.loads(json_path.read_text(encoding="utf-8-sig"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputError(f"{json_path}: not a readable COCO JSON file ({err})") from err
    if not isinstance(coco, dict) or not isinstance(coco.get("images"), list):
        raise InputError(f"{json_path}: not a COCO file (no 'images' list)")
    for img in coco["images"]:
        if not isinstance(img, dict) or "id" not in img or not img.get("file_name"):
            raise InputError(f"{json_path}: image entry {str(img)[:80]} needs 'id' and 'file_name'")
    images = {img["id"]: img for img in coco["images"]}
    used = {a.get("category_id") for a in coco.get("annotations") or [] if isinstance(a, dict)}
    cat = pick_category(coco.get("categories") or [], category, json_path, used)
    by_image = _trunk_segmentations(coco, json_path, cat, images)
    truth_tags = _tags_from_truth(json_path.parent)
    samples, absent = [], []
    for img in coco["images"]:
        path = resolve_image(json_path, img["file_name"])
        if path is None:
            absent.append(img["file_name"])
            continue
        tags = {k: v for k, v in img.items() if k in ("lighting",)}
        tags.update({k: v for k, v in truth_tags.get(Path(img["file_name"]).name, {}).items() if k == "lighting"})
        families = img.get("families")  # the simulator's appearance families (sim.families)
        if isinstance(families, dict):
            tags.update({f"family:{k}": str(v) for k, v in families.items() if isinstance(v, (str, int))})
        width, height = _image_size(path, img, json_path)
        samples.append(Sample(int(img["id"]), path, width, height, tuple(by_image.get(img["id"], ())), tags))
    if absent:
        looked = ", ".join(str(b) for b in image_bases(json_path))
        raise InputError(f"{json_path}: {len(absent)} of {len(coco['images'])} images named there are absent, "
                         f"e.g. {absent[0]!r} (looked in {looked}, by its path and by its name)")
    if not samples:
        raise InputError(f"{json_path}: the dataset holds no images")
    empty = sum(1 for s in samples if not s.segmentations)
    log.info("%s: %d images (%d without a trunk), category %r", json_path, len(samples), empty, cat.get("name"))
    return CocoDataset(json_path, str(cat.get("name")), tuple(samples))


def load_datasets(paths, category: str | None = None) -> CocoDataset:
    """One dataset from several COCO datasets (e.g. two simulator versions, or sim + real).

    Image ids are made unique as ``k * 1_000_000 + id`` for the k-th dataset, so the seeded split
    of the union is as reproducible as that of one dataset.
    """
    paths = [paths] if isinstance(paths, (str, Path)) else list(paths)
    if len(paths) == 1:
        return load_coco(paths[0], category)
    parts = [load_coco(p, category) for p in paths]
    samples = tuple(replace(s, image_id=k * 1_000_000 + s.image_id, tags={**s.tags, "source": d.json_path.parent.name})
                    for k, d in enumerate(parts) for s in d.samples)
    return CocoDataset(parts[0].json_path, parts[0].category, samples)


def rle_counts(rle: dict) -> list[int]:
    """Run lengths of a COCO RLE; decodes pycocotools' compressed string form too."""
    return rle_codec.counts_of(rle)


def rle_decode(rle: dict, where: str = "RLE") -> np.ndarray:
    return rle_codec.decode(rle, where)


def decode_mask(sample: Sample) -> np.ndarray:
    """The union of the sample's trunk annotations as an HxW bool mask."""
    mask = np.zeros((sample.height, sample.width), np.uint8)
    for seg in sample.segmentations:
        if isinstance(seg, dict):
            m = rle_codec.decode(seg, str(sample.path))
            if m.shape != mask.shape:
                raise InputError(f"{sample.path}: RLE size {m.shape} differs from the image {mask.shape}")
            mask |= m.astype(np.uint8)
        else:
            polys = [np.round(p * 8).astype(np.int32) for p in polygon_points(seg) if len(p) >= 3]
            if polys:
                cv2.fillPoly(mask, polys, 1, lineType=cv2.LINE_8, shift=3)
    return mask.astype(bool)


def read_rgb(path: Path, expect_wh: tuple[int, int] | None = None) -> np.ndarray:
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise InputError(f"{path}: not a readable image")
    if expect_wh is not None and (bgr.shape[1], bgr.shape[0]) != tuple(expect_wh):
        raise InputError(f"{path}: image is {bgr.shape[1]}x{bgr.shape[0]}, the COCO file says "
                         f"{expect_wh[0]}x{expect_wh[1]}")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def parse_family(text: str) -> tuple[str, str]:
    """``AXIS:FAMILY`` (e.g. ``bark:flakes``) as a pair; InputError naming the text otherwise."""
    axis, sep, family = str(text).partition(":")
    if not sep or not axis.strip() or not family.strip() or ":" in family:
        raise InputError(f"family {text!r}: expected AXIS:FAMILY, e.g. bark:flakes or background:photo")
    return axis.strip(), family.strip()


def without_families(samples, exclude) -> tuple:
    """``samples`` less those whose ``family:AXIS`` tag is one of ``exclude`` (AXIS:FAMILY texts):
    leave-one-family-out training. A family that no sample carries is an InputError (a typo would
    otherwise train on everything and report it as held out)."""
    pairs = [parse_family(t) for t in exclude]
    kept = tuple(samples)
    for axis, family in pairs:
        hit = [s for s in kept if s.tags.get(f"family:{axis}") == family]
        if not hit and not any(s.tags.get(f"family:{axis}") == family for s in samples):
            seen = sorted({str(s.tags[f"family:{axis}"]) for s in samples if f"family:{axis}" in s.tags})
            raise InputError(f"exclude {axis}:{family}: no image of the dataset has that family "
                             f"(its {axis} families: {', '.join(seen) or 'none recorded'})")
        kept = tuple(s for s in kept if s.tags.get(f"family:{axis}") != family)
    return kept


def split_samples(samples, seed: int = 0, fractions: tuple[float, float, float] = (0.8, 0.1, 0.1)):
    """(train, val, test) by a seeded permutation of image ids; each non-empty when n >= 3."""
    ordered = sorted(samples, key=lambda s: s.image_id)
    n = len(ordered)
    perm = np.random.default_rng(seed).permutation(n)
    n_val = max(1, round(n * fractions[1])) if n >= 3 else 0
    n_test = max(1, round(n * fractions[2])) if n >= 3 else 0
    n_train = n - n_val - n_test
    pick = lambda idx: tuple(ordered[i] for i in sorted(idx))  # noqa: E731
    return pick(perm[:n_train]), pick(perm[n_train:n_train + n_val]), pick(perm[n_train + n_val:])
