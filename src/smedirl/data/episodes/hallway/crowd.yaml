format: smedirl-episodes
version: 2
scene: hallway
episodes:
- id: crowd-01
  robot:
    start: [5.9432, -2.2514]
    goal: [-5.5306, 2.2352]
  humans:
  - start: [-5.3721, -1.5134]
    goal: [5.8323, -1.6848]
    delay: 0.0
    speed: 1.05
  - start: [-5.3535, 0.9453]
    goal: [5.7517, 1.5275]
    delay: 1.68
    speed: 1.098
  - start: [-6.169, 1.5927]
    goal: [6.0427, -0.172]
    delay: 2.92
    speed: 1.038
  conflict: true
- id: crowd-02
  robot:
    start: [-5.9777, 0.9321]
    goal: [5.5393, -1.5259]
  humans:
  - start: [5.8452, 0.6574]
    goal: [-5.319, -1.1417]
    delay: 0.05
    speed: 1.132
  - start: [5.3431, -1.7174]
    goal: [-5.908, -0.1444]
    delay: 1.5
    speed: 0.901
  - start: [6.1329, 2.117]
    goal: [-5.2126, 1.9989]
    delay: 0.3
    speed: 1.098
  conflict: true
- id: crowd-03
  robot:
    start: [-5.6162, 2.3966]
    goal: [5.4032, -1.101]
  humans:
  - start: [5.6786, -0.2554]
    goal: [-6.2279, 2.1469]
    delay: 0.7
    speed: 1.168
  - start: [5.769, 1.9079]
    goal: [-5.5618, -0.7053]
    delay: 0.37
    speed: 0.914
  - start: [6.194, -2.2327]
    goal: [-6.2774, -2.2448]
    delay: 1.2
    speed: 0.929
  - start: [5.3776, 0.33]
    goal: [-5.5029, 0.4199]
    delay: 0.57
    speed: 1.179
  conflict: true
- id: crowd-04
  robot:
    start: [-6.1684, 1.738]
    goal: [6.3113, 0.5709]
  humans:
  - start: [5.2747, 0.7249]
    goal: [-5.5024, -1.5885]
    delay: 0.27
    speed: 1.064
  - start: [5.845, -0.0257]
    goal: [-5.3392, 1.9595]
    delay: 1.0
    speed: 1.197
  - start: [5.4637, 1.7454]
    goal: [-6.3698, 1.1556]
    delay: 0.24
    speed: 1.135
  - start: [5.778, 2.3468]
    goal: [-5.4213, 0.5235]
    delay: 2.74
    speed: 1.033
  conflict: true
- id: crowd-05
  robot:
    start: [-6.0847, 1.4685]
    goal: [5.8021, 2.1704]
  humans:
  - start: [5.3116, -0.3414]
    goal: [-6.2701, -1.1746]
    delay: 0.34
    speed: 1.034
  - start: [6.1847, 0.1615]
    goal: [-5.8003, 0.0333]
    delay: 2.87
    speed: 1.151
  conflict: true
- id: crowd-06
  robot:
    start: [5.3207, -1.3354]
    goal: [-5.3106, 1.8209]
  humans:
  - start: [-6.3998, 0.1088]
    goal: [5.2358, -1.622]
    delay: 4.19
    speed: 1.081
  - start: [-5.5612, -1.642]
    goal: [5.7349, -0.7429]
    delay: 1.7
    speed: 1.057
  - start: [-5.9183, -1.0237]
    goal: [5.5614, 0.9903]
    delay: 0.91
    speed: 1.089
  - start: [-5.5902, 1.0157]
    goal: [5.6667, 2.1111]
    delay: 2.87
    speed: 0.946
  conflict: false
- id: crowd-07
  robot:
    start: [-5.2295, -1.4645]
    goal: [6.2049, -1.612]
  humans:
  - start: [6.0345, -0.5117]
    goal: [-5.4226, -1.3009]
    delay: 3.05
    speed: 1.112
  - start: [5.2742, 0.2643]
    goal: [-5.5866, 0.7552]
    delay: 1.45
    speed: 1.105
  - start: [5.7378, 1.3165]
    goal: [-6.2879, 1.7356]
    delay: 0.65
    speed: 1.067
  conflict: false
- id: crowd-08
  robot:
    start: [6.2662, 0.6054]
    goal: [-5.972, -1.8269]
  humans:
  - start: [-5.6111, -1.12]
    goal: [5.8437, -2.3997]
    delay: 0.02
    speed: 1.176
  - start: [-6.2113, 0.1376]
    goal: [6.287, 1.2783]
    delay: 2.07
    speed: 0.917
  conflict: true
