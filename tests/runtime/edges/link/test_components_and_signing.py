"""What a ground station sees of the link (runtime/edges/link/connection.py): one packet sequence
per component, so that MAVProxy and QGroundControl count no loss on a lossless link, and signing
keys made from a passphrase the way MAVProxy makes them. Real pymavlink on 127.0.0.1, no mocks."""

from __future__ import annotations

import hashlib
import socket
import threading
import time

import pytest

from devtools.rig import free_udp_port
from runtime.config import load_config
from runtime.edges.link import CameraComponent, Link, LinkConfig, Reporter, mavutil
from runtime.edges.link.connection import read_signing_passphrase
from runtime.errors import ConfigError, LinkError

mu = mavutil()
ROUNDS = 300  # messages per component, besides the heartbeats


def mavproxy_key(passphrase: str) -> bytes:
    """The key MAVProxy's ``signing setup PASSPHRASE`` and ``signing key PASSPHRASE`` use:
    ``SigningModule.passphrase_to_key`` in MAVProxy/modules/mavproxy_signing.py (MAVProxy 1.8.75),
    written out here as that code does it: SHA-256 over the passphrase encoded as ASCII."""
    h = hashlib.new("sha256")
    h.update(passphrase.encode("ascii"))
    return h.digest()


@pytest.fixture
def started_link():
    """make(**cfg) -> (link, camera, reporter, port): a started Link sending to 127.0.0.1:port."""
    made = []

    def make(**cfg):
        port = free_udp_port()
        stop = threading.Event()
        link = Link(LinkConfig(url=f"udpout:127.0.0.1:{port}", heartbeat_hz=5.0, **cfg), stop)
        camera, reporter = CameraComponent(link), Reporter(link)
        made.append((stop, link))
        return link, camera, reporter, port

    yield make
    for stop, link in made:
        stop.set()
        link.join(3)


def _send_paced(camera: CameraComponent, reporter: Reporter, receive) -> None:
    """One NAMED_VALUE_FLOAT (component 191) and one CAMERA_IMAGE_CAPTURED (component 100) per
    round, each round received before the next goes out: loopback UDP drops bursts that overflow
    the receive buffer, and this test measures sequence numbers, not buffers."""
    for i in range(ROUNDS):
        reporter.value("HOLES", i)
        camera.image_captured(None)
        receive(2)


def test_each_component_has_its_own_sequence_numbers(started_link):
    """A receiver that counts per (system, component) sequence gaps, as MAVProxy's and QGC's loss
    counters do, finds none: with one counter shared by 191 and 100 it found one per packet."""
    link, camera, reporter, port = started_link()
    peer = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1, dialect="common")
    last: dict[tuple[int, int], int] = {}
    gaps: dict[tuple[int, int], int] = {}
    count: dict[tuple[int, int], int] = {}

    def take(timeout_s: float):
        msg = peer.recv_match(blocking=True, timeout=timeout_s)
        if msg is None or msg.get_type() == "BAD_DATA":
            return msg
        key, seq = (msg.get_srcSystem(), msg.get_srcComponent()), msg.get_seq()
        if key in last:
            gaps[key] = gaps.get(key, 0) + (seq - last[key] - 1) % 256
        last[key] = seq
        count[key] = count.get(key, 0) + 1
        return msg

    def receive(n: int) -> None:
        got, end = 0, time.monotonic() + 2.0
        while got < n and time.monotonic() < end:
            msg = take(0.2)
            got += msg is not None and msg.get_type() in ("NAMED_VALUE_FLOAT", "CAMERA_IMAGE_CAPTURED")

    try:
        link.start()
        _send_paced(camera, reporter, receive)
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            take(0.05)
    finally:
        peer.close()
    assert count[(1, 191)] >= ROUNDS and count[(1, 100)] >= ROUNDS, count
    assert gaps == {(1, 191): 0, (1, 100): 0}


_MSG_ID = {n: n.to_bytes(3, "little") for n in (251, 263)}  # NAMED_VALUE_FLOAT, CAMERA_IMAGE_CAPTURED


class _RawReceiver:
    """A plain UDP socket on 127.0.0.1:port; each datagram is kept to be decoded afterwards by
    as many pymavlink decoders as a test wants (each with its own key)."""

    def __init__(self, port: int) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", port))
        self.sock.settimeout(0.2)
        self.datagrams: list[bytes] = []

    def receive(self, n: int, timeout_s: float = 2.0) -> None:
        """Keep datagrams until ``n`` of the paced messages came, or ``timeout_s`` passed."""
        got, end = 0, time.monotonic() + timeout_s
        while got < n and time.monotonic() < end:
            try:
                data = self.sock.recv(65535)
            except TimeoutError:
                continue
            self.datagrams.append(data)
            got += data[7:10] in _MSG_ID.values()  # MAVLink 2: the message id is bytes 7-9

    def decode(self, key: bytes) -> tuple[list, int]:
        """(messages accepted, packets rejected) by a fresh pymavlink decoder holding ``key``."""
        mav = mu.mavlink.MAVLink(None)
        mav.robust_parsing = True
        mav.signing.secret_key = key
        good, bad = [], 0
        for data in self.datagrams:
            for msg in mav.parse_buffer(data) or []:
                if msg.get_type() == "BAD_DATA":
                    bad += 1
                else:
                    good.append(msg)
        return good, bad

    def close(self) -> None:
        self.sock.close()



def test_signed_with_a_passphrase_verifies_with_mavproxys_key(started_link, tmp_path):
    """The service signs with the key of ``link.signing_passphrase_file``; a pymavlink receiver
    holding the key MAVProxy derives from the same passphrase verifies every packet of both
    components; one holding another passphrase's key rejects every packet."""
    passphrase = "spruce-bark-7"
    (tmp_path / "passphrase").write_text(passphrase + "\n")
    link, camera, reporter, port = started_link(signing_passphrase_file=tmp_path / "passphrase")
    rx = _RawReceiver(port)
    try:
        link.start()
        _send_paced(camera, reporter, rx.receive)
        rx.receive(10**6, timeout_s=0.4)  # and the heartbeats that follow
    finally:
        rx.close()
    good, bad = rx.decode(mavproxy_key(passphrase))
    assert bad == 0 and len(good) == len(rx.datagrams) >= 2 * ROUNDS
    assert all(msg.get_signed() and msg.get_link_id() == 1 for msg in good)
    assert {msg.get_srcComponent() for msg in good} == {191, 100}
    wrong, rejected = rx.decode(mavproxy_key("spruce-bark-8"))
    assert wrong == [] and rejected == len(rx.datagrams)


def test_passphrase_key_is_mavproxys_and_the_hex_key_file_still_works(tmp_path):
    (tmp_path / "p").write_text("  correct-horse-battery\n")  # surrounding whitespace is not the passphrase
    key = read_signing_passphrase(tmp_path / "p")
    assert key == mavproxy_key("correct-horse-battery") == hashlib.sha256(b"correct-horse-battery").digest()
    (tmp_path / "k").write_text(key.hex() + "\n")
    from runtime.edges.link.connection import read_signing_key

    assert read_signing_key(tmp_path / "k") == key


@pytest.mark.parametrize("text,why", [
    ("", "holds no passphrase"),
    ("two words", "printable ASCII without spaces"),
    ("fichte-\u00fc", "printable ASCII without spaces"),
])
def test_a_passphrase_mavproxy_could_not_take_is_refused_naming_the_key(tmp_path, text, why):
    f = tmp_path / "p"
    f.write_text(text)
    link = Link(LinkConfig(url=f"udpout:127.0.0.1:{free_udp_port()}", signing_passphrase_file=f))
    with pytest.raises(LinkError) as err:
        link.open()
    assert str(err.value).startswith(f"link.signing_passphrase_file: {f}: ") and why in str(err.value)
    assert link.conn is None  # nothing was opened


def test_key_file_and_passphrase_file_together_is_a_config_error(tmp_path):
    (tmp_path / "k").write_text("00" * 32)
    (tmp_path / "p").write_text("spruce")
    f = tmp_path / "c.yml"
    f.write_text("link:\n  signing_key_file: k\n  signing_passphrase_file: p\n")
    with pytest.raises(ConfigError) as err:
        load_config(f)
    assert str(err.value) == (f"{f}: link: signing_key_file and signing_passphrase_file are both set; "
                              "set one of them")
