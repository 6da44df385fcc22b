"""MAVLink 2 (common dialect) for the onboard service: connection, telemetry, camera component, reports."""

from .camera_component import CameraComponent, CaptureEvent
from .connection import Link, LinkConfig, LinkCounters, mavutil, read_signing_key
from .report import Reporter, diagnosis_text
from .telemetry import Telemetry, TelemetrySnapshot

__all__ = ["CameraComponent", "CaptureEvent", "Link", "LinkConfig", "LinkCounters", "Reporter", "Telemetry",
           "TelemetrySnapshot", "diagnosis_text", "mavutil", "read_signing_key"]
