"""One bench configuration in its own process: ``python -m bench.worker SPEC.json``.

Own process per configuration so that peak RSS (VmHWM) and start-up time belong to that
configuration alone. Steps: pin to 2 cores (sched_setaffinity, OpenCV, ONNX Runtime and torch
threads; the parent already set OMP/MKL/OpenBLAS thread variables), import, load the models,
then run the campaign's frames through the pipeline (``Pipeline.process``), the tree diagnosis
(``Pipeline.diagnose``) and the store (``Store.record_frame`` / ``record_diagnosis``), one frame
at a time, timing each stage; the first frame is a warm-up and is not counted. The result JSON
goes to ``spec["result"]``.
"""

from __future__ import annotations

import dataclasses
import json
import os
import resource
import sys
import time
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the runtime is imported in main(), timed as start-up
    from runtime.records import DetectorSteps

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
    """Wraps a stage callable; records the process CPU ms (all threads) of each call."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.cpu_ms: list[float] = []

    def __call__(self, *args):
        c = time.process_time()
        out = self.inner(*args)
        self.cpu_ms.append((time.process_time() - c) * 1e3)
        return out


class TruthTrunk:
    """Runs the (random-weight) segmenter for its time, then gives the later stages the
    simulator's truth trunk for the current frame (set by the worker, untimed)."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.current = None

    def __call__(self, rgb):
        self.inner(rgb)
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


def build(spec: dict, campaign):
    """(pipeline, segmenter for the breakdown, notes)."""
    from runtime.config import load_config
    from runtime.errors import ConfigError
    from runtime.pipeline import Pipeline
    from runtime.stages.diagnosis import GammaRate, PoissonGammaClassifier, load_classifier
    from runtime.stages.holes.mser import MserHoleDetector

    notes = []
    detector_name = ("fusion" if spec["detector"] == "fusion" else
                     "yolov7" if spec["detector"].startswith("yolov7") else "mser")
    cfg = load_config(None, overrides={
        "segmentation": {"model": spec.get("seg_model") or "models/none.onnx", "threads": spec["threads"]},
        "holes": {"detector": detector_name, "yolov7": {"model": spec.get("yolo_model") or "models/none.onnx",
                                                         "threads": spec["threads"]}},
    })
    try:
        classifier = load_classifier(cfg.classifier, detector_name)
    except ConfigError:
        classifier = PoissonGammaClassifier(GammaRate(0.5, 20.0), GammaRate(2.0, 0.02))
        notes.append("no classifier calibration shipped: a fixed poisson-gamma stand-in classifies (same cost)")
    if spec["engine"] == "ort" and spec["detector"] in ("mser", "yolov7", "yolov7-int8", "fusion"):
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
    import cv2
    import numpy as np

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
    result: dict = {"name": spec["name"], "applied": applied}
    if spec["engine"] == "gemm":
        from .roofline import gemm_peak_gflops

        result["gemm"] = gemm_peak_gflops(spec.get("gemm_n", 2048), spec.get("gemm_repeats", 7))
        result["rss_mib"] = proc_status()
        return _write(spec, result)

    from pathlib import Path

    import runtime.config  # noqa: F401  (imports count as start-up imports, not model loading)
    import runtime.pipeline  # noqa: F401
    import runtime.stages.holes.mser  # noqa: F401
    import runtime.stages.holes.yolo  # noqa: F401
    from runtime.edges.frames import open_campaign
    from runtime.edges.store import Store
    from runtime.records import Frame, TrunkMask
    from runtime.stages.segmentation import trunk_extent

    from .campaign_cache import CachedFrame, load_raw, load_truth_mask

    if spec["engine"] == "torch" or spec["detector"] == "yolov7-torch":
        from . import torch_models  # noqa: F401
    t_import1 = time.time()
    folder = Path(spec["campaign"])
    campaign = open_campaign(folder)
    pipe, seg, notes = build(spec, campaign)
    t_loaded = time.time()
    rss_loaded = proc_status()
    frames = [CachedFrame(**f) for f in spec["frames"]]
    db = Path(spec["store"])
    for suffix in ("", "-wal", "-shm"):
        Path(str(db) + suffix).unlink(missing_ok=True)
    store = Store.open(db)

    def truth_trunk(f: CachedFrame):
        m = load_truth_mask(folder, f)
        bbox, w, h = trunk_extent(m)
        return TrunkMask(mask=m, bbox_xyxy=bbox, width_px=w, height_px=h, coverage=float(m.mean()))

    runs: list[dict] = []
    per_tree: dict[tuple[int, str], list] = {}
    t_first = None
    budget_end = None
    # warm-up: the first frames until one reaches the segmenter (not counted); then the passes
    plan = [(-1, f) for f in frames] + [(p, f) for p in range(spec["repeats"]) for f in frames]
    passes_done = 0
    warm = False
    marks = {}
    for pass_no, f in plan:
        if pass_no < 0 and warm:
            continue
        if pass_no >= 0 and budget_end is None:
            budget_end = time.time() + spec["budget_s"]
            marks = {"seg": len(getattr(seg, "steps", [])), "det": len(getattr(pipe.detector.inner, "steps", []))}
        if pass_no > 0 and f is frames[0] and time.time() > budget_end:
            break  # whole passes only
        pixels = np.array(load_raw(folder, f))
        frame = Frame(frame_id=f.frame_id, tree_id=f.tree_id, pixels=pixels, pixel_format=f.pixel_format,
                      capture_time_s=f.capture_time_s, distance_m=f.distance_m, distance_age_s=0.0,
                      source=f.raw_npy)
        if isinstance(pipe.segmenter.inner, TruthTrunk):
            pipe.segmenter.inner.current = truth_trunk(f)
        key = (pass_no, f.tree_id)
        n_seg, n_det = len(pipe.segmenter.cpu_ms), len(pipe.detector.cpu_ms)
        c0 = time.process_time()
        t0 = time.perf_counter()
        r = pipe.process(frame)
        t1 = time.perf_counter()
        per_tree.setdefault(key, []).append(r)
        diag = pipe.diagnose(f.tree_id, per_tree[key])
        t2 = time.perf_counter()
        store.record_frame(spec["name"], r)
        store.record_diagnosis(diag, spec["name"])
        t3 = time.perf_counter()
        c3 = time.process_time()
        if t_first is None:
            t_first = time.time()
        if pass_no < 0:
            warm = r.timings.segment_ms is not None
            continue
        if f is frames[-1]:
            passes_done = pass_no + 1
        tm = r.timings
        stages = {"debayer": tm.debayer_ms, "segmentation": tm.segment_ms, "hole_detection": tm.holes_ms,
                  "area_gates": tm.quality_ms, "classification": (t2 - t1) * 1e3, "store": (t3 - t2) * 1e3}
        e2e = (t3 - t0) * 1e3
        stages["other"] = e2e - sum(v for v in stages.values() if v is not None)
        seg_cpu = pipe.segmenter.cpu_ms[n_seg:]
        det_cpu = pipe.detector.cpu_ms[n_det:]
        cpu = {"e2e": (c3 - c0) * 1e3, "segmentation": seg_cpu[0] if seg_cpu else None,
               "hole_detection": det_cpu[0] if det_cpu else None}
        runs.append({"frame": f"{f.tree_id}/{f.frame_id}", "pass": pass_no, "usable": r.usable, "reason": r.reason,
                     "n_holes": r.n_holes, "truth_holes": f.truth_holes, "e2e_ms": e2e, "stages_ms": stages,
                     "cpu_ms": cpu, "pipeline_total_ms": tm.total_ms})
    store.close()
    t_end = time.time()
    result.update({
        "notes": notes, "passes": passes_done, "runs": runs,
        "startup_s": {"python_start": round(T_MAIN - spec["spawn_time"], 3),
                      "imports": round((t_import1 - t_import0), 3),
                      "model_load": round(t_loaded - t_import1, 3),
                      "to_pipeline_ready": round(t_loaded - spec["spawn_time"], 3),
                      "first_frame": round(t_first - t_loaded, 3) if t_first else None,
                      "to_first_result": round(t_first - spec["spawn_time"], 3) if t_first else None},
        "rss_mib_after_load": rss_loaded, "rss_mib": proc_status(), "wall_s": round(t_end - T_MAIN, 2),
    })
    det = pipe.detector.inner
    if isinstance(det, StepRecorder):  # without the warm-up frames; mser_ms/pair_ms: null but for the fusion
        result["detector_steps"] = [dataclasses.asdict(s) for s in det.steps[marks.get("det", 0):]]
    result["segmenter_steps"] = segmenter_breakdown(seg, folder, frames, spec, marks.get("seg", 0))
    return _write(spec, result)


def segmenter_breakdown(seg, folder, frames, spec, first: int = 0) -> list[dict]:
    """preprocess / infer / postprocess ms of the segmenter, per frame (one extra pass, after the
    timed ones; for torch segmenters the timed passes already recorded them)."""
    import numpy as np

    from runtime.stages.debayer import to_rgb
    from runtime.stages.segmentation import postprocess, preprocess

    from .campaign_cache import load_raw

    if hasattr(seg, "steps"):
        return seg.steps[first:]
    out = []
    for f in frames[: spec.get("breakdown_frames", len(frames))]:
        rgb = to_rgb(np.array(load_raw(folder, f)), f.pixel_format)
        t0 = time.perf_counter()
        preprocess(rgb, seg.prep)
        t1 = time.perf_counter()
        logits = seg.logits(rgb)
        t2 = time.perf_counter()
        postprocess(logits, rgb.shape[:2], seg.config)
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
