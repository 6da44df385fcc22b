"""``barkscan calib classifier --campaign DIR... --out calib/classifier.yaml``: fit (and, with
``--heldout``, score) the tree classifiers; ``barkscan calib score --heldout DIR...``: score a
calibration file as it is on more labelled campaigns, without refitting; see calib/fit_classifier.py.
Progress goes to stderr on a terminal (``offline.diagnose.Progress``, as ``barkscan diagnose``)."""

from __future__ import annotations

from collections.abc import Sequence


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="what", metavar="WHAT", parser_class=type(parser))
    sub.required = True
    p = sub.add_parser("classifier", help="fit the folded-normal and poisson-gamma tree classifiers")
    p.add_argument("--campaign", nargs="+", required=True, metavar="DIR",
                   help="labelled training campaigns (with truth/)")
    p.add_argument("--heldout", nargs="*", default=[], metavar="DIR", help="labelled campaigns to score the fits on")
    p.add_argument("--out", default="calib/classifier.yaml",
                   help="calibration YAML to write (other detectors kept); the training trees and held-out scores "
                        "go to <stem>_evidence.json beside it")
    p.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded default)")
    p.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    p.add_argument("--store", metavar="FILE", help="frame-result cache (default out/calib/frames.sqlite)")
    q = sub.add_parser("score", help="score a calibration file, unchanged, on labelled held-out campaigns")
    q.add_argument("--heldout", nargs="+", required=True, metavar="DIR", help="labelled campaigns (with truth/)")
    q.add_argument("--config", metavar="FILE",
                   help="config YAML (default: the embedded default; names the calibration)")
    q.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    q.add_argument("--store", metavar="FILE", help="frame-result cache (default out/calib/frames.sqlite)")


def _progress(campaigns: Sequence[str]):
    """The terminal progress bar over every frame file of ``campaigns`` (off when stderr is not a
    terminal)."""
    import sys

    from offline.diagnose import Progress
    from runtime.edges.frames import open_campaign

    show = sys.stderr.isatty()
    total = sum(len(t.files()) for c in campaigns for t in open_campaign(c).trees) if show else 0
    return Progress(total, show)


def run(args) -> int:
    from calib.fit_classifier import per_tree_table, run_fit, summary

    if args.what == "score":
        from calib.fit_classifier import run_score

        progress = _progress(args.heldout)
        try:
            res = run_score(args.heldout, args.config, args.detector, args.store, progress.step)
        finally:
            progress.close()
        print(f"{res['calibration']}: detector {res['detector']}, {len(res['test'])} held-out trees, "
              f"fits unchanged (min_hole_score {res['fits']['min_hole_score']})")
        print(summary(res["evaluation"]))
        for model in res["evaluation"]:
            print()
            print(per_tree_table(res["evaluation"], model))
        return 0
    progress = _progress([*args.campaign, *args.heldout])
    try:
        res = run_fit(args.campaign, args.heldout, args.out, args.config, args.detector, args.store, progress.step)
    finally:
        progress.close()
    fits = res["fits"]
    pg, fn = fits["poisson-gamma"], fits["folded-normal"]
    print(f"trained on {len(res['train'])} trees")
    print(f"folded-normal  healthy c={fn['healthy']['c']:.3g} loc={fn['healthy']['loc']:.3g} "
          f"scale={fn['healthy']['scale']:.3g}; infested c={fn['infested']['c']:.3g} "
          f"loc={fn['infested']['loc']:.3g} scale={fn['infested']['scale']:.3g}")
    print(f"poisson-gamma  healthy rate {pg['healthy']['mean_per_m2']:.3g}/m2 (shape {pg['healthy']['shape']:.3g}); "
          f"infested rate {pg['infested']['mean_per_m2']:.3g}/m2 (shape {pg['infested']['shape']:.3g}); "
          f"hard light: false-hole rate of both classes x exp({pg.get('sun_gain', 0.0):.3g} x "
          f"min(shadow%, {pg.get('sun_cap_pct', 3.0):.3g}))")
    if res["evaluation"]:
        print(summary(res["evaluation"]))
        for model in res["evaluation"]:
            print()
            print(per_tree_table(res["evaluation"], model))
    print("wrote " + ", ".join(str(f) for f in res["files"]))
    return 0
