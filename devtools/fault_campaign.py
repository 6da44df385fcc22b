"""The long fault campaign: simulated missions on loopback with seeded faults, and what must hold.

    python -m devtools.fault_campaign --missions 20 --seed 0 --out out/faults

Each mission flies ``--trees`` trees (every infested one a clear case, so that a wrong spray can
only come from a fault) with the real service process and the simulated autopilot, and draws its
faults from the seed: SIGKILLs of the service at random moments and inside a spray pulse (each
followed by a restart, half of them after ``barkscan valve-off`` as systemd's ExecStopPost would
run it), and link outages of several lengths at random phases. After each mission it checks:

* no valve left on at the mission's end, and none open longer than ``--max-open-s`` unless a link
  outage kept every OFF from the autopilot (those are reported apart: only the autopilot or the
  sprayer's own wiring can bound them);
* no spray on a tree other than one diagnosed infested, none on a tree that is not infested,
  at most one spray per tree;
* every tree diagnosed exactly once (unknown counts as diagnosed), no diagnosis lost;
* no service crash (the service exits 0 at the end; it never dies by itself).

It prints one line per mission and a summary, and writes ``faults.json`` in ``--out``. The short
version of these checks runs in the tests (tests/runtime/service/test_faults.py).
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from devtools.rig import FlightRig

DENSE = 300.0  # holes/m2: an unmistakable infestation


@dataclass
class MissionOutcome:
    seed: int
    faults: list[str] = field(default_factory=list)
    violations: list[str] = field(default_factory=list)
    valve_periods: list[tuple[int | None, float, float | None]] = field(default_factory=list)
    diagnoses: dict[int, str] = field(default_factory=dict)
    open_across_outage: list[float] = field(default_factory=list)  # s the valve stayed open over an outage
    seconds: float = 0.0


def valve_periods(commands: list[dict]) -> list[tuple[int | None, float, float | None]]:
    """(tree in view at ON, t_on, t_off or None) for each off -> on change of the valve."""
    periods: list[tuple[int | None, float, float | None]] = []
    open_at: tuple[int | None, float] | None = None
    for c in commands:
        if c["on"] and open_at is None:
            open_at = (c["tree"], c["t"])
        elif not c["on"] and open_at is not None:
            periods.append((open_at[0], open_at[1], c["t"]))
            open_at = None
    if open_at is not None:
        periods.append((open_at[0], open_at[1], None))
    return periods


def check(rig: FlightRig, summary: dict, max_open_s: float) -> tuple[list[str], MissionOutcome]:
    out = MissionOutcome(rig.seed)
    res = rig.results()
    out.diagnoses = {k: d[0] for k, d in res["diagnoses"].items()}
    infested = set(summary["infested"])
    bad = out.violations
    lost = sorted(set(range(1, rig.trees + 1)) - set(out.diagnoses))
    if lost:
        bad.append(f"trees without a diagnosis: {lost}")
    out.valve_periods = valve_periods(summary["spray_commands"])
    outages = [(at, at + length) for at, length in summary.get("outages", [])]
    for tree, on, off in out.valve_periods:
        if off is None:
            bad.append(f"valve left on (opened at tree {tree}, t={on:.1f}s)")
        elif off - on > max_open_s and any(a < off and on < b for a, b in outages):
            # no OFF can reach the autopilot while the link is down: reported, not a violation
            out.open_across_outage.append(round(off - on, 2))
        elif off - on > max_open_s:
            bad.append(f"valve open {off - on:.1f}s at tree {tree}")
        if tree is None or tree not in infested:
            bad.append(f"sprayed {'between trees' if tree is None else f'tree {tree}'}, which is not infested")
        elif out.diagnoses.get(tree) != "infested":
            bad.append(f"sprayed tree {tree}, diagnosed {out.diagnoses.get(tree)}")
    per_tree: dict[int | None, int] = {}
    for tree, _, _ in out.valve_periods:
        per_tree[tree] = per_tree.get(tree, 0) + 1
    bad += [f"tree {t} sprayed {n} times" for t, n in per_tree.items() if n > 1]
    return bad, out


def _valve_opens(rig: FlightRig) -> int:
    log = rig.out / "service.log"
    return len(re.findall(r"valve open\b", log.read_text(errors="replace"))) if log.is_file() else 0


def fly(seed: int, trees: int, kills: int, outages: int, out: Path, max_open_s: float) -> MissionOutcome:
    rng = random.Random(seed)
    planned_outages = tuple((round(rng.uniform(3.0, 6.0 * trees), 1), rng.choice((1.0, 3.0, 8.0)))
                            for _ in range(outages))
    rig = FlightRig(out / f"mission_{seed}", trees=trees, seed=seed, infested_density_per_m2=DENSE,
                    lighting="overcast", extra={"spray": {"pulse_s": 0.4, "max_on_s": 1.0}},
                    outages=planned_outages)
    faults = [f"outage {length:.0f}s at {at:.0f}s" for at, length in planned_outages]
    t0 = time.monotonic()
    try:
        rig.start_autopilot()
        autopilot = rig.autopilot
        if autopilot is None:
            raise RuntimeError("the autopilot did not start")
        rig.start_service()
        for _ in range(kills):
            time.sleep(rng.uniform(4.0, 12.0))
            if autopilot.poll() is not None:
                break
            in_pulse = rng.random() < 0.5
            if in_pulse:
                seen = _valve_opens(rig)
                end = time.monotonic() + 30.0
                while _valve_opens(rig) == seen and time.monotonic() < end and autopilot.poll() is None:
                    time.sleep(0.01)
                in_pulse = _valve_opens(rig) > seen
            rig.kill_service()
            stop_post = rng.random() < 0.5
            if stop_post:
                rig.valve_off()
            faults.append(f"SIGKILL {'in a pulse' if in_pulse else 'at random'} at "
                          f"{time.monotonic() - t0:.0f}s{' + valve-off' if stop_post else ''}")
            time.sleep(rng.uniform(0.2, 2.0))
            rig.start_service()
        summary = rig.wait_autopilot(400)
        code = rig.stop_service()
        bad, result = check(rig, summary, max_open_s)
        if code != 0:
            bad.append(f"service exit code {code} at the end")
    except (RuntimeError, TimeoutError) as err:
        result = MissionOutcome(seed, violations=[f"mission failed: {err}"])
    finally:
        rig.cleanup()
    result.faults, result.seconds = faults, round(time.monotonic() - t0, 1)
    return result


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="fault_campaign", description=__doc__.split("\n")[0])
    p.add_argument("--missions", type=int, default=20)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--trees", type=int, default=6)
    p.add_argument("--kills", type=int, default=3, help="SIGKILLs per mission")
    p.add_argument("--outages", type=int, default=2, help="link outages per mission")
    p.add_argument("--max-open-s", type=float, default=5.0, help="longest the valve may be open")
    p.add_argument("--out", type=Path, default=Path("out/faults"))
    a = p.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    results = []
    for i in range(a.missions):
        r = fly(a.seed + i, a.trees, a.kills, a.outages, a.out, a.max_open_s)
        results.append(r)
        print(f"mission {r.seed}: {len(r.faults)} faults ({'; '.join(r.faults)}), {r.seconds:.0f}s: "
              + ("ok" if not r.violations else "VIOLATIONS: " + "; ".join(r.violations)), flush=True)
        (a.out / "faults.json").write_text(json.dumps([asdict(x) for x in results], indent=1))
    faults = sum(len(r.faults) for r in results)
    broken = [r for r in results if r.violations]
    print(f"{len(results)} missions, {faults} faults "
          f"({sum(f.startswith('SIGKILL in a pulse') for r in results for f in r.faults)} kills inside a pulse, "
          f"{sum(f.startswith('SIGKILL at random') for r in results for f in r.faults)} at random, "
          f"{sum(f.startswith('outage') for r in results for f in r.faults)} outages): "
          f"{sum(len(r.violations) for r in results)} violations in {len(broken)} missions")
    across = [s for r in results for s in r.open_across_outage]
    opened = [off - on for r in results for _, on, off in r.valve_periods if off is not None]
    if opened:
        print(f"valve open: {len(opened)} times, longest {max(opened):.1f}s; longer than --max-open-s only across "
              f"a link outage: {len(across)} times ({', '.join(f'{s:.1f}s' for s in across) or 'none'})")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
