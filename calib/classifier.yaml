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
        shape: 1.4697163594303464
        rate_m2: 39.67430364510814
        mean_per_m2: 0.03704454078330278
      infested:
        shape: 0.839345229198263
        rate_m2: 0.023190535211210627
        mean_per_m2: 36.19343933004668
      sun_gain: 3.0
      sun_cap_pct: 2.0
    fitted:
      date: '2026-12-12'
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
        '0.0': 0.19788
        '0.3': 0.19788
        '0.35': 0.19788
        '0.4': 0.19788
        '0.45': 0.17006
        '0.5': 0.14404
        '0.55': 0.16892
        '0.6': 0.23904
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
          brier: 0.03971
          log_loss: 0.14977
          auc: 0.9756
          states:
            healthy->healthy: 37
            infested->infested: 34
            healthy->unknown: 3
            infested->unknown: 4
            infested->healthy: 2
          wrong: 2
          unknown: 7
          reliability:
          - bin: 0.0-0.2
            trees: 39
            mean_cm: 0.0615
            infested_fraction: 0.0513
          - bin: 0.2-0.4
            trees: 5
            mean_cm: 0.2752
            infested_fraction: 0.4
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.6578
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 34
            mean_cm: 0.9947
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.0021
          log_loss: 0.02698
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.042
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.06393
          log_loss: 0.2198
          auc: 0.9792
          states:
            healthy->healthy: 9
            infested->infested: 12
            healthy->unknown: 3
            infested->unknown: 3
            infested->healthy: 1
          wrong: 1
          unknown: 6
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.1533
            infested_fraction: 0.1
          - bin: 0.2-0.4
            trees: 4
            mean_cm: 0.2483
            infested_fraction: 0.25
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.6578
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 12
            mean_cm: 0.9897
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.06427
          log_loss: 0.24583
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
            mean_cm: 0.3828
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00061
          log_loss: 0.0189
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0216
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.986
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.00049
          log_loss: 0.01564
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
          p_healthy: 0.1037
          p_infested: 0.02126
          cm: 0.1701
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.275
          p_infested: 0.02735
          cm: 0.0905
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 89
          area_m2: 0.9871
          hpa_per_m2: 90.164
          p_healthy: 3.422e-116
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
          p_healthy: 1.612e-71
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
          p_healthy: 0.8717
          p_infested: 0.0199
          cm: 0.0223
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 99
          area_m2: 2.0735
          hpa_per_m2: 47.746
          p_healthy: 8.566e-126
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
          p_healthy: 0.8584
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
          p_healthy: 0.0944
          p_infested: 0.02156
          cm: 0.1859
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 19
          area_m2: 2.2127
          hpa_per_m2: 8.587
          p_healthy: 6.949e-24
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
          p_healthy: 3.969e-36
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
          p_healthy: 0.94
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
          p_healthy: 0.8535
          p_infested: 0.02852
          cm: 0.0323
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.6814
          hpa_per_m2: 4.758
          p_healthy: 0.05057
          p_infested: 0.01538
          cm: 0.2332
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 15
          area_m2: 1.2595
          hpa_per_m2: 11.909
          p_healthy: 1.383e-22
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
          p_healthy: 5.153e-44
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
          p_healthy: 0.9116
          p_infested: 0.02457
          cm: 0.0262
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 0.001606
          p_infested: 0.02705
          cm: 0.9439
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.9106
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
          p_healthy: 8.16e-194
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
          p_healthy: 1.719e-06
          p_infested: 0.01386
          cm: 0.9999
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 23
          area_m2: 1.1858
          hpa_per_m2: 19.396
          p_healthy: 0.005502
          p_infested: 0.01244
          cm: 0.6934
          state: unknown
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 220
          area_m2: 0.9816
          hpa_per_m2: 224.116
          p_healthy: 9.397e-45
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
          p_healthy: 0.8923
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
          p_healthy: 0.9311
          p_infested: 0.02421
          cm: 0.0253
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9362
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
          p_healthy: 5.624e-07
          p_infested: 0.003205
          cm: 0.9998
          state: infested
        - campaign: test_223
          tree_id: tree_06
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 3.2569
          hpa_per_m2: 0.0
          p_healthy: 0.8834
          p_infested: 0.01566
          cm: 0.0174
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 91
          area_m2: 1.6118
          hpa_per_m2: 56.459
          p_healthy: 8.31e-123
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
          p_healthy: 0.09064
          p_infested: 0.01704
          cm: 0.1582
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 94
          area_m2: 1.8602
          hpa_per_m2: 50.532
          p_healthy: 4.064e-05
          p_infested: 0.00334
          cm: 0.988
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 2.1642
          hpa_per_m2: 8.317
          p_healthy: 0.02435
          p_infested: 0.01013
          cm: 0.2938
          state: unknown
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.4544
          hpa_per_m2: 2.75
          p_healthy: 4.005e-06
          p_infested: 0.02014
          cm: 0.9998
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.8706
          p_infested: 0.02358
          cm: 0.0264
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 31
          area_m2: 3.3976
          hpa_per_m2: 9.124
          p_healthy: 6.283e-34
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
          p_healthy: 0.895
          p_infested: 0.01662
          cm: 0.0182
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.8509
          p_infested: 0.02036
          cm: 0.0234
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9384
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
          p_healthy: 0.001683
          p_infested: 0.01416
          cm: 0.8937
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.9245
          hpa_per_m2: 1.559
          p_healthy: 0.0878
          p_infested: 0.0171
          cm: 0.163
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 69
          area_m2: 1.1399
          hpa_per_m2: 60.53
          p_healthy: 1.496e-84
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
          p_healthy: 0.09893
          p_infested: 0.01772
          cm: 0.1519
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 57
          area_m2: 2.4741
          hpa_per_m2: 23.038
          p_healthy: 7.497e-10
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
          p_healthy: 0.1014
          p_infested: 0.01769
          cm: 0.1485
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.426
          p_infested: 0.04258
          cm: 0.0909
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 71
          area_m2: 1.7141
          hpa_per_m2: 41.421
          p_healthy: 1.99e-05
          p_infested: 0.004614
          cm: 0.9957
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 34
          area_m2: 2.4739
          hpa_per_m2: 13.744
          p_healthy: 1.524e-06
          p_infested: 0.007234
          cm: 0.9998
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 81
          area_m2: 2.1456
          hpa_per_m2: 37.752
          p_healthy: 6.088e-100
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
          p_healthy: 0.08264
          p_infested: 0.01721
          cm: 0.1724
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.8812
          hpa_per_m2: 5.553
          p_healthy: 0.005266
          p_infested: 0.00867
          cm: 0.6221
          state: unknown
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 39
          area_m2: 1.2606
          hpa_per_m2: 30.938
          p_healthy: 1.29e-55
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
          p_healthy: 6.983e-203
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
          p_healthy: 0.9104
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
          p_healthy: 0.9537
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
          p_healthy: 0.02681
          p_infested: 0.009634
          cm: 0.2644
          state: unknown
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 13
          area_m2: 1.723
          hpa_per_m2: 7.545
          p_healthy: 6.218e-16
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
          p_healthy: 0.932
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
          p_healthy: 0.04537
          p_infested: 0.02814
          cm: 0.3828
          state: unknown
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.917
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
          p_healthy: 0.8853
          p_infested: 0.02206
          cm: 0.0243
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 2.3225
          hpa_per_m2: 22.821
          p_healthy: 3.16e-09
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
          p_healthy: 6.736e-61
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
          p_healthy: 0.9177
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
          p_healthy: 6.198e-26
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
          p_healthy: 0.914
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
          p_healthy: 0.1176
          p_infested: 0.02973
          cm: 0.2018
          state: unknown
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 32
          area_m2: 2.1569
          hpa_per_m2: 14.836
          p_healthy: 3.356e-40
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
          p_healthy: 0.8635
          p_infested: 0.01684
          cm: 0.0191
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 74
          area_m2: 0.8244
          hpa_per_m2: 89.757
          p_healthy: 3.827e-119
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
          p_healthy: 0.902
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
          p_healthy: 0.9215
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
          p_healthy: 0.9483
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
          p_healthy: 0.927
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
          p_healthy: 0.9486
          p_infested: 0.03191
          cm: 0.0325
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 3.0653
          hpa_per_m2: 1.957
          p_healthy: 0.05232
          p_infested: 0.0104
          cm: 0.1658
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 224
          area_m2: 1.8322
          hpa_per_m2: 122.256
          p_healthy: 2.914e-285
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
          p_healthy: 0.06762
          p_infested: 0.01523
          cm: 0.1838
          state: healthy
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 14
          area_m2: 1.4226
          hpa_per_m2: 9.841
          p_healthy: 1.37e-18
          p_infested: 0.01441
          cm: 1.0
          state: infested
  yolov7:
    min_hole_score: 0.6
    folded-normal:
      healthy:
        c: 0.03528489631901151
        loc: -6.628217366157869e-09
        scale: 0.8632490169829676
      infested:
        c: 0.06510836084709799
        loc: 1.6509999287812835
        scale: 60.190311117815526
    poisson-gamma:
      healthy:
        shape: 0.48677919244099255
        rate_m2: 32.81457177143612
        mean_per_m2: 0.014834238759279375
      infested:
        shape: 0.8594819433179397
        rate_m2: 0.019236530889138688
        mean_per_m2: 44.67967474339251
      sun_gain: 8.0
      sun_cap_pct: 0.5
    fitted:
      date: '2026-12-12'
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
        '0.0': 0.14295
        '0.3': 0.14295
        '0.35': 0.14295
        '0.4': 0.14295
        '0.45': 0.12961
        '0.5': 0.11196
        '0.55': 0.11319
        '0.6': 0.09871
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
      holes: 77
      hpa_per_m2: 26.9589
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
      holes: 10
      hpa_per_m2: 5.8892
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
      holes: 49
      hpa_per_m2: 22.8831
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
      holes: 98
      hpa_per_m2: 87.3782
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
      holes: 67
      hpa_per_m2: 34.1204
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
      holes: 81
      hpa_per_m2: 45.7158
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
      holes: 153
      hpa_per_m2: 80.6844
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
      holes: 2
      hpa_per_m2: 1.2703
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
      holes: 9
      hpa_per_m2: 2.4733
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
      holes: 1
      hpa_per_m2: 0.463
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
      holes: 43
      hpa_per_m2: 27.2864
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
      holes: 229
      hpa_per_m2: 102.8388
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
      holes: 59
      hpa_per_m2: 36.0272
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
      holes: 4
      hpa_per_m2: 0.9653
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
      holes: 96
      hpa_per_m2: 68.8138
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
      holes: 2
      hpa_per_m2: 0.6843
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
      holes: 4
      hpa_per_m2: 2.9858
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
      holes: 119
      hpa_per_m2: 121.3877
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
      holes: 4
      hpa_per_m2: 2.4263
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
      holes: 134
      hpa_per_m2: 50.7862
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
      holes: 2
      hpa_per_m2: 0.8626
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
      holes: 39
      hpa_per_m2: 36.967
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
      holes: 13
      hpa_per_m2: 7.6311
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
      holes: 120
      hpa_per_m2: 116.9724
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
      holes: 64
      hpa_per_m2: 23.6037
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
      holes: 1
      hpa_per_m2: 0.5467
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
      holes: 172
      hpa_per_m2: 78.6516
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
      holes: 69
      hpa_per_m2: 26.1413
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
      holes: 69
      hpa_per_m2: 41.4518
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
      holes: 35
      hpa_per_m2: 16.0613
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
      holes: 197
      hpa_per_m2: 100.4922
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
      holes: 1
      hpa_per_m2: 0.6144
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
      holes: 34
      hpa_per_m2: 14.746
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
      holes: 343
      hpa_per_m2: 155.8462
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
      holes: 1
      hpa_per_m2: 0.4588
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
      holes: 22
      hpa_per_m2: 22.5769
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
      holes: 37
      hpa_per_m2: 23.9773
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
      holes: 16
      hpa_per_m2: 10.4783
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
      holes: 1
      hpa_per_m2: 0.3327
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
      holes: 5
      hpa_per_m2: 4.9244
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
      holes: 279
      hpa_per_m2: 88.1324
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
      holes: 201
      hpa_per_m2: 147.0947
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
      holes: 102
      hpa_per_m2: 102.4882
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
      holes: 24
      hpa_per_m2: 13.8499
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
      holes: 42
      hpa_per_m2: 14.0252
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
      holes: 2
      hpa_per_m2: 0.748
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
      holes: 156
      hpa_per_m2: 90.4888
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
      holes: 4
      hpa_per_m2: 1.5104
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
      holes: 15
      hpa_per_m2: 7.5005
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
      holes: 417
      hpa_per_m2: 119.93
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
      holes: 101
      hpa_per_m2: 55.4545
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
      holes: 76
      hpa_per_m2: 32.6323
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
      holes: 3
      hpa_per_m2: 2.2863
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
          brier: 0.0205
          log_loss: 0.19426
          auc: 0.9866
          states:
            healthy->unknown: 1
            healthy->healthy: 39
            infested->infested: 38
            infested->unknown: 1
            infested->healthy: 1
          wrong: 1
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 40
            mean_cm: 0.0
            infested_fraction: 0.025
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3708
            infested_fraction: 1.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4923
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 38
            mean_cm: 0.9986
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
          brier: 0.00866
          log_loss: 0.02422
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 11
            infested->infested: 16
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4923
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.0665
          log_loss: 0.70632
          auc: 0.9545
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
            mean_cm: 0.0
            infested_fraction: 0.0909
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3708
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 0.9972
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 9.0e-05
          log_loss: 0.00298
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
            mean_cm: 0.9927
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
          holes: 4
          area_m2: 1.5948
          hpa_per_m2: 2.508
          p_healthy: 0.01364
          p_infested: 0.01323
          cm: 0.4923
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 100
          area_m2: 0.9871
          hpa_per_m2: 101.308
          p_healthy: 0.0
          p_infested: 0.003379
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 72
          area_m2: 1.0948
          hpa_per_m2: 65.767
          p_healthy: 0.0
          p_infested: 0.007519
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 144
          area_m2: 2.0735
          hpa_per_m2: 69.449
          p_healthy: 0.0
          p_infested: 0.007033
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 27
          area_m2: 2.2127
          hpa_per_m2: 12.203
          p_healthy: 4.251e-44
          p_infested: 0.01303
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 169
          area_m2: 1.998
          hpa_per_m2: 84.584
          p_healthy: 0.0
          p_infested: 0.00514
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.5829
          hpa_per_m2: 0.632
          p_healthy: 0.707
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.6814
          hpa_per_m2: 0.595
          p_healthy: 0.7287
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
          p_healthy: 1.464e-89
          p_infested: 0.01278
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
          p_healthy: 2.11e-321
          p_infested: 0.01154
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 0.0004005
          p_infested: 0.01322
          cm: 0.9706
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 227
          area_m2: 2.3556
          hpa_per_m2: 96.364
          p_healthy: 0.0
          p_infested: 0.003856
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.4523
          hpa_per_m2: 15.148
          p_healthy: 1.507e-67
          p_infested: 0.0129
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 1.1858
          hpa_per_m2: 21.082
          p_healthy: 3.93e-130
          p_infested: 0.01256
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 243
          area_m2: 0.9816
          hpa_per_m2: 247.546
          p_healthy: 0.0
          p_infested: 3.255e-06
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 98
          area_m2: 2.657
          hpa_per_m2: 36.884
          p_healthy: 0.0
          p_infested: 0.01115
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 120
          area_m2: 1.6118
          hpa_per_m2: 74.452
          p_healthy: 0.0
          p_infested: 0.006385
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
          p_healthy: 0.7721
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 106
          area_m2: 1.8602
          hpa_per_m2: 56.983
          p_healthy: 0.0
          p_infested: 0.008685
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.1642
          hpa_per_m2: 7.393
          p_healthy: 1.143e-16
          p_infested: 0.01317
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 1.4544
          hpa_per_m2: 3.438
          p_healthy: 0.0003356
          p_infested: 0.01322
          cm: 0.9752
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 49
          area_m2: 3.3976
          hpa_per_m2: 14.422
          p_healthy: 2.677e-61
          p_infested: 0.01293
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 450
          area_m2: 2.2774
          hpa_per_m2: 197.592
          p_healthy: 0.0
          p_infested: 6.761e-05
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 3
          area_m2: 2.3774
          hpa_per_m2: 1.262
          p_healthy: 0.3178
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.3358
          hpa_per_m2: 16.469
          p_healthy: 1.054e-79
          p_infested: 0.01283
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 80
          area_m2: 1.1399
          hpa_per_m2: 70.179
          p_healthy: 0.0
          p_infested: 0.006938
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 61
          area_m2: 2.4741
          hpa_per_m2: 24.655
          p_healthy: 1.056e-177
          p_infested: 0.0123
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
          p_healthy: 0.9237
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
          p_healthy: 0.8094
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 72
          area_m2: 1.7141
          hpa_per_m2: 42.004
          p_healthy: 0.0
          p_infested: 0.01058
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 2.4739
          hpa_per_m2: 17.786
          p_healthy: 7.78e-93
          p_infested: 0.01276
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 112
          area_m2: 2.1456
          hpa_per_m2: 52.2
          p_healthy: 0.0
          p_infested: 0.009311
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 2.8812
          hpa_per_m2: 7.636
          p_healthy: 9.918e-18
          p_infested: 0.01316
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 56
          area_m2: 1.2606
          hpa_per_m2: 44.423
          p_healthy: 0.0
          p_infested: 0.01029
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 216
          area_m2: 1.6469
          hpa_per_m2: 131.152
          p_healthy: 0.0
          p_infested: 0.00132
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 2.4751
          hpa_per_m2: 0.404
          p_healthy: 0.828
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
          p_healthy: 5.639e-40
          p_infested: 0.01305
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
          p_healthy: 0.9237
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
          p_healthy: 0.02245
          p_infested: 0.01323
          cm: 0.3708
          state: unknown
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.9237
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
          p_healthy: 0.9237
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
          p_healthy: 2.396e-152
          p_infested: 0.01244
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 188
          area_m2: 1.3258
          hpa_per_m2: 141.801
          p_healthy: 0.0
          p_infested: 0.0008896
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 359
          area_m2: 1.8904
          hpa_per_m2: 189.904
          p_healthy: 0.0
          p_infested: 0.0001015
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
          p_healthy: 0.9237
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
          p_infested: 0.0005111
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.0425
          hpa_per_m2: 0.959
          p_healthy: 0.4986
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 44
          area_m2: 2.1569
          hpa_per_m2: 20.4
          p_healthy: 6.873e-122
          p_infested: 0.0126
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 120
          area_m2: 0.8244
          hpa_per_m2: 145.552
          p_healthy: 0.0
          p_infested: 0.0007684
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
          p_healthy: 0.6521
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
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
          p_healthy: 0.9237
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 3.0653
          hpa_per_m2: 0.979
          p_healthy: 0.4861
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 287
          area_m2: 1.8322
          hpa_per_m2: 156.64
          p_healthy: 0.0
          p_infested: 0.0004873
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.8725
          hpa_per_m2: 4.272
          p_healthy: 4.5e-06
          p_infested: 0.01322
          cm: 0.9997
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 10
          area_m2: 1.4226
          hpa_per_m2: 7.03
          p_healthy: 3.836e-15
          p_infested: 0.01318
          cm: 1.0
          state: infested
      poisson-gamma:
        all:
          trees: 80
          brier: 0.00964
          log_loss: 0.04673
          auc: 0.9994
          states:
            healthy->unknown: 2
            healthy->healthy: 38
            infested->infested: 39
            infested->unknown: 1
          wrong: 0
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 38
            mean_cm: 0.0385
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2866
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5531
            infested_fraction: 0.5
          - bin: 0.8-1.0
            trees: 39
            mean_cm: 0.9895
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.02734
          log_loss: 0.09359
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 7
            healthy->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 7
            mean_cm: 0.0526
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5629
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.01327
          log_loss: 0.06854
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 11
            infested->infested: 15
            infested->unknown: 1
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0645
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2866
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5433
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 15
            mean_cm: 0.9854
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.00191
          log_loss: 0.01947
          auc: 1.0
          states:
            infested->infested: 11
            healthy->healthy: 10
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0196
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 11
            mean_cm: 0.9827
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00016
          log_loss: 0.00972
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0161
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.0003
          log_loss: 0.01211
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0239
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
          holes: 4
          area_m2: 1.5948
          hpa_per_m2: 2.508
          p_healthy: 0.03872
          p_infested: 0.01556
          cm: 0.2866
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.6001
          p_infested: 0.02609
          cm: 0.0417
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 100
          area_m2: 0.9871
          hpa_per_m2: 101.308
          p_healthy: 4.914e-72
          p_infested: 0.002294
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 72
          area_m2: 1.0948
          hpa_per_m2: 65.767
          p_healthy: 7.049e-38
          p_infested: 0.004326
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
          p_healthy: 0.871
          p_infested: 0.01545
          cm: 0.0174
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 144
          area_m2: 2.0735
          hpa_per_m2: 69.449
          p_healthy: 9.177e-167
          p_infested: 0.002117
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
          p_healthy: 0.938
          p_infested: 0.009743
          cm: 0.0103
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.5355
          p_infested: 0.02254
          cm: 0.0404
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 27
          area_m2: 2.2127
          hpa_per_m2: 12.203
          p_healthy: 3.207e-32
          p_infested: 0.007571
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 169
          area_m2: 1.998
          hpa_per_m2: 84.584
          p_healthy: 9.653e-22
          p_infested: 0.0016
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
          p_healthy: 0.944
          p_infested: 0.02995
          cm: 0.0308
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.5829
          hpa_per_m2: 0.632
          p_healthy: 0.1549
          p_infested: 0.01898
          cm: 0.1091
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.6814
          hpa_per_m2: 0.595
          p_healthy: 0.1873
          p_infested: 0.01804
          cm: 0.0879
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 22
          area_m2: 1.2595
          hpa_per_m2: 17.467
          p_healthy: 2.632e-32
          p_infested: 0.01138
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
          p_healthy: 3.845e-34
          p_infested: 0.008473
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
          p_healthy: 0.933
          p_infested: 0.01917
          cm: 0.0201
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 6.595e-07
          p_infested: 0.01979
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
          p_healthy: 0.9613
          p_infested: 0.01506
          cm: 0.0154
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 227
          area_m2: 2.3556
          hpa_per_m2: 96.364
          p_healthy: 9.434e-213
          p_infested: 0.001063
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.4523
          hpa_per_m2: 15.148
          p_healthy: 2.0e-06
          p_infested: 0.01054
          cm: 0.9998
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 1.1858
          hpa_per_m2: 21.082
          p_healthy: 2.179e-06
          p_infested: 0.01098
          cm: 0.9998
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 243
          area_m2: 0.9816
          hpa_per_m2: 247.546
          p_healthy: 1.984e-62
          p_infested: 0.0001255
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
          p_healthy: 0.948
          p_infested: 0.01328
          cm: 0.0138
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.9709
          p_infested: 0.01888
          cm: 0.0191
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9734
          p_infested: 0.02011
          cm: 0.0202
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 98
          area_m2: 2.657
          hpa_per_m2: 36.884
          p_healthy: 4.797e-11
          p_infested: 0.003372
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
          p_healthy: 0.9459
          p_infested: 0.01209
          cm: 0.0126
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 120
          area_m2: 1.6118
          hpa_per_m2: 74.452
          p_healthy: 9.156e-144
          p_infested: 0.00245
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
          p_healthy: 0.1843
          p_infested: 0.01605
          cm: 0.0801
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 106
          area_m2: 1.8602
          hpa_per_m2: 56.983
          p_healthy: 3.261e-15
          p_infested: 0.003079
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 16
          area_m2: 2.1642
          hpa_per_m2: 7.393
          p_healthy: 0.001239
          p_infested: 0.009091
          cm: 0.8801
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 1.4544
          hpa_per_m2: 3.438
          p_healthy: 5.064e-08
          p_infested: 0.01606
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
          p_healthy: 0.8425
          p_infested: 0.01838
          cm: 0.0214
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 49
          area_m2: 3.3976
          hpa_per_m2: 14.422
          p_healthy: 5.166e-51
          p_infested: 0.00463
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 450
          area_m2: 2.2774
          hpa_per_m2: 197.592
          p_healthy: 2.037e-136
          p_infested: 0.000143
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
          p_healthy: 0.9551
          p_infested: 0.01284
          cm: 0.0133
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 3
          area_m2: 2.3774
          hpa_per_m2: 1.262
          p_healthy: 0.00913
          p_infested: 0.01176
          cm: 0.5629
          state: unknown
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9733
          p_infested: 0.0212
          cm: 0.0213
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.3358
          hpa_per_m2: 16.469
          p_healthy: 1.66e-06
          p_infested: 0.01103
          cm: 0.9998
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 0.4972
          p_infested: 0.01893
          cm: 0.0367
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 80
          area_m2: 1.1399
          hpa_per_m2: 70.179
          p_healthy: 2.297e-43
          p_infested: 0.003786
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
          p_healthy: 0.4724
          p_infested: 0.01371
          cm: 0.0282
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 61
          area_m2: 2.4741
          hpa_per_m2: 24.655
          p_healthy: 5.207e-08
          p_infested: 0.004841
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
          p_healthy: 0.9817
          p_infested: 0.03491
          cm: 0.0343
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 2.2529
          hpa_per_m2: 0.444
          p_healthy: 0.07612
          p_infested: 0.01411
          cm: 0.1563
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.6385
          p_infested: 0.03373
          cm: 0.0502
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 72
          area_m2: 1.7141
          hpa_per_m2: 42.004
          p_healthy: 2.957e-12
          p_infested: 0.004643
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 2.4739
          hpa_per_m2: 17.786
          p_healthy: 1.701e-06
          p_infested: 0.00578
          cm: 0.9997
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 112
          area_m2: 2.1456
          hpa_per_m2: 52.2
          p_healthy: 4.655e-121
          p_infested: 0.002963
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
          p_healthy: 0.4835
          p_infested: 0.01776
          cm: 0.0354
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 2.8812
          hpa_per_m2: 7.636
          p_healthy: 0.000736
          p_infested: 0.006785
          cm: 0.9021
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 56
          area_m2: 1.2606
          hpa_per_m2: 44.423
          p_healthy: 5.826e-69
          p_infested: 0.005969
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 216
          area_m2: 1.6469
          hpa_per_m2: 131.152
          p_healthy: 1.711e-236
          p_infested: 0.0007488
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
          p_healthy: 0.9594
          p_infested: 0.01537
          cm: 0.0158
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.98
          p_infested: 0.02729
          cm: 0.0271
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 2.4751
          hpa_per_m2: 0.404
          p_healthy: 0.1769
          p_infested: 0.01303
          cm: 0.0686
          state: healthy
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 20
          area_m2: 1.723
          hpa_per_m2: 11.608
          p_healthy: 3.063e-18
          p_infested: 0.009877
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
          p_healthy: 0.9374
          p_infested: 0.02707
          cm: 0.0281
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 3
          area_m2: 1.2738
          hpa_per_m2: 2.355
          p_healthy: 2.12e-05
          p_infested: 0.01957
          cm: 0.9989
          state: infested
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.9643
          p_infested: 0.01607
          cm: 0.0164
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.9005
          p_infested: 0.01717
          cm: 0.0187
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 53
          area_m2: 2.3225
          hpa_per_m2: 22.821
          p_healthy: 3.618e-08
          p_infested: 0.005397
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 188
          area_m2: 1.3258
          hpa_per_m2: 141.801
          p_healthy: 6.34e-33
          p_infested: 0.0007515
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 359
          area_m2: 1.8904
          hpa_per_m2: 189.904
          p_healthy: 0.0
          p_infested: 0.0002011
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
          p_healthy: 0.965
          p_infested: 0.01609
          cm: 0.0164
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 382
          area_m2: 2.4564
          hpa_per_m2: 155.513
          p_healthy: 5.743e-39
          p_infested: 0.0003069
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
          p_healthy: 0.9626
          p_infested: 0.01563
          cm: 0.016
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.0425
          hpa_per_m2: 0.959
          p_healthy: 0.1892
          p_infested: 0.02686
          cm: 0.1243
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 44
          area_m2: 2.1569
          hpa_per_m2: 20.4
          p_healthy: 2.083e-51
          p_infested: 0.00618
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
          p_healthy: 0.905
          p_infested: 0.01302
          cm: 0.0142
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 120
          area_m2: 0.8244
          hpa_per_m2: 145.552
          p_healthy: 3.335e-170
          p_infested: 0.001126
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
          p_healthy: 0.002552
          p_infested: 0.01092
          cm: 0.8106
          state: infested
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.967
          p_infested: 0.01672
          cm: 0.017
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.977
          p_infested: 0.0251
          cm: 0.025
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.9609
          p_infested: 0.02002
          cm: 0.0204
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.9773
          p_infested: 0.02508
          cm: 0.025
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 3.0653
          hpa_per_m2: 0.979
          p_healthy: 0.07269
          p_infested: 0.009515
          cm: 0.1157
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 287
          area_m2: 1.8322
          hpa_per_m2: 156.64
          p_healthy: 4.506e-301
          p_infested: 0.0004029
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 1.8725
          hpa_per_m2: 4.272
          p_healthy: 0.01008
          p_infested: 0.01199
          cm: 0.5433
          state: unknown
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 10
          area_m2: 1.4226
          hpa_per_m2: 7.03
          p_healthy: 7.105e-11
          p_infested: 0.01394
          cm: 1.0
          state: infested
  fusion:
    min_hole_score: 0.6
    folded-normal:
      healthy:
        c: 0.01758437835431972
        loc: -2.1037721611191896e-09
        scale: 1.0178790513454807
      infested:
        c: 0.0007331541795679774
        loc: 1.6509999997370257
        scale: 71.3884505342236
    poisson-gamma:
      healthy:
        shape: 1.1538854770278317
        rate_m2: 18.053653195973983
        mean_per_m2: 0.06391423744005183
      infested:
        shape: 0.9104501784962443
        rate_m2: 0.01714975375703028
        mean_per_m2: 53.08823621581267
      sun_gain: 3.0
      sun_cap_pct: 1.0
    fitted:
      date: '2026-12-12'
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
        '0.0': 0.10816
        '0.3': 0.10816
        '0.35': 0.10816
        '0.4': 0.10816
        '0.45': 0.10816
        '0.5': 0.10816
        '0.55': 0.10816
        '0.6': 0.10769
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
      holes: 1
      hpa_per_m2: 0.2766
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
      holes: 27
      hpa_per_m2: 19.9265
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
      holes: 98
      hpa_per_m2: 34.3114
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
      holes: 10
      hpa_per_m2: 5.8892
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
      holes: 9
      hpa_per_m2: 4.3452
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
      holes: 51
      hpa_per_m2: 23.8171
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
      holes: 2
      hpa_per_m2: 2.0204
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
      holes: 32
      hpa_per_m2: 16.3539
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
      holes: 111
      hpa_per_m2: 98.9692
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
      holes: 81
      hpa_per_m2: 41.2501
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
      holes: 98
      hpa_per_m2: 55.3104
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
      holes: 1
      hpa_per_m2: 0.3254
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
      holes: 172
      hpa_per_m2: 90.704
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
      holes: 104
      hpa_per_m2: 45.1132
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
      holes: 24
      hpa_per_m2: 6.5955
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
      holes: 1
      hpa_per_m2: 0.463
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
      holes: 48
      hpa_per_m2: 30.4593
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
      holes: 236
      hpa_per_m2: 105.9823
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
      holes: 75
      hpa_per_m2: 45.7972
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
      holes: 3
      hpa_per_m2: 0.724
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
      holes: 2
      hpa_per_m2: 0.6478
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
      holes: 100
      hpa_per_m2: 71.6811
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
      holes: 4
      hpa_per_m2: 1.3687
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
      holes: 7
      hpa_per_m2: 5.2251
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
      holes: 115
      hpa_per_m2: 117.3074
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
      holes: 3
      hpa_per_m2: 1.8197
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
      holes: 174
      hpa_per_m2: 65.9462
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
      holes: 4
      hpa_per_m2: 2.3991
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
      holes: 6
      hpa_per_m2: 2.5879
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
      holes: 50
      hpa_per_m2: 47.3935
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
      holes: 27
      hpa_per_m2: 15.8492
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
      holes: 166
      hpa_per_m2: 161.8118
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
      holes: 77
      hpa_per_m2: 41.425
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
      holes: 65
      hpa_per_m2: 23.9725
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
      holes: 36
      hpa_per_m2: 18.1384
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
      holes: 187
      hpa_per_m2: 85.5108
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
      holes: 108
      hpa_per_m2: 40.9168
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
      holes: 73
      hpa_per_m2: 43.8548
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
      holes: 49
      hpa_per_m2: 22.4858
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
      holes: 65
      hpa_per_m2: 39.4001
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
      holes: 216
      hpa_per_m2: 110.1843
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
      holes: 1
      hpa_per_m2: 0.6144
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
      holes: 54
      hpa_per_m2: 23.42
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
      holes: 12
      hpa_per_m2: 3.3374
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
      holes: 2
      hpa_per_m2: 0.8552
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
      holes: 414
      hpa_per_m2: 188.1059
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
      holes: 1
      hpa_per_m2: 0.6012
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
      holes: 4
      hpa_per_m2: 1.039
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
      holes: 22
      hpa_per_m2: 22.5769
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
      holes: 40
      hpa_per_m2: 25.9214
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
      holes: 2
      hpa_per_m2: 0.6654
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
      holes: 1
      hpa_per_m2: 0.9849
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
      holes: 403
      hpa_per_m2: 127.3023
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
      holes: 232
      hpa_per_m2: 169.7809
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
      holes: 93
      hpa_per_m2: 93.4451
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
      holes: 32
      hpa_per_m2: 18.4666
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
      holes: 57
      hpa_per_m2: 19.0342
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
      holes: 1
      hpa_per_m2: 0.374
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
      holes: 238
      hpa_per_m2: 138.0534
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
      holes: 97
      hpa_per_m2: 84.4806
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
      holes: 4
      hpa_per_m2: 1.5104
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
      holes: 26
      hpa_per_m2: 13.0008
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
      holes: 491
      hpa_per_m2: 141.2126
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
      holes: 93
      hpa_per_m2: 39.9316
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
      holes: 6
      hpa_per_m2: 4.5726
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
          brier: 0.03628
          log_loss: 0.37502
          auc: 0.9738
          states:
            healthy->unknown: 2
            healthy->healthy: 38
            infested->infested: 37
            infested->unknown: 1
            infested->healthy: 2
          wrong: 2
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 40
            mean_cm: 0.0
            infested_fraction: 0.05
          - bin: 0.6-0.8
            trees: 3
            mean_cm: 0.6994
            infested_fraction: 0.3333
          - bin: 0.8-1.0
            trees: 37
            mean_cm: 0.9999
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
          brier: 0.03064
          log_loss: 0.07621
          auc: 1.0
          states:
            healthy->unknown: 2
            healthy->healthy: 10
            infested->infested: 16
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.6541
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 0.9999
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.09524
          log_loss: 1.31581
          auc: 0.9091
          states:
            infested->infested: 9
            healthy->healthy: 10
            infested->healthy: 2
          wrong: 2
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 12
            mean_cm: 0.0
            infested_fraction: 0.1667
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 0.9999
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.00442
          log_loss: 0.02359
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 6
            infested->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7899
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 3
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
          holes: 5
          area_m2: 1.5948
          hpa_per_m2: 3.135
          p_healthy: 0.006834
          p_infested: 0.01117
          cm: 0.6205
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.594
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 101
          area_m2: 0.9871
          hpa_per_m2: 102.321
          p_healthy: 0.0
          p_infested: 0.004135
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 96
          area_m2: 1.0948
          hpa_per_m2: 87.69
          p_healthy: 0.0
          p_infested: 0.005406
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 185
          area_m2: 2.0735
          hpa_per_m2: 89.222
          p_healthy: 0.0
          p_infested: 0.005267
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 34
          area_m2: 2.2127
          hpa_per_m2: 15.366
          p_healthy: 2.642e-50
          p_infested: 0.01097
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 188
          area_m2: 1.998
          hpa_per_m2: 94.093
          p_healthy: 0.0
          p_infested: 0.004833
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.6814
          hpa_per_m2: 1.19
          p_healthy: 0.396
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.2595
          hpa_per_m2: 18.261
          p_healthy: 1.064e-70
          p_infested: 0.01088
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 42
          area_m2: 1.145
          hpa_per_m2: 36.682
          p_healthy: 9.332e-283
          p_infested: 0.009909
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.8959
          hpa_per_m2: 0.527
          p_healthy: 0.6853
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 0.002972
          p_infested: 0.01117
          cm: 0.7899
          state: unknown
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 344
          area_m2: 2.3556
          hpa_per_m2: 146.032
          p_healthy: 0.0
          p_infested: 0.001446
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 1.4523
          hpa_per_m2: 13.771
          p_healthy: 1.445e-40
          p_infested: 0.01102
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.1858
          hpa_per_m2: 18.552
          p_healthy: 5.993e-73
          p_infested: 0.01087
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 245
          area_m2: 0.9816
          hpa_per_m2: 249.584
          p_healthy: 0.0
          p_infested: 2.686e-05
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 119
          area_m2: 2.657
          hpa_per_m2: 44.788
          p_healthy: 0.0
          p_infested: 0.009312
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 125
          area_m2: 1.6118
          hpa_per_m2: 77.554
          p_healthy: 0.0
          p_infested: 0.006351
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.933
          hpa_per_m2: 1.035
          p_healthy: 0.4676
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 104
          area_m2: 1.8602
          hpa_per_m2: 55.908
          p_healthy: 0.0
          p_infested: 0.008373
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 2.1642
          hpa_per_m2: 11.552
          p_healthy: 8.625e-29
          p_infested: 0.01107
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 1.4544
          hpa_per_m2: 4.813
          p_healthy: 1.098e-05
          p_infested: 0.01117
          cm: 0.999
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.9919
          hpa_per_m2: 0.502
          p_healthy: 0.694
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 93
          area_m2: 3.3976
          hpa_per_m2: 27.373
          p_healthy: 8.07e-158
          p_infested: 0.01047
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 525
          area_m2: 2.2774
          hpa_per_m2: 230.524
          p_healthy: 0.0
          p_infested: 6.551e-05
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 1.3358
          hpa_per_m2: 14.972
          p_healthy: 8.489e-48
          p_infested: 0.01098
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 97
          area_m2: 1.1399
          hpa_per_m2: 85.093
          p_healthy: 0.0
          p_infested: 0.005645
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 71
          area_m2: 2.4741
          hpa_per_m2: 28.697
          p_healthy: 2.227e-173
          p_infested: 0.0104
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 86
          area_m2: 1.7141
          hpa_per_m2: 50.172
          p_healthy: 0.0
          p_infested: 0.008872
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 52
          area_m2: 2.4739
          hpa_per_m2: 21.02
          p_healthy: 2.092e-93
          p_infested: 0.01077
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 153
          area_m2: 2.1456
          hpa_per_m2: 71.309
          p_healthy: 0.0
          p_infested: 0.006943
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 2.8812
          hpa_per_m2: 8.677
          p_healthy: 1.316e-16
          p_infested: 0.01112
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 70
          area_m2: 1.2606
          hpa_per_m2: 55.529
          p_healthy: 0.0
          p_infested: 0.008407
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 263
          area_m2: 1.6469
          hpa_per_m2: 159.69
          p_healthy: 0.0
          p_infested: 0.0009641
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 2.4751
          hpa_per_m2: 3.232
          p_healthy: 0.005073
          p_infested: 0.01117
          cm: 0.6877
          state: unknown
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 27
          area_m2: 1.723
          hpa_per_m2: 15.67
          p_healthy: 2.782e-52
          p_infested: 0.01096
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
          p_healthy: 0.7837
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
          p_healthy: 0.2386
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 63
          area_m2: 2.3225
          hpa_per_m2: 27.126
          p_healthy: 5.227e-155
          p_infested: 0.01049
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 208
          area_m2: 1.3258
          hpa_per_m2: 156.886
          p_healthy: 0.0
          p_infested: 0.001051
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 420
          area_m2: 1.8904
          hpa_per_m2: 222.172
          p_healthy: 0.0
          p_infested: 9.468e-05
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 428
          area_m2: 2.4564
          hpa_per_m2: 174.24
          p_healthy: 0.0
          p_infested: 0.0006014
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 63
          area_m2: 2.1569
          hpa_per_m2: 29.209
          p_healthy: 1.379e-179
          p_infested: 0.01037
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 123
          area_m2: 0.8244
          hpa_per_m2: 149.191
          p_healthy: 0.0
          p_infested: 0.001321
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
          p_healthy: 0.61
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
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
          p_healthy: 0.7837
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 3.0653
          hpa_per_m2: 0.326
          p_healthy: 0.7445
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 392
          area_m2: 1.8322
          hpa_per_m2: 213.948
          p_healthy: 0.0
          p_infested: 0.0001343
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.8725
          hpa_per_m2: 4.806
          p_healthy: 1.132e-05
          p_infested: 0.01117
          cm: 0.999
          state: infested
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 18
          area_m2: 1.4226
          hpa_per_m2: 12.653
          p_healthy: 2.234e-34
          p_infested: 0.01104
          cm: 1.0
          state: infested
      poisson-gamma:
        all:
          trees: 80
          brier: 0.01166
          log_loss: 0.04741
          auc: 1.0
          states:
            healthy->unknown: 2
            healthy->healthy: 38
            infested->infested: 37
            infested->unknown: 3
          wrong: 0
          unknown: 5
          reliability:
          - bin: 0.0-0.2
            trees: 38
            mean_cm: 0.0274
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2474
            infested_fraction: 0.3333
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.523
            infested_fraction: 1.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7549
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 37
            mean_cm: 0.9981
            infested_fraction: 1.0
        dappled:
          trees: 13
          brier: 0.00111
          log_loss: 0.02014
          auc: 1.0
          states:
            infested->infested: 5
            healthy->healthy: 8
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0318
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 28
          brier: 0.01274
          log_loss: 0.06147
          auc: 1.0
          states:
            healthy->unknown: 2
            healthy->healthy: 10
            infested->infested: 15
            infested->unknown: 1
          wrong: 0
          unknown: 3
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0482
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.2234
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.523
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 15
            mean_cm: 0.9954
            infested_fraction: 1.0
        overcast:
          trees: 21
          brier: 0.02664
          log_loss: 0.07889
          auc: 1.0
          states:
            infested->infested: 9
            healthy->healthy: 10
            infested->unknown: 2
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0154
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2952
            infested_fraction: 1.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7549
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 10
          brier: 0.0001
          log_loss: 0.00781
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 6
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0127
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9997
            infested_fraction: 1.0
        underexposed:
          trees: 8
          brier: 0.00018
          log_loss: 0.00938
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0186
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
          holes: 5
          area_m2: 1.5948
          hpa_per_m2: 3.135
          p_healthy: 0.04311
          p_infested: 0.01227
          cm: 0.2216
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3193
          hpa_per_m2: 0.758
          p_healthy: 0.2542
          p_infested: 0.01704
          cm: 0.0628
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 101
          area_m2: 0.9871
          hpa_per_m2: 102.321
          p_healthy: 1.627e-100
          p_infested: 0.002692
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 96
          area_m2: 1.0948
          hpa_per_m2: 87.69
          p_healthy: 3.089e-77
          p_infested: 0.003157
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
          p_healthy: 0.7986
          p_infested: 0.01088
          cm: 0.0134
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 185
          area_m2: 2.0735
          hpa_per_m2: 89.222
          p_healthy: 1.279e-177
          p_infested: 0.001623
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
          p_healthy: 0.7798
          p_infested: 0.006671
          cm: 0.0085
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.4055
          p_infested: 0.01623
          cm: 0.0385
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 34
          area_m2: 2.2127
          hpa_per_m2: 15.366
          p_healthy: 2.067e-32
          p_infested: 0.006283
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 188
          area_m2: 1.998
          hpa_per_m2: 94.093
          p_healthy: 6.661e-48
          p_infested: 0.001543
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
          p_healthy: 0.9011
          p_infested: 0.02195
          cm: 0.0238
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.7729
          p_infested: 0.01609
          cm: 0.0204
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.6814
          hpa_per_m2: 1.19
          p_healthy: 0.1559
          p_infested: 0.01299
          cm: 0.0769
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.2595
          hpa_per_m2: 18.261
          p_healthy: 1.858e-27
          p_infested: 0.01029
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 42
          area_m2: 1.145
          hpa_per_m2: 36.682
          p_healthy: 3.729e-43
          p_infested: 0.007772
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.8959
          hpa_per_m2: 0.527
          p_healthy: 0.1236
          p_infested: 0.01234
          cm: 0.0908
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 2.178e-05
          p_infested: 0.01635
          cm: 0.9987
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.8557
          p_infested: 0.01059
          cm: 0.0122
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 344
          area_m2: 2.3556
          hpa_per_m2: 146.032
          p_healthy: 1.749e-294
          p_infested: 0.000518
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 1.4523
          hpa_per_m2: 13.771
          p_healthy: 2.998e-07
          p_infested: 0.009894
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 22
          area_m2: 1.1858
          hpa_per_m2: 18.552
          p_healthy: 1.448e-06
          p_infested: 0.01086
          cm: 0.9999
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 245
          area_m2: 0.9816
          hpa_per_m2: 249.584
          p_healthy: 1.011e-81
          p_infested: 0.0002044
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
          p_healthy: 0.8284
          p_infested: 0.009261
          cm: 0.0111
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.8871
          p_infested: 0.01346
          cm: 0.0149
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.8951
          p_infested: 0.01438
          cm: 0.0158
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 119
          area_m2: 2.657
          hpa_per_m2: 44.788
          p_healthy: 1.357e-18
          p_infested: 0.002881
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
          p_healthy: 0.8154
          p_infested: 0.008383
          cm: 0.0102
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 125
          area_m2: 1.6118
          hpa_per_m2: 77.554
          p_healthy: 1.736e-129
          p_infested: 0.002579
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 1.933
          hpa_per_m2: 1.035
          p_healthy: 0.1548
          p_infested: 0.01148
          cm: 0.0691
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 104
          area_m2: 1.8602
          hpa_per_m2: 55.908
          p_healthy: 3.674e-20
          p_infested: 0.003331
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 2.1642
          hpa_per_m2: 11.552
          p_healthy: 4.736e-05
          p_infested: 0.00703
          cm: 0.9933
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 7
          area_m2: 1.4544
          hpa_per_m2: 4.813
          p_healthy: 2.173e-08
          p_infested: 0.0126
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.9919
          hpa_per_m2: 0.502
          p_healthy: 0.1641
          p_infested: 0.0118
          cm: 0.0671
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 93
          area_m2: 3.3976
          hpa_per_m2: 27.373
          p_healthy: 4.045e-74
          p_infested: 0.003173
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 525
          area_m2: 2.2774
          hpa_per_m2: 230.524
          p_healthy: 0.0
          p_infested: 0.0001214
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
          p_healthy: 0.8324
          p_infested: 0.008942
          cm: 0.0106
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.7693
          p_infested: 0.01115
          cm: 0.0143
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.8985
          p_infested: 0.01521
          cm: 0.0166
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 20
          area_m2: 1.3358
          hpa_per_m2: 14.972
          p_healthy: 1.576e-06
          p_infested: 0.01045
          cm: 0.9998
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 0.2901
          p_infested: 0.01349
          cm: 0.0444
          state: healthy
        - campaign: test_225
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 97
          area_m2: 1.1399
          hpa_per_m2: 85.093
          p_healthy: 2.999e-89
          p_infested: 0.003178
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
          p_healthy: 0.3147
          p_infested: 0.009583
          cm: 0.0296
          state: healthy
        - campaign: test_225
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 71
          area_m2: 2.4741
          hpa_per_m2: 28.697
          p_healthy: 8.564e-12
          p_infested: 0.004236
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
          p_healthy: 0.9372
          p_infested: 0.02582
          cm: 0.0268
          state: healthy
        - campaign: test_225
          tree_id: tree_04
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.2529
          hpa_per_m2: 0.0
          p_healthy: 0.822
          p_infested: 0.0117
          cm: 0.014
          state: healthy
        - campaign: test_225
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 0.9733
          hpa_per_m2: 0.0
          p_healthy: 0.6139
          p_infested: 0.0249
          cm: 0.039
          state: healthy
        - campaign: test_225
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 86
          area_m2: 1.7141
          hpa_per_m2: 50.172
          p_healthy: 2.114e-18
          p_infested: 0.004024
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_07
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 52
          area_m2: 2.4739
          hpa_per_m2: 21.02
          p_healthy: 1.102e-09
          p_infested: 0.004966
          cm: 1.0
          state: infested
        - campaign: test_225
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 153
          area_m2: 2.1456
          hpa_per_m2: 71.309
          p_healthy: 1.055e-141
          p_infested: 0.002174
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
          p_healthy: 0.3389
          p_infested: 0.01261
          cm: 0.0359
          state: healthy
        - campaign: test_226
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 25
          area_m2: 2.8812
          hpa_per_m2: 8.677
          p_healthy: 0.0003797
          p_infested: 0.0057
          cm: 0.9375
          state: infested
        - campaign: test_226
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 70
          area_m2: 1.2606
          hpa_per_m2: 55.529
          p_healthy: 9.132e-78
          p_infested: 0.00494
          cm: 1.0
          state: infested
        - campaign: test_226
          tree_id: tree_02
          truth: infested
          lighting: overcast
          images: 4
          holes: 263
          area_m2: 1.6469
          hpa_per_m2: 159.69
          p_healthy: 9.765e-262
          p_infested: 0.0005829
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
          p_healthy: 0.8554
          p_infested: 0.01082
          cm: 0.0125
          state: healthy
        - campaign: test_226
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.2507
          hpa_per_m2: 0.0
          p_healthy: 0.9228
          p_infested: 0.01989
          cm: 0.0211
          state: healthy
        - campaign: test_226
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 8
          area_m2: 2.4751
          hpa_per_m2: 3.232
          p_healthy: 0.02724
          p_infested: 0.007922
          cm: 0.2253
          state: unknown
        - campaign: test_226
          tree_id: tree_06
          truth: infested
          lighting: dappled
          images: 4
          holes: 27
          area_m2: 1.723
          hpa_per_m2: 15.67
          p_healthy: 7.368e-25
          p_infested: 0.007997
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
          p_healthy: 0.8886
          p_infested: 0.01972
          cm: 0.0217
          state: healthy
        - campaign: test_226
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 2
          area_m2: 1.2738
          hpa_per_m2: 1.57
          p_healthy: 0.005378
          p_infested: 0.01656
          cm: 0.7549
          state: unknown
        - campaign: test_226
          tree_id: tree_09
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.3318
          hpa_per_m2: 0.0
          p_healthy: 0.8654
          p_infested: 0.01134
          cm: 0.0129
          state: healthy
        - campaign: test_227
          tree_id: tree_00
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.1588
          hpa_per_m2: 0.0
          p_healthy: 0.8182
          p_infested: 0.01216
          cm: 0.0146
          state: healthy
        - campaign: test_227
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 63
          area_m2: 2.3225
          hpa_per_m2: 27.126
          p_healthy: 1.039e-14
          p_infested: 0.004657
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 208
          area_m2: 1.3258
          hpa_per_m2: 156.886
          p_healthy: 1.458e-52
          p_infested: 0.0007615
          cm: 1.0
          state: infested
        - campaign: test_227
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 420
          area_m2: 1.8904
          hpa_per_m2: 222.172
          p_healthy: 0.0
          p_infested: 0.0001696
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
          p_healthy: 0.8665
          p_infested: 0.01136
          cm: 0.0129
          state: healthy
        - campaign: test_227
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 428
          area_m2: 2.4564
          hpa_per_m2: 174.24
          p_healthy: 7.672e-73
          p_infested: 0.0003019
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
          p_healthy: 0.8608
          p_infested: 0.01101
          cm: 0.0126
          state: healthy
        - campaign: test_227
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.0425
          hpa_per_m2: 0.0
          p_healthy: 0.5226
          p_infested: 0.02341
          cm: 0.0429
          state: healthy
        - campaign: test_227
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 63
          area_m2: 2.1569
          hpa_per_m2: 29.209
          p_healthy: 7.649e-60
          p_infested: 0.004806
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
          p_healthy: 0.787
          p_infested: 0.009071
          cm: 0.0114
          state: healthy
        - campaign: test_228
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 123
          area_m2: 0.8244
          hpa_per_m2: 149.191
          p_healthy: 3.117e-158
          p_infested: 0.001406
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
          p_healthy: 0.01988
          p_infested: 0.008326
          cm: 0.2952
          state: unknown
        - campaign: test_228
          tree_id: tree_02
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.2273
          hpa_per_m2: 0.0
          p_healthy: 0.8723
          p_infested: 0.01182
          cm: 0.0134
          state: healthy
        - campaign: test_228
          tree_id: tree_03
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3807
          hpa_per_m2: 0.0
          p_healthy: 0.9142
          p_infested: 0.01819
          cm: 0.0195
          state: healthy
        - campaign: test_228
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8021
          hpa_per_m2: 0.0
          p_healthy: 0.8808
          p_infested: 0.01431
          cm: 0.016
          state: healthy
        - campaign: test_228
          tree_id: tree_05
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3818
          hpa_per_m2: 0.0
          p_healthy: 0.9146
          p_infested: 0.01818
          cm: 0.0195
          state: healthy
        - campaign: test_228
          tree_id: tree_06
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 3.0653
          hpa_per_m2: 0.326
          p_healthy: 0.177
          p_infested: 0.008019
          cm: 0.0434
          state: healthy
        - campaign: test_228
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 392
          area_m2: 1.8322
          hpa_per_m2: 213.948
          p_healthy: 0.0
          p_infested: 0.0002021
          cm: 1.0
          state: infested
        - campaign: test_228
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.8725
          hpa_per_m2: 4.806
          p_healthy: 0.008959
          p_infested: 0.009824
          cm: 0.523
          state: unknown
        - campaign: test_228
          tree_id: tree_09
          truth: infested
          lighting: underexposed
          images: 4
          holes: 18
          area_m2: 1.4226
          hpa_per_m2: 12.653
          p_healthy: 1.546e-18
          p_infested: 0.01037
          cm: 1.0
          state: infested
