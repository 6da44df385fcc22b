"""``barkscan calib classifier --campaign DIR... --out calib/classifier.yaml``: fit (and, with
``--heldout``, score) the tree classifiers; ``barkscan calib score --heldout DIR...``: score a
calibration file as it is on more labelled campaigns, without refitting; see calib/fit_classifier.py."""

from __future__ import annotations


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="what", metavar="WHAT", parser_class=type(parser))
    sub.required = True
    p = sub.add_parser("classifier", help="fit the folded-normal and poisson-gamma tree classifiers")
    p.add_argument("--campaign", nargs="+", required=True, metavar="DIR", help="labelled training campaigns (with truth/)")
    p.add_argument("--heldout", nargs="*", default=[], metavar="DIR", help="labelled campaigns to score the fits on")
    p.add_argument("--out", default="calib/classifier.yaml", help="calibration YAML to write (other detectors kept)")
    p.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded default)")
    p.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    p.add_argument("--store", metavar="FILE", help="frame-result cache (default out/calib/frames.sqlite)")
    q = sub.add_parser("score", help="score a calibration file, unchanged, on labelled held-out campaigns")
    q.add_argument("--heldout", nargs="+", required=True, metavar="DIR", help="labelled campaigns (with truth/)")
    q.add_argument("--config", metavar="FILE", help="config YAML (default: the embedded default; names the calibration)")
    q.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    q.add_argument("--store", metavar="FILE", help="frame-result cache (default out/calib/frames.sqlite)")


def run(args) -> int:
    import sys

    from calib.fit_classifier import per_tree_table, run_fit, summary

    n = [0]

    def progress(label: str) -> None:
        n[0] += 1
        if sys.stderr.isatty():
            sys.stderr.write(f"\r{n[0]} frames  {label[:40]:<40}")
            sys.stderr.flush()

    if args.what == "score":
        from calib.fit_classifier import run_score

        res = run_score(args.heldout, args.config, args.detector, args.store, progress)
        if sys.stderr.isatty():
            sys.stderr.write("\n")
        print(f"{res['calibration']}: detector {res['detector']}, {len(res['test'])} held-out trees, "
              f"fits unchanged (min_hole_score {res['fits']['min_hole_score']})")
        print(summary(res["evaluation"]))
        for model in res["evaluation"]:
            print()
            print(per_tree_table(res["evaluation"], model))
        return 0
    res = run_fit(args.campaign, args.heldout, args.out, args.config, args.detector, args.store, progress)
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    fits = res["fits"]
    pg, fn = fits["poisson-gamma"], fits["folded-normal"]
    print(f"trained on {len(res['train'])} trees")
    print(f"folded-normal  healthy c={fn['healthy']['c']:.3g} loc={fn['healthy']['loc']:.3g} scale={fn['healthy']['scale']:.3g}; "
          f"infested c={fn['infested']['c']:.3g} loc={fn['infested']['loc']:.3g} scale={fn['infested']['scale']:.3g}")
    print(f"poisson-gamma  healthy rate {pg['healthy']['mean_per_m2']:.3g}/m2 (shape {pg['healthy']['shape']:.3g}); "
          f"infested rate {pg['infested']['mean_per_m2']:.3g}/m2 (shape {pg['infested']['shape']:.3g}); "
          f"hard light: healthy rate x exp({pg.get('sun_gain', 0.0):.3g} x min(shadow%, {pg.get('sun_cap_pct', 3.0):.3g}))")
    if res["evaluation"]:
        print(summary(res["evaluation"]))
        for model in res["evaluation"]:
            print()
            print(per_tree_table(res["evaluation"], model))
    print("wrote " + ", ".join(str(f) for f in res["files"]))
    return 0
