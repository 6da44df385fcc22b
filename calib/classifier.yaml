# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5) and Gamma hole-rate distributions
# (poisson-gamma) for healthy and infested trees, as the service loads them at boot. The training
# trees and held-out scores they came from are in the evidence file named below.
format: barkscan-classifier
version: 2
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
        rate_m2: 136.30892127101416
        mean_per_m2: 0.03668138485271132
      infested:
        shape: 0.839345229198263
        rate_m2: 0.023190535211210627
        mean_per_m2: 36.19343933004668
      sun_gain: 3.0
      sun_cap_pct: 2.0
    fitted:
      date: '2026-12-13'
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
        rate_m2: 677.7348680600621
        mean_per_m2: 0.007377516246599386
      infested:
        shape: 0.7981564021467079
        rate_m2: 0.019002091311529582
        mean_per_m2: 42.00360839558874
      sun_gain: 0.0
      sun_cap_pct: 0.5
    fitted:
      date: '2026-12-13'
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
        rate_m2: 2128.5365958088732
        mean_per_m2: 0.002349031729050414
      infested:
        shape: 0.7950039719029751
        rate_m2: 0.02084111641337636
        mean_per_m2: 38.145939792012356
      sun_gain: 0.0
      sun_cap_pct: 0.5
    fitted:
      date: '2026-12-13'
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
