"""Telemetry from the autopilot, kept with receive times, looked up nearest in time per frame.

DISTANCE_SENSOR (forward-facing only, cm -> m), LOCAL_POSITION_NED (position and velocity),
GLOBAL_POSITION_INT, ATTITUDE (angles and yaw rate) and MISSION_CURRENT are kept in short
time-ordered histories. ``at(t)`` gives the sample of each kind nearest to ``t`` (a frame's
capture time, ``time.monotonic()``) with its age; a sample older than the configured limit is
*stale*: reported as such and not used (None).

Every number from the autopilot is checked before it is kept: finite, and physically plausible
for a drone under the canopy (the limits below). A message that fails is dropped and counted per
kind (``rejected``) and raises ValueError, which the link counts as malformed and logs
rate-limited: one bad packet is never kept, and never reaches a message we send. The motion a
message carries besides (LOCAL_POSITION_NED's velocity, ATTITUDE's rates) is only what the smear
gate reads: when it is not finite or not plausible the position or angles are kept with the motion
unknown (None), counted in ``motion_withheld``; an autopilot without a velocity estimate still
gives poses.
"""

from __future__ import annotations

import bisect
import collections
import math
import threading
from dataclasses import dataclass
from typing import Any

from runtime.edges.link.connection import Handler, Link, MavMessage, finite, mavutil
from runtime.records import Pose

HISTORY = 256

# Plausibility limits. Wider than any flight of this drone, tight enough that every value kept
# fits the fields we send it on in (CAMERA_IMAGE_CAPTURED: int32 mm and 1e-7 degrees).
DISTANCE_MAX_CM = 10_000  # a forward LiDAR reading beyond 100 m is no trunk in front of the nozzle
LOCAL_HORIZONTAL_MAX_M = 100_000.0  # |north|, |east| from the EKF origin
LOCAL_VERTICAL_MAX_M = 10_000.0  # |down|
ALTITUDE_MM = (-1_000_000, 20_000_000)  # GLOBAL_POSITION_INT.alt (AMSL): -1 km .. 20 km
LATITUDE_MAX_DEGE7 = 900_000_000
LONGITUDE_MAX_DEGE7 = 1_800_000_000
SPEED_MAX_MPS = 60.0  # |vx|, |vy|, |vz| of LOCAL_POSITION_NED: beyond any multicopter under a canopy
RATE_MAX_RPS = 35.0  # |rollspeed|, |pitchspeed|, |yawspeed| of ATTITUDE: a 2000 deg/s gyro's full scale
ANGLE_MAX_RAD = math.tau + 1e-3  # yaw comes in [-pi, pi] or [0, 2 pi); the margin covers float32 rounding
MISSION_SEQ_MAX = 65_535
KINDS = ("distance", "local", "global", "attitude", "mission")


@dataclass(frozen=True)
class TelemetrySnapshot:
    """What a frame gets: the values nearest its capture time, or None where stale/missing."""

    distance_m: float | None
    distance_age_s: float | None  # age of the nearest distance sample (also when stale)
    distance_stale: bool
    pose: Pose | None
    pose_age_s: float | None
    pose_stale: bool
    mission_seq: int | None  # the mission item in effect at that time


class _History:
    """One kind of sample (a float, a coordinate tuple, a mission item) with its receive times."""

    def __init__(self) -> None:
        self.times: collections.deque[float] = collections.deque(maxlen=HISTORY)
        self.values: collections.deque[Any] = collections.deque(maxlen=HISTORY)

    def add(self, t: float, value: Any) -> None:
        if self.times and t < self.times[-1]:
            t = self.times[-1]
        self.times.append(t)
        self.values.append(value)

    def nearest(self, t: float) -> tuple[Any, float | None]:
        if not self.times:
            return None, None
        times = list(self.times)
        i = bisect.bisect_left(times, t)
        best = min((j for j in (i - 1, i) if 0 <= j < len(times)), key=lambda j: abs(times[j] - t))
        return self.values[best], abs(times[best] - t)

    def in_effect(self, t: float) -> Any:
        """The last value received at or before ``t`` (for states such as the mission item)."""
        if not self.times:
            return None
        i = bisect.bisect_right(list(self.times), t)
        return self.values[i - 1] if i > 0 else None

    def latest(self) -> tuple[Any, float | None]:
        return (self.values[-1], self.times[-1]) if self.times else (None, None)


class Telemetry:
    """Thread-safe: the link thread adds, the processing thread looks up."""

    def __init__(self, distance_max_age_s: float = 0.5, pose_max_age_s: float = 1.0) -> None:
        self.distance_max_age_s = distance_max_age_s
        self.pose_max_age_s = pose_max_age_s
        self._lock = threading.Lock()
        self._h = {k: _History() for k in KINDS}
        self.malformed = 0
        self.rejected = dict.fromkeys(KINDS, 0)  # messages dropped as implausible, per kind
        self.motion_withheld = 0  # messages kept without their implausible velocity / rates
        self._forward = mavutil().mavlink.MAV_SENSOR_ROTATION_NONE  # the orientation of the forward LiDAR

    def attach(self, link: Link) -> None:
        def only_autopilot(fn: Handler) -> Handler:
            return lambda msg, t: fn(msg, t) if link.from_autopilot(msg) else None

        link.on("DISTANCE_SENSOR", only_autopilot(self.on_distance))
        link.on("LOCAL_POSITION_NED", only_autopilot(self.on_local))
        link.on("GLOBAL_POSITION_INT", only_autopilot(self.on_global))
        link.on("ATTITUDE", only_autopilot(self.on_attitude))
        link.on("MISSION_CURRENT", only_autopilot(self.on_mission))

    def _add(self, kind: str, t: float, value: Any) -> None:
        with self._lock:
            self._h[kind].add(t, value)

    def _bad(self, kind: str, what: str) -> None:
        self.malformed += 1
        self.rejected[kind] += 1
        raise ValueError(what)

    def on_distance(self, msg: MavMessage, t: float) -> None:
        if msg.orientation != self._forward:
            return  # not the forward LiDAR
        lo, hi, cm = msg.min_distance, msg.max_distance, msg.current_distance
        if not (_integers(lo, hi, cm) and 0 <= lo <= cm <= hi and 0 < hi and cm <= DISTANCE_MAX_CM):
            self._bad("distance", f"distance {cm} cm outside the sensor range [{lo}, {hi}] "
                      f"or beyond {DISTANCE_MAX_CM} cm")
        self._add("distance", t, cm / 100.0)

    def on_local(self, msg: MavMessage, t: float) -> None:
        x, y, z = msg.x, msg.y, msg.z
        if not (finite(x, y, z) and abs(x) <= LOCAL_HORIZONTAL_MAX_M and abs(y) <= LOCAL_HORIZONTAL_MAX_M
                and abs(z) <= LOCAL_VERTICAL_MAX_M):
            self._bad("local", f"LOCAL_POSITION_NED x, y, z = {x}, {y}, {z} m: not finite or implausible")
        v = (msg.vx, msg.vy, msg.vz)
        velocity = tuple(float(c) for c in v) if finite(*v) and all(abs(c) <= SPEED_MAX_MPS for c in v) else None
        if velocity is None:
            self.motion_withheld += 1
        self._add("local", t, (float(x), float(y), float(z), velocity))

    def on_global(self, msg: MavMessage, t: float) -> None:
        lat, lon, alt = msg.lat, msg.lon, msg.alt
        if not (_integers(lat, lon, alt) and abs(lat) <= LATITUDE_MAX_DEGE7 and abs(lon) <= LONGITUDE_MAX_DEGE7
                and ALTITUDE_MM[0] <= alt <= ALTITUDE_MM[1]):
            self._bad("global", f"GLOBAL_POSITION_INT lat, lon, alt = {lat}, {lon} degE7, {alt} mm out of range")
        self._add("global", t, (lat / 1e7, lon / 1e7, alt / 1000.0))

    def on_attitude(self, msg: MavMessage, t: float) -> None:
        angles = (msg.roll, msg.pitch, msg.yaw)
        if not (finite(*angles) and all(abs(a) <= ANGLE_MAX_RAD for a in angles)):
            self._bad("attitude", f"ATTITUDE roll, pitch, yaw = {angles} rad: not finite or beyond 2 pi")
        rates = (msg.rollspeed, msg.pitchspeed, msg.yawspeed)
        plausible = finite(*rates) and all(abs(r) <= RATE_MAX_RPS for r in rates)
        if not plausible:
            self.motion_withheld += 1
        self._add("attitude", t, tuple(float(a) for a in angles) + (float(msg.yawspeed) if plausible else None,))

    def on_mission(self, msg: MavMessage, t: float) -> None:
        if not (_integers(msg.seq) and 0 <= msg.seq <= MISSION_SEQ_MAX):
            self._bad("mission", f"MISSION_CURRENT seq {msg.seq} out of range")
        self._add("mission", t, int(msg.seq))

    def at(self, t: float) -> TelemetrySnapshot:
        with self._lock:
            dist, dist_age = self._h["distance"].nearest(t)
            local, local_age = self._h["local"].nearest(t)
            att, att_age = self._h["attitude"].nearest(t)
            glob, glob_age = self._h["global"].nearest(t)
            mission = self._h["mission"].in_effect(t)
        d_stale = dist is None or dist_age is None or dist_age > self.distance_max_age_s
        pose_age = None if local_age is None or att_age is None else max(local_age, att_age)
        p_stale = local is None or att is None or pose_age is None or pose_age > self.pose_max_age_s
        pose = None
        if not p_stale:
            g_ok = glob is not None and glob_age is not None and glob_age <= self.pose_max_age_s
            pose = Pose(north_m=local[0], east_m=local[1], down_m=local[2],
                        roll_rad=att[0], pitch_rad=att[1], yaw_rad=att[2],
                        lat_deg=glob[0] if g_ok else None, lon_deg=glob[1] if g_ok else None,
                        alt_m=glob[2] if g_ok else None, velocity_ned_mps=local[3], yaw_rate_rps=att[3])
        return TelemetrySnapshot(
            distance_m=None if d_stale else dist,
            distance_age_s=dist_age,
            distance_stale=d_stale,
            pose=pose,
            pose_age_s=pose_age,
            pose_stale=p_stale,
            mission_seq=mission,
        )

    def latest_distance(self, now: float) -> float | None:
        return self.at(now).distance_m

    def mission_seq(self) -> int | None:
        with self._lock:
            return self._h["mission"].latest()[0]


def _integers(*values: object) -> bool:
    """True when every value is an int (what pymavlink decodes integer fields to; not a bool)."""
    return all(isinstance(v, int) and not isinstance(v, bool) for v in values)
