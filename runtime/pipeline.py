"""The frame pipeline: Frame -> FrameResult, and a tree's FrameResults -> TreeDiagnosis.

    debayer -> size vs intrinsics -> distance gate -> motion smear gate -> trunk segmentation -> trunk/exposure/blur
    gates -> hole detection (expected hole radius from distance and fx) -> bark area, hpa

``Pipeline.process`` never raises for a bad frame: any stage that cannot use the frame ends it
as an unusable FrameResult with the reason (and the stages' milliseconds so far). Errors that
concern the whole run (a missing model, a bad calibration) are raised by ``from_config``, at
start-up.

Usage (offline and onboard alike)::

    pipe = Pipeline.from_config(load_config(path))
    result = pipe.process(frame)                  # FrameResult, per-stage ms in timings
    diagnosis = pipe.diagnose(tree_id, results)   # pooled holes / pooled area -> classifier
"""

from __future__ import annotations

import dataclasses
import logging
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import ParamSpec, TypeVar

import numpy as np

from runtime.config import Config
from runtime.edges.frames import SkippedFrame
from runtime.errors import BarkscanError, ConfigError
from runtime.intrinsics import CameraCalibration, for_frame, load_calibration
from runtime.records import ExposureStats, Frame, FrameResult, Holes, Intrinsics, StageTimings, TreeDiagnosis, TrunkMask
from runtime.stages.area import bark_area_m2, expected_hole_radius_px, holes_per_area
from runtime.stages.debayer import to_rgb
from runtime.stages.diagnosis import Classifier, diagnose, load_classifier
from runtime.stages.quality import (
    check_distance,
    check_exposure,
    check_motion,
    check_trunk,
    measure_exposure,
    motion_smear_px,
)
from runtime.stages.tree import pool

log = logging.getLogger(__name__)

HoleDetector = Callable[[np.ndarray, TrunkMask, float | None], Holes]
# segmenter(rgb) -> TrunkMask; one with ``uses_distance = True`` (TrunkSegmenter) is called as
# segmenter(rgb, distance_m, intrinsics) and chooses the trunk at the LiDAR distance
Segmenter = Callable[..., TrunkMask]


def _check_fitted_models(cfg: Config, detector: str) -> None:
    """Warn (once per calibration file) when the fit for ``detector`` was made with other models
    than the ones it runs: another hole model by name (``holes.yolov7.model``; the fusion's
    ``holes.fusion.yolov7_model`` where set), or other weights under the same name (the fit's
    ``*_sha256``, of the hole model and of the trunk model ``segmentation.model``: a retrained trunk
    changes every tree's bark area and where the hole tiles fall). The fit's counting cut and
    false-hole rates belong to the models it was made with, and other models' counts read against
    them can call trees wrongly. Refit it: barkscan calib classifier."""
    from pathlib import Path

    from runtime.inference.contract import file_sha256, warn_once
    from runtime.stages.diagnosis import fitted_record

    def digest(path: str | os.PathLike) -> str | None:  # an unreadable file: its loader says what is wrong with it
        try:
            return file_sha256(path) if Path(path).is_file() else None
        except OSError:
            return None

    fitted = fitted_record(cfg.classifier, detector)
    refit = f"refit it (barkscan calib classifier --detector {detector}) before trusting the diagnoses"
    model = cfg.holes.yolo_model(detector)
    if model is not None:
        running = Path(model).name
        own = detector == "fusion" and cfg.holes.fusion.yolov7_model is not None
        key = "holes.fusion.yolov7_model" if own else "holes.yolov7.model"
        name = fitted.get("hole_model")
        if name and name != running:
            warn_once(cfg.classifier.calibration, f"fitted-hole-model:{detector}:{running}",
                      f"detectors.{detector} was fitted with the hole model {name}, but {key} is "
                      f"{running}: its counting cut and false-hole rates belong to {name}; {refit}")
        elif fitted.get("hole_model_sha256") and (have := digest(model)) and fitted["hole_model_sha256"] != have:
            warn_once(cfg.classifier.calibration, f"fitted-hole-sha:{detector}:{running}",
                      f"detectors.{detector} was fitted with other weights than {key} {model} (sha256 "
                      f"{str(fitted['hole_model_sha256'])[:12]}..., the file is {have[:12]}...): "
                      f"its counting cut and false-hole rates belong to those; {refit}")
    seg = Path(cfg.segmentation.model)
    if fitted.get("segmentation_model_sha256") and (have := digest(seg)) \
            and fitted["segmentation_model_sha256"] != have:
        warn_once(cfg.classifier.calibration, f"fitted-seg-sha:{detector}:{seg}",
                  f"detectors.{detector} was fitted with another trunk model than segmentation.model {seg} "
                  f"(sha256 {str(fitted['segmentation_model_sha256'])[:12]}..., the file is "
                  f"{have[:12]}...): bark areas and hole counts differ from those it was fitted on; {refit}")


def make_detector(cfg: Config, name: str) -> HoleDetector:
    """The configured hole detector; ConfigError when it is not available in this build."""
    if name == "mser":
        from runtime.stages.holes.mser import MserHoleDetector

        return MserHoleDetector(cfg.holes.mser)
    if name == "yolov7":
        from runtime.stages.holes.yolo import YoloHoleDetector

        return YoloHoleDetector(cfg.holes.yolov7)
    if name == "fusion":
        from runtime.stages.holes.fusion import FusionHoleDetector
        from runtime.stages.holes.mser import MserHoleDetector

        return FusionHoleDetector(cfg.holes.yolov7, cfg.holes.fusion, MserHoleDetector(cfg.holes.mser))
    raise ConfigError(f"{cfg.source_file}: holes.detector: {name!r} is not available; "
                      "allowed: 'mser', 'yolov7', 'fusion'")


P = ParamSpec("P")
T = TypeVar("T")


def _timed(stage: Callable[P, T], *args: P.args, **kwargs: P.kwargs) -> tuple[T, float]:
    """A stage's output and the milliseconds it took."""
    t = time.perf_counter()
    out = stage(*args, **kwargs)
    return out, (time.perf_counter() - t) * 1e3


@dataclass(frozen=True)
class _SoFar:
    """What one frame's stages have produced so far (each stage returns a new one): what an
    unusable result still reports when a later stage ends the frame."""

    timings: StageTimings = field(default_factory=StageTimings)
    trunk: TrunkMask | None = None
    area_m2: float = 0.0
    exposure: ExposureStats | None = None
    motion_smear_px: float | None = None

    def timed(self, **stage_ms: float) -> _SoFar:
        """With the given ``StageTimings`` fields (e.g. ``segment_ms=...``) set."""
        return dataclasses.replace(self, timings=dataclasses.replace(self.timings, **stage_ms))


@dataclass(frozen=True)
class _Gates:
    """The quality stage's verdict after segmentation: the reason the frame cannot count (None:
    it counts), the trunk's bark area and its exposure measures (once measured)."""

    reason: str | None
    area_m2: float = 0.0
    exposure: ExposureStats | None = None


def _bbox(b: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    x0, y0, x1, y1 = (int(v) for v in b)
    return x0, y0, x1, y1


@dataclass(frozen=True)
class Pipeline:
    cfg: Config
    calibration: CameraCalibration
    segmenter: Segmenter
    detector: HoleDetector
    detector_name: str
    classifier: Classifier

    @classmethod
    def from_config(cls, cfg: Config, detector: str | None = None, classifier: Classifier | None = None) -> "Pipeline":
        """Load the intrinsics, the trunk model, the hole detector (``detector`` overrides
        ``holes.detector``) and the classifier with its calibration for that detector (unless
        ``classifier`` is given, e.g. while fitting one). ConfigError / ModelError naming the
        file on any problem."""
        from runtime.stages.segmentation import SegmentationConfig, TrunkSegmenter

        name = detector or cfg.holes.detector
        calibration = load_calibration(cfg.intrinsics)
        if classifier is None:
            classifier = load_classifier(cfg.classifier, name)
            _check_fitted_models(cfg, name)
        seg_cfg = cfg.segmentation
        if not isinstance(seg_cfg, SegmentationConfig):  # the config still assembles a placeholder section
            seg_cfg = SegmentationConfig(**{f.name: getattr(seg_cfg, f.name) for f in dataclasses.fields(seg_cfg)})
        segmenter = TrunkSegmenter(seg_cfg)
        return cls(cfg, calibration, segmenter, make_detector(cfg, name), name, classifier)

    def with_camera(self, calibration: CameraCalibration | None) -> "Pipeline":
        """The same pipeline for frames of another (e.g. a campaign's declared) camera."""
        if calibration is None:
            return self
        return dataclasses.replace(self, calibration=calibration)

    def with_classifier(self, classifier: Classifier) -> "Pipeline":
        return dataclasses.replace(self, classifier=classifier)

    @property
    def intrinsics(self) -> Intrinsics:
        return self.calibration.intrinsics

    # ------------------------------------------------------------------ one frame
    def process(self, frame: Frame) -> FrameResult:
        """The frame's result, stage by stage, each stage timed; the first gate that fails (or a
        stage that raises) ends it as an unusable result with the reason (module doc)."""
        t_start = time.perf_counter()
        got = _SoFar()
        stage = "debayer"
        try:
            rgb, ms = _timed(to_rgb, frame.pixels, frame.pixel_format)
            got = got.timed(debayer_ms=ms)
            stage = "quality"
            intr = for_frame(self.intrinsics, frame.width_px, frame.height_px)
            distance_m = frame.distance_m
            reason = check_distance(frame, self.cfg.quality, intr)
            if reason or distance_m is None:  # check_distance names a missing distance
                return self._result(frame, got, t_start, reason or "no distance for this frame")
            radius = expected_hole_radius_px(distance_m, intr, self.cfg.quality.hole_diameter_m)
            smear = motion_smear_px(frame, distance_m, intr)
            got = dataclasses.replace(got, motion_smear_px=None if smear is None else round(smear, 3))
            reason = check_motion(smear, frame.exposure_s, self.cfg.quality, radius)
            if reason:
                return self._result(frame, got, t_start, reason)
            stage = "segment"
            seg_args = (rgb, distance_m, intr) if getattr(self.segmenter, "uses_distance", False) else (rgb,)
            trunk, ms = _timed(self.segmenter, *seg_args)
            got = dataclasses.replace(got.timed(segment_ms=ms), trunk=trunk)
            stage = "quality"
            gates, ms = _timed(self._gates, rgb, trunk, distance_m, intr, radius)
            got = dataclasses.replace(got.timed(quality_ms=ms), area_m2=gates.area_m2, exposure=gates.exposure)
            if gates.reason:
                return self._result(frame, got, t_start, gates.reason)
            stage = "holes"
            holes, ms = _timed(self.detector, rgb, trunk, radius)
            return self._result(frame, got.timed(holes_ms=ms), t_start, None, holes)
        except BarkscanError as err:
            return self._result(frame, got, t_start, str(err))
        except Exception as err:  # a stage failing on odd input must not stop the run
            log.warning("frame %s/%s: %s stage failed", frame.tree_id, frame.frame_id, stage, exc_info=True)
            return self._result(frame, got, t_start, f"{stage} stage failed: {type(err).__name__}: {err}")

    def _gates(self, rgb: np.ndarray, trunk: TrunkMask, distance_m: float, intr: Intrinsics,
               hole_radius_px: float) -> _Gates:
        """The quality stage after segmentation: trunk present and large enough, then its bark area
        and its exposure (clipped, level, holes vs noise, blur) measured and gated."""
        reason = trunk.unusable_reason or check_trunk(trunk, self.cfg.quality)
        if reason:
            return _Gates(reason)
        area = bark_area_m2(distance_m, trunk.width_px, trunk.height_px, intr)
        stats = measure_exposure(rgb, trunk.mask, self.cfg.quality, hole_radius_px)
        return _Gates(check_exposure(stats, self.cfg.quality), area, stats.rounded())

    def _result(self, frame: Frame, got: _SoFar, t_start: float, reason: str | None,
                holes: Holes | None = None) -> FrameResult:
        """The FrameResult from what the stages produced: usable (holes counted) when ``reason`` is
        None; ``holes`` every detection, ``n_holes`` those from the classifier's ``min_hole_score``
        on (as the tree counts them); timings rounded to microseconds, ``total_ms`` up to now."""
        total_ms = (time.perf_counter() - t_start) * 1e3
        usable = reason is None
        if not usable or holes is None:
            holes = Holes.empty(self.detector_name)
        cut = getattr(self.classifier, "min_hole_score", 0.0)  # the tree's cut: frames add up to their tree
        n = int((holes.score >= cut).sum()) if cut > 0 else len(holes)
        trunk = got.trunk
        return FrameResult(
            frame_id=frame.frame_id, tree_id=frame.tree_id, capture_time_s=frame.capture_time_s,
            usable=usable, reason=reason, distance_m=frame.distance_m,
            trunk_width_px=trunk.width_px if trunk is not None else 0.0,
            trunk_height_px=trunk.height_px if trunk is not None else 0.0,
            area_m2=got.area_m2, n_holes=n, hpa_per_m2=holes_per_area(n, got.area_m2) if usable else None,
            holes=holes, detector=self.detector_name,
            timings=dataclasses.replace(got.timings, total_ms=total_ms).rounded(), pose=frame.pose,
            trunk_bbox_xyxy=_bbox(trunk.bbox_xyxy) if trunk is not None and not trunk.empty else None,
            exposure=got.exposure, exposure_s=frame.exposure_s, motion_smear_px=got.motion_smear_px,
        )

    def skipped(self, item: SkippedFrame) -> FrameResult:
        """The FrameResult of a file that never became a frame (kept with its reason)."""
        return FrameResult(
            frame_id=item.frame_id, tree_id=item.tree_id, capture_time_s=item.capture_time_s, usable=False,
            reason=item.reason, distance_m=None, trunk_width_px=0.0, trunk_height_px=0.0, area_m2=0.0,
            n_holes=0, hpa_per_m2=None, holes=Holes.empty(self.detector_name), detector=self.detector_name,
        )

    def process_item(self, item: Frame | SkippedFrame) -> FrameResult:
        return self.skipped(item) if isinstance(item, SkippedFrame) else self.process(item)

    # ------------------------------------------------------------------ one tree
    def diagnose(self, tree_id: str, results: Sequence[FrameResult]) -> TreeDiagnosis:
        """Pooled hpa (counted holes / total usable bark area) -> the classifier -> state. Holes
        count from the classifier's ``min_hole_score`` on (fitted with it, per detector)."""
        score = getattr(self.classifier, "min_hole_score", 0.0)
        return diagnose(pool(tree_id, results, score), self.classifier, self.cfg.classifier)
