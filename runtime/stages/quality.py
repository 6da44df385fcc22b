"""Frame quality gates: distance (present, fresh, in range, holes resolvable), motion smear (the
drone's motion during the exposure), trunk present, exposure (clipped highlights, too dark) and blur.

A frame that fails a gate is kept with the reason and not counted in its tree's holes per
area; a failed gate is never an exception. The measures are computed on the trunk pixels only
(the background is irrelevant to whether holes on the bark can be seen); they are an
``ExposureStats`` record (``runtime.records``), carried on the frame's result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from runtime.records import ExposureStats, Frame, Intrinsics, TrunkMask
from runtime.stages.area import expected_hole_radius_px
from runtime.stages.resample import area_downscale

# what each exposure gate's reason starts with (check_exposure), in the order they are tried
EXPOSURE_GATES: tuple[str, ...] = ("clipped highlights", "too dark", "holes not resolvable", "blurred")


@dataclass(frozen=True)
class QualityConfig:
    """Gates a frame must pass to count. Fractions are of the trunk's pixels; levels are 0-255."""

    max_distance_age_s: float = field(default=0.5, metadata={"min": 0.0, "max": 60.0})  # older LiDAR reading = stale
    min_distance_m: float = field(default=0.3, metadata={"min": 0.0, "max": 100.0})
    max_distance_m: float = field(default=8.0, metadata={"above": 0.0, "max": 100.0})
    hole_diameter_m: float = field(default=2.5e-3, metadata={"min": 1e-4, "max": 0.05})  # Ips typographus
    min_hole_radius_px: float = field(default=1.0, metadata={"min": 0.0, "max": 100.0})  # holes smaller cannot be seen
    min_trunk_coverage: float = field(default=0.02, metadata={"min": 0.0, "max": 1.0})  # of the frame
    min_trunk_width_px: float = field(default=16.0, metadata={"min": 0.0, "max": 10000.0})
    clip_level: int = field(default=250, metadata={"min": 1, "max": 255})
    max_clipped_fraction: float = field(default=0.25, metadata={"min": 0.0, "max": 1.0})
    min_mean_level: float = field(default=20.0, metadata={"min": 0.0, "max": 255.0})
    # 0 (default) disables the blur gate: the measure cannot see blur under sensor noise, and at 0.45 it refused
    # sharp frames of coarse bark (docs/quality-2026-12-25-sharpness-gate.md); the measure is recorded either way
    min_sharpness: float = field(default=0.0, metadata={"min": 0.0, "max": 10.0})
    sample_width_px: int = field(default=512, metadata={"min": 32, "max": 16384})  # exposure/blur measured here
    # holes resolvable against the noise: half the bark level over the noise of a hole-sized mean (below 30 the
    # visible-hole recall at the counting cut was 0.04 on the simulator's families); 0 disables
    min_hole_cnr: float = field(default=0.0, metadata={"min": 0.0, "max": 1000.0})
    cnr_window_px: int = field(default=384, metadata={"min": 64, "max": 4096})  # full-resolution window it uses
    # the drone's motion during the exposure, in hole diameters (motion_smear_px); a smear of 0.5 / 1 diameter cut
    # the visible-hole recall at the counting cut from 0.18 to 0.08 / 0.02 on the simulator's families
    # (docs/quality-2026-12-25-motion-smear.md); 0 disables. Frames without exposure time or velocity pass
    max_smear_hole_diameters: float = field(default=0.5, metadata={"min": 0.0, "max": 100.0})

    def __post_init__(self) -> None:
        if self.min_distance_m >= self.max_distance_m:
            raise ValueError(f"min_distance_m ({self.min_distance_m}) must be below max_distance_m "
                             f"({self.max_distance_m})")


def check_distance(frame: Frame, cfg: QualityConfig, intr: Intrinsics) -> str | None:
    """The reason the frame's distance cannot be used, or None."""
    d = frame.distance_m
    if d is None or not math.isfinite(d):
        return "no distance for this frame (no LiDAR reading, sidecar row or fixed distance)"
    if frame.distance_age_s is not None and frame.distance_age_s > cfg.max_distance_age_s:
        return f"stale distance: {frame.distance_age_s:.2f} s old (max {cfg.max_distance_age_s:g} s)"
    if not cfg.min_distance_m <= d <= cfg.max_distance_m:
        return f"distance {d:.2f} m outside {cfg.min_distance_m:g}-{cfg.max_distance_m:g} m"
    r = expected_hole_radius_px(d, intr, cfg.hole_diameter_m)
    if r < cfg.min_hole_radius_px:
        return f"holes unresolvable: expected radius {r:.2f} px < {cfg.min_hole_radius_px:g} px at {d:.2f} m"
    return None


def motion_smear_px(frame: Frame, distance_m: float, intr: Intrinsics, mount_yaw_rad: float = 0.0,
                    mount_pitch_rad: float = 0.0) -> float | None:
    """How far the bark moves across the image during the frame's exposure, in pixels, from what the
    drone knows (not from the image: under sensor noise no image measure sees it, see the module's
    sharpness notes); None without an exposure time or a velocity.

    The camera looks along the bearing yaw + ``mount_yaw_rad`` at the elevation ``mount_pitch_rad``, kept
    level by its gimbal (as ``runtime.stages.geo``). The vehicle's velocity across that line of sight moves
    the bark at distance ``distance_m`` by v x fx / d pixels per second (along it: no smear); its yaw rate
    turns the line of sight by yaw rate x cos(elevation) radians per second, fx pixels per radian. Both
    add in the image's horizontal; smear = exposure x |image velocity|. An unknown yaw rate counts as 0.
    Lens distortion and the roll of the image about its centre are left out (a hover's yaw is slow)."""
    pose = frame.pose
    if frame.exposure_s is None or pose is None or pose.velocity_ned_mps is None:
        return None
    if not (math.isfinite(distance_m) and distance_m > 0):
        raise ValueError(f"distance_m must be a positive number, got {distance_m!r}")
    az, el = pose.yaw_rad + mount_yaw_rad, mount_pitch_rad
    right = (-math.sin(az), math.cos(az), 0.0)  # the image's +x in NED
    down = (math.sin(el) * math.cos(az), math.sin(el) * math.sin(az), math.cos(el))  # the image's +y
    v = pose.velocity_ned_mps
    vx = sum(a * b for a, b in zip(v, right))
    vy = sum(a * b for a, b in zip(v, down))
    yaw_rate = pose.yaw_rate_rps or 0.0
    # the scene moves against the camera: -v/d for translation, -yaw rate for turning right
    ux = -(vx / distance_m + yaw_rate * math.cos(el)) * intr.fx_px
    uy = -(vy / distance_m) * intr.fy_px
    return float(frame.exposure_s * math.hypot(ux, uy))


def check_motion(smear_px: float | None, exposure_s: float | None, cfg: QualityConfig,
                 hole_radius_px: float) -> str | None:
    """The reason the frame is too smeared by the drone's motion to count (``motion_smear_px``, over
    ``max_smear_hole_diameters`` hole diameters), or None (also when the smear is unknown)."""
    if smear_px is None or cfg.max_smear_hole_diameters <= 0 or hole_radius_px <= 0:
        return None
    diameters = smear_px / (2.0 * hole_radius_px)
    if diameters <= cfg.max_smear_hole_diameters:
        return None
    during = f" in the {exposure_s * 1e3:.2f} ms exposure" if exposure_s is not None else ""
    return (f"motion smear: {smear_px:.1f} px{during} = {diameters:.2f} hole diameters "
            f"(max {cfg.max_smear_hole_diameters:g})")


def check_trunk(trunk: TrunkMask, cfg: QualityConfig) -> str | None:
    if trunk.empty or not trunk.mask.any():
        return "no trunk found"
    if trunk.coverage < cfg.min_trunk_coverage:
        return f"trunk covers {trunk.coverage:.1%} of the frame (min {cfg.min_trunk_coverage:.1%})"
    if trunk.width_px < cfg.min_trunk_width_px:
        return f"trunk only {trunk.width_px:.0f} px wide (min {cfg.min_trunk_width_px:g} px)"
    return None


def hole_contrast_to_noise(rgb: np.ndarray, mask: np.ndarray, center_xy: tuple[int, int], hole_radius_px: float,
                           window_px: int = 384) -> float:
    """How well a hole stands out of the sensor noise, at full resolution in a ``window_px`` square
    around ``center_xy`` on the (eroded) trunk: half the mean grey level (a hole's contrast, taken
    as half the bark's level) over the noise of a hole-sized mean, robust sigma of the grey image
    minus its 1-px Gaussian blur / max(1, ``hole_radius_px``). 0.0 when the window holds too little
    trunk to tell. Dark, noisy and far frames read low; on the simulator's families it ordered the
    frames by their visible-hole recall (docs/quality-2026-12-25-sharpness-gate.md)."""
    h, w = mask.shape
    half = window_px // 2
    x0 = int(min(max(center_xy[0] - half, 0), max(w - window_px, 0)))
    y0 = int(min(max(center_xy[1] - half, 0), max(h - window_px, 0)))
    win = rgb[y0:y0 + window_px, x0:x0 + window_px]
    inner = cv2.erode(mask[y0:y0 + window_px, x0:x0 + window_px].astype(np.uint8), np.ones((15, 15), np.uint8))
    sel = inner.astype(bool)
    if int(sel.sum()) < 1024:
        return 0.0
    gray = cv2.cvtColor(np.ascontiguousarray(win), cv2.COLOR_RGB2GRAY).astype(np.float32)
    fine = (gray - cv2.GaussianBlur(gray, (0, 0), 1.0))[sel]
    sigma = max(0.5, 1.4826 * float(np.median(np.abs(fine - np.median(fine)))))
    return 0.5 * float(gray[sel].mean()) * max(1.0, hole_radius_px) / sigma


def measure_exposure(rgb: np.ndarray, mask: np.ndarray, cfg: QualityConfig,
                     hole_radius_px: float | None = None) -> ExposureStats:
    """Clipped fraction, mean level and sharpness on the trunk, at ``sample_width_px`` width.

    Sharpness is contrast-normalised: the mean |second derivative| along x and along y (the
    smaller of the two: motion blur smears one direction) over mean |image - its 4-px Gaussian
    blur|; a smear of a low-noise image removes the finest texture first and lowers it, a darker
    or flatter exposure of the same sharp bark does not. Measured on the simulator's families
    (blur drawn before the sensor noise, as in a camera): the noise keeps the finest detail, so
    motion blur of two hole diameters leaves it at a median 0.96 of its sharp value and strong defocus
    does not lower it, while coarse bark (furrowed, the photo scans) reads 0.3-0.5 when sharp. It
    is recorded with every frame; ``min_sharpness`` (off by default) gates on it. With
    ``hole_radius_px`` (the expected hole radius at the frame's distance) it also measures
    ``hole_contrast_to_noise`` around the trunk's centre (else ``hole_cnr`` is 0)."""
    full_rgb, full_mask = rgb, mask
    h, w = mask.shape
    scale = min(1.0, cfg.sample_width_px / w)
    if scale < 1.0:
        size = (max(8, round(w * scale)), max(8, round(h * scale)))
        rgb = area_downscale(rgb, size)
        mask = cv2.resize(mask.astype(np.uint8), size, interpolation=cv2.INTER_NEAREST).astype(bool)
    m8 = mask.astype(np.uint8)
    n_mask = cv2.countNonZero(m8)
    if n_mask == 0:
        return ExposureStats(0.0, 0.0, 0.0)
    # masked means through cv2.mean / countNonZero: no boolean gathers (copies) on the hot path
    brightest = cv2.max(cv2.max(rgb[..., 0], rgb[..., 1]), rgb[..., 2])
    clipped = cv2.countNonZero(cv2.bitwise_and(m8, (brightest >= cfg.clip_level).view(np.uint8))) / n_mask
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)
    mean_level = cv2.mean(gray, m8)[0]
    inner = cv2.erode(m8, np.ones((9, 9), np.uint8))
    if cv2.countNonZero(inner) < 64:
        inner = m8
    d2x = np.abs(cv2.filter2D(gray, cv2.CV_32F, np.array([[1.0, -2.0, 1.0]], np.float32)))
    d2y = np.abs(cv2.filter2D(gray, cv2.CV_32F, np.array([[1.0], [-2.0], [1.0]], np.float32)))
    detail = cv2.absdiff(gray, cv2.GaussianBlur(gray, (0, 0), 4.0))
    denom = cv2.mean(detail, inner)[0]
    # motion blur smears along one direction: the weaker direction's fine detail decides
    sharp = float(min(cv2.mean(d2x, inner)[0], cv2.mean(d2y, inner)[0]) / denom) if denom > 1e-6 else 0.0
    # direct sun casts hard shadows between the bark scales (where a hole detector finds most of
    # its false positives): the share of pixels below half their 6-px neighbourhood mean
    dark = (gray < 0.5 * cv2.GaussianBlur(gray, (0, 0), 6.0)).view(np.uint8)
    shadow = cv2.countNonZero(cv2.bitwise_and(dark, inner)) / cv2.countNonZero(inner)
    cnr = 0.0
    if hole_radius_px is not None:
        mom = cv2.moments(m8, binaryImage=True)
        center = (round(mom["m10"] / mom["m00"] / scale), round(mom["m01"] / mom["m00"] / scale))
        cnr = hole_contrast_to_noise(full_rgb, full_mask, center, hole_radius_px, cfg.cnr_window_px)
    return ExposureStats(clipped, mean_level, sharp, shadow, cnr)


def check_exposure(stats: ExposureStats, cfg: QualityConfig) -> str | None:
    if stats.clipped_fraction > cfg.max_clipped_fraction:
        return (f"clipped highlights: {stats.clipped_fraction:.0%} of the trunk >= {cfg.clip_level} "
                f"(max {cfg.max_clipped_fraction:.0%})")
    if stats.mean_level < cfg.min_mean_level:
        return f"too dark: trunk mean level {stats.mean_level:.0f} < {cfg.min_mean_level:g}"
    if cfg.min_hole_cnr > 0 and 0 < stats.hole_cnr < cfg.min_hole_cnr:
        return (f"holes not resolvable against the noise: contrast-to-noise {stats.hole_cnr:.0f} < "
                f"{cfg.min_hole_cnr:g}")
    if cfg.min_sharpness > 0 and stats.sharpness < cfg.min_sharpness:
        return f"blurred (motion or focus): sharpness {stats.sharpness:.2f} < {cfg.min_sharpness:g}"
    return None
