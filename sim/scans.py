"""Photo-scanned bark (CC0) and the outdoor photos behind the trunk: the catalogues and the loaders.

The files live in ``sim/assets/bark/`` and ``sim/assets/background/``; ``SOURCES.md`` beside them
says where each came from (repository, commit, path, licence, sha256) and how the committed file
was derived. ``BARK_SCANS`` is the catalogue: each texture's physical width (metres per texture
width, from the asset page) and its role: ``train`` textures may be drawn into training scenes,
``heldout`` ones never are unless a mix asks for them (evaluation uses them as real hole-free bark
at their true scale: ``sim.families.hard_negative_frames``).

``PHOTO_BACKGROUNDS`` is the catalogue of the real outdoor panoramas behind the trunk (the ``photo``
background family), with roles like the scans': ``train`` panoramas may be drawn into training
scenes, ``heldout`` ones never are unless a mix asks for them (``FamilyMix.photos``), so a
trunk model can be scored on a real background it has never seen.

A scan becomes a bark tile like the procedural ones (``sim.textures``): HxWx4 uint8, linear albedo
R, G, B relative to the texture's mean colour (255 = ``TILE_ALBEDO_SCALE`` x the mean) and height,
with mip levels; the mean colour itself is the bark colour of a scan tree.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

ASSETS = Path(__file__).resolve().parent / "assets"
ROLES = ("train", "heldout")


def _check_role(role: str | None, what: str = "role") -> None:
    if role is not None and role not in ROLES:
        raise ValueError(f"{what} must be one of {ROLES}, got {role!r}")


def _names(catalogue: dict, role: str | None) -> tuple[str, ...]:
    """A catalogue's names, all or those of one role, in catalogue order."""
    _check_role(role)
    return tuple(n for n, entry in catalogue.items() if role is None or entry.role == role)


def _entry(catalogue: dict, name: str, what: str):
    try:
        return catalogue[name]
    except KeyError:
        raise ValueError(f"unknown {what} {name!r}; known: {', '.join(catalogue)}") from None


@dataclass(frozen=True)
class BarkScan:
    """One photo-scanned bark texture: colour and height maps (seamless, square, power-of-two
    side), ``width_m`` metres of bark across the texture's width, its role and what it is."""

    name: str
    colour_file: str
    height_file: str
    width_m: float
    role: str
    what: str

    def __post_init__(self) -> None:
        _check_role(self.role, f"bark scan {self.name}: role")
        if not 0.05 <= self.width_m <= 10.0:
            raise ValueError(f"bark scan {self.name}: width_m out of range 0.05..10: {self.width_m}")


BARK_SCANS: dict[str, BarkScan] = {s.name: s for s in (
    BarkScan("bark_brown_02", "bark_brown_02_colour.jpg", "bark_brown_02_height.jpg", 1.0, "train",
             "Poly Haven bark_brown_02: brown, deeply ridged broadleaf bark with moss"),
    BarkScan("bark014", "bark014_colour.jpg", "bark014_height.jpg", 1.2, "heldout",
             "ambientCG Bark014: fir, reddish-brown fine scaly plates"),
    BarkScan("bark_willow_02", "bark_willow_02_colour.jpg", "bark_willow_02_height.jpg", 1.0, "heldout",
             "Poly Haven bark_willow_02: grey-brown interlaced ridges and flakes"),
)}


@dataclass(frozen=True)
class PhotoBackground:
    """One real outdoor panorama (8-bit sRGB JPEG, equirectangular, 360 degrees across, horizon at
    mid-height) in ``sim/assets/background/``, its role and what it shows."""

    name: str
    file: str
    role: str
    what: str

    def __post_init__(self) -> None:
        _check_role(self.role, f"photo background {self.name}: role")
        if not self.file.endswith(".jpg"):
            raise ValueError(f"photo background {self.name}: file must be a .jpg, got {self.file!r}")


PHOTO_BACKGROUNDS: dict[str, PhotoBackground] = {b.name: b for b in (
    PhotoBackground("forest_slope", "forest_slope_ldr.jpg", "train",
                    "Poly Haven forest_slope: sunlit spruce-pine forest on a slope"),
    PhotoBackground("rooitou_park", "rooitou_park_ldr.jpg", "train",
                    "Poly Haven rooitou_park: sunny park meadow, a line of broadleaf trees, bright sky"),
    PhotoBackground("immenstadter_horn", "immenstadter_horn_ldr.jpg", "heldout",
                    "Poly Haven immenstadter_horn: alpine pasture with spruce groups and a fence, cloudy sky"),
    PhotoBackground("dikhololo_night", "dikhololo_night_ldr.jpg", "heldout",
                    "Poly Haven dikhololo_night: bushveld at night (long exposure), dry grass, acacias, tracks"),
)}


def scan_names(role: str | None = None) -> tuple[str, ...]:
    """The catalogue's texture names, all or those of one role, in catalogue order."""
    return _names(BARK_SCANS, role)


def photo_background_names(role: str | None = None) -> tuple[str, ...]:
    """The photo backgrounds' names, all or those of one role, in catalogue order."""
    return _names(PHOTO_BACKGROUNDS, role)


def photo_background_entry(name: str) -> PhotoBackground:
    entry: PhotoBackground = _entry(PHOTO_BACKGROUNDS, name, "photo background")
    return entry


def bark_scan(name: str) -> BarkScan:
    entry: BarkScan = _entry(BARK_SCANS, name, "bark scan")
    return entry


def _read(path: Path, flags: int) -> np.ndarray:
    img = cv2.imread(str(path), flags)
    if img is None:
        raise FileNotFoundError(f"cannot read asset {path}")
    return img


def srgb_to_linear(u8: np.ndarray) -> np.ndarray:
    c = u8.astype(np.float32) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


@lru_cache(maxsize=8)
def scan_tile_levels(name: str) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """(mip levels of the scan's tile, its reference linear RGB colour: what tile value
    255 / TILE_ALBEDO_SCALE stands for). Levels as ``sim.textures``' tiles: HxWx4 uint8, read-only."""
    from .textures import TILE_ALBEDO_SCALE, _mip_levels

    scan = bark_scan(name)
    bgr = _read(ASSETS / "bark" / scan.colour_file, cv2.IMREAD_COLOR)
    height = _read(ASSETS / "bark" / scan.height_file, cv2.IMREAD_GRAYSCALE)
    if bgr.shape[:2] != height.shape or bgr.shape[0] != bgr.shape[1] or bgr.shape[0] & (bgr.shape[0] - 1):
        raise ValueError(f"bark scan {name}: colour and height must be the same power-of-two square, "
                         f"got {bgr.shape[:2]} and {height.shape}")
    lin = srgb_to_linear(bgr[..., ::-1]).reshape(-1, 3)
    # the reference colour: the mean, or higher where the scan's highlights would not fit the
    # tile's range (255 = TILE_ALBEDO_SCALE x the reference) otherwise
    ref = np.maximum(lin.mean(axis=0), np.percentile(lin, 99.9, axis=0) / TILE_ALBEDO_SCALE)
    rel = lin.reshape(bgr.shape) / ref[None, None, :] * (255.0 / TILE_ALBEDO_SCALE)
    level0 = np.dstack([np.clip(rel + 0.5, 0, 255).astype(np.uint8), height])
    return _mip_levels(level0, 4), ref.astype(np.float32)


@lru_cache(maxsize=len(PHOTO_BACKGROUNDS))
def photo_background(name: str = "forest_slope") -> np.ndarray:
    """An outdoor panorama as linear RGB float32 (equirectangular, 360 degrees across), read-only."""
    entry = photo_background_entry(name)
    lin = srgb_to_linear(_read(ASSETS / "background" / entry.file, cv2.IMREAD_COLOR)[..., ::-1])
    lin.setflags(write=False)
    return lin
