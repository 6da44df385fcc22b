"""Tile geometry for small-object detection on large frames, as pure functions.

* :func:`axis_starts` / :func:`tile_grid`: tiles of a fixed size that cover a box (the trunk's
  bounding box) inside the image, consecutive tiles overlapping by at least ``overlap_px``.
* Each tile *owns* the part of the plane up to the middle of its overlaps with its neighbours
  (:attr:`Tile.owned_xyxy`); a detection is kept only by the tile that owns its centre, so an
  object no larger than the overlap is reported exactly once even when it sits on a tile border.
* :func:`tiles_on_mask`: the tiles that own a pixel of the trunk mask (the others cannot add a
  detection that the merge keeps).
* :func:`letterbox_geometry` / :func:`letterbox`: the official YOLOv7 ``detect.py`` letterbox
  (``r = min(H/h, W/w)``, INTER_LINEAR, pad 114, pads ``round(d - 0.1)`` top/left and
  ``round(d + 0.1)`` bottom/right) and its undo (``box -= [dw, dh, dw, dh]; box /= r``).
* :func:`nms`: greedy non-maximum suppression, within a tile and, with ``group``, across tiles;
  the one copy (the training side's validation imports it too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from runtime.stages.resample import area_downscale

PAD_VALUE = 114


def axis_starts(lo: float, hi: float, tile: int, overlap: int, limit: int) -> tuple[int, ...]:
    """Start offsets of tiles of length ``tile`` covering [lo, hi) on an axis of length ``limit``.

    Tiles stay inside [0, limit) (an axis shorter than a tile gets one tile at 0, cut to the
    axis); consecutive tiles overlap by at least ``overlap``; starts are spread evenly.
    """
    if tile <= 0 or limit <= 0:
        raise ValueError(f"tile ({tile}) and axis length ({limit}) must be > 0")
    if not 0 <= overlap < tile:
        raise ValueError(f"overlap {overlap} must be in [0, tile={tile})")
    if tile >= limit:
        return (0,)
    lo, hi = max(0, math.floor(lo)), min(limit, math.ceil(hi))
    if hi <= lo:
        raise ValueError(f"empty range [{lo}, {hi}) on an axis of length {limit}")
    span = hi - lo
    if span <= tile:
        start = int(round(lo - (tile - span) / 2))
        return (min(max(start, 0), limit - tile),)
    n = math.ceil((span - overlap) / (tile - overlap))
    first, last = lo, hi - tile
    first, last = min(max(first, 0), limit - tile), min(max(last, 0), limit - tile)
    starts = [int(round(first + i * (last - first) / (n - 1))) for i in range(n)]
    return tuple(starts)


def owned_intervals(starts: tuple[int, ...], tile: int) -> tuple[tuple[float, float], ...]:
    """Per tile, the interval it owns: from the middle of the overlap with the previous tile to the
    middle of the overlap with the next (the first and last extend to infinity)."""
    bounds = [(starts[i + 1] + starts[i] + tile) / 2.0 for i in range(len(starts) - 1)]
    lows = [-math.inf] + bounds
    highs = bounds + [math.inf]
    return tuple(zip(lows, highs))


@dataclass(frozen=True)
class Tile:
    xyxy: tuple[int, int, int, int]  # pixels of the source image, x1/y1 exclusive
    owned_xyxy: tuple[float, float, float, float]

    @property
    def width_px(self) -> int:
        return self.xyxy[2] - self.xyxy[0]

    @property
    def height_px(self) -> int:
        return self.xyxy[3] - self.xyxy[1]

    def owns(self, xy: np.ndarray) -> np.ndarray:
        x0, y0, x1, y1 = self.owned_xyxy
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        return (xy[:, 0] >= x0) & (xy[:, 0] < x1) & (xy[:, 1] >= y0) & (xy[:, 1] < y1)


def tile_grid(bbox_xyxy: tuple[float, float, float, float], image_wh: tuple[int, int],
              tile_px: int | tuple[int, int], overlap_px: int) -> list[Tile]:
    """Tiles of ``tile_px`` (a side, or (width, height); cut to the image when it is smaller)
    covering ``bbox_xyxy``, row-major."""
    x0, y0, x1, y1 = bbox_xyxy
    w, h = image_wh
    tile_w, tile_h = (tile_px, tile_px) if isinstance(tile_px, int) else tile_px
    xs = axis_starts(x0, x1, tile_w, min(overlap_px, tile_w - 1), w)
    ys = axis_starts(y0, y1, tile_h, min(overlap_px, tile_h - 1), h)
    tw, th = min(tile_w, w), min(tile_h, h)
    own_x, own_y = owned_intervals(xs, tw), owned_intervals(ys, th)
    return [Tile((sx, sy, sx + tw, sy + th), (ox[0], oy[0], ox[1], oy[1]))
            for sy, oy in zip(ys, own_y) for sx, ox in zip(xs, own_x)]


def tiles_on_mask(tiles: list[Tile], mask: np.ndarray, margin_px: int = 0) -> list[Tile]:
    """The tiles that own at least one ``mask`` pixel, in order.

    A detection is kept only by the tile that owns its centre (``Tile.owns``) and only when the
    pixel holding that centre is on the mask (the detector's merge), so a tile that owns no mask
    pixel can add no detection: over a slanted or narrow trunk its bounding box has many such
    tiles. A model may place a centre up to half a stride outside its tile: ``margin_px`` widens
    the tile by that much (the owned bounds still apply)."""
    h, w = mask.shape[:2]
    out = []
    for t in tiles:
        x0, y0, x1, y1 = t.xyxy
        ox0, oy0, ox1, oy1 = t.owned_xyxy
        # centres cx in [ox0, ox1) lie in the pixels floor(ox0) .. ceil(ox1) - 1
        px0 = max(x0 - margin_px, math.floor(ox0) if math.isfinite(ox0) else x0 - margin_px, 0)
        py0 = max(y0 - margin_px, math.floor(oy0) if math.isfinite(oy0) else y0 - margin_px, 0)
        px1 = min(x1 + margin_px, math.ceil(ox1) if math.isfinite(ox1) else x1 + margin_px, w)
        py1 = min(y1 + margin_px, math.ceil(oy1) if math.isfinite(oy1) else y1 + margin_px, h)
        if px1 > px0 and py1 > py0 and mask[py0:py1, px0:px1].any():
            out.append(t)
    return out


@dataclass(frozen=True)
class Letterbox:
    ratio: float
    new_wh: tuple[int, int]  # resized content size
    pad_ltrb: tuple[int, int, int, int]  # integer pads actually applied
    dwdh: tuple[float, float]  # half pads (floats) used to undo, as detect.py's scale_coords


def letterbox_geometry(src_hw: tuple[int, int], dst_hw: tuple[int, int], max_ratio: float | None = None) -> Letterbox:
    """detect.py letterbox to a fixed shape (``auto=False``); ``max_ratio`` caps the scale."""
    h, w = src_hw
    H, W = dst_hw
    r = min(H / h, W / w)
    if max_ratio is not None:
        r = min(r, max_ratio)
    new_w, new_h = int(round(w * r)), int(round(h * r))
    dw, dh = (W - new_w) / 2, (H - new_h) / 2
    top, bottom = int(round(dh - 0.1)), int(round(dh + 0.1))
    left, right = int(round(dw - 0.1)), int(round(dw + 0.1))
    # scale_coords undoes with the pads implied by the gain, (W - w*r)/2, not the rounded ones
    return Letterbox(r, (new_w, new_h), (left, top, right, bottom), ((W - w * r) / 2, (H - h * r) / 2))


def letterbox(img: np.ndarray, dst_hw: tuple[int, int], max_ratio: float | None = None,
              downscale: int = cv2.INTER_LINEAR) -> tuple[np.ndarray, Letterbox]:
    """detect.py's letterbox; ``downscale``: the interpolation where the content shrinks
    (detect.py: INTER_LINEAR; YOLOv7's training loader: INTER_AREA)."""
    g = letterbox_geometry(img.shape[:2], dst_hw, max_ratio)
    if (img.shape[1], img.shape[0]) != g.new_wh:
        if g.ratio < 1.0 and downscale == cv2.INTER_AREA:
            img = area_downscale(img, g.new_wh)  # the box average, through exact halvings
        else:
            img = cv2.resize(img, g.new_wh, interpolation=cv2.INTER_LINEAR if g.ratio >= 1.0 else downscale)
    left, top, right, bottom = g.pad_ltrb
    out = cv2.copyMakeBorder(img, top, bottom, left, right, cv2.BORDER_CONSTANT, value=(PAD_VALUE,) * 3)
    return out, g


def undo_letterbox(xyxy: np.ndarray, g: Letterbox, src_hw: tuple[int, int] | None) -> np.ndarray:
    """Letterboxed xyxy -> source-image xyxy, clipped to ``src_hw`` (None: not clipped)."""
    dw, dh = g.dwdh
    b = (np.asarray(xyxy, np.float64).reshape(-1, 4) - [dw, dh, dw, dh]) / g.ratio
    if src_hw is None:
        return b
    h, w = src_hw
    b[:, [0, 2]] = b[:, [0, 2]].clip(0, w)
    b[:, [1, 3]] = b[:, [1, 3]].clip(0, h)
    return b


def nms(xyxy: np.ndarray, score: np.ndarray, iou: float, group: np.ndarray | None = None) -> np.ndarray:
    """Indices kept by greedy NMS, highest score first (equal scores: the earlier box first).

    The best remaining box is kept and suppresses the remaining boxes whose IoU with it exceeds
    ``iou`` (IoU in the boxes' own dtype; a union of 0, two empty boxes, counts as no overlap).
    With ``group`` (one label per box, e.g. its tile), a box suppresses only boxes of other groups:
    within a tile NMS already ran, across tiles the overlap strips hold the duplicates.

    Not ``cv2.dnn.NMSBoxes``: it drops boxes scoring 0 (its score threshold is strict and must be
    >= 0), counts two empty boxes as overlapping fully, computes the IoU in double precision from
    (x, y, w, h) (float32 boxes at the threshold then go the other way), and its batched form is
    class-aware the other way round (boxes suppress only their own class), so it cannot do the
    across-tiles merge.
    """
    order = np.argsort(-score, kind="stable")
    keep = []
    area = (xyxy[:, 2] - xyxy[:, 0]) * (xyxy[:, 3] - xyxy[:, 1])
    while order.size:
        i, rest = order[0], order[1:]
        keep.append(i)
        lt = np.maximum(xyxy[i, :2], xyxy[rest, :2])
        rb = np.minimum(xyxy[i, 2:], xyxy[rest, 2:])
        inter = np.clip(rb - lt, 0, None).prod(1)
        suppress = inter / np.maximum(area[i] + area[rest] - inter, 1e-9) > iou
        if group is not None:
            suppress &= group[rest] != group[i]
        order = rest[~suppress]
    return np.asarray(keep, np.int64)


def hole_scale(expected_hole_px: float, model_hole_px: float, lo: float = 0.25, hi: float = 4.0) -> float:
    """Resize factor that brings holes of ``expected_hole_px`` to the size the model was trained at."""
    if expected_hole_px <= 0 or model_hole_px <= 0:
        raise ValueError(f"hole sizes must be > 0, got expected {expected_hole_px}, model {model_hole_px}")
    return float(min(max(model_hole_px / expected_hole_px, lo), hi))


def fitted_tile_px(span_px: float, max_tile_px: int, overlap_px: int, limit_px: int) -> int:
    """The shortest tile length (source px) whose fewest tiles of at most ``max_tile_px``, overlapping
    by ``overlap_px``, cover a span of ``span_px`` on an axis of ``limit_px``: one tile of the span
    when it fits, else n tiles of equal length, n = ceil((span - overlap) / (max - overlap))."""
    if max_tile_px <= overlap_px:
        raise ValueError(f"tile length {max_tile_px} must exceed the overlap {overlap_px}")
    span = max(1.0, min(float(span_px), float(limit_px)))
    if span <= max_tile_px:
        return max(1, min(int(math.ceil(span)), limit_px))
    n = math.ceil((span - overlap_px) / (max_tile_px - overlap_px))
    return min(int(math.ceil((span + (n - 1) * overlap_px) / n)), max_tile_px, limit_px)


def source_tile_px(input_px: int, scale: float) -> int:
    """Source pixels per tile side so that a tile letterboxes to ``input_px`` at ``scale``."""
    return max(1, int(round(input_px / scale)))
