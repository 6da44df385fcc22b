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
    tel.on_local(_Msg(x=5.0, y=0.0, z=-1.5), 10.0)
    tel.on_attitude(_Msg(roll=0.0, pitch=0.0, yaw=1.57), 10.0)
    tel.on_mission(_Msg(seq=3), 10.0)
    tel.on_mission(_Msg(seq=4), 10.3)
    s = tel.at(10.25)
    assert s.mission_seq == 3 and tel.at(10.3).mission_seq == 4 and tel.at(9.0).mission_seq is None
    assert s.distance_m == pytest.approx(1.6) and s.distance_age_s == pytest.approx(0.05)
    assert s.pose is not None and s.pose.north_m == 5.0
    late = tel.at(11.5)
    assert late.distance_m is None and late.distance_stale and late.distance_age_s == pytest.approx(1.1)
    assert late.pose is None and late.pose_stale
    with pytest.raises(ValueError):
        tel.on_distance(_Msg(orientation=0, min_distance=10, max_distance=4000, current_distance=9000), 12.0)
    with pytest.raises(ValueError):
        tel.on_local(_Msg(x=float("nan"), y=0.0, z=0.0), 12.0)
    assert tel.malformed == 2 and tel.at(12.0).distance_m is None
