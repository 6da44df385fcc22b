"""The tree classifier's training evidence: the labelled trees each fit came from and its held-out
scores, kept in a file of their own beside the calibration the service loads.

The calibration (``calib/classifier.yaml``) holds only the fits, small enough to read at boot.
Its ``evidence`` key names the evidence file (``calib/classifier_evidence.json``, relative to the
calibration): per hole detector the training trees, one JSON object per line so that a refit
diffs tree by tree, the held-out trees (version 2: with their frames' areas and shadow shares, so
that a refit of the model can score itself again without running the detectors) and the held-out
evaluation. ``barkscan calib classifier`` writes both files; the report's calibration plot,
``calib score`` and refits (``python -m calib.fit_classifier --refit``) read the evidence. A
calibration written before the split carries its trees and evaluation inside each detector's
entry; they are read from there. Version 1 evidence has no held-out trees.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from runtime.errors import InputError
from runtime.stages.diagnosis import EVIDENCE_FORMAT

log = logging.getLogger(__name__)

EVIDENCE_VERSION = 2  # 1: training trees and evaluation; 2: also the held-out trees
INLINE_KEYS = ("trees", "evaluation")  # where a calibration written before the split kept its evidence


@dataclass(frozen=True)
class LabelledTree:
    """One labelled tree as the fits see it: its truth and the evidence the pipeline pooled.

    ``holes`` and ``hpa_per_m2`` count the detections at the detector's ``min_hole_score``;
    ``hole_scores`` (each usable frame's detection scores) is what they are counted from while
    the cut is chosen, and is not stored."""

    campaign: str
    tree_id: str
    state: str  # the truth: healthy or infested
    lighting: str  # the most common lighting of its frames
    density_per_m2: float | None  # true holes per m2 of bark
    images: int  # usable frames
    frames: int
    area_m2: float
    frame_area_m2: tuple[float, ...] = ()  # usable frames, in order
    frame_shadow: tuple[float, ...] = ()  # their shadow fraction (the hard-light measure)
    holes: int = 0
    hpa_per_m2: float | None = None
    hole_scores: tuple[np.ndarray, ...] = field(default=(), compare=False, repr=False)

    def to_plain(self) -> dict[str, Any]:
        """The stored fields as JSON values, in file order (``hole_scores`` left out)."""
        return {"campaign": self.campaign, "tree_id": self.tree_id, "state": self.state, "lighting": self.lighting,
                "density_per_m2": self.density_per_m2, "images": self.images, "frames": self.frames,
                "area_m2": self.area_m2, "frame_area_m2": list(self.frame_area_m2),
                "frame_shadow": list(self.frame_shadow), "holes": self.holes, "hpa_per_m2": self.hpa_per_m2}

    @classmethod
    def from_plain(cls, d: Any, where: str) -> LabelledTree:
        if not isinstance(d, dict):
            raise InputError(f"{where}: expected a tree's mapping, got {d!r}")
        try:
            density, hpa = d.get("density_per_m2"), d.get("hpa_per_m2")
            return cls(str(d["campaign"]), str(d["tree_id"]), str(d["state"]), str(d["lighting"]),
                       None if density is None else float(density), int(d["images"]), int(d["frames"]),
                       float(d["area_m2"]), tuple(float(v) for v in d.get("frame_area_m2", ())),
                       tuple(float(v) for v in d.get("frame_shadow", ())), int(d.get("holes", 0)),
                       None if hpa is None else float(hpa))
        except KeyError as err:
            raise InputError(f"{where}: tree without {err.args[0]!r}") from err
        except (TypeError, ValueError) as err:
            raise InputError(f"{where}: {err}") from err


@dataclass(frozen=True)
class DetectorEvidence:
    """What one detector's fits came from: the training trees, the held-out trees (counted at the
    same cut) and how the fits scored on them (per model: overall and per lighting, and each
    tree's ``per_tree`` row)."""

    trees: tuple[LabelledTree, ...]
    evaluation: dict[str, Any] | None = None
    heldout: tuple[LabelledTree, ...] = ()


def evidence_name(calibration: Path) -> str:
    """The evidence file a calibration's fit writes beside it: ``<stem>_evidence.json``."""
    return f"{Path(calibration).stem}_evidence.json"


def _detectors(data: Any, path: Path, key: str = "detectors") -> dict[str, Any]:
    det = data.get(key) if isinstance(data, dict) else None
    if det is None:
        return {}
    if not isinstance(det, dict):
        raise InputError(f"{path}: {key}: expected a mapping per detector, got {det!r}")
    return det


def _parse(entries: Mapping[str, Any], path: Path) -> dict[str, DetectorEvidence]:
    out = {}
    for name, entry in entries.items():
        if not isinstance(entry, dict):
            raise InputError(f"{path}: detectors.{name}: expected a mapping, got {entry!r}")
        trees, heldout = (tuple(LabelledTree.from_plain(t, f"{path}: detectors.{name}.{key}[{i}]")
                                for i, t in enumerate(entry.get(key) or ())) for key in ("trees", "heldout"))
        out[name] = DetectorEvidence(trees, entry.get("evaluation"), heldout)
    return out


def read_evidence(path: Path) -> dict[str, DetectorEvidence]:
    """Per detector, the evidence in ``path`` (an evidence file)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise InputError(f"{path}: classifier evidence unreadable ({err.strerror or err})") from err
    except ValueError as err:
        raise InputError(f"{path}: classifier evidence is not valid JSON ({err})") from err
    if not isinstance(data, dict) or data.get("format") != EVIDENCE_FORMAT:
        raise InputError(f"{path}: not classifier evidence (format must be {EVIDENCE_FORMAT!r})")
    return _parse(_detectors(data, path), path)


def load_evidence(calibration: Path, data: Any = None) -> dict[str, DetectorEvidence]:
    """Per detector, the evidence of the calibration file ``calibration`` (``data``: its YAML,
    when already read): from the evidence file it names, or from its own entries when written
    before the split. A named evidence file that is missing is logged and gives no evidence."""
    calibration = Path(calibration)
    if data is None:
        try:
            data = yaml.safe_load(calibration.read_text(encoding="utf-8"))
        except OSError as err:
            raise InputError(f"{calibration}: classifier calibration unreadable ({err.strerror or err})") from err
        except yaml.YAMLError as err:
            raise InputError(f"{calibration}: classifier calibration is not valid YAML ({err})") from err
    name = data.get("evidence") if isinstance(data, dict) else None
    if name is None:
        return _parse({k: v for k, v in _detectors(data, calibration).items()
                       if isinstance(v, dict) and any(key in v for key in INLINE_KEYS)}, calibration)
    path = calibration.parent / str(name)
    if not path.is_file():
        log.warning("%s: its evidence file %s is missing: no training trees to show", calibration, path)
        return {}
    return read_evidence(path)


def _holds_records(v: Any) -> bool:
    return isinstance(v, dict) or (isinstance(v, list) and any(isinstance(x, dict) for x in v))


def dumps(obj: Any, indent: int = 0) -> str:
    """JSON with one line per record: a mapping that holds mappings (or lists of them) spreads
    over lines, a list of mappings puts one per line, anything else stays on one line."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(obj, dict) and any(_holds_records(v) for v in obj.values()):
        items = [f"{inner}{json.dumps(k)}: {dumps(v, indent + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + f"\n{pad}}}"
    if isinstance(obj, list) and obj and all(isinstance(v, dict) for v in obj):
        return "[\n" + ",\n".join(inner + dumps(v, indent + 1) for v in obj) + f"\n{pad}]"
    return json.dumps(obj)


def write_evidence(path: Path, detectors: Mapping[str, DetectorEvidence], calibration: str) -> Path:
    """Write the evidence of every detector in ``detectors`` to ``path``; ``calibration`` names
    the fits file it belongs to."""
    data = {"format": EVIDENCE_FORMAT, "version": EVIDENCE_VERSION, "calibration": calibration,
            "detectors": {name: {"trees": [t.to_plain() for t in ev.trees],
                                 **({"heldout": [t.to_plain() for t in ev.heldout]} if ev.heldout else {}),
                                 **({"evaluation": ev.evaluation} if ev.evaluation is not None else {})}
                          for name, ev in detectors.items()}}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dumps(data) + "\n", encoding="utf-8")
    return path
