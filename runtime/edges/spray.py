"""Marking an infested tree with paint: the decision, the MAVLink command protocol, the ledger.

A tree is sprayed when its CM reaches ``threshold_cm``, spraying is ``armed`` in the config and
the tree is still in spray range (a fresh forward distance <= ``max_range_m``). The actuator is
commanded with COMMAND_LONG (MAV_CMD_DO_SET_SERVO, DO_SET_RELAY or DO_SET_ACTUATOR, chosen in
the config): on, then off after ``pulse_s``. Each command waits ``ack_timeout_s`` for its
COMMAND_ACK and is resent up to ``retries`` times with the confirmation field counting 1..n.

The ledger (table ``spray`` in the result store) holds the *intent* before the
first byte is sent and the *outcome* after: a tree with an intent row is never commanded again,
so a restart never sprays a tree twice; an intent without outcome found at start-up is closed as
``interrupted`` and reported, never resent.
"""

from __future__ import annotations

import logging
import math
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any, Literal

from runtime.edges.link.connection import Link, MavMessage, mavutil
from runtime.edges.link.report import clip_statustext
from runtime.edges.store import Store
from runtime.records import TreeDiagnosis

log = logging.getLogger(__name__)

# MAV_RESULT codes as the ledger and the reports word them
RESULT_NAMES = {0: "accepted", 1: "temporarily rejected", 2: "denied", 3: "unsupported", 4: "failed",
                5: "in progress", 6: "cancelled"}


@dataclass(frozen=True)
class SprayConfig:
    armed: bool = False
    threshold_cm: float = field(default=0.8, metadata={"min": 0.0, "max": 1.0})
    max_range_m: float = field(default=4.0, metadata={"min": 0.1, "max": 50.0})
    actuator: Literal["servo", "relay", "actuator"] = "servo"
    instance: int = field(default=9, metadata={"min": 0, "max": 255})  # servo/relay number; actuator: set index
    actuator_index: int = field(default=1, metadata={"min": 1, "max": 6})  # DO_SET_ACTUATOR param 1..6
    pwm_on_us: int = field(default=1900, metadata={"min": 500, "max": 2500})
    pwm_off_us: int = field(default=1100, metadata={"min": 500, "max": 2500})
    pulse_s: float = field(default=0.5, metadata={"min": 0.0, "max": 10.0})
    ack_timeout_s: float = field(default=1.0, metadata={"min": 0.05, "max": 10.0})
    retries: int = field(default=3, metadata={"min": 0, "max": 10})


def decide(diag: TreeDiagnosis, distance_m: float | None, cfg: SprayConfig) -> tuple[bool, str]:
    """(spray?, why) — pure. Only an ``infested`` verdict is ever sprayed: a lowered
    ``threshold_cm`` must not paint a tree the classifier calls unknown or healthy."""
    if diag.state != "infested":
        return False, f"state {diag.state}"
    if diag.confidence < cfg.threshold_cm:
        return False, f"cm {diag.confidence:.2f} below {cfg.threshold_cm:.2f}"
    if not cfg.armed:
        return False, "disarmed"
    if distance_m is None:
        return False, "no fresh distance"
    if distance_m > cfg.max_range_m:
        return False, f"out of range {distance_m:.1f}m"
    return True, f"cm {diag.confidence:.2f}, {distance_m:.1f}m"


def actuator_params(cfg: SprayConfig, on: bool) -> tuple[int, list[float]]:
    """(MAV_CMD, params 1..7) for switching the sprayer on or off."""
    mav = mavutil().mavlink
    if cfg.actuator == "servo":
        return mav.MAV_CMD_DO_SET_SERVO, [cfg.instance, cfg.pwm_on_us if on else cfg.pwm_off_us, 0, 0, 0, 0, 0]
    if cfg.actuator == "relay":
        return mav.MAV_CMD_DO_SET_RELAY, [cfg.instance, 1 if on else 0, 0, 0, 0, 0, 0]
    values = [math.nan] * 6
    values[cfg.actuator_index - 1] = 1.0 if on else -1.0
    return mav.MAV_CMD_DO_SET_ACTUATOR, values + [cfg.instance]


def _utc() -> str:
    return datetime.now(UTC).isoformat(timespec="milliseconds")


class SprayLedger:
    """Intent and outcome per (run, tree), in table ``spray`` of the result store (same SQLite file,
    same connection and lock, each write committed before it returns)."""

    SCHEMA = """CREATE TABLE IF NOT EXISTS spray (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, intent_utc TEXT NOT NULL, cm REAL, distance_m REAL,
        command INTEGER, outcome TEXT, detail TEXT, attempts INTEGER, done_utc TEXT,
        PRIMARY KEY (run_key, tree_id))"""

    def __init__(self, store: Store, run_key: str) -> None:
        self.store = store
        self.run_key = run_key
        store.ensure_table(self.SCHEMA)

    def record_intent(self, tree_id: str, cm: float, distance_m: float | None, command: int) -> bool:
        """True if this is the first intent for ``tree_id`` (then, and only then, spray)."""
        with self.store.transaction() as c:
            cur = c.execute("INSERT OR IGNORE INTO spray (run_key, tree_id, intent_utc, cm, distance_m, command) "
                            "VALUES (?,?,?,?,?,?)", (self.run_key, tree_id, _utc(), cm, distance_m, command))
            return cur.rowcount == 1

    def record_outcome(self, tree_id: str, outcome: str, detail: str, attempts: int) -> None:
        with self.store.transaction() as c:
            c.execute("UPDATE spray SET outcome=?, detail=?, attempts=?, done_utc=? WHERE run_key=? AND tree_id=?",
                      (outcome, detail, attempts, _utc(), self.run_key, tree_id))

    def close_interrupted(self) -> list[str]:
        """Intents left without outcome by a crash: closed as 'interrupted' (never resent)."""
        with self.store.transaction() as c:
            rows = [r[0] for r in c.execute("SELECT tree_id FROM spray WHERE run_key=? AND outcome IS NULL",
                                            (self.run_key,))]
            c.execute("UPDATE spray SET outcome='interrupted', detail='service restarted', done_utc=? "
                      "WHERE run_key=? AND outcome IS NULL", (_utc(), self.run_key))
        return rows

    def rows(self) -> list[dict[str, Any]]:
        with self.store.lock:
            cur = self.store.connection.execute("SELECT * FROM spray WHERE run_key=? ORDER BY intent_utc",
                                                (self.run_key,))
            names = [d[0] for d in cur.description]
            return [dict(zip(names, r)) for r in cur.fetchall()]


class CommandSender:
    """COMMAND_LONG with COMMAND_ACK: timeout, resends with confirmation 1..n."""

    def __init__(self, link: Link, target_component: int, stop: threading.Event) -> None:
        self.link = link
        self.target_component = target_component
        self.stop = stop
        self._acks: queue.Queue[tuple[int, int]] = queue.Queue()
        link.on("COMMAND_ACK", self._on_ack)

    def _on_ack(self, msg: MavMessage, t: float) -> None:
        cfg = self.link.config
        if (msg.get_srcSystem() == cfg.system_id and msg.get_srcComponent() == self.target_component
                and msg.target_system in (0, cfg.system_id) and msg.target_component in (0, cfg.component_id)):
            self._acks.put((int(msg.command), int(msg.result)))

    def send(self, command: int, params: list[float], timeout_s: float, retries: int) -> tuple[str, int]:
        """(outcome, attempts): outcome is a RESULT_NAMES value, ``result N`` for unknown codes, or 'no ack'."""
        m, cfg = self.link.mav, self.link.config
        while not self._acks.empty():  # stale acks of an earlier command
            self._acks.get_nowait()
        attempts = 0
        for confirmation in range(retries + 1):
            if self.stop.is_set() and confirmation > 0:
                break
            attempts += 1
            self.link.send(m.MAVLink_command_long_message(cfg.system_id, self.target_component, command,
                                                          confirmation, *params))
            deadline = time.monotonic() + timeout_s
            while (left := deadline - time.monotonic()) > 0:
                try:
                    cmd, result = self._acks.get(timeout=left)
                except queue.Empty:
                    break
                if cmd != command:
                    continue
                if result == m.MAV_RESULT_IN_PROGRESS:  # the autopilot is on it; wait on, no resend
                    deadline = time.monotonic() + timeout_s
                    continue
                return RESULT_NAMES.get(result, f"result {result}"), attempts
        return "no ack", attempts


class Sprayer(threading.Thread):
    """Runs spray jobs on its own thread so that waiting for ACKs never stalls processing.

    ``consider`` (processing thread) decides, stores the intent, queues the job; the thread
    commands on, waits the pulse, commands off, stores and reports the outcome."""

    def __init__(self, cfg: SprayConfig, link: Link, ledger: SprayLedger, report: Callable[[str, str], None],
                 stop: threading.Event, target_component: int = 1,
                 distance_now: Callable[[], float | None] = lambda: None) -> None:
        super().__init__(name="spray", daemon=True)
        self.cfg = cfg
        self.ledger = ledger
        self.report = report  # report(text, severity)
        self.distance_now = distance_now  # fresh forward distance (m) or None, checked again before "on"
        self.stop_event = stop
        self.sender = CommandSender(link, target_component, threading.Event())
        self._jobs: queue.Queue[tuple[str, str] | None] = queue.Queue()
        self.outcomes: dict[str, str] = {}

    def consider(self, tree_id: str, label: str, diag: TreeDiagnosis, distance_m: float | None) -> str:
        spray, why = decide(diag, distance_m, self.cfg)
        if not spray:
            if diag.confidence >= self.cfg.threshold_cm:
                self.report(clip_statustext(f"tree {label} no spray: {why}"), "notice")
            return f"no spray: {why}"
        command, _ = actuator_params(self.cfg, True)
        if not self.ledger.record_intent(tree_id, diag.confidence, distance_m, command):
            log.info("tree %s already has a spray record; not commanding again", tree_id)
            return "already sprayed"
        self._jobs.put((tree_id, label))
        return "queued"

    def run(self) -> None:
        while True:
            try:
                job = self._jobs.get(timeout=0.1)
            except queue.Empty:
                if self.stop_event.is_set():
                    return
                continue
            if job is None:
                return
            self._spray(*job)

    def _spray(self, tree_id: str, label: str) -> None:
        cfg = self.cfg
        distance = self.distance_now()
        if distance is None or distance > cfg.max_range_m:  # the drone moved on while the job waited
            why = "no fresh distance" if distance is None else f"out of range {distance:.1f}m"
            self.ledger.record_outcome(tree_id, "skipped", why, 0)
            self.outcomes[tree_id] = "skipped"
            self.report(clip_statustext(f"tree {label} no spray: {why}"), "notice")
            return
        cmd_on, p_on = actuator_params(cfg, True)
        on, tries_on = self.sender.send(cmd_on, p_on, cfg.ack_timeout_s, cfg.retries)
        time.sleep(cfg.pulse_s)  # the paint pulse; finishing it beats leaving the valve open
        cmd_off, p_off = actuator_params(cfg, False)
        off, tries_off = self.sender.send(cmd_off, p_off, cfg.ack_timeout_s, cfg.retries)
        if on == "accepted" and off == "accepted":
            outcome, text, sev = "sprayed", f"tree {label} SPRAYED (on: try {tries_on})", "warning"
        elif on == "accepted":
            outcome, text, sev = "sprayed, off failed", f"tree {label} sprayed, OFF {off}", "error"
        else:
            outcome, text, sev = "failed", f"tree {label} spray FAILED: {on}", "error"
        self.ledger.record_outcome(tree_id, outcome, f"on: {on} ({tries_on}), off: {off} ({tries_off})",
                                   tries_on + tries_off)
        self.outcomes[tree_id] = outcome
        self.report(clip_statustext(text), sev)
        log.info("tree %s spray %s: on %s after %d, off %s after %d", tree_id, outcome, on, tries_on, off, tries_off)

    def finish(self, timeout_s: float = 10.0) -> None:
        """Let queued jobs finish (SIGTERM), then end the thread."""
        self._jobs.put(None)
        self.join(timeout_s)
