"""Held-out tree verdicts per appearance family (calib/family_verdicts.py): exact counts on
known rows, the truth of a real family campaign read as the simulator wrote it, the tables from a
fit's evidence and from ``barkscan calib score --by-family``, and the totals per axis for random
rows."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from calib.family_verdicts import (
    AXES,
    NO_FRAMES,
    HeldOutRow,
    TreeFamilies,
    campaign_families,
    evaluation_rows,
    families_in,
    family_verdicts,
    markdown,
    read_families,
)
from runtime.errors import InputError

BARKS = ("plates", "flakes", "furrowed", "smooth", "scan")
BACKGROUNDS = ("forest", "open_sky", "bark_trunks", "foliage_front", "photo")
LIGHTS = ("overcast", "direct_sun", "dappled", "underexposed", "overexposed")


def _tree(campaign, tree_id, state, bark, backgrounds, lighting):
    return TreeFamilies(campaign, tree_id, state, bark, tuple(backgrounds), lighting,
                        "bark_brown_02" if bark == "scan" else None, "varied")


# campaign, tree, truth, CM, called state, bark, backgrounds, lighting
KNOWN = [
    ("c1", "t0", "infested", 0.95, "infested", "plates", ("forest",), "direct_sun"),
    ("c1", "t1", "infested", 0.60, "unknown", "flakes", ("forest", "open_sky"), "direct_sun"),
    ("c1", "t2", "healthy", 0.05, "healthy", "plates", ("bark_trunks",), "overcast"),
    ("c1", "t3", "healthy", 0.90, "infested", "smooth", ("forest",), "direct_sun"),  # wrong
    ("c2", "t0", "healthy", 0.10, "unknown", "plates", ("open_sky",), "dappled"),  # CM met, too little bark
    ("c2", "t1", "infested", 0.10, "healthy", "scan", ("photo", "foliage_front"), "direct_sun"),  # wrong
]


def _known():
    rows = [HeldOutRow(c, t, truth, cm, state) for c, t, truth, cm, state, *_ in KNOWN]
    fams = {(c, t): _tree(c, t, truth, bark, bgs, light) for c, t, truth, _, _, bark, bgs, light in KNOWN}
    return rows, fams


def test_known_rows_give_exact_counts_per_family():
    rows, fams = _known()
    got = {(v.axis, v.family): (v.infested, v.infested_met, v.healthy, v.healthy_met, v.wrong, v.unknown,
                                v.lowest_infested_cm, v.highest_healthy_cm) for v in family_verdicts(rows, fams)}
    assert got == {
        ("all", "all"): (3, 1, 3, 2, 2, 2, 0.10, 0.90),
        ("bark", "flakes"): (1, 0, 0, 0, 0, 1, 0.60, None),
        ("bark", "plates"): (1, 1, 2, 2, 0, 1, 0.95, 0.10),
        ("bark", "scan"): (1, 0, 0, 0, 1, 0, 0.10, None),
        ("bark", "smooth"): (0, 0, 1, 0, 1, 0, None, 0.90),
        ("background", "bark_trunks"): (0, 0, 1, 1, 0, 0, None, 0.05),
        ("background", "foliage_front"): (1, 0, 0, 0, 1, 0, 0.10, None),
        ("background", "forest"): (2, 1, 1, 0, 1, 1, 0.60, 0.90),
        ("background", "open_sky"): (1, 0, 1, 1, 0, 2, 0.60, 0.10),
        ("background", "photo"): (1, 0, 0, 0, 1, 0, 0.10, None),
        ("lighting", "dappled"): (0, 0, 1, 1, 0, 1, None, 0.10),
        ("lighting", "direct_sun"): (3, 1, 1, 0, 2, 1, 0.10, 0.90),
        ("lighting", "overcast"): (0, 0, 1, 1, 0, 0, None, 0.05),
    }


def test_order_aim_training_marks_and_table():
    rows, fams = _known()
    train = {"bark": frozenset({"plates", "flakes"}), "background": frozenset(BACKGROUNDS),
             "lighting": frozenset({"overcast", "direct_sun"})}
    verdicts = family_verdicts(rows, fams, in_train=train)
    assert [(v.axis, v.family) for v in verdicts][:5] == [("all", "all"), ("bark", "flakes"), ("bark", "plates"),
                                                         ("bark", "scan"), ("bark", "smooth")]
    by = {(v.axis, v.family): v for v in verdicts}
    assert by["bark", "plates"].aim_met and by["lighting", "overcast"].aim_met
    assert not by["lighting", "direct_sun"].aim_met and not by["all", "all"].aim_met
    assert by["bark", "scan"].in_train is False and by["bark", "plates"].in_train is True
    assert by["all", "all"].in_train is None
    text = markdown(verdicts, "yolov7: poisson-gamma")
    assert text.startswith("**yolov7: poisson-gamma**")
    assert "| lighting | direct_sun | in training | 4 | 1/3 | 0/1 | 2 | 1 | 0.100 | 0.900 | NO |" in text
    assert "| bark | scan | held out | 1 | 0/1 | - | 1 | 0 | 0.100 | - | NO |" in text
    assert "| lighting | dappled | held out | 1 | - | 1/1 | 0 | 1 | - | 0.100 | yes |" in text
    assert "6 held-out trees" in text and "(8 tree-background pairs)" in text
    assert "training" not in markdown(family_verdicts(rows, fams)).split("\n")[0]  # no column without training sets


def test_other_cuts_move_the_counts():
    rows, fams = _known()
    by = {(v.axis, v.family): v for v in family_verdicts(rows, fams, cm_infested=0.5, cm_healthy=0.05)}
    assert (by["all", "all"].infested_met, by["all", "all"].healthy_met) == (2, 1)


def test_bad_rows_are_named():
    rows, fams = _known()
    with pytest.raises(InputError, match="c3/t0: not in the campaigns' truth given \\(campaigns: c1, c2\\)"):
        family_verdicts([*rows, HeldOutRow("c3", "t0", "healthy", 0.1, "healthy")], fams)
    with pytest.raises(InputError, match="c1/t0: the evaluation says healthy, the campaign's truth says infested"):
        family_verdicts([HeldOutRow("c1", "t0", "healthy", 0.1, "healthy")], fams)
    with pytest.raises(InputError, match="c1/t2: listed twice"):
        family_verdicts([rows[2], rows[2]], fams)
    with pytest.raises(InputError, match="c1/t2: CM must be within 0..1, got nan"):
        family_verdicts([HeldOutRow("c1", "t2", "healthy", float("nan"), "healthy")], fams)
    with pytest.raises(InputError, match="c1/t2: state must be infested, healthy or unknown, got 'sick'"):
        family_verdicts([HeldOutRow("c1", "t2", "healthy", 0.1, "sick")], fams)
    with pytest.raises(ValueError, match="cm_healthy < cm_infested"):
        family_verdicts(rows, fams, cm_infested=0.3, cm_healthy=0.3)
    with pytest.raises(InputError, match="per_tree\\[0\\]: no 'cm'"):
        evaluation_rows({"poisson-gamma": {"per_tree": [{"campaign": "c1", "tree_id": "t0"}]}}, "poisson-gamma")
    with pytest.raises(InputError, match="no classifier 'folded-normal' \\(has: poisson-gamma\\)"):
        evaluation_rows({"poisson-gamma": {"per_tree": []}}, "folded-normal")


def _truth_file(root: Path, trees: list[dict]) -> Path:
    (root / "truth").mkdir(parents=True)
    (root / "truth" / "trees.json").write_text(json.dumps({"seed": 1, "trees": trees}))
    return root


def test_campaign_truth_errors(tmp_path):
    old = _truth_file(tmp_path / "old", [{"tree_id": "tree_00", "state": "healthy", "lighting": ["overcast"]}])
    with pytest.raises(InputError, match="trees\\[0\\] \\(tree_00\\): no 'bark_family': a campaign written before"):
        read_families(old)
    with pytest.raises(InputError, match="needs truth/trees.json"):
        read_families(tmp_path / "nowhere")
    a = _truth_file(tmp_path / "a" / "test_1", [])
    b = _truth_file(tmp_path / "b" / "test_1", [])
    with pytest.raises(InputError, match="share the folder name 'test_1'"):
        campaign_families([a, b])
    # no tree_lighting (an older family campaign): the frames' most common light
    t = _truth_file(tmp_path / "c", [{"tree_id": "tree_00", "state": "infested", "bark_family": "smooth",
                                      "background": ["photo", "forest", "photo"],
                                      "lighting": ["dappled", "overexposed", "dappled"]}])
    got = read_families(t)["tree_00"]
    assert (got.bark, got.backgrounds, got.lighting) == ("smooth", ("photo", "forest"), "dappled")


@pytest.fixture(scope="module")
def family_campaign(tmp_path_factory) -> Path:
    """A real family campaign: 2 trees (one infested) x 2 frames at scale 0.25; seed 301 gives a
    tree whose two frames show two backgrounds."""
    from sim.campaign import write_campaign
    from sim.families import FamilyMix

    return write_campaign(tmp_path_factory.mktemp("fam") / "test_301", trees=2, frames=2, seed=301, scale=0.25,
                          families=FamilyMix.all())


def _frame_truths(root: Path, tree_id: str) -> list[dict]:
    return [json.loads(p.read_text()) for p in sorted((root / "truth" / tree_id).glob("frame_*.json"))]


def test_a_real_family_campaign_is_read_as_written(family_campaign):
    """Each tree's families against the per-frame truth files (written frame by frame, apart from
    trees.json): the bark of every frame, the distinct backgrounds in frame order, and the tree's
    light, which is its first frame's (auto exposure never misses on a first frame)."""
    fams = read_families(family_campaign)
    trees = json.loads((family_campaign / "truth" / "trees.json").read_text())["trees"]
    assert sorted(fams) == ["tree_00", "tree_01"]
    assert {t.state for t in fams.values()} == {"healthy", "infested"}
    for entry in trees:
        t, frames = fams[entry["tree_id"]], _frame_truths(family_campaign, entry["tree_id"])
        assert len(frames) == 2
        assert {f["families"]["bark"] for f in frames} == {t.bark}
        assert t.backgrounds == tuple(dict.fromkeys(f["families"]["background"] for f in frames))
        assert t.lighting == frames[0]["families"]["lighting"] == entry["tree_lighting"]
        assert t.state == entry["state"] == frames[0]["state"]
        assert t.scan_texture == entry["scan_texture"] and (t.scan_texture is not None) == (t.bark == "scan")
    assert any(len(t.backgrounds) == 2 for t in fams.values())  # the per-background count is exercised


def _heldout_trees(root: Path):
    """LabelledTrees for the campaign's trees: infested ones with 40 counted holes on 1 m2, healthy
    ones with none, four frames in soft light."""
    from offline.classifier_evidence import LabelledTree

    out = []
    for tree_id, t in sorted(read_families(root).items()):
        holes = 40 if t.state == "infested" else 0
        out.append(LabelledTree(root.name, tree_id, t.state, t.lighting, None, 4, 4, 1.0, (0.25,) * 4, (0.0,) * 4,
                                holes, float(holes)))
    return out


def _train_trees():
    from offline.classifier_evidence import LabelledTree

    rng = np.random.default_rng(7)
    out = []
    for k in range(16):
        state = "infested" if k % 2 else "healthy"
        area = float(rng.uniform(1.0, 2.5))
        holes = int(rng.poisson(30 * area)) if state == "infested" else int(rng.poisson(0.05 * area))
        out.append(LabelledTree("train", f"t{k:02d}", state, "overcast", None, 4, 4, area, (area / 4,) * 4,
                                (0.0,) * 4, holes, holes / area))
    return out


def test_tables_of_a_fit_and_its_refit_from_the_evidence(family_campaign, tmp_path, capsys):
    """The evaluation of real fits on the campaign's trees, through the evidence file a fit (and a
    refit) writes, to ``barkscan calib families``: the families it reports are the campaign's."""
    from barkscan.cli import main
    from calib.fit_classifier import evaluate, fit, refit, write
    from runtime.stages.diagnosis import ClassifierConfig

    train, test = _train_trees(), _heldout_trees(family_campaign)
    fits = {"min_hole_score": 0.0, **fit(train)}
    evaluation = evaluate(fits, test, ClassifierConfig())
    cal = tmp_path / "classifier.yaml"
    write(cal, "yolov7", fits, train, evaluation, {"test": True}, test)
    refit(cal)
    truth = campaign_families([family_campaign])
    rows = evaluation_rows(evaluation, "poisson-gamma")
    verdicts = family_verdicts(rows, truth)
    fams = read_families(family_campaign).values()
    for axis in AXES:
        assert {v.family for v in verdicts if v.axis == axis} == set(families_in(fams)[axis])
    assert verdicts[0].trees == 2
    out = tmp_path / "families.md"
    assert main(["calib", "families", "--calibration", str(cal), "--heldout", str(family_campaign),
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert out.read_text() == printed.replace(f"wrote {out}\n", "")
    assert "**yolov7: poisson-gamma, held-out trees per family**" in printed
    for t in fams:
        assert f"| bark | {t.bark} |" in printed and f"| lighting | {t.lighting} |" in printed
        for b in t.backgrounds:
            assert f"| background | {b} |" in printed
    # the evidence names the campaign, not its folder: another folder of that name is not it
    other = _truth_file(tmp_path / "x" / "other", [])
    assert main(["calib", "families", "--calibration", str(cal), "--heldout", str(other)]) == 2
    assert "test_301/tree_00: not in the campaigns' truth given (campaigns: none)" in capsys.readouterr().err


def test_by_family_needs_heldout_and_a_real_model(tmp_path, capsys):
    from barkscan.cli import main

    assert main(["calib", "classifier", "--campaign", str(tmp_path), "--by-family"]) == 2
    assert "--by-family and --by-family-out need held-out campaigns" in capsys.readouterr().err
    assert main(["calib", "score", "--heldout", str(tmp_path), "--yolo-model", str(tmp_path / "no.onnx")]) == 2
    assert f"--yolo-model {tmp_path / 'no.onnx'}: no such model file" in capsys.readouterr().err


@pytest.mark.slow
def test_calib_score_by_family_on_a_real_campaign(family_campaign, tmp_path, capsys):
    """The shipped models and calibration on the campaign's 4 frames; the tables printed and
    written, their ``all`` row agreeing with the per-tree table above them."""
    from barkscan.cli import main

    out = tmp_path / "by_family.md"
    seg = Path(__file__).resolve().parents[2] / "models" / "trunk-lraspp-mnv3.onnx"
    assert main(["calib", "score", "--heldout", str(family_campaign), "--store", str(tmp_path / "f.sqlite"),
                 "--detector", "yolov7", "--seg-model", str(seg), "--by-family", "--by-family-out", str(out)]) == 0
    printed = capsys.readouterr().out
    md = out.read_text()
    assert md in printed and "**yolov7: poisson-gamma, held-out trees per family**" in md
    met = int(printed.split("poisson-gamma: held-out trees")[1].split("aim met by ")[1].split()[0])
    all_row = next(line for line in md.split("**yolov7: poisson-gamma")[1].splitlines() if line.startswith("| all"))
    cells = [c.strip() for c in all_row.strip("|").split("|")]
    assert cells[2] == "2"
    inf, hea = cells[3], cells[4]
    assert sum(int(x.split("/")[0]) for x in (inf, hea) if x != "-") == met


# ---------------------------------------------------------------- totals for random rows


@st.composite
def _rows(draw):
    n = draw(st.integers(0, 25))
    rows, fams = [], {}
    for k in range(n):
        c, t = f"c{k % 3}", f"tree_{k:02d}"
        truth = draw(st.sampled_from(("healthy", "infested")))
        bgs = tuple(dict.fromkeys(draw(st.lists(st.sampled_from(BACKGROUNDS), max_size=6))))
        fams[(c, t)] = _tree(c, t, truth, draw(st.sampled_from(BARKS)), bgs, draw(st.sampled_from(LIGHTS)))
        rows.append(HeldOutRow(c, t, truth, draw(st.floats(0.0, 1.0)),
                               draw(st.sampled_from(("healthy", "infested", "unknown")))))
    return rows, fams


@settings(max_examples=150, deadline=None)
@given(_rows(), st.floats(0.0, 0.49), st.floats(0.5, 1.0))
def test_totals_per_axis(data, cm_healthy, cm_infested):
    rows, fams = data
    verdicts = family_verdicts(rows, fams, cm_infested, cm_healthy)
    all_row = verdicts[0]
    assert (all_row.axis, all_row.trees) == ("all", len(rows))
    pairs = sum(max(1, len(t.backgrounds)) for t in fams.values())
    for axis in AXES:
        per = [v for v in verdicts if v.axis == axis]
        assert len({v.family for v in per}) == len(per)
        total = sum(v.trees for v in per)
        assert total == (pairs if axis == "background" else len(rows))
        if axis != "background":  # one family per tree: every count adds up to the all row's
            for f in ("infested", "infested_met", "healthy", "healthy_met", "wrong", "unknown"):
                assert sum(getattr(v, f) for v in per) == getattr(all_row, f)
            lows = [v.lowest_infested_cm for v in per if v.lowest_infested_cm is not None]
            assert (min(lows) if lows else None) == all_row.lowest_infested_cm
        for v in per:
            assert 0 <= v.infested_met <= v.infested and 0 <= v.healthy_met <= v.healthy
            assert v.wrong + v.unknown <= v.trees
            assert v.aim_met == (v.infested_met == v.infested and v.healthy_met == v.healthy)
    bg = {v.family: v.trees for v in verdicts if v.axis == "background"}
    assert bg.get(NO_FRAMES, 0) == sum(not t.backgrounds for t in fams.values())
    for name in BACKGROUNDS:
        assert bg.get(name, 0) == sum(name in t.backgrounds for t in fams.values())
