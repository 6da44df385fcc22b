"""``barkscan serve --config FILE``: the onboard service, as systemd runs it (Type=notify).

Logs go to stdout (journald adds the timestamps and the unit name). SIGTERM or SIGINT finish the
frame in hand, let a running spray pulse finish, stop camera and link, and close the store.
"""

from __future__ import annotations

import argparse
import faulthandler
import logging
import signal
import sys
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from runtime.config import Config
    from runtime.service import SourceFactory


def stop_quietly_until_serving() -> None:
    """A SIGTERM while the service is still importing and loading (before ``serve`` installs its
    own handler, which finishes the frame in hand) ends the process with status 0, not by the
    signal: nothing has started that would need a shutdown."""
    signal.signal(signal.SIGTERM, lambda _signum, _frame: sys.exit(0))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--config", required=True, type=Path, help="the barkscan YAML config")


def log_to_stdout() -> None:
    root = logging.getLogger()
    level = root.level
    for h in list(root.handlers):
        root.removeHandler(h)
    handler = logging.StreamHandler(sys.stdout)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root.addHandler(handler)
    root.setLevel(level)


def run(args: argparse.Namespace) -> int:
    from .config import load_config

    log_to_stdout()
    return serve(load_config(args.config))


def serve(cfg: Config, source_factory: SourceFactory | None = None) -> int:
    """Run the service until SIGTERM/SIGINT; ``source_factory`` as for ``Service`` (None: the camera)."""
    from .service import Service

    faulthandler.register(signal.SIGUSR1)  # `kill -USR1 PID` prints every thread's stack to the log
    service = Service(cfg, source_factory=source_factory)

    def on_signal(signum: int, _frame: FrameType | None) -> None:
        logging.getLogger(__name__).info("signal %d: stopping after the frame in hand", signum)
        service.stop.set()

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    try:
        service.start()
        service.run()
    finally:
        service.shutdown()
    return 0
