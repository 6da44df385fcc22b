"""A ground station for ``barkscan fly-sim`` and the service tests: a pymavlink endpoint that
prints what QGroundControl would show (messages panel, values, camera images, heartbeats)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

from runtime.edges.link.connection import mavutil, read_signing_key


class GroundStation(threading.Thread):
    """What QGroundControl would show: messages panel, values, camera images, heartbeats."""

    def __init__(self, url: str, key: Path | None = None, echo=print) -> None:
        super().__init__(name="gcs", daemon=True)
        mu = mavutil()
        self.conn = mu.mavlink_connection(url, source_system=255, source_component=190, dialect="common")
        if key is not None:
            self.conn.setup_signing(read_signing_key(key), sign_outgoing=True, link_id=4)
        self.echo = echo
        self.stop = threading.Event()
        self.texts: list[tuple[int, str]] = []  # (component, text)
        self.values: list[tuple[str, float]] = []
        self.images = 0
        self.images_at_tree: dict[int, int] = {}  # images seen when tree k's TREE value arrived
        self.heartbeats: set[tuple[int, int]] = set()
        self.t0 = time.monotonic()

    def run(self) -> None:
        while not self.stop.is_set():
            msg = self.conn.recv_match(blocking=True, timeout=0.1)
            if msg is None or msg.get_type() == "BAD_DATA":
                continue
            comp, mtype = msg.get_srcComponent(), msg.get_type()
            stamp = f"[{time.monotonic() - self.t0:6.1f}s]"
            if mtype == "HEARTBEAT":
                if (msg.get_srcSystem(), comp) not in self.heartbeats:
                    self.echo(f"{stamp} vehicle {msg.get_srcSystem()} component {comp} online (type {msg.type})")
                self.heartbeats.add((msg.get_srcSystem(), comp))
            elif mtype == "STATUSTEXT":
                self.texts.append((comp, msg.text))
                self.echo(f"{stamp} [{'onboard' if comp == 191 else comp}] {msg.text}")
            elif mtype == "NAMED_VALUE_FLOAT":
                self.values.append((msg.name, msg.value))
                if msg.name == "TREE":
                    self.images_at_tree[int(round(msg.value))] = self.images
                if msg.name != "HOLES":
                    self.echo(f"{stamp}   value {msg.name} = {msg.value:.2f}")
            elif mtype == "CAMERA_IMAGE_CAPTURED":
                self.images += 1

    def close(self) -> None:
        self.stop.set()
        self.join(2)
        self.conn.close()
