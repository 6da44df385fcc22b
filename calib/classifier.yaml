# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot; density = the detector's recall and false holes per light class, from which
# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The
# training and held-out trees and scores they came from are in the evidence file named below.
# This file (the default): yolov7 = the fit for holes.yolov7.model: models/holes-yolov7-tiny-p3-int8.onnx (the
# P3-only file's int8 copy, 4.5 px holes; fitted 2026-12-25); fusion = the fit for holes.fusion.yolov7_model:
# models/holes-yolov7-tiny.onnx (fitted 2026-12-24: the fusion keeps that file; its fit with the P3 file called
# 1 of 80 held-out trees wrongly); mser fitted 2026-12-18. Campaigns 121-130, held out 221-228 for every block.
# The P3 file in fp32: calib/p3/. The three-head file (the default until 2026-12-25): calib/tiny/.
# yolov7 refitted 2026-12-25 for the full-envelope P3 int8 copy (renders over 1-4 m; same campaigns).
format: barkscan-classifier
version: 4
evidence: classifier_evidence.json
detectors:
  mser:
    min_hole_score: 0.5
    folded-normal:
      healthy:
        c: 0.0072397892367013755
        loc: -1.670658286687368e-11
        scale: 2.488893111691741
      infested:
        c: 0.011484137020670918
        loc: 0.6065999998273689
        scale: 49.82782858005008
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 136.30891991390632
        mean_per_m2: 0.03668138521791556
      infested:
        shape: 0.9003321275799328
        rate_m2: 0.025018894848702383
        mean_per_m2: 35.98608703639957
      sun_gain: 3.0
      sun_cap_pct: 2.0
      healthy_floor_per_m2: 0.00883065344825591
    fitted:
      date: '2026-12-18'
      detector: mser
      segmentation_model: trunk-lraspp-mnv3.onnx
      train_campaigns:
      - train_121
      - train_122
      - train_123
      - train_124
      - train_125
      - train_126
      - train_127
      - train_128
      - train_129
      - train_130
      heldout_campaigns:
      - test_221
      - test_222
      - test_223
      - test_224
      - test_225
      - test_226
      - test_227
      - test_228
      min_hole_score_loo_log_loss:
        '0.0': 0.19332
        '0.3': 0.19332
        '0.35': 0.19332
        '0.4': 0.19332
        '0.45': 0.17898
        '0.5': 0.13215
        '0.55': 0.16757
        '0.6': 0.23063
        '0.65': 0.40207
        '0.7': 0.43557
        '0.75': 0.61396
        '0.8': 0.68405
        '0.85': 0.6932
        '0.9': 0.6932
      train_trees:
        healthy: 50
        infested: 50
      refit: from classifier_evidence.json (no detector run); training trees counted at min_hole_score 0.5, the cut of the
        fit before (its min_hole_score_loo_log_loss, if any, is of that fit's model)
      density_heldout_coverage_90:
        all: 38/40
        light=soft: 22/24
        light=sun: 16/16
        lighting=dappled: 5/5
        lighting=direct_sun: 16/16
        lighting=overcast: 10/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 0
        truth_above_interval: 2
        median_hi_over_lo: 17.21
        median_estimate_over_truth: 0.92
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.4380250694960385
        false_per_m2: 0.041982054753902626
        shape: 1.7471631341240377
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.7976
        recall_log_se: 0.1267
      sun:
        recall: 0.32241133628328633
        false_per_m2: 2.916659309327868
        shape: 2.5956667120287453
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.8752
        recall_log_se: 0.1935
  yolov7:
    min_hole_score: 0.65
    folded-normal:
      healthy:
        c: 0.0
        loc: 0.0
        scale: 0.05
      infested:
        c: 0.15639271029975976
        loc: 0.5764999996725724
        scale: 47.31845782035703
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 725.634115357105
        mean_per_m2: 0.006890524982469104
      infested:
        shape: 1.0040846298019523
        rate_m2: 0.02794663742716692
        mean_per_m2: 35.928638370850365
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.006890518091951011
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.4547404472160393
        false_per_m2: 0.008347159986492958
        shape: 1.953096394862139
        healthy_trees: 30
        infested_trees: 36
        trees_shape: 2.0109
        recall_log_se: 0.1214
      sun:
        recall: 0.2751059996322694
        false_per_m2: 0.011310299305581552
        shape: 2.675376701759775
        healthy_trees: 20
        infested_trees: 14
        trees_shape: 2.8885
        recall_log_se: 0.1661
    fitted:
      date: '2026-12-25'
      detector: yolov7
      segmentation_model: trunk-lraspp-mnv3.onnx
      hole_model: holes-yolov7-tiny-p3-int8.onnx
      train_campaigns:
      - train_121
      - train_122
      - train_123
      - train_124
      - train_125
      - train_126
      - train_127
      - train_128
      - train_129
      - train_130
      heldout_campaigns:
      - test_221
      - test_222
      - test_223
      - test_224
      - test_225
      - test_226
      - test_227
      - test_228
      min_hole_score_loo_log_loss:
        '0.0': 0.16059
        '0.3': 0.16059
        '0.35': 0.16059
        '0.4': 0.16059
        '0.45': 0.1111
        '0.5': 0.05554
        '0.55': 0.0623
        '0.6': 0.03694
        '0.65': 0.01173
        '0.7': 0.09464
        '0.75': 0.172
        '0.8': 0.40086
        '0.85': .inf
        '0.9': .inf
      train_trees:
        healthy: 50
        infested: 50
      density_heldout_coverage_90:
        all: 35/40
        light=soft: 19/24
        light=sun: 16/16
        lighting=dappled: 4/5
        lighting=direct_sun: 16/16
        lighting=overcast: 8/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 2
        truth_above_interval: 3
        median_hi_over_lo: 14.03
        median_estimate_over_truth: 1.071
  fusion:
    min_hole_score: 0.85
    folded-normal:
      healthy:
        c: 0.008773952715237055
        loc: -3.0097341647567456e-11
        scale: 0.17019968197827479
      infested:
        c: 0.00042471742583735823
        loc: 0.6208999999998709
        scale: 51.52717146205973
    poisson-gamma:
      healthy:
        shape: 1.0
        rate_m2: 117.10780953885875
        mean_per_m2: 0.008539140164415591
      infested:
        shape: 0.9501626422174774
        rate_m2: 0.024922802912402064
        mean_per_m2: 38.12422886611434
      sun_gain: 2.0
      sun_cap_pct: 1.0
      healthy_floor_per_m2: 0.007410610446903177
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.48253344496834
        false_per_m2: 0.008347159986492958
        shape: 1.6787783984704128
        healthy_trees: 30
        infested_trees: 36
        trees_shape: 1.7279
        recall_log_se: 0.1302
      sun:
        recall: 0.3018536812355086
        false_per_m2: 0.07917146653107686
        shape: 2.2375933161055612
        healthy_trees: 20
        infested_trees: 14
        trees_shape: 2.4126
        recall_log_se: 0.1801
    fitted:
      date: '2026-12-24'
      detector: fusion
      segmentation_model: trunk-lraspp-mnv3.onnx
      hole_model: holes-yolov7-tiny.onnx
      train_campaigns:
      - train_121
      - train_122
      - train_123
      - train_124
      - train_125
      - train_126
      - train_127
      - train_128
      - train_129
      - train_130
      heldout_campaigns:
      - test_221
      - test_222
      - test_223
      - test_224
      - test_225
      - test_226
      - test_227
      - test_228
      min_hole_score_loo_log_loss:
        '0.0': 0.11192
        '0.3': 0.11192
        '0.35': 0.11192
        '0.4': 0.11192
        '0.45': 0.11192
        '0.5': 0.11192
        '0.55': 0.11192
        '0.6': 0.10639
        '0.65': 0.09627
        '0.7': 0.09294
        '0.75': 0.09751
        '0.8': 0.08479
        '0.85': 0.05858
        '0.9': 0.13891
      train_trees:
        healthy: 50
        infested: 50
      density_heldout_coverage_90:
        all: 38/40
        light=soft: 22/24
        light=sun: 16/16
        lighting=dappled: 5/5
        lighting=direct_sun: 16/16
        lighting=overcast: 10/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 0
        truth_above_interval: 2
        median_hi_over_lo: 18.2
        median_estimate_over_truth: 1.021
