format: smedirl-episodes
version: 2
scene: corner
episodes:
- id: crowd-01
  robot:
    start: [-5.3527, -0.7946]
    goal: [0.2753, 4.777]
  humans:
  - start: [0.6582, 4.7772]
    goal: [-5.2763, -0.0454]
    delay: 0.37
    speed: 1.096
  - start: [1.1241, 4.2166]
    goal: [-4.2492, -0.535]
    delay: 2.43
    speed: 0.959
  - start: [-0.2496, 5.1315]
    goal: [-5.0861, -1.4626]
    delay: 0.22
    speed: 0.992
  conflict: true
- id: crowd-02
  robot:
    start: [-5.0331, -0.2189]
    goal: [-1.5846, 4.4952]
  humans:
  - start: [0.2216, 4.3505]
    goal: [-4.3653, 1.1511]
    delay: 0.68
    speed: 1.155
  - start: [-0.18, 5.077]
    goal: [-4.319, -0.7904]
    delay: 2.98
    speed: 1.132
  - start: [-0.8895, 4.6607]
    goal: [-5.3974, -0.2122]
    delay: 2.33
    speed: 1.115
  conflict: true
- id: crowd-03
  robot:
    start: [2.0038, 4.9475]
    goal: [-4.8211, 1.4892]
  humans:
  - start: [-4.8378, 0.7926]
    goal: [0.5268, 4.7649]
    delay: 0.03
    speed: 1.11
  - start: [-5.1875, -0.661]
    goal: [-1.405, 4.8288]
    delay: 2.48
    speed: 1.106
  - start: [-4.3916, -0.7501]
    goal: [1.5951, 4.2414]
    delay: 1.22
    speed: 1.105
  conflict: true
- id: crowd-04
  robot:
    start: [-1.5435, 5.2111]
    goal: [-5.3363, 1.2084]
  humans:
  - start: [-4.5035, -1.5114]
    goal: [0.6998, 5.3538]
    delay: 0.51
    speed: 1.175
  - start: [-5.1569, 0.3016]
    goal: [1.2828, 4.5261]
    delay: 0.35
    speed: 1.066
  - start: [-4.4105, 0.5624]
    goal: [-0.8053, 4.7118]
    delay: 0.67
    speed: 1.098
  conflict: true
- id: crowd-05
  robot:
    start: [-1.8802, 4.9141]
    goal: [-5.0803, -0.5119]
  humans:
  - start: [-4.7553, 0.5427]
    goal: [-0.8782, 4.5806]
    delay: 0.45
    speed: 1.199
  - start: [-5.1775, -0.0052]
    goal: [1.3633, 4.8606]
    delay: 0.5
    speed: 1.059
  - start: [-4.6418, 1.2189]
    goal: [-2.0854, 4.53]
    delay: 1.29
    speed: 1.198
  - start: [-5.3879, -1.2681]
    goal: [0.127, 5.1407]
    delay: 2.64
    speed: 1.089
  conflict: true
- id: crowd-06
  robot:
    start: [-1.0063, 5.0987]
    goal: [-4.4756, 0.9773]
  humans:
  - start: [-5.3522, -1.071]
    goal: [1.6787, 4.3255]
    delay: 4.86
    speed: 1.141
  - start: [-4.8935, -0.1762]
    goal: [0.009, 4.2673]
    delay: 0.59
    speed: 0.999
  conflict: false
- id: crowd-07
  robot:
    start: [0.2181, 4.6512]
    goal: [-5.0208, 0.3421]
  humans:
  - start: [-4.2379, -0.1873]
    goal: [0.3077, 4.5202]
    delay: 4.72
    speed: 1.081
  - start: [-4.3599, -1.4601]
    goal: [1.8814, 4.4323]
    delay: 1.32
    speed: 1.068
  conflict: false
- id: crowd-08
  robot:
    start: [1.8505, 4.2859]
    goal: [-5.1776, 0.2909]
  humans:
  - start: [-4.4232, 0.2612]
    goal: [2.0001, 4.3243]
    delay: 0.0
    speed: 1.155
  - start: [-4.9263, -0.9904]
    goal: [0.9111, 4.7436]
    delay: 1.8
    speed: 1.079
  - start: [-4.3839, 1.2299]
    goal: [-0.0339, 5.3277]
    delay: 0.4
    speed: 0.955
  conflict: true
