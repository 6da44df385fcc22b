"""MSER hole detector (thesis ch. 4). PLACEHOLDER: owned by the MSER work."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MserConfig:
    clahe_clip_limit: float = 0.8
    clahe_tile: int = 8
