"""Images and masks of a COCO split, decoded once and kept at a reduced size for training.

Decoding a 5 MP PNG costs far more than a training step's augmentation, so every image is read
once, resized (INTER_AREA, as the runtime does) to ``cache_hw`` (a margin above the network
input, for scale/crop augmentation) and kept in memory; the arrays are also saved beside the
checkpoints so a resumed run skips the decoding.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from runtime.errors import InputError

from .coco import Sample, decode_mask, read_rgb

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class CachedImages:
    images: np.ndarray  # [N, h, w, 3] uint8 RGB
    masks: np.ndarray  # [N, h, w] uint8, trunk coverage 0..255
    samples: tuple[Sample, ...]

    def __len__(self) -> int:
        return len(self.samples)


def cache_hw_for(input_hw: tuple[int, int], margin: float = 1.5) -> tuple[int, int]:
    return int(round(input_hw[0] * margin)), int(round(input_hw[1] * margin))


def _key(samples, cache_hw) -> str:
    h = hashlib.sha1(repr(cache_hw).encode())
    for s in samples:
        st = s.path.stat()
        h.update(f"{s.path}|{st.st_size}|{st.st_mtime_ns}|{len(s.segmentations)}".encode())
    return h.hexdigest()[:12]


def load_cached(samples: tuple[Sample, ...], cache_hw: tuple[int, int], cache_dir: Path | None = None) -> CachedImages:
    if not samples:
        return CachedImages(np.zeros((0, *cache_hw, 3), np.uint8), np.zeros((0, *cache_hw), np.uint8), ())
    path = None
    if cache_dir is not None:
        path = Path(cache_dir) / f"cache-{cache_hw[0]}x{cache_hw[1]}-{_key(samples, cache_hw)}.npz"
        if path.is_file():
            with np.load(path) as z:
                return CachedImages(z["images"], z["masks"], tuple(samples))
    n = len(samples)
    images = np.zeros((n, *cache_hw, 3), np.uint8)
    masks = np.zeros((n, *cache_hw), np.uint8)
    size = (cache_hw[1], cache_hw[0])
    for i, s in enumerate(samples):
        rgb = read_rgb(s.path, (s.width, s.height))
        mask = decode_mask(s)
        if mask.shape != rgb.shape[:2]:
            raise InputError(f"{s.path}: mask {mask.shape} and image {rgb.shape[:2]} differ")
        images[i] = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
        masks[i] = cv2.resize(mask.astype(np.uint8) * 255, size, interpolation=cv2.INTER_AREA)
        if (i + 1) % 100 == 0:
            log.info("decoded %d/%d images", i + 1, n)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp.npz")
        np.savez(tmp, images=images, masks=masks)
        tmp.replace(path)
    return CachedImages(images, masks, tuple(samples))
