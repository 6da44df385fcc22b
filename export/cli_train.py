"""`barkscan train segmentation|holes ...` (see export/cli_family.py)."""

from .cli_family import family_command

add_arguments, run = family_command("train")
