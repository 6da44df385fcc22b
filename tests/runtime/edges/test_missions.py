"""Missions: the ledger on a real SQLite file, and what the link watcher makes of MISSION_CURRENT's
mission_id, an upload's MISSION_COUNT / MISSION_ACK and the operator's MAV_CMD_USER_1, on a real
Link over loopback UDP with a pymavlink peer playing the autopilot and a ground station."""

from __future__ import annotations

import re
import struct
import threading
import time
from datetime import UTC, datetime

import pytest
from hypothesis import given
from hypothesis import strategies as st

from devtools.autopilot_sim import MISSION_CURRENT_EXT
from devtools.rig import free_udp_port
from runtime.edges.link import Link, LinkConfig, Reporter, mavutil
from runtime.edges.link.missions import MAV_CMD_USER_1, MissionEvent, MissionWatcher, extension_u32
from runtime.edges.missions import MissionLedger, run_key_for
from runtime.edges.store import Store
from tests.support.mavlink_peer import expect

mu = mavutil()
m = mu.mavlink
MISSION_ACK_EXT = struct.Struct("<BBBBI")  # target_system, target_component, type, mission_type, opaque_id


def with_payload(msg, payload: bytes):
    """``msg`` packed with ``payload`` (its base fields and the extensions pymavlink 2.4.50 lacks)."""
    msg.pack = lambda mav, force_mavlink1=False: msg._pack(mav, msg.crc_extra, payload, force_mavlink1=force_mavlink1)
    return msg


def mission_current(seq: int, total: int, mission_id: int):
    return with_payload(m.MAVLink_mission_current_message(seq, total, 3, 1),
                        MISSION_CURRENT_EXT.pack(seq, total, 3, 1, mission_id, 0, 0))


def roundtrip(msg):
    """``msg`` as the receiving side decodes it."""
    tx, rx = m.MAVLink(None, srcSystem=1, srcComponent=1), m.MAVLink(None)
    return rx.decode(bytearray(msg.pack(tx)))


@given(mission_id=st.integers(0, 2**32 - 1), seq=st.integers(0, 65535), total=st.integers(0, 65535))
def test_the_mission_id_extension_is_read_from_the_payload_whatever_mavlink2_trimmed(mission_id, seq, total):
    got = roundtrip(mission_current(seq, total, mission_id))
    assert (got.seq, got.total) == (seq, total)
    assert extension_u32(got, "mission_id", 6) == mission_id


def test_a_message_without_the_extension_reads_zero():
    assert extension_u32(roundtrip(m.MAVLink_mission_current_message(3, 8, 0, 0)), "mission_id", 6) == 0
    ack = with_payload(m.MAVLink_mission_ack_message(255, 190, 0, 0), MISSION_ACK_EXT.pack(255, 190, 0, 0, 0xDEADBEEF))
    assert extension_u32(roundtrip(ack), "opaque_id", 4) == 0xDEADBEEF


# ---------------------------------------------------------------------------------------- the ledger
def test_the_ledger_keeps_one_row_per_run_and_the_newest_is_in_force(tmp_path):
    with Store.open(tmp_path / "s.sqlite") as store:
        ledger = MissionLedger(store)
        assert ledger.current() is None
        t = datetime(2026, 12, 18, 9, 5, 7, tzinfo=UTC)
        boot = ledger.start("boot", None, None, t)
        assert boot.run_key == "20261218-090507" and ledger.current() == boot
        ledger.update(boot.run_key, 0xABCDEF01, 8)
        up = ledger.start("upload", 0x1234, 5, t)
        again = ledger.start("operator", 0x1234, 5, t)  # the same second
        assert (up.run_key, again.run_key) == ("20261218-090507-00001234", "20261218-090507-00001234-2")
        fixed = ledger.fixed("flysim-0")
        assert ledger.fixed("flysim-0") == fixed and fixed.reason == "config"
        assert ledger.current() == again  # a key the config fixes is never the run in force
    with Store.open(tmp_path / "s.sqlite") as store:  # a restart reads the same
        ledger = MissionLedger(store)
        rows = [(r.reason, r.mission_id, r.items) for r in ledger.all()]
        assert rows == [("boot", 0xABCDEF01, 8), ("upload", 0x1234, 5), ("operator", 0x1234, 5), ("config", None, None)]
        assert ledger.current().run_key == again.run_key


def test_run_keys_sort_by_time_and_name_the_mission():
    key = run_key_for(datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC), 0xFF)
    assert re.fullmatch(r"\d{8}-\d{6}-[0-9a-f]{8}", key) and key.endswith("-000000ff")


# ---------------------------------------------------------------------------------------- the watcher
@pytest.fixture
def watched():
    made = []

    def make(fixed: bool = False):
        port = free_udp_port()
        peer = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1,
                                     dialect="common")
        stop = threading.Event()
        link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0), stop)
        link.open()
        watcher = MissionWatcher(link, fixed, Reporter(link).text)
        link.start()
        gcs = m.MAVLink(peer, srcSystem=255, srcComponent=190)  # a ground station on the same wire
        made.append((stop, link, peer))
        assert expect(peer, lambda g: g.get_type() == "HEARTBEAT") is not None
        return watcher, peer, gcs

    yield make
    for stop, link, peer in made:
        stop.set()
        link.join(3)
        peer.close()



def events(watcher, n: int, timeout_s: float = 3.0) -> list[MissionEvent]:
    got: list[MissionEvent] = []
    end = time.monotonic() + timeout_s
    while len(got) < n and time.monotonic() < end:
        got += watcher.poll()
        time.sleep(0.02)
    time.sleep(0.3)
    return got + watcher.poll()


def test_mission_current_reports_each_new_mission_id_once(watched):
    watcher, peer, _ = watched()
    for mission_id in (0xA1, 0xA1, 0xA1, 0xB2, 0xB2):
        peer.mav.send(mission_current(2, 7, mission_id))
    peer.mav.mission_current_send(2, 7)  # an autopilot without ids: 0 = none
    got = events(watcher, 3)
    assert [(e.kind, e.mission_id, e.items) for e in got] == [("seen", 0xA1, 7), ("seen", 0xB2, 7), ("seen", None, 7)]
    other = m.MAVLink(peer, srcSystem=1, srcComponent=42)  # not the autopilot
    other.send(mission_current(2, 7, 0xC3))
    assert events(watcher, 1, 0.5) == []


def test_an_accepted_upload_after_a_mission_count_is_an_upload(watched):
    watcher, peer, gcs = watched()
    ack = lambda kind, opaque: with_payload(m.MAVLink_mission_ack_message(255, 190, kind, 0),  # noqa: E731
                                            MISSION_ACK_EXT.pack(255, 190, kind, 0, opaque))
    peer.mav.send(ack(0, 0x55))  # no upload began: an ACK of something else
    gcs.mission_count_send(1, 1, 9, 0)
    peer.mav.send(ack(m.MAV_MISSION_ERROR, 0))  # refused: no new mission
    peer.mav.send(ack(0, 0x77))
    got = events(watcher, 1)
    assert [(e.kind, e.mission_id) for e in got] == [("upload", 0x77)]


def test_the_operator_command_is_acknowledged_and_a_resend_starts_nothing_more(watched):
    watcher, peer, gcs = watched()
    gcs.command_long_send(1, 191, MAV_CMD_USER_1, 0, 1, 0, 0, 0, 0, 0, 0)
    acked = expect(peer, lambda g: g.get_type() == "COMMAND_ACK")
    assert (acked.command, acked.result, acked.target_system, acked.target_component, acked.get_srcComponent()) \
        == (MAV_CMD_USER_1, m.MAV_RESULT_ACCEPTED, 255, 190, 191)
    gcs.command_long_send(1, 191, MAV_CMD_USER_1, 1, 1, 0, 0, 0, 0, 0, 0)  # its ACK was lost: resent
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK").result == m.MAV_RESULT_ACCEPTED
    gcs.command_long_send(1, 191, MAV_CMD_USER_1, 0, 5, 0, 0, 0, 0, 0, 0)  # no such action
    assert expect(peer, lambda g: g.get_type() == "COMMAND_ACK").result == m.MAV_RESULT_UNSUPPORTED
    gcs.command_long_send(1, 100, MAV_CMD_USER_1, 0, 1, 0, 0, 0, 0, 0, 0)  # to the camera: not this
    assert [e.kind for e in events(watcher, 1)] == ["operator"]


def test_with_a_fixed_run_key_the_operator_command_is_denied(watched):
    watcher, peer, gcs = watched(fixed=True)
    gcs.command_long_send(1, 191, MAV_CMD_USER_1, 0, 1, 0, 0, 0, 0, 0, 0)
    got = {}
    end = time.monotonic() + 3
    while len(got) < 2 and time.monotonic() < end:
        msg = expect(peer, lambda g: g.get_type() in ("COMMAND_ACK", "STATUSTEXT"), 0.5)
        if msg is not None:
            got[msg.get_type()] = msg
    assert got["COMMAND_ACK"].result == m.MAV_RESULT_DENIED
    assert "run_key is fixed" in got["STATUSTEXT"].text
    assert watcher.poll() == []
