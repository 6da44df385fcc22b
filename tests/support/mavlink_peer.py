"""Waiting on a real pymavlink peer in tests: the first message that satisfies a predicate."""

from __future__ import annotations

import time


def expect(peer, pred, timeout_s: float = 3.0):
    """The first message from ``peer`` (a pymavlink connection) for which ``pred`` holds within
    ``timeout_s``, BAD_DATA skipped; None when none came."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        msg = peer.recv_match(blocking=True, timeout=0.1)
        if msg is not None and msg.get_type() != "BAD_DATA" and pred(msg):
            return msg
    return None
