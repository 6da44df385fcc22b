"""COCO run-length encoding (RLE) of binary masks, without pycocotools.

A COCO RLE is ``{"size": [height, width], "counts": ...}``. The runs go down the columns
(column-major, Fortran order, as pycocotools stores masks), alternate background / foreground and
start with a background run (0 when the first pixel is foreground). ``counts`` is either the plain
list of run lengths (CVAT writes this for masks, with ``iscrowd: 1``) or pycocotools' compressed
string: each run as the difference to the run two before it (from the fourth run on), in 5-bit
groups, lowest first, bit 0x20 meaning "another group follows", bit 0x10 of the last group the
sign, each group + 48 as an ASCII character.

Bad input is an ``InputError`` naming ``where`` (the file and annotation the caller is reading).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from runtime.errors import InputError


def encode(mask: np.ndarray) -> dict:
    """The uncompressed COCO RLE of a 2-D bool mask: {"size": [h, w], "counts": [run, ...]}."""
    mask = np.asarray(mask)
    if mask.ndim != 2:
        raise ValueError(f"mask must be 2-D, got shape {mask.shape}")
    flat = mask.T.ravel().astype(bool)
    if not flat.size:
        return {"size": list(mask.shape), "counts": []}
    change = np.flatnonzero(flat[1:] != flat[:-1]) + 1
    counts = np.diff(np.concatenate([[0], change, [flat.size]])).tolist()
    if flat[0]:
        counts = [0] + counts
    return {"size": [int(v) for v in mask.shape], "counts": [int(c) for c in counts]}


def compress(counts: Sequence[int]) -> str:
    """pycocotools' string form of the run lengths ``counts``."""
    out = []
    for i, run in enumerate(counts):
        x = int(run) - (int(counts[i - 2]) if i > 2 else 0)
        more = True
        while more:
            c = x & 0x1F
            x >>= 5
            more = (x != -1) if (c & 0x10) else (x != 0)
            if more:
                c |= 0x20
            out.append(chr(c + 48))
    return "".join(out)


def decompress(text: str | bytes, where: str = "RLE") -> list[int]:
    """The run lengths of pycocotools' string form (the inverse of ``compress``)."""
    data = text.encode("ascii", "replace") if isinstance(text, str) else bytes(text)
    out: list[int] = []
    i = 0
    while i < len(data):
        x, k, more = 0, 0, True
        while more:
            if i >= len(data):
                raise InputError(f"{where}: compressed RLE counts end inside a run (truncated string?)")
            c = data[i] - 48
            if not 0 <= c < 64:
                raise InputError(f"{where}: compressed RLE counts hold {chr(data[i])!r} at position {i}, "
                                 "outside '0'..'o' (not pycocotools' string form)")
            x |= (c & 0x1F) << (5 * k)
            more = bool(c & 0x20)
            i += 1
            k += 1
            if not more and (c & 0x10):
                x |= -1 << (5 * k)
        if len(out) > 2:
            x += out[-2]
        out.append(x)
    return out


def counts_of(rle: dict, where: str = "RLE") -> list[int]:
    """The run lengths of an RLE in either form, checked to be non-negative integers."""
    counts = rle.get("counts") if isinstance(rle, dict) else None
    if isinstance(counts, (str, bytes)):
        runs = decompress(counts, where)
    elif isinstance(counts, list):
        if not all(isinstance(c, (int, float)) and float(c) == int(c) for c in counts):
            raise InputError(f"{where}: RLE counts must be integers")
        runs = [int(c) for c in counts]
    else:
        raise InputError(f"{where}: RLE needs 'counts' (a list of run lengths or pycocotools' string), "
                         f"got {type(counts).__name__}")
    if any(c < 0 for c in runs):
        raise InputError(f"{where}: RLE has a negative run length")
    if any(c > 2**53 for c in runs):
        raise InputError(f"{where}: RLE has a run length beyond any image ({max(runs)})")
    return runs


def size_of(rle: dict, where: str = "RLE") -> tuple[int, int]:
    size = rle.get("size") if isinstance(rle, dict) else None
    if not (isinstance(size, (list, tuple)) and len(size) == 2
            and all(isinstance(v, (int, float)) and float(v) == int(v) and v >= 0 for v in size)):
        raise InputError(f"{where}: RLE needs 'size': [height, width], got {size!r}")
    return int(size[0]), int(size[1])


def decode(rle: dict, where: str = "RLE") -> np.ndarray:
    """The HxW bool mask of a COCO RLE (either form); InputError when the runs do not fill h x w."""
    h, w = size_of(rle, where)
    counts = np.asarray(counts_of(rle, where), np.int64)
    total = int(counts.sum())
    if total != h * w:
        raise InputError(f"{where}: RLE size {h}x{w} is {h * w} pixels but its run lengths sum to {total}")
    flat = np.repeat(np.arange(len(counts)) % 2 == 1, counts)
    return flat.reshape(w, h).T.copy()
