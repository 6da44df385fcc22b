"""`barkscan export rebuild`: the shipped ONNX models back to trainable checkpoints.

The rebuilt torch models compute the shipped files' outputs on sim inputs, exported again through
the project's export path they give the same outputs, they fine-tune through the real trainers, and
bad files (corrupt, without the contract, another architecture) are clear errors.
The error tests on small files need no torch (the fast tier); the rest are marked torch and slow.
"""

from __future__ import annotations

import argparse
import copy
import json
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from onnx import TensorProto, helper, numpy_helper

from barkscan.cli import main
from export.rebuild import family_of, read_onnx
from runtime.errors import InputError, ModelError

ROOT = Path(__file__).resolve().parents[2]
HOLES = ROOT / "models" / "holes-yolov7-tiny.onnx"
TRUNK = ROOT / "models" / "trunk-lraspp-mnv3.onnx"
SEED = 500  # sim seed of the parity inputs (calibration uses others)


def _tiny_onnx(path: Path, meta: dict[str, str]) -> Path:
    """A one-conv model with the given metadata_props (as an official export, without ours)."""
    w = numpy_helper.from_array(np.ones((2, 3, 1, 1), np.float32), "w")
    graph = helper.make_graph([helper.make_node("Conv", ["images", "w"], ["output"])], "g",
                              [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, 8, 8])],
                              [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, 2, 8, 8])], [w])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)])
    helper.set_model_props(model, meta)
    onnx.save(model, str(path))
    return path


def _cli(capsys, *argv: str) -> tuple[int, str]:
    rc = main(["export", "rebuild", *argv])
    return rc, capsys.readouterr().err


# ------------------------------------------------------------------------------ bad files (no torch)


def test_corrupt_file_is_a_clear_error(tmp_path, capsys):
    cut = tmp_path / "cut.onnx"
    cut.write_bytes(HOLES.read_bytes()[: HOLES.stat().st_size // 2])  # a download cut in half
    rc, err = _cli(capsys, "--onnx", str(cut), "--out", str(tmp_path / "x.pt"))
    assert rc == 2 and f"{cut}: not a readable ONNX model" in err
    one_short = tmp_path / "one_short.onnx"
    one_short.write_bytes(HOLES.read_bytes()[:-1])
    with pytest.raises(ModelError, match="not a readable ONNX model"):
        read_onnx(one_short)
    with pytest.raises(ModelError, match="ONNX file not found"):
        read_onnx(tmp_path / "missing.onnx")
    assert not (tmp_path / "x.pt").exists()


def test_file_without_barkscan_metadata_says_what_is_missing(tmp_path, capsys):
    official = _tiny_onnx(tmp_path / "official.onnx", {"author": "someone"})
    rc, err = _cli(capsys, "--onnx", str(official), "--out", str(tmp_path / "x.pt"))
    assert rc == 2
    assert f"{official}: no barkscan metadata" in err and "barkscan.task" in err and "barkscan.architecture" in err


def test_partial_metadata_names_each_missing_key(tmp_path):
    partial = _tiny_onnx(tmp_path / "partial.onnx", {"barkscan.task": "holes", "barkscan.input_hw": "[64, 64]"})
    with pytest.raises(ModelError) as err:
        family_of(read_onnx(partial))
    msg = str(err.value)
    for key in ("barkscan.output_kind", "barkscan.architecture", "barkscan.class_names", "barkscan.extra.anchors"):
        assert key in msg
    assert "barkscan.input_hw" not in msg.split("lacks", 1)[1]
    other = _tiny_onnx(tmp_path / "other.onnx", {"barkscan.task": "depth"})
    with pytest.raises(ModelError, match=r"barkscan.task='depth'; rebuild knows holes, segmentation"):
        family_of(read_onnx(other))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(min_size=0, max_size=400))
def test_arbitrary_bytes_are_refused_with_a_model_error(tmp_path, data):
    path = tmp_path / "random.onnx"
    path.write_bytes(data)
    with pytest.raises(ModelError, match=str(path)):
        family_of(read_onnx(path))


# ------------------------------------------------------------------------------------- YOLOv7-tiny


def _ort_outputs(path: Path, inputs: list[np.ndarray]) -> list[np.ndarray]:
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    return [sess.run(None, {sess.get_inputs()[0].name: x})[0] for x in inputs]


def _rebuilt(path: Path, out: Path) -> dict:
    """The rebuilt model (BatchNorms calibrated on 2 sim inputs), its checkpoint, 4 parity inputs."""
    import torch

    from export.rebuild import calibrate_batchnorms, parity, rebuild, write_checkpoint

    torch.set_num_threads(2)
    r = rebuild(path)
    r = calibrate_batchnorms(r, r.family.inputs(r.shipped, 900, 2), "calibrated on 2 sim inputs")
    inputs = r.family.inputs(r.shipped, SEED, 4)
    return {"rebuilt": r, "inputs": inputs, "parity": parity(r.model, r.family, r.shipped, path, inputs),
            "ckpt": write_checkpoint(r, out)}


@pytest.fixture(scope="module")
def holes(tmp_path_factory):
    return _rebuilt(HOLES, tmp_path_factory.mktemp("rebuilt") / "holes.pt")


@pytest.mark.torch
@pytest.mark.slow
def test_rebuilt_yolo_computes_the_shipped_file(holes):
    import torch

    r, inputs = holes["rebuilt"], holes["inputs"]
    assert len(r.fused) == 55 and len(r.matches) == 125  # 55 conv+BN blocks, 3 head convs, 6 implicits, anchors
    shipped = _ort_outputs(HOLES, inputs)
    with torch.no_grad():
        ours = [r.family.forward(r.model, r.shipped, x)[0] for x in inputs]
    box = max(float(np.abs(a[..., :4] - b[..., :4]).max()) for a, b in zip(shipped, ours))
    score = max(float(np.abs(a[..., 4:] - b[..., 4:]).max()) for a, b in zip(shipped, ours))
    assert box < 1e-3 and score < 1e-5, (box, score)  # px of 320 px tiles, sigmoid scores
    assert holes["parity"].max_abs_diff < 1e-3 and holes["parity"].inputs == 4
    assert max(float(s[0, :, 4].max()) for s in shipped) > 0.5  # the tiles hold holes the model finds
    # the implicit add / multiply are the file's own tensors; the anchors its exact constants
    inits = {t.name: numpy_helper.to_array(t) for t in r.shipped.proto.graph.initializer}
    head = r.model.head
    assert np.array_equal(head.ia[1].implicit.detach().numpy(), inits["model.layers.77.ia.1.implicit"])
    assert np.array_equal(head.im[2].implicit.detach().numpy(), inits["model.layers.77.im.2.implicit"])
    levels = [m for m in r.matches if m.target == "layers.77.anchors"]
    assert sorted(m.row for m in levels) == [0, 1, 2]
    for m in levels:
        assert np.array_equal(head.anchors[m.row].numpy(), inits[m.onnx_name])
    # the comparison is sharp: one changed weight shows
    broken = copy.deepcopy(r.model)
    with torch.no_grad():
        broken.layers[2].conv.weight[0, 0, 0, 0] += 0.5
        moved = float(np.abs(r.family.forward(broken, r.shipped, inputs[0])[0] - shipped[0]).max())
    assert moved > 1e-2


@pytest.mark.torch
@pytest.mark.slow
def test_rebuilt_yolo_checkpoint_exports_to_the_shipped_outputs(holes, tmp_path):
    from export.yolo.export_tools import export_checkpoint

    out = tmp_path / "again.onnx"
    export_checkpoint(holes["ckpt"], out, "grid", (320, 320), batch=None)
    again, shipped = _ort_outputs(out, holes["inputs"]), _ort_outputs(HOLES, holes["inputs"])
    assert max(float(np.abs(a - b).max()) for a, b in zip(again, shipped)) < 1e-3
    meta = {p.key: p.value for p in onnx.load(str(out), load_external_data=False).metadata_props}
    ref = holes["rebuilt"].shipped.meta
    for key in ("output_kind", "input_hw", "class_names", "architecture", "extra.anchors", "extra.hole_px"):
        assert meta[f"barkscan.{key}"] == ref[key], key


@pytest.mark.torch
@pytest.mark.slow
def test_command_line_writes_a_checkpoint_the_trainer_reads(tmp_path, capsys):
    from export.yolo.train import load_checkpoint, model_from_checkpoint

    out = tmp_path / "rebuilt" / "holes.pt"
    rc = main(["export", "rebuild", "--onnx", str(HOLES), "--out", str(out), "--calib-inputs", "2",
               "--parity-inputs", "2", "--seed", str(SEED)])
    assert rc == 0
    report = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert report["task"] == "holes" and report["fused_batchnorms"] == 55 and report["max_abs_diff"] < 1e-3
    ckpt = load_checkpoint(out)
    assert ckpt["rebuilt_from"]["sha256"] == read_onnx(HOLES).sha256
    assert ckpt["rebuilt_from"]["batchnorm"] == "calibrated on 2 sim inputs (seed 900)"
    assert ckpt["hole_px"] == 6.9 and ckpt["model_kwargs"]["names"] == ("hole",)
    model = model_from_checkpoint(ckpt)
    bn = model.layers[0].bn
    assert float(bn.running_var.min()) > 0 and not bool((bn.running_mean == 0).all())  # calibrated, not identity


@pytest.mark.torch
@pytest.mark.slow
def test_metadata_of_another_architecture_names_the_first_differing_node(tmp_path):
    from export.rebuild import rebuild

    m = onnx.load(str(HOLES))
    for p in m.metadata_props:
        if p.key == "barkscan.class_names":
            p.value = json.dumps(["hole", "knot"])  # 2 classes: 21 head channels, the file has 18
    path = tmp_path / "two-classes.onnx"
    onnx.save(m, str(path))
    with pytest.raises(ModelError) as err:
        rebuild(path)
    msg = str(err.value)
    assert msg.startswith(f"{path}: architecture mismatch at node ")
    assert "'/model/layers.77/m.0/Conv' (Conv) input 1 'model.layers.77.m.0.weight'" in msg
    assert "[18, 128, 1, 1]" in msg and "[21, 128, 1, 1]" in msg


def _train_args(adder, argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    adder(p)
    return p.parse_args(argv)


@pytest.mark.torch
@pytest.mark.slow
def test_yolo_fine_tunes_from_the_rebuilt_checkpoint(holes, tmp_path):
    import torch

    from export.yolo import cli
    from export.yolo.train import load_checkpoint
    from sim.datasets import write_hole_dataset

    data = write_hole_dataset(tmp_path / "data", count=12, seed=7, tile_px=320, healthy_fraction=0.0,
                              tiles_per_render=6)
    out = tmp_path / "ft"
    argv = ["--data", str(data / "data.yaml"), "--out", str(out), "--init", str(holes["ckpt"]), "--img", "192",
            "--batch", "4", "--epochs", "1", "--iters-per-epoch", "2", "--warmup-iters", "1", "--threads", "2",
            "--optimizer", "adam", "--lr0", "0.001"]
    assert cli.run_train(_train_args(cli.add_train_arguments, argv)) == 0
    start, end = load_checkpoint(holes["ckpt"]), load_checkpoint(out / "last.pt")
    assert end["model_kwargs"]["anchors"] == start["model_kwargs"]["anchors"]  # the weights' anchors, not k-means
    assert len(end["history"]) == 1 and all(np.isfinite(end["history"][0]["loss"]))
    changed = [k for k, v in start["model"].items() if v.dtype.is_floating_point
               and not torch.equal(v, end["model"][k])]
    assert "layers.0.conv.weight" in changed and "layers.77.m.0.bias" in changed and len(changed) > 100
    with pytest.raises(InputError, match="exclude each other"):
        cli.run_train(_train_args(cli.add_train_arguments, argv + ["--resume", str(holes["ckpt"])]))


# ------------------------------------------------------------------------------------ LR-ASPP trunk


@pytest.fixture(scope="module")
def trunk(tmp_path_factory):
    return _rebuilt(TRUNK, tmp_path_factory.mktemp("rebuilt") / "trunk.pt")


@pytest.mark.torch
@pytest.mark.slow
def test_rebuilt_trunk_model_computes_the_shipped_file(trunk):
    import torch

    r, inputs = trunk["rebuilt"], trunk["inputs"]
    assert len(r.fused) == 47 and r.shipped.meta["input_hw"] == "[160, 128]"
    shipped = _ort_outputs(TRUNK, inputs)
    with torch.no_grad():
        ours = [r.family.forward(r.model, r.shipped, x)[0] for x in inputs]
    diff = max(float(np.abs(a - b).max()) for a, b in zip(shipped, ours))
    assert diff < 1e-4, diff  # logits
    assert all(((a > 0) == (b > 0)).mean() > 0.9999 for a, b in zip(shipped, ours))
    assert all(0.05 < (a > 0).mean() < 0.95 for a in shipped)  # a trunk and background in every frame
    # the head's scale branch and classifiers are the file's tensors
    inits = {t.name: numpy_helper.to_array(t) for t in r.shipped.proto.graph.initializer}
    head = r.model.classifier
    assert np.array_equal(head.scale[1].weight.detach().numpy(), inits["model.classifier.scale.1.weight"])
    assert np.array_equal(head.high_classifier.bias.detach().numpy(), inits["model.classifier.high_classifier.bias"])
    assert trunk["parity"].max_abs_diff < 1e-4


@pytest.mark.torch
@pytest.mark.slow
def test_rebuilt_trunk_checkpoint_exports_to_the_shipped_outputs(trunk, tmp_path):
    from export.segmentation.onnx_export import export_model, model_from_checkpoint
    from sim.render import random_frame

    model, info = model_from_checkpoint(trunk["ckpt"])
    images = [random_frame(SEED + k, scale=0.25).rgb for k in range(2)]
    out = tmp_path / "again.onnx"
    _, gate = export_model(model, info, out, images, "rebuilt")
    assert gate.max_abs_diff < 1e-3
    again, shipped = _ort_outputs(out, trunk["inputs"]), _ort_outputs(TRUNK, trunk["inputs"])
    assert max(float(np.abs(a - b).max()) for a, b in zip(again, shipped)) < 1e-4
    meta = {p.key: p.value for p in onnx.load(str(out)).metadata_props}
    for key in ("input_hw", "mean", "std", "class_names", "architecture", "extra.epoch"):
        assert meta[f"barkscan.{key}"] == trunk["rebuilt"].shipped.meta[key], key


@pytest.mark.torch
@pytest.mark.slow
def test_trunk_model_fine_tunes_from_the_rebuilt_checkpoint(trunk, tmp_path):
    import torch

    from export.segmentation import cli
    from export.segmentation.train import load_checkpoint
    from sim.datasets import write_segmentation_dataset

    data = write_segmentation_dataset(tmp_path / "data", count=10, seed=3)
    out = tmp_path / "ft"
    argv = ["--data", str(data), "--out", str(out), "--init", str(trunk["ckpt"]), "--size", "160x128",
            "--epochs", "1", "--batch", "4", "--steps-per-epoch", "2", "--threads", "2"]
    assert cli.run_train(_train_args(cli.add_train_arguments, argv)) == 0
    start, end = load_checkpoint(trunk["ckpt"]), load_checkpoint(out / "last.pt")
    changed = [k for k, v in start["model"].items() if v.dtype.is_floating_point
               and not torch.equal(v, end["model"][k])]
    assert "backbone.0.0.weight" in changed and "classifier.high_classifier.bias" in changed and len(changed) > 100
    assert np.isfinite(end["history"][0]["loss"]) and end["history"][0]["val_miou"] > 0.5
