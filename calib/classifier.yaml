# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot; density = the detector's recall and false holes per light class, from which
# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The
# training and held-out trees and scores they came from are in the evidence file named below.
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
        c: 0.00047608021698043507
        loc: -1.12723040324109e-13
        scale: 0.05
      infested:
        c: 0.15202595278963826
        loc: 0.8342999998273986
        scale: 56.90102739209888
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 677.7346649432702
        mean_per_m2: 0.0073775184576378786
      infested:
        shape: 0.9627680692338731
        rate_m2: 0.02247452776932306
        mean_per_m2: 42.83818904297592
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.006419316833782126
    fitted:
      date: '2026-12-18'
      detector: yolov7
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
        '0.0': 0.11359
        '0.3': 0.11359
        '0.35': 0.11359
        '0.4': 0.11359
        '0.45': 0.10335
        '0.5': 0.09639
        '0.55': 0.09636
        '0.6': 0.07126
        '0.65': 0.04729
        '0.7': 0.0236
        '0.75': 0.05532
        '0.8': 0.12322
        '0.85': 0.22417
        '0.9': 0.41494
      train_trees:
        healthy: 50
        infested: 50
      refit: from classifier_evidence.json (no detector run); training trees counted at min_hole_score 0.7, the cut of the
        fit before (its min_hole_score_loo_log_loss, if any, is of that fit's model)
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
        median_hi_over_lo: 17.69
        median_estimate_over_truth: 0.998
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.5349469147848429
        false_per_m2: 0.025189232852341575
        shape: 1.702071279340092
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.7504
        recall_log_se: 0.1274
      sun:
        recall: 0.3343612677147247
        false_per_m2: 0.011261232854547753
        shape: 2.273807041037248
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.4642
        recall_log_se: 0.1843
  fusion:
    min_hole_score: 0.85
    folded-normal:
      healthy:
        c: 0.0
        loc: 0.0
        scale: 0.05
      infested:
        c: 0.009591163868764442
        loc: 0.5561999990623496
        scale: 52.333658594575056
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 699.8165862717993
        mean_per_m2: 0.007144729202028468
      infested:
        shape: 0.9571149988600423
        rate_m2: 0.024602252947604975
        mean_per_m2: 38.903550861719644
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.00714472205730641
    fitted:
      date: '2026-12-18'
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
        '0.0': 0.09809
        '0.3': 0.09809
        '0.35': 0.09809
        '0.4': 0.09809
        '0.45': 0.09809
        '0.5': 0.09809
        '0.55': 0.09809
        '0.6': 0.09403
        '0.65': 0.09772
        '0.7': 0.068
        '0.75': 0.06718
        '0.8': 0.0382
        '0.85': 0.01493
        '0.9': 0.09505
      train_trees:
        healthy: 50
        infested: 50
      refit: from classifier_evidence.json (no detector run); training trees counted at min_hole_score 0.85, the cut of the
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
        median_hi_over_lo: 18.12
        median_estimate_over_truth: 1.002
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.4923822741143208
        false_per_m2: 0.008396410950780524
        shape: 1.6824382456837617
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 1.7304
        recall_log_se: 0.1283
      sun:
        recall: 0.30295033970247837
        false_per_m2: 0.011261232854547753
        shape: 2.0163483964994002
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.1848
        recall_log_se: 0.1956
