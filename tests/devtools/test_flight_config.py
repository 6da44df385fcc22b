"""What `barkscan fly-sim` flies by default: the simulator's own scene and the real pipeline parts
(no processes started here; the mission tests fly it)."""

from __future__ import annotations

import numpy as np

from devtools.rig import FlightRig
from devtools.sim_source import SimSource, load_world
from runtime.config import PROJECT_ROOT, load_config
from runtime.pipeline import Pipeline
from runtime.stages.segmentation import TrunkSegmenter


def test_flight_config_names_the_shipped_model_and_calibration_and_a_realistic_scene(tmp_path):
    rig = FlightRig(tmp_path / "flight", trees=6, seed=0)
    cfg = load_config(rig.config)
    default = load_config(None)
    assert cfg.segmentation.model == PROJECT_ROOT / "models" / "trunk-lraspp-mnv3.onnx"
    assert cfg.classifier.calibration == PROJECT_ROOT / "calib" / "classifier.yaml"
    assert cfg.holes == default.holes and cfg.quality == default.quality  # as the calibration was fitted
    sim = load_world(rig.world)
    assert (sim.lighting, sim.infested_density_per_m2, sim.clean_healthy_bark) == ("drawn", None, False)
    assert not list(rig.out.glob("classifier*.yaml"))  # no demo calibration written
    pipe = Pipeline.from_config(cfg)
    assert isinstance(pipe.segmenter, TrunkSegmenter) and pipe.detector_name == default.holes.detector


def test_default_sim_trees_keep_the_simulators_draw(tmp_path):
    """Infested densities vary within the simulator's 15-400 holes/m2; healthy bark keeps its distractors."""
    rig = FlightRig(tmp_path / "flight", trees=8, seed=3)
    source = SimSource(load_world(rig.world), None, None)
    infested = set(source.world.infested())
    specs = {k: source.tree_spec(k) for k in range(1, source.cfg.trees + 1)}
    dens = [specs[k].density_per_m2 for k in infested]
    assert all(15.0 <= d <= 400.0 for d in dens) and len(set(dens)) == len(dens)
    healthy = [specs[k] for k in specs if k not in infested]
    assert all(t.density_per_m2 == 0.0 for t in healthy)
    assert np.mean([t.lichen_dots_per_m2 for t in healthy]) > 15.0  # not the clean-bark cap


def test_another_calibration_can_be_flown(tmp_path):
    import argparse

    from devtools.fly_sim import add_arguments

    own = tmp_path / "mine.yaml"
    own.write_text((PROJECT_ROOT / "calib" / "classifier.yaml").read_text())
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    args = parser.parse_args(["--classifier", str(own)])
    rig = FlightRig(tmp_path / "flight", classifier=args.classifier)
    assert load_config(rig.config).classifier.calibration == own
