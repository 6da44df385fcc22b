"""`barkscan train|export segmentation|holes ...`: dispatch to the model family's own CLI module.

Each family module provides ``add_<verb>_arguments(parser)`` and ``run_<verb>(args)`` and keeps
torch imports inside them, so building the parser stays cheap. A verb may also have subcommands
that are no family (``extra``: name -> (module, help), the module with ``add_arguments`` and ``run``),
e.g. ``barkscan export rebuild``.
"""

from __future__ import annotations

import importlib

FAMILIES = {
    "segmentation": "export.segmentation.cli",
    "holes": "export.yolo.cli",
}


def family_command(verb: str, extra: dict[str, tuple[str, str]] | None = None):
    """(add_arguments, run) for the ``verb`` subcommand ("train" or "export")."""
    extra = dict(extra or {})

    def add_arguments(parser) -> None:
        sub = parser.add_subparsers(dest="family", metavar="FAMILY", parser_class=type(parser))
        sub.required = True
        for name, module in FAMILIES.items():
            p = sub.add_parser(name, help=f"{verb} the {name} model")
            getattr(importlib.import_module(module), f"add_{verb}_arguments")(p)
        for name, (module, help_text) in extra.items():
            importlib.import_module(module).add_arguments(sub.add_parser(name, help=help_text, description=help_text))

    def run(args) -> int:
        if args.family in extra:
            return importlib.import_module(extra[args.family][0]).run(args)
        return getattr(importlib.import_module(FAMILIES[args.family]), f"run_{verb}")(args)

    return add_arguments, run
