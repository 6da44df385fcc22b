"""Per-tree aggregation: a tree's frame results pooled into the evidence its diagnosis uses.

The tree's holes per area is pooled, total holes over total usable bark area (thesis ch. 5 uses
the per-tree hpa); per-frame values are kept for the report. Holes count as evidence when the
detector scored them at least ``min_hole_score`` (an operating point fitted with the classifier:
a stricter cut drops the detector's false positives on sunlit bark faster than true holes). The
tree's position is the point the camera saw, the LiDAR range along the camera's line of sight
from the vehicle's pose (``runtime.stages.geo.target_pose``: geodetic with pymap3d, altitude
kept), averaged over the usable frames that carry a pose. Each usable frame's bark area and
shadow share (the quality stage's hard-light measure) are kept too: the classifier weighs the
detector's false holes by the hard light they were found in (``TreeEvidence.exposure_m2``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from runtime.records import FrameResult, Pose
from runtime.stages.geo import mean_pose, target_pose

SHADOW_CAP_PCT = 3.0  # hard-light measure clipped at 3 % shadow pixels (calibrations before sun_cap_pct)


@dataclass(frozen=True)
class TreeEvidence:
    tree_id: str
    images: int  # usable frames
    frames_total: int
    holes_total: int
    area_m2: float
    hpa_per_m2: float | None
    frame_hpa_per_m2: tuple[float, ...]  # usable frames, in order
    detector: str
    position: Pose | None
    frame_area_m2: tuple[float, ...] = ()  # usable frames, in order
    frame_shadow: tuple[float, ...] = ()  # their hard-light measure (ExposureStats.shadow_fraction)

    def exposure_m2(self, sun_gain: float, cap_pct: float = SHADOW_CAP_PCT) -> float:
        """Bark area weighted by how much hard light each frame had: ``area_m2`` plus the frames'
        hard-light excess (``sun_excess_m2``), so never below ``area_m2`` for a gain >= 0. The
        detector's false holes on any bark, healthy or infested, scale with it (direct sun: hard
        shadows); the true holes of an infested tree scale with the plain area."""
        if not self.frame_area_m2 or sun_gain == 0.0:
            return self.area_m2
        return self.area_m2 + sun_excess_m2(zip(self.frame_area_m2, self.frame_shadow), sun_gain, cap_pct)


def sun_excess_m2(area_shadow: Iterable[tuple[float, float]], sun_gain: float,
                  cap_pct: float = SHADOW_CAP_PCT) -> float:
    """sum A_f * (exp(gain * min(100 * shadow_f, cap_pct)) - 1) over a tree's frames, given as
    pairs (bark area in m2, shadow fraction): what hard light adds to the bark area as the
    detector's false holes see it. The one place the hard-light weight is defined."""
    return float(sum(a * math.expm1(sun_gain * min(100.0 * z, cap_pct)) for a, z in area_shadow))


def sun_exposure_m2(area_shadow: Iterable[tuple[float, float]], sun_gain: float,
                    cap_pct: float = SHADOW_CAP_PCT) -> float:
    """sum A_f * exp(gain * min(100 * shadow_f, cap_pct)): the frames' bark area plus its
    hard-light excess (``sun_excess_m2``)."""
    pairs = list(area_shadow)
    return float(sum(a for a, _ in pairs)) + sun_excess_m2(pairs, sun_gain, cap_pct)


def _target(r: FrameResult, mount_yaw_rad: float = 0.0, mount_pitch_rad: float = 0.0) -> Pose | None:
    p = r.pose
    if p is None:
        return None
    d = r.distance_m if r.distance_m is not None and math.isfinite(r.distance_m) and r.distance_m > 0 else 0.0
    try:
        return target_pose(p, d, mount_yaw_rad, mount_pitch_rad)
    except ValueError:  # a pose that makes no sense (latitude beyond the pole): no position from it
        return None


def tree_position(results: Sequence[FrameResult], mount_yaw_rad: float = 0.0,
                  mount_pitch_rad: float = 0.0) -> Pose | None:
    """The mean of the usable frames' targets (all frames' when no usable frame has a pose);
    None without any pose."""
    pts = [t for t in (_target(r, mount_yaw_rad, mount_pitch_rad) for r in results if r.usable) if t is not None]
    if not pts:
        pts = [t for t in (_target(r, mount_yaw_rad, mount_pitch_rad) for r in results) if t is not None]
    return mean_pose(pts) if pts else None


def _shadow_fraction(r: FrameResult) -> float:
    """The frame's hard-light measure; 0 when it carries no exposure measures (a result built
    without them, or read from a store written before they were kept)."""
    return r.exposure.shadow_fraction if r.exposure is not None else 0.0


def counted_holes(r: FrameResult, min_hole_score: float = 0.0) -> int:
    """Holes of a frame that count as evidence: detections scoring at least ``min_hole_score``."""
    if min_hole_score <= 0.0:
        return int(r.n_holes)
    return int((r.holes.score >= min_hole_score).sum())


def pool(tree_id: str, results: Sequence[FrameResult], min_hole_score: float = 0.0) -> TreeEvidence:
    """Pool the usable frames: counted holes (score >= ``min_hole_score``) over bark area."""
    usable = [r for r in results if r.usable and r.area_m2 > 0]
    counts = [counted_holes(r, min_hole_score) for r in usable]
    holes = sum(counts)
    area = sum(r.area_m2 for r in usable)
    detectors = sorted({r.detector for r in results if r.detector})
    return TreeEvidence(
        tree_id=tree_id,
        images=len(usable),
        frames_total=len(results),
        holes_total=holes,
        area_m2=area,
        hpa_per_m2=holes / area if area > 0 else None,
        frame_hpa_per_m2=tuple(n / r.area_m2 for n, r in zip(counts, usable)),
        detector="+".join(detectors),
        position=tree_position(results),
        frame_area_m2=tuple(r.area_m2 for r in usable),
        frame_shadow=tuple(_shadow_fraction(r) for r in usable),
    )
