"""sd_notify and the systemd watchdog over a real datagram socket (runtime/edges/notify.py)."""

from __future__ import annotations

import os
import socket
import time

import pytest

from runtime.edges.notify import Notifier, watchdog_interval_s


def _receiver(tmp_path, abstract: bool):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    if abstract:
        name = f"barkscan-test-{os.getpid()}-{time.monotonic_ns()}"
        s.bind("\0" + name)
        address = "@" + name
    else:
        address = str(tmp_path / "notify.sock")
        s.bind(address)
    s.settimeout(5)
    return s, address


@pytest.mark.parametrize("abstract", [False, True])
def test_sd_notify_over_a_real_datagram_socket(tmp_path, abstract):
    s, address = _receiver(tmp_path, abstract)
    n = Notifier(address)
    assert n.ready("up") and n.watchdog() and n.status("3.0 fps; last: tree 1") and n.stopping()
    got = [s.recv(4096).decode() for _ in range(4)]
    assert got == ["READY=1\nSTATUS=up", "WATCHDOG=1", "STATUS=3.0 fps; last: tree 1", "STOPPING=1"]
    n.close()
    s.close()


def test_sd_notify_never_blocks_on_a_full_receiver(tmp_path):
    s, address = _receiver(tmp_path, False)  # bound, never read
    n = Notifier(address)
    t0 = time.monotonic()
    for _ in range(2000):
        n.watchdog()
    assert n.dropped > 0 and n.sent > 0 and time.monotonic() - t0 < 5  # generous: it must simply return
    n.close()
    s.close()


def test_sd_notify_without_socket_does_nothing(monkeypatch):
    monkeypatch.delenv("NOTIFY_SOCKET", raising=False)
    n = Notifier()
    assert not n.enabled and n.ready() is False


def test_watchdog_interval_is_half(monkeypatch):
    monkeypatch.setenv("WATCHDOG_USEC", "10000000")
    monkeypatch.delenv("WATCHDOG_PID", raising=False)
    assert watchdog_interval_s() == 5.0
    monkeypatch.setenv("WATCHDOG_PID", "1")  # meant for another process
    assert watchdog_interval_s() is None
