"""Evidence kept onboard: per tree a few trunk crops and every counted hole's patch, within a disk budget.

Files, under the evidence folder (``evidence.dir``; null = ``<folder of the store file>/evidence``)::

    <run_key>/<tree_id>/<frame_id>-trunk.jpg     the trunk's box of a usable frame, at most
                                                 ``trunk_crop_max_side_px`` on its longer side
    <run_key>/<tree_id>/<frame_id>-hole<idx>.png ``hole_patch_px`` square around counted hole ``idx``
                                                 (its index in the frame's stored holes), full resolution
    <run_key>/<tree_id>/<frame_id>-frame.jpg     the whole frame, only with ``full_frames: true``

Each file is one row of table ``evidence`` in the store's SQLite file (path relative to the
evidence folder, its size; for a hole its centre, radius and score in frame pixels; for a trunk
crop ``x_px``/``y_px`` is the crop's top-left corner in frame pixels, the crop being the frame's
``trunk_bbox_xyxy``). Trunk crops are spread over the tree's frames when the number of images per
tree is known (the k-th of n crops from the first usable frame at or after k/n of them), else
they are its first n usable frames.

The frame result is stored before any of this (the service calls ``record`` after
``store.record_frame`` and after the frame's reports): evidence never loses or delays a result.
It stops, for as long as the service runs (a restart looks again), when the budget would be
exceeded, when the disk would keep less free space than ``DISK_RESERVE_BYTES`` (32 MiB, left for
the store's rows) after the next file (or a write fails with ENOSPC / EDQUOT), or on any other
write error; diagnosing goes on. The stop is reported once, through ``report`` (the service
sends it as STATUSTEXT) and in the log. ``record`` never raises.
"""

from __future__ import annotations

import contextlib
import dataclasses
import errno
import logging
import math
import os
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import cv2
import numpy as np

from runtime.errors import StoreError

if TYPE_CHECKING:
    from runtime.edges.store import Store
    from runtime.records import Frame, FrameResult, Holes

log = logging.getLogger(__name__)

EvidenceKind = Literal["trunk", "hole", "frame"]
MB = 1_000_000  # budget_mb is in decimal megabytes, as disks are sold
JPEG_QUALITY = 90
DISK_FULL = (errno.ENOSPC, errno.EDQUOT)
DISK_RESERVE_BYTES = 32 * 1024 * 1024  # evidence leaves this free: the store's rows (a few kB a frame) come first
FREE_RECHECK_BYTES = 8 * 1024 * 1024  # within this of full, free space is asked of the disk before every file

SCHEMA = """CREATE TABLE IF NOT EXISTS evidence (
    run_key TEXT NOT NULL, tree_id TEXT NOT NULL, frame_id TEXT NOT NULL, kind TEXT NOT NULL,
    idx INTEGER NOT NULL, path TEXT NOT NULL, bytes INTEGER NOT NULL,
    x_px REAL, y_px REAL, radius_px REAL, score REAL,
    PRIMARY KEY (run_key, tree_id, frame_id, kind, idx))"""
_COLS = ("run_key", "tree_id", "frame_id", "kind", "idx", "path", "bytes", "x_px", "y_px", "radius_px", "score")
_UPSERT = (f"INSERT INTO evidence ({', '.join(_COLS)}) VALUES ({', '.join('?' * len(_COLS))}) "
           "ON CONFLICT (run_key, tree_id, frame_id, kind, idx) DO UPDATE SET "
           + ", ".join(f"{c}=excluded.{c}" for c in _COLS[5:]))


@dataclass(frozen=True)
class EvidenceConfig:
    enabled: bool = True
    budget_mb: float = field(default=200.0, metadata={"min": 0.0, "max": 1e7})  # 0 = no evidence
    trunk_crops_per_tree: int = field(default=3, metadata={"min": 0, "max": 1000})
    trunk_crop_max_side_px: int = field(default=640, metadata={"min": 16, "max": 16384})
    hole_patch_px: int = field(default=64, metadata={"min": 4, "max": 4096})
    full_frames: bool = False  # also the whole frame (JPEG, full resolution): ~1-3 MB each at 5 MP
    dir: Path | None = None  # null = <folder of the store file>/evidence


@dataclass(frozen=True)
class EvidenceRecord:
    """One evidence file: ``path`` absolute; pixel values in the frame's full-resolution pixels."""

    run_key: str
    tree_id: str
    frame_id: str
    kind: EvidenceKind
    idx: int
    path: Path
    bytes: int
    x_px: float | None = None
    y_px: float | None = None
    radius_px: float | None = None
    score: float | None = None


# ---------------------------------------------------------------------------------------- pure helpers
def crop_slots(total: int, n: int) -> tuple[int, ...]:
    """For each of ``n`` trunk crops, the first frame index (0-based, within the tree) it may come
    from: spread evenly over ``total`` frames when that is known (> 0), else all 0 (the first n
    usable frames)."""
    if n <= 0:
        return ()
    if total <= 0:
        return (0,) * n
    return tuple(k * total // n for k in range(n))


def wants_trunk_crop(index: int, kept: int, n: int, total: int) -> bool:
    """Whether the usable frame at ``index`` of its tree gets a trunk crop, ``kept`` crops being
    kept already (at most one per frame, so a slot whose frame was unusable moves to the next)."""
    slots = crop_slots(total, n)
    return kept < len(slots) and index >= slots[kept]


def patch_box(x_px: float, y_px: float, size_px: int, width_px: int, height_px: int) -> tuple[int, int, int, int]:
    """The ``size_px`` square (x0, y0, x1, y1; x1/y1 exclusive) centred on the hole, shifted to lie
    inside a ``width_px`` x ``height_px`` frame (clipped only when the frame is smaller)."""
    def span(c: float, size: int, limit: int) -> tuple[int, int]:
        size = min(size, limit)
        c = min(max(c, 0.0), float(limit)) if math.isfinite(c) else limit / 2
        lo = int(math.floor(c - size / 2 + 0.5))
        lo = min(max(lo, 0), limit - size)
        return lo, lo + size

    x0, x1 = span(x_px, size_px, width_px)
    y0, y1 = span(y_px, size_px, height_px)
    return x0, y0, x1, y1


def scaled_size(width_px: int, height_px: int, max_side_px: int) -> tuple[int, int]:
    """(width, height) shrunk to at most ``max_side_px`` on the longer side, aspect kept; never enlarged."""
    s = min(1.0, max_side_px / max(width_px, height_px, 1))
    return max(1, round(width_px * s)), max(1, round(height_px * s))


def counted_hole_indices(holes: Holes, min_hole_score: float = 0.0) -> list[int]:
    """Indices of the holes that count as evidence (score >= the classifier's ``min_hole_score``)."""
    if min_hole_score <= 0.0:
        return list(range(len(holes)))
    return [int(i) for i in np.flatnonzero(holes.score >= min_hole_score)]


def region_rgb(pixels: np.ndarray, pixel_format: str, box: tuple[int, int, int, int]) -> np.ndarray:
    """RGB of ``box`` (x0, y0, x1, y1) of a frame, demosaicing only that region (plus a 2-pixel
    margin, starting on even rows and columns so the Bayer pattern is the frame's)."""
    from runtime.stages.debayer import to_rgb

    h, w = pixels.shape[:2]
    x0, y0, x1, y1 = box
    if pixel_format == "RGB8":
        return np.ascontiguousarray(pixels[y0:y1, x0:x1])
    ex0, ey0 = max(0, x0 - 2) & ~1, max(0, y0 - 2) & ~1
    ex1, ey1 = min(w, x1 + 2), min(h, y1 + 2)
    rgb = to_rgb(np.ascontiguousarray(pixels[ey0:ey1, ex0:ex1]), pixel_format)
    return np.ascontiguousarray(rgb[y0 - ey0:y1 - ey0, x0 - ex0:x1 - ex0])


def evidence_folder(store_path: str | os.PathLike, configured: Path | None = None) -> Path:
    """The evidence folder: ``configured``, else ``<folder of the store file>/evidence``."""
    return Path(configured) if configured is not None else Path(store_path).resolve().parent / "evidence"


def relative_path(run_key: str, tree_id: str, frame_id: str, kind: EvidenceKind, idx: int) -> Path:
    """Where a file goes under the evidence folder (names made safe for a file system)."""
    name = {"trunk": "trunk.jpg", "hole": f"hole{idx}.png", "frame": "frame.jpg"}[kind]
    return Path(_safe(run_key)) / _safe(tree_id) / f"{_safe(frame_id)}-{name}"


def _safe(part: str) -> str:
    out = "".join(c if c.isalnum() or c in "-_.+" else "_" for c in part).strip(".")
    return out or "_"


def _encode(img_rgb: np.ndarray, kind: EvidenceKind) -> bytes:
    bgr = cv2.cvtColor(img_rgb, cv2.COLOR_RGB2BGR)
    if kind == "hole":
        ok, buf = cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 6])
    else:
        ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    if not ok:
        raise OSError(f"cannot encode a {kind} image of {img_rgb.shape}")
    return buf.tobytes()


# ---------------------------------------------------------------------------------------- reading back
def read_evidence(store: Store, run_key: str | None = None, evidence_dir: Path | None = None) -> list[EvidenceRecord]:
    """The stored evidence rows (all runs, or ``run_key``'s), paths made absolute against
    ``evidence_dir`` (default: ``<folder of the store file>/evidence``); [] when the store has no
    evidence table. Files are not checked here: a reader says which are missing."""
    root = evidence_folder(store.path, evidence_dir)
    sql = f"SELECT {', '.join(_COLS)} FROM evidence"
    args: list[object] = []
    if run_key is not None:
        sql += " WHERE run_key = ?"
        args.append(run_key)
    sql += " ORDER BY run_key, tree_id, frame_id, kind DESC, idx"  # per frame: trunk, hole..., frame
    with store.lock:
        has = store.connection.execute(
            "SELECT 1 FROM sqlite_master WHERE type='table' AND name='evidence'").fetchone()
        if not has:
            return []
        rows = store._query(sql, args)
    out = []
    for row in rows:
        d = dict(zip(_COLS, row))
        if d["kind"] not in ("trunk", "hole", "frame"):
            raise StoreError(f"{store.path}: evidence row {d['run_key']}/{d['tree_id']}/{d['frame_id']} has "
                             f"unknown kind {d['kind']!r}")
        rel = Path(d["path"])
        if rel.is_absolute() or ".." in rel.parts or not rel.parts:
            raise StoreError(f"{store.path}: evidence row {d['run_key']}/{d['tree_id']}/{d['frame_id']} names "
                             f"{d['path']!r}, not a file inside the evidence folder")
        d["path"] = root / rel
        out.append(EvidenceRecord(**d))
    return out


# ---------------------------------------------------------------------------------------- the writer
@dataclass
class _Tree:
    crops: int = 0  # trunk crops kept for this tree


class EvidenceWriter:
    """Writes a frame's evidence after its result is stored; stops (once, reported) at the budget,
    a full disk or a write error. ``report(text)`` gets the one short notice (STATUSTEXT-sized)."""

    def __init__(self, cfg: EvidenceConfig, store: Store, min_hole_score: float = 0.0,
                 report: Callable[[str], None] | None = None, reserve_bytes: int = DISK_RESERVE_BYTES) -> None:
        self.cfg, self.store = cfg, store
        self.min_hole_score = float(min_hole_score or 0.0)
        self.report = report
        self.reserve_bytes = reserve_bytes  # free space left for the store (by default on the same disk)
        self.dir = evidence_folder(store.path, cfg.dir)
        self.budget_bytes = int(cfg.budget_mb * MB)
        self.stopped: str | None = None  # why evidence stopped (None: still writing)
        self.written = 0  # files written by this writer
        self._trees: dict[tuple[str, str], _Tree] = {}  # by (run_key, tree_id)
        self._dirs: set[Path] = set()  # tree folders made
        self._free: int | None = None  # free bytes on the evidence disk, as last asked (less what was written since)
        self.enabled = cfg.enabled and self.budget_bytes > 0
        self.used_bytes = 0
        self._budget_stop = False  # stopped by the budget (a larger one lets evidence go on)
        if not self.enabled:
            log.info("evidence: off (%s)", "evidence.enabled false" if not cfg.enabled else "evidence.budget_mb 0")
            return
        store.ensure_table(SCHEMA)
        with store.lock:
            self.used_bytes = int(store.connection.execute("SELECT COALESCE(SUM(bytes), 0) FROM evidence")
                                  .fetchone()[0])
        log.info("evidence: %s, %.1f of %g MB used", self.dir, self.used_bytes / MB, cfg.budget_mb)
        if self.used_bytes >= self.budget_bytes:
            self._stop(f"budget {cfg.budget_mb:g} MB already used ({self.used_bytes} bytes stored)",
                       f"evidence stopped ({cfg.budget_mb:g} MB budget), diagnosing on", budget=True)

    @property
    def active(self) -> bool:
        return self.enabled and self.stopped is None

    def set_budget(self, budget_mb: float) -> None:
        """A new budget while running (e.g. a ground station's PARAM_SET): evidence stopped at the
        old budget goes on if the new one leaves room (a later stop is reported again); 0 stops it."""
        self.cfg = dataclasses.replace(self.cfg, budget_mb=float(budget_mb))
        self.budget_bytes = int(self.cfg.budget_mb * MB)
        if self._budget_stop and self.used_bytes < self.budget_bytes:
            log.info("evidence: budget now %g MB, %d bytes used: writing again", budget_mb, self.used_bytes)
            self.stopped, self._budget_stop = None, False
        if self.enabled and self.budget_bytes <= 0:
            self._stop("budget set to 0", "evidence stopped (budget 0), diagnosing on")
        elif not self.enabled and self.cfg.enabled and self.budget_bytes > 0:
            self.store.ensure_table(SCHEMA)
            self.enabled = True

    def record(self, run_key: str, frame: Frame, result: FrameResult, index: int, total: int = 0) -> int:
        """Evidence of one frame result stored under ``run_key`` (``frame`` the pixels it was made
        from, at full resolution): ``index`` its position among its tree's frames,
        ``total`` the images per tree when known (0: not known). Returns the files written; never
        raises (a failure stops evidence, reported once)."""
        if not self.active:
            return 0
        self._free = None  # asked again once per frame (another writer, the store, may use the disk too)
        try:
            return self._record(run_key, frame, result, index, total)
        except Exception as err:  # evidence must never stop diagnosing; the cause goes to the log
            log.exception("evidence: failed on frame %s/%s", result.tree_id, result.frame_id)
            self._stop(f"{type(err).__name__}: {err}", "evidence stopped (error), diagnosing on")
            return 0

    def _record(self, run_key: str, frame: Frame, result: FrameResult, index: int, total: int) -> int:
        cfg = self.cfg
        tree = self._tree(run_key, result.tree_id)
        Where = tuple[float | None, float | None, float | None, float | None]  # x, y, radius, score
        items: list[tuple[EvidenceKind, int, tuple[int, int, int, int], Where, int | None]] = []
        if result.usable and result.trunk_bbox_xyxy is not None and \
                wants_trunk_crop(index, tree.crops, cfg.trunk_crops_per_tree, total):
            x0, y0, x1, y1 = result.trunk_bbox_xyxy
            items.append(("trunk", 0, (x0, y0, x1, y1), (float(x0), float(y0), None, None),
                          cfg.trunk_crop_max_side_px))
        if result.usable:
            h, w = frame.height_px, frame.width_px
            for i in counted_hole_indices(result.holes, self.min_hole_score):
                hx, hy = (float(v) for v in result.holes.xy_px[i])
                items.append(("hole", i, patch_box(hx, hy, cfg.hole_patch_px, w, h),
                              (hx, hy, float(result.holes.radius_px[i]), float(result.holes.score[i])), None))
        if cfg.full_frames:
            items.append(("frame", 0, (0, 0, frame.width_px, frame.height_px), (None, None, None, None), None))
        rows = []
        for kind, idx, want, (x, y, r, s), max_side in items:
            box = _clip(want, frame.width_px, frame.height_px)
            if box is None:
                continue
            img = region_rgb(frame.pixels, frame.pixel_format, box)
            if max_side is not None:
                size = scaled_size(img.shape[1], img.shape[0], max_side)
                if size != (img.shape[1], img.shape[0]):
                    img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
            data = _encode(img, kind)
            rel = relative_path(run_key, result.tree_id, result.frame_id, kind, idx)
            if not self._write(rel, data):
                break
            rows.append((run_key, result.tree_id, result.frame_id, kind, idx, str(rel), len(data), x, y, r, s))
            if kind == "trunk":
                tree.crops += 1
        if rows:
            try:
                with self.store.transaction() as c:
                    c.executemany(_UPSERT, rows)
            except StoreError as err:
                self._stop(f"the evidence rows could not be stored ({err})", "evidence stopped (store), diagnosing on")
        return len(rows)

    def _tree(self, run_key: str, tree_id: str) -> _Tree:
        """A run's count of trunk crops for a tree, read from the table once (a resumed tree)."""
        tree = self._trees.get((run_key, tree_id))
        if tree is None:
            with self.store.lock:
                n = self.store.connection.execute(
                    "SELECT COUNT(*) FROM evidence WHERE run_key=? AND tree_id=? AND kind='trunk'",
                    (run_key, tree_id)).fetchone()[0]
            tree = self._trees[(run_key, tree_id)] = _Tree(int(n))
        return tree

    def _write(self, rel: Path, data: bytes) -> bool:
        """Write one file if the budget and the disk allow; False (and evidence stopped) if not."""
        budget = self.cfg.budget_mb
        if self.used_bytes + len(data) > self.budget_bytes:
            self._stop(f"budget {budget:g} MB reached ({self.used_bytes} bytes stored, next file {len(data)} bytes)",
                       f"evidence stopped ({budget:g} MB budget), diagnosing on", budget=True)
            return False
        path = self.dir / rel
        tmp = path.with_name(path.name + ".part")
        need = len(data) + self.reserve_bytes
        try:
            if path.parent not in self._dirs:
                path.parent.mkdir(parents=True, exist_ok=True)
                self._dirs.add(path.parent)
            if self._free is None or self._free < need + FREE_RECHECK_BYTES:  # near full: ask the disk each file
                self._free = shutil.disk_usage(path.parent).free
            if self._free < need:
                self._stop(f"disk full at {self.dir}: {self._free} bytes free, next file {len(data)} bytes",
                           "evidence stopped (disk full), diagnosing on")
                return False
            with open(tmp, "wb") as fh:
                fh.write(data)
            os.replace(tmp, path)
            self._free -= -(-len(data) // 4096) * 4096  # what the file takes, in 4 KiB blocks
        except OSError as err:
            with contextlib.suppress(OSError):
                tmp.unlink(missing_ok=True)
            if err.errno in DISK_FULL:
                self._stop(f"disk full at {self.dir} ({err.strerror})", "evidence stopped (disk full), diagnosing on")
            else:
                self._stop(f"cannot write {path} ({err})", "evidence stopped (write error), diagnosing on")
            return False
        self.used_bytes += len(data)
        self.written += 1
        return True

    def _stop(self, why: str, notice: str, budget: bool = False) -> None:
        if self.stopped is not None:
            return
        self.stopped, self._budget_stop = why, budget
        log.warning("evidence stopped: %s; diagnosing goes on", why)
        if self.report is not None:
            try:
                self.report(notice)
            except Exception:  # the link may be down; the log has it
                log.exception("evidence: the stop notice could not be sent")


def _clip(box: tuple[int, int, int, int], width_px: int, height_px: int) -> tuple[int, int, int, int] | None:
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(width_px, box[2]), min(height_px, box[3])
    return (x0, y0, x1, y1) if x1 > x0 and y1 > y0 else None


def records_by_tree(records: Sequence[EvidenceRecord]) -> dict[tuple[str, str], list[EvidenceRecord]]:
    """Evidence grouped by (run_key, tree_id), in ``read_evidence``'s order."""
    out: dict[tuple[str, str], list[EvidenceRecord]] = {}
    for r in records:
        out.setdefault((r.run_key, r.tree_id), []).append(r)
    return out


__all__ = ["EvidenceConfig", "EvidenceRecord", "EvidenceWriter", "SCHEMA", "counted_hole_indices", "crop_slots",
           "evidence_folder", "patch_box", "read_evidence", "records_by_tree", "region_rgb", "scaled_size",
           "wants_trunk_crop"]
