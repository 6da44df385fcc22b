# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5; or why they are refused) and Gamma
# hole-rate distributions (poisson-gamma: healthy = the false holes of every tree in soft light, with
# their hard-light term and floor; infested = the true holes of an infested tree), as the service
# loads them at boot; density = the detector's recall and false holes per light class, from which
# the runtime estimates a tree's true hole density with a 90 % interval (calib/fit_density.py). The
# training and held-out trees and scores they came from are in the evidence file named below.
# This file (the default): yolov7 = the fit for holes.yolov7.model: models/holes-yolov7-tiny-p3-int8.onnx (the
# P3-only file's int8 copy, 4.5 px holes); fusion = the fit for holes.fusion.yolov7_model: models/holes-yolov7-tiny.onnx
# (the fusion keeps the three-head file); mser. The P3 file in fp32: calib/p3/. The three-head file: calib/tiny/;
# its int8 copy: calib/int8/.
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
    min_hole_score: 0.65
    folded-normal:
      refused: 'one hole on 2 m2 (hpa 0.5) would read above the prior (healthy pdf 3.08e-21 < infested pdf 0.0166): one stray
        detection would flip a large healthy tree'
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 664.9099249386626
        mean_per_m2: 0.007519815560673493
      infested:
        shape: 0.9661557730171406
        rate_m2: 0.02679236737731211
        mean_per_m2: 36.060858654666156
      sun_gain: 0.0
      sun_cap_pct: 0.5
      healthy_floor_per_m2: 0.007519808040865455
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.44597179774658313
        false_per_m2: 0.008352403262047796
        shape: 2.0339621386868196
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 2.0927
        recall_log_se: 0.1174
      sun:
        recall: 0.2714070619637851
        false_per_m2: 0.01128834948639703
        shape: 1.9983885523844915
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.1666
        recall_log_se: 0.1971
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
        '0.0': 0.11242
        '0.3': 0.11242
        '0.35': 0.11242
        '0.4': 0.11242
        '0.45': 0.10483
        '0.5': 0.09188
        '0.55': 0.08921
        '0.6': 0.03081
        '0.65': 0.02685
        '0.7': 0.07911
        '0.75': 0.09561
        '0.8': 0.39029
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
        median_hi_over_lo: 13.84
        median_estimate_over_truth: 1.066
      segmentation_model_sha256: 6326d1320eae6c08e7415a915642f4dab81a43cf611b9fc97dadfe25d6b971a2
      hole_model_sha256: 2ba1725f374f1aaffc4047c7a77071071266c9f4e9bc246ffc85ead13300a573
  fusion:
    min_hole_score: 0.8
    folded-normal:
      healthy:
        c: 0.00020622503449735022
        loc: -5.713358906352467e-13
        scale: 0.24802073280389153
      infested:
        c: 0.00892167893770229
        loc: 1.2175999999806686
        scale: 62.7712729437691
    poisson-gamma:
      healthy:
        shape: 1.0
        rate_m2: 125.54652547800237
        mean_per_m2: 0.007965174633010573
      infested:
        shape: 1.0184791742499393
        rate_m2: 0.021681319390136927
        mean_per_m2: 46.97496291269326
      sun_gain: 3.0
      sun_cap_pct: 1.0
      healthy_floor_per_m2: 0.005068742765481254
    density:
      hard_light_pct: 0.45
      soft:
        recall: 0.5909570781441353
        false_per_m2: 0.008352403262047796
        shape: 2.036500314984062
        healthy_trees: 30
        infested_trees: 37
        trees_shape: 2.0944
        recall_log_se: 0.1165
      sun:
        recall: 0.3523144773680784
        false_per_m2: 0.1467485433231614
        shape: 2.474659156880795
        healthy_trees: 20
        infested_trees: 13
        trees_shape: 2.6849
        recall_log_se: 0.1779
    fitted:
      date: '2026-12-25'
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
        '0.0': 0.09853
        '0.3': 0.09853
        '0.35': 0.09853
        '0.4': 0.09853
        '0.45': 0.09853
        '0.5': 0.09853
        '0.55': 0.09853
        '0.6': 0.09518
        '0.65': 0.08046
        '0.7': 0.06278
        '0.75': 0.05303
        '0.8': 0.04677
        '0.85': 0.07379
        '0.9': 0.14307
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
        median_hi_over_lo: 13.14
        median_estimate_over_truth: 1.056
      segmentation_model_sha256: 6326d1320eae6c08e7415a915642f4dab81a43cf611b9fc97dadfe25d6b971a2
      hole_model_sha256: 438681f130b9a724fb45802b535f1475cc1be1c42906a70519cffcc42b6b01f4
