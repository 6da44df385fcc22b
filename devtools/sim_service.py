"""``python -m devtools.sim_service --config FLIGHT.yml --world WORLD.yml``: the onboard service
with the simulated camera in place of the GigE camera (dev/test only; ``devtools.rig`` starts it).

Everything else is the real service: the same ``runtime.service_cli.serve`` loop, link, store,
spray and the real ``Pipeline`` of the onboard config.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from runtime.service_cli import stop_quietly_until_serving


def main(argv: list[str] | None = None) -> int:
    stop_quietly_until_serving()  # before the heavy imports below: a stop while loading exits 0
    import logging

    from devtools.sim_source import SimSource, load_world
    from runtime.config import load_config
    from runtime.errors import BarkscanError
    from runtime.service_cli import log_to_stdout, serve

    p = argparse.ArgumentParser(prog="sim_service", description=__doc__.split("\n")[0])
    p.add_argument("--config", required=True, type=Path, help="the onboard barkscan YAML config")
    p.add_argument("--world", required=True, type=Path, help="the simulated world (SimSourceConfig) as YAML")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO)
    log_to_stdout()
    try:
        cfg = load_config(args.config)
        world = load_world(args.world)
    except BarkscanError as err:
        print(f"sim_service: error: {err}", file=sys.stderr)
        return 2
    return serve(cfg, source_factory=lambda _cfg, telemetry, stop: SimSource(world, telemetry, stop))


if __name__ == "__main__":
    sys.exit(main())
