"""The MAVLink parameters of the onboard service: which config keys a ground station may read and
set, how each value goes on the wire, and the check a new value must pass. Pure: no I/O.

The whitelist (param id -> config key, MAV_PARAM_TYPE, what it means):

===============  =============================  ======  ==============================================
param id         config key                     type    value
===============  =============================  ======  ==============================================
BS_CM_INFEST     classifier.cm_infested         REAL32  CM at or above which a tree is INFESTED (0.5-1)
BS_CM_HEALTHY    classifier.cm_healthy          REAL32  CM at or below which a tree is HEALTHY (0-0.5)
BS_SPRAY_ARM     spray.armed                    UINT8   1 = mark infested trees with paint, 0 = never
BS_SPRAY_PULSE   spray.pulse_s                  REAL32  paint pulse, s (below spray.max_on_s)
BS_DETECTOR      holes.detector                 UINT8   0 = mser, 1 = yolov7, 2 = fusion
BS_IMG_PER_TREE  service.max_images_per_tree    INT32   frames per tree, 0 = until STOP_CAPTURE
BS_EVID_BUDGET   evidence.budget_mb             REAL32  evidence disk budget, MB (0 = no evidence);
                                                        present when the config has an evidence section
===============  =============================  ======  ==============================================

A new value is checked exactly as the YAML value would be: the section it belongs to is built
again with it by ``runtime.configschema.build`` (types, bounds, Literal choices, and the
section's own cross-checks, e.g. cm_healthy below cm_infested), so a value the YAML would refuse
is refused here with the same reason.

On the wire every PARAM_VALUE / PARAM_SET value is a float32. REAL32 values are the float32
nearest the value; a float32 received is read as its shortest decimal (0.85f -> 0.85), as the
YAML would say it. Integer, enum and boolean values follow ``link.param_encoding``:
``c_cast`` (default; ArduPilot's convention, and what MAVProxy 1.8 decodes for any component but
a PX4 autopilot's own) sends the number as a float (exact below 2^24, which covers every range
here); ``bytewise`` (PX4's, MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE) sends the integer's
bytes in the float's place. A PARAM_SET whose param_type says REAL32 carries the number as a
float in either encoding (MAVProxy sends that for a parameter whose type it was not told).
"""

from __future__ import annotations

import dataclasses
import math
import struct
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from runtime.configschema import build, to_plain
from runtime.errors import BarkscanError, ConfigError

# MAV_PARAM_TYPE (common.xml), spelt out: this module needs no pymavlink
MAV_PARAM_TYPE_UINT8 = 1
MAV_PARAM_TYPE_INT8 = 2
MAV_PARAM_TYPE_UINT16 = 3
MAV_PARAM_TYPE_INT16 = 4
MAV_PARAM_TYPE_UINT32 = 5
MAV_PARAM_TYPE_INT32 = 6
MAV_PARAM_TYPE_REAL32 = 9
# integer types as (struct format of the 32-bit word, bit mask of the type's width)
_INT_TYPES = {MAV_PARAM_TYPE_UINT8: ("<I", 0xFF), MAV_PARAM_TYPE_INT8: ("<I", 0xFF),
              MAV_PARAM_TYPE_UINT16: ("<I", 0xFFFF), MAV_PARAM_TYPE_INT16: ("<I", 0xFFFF),
              MAV_PARAM_TYPE_UINT32: ("<I", 0xFFFFFFFF), MAV_PARAM_TYPE_INT32: ("<I", 0xFFFFFFFF)}
_SIGNED = {MAV_PARAM_TYPE_INT8: 8, MAV_PARAM_TYPE_INT16: 16, MAV_PARAM_TYPE_INT32: 32}

FLOAT32_MAX = float(np.finfo(np.float32).max)
PARAM_ID_MAX = 16  # PARAM_VALUE.param_id: char[16], not NUL-terminated when full
Encoding = Literal["c_cast", "bytewise"]
Kind = Literal["real", "int", "bool", "enum"]


class ParamError(BarkscanError, ValueError):
    """A parameter value that cannot be taken: the text names the parameter (and its config key)
    and the reason; ``param_id`` and ``reason`` keep them apart (a STATUSTEXT has 50 characters)."""

    def __init__(self, param_id: str, reason: str, key: str = "") -> None:
        super().__init__(f"{param_id}: {key}: {reason}" if key else f"{param_id}: {reason}")
        self.param_id, self.reason, self.key = param_id, reason, key


@dataclass(frozen=True)
class ParamSpec:
    param_id: str
    key: str  # dotted config key, e.g. "classifier.cm_infested"
    kind: Kind
    mav_type: int
    choices: tuple[str, ...] = ()  # enum: value i on the wire is choices[i]
    doc: str = ""

    def __post_init__(self) -> None:
        if not 0 < len(self.param_id) <= PARAM_ID_MAX or not self.param_id.isascii():
            raise ValueError(f"param id {self.param_id!r}: 1-{PARAM_ID_MAX} ASCII characters")
        if (self.kind == "enum") != bool(self.choices):
            raise ValueError(f"{self.param_id}: choices are for enum parameters, and enums need them")


PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("BS_CM_INFEST", "classifier.cm_infested", "real", MAV_PARAM_TYPE_REAL32,
              doc="CM at or above which a tree is INFESTED"),
    ParamSpec("BS_CM_HEALTHY", "classifier.cm_healthy", "real", MAV_PARAM_TYPE_REAL32,
              doc="CM at or below which a tree is HEALTHY"),
    ParamSpec("BS_SPRAY_ARM", "spray.armed", "bool", MAV_PARAM_TYPE_UINT8, doc="1: spray infested trees"),
    ParamSpec("BS_SPRAY_PULSE", "spray.pulse_s", "real", MAV_PARAM_TYPE_REAL32, doc="paint pulse, s"),
    ParamSpec("BS_DETECTOR", "holes.detector", "enum", MAV_PARAM_TYPE_UINT8, ("mser", "yolov7", "fusion"),
              doc="hole detector: 0 mser, 1 yolov7, 2 fusion"),
    ParamSpec("BS_IMG_PER_TREE", "service.max_images_per_tree", "int", MAV_PARAM_TYPE_INT32,
              doc="frames per tree, 0 = until STOP_CAPTURE"),
    ParamSpec("BS_EVID_BUDGET", "evidence.budget_mb", "real", MAV_PARAM_TYPE_REAL32,
              doc="evidence disk budget, MB (0 = none)"),
)


def available(cfg: Any) -> tuple[ParamSpec, ...]:
    """The whitelist entries whose config key exists in ``cfg`` (the evidence section may not)."""
    return tuple(spec for spec in PARAMS if _has(cfg, spec.key))


def _has(cfg: Any, key: str) -> bool:
    obj = cfg
    for part in key.split("."):
        if not dataclasses.is_dataclass(obj) or not hasattr(obj, part):
            return False
        obj = getattr(obj, part)
    return True


def config_value(cfg: Any, spec: ParamSpec) -> Any:
    """The value of ``spec``'s key in ``cfg`` (as the YAML would hold it)."""
    obj = cfg
    for part in spec.key.split("."):
        obj = getattr(obj, part)
    return obj


def shortest_float32(x: float) -> float:
    """The float32 nearest ``x``, as its shortest decimal (0.8500000238 -> 0.85)."""
    return float(np.format_float_positional(np.float32(x), unique=True, trim="0"))


def to_number(spec: ParamSpec, value: Any) -> float | int:
    """The parameter's number for a config value: enum index, 0/1, the int or the float."""
    if spec.kind == "enum":
        return spec.choices.index(value)
    if spec.kind == "bool":
        return int(bool(value))
    if spec.kind == "int":
        return int(value)
    return float(value)


def from_number(spec: ParamSpec, number: float | int) -> Any:
    """The config value of a parameter's number; ParamError if the number names none."""
    if spec.kind == "real":
        return float(number)
    if isinstance(number, float) and not (math.isfinite(number) and number == round(number)):
        raise ParamError(spec.param_id, f"{number!r} is not a whole number")
    n = int(number)
    if spec.kind == "enum":
        if not 0 <= n < len(spec.choices):
            raise ParamError(spec.param_id, f"{n} is not "
                             + "/".join(f"{i} {c}" for i, c in enumerate(spec.choices)))
        return spec.choices[n]
    if spec.kind == "bool":
        if n not in (0, 1):
            raise ParamError(spec.param_id, f"{n} is not 0 or 1")
        return bool(n)
    return n


def encode(spec: ParamSpec, value: Any, encoding: Encoding = "c_cast") -> float:
    """The float32 that goes in PARAM_VALUE.param_value for config value ``value``."""
    number = to_number(spec, value)
    if spec.kind == "real":
        return float(np.float32(number))
    if encoding == "bytewise":
        _, mask = _INT_TYPES[spec.mav_type]
        return float(struct.unpack("<f", struct.pack("<I", int(number) & mask))[0])
    return float(np.float32(number))


def decode(spec: ParamSpec, wire: float, param_type: int, encoding: Encoding = "c_cast") -> Any:
    """The config value a PARAM_SET carries (``wire``: its param_value; ``param_type``: its
    MAV_PARAM_TYPE), before validation; ParamError if it is none (NaN, not whole, out of range)."""
    if not isinstance(wire, float):
        raise ParamError(spec.param_id, f"the value {wire!r} is not a float")
    if abs(wire) > FLOAT32_MAX:  # only a caller in Python can send such a double: the wire has float32
        raise ParamError(spec.param_id, f"{wire!r} is beyond float32")
    if spec.kind != "real" and encoding == "bytewise" and param_type in _INT_TYPES:
        fmt, mask = _INT_TYPES[param_type]
        bits = struct.unpack(fmt, struct.pack("<f", wire))[0] & mask
        width = _SIGNED.get(param_type)
        if width is not None and bits >= 1 << (width - 1):
            bits -= 1 << width
        return from_number(spec, bits)
    if not math.isfinite(wire):
        raise ParamError(spec.param_id, f"{wire!r} is not a finite number")
    if spec.kind == "real":
        return shortest_float32(wire)
    return from_number(spec, wire)


def with_value(cfg: Any, spec: ParamSpec, value: Any) -> Any:
    """``cfg`` with ``spec``'s key set to ``value``, checked as the YAML would be (its section
    built again); ParamError naming the parameter, the key and the reason otherwise."""
    section_name, *path = spec.key.split(".")
    section = getattr(cfg, section_name)
    plain = to_plain(section)
    node = plain
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value
    try:
        new_section = build(type(section), plain, "PARAM_SET", section_name)
    except ConfigError as err:
        reason = str(err).split(": ", 2)[-1]
        raise ParamError(spec.param_id, reason, spec.key) from err
    return dataclasses.replace(cfg, **{section_name: new_section})


def by_id(specs: tuple[ParamSpec, ...], param_id: str) -> tuple[int, ParamSpec] | None:
    """(index, spec) of ``param_id`` in ``specs`` (ids compare as MAVLink sends them: upper case)."""
    wanted = param_id.strip().upper()
    for i, spec in enumerate(specs):
        if spec.param_id == wanted:
            return i, spec
    return None
