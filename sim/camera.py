"""The simulated camera: FLIR Blackfly S BFS-PGE-51S5C with a 25 mm lens, mounted in portrait."""

from __future__ import annotations

from dataclasses import dataclass

LIGHTINGS: tuple[str, ...] = ("overcast", "direct_sun", "dappled", "underexposed", "overexposed")


def _even(value: float) -> int:
    """Nearest even integer >= 2 (a Bayer mosaic needs whole 2x2 cells)."""
    return max(2, 2 * round(value / 2))


@dataclass(frozen=True)
class SimCamera:
    """Pinhole intrinsics in pixels. 3.45 um pixels and f = 25 mm give fx = fy = 7246.4 px;
    portrait mounting makes the image 2048 px wide and 2448 px high (FOV ~16 x 19 deg)."""

    width_px: int = 2048
    height_px: int = 2448
    fx_px: float = 7246.4
    fy_px: float = 7246.4
    cx_px: float = 1024.0
    cy_px: float = 1224.0

    def __post_init__(self) -> None:
        if self.width_px < 2 or self.height_px < 2 or self.width_px % 2 or self.height_px % 2:
            raise ValueError(f"image size must be even and >= 2 (Bayer), got {self.width_px}x{self.height_px}")
        if not (self.fx_px > 0 and self.fy_px > 0):
            raise ValueError(f"focal lengths must be > 0, got fx={self.fx_px}, fy={self.fy_px}")

    def scaled(self, factor: float) -> "SimCamera":
        """The same camera with the image resized by ``factor`` (sizes rounded to even numbers;
        focal lengths and principal point follow the actual size ratio)."""
        if not factor > 0:
            raise ValueError(f"scale factor must be > 0, got {factor}")
        width, height = _even(self.width_px * factor), _even(self.height_px * factor)
        sx, sy = width / self.width_px, height / self.height_px
        return SimCamera(
            width_px=width,
            height_px=height,
            fx_px=self.fx_px * sx,
            fy_px=self.fy_px * sy,
            cx_px=self.cx_px * sx,
            cy_px=self.cy_px * sy,
        )

    def as_dict(self) -> dict[str, float]:
        return {
            "width_px": self.width_px,
            "height_px": self.height_px,
            "fx_px": self.fx_px,
            "fy_px": self.fy_px,
            "cx_px": self.cx_px,
            "cy_px": self.cy_px,
        }
