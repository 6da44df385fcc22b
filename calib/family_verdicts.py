"""Held-out tree verdicts per appearance family (issue 13, "Must show": every infested tree
CM >= 0.8 and every healthy one <= 0.2, on every held-out family, direct sun included).

``family_verdicts`` (pure) takes the held-out evaluation rows of one classifier (per tree: its
campaign, tree id, true state, CM and called state; ``evaluation_rows`` reads them from the
``per_tree`` list of ``calib.fit_classifier.evaluate``) and the campaigns' truth
(``campaign_families`` reads ``truth/trees.json`` of each campaign that ``barkscan sim campaign
--families ...`` wrote) and counts, per family on each axis:

- ``bark``: the tree's ``bark_family`` (plates, flakes, furrowed, smooth, scan);
- ``background``: a tree's frames may differ in background. A tree counts once under **every
  distinct background its frames show** (not its majority: with 4 frames and 5 backgrounds a
  majority is often a tie, and a tree seen once against bark-coloured trunks is a tree that met
  them). So the background totals add up to the number of tree-background pairs, not of trees;
  a tree with no frame counts under ``(none)``;
- ``lighting``: the tree's own light as the campaign records it (``tree_lighting``; a campaign
  without it: the most common lighting of its frames). Frames whose auto exposure missed are
  still the tree's light here, as in the simulator's truth.

Counts per family: trees, infested trees and those with CM >= ``cm_infested``, healthy trees and
those with CM <= ``cm_healthy``, wrong calls (called healthy or infested, and not the truth),
unknown calls, and the worst CM per class (the lowest of an infested tree, the highest of a
healthy one). A first row ``all`` counts every tree once. ``in_train`` (the families the
training campaigns hold, ``families_in``) marks each family "in training" or "held out".
``markdown`` writes the table.

``barkscan calib classifier ... --by-family [--by-family-out PATH]`` prints it for every fitted
classifier kind after the per-tree tables and, with ``--by-family-out``, writes it as markdown;
``barkscan calib score ... --by-family`` does the same for a calibration as it is;
``barkscan calib families --calibration FILE --heldout DIR...`` reads the held-out evaluation a
fit or a refit (``python -m calib.fit_classifier --refit FILE``) stored in the evidence file
and prints the same tables, no detector run (the evidence names campaigns, not paths: pass
their folders).

Reproducing a family campaign set and its tables (the 2026-12 family fits; ``S`` and ``T`` are
seeds, ``--infested-fraction 0.5`` as the README's classifier campaigns; ``textures=heldout``
gives the held-out trees' ``scan`` bark the CC0 textures no training scene uses)::

    for S in $(seq 301 310); do barkscan sim campaign --families all --trees 10 --frames 4 \\
        --infested-fraction 0.5 --seed $S --out out/campaigns_fam/train_$S; done
    for T in $(seq 401 404); do barkscan sim campaign --families 'all;textures=heldout' --trees 10 \\
        --frames 4 --infested-fraction 0.5 --seed $T --out out/campaigns_fam/test_$T; done
    barkscan calib classifier --campaign out/campaigns_fam/train_* --heldout out/campaigns_fam/test_* \\
        --detector yolov7 --yolo-model CANDIDATE.onnx [--seg-model TRUNK.onnx] \\
        --out out/calib_fam/classifier.yaml --store out/calib_fam/frames.sqlite \\
        --by-family --by-family-out out/calib_fam/classifier_yolov7_families.md

``--yolo-model`` / ``--seg-model`` override ``holes.yolov7.model`` (and ``holes.fusion.yolov7_model``) /
``segmentation.model`` of the config (``--config FILE`` sets any other key); ``--out`` away from ``calib/`` keeps the
shipped calibration untouched, and the previous models on the same sets are the same command
without the overrides (another ``--out``). Leave-one-family-out: train on
``--families 'all;bark=-smooth'`` and hold out ``--families 'all;bark=smooth'`` (likewise
``background=``, ``lighting=``); the "held out" column then names the family left out.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from runtime.errors import InputError

AXES: tuple[str, ...] = ("bark", "background", "lighting")
STATES: tuple[str, ...] = ("healthy", "infested")
NO_FRAMES = "(none)"  # the background family of a tree without frames


@dataclass(frozen=True)
class TreeFamilies:
    """One simulated tree's families, from its campaign's ``truth/trees.json``."""

    campaign: str  # the campaign folder's name, as the evaluation rows name it
    tree_id: str
    state: str  # the truth
    bark: str
    backgrounds: tuple[str, ...]  # the distinct backgrounds of its frames, in frame order
    lighting: str  # the tree's own light
    scan_texture: str | None = None
    hole_looks: str = "classic"

    def of(self, axis: str) -> tuple[str, ...]:
        """The families this tree counts under on ``axis``."""
        if axis == "bark":
            return (self.bark,)
        if axis == "background":
            return self.backgrounds or (NO_FRAMES,)
        if axis == "lighting":
            return (self.lighting,)
        raise ValueError(f"axis must be one of {', '.join(AXES)}, got {axis!r}")


@dataclass(frozen=True)
class HeldOutRow:
    """One held-out tree as a classifier called it."""

    campaign: str
    tree_id: str
    truth: str  # healthy or infested
    cm: float
    state: str  # the called state: infested, healthy or unknown


@dataclass(frozen=True)
class FamilyVerdict:
    """The held-out trees of one family on one axis (``axis`` "all": every tree)."""

    axis: str
    family: str
    infested: int
    infested_met: int  # infested trees with CM >= cm_infested
    healthy: int
    healthy_met: int  # healthy trees with CM <= cm_healthy
    wrong: int  # called healthy or infested, and not the truth
    unknown: int
    lowest_infested_cm: float | None  # None: no infested tree
    highest_healthy_cm: float | None  # None: no healthy tree
    in_train: bool | None = None  # None: not known (no training campaigns given)

    @property
    def trees(self) -> int:
        return self.infested + self.healthy

    @property
    def aim_met(self) -> bool:
        return self.infested_met == self.infested and self.healthy_met == self.healthy


# ---------------------------------------------------------------- the edges: truth and evaluation rows


def _text(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value:
        raise InputError(f"{where}: expected a name, got {value!r}")
    return value


def tree_families(campaign: str, entry: Any, where: str) -> TreeFamilies:
    """One ``trees.json`` entry's families; a clear error for an entry a campaign written before
    the simulator's families (no ``bark_family`` or ``background``) or a broken one lacks."""
    if not isinstance(entry, dict):
        raise InputError(f"{where}: expected a tree's mapping, got {entry!r}")
    tree_id = _text(entry.get("tree_id"), f"{where}: tree_id")
    where = f"{where} ({tree_id})"
    for key in ("bark_family", "background"):
        if key not in entry:
            raise InputError(f"{where}: no {key!r}: a campaign written before the simulator's appearance families; "
                             f"write it again with barkscan sim campaign --families ...")
    state = _text(entry.get("state"), f"{where}: state")
    if state not in STATES:
        raise InputError(f"{where}: state must be one of {', '.join(STATES)}, got {state!r}")
    backgrounds = entry["background"]
    if not isinstance(backgrounds, list):
        raise InputError(f"{where}: background: expected a list of the frames' backgrounds, got {backgrounds!r}")
    distinct = tuple(dict.fromkeys(_text(b, f"{where}: background[{i}]") for i, b in enumerate(backgrounds)))
    light = entry.get("tree_lighting")
    if light is None:
        lights = entry.get("lighting") or []
        if not isinstance(lights, list) or not lights:
            raise InputError(f"{where}: neither tree_lighting nor the frames' lighting is recorded")
        light = Counter(_text(v, f"{where}: lighting") for v in lights).most_common(1)[0][0]
    texture = entry.get("scan_texture")
    return TreeFamilies(campaign, tree_id, state, _text(entry["bark_family"], f"{where}: bark_family"), distinct,
                        _text(light, f"{where}: tree_lighting"),
                        None if texture is None else _text(texture, f"{where}: scan_texture"),
                        _text(entry.get("hole_looks", "classic"), f"{where}: hole_looks"))


def read_families(campaign: Path) -> dict[str, TreeFamilies]:
    """Per tree id, the families of one campaign folder (its ``truth/trees.json``)."""
    root = Path(campaign)
    path = root / "truth" / "trees.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise InputError(f"{path}: a labelled campaign needs truth/trees.json ({err.strerror or err})") from err
    except ValueError as err:
        raise InputError(f"{path}: not valid JSON ({err})") from err
    trees = data.get("trees") if isinstance(data, dict) else None
    if not isinstance(trees, list):
        raise InputError(f"{path}: expected a mapping with a list 'trees'")
    out: dict[str, TreeFamilies] = {}
    for i, entry in enumerate(trees):
        t = tree_families(root.name, entry, f"{path}: trees[{i}]")
        if t.tree_id in out:
            raise InputError(f"{path}: tree {t.tree_id!r} listed twice")
        out[t.tree_id] = t
    return out


def campaign_families(campaigns: Iterable[Path | str]) -> dict[tuple[str, str], TreeFamilies]:
    """Per (campaign name, tree id), the families of every tree of ``campaigns`` (folders). The
    evaluation names a campaign by its folder's name, so two folders of one name are an error."""
    out: dict[tuple[str, str], TreeFamilies] = {}
    seen: dict[str, Path] = {}
    for c in campaigns:
        root = Path(c)
        if root.name in seen:
            raise InputError(f"campaigns {seen[root.name]} and {root} share the folder name {root.name!r}, which is "
                             f"all an evaluation row names: rename one")
        seen[root.name] = root
        for tree_id, t in read_families(root).items():
            out[(root.name, tree_id)] = t
    return out


def families_in(families: Iterable[TreeFamilies]) -> dict[str, frozenset[str]]:
    """Per axis, the families some tree of ``families`` counts under (e.g. the training set's)."""
    trees = list(families)
    return {axis: frozenset(f for t in trees for f in t.of(axis)) for axis in AXES}


def evaluation_rows(evaluation: Mapping[str, Any], model: str) -> list[HeldOutRow]:
    """The held-out rows of classifier kind ``model`` in an evaluation (``per_tree`` of
    ``calib.fit_classifier.evaluate``, as stored in the evidence file)."""
    if model not in evaluation:
        raise InputError(f"evaluation has no classifier {model!r} (has: {', '.join(evaluation) or 'none'})")
    per = evaluation[model].get("per_tree") if isinstance(evaluation[model], Mapping) else None
    if not isinstance(per, list):
        raise InputError(f"evaluation of {model}: no per_tree list")
    rows = []
    for i, r in enumerate(per):
        where = f"evaluation of {model}: per_tree[{i}]"
        if not isinstance(r, Mapping):
            raise InputError(f"{where}: expected a mapping, got {r!r}")
        try:
            cm = r["cm"]
            if isinstance(cm, bool) or not isinstance(cm, (int, float)):
                raise InputError(f"{where}: cm must be a number, got {cm!r}")
            rows.append(HeldOutRow(_text(r["campaign"], f"{where}: campaign"),
                                   _text(r["tree_id"], f"{where}: tree_id"), _text(r["truth"], f"{where}: truth"),
                                   float(cm), _text(r["state"], f"{where}: state")))
        except KeyError as err:
            raise InputError(f"{where}: no {err.args[0]!r}") from err
    return rows


# ---------------------------------------------------------------- the counts


def _check_row(r: HeldOutRow, families: Mapping[tuple[str, str], TreeFamilies]) -> TreeFamilies:
    where = f"held-out tree {r.campaign}/{r.tree_id}"
    if r.truth not in STATES:
        raise InputError(f"{where}: truth must be one of {', '.join(STATES)}, got {r.truth!r}")
    if not (math.isfinite(r.cm) and 0.0 <= r.cm <= 1.0):
        raise InputError(f"{where}: CM must be within 0..1, got {r.cm!r}")
    if r.state not in (*STATES, "unknown"):
        raise InputError(f"{where}: state must be infested, healthy or unknown, got {r.state!r}")
    t = families.get((r.campaign, r.tree_id))
    if t is None:
        known = sorted({c for c, _ in families})
        raise InputError(f"{where}: not in the campaigns' truth given (campaigns: {', '.join(known) or 'none'}); pass "
                         f"the held-out campaign folders the evaluation was made on")
    if t.state != r.truth:
        raise InputError(f"{where}: the evaluation says {r.truth}, the campaign's truth says {t.state}: another "
                         f"campaign of the same folder name?")
    return t


def _tally(axis: str, family: str, rows: Sequence[HeldOutRow], cm_infested: float, cm_healthy: float,
           in_train: bool | None) -> FamilyVerdict:
    inf = [r.cm for r in rows if r.truth == "infested"]
    hea = [r.cm for r in rows if r.truth == "healthy"]
    return FamilyVerdict(
        axis, family, len(inf), sum(cm >= cm_infested for cm in inf), len(hea), sum(cm <= cm_healthy for cm in hea),
        sum(r.state in STATES and r.state != r.truth for r in rows), sum(r.state == "unknown" for r in rows),
        min(inf) if inf else None, max(hea) if hea else None, in_train)


def family_verdicts(rows: Sequence[HeldOutRow], families: Mapping[tuple[str, str], TreeFamilies],
                    cm_infested: float = 0.8, cm_healthy: float = 0.2,
                    in_train: Mapping[str, frozenset[str]] | None = None) -> tuple[FamilyVerdict, ...]:
    """The ``all`` row, then per axis (``AXES``) and family (sorted by name) the counts of the
    held-out ``rows`` (module doc). ``families``: per (campaign, tree id) the truth
    (``campaign_families``); every row must be in it with the same true state. ``in_train``:
    per axis the training campaigns' families (``families_in``), or None."""
    if not (0.0 <= cm_healthy < cm_infested <= 1.0):
        raise ValueError(f"need 0 <= cm_healthy < cm_infested <= 1, got cm_healthy={cm_healthy}, "
                         f"cm_infested={cm_infested}")
    seen: set[tuple[str, str]] = set()
    checked = []
    for r in rows:
        if (r.campaign, r.tree_id) in seen:
            raise InputError(f"held-out tree {r.campaign}/{r.tree_id}: listed twice in the evaluation")
        seen.add((r.campaign, r.tree_id))
        checked.append((r, _check_row(r, families)))
    out = [_tally("all", "all", [r for r, _ in checked], cm_infested, cm_healthy, None)]
    for axis in AXES:
        groups: dict[str, list[HeldOutRow]] = {}
        for r, t in checked:
            for fam in t.of(axis):
                groups.setdefault(fam, []).append(r)
        for fam in sorted(groups):
            known = None if in_train is None else fam in in_train.get(axis, frozenset())
            out.append(_tally(axis, fam, groups[fam], cm_infested, cm_healthy, known))
    return tuple(out)


# ---------------------------------------------------------------- the table


def _cm(v: float | None) -> str:
    return "-" if v is None else f"{v:.3f}"


def _met(met: int, n: int) -> str:
    return "-" if n == 0 else f"{met}/{n}"


def markdown(verdicts: Sequence[FamilyVerdict], title: str = "", cm_infested: float = 0.8,
             cm_healthy: float = 0.2) -> str:
    """``verdicts`` as a markdown table, under ``title`` (a line of its own when given)."""
    with_train = any(v.in_train is not None for v in verdicts)
    head = ["axis", "family", *(["training"] if with_train else []), "trees", f"infested CM >= {cm_infested:g}",
            f"healthy CM <= {cm_healthy:g}", "wrong", "unknown", "lowest infested CM", "highest healthy CM", "aim"]
    align = ["---", "---", *(["---"] if with_train else []), *["---:"] * 8]
    lines = [f"**{title}**", ""] if title else []
    lines += ["| " + " | ".join(head) + " |", "| " + " | ".join(align) + " |"]
    for v in verdicts:
        train = [] if not with_train else ["-" if v.in_train is None else ("in training" if v.in_train else "held out")]
        cells = [v.axis, v.family, *train, str(v.trees), _met(v.infested_met, v.infested),
                 _met(v.healthy_met, v.healthy), str(v.wrong), str(v.unknown), _cm(v.lowest_infested_cm),
                 _cm(v.highest_healthy_cm), "yes" if v.aim_met else "NO"]
        lines.append("| " + " | ".join(cells) + " |")
    pairs = sum(v.trees for v in verdicts if v.axis == "background")
    total = next((v.trees for v in verdicts if v.axis == "all"), 0)
    lines += ["", f"{total} held-out trees; background: a tree counts under every background its frames show "
                  f"({pairs} tree-background pairs); lighting: the tree's own light."]
    return "\n".join(lines)


def report(evaluation: Mapping[str, Any], families: Mapping[tuple[str, str], TreeFamilies],
           in_train: Mapping[str, frozenset[str]] | None = None, heading: str = "",
           cm_infested: float = 0.8, cm_healthy: float = 0.2) -> str:
    """The markdown tables of every classifier kind in ``evaluation`` (per ``heading``: e.g. the
    detector), one after another."""
    parts = []
    for model in evaluation:
        verdicts = family_verdicts(evaluation_rows(evaluation, model), families, cm_infested, cm_healthy, in_train)
        title = f"{heading + ': ' if heading else ''}{model}, held-out trees per family"
        parts.append(markdown(verdicts, title, cm_infested, cm_healthy))
    return "\n\n".join(parts) + "\n"


__all__ = ["AXES", "TreeFamilies", "HeldOutRow", "FamilyVerdict", "tree_families", "read_families",
           "campaign_families", "families_in", "evaluation_rows", "family_verdicts", "markdown", "report"]
