format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: ood-fast-01
  robot:
    start: [-2.3468, 0.4237]
    goal: [1.879, -0.6542]
  human:
    start: [2.7647, 0.1043]
    goal: [-2.6162, 0.0346]
    delay: 4.75
    speed: 1.396
  conflict: false
- id: ood-fast-02
  robot:
    start: [-1.5225, 0.3923]
    goal: [2.4964, 0.5751]
  human:
    start: [2.6675, -0.0959]
    goal: [-2.4807, -0.4947]
    delay: 0.21
    speed: 1.363
  conflict: true
- id: ood-fast-03
  robot:
    start: [1.4791, -0.5761]
    goal: [-1.8279, 1.1936]
  human:
    start: [-2.3402, 0.6983]
    goal: [1.9189, 0.8536]
    delay: 0.09
    speed: 1.449
  conflict: true
- id: ood-fast-04
  robot:
    start: [2.6063, 0.4312]
    goal: [-2.533, 1.5685]
  human:
    start: [-2.4306, -0.2139]
    goal: [1.6303, -0.6203]
    delay: 0.9
    speed: 1.258
  conflict: true
- id: ood-fast-05
  robot:
    start: [-1.6468, -0.0458]
    goal: [1.6404, 0.3123]
  human:
    start: [1.5456, 0.6392]
    goal: [-1.7815, 0.9473]
    delay: 0.6
    speed: 1.202
  conflict: true
- id: ood-fast-06
  robot:
    start: [-2.5619, -0.4107]
    goal: [2.728, -0.339]
  human:
    start: [2.7812, 0.4273]
    goal: [-2.596, 1.4959]
    delay: 0.57
    speed: 1.287
  conflict: true
- id: ood-fast-07
  robot:
    start: [-1.8226, 0.0888]
    goal: [2.4491, 0.1872]
  human:
    start: [2.6923, -0.4916]
    goal: [-1.9568, 0.8691]
    delay: 0.21
    speed: 1.476
  conflict: true
- id: ood-fast-08
  robot:
    start: [2.5703, -0.4621]
    goal: [-2.2633, 1.1821]
  human:
    start: [-2.5732, -0.4544]
    goal: [2.1079, 0.315]
    delay: 5.81
    speed: 1.465
  conflict: false
- id: ood-fast-09
  robot:
    start: [1.8479, -0.6169]
    goal: [-1.8925, 0.4577]
  human:
    start: [-1.8536, -0.5648]
    goal: [2.2352, -0.6964]
    delay: 0.38
    speed: 1.356
  conflict: true
- id: ood-fast-10
  robot:
    start: [1.894, -0.0615]
    goal: [-2.4372, 0.0915]
  human:
    start: [-2.3811, 0.2468]
    goal: [2.3659, 0.111]
    delay: 3.82
    speed: 1.499
  conflict: false
- id: ood-fast-11
  robot:
    start: [-1.6635, -0.3143]
    goal: [1.6538, 0.2518]
  human:
    start: [2.4544, -0.5579]
    goal: [-2.7627, 0.0514]
    delay: 0.39
    speed: 1.461
  conflict: true
- id: ood-fast-12
  robot:
    start: [1.8097, 0.6853]
    goal: [-2.7068, 1.1031]
  human:
    start: [-1.6172, 0.5027]
    goal: [2.4367, -0.7622]
    delay: 0.86
    speed: 1.368
  conflict: true
- id: ood-fast-13
  robot:
    start: [2.4373, 0.414]
    goal: [-1.6359, 1.5529]
  human:
    start: [-1.7331, -0.0858]
    goal: [1.7315, 0.3711]
    delay: 1.32
    speed: 1.305
  conflict: true
