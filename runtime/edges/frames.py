"""Frame sources: folders of images and simulator campaigns, yielding ``Frame`` records.

* A **folder** of PNG / JPEG / TIFF images is one tree. Three-channel images are RGB; one-channel
  images are raw Bayer in the pattern named by ``frames.pixel_format``, else the campaign's
  ``pixel_format``, else the calibration file's ``bayer_pattern``, else Mono8. Distance and pose
  per frame come from a sidecar ``frames.csv`` (columns ``file,timestamp_s,distance_m,north_m,
  east_m,down_m,roll_rad,pitch_rad,yaw_rad,lat_deg,lon_deg``; optional ``distance_age_s``,
  ``alt_m``; an empty cell is unknown) or from ``frames.fixed_distance_m``. Optional motion columns
  for the smear gate (``runtime.stages.quality.check_motion``): ``exposure_s`` (the frame's exposure
  time), ``vn_mps, ve_mps, vd_mps`` (the vehicle's NED velocity; all three or none) and ``yaw_rate_rps``;
  the velocity is read with a pose (the smear needs the camera's bearing, ``yaw_rad``).
* A **campaign** folder holds ``campaign.json`` (``{"format": "barkscan-campaign", ...}``) and one
  sub-folder per tree; the simulator's ground truth in ``truth/`` is never read.
* A folder without ``campaign.json`` whose sub-folders hold images is a campaign of those trees.

A file that cannot become a frame (not an image, unreadable, malformed sidecar row) is yielded as
a ``SkippedFrame`` with the reason, so it is reported and the run goes on.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
from collections.abc import Container, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from runtime.errors import InputError
from runtime.intrinsics import CameraCalibration, intrinsics_from_mapping
from runtime.records import PIXEL_FORMATS, Frame, PixelFormat, Pose

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff")
SIDECAR = "frames.csv"
CAMPAIGN_FILE = "campaign.json"
IGNORED_NAMES = frozenset({SIDECAR, CAMPAIGN_FILE, "truth"})
FLOAT_COLUMNS = ("timestamp_s", "distance_m", "distance_age_s", "north_m", "east_m", "down_m",
                 "roll_rad", "pitch_rad", "yaw_rad", "lat_deg", "lon_deg", "alt_m",
                 "exposure_s", "vn_mps", "ve_mps", "vd_mps", "yaw_rate_rps")
POSE_COLUMNS = ("north_m", "east_m", "down_m", "roll_rad", "pitch_rad", "yaw_rad")
VELOCITY_COLUMNS = ("vn_mps", "ve_mps", "vd_mps")


@dataclass(frozen=True)
class FramesConfig:
    """How frame folders are read."""

    # format of the images; None = RGB8 for 3-channel files, else the campaign's or calibration's Bayer pattern
    pixel_format: PixelFormat | None = None
    # camera-trunk distance used when no sidecar value (a LiDAR's working range, not 0)
    fixed_distance_m: float | None = field(default=None, metadata={"above": 0.0, "max": 100.0})
    sidecar: str = SIDECAR  # file name of the per-frame sidecar inside each tree folder

    def __post_init__(self) -> None:
        name = self.sidecar
        if not name.strip() or name in (".", "..") or "/" in name or "\\" in name:
            raise ValueError(f"sidecar: {name!r} is not a file name (one name, found in each tree folder)")


@dataclass(frozen=True)
class SkippedFrame:
    """A file that could not become a Frame, with the reason; reported like an unusable frame."""

    frame_id: str
    tree_id: str
    source: str
    reason: str
    capture_time_s: float = 0.0


@dataclass(frozen=True)
class SidecarRow:
    file: str
    line: int
    values: dict[str, float | None]

    def get(self, name: str) -> float | None:
        return self.values.get(name)

    @property
    def pose(self) -> Pose | None:
        if all(self.values.get(c) is None for c in POSE_COLUMNS):
            return None
        kw = {c: (self.values.get(c) or 0.0) for c in POSE_COLUMNS}
        vn, ve, vd = (self.values.get(c) for c in VELOCITY_COLUMNS)
        return Pose(**kw, lat_deg=self.values.get("lat_deg"), lon_deg=self.values.get("lon_deg"),
                    alt_m=self.values.get("alt_m"),
                    velocity_ned_mps=None if vn is None or ve is None or vd is None else (vn, ve, vd),
                    yaw_rate_rps=self.values.get("yaw_rate_rps"))


@dataclass(frozen=True)
class Sidecar:
    rows: dict[str, SidecarRow]
    problems: dict[str, str]  # file -> reason its row could not be used


def _cell(text: str) -> float | None:
    text = text.strip()
    if text == "" or text.lower() in ("nan", "none", "null"):
        return None
    value = float(text)  # ValueError for non-numbers
    return value if math.isfinite(value) else None


def parse_sidecar(text: str, where: str) -> Sidecar:
    """Parse a frames.csv. InputError when the header has no ``file`` column; a row with a
    non-numeric value lands in ``problems`` (that frame is reported, the others are used)."""
    reader = csv.reader(io.StringIO(text))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError(f"{where}: empty sidecar (need a header with a 'file' column)") from None
    if "file" not in header:
        raise InputError(f"{where}: header has no 'file' column (got {', '.join(header) or 'nothing'})")
    unknown = [h for h in header if h != "file" and h not in FLOAT_COLUMNS]
    if unknown:
        log.info("%s: ignoring columns %s", where, ", ".join(unknown))
    rows: dict[str, SidecarRow] = {}
    problems: dict[str, str] = {}
    for line_no, cells in enumerate(reader, start=2):
        if not cells or all(not c.strip() for c in cells):
            continue
        rec = dict(zip(header, cells))
        name = rec.get("file", "").strip()
        if not name:
            log.warning("%s line %d: no file name, row ignored", where, line_no)
            continue
        if len(cells) != len(header):
            problems[name] = f"{where} line {line_no}: {len(cells)} cells, header has {len(header)}"
            continue
        values: dict[str, float | None] = {}
        try:
            for col in FLOAT_COLUMNS:
                if col in rec:
                    values[col] = _cell(rec[col])
        except ValueError:
            problems[name] = f"{where} line {line_no}: {col}: {rec[col].strip()!r} is not a number"
            continue
        bad = _motion_problem(values)
        if bad:
            problems[name] = f"{where} line {line_no}: {bad}"
            continue
        if name in rows or name in problems:
            problems[name] = f"{where} line {line_no}: file {name!r} listed twice"
            rows.pop(name, None)
            continue
        rows[name] = SidecarRow(name, line_no, values)
    return Sidecar(rows, problems)


def _motion_problem(values: dict[str, float | None]) -> str | None:
    """Why a row's motion columns cannot be used (exposure not positive, part of a velocity), or None."""
    exposure = values.get("exposure_s")
    if exposure is not None and exposure <= 0:
        return f"exposure_s: {exposure:g} is not a positive exposure time in seconds"
    given = [c for c in VELOCITY_COLUMNS if values.get(c) is not None]
    if given and len(given) < len(VELOCITY_COLUMNS):
        return f"velocity needs all of {', '.join(VELOCITY_COLUMNS)}; only {', '.join(given)} given"
    return None


def read_image(path: Path) -> np.ndarray:
    """The image as HxWx3 RGB or HxW uint8. InputError with the reason otherwise."""
    try:
        data = np.fromfile(str(path), np.uint8) if path.stat().st_size else np.zeros(0, np.uint8)
    except OSError as err:
        raise InputError(f"{path}: cannot read ({err.strerror})") from err
    try:
        img = cv2.imdecode(data, cv2.IMREAD_UNCHANGED) if data.size else None
    except cv2.error as err:  # e.g. a header claiming more pixels than CV_IO_MAX_IMAGE_PIXELS
        if "CV_IO_MAX_IMAGE_PIXELS" in str(err):
            raise InputError(f"{path}: the image header claims more pixels than an image may have "
                             "(OpenCV's CV_IO_MAX_IMAGE_PIXELS)") from err
        raise InputError(f"{path}: image cannot be decoded ({' '.join(str(err).split())})") from err
    except MemoryError as err:
        raise InputError(f"{path}: image too large to decode in memory") from err
    if img is None:
        raise InputError(f"{path}: unreadable image (not a valid {path.suffix.lstrip('.').upper()} file)")
    if img.dtype != np.uint8:
        raise InputError(f"{path}: {img.dtype} pixels are not supported (8-bit images only)")
    if img.ndim == 3 and img.shape[2] == 1:
        img = img[:, :, 0]
    if img.ndim == 3:
        if img.shape[2] == 4:
            img = img[:, :, :3]
        if img.shape[2] != 3:
            raise InputError(f"{path}: {img.shape[2]}-channel images are not supported")
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    return np.ascontiguousarray(img)


@dataclass
class FolderSource:
    """One tree's frames: the images in ``folder``, in name order."""

    folder: Path
    tree_id: str
    cfg: FramesConfig = field(default_factory=FramesConfig)
    default_pixel_format: str | None = None  # from the campaign or the calibration

    def files(self) -> list[Path]:
        return sorted(p for p in self.folder.iterdir()
                      if p.name not in IGNORED_NAMES and p.name != self.cfg.sidecar and not p.name.startswith("."))

    def _sidecar(self) -> tuple[Sidecar | None, str | None]:
        path = self.folder / self.cfg.sidecar
        if not path.is_file():
            return None, None
        try:
            return parse_sidecar(path.read_text(encoding="utf-8", errors="replace"), str(path)), None
        except InputError as err:
            return None, str(err)

    def __iter__(self) -> Iterator[Frame | SkippedFrame]:
        return self.items()

    def items(self, skip: Container[str] = (), only: Container[str] | None = None) -> Iterator[Frame | SkippedFrame]:
        """Frames (and skipped files) in name order; frame ids in ``skip`` (already processed)
        are not read; with ``only``, just those frame ids."""
        sidecar, sidecar_error = self._sidecar()
        for index, path in enumerate(self.files()):
            frame_id = path.stem if path.suffix.lower() in IMAGE_SUFFIXES else path.name
            if path.is_dir() or frame_id in skip or (only is not None and frame_id not in only):
                continue
            if path.suffix.lower() not in IMAGE_SUFFIXES:
                yield SkippedFrame(frame_id, self.tree_id, str(path), f"not an image file ({path.name})", float(index))
                continue
            if sidecar_error:
                yield SkippedFrame(frame_id, self.tree_id, str(path), sidecar_error, float(index))
                continue
            if sidecar is not None and path.name in sidecar.problems:
                yield SkippedFrame(frame_id, self.tree_id, str(path), sidecar.problems[path.name], float(index))
                continue
            row = sidecar.rows.get(path.name) if sidecar is not None else None
            try:
                yield self._frame(path, frame_id, index, row)
            except InputError as err:
                yield SkippedFrame(frame_id, self.tree_id, str(path), str(err), float(index))

    def _frame(self, path: Path, frame_id: str, index: int, row: SidecarRow | None) -> Frame:
        pixels = read_image(path)
        if pixels.ndim == 3:
            if self.cfg.pixel_format not in (None, "RGB8"):
                raise InputError(f"{path}: RGB image, but frames.pixel_format is {self.cfg.pixel_format}")
            fmt = "RGB8"
        else:
            fmt = self.cfg.pixel_format or self.default_pixel_format or "Mono8"
            if fmt == "RGB8":
                raise InputError(f"{path}: one-channel image, but the pixel format is RGB8")
        t = row.get("timestamp_s") if row else None
        distance = row.get("distance_m") if row else None
        age = row.get("distance_age_s") if row else None
        if distance is None and self.cfg.fixed_distance_m is not None:
            distance, age = self.cfg.fixed_distance_m, None
        elif distance is not None and age is None:
            age = 0.0  # a sidecar distance is the reading matched to this frame
        return Frame(
            frame_id=frame_id,
            tree_id=self.tree_id,
            pixels=pixels,
            pixel_format=fmt,
            capture_time_s=float(index) if t is None else t,
            distance_m=distance,
            distance_age_s=age,
            pose=row.pose if row else None,
            source=str(path),
            exposure_s=row.get("exposure_s") if row else None,
        )


@dataclass
class Campaign:
    """The trees of a campaign folder, and the camera it declares (if any)."""

    root: Path
    trees: list[FolderSource]
    calibration: CameraCalibration | None = None
    pixel_format: str | None = None
    meta: dict = field(default_factory=dict)
    missing: tuple[str, ...] = ()  # trees campaign.json lists that have no folder: reported, never dropped


def _has_images(folder: Path) -> bool:
    return any(p.suffix.lower() in IMAGE_SUFFIXES for p in folder.iterdir() if p.is_file())


def open_campaign(root: str | Path, cfg: FramesConfig | None = None,
                  default_pixel_format: str | None = None) -> Campaign:
    """Open a campaign folder, a folder of tree folders, or a single tree folder.

    InputError (one line naming the folder) when it does not exist or holds no images at all."""
    cfg = cfg or FramesConfig()
    root = Path(root)
    if not root.is_dir():
        raise InputError(f"{root}: no such folder")
    meta: dict = {}
    calibration = None
    fmt = default_pixel_format
    cfile = root / CAMPAIGN_FILE
    if cfile.is_file():
        try:
            meta = json.loads(cfile.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise InputError(f"{cfile}: not readable JSON ({err})") from err
        if not isinstance(meta, dict) or meta.get("format") != "barkscan-campaign":
            raise InputError(f"{cfile}: not a barkscan campaign (format must be 'barkscan-campaign')")
        if meta.get("pixel_format") is not None:
            if meta["pixel_format"] not in PIXEL_FORMATS:
                raise InputError(f"{cfile}: pixel_format {meta['pixel_format']!r} not in {', '.join(PIXEL_FORMATS)}")
            fmt = meta["pixel_format"]
        cam = meta.get("camera")
        if isinstance(cam, dict) and all(k in cam for k in ("fx_px", "fy_px", "width_px", "height_px")):
            cam = {"cx_px": cam["width_px"] / 2, "cy_px": cam["height_px"] / 2, **cam}
            cam.pop("pixel_format", None)
            keys = ("fx_px", "fy_px", "cx_px", "cy_px", "width_px", "height_px")
            calibration = intrinsics_from_mapping({k: cam[k] for k in keys}, f"{cfile}: camera")
    subdirs = sorted(p for p in root.iterdir()
                     if p.is_dir() and p.name not in IGNORED_NAMES and not p.name.startswith("."))
    if cfile.is_file():
        folders = subdirs
    elif _has_images(root):
        folders = [root]
    else:
        folders = [p for p in subdirs if _has_images(p)]
    if not folders or not any(_has_images(p) for p in folders):
        raise InputError(f"{root}: no images found (expected PNG/JPEG/TIFF files, one sub-folder per tree)")
    trees = [FolderSource(p, p.name, cfg, fmt) for p in folders]
    listed = meta.get("trees")
    missing: tuple[str, ...] = ()
    if isinstance(listed, list):
        present = {t.tree_id for t in trees}
        missing = tuple(str(t) for t in listed if str(t) not in present)
        for tree_id in missing:
            log.warning("%s: tree %s is listed but has no folder", cfile, tree_id)
    return Campaign(root, trees, calibration, fmt, meta, missing)
