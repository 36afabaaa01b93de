format: smedirl-episodes
version: 1
scene: junction
episodes:
- id: val-01
  robot:
    start: [-6.3354, -1.5531]
    goal: [-0.5598, -5.2809]
  human:
    start: [0.4426, -5.4292]
    goal: [-6.193, 0.8088]
    delay: 0.3
    speed: 1.03
  conflict: true
- id: val-02
  robot:
    start: [-5.6962, -1.0562]
    goal: [-1.2756, -4.9441]
  human:
    start: [-0.085, -4.8061]
    goal: [-5.7902, -1.2922]
    delay: 0.01
    speed: 1.069
  conflict: true
- id: val-03
  robot:
    start: [-5.967, 0.1147]
    goal: [-0.3918, -5.1708]
  human:
    start: [-0.0613, -4.7663]
    goal: [-5.61, -0.3179]
    delay: 0.33
    speed: 1.029
  conflict: true
- id: val-04
  robot:
    start: [-1.3641, -5.572]
    goal: [6.1237, -0.664]
  human:
    start: [5.3676, 0.4542]
    goal: [0.5878, -5.2388]
    delay: 0.07
    speed: 1.158
  conflict: true
- id: val-05
  robot:
    start: [5.8871, -1.1639]
    goal: [-5.2937, 1.5008]
  human:
    start: [-5.2928, -1.3255]
    goal: [6.3372, 1.4455]
    delay: 3.69
    speed: 1.025
  conflict: false
- id: val-06
  robot:
    start: [-1.221, -5.4822]
    goal: [5.9517, -1.4536]
  human:
    start: [5.4523, -0.4699]
    goal: [0.8446, -5.8184]
    delay: 0.18
    speed: 1.155
  conflict: true
- id: val-07
  robot:
    start: [-6.0732, -1.0911]
    goal: [5.8118, 1.519]
  human:
    start: [6.1164, 0.7708]
    goal: [-6.2246, 0.7283]
    delay: 0.06
    speed: 1.17
  conflict: true
- id: val-08
  robot:
    start: [-6.3282, -1.0345]
    goal: [5.9842, 1.5865]
  human:
    start: [6.328, -0.551]
    goal: [-5.4153, 0.5314]
    delay: 3.5
    speed: 1.113
  conflict: false
- id: val-09
  robot:
    start: [5.8238, 1.8564]
    goal: [-0.0216, -5.793]
  human:
    start: [-0.4257, -5.7184]
    goal: [5.295, 0.2641]
    delay: 0.11
    speed: 1.154
  conflict: true
- id: val-10
  robot:
    start: [-6.3096, -0.7826]
    goal: [-0.8984, -5.0958]
  human:
    start: [-1.1675, -4.889]
    goal: [-5.4553, -1.8883]
    delay: 0.87
    speed: 1.148
  conflict: true
