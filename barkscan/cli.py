"""The ``barkscan`` command: one entry point, subcommands registered from their own modules.

Each subcommand module exposes ``add_arguments(parser)`` and ``run(args) -> int`` and keeps
heavy imports (torch, onnx) inside ``run`` so that ``barkscan --help`` stays fast and the
onboard runtime never imports the training side. Errors derived from BarkscanError (and
argument errors) print one line on stderr and exit with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys

from runtime.errors import BarkscanError

# name -> (module, one-line help). Modules outside runtime/ are imported only when chosen.
COMMANDS: dict[str, tuple[str, str]] = {
    "sim": ("sim.cli", "generate synthetic trunk scenes: campaigns and training datasets"),
    "train": ("export.cli_train", "train a segmentation or hole model (needs the train extra)"),
    "export": ("export.cli_export", "export a trained checkpoint to ONNX with its contract"),
    "calib": ("calib.cli", "fit the tree classifier from labelled trees"),
    "diagnose": ("offline.diagnose", "diagnose every tree of a campaign folder, write a report"),
    "harvest": ("offline.harvest", "export the frames and holes the models were least sure about for labelling"),
    "report": ("offline.flight_report", "write the report of a flight store (barkscan serve): CSV, HTML, GeoJSON"),
    "demo": ("devtools.demo", "generate a small sim campaign and diagnose it with the shipped models"),
    "serve": ("runtime.service_cli", "run the onboard service (camera, MAVLink, spray)"),
    "valve-off": ("runtime.valve_cli", "close the paint valve (systemd ExecStopPost after every exit of serve)"),
    "inspect": ("runtime.inspect_cli", "show a model file's layout, metadata and what the runtime will do with it"),
    "fly-sim": ("devtools.fly_sim", "fly a simulated mission on loopback with the whole onboard loop"),
    "bench": ("bench.cli", "benchmark speed and memory per stage on 2 cores"),
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one clear line, not usage + traceback
        self.exit(2, f"{self.prog}: error: {message}\n")


def _load(name: str):
    module_name, _ = COMMANDS[name]
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        missing = err.name or "?"
        raise BarkscanError(
            f"subcommand {name!r} is not available: module {missing!r} is not installed"
            + (" (install the train extra: pip install -e '.[train]')" if missing in ("torch", "onnx") else "")
        ) from err


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    parser = _Parser(prog="barkscan", description="Bark-beetle infestation detection from a drone.")
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name, (_, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if only is None or only == name:
            _load(name).add_arguments(p)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    chosen = next((a for a in argv if a in COMMANDS), None)
    if chosen == "serve":
        from runtime.service_cli import stop_quietly_until_serving

        stop_quietly_until_serving()
    try:
        parser = build_parser(only=chosen or "__none__")
        args = parser.parse_args(argv)
        logging.basicConfig(
            level=logging.DEBUG if args.verbose else logging.INFO,
            format="%(asctime)s %(levelname)s %(name)s: %(message)s",
            stream=sys.stderr,
        )
        return int(_load(args.command).run(args) or 0)
    except BarkscanError as err:
        print(f"barkscan: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("barkscan: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
