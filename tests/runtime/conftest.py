"""Fixtures of the runtime tests: Aravis fake cameras, stopped at teardown (tests/support/fakecam.py).
Processes of the mission tests are cleaned up by FlightRig.cleanup in their own fixture."""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest

from tests.support.fakecam import FakeCamera, free_serial


@pytest.fixture
def fake_camera() -> Iterator[Callable[..., FakeCamera]]:
    """Factory: fake_camera(lost_per_thousand=0) -> a started FakeCamera with a free serial."""
    started: list[FakeCamera] = []

    def make(lost_per_thousand: int = 0) -> FakeCamera:
        cam = FakeCamera(free_serial(), lost_per_thousand).start()
        started.append(cam)
        return cam

    yield make
    for cam in started:
        cam.stop()
