"""The labelling tools' exports, as they come: CVAT, Label Studio and Roboflow COCO for the trunk,
Roboflow and CVAT YOLO txt for the holes, read by the loaders the trainers use, against the truth
of the sim images they were made from; bad input names the file and the annotation or line.

No torch: the loaders are numpy/OpenCV (the fast tier)."""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from export.labels import rle
from export.labels.coco import check_segmentation, path_parts, resolve_image
from export.segmentation.coco import decode_mask, load_coco
from export.yolo.dataset import load_data_yaml, load_split, read_labels
from runtime.errors import InputError
from sim.datasets import write_hole_dataset
from tests.support import label_exports as lx
from tests.support.segmentation_data import write_dataset

FIXTURES = Path(__file__).resolve().parent / "fixtures"


@pytest.fixture(scope="module")
def trunks(tmp_path_factory):
    """Five trunk images with their polygons (a band per image: exact masks, no render cost)."""
    return write_dataset(tmp_path_factory.mktemp("seg"), n=5, hw=(72, 60))


@pytest.fixture(scope="module")
def holes(tmp_path_factory):
    """Ten hole tiles with YOLO labels (one without a hole)."""
    return lx.write_hole_tiles(tmp_path_factory.mktemp("holes"))


@pytest.mark.slow
def test_sim_hole_tiles_in_the_roboflow_layout(tmp_path):
    """The same on the simulator's own tiles (full-resolution renders, hence slow)."""
    sim_tiles = write_hole_dataset(tmp_path / "sim", count=10, seed=12, tile_px=96, healthy_fraction=0.0,
                                   tiles_per_render=10)
    truth = lx.write_roboflow_yolo(sim_tiles, tmp_path / "rf")
    _same_boxes(_boxes_by_name(tmp_path / "rf"), truth)
    assert sum(len(r) for r in truth.values()) > 3


def _masks_by_name(ds) -> dict[str, np.ndarray]:
    return {s.path.name: decode_mask(s) for s in ds.samples}


# ------------------------------------------------------------------------------------------ COCO


def test_cvat_coco_polygons_masks_several_polygons_and_an_empty_image(trunks, tmp_path):
    truth = lx.write_cvat_coco(trunks, tmp_path / "cvat")
    ds = load_coco(tmp_path / "cvat")  # annotations/instances_default.json, images/default/
    assert ds.json_path.name == "instances_default.json" and ds.category == "trunk" and len(ds) == 5
    got = _masks_by_name(ds)
    assert set(got) == set(truth)
    for name, mask in truth.items():
        assert np.array_equal(got[name], mask), name
    empty = [s for s in ds.samples if not s.segmentations]
    assert len(empty) == 1 and not decode_mask(empty[0]).any()
    split = next(s for s in ds.samples if s.path.name == "frame_000002.jpg")
    assert len(split.segmentations[0]) == 2  # one object, two polygons
    assert isinstance(next(s for s in ds.samples if s.path.name == "frame_000001.jpg").segmentations[0], dict)


@pytest.mark.parametrize("upload_paths", [False, True])
def test_label_studio_coco_ids_from_zero_compressed_rle_and_upload_paths(trunks, tmp_path, upload_paths):
    truth = lx.write_label_studio_coco(trunks, tmp_path / "ls", upload_paths=upload_paths)
    ds = load_coco(tmp_path / "ls")  # result.json
    assert ds.category == "Trunk" and len(ds) == 5
    got = _masks_by_name(ds)
    assert set(got) == set(truth)
    for name, mask in truth.items():
        assert np.array_equal(got[name], mask), name
    assert any(isinstance(seg, dict) and isinstance(seg["counts"], str) for s in ds.samples for seg in s.segmentations)


def test_roboflow_coco_placeholder_category_is_no_class(trunks, tmp_path):
    truth = lx.write_roboflow_coco(trunks, tmp_path / "rf")
    ds = load_coco(tmp_path / "rf" / "train")  # _annotations.coco.json beside the images
    assert ds.category == "bark-trunk"
    got = _masks_by_name(ds)
    assert all(np.array_equal(got[n], m) for n, m in truth.items()) and len(got) == len(truth) == 5


def test_committed_label_studio_fixture(tmp_path):
    """A committed Label Studio-style export (result.json with URL, local-files and Windows paths,
    category ids 7 and 9) reads as its truth.json says."""
    ds = load_coco(FIXTURES / "label_studio_coco")
    want = json.loads((FIXTURES / "label_studio_coco" / "expected.json").read_text())
    assert ds.category == "trunk"
    got = {s.path.name: int(decode_mask(s).sum()) for s in ds.samples}
    assert got == want["trunk_pixels"]


@pytest.mark.parametrize("name, where", [
    ("http://localhost:8080/data/upload/1/3f2a9c1e-a%20b.jpg", ["data", "upload", "1", "3f2a9c1e-a b.jpg"]),
    ("/data/local-files/?d=photos/site%201/x.jpg", ["photos", "site 1", "x.jpg"]),
    ("s3://bucket/trunks/x.jpg", ["bucket", "trunks", "x.jpg"]),
    ("images\\sub\\x.jpg", ["images", "sub", "x.jpg"]),
    ("./x.jpg", ["x.jpg"]),
])
def test_exported_image_paths_are_split_into_folders_and_name(name, where):
    assert path_parts(name) == where


def test_image_found_by_name_without_the_upload_prefix(tmp_path):
    (tmp_path / "images").mkdir()
    (tmp_path / "images" / "IMG_0001.jpg").write_bytes(b"x")
    json_path = tmp_path / "result.json"
    assert resolve_image(json_path, "/data/upload/7/0a1b2c3d-IMG_0001.jpg") == tmp_path / "images" / "IMG_0001.jpg"
    assert resolve_image(json_path, "http://h:8080/data/upload/7/IMG_0001.jpg") == tmp_path / "images" / "IMG_0001.jpg"
    assert resolve_image(json_path, "IMG_0002.jpg") is None


def _coco(tmp_path, trunks, edit) -> Path:
    """The sim dataset copied, its JSON changed by ``edit(coco)``."""
    root = tmp_path / "d"
    shutil.copytree(trunks, root)
    coco = json.loads((root / "annotations.json").read_text())
    edit(coco)
    (root / "annotations.json").write_text(json.dumps(coco))
    return root


def _set(key, value, ann=0):
    def edit(coco):
        coco["annotations"][ann][key] = value
    return edit


@pytest.mark.parametrize("edit, message", [
    (_set("segmentation", [[1, 1, 5, 5]]), r"annotation id 1 \(image '000.png'\): polygon 0 has 2 points, needs "
                                           r"at least 3"),
    (_set("segmentation", [[1, 1, 5, 5, 9]]), r"annotation id 1 .*: polygon 0 has an odd number of coordinates"),
    (_set("segmentation", [[1, 1, 5, "x", 9, 9]]), r"annotation id 1 .*: polygon 0 is not a list of numbers"),
    (_set("segmentation", {"size": [10, 10], "counts": [100]}),
     r"annotation id 1 .*: RLE size \[10, 10\] differs from the image's \[height, width\] \[\d+, \d+\]"),
    (_set("segmentation", []), r"annotation id 1 .*: no segmentation \(an object drawn as a box only"),
    (_set("category_id", 5),
     r"annotation id 1 .*: category_id 5 is no category of the file \(categories: 3 'trunk', 4 'branch'\)"),
    (_set("image_id", 999), r"annotation id 1: image_id 999 is not in the file's images"),
])
def test_bad_annotations_name_the_file_and_annotation(tmp_path, trunks, edit, message):
    root = _coco(tmp_path, trunks, edit)
    with pytest.raises(InputError, match=str(root / "annotations.json") + ": " + message):
        load_coco(root)


def test_rle_whose_runs_do_not_fill_the_image(tmp_path, trunks):
    def edit(coco):
        img = coco["images"][0]
        coco["annotations"][0]["segmentation"] = {"size": [img["height"], img["width"]], "counts": [5, 7]}
    root = _coco(tmp_path, trunks, edit)
    with pytest.raises(InputError, match=r"annotation id 1 .*: RLE size \d+x\d+ is \d+ pixels but its run lengths "
                                         r"sum to 12"):
        load_coco(root)


def test_missing_image_names_it_and_where_it_was_looked_for(tmp_path, trunks):
    root = _coco(tmp_path, trunks, lambda coco: coco["images"][1].update(file_name="/data/upload/1/gone.jpg"))
    with pytest.raises(InputError, match=r"1 of 5 images named there are absent, e\.g\. '/data/upload/1/gone.jpg' "
                                         r"\(looked in .*images"):
        load_coco(root)


# ------------------------------------------------------------------------------------------ YOLO


def _boxes_by_name(data) -> dict[str, np.ndarray]:
    spec = load_data_yaml(data)
    out = {}
    for split in spec.splits:
        if not all(p.exists() for p in spec.splits[split]):  # Roboflow names a test folder that may not exist
            continue
        images, labels, files = load_split(spec, split)
        for img, lab, f in zip(images, labels, files):
            h, w = img.shape[:2]
            norm = lab.astype(np.float64).copy()
            norm[:, [1, 3]] /= w
            norm[:, [2, 4]] /= h
            out[f.stem] = norm
    return out


def _same_boxes(got: dict, truth: dict) -> None:
    assert set(got) == set(truth)
    for name, rows in truth.items():
        assert got[name].shape == rows.shape, name
        np.testing.assert_allclose(got[name], rows, atol=2e-6, err_msg=name)


def test_roboflow_yolo_relative_paths_and_valid_folder(holes, tmp_path):
    truth = lx.write_roboflow_yolo(holes, tmp_path / "rf")
    spec = load_data_yaml(tmp_path / "rf")
    assert spec.names == ("hole",)
    assert spec.splits["train"] == ((tmp_path / "rf" / "train" / "images").resolve(),)
    assert spec.splits["val"] == ((tmp_path / "rf" / "valid" / "images").resolve(),)
    _same_boxes(_boxes_by_name(tmp_path / "rf" / "data.yaml"), truth)
    assert sum(len(r) for r in truth.values()) > 5  # the tiles hold holes


def test_cvat_yolo_1_1_obj_data_list_file_and_held_out_val(holes, tmp_path):
    truth = lx.write_cvat_yolo11(holes, tmp_path / "cvat")
    spec = load_data_yaml(tmp_path / "cvat")  # obj.data, no val split
    assert spec.names == ("hole",)
    train, val = set(spec.splits["train"]), set(spec.splits["val"])
    assert len(val) == 1 and len(train) == 9 and not train & val
    assert load_data_yaml(tmp_path / "cvat" / "obj.data").splits == spec.splits  # seeded: the same every time
    _same_boxes(_boxes_by_name(tmp_path / "cvat"), truth)


def test_ultralytics_yolo_names_mapping_and_image_list(holes, tmp_path):
    truth = lx.write_ultralytics_yolo(holes, tmp_path / "ul")
    spec = load_data_yaml(tmp_path / "ul" / "data.yaml")
    assert spec.names == ("hole",) and all(p.suffix == ".png" for p in spec.splits["train"])
    _same_boxes(_boxes_by_name(tmp_path / "ul"), truth)


def test_label_studio_yolo_classes_txt_without_data_yaml(holes, tmp_path):
    truth = lx.write_label_studio_yolo(holes, tmp_path / "ls")
    spec = load_data_yaml(tmp_path / "ls")
    assert spec.names == ("hole",) and len(spec.splits["val"]) == 1 and len(spec.splits["train"]) == 9
    _same_boxes(_boxes_by_name(tmp_path / "ls"), truth)


def test_missing_listed_image_names_list_and_line(holes, tmp_path):
    lx.write_cvat_yolo11(holes, tmp_path / "cvat")
    lst = tmp_path / "cvat" / "train.txt"
    lst.write_text(lst.read_text() + "data/obj_train_data/nope.png\n")
    with pytest.raises(InputError, match=f"{lst}:11: image 'data/obj_train_data/nope.png' not found"):
        load_data_yaml(tmp_path / "cvat")


@pytest.mark.parametrize("yaml_text, message", [
    ("train: a\nval: a\nnames: {0: hole, 2: knot}\n", r"names mapping keys must be 0..1, got \[0, 2\]"),
    ("train: a\nval: a\nnames: {x: hole}\n", "names mapping keys must be class numbers"),
    ("train: a\nval: a\nnc: 2\nnames: [hole]\n", "nc=2 but 1 names"),
    ("val: a\nnames: [hole]\n", "missing key 'train'"),
])
def test_bad_data_yaml_names_the_file(tmp_path, yaml_text, message):
    (tmp_path / "data.yaml").write_text(yaml_text)
    with pytest.raises(InputError, match=f"{tmp_path / 'data.yaml'}: {message}"):
        load_data_yaml(tmp_path)


@pytest.mark.parametrize("line, why", [("3 0.5 0.5 0.1 0.1", r"class '3' is not an integer in \[0, 1\] \(2 classes"),
                                       ("0 0.5 0.5 1.2 0.1", r"normalised to \[0, 1\]"),
                                       ("0 0.1 0.1 0.2 0.1 1.3 0.4", r"polygon points must be normalised"),
                                       ("0 0.5 nan 0.1 0.1", "not a finite number")])
def test_bad_label_lines(tmp_path, line, why):
    path = tmp_path / "x.txt"
    path.write_text("0 0.5 0.5 0.1 0.1\n" + line + "\n")
    with pytest.raises(InputError, match=f"{path}:2: .*{why}"):
        read_labels(path, nc=2)


def test_roboflow_polygon_label_becomes_its_box(tmp_path):
    path = tmp_path / "x.txt"
    path.write_text("1 0.1 0.2 0.3 0.2 0.3 0.6 0.1 0.6\n")
    np.testing.assert_allclose(read_labels(path, nc=2), [[1, 0.2, 0.4, 0.2, 0.4]], atol=1e-7)


json_values = st.recursive(st.none() | st.booleans() | st.integers(-5, 50) | st.floats() | st.text(max_size=5),
                           lambda kids: st.lists(kids, max_size=8) | st.dictionaries(
                               st.sampled_from(["size", "counts", "x"]), kids, max_size=3), max_leaves=20)


@settings(max_examples=300, deadline=None)
@given(json_values)
def test_any_segmentation_json_is_read_or_refused_clearly(seg):
    """Whatever a file holds as a segmentation: a canonical mask description, or an InputError
    naming the annotation; never another exception."""
    image = {"height": 6, "width": 5}
    try:
        out = check_segmentation(seg, image, "f.json: annotation id 1")
    except InputError as err:
        assert str(err).startswith("f.json: annotation id 1: ")
        return
    if isinstance(out, dict):
        assert rle.decode(out).shape == (6, 5)
    else:
        assert all(len(p) >= 6 and len(p) % 2 == 0 for p in out)


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="0123456789 .-e\nnaxf", max_size=60))
def test_any_label_text_is_read_or_refused_clearly(text):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "x.txt"
        path.write_text(text)
        try:
            rows = read_labels(path, nc=2)
        except InputError as err:
            assert str(err).startswith(f"{path}:")
            return
    assert rows.shape[1] == 5 and np.isin(rows[:, 0], [0, 1]).all()
    assert ((rows[:, 1:3] >= 0) & (rows[:, 1:3] <= 1)).all() and ((rows[:, 3:] > 0) & (rows[:, 3:] <= 1)).all()
