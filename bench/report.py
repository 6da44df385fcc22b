"""Bench results as markdown, and the change against an older results file (``--compare``)."""

from __future__ import annotations

from collections.abc import Callable

from .speed import PAIRS, STAGES

STAGE_TITLES = {
    "debayer": "debayer (BayerRG8 -> RGB)",
    "segmentation": "segmentation (total)",
    "segmentation.preprocess": "  - resize + normalise",
    "segmentation.infer": "  - model run",
    "segmentation.postprocess": "  - mask to full res",
    "hole_detection": "hole detection (total)",
    "hole_detection.preprocess": "  - tiles + letterbox",
    "hole_detection.infer": "  - model run (all tiles)",
    "hole_detection.postprocess": "  - merge + NMS",
    "hole_detection.mser": "  - MSER near YOLOv7's candidates (fusion)",
    "hole_detection.pair": "  - pairing + fused score (fusion)",
    "area_gates": "area + quality gates",
    "classification": "classification (tree diagnosis)",
    "store": "store (SQLite, committed)",
    "other": "other (pipeline glue)",
    "e2e": "**end to end**",
}
ROWS = ("debayer", "segmentation", "segmentation.preprocess", "segmentation.infer", "segmentation.postprocess",
        "hole_detection", "hole_detection.preprocess", "hole_detection.infer", "hole_detection.postprocess",
        "hole_detection.mser", "hole_detection.pair", "area_gates", "classification", "store", "other", "e2e")


def _stat(cfg: dict, row: str) -> dict | None:
    if cfg.get("status") != "ok":
        return None
    if row == "e2e":
        return cfg["e2e"]
    return cfg["stages"].get(row) or cfg["substeps"].get(row)


def _fmt(v, nd=1) -> str:
    return "–" if v is None else f"{v:.{nd}f}"


def _cpu_ms(c: dict, row: str) -> str:
    return _fmt((c.get("cpu") or {}).get(row, {}).get("median_ms"))


# the rows under the stage table: (title, cell of one configuration)
_SUMMARY: tuple[tuple[str, Callable[[dict], str]], ...] = (
    ("end to end, fastest frame ms (least disturbed)", lambda c: _fmt(c["e2e"].get("min_ms"))),
    ("frames/s (1 / median e2e)", lambda c: _fmt(c.get("fps"), 2)),
    ("CPU ms per frame, all threads (median)", lambda c: _cpu_ms(c, "e2e")),
    ("  - of which segmentation", lambda c: _cpu_ms(c, "segmentation")),
    ("  - of which hole detection", lambda c: _cpu_ms(c, "hole_detection")),
    ("peak RSS MiB (VmHWM)", lambda c: _fmt(c.get("peak_rss_mib"), 0)),
    ("start-up s: to first result", lambda c: _fmt(c["startup_s"].get("to_first_result"), 2)),
    ("  - interpreter + imports", lambda c: _fmt(c["startup_s"]["python_start"] + c["startup_s"]["imports"], 2)),
    ("  - model loads", lambda c: _fmt(c["startup_s"]["model_load"], 2)),
    ("  - first frame (warm-up)", lambda c: _fmt(c["startup_s"].get("first_frame"), 2)),
    ("YOLO tiles per frame (mean)", lambda c: _fmt(c["substeps"].get("hole_detection.tiles", {}).get("mean"), 1)),
    ("frames timed (usable) x passes", lambda c: f"{c['frames_timed']} ({c['frames_usable']}) x {c['passes']}"),
    ("holes found / true", lambda c: f"{c['holes_found']} / {c['holes_true']}"),
)


def markdown(res: dict) -> str:
    """The bench report: run header, per-stage times, configurations, ratios, roofline, targets."""
    ok = [n for n, c in res["configs"].items() if c.get("status") == "ok"]
    lines = (_header(res) + envelope_table(res, ok) + hover_table(res, ok) + _stage_table(res, ok)
             + _configurations(res) + _ratios(res) + _roofline(res) + _targets(res))
    lines.append("")
    return "\n".join(lines)


def _header(res: dict) -> list[str]:
    camp = res["campaign"]
    return [
        "# barkscan bench",
        "",
        f"`{res['command']}` at {res['started_utc']}, {res['wall_s']} s; campaign of {camp['frames']} frames "
        f"({camp['trees']} trees x {camp['frames_per_tree']}, one per distance band, seed {camp['seed']}), "
        f"{camp['size_wh'][0]}x"
        f"{camp['size_wh'][1]} {camp['pixel_format']}; {res['settings']['threads']} cores "
        f"(applied: {_applied(res.get('limits_applied'))}).",
        f"git {((res.get('git') or {}).get('revision'))} ({len((res.get('git') or {}).get('modified') or [])} tracked "
        "files modified in the working tree). "
        f"Load average at start {_load(res.get('load_at_start'))}, at end {_load(res.get('load_at_end'))} "
        "(the machine is shared; compare configurations by their ratios, all measured in this run).",
    ]


BASELINE = "thesis-torch"
ENVELOPE_COLUMNS = ("config", "band", "timed frames (usable)", "wall ms median / p90", "CPU ms median", "YOLO tiles",
                    "bark m2 / frame", "m2/s (wall)", "m2 per CPU-s", "P / R / F1 at the cut",
                    f"wall x {BASELINE}", f"CPU x {BASELINE}")


def _band_ratio(ours: dict, base: dict | None, key: str) -> str:
    """baseline / ours for one band (> 1: ours faster)."""
    if not base or not ours.get(key) or not base.get(key):
        return "–"
    return f"{base[key] / ours[key]:.2f}x"


def envelope_table(res: dict, ok: list[str]) -> list[str]:
    """Per configuration and distance band: wall and CPU ms, tiles, m2 of bark per second, hole
    P / R / F1 at the counting cut, and the ratios against the thesis-style baseline of the run."""
    camp = res["campaign"]
    base_cfg = res["configs"].get(BASELINE, {})
    base = {b["band"]: b for b in base_cfg.get("bands", [])} if base_cfg.get("status") == "ok" else {}
    lines = ["", "## Over the flight envelope (per distance band)", "",
             f"{camp['frames']} frames ({camp.get('frames_per_band')} per band 1-1.75 / 1.75-2.5 / 2.5-3.25 / "
             f"3.25-4 m; lightings {', '.join(camp.get('lightings') or [])}; trunk diameters "
             f"{_range(camp.get('diameters_m'))} m), each timed frame of every pass. "
             "ms: one usable frame end to end (debayer to store; a refused frame costs about a millisecond), "
             "wall and process CPU (all threads). m2/s: the frames' visible bark (true trunk mask, thesis "
             "eq. 5.1) over their wall seconds; m2 per CPU-s likewise over CPU seconds. P / R / F1: detections "
             "scoring at least the counting cut (the classifier's min_hole_score) against the sim's true holes, "
             "one-to-one (offline.evaluate), on the first pass; an unusable frame counts its holes as missed. "
             f"Ratios: {BASELINE} median / ours median, same band, same run (> 1: ours faster). The median row "
             "holds the frames within 2.125-2.875 m (the envelope's median distance is 2.5 m).", "",
             "| " + " | ".join(ENVELOPE_COLUMNS) + " |", "| --- | --- |" + " ---: |" * (len(ENVELOPE_COLUMNS) - 2)]
    for n in ok:
        c = res["configs"][n]
        for b in c.get("bands", []):
            frames = f"{b['frames_all']} ({b['frames']})"
            prf = "–" if b.get("f1") is None else f"{b['precision']:.2f} / {b['recall']:.2f} / {b['f1']:.2f}"
            lines.append(
                f"| {n} | {b['band']} | {frames} | {_fmt(b['wall_ms_median'], 0)} / {_fmt(b['wall_ms_p90'], 0)} | "
                f"{_fmt(b['cpu_ms_median'], 0)} | {_fmt(b['tiles_mean'], 1)} | {_fmt(b['bark_m2_mean'], 3)} | "
                f"{_fmt(b['m2_per_s'], 2)} | {_fmt(b['m2_per_cpu_s'], 2)} | {prf} | "
                f"{_band_ratio(b, base.get(b['band']), 'wall_ms_median')} | "
                f"{_band_ratio(b, base.get(b['band']), 'cpu_ms_median')} |")
    cuts = {n: res["configs"][n].get("counting_cut") for n in ok}
    lines += ["", "Counting cuts: " + ", ".join(f"{n} {_fmt(v, 2)}" for n, v in cuts.items()) + "."]
    return lines


HOVERS_S = (4.0, 8.0, 12.0)
CAPTURE_INTERVAL_S = 0.2  # IMAGE_START_CAPTURE interval of the missions (devtools/autopilot_sim.py)


def hover_table(res: dict, ok: list[str]) -> list[str]:
    """Frames per tree that a hover of N s yields, per configuration and distance band: the onboard
    loop processes one frame at a time (the camera queue drops the rest), no faster than the
    capture interval. From this run's median wall ms, and from its median CPU ms taken as wall
    (an unloaded 2-core box takes between CPU/2 and CPU per frame: the CPU figure is the
    load-free lower bound of frames)."""
    from .envelope import frames_per_hover

    hovers = " | ".join(f"{h:g} s" for h in HOVERS_S)
    lines = ["", "## Frames per tree in a hover (onboard loop, one frame at a time)", "",
             f"Capture interval {CAPTURE_INTERVAL_S} s. Each cell: frames from this run's median wall ms / from its "
             "median CPU ms taken as wall (no other load, one core's worth: the lower bound on an idle 2-core box). "
             "The wall figure carries this run's machine load.", "",
             f"| config | band | wall ms | CPU ms | {hovers} |",
             "| --- | --- | ---: | ---: |" + " ---: |" * len(HOVERS_S)]
    for n in ok:
        for b in res["configs"][n].get("bands", []):
            if b["band"] == "all" or b["band"].startswith("median"):
                continue
            cells = [f"{_fmt(frames_per_hover(b['wall_ms_median'], h, CAPTURE_INTERVAL_S), 0)} / "
                     f"{_fmt(frames_per_hover(b['cpu_ms_median'], h, CAPTURE_INTERVAL_S), 0)}" for h in HOVERS_S]
            lines.append(f"| {n} | {b['band']} | {_fmt(b['wall_ms_median'], 0)} | {_fmt(b['cpu_ms_median'], 0)} | "
                         + " | ".join(cells) + " |")
    return lines


def _range(vals) -> str:
    return "?" if not vals else f"{min(vals):.2f}-{max(vals):.2f}"


def _stage_table(res: dict, ok: list[str]) -> list[str]:
    """Median / p90 ms per stage and configuration (rows no configuration has are left out), then the summary rows."""
    lines = [
        "",
        "## Where the milliseconds go (per frame: median / p90 ms)",
        "",
        "Wall-clock per stage. The CPU rows below are process CPU time (user + system, all threads): on a "
        "shared machine they hardly depend on the load, and an unloaded 2-core run takes between CPU/2 "
        "(both cores busy) and CPU (one core busy) per stage.",
        "",
        "| stage | " + " | ".join(ok) + " |",
        "| --- | " + " | ".join("---:" for _ in ok) + " |",
    ]
    for row in ROWS:
        cells = []
        for n in ok:
            st = _stat(res["configs"][n], row)
            cells.append("–" if not st or st.get("median_ms") is None else
                         f"{_fmt(st['median_ms'])} / {_fmt(st['p90_ms'])}")
        if all(c == "–" for c in cells):
            continue
        lines.append(f"| {STAGE_TITLES.get(row, row)} | " + " | ".join(cells) + " |")
    for title, fn in _SUMMARY:
        lines.append(f"| {title} | " + " | ".join(fn(res["configs"][n]) for n in ok) + " |")
    return lines


def _configurations(res: dict) -> list[str]:
    lines = ["", "## Configurations", ""]
    for n, c in res["configs"].items():
        status = "" if c.get("status") == "ok" else f" — **{c.get('status')}**: {c.get('reason')}"
        lines.append(f"- `{n}`: {c['what']}{status}")
        for note in c.get("notes", []):
            lines.append(f"  - {note}")
    return lines


def _ratios(res: dict) -> list[str]:
    lines = ["", "## Ratios (baseline median / ours median; > 1 = ours faster)", "",
             "Wall-clock ratios move with the load while configurations run one after another; the CPU-time "
             "ratios do not.", "",
             "| ours | baseline | end to end | segmentation | hole detection | seg. model run | e2e CPU | seg. CPU "
             "| holes CPU | peak RSS | what |",
             "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in res["ratios"]:
        if r.get("status") != "ok":
            lines.append(f"| {r['ours']} | {r['baseline']} | {r['status']} | | | | | | | | {r['what']} |")
            continue
        sp, cp = r["speedup"], r.get("cpu_speedup") or {}
        lines.append(f"| {r['ours']} | {r['baseline']} | {_x(sp.get('e2e'))} | {_x(sp.get('segmentation'))} | "
                     f"{_x(sp.get('hole_detection'))} | {_x(sp.get('segmentation.infer'))} | {_x(cp.get('e2e'))} | "
                     f"{_x(cp.get('segmentation'))} | {_x(cp.get('hole_detection'))} | {_x(r.get('rss_ratio'))} | "
                     f"{r['what']} |")
    return lines


def _roofline(res: dict) -> list[str]:
    rf = res.get("roofline", {})
    gemm = res.get("gemm") or {}
    peak = _fmt(rf.get("peak_gflops_fp32_gemm"), 1)
    lines = ["", f"## Roofline (fp32 GEMM peak of the pinned cores: {peak} GFLOP/s, "
             f"numpy {gemm.get('n', '?')}^2 matmul, median of {gemm.get('repeats', '?')}; best "
             f"{_fmt(gemm.get('best_gflops'), 1)})", "",
             "Median model time against the median GEMM rate, and (least disturbed) the fastest model run "
             "against the best GEMM run; on a shared machine both are measured under the same contention.", "",
             "Load-independent: the whole stage's FLOP per CPU-second (pre/post-processing included, so a lower "
             f"bound) against the GEMM's {_fmt(rf.get('gemm_gflops_per_cpu_s'), 1)} GFLOP per CPU-second.", "",
             "| config | model | engine | GFLOP per run | runs per frame | GFLOP per frame | model ms (median) "
             "| GFLOP/s | of peak | model ms (min) | of best peak | stage CPU ms | GFLOP per CPU-s "
             "| of GEMM per CPU-s |",
             "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for m in rf.get("models", []):
        if "error" in m:
            lines.append(f"| {m['config']} | {m['model']} | | {m['error']} | | | | | | | | | | |")
            continue
        lines.append(f"| {m['config']} | {m['model']} | {m['engine']} | {_fmt(m['gflops_per_run'], 2)} | "
                     f"{_fmt(m['runs_per_frame'], 1)} | {_fmt(m['gflops_per_frame'], 2)} | "
                     f"{_fmt(m['infer_ms_median'])} | {_fmt(m['achieved_gflops'], 1)} | "
                     f"{_pct(m['fraction_of_peak'])} | {_fmt(m.get('infer_ms_min'))} | "
                     f"{_pct(m.get('best_fraction_of_best_peak'))} | "
                     f"{_fmt(m.get('stage_cpu_ms_median'))} | {_fmt(m.get('gflops_per_cpu_s'), 1)} | "
                     f"{_pct(m.get('cpu_fraction_of_gemm'))} |")
    return lines


def _targets(res: dict) -> list[str]:
    lines = ["", "## Targets", "", "| target | measured | limit | met |", "| --- | ---: | ---: | --- |"]
    for c in res.get("checks", []):
        met = {True: "yes", False: "**no**", None: "not measured"}[c["met"]]
        lines.append(f"| {c['target']} | {_fmt(c['value'], 2)} | {c['limit']} | {met} |")
    return lines


def _x(v) -> str:
    return "–" if v is None else f"{v:.2f}x"


def _pct(v) -> str:
    return "–" if v is None else f"{100 * v:.1f} %"


def _load(d) -> str:
    if not d:
        return "?"
    return f"{d['loadavg_1m']} / {d['loadavg_5m']} / {d['loadavg_15m']} (1/5/15 min, {d.get('cpus')} CPUs)"


def _applied(a) -> str:
    if not a:
        return "?"
    parts = [f"affinity {a.get('sched_setaffinity')}"]
    for k in ("cv2.setNumThreads", "ort_intra_op_threads"):
        if k in a:
            parts.append(f"{k}={a[k]}")
    parts.append("torch.set_num_threads=2 in torch configurations, OMP/MKL/OpenBLAS_NUM_THREADS=2")
    return ", ".join(parts)


def compare(new: dict, old: dict) -> str:
    """Per configuration and row: old median -> new median, change in %."""
    lines = [f"change against {old.get('started_utc', '?')} (load then {_load(old.get('load_at_start'))}, "
             f"now {_load(new.get('load_at_start'))})", "",
             "| config | row | old ms | new ms | change |", "| --- | --- | ---: | ---: | ---: |"]
    for name, cfg in new["configs"].items():
        ocfg = old.get("configs", {}).get(name)
        if not ocfg or ocfg.get("status") != "ok" or cfg.get("status") != "ok":
            lines.append(f"| {name} | (all) | {(ocfg or {}).get('status', 'absent')} | {cfg.get('status')} | |")
            continue
        for row in ROWS:
            a, b = _stat(ocfg, row), _stat(cfg, row)
            if not a or not b or a.get("median_ms") is None or b.get("median_ms") is None:
                continue
            change = 100.0 * (b["median_ms"] - a["median_ms"]) / a["median_ms"] if a["median_ms"] else None
            lines.append(f"| {name} | {row} | {_fmt(a['median_ms'])} | {_fmt(b['median_ms'])} | "
                         f"{'–' if change is None else f'{change:+.1f} %'} |")
        a = ((ocfg.get("cpu") or {}).get("e2e") or {}).get("median_ms")
        b = ((cfg.get("cpu") or {}).get("e2e") or {}).get("median_ms")
        if a and b:
            lines.append(f"| {name} | e2e CPU ms | {a:.1f} | {b:.1f} | {100 * (b - a) / a:+.1f} % |")
        for key, title in (("peak_rss_mib", "peak RSS MiB"),):
            a, b = ocfg.get(key), cfg.get(key)
            if a and b:
                lines.append(f"| {name} | {title} | {a:.0f} | {b:.0f} | {100 * (b - a) / a:+.1f} % |")
        a, b = ocfg["startup_s"].get("to_first_result"), cfg["startup_s"].get("to_first_result")
        if a and b:
            lines.append(f"| {name} | start-up s | {a:.2f} | {b:.2f} | {100 * (b - a) / a:+.1f} % |")
    return "\n".join(lines) + "\n"


__all__ = ["markdown", "compare", "PAIRS", "STAGES"]
