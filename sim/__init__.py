"""Synthetic spruce-trunk scenes with exact ground truth (numpy + OpenCV + SciPy only).

``render_frame(tree, frame)`` draws one frame of a Norway spruce trunk as the Blackfly S sends
it (BayerRG8 mosaic; ``rgb`` is OpenCV's debayering of it) with its trunk mask, entrance holes
and distractors; the writers lay out campaigns (per-tree folders + sidecar, truth kept apart),
a COCO trunk-segmentation dataset and a YOLO hole dataset. ``python -m sim.contact_sheet``
draws docs/contact_sheet.png, ``python -m sim.timing`` measures seconds per 5 MP frame.

Modelled: a slightly tilted, leaning, off-centre cylinder (0.2-0.6 m, 1-4 m away) under a
pinhole camera; procedural bark (overlapping scales with lifted, shadow-casting lower edges,
cracks, colour and hue variation, micro-texture close up, lichen, moss near the ground);
holes of 2-3 mm sized by depth and fx, foreshortened on the flanks, clustered, some with
boring dust, some part-hidden under a scale; knots, resin drops (bright and dark), black
lichen fruit bodies and crack shadows on every tree; five lightings (overcast, direct sun
with shadow bands and relief shadows, dappled canopy light, under- and over-exposure);
out-of-focus forest with sky gaps; vignetting, per-channel defocus, shot/read noise,
gamma and 8-bit quantisation.

Holes and distractors belong to the tree (the same bark shows the same holes in every frame)
and so does the scale pattern; lichen, moss and colour patches are drawn per frame.

Not modelled (yet): lichen/moss/colour patches that stay put between frames; LiDAR noise (the
sidecar distance is exact); branches, twigs or needles in front of the trunk;
motion blur; lens distortion and chromatic aberration; specular gloss beyond resin glints;
rain, wet bark, snow; trunk taper, bends and buttresses; the trunk's own cast shadow on the
ground scene; resin flow from attacked holes; Bayer crosstalk and hot pixels. At scales < 1
holes are drawn at their true (possibly sub-pixel) size, so the smallest may not stand out.
"""

from .camera import LIGHTINGS, SimCamera
from .campaign import write_campaign
from .datasets import write_hole_dataset, write_segmentation_dataset
from .marks import DISTRACTOR_KINDS
from .render import SimFrame, random_frame, render_frame
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree

__all__ = [
    "LIGHTINGS",
    "DISTRACTOR_KINDS",
    "SimCamera",
    "TreeSpec",
    "FrameSpec",
    "SimFrame",
    "sample_tree",
    "sample_frame",
    "render_frame",
    "random_frame",
    "write_campaign",
    "write_segmentation_dataset",
    "write_hole_dataset",
]
