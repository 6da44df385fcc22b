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


@dataclass(frozen=True)
class CameraLook:
    """How one exposure departs from the ideal Blackfly S pipeline. The default is today's camera
    exactly (renders are byte-identical with it); ``sim.families`` draws jittered ones.

    ``wb_gains``: linear (R, G, B) multipliers of a white balance that is off; ``gamma``: the tone
    curve is signal ** (1 / gamma) (2 = the camera's default); ``exposure_jitter``: multiplies the
    signal (auto exposure that misses a little); ``noise_gain``: multiplies the sensor noise;
    ``motion_blur_px``/``motion_blur_angle_rad``: length (full-resolution px) and image angle of a
    linear motion smear; ``vignetting``: lens falloff towards the corners (0.18: 1 on the axis,
    ~0.82 in the corners); ``lens_k1``: radial distortion, OpenCV's convention
    (x_d = x_u (1 + k1 r_u^2) in normalised coordinates; < 0 barrel, > 0 pincushion);
    ``jpeg_quality``: a JPEG round trip of the RGB image at this quality, or None.
    """

    wb_gains: tuple[float, float, float] = (1.0, 1.0, 1.0)
    gamma: float = 2.0
    exposure_jitter: float = 1.0
    noise_gain: float = 1.0
    motion_blur_px: float = 0.0
    motion_blur_angle_rad: float = 0.0
    vignetting: float = 0.18
    lens_k1: float = 0.0
    jpeg_quality: int | None = None

    def __post_init__(self) -> None:
        if len(self.wb_gains) != 3 or not all(0.2 <= g <= 5.0 for g in self.wb_gains):
            raise ValueError(f"wb_gains must be three gains within 0.2..5, got {self.wb_gains}")
        if not 1.0 <= self.gamma <= 3.5:
            raise ValueError(f"gamma must be within 1..3.5, got {self.gamma}")
        if not 0.05 <= self.exposure_jitter <= 10.0:
            raise ValueError(f"exposure_jitter must be within 0.05..10, got {self.exposure_jitter}")
        if not 0.0 <= self.noise_gain <= 10.0:
            raise ValueError(f"noise_gain must be within 0..10, got {self.noise_gain}")
        if not 0.0 <= self.motion_blur_px <= 64.0:
            raise ValueError(f"motion_blur_px must be within 0..64, got {self.motion_blur_px}")
        if not 0.0 <= self.vignetting <= 0.9:
            raise ValueError(f"vignetting must be within 0..0.9, got {self.vignetting}")
        if not -1.0 <= self.lens_k1 <= 1.0:
            raise ValueError(f"lens_k1 must be within -1..1, got {self.lens_k1}")
        if self.jpeg_quality is not None and not 1 <= self.jpeg_quality <= 100:
            raise ValueError(f"jpeg_quality must be within 1..100 or None, got {self.jpeg_quality}")

    def as_dict(self) -> dict:
        return {"wb_gains": list(self.wb_gains), "gamma": self.gamma, "exposure_jitter": self.exposure_jitter,
                "noise_gain": self.noise_gain, "motion_blur_px": self.motion_blur_px,
                "motion_blur_angle_rad": self.motion_blur_angle_rad, "vignetting": self.vignetting,
                "lens_k1": self.lens_k1, "jpeg_quality": self.jpeg_quality}


IDEAL_LOOK = CameraLook()
