"""Camera intrinsics from a calibration YAML (``calib/*.yaml``), scaled to the frame at hand.

The calibration is for the sensor's full resolution. Frames may arrive binned or resized (the
simulator renders smaller frames, the camera may bin 2x2); the focal lengths then scale with the
image. A frame whose aspect ratio differs from the calibration's is not the calibrated camera
(or was cropped): ``for_frame`` refuses it with a FrameError instead of guessing.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass

import yaml

from .errors import ConfigError, FrameError
from .records import PIXEL_FORMATS, Intrinsics

log = logging.getLogger(__name__)

_REQUIRED = ("fx_px", "fy_px", "cx_px", "cy_px", "width_px", "height_px")


@dataclass(frozen=True)
class CameraCalibration:
    """What a calibration file holds: the intrinsics and, optionally, the sensor's Bayer pattern."""

    intrinsics: Intrinsics
    pixel_format: str | None = None
    camera: str = ""
    path: str = ""


def intrinsics_from_mapping(data: dict, where: str) -> CameraCalibration:
    """Build a CameraCalibration from a plain mapping (a calib YAML or campaign.json's camera)."""
    if not isinstance(data, dict):
        raise ConfigError(f"{where}: expected a mapping with {', '.join(_REQUIRED)}")
    missing = [k for k in _REQUIRED if k not in data]
    if missing:
        raise ConfigError(f"{where}: {missing[0]}: missing required key (need {', '.join(_REQUIRED)})")
    values: dict[str, int | float] = {}
    for k in _REQUIRED:
        v = data[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not -1e12 < v < 1e12:  # NaN, inf, absurd
            raise ConfigError(f"{where}: {k}: expected a number (finite, not absurd), got {str(v)[:60]!r}")
        values[k] = v
    try:
        intr = Intrinsics(fx_px=float(values["fx_px"]), fy_px=float(values["fy_px"]), cx_px=float(values["cx_px"]),
                          cy_px=float(values["cy_px"]), width_px=int(values["width_px"]),
                          height_px=int(values["height_px"]))
    except ValueError as err:
        raise ConfigError(f"{where}: {err}") from err
    fmt = data.get("bayer_pattern", data.get("pixel_format"))
    if fmt is not None and fmt not in PIXEL_FORMATS:
        raise ConfigError(f"{where}: bayer_pattern: {fmt!r} is not allowed; allowed: {', '.join(PIXEL_FORMATS)}")
    return CameraCalibration(intr, fmt, str(data.get("camera", "")), where)


def load_calibration(path: str | os.PathLike) -> CameraCalibration:
    """Read a calibration YAML; ConfigError naming the file on any problem."""
    where = os.fspath(path)
    try:
        with open(where, encoding="utf-8") as fh:
            data = yaml.safe_load(fh)
    except FileNotFoundError as err:
        raise ConfigError(f"{where}: intrinsics file not found") from err
    except OSError as err:
        raise ConfigError(f"{where}: cannot read intrinsics file ({err.strerror})") from err
    except UnicodeDecodeError as err:
        raise ConfigError(f"{where}: intrinsics file is not a text (UTF-8) file") from err
    except (yaml.YAMLError, ValueError, RecursionError) as err:
        raise ConfigError(f"{where}: intrinsics file is not valid YAML") from err
    return intrinsics_from_mapping(data, where)


def load_intrinsics(path: str | os.PathLike) -> Intrinsics:
    return load_calibration(path).intrinsics


def for_frame(intr: Intrinsics, width_px: int, height_px: int, tolerance: float = 0.01) -> Intrinsics:
    """Intrinsics for a frame of ``width_px`` x ``height_px``: the calibration scaled by the frame's
    width over the calibrated width. FrameError when the aspect ratio does not match (within
    ``tolerance``, relative), i.e. the frame is not an image of the calibrated camera."""
    if width_px == intr.width_px and height_px == intr.height_px:
        return intr
    sx = width_px / intr.width_px
    sy = height_px / intr.height_px
    if width_px <= 0 or height_px <= 0 or abs(sx - sy) > tolerance * max(sx, sy):
        raise FrameError(
            f"unexpected image size {width_px}x{height_px}: the intrinsics are for "
            f"{intr.width_px}x{intr.height_px} (or a scaled copy of that aspect ratio)"
        )
    return Intrinsics(
        fx_px=intr.fx_px * sx,
        fy_px=intr.fy_px * sy,
        cx_px=intr.cx_px * sx,
        cy_px=intr.cy_px * sy,
        width_px=width_px,
        height_px=height_px,
    )
