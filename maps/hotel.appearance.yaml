version: 1
world: hotel
seed: 0
mode: elements
floor:
  color_a:
  - 0.45
  - 0.15
  - 0.18
  color_b:
  - 0.38
  - 0.12
  - 0.15
  tile_m: 1.0
ceiling:
  color:
  - 0.93
  - 0.92
  - 0.88
  height_m: 2.6
  light_color:
  - 1.0
  - 0.95
  - 0.85
  light_period_m: 4.0
elements:
- id: 1
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 4.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8804
  - 0.8977
  - 0.802
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 2
  kind: wall
  shape: box
  geom:
  - 0.5
  - 12.75
  - 4.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8964
  - 0.9017
  - 0.8348
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 3
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 0.65
  - 12.9
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8349
  - 0.8063
  - 0.6754
  color_b:
  - 0.5361
  - 0.5619
  - 0.5891
  scale_m: 1.6898
  top:
  - 0.9184
  - 0.8869
  - 0.743
- id: 4
  kind: wall
  shape: box
  geom:
  - 68.35
  - 5.2
  - 68.5
  - 8.200000000000001
  height_m: 2.6
  texture: panels
  color_a:
  - 0.7
  - 0.8
  - 0.9
  color_b:
  - 0.5
  - 0.7
  - 0.95
  scale_m: 0.8
  top:
  - 0.77
  - 0.88
  - 0.99
- id: 5
  kind: wall
  shape: box
  geom:
  - 68.35
  - 0.5
  - 68.5
  - 5.2
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9133
  - 0.8683
  - 0.8277
  color_b:
  - 0.6383
  - 0.6236
  - 0.6244
  scale_m: 0.4239
  top:
  - 1.0
  - 0.9552
  - 0.9105
- id: 6
  kind: wall
  shape: box
  geom:
  - 68.35
  - 8.200000000000001
  - 68.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8908
  - 0.8659
  - 0.7813
  color_b:
  - 0.5763
  - 0.5895
  - 0.5987
  scale_m: 0.5222
  top:
  - 0.9799
  - 0.9525
  - 0.8594
- id: 7
  kind: counter
  shape: box
  geom:
  - 1.1
  - 1.3
  - 1.8
  - 3.5
  height_m: 1.1
  texture: wood
  color_a:
  - 0.4
  - 0.25
  - 0.15
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.8
  top:
  - 0.25
  - 0.2
  - 0.15
- id: 8
  kind: plant
  shape: circle
  geom:
  - 1.5
  - 11.9
  - 0.3
  height_m: 1.4
  texture: wood
  color_a:
  - 0.15
  - 0.45
  - 0.15
  color_b:
  - 0.1
  - 0.3
  - 0.1
  scale_m: 0.2
  top:
  - 0.2
  - 0.55
  - 0.2
- id: 9
  kind: obstacle
  shape: box
  geom:
  - 2.7
  - 12.1
  - 4.1
  - 12.6
  height_m: 0.45
  texture: plain
  color_a:
  - 0.5
  - 0.2
  - 0.2
  color_b:
  - 0.3
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.55
  - 0.22
  - 0.22
- id: 10
  kind: wall
  shape: box
  geom:
  - 4.425
  - 0.5
  - 4.575
  - 5.5
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8499
  - 0.83
  - 0.742
  color_b:
  - 0.4216
  - 0.2701
  - 0.1807
  scale_m: 0.7396
  top:
  - 0.9349
  - 0.913
  - 0.8162
- id: 11
  kind: bed
  shape: box
  geom:
  - 6.370661653746907
  - 0.65
  - 7.970661653746907
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 12
  kind: nightstand
  shape: box
  geom:
  - 8.038947982594706
  - 0.65
  - 8.438947982594707
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 13
  kind: desk
  shape: box
  geom:
  - 7.721130772884689
  - 3.6476527151610845
  - 8.3
  - 4.947652715161085
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 14
  kind: wardrobe
  shape: box
  geom:
  - 6.882882783335993
  - 4.65
  - 8.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 15
  kind: wall
  shape: box
  geom:
  - 8.425
  - 0.5
  - 8.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9012
  - 0.8749
  - 0.8285
  color_b:
  - 0.6055
  - 0.584
  - 0.593
  scale_m: 0.4035
  top:
  - 0.9914
  - 0.9624
  - 0.9114
- id: 16
  kind: door
  shape: box
  geom:
  - 9.0
  - 5.37
  - 10.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4531
  - 0.272
  - 0.1408
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 17
  kind: wall
  shape: box
  geom:
  - 8.95
  - 5.4
  - 9.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 18
  kind: wall
  shape: box
  geom:
  - 10.1
  - 5.4
  - 10.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 19
  kind: bed
  shape: box
  geom:
  - 10.385198446231076
  - 0.65
  - 11.985198446231076
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 20
  kind: nightstand
  shape: box
  geom:
  - 12.049910889614946
  - 0.65
  - 12.449910889614946
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 21
  kind: desk
  shape: box
  geom:
  - 11.712423127448291
  - 3.6494987458190375
  - 12.3
  - 4.949498745819038
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 22
  kind: wardrobe
  shape: box
  geom:
  - 10.918134266207561
  - 4.65
  - 12.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 23
  kind: wall
  shape: box
  geom:
  - 12.425
  - 0.5
  - 12.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9284
  - 0.8761
  - 0.8191
  color_b:
  - 0.6281
  - 0.6328
  - 0.5886
  scale_m: 0.6147
  top:
  - 1.0
  - 0.9638
  - 0.901
- id: 24
  kind: door
  shape: box
  geom:
  - 13.0
  - 5.37
  - 14.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4487
  - 0.2728
  - 0.1447
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 25
  kind: wall
  shape: box
  geom:
  - 12.95
  - 5.4
  - 13.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 26
  kind: wall
  shape: box
  geom:
  - 14.1
  - 5.4
  - 14.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 27
  kind: bed
  shape: box
  geom:
  - 14.399591196639031
  - 0.65
  - 15.999591196639031
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 28
  kind: nightstand
  shape: box
  geom:
  - 16.069176721838716
  - 0.65
  - 16.469176721838714
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 29
  kind: desk
  shape: box
  geom:
  - 15.684124096573859
  - 3.6469804546291034
  - 16.3
  - 4.946980454629103
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 30
  kind: wardrobe
  shape: box
  geom:
  - 14.888098119169396
  - 4.65
  - 16.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 31
  kind: wall
  shape: box
  geom:
  - 16.425
  - 0.5
  - 16.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8887
  - 0.8443
  - 0.8033
  color_b:
  - 0.6268
  - 0.573
  - 0.5913
  scale_m: 0.441
  top:
  - 0.9776
  - 0.9287
  - 0.8836
- id: 32
  kind: bed
  shape: box
  geom:
  - 18.374860447840934
  - 0.65
  - 19.974860447840936
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 33
  kind: nightstand
  shape: box
  geom:
  - 20.035112652773094
  - 0.65
  - 20.435112652773093
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 34
  kind: desk
  shape: box
  geom:
  - 19.687227645279474
  - 3.621950985405323
  - 20.3
  - 4.921950985405323
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 35
  kind: wardrobe
  shape: box
  geom:
  - 18.878542741108586
  - 4.65
  - 20.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 36
  kind: wall
  shape: box
  geom:
  - 20.425
  - 0.5
  - 20.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.907
  - 0.9014
  - 0.8356
  color_b:
  - 0.6077
  - 0.572
  - 0.6022
  scale_m: 0.4246
  top:
  - 0.9976
  - 0.9916
  - 0.9191
- id: 37
  kind: door
  shape: box
  geom:
  - 21.0
  - 5.37
  - 22.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4458
  - 0.2865
  - 0.1588
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 38
  kind: wall
  shape: box
  geom:
  - 20.95
  - 5.4
  - 21.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 39
  kind: wall
  shape: box
  geom:
  - 22.1
  - 5.4
  - 22.150000000000002
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 40
  kind: bed
  shape: box
  geom:
  - 22.375664848738047
  - 0.65
  - 23.97566484873805
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 41
  kind: nightstand
  shape: box
  geom:
  - 24.02676626952075
  - 0.65
  - 24.426766269520748
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 42
  kind: desk
  shape: box
  geom:
  - 23.69514243116653
  - 3.6621913157124073
  - 24.3
  - 4.962191315712407
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 43
  kind: wardrobe
  shape: box
  geom:
  - 22.920951846169853
  - 4.65
  - 24.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 44
  kind: wall
  shape: box
  geom:
  - 24.425
  - 0.5
  - 24.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8963
  - 0.8798
  - 0.8045
  color_b:
  - 0.6358
  - 0.6302
  - 0.6259
  scale_m: 0.4833
  top:
  - 0.986
  - 0.9678
  - 0.885
- id: 45
  kind: door
  shape: box
  geom:
  - 25.0
  - 5.37
  - 26.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4558
  - 0.2893
  - 0.1481
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 46
  kind: wall
  shape: box
  geom:
  - 24.95
  - 5.4
  - 25.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 47
  kind: wall
  shape: box
  geom:
  - 26.1
  - 5.4
  - 26.150000000000002
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 48
  kind: bed
  shape: box
  geom:
  - 26.38763335267004
  - 0.65
  - 27.98763335267004
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 49
  kind: nightstand
  shape: box
  geom:
  - 28.049061733139443
  - 0.65
  - 28.44906173313944
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 50
  kind: desk
  shape: box
  geom:
  - 27.707448096263782
  - 3.637187093874089
  - 28.3
  - 4.937187093874089
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 51
  kind: wardrobe
  shape: box
  geom:
  - 26.9042107229005
  - 4.65
  - 28.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 52
  kind: wall
  shape: box
  geom:
  - 28.425
  - 0.5
  - 28.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9061
  - 0.8588
  - 0.8045
  color_b:
  - 0.6162
  - 0.6361
  - 0.605
  scale_m: 0.556
  top:
  - 0.9967
  - 0.9447
  - 0.8849
- id: 53
  kind: bed
  shape: box
  geom:
  - 30.38442183525389
  - 0.65
  - 31.98442183525389
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 54
  kind: nightstand
  shape: box
  geom:
  - 32.0626543961882
  - 0.65
  - 32.4626543961882
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 55
  kind: desk
  shape: box
  geom:
  - 31.707366620202976
  - 3.6651007858127413
  - 32.3
  - 4.965100785812742
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 56
  kind: wardrobe
  shape: box
  geom:
  - 30.89732018380078
  - 4.65
  - 32.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 57
  kind: wall
  shape: box
  geom:
  - 32.425
  - 0.5
  - 32.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9085
  - 0.8537
  - 0.853
  color_b:
  - 0.6089
  - 0.5859
  - 0.5657
  scale_m: 0.4143
  top:
  - 0.9994
  - 0.9391
  - 0.9383
- id: 58
  kind: door
  shape: box
  geom:
  - 33.0
  - 5.37
  - 34.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4451
  - 0.2826
  - 0.1589
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 59
  kind: wall
  shape: box
  geom:
  - 32.95
  - 5.4
  - 33.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 60
  kind: wall
  shape: box
  geom:
  - 34.1
  - 5.4
  - 34.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 61
  kind: bed
  shape: box
  geom:
  - 34.3912503663001
  - 0.65
  - 35.9912503663001
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 62
  kind: nightstand
  shape: box
  geom:
  - 36.05944021852144
  - 0.65
  - 36.459440218521436
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 63
  kind: desk
  shape: box
  geom:
  - 35.67110054862927
  - 3.649949675881157
  - 36.3
  - 4.949949675881157
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 64
  kind: wardrobe
  shape: box
  geom:
  - 34.92059163885196
  - 4.65
  - 36.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 65
  kind: wall
  shape: box
  geom:
  - 36.425
  - 0.5
  - 36.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9123
  - 0.8872
  - 0.8378
  color_b:
  - 0.5799
  - 0.5945
  - 0.6172
  scale_m: 0.4423
  top:
  - 1.0
  - 0.9759
  - 0.9216
- id: 66
  kind: door
  shape: box
  geom:
  - 37.0
  - 5.37
  - 38.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4525
  - 0.2873
  - 0.148
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 67
  kind: wall
  shape: box
  geom:
  - 36.95
  - 5.4
  - 37.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 68
  kind: wall
  shape: box
  geom:
  - 38.1
  - 5.4
  - 38.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 69
  kind: bed
  shape: box
  geom:
  - 38.40332997934645
  - 0.65
  - 40.003329979346454
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 70
  kind: nightstand
  shape: box
  geom:
  - 40.05161103275806
  - 0.65
  - 40.45161103275806
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 71
  kind: desk
  shape: box
  geom:
  - 39.72740731500149
  - 3.640183395584433
  - 40.3
  - 4.940183395584433
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 72
  kind: wardrobe
  shape: box
  geom:
  - 38.92008244091969
  - 4.65
  - 40.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 73
  kind: wall
  shape: box
  geom:
  - 40.425
  - 0.5
  - 40.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8642
  - 0.8957
  - 0.8347
  color_b:
  - 0.6122
  - 0.5687
  - 0.5969
  scale_m: 0.4628
  top:
  - 0.9507
  - 0.9852
  - 0.9182
- id: 74
  kind: bed
  shape: box
  geom:
  - 42.37562977360388
  - 0.65
  - 43.975629773603885
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 75
  kind: nightstand
  shape: box
  geom:
  - 44.0243077619574
  - 0.65
  - 44.4243077619574
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 76
  kind: desk
  shape: box
  geom:
  - 43.720096985869624
  - 3.660639797611527
  - 44.3
  - 4.960639797611527
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 77
  kind: wardrobe
  shape: box
  geom:
  - 42.908986356428464
  - 4.65
  - 44.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 78
  kind: wall
  shape: box
  geom:
  - 44.425
  - 0.5
  - 44.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.872
  - 0.9134
  - 0.8555
  color_b:
  - 0.6026
  - 0.6209
  - 0.583
  scale_m: 0.579
  top:
  - 0.9592
  - 1.0
  - 0.941
- id: 79
  kind: door
  shape: box
  geom:
  - 45.0
  - 5.37
  - 46.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4427
  - 0.2828
  - 0.1567
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 80
  kind: wall
  shape: box
  geom:
  - 44.95
  - 5.4
  - 45.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 81
  kind: wall
  shape: box
  geom:
  - 46.1
  - 5.4
  - 46.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 82
  kind: bed
  shape: box
  geom:
  - 46.42480916816313
  - 0.65
  - 48.02480916816313
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 83
  kind: nightstand
  shape: box
  geom:
  - 48.06209439423861
  - 0.65
  - 48.46209439423861
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 84
  kind: desk
  shape: box
  geom:
  - 47.67095136287833
  - 3.6490026825154303
  - 48.3
  - 4.94900268251543
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 85
  kind: wardrobe
  shape: box
  geom:
  - 46.907676399335124
  - 4.65
  - 48.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 86
  kind: wall
  shape: box
  geom:
  - 48.425
  - 0.5
  - 48.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9349
  - 0.9198
  - 0.8441
  color_b:
  - 0.5757
  - 0.5964
  - 0.5658
  scale_m: 0.6167
  top:
  - 1.0
  - 1.0
  - 0.9285
- id: 87
  kind: door
  shape: box
  geom:
  - 49.0
  - 5.37
  - 50.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4457
  - 0.278
  - 0.153
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 88
  kind: wall
  shape: box
  geom:
  - 48.95
  - 5.4
  - 49.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 89
  kind: wall
  shape: box
  geom:
  - 50.1
  - 5.4
  - 50.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 90
  kind: bed
  shape: box
  geom:
  - 50.38784579897178
  - 0.65
  - 51.98784579897178
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 91
  kind: nightstand
  shape: box
  geom:
  - 52.03729427349589
  - 0.65
  - 52.43729427349589
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 92
  kind: desk
  shape: box
  geom:
  - 51.68359313304188
  - 3.6284548564493537
  - 52.3
  - 4.9284548564493535
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 93
  kind: wardrobe
  shape: box
  geom:
  - 50.91912218309866
  - 4.65
  - 52.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 94
  kind: wall
  shape: box
  geom:
  - 52.425
  - 0.5
  - 52.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9297
  - 0.8722
  - 0.8248
  color_b:
  - 0.5666
  - 0.5884
  - 0.6321
  scale_m: 0.5432
  top:
  - 1.0
  - 0.9594
  - 0.9073
- id: 95
  kind: bed
  shape: box
  geom:
  - 54.39499934375296
  - 0.65
  - 55.99499934375296
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 96
  kind: nightstand
  shape: box
  geom:
  - 56.078040088251996
  - 0.65
  - 56.478040088251994
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 97
  kind: desk
  shape: box
  geom:
  - 55.708513171630194
  - 3.637648156793302
  - 56.3
  - 4.937648156793302
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 98
  kind: wardrobe
  shape: box
  geom:
  - 54.90654447018835
  - 4.65
  - 56.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 99
  kind: wall
  shape: box
  geom:
  - 56.425
  - 0.5
  - 56.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9319
  - 0.905
  - 0.8247
  color_b:
  - 0.597
  - 0.6378
  - 0.6333
  scale_m: 0.4977
  top:
  - 1.0
  - 0.9955
  - 0.9072
- id: 100
  kind: door
  shape: box
  geom:
  - 57.0
  - 5.37
  - 58.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4443
  - 0.2767
  - 0.1459
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 101
  kind: wall
  shape: box
  geom:
  - 56.95
  - 5.4
  - 57.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 102
  kind: wall
  shape: box
  geom:
  - 58.1
  - 5.4
  - 58.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 103
  kind: bed
  shape: box
  geom:
  - 58.387721788895156
  - 0.65
  - 59.98772178889516
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 104
  kind: nightstand
  shape: box
  geom:
  - 60.05478844360156
  - 0.65
  - 60.45478844360156
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 105
  kind: desk
  shape: box
  geom:
  - 59.70017072694275
  - 3.6588986480097536
  - 60.3
  - 4.958898648009754
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 106
  kind: wardrobe
  shape: box
  geom:
  - 58.92909133107036
  - 4.65
  - 60.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 107
  kind: wall
  shape: box
  geom:
  - 60.425
  - 0.5
  - 60.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8868
  - 0.8966
  - 0.793
  color_b:
  - 0.5964
  - 0.5698
  - 0.5786
  scale_m: 0.4986
  top:
  - 0.9755
  - 0.9863
  - 0.8723
- id: 108
  kind: door
  shape: box
  geom:
  - 61.0
  - 5.37
  - 62.1
  - 5.430000000000001
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4574
  - 0.274
  - 0.1493
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 109
  kind: wall
  shape: box
  geom:
  - 60.95
  - 5.4
  - 61.0
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 110
  kind: wall
  shape: box
  geom:
  - 62.1
  - 5.4
  - 62.15
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 111
  kind: bed
  shape: box
  geom:
  - 62.41466124452818
  - 0.65
  - 64.01466124452818
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 112
  kind: nightstand
  shape: box
  geom:
  - 64.0611178759694
  - 0.65
  - 64.4611178759694
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 113
  kind: desk
  shape: box
  geom:
  - 63.70636234711325
  - 3.6771272308927228
  - 64.3
  - 4.977127230892723
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 114
  kind: wardrobe
  shape: box
  geom:
  - 62.87738436512638
  - 4.65
  - 64.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 115
  kind: wall
  shape: box
  geom:
  - 64.425
  - 0.5
  - 64.575
  - 5.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8615
  - 0.8736
  - 0.8123
  color_b:
  - 0.6116
  - 0.6109
  - 0.5872
  scale_m: 0.4708
  top:
  - 0.9476
  - 0.961
  - 0.8936
- id: 116
  kind: bed
  shape: box
  geom:
  - 66.39522546000696
  - 0.65
  - 67.99522546000695
  - 2.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 117
  kind: nightstand
  shape: box
  geom:
  - 68.05794070862093
  - 0.65
  - 68.45794070862094
  - 1.1
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 118
  kind: desk
  shape: box
  geom:
  - 67.67236333627748
  - 3.629388942460342
  - 68.3
  - 4.929388942460342
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 119
  kind: wardrobe
  shape: box
  geom:
  - 66.87357294445805
  - 4.65
  - 68.1
  - 5.25
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 120
  kind: wall
  shape: box
  geom:
  - 4.5
  - 5.425
  - 5.0
  - 5.575
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8859
  - 0.8772
  - 0.7281
  color_b:
  - 0.4436
  - 0.2966
  - 0.1875
  scale_m: 0.9189
  top:
  - 0.9744
  - 0.965
  - 0.8009
- id: 121
  kind: wall
  shape: box
  geom:
  - 6.1
  - 5.425
  - 9.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.7878
  - 0.4897
  - 0.404
  color_b:
  - 0.6739
  - 0.1685
  - 0.5475
  scale_m: 2.9
  top:
  - 0.9369
  - 0.9403
  - 0.8166
- id: 122
  kind: wall
  shape: box
  geom:
  - 10.1
  - 5.425
  - 13.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8129
  - 0.4875
  - 0.3933
  color_b:
  - 0.6952
  - 0.5648
  - 0.1738
  scale_m: 2.9
  top:
  - 0.9688
  - 0.9211
  - 0.8165
- id: 123
  kind: wall
  shape: box
  geom:
  - 14.1
  - 5.425
  - 17.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.7957
  - 0.5155
  - 0.4023
  color_b:
  - 0.4625
  - 0.185
  - 0.74
  scale_m: 2.9
  top:
  - 0.9803
  - 0.9198
  - 0.8543
- id: 124
  kind: wall
  shape: box
  geom:
  - 18.1
  - 5.425
  - 21.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8175
  - 0.4944
  - 0.4172
  color_b:
  - 0.1748
  - 0.3058
  - 0.699
  scale_m: 2.9
  top:
  - 1.0
  - 0.8895
  - 0.833
- id: 125
  kind: wall
  shape: box
  geom:
  - 22.1
  - 5.425
  - 25.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4373
  - 0.5802
  - 0.8579
  color_b:
  - 0.1595
  - 0.638
  - 0.2791
  scale_m: 2.9
  top:
  - 0.9668
  - 0.8869
  - 0.7923
- id: 126
  kind: wall
  shape: box
  geom:
  - 26.1
  - 5.425
  - 29.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4622
  - 0.6061
  - 0.8499
  color_b:
  - 0.6751
  - 0.1688
  - 0.1688
  scale_m: 2.9
  top:
  - 0.948
  - 0.9423
  - 0.8019
- id: 127
  kind: wall
  shape: box
  geom:
  - 30.1
  - 5.425
  - 33.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4553
  - 0.6173
  - 0.8699
  color_b:
  - 0.1805
  - 0.7218
  - 0.7218
  scale_m: 2.9
  top:
  - 0.9638
  - 0.9578
  - 0.7969
- id: 128
  kind: wall
  shape: box
  geom:
  - 34.1
  - 5.425
  - 37.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4515
  - 0.6037
  - 0.8349
  color_b:
  - 0.4191
  - 0.6706
  - 0.1676
  scale_m: 2.9
  top:
  - 0.9403
  - 0.9379
  - 0.8108
- id: 129
  kind: wall
  shape: box
  geom:
  - 38.1
  - 5.425
  - 41.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4917
  - 0.7608
  - 0.511
  color_b:
  - 0.4471
  - 0.7153
  - 0.1788
  scale_m: 2.9
  top:
  - 0.9596
  - 0.9444
  - 0.831
- id: 130
  kind: wall
  shape: box
  geom:
  - 42.1
  - 5.425
  - 45.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4918
  - 0.744
  - 0.5177
  color_b:
  - 0.759
  - 0.6167
  - 0.1897
  scale_m: 2.9
  top:
  - 0.9692
  - 0.9027
  - 0.8116
- id: 131
  kind: wall
  shape: box
  geom:
  - 46.1
  - 5.425
  - 49.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4862
  - 0.7334
  - 0.4917
  color_b:
  - 0.1722
  - 0.3013
  - 0.6887
  scale_m: 2.9
  top:
  - 0.9282
  - 0.928
  - 0.7776
- id: 132
  kind: wall
  shape: box
  geom:
  - 50.1
  - 5.425
  - 53.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4918
  - 0.7411
  - 0.4816
  color_b:
  - 0.1488
  - 0.5952
  - 0.5952
  scale_m: 2.9
  top:
  - 0.9647
  - 0.9539
  - 0.7869
- id: 133
  kind: wall
  shape: box
  geom:
  - 54.1
  - 5.425
  - 57.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8323
  - 0.7319
  - 0.4032
  color_b:
  - 0.3629
  - 0.1451
  - 0.5806
  scale_m: 2.9
  top:
  - 0.9875
  - 0.9373
  - 0.833
- id: 134
  kind: wall
  shape: box
  geom:
  - 58.1
  - 5.425
  - 61.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8315
  - 0.7546
  - 0.3901
  color_b:
  - 0.1765
  - 0.7058
  - 0.3088
  scale_m: 2.9
  top:
  - 1.0
  - 0.9231
  - 0.8016
- id: 135
  kind: wall
  shape: box
  geom:
  - 62.1
  - 5.425
  - 65.0
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8576
  - 0.7659
  - 0.3887
  color_b:
  - 0.5882
  - 0.1471
  - 0.4779
  scale_m: 2.9
  top:
  - 0.9302
  - 0.9674
  - 0.8337
- id: 136
  kind: wall
  shape: box
  geom:
  - 66.1
  - 5.425
  - 68.35
  - 5.575
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8565
  - 0.7332
  - 0.3924
  color_b:
  - 0.5502
  - 0.1376
  - 0.1376
  scale_m: 2.25
  top:
  - 0.9437
  - 0.9259
  - 0.8542
- id: 137
  kind: wall
  shape: box
  geom:
  - 4.425
  - 7.9
  - 4.575
  - 12.9
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8534
  - 0.8405
  - 0.725
  color_b:
  - 0.428
  - 0.3035
  - 0.2135
  scale_m: 0.8549
  top:
  - 0.9388
  - 0.9246
  - 0.7975
- id: 138
  kind: door
  shape: box
  geom:
  - 5.0
  - 7.97
  - 6.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4524
  - 0.2896
  - 0.1577
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 139
  kind: wall
  shape: box
  geom:
  - 4.95
  - 7.9
  - 5.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 140
  kind: wall
  shape: box
  geom:
  - 6.1
  - 7.9
  - 6.1499999999999995
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 141
  kind: bed
  shape: box
  geom:
  - 6.385194336831088
  - 10.65
  - 7.985194336831087
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 142
  kind: nightstand
  shape: box
  geom:
  - 8.052215277298183
  - 12.3
  - 8.452215277298183
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 143
  kind: desk
  shape: box
  geom:
  - 7.690703382494182
  - 8.472110007698554
  - 8.3
  - 9.772110007698554
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 144
  kind: wardrobe
  shape: box
  geom:
  - 6.876394812767269
  - 8.15
  - 8.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 145
  kind: wall
  shape: box
  geom:
  - 8.425
  - 7.9
  - 8.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8984
  - 0.8965
  - 0.7908
  color_b:
  - 0.5936
  - 0.5658
  - 0.5835
  scale_m: 0.449
  top:
  - 0.9883
  - 0.9862
  - 0.8698
- id: 146
  kind: door
  shape: box
  geom:
  - 9.0
  - 7.97
  - 10.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.452
  - 0.2714
  - 0.1438
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 147
  kind: wall
  shape: box
  geom:
  - 8.95
  - 7.9
  - 9.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 148
  kind: wall
  shape: box
  geom:
  - 10.1
  - 7.9
  - 10.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 149
  kind: bed
  shape: box
  geom:
  - 10.413481921180637
  - 10.65
  - 12.013481921180636
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 150
  kind: nightstand
  shape: box
  geom:
  - 12.046545409229797
  - 12.3
  - 12.446545409229797
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 151
  kind: desk
  shape: box
  geom:
  - 11.726812079498561
  - 8.461645562009725
  - 12.3
  - 9.761645562009726
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 152
  kind: wardrobe
  shape: box
  geom:
  - 10.900104615182
  - 8.15
  - 12.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 153
  kind: wall
  shape: box
  geom:
  - 12.425
  - 7.9
  - 12.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9305
  - 0.8964
  - 0.8165
  color_b:
  - 0.5637
  - 0.5998
  - 0.5786
  scale_m: 0.5876
  top:
  - 1.0
  - 0.986
  - 0.8982
- id: 154
  kind: bed
  shape: box
  geom:
  - 14.374302682523231
  - 10.65
  - 15.97430268252323
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 155
  kind: nightstand
  shape: box
  geom:
  - 16.060038203271496
  - 12.3
  - 16.460038203271495
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 156
  kind: desk
  shape: box
  geom:
  - 15.723651889304822
  - 8.472129015154922
  - 16.3
  - 9.772129015154922
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 157
  kind: wardrobe
  shape: box
  geom:
  - 14.898737494607683
  - 8.15
  - 16.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 158
  kind: wall
  shape: box
  geom:
  - 16.425
  - 7.9
  - 16.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9136
  - 0.8796
  - 0.8595
  color_b:
  - 0.6181
  - 0.6382
  - 0.5961
  scale_m: 0.5461
  top:
  - 1.0
  - 0.9676
  - 0.9454
- id: 159
  kind: door
  shape: box
  geom:
  - 17.0
  - 7.97
  - 18.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4596
  - 0.2756
  - 0.1551
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 160
  kind: wall
  shape: box
  geom:
  - 16.95
  - 7.9
  - 17.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 161
  kind: wall
  shape: box
  geom:
  - 18.1
  - 7.9
  - 18.150000000000002
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 162
  kind: bed
  shape: box
  geom:
  - 18.41768837176088
  - 10.65
  - 20.017688371760883
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 163
  kind: nightstand
  shape: box
  geom:
  - 20.02779384252122
  - 12.3
  - 20.42779384252122
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 164
  kind: desk
  shape: box
  geom:
  - 19.676128215598283
  - 8.476339073826368
  - 20.3
  - 9.77633907382637
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 165
  kind: wardrobe
  shape: box
  geom:
  - 18.874797280599072
  - 8.15
  - 20.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 166
  kind: wall
  shape: box
  geom:
  - 20.425
  - 7.9
  - 20.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8885
  - 0.841
  - 0.8504
  color_b:
  - 0.6038
  - 0.5672
  - 0.5827
  scale_m: 0.5036
  top:
  - 0.9773
  - 0.9251
  - 0.9354
- id: 167
  kind: door
  shape: box
  geom:
  - 21.0
  - 7.97
  - 22.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4527
  - 0.2763
  - 0.1465
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 168
  kind: wall
  shape: box
  geom:
  - 20.95
  - 7.9
  - 21.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 169
  kind: wall
  shape: box
  geom:
  - 22.1
  - 7.9
  - 22.150000000000002
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 170
  kind: bed
  shape: box
  geom:
  - 22.413302979900948
  - 10.65
  - 24.01330297990095
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 171
  kind: nightstand
  shape: box
  geom:
  - 24.043347356260014
  - 12.3
  - 24.443347356260013
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 172
  kind: desk
  shape: box
  geom:
  - 23.688998844168726
  - 8.451851151978905
  - 24.3
  - 9.751851151978906
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 173
  kind: wardrobe
  shape: box
  geom:
  - 22.8941723131061
  - 8.15
  - 24.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 174
  kind: wall
  shape: box
  geom:
  - 24.425
  - 7.9
  - 24.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9201
  - 0.9006
  - 0.8225
  color_b:
  - 0.5652
  - 0.6062
  - 0.619
  scale_m: 0.5694
  top:
  - 1.0
  - 0.9906
  - 0.9048
- id: 175
  kind: bed
  shape: box
  geom:
  - 26.388329328424817
  - 10.65
  - 27.98832932842482
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 176
  kind: nightstand
  shape: box
  geom:
  - 28.038085153672526
  - 12.3
  - 28.438085153672525
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 177
  kind: desk
  shape: box
  geom:
  - 27.727464924254065
  - 8.44270513945027
  - 28.3
  - 9.74270513945027
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 178
  kind: wardrobe
  shape: box
  geom:
  - 26.90831370152438
  - 8.15
  - 28.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 179
  kind: wall
  shape: box
  geom:
  - 28.425
  - 7.9
  - 28.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9036
  - 0.8585
  - 0.8288
  color_b:
  - 0.5867
  - 0.6052
  - 0.6258
  scale_m: 0.6099
  top:
  - 0.994
  - 0.9443
  - 0.9116
- id: 180
  kind: door
  shape: box
  geom:
  - 29.0
  - 7.97
  - 30.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.449
  - 0.2735
  - 0.1403
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 181
  kind: wall
  shape: box
  geom:
  - 28.95
  - 7.9
  - 29.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 182
  kind: wall
  shape: box
  geom:
  - 30.1
  - 7.9
  - 30.150000000000002
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 183
  kind: bed
  shape: box
  geom:
  - 30.38569744626105
  - 10.65
  - 31.985697446261053
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 184
  kind: nightstand
  shape: box
  geom:
  - 32.028692701612016
  - 12.3
  - 32.428692701612015
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 185
  kind: desk
  shape: box
  geom:
  - 31.71392903018263
  - 8.434985566397172
  - 32.3
  - 9.734985566397173
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 186
  kind: wardrobe
  shape: box
  geom:
  - 30.915485366282613
  - 8.15
  - 32.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 187
  kind: wall
  shape: box
  geom:
  - 32.425
  - 7.9
  - 32.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9385
  - 0.8484
  - 0.8477
  color_b:
  - 0.6086
  - 0.5864
  - 0.6009
  scale_m: 0.5017
  top:
  - 1.0
  - 0.9332
  - 0.9325
- id: 188
  kind: door
  shape: box
  geom:
  - 33.0
  - 7.97
  - 34.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4552
  - 0.2816
  - 0.1425
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 189
  kind: wall
  shape: box
  geom:
  - 32.95
  - 7.9
  - 33.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 190
  kind: wall
  shape: box
  geom:
  - 34.1
  - 7.9
  - 34.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 191
  kind: bed
  shape: box
  geom:
  - 34.37113628964003
  - 10.65
  - 35.97113628964003
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 192
  kind: nightstand
  shape: box
  geom:
  - 36.02301953934555
  - 12.3
  - 36.423019539345546
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 193
  kind: desk
  shape: box
  geom:
  - 35.672884544222576
  - 8.43994583808609
  - 36.3
  - 9.73994583808609
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 194
  kind: wardrobe
  shape: box
  geom:
  - 34.892192376557766
  - 8.15
  - 36.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 195
  kind: wall
  shape: box
  geom:
  - 36.425
  - 7.9
  - 36.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9141
  - 0.866
  - 0.8457
  color_b:
  - 0.5996
  - 0.5641
  - 0.6195
  scale_m: 0.5624
  top:
  - 1.0
  - 0.9526
  - 0.9302
- id: 196
  kind: bed
  shape: box
  geom:
  - 38.390438564083894
  - 10.65
  - 39.990438564083895
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 197
  kind: nightstand
  shape: box
  geom:
  - 40.03012625013999
  - 12.3
  - 40.43012625013999
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 198
  kind: desk
  shape: box
  geom:
  - 39.68389063902926
  - 8.436773509407086
  - 40.3
  - 9.736773509407087
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 199
  kind: wardrobe
  shape: box
  geom:
  - 38.89177795381106
  - 8.15
  - 40.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 200
  kind: wall
  shape: box
  geom:
  - 40.425
  - 7.9
  - 40.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9065
  - 0.8451
  - 0.8068
  color_b:
  - 0.5729
  - 0.6365
  - 0.5984
  scale_m: 0.5412
  top:
  - 0.9972
  - 0.9296
  - 0.8874
- id: 201
  kind: door
  shape: box
  geom:
  - 41.0
  - 7.97
  - 42.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4434
  - 0.2849
  - 0.1495
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 202
  kind: wall
  shape: box
  geom:
  - 40.95
  - 7.9
  - 41.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 203
  kind: wall
  shape: box
  geom:
  - 42.1
  - 7.9
  - 42.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 204
  kind: bed
  shape: box
  geom:
  - 42.41431993916059
  - 10.65
  - 44.01431993916059
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 205
  kind: nightstand
  shape: box
  geom:
  - 44.049428014166466
  - 12.3
  - 44.449428014166465
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 206
  kind: desk
  shape: box
  geom:
  - 43.678755770925214
  - 8.463286622146391
  - 44.3
  - 9.763286622146392
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 207
  kind: wardrobe
  shape: box
  geom:
  - 42.89654427166084
  - 8.15
  - 44.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 208
  kind: wall
  shape: box
  geom:
  - 44.425
  - 7.9
  - 44.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9355
  - 0.9089
  - 0.8437
  color_b:
  - 0.5973
  - 0.5805
  - 0.6169
  scale_m: 0.454
  top:
  - 1.0
  - 0.9998
  - 0.928
- id: 209
  kind: door
  shape: box
  geom:
  - 45.0
  - 7.97
  - 46.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4551
  - 0.2839
  - 0.1494
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 210
  kind: wall
  shape: box
  geom:
  - 44.95
  - 7.9
  - 45.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 211
  kind: wall
  shape: box
  geom:
  - 46.1
  - 7.9
  - 46.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 212
  kind: bed
  shape: box
  geom:
  - 46.392151021463455
  - 10.65
  - 47.99215102146346
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 213
  kind: nightstand
  shape: box
  geom:
  - 48.0295238550782
  - 12.3
  - 48.4295238550782
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 214
  kind: desk
  shape: box
  geom:
  - 47.69714294029167
  - 8.421302030394466
  - 48.3
  - 9.721302030394467
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 215
  kind: wardrobe
  shape: box
  geom:
  - 46.89326543928605
  - 8.15
  - 48.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 216
  kind: wall
  shape: box
  geom:
  - 48.425
  - 7.9
  - 48.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9067
  - 0.8875
  - 0.8371
  color_b:
  - 0.6235
  - 0.6041
  - 0.6176
  scale_m: 0.5208
  top:
  - 0.9974
  - 0.9762
  - 0.9209
- id: 217
  kind: bed
  shape: box
  geom:
  - 50.392111303315865
  - 10.65
  - 51.992111303315866
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 218
  kind: nightstand
  shape: box
  geom:
  - 52.06917179359751
  - 12.3
  - 52.46917179359751
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 219
  kind: desk
  shape: box
  geom:
  - 51.700803072283776
  - 8.47222704377762
  - 52.3
  - 9.77222704377762
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 220
  kind: wardrobe
  shape: box
  geom:
  - 50.91778295531135
  - 8.15
  - 52.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 221
  kind: wall
  shape: box
  geom:
  - 52.425
  - 7.9
  - 52.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.89
  - 0.8427
  - 0.8154
  color_b:
  - 0.6106
  - 0.5646
  - 0.5967
  scale_m: 0.485
  top:
  - 0.979
  - 0.927
  - 0.8969
- id: 222
  kind: door
  shape: box
  geom:
  - 53.0
  - 7.97
  - 54.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4584
  - 0.2762
  - 0.1494
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 223
  kind: wall
  shape: box
  geom:
  - 52.95
  - 7.9
  - 53.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 224
  kind: wall
  shape: box
  geom:
  - 54.1
  - 7.9
  - 54.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 225
  kind: bed
  shape: box
  geom:
  - 54.38521214915409
  - 10.65
  - 55.985212149154094
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 226
  kind: nightstand
  shape: box
  geom:
  - 56.03041951304954
  - 12.3
  - 56.430419513049536
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 227
  kind: desk
  shape: box
  geom:
  - 55.70041963649697
  - 8.439422174135283
  - 56.3
  - 9.739422174135283
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 228
  kind: wardrobe
  shape: box
  geom:
  - 54.87444831744848
  - 8.15
  - 56.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 229
  kind: wall
  shape: box
  geom:
  - 56.425
  - 7.9
  - 56.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8862
  - 0.8863
  - 0.802
  color_b:
  - 0.5854
  - 0.6246
  - 0.5851
  scale_m: 0.5398
  top:
  - 0.9748
  - 0.9749
  - 0.8822
- id: 230
  kind: door
  shape: box
  geom:
  - 57.0
  - 7.97
  - 58.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4423
  - 0.2775
  - 0.1404
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 231
  kind: wall
  shape: box
  geom:
  - 56.95
  - 7.9
  - 57.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 232
  kind: wall
  shape: box
  geom:
  - 58.1
  - 7.9
  - 58.15
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 233
  kind: bed
  shape: box
  geom:
  - 58.38678826809494
  - 10.65
  - 59.98678826809494
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 234
  kind: nightstand
  shape: box
  geom:
  - 60.02861503442079
  - 12.3
  - 60.42861503442079
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 235
  kind: desk
  shape: box
  geom:
  - 59.71120651118156
  - 8.433323126212343
  - 60.3
  - 9.733323126212344
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 236
  kind: wardrobe
  shape: box
  geom:
  - 58.91906093987606
  - 8.15
  - 60.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 237
  kind: wall
  shape: box
  geom:
  - 60.425
  - 7.9
  - 60.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9005
  - 0.876
  - 0.8554
  color_b:
  - 0.6032
  - 0.6021
  - 0.5725
  scale_m: 0.6151
  top:
  - 0.9906
  - 0.9637
  - 0.941
- id: 238
  kind: bed
  shape: box
  geom:
  - 62.39529990563682
  - 10.65
  - 63.99529990563682
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 239
  kind: nightstand
  shape: box
  geom:
  - 64.05447557863492
  - 12.3
  - 64.45447557863493
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 240
  kind: desk
  shape: box
  geom:
  - 63.68680564973502
  - 8.444638593243681
  - 64.3
  - 9.744638593243682
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 241
  kind: wardrobe
  shape: box
  geom:
  - 62.91013216828093
  - 8.15
  - 64.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 242
  kind: wall
  shape: box
  geom:
  - 64.425
  - 7.9
  - 64.575
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.9254
  - 0.8603
  - 0.8146
  color_b:
  - 0.5811
  - 0.6329
  - 0.6294
  scale_m: 0.4951
  top:
  - 1.0
  - 0.9463
  - 0.896
- id: 243
  kind: door
  shape: box
  geom:
  - 65.0
  - 7.97
  - 66.1
  - 8.03
  height_m: 2.6
  texture: door
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.4545
  - 0.2863
  - 0.1596
  scale_m: 1.1
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 244
  kind: wall
  shape: box
  geom:
  - 64.95
  - 7.9
  - 65.0
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 245
  kind: wall
  shape: box
  geom:
  - 66.1
  - 7.9
  - 66.14999999999999
  - 8.0
  height_m: 2.6
  texture: plain
  color_a:
  - 0.88
  - 0.84
  - 0.74
  color_b:
  - 0.6
  - 0.6
  - 0.6
  scale_m: 0.5
  top:
  - 0.968
  - 0.924
  - 0.814
- id: 246
  kind: bed
  shape: box
  geom:
  - 66.41163594765074
  - 10.65
  - 68.01163594765073
  - 12.75
  height_m: 0.6
  texture: plain
  color_a:
  - 0.95
  - 0.95
  - 0.95
  color_b:
  - 0.8
  - 0.8
  - 0.85
  scale_m: 0.5
  top:
  - 0.92
  - 0.92
  - 0.96
- id: 247
  kind: nightstand
  shape: box
  geom:
  - 68.03579701588191
  - 12.3
  - 68.43579701588192
  - 12.75
  height_m: 0.55
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.3
  top:
  - 0.495
  - 0.33
  - 0.22
- id: 248
  kind: desk
  shape: box
  geom:
  - 67.68002527462747
  - 8.44110799906641
  - 68.3
  - 9.741107999066411
  height_m: 0.75
  texture: wood
  color_a:
  - 0.45
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.5
  top:
  - 0.5
  - 0.35
  - 0.25
- id: 249
  kind: wardrobe
  shape: box
  geom:
  - 66.87968078569575
  - 8.15
  - 68.1
  - 8.75
  height_m: 2.0
  texture: wood
  color_a:
  - 0.55
  - 0.4
  - 0.28
  color_b:
  - 0.4
  - 0.28
  - 0.2
  scale_m: 0.6
  top:
  - 0.605
  - 0.44
  - 0.308
- id: 250
  kind: wall
  shape: box
  geom:
  - 4.5
  - 7.825
  - 5.0
  - 7.9750000000000005
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8779
  - 0.8172
  - 0.7551
  color_b:
  - 0.4463
  - 0.3281
  - 0.1806
  scale_m: 0.9032
  top:
  - 0.9657
  - 0.899
  - 0.8306
- id: 251
  kind: wall
  shape: box
  geom:
  - 6.1
  - 7.825
  - 9.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8064
  - 0.4877
  - 0.3946
  color_b:
  - 0.2493
  - 0.1813
  - 0.7254
  scale_m: 2.9
  top:
  - 0.9605
  - 0.8839
  - 0.8512
- id: 252
  kind: wall
  shape: box
  geom:
  - 10.1
  - 7.825
  - 13.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8075
  - 0.5058
  - 0.4025
  color_b:
  - 0.1774
  - 0.7095
  - 0.5099
  scale_m: 2.9
  top:
  - 0.9501
  - 0.9284
  - 0.8357
- id: 253
  kind: wall
  shape: box
  geom:
  - 14.1
  - 7.825
  - 17.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.7961
  - 0.4955
  - 0.4004
  color_b:
  - 0.7718
  - 0.193
  - 0.41
  scale_m: 2.9
  top:
  - 0.9602
  - 0.9573
  - 0.8454
- id: 254
  kind: wall
  shape: box
  geom:
  - 18.1
  - 7.825
  - 21.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.7946
  - 0.4936
  - 0.4074
  color_b:
  - 0.6456
  - 0.1781
  - 0.7123
  scale_m: 2.9
  top:
  - 1.0
  - 0.8827
  - 0.8163
- id: 255
  kind: wall
  shape: box
  geom:
  - 22.1
  - 7.825
  - 25.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4629
  - 0.5871
  - 0.8545
  color_b:
  - 0.5757
  - 0.3059
  - 0.1439
  scale_m: 2.9
  top:
  - 0.9632
  - 0.9657
  - 0.8385
- id: 256
  kind: wall
  shape: box
  geom:
  - 26.1
  - 7.825
  - 29.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4305
  - 0.5873
  - 0.847
  color_b:
  - 0.2364
  - 0.6879
  - 0.172
  scale_m: 2.9
  top:
  - 0.9896
  - 0.8854
  - 0.784
- id: 257
  kind: wall
  shape: box
  geom:
  - 30.1
  - 7.825
  - 33.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4559
  - 0.5814
  - 0.8504
  color_b:
  - 0.5815
  - 0.6416
  - 0.1604
  scale_m: 2.9
  top:
  - 0.9752
  - 0.9279
  - 0.8407
- id: 258
  kind: wall
  shape: box
  geom:
  - 34.1
  - 7.825
  - 37.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4693
  - 0.5993
  - 0.831
  color_b:
  - 0.1784
  - 0.513
  - 0.7138
  scale_m: 2.9
  top:
  - 0.9438
  - 0.8956
  - 0.8362
- id: 259
  kind: wall
  shape: box
  geom:
  - 38.1
  - 7.825
  - 41.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.5095
  - 0.7577
  - 0.5107
  color_b:
  - 0.575
  - 0.1438
  - 0.3055
  scale_m: 2.9
  top:
  - 0.9252
  - 0.925
  - 0.7749
- id: 260
  kind: wall
  shape: box
  geom:
  - 42.1
  - 7.825
  - 45.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.4898
  - 0.7683
  - 0.4988
  color_b:
  - 0.1845
  - 0.5304
  - 0.7379
  scale_m: 2.9
  top:
  - 0.9449
  - 0.9598
  - 0.8496
- id: 261
  kind: wall
  shape: box
  geom:
  - 46.1
  - 7.825
  - 49.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.486
  - 0.7479
  - 0.5131
  color_b:
  - 0.2643
  - 0.1923
  - 0.769
  scale_m: 2.9
  top:
  - 0.9368
  - 0.9505
  - 0.7759
- id: 262
  kind: wall
  shape: box
  geom:
  - 50.1
  - 7.825
  - 53.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.5156
  - 0.7467
  - 0.5141
  color_b:
  - 0.706
  - 0.1948
  - 0.7791
  scale_m: 2.9
  top:
  - 0.9669
  - 0.895
  - 0.7844
- id: 263
  kind: wall
  shape: box
  geom:
  - 54.1
  - 7.825
  - 57.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8394
  - 0.7463
  - 0.4018
  color_b:
  - 0.2432
  - 0.7075
  - 0.1769
  scale_m: 2.9
  top:
  - 0.9709
  - 0.9225
  - 0.7785
- id: 264
  kind: wall
  shape: box
  geom:
  - 58.1
  - 7.825
  - 61.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8699
  - 0.7473
  - 0.3883
  color_b:
  - 0.1398
  - 0.5593
  - 0.402
  scale_m: 2.9
  top:
  - 0.981
  - 0.9005
  - 0.7948
- id: 265
  kind: wall
  shape: box
  geom:
  - 62.1
  - 7.825
  - 65.0
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8557
  - 0.7517
  - 0.4021
  color_b:
  - 0.6787
  - 0.7489
  - 0.1872
  scale_m: 2.9
  top:
  - 0.9914
  - 0.9514
  - 0.7771
- id: 266
  kind: wall
  shape: box
  geom:
  - 66.1
  - 7.825
  - 68.35
  - 7.9750000000000005
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8369
  - 0.7396
  - 0.3882
  color_b:
  - 0.7719
  - 0.41
  - 0.193
  scale_m: 2.25
  top:
  - 0.9936
  - 0.9546
  - 0.8322
- id: 267
  kind: wall
  shape: box
  geom:
  - 4.425
  - 0.5
  - 4.575
  - 4.7
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.8599
  - 0.8598
  - 0.7653
  color_b:
  - 0.404
  - 0.3059
  - 0.2104
  scale_m: 0.9157
  top:
  - 0.9459
  - 0.9458
  - 0.8418
- id: 268
  kind: wall
  shape: box
  geom:
  - 4.425
  - 8.700000000000001
  - 4.575
  - 12.9
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.9067
  - 0.8406
  - 0.743
  color_b:
  - 0.4266
  - 0.3142
  - 0.2485
  scale_m: 0.8663
  top:
  - 0.9974
  - 0.9247
  - 0.8173
- id: 269
  kind: fixture
  shape: box
  geom:
  - 7.1
  - 5.5
  - 7.3999999999999995
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 270
  kind: fixture
  shape: box
  geom:
  - 15.1
  - 5.5
  - 15.4
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 271
  kind: fixture
  shape: box
  geom:
  - 23.1
  - 5.5
  - 23.400000000000002
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 272
  kind: fixture
  shape: box
  geom:
  - 31.1
  - 5.5
  - 31.400000000000002
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 273
  kind: fixture
  shape: box
  geom:
  - 39.1
  - 5.5
  - 39.4
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 274
  kind: fixture
  shape: box
  geom:
  - 47.1
  - 5.5
  - 47.4
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 275
  kind: fixture
  shape: box
  geom:
  - 55.1
  - 5.5
  - 55.4
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 276
  kind: fixture
  shape: box
  geom:
  - 63.1
  - 5.5
  - 63.4
  - 5.62
  height_m: 1.2
  texture: plain
  color_a:
  - 0.8
  - 0.1
  - 0.1
  color_b:
  - 0.5
  - 0.1
  - 0.1
  scale_m: 0.3
  top:
  - 0.88
  - 0.11
  - 0.11
- id: 277
  kind: wall
  shape: box
  geom:
  - 4.5
  - 0.5
  - 8.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8071
  - 0.4933
  - 0.3887
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 278
  kind: wall
  shape: box
  geom:
  - 8.5
  - 0.5
  - 12.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8054
  - 0.5057
  - 0.419
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 279
  kind: wall
  shape: box
  geom:
  - 12.5
  - 0.5
  - 16.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.816
  - 0.5051
  - 0.4191
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 280
  kind: wall
  shape: box
  geom:
  - 16.5
  - 0.5
  - 20.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7806
  - 0.4803
  - 0.4186
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 281
  kind: wall
  shape: box
  geom:
  - 20.5
  - 0.5
  - 24.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4313
  - 0.5999
  - 0.8383
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 282
  kind: wall
  shape: box
  geom:
  - 24.5
  - 0.5
  - 28.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4429
  - 0.6089
  - 0.8631
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 283
  kind: wall
  shape: box
  geom:
  - 28.5
  - 0.5
  - 32.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.456
  - 0.6109
  - 0.8529
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 284
  kind: wall
  shape: box
  geom:
  - 32.5
  - 0.5
  - 36.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4543
  - 0.5821
  - 0.8492
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 285
  kind: wall
  shape: box
  geom:
  - 36.5
  - 0.5
  - 40.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4811
  - 0.74
  - 0.4902
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 286
  kind: wall
  shape: box
  geom:
  - 40.5
  - 0.5
  - 44.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.5088
  - 0.7312
  - 0.5083
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 287
  kind: wall
  shape: box
  geom:
  - 44.5
  - 0.5
  - 48.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.509
  - 0.7408
  - 0.4974
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 288
  kind: wall
  shape: box
  geom:
  - 48.5
  - 0.5
  - 52.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4903
  - 0.7402
  - 0.4805
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 289
  kind: wall
  shape: box
  geom:
  - 52.5
  - 0.5
  - 56.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8681
  - 0.7541
  - 0.4016
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 290
  kind: wall
  shape: box
  geom:
  - 56.5
  - 0.5
  - 60.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8382
  - 0.7601
  - 0.4005
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 291
  kind: wall
  shape: box
  geom:
  - 60.5
  - 0.5
  - 64.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8435
  - 0.7582
  - 0.3958
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 292
  kind: wall
  shape: box
  geom:
  - 64.5
  - 0.5
  - 68.5
  - 0.65
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8376
  - 0.7611
  - 0.4108
  color_b:
  - 0.6158
  - 0.6283
  - 0.5709
  scale_m: 0.5455
  top:
  - 0.9685
  - 0.9875
  - 0.8822
- id: 293
  kind: wall
  shape: box
  geom:
  - 4.5
  - 12.75
  - 8.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7947
  - 0.5006
  - 0.4052
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 294
  kind: wall
  shape: box
  geom:
  - 8.5
  - 12.75
  - 12.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7934
  - 0.4822
  - 0.4153
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 295
  kind: wall
  shape: box
  geom:
  - 12.5
  - 12.75
  - 16.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.809
  - 0.5184
  - 0.3921
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 296
  kind: wall
  shape: box
  geom:
  - 16.5
  - 12.75
  - 20.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7958
  - 0.4931
  - 0.4108
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 297
  kind: wall
  shape: box
  geom:
  - 20.5
  - 12.75
  - 24.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4342
  - 0.618
  - 0.8539
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 298
  kind: wall
  shape: box
  geom:
  - 24.5
  - 12.75
  - 28.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4506
  - 0.6181
  - 0.836
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 299
  kind: wall
  shape: box
  geom:
  - 28.5
  - 12.75
  - 32.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4526
  - 0.593
  - 0.8391
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 300
  kind: wall
  shape: box
  geom:
  - 32.5
  - 12.75
  - 36.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4316
  - 0.5812
  - 0.8571
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 301
  kind: wall
  shape: box
  geom:
  - 36.5
  - 12.75
  - 40.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.5151
  - 0.7652
  - 0.5194
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 302
  kind: wall
  shape: box
  geom:
  - 40.5
  - 12.75
  - 44.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.5017
  - 0.7591
  - 0.5025
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 303
  kind: wall
  shape: box
  geom:
  - 44.5
  - 12.75
  - 48.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.4856
  - 0.7324
  - 0.4859
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 304
  kind: wall
  shape: box
  geom:
  - 48.5
  - 12.75
  - 52.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.5
  - 0.7626
  - 0.4916
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 305
  kind: wall
  shape: box
  geom:
  - 52.5
  - 12.75
  - 56.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8681
  - 0.7342
  - 0.3951
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 306
  kind: wall
  shape: box
  geom:
  - 56.5
  - 12.75
  - 60.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8363
  - 0.7632
  - 0.3821
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 307
  kind: wall
  shape: box
  geom:
  - 60.5
  - 12.75
  - 64.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8691
  - 0.7304
  - 0.4143
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
- id: 308
  kind: wall
  shape: box
  geom:
  - 64.5
  - 12.75
  - 68.5
  - 12.9
  height_m: 2.6
  texture: plain
  color_a:
  - 0.8303
  - 0.7348
  - 0.3965
  color_b:
  - 0.609
  - 0.637
  - 0.6171
  scale_m: 0.4762
  top:
  - 0.9861
  - 0.9919
  - 0.9183
