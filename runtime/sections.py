"""Config sections of the stages that have no module of their own yet.

PLACEHOLDERS: each section moves next to the stage it configures (segmentation.py, quality.py,
diagnosis.py, store.py, camera.py, mavlink link, spray, service) as that stage is written;
``runtime/config.py`` then imports it from there.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .camera import CameraConfig  # noqa: F401  (re-exported for runtime/config.py)
from .diagnosis import ClassifierConfig  # noqa: F401  (moved next to its stage)
from .quality import QualityConfig  # noqa: F401
from .link.connection import LinkConfig  # noqa: F401
from .service import ServiceConfig  # noqa: F401
from .spray import SprayConfig  # noqa: F401
from .store import StoreConfig  # noqa: F401


from .segmentation import SegmentationConfig  # noqa: E402,F401  (moved next to its stage)
