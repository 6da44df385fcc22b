"""``barkscan diagnose CAMPAIGN_DIR --out REPORT_DIR``: every tree of a campaign folder through
the pipeline, each frame result and diagnosis stored (SQLite) before it is reported, then the
thesis-style table, trees.csv, frames.csv, report.html and trees.geojson.

Re-running on the same input and config resumes: frames already in the store under the same
run key (campaign folder + detector + config + model files) are not processed again and nothing
is duplicated; ``--fresh`` processes everything again (rows are replaced, not added).

A tree that campaign.json lists but that has no folder is not dropped: the report shows it as
``unknown`` with the reason (``MISSING_REASON``).
"""

from __future__ import annotations

import hashlib
import json
import logging
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the runtime is imported where it is used: the command line starts fast
    import numpy as np

    from runtime.records import FrameResult, TreeDiagnosis

log = logging.getLogger(__name__)

MISSING_REASON = "listed in campaign.json, folder missing"


def add_arguments(p) -> None:
    p.add_argument("campaign", metavar="CAMPAIGN_DIR", help="campaign folder (campaign.json + one folder per tree), "
                   "a folder of tree folders, or one folder of images")
    p.add_argument("--out", required=True, metavar="REPORT_DIR", help="where the report files go")
    p.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded runtime/default.yml)")
    p.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    p.add_argument("--store", metavar="FILE",
                   help="SQLite store (default: store.path, else REPORT_DIR/barkscan.sqlite)")
    p.add_argument("--fresh", action="store_true", help="process every frame again instead of resuming")
    p.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                   help="progress bar on stderr (auto: only on a terminal)")


@dataclass
class CampaignRun:
    """What a campaign run produced (also used by the calibration and demo commands)."""

    run_key: str
    diagnoses: list[TreeDiagnosis] = field(default_factory=list)
    frames: dict[str, list[FrameResult]] = field(default_factory=dict)  # by tree_id, in capture order
    crops: dict[str, list[tuple[FrameResult, np.ndarray]]] = field(default_factory=dict)  # by tree_id: BGR crops
    missing: dict[str, str] = field(default_factory=dict)  # trees not diagnosed: tree_id -> reason
    processed: int = 0
    resumed: int = 0
    seconds: float = 0.0


class Progress:
    def __init__(self, total: int, enabled: bool, stream=sys.stderr):
        self.total, self.enabled, self.stream, self.n, self.t0 = total, enabled, stream, 0, time.monotonic()

    def step(self, label: str) -> None:
        self.n += 1
        if not self.enabled:
            return
        width = 30
        done = int(width * self.n / max(1, self.total))
        rate = self.n / max(1e-6, time.monotonic() - self.t0)
        self.stream.write(f"\r[{'#' * done}{'.' * (width - done)}] {self.n}/{self.total} {rate:4.1f} frames/s "
                          f"{label[:24]:<24}")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def run_key_for(campaign_root: Path, cfg, detector: str) -> str:
    """Campaign folder + detector + a digest of what frame results depend on: the config's
    frame, segmentation and quality sections, the detector's own part of ``holes`` and the model
    files (size, mtime). Settings of a detector that does not run do not change the key."""
    from runtime.configschema import to_plain

    plain = to_plain(cfg)
    for section in ("source_file", "classifier", "store", "link", "spray", "service", "camera"):
        plain.pop(section, None)  # frame results do not depend on these (diagnoses are recomputed)
    holes = plain.get("holes", {})
    holes.pop("detector", None)  # the key names the detector that ran
    uses = {"mser": ("mser",), "yolov7": ("yolov7",)}.get(detector, ("mser", "yolov7", "fusion"))
    for name in ("mser", "yolov7", "fusion"):
        if name not in uses:
            holes.pop(name, None)
    h = hashlib.sha256(json.dumps(plain, sort_keys=True, default=str).encode())
    for path in (cfg.segmentation.model, cfg.holes.yolov7.model if detector in ("yolov7", "fusion") else None):
        if path is not None and Path(path).is_file():
            st = Path(path).stat()
            h.update(f"{path}:{st.st_size}:{st.st_mtime_ns}".encode())
    return f"{campaign_root.resolve()}|{detector}|{h.hexdigest()[:12]}"


def diagnose_campaign(pipe, campaign, store=None, run_key: str = "", fresh: bool = False,
                      on_frame: Callable[[str], None] | None = None, keep_crops: int = 2) -> CampaignRun:
    """Run every tree of ``campaign`` through ``pipe``; store each result before moving on."""
    from offline.report import evidence_crop

    run = CampaignRun(run_key, missing={t: MISSING_REASON for t in campaign.missing})
    t0 = time.monotonic()
    stored = {}
    if store is not None and not fresh:
        for r in store.frames(run_key=run_key):
            stored[(r.tree_id, r.frame_id)] = r
    for tree in campaign.trees:
        results, best = [], []
        for item in tree.items(skip={f for (t, f) in stored if t == tree.tree_id}):
            r = pipe.process_item(item)
            if store is not None:
                store.record_frame(run_key, r)
            run.processed += 1
            results.append(r)
            if keep_crops and r.usable and hasattr(item, "pixels"):
                best.append((r.n_holes, r.frame_id, r, evidence_crop(_rgb(item), r)))
                best = sorted(best, key=lambda b: (-b[0], b[1]))[:keep_crops]
            if on_frame:
                on_frame(f"{tree.tree_id}/{r.frame_id}")
        for (t, f), r in stored.items():
            if t == tree.tree_id:
                results.append(r)
                run.resumed += 1
                if on_frame:
                    on_frame(f"{t}/{f} (stored)")
        results.sort(key=lambda r: (r.capture_time_s, r.frame_id))
        diag = pipe.diagnose(tree.tree_id, results)
        if store is not None:
            store.record_diagnosis(diag, run_key)
        run.diagnoses.append(diag)
        run.frames[tree.tree_id] = results
        if keep_crops:
            crops = [(b[2], b[3]) for b in best]
            if len(crops) < keep_crops:
                have = {c[0].frame_id for c in crops}
                crops += _crops_from_disk(tree, [r for r in results if r.usable and r.frame_id not in have],
                                          keep_crops - len(crops))
            run.crops[tree.tree_id] = crops
    run.seconds = time.monotonic() - t0
    return run


def _rgb(frame):
    from runtime.stages.debayer import to_rgb

    return to_rgb(frame.pixels, frame.pixel_format)


def _crops_from_disk(tree, results, n: int) -> list:
    """Evidence crops of stored (resumed) frames: read the image again, draw the stored holes."""
    from offline.report import evidence_crop
    from runtime.records import Frame

    out = []
    for r in sorted(results, key=lambda r: (-r.n_holes, r.frame_id))[:n]:
        item = next(iter(tree.items(only={r.frame_id})), None)
        if isinstance(item, Frame):
            out.append((r, evidence_crop(_rgb(item), r)))
    return out


def report_plots(pipe, run: CampaignRun) -> list:
    """The calibration plot (training trees, fitted densities, this run's trees marked)."""
    import numpy as np
    import yaml

    from offline.charts import Marks, classifier_plot
    from offline.classifier_evidence import load_evidence
    from offline.report import STATE_BGR
    from runtime.errors import InputError

    path = Path(pipe.cfg.classifier.calibration)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        fits = data["detectors"][pipe.detector_name]
        evidence = load_evidence(path, data).get(pipe.detector_name)
    except (OSError, ValueError, KeyError, TypeError, InputError, yaml.YAMLError):
        return []
    trees = [t.to_plain() for t in evidence.trees] if evidence is not None else []
    ds = [d for d in run.diagnoses if d.hpa_per_m2 is not None]
    marks = Marks(np.array([d.hpa_per_m2 for d in ds]), [STATE_BGR[d.state] for d in ds])
    return [(f"classifier calibration ({pipe.detector_name}); ticks: this run's trees by state",
             classifier_plot(fits, trees, marks))]


def write_report(out: Path, pipe, run: CampaignRun, meta: dict) -> list[Path]:
    from offline.report import write_frames_csv, write_geojson, write_html, write_trees_csv

    out.mkdir(parents=True, exist_ok=True)
    written = [out / "trees.csv", out / "frames.csv", out / "report.html"]
    write_trees_csv(written[0], run.diagnoses, run.missing)
    write_frames_csv(written[1], [r for d in run.diagnoses for r in run.frames[d.tree_id]])
    write_html(written[2], run.diagnoses, run.frames, run.crops, report_plots(pipe, run), meta, run.missing)
    if write_geojson(out / "trees.geojson", run.diagnoses):
        written.append(out / "trees.geojson")
    return written


def run(args) -> int:
    from offline.report import format_table
    from runtime.config import load_config
    from runtime.edges.frames import open_campaign
    from runtime.edges.store import Store
    from runtime.intrinsics import load_calibration
    from runtime.pipeline import Pipeline

    cfg = load_config(args.config)
    camera = load_calibration(cfg.intrinsics)
    campaign = open_campaign(args.campaign, cfg.frames, default_pixel_format=camera.pixel_format)
    out = Path(args.out)
    store_path = Path(args.store) if args.store else (cfg.store.path or out / "barkscan.sqlite")
    Store.open(store_path, cfg.store.busy_timeout_s).close()  # a bad store fails before the models load
    pipe = Pipeline.from_config(cfg, args.detector).with_camera(campaign.calibration)
    key = run_key_for(campaign.root, cfg, pipe.detector_name)
    total = sum(len(t.files()) for t in campaign.trees)
    show = args.progress == "always" or (args.progress == "auto" and sys.stderr.isatty())
    progress = Progress(total, show)
    with Store.open(store_path, cfg.store.busy_timeout_s) as store:
        result = diagnose_campaign(pipe, campaign, store, key, fresh=args.fresh, on_frame=progress.step)
    progress.close()
    meta = {"campaign": str(campaign.root), "config": cfg.source_file, "detector": pipe.detector_name,
            "classifier": pipe.classifier.name, "store": str(store_path), "run key": key,
            "frames processed": result.processed, "frames resumed from store": result.resumed,
            "seconds": f"{result.seconds:.1f}"}
    if result.missing:
        meta["trees listed but missing"] = ", ".join(result.missing)
    files = write_report(out, pipe, result, meta)
    print(format_table(result.diagnoses, result.missing))
    bad = [r for rs in result.frames.values() for r in rs if not r.usable]
    gone = f" (and {len(result.missing)} listed but missing, see trees.csv)" if result.missing else ""
    print(f"\n{len(result.diagnoses)} trees{gone}, {sum(map(len, result.frames.values()))} frames "
          f"({len(bad)} not counted, see frames.csv), {result.processed} processed, {result.resumed} resumed, "
          f"{result.seconds:.1f} s; report: {', '.join(str(f) for f in files)}")
    return 0
