"""The frame pipeline: Frame -> FrameResult, and a tree's FrameResults -> TreeDiagnosis.

    debayer -> size vs intrinsics -> distance gate -> trunk segmentation -> trunk/exposure/blur
    gates -> hole detection (expected hole radius from distance and fx) -> bark area, hpa

``Pipeline.process`` never raises for a bad frame: any stage that cannot use the frame ends it
as an unusable FrameResult with the reason (and the stages' milliseconds so far). Errors that
concern the whole run (a missing model, a bad calibration) are raised by ``from_config``, at
start-up.

Usage (offline and onboard alike)::

    pipe = Pipeline.from_config(load_config(path))
    result = pipe.process(frame)                  # FrameResult, per-stage ms in timings_ms
    diagnosis = pipe.diagnose(tree_id, results)   # pooled holes / pooled area -> classifier
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from runtime.stages.area import bark_area_m2, expected_hole_radius_px, holes_per_area
from .config import Config
from runtime.stages.debayer import to_rgb
from runtime.stages.diagnosis import Classifier, diagnose, load_classifier
from .errors import BarkscanError, ConfigError
from runtime.edges.frames import SkippedFrame
from .intrinsics import CameraCalibration, for_frame, load_calibration
from runtime.stages.quality import check_distance, check_exposure, check_trunk, measure_exposure
from .records import Frame, FrameResult, Holes, Intrinsics, TreeDiagnosis, TrunkMask
from runtime.stages.tree import pool

log = logging.getLogger(__name__)

HoleDetector = Callable[[np.ndarray, TrunkMask, float | None], Holes]
Segmenter = Callable[[np.ndarray], TrunkMask]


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

        return FusionHoleDetector(cfg.holes.yolov7, MserHoleDetector(cfg.holes.mser))
    raise ConfigError(f"{cfg.source_file}: holes.detector: {name!r} is not available; allowed: 'mser', 'yolov7', 'fusion'")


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
        classifier = classifier or load_classifier(cfg.classifier, name)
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
        timings: dict[str, float] = {}
        state: dict = {"trunk": None, "distance": frame.distance_m, "area": 0.0}
        t_start = time.perf_counter()

        def done(reason: str | None, holes: Holes | None = None) -> FrameResult:
            timings["total"] = (time.perf_counter() - t_start) * 1e3
            trunk: TrunkMask | None = state["trunk"]
            holes = holes if holes is not None else Holes.empty(self.detector_name)
            usable = reason is None
            n = len(holes) if usable else 0
            area = state["area"]
            return FrameResult(
                frame_id=frame.frame_id, tree_id=frame.tree_id, capture_time_s=frame.capture_time_s,
                usable=usable, reason=reason, distance_m=frame.distance_m,
                trunk_width_px=trunk.width_px if trunk is not None else 0.0,
                trunk_height_px=trunk.height_px if trunk is not None else 0.0,
                area_m2=area, n_holes=n, hpa_per_m2=holes_per_area(n, area) if usable else None,
                holes=holes if usable else Holes.empty(self.detector_name), detector=self.detector_name,
                timings_ms={k: round(v, 3) for k, v in timings.items()}, pose=frame.pose,
                trunk_bbox_xyxy=tuple(int(v) for v in trunk.bbox_xyxy) if trunk is not None and not trunk.empty else None,
                exposure=state.get("exposure", {}),
            )

        stage = "debayer"
        try:
            t = time.perf_counter()
            rgb = to_rgb(frame.pixels, frame.pixel_format)
            timings["debayer"] = (time.perf_counter() - t) * 1e3
            stage = "quality"
            intr = for_frame(self.intrinsics, frame.width_px, frame.height_px)
            reason = check_distance(frame, self.cfg.quality, intr)
            if reason:
                return done(reason)
            stage = "segment"
            t = time.perf_counter()
            trunk = self.segmenter(rgb)
            timings["segment"] = (time.perf_counter() - t) * 1e3
            state["trunk"] = trunk
            stage = "quality"
            t = time.perf_counter()
            reason = check_trunk(trunk, self.cfg.quality)
            if reason:
                timings["quality"] = (time.perf_counter() - t) * 1e3
                return done(reason)
            state["area"] = bark_area_m2(frame.distance_m, trunk.width_px, trunk.height_px, intr)
            stats = measure_exposure(rgb, trunk.mask, self.cfg.quality)
            state["exposure"] = stats.as_dict()
            reason = check_exposure(stats, self.cfg.quality)
            timings["quality"] = (time.perf_counter() - t) * 1e3
            if reason:
                return done(reason)
            stage = "holes"
            t = time.perf_counter()
            radius = expected_hole_radius_px(frame.distance_m, intr, self.cfg.quality.hole_diameter_m)
            holes = self.detector(rgb, trunk, radius)
            timings["holes"] = (time.perf_counter() - t) * 1e3
            return done(None, holes)
        except BarkscanError as err:
            return done(str(err))
        except Exception as err:  # a stage failing on odd input must not stop the run
            log.warning("frame %s/%s: %s stage failed", frame.tree_id, frame.frame_id, stage, exc_info=True)
            return done(f"{stage} stage failed: {type(err).__name__}: {err}")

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
