"""One packet from outside never ends the service: valid MAVLink packets with extreme values in
every field (NaN, infinities, the ends of each wire type) go from a pymavlink autopilot on
127.0.0.1 into a real Link + Telemetry + CameraComponent, and after each batch the service's own
senders run on what was kept (runtime/edges/link/). Seeded, so a failure repeats."""

from __future__ import annotations

import math
import random
import threading
import time

import pytest

from devtools.rig import free_udp_port
from runtime.edges.link import CameraComponent, Link, LinkConfig, Reporter, Telemetry, mavutil
from runtime.edges.link import telemetry as tl
from runtime.records import Pose
from tests.support.records import diag

mu = mavutil()
m = mu.mavlink
NAN, INF = float("nan"), float("inf")
FLOAT32_MAX = 3.4028234663852886e38
EXTREMES: dict[str, list[float]] = {
    "float": [NAN, INF, -INF, FLOAT32_MAX, -FLOAT32_MAX, 1e-45, -0.0, 3e6, -3e6, 1e9],
    "int8_t": [-128, 127, -1], "uint8_t": [0, 255], "int16_t": [-32768, 32767, -1], "uint16_t": [0, 65535],
    "int32_t": [-2**31, 2**31 - 1, -1], "uint32_t": [0, 2**32 - 1],
}
ORDINARY: dict[str, list[float]] = {
    "float": [0.0, 1.5, -1.5, 0.3], "int8_t": [0, 3], "uint8_t": [0, 1, 25], "int16_t": [0, 12],
    "uint16_t": [10, 153, 4000],
    "int32_t": [500_000_000, 145_000_000, 400_000], "uint32_t": [0, 1000],
}
MESSAGES = ("distance_sensor", "local_position_ned", "global_position_int", "attitude", "mission_current",
            "command_long")
PER_KIND = 100
BATCH = 12


def _fuzzed(name: str, rng: random.Random):
    """A MAVLink_<name>_message with each field drawn from the extremes of its wire type (or, one
    time in two, an ordinary value, so that messages mix good and bad fields)."""
    cls = getattr(m, f"MAVLink_{name}_message")
    lengths = dict(zip(cls.ordered_fieldnames, cls.array_lengths))
    args = []
    for field, wire in zip(cls.fieldnames, cls.fieldtypes):
        def draw(wire: str = wire) -> float:
            return rng.choice(EXTREMES[wire] if rng.random() < 0.5 else ORDINARY[wire])

        args.append([draw() for _ in range(lengths[field])] if lengths[field] else draw())
    msg = cls(*args)
    if name == "distance_sensor" and rng.random() < 0.7:
        msg.orientation = m.MAV_SENSOR_ROTATION_NONE  # mostly the forward LiDAR, which telemetry reads
    if name == "command_long":
        msg.target_system = rng.choice([0, 1, msg.target_system])
        msg.target_component = rng.choice([0, 100, msg.target_component])
        msg.command = rng.choice([m.MAV_CMD_IMAGE_START_CAPTURE, m.MAV_CMD_IMAGE_STOP_CAPTURE,
                                  m.MAV_CMD_REQUEST_MESSAGE, msg.command])
    return msg


def _extreme_pose(rng: random.Random) -> Pose:
    """A pose as no plausible telemetry gives it: the camera component must still send its image
    message (without the position that does not fit)."""
    def f() -> float:
        return rng.choice([NAN, INF, -INF, 1e300, -3e6, 0.0, 12.0])

    return Pose(north_m=f(), east_m=f(), down_m=f(), roll_rad=f(), pitch_rad=f(), yaw_rad=f(),
                lat_deg=rng.choice([None, f()]), lon_deg=rng.choice([None, f()]), alt_m=rng.choice([None, f()]))


@pytest.fixture
def autopilot_and_link():
    port = free_udp_port()
    peer = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1, dialect="common")
    stop = threading.Event()
    link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0), stop)
    tel = Telemetry()
    tel.attach(link)
    cam, rep = CameraComponent(link, tel.mission_seq), Reporter(link)
    link.start()
    end = time.monotonic() + 3
    while peer.recv_match(type="HEARTBEAT", blocking=True, timeout=0.1) is None and time.monotonic() < end:
        pass  # the autopilot learns the link's address from its first heartbeat
    yield peer, link, tel, cam, rep
    stop.set()
    link.join(3)
    peer.close()


def _wait_handled(link: Link, n: int, peer) -> None:
    """Until the link has taken ``n`` messages from the autopilot (draining what it sent back)."""
    end = time.monotonic() + 2.0
    while link.counters.received + link.counters.bad_data < n and time.monotonic() < end:
        peer.recv_match(blocking=True, timeout=0.005)


def test_extreme_values_in_every_field_never_end_the_link_or_its_senders(autopilot_and_link):
    peer, link, tel, cam, rep = autopilot_and_link
    rng = random.Random(14)
    queue = [name for name in MESSAGES for _ in range(PER_KIND)]
    rng.shuffle(queue)
    sent = link.counters.received
    for start in range(0, len(queue), BATCH):
        for name in queue[start:start + BATCH]:
            peer.mav.send(_fuzzed(name, rng))
            sent += 1
        _wait_handled(link, sent, peer)
        snap = tel.at(time.monotonic())
        cam.image_captured(snap.pose, url="barkscan://fuzz")  # as the service loop does, per frame
        cam.image_captured(_extreme_pose(rng))
        rep.frame(rng.choice([0, 2**31, 2**40]), rng.choice([None, 0.0, NAN, INF, 1e300]))
        rep.value("CM", rng.choice([NAN, INF, 1e300, -1e39, 0.5]))
        rep.diagnosis(str(snap.mission_seq), snap.mission_seq or 0,
                      diag(rng.choice([NAN, 1.0, INF]), rng.choice([None, NAN, 1e300]), rng.choice([0, 2**40])))
        cam.send_capture_status()
    assert link._thread is not None and link._thread.is_alive()
    assert link.counters.handler_failed == 0  # every bad packet was a counted rejection, none a crash
    for kind in ("distance", "local", "global", "attitude"):
        assert 0 < tel.rejected[kind] < PER_KIND, (kind, tel.rejected)
    assert link.counters.malformed >= sum(tel.rejected.values())
    assert cam.position_withheld > 0 and link.counters.unsendable > 0  # counted at the send edge, not raised
    _assert_kept_values_plausible(tel)
    # and the link still answers: the camera protocol works after the storm. The request is
    # repeated as a ground station repeats an unanswered COMMAND_LONG (UDP may drop one, and the
    # peer's socket still holds the storm's replies to read through)
    end = time.monotonic() + 10
    info, next_request = None, 0.0
    while info is None and time.monotonic() < end:
        if time.monotonic() >= next_request:
            peer.mav.command_long_send(1, 100, m.MAV_CMD_REQUEST_MESSAGE, 0, m.MAVLINK_MSG_ID_CAMERA_INFORMATION,
                                       0, 0, 0, 0, 0, 0)
            next_request = time.monotonic() + 1.0
        info = peer.recv_match(type="CAMERA_INFORMATION", blocking=True, timeout=0.1)
    assert info is not None


def _assert_kept_values_plausible(tel: Telemetry) -> None:
    h = tel._h
    assert all(0 <= d <= tl.DISTANCE_MAX_CM / 100 for d in h["distance"].values)
    for x, y, z, v in h["local"].values:
        assert max(abs(x), abs(y)) <= tl.LOCAL_HORIZONTAL_MAX_M and abs(z) <= tl.LOCAL_VERTICAL_MAX_M
        assert v is None or all(math.isfinite(c) and abs(c) <= tl.SPEED_MAX_MPS for c in v)
    for lat, lon, alt in h["global"].values:
        assert abs(lat) <= 90 and abs(lon) <= 180 and -1000 <= alt <= 20000
    assert all(math.isfinite(a) and abs(a) <= tl.ANGLE_MAX_RAD for att in h["attitude"].values for a in att[:3])
    assert all(att[3] is None or (math.isfinite(att[3]) and abs(att[3]) <= tl.RATE_MAX_RPS)
               for att in h["attitude"].values)


def test_a_position_that_does_not_fit_is_withheld_not_raised(autopilot_and_link):
    """What crashed the service once: z of 3000 km reached CAMERA_IMAGE_CAPTURED's int32 relative_alt."""
    peer, link, tel, cam, _ = autopilot_and_link
    pose = Pose(north_m=1.0, east_m=2.0, down_m=3e6, roll_rad=0.0, pitch_rad=0.0, yaw_rad=1.0,
                lat_deg=50.0, lon_deg=14.5, alt_m=400.0)
    cam.image_captured(pose)
    got = None
    end = time.monotonic() + 3
    while got is None and time.monotonic() < end:
        got = peer.recv_match(type="CAMERA_IMAGE_CAPTURED", blocking=True, timeout=0.1)
    assert got is not None and (got.lat, got.lon, got.alt, got.relative_alt) == (0, 0, 0, 0)
    assert cam.position_withheld == 1 and got.image_index == 0
    peer.mav.local_position_ned_send(0, 1.0, 2.0, 3e6, 0, 0, 0)  # and telemetry does not keep such a z
    end = time.monotonic() + 2
    while tel.rejected["local"] == 0 and time.monotonic() < end:
        time.sleep(0.01)
    assert tel.rejected["local"] == 1 and tel.at(time.monotonic()).pose is None


def test_a_message_whose_field_does_not_fit_is_counted_not_sent_nor_raised():
    link = Link(LinkConfig(url=f"udpout:127.0.0.1:{free_udp_port()}"))
    link.open()  # no I/O thread: nothing else is sent
    try:
        assert link.send(m.MAVLink_named_value_float_message(0, b"X", 1e300)) is False  # beyond float32
        assert link.send(m.MAVLink_mission_current_message(70_000, 1, 0, 0)) is False  # beyond uint16
        assert link.send(m.MAVLink_named_value_float_message(0, b"X", 1.0)) is True
        assert (link.counters.unsendable, link.counters.sent) == (2, 1)
        assert link.conn.mav.seq == 1  # the sequence counts packets sent, not the ones refused
    finally:
        link.join()


def test_a_handler_that_fails_does_not_end_the_link_thread(autopilot_and_link):
    peer, link, tel, _, _ = autopilot_and_link

    def broken(msg, t):
        raise KeyError("a bug")

    link.on("SYSTEM_TIME", broken)
    peer.mav.system_time_send(0, 0)
    peer.mav.local_position_ned_send(0, 1.0, 2.0, -1.0, 0, 0, 0)
    end = time.monotonic() + 2
    while len(tel._h["local"].times) == 0 and time.monotonic() < end:
        time.sleep(0.01)
    assert link.counters.handler_failed == 1 and len(tel._h["local"].times) == 1
    assert link._thread is not None and link._thread.is_alive()
