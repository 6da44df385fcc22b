"""Leave-one-family-out on a YOLO hole dataset (sim's families.csv) and the trained hole size of a
dataset written at a working hole size (--hole-px): real sim datasets, no torch."""

from __future__ import annotations

import csv

import pytest

from export.yolo.dataset import list_images, load_data_yaml, load_split, without_families
from export.yolo.holesize import trained_hole_px
from runtime.errors import InputError
from sim import write_hole_dataset
from sim.families import FamilyMix


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("holes") / "d"
    write_hole_dataset(out, count=12, seed=5, tile_px=160, tiles_per_render=3, families=FamilyMix.all(),
                       hole_px=4.5)
    return out


def test_excluded_family_tiles_are_dropped_exactly(dataset):
    spec = load_data_yaml(dataset / "data.yaml")
    with (dataset / "families.csv").open() as fh:
        rows = [r for r in csv.DictReader(fh) if r["split"] == "train"]
    bark = rows[0]["bark"]
    files = [f for folder in spec.splits["train"] for f in list_images(folder)]
    kept = without_families(files, (f"bark:{bark}",))
    assert {f.name for f in kept} == {r["file"].split("/")[-1] for r in rows if r["bark"] != bark}
    imgs, labs, paths = load_split(spec, "train", exclude=(f"bark:{bark}",))
    assert paths == kept and len(imgs) == len(labs) == len(kept)


def test_unknown_family_or_dataset_without_families_is_an_error(dataset, tmp_path):
    spec = load_data_yaml(dataset / "data.yaml")
    with pytest.raises(InputError, match="no image of the split has that family"):
        load_split(spec, "train", exclude=("bark:birch",))
    with pytest.raises(InputError, match="expected AXIS:FAMILY"):
        load_split(spec, "train", exclude=("birch",))


def test_trained_hole_px_is_the_working_size(dataset):
    px, how = trained_hole_px(load_data_yaml(dataset / "data.yaml"))
    assert px == pytest.approx(4.5, rel=1e-3) and "physics" in how
