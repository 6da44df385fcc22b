"""Simulated flight pieces for ``barkscan fly-sim`` and the service tests (dev/test only).

* ``SimSource``: a FrameSource that renders what the camera would see, from the drone's own
  telemetry (LOCAL_POSITION_NED north) and the same ``World`` the simulated autopilot flies:
  the trunk of the tree in view (sim render, BayerRG8) or, between trees, an empty forest frame.
* ``sim_pipeline``: the real Pipeline; with ``service.sim.segmenter: truth`` the trunk mask is the
  simulator's own (for runs before a trunk model is shipped in models/ - say so in reports).
* ``GroundStation``: a pymavlink endpoint printing what QGroundControl would show.

``sim`` is imported inside functions only; nothing onboard imports this module's sim parts.
"""

from __future__ import annotations

import collections
import dataclasses
import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from .records import Frame, TrunkMask

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SimSourceConfig:
    """``service.sim``: the simulated world and camera (must match the autopilot sim's flags)."""

    trees: int = field(default=6, metadata={"min": 1, "max": 200})
    seed: int = 0
    spacing_m: float = field(default=6.0, metadata={"min": 1.0})
    distance_m: float = field(default=1.5, metadata={"min": 0.5, "max": 8.0})
    scale: float = field(default=0.25, metadata={"min": 0.05, "max": 1.0})  # of the 2048x2448 sensor
    frame_rate_hz: float = field(default=8.0, metadata={"min": 0.5, "max": 60.0})
    lighting: Literal["overcast", "direct_sun", "dappled", "underexposed", "overexposed"] = "overcast"
    infested_density_per_m2: float = field(default=800.0, metadata={"min": 1.0})  # clear cases: the loop is tested
    clean_healthy_bark: bool = True
    segmenter: Literal["model", "truth"] = "model"


class SimSource:
    """FrameSource: renders the tree in front of the drone (by its latest local position)."""

    def __init__(self, cfg: SimSourceConfig, telemetry, stop: threading.Event) -> None:
        from .autopilot_sim import World

        self.cfg = cfg
        self.world = World(cfg.trees, cfg.seed, cfg.spacing_m, cfg.distance_m)
        self.telemetry = telemetry
        self.stop = stop
        self.name = f"sim:{cfg.trees} trees, seed {cfg.seed}"
        self.masks: collections.OrderedDict[str, np.ndarray] = collections.OrderedDict()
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
            # clear cases: the onboard loop is under test here, not the detector's limits
            if state == "infested":
                tree = dataclasses.replace(tree, density_per_m2=self.cfg.infested_density_per_m2)
            elif self.cfg.clean_healthy_bark:  # few hole-like distractors (resin, lichen dots, cracks)
                tree = dataclasses.replace(tree, resin_per_m2=min(tree.resin_per_m2, 3.0),
                                           lichen_dots_per_m2=min(tree.lichen_dots_per_m2, 15.0),
                                           crack_marks_per_m2=min(tree.crack_marks_per_m2, 10.0),
                                           knots_per_m2=min(tree.knots_per_m2, 1.0))
            self._trees[k] = tree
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
            mask = np.zeros((h, w), bool)
        else:
            tree = self.tree_spec(k)
            spec = sample_frame(np.random.default_rng([self.cfg.seed, k, self._seq]), tree, self.cfg.lighting)
            spec = dataclasses.replace(spec, distance_m=self.world.distance_m, offset_m=0.0)
            sf = render_frame(tree, spec, scale=self.cfg.scale)
            pixels, mask = sf.bayer, sf.trunk_mask
        self.masks[frame_id] = mask
        while len(self.masks) > 64:
            self.masks.popitem(last=False)
        self.counters.frames += 1
        return Frame(frame_id=frame_id, tree_id="", pixels=pixels, pixel_format="BayerRG8", capture_time_s=t,
                     source=self.name)

    def close(self) -> None:
        pass


class TruthSegmenter:
    """The simulator's own trunk mask for the frame in hand (``current`` = its source frame id)."""

    def __init__(self, source: SimSource) -> None:
        self.source = source
        self.current = ""

    def __call__(self, rgb: np.ndarray) -> TrunkMask:
        mask = self.source.masks.get(self.current)
        if mask is None or mask.shape != rgb.shape[:2]:
            mask = np.zeros(rgb.shape[:2], bool)
        rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
        if rows.size == 0:
            return TrunkMask(mask, (0, 0, 0, 0), 0.0, 0.0, 0.0)
        height = float(rows.size)  # the same extent convention as runtime.segmentation
        bbox = (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1)
        return TrunkMask(mask, bbox, float(np.count_nonzero(mask)) / height, height, float(mask.mean()))


class SimPipeline:
    """The real Pipeline; with a truth segmenter it is told which frame is in hand."""

    def __init__(self, pipe, truth: TruthSegmenter | None) -> None:
        self.pipe, self.truth = pipe, truth

    def process(self, frame: Frame):
        if self.truth is not None:
            self.truth.current = frame.frame_id.split("-", 1)[-1]
        return self.pipe.process(frame)

    def diagnose(self, tree_id, results):
        return self.pipe.diagnose(tree_id, results)


def sim_pipeline(cfg, source: SimSource):
    from .diagnosis import load_classifier
    from .intrinsics import load_calibration
    from .pipeline import Pipeline, make_detector

    if cfg.service.sim.segmenter == "model":
        return SimPipeline(Pipeline.from_config(cfg), None)
    log.warning("fly-sim: trunk masks come from the simulator (service.sim.segmenter: truth), not a model")
    truth = TruthSegmenter(source)
    name = cfg.holes.detector
    pipe = Pipeline(cfg, load_calibration(cfg.intrinsics), truth, make_detector(cfg, name), name,
                    load_classifier(cfg.classifier, name))
    return SimPipeline(pipe, truth)


# ---------------------------------------------------------------------------- ground station
class GroundStation(threading.Thread):
    """What QGroundControl would show: messages panel, values, camera images, heartbeats."""

    def __init__(self, url: str, key: Path | None = None, echo=print) -> None:
        super().__init__(name="gcs", daemon=True)
        from .link.connection import mavutil, read_signing_key

        mu = mavutil()
        self.conn = mu.mavlink_connection(url, source_system=255, source_component=190, dialect="common")
        if key is not None:
            self.conn.setup_signing(read_signing_key(key), sign_outgoing=True, link_id=4)
        self.echo = echo
        self.stop = threading.Event()
        self.texts: list[tuple[int, str]] = []  # (component, text)
        self.values: list[tuple[str, float]] = []
        self.images = 0
        self.images_at_tree: dict[int, int] = {}  # images seen when tree k's TREE value arrived
        self.heartbeats: set[tuple[int, int]] = set()
        self.t0 = time.monotonic()

    def run(self) -> None:
        while not self.stop.is_set():
            msg = self.conn.recv_match(blocking=True, timeout=0.1)
            if msg is None or msg.get_type() == "BAD_DATA":
                continue
            comp, mtype = msg.get_srcComponent(), msg.get_type()
            stamp = f"[{time.monotonic() - self.t0:6.1f}s]"
            if mtype == "HEARTBEAT":
                if (msg.get_srcSystem(), comp) not in self.heartbeats:
                    self.echo(f"{stamp} vehicle {msg.get_srcSystem()} component {comp} online (type {msg.type})")
                self.heartbeats.add((msg.get_srcSystem(), comp))
            elif mtype == "STATUSTEXT":
                self.texts.append((comp, msg.text))
                self.echo(f"{stamp} [{'onboard' if comp == 191 else comp}] {msg.text}")
            elif mtype == "NAMED_VALUE_FLOAT":
                self.values.append((msg.name, msg.value))
                if msg.name == "TREE":
                    self.images_at_tree[int(round(msg.value))] = self.images
                if msg.name != "HOLES":
                    self.echo(f"{stamp}   value {msg.name} = {msg.value:.2f}")
            elif mtype == "CAMERA_IMAGE_CAPTURED":
                self.images += 1

    def close(self) -> None:
        self.stop.set()
        self.join(2)
        self.conn.close()
