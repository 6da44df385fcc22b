"""The result store: every frame result and tree diagnosis in one SQLite file (WAL).

* **Committed before reported**: ``record_frame`` / ``record_diagnosis`` commit before they
  return; a caller reports (prints, sends over MAVLink) only after that.
* **Idempotent**: rows have natural keys, (run_key, tree_id, frame_id) for frames and
  (run_key, tree_id) for diagnoses, written with UPSERT; processing the same input twice
  replaces rows, never adds. ``run_key`` names the campaign/flight (and config) a result
  belongs to.
* **Other tables in the same file** (e.g. the service's spray commands): ``store.ensure_table(
  "CREATE TABLE IF NOT EXISTS spray (...)")`` creates it once (statement must be CREATE TABLE or
  CREATE INDEX); then use ``store.connection`` (or ``store.transaction()`` for a locked,
  committed block). The connection is shared between threads under ``store.lock``.

A missing folder is created; a file that is not an SQLite database, or that cannot be written,
is a StoreError naming the file.

Schema versions: 2 adds the diagnoses' estimated true density and its 90 % interval
(``density_est_per_m2``, ``density_lo90_per_m2``, ``density_hi90_per_m2``); a version-1 file is
upgraded in place when opened (the columns added, empty for its trees: read back as None). A file
of a newer version than this barkscan's is refused.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import logging
import os
import re
import sqlite3
import threading
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from runtime.errors import StoreError
from runtime.records import ExposureStats, FrameResult, Holes, Pose, StageTimings, TreeDiagnosis

log = logging.getLogger(__name__)

SERVICE_STORE = Path("out/barkscan.sqlite")  # the onboard service's store when store.path is not set

SCHEMA_VERSION = 2


@dataclass(frozen=True)
class StoreConfig:
    path: Path | None = None  # None = REPORT_DIR/barkscan.sqlite for `diagnose`, out/barkscan.sqlite onboard
    busy_timeout_s: float = field(default=10.0, metadata={"min": 0.0, "max": 3600.0})  # wait on a locked database


_SCHEMA = (
    """CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)""",
    """CREATE TABLE IF NOT EXISTS frames (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, frame_id TEXT NOT NULL,
        capture_time_s REAL NOT NULL, usable INTEGER NOT NULL, reason TEXT,
        distance_m REAL, trunk_width_px REAL NOT NULL, trunk_height_px REAL NOT NULL,
        area_m2 REAL NOT NULL, n_holes INTEGER NOT NULL, hpa_per_m2 REAL, detector TEXT NOT NULL,
        holes_json TEXT NOT NULL, timings_json TEXT NOT NULL, pose_json TEXT, extra_json TEXT,
        recorded_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        PRIMARY KEY (run_key, tree_id, frame_id))""",
    """CREATE TABLE IF NOT EXISTS diagnoses (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, images INTEGER NOT NULL,
        frames_total INTEGER NOT NULL, holes_total INTEGER NOT NULL, area_m2 REAL NOT NULL,
        hpa_per_m2 REAL, p_healthy REAL NOT NULL, p_infested REAL NOT NULL, confidence REAL NOT NULL,
        state TEXT NOT NULL, classifier TEXT NOT NULL, detector TEXT NOT NULL, position_json TEXT,
        density_est_per_m2 REAL, density_lo90_per_m2 REAL, density_hi90_per_m2 REAL,
        recorded_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        PRIMARY KEY (run_key, tree_id))""",
)

_FRAME_COLS = ("run_key", "tree_id", "frame_id", "capture_time_s", "usable", "reason", "distance_m",
               "trunk_width_px", "trunk_height_px", "area_m2", "n_holes", "hpa_per_m2", "detector",
               "holes_json", "timings_json", "pose_json", "extra_json")
_DIAG_COLS = ("run_key", "tree_id", "images", "frames_total", "holes_total", "area_m2", "hpa_per_m2",
              "p_healthy", "p_infested", "confidence", "state", "classifier", "detector", "position_json",
              "density_est_per_m2", "density_lo90_per_m2", "density_hi90_per_m2")
# columns each schema version added, (table, column, SQL type): what an upgrade from the version before adds
_ADDED = {2: (("diagnoses", "density_est_per_m2", "REAL"), ("diagnoses", "density_lo90_per_m2", "REAL"),
              ("diagnoses", "density_hi90_per_m2", "REAL"))}


def _upsert(table: str, cols: tuple[str, ...], key: tuple[str, ...]) -> str:
    sets = ", ".join(f"{c}=excluded.{c}" for c in cols if c not in key)
    return (f"INSERT INTO {table} ({', '.join(cols)}) VALUES ({', '.join('?' * len(cols))}) "
            f"ON CONFLICT ({', '.join(key)}) DO UPDATE SET {sets}, "
            f"recorded_at=strftime('%Y-%m-%dT%H:%M:%fZ', 'now')")


_FRAME_SQL = _upsert("frames", _FRAME_COLS, ("run_key", "tree_id", "frame_id"))
_DIAG_SQL = _upsert("diagnoses", _DIAG_COLS, ("run_key", "tree_id"))


def _upgrade(c: sqlite3.Connection, version: int) -> None:
    """Add what the schema versions after ``version`` added (``_ADDED``), inside the caller's
    transaction, and record the new version."""
    for v in range(version + 1, SCHEMA_VERSION + 1):
        for table, column, kind in _ADDED.get(v, ()):
            have = {r[1] for r in c.execute(f"PRAGMA table_info({table})").fetchall()}
            if column not in have:
                c.execute(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")
    c.execute("UPDATE meta SET value = ? WHERE key = 'schema_version'", (str(SCHEMA_VERSION),))


def _pose_json(p: Pose | None) -> str | None:
    return None if p is None else json.dumps(dataclasses.asdict(p))


def _pose(text: str | None) -> Pose | None:
    if not text:
        return None
    d = json.loads(text)
    if d.get("velocity_ned_mps") is not None:  # JSON has no tuples
        d["velocity_ned_mps"] = tuple(d["velocity_ned_mps"])
    return Pose(**d)


def _bbox(v: list[int]) -> tuple[int, int, int, int]:
    x0, y0, x1, y1 = (int(c) for c in v)
    return x0, y0, x1, y1


class Store:
    """One SQLite file. Use ``Store.open(path)``; close with ``close()`` or as a context manager."""

    def __init__(self, path: str, conn: sqlite3.Connection):
        self.path = path
        self.connection = conn
        self.lock = threading.RLock()

    # ---------------------------------------------------------------- opening
    @classmethod
    def open(cls, path: str | os.PathLike, busy_timeout_s: float = 10.0) -> "Store":
        path = os.fspath(path)
        try:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            conn = sqlite3.connect(path, timeout=busy_timeout_s, isolation_level=None, check_same_thread=False)
        except (OSError, sqlite3.Error) as err:
            raise StoreError(f"{path}: cannot open the result store ({err})") from err
        store = cls(path, conn)
        try:
            mode = conn.execute("PRAGMA journal_mode=WAL").fetchone()[0]
            if str(mode).lower() != "wal":
                log.warning("%s: journal mode is %s, not WAL", path, mode)
            conn.execute("PRAGMA synchronous=NORMAL")
            conn.execute("PRAGMA foreign_keys=ON")
            with store.transaction() as c:
                for stmt in _SCHEMA:
                    c.execute(stmt)
                row = c.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
                if row is None:
                    c.execute("INSERT INTO meta (key, value) VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
                elif int(row[0]) > SCHEMA_VERSION:
                    raise StoreError(f"{path}: store schema version {row[0]} is newer than this barkscan "
                                     f"({SCHEMA_VERSION})")
                elif int(row[0]) < SCHEMA_VERSION:
                    _upgrade(c, int(row[0]))
                    log.info("%s: result store upgraded from schema version %s to %d", path, row[0], SCHEMA_VERSION)
            ok = conn.execute("PRAGMA quick_check").fetchone()[0]
            if ok != "ok":
                raise StoreError(f"{path}: result store is corrupt ({ok})")
        except sqlite3.DatabaseError as err:
            conn.close()
            raise StoreError(f"{path}: not a usable SQLite result store ({err})") from err
        except StoreError:
            conn.close()
            raise
        return store

    def close(self) -> None:
        with self.lock:
            self.connection.close()

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextlib.contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """A locked IMMEDIATE transaction, committed on exit (rolled back on an exception)."""
        with self.lock:
            c = self.connection
            try:
                c.execute("BEGIN IMMEDIATE")
                try:
                    yield c
                except BaseException:
                    c.execute("ROLLBACK")
                    raise
                c.execute("COMMIT")
            except sqlite3.Error as err:
                raise StoreError(f"{self.path}: store write failed ({err})") from err

    def ensure_table(self, sql: str) -> None:
        """Create another component's table (or index) in this file, once. ``sql`` must be a
        single CREATE TABLE / CREATE INDEX statement; IF NOT EXISTS is added when missing."""
        stmt = sql.strip().rstrip(";").strip()
        m = re.match(r"(?is)^(CREATE\s+(?:UNIQUE\s+)?(?:TABLE|INDEX))\s+(IF\s+NOT\s+EXISTS\s+)?(.*)$", stmt)
        if not m or ";" in stmt:
            raise StoreError(f"{self.path}: ensure_table takes one CREATE TABLE/INDEX statement, got {stmt[:40]!r}")
        stmt = f"{m.group(1)} IF NOT EXISTS {m.group(3)}"
        with self.transaction() as c:
            c.execute(stmt)

    # ---------------------------------------------------------------- frames
    def record_frame(self, run_key: str, r: FrameResult) -> None:
        holes = [[float(x), float(y), float(rad), float(s)]
                 for (x, y), rad, s in zip(r.holes.xy_px, r.holes.radius_px, r.holes.score)]
        bbox = r.trunk_bbox_xyxy
        exposure = r.exposure.as_dict() if r.exposure is not None else {}
        row = (run_key, r.tree_id, r.frame_id, float(r.capture_time_s), int(bool(r.usable)), r.reason,
               r.distance_m, float(r.trunk_width_px), float(r.trunk_height_px), float(r.area_m2), int(r.n_holes),
               r.hpa_per_m2, r.detector, json.dumps({"source": r.holes.source, "xyrs": holes}),
               json.dumps(r.timings.as_dict()), _pose_json(r.pose),
               json.dumps({"trunk_bbox_xyxy": list(bbox) if bbox else None, "exposure": exposure,
                           "exposure_s": r.exposure_s, "motion_smear_px": r.motion_smear_px}))
        with self.transaction() as c:
            c.execute(_FRAME_SQL, row)

    def frames(self, tree_id: str | None = None, run_key: str | None = None) -> list[FrameResult]:
        """Stored frame results, by capture time; all trees when ``tree_id`` is None."""
        sql = f"SELECT {', '.join(_FRAME_COLS)} FROM frames"
        where, args = [], []
        if tree_id is not None:
            where.append("tree_id = ?")
            args.append(tree_id)
        if run_key is not None:
            where.append("run_key = ?")
            args.append(run_key)
        if where:
            sql += " WHERE " + " AND ".join(where)
        sql += " ORDER BY run_key, tree_id, capture_time_s, frame_id"
        with self.lock:
            rows = self._query(sql, args)
        return [self._frame(dict(zip(_FRAME_COLS, row))) for row in rows]

    @staticmethod
    def _frame(d: dict) -> FrameResult:
        h = json.loads(d["holes_json"])
        xyrs = np.asarray(h["xyrs"], np.float32).reshape(-1, 4)
        holes = Holes(xyrs[:, :2].copy(), xyrs[:, 2].copy(), xyrs[:, 3].copy(), h.get("source", ""))
        extra = json.loads(d["extra_json"] or "{}")
        bbox = extra.get("trunk_bbox_xyxy")
        exposure = extra.get("exposure")  # {} or absent: never measured (or an older store)
        return FrameResult(
            frame_id=d["frame_id"], tree_id=d["tree_id"], capture_time_s=d["capture_time_s"],
            usable=bool(d["usable"]), reason=d["reason"], distance_m=d["distance_m"],
            trunk_width_px=d["trunk_width_px"], trunk_height_px=d["trunk_height_px"], area_m2=d["area_m2"],
            n_holes=d["n_holes"], hpa_per_m2=d["hpa_per_m2"], holes=holes, detector=d["detector"],
            timings=StageTimings.from_dict(json.loads(d["timings_json"])), pose=_pose(d["pose_json"]),
            trunk_bbox_xyxy=_bbox(bbox) if bbox else None,
            exposure=ExposureStats.from_dict(exposure) if exposure else None,
            exposure_s=extra.get("exposure_s"), motion_smear_px=extra.get("motion_smear_px"),  # absent: older store
        )

    def frame_keys(self, run_key: str) -> set[tuple[str, str]]:
        """(tree_id, frame_id) of every frame already stored for ``run_key`` (to resume a run)."""
        with self.lock:
            return {(t, f) for t, f in self._query("SELECT tree_id, frame_id FROM frames WHERE run_key = ?", [run_key])}

    # ---------------------------------------------------------------- diagnoses
    def record_diagnosis(self, d: TreeDiagnosis, run_key: str = "") -> None:
        row = (run_key, d.tree_id, d.images, d.frames_total, d.holes_total, float(d.area_m2), d.hpa_per_m2,
               float(d.p_healthy), float(d.p_infested), float(d.confidence), d.state, d.classifier, d.detector,
               _pose_json(d.position), d.density_est_per_m2, d.density_lo90_per_m2, d.density_hi90_per_m2)
        with self.transaction() as c:
            c.execute(_DIAG_SQL, row)

    def diagnoses(self, run_key: str | None = None) -> list[TreeDiagnosis]:
        sql = f"SELECT {', '.join(_DIAG_COLS)} FROM diagnoses"
        args: list = []
        if run_key is not None:
            sql += " WHERE run_key = ?"
            args.append(run_key)
        sql += " ORDER BY run_key, tree_id"
        with self.lock:
            rows = self._query(sql, args)
        out = []
        for row in rows:
            d = dict(zip(_DIAG_COLS, row))
            d.pop("run_key")
            d["position"] = _pose(d.pop("position_json"))
            out.append(TreeDiagnosis(**d))
        return out

    def _query(self, sql: str, args: Sequence[object]) -> list[tuple]:
        try:
            return self.connection.execute(sql, args).fetchall()
        except sqlite3.Error as err:
            raise StoreError(f"{self.path}: store read failed ({err})") from err
