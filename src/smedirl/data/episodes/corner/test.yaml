format: smedirl-episodes
version: 1
scene: corner
episodes:
- id: test-01
  robot:
    start: [-5.3386, -0.9789]
    goal: [-1.2543, 4.7592]
  human:
    start: [0.9971, 5.0747]
    goal: [-5.0373, 0.1109]
    delay: 0.03
    speed: 1.144
  conflict: true
- id: test-02
  robot:
    start: [-4.4757, 1.5904]
    goal: [1.9078, 5.2809]
  human:
    start: [0.2248, 4.6303]
    goal: [-5.2227, -0.7016]
    delay: 3.66
    speed: 1.014
  conflict: false
- id: test-03
  robot:
    start: [-0.9611, 5.0012]
    goal: [-4.8946, -0.0665]
  human:
    start: [-4.544, 1.1477]
    goal: [0.4412, 4.8131]
    delay: 0.29
    speed: 1.17
  conflict: true
- id: test-04
  robot:
    start: [1.8451, 5.2871]
    goal: [-5.0128, -0.8975]
  human:
    start: [-5.256, 0.4709]
    goal: [-0.9472, 5.3711]
    delay: 0.07
    speed: 1.117
  conflict: true
- id: test-05
  robot:
    start: [0.7252, 5.3899]
    goal: [-4.7506, 0.5318]
  human:
    start: [-4.471, -0.8147]
    goal: [-0.1681, 4.6917]
    delay: 0.25
    speed: 1.169
  conflict: true
- id: test-06
  robot:
    start: [0.4022, 4.7094]
    goal: [-4.5741, -1.3628]
  human:
    start: [-4.4907, -0.801]
    goal: [-1.0218, 5.2673]
    delay: 4.76
    speed: 1.059
  conflict: false
- id: test-07
  robot:
    start: [-4.6094, 1.5122]
    goal: [-1.1444, 4.7371]
  human:
    start: [-0.0728, 4.3702]
    goal: [-4.7881, -1.0612]
    delay: 0.64
    speed: 1.151
  conflict: true
- id: test-08
  robot:
    start: [0.0803, 5.1043]
    goal: [-4.3601, 0.9766]
  human:
    start: [-5.0125, 0.6885]
    goal: [-1.736, 4.5068]
    delay: 2.66
    speed: 0.907
  conflict: false
- id: test-09
  robot:
    start: [-5.0847, -0.4022]
    goal: [0.7823, 4.2977]
  human:
    start: [0.1967, 4.6991]
    goal: [-4.9542, 0.422]
    delay: 0.03
    speed: 1.106
  conflict: true
- id: test-10
  robot:
    start: [1.8642, 5.1037]
    goal: [-4.2708, -1.3024]
  human:
    start: [-4.39, 0.7754]
    goal: [-0.4786, 4.71]
    delay: 0.34
    speed: 1.021
  conflict: true
- id: test-11
  robot:
    start: [-2.0079, 5.0438]
    goal: [-5.338, -0.7972]
  human:
    start: [-4.8427, 0.0326]
    goal: [1.0221, 5.0328]
    delay: 0.45
    speed: 1.075
  conflict: true
- id: test-12
  robot:
    start: [-1.8718, 5.3056]
    goal: [-4.2451, 0.681]
  human:
    start: [-4.7498, -0.4482]
    goal: [0.2612, 5.3088]
    delay: 0.13
    speed: 1.031
  conflict: true
- id: test-13
  robot:
    start: [1.8983, 5.1584]
    goal: [-4.2243, 0.0132]
  human:
    start: [-4.7492, 0.7896]
    goal: [-0.5839, 4.5484]
    delay: 0.34
    speed: 1.166
  conflict: true
