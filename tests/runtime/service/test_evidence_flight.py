"""Evidence onboard in the real service (devtools.rig on loopback): with a budget of 100 kB the
evidence stops during the flight, the ground station gets one STATUSTEXT saying so, the log says
why, and every tree is still diagnosed and reported."""

from __future__ import annotations

import sqlite3

import pytest

pytestmark = pytest.mark.slow

NOTICE = "evidence stopped (0.1 MB budget), diagnosing on"


def test_evidence_budget_used_up_mid_flight_diagnosing_goes_on(rig_factory):
    rig, gcs = rig_factory(trees=2, seed=1, images=2, extra={"evidence": {"budget_mb": 0.1}})
    rig.start_autopilot()
    rig.start_service()
    rig.wait_autopilot(120)
    assert rig.stop_service() == 0
    texts = [t for comp, t in gcs.texts if comp == 191]
    assert texts.count(NOTICE) == 1  # reported once, however many frames follow
    log = (rig.out / "service.log").read_text()
    assert log.count("evidence stopped: budget 0.1 MB reached") == 1
    res = rig.results()
    assert sorted(res["diagnoses"]) == [1, 2]  # the tree after the stop is diagnosed too
    assert all(any(t.startswith(f"tree {k} ") for t in texts) for k in (1, 2))  # and reported
    db = sqlite3.connect(rig.out / "barkscan.sqlite")
    used = db.execute("SELECT COALESCE(SUM(bytes), 0) FROM evidence").fetchone()[0]
    db.close()
    assert used <= 100_000
    files = [p for p in (rig.out / "evidence").rglob("*") if p.is_file()] if (rig.out / "evidence").exists() else []
    assert sum(p.stat().st_size for p in files) == used
