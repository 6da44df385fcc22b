from __future__ import annotations

import csv
import io
import json

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from runtime.edges.frames import FLOAT_COLUMNS, FolderSource, FramesConfig, SkippedFrame, open_campaign, parse_sidecar
from runtime.errors import InputError
from runtime.records import Frame
from runtime.stages.debayer import mosaic

HEADER = ["file", "timestamp_s", "distance_m", "north_m", "east_m", "down_m", "roll_rad", "pitch_rad", "yaw_rad",
          "lat_deg", "lon_deg"]

values = st.one_of(st.none(), st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False))
names = st.from_regex(r"[a-z0-9_]{1,12}\.png", fullmatch=True)


@st.composite
def sidecars(draw):
    cols = draw(st.permutations(HEADER))
    files = draw(st.lists(names, min_size=0, max_size=8, unique=True))
    rows = [{c: (f if c == "file" else draw(values)) for c in cols} for f in files]
    return cols, rows


def _csv(cols, rows) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(cols)
    for r in rows:
        w.writerow(["" if r[c] is None else (r[c] if c == "file" else repr(r[c])) for c in cols])
    return buf.getvalue()


@given(sidecars())
def test_sidecar_roundtrip_any_column_order(sc):
    cols, rows = sc
    parsed = parse_sidecar(_csv(cols, rows), "frames.csv")
    assert not parsed.problems
    assert set(parsed.rows) == {r["file"] for r in rows}
    for r in rows:
        got = parsed.rows[r["file"]]
        for c in cols:
            if c != "file":
                assert got.get(c) == r[c]


@given(sidecars(), st.data())
def test_a_bad_cell_spoils_only_its_row(sc, data):
    cols, rows = sc
    if not rows:
        return
    bad = data.draw(st.sampled_from([r["file"] for r in rows]))
    col = data.draw(st.sampled_from([c for c in cols if c != "file"]))
    text = _csv(cols, rows)
    lines = text.splitlines()
    i = next(k for k, r in enumerate(rows, start=1) if r["file"] == bad)
    cells = next(csv.reader([lines[i]]))
    cells[cols.index(col)] = "abc"
    lines[i] = ",".join(cells)
    parsed = parse_sidecar("\n".join(lines) + "\n", "x/frames.csv")
    assert set(parsed.problems) == {bad}
    assert parsed.problems[bad] == f"x/frames.csv line {i + 1}: {col}: 'abc' is not a number"
    assert set(parsed.rows) == {r["file"] for r in rows} - {bad}


def test_sidecar_header_and_special_values():
    with pytest.raises(InputError, match="no 'file' column"):
        parse_sidecar("name,distance_m\na.png,1\n", "s.csv")
    with pytest.raises(InputError, match="empty sidecar"):
        parse_sidecar("", "s.csv")
    p = parse_sidecar("file,distance_m,extra\na.png,nan,zz\nb.png, 2.5 ,\n\nc.png,inf,\n", "s.csv")
    assert p.rows["a.png"].get("distance_m") is None and p.rows["b.png"].get("distance_m") == 2.5
    assert p.rows["c.png"].get("distance_m") is None
    assert set(FLOAT_COLUMNS) >= set(HEADER[1:])


def _png(path, img):
    assert cv2.imwrite(str(path), img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_RGB2BGR))


@pytest.fixture
def folder(tmp_path):
    d = tmp_path / "tree_a"
    d.mkdir()
    rgb = np.zeros((16, 20, 3), np.uint8)
    rgb[..., 0] = 200
    _png(d / "f0.png", rgb)
    _png(d / "f1.png", mosaic(rgb, "BayerRG8"))
    _png(d / "f2.tif", rgb)
    (d / "notes.txt").write_text("not a frame")
    (d / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\n garbage")
    (d / "empty.jpg").write_bytes(b"")
    _png(d / "deep.png", np.zeros((8, 8), np.uint16))
    (d / "frames.csv").write_text("file,timestamp_s,distance_m,north_m,east_m,down_m,roll_rad,pitch_rad,yaw_rad,"
                                  "lat_deg,lon_deg\n"
                                  "f0.png,1.0,1.5,1,2,-2,0,0,0.5,49.0,13.0\n"
                                  "f1.png,2.0,oops,,,,,,,,\n")
    return d


def test_folder_frames_and_reasons(folder):
    items = {i.frame_id: i for i in FolderSource(folder, "tree_a", FramesConfig(), "BayerRG8")}
    f0 = items["f0"]
    assert isinstance(f0, Frame) and f0.pixel_format == "RGB8" and f0.pixels[0, 0, 0] == 200
    assert (f0.distance_m, f0.distance_age_s, f0.capture_time_s) == (1.5, 0.0, 1.0)
    assert f0.pose.lat_deg == 49.0 and f0.pose.yaw_rad == 0.5
    assert isinstance(items["f1"], SkippedFrame) and "line 3: distance_m: 'oops' is not a number" in items["f1"].reason
    f2 = items["f2"]
    assert isinstance(f2, Frame) and f2.distance_m is None and f2.pose is None  # not in the sidecar
    assert items["notes.txt"].reason == "not an image file (notes.txt)"
    assert "unreadable image" in items["broken"].reason and "unreadable image" in items["empty"].reason
    assert "uint16 pixels are not supported" in items["deep"].reason
    assert "frames" not in items  # the sidecar itself is not a frame


def test_sidecar_motion_columns_reach_the_frame(folder):
    (folder / "frames.csv").write_text(
        "file,distance_m,yaw_rad,exposure_s,vn_mps,ve_mps,vd_mps,yaw_rate_rps\n"
        "f0.png,1.5,0.5,0.004,0.1,-0.6,0.0,0.05\n"
        "f1.png,1.5,0.5,0,0,0,0,\n"  # no exposure time
        "f2.tif,1.5,0.5,0.004,0.1,,0.0,\n")  # part of a velocity
    items = {i.frame_id: i for i in FolderSource(folder, "tree_a", FramesConfig(), "BayerRG8")}
    f0 = items["f0"]
    assert f0.exposure_s == 0.004 and f0.pose.velocity_ned_mps == (0.1, -0.6, 0.0) and f0.pose.yaw_rate_rps == 0.05
    assert isinstance(items["f1"], SkippedFrame)
    assert items["f1"].reason.endswith("frames.csv line 3: exposure_s: 0 is not a positive exposure time in seconds")
    assert isinstance(items["f2"], SkippedFrame)
    assert items["f2"].reason.endswith("velocity needs all of vn_mps, ve_mps, vd_mps; only vn_mps, vd_mps given")


def test_bayer_pattern_from_config_and_fixed_distance(folder):
    (folder / "frames.csv").unlink()
    cfg = FramesConfig(pixel_format="BayerGR8", fixed_distance_m=2.0)
    src = FolderSource(folder, "tree_a", cfg, "BayerRG8")
    f1 = next(i for i in src.items(only={"f1"}))
    assert f1.pixel_format == "BayerGR8" and f1.distance_m == 2.0 and f1.distance_age_s is None
    f0 = next(i for i in src.items(only={"f0"}))
    assert isinstance(f0, SkippedFrame) and "RGB image, but frames.pixel_format is BayerGR8" in f0.reason
    assert {i.frame_id for i in src.items(skip={"f0", "f1"})} == {"f2", "notes.txt", "broken", "empty", "deep"}


def test_campaign_layout_never_reads_truth(tmp_path):
    root = tmp_path / "camp"
    for t in ("tree_00", "tree_01"):
        (root / t).mkdir(parents=True)
        _png(root / t / "frame_000.png", np.zeros((612, 512), np.uint8))
    (root / "truth").mkdir()
    _png(root / "truth" / "leak.png", np.zeros((4, 4), np.uint8))
    (root / "campaign.json").write_text(json.dumps({
        "format": "barkscan-campaign", "version": 1, "pixel_format": "BayerRG8",
        "camera": {"width_px": 512, "height_px": 612, "fx_px": 1811.6, "fy_px": 1811.6, "cx_px": 256.0, "cy_px": 306.0},
        "trees": ["tree_00", "tree_01"]}))
    c = open_campaign(root)
    assert [t.tree_id for t in c.trees] == ["tree_00", "tree_01"]
    assert c.calibration.intrinsics.fx_px == pytest.approx(1811.6)
    frames = [f for t in c.trees for f in t]
    assert len(frames) == 2 and all(f.pixel_format == "BayerRG8" for f in frames)
    assert all("truth" not in f.source for f in frames)


def test_empty_and_missing_folders_are_one_clear_error(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match="empty: no images found"):
        open_campaign(tmp_path / "empty")
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "readme.txt").write_text("x")
    with pytest.raises(InputError, match="no images found"):
        open_campaign(tmp_path / "junk")
    with pytest.raises(InputError, match="no such folder"):
        open_campaign(tmp_path / "absent")
    (tmp_path / "badc").mkdir()
    (tmp_path / "badc" / "campaign.json").write_text('{"format": "other"}')
    with pytest.raises(InputError, match="not a barkscan campaign"):
        open_campaign(tmp_path / "badc")


def test_single_folder_and_folder_of_folders(tmp_path, folder):
    c = open_campaign(folder)
    assert [t.tree_id for t in c.trees] == ["tree_a"]
    c = open_campaign(folder.parent)
    assert [t.tree_id for t in c.trees] == ["tree_a"]
    assert len(c.trees[0].files()) == 7  # six images and a text file; the sidecar is not listed


def _png_with_header(width: int, height: int) -> bytes:
    """A PNG whose IHDR claims width x height, with almost no pixel data behind it."""
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))


def test_oversized_or_corrupt_image_is_a_frame_reason_and_the_folder_goes_on(tmp_path):
    tree = tmp_path / "t1"
    tree.mkdir()
    (tree / "a_huge.png").write_bytes(_png_with_header(60000, 60000))
    (tree / "b_cut.png").write_bytes(_png_with_header(64, 64)[:40])
    cv2.imwrite(str(tree / "c_ok.png"), np.full((32, 48, 3), 90, np.uint8))
    items = list(FolderSource(tree, "t1"))
    assert [type(i).__name__ for i in items] == ["SkippedFrame", "SkippedFrame", "Frame"]
    huge, cut = items[0], items[1]
    assert "a_huge.png: the image header claims more pixels than an image may have" in huge.reason
    assert "b_cut.png" in cut.reason and "\n" not in huge.reason + cut.reason


MOTION = ["exposure_s", "vn_mps", "ve_mps", "vd_mps", "yaw_rate_rps"]


@given(st.lists(st.fixed_dictionaries({c: values for c in MOTION}), min_size=1, max_size=6))
def test_a_motion_row_is_used_exactly_when_its_exposure_is_positive_and_its_velocity_whole(motions):
    rows = [{"file": f"f{i}.png", **m} for i, m in enumerate(motions)]
    parsed = parse_sidecar(_csv(["file", *MOTION], rows), "frames.csv")
    for r in rows:
        v = [r[c] for c in ("vn_mps", "ve_mps", "vd_mps")]
        ok = (r["exposure_s"] is None or r["exposure_s"] > 0) and (all(c is None for c in v) or None not in v)
        assert (r["file"] in parsed.rows) == ok and (r["file"] in parsed.problems) == (not ok)
