"""Small charts drawn with OpenCV (matplotlib is not a runtime dependency): the classifier
calibration plot (thesis Fig. 5.1: hpa histograms of healthy and infested trees with the
fitted densities) and a reliability diagram. Charts are BGR uint8 images; ``png_bytes`` encodes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

GREEN = (60, 160, 40)
RED = (40, 40, 200)
BLUE = (180, 110, 30)
GREY = (150, 150, 150)
BLACK = (20, 20, 20)
FONT = cv2.FONT_HERSHEY_SIMPLEX


@dataclass(frozen=True)
class Series:
    label: str
    x: np.ndarray
    y: np.ndarray
    color: tuple[int, int, int]
    dashed: bool = False  # drawn as dots
    markers: bool = False  # solid line with a dot at each point


@dataclass(frozen=True)
class Histogram:
    label: str
    values: np.ndarray
    color: tuple[int, int, int]


@dataclass(frozen=True)
class Marks:
    """Vertical ticks at x (e.g. this run's trees), one colour each."""

    x: np.ndarray
    colors: Sequence[tuple[int, int, int]]


def _nice_ticks(lo: float, hi: float, n: int = 5) -> list[float]:
    span = max(hi - lo, 1e-9)
    step = 10 ** math.floor(math.log10(span / n))
    for m in (1, 2, 5, 10):
        if span / (step * m) <= n:
            step *= m
            break
    start = math.ceil(lo / step) * step
    return [start + i * step for i in range(int((hi - start) / step + 1e-9) + 1)]


def chart(title: str, xlabel: str, ylabel: str, x_range: tuple[float, float], series: Sequence[Series] = (),
          hists: Sequence[Histogram] = (), marks: Marks | None = None, bins: int = 20,
          y_range: tuple[float, float] | None = None, size: tuple[int, int] = (720, 420),
          diagonal: bool = False, x_ticks: Sequence[tuple[float, str]] | None = None) -> np.ndarray:
    """``x_ticks``: (position, label) pairs for an axis drawn in a transformed unit (default:
    round numbers of the x range)."""
    w, h = size
    left, right, top, bottom = 70, 20, 40, 55
    img = np.full((h, w, 3), 255, np.uint8)
    x0, x1 = x_range
    edges = np.linspace(x0, x1, bins + 1)
    dens = []
    for hg in hists:
        v = np.clip(np.asarray(hg.values, float), x0, x1)
        cnt, _ = np.histogram(v, edges)
        dens.append(cnt / max(1, cnt.sum()) / (edges[1] - edges[0]))
    ymax = max([float(d.max()) for d in dens if d.size] + [float(np.nanmax(s.y)) for s in series if s.y.size] + [1e-9])
    y0, y1 = y_range if y_range is not None else (0.0, ymax * 1.1)

    def px(x, y):
        u = left + (np.asarray(x, float) - x0) / max(x1 - x0, 1e-12) * (w - left - right)
        v = h - bottom - (np.clip(np.asarray(y, float), y0, y1) - y0) / max(y1 - y0, 1e-12) * (h - top - bottom)
        return u, v

    for k, (hg, d) in enumerate(zip(hists, dens)):
        overlay = img.copy()
        for i, val in enumerate(d):
            if val <= 0:
                continue
            ua, va = px(edges[i], val)
            ub, vb = px(edges[i + 1], y0)
            cv2.rectangle(overlay, (int(ua) + 1, int(va)), (int(ub) - 1, int(vb)), hg.color, -1)
        img = cv2.addWeighted(overlay, 0.35, img, 0.65, 0)
    if diagonal:
        ua, va = px([x0, x1], [y0, y1])
        cv2.line(img, (int(ua[0]), int(va[0])), (int(ua[1]), int(va[1])), GREY, 1, cv2.LINE_AA)
    for s in series:
        u, v = px(s.x, s.y)
        pts = np.stack([u, v], 1).astype(np.int32)
        if s.dashed:
            for p in pts:
                cv2.circle(img, tuple(map(int, p)), 3, s.color, -1, cv2.LINE_AA)
        else:
            cv2.polylines(img, [pts], False, s.color, 2, cv2.LINE_AA)
            if s.markers:
                for p in pts:
                    cv2.circle(img, tuple(map(int, p)), 5, s.color, -1, cv2.LINE_AA)
    if marks is not None:
        for x, c in zip(marks.x, marks.colors):
            u, _ = px(min(max(x, x0), x1), y0)
            cv2.line(img, (int(u), h - bottom), (int(u), h - bottom - 18), c, 2)
    # axes, ticks, labels
    cv2.rectangle(img, (left, top), (w - right, h - bottom), BLACK, 1)
    for t, text in x_ticks if x_ticks is not None else [(t, f"{t:g}") for t in _nice_ticks(x0, x1)]:
        u, _ = px(t, y0)
        cv2.line(img, (int(u), h - bottom), (int(u), h - bottom + 5), BLACK, 1)
        cv2.putText(img, text, (int(u) - 12, h - bottom + 20), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    for t in _nice_ticks(y0, y1):
        _, v = px(x0, t)
        cv2.line(img, (left - 5, int(v)), (left, int(v)), BLACK, 1)
        cv2.putText(img, f"{t:.3g}", (5, int(v) + 4), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, xlabel, (left + 5, h - 12), FONT, 0.45, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, ylabel, (5, top - 10), FONT, 0.45, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, title, (left + 120, 22), FONT, 0.5, BLACK, 1, cv2.LINE_AA)
    legend = [(hg.label, hg.color, "box") for hg in hists] + [(s.label, s.color, "dots" if s.dashed else "line") for s in series]
    for k, (label, color, kind) in enumerate(legend):
        y = top + 18 + 18 * k
        a, b = w - right - 232, w - right - 214
        if kind == "box":
            overlay = img.copy()
            cv2.rectangle(overlay, (a, y - 9), (b, y + 1), color, -1)
            img = cv2.addWeighted(overlay, 0.35, img, 0.65, 0)
        elif kind == "dots":
            for xx in (a + 2, a + 9, a + 16):
                cv2.circle(img, (xx, y - 4), 2, color, -1, cv2.LINE_AA)
        else:
            cv2.line(img, (a, y - 4), (b, y - 4), color, 2, cv2.LINE_AA)
        cv2.putText(img, label, (w - right - 208, y), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    return img


def png_bytes(img: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise ValueError("PNG encoding failed")
    return buf.tobytes()


def classifier_plot(fits: dict, trees: Sequence[dict], marks: Marks | None = None, title: str = "") -> np.ndarray:
    """Thesis Fig. 5.1: normalised hpa histograms of the healthy and infested training trees with
    the fitted folded-normal pdfs (solid) and the poisson-gamma rate densities (dotted).

    The x axis is log10(1 + hpa), labelled in hpa: healthy trees sit near 0 and infested ones
    spread over two decades, which a linear axis squeezes into its first bin. Densities are per
    unit of that axis (pdf(hpa) x ln 10 x (1 + hpa)), so areas still read as probabilities.

    ``fits`` is one detector's entry of calib/classifier.yaml; ``trees`` its training trees
    (dicts with ``state`` and ``hpa_per_m2``)."""
    from scipy import stats

    hpa_h = np.array([t["hpa_per_m2"] for t in trees if t.get("state") == "healthy" and t.get("hpa_per_m2") is not None])
    hpa_i = np.array([t["hpa_per_m2"] for t in trees if t.get("state") == "infested" and t.get("hpa_per_m2") is not None])
    top = max([1.0] + list(hpa_h) + list(hpa_i) + ([float(np.max(marks.x))] if marks is not None and len(marks.x) else []))
    u1 = math.log10(1.0 + float(top)) * 1.05
    u = np.linspace(0.0, u1, 300)
    x = 10.0**u - 1.0
    jac = math.log(10.0) * (1.0 + x)
    series = []
    fn = fits.get("folded-normal") or {}
    pg = fits.get("poisson-gamma") or {}
    for cls, color in (("healthy", GREEN), ("infested", RED)):
        if cls in fn:
            p = fn[cls]
            series.append(Series(f"{cls}: folded normal", u, stats.foldnorm.pdf(x, p["c"], loc=p["loc"], scale=p["scale"]) * jac, color))
        if cls in pg:
            p = pg[cls]
            series.append(Series(f"{cls}: gamma rate", u[::6], stats.gamma.pdf(x[::6], p["shape"], scale=1.0 / p["rate_m2"]) * jac[::6],
                                 color, dashed=True))
    uh, ui = np.log10(1.0 + hpa_h), np.log10(1.0 + hpa_i)
    hists = [Histogram(f"healthy trees ({len(hpa_h)})", uh, GREEN), Histogram(f"infested trees ({len(hpa_i)})", ui, RED)]
    # the y range follows the histograms and folded normals; a gamma density with shape < 1
    # diverges at 0 and is clipped at the top
    ys = [float(np.max(s.y[np.isfinite(s.y)])) for s in series if not s.dashed and np.isfinite(s.y).any()]
    ymax = max(ys + [1e-6])
    edges = np.linspace(0, u1, 21)
    for v in (uh, ui):
        if v.size:
            cnt, _ = np.histogram(np.clip(v, 0, u1), edges)
            ymax = max(ymax, float((cnt / cnt.sum() / (edges[1] - edges[0])).max()))
    ticks = [(math.log10(1.0 + t), f"{t:g}") for t in (0, 1, 3, 10, 30, 100, 300, 1000, 3000) if math.log10(1.0 + t) <= u1]
    if marks is not None:
        marks = Marks(np.log10(1.0 + np.maximum(np.asarray(marks.x, float), 0.0)), marks.colors)
    return chart(title or "holes per area of training trees", "holes per m2 of bark (log scale: log10(1 + hpa))",
                 "density", (0.0, u1), series, hists, marks, bins=20, y_range=(0.0, ymax * 1.1), x_ticks=ticks)


def reliability_plot(rows: Sequence[tuple[str, np.ndarray, np.ndarray, tuple[int, int, int]]], bins: int = 5) -> np.ndarray:
    """Reliability diagram: per model (label, predicted CM, outcome 0/1, colour), observed
    frequency of infested per CM bin against the bin's mean CM."""
    series = []
    for label, p, y, color in rows:
        p, y = np.asarray(p, float), np.asarray(y, float)
        idx = np.minimum((p * bins).astype(int), bins - 1)
        mx, my = [], []
        for b in range(bins):
            sel = idx == b
            if sel.any():
                mx.append(p[sel].mean())
                my.append(y[sel].mean())
        series.append(Series(label, np.array(mx), np.array(my), color, markers=True))
    return chart("reliability on held-out trees", "predicted CM", "observed infested", (0.0, 1.0), series,
                 y_range=(0.0, 1.0), diagonal=True)
