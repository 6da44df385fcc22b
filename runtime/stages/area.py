"""Bark-area geometry (thesis eq. 5.1) and the expected size of a beetle hole in pixels.

The visible bark of a trunk seen from distance d is taken as half a cylinder: the trunk spans
w x h pixels, i.e. (d*w/fx) x (d*h/fy) metres in the image plane, and the half circumference is
pi/2 times the projected width, so

    a = 0.5 * pi * d**2 * w * h / (fx * fy)        [m^2]

with fx, fy the focal lengths in pixels of the image the trunk was measured in (intrinsics
scaled to the frame's size). Holes per area: hpa = holes / a.
"""

from __future__ import annotations

import math

from runtime.records import Intrinsics
from runtime.stages.holes import geometry
from runtime.stages.holes.geometry import IPS_HOLE_DIAMETER_M


def bark_area_m2(distance_m: float, width_px: float, height_px: float, intr: Intrinsics) -> float:
    """Visible bark area (half cylinder) of a trunk of ``width_px`` x ``height_px`` pixels at
    ``distance_m`` metres, thesis eq. 5.1. Zero for an empty trunk."""
    if distance_m <= 0 or not math.isfinite(distance_m):
        raise ValueError(f"distance must be a positive finite number of metres, got {distance_m}")
    if width_px <= 0 or height_px <= 0:
        return 0.0
    return 0.5 * math.pi * distance_m**2 * width_px * height_px / (intr.fx_px * intr.fy_px)


def holes_per_area(n_holes: int, area_m2: float) -> float | None:
    """hpa in holes per square metre; None when there is no area to divide by."""
    if area_m2 <= 0:
        return None
    return n_holes / area_m2


def expected_hole_radius_px(distance_m: float, intr: Intrinsics, diameter_m: float = IPS_HOLE_DIAMETER_M) -> float:
    """Radius in pixels of a hole ``diameter_m`` across, seen at ``distance_m`` (pinhole, fronto-
    parallel; the geometric mean of fx and fy for non-square pixels)."""
    if distance_m <= 0 or not math.isfinite(distance_m):
        raise ValueError(f"distance must be a positive finite number of metres, got {distance_m}")
    return geometry.expected_hole_radius_px(math.sqrt(intr.fx_px * intr.fy_px), distance_m, diameter_m)
