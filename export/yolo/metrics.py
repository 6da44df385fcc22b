"""Detection metrics on boxes: greedy IoU matching, P/R/F1 at a score threshold, AP@0.5.

Boxes are [n, 4] x0, y0, x1, y1 in pixels. AP is the area under the all-point-interpolated
precision/recall curve (as the official ``ap_per_class``, one class).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# NMS is the runtime's (one copy: the validation's boxes are suppressed exactly as onboard ones),
# re-exported for train.py. Its IoU is box_iou's on float64 boxes (what train.py passes); it is
# not cv2.dnn.NMSBoxes, which differs on zero scores, empty boxes and float32 IoU ties (see nms).
from runtime.stages.holes.tiling import nms as nms


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    lt = np.maximum(a[:, None, :2], b[None, :, :2])
    rb = np.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = np.clip(rb - lt, 0, None).prod(2)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / np.maximum(area_a[:, None] + area_b[None] - inter, 1e-9)


def match(pred: np.ndarray, scores: np.ndarray, truth: np.ndarray, iou: float = 0.5) -> np.ndarray:
    """True-positive flag per prediction (greedy by score, each truth matched once)."""
    tp = np.zeros(len(pred), bool)
    if not len(pred) or not len(truth):
        return tp
    ious = box_iou(pred, truth)
    used = np.zeros(len(truth), bool)
    for i in np.argsort(-scores, kind="stable"):
        cand = np.where(~used & (ious[i] >= iou))[0]
        if cand.size:
            j = cand[np.argmax(ious[i, cand])]
            used[j] = True
            tp[i] = True
    return tp


@dataclass(frozen=True)
class DetectionScores:
    precision: float
    recall: float
    f1: float
    ap50: float
    tp: int
    fp: int
    fn: int
    conf: float

    def as_dict(self) -> dict:
        return {k: round(v, 4) if isinstance(v, float) else v for k, v in self.__dict__.items()}


class Evaluator:
    """Accumulate per-image predictions and truth, then score."""

    def __init__(self, iou: float = 0.5):
        self.iou = iou
        self.scores: list[np.ndarray] = []
        self.tps: list[np.ndarray] = []
        self.n_truth = 0

    def add(self, pred_xyxy: np.ndarray, pred_score: np.ndarray, truth_xyxy: np.ndarray) -> None:
        pred_xyxy = np.asarray(pred_xyxy, np.float64).reshape(-1, 4)
        pred_score = np.asarray(pred_score, np.float64).reshape(-1)
        self.scores.append(pred_score)
        self.tps.append(match(pred_xyxy, pred_score, np.asarray(truth_xyxy).reshape(-1, 4), self.iou))
        self.n_truth += int(np.asarray(truth_xyxy).reshape(-1, 4).shape[0])

    def result(self, conf: float = 0.25) -> DetectionScores:
        scores = np.concatenate(self.scores) if self.scores else np.zeros(0)
        tps = np.concatenate(self.tps) if self.tps else np.zeros(0, bool)
        order = np.argsort(-scores, kind="stable")
        tp_cum = np.cumsum(tps[order])
        fp_cum = np.cumsum(~tps[order])
        recall = tp_cum / max(self.n_truth, 1)
        precision = tp_cum / np.maximum(tp_cum + fp_cum, 1)
        mrec = np.concatenate(([0.0], recall, [1.0]))
        mpre = np.concatenate(([1.0], precision, [0.0]))
        mpre = np.flip(np.maximum.accumulate(np.flip(mpre)))
        idx = np.where(mrec[1:] != mrec[:-1])[0]
        ap = float(np.sum((mrec[idx + 1] - mrec[idx]) * mpre[idx + 1])) if self.n_truth else 0.0
        sel = scores >= conf
        tp = int(tps[sel].sum())
        fp = int(sel.sum() - tp)
        fn = self.n_truth - tp
        p = tp / max(tp + fp, 1)
        r = tp / max(self.n_truth, 1)
        f1 = 2 * p * r / max(p + r, 1e-9)
        return DetectionScores(p, r, f1, ap, tp, fp, fn, conf)

    def best_f1_conf(self) -> float:
        """The score threshold (of 0.05..0.95) with the highest F1."""
        grid = np.round(np.arange(0.05, 0.96, 0.05), 2)
        return float(max(grid, key=lambda c: (self.result(float(c)).f1, -c)))


def cxcywh_to_xyxy(b: np.ndarray) -> np.ndarray:
    b = np.asarray(b, np.float64).reshape(-1, 4)
    return np.column_stack([b[:, 0] - b[:, 2] / 2, b[:, 1] - b[:, 3] / 2, b[:, 0] + b[:, 2] / 2, b[:, 1] + b[:, 3] / 2])
