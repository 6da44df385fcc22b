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

Appearance families (``sim.families``, chosen by a ``FamilyMix``; the default is the classic
look above, byte for byte): bark ``plates`` (the classic), ``flakes``, ``furrowed``, ``smooth``
and ``scan`` (CC0 photo-scanned bark at its physical scale, ``sim/assets/bark/SOURCES.md``);
backgrounds ``forest`` (the classic), ``open_sky`` (backlit), ``bark_trunks`` (bark-textured
trunks behind, each at its own defocus), ``foliage_front`` (twigs and needles in front, out of
the mask) and ``photo`` (real CC0 outdoor panoramas: two drawn into training, two held out); the
five lightings; hole looks from a mix
(plain discs, rimmed pits, boring dust, pits in cracks, half-hidden; on dark and bright bark;
2-3.5 mm) with dark and bright hole-free bark spots as decoys; and a jittered camera (white
balance, gamma, exposure, noise, motion blur, vignetting, radial lens distortion with the
mask and labels warped alike, JPEG).

Holes and distractors belong to the tree (the same bark shows the same holes in every frame)
and so does the scale pattern; lichen, moss and colour patches are drawn per frame.

Not modelled (yet): lichen/moss/colour patches that stay put between frames; LiDAR noise (the
sidecar distance is exact); chromatic aberration; specular gloss beyond resin glints;
rain, wet bark, snow; trunk taper, bends and buttresses; the trunk's own cast shadow on the
ground scene; resin flow from attacked holes; Bayer crosstalk and hot pixels. At scales < 1
holes are drawn at their true (possibly sub-pixel) size, so the smallest may not stand out.
"""

from .camera import LIGHTINGS, CameraLook, SimCamera
from .campaign import write_campaign
from .datasets import write_hole_dataset, write_segmentation_dataset
from .families import BACKGROUND_FAMILIES, BARK_FAMILIES, FamilyMix, hard_negative_frames
from .marks import DISTRACTOR_KINDS
from .render import SimFrame, random_frame, render_frame
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree

__all__ = [
    "LIGHTINGS",
    "BARK_FAMILIES",
    "BACKGROUND_FAMILIES",
    "FamilyMix",
    "CameraLook",
    "hard_negative_frames",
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
