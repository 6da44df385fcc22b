"""``barkscan fly-sim``: the whole onboard loop on loopback, with a simulated autopilot.

Three parties, as on the drone: the simulated autopilot (its own process, pymavlink), the onboard
service (its own process, sim frames instead of the camera) and a ground station (this process)
printing what QGroundControl would show. The autopilot routes the companion's messages to the
ground station. At the end: a per-tree table (truth, diagnosis, spray) and ``report.json`` in
``--out``. The processes are started by ``devtools.rig.FlightRig``.
"""

from __future__ import annotations

import argparse
import json
import logging
import shutil
import threading
import time
from pathlib import Path

from devtools.ground_station import GroundStation
from devtools.rig import FlightRig
from devtools.sim_source import SimSource, load_world
from runtime.config import load_config
from runtime.errors import BarkscanError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--trees", type=int, default=6, help="trees along the flight line")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--images", type=int, default=3,
                        help="images per tree (a hover yields one frame per frame time: docs/frames-per-hover.md)")
    parser.add_argument("--hold", type=float, default=20.0,
                        help="max s the drone hovers at a tree for its images (default 20, a ceiling: 3 images of "
                             "the default path at the sim's 1.5 m take about 0.5 s of processing on 2 cores since "
                             "2026-12-25, 2.4-4.5 s before; docs/frames-per-hover.md)")
    parser.add_argument("--out", type=Path, default=Path("out/flight"))
    parser.add_argument("--lighting", default="drawn",
                        choices=("drawn", "overcast", "direct_sun", "dappled", "underexposed", "overexposed"),
                        help="sim light: drawn per frame with the simulator's weights (default), or one for all")
    parser.add_argument("--density", type=float, default=None, metavar="HOLES_PER_M2",
                        help="pin every infested tree's hole density (default: the simulator's 15-400/m2 draw)")
    parser.add_argument("--signing", action="store_true", help="sign the link with a fresh key")
    parser.add_argument("--garbage", action="store_true", help="the autopilot also sends garbage")
    parser.add_argument("--classifier", type=Path, default=None, metavar="FILE",
                        help="classifier calibration (default: the shipped calib/classifier.yaml)")
    parser.add_argument("--timeout", type=float, default=300.0)


def run(args: argparse.Namespace) -> int:
    cfg = load_config(None)
    calibration = args.classifier or cfg.classifier.calibration
    for what, path in (("trunk model", cfg.segmentation.model), ("classifier calibration", calibration)):
        if not Path(path).is_file():
            raise BarkscanError(f"fly-sim: no {what} at {path} (the service runs the real pipeline)")
    out = args.out
    for name in ("barkscan.sqlite", "barkscan.sqlite-wal", "barkscan.sqlite-shm", "service.log", "autopilot.log"):
        (out / name).unlink(missing_ok=True)
    shutil.rmtree(out / "evidence", ignore_errors=True)  # the evidence of the store just removed
    rig = FlightRig(out, args.trees, args.seed, args.images, args.signing, args.garbage, hold_s=args.hold,
                    lighting=args.lighting, infested_density_per_m2=args.density, classifier=args.classifier)
    gcs = GroundStation(f"udpin:127.0.0.1:{rig.gcs_port}", rig.key)
    gcs.start()
    print(f"fly-sim: {args.trees} trees, autopilot on udp {rig.companion_port}, ground station on udp {rig.gcs_port}; "
          f"logs in {out}")
    t0 = time.monotonic()
    try:
        rig.start_autopilot()
        rig.start_service()
        summary = rig.wait_autopilot(args.timeout)
        rig.stop_service()
    except (RuntimeError, TimeoutError) as err:
        raise BarkscanError(f"fly-sim: {err} (logs in {out})") from err
    finally:
        rig.cleanup()
        gcs.close()
    res = rig.results()
    infested = set(summary["infested"])
    sprayed_on: dict[int | None, int] = {}  # tree number (None: no tree in view) -> on-commands
    for c in summary["spray_commands"]:
        if c["on"] and c["confirmation"] == 0:
            sprayed_on[c["tree"]] = sprayed_on.get(c["tree"], 0) + 1
    print(f"\nflight done in {time.monotonic() - t0:.0f} s: {res['frames']} frames stored, "
          f"{gcs.images} CAMERA_IMAGE_CAPTURED seen by the ground station")
    logging.getLogger("devtools.sim_source").setLevel(logging.WARNING)  # the service logged its trees already
    sim = SimSource(load_world(rig.world), None, threading.Event())  # the trees the service saw
    print(f"{'tree':>4} {'truth':9} {'holes/m2':>8} {'diagnosis':9} {'cm':>5} {'img':>3}  spray")
    rows = []
    for k in range(1, args.trees + 1):
        state, cm, images, _ = res["diagnoses"].get(k, ("-", float("nan"), 0, 0))
        truth = "infested" if k in infested else "healthy"
        density = sim.tree_spec(k).density_per_m2
        spray = res["sprays"].get(k, "-")
        print(f"{k:>4} {truth:9} {density:8.0f} {state:9} {cm:5.2f} {images:>3}  {spray} "
              f"({sprayed_on.get(k, 0)} on-commands)")
        rows.append({"tree": k, "truth": truth, "density_per_m2": density, "state": state, "cm": cm,
                     "images": images, "spray": spray, "spray_on_commands": sprayed_on.get(k, 0)})
    (out / "report.json").write_text(json.dumps({"trees": rows, "frames": res["frames"],
                                                 "gcs_texts": [t for _, t in gcs.texts]}, indent=1))
    right = sum(r["state"] == r["truth"] for r in rows)
    unknown = sum(r["state"] == "unknown" for r in rows)
    wrong = len(rows) - right - unknown
    sprays_ok = all((r["spray_on_commands"] == 1) == (r["state"] == "infested") for r in rows)
    print(f"{right} of {len(rows)} trees diagnosed as the truth, {unknown} unknown (never sprayed), {wrong} wrong; "
          + ("every infested verdict sprayed once, no other tree" if sprays_ok
             else "spray commands differ (see above)"))
    print(f"the flight's report: barkscan report {out / 'barkscan.sqlite'} --out {out / 'report'}")
    return 0
