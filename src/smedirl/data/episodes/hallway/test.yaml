format: smedirl-episodes
version: 1
scene: hallway
episodes:
- id: test-01
  robot:
    start: [6.3383, -2.2905]
    goal: [-6.3789, 0.1006]
  human:
    start: [-5.8442, -0.0416]
    goal: [5.2992, 1.6013]
    delay: 0.12
    speed: 1.061
  conflict: true
- id: test-02
  robot:
    start: [-5.2336, -1.5399]
    goal: [6.377, 0.7917]
  human:
    start: [6.1586, 0.6485]
    goal: [-5.5651, 1.8861]
    delay: 1.83
    speed: 0.919
  conflict: false
- id: test-03
  robot:
    start: [5.8262, 1.7786]
    goal: [-5.5605, 1.2301]
  human:
    start: [-5.4335, 0.2927]
    goal: [6.2303, -1.4536]
    delay: 0.41
    speed: 1.183
  conflict: true
- id: test-04
  robot:
    start: [-6.2646, 0.6567]
    goal: [5.7405, -2.1726]
  human:
    start: [5.4135, 1.3358]
    goal: [-6.3843, 0.8347]
    delay: 0.04
    speed: 1.157
  conflict: true
- id: test-05
  robot:
    start: [5.4098, -0.9255]
    goal: [-5.7718, -1.9903]
  human:
    start: [-5.4644, -0.5011]
    goal: [6.3211, 1.0705]
    delay: 0.02
    speed: 1.19
  conflict: true
- id: test-06
  robot:
    start: [-5.8112, 1.9183]
    goal: [5.6725, 0.1399]
  human:
    start: [6.0605, 1.4922]
    goal: [-5.5739, 1.683]
    delay: 3.59
    speed: 1.065
  conflict: false
- id: test-07
  robot:
    start: [5.2228, 1.8563]
    goal: [-5.8577, 0.063]
  human:
    start: [-5.4902, -0.0423]
    goal: [5.303, -2.2478]
    delay: 0.06
    speed: 1.137
  conflict: true
- id: test-08
  robot:
    start: [-6.0865, 0.5915]
    goal: [5.5525, -1.5965]
  human:
    start: [5.6398, -1.9377]
    goal: [-5.6912, -2.3459]
    delay: 2.06
    speed: 0.942
  conflict: false
- id: test-09
  robot:
    start: [-6.3113, -1.074]
    goal: [5.4382, -2.1373]
  human:
    start: [5.2204, -0.2398]
    goal: [-6.3921, -1.6808]
    delay: 0.83
    speed: 1.18
  conflict: true
- id: test-10
  robot:
    start: [5.9671, -1.3571]
    goal: [-5.2664, -0.279]
  human:
    start: [-5.203, 1.1174]
    goal: [5.3975, -0.2174]
    delay: 0.09
    speed: 1.154
  conflict: true
- id: test-11
  robot:
    start: [-5.7885, -2.2318]
    goal: [5.5451, 0.0809]
  human:
    start: [6.0953, 1.1216]
    goal: [-5.3106, 1.072]
    delay: 0.38
    speed: 1.2
  conflict: true
- id: test-12
  robot:
    start: [6.0039, -2.3985]
    goal: [-5.5693, -1.8892]
  human:
    start: [-5.3697, -1.9782]
    goal: [6.3739, -0.4083]
    delay: 0.27
    speed: 1.158
  conflict: true
- id: test-13
  robot:
    start: [5.9523, -1.7371]
    goal: [-5.364, 0.5714]
  human:
    start: [-5.6174, 0.6995]
    goal: [5.6033, -2.3934]
    delay: 0.13
    speed: 1.093
  conflict: true
