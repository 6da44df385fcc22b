"""Report columns for the true density and the likelihoods, frames and trees counted from one cut,
and the GeoJSON (RFC 7946 points with altitude)."""

from __future__ import annotations

import csv
import json
import math

import pytest

from offline.report import (
    FRAME_COLUMNS,
    TREE_COLUMNS,
    format_table,
    write_frames_csv,
    write_geojson,
    write_trees_csv,
)
from runtime.pipeline import Pipeline
from runtime.records import Frame, Pose, TreeDiagnosis
from tests.support.pipeline import FX, test_config, trunk_frame


def _rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.reader(fh))


def _diag(tree="tree_00", **kw):
    d = TreeDiagnosis(tree, 4, 4, 30, 2.0, 15.0, 5.5e-291, 0.003, 1.0, "infested", "poisson-gamma", "yolov7",
                      Pose(3.0, 4.0, -1.0, lat_deg=49.5, lon_deg=14.25, alt_m=412.25),
                      density_est_per_m2=41.25, density_lo90_per_m2=9.5, density_hi90_per_m2=230.0)
    import dataclasses

    return dataclasses.replace(d, **kw)


def test_trees_csv_keeps_its_columns_first_and_adds_density_and_likelihoods(tmp_path):
    write_trees_csv(tmp_path / "t.csv", [_diag(), _diag("tree_01", density_est_per_m2=None,
                                                       density_lo90_per_m2=None, density_hi90_per_m2=None)],
                    {"tree_09": "folder missing"})
    head, *rows = _rows(tmp_path / "t.csv")
    assert tuple(head[:len(TREE_COLUMNS)]) == TREE_COLUMNS and head[-1] == "reason"
    r = dict(zip(head, rows[0]))
    assert (r["hpa_per_m2"], r["density_est_per_m2"], r["density_lo90_per_m2"], r["density_hi90_per_m2"]) == \
        ("15", "41.25", "9.5", "230")
    assert (r["likelihood_healthy"], r["likelihood_infested"]) == (r["p_healthy"], r["p_infested"]) == \
        ("5.5e-291", "0.003")
    assert dict(zip(head, rows[1]))["density_est_per_m2"] == ""  # no density fit: empty, not 0
    assert dict(zip(head, rows[2]))["reason"] == "folder missing" and len(rows[2]) == len(head)


def test_terminal_table_names_probability_and_likelihoods():
    text = format_table([_diag()])
    assert "P(inf)" in text and "L(h)" in text and "L(i)" in text and "not probabilities" in text
    assert "41 [10-230]" in text  # estimate [90 % interval] beside hpa 15.00
    assert "p_h " not in text and " CM " not in text


def test_frames_count_holes_from_the_trees_cut_and_add_up(tmp_path):
    """With the classifier counting from score 0.6 (between MSER's scores on the fixture), a frame's
    n_holes counts as the tree does: the frames' n_holes in frames.csv sum to the tree's holes, and
    n_detections keeps every detection."""
    pipe = Pipeline.from_config(test_config(tmp_path, classifier={"min_hole_score": 0.6}))
    results = []
    for i, seed in enumerate((3, 4, 5)):
        rgb, _ = trunk_frame(12, seed=seed)
        results.append(pipe.process(Frame(f"f{i}", "t0", rgb, "RGB8", float(i), distance_m=0.6, distance_age_s=0.0,
                                          exposure_s=0.002 if i else None,
                                          pose=Pose(velocity_ned_mps=(0.0, 0.01, 0.0)) if i else None)))
    d = pipe.diagnose("t0", results)
    write_frames_csv(tmp_path / "f.csv", results)
    head, *rows = _rows(tmp_path / "f.csv")
    assert tuple(head[:len(FRAME_COLUMNS)]) == FRAME_COLUMNS
    assert head[len(FRAME_COLUMNS):] == ["n_detections", "exposure_s", "motion_smear_px"]
    frames = [dict(zip(head, r)) for r in rows]
    assert sum(int(f["n_holes"]) for f in frames) == d.holes_total
    assert sum(int(f["n_detections"]) for f in frames) > d.holes_total > 0  # the cut dropped some
    for f, r in zip(frames, results):
        assert float(f["hpa_per_m2"]) == pytest.approx(int(f["n_holes"]) / r.area_m2, rel=1e-5)
    # the first frame knows no motion (empty cells); the others drift 1 cm/s sideways in a 2 ms exposure at 0.6 m
    assert (frames[0]["exposure_s"], frames[0]["motion_smear_px"]) == ("", "")
    assert float(frames[1]["motion_smear_px"]) == pytest.approx(0.002 * 0.01 * FX / 0.6, abs=1e-3)


def test_geojson_is_rfc7946_points_with_altitude(tmp_path):
    ds = [_diag(), _diag("tree_01", position=Pose(lat_deg=49.6, lon_deg=14.3)),  # no altitude: 2 coordinates
          _diag("tree_02", position=Pose()), _diag("tree_03", position=Pose(lat_deg=math.nan, lon_deg=14.0)),
          _diag("tree_04", hpa_per_m2=None, density_est_per_m2=math.inf)]
    assert write_geojson(tmp_path / "t.geojson", ds)
    text = (tmp_path / "t.geojson").read_text()
    data = json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} is not JSON"))
    assert data["type"] == "FeatureCollection" and "crs" not in data
    feats = {f["properties"]["tree_id"]: f for f in data["features"]}
    assert set(feats) == {"tree_00", "tree_01", "tree_04"}
    for f in feats.values():
        assert f["type"] == "Feature" and f["geometry"]["type"] == "Point"
        lon, lat, *alt = f["geometry"]["coordinates"]
        assert -180 <= lon <= 180 and -90 <= lat <= 90 and len(alt) <= 1
    assert feats["tree_00"]["geometry"]["coordinates"] == [14.25, 49.5, 412.25]  # lon, lat, alt: that order
    assert feats["tree_01"]["geometry"]["coordinates"] == [14.3, 49.6]
    p = feats["tree_00"]["properties"]
    assert (p["density_est_per_m2"], p["density_lo90_per_m2"], p["density_hi90_per_m2"], p["alt_m"]) == \
        (41.25, 9.5, 230.0, 412.25)
    assert feats["tree_04"]["properties"]["density_est_per_m2"] is None
