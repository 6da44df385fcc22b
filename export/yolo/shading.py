"""Local shading gain: the hole model's first step, inside its graph, so every consumer of the ONNX
file (the runtime, an official-style caller, int8) sees the same input.

An entrance hole is a pit darker than the bark *around it*; how bright that bark is comes from the
exposure, the sun, a backlit sky, a shadow or dark bark plates, none of which says anything about the
hole. So each pixel is multiplied by ``target / (local mean luma + eps)``, the local mean a Gaussian
of ``sigma_px`` (a few hole diameters at the model's working size, so a hole barely moves the mean
under itself), the gain clamped to ``[gain_min, gain_max]`` (a flat black or white area is not blown
up without bound), the result clipped to [0, 1]. Colour ratios stay as they were.

Measured reason (issue 13): the hole models found 0-4 % of the holes on under-exposed and backlit
frames and 14 % where the local grey level is below 25, with the holes' own contrast to their
surroundings as large as on bright bark. The mean is a normalised convolution (the blur of the luma
over the blur of ones) so the frame's and tile's edges and the letterbox pad do not darken it.

Speed: the separable zero-padded blur is two products with banded (Toeplitz) matrices built from the
input's own size, ``K_H @ y @ K_W``, and the blur of ones is their row sums' outer product. Exported
as four ``Conv`` with a 1x49 kernel on one channel (im2col of 49 taps of a single channel) the gain
took 9.1 of the int8 P3 model's 29.6 ms of kernel time on a 320 px tile (ONNX Runtime profile, one
thread, quiet machine); as banded ``MatMul`` 4.6 ms, and the whole tile 25.5 -> 20.4 ms (interleaved,
320x288). The sums are the same products, only added in another order.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import torch
from torch import nn

LUMA = (0.299, 0.587, 0.114)  # ITU-R BT.601, as cv2's RGB2GRAY


@dataclass(frozen=True)
class ShadingGain:
    """Settings of :class:`LocalGain` (also the ``extra.input_gain`` of the ONNX contract)."""

    sigma_px: float = 8.0
    target: float = 0.35
    eps: float = 0.01  # about the sensor noise of a dark frame (2-3 of 255)
    gain_min: float = 0.5
    gain_max: float = 8.0

    def __post_init__(self) -> None:
        if not (0.5 <= self.sigma_px <= 64):
            raise ValueError(f"input gain sigma_px={self.sigma_px} must be within 0.5-64 px")
        if not (0 < self.target <= 1 and 0 < self.eps < 1):
            raise ValueError(f"input gain target={self.target} must be in (0, 1], eps={self.eps} in (0, 1)")
        if not (0 < self.gain_min <= 1 <= self.gain_max <= 64):
            raise ValueError(f"input gain range [{self.gain_min}, {self.gain_max}] must hold 1 and stay within (0, 64]")

    def as_dict(self) -> dict[str, float]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> ShadingGain:
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"input gain has unknown keys {sorted(unknown)}")
        return cls(**{k: float(v) for k, v in d.items()})


def _kernel(sigma: float) -> torch.Tensor:
    r = max(1, math.ceil(3.0 * sigma))
    t = torch.arange(-r, r + 1, dtype=torch.float32)
    k = torch.exp(-0.5 * (t / sigma) ** 2)
    return k / k.sum()


class LocalGain(nn.Module):
    """x [B, 3, H, W] in [0, 1] -> the same with the local shading divided out (see the module)."""

    luma: torch.Tensor

    def __init__(self, settings: ShadingGain):
        super().__init__()
        self.settings = settings
        k = _kernel(settings.sigma_px)
        self.radius = (k.numel() - 1) // 2
        self.norm = float(k[self.radius])  # the centre tap: 1 / the unnormalised kernel's sum
        # not in the state_dict: the weights of a model without the gain load into one with it
        self.register_buffer("luma", torch.tensor(LUMA, dtype=torch.float32).view(1, 3, 1, 1), persistent=False)

    def band(self, n: int) -> torch.Tensor:
        """[n, n] matrix B with B[i, j] = the kernel's tap at i - j within its radius, else 0: ``B @ v``
        is the zero-padded convolution of v with the (symmetric) kernel. Built from ``n``, the
        input's size, so an exported graph makes it for any tile; elementwise ops only (a gather
        of the taps exported slower than the exp). Under ONNX tracing ``n`` is the traced size."""
        i = torch.arange(n, device=self.luma.device, dtype=self.luma.dtype)
        d = i.view(-1, 1) - i.view(1, -1)
        s = self.settings.sigma_px
        w = torch.exp(d * d * (-0.5 / (s * s))) * self.norm
        return torch.where(d.abs() <= self.radius + 0.5, w, torch.zeros((), dtype=w.dtype))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        s = self.settings
        y = (x * self.luma).sum(1, keepdim=True)
        ky, kx = self.band(x.shape[-2]), self.band(x.shape[-1])
        blurred = torch.matmul(torch.matmul(ky, y), kx)  # [H, H] @ [B, 1, H, W] @ [W, W]
        ones = ky.sum(1).view(-1, 1) * kx.sum(0).view(1, -1)  # the blur of ones, separable
        gain = torch.clamp(s.target / (blurred / ones + s.eps), s.gain_min, s.gain_max)
        return torch.clamp(x * gain, 0.0, 1.0)
