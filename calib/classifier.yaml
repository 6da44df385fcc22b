# barkscan tree-classifier calibration, written by `barkscan calib classifier` (calib/fit_classifier.py).
# Per hole detector: folded-normal fits of hpa (thesis ch. 5) and Gamma hole-rate distributions
# (poisson-gamma) for healthy and infested trees, the training trees, and held-out scores.
format: barkscan-classifier
version: 1
detectors:
  mser:
    min_hole_score: 0.6
    folded-normal:
      healthy:
        c: 0.0013785739578863936
        loc: -2.561203980359203e-12
        scale: 0.5351897279710836
      infested:
        c: 0.04323370175713137
        loc: 0.4827999999342764
        scale: 15.234368783294515
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 1107.5737531472537
        mean_per_m2: 0.004514372054946341
      infested:
        shape: 0.5795958553144221
        rate_m2: 0.06506445003626178
        mean_per_m2: 8.908026656513675
      sun_gain: 2.0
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
      - test_223
      - test_224
      min_hole_score_loo_log_loss:
        '0.0': 0.21963
        '0.3': 0.21963
        '0.35': 0.21963
        '0.4': 0.21963
        '0.45': 0.17628
        '0.5': 0.17692
        '0.55': 0.12727
        '0.6': 0.11909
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
      holes: 1
      hpa_per_m2: 0.738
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
      holes: 17
      hpa_per_m2: 5.952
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
      holes: 5
      hpa_per_m2: 2.9446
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
      holes: 1
      hpa_per_m2: 0.4828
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
      holes: 10
      hpa_per_m2: 4.67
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
      holes: 8
      hpa_per_m2: 4.0885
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
      holes: 36
      hpa_per_m2: 32.0981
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
      holes: 11
      hpa_per_m2: 5.6019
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
      holes: 6
      hpa_per_m2: 3.3864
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
      holes: 47
      hpa_per_m2: 24.7854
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
      holes: 5
      hpa_per_m2: 2.1689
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
      holes: 2
      hpa_per_m2: 0.5496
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
      holes: 18
      hpa_per_m2: 11.4222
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
      holes: 92
      hpa_per_m2: 41.3151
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
      holes: 5
      hpa_per_m2: 3.0531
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
    evaluation:
      folded-normal:
        all:
          trees: 40
          brier: 0.07453
          log_loss: 0.21257
          auc: 1.0
          states:
            healthy->healthy: 20
            infested->infested: 16
            infested->healthy: 3
            infested->unknown: 1
          wrong: 3
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 23
            mean_cm: 0.0128
            infested_fraction: 0.1304
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2827
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 16
            mean_cm: 0.99
            infested_fraction: 1.0
        dappled:
          trees: 8
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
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
        direct_sun:
          trees: 14
          brier: 0.11323
          log_loss: 0.31892
          auc: 1.0
          states:
            healthy->healthy: 6
            infested->infested: 6
            infested->healthy: 2
          wrong: 2
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 8
            mean_cm: 0.0275
            infested_fraction: 0.25
          - bin: 0.8-1.0
            trees: 6
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 8
          brier: 0.10715
          log_loss: 0.32566
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 4
            infested->healthy: 1
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 5
            mean_cm: 0.0148
            infested_fraction: 0.2
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9987
            infested_fraction: 1.0
        overexposed:
          trees: 7
          brier: 0.07697
          log_loss: 0.20468
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 4
            infested->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2827
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9221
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
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 1.491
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 43
          area_m2: 0.9871
          hpa_per_m2: 43.562
          p_healthy: 0.0
          p_infested: 0.0009673
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 18
          area_m2: 1.0948
          hpa_per_m2: 16.442
          p_healthy: 1.693e-205
          p_infested: 0.03026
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 12
          area_m2: 2.0735
          hpa_per_m2: 5.787
          p_healthy: 6.039e-26
          p_infested: 0.04925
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
          p_healthy: 1.491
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 2.2127
          hpa_per_m2: 2.26
          p_healthy: 0.0002006
          p_infested: 0.05197
          cm: 0.9962
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 38
          area_m2: 1.998
          hpa_per_m2: 19.019
          p_healthy: 8.918e-275
          p_infested: 0.02499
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
          p_healthy: 1.491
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
          p_healthy: 1.491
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.2595
          hpa_per_m2: 3.176
          p_healthy: 3.367e-08
          p_infested: 0.05152
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 11
          area_m2: 1.145
          hpa_per_m2: 9.607
          p_healthy: 1.591e-70
          p_infested: 0.04375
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
          p_healthy: 1.491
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
          p_healthy: 0.009627
          p_infested: 0.05216
          cm: 0.8442
          state: infested
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 24
          area_m2: 2.3556
          hpa_per_m2: 10.188
          p_healthy: 3.016e-79
          p_infested: 0.04273
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.4523
          hpa_per_m2: 4.131
          p_healthy: 1.714e-13
          p_infested: 0.05085
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.1858
          hpa_per_m2: 7.59
          p_healthy: 3.193e-44
          p_infested: 0.04694
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 77
          area_m2: 0.9816
          hpa_per_m2: 78.441
          p_healthy: 0.0
          p_infested: 1.104e-07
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
          p_healthy: 1.491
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
          p_healthy: 1.491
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 34
          area_m2: 2.657
          hpa_per_m2: 12.796
          p_healthy: 1.074e-124
          p_infested: 0.03777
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 22
          area_m2: 1.6118
          hpa_per_m2: 13.649
          p_healthy: 8.491e-142
          p_infested: 0.03604
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.933
          hpa_per_m2: 0.0
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 1.8602
          hpa_per_m2: 23.654
          p_healthy: 0.0
          p_infested: 0.01649
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.1642
          hpa_per_m2: 0.924
          p_healthy: 0.3358
          p_infested: 0.0523
          cm: 0.1348
          state: healthy
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.4544
          hpa_per_m2: 0.688
          p_healthy: 0.6531
          p_infested: 0.05232
          cm: 0.0742
          state: healthy
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 3.3976
          hpa_per_m2: 1.177
          p_healthy: 0.1326
          p_infested: 0.05227
          cm: 0.2827
          state: unknown
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 79
          area_m2: 2.2774
          hpa_per_m2: 34.688
          p_healthy: 0.0
          p_infested: 0.004227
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
          p_healthy: 1.491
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
          p_healthy: 1.491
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
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3358
          hpa_per_m2: 0.749
          p_healthy: 0.5605
          p_infested: 0.05232
          cm: 0.0854
          state: healthy
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 1.491
          p_infested: 0.0
          cm: 0.0
          state: healthy
      poisson-gamma:
        all:
          trees: 40
          brier: 0.01846
          log_loss: 0.09926
          auc: 1.0
          states:
            healthy->healthy: 20
            infested->infested: 18
            infested->unknown: 2
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 20
            mean_cm: 0.1262
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5508
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 18
            mean_cm: 0.9961
            infested_fraction: 1.0
        dappled:
          trees: 8
          brier: 0.00751
          log_loss: 0.06521
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.1222
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 14
          brier: 0.03876
          log_loss: 0.15567
          auc: 1.0
          states:
            healthy->healthy: 6
            infested->infested: 6
            infested->unknown: 2
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.1514
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 2
            mean_cm: 0.5508
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 6
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 8
          brier: 0.00637
          log_loss: 0.06548
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.1067
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 0.9826
            infested_fraction: 1.0
        overexposed:
          trees: 7
          brier: 0.00688
          log_loss: 0.06552
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.1081
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9999
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.01224
          log_loss: 0.09563
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.1333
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
          holes: 0
          area_m2: 1.5948
          hpa_per_m2: 0.0
          p_healthy: 0.8694
          p_infested: 0.153
          cm: 0.1496
          state: healthy
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.3193
          hpa_per_m2: 0.0
          p_healthy: 0.954
          p_infested: 0.17
          cm: 0.1512
          state: healthy
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 43
          area_m2: 0.9871
          hpa_per_m2: 43.562
          p_healthy: 1.068e-117
          p_infested: 0.001708
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 18
          area_m2: 1.0948
          hpa_per_m2: 16.442
          p_healthy: 6.874e-46
          p_infested: 0.01276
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
          p_healthy: 0.9853
          p_infested: 0.1204
          cm: 0.1089
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 12
          area_m2: 2.0735
          hpa_per_m2: 5.787
          p_healthy: 5.941e-30
          p_infested: 0.02065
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
          p_healthy: 0.9809
          p_infested: 0.08865
          cm: 0.0829
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.5672
          hpa_per_m2: 0.0
          p_healthy: 0.7214
          p_infested: 0.1545
          cm: 0.1764
          state: healthy
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 5
          area_m2: 2.2127
          hpa_per_m2: 2.26
          p_healthy: 4.818e-12
          p_infested: 0.03555
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 38
          area_m2: 1.998
          hpa_per_m2: 19.019
          p_healthy: 3.61e-67
          p_infested: 0.005605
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
          p_healthy: 0.9934
          p_infested: 0.1859
          cm: 0.1577
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.5829
          hpa_per_m2: 0.0
          p_healthy: 0.9866
          p_infested: 0.1536
          cm: 0.1347
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.6814
          hpa_per_m2: 0.0
          p_healthy: 0.824
          p_infested: 0.1485
          cm: 0.1527
          state: healthy
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 4
          area_m2: 1.2595
          hpa_per_m2: 3.176
          p_healthy: 1.273e-10
          p_infested: 0.05021
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 11
          area_m2: 1.145
          hpa_per_m2: 9.607
          p_healthy: 8.151e-29
          p_infested: 0.02348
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
          p_healthy: 0.9896
          p_infested: 0.1389
          cm: 0.1231
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 2
          area_m2: 1.1767
          hpa_per_m2: 1.7
          p_healthy: 1.812e-05
          p_infested: 0.07441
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
          p_healthy: 0.9884
          p_infested: 0.1184
          cm: 0.107
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 24
          area_m2: 2.3556
          hpa_per_m2: 10.188
          p_healthy: 4.388e-59
          p_infested: 0.01087
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 6
          area_m2: 1.4523
          hpa_per_m2: 4.131
          p_healthy: 4.631e-11
          p_infested: 0.03717
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 9
          area_m2: 1.1858
          hpa_per_m2: 7.59
          p_healthy: 9.517e-12
          p_infested: 0.02839
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 77
          area_m2: 0.9816
          hpa_per_m2: 78.441
          p_healthy: 2.408e-138
          p_infested: 0.0001492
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
          p_healthy: 0.9861
          p_infested: 0.1089
          cm: 0.0995
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.9912
          p_infested: 0.1375
          cm: 0.1218
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.9919
          p_infested: 0.1433
          cm: 0.1263
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 34
          area_m2: 2.657
          hpa_per_m2: 12.796
          p_healthy: 2.018e-42
          p_infested: 0.007423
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
          p_healthy: 0.9847
          p_infested: 0.1023
          cm: 0.0941
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 22
          area_m2: 1.6118
          hpa_per_m2: 13.649
          p_healthy: 4.037e-58
          p_infested: 0.01123
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_08
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.933
          hpa_per_m2: 0.0
          p_healthy: 0.8496
          p_infested: 0.1374
          cm: 0.1392
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 1.8602
          hpa_per_m2: 23.654
          p_healthy: 9.424e-51
          p_infested: 0.004086
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 2
          area_m2: 2.1642
          hpa_per_m2: 0.924
          p_healthy: 0.04838
          p_infested: 0.05563
          cm: 0.5348
          state: unknown
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.4544
          hpa_per_m2: 0.688
          p_healthy: 0.006676
          p_infested: 0.08934
          cm: 0.9305
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.9919
          hpa_per_m2: 0.0
          p_healthy: 0.9861
          p_infested: 0.1351
          cm: 0.1205
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 4
          area_m2: 3.3976
          hpa_per_m2: 1.177
          p_healthy: 6.41e-09
          p_infested: 0.03262
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 79
          area_m2: 2.2774
          hpa_per_m2: 34.688
          p_healthy: 4.276e-188
          p_infested: 0.0014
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
          p_healthy: 0.9862
          p_infested: 0.1066
          cm: 0.0975
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 2.3774
          hpa_per_m2: 0.0
          p_healthy: 0.9836
          p_infested: 0.1223
          cm: 0.1106
          state: healthy
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.9922
          p_infested: 0.1484
          cm: 0.1301
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 1
          area_m2: 1.3358
          hpa_per_m2: 0.749
          p_healthy: 0.07132
          p_infested: 0.09329
          cm: 0.5667
          state: unknown
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.9245
          hpa_per_m2: 0.0
          p_healthy: 0.851
          p_infested: 0.1377
          cm: 0.1393
          state: healthy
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
      - test_223
      - test_224
      min_hole_score_loo_log_loss:
        '0.0': 0.11498
        '0.3': 0.11498
        '0.35': 0.11498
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
          trees: 40
          brier: 0.00308
          log_loss: 0.01321
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 19
            infested->infested: 20
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 19
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3295
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 20
            mean_cm: 0.994
            infested_fraction: 1.0
        dappled:
          trees: 8
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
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
        direct_sun:
          trees: 14
          brier: 0.00775
          log_loss: 0.02855
          auc: 1.0
          states:
            healthy->unknown: 1
            healthy->healthy: 5
            infested->infested: 8
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 5
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3295
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 8
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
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
        overexposed:
          trees: 7
          brier: 0.00208
          log_loss: 0.01839
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9597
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
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.1858
          hpa_per_m2: 21.926
          p_healthy: 1.868e-108
          p_infested: 0.01464
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 256
          area_m2: 0.9816
          hpa_per_m2: 260.789
          p_healthy: 0.0
          p_infested: 2.828e-08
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
          p_healthy: 0.8073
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
          p_healthy: 0.8073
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
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 112
          area_m2: 2.657
          hpa_per_m2: 42.153
          p_healthy: 0.0
          p_infested: 0.01152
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
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 124
          area_m2: 1.6118
          hpa_per_m2: 76.933
          p_healthy: 0.0
          p_infested: 0.005227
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
          p_healthy: 0.4667
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 112
          area_m2: 1.8602
          hpa_per_m2: 60.209
          p_healthy: 0.0
          p_infested: 0.008111
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 21
          area_m2: 2.1642
          hpa_per_m2: 9.703
          p_healthy: 8.282e-22
          p_infested: 0.01566
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 8
          area_m2: 1.4544
          hpa_per_m2: 5.501
          p_healthy: 1.493e-07
          p_infested: 0.0158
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
          p_healthy: 0.7096
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 68
          area_m2: 3.3976
          hpa_per_m2: 20.014
          p_healthy: 1.846e-90
          p_infested: 0.01486
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 507
          area_m2: 2.2774
          hpa_per_m2: 222.621
          p_healthy: 0.0
          p_infested: 1.056e-06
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
          p_healthy: 0.8073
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
          p_healthy: 0.3573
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
          p_healthy: 0.8073
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.3358
          hpa_per_m2: 19.463
          p_healthy: 1.408e-85
          p_infested: 0.01491
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.9245
          hpa_per_m2: 1.559
          p_healthy: 0.2327
          p_infested: 0.0
          cm: 0.0
          state: healthy
      poisson-gamma:
        all:
          trees: 40
          brier: 0.0132
          log_loss: 0.06835
          auc: 1.0
          states:
            healthy->unknown: 4
            healthy->healthy: 16
            infested->infested: 20
          wrong: 0
          unknown: 4
          reliability:
          - bin: 0.0-0.2
            trees: 16
            mean_cm: 0.0661
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 3
            mean_cm: 0.2971
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4064
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 20
            mean_cm: 0.9981
            infested_fraction: 1.0
        dappled:
          trees: 8
          brier: 0.03579
          log_loss: 0.13531
          auc: 1.0
          states:
            infested->infested: 4
            healthy->unknown: 2
            healthy->healthy: 2
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0786
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3271
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.4064
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 14
          brier: 0.01529
          log_loss: 0.07965
          auc: 1.0
          states:
            healthy->unknown: 2
            healthy->healthy: 4
            infested->infested: 8
          wrong: 0
          unknown: 2
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.1017
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 2
            mean_cm: 0.2821
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 0.9986
            infested_fraction: 1.0
        overcast:
          trees: 8
          brier: 0.0009
          log_loss: 0.02162
          auc: 1.0
          states:
            infested->infested: 4
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0423
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 7
          brier: 0.00118
          log_loss: 0.02905
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0429
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 0.9908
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
        - campaign: test_223
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.1858
          hpa_per_m2: 21.926
          p_healthy: 9.255e-09
          p_infested: 0.01054
          cm: 1.0
          state: infested
        - campaign: test_223
          tree_id: tree_01
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 256
          area_m2: 0.9816
          hpa_per_m2: 260.789
          p_healthy: 8.709e-107
          p_infested: 6.673e-05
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
          p_healthy: 0.6601
          p_infested: 0.02756
          cm: 0.0401
          state: healthy
        - campaign: test_223
          tree_id: tree_03
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.93
          hpa_per_m2: 0.0
          p_healthy: 0.75
          p_infested: 0.03693
          cm: 0.0469
          state: healthy
        - campaign: test_223
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.7926
          hpa_per_m2: 0.0
          p_healthy: 0.764
          p_infested: 0.03891
          cm: 0.0485
          state: healthy
        - campaign: test_223
          tree_id: tree_05
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 112
          area_m2: 2.657
          hpa_per_m2: 42.153
          p_healthy: 7.605e-23
          p_infested: 0.002669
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
          p_healthy: 0.6367
          p_infested: 0.02549
          cm: 0.0385
          state: healthy
        - campaign: test_223
          tree_id: tree_07
          truth: infested
          lighting: overcast
          images: 4
          holes: 124
          area_m2: 1.6118
          hpa_per_m2: 76.933
          p_healthy: 6.515e-81
          p_infested: 0.001904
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
          p_healthy: 0.1401
          p_infested: 0.02213
          cm: 0.1365
          state: healthy
        - campaign: test_223
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 112
          area_m2: 1.8602
          hpa_per_m2: 60.209
          p_healthy: 6.735e-23
          p_infested: 0.002436
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_00
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 21
          area_m2: 2.1642
          hpa_per_m2: 9.703
          p_healthy: 0.0001021
          p_infested: 0.009236
          cm: 0.9891
          state: infested
        - campaign: test_224
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 8
          area_m2: 1.4544
          hpa_per_m2: 5.501
          p_healthy: 2.27e-06
          p_infested: 0.01733
          cm: 0.9999
          state: infested
        - campaign: test_224
          tree_id: tree_02
          truth: healthy
          lighting: dappled
          images: 4
          holes: 1
          area_m2: 1.9919
          hpa_per_m2: 0.502
          p_healthy: 0.209
          p_infested: 0.02554
          cm: 0.1089
          state: healthy
        - campaign: test_224
          tree_id: tree_03
          truth: infested
          lighting: overexposed
          images: 4
          holes: 68
          area_m2: 3.3976
          hpa_per_m2: 20.014
          p_healthy: 4.04e-30
          p_infested: 0.003947
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 507
          area_m2: 2.2774
          hpa_per_m2: 222.621
          p_healthy: 6.062e-239
          p_infested: 6.126e-05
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
          p_healthy: 0.6562
          p_infested: 0.02681
          cm: 0.0393
          state: healthy
        - campaign: test_224
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 3
          area_m2: 2.3774
          hpa_per_m2: 1.262
          p_healthy: 0.02516
          p_infested: 0.01722
          cm: 0.4064
          state: unknown
        - campaign: test_224
          tree_id: tree_07
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 0
          area_m2: 1.6845
          hpa_per_m2: 0.0
          p_healthy: 0.7735
          p_infested: 0.04066
          cm: 0.0499
          state: healthy
        - campaign: test_224
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 26
          area_m2: 1.3358
          hpa_per_m2: 19.463
          p_healthy: 8.548e-11
          p_infested: 0.01015
          cm: 1.0
          state: infested
        - campaign: test_224
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 3
          area_m2: 1.9245
          hpa_per_m2: 1.559
          p_healthy: 0.07618
          p_infested: 0.01989
          cm: 0.207
          state: unknown
