"""The service with Aravis' fake GigE camera and a pymavlink autopilot endpoint, in one process:
frames flow camera -> buffer -> Pipeline -> store, each with the telemetry nearest in time, and
the service rides out the camera being killed and started again."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
import yaml

from devtools.rig import free_udp_port
from runtime.config import load_config
from runtime.edges.link import mavutil
from runtime.edges.store import Store
from runtime.intrinsics import load_calibration
from runtime.pipeline import Pipeline, make_detector
from runtime.records import TrunkMask
from runtime.service import Service
from runtime.stages.diagnosis import load_classifier
from tests.support.fakecam import needs_fake_camera

pytestmark = [pytest.mark.aravis, pytest.mark.slow, needs_fake_camera]
mu = mavutil()


def whole_frame_trunk(rgb: np.ndarray) -> TrunkMask:
    """Stand-in trunk stage: the fake camera shows a test pattern, not a tree, so the shipped trunk
    model would find none and no frame would reach the hole detector; the I/O is under test here."""
    h, w = rgb.shape[:2]
    return TrunkMask(np.ones((h, w), bool), (0, 0, w, h), float(w), float(h), 1.0)


class Autopilot(threading.Thread):
    """Telemetry at 20 Hz (tree 5 of the mission, 1.5 m ahead) and a record of what comes back."""

    def __init__(self, port: int) -> None:
        super().__init__(daemon=True)
        self.conn = mu.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=1, source_component=1,
                                          dialect="common")
        self.stop = threading.Event()
        self.images = 0
        self.texts: list[str] = []
        self.smear_px: list[float] = []  # the service's per-frame NAMED_VALUE_FLOAT SMEAR_PX
        self.camera_up = threading.Event()

    def run(self) -> None:
        m, next_tel = self.conn.mav, 0.0
        while not self.stop.is_set():
            if time.monotonic() >= next_tel and self.camera_up.is_set():
                m.distance_sensor_send(0, 10, 4000, 150, 0, 0, 0, 255)
                m.local_position_ned_send(0, 12.0, 0.0, -1.5, 0.1, 0, 0)  # drifting 0.1 m/s north
                m.attitude_send(0, 0.0, 0.0, 1.57, 0, 0, 0)
                m.mission_current_send(5, 9)
                next_tel = time.monotonic() + 0.05
            msg = self.conn.recv_match(blocking=True, timeout=0.02)
            if msg is None:
                continue
            t = msg.get_type()
            if t == "HEARTBEAT" and msg.get_srcComponent() == 100 and msg.system_status == mu.mavlink.MAV_STATE_ACTIVE:
                self.camera_up.set()
            elif t == "CAMERA_IMAGE_CAPTURED":
                self.images += 1
            elif t == "STATUSTEXT":
                self.texts.append(msg.text)
            elif t == "NAMED_VALUE_FLOAT" and msg.name == "SMEAR_PX":
                self.smear_px.append(msg.value)

    def command(self, cmd: int, *p: float) -> None:
        self.conn.mav.command_long_send(1, 100, cmd, 0, *(list(p) + [0.0] * (7 - len(p))))

    def wait_images(self, n: int, timeout_s: float) -> bool:
        end = time.monotonic() + timeout_s
        while self.images < n and time.monotonic() < end:
            time.sleep(0.05)
        return self.images >= n


def test_service_processes_camera_frames_and_rides_out_a_camera_restart(fake_camera, tmp_path):
    fc = fake_camera()
    port = free_udp_port()
    calib = tmp_path / "fake_camera.yaml"
    calib.write_text(yaml.safe_dump({"camera": "Aravis fake", "width_px": 512, "height_px": 512, "fx_px": 1000.0,
                                     "fy_px": 1000.0, "cx_px": 256.0, "cy_px": 256.0, "bayer_pattern": "BayerRG8"}))
    cfg = load_config(None, overrides={
        "intrinsics": str(calib),
        "camera": {"device_id": fc.device_id, "frame_rate_hz": 10.0, "stall_timeout_s": 1.0,
                   "reconnect_min_s": 0.2, "reconnect_max_s": 1.0},
        "link": {"url": f"udpout:127.0.0.1:{port}", "heartbeat_hz": 5.0},
        "store": {"path": str(tmp_path / "s.sqlite")},
        "service": {"run_key": "cam", "notify": False, "status_interval_s": 0.5},
        "quality": {"min_hole_radius_px": 0.5}})  # fx 1000 px: 0.83 px holes at 1.5 m, past the distance gate
    pipe = Pipeline(cfg, load_calibration(calib), whole_frame_trunk, make_detector(cfg, "mser"), "mser",
                    load_classifier(cfg.classifier, "mser"))  # the shipped calib/classifier.yaml
    ap = Autopilot(port)
    ap.start()
    svc = Service(cfg, processor=pipe)
    errors: list[BaseException] = []

    def serve():
        try:
            svc.start()
            svc.run()
        except BaseException as err:  # surfaced by the assertions below
            errors.append(err)
        finally:
            svc.shutdown()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    try:
        assert ap.camera_up.wait(20), "no camera heartbeat from the service"
        time.sleep(0.3)  # some telemetry in
        ap.command(2000, 0, 0.2, 0)
        assert ap.wait_images(3, 20), "no frames processed"
        fc.kill()
        time.sleep(1.0)
        fc.start()
        t_back = time.monotonic()
        before = ap.images
        assert ap.wait_images(before + 3, 30), "no frames after the camera came back"
        reconnect_s = time.monotonic() - t_back
        ap.command(2001)
        end = time.monotonic() + 10
        while not any(t.startswith("tree 5 ") for t in ap.texts) and time.monotonic() < end:
            time.sleep(0.05)
    finally:
        svc.stop.set()
        thread.join(20)
        ap.stop.set()
        ap.join(2)
        ap.conn.close()
    assert not errors, errors
    print(f"camera restart: frames again {reconnect_s:.1f} s after the fake camera was back; "
          f"camera counters {svc.source.counters}")
    assert svc.source.counters.reconnects >= 1
    assert any(t.startswith("tree 5 ") for t in ap.texts)
    store = Store.open(tmp_path / "s.sqlite")
    frames = store.frames("5", "cam")
    diags = store.diagnoses("cam")
    store.close()
    assert len(frames) >= 6 and len(frames) == ap.images
    assert all(f.distance_m == pytest.approx(1.5) and f.pose is not None and f.pose.north_m == 12.0 for f in frames)
    assert all(f.timings.segment_ms is not None or f.reason for f in frames)  # went through the pipeline
    assert [d.tree_id for d in diags] == ["5"] and diags[0].frames_total == len(frames)
    # looking east (yaw 1.57), drifting north: the bark moves exposure x 0.1 m/s x fx / 1.5 m across the image;
    # the camera's exposure time and the velocity reached every frame, its smear the store and the pilot
    assert all(f.exposure_s is not None and f.pose.velocity_ned_mps == pytest.approx((0.1, 0.0, 0.0)) for f in frames)
    assert all(f.motion_smear_px == pytest.approx(f.exposure_s * 0.1 * 1000.0 / 1.5, rel=1e-2) for f in frames)
    assert ap.smear_px and all(v == pytest.approx(frames[0].motion_smear_px, rel=0.05) for v in ap.smear_px)
