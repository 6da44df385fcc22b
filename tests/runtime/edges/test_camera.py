"""The Aravis camera source against Aravis' own GigE Vision camera simulator, on loopback."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from runtime.edges.acquisition import AcquisitionThread, DropOldestQueue
from runtime.edges.camera import AravisCamera, CameraConfig
from tests.support.fakecam import needs_fake_camera

pytestmark = [pytest.mark.aravis, needs_fake_camera]


def ramp_complete(pixels: np.ndarray) -> bool:
    """The fake camera's Mono8 test image is a diagonal ramp: every row one step above the one
    before. A frame assembled from packets of different frames breaks that at the seams."""
    col = pixels[:, 0].astype(int)
    row = pixels[0, :].astype(int)
    steps = np.concatenate([np.diff(col), np.diff(row)]) % 256
    return bool(np.isin(steps, (1, 2)).all())


def grab_for(cam: AravisCamera, seconds: float) -> list:
    frames, end = [], time.monotonic() + seconds
    while time.monotonic() < end:
        f = cam.grab()
        if f is not None:
            frames.append(f)
    return frames


def test_frames_arrive_with_provenance(fake_camera):
    fc = fake_camera()
    cam = AravisCamera(CameraConfig(device_id=fc.device_id, frame_rate_hz=20))
    cam.open()
    try:
        frames = grab_for(cam, 1.5)
    finally:
        cam.close()
    assert len(frames) >= 10
    f = frames[-1]
    assert f.pixel_format == "BayerRG8" and f.pixels.shape == (512, 512)
    ids = [f.camera_frame_id for f in frames]
    assert ids == sorted(ids) and len(set(ids)) == len(ids)
    # camera timestamps mapped onto this host's monotonic clock
    assert abs(f.capture_time_s - time.monotonic()) < 2.0
    assert all(b.capture_time_s > a.capture_time_s for a, b in zip(frames, frames[1:]))
    assert cam.counters.frames == len(frames) and cam.counters.dropped == 0
    # auto exposure (the default): each frame carries the camera's exposure time of now, for the smear gate
    assert all(fr.exposure_s is not None and 0 < fr.exposure_s < 1 for fr in frames)


def test_manual_exposure_is_read_back_onto_every_frame(fake_camera):
    fc = fake_camera()
    cam = AravisCamera(CameraConfig(device_id=fc.device_id, frame_rate_hz=20, exposure_auto=False, exposure_us=3000))
    cam.open()
    try:
        frames = grab_for(cam, 0.8)
    finally:
        cam.close()
    assert frames and all(f.exposure_s == pytest.approx(0.003) for f in frames)


@pytest.mark.slow
def test_absent_features_warn_and_go_on(fake_camera, caplog):
    fc = fake_camera()
    cfg = CameraConfig(device_id=fc.device_id, exposure_auto=False, exposure_us=5000, gain_auto=False,
                       gain_db=3.0, throughput_limit_bytes_s=100_000_000, trigger="software", frame_rate_hz=10)
    cam = AravisCamera(cfg)
    with caplog.at_level("WARNING"):
        cam.open()
    try:
        frames = grab_for(cam, 1.5)
    finally:
        cam.close()
    warned = caplog.text
    assert "ExposureAuto" in warned and "DeviceLinkThroughputLimit" in warned
    assert len(frames) >= 3  # software trigger at 10 Hz


@pytest.mark.slow
def test_lossy_link_never_yields_an_incomplete_frame(fake_camera):
    fc = fake_camera(lost_per_thousand=50)  # 5 % of the packets lost
    cfg = CameraConfig(device_id=fc.device_id, pixel_format="Mono8", frame_rate_hz=50,
                       packet_size_bytes=8000, packet_resend=False)
    cam = AravisCamera(cfg)
    cam.open()
    try:
        frames = grab_for(cam, 3.0)
        infos = cam.stream_infos()
    finally:
        cam.close()
    c = cam.counters
    print(f"-r 50: {c.frames} complete frames, dropped {c.failed}, stream {infos['n_missing_packets']} missing packets")
    assert c.dropped > 0 and c.failed.get("missing-packets", 0) + c.failed.get("timeout", 0) == c.dropped
    assert infos["n_missing_packets"] > 0
    assert c.frames == len(frames) <= infos["n_completed_buffers"] <= c.frames + cfg.buffers
    assert frames and all(ramp_complete(f.pixels) for f in frames)


@pytest.mark.slow
def test_camera_killed_and_restarted_reconnects(fake_camera):
    fc = fake_camera()
    cfg = CameraConfig(device_id=fc.device_id, frame_rate_hz=20, stall_timeout_s=1.0, reconnect_min_s=0.2,
                       reconnect_max_s=1.0)
    stop = threading.Event()
    cam = AravisCamera(cfg, stop)
    buf = DropOldestQueue(2)
    acq = AcquisitionThread(cam, buf, stop)
    acq.start()
    try:
        assert acq.opened.wait(10)
        assert buf.pop_oldest(5) is not None
        fc.kill()
        time.sleep(1.5)
        fc.start()
        t_restart = time.monotonic()
        frames_before = cam.counters.frames
        deadline = time.monotonic() + 20
        while cam.counters.frames < frames_before + 5 and time.monotonic() < deadline:
            buf.pop_oldest(0.5)
        reconnect_s = time.monotonic() - t_restart
    finally:
        stop.set()
        acq.join(10)
    print(f"reconnected and 5 frames in {reconnect_s:.1f} s after the camera came back")
    assert cam.counters.reconnects >= 1
    assert cam.counters.frames >= frames_before + 5


def test_drop_oldest_queue_keeps_the_newest_and_counts_drops():
    b = DropOldestQueue(2)
    for i in range(5):
        b.put(i)
    assert b.dropped == 3 and b.pop_oldest(0) == 3 and b.pop_oldest(0) == 4 and b.pop_oldest(0.01) is None
    b.close()
    assert b.pop_oldest(None) is None


@pytest.mark.slow
def test_slow_processing_never_stalls_the_camera(fake_camera):
    fc = fake_camera()
    stop = threading.Event()
    cam = AravisCamera(CameraConfig(device_id=fc.device_id, frame_rate_hz=30), stop)
    buf = DropOldestQueue(2)
    acq = AcquisitionThread(cam, buf, stop)
    acq.start()
    got = []
    try:
        assert acq.opened.wait(10)
        end = time.monotonic() + 2.0
        while time.monotonic() < end:
            f = buf.pop_oldest(1.0)
            if f is not None:
                got.append(f)
                time.sleep(0.2)  # "inference" slower than the camera
    finally:
        stop.set()
        acq.join(10)
    assert cam.counters.frames > 2 * len(got)  # the camera ran on at its own rate
    assert buf.dropped >= cam.counters.frames - len(got) - 2
    ids = [f.camera_frame_id for f in got]
    assert all(b - a > 1 for a, b in zip(ids[1:], ids[2:]))  # skipped to newer frames
