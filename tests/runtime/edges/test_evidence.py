"""Evidence onboard: the pure helpers on arrays, the writer with real files and a real SQLite store,
its budget and a full disk (a real small tmpfs, when this process may mount one)."""

from __future__ import annotations

import logging
import os
import subprocess
from collections.abc import Iterator
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from runtime.edges.evidence import (
    EvidenceConfig,
    EvidenceWriter,
    counted_hole_indices,
    crop_slots,
    patch_box,
    read_evidence,
    region_rgb,
    scaled_size,
    wants_trunk_crop,
)
from runtime.edges.store import Store
from runtime.errors import ConfigError, StoreError
from runtime.records import Frame, FrameResult, Holes, TreeDiagnosis
from runtime.stages.debayer import mosaic, to_rgb
from tests.support.pipeline import trunk_frame

# ------------------------------------------------------------------------------------------ pure helpers


def test_crop_slots_spread_over_known_total_else_first_frames():
    assert crop_slots(12, 3) == (0, 4, 8)
    assert crop_slots(0, 3) == (0, 0, 0)
    assert crop_slots(2, 3) == (0, 0, 1)
    assert crop_slots(5, 0) == ()


@given(st.lists(st.booleans(), min_size=0, max_size=40), st.integers(0, 6), st.integers(0, 40))
def test_trunk_crops_at_most_n_one_per_frame_and_spread(usable, n, total):
    kept: list[int] = []
    for i, ok in enumerate(usable):
        if ok and wants_trunk_crop(i, len(kept), n, total):
            kept.append(i)
    assert len(kept) <= n and kept == sorted(set(kept))
    slots = crop_slots(total, n)
    for k, i in enumerate(kept):
        assert i >= slots[k]  # never before its share of the tree
    if all(usable) and total == len(usable) and total >= n:
        assert kept == list(slots)  # every frame usable: exactly the spread slots
    if all(usable) and total == 0:
        assert kept == list(range(min(n, len(usable))))  # total unknown: the first n


@given(st.floats(-50, 3000, allow_nan=False), st.floats(-50, 3000, allow_nan=False), st.integers(1, 300),
       st.integers(1, 2448), st.integers(1, 2048))
def test_patch_box_is_the_square_inside_the_frame_around_the_hole(x, y, size, w, h):
    x0, y0, x1, y1 = patch_box(x, y, size, w, h)
    assert 0 <= x0 < x1 <= w and 0 <= y0 < y1 <= h
    assert (x1 - x0, y1 - y0) == (min(size, w), min(size, h))
    if 0 <= x < w and 0 <= y < h:  # a hole in the frame lies in its patch
        assert x0 <= x <= x1 and y0 <= y <= y1
        if size < min(w, h) and size / 2 + 1 <= x <= w - size / 2 - 1 and size / 2 + 1 <= y <= h - size / 2 - 1:
            assert abs((x0 + x1) / 2 - x) <= 0.5 and abs((y0 + y1) / 2 - y) <= 0.5  # centred away from edges


@given(st.integers(1, 5000), st.integers(1, 5000), st.integers(16, 2000))
def test_scaled_size_keeps_aspect_within_max_side_never_enlarges(w, h, m):
    sw, sh = scaled_size(w, h, m)
    assert sw <= w and sh <= h
    if max(w, h) <= m:
        assert (sw, sh) == (w, h)
    else:
        s = m / max(w, h)
        assert max(sw, sh) == m and abs(sw - w * s) <= 1 and abs(sh - h * s) <= 1


def test_counted_holes_from_the_classifier_cut():
    holes = Holes.from_circles(np.array([[1, 1, 2], [2, 2, 2], [3, 3, 2]], np.float32), "yolov7",
                               np.array([0.45, 0.7, 0.9], np.float32))
    assert counted_hole_indices(holes, 0.0) == [0, 1, 2]
    assert counted_hole_indices(holes, 0.7) == [1, 2]


@pytest.mark.parametrize("fmt", ["BayerRG8", "BayerGB8", "RGB8"])
@pytest.mark.parametrize("box", [(100, 200, 164, 264), (101, 33, 170, 90), (0, 0, 64, 64), (448, 548, 512, 612)])
def test_region_rgb_is_that_region_of_the_whole_frame_demosaiced(fmt, box):
    rgb, _ = trunk_frame(4, seed=3)
    pixels = rgb if fmt == "RGB8" else mosaic(rgb, fmt)
    whole = to_rgb(pixels, fmt)
    x0, y0, x1, y1 = box
    np.testing.assert_array_equal(region_rgb(pixels, fmt, box), whole[y0:y1, x0:x1])


# ------------------------------------------------------------------------------------------ the writer

def _frame(tree: str, frame_id: str, n_holes: int, seed: int) -> tuple[Frame, FrameResult, np.ndarray]:
    """A 512x612 Bayer frame with ``n_holes`` drawn holes and its result (holes at the truth, scores
    0.45 for the first and 0.9 for the others: only those count with min_hole_score 0.7)."""
    rgb, xy = trunk_frame(n_holes, seed=seed)
    pixels = mosaic(rgb, "BayerRG8")
    frame = Frame(frame_id, tree, pixels, "BayerRG8", float(seed))
    score = np.array([0.45] + [0.9] * (n_holes - 1), np.float32)[:n_holes]
    holes = Holes(xy, np.full(n_holes, 2.0, np.float32), score, "yolov7")
    result = FrameResult(frame_id, tree, float(seed), True, None, 0.6, 256.0, 612.0, 0.2, n_holes, n_holes / 0.2,
                         holes, "yolov7", trunk_bbox_xyxy=(128, 0, 384, 612))
    return frame, result, to_rgb(pixels, "BayerRG8")


def _diag(tree: str) -> TreeDiagnosis:
    return TreeDiagnosis(tree, 1, 1, 3, 0.2, 15.0, 1e-3, 0.5, 0.9, "infested", "poisson-gamma", "yolov7")


def test_writer_keeps_trunk_crops_and_counted_hole_patches_with_rows(tmp_path):
    cfg = EvidenceConfig(trunk_crops_per_tree=2, trunk_crop_max_side_px=200, hole_patch_px=48)
    with Store.open(tmp_path / "s.sqlite") as store:
        writer = EvidenceWriter(cfg, store, min_hole_score=0.7)
        wholes = {}
        for i in range(4):
            frame, result, whole = _frame("3", f"f{i}", 4, seed=i)
            store.record_frame("run", result)
            wholes[f"f{i}"] = (whole, result)
            assert writer.record("run", frame, result, i, total=4) == (1 if i in (0, 2) else 0) + 3
        recs = read_evidence(store, "run")
        assert read_evidence(store, "other") == []
    assert {(r.frame_id, r.kind) for r in recs if r.kind == "trunk"} == {("f0", "trunk"), ("f2", "trunk")}
    holes = [r for r in recs if r.kind == "hole"]
    assert len(holes) == 12 and {r.idx for r in holes} == {1, 2, 3}  # hole 0 scored 0.45: not counted
    assert not any(r.kind == "frame" for r in recs)
    assert all(r.path.is_absolute() and r.path.is_file() and r.path.stat().st_size == r.bytes for r in recs)
    assert recs[0].path.parent == tmp_path / "evidence" / "run" / "3"
    assert writer.used_bytes == sum(r.bytes for r in recs) and writer.stopped is None
    for r in holes:  # the patch is the full-resolution square around the hole, lossless
        whole, result = wholes[r.frame_id]
        assert (r.x_px, r.y_px) == pytest.approx(tuple(result.holes.xy_px[r.idx]))
        x0, y0, x1, y1 = patch_box(r.x_px, r.y_px, 48, 512, 612)
        png = cv2.cvtColor(cv2.imread(str(r.path)), cv2.COLOR_BGR2RGB)
        np.testing.assert_array_equal(png, whole[y0:y1, x0:x1])
        c = png[int(r.y_px) - y0 - 1:int(r.y_px) - y0 + 2, int(r.x_px) - x0 - 1:int(r.x_px) - x0 + 2]
        assert c.mean() < 0.5 * png.mean()  # the dark hole is in the middle of its patch
    for r in recs:
        if r.kind == "trunk":
            jpg = cv2.imread(str(r.path))
            assert max(jpg.shape[:2]) == 200 and jpg.shape[1] == round(256 * 200 / 612)
            assert (r.x_px, r.y_px) == (128.0, 0.0)


def test_full_frames_only_when_asked_and_unusable_frames_give_nothing(tmp_path):
    with Store.open(tmp_path / "s.sqlite") as store:
        writer = EvidenceWriter(EvidenceConfig(full_frames=True, dir=tmp_path / "ev"), store)
        frame, result, whole = _frame("1", "f0", 2, seed=0)
        assert writer.record("run", frame, result, 0) == 1 + 2 + 1
        bad = FrameResult("f1", "1", 1.0, False, "too dark", 0.6, 0.0, 0.0, 0.0, 0, None, Holes.empty(), "yolov7")
        assert writer.record("run", frame.replace(frame_id="f1"), bad, 1) == 1  # the frame alone
        recs = read_evidence(store, evidence_dir=tmp_path / "ev")
    full = [r for r in recs if r.kind == "frame"]
    assert [r.frame_id for r in full] == ["f0", "f1"] and full[0].path == tmp_path / "ev" / "run" / "1" / "f0-frame.jpg"
    assert cv2.imread(str(full[0].path)).shape == whole.shape


def test_resumed_tree_keeps_its_crop_count_and_off_means_nothing(tmp_path):
    cfg = EvidenceConfig(trunk_crops_per_tree=1)
    with Store.open(tmp_path / "s.sqlite") as store:
        frame, result, _ = _frame("1", "f0", 1, seed=0)
        assert EvidenceWriter(cfg, store).record("run", frame, result, 0) == 2
        frame, result, _ = _frame("1", "f1", 1, seed=1)
        assert EvidenceWriter(cfg, store).record("run", frame, result, 1) == 1  # a restart: the crop is kept
        for off in (EvidenceConfig(enabled=False), EvidenceConfig(budget_mb=0)):
            w = EvidenceWriter(off, store)
            assert not w.active and w.record("run", frame, result, 0) == 0 and w.stopped is None
        assert len(read_evidence(store)) == 3


def test_no_evidence_table_reads_as_empty_and_a_bad_row_is_a_clear_error(tmp_path):
    with Store.open(tmp_path / "s.sqlite") as store:
        assert read_evidence(store) == []
        EvidenceWriter(EvidenceConfig(), store)  # creates the table
        for path, kind in (("../../etc/passwd", "hole"), ("/etc/passwd", "hole"), ("r/1/f-x.png", "thumbnail")):
            with store.transaction() as c:
                c.execute("DELETE FROM evidence")
                c.execute("INSERT INTO evidence VALUES ('r', '1', 'f', ?, 0, ?, 10, NULL, NULL, NULL, NULL)",
                          (kind, path))
            with pytest.raises(StoreError, match=r"s\.sqlite: evidence row r/1/f "):
                read_evidence(store)


def test_config_section_is_validated(tmp_path):
    from runtime.config import load_config

    assert load_config(None).evidence == EvidenceConfig()
    f = tmp_path / "c.yml"
    for text, key in (("evidence: {budget_mb: -1}", "evidence.budget_mb"), ("evidence: {hole_patch_px: two}",
                      "evidence.hole_patch_px"), ("evidence: {colour: true}", "evidence.colour")):
        f.write_text(text)
        with pytest.raises(ConfigError, match=key):
            load_config(f)
    f.write_text("evidence: {dir: ev}")
    assert load_config(f).evidence.dir == tmp_path / "ev"  # relative to the file that sets it


# ------------------------------------------------------------------------------------------ budget, full disk

def _fly(store: Store, writer: EvidenceWriter, trees: int = 5, frames: int = 2) -> list[int]:
    """The service's order for each frame: result stored, then its evidence; then the diagnosis."""
    written = []
    for t in range(1, trees + 1):
        n = 0
        for i in range(frames):
            frame, result, _ = _frame(str(t), f"t{t}-f{i}", 4, seed=10 * t + i)
            store.record_frame("run", result)
            n += writer.record("run", frame, result, i, frames)
        store.record_diagnosis(_diag(str(t)), "run")
        written.append(n)
    return written


def test_budget_of_a_few_kb_stops_evidence_once_and_diagnosing_goes_on(tmp_path, caplog):
    notices: list[str] = []
    with Store.open(tmp_path / "s.sqlite") as store:
        cfg = EvidenceConfig(budget_mb=0.008, trunk_crop_max_side_px=64, hole_patch_px=24)  # 8 kB
        writer = EvidenceWriter(cfg, store, report=notices.append)
        with caplog.at_level(logging.WARNING, "runtime.edges.evidence"):
            written = _fly(store, writer)
        recs = read_evidence(store)
        assert [d.tree_id for d in store.diagnoses("run")] == ["1", "2", "3", "4", "5"]
        assert len(store.frames(run_key="run")) == 10
    assert written[0] > 0 and written[-1] == 0 and sum(written) == len(recs)
    assert notices == ["evidence stopped (0.008 MB budget), diagnosing on"]
    assert len(notices[0]) <= 50  # one STATUSTEXT
    stops = [r.getMessage() for r in caplog.records if "evidence stopped" in r.getMessage()]
    assert len(stops) == 1 and "budget 0.008 MB reached" in stops[0]
    next_file = int(stops[0].split("next file ")[1].split()[0])
    assert sum(r.bytes for r in recs) <= 8000 < sum(r.bytes for r in recs) + next_file
    files = [p for p in (tmp_path / "evidence").rglob("*") if p.is_file()]
    assert sorted(files) == sorted(r.path for r in recs)  # nothing half-written left behind
    with Store.open(tmp_path / "s.sqlite") as store:  # a restart over a used-up budget: stopped from the start
        again: list[str] = []
        writer = EvidenceWriter(EvidenceConfig(budget_mb=0.001), store, report=again.append)
        assert writer.stopped and again == ["evidence stopped (0.001 MB budget), diagnosing on"]
        writer.set_budget(1.0)  # a ground station raises the budget: evidence goes on, a later stop is said again
        assert writer.active and _fly(store, writer, trees=1)[0] > 0
        writer.set_budget(0)
        assert not writer.active and again[-1] == "evidence stopped (budget 0), diagnosing on" and len(again) == 2


@pytest.fixture
def small_tmpfs(tmp_path: Path, request) -> Iterator[Path]:
    """A real, tiny tmpfs (options from the test's parameter), or a skip saying why there is none."""
    mnt = tmp_path / "tmpfs"
    mnt.mkdir()
    if os.geteuid() != 0:
        pytest.skip("the disk-full test mounts a small tmpfs, which needs root; the budget test covers the rest")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", request.param, "tmpfs", str(mnt)], capture_output=True,
                          text=True)
    if done.returncode != 0:
        pytest.skip(f"mount -t tmpfs not permitted here ({done.stderr.strip() or done.returncode})")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


@pytest.mark.parametrize("small_tmpfs", ["size=64k", "size=1m,nr_inodes=12"], indirect=True,
                         ids=["64k-bytes", "12-inodes"])
def test_full_disk_stops_evidence_once_and_diagnosing_goes_on(tmp_path, small_tmpfs, caplog, request):
    """64 kB: free space falls below the next file (checked before each write); 12 inodes: the
    file system refuses a new file with ENOSPC while bytes are free."""
    notices: list[str] = []
    with Store.open(tmp_path / "s.sqlite") as store:  # the store on another disk: it keeps working
        writer = EvidenceWriter(EvidenceConfig(dir=small_tmpfs / "ev"), store, report=notices.append,
                                reserve_bytes=0)  # the whole tiny disk for evidence (the default keeps 32 MiB free)
        with caplog.at_level(logging.WARNING, "runtime.edges.evidence"):
            written = _fly(store, writer, trees=6)
        assert [d.tree_id for d in store.diagnoses("run")] == [str(t) for t in range(1, 7)]
        recs = read_evidence(store, evidence_dir=small_tmpfs / "ev")
    assert written[0] > 0 and written[-1] == 0 and sum(written) == len(recs)
    assert notices == ["evidence stopped (disk full), diagnosing on"]
    stops = [r.getMessage() for r in caplog.records if "evidence stopped" in r.getMessage()]
    assert len(stops) == 1 and "disk full" in stops[0]
    if "nr_inodes" in request.node.callspec.params["small_tmpfs"]:
        assert "(No space left on device)" in stops[0]  # the write itself failed with ENOSPC
    else:
        assert "bytes free, next file" in stops[0]  # seen before writing
    files = [p for p in (small_tmpfs / "ev").rglob("*") if p.is_file()]
    assert sorted(files) == sorted(r.path for r in recs)  # a refused write leaves no part file


@pytest.mark.parametrize("small_tmpfs", ["size=1m"], indirect=True)
def test_evidence_leaves_the_store_its_reserve(tmp_path, small_tmpfs):
    """By default evidence keeps 32 MiB free for the store: on a 1 MB disk it writes nothing."""
    notices: list[str] = []
    with Store.open(tmp_path / "s.sqlite") as store:
        writer = EvidenceWriter(EvidenceConfig(dir=small_tmpfs / "ev"), store, report=notices.append)
        assert _fly(store, writer, trees=2) == [0, 0] and len(store.diagnoses("run")) == 2
    assert notices == ["evidence stopped (disk full), diagnosing on"] and "bytes free" in str(writer.stopped)
