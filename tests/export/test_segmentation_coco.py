"""COCO loading (polygons, RLE in both forms), splits, augmentation and the loader's errors.

No torch needed: the loader is numpy/OpenCV only.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from export.segmentation.augment import AugmentConfig, augment
from export.segmentation.coco import decode_mask, load_coco, load_datasets, rle_decode, split_samples
from runtime.errors import InputError
from tests.support.segmentation_data import rle_encode, write_dataset


@pytest.mark.parametrize("kind", ["polygon", "rle", "rle_raw"])
def test_masks_decode_exactly(tmp_path, kind):
    ds = load_coco(write_dataset(tmp_path, n=4, kind=kind))
    assert ds.category == "trunk" and len(ds) == 4
    for s in ds.samples:
        img = cv2.imread(str(s.path))
        truth = img[..., 0] == 140  # the band (written as-is, read back as-is)
        got = decode_mask(s)
        assert got.shape == truth.shape
        if kind == "polygon":  # polygon edges sit on pixel boundaries: at most the closing column differs
            assert np.logical_xor(got, truth).sum() <= truth.shape[0] * 1 + 2
        else:
            assert np.array_equal(got, truth)


def test_compressed_rle_round_trip_on_random_masks():
    rng = np.random.default_rng(3)
    for _ in range(20):
        m = rng.random((int(rng.integers(1, 40)), int(rng.integers(1, 40)))) < rng.random()
        assert np.array_equal(rle_decode(rle_encode(m, compressed=True)), m)
        assert np.array_equal(rle_decode(rle_encode(m, compressed=False)), m)


def test_annotation_tool_layout_and_lighting_tags(tmp_path):
    root = write_dataset(tmp_path, n=4, layout="nested")
    ds = load_coco(root)  # annotations/instances_default.json, file_name "images/000.png" relative to root
    assert [s.path.name for s in ds.samples] == ["000.png", "001.png", "002.png", "003.png"]
    assert ds.samples[1].tags == {"lighting": "direct_sun"}
    assert load_coco(root / "annotations" / "instances_default.json").samples == ds.samples


def test_split_is_80_10_10_disjoint_and_seeded(tmp_path):
    ds = load_coco(write_dataset(tmp_path, n=30))
    tr, va, te = split_samples(ds.samples, seed=5)
    assert (len(tr), len(va), len(te)) == (24, 3, 3)
    ids = [s.image_id for s in tr + va + te]
    assert sorted(ids) == sorted(s.image_id for s in ds.samples)
    assert split_samples(tuple(reversed(ds.samples)), seed=5) == (tr, va, te)  # order of the file is irrelevant
    assert split_samples(ds.samples, seed=6) != (tr, va, te)


def test_missing_dataset_is_a_clear_error(tmp_path):
    with pytest.raises(InputError, match=f"dataset not found: {tmp_path / 'nope'}"):
        load_coco(tmp_path / "nope")
    with pytest.raises(InputError, match="no COCO annotation file"):
        load_coco(tmp_path)


def test_json_naming_absent_images_is_a_clear_error(tmp_path):
    root = write_dataset(tmp_path, n=5)
    (root / "images" / "003.png").unlink()
    with pytest.raises(InputError, match=r"annotations.json: 1 of 5 images named there are absent, e.g. '003.png'"):
        load_coco(root)


def test_unknown_category_and_broken_json(tmp_path):
    root = write_dataset(tmp_path, n=2)
    with pytest.raises(InputError, match="no category 'stem'; categories: trunk, branch"):
        load_coco(root, category="stem")
    (root / "annotations.json").write_text("{not json")
    with pytest.raises(InputError, match="not a readable COCO JSON"):
        load_coco(root)


def test_augmentation_keeps_image_and_mask_aligned():
    rng = np.random.default_rng(0)
    h, w = 120, 100
    img = np.zeros((h, w, 3), np.uint8)
    img[:, 30:60] = 200  # bright band = trunk
    mask = np.zeros((h, w), np.float32)
    mask[:, 30:60] = 1.0
    cfg = AugmentConfig(p_highlights=0.0, p_overexpose=0.0, p_blur=0.0, noise_std=0.0, brightness=0.0,
                        contrast=0.0, saturation=0.0, white_balance=0.0, gamma=(1.0, 1.0))
    for _ in range(20):
        a, m = augment(img, mask, (64, 48), cfg, rng)
        assert a.shape == (64, 48, 3) and a.dtype == np.uint8 and m.shape == (64, 48) and m.dtype == np.bool_
        bright = a[..., 0] > 100
        assert (bright == m).mean() > 0.95
    strong = AugmentConfig(p_highlights=1.0, p_overexpose=1.0)
    a, _ = augment(img, mask, (64, 48), strong, np.random.default_rng(1))
    assert (a == 255).any()  # highlights saturate, as direct sunlight does
    a1, m1 = augment(img, mask, (64, 48), AugmentConfig(), np.random.default_rng(7))
    a2, m2 = augment(img, mask, (64, 48), AugmentConfig(), np.random.default_rng(7))
    assert np.array_equal(a1, a2) and np.array_equal(m1, m2)


def test_several_datasets_train_as_one(tmp_path):
    a = load_coco(write_dataset(tmp_path / "a", n=5))
    both = load_datasets([tmp_path / "a", write_dataset(tmp_path / "b", n=5, kind="rle")])
    assert len(both) == 10 and len({s.image_id for s in both.samples}) == 10
    assert {s.path.parent.parent.name for s in both.samples} == {"a", "b"}
    assert load_datasets([tmp_path / "a"]).samples == a.samples
    tr, va, te = split_samples(both.samples, seed=0)
    assert len(tr) + len(va) + len(te) == 10


def test_sim_families_become_tags_and_leave_one_family_out(tmp_path):
    """A sim COCO set carries each image's families; without_families drops exactly one family's
    images and refuses a family no image has (a typo must not pass for a held-out run)."""
    import json

    from export.segmentation.coco import without_families
    from sim import write_segmentation_dataset
    from sim.families import FamilyMix

    root = write_segmentation_dataset(tmp_path / "d", count=10, seed=3, scale=0.0625, families=FamilyMix.all())
    coco = json.loads((root / "annotations.json").read_text())
    truth = {img["file_name"]: img["families"] for img in coco["images"]}
    ds = load_coco(root)
    assert all(s.tags["family:bark"] == truth[s.path.name]["bark"] for s in ds.samples)
    bark = ds.samples[0].tags["family:bark"]
    kept = without_families(ds.samples, [f"bark:{bark}"])
    assert {s.path.name for s in kept} == {n for n, f in truth.items() if f["bark"] != bark}
    assert len(kept) < len(ds.samples)
    with pytest.raises(InputError, match="no image of the dataset has that family"):
        without_families(ds.samples, ["bark:nosuchbark"])
    with pytest.raises(InputError, match="expected AXIS:FAMILY"):
        without_families(ds.samples, ["flakes"])
