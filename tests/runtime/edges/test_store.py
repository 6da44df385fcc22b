from __future__ import annotations

import dataclasses
import json
import sqlite3
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from runtime.edges.store import Store
from runtime.errors import StoreError
from runtime.records import ExposureStats, FrameResult, Holes, Pose, StageTimings, TreeDiagnosis


def _result(tree="t0", frame="f0", n=3, usable=True, t=0.0):
    holes = Holes.from_circles(np.array([[10.0 + i, 20.0, 2.5] for i in range(n)]), "mser")
    return FrameResult(frame, tree, t, usable, None if usable else "too dark", 1.2, 300.0, 600.0, 0.05,
                       n if usable else 0, n / 0.05 if usable else None, holes if usable else Holes.empty("mser"),
                       "mser", StageTimings(segment_ms=12.5, total_ms=20.0),
                       Pose(1.0, 2.0, -1.5, 0, 0, 0.3, 49.0, 14.0, velocity_ned_mps=(0.1, -0.2, 0.0),
                            yaw_rate_rps=0.05),
                       (10, 0, 310, 600),
                       ExposureStats(0.01, 120.5, 0.8, 0.021) if usable else None, 0.002, 1.25 if usable else None)


def _diag(tree="t0", cm=0.9, state="infested"):
    return TreeDiagnosis(tree, 4, 5, 30, 0.4, 75.0, 1e-5, 0.01, cm, state, "poisson-gamma", "mser",
                         Pose(1.0, 2.0, 0.0, lat_deg=49.0, lon_deg=14.0))


def test_roundtrip_wal_and_persistence(tmp_path):
    path = tmp_path / "sub" / "s.sqlite"
    with Store.open(path) as s:
        assert s.connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        s.record_frame("run", _result())
        s.record_frame("run", _result(frame="f1", usable=False, t=1.0))
        s.record_diagnosis(_diag(), "run")
    with Store.open(path) as s:  # a fresh connection sees what was committed
        frames = s.frames("t0")
        assert [f.frame_id for f in frames] == ["f0", "f1"]
        f0 = frames[0]
        assert (f0.n_holes, f0.area_m2, f0.pose, f0.trunk_bbox_xyxy) == (3, 0.05, _result().pose, (10, 0, 310, 600))
        assert (f0.timings, f0.hpa_per_m2, f0.distance_m) == (_result().timings, 60.0, 1.2)
        assert (f0.exposure, frames[1].exposure) == (_result().exposure, None)
        assert (f0.exposure_s, f0.motion_smear_px, frames[1].motion_smear_px) == (0.002, 1.25, None)
        np.testing.assert_allclose(f0.holes.circles, _result().holes.circles)
        assert frames[1].reason == "too dark" and not frames[1].usable
        assert s.diagnoses() == [_diag()]
        assert s.frame_keys("run") == {("t0", "f0"), ("t0", "f1")}


def test_typed_records_roundtrip_under_the_same_json_keys(tmp_path):
    """Timings and exposure are stored as JSON under the keys of the stores written before they were
    records (stage names; the measures' names, rounded), and read back equal to the records."""
    timings = StageTimings(debayer_ms=1.25, segment_ms=30.5, quality_ms=2.0, holes_ms=41.125, total_ms=75.0)
    exposure = ExposureStats(0.0123456, 101.236, 0.734567, 0.0234567)
    r = dataclasses.replace(_result(), timings=timings, exposure=exposure)
    with Store.open(tmp_path / "s.sqlite") as s:
        s.record_frame("run", r)
        t_json, extra = s.connection.execute("SELECT timings_json, extra_json FROM frames").fetchone()
        (back,) = s.frames()
    assert json.loads(t_json) == {"debayer": 1.25, "segment": 30.5, "quality": 2.0, "holes": 41.125, "total": 75.0}
    assert json.loads(extra)["exposure"] == {"clipped_fraction": 0.01235, "mean_level": 101.24, "sharpness": 0.7346,
                                             "shadow_fraction": 0.02346, "hole_cnr": 0.0}
    assert back.timings == timings and back.exposure == exposure.rounded()
    assert back.exposure.rounded() == back.exposure  # what the pipeline carries is already at that precision


def test_rows_of_an_older_store_still_load(tmp_path):
    """A row as older barkscan wrote it: stages that did not run are absent from the timings, the
    exposure is an empty dict (never measured) or lacks the shadow measure."""
    path = tmp_path / "s.sqlite"
    with Store.open(path) as s:
        s.record_frame("run", _result())
        s.record_frame("run", _result(frame="f1", t=1.0))
        with s.transaction() as c:
            c.execute("UPDATE frames SET timings_json=?, extra_json=? WHERE frame_id='f0'",
                      ('{"debayer": 1.5, "total": 3.0}', '{"trunk_bbox_xyxy": null, "exposure": {}}'))
            c.execute("UPDATE frames SET extra_json=? WHERE frame_id='f1'",
                      ('{"exposure": {"clipped_fraction": 0.1, "mean_level": 90.0, "sharpness": 0.6}}',))
    with Store.open(path) as s:
        f0, f1 = s.frames()
    assert f0.timings == StageTimings(debayer_ms=1.5, total_ms=3.0) and f0.timings.segment_ms is None
    assert (f0.exposure, f0.trunk_bbox_xyxy) == (None, None)
    assert f1.exposure == ExposureStats(0.1, 90.0, 0.6, 0.0) and f1.trunk_bbox_xyxy is None


def test_recording_twice_duplicates_nothing(tmp_path):
    with Store.open(tmp_path / "s.sqlite") as s:
        for _ in range(3):
            s.record_frame("run", _result())
            s.record_diagnosis(_diag(), "run")
        s.record_diagnosis(_diag(cm=0.1, state="healthy"), "run")  # a re-run replaces
        assert s.connection.execute("SELECT COUNT(*) FROM frames").fetchone()[0] == 1
        assert [d.state for d in s.diagnoses()] == ["healthy"]
        s.record_frame("other-run", _result())  # another campaign is another row
        assert len(s.frames("t0")) == 2 and len(s.frames("t0", run_key="run")) == 1


def test_committed_before_return_is_visible_to_another_connection(tmp_path):
    path = tmp_path / "s.sqlite"
    with Store.open(path) as s:
        s.record_frame("run", _result())
        other = sqlite3.connect(path)
        assert other.execute("SELECT n_holes FROM frames").fetchall() == [(3,)]
        other.close()


def test_corrupt_and_unwritable_store_are_store_errors(tmp_path):
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(b"this is not a database" * 100)
    with pytest.raises(StoreError, match="bad.sqlite.*not a usable SQLite"):
        Store.open(bad)
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(StoreError, match="cannot open"):
        Store.open(blocker / "s.sqlite")  # parent is a file


def test_ensure_table_for_other_components(tmp_path):
    with Store.open(tmp_path / "s.sqlite") as s:
        sql = "CREATE TABLE spray (tree_id TEXT PRIMARY KEY, sent_at REAL)"
        s.ensure_table(sql)
        s.ensure_table(sql)  # idempotent
        s.ensure_table("CREATE INDEX spray_sent ON spray(sent_at)")
        with s.transaction() as c:
            c.execute("INSERT INTO spray VALUES ('t0', 1.0)")
        assert s.connection.execute("SELECT * FROM spray").fetchall() == [("t0", 1.0)]
        with pytest.raises(StoreError, match="CREATE TABLE/INDEX"):
            s.ensure_table("DROP TABLE frames")
        with pytest.raises(StoreError, match="CREATE TABLE/INDEX"):
            s.ensure_table("CREATE TABLE a (x); DROP TABLE frames")


def test_killed_writer_loses_nothing_committed(tmp_path, project_root):
    """A process killed in the middle of writing: every record it finished is there, the file opens."""
    path = tmp_path / "s.sqlite"
    code = textwrap.dedent(f"""
        import os, signal
        from tests.runtime.edges.test_store import _result
        from runtime.edges.store import Store
        s = Store.open({str(path)!r})
        for i in range(200):
            s.record_frame("run", _result(frame=f"f{{i:03d}}", t=float(i)))
            print(i, flush=True)
            if i == 57:
                os.kill(os.getpid(), signal.SIGKILL)
    """)
    # run from the project root: `python -c` puts the working directory first on the path, so the
    # child finds the tests package as pytest does
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=project_root)
    assert proc.returncode == -9
    last = int(proc.stdout.split()[-1])
    with Store.open(path) as s:
        ids = [f.frame_id for f in s.frames("t0")]
    assert last == 57 and ids == [f"f{i:03d}" for i in range(58)]
