"""The speed benchmark: configurations, one subprocess each, statistics, ratios, roofline.

``run_bench(settings)`` prepares the campaign over the flight envelope (``bench.envelope``: frames
in every distance band, lighting and trunk diameter; ``campaign_cache.ensure_envelope``) and the
models (``models_cache``), measures the fp32 GEMM peak of the pinned cores, runs every configuration in
its own ``bench.worker`` process on the same frames, and returns the results dict that
``bench.report`` writes as JSON and markdown.
"""

from __future__ import annotations

import json
import logging
import os
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .campaign_cache import CachedFrame, ensure_envelope
from .envelope import BANDS, FRAMES_PER_TREE, band_rows
from .models_cache import (
    EDGE_INPUT_HW,
    THESIS_INPUT_HW,
    TINY_INPUT_HW,
    ModelFile,
    segmenter_file,
    torch_available,
    yolo_file,
)

log = logging.getLogger(__name__)

PROJECT_ROOT = Path(__file__).resolve().parent.parent
# per timed frame, kept in the result (the per-band table is recomputable from them)
FRAME_KEYS = ("frame", "pass", "band", "distance_m", "lighting", "diameter_m", "usable", "e2e_ms", "tiles", "bark_m2")
STAGES = ("debayer", "segmentation", "hole_detection", "area_gates", "classification", "store", "other")
THREAD_ENV = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMEXPR_NUM_THREADS",
              "VECLIB_MAXIMUM_THREADS")
TARGETS = {"mser_e2e_ms": 100.0, "yolov7_e2e_ms": 300.0, "speedup_vs_thesis": 10.0, "peak_rss_mib": 400.0,
           "startup_s": 2.0}
DEFAULT_YOLO = "yolov7-p3-int8"  # the configuration that runs holes.yolov7.model of runtime/default.yml
# (name, what, engine, detector, segmenter kind, thesis-style?)
CONFIGS = (
    ("mser", "ours: edge trunk model (ORT) + MSER at working scale", "ort", "mser", "edge"),
    ("yolov7-fp32", "ours: edge trunk model (ORT) + YOLOv7-tiny three-head fp32 (ORT, 6.9 px holes; calib/tiny/), "
     "tiled", "ort", "yolov7", "edge"),
    ("yolov7-int8", "ours: edge trunk model (ORT) + YOLOv7-tiny three-head int8 (ORT; calib/int8/), tiled", "ort",
     "yolov7-int8", "edge"),
    ("yolov7-p3", "ours: edge trunk model (ORT) + YOLOv7-tiny P3-only fp32 (ORT, 4.5 px holes; calib/p3/), tiled",
     "ort", "yolov7-p3", "edge"),
    ("yolov7-p3-int8", "DEFAULT ours: edge trunk model (ORT) + YOLOv7-tiny P3-only int8 (ORT, 4.5 px holes), tiled",
     "ort", "yolov7-p3-int8", "edge"),
    ("fusion", "ours: edge trunk model + YOLOv7-tiny three-head fp32 + MSER only where YOLOv7 saw a candidate "
     "(agreement; holes.fusion.yolov7_model)", "ort", "fusion", "edge"),
    ("deeplabv3-ort", "thesis' DeepLabV3-ResNet50 @520 as segmenter (ORT) + our MSER", "ort", "mser", "thesis"),
    ("thesis-torch", "BASELINE thesis-style: DeepLabV3-ResNet50 @520 in PyTorch eager + full-res MSER",
     "torch", "mser-thesis", "thesis"),
    ("mser-torch", "BASELINE our models in PyTorch eager: edge trunk model (torch) + MSER", "torch", "mser", "edge"),
    ("yolov7-torch", "BASELINE our models in PyTorch eager: edge trunk model + YOLOv7-tiny (torch)", "torch",
     "yolov7-torch", "edge"),
)
# (ours, baseline, what the ratio says)
PAIRS = (
    ("mser", "thesis-torch", "MSER path vs the thesis-style pipeline"),
    ("yolov7-p3-int8", "thesis-torch", "default YOLOv7 path (P3 file, int8) vs the thesis-style pipeline"),
    ("yolov7-fp32", "thesis-torch", "three-head YOLOv7 file vs the thesis-style pipeline"),
    ("deeplabv3-ort", "thesis-torch", "DeepLabV3-R50 in ORT vs torch eager (and our MSER vs full-res MSER)"),
    ("mser", "mser-torch", "our edge trunk model: ONNX Runtime vs PyTorch eager"),
    ("yolov7-fp32", "yolov7-torch", "our models (edge trunk + YOLOv7-tiny): ONNX Runtime vs PyTorch eager"),
    ("yolov7-int8", "yolov7-fp32", "YOLOv7-tiny three-head int8 vs fp32"),
    ("yolov7-p3", "yolov7-fp32", "P3-only YOLOv7-tiny (4.5 px holes) vs the three-head file, both fp32"),
    ("yolov7-p3-int8", "yolov7-p3", "P3-only YOLOv7-tiny int8 (the default) vs fp32"),
    ("yolov7-p3-int8", "yolov7-fp32", "the default YOLOv7 path vs the three-head fp32 file (default until 2026-12-25)"),
    ("fusion", "yolov7-fp32", "YOLOv7+MSER agreement fusion vs its YOLOv7 file alone"),
    ("mser", "deeplabv3-ort", "edge trunk model vs DeepLabV3-R50, both ORT"),
)


@dataclass(frozen=True)
class Settings:
    out: Path
    cache: Path
    trees: int = 8
    frames_per_tree: int = FRAMES_PER_TREE  # one frame per distance band (bench.envelope)
    seed: int = 7
    scale: float = 1.0
    repeats: int = 3
    budget_s: float = 90.0  # per configuration; at least one whole pass always runs
    threads: int = 2
    only: tuple[str, ...] = ()
    tiny: bool = False
    timeout_s: float = 900.0
    gemm_n: int = 2048
    extra: dict = field(default_factory=dict)


def percentile(values: list[float | None], q: float) -> float | None:
    vals = [v for v in values if v is not None]
    return float(np.percentile(vals, q)) if vals else None


def summarise(values: list[float | None]) -> dict:
    vals = [float(v) for v in values if v is not None]
    if not vals:
        return {"n": 0, "median_ms": None, "p90_ms": None}
    return {"n": len(vals), "median_ms": round(statistics.median(vals), 3),
            "p90_ms": round(float(np.percentile(vals, 90)), 3), "min_ms": round(min(vals), 3)}


def machine_load() -> dict:
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return {}
    return {"loadavg_1m": round(one, 2), "loadavg_5m": round(five, 2), "loadavg_15m": round(fifteen, 2),
            "cpus": os.cpu_count()}


def _env(threads: int) -> dict:
    env = dict(os.environ)
    for k in THREAD_ENV:
        env[k] = str(threads)
    # OpenMP (torch) waits passively, as ONNX Runtime's pool does (allow_spinning 0): spinning
    # 2-thread teams collapse when the cores are shared, which would flatter ORT unfairly
    env["OMP_WAIT_POLICY"] = "PASSIVE"
    env["PYTHONPATH"] = str(PROJECT_ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def run_worker(spec: dict, work: Path, settings: Settings) -> dict:
    """Run one configuration in its own process; its result dict, or {"status": "failed", ...}."""
    spec_path = work / f"{spec['name']}.spec.json"
    result_path = work / f"{spec['name']}.result.json"
    result_path.unlink(missing_ok=True)
    spec = {**spec, "result": str(result_path), "store": str(work / f"{spec['name']}.sqlite"),
            "threads": settings.threads}
    log_path = work / f"{spec['name']}.log"
    spec["spawn_time"] = time.time()
    spec_path.write_text(json.dumps(spec))
    spec["spawn_time"] = time.time()  # written again: the file write is not the worker's start-up
    spec_path.write_text(json.dumps(spec))
    rc: int | str
    with open(log_path, "w") as log_fh:
        try:
            proc = subprocess.run([sys.executable, "-m", "bench.worker", str(spec_path)], cwd=PROJECT_ROOT,
                                  env=_env(settings.threads), stdout=log_fh, stderr=subprocess.STDOUT,
                                  timeout=settings.timeout_s)
            rc = proc.returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    if rc != 0 or not result_path.is_file():
        tail = [ln for ln in log_path.read_text(errors="replace").splitlines() if ln.strip()][-1:] or ["(no output)"]
        return {"status": "failed", "reason": f"worker exit {rc}: {tail[0][:300]} (log: {log_path})"}
    return {"status": "ok", **json.loads(result_path.read_text())}


def _model_specs(cache: Path, kind: str, detector: str, engine: str,
                 tiny: bool = False) -> tuple[dict, list[str], str | None]:
    """Spec fields for the models; notes; a skip reason."""
    spec: dict = {}
    notes: list[str] = []
    if engine == "torch" and not torch_available():
        return spec, notes, "torch is not installed (train extra): PyTorch-eager baseline skipped"
    hw = TINY_INPUT_HW if tiny else THESIS_INPUT_HW if kind == "thesis" else EDGE_INPUT_HW
    if engine == "ort":
        seg: ModelFile = segmenter_file(cache, kind, tiny)
        if seg.path is None:
            return spec, notes, f"segmenter: {seg.note}"
        spec["seg_model"] = str(Path(seg.path).resolve())
        spec["seg_weights"] = seg.weights
        spec["truth_mask"] = seg.weights == "random"
        if seg.note:
            notes.append(f"segmenter {Path(seg.path).name}: {seg.note}")
    else:
        if kind == "edge":  # the torch twin runs at the input size of the ORT model it stands beside
            twin = segmenter_file(cache, kind, tiny)
            if twin.path is not None:
                hw = _flops_input(twin.path)[0]
        spec.update(seg_arch="deeplabv3" if kind == "thesis" else "lraspp", seg_input_hw=list(hw),
                    seg_weights="random", truth_mask=True)
        notes.append(f"segmenter in torch eager, random weights at {hw[0]}x{hw[1]} (speed does not depend on weights)")
    if detector.startswith("yolov7") or detector == "fusion":
        precision = _precision(detector)
        yolo = yolo_file(cache, precision)
        if yolo.path is None:
            return spec, notes, yolo.note if precision == "fp32" else f"YOLOv7 {precision} model: {yolo.note}"
        spec["yolo_model"] = str(Path(yolo.path).resolve())
        spec["yolo_weights"] = "random" if detector == "yolov7-torch" else yolo.weights
        if yolo.note or detector == "yolov7-torch":
            eager = "torch eager, random weights, layout of " if detector == "yolov7-torch" else ""
            notes.append(f"hole model: {eager}{Path(yolo.path).name}" + (f": {yolo.note}" if yolo.note else ""))
    return spec, notes, None


def _precision(detector: str) -> str:
    """yolov7 -> fp32, yolov7-int8 -> int8, yolov7-p3 -> p3, yolov7-p3-int8 -> p3-int8."""
    rest = detector.removeprefix("yolov7").removeprefix("-")
    return rest if rest in ("int8", "p3", "p3-int8") else "fp32"


def run_bench(s: Settings) -> dict:
    s.out.mkdir(parents=True, exist_ok=True)
    work = s.out / "work"
    work.mkdir(exist_ok=True)
    load_start = machine_load()
    t0 = time.time()
    folder, frames = ensure_envelope(s.cache, s.trees * s.frames_per_tree, s.seed, s.scale)
    res = _header(s, t0, load_start, folder, frames)
    frame_dicts = [f.__dict__ for f in frames]
    gemm_spec = {"name": "gemm-peak", "engine": "gemm", "detector": "", "gemm_n": s.gemm_n,
                 "gemm_repeats": 5 if s.tiny else 15}
    gemm = run_worker(gemm_spec, work, s)
    res["gemm"] = gemm.get("gemm") if gemm["status"] == "ok" else {"status": "failed", "reason": gemm["reason"]}
    res["limits_applied"] = gemm.get("applied")
    for row in CONFIGS:
        if s.only and row[0] not in s.only:
            continue
        res["configs"][row[0]] = run_config(s, work, row, folder, frame_dicts)
    if not s.tiny and gemm["status"] == "ok":  # again at the end: the load changes; keep the faster
        res.update(_gemm_again(res["gemm"], gemm_spec, work, s))
    res["ratios"] = ratios(res["configs"])
    res["roofline"] = roofline(res)
    res["load_at_end"] = machine_load()
    res["wall_s"] = round(time.time() - t0, 1)
    res["checks"] = checks(res)
    return res


def _header(s: Settings, t0: float, load_start: dict, folder: Path, frames: list[CachedFrame]) -> dict:
    """The results dict before any measurement: command, machine, campaign, settings, targets."""
    return {
        "format": "barkscan-bench", "version": 1,
        "command": " ".join(["barkscan", "bench"] + s.extra.get("argv", [])),
        "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(t0)),
        "machine": {"platform": platform.platform(), "python": platform.python_version(),
                    "processor": platform.processor() or platform.machine(), **_versions()},
        "load_at_start": load_start, "git": _git(),
        "campaign": {"folder": str(folder), "trees": s.trees, "frames_per_tree": s.frames_per_tree, "seed": s.seed,
                     "scale": s.scale, "frames": len(frames), "pixel_format": "BayerRG8",
                     "size_wh": _size_of(folder, frames), "envelope": True,
                     "bands_m": [list(b) for b in BANDS],
                     "frames_per_band": [sum(1 for f in frames if f.band == b) for b in range(len(BANDS))],
                     "lightings": sorted({f.lighting for f in frames}),
                     "diameters_m": sorted({f.diameter_m for f in frames if f.diameter_m is not None})},
        "settings": {"repeats": s.repeats, "budget_s_per_config": s.budget_s, "threads": s.threads, "tiny": s.tiny},
        "targets": TARGETS, "configs": {},
    }


def run_config(s: Settings, work: Path, row: tuple[str, str, str, str, str], folder: Path,
               frame_dicts: list[dict]) -> dict:
    """One row of ``CONFIGS`` in its worker: its entry, skipped (with what is missing), failed (with
    why) or with its statistics (``analyse``)."""
    name, what, engine, detector, kind = row
    log.info("bench %s: %s", name, what)
    spec, notes, skip = _model_specs(s.cache, kind, detector, engine, s.tiny)
    entry: dict = {"what": what, "engine": engine, "detector": detector, "segmenter": kind}
    if skip:
        entry.update(status="skipped", reason=skip)
        log.info("bench %s: skipped (%s)", name, skip)
        return entry
    spec.update(name=name, engine=engine, detector=detector, campaign=str(folder.resolve()), frames=frame_dicts,
                repeats=s.repeats, budget_s=s.budget_s)
    out = run_worker(spec, work, s)
    models = {k: spec[k] for k in spec if k.endswith(("_model", "_weights"))}
    entry.update(notes=notes + out.get("notes", []), models=models)
    if out["status"] != "ok":
        entry.update(status="failed", reason=out["reason"])
        log.warning("bench %s failed: %s", name, out["reason"])
    else:
        entry.update(analyse(out))
        log.info("bench %s: e2e median %.1f ms, peak RSS %.0f MiB", name, entry["e2e"]["median_ms"] or -1,
                 entry["peak_rss_mib"] or -1)
    return entry


def _gemm_again(gemm: dict, gemm_spec: dict, work: Path, s: Settings) -> dict:
    """The GEMM peak measured again after the configurations: both, and the faster as ``gemm``;
    nothing where the second run failed."""
    again = run_worker({**gemm_spec, "name": "gemm-peak-end"}, work, s)
    if again["status"] != "ok":
        return {}
    return {"gemm_at_start": gemm, "gemm_at_end": again["gemm"],
            "gemm": max(gemm, again["gemm"], key=lambda g: g["median_gflops"])}


def _git() -> dict:
    """The revision the bench ran (the working tree is shared: say which files were modified)."""
    try:
        rev = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=PROJECT_ROOT, capture_output=True,
                             text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=PROJECT_ROOT,
                               capture_output=True, text=True, timeout=10).stdout.splitlines()
    except (OSError, subprocess.SubprocessError):
        return {"revision": None}
    return {"revision": rev or None, "modified": sorted(line[3:] for line in dirty)}


def _versions() -> dict:
    out = {}
    for mod in ("numpy", "cv2", "onnxruntime", "torch"):
        try:
            out[mod] = __import__(mod).__version__
        except ImportError:
            out[mod] = None
    return out


def _size_of(folder: Path, frames) -> list[int] | None:
    if not frames:
        return None
    from .campaign_cache import load_raw

    h, w = load_raw(folder, frames[0]).shape[:2]
    return [int(w), int(h)]


def analyse(out: dict) -> dict:
    runs = out["runs"]
    stages = {st: summarise([r["stages_ms"].get(st) for r in runs]) for st in STAGES}
    full = [r for r in runs if r["usable"]] or runs  # end to end: frames that went through every stage
    e2e = summarise([r["e2e_ms"] for r in full])
    sub: dict[str, dict] = {}
    for k in ("preprocess", "infer", "postprocess"):
        sub[f"segmentation.{k}"] = summarise([st[k] for st in out.get("segmenter_steps", [])])
    det_steps = out.get("detector_steps") or []
    if det_steps:
        for k, name in (("preprocess_ms", "preprocess"), ("infer_ms", "infer"), ("postprocess_ms", "postprocess"),
                        ("mser_ms", "mser"), ("pair_ms", "pair")):
            if any(st.get(k) is not None for st in det_steps):  # mser, pair: the fusion only
                sub[f"hole_detection.{name}"] = summarise([st.get(k) for st in det_steps])
        sub["hole_detection.tiles"] = {"median": statistics.median([st.get("n_tiles", 0) for st in det_steps]),
                                       "mean": round(float(np.mean([st.get("n_tiles", 0) for st in det_steps])), 2)}
    cpu = {k: summarise([(r.get("cpu_ms") or {}).get(k) for r in (full if k == "e2e" else runs)])
           for k in ("e2e", "segmentation", "hole_detection")}
    rss = out.get("rss_mib", {})
    med = e2e["median_ms"]
    return {
        "status": "ok", "passes": out["passes"], "frames_timed": len(runs),
        "frames_usable": sum(1 for r in runs if r["usable"]),
        "unusable_reasons": sorted({r["reason"] for r in runs if not r["usable"]}),
        "stages": stages, "substeps": sub, "e2e": e2e, "cpu": cpu,
        "fps": round(1000.0 / med, 2) if med else None,
        "fps_mean": round(1000.0 * len(full) / sum(r["e2e_ms"] for r in full), 2) if full else None,
        "e2e_over": "usable frames" if any(r["usable"] for r in runs) else "all frames (none usable)",
        "peak_rss_mib": rss.get("VmHWM", rss.get("ru_maxrss_mib")), "rss_mib_after_load": out.get("rss_mib_after_load"),
        "startup_s": out["startup_s"], "applied": out.get("applied"),
        "holes_found": sum(r["n_holes"] for r in runs), "holes_true": sum(r["truth_holes"] for r in runs),
        "wall_s": out.get("wall_s"), "counting_cut": out.get("counting_cut"), "bands": band_rows(runs),
        "detections": {r["frame"]: r["match"] for r in runs if r.get("match") is not None},
        "frames": [{k: r.get(k) for k in FRAME_KEYS} | {"cpu_e2e_ms": (r.get("cpu_ms") or {}).get("e2e")}
                   for r in runs],
    }


def _median(cfg: dict, row: str) -> float | None:
    if cfg.get("status") != "ok":
        return None
    if row == "e2e":
        return cfg["e2e"]["median_ms"]
    return (cfg["stages"].get(row) or cfg["substeps"].get(row) or {}).get("median_ms")


def ratios(configs: dict) -> list[dict]:
    out = []
    for ours, base, what in PAIRS:
        a, b = configs.get(ours, {}), configs.get(base, {})
        row: dict = {"ours": ours, "baseline": base, "what": what}
        if a.get("status") != "ok" or b.get("status") != "ok":
            row["status"] = f"not measured ({ours}: {a.get('status', 'absent')}, {base}: {b.get('status', 'absent')})"
            out.append(row)
            continue
        per = {}
        for r in ("e2e", "segmentation", "hole_detection", "segmentation.infer"):
            x, y = _median(a, r), _median(b, r)
            per[r] = round(y / x, 2) if x and y else None
        cpu = {}
        for r in ("e2e", "segmentation", "hole_detection"):
            x = ((a.get("cpu") or {}).get(r) or {}).get("median_ms")
            y = ((b.get("cpu") or {}).get(r) or {}).get("median_ms")
            cpu[r] = round(y / x, 2) if x and y else None
        row.update(status="ok", speedup=per, cpu_speedup=cpu, rss_ratio=round(b["peak_rss_mib"] / a["peak_rss_mib"], 2)
                   if a.get("peak_rss_mib") and b.get("peak_rss_mib") else None)
        out.append(row)
    return out


def roofline(res: dict) -> dict:
    """Per model: GFLOPs per frame, achieved GFLOP/s in its measured inference time, fraction of
    the measured fp32 GEMM peak."""
    peak = (res.get("gemm") or {}).get("median_gflops")
    best_peak = (res.get("gemm") or {}).get("best_gflops")
    cpu_peak = (res.get("gemm") or {}).get("gflops_per_cpu_s")
    out: dict = {"peak_gflops_fp32_gemm": peak, "best_peak_gflops_fp32_gemm": best_peak,
                 "gemm_gflops_per_cpu_s": cpu_peak, "models": []}
    try:
        from .roofline import onnx_flops
    except ImportError:  # pragma: no cover
        return out
    seen = {}
    for name, cfg in res["configs"].items():
        if cfg.get("status") != "ok":
            continue
        for key, stage in (("seg_model", "segmentation.infer"), ("yolo_model", "hole_detection.infer")):
            path = cfg["models"].get(key)
            if key == "seg_model" and path is None and cfg["engine"] == "torch":
                path = _torch_twin(res, cfg)
            if not path:
                continue
            try:
                if path not in seen:
                    seen[path] = onnx_flops(path, *_flops_input(path))
                fl = seen[path]
            except Exception as err:  # onnx missing or a graph it cannot infer
                out["models"].append({"config": name, "model": Path(path).name,
                                      "error": f"{type(err).__name__}: {err}"})
                continue
            per_run = fl["gflops"]
            runs = 1.0
            if stage.startswith("hole"):
                runs = cfg["substeps"].get("hole_detection.tiles", {}).get("mean", 0.0)
            ms = _median(cfg, stage)
            ms_min = (cfg["substeps"].get(stage) or {}).get("min_ms")
            cpu_ms = ((cfg.get("cpu") or {}).get(stage.split(".")[0]) or {}).get("median_ms")
            gf = per_run * runs
            rate = gf / (ms / 1e3) if ms else None
            best = gf / (ms_min / 1e3) if ms_min else None
            out["models"].append({"config": name, "model": Path(path).name, "engine": cfg["engine"],
                                  "gflops_per_run": per_run, "runs_per_frame": runs, "gflops_per_frame": round(gf, 3),
                                  "infer_ms_median": ms, "achieved_gflops": round(rate, 2) if rate else None,
                                  "fraction_of_peak": round(rate / peak, 3) if rate and peak else None,
                                  "infer_ms_min": ms_min, "best_achieved_gflops": round(best, 2) if best else None,
                                  "best_fraction_of_best_peak": round(best / best_peak, 3)
                                  if best and best_peak else None,
                                  "stage_cpu_ms_median": cpu_ms,
                                  "gflops_per_cpu_s": round(gf / (cpu_ms / 1e3), 2) if cpu_ms else None,
                                  "cpu_fraction_of_gemm": round(gf / (cpu_ms / 1e3) / cpu_peak, 3)
                                  if cpu_ms and cpu_peak else None})
    return out


def _torch_twin(res: dict, cfg: dict) -> str | None:
    """The ONNX file of the same architecture and input size (for counting a torch model's FLOPs)."""
    want = "thesis" if cfg["segmenter"] == "thesis" else "edge"
    for other in res["configs"].values():
        if other.get("status") == "ok" and other["engine"] == "ort" and other["segmenter"] == want:
            return other["models"].get("seg_model")
    return None


def _flops_input(path: str) -> tuple[tuple[int, int]]:
    """The model's input (h, w), as ``onnx_flops``'s arguments: the contract's, else the graph's."""
    from runtime.inference.session import open_session

    m = open_session(path, threads=1)
    if m.contract is not None and m.contract.input_hw:
        return ((m.contract.input_hw[0], m.contract.input_hw[1]),)
    shape = m.session.get_inputs()[0].shape
    return ((int(shape[2]), int(shape[3])),)


def _cpu(cfg: dict) -> float | None:
    if cfg.get("status") != "ok":
        return None
    return ((cfg.get("cpu") or {}).get("e2e") or {}).get("median_ms")


def checks(res: dict) -> list[dict]:
    """The issue's targets, met or not, with the measured value."""
    c = res["configs"]
    out = []

    def add(what, value, limit, ok_if_le=True):
        if value is None:
            out.append({"target": what, "value": None, "limit": limit, "met": None})
        else:
            out.append({"target": what, "value": value, "limit": limit,
                        "met": value <= limit if ok_if_le else value >= limit})

    add("MSER path e2e median ms", _median(c.get("mser", {}), "e2e"), TARGETS["mser_e2e_ms"])
    add("MSER path e2e CPU ms (load-independent)", _cpu(c.get("mser", {})), TARGETS["mser_e2e_ms"])
    add("YOLOv7 path (default file) e2e median ms", _median(c.get(DEFAULT_YOLO, {}), "e2e"),
        TARGETS["yolov7_e2e_ms"])
    add("YOLOv7 path (default file) e2e CPU ms (load-independent)", _cpu(c.get(DEFAULT_YOLO, {})),
        TARGETS["yolov7_e2e_ms"])
    for r in res["ratios"]:
        if r["baseline"] == "thesis-torch" and r["ours"] in ("mser", DEFAULT_YOLO):
            add(f"{r['ours']} speed-up vs thesis-style (wall)", (r.get("speedup") or {}).get("e2e"),
                TARGETS["speedup_vs_thesis"], ok_if_le=False)
            add(f"{r['ours']} speed-up vs thesis-style (CPU time)", (r.get("cpu_speedup") or {}).get("e2e"),
                TARGETS["speedup_vs_thesis"], ok_if_le=False)
    for name in ("mser", DEFAULT_YOLO, "yolov7-p3", "yolov7-fp32", "yolov7-int8"):
        cfg = c.get(name, {})
        if cfg.get("status") == "ok":
            add(f"{name} peak RSS MiB", cfg["peak_rss_mib"], TARGETS["peak_rss_mib"])
            add(f"{name} start-up s (to first result)", cfg["startup_s"]["to_first_result"], TARGETS["startup_s"])
    return out
