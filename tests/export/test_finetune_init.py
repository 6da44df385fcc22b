"""``barkscan train segmentation|holes --init`` with the shipped ONNX files (by path or by their
models/ name, rebuilt in memory): the fine-tune starts from the shipped weights, so on a tiny
labelled set its loss is below training from scratch from the first epoch on, and its
validation score too; a model of the other task, or a name that is not there, is refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from barkscan.cli import main
from runtime.errors import InputError

pytestmark = [pytest.mark.torch, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[2]


def _history(out: Path) -> list[dict]:
    return json.loads((out / "history.json").read_text())


def test_trunk_fine_tune_from_the_shipped_onnx_beats_scratch(tmp_path):
    from sim import write_segmentation_dataset

    data = write_segmentation_dataset(tmp_path / "data", count=8, seed=21, scale=0.125)
    common = ["--data", str(data), "--epochs", "2", "--batch", "4", "--steps-per-epoch", "2", "--threads", "2",
              "--lr", "0.001", "--seed", "0"]
    assert main(["train", "segmentation", *common, "--out", str(tmp_path / "ft"), "--init", "trunk-lraspp-mnv3"]) == 0
    assert main(["train", "segmentation", *common, "--out", str(tmp_path / "scratch"), "--size", "160x128"]) == 0
    ft, scratch = _history(tmp_path / "ft"), _history(tmp_path / "scratch")
    for a, b in zip(ft, scratch):
        assert a["loss"] < 0.8 * b["loss"], (ft, scratch)
    assert ft[-1]["val_miou"] > 0.7 and ft[-1]["val_miou"] > scratch[-1]["val_miou"] + 0.2, (ft, scratch)
    from export.segmentation.train import load_checkpoint

    ckpt = load_checkpoint(tmp_path / "ft" / "last.pt")
    assert ckpt["input_hw"] == [160, 128]  # the shipped model's size, taken from the file


def test_holes_fine_tune_from_the_shipped_onnx_beats_scratch(tmp_path):
    from sim.datasets import write_hole_dataset

    data = write_hole_dataset(tmp_path / "data", count=12, seed=22, tile_px=128, healthy_fraction=0.0,
                              tiles_per_render=12)
    common = ["--data", str(data), "--img", "128", "--batch", "4", "--epochs", "2", "--iters-per-epoch", "3",
              "--warmup-iters", "1", "--optimizer", "adam", "--lr0", "0.001", "--threads", "2", "--seed", "0"]
    onnx = ROOT / "models" / "holes-yolov7-tiny.onnx"
    assert main(["train", "holes", *common, "--out", str(tmp_path / "ft"), "--init", str(onnx)]) == 0
    assert main(["train", "holes", *common, "--out", str(tmp_path / "scratch")]) == 0
    ft, scratch = _history(tmp_path / "ft"), _history(tmp_path / "scratch")
    for a, b in zip(ft, scratch):  # box + objectness
        assert sum(a["loss"]) < 0.8 * sum(b["loss"]), (ft, scratch)
    assert ft[-1]["val"]["ap50"] > 0.3 and ft[-1]["val"]["ap50"] > scratch[-1]["val"]["ap50"], (ft, scratch)
    from export.yolo.train import load_checkpoint

    ckpt = load_checkpoint(tmp_path / "ft" / "last.pt")
    anchors = np.asarray(ckpt["model_kwargs"]["anchors"])
    assert anchors.shape == (3, 6) and np.allclose(anchors[0, :2], [4.4, 4.4], atol=1e-3)  # the file's anchors


def test_init_of_the_other_task_or_a_missing_name_is_refused(tmp_path, capsys):
    from export.finetune import resolve

    assert resolve("holes-yolov7-tiny").resolve() == ROOT / "models" / "holes-yolov7-tiny.onnx"
    assert resolve("models/trunk-lraspp-mnv3").resolve() == ROOT / "models" / "trunk-lraspp-mnv3.onnx"
    with pytest.raises(InputError, match="--init nope-model: no such checkpoint or ONNX file .*holes-yolov7-tiny"):
        resolve("nope-model")
    from tests.support.segmentation_data import write_dataset

    data = write_dataset(tmp_path / "d", n=4)
    rc = main(["train", "segmentation", "--data", str(data), "--out", str(tmp_path / "o"), "--init",
               "holes-yolov7-tiny", "--epochs", "1"])
    assert rc == 2 and "a holes model; this trainer fine-tunes segmentation models" in capsys.readouterr().err
