"""``barkscan report STORE --out DIR``: the report of a flight, from the store ``barkscan serve`` wrote.

The same files as ``barkscan diagnose``: trees.csv (same columns), frames.csv, report.html and
trees.geojson (when trees have a global position), with the evidence the service kept onboard
(``runtime.edges.evidence``), one section per mission. Missions come from table ``missions`` when
the store has it (in the order they started), else one per run key; ``--run KEY`` keeps one.
With several missions in the report a tree is named ``<run key>/<tree id>`` in the CSV files and
the GeoJSON (which also gets a ``mission`` property), as tree numbers repeat across missions.

Evidence files are copied next to report.html, into ``DIR/evidence/<run key>/<tree id>/``, and
linked, not embedded: a flight keeps up to ``evidence.budget_mb`` (200 MB by default) of them, far
more than one self-contained HTML page can carry; the copies keep the report folder whole when it
is moved or zipped, and each image opens at full resolution. Trunk crops are copied with the
frame's counted holes (those with a patch) circled in magenta, other stored detections in cyan.

A tree whose evidence files are gone is still reported, with a note saying which are missing; a
tree with frames but no diagnosis (the flight ended mid-tree) is listed as unknown with why.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import shutil
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from offline.report import EvidenceImage, HtmlSection
    from runtime.edges.evidence import EvidenceRecord
    from runtime.edges.store import Store
    from runtime.records import FrameResult, TreeDiagnosis

log = logging.getLogger(__name__)

OPEN_REASON = "frames stored but no diagnosis (the inspection was not closed: flight or service ended mid-tree)"
NO_EVIDENCE = "no evidence stored for this tree (evidence off, its budget used up or the disk full on board)"


def add_arguments(p) -> None:
    p.add_argument("store", metavar="STORE", help="the flight's SQLite store (barkscan serve's store.path)")
    p.add_argument("--out", required=True, metavar="DIR", help="where the report files go")
    p.add_argument("--run", metavar="KEY", help="only this mission (its run key); default: every one in the store")
    p.add_argument("--evidence", metavar="DIR", help="the flight's evidence folder (default: <folder of STORE>/"
                   "evidence, where the service keeps it unless evidence.dir is set)")
    p.add_argument("--config", metavar="FILE", help="config whose classifier calibration is plotted "
                   "(default: the embedded runtime/default.yml)")


@dataclass
class Mission:
    """One section of the report: a run key, with what the ``missions`` table says of it."""

    run_key: str
    title: str
    meta: dict[str, str] = field(default_factory=dict)
    diagnoses: list[TreeDiagnosis] = field(default_factory=list)
    frames: dict[str, list[FrameResult]] = field(default_factory=dict)  # by tree id, by capture time
    missing: dict[str, str] = field(default_factory=dict)  # trees with frames and no diagnosis
    evidence: dict[str, list[EvidenceRecord]] = field(default_factory=dict)  # by tree id


@dataclass
class FlightReport:
    store_path: Path
    evidence_dir: Path
    missions: list[Mission]


def _table_exists(store: Store, name: str) -> bool:
    with store.lock:
        return store.connection.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?",
                                        (name,)).fetchone() is not None


def _missions(store: Store) -> list[Mission]:
    """Every run key of the store, as a mission: those in table ``missions`` in the order they
    started, then any other run key with frames or diagnoses, by key."""
    from runtime.errors import StoreError

    out: list[Mission] = []
    if _table_exists(store, "missions"):
        try:
            with store.lock:
                rows = store.connection.execute("SELECT run_key, started_utc, mission_id, reason, items FROM missions "
                                                "ORDER BY started_utc, run_key").fetchall()
        except sqlite3.Error as err:
            raise StoreError(f"{store.path}: table missions cannot be read ({err})") from err
        for key, started, mission_id, reason, items in rows:
            name = f"mission {mission_id}" if mission_id is not None else f"mission {key}"
            meta = {"run key": key, "started (UTC)": started, "started by": reason}
            if items is not None:
                meta["mission items"] = str(items)
            out.append(Mission(key, f"{name}, started {started} ({reason})", meta))
    with store.lock:
        keys = [k for (k,) in store.connection.execute(
            "SELECT run_key FROM diagnoses UNION SELECT run_key FROM frames ORDER BY run_key")]
    known = {m.run_key for m in out}
    out += [Mission(k, f"run {k}", {"run key": k}) for k in keys if k not in known]
    return out


def load_flight(store_path: Path, run_key: str | None = None, evidence_dir: Path | None = None) -> FlightReport:
    """Diagnoses, frames and evidence of each mission in the store; InputError when there is nothing
    to report (no such file, no diagnosis, an unknown ``run_key``), StoreError for a bad store."""
    from runtime.edges.evidence import evidence_folder, read_evidence, records_by_tree
    from runtime.edges.store import Store
    from runtime.errors import InputError

    store_path = Path(store_path)
    if not store_path.is_file():
        raise InputError(f"{store_path}: no flight store here (the service's store.path, e.g. "
                         "out/flight/barkscan.sqlite)")
    ev_dir = evidence_folder(store_path, evidence_dir)
    with Store.open(store_path) as store:
        missions = _missions(store)
        if run_key is not None:
            chosen = [m for m in missions if m.run_key == run_key]
            if not chosen:
                have = ", ".join(m.run_key for m in missions) or "none"
                raise InputError(f"{store_path}: no mission with run key {run_key!r} (run keys here: {have})")
            missions = chosen
        records = records_by_tree(read_evidence(store, run_key, ev_dir))
        for m in missions:
            m.diagnoses = store.diagnoses(m.run_key)
            for r in store.frames(run_key=m.run_key):
                m.frames.setdefault(r.tree_id, []).append(r)
            diagnosed = {d.tree_id for d in m.diagnoses}
            m.missing = {t: OPEN_REASON for t in m.frames if t not in diagnosed}
            m.evidence = {t: recs for (k, t), recs in records.items() if k == m.run_key}
    if not any(m.diagnoses for m in missions):
        frames = sum(len(rs) for m in missions for rs in m.frames.values())
        raise InputError(f"{store_path}: no tree diagnosis stored, nothing to report ({frames} frame results in "
                         f"{len(missions)} run(s); a tree is diagnosed when its inspection closes)")
    missions = [m for m in missions if m.diagnoses or m.missing]
    return FlightReport(store_path, ev_dir, missions)


def _sort_key(tree_id: str) -> tuple[int, int | str]:
    return (0, int(tree_id)) if tree_id.isdigit() else (1, tree_id)


def _copy_evidence(m: Mission, tree_id: str, out: Path) -> tuple[list[EvidenceImage], str | None]:
    """The tree's evidence files copied under ``out/evidence`` (trunk crops with the holes drawn),
    as links for the page, and a note when some (or all) are missing."""
    from offline.report import EvidenceImage

    recs = m.evidence.get(tree_id, [])
    if not recs:
        return [], NO_EVIDENCE
    frames = {r.frame_id: r for r in m.frames.get(tree_id, [])}
    patched: dict[str, set[int]] = {}
    for r in recs:
        if r.kind == "hole":
            patched.setdefault(r.frame_id, set()).add(r.idx)
    images: list[EvidenceImage] = []
    gone: list[str] = []
    order = {"trunk": 0, "frame": 1, "hole": 2}
    for r in sorted(recs, key=lambda r: (order[r.kind], r.frame_id, r.idx)):
        if not r.path.is_file():
            gone.append(r.path.name)
            continue
        rel = Path("evidence") / _part(m.run_key) / _part(tree_id) / r.path.name
        dest = out / rel
        dest.parent.mkdir(parents=True, exist_ok=True)
        if not (r.kind == "trunk" and _draw_holes(r, frames.get(r.frame_id), patched.get(r.frame_id, set()), dest)):
            shutil.copyfile(r.path, dest)
        if r.kind == "hole":
            caption = f"frame {r.frame_id}, hole {r.idx}: score {r.score or 0:.2f}, radius {r.radius_px or 0:.1f} px"
        elif r.kind == "trunk":
            res = frames.get(r.frame_id)
            caption = (f"frame {r.frame_id}: trunk, {res.n_holes} holes detected, "
                       f"{len(patched.get(r.frame_id, ()))} counted (magenta)") if res else f"frame {r.frame_id}: trunk"
        else:
            caption = f"frame {r.frame_id}: the whole frame"
        images.append(EvidenceImage(rel.as_posix(), caption, r.kind))
    note = None
    if gone:
        shown = ", ".join(gone[:3]) + (f" and {len(gone) - 3} more" if len(gone) > 3 else "")
        note = f"{len(gone)} of {len(recs)} evidence files missing from {recs[0].path.parent}: {shown}"
    return images, note


def _part(name: str) -> str:
    from runtime.edges.evidence import relative_path

    return relative_path(name, "x", "y", "trunk", 0).parts[0]


def _draw_holes(rec: EvidenceRecord, result: FrameResult | None, counted: set[int], dest: Path) -> bool:
    """The trunk crop with the frame's stored holes circled (counted: magenta, others: cyan);
    False when it cannot be (no stored frame or crop position, or an unreadable image)."""
    import cv2

    if result is None or result.trunk_bbox_xyxy is None or rec.x_px is None or rec.y_px is None:
        return False
    img = cv2.imread(str(rec.path), cv2.IMREAD_COLOR)
    if img is None:
        return False
    x0, _, x1, _ = result.trunk_bbox_xyxy
    s = img.shape[1] / max(1, x1 - x0)
    for i, ((x, y), r) in enumerate(zip(result.holes.xy_px, result.holes.radius_px)):
        c = (int(round((x - rec.x_px) * s)), int(round((y - rec.y_px) * s)))
        colour = (255, 0, 255) if i in counted else (255, 255, 0)
        cv2.circle(img, c, max(4, int(round(r * s * 2.5))), colour, 1, cv2.LINE_AA)
    return bool(cv2.imwrite(str(dest), img, [cv2.IMWRITE_JPEG_QUALITY, 90]))


def _qualified(m: Mission, many: bool, tree_id: str) -> str:
    return f"{m.run_key}/{tree_id}" if many else tree_id


def write_flight_report(out: Path, flight: FlightReport, cfg=None) -> list[Path]:
    """trees.csv, frames.csv, report.html, evidence/ and (with positions) trees.geojson in ``out``."""
    from offline.diagnose import CampaignRun, report_plots
    from offline.report import HtmlSection, write_frames_csv, write_geojson, write_html_sections, write_trees_csv
    from runtime.errors import InputError

    copies, source = (out / "evidence").resolve(), flight.evidence_dir.resolve()
    if copies == source or source in copies.parents or copies in source.parents:
        raise InputError(f"--out {out}: its evidence/ would be the flight's own evidence folder {source}; "
                         f"write the report to another folder (e.g. {out / 'report'})")
    out.mkdir(parents=True, exist_ok=True)
    many = len(flight.missions) > 1
    all_diags: list[TreeDiagnosis] = []
    all_frames: list[FrameResult] = []
    all_missing: dict[str, str] = {}
    mission_of: dict[str, str] = {}
    sections: list[HtmlSection] = []
    plots: list = []
    for n, m in enumerate(flight.missions):
        diags = sorted(m.diagnoses, key=lambda d: _sort_key(d.tree_id))
        evidence, notes = {}, {}
        for d in diags:
            evidence[d.tree_id], note = _copy_evidence(m, d.tree_id, out)
            if note:
                notes[d.tree_id] = note
        files = sum(len(v) for v in evidence.values())
        meta = dict(m.meta, **{"trees diagnosed": str(len(diags)), "evidence files": str(files)})
        sections.append(HtmlSection(m.title, diags, m.frames, {}, m.missing, meta, evidence, notes, anchor=f"m{n}"))
        for d in diags:
            q = _qualified(m, many, d.tree_id)
            mission_of[q] = m.run_key
            all_diags.append(dataclasses.replace(d, tree_id=q))
            all_frames += [dataclasses.replace(r, tree_id=q) for r in m.frames.get(d.tree_id, [])]
        for t, reason in sorted(m.missing.items(), key=lambda kv: _sort_key(kv[0])):
            all_missing[_qualified(m, many, t)] = reason
            all_frames += [dataclasses.replace(r, tree_id=_qualified(m, many, t)) for r in m.frames.get(t, [])]
    if cfg is not None:
        for det in sorted({d.detector for d in all_diags}):
            ds = [d for d in all_diags if d.detector == det]
            plots += report_plots(SimpleNamespace(cfg=cfg, detector_name=det), CampaignRun("", diagnoses=ds))
    written = [out / "trees.csv", out / "frames.csv", out / "report.html"]
    write_trees_csv(written[0], all_diags, all_missing)
    write_frames_csv(written[1], all_frames)
    meta = {"store": str(flight.store_path), "evidence folder": str(flight.evidence_dir),
            "missions": str(len(flight.missions)),
            "trees": f"{len(all_diags)} diagnosed" + (f", {len(all_missing)} not closed" if all_missing else "")}
    write_html_sections(written[2], sections, plots, meta, heading="barkscan flight report")
    geo = out / "trees.geojson"
    geo.unlink(missing_ok=True)
    if write_geojson(geo, all_diags):
        data = json.loads(geo.read_text(encoding="utf-8"))
        for f in data["features"]:
            f["properties"]["mission"] = mission_of.get(f["properties"]["tree_id"])
        geo.write_text(json.dumps(data, indent=1), encoding="utf-8")
        written.append(geo)
    return written


def run(args) -> int:
    from offline.report import format_table
    from runtime.config import load_config

    cfg = load_config(args.config)
    flight = load_flight(Path(args.store), args.run, Path(args.evidence) if args.evidence else None)
    out = Path(args.out)
    files = write_flight_report(out, flight, cfg)
    for m in flight.missions:
        print(f"{m.title}:")
        print(format_table(sorted(m.diagnoses, key=lambda d: _sort_key(d.tree_id)), m.missing))
        print()
    trees = sum(len(m.diagnoses) for m in flight.missions)
    print(f"{trees} trees in {len(flight.missions)} mission(s); report: {', '.join(str(f) for f in files)}")
    print(f"open it: xdg-open {(out / 'report.html').resolve()}")
    return 0

