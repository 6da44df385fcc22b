# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot; density = the detector's recall and false holes per light class, from which
# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The
# training and held-out trees and scores they came from are in the evidence file named below.
# This file: the fits for holes.yolov7.model: models/holes-yolov7-tiny-int8.onnx (refitted 2026-12-18,
# campaigns 121-130, held out 221-228); select it with classifier.calibration: calib/int8/classifier.yaml.
# MSER's block is calib/classifier.yaml's.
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
    min_hole_score: 0.7
    folded-normal:
      healthy:
        c: 0.0
        loc: 0.0
        scale: 0.05
      infested:
        c: 0.0014246995558504997
        loc: 0.5557999999990151
        scale: 55.723292333037605
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 738.4132135933507
        mean_per_m2: 0.0067712764451606
      infested:
        shape: 0.9556802486943516
        rate_m2: 0.023142902023436898
        mean_per_m2: 41.294745478615035
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.006771269673890925
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.5181221355674068
        false_per_m2: 0.00834484114743702
        shape: 1.772384310327997
        healthy_trees: 30
        infested_trees: 36
        trees_shape: 1.8242
        recall_log_se: 0.1266
      sun:
        recall: 0.3103193101673072
        false_per_m2: 0.01130469266836418
        shape: 2.410218960971358
        healthy_trees: 20
        infested_trees: 14
        trees_shape: 2.598
        recall_log_se: 0.1732
    fitted:
      date: '2026-12-18'
      detector: yolov7
      segmentation_model: trunk-lraspp-mnv3.onnx
      hole_model: holes-yolov7-tiny-int8.onnx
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
        '0.0': 0.11394
        '0.3': 0.11394
        '0.35': 0.11394
        '0.4': 0.11394
        '0.45': 0.09751
        '0.5': 0.06998
        '0.55': 0.06977
        '0.6': 0.03053
        '0.65': 0.03444
        '0.7': 0.00816
        '0.75': 0.07054
        '0.8': 0.18924
        '0.85': 0.28943
        '0.9': .inf
      train_trees:
        healthy: 50
        infested: 50
      density_heldout_coverage_90:
        all: 34/40
        light=soft: 19/24
        light=sun: 15/16
        lighting=dappled: 4/5
        lighting=direct_sun: 15/16
        lighting=overcast: 8/11
        lighting=overexposed: 3/4
        lighting=underexposed: 4/4
        truth_below_interval: 3
        truth_above_interval: 3
        median_hi_over_lo: 16.47
        median_estimate_over_truth: 0.988
  fusion:
    min_hole_score: 0.85
    folded-normal:
      healthy:
        c: 0.0
        loc: 0.0
        scale: 0.05
      infested:
        c: 0.002427293047244268
        loc: 0.5557999999945261
        scale: 51.464975627962374
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 690.8793601978986
        mean_per_m2: 0.007237153529333655
      infested:
        shape: 0.9599654723073423
        rate_m2: 0.025190703570928123
        mean_per_m2: 38.10792618810422
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.00723714629218736
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.4820975399577924
        false_per_m2: 0.00834484114743702
        shape: 1.7180356938489092
        healthy_trees: 30
        infested_trees: 36
        trees_shape: 1.7684
        recall_log_se: 0.1287
      sun:
        recall: 0.2956230312491592
        false_per_m2: 0.01130469266836418
        shape: 2.312514424936255
        healthy_trees: 20
        infested_trees: 14
        trees_shape: 2.4931
        recall_log_se: 0.177
    fitted:
      date: '2026-12-18'
      detector: fusion
      segmentation_model: trunk-lraspp-mnv3.onnx
      hole_model: holes-yolov7-tiny-int8.onnx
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
        '0.0': 0.10324
        '0.3': 0.10324
        '0.35': 0.10324
        '0.4': 0.10324
        '0.45': 0.10324
        '0.5': 0.10324
        '0.55': 0.10324
        '0.6': 0.09757
        '0.65': 0.07942
        '0.7': 0.05063
        '0.75': 0.04714
        '0.8': 0.05706
        '0.85': 0.01238
        '0.9': 0.14023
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
        median_hi_over_lo: 17.41
        median_estimate_over_truth: 1.034
