"""The onboard service: camera -> newest-wins buffer -> pipeline -> store -> MAVLink reports, spray.

Threads: acquisition (camera -> ``DropOldestQueue``), MAVLink I/O (``Link``), spray (ACK waits), and
the processing loop here, which owns the pipeline and the store writes. Which tree a frame
belongs to comes from the camera protocol (IMAGE_START/STOP_CAPTURE; tree number = the mission
item current at START) or, with ``link.tree_marker: mission``, from MISSION_CURRENT alone.

Nothing is lost across a crash: every frame result is stored as it is made; a tree's state
(open / diagnosed / reported) is kept in table ``service_trees``; on restart an open tree resumes
with its stored frames, a diagnosed but unreported tree is reported, and spray intents without
outcome are closed as interrupted (never resent). systemd: READY=1 once camera, models and link
are up, WATCHDOG=1 from this loop, STATUS= with fps and the last diagnosis, STOPPING=1.

A run is one mission (``runtime.edges.missions``, table ``missions``): a new mission on the
autopilot (MISSION_CURRENT.mission_id, an accepted upload) or the operator's MAV_CMD_USER_1
(``runtime.edges.link.missions``) closes the tree in hand, lets its spray job finish, and starts a
new run key, so tree numbers start again; a restart continues the run in force.
``service.run_key`` fixes the key instead. The MAVLink parameters (``runtime.params``,
``runtime.edges.link.params``) set over the link are stored and take effect between trees.
"""

from __future__ import annotations

import collections
import logging
import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import TYPE_CHECKING, Protocol

from runtime.edges.acquisition import AcquisitionThread, DropOldestQueue
from runtime.edges.camera import FrameSource
from runtime.edges.link.report import clip_statustext
from runtime.errors import BarkscanError, ConfigError, LinkError, StoreError
from runtime.records import Frame, FrameResult, Holes, TreeDiagnosis

if TYPE_CHECKING:
    from runtime.config import Config
    from runtime.edges.evidence import EvidenceWriter
    from runtime.edges.link import CaptureEvent, Telemetry, TelemetrySnapshot
    from runtime.edges.missions import Reason
    from runtime.edges.notify import Notifier
    from runtime.edges.spray import SprayView
    from runtime.edges.store import Store

log = logging.getLogger(__name__)

START_GRACE_S = 1.0  # a trunk in range this long with no IMAGE_START_CAPTURE: the START was lost
LINK_SILENT_S = 2.5  # no autopilot heartbeat (1 Hz) for this long: the link is down
UNHEARD_MAX = 1200  # frames remembered (id and time only) while the link is silent and no tree is open
UNHEARD_REASON = "no telemetry at capture (link down): no distance, no bark area"


def camera_source(cfg: Config, telemetry: Telemetry, stop: threading.Event) -> FrameSource:
    """The default frame source: the configured GigE camera (Aravis)."""
    from runtime.edges.camera import AravisCamera

    return AravisCamera(cfg.camera, stop)


SourceFactory = Callable[["Config", "Telemetry", threading.Event], FrameSource]


class Processor(Protocol):
    """What the loop runs frames and trees through: ``Pipeline``, or one built from other parts."""

    def process(self, frame: Frame) -> FrameResult: ...

    def diagnose(self, tree_id: str, results: Sequence[FrameResult]) -> TreeDiagnosis: ...


@dataclass(frozen=True)
class ServiceConfig:
    notify: bool = True  # sd_notify when $NOTIFY_SOCKET is set
    # names the run in the store; "" = one run per mission (runtime/edges/missions.py; a restart continues it)
    run_key: str = ""
    buffer_frames: int = field(default=2, metadata={"min": 1, "max": 16})
    status_interval_s: float = field(default=2.0, metadata={"min": 0.1, "max": 3600.0})
    max_images_per_tree: int = field(default=0, metadata={"min": 0, "max": 10000})  # 0 = until STOP_CAPTURE
    # tree_marker mission: frames count nearer
    mission_range_m: float = field(default=8.0, metadata={"min": 0.1, "max": 100.0})


@dataclass
class Inspection:
    number: int
    tree_id: str
    interval_s: float = 0.0
    total: int = 0
    results: list[FrameResult] = field(default_factory=list)
    last_t: float = -math.inf
    start_s: float = -math.inf  # START_CAPTURE arrival; frames captured earlier are not this tree's
    mission_seq: int | None = None  # the mission item the tree was inspected at, when known


class TreeLedger:
    """Per (run, tree): open -> diagnosed (with its STATUSTEXT) -> reported."""

    SCHEMA = """CREATE TABLE IF NOT EXISTS service_trees (
        run_key TEXT NOT NULL, tree_id TEXT NOT NULL, number INTEGER NOT NULL, state TEXT NOT NULL,
        text TEXT, PRIMARY KEY (run_key, tree_id))"""

    def __init__(self, store: Store, run_key: str) -> None:
        self.store, self.run_key = store, run_key
        store.ensure_table(self.SCHEMA)

    def state(self, tree_id: str) -> str | None:
        with self.store.lock:
            row = self.store.connection.execute("SELECT state FROM service_trees WHERE run_key=? AND tree_id=?",
                                                (self.run_key, tree_id)).fetchone()
        return row[0] if row else None

    def set(self, tree_id: str, number: int, state: str, text: str | None = None) -> None:
        with self.store.transaction() as c:
            c.execute("INSERT INTO service_trees (run_key, tree_id, number, state, text) VALUES (?,?,?,?,?) "
                      "ON CONFLICT (run_key, tree_id) DO UPDATE SET state=excluded.state, "
                      "text=COALESCE(excluded.text, text)", (self.run_key, tree_id, number, state, text))

    def in_state(self, state: str) -> list[tuple[str, int, str | None]]:
        with self.store.lock:
            return list(self.store.connection.execute(
                "SELECT tree_id, number, text FROM service_trees WHERE run_key=? AND state=? ORDER BY number",
                (self.run_key, state)))


class Service:
    def __init__(self, cfg: Config, stop: threading.Event | None = None, notifier: Notifier | None = None,
                 processor: Processor | None = None, source_factory: SourceFactory | None = None) -> None:
        """``processor`` (anything with ``process(frame)`` and ``diagnose(tree_id, results)``)
        replaces ``Pipeline.from_config(cfg)``, e.g. a Pipeline built from other parts.
        ``source_factory(cfg, telemetry, stop)`` replaces the GigE camera as the frame source
        (``devtools.sim_service`` passes the simulator's)."""
        from runtime.edges.notify import Notifier

        self.cfg = cfg
        self.stop = stop or threading.Event()  # set by SIGTERM: finish the frame in hand
        self._io_stop = threading.Event()  # camera and link stop after the spray jobs are done
        self.notifier = notifier or (Notifier() if cfg.service.notify else Notifier(address=""))
        self.run_key = cfg.service.run_key  # resolved against the store's missions in start()
        self.boot = datetime.now(UTC).strftime("%H%M%S") + f"{time.time_ns() % 1000:03d}"
        self._processor: Processor | None = processor
        self._source_factory = source_factory or camera_source
        self.current: Inspection | None = None
        self.last_text = "none yet"
        self.processed = 0
        self.idle = 0
        self.throttled = 0
        self._last_number = 0
        self._done: set[int] = set()  # tree numbers diagnosed in this run
        self._mission_seq: int | None = None
        self._need_gap = True
        # frames taken while the link was silent and no tree was open: they join the next tree opened
        self._unheard: collections.deque[tuple[str, float]] = collections.deque(maxlen=UNHEARD_MAX)
        self._closed_at = -math.inf  # capture-clock time the last tree was closed
        self._near_since: float | None = None  # since when a trunk is in range with no inspection open
        self._next_watchdog = 0.0
        self._next_status = 0.0
        self._status_count = 0
        self._switch: tuple[Reason, int | None, int | None] | None = None  # a new run to start: reason, id, items
        self._spray_wait: tuple[str, float] | None = None  # (tree, until): its spray job still runs

    # ------------------------------------------------------------------ start-up
    def start(self) -> None:
        from runtime.edges.link import CameraComponent, Link, Reporter, Telemetry
        from runtime.edges.link.missions import MissionWatcher
        from runtime.edges.link.params import ParamServer
        from runtime.edges.notify import watchdog_interval_s
        from runtime.edges.spray import Sprayer, SprayLedger
        from runtime.edges.store import SERVICE_STORE, Store

        cfg = self.cfg
        path = cfg.store.path or SERVICE_STORE
        self.store = Store.open(path)
        cfg = self._stored_params(cfg)
        self._resolve_run()
        self.trees = TreeLedger(self.store, self.run_key)
        self.ledger = SprayLedger(self.store, self.run_key)
        self.link = Link(cfg.link, self._io_stop)
        try:
            self.link.open()  # before any thread starts: a bad URL or key is the one error reported
        except LinkError as err:
            raise LinkError(f"{cfg.source_file}: {err}") from err
        self.telemetry = Telemetry(cfg.link.distance_max_age_s, cfg.link.pose_max_age_s)
        self.telemetry.attach(self.link)
        self.camera = CameraComponent(self.link, self.telemetry.mission_seq)
        self.reporter = Reporter(self.link)
        self.params = ParamServer(self.link, cfg, self.param_store, self.reporter.text, cfg.link.param_encoding)
        self.mission_watch = MissionWatcher(self.link, bool(cfg.service.run_key), self.reporter.text)
        self.sprayer = Sprayer(cfg.spray, self.link, self.ledger, self.reporter.text, self._io_stop,
                               cfg.link.autopilot_component_id,
                               view_now=self._spray_view)
        self.link.start()
        self.sprayer.start()
        self.source, self.processor = self._source_and_processor()
        self.evidence = self._evidence_writer()
        self.buffer = DropOldestQueue[Frame](cfg.service.buffer_frames)
        self.acquisition = AcquisitionThread(self.source, self.buffer, self._io_stop)
        self.acquisition.start()
        self.watchdog_s = watchdog_interval_s()
        while not self.acquisition.opened.wait(0.5):
            self._ping_watchdog(time.monotonic())
            if self.stop.is_set():
                return
        self._recover()
        self.link.set_active()  # heartbeats say MAV_STATE_BOOT until here: no mission starts against a booting service
        self.notifier.ready(f"up: run {self.run_key}, link {cfg.link.url}, {self.source.name}")
        log.info("service ready: run %s, store %s", self.run_key, path)

    def _stored_params(self, cfg: Config) -> Config:
        """The config with the parameters set over MAVLink before (table ``params``) laid over it."""
        from runtime.edges.link.params import ParamStore, apply_stored

        self.param_store = ParamStore(self.store)
        cfg, problems = apply_stored(cfg, self.param_store)
        for problem in problems:
            log.warning("%s", problem)
        self.cfg = cfg
        return cfg

    def _resolve_run(self) -> None:
        """The run key: fixed by ``service.run_key``; else the run in force in the store (a restart
        continues its mission); else a new one (reason ``boot``)."""
        from runtime.edges.missions import MissionLedger

        self.missions = MissionLedger(self.store)
        fixed = self.cfg.service.run_key
        mission = self.missions.fixed(fixed) if fixed else (self.missions.current() or self.missions.start("boot"))
        self.run_key = mission.run_key
        log.info("run %s (%s%s)", mission.run_key, mission.reason,
                 f", mission {mission.mission_id:08x}" if mission.mission_id is not None else "")

    def _source_and_processor(self) -> tuple[FrameSource, Processor]:
        """The frame source (the GigE camera unless a ``source_factory`` was given) and the real
        Pipeline from the config: the same trunk model, detector and calibration."""
        source = self._source_factory(self.cfg, self.telemetry, self._io_stop)
        if self._processor is None:
            from runtime.pipeline import Pipeline

            self._processor = Pipeline.from_config(self.cfg)
        return source, self._processor

    def _evidence_writer(self) -> EvidenceWriter:
        """Trunk crops and counted holes' patches beside the store; its one stop notice goes out as STATUSTEXT."""
        from runtime.edges.evidence import EvidenceWriter

        score = getattr(getattr(self.processor, "classifier", None), "min_hole_score", 0.0)
        return EvidenceWriter(self.cfg.evidence, self.store, score if isinstance(score, (int, float)) else 0.0,
                              report=lambda text: self.reporter.text(clip_statustext(text), "warning"))

    def _spray_view(self) -> SprayView:
        """What is in front of the nozzle now, for the spray thread's last check before ON."""
        from runtime.edges.spray import SprayView

        now = time.monotonic()
        return SprayView(self.telemetry.mission_seq(), self.telemetry.latest_distance(now), self.telemetry.at(now).pose)

    def _recover(self) -> None:
        self.sprayer.close_left_open()  # before READY: no valve stays open across an exit
        for tree_id in self.ledger.close_interrupted():
            self.reporter.text(clip_statustext(f"tree {tree_id} spray interrupted by restart"), "warning")
        for tree_id, number, text in self.trees.in_state("diagnosed"):
            if text is None:
                raise StoreError(f"service_trees: tree {tree_id} of run {self.run_key} is diagnosed without its report")
            self.reporter.text(text, "info")  # stored before the crash, never sent
            self.trees.set(tree_id, number, "reported")
        for tree_id, number, _ in self.trees.in_state("open"):
            self._open(number, 0.0, 0)
            self._mission_seq, self._need_gap = number, False
            resumed = len(self.current.results) if self.current is not None else 0
            log.info("tree %s: resuming with %d stored frames", tree_id, resumed)

    # ------------------------------------------------------------------ the loop
    def run(self) -> None:
        while not self.stop.is_set():
            self.step(0.2)

    def step(self, timeout_s: float) -> None:
        frame = self.buffer.pop_oldest(timeout_s)
        now = time.monotonic()
        self._ping_watchdog(now)
        self._status(now)
        self._missions_and_params(now)
        if self._switch is not None:  # a new mission starts once the last one's spray is done
            self.idle += frame is not None
            return
        self._apply_events(frame.capture_time_s if frame is not None else now - 0.5)
        if frame is None:
            return
        t = frame.capture_time_s
        snap = self.telemetry.at(t)
        insp = self._inspection_for(snap, t)
        if insp is None:
            self.idle += 1
            if self._link_silent(t):
                self._unheard.append((f"{self.boot}-{frame.frame_id}", t))
            return
        if t < insp.start_s:
            self.idle += 1  # captured before this tree's START (e.g. still in flight from the camera)
            return
        if t - insp.last_t < insp.interval_s:
            self.throttled += 1
            return
        frame = frame.replace(frame_id=f"{self.boot}-{frame.frame_id}", tree_id=insp.tree_id,
                              distance_m=snap.distance_m, distance_age_s=snap.distance_age_s, pose=snap.pose)
        result = self.processor.process(frame)
        self.store.record_frame(self.run_key, result)
        insp.results.append(result)
        insp.last_t = t
        self.processed += 1
        self.camera.image_captured(snap.pose, ok=True, url=f"barkscan://{self.run_key}/{frame.frame_id}")
        self.reporter.frame(result.n_holes, result.motion_smear_px)
        cap = insp.total or self.cfg.service.max_images_per_tree
        if cap and len(insp.results) >= cap:
            self._close()
        # evidence last: the result is stored and reported, the tree diagnosed; it never raises
        self.evidence.record(self.run_key, frame, result, len(insp.results) - 1, cap)

    def _inspection_for(self, snap: TelemetrySnapshot, t: float) -> Inspection | None:
        """The inspection a frame captured at ``t`` belongs to. Both tree markers watch the mission
        item and the LiDAR: when the item changes the old trunk may still be ahead, so a new tree
        starts only once the LiDAR has seen past it (a gap)."""
        mission = self.cfg.link.tree_marker == "mission"
        seq = snap.mission_seq
        if seq != self._mission_seq:
            self._mission_seq, self._need_gap, self._near_since = seq, True, None
            if mission and self.current is not None:
                self._close()
        near = snap.distance_m is not None and snap.distance_m <= self.cfg.service.mission_range_m
        if not near or self._need_gap:
            self._need_gap = self._need_gap and near
            self._near_since = None
            return None if mission else self.current  # between trees, or still the previous trunk
        if self.current is not None or seq is None or seq in self._done:
            return self.current
        if not mission:  # capture marker: START normally opens the tree; see _start_lost
            return self._start_lost(seq, t)
        self._open(seq, 0.0, 0)
        if self.current is not None:
            self.current.mission_seq = seq
        return self.current

    def _start_lost(self, seq: int, t: float) -> Inspection | None:
        """A trunk in range at mission item ``seq`` and no IMAGE_START_CAPTURE for it after
        ``START_GRACE_S`` (lost on the link): the tree is inspected by its mission item, as with
        ``tree_marker: mission``, and closed by its STOP, the next START or the next such tree.
        Frames before the grace are not counted; a START that arrives late joins the same tree."""
        if self._near_since is None:
            self._near_since = t
        if t - self._near_since < START_GRACE_S:
            return None
        log.warning("tree %d: trunk in range for %.1f s without IMAGE_START_CAPTURE; inspecting it by its "
                    "mission item", seq, t - self._near_since)
        self._open(seq, 0.0, 0)
        if self.current is not None:
            self.current.mission_seq = seq
            self.current.start_s = self._near_since
        return self.current

    def _apply_events(self, until_s: float) -> None:
        if self.cfg.link.tree_marker != "capture":
            return
        for ev in self.camera.events_until(until_s):
            if ev.kind == "start":
                number = self._tree_number(ev)
                if self.current is not None and self.current.number == number:
                    self.current.interval_s, self.current.total = ev.interval_s, ev.total_images
                    continue
                if self.current is not None:
                    self._close()
                self._open(number, ev.interval_s, ev.total_images)
                if self.current is not None:
                    self.current.start_s = ev.t_s
                    self.current.mission_seq = ev.mission_seq if ev.mission_seq is not None \
                        else self.telemetry.mission_seq()
            elif self.current is not None:
                self._close()

    def _tree_number(self, ev: CaptureEvent) -> int:
        """The mission item current at START; if MISSION_CURRENT has not arrived yet (just after a
        restart), the tree in hand; only without either, the next number."""
        for number in (ev.mission_seq, self.telemetry.mission_seq()):
            if number is not None:
                return number
        return self.current.number if self.current is not None else self._last_number + 1

    def _open(self, number: int, interval_s: float, total: int) -> None:
        tree_id = str(number)
        self._last_number = number
        state = self.trees.state(tree_id)
        if state in ("diagnosed", "reported"):
            log.info("tree %s already diagnosed in run %s; not inspecting again", tree_id, self.run_key)
            self._done.add(number)
            self.current = None
            return
        results = self.store.frames(tree_id, self.run_key) if state == "open" else []
        self.trees.set(tree_id, number, "open")
        self.current = Inspection(number, tree_id, interval_s, total, results)
        self._attach_unheard(self.current)

    # ------------------------------------------------------------------ missions and parameters
    def _missions_and_params(self, now: float) -> None:
        """Mission changes seen on the link, a new run once the last tree is closed and sprayed,
        and parameters set over MAVLink, applied between trees."""
        for event in self.mission_watch.poll():
            self._mission_event(event.kind, event.mission_id, event.items)
        if self._switch is not None:
            self._try_switch(now)
        if self.current is None and self._switch is None:
            self._apply_params()

    def _mission_event(self, kind: str, mission_id: int | None, items: int | None) -> None:
        row = self.missions.get(self.run_key)
        known, known_items = (row.mission_id, row.items) if row is not None else (None, None)
        if self.cfg.service.run_key:  # a fixed run key: the row only records what the autopilot flies
            if mission_id is not None and known is not None and mission_id != known:
                log.warning("mission %08x replaced %08x, but service.run_key fixes run %s: tree numbers carry over",
                            mission_id, known, self.run_key)
            self.missions.update(self.run_key, mission_id, items)
            return
        if kind == "operator":
            self._switch = ("operator", mission_id, items)
        elif mission_id is None:  # an autopilot without mission ids: only an accepted upload tells
            if kind == "upload":
                self._switch = ("upload", None, None)
            elif items is not None and known_items is None:
                self.missions.update(self.run_key, None, items)
        elif known is None and kind == "seen":  # the run learns its mission (the first MISSION_CURRENT)
            self.missions.update(self.run_key, mission_id, items)
        elif mission_id != known:
            self._switch = ("upload", mission_id, items)
        elif items is not None and items != known_items:
            self.missions.update(self.run_key, None, items)

    def _try_switch(self, now: float) -> None:
        """Close the tree in hand (it belongs to the mission that inspected it), wait for its
        spray job to end (its outcome is recorded under that run), then start the new run."""
        if self.current is not None:
            self._close()
        if self._spray_wait is not None:
            tree_id, until = self._spray_wait
            if tree_id not in self.sprayer.outcomes and now < until:
                return
            self._spray_wait = None
        assert self._switch is not None
        reason, mission_id, items = self._switch
        self._switch = None
        old = self.run_key
        mission = self.missions.start(reason, mission_id, items)
        self.run_key = mission.run_key
        self.trees = TreeLedger(self.store, self.run_key)
        self.ledger.run_key = self.run_key
        self._done.clear()
        self._last_number, self._mission_seq, self._need_gap, self._near_since = 0, None, True, None
        self._unheard.clear()
        text = f"new mission: run {self.run_key} ({reason})"
        self.reporter.text(clip_statustext(text), "info")
        log.info("run %s ended; %s", old, text)

    def _apply_params(self) -> None:
        """The config with the parameters set since the last tree, applied: thresholds, spray,
        images per tree and the evidence budget at once, a new detector (with its classifier fit)
        built first; if that fails the parameters go back (STATUSTEXT) and nothing changes."""
        new = self.params.take_changes()
        if new is None:
            return
        processor: Processor = self.processor
        try:
            processor = self._processor_for(new)
        except BarkscanError as err:
            log.error("parameters not applied: %s", err)
            self.params.revert(self.cfg, str(err).split(": ", 1)[-1])  # without the file's path
            return
        old, self.cfg = self.cfg, new
        self.processor = self._processor = processor
        self.sprayer.cfg = new.spray
        if new.evidence != old.evidence or new.holes.detector != old.holes.detector:  # its hole score cut too
            self.evidence = self._evidence_writer()
        log.info("parameters applied (detector %s, cm %g/%g, spray %s %gs, %d images per tree)",
                 new.holes.detector, new.classifier.cm_healthy, new.classifier.cm_infested,
                 "armed" if new.spray.armed else "disarmed", new.spray.pulse_s, new.service.max_images_per_tree)

    def _processor_for(self, new: Config) -> Processor:
        """The processor with ``new``'s classifier thresholds and detector (the Pipeline's own
        parts otherwise); a processor that is not a Pipeline cannot change them."""
        import dataclasses

        from runtime.pipeline import Pipeline, make_detector
        from runtime.stages.diagnosis import load_classifier

        p = self.processor
        if not isinstance(p, Pipeline):
            if new.holes != self.cfg.holes or new.classifier != self.cfg.classifier:
                raise ConfigError(f"the processor {type(p).__name__} takes no new detector or thresholds")
            return p
        name = new.holes.detector
        if name == p.detector_name:
            return dataclasses.replace(p, cfg=new)
        return dataclasses.replace(p, cfg=new, detector=make_detector(new, name), detector_name=name,
                                   classifier=load_classifier(new.classifier, name))

    def _link_silent(self, t: float) -> bool:
        """No autopilot heartbeat for ``LINK_SILENT_S`` at ``t``: the link is down."""
        last = self.link.last_autopilot_heartbeat_s
        return last is not None and t - last > LINK_SILENT_S

    def _attach_unheard(self, insp: Inspection) -> None:
        """Frames taken while the link was down, since the last tree closed, are this tree's once its
        identity is known (a late START, or its mission item): stored and counted as frames, unusable
        (the LiDAR distance comes over the same link, so there is no bark area for them)."""
        detector = str(getattr(self.processor, "detector_name", ""))
        late = [(fid, t) for fid, t in self._unheard if t >= self._closed_at]
        self._unheard.clear()
        for fid, t in late:
            result = FrameResult(frame_id=fid, tree_id=insp.tree_id, capture_time_s=t, usable=False,
                                 reason=UNHEARD_REASON, distance_m=None, trunk_width_px=0.0, trunk_height_px=0.0,
                                 area_m2=0.0, n_holes=0, hpa_per_m2=None, holes=Holes.empty(detector),
                                 detector=detector)
            self.store.record_frame(self.run_key, result)
            insp.results.append(result)
        if late:
            log.warning("tree %s: %d frames taken while the link was down joined it (unusable: no distance)",
                        insp.tree_id, len(late))

    def _close(self) -> None:
        from runtime.edges.link import diagnosis_text
        from runtime.edges.spray import SprayTarget

        insp, self.current = self.current, None
        if insp is None:
            return
        self._closed_at = time.monotonic()  # the capture clock: frames are stamped with time.monotonic()
        self._unheard.clear()
        diag = self.processor.diagnose(insp.tree_id, insp.results)
        self.store.record_diagnosis(diag, self.run_key)
        text = diagnosis_text(str(insp.number), diag)
        self.trees.set(insp.tree_id, insp.number, "diagnosed", text)
        self.reporter.diagnosis(str(insp.number), insp.number, diag)
        self.trees.set(insp.tree_id, insp.number, "reported")
        self._done.add(insp.number)
        self.last_text = text
        seen = [r.pose for r in insp.results if r.usable and r.pose is not None]
        target = SprayTarget(insp.tree_id, str(insp.number), insp.mission_seq, seen[-1] if seen else None)
        self.sprayer.outcomes.pop(insp.tree_id, None)  # tree ids repeat across missions
        outcome = self.sprayer.consider(target, diag, self.telemetry.latest_distance(time.monotonic()))
        if outcome == "queued":
            spray = self.cfg.spray
            self._spray_wait = (insp.tree_id, time.monotonic() + spray.pulse_s + 2.0
                                + 2 * (spray.retries + 1) * spray.ack_timeout_s)
        log.info("%s (%d frames; spray: %s)", text, len(insp.results), outcome)

    # ------------------------------------------------------------------ systemd
    def _ping_watchdog(self, now: float) -> None:
        if self.watchdog_s is not None and now >= self._next_watchdog:
            self.notifier.watchdog()
            self._next_watchdog = now + self.watchdog_s

    def _status(self, now: float) -> None:
        if now < self._next_status:
            return
        interval = self.cfg.service.status_interval_s
        fps = (self.processed - self._status_count) / interval if self._next_status else 0.0
        self._status_count = self.processed
        self._next_status = now + interval
        self.notifier.status(f"{fps:.1f} fps, {self.processed} frames, {self.buffer.dropped} dropped; "
                             f"last: {self.last_text}")

    def counters(self) -> dict[str, int | None]:
        """What was counted so far (None where that part never started): frames, drops, and every
        packet or value from outside that was rejected, per kind."""
        cam = getattr(getattr(self, "source", None), "counters", None)
        buffer = getattr(self, "buffer", None)
        link = getattr(self, "link", None)
        lc = link.counters if link is not None else None
        telemetry = getattr(self, "telemetry", None)
        camera = getattr(self, "camera", None)
        out: dict[str, int | None] = {
            "processed": self.processed, "idle": self.idle, "throttled": self.throttled,
            "buffer_dropped": buffer.dropped if buffer is not None else None,
            "camera_frames": getattr(cam, "frames", None), "camera_dropped": getattr(cam, "dropped", None)}
        for name in ("bad_data", "rejected_signature", "malformed", "handler_failed", "unsendable"):
            out[f"link_{name}"] = getattr(lc, name) if lc is not None else None
        out["camera_position_withheld"] = camera.position_withheld if camera is not None else None
        params = getattr(self, "params", None)
        out["params_refused"] = params.refused if params is not None else None
        out["params_unknown"] = params.unknown if params is not None else None
        if telemetry is not None:
            out.update({f"telemetry_rejected_{kind}": n for kind, n in telemetry.rejected.items()})
            out["telemetry_motion_withheld"] = telemetry.motion_withheld
        return out

    # ------------------------------------------------------------------ shutdown
    def shutdown(self) -> None:
        """After SIGTERM: the frame in hand is done; finish spray jobs, stop I/O, close the store.
        An open tree stays open in the ledger and resumes on the next start."""
        self._shutdown_step("notify stopping", self.notifier.stopping)
        if hasattr(self, "sprayer"):
            self._shutdown_step("spray", self.sprayer.finish)
        self._io_stop.set()
        acquisition = getattr(self, "acquisition", None)
        if acquisition is not None and acquisition.ident is not None:
            self._shutdown_step("acquisition", lambda: acquisition.join(5))
        if hasattr(self, "link"):
            self._shutdown_step("link", lambda: self.link.join(3))
        if hasattr(self, "store"):
            log.info("service stopped: %s", self.counters())
            self._shutdown_step("store", self.store.close)
        self._shutdown_step("notify close", self.notifier.close)

    @staticmethod
    def _shutdown_step(what: str, step: Callable[[], object]) -> None:
        """One step of a shutdown, which may follow a start that failed half-way: a step that fails
        is logged and the next one runs; it never replaces the error the service stops for."""
        try:
            step()
        except Exception:
            log.exception("shutdown: %s failed", what)
