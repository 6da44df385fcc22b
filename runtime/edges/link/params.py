"""The MAVLink parameter protocol of the onboard computer (component ``link.component_id``).

PARAM_REQUEST_LIST (to this component or to all) is answered with one PARAM_VALUE per
parameter of the whitelist in ``runtime.params`` (param_index 0..count-1, param_count = count);
PARAM_REQUEST_READ by id (param_index -1) or by index; PARAM_SET with the PARAM_VALUE of the value
now in force: the new one, or, when the value is refused (not a number, out of bounds, an enum
index that names nothing, a check of its config section failing), the unchanged one, with a
STATUSTEXT that names the parameter and the reason. A request for an unknown id or index gets
no PARAM_VALUE (the protocol's "no such parameter"); an unknown PARAM_SET also gets a STATUSTEXT.

A value set is stored in table ``params`` of the store file (param id, config key, value as
JSON, time) and laid over the YAML at the next start: the YAML stays the source of the defaults,
a stored value wins over it until set again. A stored value the YAML of a later start no longer
allows (a bound or a section check changed) is dropped with a warning. The service takes the new
config (``take_changes``) between trees; ``revert`` undoes a value it could not apply (e.g. a
detector whose classifier fit the calibration file lacks).
"""

from __future__ import annotations

import json
import logging
import threading
from collections.abc import Callable
from datetime import UTC, datetime
from typing import TYPE_CHECKING, Any

from runtime.edges.link.connection import Link, MavMessage, log_counted
from runtime.edges.link.report import clip_statustext
from runtime.params import (
    Encoding,
    ParamError,
    ParamSpec,
    available,
    by_id,
    config_value,
    decode,
    encode,
    with_value,
)

if TYPE_CHECKING:
    from runtime.config import Config
    from runtime.edges.store import Store

log = logging.getLogger(__name__)


class ParamStore:
    """The values set over MAVLink, in table ``params`` of the store file."""

    SCHEMA = """CREATE TABLE IF NOT EXISTS params (
        param_id TEXT PRIMARY KEY, config_key TEXT NOT NULL, value TEXT NOT NULL, set_utc TEXT NOT NULL)"""

    def __init__(self, store: Store) -> None:
        self.store = store
        store.ensure_table(self.SCHEMA)

    def stored(self) -> dict[str, tuple[str, Any]]:
        """param id -> (config key, value) of every value stored."""
        with self.store.lock:
            rows = list(self.store.connection.execute("SELECT param_id, config_key, value FROM params"))
        return {pid: (key, json.loads(value)) for pid, key, value in rows}

    def save(self, spec: ParamSpec, value: Any) -> None:
        with self.store.transaction() as c:
            c.execute("INSERT INTO params (param_id, config_key, value, set_utc) VALUES (?,?,?,?) "
                      "ON CONFLICT (param_id) DO UPDATE SET config_key=excluded.config_key, value=excluded.value, "
                      "set_utc=excluded.set_utc",
                      (spec.param_id, spec.key, json.dumps(value), datetime.now(UTC).isoformat(timespec="seconds")))

    def forget(self, param_id: str) -> None:
        with self.store.transaction() as c:
            c.execute("DELETE FROM params WHERE param_id=?", (param_id,))


def apply_stored(cfg: Config, params: ParamStore) -> tuple[Config, list[str]]:
    """``cfg`` with the stored values laid over it, each checked as the YAML's; the problems with
    the ones dropped (unknown now, another key, or refused by this config's checks)."""
    specs = available(cfg)
    problems: list[str] = []
    for param_id, (key, value) in sorted(params.stored().items()):
        found = by_id(specs, param_id)
        if found is None or found[1].key != key:
            problems.append(f"stored parameter {param_id} ({key}) is not a parameter of this config; dropped")
            params.forget(param_id)
            continue
        try:
            cfg = with_value(cfg, found[1], value)
        except ParamError as err:
            problems.append(f"stored parameter {err}; dropped, the config's value stays")
            params.forget(param_id)
    return cfg, problems


class ParamServer:
    """Answers the parameter protocol on ``link`` (link thread); ``take_changes`` hands a new
    config to the processing thread. ``report(text, severity)`` sends a STATUSTEXT."""

    def __init__(self, link: Link, cfg: Config, params: ParamStore, report: Callable[[str, str], None],
                 encoding: Encoding = "c_cast") -> None:
        self.link, self.params, self.report, self.encoding = link, params, report, encoding
        self.specs = available(cfg)
        self._lock = threading.Lock()
        self._cfg = cfg  # every accepted value in it, applied or not
        self._version = 0
        self._taken = 0
        self.refused = 0
        self.unknown = 0
        link.on("PARAM_REQUEST_LIST", self.on_request_list)
        link.on("PARAM_REQUEST_READ", self.on_request_read)
        link.on("PARAM_SET", self.on_set)

    @property
    def config(self) -> Config:
        with self._lock:
            return self._cfg

    def _for_us(self, msg: MavMessage) -> bool:
        c = self.link.config
        return msg.target_system in (0, c.system_id) and msg.target_component in (0, c.component_id)

    def send_value(self, index: int) -> bool:
        spec = self.specs[index]
        value = config_value(self.config, spec)
        m = self.link.mav
        return self.link.send(m.MAVLink_param_value_message(spec.param_id.encode("ascii"),
                                                            encode(spec, value, self.encoding), spec.mav_type,
                                                            len(self.specs), index))

    def on_request_list(self, msg: MavMessage, t: float) -> None:
        if not self._for_us(msg):
            return
        for index in range(len(self.specs)):
            self.send_value(index)

    def on_request_read(self, msg: MavMessage, t: float) -> None:
        if not self._for_us(msg):
            return
        index = msg.param_index
        if index < 0:  # by id
            found = by_id(self.specs, _param_id(msg))
            if found is None:
                self._unknown(f"PARAM_REQUEST_READ of unknown parameter {_param_id(msg)!r}")
                return
            index = found[0]
        elif index >= len(self.specs):
            self._unknown(f"PARAM_REQUEST_READ of index {index}, there are {len(self.specs)} parameters")
            return
        self.send_value(index)

    def _unknown(self, what: str) -> None:
        self.unknown += 1
        log_counted(log, self.unknown, "params: %s (%d so far)", what, self.unknown)

    def on_set(self, msg: MavMessage, t: float) -> None:
        if not self._for_us(msg):
            return
        param_id = _param_id(msg)
        found = by_id(self.specs, param_id)
        if found is None:
            self._unknown(f"PARAM_SET of unknown parameter {param_id!r}")
            if msg.target_component == self.link.config.component_id:  # not one meant for another component
                self.report(clip_statustext(f"param {param_id[:16]}: no such parameter"), "warning")
            return
        index, spec = found
        with self._lock:
            try:
                value = decode(spec, msg.param_value, msg.param_type, self.encoding)
                self._cfg = with_value(self._cfg, spec, value)
            except ParamError as err:
                refused, reason = str(err), err.reason
            else:
                refused = reason = ""
                self.params.save(spec, value)
                self._version += 1
        if refused:
            self.refused += 1
            log.warning("PARAM_SET refused: %s", refused)
            self.report(clip_statustext(f"{spec.param_id}: {reason}"), "warning")  # 50 characters: no "refused"
        else:
            log.info("parameter %s (%s) set to %r", spec.param_id, spec.key, value)
        self.send_value(index)

    def take_changes(self) -> Config | None:
        """The config with every value set since the last call, or None if nothing changed."""
        with self._lock:
            if self._version == self._taken:
                return None
            self._taken = self._version
            return self._cfg

    def revert(self, applied: Config, why: str) -> None:
        """The processing thread could not apply the config of the last ``take_changes``: the
        parameters go back to ``applied`` (the config in force), stored and announced."""
        with self._lock:
            changed = [(i, s) for i, s in enumerate(self.specs)
                       if config_value(self._cfg, s) != config_value(applied, s)]
            self._cfg = applied
            self._taken = self._version
            for _, spec in changed:
                self.params.save(spec, config_value(applied, spec))
        log.warning("parameters reverted (%s): %s", why, ", ".join(s.param_id for _, s in changed))
        ids = ",".join(s.param_id for _, s in changed) or "param"
        self.report(clip_statustext(f"{ids} not applied: {why}"), "error")
        for index, _ in changed:
            self.send_value(index)


def _param_id(msg: MavMessage) -> str:
    """The param_id of ``msg`` as text: pymavlink gives a str cut at the first NUL (16 chars when full)."""
    pid = msg.param_id
    if isinstance(pid, bytes):
        pid = pid.decode("ascii", errors="replace")
    return str(pid).split("\x00", 1)[0]
