"""MAVLink 2 (common dialect) for the onboard service: connection, telemetry, camera component, reports."""

from runtime.edges.link.camera_component import CameraComponent, CaptureEvent
from runtime.edges.link.connection import Link, LinkConfig, LinkCounters, mavutil, read_signing_key
from runtime.edges.link.report import Reporter, clip_statustext, diagnosis_text
from runtime.edges.link.telemetry import Telemetry, TelemetrySnapshot

__all__ = ["CameraComponent", "CaptureEvent", "Link", "LinkConfig", "LinkCounters", "Reporter", "Telemetry",
           "TelemetrySnapshot", "clip_statustext", "diagnosis_text", "mavutil", "read_signing_key"]
