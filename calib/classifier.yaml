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
        c: 0.0010889086938616042
        loc: -2.5437609576536156e-08
        scale: 0.11829875101848561
      infested:
        c: 1.0251990802065158
        loc: 0.7488999995532313
        scale: 6.375881358182909
    poisson-gamma:
      healthy:
        shape: 4.999999999999999
        rate_m2: 219.965348663081
        mean_per_m2: 0.02273085297474947
      infested:
        shape: 1.0743816236810644
        rate_m2: 0.13886864351572098
        mean_per_m2: 7.736675440049476
      sun_gain: 0.25
    fitted:
      date: '2026-12-12'
      detector: mser
      segmentation_model: trunk-dev.onnx
      train_campaigns:
      - train_101
      - train_102
      - train_103
      heldout_campaigns:
      - test_201
      - test_202
      min_hole_score_loo_log_loss:
        '0.0': 0.25599
        '0.3': 0.25599
        '0.35': 0.25599
        '0.4': 0.25599
        '0.45': 0.22696
        '0.5': 0.25536
        '0.55': 0.2791
        '0.6': 0.09707
      train_trees:
        healthy: 15
        infested: 15
    trees:
    - campaign: train_101
      tree_id: tree_00
      state: infested
      lighting: overcast
      density_per_m2: 213.13
      images: 4
      frames: 4
      area_m2: 3.349336
      frame_area_m2:
      - 0.848301
      - 1.006201
      - 0.692417
      - 0.802417
      frame_shadow:
      - 0.00061
      - 0.00167
      - 0.00072
      - 0.0002
      holes: 30
      hpa_per_m2: 8.957
    - campaign: train_101
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.846331
      frame_area_m2:
      - 0.817198
      - 0.638006
      - 0.326509
      - 1.064619
      frame_shadow:
      - 0.0122
      - 0.00927
      - 0.01386
      - 0.00301
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_101
      tree_id: tree_02
      state: infested
      lighting: underexposed
      density_per_m2: 209.27
      images: 4
      frames: 4
      area_m2: 1.857131
      frame_area_m2:
      - 0.34067
      - 0.597619
      - 0.674819
      - 0.244023
      frame_shadow:
      - 0.00188
      - 0.00119
      - 0.00505
      - 0.00222
      holes: 14
      hpa_per_m2: 7.5385
    - campaign: train_101
      tree_id: tree_03
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.796523
      frame_area_m2:
      - 0.738166
      - 0.748395
      - 0.483428
      - 0.826534
      frame_shadow:
      - 0.00102
      - 0.00237
      - 0.00145
      - 0.00215
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_101
      tree_id: tree_04
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.004548
      frame_area_m2:
      - 0.705909
      - 0.531374
      - 0.32977
      - 0.437496
      frame_shadow:
      - 0.00286
      - 0.00607
      - 0.00998
      - 0.00628
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_101
      tree_id: tree_05
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.616677
      frame_area_m2:
      - 0.304857
      - 0.57744
      - 0.415071
      - 0.319309
      frame_shadow:
      - 0.00065
      - 0.00243
      - 8.0e-05
      - 0.00872
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_101
      tree_id: tree_06
      state: infested
      lighting: dappled
      density_per_m2: 159.12
      images: 4
      frames: 4
      area_m2: 2.946529
      frame_area_m2:
      - 0.784247
      - 0.206108
      - 0.935617
      - 1.020557
      frame_shadow:
      - 0.0001
      - 0.0014
      - 0.00247
      - 0.00224
      holes: 17
      hpa_per_m2: 5.7695
    - campaign: train_101
      tree_id: tree_07
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.500986
      frame_area_m2:
      - 0.607672
      - 0.387545
      - 0.212439
      - 0.293331
      frame_shadow:
      - 0.00027
      - 0.00026
      - 0.00033
      - 0.00049
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_101
      tree_id: tree_08
      state: infested
      lighting: overcast
      density_per_m2: 68.49
      images: 4
      frames: 4
      area_m2: 2.397231
      frame_area_m2:
      - 0.700571
      - 0.464043
      - 0.53506
      - 0.697556
      frame_shadow:
      - 0.0006
      - 0.00027
      - 0.00024
      - 0.00644
      holes: 14
      hpa_per_m2: 5.8401
    - campaign: train_101
      tree_id: tree_09
      state: infested
      lighting: direct_sun
      density_per_m2: 66.17
      images: 4
      frames: 4
      area_m2: 1.998689
      frame_area_m2:
      - 0.512681
      - 0.43732
      - 0.497648
      - 0.551039
      frame_shadow:
      - 0.012
      - 0.01024
      - 0.00613
      - 0.00724
      holes: 15
      hpa_per_m2: 7.5049
    - campaign: train_102
      tree_id: tree_00
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.603386
      frame_area_m2:
      - 0.366019
      - 0.514715
      - 0.401546
      - 0.321107
      frame_shadow:
      - 0.00042
      - 0.00052
      - 0.00023
      - 0.00015
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_102
      tree_id: tree_01
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.235269
      frame_area_m2:
      - 0.523061
      - 0.302479
      - 0.208832
      - 0.200897
      frame_shadow:
      - 0.00147
      - 0.00078
      - 0.0002
      - 0.00029
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_102
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.553979
      frame_area_m2:
      - 0.144879
      - 0.618612
      - 0.157901
      - 0.632586
      frame_shadow:
      - 0.00018
      - 0.00236
      - 0.00014
      - 0.00131
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_102
      tree_id: tree_03
      state: infested
      lighting: direct_sun
      density_per_m2: 109.29
      images: 4
      frames: 4
      area_m2: 3.67536
      frame_area_m2:
      - 0.833556
      - 0.615657
      - 1.153402
      - 1.072746
      frame_shadow:
      - 0.00404
      - 0.005
      - 0.01184
      - 0.00945
      holes: 47
      hpa_per_m2: 12.7879
    - campaign: train_102
      tree_id: tree_04
      state: infested
      lighting: direct_sun
      density_per_m2: 133.61
      images: 4
      frames: 4
      area_m2: 2.097852
      frame_area_m2:
      - 0.396385
      - 0.421022
      - 0.899876
      - 0.380569
      frame_shadow:
      - 0.00753
      - 0.0021
      - 0.00333
      - 0.00059
      holes: 23
      hpa_per_m2: 10.9636
    - campaign: train_102
      tree_id: tree_05
      state: healthy
      lighting: overexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.361979
      frame_area_m2:
      - 0.873267
      - 0.719056
      - 0.67106
      - 1.098596
      frame_shadow:
      - 1.0e-05
      - 9.0e-05
      - 4.0e-05
      - 4.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_102
      tree_id: tree_06
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.182314
      frame_area_m2:
      - 0.552804
      - 0.70805
      - 0.293438
      - 0.628022
      frame_shadow:
      - 0.002
      - 0.0001
      - 0.00319
      - 0.00575
      holes: 1
      hpa_per_m2: 0.4582
    - campaign: train_102
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 166.75
      images: 4
      frames: 4
      area_m2: 2.410543
      frame_area_m2:
      - 0.347778
      - 0.272842
      - 0.727201
      - 1.062721
      frame_shadow:
      - 0.00909
      - 0.00803
      - 0.00915
      - 0.00221
      holes: 52
      hpa_per_m2: 21.5719
    - campaign: train_102
      tree_id: tree_08
      state: infested
      lighting: overcast
      density_per_m2: 155.66
      images: 4
      frames: 4
      area_m2: 2.720135
      frame_area_m2:
      - 0.58942
      - 0.829793
      - 0.698124
      - 0.602798
      frame_shadow:
      - 7.0e-05
      - 0.00018
      - 0.00048
      - 0.00046
      holes: 21
      hpa_per_m2: 7.7202
    - campaign: train_102
      tree_id: tree_09
      state: infested
      lighting: overexposed
      density_per_m2: 109.74
      images: 4
      frames: 4
      area_m2: 2.460541
      frame_area_m2:
      - 0.78502
      - 0.339566
      - 0.528397
      - 0.807558
      frame_shadow:
      - 0.00012
      - 0.00143
      - 0.00041
      - 9.0e-05
      holes: 19
      hpa_per_m2: 7.7219
    - campaign: train_103
      tree_id: tree_00
      state: healthy
      lighting: underexposed
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.688182
      frame_area_m2:
      - 0.408779
      - 0.457314
      - 0.444998
      - 0.377092
      frame_shadow:
      - 0.00258
      - 0.00251
      - 0.00191
      - 0.00152
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_103
      tree_id: tree_01
      state: healthy
      lighting: direct_sun
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.626275
      frame_area_m2:
      - 0.32881
      - 0.148502
      - 0.458585
      - 0.690378
      frame_shadow:
      - 0.00216
      - 0.00897
      - 0.00914
      - 0.00522
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_103
      tree_id: tree_02
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 1.092551
      frame_area_m2:
      - 0.431629
      - 0.134205
      - 0.338151
      - 0.188566
      frame_shadow:
      - 0.00029
      - 0.00025
      - 0.00012
      - 0.00058
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_103
      tree_id: tree_03
      state: healthy
      lighting: overcast
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 2.928234
      frame_area_m2:
      - 0.987673
      - 1.019942
      - 0.757
      - 0.163619
      frame_shadow:
      - 0.0005
      - 0.00021
      - 0.00013
      - 8.0e-05
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_103
      tree_id: tree_04
      state: healthy
      lighting: dappled
      density_per_m2: 0.0
      images: 4
      frames: 4
      area_m2: 3.594581
      frame_area_m2:
      - 1.006366
      - 1.113348
      - 0.708608
      - 0.76626
      frame_shadow:
      - 0.0013
      - 0.0045
      - 0.00135
      - 0.00127
      holes: 0
      hpa_per_m2: 0.0
    - campaign: train_103
      tree_id: tree_05
      state: infested
      lighting: underexposed
      density_per_m2: 81.79
      images: 4
      frames: 4
      area_m2: 2.832584
      frame_area_m2:
      - 0.962401
      - 0.795995
      - 0.162337
      - 0.911851
      frame_shadow:
      - 0.00299
      - 0.00075
      - 0.00013
      - 0.00188
      holes: 11
      hpa_per_m2: 3.8834
    - campaign: train_103
      tree_id: tree_06
      state: infested
      lighting: direct_sun
      density_per_m2: 24.68
      images: 4
      frames: 4
      area_m2: 1.335315
      frame_area_m2:
      - 0.188161
      - 0.404282
      - 0.528291
      - 0.214581
      frame_shadow:
      - 0.01047
      - 0.00731
      - 0.00138
      - 0.00605
      holes: 1
      hpa_per_m2: 0.7489
    - campaign: train_103
      tree_id: tree_07
      state: infested
      lighting: direct_sun
      density_per_m2: 15.33
      images: 4
      frames: 4
      area_m2: 1.043594
      frame_area_m2:
      - 0.245928
      - 0.210584
      - 0.293236
      - 0.293846
      frame_shadow:
      - 0.00302
      - 0.00685
      - 0.00565
      - 0.00343
      holes: 7
      hpa_per_m2: 6.7076
    - campaign: train_103
      tree_id: tree_08
      state: infested
      lighting: dappled
      density_per_m2: 66.82
      images: 4
      frames: 4
      area_m2: 1.42733
      frame_area_m2:
      - 0.547494
      - 0.395536
      - 0.164717
      - 0.319583
      frame_shadow:
      - 0.0014
      - 0.00437
      - 0.0016
      - 0.0021
      holes: 22
      hpa_per_m2: 15.4134
    - campaign: train_103
      tree_id: tree_09
      state: infested
      lighting: overcast
      density_per_m2: 96.69
      images: 4
      frames: 4
      area_m2: 2.997446
      frame_area_m2:
      - 0.395558
      - 0.933932
      - 0.689989
      - 0.977968
      frame_shadow:
      - 0.00032
      - 0.0006
      - 0.0002
      - 0.00027
      holes: 3
      hpa_per_m2: 1.0009
    evaluation:
      folded-normal:
        all:
          trees: 20
          brier: 0.05
          log_loss: 0.69078
          auc: 0.95
          states:
            infested->healthy: 1
            healthy->healthy: 10
            infested->infested: 9
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 11
            mean_cm: 0.0
            infested_fraction: 0.0909
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 1.0
            infested_fraction: 1.0
        dappled:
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
        direct_sun:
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
        overcast:
          trees: 6
          brier: 0.16667
          log_loss: 2.30259
          auc: 0.8333
          states:
            infested->healthy: 1
            healthy->healthy: 3
            infested->infested: 2
          wrong: 1
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0
            infested_fraction: 0.25
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 1
          brier: 0.0
          log_loss: 0.0
          auc: null
          states:
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 2
          brier: 0.0
          log_loss: 0.0
          auc: 1.0
          states:
            infested->infested: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_201
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3094
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.367
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 29
          area_m2: 1.3264
          hpa_per_m2: 21.863
          p_healthy: 0.0
          p_infested: 0.004589
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7845
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.936
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 3
          holes: 10
          area_m2: 0.8257
          hpa_per_m2: 12.111
          p_healthy: 0.0
          p_infested: 0.04821
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 2.1165
          hpa_per_m2: 4.725
          p_healthy: 0.0
          p_infested: 0.07379
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.393
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.7214
          hpa_per_m2: 0.581
          p_healthy: 3.917e-05
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_201
          tree_id: tree_09
          truth: infested
          lighting: dappled
          images: 4
          holes: 7
          area_m2: 1.1115
          hpa_per_m2: 6.298
          p_healthy: 0.0
          p_infested: 0.0722
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.1489
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_202
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 16
          area_m2: 3.2957
          hpa_per_m2: 4.855
          p_healthy: 0.0
          p_infested: 0.07372
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 106
          area_m2: 1.2022
          hpa_per_m2: 88.168
          p_healthy: 0.0
          p_infested: 7.101e-37
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_03
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 28
          area_m2: 2.802
          hpa_per_m2: 9.993
          p_healthy: 0.0
          p_infested: 0.0601
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 10
          area_m2: 1.5549
          hpa_per_m2: 6.431
          p_healthy: 0.0
          p_infested: 0.07198
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0906
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_202
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 0.905
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_202
          tree_id: tree_07
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8516
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
        - campaign: test_202
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 88
          area_m2: 2.6555
          hpa_per_m2: 33.139
          p_healthy: 0.0
          p_infested: 1.683e-05
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7725
          hpa_per_m2: 0.0
          p_healthy: 6.745
          p_infested: 0.0
          cm: 0.0
          state: healthy
      poisson-gamma:
        all:
          trees: 20
          brier: 0.06359
          log_loss: 0.20567
          auc: 0.98
          states:
            infested->healthy: 1
            healthy->healthy: 9
            infested->infested: 9
            healthy->unknown: 1
          wrong: 1
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 10
            mean_cm: 0.0641
            infested_fraction: 0.1
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6171
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 9
            mean_cm: 1.0
            infested_fraction: 1.0
        dappled:
          trees: 3
          brier: 0.00548
          log_loss: 0.0625
          auc: 1.0
          states:
            healthy->healthy: 2
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 2
            mean_cm: 0.0894
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        direct_sun:
          trees: 8
          brier: 0.00133
          log_loss: 0.02603
          auc: 1.0
          states:
            healthy->healthy: 4
            infested->infested: 4
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 4
            mean_cm: 0.0507
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 4
            mean_cm: 1.0
            infested_fraction: 1.0
        overcast:
          trees: 6
          brier: 0.20694
          log_loss: 0.60993
          auc: 0.8889
          states:
            infested->healthy: 1
            healthy->healthy: 2
            healthy->unknown: 1
            infested->infested: 2
          wrong: 1
          unknown: 1
          reliability:
          - bin: 0.0-0.2
            trees: 3
            mean_cm: 0.0678
            infested_fraction: 0.3333
          - bin: 0.6-0.8
            trees: 1
            mean_cm: 0.6171
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 2
            mean_cm: 1.0
            infested_fraction: 1.0
        overexposed:
          trees: 1
          brier: 0.0
          log_loss: 0.0
          auc: null
          states:
            infested->infested: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        underexposed:
          trees: 2
          brier: 0.00159
          log_loss: 0.02903
          auc: 1.0
          states:
            infested->infested: 1
            healthy->healthy: 1
          wrong: 0
          unknown: 0
          reliability:
          - bin: 0.0-0.2
            trees: 1
            mean_cm: 0.0564
            infested_fraction: 0.0
          - bin: 0.8-1.0
            trees: 1
            mean_cm: 1.0
            infested_fraction: 1.0
        per_tree:
        - campaign: test_201
          tree_id: tree_00
          truth: infested
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.3094
          hpa_per_m2: 0.0
          p_healthy: 0.9702
          p_infested: 0.08054
          cm: 0.0767
          state: healthy
        - campaign: test_201
          tree_id: tree_01
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 1.367
          hpa_per_m2: 0.0
          p_healthy: 0.9668
          p_infested: 0.07724
          cm: 0.074
          state: healthy
        - campaign: test_201
          tree_id: tree_02
          truth: infested
          lighting: underexposed
          images: 4
          holes: 29
          area_m2: 1.3264
          hpa_per_m2: 21.863
          p_healthy: 1.365e-59
          p_infested: 0.005925
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_03
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7845
          hpa_per_m2: 0.0
          p_healthy: 0.9537
          p_infested: 0.05938
          cm: 0.0586
          state: healthy
        - campaign: test_201
          tree_id: tree_04
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.936
          hpa_per_m2: 0.0
          p_healthy: 0.957
          p_infested: 0.05473
          cm: 0.0541
          state: healthy
        - campaign: test_201
          tree_id: tree_05
          truth: infested
          lighting: overexposed
          images: 3
          holes: 10
          area_m2: 0.8257
          hpa_per_m2: 12.111
          p_healthy: 6.231e-22
          p_infested: 0.03261
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_06
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 10
          area_m2: 2.1165
          hpa_per_m2: 4.725
          p_healthy: 2.283e-17
          p_infested: 0.03282
          cm: 1.0
          state: infested
        - campaign: test_201
          tree_id: tree_07
          truth: healthy
          lighting: overcast
          images: 4
          holes: 0
          area_m2: 1.393
          hpa_per_m2: 0.0
          p_healthy: 0.9685
          p_infested: 0.07583
          cm: 0.0726
          state: healthy
        - campaign: test_201
          tree_id: tree_08
          truth: healthy
          lighting: overcast
          images: 4
          holes: 1
          area_m2: 1.7214
          hpa_per_m2: 0.581
          p_healthy: 0.03796
          p_infested: 0.06119
          cm: 0.6171
          state: unknown
        - campaign: test_201
          tree_id: tree_09
          truth: infested
          lighting: dappled
          images: 4
          holes: 7
          area_m2: 1.1115
          hpa_per_m2: 6.298
          p_healthy: 3.992e-14
          p_infested: 0.04997
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_00
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 2.1489
          hpa_per_m2: 0.0
          p_healthy: 0.9484
          p_infested: 0.04928
          cm: 0.0494
          state: healthy
        - campaign: test_202
          tree_id: tree_01
          truth: infested
          lighting: overcast
          images: 4
          holes: 16
          area_m2: 3.2957
          hpa_per_m2: 4.855
          p_healthy: 2.852e-26
          p_infested: 0.02107
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_02
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 106
          area_m2: 1.2022
          hpa_per_m2: 88.168
          p_healthy: 2.504e-226
          p_infested: 1.195e-06
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_03
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 28
          area_m2: 2.802
          hpa_per_m2: 9.993
          p_healthy: 2.089e-48
          p_infested: 0.01295
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_04
          truth: infested
          lighting: overcast
          images: 4
          holes: 10
          area_m2: 1.5549
          hpa_per_m2: 6.431
          p_healthy: 3.213e-19
          p_infested: 0.03583
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_05
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 3.0906
          hpa_per_m2: 0.0
          p_healthy: 0.9208
          p_infested: 0.03403
          cm: 0.0356
          state: healthy
        - campaign: test_202
          tree_id: tree_06
          truth: healthy
          lighting: dappled
          images: 4
          holes: 0
          area_m2: 0.905
          hpa_per_m2: 0.0
          p_healthy: 0.9785
          p_infested: 0.1145
          cm: 0.1047
          state: healthy
        - campaign: test_202
          tree_id: tree_07
          truth: healthy
          lighting: underexposed
          images: 4
          holes: 0
          area_m2: 1.8516
          hpa_per_m2: 0.0
          p_healthy: 0.9573
          p_infested: 0.05723
          cm: 0.0564
          state: healthy
        - campaign: test_202
          tree_id: tree_08
          truth: infested
          lighting: direct_sun
          images: 4
          holes: 88
          area_m2: 2.6555
          hpa_per_m2: 33.139
          p_healthy: 4.237e-155
          p_infested: 0.0006499
          cm: 1.0
          state: infested
        - campaign: test_202
          tree_id: tree_09
          truth: healthy
          lighting: direct_sun
          images: 4
          holes: 0
          area_m2: 1.7725
          hpa_per_m2: 0.0
          p_healthy: 0.9517
          p_infested: 0.05978
          cm: 0.0591
          state: healthy
