format: smedirl-episodes
version: 1
scene: junction
episodes:
- id: test-01
  robot:
    start: [-5.8673, 1.7075]
    goal: [-0.5045, -5.0559]
  human:
    start: [-1.1069, -5.0871]
    goal: [-5.8862, -0.2084]
    delay: 0.89
    speed: 1.194
  conflict: true
- id: test-02
  robot:
    start: [-6.1062, -0.1804]
    goal: [-1.6955, -5.2095]
  human:
    start: [1.5035, -4.7288]
    goal: [-5.5431, -0.4458]
    delay: 4.41
    speed: 1.104
  conflict: false
- id: test-03
  robot:
    start: [6.1068, 1.2869]
    goal: [-0.167, -5.2776]
  human:
    start: [-0.5445, -5.711]
    goal: [5.5832, 1.6637]
    delay: 0.03
    speed: 1.129
  conflict: true
- id: test-04
  robot:
    start: [5.4037, -1.4676]
    goal: [-5.3772, -1.2731]
  human:
    start: [-5.2991, -0.0218]
    goal: [6.0414, 1.1408]
    delay: 0.09
    speed: 1.142
  conflict: true
- id: test-05
  robot:
    start: [-5.7562, 0.9332]
    goal: [-0.8857, -5.3427]
  human:
    start: [0.0363, -5.2816]
    goal: [-5.7672, -1.314]
    delay: 0.46
    speed: 1.197
  conflict: true
- id: test-06
  robot:
    start: [5.4536, -1.6497]
    goal: [0.2193, -5.0719]
  human:
    start: [1.6009, -5.338]
    goal: [6.1762, -0.862]
    delay: 3.66
    speed: 1.04
  conflict: false
- id: test-07
  robot:
    start: [-6.0952, -0.6365]
    goal: [-1.1253, -5.0879]
  human:
    start: [-1.78, -4.7857]
    goal: [-6.1044, 1.8204]
    delay: 0.12
    speed: 1.151
  conflict: true
- id: test-08
  robot:
    start: [-6.3192, 0.8179]
    goal: [5.2112, -0.5718]
  human:
    start: [6.2245, -1.5418]
    goal: [-5.7312, 0.6675]
    delay: 3.35
    speed: 0.938
  conflict: false
- id: test-09
  robot:
    start: [0.7727, -5.6301]
    goal: [5.921, -0.7723]
  human:
    start: [5.3988, -0.1487]
    goal: [-0.8167, -5.6123]
    delay: 0.27
    speed: 1.194
  conflict: true
- id: test-10
  robot:
    start: [6.3098, -0.0341]
    goal: [1.6765, -5.2797]
  human:
    start: [1.156, -4.7787]
    goal: [6.3073, 0.1998]
    delay: 0.03
    speed: 1.104
  conflict: true
- id: test-11
  robot:
    start: [-6.3271, 0.5292]
    goal: [-0.1661, -5.6624]
  human:
    start: [0.7189, -4.8169]
    goal: [-6.0087, 1.1212]
    delay: 0.09
    speed: 0.994
  conflict: true
- id: test-12
  robot:
    start: [6.3543, -0.475]
    goal: [-0.2587, -4.8536]
  human:
    start: [-0.4103, -5.6012]
    goal: [5.8765, 0.1364]
    delay: 0.08
    speed: 1.118
  conflict: true
- id: test-13
  robot:
    start: [6.1636, 0.5678]
    goal: [-0.8251, -5.5947]
  human:
    start: [-0.2115, -5.1557]
    goal: [5.2375, -0.2621]
    delay: 0.52
    speed: 1.173
  conflict: true
