"""The MAVLink 2 connection (pymavlink, common dialect) and its I/O thread.

``Link`` owns one pymavlink connection. Its thread receives every message, counts garbage and
rejected (unsigned / badly signed) packets, hands each good message to the registered handlers
(telemetry, camera component, command acknowledgements), and sends the heartbeats: as the
onboard computer (component 191) and as a camera component (100). ``send`` is thread-safe and
can send as either component. With ``signing_key_file`` set, everything outgoing is signed and
incoming unsigned packets are rejected (only RADIO_STATUS, which radios inject, is let through).
"""

from __future__ import annotations

import logging
import math
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from runtime.errors import LinkError

log = logging.getLogger(__name__)

# MAV_COMPONENT values, spelt out because the config defaults need them before pymavlink is imported
MAV_COMP_ID_ONBOARD_COMPUTER = 191
MAV_COMP_ID_CAMERA = 100


@dataclass(frozen=True)
class LinkConfig:
    """MAVLink settings. ``url`` is a pymavlink device: "udpout:HOST:PORT", "udpin:HOST:PORT",
    "tcp:HOST:PORT" or a serial port "/dev/ttyAMA0" with ``baud``."""

    url: str = "udpout:127.0.0.1:14550"
    baud: int = field(default=921600, metadata={"min": 1200})
    system_id: int = field(default=1, metadata={"min": 1, "max": 255})  # the vehicle's system id
    component_id: int = field(default=MAV_COMP_ID_ONBOARD_COMPUTER, metadata={"min": 1, "max": 255})
    camera_component_id: int = field(default=MAV_COMP_ID_CAMERA, metadata={"min": 1, "max": 255})
    autopilot_component_id: int = field(default=1, metadata={"min": 1, "max": 255})
    heartbeat_hz: float = field(default=1.0, metadata={"min": 0.1, "max": 10.0})
    signing_key_file: Path | None = None  # 32 raw bytes, or 64 hex characters
    signing_link_id: int = field(default=1, metadata={"min": 0, "max": 255})
    # Telemetry: a sample older than this at a frame's capture time is stale and not used.
    distance_max_age_s: float = field(default=0.5, metadata={"min": 0.01, "max": 10.0})
    pose_max_age_s: float = field(default=1.0, metadata={"min": 0.01, "max": 10.0})
    # Which tree a frame belongs to: camera-protocol capture commands, or the current mission item.
    tree_marker: Literal["capture", "mission"] = "capture"
    camera_vendor: str = "FLIR"
    camera_model: str = "Blackfly S barkscan"


def mavutil() -> Any:
    """pymavlink's mavutil with MAVLink 2 (MAVLINK20 must be set before the first import)."""
    os.environ["MAVLINK20"] = "1"
    from pymavlink import mavutil as mu

    if mu.mavlink.WIRE_PROTOCOL_VERSION != "2.0":
        raise LinkError("pymavlink was imported as MAVLink 1 before MAVLINK20=1 was set")
    return mu


def read_signing_key(path: Path) -> bytes:
    try:
        raw = Path(path).read_bytes()
    except OSError as err:
        raise LinkError(f"{path}: cannot read signing key ({err.strerror})") from err
    text = raw.strip()
    if len(raw) == 32:
        return raw
    try:
        key = bytes.fromhex(text.decode("ascii"))
    except (UnicodeDecodeError, ValueError) as err:
        raise LinkError(f"{path}: signing key must be 32 raw bytes or 64 hex characters") from err
    if len(key) != 32:
        raise LinkError(f"{path}: signing key must be 32 bytes, got {len(key)}")
    return key


@dataclass
class LinkCounters:
    received: int = 0
    bad_data: int = 0  # garbage bytes, CRC errors, unsigned or badly signed packets
    rejected_signature: int = 0
    malformed: int = 0  # decoded but nonsensical (NaN, out of range), counted by handlers
    sent: int = 0


MavMessage = Any  # a pymavlink MAVLink_*_message: typed by the dialect at run time, not statically
Handler = Callable[[MavMessage, float], None]


class Link:
    """One MAVLink connection with an I/O thread. ``handlers[msg_type]`` get ``(msg, t_monotonic)``."""

    def __init__(self, config: LinkConfig, stop: threading.Event | None = None) -> None:
        self.config = config
        self.counters = LinkCounters()
        self._stop = stop or threading.Event()
        self._handlers: dict[str, list[Handler]] = {}
        self._send_lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self.conn: Any = None  # the pymavlink connection, once open
        self.mav: Any = None  # pymavlink's MAVLink module (messages, enums), once open
        self.last_autopilot_heartbeat_s: float | None = None
        self.active = False  # heartbeats say MAV_STATE_BOOT until the owner calls set_active()

    def set_active(self, active: bool = True) -> None:
        """Heartbeats from now on say MAV_STATE_ACTIVE (models loaded, camera open): an autopilot
        or ground station must not start the camera protocol against a component still booting."""
        self.active = active

    def on(self, msg_type: str, handler: Handler) -> None:
        self._handlers.setdefault(msg_type, []).append(handler)

    def open(self) -> None:
        mu = mavutil()
        cfg = self.config
        try:
            self.conn = mu.mavlink_connection(cfg.url, baud=cfg.baud, source_system=cfg.system_id,
                                              source_component=cfg.component_id, dialect="common",
                                              autoreconnect=True)
        except Exception as err:  # pymavlink raises OSError, SerialException, ValueError
            raise LinkError(f"link {cfg.url}: cannot open ({err})") from err
        self.mav = mu.mavlink
        if cfg.signing_key_file is not None:
            key = read_signing_key(cfg.signing_key_file)
            self.conn.setup_signing(key, sign_outgoing=True, allow_unsigned_callback=self._allow_unsigned,
                                    link_id=cfg.signing_link_id)
        log.info("link %s open as system %d component %d%s", cfg.url, cfg.system_id, cfg.component_id,
                 ", signed" if cfg.signing_key_file else "")

    def _allow_unsigned(self, mav: Any, msg_id: int) -> bool:
        return msg_id == self.mav.MAVLINK_MSG_ID_RADIO_STATUS

    def start(self) -> None:
        if self.conn is None:
            self.open()
        self._thread = threading.Thread(target=self._run, name="mavlink", daemon=True)
        self._thread.start()

    def send(self, msg: MavMessage, component: int | None = None) -> None:
        """Send ``msg`` (a pymavlink message object) as our component (or ``component``)."""
        with self._send_lock:
            if self.conn is None:
                return
            mav = self.conn.mav
            saved = mav.srcComponent
            mav.srcComponent = component or self.config.component_id
            try:
                mav.send(msg)
                self.counters.sent += 1
            except OSError as err:  # peer not up yet (udpout ECONNREFUSED) or link down
                log.debug("link send %s failed: %s", msg.get_type(), err)
            finally:
                mav.srcComponent = saved

    def heartbeat(self) -> None:
        m = self.mav
        state = m.MAV_STATE_ACTIVE if self.active else m.MAV_STATE_BOOT
        self.send(m.MAVLink_heartbeat_message(m.MAV_TYPE_ONBOARD_CONTROLLER, m.MAV_AUTOPILOT_INVALID, 0, 0, state, 3))
        self.send(m.MAVLink_heartbeat_message(m.MAV_TYPE_CAMERA, m.MAV_AUTOPILOT_INVALID, 0, 0, state, 3),
                  component=self.config.camera_component_id)

    def _run(self) -> None:
        period = 1.0 / self.config.heartbeat_hz
        next_hb = 0.0
        try:
            while not self._stop.is_set():
                now = time.monotonic()
                if now >= next_hb:
                    self.heartbeat()
                    next_hb = now + period
                try:
                    msg = self.conn.recv_match(blocking=True, timeout=min(0.05, max(0.0, next_hb - now)))
                except Exception as err:  # a parse error pymavlink did not turn into BAD_DATA
                    self.counters.bad_data += 1
                    log.debug("link receive error: %s", err)
                    continue
                if msg is not None:
                    self._dispatch(msg, time.monotonic())
        finally:
            self.close()

    def _dispatch(self, msg: MavMessage, t: float) -> None:
        mtype = msg.get_type()
        if mtype == "BAD_DATA":
            self.counters.bad_data += 1
            sig = self.conn.mav.signing
            self.counters.rejected_signature = sig.reject_count + sig.badsig_count
            return
        self.counters.received += 1
        if mtype == "HEARTBEAT" and self.from_autopilot(msg):
            self.last_autopilot_heartbeat_s = t
        for handler in self._handlers.get(mtype, ()):
            try:
                handler(msg, t)
            except (ValueError, TypeError, OverflowError) as err:
                self.counters.malformed += 1
                n = self.counters.malformed
                # the first few in full, then one in a hundred: logging must not flood on a noisy link
                log.log(logging.WARNING if n <= 5 or n % 100 == 0 else logging.DEBUG,
                        "link: ignored malformed %s (%d so far): %s", mtype, n, err)

    def from_autopilot(self, msg: MavMessage) -> bool:
        return (msg.get_srcSystem() == self.config.system_id
                and msg.get_srcComponent() == self.config.autopilot_component_id)

    def join(self, timeout_s: float = 2.0) -> None:
        if self._thread is not None:
            self._thread.join(timeout_s)

    def close(self) -> None:
        conn, self.conn = self.conn, None
        if conn is not None:
            try:
                conn.close()
            except OSError:
                pass


def finite(*values: float) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)
