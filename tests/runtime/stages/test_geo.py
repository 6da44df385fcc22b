"""Tree positions (runtime/stages/geo.py, pooled in runtime/stages/tree.py) against hand-checked
geodesy, and round trips."""

from __future__ import annotations

import math

import pymap3d
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.records import FrameResult, Holes, Pose
from runtime.stages.geo import line_of_sight_ned, mean_pose, target_pose
from runtime.stages.tree import pool, tree_position

# WGS84 meridian arc: one degree of latitude is 110.574 km at the equator, 111.132 km at 45 deg,
# 111.694 km at the poles; one degree of longitude is 111.320 km x cos(lat) (x 1.0034 for the
# ellipsoid's flattening near the equator)


def test_ten_metres_north_at_the_equator():
    t = target_pose(Pose(lat_deg=0.0, lon_deg=10.0, alt_m=300.0), 10.0)
    assert t.lat_deg == pytest.approx(10.0 / 110_574.0, rel=1e-4)  # +9.04e-5 deg
    assert t.lon_deg == pytest.approx(10.0, abs=1e-12)
    assert (t.north_m, t.east_m, t.down_m) == pytest.approx((10.0, 0.0, 0.0), abs=1e-9)
    assert t.alt_m == pytest.approx(300.0, abs=1e-4)  # the earth drops 10^2 / 2R = 8 um below a level sight


def test_ten_metres_north_at_45_degrees_is_8_99e_5_degrees():
    t = target_pose(Pose(lat_deg=45.0, lon_deg=0.0, alt_m=0.0), 10.0)
    assert t.lat_deg - 45.0 == pytest.approx(8.998e-5, rel=1e-3)  # 10 m / 111.132 km


def test_east_at_60_degrees_is_twice_the_equator_longitude():
    """A degree of longitude at 60 deg is half the equator's (cos 60 = 1/2, 55.8 km on WGS84)."""
    t = target_pose(Pose(lat_deg=60.0, lon_deg=14.0, yaw_rad=math.pi / 2, alt_m=500.0), 10.0)
    assert t.lon_deg - 14.0 == pytest.approx(10.0 / 55_800.0, rel=2e-3)
    assert t.lat_deg == pytest.approx(60.0, abs=1e-8)
    assert t.yaw_rad == pytest.approx(math.pi / 2)


def test_one_degree_of_latitude_is_111_km():
    lat, lon, _ = pymap3d.aer2geodetic(0.0, 0.0, 111_132.0, 44.5, 0.0, 0.0)
    assert lat == pytest.approx(45.5, abs=2e-3)  # the sight line rises off the curved earth: 1 km up


def test_camera_mount_yaw_and_pitch():
    """The camera looking right of the nose (mount yaw +90 deg) from a vehicle heading north
    looks east; pitched up 30 deg, 4 m of range rise 2 m and reach 3.46 m across."""
    t = target_pose(Pose(north_m=5.0, east_m=1.0, down_m=-2.0, yaw_rad=0.0, lat_deg=50.0, lon_deg=14.4, alt_m=400.0),
                    4.0, mount_yaw_rad=math.pi / 2, mount_pitch_rad=math.radians(30.0))
    assert (t.north_m, t.east_m, t.down_m) == pytest.approx((5.0, 1.0 + 4.0 * math.cos(math.radians(30)), -4.0),
                                                            abs=1e-9)
    assert t.alt_m == pytest.approx(402.0, abs=1e-4)
    e, n, u = pymap3d.geodetic2enu(t.lat_deg, t.lon_deg, t.alt_m, 50.0, 14.4, 400.0)
    assert (e, n, u) == pytest.approx((4.0 * math.cos(math.radians(30)), 0.0, 2.0), abs=1e-6)


def test_without_global_position_only_local_and_altitude():
    t = target_pose(Pose(north_m=1.0, yaw_rad=math.pi), 2.0)
    assert (t.lat_deg, t.lon_deg, t.alt_m) == (None, None, None)
    assert t.north_m == pytest.approx(-1.0)


def test_longitude_wraps_at_the_antimeridian():
    t = target_pose(Pose(lat_deg=0.0, lon_deg=179.99999, yaw_rad=math.pi / 2, alt_m=0.0), 10.0)
    assert -180.0 <= t.lon_deg < -179.9999
    m = mean_pose([Pose(lat_deg=0.0, lon_deg=179.9999), Pose(lat_deg=0.0, lon_deg=-179.9999)])
    assert abs(abs(m.lon_deg) - 180.0) < 1e-6


def test_bad_input_is_an_error():
    with pytest.raises(ValueError, match="range_m"):
        target_pose(Pose(), -1.0)
    with pytest.raises(ValueError, match="latitude 91"):
        target_pose(Pose(lat_deg=91.0, lon_deg=0.0), 1.0)


def _frame(i: int, pose: Pose | None, distance: float | None, usable: bool = True) -> FrameResult:
    return FrameResult(f"f{i}", "t", float(i), usable, None if usable else "x", distance, 100.0, 100.0, 0.5, 0, 0.0,
                       Holes.empty(), "mser", pose=pose)


def test_tree_position_keeps_the_altitude_and_averages_the_frames():
    """Two frames from either side of a tree (the old flat-earth code dropped the altitude)."""
    a = Pose(north_m=0.0, lat_deg=49.0, lon_deg=16.0, alt_m=310.0, yaw_rad=0.0)
    b = Pose(north_m=4.0, lat_deg=49.0 + 4.0 / 111_180.0, lon_deg=16.0, alt_m=312.0, yaw_rad=math.pi)
    p = tree_position([_frame(0, a, 2.0), _frame(1, b, 2.0), _frame(2, Pose(north_m=99.0), 2.0, usable=False)])
    assert p is not None and p.north_m == pytest.approx(2.0)
    assert p.alt_m == pytest.approx(311.0, abs=1e-4)
    assert p.lat_deg == pytest.approx(49.0 + 2.0 / 111_180.0, rel=1e-9, abs=2e-7)
    assert pool("t", [_frame(0, a, 2.0)]).position == target_pose(a, 2.0)


lat = st.floats(-85.0, 85.0)
lon = st.floats(-180.0, 179.999)
alt = st.floats(-400.0, 5000.0)
angle = st.floats(-math.pi, math.pi)


@settings(max_examples=150, deadline=None)
@given(lat, lon, alt, angle, st.floats(0.0, 20.0), st.floats(-0.5, 0.5))
def test_round_trip_back_to_the_vehicle(lat0, lon0, alt0, yaw, rng, pitch):
    """The target, taken back into the vehicle's local frame (pymap3d.geodetic2enu; not
    geodetic2aer, which rounds offsets below 1 mm to 0), is the range along the sight line: the
    bearing, the elevation and the slant range, to a micrometre."""
    t = target_pose(Pose(lat_deg=lat0, lon_deg=lon0, alt_m=alt0, yaw_rad=yaw), rng, mount_pitch_rad=pitch)
    assert -90.0 <= t.lat_deg <= 90.0 and -180.0 <= t.lon_deg < 180.0
    e, n, u = pymap3d.geodetic2enu(t.lat_deg, t.lon_deg, t.alt_m, lat0, lon0, alt0)
    dn, de, dd = line_of_sight_ned(rng, yaw, pitch)
    assert (e, n, u) == pytest.approx((de, dn, -dd), abs=1e-6)
    assert math.hypot(math.hypot(dn, de), dd) == pytest.approx(rng)
    assert math.atan2(dn * math.sin(yaw) - de * math.cos(yaw), dn * math.cos(yaw) + de * math.sin(yaw)) == \
        pytest.approx(0.0, abs=1e-9)  # along the bearing
    assert t.alt_m - alt0 == pytest.approx(-dd, abs=1e-4)  # the earth's drop: (20 m)^2 / 2R = 31 um at most
    assert (t.north_m, t.east_m, t.down_m) == pytest.approx((dn, de, dd), abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(lat, lon, st.lists(st.tuples(st.floats(-20, 20), st.floats(-20, 20)), min_size=1, max_size=6))
def test_mean_of_nearby_points_is_inside_their_box(lat0, lon0, offsets):
    pts = [Pose(north_m=n, east_m=e, lat_deg=lat0 + n * 1e-5, lon_deg=lon0 + e * 1e-5, alt_m=100.0)
           for n, e in offsets]
    m = mean_pose(pts)
    assert min(p.north_m for p in pts) - 1e-9 <= m.north_m <= max(p.north_m for p in pts) + 1e-9
    assert min(p.lat_deg for p in pts) - 1e-9 <= m.lat_deg <= max(p.lat_deg for p in pts) + 1e-9
    assert m.alt_m == pytest.approx(100.0)
