"""The paint valve fails safe: its state is durable, and every path ends with it closed.

* **Durable state.** Each spray row of the ledger (table ``spray``) carries ``valve``: ``opening``
  is committed *before* the first byte of ON is sent, ``open`` once ON is acknowledged, ``closed``
  once OFF is acknowledged, ``close failed`` when OFF got no acknowledgement. A row in ``opening``,
  ``open`` or ``close failed`` is a valve that may be open.
* **Closed at start-up.** Before the service reports READY, ``close_left_open`` sends OFF (with
  ACK and retries) for every row that may have left a valve open, in any run, and reports the
  result; ``barkscan valve-off`` does the same from systemd's ``ExecStopPost``, after any exit of
  the service (SIGKILL and the watchdog included).
* **A maximum on-time apart from the pulse.** ``ValveGuard`` is its own thread: when the valve has
  been open longer than ``spray.max_on_s`` it sends OFF itself, again every ``max_on_s``, until
  the spray thread records it closed.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from datetime import UTC, datetime
from typing import Literal

from runtime.edges.store import Store

log = logging.getLogger(__name__)

ValveState = Literal["opening", "open", "closed", "close failed"]
MAY_BE_OPEN: tuple[ValveState, ...] = ("opening", "open", "close failed")


def utc_now() -> str:
    return datetime.now(UTC).isoformat(timespec="milliseconds")


class ValveLedger:
    """The ``valve`` column of the spray ledger (added to stores written before it existed)."""

    def __init__(self, store: Store) -> None:
        self.store = store
        with store.transaction() as c:
            names = {row[1] for row in c.execute("PRAGMA table_info(spray)")}
            if names and "valve" not in names:
                c.execute("ALTER TABLE spray ADD COLUMN valve TEXT")
                c.execute("ALTER TABLE spray ADD COLUMN valve_utc TEXT")

    def set(self, run_key: str, tree_id: str, state: ValveState) -> None:
        """Commit ``state`` for the tree's spray row before returning (the caller acts after)."""
        with self.store.transaction() as c:
            c.execute("UPDATE spray SET valve=?, valve_utc=? WHERE run_key=? AND tree_id=?",
                      (state, utc_now(), run_key, tree_id))

    def may_be_open(self) -> list[tuple[str, str]]:
        """(run_key, tree_id) of every row whose valve may be open, in any run, oldest first."""
        marks = ",".join("?" * len(MAY_BE_OPEN))
        with self.store.lock:
            return [(r[0], r[1]) for r in self.store.connection.execute(
                f"SELECT run_key, tree_id FROM spray WHERE valve IN ({marks}) ORDER BY intent_utc", MAY_BE_OPEN)]


def close_left_open(ledger: ValveLedger, send_off: Callable[[], str],
                    report: Callable[[str, str], None]) -> list[tuple[str, str, str]]:
    """Send OFF (``send_off() -> outcome``, 'accepted' when acknowledged) if any valve may be open,
    mark those rows closed (or ``close failed``) and report the result; returns (run, tree, outcome)."""
    left = ledger.may_be_open()
    if not left:
        return []
    outcome = send_off()
    state: ValveState = "closed" if outcome == "accepted" else "close failed"
    done = []
    for run_key, tree_id in left:
        ledger.set(run_key, tree_id, state)
        done.append((run_key, tree_id, outcome))
        log.warning("valve of tree %s (run %s) may have been left open: OFF %s", tree_id, run_key, outcome)
    trees = ",".join(t for _, t in left)
    if outcome == "accepted":
        report(f"valve closed at start (tree {trees})", "warning")
    else:
        report(f"VALVE OFF {outcome.upper()} (tree {trees})", "critical")
    return done


class ValveGuard(threading.Thread):
    """Enforces ``max_on_s`` apart from the spray thread: ``opened()`` starts the clock,
    ``closed()`` stops it; past ``max_on_s`` the guard sends OFF (``send_off_now``, no ACK wait)
    and repeats every ``max_on_s`` until ``closed()``."""

    def __init__(self, max_on_s: float, send_off_now: Callable[[], None], report: Callable[[str, str], None],
                 stop: threading.Event, poll_s: float = 0.02) -> None:
        super().__init__(name="valve-guard", daemon=True)
        self.max_on_s = max_on_s
        self.send_off_now = send_off_now
        self.report = report
        self.stop = stop
        self.poll_s = poll_s
        self._lock = threading.Lock()
        self._since: float | None = None
        self.forced = 0  # OFF commands the guard had to send

    def opened(self) -> None:
        with self._lock:
            self._since = time.monotonic()

    def closed(self) -> None:
        with self._lock:
            self._since = None

    @property
    def may_be_open(self) -> bool:
        with self._lock:
            return self._since is not None

    def check(self, now: float) -> bool:
        """One look at the clock; True when OFF was sent."""
        with self._lock:
            overdue = self._since is not None and now - self._since > self.max_on_s
            if overdue:
                self._since = now  # the next forced OFF one max_on_s later
        if overdue:
            self.forced += 1
            log.error("valve open longer than %.2f s: OFF sent by the guard", self.max_on_s)
            try:
                self.send_off_now()
            except Exception:  # the guard must outlive a failing link; the next look tries again
                log.exception("valve guard: OFF could not be sent")
            self.report("valve open too long: OFF forced", "critical")
        return overdue

    def run(self) -> None:
        while not self.stop.wait(self.poll_s):
            self.check(time.monotonic())
        self.check(time.monotonic() + self.max_on_s + 1.0)  # stopping: never leave it open
