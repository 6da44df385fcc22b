"""Training side of the YOLOv7 hole detector on a small YOLO-format dataset written here:
loss goes down, resume continues exactly, anchors fit the holes, bad datasets are clear errors."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

torch = pytest.importorskip("torch")

from export.yolo.anchors import anchor_fitness, kmeans_anchors  # noqa: E402
from export.yolo.dataset import Augment, TrainView, load_data_yaml, load_split, read_labels  # noqa: E402
from export.yolo.loss import LossGains, YoloLoss, bbox_ciou  # noqa: E402
from export.yolo.metrics import Evaluator  # noqa: E402
from export.yolo.model import build  # noqa: E402
from export.yolo.train import TrainSettings, load_checkpoint, train  # noqa: E402
from runtime.errors import InputError  # noqa: E402

pytestmark = pytest.mark.torch


def write_dataset(root: Path, counts=(6, 2), size=64, seed=0) -> Path:
    """Bark-grey noise with dark round holes of 6-12 px, labels in the official YOLO format."""
    rng = np.random.default_rng(seed)
    for split, n in zip(("train", "val"), counts):
        (root / "images" / split).mkdir(parents=True)
        (root / "labels" / split).mkdir(parents=True)
        for i in range(n):
            img = np.clip(rng.normal(150, 12, (size, size, 3)), 0, 255).astype(np.uint8)
            lines = []
            for _ in range(3):
                r = rng.uniform(3, 6)
                cx, cy = rng.uniform(r + 2, size - r - 2, 2)
                cv2.circle(img, (int(cx), int(cy)), int(round(r)), (40, 30, 25), -1)
                lines.append(f"0 {cx / size:.6f} {cy / size:.6f} {2 * r / size:.6f} {2 * r / size:.6f}")
            cv2.imwrite(str(root / "images" / split / f"{i:03d}.png"), img)
            (root / "labels" / split / f"{i:03d}.txt").write_text("\n".join(lines) + "\n")
    (root / "data.yaml").write_text("path: .\ntrain: images/train\nval: images/val\nnames: [hole]\n")
    return root


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return write_dataset(tmp_path_factory.mktemp("holes-ds"))


def test_dataset_loads_with_pixel_labels(dataset):
    spec = load_data_yaml(dataset / "data.yaml")
    assert spec.names == ("hole",) and spec.nc == 1
    images, labels, files = load_split(spec, "train")
    assert len(images) == 6 and images[0].shape == (64, 64, 3)
    assert all(len(lab) == 3 for lab in labels)
    assert ((labels[0][:, 3] > 5) & (labels[0][:, 3] < 13)).all()  # px, not normalised


def test_augmented_batches_keep_boxes_on_the_holes(dataset):
    images, labels, _ = load_split(load_data_yaml(dataset), "train")
    view = TrainView(images, labels, 64, Augment(mosaic=1.0, hsv_h=0, hsv_s=0, hsv_v=0, scale=0), seed=1)
    imgs, targets = view.batch(4)
    assert imgs.shape == (4, 3, 64, 64) and targets.shape[1] == 6
    for k, _c, cx, cy, w, _h in targets:
        if w >= 6:  # an uncut hole: its centre is dark
            assert imgs[int(k), :, int(cy), int(cx)].mean() < 90


def test_kmeans_anchors_fit_small_holes(dataset):
    _, labels, _ = load_split(load_data_yaml(dataset), "train")
    wh = np.concatenate([lab[:, 3:5] for lab in labels])
    anchors = kmeans_anchors(wh, 9, seed=0)
    assert anchors.shape == (9, 2)
    assert (np.diff(anchors.prod(1)) >= 0).all()
    assert anchors.max() < 16 and anchor_fitness(wh, anchors) == 1.0


@pytest.mark.slow
def test_a_few_training_steps_reduce_the_loss(dataset):
    torch.manual_seed(0)
    images, labels, _ = load_split(load_data_yaml(dataset), "train")
    model = build("yolov7-tiny", anchors=((5, 5, 7, 7, 8, 8), (9, 9, 10, 10, 11, 11), (12, 12, 13, 13, 14, 14)),
                  image_px=64).train()
    loss_fn = YoloLoss(model, 64)
    imgs, targets = TrainView(images, labels, 64, Augment(mosaic=0.0), seed=0).batch(4)
    x, t = torch.from_numpy(imgs).float() / 255, torch.from_numpy(targets)
    opt = torch.optim.SGD(model.parameters(), lr=0.05, momentum=0.9, nesterov=True)
    losses = []
    for _ in range(8):
        loss, parts = loss_fn(model(x), t)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    assert parts.shape == (3,)
    assert losses[-1] < 0.9 * losses[0] and losses[-1] == min(losses)


def _settings(data, out, epochs, stop_after_epoch=0):
    return TrainSettings(data=str(data), out=str(out), image_px=64, batch=2, epochs=epochs, iters_per_epoch=2,
                         warmup_iters=2, log_every=1, augment=Augment(mosaic=0.5), stop_after_epoch=stop_after_epoch)


def _max_diff(x, y):
    return max(float((x[k].float() - y[k].float()).abs().max()) for k in x if x[k].dtype.is_floating_point)


@pytest.mark.slow
def test_resume_continues_where_training_stopped(dataset, tmp_path):
    straight = train(_settings(dataset, tmp_path / "a", 2))
    interrupted = train(_settings(dataset, tmp_path / "b", 2, stop_after_epoch=1))
    assert interrupted["stopped_early"] and len(interrupted["history"]) == 1
    after_one = load_checkpoint(tmp_path / "b" / "last.pt")
    resumed = train(_settings(dataset, tmp_path / "b", 2), resume=str(tmp_path / "b" / "last.pt"))
    assert [h["epoch"] for h in resumed["history"]] == [1, 2]
    a, b = load_checkpoint(tmp_path / "a" / "last.pt"), load_checkpoint(tmp_path / "b" / "last.pt")
    assert a["epoch"] == b["epoch"] == 1 and a["ema_updates"] == b["ema_updates"] == 4
    # the same weights as the uninterrupted run, and moved on from the checkpoint it resumed from
    for key in ("model", "ema"):
        for k, v in a[key].items():
            torch.testing.assert_close(b[key][k], v, msg=f"{key} {k} differs after resume")
    assert _max_diff(after_one["model"], a["model"]) > 1e-3
    assert (tmp_path / "b" / "best.pt").is_file() and (tmp_path / "b" / "history.json").is_file()
    assert set(straight["history"][-1]["val"]) >= {"precision", "recall", "f1", "ap50"}


def test_missing_dataset_is_a_clear_error(tmp_path):
    with pytest.raises(InputError, match=str(tmp_path / "nowhere" / "data.yaml")):
        load_data_yaml(tmp_path / "nowhere" / "data.yaml")
    (tmp_path / "data.yaml").write_text("train: images/train\nval: images/val\nnames: [hole]\n")
    with pytest.raises(InputError, match="image folder not found"):
        load_split(load_data_yaml(tmp_path), "train")


@pytest.mark.parametrize("line, why", [("0 0.5 0.5 0.1", "expected 5 values"), ("0 0.5 x 0.1 0.1", "not a number"),
                                       ("1 0.5 0.5 0.1 0.1", "class '1'"), ("0 1.5 0.5 0.1 0.1", "normalised"),
                                       ("0 0.5 0.5 0 0.1", "normalised")])
def test_bad_label_line_names_file_and_line(tmp_path, line, why):
    path = tmp_path / "labels.txt"
    path.write_text("0 0.5 0.5 0.1 0.1\n\n" + line + "\n")
    with pytest.raises(InputError, match=f"{path}:3: .*{why}"):
        read_labels(path, nc=1)


def test_evaluator_scores_against_truth():
    ev = Evaluator(0.5)
    truth = np.array([[0, 0, 10, 10], [20, 20, 30, 30]], float)
    ev.add(np.array([[0, 0, 10, 10], [50, 50, 60, 60], [21, 21, 31, 31]], float), np.array([0.9, 0.8, 0.3]), truth)
    r = ev.result(0.5)
    assert (r.tp, r.fp, r.fn) == (1, 1, 1) and r.precision == 0.5 and r.recall == 0.5
    r = ev.result(0.25)
    assert (r.tp, r.fp, r.fn) == (2, 1, 0)
    assert r.ap50 == pytest.approx(0.5 * 1.0 + 0.5 * (2 / 3))


def _obj_grad_at_targets(ratio: float, box_logit: float) -> tuple[float, float]:
    """d(loss) / d(objectness logit), summed over the cells assigned to one hole, with every objectness
    logit at 0 (score 0.5) and every box offset logit at ``box_logit`` (0 = centred on its cell); and the mean
    CIoU of those cells' boxes."""
    model = build("yolov7-tiny-p3", anchors=((5, 5, 6, 6, 7, 7),), image_px=64).train()
    with torch.no_grad():
        maps = model(torch.zeros(1, 3, 64, 64))
    preds = [torch.zeros_like(p) for p in maps]
    for p in preds:
        p[..., 0:2] = box_logit
    preds = [p.requires_grad_(True) for p in preds]
    targets = torch.tensor([[0, 0, 28.0, 28.0, 6.0, 6.0]])  # one 6 px hole; cells of stride 8
    loss_fn = YoloLoss(model, 64, LossGains(obj_iou_ratio=ratio))
    loss, _ = loss_fn(preds, targets)
    loss.backward()
    b, a, gj, gi, tbox, _, anch = loss_fn._assign(0, preds[0], targets)
    g = preds[0].grad[b, a, gj, gi, 4]
    ps = preds[0].detach()[b, a, gj, gi]
    iou = bbox_ciou(torch.cat((ps[:, :2].sigmoid() * 2 - 0.5, (ps[:, 2:4].sigmoid() * 2) ** 2 * anch), 1), tbox)
    return float(g.sum()), float(iou.mean())


def test_objectness_target_follows_the_iou_ratio():
    # official (ratio 1): a box far off its hole (CIoU < 0.5) is taught a score below 0.5, whatever is there
    g1, iou = _obj_grad_at_targets(1.0, box_logit=3.0)
    assert iou < 0.5 and g1 > 0
    # ratio 0: the cells that hold the hole are taught "a hole is here" (score up), however off the box
    g0, _ = _obj_grad_at_targets(0.0, box_logit=3.0)
    assert g0 < 0
    # a partial ratio sits between the two
    gh, _ = _obj_grad_at_targets(0.5, box_logit=3.0)
    assert g0 < gh < g1


@pytest.mark.parametrize("ratio", [-0.1, 1.5, float("nan")])
def test_objectness_iou_ratio_outside_0_1_is_refused(ratio):
    with pytest.raises(ValueError, match="obj_iou_ratio"):
        LossGains(obj_iou_ratio=ratio)
