"""``barkscan valve-off --config FILE``: close the paint valve, whatever the service left behind.

systemd runs it as ``ExecStopPost`` after every exit of ``barkscan serve`` (a clean stop, a crash,
SIGKILL, the watchdog): it opens the service's store and link, sends OFF (with ACK and retries)
if the spray ledger has any valve that may be open, or always with ``--always``, records the
result, and exits 0 when the valve is known closed (or was never opened), 1 when OFF went
unacknowledged.
"""

from __future__ import annotations

import argparse
import logging
import threading
import time
from pathlib import Path

log = logging.getLogger(__name__)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--config", required=True, type=Path, help="the barkscan YAML config of the service")
    parser.add_argument("--always", action="store_true", help="send OFF even if the ledger says the valve is closed")
    parser.add_argument("--wait", type=float, default=1.0, metavar="S",
                        help="seconds to let the link come up before the first OFF (default 1)")


def run(args: argparse.Namespace) -> int:
    from runtime.config import load_config
    from runtime.edges.link import Link, Reporter
    from runtime.edges.link.report import clip_statustext
    from runtime.edges.spray import CommandSender, actuator_params
    from runtime.edges.store import SERVICE_STORE, Store
    from runtime.edges.valve import ValveLedger, close_left_open

    cfg = load_config(args.config)
    store = Store.open(cfg.store.path or SERVICE_STORE)
    stop = threading.Event()
    link = Link(cfg.link, stop)
    try:
        ledger = ValveLedger(store)
        link.start()
        link.set_active()
        time.sleep(max(0.0, args.wait))
        sender = CommandSender(link, cfg.link.autopilot_component_id, threading.Event())
        reporter = Reporter(link)

        def off() -> str:
            cmd, params = actuator_params(cfg.spray, False)
            return sender.send(cmd, params, cfg.spray.ack_timeout_s, cfg.spray.retries)[0]

        done = close_left_open(ledger, off, lambda text, sev: reporter.text(clip_statustext(text), sev))
        if done:
            outcome = done[0][2]
        elif args.always:
            outcome = off()
        else:
            print("valve-off: no valve was left open")
            return 0
        print(f"valve-off: OFF {outcome}")
        time.sleep(0.2)  # let the report go out
        return 0 if outcome == "accepted" else 1
    finally:
        stop.set()
        link.join(3)
        link.close()
        store.close()
