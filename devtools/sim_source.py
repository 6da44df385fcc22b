"""The simulated camera of ``barkscan fly-sim`` and the service tests (dev/test only).

``SimSource`` is a FrameSource that renders what the camera would see, from the drone's own
telemetry (LOCAL_POSITION_NED north) and the same ``World`` the simulated autopilot flies: the
trunk of the tree in view (sim render, BayerRG8) or, between trees, an empty forest frame. The
service runs the real ``Pipeline.from_config`` on these frames (shipped trunk model, the
configured hole detector, the shipped classifier calibration), exactly as on the camera.
``SimSourceConfig`` is read from the flight's ``world.yml`` (``load_world``), never from the
onboard config.
"""

from __future__ import annotations

import dataclasses
import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from runtime.records import Frame

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SimSourceConfig:
    """The simulated world and camera (``world.yml``; must match the autopilot sim's flags).

    The defaults are the simulator's own scene: bark with its usual hole-like distractors (resin,
    lichen dots, cracks, knots), infested trees at the simulator's log-uniform 15-400 holes/m2 and
    light drawn per frame with the simulator's weights (some frames under- or overexposed, which
    the quality gates reject). Tests about the loop mechanics pin clear cases instead."""

    trees: int = field(default=6, metadata={"min": 1, "max": 200})
    seed: int = 0
    spacing_m: float = field(default=6.0, metadata={"min": 1.0})
    distance_m: float = field(default=1.5, metadata={"min": 0.5, "max": 8.0})
    scale: float = field(default=0.5, metadata={"min": 0.05, "max": 1.0})  # of the 2048x2448 sensor
    frame_rate_hz: float = field(default=8.0, metadata={"min": 0.5, "max": 60.0})
    # "drawn": per frame, with sim.specs.LIGHTING_WEIGHTS; a name pins every frame to that light
    lighting: Literal["drawn", "overcast", "direct_sun", "dappled", "underexposed", "overexposed"] = "drawn"
    # null: the simulator's draw per tree (log-uniform 15-400 holes/m2); a number pins every infested tree
    infested_density_per_m2: float | None = field(default=None, metadata={"min": 1.0})
    clean_healthy_bark: bool = False  # true: few hole-like distractors on healthy bark (not realistic)


class SimSource:
    """FrameSource: renders the tree in front of the drone (by its latest local position)."""

    def __init__(self, cfg: SimSourceConfig, telemetry, stop: threading.Event) -> None:
        from devtools.autopilot_sim import World

        self.cfg = cfg
        self.world = World(cfg.trees, cfg.seed, cfg.spacing_m, cfg.distance_m)
        self.telemetry = telemetry
        self.stop = stop
        self.name = f"sim:{cfg.trees} trees, seed {cfg.seed}"
        self._trees: dict[int, object] = {}
        self._seq = 0
        self._next = 0.0
        self.counters = type("SimCounters", (), {"frames": 0, "dropped": 0})()

    def open(self) -> None:
        import sim  # noqa: F401  (fails here, at start-up, if sim is missing)

    def tree_spec(self, k: int):
        from sim import sample_tree

        if k not in self._trees:
            state = "infested" if k in self.world.infested() else "healthy"
            tree = sample_tree(np.random.default_rng([self.cfg.seed, k]), str(k), state)
            if state == "infested" and self.cfg.infested_density_per_m2 is not None:
                tree = dataclasses.replace(tree, density_per_m2=self.cfg.infested_density_per_m2)
            elif state == "healthy" and self.cfg.clean_healthy_bark:  # few hole-like distractors
                tree = dataclasses.replace(tree, resin_per_m2=min(tree.resin_per_m2, 3.0),
                                           lichen_dots_per_m2=min(tree.lichen_dots_per_m2, 15.0),
                                           crack_marks_per_m2=min(tree.crack_marks_per_m2, 10.0),
                                           knots_per_m2=min(tree.knots_per_m2, 1.0))
            self._trees[k] = tree
            log.info("sim tree %d: %s, %.0f holes/m2, diameter %.2f m", k, state, tree.density_per_m2,
                     tree.diameter_m)
        return self._trees[k]

    def grab(self) -> Frame | None:
        from sim import render_frame, sample_frame

        wait = self._next - time.monotonic()
        if wait > 0 and self.stop.wait(wait):
            return None
        self._next = time.monotonic() + 1.0 / self.cfg.frame_rate_hz
        t = time.monotonic()
        snap = self.telemetry.at(t)
        self._seq += 1
        frame_id = f"sim-{self._seq:06d}"
        k = self.world.tree_in_view(snap.pose.north_m) if snap.pose is not None else None
        if k is None:
            h, w = round(2448 * self.cfg.scale / 2) * 2, round(2048 * self.cfg.scale / 2) * 2
            rng = np.random.default_rng(self._seq)
            pixels = rng.integers(20, 60, (h, w), dtype=np.uint8)  # dim, empty forest floor
        else:
            tree = self.tree_spec(k)
            lighting = None if self.cfg.lighting == "drawn" else self.cfg.lighting
            spec = sample_frame(np.random.default_rng([self.cfg.seed, k, self._seq]), tree, lighting)
            spec = dataclasses.replace(spec, distance_m=self.world.distance_m, offset_m=0.0)
            pixels = render_frame(tree, spec, scale=self.cfg.scale).bayer
        self.counters.frames += 1
        return Frame(frame_id=frame_id, tree_id="", pixels=pixels, pixel_format="BayerRG8", capture_time_s=t,
                     source=self.name)

    def close(self) -> None:
        pass


def load_world(path: str | Path) -> SimSourceConfig:
    """The sim world of a flight from its YAML file; ConfigError naming the file and key."""
    import yaml

    from runtime.configschema import build
    from runtime.errors import ConfigError

    where = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise ConfigError(f"{where}: cannot read the sim world ({err})") from err
    return build(SimSourceConfig, data or {}, where)
