version: 1
world: office
seed: 0
mode: elements
floor:
  color_a:
  - 0.45
  - 0.47
  - 0.5
  color_b:
  - 0.4
  - 0.42
  - 0.46
  tile_m: 0.6
ceiling:
  color:
  - 0.92
  - 0.92
  - 0.92
  height_m: 2.6
  light_color:
  - 1.0
  - 1.0
  - 1.0
  light_period_m: 2.4
elements:
- id: 1
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 40.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7672
  - 0.8635
  - 0.8981
  color_b:
  - 0.5779
  - 0.5823
  - 0.577
  scale_m: 0.6149
  top:
  - 0.8439
  - 0.9499
  - 0.9879
- id: 2
  kind: wall
  shape: box
  geom:
  - 0.5
  - 30.35
  - 40.5
  - 30.5
  height_m: 2.6
  texture: tiles
  color_a:
  - 0.8813
  - 0.868
  - 0.8649
  color_b:
  - 0.6674
  - 0.7152
  - 0.7824
  scale_m: 0.3389
  top:
  - 0.9695
  - 0.9547
  - 0.9514
- id: 3
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 0.65
  - 30.5
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8598
  - 0.8808
  - 0.8643
  color_b:
  - 0.287
  - 0.3503
  - 0.5856
  scale_m: 1.608
  top:
  - 0.9458
  - 0.9689
  - 0.9507
- id: 4
  kind: wall
  shape: box
  geom:
  - 40.35
  - 0.5
  - 40.5
  - 30.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.739
  - 0.8297
  - 0.7341
  color_b:
  - 0.5954
  - 0.5883
  - 0.6055
  scale_m: 0.5323
  top:
  - 0.8129
  - 0.9127
  - 0.8075
- id: 5
  kind: wall
  shape: box
  geom:
  - 0.65
  - 13.925
  - 3.465905600123702
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8649
  - 0.8188
  - 0.8387
  color_b:
  - 0.3484
  - 0.3856
  - 0.4376
  scale_m: 1.1392
  top:
  - 0.9513
  - 0.9007
  - 0.9226
- id: 6
  kind: wall
  shape: box
  geom:
  - 4.665905600123702
  - 13.925
  - 6.687770517023871
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8592
  - 0.8705
  - 0.7979
  color_b:
  - 0.3483
  - 0.4397
  - 0.45
  scale_m: 1.1944
  top:
  - 0.9451
  - 0.9575
  - 0.8777
- id: 7
  kind: wall
  shape: box
  geom:
  - 7.887770517023871
  - 13.925
  - 12.442039007971449
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8634
  - 0.8645
  - 0.8314
  color_b:
  - 0.3203
  - 0.4286
  - 0.4273
  scale_m: 1.1532
  top:
  - 0.9497
  - 0.951
  - 0.9146
- id: 8
  kind: wall
  shape: box
  geom:
  - 13.642039007971448
  - 13.925
  - 15.428832964636308
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8491
  - 0.8525
  - 0.8106
  color_b:
  - 0.3714
  - 0.4007
  - 0.4603
  scale_m: 1.2383
  top:
  - 0.9341
  - 0.9378
  - 0.8917
- id: 9
  kind: wall
  shape: box
  geom:
  - 16.62883296463631
  - 13.925
  - 19.5
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8636
  - 0.8412
  - 0.8343
  color_b:
  - 0.3605
  - 0.4156
  - 0.4866
  scale_m: 1.1565
  top:
  - 0.9499
  - 0.9254
  - 0.9177
- id: 10
  kind: wall
  shape: box
  geom:
  - 5.378003293668119
  - 0.65
  - 5.528003293668119
  - 14.0
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8421
  - 0.8134
  - 0.7195
  color_b:
  - 0.4696
  - 0.3524
  - 0.2164
  scale_m: 1.0969
  top:
  - 0.9263
  - 0.8948
  - 0.7915
- id: 11
  kind: wall
  shape: box
  geom:
  - 10.030826982801491
  - 0.65
  - 10.18082698280149
  - 14.0
  height_m: 2.6
  texture: vstripes
  color_a:
  - 0.7675
  - 0.7285
  - 0.6149
  color_b:
  - 0.7049
  - 0.5692
  - 0.5332
  scale_m: 0.3026
  top:
  - 0.8443
  - 0.8013
  - 0.6763
- id: 12
  kind: wall
  shape: box
  geom:
  - 14.453893776424593
  - 0.65
  - 14.603893776424592
  - 1.9038512111074444
  height_m: 2.6
  texture: panels
  color_a:
  - 0.9178
  - 0.8556
  - 0.828
  color_b:
  - 0.2567
  - 0.3465
  - 0.5525
  scale_m: 1.8915
  top:
  - 1.0
  - 0.9411
  - 0.9108
- id: 13
  kind: wall
  shape: box
  geom:
  - 14.453893776424593
  - 3.103851211107444
  - 14.603893776424592
  - 14.0
  height_m: 2.6
  texture: panels
  color_a:
  - 0.884
  - 0.843
  - 0.8485
  color_b:
  - 0.2618
  - 0.3362
  - 0.5157
  scale_m: 1.3305
  top:
  - 0.9724
  - 0.9273
  - 0.9333
- id: 14
  kind: desk
  shape: box
  geom:
  - 3.8530032936681193
  - 3.474937305702728
  - 5.25300329366812
  - 4.174937305702728
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7454
  - 0.7092
  - 0.5614
  color_b:
  - 0.7454
  - 0.7092
  - 0.5614
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 15
  kind: chair
  shape: box
  geom:
  - 4.33300329366812
  - 4.304937305702729
  - 4.773003293668119
  - 4.744937305702728
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1838
  - 0.1097
  - 0.1747
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.2021
  - 0.1206
  - 0.1921
- id: 16
  kind: desk
  shape: box
  geom:
  - 3.8530032936681193
  - 7.859516754294727
  - 5.25300329366812
  - 8.559516754294727
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7454
  - 0.7092
  - 0.5614
  color_b:
  - 0.7454
  - 0.7092
  - 0.5614
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 17
  kind: chair
  shape: box
  geom:
  - 4.33300329366812
  - 7.289516754294727
  - 4.773003293668119
  - 7.7295167542947265
  height_m: 1.0
  texture: plain
  color_a:
  - 0.149
  - 0.133
  - 0.1919
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1639
  - 0.1463
  - 0.2111
- id: 18
  kind: cabinet
  shape: box
  geom:
  - 0.83
  - 4.584534034952039
  - 1.28
  - 5.784534034952038
  height_m: 1.7824
  texture: panels
  color_a:
  - 0.5708
  - 0.5
  - 0.5579
  color_b:
  - 0.3
  - 0.3
  - 0.32
  scale_m: 0.6
  top:
  - 0.6279
  - 0.55
  - 0.6137
- id: 19
  kind: plant
  shape: circle
  geom:
  - 1.2
  - 13.450000000000001
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 20
  kind: desk
  shape: box
  geom:
  - 8.334638300746855
  - 0.8500000000000001
  - 9.034638300746854
  - 2.25
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7264
  - 0.6219
  - 0.6823
  color_b:
  - 0.7264
  - 0.6219
  - 0.6823
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 21
  kind: chair
  shape: box
  geom:
  - 7.764638300746855
  - 1.33
  - 8.204638300746854
  - 1.77
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1784
  - 0.1656
  - 0.2429
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1962
  - 0.1822
  - 0.2672
- id: 22
  kind: desk
  shape: box
  geom:
  - 6.443067482525232
  - 0.8500000000000001
  - 7.143067482525232
  - 2.25
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7264
  - 0.6219
  - 0.6823
  color_b:
  - 0.7264
  - 0.6219
  - 0.6823
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 23
  kind: chair
  shape: box
  geom:
  - 7.273067482525232
  - 1.33
  - 7.713067482525232
  - 1.77
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1427
  - 0.1551
  - 0.2462
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.157
  - 0.1706
  - 0.2708
- id: 24
  kind: cabinet
  shape: box
  geom:
  - 9.475826982801491
  - 11.375479102598975
  - 9.92582698280149
  - 12.575479102598974
  height_m: 1.7444
  texture: panels
  color_a:
  - 0.5455
  - 0.6745
  - 0.6578
  color_b:
  - 0.3
  - 0.3
  - 0.32
  scale_m: 0.6
  top:
  - 0.6001
  - 0.7419
  - 0.7236
- id: 25
  kind: desk
  shape: box
  geom:
  - 12.928893776424594
  - 8.314072350092465
  - 14.328893776424593
  - 9.014072350092464
  height_m: 0.75
  texture: wood
  color_a:
  - 0.8035
  - 0.6696
  - 0.6902
  color_b:
  - 0.8035
  - 0.6696
  - 0.6902
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 26
  kind: chair
  shape: box
  geom:
  - 13.408893776424593
  - 7.744072350092464
  - 13.848893776424594
  - 8.184072350092464
  height_m: 1.0
  texture: plain
  color_a:
  - 0.19
  - 0.1027
  - 0.1865
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.209
  - 0.1129
  - 0.2052
- id: 27
  kind: desk
  shape: box
  geom:
  - 13.628893776424594
  - 2.50643752685468
  - 14.328893776424593
  - 3.9064375268546803
  height_m: 0.75
  texture: wood
  color_a:
  - 0.8035
  - 0.6696
  - 0.6902
  color_b:
  - 0.8035
  - 0.6696
  - 0.6902
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 28
  kind: chair
  shape: box
  geom:
  - 13.058893776424593
  - 2.98643752685468
  - 13.498893776424595
  - 3.4264375268546803
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1062
  - 0.1066
  - 0.2433
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1168
  - 0.1172
  - 0.2677
- id: 29
  kind: cabinet
  shape: box
  geom:
  - 10.28582698280149
  - 2.938836256884299
  - 10.73582698280149
  - 4.138836256884299
  height_m: 1.8054
  texture: panels
  color_a:
  - 0.5947
  - 0.5324
  - 0.7127
  color_b:
  - 0.3
  - 0.3
  - 0.32
  scale_m: 0.6
  top:
  - 0.6541
  - 0.5857
  - 0.7839
- id: 30
  kind: plant
  shape: circle
  geom:
  - 10.65582698280149
  - 13.450000000000001
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 31
  kind: desk
  shape: box
  geom:
  - 17.9
  - 1.6792772831834757
  - 19.299999999999997
  - 2.379277283183476
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7973
  - 0.6711
  - 0.6149
  color_b:
  - 0.7973
  - 0.6711
  - 0.6149
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 32
  kind: chair
  shape: box
  geom:
  - 18.38
  - 2.5092772831834753
  - 18.819999999999997
  - 2.9492772831834757
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1152
  - 0.1133
  - 0.2062
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1267
  - 0.1246
  - 0.2268
- id: 33
  kind: wall
  shape: box
  geom:
  - 21.8
  - 13.925
  - 22.8
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.855
  - 0.8239
  - 0.7677
  color_b:
  - 0.313
  - 0.4271
  - 0.4862
  scale_m: 1.086
  top:
  - 0.9405
  - 0.9063
  - 0.8445
- id: 34
  kind: wall
  shape: box
  geom:
  - 25.0
  - 13.925
  - 32.404619563058205
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8403
  - 0.88
  - 0.8096
  color_b:
  - 0.3367
  - 0.4007
  - 0.4515
  scale_m: 1.1401
  top:
  - 0.9243
  - 0.968
  - 0.8905
- id: 35
  kind: wall
  shape: box
  geom:
  - 34.60461956305821
  - 13.925
  - 40.35
  - 14.075
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8617
  - 0.8532
  - 0.7968
  color_b:
  - 0.3571
  - 0.3978
  - 0.4235
  scale_m: 1.1358
  top:
  - 0.9479
  - 0.9385
  - 0.8764
- id: 36
  kind: desk
  shape: box
  geom:
  - 22.900000000000002
  - 2.05
  - 25.7
  - 3.45
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 37
  kind: divider
  shape: box
  geom:
  - 22.900000000000002
  - 2.72
  - 25.7
  - 2.78
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3038
  - 0.441
  - 0.6763
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.3342
  - 0.4852
  - 0.744
- id: 38
  kind: chair
  shape: box
  geom:
  - 23.312197668376406
  - 3.5799999999999996
  - 23.752197668376404
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 39
  kind: chair
  shape: box
  geom:
  - 24.877521873776235
  - 1.48
  - 25.317521873776233
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 40
  kind: chair
  shape: box
  geom:
  - 24.73951195857418
  - 3.5799999999999996
  - 25.179511958574178
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 41
  kind: desk
  shape: box
  geom:
  - 22.900000000000002
  - 5.45
  - 25.7
  - 6.8500000000000005
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 42
  kind: divider
  shape: box
  geom:
  - 22.900000000000002
  - 6.12
  - 25.7
  - 6.180000000000001
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3653
  - 0.4337
  - 0.6819
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.4018
  - 0.477
  - 0.7501
- id: 43
  kind: chair
  shape: box
  geom:
  - 23.35729667847056
  - 6.98
  - 23.79729667847056
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 44
  kind: chair
  shape: box
  geom:
  - 24.6989893558118
  - 4.880000000000001
  - 25.1389893558118
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 45
  kind: chair
  shape: box
  geom:
  - 24.816347563114498
  - 6.98
  - 25.256347563114495
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 46
  kind: desk
  shape: box
  geom:
  - 26.500000000000004
  - 2.05
  - 29.3
  - 3.45
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 47
  kind: divider
  shape: box
  geom:
  - 26.500000000000004
  - 2.72
  - 29.3
  - 2.78
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3908
  - 0.4309
  - 0.5462
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.4299
  - 0.474
  - 0.6008
- id: 48
  kind: chair
  shape: box
  geom:
  - 26.92115459446044
  - 1.48
  - 27.361154594460437
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 49
  kind: chair
  shape: box
  geom:
  - 26.908249174635156
  - 3.5799999999999996
  - 27.348249174635153
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 50
  kind: chair
  shape: box
  geom:
  - 28.47488956588577
  - 1.48
  - 28.91488956588577
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 51
  kind: chair
  shape: box
  geom:
  - 28.338957362602347
  - 3.5799999999999996
  - 28.778957362602345
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 52
  kind: desk
  shape: box
  geom:
  - 26.500000000000004
  - 5.45
  - 29.3
  - 6.8500000000000005
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 53
  kind: divider
  shape: box
  geom:
  - 26.500000000000004
  - 6.12
  - 29.3
  - 6.180000000000001
  height_m: 1.25
  texture: plain
  color_a:
  - 0.2257
  - 0.5257
  - 0.5182
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.2483
  - 0.5783
  - 0.5701
- id: 54
  kind: chair
  shape: box
  geom:
  - 26.945704283866863
  - 4.880000000000001
  - 27.38570428386686
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 55
  kind: chair
  shape: box
  geom:
  - 26.882693559163823
  - 6.98
  - 27.32269355916382
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 56
  kind: chair
  shape: box
  geom:
  - 28.33921865537201
  - 4.880000000000001
  - 28.77921865537201
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 57
  kind: chair
  shape: box
  geom:
  - 28.302964568883464
  - 6.98
  - 28.742964568883462
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 58
  kind: desk
  shape: box
  geom:
  - 26.500000000000004
  - 8.850000000000001
  - 29.3
  - 10.25
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 59
  kind: divider
  shape: box
  geom:
  - 26.500000000000004
  - 9.520000000000001
  - 29.3
  - 9.58
  height_m: 1.25
  texture: plain
  color_a:
  - 0.2302
  - 0.3693
  - 0.5782
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.2532
  - 0.4063
  - 0.6361
- id: 60
  kind: chair
  shape: box
  geom:
  - 26.909865460335457
  - 8.28
  - 27.349865460335455
  - 8.72
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 61
  kind: chair
  shape: box
  geom:
  - 27.016262538536772
  - 10.38
  - 27.45626253853677
  - 10.820000000000002
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 62
  kind: chair
  shape: box
  geom:
  - 28.460618926313654
  - 8.28
  - 28.90061892631365
  - 8.72
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 63
  kind: chair
  shape: box
  geom:
  - 28.36634217297107
  - 10.38
  - 28.806342172971068
  - 10.820000000000002
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 64
  kind: desk
  shape: box
  geom:
  - 32.50461956305821
  - 2.05
  - 35.30461956305821
  - 3.45
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 65
  kind: divider
  shape: box
  geom:
  - 32.50461956305821
  - 2.72
  - 35.30461956305821
  - 2.78
  height_m: 1.25
  texture: plain
  color_a:
  - 0.2336
  - 0.4802
  - 0.5302
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.257
  - 0.5283
  - 0.5833
- id: 66
  kind: chair
  shape: box
  geom:
  - 32.981872913664674
  - 1.48
  - 33.42187291366467
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 67
  kind: chair
  shape: box
  geom:
  - 34.47483483325552
  - 3.5799999999999996
  - 34.91483483325552
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 68
  kind: desk
  shape: box
  geom:
  - 32.50461956305821
  - 5.45
  - 35.30461956305821
  - 6.8500000000000005
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 69
  kind: divider
  shape: box
  geom:
  - 32.50461956305821
  - 6.12
  - 35.30461956305821
  - 6.180000000000001
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3797
  - 0.5178
  - 0.5174
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.4176
  - 0.5696
  - 0.5691
- id: 70
  kind: chair
  shape: box
  geom:
  - 33.02187256439715
  - 4.880000000000001
  - 33.46187256439715
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 71
  kind: chair
  shape: box
  geom:
  - 33.07397243060571
  - 6.98
  - 33.513972430605705
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 72
  kind: chair
  shape: box
  geom:
  - 34.28569905052715
  - 6.98
  - 34.72569905052715
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 73
  kind: desk
  shape: box
  geom:
  - 32.50461956305821
  - 8.850000000000001
  - 35.30461956305821
  - 10.25
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 74
  kind: divider
  shape: box
  geom:
  - 32.50461956305821
  - 9.520000000000001
  - 35.30461956305821
  - 9.58
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3435
  - 0.5362
  - 0.5425
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.3778
  - 0.5898
  - 0.5968
- id: 75
  kind: chair
  shape: box
  geom:
  - 33.06039441435194
  - 8.28
  - 33.50039441435194
  - 8.72
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 76
  kind: chair
  shape: box
  geom:
  - 33.069713289375464
  - 10.38
  - 33.50971328937546
  - 10.820000000000002
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 77
  kind: chair
  shape: box
  geom:
  - 34.420402283871795
  - 10.38
  - 34.86040228387179
  - 10.820000000000002
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 78
  kind: desk
  shape: box
  geom:
  - 36.104619563058215
  - 2.05
  - 38.90461956305821
  - 3.45
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 79
  kind: divider
  shape: box
  geom:
  - 36.104619563058215
  - 2.72
  - 38.90461956305821
  - 2.78
  height_m: 1.25
  texture: plain
  color_a:
  - 0.356
  - 0.4153
  - 0.6696
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.3916
  - 0.4568
  - 0.7366
- id: 80
  kind: chair
  shape: box
  geom:
  - 36.487441055535825
  - 1.48
  - 36.92744105553582
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 81
  kind: chair
  shape: box
  geom:
  - 36.58763118366388
  - 3.5799999999999996
  - 37.02763118366388
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 82
  kind: chair
  shape: box
  geom:
  - 37.942634900102206
  - 1.48
  - 38.382634900102204
  - 1.92
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 83
  kind: chair
  shape: box
  geom:
  - 38.074662213318156
  - 3.5799999999999996
  - 38.514662213318154
  - 4.02
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 84
  kind: desk
  shape: box
  geom:
  - 36.104619563058215
  - 5.45
  - 38.90461956305821
  - 6.8500000000000005
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 85
  kind: divider
  shape: box
  geom:
  - 36.104619563058215
  - 6.12
  - 38.90461956305821
  - 6.180000000000001
  height_m: 1.25
  texture: plain
  color_a:
  - 0.3866
  - 0.5209
  - 0.6316
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.4252
  - 0.573
  - 0.6948
- id: 86
  kind: chair
  shape: box
  geom:
  - 36.655864607978195
  - 4.880000000000001
  - 37.09586460797819
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 87
  kind: chair
  shape: box
  geom:
  - 36.50080093724288
  - 6.98
  - 36.94080093724288
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 88
  kind: chair
  shape: box
  geom:
  - 38.04931554388925
  - 4.880000000000001
  - 38.48931554388925
  - 5.32
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 89
  kind: chair
  shape: box
  geom:
  - 37.88643482330589
  - 6.98
  - 38.32643482330589
  - 7.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 90
  kind: desk
  shape: box
  geom:
  - 36.104619563058215
  - 8.850000000000001
  - 38.90461956305821
  - 10.25
  height_m: 0.75
  texture: wood
  color_a:
  - 0.82
  - 0.8
  - 0.76
  color_b:
  - 0.82
  - 0.8
  - 0.76
  scale_m: 0.7
  top:
  - 0.9
  - 0.9
  - 0.88
- id: 91
  kind: divider
  shape: box
  geom:
  - 36.104619563058215
  - 9.520000000000001
  - 38.90461956305821
  - 9.58
  height_m: 1.25
  texture: plain
  color_a:
  - 0.338
  - 0.3988
  - 0.6226
  color_b:
  - 0.2
  - 0.2
  - 0.2
  scale_m: 0.3
  top:
  - 0.3718
  - 0.4387
  - 0.6849
- id: 92
  kind: chair
  shape: box
  geom:
  - 36.60521201559009
  - 8.28
  - 37.04521201559009
  - 8.72
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 93
  kind: chair
  shape: box
  geom:
  - 37.96879735343015
  - 8.28
  - 38.408797353430145
  - 8.72
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 94
  kind: chair
  shape: box
  geom:
  - 37.982308229196434
  - 10.38
  - 38.42230822919643
  - 10.820000000000002
  height_m: 1.0
  texture: plain
  color_a:
  - 0.12
  - 0.12
  - 0.15
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.132
  - 0.132
  - 0.165
- id: 95
  kind: wall
  shape: box
  geom:
  - 0.65
  - 16.225
  - 2.5687361379515004
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8824
  - 0.8794
  - 0.8048
  color_b:
  - 0.3406
  - 0.3952
  - 0.4342
  scale_m: 1.184
  top:
  - 0.9706
  - 0.9673
  - 0.8853
- id: 96
  kind: wall
  shape: box
  geom:
  - 3.7687361379515005
  - 16.225
  - 11.223985880405557
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.819
  - 0.8273
  - 0.7651
  color_b:
  - 0.3439
  - 0.4091
  - 0.4244
  scale_m: 1.1477
  top:
  - 0.9009
  - 0.91
  - 0.8416
- id: 97
  kind: wall
  shape: box
  geom:
  - 12.423985880405557
  - 16.225
  - 15.270402915292536
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.826
  - 0.8211
  - 0.8116
  color_b:
  - 0.3173
  - 0.3675
  - 0.4695
  scale_m: 0.9234
  top:
  - 0.9086
  - 0.9032
  - 0.8927
- id: 98
  kind: wall
  shape: box
  geom:
  - 16.470402915292535
  - 16.225
  - 19.5
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8798
  - 0.8564
  - 0.8165
  color_b:
  - 0.3224
  - 0.4293
  - 0.4842
  scale_m: 1.0747
  top:
  - 0.9678
  - 0.9421
  - 0.8982
- id: 99
  kind: wall
  shape: box
  geom:
  - 5.594000123131691
  - 16.3
  - 5.744000123131691
  - 30.35
  height_m: 2.6
  texture: vstripes
  color_a:
  - 0.7522
  - 0.6917
  - 0.6284
  color_b:
  - 0.6919
  - 0.572
  - 0.5108
  scale_m: 0.2786
  top:
  - 0.8274
  - 0.7609
  - 0.6912
- id: 100
  kind: wall
  shape: box
  geom:
  - 12.857768822966884
  - 16.3
  - 13.007768822966883
  - 30.35
  height_m: 2.6
  texture: brick
  color_a:
  - 0.5872
  - 0.2834
  - 0.222
  color_b:
  - 0.8147
  - 0.7944
  - 0.7246
  scale_m: 0.5445
  top:
  - 0.6459
  - 0.3117
  - 0.2442
- id: 101
  kind: desk
  shape: box
  geom:
  - 4.0690001231316915
  - 20.10795396485062
  - 5.469000123131692
  - 20.807953964850622
  height_m: 0.75
  texture: wood
  color_a:
  - 0.8219
  - 0.7046
  - 0.6481
  color_b:
  - 0.8219
  - 0.7046
  - 0.6481
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 102
  kind: chair
  shape: box
  geom:
  - 4.549000123131692
  - 20.93795396485062
  - 4.989000123131691
  - 21.37795396485062
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1264
  - 0.1438
  - 0.2047
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.139
  - 0.1582
  - 0.2251
- id: 103
  kind: desk
  shape: box
  geom:
  - 6.729874054533493
  - 16.500000000000004
  - 7.429874054533492
  - 17.900000000000002
  height_m: 0.75
  texture: wood
  color_a:
  - 0.8293
  - 0.694
  - 0.6762
  color_b:
  - 0.8293
  - 0.694
  - 0.6762
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 104
  kind: chair
  shape: box
  geom:
  - 7.559874054533493
  - 16.980000000000004
  - 7.9998740545334925
  - 17.42
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1138
  - 0.1809
  - 0.2418
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1252
  - 0.199
  - 0.266
- id: 105
  kind: cabinet
  shape: box
  geom:
  - 11.552768822966884
  - 19.162652388889818
  - 12.752768822966884
  - 19.61265238888982
  height_m: 1.8835
  texture: panels
  color_a:
  - 0.4855
  - 0.5819
  - 0.5633
  color_b:
  - 0.3
  - 0.3
  - 0.32
  scale_m: 0.6
  top:
  - 0.534
  - 0.64
  - 0.6196
- id: 106
  kind: desk
  shape: box
  geom:
  - 17.9
  - 19.216457738487996
  - 19.299999999999997
  - 19.916457738488
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7149
  - 0.7029
  - 0.5749
  color_b:
  - 0.7149
  - 0.7029
  - 0.5749
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 107
  kind: chair
  shape: box
  geom:
  - 18.38
  - 20.046457738487998
  - 18.819999999999997
  - 20.486457738487996
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1774
  - 0.1003
  - 0.1897
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1951
  - 0.1103
  - 0.2087
- id: 108
  kind: plant
  shape: circle
  geom:
  - 13.482768822966882
  - 29.8
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 109
  kind: wall
  shape: box
  geom:
  - 21.8
  - 16.225
  - 24.248012907762888
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8702
  - 0.8574
  - 0.8142
  color_b:
  - 0.3605
  - 0.4249
  - 0.4644
  scale_m: 1.0183
  top:
  - 0.9572
  - 0.9432
  - 0.8956
- id: 110
  kind: wall
  shape: box
  geom:
  - 25.448012907762887
  - 16.225
  - 28.126698419478426
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8331
  - 0.8259
  - 0.8061
  color_b:
  - 0.3357
  - 0.4095
  - 0.4477
  scale_m: 1.2254
  top:
  - 0.9164
  - 0.9085
  - 0.8867
- id: 111
  kind: wall
  shape: box
  geom:
  - 29.326698419478426
  - 16.225
  - 33.25981613012246
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8818
  - 0.8697
  - 0.8053
  color_b:
  - 0.3871
  - 0.4214
  - 0.4532
  scale_m: 1.1568
  top:
  - 0.97
  - 0.9567
  - 0.8859
- id: 112
  kind: wall
  shape: box
  geom:
  - 34.45981613012246
  - 16.225
  - 37.30714103909734
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8851
  - 0.8562
  - 0.7811
  color_b:
  - 0.3301
  - 0.391
  - 0.4857
  scale_m: 0.9937
  top:
  - 0.9736
  - 0.9418
  - 0.8593
- id: 113
  kind: wall
  shape: box
  geom:
  - 38.50714103909734
  - 16.225
  - 40.35
  - 16.375
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8134
  - 0.8777
  - 0.799
  color_b:
  - 0.3482
  - 0.3869
  - 0.4126
  scale_m: 1.1677
  top:
  - 0.8947
  - 0.9655
  - 0.8789
- id: 114
  kind: wall
  shape: box
  geom:
  - 26.808268050900658
  - 16.3
  - 26.958268050900656
  - 30.35
  height_m: 2.6
  texture: brick
  color_a:
  - 0.6457
  - 0.3388
  - 0.246
  color_b:
  - 0.7891
  - 0.7682
  - 0.6814
  scale_m: 0.5817
  top:
  - 0.7103
  - 0.3727
  - 0.2706
- id: 115
  kind: wall
  shape: box
  geom:
  - 31.370767721420947
  - 16.3
  - 31.520767721420945
  - 30.35
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8979
  - 0.8784
  - 0.8139
  color_b:
  - 0.2672
  - 0.3684
  - 0.5665
  scale_m: 1.5687
  top:
  - 0.9877
  - 0.9663
  - 0.8952
- id: 116
  kind: wall
  shape: box
  geom:
  - 36.216760412776694
  - 16.3
  - 36.3667604127767
  - 25.171626093033602
  height_m: 2.6
  texture: vstripes
  color_a:
  - 0.7698
  - 0.7276
  - 0.6075
  color_b:
  - 0.6634
  - 0.5988
  - 0.4777
  scale_m: 0.3495
  top:
  - 0.8468
  - 0.8004
  - 0.6683
- id: 117
  kind: wall
  shape: box
  geom:
  - 36.216760412776694
  - 26.3716260930336
  - 36.3667604127767
  - 30.35
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7672
  - 0.8472
  - 0.8544
  color_b:
  - 0.6004
  - 0.6091
  - 0.5815
  scale_m: 0.6083
  top:
  - 0.8439
  - 0.932
  - 0.9399
- id: 118
  kind: desk
  shape: box
  geom:
  - 22.485240263930102
  - 28.75
  - 23.185240263930105
  - 30.15
  height_m: 0.75
  texture: wood
  color_a:
  - 0.6958
  - 0.7123
  - 0.6118
  color_b:
  - 0.6958
  - 0.7123
  - 0.6118
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 119
  kind: chair
  shape: box
  geom:
  - 23.315240263930104
  - 29.23
  - 23.7552402639301
  - 29.669999999999998
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1303
  - 0.1752
  - 0.1978
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1433
  - 0.1927
  - 0.2176
- id: 120
  kind: desk
  shape: box
  geom:
  - 25.283268050900656
  - 21.296983097183855
  - 26.683268050900654
  - 21.996983097183858
  height_m: 0.75
  texture: wood
  color_a:
  - 0.6958
  - 0.7123
  - 0.6118
  color_b:
  - 0.6958
  - 0.7123
  - 0.6118
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 121
  kind: chair
  shape: box
  geom:
  - 25.763268050900656
  - 22.126983097183857
  - 26.203268050900654
  - 22.566983097183854
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1367
  - 0.1257
  - 0.2426
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1504
  - 0.1383
  - 0.2668
- id: 122
  kind: desk
  shape: box
  geom:
  - 25.122302893777324
  - 28.75
  - 25.822302893777326
  - 30.15
  height_m: 0.75
  texture: wood
  color_a:
  - 0.6958
  - 0.7123
  - 0.6118
  color_b:
  - 0.6958
  - 0.7123
  - 0.6118
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 123
  kind: chair
  shape: box
  geom:
  - 24.552302893777327
  - 29.23
  - 24.992302893777325
  - 29.669999999999998
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1213
  - 0.1657
  - 0.1519
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1335
  - 0.1823
  - 0.167
- id: 124
  kind: desk
  shape: box
  geom:
  - 22.000000000000004
  - 19.727878978327936
  - 23.400000000000002
  - 20.42787897832794
  height_m: 0.75
  texture: wood
  color_a:
  - 0.6958
  - 0.7123
  - 0.6118
  color_b:
  - 0.6958
  - 0.7123
  - 0.6118
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 125
  kind: chair
  shape: box
  geom:
  - 22.480000000000004
  - 20.55787897832794
  - 22.92
  - 20.997878978327936
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1486
  - 0.1884
  - 0.2231
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1634
  - 0.2072
  - 0.2454
- id: 126
  kind: plant
  shape: circle
  geom:
  - 22.35
  - 29.8
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 127
  kind: desk
  shape: box
  geom:
  - 29.845767721420945
  - 28.9859322413199
  - 31.245767721420943
  - 29.685932241319904
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7737
  - 0.6219
  - 0.6227
  color_b:
  - 0.7737
  - 0.6219
  - 0.6227
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 128
  kind: chair
  shape: box
  geom:
  - 30.325767721420945
  - 28.415932241319904
  - 30.765767721420943
  - 28.855932241319902
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1802
  - 0.1686
  - 0.2377
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1983
  - 0.1855
  - 0.2615
- id: 129
  kind: desk
  shape: box
  geom:
  - 27.600252895036967
  - 28.75
  - 28.30025289503697
  - 30.15
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7737
  - 0.6219
  - 0.6227
  color_b:
  - 0.7737
  - 0.6219
  - 0.6227
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 130
  kind: chair
  shape: box
  geom:
  - 28.43025289503697
  - 29.23
  - 28.870252895036966
  - 29.669999999999998
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1214
  - 0.1315
  - 0.2312
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1335
  - 0.1446
  - 0.2543
- id: 131
  kind: desk
  shape: box
  geom:
  - 30.54576772142094
  - 26.522936425514093
  - 31.245767721420943
  - 27.92293642551409
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7737
  - 0.6219
  - 0.6227
  color_b:
  - 0.7737
  - 0.6219
  - 0.6227
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 132
  kind: chair
  shape: box
  geom:
  - 29.975767721420944
  - 27.002936425514093
  - 30.41576772142094
  - 27.44293642551409
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1306
  - 0.1707
  - 0.165
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1436
  - 0.1878
  - 0.1816
- id: 133
  kind: desk
  shape: box
  geom:
  - 27.08326805090066
  - 25.306269219378223
  - 27.783268050900663
  - 26.70626921937822
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7737
  - 0.6219
  - 0.6227
  color_b:
  - 0.7737
  - 0.6219
  - 0.6227
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 134
  kind: chair
  shape: box
  geom:
  - 27.913268050900662
  - 25.786269219378223
  - 28.35326805090066
  - 26.22626921937822
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1837
  - 0.1226
  - 0.1999
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.2021
  - 0.1348
  - 0.2199
- id: 135
  kind: cabinet
  shape: box
  geom:
  - 27.063268050900657
  - 19.819955987041993
  - 28.26326805090066
  - 20.269955987041996
  height_m: 1.5161
  texture: panels
  color_a:
  - 0.5757
  - 0.5243
  - 0.6205
  color_b:
  - 0.3
  - 0.3
  - 0.32
  scale_m: 0.6
  top:
  - 0.6332
  - 0.5767
  - 0.6826
- id: 136
  kind: plant
  shape: circle
  geom:
  - 27.433268050900658
  - 29.8
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 137
  kind: desk
  shape: box
  geom:
  - 31.64576772142095
  - 20.083895334913883
  - 32.34576772142095
  - 21.483895334913882
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7357
  - 0.6214
  - 0.6009
  color_b:
  - 0.7357
  - 0.6214
  - 0.6009
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 138
  kind: chair
  shape: box
  geom:
  - 32.47576772142095
  - 20.563895334913884
  - 32.91576772142095
  - 21.00389533491388
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1812
  - 0.1507
  - 0.2088
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.1993
  - 0.1657
  - 0.2296
- id: 139
  kind: desk
  shape: box
  geom:
  - 35.39176041277669
  - 27.655315586372748
  - 36.091760412776694
  - 29.055315586372746
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7357
  - 0.6214
  - 0.6009
  color_b:
  - 0.7357
  - 0.6214
  - 0.6009
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 140
  kind: chair
  shape: box
  geom:
  - 34.82176041277669
  - 28.135315586372748
  - 35.26176041277669
  - 28.575315586372746
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1354
  - 0.1421
  - 0.1852
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.149
  - 0.1564
  - 0.2037
- id: 141
  kind: desk
  shape: box
  geom:
  - 34.69176041277669
  - 24.540375319759494
  - 36.091760412776694
  - 25.240375319759497
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7357
  - 0.6214
  - 0.6009
  color_b:
  - 0.7357
  - 0.6214
  - 0.6009
  scale_m: 0.7
  top:
  - 0.85
  - 0.82
  - 0.75
- id: 142
  kind: chair
  shape: box
  geom:
  - 35.17176041277669
  - 23.970375319759498
  - 35.61176041277669
  - 24.410375319759495
  height_m: 1.0
  texture: plain
  color_a:
  - 0.1336
  - 0.1272
  - 0.2468
  color_b:
  - 0.1
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.147
  - 0.1399
  - 0.2715
- id: 143
  kind: plant
  shape: circle
  geom:
  - 31.995767721420947
  - 29.8
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 144
  kind: plant
  shape: circle
  geom:
  - 36.8417604127767
  - 29.8
  - 0.25
  height_m: 1.2
  texture: wood
  color_a:
  - 0.2
  - 0.5
  - 0.2
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.25
  - 0.6
  - 0.2
- id: 145
  kind: wall
  shape: box
  geom:
  - 19.425
  - 0.65
  - 19.575
  - 4.5
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8387
  - 0.8171
  - 0.8015
  color_b:
  - 0.3798
  - 0.4097
  - 0.4649
  scale_m: 1.11
  top:
  - 0.9225
  - 0.8988
  - 0.8817
- id: 146
  kind: wall
  shape: box
  geom:
  - 19.425
  - 6.0
  - 19.575
  - 14.0
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8287
  - 0.8607
  - 0.7804
  color_b:
  - 0.319
  - 0.4369
  - 0.4406
  scale_m: 1.123
  top:
  - 0.9115
  - 0.9467
  - 0.8584
- id: 147
  kind: wall
  shape: box
  geom:
  - 21.725
  - 0.65
  - 21.875
  - 9.5
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8691
  - 0.8528
  - 0.8375
  color_b:
  - 0.3418
  - 0.3767
  - 0.4671
  scale_m: 0.9087
  top:
  - 0.956
  - 0.9381
  - 0.9213
- id: 148
  kind: wall
  shape: box
  geom:
  - 21.725
  - 11.1
  - 21.875
  - 14.0
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8727
  - 0.815
  - 0.7954
  color_b:
  - 0.3459
  - 0.3876
  - 0.4765
  scale_m: 1.0633
  top:
  - 0.9599
  - 0.8965
  - 0.8749
- id: 149
  kind: wall
  shape: box
  geom:
  - 19.425
  - 16.3
  - 19.575
  - 25.5
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8587
  - 0.8307
  - 0.7791
  color_b:
  - 0.3289
  - 0.3857
  - 0.444
  scale_m: 1.0924
  top:
  - 0.9446
  - 0.9138
  - 0.857
- id: 150
  kind: wall
  shape: box
  geom:
  - 19.425
  - 26.9
  - 19.575
  - 30.35
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8134
  - 0.8519
  - 0.803
  color_b:
  - 0.3618
  - 0.3603
  - 0.4829
  scale_m: 0.8274
  top:
  - 0.8948
  - 0.9371
  - 0.8832
- id: 151
  kind: wall
  shape: box
  geom:
  - 21.725
  - 16.3
  - 21.875
  - 30.35
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8451
  - 0.8278
  - 0.7812
  color_b:
  - 0.3202
  - 0.3746
  - 0.4452
  scale_m: 1.1102
  top:
  - 0.9296
  - 0.9106
  - 0.8593
