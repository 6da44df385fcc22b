"""YOLO-format datasets: ``data.yaml`` + ``images/<split>/*`` + ``labels/<split>/*.txt``, and the
layouts Roboflow, CVAT and Label Studio export (``export.labels.yolo_txt``: ``../train/images``,
list files, CVAT YOLO 1.1's ``obj.data``, Label Studio's ``classes.txt``); a dataset without a val
split has a seeded tenth of its training images held out.

Label lines are ``class cx cy w h`` normalised to [0, 1] (the official format). Bad input is an
InputError that names the file and the line. Images are kept in memory (tiles are small); the
training view applies mosaic, flips and HSV jitter at native resolution (hole size in pixels is
what the model must learn, so there is no random rescaling beyond ``scale``).
"""

from __future__ import annotations

import logging
import random
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml

from export.labels.yolo_txt import class_names, read_darknet, split_entry
from runtime.errors import InputError

log = logging.getLogger(__name__)
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
PAD = 114


@dataclass(frozen=True)
class DataSpec:
    root: Path
    splits: dict[str, tuple[Path, ...]]  # split -> image folders
    names: tuple[str, ...]

    @property
    def nc(self) -> int:
        return len(self.names)


def _description_file(path: Path) -> Path:
    """data.yaml (or .yml), or CVAT YOLO 1.1's obj.data, for a folder; the file itself otherwise."""
    if path.is_dir():
        for name in ("data.yaml", "data.yml", "obj.data", "classes.txt"):
            if (path / name).is_file():
                return path / name
        path = path / "data.yaml"
    if not path.is_file():
        raise InputError(f"{path}: dataset description not found (want data.yaml with train/val and names, "
                         "CVAT's obj.data, or Label Studio's classes.txt beside images/ and labels/)")
    return path


def _held_out_val(train: tuple[Path, ...], where: Path, fraction: float = 0.1) -> tuple[tuple, tuple]:
    """(train, val) image files when the dataset names no val split: a seeded tenth of the images."""
    files = sorted({f for e in train for f in list_images(e)})
    if len(files) < 2:
        log.warning("%s: no val split and %d training image: validating on it", where, len(files))
        return tuple(files), tuple(files)
    n_val = max(1, round(len(files) * fraction))
    pick = set(np.random.default_rng(0).permutation(len(files))[:n_val].tolist())
    log.info("%s: no val split; holding out %d of %d training images for validation", where, n_val, len(files))
    return (tuple(f for i, f in enumerate(files) if i not in pick), tuple(f for i, f in enumerate(files) if i in pick))


def load_data_yaml(path: str | Path) -> DataSpec:
    """The dataset a data.yaml (Ultralytics, Roboflow, CVAT) or an obj.data (CVAT YOLO 1.1)
    describes; see ``export.labels.yolo_txt`` for the layouts."""
    path = _description_file(Path(path))
    if path.suffix == ".data":
        data = read_darknet(path)
    elif path.name == "classes.txt":  # Label Studio's YOLO export: classes.txt, images/, labels/
        names = [n.strip() for n in path.read_text(encoding="utf-8-sig").splitlines() if n.strip()]
        data = {"names": names, "train": "images"}
    else:
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8-sig")) or {}
        except yaml.YAMLError as err:
            raise InputError(f"{path}: not valid YAML") from err
    if not isinstance(data, dict):
        raise InputError(f"{path}: top level must be a mapping")
    root = Path(data.get("path") or path.parent)
    if not root.is_absolute():
        root = (path.parent / root).resolve()
    names = class_names(data.get("names"), data.get("nc"), path)
    bases = list(dict.fromkeys([root, path.parent.resolve()]))
    splits = {split: split_entry(data[split], bases, path) for split in ("train", "val", "test") if data.get(split)}
    if "train" not in splits:
        raise InputError(f"{path}: missing key 'train'")
    if "val" not in splits:
        splits["train"], splits["val"] = _held_out_val(splits["train"], path)
    return DataSpec(root=root, splits=splits, names=tuple(names))


def label_path(image: Path) -> Path:
    """The label file of ``image``: ``labels/`` in place of its path's last ``images/``
    (Ultralytics, Roboflow), else the ``.txt`` beside it (CVAT YOLO 1.1); the first one when neither
    exists (no objects)."""
    parts = list(image.parts)
    beside = image.with_suffix(".txt")
    for i in range(len(parts) - 1, -1, -1):
        if parts[i] == "images":
            parts[i] = "labels"
            swapped = Path(*parts).with_suffix(".txt")
            return beside if not swapped.is_file() and beside.is_file() else swapped
    return beside


def read_labels(path: Path, nc: int) -> np.ndarray:
    """[n, 5] float32 class, cx, cy, w, h (normalised). A missing file means no objects."""
    if not path.is_file():
        return np.zeros((0, 5), np.float32)
    rows = []
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        fields = line.split()
        polygon = len(fields) >= 7 and len(fields) % 2 == 1  # class x1 y1 x2 y2 x3 y3 ...: Roboflow's polygons
        if len(fields) != 5 and not polygon:
            raise InputError(f"{path}:{lineno}: expected 5 values 'class cx cy w h' (or a polygon 'class x1 y1 "
                             f"x2 y2 x3 y3 ...'), got {len(fields)}: {line.strip()!r}")
        try:
            values = [float(v) for v in fields]
        except ValueError as err:
            raise InputError(f"{path}:{lineno}: not a number in {line.strip()!r}") from err
        if not np.isfinite(values).all():
            raise InputError(f"{path}:{lineno}: not a finite number in {line.strip()!r}")
        cls = values[0]
        if cls != int(cls) or not 0 <= cls < nc:
            raise InputError(f"{path}:{lineno}: class {fields[0]!r} is not an integer in [0, {nc - 1}] "
                             f"({nc} class{'es' if nc > 1 else ''} in the dataset's names)")
        if polygon:
            xy = np.asarray(values[1:]).reshape(-1, 2)
            if xy.min() < 0 or xy.max() > 1:
                raise InputError(f"{path}:{lineno}: polygon points must be normalised to [0, 1]")
            (x0, y0), (x1, y1) = xy.min(0), xy.max(0)
            values = [cls, (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0]
        cx, cy, w, h = values[1:]
        if not (w > 0 and h > 0 and 0 <= cx <= 1 and 0 <= cy <= 1 and w <= 1 and h <= 1):
            raise InputError(f"{path}:{lineno}: box {cx} {cy} {w} {h} must be normalised to [0, 1] with w, h > 0")
        rows.append(values)
    return np.asarray(rows, np.float32).reshape(-1, 5)


def list_images(folder: Path) -> list[Path]:
    """The images of a split entry: a folder's, or the entry itself when it is an image file."""
    if folder.is_file() and folder.suffix.lower() in IMAGE_SUFFIXES:
        return [folder]
    if not folder.is_dir():
        raise InputError(f"{folder}: image folder not found")
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise InputError(f"{folder}: no images ({', '.join(IMAGE_SUFFIXES)})")
    return files


def image_families(folder: Path) -> dict[Path, dict[str, str]]:
    """Per image of ``folder`` (``ROOT/images/SPLIT``) its simulator families (bark, background,
    lighting) from ``ROOT/families.csv`` (``sim`` writes it); {} for a dataset without one."""
    root = folder.parent.parent
    path = root / "families.csv"
    if not path.is_file():
        return {}
    import csv

    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    if rows and not {"file"} <= set(rows[0]):
        raise InputError(f"{path}: expected a 'file' column (split,file,bark,background,lighting)")
    return {(root / r["file"]).resolve(): {k: v for k, v in r.items() if k not in ("split", "file")} for r in rows}


def without_families(files: list[Path], exclude: tuple[str, ...]) -> list[Path]:
    """``files`` less those of an excluded ``AXIS:FAMILY`` (leave one family out). A family that no
    image carries, or a dataset without families.csv, is an InputError: a held-out run must not
    quietly train on everything."""
    if not exclude:
        return files
    fams: dict[Path, dict[str, str]] = {}
    for folder in sorted({f.parent for f in files}):
        fams.update(image_families(folder))
    kept = files
    for text in exclude:
        axis, sep, family = str(text).partition(":")
        if not sep or not axis or not family:
            raise InputError(f"family {text!r}: expected AXIS:FAMILY, e.g. bark:flakes")
        values = {fams.get(f.resolve(), {}).get(axis) for f in files}
        if family not in values:
            known = ", ".join(sorted(v for v in values if v)) or "none recorded (no families.csv)"
            raise InputError(f"exclude {text}: no image of the split has that family (its {axis} families: {known})")
        kept = [f for f in kept if fams.get(f.resolve(), {}).get(axis) != family]
    return kept


def load_split(
    spec: DataSpec, split: str, limit: int | None = None, exclude: tuple[str, ...] = ()
) -> tuple[list[np.ndarray], list[np.ndarray], list[Path]]:
    """RGB images and their labels as [n, 5] class, cx, cy, w, h in pixels; ``exclude``: AXIS:FAMILY
    texts whose images are left out (``without_families``)."""
    if split not in spec.splits:
        raise InputError(f"{spec.root}: dataset has no {split!r} split")
    files = without_families([f for folder in spec.splits[split] for f in list_images(folder)], exclude)[:limit]
    images, labels = [], []
    for f in files:
        bgr = cv2.imread(str(f), cv2.IMREAD_COLOR)
        if bgr is None:
            raise InputError(f"{f}: not a readable image")
        h, w = bgr.shape[:2]
        lab = read_labels(label_path(f), spec.nc)
        lab[:, [1, 3]] *= w
        lab[:, [2, 4]] *= h
        images.append(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
        labels.append(lab)
    return images, labels, files


def all_box_wh(labels: list[np.ndarray]) -> np.ndarray:
    return np.concatenate([lab[:, 3:5] for lab in labels] or [np.zeros((0, 2))]).astype(np.float32)


@dataclass(frozen=True)
class Augment:
    mosaic: float = 0.5
    flip_lr: float = 0.5
    flip_ud: float = 0.5
    hsv_h: float = 0.015
    hsv_s: float = 0.7
    hsv_v: float = 0.4
    scale: float = 0.1


def _crop(img: np.ndarray, lab: np.ndarray, x0: int, y0: int, w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    """Crop (padding with 114 outside the image); keep boxes whose centre lies inside and >= 60 % area."""
    out = np.full((h, w, 3), PAD, np.uint8)
    ih, iw = img.shape[:2]
    sx0, sy0, sx1, sy1 = max(x0, 0), max(y0, 0), min(x0 + w, iw), min(y0 + h, ih)
    if sx1 > sx0 and sy1 > sy0:
        out[sy0 - y0:sy1 - y0, sx0 - x0:sx1 - x0] = img[sy0:sy1, sx0:sx1]
    if not len(lab):
        return out, lab
    xyxy = np.column_stack([lab[:, 1] - lab[:, 3] / 2, lab[:, 2] - lab[:, 4] / 2,
                            lab[:, 1] + lab[:, 3] / 2, lab[:, 2] + lab[:, 4] / 2]) - [x0, y0, x0, y0]
    clipped = np.column_stack([xyxy[:, 0].clip(0, w), xyxy[:, 1].clip(0, h),
                               xyxy[:, 2].clip(0, w), xyxy[:, 3].clip(0, h)])
    area0 = (xyxy[:, 2] - xyxy[:, 0]) * (xyxy[:, 3] - xyxy[:, 1])
    area1 = (clipped[:, 2] - clipped[:, 0]).clip(0) * (clipped[:, 3] - clipped[:, 1]).clip(0)
    keep = area1 >= 0.6 * area0
    c = clipped[keep]
    new = np.column_stack([lab[keep, 0], (c[:, 0] + c[:, 2]) / 2, (c[:, 1] + c[:, 3]) / 2,
                           c[:, 2] - c[:, 0], c[:, 3] - c[:, 1]])
    return out, new.astype(np.float32).reshape(-1, 5)


def augment_hsv(img: np.ndarray, rng: random.Random, aug: Augment) -> np.ndarray:
    gains = [rng.uniform(-1, 1) * g + 1 for g in (aug.hsv_h, aug.hsv_s, aug.hsv_v)]
    hue, sat, val = cv2.split(cv2.cvtColor(img, cv2.COLOR_RGB2HSV))
    x = np.arange(256, dtype=np.float32)
    lut_h = ((x * gains[0]) % 180).astype(np.uint8)
    lut_s = np.clip(x * gains[1], 0, 255).astype(np.uint8)
    lut_v = np.clip(x * gains[2], 0, 255).astype(np.uint8)
    hsv = cv2.merge((cv2.LUT(hue, lut_h), cv2.LUT(sat, lut_s), cv2.LUT(val, lut_v)))
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)


class TrainView:
    """Random training samples of ``size`` x ``size`` px from in-memory images."""

    def __init__(self, images: list[np.ndarray], labels: list[np.ndarray], size: int, aug: Augment, seed: int = 0):
        self.images, self.labels, self.size, self.aug = images, labels, size, aug
        self.rng = random.Random(seed)

    def _random_crop(self, i: int, w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
        img, lab = self.images[i], self.labels[i]
        if self.aug.scale > 0:
            s = 1.0 + self.rng.uniform(-self.aug.scale, self.aug.scale)
            img = cv2.resize(img, None, fx=s, fy=s, interpolation=cv2.INTER_LINEAR)
            lab = lab.copy()
            lab[:, 1:] *= s
        ih, iw = img.shape[:2]
        x0 = self.rng.randint(min(0, iw - w), max(0, iw - w))
        y0 = self.rng.randint(min(0, ih - h), max(0, ih - h))
        return _crop(img, lab, x0, y0, w, h)

    def sample(self) -> tuple[np.ndarray, np.ndarray]:
        s, n = self.size, len(self.images)
        if self.rng.random() < self.aug.mosaic:
            xc, yc = self.rng.randint(s // 4, 3 * s // 4), self.rng.randint(s // 4, 3 * s // 4)
            img = np.full((s, s, 3), PAD, np.uint8)
            labs = []
            for (x0, y0, x1, y1) in ((0, 0, xc, yc), (xc, 0, s, yc), (0, yc, xc, s), (xc, yc, s, s)):
                part, lab = self._random_crop(self.rng.randrange(n), x1 - x0, y1 - y0)
                img[y0:y1, x0:x1] = part
                lab = lab.copy()
                lab[:, 1] += x0
                lab[:, 2] += y0
                labs.append(lab)
            lab = np.concatenate(labs)
        else:
            img, lab = self._random_crop(self.rng.randrange(n), s, s)
            lab = lab.copy()
        if self.rng.random() < self.aug.flip_lr:
            img = img[:, ::-1]
            lab[:, 1] = s - lab[:, 1]
        if self.rng.random() < self.aug.flip_ud:
            img = img[::-1]
            lab[:, 2] = s - lab[:, 2]
        img = augment_hsv(np.ascontiguousarray(img), self.rng, self.aug)
        return img, lab

    def batch(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(n, 3, s, s) uint8 and targets [m, 6]: image index, class, cx, cy, w, h (px)."""
        imgs, targets = [], []
        for k in range(n):
            img, lab = self.sample()
            imgs.append(img.transpose(2, 0, 1))
            targets.append(np.column_stack([np.full(len(lab), k, np.float32), lab]))
        return np.stack(imgs), np.concatenate(targets).astype(np.float32).reshape(-1, 6)


def pad_to_stride(img: np.ndarray, stride: int = 32) -> np.ndarray:
    """Pad bottom/right with 114 to a multiple of ``stride`` (validation; labels unchanged)."""
    h, w = img.shape[:2]
    H, W = -(-h // stride) * stride, -(-w // stride) * stride
    if (H, W) == (h, w):
        return img
    out = np.full((H, W, 3), PAD, np.uint8)
    out[:h, :w] = img
    return out
