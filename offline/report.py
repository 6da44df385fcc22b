"""Run reports: the thesis-style table on the terminal, trees.csv, frames.csv, report.html (table,
per-tree evidence crops with the detected holes drawn, the calibration plot, embedded as base64
PNG so the file stands alone) and trees.geojson when positions are known.

A tree the campaign lists but that has no folder is reported too, never dropped: state
``unknown`` with its reason (``missing``: tree id -> reason). trees.csv then gains a last column,
``reason`` (empty for diagnosed trees), so that a report without such trees keeps its columns.
"""

from __future__ import annotations

import base64
import csv
import html
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import cv2
import numpy as np

from offline.charts import png_bytes
from runtime.records import FrameResult, TreeDiagnosis

TREE_COLUMNS = ("tree_id", "images", "hpa_per_m2", "p_healthy", "p_infested", "confidence", "state")
REASON_COLUMN = "reason"  # trees.csv's last column when some tree could not be diagnosed
FRAME_COLUMNS = ("tree_id", "frame_id", "capture_time_s", "usable", "reason", "distance_m", "trunk_width_px",
                 "trunk_height_px", "area_m2", "n_holes", "hpa_per_m2", "detector", "debayer_ms", "segment_ms",
                 "quality_ms", "holes_ms", "total_ms")
STATE_BGR = {"infested": (40, 40, 220), "healthy": (60, 170, 40), "unknown": (0, 160, 230)}


def _p(v: float) -> str:
    if v == 0:
        return "0"
    return f"{v:.3f}" if 1e-3 <= abs(v) < 1e4 else f"{v:.1e}"


def _hpa(v: float | None) -> str:
    return "-" if v is None else f"{v:.2f}"


def format_table(diagnoses: Sequence[TreeDiagnosis], missing: Mapping[str, str] | None = None) -> str:
    """Thesis table 5.1: tree, images, hpa, p_h, p_i, CM, state; then the trees not diagnosed."""
    head = f"{'tree':<12} {'imgs':>4} {'hpa':>8} {'p_h':>9} {'p_i':>9} {'CM':>6}  state"
    lines = [head, "-" * len(head)]
    for d in diagnoses:
        lines.append(f"{d.tree_id:<12} {d.images:>4} {_hpa(d.hpa_per_m2):>8} {_p(d.p_healthy):>9} "
                     f"{_p(d.p_infested):>9} {d.confidence:>6.3f}  {d.state}")
    for tree_id, reason in (missing or {}).items():
        lines.append(f"{tree_id:<12} {0:>4} {'-':>8} {'-':>9} {'-':>9} {'-':>6}  unknown: {reason}")
    return "\n".join(lines)


def _num(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}" if math.isfinite(v) else ""
    return str(v)


def write_trees_csv(path: Path, diagnoses: Sequence[TreeDiagnosis], missing: Mapping[str, str] | None = None) -> None:
    """One row per diagnosed tree, then one per tree in ``missing`` (no frames: empty numbers,
    state unknown, the reason in the extra last column that only such trees add)."""
    extra = [""] if missing else []
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(TREE_COLUMNS + ((REASON_COLUMN,) if missing else ()))
        for d in diagnoses:
            w.writerow([d.tree_id, d.images, _num(d.hpa_per_m2), _num(d.p_healthy), _num(d.p_infested),
                        _num(d.confidence), d.state] + extra)
        for tree_id, reason in (missing or {}).items():
            w.writerow([tree_id, 0, "", "", "", "", "unknown", reason])


def write_frames_csv(path: Path, results: Sequence[FrameResult]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(FRAME_COLUMNS)
        for r in results:
            t = r.timings  # a stage that did not run: an empty cell
            w.writerow([r.tree_id, r.frame_id, _num(r.capture_time_s), int(r.usable), r.reason or "",
                        _num(r.distance_m), _num(r.trunk_width_px), _num(r.trunk_height_px), _num(r.area_m2),
                        r.n_holes, _num(r.hpa_per_m2), r.detector]
                       + [_num(v) for v in (t.debayer_ms, t.segment_ms, t.quality_ms, t.holes_ms, t.total_ms)])


def write_geojson(path: Path, diagnoses: Sequence[TreeDiagnosis]) -> bool:
    """Points for trees with a global position; False (nothing written) when none has one."""
    feats = []
    for d in diagnoses:
        p = d.position
        if p is None or p.lat_deg is None or p.lon_deg is None:
            continue
        feats.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": [p.lon_deg, p.lat_deg]},
                      "properties": {"tree_id": d.tree_id, "state": d.state, "confidence": d.confidence,
                                     "hpa_per_m2": d.hpa_per_m2, "images": d.images,
                                     "north_m": p.north_m, "east_m": p.east_m}})
    if not feats:
        return False
    path.write_text(json.dumps({"type": "FeatureCollection", "features": feats}, indent=1), encoding="utf-8")
    return True


def evidence_crop(rgb: np.ndarray, result: FrameResult, max_side_px: int = 360) -> np.ndarray:
    """The trunk's box of the frame (BGR), holes drawn as magenta circles, at most max_side_px."""
    x0, y0, x1, y1 = result.trunk_bbox_xyxy or (0, 0, rgb.shape[1], rgb.shape[0])
    crop = cv2.cvtColor(np.ascontiguousarray(rgb[y0:y1, x0:x1]), cv2.COLOR_RGB2BGR)
    s = min(1.0, max_side_px / max(crop.shape[:2]))
    if s < 1.0:
        crop = cv2.resize(crop, (max(1, round(crop.shape[1] * s)), max(1, round(crop.shape[0] * s))),
                          interpolation=cv2.INTER_AREA)
    for (x, y), r in zip(result.holes.xy_px, result.holes.radius_px):
        c = (int(round((x - x0) * s)), int(round((y - y0) * s)))
        cv2.circle(crop, c, max(3, int(round(r * s * 2.0))), (255, 0, 255), 1, cv2.LINE_AA)
    return crop


def _img_tag(img: np.ndarray, alt: str) -> str:
    data = base64.b64encode(png_bytes(img)).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'


def write_html(path: Path, diagnoses: Sequence[TreeDiagnosis], frames: Mapping[str, Sequence[FrameResult]],
               crops: Mapping[str, Sequence[tuple[FrameResult, np.ndarray]]], plots: Sequence[tuple[str, np.ndarray]],
               meta: Mapping[str, str], missing: Mapping[str, str] | None = None) -> None:
    esc = html.escape
    out = ["<!doctype html><html><head><meta charset='utf-8'><title>barkscan report</title><style>",
           "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{padding:3px 8px;"
           "border-bottom:1px solid #ccc;text-align:right}th{background:#eee}.infested{color:#c00;font-weight:bold}"
           ".healthy{color:#282}.unknown{color:#c80}.ev img{margin:4px;border:1px solid #999}"
           "td.l,th.l{text-align:left}</style></head><body><h1>barkscan diagnosis</h1><p>"]
    out += [f"{esc(k)}: <code>{esc(str(v))}</code><br>" for k, v in meta.items()]
    out.append("</p><h2>Trees</h2><table><tr><th class=l>tree</th><th>images</th><th>frames</th><th>holes</th>"
               "<th>area m&sup2;</th><th>hpa</th><th>p_h</th><th>p_i</th><th>CM</th><th class=l>state</th></tr>")
    for d in diagnoses:
        out.append(f"<tr><td class=l><a href='#t-{esc(d.tree_id)}'>{esc(d.tree_id)}</a></td><td>{d.images}</td>"
                   f"<td>{d.frames_total}</td><td>{d.holes_total}</td><td>{d.area_m2:.3f}</td><td>{_hpa(d.hpa_per_m2)}</td>"
                   f"<td>{_p(d.p_healthy)}</td><td>{_p(d.p_infested)}</td><td>{d.confidence:.3f}</td>"
                   f"<td class='l {d.state}'>{d.state}</td></tr>")
    for tree_id, reason in (missing or {}).items():
        out.append(f"<tr><td class=l>{esc(tree_id)}</td><td>0</td><td>0</td><td>0</td><td>-</td><td>-</td><td>-</td>"
                   f"<td>-</td><td>-</td><td class='l unknown'>unknown: {esc(reason)}</td></tr>")
    out.append("</table>")
    if plots:
        out.append("<h2>Calibration</h2>")
        out += [f"<p>{esc(title)}<br>{_img_tag(img, title)}</p>" for title, img in plots]
    out.append("<h2>Evidence per tree</h2>")
    for d in diagnoses:
        out.append(f"<h3 id='t-{esc(d.tree_id)}'>{esc(d.tree_id)}: <span class='{d.state}'>{d.state}</span> "
                   f"(CM {d.confidence:.3f}, {d.holes_total} holes on {d.area_m2:.3f} m&sup2;)</h3><div class=ev>")
        for r, img in crops.get(d.tree_id, ()):
            out.append(_img_tag(img, f"{d.tree_id}/{r.frame_id}: {r.n_holes} holes"))
        out.append("</div><table><tr><th class=l>frame</th><th>distance m</th><th>area m&sup2;</th><th>holes</th>"
                   "<th>hpa</th><th>ms</th><th class=l>reason not counted</th></tr>")
        for r in frames.get(d.tree_id, ()):
            out.append(f"<tr><td class=l>{esc(r.frame_id)}</td><td>{_num(r.distance_m)}</td><td>{r.area_m2:.4f}</td>"
                       f"<td>{r.n_holes}</td><td>{_hpa(r.hpa_per_m2)}</td><td>{r.timings.total_ms or 0:.0f}</td>"
                       f"<td class=l>{esc(r.reason or '')}</td></tr>")
        out.append("</table>")
    out.append("</body></html>")
    path.write_text("\n".join(out), encoding="utf-8")
