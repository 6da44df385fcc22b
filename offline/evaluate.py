"""Hole-level accuracy: one-to-one matching of detections to true holes, and P/R/F1.

Matching rule (thesis ch. 4.3 counts true/false positives per annotated hole; this makes it exact):

* one-to-one: a true hole is matched by at most one detection, a detection matches at most one
  true hole;
* a detection may match a true hole when the distance between their centres is at most
  ``max(r_true, tolerance_px)`` (full-frame px): the detection's centre lies on the true hole, with
  a floor of ``tolerance_px`` so that holes only a few pixels across are not judged on sub-pixel
  placement;
* greedy by detection score, best first; each detection takes the nearest still-unmatched true
  hole it may match. Ties are broken by position (x, then y, then radius), never by input order,
  so the counts do not depend on the order of either list.

Unmatched detections are false positives, unmatched true holes false negatives. Precision with no
detections, and recall with no true holes, are 1 (nothing claimed wrongly / nothing missed).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from runtime.records import Holes

DEFAULT_TOLERANCE_PX = 3.0


@dataclass(frozen=True)
class MatchCounts:
    """True positives, false positives, false negatives (summable)."""

    tp: int = 0
    fp: int = 0
    fn: int = 0

    def __add__(self, other: "MatchCounts") -> "MatchCounts":
        return MatchCounts(self.tp + other.tp, self.fp + other.fp, self.fn + other.fn)

    @property
    def precision(self) -> float:
        return self.tp / (self.tp + self.fp) if self.tp + self.fp else 1.0

    @property
    def recall(self) -> float:
        return self.tp / (self.tp + self.fn) if self.tp + self.fn else 1.0

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0


@dataclass(frozen=True)
class Matching:
    """``pairs`` (K, 2) of (detection index, truth index) and the counts."""

    pairs: np.ndarray
    counts: MatchCounts


def _order(xy: np.ndarray, r: np.ndarray, score: np.ndarray | None = None) -> np.ndarray:
    keys = [r, xy[:, 1], xy[:, 0]]  # np.lexsort: last key is primary
    if score is not None:
        keys.append(-score)
    return np.lexsort(keys) if len(r) else np.zeros(0, np.int64)


def match_holes(detected: Holes, truth: Holes, tolerance_px: float = DEFAULT_TOLERANCE_PX) -> Matching:
    """Match ``detected`` to ``truth`` (both full-frame px) by the rule in the module docstring."""
    if tolerance_px < 0:
        raise ValueError(f"tolerance_px must be >= 0, got {tolerance_px}")
    d_xy = np.asarray(detected.xy_px, np.float64).reshape(-1, 2)
    t_xy = np.asarray(truth.xy_px, np.float64).reshape(-1, 2)
    t_r = np.asarray(truth.radius_px, np.float64)
    nd, nt = len(d_xy), len(t_xy)
    if nd == 0 or nt == 0:
        return Matching(np.zeros((0, 2), np.int64), MatchCounts(0, nd, nt))
    t_rank = np.empty(nt, np.int64)
    t_rank[_order(t_xy, t_r)] = np.arange(nt)  # tie-break among equally near truths
    reach = np.maximum(t_r, tolerance_px)
    dist = np.hypot(d_xy[:, None, 0] - t_xy[None, :, 0], d_xy[:, None, 1] - t_xy[None, :, 1])
    allowed = dist <= reach[None, :]
    taken = np.zeros(nt, bool)
    pairs = []
    for i in _order(d_xy, np.asarray(detected.radius_px, np.float64), np.asarray(detected.score, np.float64)):
        cand = np.flatnonzero(allowed[i] & ~taken)
        if cand.size == 0:
            continue
        j = cand[np.lexsort((t_rank[cand], dist[i, cand]))[0]]
        taken[j] = True
        pairs.append((int(i), int(j)))
    tp = len(pairs)
    return Matching(np.asarray(pairs, np.int64).reshape(-1, 2), MatchCounts(tp, nd - tp, nt - tp))


def aggregate(results: Iterable[tuple[str, MatchCounts]]) -> dict[str, MatchCounts]:
    """Sum counts per group (e.g. lighting); the key ``"all"`` holds the total over every group.
    Precision, recall and F1 of a group are then micro-averaged over its holes."""
    out: dict[str, MatchCounts] = {"all": MatchCounts()}
    for group, counts in results:
        if group == "all":
            raise ValueError("group name 'all' is reserved for the total")
        out[group] = out.get(group, MatchCounts()) + counts
        out["all"] = out["all"] + counts
    return out
