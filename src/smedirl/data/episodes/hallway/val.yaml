format: smedirl-episodes
version: 1
scene: hallway
episodes:
- id: val-01
  robot:
    start: [-6.3611, 2.194]
    goal: [5.951, 0.2122]
  human:
    start: [5.5051, 0.5649]
    goal: [-5.3045, -0.6201]
    delay: 0.27
    speed: 1.02
  conflict: true
- id: val-02
  robot:
    start: [-5.8544, -0.4299]
    goal: [5.7984, -0.692]
  human:
    start: [5.8071, -0.1447]
    goal: [-6.2036, -2.1044]
    delay: 0.08
    speed: 1.155
  conflict: true
- id: val-03
  robot:
    start: [5.7835, -1.2591]
    goal: [-5.2238, -1.2668]
  human:
    start: [-5.7489, 0.186]
    goal: [5.7993, -0.9535]
    delay: 0.02
    speed: 1.133
  conflict: true
- id: val-04
  robot:
    start: [5.6747, 1.7473]
    goal: [-5.2452, 0.115]
  human:
    start: [-5.5483, 0.587]
    goal: [5.3332, 1.7231]
    delay: 0.38
    speed: 1.171
  conflict: true
- id: val-05
  robot:
    start: [5.7094, -1.0693]
    goal: [-5.2335, 1.085]
  human:
    start: [-5.4475, 0.9408]
    goal: [5.6526, -1.8846]
    delay: 3.42
    speed: 1.013
  conflict: false
- id: val-06
  robot:
    start: [-6.1597, 1.9035]
    goal: [6.2882, -1.4319]
  human:
    start: [5.2187, -0.907]
    goal: [-5.6239, 0.6514]
    delay: 0.44
    speed: 1.144
  conflict: true
- id: val-07
  robot:
    start: [-6.3096, -0.9689]
    goal: [5.5856, 1.1301]
  human:
    start: [5.4914, 1.8979]
    goal: [-5.4553, -2.3379]
    delay: 0.18
    speed: 1.148
  conflict: true
- id: val-08
  robot:
    start: [5.5425, 0.3395]
    goal: [-5.3181, -2.2217]
  human:
    start: [-5.9298, -0.1019]
    goal: [5.3535, -0.234]
    delay: 4.04
    speed: 1.037
  conflict: false
- id: val-09
  robot:
    start: [6.3373, 1.9259]
    goal: [-5.5411, 0.7308]
  human:
    start: [-5.232, -1.158]
    goal: [5.2388, -0.6896]
    delay: 0.16
    speed: 1.021
  conflict: true
- id: val-10
  robot:
    start: [-5.5422, 2.1232]
    goal: [5.2135, -0.6568]
  human:
    start: [5.381, -1.2902]
    goal: [-5.3062, 2.01]
    delay: 0.03
    speed: 1.106
  conflict: true
