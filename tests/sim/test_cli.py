"""``barkscan sim ...`` through the real entry point: results on disk, one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _barkscan(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "barkscan", "sim", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.slow
def test_campaign_command(tmp_path):
    res = _barkscan("campaign", "--trees", "2", "--frames", "1", "--seed", "1", "--out", str(tmp_path),
                    "--format", "rgb", "--scale", "0.1")
    assert res.returncode == 0, res.stderr
    assert json.loads((tmp_path / "campaign.json").read_text())["pixel_format"] == "RGB8"
    assert (tmp_path / "tree_01" / "frame_000.png").is_file()


@pytest.mark.slow
def test_dataset_command(tmp_path):
    res = _barkscan("dataset", "--kind", "segmentation", "--count", "2", "--out", str(tmp_path), "--scale", "0.1")
    assert res.returncode == 0, res.stderr
    assert len(json.loads((tmp_path / "annotations.json").read_text())["images"]) == 2


@pytest.mark.parametrize("args, says", [
    (["dataset", "--kind", "depth", "--count", "3"], "--kind"),
    (["dataset", "--kind", "holes", "--count", "-1"], "--count"),
    (["campaign", "--trees", "-2"], "--trees"),
    (["campaign", "--frames", "many"], "--frames"),
    (["campaign", "--scale", "3"], "--scale"),
    (["campaign", "--format", "jpeg"], "--format"),
    (["dataset", "--kind", "holes", "--count", "3", "--lightings", "direct_sun,moonlight"], "--lightings"),
    (["dataset", "--kind", "holes", "--count", "3", "--tiles-per-render", "0"], "--tiles-per-render"),
    (["dataset", "--kind", "holes", "--count", "3", "--healthy-fraction", "1.5"], "--healthy-fraction"),
])
def test_bad_arguments_give_one_line(tmp_path, args, says):
    res = _barkscan(*args, "--out", str(tmp_path / "o"))
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and says in lines[0], res.stderr
    assert "Traceback" not in res.stderr


def test_unwritable_output_folder(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    res = _barkscan("campaign", "--trees", "1", "--frames", "1", "--out", str(blocker / "sub"))
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and str(blocker / "sub") in lines[0], res.stderr
    assert "Traceback" not in res.stderr
