format: smedirl-episodes
version: 1
scene: junction
episodes:
- id: train-01
  robot:
    start: [-5.9865, -0.0523]
    goal: [5.2639, -1.3235]
  human:
    start: [5.4809, -0.2145]
    goal: [-5.8961, 1.4119]
    delay: 0.25
    speed: 1.175
  conflict: true
- id: train-02
  robot:
    start: [-5.9783, -0.6844]
    goal: [6.1855, 1.6498]
  human:
    start: [5.2728, 1.3015]
    goal: [-5.4685, 0.6098]
    delay: 0.19
    speed: 1.196
  conflict: true
- id: train-03
  robot:
    start: [6.2166, 1.5355]
    goal: [-1.504, -4.9714]
  human:
    start: [-0.4714, -4.7494]
    goal: [5.7387, -0.6664]
    delay: 0.64
    speed: 1.043
  conflict: true
- id: train-04
  robot:
    start: [-6.3548, -0.9782]
    goal: [-1.754, -4.9087]
  human:
    start: [0.77, -5.268]
    goal: [-6.1034, -1.0586]
    delay: 0.48
    speed: 1.12
  conflict: true
- id: train-05
  robot:
    start: [-6.3207, 1.0844]
    goal: [0.2931, -4.8481]
  human:
    start: [-0.8291, -5.1361]
    goal: [-5.4584, 0.7895]
    delay: 5.27
    speed: 1.08
  conflict: false
- id: train-06
  robot:
    start: [-6.3954, -1.8058]
    goal: [6.3711, 0.7357]
  human:
    start: [5.6113, -1.6621]
    goal: [-5.2058, 1.2844]
    delay: 0.19
    speed: 1.141
  conflict: true
- id: train-07
  robot:
    start: [6.0357, -1.7303]
    goal: [0.4021, -4.7857]
  human:
    start: [-1.6352, -4.96]
    goal: [5.5451, 0.1487]
    delay: 0.05
    speed: 1.086
  conflict: true
