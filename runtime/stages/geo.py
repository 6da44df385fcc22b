"""Where the camera looked: the point on the trunk, from the vehicle's pose and the LiDAR range.

The camera's line of sight leaves the vehicle at the bearing ``yaw + mount_yaw`` (clockwise from
north) and the elevation ``mount_pitch`` above the horizon (the gimbal keeps the camera level, so
the vehicle's own roll and pitch do not tilt it; both mount angles are 0 for the forward-looking
camera of the shipped rig). The LiDAR, boresighted with the camera, gives the slant range. The
target is that range along the line of sight:

* local NED: the vehicle's north/east/down plus the line of sight's components;
* global: ``pymap3d.aer2geodetic`` (azimuth, elevation, slant range from the vehicle's latitude,
  longitude, altitude on the WGS84 ellipsoid). The vehicle's altitude is MAVLink's
  GLOBAL_POSITION_INT altitude (above mean sea level); it is passed as the ellipsoidal height,
  which only shifts the local scale by (geoid height / earth radius), ~1e-5 of a 10 m offset,
  and the target's altitude is the vehicle's plus the line of sight's rise, in the same datum.
"""

from __future__ import annotations

import math

from runtime.records import Pose


def line_of_sight_ned(range_m: float, azimuth_rad: float, elevation_rad: float = 0.0) -> tuple[float, float, float]:
    """(north, east, down) in metres of a point ``range_m`` away at the given azimuth (from north,
    clockwise) and elevation (above the horizon)."""
    h = range_m * math.cos(elevation_rad)
    return h * math.cos(azimuth_rad), h * math.sin(azimuth_rad), -range_m * math.sin(elevation_rad)


def target_pose(pose: Pose, range_m: float, mount_yaw_rad: float = 0.0, mount_pitch_rad: float = 0.0) -> Pose:
    """The point ``range_m`` along the camera's line of sight from ``pose`` (module doc), as a Pose
    with the camera's bearing as its yaw (roll and pitch 0); global coordinates when the pose has
    latitude and longitude, the altitude when it has one. ValueError for a negative or non-finite
    range, or a latitude outside [-90, 90]."""
    if not (math.isfinite(range_m) and range_m >= 0.0):
        raise ValueError(f"range_m must be a finite number >= 0, got {range_m!r}")
    az = pose.yaw_rad + mount_yaw_rad
    dn, de, dd = line_of_sight_ned(range_m, az, mount_pitch_rad)
    lat = lon = None
    alt = None if pose.alt_m is None else pose.alt_m - dd
    if pose.lat_deg is not None and pose.lon_deg is not None:
        if not -90.0 <= pose.lat_deg <= 90.0:
            raise ValueError(f"latitude {pose.lat_deg!r} is outside [-90, 90] degrees")
        import pymap3d  # ~50 ms to import: only once a pose has a global position

        h0 = pose.alt_m if pose.alt_m is not None else 0.0
        lat_t, lon_t, h_t = pymap3d.aer2geodetic(math.degrees(az) % 360.0, math.degrees(mount_pitch_rad), range_m,
                                                 pose.lat_deg, pose.lon_deg, h0)
        lat, lon = float(lat_t), (float(lon_t) + 180.0) % 360.0 - 180.0
        if pose.alt_m is not None:
            alt = float(h_t)
    yaw = math.atan2(math.sin(az), math.cos(az))
    return Pose(pose.north_m + dn, pose.east_m + de, pose.down_m + dd, 0.0, 0.0, yaw, lat, lon, alt)


def mean_pose(points: list[Pose]) -> Pose:
    """The centroid of nearby points (one tree's targets, metres apart): arithmetic means of the
    coordinates (longitude unwrapped around the first point's), the circular mean of the yaw;
    lat/lon/alt over the points that have them."""
    if not points:
        raise ValueError("no points to average")
    n = len(points)

    def mean(xs: list[float]) -> float:
        return sum(xs) / len(xs)

    geo = [p for p in points if p.lat_deg is not None and p.lon_deg is not None]
    alts = [p.alt_m for p in points if p.alt_m is not None]
    lon = None
    if geo:
        ref = geo[0].lon_deg or 0.0
        lon = ref + mean([((p.lon_deg or 0.0) - ref + 180.0) % 360.0 - 180.0 for p in geo])
        lon = (lon + 180.0) % 360.0 - 180.0
    return Pose(
        north_m=mean([p.north_m for p in points]),
        east_m=mean([p.east_m for p in points]),
        down_m=mean([p.down_m for p in points]),
        yaw_rad=math.atan2(sum(math.sin(p.yaw_rad) for p in points) / n, sum(math.cos(p.yaw_rad) for p in points) / n),
        lat_deg=mean([p.lat_deg or 0.0 for p in geo]) if geo else None,
        lon_deg=lon,
        alt_m=mean(alts) if alts else None,
    )
