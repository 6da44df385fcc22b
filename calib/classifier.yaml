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
        c: 0.002273721625816197
        loc: -1.4865653274600992e-10
        scale: 27.951428916208563
      infested:
        c: 0.01184028214407788
        loc: 5.771099999929428
        scale: 55.57405433137176
    poisson-gamma:
      healthy:
        shape: 0.8788801567443264
        rate_m2: 0.7019125155025367
        mean_per_m2: 1.252122076944431
      infested:
        shape: 0.817359482111694
        rate_m2: 0.01875622592525023
        mean_per_m2: 43.5780356543551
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
      min_hole_score_loo_log_loss:
        '0.0': 0.27034
        '0.3': 0.27034
        '0.35': 0.27034
        '0.4': 0.27034
        '0.45': 0.29917
        '0.5': 0.30568
        '0.55': 0.34544
        '0.6': 0.3963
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
      holes: 26
      hpa_per_m2: 19.1885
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
      holes: 28
      hpa_per_m2: 23.7231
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
      holes: 86
      hpa_per_m2: 30.11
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
      holes: 91
      hpa_per_m2: 53.5919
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
      holes: 12
      hpa_per_m2: 5.7935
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
      holes: 55
      hpa_per_m2: 25.6851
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
      holes: 89
      hpa_per_m2: 89.9099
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
      holes: 77
      hpa_per_m2: 41.7256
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
      holes: 34
      hpa_per_m2: 17.376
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
      holes: 9
      hpa_per_m2: 3.5907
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
      holes: 85
      hpa_per_m2: 47.9733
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
      holes: 2
      hpa_per_m2: 1.1324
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
      holes: 4
      hpa_per_m2: 1.3018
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
      holes: 231
      hpa_per_m2: 121.8176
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
      holes: 89
      hpa_per_m2: 38.6065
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
      holes: 3
      hpa_per_m2: 1.9054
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
      holes: 54
      hpa_per_m2: 25.0045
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
      holes: 46
      hpa_per_m2: 29.1901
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
      holes: 304
      hpa_per_m2: 136.5196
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
      holes: 78
      hpa_per_m2: 18.8231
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
      holes: 56
      hpa_per_m2: 18.1377
    evaluation:
      folded-normal:
        all:
          trees: 20
          brier: 0.13859
          log_loss: 0.37322
          auc: 0.87
          states:
            healthy->unknown: 4
            infested->infested: 5
            healthy->healthy: 6
            infested->unknown: 5
          wrong: 0
          unknown: 9
          reliability:
          - bin: 0.0-0.2
            trees: 6
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 4
            mean_cm: 0.3603
            infested_fraction: 0.75
          - bin: 0.4-0.6
            trees: 4
            mean_cm: 0.443
            infested_fraction: 0.5
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6824
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 5
            mean_cm: 0.9685
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.0576
          log_loss: 0.17273
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 2
            infested->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 1
            mean_cm: 0.474
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9445
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.2092
          log_loss: 0.58322
          auc: 0.875
          states:
            healthy->unknown: 4
            infested->infested: 1
            infested->unknown: 1
          wrong: 0
          unknown: 5
          reliability:
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3593
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 3
            mean_cm: 0.4326
            infested_fraction: 0.3333
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6824
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 0.9913
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.26513
          log_loss: 0.66413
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
            trees: 2
            mean_cm: 0.3695
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.14441
          log_loss: 0.36961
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
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.3429
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 0.9622
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.0
          log_loss: 7.0e-05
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
            mean_cm: 0.9998
            infested_fraction: 1.0
        per_tree:
        - campaign: test_221
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 85
          area_m2: 1.5948
          hpa_per_m2: 53.298
          p_healthy: 0.004635
          p_infested: 0.00996
          cm: 0.6824
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 1.3193
          hpa_per_m2: 13.644
          p_healthy: 0.02534
          p_infested: 0.01421
          cm: 0.3593
          state: unknown
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 109
          area_m2: 0.9871
          hpa_per_m2: 110.425
          p_healthy: 1.165e-05
          p_infested: 0.002438
          cm: 0.9952
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 82
          area_m2: 1.0948
          hpa_per_m2: 74.902
          p_healthy: 0.0007875
          p_infested: 0.006623
          cm: 0.8937
          state: infested
        - campaign: test_221
          tree_id: tree_04
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 2
          area_m2: 2.4426
          hpa_per_m2: 0.819
          p_healthy: 0.02853
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 184
          area_m2: 2.0735
          hpa_per_m2: 88.74
          p_healthy: 0.0001849
          p_infested: 0.004711
          cm: 0.9622
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 3
          area_m2: 4.1905
          hpa_per_m2: 0.716
          p_healthy: 0.02854
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 41
          area_m2: 1.5672
          hpa_per_m2: 26.162
          p_healthy: 0.01842
          p_infested: 0.01342
          cm: 0.4215
          state: unknown
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 29
          area_m2: 2.2127
          hpa_per_m2: 13.106
          p_healthy: 0.02557
          p_infested: 0.01423
          cm: 0.3575
          state: unknown
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 209
          area_m2: 1.998
          hpa_per_m2: 104.604
          p_healthy: 2.596e-05
          p_infested: 0.002954
          cm: 0.9913
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.02855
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
          p_healthy: 0.02852
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 45
          area_m2: 1.6814
          hpa_per_m2: 26.764
          p_healthy: 0.01805
          p_infested: 0.01337
          cm: 0.4255
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 24
          area_m2: 1.2595
          hpa_per_m2: 19.055
          p_healthy: 0.02263
          p_infested: 0.01395
          cm: 0.3814
          state: unknown
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 38
          area_m2: 1.145
          hpa_per_m2: 33.188
          p_healthy: 0.01411
          p_infested: 0.01271
          cm: 0.474
          state: unknown
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 6
          area_m2: 1.8959
          hpa_per_m2: 3.165
          p_healthy: 0.02836
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 9
          area_m2: 1.1767
          hpa_per_m2: 7.648
          p_healthy: 0.0275
          p_infested: 0.01435
          cm: 0.3429
          state: unknown
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.02855
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 323
          area_m2: 2.3556
          hpa_per_m2: 137.118
          p_healthy: 1.698e-07
          p_infested: 0.0008795
          cm: 0.9998
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 1.4523
          hpa_per_m2: 30.296
          p_healthy: 0.01586
          p_infested: 0.01302
          cm: 0.4508
          state: unknown
      poisson-gamma:
        all:
          trees: 20
          brier: 0.0596
          log_loss: 0.20169
          auc: 1.0
          states:
            healthy->unknown: 5
            infested->infested: 8
            healthy->healthy: 5
            infested->unknown: 2
          wrong: 0
          unknown: 7
          reliability:
          - bin: 0.0-0.2
            trees: 5
            mean_cm: 0.0936
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2433
            infested_fraction: 0.0
          - bin: 0.4-0.6
            trees: 4
            mean_cm: 0.4934
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 2
            mean_cm: 0.7782
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 8
            mean_cm: 0.9984
            infested_fraction: 1.0
        dappled:
          trees: 5
          brier: 0.01533
          log_loss: 0.08411
          auc: 1.0
          states:
            infested->infested: 3
            healthy->healthy: 1
            healthy->unknown: 1
          wrong: 0
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.1321
            infested_fraction: 0.0
          - bin: 0.2-0.4
            trees: 1
            mean_cm: 0.2433
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 3
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 6
          brier: 0.17269
          log_loss: 0.49956
          auc: 1.0
          states:
            healthy->unknown: 4
            infested->infested: 1
            infested->unknown: 1
          wrong: 0
          unknown: 5
          reliability:
          - bin: 0.4-0.6
            trees: 4
            mean_cm: 0.4934
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.7805
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 0.9981
            infested_fraction: 1.0
        overcast:
          trees: 3
          brier: 0.00147
          log_loss: 0.02628
          auc: 1.0
          states:
            infested->infested: 2
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0657
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 0.9946
            infested_fraction: 1.0
        overexposed:
          trees: 3
          brier: 0.01909
          log_loss: 0.11387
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
            mean_cm: 0.0842
            infested_fraction: 0.0
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.776
            infested_fraction: 1.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 3
          brier: 0.00581
          log_loss: 0.06518
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0931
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
          holes: 85
          area_m2: 1.5948
          hpa_per_m2: 53.298
          p_healthy: 0.002855
          p_infested: 0.003762
          cm: 0.5686
          state: unknown
        - campaign: test_221
          tree_id: tree_01
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 18
          area_m2: 1.3193
          hpa_per_m2: 13.644
          p_healthy: 0.01767
          p_infested: 0.01216
          cm: 0.4076
          state: unknown
        - campaign: test_221
          tree_id: tree_02
          truth: infested
          lighting: dappled
          images: 4
          holes: 109
          area_m2: 0.9871
          hpa_per_m2: 110.425
          p_healthy: 9.958e-19
          p_infested: 0.001837
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_03
          truth: infested
          lighting: dappled
          images: 4
          holes: 82
          area_m2: 1.0948
          hpa_per_m2: 74.902
          p_healthy: 8.394e-12
          p_infested: 0.00344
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
          p_healthy: 0.1218
          p_infested: 0.01358
          cm: 0.1003
          state: healthy
        - campaign: test_221
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 4
          holes: 184
          area_m2: 2.0735
          hpa_per_m2: 88.74
          p_healthy: 6.961e-24
          p_infested: 0.001362
          cm: 1.0
          state: infested
        - campaign: test_221
          tree_id: tree_06
          truth: healthy
          lighting: overexposed
          images: 4
          holes: 3
          area_m2: 4.1905
          hpa_per_m2: 0.716
          p_healthy: 0.08967
          p_infested: 0.008243
          cm: 0.0842
          state: healthy
        - campaign: test_221
          tree_id: tree_07
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 41
          area_m2: 1.5672
          hpa_per_m2: 26.162
          p_healthy: 0.006552
          p_infested: 0.007223
          cm: 0.5244
          state: unknown
        - campaign: test_221
          tree_id: tree_08
          truth: infested
          lighting: overcast
          images: 4
          holes: 29
          area_m2: 2.2127
          hpa_per_m2: 13.106
          p_healthy: 7.635e-05
          p_infested: 0.007416
          cm: 0.9898
          state: infested
        - campaign: test_221
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 209
          area_m2: 1.998
          hpa_per_m2: 104.604
          p_healthy: 1.948e-06
          p_infested: 0.00102
          cm: 0.9981
          state: infested
        - campaign: test_222
          tree_id: tree_00
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.1206
          hpa_per_m2: 0.0
          p_healthy: 0.3709
          p_infested: 0.03485
          cm: 0.0859
          state: healthy
        - campaign: test_222
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 2
          area_m2: 1.5829
          hpa_per_m2: 1.264
          p_healthy: 0.1257
          p_infested: 0.01914
          cm: 0.1321
          state: healthy
        - campaign: test_222
          tree_id: tree_02
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 45
          area_m2: 1.6814
          hpa_per_m2: 26.764
          p_healthy: 0.007394
          p_infested: 0.006634
          cm: 0.4729
          state: unknown
        - campaign: test_222
          tree_id: tree_03
          truth: infested
          lighting: overcast
          images: 4
          holes: 24
          area_m2: 1.2595
          hpa_per_m2: 19.055
          p_healthy: 7.388e-06
          p_infested: 0.01084
          cm: 0.9993
          state: infested
        - campaign: test_222
          tree_id: tree_04
          truth: infested
          lighting: dappled
          images: 4
          holes: 38
          area_m2: 1.145
          hpa_per_m2: 33.188
          p_healthy: 2.212e-07
          p_infested: 0.008284
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_05
          truth: healthy
          lighting: dappled
          images: 4
          holes: 6
          area_m2: 1.8959
          hpa_per_m2: 3.165
          p_healthy: 0.04157
          p_infested: 0.01337
          cm: 0.2433
          state: unknown
        - campaign: test_222
          tree_id: tree_06
          truth: infested
          lighting: overexposed
          images: 4
          holes: 9
          area_m2: 1.1767
          hpa_per_m2: 7.648
          p_healthy: 0.004865
          p_infested: 0.01685
          cm: 0.776
          state: unknown
        - campaign: test_222
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 2.5163
          hpa_per_m2: 0.0
          p_healthy: 0.2579
          p_infested: 0.01813
          cm: 0.0657
          state: healthy
        - campaign: test_222
          tree_id: tree_08
          truth: infested
          lighting: underexposed
          images: 4
          holes: 323
          area_m2: 2.3556
          hpa_per_m2: 137.118
          p_healthy: 6.996e-34
          p_infested: 0.0004485
          cm: 1.0
          state: infested
        - campaign: test_222
          tree_id: tree_09
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 44
          area_m2: 1.4523
          hpa_per_m2: 30.296
          p_healthy: 0.001975
          p_infested: 0.007023
          cm: 0.7805
          state: unknown
