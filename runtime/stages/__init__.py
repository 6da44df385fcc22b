"""The pipeline's stages, in the order a frame meets them: ``debayer`` -> ``segmentation`` (the
trunk) -> ``quality`` (the gates) -> ``holes`` (MSER, YOLOv7, their fusion) -> ``area`` (bark area,
holes per area) -> ``tree`` (a tree's frames pooled) -> ``diagnosis`` (the classifier's verdict).

Each stage is a pure function, or a callable configured at construction, from one record to the
next (``runtime.records``); none of them does I/O beyond loading its model at start-up."""
