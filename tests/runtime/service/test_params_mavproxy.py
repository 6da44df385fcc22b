"""MAVProxy's `param show` / `param set` against the real service (its sim camera, no autopilot):
MAVProxy is the other end of the service's link, as a ground station attached to the companion
computer's serial port would be. What is checked is what MAVProxy's console prints.

The values round-trip (MAVProxy shows what the YAML says, a set is answered with the new
value and taken between trees by the service), a bad value is refused (MAVProxy prints the
service's STATUSTEXT and its own "Failed to set"), the operator's MAV_CMD_USER_1 (`long
MAV_CMD_USER_1 1`) starts a new mission record, and a restart of the service keeps both the set
values and that run.

MAVProxy (1.8.75, the version test_ground_station_mavproxy pins) is run from the venv when it is
installed there (``pip install --no-deps MAVProxy==1.8.75 defusedxml pynmeagps``: its wheel's own
requirements would install opencv-python over the venv's OpenCV); else from that module's
once-per-session install into a temporary folder."""

from __future__ import annotations

import importlib.util
import os
import re
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from devtools.rig import FlightRig
from runtime.params import PARAMS, config_value, encode

pytestmark = pytest.mark.slow

PARAM_LINE = re.compile(r"^(?:MAV> )*(BS_[A-Z_]+)\s+(\S+)\s*$", re.M)


@pytest.fixture
def mavproxy_path(request) -> str:
    """PYTHONPATH for MAVProxy: empty when the venv has it."""
    if importlib.util.find_spec("MAVProxy") is not None:
        return ""
    from tests.runtime.service.test_ground_station_mavproxy import mavproxy_package  # noqa: F401

    return str(request.getfixturevalue("mavproxy_package"))


class Console:
    """MAVProxy as a process: commands on stdin, its console in ``log``."""

    def __init__(self, pythonpath: str, home: Path, master: str) -> None:
        home.mkdir(parents=True, exist_ok=True)  # no mavinit.scr or parameter files of the user's
        self.log = home / "console.log"
        env = dict(os.environ, HOME=str(home), PYTHONUNBUFFERED="1")
        if pythonpath:
            env["PYTHONPATH"] = pythonpath
        args = [sys.executable, "-m", "MAVProxy.mavproxy", f"--master={master}", "--no-state",
                "--target-system=1", "--target-component=191", "--cmd", "set param_ftp 0"]
        with open(self.log, "wb") as out:
            self.proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=out, stderr=subprocess.STDOUT, cwd=home,
                                         env=env, text=True, start_new_session=True)

    def text(self) -> str:
        return self.log.read_text(errors="replace")

    def wait_for(self, pattern: str, timeout_s: float, start: int = 0) -> re.Match[str]:
        regex = re.compile(pattern, re.M)
        end = time.monotonic() + timeout_s
        while True:
            found = regex.search(self.text(), start)
            if found:
                return found
            if self.proc.poll() is not None or time.monotonic() > end:
                pytest.fail(f"MAVProxy printed no {pattern!r} within {timeout_s:.0f} s:\n{self.text()[-3000:]}")
            time.sleep(0.05)

    def command(self, line: str, answer: str, timeout_s: float = 10.0) -> re.Match[str]:
        start = len(self.text())
        assert self.proc.stdin is not None
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()
        return self.wait_for(answer, timeout_s, start)

    def show(self) -> dict[str, str]:
        """`param show BS_*`: param id -> the value as MAVProxy prints it."""
        start = len(self.text())
        self.command("param show BS_*", r"^(?:MAV> )*BS_SPRAY_PULSE\s+\S+\s*$")
        return dict(PARAM_LINE.findall(self.text()[start:]))

    def close(self) -> None:
        if self.proc.stdin is not None and not self.proc.stdin.closed:
            try:
                self.proc.stdin.close()
            except BrokenPipeError:
                pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(10)


def test_mavproxy_param_show_set_refuse_and_a_restart_keeps_them(mavproxy_path, tmp_path):
    rig = FlightRig(tmp_path / "flight", trees=1, extra={"service": {"run_key": ""}})
    from runtime.config import load_config

    yaml = load_config(rig.config)
    console = Console(mavproxy_path, tmp_path / "home", f"udpin:127.0.0.1:{rig.companion_port}")
    db = rig.out / "barkscan.sqlite"
    try:
        rig.start_service()
        console.wait_for(r"Received 7 parameters", 90)  # MAVProxy fetches a new component's list itself

        # what the YAML says, as the service encodes it (REAL32 shown as the float32's double)
        shown = console.show()
        assert {k: float(v) for k, v in shown.items()} == \
            {s.param_id: pytest.approx(encode(s, config_value(yaml, s))) for s in PARAMS}

        console.command("param set BS_CM_INFEST 0.85", r"parameter BS_CM_INFEST|MAV> ", 5)
        console.command("param set BS_DETECTOR 0", r"MAV> ", 5)
        console.command("param set BS_IMG_PER_TREE 5", r"MAV> ", 5)
        assert rig.wait_for_log("parameters applied (detector mser, cm 0.2/0.85, spray armed 0.3s, 5 images", 20)
        console.command("param fetch BS_CM_INFEST", r"BS_CM_INFEST = 0\.8500000")
        console.command("param set BS_EVID_BUDGET 0", r"MAV> ", 5)  # no more evidence: the writer is made again
        assert rig.wait_for_log("evidence: off (evidence.budget_mb 0)", 20)
        shown = console.show()
        assert (float(shown["BS_CM_INFEST"]), shown["BS_DETECTOR"], shown["BS_IMG_PER_TREE"]) == \
            (pytest.approx(0.85, abs=1e-7), "0.0", "5.0")

        # a bad value: refused with the reason; MAVProxy gives up, the value stays
        console.command("param set BS_CM_HEALTHY 0.7", r"AP: BS_CM_HEALTHY: 0\.7 is above the maximum 0\.5$")
        console.wait_for(r"Failed to set BS_CM_HEALTHY to 0\.7", 15)
        assert float(console.show()["BS_CM_HEALTHY"]) == pytest.approx(0.2)
        console.command("param set BS_DETECTOR 3", r"AP: BS_DETECTOR: 3 is not 0 mser/1 yolov7/2 fusion$")

        # the operator starts a new mission record
        console.command("long MAV_CMD_USER_1 1", r"Got COMMAND_ACK: USER_1: ACCEPTED")
        assert rig.wait_for_log("new mission: run", 10)

        assert rig.stop_service() == 0
        rig.start_service()
        end = time.monotonic() + 90
        while (rig.out / "service.log").read_text().count("service ready") < 2:
            assert time.monotonic() < end, "the service did not come up again"
            time.sleep(0.1)
        console.command("param fetch BS_CM_INFEST", r"BS_CM_INFEST = 0\.8500000", 15)
        console.command("param fetch BS_DETECTOR", r"BS_DETECTOR = 0\.0000000", 15)
        console.command("param fetch BS_IMG_PER_TREE", r"BS_IMG_PER_TREE = 5\.0000000", 15)
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
        console.close()

    con = sqlite3.connect(db)
    stored = dict(con.execute("SELECT param_id, value FROM params"))
    missions = con.execute("SELECT run_key, reason FROM missions ORDER BY rowid").fetchall()
    con.close()
    assert stored == {"BS_CM_INFEST": "0.85", "BS_DETECTOR": '"mser"', "BS_IMG_PER_TREE": "5", "BS_EVID_BUDGET": "0.0"}
    assert [reason for _, reason in missions] == ["boot", "operator"]
    log = (rig.out / "service.log").read_text()
    second = log[log.index("signal 15"):]  # the second start continued the operator's run, with the values set
    assert f"run {missions[1][0]} (operator)" in second


def test_a_detector_the_calibration_has_no_fit_for_is_set_back_with_a_statustext(tmp_path):
    """pymavlink as the other end: BS_DETECTOR is valid config, but the service cannot build it
    (its calibration has no MSER fit): the value goes back, is announced and is not kept."""
    import yaml

    from runtime.config import load_config
    from runtime.edges.link import mavutil

    base = load_config(None).classifier.calibration
    fits = yaml.safe_load(base.read_text())
    fits["detectors"] = {"yolov7": fits["detectors"]["yolov7"]}
    calibration = tmp_path / "yolov7-only.yaml"
    calibration.write_text(yaml.safe_dump(fits, sort_keys=False))
    rig = FlightRig(tmp_path / "flight", trees=1, classifier=calibration, extra={"service": {"run_key": ""}})
    mu = mavutil()
    m = mu.mavlink
    gcs = mu.mavlink_connection(f"udpin:127.0.0.1:{rig.companion_port}", source_system=255, source_component=190,
                                dialect="common")
    try:
        rig.start_service()
        assert rig.wait_for_log("service ready", 90)
        assert gcs.recv_match(type="HEARTBEAT", blocking=True, timeout=10) is not None
        gcs.mav.param_set_send(1, 191, b"BS_DETECTOR", 0.0, m.MAV_PARAM_TYPE_REAL32)
        values, texts = [], []
        end = time.monotonic() + 20
        while time.monotonic() < end and not (len(values) >= 2 and texts):
            msg = gcs.recv_match(type=["PARAM_VALUE", "STATUSTEXT"], blocking=True, timeout=0.5)
            if msg is not None and msg.get_type() == "PARAM_VALUE":
                values.append((msg.param_id, msg.param_value))
            elif msg is not None:
                texts.append(msg.text)
        assert values[:2] == [("BS_DETECTOR", 0.0), ("BS_DETECTOR", 1.0)]  # taken, then set back to yolov7
        assert "BS_DETECTOR not applied: detectors.mser: no fit" in texts[0], texts
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
        gcs.close()
    con = sqlite3.connect(rig.out / "barkscan.sqlite")
    assert dict(con.execute("SELECT param_id, value FROM params")) == {"BS_DETECTOR": '"yolov7"'}
    con.close()
    assert "parameters applied" not in (rig.out / "service.log").read_text()
