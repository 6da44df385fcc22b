"""The paint valve fails safe (runtime/edges/valve.py, runtime/edges/spray.py), against a real
pymavlink autopilot endpoint on 127.0.0.1: OFF follows every ON, whatever the ACKs do; a valve an
earlier exit may have left open is closed at start-up; the guard closes it past max_on_s; a spray
goes only to the tree still in front of the nozzle."""

from __future__ import annotations

import threading
import time

import pytest

from devtools.rig import free_udp_port
from runtime.edges.link import Link, LinkConfig, mavutil
from runtime.edges.spray import SprayConfig, Sprayer, SprayLedger, SprayTarget, SprayView, tree_in_front
from runtime.edges.store import Store
from runtime.edges.valve import ValveGuard, ValveLedger
from runtime.records import Pose
from tests.support.records import diag

mu = mavutil()
m = mu.mavlink
CFG = SprayConfig(armed=True, pulse_s=0.05, ack_timeout_s=0.1, retries=1, max_on_s=0.6)
HERE = Pose(north_m=6.0, east_m=0.0)


class Autopilot(threading.Thread):
    """Answers the spray commands like ArduPilot: ACK per ``answer(on) -> bool`` and records each
    command as (t, on, confirmation)."""

    def __init__(self, port: int, answer=lambda on: True) -> None:
        super().__init__(daemon=True)
        self.conn = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1,
                                          dialect="common")
        self.answer = answer
        self.commands: list[tuple[float, bool, int]] = []
        self.stop = threading.Event()

    def run(self) -> None:
        while not self.stop.is_set():
            msg = self.conn.recv_match(type="COMMAND_LONG", blocking=True, timeout=0.05)
            if msg is None:
                continue
            on = msg.param2 > 1500
            self.commands.append((time.monotonic(), on, msg.confirmation))
            if self.answer(on):
                self.conn.mav.command_ack_send(msg.command, m.MAV_RESULT_ACCEPTED, 0, 0, msg.get_srcSystem(),
                                               msg.get_srcComponent())

    @property
    def valve_open(self) -> bool:
        return bool(self.commands) and self.commands[-1][1]


@pytest.fixture
def rig(tmp_path):
    """make(answer, cfg, view) -> (sprayer, autopilot, texts, store): a started Link to a started Autopilot."""
    made = []

    def make(answer=lambda on: True, cfg: SprayConfig = CFG, view=lambda: SprayView(6, 1.5, HERE), store=None):
        port = free_udp_port()
        ap = Autopilot(port, answer)
        ap.start()
        stop = threading.Event()
        link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0), stop)
        link.start()
        store = store or Store.open(tmp_path / "s.sqlite")
        texts: list[tuple[str, str]] = []
        sprayer = Sprayer(cfg, link, SprayLedger(store, "run"), lambda t, s: texts.append((t, s)), stop, 1,
                          view_now=view)
        time.sleep(0.3)  # the autopilot learns the link's address from its first heartbeat
        made.append((stop, link, ap, sprayer))
        return sprayer, ap, texts, store

    yield make
    for stop, link, ap, sprayer in made:
        stop.set()
        if sprayer.guard.is_alive():
            sprayer.guard.join(2)
        link.join(3)
        ap.stop.set()
        ap.join(2)
        ap.conn.close()


def _spray(sprayer: Sprayer, tree: str = "6") -> SprayTarget:
    target = SprayTarget(tree, tree, 6, HERE)
    assert sprayer.consider(target, diag(0.95), 1.5) == "queued"
    sprayer._spray(target)
    return target


def _valve(store: Store, tree: str = "6") -> str | None:
    return store.connection.execute("SELECT valve FROM spray WHERE tree_id=?", (tree,)).fetchone()[0]


def test_on_pulse_off_with_the_valve_state_committed(rig):
    sprayer, ap, texts, store = rig()
    _spray(sprayer)
    assert [on for _, on, _ in ap.commands] == [True, False] and not ap.valve_open
    assert sprayer.outcomes == {"6": "sprayed"} and _valve(store) == "closed"
    assert ap.commands[1][0] - ap.commands[0][0] >= CFG.pulse_s


def test_off_is_sent_even_when_on_got_no_ack(rig):
    """The ON may have opened the valve with only its ACK lost: OFF goes out anyway."""
    sprayer, ap, texts, store = rig(answer=lambda on: not on)
    _spray(sprayer)
    assert [on for _, on, _ in ap.commands] == [True, True, False] and not ap.valve_open
    assert sprayer.outcomes == {"6": "failed"} and _valve(store) == "closed"


def test_off_is_sent_when_the_spray_job_raises_mid_pulse(rig, monkeypatch):
    sprayer, ap, texts, store = rig()

    def broken(_s: float) -> None:
        raise RuntimeError("pulse timer failed")

    monkeypatch.setattr("runtime.edges.spray.time.sleep", broken)
    target = SprayTarget("6", "6", 6, HERE)
    sprayer.consider(target, diag(0.95), 1.5)
    with pytest.raises(RuntimeError):
        sprayer._spray(target)
    assert [on for _, on, _ in ap.commands] == [True, False] and _valve(store) == "closed"


def test_a_valve_left_open_by_an_earlier_exit_is_closed_at_start(rig, tmp_path):
    store = Store.open(tmp_path / "crashed.sqlite")
    ledger = SprayLedger(store, "yesterday")
    ledger.record_intent("3", 0.9, 1.5, 183)
    ledger.valve.set("yesterday", "3", "open")  # killed within the pulse
    sprayer, ap, texts, store = rig(store=store)
    assert sprayer.close_left_open() == [("yesterday", "3", "accepted")]
    assert [on for _, on, _ in ap.commands] == [False] and _valve(store, "3") == "closed"
    assert texts == [("valve closed at start (tree 3)", "warning")]
    assert sprayer.close_left_open() == [] and len(ap.commands) == 1  # nothing left open: nothing sent


def test_the_guard_forces_off_when_off_is_not_acknowledged(rig):
    """OFF unacknowledged: the valve may still be open, so the guard keeps sending OFF."""
    sprayer, ap, texts, store = rig(answer=lambda on: on)
    sprayer.start()
    _spray(sprayer)
    assert sprayer.outcomes == {"6": "sprayed, off failed"} and _valve(store) == "close failed"
    time.sleep(CFG.max_on_s * 2.5)
    assert sprayer.guard.forced >= 1
    assert ("valve open too long: OFF forced", "critical") in texts
    assert [on for _, on, _ in ap.commands][-1] is False


def test_guard_clock():
    sent: list[float] = []
    guard = ValveGuard(0.5, lambda: sent.append(1.0), lambda t, s: None, threading.Event())
    guard.opened()
    t0 = time.monotonic()
    assert not guard.check(t0 + 0.4) and sent == []
    assert guard.check(t0 + 0.6) and len(sent) == 1
    assert not guard.check(t0 + 0.7) and guard.check(t0 + 1.2) and len(sent) == 2  # again every max_on_s
    guard.closed()
    assert not guard.check(t0 + 10.0) and len(sent) == 2


def test_config_refuses_a_pulse_as_long_as_the_on_time_cap(tmp_path):
    from runtime.config import load_config
    from runtime.errors import ConfigError

    f = tmp_path / "c.yml"
    f.write_text("spray: {pulse_s: 3.0, max_on_s: 2.0}\n")
    with pytest.raises(ConfigError, match=r"c\.yml: spray: spray.max_on_s \(2.0\) must be longer than"):
        load_config(f)


@pytest.mark.parametrize("view,why", [
    (SprayView(6, 1.5, HERE), None),
    (SprayView(None, 1.5, HERE), None),  # no MISSION_CURRENT: the position still decides
    (SprayView(7, 1.5, HERE), "tree left (mission item 7)"),
    (SprayView(6, None, HERE), "no fresh distance"),
    (SprayView(6, 5.0, HERE), "out of range 5.0m"),
    (SprayView(6, 1.5, None), "tree left (no fresh position)"),
    (SprayView(6, 1.5, Pose(north_m=6.4, east_m=0.2)), None),
    (SprayView(6, 1.5, Pose(north_m=7.0, east_m=0.0)), "tree left (moved 1.0m)"),
    (SprayView(6, 1.5, Pose(north_m=float("nan"))), "tree left (moved nanm)"),
])
def test_tree_in_front(view, why):
    assert tree_in_front(SprayTarget("6", "6", 6, HERE), view, SprayConfig(max_range_m=4.0, max_drift_m=0.5)) == why


def test_a_verdict_reached_after_the_drone_moved_on_is_not_sprayed_and_kept_for_a_later_pass(rig):
    sprayer, ap, texts, store = rig(view=lambda: SprayView(7, 1.5, Pose(north_m=12.0)))
    _spray(sprayer)
    assert ap.commands == [] and sprayer.outcomes == {"6": "tree left"}
    assert texts == [("tree 6 not sprayed: tree left (mission item 7)", "notice")]
    assert SprayLedger(store, "run").record_intent("6", 0.95, 1.5, 183)  # a later pass may spray it


def test_old_stores_get_the_valve_column(tmp_path):
    import sqlite3

    path = tmp_path / "old.sqlite"
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE spray (run_key TEXT NOT NULL, tree_id TEXT NOT NULL, intent_utc TEXT NOT NULL, cm REAL, "
               "distance_m REAL, command INTEGER, outcome TEXT, detail TEXT, attempts INTEGER, done_utc TEXT, "
               "PRIMARY KEY (run_key, tree_id))")
    db.execute("INSERT INTO spray VALUES ('r', '1', 'x', 0.9, 1.5, 183, 'sprayed', '', 2, 'y')")
    db.commit()
    db.close()
    store = Store.open(path)
    ledger = ValveLedger(store)
    assert ledger.may_be_open() == []
    store.close()


def test_an_unacknowledged_off_at_start_leaves_the_guard_resending_it(rig, tmp_path):
    store = Store.open(tmp_path / "crashed.sqlite")
    ledger = SprayLedger(store, "yesterday")
    ledger.record_intent("3", 0.9, 1.5, 183)
    ledger.valve.set("yesterday", "3", "open")
    sprayer, ap, texts, store = rig(answer=lambda on: False, store=store)  # the autopilot never acknowledges
    sprayer.start()
    assert sprayer.close_left_open() == [("yesterday", "3", "no ack")]
    assert sprayer.guard.may_be_open and _valve(store, "3") == "close failed"
    time.sleep(CFG.max_on_s * 2.5)
    assert sprayer.guard.forced >= 1 and all(not on for _, on, _ in ap.commands)


def test_a_job_queued_before_a_new_mission_sends_nothing_and_stays_in_its_run(rig):
    """A new mission renumbers its items, so the nozzle check of a job queued in the old run means
    nothing: the job is skipped (no ON, no OFF) and recorded under the run its intent was made in;
    the new run's tree of the same id is still free to be sprayed."""
    sprayer, ap, texts, store = rig()
    assert sprayer.consider(SprayTarget("6", "6", 6, HERE), diag(0.95), 1.5) == "queued"
    job = sprayer._jobs.get_nowait()
    assert job.run_key == "run"
    sprayer.ledger.run_key = "next"  # the service starts the new mission's run
    sprayer._spray(job)
    assert ap.commands == [] and not ap.valve_open
    assert sprayer.outcomes == {"6": "skipped"}
    rows = store.connection.execute("SELECT run_key, outcome, detail FROM spray").fetchall()
    assert rows == [("run", "skipped", "the mission changed before the spray (run run ended)")]
    assert sprayer.consider(SprayTarget("6", "6", 6, HERE), diag(0.95), 1.5) == "queued"  # the new mission's tree 6
