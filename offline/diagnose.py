"""``barkscan diagnose CAMPAIGN_DIR [CAMPAIGN_DIR ...] --out REPORT_DIR``: every tree of one or
more campaign folders through the pipeline, each frame result and diagnosis stored (SQLite) before
it is reported, then the thesis-style table, trees.csv, frames.csv, report.html and trees.geojson.
With several campaigns the report names each tree ``<campaign folder name>/<tree_id>`` (the store
keeps the plain tree id under each campaign's run key).

``--jobs N`` runs the trees on a process pool of N workers (one pipeline per worker, ONNX Runtime
and MSER threads = cores / N), ``--engine ray`` as Ray tasks, one per tree (``offline.reanalysis``);
the report is the same as the serial run's, trees in campaign order, frames by capture time.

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
from collections.abc import Callable, Container, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the runtime is imported where it is used: the command line starts fast
    import numpy as np

    from runtime.records import FrameResult, TreeDiagnosis

log = logging.getLogger(__name__)

MISSING_REASON = "listed in campaign.json, folder missing"


def add_arguments(p) -> None:
    p.add_argument("campaign", metavar="CAMPAIGN_DIR", nargs="+",
                   help="campaign folder (campaign.json + one folder per tree), a folder of tree folders, or one "
                   "folder of images; several campaigns make one report")
    p.add_argument("--out", required=True, metavar="REPORT_DIR", help="where the report files go")
    p.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded runtime/default.yml)")
    p.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    p.add_argument("--store", metavar="FILE",
                   help="SQLite store (default: store.path, else REPORT_DIR/barkscan.sqlite)")
    p.add_argument("--fresh", action="store_true", help="process every frame again instead of resuming")
    p.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                   help="progress bar on stderr (auto: only on a terminal)")
    p.add_argument("--jobs", type=_jobs, default=1, metavar="N",
                   help="worker processes, one pipeline each (default 1: in this process); with --engine ray, "
                   "the CPUs of the local Ray instance it starts")
    p.add_argument("--engine", choices=("local", "ray"), default="local",
                   help="local (this machine: in process, or a process pool with --jobs) or ray (one Ray task "
                   "per tree; a cluster from --ray-address or RAY_ADDRESS, else a local Ray instance)")
    p.add_argument("--ray-address", metavar="ADDR", help="Ray cluster to connect to (e.g. ray://head:10001 or "
                   "auto; default: RAY_ADDRESS, else a local instance)")


def _jobs(text: str) -> int:
    import argparse

    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 1 <= n <= 256:
        raise argparse.ArgumentTypeError(f"must be within 1..256, got {n}")
    return n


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
    """A tqdm bar over frames on ``stream``. ``enabled`` None: only when ``stream`` is a terminal
    (tqdm's ``disable=None``); True / False: always / never."""

    def __init__(self, total: int, enabled: bool | None = None, stream=None):
        from tqdm import tqdm

        # sys.stderr as it is now, not as it was at import (a test's captured stream is closed by then)
        stream = sys.stderr if stream is None else stream
        self.bar = tqdm(total=total, disable=None if enabled is None else not enabled, file=stream, unit="frame",
                        dynamic_ncols=True, smoothing=0.1)

    def step(self, label: str, n: int = 1) -> None:
        self.bar.set_postfix_str(label[-32:], refresh=False)
        self.bar.update(n)

    def close(self) -> None:
        self.bar.close()


def run_key_for(campaign_root: Path, cfg, detector: str) -> str:
    """Campaign folder + detector + a digest of what frame results depend on: the config's
    frame, segmentation and quality sections, the detector's own part of ``holes`` and the model
    files (size, mtime). Settings of a detector that does not run do not change the key."""
    from runtime.configschema import to_plain

    plain = to_plain(cfg)
    for section in ("source_file", "classifier", "store", "evidence", "link", "spray", "service", "camera"):
        plain.pop(section, None)  # frame results do not depend on these (diagnoses are recomputed)
    holes = plain.get("holes", {})
    holes.pop("detector", None)  # the key names the detector that ran
    uses = {"mser": ("mser",), "yolov7": ("yolov7",)}.get(detector, ("mser", "yolov7", "fusion"))
    for name in ("mser", "yolov7", "fusion"):
        if name not in uses:
            holes.pop(name, None)
    h = hashlib.sha256(json.dumps(plain, sort_keys=True, default=str).encode())
    for path in (cfg.segmentation.model, cfg.holes.yolo_model(detector)):
        if path is not None and Path(path).is_file():
            st = Path(path).stat()
            h.update(f"{path}:{st.st_size}:{st.st_mtime_ns}".encode())
    return f"{campaign_root.resolve()}|{detector}|{h.hexdigest()[:12]}"


FRAME_FILES_SQL = """CREATE TABLE IF NOT EXISTS frame_files (
    run_key TEXT NOT NULL, tree_id TEXT NOT NULL, frame_id TEXT NOT NULL, path TEXT NOT NULL,
    PRIMARY KEY (run_key, tree_id, frame_id))"""  # the image each stored frame came from (``harvest``)


def record_frame_files(store, run_key: str, tree_id: str, files: Sequence[tuple[str, str]]) -> None:
    """Remember which file each frame of ``tree_id`` came from: (frame_id, path) pairs. A table of
    its own beside ``frames``, so that stores written before it stay readable (``frame_files``)."""
    if not files:
        return
    with store.transaction() as c:
        c.executemany("INSERT INTO frame_files (run_key, tree_id, frame_id, path) VALUES (?, ?, ?, ?) "
                      "ON CONFLICT (run_key, tree_id, frame_id) DO UPDATE SET path=excluded.path",
                      [(run_key, tree_id, f, str(Path(path).resolve())) for f, path in files])


def frame_files(store, run_key: str | None = None) -> dict[tuple[str, str, str], Path]:
    """(run_key, tree_id, frame_id) -> image path of the frames ``diagnose`` recorded; empty for a
    store without the table (older stores, flight stores)."""
    import sqlite3

    sql, args = "SELECT run_key, tree_id, frame_id, path FROM frame_files", []
    if run_key is not None:
        sql, args = sql + " WHERE run_key = ?", [run_key]
    with store.lock:
        try:
            rows = store.connection.execute(sql, args).fetchall()
        except sqlite3.OperationalError:  # no such table
            return {}
    return {(k, t, f): Path(p) for k, t, f, p in rows}


@dataclass
class TreeWork:
    """What processing one tree's new frames produced: their results in file order, the file of
    each (frame_id, path) and the best evidence crops (n_holes, frame_id, result, BGR crop)."""

    tree_id: str
    results: list[FrameResult] = field(default_factory=list)
    files: list[tuple[str, str]] = field(default_factory=list)
    best: list[tuple[int, str, FrameResult, np.ndarray]] = field(default_factory=list)


@dataclass
class TreeDone:
    """One tree finished: its diagnosis, every frame result (by capture time) and the crops."""

    diagnosis: TreeDiagnosis
    results: list[FrameResult]
    crops: list[tuple[FrameResult, np.ndarray]]
    processed: int
    resumed: int


def process_tree(pipe, tree, skip: Container[str] = (), keep_crops: int = 2,
                 on_result: Callable[[FrameResult, str], None] | None = None) -> TreeWork:
    """The frames of ``tree`` not in ``skip`` through ``pipe``; ``on_result(result, path)`` after
    each (the serial run stores it there). The unit of work of every engine."""
    from offline.report import evidence_crop

    work = TreeWork(tree.tree_id)
    for item in tree.items(skip=skip):
        r = pipe.process_item(item)
        work.results.append(r)
        work.files.append((r.frame_id, item.source))
        if on_result:
            on_result(r, item.source)
        if keep_crops and r.usable and hasattr(item, "pixels"):
            work.best.append((r.n_holes, r.frame_id, r, evidence_crop(_rgb(item), r)))
            work.best = sorted(work.best, key=lambda b: (-b[0], b[1]))[:keep_crops]
    return work


def finish_tree(pipe, tree, work: TreeWork, stored: Sequence[FrameResult], store=None, run_key: str = "",
                keep_crops: int = 2) -> TreeDone:
    """A tree's processed and stored frame results pooled into its diagnosis (stored before it
    is returned), with its evidence crops (stored frames' crops read again from disk)."""
    results = sorted([*work.results, *stored], key=lambda r: (r.capture_time_s, r.frame_id))
    diag = pipe.diagnose(tree.tree_id, results)
    if store is not None:
        store.record_diagnosis(diag, run_key)
    crops: list[tuple[FrameResult, np.ndarray]] = []
    if keep_crops:
        crops = [(b[2], b[3]) for b in work.best]
        if len(crops) < keep_crops:
            have = {c[0].frame_id for c in crops}
            crops += _crops_from_disk(tree, [r for r in results if r.usable and r.frame_id not in have],
                                      keep_crops - len(crops))
    return TreeDone(diag, results, crops, len(work.results), len(stored))


def stored_results(store, run_key: str, fresh: bool = False) -> dict[str, list[FrameResult]]:
    """The frame results already stored under ``run_key``, by tree (none with ``fresh``)."""
    out: dict[str, list[FrameResult]] = {}
    if store is not None and not fresh:
        for r in store.frames(run_key=run_key):
            out.setdefault(r.tree_id, []).append(r)
    return out


def add_tree(run: CampaignRun, done: TreeDone) -> None:
    d = done.diagnosis
    run.diagnoses.append(d)
    run.frames[d.tree_id] = done.results
    run.crops[d.tree_id] = done.crops
    run.processed += done.processed
    run.resumed += done.resumed


def diagnose_campaign(pipe, campaign, store=None, run_key: str = "", fresh: bool = False,
                      on_frame: Callable[[str], None] | None = None, keep_crops: int = 2) -> CampaignRun:
    """Run every tree of ``campaign`` through ``pipe`` in this process; store each frame result
    before moving on (a killed run resumes frame by frame)."""
    run = CampaignRun(run_key, missing={t: MISSING_REASON for t in campaign.missing})
    t0 = time.monotonic()
    stored = stored_results(store, run_key, fresh)
    if store is not None:
        store.ensure_table(FRAME_FILES_SQL)

    def keep(r: FrameResult, path: str) -> None:
        if store is not None:
            store.record_frame(run_key, r)
            record_frame_files(store, run_key, r.tree_id, [(r.frame_id, path)])
        if on_frame:
            on_frame(f"{r.tree_id}/{r.frame_id}")

    for tree in campaign.trees:
        old = stored.get(tree.tree_id, [])
        work = process_tree(pipe, tree, {r.frame_id for r in old}, keep_crops, keep)
        if on_frame:
            for r in old:
                on_frame(f"{r.tree_id}/{r.frame_id} (stored)")
        done = finish_tree(pipe, tree, work, old, store, run_key, keep_crops)
        add_tree(run, done)
        if not keep_crops:
            run.crops.pop(tree.tree_id, None)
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


def campaign_labels(roots: Sequence[Path]) -> list[str]:
    """How the report names each campaign's trees when there are several: the folder's name, or
    its whole path where two campaigns share a name."""
    names = [r.resolve().name for r in roots]
    return [n if names.count(n) == 1 else str(r.resolve()) for n, r in zip(names, roots)]


def merge_runs(runs: Sequence[CampaignRun], labels: Sequence[str]) -> CampaignRun:
    """One CampaignRun of several campaigns, each tree named ``label/tree_id`` (a single run is
    returned as it is)."""
    import dataclasses

    if len(runs) == 1:
        return runs[0]
    out = CampaignRun("; ".join(r.run_key for r in runs))
    for run, label in zip(runs, labels):
        for d in run.diagnoses:
            name = f"{label}/{d.tree_id}"
            out.diagnoses.append(dataclasses.replace(d, tree_id=name))
            out.frames[name] = [dataclasses.replace(r, tree_id=name) for r in run.frames[d.tree_id]]
            if d.tree_id in run.crops:
                out.crops[name] = run.crops[d.tree_id]
        out.missing.update({f"{label}/{t}": why for t, why in run.missing.items()})
        out.processed += run.processed
        out.resumed += run.resumed
    return out


def run(args) -> int:
    from offline.reanalysis import diagnose_campaigns
    from offline.report import format_table
    from runtime.config import load_config
    from runtime.edges.frames import open_campaign
    from runtime.edges.store import Store
    from runtime.intrinsics import load_calibration
    from runtime.pipeline import Pipeline

    roots = args.campaign if isinstance(args.campaign, list) else [args.campaign]
    jobs, engine = getattr(args, "jobs", 1), getattr(args, "engine", "local")
    cfg = load_config(args.config)
    camera = load_calibration(cfg.intrinsics)
    campaigns = [open_campaign(c, cfg.frames, default_pixel_format=camera.pixel_format) for c in roots]
    out = Path(args.out)
    store_path = Path(args.store) if args.store else (cfg.store.path or out / "barkscan.sqlite")
    Store.open(store_path, cfg.store.busy_timeout_s).close()  # a bad store fails before the models load
    pipe = Pipeline.from_config(cfg, args.detector)
    keys = [run_key_for(c.root, cfg, pipe.detector_name) for c in campaigns]
    total = sum(len(t.files()) for c in campaigns for t in c.trees)
    progress = Progress(total, {"auto": None, "always": True, "never": False}[args.progress])
    t0 = time.monotonic()
    with Store.open(store_path, cfg.store.busy_timeout_s) as store:
        if engine == "local" and jobs == 1:
            runs = [diagnose_campaign(pipe.with_camera(c.calibration), c, store, k, fresh=args.fresh,
                                      on_frame=progress.step) for c, k in zip(campaigns, keys)]
        else:
            runs = diagnose_campaigns(pipe, campaigns, keys, store, fresh=args.fresh,
                                      engine="ray" if engine == "ray" else "pool", jobs=jobs,
                                      on_frames=progress.step, ray_address=getattr(args, "ray_address", None))
    progress.close()
    result = merge_runs(runs, campaign_labels([c.root for c in campaigns]))
    result.seconds = time.monotonic() - t0
    meta = {"campaign": ", ".join(str(c.root) for c in campaigns), "config": cfg.source_file,
            "detector": pipe.detector_name, "classifier": pipe.classifier.name, "store": str(store_path),
            "run key": result.run_key, "frames processed": result.processed,
            "frames resumed from store": result.resumed, "seconds": f"{result.seconds:.1f}",
            "engine": "in process" if engine == "local" and jobs == 1 else
            (f"ray ({jobs} CPUs)" if engine == "ray" else f"process pool of {jobs}")}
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
