# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot; density = the detector's recall and false holes per light class, from which
# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The
# training and held-out trees and scores they came from are in the evidence file named below.
# This file: the fits for holes.yolov7.model: models/holes-yolov7-tiny-int8.onnx (the three-head file's int8 copy;
# the fusion block with that file as holes.fusion.yolov7_model); select it with classifier.calibration:
# calib/int8/classifier.yaml. MSER's block is calib/classifier.yaml's.
# Every block refitted 2026-12-25 with the trunk model of 2026-12-25 (models/trunk-lraspp-mnv3.onnx, sha256 in each
# fitted block with the hole model's), campaigns 121-130, held out 221-228.
format: barkscan-classifier
version: 4
evidence: classifier_evidence.json
detectors:
  mser:
    min_hole_score: 0.5
    folded-normal:
      healthy:
        c: 0.01111784886080983
        loc: -1.6659644382330353e-10
        scale: 2.669916629576165
      infested:
        c: 0.0009837991236149725
        loc: 0.6087999999204619
        scale: 49.58089816550734
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 135.71209884887557
        mean_per_m2: 0.036842698937018366
      infested:
        shape: 0.9345798481902252
        rate_m2: 0.026193721048363677
        mean_per_m2: 35.67953733891537
      sun_gain: 3.0
      sun_cap_pct: 2.0
      healthy_floor_per_m2: 0.008195665125708075
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.43777005700287835
        false_per_m2: 0.02505720978614339
        shape: 1.8260093493653464
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.8787
        recall_log_se: 0.124
      sun:
        recall: 0.32060981581917
        false_per_m2: 3.013989312868007
        shape: 2.267571158547989
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.5126
        recall_log_se: 0.2074
    fitted:
      date: '2026-12-25'
      detector: mser
      segmentation_model: trunk-lraspp-mnv3.onnx
      segmentation_model_sha256: 6326d1320eae6c08e7415a915642f4dab81a43cf611b9fc97dadfe25d6b971a2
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
        '0.0': 0.20382
        '0.3': 0.20382
        '0.35': 0.20382
        '0.4': 0.20382
        '0.45': 0.17488
        '0.5': 0.14097
        '0.55': 0.16348
        '0.6': 0.23557
        '0.65': 0.37824
        '0.7': 0.51025
        '0.75': .inf
        '0.8': .inf
        '0.85': .inf
        '0.9': .inf
      train_trees:
        healthy: 50
        infested: 50
      density_heldout_coverage_90:
        all: 37/40
        light=soft: 21/24
        light=sun: 16/16
        lighting=dappled: 5/5
        lighting=direct_sun: 16/16
        lighting=overcast: 9/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 0
        truth_above_interval: 3
        median_hi_over_lo: 16.13
        median_estimate_over_truth: 0.913
  yolov7:
    min_hole_score: 0.7
    folded-normal:
      healthy:
        c: 0.0
        loc: 0.0
        scale: 0.05
      infested:
        c: 0.015918088002915484
        loc: 0.608799999730669
        scale: 56.359461385441605
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 775.3975514068202
        mean_per_m2: 0.006448305119004301
      infested:
        shape: 0.9701185707270014
        rate_m2: 0.02319607266293295
        mean_per_m2: 41.82253542761311
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.006448298670705632
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.5231345827933961
        false_per_m2: 0.008352403262047796
        shape: 1.8089905188529443
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.8605
        recall_log_se: 0.1237
      sun:
        recall: 0.3143546702084688
        false_per_m2: 0.01128834948639703
        shape: 2.3134875103270565
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.5085
        recall_log_se: 0.1833
    fitted:
      date: '2026-12-25'
      detector: yolov7
      segmentation_model: trunk-lraspp-mnv3.onnx
      segmentation_model_sha256: 6326d1320eae6c08e7415a915642f4dab81a43cf611b9fc97dadfe25d6b971a2
      hole_model: holes-yolov7-tiny-int8.onnx
      hole_model_sha256: fc0135a2a2802029797cb37b4d5f3a72fb9913a87748b0c4aac24bc278bc9bb6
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
        '0.0': 0.10704
        '0.3': 0.10704
        '0.35': 0.10704
        '0.4': 0.10704
        '0.45': 0.09386
        '0.5': 0.0833
        '0.55': 0.08879
        '0.6': 0.07359
        '0.65': 0.04378
        '0.7': 0.01323
        '0.75': 0.0461
        '0.8': 0.14456
        '0.85': 0.25007
        '0.9': 0.64333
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
        median_hi_over_lo: 15.9
        median_estimate_over_truth: 0.996
  fusion:
    min_hole_score: 0.85
    folded-normal:
      healthy:
        c: 0.00047608021698043507
        loc: -1.4505220736447192e-13
        scale: 0.06127773186364492
      infested:
        c: 0.0017694153081722344
        loc: 0.608799999997419
        scale: 51.72435753404057
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 678.5993312071727
        mean_per_m2: 0.007368118078020219
      infested:
        shape: 0.9549993706971931
        rate_m2: 0.02490355626099463
        mean_per_m2: 38.34791146648271
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.007282029542801643
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.48113622171324233
        false_per_m2: 0.008352403262047796
        shape: 1.7295756693002777
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.7789
        recall_log_se: 0.1266
      sun:
        recall: 0.297473959091611
        false_per_m2: 0.03386504845919109
        shape: 2.032831581096173
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.2036
        recall_log_se: 0.1952
    fitted:
      date: '2026-12-25'
      detector: fusion
      segmentation_model: trunk-lraspp-mnv3.onnx
      segmentation_model_sha256: 6326d1320eae6c08e7415a915642f4dab81a43cf611b9fc97dadfe25d6b971a2
      hole_model: holes-yolov7-tiny-int8.onnx
      hole_model_sha256: fc0135a2a2802029797cb37b4d5f3a72fb9913a87748b0c4aac24bc278bc9bb6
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
        '0.0': 0.09994
        '0.3': 0.09994
        '0.35': 0.09994
        '0.4': 0.09994
        '0.45': 0.09994
        '0.5': 0.09994
        '0.55': 0.09994
        '0.6': 0.10196
        '0.65': 0.09233
        '0.7': 0.08246
        '0.75': 0.07244
        '0.8': 0.07114
        '0.85': 0.02317
        '0.9': 0.08825
      train_trees:
        healthy: 50
        infested: 50
      density_heldout_coverage_90:
        all: 36/40
        light=soft: 20/24
        light=sun: 16/16
        lighting=dappled: 5/5
        lighting=direct_sun: 16/16
        lighting=overcast: 8/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 1
        truth_above_interval: 3
        median_hi_over_lo: 17.25
        median_estimate_over_truth: 1.025
