"""Build frozen, typed config dataclasses from plain YAML data, with errors that name the key.

``build(cls, data, where)`` walks the dataclass fields: unknown keys, wrong types and values
outside a ``Literal`` are ConfigError messages of the form
``config.yml: holes.mser.delta: expected an integer, got 'five'``. Fields may declare bounds with
``field(metadata={"min": 0, "max": 1})`` (inclusive) or ``{"above": 0}`` (exclusive: only positive
values make sense); a tuple's bounds hold for each of its values. ``{"internal": True}`` marks a
field no file may set (the config's own ``source_file``). Values are shown shortened, so
that a huge number or a long string still gives one short line.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

from .errors import ConfigError


def _fail(where: str, key: str, msg: str) -> ConfigError:
    return ConfigError(f"{where}: {key or '<top>'}: {msg}")


def _show(value: Any, limit: int = 60) -> str:
    """``repr(value)``, cut to ``limit`` characters; an integer too long to print says its length."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10 ** limit:
        return f"an integer of more than {limit} digits"
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _convert(tp: Any, value: Any, where: str, key: str) -> Any:
    """``value`` as type ``tp``, by the kind of ``tp``; ConfigError naming ``key`` if it is not one."""
    origin = get_origin(tp)
    if tp is Any:
        return value
    if origin in (Union, types.UnionType):
        return _convert_union(tp, value, where, key)
    if origin is Literal:
        return _convert_literal(tp, value, where, key)
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return build(tp, value, where, key)
    if origin in (tuple,):
        return _convert_tuple(tp, value, where, key)
    if origin in (dict,):
        return _convert_dict(tp, value, where, key)
    for scalar, convert in _SCALARS:
        if tp is scalar:
            return convert(value, where, key)
    raise _fail(where, key, f"unsupported config type {tp!r}")


def _convert_union(tp: Any, value: Any, where: str, key: str) -> Any:
    """The first member type that takes ``value`` (None if the union allows it); else every reason."""
    args = get_args(tp)
    if value is None and type(None) in args:
        return None
    errors = []
    for arg in args:
        if arg is type(None):
            continue
        try:
            return _convert(arg, value, where, key)
        except ConfigError as err:
            errors.append(str(err).split(": ", 2)[-1])
    raise _fail(where, key, " or ".join(errors))


def _convert_literal(tp: Any, value: Any, where: str, key: str) -> Any:
    allowed = get_args(tp)
    if value not in allowed:
        raise _fail(where, key, f"{_show(value)} is not allowed; allowed: {', '.join(map(repr, allowed))}")
    return value


def _convert_tuple(tp: Any, value: Any, where: str, key: str) -> tuple[Any, ...]:
    """A YAML list as ``tuple[T, ...]`` (any length) or ``tuple[A, B, ...]`` (exactly that many)."""
    args = get_args(tp)
    if not isinstance(value, (list, tuple)):
        raise _fail(where, key, f"expected a list, got {_show(value)}")
    if len(args) == 2 and args[1] is Ellipsis:
        return tuple(_convert(args[0], v, where, f"{key}[{i}]") for i, v in enumerate(value))
    if len(value) != len(args):
        raise _fail(where, key, f"expected a list of {len(args)} values, got {len(value)}")
    return tuple(_convert(a, v, where, f"{key}[{i}]") for i, (a, v) in enumerate(zip(args, value)))


def _convert_dict(tp: Any, value: Any, where: str, key: str) -> dict[Any, Any]:
    kt, vt = get_args(tp) or (str, Any)
    if not isinstance(value, dict):
        raise _fail(where, key, f"expected a mapping, got {_show(value)}")
    return {_convert(kt, k, where, key): _convert(vt, v, where, f"{key}.{k}") for k, v in value.items()}


def _convert_bool(value: Any, where: str, key: str) -> bool:
    if not isinstance(value, bool):
        raise _fail(where, key, f"expected true or false, got {_show(value)}")
    return value


def _convert_int(value: Any, where: str, key: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise _fail(where, key, f"expected an integer, got {_show(value)}")
    return value


def _convert_float(value: Any, where: str, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _fail(where, key, f"expected a number, got {_show(value)}")
    try:
        number = float(value)
    except OverflowError:  # an integer beyond any float
        number = math.inf
    if not math.isfinite(number):
        raise _fail(where, key, f"expected a finite number, got {_show(value)}")
    return number


def _convert_str(value: Any, where: str, key: str) -> str:
    if not isinstance(value, str):
        raise _fail(where, key, f"expected a string, got {_show(value)}")
    return value


def _convert_path(value: Any, where: str, key: str) -> Path:
    if not isinstance(value, (str, Path)) or str(value) == "":
        raise _fail(where, key, f"expected a path, got {_show(value)}")
    return Path(value)


# the plain types a field may have, each with its converter (matched by identity: bool is not int here)
_SCALARS: tuple[tuple[type, Callable[[Any, str, str], Any]], ...] = (
    (bool, _convert_bool), (int, _convert_int), (float, _convert_float), (str, _convert_str), (Path, _convert_path))


def _check_bounds(f: dataclasses.Field, value: Any, where: str, key: str) -> None:
    """The field's ``min`` / ``max`` (inclusive) and ``above`` (exclusive) bounds on a number, or
    on each number of a tuple."""
    if isinstance(value, tuple):
        for i, v in enumerate(value):
            _check_bounds(f, v, where, f"{key}[{i}]")
        return
    if value is None or isinstance(value, (str, bool, dict, Path)):
        return
    lo, hi, above = f.metadata.get("min"), f.metadata.get("max"), f.metadata.get("above")
    if lo is not None and value < lo:
        raise _fail(where, key, f"{_show(value)} is below the minimum {lo}")
    if above is not None and not value > above:
        raise _fail(where, key, f"{_show(value)} is not above {above}")
    if hi is not None and value > hi:
        raise _fail(where, key, f"{_show(value)} is above the maximum {hi}")


def build(cls: type, data: Any, where: str = "config", prefix: str = "") -> Any:
    """Instantiate dataclass ``cls`` from ``data`` (a mapping or None for all defaults)."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise _fail(where, prefix, f"expected a mapping of keys, got {_show(data)}")
    hints = get_type_hints(cls)
    known = {f.name: f for f in dataclasses.fields(cls) if f.init and not f.metadata.get("internal")}
    unknown = sorted(set(data) - set(known))
    if unknown:
        name = f"{prefix}.{unknown[0]}" if prefix else str(unknown[0])
        raise _fail(where, name, f"unknown key; allowed here: {', '.join(sorted(known))}")
    kwargs = {}
    for name, f in known.items():
        key = f"{prefix}.{name}" if prefix else name
        if name in data:
            value = _convert(hints[name], data[name], where, key)
            _check_bounds(f, value, where, key)
            kwargs[name] = value
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise _fail(where, key, "missing required key")
    try:
        return cls(**kwargs)
    except ConfigError:
        raise
    except (ValueError, TypeError) as err:
        raise _fail(where, prefix, str(err)) from err


def to_plain(obj: Any) -> Any:
    """The inverse of build: plain dicts/lists/str for YAML or JSON."""
    if dataclasses.is_dataclass(obj):
        return {f.name: to_plain(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, (tuple, list)):
        return [to_plain(v) for v in obj]
    if isinstance(obj, dict):
        return {k: to_plain(v) for k, v in obj.items()}
    if isinstance(obj, Path):
        return str(obj)
    return obj


__all__ = ["build", "to_plain", "typing"]
