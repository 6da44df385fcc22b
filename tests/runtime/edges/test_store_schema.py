"""Store schema version 2: the diagnoses' true-density columns, and a version-1 file upgraded in
place (a real SQLite file written with version 1's schema, as barkscan wrote it before)."""

from __future__ import annotations

import dataclasses
import sqlite3

import pytest

from runtime.edges.store import SCHEMA_VERSION, Store
from runtime.errors import StoreError
from runtime.records import Pose, TreeDiagnosis

V1_SCHEMA = (
    "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    """CREATE TABLE frames (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, frame_id TEXT NOT NULL,
        capture_time_s REAL NOT NULL, usable INTEGER NOT NULL, reason TEXT,
        distance_m REAL, trunk_width_px REAL NOT NULL, trunk_height_px REAL NOT NULL,
        area_m2 REAL NOT NULL, n_holes INTEGER NOT NULL, hpa_per_m2 REAL, detector TEXT NOT NULL,
        holes_json TEXT NOT NULL, timings_json TEXT NOT NULL, pose_json TEXT, extra_json TEXT,
        recorded_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        PRIMARY KEY (run_key, tree_id, frame_id))""",
    """CREATE TABLE diagnoses (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, images INTEGER NOT NULL,
        frames_total INTEGER NOT NULL, holes_total INTEGER NOT NULL, area_m2 REAL NOT NULL,
        hpa_per_m2 REAL, p_healthy REAL NOT NULL, p_infested REAL NOT NULL, confidence REAL NOT NULL,
        state TEXT NOT NULL, classifier TEXT NOT NULL, detector TEXT NOT NULL, position_json TEXT,
        recorded_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        PRIMARY KEY (run_key, tree_id))""",
)


def _v1_store(path):
    con = sqlite3.connect(path)
    for stmt in V1_SCHEMA:
        con.execute(stmt)
    con.execute("INSERT INTO meta VALUES ('schema_version', '1')")
    con.execute("INSERT INTO diagnoses (run_key, tree_id, images, frames_total, holes_total, area_m2, hpa_per_m2, "
                "p_healthy, p_infested, confidence, state, classifier, detector, position_json) VALUES "
                "('morning', 'tree_03', 4, 4, 12, 1.5, 8.0, 1e-9, 0.02, 0.99, 'infested', 'poisson-gamma', "
                "'yolov7', '{\"north_m\": 1.0, \"east_m\": 2.0, \"down_m\": 0.0, \"roll_rad\": 0.0, "
                "\"pitch_rad\": 0.0, \"yaw_rad\": 0.0, \"lat_deg\": 49.0, \"lon_deg\": 14.0}')")
    con.commit()
    con.close()


def _diag(**kw):
    d = TreeDiagnosis("tree_04", 4, 4, 30, 2.0, 15.0, 1e-12, 0.03, 1.0, "infested", "poisson-gamma", "yolov7",
                      Pose(3.0, 4.0, -1.0, lat_deg=49.00001, lon_deg=14.00002, alt_m=312.5))
    return dataclasses.replace(d, **kw)


def test_a_version_1_store_is_upgraded_in_place_and_keeps_its_rows(tmp_path):
    path = tmp_path / "old.sqlite"
    _v1_store(path)
    with Store.open(path) as s:
        (old,) = s.diagnoses()
        assert (old.tree_id, old.holes_total, old.confidence, old.state) == ("tree_03", 12, 0.99, "infested")
        assert (old.density_est_per_m2, old.density_lo90_per_m2, old.density_hi90_per_m2) == (None, None, None)
        assert old.position is not None and old.position.alt_m is None  # a version-1 pose had no altitude key
        s.record_diagnosis(_diag(density_est_per_m2=41.0, density_lo90_per_m2=9.5, density_hi90_per_m2=230.0),
                           "afternoon")
    con = sqlite3.connect(path)
    assert con.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone() == (str(SCHEMA_VERSION),)
    cols = [r[1] for r in con.execute("PRAGMA table_info(diagnoses)")]
    assert cols[-3:] == ["density_est_per_m2", "density_lo90_per_m2", "density_hi90_per_m2"]
    con.close()
    with Store.open(path) as s:  # opening the upgraded file again changes nothing
        by_key = {d.tree_id: d for d in s.diagnoses()}
    new = by_key["tree_04"]
    assert (new.density_est_per_m2, new.density_lo90_per_m2, new.density_hi90_per_m2) == (41.0, 9.5, 230.0)
    assert new.position == _diag().position and new.position.alt_m == 312.5
    assert by_key["tree_03"].density_est_per_m2 is None


def test_a_new_store_has_version_2_and_a_newer_one_is_refused(tmp_path):
    path = tmp_path / "s.sqlite"
    with Store.open(path) as s:
        s.record_diagnosis(_diag())
        assert s.diagnoses() == [_diag()]
    assert SCHEMA_VERSION == 2
    con = sqlite3.connect(path)
    con.execute("UPDATE meta SET value = '3' WHERE key = 'schema_version'")
    con.commit()
    con.close()
    with pytest.raises(StoreError, match="schema version 3 is newer than this barkscan"):
        Store.open(path)
