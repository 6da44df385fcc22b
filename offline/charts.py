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


@dataclass(frozen=True)
class Axes:
    """A chart's frame: title, axis labels, ranges, ticks and image size (w, h).

    ``y_range`` None: 0 to 1.1 x the highest histogram density or series value. ``x_ticks``:
    (position, label) pairs for an axis drawn in a transformed unit (default: round numbers of
    the x range). ``diagonal``: the y = x line (reliability diagrams)."""

    title: str
    xlabel: str
    ylabel: str
    x_range: tuple[float, float]
    y_range: tuple[float, float] | None = None
    x_ticks: Sequence[tuple[float, str]] | None = None
    size: tuple[int, int] = (720, 420)
    diagonal: bool = False


@dataclass(frozen=True)
class _Plot:
    """The plot area inside the image and the data ranges it maps."""

    w: int
    h: int
    x0: float
    x1: float
    y0: float
    y1: float
    left: int = 70
    right: int = 20
    top: int = 40
    bottom: int = 55

    def px(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Data coordinates -> image pixels (y clipped to the range)."""
        x0, x1, y0, y1 = self.x0, self.x1, self.y0, self.y1
        u = self.left + (np.asarray(x, float) - x0) / max(x1 - x0, 1e-12) * (self.w - self.left - self.right)
        v = self.h - self.bottom - (np.clip(np.asarray(y, float), y0, y1) - y0) / max(y1 - y0, 1e-12) * (
            self.h - self.top - self.bottom)
        return u, v


def _densities(hists: Sequence[Histogram], edges: np.ndarray) -> list[np.ndarray]:
    """Each histogram normalised to a density over ``edges`` (values clipped into the range)."""
    dens = []
    for hg in hists:
        v = np.clip(np.asarray(hg.values, float), edges[0], edges[-1])
        cnt, _ = np.histogram(v, edges)
        dens.append(cnt / max(1, cnt.sum()) / (edges[1] - edges[0]))
    return dens


def _draw_hists(img: np.ndarray, plot: _Plot, hists: Sequence[Histogram], dens: list[np.ndarray],
                edges: np.ndarray) -> np.ndarray:
    for hg, d in zip(hists, dens):
        overlay = img.copy()
        for i, val in enumerate(d):
            if val <= 0:
                continue
            ua, va = plot.px(edges[i], val)
            ub, vb = plot.px(edges[i + 1], plot.y0)
            cv2.rectangle(overlay, (int(ua) + 1, int(va)), (int(ub) - 1, int(vb)), hg.color, -1)
        img = cv2.addWeighted(overlay, 0.35, img, 0.65, 0)
    return img


def _draw_series(img: np.ndarray, plot: _Plot, series: Sequence[Series], marks: Marks | None, diagonal: bool) -> None:
    if diagonal:
        ua, va = plot.px([plot.x0, plot.x1], [plot.y0, plot.y1])
        cv2.line(img, (int(ua[0]), int(va[0])), (int(ua[1]), int(va[1])), GREY, 1, cv2.LINE_AA)
    for s in series:
        u, v = plot.px(s.x, s.y)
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
        base = plot.h - plot.bottom
        for x, c in zip(marks.x, marks.colors):
            u, _ = plot.px(min(max(x, plot.x0), plot.x1), plot.y0)
            cv2.line(img, (int(u), base), (int(u), base - 18), c, 2)


def _draw_axes(img: np.ndarray, plot: _Plot, axes: Axes) -> None:
    """Frame, ticks, tick labels, axis labels and title."""
    left, top, base = plot.left, plot.top, plot.h - plot.bottom
    cv2.rectangle(img, (left, top), (plot.w - plot.right, base), BLACK, 1)
    x_ticks = axes.x_ticks if axes.x_ticks is not None else [(t, f"{t:g}") for t in _nice_ticks(plot.x0, plot.x1)]
    for t, text in x_ticks:
        u, _ = plot.px(t, plot.y0)
        cv2.line(img, (int(u), base), (int(u), base + 5), BLACK, 1)
        cv2.putText(img, text, (int(u) - 12, base + 20), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    for t in _nice_ticks(plot.y0, plot.y1):
        _, v = plot.px(plot.x0, t)
        cv2.line(img, (left - 5, int(v)), (left, int(v)), BLACK, 1)
        cv2.putText(img, f"{t:.3g}", (5, int(v) + 4), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, axes.xlabel, (left + 5, plot.h - 12), FONT, 0.45, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, axes.ylabel, (5, top - 10), FONT, 0.45, BLACK, 1, cv2.LINE_AA)
    cv2.putText(img, axes.title, (left + 120, 22), FONT, 0.5, BLACK, 1, cv2.LINE_AA)


def _draw_legend(img: np.ndarray, plot: _Plot, hists: Sequence[Histogram], series: Sequence[Series]) -> np.ndarray:
    legend = [(hg.label, hg.color, "box") for hg in hists]
    legend += [(s.label, s.color, "dots" if s.dashed else "line") for s in series]
    for k, (label, color, kind) in enumerate(legend):
        y = plot.top + 18 + 18 * k
        a, b = plot.w - plot.right - 232, plot.w - plot.right - 214
        if kind == "box":
            overlay = img.copy()
            cv2.rectangle(overlay, (a, y - 9), (b, y + 1), color, -1)
            img = cv2.addWeighted(overlay, 0.35, img, 0.65, 0)
        elif kind == "dots":
            for xx in (a + 2, a + 9, a + 16):
                cv2.circle(img, (xx, y - 4), 2, color, -1, cv2.LINE_AA)
        else:
            cv2.line(img, (a, y - 4), (b, y - 4), color, 2, cv2.LINE_AA)
        cv2.putText(img, label, (plot.w - plot.right - 208, y), FONT, 0.4, BLACK, 1, cv2.LINE_AA)
    return img


def chart(axes: Axes, series: Sequence[Series] = (), hists: Sequence[Histogram] = (), marks: Marks | None = None,
          bins: int = 20) -> np.ndarray:
    """Histograms (``bins`` over the x range, as densities, translucent), then lines and dots,
    then ticks at ``marks``, the axes and a legend: a BGR uint8 image of ``axes.size``."""
    w, h = axes.size
    img = np.full((h, w, 3), 255, np.uint8)
    x0, x1 = axes.x_range
    edges = np.linspace(x0, x1, bins + 1)
    dens = _densities(hists, edges)
    ymax = max([float(d.max()) for d in dens if d.size] + [float(np.nanmax(s.y)) for s in series if s.y.size] + [1e-9])
    y0, y1 = axes.y_range if axes.y_range is not None else (0.0, ymax * 1.1)
    plot = _Plot(w, h, x0, x1, y0, y1)
    img = _draw_hists(img, plot, hists, dens, edges)
    _draw_series(img, plot, series, marks, axes.diagonal)
    _draw_axes(img, plot, axes)
    return _draw_legend(img, plot, hists, series)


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

    scored = [t for t in trees if t.get("hpa_per_m2") is not None]
    hpa_h = np.array([t["hpa_per_m2"] for t in scored if t.get("state") == "healthy"])
    hpa_i = np.array([t["hpa_per_m2"] for t in scored if t.get("state") == "infested"])
    mark_top = [float(np.max(marks.x))] if marks is not None and len(marks.x) else []
    top = max([1.0] + list(hpa_h) + list(hpa_i) + mark_top)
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
            pdf = stats.foldnorm.pdf(x, p["c"], loc=p["loc"], scale=p["scale"])
            series.append(Series(f"{cls}: folded normal", u, pdf * jac, color))
        if cls in pg:
            p = pg[cls]
            pdf = stats.gamma.pdf(x[::6], p["shape"], scale=1.0 / p["rate_m2"])
            series.append(Series(f"{cls}: gamma rate", u[::6], pdf * jac[::6], color, dashed=True))
    uh, ui = np.log10(1.0 + hpa_h), np.log10(1.0 + hpa_i)
    hists = [Histogram(f"healthy trees ({len(hpa_h)})", uh, GREEN),
             Histogram(f"infested trees ({len(hpa_i)})", ui, RED)]
    # the y range follows the histograms and folded normals; a gamma density with shape < 1
    # diverges at 0 and is clipped at the top
    ys = [float(np.max(s.y[np.isfinite(s.y)])) for s in series if not s.dashed and np.isfinite(s.y).any()]
    ymax = max(ys + [1e-6])
    edges = np.linspace(0, u1, 21)
    for v in (uh, ui):
        if v.size:
            cnt, _ = np.histogram(np.clip(v, 0, u1), edges)
            ymax = max(ymax, float((cnt / cnt.sum() / (edges[1] - edges[0])).max()))
    ticks = [(math.log10(1.0 + t), f"{t:g}") for t in (0, 1, 3, 10, 30, 100, 300, 1000, 3000)
             if math.log10(1.0 + t) <= u1]
    if marks is not None:
        marks = Marks(np.log10(1.0 + np.maximum(np.asarray(marks.x, float), 0.0)), marks.colors)
    axes = Axes(title or "holes per area of training trees", "holes per m2 of bark (log scale: log10(1 + hpa))",
                "density", (0.0, u1), y_range=(0.0, ymax * 1.1), x_ticks=ticks)
    return chart(axes, series, hists, marks, bins=20)


def reliability_plot(rows: Sequence[tuple[str, np.ndarray, np.ndarray, tuple[int, int, int]]],
                     bins: int = 5) -> np.ndarray:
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
    return chart(Axes("reliability on held-out trees", "predicted CM", "observed infested", (0.0, 1.0),
                      y_range=(0.0, 1.0), diagonal=True), series)
