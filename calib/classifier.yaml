# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5) and Gamma hole-rate distributions
# (poisson-gamma) for healthy and infested trees, the training trees, and held-out scores.
format: barkscan-classifier
version: 1
detectors:
  mser:
    min_hole_score: 0.4
    folded-normal:
      healthy:
        c: 0.04455423880465936
        loc: -3.183208561189913e-10
        scale: 10.393708178281216
      infested:
        c: 0.0018358169952270849
        loc: 4.827899999976962
        scale: 48.56832800452109
    poisson-gamma:
      healthy:
        shape: 1.1009464306219297
        rate_m2: 1.2308955655953688
        mean_per_m2: 0.8944271645738
      infested:
        shape: 0.8410635452275729
        rate_m2: 0.021877010308795745
        mean_per_m2: 38.44508611349969
      sun_gain: 1.5
    fitted:
      date: '2026-12-12'
      detector: mser
      segmentation_model: trunk-lraspp-mnv3.onnx
      train_campaigns:
      - train_121
      - train_122
      - train_123
      heldout_campaigns:
      - test_221
      - test_222
      min_hole_score_loo_log_loss:
        '0.0': 0.18684
        '0.3': 0.18684
        '0.35': 0.18684
        '0.4': 0.18684
        '0.45': 0.1922
        '0.5': 0.18833
        '0.55': 0.36658
        '0.6': 0.44726
      train_trees:
        healthy: 15
        infested: 15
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
      holes: 3
      hpa_per_m2: 0.8298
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
      holes: 25
      hpa_per_m2: 18.4505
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
      holes: 12
      hpa_per_m2: 10.167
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
      holes: 83
      hpa_per_m2: 29.0596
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
      holes: 43
      hpa_per_m2: 25.3237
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
      holes: 10
      hpa_per_m2: 4.8279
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
      holes: 2
      hpa_per_m2: 0.9926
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
      holes: 32
      hpa_per_m2: 32.3272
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
      holes: 31
      hpa_per_m2: 16.7986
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
      holes: 33
      hpa_per_m2: 16.8649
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
      holes: 96
      hpa_per_m2: 85.595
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
      holes: 3
      hpa_per_m2: 1.1969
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
      holes: 83
      hpa_per_m2: 42.2686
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
      holes: 1
      hpa_per_m2: 0.5662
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
      holes: 189
      hpa_per_m2: 99.669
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
      holes: 87
      hpa_per_m2: 37.739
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
      holes: 21
      hpa_per_m2: 5.7711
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
      holes: 21
      hpa_per_m2: 9.724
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
      holes: 2
      hpa_per_m2: 1.4053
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
      holes: 259
      hpa_per_m2: 116.3111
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
      holes: 63
      hpa_per_m2: 38.4697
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
      holes: 23
      hpa_per_m2: 5.5504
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
      holes: 24
      hpa_per_m2: 7.7733
    evaluation:
      folded-normal:
        all:
          trees: 20
          brier: 0.12292
          log_loss: 0.89603
          auc: 0.905
          states:
            healthy->unknown: 3
            healthy->healthy: 7
            infested->infested: 6
            infested->unknown: 3
            infested->healthy: 1
          wrong: 1
          unknown: 6
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0
            infested_fraction: 0.125
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2562
            infested_fraction: 0.3333
          - bin: 0.4-0.6
            trees: 3
            mean_cm: 0.502
            infested_fraction: 0.6667
          - bin: 0.8-1.0
            trees: 6
            mean_cm: 0.9888
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.0009
          log_loss: 0.01385
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 2
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9777
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.11415
          log_loss: 0.34544
          auc: 0.875
          states:
            healthy->unknown: 3
            healthy->healthy: 1
            infested->infested: 1
            infested->unknown: 1
          wrong: 0
          unknown: 4
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.2411
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5078
            infested_fraction: 0.5
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.25635
          log_loss: 0.6544
          auc: 1.0
          states:
            infested->unknown: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2864
            infested_fraction: 1.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4903
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.33333
          log_loss: 4.60517
          auc: 0.75
          states:
            infested->infested: 1
            healthy->healthy: 1
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.5
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 31
          area_m2: 1.5948
          hpa_per_m2: 19.438
          p_healthy: 0.01339
          p_infested: 0.0157
          cm: 0.5397
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 4
          area_m2: 1.3193
          hpa_per_m2: 3.032
          p_healthy: 0.0735
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 104
          area_m2: 0.9871
          hpa_per_m2: 105.36
          p_healthy: 4.114e-24
          p_infested: 0.001928
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 81
          area_m2: 1.0948
          hpa_per_m2: 73.988
          p_healthy: 7.99e-13
          p_infested: 0.00596
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 2
          area_m2: 2.4426
          hpa_per_m2: 0.819
          p_healthy: 0.07645
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 181
          area_m2: 2.0735
          hpa_per_m2: 87.293
          p_healthy: 3.958e-17
          p_infested: 0.003887
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 1
          area_m2: 4.1905
          hpa_per_m2: 0.239
          p_healthy: 0.07667
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.5672
          hpa_per_m2: 6.381
          p_healthy: 0.06354
          p_infested: 0.01642
          cm: 0.2053
          state: unknown
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 26
          area_m2: 2.2127
          hpa_per_m2: 11.751
          p_healthy: 0.04053
          p_infested: 0.01626
          cm: 0.2864
          state: unknown
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 189
          area_m2: 1.998
          hpa_per_m2: 94.594
          p_healthy: 8.578e-20
          p_infested: 0.002977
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
          p_healthy: 0.07669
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
          p_healthy: 0.07655
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 19
          area_m2: 1.6814
          hpa_per_m2: 11.3
          p_healthy: 0.04252
          p_infested: 0.01628
          cm: 0.2769
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.2595
          hpa_per_m2: 18.261
          p_healthy: 0.01644
          p_infested: 0.01581
          cm: 0.4903
          state: unknown
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 35
          area_m2: 1.145
          hpa_per_m2: 30.568
          p_healthy: 0.001024
          p_infested: 0.01428
          cm: 0.9331
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 4
          area_m2: 1.8959
          hpa_per_m2: 2.11
          p_healthy: 0.07513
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
          p_healthy: 0.0727
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.07669
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 319
          area_m2: 2.3556
          hpa_per_m2: 135.42
          p_healthy: 1.237e-38
          p_infested: 0.0004422
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.4523
          hpa_per_m2: 17.902
          p_healthy: 0.01745
          p_infested: 0.01584
          cm: 0.4759
          state: unknown
      poisson-gamma:
        all:
          trees: 20
          brier: 0.05213
          log_loss: 0.17676
          auc: 0.99
          states:
            healthy->unknown: 4
            infested->infested: 9
            healthy->healthy: 6
            infested->unknown: 1
          wrong: 0
          unknown: 5
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0938
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 4
            mean_cm: 0.322
            infested_fraction: 0.25
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5655
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 0.9903
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.00891
          log_loss: 0.06158
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 2
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.1413
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.10153
          log_loss: 0.33361
          auc: 1.0
          states:
            healthy->unknown: 4
            infested->infested: 2
          wrong: 0
          unknown: 4
          reliability:
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2983
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.5655
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9567
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.00118
          log_loss: 0.02073
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0596
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9996
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.12395
          log_loss: 0.33111
          auc: 1.0
          states:
            infested->infested: 1
            healthy->healthy: 1
            infested->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0574
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3929
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.00446
          log_loss: 0.05674
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0816
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 31
          area_m2: 1.5948
          hpa_per_m2: 19.438
          p_healthy: 0.006965
          p_infested: 0.009064
          cm: 0.5655
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 4
          area_m2: 1.3193
          hpa_per_m2: 3.032
          p_healthy: 0.08252
          p_infested: 0.02068
          cm: 0.2004
          state: unknown
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 104
          area_m2: 0.9871
          hpa_per_m2: 105.36
          p_healthy: 3.273e-29
          p_infested: 0.001738
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 81
          area_m2: 1.0948
          hpa_per_m2: 73.988
          p_healthy: 5.795e-20
          p_infested: 0.003267
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 2
          area_m2: 2.4426
          hpa_per_m2: 0.819
          p_healthy: 0.149
          p_infested: 0.0143
          cm: 0.0876
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 181
          area_m2: 2.0735
          hpa_per_m2: 87.293
          p_healthy: 1.647e-36
          p_infested: 0.001259
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 1
          area_m2: 4.1905
          hpa_per_m2: 0.239
          p_healthy: 0.1645
          p_infested: 0.01003
          cm: 0.0574
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 1.5672
          hpa_per_m2: 6.381
          p_healthy: 0.02943
          p_infested: 0.01455
          cm: 0.3309
          state: unknown
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 26
          area_m2: 2.2127
          hpa_per_m2: 11.751
          p_healthy: 6.192e-06
          p_infested: 0.008383
          cm: 0.9993
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 189
          area_m2: 1.998
          hpa_per_m2: 94.594
          p_healthy: 1.58e-12
          p_infested: 0.0011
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
          p_healthy: 0.4394
          p_infested: 0.03591
          cm: 0.0755
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.5829
          hpa_per_m2: 0.632
          p_healthy: 0.2174
          p_infested: 0.02238
          cm: 0.0933
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 19
          area_m2: 1.6814
          hpa_per_m2: 11.3
          p_healthy: 0.01955
          p_infested: 0.01117
          cm: 0.3637
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 23
          area_m2: 1.2595
          hpa_per_m2: 18.261
          p_healthy: 1.249e-07
          p_infested: 0.01186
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
          p_healthy: 3.788e-10
          p_infested: 0.009202
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 4
          area_m2: 1.8959
          hpa_per_m2: 2.11
          p_healthy: 0.06687
          p_infested: 0.01562
          cm: 0.1893
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 0.03485
          p_infested: 0.02256
          cm: 0.3929
          state: unknown
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.2896
          p_infested: 0.01835
          cm: 0.0596
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 319
          area_m2: 2.3556
          hpa_per_m2: 135.42
          p_healthy: 2.499e-54
          p_infested: 0.0003623
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.4523
          hpa_per_m2: 17.902
          p_healthy: 0.0009876
          p_infested: 0.01041
          cm: 0.9134
          state: infested
  yolov7:
    min_hole_score: 0.55
    folded-normal:
      healthy:
        c: 0.12523020607565105
        loc: -2.5680923227986063e-09
        scale: 0.9806397624086762
      infested:
        c: 0.15211750234881657
        loc: 1.9311999998841816
        scale: 49.77833401293076
    poisson-gamma:
      healthy:
        shape: 0.9906209338941412
        rate_m2: 5.770604447582966
        mean_per_m2: 0.17166675395834238
      infested:
        shape: 0.7140808571018873
        rate_m2: 0.019213722308563348
        mean_per_m2: 37.16514924250931
      sun_gain: 1.0
    fitted:
      date: '2026-12-12'
      detector: yolov7
      segmentation_model: trunk-lraspp-mnv3.onnx
      train_campaigns:
      - train_121
      - train_122
      - train_123
      heldout_campaigns:
      - test_221
      - test_222
      min_hole_score_loo_log_loss:
        '0.0': 0.30341
        '0.3': 0.21954
        '0.35': 0.14425
        '0.4': 0.11498
        '0.45': 0.09338
        '0.5': 0.11202
        '0.55': 0.09247
        '0.6': 0.13193
      train_trees:
        healthy: 15
        infested: 15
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
      holes: 19
      hpa_per_m2: 14.0224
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
      holes: 90
      hpa_per_m2: 31.5105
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
      holes: 11
      hpa_per_m2: 6.4781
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
      holes: 57
      hpa_per_m2: 26.6191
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
      holes: 3
      hpa_per_m2: 3.0307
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
      holes: 1
      hpa_per_m2: 0.5419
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
      holes: 27
      hpa_per_m2: 13.7986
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
      holes: 108
      hpa_per_m2: 96.2944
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
      holes: 93
      hpa_per_m2: 52.4885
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
      holes: 170
      hpa_per_m2: 89.6493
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
      holes: 76
      hpa_per_m2: 32.9674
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
      holes: 15
      hpa_per_m2: 4.1222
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
      holes: 3
      hpa_per_m2: 1.3891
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
      holes: 250
      hpa_per_m2: 112.2694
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
      holes: 68
      hpa_per_m2: 41.5228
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
    evaluation:
      folded-normal:
        all:
          trees: 20
          brier: 0.00616
          log_loss: 0.02642
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 9
            infested->infested: 10
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 9
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3295
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 10
            mean_cm: 0.9879
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 2
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.01809
          log_loss: 0.06661
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 3
            infested->infested: 2
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3295
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.00486
          log_loss: 0.0429
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9396
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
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
          p_healthy: 0.03225
          p_infested: 0.01584
          cm: 0.3295
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 105
          area_m2: 0.9871
          hpa_per_m2: 106.373
          p_healthy: 0.0
          p_infested: 0.001844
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
          p_infested: 0.005841
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 1
          area_m2: 2.4426
          hpa_per_m2: 0.409
          p_healthy: 0.7409
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 163
          area_m2: 2.0735
          hpa_per_m2: 78.612
          p_healthy: 0.0
          p_infested: 0.004971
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
          p_healthy: 0.8073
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
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 31
          area_m2: 2.2127
          hpa_per_m2: 14.01
          p_healthy: 1.18e-44
          p_infested: 0.0154
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 196
          area_m2: 1.998
          hpa_per_m2: 98.097
          p_healthy: 0.0
          p_infested: 0.002558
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
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 2
          area_m2: 1.5829
          hpa_per_m2: 1.264
          p_healthy: 0.3566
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
          p_healthy: 0.6736
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 27
          area_m2: 1.2595
          hpa_per_m2: 21.437
          p_healthy: 1.076e-103
          p_infested: 0.0147
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 40
          area_m2: 1.145
          hpa_per_m2: 34.935
          p_healthy: 9.107e-275
          p_infested: 0.01278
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
          p_healthy: 0.8073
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
          p_healthy: 0.002175
          p_infested: 0.01584
          cm: 0.8792
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 267
          area_m2: 2.3556
          hpa_per_m2: 113.345
          p_healthy: 0.0
          p_infested: 0.00137
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 23
          area_m2: 1.4523
          hpa_per_m2: 15.837
          p_healthy: 7.236e-57
          p_infested: 0.01525
          cm: 1.0
          state: infested
      poisson-gamma:
        all:
          trees: 20
          brier: 0.01389
          log_loss: 0.07192
          auc: 1.0
          states:
            healthy->unknown: 2
            healthy->healthy: 8
            infested->infested: 10
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0687
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.3422
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 10
            mean_cm: 0.9973
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.02186
          log_loss: 0.08913
          auc: 1.0
          states:
            infested->infested: 3
            healthy->unknown: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0483
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3271
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.02542
          log_loss: 0.12091
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 3
            infested->infested: 2
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.0901
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3572
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.00059
          log_loss: 0.01434
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0421
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.00067
          log_loss: 0.02133
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0355
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9863
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.00409
          log_loss: 0.05342
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0769
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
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
          p_healthy: 0.03726
          p_infested: 0.02071
          cm: 0.3572
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.6214
          p_infested: 0.0483
          cm: 0.0721
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 105
          area_m2: 0.9871
          hpa_per_m2: 106.373
          p_healthy: 1.494e-79
          p_infested: 0.001618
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
          p_healthy: 8.356e-57
          p_infested: 0.00306
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 1
          area_m2: 2.4426
          hpa_per_m2: 0.409
          p_healthy: 0.2191
          p_infested: 0.02215
          cm: 0.0918
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 163
          area_m2: 2.0735
          hpa_per_m2: 78.612
          p_healthy: 8.836e-94
          p_infested: 0.001425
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
          p_healthy: 0.5794
          p_infested: 0.02131
          cm: 0.0355
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.417
          p_infested: 0.04278
          cm: 0.0931
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 31
          area_m2: 2.2127
          hpa_per_m2: 14.01
          p_healthy: 5.789e-18
          p_infested: 0.007502
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 196
          area_m2: 1.998
          hpa_per_m2: 98.097
          p_healthy: 1.476e-65
          p_infested: 0.0009561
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
          p_healthy: 0.8205
          p_infested: 0.05417
          cm: 0.0619
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 2
          area_m2: 1.5829
          hpa_per_m2: 1.264
          p_healthy: 0.05221
          p_infested: 0.02538
          cm: 0.3271
          state: unknown
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.6814
          hpa_per_m2: 0.595
          p_healthy: 0.2449
          p_infested: 0.02874
          cm: 0.105
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 27
          area_m2: 1.2595
          hpa_per_m2: 21.437
          p_healthy: 7.063e-21
          p_infested: 0.01009
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 40
          area_m2: 1.145
          hpa_per_m2: 34.935
          p_healthy: 1.102e-29
          p_infested: 0.007464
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
          p_healthy: 0.7367
          p_infested: 0.0374
          cm: 0.0483
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 1.1767
          hpa_per_m2: 3.399
          p_healthy: 0.0007127
          p_infested: 0.02522
          cm: 0.9725
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.6962
          p_infested: 0.03061
          cm: 0.0421
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 267
          area_m2: 2.3556
          hpa_per_m2: 113.345
          p_healthy: 9.991e-139
          p_infested: 0.0005811
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 23
          area_m2: 1.4523
          hpa_per_m2: 15.837
          p_healthy: 4.261e-11
          p_infested: 0.01062
          cm: 1.0
          state: infested
