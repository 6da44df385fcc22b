"""`barkscan bench --tiny` runs end to end in a subprocess and writes well-formed results.

The benchmark is a script, not a test: nothing here asserts a speed. It checks that the tiny run
works, that every configuration is reported (measured, or skipped with a reason), that the JSON
and the markdown have the structure the issue asks for, and that --compare reads it back.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.bench.conftest import ROOT, run_bench

CONFIGS = ("mser", "yolov7-fp32", "yolov7-int8", "yolov7-p3", "yolov7-p3-int8", "fusion", "deeplabv3-ort",
           "thesis-torch",
           "mser-torch", "yolov7-torch")
STAGES = ("debayer", "segmentation", "hole_detection", "area_gates", "classification", "store")


_bench = run_bench


@pytest.fixture
def tiny(tiny_bench) -> Path:
    return tiny_bench


@pytest.mark.slow
def test_tiny_run_writes_json_with_every_configuration(tiny):
    res = json.loads((tiny / "bench.json").read_text())
    assert res["format"] == "barkscan-bench"
    assert res["campaign"]["pixel_format"] == "BayerRG8"
    assert set(res["configs"]) == set(CONFIGS)
    # each hole file is counted at the cut of the fit made for it (calib/tiny/, calib/int8/, the default)
    from runtime.stages.diagnosis import ClassifierConfig, load_classifier

    def cut(cal: str) -> float:
        return load_classifier(ClassifierConfig(calibration=ROOT / cal), "yolov7").min_hole_score

    names = ("yolov7-fp32", "yolov7-int8", "yolov7-p3", "yolov7-p3-int8")
    cuts = {n: res["configs"][n].get("counting_cut") for n in names}
    assert cuts == {"yolov7-fp32": cut("calib/tiny/classifier.yaml"), "yolov7-int8": cut("calib/int8/classifier.yaml"),
                    "yolov7-p3": cut("calib/p3/classifier.yaml"),
                    "yolov7-p3-int8": cut("calib/classifier.yaml")}, cuts
    assert len(set(cuts.values())) >= 2  # not one cut for all (0.65, the three-head int8 0.7, the P3 fp32 0.6): and
    own = {n: [x for x in res["configs"][n]["notes"] if x.startswith("classifier fit for")] for n in names}
    assert [Path(x.rsplit(": ", 1)[1]).parent.name for x in own["yolov7-p3"]] == ["p3"], own
    assert own["yolov7-p3-int8"] == [], own  # the default calibration's own fit
    assert res["limits_applied"]["cores_requested"] == 2
    assert res["gemm"]["median_gflops"] > 0
    for name, cfg in res["configs"].items():
        assert cfg["status"] in ("ok", "skipped"), (name, cfg.get("reason"))
        if cfg["status"] == "skipped":
            assert cfg["reason"]
            continue
        assert cfg["frames_timed"] >= 1
        assert set(STAGES) <= set(cfg["stages"])
        assert cfg["e2e"]["median_ms"] > 0 and cfg["e2e"]["p90_ms"] >= cfg["e2e"]["median_ms"]
        assert cfg["peak_rss_mib"] > 0
        assert cfg["startup_s"]["to_first_result"] >= cfg["startup_s"]["to_pipeline_ready"] > 0
        assert cfg["stages"]["debayer"]["n"] == cfg["frames_timed"]  # every frame is debayered
    assert res["configs"]["mser"]["status"] == "ok"
    ours = {(r["ours"], r["baseline"]) for r in res["ratios"]}
    assert ("mser", "thesis-torch") in ours and ("mser", "mser-torch") in ours
    assert all("fraction_of_peak" in m or "error" in m for m in res["roofline"]["models"])
    assert {c["target"] for c in res["checks"]} >= {"MSER path e2e median ms"}


@pytest.mark.slow
def test_tiny_run_writes_markdown_tables(tiny):
    md = (tiny / "bench.md").read_text()
    for heading in ("## Where the milliseconds go", "## Ratios", "## Roofline", "## Targets"):
        assert heading in md
    assert "| **end to end** |" in md and "peak RSS MiB" in md and "start-up s" in md


@pytest.mark.slow
def test_compare_against_an_earlier_result(tiny, tmp_path):
    old = tmp_path / "old.json"
    data = json.loads((tiny / "bench.json").read_text())
    data["configs"]["mser"]["e2e"]["median_ms"] *= 2
    old.write_text(json.dumps(data))
    proc = _bench("--tiny", "--out", str(tmp_path / "again"), "--cache", str(tiny / "cache"), "--only", "mser",
                  "--compare", str(old))
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "again" / "compare.md").read_text()
    assert "| mser | e2e |" in text and "%" in text


def test_bad_compare_file_is_one_clear_line(tmp_path):
    bad = tmp_path / "old.json"
    bad.write_text("[1, 2]")
    proc = _bench("--tiny", "--out", str(tmp_path / "o"), "--compare", str(bad), timeout=60)
    assert proc.returncode == 2
    assert "not a barkscan bench result" in proc.stderr
    assert "Traceback" not in proc.stderr



def test_cli_knows_every_configuration_the_bench_runs():
    from bench.cli import CONFIG_NAMES
    from bench.speed import CONFIGS as RUN

    assert CONFIG_NAMES == tuple(c[0] for c in RUN) and set(CONFIG_NAMES) == set(CONFIGS)
