"""The service as a MAVLink camera component (MAV_COMP_ID_CAMERA), so a mission drives it.

Answers MAV_CMD_IMAGE_START_CAPTURE / MAV_CMD_IMAGE_STOP_CAPTURE with COMMAND_ACK (one capture
burst per tree), MAV_CMD_REQUEST_MESSAGE for CAMERA_INFORMATION (flags CAPTURE_IMAGE, without
which ArduPilot will not trigger) and CAMERA_CAPTURE_STATUS, and sends CAMERA_IMAGE_CAPTURED for
every frame it processes. Start and stop become ``CaptureEvent``s for the processing loop, which
decides which tree a frame belongs to. Commands for other components are ignored; a command for
us that we do not implement gets MAV_RESULT_UNSUPPORTED, one with parameters that make no sense
MAV_RESULT_DENIED (and is counted as malformed). A pose whose position does not fit
CAMERA_IMAGE_CAPTURED's integer fields is sent without position (zeros, as MAVLink has it for
unknown) and counted (``position_withheld``).
"""

from __future__ import annotations

import collections
import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from runtime.edges.link.connection import Link, MavMessage, log_counted
from runtime.records import Pose

log = logging.getLogger(__name__)

INT32_MAX = 2**31 - 1
NO_ROTATION = [1.0, 0.0, 0.0, 0.0]  # w, x, y, z


@dataclass(frozen=True)
class CaptureEvent:
    kind: Literal["start", "stop"]
    t_s: float  # time.monotonic() when the command arrived
    mission_seq: int | None
    interval_s: float = 0.0
    total_images: int = 0  # 0 = until stop


class CameraComponent:
    """Answers the camera protocol on ``link``; ``mission_seq()`` names the mission item current now."""

    def __init__(self, link: Link, mission_seq: Callable[[], int | None] = lambda: None) -> None:
        self.link = link
        self.mission_seq = mission_seq
        self._events: collections.deque[CaptureEvent] = collections.deque()
        self._lock = threading.Lock()
        self.capturing = False
        self.image_index = 0
        self.commands = 0
        self.position_withheld = 0  # CAMERA_IMAGE_CAPTURED sent without a position that did not fit
        self._boot = time.monotonic()
        link.on("COMMAND_LONG", self.on_command)

    def _for_us(self, msg: MavMessage) -> bool:
        cfg = self.link.config
        return msg.target_system in (0, cfg.system_id) and msg.target_component in (0, cfg.camera_component_id)

    def _ack(self, msg: MavMessage, result: int) -> None:
        m = self.link.mav
        self.link.send(m.MAVLink_command_ack_message(msg.command, result, 0, 0, msg.get_srcSystem(),
                                                     msg.get_srcComponent()),
                       component=self.link.config.camera_component_id)

    def on_command(self, msg: MavMessage, t: float) -> None:
        if not self._for_us(msg):
            return
        m = self.link.mav
        self.commands += 1
        cmd = msg.command
        if cmd == m.MAV_CMD_IMAGE_START_CAPTURE:
            interval, total = float(msg.param2), float(msg.param3)
            if not (math.isfinite(interval) and interval >= 0 and math.isfinite(total) and 0 <= total < 1e6):
                self._ack(msg, m.MAV_RESULT_DENIED)
                raise ValueError(f"IMAGE_START_CAPTURE with interval {interval} / total {total}")
            self._post(CaptureEvent("start", t, self.mission_seq(), interval, int(total)))
            self.capturing = True
            self._ack(msg, m.MAV_RESULT_ACCEPTED)
        elif cmd == m.MAV_CMD_IMAGE_STOP_CAPTURE:
            self._post(CaptureEvent("stop", t, self.mission_seq()))
            self.capturing = False
            self._ack(msg, m.MAV_RESULT_ACCEPTED)
        elif cmd == m.MAV_CMD_REQUEST_MESSAGE and not math.isfinite(msg.param1):
            self._ack(msg, m.MAV_RESULT_DENIED)
            raise ValueError(f"REQUEST_MESSAGE for message id {msg.param1}")
        elif cmd == m.MAV_CMD_REQUEST_MESSAGE and int(msg.param1) == m.MAVLINK_MSG_ID_CAMERA_INFORMATION:
            self._ack(msg, m.MAV_RESULT_ACCEPTED)
            self.send_information()
        elif cmd == m.MAV_CMD_REQUEST_MESSAGE and int(msg.param1) == m.MAVLINK_MSG_ID_CAMERA_CAPTURE_STATUS:
            self._ack(msg, m.MAV_RESULT_ACCEPTED)
            self.send_capture_status()
        else:
            self._ack(msg, m.MAV_RESULT_UNSUPPORTED)

    def _post(self, event: CaptureEvent) -> None:
        with self._lock:
            self._events.append(event)

    def events_until(self, t_s: float) -> list[CaptureEvent]:
        """Capture events that arrived up to ``t_s`` (a frame's capture time), oldest first."""
        out = []
        with self._lock:
            while self._events and self._events[0].t_s <= t_s:
                out.append(self._events.popleft())
        return out

    def _boot_ms(self) -> int:
        return int((time.monotonic() - self._boot) * 1000) & 0xFFFFFFFF

    def send_information(self) -> None:
        m, cfg = self.link.mav, self.link.config
        vendor = cfg.camera_vendor.encode()[:32].ljust(32, b"\0")
        model = cfg.camera_model.encode()[:32].ljust(32, b"\0")
        self.link.send(m.MAVLink_camera_information_message(
            self._boot_ms(), list(vendor), list(model), 1, 0.0, 0.0, 0.0, 0, 0, 0,
            m.CAMERA_CAP_FLAGS_CAPTURE_IMAGE, 0, b""), component=cfg.camera_component_id)

    def send_capture_status(self) -> None:
        m = self.link.mav
        self.link.send(m.MAVLink_camera_capture_status_message(
            self._boot_ms(), 1 if self.capturing else 0, 0, 0.0, 0, 0.0, self.image_index),
            component=self.link.config.camera_component_id)

    def image_captured(self, pose: Pose | None, ok: bool = True, url: str = "") -> None:
        m = self.link.mav
        position = _position(pose) if pose else (0, 0, 0, 0)
        if position is None:
            position = (0, 0, 0, 0)
            self.position_withheld += 1
            log_counted(log, self.position_withheld, "CAMERA_IMAGE_CAPTURED %d sent without position: %s does "
                        "not fit its fields (%d so far)", self.image_index, pose, self.position_withheld)
        q = _quaternion(pose) if pose else NO_ROTATION
        lat, lon, alt, rel = position
        self.link.send(m.MAVLink_camera_image_captured_message(
            self._boot_ms(), int(time.time() * 1e6), 1, lat, lon, alt, rel, q, self.image_index & INT32_MAX,
            1 if ok else 0, url.encode()[:205]), component=self.link.config.camera_component_id)
        self.image_index += 1


def _position(p: Pose) -> tuple[int, int, int, int] | None:
    """lat, lon (1e-7 degrees), alt (AMSL) and relative altitude (mm), as CAMERA_IMAGE_CAPTURED's
    int32 fields carry them (0 where the pose has none); None if a value is not finite or does not fit."""
    scaled = (p.lat_deg, 1e7), (p.lon_deg, 1e7), (p.alt_m, 1e3), (-p.down_m, 1e3)
    values = []
    for value, scale in scaled:
        if value is None:
            values.append(0)
            continue
        if not math.isfinite(value) or abs(value * scale) > INT32_MAX:
            return None
        values.append(int(value * scale))
    return values[0], values[1], values[2], values[3]


def _quaternion(p: Pose) -> list[float]:
    if not all(math.isfinite(a) for a in (p.roll_rad, p.pitch_rad, p.yaw_rad)):
        return NO_ROTATION
    cr, sr = math.cos(p.roll_rad / 2), math.sin(p.roll_rad / 2)
    cp, sp = math.cos(p.pitch_rad / 2), math.sin(p.pitch_rad / 2)
    cy, sy = math.cos(p.yaw_rad / 2), math.sin(p.yaw_rad / 2)
    return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy]
