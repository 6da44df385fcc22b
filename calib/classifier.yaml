# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5) and Gamma hole-rate distributions
# (poisson-gamma) for healthy and infested trees, the training trees, and held-out scores.
format: barkscan-classifier
version: 1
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
    trees:
    - campaign: train_121
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.615531
      frame_area_m2:
      - 0.875218
      - 0.926229
      - 1.08376
      - 0.730323
      frame_shadow:
      - 5.0e-05
      - 8.0e-05
      - 5.0e-05
      - 0.00011
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_01
      state: infested
      lighting: underexposed
      density_per_m2: 44.98
      images: 4
      frames: 4
      area_m2: 1.354978
      frame_area_m2:
      - 0.337855
      - 0.45853
      - 0.401189
      - 0.157405
      frame_shadow:
      - 0.00059
      - 0.00014
      - 0.00046
      - 0.0004
      holes: 13
      hpa_per_m2: 9.5943
    - campaign: train_121
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180286
      frame_area_m2:
      - 0.43348
      - 0.349608
      - 0.269141
      - 0.128058
      frame_shadow:
      - 0.00934
      - 0.00897
      - 0.01216
      - 0.00641
      holes: 1
      hpa_per_m2: 0.8473
    - campaign: train_121
      tree_id: tree_03
      state: infested
      lighting: dappled
      density_per_m2: 121.3
      images: 4
      frames: 4
      area_m2: 2.856195
      frame_area_m2:
      - 1.055347
      - 0.566838
      - 0.822382
      - 0.411627
      frame_shadow:
      - 0.00015
      - 0.00193
      - 0.00075
      - 0.00062
      holes: 62
      hpa_per_m2: 21.7072
    - campaign: train_121
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 29.44
      images: 4
      frames: 4
      area_m2: 1.698017
      frame_area_m2:
      - 0.311752
      - 0.293369
      - 0.567437
      - 0.525459
      frame_shadow:
      - 0.01552
      - 0.01375
      - 0.01134
      - 0.01488
      holes: 16
      hpa_per_m2: 9.4228
    - campaign: train_121
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 18.57
      images: 4
      frames: 4
      area_m2: 2.071273
      frame_area_m2:
      - 0.688364
      - 0.614217
      - 0.451067
      - 0.317624
      frame_shadow:
      - 0.00228
      - 0.00088
      - 0.00071
      - 0.00429
      holes: 2
      hpa_per_m2: 0.9656
    - campaign: train_121
      tree_id: tree_06
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.014948
      frame_area_m2:
      - 0.434751
      - 0.151297
      - 0.745353
      - 0.683547
      frame_shadow:
      - 7.0e-05
      - 0.00013
      - 5.0e-05
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.847672
      frame_area_m2:
      - 0.430448
      - 0.537609
      - 0.404749
      - 0.474866
      frame_shadow:
      - 0.0002
      - 0.00024
      - 0.00079
      - 0.00023
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 38.11
      images: 4
      frames: 4
      area_m2: 2.141319
      frame_area_m2:
      - 0.577734
      - 0.424097
      - 0.484268
      - 0.65522
      frame_shadow:
      - 0.00043
      - 0.00096
      - 0.002
      - 0.0008
      holes: 31
      hpa_per_m2: 14.4771
    - campaign: train_121
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.98988
      frame_area_m2:
      - 0.184106
      - 0.499
      - 0.150069
      - 0.156704
      frame_shadow:
      - 0.01957
      - 0.0333
      - 0.01412
      - 0.00776
      holes: 7
      hpa_per_m2: 7.0716
    - campaign: train_122
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.845389
      frame_area_m2:
      - 0.610461
      - 0.347031
      - 0.379206
      - 0.50869
      frame_shadow:
      - 0.021
      - 0.00576
      - 0.01023
      - 0.00612
      holes: 10
      hpa_per_m2: 5.4189
    - campaign: train_122
      tree_id: tree_01
      state: infested
      lighting: overcast
      density_per_m2: 46.8
      images: 4
      frames: 4
      area_m2: 1.956724
      frame_area_m2:
      - 0.514217
      - 0.706348
      - 0.387709
      - 0.348451
      frame_shadow:
      - 0.00018
      - 1.0e-05
      - 0.00018
      - 0.00029
      holes: 24
      hpa_per_m2: 12.2654
    - campaign: train_122
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 164.92
      images: 4
      frames: 4
      area_m2: 1.121561
      frame_area_m2:
      - 0.599551
      - 0.138806
      - 0.251778
      - 0.131426
      frame_shadow:
      - 4.0e-05
      - 0.00096
      - 0.00065
      - 0.00092
      holes: 82
      hpa_per_m2: 73.1124
    - campaign: train_122
      tree_id: tree_03
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.506489
      frame_area_m2:
      - 0.510156
      - 0.945449
      - 0.637183
      - 0.413701
      frame_shadow:
      - 0.00021
      - 0.00125
      - 0.0001
      - 0.00087
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_04
      state: infested
      lighting: overcast
      density_per_m2: 71.74
      images: 4
      frames: 4
      area_m2: 1.963632
      frame_area_m2:
      - 0.707998
      - 0.354564
      - 0.232746
      - 0.668325
      frame_shadow:
      - 0.00019
      - 0.001
      - 0.00057
      - 0.00183
      holes: 51
      hpa_per_m2: 25.9723
    - campaign: train_122
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 180.23
      images: 4
      frames: 4
      area_m2: 1.771818
      frame_area_m2:
      - 0.387135
      - 0.525867
      - 0.39142
      - 0.467396
      frame_shadow:
      - 0.00072
      - 0.00181
      - 0.00071
      - 0.00011
      holes: 58
      hpa_per_m2: 32.7347
    - campaign: train_122
      tree_id: tree_06
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.766089
      frame_area_m2:
      - 0.24041
      - 1.01931
      - 0.189305
      - 0.317063
      frame_shadow:
      - 0.00466
      - 0.00089
      - 0.00225
      - 0.00047
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.734362
      frame_area_m2:
      - 0.475032
      - 0.377565
      - 0.451222
      - 0.430543
      frame_shadow:
      - 0.00014
      - 0.0002
      - 9.0e-05
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.072726
      frame_area_m2:
      - 0.886734
      - 0.982011
      - 1.01943
      - 0.18455
      frame_shadow:
      - 0.00117
      - 0.00211
      - 0.00175
      - 0.00148
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 119.57
      images: 4
      frames: 4
      area_m2: 1.896277
      frame_area_m2:
      - 0.633214
      - 0.193473
      - 0.546323
      - 0.523267
      frame_shadow:
      - 0.00534
      - 0.01246
      - 0.01716
      - 0.02025
      holes: 136
      hpa_per_m2: 71.7195
    - campaign: train_123
      tree_id: tree_00
      state: infested
      lighting: overcast
      density_per_m2: 23.71
      images: 4
      frames: 4
      area_m2: 2.30531
      frame_area_m2:
      - 0.426309
      - 0.831101
      - 0.564425
      - 0.483474
      frame_shadow:
      - 0.00031
      - 7.0e-05
      - 0.00076
      - 0.00022
      holes: 63
      hpa_per_m2: 27.3282
    - campaign: train_123
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.574485
      frame_area_m2:
      - 0.304948
      - 0.430432
      - 0.654822
      - 0.184284
      frame_shadow:
      - 0.00264
      - 0.00332
      - 0.00048
      - 0.00071
      holes: 1
      hpa_per_m2: 0.6351
    - campaign: train_123
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 17.97
      images: 4
      frames: 4
      area_m2: 3.63885
      frame_area_m2:
      - 0.836499
      - 0.884872
      - 1.114236
      - 0.803243
      frame_shadow:
      - 0.00055
      - 0.0001
      - 3.0e-05
      - 6.0e-05
      holes: 11
      hpa_per_m2: 3.0229
    - campaign: train_123
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.159614
      frame_area_m2:
      - 0.693326
      - 0.229671
      - 0.352966
      - 0.88365
      frame_shadow:
      - 0.01055
      - 0.01774
      - 0.0076
      - 0.01457
      holes: 5
      hpa_per_m2: 2.3152
    - campaign: train_123
      tree_id: tree_04
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.423211
      frame_area_m2:
      - 0.30299
      - 0.52574
      - 0.381045
      - 0.213436
      frame_shadow:
      - 9.0e-05
      - 6.0e-05
      - 7.0e-05
      - 0.00041
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 66.27
      images: 4
      frames: 4
      area_m2: 1.575875
      frame_area_m2:
      - 0.647055
      - 0.198843
      - 0.201011
      - 0.528966
      frame_shadow:
      - 0.00023
      - 0.00227
      - 0.00191
      - 0.00101
      holes: 41
      hpa_per_m2: 26.0173
    - campaign: train_123
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 198.43
      images: 4
      frames: 4
      area_m2: 2.226787
      frame_area_m2:
      - 0.674155
      - 0.212939
      - 0.719159
      - 0.620535
      frame_shadow:
      - 0.0147
      - 0.01549
      - 0.00688
      - 0.01427
      holes: 208
      hpa_per_m2: 93.4081
    - campaign: train_123
      tree_id: tree_07
      state: infested
      lighting: overcast
      density_per_m2: 72.99
      images: 4
      frames: 4
      area_m2: 1.637653
      frame_area_m2:
      - 0.463739
      - 0.339381
      - 0.513233
      - 0.3213
      frame_shadow:
      - 0.00205
      - 0.00018
      - 0.00014
      - 0.00036
      holes: 38
      hpa_per_m2: 23.2039
    - campaign: train_123
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 4.143842
      frame_area_m2:
      - 1.163254
      - 0.824176
      - 0.972064
      - 1.184348
      frame_shadow:
      - 0.01346
      - 0.01519
      - 0.00022
      - 0.00265
      holes: 2
      hpa_per_m2: 0.4826
    - campaign: train_123
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.087491
      frame_area_m2:
      - 0.722951
      - 0.77974
      - 0.799534
      - 0.785266
      frame_shadow:
      - 0.01028
      - 0.01969
      - 0.00023
      - 0.00542
      holes: 8
      hpa_per_m2: 2.5911
    - campaign: train_124
      tree_id: tree_00
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.987514
      frame_area_m2:
      - 0.937986
      - 0.565226
      - 1.04648
      - 0.437822
      frame_shadow:
      - 0.00013
      - 0.00032
      - 9.0e-05
      - 0.00026
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_01
      state: infested
      lighting: dappled
      density_per_m2: 132.93
      images: 4
      frames: 4
      area_m2: 1.395068
      frame_area_m2:
      - 0.429843
      - 0.311684
      - 0.235705
      - 0.417837
      frame_shadow:
      - 0.00217
      - 0.00232
      - 0.0003
      - 0.00084
      holes: 74
      hpa_per_m2: 53.044
    - campaign: train_124
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.922557
      frame_area_m2:
      - 0.832492
      - 0.593488
      - 0.631252
      - 0.865325
      frame_shadow:
      - 0.01481
      - 0.0114
      - 0.01738
      - 0.01043
      holes: 12
      hpa_per_m2: 4.106
    - campaign: train_124
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 19.28
      images: 4
      frames: 4
      area_m2: 1.339688
      frame_area_m2:
      - 0.134914
      - 0.469856
      - 0.360302
      - 0.374617
      frame_shadow:
      - 5.0e-05
      - 0.0
      - 1.0e-05
      - 3.0e-05
      holes: 3
      hpa_per_m2: 2.2393
    - campaign: train_124
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 386.56
      images: 4
      frames: 4
      area_m2: 0.98033
      frame_area_m2:
      - 0.140722
      - 0.23249
      - 0.199191
      - 0.407927
      frame_shadow:
      - 0.00731
      - 0.00664
      - 0.01674
      - 0.01087
      holes: 116
      hpa_per_m2: 118.3275
    - campaign: train_124
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 15.22
      images: 4
      frames: 4
      area_m2: 1.648627
      frame_area_m2:
      - 0.599973
      - 0.370009
      - 0.223991
      - 0.454655
      frame_shadow:
      - 0.01634
      - 0.01131
      - 0.01779
      - 0.01195
      holes: 1
      hpa_per_m2: 0.6066
    - campaign: train_124
      tree_id: tree_06
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.402168
      frame_area_m2:
      - 0.299116
      - 0.419091
      - 0.547442
      - 0.136519
      frame_shadow:
      - 0.00013
      - 3.0e-05
      - 0.00012
      - 0.00015
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.37072
      frame_area_m2:
      - 0.162618
      - 0.750264
      - 0.755751
      - 0.702088
      frame_shadow:
      - 0.0003
      - 0.0003
      - 7.0e-05
      - 0.00067
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_08
      state: infested
      lighting: overcast
      density_per_m2: 119.4
      images: 4
      frames: 4
      area_m2: 2.638513
      frame_area_m2:
      - 0.451578
      - 0.504048
      - 0.688078
      - 0.994809
      frame_shadow:
      - 0.00029
      - 0.00038
      - 0.00053
      - 0.00017
      holes: 109
      hpa_per_m2: 41.3111
    - campaign: train_124
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.667314
      frame_area_m2:
      - 0.481393
      - 0.477759
      - 0.243246
      - 0.464916
      frame_shadow:
      - 0.00736
      - 0.02283
      - 0.01892
      - 7.0e-05
      holes: 9
      hpa_per_m2: 5.3979
    - campaign: train_125
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.318517
      frame_area_m2:
      - 0.848525
      - 0.16604
      - 0.676155
      - 0.627796
      frame_shadow:
      - 0.00999
      - 0.01167
      - 0.00855
      - 0.00883
      holes: 4
      hpa_per_m2: 1.7252
    - campaign: train_125
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.915033
      frame_area_m2:
      - 0.128466
      - 0.208038
      - 0.314279
      - 0.26425
      frame_shadow:
      - 6.0e-05
      - 0.00018
      - 0.00013
      - 0.00025
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 70.88
      images: 4
      frames: 4
      area_m2: 1.054996
      frame_area_m2:
      - 0.51122
      - 0.114157
      - 0.118397
      - 0.311221
      frame_shadow:
      - 0.01242
      - 0.01224
      - 0.01835
      - 0.01962
      holes: 48
      hpa_per_m2: 45.4978
    - campaign: train_125
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.76422
      frame_area_m2:
      - 0.673165
      - 0.215844
      - 0.541903
      - 0.333308
      frame_shadow:
      - 0.00101
      - 0.00064
      - 0.00074
      - 0.00073
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 175.57
      images: 4
      frames: 4
      area_m2: 1.703554
      frame_area_m2:
      - 0.372825
      - 0.322878
      - 0.42576
      - 0.582092
      frame_shadow:
      - 0.0005
      - 0.00029
      - 0.00055
      - 0.00017
      holes: 11
      hpa_per_m2: 6.4571
    - campaign: train_125
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 319.65
      images: 4
      frames: 4
      area_m2: 1.025883
      frame_area_m2:
      - 0.44977
      - 0.161766
      - 0.272909
      - 0.141437
      frame_shadow:
      - 0.00721
      - 0.00171
      - 0.00185
      - 0.00179
      holes: 121
      hpa_per_m2: 117.9472
    - campaign: train_125
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 29.37
      images: 4
      frames: 4
      area_m2: 1.858779
      frame_area_m2:
      - 0.598359
      - 0.180259
      - 0.403127
      - 0.677034
      frame_shadow:
      - 0.00444
      - 0.00177
      - 0.00302
      - 0.00046
      holes: 56
      hpa_per_m2: 30.1273
    - campaign: train_125
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.784336
      frame_area_m2:
      - 0.559538
      - 0.142891
      - 0.473796
      - 0.608111
      frame_shadow:
      - 4.0e-05
      - 0.0002
      - 0.0
      - 0.00042
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180701
      frame_area_m2:
      - 0.153609
      - 0.129504
      - 0.524467
      - 0.373122
      frame_shadow:
      - 0.00128
      - 0.00362
      - 0.00187
      - 0.001
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_09
      state: infested
      lighting: overcast
      density_per_m2: 22.68
      images: 4
      frames: 4
      area_m2: 2.711435
      frame_area_m2:
      - 0.485107
      - 0.536811
      - 0.877846
      - 0.811672
      frame_shadow:
      - 0.0004
      - 0.00038
      - 0.00016
      - 0.00017
      holes: 37
      hpa_per_m2: 13.6459
    - campaign: train_126
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.724742
      frame_area_m2:
      - 0.437655
      - 0.68583
      - 0.36453
      - 0.236728
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 0.00059
      - 0.00057
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.828996
      frame_area_m2:
      - 0.560527
      - 0.238212
      - 0.37574
      - 0.654516
      frame_shadow:
      - 0.01667
      - 0.01063
      - 0.01764
      - 0.01464
      holes: 4
      hpa_per_m2: 2.187
    - campaign: train_126
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.564441
      frame_area_m2:
      - 0.902733
      - 1.056872
      - 1.029978
      - 0.574857
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 6.0e-05
      - 0.00012
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.255215
      frame_area_m2:
      - 0.372497
      - 0.227511
      - 0.427213
      - 0.227994
      frame_shadow:
      - 0.01118
      - 0.00023
      - 0.00187
      - 0.00013
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 27.69
      images: 4
      frames: 4
      area_m2: 1.98474
      frame_area_m2:
      - 0.285858
      - 0.592307
      - 0.540838
      - 0.565737
      frame_shadow:
      - 0.02
      - 0.01358
      - 0.01676
      - 0.01666
      holes: 31
      hpa_per_m2: 15.6192
    - campaign: train_126
      tree_id: tree_05
      state: infested
      lighting: overcast
      density_per_m2: 112.68
      images: 4
      frames: 4
      area_m2: 2.186859
      frame_area_m2:
      - 0.400278
      - 0.364977
      - 0.309865
      - 1.111739
      frame_shadow:
      - 0.00031
      - 0.00044
      - 0.00064
      - 0.0002
      holes: 104
      hpa_per_m2: 47.5568
    - campaign: train_126
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 102.45
      images: 4
      frames: 4
      area_m2: 2.639501
      frame_area_m2:
      - 0.371088
      - 0.940683
      - 0.410961
      - 0.916768
      frame_shadow:
      - 0.00023
      - 6.0e-05
      - 0.00069
      - 0.00065
      holes: 33
      hpa_per_m2: 12.5024
    - campaign: train_126
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.5883
      frame_area_m2:
      - 0.341966
      - 0.258814
      - 0.339465
      - 0.648056
      frame_shadow:
      - 0.0001
      - 0.00015
      - 0.00017
      - 5.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 25.38
      images: 4
      frames: 4
      area_m2: 1.664583
      frame_area_m2:
      - 0.460085
      - 0.354821
      - 0.51954
      - 0.330138
      frame_shadow:
      - 0.00083
      - 0.00026
      - 0.00118
      - 0.00053
      holes: 62
      hpa_per_m2: 37.2466
    - campaign: train_126
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 46.95
      images: 4
      frames: 4
      area_m2: 2.179153
      frame_area_m2:
      - 0.720993
      - 0.674854
      - 0.23805
      - 0.545255
      frame_shadow:
      - 0.00117
      - 0.00065
      - 0.00044
      - 0.00012
      holes: 22
      hpa_per_m2: 10.0957
    - campaign: train_127
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 76.81
      images: 4
      frames: 4
      area_m2: 1.649744
      frame_area_m2:
      - 0.542392
      - 0.552599
      - 0.185183
      - 0.36957
      frame_shadow:
      - 0.00161
      - 0.00072
      - 0.00205
      - 0.00207
      holes: 54
      hpa_per_m2: 32.7324
    - campaign: train_127
      tree_id: tree_01
      state: infested
      lighting: overexposed
      density_per_m2: 348.06
      images: 4
      frames: 4
      area_m2: 1.960352
      frame_area_m2:
      - 0.677138
      - 0.516428
      - 0.581203
      - 0.185583
      frame_shadow:
      - 0.00023
      - 0.00032
      - 0.00055
      - 0.0005
      holes: 145
      hpa_per_m2: 73.9663
    - campaign: train_127
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.685638
      frame_area_m2:
      - 0.807113
      - 0.859957
      - 0.210918
      - 0.807651
      frame_shadow:
      - 2.0e-05
      - 0.0002
      - 0.00016
      - 2.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.627621
      frame_area_m2:
      - 0.4091
      - 0.500138
      - 0.278123
      - 0.440261
      frame_shadow:
      - 0.00076
      - 0.00156
      - 0.00272
      - 0.00199
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 81.4
      images: 4
      frames: 4
      area_m2: 2.305717
      frame_area_m2:
      - 0.204493
      - 0.635675
      - 0.689929
      - 0.775619
      frame_shadow:
      - 0.00091
      - 0.00059
      - 0.00424
      - 0.00278
      holes: 21
      hpa_per_m2: 9.1078
    - campaign: train_127
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 19.75
      images: 4
      frames: 4
      area_m2: 3.595633
      frame_area_m2:
      - 0.813721
      - 0.633032
      - 1.136076
      - 1.012803
      frame_shadow:
      - 0.01368
      - 0.00895
      - 0.01643
      - 0.01495
      holes: 9
      hpa_per_m2: 2.503
    - campaign: train_127
      tree_id: tree_06
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.338518
      frame_area_m2:
      - 0.491866
      - 0.589027
      - 0.753756
      - 0.503868
      frame_shadow:
      - 0.00568
      - 0.00932
      - 0.01804
      - 0.01484
      holes: 10
      hpa_per_m2: 4.2762
    - campaign: train_127
      tree_id: tree_07
      state: infested
      lighting: overexposed
      density_per_m2: 318.29
      images: 4
      frames: 4
      area_m2: 2.200888
      frame_area_m2:
      - 0.510684
      - 0.301717
      - 0.676367
      - 0.71212
      frame_shadow:
      - 0.00075
      - 0.00102
      - 0.00016
      - 0.00027
      holes: 231
      hpa_per_m2: 104.9576
    - campaign: train_127
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.385608
      frame_area_m2:
      - 0.322266
      - 0.364959
      - 0.494615
      - 0.203767
      frame_shadow:
      - 0.01215
      - 0.00745
      - 0.01214
      - 0.01324
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_09
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.663252
      frame_area_m2:
      - 0.479131
      - 0.546513
      - 0.252574
      - 0.385034
      frame_shadow:
      - 0.00018
      - 0.00028
      - 0.00067
      - 0.00058
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.849954
      frame_area_m2:
      - 0.971723
      - 0.942507
      - 0.92803
      - 1.007693
      frame_shadow:
      - 0.00673
      - 0.02397
      - 0.00729
      - 0.02518
      holes: 16
      hpa_per_m2: 4.1559
    - campaign: train_128
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.179681
      frame_area_m2:
      - 0.502201
      - 0.365698
      - 0.434696
      - 0.877087
      frame_shadow:
      - 0.00316
      - 0.00071
      - 0.00301
      - 0.0027
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.77472
      frame_area_m2:
      - 0.441435
      - 0.604385
      - 1.069118
      - 0.659781
      frame_shadow:
      - 0.0083
      - 0.00513
      - 6.0e-05
      - 0.00967
      holes: 1
      hpa_per_m2: 0.3604
    - campaign: train_128
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 19.62
      images: 4
      frames: 4
      area_m2: 1.211393
      frame_area_m2:
      - 0.209118
      - 0.173148
      - 0.529872
      - 0.299255
      frame_shadow:
      - 0.00801
      - 0.00868
      - 0.00565
      - 0.01529
      holes: 2
      hpa_per_m2: 1.651
    - campaign: train_128
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 45.38
      images: 4
      frames: 4
      area_m2: 0.974446
      frame_area_m2:
      - 0.202202
      - 0.252355
      - 0.355912
      - 0.163978
      frame_shadow:
      - 0.01827
      - 0.01904
      - 0.0097
      - 0.00644
      holes: 17
      hpa_per_m2: 17.4458
    - campaign: train_128
      tree_id: tree_05
      state: infested
      lighting: overexposed
      density_per_m2: 28.12
      images: 4
      frames: 4
      area_m2: 1.543128
      frame_area_m2:
      - 0.582861
      - 0.460776
      - 0.202244
      - 0.297246
      frame_shadow:
      - 0.0001
      - 0.00021
      - 0.00055
      - 0.00065
      holes: 24
      hpa_per_m2: 15.5528
    - campaign: train_128
      tree_id: tree_06
      state: infested
      lighting: overexposed
      density_per_m2: 21.59
      images: 4
      frames: 4
      area_m2: 1.526962
      frame_area_m2:
      - 0.37268
      - 0.643077
      - 0.166839
      - 0.344365
      frame_shadow:
      - 0.00011
      - 9.0e-05
      - 0.00021
      - 0.00014
      holes: 9
      hpa_per_m2: 5.8941
    - campaign: train_128
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.005811
      frame_area_m2:
      - 0.661061
      - 0.520164
      - 0.948478
      - 0.876108
      frame_shadow:
      - 0.01893
      - 0.00757
      - 0.00755
      - 0.01071
      holes: 12
      hpa_per_m2: 3.9923
    - campaign: train_128
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.015344
      frame_area_m2:
      - 0.239536
      - 0.316913
      - 0.21533
      - 0.243566
      frame_shadow:
      - 0.00867
      - 0.01691
      - 0.01234
      - 0.01425
      holes: 8
      hpa_per_m2: 7.8791
    - campaign: train_128
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 328.87
      images: 4
      frames: 4
      area_m2: 3.165692
      frame_area_m2:
      - 0.78317
      - 1.040914
      - 0.874193
      - 0.467415
      frame_shadow:
      - 0.02424
      - 0.00013
      - 0.00781
      - 0.0131
      holes: 271
      hpa_per_m2: 85.6053
    - campaign: train_129
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.298218
      frame_area_m2:
      - 0.632206
      - 0.978623
      - 0.333002
      - 0.354387
      frame_shadow:
      - 0.00026
      - 0.00041
      - 0.00017
      - 0.0003
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.38733
      frame_area_m2:
      - 0.672623
      - 0.710776
      - 0.482212
      - 0.521719
      frame_shadow:
      - 1.0e-05
      - 1.0e-05
      - 0.0
      - 0.0
      holes: 1
      hpa_per_m2: 0.4189
    - campaign: train_129
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 353.14
      images: 4
      frames: 4
      area_m2: 1.366467
      frame_area_m2:
      - 0.39325
      - 0.408858
      - 0.213389
      - 0.350969
      frame_shadow:
      - 0.00115
      - 0.00069
      - 0.00122
      - 0.00086
      holes: 155
      hpa_per_m2: 113.4312
    - campaign: train_129
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 31.61
      images: 4
      frames: 4
      area_m2: 0.995237
      frame_area_m2:
      - 0.217451
      - 0.292949
      - 0.296293
      - 0.188544
      frame_shadow:
      - 0.00028
      - 0.00033
      - 0.00043
      - 0.00071
      holes: 68
      hpa_per_m2: 68.3254
    - campaign: train_129
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 50.57
      images: 4
      frames: 4
      area_m2: 1.732862
      frame_area_m2:
      - 0.527999
      - 0.282867
      - 0.634199
      - 0.287796
      frame_shadow:
      - 0.00722
      - 0.00955
      - 0.02183
      - 0.01335
      holes: 29
      hpa_per_m2: 16.7353
    - campaign: train_129
      tree_id: tree_05
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.292265
      frame_area_m2:
      - 0.413313
      - 0.426102
      - 0.213936
      - 0.238915
      frame_shadow:
      - 0.00084
      - 0.00081
      - 0.00096
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 22.69
      images: 4
      frames: 4
      area_m2: 2.994617
      frame_area_m2:
      - 0.639677
      - 0.729585
      - 0.927296
      - 0.69806
      frame_shadow:
      - 0.00017
      - 0.00018
      - 0.00092
      - 0.00012
      holes: 24
      hpa_per_m2: 8.0144
    - campaign: train_129
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.673863
      frame_area_m2:
      - 0.374605
      - 0.959595
      - 1.000509
      - 0.339154
      frame_shadow:
      - 0.01718
      - 0.00285
      - 0.01361
      - 0.01308
      holes: 3
      hpa_per_m2: 1.122
    - campaign: train_129
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.623257
      frame_area_m2:
      - 0.213809
      - 0.55305
      - 0.372434
      - 0.483964
      frame_shadow:
      - 0.00048
      - 0.00104
      - 0.00265
      - 0.00229
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_09
      state: infested
      lighting: underexposed
      density_per_m2: 277.95
      images: 4
      frames: 4
      area_m2: 1.72397
      frame_area_m2:
      - 0.170755
      - 0.46933
      - 0.6012
      - 0.482685
      frame_shadow:
      - 0.00125
      - 0.00046
      - 0.00367
      - 0.00046
      holes: 84
      hpa_per_m2: 48.7247
    - campaign: train_130
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 53.94
      images: 4
      frames: 4
      area_m2: 1.148193
      frame_area_m2:
      - 0.223179
      - 0.485982
      - 0.201687
      - 0.237345
      frame_shadow:
      - 0.00488
      - 0.00022
      - 0.00631
      - 0.0044
      holes: 69
      hpa_per_m2: 60.0944
    - campaign: train_130
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.251927
      frame_area_m2:
      - 0.247366
      - 0.111392
      - 0.419494
      - 0.473674
      frame_shadow:
      - 0.00521
      - 0.00666
      - 0.02442
      - 0.00254
      holes: 3
      hpa_per_m2: 2.3963
    - campaign: train_130
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.648328
      frame_area_m2:
      - 0.405042
      - 0.215711
      - 0.973924
      - 1.053651
      frame_shadow:
      - 0.01266
      - 0.01845
      - 0.00858
      - 0.00722
      holes: 6
      hpa_per_m2: 2.2656
    - campaign: train_130
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 15.86
      images: 4
      frames: 4
      area_m2: 1.999873
      frame_area_m2:
      - 0.248065
      - 0.27201
      - 0.774444
      - 0.705353
      frame_shadow:
      - 0.00025
      - 0.00032
      - 0.00015
      - 0.00015
      holes: 14
      hpa_per_m2: 7.0004
    - campaign: train_130
      tree_id: tree_04
      state: infested
      lighting: dappled
      density_per_m2: 213.5
      images: 4
      frames: 4
      area_m2: 3.477027
      frame_area_m2:
      - 0.692798
      - 1.210245
      - 0.564197
      - 1.009787
      frame_shadow:
      - 0.00208
      - 0.00034
      - 0.00059
      - 0.00142
      holes: 345
      hpa_per_m2: 99.2227
    - campaign: train_130
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 126.81
      images: 4
      frames: 4
      area_m2: 1.821312
      frame_area_m2:
      - 0.463164
      - 0.354321
      - 0.438314
      - 0.565513
      frame_shadow:
      - 0.01392
      - 0.01042
      - 0.00982
      - 0.00591
      holes: 86
      hpa_per_m2: 47.2187
    - campaign: train_130
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 98.82
      images: 4
      frames: 4
      area_m2: 2.328984
      frame_area_m2:
      - 0.217513
      - 0.644366
      - 0.892314
      - 0.574791
      frame_shadow:
      - 0.00196
      - 0.00311
      - 0.00425
      - 0.00167
      holes: 77
      hpa_per_m2: 33.0616
    - campaign: train_130
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.312153
      frame_area_m2:
      - 0.188075
      - 0.495549
      - 0.281608
      - 0.346921
      frame_shadow:
      - 0.01061
      - 0.01498
      - 0.01396
      - 6.0e-05
      holes: 8
      hpa_per_m2: 6.0968
    - campaign: train_130
      tree_id: tree_08
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.21936
      frame_area_m2:
      - 0.219314
      - 0.285528
      - 0.495575
      - 0.218943
      frame_shadow:
      - 0.00146
      - 0.00011
      - 1.0e-05
      - 0.00016
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.479728
      frame_area_m2:
      - 0.469698
      - 0.759544
      - 0.435598
      - 0.814888
      frame_shadow:
      - 0.00019
      - 4.0e-05
      - 7.0e-05
      - 0.00032
      holes: 0
      hpa_per_m2: 0.0
    evaluation:
      folded-normal:
        all:
          trees: 80
          brier: 0.06613
          log_loss: 0.34184
          auc: 0.9731
          states:
            healthy->healthy: 38
            infested->infested: 34
            healthy->unknown: 2
            infested->healthy: 5
            infested->unknown: 1
          wrong: 5
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 43
            mean_cm: 0.0173
            infested_fraction: 0.1163
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.3054
            infested_fraction: 0.5
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5912
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 34
            mean_cm: 0.9904
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.00221
          log_loss: 0.0143
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 0.9661
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.0583
          log_loss: 0.17728
          auc: 0.9844
          states:
            healthy->healthy: 10
            infested->infested: 14
            healthy->unknown: 2
            infested->unknown: 1
            infested->healthy: 1
          wrong: 1
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0502
            infested_fraction: 0.0909
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.3054
            infested_fraction: 0.5
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5912
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 14
            mean_cm: 0.9947
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.13067
          log_loss: 0.92097
          auc: 0.9545
          states:
            infested->infested: 8
            healthy->healthy: 10
            infested->healthy: 3
          wrong: 3
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 13
            mean_cm: 0.0103
            infested_fraction: 0.2308
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 0.9937
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.08855
          log_loss: 0.28492
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 6
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 7
            mean_cm: 0.0085
            infested_fraction: 0.1429
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.992
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 1.0e-05
          log_loss: 0.00102
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.998
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.5948
          hpa_per_m2: 1.254
          p_healthy: 0.2824
          p_infested: 0.01601
          cm: 0.0537
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.306
          p_infested: 0.01601
          cm: 0.0497
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 3.516e-286
          p_infested: 0.003185
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 65
          area_m2: 1.0948
          hpa_per_m2: 59.373
          p_healthy: 8.702e-125
          p_infested: 0.007988
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 99
          area_m2: 2.0735
          hpa_per_m2: 47.746
          p_healthy: 3.957e-81
          p_infested: 0.01024
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.5672
          hpa_per_m2: 1.276
          p_healthy: 0.2811
          p_infested: 0.01601
          cm: 0.0539
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 19
          area_m2: 2.2127
          hpa_per_m2: 8.587
          p_healthy: 0.0008342
          p_infested: 0.01581
          cm: 0.9499
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 138
          area_m2: 1.998
          hpa_per_m2: 69.068
          p_healthy: 1.949e-168
          p_infested: 0.006231
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.6814
          hpa_per_m2: 4.758
          p_healthy: 0.05157
          p_infested: 0.01596
          cm: 0.2363
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 15
          area_m2: 1.2595
          hpa_per_m2: 11.909
          p_healthy: 3.423e-06
          p_infested: 0.01561
          cm: 0.9998
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 33
          area_m2: 1.145
          hpa_per_m2: 28.821
          p_healthy: 2.449e-30
          p_infested: 0.01364
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 0.2539
          p_infested: 0.01601
          cm: 0.0593
          state: healthy
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 167
          area_m2: 2.3556
          hpa_per_m2: 70.894
          p_healthy: 2.165e-177
          p_infested: 0.005921
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 15
          area_m2: 1.4523
          hpa_per_m2: 10.328
          p_healthy: 5.844e-05
          p_infested: 0.01571
          cm: 0.9963
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 23
          area_m2: 1.1858
          hpa_per_m2: 19.396
          p_healthy: 2.086e-14
          p_infested: 0.01491
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 220
          area_m2: 0.9816
          hpa_per_m2: 224.116
          p_healthy: 0.0
          p_infested: 6.852e-07
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 103
          area_m2: 2.657
          hpa_per_m2: 38.766
          p_healthy: 6.752e-54
          p_infested: 0.01194
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 91
          area_m2: 1.6118
          hpa_per_m2: 56.459
          p_healthy: 5.898e-113
          p_infested: 0.008544
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.933
          hpa_per_m2: 1.552
          p_healthy: 0.2639
          p_infested: 0.01601
          cm: 0.0572
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 94
          area_m2: 1.8602
          hpa_per_m2: 50.532
          p_healthy: 9.966e-91
          p_infested: 0.009693
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 2.1642
          hpa_per_m2: 8.317
          p_healthy: 0.001205
          p_infested: 0.01582
          cm: 0.9292
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 0.1741
          p_infested: 0.016
          cm: 0.0842
          state: healthy
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 31
          area_m2: 3.3976
          hpa_per_m2: 9.124
          p_healthy: 0.000387
          p_infested: 0.01578
          cm: 0.9761
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 354
          area_m2: 2.2774
          hpa_per_m2: 155.439
          p_healthy: 0.0
          p_infested: 0.0001282
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 1.3358
          hpa_per_m2: 11.977
          p_healthy: 3.002e-06
          p_infested: 0.0156
          cm: 0.9998
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.9245
          hpa_per_m2: 1.559
          p_healthy: 0.2635
          p_infested: 0.01601
          cm: 0.0573
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 69
          area_m2: 1.1399
          hpa_per_m2: 60.53
          p_healthy: 1.198e-129
          p_infested: 0.00777
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 57
          area_m2: 2.4741
          hpa_per_m2: 23.038
          p_healthy: 7.965e-20
          p_infested: 0.01447
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 2.2529
          hpa_per_m2: 0.444
          p_healthy: 0.3155
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 71
          area_m2: 1.7141
          hpa_per_m2: 41.421
          p_healthy: 2.325e-61
          p_infested: 0.01145
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 34
          area_m2: 2.4739
          hpa_per_m2: 13.744
          p_healthy: 7.671e-08
          p_infested: 0.01546
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 81
          area_m2: 2.1456
          hpa_per_m2: 37.752
          p_healthy: 3.539e-51
          p_infested: 0.01213
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.0739
          hpa_per_m2: 0.964
          p_healthy: 0.2974
          p_infested: 0.01601
          cm: 0.0511
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.8812
          hpa_per_m2: 5.553
          p_healthy: 0.0266
          p_infested: 0.01593
          cm: 0.3746
          state: unknown
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 39
          area_m2: 1.2606
          hpa_per_m2: 30.938
          p_healthy: 9.035e-35
          p_infested: 0.0133
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 155
          area_m2: 1.6469
          hpa_per_m2: 94.114
          p_healthy: 1.078e-311
          p_infested: 0.002753
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.4751
          hpa_per_m2: 6.464
          p_healthy: 0.01099
          p_infested: 0.0159
          cm: 0.5912
          state: unknown
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 13
          area_m2: 1.723
          hpa_per_m2: 7.545
          p_healthy: 0.00324
          p_infested: 0.01586
          cm: 0.8304
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.2738
          hpa_per_m2: 0.785
          p_healthy: 0.305
          p_infested: 0.01601
          cm: 0.0499
          state: healthy
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 2.3225
          hpa_per_m2: 22.821
          p_healthy: 1.784e-19
          p_infested: 0.0145
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 171
          area_m2: 1.3258
          hpa_per_m2: 128.978
          p_healthy: 0.0
          p_infested: 0.0005799
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 278
          area_m2: 1.8904
          hpa_per_m2: 147.057
          p_healthy: 0.0
          p_infested: 0.0002132
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 382
          area_m2: 2.4564
          hpa_per_m2: 155.513
          p_healthy: 0.0
          p_infested: 0.0001276
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.0425
          hpa_per_m2: 1.919
          p_healthy: 0.2382
          p_infested: 0.01601
          cm: 0.063
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 32
          area_m2: 2.1569
          hpa_per_m2: 14.836
          p_healthy: 6.172e-09
          p_infested: 0.01537
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 74
          area_m2: 0.8244
          hpa_per_m2: 89.757
          p_healthy: 1.291e-283
          p_infested: 0.003232
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.7746
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.3206
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 3.0653
          hpa_per_m2: 1.957
          p_healthy: 0.2353
          p_infested: 0.01601
          cm: 0.0637
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 224
          area_m2: 1.8322
          hpa_per_m2: 122.256
          p_healthy: 0.0
          p_infested: 0.0008134
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.8725
          hpa_per_m2: 3.204
          p_healthy: 0.14
          p_infested: 0.01599
          cm: 0.1025
          state: healthy
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 14
          area_m2: 1.4226
          hpa_per_m2: 9.841
          p_healthy: 0.0001291
          p_infested: 0.01574
          cm: 0.9919
          state: infested
      poisson-gamma:
        all:
          trees: 80
          brier: 0.0421
          log_loss: 0.15524
          auc: 0.9681
          states:
            healthy->unknown: 4
            healthy->healthy: 36
            infested->infested: 36
            infested->healthy: 3
            infested->unknown: 1
          wrong: 3
          unknown: 5
          reliability:
          - bin: 0.0-0.2
            trees: 39
            mean_cm: 0.0609
            infested_fraction: 0.0769
          - bin: 0.2-0.4
            trees: 4
            mean_cm: 0.2755
            infested_fraction: 0.25
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4277
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 36
            mean_cm: 0.9935
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.00197
          log_loss: 0.02652
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0414
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.07072
          log_loss: 0.23593
          auc: 0.9271
          states:
            healthy->unknown: 4
            healthy->healthy: 8
            infested->infested: 14
            infested->healthy: 2
          wrong: 2
          unknown: 4
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.1513
            infested_fraction: 0.2
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2408
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4277
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 14
            mean_cm: 0.9862
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.06445
          log_loss: 0.24615
          auc: 0.9273
          states:
            infested->infested: 9
            healthy->healthy: 10
            infested->unknown: 1
            infested->healthy: 1
          wrong: 1
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0253
            infested_fraction: 0.0909
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3797
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00047
          log_loss: 0.0174
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0217
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9896
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.0005
          log_loss: 0.01565
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0308
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.5948
          hpa_per_m2: 1.254
          p_healthy: 0.0814
          p_infested: 0.02126
          cm: 0.2071
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.331
          p_infested: 0.02735
          cm: 0.0763
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 4.973e-157
          p_infested: 0.002306
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 65
          area_m2: 1.0948
          hpa_per_m2: 59.373
          p_healthy: 1.054e-99
          p_infested: 0.004503
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 0.8689
          p_infested: 0.0199
          cm: 0.0224
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 99
          area_m2: 2.0735
          hpa_per_m2: 47.746
          p_healthy: 1.507e-171
          p_infested: 0.003226
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 0.8549
          p_infested: 0.01269
          cm: 0.0146
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.5672
          hpa_per_m2: 1.276
          p_healthy: 0.06528
          p_infested: 0.02156
          cm: 0.2483
          state: unknown
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 19
          area_m2: 2.2127
          hpa_per_m2: 8.587
          p_healthy: 1.895e-30
          p_infested: 0.009802
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 138
          area_m2: 1.998
          hpa_per_m2: 69.068
          p_healthy: 1.473e-74
          p_infested: 0.00193
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.9397
          p_infested: 0.03793
          cm: 0.0388
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.8497
          p_infested: 0.02852
          cm: 0.0325
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.6814
          hpa_per_m2: 4.758
          p_healthy: 0.07852
          p_infested: 0.01538
          cm: 0.1638
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 15
          area_m2: 1.2595
          hpa_per_m2: 11.909
          p_healthy: 1.67e-27
          p_infested: 0.01504
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 33
          area_m2: 1.145
          hpa_per_m2: 28.821
          p_healthy: 3.559e-57
          p_infested: 0.009744
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 0.9106
          p_infested: 0.02457
          cm: 0.0263
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 0.001175
          p_infested: 0.02705
          cm: 0.9584
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.9095
          p_infested: 0.01942
          cm: 0.0209
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 167
          area_m2: 2.3556
          hpa_per_m2: 70.894
          p_healthy: 2.891e-273
          p_infested: 0.001563
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 15
          area_m2: 1.4523
          hpa_per_m2: 10.328
          p_healthy: 1.772e-09
          p_infested: 0.01386
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 23
          area_m2: 1.1858
          hpa_per_m2: 19.396
          p_healthy: 0.001217
          p_infested: 0.01244
          cm: 0.9109
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 220
          area_m2: 0.9816
          hpa_per_m2: 224.116
          p_healthy: 7.584e-100
          p_infested: 9.3e-05
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 0.8905
          p_infested: 0.01717
          cm: 0.0189
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.9306
          p_infested: 0.02421
          cm: 0.0254
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9358
          p_infested: 0.02573
          cm: 0.0268
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 103
          area_m2: 2.657
          hpa_per_m2: 38.766
          p_healthy: 3.73e-14
          p_infested: 0.003205
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 0.8812
          p_infested: 0.01566
          cm: 0.0175
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 91
          area_m2: 1.6118
          hpa_per_m2: 56.459
          p_healthy: 8.638e-165
          p_infested: 0.003302
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.933
          hpa_per_m2: 1.552
          p_healthy: 0.08944
          p_infested: 0.01704
          cm: 0.16
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 94
          area_m2: 1.8602
          hpa_per_m2: 50.532
          p_healthy: 4.778e-09
          p_infested: 0.00334
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 2.1642
          hpa_per_m2: 8.317
          p_healthy: 0.0426
          p_infested: 0.01013
          cm: 0.1922
          state: healthy
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 9.528e-07
          p_infested: 0.02014
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.8678
          p_infested: 0.02358
          cm: 0.0265
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 31
          area_m2: 3.3976
          hpa_per_m2: 9.124
          p_healthy: 8.582e-46
          p_infested: 0.006269
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 354
          area_m2: 2.2774
          hpa_per_m2: 155.439
          p_healthy: 0.0
          p_infested: 0.0002026
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 0.8933
          p_infested: 0.01662
          cm: 0.0183
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.8469
          p_infested: 0.02036
          cm: 0.0235
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9381
          p_infested: 0.02709
          cm: 0.0281
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 1.3358
          hpa_per_m2: 11.977
          p_healthy: 9.257e-05
          p_infested: 0.01416
          cm: 0.9935
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.9245
          hpa_per_m2: 1.559
          p_healthy: 0.0829
          p_infested: 0.0171
          cm: 0.171
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 69
          area_m2: 1.1399
          hpa_per_m2: 60.53
          p_healthy: 3.915e-115
          p_infested: 0.004199
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 0.02371
          p_infested: 0.01772
          cm: 0.4277
          state: unknown
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 57
          area_m2: 2.4741
          hpa_per_m2: 23.038
          p_healthy: 2.408e-19
          p_infested: 0.005376
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 0.9626
          p_infested: 0.04402
          cm: 0.0437
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 2.2529
          hpa_per_m2: 0.444
          p_healthy: 0.106
          p_infested: 0.01769
          cm: 0.143
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.3565
          p_infested: 0.04258
          cm: 0.1067
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 71
          area_m2: 1.7141
          hpa_per_m2: 41.421
          p_healthy: 7.67e-10
          p_infested: 0.004614
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 34
          area_m2: 2.4739
          hpa_per_m2: 13.744
          p_healthy: 1.945e-11
          p_infested: 0.007234
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 81
          area_m2: 2.1456
          hpa_per_m2: 37.752
          p_healthy: 1.587e-136
          p_infested: 0.004076
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.0739
          hpa_per_m2: 0.964
          p_healthy: 0.04726
          p_infested: 0.01721
          cm: 0.267
          state: unknown
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.8812
          hpa_per_m2: 5.553
          p_healthy: 0.0009362
          p_infested: 0.00867
          cm: 0.9025
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 39
          area_m2: 1.2606
          hpa_per_m2: 30.938
          p_healthy: 8.879e-72
          p_infested: 0.008345
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 155
          area_m2: 1.6469
          hpa_per_m2: 94.114
          p_healthy: 2.891e-277
          p_infested: 0.001251
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 0.9093
          p_infested: 0.0198
          cm: 0.0213
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.9536
          p_infested: 0.03465
          cm: 0.0351
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.4751
          hpa_per_m2: 6.464
          p_healthy: 0.04544
          p_infested: 0.009634
          cm: 0.1749
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 13
          area_m2: 1.723
          hpa_per_m2: 7.545
          p_healthy: 7.338e-20
          p_infested: 0.01311
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 0.9316
          p_infested: 0.03438
          cm: 0.0356
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.2738
          hpa_per_m2: 0.785
          p_healthy: 0.04597
          p_infested: 0.02814
          cm: 0.3797
          state: unknown
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.9161
          p_infested: 0.02069
          cm: 0.0221
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.8832
          p_infested: 0.02206
          cm: 0.0244
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 2.3225
          hpa_per_m2: 22.821
          p_healthy: 7.455e-18
          p_infested: 0.005762
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 171
          area_m2: 1.3258
          hpa_per_m2: 128.978
          p_healthy: 2.302e-118
          p_infested: 0.0006635
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 278
          area_m2: 1.8904
          hpa_per_m2: 147.057
          p_healthy: 0.0
          p_infested: 0.0002994
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 0.9168
          p_infested: 0.02071
          cm: 0.0221
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 382
          area_m2: 2.4564
          hpa_per_m2: 155.513
          p_healthy: 3.381e-68
          p_infested: 0.0001874
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 0.913
          p_infested: 0.02013
          cm: 0.0216
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.0425
          hpa_per_m2: 1.919
          p_healthy: 0.1323
          p_infested: 0.02973
          cm: 0.1834
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 32
          area_m2: 2.1569
          hpa_per_m2: 14.836
          p_healthy: 8.625e-53
          p_infested: 0.007983
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 0.8603
          p_infested: 0.01684
          cm: 0.0192
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 74
          area_m2: 0.8244
          hpa_per_m2: 89.757
          p_healthy: 5.012e-153
          p_infested: 0.00279
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.7746
          hpa_per_m2: 0.0
          p_healthy: 0.9006
          p_infested: 0.0179
          cm: 0.0195
          state: healthy
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.9208
          p_infested: 0.02149
          cm: 0.0228
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.9482
          p_infested: 0.03193
          cm: 0.0326
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.9264
          p_infested: 0.02562
          cm: 0.0269
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.9484
          p_infested: 0.03191
          cm: 0.0326
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 3.0653
          hpa_per_m2: 1.957
          p_healthy: 0.05533
          p_infested: 0.0104
          cm: 0.1583
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 224
          area_m2: 1.8322
          hpa_per_m2: 122.256
          p_healthy: 0.0
          p_infested: 0.0005637
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.8725
          hpa_per_m2: 3.204
          p_healthy: 0.1052
          p_infested: 0.01523
          cm: 0.1265
          state: healthy
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 14
          area_m2: 1.4226
          hpa_per_m2: 9.841
          p_healthy: 5.346e-23
          p_infested: 0.01441
          cm: 1.0
          state: infested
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
    trees:
    - campaign: train_121
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.615531
      frame_area_m2:
      - 0.875218
      - 0.926229
      - 1.08376
      - 0.730323
      frame_shadow:
      - 5.0e-05
      - 8.0e-05
      - 5.0e-05
      - 0.00011
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_01
      state: infested
      lighting: underexposed
      density_per_m2: 44.98
      images: 4
      frames: 4
      area_m2: 1.354978
      frame_area_m2:
      - 0.337855
      - 0.45853
      - 0.401189
      - 0.157405
      frame_shadow:
      - 0.00059
      - 0.00014
      - 0.00046
      - 0.0004
      holes: 16
      hpa_per_m2: 11.8083
    - campaign: train_121
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180286
      frame_area_m2:
      - 0.43348
      - 0.349608
      - 0.269141
      - 0.128058
      frame_shadow:
      - 0.00934
      - 0.00897
      - 0.01216
      - 0.00641
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_03
      state: infested
      lighting: dappled
      density_per_m2: 121.3
      images: 4
      frames: 4
      area_m2: 2.856195
      frame_area_m2:
      - 1.055347
      - 0.566838
      - 0.822382
      - 0.411627
      frame_shadow:
      - 0.00015
      - 0.00193
      - 0.00075
      - 0.00062
      holes: 93
      hpa_per_m2: 32.5608
    - campaign: train_121
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 29.44
      images: 4
      frames: 4
      area_m2: 1.698017
      frame_area_m2:
      - 0.311752
      - 0.293369
      - 0.567437
      - 0.525459
      frame_shadow:
      - 0.01552
      - 0.01375
      - 0.01134
      - 0.01488
      holes: 8
      hpa_per_m2: 4.7114
    - campaign: train_121
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 18.57
      images: 4
      frames: 4
      area_m2: 2.071273
      frame_area_m2:
      - 0.688364
      - 0.614217
      - 0.451067
      - 0.317624
      frame_shadow:
      - 0.00228
      - 0.00088
      - 0.00071
      - 0.00429
      holes: 3
      hpa_per_m2: 1.4484
    - campaign: train_121
      tree_id: tree_06
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.014948
      frame_area_m2:
      - 0.434751
      - 0.151297
      - 0.745353
      - 0.683547
      frame_shadow:
      - 7.0e-05
      - 0.00013
      - 5.0e-05
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.847672
      frame_area_m2:
      - 0.430448
      - 0.537609
      - 0.404749
      - 0.474866
      frame_shadow:
      - 0.0002
      - 0.00024
      - 0.00079
      - 0.00023
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 38.11
      images: 4
      frames: 4
      area_m2: 2.141319
      frame_area_m2:
      - 0.577734
      - 0.424097
      - 0.484268
      - 0.65522
      frame_shadow:
      - 0.00043
      - 0.00096
      - 0.002
      - 0.0008
      holes: 54
      hpa_per_m2: 25.2181
    - campaign: train_121
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.98988
      frame_area_m2:
      - 0.184106
      - 0.499
      - 0.150069
      - 0.156704
      frame_shadow:
      - 0.01957
      - 0.0333
      - 0.01412
      - 0.00776
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.845389
      frame_area_m2:
      - 0.610461
      - 0.347031
      - 0.379206
      - 0.50869
      frame_shadow:
      - 0.021
      - 0.00576
      - 0.01023
      - 0.00612
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_01
      state: infested
      lighting: overcast
      density_per_m2: 46.8
      images: 4
      frames: 4
      area_m2: 1.956724
      frame_area_m2:
      - 0.514217
      - 0.706348
      - 0.387709
      - 0.348451
      frame_shadow:
      - 0.00018
      - 1.0e-05
      - 0.00018
      - 0.00029
      holes: 25
      hpa_per_m2: 12.7765
    - campaign: train_122
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 164.92
      images: 4
      frames: 4
      area_m2: 1.121561
      frame_area_m2:
      - 0.599551
      - 0.138806
      - 0.251778
      - 0.131426
      frame_shadow:
      - 4.0e-05
      - 0.00096
      - 0.00065
      - 0.00092
      holes: 97
      hpa_per_m2: 86.4866
    - campaign: train_122
      tree_id: tree_03
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.506489
      frame_area_m2:
      - 0.510156
      - 0.945449
      - 0.637183
      - 0.413701
      frame_shadow:
      - 0.00021
      - 0.00125
      - 0.0001
      - 0.00087
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_04
      state: infested
      lighting: overcast
      density_per_m2: 71.74
      images: 4
      frames: 4
      area_m2: 1.963632
      frame_area_m2:
      - 0.707998
      - 0.354564
      - 0.232746
      - 0.668325
      frame_shadow:
      - 0.00019
      - 0.001
      - 0.00057
      - 0.00183
      holes: 63
      hpa_per_m2: 32.0834
    - campaign: train_122
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 180.23
      images: 4
      frames: 4
      area_m2: 1.771818
      frame_area_m2:
      - 0.387135
      - 0.525867
      - 0.39142
      - 0.467396
      frame_shadow:
      - 0.00072
      - 0.00181
      - 0.00071
      - 0.00011
      holes: 71
      hpa_per_m2: 40.0718
    - campaign: train_122
      tree_id: tree_06
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.766089
      frame_area_m2:
      - 0.24041
      - 1.01931
      - 0.189305
      - 0.317063
      frame_shadow:
      - 0.00466
      - 0.00089
      - 0.00225
      - 0.00047
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.734362
      frame_area_m2:
      - 0.475032
      - 0.377565
      - 0.451222
      - 0.430543
      frame_shadow:
      - 0.00014
      - 0.0002
      - 9.0e-05
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.072726
      frame_area_m2:
      - 0.886734
      - 0.982011
      - 1.01943
      - 0.18455
      frame_shadow:
      - 0.00117
      - 0.00211
      - 0.00175
      - 0.00148
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 119.57
      images: 4
      frames: 4
      area_m2: 1.896277
      frame_area_m2:
      - 0.633214
      - 0.193473
      - 0.546323
      - 0.523267
      frame_shadow:
      - 0.00534
      - 0.01246
      - 0.01716
      - 0.02025
      holes: 145
      hpa_per_m2: 76.4656
    - campaign: train_123
      tree_id: tree_00
      state: infested
      lighting: overcast
      density_per_m2: 23.71
      images: 4
      frames: 4
      area_m2: 2.30531
      frame_area_m2:
      - 0.426309
      - 0.831101
      - 0.564425
      - 0.483474
      frame_shadow:
      - 0.00031
      - 7.0e-05
      - 0.00076
      - 0.00022
      holes: 67
      hpa_per_m2: 29.0633
    - campaign: train_123
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.574485
      frame_area_m2:
      - 0.304948
      - 0.430432
      - 0.654822
      - 0.184284
      frame_shadow:
      - 0.00264
      - 0.00332
      - 0.00048
      - 0.00071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 17.97
      images: 4
      frames: 4
      area_m2: 3.63885
      frame_area_m2:
      - 0.836499
      - 0.884872
      - 1.114236
      - 0.803243
      frame_shadow:
      - 0.00055
      - 0.0001
      - 3.0e-05
      - 6.0e-05
      holes: 11
      hpa_per_m2: 3.0229
    - campaign: train_123
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.159614
      frame_area_m2:
      - 0.693326
      - 0.229671
      - 0.352966
      - 0.88365
      frame_shadow:
      - 0.01055
      - 0.01774
      - 0.0076
      - 0.01457
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_04
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.423211
      frame_area_m2:
      - 0.30299
      - 0.52574
      - 0.381045
      - 0.213436
      frame_shadow:
      - 9.0e-05
      - 6.0e-05
      - 7.0e-05
      - 0.00041
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 66.27
      images: 4
      frames: 4
      area_m2: 1.575875
      frame_area_m2:
      - 0.647055
      - 0.198843
      - 0.201011
      - 0.528966
      frame_shadow:
      - 0.00023
      - 0.00227
      - 0.00191
      - 0.00101
      holes: 42
      hpa_per_m2: 26.6519
    - campaign: train_123
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 198.43
      images: 4
      frames: 4
      area_m2: 2.226787
      frame_area_m2:
      - 0.674155
      - 0.212939
      - 0.719159
      - 0.620535
      frame_shadow:
      - 0.0147
      - 0.01549
      - 0.00688
      - 0.01427
      holes: 206
      hpa_per_m2: 92.51
    - campaign: train_123
      tree_id: tree_07
      state: infested
      lighting: overcast
      density_per_m2: 72.99
      images: 4
      frames: 4
      area_m2: 1.637653
      frame_area_m2:
      - 0.463739
      - 0.339381
      - 0.513233
      - 0.3213
      frame_shadow:
      - 0.00205
      - 0.00018
      - 0.00014
      - 0.00036
      holes: 54
      hpa_per_m2: 32.974
    - campaign: train_123
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 4.143842
      frame_area_m2:
      - 1.163254
      - 0.824176
      - 0.972064
      - 1.184348
      frame_shadow:
      - 0.01346
      - 0.01519
      - 0.00022
      - 0.00265
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.087491
      frame_area_m2:
      - 0.722951
      - 0.77974
      - 0.799534
      - 0.785266
      frame_shadow:
      - 0.01028
      - 0.01969
      - 0.00023
      - 0.00542
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_00
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.987514
      frame_area_m2:
      - 0.937986
      - 0.565226
      - 1.04648
      - 0.437822
      frame_shadow:
      - 0.00013
      - 0.00032
      - 9.0e-05
      - 0.00026
      holes: 1
      hpa_per_m2: 0.3347
    - campaign: train_124
      tree_id: tree_01
      state: infested
      lighting: dappled
      density_per_m2: 132.93
      images: 4
      frames: 4
      area_m2: 1.395068
      frame_area_m2:
      - 0.429843
      - 0.311684
      - 0.235705
      - 0.417837
      frame_shadow:
      - 0.00217
      - 0.00232
      - 0.0003
      - 0.00084
      holes: 111
      hpa_per_m2: 79.566
    - campaign: train_124
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.922557
      frame_area_m2:
      - 0.832492
      - 0.593488
      - 0.631252
      - 0.865325
      frame_shadow:
      - 0.01481
      - 0.0114
      - 0.01738
      - 0.01043
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 19.28
      images: 4
      frames: 4
      area_m2: 1.339688
      frame_area_m2:
      - 0.134914
      - 0.469856
      - 0.360302
      - 0.374617
      frame_shadow:
      - 5.0e-05
      - 0.0
      - 1.0e-05
      - 3.0e-05
      holes: 5
      hpa_per_m2: 3.7322
    - campaign: train_124
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 386.56
      images: 4
      frames: 4
      area_m2: 0.98033
      frame_area_m2:
      - 0.140722
      - 0.23249
      - 0.199191
      - 0.407927
      frame_shadow:
      - 0.00731
      - 0.00664
      - 0.01674
      - 0.01087
      holes: 121
      hpa_per_m2: 123.4278
    - campaign: train_124
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 15.22
      images: 4
      frames: 4
      area_m2: 1.648627
      frame_area_m2:
      - 0.599973
      - 0.370009
      - 0.223991
      - 0.454655
      frame_shadow:
      - 0.01634
      - 0.01131
      - 0.01779
      - 0.01195
      holes: 2
      hpa_per_m2: 1.2131
    - campaign: train_124
      tree_id: tree_06
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.402168
      frame_area_m2:
      - 0.299116
      - 0.419091
      - 0.547442
      - 0.136519
      frame_shadow:
      - 0.00013
      - 3.0e-05
      - 0.00012
      - 0.00015
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.37072
      frame_area_m2:
      - 0.162618
      - 0.750264
      - 0.755751
      - 0.702088
      frame_shadow:
      - 0.0003
      - 0.0003
      - 7.0e-05
      - 0.00067
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_08
      state: infested
      lighting: overcast
      density_per_m2: 119.4
      images: 4
      frames: 4
      area_m2: 2.638513
      frame_area_m2:
      - 0.451578
      - 0.504048
      - 0.688078
      - 0.994809
      frame_shadow:
      - 0.00029
      - 0.00038
      - 0.00053
      - 0.00017
      holes: 153
      hpa_per_m2: 57.9872
    - campaign: train_124
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.667314
      frame_area_m2:
      - 0.481393
      - 0.477759
      - 0.243246
      - 0.464916
      frame_shadow:
      - 0.00736
      - 0.02283
      - 0.01892
      - 7.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.318517
      frame_area_m2:
      - 0.848525
      - 0.16604
      - 0.676155
      - 0.627796
      frame_shadow:
      - 0.00999
      - 0.01167
      - 0.00855
      - 0.00883
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.915033
      frame_area_m2:
      - 0.128466
      - 0.208038
      - 0.314279
      - 0.26425
      frame_shadow:
      - 6.0e-05
      - 0.00018
      - 0.00013
      - 0.00025
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 70.88
      images: 4
      frames: 4
      area_m2: 1.054996
      frame_area_m2:
      - 0.51122
      - 0.114157
      - 0.118397
      - 0.311221
      frame_shadow:
      - 0.01242
      - 0.01224
      - 0.01835
      - 0.01962
      holes: 41
      hpa_per_m2: 38.8627
    - campaign: train_125
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.76422
      frame_area_m2:
      - 0.673165
      - 0.215844
      - 0.541903
      - 0.333308
      frame_shadow:
      - 0.00101
      - 0.00064
      - 0.00074
      - 0.00073
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 175.57
      images: 4
      frames: 4
      area_m2: 1.703554
      frame_area_m2:
      - 0.372825
      - 0.322878
      - 0.42576
      - 0.582092
      frame_shadow:
      - 0.0005
      - 0.00029
      - 0.00055
      - 0.00017
      holes: 10
      hpa_per_m2: 5.8701
    - campaign: train_125
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 319.65
      images: 4
      frames: 4
      area_m2: 1.025883
      frame_area_m2:
      - 0.44977
      - 0.161766
      - 0.272909
      - 0.141437
      frame_shadow:
      - 0.00721
      - 0.00171
      - 0.00185
      - 0.00179
      holes: 135
      hpa_per_m2: 131.594
    - campaign: train_125
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 29.37
      images: 4
      frames: 4
      area_m2: 1.858779
      frame_area_m2:
      - 0.598359
      - 0.180259
      - 0.403127
      - 0.677034
      frame_shadow:
      - 0.00444
      - 0.00177
      - 0.00302
      - 0.00046
      holes: 72
      hpa_per_m2: 38.7351
    - campaign: train_125
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.784336
      frame_area_m2:
      - 0.559538
      - 0.142891
      - 0.473796
      - 0.608111
      frame_shadow:
      - 4.0e-05
      - 0.0002
      - 0.0
      - 0.00042
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180701
      frame_area_m2:
      - 0.153609
      - 0.129504
      - 0.524467
      - 0.373122
      frame_shadow:
      - 0.00128
      - 0.00362
      - 0.00187
      - 0.001
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_09
      state: infested
      lighting: overcast
      density_per_m2: 22.68
      images: 4
      frames: 4
      area_m2: 2.711435
      frame_area_m2:
      - 0.485107
      - 0.536811
      - 0.877846
      - 0.811672
      frame_shadow:
      - 0.0004
      - 0.00038
      - 0.00016
      - 0.00017
      holes: 53
      hpa_per_m2: 19.5468
    - campaign: train_126
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.724742
      frame_area_m2:
      - 0.437655
      - 0.68583
      - 0.36453
      - 0.236728
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 0.00059
      - 0.00057
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.828996
      frame_area_m2:
      - 0.560527
      - 0.238212
      - 0.37574
      - 0.654516
      frame_shadow:
      - 0.01667
      - 0.01063
      - 0.01764
      - 0.01464
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.564441
      frame_area_m2:
      - 0.902733
      - 1.056872
      - 1.029978
      - 0.574857
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 6.0e-05
      - 0.00012
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.255215
      frame_area_m2:
      - 0.372497
      - 0.227511
      - 0.427213
      - 0.227994
      frame_shadow:
      - 0.01118
      - 0.00023
      - 0.00187
      - 0.00013
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 27.69
      images: 4
      frames: 4
      area_m2: 1.98474
      frame_area_m2:
      - 0.285858
      - 0.592307
      - 0.540838
      - 0.565737
      frame_shadow:
      - 0.02
      - 0.01358
      - 0.01676
      - 0.01666
      holes: 30
      hpa_per_m2: 15.1153
    - campaign: train_126
      tree_id: tree_05
      state: infested
      lighting: overcast
      density_per_m2: 112.68
      images: 4
      frames: 4
      area_m2: 2.186859
      frame_area_m2:
      - 0.400278
      - 0.364977
      - 0.309865
      - 1.111739
      frame_shadow:
      - 0.00031
      - 0.00044
      - 0.00064
      - 0.0002
      holes: 164
      hpa_per_m2: 74.9934
    - campaign: train_126
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 102.45
      images: 4
      frames: 4
      area_m2: 2.639501
      frame_area_m2:
      - 0.371088
      - 0.940683
      - 0.410961
      - 0.916768
      frame_shadow:
      - 0.00023
      - 6.0e-05
      - 0.00069
      - 0.00065
      holes: 59
      hpa_per_m2: 22.3527
    - campaign: train_126
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.5883
      frame_area_m2:
      - 0.341966
      - 0.258814
      - 0.339465
      - 0.648056
      frame_shadow:
      - 0.0001
      - 0.00015
      - 0.00017
      - 5.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 25.38
      images: 4
      frames: 4
      area_m2: 1.664583
      frame_area_m2:
      - 0.460085
      - 0.354821
      - 0.51954
      - 0.330138
      frame_shadow:
      - 0.00083
      - 0.00026
      - 0.00118
      - 0.00053
      holes: 67
      hpa_per_m2: 40.2503
    - campaign: train_126
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 46.95
      images: 4
      frames: 4
      area_m2: 2.179153
      frame_area_m2:
      - 0.720993
      - 0.674854
      - 0.23805
      - 0.545255
      frame_shadow:
      - 0.00117
      - 0.00065
      - 0.00044
      - 0.00012
      holes: 22
      hpa_per_m2: 10.0957
    - campaign: train_127
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 76.81
      images: 4
      frames: 4
      area_m2: 1.649744
      frame_area_m2:
      - 0.542392
      - 0.552599
      - 0.185183
      - 0.36957
      frame_shadow:
      - 0.00161
      - 0.00072
      - 0.00205
      - 0.00207
      holes: 64
      hpa_per_m2: 38.7939
    - campaign: train_127
      tree_id: tree_01
      state: infested
      lighting: overexposed
      density_per_m2: 348.06
      images: 4
      frames: 4
      area_m2: 1.960352
      frame_area_m2:
      - 0.677138
      - 0.516428
      - 0.581203
      - 0.185583
      frame_shadow:
      - 0.00023
      - 0.00032
      - 0.00055
      - 0.0005
      holes: 190
      hpa_per_m2: 96.9214
    - campaign: train_127
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.685638
      frame_area_m2:
      - 0.807113
      - 0.859957
      - 0.210918
      - 0.807651
      frame_shadow:
      - 2.0e-05
      - 0.0002
      - 0.00016
      - 2.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.627621
      frame_area_m2:
      - 0.4091
      - 0.500138
      - 0.278123
      - 0.440261
      frame_shadow:
      - 0.00076
      - 0.00156
      - 0.00272
      - 0.00199
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 81.4
      images: 4
      frames: 4
      area_m2: 2.305717
      frame_area_m2:
      - 0.204493
      - 0.635675
      - 0.689929
      - 0.775619
      frame_shadow:
      - 0.00091
      - 0.00059
      - 0.00424
      - 0.00278
      holes: 11
      hpa_per_m2: 4.7708
    - campaign: train_127
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 19.75
      images: 4
      frames: 4
      area_m2: 3.595633
      frame_area_m2:
      - 0.813721
      - 0.633032
      - 1.136076
      - 1.012803
      frame_shadow:
      - 0.01368
      - 0.00895
      - 0.01643
      - 0.01495
      holes: 3
      hpa_per_m2: 0.8343
    - campaign: train_127
      tree_id: tree_06
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.338518
      frame_area_m2:
      - 0.491866
      - 0.589027
      - 0.753756
      - 0.503868
      frame_shadow:
      - 0.00568
      - 0.00932
      - 0.01804
      - 0.01484
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_07
      state: infested
      lighting: overexposed
      density_per_m2: 318.29
      images: 4
      frames: 4
      area_m2: 2.200888
      frame_area_m2:
      - 0.510684
      - 0.301717
      - 0.676367
      - 0.71212
      frame_shadow:
      - 0.00075
      - 0.00102
      - 0.00016
      - 0.00027
      holes: 241
      hpa_per_m2: 109.5013
    - campaign: train_127
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.385608
      frame_area_m2:
      - 0.322266
      - 0.364959
      - 0.494615
      - 0.203767
      frame_shadow:
      - 0.01215
      - 0.00745
      - 0.01214
      - 0.01324
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_09
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.663252
      frame_area_m2:
      - 0.479131
      - 0.546513
      - 0.252574
      - 0.385034
      frame_shadow:
      - 0.00018
      - 0.00028
      - 0.00067
      - 0.00058
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.849954
      frame_area_m2:
      - 0.971723
      - 0.942507
      - 0.92803
      - 1.007693
      frame_shadow:
      - 0.00673
      - 0.02397
      - 0.00729
      - 0.02518
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.179681
      frame_area_m2:
      - 0.502201
      - 0.365698
      - 0.434696
      - 0.877087
      frame_shadow:
      - 0.00316
      - 0.00071
      - 0.00301
      - 0.0027
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.77472
      frame_area_m2:
      - 0.441435
      - 0.604385
      - 1.069118
      - 0.659781
      frame_shadow:
      - 0.0083
      - 0.00513
      - 6.0e-05
      - 0.00967
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 19.62
      images: 4
      frames: 4
      area_m2: 1.211393
      frame_area_m2:
      - 0.209118
      - 0.173148
      - 0.529872
      - 0.299255
      frame_shadow:
      - 0.00801
      - 0.00868
      - 0.00565
      - 0.01529
      holes: 2
      hpa_per_m2: 1.651
    - campaign: train_128
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 45.38
      images: 4
      frames: 4
      area_m2: 0.974446
      frame_area_m2:
      - 0.202202
      - 0.252355
      - 0.355912
      - 0.163978
      frame_shadow:
      - 0.01827
      - 0.01904
      - 0.0097
      - 0.00644
      holes: 23
      hpa_per_m2: 23.6032
    - campaign: train_128
      tree_id: tree_05
      state: infested
      lighting: overexposed
      density_per_m2: 28.12
      images: 4
      frames: 4
      area_m2: 1.543128
      frame_area_m2:
      - 0.582861
      - 0.460776
      - 0.202244
      - 0.297246
      frame_shadow:
      - 0.0001
      - 0.00021
      - 0.00055
      - 0.00065
      holes: 23
      hpa_per_m2: 14.9048
    - campaign: train_128
      tree_id: tree_06
      state: infested
      lighting: overexposed
      density_per_m2: 21.59
      images: 4
      frames: 4
      area_m2: 1.526962
      frame_area_m2:
      - 0.37268
      - 0.643077
      - 0.166839
      - 0.344365
      frame_shadow:
      - 0.00011
      - 9.0e-05
      - 0.00021
      - 0.00014
      holes: 14
      hpa_per_m2: 9.1685
    - campaign: train_128
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.005811
      frame_area_m2:
      - 0.661061
      - 0.520164
      - 0.948478
      - 0.876108
      frame_shadow:
      - 0.01893
      - 0.00757
      - 0.00755
      - 0.01071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.015344
      frame_area_m2:
      - 0.239536
      - 0.316913
      - 0.21533
      - 0.243566
      frame_shadow:
      - 0.00867
      - 0.01691
      - 0.01234
      - 0.01425
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 328.87
      images: 4
      frames: 4
      area_m2: 3.165692
      frame_area_m2:
      - 0.78317
      - 1.040914
      - 0.874193
      - 0.467415
      frame_shadow:
      - 0.02424
      - 0.00013
      - 0.00781
      - 0.0131
      holes: 183
      hpa_per_m2: 57.8073
    - campaign: train_129
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.298218
      frame_area_m2:
      - 0.632206
      - 0.978623
      - 0.333002
      - 0.354387
      frame_shadow:
      - 0.00026
      - 0.00041
      - 0.00017
      - 0.0003
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.38733
      frame_area_m2:
      - 0.672623
      - 0.710776
      - 0.482212
      - 0.521719
      frame_shadow:
      - 1.0e-05
      - 1.0e-05
      - 0.0
      - 0.0
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 353.14
      images: 4
      frames: 4
      area_m2: 1.366467
      frame_area_m2:
      - 0.39325
      - 0.408858
      - 0.213389
      - 0.350969
      frame_shadow:
      - 0.00115
      - 0.00069
      - 0.00122
      - 0.00086
      holes: 200
      hpa_per_m2: 146.3628
    - campaign: train_129
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 31.61
      images: 4
      frames: 4
      area_m2: 0.995237
      frame_area_m2:
      - 0.217451
      - 0.292949
      - 0.296293
      - 0.188544
      frame_shadow:
      - 0.00028
      - 0.00033
      - 0.00043
      - 0.00071
      holes: 84
      hpa_per_m2: 84.402
    - campaign: train_129
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 50.57
      images: 4
      frames: 4
      area_m2: 1.732862
      frame_area_m2:
      - 0.527999
      - 0.282867
      - 0.634199
      - 0.287796
      frame_shadow:
      - 0.00722
      - 0.00955
      - 0.02183
      - 0.01335
      holes: 23
      hpa_per_m2: 13.2728
    - campaign: train_129
      tree_id: tree_05
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.292265
      frame_area_m2:
      - 0.413313
      - 0.426102
      - 0.213936
      - 0.238915
      frame_shadow:
      - 0.00084
      - 0.00081
      - 0.00096
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 22.69
      images: 4
      frames: 4
      area_m2: 2.994617
      frame_area_m2:
      - 0.639677
      - 0.729585
      - 0.927296
      - 0.69806
      frame_shadow:
      - 0.00017
      - 0.00018
      - 0.00092
      - 0.00012
      holes: 26
      hpa_per_m2: 8.6822
    - campaign: train_129
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.673863
      frame_area_m2:
      - 0.374605
      - 0.959595
      - 1.000509
      - 0.339154
      frame_shadow:
      - 0.01718
      - 0.00285
      - 0.01361
      - 0.01308
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.623257
      frame_area_m2:
      - 0.213809
      - 0.55305
      - 0.372434
      - 0.483964
      frame_shadow:
      - 0.00048
      - 0.00104
      - 0.00265
      - 0.00229
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_09
      state: infested
      lighting: underexposed
      density_per_m2: 277.95
      images: 4
      frames: 4
      area_m2: 1.72397
      frame_area_m2:
      - 0.170755
      - 0.46933
      - 0.6012
      - 0.482685
      frame_shadow:
      - 0.00125
      - 0.00046
      - 0.00367
      - 0.00046
      holes: 117
      hpa_per_m2: 67.8666
    - campaign: train_130
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 53.94
      images: 4
      frames: 4
      area_m2: 1.148193
      frame_area_m2:
      - 0.223179
      - 0.485982
      - 0.201687
      - 0.237345
      frame_shadow:
      - 0.00488
      - 0.00022
      - 0.00631
      - 0.0044
      holes: 76
      hpa_per_m2: 66.191
    - campaign: train_130
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.251927
      frame_area_m2:
      - 0.247366
      - 0.111392
      - 0.419494
      - 0.473674
      frame_shadow:
      - 0.00521
      - 0.00666
      - 0.02442
      - 0.00254
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.648328
      frame_area_m2:
      - 0.405042
      - 0.215711
      - 0.973924
      - 1.053651
      frame_shadow:
      - 0.01266
      - 0.01845
      - 0.00858
      - 0.00722
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 15.86
      images: 4
      frames: 4
      area_m2: 1.999873
      frame_area_m2:
      - 0.248065
      - 0.27201
      - 0.774444
      - 0.705353
      frame_shadow:
      - 0.00025
      - 0.00032
      - 0.00015
      - 0.00015
      holes: 12
      hpa_per_m2: 6.0004
    - campaign: train_130
      tree_id: tree_04
      state: infested
      lighting: dappled
      density_per_m2: 213.5
      images: 4
      frames: 4
      area_m2: 3.477027
      frame_area_m2:
      - 0.692798
      - 1.210245
      - 0.564197
      - 1.009787
      frame_shadow:
      - 0.00208
      - 0.00034
      - 0.00059
      - 0.00142
      holes: 455
      hpa_per_m2: 130.8589
    - campaign: train_130
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 126.81
      images: 4
      frames: 4
      area_m2: 1.821312
      frame_area_m2:
      - 0.463164
      - 0.354321
      - 0.438314
      - 0.565513
      frame_shadow:
      - 0.01392
      - 0.01042
      - 0.00982
      - 0.00591
      holes: 96
      hpa_per_m2: 52.7093
    - campaign: train_130
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 98.82
      images: 4
      frames: 4
      area_m2: 2.328984
      frame_area_m2:
      - 0.217513
      - 0.644366
      - 0.892314
      - 0.574791
      frame_shadow:
      - 0.00196
      - 0.00311
      - 0.00425
      - 0.00167
      holes: 91
      hpa_per_m2: 39.0728
    - campaign: train_130
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.312153
      frame_area_m2:
      - 0.188075
      - 0.495549
      - 0.281608
      - 0.346921
      frame_shadow:
      - 0.01061
      - 0.01498
      - 0.01396
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_08
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.21936
      frame_area_m2:
      - 0.219314
      - 0.285528
      - 0.495575
      - 0.218943
      frame_shadow:
      - 0.00146
      - 0.00011
      - 1.0e-05
      - 0.00016
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.479728
      frame_area_m2:
      - 0.469698
      - 0.759544
      - 0.435598
      - 0.814888
      frame_shadow:
      - 0.00019
      - 4.0e-05
      - 7.0e-05
      - 0.00032
      holes: 0
      hpa_per_m2: 0.0
    evaluation:
      folded-normal:
        all:
          trees: 80
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 40
            infested->infested: 40
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 40
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 40
            mean_cm: 1.0
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 12
            infested->infested: 16
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 12
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 11
            healthy->healthy: 10
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 11
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 1.981e-49
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 0.0
          p_infested: 0.004158
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 80
          area_m2: 1.0948
          hpa_per_m2: 73.075
          p_healthy: 0.0
          p_infested: 0.006307
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 104
          area_m2: 2.0735
          hpa_per_m2: 50.157
          p_healthy: 0.0
          p_infested: 0.009603
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 33
          area_m2: 2.2127
          hpa_per_m2: 14.914
          p_healthy: 0.0
          p_infested: 0.01345
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 166
          area_m2: 1.998
          hpa_per_m2: 83.082
          p_healthy: 0.0
          p_infested: 0.004995
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.6814
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 22
          area_m2: 1.2595
          hpa_per_m2: 17.467
          p_healthy: 0.0
          p_infested: 0.01329
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 38
          area_m2: 1.145
          hpa_per_m2: 33.188
          p_healthy: 0.0
          p_infested: 0.01184
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 1.99e-250
          p_infested: 0.01386
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 198
          area_m2: 2.3556
          hpa_per_m2: 84.053
          p_healthy: 0.0
          p_infested: 0.004875
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 1.4523
          hpa_per_m2: 12.394
          p_healthy: 0.0
          p_infested: 0.01358
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 24
          area_m2: 1.1858
          hpa_per_m2: 20.239
          p_healthy: 0.0
          p_infested: 0.0131
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 233
          area_m2: 0.9816
          hpa_per_m2: 237.359
          p_healthy: 0.0
          p_infested: 2.96e-06
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 76
          area_m2: 2.657
          hpa_per_m2: 28.604
          p_healthy: 0.0
          p_infested: 0.01234
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 133
          area_m2: 1.6118
          hpa_per_m2: 82.517
          p_healthy: 0.0
          p_infested: 0.005065
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.933
          hpa_per_m2: 0.517
          p_healthy: 9.112e-23
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 96
          area_m2: 1.8602
          hpa_per_m2: 51.608
          p_healthy: 0.0
          p_infested: 0.009395
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 19
          area_m2: 2.1642
          hpa_per_m2: 8.779
          p_healthy: 0.0
          p_infested: 0.01373
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 0.0
          p_infested: 0.01385
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 35
          area_m2: 3.3976
          hpa_per_m2: 10.302
          p_healthy: 0.0
          p_infested: 0.01368
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 514
          area_m2: 2.2774
          hpa_per_m2: 225.695
          p_healthy: 0.0
          p_infested: 6.68e-06
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 1.3358
          hpa_per_m2: 11.977
          p_healthy: 0.0
          p_infested: 0.0136
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 81
          area_m2: 1.1399
          hpa_per_m2: 71.057
          p_healthy: 0.0
          p_infested: 0.006587
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 62
          area_m2: 2.4741
          hpa_per_m2: 25.059
          p_healthy: 0.0
          p_infested: 0.01269
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.2529
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 50
          area_m2: 1.7141
          hpa_per_m2: 29.17
          p_healthy: 0.0
          p_infested: 0.01228
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 33
          area_m2: 2.4739
          hpa_per_m2: 13.339
          p_healthy: 0.0
          p_infested: 0.01354
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 121
          area_m2: 2.1456
          hpa_per_m2: 56.395
          p_healthy: 0.0
          p_infested: 0.0087
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.0739
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 21
          area_m2: 2.8812
          hpa_per_m2: 7.289
          p_healthy: 0.0
          p_infested: 0.01377
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 58
          area_m2: 1.2606
          hpa_per_m2: 46.01
          p_healthy: 0.0
          p_infested: 0.01019
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 208
          area_m2: 1.6469
          hpa_per_m2: 126.294
          p_healthy: 0.0
          p_infested: 0.001289
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4751
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 20
          area_m2: 1.723
          hpa_per_m2: 11.608
          p_healthy: 0.0
          p_infested: 0.01362
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 3
          area_m2: 1.2738
          hpa_per_m2: 2.355
          p_healthy: 0.0
          p_infested: 0.01386
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 35
          area_m2: 2.3225
          hpa_per_m2: 15.07
          p_healthy: 0.0
          p_infested: 0.01344
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 181
          area_m2: 1.3258
          hpa_per_m2: 136.521
          p_healthy: 0.0
          p_infested: 0.0008609
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 246
          area_m2: 1.8904
          hpa_per_m2: 130.129
          p_healthy: 0.0
          p_infested: 0.001112
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 349
          area_m2: 2.4564
          hpa_per_m2: 142.079
          p_healthy: 0.0
          p_infested: 0.0006824
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0425
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 48
          area_m2: 2.1569
          hpa_per_m2: 22.254
          p_healthy: 0.0
          p_infested: 0.01293
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 126
          area_m2: 0.8244
          hpa_per_m2: 152.83
          p_healthy: 0.0
          p_infested: 0.0004239
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 3
          area_m2: 2.7746
          hpa_per_m2: 1.081
          p_healthy: 4.433e-101
          p_infested: 0.01386
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0653
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 268
          area_m2: 1.8322
          hpa_per_m2: 146.27
          p_healthy: 0.0
          p_infested: 0.0005691
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.8725
          hpa_per_m2: 3.738
          p_healthy: 0.0
          p_infested: 0.01384
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 7
          area_m2: 1.4226
          hpa_per_m2: 4.921
          p_healthy: 0.0
          p_infested: 0.01383
          cm: 1.0
          state: infested
      poisson-gamma:
        all:
          trees: 80
          brier: 0.01128
          log_loss: 0.03955
          auc: 1.0
          states:
            healthy->healthy: 38
            healthy->unknown: 2
            infested->infested: 40
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 38
            mean_cm: 0.0251
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.583
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7327
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 40
            mean_cm: 1.0
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.00038
          log_loss: 0.01514
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0243
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.03159
          log_loss: 0.08809
          auc: 1.0
          states:
            healthy->healthy: 10
            healthy->unknown: 2
            infested->infested: 16
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0269
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.583
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7327
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.00032
          log_loss: 0.01208
          auc: 1.0
          states:
            infested->infested: 11
            healthy->healthy: 10
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.025
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 11
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00027
          log_loss: 0.01281
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0208
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9996
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.00045
          log_loss: 0.01492
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0294
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 0.9883
          p_infested: 0.02886
          cm: 0.0284
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.00962
          p_infested: 0.02637
          cm: 0.7327
          state: unknown
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 8.698e-247
          p_infested: 0.002669
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 80
          area_m2: 1.0948
          hpa_per_m2: 73.075
          p_healthy: 7.707e-218
          p_infested: 0.003464
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 0.9822
          p_infested: 0.0206
          cm: 0.0205
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 104
          area_m2: 2.0735
          hpa_per_m2: 50.157
          p_healthy: 1.233e-255
          p_infested: 0.003048
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 0.9696
          p_infested: 0.01343
          cm: 0.0137
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.9885
          p_infested: 0.02926
          cm: 0.0288
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 33
          area_m2: 2.2127
          hpa_per_m2: 14.914
          p_healthy: 5.287e-78
          p_infested: 0.007096
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 166
          area_m2: 1.998
          hpa_per_m2: 83.082
          p_healthy: 0.0
          p_infested: 0.001533
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.9918
          p_infested: 0.0381
          cm: 0.037
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.9884
          p_infested: 0.02903
          cm: 0.0285
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.6814
          hpa_per_m2: 0.0
          p_healthy: 0.9877
          p_infested: 0.02768
          cm: 0.0273
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 22
          area_m2: 1.2595
          hpa_per_m2: 17.467
          p_healthy: 1.186e-56
          p_infested: 0.01145
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 38
          area_m2: 1.145
          hpa_per_m2: 33.188
          p_healthy: 4.694e-101
          p_infested: 0.008229
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 0.9861
          p_infested: 0.02518
          cm: 0.0249
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 4.467e-05
          p_infested: 0.02548
          cm: 0.9982
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.9816
          p_infested: 0.02012
          cm: 0.0201
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 198
          area_m2: 2.3556
          hpa_per_m2: 84.053
          p_healthy: 0.0
          p_infested: 0.001274
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 1.4523
          hpa_per_m2: 12.394
          p_healthy: 6.322e-45
          p_infested: 0.01171
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 24
          area_m2: 1.1858
          hpa_per_m2: 20.239
          p_healthy: 1.319e-62
          p_infested: 0.0112
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 233
          area_m2: 0.9816
          hpa_per_m2: 237.359
          p_healthy: 0.0
          p_infested: 0.0001384
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 0.9788
          p_infested: 0.0179
          cm: 0.018
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.9859
          p_infested: 0.02483
          cm: 0.0246
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9869
          p_infested: 0.02632
          cm: 0.026
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 76
          area_m2: 2.657
          hpa_per_m2: 28.604
          p_healthy: 1.427e-177
          p_infested: 0.004008
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 0.9763
          p_infested: 0.0164
          cm: 0.0165
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 133
          area_m2: 1.6118
          hpa_per_m2: 82.517
          p_healthy: 0.0
          p_infested: 0.001923
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.933
          hpa_per_m2: 0.517
          p_healthy: 0.01402
          p_infested: 0.0196
          cm: 0.583
          state: unknown
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 96
          area_m2: 1.8602
          hpa_per_m2: 51.608
          p_healthy: 3.707e-240
          p_infested: 0.003285
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 19
          area_m2: 2.1642
          hpa_per_m2: 8.779
          p_healthy: 3.122e-44
          p_infested: 0.009051
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 1.456e-09
          p_infested: 0.01873
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.9854
          p_infested: 0.02421
          cm: 0.024
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 35
          area_m2: 3.3976
          hpa_per_m2: 10.302
          p_healthy: 2.148e-76
          p_infested: 0.005446
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 514
          area_m2: 2.2774
          hpa_per_m2: 225.695
          p_healthy: 0.0
          p_infested: 7.399e-05
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 0.9779
          p_infested: 0.01736
          cm: 0.0174
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.9826
          p_infested: 0.02105
          cm: 0.021
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9877
          p_infested: 0.02764
          cm: 0.0272
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 1.3358
          hpa_per_m2: 11.977
          p_healthy: 2.413e-40
          p_infested: 0.01291
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 0.9859
          p_infested: 0.02488
          cm: 0.0246
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 81
          area_m2: 1.1399
          hpa_per_m2: 71.057
          p_healthy: 3.428e-219
          p_infested: 0.003476
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 0.9795
          p_infested: 0.01844
          cm: 0.0185
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 62
          area_m2: 2.4741
          hpa_per_m2: 25.059
          p_healthy: 4.151e-146
          p_infested: 0.004725
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 0.9931
          p_infested: 0.04393
          cm: 0.0424
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.2529
          hpa_per_m2: 0.0
          p_healthy: 0.9835
          p_infested: 0.02197
          cm: 0.0218
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.9929
          p_infested: 0.04255
          cm: 0.0411
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 50
          area_m2: 1.7141
          hpa_per_m2: 29.17
          p_healthy: 3.878e-125
          p_infested: 0.006106
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 33
          area_m2: 2.4739
          hpa_per_m2: 13.339
          p_healthy: 2.071e-76
          p_infested: 0.006692
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 121
          area_m2: 2.1456
          hpa_per_m2: 56.395
          p_healthy: 2.356e-296
          p_infested: 0.002557
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.0739
          hpa_per_m2: 0.0
          p_healthy: 0.9848
          p_infested: 0.02345
          cm: 0.0233
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 21
          area_m2: 2.8812
          hpa_per_m2: 7.289
          p_healthy: 1.79e-46
          p_infested: 0.007275
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 58
          area_m2: 1.2606
          hpa_per_m2: 46.01
          p_healthy: 2.127e-153
          p_infested: 0.005502
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 208
          area_m2: 1.6469
          hpa_per_m2: 126.294
          p_healthy: 0.0
          p_infested: 0.0007554
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 0.9821
          p_infested: 0.02051
          cm: 0.0205
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.9908
          p_infested: 0.03495
          cm: 0.0341
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4751
          hpa_per_m2: 0.0
          p_healthy: 0.9819
          p_infested: 0.02039
          cm: 0.0203
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 20
          area_m2: 1.723
          hpa_per_m2: 11.608
          p_healthy: 1.269e-48
          p_infested: 0.01017
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 0.9907
          p_infested: 0.03469
          cm: 0.0338
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 3
          area_m2: 1.2738
          hpa_per_m2: 2.355
          p_healthy: 2.289e-07
          p_infested: 0.02206
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.983
          p_infested: 0.02138
          cm: 0.0213
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.9842
          p_infested: 0.02272
          cm: 0.0226
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 35
          area_m2: 2.3225
          hpa_per_m2: 15.07
          p_healthy: 3.774e-82
          p_infested: 0.006729
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 181
          area_m2: 1.3258
          hpa_per_m2: 136.521
          p_healthy: 0.0
          p_infested: 0.0007624
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 246
          area_m2: 1.8904
          hpa_per_m2: 130.129
          p_healthy: 0.0
          p_infested: 0.000608
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 0.983
          p_infested: 0.0214
          cm: 0.0213
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 349
          area_m2: 2.4564
          hpa_per_m2: 142.079
          p_healthy: 0.0
          p_infested: 0.0003663
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 0.9824
          p_infested: 0.02083
          cm: 0.0208
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0425
          hpa_per_m2: 0.0
          p_healthy: 0.9923
          p_infested: 0.04032
          cm: 0.039
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 48
          area_m2: 2.1569
          hpa_per_m2: 22.254
          p_healthy: 3.106e-115
          p_infested: 0.005848
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 0.9783
          p_infested: 0.01757
          cm: 0.0176
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 126
          area_m2: 0.8244
          hpa_per_m2: 152.83
          p_healthy: 0.0
          p_infested: 0.0008857
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 3
          area_m2: 2.7746
          hpa_per_m2: 1.081
          p_healthy: 2.324e-06
          p_infested: 0.01221
          cm: 0.9998
          state: infested
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.9837
          p_infested: 0.02217
          cm: 0.022
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.9899
          p_infested: 0.03233
          cm: 0.0316
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.9868
          p_infested: 0.02621
          cm: 0.0259
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.9899
          p_infested: 0.03231
          cm: 0.0316
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0653
          hpa_per_m2: 0.0
          p_healthy: 0.9777
          p_infested: 0.01721
          cm: 0.0173
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 268
          area_m2: 1.8322
          hpa_per_m2: 146.27
          p_healthy: 0.0
          p_infested: 0.0004517
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 7
          area_m2: 1.8725
          hpa_per_m2: 3.738
          p_healthy: 3.923e-16
          p_infested: 0.01356
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 7
          area_m2: 1.4226
          hpa_per_m2: 4.921
          p_healthy: 5.777e-17
          p_infested: 0.01647
          cm: 1.0
          state: infested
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
    trees:
    - campaign: train_121
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.615531
      frame_area_m2:
      - 0.875218
      - 0.926229
      - 1.08376
      - 0.730323
      frame_shadow:
      - 5.0e-05
      - 8.0e-05
      - 5.0e-05
      - 0.00011
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_01
      state: infested
      lighting: underexposed
      density_per_m2: 44.98
      images: 4
      frames: 4
      area_m2: 1.354978
      frame_area_m2:
      - 0.337855
      - 0.45853
      - 0.401189
      - 0.157405
      frame_shadow:
      - 0.00059
      - 0.00014
      - 0.00046
      - 0.0004
      holes: 16
      hpa_per_m2: 11.8083
    - campaign: train_121
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180286
      frame_area_m2:
      - 0.43348
      - 0.349608
      - 0.269141
      - 0.128058
      frame_shadow:
      - 0.00934
      - 0.00897
      - 0.01216
      - 0.00641
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_03
      state: infested
      lighting: dappled
      density_per_m2: 121.3
      images: 4
      frames: 4
      area_m2: 2.856195
      frame_area_m2:
      - 1.055347
      - 0.566838
      - 0.822382
      - 0.411627
      frame_shadow:
      - 0.00015
      - 0.00193
      - 0.00075
      - 0.00062
      holes: 76
      hpa_per_m2: 26.6088
    - campaign: train_121
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 29.44
      images: 4
      frames: 4
      area_m2: 1.698017
      frame_area_m2:
      - 0.311752
      - 0.293369
      - 0.567437
      - 0.525459
      frame_shadow:
      - 0.01552
      - 0.01375
      - 0.01134
      - 0.01488
      holes: 7
      hpa_per_m2: 4.1225
    - campaign: train_121
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 18.57
      images: 4
      frames: 4
      area_m2: 2.071273
      frame_area_m2:
      - 0.688364
      - 0.614217
      - 0.451067
      - 0.317624
      frame_shadow:
      - 0.00228
      - 0.00088
      - 0.00071
      - 0.00429
      holes: 4
      hpa_per_m2: 1.9312
    - campaign: train_121
      tree_id: tree_06
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.014948
      frame_area_m2:
      - 0.434751
      - 0.151297
      - 0.745353
      - 0.683547
      frame_shadow:
      - 7.0e-05
      - 0.00013
      - 5.0e-05
      - 3.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.847672
      frame_area_m2:
      - 0.430448
      - 0.537609
      - 0.404749
      - 0.474866
      frame_shadow:
      - 0.0002
      - 0.00024
      - 0.00079
      - 0.00023
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_121
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 38.11
      images: 4
      frames: 4
      area_m2: 2.141319
      frame_area_m2:
      - 0.577734
      - 0.424097
      - 0.484268
      - 0.65522
      frame_shadow:
      - 0.00043
      - 0.00096
      - 0.002
      - 0.0008
      holes: 40
      hpa_per_m2: 18.6801
    - campaign: train_121
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.98988
      frame_area_m2:
      - 0.184106
      - 0.499
      - 0.150069
      - 0.156704
      frame_shadow:
      - 0.01957
      - 0.0333
      - 0.01412
      - 0.00776
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.845389
      frame_area_m2:
      - 0.610461
      - 0.347031
      - 0.379206
      - 0.50869
      frame_shadow:
      - 0.021
      - 0.00576
      - 0.01023
      - 0.00612
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_01
      state: infested
      lighting: overcast
      density_per_m2: 46.8
      images: 4
      frames: 4
      area_m2: 1.956724
      frame_area_m2:
      - 0.514217
      - 0.706348
      - 0.387709
      - 0.348451
      frame_shadow:
      - 0.00018
      - 1.0e-05
      - 0.00018
      - 0.00029
      holes: 24
      hpa_per_m2: 12.2654
    - campaign: train_122
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 164.92
      images: 4
      frames: 4
      area_m2: 1.121561
      frame_area_m2:
      - 0.599551
      - 0.138806
      - 0.251778
      - 0.131426
      frame_shadow:
      - 4.0e-05
      - 0.00096
      - 0.00065
      - 0.00092
      holes: 87
      hpa_per_m2: 77.5705
    - campaign: train_122
      tree_id: tree_03
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.506489
      frame_area_m2:
      - 0.510156
      - 0.945449
      - 0.637183
      - 0.413701
      frame_shadow:
      - 0.00021
      - 0.00125
      - 0.0001
      - 0.00087
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_04
      state: infested
      lighting: overcast
      density_per_m2: 71.74
      images: 4
      frames: 4
      area_m2: 1.963632
      frame_area_m2:
      - 0.707998
      - 0.354564
      - 0.232746
      - 0.668325
      frame_shadow:
      - 0.00019
      - 0.001
      - 0.00057
      - 0.00183
      holes: 56
      hpa_per_m2: 28.5186
    - campaign: train_122
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 180.23
      images: 4
      frames: 4
      area_m2: 1.771818
      frame_area_m2:
      - 0.387135
      - 0.525867
      - 0.39142
      - 0.467396
      frame_shadow:
      - 0.00072
      - 0.00181
      - 0.00071
      - 0.00011
      holes: 61
      hpa_per_m2: 34.4279
    - campaign: train_122
      tree_id: tree_06
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.766089
      frame_area_m2:
      - 0.24041
      - 1.01931
      - 0.189305
      - 0.317063
      frame_shadow:
      - 0.00466
      - 0.00089
      - 0.00225
      - 0.00047
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.734362
      frame_area_m2:
      - 0.475032
      - 0.377565
      - 0.451222
      - 0.430543
      frame_shadow:
      - 0.00014
      - 0.0002
      - 9.0e-05
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.072726
      frame_area_m2:
      - 0.886734
      - 0.982011
      - 1.01943
      - 0.18455
      frame_shadow:
      - 0.00117
      - 0.00211
      - 0.00175
      - 0.00148
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_122
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 119.57
      images: 4
      frames: 4
      area_m2: 1.896277
      frame_area_m2:
      - 0.633214
      - 0.193473
      - 0.546323
      - 0.523267
      frame_shadow:
      - 0.00534
      - 0.01246
      - 0.01716
      - 0.02025
      holes: 126
      hpa_per_m2: 66.446
    - campaign: train_123
      tree_id: tree_00
      state: infested
      lighting: overcast
      density_per_m2: 23.71
      images: 4
      frames: 4
      area_m2: 2.30531
      frame_area_m2:
      - 0.426309
      - 0.831101
      - 0.564425
      - 0.483474
      frame_shadow:
      - 0.00031
      - 7.0e-05
      - 0.00076
      - 0.00022
      holes: 65
      hpa_per_m2: 28.1958
    - campaign: train_123
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.574485
      frame_area_m2:
      - 0.304948
      - 0.430432
      - 0.654822
      - 0.184284
      frame_shadow:
      - 0.00264
      - 0.00332
      - 0.00048
      - 0.00071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 17.97
      images: 4
      frames: 4
      area_m2: 3.63885
      frame_area_m2:
      - 0.836499
      - 0.884872
      - 1.114236
      - 0.803243
      frame_shadow:
      - 0.00055
      - 0.0001
      - 3.0e-05
      - 6.0e-05
      holes: 12
      hpa_per_m2: 3.2977
    - campaign: train_123
      tree_id: tree_03
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.159614
      frame_area_m2:
      - 0.693326
      - 0.229671
      - 0.352966
      - 0.88365
      frame_shadow:
      - 0.01055
      - 0.01774
      - 0.0076
      - 0.01457
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_04
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.423211
      frame_area_m2:
      - 0.30299
      - 0.52574
      - 0.381045
      - 0.213436
      frame_shadow:
      - 9.0e-05
      - 6.0e-05
      - 7.0e-05
      - 0.00041
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 66.27
      images: 4
      frames: 4
      area_m2: 1.575875
      frame_area_m2:
      - 0.647055
      - 0.198843
      - 0.201011
      - 0.528966
      frame_shadow:
      - 0.00023
      - 0.00227
      - 0.00191
      - 0.00101
      holes: 39
      hpa_per_m2: 24.7482
    - campaign: train_123
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 198.43
      images: 4
      frames: 4
      area_m2: 2.226787
      frame_area_m2:
      - 0.674155
      - 0.212939
      - 0.719159
      - 0.620535
      frame_shadow:
      - 0.0147
      - 0.01549
      - 0.00688
      - 0.01427
      holes: 192
      hpa_per_m2: 86.2229
    - campaign: train_123
      tree_id: tree_07
      state: infested
      lighting: overcast
      density_per_m2: 72.99
      images: 4
      frames: 4
      area_m2: 1.637653
      frame_area_m2:
      - 0.463739
      - 0.339381
      - 0.513233
      - 0.3213
      frame_shadow:
      - 0.00205
      - 0.00018
      - 0.00014
      - 0.00036
      holes: 52
      hpa_per_m2: 31.7528
    - campaign: train_123
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 4.143842
      frame_area_m2:
      - 1.163254
      - 0.824176
      - 0.972064
      - 1.184348
      frame_shadow:
      - 0.01346
      - 0.01519
      - 0.00022
      - 0.00265
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_123
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.087491
      frame_area_m2:
      - 0.722951
      - 0.77974
      - 0.799534
      - 0.785266
      frame_shadow:
      - 0.01028
      - 0.01969
      - 0.00023
      - 0.00542
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_00
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.987514
      frame_area_m2:
      - 0.937986
      - 0.565226
      - 1.04648
      - 0.437822
      frame_shadow:
      - 0.00013
      - 0.00032
      - 9.0e-05
      - 0.00026
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_01
      state: infested
      lighting: dappled
      density_per_m2: 132.93
      images: 4
      frames: 4
      area_m2: 1.395068
      frame_area_m2:
      - 0.429843
      - 0.311684
      - 0.235705
      - 0.417837
      frame_shadow:
      - 0.00217
      - 0.00232
      - 0.0003
      - 0.00084
      holes: 98
      hpa_per_m2: 70.2475
    - campaign: train_124
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.922557
      frame_area_m2:
      - 0.832492
      - 0.593488
      - 0.631252
      - 0.865325
      frame_shadow:
      - 0.01481
      - 0.0114
      - 0.01738
      - 0.01043
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 19.28
      images: 4
      frames: 4
      area_m2: 1.339688
      frame_area_m2:
      - 0.134914
      - 0.469856
      - 0.360302
      - 0.374617
      frame_shadow:
      - 5.0e-05
      - 0.0
      - 1.0e-05
      - 3.0e-05
      holes: 3
      hpa_per_m2: 2.2393
    - campaign: train_124
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 386.56
      images: 4
      frames: 4
      area_m2: 0.98033
      frame_area_m2:
      - 0.140722
      - 0.23249
      - 0.199191
      - 0.407927
      frame_shadow:
      - 0.00731
      - 0.00664
      - 0.01674
      - 0.01087
      holes: 100
      hpa_per_m2: 102.0065
    - campaign: train_124
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 15.22
      images: 4
      frames: 4
      area_m2: 1.648627
      frame_area_m2:
      - 0.599973
      - 0.370009
      - 0.223991
      - 0.454655
      frame_shadow:
      - 0.01634
      - 0.01131
      - 0.01779
      - 0.01195
      holes: 2
      hpa_per_m2: 1.2131
    - campaign: train_124
      tree_id: tree_06
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.402168
      frame_area_m2:
      - 0.299116
      - 0.419091
      - 0.547442
      - 0.136519
      frame_shadow:
      - 0.00013
      - 3.0e-05
      - 0.00012
      - 0.00015
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_07
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.37072
      frame_area_m2:
      - 0.162618
      - 0.750264
      - 0.755751
      - 0.702088
      frame_shadow:
      - 0.0003
      - 0.0003
      - 7.0e-05
      - 0.00067
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_124
      tree_id: tree_08
      state: infested
      lighting: overcast
      density_per_m2: 119.4
      images: 4
      frames: 4
      area_m2: 2.638513
      frame_area_m2:
      - 0.451578
      - 0.504048
      - 0.688078
      - 0.994809
      frame_shadow:
      - 0.00029
      - 0.00038
      - 0.00053
      - 0.00017
      holes: 142
      hpa_per_m2: 53.8182
    - campaign: train_124
      tree_id: tree_09
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.667314
      frame_area_m2:
      - 0.481393
      - 0.477759
      - 0.243246
      - 0.464916
      frame_shadow:
      - 0.00736
      - 0.02283
      - 0.01892
      - 7.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.318517
      frame_area_m2:
      - 0.848525
      - 0.16604
      - 0.676155
      - 0.627796
      frame_shadow:
      - 0.00999
      - 0.01167
      - 0.00855
      - 0.00883
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 0.915033
      frame_area_m2:
      - 0.128466
      - 0.208038
      - 0.314279
      - 0.26425
      frame_shadow:
      - 6.0e-05
      - 0.00018
      - 0.00013
      - 0.00025
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_02
      state: infested
      lighting: direct_sun
      density_per_m2: 70.88
      images: 4
      frames: 4
      area_m2: 1.054996
      frame_area_m2:
      - 0.51122
      - 0.114157
      - 0.118397
      - 0.311221
      frame_shadow:
      - 0.01242
      - 0.01224
      - 0.01835
      - 0.01962
      holes: 43
      hpa_per_m2: 40.7584
    - campaign: train_125
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.76422
      frame_area_m2:
      - 0.673165
      - 0.215844
      - 0.541903
      - 0.333308
      frame_shadow:
      - 0.00101
      - 0.00064
      - 0.00074
      - 0.00073
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 175.57
      images: 4
      frames: 4
      area_m2: 1.703554
      frame_area_m2:
      - 0.372825
      - 0.322878
      - 0.42576
      - 0.582092
      frame_shadow:
      - 0.0005
      - 0.00029
      - 0.00055
      - 0.00017
      holes: 9
      hpa_per_m2: 5.2831
    - campaign: train_125
      tree_id: tree_05
      state: infested
      lighting: dappled
      density_per_m2: 319.65
      images: 4
      frames: 4
      area_m2: 1.025883
      frame_area_m2:
      - 0.44977
      - 0.161766
      - 0.272909
      - 0.141437
      frame_shadow:
      - 0.00721
      - 0.00171
      - 0.00185
      - 0.00179
      holes: 126
      hpa_per_m2: 122.821
    - campaign: train_125
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 29.37
      images: 4
      frames: 4
      area_m2: 1.858779
      frame_area_m2:
      - 0.598359
      - 0.180259
      - 0.403127
      - 0.677034
      frame_shadow:
      - 0.00444
      - 0.00177
      - 0.00302
      - 0.00046
      holes: 66
      hpa_per_m2: 35.5072
    - campaign: train_125
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.784336
      frame_area_m2:
      - 0.559538
      - 0.142891
      - 0.473796
      - 0.608111
      frame_shadow:
      - 4.0e-05
      - 0.0002
      - 0.0
      - 0.00042
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.180701
      frame_area_m2:
      - 0.153609
      - 0.129504
      - 0.524467
      - 0.373122
      frame_shadow:
      - 0.00128
      - 0.00362
      - 0.00187
      - 0.001
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_125
      tree_id: tree_09
      state: infested
      lighting: overcast
      density_per_m2: 22.68
      images: 4
      frames: 4
      area_m2: 2.711435
      frame_area_m2:
      - 0.485107
      - 0.536811
      - 0.877846
      - 0.811672
      frame_shadow:
      - 0.0004
      - 0.00038
      - 0.00016
      - 0.00017
      holes: 43
      hpa_per_m2: 15.8588
    - campaign: train_126
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.724742
      frame_area_m2:
      - 0.437655
      - 0.68583
      - 0.36453
      - 0.236728
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 0.00059
      - 0.00057
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.828996
      frame_area_m2:
      - 0.560527
      - 0.238212
      - 0.37574
      - 0.654516
      frame_shadow:
      - 0.01667
      - 0.01063
      - 0.01764
      - 0.01464
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.564441
      frame_area_m2:
      - 0.902733
      - 1.056872
      - 1.029978
      - 0.574857
      frame_shadow:
      - 4.0e-05
      - 4.0e-05
      - 6.0e-05
      - 0.00012
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.255215
      frame_area_m2:
      - 0.372497
      - 0.227511
      - 0.427213
      - 0.227994
      frame_shadow:
      - 0.01118
      - 0.00023
      - 0.00187
      - 0.00013
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 27.69
      images: 4
      frames: 4
      area_m2: 1.98474
      frame_area_m2:
      - 0.285858
      - 0.592307
      - 0.540838
      - 0.565737
      frame_shadow:
      - 0.02
      - 0.01358
      - 0.01676
      - 0.01666
      holes: 26
      hpa_per_m2: 13.1
    - campaign: train_126
      tree_id: tree_05
      state: infested
      lighting: overcast
      density_per_m2: 112.68
      images: 4
      frames: 4
      area_m2: 2.186859
      frame_area_m2:
      - 0.400278
      - 0.364977
      - 0.309865
      - 1.111739
      frame_shadow:
      - 0.00031
      - 0.00044
      - 0.00064
      - 0.0002
      holes: 140
      hpa_per_m2: 64.0188
    - campaign: train_126
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 102.45
      images: 4
      frames: 4
      area_m2: 2.639501
      frame_area_m2:
      - 0.371088
      - 0.940683
      - 0.410961
      - 0.916768
      frame_shadow:
      - 0.00023
      - 6.0e-05
      - 0.00069
      - 0.00065
      holes: 53
      hpa_per_m2: 20.0796
    - campaign: train_126
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.5883
      frame_area_m2:
      - 0.341966
      - 0.258814
      - 0.339465
      - 0.648056
      frame_shadow:
      - 0.0001
      - 0.00015
      - 0.00017
      - 5.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_126
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 25.38
      images: 4
      frames: 4
      area_m2: 1.664583
      frame_area_m2:
      - 0.460085
      - 0.354821
      - 0.51954
      - 0.330138
      frame_shadow:
      - 0.00083
      - 0.00026
      - 0.00118
      - 0.00053
      holes: 65
      hpa_per_m2: 39.0488
    - campaign: train_126
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 46.95
      images: 4
      frames: 4
      area_m2: 2.179153
      frame_area_m2:
      - 0.720993
      - 0.674854
      - 0.23805
      - 0.545255
      frame_shadow:
      - 0.00117
      - 0.00065
      - 0.00044
      - 0.00012
      holes: 23
      hpa_per_m2: 10.5546
    - campaign: train_127
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 76.81
      images: 4
      frames: 4
      area_m2: 1.649744
      frame_area_m2:
      - 0.542392
      - 0.552599
      - 0.185183
      - 0.36957
      frame_shadow:
      - 0.00161
      - 0.00072
      - 0.00205
      - 0.00207
      holes: 61
      hpa_per_m2: 36.9754
    - campaign: train_127
      tree_id: tree_01
      state: infested
      lighting: overexposed
      density_per_m2: 348.06
      images: 4
      frames: 4
      area_m2: 1.960352
      frame_area_m2:
      - 0.677138
      - 0.516428
      - 0.581203
      - 0.185583
      frame_shadow:
      - 0.00023
      - 0.00032
      - 0.00055
      - 0.0005
      holes: 172
      hpa_per_m2: 87.7393
    - campaign: train_127
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.685638
      frame_area_m2:
      - 0.807113
      - 0.859957
      - 0.210918
      - 0.807651
      frame_shadow:
      - 2.0e-05
      - 0.0002
      - 0.00016
      - 2.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.627621
      frame_area_m2:
      - 0.4091
      - 0.500138
      - 0.278123
      - 0.440261
      frame_shadow:
      - 0.00076
      - 0.00156
      - 0.00272
      - 0.00199
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_04
      state: infested
      lighting: underexposed
      density_per_m2: 81.4
      images: 4
      frames: 4
      area_m2: 2.305717
      frame_area_m2:
      - 0.204493
      - 0.635675
      - 0.689929
      - 0.775619
      frame_shadow:
      - 0.00091
      - 0.00059
      - 0.00424
      - 0.00278
      holes: 9
      hpa_per_m2: 3.9033
    - campaign: train_127
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 19.75
      images: 4
      frames: 4
      area_m2: 3.595633
      frame_area_m2:
      - 0.813721
      - 0.633032
      - 1.136076
      - 1.012803
      frame_shadow:
      - 0.01368
      - 0.00895
      - 0.01643
      - 0.01495
      holes: 2
      hpa_per_m2: 0.5562
    - campaign: train_127
      tree_id: tree_06
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.338518
      frame_area_m2:
      - 0.491866
      - 0.589027
      - 0.753756
      - 0.503868
      frame_shadow:
      - 0.00568
      - 0.00932
      - 0.01804
      - 0.01484
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_07
      state: infested
      lighting: overexposed
      density_per_m2: 318.29
      images: 4
      frames: 4
      area_m2: 2.200888
      frame_area_m2:
      - 0.510684
      - 0.301717
      - 0.676367
      - 0.71212
      frame_shadow:
      - 0.00075
      - 0.00102
      - 0.00016
      - 0.00027
      holes: 228
      hpa_per_m2: 103.5945
    - campaign: train_127
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.385608
      frame_area_m2:
      - 0.322266
      - 0.364959
      - 0.494615
      - 0.203767
      frame_shadow:
      - 0.01215
      - 0.00745
      - 0.01214
      - 0.01324
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_127
      tree_id: tree_09
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.663252
      frame_area_m2:
      - 0.479131
      - 0.546513
      - 0.252574
      - 0.385034
      frame_shadow:
      - 0.00018
      - 0.00028
      - 0.00067
      - 0.00058
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_00
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.849954
      frame_area_m2:
      - 0.971723
      - 0.942507
      - 0.92803
      - 1.007693
      frame_shadow:
      - 0.00673
      - 0.02397
      - 0.00729
      - 0.02518
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_01
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.179681
      frame_area_m2:
      - 0.502201
      - 0.365698
      - 0.434696
      - 0.877087
      frame_shadow:
      - 0.00316
      - 0.00071
      - 0.00301
      - 0.0027
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.77472
      frame_area_m2:
      - 0.441435
      - 0.604385
      - 1.069118
      - 0.659781
      frame_shadow:
      - 0.0083
      - 0.00513
      - 6.0e-05
      - 0.00967
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 19.62
      images: 4
      frames: 4
      area_m2: 1.211393
      frame_area_m2:
      - 0.209118
      - 0.173148
      - 0.529872
      - 0.299255
      frame_shadow:
      - 0.00801
      - 0.00868
      - 0.00565
      - 0.01529
      holes: 1
      hpa_per_m2: 0.8255
    - campaign: train_128
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 45.38
      images: 4
      frames: 4
      area_m2: 0.974446
      frame_area_m2:
      - 0.202202
      - 0.252355
      - 0.355912
      - 0.163978
      frame_shadow:
      - 0.01827
      - 0.01904
      - 0.0097
      - 0.00644
      holes: 21
      hpa_per_m2: 21.5507
    - campaign: train_128
      tree_id: tree_05
      state: infested
      lighting: overexposed
      density_per_m2: 28.12
      images: 4
      frames: 4
      area_m2: 1.543128
      frame_area_m2:
      - 0.582861
      - 0.460776
      - 0.202244
      - 0.297246
      frame_shadow:
      - 0.0001
      - 0.00021
      - 0.00055
      - 0.00065
      holes: 22
      hpa_per_m2: 14.2568
    - campaign: train_128
      tree_id: tree_06
      state: infested
      lighting: overexposed
      density_per_m2: 21.59
      images: 4
      frames: 4
      area_m2: 1.526962
      frame_area_m2:
      - 0.37268
      - 0.643077
      - 0.166839
      - 0.344365
      frame_shadow:
      - 0.00011
      - 9.0e-05
      - 0.00021
      - 0.00014
      holes: 12
      hpa_per_m2: 7.8587
    - campaign: train_128
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.005811
      frame_area_m2:
      - 0.661061
      - 0.520164
      - 0.948478
      - 0.876108
      frame_shadow:
      - 0.01893
      - 0.00757
      - 0.00755
      - 0.01071
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_08
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.015344
      frame_area_m2:
      - 0.239536
      - 0.316913
      - 0.21533
      - 0.243566
      frame_shadow:
      - 0.00867
      - 0.01691
      - 0.01234
      - 0.01425
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_128
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 328.87
      images: 4
      frames: 4
      area_m2: 3.165692
      frame_area_m2:
      - 0.78317
      - 1.040914
      - 0.874193
      - 0.467415
      frame_shadow:
      - 0.02424
      - 0.00013
      - 0.00781
      - 0.0131
      holes: 176
      hpa_per_m2: 55.5961
    - campaign: train_129
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.298218
      frame_area_m2:
      - 0.632206
      - 0.978623
      - 0.333002
      - 0.354387
      frame_shadow:
      - 0.00026
      - 0.00041
      - 0.00017
      - 0.0003
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_01
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.38733
      frame_area_m2:
      - 0.672623
      - 0.710776
      - 0.482212
      - 0.521719
      frame_shadow:
      - 1.0e-05
      - 1.0e-05
      - 0.0
      - 0.0
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_02
      state: infested
      lighting: overcast
      density_per_m2: 353.14
      images: 4
      frames: 4
      area_m2: 1.366467
      frame_area_m2:
      - 0.39325
      - 0.408858
      - 0.213389
      - 0.350969
      frame_shadow:
      - 0.00115
      - 0.00069
      - 0.00122
      - 0.00086
      holes: 185
      hpa_per_m2: 135.3856
    - campaign: train_129
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 31.61
      images: 4
      frames: 4
      area_m2: 0.995237
      frame_area_m2:
      - 0.217451
      - 0.292949
      - 0.296293
      - 0.188544
      frame_shadow:
      - 0.00028
      - 0.00033
      - 0.00043
      - 0.00071
      holes: 77
      hpa_per_m2: 77.3685
    - campaign: train_129
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 50.57
      images: 4
      frames: 4
      area_m2: 1.732862
      frame_area_m2:
      - 0.527999
      - 0.282867
      - 0.634199
      - 0.287796
      frame_shadow:
      - 0.00722
      - 0.00955
      - 0.02183
      - 0.01335
      holes: 23
      hpa_per_m2: 13.2728
    - campaign: train_129
      tree_id: tree_05
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.292265
      frame_area_m2:
      - 0.413313
      - 0.426102
      - 0.213936
      - 0.238915
      frame_shadow:
      - 0.00084
      - 0.00081
      - 0.00096
      - 0.00014
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_06
      state: infested
      lighting: overcast
      density_per_m2: 22.69
      images: 4
      frames: 4
      area_m2: 2.994617
      frame_area_m2:
      - 0.639677
      - 0.729585
      - 0.927296
      - 0.69806
      frame_shadow:
      - 0.00017
      - 0.00018
      - 0.00092
      - 0.00012
      holes: 24
      hpa_per_m2: 8.0144
    - campaign: train_129
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.673863
      frame_area_m2:
      - 0.374605
      - 0.959595
      - 1.000509
      - 0.339154
      frame_shadow:
      - 0.01718
      - 0.00285
      - 0.01361
      - 0.01308
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_08
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.623257
      frame_area_m2:
      - 0.213809
      - 0.55305
      - 0.372434
      - 0.483964
      frame_shadow:
      - 0.00048
      - 0.00104
      - 0.00265
      - 0.00229
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_129
      tree_id: tree_09
      state: infested
      lighting: underexposed
      density_per_m2: 277.95
      images: 4
      frames: 4
      area_m2: 1.72397
      frame_area_m2:
      - 0.170755
      - 0.46933
      - 0.6012
      - 0.482685
      frame_shadow:
      - 0.00125
      - 0.00046
      - 0.00367
      - 0.00046
      holes: 99
      hpa_per_m2: 57.4256
    - campaign: train_130
      tree_id: tree_00
      state: infested
      lighting: dappled
      density_per_m2: 53.94
      images: 4
      frames: 4
      area_m2: 1.148193
      frame_area_m2:
      - 0.223179
      - 0.485982
      - 0.201687
      - 0.237345
      frame_shadow:
      - 0.00488
      - 0.00022
      - 0.00631
      - 0.0044
      holes: 77
      hpa_per_m2: 67.0619
    - campaign: train_130
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.251927
      frame_area_m2:
      - 0.247366
      - 0.111392
      - 0.419494
      - 0.473674
      frame_shadow:
      - 0.00521
      - 0.00666
      - 0.02442
      - 0.00254
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_02
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.648328
      frame_area_m2:
      - 0.405042
      - 0.215711
      - 0.973924
      - 1.053651
      frame_shadow:
      - 0.01266
      - 0.01845
      - 0.00858
      - 0.00722
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_03
      state: infested
      lighting: overcast
      density_per_m2: 15.86
      images: 4
      frames: 4
      area_m2: 1.999873
      frame_area_m2:
      - 0.248065
      - 0.27201
      - 0.774444
      - 0.705353
      frame_shadow:
      - 0.00025
      - 0.00032
      - 0.00015
      - 0.00015
      holes: 13
      hpa_per_m2: 6.5004
    - campaign: train_130
      tree_id: tree_04
      state: infested
      lighting: dappled
      density_per_m2: 213.5
      images: 4
      frames: 4
      area_m2: 3.477027
      frame_area_m2:
      - 0.692798
      - 1.210245
      - 0.564197
      - 1.009787
      frame_shadow:
      - 0.00208
      - 0.00034
      - 0.00059
      - 0.00142
      holes: 399
      hpa_per_m2: 114.7532
    - campaign: train_130
      tree_id: tree_05
      state: infested
      lighting: direct_sun
      density_per_m2: 126.81
      images: 4
      frames: 4
      area_m2: 1.821312
      frame_area_m2:
      - 0.463164
      - 0.354321
      - 0.438314
      - 0.565513
      frame_shadow:
      - 0.01392
      - 0.01042
      - 0.00982
      - 0.00591
      holes: 83
      hpa_per_m2: 45.5715
    - campaign: train_130
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 98.82
      images: 4
      frames: 4
      area_m2: 2.328984
      frame_area_m2:
      - 0.217513
      - 0.644366
      - 0.892314
      - 0.574791
      frame_shadow:
      - 0.00196
      - 0.00311
      - 0.00425
      - 0.00167
      holes: 85
      hpa_per_m2: 36.4966
    - campaign: train_130
      tree_id: tree_07
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.312153
      frame_area_m2:
      - 0.188075
      - 0.495549
      - 0.281608
      - 0.346921
      frame_shadow:
      - 0.01061
      - 0.01498
      - 0.01396
      - 6.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_08
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.21936
      frame_area_m2:
      - 0.219314
      - 0.285528
      - 0.495575
      - 0.218943
      frame_shadow:
      - 0.00146
      - 0.00011
      - 1.0e-05
      - 0.00016
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_130
      tree_id: tree_09
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.479728
      frame_area_m2:
      - 0.469698
      - 0.759544
      - 0.435598
      - 0.814888
      frame_shadow:
      - 0.00019
      - 4.0e-05
      - 7.0e-05
      - 0.00032
      holes: 0
      hpa_per_m2: 0.0
    evaluation:
      folded-normal:
        all:
          trees: 80
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 40
            infested->infested: 40
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 40
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 40
            mean_cm: 1.0
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 12
            infested->infested: 16
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 12
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 11
            healthy->healthy: 10
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 11
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 0.0
          p_infested: 0.00352
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 77
          area_m2: 1.0948
          hpa_per_m2: 70.334
          p_healthy: 0.0
          p_infested: 0.006268
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 100
          area_m2: 2.0735
          hpa_per_m2: 48.228
          p_healthy: 0.0
          p_infested: 0.01007
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 32
          area_m2: 2.2127
          hpa_per_m2: 14.462
          p_healthy: 0.0
          p_infested: 0.01472
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 158
          area_m2: 1.998
          hpa_per_m2: 79.078
          p_healthy: 0.0
          p_infested: 0.004947
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.6814
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 17
          area_m2: 1.2595
          hpa_per_m2: 13.497
          p_healthy: 0.0
          p_infested: 0.01479
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 35
          area_m2: 1.145
          hpa_per_m2: 30.568
          p_healthy: 0.0
          p_infested: 0.01293
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 1.99e-250
          p_infested: 0.01524
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 182
          area_m2: 2.3556
          hpa_per_m2: 77.261
          p_healthy: 0.0
          p_infested: 0.005208
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 15
          area_m2: 1.4523
          hpa_per_m2: 10.328
          p_healthy: 0.0
          p_infested: 0.01498
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 1.1858
          hpa_per_m2: 14.336
          p_healthy: 0.0
          p_infested: 0.01473
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 207
          area_m2: 0.9816
          hpa_per_m2: 210.873
          p_healthy: 0.0
          p_infested: 4.747e-06
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 70
          area_m2: 2.657
          hpa_per_m2: 26.346
          p_healthy: 0.0
          p_infested: 0.0135
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 123
          area_m2: 1.6118
          hpa_per_m2: 76.313
          p_healthy: 0.0
          p_infested: 0.005348
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.933
          hpa_per_m2: 0.517
          p_healthy: 9.112e-23
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 82
          area_m2: 1.8602
          hpa_per_m2: 44.081
          p_healthy: 0.0
          p_infested: 0.01079
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 2.1642
          hpa_per_m2: 7.855
          p_healthy: 0.0
          p_infested: 0.0151
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 0.0
          p_infested: 0.01523
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 35
          area_m2: 3.3976
          hpa_per_m2: 10.302
          p_healthy: 0.0
          p_infested: 0.01498
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 469
          area_m2: 2.2774
          hpa_per_m2: 205.935
          p_healthy: 0.0
          p_infested: 6.905e-06
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 14
          area_m2: 1.3358
          hpa_per_m2: 10.48
          p_healthy: 0.0
          p_infested: 0.01497
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 77
          area_m2: 1.1399
          hpa_per_m2: 67.548
          p_healthy: 0.0
          p_infested: 0.00672
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 50
          area_m2: 2.4741
          hpa_per_m2: 20.209
          p_healthy: 0.0
          p_infested: 0.01421
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.2529
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 1.7141
          hpa_per_m2: 30.92
          p_healthy: 0.0
          p_infested: 0.01288
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 35
          area_m2: 2.4739
          hpa_per_m2: 14.148
          p_healthy: 0.0
          p_infested: 0.01474
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 110
          area_m2: 2.1456
          hpa_per_m2: 51.268
          p_healthy: 0.0
          p_infested: 0.009534
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.0739
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 2.8812
          hpa_per_m2: 5.9
          p_healthy: 0.0
          p_infested: 0.01517
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 57
          area_m2: 1.2606
          hpa_per_m2: 45.217
          p_healthy: 0.0
          p_infested: 0.01059
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 197
          area_m2: 1.6469
          hpa_per_m2: 119.615
          p_healthy: 0.0
          p_infested: 0.001146
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4751
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 21
          area_m2: 1.723
          hpa_per_m2: 12.188
          p_healthy: 0.0
          p_infested: 0.01487
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 1.2738
          hpa_per_m2: 1.57
          p_healthy: 1.195e-213
          p_infested: 0.01524
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 33
          area_m2: 2.3225
          hpa_per_m2: 14.209
          p_healthy: 0.0
          p_infested: 0.01474
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 161
          area_m2: 1.3258
          hpa_per_m2: 121.436
          p_healthy: 0.0
          p_infested: 0.001059
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 235
          area_m2: 1.8904
          hpa_per_m2: 124.311
          p_healthy: 0.0
          p_infested: 0.0009311
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 337
          area_m2: 2.4564
          hpa_per_m2: 137.194
          p_healthy: 0.0
          p_infested: 0.0005047
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0425
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 48
          area_m2: 2.1569
          hpa_per_m2: 22.254
          p_healthy: 0.0
          p_infested: 0.01399
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 112
          area_m2: 0.8244
          hpa_per_m2: 135.849
          p_healthy: 0.0
          p_infested: 0.0005396
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 2.7746
          hpa_per_m2: 0.721
          p_healthy: 1.189e-44
          p_infested: 0.01525
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0653
          hpa_per_m2: 0.0
          p_healthy: 15.96
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 250
          area_m2: 1.8322
          hpa_per_m2: 136.446
          p_healthy: 0.0
          p_infested: 0.0005238
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.8725
          hpa_per_m2: 2.67
          p_healthy: 0.0
          p_infested: 0.01523
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 6
          area_m2: 1.4226
          hpa_per_m2: 4.218
          p_healthy: 0.0
          p_infested: 0.01521
          cm: 1.0
          state: infested
      poisson-gamma:
        all:
          trees: 80
          brier: 0.0089
          log_loss: 0.03532
          auc: 1.0
          states:
            healthy->healthy: 39
            infested->infested: 40
            healthy->infested: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 39
            mean_cm: 0.0273
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 41
            mean_cm: 0.9957
            infested_fraction: 0.9756
        dappled:
          trees: 13
          brier: 0.00044
          log_loss: 0.01634
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0262
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.02467
          log_loss: 0.07403
          auc: 1.0
          states:
            healthy->healthy: 11
            infested->infested: 16
            healthy->infested: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0295
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 17
            mean_cm: 0.9897
            infested_fraction: 0.9412
        overcast:
          trees: 21
          brier: 0.00038
          log_loss: 0.01312
          auc: 1.0
          states:
            infested->infested: 11
            healthy->healthy: 10
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0269
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 11
            mean_cm: 0.9998
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00032
          log_loss: 0.01363
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0224
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.00053
          log_loss: 0.01611
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0317
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 0.9963
          p_infested: 0.03147
          cm: 0.0306
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.9969
          p_infested: 0.03651
          cm: 0.0353
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 5.559e-291
          p_infested: 0.002427
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 77
          area_m2: 1.0948
          hpa_per_m2: 70.334
          p_healthy: 9.298e-248
          p_infested: 0.003466
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 2.4426
          hpa_per_m2: 0.0
          p_healthy: 0.9943
          p_infested: 0.0225
          cm: 0.0221
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 100
          area_m2: 2.0735
          hpa_per_m2: 48.228
          p_healthy: 3.019e-295
          p_infested: 0.003129
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 4.1905
          hpa_per_m2: 0.0
          p_healthy: 0.9902
          p_infested: 0.01469
          cm: 0.0146
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.9963
          p_infested: 0.0319
          cm: 0.031
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 32
          area_m2: 2.2127
          hpa_per_m2: 14.462
          p_healthy: 1.959e-91
          p_infested: 0.007551
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 158
          area_m2: 1.998
          hpa_per_m2: 79.078
          p_healthy: 0.0
          p_infested: 0.001548
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.9974
          p_infested: 0.04148
          cm: 0.0399
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.9963
          p_infested: 0.03166
          cm: 0.0308
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.6814
          hpa_per_m2: 0.0
          p_healthy: 0.9961
          p_infested: 0.03019
          cm: 0.0294
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 17
          area_m2: 1.2595
          hpa_per_m2: 13.497
          p_healthy: 7.899e-52
          p_infested: 0.01363
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 35
          area_m2: 1.145
          hpa_per_m2: 30.568
          p_healthy: 3.027e-110
          p_infested: 0.008927
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.8959
          hpa_per_m2: 0.0
          p_healthy: 0.9956
          p_infested: 0.02747
          cm: 0.0269
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 4.567e-06
          p_infested: 0.02751
          cm: 0.9998
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.9941
          p_infested: 0.02198
          cm: 0.0216
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 182
          area_m2: 2.3556
          hpa_per_m2: 77.261
          p_healthy: 0.0
          p_infested: 0.00137
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 15
          area_m2: 1.4523
          hpa_per_m2: 10.328
          p_healthy: 1.236e-44
          p_infested: 0.01335
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 1.1858
          hpa_per_m2: 14.336
          p_healthy: 2.836e-52
          p_infested: 0.01405
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 207
          area_m2: 0.9816
          hpa_per_m2: 210.873
          p_healthy: 0.0
          p_infested: 0.0001702
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.9176
          hpa_per_m2: 0.0
          p_healthy: 0.9932
          p_infested: 0.01956
          cm: 0.0193
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.9955
          p_infested: 0.02709
          cm: 0.0265
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9958
          p_infested: 0.02871
          cm: 0.028
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 70
          area_m2: 2.657
          hpa_per_m2: 26.346
          p_healthy: 5.779e-198
          p_infested: 0.004355
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 0.9924
          p_infested: 0.01793
          cm: 0.0177
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 123
          area_m2: 1.6118
          hpa_per_m2: 76.313
          p_healthy: 0.0
          p_infested: 0.002047
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.933
          hpa_per_m2: 0.517
          p_healthy: 0.004516
          p_infested: 0.02128
          cm: 0.8249
          state: infested
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 82
          area_m2: 1.8602
          hpa_per_m2: 44.081
          p_healthy: 3.127e-245
          p_infested: 0.00387
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 2.1642
          hpa_per_m2: 7.855
          p_healthy: 7.763e-48
          p_infested: 0.01001
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 1.516e-11
          p_infested: 0.02016
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.9953
          p_infested: 0.02643
          cm: 0.0259
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 35
          area_m2: 3.3976
          hpa_per_m2: 10.302
          p_healthy: 9.895e-94
          p_infested: 0.005761
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 469
          area_m2: 2.2774
          hpa_per_m2: 205.935
          p_healthy: 0.0
          p_infested: 8.034e-05
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_05
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 3.033
          hpa_per_m2: 0.0
          p_healthy: 0.9929
          p_infested: 0.01897
          cm: 0.0187
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.9944
          p_infested: 0.02299
          cm: 0.0226
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9961
          p_infested: 0.03015
          cm: 0.0294
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 14
          area_m2: 1.3358
          hpa_per_m2: 10.48
          p_healthy: 4.446e-42
          p_infested: 0.0144
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 0.9955
          p_infested: 0.02715
          cm: 0.0265
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 77
          area_m2: 1.1399
          hpa_per_m2: 67.548
          p_healthy: 2.087e-246
          p_infested: 0.003555
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.8097
          hpa_per_m2: 0.0
          p_healthy: 0.9934
          p_infested: 0.02015
          cm: 0.0199
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 50
          area_m2: 2.4741
          hpa_per_m2: 20.209
          p_healthy: 5.487e-142
          p_infested: 0.005605
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 0.9345
          hpa_per_m2: 0.0
          p_healthy: 0.9978
          p_infested: 0.04779
          cm: 0.0457
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.2529
          hpa_per_m2: 0.0
          p_healthy: 0.9947
          p_infested: 0.02398
          cm: 0.0235
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.9977
          p_infested: 0.0463
          cm: 0.0443
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 1.7141
          hpa_per_m2: 30.92
          p_healthy: 3.909e-159
          p_infested: 0.005927
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 35
          area_m2: 2.4739
          hpa_per_m2: 14.148
          p_healthy: 1.514e-98
          p_infested: 0.006834
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 110
          area_m2: 2.1456
          hpa_per_m2: 51.268
          p_healthy: 1.5e-323
          p_infested: 0.002805
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.0739
          hpa_per_m2: 0.0
          p_healthy: 0.9951
          p_infested: 0.0256
          cm: 0.0251
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 17
          area_m2: 2.8812
          hpa_per_m2: 5.9
          p_healthy: 9.987e-46
          p_infested: 0.008318
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 57
          area_m2: 1.2606
          hpa_per_m2: 45.217
          p_healthy: 5.419e-179
          p_infested: 0.005537
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 197
          area_m2: 1.6469
          hpa_per_m2: 119.615
          p_healthy: 0.0
          p_infested: 0.0007454
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.4575
          hpa_per_m2: 0.0
          p_healthy: 0.9942
          p_infested: 0.0224
          cm: 0.022
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.9971
          p_infested: 0.03807
          cm: 0.0368
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.4751
          hpa_per_m2: 0.0
          p_healthy: 0.9942
          p_infested: 0.02227
          cm: 0.0219
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 21
          area_m2: 1.723
          hpa_per_m2: 12.188
          p_healthy: 1.463e-61
          p_infested: 0.0105
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_07
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.2627
          hpa_per_m2: 0.0
          p_healthy: 0.997
          p_infested: 0.03779
          cm: 0.0365
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 1.2738
          hpa_per_m2: 1.57
          p_healthy: 5.349e-06
          p_infested: 0.02592
          cm: 0.9998
          state: infested
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.9945
          p_infested: 0.02334
          cm: 0.0229
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.9949
          p_infested: 0.0248
          cm: 0.0243
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 33
          area_m2: 2.3225
          hpa_per_m2: 14.209
          p_healthy: 1.126e-93
          p_infested: 0.007261
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 161
          area_m2: 1.3258
          hpa_per_m2: 121.436
          p_healthy: 0.0
          p_infested: 0.0008901
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 235
          area_m2: 1.8904
          hpa_per_m2: 124.311
          p_healthy: 0.0
          p_infested: 0.0005842
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_04
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.3287
          hpa_per_m2: 0.0
          p_healthy: 0.9945
          p_infested: 0.02337
          cm: 0.023
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 337
          area_m2: 2.4564
          hpa_per_m2: 137.194
          p_healthy: 0.0
          p_infested: 0.0003368
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 2.4094
          hpa_per_m2: 0.0
          p_healthy: 0.9944
          p_infested: 0.02275
          cm: 0.0224
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0425
          hpa_per_m2: 0.0
          p_healthy: 0.9976
          p_infested: 0.04389
          cm: 0.0421
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 48
          area_m2: 2.1569
          hpa_per_m2: 22.254
          p_healthy: 4.842e-139
          p_infested: 0.006037
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_09
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.9855
          hpa_per_m2: 0.0
          p_healthy: 0.993
          p_infested: 0.01921
          cm: 0.019
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 112
          area_m2: 0.8244
          hpa_per_m2: 135.849
          p_healthy: 0.0
          p_infested: 0.001044
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 2.7746
          hpa_per_m2: 0.721
          p_healthy: 2.526e-05
          p_infested: 0.01431
          cm: 0.9982
          state: infested
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.9948
          p_infested: 0.0242
          cm: 0.0237
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.9968
          p_infested: 0.03524
          cm: 0.0341
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.9958
          p_infested: 0.02859
          cm: 0.0279
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.9968
          p_infested: 0.03521
          cm: 0.0341
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0653
          hpa_per_m2: 0.0
          p_healthy: 0.9928
          p_infested: 0.01881
          cm: 0.0186
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 250
          area_m2: 1.8322
          hpa_per_m2: 136.446
          p_healthy: 0.0
          p_infested: 0.0004599
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 5
          area_m2: 1.8725
          hpa_per_m2: 2.67
          p_healthy: 6.58e-14
          p_infested: 0.01588
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 6
          area_m2: 1.4226
          hpa_per_m2: 4.218
          p_healthy: 1.858e-17
          p_infested: 0.01843
          cm: 1.0
          state: infested
