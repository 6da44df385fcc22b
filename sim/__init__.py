"""Synthetic spruce-trunk scenes with exact ground truth (numpy + OpenCV + SciPy only).

``render_frame(tree, frame)`` draws one BayerRG8/RGB frame of a Norway spruce trunk with its
mask and entrance holes; the writers lay out campaigns (per-tree folders + sidecar, truth kept
apart), a COCO trunk-segmentation dataset and a YOLO hole dataset.
"""

from .camera import LIGHTINGS, SimCamera
from .marks import DISTRACTOR_KINDS
from .render import SimFrame, random_frame, render_frame
from .specs import FrameSpec, TreeSpec, sample_frame, sample_tree
from .campaign import write_campaign
from .datasets import write_hole_dataset, write_segmentation_dataset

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
