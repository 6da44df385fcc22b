"""End to end on loopback: simulated autopilot process + `barkscan serve` process + a pymavlink
ground station. Sim frames through the real Pipeline (the shipped trunk model, MSER, the shipped
calib/classifier.yaml) and the real Store.

These tests are about the loop mechanics (exactly one diagnosis per tree, infested sprayed once,
never twice after SIGKILL, garbage ignored), so they pin clear cases: every infested tree at a
dense 300 holes/m2 (the simulator draws 15-400) and every frame in overcast light. Healthy trees
keep the simulator's normal bark with its hole-like distractors. "Healthy never sprayed" holds
because only an infested verdict sprays; the tests also require every infested tree read infested and no
healthy tree read infested (a healthy one may read unknown: conftest.wrong_verdicts)."""

from __future__ import annotations

import re
import socket
import threading
import time

import pytest

from tests.runtime.service.conftest import wrong_verdicts

pytestmark = pytest.mark.slow




def diagnosis_texts(gcs) -> dict[int, list[str]]:
    out: dict[int, list[str]] = {}
    for comp, text in gcs.texts:
        m = re.match(r"tree (\d+) (INFESTED|HEALTHY|UNKNOWN) ", text)
        if comp == 191 and m:
            out.setdefault(int(m.group(1)), []).append(text)
    return out


def spray_on_commands(summary) -> dict[int, int]:
    """First sends (confirmation 0) of 'on' commands, per tree the drone was at."""
    out: dict[int, int] = {}
    for c in summary["spray_commands"]:
        if c["on"] and c["confirmation"] == 0:
            out[c["tree"]] = out.get(c["tree"], 0) + 1
    return out


def check_mission(rig, gcs, summary):
    res = rig.results()
    infested = set(summary["infested"])
    assert wrong_verdicts({k: d[0] for k, d in res["diagnoses"].items()}, infested, rig.trees) == {}, res["diagnoses"]
    texts = diagnosis_texts(gcs)
    assert {k: len(v) for k, v in texts.items()} == {k: 1 for k in range(1, rig.trees + 1)}
    assert {k: v[0].split()[2].lower() for k, v in texts.items()} == {k: d[0] for k, d in res["diagnoses"].items()}
    assert spray_on_commands(summary) == {k: 1 for k in infested}
    assert {k: o for k, o in res["sprays"].items()} == {k: "sprayed" for k in infested}
    return res


def test_signed_mission_with_garbage_every_tree_once(rig_factory, tmp_path):
    rig, gcs = rig_factory(seed=0, signing=True, garbage=True, nack_first=1)  # first spray command unanswered
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(str(tmp_path / "notify"))
    sock.settimeout(0.1)
    notes: list[str] = []
    stop = threading.Event()

    def drain():  # as systemd does: read every datagram as it comes
        while not stop.is_set():
            try:
                notes.append(sock.recv(4096).decode())
            except TimeoutError:
                pass
    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    rig.start_autopilot()
    rig.start_service(env={"NOTIFY_SOCKET": str(tmp_path / "notify"), "WATCHDOG_USEC": "1000000"})
    summary = rig.wait_autopilot(150)
    assert rig.stop_service() == 0  # SIGTERM: clean stop
    time.sleep(0.3)
    stop.set()
    reader.join(2)
    sock.close()
    res = check_mission(rig, gcs, summary)
    first = summary["spray_commands"][:2]
    assert [(c["on"], c["confirmation"]) for c in first] == [(True, 0), (True, 1)]  # resent, confirmation 1
    print(f"signed mission with garbage: {res['frames']} frames, diagnoses {res['diagnoses']}, sprays {res['sprays']}")
    # the service pings the watchdog while the camera opens (runtime/service.py), so on a loaded machine
    # WATCHDOG=1 may come first; nothing else may come before READY=1
    before_ready = notes[:next(i for i, n in enumerate(notes) if n.startswith("READY=1"))]
    assert set(before_ready) <= {"WATCHDOG=1"} and notes[-1] == "STOPPING=1"
    assert notes.count("WATCHDOG=1") >= 3 and any(n.startswith("STATUS=") and "fps" in n for n in notes)
    assert any("last: tree" in n for n in notes)
    log = (rig.out / "service.log").read_text()
    counters = re.search(r"service stopped: (\{.*\})", log).group(1)
    assert re.search(r"'link_bad_data': [1-9]", counters) and re.search(r"'link_rejected_signature': [1-9]", counters)
    assert re.search(r"'link_malformed': [1-9]", counters)


def test_sigkill_mid_mission_and_restart_loses_nothing_sprays_nothing_twice(rig_factory):
    rig, gcs = rig_factory(seed=1, images=4)  # tree 2 is infested; the kill falls in tree 2
    rig.start_autopilot()
    rig.start_service()
    end = time.monotonic() + 90
    while not (1 in gcs.images_at_tree and gcs.images - gcs.images_at_tree[1] >= 2):
        assert time.monotonic() < end, "tree 2 never got two images"
        time.sleep(0.05)
    rig.kill_service()
    killed_after = gcs.images - gcs.images_at_tree[1]
    rig.start_service()
    summary = rig.wait_autopilot(150)
    assert rig.stop_service() == 0
    res = check_mission(rig, gcs, summary)
    print(f"SIGKILL after {killed_after} images of tree 2: diagnoses {res['diagnoses']}, sprays {res['sprays']}")
    assert res["diagnoses"][2][3] >= killed_after  # tree 2's frames from before the kill are in its diagnosis
    assert rig.service_starts == 2


def test_without_camera_commands_the_mission_item_marks_the_tree(rig_factory):
    rig, gcs = rig_factory(seed=5, tree_marker="mission")
    rig.start_autopilot()
    rig.start_service()
    summary = rig.wait_autopilot(120)
    assert rig.stop_service() == 0
    res = check_mission(rig, gcs, summary)
    # the take-off leg (mission item 0) and the leg home see no trunk: no tree, no diagnosis
    assert sorted(res["diagnoses"]) == [1, 2, 3]
    assert all(d[3] == rig.images for d in res["diagnoses"].values())  # service.max_images_per_tree
