"""COCO instance files as CVAT, Label Studio and Roboflow export them: what each tool writes
differently, read into the same thing.

* **Image paths.** ``file_name`` may be a bare name, hold folders (``images/x.jpg``; CVAT keeps
  the task's sub-folders, Label Studio writes ``images/<8 hex>-x.jpg``), be absolute or URL-like
  as Label Studio stores uploads (``/data/upload/1/x.jpg``, ``http://host:8080/data/upload/1/x.jpg``,
  ``/data/local-files/?d=photos/x.jpg``, ``s3://bucket/x.jpg``), use Windows separators or
  percent-escapes. ``resolve_image`` tries the path as it is, then relative to the JSON's folder,
  its ``images/`` (and ``images/<subset>/`` for CVAT's ``instances_<subset>.json``) and their
  parents, dropping leading folders one by one, and finally the base name without Label Studio's
  upload prefix (``d2a3f1b0-x.jpg`` -> ``x.jpg``).
* **Categories.** Ids may start at 0 (Roboflow, Label Studio), 1 (CVAT) or anywhere; they are
  matched by value. Roboflow adds a placeholder category (id 0) that is the others'
  ``supercategory`` and holds no annotation; it is not a class. An annotation whose
  ``category_id`` no category has is an error.
* **Masks.** Polygons (one object may have several: a list of ``[x1, y1, x2, y2, ...]``) and RLE
  (``iscrowd: 1``; uncompressed counts as CVAT writes them, or pycocotools' compressed string),
  decoded by ``export.labels.rle``. An object drawn as a box only (``segmentation: []``, e.g. a
  Label Studio rectangle) is an error for a mask task, not an empty mask.
* **Empty images** (listed with no annotation) are kept: all background.

Every error is an ``InputError`` that names the JSON file and the annotation (id and image).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlparse

import numpy as np

from runtime.errors import InputError

from . import rle

_SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*://")
_UPLOAD_PREFIX = re.compile(r"^[0-9a-f]{8}-(.+)$")  # Label Studio's uploads: <8 hex>-<original name>


def path_parts(file_name: str) -> list[str]:
    """The folder names and file name of an exported ``file_name``, whatever its form (URL, query
    ``?d=`` of Label Studio's local-files storage, backslashes, percent-escapes)."""
    text = str(file_name).strip().replace("\\", "/")
    if _SCHEME.match(text) or "?" in text:
        url = urlparse(text)
        query = parse_qs(url.query).get("d")
        text = query[0] if query else (url.netloc + url.path if url.scheme in ("s3", "gs", "azure-blob") else url.path)
    return [p for p in unquote(text).split("/") if p not in ("", ".")]


def image_bases(json_path: Path) -> list[Path]:
    """The folders an exported file's images are looked for in, nearest first."""
    d = json_path.parent
    bases = [d, d / "images"]
    subset = json_path.stem.removeprefix("instances_")
    if subset != json_path.stem:  # CVAT / Datumaro: annotations/instances_default.json + images/default/
        bases += [d.parent / "images" / subset, d / "images" / subset]
    bases += [d.parent, d.parent / "images"]
    return list(dict.fromkeys(bases))


def resolve_image(json_path: Path, file_name: str) -> Path | None:
    """The image file an exported ``file_name`` names, or None (see the module doc for the order)."""
    raw = Path(str(file_name))
    if raw.is_absolute() and raw.is_file():
        return raw
    parts = path_parts(file_name)
    if not parts:
        return None
    bases = image_bases(json_path)
    tails = [parts[k:] for k in range(len(parts))]  # a/b/c.jpg, b/c.jpg, c.jpg
    m = _UPLOAD_PREFIX.match(parts[-1])
    if m:
        tails.append([m.group(1)])
    for tail in tails:
        for base in bases:
            cand = base.joinpath(*tail)
            if cand.is_file():
                return cand
    return None


def is_placeholder(cat: dict, cats: list[dict], used: set) -> bool:
    """Roboflow's dataset-name category: the supercategory of others, never used by an annotation."""
    return cat.get("id") not in used and any(c is not cat and c.get("supercategory") == cat.get("name") for c in cats)


def pick_category(cats: list[dict], wanted: str | None, where: Path, used: set) -> dict:
    """The trunk category: the one named ``wanted``, else one named trunk, else the only real one."""
    names = [str(c.get("name", "")) for c in cats]
    if wanted is not None:
        for c in cats:
            if c.get("name") == wanted:
                return c
        raise InputError(f"{where}: no category {wanted!r}; categories: {', '.join(names) or '(none)'}")
    for c in cats:
        if str(c.get("name", "")).lower().replace("-", " ").replace("_", " ") in ("trunk", "tree trunk", "stem"):
            return c
    real = [c for c in cats if not is_placeholder(c, cats, used)]
    if len(real) == 1:
        return real[0]
    raise InputError(f"{where}: cannot tell the trunk category among {names}; pass --category NAME")


def _finite(values) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in values)


def check_segmentation(seg, image: dict, where: str):
    """``seg`` of one annotation, checked against its image: a list of polygons (a flat list of
    numbers is taken as one polygon) or an RLE dict whose size is the image's. Returns the
    segmentation in canonical form (list of polygons, or the RLE dict)."""
    if isinstance(seg, dict):
        h, w = rle.size_of(seg, where)
        if (h, w) != (int(image.get("height", h)), int(image.get("width", w))):
            raise InputError(f"{where}: RLE size [{h}, {w}] differs from the image's [height, width] "
                             f"[{image.get('height')}, {image.get('width')}]")
        rle.decode(seg, where)  # run lengths must fill the image
        return seg
    if not isinstance(seg, list) or not seg:
        raise InputError(f"{where}: no segmentation (an object drawn as a box only, e.g. a rectangle label?); "
                         "a trunk needs a polygon or a mask")
    polys = [seg] if _finite(seg) else seg
    for k, poly in enumerate(polys):
        if not isinstance(poly, list) or not _finite(poly):
            raise InputError(f"{where}: polygon {k} is not a list of numbers x1, y1, x2, y2, ...")
        if len(poly) % 2:
            raise InputError(f"{where}: polygon {k} has an odd number of coordinates ({len(poly)})")
        if len(poly) < 6:
            raise InputError(f"{where}: polygon {k} has {len(poly) // 2} points, needs at least 3")
    return polys


def polygon_points(polys: list) -> list[np.ndarray]:
    """Each polygon as an [n, 2] float array of x, y."""
    return [np.asarray(p, np.float64).reshape(-1, 2) for p in polys]


def annotation_where(json_path: Path, ann: dict, image: dict | None) -> str:
    name = image.get("file_name") if image else None
    return f"{json_path}: annotation id {ann.get('id')!r}" + (f" (image {name!r})" if name else "")
