# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5) and Gamma hole-rate distributions
# (poisson-gamma) for healthy and infested trees, the training trees, and held-out scores.
format: barkscan-classifier
version: 1
detectors:
  yolov7:
    min_hole_score: 0.4
    folded-normal:
      healthy:
        c: 0.00048483558690018815
        loc: -1.9952524427905537e-14
        scale: 2.2837494024079943
      infested:
        c: 0.06208257260207056
        loc: 2.0516999999563366
        scale: 76.862070182661
    poisson-gamma:
      healthy:
        shape: 0.9143623031588558
        rate_m2: 1.4936715793628585
        mean_per_m2: 0.6121575289990365
      infested:
        shape: 0.8095514102855722
        rate_m2: 0.014537217350028775
        mean_per_m2: 55.68819608272348
      sun_gain: 1.0
    fitted:
      date: '2026-12-12'
      detector: yolov7
      segmentation_model: trunk-lraspp-mnv3.onnx
      train_campaigns:
      - train_131
      - train_132
      - train_133
      - train_134
      - train_135
      - train_136
      heldout_campaigns:
      - test_231
      - test_232
      - test_233
      - test_234
      min_hole_score_loo_log_loss:
        '0.0': 0.17679
        '0.3': 0.17679
        '0.35': 0.17679
        '0.4': 0.17679
        '0.45': 0.21224
        '0.5': 0.22165
        '0.55': 0.2121
        '0.6': 0.29377
      train_trees:
        healthy: 30
        infested: 30
    trees:
    - campaign: train_131
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.066146
      frame_area_m2:
      - 0.164716
      - 0.245014
      - 0.227427
      - 0.428988
      frame_shadow:
      - 6.0e-05
      - 7.0e-05
      - 6.0e-05
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.13111
      frame_area_m2:
      - 0.684783
      - 0.374087
      - 0.742495
      - 0.329746
      frame_shadow:
      - 0.01845
      - 0.00795
      - 0.01307
      - 0.01785
      holes: 4
      hpa_per_m2: 1.877
    - campaign: train_131
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 178.22
      images: 4
      frames: 4
      area_m2: 2.75472
      frame_area_m2:
      - 0.858732
      - 0.201284
      - 0.849209
      - 0.845496
      frame_shadow:
      - 0.02384
      - 0.00995
      - 0.00646
      - 0.01788
      holes: 188
      hpa_per_m2: 68.2465
    - campaign: train_131
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 93.85
      images: 4
      frames: 4
      area_m2: 1.604712
      frame_area_m2:
      - 0.549554
      - 0.483172
      - 0.238808
      - 0.333178
      frame_shadow:
      - 5.0e-05
      - 0.00021
      - 0.00049
      - 0.00024
      holes: 66
      hpa_per_m2: 41.1289
    - campaign: train_131
      tree_id: tree_04
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.606777
      frame_area_m2:
      - 0.184351
      - 0.334016
      - 0.669562
      - 0.418847
      frame_shadow:
      - 0.01854
      - 0.01553
      - 0.01082
      - 0.00866
      holes: 2
      hpa_per_m2: 1.2447
    - campaign: train_131
      tree_id: tree_05
      state: infested
      lighting: overcast
      density_per_m2: 92.04
      images: 4
      frames: 4
      area_m2: 2.100652
      frame_area_m2:
      - 0.574093
      - 0.564428
      - 0.447204
      - 0.514926
      frame_shadow:
      - 0.0001
      - 5.0e-05
      - 5.0e-05
      - 6.0e-05
      holes: 32
      hpa_per_m2: 15.2334
    - campaign: train_131
      tree_id: tree_06
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.626259
      frame_area_m2:
      - 0.340058
      - 0.357883
      - 0.31933
      - 0.608988
      frame_shadow:
      - 6.0e-05
      - 0.0
      - 6.0e-05
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_07
      state: infested
      lighting: overcast
      density_per_m2: 70.48
      images: 4
      frames: 4
      area_m2: 2.202054
      frame_area_m2:
      - 0.701973
      - 0.295969
      - 0.626051
      - 0.578061
      frame_shadow:
      - 0.00075
      - 0.00032
      - 0.00014
      - 0.00017
      holes: 35
      hpa_per_m2: 15.8943
    - campaign: train_131
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.953064
      frame_area_m2:
      - 0.418138
      - 0.633808
      - 0.485567
      - 0.415551
      frame_shadow:
      - 0.00191
      - 0.00045
      - 0.0008
      - 0.00132
      holes: 5
      hpa_per_m2: 2.5601
    - campaign: train_131
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 277.0
      images: 4
      frames: 4
      area_m2: 0.86976
      frame_area_m2:
      - 0.152541
      - 0.154439
      - 0.199269
      - 0.363512
      frame_shadow:
      - 0.00111
      - 0.00052
      - 0.00069
      - 0.00027
      holes: 140
      hpa_per_m2: 160.9639
    - campaign: train_132
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 18.91
      images: 4
      frames: 4
      area_m2: 1.240659
      frame_area_m2:
      - 0.186413
      - 0.21554
      - 0.275807
      - 0.562898
      frame_shadow:
      - 0.00137
      - 0.00018
      - 0.00339
      - 0.0028
      holes: 15
      hpa_per_m2: 12.0903
    - campaign: train_132
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.510662
      frame_area_m2:
      - 0.517122
      - 0.559242
      - 0.503035
      - 0.931264
      frame_shadow:
      - 0.00081
      - 0.00033
      - 0.00097
      - 0.0
      holes: 3
      hpa_per_m2: 1.1949
    - campaign: train_132
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.407943
      frame_area_m2:
      - 0.271591
      - 0.387764
      - 0.552357
      - 0.19623
      frame_shadow:
      - 1.0e-05
      - 7.0e-05
      - 6.0e-05
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_132
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 39.34
      images: 4
      frames: 4
      area_m2: 1.863306
      frame_area_m2:
      - 0.269518
      - 0.325221
      - 0.612853
      - 0.655714
      frame_shadow:
      - 0.0109
      - 0.00852
      - 0.01524
      - 0.02543
      holes: 61
      hpa_per_m2: 32.7375
    - campaign: train_132
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 137.07
      images: 4
      frames: 4
      area_m2: 2.084392
      frame_area_m2:
      - 0.424239
      - 0.293891
      - 0.655684
      - 0.710578
      frame_shadow:
      - 0.01217
      - 0.00051
      - 0.0098
      - 0.0077
      holes: 64
      hpa_per_m2: 30.7044
    - campaign: train_132
      tree_id: tree_05
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.587424
      frame_area_m2:
      - 0.537275
      - 0.475719
      - 0.290266
      - 0.284164
      frame_shadow:
      - 0.02215
      - 0.01819
      - 0.0114
      - 0.01815
      holes: 7
      hpa_per_m2: 4.4097
    - campaign: train_132
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 122.02
      images: 4
      frames: 4
      area_m2: 2.232408
      frame_area_m2:
      - 0.178479
      - 0.697251
      - 0.980297
      - 0.376381
      frame_shadow:
      - 0.0149
      - 0.02364
      - 0.00768
      - 0.01304
      holes: 95
      hpa_per_m2: 42.5549
    - campaign: train_132
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 91.0
      images: 4
      frames: 4
      area_m2: 1.35883
      frame_area_m2:
      - 0.170804
      - 0.556841
      - 0.494932
      - 0.136254
      frame_shadow:
      - 0.01271
      - 0.01369
      - 0.01054
      - 0.01311
      holes: 39
      hpa_per_m2: 28.7012
    - campaign: train_132
      tree_id: tree_08
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.609628
      frame_area_m2:
      - 0.522184
      - 0.411992
      - 0.466442
      - 0.209011
      frame_shadow:
      - 0.00606
      - 0.00137
      - 0.00104
      - 0.00048
      holes: 1
      hpa_per_m2: 0.6213
    - campaign: train_132
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.294446
      frame_area_m2:
      - 0.323462
      - 0.441985
      - 0.201249
      - 0.327749
      frame_shadow:
      - 0.00018
      - 8.0e-05
      - 0.00012
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_133
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.848676
      frame_area_m2:
      - 0.379627
      - 0.473699
      - 1.027221
      - 0.968128
      frame_shadow:
      - 0.00123
      - 0.00018
      - 0.0001
      - 7.0e-05
      holes: 4
      hpa_per_m2: 1.4042
    - campaign: train_133
      tree_id: tree_01
      state: infested
      lighting: overcast
      density_per_m2: 246.07
      images: 4
      frames: 4
      area_m2: 1.12419
      frame_area_m2:
      - 0.187999
      - 0.425096
      - 0.217502
      - 0.293593
      frame_shadow:
      - 0.00058
      - 4.0e-05
      - 0.00067
      - 0.00028
      holes: 130
      hpa_per_m2: 115.6388
    - campaign: train_133
      tree_id: tree_02
      state: infested
      lighting: dappled
      density_per_m2: 313.94
      images: 4
      frames: 4
      area_m2: 1.462219
      frame_area_m2:
      - 0.418007
      - 0.155057
      - 0.599853
      - 0.289302
      frame_shadow:
      - 0.00087
      - 0.001
      - 0.00083
      - 0.00103
      holes: 204
      hpa_per_m2: 139.514
    - campaign: train_133
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 145.9
      images: 4
      frames: 4
      area_m2: 2.675036
      frame_area_m2:
      - 0.429378
      - 0.780409
      - 0.825807
      - 0.639443
      frame_shadow:
      - 0.00027
      - 0.00083
      - 0.00015
      - 0.00032
      holes: 91
      hpa_per_m2: 34.0182
    - campaign: train_133
      tree_id: tree_04
      state: infested
      lighting: overcast
      density_per_m2: 156.73
      images: 4
      frames: 4
      area_m2: 1.333689
      frame_area_m2:
      - 0.634977
      - 0.393756
      - 0.151999
      - 0.152958
      frame_shadow:
      - 0.00028
      - 0.00036
      - 0.0007
      - 0.00063
      holes: 100
      hpa_per_m2: 74.98
    - campaign: train_133
      tree_id: tree_05
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.635543
      frame_area_m2:
      - 0.317537
      - 0.316632
      - 0.476214
      - 0.52516
      frame_shadow:
      - 6.0e-05
      - 3.0e-05
      - 0.00014
      - 0.00019
      holes: 1
      hpa_per_m2: 0.6114
    - campaign: train_133
      tree_id: tree_06
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.559913
      frame_area_m2:
      - 0.255449
      - 0.331353
      - 0.165693
      - 0.807418
      frame_shadow:
      - 0.0002
      - 0.00029
      - 0.00017
      - 3.0e-05
      holes: 2
      hpa_per_m2: 1.2821
    - campaign: train_133
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 80.15
      images: 4
      frames: 4
      area_m2: 2.586932
      frame_area_m2:
      - 0.702772
      - 0.836099
      - 0.69296
      - 0.355101
      frame_shadow:
      - 0.01663
      - 0.02247
      - 0.01358
      - 0.00856
      holes: 152
      hpa_per_m2: 58.7569
    - campaign: train_133
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.672294
      frame_area_m2:
      - 0.648698
      - 0.606634
      - 0.74138
      - 0.675583
      frame_shadow:
      - 0.01379
      - 0.00716
      - 0.01653
      - 0.01316
      holes: 3
      hpa_per_m2: 1.1226
    - campaign: train_133
      tree_id: tree_09
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.671696
      frame_area_m2:
      - 0.385039
      - 0.516975
      - 0.435801
      - 0.333881
      frame_shadow:
      - 5.0e-05
      - 2.0e-05
      - 0.00033
      - 5.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.637427
      frame_area_m2:
      - 0.248915
      - 0.525207
      - 0.693839
      - 0.169466
      frame_shadow:
      - 0.00013
      - 0.00012
      - 3.0e-05
      - 0.00021
      holes: 1
      hpa_per_m2: 0.6107
    - campaign: train_134
      tree_id: tree_01
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.916187
      frame_area_m2:
      - 0.16456
      - 0.620708
      - 0.50242
      - 0.628498
      frame_shadow:
      - 0.0001
      - 0.00031
      - 0.00011
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 16.81
      images: 4
      frames: 4
      area_m2: 2.43697
      frame_area_m2:
      - 0.574892
      - 0.634239
      - 0.753579
      - 0.47426
      frame_shadow:
      - 0.01647
      - 0.01342
      - 0.02322
      - 0.01424
      holes: 5
      hpa_per_m2: 2.0517
    - campaign: train_134
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.501038
      frame_area_m2:
      - 0.648201
      - 0.279677
      - 0.277599
      - 0.295561
      frame_shadow:
      - 0.03212
      - 0.01232
      - 0.00813
      - 0.01736
      holes: 3
      hpa_per_m2: 1.9986
    - campaign: train_134
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 22.3
      images: 4
      frames: 4
      area_m2: 1.395411
      frame_area_m2:
      - 0.400978
      - 0.495109
      - 0.20254
      - 0.296783
      frame_shadow:
      - 0.00033
      - 0.00181
      - 0.00103
      - 0.00058
      holes: 3
      hpa_per_m2: 2.1499
    - campaign: train_134
      tree_id: tree_05
      state: infested
      lighting: overexposed
      density_per_m2: 59.51
      images: 4
      frames: 4
      area_m2: 1.72423
      frame_area_m2:
      - 0.385061
      - 0.252366
      - 0.652621
      - 0.434182
      frame_shadow:
      - 9.0e-05
      - 0.00034
      - 6.0e-05
      - 0.00024
      holes: 65
      hpa_per_m2: 37.698
    - campaign: train_134
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 110.89
      images: 4
      frames: 4
      area_m2: 1.339665
      frame_area_m2:
      - 0.45122
      - 0.424519
      - 0.285611
      - 0.178315
      frame_shadow:
      - 0.0006
      - 0.00056
      - 0.00068
      - 0.00052
      holes: 117
      hpa_per_m2: 87.3353
    - campaign: train_134
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.941458
      frame_area_m2:
      - 0.203267
      - 0.143426
      - 0.265887
      - 0.328878
      frame_shadow:
      - 9.0e-05
      - 0.0001
      - 4.0e-05
      - 0.00071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 104.55
      images: 4
      frames: 4
      area_m2: 2.743399
      frame_area_m2:
      - 0.55407
      - 0.690121
      - 0.854483
      - 0.644724
      frame_shadow:
      - 0.00051
      - 0.0003
      - 0.00103
      - 0.00142
      holes: 129
      hpa_per_m2: 47.022
    - campaign: train_134
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.461734
      frame_area_m2:
      - 0.501229
      - 0.398536
      - 0.39132
      - 0.170648
      frame_shadow:
      - 0.01334
      - 0.0078
      - 0.0054
      - 0.01278
      holes: 6
      hpa_per_m2: 4.1047
    - campaign: train_135
      tree_id: tree_00
      state: infested
      lighting: direct_sun
      density_per_m2: 49.44
      images: 4
      frames: 4
      area_m2: 1.412565
      frame_area_m2:
      - 0.158222
      - 0.535364
      - 0.453732
      - 0.265248
      frame_shadow:
      - 0.01916
      - 0.02244
      - 0.01708
      - 0.01522
      holes: 9
      hpa_per_m2: 6.3714
    - campaign: train_135
      tree_id: tree_01
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.795354
      frame_area_m2:
      - 0.448947
      - 0.486
      - 0.217188
      - 0.643219
      frame_shadow:
      - 0.00066
      - 0.00035
      - 0.00067
      - 0.00076
      holes: 3
      hpa_per_m2: 1.671
    - campaign: train_135
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 48.93
      images: 4
      frames: 4
      area_m2: 2.614723
      frame_area_m2:
      - 0.26005
      - 0.640825
      - 0.836806
      - 0.877043
      frame_shadow:
      - 0.01547
      - 0.01209
      - 0.01081
      - 0.01285
      holes: 39
      hpa_per_m2: 14.9155
    - campaign: train_135
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 141.95
      images: 4
      frames: 4
      area_m2: 1.708529
      frame_area_m2:
      - 0.797221
      - 0.294629
      - 0.302547
      - 0.314132
      frame_shadow:
      - 0.01765
      - 0.01635
      - 0.01981
      - 0.01639
      holes: 137
      hpa_per_m2: 80.1859
    - campaign: train_135
      tree_id: tree_04
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.739921
      frame_area_m2:
      - 1.032867
      - 0.419817
      - 1.010334
      - 0.276903
      frame_shadow:
      - 0.01598
      - 0.0105
      - 5.0e-05
      - 0.02112
      holes: 4
      hpa_per_m2: 1.4599
    - campaign: train_135
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 99.41
      images: 4
      frames: 4
      area_m2: 2.406339
      frame_area_m2:
      - 0.697555
      - 0.51471
      - 0.965774
      - 0.2283
      frame_shadow:
      - 0.01446
      - 0.01252
      - 0.0165
      - 0.00947
      holes: 89
      hpa_per_m2: 36.9856
    - campaign: train_135
      tree_id: tree_06
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.637052
      frame_area_m2:
      - 0.361234
      - 0.511435
      - 0.519555
      - 0.244829
      frame_shadow:
      - 0.00013
      - 0.00119
      - 6.0e-05
      - 0.00161
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_07
      state: infested
      lighting: overexposed
      density_per_m2: 162.45
      images: 4
      frames: 4
      area_m2: 1.094241
      frame_area_m2:
      - 0.146972
      - 0.402117
      - 0.332443
      - 0.212709
      frame_shadow:
      - 0.00181
      - 0.00034
      - 0.00072
      - 0.00125
      holes: 260
      hpa_per_m2: 237.6076
    - campaign: train_135
      tree_id: tree_08
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.80553
      frame_area_m2:
      - 0.714035
      - 0.259731
      - 0.299634
      - 0.532131
      frame_shadow:
      - 0.0
      - 7.0e-05
      - 6.0e-05
      - 0.0
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.194104
      frame_area_m2:
      - 0.82651
      - 0.518781
      - 0.866394
      - 0.982419
      frame_shadow:
      - 2.0e-05
      - 0.00015
      - 9.0e-05
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.542993
      frame_area_m2:
      - 0.469902
      - 0.317285
      - 0.593312
      - 0.162493
      frame_shadow:
      - 0.01142
      - 0.01021
      - 2.0e-05
      - 0.01785
      holes: 7
      hpa_per_m2: 4.5366
    - campaign: train_136
      tree_id: tree_01
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.127666
      frame_area_m2:
      - 0.233947
      - 0.119535
      - 0.295401
      - 0.478784
      frame_shadow:
      - 0.00119
      - 0.00012
      - 0.00015
      - 9.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_02
      state: infested
      lighting: underexposed
      density_per_m2: 388.0
      images: 4
      frames: 4
      area_m2: 1.990188
      frame_area_m2:
      - 0.467216
      - 0.421593
      - 0.551068
      - 0.550311
      frame_shadow:
      - 0.00095
      - 0.00155
      - 0.0004
      - 0.0003
      holes: 199
      hpa_per_m2: 99.9906
    - campaign: train_136
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.110339
      frame_area_m2:
      - 0.296418
      - 0.288242
      - 0.381982
      - 0.143697
      frame_shadow:
      - 0.00637
      - 0.02507
      - 0.00013
      - 0.01626
      holes: 6
      hpa_per_m2: 5.4038
    - campaign: train_136
      tree_id: tree_04
      state: infested
      lighting: dappled
      density_per_m2: 20.9
      images: 4
      frames: 4
      area_m2: 1.143634
      frame_area_m2:
      - 0.142685
      - 0.258628
      - 0.482357
      - 0.259964
      frame_shadow:
      - 0.00303
      - 0.0007
      - 0.00761
      - 0.00063
      holes: 6
      hpa_per_m2: 5.2464
    - campaign: train_136
      tree_id: tree_05
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.074898
      frame_area_m2:
      - 0.396383
      - 0.288153
      - 0.192414
      - 0.197947
      frame_shadow:
      - 0.01185
      - 5.0e-05
      - 0.0122
      - 0.01818
      holes: 7
      hpa_per_m2: 6.5122
    - campaign: train_136
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 209.48
      images: 4
      frames: 4
      area_m2: 1.315107
      frame_area_m2:
      - 0.336184
      - 0.500096
      - 0.321045
      - 0.157782
      frame_shadow:
      - 0.01976
      - 0.00926
      - 0.01056
      - 0.01242
      holes: 126
      hpa_per_m2: 95.8097
    - campaign: train_136
      tree_id: tree_07
      state: infested
      lighting: dappled
      density_per_m2: 271.82
      images: 4
      frames: 4
      area_m2: 1.423862
      frame_area_m2:
      - 0.471009
      - 0.311036
      - 0.485746
      - 0.156071
      frame_shadow:
      - 0.00125
      - 0.00063
      - 0.00765
      - 0.00172
      holes: 131
      hpa_per_m2: 92.0033
    - campaign: train_136
      tree_id: tree_08
      state: infested
      lighting: direct_sun
      density_per_m2: 23.59
      images: 4
      frames: 4
      area_m2: 1.522065
      frame_area_m2:
      - 0.240617
      - 0.485085
      - 0.377923
      - 0.41844
      frame_shadow:
      - 0.01706
      - 0.01468
      - 0.01054
      - 0.01212
      holes: 19
      hpa_per_m2: 12.483
    - campaign: train_136
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.440746
      frame_area_m2:
      - 0.416693
      - 0.461651
      - 0.365895
      - 0.196505
      frame_shadow:
      - 4.0e-05
      - 0.0
      - 0.00071
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    evaluation:
      folded-normal:
        all:
          trees: 40
          brier: 0.20212
          log_loss: 1.48824
          auc: 0.8187
          states:
            infested->healthy: 5
            infested->infested: 13
            healthy->healthy: 13
            infested->unknown: 2
            healthy->infested: 2
            healthy->unknown: 5
          wrong: 7
          unknown: 7
          reliability:
          - bin: 0.0-0.2
            trees: 18
            mean_cm: 0.032
            infested_fraction: 0.2778
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2356
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.533
            infested_fraction: 1.0
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.701
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 15
            mean_cm: 0.995
            infested_fraction: 0.8667
        dappled:
          trees: 6
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 3
            infested->infested: 3
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 18
          brier: 0.3268
          log_loss: 1.73618
          auc: 0.5556
          states:
            infested->healthy: 3
            infested->infested: 2
            healthy->healthy: 5
            healthy->infested: 2
            healthy->unknown: 5
            infested->unknown: 1
          wrong: 5
          unknown: 6
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0664
            infested_fraction: 0.375
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2356
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5139
            infested_fraction: 1.0
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.701
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9833
            infested_fraction: 0.5
        overcast:
          trees: 13
          brier: 0.07708
          log_loss: 1.06685
          auc: 0.9306
          states:
            infested->infested: 8
            infested->healthy: 1
            healthy->healthy: 4
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 5
            mean_cm: 0.0089
            infested_fraction: 0.2
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 0.999
            infested_fraction: 1.0
        overexposed:
          trees: 2
          brier: 0.10028
          log_loss: 0.29695
          auc: 1.0
          states:
            infested->unknown: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5522
            infested_fraction: 1.0
        underexposed:
          trees: 1
          brier: 1.0
          log_loss: 13.81551
          auc: null
          states:
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_231
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 2.0025
          hpa_per_m2: 2.497
          p_healthy: 0.1922
          p_infested: 0.01036
          cm: 0.0512
          state: healthy
        - campaign: test_231
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.0214
          hpa_per_m2: 22.517
          p_healthy: 2.71e-22
          p_infested: 0.01
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 133
          area_m2: 1.9477
          hpa_per_m2: 68.286
          p_healthy: 2.516e-195
          p_infested: 0.007158
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_03
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.7297
          hpa_per_m2: 0.0
          p_healthy: 0.3494
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_231
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 31
          area_m2: 1.2924
          hpa_per_m2: 23.987
          p_healthy: 3.865e-25
          p_infested: 0.009949
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.9246
          hpa_per_m2: 2.598
          p_healthy: 0.1829
          p_infested: 0.01036
          cm: 0.0536
          state: healthy
        - campaign: test_231
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.2841
          hpa_per_m2: 0.779
          p_healthy: 0.3296
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_231
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 3
          area_m2: 1.5248
          hpa_per_m2: 1.967
          p_healthy: 0.2411
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_231
          tree_id: tree_08
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 2.0148
          hpa_per_m2: 0.496
          p_healthy: 0.3412
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_231
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 4
          area_m2: 2.207
          hpa_per_m2: 1.812
          p_healthy: 0.255
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_232
          tree_id: tree_00
          truth: infested
          lighting: overexposed
          images: 4
          holes: 14
          area_m2: 2.2447
          hpa_per_m2: 6.237
          p_healthy: 0.008391
          p_infested: 0.01035
          cm: 0.5522
          state: unknown
        - campaign: test_232
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.76
          hpa_per_m2: 3.409
          p_healthy: 0.1147
          p_infested: 0.01036
          cm: 0.0829
          state: healthy
        - campaign: test_232
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 240
          area_m2: 1.8321
          hpa_per_m2: 130.994
          p_healthy: 0.0
          p_infested: 0.002551
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 2.4572
          hpa_per_m2: 2.035
          p_healthy: 0.2349
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_232
          tree_id: tree_04
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.7731
          hpa_per_m2: 4.512
          p_healthy: 0.04963
          p_infested: 0.01036
          cm: 0.1726
          state: healthy
        - campaign: test_232
          tree_id: tree_05
          truth: infested
          lighting: overcast
          images: 4
          holes: 247
          area_m2: 2.6078
          hpa_per_m2: 94.715
          p_healthy: 0.0
          p_infested: 0.005023
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.0242
          hpa_per_m2: 0.0
          p_healthy: 0.3494
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_232
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 39
          area_m2: 1.8506
          hpa_per_m2: 21.074
          p_healthy: 1.128e-19
          p_infested: 0.01005
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.6925
          hpa_per_m2: 0.591
          p_healthy: 0.3379
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_232
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 0.9189
          hpa_per_m2: 2.176
          p_healthy: 0.2219
          p_infested: 0.01036
          cm: 0.0446
          state: healthy
        - campaign: test_233
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 34
          area_m2: 2.9997
          hpa_per_m2: 11.335
          p_healthy: 1.564e-06
          p_infested: 0.01029
          cm: 0.9998
          state: infested
        - campaign: test_233
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.1179
          hpa_per_m2: 8.051
          p_healthy: 0.0006992
          p_infested: 0.01033
          cm: 0.9366
          state: infested
        - campaign: test_233
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 1
          area_m2: 2.1633
          hpa_per_m2: 0.462
          p_healthy: 0.3423
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_233
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 88
          area_m2: 1.9525
          hpa_per_m2: 45.071
          p_healthy: 9.232e-86
          p_infested: 0.008864
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_04
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.9823
          hpa_per_m2: 5.045
          p_healthy: 0.03047
          p_infested: 0.01035
          cm: 0.2536
          state: unknown
        - campaign: test_233
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.0463
          hpa_per_m2: 6.69
          p_healthy: 0.004783
          p_infested: 0.01034
          cm: 0.6838
          state: unknown
        - campaign: test_233
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.9414
          hpa_per_m2: 0.0
          p_healthy: 0.3494
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_233
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 3.2751
          hpa_per_m2: 6.107
          p_healthy: 0.009787
          p_infested: 0.01035
          cm: 0.5139
          state: unknown
        - campaign: test_233
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 198
          area_m2: 2.2693
          hpa_per_m2: 87.253
          p_healthy: 3.763e-318
          p_infested: 0.005618
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.2693
          hpa_per_m2: 4.727
          p_healthy: 0.04102
          p_infested: 0.01035
          cm: 0.2015
          state: unknown
        - campaign: test_234
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.1123
          hpa_per_m2: 4.495
          p_healthy: 0.05035
          p_infested: 0.01036
          cm: 0.1706
          state: healthy
        - campaign: test_234
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 13
          area_m2: 2.5824
          hpa_per_m2: 5.034
          p_healthy: 0.03077
          p_infested: 0.01035
          cm: 0.2517
          state: unknown
        - campaign: test_234
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.8382
          hpa_per_m2: 1.632
          p_healthy: 0.2706
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_234
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 44
          area_m2: 3.1225
          hpa_per_m2: 14.091
          p_healthy: 1.887e-09
          p_infested: 0.01023
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 96
          area_m2: 1.3114
          hpa_per_m2: 73.202
          p_healthy: 2.771e-224
          p_infested: 0.006761
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_05
          truth: infested
          lighting: dappled
          images: 4
          holes: 300
          area_m2: 1.5993
          hpa_per_m2: 187.588
          p_healthy: 0.0
          p_infested: 0.0005688
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 21
          area_m2: 2.2461
          hpa_per_m2: 9.349
          p_healthy: 8.017e-05
          p_infested: 0.01031
          cm: 0.9923
          state: infested
        - campaign: test_234
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.0268
          hpa_per_m2: 6.817
          p_healthy: 0.004058
          p_infested: 0.01034
          cm: 0.7182
          state: unknown
        - campaign: test_234
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.0181
          hpa_per_m2: 9.822
          p_healthy: 3.364e-05
          p_infested: 0.01031
          cm: 0.9967
          state: infested
        - campaign: test_234
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6446
          hpa_per_m2: 0.0
          p_healthy: 0.3494
          p_infested: 0.0
          cm: 0.0
          state: healthy
      poisson-gamma:
        all:
          trees: 40
          brier: 0.13943
          log_loss: 0.42738
          auc: 0.8275
          states:
            infested->healthy: 4
            infested->infested: 14
            healthy->healthy: 11
            infested->unknown: 2
            healthy->unknown: 9
          wrong: 4
          unknown: 11
          reliability:
          - bin: 0.0-0.2
            trees: 15
            mean_cm: 0.1041
            infested_fraction: 0.2667
          - bin: 0.2-0.4
            trees: 8
            mean_cm: 0.2827
            infested_fraction: 0.25
          - bin: 0.4-0.6
            trees: 3
            mean_cm: 0.4746
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 14
            mean_cm: 0.9976
            infested_fraction: 1.0
        dappled:
          trees: 6
          brier: 0.00748
          log_loss: 0.05539
          auc: 1.0
          states:
            healthy->healthy: 3
            infested->infested: 3
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.1023
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 18
          brier: 0.20744
          log_loss: 0.60468
          auc: 0.5278
          states:
            infested->healthy: 2
            infested->infested: 2
            healthy->healthy: 4
            infested->unknown: 2
            healthy->unknown: 8
          wrong: 2
          unknown: 10
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.1563
            infested_fraction: 0.3333
          - bin: 0.2-0.4
            trees: 7
            mean_cm: 0.2905
            infested_fraction: 0.2857
          - bin: 0.4-0.6
            trees: 3
            mean_cm: 0.4746
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9997
            infested_fraction: 1.0
        overcast:
          trees: 13
          brier: 0.06956
          log_loss: 0.22474
          auc: 0.9722
          states:
            infested->infested: 8
            infested->healthy: 1
            healthy->healthy: 3
            healthy->unknown: 1
          wrong: 1
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0555
            infested_fraction: 0.25
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2285
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 0.9999
            infested_fraction: 1.0
        overexposed:
          trees: 2
          brier: 0.00128
          log_loss: 0.03625
          auc: 1.0
          states:
            infested->infested: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0391
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 0.9679
            infested_fraction: 1.0
        underexposed:
          trees: 1
          brier: 0.89137
          log_loss: 2.88458
          auc: null
          states:
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0559
            infested_fraction: 1.0
        per_tree:
        - campaign: test_231
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 2.0025
          hpa_per_m2: 2.497
          p_healthy: 0.05892
          p_infested: 0.01118
          cm: 0.1595
          state: healthy
        - campaign: test_231
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.0214
          hpa_per_m2: 22.517
          p_healthy: 5.502e-10
          p_infested: 0.01086
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 133
          area_m2: 1.9477
          hpa_per_m2: 68.286
          p_healthy: 1.506e-06
          p_infested: 0.002394
          cm: 0.9994
          state: infested
        - campaign: test_231
          tree_id: tree_03
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.7297
          hpa_per_m2: 0.0
          p_healthy: 0.3815
          p_infested: 0.02074
          cm: 0.0516
          state: healthy
        - campaign: test_231
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 31
          area_m2: 1.2924
          hpa_per_m2: 23.987
          p_healthy: 5.762e-11
          p_infested: 0.008328
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.9246
          hpa_per_m2: 2.598
          p_healthy: 0.06327
          p_infested: 0.01152
          cm: 0.154
          state: healthy
        - campaign: test_231
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.2841
          hpa_per_m2: 0.779
          p_healthy: 0.2399
          p_infested: 0.02108
          cm: 0.0808
          state: healthy
        - campaign: test_231
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 3
          area_m2: 1.5248
          hpa_per_m2: 1.967
          p_healthy: 0.06235
          p_infested: 0.0153
          cm: 0.197
          state: healthy
        - campaign: test_231
          tree_id: tree_08
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 2.0148
          hpa_per_m2: 0.496
          p_healthy: 0.2387
          p_infested: 0.01475
          cm: 0.0582
          state: healthy
        - campaign: test_231
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 4
          area_m2: 2.207
          hpa_per_m2: 1.812
          p_healthy: 0.06615
          p_infested: 0.01085
          cm: 0.1409
          state: healthy
        - campaign: test_232
          tree_id: tree_00
          truth: infested
          lighting: overexposed
          images: 4
          holes: 14
          area_m2: 2.2447
          hpa_per_m2: 6.237
          p_healthy: 0.0002658
          p_infested: 0.008015
          cm: 0.9679
          state: infested
        - campaign: test_232
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.76
          hpa_per_m2: 3.409
          p_healthy: 0.05164
          p_infested: 0.01185
          cm: 0.1866
          state: healthy
        - campaign: test_232
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 240
          area_m2: 1.8321
          hpa_per_m2: 130.994
          p_healthy: 6.528e-14
          p_infested: 0.0009068
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 2.4572
          hpa_per_m2: 2.035
          p_healthy: 0.04634
          p_infested: 0.009544
          cm: 0.1708
          state: healthy
        - campaign: test_232
          tree_id: tree_04
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.7731
          hpa_per_m2: 4.512
          p_healthy: 0.04104
          p_infested: 0.01101
          cm: 0.2115
          state: unknown
        - campaign: test_232
          tree_id: tree_05
          truth: infested
          lighting: overcast
          images: 4
          holes: 247
          area_m2: 2.6078
          hpa_per_m2: 94.715
          p_healthy: 6.188e-48
          p_infested: 0.001146
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.0242
          hpa_per_m2: 0.0
          p_healthy: 0.3624
          p_infested: 0.01323
          cm: 0.0352
          state: healthy
        - campaign: test_232
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 39
          area_m2: 1.8506
          hpa_per_m2: 21.074
          p_healthy: 5.992e-11
          p_infested: 0.006234
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.6925
          hpa_per_m2: 0.591
          p_healthy: 0.2429
          p_infested: 0.01694
          cm: 0.0652
          state: healthy
        - campaign: test_232
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 0.9189
          hpa_per_m2: 2.176
          p_healthy: 0.08247
          p_infested: 0.02442
          cm: 0.2285
          state: unknown
        - campaign: test_233
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 34
          area_m2: 2.9997
          hpa_per_m2: 11.335
          p_healthy: 3.003e-07
          p_infested: 0.004993
          cm: 0.9999
          state: infested
        - campaign: test_233
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.1179
          hpa_per_m2: 8.051
          p_healthy: 0.02368
          p_infested: 0.01482
          cm: 0.3849
          state: unknown
        - campaign: test_233
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 1
          area_m2: 2.1633
          hpa_per_m2: 0.462
          p_healthy: 0.2355
          p_infested: 0.01394
          cm: 0.0559
          state: healthy
        - campaign: test_233
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 88
          area_m2: 1.9525
          hpa_per_m2: 45.071
          p_healthy: 3.151e-17
          p_infested: 0.003617
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_04
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.9823
          hpa_per_m2: 5.045
          p_healthy: 0.0239
          p_infested: 0.009588
          cm: 0.2863
          state: unknown
        - campaign: test_233
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.0463
          hpa_per_m2: 6.69
          p_healthy: 0.01684
          p_infested: 0.01667
          cm: 0.4974
          state: unknown
        - campaign: test_233
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.9414
          hpa_per_m2: 0.0
          p_healthy: 0.4647
          p_infested: 0.0189
          cm: 0.0391
          state: healthy
        - campaign: test_233
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 3.2751
          hpa_per_m2: 6.107
          p_healthy: 0.009845
          p_infested: 0.005543
          cm: 0.3602
          state: unknown
        - campaign: test_233
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 198
          area_m2: 2.2693
          hpa_per_m2: 87.253
          p_healthy: 5.114e-44
          p_infested: 0.00149
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.2693
          hpa_per_m2: 4.727
          p_healthy: 0.05341
          p_infested: 0.01511
          cm: 0.2205
          state: unknown
        - campaign: test_234
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.1123
          hpa_per_m2: 4.495
          p_healthy: 0.04262
          p_infested: 0.0174
          cm: 0.2899
          state: unknown
        - campaign: test_234
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 13
          area_m2: 2.5824
          hpa_per_m2: 5.034
          p_healthy: 0.01898
          p_infested: 0.007386
          cm: 0.2802
          state: unknown
        - campaign: test_234
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.8382
          hpa_per_m2: 1.632
          p_healthy: 0.09186
          p_infested: 0.01323
          cm: 0.1259
          state: healthy
        - campaign: test_234
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 44
          area_m2: 3.1225
          hpa_per_m2: 14.091
          p_healthy: 9.692e-09
          p_infested: 0.004425
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 96
          area_m2: 1.3114
          hpa_per_m2: 73.202
          p_healthy: 5.346e-31
          p_infested: 0.003263
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_05
          truth: infested
          lighting: dappled
          images: 4
          holes: 300
          area_m2: 1.5993
          hpa_per_m2: 187.588
          p_healthy: 3.572e-70
          p_infested: 0.0004278
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 21
          area_m2: 2.2461
          hpa_per_m2: 9.349
          p_healthy: 7.565e-06
          p_infested: 0.007101
          cm: 0.9989
          state: infested
        - campaign: test_234
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.0268
          hpa_per_m2: 6.817
          p_healthy: 0.02494
          p_infested: 0.01689
          cm: 0.4038
          state: unknown
        - campaign: test_234
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.0181
          hpa_per_m2: 9.822
          p_healthy: 0.01395
          p_infested: 0.01527
          cm: 0.5225
          state: unknown
        - campaign: test_234
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6446
          hpa_per_m2: 0.0
          p_healthy: 0.5063
          p_infested: 0.0216
          cm: 0.0409
          state: healthy
  mser:
    min_hole_score: 0.55
    folded-normal:
      healthy:
        c: 0.00010977762310332572
        loc: -2.0615353406383948e-08
        scale: 0.3255044978518111
      infested:
        c: 1.57417770657419e-10
        loc: -0.005011689027856033
        scale: 19.134009266559232
    poisson-gamma:
      healthy:
        shape: 1.7318368475708554
        rate_m2: 292.5267871834667
        mean_per_m2: 0.005920267556504778
      infested:
        shape: 0.678453309148626
        rate_m2: 0.05500818444115217
        mean_per_m2: 12.333679361376419
      sun_gain: 2.0
    fitted:
      date: '2026-12-12'
      detector: mser
      segmentation_model: trunk-lraspp-mnv3.onnx
      train_campaigns:
      - train_131
      - train_132
      - train_133
      - train_134
      - train_135
      - train_136
      heldout_campaigns:
      - test_231
      - test_232
      - test_233
      - test_234
      min_hole_score_loo_log_loss:
        '0.0': 0.25161
        '0.3': 0.25161
        '0.35': 0.25161
        '0.4': 0.25161
        '0.45': 0.26016
        '0.5': 0.19652
        '0.55': 0.18118
        '0.6': 0.25028
      train_trees:
        healthy: 30
        infested: 30
    trees:
    - campaign: train_131
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.066146
      frame_area_m2:
      - 0.164716
      - 0.245014
      - 0.227427
      - 0.428988
      frame_shadow:
      - 6.0e-05
      - 7.0e-05
      - 6.0e-05
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.13111
      frame_area_m2:
      - 0.684783
      - 0.374087
      - 0.742495
      - 0.329746
      frame_shadow:
      - 0.01845
      - 0.00795
      - 0.01307
      - 0.01785
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 178.22
      images: 4
      frames: 4
      area_m2: 2.75472
      frame_area_m2:
      - 0.858732
      - 0.201284
      - 0.849209
      - 0.845496
      frame_shadow:
      - 0.02384
      - 0.00995
      - 0.00646
      - 0.01788
      holes: 56
      hpa_per_m2: 20.3287
    - campaign: train_131
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 93.85
      images: 4
      frames: 4
      area_m2: 1.604712
      frame_area_m2:
      - 0.549554
      - 0.483172
      - 0.238808
      - 0.333178
      frame_shadow:
      - 5.0e-05
      - 0.00021
      - 0.00049
      - 0.00024
      holes: 10
      hpa_per_m2: 6.2316
    - campaign: train_131
      tree_id: tree_04
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.606777
      frame_area_m2:
      - 0.184351
      - 0.334016
      - 0.669562
      - 0.418847
      frame_shadow:
      - 0.01854
      - 0.01553
      - 0.01082
      - 0.00866
      holes: 1
      hpa_per_m2: 0.6224
    - campaign: train_131
      tree_id: tree_05
      state: infested
      lighting: overcast
      density_per_m2: 92.04
      images: 4
      frames: 4
      area_m2: 2.100652
      frame_area_m2:
      - 0.574093
      - 0.564428
      - 0.447204
      - 0.514926
      frame_shadow:
      - 0.0001
      - 5.0e-05
      - 5.0e-05
      - 6.0e-05
      holes: 3
      hpa_per_m2: 1.4281
    - campaign: train_131
      tree_id: tree_06
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.626259
      frame_area_m2:
      - 0.340058
      - 0.357883
      - 0.31933
      - 0.608988
      frame_shadow:
      - 6.0e-05
      - 0.0
      - 6.0e-05
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_07
      state: infested
      lighting: overcast
      density_per_m2: 70.48
      images: 4
      frames: 4
      area_m2: 2.202054
      frame_area_m2:
      - 0.701973
      - 0.295969
      - 0.626051
      - 0.578061
      frame_shadow:
      - 0.00075
      - 0.00032
      - 0.00014
      - 0.00017
      holes: 3
      hpa_per_m2: 1.3624
    - campaign: train_131
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.953064
      frame_area_m2:
      - 0.418138
      - 0.633808
      - 0.485567
      - 0.415551
      frame_shadow:
      - 0.00191
      - 0.00045
      - 0.0008
      - 0.00132
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_131
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 277.0
      images: 4
      frames: 4
      area_m2: 0.86976
      frame_area_m2:
      - 0.152541
      - 0.154439
      - 0.199269
      - 0.363512
      frame_shadow:
      - 0.00111
      - 0.00052
      - 0.00069
      - 0.00027
      holes: 34
      hpa_per_m2: 39.0912
    - campaign: train_132
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 18.91
      images: 4
      frames: 4
      area_m2: 1.240659
      frame_area_m2:
      - 0.186413
      - 0.21554
      - 0.275807
      - 0.562898
      frame_shadow:
      - 0.00137
      - 0.00018
      - 0.00339
      - 0.0028
      holes: 2
      hpa_per_m2: 1.612
    - campaign: train_132
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.510662
      frame_area_m2:
      - 0.517122
      - 0.559242
      - 0.503035
      - 0.931264
      frame_shadow:
      - 0.00081
      - 0.00033
      - 0.00097
      - 0.0
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_132
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.407943
      frame_area_m2:
      - 0.271591
      - 0.387764
      - 0.552357
      - 0.19623
      frame_shadow:
      - 1.0e-05
      - 7.0e-05
      - 6.0e-05
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_132
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 39.34
      images: 4
      frames: 4
      area_m2: 1.863306
      frame_area_m2:
      - 0.269518
      - 0.325221
      - 0.612853
      - 0.655714
      frame_shadow:
      - 0.0109
      - 0.00852
      - 0.01524
      - 0.02543
      holes: 17
      hpa_per_m2: 9.1236
    - campaign: train_132
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 137.07
      images: 4
      frames: 4
      area_m2: 2.084392
      frame_area_m2:
      - 0.424239
      - 0.293891
      - 0.655684
      - 0.710578
      frame_shadow:
      - 0.01217
      - 0.00051
      - 0.0098
      - 0.0077
      holes: 21
      hpa_per_m2: 10.0749
    - campaign: train_132
      tree_id: tree_05
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.587424
      frame_area_m2:
      - 0.537275
      - 0.475719
      - 0.290266
      - 0.284164
      frame_shadow:
      - 0.02215
      - 0.01819
      - 0.0114
      - 0.01815
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_132
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 122.02
      images: 4
      frames: 4
      area_m2: 2.232408
      frame_area_m2:
      - 0.178479
      - 0.697251
      - 0.980297
      - 0.376381
      frame_shadow:
      - 0.0149
      - 0.02364
      - 0.00768
      - 0.01304
      holes: 28
      hpa_per_m2: 12.5425
    - campaign: train_132
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 91.0
      images: 4
      frames: 4
      area_m2: 1.35883
      frame_area_m2:
      - 0.170804
      - 0.556841
      - 0.494932
      - 0.136254
      frame_shadow:
      - 0.01271
      - 0.01369
      - 0.01054
      - 0.01311
      holes: 9
      hpa_per_m2: 6.6233
    - campaign: train_132
      tree_id: tree_08
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.609628
      frame_area_m2:
      - 0.522184
      - 0.411992
      - 0.466442
      - 0.209011
      frame_shadow:
      - 0.00606
      - 0.00137
      - 0.00104
      - 0.00048
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_132
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.294446
      frame_area_m2:
      - 0.323462
      - 0.441985
      - 0.201249
      - 0.327749
      frame_shadow:
      - 0.00018
      - 8.0e-05
      - 0.00012
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_133
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.848676
      frame_area_m2:
      - 0.379627
      - 0.473699
      - 1.027221
      - 0.968128
      frame_shadow:
      - 0.00123
      - 0.00018
      - 0.0001
      - 7.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_133
      tree_id: tree_01
      state: infested
      lighting: overcast
      density_per_m2: 246.07
      images: 4
      frames: 4
      area_m2: 1.12419
      frame_area_m2:
      - 0.187999
      - 0.425096
      - 0.217502
      - 0.293593
      frame_shadow:
      - 0.00058
      - 4.0e-05
      - 0.00067
      - 0.00028
      holes: 9
      hpa_per_m2: 8.0058
    - campaign: train_133
      tree_id: tree_02
      state: infested
      lighting: dappled
      density_per_m2: 313.94
      images: 4
      frames: 4
      area_m2: 1.462219
      frame_area_m2:
      - 0.418007
      - 0.155057
      - 0.599853
      - 0.289302
      frame_shadow:
      - 0.00087
      - 0.001
      - 0.00083
      - 0.00103
      holes: 29
      hpa_per_m2: 19.8329
    - campaign: train_133
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 145.9
      images: 4
      frames: 4
      area_m2: 2.675036
      frame_area_m2:
      - 0.429378
      - 0.780409
      - 0.825807
      - 0.639443
      frame_shadow:
      - 0.00027
      - 0.00083
      - 0.00015
      - 0.00032
      holes: 9
      hpa_per_m2: 3.3644
    - campaign: train_133
      tree_id: tree_04
      state: infested
      lighting: overcast
      density_per_m2: 156.73
      images: 4
      frames: 4
      area_m2: 1.333689
      frame_area_m2:
      - 0.634977
      - 0.393756
      - 0.151999
      - 0.152958
      frame_shadow:
      - 0.00028
      - 0.00036
      - 0.0007
      - 0.00063
      holes: 25
      hpa_per_m2: 18.745
    - campaign: train_133
      tree_id: tree_05
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.635543
      frame_area_m2:
      - 0.317537
      - 0.316632
      - 0.476214
      - 0.52516
      frame_shadow:
      - 6.0e-05
      - 3.0e-05
      - 0.00014
      - 0.00019
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_133
      tree_id: tree_06
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.559913
      frame_area_m2:
      - 0.255449
      - 0.331353
      - 0.165693
      - 0.807418
      frame_shadow:
      - 0.0002
      - 0.00029
      - 0.00017
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_133
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 80.15
      images: 4
      frames: 4
      area_m2: 2.586932
      frame_area_m2:
      - 0.702772
      - 0.836099
      - 0.69296
      - 0.355101
      frame_shadow:
      - 0.01663
      - 0.02247
      - 0.01358
      - 0.00856
      holes: 48
      hpa_per_m2: 18.5548
    - campaign: train_133
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.672294
      frame_area_m2:
      - 0.648698
      - 0.606634
      - 0.74138
      - 0.675583
      frame_shadow:
      - 0.01379
      - 0.00716
      - 0.01653
      - 0.01316
      holes: 1
      hpa_per_m2: 0.3742
    - campaign: train_133
      tree_id: tree_09
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.671696
      frame_area_m2:
      - 0.385039
      - 0.516975
      - 0.435801
      - 0.333881
      frame_shadow:
      - 5.0e-05
      - 2.0e-05
      - 0.00033
      - 5.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.637427
      frame_area_m2:
      - 0.248915
      - 0.525207
      - 0.693839
      - 0.169466
      frame_shadow:
      - 0.00013
      - 0.00012
      - 3.0e-05
      - 0.00021
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_01
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.916187
      frame_area_m2:
      - 0.16456
      - 0.620708
      - 0.50242
      - 0.628498
      frame_shadow:
      - 0.0001
      - 0.00031
      - 0.00011
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 16.81
      images: 4
      frames: 4
      area_m2: 2.43697
      frame_area_m2:
      - 0.574892
      - 0.634239
      - 0.753579
      - 0.47426
      frame_shadow:
      - 0.01647
      - 0.01342
      - 0.02322
      - 0.01424
      holes: 2
      hpa_per_m2: 0.8207
    - campaign: train_134
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.501038
      frame_area_m2:
      - 0.648201
      - 0.279677
      - 0.277599
      - 0.295561
      frame_shadow:
      - 0.03212
      - 0.01232
      - 0.00813
      - 0.01736
      holes: 2
      hpa_per_m2: 1.3324
    - campaign: train_134
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 22.3
      images: 4
      frames: 4
      area_m2: 1.395411
      frame_area_m2:
      - 0.400978
      - 0.495109
      - 0.20254
      - 0.296783
      frame_shadow:
      - 0.00033
      - 0.00181
      - 0.00103
      - 0.00058
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_05
      state: infested
      lighting: overexposed
      density_per_m2: 59.51
      images: 4
      frames: 4
      area_m2: 1.72423
      frame_area_m2:
      - 0.385061
      - 0.252366
      - 0.652621
      - 0.434182
      frame_shadow:
      - 9.0e-05
      - 0.00034
      - 6.0e-05
      - 0.00024
      holes: 14
      hpa_per_m2: 8.1196
    - campaign: train_134
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 110.89
      images: 4
      frames: 4
      area_m2: 1.339665
      frame_area_m2:
      - 0.45122
      - 0.424519
      - 0.285611
      - 0.178315
      frame_shadow:
      - 0.0006
      - 0.00056
      - 0.00068
      - 0.00052
      holes: 19
      hpa_per_m2: 14.1827
    - campaign: train_134
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.941458
      frame_area_m2:
      - 0.203267
      - 0.143426
      - 0.265887
      - 0.328878
      frame_shadow:
      - 9.0e-05
      - 0.0001
      - 4.0e-05
      - 0.00071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_134
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 104.55
      images: 4
      frames: 4
      area_m2: 2.743399
      frame_area_m2:
      - 0.55407
      - 0.690121
      - 0.854483
      - 0.644724
      frame_shadow:
      - 0.00051
      - 0.0003
      - 0.00103
      - 0.00142
      holes: 12
      hpa_per_m2: 4.3741
    - campaign: train_134
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.461734
      frame_area_m2:
      - 0.501229
      - 0.398536
      - 0.39132
      - 0.170648
      frame_shadow:
      - 0.01334
      - 0.0078
      - 0.0054
      - 0.01278
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_00
      state: infested
      lighting: direct_sun
      density_per_m2: 49.44
      images: 4
      frames: 4
      area_m2: 1.412565
      frame_area_m2:
      - 0.158222
      - 0.535364
      - 0.453732
      - 0.265248
      frame_shadow:
      - 0.01916
      - 0.02244
      - 0.01708
      - 0.01522
      holes: 4
      hpa_per_m2: 2.8317
    - campaign: train_135
      tree_id: tree_01
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.795354
      frame_area_m2:
      - 0.448947
      - 0.486
      - 0.217188
      - 0.643219
      frame_shadow:
      - 0.00066
      - 0.00035
      - 0.00067
      - 0.00076
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 48.93
      images: 4
      frames: 4
      area_m2: 2.614723
      frame_area_m2:
      - 0.26005
      - 0.640825
      - 0.836806
      - 0.877043
      frame_shadow:
      - 0.01547
      - 0.01209
      - 0.01081
      - 0.01285
      holes: 3
      hpa_per_m2: 1.1473
    - campaign: train_135
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 141.95
      images: 4
      frames: 4
      area_m2: 1.708529
      frame_area_m2:
      - 0.797221
      - 0.294629
      - 0.302547
      - 0.314132
      frame_shadow:
      - 0.01765
      - 0.01635
      - 0.01981
      - 0.01639
      holes: 63
      hpa_per_m2: 36.8738
    - campaign: train_135
      tree_id: tree_04
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.739921
      frame_area_m2:
      - 1.032867
      - 0.419817
      - 1.010334
      - 0.276903
      frame_shadow:
      - 0.01598
      - 0.0105
      - 5.0e-05
      - 0.02112
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 99.41
      images: 4
      frames: 4
      area_m2: 2.406339
      frame_area_m2:
      - 0.697555
      - 0.51471
      - 0.965774
      - 0.2283
      frame_shadow:
      - 0.01446
      - 0.01252
      - 0.0165
      - 0.00947
      holes: 37
      hpa_per_m2: 15.3761
    - campaign: train_135
      tree_id: tree_06
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.637052
      frame_area_m2:
      - 0.361234
      - 0.511435
      - 0.519555
      - 0.244829
      frame_shadow:
      - 0.00013
      - 0.00119
      - 6.0e-05
      - 0.00161
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_07
      state: infested
      lighting: overexposed
      density_per_m2: 162.45
      images: 4
      frames: 4
      area_m2: 1.094241
      frame_area_m2:
      - 0.146972
      - 0.402117
      - 0.332443
      - 0.212709
      frame_shadow:
      - 0.00181
      - 0.00034
      - 0.00072
      - 0.00125
      holes: 64
      hpa_per_m2: 58.488
    - campaign: train_135
      tree_id: tree_08
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.80553
      frame_area_m2:
      - 0.714035
      - 0.259731
      - 0.299634
      - 0.532131
      frame_shadow:
      - 0.0
      - 7.0e-05
      - 6.0e-05
      - 0.0
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_135
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.194104
      frame_area_m2:
      - 0.82651
      - 0.518781
      - 0.866394
      - 0.982419
      frame_shadow:
      - 2.0e-05
      - 0.00015
      - 9.0e-05
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.542993
      frame_area_m2:
      - 0.469902
      - 0.317285
      - 0.593312
      - 0.162493
      frame_shadow:
      - 0.01142
      - 0.01021
      - 2.0e-05
      - 0.01785
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_01
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.127666
      frame_area_m2:
      - 0.233947
      - 0.119535
      - 0.295401
      - 0.478784
      frame_shadow:
      - 0.00119
      - 0.00012
      - 0.00015
      - 9.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_02
      state: infested
      lighting: underexposed
      density_per_m2: 388.0
      images: 4
      frames: 4
      area_m2: 1.990188
      frame_area_m2:
      - 0.467216
      - 0.421593
      - 0.551068
      - 0.550311
      frame_shadow:
      - 0.00095
      - 0.00155
      - 0.0004
      - 0.0003
      holes: 10
      hpa_per_m2: 5.0247
    - campaign: train_136
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.110339
      frame_area_m2:
      - 0.296418
      - 0.288242
      - 0.381982
      - 0.143697
      frame_shadow:
      - 0.00637
      - 0.02507
      - 0.00013
      - 0.01626
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_04
      state: infested
      lighting: dappled
      density_per_m2: 20.9
      images: 4
      frames: 4
      area_m2: 1.143634
      frame_area_m2:
      - 0.142685
      - 0.258628
      - 0.482357
      - 0.259964
      frame_shadow:
      - 0.00303
      - 0.0007
      - 0.00761
      - 0.00063
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_136
      tree_id: tree_05
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.074898
      frame_area_m2:
      - 0.396383
      - 0.288153
      - 0.192414
      - 0.197947
      frame_shadow:
      - 0.01185
      - 5.0e-05
      - 0.0122
      - 0.01818
      holes: 1
      hpa_per_m2: 0.9303
    - campaign: train_136
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 209.48
      images: 4
      frames: 4
      area_m2: 1.315107
      frame_area_m2:
      - 0.336184
      - 0.500096
      - 0.321045
      - 0.157782
      frame_shadow:
      - 0.01976
      - 0.00926
      - 0.01056
      - 0.01242
      holes: 52
      hpa_per_m2: 39.5405
    - campaign: train_136
      tree_id: tree_07
      state: infested
      lighting: dappled
      density_per_m2: 271.82
      images: 4
      frames: 4
      area_m2: 1.423862
      frame_area_m2:
      - 0.471009
      - 0.311036
      - 0.485746
      - 0.156071
      frame_shadow:
      - 0.00125
      - 0.00063
      - 0.00765
      - 0.00172
      holes: 24
      hpa_per_m2: 16.8556
    - campaign: train_136
      tree_id: tree_08
      state: infested
      lighting: direct_sun
      density_per_m2: 23.59
      images: 4
      frames: 4
      area_m2: 1.522065
      frame_area_m2:
      - 0.240617
      - 0.485085
      - 0.377923
      - 0.41844
      frame_shadow:
      - 0.01706
      - 0.01468
      - 0.01054
      - 0.01212
      holes: 6
      hpa_per_m2: 3.942
    - campaign: train_136
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.440746
      frame_area_m2:
      - 0.416693
      - 0.461651
      - 0.365895
      - 0.196505
      frame_shadow:
      - 4.0e-05
      - 0.0
      - 0.00071
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    evaluation:
      folded-normal:
        all:
          trees: 40
          brier: 0.16298
          log_loss: 0.63501
          auc: 0.845
          states:
            infested->healthy: 6
            infested->infested: 13
            healthy->healthy: 17
            healthy->unknown: 3
            infested->unknown: 1
          wrong: 6
          unknown: 4
          reliability:
          - bin: 0.0-0.2
            trees: 23
            mean_cm: 0.0235
            infested_fraction: 0.2609
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2412
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 3
            mean_cm: 0.4342
            infested_fraction: 0.3333
          - bin: 0.8-1.0
            trees: 13
            mean_cm: 0.986
            infested_fraction: 1.0
        dappled:
          trees: 6
          brier: 0.00106
          log_loss: 0.01881
          auc: 1.0
          states:
            healthy->healthy: 3
            infested->infested: 3
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.0365
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 18
          brier: 0.13072
          log_loss: 0.49314
          auc: 0.8333
          states:
            infested->healthy: 2
            infested->infested: 4
            healthy->healthy: 9
            healthy->unknown: 3
          wrong: 2
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0233
            infested_fraction: 0.1818
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2412
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.4427
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9548
            infested_fraction: 1.0
        overcast:
          trees: 13
          brier: 0.17494
          log_loss: 0.7018
          auc: 0.8889
          states:
            infested->infested: 6
            infested->healthy: 2
            healthy->healthy: 4
            infested->unknown: 1
          wrong: 2
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0167
            infested_fraction: 0.3333
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4174
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 6
            mean_cm: 0.9999
            infested_fraction: 1.0
        overexposed:
          trees: 2
          brier: 0.45942
          log_loss: 1.59844
          auc: 1.0
          states:
            infested->healthy: 1
            healthy->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0292
            infested_fraction: 0.5
        underexposed:
          trees: 1
          brier: 0.96683
          log_loss: 4.09072
          auc: null
          states:
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0167
            infested_fraction: 1.0
        per_tree:
        - campaign: test_231
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 2.0025
          hpa_per_m2: 0.499
          p_healthy: 0.7555
          p_infested: 0.04169
          cm: 0.0523
          state: healthy
        - campaign: test_231
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 1.0214
          hpa_per_m2: 6.853
          p_healthy: 1.369e-96
          p_infested: 0.03911
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 45
          area_m2: 1.9477
          hpa_per_m2: 23.104
          p_healthy: 0.0
          p_infested: 0.02011
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_03
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.7297
          hpa_per_m2: 0.578
          p_healthy: 0.5064
          p_infested: 0.04168
          cm: 0.0761
          state: healthy
        - campaign: test_231
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 1.2924
          hpa_per_m2: 1.548
          p_healthy: 3.025e-05
          p_infested: 0.04156
          cm: 0.9993
          state: infested
        - campaign: test_231
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9246
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_231
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.2841
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_231
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5248
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_231
          tree_id: tree_08
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.0148
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_231
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.207
          hpa_per_m2: 0.906
          p_healthy: 0.05086
          p_infested: 0.04165
          cm: 0.4502
          state: unknown
        - campaign: test_232
          tree_id: tree_00
          truth: infested
          lighting: overexposed
          images: 4
          holes: 1
          area_m2: 2.2447
          hpa_per_m2: 0.446
          p_healthy: 0.9608
          p_infested: 0.04169
          cm: 0.0416
          state: healthy
        - campaign: test_232
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.76
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_232
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 108
          area_m2: 1.8321
          hpa_per_m2: 58.947
          p_healthy: 0.0
          p_infested: 0.0003621
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4572
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_232
          tree_id: tree_04
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7731
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_232
          tree_id: tree_05
          truth: infested
          lighting: overcast
          images: 4
          holes: 41
          area_m2: 2.6078
          hpa_per_m2: 15.722
          p_healthy: 0.0
          p_infested: 0.02975
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.0242
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_232
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 1.8506
          hpa_per_m2: 2.702
          p_healthy: 2.684e-15
          p_infested: 0.04128
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6925
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_232
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9189
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9997
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.1179
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.1633
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 12
          area_m2: 1.9525
          hpa_per_m2: 6.146
          p_healthy: 9.371e-78
          p_infested: 0.0396
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_04
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.9823
          hpa_per_m2: 0.504
          p_healthy: 0.7375
          p_infested: 0.04169
          cm: 0.0535
          state: healthy
        - campaign: test_233
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0463
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.9414
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_233
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 3.2751
          hpa_per_m2: 1.832
          p_healthy: 3.243e-07
          p_infested: 0.04151
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 19
          area_m2: 2.2693
          hpa_per_m2: 8.373
          p_healthy: 5.22e-144
          p_infested: 0.03789
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.2693
          hpa_per_m2: 0.788
          p_healthy: 0.131
          p_infested: 0.04166
          cm: 0.2412
          state: unknown
        - campaign: test_234
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.1123
          hpa_per_m2: 0.899
          p_healthy: 0.05408
          p_infested: 0.04165
          cm: 0.4351
          state: unknown
        - campaign: test_234
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.5824
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_234
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.8382
          hpa_per_m2: 1.088
          p_healthy: 0.009191
          p_infested: 0.04163
          cm: 0.8192
          state: infested
        - campaign: test_234
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 3.1225
          hpa_per_m2: 2.242
          p_healthy: 1.229e-10
          p_infested: 0.04141
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 17
          area_m2: 1.3114
          hpa_per_m2: 12.963
          p_healthy: 0.0
          p_infested: 0.03314
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_05
          truth: infested
          lighting: dappled
          images: 4
          holes: 117
          area_m2: 1.5993
          hpa_per_m2: 73.159
          p_healthy: 0.0
          p_infested: 2.787e-05
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 2.2461
          hpa_per_m2: 0.89
          p_healthy: 0.05815
          p_infested: 0.04165
          cm: 0.4174
          state: unknown
        - campaign: test_234
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0268
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_234
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0181
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
        - campaign: test_234
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6446
          hpa_per_m2: 0.0
          p_healthy: 2.451
          p_infested: 0.0417
          cm: 0.0167
          state: healthy
      poisson-gamma:
        all:
          trees: 40
          brier: 0.12624
          log_loss: 0.39901
          auc: 0.8475
          states:
            infested->unknown: 3
            infested->infested: 13
            healthy->unknown: 5
            healthy->healthy: 15
            infested->healthy: 4
          wrong: 4
          unknown: 8
          reliability:
          - bin: 0.0-0.2
            trees: 19
            mean_cm: 0.1051
            infested_fraction: 0.2105
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2723
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5014
            infested_fraction: 0.5
          - bin: 0.6-0.8
            trees: 3
            mean_cm: 0.706
            infested_fraction: 0.6667
          - bin: 0.8-1.0
            trees: 13
            mean_cm: 0.9995
            infested_fraction: 1.0
        dappled:
          trees: 6
          brier: 0.08179
          log_loss: 0.22525
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 2
            infested->infested: 3
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0867
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6896
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 18
          brier: 0.10785
          log_loss: 0.35002
          auc: 0.8889
          states:
            infested->unknown: 2
            infested->infested: 3
            healthy->healthy: 8
            healthy->unknown: 4
            infested->healthy: 1
          wrong: 1
          unknown: 6
          reliability:
          - bin: 0.0-0.2
            trees: 9
            mean_cm: 0.1261
            infested_fraction: 0.1111
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2723
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5014
            infested_fraction: 0.5
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6287
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9994
            infested_fraction: 1.0
        overcast:
          trees: 13
          brier: 0.13214
          log_loss: 0.41753
          auc: 0.8889
          states:
            infested->infested: 7
            infested->healthy: 2
            healthy->healthy: 4
          wrong: 2
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0886
            infested_fraction: 0.3333
          - bin: 0.8-1.0
            trees: 7
            mean_cm: 0.9994
            infested_fraction: 1.0
        overexposed:
          trees: 2
          brier: 0.02336
          log_loss: 0.15414
          auc: 1.0
          states:
            infested->unknown: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0813
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7997
            infested_fraction: 1.0
        underexposed:
          trees: 1
          brier: 0.85314
          log_loss: 2.57252
          auc: null
          states:
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0763
            infested_fraction: 1.0
        per_tree:
        - campaign: test_231
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 2.0025
          hpa_per_m2: 0.499
          p_healthy: 0.08083
          p_infested: 0.05657
          cm: 0.4117
          state: unknown
        - campaign: test_231
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 1.0214
          hpa_per_m2: 6.853
          p_healthy: 3.777e-17
          p_infested: 0.03638
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 45
          area_m2: 1.9477
          hpa_per_m2: 23.104
          p_healthy: 8.588e-18
          p_infested: 0.005481
          cm: 1.0
          state: infested
        - campaign: test_231
          tree_id: tree_03
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.7297
          hpa_per_m2: 0.578
          p_healthy: 0.02792
          p_infested: 0.06204
          cm: 0.6896
          state: unknown
        - campaign: test_231
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 1.2924
          hpa_per_m2: 1.548
          p_healthy: 6.125e-05
          p_infested: 0.05981
          cm: 0.999
          state: infested
        - campaign: test_231
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9246
          hpa_per_m2: 0.0
          p_healthy: 0.7019
          p_infested: 0.08795
          cm: 0.1113
          state: healthy
        - campaign: test_231
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.2841
          hpa_per_m2: 0.0
          p_healthy: 0.9923
          p_infested: 0.1147
          cm: 0.1036
          state: healthy
        - campaign: test_231
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5248
          hpa_per_m2: 0.0
          p_healthy: 0.9895
          p_infested: 0.1025
          cm: 0.0939
          state: healthy
        - campaign: test_231
          tree_id: tree_08
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.0148
          hpa_per_m2: 0.0
          p_healthy: 0.9864
          p_infested: 0.08533
          cm: 0.0796
          state: healthy
        - campaign: test_231
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.207
          hpa_per_m2: 0.906
          p_healthy: 0.1205
          p_infested: 0.04355
          cm: 0.2655
          state: unknown
        - campaign: test_232
          tree_id: tree_00
          truth: infested
          lighting: overexposed
          images: 4
          holes: 1
          area_m2: 2.2447
          hpa_per_m2: 0.446
          p_healthy: 0.01318
          p_infested: 0.05261
          cm: 0.7997
          state: unknown
        - campaign: test_232
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.76
          hpa_per_m2: 0.0
          p_healthy: 0.8347
          p_infested: 0.09328
          cm: 0.1005
          state: healthy
        - campaign: test_232
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 108
          area_m2: 1.8321
          hpa_per_m2: 58.947
          p_healthy: 3.539e-65
          p_infested: 0.0006188
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4572
          hpa_per_m2: 0.0
          p_healthy: 0.3426
          p_infested: 0.07482
          cm: 0.1792
          state: healthy
        - campaign: test_232
          tree_id: tree_04
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7731
          hpa_per_m2: 0.0
          p_healthy: 0.609
          p_infested: 0.09283
          cm: 0.1323
          state: healthy
        - campaign: test_232
          tree_id: tree_05
          truth: infested
          lighting: overcast
          images: 4
          holes: 41
          area_m2: 2.6078
          hpa_per_m2: 15.722
          p_healthy: 7.74e-82
          p_infested: 0.006925
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.0242
          hpa_per_m2: 0.0
          p_healthy: 0.9822
          p_infested: 0.06517
          cm: 0.0622
          state: healthy
        - campaign: test_232
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 1.8506
          hpa_per_m2: 2.702
          p_healthy: 5.748e-11
          p_infested: 0.0341
          cm: 1.0
          state: infested
        - campaign: test_232
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6925
          hpa_per_m2: 0.0
          p_healthy: 0.9899
          p_infested: 0.09571
          cm: 0.0882
          state: healthy
        - campaign: test_232
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9189
          hpa_per_m2: 0.0
          p_healthy: 0.9945
          p_infested: 0.1423
          cm: 0.1252
          state: healthy
        - campaign: test_233
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9997
          hpa_per_m2: 0.0
          p_healthy: 0.9822
          p_infested: 0.06553
          cm: 0.0625
          state: healthy
        - campaign: test_233
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.1179
          hpa_per_m2: 0.0
          p_healthy: 0.7659
          p_infested: 0.1254
          cm: 0.1407
          state: healthy
        - campaign: test_233
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.1633
          hpa_per_m2: 0.0
          p_healthy: 0.985
          p_infested: 0.08141
          cm: 0.0763
          state: healthy
        - campaign: test_233
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 12
          area_m2: 1.9525
          hpa_per_m2: 6.146
          p_healthy: 9.551e-22
          p_infested: 0.02086
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_04
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.9823
          hpa_per_m2: 0.504
          p_healthy: 0.1355
          p_infested: 0.05694
          cm: 0.2959
          state: unknown
        - campaign: test_233
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0463
          hpa_per_m2: 0.0
          p_healthy: 0.9504
          p_infested: 0.1309
          cm: 0.1211
          state: healthy
        - campaign: test_233
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.9414
          hpa_per_m2: 0.0
          p_healthy: 0.9884
          p_infested: 0.08745
          cm: 0.0813
          state: healthy
        - campaign: test_233
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 3.2751
          hpa_per_m2: 1.832
          p_healthy: 4.317e-05
          p_infested: 0.02315
          cm: 0.9981
          state: infested
        - campaign: test_233
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 19
          area_m2: 2.2693
          hpa_per_m2: 8.373
          p_healthy: 1.61e-39
          p_infested: 0.01448
          cm: 1.0
          state: infested
        - campaign: test_233
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.2693
          hpa_per_m2: 0.788
          p_healthy: 0.2187
          p_infested: 0.07512
          cm: 0.2556
          state: unknown
        - campaign: test_234
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.1123
          hpa_per_m2: 0.899
          p_healthy: 0.05628
          p_infested: 0.08136
          cm: 0.5911
          state: unknown
        - campaign: test_234
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.5824
          hpa_per_m2: 0.0
          p_healthy: 0.808
          p_infested: 0.07239
          cm: 0.0822
          state: healthy
        - campaign: test_234
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.8382
          hpa_per_m2: 1.088
          p_healthy: 0.02873
          p_infested: 0.04866
          cm: 0.6287
          state: unknown
        - campaign: test_234
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 3.1225
          hpa_per_m2: 2.242
          p_healthy: 8.393e-14
          p_infested: 0.0223
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 17
          area_m2: 1.3114
          hpa_per_m2: 12.963
          p_healthy: 1.892e-38
          p_infested: 0.01685
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_05
          truth: infested
          lighting: dappled
          images: 4
          holes: 117
          area_m2: 1.5993
          hpa_per_m2: 73.159
          p_healthy: 3.048e-234
          p_infested: 0.0003078
          cm: 1.0
          state: infested
        - campaign: test_234
          tree_id: tree_06
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 2.2461
          hpa_per_m2: 0.89
          p_healthy: 0.0001406
          p_infested: 0.04308
          cm: 0.9967
          state: infested
        - campaign: test_234
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0268
          hpa_per_m2: 0.0
          p_healthy: 0.8905
          p_infested: 0.1325
          cm: 0.1295
          state: healthy
        - campaign: test_234
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0181
          hpa_per_m2: 0.0
          p_healthy: 0.8328
          p_infested: 0.1332
          cm: 0.1379
          state: healthy
        - campaign: test_234
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.6446
          hpa_per_m2: 0.0
          p_healthy: 0.9903
          p_infested: 0.09754
          cm: 0.0897
          state: healthy
