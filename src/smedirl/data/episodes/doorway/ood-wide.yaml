format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: ood-wide-01
  robot:
    start: [2.3432, 0.6958]
    goal: [-1.8319, 0.4541]
  human:
    start: [-2.3997, 0.3226]
    goal: [1.7524, -0.4725]
    delay: 4.54
    speed: 1.11
  conflict: false
- id: ood-wide-02
  robot:
    start: [-2.3404, -0.403]
    goal: [1.9095, -0.1875]
  human:
    start: [2.3813, 0.038]
    goal: [-1.8528, 0.6007]
    delay: 0.08
    speed: 1.014
  conflict: true
- id: ood-wide-03
  robot:
    start: [2.4295, 0.3849]
    goal: [-2.3578, 0.4916]
  human:
    start: [-2.0016, 1.0132]
    goal: [1.6061, -0.7886]
    delay: 3.24
    speed: 0.91
  conflict: false
- id: ood-wide-04
  robot:
    start: [-2.6818, 0.1835]
    goal: [2.6257, 0.3083]
  human:
    start: [2.2742, -1.0207]
    goal: [-1.7773, 1.037]
    delay: 0.2
    speed: 1.111
  conflict: true
- id: ood-wide-05
  robot:
    start: [2.8599, 0.0265]
    goal: [-2.6473, 0.9499]
  human:
    start: [-2.1444, 0.661]
    goal: [2.2021, -0.8074]
    delay: 0.46
    speed: 1.186
  conflict: true
- id: ood-wide-06
  robot:
    start: [2.6095, 0.431]
    goal: [-1.6803, 1.5762]
  human:
    start: [-2.1229, 0.6565]
    goal: [2.1791, 0.6949]
    delay: 0.47
    speed: 1.19
  conflict: true
- id: ood-wide-07
  robot:
    start: [2.7853, -0.9615]
    goal: [-2.7594, -0.3491]
  human:
    start: [-2.324, -0.0966]
    goal: [2.3834, -0.3866]
    delay: 0.49
    speed: 1.042
  conflict: true
- id: ood-wide-08
  robot:
    start: [-2.7629, -0.7492]
    goal: [2.2965, -0.8902]
  human:
    start: [2.6478, 0.2135]
    goal: [-2.7251, 0.9033]
    delay: 0.15
    speed: 0.982
  conflict: true
- id: ood-wide-09
  robot:
    start: [-2.4502, 0.2197]
    goal: [1.664, -1.4042]
  human:
    start: [2.1241, 0.5295]
    goal: [-1.8898, 0.9373]
    delay: 0.09
    speed: 0.977
  conflict: true
- id: ood-wide-10
  robot:
    start: [2.4934, -0.6638]
    goal: [-1.6683, 0.1951]
  human:
    start: [-2.2101, 0.8047]
    goal: [2.7076, -0.3112]
    delay: 0.32
    speed: 1.198
  conflict: true
- id: ood-wide-11
  robot:
    start: [-2.8582, 0.7345]
    goal: [1.9167, 0.8703]
  human:
    start: [2.1029, -0.5289]
    goal: [-2.4247, 0.9603]
    delay: 0.72
    speed: 1.115
  conflict: true
- id: ood-wide-12
  robot:
    start: [2.101, -0.748]
    goal: [-1.8096, 0.2636]
  human:
    start: [-2.2005, 0.2939]
    goal: [2.1651, -0.8533]
    delay: 0.19
    speed: 1.178
  conflict: true
- id: ood-wide-13
  robot:
    start: [-2.0899, -0.5788]
    goal: [2.3188, -0.7589]
  human:
    start: [2.322, -0.8349]
    goal: [-2.2913, 1.2628]
    delay: 3.03
    speed: 0.932
  conflict: false
