"""Debayer stage: a raw Bayer (or Mono8) Frame becomes an RGB8 Frame; RGB8 passes through.

GenICam pixel-format names give the colour of the top-left 2x2 cell in reading order (BayerRG8 =
R G / G B). OpenCV's legacy ``COLOR_Bayer*2RGB`` names are shifted by one pixel, so the mapping
uses the unambiguous four-letter aliases (``COLOR_BayerRGGB2RGB`` for BayerRG8, verified against
OpenCV 5.1, docs/interop.md section 3).
"""

from __future__ import annotations

import cv2
import numpy as np

from runtime.errors import FrameError
from runtime.records import Frame

BAYER_TO_RGB: dict[str, int] = {
    "BayerRG8": cv2.COLOR_BayerRGGB2RGB,
    "BayerGR8": cv2.COLOR_BayerGRBG2RGB,
    "BayerGB8": cv2.COLOR_BayerGBRG2RGB,
    "BayerBG8": cv2.COLOR_BayerBGGR2RGB,
}

# Which channel (0=R, 1=G, 2=B) sits at (row % 2, col % 2) for each pattern; used to mosaic RGB.
BAYER_LAYOUT: dict[str, tuple[tuple[int, int], tuple[int, int]]] = {
    "BayerRG8": ((0, 1), (1, 2)),
    "BayerGR8": ((1, 0), (2, 1)),
    "BayerGB8": ((1, 2), (0, 1)),
    "BayerBG8": ((2, 1), (1, 0)),
}


def to_rgb(pixels: np.ndarray, pixel_format: str) -> np.ndarray:
    """HxWx3 uint8 RGB from ``pixels`` in ``pixel_format``."""
    if pixel_format == "RGB8":
        return pixels
    if pixel_format == "Mono8":
        return cv2.cvtColor(pixels, cv2.COLOR_GRAY2RGB)
    code = BAYER_TO_RGB.get(pixel_format)
    if code is None:
        raise FrameError(f"pixel format {pixel_format!r} cannot be debayered")
    if pixels.shape[0] < 2 or pixels.shape[1] < 2:
        raise FrameError(f"a {pixel_format} image must be at least 2x2, got {pixels.shape[1]}x{pixels.shape[0]}")
    return cv2.cvtColor(np.ascontiguousarray(pixels), code)


def debayer(frame: Frame) -> Frame:
    """The stage: Frame in any supported pixel format -> RGB8 Frame (same provenance)."""
    if frame.pixel_format == "RGB8":
        return frame
    return frame.replace(pixels=to_rgb(frame.pixels, frame.pixel_format), pixel_format="RGB8")


def mosaic(rgb: np.ndarray, pixel_format: str) -> np.ndarray:
    """The inverse, for tests and the simulator's conventions: sample RGB into a Bayer mosaic."""
    layout = BAYER_LAYOUT[pixel_format]
    out = np.empty(rgb.shape[:2], np.uint8)
    for dy in (0, 1):
        for dx in (0, 1):
            out[dy::2, dx::2] = rgb[dy::2, dx::2, layout[dy][dx]]
    return out
