format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: train-01
  robot:
    start: [2.5773, 0.4454]
    goal: [-2.7638, 1.0888]
  human:
    start: [-2.3343, -0.0412]
    goal: [1.8941, 0.2162]
    delay: 0.34
    speed: 1.187
  conflict: true
- id: train-02
  robot:
    start: [-1.4663, 0.5707]
    goal: [1.6303, -1.4033]
  human:
    start: [1.6181, 0.2453]
    goal: [-1.7616, 1.2842]
    delay: 0.09
    speed: 1.135
  conflict: true
- id: train-03
  robot:
    start: [-1.8113, 0.0393]
    goal: [2.145, 0.7902]
  human:
    start: [2.0746, 0.6316]
    goal: [-2.0304, 1.3614]
    delay: 0.01
    speed: 1.156
  conflict: true
- id: train-04
  robot:
    start: [2.5728, 0.4533]
    goal: [-2.1946, -0.5743]
  human:
    start: [-1.7281, -0.4831]
    goal: [2.6208, -0.1121]
    delay: 0.08
    speed: 0.968
  conflict: true
- id: train-05
  robot:
    start: [2.3855, 0.6608]
    goal: [-2.5745, -0.4325]
  human:
    start: [-2.2518, -0.3674]
    goal: [1.7058, -1.1081]
    delay: 5.19
    speed: 1.011
  conflict: false
- id: train-06
  robot:
    start: [-2.0595, 0.1023]
    goal: [1.7225, 0.5214]
  human:
    start: [1.7993, 0.6697]
    goal: [-2.2378, 1.5676]
    delay: 0.14
    speed: 1.186
  conflict: true
- id: train-07
  robot:
    start: [-2.2264, 0.6813]
    goal: [1.9259, 0.7596]
  human:
    start: [1.8366, -0.0469]
    goal: [-1.6822, 0.7402]
    delay: 0.33
    speed: 1.15
  conflict: true
