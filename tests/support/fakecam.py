"""Test helpers: Aravis' GigE Vision camera simulator (arv-fake-gv-camera-0.8) on loopback.

Tests get cameras from the ``fake_camera`` fixture (tests/runtime/conftest.py), which stops them
at teardown; ``needs_fake_camera`` is the skip mark for a module's ``pytestmark``."""

from __future__ import annotations

import shutil
import socket
import subprocess
import time
import uuid

import pytest

FAKE_CAMERA = shutil.which("arv-fake-gv-camera-0.8")
needs_fake_camera = pytest.mark.skipif(FAKE_CAMERA is None, reason="arv-fake-gv-camera-0.8 not installed")
GVCP_PORT = 3956  # fixed by the GigE Vision standard: one fake camera per address at a time


def gvcp_port_free(address: str = "127.0.0.1") -> bool:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind((address, GVCP_PORT))
        return True
    except OSError:
        return False
    finally:
        s.close()


def device_ids() -> list[str]:
    import gi

    gi.require_version("Aravis", "0.8")
    from gi.repository import Aravis

    Aravis.update_device_list()
    return [Aravis.get_device_id(i) for i in range(Aravis.get_n_devices())]


def free_serial() -> str:
    taken = set(device_ids())
    while True:
        serial = "BK" + uuid.uuid4().hex[:6].upper()
        if not any(i.endswith(serial) for i in taken):
            return serial


class FakeCamera:
    """One fake camera process; ``device_id`` is what Aravis.Camera.new() takes."""

    def __init__(self, serial: str, lost_per_thousand: int = 0, address: str = "127.0.0.1") -> None:
        self.serial = serial
        self.lost = lost_per_thousand
        self.address = address
        self.device_id = f"Aravis-Fake-{serial}"
        self.proc: subprocess.Popen | None = None

    def start(self, timeout_s: float = 15.0) -> "FakeCamera":
        deadline = time.monotonic() + timeout_s
        while not gvcp_port_free(self.address):
            if time.monotonic() > deadline:
                raise TimeoutError(f"GVCP port {self.address}:{GVCP_PORT} stays busy (another fake camera?)")
            time.sleep(0.2)
        if FAKE_CAMERA is None:
            raise FileNotFoundError("arv-fake-gv-camera-0.8 not installed (Debian package aravis-tools)")
        cmd = [FAKE_CAMERA, "-i", self.address, "-s", self.serial]
        if self.lost:
            cmd += ["-r", str(self.lost)]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                     start_new_session=True)
        while self.device_id not in device_ids():
            if self.proc.poll() is not None:
                raise RuntimeError(f"fake camera exited with {self.proc.returncode}")
            if time.monotonic() > deadline:
                self.stop()
                raise TimeoutError(f"fake camera {self.device_id} did not appear in {timeout_s} s")
            time.sleep(0.1)
        return self

    def kill(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=5)
        self.proc = None

    stop = kill


__all__ = ["FAKE_CAMERA", "FakeCamera", "device_ids", "free_serial", "gvcp_port_free", "needs_fake_camera"]
