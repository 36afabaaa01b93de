format: smedirl-episodes
version: 1
scene: corner
episodes:
- id: train-01
  robot:
    start: [-5.0385, -1.5672]
    goal: [-2.0025, 5.1673]
  human:
    start: [-0.7604, 5.0391]
    goal: [-4.299, -0.3043]
    delay: 0.07
    speed: 1.1
  conflict: true
- id: train-02
  robot:
    start: [-1.729, 5.1363]
    goal: [-4.3168, 1.2081]
  human:
    start: [-4.7392, -0.0185]
    goal: [-1.3166, 5.1014]
    delay: 0.08
    speed: 1.028
  conflict: true
- id: train-03
  robot:
    start: [-5.1035, 0.443]
    goal: [1.6817, 4.7387]
  human:
    start: [-0.7299, 4.3736]
    goal: [-5.3343, 0.8142]
    delay: 0.14
    speed: 1.142
  conflict: true
- id: train-04
  robot:
    start: [-1.3677, 4.9632]
    goal: [-4.3724, -1.0913]
  human:
    start: [-4.6732, 0.1235]
    goal: [0.6163, 4.3632]
    delay: 0.16
    speed: 1.112
  conflict: true
- id: train-05
  robot:
    start: [1.9085, 4.5794]
    goal: [-5.285, 0.4503]
  human:
    start: [-5.3948, 0.1208]
    goal: [-0.5284, 4.8696]
    delay: 3.62
    speed: 1.044
  conflict: false
- id: train-06
  robot:
    start: [-1.7767, 5.2648]
    goal: [-5.1643, -0.0859]
  human:
    start: [-4.4658, 0.5431]
    goal: [-1.1163, 4.6649]
    delay: 0.51
    speed: 1.048
  conflict: true
- id: train-07
  robot:
    start: [1.3212, 4.8443]
    goal: [-4.9294, 1.3794]
  human:
    start: [-4.3327, 0.0885]
    goal: [-1.7705, 4.3675]
    delay: 0.43
    speed: 1.078
  conflict: true
