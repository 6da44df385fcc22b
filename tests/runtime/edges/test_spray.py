"""Spray decisions, actuator commands and the spray ledger (runtime/edges/spray.py): never twice,
never a tree not called infested, never out of range."""

from __future__ import annotations

import math

import pytest

from runtime.edges.link import mavutil
from runtime.edges.spray import SprayConfig, SprayLedger, actuator_params, decide
from runtime.edges.store import Store
from tests.support.records import diag


@pytest.mark.parametrize("cm,armed,dist,spray,why", [
    (0.92, True, 1.5, True, "cm 0.92, 1.5m"),
    (0.79, True, 1.5, False, "below"),
    (0.92, False, 1.5, False, "disarmed"),
    (0.92, True, None, False, "no fresh distance"),
    (0.92, True, 6.0, False, "out of range"),
])
def test_spray_decision(cm, armed, dist, spray, why):
    ok, reason = decide(diag(cm), dist, SprayConfig(armed=armed, threshold_cm=0.8, max_range_m=4.0))
    assert ok is spray and why in reason


def test_spray_never_paints_a_tree_not_called_infested():
    """A lowered threshold must not spray an unknown (or healthy) verdict, whatever its CM."""
    cfg = SprayConfig(armed=True, threshold_cm=0.5, max_range_m=4.0)
    ok, reason = decide(diag(0.7, 10.0, 3, "unknown"), 1.5, cfg)
    assert not ok and "unknown" in reason
    assert decide(diag(0.9), 1.5, cfg)[0]


def test_actuator_commands_per_config():
    mav = mavutil().mavlink
    assert actuator_params(SprayConfig(actuator="servo", instance=9), True) == (mav.MAV_CMD_DO_SET_SERVO,
                                                                                [9, 1900, 0, 0, 0, 0, 0])
    assert actuator_params(SprayConfig(actuator="relay", instance=2), False) == (mav.MAV_CMD_DO_SET_RELAY,
                                                                                 [2, 0, 0, 0, 0, 0, 0])
    cmd, p = actuator_params(SprayConfig(actuator="actuator", actuator_index=3, instance=0), True)
    assert cmd == mav.MAV_CMD_DO_SET_ACTUATOR and p[2] == 1.0 and p[6] == 0
    assert all(math.isnan(v) for i, v in enumerate(p[:6]) if i != 2)


def test_spray_ledger_never_twice_and_closes_interrupted(tmp_path):
    store = Store.open(tmp_path / "s.sqlite")
    ledger = SprayLedger(store, "run1")
    assert ledger.record_intent("4", 0.9, 1.5, 183) is True
    assert ledger.record_intent("4", 0.9, 1.5, 183) is False
    assert ledger.record_intent("5", 0.95, 1.5, 183) is True
    ledger.record_outcome("5", "sprayed", "on: accepted (1)", 2)
    store.close()
    store = Store.open(tmp_path / "s.sqlite")  # "restart"
    ledger = SprayLedger(store, "run1")
    assert ledger.close_interrupted() == ["4"]
    assert ledger.record_intent("4", 0.9, 1.5, 183) is False
    assert {r["tree_id"]: r["outcome"] for r in ledger.rows()} == {"4": "interrupted", "5": "sprayed"}
    assert SprayLedger(store, "run2").record_intent("4", 0.9, 1.5, 183) is True  # another flight
    store.close()


def test_spray_is_skipped_when_the_drone_left_range_before_the_command(tmp_path):
    import threading

    from runtime.edges.link import Link, LinkConfig
    from runtime.edges.spray import Sprayer, SprayTarget, SprayView

    store = Store.open(tmp_path / "s.sqlite")
    texts = []
    sprayer = Sprayer(SprayConfig(armed=True, max_range_m=4.0), Link(LinkConfig()), SprayLedger(store, "r"),
                      lambda text, sev: texts.append(text), threading.Event(), 1,
                      view_now=lambda: SprayView(None, 9.0, None))
    target = SprayTarget("7", "7")
    assert sprayer.consider(target, diag(0.95), 1.5) == "queued"  # in range when decided
    sprayer._spray(target)  # ... but not any more when the job runs: nothing is sent
    assert sprayer.outcomes == {"7": "skipped"} and texts == ["tree 7 not sprayed: out of range 9.0m"]
    assert SprayLedger(store, "r").valve.may_be_open() == []
    store.close()
