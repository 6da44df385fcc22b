"""The plain-torch trunk models: torchvision-compatible names and shapes, tiny builds, learning."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")

from export.segmentation.models import build_model, load_weights  # noqa: E402
from runtime.errors import ModelError  # noqa: E402

pytestmark = pytest.mark.torch


def _bn(prefix: str, c: int) -> dict[str, tuple]:
    return {f"{prefix}.weight": (c,), f"{prefix}.bias": (c,), f"{prefix}.running_mean": (c,),
            f"{prefix}.running_var": (c,), f"{prefix}.num_batches_tracked": ()}


def torchvision_deeplabv3_resnet50_keys(aux: bool, nc: int = 1) -> dict[str, tuple]:
    """The state_dict layout of torchvision's deeplabv3_resnet50 (docs/interop.md section 2), key -> shape."""
    k = {"backbone.conv1.weight": (64, 3, 7, 7), **_bn("backbone.bn1", 64)}
    inplanes = 64
    for li, (planes, blocks) in enumerate([(64, 3), (128, 4), (256, 6), (512, 3)], start=1):
        for i in range(blocks):
            p = f"backbone.layer{li}.{i}"
            k[f"{p}.conv1.weight"] = (planes, inplanes, 1, 1)
            k.update(_bn(f"{p}.bn1", planes))
            k[f"{p}.conv2.weight"] = (planes, planes, 3, 3)
            k.update(_bn(f"{p}.bn2", planes))
            k[f"{p}.conv3.weight"] = (planes * 4, planes, 1, 1)
            k.update(_bn(f"{p}.bn3", planes * 4))
            if i == 0:
                k[f"{p}.downsample.0.weight"] = (planes * 4, inplanes, 1, 1)
                k.update(_bn(f"{p}.downsample.1", planes * 4))
            inplanes = planes * 4
    a = "classifier.0.convs"
    k[f"{a}.0.0.weight"] = (256, 2048, 1, 1)
    k.update(_bn(f"{a}.0.1", 256))
    for r in (1, 2, 3):
        k[f"{a}.{r}.0.weight"] = (256, 2048, 3, 3)
        k.update(_bn(f"{a}.{r}.1", 256))
    k[f"{a}.4.1.weight"] = (256, 2048, 1, 1)
    k.update(_bn(f"{a}.4.2", 256))
    k["classifier.0.project.0.weight"] = (256, 1280, 1, 1)
    k.update(_bn("classifier.0.project.1", 256))
    k["classifier.1.weight"] = (256, 256, 3, 3)
    k.update(_bn("classifier.2", 256))
    k["classifier.4.weight"], k["classifier.4.bias"] = (nc, 256, 1, 1), (nc,)
    if aux:
        k["aux_classifier.0.weight"] = (256, 1024, 3, 3)
        k.update(_bn("aux_classifier.1", 256))
        k["aux_classifier.4.weight"], k["aux_classifier.4.bias"] = (nc, 256, 1, 1), (nc,)
    return k


def _state(keys: dict[str, tuple]) -> dict:
    g = torch.Generator().manual_seed(0)
    return {n: (torch.tensor(7) if s == () else torch.randn(s, generator=g) * 0.01) for n, s in keys.items()}


@pytest.mark.parametrize("aux, count", [(False, 362), (True, 370)])
def test_torchvision_deeplabv3_state_dict_loads_strict(aux, count):
    keys = torchvision_deeplabv3_resnet50_keys(aux)
    assert len(keys) == count
    model = build_model("deeplabv3", aux_loss=aux)
    assert {n: tuple(t.shape) for n, t in model.state_dict().items()} == keys
    state = _state(keys)
    model.load_state_dict(state, strict=True)
    assert torch.equal(model.state_dict()["classifier.4.weight"], state["classifier.4.weight"])
    if aux:  # a thesis checkpoint with the aux head also loads into the export model, which has none
        plain = build_model("deeplabv3")
        load_weights(plain, "deeplabv3", state, "thesis.pth")
        key = "backbone.layer4.2.conv3.weight"
        assert torch.equal(plain.state_dict()[key], state[key])


def test_lraspp_has_torchvision_names_and_shapes():
    sd = {n: tuple(t.shape) for n, t in build_model("lraspp").state_dict().items()}
    assert len(sd) == 319
    expect = {
        "backbone.0.0.weight": (16, 3, 3, 3),
        "backbone.1.block.0.0.weight": (16, 1, 3, 3),  # first block: no expansion, depthwise first
        "backbone.4.block.2.fc1.weight": (24, 72, 1, 1),  # squeeze-excitation of block 4
        "backbone.13.block.1.0.weight": (672, 1, 5, 5),  # dilated depthwise of the last stage
        "backbone.16.0.weight": (960, 160, 1, 1),
        "classifier.cbr.0.weight": (128, 960, 1, 1),
        "classifier.scale.1.weight": (128, 960, 1, 1),
        "classifier.low_classifier.weight": (1, 40, 1, 1),
        "classifier.high_classifier.weight": (1, 128, 1, 1),
    }
    for name, shape in expect.items():
        assert sd[name] == shape, name
    assert sorted(k for k in sd if k.startswith("classifier.")) == sorted(
        ["classifier.cbr.0.weight", "classifier.scale.1.weight", "classifier.low_classifier.weight",
         "classifier.low_classifier.bias", "classifier.high_classifier.weight", "classifier.high_classifier.bias"]
        + [f"classifier.cbr.1.{s}" for s in ("weight", "bias", "running_mean", "running_var", "num_batches_tracked")])


@pytest.mark.parametrize("arch, kwargs", [("lraspp", {}), ("lraspp", {"width_mult": 0.35}),
                                          ("deeplabv3", {}), ("deeplabv3", {"aux_loss": True})])
def test_models_build_and_run_at_a_tiny_size(arch, kwargs):
    model = build_model(arch, **kwargs).eval()
    with torch.no_grad():
        out = model(torch.zeros(1, 3, 64, 48))
    assert out["out"].shape == (1, 1, 64, 48)
    assert ("aux" in out) == bool(kwargs.get("aux_loss"))


def test_wrong_architecture_weights_are_a_clear_error():
    lr = build_model("lraspp", width_mult=0.35)
    with pytest.raises(ModelError, match="ck.pt: checkpoint holds a 'deeplabv3' model, not 'lraspp'"):
        load_weights(lr, "lraspp", _state(torchvision_deeplabv3_resnet50_keys(False)), "ck.pt")
    with pytest.raises(ModelError, match="wrong shape for 'lraspp'"):
        load_weights(lr, "lraspp", build_model("lraspp").state_dict(), "ck.pt")
    with pytest.raises(ModelError, match="unknown segmentation architecture 'unet'"):
        build_model("unet")


def test_a_few_training_steps_reduce_the_loss():
    from export.segmentation.train import loss_fn

    torch.manual_seed(0)
    model = build_model("lraspp", width_mult=0.35).train()
    x = torch.randn(4, 3, 64, 48) * 0.3
    y = torch.zeros(4, 1, 64, 48)
    y[:, :, :, 16:32] = 1.0
    x[:, 0, :, 16:32] += 1.5  # the "trunk" is redder
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(12):
        loss = loss_fn(model(x)["out"], y, dice_weight=0.5)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.7 * losses[0]
