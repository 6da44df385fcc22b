"""Missions as records: one run key per mission, in table ``missions`` of the store file.

``missions (run_key TEXT PRIMARY KEY, started_utc TEXT NOT NULL, mission_id INTEGER, reason TEXT
NOT NULL, items INTEGER)``: a row per run. ``reason`` says what started it: ``upload`` (the
autopilot's mission changed: MISSION_CURRENT.mission_id, or a MISSION_ACK accepting an upload),
``operator`` (MAV_CMD_USER_1 to the onboard computer, see ``runtime.edges.link.missions``),
``boot`` (the first start on an empty store) or ``config`` (``service.run_key`` fixes the key).
``mission_id`` is the autopilot's mission checksum where it sends one (ArduPilot 4.5+, PX4), else
NULL; ``items`` the mission's item count (MISSION_CURRENT.total) once known.

The run in force is the newest row that the config did not fix: a restart continues it, so a
mission flown across a reboot of the companion stays one run. Run keys read
``YYYYMMDD-HHMMSS-<mission_id as 8 hex digits>`` (UTC; without the id part when there is none;
``-2``, ``-3``... if one second saw two). Readers of a store without this table take each
run_key for one mission.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import UTC, datetime
from typing import TYPE_CHECKING, Literal

if TYPE_CHECKING:
    from runtime.edges.store import Store

Reason = Literal["upload", "operator", "boot", "config"]
MISSION_ID_MAX = 0xFFFFFFFF


@dataclass(frozen=True)
class Mission:
    run_key: str
    started_utc: str
    mission_id: int | None
    reason: str
    items: int | None


def run_key_for(now: datetime, mission_id: int | None) -> str:
    """``YYYYMMDD-HHMMSS`` (UTC) and, when the autopilot gave one, ``-<mission_id:08x>``."""
    stamp = now.astimezone(UTC).strftime("%Y%m%d-%H%M%S")
    return stamp if mission_id is None else f"{stamp}-{mission_id:08x}"


class MissionLedger:
    SCHEMA = """CREATE TABLE IF NOT EXISTS missions (
        run_key TEXT PRIMARY KEY, started_utc TEXT NOT NULL, mission_id INTEGER, reason TEXT NOT NULL,
        items INTEGER)"""

    def __init__(self, store: Store) -> None:
        self.store = store
        store.ensure_table(self.SCHEMA)

    def _rows(self, where: str = "", args: tuple = ()) -> list[Mission]:
        with self.store.lock:
            rows = self.store.connection.execute(
                f"SELECT run_key, started_utc, mission_id, reason, items FROM missions {where}", args).fetchall()
        return [Mission(*row) for row in rows]

    def all(self) -> list[Mission]:
        return self._rows("ORDER BY rowid")

    def get(self, run_key: str) -> Mission | None:
        rows = self._rows("WHERE run_key=?", (run_key,))
        return rows[0] if rows else None

    def current(self) -> Mission | None:
        """The run in force: the newest row not fixed by the config (None on a new store)."""
        rows = self._rows("WHERE reason != 'config' ORDER BY rowid DESC LIMIT 1")
        return rows[0] if rows else None

    def start(self, reason: Reason, mission_id: int | None = None, items: int | None = None,
              now: datetime | None = None) -> Mission:
        """A new run, stored before it is used; its key is unique in the table."""
        now = now or datetime.now(UTC)
        base = run_key_for(now, mission_id)
        started = now.astimezone(UTC).isoformat(timespec="seconds")
        with self.store.transaction() as c:
            key, n = base, 1
            while c.execute("SELECT 1 FROM missions WHERE run_key=?", (key,)).fetchone():
                n += 1
                key = f"{base}-{n}"
            c.execute("INSERT INTO missions (run_key, started_utc, mission_id, reason, items) VALUES (?,?,?,?,?)",
                      (key, started, mission_id, reason, items))
        return Mission(key, started, mission_id, reason, items)

    def fixed(self, run_key: str) -> Mission:
        """The row of a run key the config fixes (made on its first use)."""
        with self.store.transaction() as c:
            c.execute("INSERT OR IGNORE INTO missions (run_key, started_utc, mission_id, reason, items) "
                      "VALUES (?,?,NULL,'config',NULL)", (run_key, datetime.now(UTC).isoformat(timespec="seconds")))
        found = self.get(run_key)
        assert found is not None
        return found

    def update(self, run_key: str, mission_id: int | None = None, items: int | None = None) -> None:
        """Fill in what became known of a run's mission (a NULL stays NULL when not given)."""
        with self.store.transaction() as c:
            c.execute("UPDATE missions SET mission_id=COALESCE(?, mission_id), items=COALESCE(?, items) "
                      "WHERE run_key=?", (mission_id, items, run_key))
