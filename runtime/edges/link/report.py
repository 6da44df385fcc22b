"""Diagnoses and spray outcomes as messages every ground station shows without a custom dialect.

STATUSTEXT (text <= 50 characters, checked here because pymavlink truncates silently), e.g.
``tree 7 INFESTED cm=0.92 hpa=18/m2 6img``, and NAMED_VALUE_FLOAT values (names <= 10
characters) that QGroundControl and MAVProxy plot and log: ``CM``, ``HPA``, ``TREE``, and per
frame ``HOLES`` and, where the frame's exposure time and the drone's velocity are known, ``SMEAR_PX``
(the motion smear in pixels that the quality gate judges, ``runtime.stages.quality.motion_smear_px``:
the pilot sees how still the hover is).
"""

from __future__ import annotations

import logging
import time

from runtime.edges.link.connection import Link
from runtime.errors import LinkError
from runtime.records import TreeDiagnosis

log = logging.getLogger(__name__)

STATUSTEXT_MAX = 50
NAMED_VALUE_MAX = 10
SEVERITY = {"emergency": 0, "alert": 1, "critical": 2, "error": 3, "warning": 4, "notice": 5, "info": 6, "debug": 7}


def diagnosis_text(label: str, diag: TreeDiagnosis) -> str:
    """The one-line verdict, shortened (never truncated mid-word) to fit STATUSTEXT."""
    hpa = "-" if diag.hpa_per_m2 is None else f"{diag.hpa_per_m2:.0f}/m2"
    parts = [f"tree {label}", diag.state.upper(), f"cm={diag.confidence:.2f}", f"hpa={hpa}", f"{diag.images}img"]
    for n in (5, 4, 3, 2):
        text = " ".join(parts[:n])
        if len(text) <= STATUSTEXT_MAX:
            return text
    raise LinkError(f"tree label {label!r} too long for a {STATUSTEXT_MAX}-character STATUSTEXT")


def clip_statustext(text: str) -> str:
    """``text`` cut to what one STATUSTEXT carries (``STATUSTEXT_MAX`` bytes of UTF-8, never half
    a character): for free-form notices; the verdict line is shortened word-wise by ``diagnosis_text``."""
    return text.encode()[:STATUSTEXT_MAX].decode(errors="ignore")


def check_text(text: str) -> str:
    if len(text.encode()) > STATUSTEXT_MAX:
        raise LinkError(f"STATUSTEXT longer than {STATUSTEXT_MAX} bytes: {text!r}")
    return text


class Reporter:
    def __init__(self, link: Link) -> None:
        self.link = link
        self._boot = time.monotonic()
        self.sent_texts: list[str] = []

    def text(self, text: str, severity: str = "info") -> None:
        m = self.link.mav
        check_text(text)
        self.link.send(m.MAVLink_statustext_message(SEVERITY[severity], text.encode()))
        self.sent_texts.append(text)
        log.info("statustext: %s", text)

    def value(self, name: str, value: float) -> None:
        if len(name) > NAMED_VALUE_MAX:
            raise LinkError(f"NAMED_VALUE_FLOAT name longer than {NAMED_VALUE_MAX}: {name!r}")
        m = self.link.mav
        t_ms = int((time.monotonic() - self._boot) * 1000) & 0xFFFFFFFF
        self.link.send(m.MAVLink_named_value_float_message(t_ms, name.encode(), float(value)))

    def diagnosis(self, label: str, number: int, diag: TreeDiagnosis) -> str:
        text = diagnosis_text(label, diag)
        self.text(text, "warning" if diag.state == "infested" else "info")
        self.value("TREE", number)
        self.value("CM", diag.confidence)
        if diag.hpa_per_m2 is not None:
            self.value("HPA", diag.hpa_per_m2)
        return text

    def frame(self, n_holes: int, motion_smear_px: float | None = None) -> None:
        self.value("HOLES", n_holes)
        if motion_smear_px is not None:
            self.value("SMEAR_PX", motion_smear_px)
