"""Lens and encoder effects of a jittered camera look: radial distortion and the JPEG round trip.

Distortion follows OpenCV's radial model (``cv2.undistortPoints`` with distCoeffs (k1, 0, 0, 0)
inverts it): a point at normalised undistorted position p_u = ((x - cx) / fx, (y - cy) / fy)
is seen at p_d = p_u (1 + k1 |p_u|^2). The image is warped per Bayer plane (colours never mix)
by sampling, for each output pixel, the undistorted position it shows; the trunk mask takes the
same warp and the marks (holes, distractors) the forward model, so truth stays exact. Where a
barrel lens would show more than the rendered field (the corners), the edge of the field is
repeated, in the image and in the mask alike.
"""

from __future__ import annotations

import dataclasses
import math

import cv2
import numpy as np

from .camera import SimCamera
from .marks import Marks
from .sensor import to_mosaic_u8


def _inverse_series(k1: float, terms: int) -> list[float]:
    """Coefficients c_n of r_u / r_d = sum c_n (k1 r_d^2)^n, the series inversion of
    r_d = r_u (1 + k1 r_u^2): c_n = (-1)^n C(3n, n) / (2n + 1) (converges for |k1| r_d^2 < 4/27)."""
    return [(-1) ** n * math.comb(3 * n, n) / (2 * n + 1) * k1**n for n in range(terms)]


def source_maps(cam: SimCamera, k1: float) -> tuple[np.ndarray, np.ndarray]:
    """Full-resolution float32 maps: the undistorted pixel each distorted pixel shows (the radial
    factor from the series inversion, truncated where its next term is below 1e-4 px)."""
    W, H = cam.width_px, cam.height_px
    xn = ((np.arange(W, dtype=np.float64) - cam.cx_px) / cam.fx_px).astype(np.float32)[None, :]
    yn = ((np.arange(H, dtype=np.float64) - cam.cy_px) / cam.fy_px).astype(np.float32)[:, None]
    q = xn * xn + yn * yn
    if float(abs(k1) * q.max()) >= 4.0 / 27.0 * 0.5:
        raise ValueError(f"lens_k1 {k1} is too strong for this field of view (|k1| r^2 must stay below 0.074)")
    q_max = float(q.max())
    r_max_px = math.sqrt(q_max) * max(cam.fx_px, cam.fy_px)
    terms = 2  # as many as keep the truncation below 1e-4 px at the corners
    while terms < 12 and abs(_inverse_series(k1, terms + 1)[-1]) * q_max**terms * r_max_px > 1e-4:
        terms += 1
    coef = _inverse_series(k1, terms)
    s = np.full_like(q, np.float32(coef[-1]))
    for c in coef[-2::-1]:  # Horner in k1 q: s = c0 + q (c1 + q (c2 + ...))
        s *= q
        s += np.float32(c)
    mx = s * (xn * np.float32(cam.fx_px))
    mx += np.float32(cam.cx_px)
    s *= yn * np.float32(cam.fy_px)
    s += np.float32(cam.cy_px)
    return mx, s


def distort(mosaic: np.ndarray, mask: np.ndarray, cam: SimCamera, k1: float) -> tuple[np.ndarray, np.ndarray]:
    """The float32 RGGB mosaic as the distorting lens forms it (each Bayer plane warped, colours
    never mix) and the boolean trunk mask under the same warp (each pixel takes the mask at the
    nearest pixel to its source)."""
    mx, my = source_maps(cam, k1)
    out = np.empty_like(mosaic)
    for dy in (0, 1):
        for dx in (0, 1):
            px = (mx[dy::2, dx::2] - dx) * 0.5
            py = (my[dy::2, dx::2] - dy) * 0.5
            plane = np.ascontiguousarray(mosaic[dy::2, dx::2])
            out[dy::2, dx::2] = cv2.remap(plane, px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    m1, _ = cv2.convertMaps(mx, my, cv2.CV_16SC2)
    bent = cv2.remap(np.ascontiguousarray(mask).view(np.uint8), m1, None, cv2.INTER_NEAREST,
                     borderMode=cv2.BORDER_REPLICATE)
    return out, bent.view(bool)


def distort_points(x: np.ndarray, y: np.ndarray, cam: SimCamera,
                   k1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Forward model: distorted pixel positions of undistorted ones, and the local linear
    magnification (radial and tangential mean) at each."""
    xn = (np.asarray(x, np.float64) - cam.cx_px) / cam.fx_px
    yn = (np.asarray(y, np.float64) - cam.cy_px) / cam.fy_px
    r2 = xn * xn + yn * yn
    f = 1.0 + k1 * r2
    return cam.cx_px + xn * f * cam.fx_px, cam.cy_px + yn * f * cam.fy_px, 1.0 + 2.0 * k1 * r2


def distort_marks(marks: Marks, cam: SimCamera, k1: float) -> Marks:
    x, y, mag = distort_points(marks.x, marks.y, cam, k1)
    return dataclasses.replace(marks, x=x, y=y, r_px=marks.r_px * mag)


def jpeg_mosaic(rgb: np.ndarray, quality: int) -> np.ndarray:
    """A JPEG round trip of ``rgb`` at ``quality``, sampled back to the RGGB mosaic."""
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise RuntimeError("JPEG encoding failed")
    back = cv2.imdecode(buf, cv2.IMREAD_COLOR)
    if back is None:
        raise RuntimeError("JPEG decoding failed")
    return to_mosaic_u8(cv2.cvtColor(back, cv2.COLOR_BGR2RGB))
