"""Progress bars of long sim work: shown on a terminal (a real pseudo-terminal here), quiet when
stderr is a pipe or a file (tqdm's ``disable=None``)."""

from __future__ import annotations

import fcntl
import os
import pty
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ARGS = ("campaign", "--trees", "2", "--frames", "1", "--seed", "3", "--format", "rgb", "--scale", "0.05")


def _sim(out: Path, stderr) -> subprocess.CompletedProcess:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "barkscan", "sim", *ARGS, "--out", str(out)], cwd=ROOT, env=env,
                          stdout=subprocess.DEVNULL, stderr=stderr, timeout=120)



@pytest.mark.slow
def test_campaign_progress_on_a_terminal_and_quiet_in_a_pipe(tmp_path):
    piped = _sim(tmp_path / "a", subprocess.PIPE)
    assert piped.returncode == 0
    assert b"campaign trees" not in piped.stderr and b"\r" not in piped.stderr

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))  # a terminal 120 columns wide
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "barkscan", "sim", *ARGS, "--out", str(tmp_path / "b")], cwd=ROOT,
                            env=env, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    seen = b""
    try:
        while True:  # read while it runs: a full terminal buffer would block the writer
            try:
                chunk = os.read(master, 65536)
            except OSError:  # the terminal's other end closed: all read
                break
            if not chunk:
                break
            seen += chunk
    finally:
        os.close(master)
        rc = proc.wait(timeout=120)
    assert rc == 0
    assert b"campaign trees: 100%" in seen and b"2/2" in seen
