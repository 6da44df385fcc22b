"""Telemetry from the autopilot's messages: nearest in time, stale when old, malformed counted
(runtime/edges/link/telemetry.py)."""

from __future__ import annotations

import pytest

from runtime.edges.link.telemetry import Telemetry


class _Msg:
    def __init__(self, **kw):
        self.__dict__.update(kw)


def test_telemetry_nearest_in_time_and_stale():
    tel = Telemetry(distance_max_age_s=0.5, pose_max_age_s=1.0)
    for t, cm in ((10.0, 150), (10.2, 160), (10.4, 170)):
        tel.on_distance(_Msg(orientation=0, min_distance=10, max_distance=4000, current_distance=cm), t)
    tel.on_distance(_Msg(orientation=25, min_distance=10, max_distance=4000, current_distance=999), 10.3)  # down
    tel.on_local(_local(x=5.0, y=0.0, z=-1.5, vx=0.2), 10.0)
    tel.on_attitude(_attitude(roll=0.0, pitch=0.0, yaw=1.57, yawspeed=-0.1), 10.0)
    tel.on_mission(_Msg(seq=3), 10.0)
    tel.on_mission(_Msg(seq=4), 10.3)
    s = tel.at(10.25)
    assert s.mission_seq == 3 and tel.at(10.3).mission_seq == 4 and tel.at(9.0).mission_seq is None
    assert s.distance_m == pytest.approx(1.6) and s.distance_age_s == pytest.approx(0.05)
    assert s.pose is not None and s.pose.north_m == 5.0
    assert s.pose.velocity_ned_mps == (0.2, 0.0, 0.0) and s.pose.yaw_rate_rps == pytest.approx(-0.1)
    late = tel.at(11.5)
    assert late.distance_m is None and late.distance_stale and late.distance_age_s == pytest.approx(1.1)
    assert late.pose is None and late.pose_stale
    with pytest.raises(ValueError):
        tel.on_distance(_Msg(orientation=0, min_distance=10, max_distance=4000, current_distance=9000), 12.0)
    with pytest.raises(ValueError):
        tel.on_local(_local(x=float("nan"), y=0.0, z=0.0), 12.0)
    assert tel.malformed == 2 and tel.at(12.0).distance_m is None


def _distance(cm: int, lo: int = 10, hi: int = 4000) -> _Msg:
    return _Msg(orientation=0, min_distance=lo, max_distance=hi, current_distance=cm)


def _local(x: float = 5.0, y: float = 0.0, z: float = -1.5, vx: float = 0.0, vy: float = 0.0,
           vz: float = 0.0) -> _Msg:
    return _Msg(x=x, y=y, z=z, vx=vx, vy=vy, vz=vz)


def _global(lat: int = 500_000_000, lon: int = 145_000_000, alt: int = 400_000) -> _Msg:
    return _Msg(lat=lat, lon=lon, alt=alt)


def _attitude(roll: float = 0.0, pitch: float = 0.0, yaw: float = 1.57, rollspeed: float = 0.0,
              pitchspeed: float = 0.0, yawspeed: float = 0.0) -> _Msg:
    return _Msg(roll=roll, pitch=pitch, yaw=yaw, rollspeed=rollspeed, pitchspeed=pitchspeed, yawspeed=yawspeed)


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("handler,msg,kind", [
    ("on_distance", _distance(4001), "distance"),  # beyond the sensor's own maximum
    ("on_distance", _distance(5, lo=10), "distance"),  # below its minimum
    ("on_distance", _distance(0, lo=0, hi=0), "distance"),  # a sensor without a range
    ("on_distance", _distance(20_000, hi=65_535), "distance"),  # within the sensor's claim, beyond 100 m
    ("on_local", _local(x=NAN), "local"),
    ("on_local", _local(y=-INF), "local"),
    ("on_local", _local(z=3e6), "local"),  # finite, 3000 km down: crashed CAMERA_IMAGE_CAPTURED once
    ("on_local", _local(x=1.5e5), "local"),
    ("on_global", _global(lat=900_000_001), "global"),
    ("on_global", _global(lon=-1_800_000_001), "global"),
    ("on_global", _global(alt=-2_000_000), "global"),  # 2 km below sea level
    ("on_global", _global(alt=2**31 - 1), "global"),
    ("on_attitude", _attitude(roll=NAN), "attitude"),
    ("on_attitude", _attitude(yaw=INF), "attitude"),
    ("on_attitude", _attitude(pitch=7.0), "attitude"),
    ("on_mission", _Msg(seq=-1), "mission"),
    ("on_mission", _Msg(seq=70_000), "mission"),
    ("on_mission", _Msg(seq=2.5), "mission"),
])
def test_implausible_values_are_dropped_and_counted_per_kind(handler, msg, kind):
    tel = Telemetry()
    with pytest.raises(ValueError):
        getattr(tel, handler)(msg, 1.0)
    assert tel.rejected[kind] == 1 and sum(tel.rejected.values()) == 1 == tel.malformed
    assert all(len(h.times) == 0 for h in tel._h.values())  # nothing of it was kept


@pytest.mark.parametrize("handler,msg", [
    ("on_distance", _distance(10)),
    ("on_distance", _distance(4000)),
    ("on_distance", _distance(0, lo=0, hi=10_000)),
    ("on_local", _local(x=-99_999.0, y=99_999.0, z=-9_999.0)),
    ("on_local", _local(vx=-60.0, vy=60.0, vz=59.9)),
    ("on_global", _global(lat=-900_000_000, lon=1_800_000_000, alt=-999_999)),
    ("on_global", _global(alt=19_999_999)),
    ("on_attitude", _attitude(roll=-3.1415927, pitch=1.5707964, yaw=6.2831855)),  # float32 pi, pi/2, 2 pi
    ("on_attitude", _attitude(rollspeed=-35.0, pitchspeed=35.0, yawspeed=34.9)),
    ("on_mission", _Msg(seq=0)),
    ("on_mission", _Msg(seq=65_535)),
])
def test_extreme_but_plausible_values_are_kept(handler, msg):
    tel = Telemetry()
    getattr(tel, handler)(msg, 1.0)
    assert sum(tel.rejected.values()) == 0 and sum(len(h.times) for h in tel._h.values()) == 1


@pytest.mark.parametrize("local, attitude, velocity_known, rate_known", [
    (_local(vx=NAN), _attitude(), False, True),
    (_local(vz=-61.0), _attitude(), False, True),  # a velocity no drone under a canopy flies
    (_local(), _attitude(yawspeed=INF), True, False),
    (_local(), _attitude(rollspeed=40.0), True, False),  # beyond a 2000 deg/s gyro
])
def test_implausible_motion_keeps_the_pose_with_its_motion_unknown(local, attitude, velocity_known, rate_known):
    """An autopilot without a velocity estimate (NaN) still gives poses; only the smear gate loses its input."""
    tel = Telemetry()
    tel.on_local(local, 1.0)
    tel.on_attitude(attitude, 1.0)
    pose = tel.at(1.0).pose
    assert pose is not None and pose.north_m == 5.0 and pose.yaw_rad == pytest.approx(1.57)
    assert (pose.velocity_ned_mps is not None, pose.yaw_rate_rps is not None) == (velocity_known, rate_known)
    assert tel.motion_withheld == 1 and tel.malformed == 0 and sum(tel.rejected.values()) == 0
