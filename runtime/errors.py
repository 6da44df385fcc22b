"""One exception hierarchy for barkscan.

Lower-layer errors (ONNX Runtime, OpenCV, Aravis/GLib, pymavlink, sqlite3, YAML) are wrapped
into these in one place each, with ``raise ... from err``, so callers catch barkscan errors only.
Every message names *what* is wrong and *where* (file, key, frame id, feature name).
"""

from __future__ import annotations


class BarkscanError(Exception):
    """Base of every error barkscan raises on purpose."""


class ConfigError(BarkscanError):
    """A configuration file is missing, unreadable, or has a wrong key or value."""


class ModelError(BarkscanError):
    """A model file is missing, corrupt, or does not honour the contract in its metadata."""


class InputError(BarkscanError):
    """Input data (an image, a sidecar, a dataset) is unreadable or inconsistent."""


class FrameError(InputError):
    """One frame cannot be used; the run goes on with the next frame."""


class CameraError(BarkscanError):
    """The camera cannot be opened, configured or read."""


class LinkError(BarkscanError):
    """The MAVLink connection cannot be opened or used."""


class StoreError(BarkscanError):
    """The result store (SQLite) cannot be opened or written."""
