"""Official WongKinYiu/yolov7 checkpoints both ways (export/yolo/official.py), checked without the
official code against the structure of its cfg/training/yolov7-tiny.yaml, written below as data
(layer, from, module, args), and the round trip: our checkpoint -> official format -> imported back ->
our ONNX export -> the runtime gives the shipped file's detections."""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

torch = pytest.importorskip("torch")

from barkscan.cli import main  # noqa: E402
from export.yolo.model import build  # noqa: E402
from export.yolo.official import (  # noqa: E402
    anchors_from_official,
    anchors_to_official,
    import_official,
    official_state_dict,
    read_official,
    to_official,
    write_official_checkpoint,
)
from runtime.errors import ModelError  # noqa: E402

pytestmark = pytest.mark.torch

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "models" / "holes-yolov7-tiny.onnx"

# cfg/training/yolov7-tiny.yaml (WongKinYiu/yolov7 a207844), one row per layer: from, module, args
# (Conv: c2, k, s; SP: k), every Conv with nn.LeakyReLU(0.1); IDetect's args are [nc, anchors]
CFG = """
-1 Conv 32,3,2 | -1 Conv 64,3,2 | -1 Conv 32,1,1 | -2 Conv 32,1,1 | -1 Conv 32,3,1 | -1 Conv 32,3,1
-1,-2,-3,-4 Concat | -1 Conv 64,1,1 | -1 MP | -1 Conv 64,1,1 | -2 Conv 64,1,1 | -1 Conv 64,3,1 | -1 Conv 64,3,1
-1,-2,-3,-4 Concat | -1 Conv 128,1,1 | -1 MP | -1 Conv 128,1,1 | -2 Conv 128,1,1 | -1 Conv 128,3,1
-1 Conv 128,3,1 | -1,-2,-3,-4 Concat | -1 Conv 256,1,1 | -1 MP | -1 Conv 256,1,1 | -2 Conv 256,1,1
-1 Conv 256,3,1 | -1 Conv 256,3,1 | -1,-2,-3,-4 Concat | -1 Conv 512,1,1
-1 Conv 256,1,1 | -2 Conv 256,1,1 | -1 SP 5 | -2 SP 9 | -3 SP 13 | -1,-2,-3,-4 Concat | -1 Conv 256,1,1
-1,-7 Concat | -1 Conv 256,1,1 | -1 Conv 128,1,1 | -1 nn.Upsample | 21 Conv 128,1,1 | -1,-2 Concat
-1 Conv 64,1,1 | -2 Conv 64,1,1 | -1 Conv 64,3,1 | -1 Conv 64,3,1 | -1,-2,-3,-4 Concat | -1 Conv 128,1,1
-1 Conv 64,1,1 | -1 nn.Upsample | 14 Conv 64,1,1 | -1,-2 Concat | -1 Conv 32,1,1 | -2 Conv 32,1,1
-1 Conv 32,3,1 | -1 Conv 32,3,1 | -1,-2,-3,-4 Concat | -1 Conv 64,1,1 | -1 Conv 128,3,2 | -1,47 Concat
-1 Conv 64,1,1 | -2 Conv 64,1,1 | -1 Conv 64,3,1 | -1 Conv 64,3,1 | -1,-2,-3,-4 Concat | -1 Conv 128,1,1
-1 Conv 256,3,2 | -1,37 Concat | -1 Conv 128,1,1 | -2 Conv 128,1,1 | -1 Conv 128,3,1 | -1 Conv 128,3,1
-1,-2,-3,-4 Concat | -1 Conv 256,1,1 | 57 Conv 128,3,1 | 65 Conv 256,3,1 | 73 Conv 512,3,1 | 74,75,76 IDetect
"""
TYPES = {"Conv": "models.common.Conv", "MP": "models.common.MP", "SP": "models.common.SP",
         "Concat": "models.common.Concat", "nn.Upsample": "torch.nn.modules.upsampling.Upsample",
         "IDetect": "models.yolo.IDetect"}
BACKBONE = 29  # the cfg's backbone: layers 0..28


def _cfg_rows():
    rows = []
    for cell in CFG.replace("\n", " | ").split("|"):
        parts = cell.split()
        if not parts:
            continue
        f = [int(v) for v in parts[0].split(",")]
        args = [int(v) for v in parts[2].split(",")] if len(parts) > 2 else []
        rows.append((f[0] if len(f) == 1 else f, parts[1], args))
    return rows


def _expected_shapes(nc: int = 1, na: int = 3) -> dict[str, tuple[int, ...]]:
    """The official model's state_dict keys and shapes, derived from the cfg rows as parse_model does."""
    rows = _cfg_rows()
    assert len(rows) == 78
    ch: list[int] = []
    out: dict[str, tuple[int, ...]] = {}
    for i, (f, module, args) in enumerate(rows):
        srcs = [f] if isinstance(f, int) else f
        cins = [ch[s] if s >= 0 else (ch[i + s] if i else 3) for s in srcs] if i else [3]
        if module == "Conv":
            c2, k = args[0], args[1]
            out[f"model.{i}.conv.weight"] = (c2, cins[0], k, k)
            for name in ("weight", "bias", "running_mean", "running_var"):
                out[f"model.{i}.bn.{name}"] = (c2,)
            out[f"model.{i}.bn.num_batches_tracked"] = ()
            ch.append(c2)
        elif module == "Concat":
            ch.append(sum(cins))
        elif module == "IDetect":
            no = na * (nc + 5)
            out[f"model.{i}.anchors"] = (3, na, 2)
            out[f"model.{i}.anchor_grid"] = (3, 1, na, 1, 1, 2)
            for j, c in enumerate(cins):
                out[f"model.{i}.m.{j}.weight"] = (no, c, 1, 1)
                out[f"model.{i}.m.{j}.bias"] = (no,)
                out[f"model.{i}.ia.{j}.implicit"] = (1, c, 1, 1)
                out[f"model.{i}.im.{j}.implicit"] = (1, no, 1, 1)
            ch.append(0)
        else:  # MP, SP, nn.Upsample keep the channels
            ch.append(cins[0])
    return out


ANCHORS = ((4.4, 4.4, 5.0, 5.0, 5.5, 5.5), (4.4, 8.0, 6.1, 6.1, 6.9, 6.9), (7.9, 7.9, 9.7, 9.7, 14.9, 14.9))


@pytest.fixture(scope="module")
def ours():
    torch.manual_seed(0)
    return build("yolov7-tiny", nc=1, anchors=ANCHORS).eval()


def _checkpoint(model, hole_px=6.9) -> dict:
    state = {k: v.clone() for k, v in model.state_dict().items()}
    kwargs = dict(arch="yolov7-tiny", nc=1, anchors=[tuple(r) for r in ANCHORS], names=("hole",), image_px=320)
    return {"model_kwargs": kwargs, "model": state, "ema": state, "hole_px": hole_px, "data": "unit test"}


def test_official_model_has_the_cfg_structure(ours):
    off = to_official(ours)
    rows = _cfg_rows()
    assert type(off).__module__ == "models.yolo" and type(off).__name__ == "Model"
    assert len(off.model) == len(rows)
    for i, ((f, module, _), layer) in enumerate(zip(rows, off.model)):
        assert (layer.i, layer.f, layer.type) == (i, f, TYPES[module]), i
        assert layer.np == sum(p.numel() for p in layer.parameters())
        if module == "Conv":
            assert isinstance(layer.act, torch.nn.LeakyReLU) and layer.act.negative_slope == 0.1
            assert (layer.bn.eps, layer.bn.momentum) == (1e-3, 0.03)  # as the official initialize_weights sets
    got = {k: tuple(v.shape) for k, v in off.state_dict().items()}
    assert got == _expected_shapes()
    # the yaml that train.py rebuilds the model from: the cfg's rows, our class count and pixel anchors
    cfg = off.yaml
    assert (cfg["nc"], cfg["depth_multiple"], cfg["width_multiple"], cfg["ch"]) == (1, 1.0, 1.0, 3)
    assert len(cfg["backbone"]) == BACKBONE and len(cfg["head"]) == len(rows) - BACKBONE
    for (f, module, args), (yf, n, ym, yargs) in zip(rows, cfg["backbone"] + cfg["head"]):
        assert (yf, n, ym) == (f, 1, module)
        if module == "Conv":
            assert yargs == [*args, None, 1, "nn.LeakyReLU(0.1)"]
    assert cfg["head"][-1][3] == ["nc", "anchors"] and cfg["anchors"] == [list(r) for r in ANCHORS]
    head = off.model[77]
    assert (head.nc, head.no, head.nl, head.na) == (1, 6, 3, 3) and head.stride.tolist() == [8.0, 16.0, 32.0]
    assert off.stride.tolist() == [8.0, 16.0, 32.0] and off.names == ["hole"]
    # the save list parse_model makes: every layer a later one reads by index
    assert off.save == sorted(x % i for i, (f, _, _) in enumerate(rows) for x in ([f] if isinstance(f, int) else f)
                              if x != -1)


def test_state_dict_keys_differ_only_in_the_anchor_convention(ours):
    mine = ours.state_dict()
    official = official_state_dict(mine)
    assert set(official) == set(_expected_shapes())
    renamed = {"model." + k[len("layers."):] for k in mine}
    assert len(mine) == 344 and len(renamed & set(official)) == 343  # all but our stride buffer
    assert renamed - set(official) == {"model.77.stride"} and set(official) - renamed == {"model.77.anchor_grid"}


@pytest.mark.slow
@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(0.5, 600.0, allow_nan=False, width=32), min_size=18, max_size=18))
def test_anchor_conversion_round_trips(values):
    px = torch.tensor(values, dtype=torch.float32).view(3, 3, 2)
    anchors, grid = anchors_to_official(px)
    assert grid.shape == (3, 1, 3, 1, 1, 2)
    torch.testing.assert_close(anchors * torch.tensor([8.0, 16.0, 32.0]).view(3, 1, 1), px, rtol=1e-6, atol=1e-5)
    torch.testing.assert_close(grid.view(3, 3, 2), px, rtol=0, atol=0)
    torch.testing.assert_close(anchors_from_official(anchors, grid), px, rtol=0, atol=0)
    torch.testing.assert_close(anchors_from_official(anchors), px, rtol=1e-6, atol=1e-4)  # from anchors alone
    torch.testing.assert_close(anchors_from_official(anchors.half(), grid.half()), px, rtol=1e-3, atol=1e-2)


def test_anchor_grid_that_is_not_anchors_times_stride_is_refused():
    px = torch.tensor(ANCHORS).view(3, 3, 2)
    anchors, grid = anchors_to_official(px)
    with pytest.raises(ModelError, match="anchor_grid .* is not anchors x stride"):
        anchors_from_official(anchors * 2, grid)


@pytest.mark.slow  # writes and reads two 24 MB models
def test_written_checkpoint_names_the_official_classes(ours, tmp_path):
    import sys

    path = write_official_checkpoint(_checkpoint(ours), tmp_path / "best.pt")
    assert "models" not in sys.modules and "models.yolo" not in sys.modules  # only while saving
    # without the official code, a plain load fails on exactly the official module path
    with pytest.raises(ModuleNotFoundError, match="models"):
        torch.load(path, map_location="cpu", weights_only=False)
    ckpt = read_official(path)
    assert ckpt["optimizer"] is None and ckpt["epoch"] == -1 and ckpt["updates"] == 0
    for key in ("model", "ema"):
        m = ckpt[key]
        assert f"{type(m).__module__}.{type(m).__name__}" == "models.yolo.Model"
        assert f"{type(m.model[0]).__module__}.{type(m.model[0]).__name__}" == "models.common.Conv"
        assert not any(p.requires_grad for p in m.parameters())  # official IDetect.fuse edits them in place
        np.testing.assert_allclose(m.model[77].anchor_grid.view(3, 6).numpy(), ANCHORS, rtol=1e-6)
        np.testing.assert_allclose(m.model[77].anchors.view(3, 6).numpy(),
                                   np.array(ANCHORS) / np.array([[8], [16], [32]]), rtol=1e-6)
    assert ckpt["barkscan"]["hole_px"] == 6.9


@pytest.mark.slow
def test_import_restores_our_weights_and_anchors(ours, tmp_path):
    path = write_official_checkpoint(_checkpoint(ours), tmp_path / "best.pt")
    back = import_official(path)
    assert back["model_kwargs"]["nc"] == 1 and back["model_kwargs"]["names"] == ("hole",)
    assert back["hole_px"] == 6.9
    mine = ours.state_dict()
    assert set(back["ema"]) == set(mine)
    for k, v in mine.items():
        assert torch.equal(back["ema"][k], v), k
    x = torch.rand(1, 3, 64, 64, generator=torch.Generator().manual_seed(1))
    m = build(**back["model_kwargs"]).eval()
    m.load_state_dict(back["ema"])
    with torch.no_grad():
        for a, b in zip(m(x), ours(x)):
            assert torch.equal(a, b)


def test_import_of_a_plain_official_state_dict(ours, tmp_path):
    state = {k: v.half() if v.is_floating_point() else v for k, v in official_state_dict(ours.state_dict()).items()}
    sgd = torch.optim.SGD(ours.parameters(), lr=0.01, momentum=0.9)
    # as train.py saves it: numpy best_fitness (protocol-2 bytes via _codecs.encode), an optimizer state
    torch.save({"epoch": 3, "best_fitness": np.array([0.42]), "model": state, "optimizer": sgd.state_dict(),
                "training_results": "x", "wandb_id": None}, tmp_path / "sd.pt")
    torch.save(state, tmp_path / "bare.pt")
    for name in ("sd.pt", "bare.pt"):
        back = import_official(tmp_path / name, hole_px=7.5)
        assert back["hole_px"] == 7.5 and back["model_kwargs"]["names"] == ("0",)  # official default names
        got = torch.tensor(back["model_kwargs"]["anchors"])
        torch.testing.assert_close(got, torch.tensor(ANCHORS), rtol=1e-3, atol=1e-2)


def test_another_architecture_is_refused_by_its_keys(ours, tmp_path):
    state = official_state_dict(ours.state_dict())
    state["model.10.conv.weight"] = torch.zeros(64, 32, 3, 3)  # not the cfg's 1x1 from 64 channels
    del state["model.12.bn.bias"]
    torch.save({"model": state}, tmp_path / "other.pt")
    with pytest.raises(ModelError, match=r"not the cfg/training/yolov7-tiny.yaml architecture: 1 missing "
                                         r"\(e.g. layers.12.bn.bias\); 1 of another shape"):
        import_official(tmp_path / "other.pt")


class _Exploit:
    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


def test_a_pickle_that_would_run_code_is_refused_unrun(tmp_path):
    marker = tmp_path / "ran"
    torch.save({"model": _Exploit(marker)}, tmp_path / "evil.pt")
    with pytest.raises(ModelError, match=r"refusing to load the global (posix|os|nt)\.system"):
        import_official(tmp_path / "evil.pt")
    assert not marker.exists()
    legacy = tmp_path / "legacy.pt"  # the pre-zip format goes through the same unpickler
    with open(legacy, "wb") as fh:
        pickle.dump(_Exploit(marker), fh, protocol=2)
    with pytest.raises(ModelError, match="refusing to load the global|not a readable torch checkpoint"):
        import_official(legacy)
    assert not marker.exists()


def test_command_line_needs_a_source_and_something_to_write(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:  # argparse's own error: one line, status 2
        main(["export", "holes", "--out", str(tmp_path / "x.onnx")])
    assert exc.value.code == 2
    assert "one of the arguments --weights --from-official is required" in capsys.readouterr().err
    assert main(["export", "holes", "--from-official", str(tmp_path / "none.pt"),
                 "--official-checkpoint", str(tmp_path / "o.pt")]) == 2
    assert "--official-checkpoint needs --weights" in capsys.readouterr().err


@pytest.mark.slow
def test_round_trip_through_the_official_format_gives_the_shipped_detections(tmp_path, capsys):
    """Our checkpoint (rebuilt from the shipped ONNX) -> official-format checkpoint -> imported back ->
    our ONNX export in the shipped layout -> the runtime finds the same holes as with the shipped file."""
    from export.rebuild import rebuild, write_checkpoint
    from runtime.records import TrunkMask
    from runtime.stages.holes.yolo import YoloConfig, YoloHoleDetector
    from sim.render import random_frame

    torch.set_num_threads(2)
    ours = write_checkpoint(rebuild(SHIPPED), tmp_path / "ours.pt")
    official = tmp_path / "official" / "best.pt"
    assert main(["export", "holes", "--weights", str(ours), "--official-checkpoint", str(official)]) == 0
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1]) == {"official_checkpoint": str(official)}
    again = tmp_path / "again.onnx"
    assert main(["export", "holes", "--from-official", str(official), "--out", str(again), "--grid",
                 "--dynamic-batch", "--img-size", "320", "--checkpoint-out", str(tmp_path / "imported.pt")]) == 0
    written = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert written["fp32"] == str(again)
    from export.yolo.train import load_checkpoint  # the checkpoint `barkscan train holes --init` reads

    imported = load_checkpoint(written["checkpoint"])
    assert imported["model_kwargs"]["arch"] == "yolov7-tiny" and imported["hole_px"] == 6.9

    frame = random_frame(4, state="infested")
    ys, xs = np.nonzero(frame.trunk_mask)
    cy, cx = int(np.median(ys)), int(np.median(xs))
    y0, x0 = max(0, cy - 300), max(0, cx - 300)
    rgb = np.ascontiguousarray(frame.rgb[y0:y0 + 600, x0:x0 + 600])
    mask = frame.trunk_mask[y0:y0 + 600, x0:x0 + 600]
    trunk = TrunkMask(mask, (0, 0, mask.shape[1], mask.shape[0]), float(mask.shape[1]), float(mask.shape[0]),
                      float(mask.mean()))
    found = {}
    for name, path in (("shipped", SHIPPED), ("again", again)):
        # squares for both: the round trip writes a fixed 320 x 320 file, the shipped one is of dynamic size
        det = YoloHoleDetector(YoloConfig(model=path, conf_threshold=0.25, fit_tiles=False))
        assert det.layout.hole_px == 6.9 and det.layout.kind == "yolov7_grid" and det.layout.batch is None
        found[name] = det(rgb, trunk, hole_radius_px=4.53)  # 2.5 mm at 2 m: scale 6.9 / 9.06
    a, b = found["shipped"], found["again"]
    assert len(a) >= 5  # the frame has holes, and the model finds them
    assert len(b) == len(a)
    np.testing.assert_allclose(b.circles, a.circles, atol=1e-2)
    np.testing.assert_allclose(b.score, a.score, atol=1e-4)
