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

import dataclasses
import logging
import math
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

from runtime.edges.link.connection import Link, MavMessage, mavutil
from runtime.edges.link.report import clip_statustext
from runtime.edges.store import Store
from runtime.edges.valve import ValveGuard, ValveLedger, close_left_open, utc_now
from runtime.records import Pose, TreeDiagnosis

log = logging.getLogger(__name__)

# outcomes after which no valve command was sent: a later pass over the tree may spray it
RETRYABLE = ("tree left", "skipped")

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
    pulse_s: float = field(default=0.5, metadata={"above": 0.0, "max": 10.0})  # a 0 s pulse paints nothing
    ack_timeout_s: float = field(default=1.0, metadata={"min": 0.05, "max": 10.0})
    retries: int = field(default=3, metadata={"min": 0, "max": 10})
    # the valve is never open longer than this, whatever the spray thread does (runtime/edges/valve.py)
    max_on_s: float = field(default=2.0, metadata={"min": 0.1, "max": 30.0})
    # a spray goes only to the tree in front: the drone within this of where the tree was seen
    max_drift_m: float = field(default=0.5, metadata={"min": 0.05, "max": 10.0})

    def __post_init__(self) -> None:
        if not self.max_on_s > self.pulse_s:
            raise ValueError(f"spray.max_on_s ({self.max_on_s}) must be longer than spray.pulse_s ({self.pulse_s})")
        if self.actuator == "servo" and self.pwm_on_us == self.pwm_off_us:
            raise ValueError(f"spray.pwm_on_us and spray.pwm_off_us are both {self.pwm_on_us}: "
                             "the servo would never move")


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


class SprayLedger:
    """Intent and outcome per (run, tree), in table ``spray`` of the result store (same SQLite file,
    same connection and lock, each write committed before it returns)."""

    SCHEMA = """CREATE TABLE IF NOT EXISTS spray (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, intent_utc TEXT NOT NULL, cm REAL, distance_m REAL,
        command INTEGER, outcome TEXT, detail TEXT, attempts INTEGER, done_utc TEXT, valve TEXT, valve_utc TEXT,
        PRIMARY KEY (run_key, tree_id))"""

    def __init__(self, store: Store, run_key: str) -> None:
        self.store = store
        self.run_key = run_key
        store.ensure_table(self.SCHEMA)
        self.valve = ValveLedger(store)

    def record_intent(self, tree_id: str, cm: float, distance_m: float | None, command: int) -> bool:
        """True if this is the first intent for ``tree_id`` (then, and only then, spray), or if
        the tree's earlier intent ended without a valve command (``RETRYABLE``: a later pass)."""
        with self.store.transaction() as c:
            retryable = ",".join("?" * len(RETRYABLE))
            c.execute(f"DELETE FROM spray WHERE run_key=? AND tree_id=? AND outcome IN ({retryable}) AND valve IS NULL",
                      (self.run_key, tree_id, *RETRYABLE))
            cur = c.execute("INSERT OR IGNORE INTO spray (run_key, tree_id, intent_utc, cm, distance_m, command) "
                            "VALUES (?,?,?,?,?,?)", (self.run_key, tree_id, utc_now(), cm, distance_m, command))
            return cur.rowcount == 1

    def record_outcome(self, tree_id: str, outcome: str, detail: str, attempts: int,
                       run_key: str | None = None) -> None:
        """The outcome of ``tree_id``'s intent in ``run_key`` (default: the run in force)."""
        with self.store.transaction() as c:
            c.execute("UPDATE spray SET outcome=?, detail=?, attempts=?, done_utc=? WHERE run_key=? AND tree_id=?",
                      (outcome, detail, attempts, utc_now(), self.run_key if run_key is None else run_key, tree_id))

    def close_interrupted(self) -> list[str]:
        """Intents left without outcome by a crash: closed as 'interrupted' (never resent)."""
        with self.store.transaction() as c:
            rows = [r[0] for r in c.execute("SELECT tree_id FROM spray WHERE run_key=? AND outcome IS NULL",
                                            (self.run_key,))]
            c.execute("UPDATE spray SET outcome='interrupted', detail='service restarted', done_utc=? "
                      "WHERE run_key=? AND outcome IS NULL", (utc_now(), self.run_key))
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


@dataclass(frozen=True)
class SprayTarget:
    """The tree a verdict is for, as the drone saw it: its mission item (None if unknown) and the
    vehicle pose of its last frame (None without position telemetry)."""

    tree_id: str
    label: str
    mission_seq: int | None = None
    pose: Pose | None = None
    run_key: str | None = None  # the run its intent was recorded in (set by Sprayer.consider)


@dataclass(frozen=True)
class SprayView:
    """What is in front of the nozzle now: the current mission item, a fresh forward distance (m)
    and a fresh vehicle pose, each None when unknown or stale."""

    mission_seq: int | None = None
    distance_m: float | None = None
    pose: Pose | None = None


def tree_in_front(target: SprayTarget, view: SprayView, cfg: SprayConfig) -> str | None:
    """None if ``target`` is still the tree in front of the nozzle, else why not — pure. The same
    mission item (when both are known), a fresh distance within ``max_range_m``, and the drone
    within ``max_drift_m`` of where it saw the tree (when that is known)."""
    if target.mission_seq is not None and view.mission_seq is not None and view.mission_seq != target.mission_seq:
        return f"tree left (mission item {view.mission_seq})"
    if view.distance_m is None:
        return "no fresh distance"
    if view.distance_m > cfg.max_range_m:
        return f"out of range {view.distance_m:.1f}m"
    if target.pose is not None:
        if view.pose is None:
            return "tree left (no fresh position)"
        drift = math.hypot(view.pose.north_m - target.pose.north_m, view.pose.east_m - target.pose.east_m)
        if not drift <= cfg.max_drift_m:
            return f"tree left (moved {drift:.1f}m)"
    return None


class Sprayer(threading.Thread):
    """Runs spray jobs on its own thread so that waiting for ACKs never stalls processing.

    ``consider`` (processing thread) decides, stores the intent, queues the job; the thread checks
    that the tree is still the one in front (``tree_in_front``), commits the valve state, commands
    on, waits the pulse and commands off in a ``finally``, then stores and reports the outcome.
    ``ValveGuard`` closes the valve on its own past ``max_on_s``; ``close_left_open`` at start-up
    and ``ensure_closed`` at shutdown close what an earlier exit may have left open."""

    def __init__(self, cfg: SprayConfig, link: Link, ledger: SprayLedger, report: Callable[[str, str], None],
                 stop: threading.Event, target_component: int = 1,
                 view_now: Callable[[], SprayView] = SprayView) -> None:
        super().__init__(name="spray", daemon=True)
        self.cfg = cfg
        self.link = link
        self.ledger = ledger
        self.report = report  # report(text, severity)
        self.view_now = view_now  # what is in front of the nozzle, checked again right before "on"
        self.stop_event = stop
        self.target_component = target_component
        self.sender = CommandSender(link, target_component, threading.Event())
        self._send_lock = threading.Lock()
        self.guard = ValveGuard(cfg.max_on_s, self._off_now, report, stop)
        self._jobs: queue.Queue[SprayTarget | None] = queue.Queue()
        self.outcomes: dict[str, str] = {}

    def start(self) -> None:
        self.guard.start()
        super().start()

    def consider(self, target: SprayTarget, diag: TreeDiagnosis, distance_m: float | None) -> str:
        spray, why = decide(diag, distance_m, self.cfg)
        if not spray:
            if diag.confidence >= self.cfg.threshold_cm:
                self.report(clip_statustext(f"tree {target.label} no spray: {why}"), "notice")
            return f"no spray: {why}"
        command, _ = actuator_params(self.cfg, True)
        if not self.ledger.record_intent(target.tree_id, diag.confidence, distance_m, command):
            log.info("tree %s already has a spray record; not commanding again", target.tree_id)
            return "already sprayed"
        self._jobs.put(dataclasses.replace(target, run_key=self.ledger.run_key))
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
            try:
                self._spray(job)
            except Exception:  # the valve is closed by _spray's finally; the next tree still gets its job
                log.exception("tree %s: spray job failed", job.tree_id)
                self.outcomes[job.tree_id] = "failed"

    def _command(self, on: bool) -> tuple[str, int]:
        cmd, params = actuator_params(self.cfg, on)
        with self._send_lock:
            return self.sender.send(cmd, params, self.cfg.ack_timeout_s, self.cfg.retries)

    def _off_now(self) -> None:
        """OFF once, without waiting for its ACK (the guard's path: it must not block)."""
        cmd, params = actuator_params(self.cfg, False)
        cfg = self.link.config
        self.link.send(self.link.mav.MAVLink_command_long_message(cfg.system_id, self.target_component, cmd, 0,
                                                                  *params))

    def _spray(self, target: SprayTarget) -> None:
        cfg, tree_id, label = self.cfg, target.tree_id, target.label
        run_key = self.ledger.run_key if target.run_key is None else target.run_key
        # a new mission renumbers its items: the nozzle check against the old tree's item means nothing
        why = (f"the mission changed before the spray (run {run_key} ended)" if run_key != self.ledger.run_key
               else tree_in_front(target, self.view_now(), cfg))
        if why is not None:  # the drone moved on while the verdict was made or the job waited
            outcome = "tree left" if why.startswith("tree left") else "skipped"
            self.ledger.record_outcome(tree_id, outcome, why, 0, run_key)
            self.outcomes[tree_id] = outcome
            self.report(clip_statustext(f"tree {label} not sprayed: {why}"), "notice")
            return
        self.ledger.valve.set(run_key, tree_id, "opening")  # durable before the first byte of ON
        self.guard.opened()
        on, tries_on, off, tries_off = "not sent", 0, "not sent", 0
        try:
            on, tries_on = self._command(True)
            if on == "accepted":
                self.ledger.valve.set(run_key, tree_id, "open")
                log.info("tree %s: valve open", tree_id)
            time.sleep(cfg.pulse_s)  # the paint pulse; finishing it beats leaving the valve open
        finally:  # OFF even when ON got no ACK: the ON may have arrived and only its ACK been lost
            off, tries_off = self._command(False)
            if off == "accepted":
                self.guard.closed()
            self.ledger.valve.set(run_key, tree_id, "closed" if off == "accepted" else "close failed")
        if on == "accepted" and off == "accepted":
            outcome, text, sev = "sprayed", f"tree {label} SPRAYED (on: try {tries_on})", "warning"
        elif on == "accepted":
            outcome, text, sev = "sprayed, off failed", f"tree {label} sprayed, OFF {off}", "error"
        else:
            outcome, text, sev = "failed", f"tree {label} spray FAILED: {on}", "error"
        self.ledger.record_outcome(tree_id, outcome, f"on: {on} ({tries_on}), off: {off} ({tries_off})",
                                   tries_on + tries_off, run_key)
        self.outcomes[tree_id] = outcome
        self.report(clip_statustext(text), sev)
        log.info("tree %s spray %s: on %s after %d, off %s after %d", tree_id, outcome, on, tries_on, off, tries_off)

    def close_left_open(self) -> list[tuple[str, str, str]]:
        """At start-up, before READY: OFF for any valve an earlier exit may have left open. If that
        OFF is not acknowledged, the guard keeps sending OFF every ``max_on_s`` until one is."""
        done = close_left_open(self.ledger.valve, lambda: self._command(False)[0],
                               lambda text, sev: self.report(clip_statustext(text), sev))
        if any(outcome != "accepted" for _, _, outcome in done):
            self.guard.opened()
        return done

    def ensure_closed(self) -> None:
        """At shutdown, after ``finish``: OFF if the valve may still be open (e.g. a job cut off)."""
        if self.guard.may_be_open:
            off, _ = self._command(False)
            if off == "accepted":
                self.guard.closed()
            log.warning("shutdown with the valve possibly open: OFF %s", off)

    def finish(self, timeout_s: float = 10.0) -> None:
        """Let queued jobs finish (SIGTERM), then end the thread and close the valve if needed."""
        if self.is_alive():
            self._jobs.put(None)
            self.join(timeout_s)
        self.ensure_closed()
