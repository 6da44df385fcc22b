"""``barkscan demo --out DIR``: render a small simulated campaign (6 trees x 4 frames, fixed seed,
both states, direct sunlight included) and diagnose it with the shipped models, as
``barkscan diagnose DIR/campaign --out DIR/report`` would, then compare with the simulator's truth.

A development / demonstration command: it imports the simulator inside ``run`` (the onboard
runtime never imports ``sim``). The campaign is rendered once and reused while its seed and size
match; the diagnosis resumes from DIR/report/barkscan.sqlite.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

DEMO_SEED = 2026


def add_arguments(p) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="where the campaign and the report go")
    p.add_argument("--trees", type=int, default=6, help="trees in the campaign (default 6)")
    p.add_argument("--frames", type=int, default=4, help="frames per tree (default 4)")
    p.add_argument("--seed", type=int, default=DEMO_SEED, help=f"simulator seed (default {DEMO_SEED})")
    p.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded default)")
    p.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")


def _render(campaign: Path, trees: int, frames: int, seed: int) -> bool:
    meta = campaign / "campaign.json"
    if meta.is_file():
        try:
            m = json.loads(meta.read_text())
            if m.get("seed") == seed and len(m.get("trees", [])) == trees and \
                    all(len(list((campaign / t).glob("*.png"))) == frames for t in m["trees"]):
                return False
        except (OSError, ValueError):
            pass
    from sim import write_campaign  # dev/demo only: never imported by the onboard runtime

    write_campaign(campaign, trees=trees, frames=frames, seed=seed, infested_fraction=0.5)
    return True


def run(args) -> int:
    from offline.diagnose import run as diagnose

    out = Path(args.out)
    campaign, report = out / "campaign", out / "report"
    t0 = time.monotonic()
    rendered = _render(campaign, args.trees, args.frames, args.seed)
    t1 = time.monotonic()
    print(f"campaign {campaign}: {args.trees} trees x {args.frames} frames, seed {args.seed} "
          f"({'rendered' if rendered else 'reused'} in {t1 - t0:.1f} s)\n")
    rc = diagnose(argparse.Namespace(campaign=str(campaign), out=str(report), config=args.config,
                                     detector=args.detector, store=None, fresh=False, progress="auto"))
    t2 = time.monotonic()
    truth = json.loads((campaign / "truth" / "trees.json").read_text())["trees"]
    import csv

    with open(report / "trees.csv", newline="") as fh:
        got = {r["tree_id"]: r for r in csv.DictReader(fh)}
    print("\nsim truth (the diagnosis never reads it):")
    right = 0
    for t in truth:
        g = got.get(t["tree_id"], {})
        ok = g.get("state") == t["state"]
        right += ok
        verdict = "ok" if ok else ("undecided" if g.get("state") == "unknown" else "WRONG")
        lights = ",".join(sorted(set(t.get("lighting", []))))
        print(f"  {t['tree_id']}: {t['state']:<8} ({t['density_per_m2']:6.1f} holes/m2, {lights:<24}) "
              f"-> {g.get('state', '?'):<8} CM {float(g.get('confidence', 'nan')):.3f} {verdict}")
    print(f"\n{right}/{len(truth)} trees right; diagnosis {t2 - t1:.1f} s, total {t2 - t0:.1f} s; "
          f"report: {report / 'report.html'}")
    return rc
