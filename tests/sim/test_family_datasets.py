"""Writers with family mixes: families recorded per image/tile/frame, --hole-px resizing with exact
labels, the CLI options."""

from __future__ import annotations

import csv
import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from sim import FamilyMix, render_frame, write_campaign, write_hole_dataset, write_segmentation_dataset
from sim.datasets import NOMINAL_HOLE_DIAMETER_M, resize_frame
from sim.families import BACKGROUND_FAMILIES, BARK_FAMILIES
from sim.specs import sample_frame, sample_tree

ROOT = Path(__file__).resolve().parents[2]


def _dense_frame(scale=0.5, seed=8):
    rng = np.random.default_rng(seed)
    tree = dataclasses.replace(sample_tree(rng, "rs", "infested"), density_per_m2=300.0)
    frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=1.4)
    return render_frame(tree, frame, scale=scale)


def test_resize_keeps_hole_labels_exact():
    f = _dense_frame()
    factor = 0.37
    g = resize_frame(f, factor)
    h, w = f.trunk_mask.shape
    assert g.rgb.shape[:2] == g.trunk_mask.shape == (round(h * factor / 2) * 2, round(w * factor / 2) * 2)
    # ground truth as an image: a Gaussian blob at every hole, resized as the render is
    blobs = np.zeros((h, w), np.float32)
    ys, xs = np.mgrid[-12:13, -12:13]
    kept = []
    for k, (x, y, _) in enumerate(f.holes):
        xi, yi = int(round(x)), int(round(y))
        if 12 <= xi < w - 12 and 12 <= yi < h - 12:
            blobs[yi - 12:yi + 13, xi - 12:xi + 13] += np.exp(-((xs + xi - x) ** 2 + (ys + yi - y) ** 2) / (2 * 3.0**2))
            kept.append(k)
    small = cv2.resize(blobs, g.rgb.shape[1::-1], interpolation=cv2.INTER_AREA)
    errors, naive = [], []
    for k in kept:
        (x, y, _), (x0, y0, _) = g.holes[k], f.holes[k]
        cx, cy = int(round(x)), int(round(y))
        win = small[cy - 3:cy + 4, cx - 3:cx + 4]
        wy, wx = np.mgrid[cy - 3:cy + 4, cx - 3:cx + 4]
        yi0, xi0 = int(round(y0)), int(round(x0))
        if win.shape != (7, 7) or blobs[yi0 - 14:yi0 + 15, xi0 - 14:xi0 + 15].sum() > 1.05 * 2 * np.pi * 9:
            continue  # skip holes whose blob overlaps another's
        mx, my = (win * wx).sum() / win.sum(), (win * wy).sum() / win.sum()
        errors.append(np.hypot(mx - x, my - y))
        naive.append(np.hypot(mx - x0 * factor, my - y0 * factor))
    assert len(errors) >= 15
    assert np.median(errors) < 0.03 and max(errors) < 0.08
    assert np.median(naive) > 5 * np.median(errors)  # x * factor would be off by ~(1 - factor) / 2 px
    # sizes and the mask follow
    assert g.holes[:, 2] == pytest.approx(f.holes[:, 2] * g.trunk_mask.shape[0] / h)
    assert g.trunk_width_px == pytest.approx(f.trunk_width_px * factor, rel=0.02)
    assert np.array_equal(g.bayer[1::2, 1::2], g.rgb[1::2, 1::2, 2])
    assert np.array_equal(g.bayer[::2, ::2], g.rgb[::2, ::2, 0])
    with pytest.raises(ValueError, match="factor"):
        resize_frame(f, 0.0)


def _labels(root: Path) -> list[tuple[str, np.ndarray]]:
    out = []
    for p in sorted((root / "labels").rglob("*.txt")):
        rows = [list(map(float, line.split())) for line in p.read_text().splitlines() if line.strip()]
        out.append((p.stem, np.array(rows).reshape(-1, 5)))
    return out


def test_hole_px_makes_holes_that_size_in_the_tiles(tmp_path):
    out = write_hole_dataset(tmp_path / "h", count=8, seed=4, tile_px=256, healthy_fraction=0.0, tiles_per_render=4,
                             hole_px=5.0)
    truth = json.loads((out / "truth.json").read_text())
    assert truth["hole_px"] == 5.0
    for t in truth["tiles"]:
        assert t["resize"] == pytest.approx(5.0 / (NOMINAL_HOLE_DIAMETER_M * 7246.4 / t["distance_m"]), rel=1e-4)
    heights = np.concatenate([lab[:, 4] * 256 for _, lab in _labels(out) if len(lab)])
    assert len(heights) >= 5
    # label height = the hole's axial diameter: 2-3 mm holes around a nominal 2.5 mm -> ~5 px
    assert 4.0 <= float(np.median(heights)) <= 6.0 and heights.max() <= 7.0
    for p in (out / "images").rglob("*.png"):
        assert cv2.imread(str(p)).shape == (256, 256, 3)


def test_hole_dataset_records_families(tmp_path):
    mix = FamilyMix.parse("bark=flakes,scan;background=photo,open_sky;lighting=overcast,dappled")
    out = write_hole_dataset(tmp_path / "h", count=6, seed=5, tile_px=128, tiles_per_render=3, families=mix)
    with open(out / "families.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    truth = json.loads((out / "truth.json").read_text())
    assert truth["families"] == str(mix) and len(rows) == 6 == len(truth["tiles"])
    for row, tile in zip(rows, truth["tiles"]):
        assert (row["file"], row["split"]) == (tile["file"], tile["split"])
        assert row["bark"] in mix.bark and row["background"] in mix.background and row["lighting"] in mix.lighting
        assert tile["families"] == {k: row[k] for k in ("bark", "background", "lighting")}
        assert (out / row["file"]).is_file()
    with pytest.raises(ValueError, match="no lighting left"):
        write_hole_dataset(tmp_path / "x", count=1, seed=0, lightings=("direct_sun",), families=mix)


@pytest.mark.slow
def test_segmentation_dataset_records_families(tmp_path):
    out = write_segmentation_dataset(tmp_path / "s", count=4, seed=2, scale=0.1, families=FamilyMix.all())
    coco = json.loads((out / "annotations.json").read_text())
    for image in coco["images"]:
        fam = image["families"]
        assert fam["bark"] in BARK_FAMILIES and fam["background"] in BACKGROUND_FAMILIES
    classic = write_segmentation_dataset(tmp_path / "c", count=2, seed=2, scale=0.1)
    assert {im["families"]["bark"] for im in json.loads((classic / "annotations.json").read_text())["images"]} == {
        "plates"}


def test_campaign_truth_records_families(tmp_path):
    mix = FamilyMix.parse("all;lighting=direct_sun")
    out = write_campaign(tmp_path / "c", trees=2, frames=2, seed=3, scale=0.1, families=mix)
    trees = json.loads((out / "truth" / "trees.json").read_text())
    assert trees["families"] == str(mix)
    for t in trees["trees"]:
        assert t["bark_family"] in BARK_FAMILIES and t["hole_looks"] == "varied"
        assert set(t["lighting"]) == {"direct_sun"} and len(t["background"]) == 2
        frame = json.loads((out / "truth" / t["tree_id"] / "frame_001.json").read_text())
        assert frame["families"] == {"bark": t["bark_family"], "background": t["background"][1],
                                     "lighting": "direct_sun"}
        assert set(frame["camera_look"]) >= {"wb_gains", "gamma", "lens_k1", "jpeg_quality"}


def test_campaign_sidecar_carries_the_motion_that_explains_each_frames_smear(tmp_path):
    """The runtime's motion-smear estimate (exposure x velocity from frames.csv) reads back the smear the
    simulator drew: the same pixels in the frame, for blurred and sharp frames alike."""
    from runtime.edges.frames import FramesConfig, open_campaign
    from runtime.intrinsics import for_frame
    from runtime.stages.quality import motion_smear_px

    mix = FamilyMix.parse("all")
    out = write_campaign(tmp_path / "c", trees=4, frames=3, seed=5, scale=0.1, families=mix)
    camp = open_campaign(out, FramesConfig())
    seen = []
    for tree in camp.trees:
        for f in tree:
            truth = json.loads((out / "truth" / tree.tree_id / f"{f.frame_id}.json").read_text())
            intr = for_frame(camp.calibration.intrinsics, f.width_px, f.height_px)
            want = truth["camera_look"]["motion_blur_px"] * 0.1  # full-resolution px drawn, at scale 0.1
            assert f.exposure_s == 0.002
            assert motion_smear_px(f, f.distance_m, intr) == pytest.approx(want, rel=2e-3, abs=1e-3)
            seen.append(want > 0)
    assert any(seen) and not all(seen)  # blurred and sharp frames both checked


def _barkscan(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "barkscan", "sim", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.slow
def test_cli_families_option(tmp_path):
    bad = _barkscan("dataset", "--kind", "holes", "--count", "1", "--out", str(tmp_path), "--families", "bark=pine")
    assert bad.returncode == 2 and "unknown 'pine'" in bad.stderr and len(bad.stderr.strip().splitlines()) <= 3
    wrong = _barkscan("dataset", "--kind", "segmentation", "--count", "1", "--out", str(tmp_path), "--hole-px", "4")
    assert wrong.returncode == 2 and "--hole-px is for --kind holes only" in wrong.stderr
    ok = _barkscan("dataset", "--kind", "segmentation", "--count", "2", "--scale", "0.1", "--out", str(tmp_path / "s"),
                   "--families", "bark=smooth;background=foliage_front")
    assert ok.returncode == 0, ok.stderr
    images = json.loads((tmp_path / "s" / "annotations.json").read_text())["images"]
    assert {(i["families"]["bark"], i["families"]["background"]) for i in images} == {("smooth", "foliage_front")}


def test_hole_labels_can_leave_out_the_pits_no_one_can_see(tmp_path):
    """--label-min-contrast: the same tiles, the faint holes unlabelled and counted per tile; under-
    exposed and backlit renders hold such holes (issue 13: a quarter of the truth's holes)."""
    mix = FamilyMix.parse("all;lighting=underexposed")
    args = dict(count=8, seed=6, tile_px=192, healthy_fraction=0.0, tiles_per_render=4, families=mix, hole_px=4.5)
    every = write_hole_dataset(tmp_path / "every", **args)
    seen = write_hole_dataset(tmp_path / "seen", label_min_contrast=1.0, **args)
    t_every = json.loads((every / "truth.json").read_text())
    t_seen = json.loads((seen / "truth.json").read_text())
    assert t_seen["label_min_contrast"] == 1.0 and "label_min_contrast" not in t_every
    faint = 0
    for a, b in zip(t_every["tiles"], t_seen["tiles"]):
        assert a["file"] == b["file"]
        assert (every / a["file"]).read_bytes() == (seen / b["file"]).read_bytes()  # the same pixels
        assert b["holes"] + b["faint"] == a["holes"] and "faint" not in a
        kept = (seen / b["file"].replace("images", "labels").replace(".png", ".txt")).read_text().splitlines()
        assert set(kept) <= set((every / a["file"].replace("images", "labels").replace(".png", ".txt"))
                                .read_text().splitlines())
        faint += b["faint"]
    assert faint > 0 and sum(t["holes"] for t in t_seen["tiles"]) > 0
    with pytest.raises(ValueError, match="label_min_contrast"):
        write_hole_dataset(tmp_path / "x", count=1, seed=0, label_min_contrast=0.0)


def test_hole_renders_at_a_working_size_span_the_runtimes_distances(tmp_path):
    """At full resolution the renders stay within 1.1-2.9 m (holes 5-20 px across); at a working hole
    size (--hole-px) they span the runtime's 1-4 m: the resize averages noise and blur away by its
    factor, so a far frame (factor ~1) keeps all of both and the model must have seen it (issue 13:
    the first P3 model's recall fell from 0.44 at 1.75-2.5 m to 0.17 at 3.25-4 m)."""
    from sim.datasets import FULL_RES_DISTANCE_M, WORKING_SIZE_DISTANCE_M, hole_distance_range

    args = dict(count=12, seed=9, tile_px=96, tiles_per_render=1)
    full = json.loads((write_hole_dataset(tmp_path / "full", **args) / "truth.json").read_text())
    work = json.loads((write_hole_dataset(tmp_path / "work", hole_px=4.5, **args) / "truth.json").read_text())
    near = json.loads((write_hole_dataset(tmp_path / "near", hole_px=4.5, distance_m=(1.0, 1.5), **args)
                       / "truth.json").read_text())
    assert full["distance_m"] == list(FULL_RES_DISTANCE_M) and work["distance_m"] == list(WORKING_SIZE_DISTANCE_M)
    d_full, d_work, d_near = ([t["distance_m"] for t in x["tiles"]] for x in (full, work, near))
    assert all(1.1 <= d <= 2.9 for d in d_full) and all(1.0 <= d <= 1.5 for d in d_near)
    assert all(1.0 <= d <= 4.0 for d in d_work) and max(d_work) > 2.9  # the far end is drawn
    # the same draws mapped onto each range: the order of the distances is kept
    assert np.argsort(d_full, kind="stable").tolist() == np.argsort(d_work, kind="stable").tolist()
    for far in (t for t in work["tiles"] if t["distance_m"] > 3.5):  # resized by ~1: the sensor's own noise
        assert 0.8 < far["resize"] <= 1.0
    for bad in ((2.0, 2.0), (0.1, 2.0), (3.0, 25.0)):
        with pytest.raises(ValueError, match="distance range"):
            hole_distance_range(4.5, bad)


@pytest.mark.slow
def test_cli_distance_option(tmp_path):
    bad = _barkscan("dataset", "--kind", "holes", "--count", "1", "--out", str(tmp_path), "--distance-m", "3,2")
    assert bad.returncode == 2 and "LO,HI" in bad.stderr
    wrong = _barkscan("dataset", "--kind", "segmentation", "--count", "1", "--out", str(tmp_path),
                      "--distance-m", "1,2")
    assert wrong.returncode == 2 and "--distance-m is for --kind holes only" in wrong.stderr
    ok = _barkscan("dataset", "--kind", "holes", "--count", "2", "--tile-px", "96", "--tiles-per-render", "1",
                   "--out", str(tmp_path / "h"), "--hole-px", "4.5", "--distance-m", "3.5,4")
    assert ok.returncode == 0, ok.stderr
    truth = json.loads((tmp_path / "h" / "truth.json").read_text())
    assert truth["distance_m"] == [3.5, 4.0] and all(3.5 <= t["distance_m"] <= 4.0 for t in truth["tiles"])
