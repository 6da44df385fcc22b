"""One bench configuration in its own process: ``python -m bench.worker SPEC.json``.

Own process per configuration so that peak RSS (VmHWM) and start-up time belong to that
configuration alone. Steps: pin to 2 cores (sched_setaffinity, OpenCV, ONNX Runtime and torch
threads; the parent already set OMP/MKL/OpenBLAS thread variables), import, load the models,
then run the campaign's frames through the pipeline (``Pipeline.process``), the tree diagnosis
(``Pipeline.diagnose``) and the store (``Store.record_frame`` / ``record_diagnosis``), one frame
at a time, timing each stage; the first frame is a warm-up and is not counted. The result JSON
goes to ``spec["result"]``. The wrappers around the stages (``CpuTimed``, ``TruthTrunk``) are
called as the stage they wrap: the trunk stage gets the LiDAR distance and the intrinsics, as
onboard.
"""

from __future__ import annotations

import dataclasses
import json
import os
import resource
import sys
import time
from typing import TYPE_CHECKING, cast

if TYPE_CHECKING:  # the runtime is imported in main(), timed as start-up
    from pathlib import Path

    from runtime.edges.store import Store
    from runtime.pipeline import HoleDetector, Pipeline
    from runtime.records import DetectorSteps, Frame, FrameResult, Intrinsics, TrunkMask

    from .campaign_cache import CachedFrame

T_MAIN = time.time()


def pin_cores(n: int) -> dict:
    applied: dict = {"cores_requested": n}
    if hasattr(os, "sched_setaffinity"):
        allowed = sorted(os.sched_getaffinity(0))
        chosen = set(allowed[:n])
        os.sched_setaffinity(0, chosen)
        applied["sched_setaffinity"] = sorted(chosen)
        applied["cpus_available"] = len(allowed)
    else:
        applied["sched_setaffinity"] = "not available on this platform"
    applied["env"] = {k: os.environ.get(k) for k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                                                     "OMP_WAIT_POLICY")}
    return applied


def proc_status() -> dict:
    out = {}
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                key, _, value = line.partition(":")
                if key in ("VmHWM", "VmRSS"):
                    out[key] = round(int(value.split()[0]) / 1024, 1)  # kB -> MiB
    except OSError:
        pass
    out["ru_maxrss_mib"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    return out


class CpuTimed:
    """Wraps a stage callable; records the process CPU ms (all threads) of each call.

    Transparent to the pipeline: it passes every argument through and says what the wrapped stage
    says of ``uses_distance``, so a segmenter that picks the trunk at the LiDAR distance
    (``TrunkSegmenter``) is called with the distance and the frame's intrinsics here too, and the
    bench times the rule that flies."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.cpu_ms: list[float] = []

    @property
    def uses_distance(self) -> bool:
        return bool(getattr(self.inner, "uses_distance", False))

    def __call__(self, *args, **kwargs):
        c = time.process_time()
        out = self.inner(*args, **kwargs)
        self.cpu_ms.append((time.process_time() - c) * 1e3)
        return out


class TruthTrunk:
    """Runs the (random-weight) segmenter for its time, then gives the later stages the
    simulator's truth trunk for the current frame (set by the worker, untimed).

    Called as the segmenter it wraps is (``uses_distance``: with the frame's distance and
    intrinsics), so its timed run is the runtime's, selection included; ``last_run`` keeps that
    run's own mask, which nothing downstream sees."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.current: TrunkMask | None = None
        self.last_run: TrunkMask | None = None

    @property
    def uses_distance(self) -> bool:
        return bool(getattr(self.inner, "uses_distance", False))

    def __call__(self, rgb, *args, **kwargs):
        self.last_run = self.inner(rgb, *args, **kwargs)
        return self.current


class StepRecorder:
    """Keeps the ``DetectorSteps`` of each call of a detector that reports them (``run``: YOLOv7's
    tiles, preprocess, infer, postprocess; the fusion adds its MSER and pairing). The record list
    belongs to the bench, not to the detector, which keeps nothing between calls."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.steps: list[DetectorSteps] = []

    def __call__(self, rgb, trunk, hole_radius_px=None):
        holes, steps = self.inner.run(rgb, trunk, hole_radius_px)
        self.steps.append(steps)
        return holes


YOLO_ORT = ("yolov7", "yolov7-int8", "yolov7-p3", "yolov7-p3-int8")  # bench detectors run by the runtime's YOLOv7


def calibration_for(cfg, detector: str) -> str | None:
    """A shipped calibration whose fit for ``detector`` was made with the configured hole model,
    where the configured calibration's was not (None: keep the configured one)."""
    from pathlib import Path

    from runtime.config import PROJECT_ROOT
    from runtime.errors import ConfigError
    from runtime.stages.diagnosis import fitted_hole_model

    model = cfg.holes.yolo_model(detector)
    if model is None:
        return None
    running = Path(model).name
    try:
        if fitted_hole_model(cfg.classifier, detector) in (running, None):
            return None
    except ConfigError:
        return None
    for path in sorted((PROJECT_ROOT / "calib").glob("*/classifier.yaml")):
        try:
            if fitted_hole_model(dataclasses.replace(cfg.classifier, calibration=path), detector) == running:
                return str(path)
        except ConfigError:
            continue
    return None


def build(spec: dict, campaign):
    """(pipeline, segmenter for the breakdown, notes)."""
    from pathlib import Path

    from runtime.config import load_config
    from runtime.errors import ConfigError
    from runtime.pipeline import Pipeline
    from runtime.stages.diagnosis import GammaRate, PoissonGammaClassifier, load_classifier
    from runtime.stages.holes.mser import MserHoleDetector

    notes = []
    detector_name = ("fusion" if spec["detector"] == "fusion" else
                     "yolov7" if spec["detector"].startswith("yolov7") else "mser")
    overrides: dict = {
        "segmentation": {"model": spec.get("seg_model") or "models/none.onnx", "threads": spec["threads"]},
        "holes": {"detector": detector_name, "yolov7": {"model": spec.get("yolo_model") or "models/none.onnx",
                                                         "threads": spec["threads"]}},
    }
    if detector_name == "fusion":  # the fusion runs the configuration's file, not a default of its own
        overrides["holes"]["fusion"] = {"yolov7_model": spec.get("yolo_model") or "models/none.onnx"}
    cfg = load_config(None, overrides=overrides)
    if detector_name != "mser" and spec.get("yolo_model"):
        own = calibration_for(cfg, detector_name)
        if own is not None:  # e.g. the int8 file: counted at its own cut, read with its own rates
            overrides["classifier"] = {"calibration": own}
            cfg = load_config(None, overrides=overrides)
            notes.append(f"classifier fit for {Path(spec['yolo_model']).name}: {own}")
    try:
        classifier = load_classifier(cfg.classifier, detector_name)
    except ConfigError:
        classifier = PoissonGammaClassifier(GammaRate(1.0, 40.0), GammaRate(2.0, 0.02))
        notes.append("no classifier calibration shipped: a fixed poisson-gamma stand-in classifies (same cost)")
    if spec["engine"] == "ort" and spec["detector"] in ("mser", "fusion", *YOLO_ORT):
        pipe = Pipeline.from_config(cfg, detector=detector_name, classifier=classifier)
        seg = pipe.segmenter
    else:
        from runtime.intrinsics import load_calibration

        from .torch_models import TorchSegmenter, torch_yolo_detector

        if spec["engine"] == "ort":  # an ORT segmenter with another detector (the thesis' MSER)
            from runtime.stages.segmentation import TrunkSegmenter

            seg = TrunkSegmenter(cfg.segmentation)
        else:
            seg = TorchSegmenter(spec["seg_arch"], tuple(spec["seg_input_hw"]), cfg.segmentation)
        det: HoleDetector
        if spec["detector"] == "mser":
            det = MserHoleDetector(cfg.holes.mser)
        elif spec["detector"] == "mser-thesis":
            from .thesis_mser import ThesisMserDetector

            det = ThesisMserDetector()
        elif spec["detector"] == "yolov7-torch":
            det = torch_yolo_detector(spec["yolo_model"], cfg.holes.yolov7)
        else:
            raise ValueError(f"unknown detector {spec['detector']!r}")
        pipe = Pipeline(cfg, load_calibration(cfg.intrinsics), seg, det, detector_name, classifier)
    if detector_name in ("yolov7", "fusion"):
        pipe = dataclasses.replace(pipe, detector=StepRecorder(pipe.detector))
    if spec.get("truth_mask"):
        pipe = dataclasses.replace(pipe, segmenter=TruthTrunk(pipe.segmenter))
        notes.append("segmenter has random weights: its run is timed, the later stages get the sim's truth trunk")
    pipe = dataclasses.replace(pipe, segmenter=CpuTimed(pipe.segmenter), detector=CpuTimed(pipe.detector))
    return pipe.with_camera(campaign.calibration), seg, notes


def main(spec_path: str) -> int:
    with open(spec_path) as fh:
        spec = json.load(fh)
    applied = pin_cores(spec["threads"])
    t_import0 = time.time()
    set_threads(spec, applied)
    result: dict = {"name": spec["name"], "applied": applied}
    if spec["engine"] == "gemm":
        from .roofline import gemm_peak_gflops

        result["gemm"] = gemm_peak_gflops(spec.get("gemm_n", 2048), spec.get("gemm_repeats", 7))
        result["rss_mib"] = proc_status()
        return _write(spec, result)

    import_runtime(spec)
    t_import1 = time.time()
    from pathlib import Path

    from runtime.edges.frames import open_campaign

    from .campaign_cache import CachedFrame

    folder = Path(spec["campaign"])
    pipe, seg, notes = build(spec, open_campaign(folder))
    t_loaded = time.time()
    rss_loaded = proc_status()
    frames = [CachedFrame(**f) for f in spec["frames"]]
    store = open_fresh_store(Path(spec["store"]))
    timed = run_passes(spec, pipe, seg, folder, frames, store)
    store.close()
    t_end = time.time()
    result.update({
        "notes": notes, "passes": timed.passes, "runs": timed.runs,
        "startup_s": startup_times(spec["spawn_time"], t_import0, t_import1, t_loaded, timed.first_result_time),
        "rss_mib_after_load": rss_loaded, "rss_mib": proc_status(), "wall_s": round(t_end - T_MAIN, 2),
        "counting_cut": counting_cut(pipe),
    })
    det = pipe.detector.inner
    if isinstance(det, StepRecorder):  # without the warm-up frames; mser_ms/pair_ms: null but for the fusion
        result["detector_steps"] = [dataclasses.asdict(s) for s in det.steps[timed.marks.get("det", 0):]]
    result["segmenter_steps"] = segmenter_breakdown(seg, folder, frames, spec, timed.marks.get("seg", 0),
                                                    pipe.intrinsics)
    return _write(spec, result)


def set_threads(spec: dict, applied: dict) -> None:
    """Import OpenCV (and torch where the configuration runs it) and set their thread counts;
    ``applied`` records what was set."""
    import cv2

    cv2.setNumThreads(spec["threads"])
    applied["cv2.setNumThreads"] = spec["threads"]
    applied["ort_intra_op_threads"] = spec["threads"]
    if spec["engine"] == "torch" or spec["detector"] == "yolov7-torch":
        import torch

        torch.set_num_threads(spec["threads"])
        try:
            torch.set_num_interop_threads(1)
        except RuntimeError:
            pass
        applied["torch.set_num_threads"] = spec["threads"]


def import_runtime(spec: dict) -> None:
    """Import what the run uses, so that these imports count as start-up imports, not model loading."""
    import pathlib  # noqa: F401

    import runtime.config  # noqa: F401
    import runtime.edges.frames  # noqa: F401
    import runtime.edges.store  # noqa: F401
    import runtime.pipeline  # noqa: F401
    import runtime.records  # noqa: F401
    import runtime.stages.holes.mser  # noqa: F401
    import runtime.stages.holes.yolo  # noqa: F401
    import runtime.stages.segmentation  # noqa: F401

    from . import campaign_cache  # noqa: F401

    if spec["engine"] == "torch" or spec["detector"] == "yolov7-torch":
        from . import torch_models  # noqa: F401


def startup_times(spawn_time: float, t_import0: float, t_import1: float, t_loaded: float,
                  t_first: float | None) -> dict:
    """Start-up seconds, phase by phase, from the parent's spawn to the first result."""
    return {"python_start": round(T_MAIN - spawn_time, 3),
            "imports": round((t_import1 - t_import0), 3),
            "model_load": round(t_loaded - t_import1, 3),
            "to_pipeline_ready": round(t_loaded - spawn_time, 3),
            "first_frame": round(t_first - t_loaded, 3) if t_first else None,
            "to_first_result": round(t_first - spawn_time, 3) if t_first else None}


def open_fresh_store(db: Path) -> Store:
    """A new store at ``db``, an earlier run's database (and its WAL files) removed first."""
    from pathlib import Path

    from runtime.edges.store import Store

    for suffix in ("", "-wal", "-shm"):
        Path(str(db) + suffix).unlink(missing_ok=True)
    return Store.open(db)


@dataclasses.dataclass(frozen=True)
class TimedPasses:
    """What the timed passes measured."""

    runs: list[dict]  # one per timed frame (``run_record``)
    passes: int  # whole passes done
    first_result_time: float | None  # wall clock of the first frame's result, warm-up included
    marks: dict[str, int]  # "seg" / "det": breakdown steps recorded before the first timed frame


@dataclasses.dataclass(frozen=True)
class FrameTimes:
    """Wall ms of one frame's steps outside the pipeline, its end-to-end ms, and CPU ms."""

    classification_ms: float
    store_ms: float
    e2e_ms: float
    cpu_ms: dict[str, float | None]  # e2e, segmentation, hole_detection
    tiles: int | None = None  # YOLOv7 tiles of this frame (None: the detector reports none or did not run)


def run_passes(spec: dict, pipe: Pipeline, seg: object, folder: Path, frames: list[CachedFrame],
               store: Store) -> TimedPasses:
    """Warm up on the first frames until one reaches the segmenter (not counted), then run whole
    passes over the frames, ``spec["repeats"]`` of them or fewer when ``spec["budget_s"]`` ends."""
    detector = cast(CpuTimed, pipe.detector)
    runs: list[dict] = []
    per_tree: dict[tuple[int, str], list[FrameResult]] = {}
    t_first = None
    budget_end = None
    plan = [(-1, f) for f in frames] + [(p, f) for p in range(spec["repeats"]) for f in frames]
    passes_done = 0
    warm = False
    marks: dict[str, int] = {}
    for pass_no, f in plan:
        if pass_no < 0 and warm:
            continue
        if pass_no >= 0 and budget_end is None:
            budget_end = time.time() + spec["budget_s"]
            marks = {"seg": len(getattr(seg, "steps", [])), "det": len(getattr(detector.inner, "steps", []))}
        if pass_no > 0 and f is frames[0] and budget_end is not None and time.time() > budget_end:
            break  # whole passes only
        frame = load_frame(folder, f, pipe)
        r, times = process_timed(spec["name"], pipe, frame, per_tree.setdefault((pass_no, f.tree_id), []), store)
        if t_first is None:
            t_first = time.time()
        if pass_no < 0:
            warm = r.timings.segment_ms is not None
            continue
        if f is frames[-1]:
            passes_done = pass_no + 1
        match = match_at_cut(folder, f, r, counting_cut(pipe)) if pass_no == 0 else None
        runs.append(run_record(f, pass_no, r, times, match))
    return TimedPasses(runs, passes_done, t_first, marks)


def counting_cut(pipe: Pipeline) -> float:
    """The score from which the pipeline's classifier counts a detection as a hole."""
    return float(getattr(pipe.classifier, "min_hole_score", 0.0) or 0.0)


def load_frame(folder: Path, f: CachedFrame, pipe: Pipeline) -> Frame:
    """The cached frame as the camera gives it; a ``TruthTrunk`` segmenter gets the sim's trunk
    for it (untimed)."""
    import numpy as np

    from runtime.records import Frame

    from .campaign_cache import load_raw

    pixels = np.array(load_raw(folder, f))
    frame = Frame(frame_id=f.frame_id, tree_id=f.tree_id, pixels=pixels, pixel_format=f.pixel_format,
                  capture_time_s=f.capture_time_s, distance_m=f.distance_m, distance_age_s=0.0,
                  source=f.raw_npy)
    segmenter = cast(CpuTimed, pipe.segmenter)
    if isinstance(segmenter.inner, TruthTrunk):
        segmenter.inner.current = truth_trunk(folder, f)
    return frame


def truth_trunk(folder: Path, f: CachedFrame) -> TrunkMask:
    """The simulator's trunk mask of the frame as the segmenter's record."""
    from runtime.records import TrunkMask
    from runtime.stages.segmentation import trunk_extent

    from .campaign_cache import load_truth_mask

    m = load_truth_mask(folder, f)
    bbox, w, h = trunk_extent(m)
    return TrunkMask(mask=m, bbox_xyxy=bbox, width_px=w, height_px=h, coverage=float(m.mean()))


def process_timed(name: str, pipe: Pipeline, frame: Frame, tree_results: list[FrameResult],
                  store: Store) -> tuple[FrameResult, FrameTimes]:
    """Process the frame, diagnose its tree with it (``tree_results`` gets the result) and store
    both, timing each step; the frame's result and its times."""
    segmenter, detector = cast(CpuTimed, pipe.segmenter), cast(CpuTimed, pipe.detector)
    n_seg, n_det = len(segmenter.cpu_ms), len(detector.cpu_ms)
    steps = getattr(detector.inner, "steps", None)
    n_steps = len(steps) if steps is not None else 0
    c0 = time.process_time()
    t0 = time.perf_counter()
    r = pipe.process(frame)
    t1 = time.perf_counter()
    tree_results.append(r)
    diag = pipe.diagnose(frame.tree_id, tree_results)
    t2 = time.perf_counter()
    store.record_frame(name, r)
    store.record_diagnosis(diag, name)
    t3 = time.perf_counter()
    c3 = time.process_time()
    seg_cpu = segmenter.cpu_ms[n_seg:]
    det_cpu = detector.cpu_ms[n_det:]
    cpu = {"e2e": (c3 - c0) * 1e3, "segmentation": seg_cpu[0] if seg_cpu else None,
           "hole_detection": det_cpu[0] if det_cpu else None}
    tiles = steps[-1].n_tiles if steps is not None and len(steps) > n_steps else None
    return r, FrameTimes((t2 - t1) * 1e3, (t3 - t2) * 1e3, (t3 - t0) * 1e3, cpu, tiles)


def run_record(f: CachedFrame, pass_no: int, r: FrameResult, times: FrameTimes,
               match: dict | None = None) -> dict:
    """One timed frame as the result JSON holds it: stage ms ("other": the rest of e2e), CPU ms,
    its envelope cell (band, distance, light, bark m2), YOLOv7 tiles and ``match`` (tp/fp/fn of
    the counted holes against the truth; the first pass only, the detections are the same on every
    pass)."""
    tm = r.timings
    stages = {"debayer": tm.debayer_ms, "segmentation": tm.segment_ms, "hole_detection": tm.holes_ms,
              "area_gates": tm.quality_ms, "classification": times.classification_ms, "store": times.store_ms}
    stages["other"] = times.e2e_ms - sum(v for v in stages.values() if v is not None)
    return {"frame": f"{f.tree_id}/{f.frame_id}", "pass": pass_no, "usable": r.usable, "reason": r.reason,
            "n_holes": r.n_holes, "truth_holes": f.truth_holes, "e2e_ms": times.e2e_ms, "stages_ms": stages,
            "cpu_ms": times.cpu_ms, "pipeline_total_ms": tm.total_ms, "band": f.band, "distance_m": f.distance_m,
            "lighting": f.lighting, "diameter_m": f.diameter_m, "bark_m2": f.bark_m2, "tiles": times.tiles,
            "match": match}


def match_at_cut(folder: Path, f: CachedFrame, r: FrameResult, cut: float) -> dict | None:
    """tp / fp / fn of the frame's holes scoring at least ``cut`` (the counting cut) against the
    sim's true holes (``offline.evaluate.match_holes``); None for a frame without a truth file.
    An unusable frame reports no holes: its true holes count as missed."""
    if not f.truth_json:
        return None
    import hashlib

    import numpy as np

    from offline.evaluate import match_holes
    from runtime.records import Holes

    from .campaign_cache import load_truth_holes

    truth = Holes.from_circles(load_truth_holes(folder, f), "truth")
    found = r.holes[r.holes.score >= cut] if len(r.holes) else r.holes
    c = match_holes(found, truth).counts
    digest = hashlib.sha1(np.round(np.column_stack((r.holes.xy_px, r.holes.radius_px, r.holes.score)), 3)
                          .astype(np.float32).tobytes()).hexdigest()[:16]  # every detection, for "identical"
    return {"tp": c.tp, "fp": c.fp, "fn": c.fn, "found": len(found), "true": len(truth), "usable": r.usable,
            "all_detections": len(r.holes), "digest": digest}


def segmenter_breakdown(seg, folder, frames, spec, first: int = 0, intrinsics: Intrinsics | None = None) -> list[dict]:
    """preprocess / infer / postprocess ms of the segmenter, per frame (one extra pass, after the
    timed ones; for torch segmenters the timed passes already recorded them). A segmenter that
    ``uses_distance`` gets, as in the pipeline, the frame's distance and ``intrinsics`` (the
    pipeline's camera) scaled to the frame, so postprocess is timed with the trunk selection that
    flies; a frame the pipeline would refuse before segmentation (its size does not fit the camera)
    is left out."""
    import numpy as np

    from runtime.errors import FrameError
    from runtime.intrinsics import for_frame
    from runtime.stages.debayer import to_rgb
    from runtime.stages.segmentation import postprocess, preprocess

    from .campaign_cache import load_raw

    if hasattr(seg, "steps"):
        return seg.steps[first:]
    by_distance = bool(getattr(seg, "uses_distance", False))
    out = []
    for f in frames[: spec.get("breakdown_frames", len(frames))]:
        rgb = to_rgb(np.array(load_raw(folder, f)), f.pixel_format)
        distance_m, intr = None, None
        if by_distance and intrinsics is not None:
            try:
                intr = for_frame(intrinsics, rgb.shape[1], rgb.shape[0])
            except FrameError:
                continue
            distance_m = f.distance_m
        t0 = time.perf_counter()
        preprocess(rgb, seg.prep)
        t1 = time.perf_counter()
        logits = seg.logits(rgb)
        t2 = time.perf_counter()
        postprocess(logits, rgb.shape[:2], seg.config, distance_m, intr, rgb)
        t3 = time.perf_counter()
        out.append({"preprocess": (t1 - t0) * 1e3, "infer": max(0.0, (t2 - t1) - (t1 - t0)) * 1e3,
                    "postprocess": (t3 - t2) * 1e3})
    return out


def _write(spec: dict, result: dict) -> int:
    tmp = spec["result"] + ".partial"
    with open(tmp, "w") as fh:
        json.dump(result, fh)
    os.replace(tmp, spec["result"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
