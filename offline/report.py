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
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path

import cv2
import numpy as np

from offline.charts import png_bytes
from runtime.records import FrameResult, TreeDiagnosis

TREE_COLUMNS = ("tree_id", "images", "hpa_per_m2", "p_healthy", "p_infested", "confidence", "state")
# after the required ones: the counts behind hpa, the estimated true density (runtime.stages.density)
# with its 90 % interval, and the two likelihoods under the names they deserve (p_healthy and
# p_infested hold the same values: likelihoods of the evidence, not probabilities; confidence is
# the probability, P(infested | evidence))
TREE_EXTRA_COLUMNS = ("holes_total", "area_m2", "density_est_per_m2", "density_lo90_per_m2", "density_hi90_per_m2",
                      "likelihood_healthy", "likelihood_infested")
REASON_COLUMN = "reason"  # trees.csv's last column when some tree could not be diagnosed
FRAME_COLUMNS = ("tree_id", "frame_id", "capture_time_s", "usable", "reason", "distance_m", "trunk_width_px",
                 "trunk_height_px", "area_m2", "n_holes", "hpa_per_m2", "detector", "debayer_ms", "segment_ms",
                 "quality_ms", "holes_ms", "total_ms")
# after the required ones: every detection of the frame, whatever its score (n_holes counts those
# from the classifier's min_hole_score on, as the tree does: a tree's frames add up to its holes_total);
# the exposure time and the drone's motion smear during it (quality.motion_smear_px; empty: unknown)
FRAME_EXTRA_COLUMNS = ("n_detections", "exposure_s", "motion_smear_px")
STATE_BGR = {"infested": (40, 40, 220), "healthy": (60, 170, 40), "unknown": (0, 160, 230)}


def _p(v: float) -> str:
    if v == 0:
        return "0"
    return f"{v:.3f}" if 1e-3 <= abs(v) < 1e4 else f"{v:.1e}"


def _hpa(v: float | None) -> str:
    return "-" if v is None else f"{v:.2f}"


def _dens(d: TreeDiagnosis) -> str:
    """Estimated true density and its 90 % interval, e.g. ``96 [27-410]``; ``-`` without one."""
    est, lo, hi = d.density_est_per_m2, d.density_lo90_per_m2, d.density_hi90_per_m2
    if est is None or lo is None or hi is None:
        return "-"
    return f"{est:.0f} [{lo:.0f}-{hi:.0f}]" if hi >= 10 else f"{est:.1f} [{lo:.1f}-{hi:.1f}]"


TABLE_NOTE = ("hpa: detected holes per m2 of bark; true/m2: estimated true holes per m2 [90 % interval]; "
              "P(inf): probability the tree is infested (CM); L(h), L(i): likelihoods of the evidence under "
              "healthy / infested, not probabilities")


def format_table(diagnoses: Sequence[TreeDiagnosis], missing: Mapping[str, str] | None = None) -> str:
    """Thesis table 5.1: tree, images, hpa, the estimated true density, P(infested) (CM), the two
    likelihoods (L(h), L(i): what trees.csv calls p_healthy, p_infested), state, under a line saying
    what the columns are; then the trees not diagnosed."""
    head = (f"{'tree':<12} {'imgs':>4} {'hpa':>8} {'true/m2 [90%]':>17} {'P(inf)':>6} {'L(h)':>9} {'L(i)':>9}"
            f"  state")
    lines = [TABLE_NOTE, head, "-" * len(head)]
    for d in diagnoses:
        lines.append(f"{d.tree_id:<12} {d.images:>4} {_hpa(d.hpa_per_m2):>8} {_dens(d):>17} {d.confidence:>6.3f} "
                     f"{_p(d.p_healthy):>9} {_p(d.p_infested):>9}  {d.state}")
    for tree_id, reason in (missing or {}).items():
        lines.append(f"{tree_id:<12} {0:>4} {'-':>8} {'-':>17} {'-':>6} {'-':>9} {'-':>9}  unknown: {reason}")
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
        w.writerow(TREE_COLUMNS + TREE_EXTRA_COLUMNS + ((REASON_COLUMN,) if missing else ()))
        for d in diagnoses:
            w.writerow([d.tree_id, d.images, _num(d.hpa_per_m2), _num(d.p_healthy), _num(d.p_infested),
                        _num(d.confidence), d.state, d.holes_total, _num(float(d.area_m2)),
                        _num(d.density_est_per_m2), _num(d.density_lo90_per_m2), _num(d.density_hi90_per_m2),
                        _num(d.p_healthy), _num(d.p_infested)] + extra)
        for tree_id, reason in (missing or {}).items():
            w.writerow([tree_id, 0, "", "", "", "", "unknown"] + [""] * len(TREE_EXTRA_COLUMNS) + [reason])


def write_frames_csv(path: Path, results: Sequence[FrameResult]) -> None:
    """One row per frame: ``n_holes`` / ``hpa_per_m2`` count the holes from the classifier's cut on,
    as trees.csv does (the pipeline counts them so), ``n_detections`` every detection."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(FRAME_COLUMNS + FRAME_EXTRA_COLUMNS)
        for r in results:
            t = r.timings  # a stage that did not run: an empty cell
            w.writerow([r.tree_id, r.frame_id, _num(r.capture_time_s), int(r.usable), r.reason or "",
                        _num(r.distance_m), _num(r.trunk_width_px), _num(r.trunk_height_px), _num(r.area_m2),
                        r.n_holes, _num(r.hpa_per_m2), r.detector]
                       + [_num(v) for v in (t.debayer_ms, t.segment_ms, t.quality_ms, t.holes_ms, t.total_ms)]
                       + [len(r.holes), _num(r.exposure_s), _num(r.motion_smear_px)])


def _finite(v: float | None) -> float | None:
    """A JSON number (NaN and infinities are not): None for what is not finite."""
    return None if v is None or not math.isfinite(v) else float(v)


def write_geojson(path: Path, diagnoses: Sequence[TreeDiagnosis]) -> bool:
    """Points for trees with a global position, an RFC 7946 FeatureCollection (WGS84 longitude,
    latitude and, when known, altitude, in that order; no ``crs`` member; no NaN); False (nothing
    written) when no tree has one. The altitude is the tree's point on the trunk at the autopilot's
    altitude datum (GLOBAL_POSITION_INT: above mean sea level; RFC 7946 names the ellipsoid, the
    difference is the site's geoid height, one constant offset for a whole flight), also in the
    properties as ``alt_m``. A position that is not on the globe is left out."""
    feats = []
    for d in diagnoses:
        p = d.position
        if p is None or p.lat_deg is None or p.lon_deg is None:
            continue
        lat, lon, alt = _finite(p.lat_deg), _finite(p.lon_deg), _finite(p.alt_m)
        if lat is None or lon is None or not (-90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0):
            continue
        coords = [round(lon, 8), round(lat, 8)] + ([round(alt, 3)] if alt is not None else [])
        feats.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": coords},
                      "properties": {"tree_id": d.tree_id, "state": d.state, "confidence": _finite(d.confidence),
                                     "hpa_per_m2": _finite(d.hpa_per_m2),
                                     "density_est_per_m2": _finite(d.density_est_per_m2),
                                     "density_lo90_per_m2": _finite(d.density_lo90_per_m2),
                                     "density_hi90_per_m2": _finite(d.density_hi90_per_m2),
                                     "images": d.images, "holes_total": d.holes_total,
                                     "north_m": _finite(p.north_m), "east_m": _finite(p.east_m),
                                     "alt_m": alt}})
    if not feats:
        return False
    path.write_text(json.dumps({"type": "FeatureCollection", "features": feats}, indent=1, allow_nan=False),
                    encoding="utf-8")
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


@dataclass(frozen=True)
class EvidenceImage:
    """An evidence file beside report.html: ``src`` its URL relative to the page, ``kind`` trunk/hole/frame."""

    src: str
    caption: str
    kind: str = "trunk"


@dataclass
class HtmlSection:
    """One part of report.html (a mission of a flight; the whole campaign for ``diagnose``): its
    trees' table and their evidence. ``crops`` are images embedded in the page (BGR arrays),
    ``evidence`` files linked beside it, ``notes`` one line per tree (e.g. missing evidence files)."""

    title: str | None
    diagnoses: Sequence[TreeDiagnosis]
    frames: Mapping[str, Sequence[FrameResult]]
    crops: Mapping[str, Sequence[tuple[FrameResult, np.ndarray]]] = dc_field(default_factory=dict)
    missing: Mapping[str, str] = dc_field(default_factory=dict)
    meta: Mapping[str, str] = dc_field(default_factory=dict)
    evidence: Mapping[str, Sequence[EvidenceImage]] = dc_field(default_factory=dict)
    notes: Mapping[str, str] = dc_field(default_factory=dict)
    anchor: str = "t"


_STYLE = ("body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{padding:3px 8px;"
          "border-bottom:1px solid #ccc;text-align:right}th{background:#eee}.infested{color:#c00;font-weight:bold}"
          ".healthy{color:#282}.unknown{color:#c80}.ev img{margin:4px;border:1px solid #999;vertical-align:top}"
          ".ev img{max-height:360px}.ev img.hole{width:96px;height:96px;image-rendering:pixelated}.note{color:#a40}"
          "td.l,th.l{text-align:left}.small{font-size:85%;color:#555}</style>")
LIKELIHOOD_NOTE = ("P(infested) is CM, the probability that the tree is infested given its evidence. L(healthy) and "
                   "L(infested) are likelihood densities of that evidence under each class: not probabilities "
                   "(they may be far below 1e-100 or above 1); only their ratio, with the prior, matters.")


def _density(d: TreeDiagnosis) -> str:
    est = getattr(d, "density_est_per_m2", None)
    if est is None:
        return "-"
    lo, hi = getattr(d, "density_lo90_per_m2", None), getattr(d, "density_hi90_per_m2", None)
    ci = f" ({lo:.0f}&ndash;{hi:.0f})" if lo is not None and hi is not None else ""
    return f"{est:.0f}{ci}"


def _section_html(sec: HtmlSection) -> list[str]:
    esc = html.escape
    a = esc(sec.anchor)
    dens = any(getattr(d, "density_est_per_m2", None) is not None for d in sec.diagnoses)
    out = [f"<h2 id='{a}'>{esc(sec.title)}</h2>"] if sec.title else []
    if sec.meta:
        out += ["<p class=small>"] + [f"{esc(k)}: <code>{esc(str(v))}</code><br>" for k, v in sec.meta.items()]
        out.append("</p>")
    out.append(("<h3>Trees</h3>" if sec.title else "<h2>Trees</h2>")
               + "<table><tr><th class=l>tree</th><th>images</th><th>frames</th><th>holes</th>"
               "<th>area m&sup2;</th><th>hpa (detected /m&sup2;)</th>"
               + ("<th>est. true density /m&sup2; (90 % interval)</th>" if dens else "")
               + "<th>P(infested)</th><th>L(healthy)</th><th>L(infested)</th><th class=l>state</th></tr>")
    for d in sec.diagnoses:
        out.append(f"<tr><td class=l><a href='#{a}-{esc(d.tree_id)}'>{esc(d.tree_id)}</a></td><td>{d.images}</td>"
                   f"<td>{d.frames_total}</td><td>{d.holes_total}</td><td>{d.area_m2:.3f}</td><td>{_hpa(d.hpa_per_m2)}</td>"
                   + (f"<td>{_density(d)}</td>" if dens else "")
                   + f"<td>{d.confidence:.3f}</td><td>{_p(d.p_healthy)}</td><td>{_p(d.p_infested)}</td>"
                   f"<td class='l {d.state}'>{d.state}</td></tr>")
    for tree_id, reason in sec.missing.items():
        out.append(f"<tr><td class=l>{esc(tree_id)}</td><td>0</td><td>0</td><td>0</td><td>-</td><td>-</td>"
                   + ("<td>-</td>" if dens else "")
                   + f"<td>-</td><td>-</td><td>-</td><td class='l unknown'>unknown: {esc(reason)}</td></tr>")
    out.append(f"</table><p class=small>{esc(LIKELIHOOD_NOTE)}</p>")
    out.append("<h3>Evidence per tree</h3>" if sec.title else "<h2>Evidence per tree</h2>")
    for d in sec.diagnoses:
        dens_text = ""
        if getattr(d, "density_est_per_m2", None) is not None:
            dens_text = f", estimated true density {_density(d)} /m&sup2;"
        out.append(f"<h4 id='{a}-{esc(d.tree_id)}'>{esc(d.tree_id)}: <span class='{d.state}'>{d.state}</span> "
                   f"(P(infested) {d.confidence:.3f}, {d.holes_total} holes on {d.area_m2:.3f} m&sup2;{dens_text})"
                   "</h4><div class=ev>")
        for r, img in sec.crops.get(d.tree_id, ()):
            out.append(_img_tag(img, f"{d.tree_id}/{r.frame_id}: {r.n_holes} holes"))
        for ev in sec.evidence.get(d.tree_id, ()):
            cls = " class=hole" if ev.kind == "hole" else ""
            out.append(f"<a href='{esc(ev.src)}'><img{cls} alt='{esc(ev.caption)}' "
                       f"title='{esc(ev.caption)}' src='{esc(ev.src)}'></a>")
        out.append("</div>")
        if d.tree_id in sec.notes:
            out.append(f"<p class=note>{esc(sec.notes[d.tree_id])}</p>")
        out.append("<table><tr><th class=l>frame</th><th>distance m</th><th>area m&sup2;</th><th>holes</th>"
                   "<th>hpa</th><th>ms</th><th class=l>reason not counted</th></tr>")
        for r in sec.frames.get(d.tree_id, ()):
            out.append(f"<tr><td class=l>{esc(r.frame_id)}</td><td>{_num(r.distance_m)}</td><td>{r.area_m2:.4f}</td>"
                       f"<td>{r.n_holes}</td><td>{_hpa(r.hpa_per_m2)}</td><td>{r.timings.total_ms or 0:.0f}</td>"
                       f"<td class=l>{esc(r.reason or '')}</td></tr>")
        out.append("</table>")
    return out


def write_html_sections(path: Path, sections: Sequence[HtmlSection], plots: Sequence[tuple[str, np.ndarray]] = (),
                        meta: Mapping[str, str] | None = None, heading: str = "barkscan report") -> None:
    """report.html of several sections (one per mission), the calibration plots after them."""
    esc = html.escape
    out = [f"<!doctype html><html><head><meta charset='utf-8'><title>{esc(heading)}</title><style>", _STYLE,
           f"</head><body><h1>{esc(heading)}</h1>"]
    if meta:
        out += ["<p>"] + [f"{esc(k)}: <code>{esc(str(v))}</code><br>" for k, v in meta.items()] + ["</p>"]
    titled = [s for s in sections if s.title]
    if len(titled) > 1:
        out.append("<p>" + " &middot; ".join(f"<a href='#{esc(s.anchor)}'>{esc(str(s.title))}</a>" for s in titled)
                   + "</p>")
    for sec in sections:
        out += _section_html(sec)
    if plots:
        out.append("<h2>Calibration</h2>")
        out += [f"<p>{esc(title)}<br>{_img_tag(img, title)}</p>" for title, img in plots]
    out.append("</body></html>")
    path.write_text("\n".join(out), encoding="utf-8")


def write_html(path: Path, diagnoses: Sequence[TreeDiagnosis], frames: Mapping[str, Sequence[FrameResult]],
               crops: Mapping[str, Sequence[tuple[FrameResult, np.ndarray]]], plots: Sequence[tuple[str, np.ndarray]],
               meta: Mapping[str, str], missing: Mapping[str, str] | None = None) -> None:
    """report.html of one campaign (``barkscan diagnose``): one untitled section."""
    section = HtmlSection(None, diagnoses, frames, crops, missing or {})
    write_html_sections(path, [section], plots, meta, heading="barkscan diagnosis")
