"""The fault campaign, short version (loopback, seeded): the real service process and the
simulated autopilot, with SIGKILLs inside a spray pulse, link outages and a lost START. The checks
are the long campaign's (``python -m devtools.fault_campaign``): no valve left on at mission end,
none open too long unless a link outage kept OFF from the autopilot, no spray on a tree other than
one diagnosed infested, every tree diagnosed once."""

from __future__ import annotations

import pytest

from devtools.fault_campaign import check
from devtools.rig import FlightRig

pytestmark = pytest.mark.slow


def check_valve_and_trees(r: FlightRig, summary: dict, max_open_s: float) -> None:
    """The campaign's checks (devtools.fault_campaign.check): valve closed at the end and never
    open longer than ``max_open_s`` (but across a link outage), sprays only on trees diagnosed
    infested and infested in truth, once each, every tree diagnosed."""
    violations, outcome = check(r, summary, max_open_s)
    print(f"valve open periods (tree, t_on, t_off): {outcome.valve_periods}")
    assert violations == []


@pytest.mark.parametrize("recovery", ["restart", "stop-post"])
def test_sigkill_within_a_spray_pulse_leaves_no_valve_open(rig_factory, recovery):
    """Killed while the valve is open: the next start closes it before READY ("restart"), or
    ``barkscan valve-off`` does at once, as systemd's ExecStopPost ("stop-post")."""
    r, gcs = rig_factory(seed=1, extra={"spray": {"pulse_s": 0.4, "max_on_s": 1.0}})
    r.start_autopilot()
    r.start_service()
    assert r.wait_for_log("valve open", timeout_s=120), "no spray within the mission"
    r.kill_service()
    if recovery == "stop-post":
        done = r.valve_off()
        assert done.returncode == 0 and "OFF accepted" in done.stdout, done.stdout + done.stderr
    r.start_service()
    summary = r.wait_autopilot(150)
    assert r.stop_service() == 0
    check_valve_and_trees(r, summary, max_open_s=5.0)
    texts = [t for _, t in gcs.texts]
    if recovery == "restart":
        assert any(t.startswith("valve closed at start (tree ") for t in texts), texts
    sprays = r.results()["sprays"]
    assert "interrupted" in sprays.values()  # the killed pulse is never resent
    assert r.valve_off().returncode == 0  # nothing left open now: a no-op


def test_a_lost_start_still_inspects_the_tree_by_its_mission_item(rig_factory):
    """Every copy of tree 2's IMAGE_START_CAPTURE lost: once its trunk has been in range for
    START_GRACE_S, the service inspects it by its mission item; its STOP closes it as usual."""
    r, gcs = rig_factory(seed=1, lose_start=(2,))  # tree 2 is the infested one of seed 1
    r.start_autopilot()
    r.start_service()
    summary = r.wait_autopilot(150)
    assert r.stop_service() == 0
    res = r.results()
    assert res["diagnoses"][2][2] >= 1, res["diagnoses"]  # usable images of tree 2, without its START
    assert {k: d[0] for k, d in res["diagnoses"].items()} == {
        k: "infested" if k in summary["infested"] else "healthy" for k in range(1, r.trees + 1)}
    check_valve_and_trees(r, summary, max_open_s=2.0)
    assert "without IMAGE_START_CAPTURE" in (r.out / "service.log").read_text()


@pytest.mark.parametrize("phase", ["early, 3 s", "at the infested tree's report, 3 s", "at its report, 8 s"])
def test_link_outages_never_spray_the_wrong_tree_nor_leave_the_valve_on(rig_factory, phase):
    """The companion link down (nothing in, nothing out) at several phases of the mission: every
    tree still gets one diagnosis, sprays go only to trees diagnosed infested, the valve ends closed."""
    timing = {"early, 3 s": {"outages": ((4.0, 3.0),)},
              "at the infested tree's report, 3 s": {"outage_at_report": ((2, 3.0),)},
              "at its report, 8 s": {"outage_at_report": ((2, 8.0),)}}[phase]
    r, gcs = rig_factory(seed=1, extra={"spray": {"pulse_s": 0.4, "max_on_s": 1.0}}, **timing)
    r.start_autopilot()
    r.start_service()
    summary = r.wait_autopilot(200)
    assert r.stop_service() == 0
    assert summary["dropped"] > 0  # the outage happened
    check_valve_and_trees(r, summary, max_open_s=5.0)


@pytest.mark.parametrize("length_s", [4.0, 14.0])
def test_an_outage_at_start_still_diagnoses_the_tree_with_its_frames(rig_factory, length_s):
    """The link goes down just as tree 2's START goes out. 4 s: a resent START gets through late;
    14 s: every copy is lost and the tree is inspected by its mission item. Either way tree 2 is
    diagnosed with usable images, and the frames taken while the link was down are its frames
    (unusable: no distance)."""
    import sqlite3

    r, gcs = rig_factory(seed=1, outage_at_start=((2, length_s),))  # tree 2 is the infested one of seed 1
    r.start_autopilot()
    r.start_service()
    summary = r.wait_autopilot(200)
    assert r.stop_service() == 0
    res = r.results()
    state, _, images, frames = res["diagnoses"][2]
    assert state == "infested" and images >= 1, res["diagnoses"]
    db = sqlite3.connect(r.out / "barkscan.sqlite")
    reasons = [row[0] for row in db.execute("SELECT reason FROM frames WHERE tree_id='2' AND usable=0")]
    db.close()
    assert any(reason and ("link down" in reason or "distance" in reason) for reason in reasons), reasons
    check_valve_and_trees(r, summary, max_open_s=5.0)
