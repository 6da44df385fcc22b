"""What starts a new mission, as the companion computer sees it on the link.

- **An upload.** MISSION_CURRENT's extension field ``mission_id`` (uint32, MAVLink common since
  2023; ArduPilot 4.5+, PX4 1.14+) is a checksum of the mission plan on the vehicle, 0 when the
  autopilot does not support it or holds no mission: when it changes, a new mission was uploaded.
  Where the autopilot routes the upload traffic to the companion, a MISSION_ACK from the autopilot
  accepting a mission (type MAV_MISSION_ACCEPTED, mission_type MAV_MISSION_TYPE_MISSION) that
  follows a ground station's MISSION_COUNT to it says the same, sooner, with the new id in its
  extension ``opaque_id`` (0 on autopilots without ids).
- **An operator command.** COMMAND_LONG MAV_CMD_USER_1 (31010, "user defined") sent to the onboard
  computer's component (``link.component_id``, 191) with param1 = 1: "start a new mission record
  here". Answered with COMMAND_ACK ACCEPTED, or DENIED when ``service.run_key`` fixes the run key.
  A resend (confirmation > 0) within ``RESEND_S`` of an accepted one is acknowledged again and
  starts nothing more. MAVProxy: ``command_long 31010 1`` with ``set target_component 191``.

The pymavlink of this project (2.4.50) was generated before these extension fields existed, so
they are read from the packet's payload bytes where its message object lacks them (MAVLink 2
puts extensions after the base fields, in declaration order, and trims trailing zero bytes).
Events are handed to the processing thread by ``poll``.
"""

from __future__ import annotations

import logging
import struct
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from runtime.edges.link.connection import Link, MavMessage
from runtime.edges.link.report import clip_statustext

log = logging.getLogger(__name__)

MAV_CMD_USER_1 = 31010
MAV_MISSION_ACCEPTED = 0
MAV_MISSION_TYPE_MISSION = 0
MAV_RESULT_ACCEPTED, MAV_RESULT_DENIED, MAV_RESULT_UNSUPPORTED = 0, 2, 3
RESEND_S = 5.0  # a COMMAND_LONG resent within this after one we accepted is that same command
UPLOAD_WINDOW_S = 60.0  # a MISSION_ACK counts as an upload's end this long after its MISSION_COUNT
# byte offsets of the uint32 extension fields in the MAVLink 2 payload
MISSION_CURRENT_MISSION_ID = 6  # after seq, total (uint16), mission_state, mission_mode (uint8)
MISSION_ACK_OPAQUE_ID = 4  # after target_system, target_component, type, mission_type (uint8)


@dataclass(frozen=True)
class MissionEvent:
    kind: Literal["seen", "upload", "operator"]
    mission_id: int | None  # None: the autopilot gives none (0 on the wire)
    items: int | None = None
    t_s: float = 0.0


def extension_u32(msg: MavMessage, name: str, offset: int) -> int:
    """Extension field ``name`` (uint32) of ``msg``: the attribute where pymavlink knows it, else
    the 4 payload bytes at ``offset`` (zero where MAVLink 2 trimmed them, or in a MAVLink 1 packet)."""
    value = getattr(msg, name, None)
    if isinstance(value, int):
        return value
    buf = bytes(msg.get_msgbuf() or b"")
    if len(buf) < 10 or buf[0] != 0xFD:  # MAVLink 1 carries no extensions
        return 0
    payload = buf[10:10 + buf[1]]
    word = payload[offset:offset + 4].ljust(4, b"\0")
    return int(struct.unpack("<I", word)[0])


class MissionWatcher:
    """Watches the link (its thread) for mission changes and operator commands."""

    def __init__(self, link: Link, fixed_run_key: bool = False,
                 report: Callable[[str, str], None] = lambda text, severity: None) -> None:
        self.link, self.fixed, self.report = link, fixed_run_key, report
        self._lock = threading.Lock()
        self._events: list[MissionEvent] = []
        self._seen: tuple[int | None, int | None] | None = None  # (mission_id, items) last seen
        self._count_t: float | None = None  # a MISSION_COUNT to the autopilot, when
        self._accepted_t: float | None = None
        link.on("MISSION_CURRENT", self.on_mission_current)
        link.on("MISSION_COUNT", self.on_mission_count)
        link.on("MISSION_ACK", self.on_mission_ack)
        link.on("COMMAND_LONG", self.on_command)

    def _post(self, event: MissionEvent) -> None:
        with self._lock:
            self._events.append(event)

    def poll(self) -> list[MissionEvent]:
        with self._lock:
            events, self._events = self._events, []
        return events

    def on_mission_current(self, msg: MavMessage, t: float) -> None:
        if not self.link.from_autopilot(msg):
            return
        mission_id = extension_u32(msg, "mission_id", MISSION_CURRENT_MISSION_ID) or None
        total = msg.total if isinstance(msg.total, int) and 0 < msg.total < 0xFFFF else None
        if self._seen != (mission_id, total):
            self._seen = (mission_id, total)
            self._post(MissionEvent("seen", mission_id, total, t))

    def on_mission_count(self, msg: MavMessage, t: float) -> None:
        c = self.link.config
        if (msg.target_system == c.system_id and msg.target_component in (0, c.autopilot_component_id)
                and msg.get_srcSystem() != c.system_id and getattr(msg, "mission_type", 0) == MAV_MISSION_TYPE_MISSION):
            self._count_t = t  # a ground station starts an upload to the autopilot

    def on_mission_ack(self, msg: MavMessage, t: float) -> None:
        if not self.link.from_autopilot(msg) or self._count_t is None or t - self._count_t > UPLOAD_WINDOW_S:
            return
        if msg.type != MAV_MISSION_ACCEPTED or getattr(msg, "mission_type", 0) != MAV_MISSION_TYPE_MISSION:
            return
        self._count_t = None
        mission_id = extension_u32(msg, "opaque_id", MISSION_ACK_OPAQUE_ID) or None
        log.info("mission upload accepted by the autopilot (mission id %s)",
                 f"{mission_id:08x}" if mission_id is not None else "not given")
        self._post(MissionEvent("upload", mission_id, None, t))

    def on_command(self, msg: MavMessage, t: float) -> None:
        c = self.link.config
        if msg.command != MAV_CMD_USER_1 or msg.target_system not in (0, c.system_id) \
                or msg.target_component != c.component_id:
            return
        resend = msg.confirmation > 0 and self._accepted_t is not None and t - self._accepted_t < RESEND_S
        if self.fixed:
            result = MAV_RESULT_DENIED
            self.report(clip_statustext("new mission refused: service.run_key is fixed"), "warning")
        elif msg.param1 != 1:
            result = MAV_RESULT_UNSUPPORTED  # param1 1 is the one action defined
        else:
            result = MAV_RESULT_ACCEPTED
            if not resend:
                self._accepted_t = t
                self._post(MissionEvent("operator", self._seen[0] if self._seen else None,
                                        self._seen[1] if self._seen else None, t))
        m = self.link.mav
        self.link.send(m.MAVLink_command_ack_message(MAV_CMD_USER_1, result, 0, 0, msg.get_srcSystem(),
                                                     msg.get_srcComponent()))
