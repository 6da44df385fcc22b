"""Train (a smoke run) -> export -> parity -> contract -> runtime stage, on real files in tmp_path.

CI never trains for real: two steps at 64x48 are enough to exercise checkpoints, resume and
the export path; the numbers that matter are measured for the model card.
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

from export.segmentation import cli  # noqa: E402
from export.segmentation.coco import load_coco, read_rgb  # noqa: E402
from export.segmentation.models import build_model  # noqa: E402
from export.segmentation.onnx_export import model_from_checkpoint, parity_gate  # noqa: E402
from runtime.errors import InputError, ModelError  # noqa: E402
from runtime.inference.session import open_session  # noqa: E402
from runtime.stages.segmentation import Preprocessing, SegmentationConfig, TrunkSegmenter  # noqa: E402
from tests.support.segmentation_data import write_dataset  # noqa: E402

pytestmark = pytest.mark.torch


def _args(adder, argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    adder(p)
    return p.parse_args(argv)


def _train(data: Path, out: Path, *extra: str) -> int:
    argv = ["--data", str(data), "--out", str(out), "--size", "64x48", "--epochs", "1", "--batch", "4",
            "--steps-per-epoch", "2", "--threads", "1", *extra]
    return cli.run_train(_args(cli.add_train_arguments, argv))


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("seg")
    data = write_dataset(root / "data", n=12, kind="rle", hw=(96, 80))
    ck = root / "ck"
    assert _train(data, ck) == 0
    assert _train(data, ck, "--epochs", "2", "--resume") == 0
    out = root / "models" / "trunk-test.onnx"
    argv = [str(ck / "last.pt"), "--out", str(out), "--parity-images", "2", "--int8", "--calib-images", "4",
            "--card",
            "--extra-test", str(data)]
    assert cli.run_export(_args(cli.add_export_arguments, argv)) == 0
    return {"data": data, "ck": ck, "onnx": out}


@pytest.mark.slow
def test_training_writes_checkpoints_and_resumes(trained):
    ckpt = torch.load(trained["ck"] / "last.pt", weights_only=False)
    assert ckpt["epoch"] == 2 and [h["epoch"] for h in ckpt["history"]] == [1, 2]
    assert ckpt["arch"] == "lraspp" and ckpt["input_hw"] == [64, 48]
    assert (trained["ck"] / "best.pt").is_file() and (trained["ck"] / "history.json").is_file()
    assert all(np.isfinite(h["loss"]) and 0 <= h["val_miou"] <= 1 for h in ckpt["history"])


@pytest.mark.slow
def test_fine_tuning_starts_from_given_weights(tmp_path, trained):
    assert _train(trained["data"], tmp_path / "ft", "--init", str(trained["ck"] / "last.pt")) == 0
    ckpt = torch.load(tmp_path / "ft" / "last.pt", weights_only=False)
    assert ckpt["config"]["init"] == str(trained["ck"] / "last.pt") and ckpt["epoch"] == 1
    with pytest.raises(ModelError, match="weights are lraspp .* not lraspp"):
        _train(trained["data"], tmp_path / "ft2", "--init", str(trained["ck"] / "last.pt"), "--width-mult", "0.5")


@pytest.mark.slow
def test_export_writes_the_contract_and_passes_parity(trained):
    loaded = open_session(trained["onnx"], threads=1)
    c = loaded.contract
    assert c.task == "segmentation" and c.output_kind == "binary_logits"
    assert (c.input_name, c.output_name) == ("images", "out") == (loaded.input_names[0], loaded.output_names[0])
    assert c.input_hw == (64, 48) and c.class_names == ("trunk",) and c.color == "RGB"
    assert c.mean == (0.485, 0.456, 0.406) and c.std == (0.229, 0.224, 0.225)
    assert "LR-ASPP MobileNetV3-Large" in c.architecture and "split 80/10/10" in c.training_data
    assert c.git_revision and c.date.endswith("Z")
    model = onnx.load(str(trained["onnx"]))
    assert min(op.version for op in model.opset_import if op.domain in ("", "ai.onnx")) >= 17
    x = np.zeros((1, 3, 64, 48), np.float32)
    assert loaded.session.run(["out"], {"images": x})[0].shape == (1, 1, 64, 48)
    assert not list(trained["onnx"].parent.glob("*.partial.onnx"))


@pytest.mark.slow
def test_exported_model_runs_in_the_runtime_stage(trained):
    seg = TrunkSegmenter(SegmentationConfig(model=trained["onnx"], threads=1, min_coverage=0.0))
    s = load_coco(trained["data"]).samples[0]
    t = seg(read_rgb(s.path))
    assert t.mask.shape == (s.height, s.width)


@pytest.mark.slow
def test_int8_variant_and_card(trained):
    q = trained["onnx"].with_name("trunk-test-int8.onnx")
    c = open_session(q, threads=1).contract
    assert c.task == "segmentation" and "int8 static QDQ" in c.extra["quantization"]
    ops = {n.op_type for n in onnx.load(str(q)).graph.node}
    assert {"QuantizeLinear", "DequantizeLinear"} <= ops
    card = trained["onnx"].with_suffix(".md").read_text()
    assert "SYNTHETIC" in card and "mIoU" in card and "int8" in card and "ms" in card
    assert "| data | 12 |" in card and "Extra test sets" in card  # the whole extra dataset scored too


@pytest.mark.slow
def test_parity_failure_fails_the_export_and_leaves_no_file(tmp_path, trained):
    imgs = [read_rgb(s.path) for s in load_coco(trained["data"]).samples[:2]]
    prep = Preprocessing(input_hw=(64, 48))
    model, _ = model_from_checkpoint(trained["ck"] / "last.pt")
    candidate, out = tmp_path / "m.partial.onnx", tmp_path / "m.onnx"
    shutil.copy(trained["onnx"], candidate)
    torch.manual_seed(1)
    other = build_model("lraspp").eval()  # a different network than the one in the file
    with pytest.raises(ModelError, match="m.onnx: parity check failed: max .logit diff"):
        parity_gate(other, candidate, out, imgs, prep)
    assert not out.exists() and not candidate.exists()
    shutil.copy(trained["onnx"], candidate)
    with pytest.raises(ModelError, match="parity check failed"):  # the same network, impossible limit
        parity_gate(model, candidate, out, imgs, prep, max_abs=-1.0)
    assert not list(tmp_path.iterdir())
    shutil.copy(trained["onnx"], candidate)
    assert parity_gate(model, candidate, out, imgs, prep).min_mask_iou >= 0.999 and out.is_file()


@pytest.mark.slow
def test_wrong_architecture_checkpoint_is_a_clear_error(tmp_path, trained):
    with pytest.raises(ModelError, match="holds a 'lraspp' model, not 'deeplabv3'"):
        model_from_checkpoint(trained["ck"] / "best.pt", arch="deeplabv3")
    bare = tmp_path / "bare.pth"
    torch.save(build_model("lraspp", width_mult=0.35).state_dict(), bare)
    with pytest.raises(ModelError, match="bare.pth: .*wrong shape for 'lraspp'"):
        model_from_checkpoint(bare)
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(ModelError, match="junk.pt: not a readable torch checkpoint"):
        model_from_checkpoint(junk)
    with pytest.raises(ModelError, match="checkpoint not found"):
        model_from_checkpoint(tmp_path / "absent.pt")


@pytest.mark.slow
def test_resume_with_another_architecture_is_refused(tmp_path, trained):
    with pytest.raises(ModelError, match="holds a 'lraspp' model, not 'deeplabv3'"):
        _train(trained["data"], trained["ck"], "--arch", "deeplabv3", "--resume", "--epochs", "3")


def test_bad_data_is_a_clear_error(tmp_path):
    with pytest.raises(InputError, match="dataset not found"):
        _train(tmp_path / "nothing", tmp_path / "ck")
    data = write_dataset(tmp_path / "d", n=4)
    (data / "images" / "001.png").unlink()
    with pytest.raises(InputError, match="images named there are absent"):
        _train(data, tmp_path / "ck")
    with pytest.raises(SystemExit):
        _args(cli.add_train_arguments, ["--data", "x", "--out", "y", "--size", "100x7"])


def test_bare_torchvision_state_dict_is_recognised(tmp_path):
    """A thesis-style checkpoint (torch.save(torchvision_model.state_dict())) with the aux head."""
    src = build_model("deeplabv3", aux_loss=True)
    path = tmp_path / "thesis.pth"
    torch.save(src.state_dict(), path)
    model, info = model_from_checkpoint(path, input_hw=(96, 80))
    assert info["arch"] == "deeplabv3" and info["input_hw"] == [96, 80]
    assert model.aux_classifier is None
    assert torch.equal(model.state_dict()["classifier.4.weight"], src.state_dict()["classifier.4.weight"])
    with pytest.raises(ModelError, match="holds a 'deeplabv3' model, not 'lraspp'"):
        model_from_checkpoint(path, arch="lraspp")
