"""A simulated autopilot, run as its own process: ``python -m devtools.autopilot_sim ...``.

It is a plain pymavlink endpoint (system 1, component 1) on the companion's link. It flies a
mission north along a row of trees (``World``), hovers at each tree, drives the companion's
camera component with MAV_CMD_IMAGE_START_CAPTURE / STOP_CAPTURE (resent until acknowledged),
streams DISTANCE_SENSOR (forward LiDAR, cm), LOCAL_POSITION_NED, GLOBAL_POSITION_INT, ATTITUDE
and MISSION_CURRENT (with the MAVLink 2 extension ``mission_id``: a checksum of the mission on
board, new with every upload, as ArduPilot 4.5+ and PX4 send it), acknowledges the spray
actuator commands and records them, and routes every
companion message to the ground-station port like a real autopilot does. ``--garbage`` also sends
random bytes and malformed messages. ``--missions N`` flies the row N times, each as a new
mission: after one ends the sim "uploads" the next (a new mission_id, items numbered from 0
again) and flies the same trees from the start of the row, as an afternoon mission over the
morning's stand would; ``--upload-at TREE`` uploads a new mission while TREE is photographed
and flies on from the same item. At the end it writes a JSON summary (``--summary``).
Dev/test only: nothing onboard imports it.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import struct
import sys
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

HOME_LAT, HOME_LON = 49.9, 14.3  # a spruce stand somewhere in Bohemia
# MISSION_CURRENT with its extensions: seq, total, mission_state, mission_mode, mission_id, fence_id,
# rally_points_id (pymavlink 2.4.50's common.xml predates the last three)
MISSION_CURRENT_EXT = struct.Struct("<HHBBIII")
MISSION_STATE_ACTIVE = 3


def mission_id_for(seed: int, mission: int) -> int:
    """The sim's mission checksum of mission ``mission`` (1-based): a CRC32, never 0 (0 = no id)."""
    return zlib.crc32(f"barkscan sim mission {seed} {mission}".encode()) or 1


@dataclass(frozen=True)
class World:
    """Trees in a row along north: tree k (1-based) at north k*spacing, ``distance_m`` east."""

    trees: int = 6
    seed: int = 0
    spacing_m: float = 6.0
    distance_m: float = 1.5

    def north(self, k: int) -> float:
        return k * self.spacing_m

    def infested(self) -> list[int]:
        """Which trees are infested: every other tree, shuffled by the seed, at least one of each."""
        rng = random.Random(self.seed)
        ks = list(range(1, self.trees + 1))
        rng.shuffle(ks)
        n = max(1, self.trees // 2) if self.trees > 1 else 1
        return sorted(ks[:n])

    def tree_in_view(self, north_m: float, half_width_m: float = 0.4) -> int | None:
        k = round(north_m / self.spacing_m)
        return k if 1 <= k <= self.trees and abs(north_m - self.north(k)) <= half_width_m else None


def _args(argv):
    p = argparse.ArgumentParser(prog="autopilot_sim", description=__doc__.split("\n")[0])
    p.add_argument("--listen", required=True, help="companion link, e.g. udpin:127.0.0.1:14540")
    p.add_argument("--gcs", default=None, help="ground station, e.g. udpout:127.0.0.1:14550")
    p.add_argument("--trees", type=int, default=6)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--spacing", type=float, default=6.0)
    p.add_argument("--distance", type=float, default=1.5)
    p.add_argument("--speed", type=float, default=6.0, help="m/s between trees")
    p.add_argument("--images", type=int, default=3, help="images per tree before STOP_CAPTURE")
    p.add_argument("--interval", type=float, default=0.2, help="IMAGE_START_CAPTURE interval, s")
    p.add_argument("--hold", type=float, default=8.0, help="max s to hover at a tree for its report")
    p.add_argument("--mode", choices=("capture", "mission"), default="capture")
    p.add_argument("--key", type=Path, default=None, help="MAVLink signing key file")
    p.add_argument("--garbage", action="store_true", help="also send garbage and malformed messages")
    p.add_argument("--nack-first", type=int, default=0, help="ignore the first N spray commands (no ACK)")
    p.add_argument("--outage", action="append", default=[], metavar="AT:LEN",
                   help="the companion link is down (nothing in, nothing out) for LEN s from AT s after start")
    p.add_argument("--outage-at-start", action="append", default=[], metavar="TREE:LEN",
                   help="the companion link goes down for LEN s just as this tree's START is first sent")
    p.add_argument("--outage-at-report", action="append", default=[], metavar="TREE:LEN",
                   help="the companion link goes down for LEN s as soon as this tree's report arrives")
    p.add_argument("--lose-start", type=int, action="append", default=[], metavar="TREE",
                   help="never deliver IMAGE_START_CAPTURE for this tree (every copy lost on the link)")
    p.add_argument("--missions", type=int, default=1, help="fly the row this many times, each a new mission upload")
    p.add_argument("--upload-at", type=int, default=None, metavar="TREE",
                   help="upload a new mission (new mission_id, same items) once TREE's first image is taken")
    p.add_argument("--wait-camera", type=float, default=60.0, help="s to wait for the camera heartbeat")
    p.add_argument("--summary", type=Path, default=None)
    return p.parse_args(argv)


class Autopilot:
    def __init__(self, a) -> None:
        from runtime.edges.link.connection import mavutil as mavlink2
        from runtime.edges.link.connection import read_signing_key

        mavutil = mavlink2()

        self.a = a
        self.world = World(a.trees, a.seed, a.spacing, a.distance)
        self.m = mavutil.mavlink
        self.comp = mavutil.mavlink_connection(a.listen, source_system=1, source_component=1, dialect="common")
        self.gcs = (mavutil.mavlink_connection(a.gcs, source_system=1, source_component=1, dialect="common")
                    if a.gcs else None)
        if a.key:
            key = read_signing_key(a.key)
            self.comp.setup_signing(key, sign_outgoing=True, link_id=2)
            if self.gcs:
                self.gcs.setup_signing(key, sign_outgoing=True, link_id=3)
        self.t0 = time.monotonic()
        self.north = 0.0
        self.seq = 0
        self.camera_seen: float | None = None
        self.camera_gap = False
        self.acks: dict[int, int] = {}
        self.images = 0
        self.reported: set[int] = set()  # trees of the mission in flight whose TREE value arrived
        self.spray_cmds: list[dict] = []
        self.texts: list[str] = []
        self.mission = 1
        self.mission_id = mission_id_for(a.seed, 1)
        self.mission_from = (0, 0)  # (texts, spray_cmds) before the mission in flight began
        self.missions: list[dict] = []
        self.uploads: list[dict] = []  # --upload-at: the mission uploaded mid-tree
        self.current_tree: int | None = None
        self.nacked = 0
        self.next_tel = 0.0
        self.next_hb = 0.0
        self.next_garbage = 0.0
        self.rng = random.Random(a.seed + 99)
        self.outages = [tuple(float(v) for v in o.split(":", 1)) for o in a.outage]
        self.dropped = 0  # messages lost to the outages, both ways
        send = self.comp.write

        def write(buf: bytes) -> None:  # every send to the companion passes here
            if self.link_down():
                self.dropped += 1
                return
            send(buf)

        self.comp.write = write

    def link_down(self) -> bool:
        t = time.monotonic() - self.t0
        return any(at <= t < at + length for at, length in self.outages)

    def ms(self) -> int:
        return int((time.monotonic() - self.t0) * 1000)

    # --- the world as the sensors see it ----------------------------------------------------
    def telemetry(self) -> None:
        m, c = self.m, self.comp
        k = self.world.tree_in_view(self.north)
        dist_cm = int(self.world.distance_m * 100) if k else 4000
        c.mav.distance_sensor_send(self.ms(), 10, 4000, dist_cm, m.MAV_DISTANCE_SENSOR_LASER, 0,
                                   m.MAV_SENSOR_ROTATION_NONE, 255)
        c.mav.local_position_ned_send(self.ms(), self.north, 0.0, -1.5, 0.0, 0.0, 0.0)
        c.mav.attitude_send(self.ms(), 0.0, 0.0, math.pi / 2, 0.0, 0.0, 0.0)  # camera looks east
        lat = HOME_LAT + self.north / 111_320.0
        c.mav.global_position_int_send(self.ms(), int(lat * 1e7), int(HOME_LON * 1e7), 301_500, 1_500,
                                       0, 0, 0, 9000)
        self.mission_current()

    def mission_current(self) -> None:
        """MISSION_CURRENT with the mission_id extension, packed here (the dialect lacks the field)."""
        m, c = self.m, self.comp
        msg = m.MAVLink_mission_current_message(self.seq, self.world.trees + 2, MISSION_STATE_ACTIVE, 1)
        payload = MISSION_CURRENT_EXT.pack(self.seq, self.world.trees + 2, MISSION_STATE_ACTIVE, 1, self.mission_id,
                                           0, 0)
        msg.pack = lambda mav, force_mavlink1=False: msg._pack(mav, msg.crc_extra, payload,
                                                               force_mavlink1=force_mavlink1)
        c.mav.send(msg)

    def heartbeat(self) -> None:
        m = self.m
        for conn in (self.comp, self.gcs):
            if conn is not None:
                conn.mav.heartbeat_send(m.MAV_TYPE_QUADROTOR, m.MAV_AUTOPILOT_PX4,
                                        m.MAV_MODE_FLAG_SAFETY_ARMED | m.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
                                        0, m.MAV_STATE_ACTIVE)

    def garbage(self) -> None:
        """Random bytes, a bad CRC, and well-formed messages that make no sense."""
        m, c = self.m, self.comp
        c.write(bytes(self.rng.randrange(256) for _ in range(self.rng.randrange(5, 300))))
        msg = m.MAVLink_local_position_ned_message(self.ms(), self.north, 0.0, -1.5, 0, 0, 0)
        buf = bytearray(msg.pack(c.mav))
        buf[-3] ^= 0xFF  # corrupt the checksum
        c.write(bytes(buf))
        c.write(bytes(buf[: len(buf) // 2]))  # truncated
        c.mav.local_position_ned_send(self.ms(), float("nan"), 0.0, -1.5, 0, 0, 0)
        c.mav.distance_sensor_send(self.ms(), 10, 4000, 9000, 0, 0, 0, 255)  # above its own maximum
        c.mav.attitude_send(self.ms(), float("inf"), 0.0, 0.0, 0, 0, 0)
        c.mav.command_long_send(1, 100, 2000, 0, 0, float("nan"), -5, 0, 0, 0, 0)  # nonsense capture
        c.mav.command_long_send(1, 100, 31999, 0, 0, 0, 0, 0, 0, 0, 0)  # a command nobody knows
        c.mav.statustext_send(6, b"\xff\xfe not text")
        c.mav.command_long_send(1, 42, 2001, 0, 0, 0, 0, 0, 0, 0, 0)  # STOP for another component
        if self.a.key:  # an unsigned STOP_CAPTURE would end the tree early if it were accepted
            enc = m.MAVLink(None, srcSystem=1, srcComponent=1)
            c.write(enc.command_long_encode(1, 100, 2001, 0, 0, 0, 0, 0, 0, 0, 0).pack(enc))

    # --- receiving ----------------------------------------------------------------------------
    def pump(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            now = time.monotonic()
            if now >= self.next_tel:
                self.telemetry()
                self.next_tel = now + 0.05
            if now >= self.next_hb:
                self.heartbeat()
                self.next_hb = now + 1.0
            if self.a.garbage and now >= self.next_garbage and self.camera_seen:
                self.garbage()
                self.next_garbage = now + 0.5
            if self.camera_seen and now - self.camera_seen > 2.0:
                self.camera_gap = True
            if self.gcs is not None:
                while (g := self.gcs.recv_msg()) is not None:
                    if g.get_type() != "BAD_DATA" and g.get_srcSystem() != 1:
                        self.comp.write(g.get_msgbuf())  # route the ground station's commands
            msg = self.comp.recv_match(blocking=True, timeout=min(0.02, max(0.0, end - now)))
            if msg is not None and self.link_down():
                self.dropped += 1
            elif msg is not None:
                self.handle(msg)
            if time.monotonic() >= end:
                return

    def handle(self, msg) -> None:
        mtype = msg.get_type()
        if mtype == "BAD_DATA":
            return
        if self.gcs is not None and msg.get_srcSystem() == 1:
            self.gcs.write(msg.get_msgbuf())  # route to the ground station, signature and all
        comp = msg.get_srcComponent()
        if mtype == "HEARTBEAT" and comp == 100:
            if msg.system_status == self.m.MAV_STATE_ACTIVE:  # a booting camera is not up yet
                self.camera_seen = time.monotonic()
        elif mtype == "COMMAND_ACK" and comp == 100:
            self.acks[msg.command] = msg.result
        elif mtype == "CAMERA_IMAGE_CAPTURED":
            self.images += 1
        elif mtype == "NAMED_VALUE_FLOAT" and msg.name == "TREE":
            self.reported.add(int(round(msg.value)))
        elif mtype == "STATUSTEXT":
            self.texts.append(msg.text)
        elif mtype == "COMMAND_LONG" and msg.target_component in (0, 1):
            self.on_command(msg)

    def on_command(self, msg) -> None:
        m = self.m
        if msg.command not in (181, 183, 187):
            self.comp.mav.command_ack_send(msg.command, m.MAV_RESULT_UNSUPPORTED, 0, 0, msg.get_srcSystem(),
                                           msg.get_srcComponent())
            return
        on = (msg.command == 183 and msg.param2 > 1500) or (msg.command == 181 and msg.param2 == 1) or \
             (msg.command == 187 and any(p == 1.0 for p in (msg.param1, msg.param2, msg.param3, msg.param4,
                                                               msg.param5, msg.param6)))
        tree = self.world.tree_in_view(self.north)
        answered = self.nacked >= self.a.nack_first
        self.spray_cmds.append({"t": round(time.monotonic() - self.t0, 3), "mission": self.mission, "tree": tree,
                                "command": msg.command,
                                "param1": msg.param1, "param2": msg.param2,
                                "confirmation": msg.confirmation, "on": on, "acked": answered})
        if not answered:  # as if the ACK were lost: the companion must resend
            self.nacked += 1
            return
        self.comp.mav.command_ack_send(msg.command, m.MAV_RESULT_ACCEPTED, 0, 0, msg.get_srcSystem(),
                                       msg.get_srcComponent())

    # --- the mission ----------------------------------------------------------------------------
    def command(self, command: int, params: list[float], tries: int = 10) -> bool:
        self.acks.pop(command, None)
        for confirmation in range(tries):
            self.comp.mav.command_long_send(1, 100, command, confirmation, *params)
            end = time.monotonic() + 1.0
            while time.monotonic() < end and command not in self.acks:
                self.pump(0.05)
            if command in self.acks:
                return self.acks[command] == 0
        return False

    def fly_to(self, north: float) -> None:
        while abs(self.north - north) > 1e-3:
            step = math.copysign(min(abs(north - self.north), self.a.speed * 0.05), north - self.north)
            self.north += step
            self.pump(0.05)

    def inspect(self, k: int) -> None:
        self.seq = k
        self.fly_to(self.world.north(k))
        self.current_tree = k
        if self.a.mode == "mission":  # no camera commands: the mission item marks the tree
            end = time.monotonic() + self.a.hold
            while k not in self.reported and time.monotonic() < end:
                self.pump(0.05)
            self.settle(k)
            return
        start_images = self.images
        self.camera_gap = False
        for spec in self.a.outage_at_start:
            tree, length = spec.split(":", 1)
            if int(tree) == k:
                self.outages.append((time.monotonic() - self.t0, float(length)))
        if k not in self.a.lose_start:
            self.command(2000, [0, self.a.interval, 0, 0, 0, 0, 0])
        end = time.monotonic() + self.a.hold
        while self.images - start_images < self.a.images and time.monotonic() < end and k not in self.reported:
            self.pump(0.05)
            if k == self.a.upload_at and not self.uploads and self.images > start_images:
                self.upload(k)
            if self.camera_gap and self.camera_seen and time.monotonic() - self.camera_seen < 1.0:
                self.camera_gap = False  # the companion restarted: start this tree's burst again
                self.command(2000, [0, self.a.interval, 0, 0, 0, 0, 0])
        self.command(2001, [0, 0, 0, 0, 0, 0, 0])
        end = max(end, time.monotonic() + 8.0)  # the report follows the burst: wait for it
        while k not in self.reported and time.monotonic() < end:
            self.pump(0.05)
            if self.camera_gap and self.camera_seen and time.monotonic() - self.camera_seen < 1.0:
                self.camera_gap = False
                self.command(2000, [0, self.a.interval, 0, 0, 0, 0, 0])
                self.pump(self.a.images * self.a.interval * 2)
                self.command(2001, [0, 0, 0, 0, 0, 0, 0])
        self.settle(k)

    def upload(self, k: int) -> None:
        """A new mission is uploaded while tree ``k`` is photographed (a new mission_id); the
        autopilot flies on from the same item, as ArduPilot and PX4 do when it is still valid."""
        self.mission += 1
        self.mission_id = mission_id_for(self.a.seed, self.mission)
        self.uploads.append({"tree": k, "mission": self.mission, "mission_id": self.mission_id,
                             "images": self.images})

    def settle(self, k: int) -> None:
        """Hover on after the report while the companion marks an infested tree (on ... off)."""
        for spec in self.a.outage_at_report:
            tree, length = spec.split(":", 1)
            if int(tree) == k:
                self.outages.append((time.monotonic() - self.t0, float(length)))
        self.pump(0.5)
        texts_from, sprays_from = self.mission_from
        if not any(t.startswith(f"tree {k} INFESTED") for t in self.texts[texts_from:]):
            return
        end = time.monotonic() + 6.0
        sprays, texts = self.spray_cmds, self.texts
        while time.monotonic() < end and not any(c["tree"] == k and not c["on"] for c in sprays[sprays_from:]) \
                and not any(t.startswith(f"tree {k} no spray") for t in texts[texts_from:]):
            self.pump(0.05)
        self.pump(0.2)

    def run(self) -> dict:
        end = time.monotonic() + self.a.wait_camera
        while self.camera_seen is None and time.monotonic() < end:
            self.pump(0.1)
        if self.camera_seen is None:
            raise SystemExit("autopilot_sim: no camera heartbeat from the companion")
        for mission in range(1, self.a.missions + 1):
            if mission > 1:  # the next mission is uploaded: a new id, its items from 0, back at the row's start
                self.mission += 1
                self.mission_id = mission_id_for(self.a.seed, self.mission)
                self.north, self.seq = 0.0, 0
                self.mission_from = (len(self.texts), len(self.spray_cmds))
                self.reported = set()
                self.pump(1.0)
            for k in range(1, self.world.trees + 1):
                self.inspect(k)
            self.seq = self.world.trees + 1
            self.fly_to(self.world.north(self.world.trees + 1))
            self.pump(0.5)
            self.missions.append({"mission": self.mission, "mission_id": self.mission_id,
                                  "reported": sorted(self.reported)})
        return {"trees": self.world.trees, "infested": self.world.infested(), "reported": sorted(self.reported),
                "missions": self.missions, "uploads": self.uploads,
                "spray_commands": self.spray_cmds, "texts": self.texts, "images": self.images,
                "outages": self.outages, "dropped": self.dropped}


def main(argv=None) -> int:
    a = _args(sys.argv[1:] if argv is None else argv)
    summary = Autopilot(a).run()
    if a.summary:
        a.summary.write_text(json.dumps(summary, indent=1))
    print(json.dumps({k: summary[k] for k in ("trees", "infested", "reported", "images")}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
