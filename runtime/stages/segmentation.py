"""The trunk stage (thesis ch. 3): an RGB frame in, the inspected trunk's mask and extent out.

``TrunkSegmenter(config)`` opens the ONNX model once and checks its contract (task
``segmentation``, output kind ``binary_logits``, input and output names); calling it with an
HxWx3 uint8 RGB image returns a ``TrunkMask`` at the image's full resolution:

1. ``preprocess``: resize to the contract's input size (INTER_AREA), scale, normalise, NCHW;
   the export parity check (``export.segmentation``) uses this very function.
2. run the model, threshold the logits (sigmoid(logit) > threshold  <=>  logit > logit(threshold)).
3. ``choose_trunk``: the inspected trunk is the main foreground component: the largest, or,
   among components nearly as large (``close_area_ratio``), the one nearest the image centre.
   Holes inside it are filled (a trunk has none; bright highlights can punch them).
4. upsample to full resolution from the logits (bilinear, as the network's own output layer),
   restricted to the chosen component, so edges keep sub-pixel precision.
5. ``trunk_extent``: ``height_px`` = rows the trunk covers, ``width_px`` = mask pixels /
   ``height_px`` (the mean row width), so ``width_px * height_px`` is the trunk area in pixels as
   the bark-area formula ``a = 0.5*pi*d^2*w*h/(fx*fy)`` needs.

No trunk (nothing above threshold, or less than ``min_coverage`` of the image) gives an empty
``TrunkMask`` (width = height = 0), never an exception.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from runtime.errors import FrameError, ModelError
from runtime.inference.contract import ModelContract
from runtime.inference.session import open_session
from runtime.records import TrunkMask

log = logging.getLogger(__name__)

_OUTSIDE_LOGIT = -30.0  # logit given to pixels far from the chosen component before upsampling


@dataclass(frozen=True)
class SegmentationConfig:
    """``segmentation:`` section. The model file carries its own preprocessing (contract)."""

    model: Path = Path("models/trunk-lraspp-mnv3.onnx")
    threads: int = field(default=2, metadata={"min": 1, "max": 64})
    threshold: float = field(default=0.5, metadata={"min": 0.01, "max": 0.99})  # trunk probability
    min_coverage: float = field(default=0.01, metadata={"min": 0.0, "max": 1.0})  # of the image, else empty
    close_area_ratio: float = field(default=0.7, metadata={"min": 0.0, "max": 1.0})  # "nearly as large"
    fill_holes: bool = True
    # (height, width) in px, only for models whose contract has no fixed input size
    input_hw: tuple[int, int] | None = field(default=None, metadata={"min": 32, "max": 8192})


@dataclass(frozen=True)
class Preprocessing:
    """What the model expects, read from its contract."""

    input_hw: tuple[int, int]
    scale: float = 1.0 / 255.0
    mean: tuple[float, float, float] = (0.485, 0.456, 0.406)
    std: tuple[float, float, float] = (0.229, 0.224, 0.225)
    color: str = "RGB"

    @classmethod
    def from_contract(cls, contract: ModelContract, input_hw: tuple[int, int] | None = None) -> "Preprocessing":
        hw = tuple(contract.input_hw) if contract.input_hw is not None else input_hw
        if hw is None:
            raise ModelError("model contract has no input_hw; set segmentation.input_hw in the config")
        return cls(input_hw=(int(hw[0]), int(hw[1])), scale=float(contract.scale),
                   mean=_per_channel(contract.mean, "mean"), std=_per_channel(contract.std, "std"),
                   color=contract.color)


def _per_channel(values: tuple[float, ...], name: str) -> tuple[float, float, float]:
    """A contract's per-channel ``mean`` or ``std`` as three floats; ModelError for another count."""
    if len(values) != 3:
        raise ModelError(f"model contract: {name} must have 3 values (one per colour channel), got {len(values)}")
    return float(values[0]), float(values[1]), float(values[2])


def check_rgb(rgb: np.ndarray, where: str = "image") -> None:
    if not isinstance(rgb, np.ndarray) or rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        got = f"{rgb.dtype} {rgb.shape}" if isinstance(rgb, np.ndarray) else type(rgb).__name__
        raise FrameError(f"{where}: trunk segmentation needs an HxWx3 uint8 RGB image, got {got}")
    if rgb.shape[0] < 2 or rgb.shape[1] < 2:
        raise FrameError(f"{where}: image of {rgb.shape[1]}x{rgb.shape[0]} px is too small")


def preprocess(rgb: np.ndarray, prep: Preprocessing) -> np.ndarray:
    """HxWx3 uint8 RGB -> [1, 3, h, w] float32 as the model wants (pure function)."""
    check_rgb(rgb)
    h, w = prep.input_hw
    interp = cv2.INTER_AREA if (rgb.shape[0] >= h and rgb.shape[1] >= w) else cv2.INTER_LINEAR
    small = cv2.resize(rgb, (w, h), interpolation=interp)
    if prep.color == "BGR":
        small = small[:, :, ::-1]
    x = small.astype(np.float32) * np.float32(prep.scale)
    x -= np.asarray(prep.mean, np.float32)
    x /= np.asarray(prep.std, np.float32)
    return np.ascontiguousarray(x.transpose(2, 0, 1)[None])


def fill_mask_holes(mask: np.ndarray) -> np.ndarray:
    """Fill background regions of a bool mask that do not touch the image border."""
    n, labels = cv2.connectedComponents((~mask).astype(np.uint8), connectivity=4)
    if n <= 1:
        return mask.copy()
    border = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    return ~np.isin(labels, border[border > 0])


def choose_trunk(foreground: np.ndarray, close_area_ratio: float = 0.7) -> np.ndarray:
    """The inspected trunk among the foreground components (bool mask, same shape; may be empty).

    The largest component wins unless others reach ``close_area_ratio`` of its area; among those
    the one whose centroid is nearest the image centre (distances relative to the image size).
    """
    n, labels, stats, centroids = cv2.connectedComponentsWithStats(foreground.astype(np.uint8), connectivity=8)
    if n <= 1:
        return np.zeros(foreground.shape, bool)
    areas = stats[1:, cv2.CC_STAT_AREA].astype(np.float64)
    candidates = np.flatnonzero(areas >= close_area_ratio * areas.max()) if close_area_ratio > 0 else \
        np.arange(len(areas))
    h, w = foreground.shape
    d = np.hypot((centroids[1:, 0] - (w - 1) / 2) / w, (centroids[1:, 1] - (h - 1) / 2) / h)
    best = candidates[np.argmin(d[candidates])] if len(candidates) > 1 else int(np.argmax(areas))
    return labels == best + 1


def trunk_extent(mask: np.ndarray) -> tuple[tuple[int, int, int, int], float, float]:
    """(bbox_xyxy with exclusive x1, y1), width_px (mean row width), height_px (rows covered)."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return (0, 0, 0, 0), 0.0, 0.0
    cols = np.flatnonzero(mask.any(axis=0))
    height = float(rows.size)
    width = float(np.count_nonzero(mask)) / height
    return (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1), width, height


def empty_trunk(shape_hw: tuple[int, int]) -> TrunkMask:
    return TrunkMask(mask=np.zeros(shape_hw, bool), bbox_xyxy=(0, 0, 0, 0), width_px=0.0, height_px=0.0,
                     coverage=0.0)


def postprocess(logits: np.ndarray, full_hw: tuple[int, int], config: SegmentationConfig) -> TrunkMask:
    """[h, w] logits at model resolution -> the chosen trunk at ``full_hw`` (pure function)."""
    t = math.log(config.threshold / (1.0 - config.threshold))
    logits = np.asarray(logits, np.float32)
    chosen = choose_trunk(logits > t, config.close_area_ratio)
    if not chosen.any():
        return empty_trunk(full_hw)
    if config.fill_holes:
        chosen = fill_mask_holes(chosen)
    # inside: at least just above threshold; a 2-px band outside keeps its logits (for the edge);
    # beyond: far below threshold, so bilinear upsampling reproduces the network's own edge
    band = cv2.dilate(chosen.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    score = np.where(chosen, np.maximum(logits, t + 1.0), np.where(band, np.minimum(logits, t - 1e-3), _OUTSIDE_LOGIT))
    full = cv2.resize(score.astype(np.float32), (full_hw[1], full_hw[0]), interpolation=cv2.INTER_LINEAR) > t
    coverage = float(np.count_nonzero(full)) / (full_hw[0] * full_hw[1])
    if coverage < config.min_coverage or coverage == 0.0:
        return empty_trunk(full_hw)
    bbox, width, height = trunk_extent(full)
    return TrunkMask(mask=full, bbox_xyxy=bbox, width_px=width, height_px=height, coverage=coverage)


def check_contract(contract: ModelContract | None, path: str, input_names: tuple[str, ...],
                   output_names: tuple[str, ...]) -> ModelContract:
    if contract is None:
        raise ModelError(f"{path}: no barkscan model contract in the ONNX metadata (export it with "
                         "`barkscan export segmentation`)")
    if contract.task != "segmentation":
        raise ModelError(f"{path}: contract task is {contract.task!r}, the trunk stage needs 'segmentation'")
    if contract.output_kind != "binary_logits":
        raise ModelError(f"{path}: contract output_kind is {contract.output_kind!r}, need 'binary_logits'")
    if contract.input_name not in input_names:
        raise ModelError(f"{path}: contract input {contract.input_name!r} is not a model input {input_names}")
    if contract.output_name not in output_names:
        raise ModelError(f"{path}: contract output {contract.output_name!r} is not a model output {output_names}")
    return contract


class TrunkSegmenter:
    """Callable trunk stage; the ONNX session is opened once, at construction."""

    def __init__(self, config: SegmentationConfig | None = None) -> None:
        self.config = config or SegmentationConfig()
        loaded = open_session(self.config.model, threads=self.config.threads)
        self.path = loaded.path
        self.contract = check_contract(loaded.contract, loaded.path, loaded.input_names, loaded.output_names)
        self.prep = Preprocessing.from_contract(self.contract, self.config.input_hw)
        self._session = loaded.session
        shape = self._session.get_inputs()[loaded.input_names.index(self.contract.input_name)].shape
        if len(shape) != 4 or shape[1] not in (3, "3"):
            raise ModelError(f"{self.path}: input {self.contract.input_name!r} has shape {shape}, need [B,3,H,W]")
        for dim, want in zip(shape[2:], self.prep.input_hw):
            if isinstance(dim, int) and dim != want:
                raise ModelError(f"{self.path}: input shape {shape} disagrees with contract input_hw "
                                 f"{self.prep.input_hw}")
        log.info("trunk model %s: %s, input %s", self.path, self.contract.architecture or "?", self.prep.input_hw)

    def logits(self, rgb: np.ndarray) -> np.ndarray:
        """The raw [h, w] logits at model resolution."""
        x = preprocess(rgb, self.prep)
        try:
            out = self._session.run([self.contract.output_name], {self.contract.input_name: x})[0]
        except Exception as err:  # ORT raises private exception types
            raise ModelError(f"{self.path}: inference failed ({str(err).strip().splitlines()[0]})") from err
        if out.ndim != 4 or out.shape[:2] != (1, 1):
            raise ModelError(f"{self.path}: output {self.contract.output_name!r} has shape {out.shape}, "
                             "need [1,1,H,W] logits")
        return out[0, 0]

    def __call__(self, rgb: np.ndarray) -> TrunkMask:
        check_rgb(rgb)
        return postprocess(self.logits(rgb), (rgb.shape[0], rgb.shape[1]), self.config)
