format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: test-01
  robot:
    start: [2.6961, 0.5457]
    goal: [-2.0823, 0.0985]
  human:
    start: [-1.6614, -0.3807]
    goal: [1.8728, -0.3217]
    delay: 0.72
    speed: 1.115
  conflict: true
- id: test-02
  robot:
    start: [-1.9047, -0.0387]
    goal: [2.5312, 0.2829]
  human:
    start: [1.7679, -0.0836]
    goal: [-1.6457, -0.5933]
    delay: 5.35
    speed: 0.956
  conflict: false
- id: test-03
  robot:
    start: [-1.8075, 0.1012]
    goal: [2.2047, -0.0591]
  human:
    start: [2.2343, -0.0869]
    goal: [-2.5051, 1.0202]
    delay: 0.03
    speed: 1.17
  conflict: true
- id: test-04
  robot:
    start: [-2.6373, -0.0708]
    goal: [2.126, 0.8232]
  human:
    start: [1.663, -0.1278]
    goal: [-2.4002, 0.6623]
    delay: 1.02
    speed: 1.099
  conflict: true
- id: test-05
  robot:
    start: [-1.9475, -0.6349]
    goal: [1.7306, 0.08]
  human:
    start: [1.6999, -0.3183]
    goal: [-2.1928, 0.2094]
    delay: 0.27
    speed: 0.973
  conflict: true
- id: test-06
  robot:
    start: [-1.5433, 0.0342]
    goal: [1.7435, -1.1952]
  human:
    start: [2.4517, 0.6694]
    goal: [-1.679, 1.2837]
    delay: 3.09
    speed: 1.099
  conflict: false
- id: test-07
  robot:
    start: [2.1259, -0.2969]
    goal: [-1.8103, -0.0948]
  human:
    start: [-1.5872, -0.4795]
    goal: [2.6207, -0.2957]
    delay: 0.18
    speed: 1.01
  conflict: true
- id: test-08
  robot:
    start: [-2.1392, 0.0801]
    goal: [2.2255, -0.358]
  human:
    start: [1.7097, -0.3305]
    goal: [-2.1834, 1.2835]
    delay: 4.63
    speed: 1.133
  conflict: false
- id: test-09
  robot:
    start: [2.266, 0.3078]
    goal: [-2.6828, -0.7747]
  human:
    start: [-2.1004, 0.6186]
    goal: [2.3874, -0.5407]
    delay: 0.21
    speed: 1.197
  conflict: true
- id: test-10
  robot:
    start: [-2.466, 0.6723]
    goal: [1.8126, -1.37]
  human:
    start: [1.7059, -0.1186]
    goal: [-2.0492, 1.0019]
    delay: 0.02
    speed: 0.918
  conflict: true
- id: test-11
  robot:
    start: [-2.4565, -0.4745]
    goal: [2.7712, -0.9476]
  human:
    start: [1.5763, 0.5058]
    goal: [-2.4871, 1.1607]
    delay: 0.86
    speed: 1.152
  conflict: true
- id: test-12
  robot:
    start: [-2.2746, -0.6123]
    goal: [2.6739, 0.3173]
  human:
    start: [1.4746, 0.2005]
    goal: [-1.6817, 0.917]
    delay: 0.7
    speed: 0.949
  conflict: true
- id: test-13
  robot:
    start: [2.2836, -0.6716]
    goal: [-2.7321, 1.3439]
  human:
    start: [-1.6024, 0.0361]
    goal: [2.061, -0.6745]
    delay: 0.9
    speed: 1.125
  conflict: true
