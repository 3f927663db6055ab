version: 1
world: restaurant
seed: 0
mode: elements
floor:
  color_a:
  - 0.55
  - 0.42
  - 0.3
  color_b:
  - 0.48
  - 0.36
  - 0.25
  tile_m: 0.5
ceiling:
  color:
  - 0.9
  - 0.88
  - 0.82
  height_m: 2.6
  light_color:
  - 1.0
  - 0.95
  - 0.8
  light_period_m: 3.0
elements:
- id: 1
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 25.5
  - 0.65
  height_m: 2.6
  texture: wainscot
  color_a:
  - 0.823
  - 0.8247
  - 0.7342
  color_b:
  - 0.4158
  - 0.3434
  - 0.2551
  scale_m: 1.0318
  top:
  - 0.9053
  - 0.9072
  - 0.8077
- id: 2
  kind: wall
  shape: box
  geom:
  - 0.5
  - 18.35
  - 25.5
  - 18.5
  height_m: 2.6
  texture: panels
  color_a:
  - 0.9055
  - 0.9127
  - 0.8597
  color_b:
  - 0.2442
  - 0.375
  - 0.552
  scale_m: 1.6807
  top:
  - 0.9961
  - 1.0
  - 0.9456
- id: 3
  kind: wall
  shape: box
  geom:
  - 0.5
  - 0.5
  - 0.65
  - 18.5
  height_m: 2.6
  texture: plain
  color_a:
  - 0.7158
  - 0.828
  - 0.6945
  color_b:
  - 0.6299
  - 0.6286
  - 0.631
  scale_m: 0.4825
  top:
  - 0.7873
  - 0.9107
  - 0.764
- id: 4
  kind: wall
  shape: box
  geom:
  - 25.35
  - 0.5
  - 25.5
  - 18.5
  height_m: 2.6
  texture: panels
  color_a:
  - 0.8723
  - 0.8837
  - 0.8066
  color_b:
  - 0.2179
  - 0.353
  - 0.5355
  scale_m: 1.4794
  top:
  - 0.9596
  - 0.9721
  - 0.8872
- id: 5
  kind: counter
  shape: box
  geom:
  - 1.5
  - 17.45
  - 9.5
  - 18.35
  height_m: 1.05
  texture: vstripes
  color_a:
  - 0.35
  - 0.35
  - 0.38
  color_b:
  - 0.25
  - 0.25
  - 0.28
  scale_m: 0.4
  top:
  - 0.75
  - 0.75
  - 0.72
- id: 6
  kind: counter
  shape: box
  geom:
  - 24.5
  - 6.5
  - 25.35
  - 15.5
  height_m: 1.1
  texture: wood
  color_a:
  - 0.45
  - 0.25
  - 0.12
  color_b:
  - 0.3
  - 0.2
  - 0.1
  scale_m: 0.8
  top:
  - 0.2
  - 0.15
  - 0.1
- id: 7
  kind: cabinet
  shape: box
  geom:
  - 11.5
  - 17.75
  - 14.5
  - 18.35
  height_m: 2.0
  texture: panels
  color_a:
  - 0.6
  - 0.6
  - 0.62
  color_b:
  - 0.3
  - 0.3
  - 0.3
  scale_m: 1.0
  top:
  - 0.66
  - 0.66
  - 0.682
- id: 8
  kind: pillar
  shape: box
  geom:
  - 8.55
  - 6.25
  - 9.05
  - 6.75
  height_m: 2.6
  texture: tiles
  color_a:
  - 0.9048
  - 0.8824
  - 0.8553
  color_b:
  - 0.6
  - 0.55
  - 0.5
  scale_m: 0.25
  top:
  - 0.9953
  - 0.9706
  - 0.9408
- id: 9
  kind: pillar
  shape: box
  geom:
  - 16.85
  - 6.25
  - 17.35
  - 6.75
  height_m: 2.6
  texture: tiles
  color_a:
  - 0.9511
  - 0.8855
  - 0.8444
  color_b:
  - 0.6
  - 0.55
  - 0.5
  scale_m: 0.25
  top:
  - 1.0
  - 0.9741
  - 0.9289
- id: 10
  kind: pillar
  shape: box
  geom:
  - 8.55
  - 12.25
  - 9.05
  - 12.75
  height_m: 2.6
  texture: tiles
  color_a:
  - 0.8597
  - 0.8909
  - 0.7712
  color_b:
  - 0.6
  - 0.55
  - 0.5
  scale_m: 0.25
  top:
  - 0.9457
  - 0.98
  - 0.8483
- id: 11
  kind: pillar
  shape: box
  geom:
  - 16.85
  - 12.25
  - 17.35
  - 12.75
  height_m: 2.6
  texture: tiles
  color_a:
  - 0.9175
  - 0.8205
  - 0.8297
  color_b:
  - 0.6
  - 0.55
  - 0.5
  scale_m: 0.25
  top:
  - 1.0
  - 0.9026
  - 0.9127
- id: 12
  kind: planter
  shape: box
  geom:
  - 3.5
  - 9.4
  - 7.0
  - 9.8
  height_m: 0.9
  texture: brick
  color_a:
  - 0.5
  - 0.3
  - 0.2
  color_b:
  - 0.3
  - 0.45
  - 0.2
  scale_m: 0.3
  top:
  - 0.2
  - 0.5
  - 0.15
- id: 13
  kind: plant
  shape: circle
  geom:
  - 1.1
  - 1.1
  - 0.3
  height_m: 1.3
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
- id: 14
  kind: plant
  shape: circle
  geom:
  - 24.9
  - 1.1
  - 0.3
  height_m: 1.3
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
- id: 15
  kind: plant
  shape: circle
  geom:
  - 1.1
  - 16.7
  - 0.3
  height_m: 1.3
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
- id: 16
  kind: table
  shape: box
  geom:
  - 2.3181812397047827
  - 2.111693684964553
  - 3.1181812397047826
  - 2.9116936849645527
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 17
  kind: chair
  shape: box
  geom:
  - 1.808181239704783
  - 2.301693684964553
  - 2.228181239704783
  - 2.7216936849645528
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7014
  - 0.5122
  - 0.3081
  color_b:
  - 0.7014
  - 0.5122
  - 0.3081
  scale_m: 0.3
  top:
  - 0.7715
  - 0.5634
  - 0.3389
- id: 18
  kind: chair
  shape: box
  geom:
  - 3.2081812397047824
  - 2.301693684964553
  - 3.6281812397047823
  - 2.7216936849645528
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7014
  - 0.5122
  - 0.3081
  color_b:
  - 0.7014
  - 0.5122
  - 0.3081
  scale_m: 0.3
  top:
  - 0.7715
  - 0.5634
  - 0.3389
- id: 19
  kind: chair
  shape: box
  geom:
  - 2.5081812397047827
  - 1.6016936849645529
  - 2.9281812397047826
  - 2.021693684964553
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7014
  - 0.5122
  - 0.3081
  color_b:
  - 0.7014
  - 0.5122
  - 0.3081
  scale_m: 0.3
  top:
  - 0.7715
  - 0.5634
  - 0.3389
- id: 20
  kind: chair
  shape: box
  geom:
  - 2.5081812397047827
  - 3.0016936849645526
  - 2.9281812397047826
  - 3.4216936849645525
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7014
  - 0.5122
  - 0.3081
  color_b:
  - 0.7014
  - 0.5122
  - 0.3081
  scale_m: 0.3
  top:
  - 0.7715
  - 0.5634
  - 0.3389
- id: 21
  kind: table
  shape: circle
  geom:
  - 2.5262572024452923
  - 5.3543184352410504
  - 0.4850569191957804
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 22
  kind: chair
  shape: box
  geom:
  - 3.084162607784287
  - 5.307522769829088
  - 3.504162607784287
  - 5.727522769829088
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7266
  - 0.5618
  - 0.3675
  color_b:
  - 0.7266
  - 0.5618
  - 0.3675
  scale_m: 0.3
  top:
  - 0.7992
  - 0.618
  - 0.4043
- id: 23
  kind: chair
  shape: box
  geom:
  - 2.1530528678572547
  - 5.912223840580046
  - 2.5730528678572546
  - 6.3322238405800455
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7266
  - 0.5618
  - 0.3675
  color_b:
  - 0.7266
  - 0.5618
  - 0.3675
  scale_m: 0.3
  top:
  - 0.7992
  - 0.618
  - 0.4043
- id: 24
  kind: chair
  shape: box
  geom:
  - 1.5483517971062977
  - 4.981114100653013
  - 1.9683517971062976
  - 5.401114100653013
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7266
  - 0.5618
  - 0.3675
  color_b:
  - 0.7266
  - 0.5618
  - 0.3675
  scale_m: 0.3
  top:
  - 0.7992
  - 0.618
  - 0.4043
- id: 25
  kind: chair
  shape: box
  geom:
  - 2.47946153703333
  - 4.376413029902055
  - 2.89946153703333
  - 4.796413029902055
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7266
  - 0.5618
  - 0.3675
  color_b:
  - 0.7266
  - 0.5618
  - 0.3675
  scale_m: 0.3
  top:
  - 0.7992
  - 0.618
  - 0.4043
- id: 26
  kind: table
  shape: circle
  geom:
  - 2.696544376087142
  - 8.442957440960205
  - 0.5440761427032333
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 27
  kind: chair
  shape: box
  geom:
  - 3.314777203457528
  - 8.39573003799922
  - 3.734777203457528
  - 8.815730037999222
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3421
  - 0.1723
  - 0.1809
  color_b:
  - 0.3421
  - 0.1723
  - 0.1809
  scale_m: 0.3
  top:
  - 0.3763
  - 0.1895
  - 0.199
- id: 28
  kind: chair
  shape: box
  geom:
  - 2.3237717790481267
  - 9.06119026833059
  - 2.7437717790481266
  - 9.481190268330591
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3421
  - 0.1723
  - 0.1809
  color_b:
  - 0.3421
  - 0.1723
  - 0.1809
  scale_m: 0.3
  top:
  - 0.3763
  - 0.1895
  - 0.199
- id: 29
  kind: chair
  shape: box
  geom:
  - 2.649316973126157
  - 7.40472461358982
  - 3.069316973126157
  - 7.82472461358982
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3421
  - 0.1723
  - 0.1809
  color_b:
  - 0.3421
  - 0.1723
  - 0.1809
  scale_m: 0.3
  top:
  - 0.3763
  - 0.1895
  - 0.199
- id: 30
  kind: table
  shape: circle
  geom:
  - 2.741370830525125
  - 11.370716438738285
  - 0.49650901692789834
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 31
  kind: chair
  shape: box
  geom:
  - 3.325585380167194
  - 11.221130536300796
  - 3.745585380167194
  - 11.641130536300798
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7443
  - 0.5372
  - 0.3423
  color_b:
  - 0.7443
  - 0.5372
  - 0.3423
  scale_m: 0.3
  top:
  - 0.8188
  - 0.5909
  - 0.3765
- id: 32
  kind: chair
  shape: box
  geom:
  - 2.4709567329626134
  - 11.954930988380353
  - 2.8909567329626134
  - 12.374930988380354
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7443
  - 0.5372
  - 0.3423
  color_b:
  - 0.7443
  - 0.5372
  - 0.3423
  scale_m: 0.3
  top:
  - 0.8188
  - 0.5909
  - 0.3765
- id: 33
  kind: chair
  shape: box
  geom:
  - 1.737156280883056
  - 11.100302341175771
  - 2.157156280883056
  - 11.520302341175773
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7443
  - 0.5372
  - 0.3423
  color_b:
  - 0.7443
  - 0.5372
  - 0.3423
  scale_m: 0.3
  top:
  - 0.8188
  - 0.5909
  - 0.3765
- id: 34
  kind: chair
  shape: box
  geom:
  - 2.5917849280876366
  - 10.366501889096215
  - 3.0117849280876365
  - 10.786501889096217
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7443
  - 0.5372
  - 0.3423
  color_b:
  - 0.7443
  - 0.5372
  - 0.3423
  scale_m: 0.3
  top:
  - 0.8188
  - 0.5909
  - 0.3765
- id: 35
  kind: table
  shape: box
  geom:
  - 2.2846875118423253
  - 14.260216654207458
  - 3.084687511842325
  - 15.060216654207458
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 36
  kind: chair
  shape: box
  geom:
  - 1.7746875118423253
  - 14.450216654207457
  - 2.1946875118423255
  - 14.870216654207459
  height_m: 0.9
  texture: wood
  color_a:
  - 0.698
  - 0.482
  - 0.3631
  color_b:
  - 0.698
  - 0.482
  - 0.3631
  scale_m: 0.3
  top:
  - 0.7678
  - 0.5302
  - 0.3994
- id: 37
  kind: chair
  shape: box
  geom:
  - 3.174687511842325
  - 14.450216654207457
  - 3.594687511842325
  - 14.870216654207459
  height_m: 0.9
  texture: wood
  color_a:
  - 0.698
  - 0.482
  - 0.3631
  color_b:
  - 0.698
  - 0.482
  - 0.3631
  scale_m: 0.3
  top:
  - 0.7678
  - 0.5302
  - 0.3994
- id: 38
  kind: chair
  shape: box
  geom:
  - 2.4746875118423253
  - 13.750216654207456
  - 2.894687511842325
  - 14.170216654207458
  height_m: 0.9
  texture: wood
  color_a:
  - 0.698
  - 0.482
  - 0.3631
  color_b:
  - 0.698
  - 0.482
  - 0.3631
  scale_m: 0.3
  top:
  - 0.7678
  - 0.5302
  - 0.3994
- id: 39
  kind: table
  shape: circle
  geom:
  - 6.0840864657963625
  - 2.4220271111567837
  - 0.41770185783255454
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 40
  kind: chair
  shape: box
  geom:
  - 6.551797366125121
  - 2.4482555859685298
  - 6.971797366125121
  - 2.8682555859685297
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5729
  - 0.3495
  - 0.1976
  color_b:
  - 0.5729
  - 0.3495
  - 0.1976
  scale_m: 0.3
  top:
  - 0.6302
  - 0.3845
  - 0.2173
- id: 41
  kind: chair
  shape: box
  geom:
  - 5.6378579909846165
  - 2.889738011485542
  - 6.057857990984616
  - 3.309738011485542
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5729
  - 0.3495
  - 0.1976
  color_b:
  - 0.5729
  - 0.3495
  - 0.1976
  scale_m: 0.3
  top:
  - 0.6302
  - 0.3845
  - 0.2173
- id: 42
  kind: chair
  shape: box
  geom:
  - 5.196375565467604
  - 1.9757986363450377
  - 5.616375565467604
  - 2.3957986363450376
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5729
  - 0.3495
  - 0.1976
  color_b:
  - 0.5729
  - 0.3495
  - 0.1976
  scale_m: 0.3
  top:
  - 0.6302
  - 0.3845
  - 0.2173
- id: 43
  kind: chair
  shape: box
  geom:
  - 6.1103149406081085
  - 1.5343162108280253
  - 6.5303149406081085
  - 1.9543162108280252
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5729
  - 0.3495
  - 0.1976
  color_b:
  - 0.5729
  - 0.3495
  - 0.1976
  scale_m: 0.3
  top:
  - 0.6302
  - 0.3845
  - 0.2173
- id: 44
  kind: table
  shape: box
  geom:
  - 5.623102075939688
  - 5.208854032041581
  - 6.423102075939688
  - 6.008854032041581
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 45
  kind: chair
  shape: box
  geom:
  - 5.113102075939688
  - 5.398854032041581
  - 5.533102075939688
  - 5.818854032041581
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5624
  - 0.3822
  - 0.1672
  color_b:
  - 0.5624
  - 0.3822
  - 0.1672
  scale_m: 0.3
  top:
  - 0.6187
  - 0.4204
  - 0.1839
- id: 46
  kind: chair
  shape: box
  geom:
  - 6.513102075939688
  - 5.398854032041581
  - 6.933102075939688
  - 5.818854032041581
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5624
  - 0.3822
  - 0.1672
  color_b:
  - 0.5624
  - 0.3822
  - 0.1672
  scale_m: 0.3
  top:
  - 0.6187
  - 0.4204
  - 0.1839
- id: 47
  kind: chair
  shape: box
  geom:
  - 5.813102075939688
  - 4.698854032041581
  - 6.233102075939688
  - 5.118854032041581
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5624
  - 0.3822
  - 0.1672
  color_b:
  - 0.5624
  - 0.3822
  - 0.1672
  scale_m: 0.3
  top:
  - 0.6187
  - 0.4204
  - 0.1839
- id: 48
  kind: table
  shape: box
  geom:
  - 5.50675092906229
  - 10.906708676703385
  - 6.706750929062289
  - 11.706708676703386
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 49
  kind: chair
  shape: box
  geom:
  - 4.99675092906229
  - 11.096708676703384
  - 5.41675092906229
  - 11.516708676703386
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2915
  - 0.1813
  - 0.134
  color_b:
  - 0.2915
  - 0.1813
  - 0.134
  scale_m: 0.3
  top:
  - 0.3207
  - 0.1994
  - 0.1474
- id: 50
  kind: chair
  shape: box
  geom:
  - 6.796750929062289
  - 11.096708676703384
  - 7.216750929062289
  - 11.516708676703386
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2915
  - 0.1813
  - 0.134
  color_b:
  - 0.2915
  - 0.1813
  - 0.134
  scale_m: 0.3
  top:
  - 0.3207
  - 0.1994
  - 0.1474
- id: 51
  kind: chair
  shape: box
  geom:
  - 5.896750929062289
  - 10.396708676703383
  - 6.316750929062289
  - 10.816708676703385
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2915
  - 0.1813
  - 0.134
  color_b:
  - 0.2915
  - 0.1813
  - 0.134
  scale_m: 0.3
  top:
  - 0.3207
  - 0.1994
  - 0.1474
- id: 52
  kind: chair
  shape: box
  geom:
  - 5.896750929062289
  - 11.796708676703386
  - 6.316750929062289
  - 12.216708676703387
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2915
  - 0.1813
  - 0.134
  color_b:
  - 0.2915
  - 0.1813
  - 0.134
  scale_m: 0.3
  top:
  - 0.3207
  - 0.1994
  - 0.1474
- id: 53
  kind: table
  shape: box
  geom:
  - 5.733610374837843
  - 13.89129547574449
  - 6.533610374837844
  - 15.09129547574449
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 54
  kind: chair
  shape: box
  geom:
  - 6.623610374837844
  - 14.28129547574449
  - 7.043610374837844
  - 14.701295475744491
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2522
  - 0.248
  - 0.1787
  color_b:
  - 0.2522
  - 0.248
  - 0.1787
  scale_m: 0.3
  top:
  - 0.2775
  - 0.2728
  - 0.1965
- id: 55
  kind: chair
  shape: box
  geom:
  - 5.9236103748378435
  - 13.381295475744489
  - 6.343610374837843
  - 13.80129547574449
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2522
  - 0.248
  - 0.1787
  color_b:
  - 0.2522
  - 0.248
  - 0.1787
  scale_m: 0.3
  top:
  - 0.2775
  - 0.2728
  - 0.1965
- id: 56
  kind: chair
  shape: box
  geom:
  - 5.9236103748378435
  - 15.18129547574449
  - 6.343610374837843
  - 15.601295475744491
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2522
  - 0.248
  - 0.1787
  color_b:
  - 0.2522
  - 0.248
  - 0.1787
  scale_m: 0.3
  top:
  - 0.2775
  - 0.2728
  - 0.1965
- id: 57
  kind: table
  shape: box
  geom:
  - 8.776410236091454
  - 1.9589960332647651
  - 9.976410236091453
  - 2.758996033264765
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.75
  - 0.15
  - 0.15
- id: 58
  kind: chair
  shape: box
  geom:
  - 8.266410236091453
  - 2.148996033264765
  - 8.686410236091454
  - 2.568996033264765
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5943
  - 0.3349
  - 0.1617
  color_b:
  - 0.5943
  - 0.3349
  - 0.1617
  scale_m: 0.3
  top:
  - 0.6537
  - 0.3684
  - 0.1778
- id: 59
  kind: chair
  shape: box
  geom:
  - 10.066410236091453
  - 2.148996033264765
  - 10.486410236091455
  - 2.568996033264765
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5943
  - 0.3349
  - 0.1617
  color_b:
  - 0.5943
  - 0.3349
  - 0.1617
  scale_m: 0.3
  top:
  - 0.6537
  - 0.3684
  - 0.1778
- id: 60
  kind: chair
  shape: box
  geom:
  - 9.166410236091453
  - 1.4489960332647651
  - 9.586410236091455
  - 1.868996033264765
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5943
  - 0.3349
  - 0.1617
  color_b:
  - 0.5943
  - 0.3349
  - 0.1617
  scale_m: 0.3
  top:
  - 0.6537
  - 0.3684
  - 0.1778
- id: 61
  kind: table
  shape: box
  geom:
  - 9.036915672457667
  - 7.704236081226936
  - 9.836915672457668
  - 8.904236081226935
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 62
  kind: chair
  shape: box
  geom:
  - 8.526915672457665
  - 8.094236081226935
  - 8.946915672457667
  - 8.514236081226937
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5384
  - 0.3266
  - 0.1644
  color_b:
  - 0.5384
  - 0.3266
  - 0.1644
  scale_m: 0.3
  top:
  - 0.5922
  - 0.3593
  - 0.1808
- id: 63
  kind: chair
  shape: box
  geom:
  - 9.926915672457667
  - 8.094236081226935
  - 10.34691567245767
  - 8.514236081226937
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5384
  - 0.3266
  - 0.1644
  color_b:
  - 0.5384
  - 0.3266
  - 0.1644
  scale_m: 0.3
  top:
  - 0.5922
  - 0.3593
  - 0.1808
- id: 64
  kind: chair
  shape: box
  geom:
  - 9.226915672457666
  - 7.194236081226936
  - 9.646915672457668
  - 7.614236081226936
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5384
  - 0.3266
  - 0.1644
  color_b:
  - 0.5384
  - 0.3266
  - 0.1644
  scale_m: 0.3
  top:
  - 0.5922
  - 0.3593
  - 0.1808
- id: 65
  kind: chair
  shape: box
  geom:
  - 9.226915672457666
  - 8.994236081226935
  - 9.646915672457668
  - 9.414236081226937
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5384
  - 0.3266
  - 0.1644
  color_b:
  - 0.5384
  - 0.3266
  - 0.1644
  scale_m: 0.3
  top:
  - 0.5922
  - 0.3593
  - 0.1808
- id: 66
  kind: table
  shape: box
  geom:
  - 8.862132695534939
  - 14.078210058568157
  - 10.062132695534938
  - 14.878210058568158
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 67
  kind: chair
  shape: box
  geom:
  - 8.352132695534937
  - 14.268210058568156
  - 8.772132695534939
  - 14.688210058568158
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4092
  - 0.2778
  - 0.1764
  color_b:
  - 0.4092
  - 0.2778
  - 0.1764
  scale_m: 0.3
  top:
  - 0.4502
  - 0.3056
  - 0.1941
- id: 68
  kind: chair
  shape: box
  geom:
  - 10.152132695534938
  - 14.268210058568156
  - 10.57213269553494
  - 14.688210058568158
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4092
  - 0.2778
  - 0.1764
  color_b:
  - 0.4092
  - 0.2778
  - 0.1764
  scale_m: 0.3
  top:
  - 0.4502
  - 0.3056
  - 0.1941
- id: 69
  kind: chair
  shape: box
  geom:
  - 9.252132695534938
  - 13.568210058568155
  - 9.67213269553494
  - 13.988210058568157
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4092
  - 0.2778
  - 0.1764
  color_b:
  - 0.4092
  - 0.2778
  - 0.1764
  scale_m: 0.3
  top:
  - 0.4502
  - 0.3056
  - 0.1941
- id: 70
  kind: chair
  shape: box
  geom:
  - 9.252132695534938
  - 14.968210058568157
  - 9.67213269553494
  - 15.38821005856816
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4092
  - 0.2778
  - 0.1764
  color_b:
  - 0.4092
  - 0.2778
  - 0.1764
  scale_m: 0.3
  top:
  - 0.4502
  - 0.3056
  - 0.1941
- id: 71
  kind: table
  shape: circle
  geom:
  - 12.757780842937219
  - 2.5041499904264075
  - 0.4693820819442187
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 72
  kind: chair
  shape: box
  geom:
  - 13.296506068312
  - 2.4712356332783965
  - 13.716506068312002
  - 2.8912356332783964
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3435
  - 0.2422
  - 0.1932
  color_b:
  - 0.3435
  - 0.2422
  - 0.1932
  scale_m: 0.3
  top:
  - 0.3778
  - 0.2664
  - 0.2126
- id: 73
  kind: chair
  shape: box
  geom:
  - 12.37069520008523
  - 3.04287521580119
  - 12.790695200085231
  - 3.4628752158011897
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3435
  - 0.2422
  - 0.1932
  color_b:
  - 0.3435
  - 0.2422
  - 0.1932
  scale_m: 0.3
  top:
  - 0.3778
  - 0.2664
  - 0.2126
- id: 74
  kind: chair
  shape: box
  geom:
  - 11.799055617562436
  - 2.1170643475744186
  - 12.219055617562438
  - 2.5370643475744186
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3435
  - 0.2422
  - 0.1932
  color_b:
  - 0.3435
  - 0.2422
  - 0.1932
  scale_m: 0.3
  top:
  - 0.3778
  - 0.2664
  - 0.2126
- id: 75
  kind: chair
  shape: box
  geom:
  - 12.724866485789207
  - 1.5454247650516253
  - 13.144866485789208
  - 1.9654247650516252
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3435
  - 0.2422
  - 0.1932
  color_b:
  - 0.3435
  - 0.2422
  - 0.1932
  scale_m: 0.3
  top:
  - 0.3778
  - 0.2664
  - 0.2126
- id: 76
  kind: table
  shape: circle
  geom:
  - 12.774318986055968
  - 5.671013169499592
  - 0.42471657571460947
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 77
  kind: chair
  shape: box
  geom:
  - 13.25839652804604
  - 5.669508926819802
  - 13.678396528046042
  - 6.089508926819802
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7136
  - 0.4846
  - 0.2909
  color_b:
  - 0.7136
  - 0.4846
  - 0.2909
  scale_m: 0.3
  top:
  - 0.7849
  - 0.533
  - 0.32
- id: 78
  kind: chair
  shape: box
  geom:
  - 11.870241444065895
  - 5.252517412179383
  - 12.290241444065897
  - 5.672517412179383
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7136
  - 0.4846
  - 0.2909
  color_b:
  - 0.7136
  - 0.4846
  - 0.2909
  scale_m: 0.3
  top:
  - 0.7849
  - 0.533
  - 0.32
- id: 79
  kind: chair
  shape: box
  geom:
  - 12.772814743376177
  - 4.766935627509519
  - 13.192814743376179
  - 5.186935627509519
  height_m: 0.9
  texture: wood
  color_a:
  - 0.7136
  - 0.4846
  - 0.2909
  color_b:
  - 0.7136
  - 0.4846
  - 0.2909
  scale_m: 0.3
  top:
  - 0.7849
  - 0.533
  - 0.32
- id: 80
  kind: table
  shape: box
  geom:
  - 12.222022989666858
  - 7.982602213944434
  - 13.022022989666858
  - 9.182602213944433
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.2
  - 0.35
  - 0.6
- id: 81
  kind: chair
  shape: box
  geom:
  - 12.412022989666857
  - 7.472602213944434
  - 12.832022989666859
  - 7.892602213944434
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2589
  - 0.2322
  - 0.1246
  color_b:
  - 0.2589
  - 0.2322
  - 0.1246
  scale_m: 0.3
  top:
  - 0.2848
  - 0.2554
  - 0.137
- id: 82
  kind: chair
  shape: box
  geom:
  - 12.412022989666857
  - 9.272602213944433
  - 12.832022989666859
  - 9.692602213944435
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2589
  - 0.2322
  - 0.1246
  color_b:
  - 0.2589
  - 0.2322
  - 0.1246
  scale_m: 0.3
  top:
  - 0.2848
  - 0.2554
  - 0.137
- id: 83
  kind: table
  shape: circle
  geom:
  - 12.593515756067477
  - 14.313339905209466
  - 0.5368445906658313
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 84
  kind: chair
  shape: box
  geom:
  - 12.062138678125864
  - 14.87601424974303
  - 12.482138678125866
  - 15.296014249743031
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5261
  - 0.3901
  - 0.2038
  color_b:
  - 0.5261
  - 0.3901
  - 0.2038
  scale_m: 0.3
  top:
  - 0.5787
  - 0.4291
  - 0.2242
- id: 85
  kind: chair
  shape: box
  geom:
  - 12.704892834009089
  - 13.3306655606759
  - 13.12489283400909
  - 13.750665560675902
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5261
  - 0.3901
  - 0.2038
  color_b:
  - 0.5261
  - 0.3901
  - 0.2038
  scale_m: 0.3
  top:
  - 0.5787
  - 0.4291
  - 0.2242
- id: 86
  kind: table
  shape: box
  geom:
  - 15.515714984375395
  - 2.0797431823319523
  - 16.315714984375393
  - 2.879743182331952
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 87
  kind: chair
  shape: box
  geom:
  - 16.405714984375393
  - 2.2697431823319523
  - 16.825714984375395
  - 2.689743182331952
  height_m: 0.9
  texture: wood
  color_a:
  - 0.672
  - 0.4946
  - 0.3521
  color_b:
  - 0.672
  - 0.4946
  - 0.3521
  scale_m: 0.3
  top:
  - 0.7392
  - 0.5441
  - 0.3873
- id: 88
  kind: chair
  shape: box
  geom:
  - 15.705714984375394
  - 1.5697431823319523
  - 16.125714984375396
  - 1.9897431823319522
  height_m: 0.9
  texture: wood
  color_a:
  - 0.672
  - 0.4946
  - 0.3521
  color_b:
  - 0.672
  - 0.4946
  - 0.3521
  scale_m: 0.3
  top:
  - 0.7392
  - 0.5441
  - 0.3873
- id: 89
  kind: chair
  shape: box
  geom:
  - 15.705714984375394
  - 2.969743182331952
  - 16.125714984375396
  - 3.389743182331952
  height_m: 0.9
  texture: wood
  color_a:
  - 0.672
  - 0.4946
  - 0.3521
  color_b:
  - 0.672
  - 0.4946
  - 0.3521
  scale_m: 0.3
  top:
  - 0.7392
  - 0.5441
  - 0.3873
- id: 90
  kind: table
  shape: circle
  geom:
  - 16.015254327547446
  - 8.395559816646523
  - 0.405689912698912
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 91
  kind: chair
  shape: box
  geom:
  - 15.172891673812213
  - 7.872325516088725
  - 15.592891673812215
  - 8.292325516088725
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5039
  - 0.3294
  - 0.1557
  color_b:
  - 0.5039
  - 0.3294
  - 0.1557
  scale_m: 0.3
  top:
  - 0.5543
  - 0.3623
  - 0.1712
- id: 92
  kind: table
  shape: box
  geom:
  - 18.67545229669044
  - 2.0421682598126454
  - 19.475452296690438
  - 2.842168259812645
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 93
  kind: chair
  shape: box
  geom:
  - 18.16545229669044
  - 2.2321682598126453
  - 18.58545229669044
  - 2.6521682598126453
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5253
  - 0.3332
  - 0.1956
  color_b:
  - 0.5253
  - 0.3332
  - 0.1956
  scale_m: 0.3
  top:
  - 0.5779
  - 0.3665
  - 0.2152
- id: 94
  kind: chair
  shape: box
  geom:
  - 19.565452296690438
  - 2.2321682598126453
  - 19.98545229669044
  - 2.6521682598126453
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5253
  - 0.3332
  - 0.1956
  color_b:
  - 0.5253
  - 0.3332
  - 0.1956
  scale_m: 0.3
  top:
  - 0.5779
  - 0.3665
  - 0.2152
- id: 95
  kind: table
  shape: box
  geom:
  - 18.75192418622788
  - 5.082487681235465
  - 19.551924186227875
  - 5.882487681235466
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 96
  kind: chair
  shape: box
  geom:
  - 18.241924186227877
  - 5.272487681235465
  - 18.66192418622788
  - 5.692487681235465
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5117
  - 0.3697
  - 0.1888
  color_b:
  - 0.5117
  - 0.3697
  - 0.1888
  scale_m: 0.3
  top:
  - 0.5629
  - 0.4067
  - 0.2076
- id: 97
  kind: chair
  shape: box
  geom:
  - 18.941924186227876
  - 4.572487681235465
  - 19.361924186227878
  - 4.992487681235465
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5117
  - 0.3697
  - 0.1888
  color_b:
  - 0.5117
  - 0.3697
  - 0.1888
  scale_m: 0.3
  top:
  - 0.5629
  - 0.4067
  - 0.2076
- id: 98
  kind: table
  shape: box
  geom:
  - 18.786900651423032
  - 8.280705683067113
  - 19.986900651423035
  - 9.080705683067114
  height_m: 0.75
  texture: wood
  color_a:
  - 0.42
  - 0.28
  - 0.16
  color_b:
  - 0.42
  - 0.28
  - 0.16
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 99
  kind: chair
  shape: box
  geom:
  - 18.27690065142303
  - 8.470705683067113
  - 18.696900651423032
  - 8.890705683067115
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6526
  - 0.5501
  - 0.3215
  color_b:
  - 0.6526
  - 0.5501
  - 0.3215
  scale_m: 0.3
  top:
  - 0.7178
  - 0.6051
  - 0.3537
- id: 100
  kind: chair
  shape: box
  geom:
  - 20.076900651423035
  - 8.470705683067113
  - 20.496900651423037
  - 8.890705683067115
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6526
  - 0.5501
  - 0.3215
  color_b:
  - 0.6526
  - 0.5501
  - 0.3215
  scale_m: 0.3
  top:
  - 0.7178
  - 0.6051
  - 0.3537
- id: 101
  kind: chair
  shape: box
  geom:
  - 19.176900651423033
  - 7.7707056830671135
  - 19.596900651423034
  - 8.190705683067113
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6526
  - 0.5501
  - 0.3215
  color_b:
  - 0.6526
  - 0.5501
  - 0.3215
  scale_m: 0.3
  top:
  - 0.7178
  - 0.6051
  - 0.3537
- id: 102
  kind: chair
  shape: box
  geom:
  - 19.176900651423033
  - 9.170705683067114
  - 19.596900651423034
  - 9.590705683067116
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6526
  - 0.5501
  - 0.3215
  color_b:
  - 0.6526
  - 0.5501
  - 0.3215
  scale_m: 0.3
  top:
  - 0.7178
  - 0.6051
  - 0.3537
- id: 103
  kind: table
  shape: box
  geom:
  - 18.607730704867592
  - 11.04900953897927
  - 19.40773070486759
  - 12.24900953897927
  height_m: 0.75
  texture: wood
  color_a:
  - 0.3
  - 0.22
  - 0.15
  color_b:
  - 0.3
  - 0.22
  - 0.15
  scale_m: 0.6
  top:
  - 0.92
  - 0.92
  - 0.9
- id: 104
  kind: chair
  shape: box
  geom:
  - 18.09773070486759
  - 11.439009538979269
  - 18.517730704867592
  - 11.85900953897927
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3247
  - 0.178
  - 0.1488
  color_b:
  - 0.3247
  - 0.178
  - 0.1488
  scale_m: 0.3
  top:
  - 0.3572
  - 0.1958
  - 0.1637
- id: 105
  kind: chair
  shape: box
  geom:
  - 19.49773070486759
  - 11.439009538979269
  - 19.91773070486759
  - 11.85900953897927
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3247
  - 0.178
  - 0.1488
  color_b:
  - 0.3247
  - 0.178
  - 0.1488
  scale_m: 0.3
  top:
  - 0.3572
  - 0.1958
  - 0.1637
- id: 106
  kind: chair
  shape: box
  geom:
  - 18.79773070486759
  - 10.539009538979268
  - 19.21773070486759
  - 10.95900953897927
  height_m: 0.9
  texture: wood
  color_a:
  - 0.3247
  - 0.178
  - 0.1488
  color_b:
  - 0.3247
  - 0.178
  - 0.1488
  scale_m: 0.3
  top:
  - 0.3572
  - 0.1958
  - 0.1637
- id: 107
  kind: table
  shape: box
  geom:
  - 22.114448152102057
  - 2.029484755863075
  - 22.914448152102054
  - 3.229484755863075
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.75
  - 0.15
  - 0.15
- id: 108
  kind: chair
  shape: box
  geom:
  - 23.004448152102054
  - 2.419484755863075
  - 23.424448152102055
  - 2.839484755863075
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4533
  - 0.3132
  - 0.1243
  color_b:
  - 0.4533
  - 0.3132
  - 0.1243
  scale_m: 0.3
  top:
  - 0.4986
  - 0.3445
  - 0.1368
- id: 109
  kind: chair
  shape: box
  geom:
  - 22.304448152102054
  - 1.5194847558630749
  - 22.724448152102056
  - 1.9394847558630748
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4533
  - 0.3132
  - 0.1243
  color_b:
  - 0.4533
  - 0.3132
  - 0.1243
  scale_m: 0.3
  top:
  - 0.4986
  - 0.3445
  - 0.1368
- id: 110
  kind: chair
  shape: box
  geom:
  - 22.304448152102054
  - 3.319484755863075
  - 22.724448152102056
  - 3.739484755863075
  height_m: 0.9
  texture: wood
  color_a:
  - 0.4533
  - 0.3132
  - 0.1243
  color_b:
  - 0.4533
  - 0.3132
  - 0.1243
  scale_m: 0.3
  top:
  - 0.4986
  - 0.3445
  - 0.1368
- id: 111
  kind: table
  shape: circle
  geom:
  - 22.33352715921111
  - 8.429316193435993
  - 0.5314249095879628
  height_m: 0.75
  texture: wood
  color_a:
  - 0.7
  - 0.52
  - 0.32
  color_b:
  - 0.7
  - 0.52
  - 0.32
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 112
  kind: chair
  shape: box
  geom:
  - 22.907682978043724
  - 8.495662049338158
  - 23.327682978043725
  - 8.91566204933816
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2843
  - 0.2172
  - 0.1063
  color_b:
  - 0.2843
  - 0.2172
  - 0.1063
  scale_m: 0.3
  top:
  - 0.3127
  - 0.2389
  - 0.117
- id: 113
  kind: chair
  shape: box
  geom:
  - 21.84718130330894
  - 9.003472012268608
  - 22.26718130330894
  - 9.42347201226861
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2843
  - 0.2172
  - 0.1063
  color_b:
  - 0.2843
  - 0.2172
  - 0.1063
  scale_m: 0.3
  top:
  - 0.3127
  - 0.2389
  - 0.117
- id: 114
  kind: chair
  shape: box
  geom:
  - 22.399873015113275
  - 7.4351603746033765
  - 22.819873015113277
  - 7.8551603746033765
  height_m: 0.9
  texture: wood
  color_a:
  - 0.2843
  - 0.2172
  - 0.1063
  color_b:
  - 0.2843
  - 0.2172
  - 0.1063
  scale_m: 0.3
  top:
  - 0.3127
  - 0.2389
  - 0.117
- id: 115
  kind: table
  shape: box
  geom:
  - 21.747132103604226
  - 11.101120477937293
  - 22.94713210360423
  - 11.901120477937294
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 116
  kind: chair
  shape: box
  geom:
  - 21.237132103604225
  - 11.291120477937293
  - 21.657132103604226
  - 11.711120477937294
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6825
  - 0.5299
  - 0.2931
  color_b:
  - 0.6825
  - 0.5299
  - 0.2931
  scale_m: 0.3
  top:
  - 0.7507
  - 0.5829
  - 0.3225
- id: 117
  kind: chair
  shape: box
  geom:
  - 23.03713210360423
  - 11.291120477937293
  - 23.45713210360423
  - 11.711120477937294
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6825
  - 0.5299
  - 0.2931
  color_b:
  - 0.6825
  - 0.5299
  - 0.2931
  scale_m: 0.3
  top:
  - 0.7507
  - 0.5829
  - 0.3225
- id: 118
  kind: chair
  shape: box
  geom:
  - 22.137132103604227
  - 11.991120477937294
  - 22.55713210360423
  - 12.411120477937295
  height_m: 0.9
  texture: wood
  color_a:
  - 0.6825
  - 0.5299
  - 0.2931
  color_b:
  - 0.6825
  - 0.5299
  - 0.2931
  scale_m: 0.3
  top:
  - 0.7507
  - 0.5829
  - 0.3225
- id: 119
  kind: table
  shape: circle
  geom:
  - 22.309861054059088
  - 14.472321493471497
  - 0.5073696770722902
  height_m: 0.75
  texture: wood
  color_a:
  - 0.55
  - 0.36
  - 0.2
  color_b:
  - 0.55
  - 0.36
  - 0.2
  scale_m: 0.6
  top:
  - 0.85
  - 0.75
  - 0.45
- id: 120
  kind: chair
  shape: box
  geom:
  - 22.837108607040104
  - 14.591429137076618
  - 23.257108607040106
  - 15.01142913707662
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5657
  - 0.3418
  - 0.1948
  color_b:
  - 0.5657
  - 0.3418
  - 0.1948
  scale_m: 0.3
  top:
  - 0.6223
  - 0.376
  - 0.2143
- id: 121
  kind: chair
  shape: box
  geom:
  - 21.36261350107807
  - 13.933213849866375
  - 21.78261350107807
  - 14.353213849866377
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5657
  - 0.3418
  - 0.1948
  color_b:
  - 0.5657
  - 0.3418
  - 0.1948
  scale_m: 0.3
  top:
  - 0.6223
  - 0.376
  - 0.2143
- id: 122
  kind: chair
  shape: box
  geom:
  - 22.42896869766421
  - 13.52507394049048
  - 22.848968697664212
  - 13.94507394049048
  height_m: 0.9
  texture: wood
  color_a:
  - 0.5657
  - 0.3418
  - 0.1948
  color_b:
  - 0.5657
  - 0.3418
  - 0.1948
  scale_m: 0.3
  top:
  - 0.6223
  - 0.376
  - 0.2143
