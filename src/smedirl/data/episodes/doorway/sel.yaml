# The checkpoint-selection suite of `smedirl reproduce`: val-like (val's share of conflicts), four
# times val's size, run twice per episode, so that selection sees contacts (README, Manners). Never
# test, never tune. Drawn by: smedirl episodes --count 40 --conflicts 32 --seed 707 --prefix sel
# --exclude train --exclude val --exclude test --exclude tune --out sel.yaml
format: smedirl-episodes
version: 2
scene: doorway
episodes:
- id: sel-01
  robot:
    start: [2.6558, -0.5042]
    goal: [-2.4559, 0.2641]
  humans:
  - start: [-2.3522, -0.346]
    goal: [1.6978, -0.9671]
    delay: 0.32
    speed: 1.093
  conflict: true
- id: sel-02
  robot:
    start: [2.6384, -0.3421]
    goal: [-2.6057, 0.363]
  humans:
  - start: [-2.3257, 0.1456]
    goal: [2.4421, -0.9431]
    delay: 0.22
    speed: 1.107
  conflict: true
- id: sel-03
  robot:
    start: [2.1461, 0.3884]
    goal: [-2.5294, 0.6802]
  humans:
  - start: [-1.6302, 0.4609]
    goal: [2.5683, -0.5693]
    delay: 0.04
    speed: 1.012
  conflict: true
- id: sel-04
  robot:
    start: [2.3577, -0.2673]
    goal: [-1.9805, 0.6234]
  humans:
  - start: [-1.8618, 0.2517]
    goal: [1.7742, 0.6057]
    delay: 0.08
    speed: 1.062
  conflict: true
- id: sel-05
  robot:
    start: [2.7657, 0.2708]
    goal: [-1.8602, 1.1411]
  humans:
  - start: [-1.5107, 0.6438]
    goal: [2.7985, 0.4963]
    delay: 0.62
    speed: 0.933
  conflict: true
- id: sel-06
  robot:
    start: [2.3201, 0.1032]
    goal: [-2.0163, 1.5011]
  humans:
  - start: [-1.5217, -0.2597]
    goal: [2.2172, 0.5248]
    delay: 0.49
    speed: 1.076
  conflict: true
- id: sel-07
  robot:
    start: [2.4479, 0.1634]
    goal: [-2.0639, 0.7492]
  humans:
  - start: [-1.7362, 0.5582]
    goal: [1.7639, -0.9637]
    delay: 0.4
    speed: 1.07
  conflict: true
- id: sel-08
  robot:
    start: [2.1609, 0.5114]
    goal: [-1.6273, 0.5503]
  humans:
  - start: [-1.5119, 0.4578]
    goal: [2.0051, 0.2981]
    delay: 4.9
    speed: 1.137
  conflict: false
- id: sel-09
  robot:
    start: [2.6939, -0.3015]
    goal: [-2.3339, -0.6079]
  humans:
  - start: [-2.0438, 0.6708]
    goal: [2.3567, -0.0989]
    delay: 0.11
    speed: 1.095
  conflict: true
- id: sel-10
  robot:
    start: [1.8945, 0.4001]
    goal: [-2.7371, 0.8699]
  humans:
  - start: [-1.7113, -0.0407]
    goal: [2.5143, 0.0558]
    delay: 0.17
    speed: 1.088
  conflict: true
- id: sel-11
  robot:
    start: [1.7697, 0.5234]
    goal: [-2.5788, -0.1145]
  humans:
  - start: [-1.6921, 0.1997]
    goal: [2.4663, -0.6896]
    delay: 0.18
    speed: 1.005
  conflict: true
- id: sel-12
  robot:
    start: [1.8366, -0.1605]
    goal: [-2.2082, 1.5586]
  humans:
  - start: [-1.7995, 0.4259]
    goal: [2.0222, -1.017]
    delay: 4.66
    speed: 1.168
  conflict: false
- id: sel-13
  robot:
    start: [-2.3287, -0.6605]
    goal: [2.1727, 0.1306]
  humans:
  - start: [1.5518, -0.1948]
    goal: [-1.7786, 1.0536]
    delay: 0.55
    speed: 0.921
  conflict: true
- id: sel-14
  robot:
    start: [-2.546, -0.2418]
    goal: [2.3791, -0.3359]
  humans:
  - start: [2.0003, 0.6192]
    goal: [-1.9405, 0.7434]
    delay: 0.17
    speed: 0.938
  conflict: true
- id: sel-15
  robot:
    start: [2.3882, -0.3514]
    goal: [-2.0925, 0.2362]
  humans:
  - start: [-1.5611, 0.0424]
    goal: [1.845, -0.6704]
    delay: 0.55
    speed: 1.118
  conflict: true
- id: sel-16
  robot:
    start: [-2.3998, -0.1882]
    goal: [1.9605, 0.1573]
  humans:
  - start: [1.9962, 0.0077]
    goal: [-2.3753, 1.4169]
    delay: 0.67
    speed: 1.178
  conflict: true
- id: sel-17
  robot:
    start: [-2.2253, 0.3267]
    goal: [2.5686, 0.4507]
  humans:
  - start: [1.422, -0.4526]
    goal: [-2.314, 0.7621]
    delay: 0.53
    speed: 1.032
  conflict: true
- id: sel-18
  robot:
    start: [2.1228, 0.5224]
    goal: [-1.9776, 1.2712]
  humans:
  - start: [-1.5988, -0.2936]
    goal: [2.7427, 0.7522]
    delay: 0.33
    speed: 0.979
  conflict: true
- id: sel-19
  robot:
    start: [2.7663, 0.5697]
    goal: [-2.6717, 0.6948]
  humans:
  - start: [-2.7262, 0.3728]
    goal: [2.4227, -0.5266]
    delay: 0.08
    speed: 1.116
  conflict: true
- id: sel-20
  robot:
    start: [2.7477, -0.2031]
    goal: [-1.7702, -0.157]
  humans:
  - start: [-1.5092, 0.145]
    goal: [2.0221, -0.5164]
    delay: 0.74
    speed: 1.191
  conflict: true
- id: sel-21
  robot:
    start: [2.3894, -0.3401]
    goal: [-2.4716, 0.8518]
  humans:
  - start: [-1.8865, -0.6158]
    goal: [2.7921, 0.3061]
    delay: 0.3
    speed: 1.073
  conflict: true
- id: sel-22
  robot:
    start: [1.71, -0.6296]
    goal: [-2.6112, 0.6116]
  humans:
  - start: [-2.1836, 0.0549]
    goal: [2.4443, -0.0487]
    delay: 4.08
    speed: 0.989
  conflict: false
- id: sel-23
  robot:
    start: [-2.3193, 0.1978]
    goal: [2.6378, 0.4777]
  humans:
  - start: [2.3748, 0.4817]
    goal: [-1.6517, -0.6994]
    delay: 0.14
    speed: 1.113
  conflict: true
- id: sel-24
  robot:
    start: [1.9552, -0.2865]
    goal: [-2.1013, 1.5986]
  humans:
  - start: [-1.5758, -0.0685]
    goal: [1.9744, 0.7303]
    delay: 5.84
    speed: 1.056
  conflict: false
- id: sel-25
  robot:
    start: [1.9435, -0.3925]
    goal: [-1.7271, 0.2472]
  humans:
  - start: [-1.5699, -0.2004]
    goal: [2.5798, -0.2331]
    delay: 4.77
    speed: 1.04
  conflict: false
- id: sel-26
  robot:
    start: [2.6821, 0.2596]
    goal: [-1.7791, 1.3034]
  humans:
  - start: [-1.7688, -0.2209]
    goal: [1.9183, -0.7674]
    delay: 0.22
    speed: 1.151
  conflict: true
- id: sel-27
  robot:
    start: [2.6377, 0.3152]
    goal: [-2.2143, 0.8313]
  humans:
  - start: [-2.4139, 0.2219]
    goal: [2.7985, -1.0481]
    delay: 0.04
    speed: 1.178
  conflict: true
- id: sel-28
  robot:
    start: [-1.5346, -0.6788]
    goal: [2.4431, -0.1357]
  humans:
  - start: [1.6163, 0.1832]
    goal: [-2.5049, 1.4463]
    delay: 0.37
    speed: 1.071
  conflict: true
- id: sel-29
  robot:
    start: [-2.5853, -0.5382]
    goal: [2.4076, 0.7587]
  humans:
  - start: [1.8961, -0.126]
    goal: [-2.0273, -0.4403]
    delay: 0.66
    speed: 1.16
  conflict: true
- id: sel-30
  robot:
    start: [2.6277, -0.043]
    goal: [-2.7945, 1.5168]
  humans:
  - start: [-1.6987, -0.0231]
    goal: [1.6576, -0.3859]
    delay: 0.65
    speed: 1.151
  conflict: true
- id: sel-31
  robot:
    start: [-1.9323, 0.5572]
    goal: [2.6051, 0.6293]
  humans:
  - start: [1.6351, 0.1939]
    goal: [-2.614, 0.8259]
    delay: 4.56
    speed: 1.039
  conflict: false
- id: sel-32
  robot:
    start: [2.7728, -0.4927]
    goal: [-1.8182, 0.0929]
  humans:
  - start: [-1.7501, 0.3039]
    goal: [2.7586, 0.7509]
    delay: 0.55
    speed: 1.19
  conflict: true
- id: sel-33
  robot:
    start: [-1.842, 0.0892]
    goal: [2.6058, -0.646]
  humans:
  - start: [1.5215, 0.5136]
    goal: [-2.2308, 1.2211]
    delay: 0.0
    speed: 1.037
  conflict: true
- id: sel-34
  robot:
    start: [2.7255, -0.4203]
    goal: [-1.7394, 0.1698]
  humans:
  - start: [-2.4975, -0.272]
    goal: [2.6291, 0.4307]
    delay: 0.08
    speed: 1.168
  conflict: true
- id: sel-35
  robot:
    start: [2.7435, 0.6176]
    goal: [-2.7053, -0.253]
  humans:
  - start: [-2.3418, -0.2179]
    goal: [1.9627, 0.3787]
    delay: 0.18
    speed: 0.989
  conflict: true
- id: sel-36
  robot:
    start: [1.8741, -0.5295]
    goal: [-1.8702, -0.3938]
  humans:
  - start: [-2.2794, 0.1364]
    goal: [2.029, -0.2746]
    delay: 4.44
    speed: 1.056
  conflict: false
- id: sel-37
  robot:
    start: [2.7047, -0.1301]
    goal: [-1.7258, 1.0995]
  humans:
  - start: [-1.9346, 0.0773]
    goal: [1.9913, -0.2981]
    delay: 0.66
    speed: 1.191
  conflict: true
- id: sel-38
  robot:
    start: [-1.5662, 0.4421]
    goal: [1.9312, 0.6262]
  humans:
  - start: [2.1132, 0.2119]
    goal: [-2.0257, 1.0945]
    delay: 5.24
    speed: 1.057
  conflict: false
- id: sel-39
  robot:
    start: [2.6766, 0.4311]
    goal: [-2.374, 1.4931]
  humans:
  - start: [-1.9259, -0.5141]
    goal: [2.764, 0.7996]
    delay: 0.05
    speed: 1.171
  conflict: true
- id: sel-40
  robot:
    start: [-2.5478, -0.0006]
    goal: [2.7175, -1.0147]
  humans:
  - start: [1.6639, -0.4886]
    goal: [-2.5829, 0.434]
    delay: 0.77
    speed: 1.183
  conflict: true
