"""docs/walkthrough.md end to end, at tiny size: the commands of its ``sh`` blocks and its
site.yml, read from the doc, run in order through ``barkscan.cli.main`` on sim data laid out as
the labelling tools export it (trunks: CVAT COCO 1.0; holes: Roboflow YOLOv7 PyTorch; two
labelled sim campaigns at half size), with the training cut to 1 step each. Checks that each step
leaves what the next one reads, and that the service config of the doc runs the new files."""

from __future__ import annotations

import re
import shlex
import time
from pathlib import Path

import onnx
import pytest
import yaml

from barkscan.cli import main
from tests.support import label_exports as lx

pytestmark = [pytest.mark.torch, pytest.mark.slow]

DOC = Path(__file__).resolve().parents[2] / "docs" / "walkthrough.md"
TINY = {  # (command words) -> flags replaced or added, for a 1-step run
    ("train", "segmentation"): {"--epochs": "1", "--batch": "2", "--steps-per-epoch": "1"},
    ("train", "holes"): {"--epochs": "1", "--batch": "2", "--img": "128", "--iters-per-epoch": "1",
                         "--warmup-iters": "1", "--val-limit": "1"},
    ("export", "segmentation"): {"--parity-images": "1"},
}


def doc_commands() -> list[list[str]]:
    """The ``barkscan ...`` lines of the doc's sh blocks, in order, as argv without "barkscan"."""
    blocks = re.findall(r"```sh\n(.*?)```", DOC.read_text(), re.S)
    return [shlex.split(line)[1:] for b in blocks for line in b.splitlines() if line.startswith("barkscan ")]


def doc_site_yml() -> str:
    blocks = re.findall(r"```yaml\n(.*?)```", DOC.read_text(), re.S)
    return next(b for b in blocks if "model: trunk.onnx" in b)


def tiny(argv: list[str]) -> list[str]:
    flags = TINY.get(tuple(argv[:2]), {})
    out = list(argv)
    for flag, value in flags.items():
        if flag in out:
            out[out.index(flag) + 1] = value
        else:
            out += [flag, value]
    return out


def _labelled_data(root: Path) -> None:
    """The labelling tools' exports and two labelled campaigns, from the simulator."""
    from sim import write_campaign, write_segmentation_dataset
    from sim.datasets import write_hole_dataset

    trunks = write_segmentation_dataset(root / "src" / "trunks", count=5, seed=41, scale=0.125)
    lx.write_cvat_coco(trunks, root / "labels" / "trunks")
    holes = write_hole_dataset(root / "src" / "holes", count=10, seed=42, tile_px=192, healthy_fraction=0.0,
                               tiles_per_render=10)
    lx.write_roboflow_yolo(holes, root / "labels" / "holes")
    write_campaign(root / "flights" / "site-a", trees=4, frames=1, seed=43, pixel_format="RGB8", scale=0.5,
                   infested_fraction=0.5)
    write_campaign(root / "flights" / "site-b", trees=2, frames=1, seed=44, pixel_format="RGB8", scale=0.5,
                   infested_fraction=0.5)


def test_the_walkthrough_runs_end_to_end(tmp_path, monkeypatch, capsys):
    commands = doc_commands()
    verbs = [tuple(c[:2]) for c in commands]
    assert verbs == [("train", "segmentation"), ("train", "holes"), ("export", "segmentation"), ("export", "holes"),
                     ("calib", "classifier"), ("calib", "score"), ("diagnose", "flights/site-b"),
                     ("diagnose", "flights/site-b"), ("calib", "score")], verbs
    assert all("--init" in c for c in commands[:2]) and all(c[c.index("--init") + 1].endswith(".onnx")
                                                          for c in commands[:2])
    monkeypatch.chdir(tmp_path)
    _labelled_data(tmp_path)
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "site.yml").write_text(doc_site_yml())
    seconds = {}
    refused: list[bool] = []  # per calib command: whether the folded-normal fit was refused and said so
    for argv in commands:
        t0 = time.perf_counter()
        rc = main(tiny(argv))
        seconds[" ".join(argv[:2])] = seconds.get(" ".join(argv[:2]), 0.0) + time.perf_counter() - t0
        captured = capsys.readouterr()
        if rc != 0:
            pytest.fail(f"{' '.join(argv)} exited {rc}: {captured.err[-1500:]}")
        if argv[:2] in (["calib", "score"], ["calib", "classifier"]):
            # each scores the two held-out trees of site-b (the new fits in step 5, the shipped ones and the new
            # files unchanged in step 6; the tiny campaign's folded-normal fit is refused and reported so)
            assert "poisson-gamma: held-out trees" in captured.out and "aim met by" in captured.out, captured.out
            assert re.search(r"aim met by \d of 2 trees", captured.out), captured.out
            refused.append("folded-normal  refused" in captured.out)
    # the tiny campaign's folded normal is refused when fitted; the step-6 score of the new files reports
    # it as refused and scores the poisson-gamma fit (it used to stop on the refused kind)
    assert refused[0] and refused[-1], refused
    with capsys.disabled():  # where the time goes (pytest -s shows it)
        print("walk-through seconds per command:", {k: round(v, 1) for k, v in seconds.items()})
    # what each step left
    for name in ("trunk.onnx", "holes.onnx", "classifier.yaml"):
        assert (tmp_path / "site" / name).is_file(), name
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "site" / "trunk.onnx")).metadata_props}
    assert meta["barkscan.input_hw"] == "[160, 128]" and "site A" in meta["barkscan.training_data"]
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "site" / "holes.onnx")).metadata_props}
    assert float(meta["barkscan.extra.hole_px"]) > 0 and meta["barkscan.output_kind"] == "yolov7_grid"
    fits = yaml.safe_load((tmp_path / "site" / "classifier.yaml").read_text())
    assert "yolov7" in str(fits)
    trees_new = (tmp_path / "out" / "report-site" / "trees.csv").read_text().splitlines()
    trees_old = (tmp_path / "out" / "report-shipped" / "trees.csv").read_text().splitlines()
    assert len(trees_new) == len(trees_old) == 3  # header + the two held-out trees
    # the doc's service config names the new files, and the site report ran under it
    import sqlite3

    from runtime.config import load_config

    cfg = load_config(tmp_path / "site" / "site.yml")
    assert Path(cfg.segmentation.model) == tmp_path / "site" / "trunk.onnx"
    assert Path(cfg.holes.yolov7.model) == tmp_path / "site" / "holes.onnx" and cfg.holes.detector == "yolov7"
    assert Path(cfg.classifier.calibration) == tmp_path / "site" / "classifier.yaml"

    def run_keys(store: Path) -> set[str]:
        with sqlite3.connect(store) as db:
            return {r[0] for r in db.execute("select run_key from diagnoses")}

    site, shipped = (run_keys(tmp_path / "out" / r / "barkscan.sqlite") for r in ("report-site", "report-shipped"))
    assert len(site) == len(shipped) == 1 and site != shipped
