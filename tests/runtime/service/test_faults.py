"""The fault campaign, short version (loopback, seeded): the real service process and the
simulated autopilot, with SIGKILLs inside a spray pulse. What must hold after every fault: no
valve left on at mission end, the valve never open longer than spray.max_on_s plus one command
round, no spray on a tree other than the one diagnosed infested, every tree diagnosed once."""

from __future__ import annotations

import pytest

from devtools.ground_station import GroundStation
from devtools.rig import FlightRig

pytestmark = pytest.mark.slow
DENSE = 300.0  # holes/m2: every infested tree is a clear case (the tests are about the valve)


@pytest.fixture
def rig(tmp_path):
    made: list[tuple[FlightRig, GroundStation]] = []

    def make(**kw) -> tuple[FlightRig, GroundStation]:
        kw.setdefault("trees", 3)
        kw.setdefault("infested_density_per_m2", DENSE)
        kw.setdefault("lighting", "overcast")
        r = FlightRig(tmp_path / f"flight{len(made)}", **kw)
        gcs = GroundStation(f"udpin:127.0.0.1:{r.gcs_port}", r.key, echo=lambda s: None)
        gcs.start()
        made.append((r, gcs))
        return r, gcs

    yield make
    for r, gcs in made:
        r.cleanup()
        gcs.close()


def valve_periods(summary: dict) -> list[tuple[int | None, float, float | None]]:
    """(tree in view at ON, t_on, t_off) for each time the valve went from off to on."""
    periods: list[tuple[int | None, float, float | None]] = []
    open_at: tuple[int | None, float] | None = None
    for c in summary["spray_commands"]:
        if c["on"] and open_at is None:
            open_at = (c["tree"], c["t"])
        elif not c["on"] and open_at is not None:
            periods.append((open_at[0], open_at[1], c["t"]))
            open_at = None
    if open_at is not None:
        periods.append((open_at[0], open_at[1], None))
    return periods


def check_valve_and_trees(r: FlightRig, summary: dict, max_open_s: float) -> None:
    infested = set(summary["infested"])
    res = r.results()
    assert sorted(res["diagnoses"]) == list(range(1, r.trees + 1))  # every tree diagnosed, once (primary key)
    periods = valve_periods(summary)
    print(f"valve open periods (tree, t_on, t_off): {periods}")
    assert all(off is not None for _, _, off in periods), f"valve left on: {periods}"
    assert all(off - on <= max_open_s for _, on, off in periods if off is not None), periods
    assert {tree for tree, _, _ in periods} <= {k for k, d in res["diagnoses"].items() if d[0] == "infested"}
    assert {tree for tree, _, _ in periods} <= infested


@pytest.mark.parametrize("recovery", ["restart", "stop-post"])
def test_sigkill_within_a_spray_pulse_leaves_no_valve_open(rig, recovery):
    """Killed while the valve is open: the next start closes it before READY ("restart"), or
    ``barkscan valve-off`` does at once, as systemd's ExecStopPost ("stop-post")."""
    r, gcs = rig(seed=1, extra={"spray": {"pulse_s": 0.4, "max_on_s": 1.0}})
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
