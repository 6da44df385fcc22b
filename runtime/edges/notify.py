"""sd_notify without libsystemd: one AF_UNIX datagram per message to ``$NOTIFY_SOCKET``.

A leading ``@`` names an abstract socket (NUL byte). With no socket set, every call does nothing,
so the service runs the same outside systemd. Sends never block: a datagram that does not fit the
receiver's queue is dropped and counted. ``watchdog_interval_s()`` is half of
``$WATCHDOG_USEC`` (when it is meant for this process), the interval to send WATCHDOG=1 at.
"""

from __future__ import annotations

import logging
import os
import socket

log = logging.getLogger(__name__)


class Notifier:
    def __init__(self, address: str | None = None) -> None:
        self.address = os.environ.get("NOTIFY_SOCKET") if address is None else address
        self._sock: socket.socket | None = None
        self.sent = 0
        self.dropped = 0  # datagrams not sent because the receiver's queue was full
        if self.address:
            target = self.address
            if target.startswith("@"):
                target = "\0" + target[1:]
            self._target = target
            self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM | socket.SOCK_CLOEXEC)
            self._sock.setblocking(False)  # a reader that lags must never stall the processing loop

    @property
    def enabled(self) -> bool:
        return self._sock is not None

    def notify(self, *fields: str) -> bool:
        if self._sock is None:
            return False
        payload = "\n".join(fields)
        try:
            self._sock.sendto(payload.encode(), self._target)
        except BlockingIOError:
            self.dropped += 1
            return False
        except OSError as err:
            log.warning("sd_notify to %s failed: %s", self.address, err)
            return False
        self.sent += 1
        return True

    def ready(self, status: str = "") -> bool:
        return self.notify("READY=1", *([f"STATUS={status}"] if status else []))

    def status(self, text: str) -> bool:
        return self.notify(f"STATUS={text}")

    def watchdog(self) -> bool:
        return self.notify("WATCHDOG=1")

    def stopping(self) -> bool:
        return self.notify("STOPPING=1")

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None


def watchdog_interval_s() -> float | None:
    """Half of WATCHDOG_USEC when the watchdog is on for this process, else None."""
    usec = os.environ.get("WATCHDOG_USEC")
    pid = os.environ.get("WATCHDOG_PID")
    if not usec or (pid and pid != str(os.getpid())):
        return None
    try:
        value = int(usec)
    except ValueError:
        return None
    return value / 2e6 if value > 0 else None
