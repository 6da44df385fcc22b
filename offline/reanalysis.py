"""Re-analysis at scale: the engines behind ``barkscan diagnose --jobs N`` and ``--engine ray``.

The unit of work is one tree (``offline.diagnose.process_tree``): its frames not yet in the store
go through a pipeline, and the new frame results come back to this process, which stores them,
pools them with the tree's stored ones into its diagnosis (``finish_tree``) and stores that, tree by
tree as they finish. So a killed run resumes from the store (the trees finished before the kill
are not processed again; the store's natural keys make a rerun idempotent), and the report is
assembled in campaign order, trees in each campaign's order, whatever order the workers finished
in: the same trees.csv and frames.csv (timings aside) as the serial run.

* ``pool``: a process pool (``spawn``: no fork of a process holding ONNX Runtime threads) of N
  workers, each loading the pipeline once, with ONNX Runtime intra-op and MSER threads set to
  cores / N so that the workers share the cores instead of fighting over them.
* ``ray``: one Ray task per tree (1 CPU, 1 thread each). Each Ray worker process loads the
  pipeline once (a per-process cache keyed by config and detector) and reuses it for every task it
  runs. The config travels with the tasks; the image files, model files and calibration files must
  be readable under the same paths on every node (a shared file system), and barkscan installed
  there. The cluster: ``--ray-address`` or ``RAY_ADDRESS``; without either, a local instance with
  ``--jobs`` CPUs (all cores when 1). A caller that already called ``ray.init`` keeps its instance.
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import os
import pickle
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from offline.diagnose import (
    FRAME_FILES_SQL,
    MISSING_REASON,
    CampaignRun,
    TreeDone,
    TreeWork,
    add_tree,
    finish_tree,
    process_tree,
    record_frame_files,
    stored_results,
)
from runtime.errors import BarkscanError

log = logging.getLogger(__name__)

ENGINES = ("serial", "pool", "ray")


@dataclass(frozen=True)
class TreeTask:
    """One tree to process: where it sits in the run (campaign, tree), its frame source, the
    campaign's camera (None: the config's) and the frame ids already stored."""

    campaign_index: int
    tree_index: int
    tree: Any  # runtime.edges.frames.FolderSource (picklable: paths and the frames config)
    calibration: Any  # runtime.intrinsics.CameraCalibration | None
    skip: frozenset[str]
    keep_crops: int


def cores() -> int:
    """CPUs this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def worker_config(cfg, threads: int):
    """``cfg`` with ONNX Runtime (segmentation, YOLOv7) and MSER threads set to ``threads``.
    Frame results do not depend on them; the run key is computed from the caller's config."""
    holes = dataclasses.replace(cfg.holes, yolov7=dataclasses.replace(cfg.holes.yolov7, threads=threads),
                                mser=dataclasses.replace(cfg.holes.mser, threads=min(threads, 16)))
    return dataclasses.replace(cfg, segmentation=dataclasses.replace(cfg.segmentation, threads=threads), holes=holes)


# ----------------------------------------------------------------------------- workers
_PIPES: dict[str, Any] = {}  # per worker process: the pipeline of each (config, detector, threads)


def _pipeline(cfg, detector: str, threads: int):
    """This process's pipeline for (cfg, detector, threads), loaded on first use only."""
    from runtime.pipeline import Pipeline

    key = hashlib.sha256(pickle.dumps((cfg, detector, threads))).hexdigest()
    if key not in _PIPES:
        _PIPES.clear()  # one pipeline per worker: a new config replaces the old one
        _PIPES[key] = Pipeline.from_config(worker_config(cfg, threads), detector)
        log.debug("worker %d: pipeline loaded (%s, %d threads)", os.getpid(), detector, threads)
    return _PIPES[key]


def _init_pool_worker(cfg, detector: str, threads: int) -> None:
    _pipeline(cfg, detector, threads)


def _pool_task(task: TreeTask) -> tuple[int, int, TreeWork]:
    pipe = next(iter(_PIPES.values())).with_camera(task.calibration)
    return task.campaign_index, task.tree_index, process_tree(pipe, task.tree, task.skip, task.keep_crops)


def _ray_task(cfg, detector: str, threads: int, task: TreeTask) -> tuple[int, int, TreeWork]:
    pipe = _pipeline(cfg, detector, threads).with_camera(task.calibration)
    return task.campaign_index, task.tree_index, process_tree(pipe, task.tree, task.skip, task.keep_crops)


# ----------------------------------------------------------------------------- engines
def _serial(pipe, tasks: Sequence[TreeTask]) -> Iterator[tuple[int, int, TreeWork]]:
    for t in tasks:
        yield t.campaign_index, t.tree_index, process_tree(pipe.with_camera(t.calibration), t.tree, t.skip,
                                                           t.keep_crops)


def _pool(cfg, detector: str, tasks: Sequence[TreeTask], jobs: int) -> Iterator[tuple[int, int, TreeWork]]:
    import concurrent.futures as cf
    import multiprocessing

    threads = max(1, cores() // jobs)
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(jobs, mp_context=ctx, initializer=_init_pool_worker,
                                initargs=(cfg, detector, threads)) as ex:
        futures = [ex.submit(_pool_task, t) for t in tasks]
        try:
            for f in cf.as_completed(futures):
                yield f.result()
        except cf.process.BrokenProcessPool as err:
            raise BarkscanError(f"a diagnose worker process died ({err}); rerun to resume from the store") from err
        finally:
            for f in futures:
                f.cancel()


def ray_available() -> bool:
    try:
        import ray  # noqa: F401
    except ImportError:
        return False
    return True


def _ray(cfg, detector: str, tasks: Sequence[TreeTask], jobs: int,
         address: str | None) -> Iterator[tuple[int, int, TreeWork]]:
    try:
        import ray
    except ImportError:
        raise BarkscanError("--engine ray needs Ray: pip install 'barkscan[ray]' (or pip install 'ray[default]')") \
            from None
    if not ray.is_initialized():
        address = address or os.environ.get("RAY_ADDRESS") or None
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": True}
        if address is None and jobs > 1:
            kwargs["num_cpus"] = jobs  # a local instance of that size; a cluster has its own
        try:
            ray.init(address=address, **kwargs)
        except (ConnectionError, RuntimeError, ValueError) as err:
            raise BarkscanError(f"cannot start or reach Ray at {address or 'a local instance'}: {err}") from err
    remote = ray.remote(num_cpus=1)(_ray_task)
    cfg_ref = ray.put(cfg)
    pending = [remote.remote(cfg_ref, detector, 1, t) for t in tasks]
    try:
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)


# ----------------------------------------------------------------------------- the run
def _frame_ids(tree) -> set[str]:
    """The frame ids ``tree.items()`` yields (an image's stem, another file's name)."""
    from runtime.edges.frames import IMAGE_SUFFIXES

    return {p.stem if p.suffix.lower() in IMAGE_SUFFIXES else p.name for p in tree.files() if not p.is_dir()}


def diagnose_campaigns(pipe, campaigns: Sequence, run_keys: Sequence[str], store=None, fresh: bool = False,
                       engine: str = "serial", jobs: int = 1, keep_crops: int = 2,
                       on_frames: Callable[[str, int], None] | None = None,
                       ray_address: str | None = None) -> list[CampaignRun]:
    """Every tree of every campaign through ``engine``; one CampaignRun per campaign, in order.

    ``pipe`` is the caller's pipeline (its config, detector, classifier; it processes the frames
    itself only with ``serial``). Each tree's new frame results, file paths and diagnosis are
    stored as the tree finishes. ``on_frames(label, n)`` counts frames done (stored ones first)."""
    if engine not in ENGINES:
        raise BarkscanError(f"engine {engine!r}: allowed: {', '.join(ENGINES)}")
    import time

    t0 = time.monotonic()
    runs = [CampaignRun(k, missing={t: MISSING_REASON for t in c.missing}) for c, k in zip(campaigns, run_keys)]
    stored = [stored_results(store, k, fresh) for k in run_keys]
    if store is not None:
        store.ensure_table(FRAME_FILES_SQL)
    done: dict[tuple[int, int], TreeDone] = {}
    tasks = []
    for ci, c in enumerate(campaigns):
        for ti, tree in enumerate(c.trees):
            old = stored[ci].get(tree.tree_id, [])
            if on_frames and old:
                on_frames(f"{tree.tree_id} (stored)", len(old))
            have = {r.frame_id for r in old}
            if _frame_ids(tree) - have or not old:
                tasks.append(TreeTask(ci, ti, tree, c.calibration, frozenset(have), keep_crops))
            else:  # nothing new: finish it here, no task
                p = pipe.with_camera(c.calibration)
                done[ci, ti] = finish_tree(p, tree, TreeWork(tree.tree_id), old, store, run_keys[ci], keep_crops)
    cfg, detector = pipe.cfg, pipe.detector_name
    if engine == "serial" or not tasks:
        results = _serial(pipe, tasks)
    elif engine == "pool":
        results = _pool(cfg, detector, tasks, jobs)
    else:
        results = _ray(cfg, detector, tasks, jobs, ray_address)
    for ci, ti, work in results:
        tree, key = campaigns[ci].trees[ti], run_keys[ci]
        if store is not None:
            for r in work.results:
                store.record_frame(key, r)
            record_frame_files(store, key, tree.tree_id, work.files)
        p = pipe.with_camera(campaigns[ci].calibration)
        done[ci, ti] = finish_tree(p, tree, work, stored[ci].get(tree.tree_id, []), store, key, keep_crops)
        if on_frames and work.results:
            on_frames(f"{tree.tree_id}", len(work.results))
    for (ci, _ti), d in sorted(done.items()):
        add_tree(runs[ci], d)
        if not keep_crops:
            runs[ci].crops.pop(d.diagnosis.tree_id, None)
    seconds = time.monotonic() - t0
    for run in runs:
        run.seconds = seconds
    return runs
