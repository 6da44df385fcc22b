"""The typed records passed forward between pipeline stages.

    Frame -> TrunkMask -> Holes -> FrameResult -> TreeDiagnosis

A FrameResult carries its provenance as records too: ``StageTimings`` (per-stage milliseconds)
and ``ExposureStats`` (the quality stage's measures); a detector's own step breakdown is a
``DetectorSteps``. No dict crosses a stage boundary.

All records are frozen dataclasses. Units are part of field names (``_px``, ``_m``, ``_m2``,
``_s``, ``_ms``). Arrays are numpy arrays whose shapes are checked in ``__post_init__`` with
messages that say expected vs actual. Stages never mutate a record; they return a new one.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

TreeState = Literal["infested", "healthy", "unknown"]
PixelFormat = Literal["RGB8", "BayerRG8", "BayerGR8", "BayerGB8", "BayerBG8", "Mono8"]
PIXEL_FORMATS: tuple[str, ...] = ("RGB8", "BayerRG8", "BayerGR8", "BayerGB8", "BayerBG8", "Mono8")


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of the camera, in pixels, for an image of width_px x height_px."""

    fx_px: float
    fy_px: float
    cx_px: float
    cy_px: float
    width_px: int
    height_px: int

    def __post_init__(self) -> None:
        if not (self.fx_px > 0 and self.fy_px > 0):
            raise ValueError(f"focal lengths must be > 0, got fx={self.fx_px}, fy={self.fy_px}")
        if self.width_px <= 0 or self.height_px <= 0:
            raise ValueError(f"image size must be > 0, got {self.width_px}x{self.height_px}")

    def scaled(self, factor: float) -> "Intrinsics":
        """Intrinsics of the same camera with the image resized by ``factor``."""
        return Intrinsics(
            fx_px=self.fx_px * factor,
            fy_px=self.fy_px * factor,
            cx_px=self.cx_px * factor,
            cy_px=self.cy_px * factor,
            width_px=max(1, round(self.width_px * factor)),
            height_px=max(1, round(self.height_px * factor)),
        )


@dataclass(frozen=True)
class Pose:
    """Vehicle pose at capture: local NED position (m) and attitude (rad); global position optional
    (WGS84 latitude/longitude in degrees, ``alt_m`` metres above mean sea level, as MAVLink's
    GLOBAL_POSITION_INT gives it). For a tree's position (``TreeDiagnosis.position``) these are the
    tree's point on the trunk: north/east/down and lat/lon/alt of the point the camera saw.

    ``velocity_ned_mps`` (north, east, down in m/s, MAVLink LOCAL_POSITION_NED vx, vy, vz) and
    ``yaw_rate_rps`` (ATTITUDE yawspeed) are the vehicle's motion at capture, None where unknown: with
    the exposure time they give the motion smear of the frame (``runtime.stages.quality.motion_smear_px``)."""

    north_m: float = 0.0
    east_m: float = 0.0
    down_m: float = 0.0
    roll_rad: float = 0.0
    pitch_rad: float = 0.0
    yaw_rad: float = 0.0
    lat_deg: float | None = None
    lon_deg: float | None = None
    alt_m: float | None = None
    velocity_ned_mps: tuple[float, float, float] | None = None
    yaw_rate_rps: float | None = None


@dataclass(frozen=True)
class Frame:
    """One camera image with its provenance.

    ``pixels`` is HxWx3 uint8 RGB for ``RGB8`` or HxW uint8 for Bayer/Mono formats.
    ``distance_m`` is the camera-trunk distance (LiDAR) valid at capture time, or None when
    unknown; ``distance_age_s`` how old that reading was when the frame was captured.
    ``exposure_s`` is the sensor's exposure time for this frame (the camera's ExposureTime), None when
    unknown.
    """

    frame_id: str
    tree_id: str
    pixels: np.ndarray
    pixel_format: str
    capture_time_s: float
    distance_m: float | None = None
    distance_age_s: float | None = None
    pose: Pose | None = None
    source: str = ""
    camera_frame_id: int | None = None
    exposure_s: float | None = None

    def __post_init__(self) -> None:
        if self.exposure_s is not None and not (math.isfinite(self.exposure_s) and self.exposure_s > 0):
            raise ValueError(f"frame {self.frame_id}: exposure_s must be a positive number of seconds, "
                             f"got {self.exposure_s!r}")
        if self.pixel_format not in PIXEL_FORMATS:
            raise ValueError(f"frame {self.frame_id}: pixel_format {self.pixel_format!r} not in {PIXEL_FORMATS}")
        if self.pixels.dtype != np.uint8:
            raise ValueError(f"frame {self.frame_id}: pixels must be uint8, got {self.pixels.dtype}")
        want_ndim = 3 if self.pixel_format == "RGB8" else 2
        if self.pixels.ndim != want_ndim or (want_ndim == 3 and self.pixels.shape[2] != 3):
            raise ValueError(
                f"frame {self.frame_id}: {self.pixel_format} needs shape "
                f"{'(H, W, 3)' if want_ndim == 3 else '(H, W)'}, got {self.pixels.shape}"
            )

    @property
    def height_px(self) -> int:
        return int(self.pixels.shape[0])

    @property
    def width_px(self) -> int:
        return int(self.pixels.shape[1])

    def replace(self, **changes: Any) -> "Frame":
        return dataclasses.replace(self, **changes)


# how the trunk stage chose the trunk: "largest" = the largest model component (no usable distance,
# or selection by distance switched off); "lidar" = the component that fits the LiDAR distance,
# as the model drew it; "clipped" = that component cut where it is not one trunk (a merged trunk
# behind, an implausibly wide mask); "unusable" = no believable trunk: empty mask, ``note`` says why
TrunkSelection = Literal["largest", "lidar", "clipped", "unusable"]
TRUNK_SELECTIONS: tuple[str, ...] = ("largest", "lidar", "clipped", "unusable")


@dataclass(frozen=True)
class TrunkMask:
    """The inspected trunk in one frame, at the frame's full resolution.

    ``width_px`` / ``height_px`` are the trunk's extent used by the bark-area formula
    (``height_px`` = rows the trunk covers, ``width_px`` = mask pixels / rows, i.e. the mean row
    width, so that width_px * height_px is the trunk's area in pixels).

    How it was chosen: ``selection`` (``TrunkSelection``) and ``note`` (why: e.g. no distance,
    where it was clipped, why it is unusable); ``expected_width_px`` the apparent width range
    (min, max) a trunk of the configured diameters has at the LiDAR distance (None without one);
    ``axis_width_px`` the kept trunk's median width across its own axis; ``model_coverage`` the
    share of the frame the model marked as trunk before any choice (near 1: "everything is trunk").
    """

    mask: np.ndarray  # HxW bool
    bbox_xyxy: tuple[int, int, int, int]
    width_px: float
    height_px: float
    coverage: float  # fraction of the image covered by the chosen trunk
    selection: TrunkSelection = "largest"
    note: str | None = None
    expected_width_px: tuple[float, float] | None = None
    axis_width_px: float = 0.0
    model_coverage: float = 0.0

    def __post_init__(self) -> None:
        if self.mask.ndim != 2 or self.mask.dtype != np.bool_:
            raise ValueError(f"TrunkMask.mask must be a 2-D bool array, got {self.mask.dtype} {self.mask.shape}")
        if self.selection not in TRUNK_SELECTIONS:
            raise ValueError(f"TrunkMask.selection must be one of {TRUNK_SELECTIONS}, got {self.selection!r}")
        if self.selection == "unusable" and (not self.note or self.mask.any()):
            raise ValueError("an unusable TrunkMask has an empty mask and a note saying why")

    @property
    def empty(self) -> bool:
        return self.width_px <= 0 or self.height_px <= 0

    @property
    def unusable_reason(self) -> str | None:
        """Why the frame has no believable trunk (``selection == "unusable"``), else None."""
        return f"trunk: {self.note}" if self.selection == "unusable" else None


@dataclass(frozen=True)
class Holes:
    """Detected (or true) holes as parallel arrays, in full-frame pixel coordinates.

    ``xy_px`` (N, 2) centres, ``radius_px`` (N,), ``score`` (N,) in [0, 1]; ``source`` names the
    detector ("mser", "yolov7", "truth", ...).
    """

    xy_px: np.ndarray
    radius_px: np.ndarray
    score: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        n = self.xy_px.shape[0] if self.xy_px.ndim == 2 else -1
        if self.xy_px.ndim != 2 or self.xy_px.shape[1] != 2:
            raise ValueError(f"Holes.xy_px must have shape (N, 2), got {self.xy_px.shape}")
        for name in ("radius_px", "score"):
            arr = getattr(self, name)
            if arr.shape != (n,):
                raise ValueError(f"Holes.{name} must have shape ({n},), got {arr.shape}")

    @classmethod
    def empty(cls, source: str = "") -> "Holes":
        return cls(np.zeros((0, 2), np.float32), np.zeros(0, np.float32), np.zeros(0, np.float32), source)

    @classmethod
    def from_circles(cls, circles: np.ndarray, source: str = "", score: np.ndarray | None = None) -> "Holes":
        """From an (N, 3) array of x, y, r (pixels)."""
        c = np.asarray(circles, np.float32).reshape(-1, 3)
        s = np.ones(len(c), np.float32) if score is None else np.asarray(score, np.float32)
        return cls(c[:, :2].copy(), c[:, 2].copy(), s, source)

    def __len__(self) -> int:
        return int(self.xy_px.shape[0])

    def __getitem__(self, keep: np.ndarray | slice | list[int]) -> "Holes":
        return Holes(self.xy_px[keep], self.radius_px[keep], self.score[keep], self.source)

    @property
    def circles(self) -> np.ndarray:
        """(N, 3) x, y, r."""
        return np.column_stack([self.xy_px, self.radius_px]).astype(np.float32).reshape(-1, 3)


STAGES: tuple[str, ...] = ("debayer", "segment", "quality", "holes", "total")


@dataclass(frozen=True)
class StageTimings:
    """Milliseconds one frame spent in each pipeline stage; None: the stage did not run (the frame
    ended before it, or never became a frame). ``quality_ms`` covers the trunk and exposure gates;
    ``total_ms`` the whole of ``Pipeline.process``."""

    debayer_ms: float | None = None
    segment_ms: float | None = None
    quality_ms: float | None = None
    holes_ms: float | None = None
    total_ms: float | None = None

    def rounded(self, digits: int = 3) -> "StageTimings":
        return StageTimings(*(None if v is None else round(v, digits) for v in self._values()))

    def as_dict(self) -> dict[str, float]:
        """The stages that ran, keyed by stage name (the store's ``timings_json``), in stage order."""
        return {k: v for k, v in zip(STAGES, self._values()) if v is not None}

    @classmethod
    def from_dict(cls, d: dict[str, float]) -> "StageTimings":
        """From ``as_dict``'s form; stages that are missing did not run, unknown keys are ignored."""
        return cls(*(float(d[k]) if d.get(k) is not None else None for k in STAGES))

    def _values(self) -> tuple[float | None, ...]:
        return (self.debayer_ms, self.segment_ms, self.quality_ms, self.holes_ms, self.total_ms)


@dataclass(frozen=True)
class ExposureStats:
    """The quality stage's measures on the trunk pixels: the share of clipped highlights, the mean
    gray level (0-255), the contrast-normalised sharpness, the share of hard shadow pixels
    (direct sun: what the tree classifier's sun term reads), and the holes' contrast to the noise
    (``runtime.stages.quality.hole_contrast_to_noise``; 0 = not measured)."""

    clipped_fraction: float
    mean_level: float
    sharpness: float
    shadow_fraction: float = 0.0  # trunk pixels darker than half their neighbourhood: hard (direct) light
    hole_cnr: float = 0.0

    def rounded(self) -> "ExposureStats":
        """At the precision the store keeps, so that a frame result read back from the store
        diagnoses exactly like the live one."""
        return ExposureStats(round(self.clipped_fraction, 5), round(self.mean_level, 2), round(self.sharpness, 4),
                             round(self.shadow_fraction, 5), round(self.hole_cnr, 2))

    def as_dict(self) -> dict[str, float]:
        """Rounded, keyed by field name (the store's ``extra_json["exposure"]``)."""
        return dataclasses.asdict(self.rounded())

    @classmethod
    def from_dict(cls, d: dict[str, float]) -> "ExposureStats":
        """From ``as_dict``'s form; a measure missing from an older store reads as 0."""
        return cls(*(float(d.get(f.name) or 0.0) for f in dataclasses.fields(cls)))


@dataclass(frozen=True)
class DetectorSteps:
    """What one hole-detector call did, step by step, for the bench's breakdown: the tiles it ran
    at ``scale`` (frame resize factor) and the milliseconds of each step. ``mser_ms`` / ``pair_ms``
    are the fusion's own steps (None for a single detector); ``total_ms`` covers all of them. Where
    tiles ran at once (``holes.yolov7.tile_workers``), preprocess and inference are their shares of
    the wall time those runs took, so the steps still add up within ``total_ms``."""

    n_tiles: int = 0
    scale: float = 1.0
    preprocess_ms: float = 0.0
    infer_ms: float = 0.0
    postprocess_ms: float = 0.0
    mser_ms: float | None = None
    pair_ms: float | None = None
    total_ms: float = 0.0


@dataclass(frozen=True)
class FrameResult:
    """Everything one frame contributes to its tree's diagnosis.

    ``usable`` False means the frame is kept with ``reason`` but not counted in the tree's hpa.
    ``holes`` holds every detection; ``n_holes`` / ``hpa_per_m2`` count those that count as
    evidence, from the classifier's ``min_hole_score`` on, the same cut as the tree's holes (so a
    tree's frames' ``n_holes`` add up to its ``holes_total``).
    """

    frame_id: str
    tree_id: str
    capture_time_s: float
    usable: bool
    reason: str | None
    distance_m: float | None
    trunk_width_px: float
    trunk_height_px: float
    area_m2: float
    n_holes: int
    hpa_per_m2: float | None
    holes: Holes
    detector: str
    timings: StageTimings = field(default_factory=StageTimings)
    pose: Pose | None = None
    trunk_bbox_xyxy: tuple[int, int, int, int] | None = None  # the trunk's box in the frame (report crops)
    exposure: ExposureStats | None = None  # None: the frame ended before its exposure was measured
    exposure_s: float | None = None  # the camera's exposure time (Frame.exposure_s); None: unknown
    motion_smear_px: float | None = None  # the drone's motion during it (quality.motion_smear_px); None: unknown


@dataclass(frozen=True)
class TreeDiagnosis:
    """The per-tree verdict from all its frames (pooled holes over pooled area).

    ``hpa_per_m2`` is the thesis' measure: counted (detected) holes per m2 of bark. ``p_healthy``
    and ``p_infested`` are the classifier's likelihoods of the evidence under each class (density
    values, not probabilities: they need not sum to 1 and can be tiny); ``confidence`` (CM) is the
    probability, P(infested | evidence). ``density_*_per_m2``: the estimated true holes per m2
    (``runtime.stages.density``: the detected count corrected for the detector's recall and false
    holes) and its 90 % interval; None when the calibration has no density fit or no bark was seen.
    ``position``: the tree's estimated position (``runtime.stages.geo``), altitude in ``alt_m``."""

    tree_id: str
    images: int  # usable frames counted
    frames_total: int
    holes_total: int
    area_m2: float
    hpa_per_m2: float | None
    p_healthy: float
    p_infested: float
    confidence: float  # CM = P(infested | evidence) in [0, 1]
    state: TreeState
    classifier: str
    detector: str
    position: Pose | None = None
    density_est_per_m2: float | None = None
    density_lo90_per_m2: float | None = None
    density_hi90_per_m2: float | None = None
