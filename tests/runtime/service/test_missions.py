"""Missions as runs, against the real service on loopback: the simulated autopilot flies the same
row of trees twice on one day, the second time as a newly uploaded mission (a new
MISSION_CURRENT.mission_id, items numbered from 0 again), and the service is killed in the
middle of the second mission and restarted. No fixed ``service.run_key``: the run keys come from
the missions."""

from __future__ import annotations

import re
import sqlite3
import time
from pathlib import Path

import pytest

from devtools.autopilot_sim import mission_id_for
from devtools.ground_station import GroundStation
from devtools.rig import FlightRig
from tests.runtime.service.conftest import wrong_verdicts

pytestmark = pytest.mark.slow

DENSE = 300.0  # holes/m2: a clear infestation; this test is about the runs, not the diagnosis
RUN_KEY = re.compile(r"^\d{8}-\d{6}-(?P<id>[0-9a-f]{8})$")


class MissionsRig(FlightRig):
    """The flight rig with the autopilot flying ``missions`` missions (``--missions``), and more
    autopilot options (``autopilot_args``)."""

    def __init__(self, out: Path, missions: int, autopilot_args: tuple[str, ...] = (), **kw) -> None:
        super().__init__(out, **kw)
        self.missions, self.autopilot_args = missions, autopilot_args

    def _popen(self, args, log_name, env=None):
        if log_name == "autopilot.log":
            args = [*args, "--missions", str(self.missions), *self.autopilot_args]
        return super()._popen(args, log_name, env)


def _rows(db: Path, sql: str, args: tuple = ()) -> list[tuple]:
    if not db.is_file():  # the service has not made its store yet
        return []
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=10)
    try:
        return con.execute(sql, args).fetchall()
    except sqlite3.OperationalError:  # a table not made yet
        return []
    finally:
        con.close()


def test_two_missions_on_one_day_each_diagnose_all_trees_and_a_restart_keeps_the_run(tmp_path):
    seed = 0  # 2 trees, tree 1 infested: sprayed in both missions
    rig = MissionsRig(tmp_path / "flight", missions=2, trees=2, seed=seed, images=2, lighting="overcast",
                      infested_density_per_m2=DENSE, extra={"service": {"run_key": ""}})
    gcs = GroundStation(f"udpin:127.0.0.1:{rig.gcs_port}", rig.key, echo=lambda s: None)
    gcs.start()
    db = rig.out / "barkscan.sqlite"
    try:
        rig.start_autopilot()
        rig.start_service()
        # kill once the second mission's infested tree is sprayed: mid-mission, tree 2 still to come
        end = time.monotonic() + 150
        while True:
            runs = [r[0] for r in _rows(db, "SELECT run_key FROM missions ORDER BY rowid")]
            sprayed = _rows(db, "SELECT run_key FROM spray WHERE outcome='sprayed'")
            if len(runs) == 2 and (runs[1],) in sprayed:
                break
            assert time.monotonic() < end, f"the second mission's spray never came: runs {runs}, sprays {sprayed}"
            time.sleep(0.1)
        rig.kill_service()
        rig.start_service()
        summary = rig.wait_autopilot(150)
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
        gcs.close()

    missions = _rows(db, "SELECT run_key, mission_id, reason, items FROM missions ORDER BY rowid")
    print("missions:", missions)
    ids = [mission_id_for(seed, 1), mission_id_for(seed, 2)]
    # one run per mission: the first boot's run learnt its mission's id, the upload started the second;
    # the restart made no run of its own
    assert [(mid, reason) for _, mid, reason, _ in missions] == [(ids[0], "boot"), (ids[1], "upload")]
    assert all(items == rig.trees + 2 for *_, items in missions)
    run1, run2 = (row[0] for row in missions)
    assert RUN_KEY.match(run2) and RUN_KEY.match(run2)["id"] == f"{ids[1]:08x}"
    assert run1 != run2
    log = (rig.out / "service.log").read_text()
    assert f"run {run2} (upload, mission {ids[1]:08x})" in log  # the second start continued mission 2
    assert rig.service_starts == 2

    # each mission diagnosed all its trees, right (a healthy one may read unknown: conftest.wrong_verdicts)
    for run in (run1, run2):
        diagnoses = dict(_rows(db, "SELECT CAST(tree_id AS INTEGER), state FROM diagnoses WHERE run_key=?", (run,)))
        assert wrong_verdicts(diagnoses, set(summary["infested"]), rig.trees) == {}, (run, diagnoses)
    assert [m["reported"] for m in summary["missions"]] == [[1, 2], [1, 2]]

    # the spray ledger is per mission: the infested tree sprayed once in each, never again after the restart
    for run in (run1, run2):
        assert _rows(db, "SELECT CAST(tree_id AS INTEGER), outcome FROM spray WHERE run_key=?", (run,)) \
            == [(1, "sprayed")], run
    ons = [(c["mission"], c["tree"]) for c in summary["spray_commands"] if c["on"]]
    assert sorted(set(ons)) == [(1, 1), (2, 1)]
    assert all(ons.count(k) == 1 for k in set(ons)), ons


def test_an_upload_mid_tree_closes_that_tree_in_the_old_run_and_its_spray_stays_there(tmp_path):
    seed = 0  # tree 1 infested: the upload comes while it is photographed
    rig = MissionsRig(tmp_path / "flight", missions=1, autopilot_args=("--upload-at", "1"), trees=2, seed=seed,
                      images=3, lighting="overcast", infested_density_per_m2=DENSE,
                      extra={"service": {"run_key": ""}})
    try:
        rig.start_autopilot()
        rig.start_service()
        summary = rig.wait_autopilot(150)
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
    db = rig.out / "barkscan.sqlite"
    missions = _rows(db, "SELECT run_key, mission_id, reason FROM missions ORDER BY rowid")
    print("missions:", missions, "uploads:", summary["uploads"])
    assert [(mid, reason) for _, mid, reason in missions] == [(mission_id_for(seed, 1), "boot"),
                                                               (mission_id_for(seed, 2), "upload")]
    (run1, *_), (run2, *_) = missions
    # tree 1 was closed with the frames it had, diagnosed and sprayed in the mission that saw it
    first = _rows(db, "SELECT CAST(tree_id AS INTEGER), state, frames_total FROM diagnoses WHERE run_key=?", (run1,))
    assert [(k, state) for k, state, _ in first] == [(1, "infested")] and first[0][2] >= 1
    assert _rows(db, "SELECT CAST(tree_id AS INTEGER), outcome FROM spray WHERE run_key=?", (run1,)) == [(1, "sprayed")]
    # the new mission flew on: tree 2 is its tree, the trunk of tree 1 was not inspected again without a START
    assert dict(_rows(db, "SELECT CAST(tree_id AS INTEGER), state FROM diagnoses WHERE run_key=?", (run2,))) \
        == {2: "healthy"}
    assert _rows(db, "SELECT tree_id FROM spray WHERE run_key=?", (run2,)) == []
    assert [c["tree"] for c in summary["spray_commands"] if c["on"]] == [1]
