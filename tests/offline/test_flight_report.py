"""``barkscan report STORE --out DIR``: the report of a flight store, per mission, with the evidence
kept onboard. A real SQLite store written as the service writes it (frame results, diagnoses,
evidence through the real EvidenceWriter, the missions table), then the command in process; and
one real flight on loopback (slow) reported by the command line."""

from __future__ import annotations

import csv
import json
import sqlite3
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from barkscan.cli import main
from runtime.edges.evidence import EvidenceConfig, EvidenceWriter, read_evidence
from runtime.edges.store import Store
from runtime.records import Frame, FrameResult, Holes, Pose, TreeDiagnosis
from runtime.stages.debayer import mosaic
from tests.support.pipeline import trunk_frame

ROOT = Path(__file__).resolve().parents[2]
TREE_COLUMNS = ["tree_id", "images", "hpa_per_m2", "p_healthy", "p_infested", "confidence", "state"]
MISSIONS_SQL = """CREATE TABLE IF NOT EXISTS missions (run_key TEXT PRIMARY KEY, started_utc TEXT NOT NULL,
    mission_id INTEGER, reason TEXT NOT NULL, items INTEGER)"""


def _csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _tree(store: Store, writer: EvidenceWriter, run: str, tree: str, holes: int, seed: int, frames: int = 2,
          diagnose: bool = True) -> None:
    """As the service does: each frame's result stored, then its evidence; then the diagnosis."""
    results = []
    for i in range(frames):
        rgb, xy = trunk_frame(holes, seed=seed + i)
        frame = Frame(f"f{seed + i}", tree, mosaic(rgb, "BayerRG8"), "BayerRG8", float(seed + i))
        pose = Pose(north_m=6.0 * int(tree), east_m=1.5, lat_deg=49.9 + 1e-5 * int(tree), lon_deg=14.3)
        r = FrameResult(frame.frame_id, tree, frame.capture_time_s, True, None, 0.6, 256.0, 612.0, 0.2, holes,
                        holes / 0.2, Holes(xy, np.full(holes, 2.0, np.float32), np.full(holes, 0.9, np.float32),
                                           "yolov7"), "yolov7", pose=pose, trunk_bbox_xyxy=(128, 0, 384, 612))
        store.record_frame(run, r)
        writer.record(run, frame, r, i, frames)
        results.append(r)
    if diagnose:
        n = holes * frames
        state = "infested" if holes else "healthy"
        store.record_diagnosis(TreeDiagnosis(tree, frames, frames, n, 0.4, n / 0.4, 1e-40 if holes else 0.9,
                                             0.02 if holes else 1e-3, 1.0 if holes else 0.001, state,
                                             "poisson-gamma", "yolov7", results[-1].pose), run)


@pytest.fixture
def flight(tmp_path: Path) -> Path:
    """A store of two missions (morning: trees 1 healthy, 2 infested; afternoon: tree 1 infested,
    tree 2 open: its frames stored, never diagnosed), with the missions table and evidence."""
    path = tmp_path / "drone" / "barkscan.sqlite"
    with Store.open(path) as store:
        writer = EvidenceWriter(EvidenceConfig(trunk_crops_per_tree=1), store)
        _tree(store, writer, "20261218-1", "1", 0, 10)
        _tree(store, writer, "20261218-1", "2", 5, 20)
        _tree(store, writer, "20261218-2", "1", 3, 30)
        _tree(store, writer, "20261218-2", "2", 2, 40, diagnose=False)
        store.ensure_table(MISSIONS_SQL)
        with store.transaction() as c:
            c.execute("INSERT INTO missions VALUES ('20261218-2', '2026-12-18T13:00:00Z', 8, 'upload', 5)")
            c.execute("INSERT INTO missions VALUES ('20261218-1', '2026-12-18T09:00:00Z', 7, 'upload', 5)")
    return path


def test_report_of_two_missions(flight, tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["report", str(flight), "--out", str(out)]) == 0
    stdout = capsys.readouterr().out
    assert "3 trees in 2 mission(s)" in stdout and f"xdg-open {out.resolve() / 'report.html'}" in stdout
    with open(out / "trees.csv", newline="") as fh:
        assert next(csv.reader(fh))[:7] == TREE_COLUMNS  # the diagnose report's columns come first
    rows = {r["tree_id"]: r for r in _csv(out / "trees.csv")}
    assert list(rows) == ["20261218-1/1", "20261218-1/2", "20261218-2/1", "20261218-2/2"]  # missions by start
    assert [rows[t]["state"] for t in rows] == ["healthy", "infested", "infested", "unknown"]
    assert "not closed" in rows["20261218-2/2"]["reason"]
    frames = _csv(out / "frames.csv")
    assert len(frames) == 8 and {f["tree_id"] for f in frames} == set(rows)
    geo = json.loads((out / "trees.geojson").read_text())
    assert geo["type"] == "FeatureCollection" and len(geo["features"]) == 3
    for f in geo["features"]:
        lon, lat = f["geometry"]["coordinates"][:2]
        assert f["geometry"]["type"] == "Point" and -180 <= lon <= 180 and -90 <= lat <= 90
        assert f["properties"]["mission"] == f["properties"]["tree_id"].split("/")[0]
    page = (out / "report.html").read_text()
    assert page.index("mission 7, started 2026-12-18T09:00:00Z") < page.index("mission 8, started 2026-12-18T13:00")
    assert "P(infested)" in page and "likelihood densities" in page and "not probabilities" in page
    with Store.open(flight) as store:
        recs = read_evidence(store)
    diagnosed = [r for r in recs if not (r.run_key == "20261218-2" and r.tree_id == "2")]
    assert len(diagnosed) == 1 + (1 + 2 * 5) + (1 + 2 * 3)  # per tree one crop and every counted hole
    for r in diagnosed:  # copied next to the page and linked from it
        rel = f"evidence/{r.run_key}/{r.tree_id}/{r.path.name}"
        assert (out / rel).is_file() and f"src='{rel}'" in page
    crop = next(r for r in diagnosed if r.kind == "trunk" and r.tree_id == "2")
    drawn = cv2.imread(str(out / f"evidence/{crop.run_key}/2/{crop.path.name}")).astype(int)
    kept = cv2.imread(str(crop.path)).astype(int)
    magenta = (drawn[..., 0] - drawn[..., 1] > 60) & (drawn[..., 2] - drawn[..., 1] > 60)
    assert drawn.shape == kept.shape and magenta.sum() >= 5 * 15  # the 5 counted holes ringed on the copy
    assert not ((kept[..., 0] - kept[..., 1] > 60) & (kept[..., 2] - kept[..., 1] > 60)).any()  # onboard: clean


def test_one_mission_by_run_key_plain_tree_ids_and_missing_evidence_said(flight, tmp_path):
    with Store.open(flight) as store:
        gone = [r for r in read_evidence(store, "20261218-1") if r.tree_id == "2" and r.kind == "hole"][:2]
    for r in gone:
        r.path.unlink()
    out = tmp_path / "one"
    assert main(["report", str(flight), "--out", str(out), "--run", "20261218-1"]) == 0
    assert [r["tree_id"] for r in _csv(out / "trees.csv")] == ["1", "2"]
    page = (out / "report.html").read_text()
    assert "mission 8" not in page
    assert f"2 of 11 evidence files missing from {gone[0].path.parent}" in page
    assert gone[0].path.name in page or gone[1].path.name in page


def test_no_evidence_table_and_no_missions_table(tmp_path):
    path = tmp_path / "s.sqlite"
    with Store.open(path) as store:
        store.record_diagnosis(TreeDiagnosis("5", 1, 1, 0, 0.3, 0.0, 0.9, 0.01, 0.01, "healthy", "poisson-gamma",
                                             "mser"), "flysim-0")
    out = tmp_path / "r"
    assert main(["report", str(path), "--out", str(out)]) == 0
    page = (out / "report.html").read_text()
    assert "run flysim-0" in page and "no evidence stored for this tree" in page
    assert not (out / "trees.geojson").exists()  # no position: no point, as diagnose


def test_report_never_writes_into_the_flights_own_evidence(flight, capsys):
    before = {p: p.read_bytes() for p in (flight.parent / "evidence").rglob("*") if p.is_file()}
    assert main(["report", str(flight), "--out", str(flight.parent)]) == 2
    assert "would be the flight's own evidence folder" in capsys.readouterr().err
    assert {p: p.read_bytes() for p in (flight.parent / "evidence").rglob("*") if p.is_file()} == before


@pytest.mark.parametrize("case", ["missing", "corrupt", "empty", "unknown-run"])
def test_bad_input_is_one_clear_line(tmp_path, capsys, case):
    path = tmp_path / "s.sqlite"
    args = ["report", str(path), "--out", str(tmp_path / "r")]
    if case == "corrupt":
        path.write_bytes(b"this is not a database" * 100)
    elif case in ("empty", "unknown-run"):
        with Store.open(path) as store:
            r = FrameResult("f0", "1", 0.0, False, "too dark", None, 0, 0, 0, 0, None, Holes.empty(), "mser")
            store.record_frame("r1", r)
            if case == "unknown-run":
                store.record_diagnosis(TreeDiagnosis("1", 0, 1, 0, 0.0, None, 1, 1, 0.5, "unknown", "pg", "mser"),
                                       "r1")
        args += ["--run", "nope"] if case == "unknown-run" else []
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("barkscan: error: ") and str(path) in err
    want = {"missing": "no flight store here", "corrupt": "not a usable SQLite result store",
            "empty": "no tree diagnosis stored, nothing to report (1 frame results in 1 run(s)",
            "unknown-run": "no mission with run key 'nope' (run keys here: r1)"}[case]
    assert want in err
    assert case != "missing" or not path.exists()  # a report never creates a store


@pytest.mark.slow
def test_flight_on_loopback_then_report(tmp_path):
    """A real flight (simulated autopilot + the service with the sim camera, devtools.rig), then
    ``barkscan report`` from its store: trees against the sim's truth and the store, evidence files
    for every tree, a valid GeoJSON."""
    from devtools.ground_station import GroundStation
    from devtools.rig import FlightRig

    rig = FlightRig(tmp_path / "flight", trees=2, seed=1, images=2, lighting="overcast",
                    infested_density_per_m2=300.0)
    gcs = GroundStation(f"udpin:127.0.0.1:{rig.gcs_port}", rig.key, echo=lambda s: None)
    gcs.start()
    try:
        rig.start_autopilot()
        rig.start_service()
        summary = rig.wait_autopilot(120)
        assert rig.stop_service() == 0
    finally:
        rig.cleanup()
        gcs.close()
    store = rig.out / "barkscan.sqlite"
    out = tmp_path / "report"
    done = subprocess.run([sys.executable, "-m", "barkscan", "report", str(store), "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    truth = {str(k): "infested" if k in summary["infested"] else "healthy" for k in (1, 2)}
    rows = {r["tree_id"]: r for r in _csv(out / "trees.csv")}
    assert {t: r["state"] for t, r in rows.items()} == truth
    db = sqlite3.connect(store)
    (run,), = db.execute("SELECT DISTINCT run_key FROM diagnoses").fetchall()  # one mission flown
    stored = {t: (int(i), c) for t, i, c in db.execute("SELECT tree_id, images, confidence FROM diagnoses")}
    counted = dict(db.execute("SELECT tree_id, COUNT(*) FROM evidence WHERE kind='hole' GROUP BY tree_id"))
    paths = [Path(p) for (p,) in db.execute("SELECT path FROM evidence")]
    db.close()
    # trees.csv writes 6 significant digits: the store's value to that precision (rounding both again
    # would differ in the last place when the 7th digit is a 5)
    assert {t: int(r["images"]) for t, r in rows.items()} == {t: i for t, (i, _) in stored.items()}
    for t, r in rows.items():
        assert float(r["confidence"]) == pytest.approx(stored[t][1], rel=1e-5, abs=1e-12), t
    page = (out / "report.html").read_text()
    for t in truth:
        crops = list((out / "evidence" / run / t).glob("*-trunk.jpg"))
        assert 1 <= len(crops) <= 3 and all(f"src='evidence/{run}/{t}/{c.name}'" in page for c in crops)
    infested = next(t for t, s in truth.items() if s == "infested")
    assert counted.get(infested, 0) >= 5  # a dense infestation: many counted holes, each with its patch
    assert len(list((out / "evidence" / run / infested).glob("*-hole*.png"))) == counted[infested]
    assert all((rig.out / "evidence" / p).is_file() for p in paths)
    geo = json.loads((out / "trees.geojson").read_text())
    assert geo["type"] == "FeatureCollection"
    assert sorted(f["properties"]["tree_id"] for f in geo["features"]) == ["1", "2"]
    for f in geo["features"]:
        lon, lat = f["geometry"]["coordinates"][:2]
        assert -180 <= lon <= 180 and -90 <= lat <= 90 and abs(lat - 49.9) < 0.01  # the sim's home
