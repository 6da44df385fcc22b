"""The MAVLink 2 connection (pymavlink, common dialect) and its I/O thread.

``Link`` owns one pymavlink connection. Its thread receives every message, counts garbage and
rejected (unsigned / badly signed) packets, hands each good message to the registered handlers
(telemetry, camera component, command acknowledgements), and sends the heartbeats: as the
onboard computer (component 191) and as a camera component (100). ``send`` is thread-safe and
can send as either component; each component has its own MAVLink encoder and so its own packet
sequence, as ground stations count packet loss per system and component. A message with a field
that does not fit its wire type is never sent: it is counted (``unsendable``) and logged.

With ``signing_key_file`` (32 raw bytes or 64 hex) or ``signing_passphrase_file`` (a passphrase,
hashed with SHA-256 as MAVProxy and QGroundControl do) set, everything outgoing is signed and
incoming unsigned packets are rejected (only RADIO_STATUS, which radios inject, is let through).
The URL is checked before it is opened: a network host must resolve, a serial device must exist.
Errors name the config key (``link.url``, ``link.signing_key_file``) and the value.
"""

from __future__ import annotations

import hashlib
import importlib.util
import logging
import math
import os
import socket
import stat
import struct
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
    "tcp:HOST:PORT" or a serial port "/dev/ttyAMA0" with ``baud`` (checked at open, ``check_url``).
    Signing takes one of ``signing_key_file`` and ``signing_passphrase_file``, never both."""

    url: str = "udpout:127.0.0.1:14550"
    baud: int = field(default=921600, metadata={"min": 1200})
    system_id: int = field(default=1, metadata={"min": 1, "max": 255})  # the vehicle's system id
    component_id: int = field(default=MAV_COMP_ID_ONBOARD_COMPUTER, metadata={"min": 1, "max": 255})
    camera_component_id: int = field(default=MAV_COMP_ID_CAMERA, metadata={"min": 1, "max": 255})
    autopilot_component_id: int = field(default=1, metadata={"min": 1, "max": 255})
    heartbeat_hz: float = field(default=1.0, metadata={"min": 0.1, "max": 10.0})
    signing_key_file: Path | None = None  # 32 raw bytes, or 64 hex characters
    signing_passphrase_file: Path | None = None  # a passphrase; key = SHA-256 (MAVProxy `signing setup`, QGC)
    signing_link_id: int = field(default=1, metadata={"min": 0, "max": 255})
    # Telemetry: a sample older than this at a frame's capture time is stale and not used.
    distance_max_age_s: float = field(default=0.5, metadata={"min": 0.01, "max": 10.0})
    pose_max_age_s: float = field(default=1.0, metadata={"min": 0.01, "max": 10.0})
    # Which tree a frame belongs to: camera-protocol capture commands, or the current mission item.
    tree_marker: Literal["capture", "mission"] = "capture"
    camera_vendor: str = "FLIR"
    camera_model: str = "Blackfly S barkscan"
    # integer parameters in PARAM_VALUE/PARAM_SET (runtime/params.py): c_cast (ArduPilot, MAVProxy) or bytewise (PX4)
    param_encoding: Literal["c_cast", "bytewise"] = "c_cast"

    def __post_init__(self) -> None:
        if self.signing_key_file is not None and self.signing_passphrase_file is not None:
            raise ValueError("signing_key_file and signing_passphrase_file are both set; set one of them")


def mavutil() -> Any:
    """pymavlink's mavutil with MAVLink 2 (MAVLINK20 must be set before the first import)."""
    os.environ["MAVLINK20"] = "1"
    from pymavlink import mavutil as mu

    if mu.mavlink.WIRE_PROTOCOL_VERSION != "2.0":
        raise LinkError("pymavlink was imported as MAVLink 1 before MAVLINK20=1 was set")
    return mu


SIGNING_KEY_BYTES = 32


def read_signing_key(path: Path, key: str = "signing key file") -> bytes:
    """The key in ``path``: 32 raw bytes or 64 hex characters. Errors name ``key`` (the config key
    or option that gave the path) and the file."""
    try:
        raw = Path(path).read_bytes()
    except OSError as err:
        raise LinkError(f"{key}: {path}: cannot read signing key ({err.strerror})") from err
    text = raw.strip()
    if len(raw) == SIGNING_KEY_BYTES:
        return raw
    try:
        secret = bytes.fromhex(text.decode("ascii"))
    except (UnicodeDecodeError, ValueError) as err:
        raise LinkError(f"{key}: {path}: signing key must be 32 raw bytes or 64 hex characters, "
                        f"got {len(raw)} bytes that are not hex") from err
    if len(secret) != SIGNING_KEY_BYTES:
        raise LinkError(f"{key}: {path}: signing key must be 32 bytes (64 hex characters), got {len(secret)}")
    return secret


def passphrase_key(passphrase: str) -> bytes:
    """The signing key of a passphrase as MAVProxy (``signing setup PASSPHRASE``) and
    QGroundControl's signing-key field derive it: the SHA-256 digest of its bytes."""
    return hashlib.sha256(passphrase.encode("utf-8")).digest()


def read_signing_passphrase(path: Path, key: str = "signing passphrase file") -> bytes:
    """The key of the passphrase in ``path`` (surrounding whitespace and the final newline are
    not part of it). The passphrase must be printable ASCII without spaces: MAVProxy encodes it as
    ASCII and takes it as one word of its command line, so any other one could not be typed there."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise LinkError(f"{key}: {path}: the passphrase is not UTF-8 text") from err
    except OSError as err:
        raise LinkError(f"{key}: {path}: cannot read the passphrase ({err.strerror})") from err
    passphrase = text.strip()
    if not passphrase:
        raise LinkError(f"{key}: {path}: the file holds no passphrase")
    if not all("!" <= c <= "~" for c in passphrase):
        raise LinkError(f"{key}: {path}: the passphrase must be printable ASCII without spaces "
                        "(as MAVProxy's `signing setup PASSPHRASE` takes it)")
    return passphrase_key(passphrase)


def signing_key(cfg: LinkConfig) -> bytes | None:
    """The configured signing key, from whichever of the two files is set (None: no signing)."""
    if cfg.signing_key_file is not None:
        return read_signing_key(cfg.signing_key_file, "link.signing_key_file")
    if cfg.signing_passphrase_file is not None:
        return read_signing_passphrase(cfg.signing_passphrase_file, "link.signing_passphrase_file")
    return None


# pymavlink device forms the service opens: network ones as SCHEME:HOST:PORT, else a serial device.
# (pymavlink itself would also take a file name, to replay as a log or even to run as a program.)
NETWORK_SCHEMES = ("udpout", "udpin", "udp", "udpbcast", "tcp", "tcpin")
URL_FORMS = "udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or a serial device such as /dev/ttyAMA0"


def check_url(url: str) -> Literal["network", "serial"]:
    """Which kind of link ``url`` names; LinkError, naming ``link.url`` and the value, unless it can
    be opened: a network endpoint whose host resolves (pymavlink resolves a ``udpout`` host only at
    the first send and drops every packet if it cannot) and whose port is a port number, or an
    existing serial device."""
    scheme, colon, rest = url.partition(":")
    if colon and scheme in NETWORK_SCHEMES:
        host, colon, port_text = rest.rpartition(":")
        if not colon or not host or not port_text.isdigit() or not 0 < int(port_text) < 65536:
            raise LinkError(f"link.url: {url!r}: expected {scheme}:HOST:PORT with a port 1-65535")
        kind = socket.SOCK_STREAM if scheme.startswith("tcp") else socket.SOCK_DGRAM
        try:
            socket.getaddrinfo(host, int(port_text), socket.AF_INET, kind)  # pymavlink's sockets are IPv4
        except (socket.gaierror, UnicodeError) as err:
            reason = err.strerror if isinstance(err, socket.gaierror) else str(err)
            raise LinkError(f"link.url: {url!r}: cannot resolve host {host!r} ({reason})") from err
        return "network"
    if colon and "/" not in scheme:
        raise LinkError(f"link.url: {url!r}: unknown scheme {scheme!r}; expected {URL_FORMS}")
    try:
        mode = os.stat(url).st_mode
    except OSError as err:
        raise LinkError(f"link.url: {url!r}: no such serial device ({err.strerror}); expected {URL_FORMS}") from err
    if not stat.S_ISCHR(mode):
        raise LinkError(f"link.url: {url!r}: not a serial device (not a character device); expected {URL_FORMS}")
    if ":" in url:  # pymavlink would take it for HOST:PORT
        raise LinkError(f"link.url: {url!r}: a serial device name with ':' cannot be opened; use its /dev/tty* name")
    if importlib.util.find_spec("serial") is None:
        raise LinkError(f"link.url: {url!r}: a serial link needs pyserial, which is not installed")
    return "serial"


@dataclass
class LinkCounters:
    received: int = 0
    bad_data: int = 0  # garbage bytes, CRC errors, unsigned or badly signed packets
    rejected_signature: int = 0
    malformed: int = 0  # decoded but nonsensical (NaN, out of range), counted by handlers
    handler_failed: int = 0  # a handler raised something else: a bug, logged with its traceback
    unsendable: int = 0  # a field did not fit its wire type: the message was not sent
    sent: int = 0


def log_counted(logger: logging.Logger, n: int, msg: str, *args: object, exc_info: bool = False) -> None:
    """Log the ``n``-th occurrence of a recurring problem: the first few in full, then one in a
    hundred, so that a noisy link cannot flood the log."""
    level = logging.WARNING if n <= 5 or n % 100 == 0 else logging.DEBUG
    logger.log(level, msg, *args, exc_info=exc_info and level == logging.WARNING)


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
        self._encoders: dict[int, Any] = {}  # component id -> its own MAVLink encoder (own sequence)
        self.last_autopilot_heartbeat_s: float | None = None
        self.active = False  # heartbeats say MAV_STATE_BOOT until the owner calls set_active()

    def set_active(self, active: bool = True) -> None:
        """Heartbeats from now on say MAV_STATE_ACTIVE (models loaded, camera open): an autopilot
        or ground station must not start the camera protocol against a component still booting."""
        self.active = active

    def on(self, msg_type: str, handler: Handler) -> None:
        self._handlers.setdefault(msg_type, []).append(handler)

    def open(self) -> None:
        """Check the URL and the signing key, then open; LinkError naming the key and value if not."""
        mu = mavutil()
        cfg = self.config
        check_url(cfg.url)
        key = signing_key(cfg)
        try:
            self.conn = mu.mavlink_connection(cfg.url, baud=cfg.baud, source_system=cfg.system_id,
                                              source_component=cfg.component_id, dialect="common",
                                              autoreconnect=True)
        except Exception as err:  # pymavlink raises OSError, SerialException, ValueError
            raise LinkError(f"link.url: {cfg.url!r}: cannot open ({err})") from err
        self.mav = mu.mavlink
        if key is not None:
            self.conn.setup_signing(key, sign_outgoing=True, allow_unsigned_callback=self._allow_unsigned,
                                    link_id=cfg.signing_link_id)
        self._encoders = {}
        self._encoder(cfg.camera_component_id)
        log.info("link %s open as system %d components %d and %d%s", cfg.url, cfg.system_id, cfg.component_id,
                 cfg.camera_component_id, ", signed" if key is not None else "")

    def _encoder(self, component: int) -> Any:
        """The MAVLink encoder that sends as ``component``: the connection's own for our component,
        one more per other component, writing to the same connection. Each keeps its own sequence
        number; all share the connection's signing state (key, link id and one rising timestamp)."""
        if component == self.config.component_id:
            return self.conn.mav
        enc = self._encoders.get(component)
        if enc is None:
            enc = self.mav.MAVLink(self.conn, srcSystem=self.config.system_id, srcComponent=component)
            self._encoders[component] = enc
        enc.signing = self.conn.mav.signing  # the connection may have replaced its encoder (protocol switch)
        return enc

    def _allow_unsigned(self, mav: Any, msg_id: int) -> bool:
        return msg_id == self.mav.MAVLINK_MSG_ID_RADIO_STATUS

    def start(self) -> None:
        if self.conn is None:
            self.open()
        self._thread = threading.Thread(target=self._run, name="mavlink", daemon=True)
        self._thread.start()

    def send(self, msg: MavMessage, component: int | None = None) -> bool:
        """Send ``msg`` (a pymavlink message object) as our component (or ``component``); False if
        it was not sent: link closed or down, or a field that does not fit its wire type (counted
        as ``unsendable``: never raised, so that no value from outside can end the caller's loop)."""
        with self._send_lock:
            if self.conn is None:
                return False
            try:
                self._encoder(component or self.config.component_id).send(msg)
            except (struct.error, OverflowError, TypeError, ValueError) as err:  # from the field packing
                self.counters.unsendable += 1
                log_counted(log, self.counters.unsendable, "link: %s not sent, a field does not fit (%d so far): %s",
                            msg.get_type(), self.counters.unsendable, err)
                return False
            except OSError as err:  # peer not up yet (udpout ECONNREFUSED) or link down
                log.debug("link send %s failed: %s", msg.get_type(), err)
                return False
            self.counters.sent += 1
            return True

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
                log_counted(log, self.counters.malformed, "link: ignored malformed %s (%d so far): %s",
                            mtype, self.counters.malformed, err)
            except Exception:  # a bug in a handler: one packet must not end the link thread
                self.counters.handler_failed += 1
                log_counted(log, self.counters.handler_failed, "link: handler for %s failed (%d so far)",
                            mtype, self.counters.handler_failed, exc_info=True)

    def from_autopilot(self, msg: MavMessage) -> bool:
        return (msg.get_srcSystem() == self.config.system_id
                and msg.get_srcComponent() == self.config.autopilot_component_id)

    def join(self, timeout_s: float = 2.0) -> None:
        """Wait for the I/O thread to end (it closes the connection); if it never started, close here."""
        if self._thread is not None:
            self._thread.join(timeout_s)
        else:
            self.close()

    def close(self) -> None:
        conn, self.conn = self.conn, None
        if conn is not None:
            try:
                conn.close()
            except OSError:
                pass


def finite(*values: float) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)
