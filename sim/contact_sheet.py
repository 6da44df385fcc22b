"""A contact sheet to judge realism at a glance: one frame per lighting (plus a healthy tree in
direct sun), each with the trunk-mask outline and the holes drawn, and a 1:1 crop of full
resolution around a hole cluster (holes ringed in red, distractors left unmarked). With
``--families`` two more rows: one frame per bark family and one per background family
(``sim.families``; the last background column also with a jittered camera).

    python -m sim.contact_sheet docs/contact_sheet.png [--seed 4] [--families]
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import cv2
import numpy as np

from .camera import LIGHTINGS
from .families import BACKGROUND_FAMILIES, BARK_FAMILIES, FamilyMix
from .render import SimFrame, render_frame
from .specs import sample_frame, sample_tree

COLUMN_PX = 240


def _crop_centre(f: SimFrame) -> tuple[float, float]:
    """The hole with the most neighbours within 120 px, else a distractor, else the trunk's middle."""
    pts = f.holes[:, :2] if len(f.holes) else f.distractors[:, :2]
    if len(pts):
        d = np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])
        inside = f.trunk_mask[np.clip(np.round(pts[:, 1]).astype(int), 0, f.trunk_mask.shape[0] - 1),
                              np.clip(np.round(pts[:, 0]).astype(int), 0, f.trunk_mask.shape[1] - 1)]
        score = (d < 120).sum(axis=1) + 1000 * inside
        x, y = pts[int(np.argmax(score))]
        return float(x), float(y)
    ys, xs = np.nonzero(f.trunk_mask)
    return float(xs.mean()), float(ys.mean())


def _column(f: SimFrame, title: str | None = None) -> np.ndarray:
    h, w = f.trunk_mask.shape
    s = COLUMN_PX / w
    small = cv2.resize(f.rgb, (COLUMN_PX, round(h * s)), interpolation=cv2.INTER_AREA)
    mask_small = cv2.resize(f.trunk_mask.astype(np.uint8), small.shape[1::-1], interpolation=cv2.INTER_NEAREST)
    contours, _ = cv2.findContours(mask_small, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(small, contours, -1, (60, 255, 60), 1, cv2.LINE_AA)
    for x, y, _ in f.holes:
        cv2.circle(small, (round(x * s), round(y * s)), 2, (255, 40, 40), -1, cv2.LINE_AA)
    cx, cy = _crop_centre(f)
    c = COLUMN_PX
    x0 = int(np.clip(round(cx - c / 2), 0, w - c))
    y0 = int(np.clip(round(cy - c / 2), 0, h - c))
    crop = f.rgb[y0:y0 + c, x0:x0 + c].copy()
    for x, y, r in f.holes:
        if x0 <= x < x0 + c and y0 <= y < y0 + c:
            cv2.circle(crop, (round(x - x0), round(y - y0)), round(1.8 * r + 3), (255, 40, 40), 1, cv2.LINE_AA)
    # where the crop comes from
    cv2.rectangle(small, (round(x0 * s), round(y0 * s)), (round((x0 + c) * s), round((y0 + c) * s)), (255, 255, 0), 1)
    label = np.full((34, COLUMN_PX, 3), 20, np.uint8)
    text1 = title or f"{f.lighting} {f.tree.state}"
    text2 = f"{f.distance_m:.1f} m, {len(f.holes)} holes, {len(f.distractors)} distr."
    if title:
        text2 = f"{f.lighting}, {f.distance_m:.1f} m, {len(f.holes)} holes"
    cv2.putText(label, text1, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (235, 235, 235), 1, cv2.LINE_AA)
    cv2.putText(label, text2, (4, 29), cv2.FONT_HERSHEY_SIMPLEX, 0.38, (200, 200, 200), 1, cv2.LINE_AA)
    return np.vstack([label, small, crop])


def _row(cols: list[np.ndarray], n: int) -> np.ndarray:
    gap = np.full((cols[0].shape[0], 4, 3), 255, np.uint8)
    parts = []
    for col in cols:
        parts += [col, gap]
    row = np.hstack(parts[:-1])
    width = n * COLUMN_PX + (n - 1) * 4
    return np.hstack([row, np.full((row.shape[0], width - row.shape[1], 3), 255, np.uint8)])


def family_columns(seed: int = 4) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """One column per bark family (forest behind) and one per background family (varied bark);
    infested trees 1.3-2.7 m away, lightings in turn."""
    bark_cols: list[np.ndarray] = []
    bg_cols: list[np.ndarray] = []
    base = dataclasses.replace(FamilyMix.all(), camera_jitter=False)
    cases = [("bark", fam) for fam in BARK_FAMILIES] + [("background", fam) for fam in BACKGROUND_FAMILIES]
    for i, (axis, fam) in enumerate(cases):
        rng = np.random.default_rng([seed, 100 + i])
        jitter = axis == "background" and fam == BACKGROUND_FAMILIES[-1]
        mix = dataclasses.replace(base, camera_jitter=jitter, **{axis: (fam,)},
                                  **({"background": ("forest",)} if axis == "bark" else {}))
        tree = sample_tree(rng, f"fam_{i}", "infested", families=mix)
        tree = dataclasses.replace(tree, density_per_m2=max(tree.density_per_m2, 120.0))
        frame = sample_frame(rng, tree, LIGHTINGS[i % 3], families=mix)
        frame = dataclasses.replace(frame, distance_m=round(1.3 + 0.35 * (i % 5), 2))
        title = f"{tree.bark_family}" + (f" ({tree.scan_texture})" if tree.scan_texture else "")
        title += f" / {frame.background}" + (" +cam" if jitter else "")
        (bark_cols if axis == "bark" else bg_cols).append(_column(render_frame(tree, frame), title))
    return bark_cols, bg_cols


def contact_sheet(seed: int = 4, families: bool = False) -> np.ndarray:
    """RGB contact sheet image (with ``families``: two more rows, bark and background families)."""
    cases = [(light, "infested") for light in LIGHTINGS] + [("direct_sun", "healthy")]
    cols = []
    for i, (light, state) in enumerate(cases):
        rng = np.random.default_rng([seed, i])
        tree = sample_tree(rng, f"sheet_{i}", state)
        if state == "infested":
            tree = dataclasses.replace(tree, density_per_m2=max(tree.density_per_m2, 120.0))
        frame = sample_frame(rng, tree, light)
        frame = dataclasses.replace(frame, distance_m=round(1.3 + 0.35 * i, 2))
        cols.append(_column(render_frame(tree, frame)))
    if not families:
        gap = np.full((cols[0].shape[0], 4, 3), 255, np.uint8)
        parts = []
        for col in cols:
            parts += [col, gap]
        return np.hstack(parts[:-1])
    bark_cols, bg_cols = family_columns(seed)
    n = max(len(cols), len(bark_cols), len(bg_cols))
    rows = [_row(cols, n), _row(bark_cols, n), _row(bg_cols, n)]
    height = max(r.shape[0] for r in rows)
    rows = [np.vstack([r, np.full((height - r.shape[0], r.shape[1], 3), 255, np.uint8)]) for r in rows]
    sep = np.full((6, rows[0].shape[1], 3), 255, np.uint8)
    return np.vstack([rows[0], sep, rows[1], sep, rows[2]])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--seed", type=int, default=4)
    parser.add_argument("--families", action="store_true", help="add a row per family axis (bark, background)")
    args = parser.parse_args(argv)
    sheet = contact_sheet(args.seed, families=args.families)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(args.out), cv2.cvtColor(sheet, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    print(f"{args.out}: {sheet.shape[1]}x{sheet.shape[0]}, {args.out.stat().st_size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
