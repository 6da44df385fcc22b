"""The flight rig for the service tests: the simulated autopilot and the real service as processes
on loopback, with a ground station listening (devtools.rig). Processes are killed at teardown."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from devtools.ground_station import GroundStation
from devtools.rig import FlightRig

DENSE = 300.0  # holes/m2: a clear infestation; these tests are about the loop, not the diagnosis


def wrong_verdicts(states: dict[int, str], infested: set[int], trees: int) -> dict[int, str]:
    """Trees whose verdict the loop tests cannot accept (empty: all right): every tree 1..trees
    diagnosed, an infested one "infested" (DENSE), a healthy one "healthy" or "unknown", never
    "infested". A healthy tree reads "unknown" when a stray detection falls on its two half-size
    frames (one counted hole on 0.7 m2: CM about 0.5 with the default fit), which is the classifier
    saying it cannot tell, not a loop fault; the diagnosis itself is measured on full-size held-out
    trees (README, calib/). Case-insensitive (the STATUSTEXTs say INFESTED / HEALTHY / UNKNOWN)."""
    out = {}
    for k in range(1, trees + 1):
        state = states.get(k, "missing").lower()
        ok = ("infested",) if k in infested else ("healthy", "unknown")
        if state not in ok:
            out[k] = state
    out.update({k: f"not a tree of the mission ({s})" for k, s in states.items() if not 1 <= k <= trees})
    return out


@pytest.fixture
def rig_factory(tmp_path: Path) -> Iterator[Callable[..., tuple[FlightRig, GroundStation]]]:
    """make(**FlightRig kwargs) -> (rig, ground station); 3 trees, 2 images per tree, dense
    infestations, overcast light unless given (2 images diagnose a dense tree as surely as 3, and
    every scenario here is about the link, the valve or the store, not the count)."""
    made: list[tuple[FlightRig, GroundStation]] = []

    def make(**kw) -> tuple[FlightRig, GroundStation]:
        kw.setdefault("trees", 3)
        kw.setdefault("images", 2)
        kw.setdefault("infested_density_per_m2", DENSE)
        kw.setdefault("lighting", "overcast")
        rig = FlightRig(tmp_path / f"flight{len(made)}", **kw)
        gcs = GroundStation(f"udpin:127.0.0.1:{rig.gcs_port}", rig.key, echo=lambda s: None)
        gcs.start()
        made.append((rig, gcs))
        return rig, gcs

    yield make
    for rig, gcs in made:
        rig.cleanup()
        gcs.close()
