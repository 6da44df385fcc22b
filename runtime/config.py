"""The one barkscan config: a YAML file loaded once, at start-up, into frozen typed sections.

Each section's dataclass lives beside the stage it configures (the stage's module owns its
parameters); this module only assembles them and resolves relative paths against the config
file's folder. ``load_config(None)`` gives the embedded default (``runtime/default.yml``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from .configschema import build
from .errors import ConfigError
from runtime.edges.frames import FramesConfig
from runtime.stages.holes.config import HolesConfig
from runtime.edges.camera import CameraConfig
from runtime.stages.diagnosis import ClassifierConfig
from runtime.edges.link.connection import LinkConfig
from runtime.stages.quality import QualityConfig
from runtime.stages.segmentation import SegmentationConfig
from .service import ServiceConfig
from runtime.edges.spray import SprayConfig
from runtime.edges.store import StoreConfig

DEFAULT_CONFIG = Path(__file__).with_name("default.yml")
PROJECT_ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Config:
    intrinsics: Path = Path("calib/blackfly_s_25mm.yaml")
    camera: CameraConfig = field(default_factory=CameraConfig)
    frames: FramesConfig = field(default_factory=FramesConfig)
    segmentation: SegmentationConfig = field(default_factory=SegmentationConfig)
    holes: HolesConfig = field(default_factory=HolesConfig)
    quality: QualityConfig = field(default_factory=QualityConfig)
    classifier: ClassifierConfig = field(default_factory=ClassifierConfig)
    store: StoreConfig = field(default_factory=StoreConfig)
    link: LinkConfig = field(default_factory=LinkConfig)
    spray: SprayConfig = field(default_factory=SprayConfig)
    service: ServiceConfig = field(default_factory=ServiceConfig)
    source_file: str = field(default="<defaults>", compare=False)


def _resolve_paths(obj, base: Path):
    """Return ``obj`` with every relative Path field resolved against ``base``."""
    if not dataclasses.is_dataclass(obj):
        return obj
    changes = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if isinstance(value, Path) and not value.is_absolute():
            changes[f.name] = (base / value)
        elif dataclasses.is_dataclass(value):
            changes[f.name] = _resolve_paths(value, base)
    return dataclasses.replace(obj, **changes) if changes else obj


def parse_config(data: dict | None, where: str, base: Path) -> Config:
    cfg = build(Config, data or {}, where)
    return dataclasses.replace(_resolve_paths(cfg, base), source_file=where)


def load_config(path: str | Path | None = None, overrides: dict | None = None) -> Config:
    """Load and validate ``path`` (None = the embedded default). Relative paths in the file are
    relative to the project root for the default and to the file's folder otherwise."""
    file = Path(path) if path is not None else DEFAULT_CONFIG
    where = str(file)
    try:
        text = file.read_text()
    except FileNotFoundError as err:
        raise ConfigError(f"{where}: config file not found") from err
    except OSError as err:
        raise ConfigError(f"{where}: cannot read config file ({err.strerror})") from err
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ConfigError(f"{where}: not valid YAML{at}") from err
    if data is not None and not isinstance(data, dict):
        raise ConfigError(f"{where}: top level must be a mapping of sections, got {type(data).__name__}")
    data = _merge(data or {}, overrides or {})
    base = PROJECT_ROOT if path is None else file.resolve().parent
    return parse_config(data, where, base)


def _merge(a: dict, b: dict) -> dict:
    out = dict(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out
