"""The flight envelope the bench draws its frames from, and the per-distance-band arithmetic.

The drone inspects trunks 1-4 m away (the LiDAR gate, ``sim.specs.sample_frame``'s range), in
every lighting the sim draws (``sim.LIGHTINGS``), on spruces 0.2-0.6 m across
(``sim.specs.sample_tree``). Work per frame follows the distance (the runtime scales each frame
so that a 2-3 mm hole reaches the model's trained size: a farther trunk shows more bark at a
larger scale), so the bench reports per distance band (``BANDS``).

``envelope_plan(frames, seed)``: stratified, seeded. Trees of 4 frames, one frame in each band
(distance uniform within it); tree diameters stratified over the sim's range (tree t of n in
the t-th n-quantile); frame i lit by ``LIGHTINGS[i % 5]`` (4 bands and 5 lightings are coprime:
every 20 frames cover every band x lighting pair); every fourth tree healthy (precision on bark
without holes). ``render_envelope`` writes it in the sim's campaign layout (BayerRG8).

``band_rows(runs)``: per band (then a band's width centred on the median distance, then all):
median / p90 wall and CPU ms per frame, YOLO tiles, m2 of bark per second (the frames' bark area
over their wall seconds: throughput on the timed frames) and hole P / R / F1 at the counting cut
(summed match counts).
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import statistics
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

BANDS: tuple[tuple[float, float], ...] = ((1.0, 1.75), (1.75, 2.5), (2.5, 3.25), (3.25, 4.0))
DIAMETER_RANGE_M = (0.2, 0.6)  # sim.specs.sample_tree: uniform(0.2, 0.6)
FRAMES_PER_TREE = len(BANDS)
# the envelope's median distance (2.5 m) is the edge of two bands: the "median" row holds the frames
# within a band's width of it, centred (2.125-2.875 m), and is the one the README quotes
MEDIAN_WINDOW_M = (2.125, 2.875)


def band_name(band: int) -> str:
    lo, hi = BANDS[band]
    return f"{lo:g}-{hi:g} m"


def band_of(distance_m: float) -> int:
    """Index of the band holding ``distance_m`` (a band holds [lo, hi); the last also its hi)."""
    for i, (lo, hi) in enumerate(BANDS):
        if lo <= distance_m < hi or (i == len(BANDS) - 1 and distance_m == hi):
            return i
    raise ValueError(f"distance {distance_m} m is outside the flight envelope {BANDS[0][0]}-{BANDS[-1][1]} m")


@dataclass(frozen=True)
class PlannedFrame:
    index: int  # frame number over the whole plan
    tree: int
    band: int
    distance_m: float
    lighting: str
    diameter_m: float
    state: str


def envelope_plan(frames: int, seed: int) -> list[PlannedFrame]:
    """``frames`` frames (rounded up to whole trees of one frame per band) over the envelope."""
    from sim import LIGHTINGS

    if frames < 1:
        raise ValueError(f"frames must be >= 1, got {frames}")
    trees = math.ceil(frames / FRAMES_PER_TREE)
    rng = np.random.default_rng([seed, 0xE7])
    lo_d, hi_d = DIAMETER_RANGE_M
    out = []
    for t in range(trees):
        diameter = lo_d + (t + float(rng.uniform(0.05, 0.95))) / trees * (hi_d - lo_d)
        state = "healthy" if t % 4 == 3 else "infested"
        for b, (lo, hi) in enumerate(BANDS):
            i = t * FRAMES_PER_TREE + b
            distance = float(rng.uniform(lo, hi))
            out.append(PlannedFrame(i, t, b, round(distance, 4), LIGHTINGS[i % len(LIGHTINGS)], round(diameter, 4),
                                    state))
    return out


def _frame_spec(rng: np.random.Generator, tree, p: PlannedFrame):
    """The sim's random frame of ``tree`` in ``p``'s light, moved to ``p``'s distance (the trunk's
    sideways offset rescaled so that it stays as far inside the field of view)."""
    from sim import sample_frame

    frame = sample_frame(rng, tree, p.lighting)
    half = lambda d: max(1e-6, d * 1024.0 / 7246.4 - tree.diameter_m / 2)  # noqa: E731 (sample_frame's rule)
    offset = frame.offset_m * half(p.distance_m) / half(frame.distance_m)
    return dataclasses.replace(frame, distance_m=p.distance_m, offset_m=offset)


def render_envelope(out: Path, plan: list[PlannedFrame], seed: int, scale: float = 1.0) -> Path:
    """The plan's frames written as a sim campaign (``sim.campaign``'s layout, BayerRG8)."""
    from sim import SimCamera, render_frame, sample_tree
    from sim.campaign import EXPOSURE_S, SIDECAR_FIELDS, frame_truth, smear_velocity_ned, write_png

    out = Path(out)
    (out / "truth").mkdir(parents=True, exist_ok=True)
    camera = SimCamera().scaled(scale) if scale != 1.0 else SimCamera()
    trees = sorted({p.tree for p in plan})
    tree_ids = [f"tree_{t:02d}" for t in trees]
    (out / "campaign.json").write_text(json.dumps({
        "format": "barkscan-campaign", "version": 1, "seed": seed, "pixel_format": "BayerRG8",
        "camera": camera.as_dict(), "trees": tree_ids, "envelope": [dataclasses.asdict(p) for p in plan]}, indent=1))
    clock = 0.0
    for t, tree_id in zip(trees, tree_ids):
        frames = [p for p in plan if p.tree == t]
        rng = np.random.default_rng([seed, 0xE8, t])
        tree = dataclasses.replace(sample_tree(rng, tree_id, frames[0].state), diameter_m=frames[0].diameter_m)
        tdir, tdir_truth = out / tree_id, out / "truth" / tree_id
        tdir.mkdir(exist_ok=True)
        tdir_truth.mkdir(exist_ok=True)
        rows = []
        for k, p in enumerate(frames):
            spec = _frame_spec(rng, tree, p)
            sim = render_frame(tree, spec, SimCamera(), scale=scale)
            name = f"frame_{k:03d}"
            write_png(tdir / f"{name}.png", sim.bayer, rgb=False)
            (tdir_truth / f"{name}.json").write_text(json.dumps(frame_truth(sim)) + "\n")
            write_png(tdir_truth / f"{name}_mask.png", sim.trunk_mask.astype(np.uint8) * 255, rgb=False)
            row = dict.fromkeys(SIDECAR_FIELDS, "0")
            vn, ve, vd = smear_velocity_ned(spec, 0.0)  # the motion of the frame's drawn smear (yaw 0)
            row.update(file=f"{name}.png", timestamp_s=f"{clock:.3f}", distance_m=f"{p.distance_m:.4f}",
                       down_m="-2.000", lat_deg="49.05", lon_deg="13.78", exposure_s=f"{EXPOSURE_S:g}",
                       vn_mps=f"{vn:.5f}", ve_mps=f"{ve:.5f}", vd_mps=f"{vd:.5f}")
            rows.append(row)
            clock += 0.5
        clock += 10.0
        with open(tdir / "frames.csv", "w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=SIDECAR_FIELDS)
            writer.writeheader()
            writer.writerows(rows)
    return out


# ---------------------------------------------------------------------------------------- per band


def _median(vals: list[float]) -> float | None:
    return round(statistics.median(vals), 2) if vals else None


def _p90(vals: list[float]) -> float | None:
    return round(float(np.percentile(vals, 90)), 2) if vals else None


def prf(tp: int, fp: int, fn: int) -> tuple[float, float, float]:
    """Precision, recall, F1 as ``offline.evaluate.MatchCounts`` defines them."""
    from offline.evaluate import MatchCounts

    c = MatchCounts(tp, fp, fn)
    return c.precision, c.recall, c.f1


def band_rows(runs: list[dict]) -> list[dict]:
    """Per band (then the median window, then ``all``): statistics of the timed frames ``runs``
    (worker run records with ``band``, ``distance_m``, ``usable``, ``e2e_ms``, ``cpu_ms.e2e``,
    ``tiles``, ``bark_m2`` and, on the first pass, ``match`` {tp, fp, fn} at the counting cut).

    Speed (ms, tiles, m2/s) over the usable frames (those that went through hole detection; a
    refused frame costs a millisecond and inspects no bark); P / R / F1 over every frame of the
    band (a refused frame's true holes are missed). ``frames``: usable timed frames; ``frames_all``:
    every timed frame."""
    lo_m, hi_m = MEDIAN_WINDOW_M

    def in_band(b: int) -> Callable[[dict], bool]:
        return lambda r: bool(r["band"] == b)

    groups: list[tuple[str, int | None, Callable[[dict], bool]]] = [
        (band_name(b), b, in_band(b)) for b in range(len(BANDS))]
    groups += [(f"median {lo_m:g}-{hi_m:g} m", None, lambda r: bool(lo_m <= r["distance_m"] < hi_m)),
               ("all", None, lambda r: True)]
    out = []
    for name, b, keep in groups:
        every = [r for r in runs if r.get("band") is not None and keep(r)]
        rs = [r for r in every if r.get("usable")]  # timed through hole detection: the speed figures
        wall = [r["e2e_ms"] for r in rs]
        cpu = [r["cpu_ms"]["e2e"] for r in rs if (r.get("cpu_ms") or {}).get("e2e") is not None]
        tiles = [r["tiles"] for r in rs if r.get("tiles") is not None]
        area = sum(r["bark_m2"] for r in rs if r.get("bark_m2") is not None)
        wall_area = sum(r["e2e_ms"] for r in rs if r.get("bark_m2") is not None) / 1e3
        cpu_area = sum(r["cpu_ms"]["e2e"] for r in rs if r.get("bark_m2") is not None
                       and (r.get("cpu_ms") or {}).get("e2e") is not None) / 1e3
        matched = [r["match"] for r in every if r.get("match") is not None]
        tp, fp, fn = (sum(m[k] for m in matched) for k in ("tp", "fp", "fn"))
        p, rec, f1 = prf(tp, fp, fn) if matched else (None, None, None)
        distances = [r["distance_m"] for r in every if r.get("distance_m") is not None]
        out.append({
            "band": name, "band_index": b, "frames": len(rs), "frames_all": len(every),
            "distinct_frames": len({r["frame"] for r in every}),
            "distance_m_median": _median(distances),
            "wall_ms_median": _median(wall), "wall_ms_p90": _p90(wall),
            "cpu_ms_median": _median(cpu), "cpu_ms_p90": _p90(cpu),
            "tiles_mean": round(float(np.mean(tiles)), 2) if tiles else None,
            "bark_m2_mean": round(area / len([r for r in rs if r.get("bark_m2") is not None]), 4)
            if any(r.get("bark_m2") is not None for r in rs) else None,
            "m2_per_s": round(area / wall_area, 3) if wall_area > 0 else None,
            "m2_per_cpu_s": round(area / cpu_area, 3) if cpu_area > 0 else None,
            "tp": tp, "fp": fp, "fn": fn, "matched_frames": len(matched),
            "precision": None if p is None else round(p, 3), "recall": None if rec is None else round(rec, 3),
            "f1": None if f1 is None else round(f1, 3),
        })
    return out


def frames_per_hover(wall_ms: float | None, hover_s: float, interval_s: float = 0.0) -> int | None:
    """Frames the onboard loop finishes in a hover of ``hover_s`` seconds: it processes one frame at
    a time (the camera's queue drops the rest) and takes a frame no sooner than ``interval_s`` after
    the last; the first frame starts at once."""
    if not wall_ms or wall_ms <= 0 or hover_s < 0:
        return None
    per = max(wall_ms / 1e3, interval_s)
    return int(math.floor(hover_s / per + 1e-9))


__all__ = ["BANDS", "MEDIAN_WINDOW_M", "band_of", "band_name", "envelope_plan", "render_envelope", "band_rows",
           "frames_per_hover", "prf"]
