"""Training loop: SGD with warm-up and cosine decay, EMA weights, per-epoch validation
(mAP@0.5, P/R/F1), checkpoints (``last.pt`` every epoch, ``best.pt`` on the best mAP) and resume.
"""

from __future__ import annotations

import copy
import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from runtime.errors import InputError

from .anchors import anchor_fitness, as_rows, kmeans_anchors
from .dataset import Augment, DataSpec, TrainView, all_box_wh, load_data_yaml, load_split, pad_to_stride
from .decode import decode_maps
from .loss import LossGains, YoloLoss
from .metrics import Evaluator, cxcywh_to_xyxy, nms
from .model import OFFICIAL_ANCHORS, PARENTS, YoloModel, build, levels, transfer
from .shading import ShadingGain

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TrainSettings:
    data: str
    out: str = "out/train-holes"
    arch: str = "yolov7-tiny"
    image_px: int = 256
    batch: int = 16
    epochs: int = 30
    iters_per_epoch: int = 0  # 0 = one pass over the training images
    lr0: float = 0.01
    lrf: float = 0.01
    momentum: float = 0.937
    weight_decay: float = 5e-4
    warmup_iters: int = 100
    optimizer: str = "sgd"  # sgd (official default) | adam (official --adam: lr0 0.001, betas (momentum, 0.999))
    threads: int = 2
    seed: int = 0
    anchors: str = "kmeans"  # kmeans | official
    max_minutes: float = 0.0  # 0 = no limit; else stop after the epoch in which it is reached
    stop_after_epoch: int = 0  # 0 = run to the end; else stop after this epoch (resume later)
    val_limit: int = 0  # 0 = all validation images
    log_every: int = 20
    augment: Augment = field(default_factory=Augment)
    exclude: tuple[str, ...] = ()  # AXIS:FAMILY of tiles never trained or validated on (leave one family out)
    input_gain: bool = False  # the local shading gain (export/yolo/shading.py) before the first layer
    obj_iou_ratio: float = 1.0  # objectness target (1 - r) + r * IoU (export/yolo/loss.py); 1.0 = official


class Ema:
    """Exponential moving average of the weights (decay ramps up with the number of updates)."""

    def __init__(self, model: YoloModel, decay: float = 0.9999, tau: float = 2000.0, updates: int = 0):
        self.model = copy.deepcopy(model).eval()
        self.decay, self.tau, self.updates = decay, tau, updates
        for p in self.model.parameters():
            p.requires_grad_(False)

    def update(self, model: torch.nn.Module) -> None:
        self.updates += 1
        d = self.decay * (1 - math.exp(-self.updates / self.tau))
        with torch.no_grad():
            msd = model.state_dict()
            for k, v in self.model.state_dict().items():
                if v.dtype.is_floating_point:
                    v.mul_(d).add_(msd[k].detach(), alpha=1 - d)


def param_groups(model: torch.nn.Module, weight_decay: float) -> list[dict]:
    decay: list[torch.nn.Parameter] = []
    no_decay: list[torch.nn.Parameter] = []
    for name, p in model.named_parameters():
        (decay if p.ndim == 4 and name.endswith("weight") else no_decay).append(p)
    return [{"params": decay, "weight_decay": weight_decay}, {"params": no_decay, "weight_decay": 0.0}]


@torch.no_grad()
def predict(model: YoloModel, image: np.ndarray, conf: float = 0.001, iou: float = 0.6,
            max_candidates: int = 3000) -> tuple[np.ndarray, np.ndarray]:
    """xyxy boxes (px) and scores of one RGB image (padded to /32 at native scale)."""
    was_training = model.training
    model.eval()
    x = torch.from_numpy(pad_to_stride(image).transpose(2, 0, 1).copy()).float().unsqueeze(0) / 255.0
    det = decode_maps(model(x), model.head.anchors)[0].numpy()
    model.train(was_training)
    score = det[:, 4] * (det[:, 5:].max(1) if det.shape[1] > 6 else 1.0)
    sel = np.where(score >= conf)[0]
    sel = sel[np.argsort(-score[sel])][:max_candidates]
    boxes = cxcywh_to_xyxy(det[sel, :4])
    keep = nms(boxes, score[sel], iou)
    return boxes[keep], score[sel][keep]


def evaluate(model: YoloModel, images: list[np.ndarray], labels: list[np.ndarray]) -> Evaluator:
    ev = Evaluator(0.5)
    for img, lab in zip(images, labels):
        boxes, scores = predict(model, img)
        ev.add(boxes, scores, cxcywh_to_xyxy(lab[:, 1:5]))
    return ev


def _save(path: Path, state: dict) -> None:
    tmp = path.with_suffix(".tmp")
    torch.save(state, tmp)
    tmp.replace(path)


def load_checkpoint(path: str | Path) -> dict:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: checkpoint not found")
    ckpt = torch.load(path, map_location="cpu", weights_only=False)
    if not isinstance(ckpt, dict) or "model_kwargs" not in ckpt:
        raise InputError(f"{path}: not a barkscan YOLO checkpoint")
    return ckpt


def model_from_checkpoint(ckpt: dict, weights: str = "ema") -> YoloModel:
    model = build(**ckpt["model_kwargs"])
    model.load_state_dict(ckpt[weights])
    return model.eval()


@dataclass(frozen=True)
class _Data:
    """The training and validation splits in memory, and the sizes of the training boxes."""

    spec: DataSpec
    train_imgs: list[np.ndarray]
    train_labs: list[np.ndarray]
    val_imgs: list[np.ndarray]
    val_labs: list[np.ndarray]
    wh: np.ndarray  # (N, 2) box width, height of the training split (px)
    hole_px: float  # median box size


@dataclass(frozen=True)
class _Clock:
    """Training time across resumes: what the checkpoint had spent plus this run's."""

    elapsed0_s: float
    t_start: float

    def elapsed_s(self) -> float:
        return self.elapsed0_s + time.time() - self.t_start


@dataclass(frozen=True)
class _Run:
    """What the epochs step: the model, its EMA, the optimiser and the loss, and the schedule's length."""

    model: YoloModel
    ema: Ema
    opt: torch.optim.Optimizer
    loss_fn: YoloLoss
    iters_per_epoch: int
    total_iters: int
    clock: _Clock


def _load_data(s: TrainSettings) -> _Data:
    spec = load_data_yaml(s.data)
    train_imgs, train_labs, _ = load_split(spec, "train", exclude=tuple(s.exclude))
    val_imgs, val_labs, _ = load_split(spec, "val", s.val_limit or None, exclude=tuple(s.exclude))
    wh = all_box_wh(train_labs)
    if not len(wh):
        raise InputError(f"{spec.splits['train'][0]}: no labelled boxes in the training split")
    return _Data(spec, train_imgs, train_labs, val_imgs, val_labs, wh, float(np.median(wh.mean(1))))


def _model_kwargs(s: TrainSettings, data: _Data, ckpt: dict | None) -> dict:
    """The checkpoint's model when resuming, else a new one with k-means (or the official) anchors."""
    if ckpt:
        return ckpt["model_kwargs"]
    nl = levels(s.arch)
    anchors = (as_rows(kmeans_anchors(data.wh, 3 * nl, s.seed)) if s.anchors == "kmeans"
               else OFFICIAL_ANCHORS[PARENTS.get(s.arch, (s.arch,))[0]][:nl])
    return dict(arch=s.arch, nc=data.spec.nc, anchors=anchors, names=data.spec.names, image_px=s.image_px,
                input_gain=ShadingGain().as_dict() if s.input_gain else None)


def _init_kwargs(s: TrainSettings, data: _Data, init: dict, where: str) -> dict:
    """Fine-tuning: the model of the checkpoint ``init`` (its architecture, classes and anchors,
    which its weights were trained for), checked against the data and ``s.arch``."""
    kw = init["model_kwargs"]
    if kw["arch"] != s.arch and PARENTS.get(s.arch, ("",))[0] != kw["arch"]:
        raise InputError(f"{where}: --init weights are {kw['arch']}, not --arch {s.arch}"
                         + "".join(f" (nor {p}, whose layers {a} keeps)" for a, (p, _) in PARENTS.items()
                                   if a == s.arch))
    if kw["nc"] != data.spec.nc:
        raise InputError(f"{where}: --init weights have {kw['nc']} classes {list(kw['names'])}, the data "
                         f"{data.spec.nc} {list(data.spec.names)}")
    if s.anchors != "kmeans":
        log.info("--anchors %s ignored: --init keeps the anchors its weights were trained for", s.anchors)
    gain = kw.get("input_gain")
    if s.input_gain and gain is None:
        gain = ShadingGain().as_dict()
        log.info("--input-gain: the local shading gain goes in front of %s's first layer", where)
    elif gain is not None and not s.input_gain:
        log.info("%s normalises its input (shading gain %s): kept, its weights were trained for it", where, gain)
    return dict(kw, names=tuple(data.spec.names), image_px=s.image_px, input_gain=gain)


def _optimizer(s: TrainSettings, model: torch.nn.Module) -> torch.optim.Optimizer:
    if s.optimizer == "adam":
        return torch.optim.Adam(param_groups(model, s.weight_decay), lr=s.lr0, betas=(s.momentum, 0.999))
    if s.optimizer == "sgd":
        return torch.optim.SGD(param_groups(model, s.weight_decay), lr=s.lr0, momentum=s.momentum, nesterov=True)
    raise ValueError(f"optimizer {s.optimizer!r} must be sgd or adam")


def _restore(s: TrainSettings, ckpt: dict, model: YoloModel, opt: torch.optim.Optimizer,
             resume: str | None) -> tuple[Ema, int, float, list, float]:
    """Weights, EMA and (same optimiser) its state from ``ckpt``; returns the EMA, the epoch to
    start at, the best mAP, the history and the time already spent."""
    model.load_state_dict(ckpt["model"])
    ema = Ema(model, updates=ckpt["ema_updates"])
    ema.model.load_state_dict(ckpt["ema"])
    if ckpt.get("settings", {}).get("optimizer", "sgd") == s.optimizer:
        opt.load_state_dict(ckpt["optimizer"])
    else:
        log.info("optimizer changed to %s: its state starts fresh", s.optimizer)
    start_epoch, best, history = ckpt["epoch"] + 1, ckpt["best_map50"], ckpt["history"]
    log.info("resuming from %s at epoch %d", resume, start_epoch + 1)
    return ema, start_epoch, best, history, ckpt.get("elapsed_s", 0.0)


def _learning_rate(s: TrainSettings, step: int, total: int, clock: _Clock) -> float:
    """Warm-up, then cosine decay from lr0 to lr0 x lrf; with a time budget the cosine follows the
    clock instead, if faster."""
    warm = min(1.0, (step + 1) / max(s.warmup_iters, 1))
    progress = step / total
    if s.max_minutes:
        progress = max(progress, min(1.0, clock.elapsed_s() / 60 / s.max_minutes))
    return s.lr0 * warm * (((1 - math.cos(progress * math.pi)) / 2) * (s.lrf - 1) + 1)


def _train_epoch(s: TrainSettings, run: _Run, view: TrainView, epoch: int) -> tuple[np.ndarray, bool]:
    """One epoch of batches; returns the mean loss parts (box, obj, cls) and whether the time budget ran out."""
    ipe = run.iters_per_epoch
    t_epoch, mean = time.time(), np.zeros(3)
    for it in tqdm(range(ipe), desc=f"epoch {epoch + 1}/{s.epochs}", unit="batch", leave=False, disable=None):
        lr = _learning_rate(s, epoch * ipe + it, run.total_iters, run.clock)
        for g in run.opt.param_groups:
            g["lr"] = lr
        imgs, targets = view.batch(s.batch)
        x = torch.from_numpy(imgs).float() / 255.0
        loss, parts = run.loss_fn(run.model(x), torch.from_numpy(targets))
        run.opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(run.model.parameters(), 10.0)
        run.opt.step()
        run.ema.update(run.model)
        mean = (mean * it + parts.numpy()) / (it + 1)
        if (it + 1) % s.log_every == 0 or it + 1 == ipe:
            spi = (time.time() - t_epoch) / (it + 1)
            left = ((s.epochs - epoch - 1) * ipe + ipe - it - 1) * spi
            log.info("epoch %d/%d iter %d/%d loss box %.4f obj %.4f cls %.4f lr %.5f  %.2f s/iter, ETA %.1f min",
                     epoch + 1, s.epochs, it + 1, ipe, *mean, lr, spi, left / 60)
        if s.max_minutes and run.clock.elapsed_s() / 60 >= s.max_minutes:
            return mean, True
    return mean, False


def _validation_row(ema_model: YoloModel, data: _Data, epoch: int, mean: np.ndarray,
                    t_epoch: float) -> tuple[dict, float]:
    """The epoch's history row (loss, val scores at conf 0.25 and at the best-F1 conf) and its mAP@0.5."""
    ev = evaluate(ema_model, data.val_imgs, data.val_labs)
    res = ev.result(0.25)
    best_conf = ev.best_f1_conf()
    res_best = ev.result(best_conf)
    row = {"epoch": epoch + 1, "loss": [round(float(v), 5) for v in mean], "val": res.as_dict(),
           "val_best_f1": res_best.as_dict(), "seconds": round(time.time() - t_epoch, 1)}
    log.info("epoch %d val mAP@0.5 %.4f  P %.3f R %.3f F1 %.3f @0.25  (best F1 %.3f @%.2f)",
             epoch + 1, res.ap50, res.precision, res.recall, res.f1, res_best.f1, best_conf)
    return row, res.ap50


def _calibration_tiles(images: list[np.ndarray], labels: list[np.ndarray], count: int = 8):
    """``inputs(hw)`` for ``export.finetune.start_weights``: up to ``count`` training images as
    network inputs of ``hw``, each cut around its first labelled hole (padded with 114)."""
    def inputs(hw: tuple[int, int]) -> list[np.ndarray]:
        out = []
        for img, lab in zip(images[:count], labels[:count]):
            h, w = hw
            cx, cy = (lab[0, 1], lab[0, 2]) if len(lab) else (img.shape[1] / 2, img.shape[0] / 2)
            x0 = int(np.clip(cx - w / 2, 0, max(0, img.shape[1] - w)))
            y0 = int(np.clip(cy - h / 2, 0, max(0, img.shape[0] - h)))
            tile = np.full((h, w, 3), 114, np.uint8)
            crop = img[y0:y0 + h, x0:x0 + w]
            tile[:crop.shape[0], :crop.shape[1]] = crop
            out.append(np.ascontiguousarray(tile.transpose(2, 0, 1)[None], np.float32) / np.float32(255.0))
        return out
    return inputs


def _start_checkpoint(init: str | None, data: _Data) -> tuple[dict | None, str | None]:
    """The checkpoint ``--init`` names: a checkpoint file, or a shipped ONNX (or its models/ name)
    rebuilt in memory, its folded BatchNorms calibrated on the training images (``export.finetune``)."""
    if not init:
        return None, None
    from export.finetune import open_start, start_weights

    start = open_start(init, "holes", load_checkpoint)
    return start_weights(start, "holes", _calibration_tiles(data.train_imgs, data.train_labs)), str(start.path)


def train(s: TrainSettings, resume: str | None = None, init: str | None = None) -> dict:
    """Train (or resume from the checkpoint ``resume``, or fine-tune from the weights of the
    checkpoint ``init`` with a fresh schedule, optimiser and EMA); returns the history and the best
    val mAP@0.5."""
    if resume and init:
        raise InputError("--resume and --init exclude each other (resume continues a run, init starts one)")
    torch.set_num_threads(max(1, min(s.threads, 2)))
    torch.manual_seed(s.seed)
    out = Path(s.out)
    out.mkdir(parents=True, exist_ok=True)
    data = _load_data(s)
    ckpt = load_checkpoint(resume) if resume else None
    init_ckpt, init_path = _start_checkpoint(init, data)
    if init_ckpt is not None:
        model_kwargs = _init_kwargs(s, data, init_ckpt, str(init_path))
        if model_kwargs["arch"] == s.arch:
            model = build(**model_kwargs).train()
            model.load_state_dict(init_ckpt["ema"])  # the weights that are exported
        else:  # a subset of the init's layers (yolov7-tiny-p3 from yolov7-tiny): they carry over as they are
            source = build(**model_kwargs)
            source.load_state_dict(init_ckpt["ema"])
            model = transfer(source, s.arch).train()
            nl = model.head.nl
            model_kwargs = dict(model_kwargs, arch=s.arch, anchors=[tuple(r) for r in model_kwargs["anchors"][:nl]])
            log.info("%s: the %s layers of %s carried over", s.arch, init_ckpt["model_kwargs"]["arch"], init_path)
        log.info("initialised from %s (fine-tuning)", init_path)
    else:
        model_kwargs = _model_kwargs(s, data, ckpt)
        model = build(**model_kwargs).train()
    anchors_px = np.asarray(model_kwargs["anchors"], np.float64).reshape(-1, 2)
    log.info("data %s: %d train / %d val images, %d boxes, median hole %.1f px; anchors %s (fit %.3f)",
             data.spec.root, len(data.train_imgs), len(data.val_imgs), len(data.wh), data.hole_px,
             model_kwargs["anchors"], anchor_fitness(data.wh, anchors_px))
    opt = _optimizer(s, model)
    ema = Ema(model)
    history: list[dict] = []
    start_epoch, best, elapsed0 = 0, -1.0, 0.0
    if ckpt:
        ema, start_epoch, best, history, elapsed0 = _restore(s, ckpt, model, opt, resume)
    ipe = s.iters_per_epoch or max(1, math.ceil(len(data.train_imgs) / s.batch))
    loss = YoloLoss(model, s.image_px, LossGains(obj_iou_ratio=s.obj_iou_ratio))
    run = _Run(model, ema, opt, loss, ipe, s.epochs * ipe, _Clock(elapsed0, time.time()))
    stopped_early = False
    for epoch in range(start_epoch, s.epochs):
        view = TrainView(data.train_imgs, data.train_labs, s.image_px, s.augment, seed=s.seed * 1000 + epoch)
        t_epoch = time.time()
        mean, stopped_early = _train_epoch(s, run, view, epoch)
        row, ap50 = _validation_row(ema.model, data, epoch, mean, t_epoch)
        history.append(row)
        state = {"model_kwargs": model_kwargs, "model": model.state_dict(), "ema": ema.model.state_dict(),
                 "ema_updates": ema.updates, "optimizer": opt.state_dict(), "epoch": epoch,
                 "best_map50": max(best, ap50), "history": history, "hole_px": data.hole_px,
                 "settings": asdict(s), "data": str(data.spec.root), "elapsed_s": run.clock.elapsed_s()}
        _save(out / "last.pt", state)
        if ap50 > best:
            best = ap50
            _save(out / "best.pt", state)
        (out / "history.json").write_text(json.dumps(history, indent=1))
        if s.stop_after_epoch and epoch + 1 >= s.stop_after_epoch and epoch + 1 < s.epochs:
            log.info("stopping after epoch %d as asked; resume from %s", epoch + 1, out / "last.pt")
            stopped_early = True
            break
        if stopped_early:
            log.info("time budget of %.1f min reached; stopped after epoch %d", s.max_minutes, epoch + 1)
            break
    return {"out": str(out), "best_map50": best, "history": history, "stopped_early": stopped_early}
