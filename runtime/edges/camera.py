"""The GigE Vision camera (FLIR Blackfly S) through Aravis 0.8 and PyGObject.

``AravisCamera`` opens a camera by id (or the first one found), sets the Blackfly S features by
their GenICam names when the device has them (and warns once and goes on when it does not:
Aravis' fake camera lacks several), runs a stream with a small buffer pool, and turns only
SUCCESS buffers into ``Frame`` records. Every other buffer status and every pop timeout is
counted in ``CameraCounters`` and never processed. A lost control channel (the device's
``control-lost`` signal, or no buffer at all for ``stall_timeout_s``) makes ``grab`` re-create
the Camera with exponential backoff. Camera timestamps are mapped to ``time.monotonic()``.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

import numpy as np

from runtime.errors import CameraError
from runtime.records import PIXEL_FORMATS, Frame

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class CameraConfig:
    """Camera settings. ``device_id``: Aravis id ("<vendor>-<model>-<serial>", "<vendor>-<serial>",
    DeviceUserID, MAC or IP; FLIR's vendor alias is "PointGrey"); None opens the first camera."""

    device_id: str | None = None
    pixel_format: Literal["BayerRG8", "RGB8", "Mono8"] = "BayerRG8"
    exposure_auto: bool = True
    exposure_us: float = field(default=2000.0, metadata={"min": 1.0, "max": 1e7})
    gain_auto: bool = True
    gain_db: float = field(default=0.0, metadata={"min": 0.0, "max": 48.0})
    frame_rate_hz: float = field(default=10.0, metadata={"min": 0.1, "max": 200.0})
    trigger: Literal["free", "software"] = "free"
    packet_size_bytes: int = field(default=0, metadata={"min": 0, "max": 65000})  # 0 = negotiate
    # 0 = leave as is; the ceiling is far above any GigE link (int64 in GenICam)
    throughput_limit_bytes_s: int = field(default=0, metadata={"min": 0, "max": 10_000_000_000})
    packet_resend: bool = True
    buffers: int = field(default=4, metadata={"min": 2, "max": 64})
    pop_timeout_s: float = field(default=0.5, metadata={"min": 0.01, "max": 10.0})
    stall_timeout_s: float = field(default=3.0, metadata={"min": 0.1, "max": 60.0})
    reconnect_min_s: float = field(default=0.5, metadata={"min": 0.01, "max": 60.0})
    reconnect_max_s: float = field(default=8.0, metadata={"min": 0.01, "max": 600.0})

    def __post_init__(self) -> None:
        if self.device_id is not None and not self.device_id.strip():
            raise ValueError("device_id: an empty id names no camera; null opens the first one found")
        if self.reconnect_min_s > self.reconnect_max_s:
            raise ValueError(f"reconnect_min_s ({self.reconnect_min_s}) must not exceed reconnect_max_s "
                             f"({self.reconnect_max_s})")


@dataclass
class CameraCounters:
    """Counts since the source was created (over reconnects)."""

    frames: int = 0  # SUCCESS buffers turned into frames
    timeouts: int = 0  # pop timeouts (no buffer at all)
    failed: dict[str, int] = field(default_factory=dict)  # buffer status nick -> count
    reconnects: int = 0
    stream: dict[str, int] = field(default_factory=dict)  # Aravis stream infos, last stream

    @property
    def dropped(self) -> int:
        return sum(self.failed.values())


class FrameSource(Protocol):
    """What the acquisition thread reads from: the camera, or a sim source in fly-sim."""

    name: str

    def open(self) -> None: ...

    def grab(self) -> Frame | None: ...

    def close(self) -> None: ...


def _aravis() -> tuple[Any, Any]:
    """The Aravis and GLib modules (untyped GObject introspection: Any at this edge)."""
    try:
        import gi

        gi.require_version("Aravis", "0.8")
        from gi.repository import Aravis, GLib
    except (ImportError, ValueError) as err:
        raise CameraError(f"Aravis 0.8 is not available through PyGObject ({err}); install gir1.2-aravis-0.8") from err
    return Aravis, GLib


class ClockMap:
    """Maps camera timestamps (ns, device clock) to ``time.monotonic()`` seconds.

    The offset is the smallest (host receive time - camera time) seen: transmission only ever adds
    delay, so the minimum is the best estimate. It resets when the camera is re-created."""

    def __init__(self) -> None:
        self.offset_s: float | None = None

    def reset(self) -> None:
        self.offset_s = None

    def to_monotonic(self, camera_ns: int, host_realtime_ns: int) -> float:
        mono_minus_real = time.monotonic() - time.time()
        if camera_ns <= 0:  # device without timestamps: use the host's receive time
            return host_realtime_ns * 1e-9 + mono_minus_real
        offset = host_realtime_ns * 1e-9 + mono_minus_real - camera_ns * 1e-9
        if self.offset_s is None or offset < self.offset_s:
            self.offset_s = offset
        return camera_ns * 1e-9 + self.offset_s


class AravisCamera:
    """A FrameSource on a GigE Vision camera. ``grab()`` blocks at most ``pop_timeout_s`` (plus a
    reconnect wait) and returns a Frame, or None after a timeout / dropped buffer / reconnect."""

    def __init__(self, config: CameraConfig, stop: threading.Event | None = None) -> None:
        self.config = config
        self.name = f"aravis:{config.device_id or 'first'}"
        self.counters = CameraCounters()
        self._stop = stop or threading.Event()
        self._lost = threading.Event()
        self._cam: Any = None  # Aravis.Camera, once open
        self._stream: Any = None  # Aravis.Stream, once open
        self._clock = ClockMap()
        self._pixel_format = config.pixel_format
        self._warned: set[str] = set()
        self._last_buffer_s = time.monotonic()
        self._backoff_s = config.reconnect_min_s
        self._next_trigger_s = 0.0
        self._seq = 0
        self._exposure_s: float | None = None  # read back after configuring (manual exposure)
        self._has_exposure = False  # the camera has ExposureTime or ExposureTimeAbs (looked up once per open)

    # --- opening and configuring -------------------------------------------------------------
    def open(self) -> None:
        """Open and start the camera; CameraError if it cannot be found or configured."""
        Aravis, GLib = _aravis()
        cfg = self.config
        try:
            cam = Aravis.Camera.new(cfg.device_id)
        except GLib.Error as err:
            raise CameraError(f"camera {cfg.device_id or '(first found)'}: cannot open ({err.message})") from err
        if cam is None:
            raise CameraError(f"camera {cfg.device_id or '(first found)'}: not found")
        try:
            self._configure(cam, Aravis)
            stream = cam.create_stream(None, None)
            if stream is None:
                raise CameraError(f"camera {cfg.device_id}: cannot create a stream")
            if cam.is_gv_device():
                stream.set_property(
                    "packet-resend",
                    Aravis.GvStreamPacketResend.ALWAYS if cfg.packet_resend else Aravis.GvStreamPacketResend.NEVER,
                )
            payload = cam.get_payload()
            for _ in range(cfg.buffers):
                stream.push_buffer(Aravis.Buffer.new_allocate(payload))
            cam.get_device().connect("control-lost", self._on_control_lost)
            cam.start_acquisition()
        except GLib.Error as err:
            raise CameraError(f"camera {cfg.device_id or '(first found)'}: cannot start ({err.message})") from err
        self._cam, self._stream = cam, stream
        self._has_exposure = bool(_safe(lambda: cam.is_feature_available("ExposureTime"), False)
                                  or _safe(lambda: cam.is_feature_available("ExposureTimeAbs"), False))
        self._exposure_s = self._read_exposure_s(cam)
        self._lost.clear()
        self._clock.reset()
        self._last_buffer_s = time.monotonic()
        model = _safe(lambda: cam.get_model_name(), "?")
        log.info("camera %s (%s) open: %s %dx%d, %s, %d buffers of %d bytes",
                 cfg.device_id or "(first)", model, self._pixel_format, *cam.get_region()[2:4],
                 cfg.trigger, cfg.buffers, payload)

    def _feature(self, cam: Any, name: str) -> bool:
        ok = bool(_safe(lambda: cam.is_feature_available(name), False))
        if not ok and name not in self._warned:
            self._warned.add(name)
            log.warning("camera %s has no feature %s; leaving it as it is", self.config.device_id or "(first)", name)
        return ok

    def _configure(self, cam: Any, Aravis: Any) -> None:
        cfg = self.config
        if self._feature(cam, "PixelFormat"):
            cam.set_pixel_format_from_string(cfg.pixel_format)
        fmt = _safe(lambda: cam.get_pixel_format_as_string(), cfg.pixel_format)
        if fmt not in PIXEL_FORMATS:
            raise CameraError(f"camera {cfg.device_id}: pixel format {fmt} is not one of {PIXEL_FORMATS}")
        self._pixel_format = fmt
        if self._feature(cam, "ExposureAuto"):
            cam.set_string("ExposureAuto", "Continuous" if cfg.exposure_auto else "Off")
        if not cfg.exposure_auto and (self._feature(cam, "ExposureTime") or self._feature(cam, "ExposureTimeAbs")):
            cam.set_exposure_time(cfg.exposure_us)
        if self._feature(cam, "GainAuto"):
            cam.set_string("GainAuto", "Continuous" if cfg.gain_auto else "Off")
        if not cfg.gain_auto and (self._feature(cam, "Gain") or self._feature(cam, "GainRaw")):
            cam.set_gain(cfg.gain_db)
        if cfg.trigger == "software":
            cam.set_trigger("Software")  # TriggerMode On, TriggerSource Software
        else:
            _safe(lambda: cam.clear_triggers(), None)
        if cfg.trigger == "free" and self._feature(cam, "AcquisitionFrameRate"):
            cam.set_frame_rate(cfg.frame_rate_hz)  # handles AcquisitionFrameRateEnable where present
        if cam.is_gv_device():
            if cfg.packet_size_bytes > 0:
                cam.gv_set_packet_size(cfg.packet_size_bytes)
            else:
                _safe(lambda: cam.gv_auto_packet_size(), None)
        if cfg.throughput_limit_bytes_s > 0 and self._feature(cam, "DeviceLinkThroughputLimit"):
            cam.set_integer("DeviceLinkThroughputLimit", cfg.throughput_limit_bytes_s)

    def _read_exposure_s(self, cam: Any) -> float | None:
        """The exposure time the camera reports (ExposureTime / ExposureTimeAbs, microseconds) in seconds;
        None when it has no such feature or reports no positive finite value."""
        if not self._has_exposure:
            return None
        us = _safe(lambda: float(cam.get_exposure_time()), None)
        return us / 1e6 if us is not None and math.isfinite(us) and us > 0 else None

    def _on_control_lost(self, *_args: object) -> None:  # may run on an Aravis thread
        log.warning("camera %s: control lost", self.config.device_id or "(first)")
        self._lost.set()

    # --- reading -----------------------------------------------------------------------------
    def grab(self) -> Frame | None:
        stalled = time.monotonic() - self._last_buffer_s > self.config.stall_timeout_s
        if self._cam is None or self._lost.is_set() or stalled:
            self._reconnect()
            return None
        Aravis, GLib = _aravis()
        if self.config.trigger == "software":
            now = time.monotonic()
            if now >= self._next_trigger_s:
                self._next_trigger_s = now + 1.0 / self.config.frame_rate_hz
                _safe(lambda: self._cam.software_trigger(), None)
        buf = self._stream.timeout_pop_buffer(int(self.config.pop_timeout_s * 1e6))
        if buf is None:
            self.counters.timeouts += 1
            return None
        self._last_buffer_s = time.monotonic()
        try:
            status = buf.get_status()
            if status != Aravis.BufferStatus.SUCCESS:
                nick = status.value_nick
                self.counters.failed[nick] = self.counters.failed.get(nick, 0) + 1
                return None
            return self._to_frame(buf)
        finally:
            self._stream.push_buffer(buf)

    def _to_frame(self, buf: Any) -> Frame | None:
        w, h = buf.get_image_width(), buf.get_image_height()
        data = np.frombuffer(buf.get_data(), np.uint8)
        channels = 3 if self._pixel_format == "RGB8" else 1
        if data.size < w * h * channels:
            self.counters.failed["size-mismatch"] = self.counters.failed.get("size-mismatch", 0) + 1
            return None
        pixels = data[: w * h * channels].reshape((h, w, 3) if channels == 3 else (h, w)).copy()
        self._backoff_s = self.config.reconnect_min_s
        self.counters.frames += 1
        self._seq += 1
        cam_id = buf.get_frame_id()
        # what the motion-smear gate needs: under auto exposure the camera's value of now, else the one set
        exposure_s = self._read_exposure_s(self._cam) if self.config.exposure_auto else self._exposure_s
        return Frame(
            frame_id=f"cam-{self._seq:06d}",
            tree_id="",
            pixels=pixels,
            pixel_format=self._pixel_format,
            capture_time_s=self._clock.to_monotonic(buf.get_timestamp(), buf.get_system_timestamp()),
            source=self.name,
            camera_frame_id=int(cam_id),
            exposure_s=exposure_s,
        )

    def _reconnect(self) -> None:
        had = self._cam is not None
        self.close()
        if had:
            self.counters.reconnects += 1
        wait = self._backoff_s
        self._backoff_s = min(self._backoff_s * 2, self.config.reconnect_max_s)
        if self._stop.wait(wait):
            return
        try:
            self.open()
            log.info("camera %s: reconnected", self.config.device_id or "(first)")
        except CameraError as err:
            log.warning("%s; retrying in %.1f s", err, self._backoff_s)

    def stream_infos(self) -> dict[str, int]:
        s = self._stream
        if s is None:
            return dict(self.counters.stream)
        infos = {s.get_info_name(i): int(s.get_info_uint64(i)) for i in range(s.get_n_infos())}
        self.counters.stream = infos
        return infos

    def close(self) -> None:
        cam, self._cam = self._cam, None
        if cam is None:
            return
        self.stream_infos()
        _safe(lambda: cam.stop_acquisition(), None)
        self._stream = None


def _safe(fn: Callable[[], Any], default: Any) -> Any:
    """Call an Aravis getter that may raise GLib.Error on a lost device; ``default`` then."""
    try:
        return fn()
    except Exception as err:  # GLib.Error, TypeError from a half-gone device
        log.debug("aravis call failed: %s", err)
        return default
