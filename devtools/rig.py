"""The flight rig: the simulated autopilot and the onboard service as processes on free loopback
ports, sharing one out folder. ``barkscan fly-sim`` and the service tests drive it.

The service is the real one (``runtime.service``), started by ``devtools.sim_service`` with the
simulated camera (``devtools.sim_source``) in place of the GigE camera. Its onboard config is the
flight's ``flight.yml``; the simulated world the camera and autopilot share is ``world.yml``.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import yaml

PROJECT_ROOT = Path(__file__).resolve().parent.parent


def free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def _merged(a: dict, b: dict) -> dict:
    out = dict(a)
    for key, value in b.items():
        out[key] = _merged(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


class FlightRig:
    """Autopilot sim + service processes on free loopback ports, sharing one out folder.

    The service runs the real Pipeline of the embedded default config: its trunk model
    (segmentation.model), hole detector and classifier calibration, named by absolute path in the
    written ``flight.yml``; ``classifier`` replaces the calibration file. The shipped calibration
    is fitted on full-size frames while the sim camera renders at half size: a fit on half-size
    frames (60 training trees) measured worse on 40 held-out half-size trees (YOLOv7 Brier 0.139
    vs 0.121), so the flight keeps the shipped one. The sim scene is the
    simulator's own unless pinned: ``lighting`` ("drawn" = per frame, or one light for every
    frame) and ``infested_density_per_m2`` (None = the simulator's 15-400 holes/m2 draw).
    ``signing`` signs the link with a random key (``key``, hex); ``signing_passphrase`` with the
    key of a passphrase, which the service reads from ``link.signing_passphrase_file`` as a
    ground station's `signing setup PASSPHRASE` derives it (``key`` then holds that key, hex)."""

    def __init__(self, out: Path, trees: int = 6, seed: int = 0, images: int = 3,
                 signing: bool = False, garbage: bool = False, armed: bool = True, nack_first: int = 0,
                 classifier: Path | None = None, extra: dict | None = None, hold_s: float = 20.0,
                 tree_marker: str = "capture", lighting: str = "drawn",
                 infested_density_per_m2: float | None = None, lose_start: tuple[int, ...] = (),
                 outages: tuple[tuple[float, float], ...] = (),
                 outage_at_start: tuple[tuple[int, float], ...] = (),
                 outage_at_report: tuple[tuple[int, float], ...] = (),
                 signing_passphrase: str | None = None) -> None:
        from runtime.config import DEFAULT_CONFIG, load_config

        base = load_config(None)  # paths resolved against the project root
        self.out = Path(out).resolve()  # the config written here names absolute paths
        self.out.mkdir(parents=True, exist_ok=True)
        self.trees, self.seed, self.images = trees, seed, images
        self.companion_port, self.gcs_port = free_udp_port(), free_udp_port()
        self.key: Path | None = None
        self.passphrase_file: Path | None = None
        if signing_passphrase is not None:  # as a ground station sets it up: the service reads the passphrase
            from runtime.edges.link.connection import passphrase_key

            self.passphrase_file = self.out / "signing.passphrase"
            self.passphrase_file.write_text(signing_passphrase + "\n")
            self.key = self.out / "signing.key"  # its key, for the autopilot and a pymavlink ground station
            self.key.write_text(passphrase_key(signing_passphrase).hex())
        elif signing:
            self.key = self.out / "signing.key"
            self.key.write_text(os.urandom(32).hex())
        self.garbage, self.nack_first, self.hold_s = garbage, nack_first, hold_s
        self.lose_start = tuple(lose_start)  # trees whose IMAGE_START_CAPTURE the autopilot never delivers
        self.outages = tuple(outages)  # (at_s, length_s) after the autopilot's start: the link is down
        self.outage_at_start = tuple(outage_at_start)  # (tree, length_s): down as that tree's START goes out
        self.outage_at_report = tuple(outage_at_report)  # (tree, length_s): down as that tree's report arrives
        self.tree_marker = tree_marker
        self.config = self.out / "flight.yml"
        cfg: dict[str, Any] = {
            "intrinsics": str(base.intrinsics),
            "segmentation": {"model": str(base.segmentation.model)},
            "holes": {"yolov7": {"model": str(base.holes.yolov7.model)},
                      "fusion": {"yolov7_model": str(base.holes.fusion.yolov7_model or base.holes.yolov7.model)}},
            "classifier": {"calibration": str(Path(classifier).resolve() if classifier
                                              else base.classifier.calibration)},
            "store": {"path": str(self.out / "barkscan.sqlite")},
            "link": {"url": f"udpout:127.0.0.1:{self.companion_port}", "tree_marker": tree_marker,
                     **({"signing_passphrase_file": str(self.passphrase_file)} if self.passphrase_file
                        else {"signing_key_file": str(self.key)} if self.key else {})},
            "spray": {"armed": armed, "pulse_s": 0.3, "ack_timeout_s": 0.5},
            "service": {"run_key": f"flysim-{seed}", "status_interval_s": 1.0,
                        **({"max_images_per_tree": images} if tree_marker == "mission" else {})},
        }
        self.world = self.out / "world.yml"
        self.world.write_text(yaml.safe_dump({"trees": trees, "seed": seed, "lighting": lighting,
                                              "infested_density_per_m2": infested_density_per_m2,
                                              "clean_healthy_bark": False}, sort_keys=False))
        for section, values in (extra or {}).items():
            cfg.setdefault(section, {}).update(values)
        # every other key as in the embedded default (the calibration was fitted with its MSER settings)
        cfg = _merged(yaml.safe_load(DEFAULT_CONFIG.read_text()), cfg)
        self.config.write_text(yaml.safe_dump(cfg, sort_keys=False))
        self.autopilot: subprocess.Popen | None = None
        self.service: subprocess.Popen | None = None
        self.summary = self.out / "autopilot.json"
        self.service_starts = 0

    def _popen(self, args: list[str], log_name: str, env: dict | None = None) -> subprocess.Popen:
        env = dict(os.environ, PYTHONUNBUFFERED="1", OMP_NUM_THREADS="1", **(env or {}))
        log = open(self.out / log_name, "ab")
        try:
            return subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, cwd=PROJECT_ROOT, env=env,
                                    start_new_session=True)
        finally:
            log.close()

    def start_autopilot(self) -> None:
        args = [sys.executable, "-m", "devtools.autopilot_sim", "--listen", f"udpin:127.0.0.1:{self.companion_port}",
                "--gcs", f"udpout:127.0.0.1:{self.gcs_port}", "--trees", str(self.trees), "--seed", str(self.seed),
                "--images", str(self.images), "--hold", str(self.hold_s), "--summary", str(self.summary)]
        args += ["--key", str(self.key)] if self.key else []
        args += ["--garbage"] if self.garbage else []
        args += ["--nack-first", str(self.nack_first)] if self.nack_first else []
        args += [a for k in self.lose_start for a in ("--lose-start", str(k))]
        args += [a for at, length in self.outages for a in ("--outage", f"{at}:{length}")]
        args += [a for k, length in self.outage_at_start for a in ("--outage-at-start", f"{k}:{length}")]
        args += [a for k, length in self.outage_at_report for a in ("--outage-at-report", f"{k}:{length}")]
        args += ["--mode", "mission"] if self.tree_marker == "mission" else []
        self.autopilot = self._popen(args, "autopilot.log")

    def start_service(self, env: dict | None = None) -> None:
        self.service_starts += 1
        self.service = self._popen([sys.executable, "-m", "devtools.sim_service", "--config", str(self.config),
                                    "--world", str(self.world)], "service.log", env)

    def kill_service(self) -> None:
        if self.service is not None and self.service.poll() is None:
            os.kill(self.service.pid, signal.SIGKILL)
            self.service.wait(10)

    def valve_off(self, timeout_s: float = 30.0) -> subprocess.CompletedProcess[str]:
        """What systemd's ExecStopPost does after the service exits: ``barkscan valve-off``."""
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        return subprocess.run([sys.executable, "-m", "barkscan", "valve-off", "--config", str(self.config)],
                              capture_output=True, text=True, cwd=PROJECT_ROOT, env=env, timeout=timeout_s)

    def wait_for_log(self, text: str, timeout_s: float, poll_s: float = 0.01) -> bool:
        """True once ``text`` appears in the service log (within ``timeout_s``)."""
        end = time.monotonic() + timeout_s
        log = self.out / "service.log"
        while time.monotonic() < end:
            if log.is_file() and text in log.read_text(errors="replace"):
                return True
            time.sleep(poll_s)
        return False

    def stop_service(self, timeout_s: float = 20.0) -> int | None:
        if self.service is None:
            return None
        if self.service.poll() is None:
            self.service.send_signal(signal.SIGTERM)
        try:
            return self.service.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.kill_service()
            return None

    def wait_autopilot(self, timeout_s: float, watch_service: bool = True) -> dict:
        """The autopilot's summary once its mission is flown; RuntimeError if the service dies or
        the autopilot ends without a summary (with the tail of its log)."""
        if self.autopilot is None:
            raise RuntimeError("the autopilot is not running (start_autopilot first)")
        end = time.monotonic() + timeout_s
        while self.autopilot.poll() is None:
            if watch_service and self.service is not None and self.service.poll() is not None:
                tail = (self.out / "service.log").read_text(errors="replace").splitlines()[-5:]
                raise RuntimeError(f"the service exited with {self.service.returncode}: " + " | ".join(tail))
            if time.monotonic() > end:
                raise TimeoutError(f"the mission did not end within {timeout_s:.0f} s")
            time.sleep(0.2)
        if self.autopilot.returncode != 0 or not self.summary.is_file():
            tail = (self.out / "autopilot.log").read_text(errors="replace").splitlines()[-5:]
            raise RuntimeError(f"the autopilot exited with {self.autopilot.returncode} and no summary: "
                               + " | ".join(tail))
        return json.loads(self.summary.read_text())

    def cleanup(self) -> None:
        for p in (self.service, self.autopilot):
            if p is not None and p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                p.wait(10)

    def results(self) -> dict:
        """From the store, by tree number: diagnoses (state, cm, usable images, frames) and spray outcomes."""
        db = sqlite3.connect(self.out / "barkscan.sqlite")
        run = f"flysim-{self.seed}"
        diags = {int(t): (s, c, i, n) for t, s, c, i, n in db.execute(
            "SELECT tree_id, state, confidence, images, frames_total FROM diagnoses WHERE run_key=?", (run,))}
        try:
            sprays = {int(t): o for t, o in db.execute("SELECT tree_id, outcome FROM spray WHERE run_key=?", (run,))}
        except sqlite3.OperationalError:
            sprays = {}
        frames = db.execute("SELECT COUNT(*) FROM frames WHERE run_key=?", (run,)).fetchone()[0]
        db.close()
        return {"diagnoses": diags, "sprays": sprays, "frames": frames}


