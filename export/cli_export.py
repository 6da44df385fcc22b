"""`barkscan export segmentation|holes ...` (see export/cli_family.py), and `barkscan export rebuild`
(export/rebuild.py): a trainable checkpoint from a shipped ONNX."""

from .cli_family import family_command

add_arguments, run = family_command(
    "export", extra={"rebuild": ("export.rebuild", "rebuild a trainable checkpoint from a shipped ONNX model")})
