# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot. The training and held-out trees and scores they came from are in the evidence
# file named below.
format: barkscan-classifier
version: 3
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
