"""`barkscan export segmentation|holes ...`: dispatch to the model family's own CLI module."""

from __future__ import annotations

import importlib

FAMILIES = {
    "segmentation": "export.segmentation.cli",
    "holes": "export.yolo.cli",
}


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="family", metavar="FAMILY", parser_class=type(parser))
    sub.required = True
    for name, module in FAMILIES.items():
        p = sub.add_parser(name, help=f"export the {name} model")
        importlib.import_module(module).add_export_arguments(p)


def run(args) -> int:
    return importlib.import_module(FAMILIES[args.family]).run_export(args)
