"""The motion-smear gate: the drone's motion during the exposure, from what the drone knows
(runtime/stages/quality.py: motion_smear_px, check_motion)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from runtime.records import Frame, Intrinsics, Pose
from runtime.stages.quality import QualityConfig, check_motion, motion_smear_px

INTR = Intrinsics(fx_px=7246.4, fy_px=7246.4, cx_px=1224.0, cy_px=1024.0, width_px=2448, height_px=2048)


def frame(exposure_s=0.002, v=(0.0, 0.0, 0.0), yaw=0.0, yaw_rate=0.0, pose=True) -> Frame:
    p = Pose(yaw_rad=yaw, velocity_ned_mps=v, yaw_rate_rps=yaw_rate) if pose else None
    return Frame("f", "t", np.zeros((4, 4), np.uint8), "Mono8", 0.0, distance_m=2.0, pose=p, exposure_s=exposure_s)


speeds = st.floats(-5.0, 5.0, allow_nan=False)
yaws = st.floats(-math.pi, math.pi, allow_nan=False)


@given(speeds, yaws, st.floats(0.5, 8.0))
def test_motion_along_the_line_of_sight_smears_nothing(speed, yaw, d):
    # the camera looks along the bearing yaw, level: flying straight at the trunk moves no bark sideways
    f = frame(v=(speed * math.cos(yaw), speed * math.sin(yaw), 0.0), yaw=yaw)
    assert motion_smear_px(f, d, INTR) == pytest.approx(0.0, abs=1e-6)


@given(speeds, speeds, yaws, st.floats(0.5, 8.0), st.floats(1e-5, 0.05))
def test_sideways_and_vertical_motion_smear_by_speed_times_exposure_over_distance(side, up, yaw, d, exposure):
    right = (-math.sin(yaw), math.cos(yaw), 0.0)
    v = (side * right[0], side * right[1], up)
    got = motion_smear_px(frame(exposure_s=exposure, v=v, yaw=yaw), d, INTR)
    assert got == pytest.approx(exposure * math.hypot(side, up) * INTR.fx_px / d, rel=1e-6, abs=1e-9)
    # twice the exposure, twice the smear; twice as far, half of it
    assert motion_smear_px(frame(exposure_s=2 * exposure, v=v, yaw=yaw), d, INTR) == pytest.approx(2 * got, abs=1e-9)
    assert motion_smear_px(frame(exposure_s=exposure, v=v, yaw=yaw), 2 * d, INTR) == pytest.approx(got / 2, abs=1e-9)


@given(st.floats(-2.0, 2.0), st.floats(0.5, 8.0))
def test_turning_smears_by_yaw_rate_times_exposure_whatever_the_distance(rate, d):
    assert motion_smear_px(frame(yaw_rate=rate), d, INTR) == pytest.approx(0.002 * abs(rate) * INTR.fx_px, abs=1e-9)


def test_sliding_right_while_turning_left_keeps_the_trunk_still():
    # moving right at v while yawing left at v / d keeps the trunk at distance d in the same image place
    assert motion_smear_px(frame(v=(0.0, 0.5, 0.0), yaw_rate=-0.25), 2.0, INTR) == pytest.approx(0.0, abs=1e-9)


def gate(f: Frame, cfg: QualityConfig, hole_radius_px: float, d: float = 2.0) -> str | None:
    return check_motion(motion_smear_px(f, d, INTR), f.exposure_s, cfg, hole_radius_px)


def test_unknown_exposure_velocity_or_pose_is_unknown_smear_and_passes():
    cfg = QualityConfig()
    for f in (frame(exposure_s=None, v=(0.0, 3.0, 0.0)), frame(v=None), frame(pose=False)):
        assert motion_smear_px(f, 2.0, INTR) is None
        assert gate(f, cfg, 4.5) is None
    with pytest.raises(ValueError, match="distance_m"):
        motion_smear_px(frame(), 0.0, INTR)


def test_the_gate_refuses_a_smear_beyond_half_a_hole_and_says_by_how_much():
    cfg = QualityConfig()
    r = 2.5e-3 / 2 * INTR.fx_px / 2.0  # a 2.5 mm hole at 2 m: radius 4.5 px
    hover = frame(v=(0.0, 0.2, 0.0))  # 0.2 m/s drift, 2 ms: 1.4 px = 0.16 hole diameters
    assert gate(hover, cfg, r) is None
    passing = frame(v=(0.0, 0.6, 0.0))  # 0.6 m/s sideways: 4.3 px, 0.48 diameters
    assert gate(passing, cfg, r) is None
    fast = frame(v=(0.0, 1.5, 0.0))  # 10.9 px = 1.20 diameters
    reason = gate(fast, cfg, r)
    assert reason == "motion smear: 10.9 px in the 2.00 ms exposure = 1.20 hole diameters (max 0.5)"
    assert gate(fast, QualityConfig(max_smear_hole_diameters=0.0), r) is None  # off
    # a smear known without its exposure time (a caller's own estimate) still says how large it is
    assert check_motion(10.9, None, cfg, r) == "motion smear: 10.9 px = 1.20 hole diameters (max 0.5)"


def test_a_bad_exposure_time_is_refused_where_the_frame_is_made():
    for bad in (0.0, -0.001, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="exposure_s"):
            frame(exposure_s=bad)
