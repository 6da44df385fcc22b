"""Pure pieces of the service, table-driven, and its two OS interfaces: sd_notify and the unit."""

from __future__ import annotations

import math
import os
import shutil
import socket
import subprocess
import time
from pathlib import Path

import pytest

from runtime.edges.link.report import STATUSTEXT_MAX, diagnosis_text
from runtime.edges.link.telemetry import Telemetry
from runtime.edges.notify import Notifier, watchdog_interval_s
from runtime.records import TreeDiagnosis
from runtime.edges.spray import (MAV_CMD_DO_SET_ACTUATOR, MAV_CMD_DO_SET_RELAY, MAV_CMD_DO_SET_SERVO, SprayConfig,
                           SprayLedger, actuator_params, decide)
from runtime.edges.store import Store

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def diag(cm=0.92, hpa=18.2, images=6, state="infested") -> TreeDiagnosis:
    return TreeDiagnosis(tree_id="7", images=images, frames_total=images, holes_total=5, area_m2=0.3,
                         hpa_per_m2=hpa, p_healthy=0.1, p_infested=0.9, confidence=cm, state=state,
                         classifier="poisson-gamma", detector="mser")


@pytest.mark.parametrize("label,d,want", [
    ("7", diag(), "tree 7 INFESTED cm=0.92 hpa=18/m2 6img"),
    ("12", diag(0.05, 2.0, 4, "healthy"), "tree 12 HEALTHY cm=0.05 hpa=2/m2 4img"),
    ("3", diag(0.5, None, 0, "unknown"), "tree 3 UNKNOWN cm=0.50 hpa=- 0img"),
    ("123456", diag(1.0, 123456.0, 999), "tree 123456 INFESTED cm=1.00 hpa=123456/m2 999img"),
    ("x" * 30, diag(1.0, 123456.0, 999), "tree " + "x" * 30 + " INFESTED"),
])
def test_statustext_fits_50_chars(label, d, want):
    text = diagnosis_text(label, d)
    assert text == want and len(text) <= STATUSTEXT_MAX


@pytest.mark.parametrize("cm,armed,dist,spray,why", [
    (0.92, True, 1.5, True, "cm 0.92, 1.5m"),
    (0.79, True, 1.5, False, "below"),
    (0.92, False, 1.5, False, "disarmed"),
    (0.92, True, None, False, "no fresh distance"),
    (0.92, True, 6.0, False, "out of range"),
])
def test_spray_decision(cm, armed, dist, spray, why):
    ok, reason = decide(diag(cm), dist, SprayConfig(armed=armed, threshold_cm=0.8, max_range_m=4.0))
    assert ok is spray and why in reason


def test_spray_never_paints_a_tree_not_called_infested():
    """A lowered threshold must not spray an unknown (or healthy) verdict, whatever its CM."""
    cfg = SprayConfig(armed=True, threshold_cm=0.5, max_range_m=4.0)
    ok, reason = decide(diag(0.7, 10.0, 3, "unknown"), 1.5, cfg)
    assert not ok and "unknown" in reason
    assert decide(diag(0.9), 1.5, cfg)[0]


def test_actuator_commands_per_config():
    assert actuator_params(SprayConfig(actuator="servo", instance=9), True) == (MAV_CMD_DO_SET_SERVO,
                                                                                [9, 1900, 0, 0, 0, 0, 0])
    assert actuator_params(SprayConfig(actuator="relay", instance=2), False) == (MAV_CMD_DO_SET_RELAY,
                                                                                 [2, 0, 0, 0, 0, 0, 0])
    cmd, p = actuator_params(SprayConfig(actuator="actuator", actuator_index=3, instance=0), True)
    assert cmd == MAV_CMD_DO_SET_ACTUATOR and p[2] == 1.0 and p[6] == 0
    assert all(math.isnan(v) for i, v in enumerate(p[:6]) if i != 2)


def test_spray_ledger_never_twice_and_closes_interrupted(tmp_path):
    store = Store.open(tmp_path / "s.sqlite")
    ledger = SprayLedger(store, "run1")
    assert ledger.record_intent("4", 0.9, 1.5, 183) is True
    assert ledger.record_intent("4", 0.9, 1.5, 183) is False
    assert ledger.record_intent("5", 0.95, 1.5, 183) is True
    ledger.record_outcome("5", "sprayed", "on: accepted (1)", 2)
    store.close()
    store = Store.open(tmp_path / "s.sqlite")  # "restart"
    ledger = SprayLedger(store, "run1")
    assert ledger.close_interrupted() == ["4"]
    assert ledger.record_intent("4", 0.9, 1.5, 183) is False
    assert {r["tree_id"]: r["outcome"] for r in ledger.rows()} == {"4": "interrupted", "5": "sprayed"}
    assert SprayLedger(store, "run2").record_intent("4", 0.9, 1.5, 183) is True  # another flight
    store.close()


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


def _receiver(tmp_path, abstract: bool):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    if abstract:
        name = f"barkscan-test-{os.getpid()}-{time.monotonic_ns()}"
        s.bind("\0" + name)
        address = "@" + name
    else:
        address = str(tmp_path / "notify.sock")
        s.bind(address)
    s.settimeout(5)
    return s, address


@pytest.mark.parametrize("abstract", [False, True])
def test_sd_notify_over_a_real_datagram_socket(tmp_path, abstract):
    s, address = _receiver(tmp_path, abstract)
    n = Notifier(address)
    assert n.ready("up") and n.watchdog() and n.status("3.0 fps; last: tree 1") and n.stopping()
    got = [s.recv(4096).decode() for _ in range(4)]
    assert got == ["READY=1\nSTATUS=up", "WATCHDOG=1", "STATUS=3.0 fps; last: tree 1", "STOPPING=1"]
    n.close()
    s.close()


def test_sd_notify_never_blocks_on_a_full_receiver(tmp_path):
    s, address = _receiver(tmp_path, False)  # bound, never read
    n = Notifier(address)
    t0 = time.monotonic()
    for _ in range(2000):
        n.watchdog()
    assert n.dropped > 0 and n.sent > 0 and time.monotonic() - t0 < 5  # generous: it must simply return
    n.close()
    s.close()


def test_sd_notify_without_socket_does_nothing(monkeypatch):
    monkeypatch.delenv("NOTIFY_SOCKET", raising=False)
    n = Notifier()
    assert not n.enabled and n.ready() is False


def test_watchdog_interval_is_half(monkeypatch):
    monkeypatch.setenv("WATCHDOG_USEC", "10000000")
    monkeypatch.delenv("WATCHDOG_PID", raising=False)
    assert watchdog_interval_s() == 5.0
    monkeypatch.setenv("WATCHDOG_PID", "1")  # meant for another process
    assert watchdog_interval_s() is None


@pytest.mark.skipif(shutil.which("systemd-analyze") is None, reason="systemd-analyze not installed")
def test_unit_passes_systemd_analyze_verify(tmp_path):
    unit = Path(ROOT, "deploy", "barkscan.service").read_text()
    exe = os.path.join(ROOT, ".venv", "bin", "barkscan")
    if not os.access(exe, os.X_OK):
        exe = shutil.which("barkscan") or pytest.skip("no barkscan executable installed")
    assert "ExecStart=/opt/barkscan/.venv/bin/barkscan serve" in unit
    for key in ("Type=notify", "WatchdogSec=", "Restart=on-failure", "StateDirectory=barkscan",
                "ProtectSystem=strict", "NoNewPrivileges=yes", "SystemCallFilter=@system-service"):
        assert key in unit
    local = tmp_path / "barkscan.service"
    local.write_text(unit.replace("ExecStart=/opt/barkscan/.venv/bin/barkscan", f"ExecStart={exe}"))
    r = subprocess.run(["systemd-analyze", "verify", str(local)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "barkscan.service" not in r.stderr  # no warnings about our unit


def test_deploy_config_loads():
    from runtime.config import load_config

    cfg = load_config(os.path.join(ROOT, "deploy", "barkscan.yml"))
    assert cfg.spray.armed is False and cfg.link.tree_marker == "capture"
    assert str(cfg.store.path).startswith("/var/lib/barkscan")


def test_spray_is_skipped_when_the_drone_left_range_before_the_command(tmp_path):
    import threading

    from runtime.edges.link import Link, LinkConfig
    from runtime.edges.spray import Sprayer

    store = Store.open(tmp_path / "s.sqlite")
    texts = []
    sprayer = Sprayer(SprayConfig(armed=True, max_range_m=4.0), Link(LinkConfig()), SprayLedger(store, "r"),
                      lambda text, sev: texts.append(text), threading.Event(), 1, distance_now=lambda: 9.0)
    assert sprayer.consider("7", "7", diag(0.95), 1.5) == "queued"  # in range when decided
    sprayer._spray("7", "7")  # ... but not any more when the job runs: nothing is sent
    assert sprayer.outcomes == {"7": "skipped"} and texts == ["tree 7 no spray: out of range 9.0m"]
    assert sprayer.consider("7", "7", diag(0.95), 1.5) == "already sprayed"  # and never retried
    store.close()
