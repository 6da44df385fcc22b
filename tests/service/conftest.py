"""Fixtures for the onboard-service tests: free ports, child processes cleaned up, fake cameras."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))

from fakecam import FAKE_CAMERA, FakeCamera, free_serial  # noqa: E402


def free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.fixture
def udp_port():
    return free_udp_port


class Procs:
    """Child processes started by a test; all killed (by pid, whole session) at teardown."""

    def __init__(self) -> None:
        self.procs: list[subprocess.Popen] = []

    def start(self, args: list[str], log: Path, **kw) -> subprocess.Popen:
        env = dict(os.environ, MAVLINK20="1", PYTHONUNBUFFERED="1", OMP_NUM_THREADS="1")
        env.update(kw.pop("env", {}))
        fh = open(log, "ab")
        p = subprocess.Popen(args, stdout=fh, stderr=subprocess.STDOUT, cwd=ROOT, env=env,
                             start_new_session=True, **kw)
        fh.close()
        self.procs.append(p)
        return p

    def python(self, module: str, *args: str, log: Path, **kw) -> subprocess.Popen:
        return self.start([sys.executable, "-m", module, *args], log, **kw)

    def cleanup(self) -> None:
        for p in self.procs:
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                p.wait(timeout=10)


@pytest.fixture
def procs():
    p = Procs()
    yield p
    p.cleanup()


needs_fake_camera = pytest.mark.skipif(FAKE_CAMERA is None, reason="arv-fake-gv-camera-0.8 not installed")


@pytest.fixture
def fake_camera():
    """Factory: fake_camera(lost_per_thousand=0) -> a started FakeCamera with a free serial."""
    started: list[FakeCamera] = []

    def make(lost_per_thousand: int = 0) -> FakeCamera:
        cam = FakeCamera(free_serial(), lost_per_thousand).start()
        started.append(cam)
        return cam

    yield make
    for cam in started:
        cam.stop()
