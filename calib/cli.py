"""``barkscan calib classifier --campaign DIR... --out calib/classifier.yaml``: fit (and, with
``--heldout``, score) the tree classifiers; ``barkscan calib score --heldout DIR...``: score a
calibration file as it is on more labelled campaigns, without refitting; see calib/fit_classifier.py.
Progress goes to stderr on a terminal (``offline.diagnose.Progress``, as ``barkscan diagnose``).

``--yolo-model FILE`` / ``--seg-model FILE`` run a candidate model in place of the config's
``holes.yolov7.model`` (and the fusion's ``holes.fusion.yolov7_model``) / ``segmentation.model``.
``--by-family`` prints the held-out trees per appearance family (bark, background, lighting) of
every classifier kind, ``--by-family-out PATH``
writes that as markdown (calib/family_verdicts.py, which also gives the commands that reproduce a
family campaign set); ``barkscan calib families --calibration FILE --heldout DIR...`` prints the
same tables from the evaluation stored in a calibration's evidence file (after a fit or a refit,
``python -m calib.fit_classifier --refit``), with no detector run. ``barkscan calib density
[--calibration FILE] [--check]`` fits the true-density blocks (the detector's recall and false holes
per light class) from the evidence file, keeping the classifier fits, and prints how often their 90 %
interval covers the held-out trees' true density (calib/fit_density.py)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path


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
    _add_model_and_family_arguments(p)
    q = sub.add_parser("score", help="score a calibration file, unchanged, on labelled held-out campaigns")
    q.add_argument("--heldout", nargs="+", required=True, metavar="DIR", help="labelled campaigns (with truth/)")
    q.add_argument("--config", metavar="FILE",
                   help="config YAML (default: the embedded default; names the calibration)")
    q.add_argument("--detector", choices=("mser", "yolov7", "fusion"), help="hole detector (default: holes.detector)")
    q.add_argument("--store", metavar="FILE", help="frame-result cache (default out/calib/frames.sqlite)")
    _add_model_and_family_arguments(q)
    f = sub.add_parser("families", help="held-out trees per appearance family, from a calibration's evidence file")
    f.add_argument("--calibration", default="calib/classifier.yaml", metavar="FILE",
                   help="calibration whose evidence file holds the held-out evaluation (default calib/classifier.yaml)")
    f.add_argument("--heldout", nargs="+", required=True, metavar="DIR",
                   help="the held-out campaigns of that evaluation (their truth/trees.json names the families)")
    f.add_argument("--campaign", nargs="*", default=[], metavar="DIR",
                   help="training campaigns: marks each family in training or held out")
    f.add_argument("--detector", nargs="*", metavar="D", help="detectors (default: every one with an evaluation)")
    f.add_argument("--out", metavar="PATH", help="also write the tables as markdown to PATH")
    d = sub.add_parser("density", help="fit the true-density estimate's recall per light class from the evidence")
    d.add_argument("--calibration", default="calib/classifier.yaml", metavar="FILE",
                   help="calibration to add the density blocks to, from its evidence file "
                        "(default calib/classifier.yaml)")
    d.add_argument("--detector", nargs="*", metavar="D", help="detectors (default: every one with evidence)")
    d.add_argument("--check", action="store_true",
                   help="only print the coverage of the blocks already in the file on its held-out trees")


def _add_model_and_family_arguments(p) -> None:
    p.add_argument("--yolo-model", metavar="FILE",
                   help="YOLOv7 ONNX to run instead of holes.yolov7.model (and the fusion's holes.fusion.yolov7_model)")
    p.add_argument("--seg-model", metavar="FILE", help="trunk ONNX to run instead of segmentation.model")
    p.add_argument("--by-family", action="store_true",
                   help="print the held-out trees per bark, background and lighting family (needs --heldout)")
    p.add_argument("--by-family-out", metavar="PATH",
                   help="write those tables as markdown to PATH (e.g. beside the evidence file; needs --heldout)")


def _overrides(args) -> dict | None:
    """Config overrides for the candidate models named on the command line (absolute paths; a
    missing file is an error before anything runs)."""
    from runtime.errors import InputError

    out: dict = {}
    for flag, value, keys in (("--yolo-model", args.yolo_model, (("holes", "yolov7", "model"),
                                                                 ("holes", "fusion", "yolov7_model"))),
                              ("--seg-model", args.seg_model, (("segmentation", "model"),))):
        if value is None:
            continue
        path = Path(value)
        if not path.is_file():
            raise InputError(f"{flag} {value}: no such model file")
        for *section, key in keys:
            node = out
            for name in section:
                node = node.setdefault(name, {})
            node[key] = str(path.resolve())
    return out or None


def _family_truth(args, heldout: Sequence[str], train: Sequence[str]):
    """The held-out (and training) campaigns' families when --by-family[-out] asks for them, read
    before the pipeline runs so that a campaign without family truth fails at once; else None."""
    if not (args.by_family or args.by_family_out):
        return None
    from calib.family_verdicts import campaign_families, families_in
    from runtime.errors import InputError

    if not heldout:
        raise InputError("--by-family and --by-family-out need held-out campaigns (--heldout DIR...)")
    return campaign_families(heldout), (families_in(campaign_families(train).values()) if train else None)


def _print_families(args, evaluation: dict, truth, heading: str) -> None:
    if truth is None or not evaluation:
        return
    from calib.family_verdicts import report

    text = report(evaluation, truth[0], truth[1], heading)
    if args.by_family:
        print()
        print(text, end="")
    if args.by_family_out:
        _write_text(Path(args.by_family_out), text)


def _families(args) -> int:
    """``barkscan calib families``: the tables from the evaluation in a calibration's evidence."""
    from calib.family_verdicts import campaign_families, families_in, report
    from offline.classifier_evidence import load_evidence
    from runtime.errors import InputError

    path = Path(args.calibration)
    if not path.is_file():
        raise InputError(f"{path}: no such calibration file")
    evidence = load_evidence(path)
    names = args.detector or [d for d, ev in evidence.items() if ev.evaluation]
    truth = campaign_families(args.heldout)
    in_train = families_in(campaign_families(args.campaign).values()) if args.campaign else None
    parts = []
    for det in names:
        ev = evidence.get(det)
        if ev is None or not ev.evaluation:
            raise InputError(f"{path}: no held-out evaluation for detector {det!r} in its evidence (have: "
                             f"{', '.join(d for d, e in evidence.items() if e.evaluation) or 'none'})")
        parts.append(report(ev.evaluation, truth, in_train, det))
    if not parts:
        raise InputError(f"{path}: its evidence holds no held-out evaluation; fit with --heldout first")
    text = "\n".join(parts)
    print(text, end="")
    if args.out:
        _write_text(Path(args.out), text)
    return 0


def _write_text(out: Path, text: str) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    print(f"wrote {out}")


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
    from calib.fit_classifier import print_evaluation, run_fit

    if args.what == "families":
        return _families(args)
    if args.what == "density":
        from calib.fit_density import main as density_main

        return density_main([args.calibration, *(["--detector", *args.detector] if args.detector else []),
                             *(["--check"] if args.check else [])])
    overrides = _overrides(args)
    if args.what == "score":
        from calib.fit_classifier import run_score

        truth = _family_truth(args, args.heldout, ())
        progress = _progress(args.heldout)
        try:
            res = run_score(args.heldout, args.config, args.detector, args.store, progress.step, overrides)
        finally:
            progress.close()
        print(f"{res['calibration']}: detector {res['detector']}, {len(res['test'])} held-out trees, "
              f"fits unchanged (min_hole_score {res['fits']['min_hole_score']})")
        for kind, fit in res["fits"].items():  # a fit refused when it was made is not scored
            if isinstance(fit, dict) and "refused" in fit:
                print(f"{kind}  refused when fitted: {' '.join(str(fit['refused']).split())}")
        print_evaluation(res["evaluation"])
        from calib.fit_classifier import density_coverage

        cov = density_coverage(res["fits"], res["test"])
        if cov is not None:
            print(f"true density: the 90 % interval covers {cov['all']} held-out infested trees ({cov})")
        _print_families(args, res["evaluation"], truth, res["detector"])
        return 0
    truth = _family_truth(args, args.heldout, args.campaign)
    progress = _progress([*args.campaign, *args.heldout])
    try:
        res = run_fit(args.campaign, args.heldout, args.out, args.config, args.detector, args.store, progress.step,
                      overrides)
    finally:
        progress.close()
    fits = res["fits"]
    pg, fn = fits["poisson-gamma"], fits["folded-normal"]
    print(f"trained on {len(res['train'])} trees")
    if "refused" in fn:  # a pair that cannot be shown monotone is stored with its reason, not used
        print(f"folded-normal  refused: {fn['refused']}")
    else:
        print(f"folded-normal  healthy c={fn['healthy']['c']:.3g} loc={fn['healthy']['loc']:.3g} "
              f"scale={fn['healthy']['scale']:.3g}; infested c={fn['infested']['c']:.3g} "
              f"loc={fn['infested']['loc']:.3g} scale={fn['infested']['scale']:.3g}")
    print(f"poisson-gamma  healthy rate {pg['healthy']['mean_per_m2']:.3g}/m2 (shape {pg['healthy']['shape']:.3g}); "
          f"infested rate {pg['infested']['mean_per_m2']:.3g}/m2 (shape {pg['infested']['shape']:.3g}); "
          f"hard light: false-hole rate of both classes x exp({pg.get('sun_gain', 0.0):.3g} x "
          f"min(shadow%, {pg.get('sun_cap_pct', 3.0):.3g}))")
    print_evaluation(res["evaluation"])
    print("wrote " + ", ".join(str(f) for f in res["files"]))
    if truth is not None:
        from runtime.config import load_config

        _print_families(args, res["evaluation"], truth, args.detector or load_config(args.config).holes.detector)
    return 0
