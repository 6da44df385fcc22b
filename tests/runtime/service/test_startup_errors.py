"""A bad link config stops ``barkscan serve`` at start with one line naming the file, the key and
the value (exit status 2, no traceback), and the shutdown of the half-started service never hides
it (runtime/service.py, runtime/edges/link/connection.py)."""

from __future__ import annotations

import logging
import subprocess
import sys
from pathlib import Path

import pytest

from runtime.config import load_config
from runtime.errors import LinkError
from runtime.service import Service

ROOT = Path(__file__).resolve().parents[3]

CASES = {  # name: (link section lines, what the one error line says after "FILE: ")
    "unknown url": (["url: bogus"], "link.url: 'bogus': no such serial device (No such file or directory); expected "
                    "udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or a serial device such as /dev/ttyAMA0"),
    "missing serial port": (["url: /dev/ttyBARKSCAN9"], "link.url: '/dev/ttyBARKSCAN9': no such serial device"),
    "a regular file as serial port": (["url: {dir}/c.yml"], "link.url: '{dir}/c.yml': not a serial device"),
    "unknown scheme": (["url: 'udpot:127.0.0.1:14550'"], "link.url: 'udpot:127.0.0.1:14550': unknown scheme 'udpot'"),
    "unresolvable udpout host": (["url: 'udpout:no-such-host.invalid:14550'"],
                                 "link.url: 'udpout:no-such-host.invalid:14550': cannot resolve host "
                                 "'no-such-host.invalid'"),
    "bad port": (["url: 'udpout:127.0.0.1:99999'"],
                 "link.url: 'udpout:127.0.0.1:99999': expected udpout:HOST:PORT with a port 1-65535"),
    "missing key file": (["signing_key_file: absent.key"], "link.signing_key_file: {dir}/absent.key: "
                         "cannot read signing key (No such file or directory)"),
    "short key": (["signing_key_file: short.key"],
                  "link.signing_key_file: {dir}/short.key: signing key must be 32 bytes (64 hex characters), got 10"),
    "empty passphrase": (["signing_passphrase_file: empty.txt"],
                         "link.signing_passphrase_file: {dir}/empty.txt: the file holds no passphrase"),
    "key and passphrase": (["signing_key_file: short.key", "signing_passphrase_file: empty.txt"],
                           "link: signing_key_file and signing_passphrase_file are both set; set one of them"),
}


def _config(tmp_path: Path, link_lines: list[str]) -> Path:
    """A config file in ``tmp_path`` with these ``link:`` lines ("{dir}" = ``tmp_path``), its store
    there, and the key and passphrase files the cases name."""
    (tmp_path / "short.key").write_text("ab" * 10 + "\n")
    (tmp_path / "empty.txt").write_text("\n")
    if not any(line.startswith("url:") for line in link_lines):
        link_lines = ["url: 'udpout:127.0.0.1:9'", *link_lines]  # a good link, but for what the case breaks
    f = tmp_path / "c.yml"
    link = "".join(f"  {line.format(dir=tmp_path)}\n" for line in link_lines)
    f.write_text(f"store:\n  path: {tmp_path / 's.sqlite'}\nlink:\n{link}")
    return f


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(CASES))
def test_serve_with_a_bad_link_config_says_one_line_and_exits_2(tmp_path, case):
    lines, said = CASES[case]
    f = _config(tmp_path, lines)
    res = subprocess.run([sys.executable, "-m", "barkscan", "serve", "--config", str(f)], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"barkscan: error: {f}: {said.format(dir=tmp_path)}"), lines
    assert "Traceback" not in res.stdout + res.stderr and "shutdown:" not in res.stdout


def test_a_start_that_fails_at_the_link_shuts_down_cleanly_and_keeps_the_cause(tmp_path, caplog):
    f = _config(tmp_path, ["url: 'udpout:no-such-host.invalid:14550'"])
    service = Service(load_config(f), notifier=None)
    with caplog.at_level(logging.INFO), pytest.raises(LinkError) as err:
        try:
            service.start()
        finally:
            service.shutdown()
    assert str(err.value).startswith(f"{f}: link.url: 'udpout:no-such-host.invalid:14550': cannot resolve host")
    assert not [r for r in caplog.records if r.levelno >= logging.ERROR]  # no shutdown step failed
    counters = service.counters()
    assert counters["processed"] == 0 and counters["buffer_dropped"] is None  # what never started says None
