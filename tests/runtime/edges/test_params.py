"""The MAVLink parameter protocol (runtime.edges.link.params) on a real Link over loopback UDP, with
a pymavlink ground station (system 255) and a real SQLite store file: list, index and id reads,
sets taken and refused, unknown ids, garbage, and the values kept across a restart."""

from __future__ import annotations

import struct
import threading
import time

import pytest

from devtools.rig import free_udp_port
from runtime.config import load_config
from runtime.edges.link import Link, LinkConfig, Reporter, mavutil
from runtime.edges.link.params import ParamServer, ParamStore, apply_stored
from runtime.edges.store import Store
from runtime.params import PARAMS, config_value, encode

mu = mavutil()
m = mu.mavlink
CFG = load_config(None)
IDS = [s.param_id for s in PARAMS]


class Side:
    """The onboard side (Link + ParamServer on a store file) and a ground station peer."""

    def __init__(self, store_path, encoding="c_cast", cfg=CFG) -> None:
        port = free_udp_port()
        self.peer = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=255, source_component=190,
                                          dialect="common")
        self.stop = threading.Event()
        self.link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0, param_encoding=encoding),
                         self.stop)
        self.store = Store.open(store_path)
        self.param_store = ParamStore(self.store)
        self.cfg, self.problems = apply_stored(cfg, self.param_store)
        self.link.open()
        self.server = ParamServer(self.link, self.cfg, self.param_store, Reporter(self.link).text, encoding)
        self.link.start()
        assert self.expect(lambda g: g.get_type() == "HEARTBEAT") is not None  # the peer learns our address

    def expect(self, pred, timeout_s: float = 3.0):
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            msg = self.peer.recv_match(blocking=True, timeout=0.1)
            if msg is not None and msg.get_type() != "BAD_DATA" and pred(msg):
                return msg
        return None

    def messages(self, pred, n: int, timeout_s: float = 3.0) -> dict:
        """The first ``n`` messages matching ``pred``, by type."""
        out: dict = {}
        end = time.monotonic() + timeout_s
        while len(out) < n and time.monotonic() < end:
            msg = self.expect(pred, max(0.0, end - time.monotonic()))
            if msg is not None:
                out.setdefault(msg.get_type(), msg)
        return out

    def values(self, timeout_s: float = 1.0) -> list:
        out, end = [], time.monotonic() + timeout_s
        while time.monotonic() < end:
            msg = self.peer.recv_match(type="PARAM_VALUE", blocking=True, timeout=0.1)
            if msg is not None:
                out.append(msg)
        return out

    def set(self, param_id: str, value: float, ptype: int = m.MAV_PARAM_TYPE_REAL32, component: int = 191):
        self.peer.mav.param_set_send(1, component, param_id.encode(), value, ptype)

    def close(self) -> None:
        self.stop.set()
        self.link.join(3)
        self.peer.close()
        self.store.close()


@pytest.fixture
def side(tmp_path):
    made: list[Side] = []

    def make(**kw) -> Side:
        s = Side(tmp_path / "store.sqlite", **kw)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()


def param_value_of(msg) -> tuple[str, float, int, int, int]:
    return msg.param_id, msg.param_value, msg.param_type, msg.param_count, msg.param_index


def test_request_list_answers_every_parameter_with_its_index_and_the_count(side):
    s = side()
    s.peer.mav.param_request_list_send(1, 191)
    got = sorted((v.param_index, v) for v in s.values(1.5) if v.get_srcComponent() == 191)
    assert [i for i, _ in got] == list(range(len(PARAMS)))
    for index, v in got:
        spec = PARAMS[index]
        assert param_value_of(v) == (spec.param_id, pytest.approx(encode(spec, config_value(CFG, spec))),
                                     spec.mav_type, len(PARAMS), index)
        assert v.get_srcSystem() == 1
    s.peer.mav.param_request_list_send(1, 0)  # to every component: answered too
    assert len(s.values(1.0)) == len(PARAMS)
    s.peer.mav.param_request_list_send(1, 1)  # to the autopilot: not ours
    s.peer.mav.param_request_list_send(2, 191)  # another vehicle
    assert s.values(0.7) == []


def test_read_by_index_and_by_id_and_silence_for_unknown_ones(side):
    s = side()
    s.peer.mav.param_request_read_send(1, 191, b"", 4)
    v = s.expect(lambda g: g.get_type() == "PARAM_VALUE")
    assert (v.param_id, v.param_value, v.param_index) == ("BS_DETECTOR", 1.0, 4)  # yolov7 is choice 1
    s.peer.mav.param_request_read_send(1, 191, b"BS_CM_INFEST", -1)
    v = s.expect(lambda g: g.get_type() == "PARAM_VALUE")
    assert (v.param_id, v.param_value, v.param_index, v.param_count) == ("BS_CM_INFEST", pytest.approx(0.8), 0,
                                                                         len(PARAMS))
    s.peer.mav.param_request_read_send(1, 191, b"BS_NO_SUCH", -1)
    s.peer.mav.param_request_read_send(1, 191, b"", len(PARAMS))
    s.peer.mav.param_request_read_send(1, 191, b"", 32767)
    assert s.values(0.8) == []
    assert s.server.unknown == 3


def test_a_set_is_answered_stored_and_kept_across_a_restart(side, tmp_path):
    s = side()
    s.set("BS_CM_INFEST", 0.85)
    v = s.expect(lambda g: g.get_type() == "PARAM_VALUE")
    assert (v.param_id, v.param_value, v.param_index) == ("BS_CM_INFEST", pytest.approx(0.85, abs=1e-7), 0)
    s.set("BS_DETECTOR", 2.0, m.MAV_PARAM_TYPE_UINT8)
    assert s.expect(lambda g: g.get_type() == "PARAM_VALUE").param_value == 2.0
    s.set("BS_SPRAY_ARM", 1.0, m.MAV_PARAM_TYPE_UINT8)
    assert s.expect(lambda g: g.get_type() == "PARAM_VALUE").param_value == 1.0
    new = s.server.take_changes()
    assert new is not None and s.server.take_changes() is None
    assert (new.classifier.cm_infested, new.holes.detector, new.spray.armed) == (0.85, "fusion", True)
    s.close()
    again = Side(tmp_path / "store.sqlite")  # a restart: the YAML's defaults with the stored values over them
    try:
        assert again.problems == []
        assert (again.cfg.classifier.cm_infested, again.cfg.holes.detector, again.cfg.spray.armed) == \
            (0.85, "fusion", True)
        assert again.cfg.classifier.cm_healthy == CFG.classifier.cm_healthy  # not set: the YAML's
        again.peer.mav.param_request_read_send(1, 191, b"BS_DETECTOR", -1)
        assert again.expect(lambda g: g.get_type() == "PARAM_VALUE").param_value == 2.0
    finally:
        again.close()


@pytest.mark.parametrize(("param_id", "value", "ptype", "why"), [
    ("BS_CM_INFEST", 1.5, m.MAV_PARAM_TYPE_REAL32, "above the maximum"),
    ("BS_CM_INFEST", float("nan"), m.MAV_PARAM_TYPE_REAL32, "not a finite"),
    ("BS_DETECTOR", 7.0, m.MAV_PARAM_TYPE_UINT8, "7 is not 0 mser/1 yolov7/2 fusion"),
    ("BS_SPRAY_PULSE", 2.5, m.MAV_PARAM_TYPE_REAL32, "max_on_s"),
    ("BS_IMG_PER_TREE", -3.0, m.MAV_PARAM_TYPE_INT32, "below the minimum"),
])
def test_a_bad_set_gets_the_unchanged_value_and_a_statustext_naming_the_problem(side, param_id, value, ptype, why):
    s = side()
    s.set(param_id, value, ptype)
    got = s.messages(lambda g: g.get_type() in ("PARAM_VALUE", "STATUSTEXT"), 2)
    v, text = got["PARAM_VALUE"], got["STATUSTEXT"]
    spec = PARAMS[IDS.index(param_id)]
    assert v.param_id == param_id and v.param_value == pytest.approx(encode(spec, config_value(CFG, spec)))
    assert param_id in text.text and why in text.text, text.text
    assert text.severity == m.MAV_SEVERITY_WARNING
    assert s.param_store.stored() == {} and s.server.take_changes() is None and s.server.refused == 1


def test_an_unknown_set_is_not_answered_with_a_value_but_told(side):
    s = side()
    s.set("BS_NOT_A_PARAM", 1.0)
    s.set("BS_CM_INFEST", 0.9, component=1)  # the autopilot's parameter, not ours
    s.set("WPNAV_SPEED", 5.0, component=0)  # to every component: someone else's, not told
    texts = []
    while (text := s.expect(lambda g: g.get_type() == "STATUSTEXT", 1.0)) is not None:
        texts.append(text.text)
    assert texts == ["param BS_NOT_A_PARAM: no such parameter"]
    assert s.values(0.7) == [] and s.param_store.stored() == {}


def test_garbage_and_odd_packets_leave_the_protocol_working(side):
    s = side()
    rng = __import__("random").Random(3)
    for _ in range(30):
        s.peer.write(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 120))))
    s.peer.write(bytes(rng.randrange(256) for _ in range(280)))
    s.peer.mav.param_set_send(1, 191, b"\xff\xfe\xfd", 1.0, 9)  # not ASCII
    s.peer.mav.param_set_send(1, 191, b"BS_CM_INFEST", float("inf"), 9)
    s.peer.mav.param_request_read_send(1, 191, b"\x00\x00", -1)
    s.peer.mav.param_set_send(1, 191, b"BS_IMG_PER_TREE", 1e30, m.MAV_PARAM_TYPE_INT32)
    time.sleep(0.5)
    while s.peer.recv_match(blocking=False) is not None:
        pass
    got: set[str] = set()
    for _ in range(5):  # a half packet of garbage may swallow the next request: a ground station asks again
        s.peer.mav.param_request_list_send(1, 191)
        got = {v.param_id for v in s.values(1.0)}
        if got:
            break
    assert got == set(IDS)
    assert s.param_store.stored() == {}
    assert s.link.counters.bad_data > 0 and s.link.counters.handler_failed == 0


def test_bytewise_encoding_sends_and_reads_integer_bytes(side):
    s = side(encoding="bytewise")
    s.peer.mav.param_request_read_send(1, 191, b"BS_DETECTOR", -1)
    v = s.expect(lambda g: g.get_type() == "PARAM_VALUE")
    assert struct.unpack("<I", struct.pack("<f", v.param_value))[0] == 1
    wire = struct.unpack("<f", struct.pack("<i", 7))[0]
    s.peer.mav.param_set_send(1, 191, b"BS_IMG_PER_TREE", wire, m.MAV_PARAM_TYPE_INT32)
    v = s.expect(lambda g: g.get_type() == "PARAM_VALUE")
    assert struct.unpack("<i", struct.pack("<f", v.param_value))[0] == 7
    assert s.server.config.service.max_images_per_tree == 7


def test_a_stored_value_the_yaml_no_longer_allows_is_dropped(side, tmp_path):
    s = side()
    s.set("BS_CM_INFEST", 0.5)
    assert s.expect(lambda g: g.get_type() == "PARAM_VALUE").param_value == 0.5
    s.close()
    strict = load_config(None, overrides={"classifier": {"cm_healthy": 0.5}})  # a later YAML: healthy up to 0.5
    again = Side(tmp_path / "store.sqlite", cfg=strict)
    try:
        assert len(again.problems) == 1 and "BS_CM_INFEST" in again.problems[0], again.problems
        assert again.cfg.classifier.cm_infested == CFG.classifier.cm_infested
        assert again.param_store.stored() == {}
    finally:
        again.close()
