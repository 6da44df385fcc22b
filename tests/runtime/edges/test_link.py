"""The MAVLink layer against a real pymavlink endpoint on 127.0.0.1 (free UDP ports, no mocks)."""

from __future__ import annotations

import importlib.util
import os
import threading
import time

import pytest

from devtools.rig import free_udp_port
from runtime.edges.link import CameraComponent, Link, LinkConfig, Telemetry, mavutil
from runtime.edges.link.connection import check_url
from runtime.edges.spray import CommandSender
from runtime.errors import LinkError
from tests.support.mavlink_peer import expect

mu = mavutil()
m = mu.mavlink


@pytest.fixture
def pair(tmp_path):
    """(make_link, peer): the peer plays the autopilot (system 1, component 1) on udpin."""
    made = []

    def make(**cfg):
        port = free_udp_port()
        peer = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1,
                                     dialect="common")
        stop = threading.Event()
        link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0, **cfg), stop)
        tel = Telemetry()
        tel.attach(link)
        cam = CameraComponent(link, tel.mission_seq)
        link.start()
        made.append((stop, link, peer))
        expect(peer, lambda g: g.get_type() == "HEARTBEAT")  # peer learns the link's address
        return link, peer, cam, tel

    yield make
    for stop, link, peer in made:
        stop.set()
        link.join(3)
        peer.close()



def command(peer, cmd, *params, target_component=100, confirmation=0):
    p = list(params) + [0.0] * (7 - len(params))
    peer.mav.command_long_send(1, target_component, cmd, confirmation, *p)


def test_heartbeats_as_onboard_computer_and_camera(pair):
    link, peer, _, _ = pair()
    seen = {}
    end = time.monotonic() + 3
    while len(seen) < 2 and time.monotonic() < end:
        hb = expect(peer, lambda g: g.get_type() == "HEARTBEAT", 1)
        if hb is not None:
            seen[hb.get_srcComponent()] = (hb.type, hb.autopilot, hb.get_srcSystem())
    assert seen == {191: (m.MAV_TYPE_ONBOARD_CONTROLLER, m.MAV_AUTOPILOT_INVALID, 1),
                    100: (m.MAV_TYPE_CAMERA, m.MAV_AUTOPILOT_INVALID, 1)}
    assert os.environ["MAVLINK20"] == "1" and m.WIRE_PROTOCOL_VERSION == "2.0"


def test_heartbeats_say_boot_until_the_owner_is_ready(pair):
    """An autopilot must not start the camera protocol against a service still loading its models."""
    link, peer, _, _ = pair()
    hb = expect(peer, lambda g: g.get_type() == "HEARTBEAT" and g.get_srcComponent() == 100)
    assert hb is not None and hb.system_status == m.MAV_STATE_BOOT
    link.set_active()
    hb = expect(peer, lambda g: g.get_type() == "HEARTBEAT" and g.get_srcComponent() == 100
                and g.system_status == m.MAV_STATE_ACTIVE)
    assert hb is not None
    onboard = expect(peer, lambda g: g.get_type() == "HEARTBEAT" and g.get_srcComponent() == 191)
    assert onboard is not None and onboard.system_status == m.MAV_STATE_ACTIVE


def test_camera_protocol(pair):
    link, peer, cam, tel = pair()
    peer.mav.mission_current_send(4, 10)
    expect(peer, lambda g: False, 0.3)
    command(peer, 2000, 0, 0.5, 0)
    ack = expect(peer, lambda g: g.get_type() == "COMMAND_ACK" and g.command == 2000)
    assert ack is not None and ack.result == m.MAV_RESULT_ACCEPTED and ack.get_srcComponent() == 100
    command(peer, 512, 259)
    info = expect(peer, lambda g: g.get_type() == "CAMERA_INFORMATION")
    assert info is not None and info.flags & 2 and info.get_srcComponent() == 100
    command(peer, 31999)
    ack = expect(peer, lambda g: g.get_type() == "COMMAND_ACK" and g.command == 31999)
    assert ack is not None and ack.result == m.MAV_RESULT_UNSUPPORTED
    command(peer, 2001, target_component=42)  # for another component: not ours to answer
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK" and g.command == 2001, 0.7) is None
    command(peer, 2001)
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK" and g.command == 2001) is not None
    events = cam.events_until(time.monotonic())
    assert [(e.kind, e.mission_seq, e.interval_s) for e in events] == [("start", 4, 0.5), ("stop", 4, 0.0)]
    cam.image_captured(None)
    cap = expect(peer, lambda g: g.get_type() == "CAMERA_IMAGE_CAPTURED")
    assert cap is not None and cap.image_index == 0 and cap.capture_result == 1


def test_telemetry_in_and_garbage_counted(pair):
    link, peer, _, tel = pair()
    peer.write(b"\x00garbage" + os.urandom(200))
    peer.mav.local_position_ned_send(0, float("nan"), 0, 0, 0, 0, 0)  # malformed: dropped
    end = time.monotonic() + 3
    def settled():  # garbage may swallow the first packets of the stream: wait for all three kinds
        snap = tel.at(time.monotonic())
        return snap.pose is not None and snap.distance_m is not None and link.counters.malformed > 0

    while time.monotonic() < end and not settled():
        # a stream, as from an autopilot: garbage may swallow a packet, the next ones get through
        peer.mav.distance_sensor_send(0, 10, 4000, 153, 0, 0, 0, 255)
        peer.mav.local_position_ned_send(0, 12.0, 1.0, -1.5, 0.25, -0.5, 0.0)
        peer.mav.attitude_send(0, 0.0, 0.0, 1.57, 0, 0, 0.125)
        peer.mav.local_position_ned_send(0, float("nan"), 0, 0, 0, 0, 0)
        time.sleep(0.05)
    s = tel.at(time.monotonic())
    assert s.distance_m == pytest.approx(1.53) and s.pose.north_m == 12.0
    assert s.pose.velocity_ned_mps == (0.25, -0.5, 0.0) and s.pose.yaw_rate_rps == 0.125  # for the smear gate
    assert link.counters.bad_data > 0 and link.counters.malformed >= 1


def _autopilot_thread(peer, answers, seen, stop):
    """ACK spray commands: ``answers`` is a list of results (None = stay silent), used in order."""
    def run():
        while not stop.is_set():
            msg = peer.recv_match(type="COMMAND_LONG", blocking=True, timeout=0.1)
            if msg is None:
                continue
            seen.append(msg.confirmation)
            result = answers.pop(0) if answers else 0
            if result == 5:
                time.sleep(0.15)
            if result is not None:
                peer.mav.command_ack_send(msg.command, result, 0, 0, msg.get_srcSystem(), msg.get_srcComponent())
            if result == 5:  # IN_PROGRESS, then the final answer on its own, longer than one timeout later
                time.sleep(0.2)  # 0.35 s after the command: past its first 0.25 s timeout
                peer.mav.command_ack_send(msg.command, answers.pop(0), 0, 0, msg.get_srcSystem(),
                                          msg.get_srcComponent())
    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t


@pytest.mark.parametrize("answers,want,confirmations", [
    ([None, None, 0], ("accepted", 3), [0, 1, 2]),
    ([2], ("denied", 1), [0]),
    ([5, 4], ("failed", 1), [0]),  # IN_PROGRESS, then FAILED: no resend in between
    ([None] * 10, ("no ack", 3), [0, 1, 2]),
])
def test_command_long_resends_with_confirmation(pair, answers, want, confirmations):
    link, peer, _, _ = pair()
    stop, seen = threading.Event(), []
    sender = CommandSender(link, 1, stop)
    t = _autopilot_thread(peer, list(answers), seen, stop)
    try:
        got = sender.send(183, [9, 1900, 0, 0, 0, 0, 0], 0.25, 2)
    finally:
        stop.set()
        t.join(2)
    assert got == want and seen[: len(confirmations)] == confirmations


def test_signing_rejects_unsigned_and_wrongly_signed_commands(pair, tmp_path):
    key = os.urandom(32)
    key_file = tmp_path / "key"
    key_file.write_text(key.hex())
    link, peer, cam, _ = pair(signing_key_file=key_file)
    peer.setup_signing(key, sign_outgoing=True, link_id=7)
    hb = expect(peer, lambda g: g.get_type() == "HEARTBEAT")
    assert hb is not None and hb.get_signed()
    peer.mav.signing.sign_outgoing = False
    command(peer, 2000, 0, 0.2, 0)  # unsigned
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK", 0.8) is None
    peer.mav.signing.sign_outgoing = True
    peer.mav.signing.secret_key = os.urandom(32)
    command(peer, 2000, 0, 0.2, 0)  # signed with the wrong key
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK", 0.8) is None
    assert cam.events_until(time.monotonic()) == []
    assert link.counters.rejected_signature >= 2
    peer.mav.signing.secret_key = key
    command(peer, 2000, 0, 0.2, 0)
    ack = expect(peer, lambda g: g.get_type() == "COMMAND_ACK" and g.command == 2000)
    assert ack is not None and ack.get_signed() and ack.result == 0
    assert [e.kind for e in cam.events_until(time.monotonic())] == ["start"]


def test_tree_marker_is_a_closed_choice_named_with_its_file(tmp_path):
    from runtime.config import load_config
    from runtime.errors import ConfigError

    f = tmp_path / "c.yml"
    f.write_text("link:\n  tree_marker: missions\n")
    with pytest.raises(ConfigError) as err:
        load_config(f)
    assert str(err.value) == f"{f}: link.tree_marker: 'missions' is not allowed; allowed: 'capture', 'mission'"


@pytest.mark.parametrize("url,said", [
    ("udpout:no-such-host.invalid:14550", "cannot resolve host 'no-such-host.invalid'"),
    ("udpout:127.0.0.1:0", "expected udpout:HOST:PORT with a port 1-65535"),
    ("tcp:127.0.0.1:http", "expected tcp:HOST:PORT with a port 1-65535"),
    ("udpin:14550", "expected udpin:HOST:PORT with a port 1-65535"),
    ("serial:/dev/ttyAMA0", "unknown scheme 'serial'"),
    ("/dev/ttyBARKSCAN9", "no such serial device"),
    (__file__, "not a serial device"),  # pymavlink would replay a file as a log (or run it, under /bin/)
    pytest.param("/dev/null", "a serial link needs pyserial",
                 marks=pytest.mark.skipif(importlib.util.find_spec("serial") is not None, reason="pyserial installed")),
])
def test_a_url_that_cannot_work_is_refused_before_anything_opens(url, said):
    """pymavlink would resolve a udpout host only at the first send (dropping every packet if it
    cannot), and take a file name for a log to replay or a program to run."""
    link = Link(LinkConfig(url=url))
    with pytest.raises(LinkError) as err:
        link.open()
    assert str(err.value).startswith(f"link.url: {url!r}: ") and said in str(err.value)
    assert link.conn is None


def test_the_urls_the_service_opens_pass_the_check():
    assert check_url(f"udpout:localhost:{free_udp_port()}") == "network"
    assert check_url("udpin:0.0.0.0:14550") == check_url("tcp:127.0.0.1:5760") == "network"
