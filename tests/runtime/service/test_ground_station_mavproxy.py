"""MAVProxy, the ground station a tester attaches, watching a signed mission of the flight rig
(simulated autopilot + the real service on loopback): what MAVProxy itself shows, read from its
console, not from our own pymavlink ground station.

MAVProxy is installed from PyPI once per session, with ``pip install --no-deps --target`` into a
temporary folder, and run by this venv's python with that folder on PYTHONPATH: its wheel
requires opencv-python, vtk and matplotlib, which would clash with the venv's OpenCV, and the
console ground station needs none of them (pymavlink, pyserial and numpy are the venv's own).
The version is pinned to the one the tester used, whose console lines the checks read
(``link`` in MAVProxy/modules/mavproxy_link.py, ``signing`` in mavproxy_signing.py). The test is
skipped only when pip cannot reach the package index.

Two MAVProxy processes watch the one mission. The first listens on the rig's ground-station
port with the flight's passphrase (``signing setup PASSPHRASE``); it forwards what it accepts,
signatures untouched, to the second, set up with a wrong passphrase. Both refuse packets that do
not verify (``set allow_unsigned 0``; MAVProxy's default accepts them and counts them as
"unsigned"), so the `link` line's ``unsigned U reject R`` counts every signature that failed.
MAVProxy listens to every component of system 1 (``--target-component 0``): locked onto the
autopilot, its console shows only the autopilot's own STATUSTEXTs, not the onboard computer's."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from devtools.rig import FlightRig, free_udp_port
from tests.runtime.service.conftest import wrong_verdicts

pytestmark = pytest.mark.slow

MAVPROXY = "MAVProxy==1.8.75"  # the version the tester attached
MAVPROXY_DEPENDENCIES = ("defusedxml", "pynmeagps")  # its pure-python requirements the venv lacks
PASSPHRASE = "spruce-stand-7"
WRONG_PASSPHRASE = "pine-stand-9"
DENSE = 300.0  # holes/m2: a clear infestation, as in test_mission.py; this test is about the link

# what pip prints when it cannot reach the index (no network, no DNS, a dead proxy)
UNREACHABLE = ("NewConnectionError", "ConnectTimeoutError", "ReadTimeoutError", "Max retries exceeded",
               "Name or service not known", "Temporary failure in name resolution", "Network is unreachable",
               "ProxyError", "(from versions: none)")

# `link`: "link 1 OK (139 packets, 5934 bytes, 0.00s delay, 0 lost, 0.0% loss, rate:201B/s, unsigned 0 reject 0)";
# the signing part is there only once a signed packet has arrived
LINK_LINE = re.compile(r"link (?P<label>\S+) (?P<status>OK|DOWN) \((?P<packets>\d+) packets, \d+ bytes, "
                       r"[-\d.]+s delay, (?P<lost>\d+) lost, (?P<loss>[\d.]+)% loss, rate:\d+B/s"
                       r"(?:, unsigned (?P<unsigned>\d+) reject (?P<reject>\d+))?\)")
TREE_TEXT = re.compile(r"AP: (tree (\d+) (INFESTED|HEALTHY|UNKNOWN) [^\n]*)")  # a prompt may lead the line


@pytest.fixture(scope="session")
def mavproxy_package(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The folder MAVProxy is installed into, once per session (skip: pip cannot reach PyPI)."""
    target = tmp_path_factory.mktemp("mavproxy")
    cmd = [sys.executable, "-m", "pip", "install", "--no-deps", "--no-input", "--disable-pip-version-check",
           "--retries", "1", "--timeout", "30", "--target", str(target), MAVPROXY, *MAVPROXY_DEPENDENCIES]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except subprocess.TimeoutExpired:
        pytest.skip(f"pip could not install {MAVPROXY} within 300 s (package index unreachable?)")
    if done.returncode != 0:
        out = done.stdout + done.stderr
        if any(marker in out for marker in UNREACHABLE):
            last = out.strip().splitlines()[-1] if out.strip() else ""
            pytest.skip(f"pip cannot reach PyPI to install {MAVPROXY}: {last}")
        pytest.fail(f"pip install {MAVPROXY} failed ({done.returncode}):\n{out[-3000:]}")
    return target


class MAVProxy:
    """One MAVProxy console ground station as a process: commands in on stdin, the console out
    to ``log``. It signs its own packets and verifies incoming ones with ``passphrase``."""

    def __init__(self, package: Path, home: Path, log: Path, master: str, passphrase: str,
                 out: str | None = None) -> None:
        home.mkdir(parents=True, exist_ok=True)  # ~/.mavproxy: no signing.keys, no mavinit.scr of the user's
        self.log = log
        args = [sys.executable, "-m", "MAVProxy.mavproxy", f"--master={master}", "--no-state",
                "--target-system=1", "--target-component=0",
                "--cmd", f"set allow_unsigned 0; signing setup {passphrase}"]
        args += [f"--out={out}"] if out else []
        env = dict(os.environ, PYTHONPATH=str(package), HOME=str(home), PYTHONUNBUFFERED="1")
        with open(log, "wb") as console:
            self.proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=console, stderr=subprocess.STDOUT,
                                         cwd=home, env=env, text=True, start_new_session=True)

    def console(self) -> str:
        return self.log.read_text(errors="replace")

    def wait_for(self, pattern: re.Pattern[str] | str, timeout_s: float, start: int = 0) -> re.Match[str]:
        """The first match of ``pattern`` in the console after character ``start``."""
        regex = re.compile(re.escape(pattern)) if isinstance(pattern, str) else pattern
        end = time.monotonic() + timeout_s
        while True:
            found = regex.search(self.console(), start)
            if found:
                return found
            if self.proc.poll() is not None:
                pytest.fail(f"MAVProxy exited with {self.proc.returncode}:\n{self.console()[-2000:]}")
            if time.monotonic() > end:
                pytest.fail(f"MAVProxy printed no {regex.pattern!r} within {timeout_s:.0f} s:\n"
                            f"{self.console()[-2000:]}")
            time.sleep(0.05)

    def command(self, line: str, answer: re.Pattern[str], timeout_s: float = 10.0) -> re.Match[str]:
        """Type ``line`` at the console; the ``answer`` it prints."""
        start = len(self.console())
        assert self.proc.stdin is not None
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()
        return self.wait_for(answer, timeout_s, start)

    def close(self) -> None:
        """End of input stops MAVProxy; its process group is killed if it lingers."""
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


def test_mavproxy_sees_no_loss_verified_signatures_and_the_tree_texts(mavproxy_package, tmp_path):
    rig = FlightRig(tmp_path / "flight", trees=3, seed=0, infested_density_per_m2=DENSE, lighting="overcast",
                    signing_passphrase=PASSPHRASE)
    forward = free_udp_port()
    watcher = MAVProxy(mavproxy_package, tmp_path / "home", tmp_path / "mavproxy.log",
                       f"udpin:127.0.0.1:{rig.gcs_port}", PASSPHRASE, out=f"udpout:127.0.0.1:{forward}")
    stranger = MAVProxy(mavproxy_package, tmp_path / "home-wrong", tmp_path / "mavproxy-wrong.log",
                        f"udpin:127.0.0.1:{forward}", WRONG_PASSPHRASE)
    try:
        for station in (watcher, stranger):
            station.wait_for("Setup signing key", 60)  # listening, key set, before the first packet
        rig.start_autopilot()
        rig.start_service()
        summary = rig.wait_autopilot(150)
        link = watcher.command("link", LINK_LINE)
        wrong = stranger.command("link", LINK_LINE)
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
        watcher.close()
        stranger.close()
    console, wrong_console = watcher.console(), stranger.console()
    print(f"MAVProxy {PASSPHRASE!r}: {link.group(0)}")
    print(f"MAVProxy {WRONG_PASSPHRASE!r}: {wrong.group(0)}")
    texts = TREE_TEXT.findall(console)
    print("MAVProxy console:\n" + "\n".join(f"AP: {t[0]}" for t in texts))

    # no loss: MAVProxy counts sequence gaps per (system, component); 191 and 100 each have their own
    assert "Detected vehicle 1:191" in console and "Detected vehicle 1:100" in console
    assert int(link["packets"]) > 0 and int(link["lost"]) == 0 and float(link["loss"]) == 0.0
    # signed and verified with the passphrase's key: no packet failed its signature check
    assert link["unsigned"] is not None, "MAVProxy saw no signed packet"
    assert (int(link["unsigned"]), int(link["reject"])) == (0, 0)
    # with a wrong passphrase every packet fails: rejected, nothing shown
    assert wrong["reject"] is not None and int(wrong["reject"]) == int(wrong["packets"]) > 0
    assert int(wrong["unsigned"]) == 0
    assert "AP: tree" not in wrong_console and "Detected vehicle" not in wrong_console

    # the tree STATUSTEXTs, once per tree, saying what the store says
    infested = set(summary["infested"])
    diagnoses = rig.results()["diagnoses"]
    assert wrong_verdicts({k: d[0] for k, d in diagnoses.items()}, infested, rig.trees) == {}, diagnoses
    assert sorted((int(k), state) for _, k, state in texts) == sorted((k, d[0].upper()) for k, d in diagnoses.items())
    # and nothing that reached the service failed its check (MAVProxy's own packets, routed by the autopilot)
    counters = re.search(r"service stopped: (\{.*\})", (rig.out / "service.log").read_text())
    assert counters and "'link_rejected_signature': 0" in counters.group(1)
