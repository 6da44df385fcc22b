"""The flight rig for the service tests: the simulated autopilot and the real service as processes
on loopback, with a ground station listening (devtools.rig). Processes are killed at teardown."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from devtools.ground_station import GroundStation
from devtools.rig import FlightRig

DENSE = 300.0  # holes/m2: a clear infestation; these tests are about the loop, not the diagnosis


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
