"""Training a trunk model on a COCO dataset: BCE (+ soft Dice) on one logit channel, AdamW,
one-cycle learning rate, per-epoch val mIoU, checkpoints (``last.pt`` each epoch, ``best.pt``
at the best val mIoU) and exact resume.

mIoU here is the thesis' (ch. 3.3): the mean over images of the trunk mask's IoU, computed at
the network's input resolution; the model card's numbers come from the ONNX model at full
resolution (``export.segmentation.evaluate``).
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from tqdm import tqdm

from runtime.errors import InputError, ModelError
from runtime.stages.segmentation import Preprocessing, preprocess

from .augment import AugmentConfig, augment
from .coco import CocoDataset, load_datasets, split_samples, without_families
from .data import CachedImages, cache_hw_for, load_cached
from .evaluate import mask_iou
from .models import build_model, load_weights

log = logging.getLogger(__name__)

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
CHECKPOINT_FORMAT = "barkscan-segmentation-1"
DEFAULT_INPUT_HW = (256, 208)


@dataclass(frozen=True)
class TrainConfig:
    data: Path | tuple[Path, ...]  # one COCO dataset, or several trained on as one
    out: Path
    arch: str = "lraspp"
    epochs: int = 30
    input_hw: tuple[int, int] | None = DEFAULT_INPUT_HW  # None: the --init or resumed weights' size
    batch: int = 8
    lr: float = 2e-3
    weight_decay: float = 1e-4
    dice_weight: float = 0.5  # 0 = plain BCE as the thesis
    threads: int = 2
    seed: int = 0
    resume: bool = False
    category: str | None = None
    max_steps_per_epoch: int | None = None  # smoke runs
    width_mult: float = 1.0  # lraspp only
    init: Path | str | None = None  # fine-tune from: a checkpoint, a shipped ONNX or its models/ name
    exclude: tuple[str, ...] = ()  # AXIS:FAMILY of images never trained or validated on (leave one family out)
    augment: AugmentConfig = field(default_factory=AugmentConfig)

    @property
    def hw(self) -> tuple[int, int]:
        """The input size once known (``train`` fills a None ``input_hw`` from the weights first)."""
        if self.input_hw is None:
            raise ValueError("input_hw is not resolved yet")
        return self.input_hw


def _data_paths(data) -> str | list[str]:
    paths = [data] if isinstance(data, (str, Path)) else list(data)
    out = [str(Path(p).resolve()) for p in paths]
    return out[0] if len(out) == 1 else out


def arch_kwargs(cfg: TrainConfig) -> dict:
    return {"width_mult": cfg.width_mult} if cfg.arch == "lraspp" else {"aux_loss": False}


def loss_fn(logits: torch.Tensor, target: torch.Tensor, dice_weight: float) -> torch.Tensor:
    bce = F.binary_cross_entropy_with_logits(logits, target)
    if dice_weight <= 0:
        return bce
    p = torch.sigmoid(logits)
    inter = (p * target).sum(dim=(1, 2, 3))
    dice = 1 - (2 * inter + 1) / (p.sum(dim=(1, 2, 3)) + target.sum(dim=(1, 2, 3)) + 1)
    return bce + dice_weight * dice.mean()


def make_batch(cache: CachedImages, idx: np.ndarray, cfg: TrainConfig, prep: Preprocessing,
               rng: np.random.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    xs, ys = [], []
    for i in idx:
        img, m = augment(cache.images[i], cache.masks[i].astype(np.float32) / 255.0, cfg.hw, cfg.augment, rng)
        xs.append(preprocess(img, prep)[0])
        ys.append(m[None].astype(np.float32))
    return torch.from_numpy(np.stack(xs)), torch.from_numpy(np.stack(ys))


@torch.no_grad()
def evaluate_cached(model: nn.Module, cache: CachedImages, prep: Preprocessing, batch: int = 8) -> list[float]:
    """Per-image trunk IoU at input resolution (no augmentation)."""
    model.eval()
    h, w = prep.input_hw
    out = []
    for start in range(0, len(cache), batch):
        sl = slice(start, start + batch)
        x = torch.from_numpy(np.concatenate([preprocess(im, prep) for im in cache.images[sl]]))
        pred = (model(x)["out"][:, 0] > 0).numpy()
        for p, m in zip(pred, cache.masks[sl]):
            truth = cv2.resize(m, (w, h), interpolation=cv2.INTER_LINEAR) > 127
            out.append(mask_iou(p, truth))
    return out


def _set_bn_momentum(model: nn.Module, momentum: float) -> None:
    for m in model.modules():
        if isinstance(m, nn.BatchNorm2d):
            m.momentum = momentum


def _save(path: Path, payload: dict) -> None:
    tmp = path.with_suffix(".tmp")
    torch.save(payload, tmp)
    tmp.replace(path)


def load_checkpoint(path: Path) -> dict:
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"checkpoint not found: {path}")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as err:  # pickle / zip errors of several kinds
        raise ModelError(f"{path}: not a readable torch checkpoint ({type(err).__name__}: {err})") from err
    return ckpt


@dataclass(frozen=True)
class _Data:
    """The dataset's split, train and val images cached at training resolution."""

    dataset: CocoDataset
    n_train: int
    n_val: int
    train: CachedImages
    val: CachedImages


@dataclass(frozen=True)
class _Run:
    """What one training run steps: the model, its optimiser and one-cycle schedule, and the
    preprocessing its batches go through."""

    model: nn.Module
    opt: torch.optim.Optimizer
    sched: torch.optim.lr_scheduler.OneCycleLR
    steps_per_epoch: int
    prep: Preprocessing


def _resume_checkpoint(cfg: TrainConfig, last: Path) -> dict | None:
    """``last.pt`` when resuming (it must hold the same architecture and input size), else None."""
    if not cfg.resume:
        return None
    if not last.is_file():
        raise ModelError(f"--resume: no checkpoint {last}")
    ckpt = load_checkpoint(last)
    if ckpt.get("arch") != cfg.arch:
        raise ModelError(f"{last}: checkpoint holds a {ckpt.get('arch')!r} model, not {cfg.arch!r}")
    if tuple(ckpt.get("input_hw", ())) != tuple(cfg.hw):
        raise ModelError(f"{last}: checkpoint was trained at {ckpt.get('input_hw')}, not {cfg.input_hw}")
    return ckpt


def _load_data(cfg: TrainConfig, out: Path) -> _Data:
    dataset = load_datasets(cfg.data, cfg.category)
    train_s, val_s, _test_s = split_samples(dataset.samples, cfg.seed)
    if cfg.exclude:  # after the split, so the test split stays the same images for every held-out run
        n0 = len(train_s) + len(val_s)
        train_s, val_s = without_families(train_s, cfg.exclude), without_families(val_s, cfg.exclude)
        log.info("exclude %s: %d of %d train/val images left", ", ".join(cfg.exclude), len(train_s) + len(val_s), n0)
    if not train_s:
        raise InputError(f"{dataset.json_path}: too few images to split ({len(dataset)})")
    cache_hw = cache_hw_for(cfg.hw)
    t0 = time.time()
    train_c = load_cached(train_s, cache_hw, out)
    val_c = load_cached(val_s, cfg.hw, out)
    log.info("data: %d train / %d val images cached at %s in %.0f s", len(train_c), len(val_c), cache_hw,
             time.time() - t0)
    return _Data(dataset, len(train_s), len(val_s), train_c, val_c)


def _new_run(cfg: TrainConfig, n_train: int, prep: Preprocessing) -> _Run:
    """A fresh model (seeded), AdamW and the one-cycle schedule over all epochs."""
    torch.manual_seed(cfg.seed)
    model = build_model(cfg.arch, **arch_kwargs(cfg))
    _set_bn_momentum(model, 0.1)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps_per_epoch = math.ceil(n_train / cfg.batch)
    if cfg.max_steps_per_epoch:
        steps_per_epoch = min(steps_per_epoch, cfg.max_steps_per_epoch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=cfg.lr, total_steps=cfg.epochs * steps_per_epoch,
                                                pct_start=0.15)
    return _Run(model, opt, sched, steps_per_epoch, prep)


def _init_start(cfg: TrainConfig):
    """Fine-tuning: what ``--init`` names (``export.finetune.Start``: a checkpoint, or a shipped
    ONNX to rebuild); None without --init or when resuming."""
    if cfg.init is None or cfg.resume:
        return None
    from export.finetune import open_start

    return open_start(cfg.init, "segmentation", load_checkpoint)


def _calibration_inputs(cache: CachedImages, count: int = 8):
    """``inputs(hw)`` for ``export.finetune.start_weights``: up to ``count`` training images as
    network inputs at ``hw``."""
    def inputs(hw: tuple[int, int]) -> list[np.ndarray]:
        prep = Preprocessing(input_hw=hw, mean=IMAGENET_MEAN, std=IMAGENET_STD)
        return [preprocess(im, prep) for im in cache.images[:count]]
    return inputs


def _with_input_hw(cfg: TrainConfig, source: dict | None, what: str) -> TrainConfig:
    """``cfg`` with its input size: as given, else ``source``'s (the resumed or initial weights'), else 256x208."""
    if cfg.input_hw is not None:
        return cfg
    hw = (source or {}).get("input_hw")
    if hw:
        log.info("input size %dx%d, as the %s weights", hw[0], hw[1], what)
        return replace(cfg, input_hw=(int(hw[0]), int(hw[1])))
    return replace(cfg, input_hw=DEFAULT_INPUT_HW)


def _init_weights(cfg: TrainConfig, model: nn.Module, init: dict, path: Path) -> None:
    """Fine-tuning: start from the weights of ``init`` (same architecture and options)."""
    if init.get("format") == CHECKPOINT_FORMAT and init.get("arch") != cfg.arch:
        raise ModelError(f"{path}: weights are {init.get('arch')}, not --arch {cfg.arch}")
    if init.get("format") == CHECKPOINT_FORMAT and init.get("arch_kwargs") != arch_kwargs(cfg):
        raise ModelError(f"{path}: weights are {init.get('arch')} {init.get('arch_kwargs')}, not "
                         f"{cfg.arch} {arch_kwargs(cfg)}")
    load_weights(model, cfg.arch, init.get("model", init), str(path))
    log.info("initialised from %s", path)


def _restore(cfg: TrainConfig, run: _Run, ckpt: dict, last: Path, rng: np.random.Generator) -> tuple[int, float, list]:
    """Exact resume from ``ckpt``: weights, optimiser, schedule, both generators; returns
    (epochs done, best val mIoU, history)."""
    load_weights(run.model, cfg.arch, ckpt["model"], str(last))
    run.opt.load_state_dict(ckpt["optimizer"])
    if ckpt.get("config", {}).get("epochs") == cfg.epochs and ckpt["scheduler"]["total_steps"] == run.sched.total_steps:
        run.sched.load_state_dict(ckpt["scheduler"])
    else:  # --epochs changed: the one-cycle schedule is stretched to the new length
        run.sched.last_epoch = ckpt["epoch"] * run.steps_per_epoch
        log.info("resume: learning-rate schedule now spans %d epochs", cfg.epochs)
    rng.bit_generator.state = ckpt["rng"]
    torch.set_rng_state(ckpt["torch_rng"])
    start_epoch, best, history = ckpt["epoch"], ckpt["best_val_miou"], ckpt["history"]
    log.info("resumed %s at epoch %d (best val mIoU %.4f)", last, start_epoch, best)
    return start_epoch, best, history


def _checkpoint_meta(cfg: TrainConfig, data: _Data) -> dict:
    """What every checkpoint says about the model and how it was trained."""
    return {"format": CHECKPOINT_FORMAT, "arch": cfg.arch, "arch_kwargs": arch_kwargs(cfg),
            "input_hw": list(cfg.hw), "mean": list(IMAGENET_MEAN), "std": list(IMAGENET_STD),
            "category": data.dataset.category, "data": _data_paths(cfg.data), "seed": cfg.seed,
            "n_images": {"train": data.n_train, "val": data.n_val, "total": len(data.dataset)},
            "config": {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(cfg).items()
                       if k != "data"}}


def _train_epoch(cfg: TrainConfig, run: _Run, train_c: CachedImages, rng: np.random.Generator,
                 epoch: int) -> list[float]:
    """One epoch of shuffled, augmented batches; returns the per-step losses."""
    run.model.train()
    order = rng.permutation(len(train_c))
    losses = []
    for step in tqdm(range(run.steps_per_epoch), desc=f"epoch {epoch + 1}/{cfg.epochs}", unit="batch", leave=False,
                     disable=None):  # disable=None: quiet when not on a terminal
        idx = order[step * cfg.batch:(step + 1) * cfg.batch]
        if len(idx) < 2:  # BatchNorm needs >1 sample
            idx = rng.choice(len(train_c), size=min(2, len(train_c)) if len(train_c) > 1 else 2)
        x, y = make_batch(train_c, idx, cfg, run.prep, rng)
        loss = loss_fn(run.model(x)["out"], y, cfg.dice_weight)
        run.opt.zero_grad(set_to_none=True)
        loss.backward()
        run.opt.step()
        run.sched.step()
        losses.append(loss.detach().item())
        if (step + 1) % 25 == 0:
            log.info("epoch %d step %d/%d loss %.4f", epoch + 1, step + 1, run.steps_per_epoch, np.mean(losses))
    return losses


def _save_epoch(out: Path, payload: dict, is_best: bool, history: list[dict]) -> None:
    """``last.pt`` every epoch, ``best.pt`` (without optimiser state) at the best val mIoU, the history as JSON."""
    _save(out / "last.pt", payload)
    if is_best or not (out / "best.pt").exists():
        _save(out / "best.pt", {k: v for k, v in payload.items() if k not in ("optimizer", "scheduler")})
    (out / "history.json").write_text(json.dumps(history, indent=1))


def train(cfg: TrainConfig) -> dict:
    """Train; returns the history. Raises InputError/ModelError with one-line messages."""
    torch.set_num_threads(max(1, cfg.threads))
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    last = out / "last.pt"
    start = _init_start(cfg)
    if cfg.input_hw is None and cfg.resume and last.is_file():
        cfg = _with_input_hw(cfg, load_checkpoint(last), "resumed")
    cfg = _with_input_hw(cfg, {"input_hw": start.input_hw} if start else None, "initial")
    ckpt = _resume_checkpoint(cfg, last)
    data = _load_data(cfg, out)
    run = _new_run(cfg, len(data.train), Preprocessing(input_hw=cfg.hw, mean=IMAGENET_MEAN, std=IMAGENET_STD))
    rng = np.random.default_rng(cfg.seed)
    history: list[dict] = []
    start_epoch, best = 0, -1.0
    if start is not None and ckpt is None:
        from export.finetune import start_weights

        init = start_weights(start, "segmentation", _calibration_inputs(data.train))
        _init_weights(cfg, run.model, init, start.path)
    if ckpt is not None:
        start_epoch, best, history = _restore(cfg, run, ckpt, last, rng)
    meta = _checkpoint_meta(cfg, data)
    for epoch in range(start_epoch, cfg.epochs):
        t = time.time()
        losses = _train_epoch(cfg, run, data.train, rng, epoch)
        ious = evaluate_cached(run.model, data.val, run.prep) if len(data.val) else []
        miou = float(np.mean(ious)) if ious else float("nan")
        row = {"epoch": epoch + 1, "loss": float(np.mean(losses)), "val_miou": miou, "seconds": time.time() - t,
               "lr": run.sched.get_last_lr()[0]}
        history.append(row)
        log.info("epoch %d/%d  loss %.4f  val mIoU %.4f  (%.0f s)", epoch + 1, cfg.epochs, row["loss"], miou,
                 row["seconds"])
        is_best = bool(ious) and miou > best
        best = max(best, miou) if ious else best
        payload = dict(meta, model=run.model.state_dict(), optimizer=run.opt.state_dict(),
                       scheduler=run.sched.state_dict(), rng=rng.bit_generator.state, torch_rng=torch.get_rng_state(),
                       epoch=epoch + 1, best_val_miou=best, val_miou=miou, history=history)
        _save_epoch(out, payload, is_best, history)
    return {"history": history, "best_val_miou": best, "out": str(out)}
