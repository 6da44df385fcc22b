"""The one barkscan config: a YAML file loaded once, at start-up, into frozen typed sections.

Each section's dataclass lives beside the stage it configures (the stage's module owns its
parameters); this module only assembles them and resolves relative paths against the config
file that sets them. ``load_config(None)`` gives the embedded default (``runtime/default.yml``); a
user's file is laid over it key by key.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Hashable
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from runtime.edges.camera import CameraConfig
from runtime.edges.evidence import EvidenceConfig
from runtime.edges.frames import FramesConfig
from runtime.edges.link.connection import LinkConfig
from runtime.edges.spray import SprayConfig
from runtime.edges.store import StoreConfig
from runtime.stages.diagnosis import ClassifierConfig
from runtime.stages.holes.config import HolesConfig
from runtime.stages.quality import QualityConfig
from runtime.stages.segmentation import SegmentationConfig

from .configschema import build
from .errors import ConfigError
from .service import ServiceConfig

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
    evidence: EvidenceConfig = field(default_factory=EvidenceConfig)
    link: LinkConfig = field(default_factory=LinkConfig)
    spray: SprayConfig = field(default_factory=SprayConfig)
    service: ServiceConfig = field(default_factory=ServiceConfig)
    source_file: str = field(default="<defaults>", compare=False, metadata={"internal": True})  # set by load_config


def _resolve_paths(data: dict, cls: type, base: Path) -> dict:
    """``data`` (plain YAML for dataclass ``cls``) with every relative path under a Path-typed key
    made absolute against ``base``; anything else (unknown keys, wrong types) is left for
    ``build`` to report."""
    hints = typing.get_type_hints(cls)
    out = dict(data)
    for f in dataclasses.fields(cls):
        if f.name not in data:
            continue
        tp, value = hints[f.name], data[f.name]
        if isinstance(tp, type) and dataclasses.is_dataclass(tp) and isinstance(value, dict):
            out[f.name] = _resolve_paths(value, tp, base)
        elif _is_path_type(tp) and isinstance(value, str) and value and not Path(value).is_absolute():
            out[f.name] = str(base / value)
    return out


def _is_path_type(tp: object) -> bool:
    return tp is Path or Path in typing.get_args(tp)


def parse_config(data: dict | None, where: str, base: Path) -> Config:
    """Validate plain data (relative paths against ``base``) into a Config, with no defaults file."""
    cfg = build(Config, _resolve_paths(data or {}, Config, base), where)
    return dataclasses.replace(cfg, source_file=where)


class _ConfigLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a key given twice in one mapping (plain YAML keeps the
    last one silently: a section written twice would lose the first one's settings)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: set = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":  # `<<: *anchor`: its keys may be overridden here
                continue
            key = self.construct_object(key_node, deep=deep)
            if isinstance(key, Hashable) and key in seen:
                raise yaml.constructor.ConstructorError(None, None, f"key {key!r} given twice",
                                                        key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def _read_yaml(file: Path) -> dict:
    where = str(file)
    try:
        text = file.read_text(encoding="utf-8")
    except FileNotFoundError as err:
        raise ConfigError(f"{where}: config file not found") from err
    except UnicodeDecodeError as err:
        raise ConfigError(f"{where}: not a text (UTF-8) file: byte {err.start} cannot be decoded") from err
    except OSError as err:
        raise ConfigError(f"{where}: cannot read config file ({err.strerror})") from err
    try:
        data = yaml.load(text, Loader=_ConfigLoader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        if isinstance(err, yaml.reader.ReaderError):
            at = f" at character {err.position + 1}"
        problem = getattr(err, "problem", None) or getattr(err, "reason", None)
        why = f" ({' '.join(str(problem).split())})" if problem else ""
        raise ConfigError(f"{where}: not valid YAML{at}{why}") from err
    except RecursionError as err:
        raise ConfigError(f"{where}: not valid YAML (nested too deep)") from err
    except ValueError as err:  # e.g. an integer of thousands of digits
        raise ConfigError(f"{where}: not valid YAML ({str(err).split(';')[0]})") from err
    if data is not None and not isinstance(data, dict):
        raise ConfigError(f"{where}: top level must be a mapping of sections, got {type(data).__name__}")
    return data or {}


def load_config(path: str | Path | None = None, overrides: dict | None = None) -> Config:
    """The embedded default (``runtime/default.yml``, paths relative to the project root), then the
    file at ``path`` over it (None = the default alone), then ``overrides``. Relative paths resolve
    against the file that sets them, so a short user file keeps every default it does not name,
    the default's model and calibration paths included; ``overrides`` paths against the project
    root. Errors name the user's file, the key and the value."""
    data = _resolve_paths(_read_yaml(DEFAULT_CONFIG), Config, PROJECT_ROOT)
    where = str(DEFAULT_CONFIG)
    if path is not None:
        file = Path(path)
        where = str(file)
        data = _merge(data, _resolve_paths(_read_yaml(file), Config, file.resolve().parent))
    data = _merge(data, _resolve_paths(overrides or {}, Config, PROJECT_ROOT))
    cfg = build(Config, data, where)
    return dataclasses.replace(cfg, source_file=where)


def _merge(a: dict, b: dict) -> dict:
    out = dict(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out
