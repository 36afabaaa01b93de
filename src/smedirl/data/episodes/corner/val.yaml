format: smedirl-episodes
version: 1
scene: corner
episodes:
- id: val-01
  robot:
    start: [-5.313, -1.0914]
    goal: [1.5576, 4.4426]
  human:
    start: [-0.0558, 4.5089]
    goal: [-5.2409, 0.2395]
    delay: 0.58
    speed: 1.134
  conflict: true
- id: val-02
  robot:
    start: [-4.8663, 1.3744]
    goal: [-0.0309, 4.2051]
  human:
    start: [-0.0198, 4.3476]
    goal: [-5.3504, -1.3175]
    delay: 0.74
    speed: 1.15
  conflict: true
- id: val-03
  robot:
    start: [2.0984, 4.4699]
    goal: [-4.5511, 0.8534]
  human:
    start: [-4.8515, -0.5907]
    goal: [0.3994, 5.0619]
    delay: 0.09
    speed: 1.133
  conflict: true
- id: val-04
  robot:
    start: [-1.6632, 4.8507]
    goal: [-4.5629, 0.9466]
  human:
    start: [-4.7891, -0.4342]
    goal: [0.569, 5.0487]
    delay: 0.24
    speed: 1.195
  conflict: true
- id: val-05
  robot:
    start: [0.3182, 4.656]
    goal: [-5.2669, -1.0718]
  human:
    start: [-4.8848, -1.3442]
    goal: [-0.6413, 4.7037]
    delay: 3.44
    speed: 0.945
  conflict: false
- id: val-06
  robot:
    start: [-4.7274, 1.4309]
    goal: [2.0709, 5.2961]
  human:
    start: [0.0169, 4.5007]
    goal: [-5.0744, 0.1838]
    delay: 0.36
    speed: 1.106
  conflict: true
- id: val-07
  robot:
    start: [-1.0461, 5.165]
    goal: [-4.5683, -1.1271]
  human:
    start: [-4.3499, -0.5858]
    goal: [0.3694, 4.7057]
    delay: 0.4
    speed: 1.124
  conflict: true
- id: val-08
  robot:
    start: [-0.9345, 4.8871]
    goal: [-4.4182, 1.5589]
  human:
    start: [-4.3997, 1.5615]
    goal: [-1.2747, 5.3372]
    delay: 3.53
    speed: 0.955
  conflict: false
- id: val-09
  robot:
    start: [0.8322, 4.7268]
    goal: [-4.6572, -0.2268]
  human:
    start: [-4.3937, 0.5563]
    goal: [-1.195, 4.5754]
    delay: 0.13
    speed: 1.105
  conflict: true
- id: val-10
  robot:
    start: [-5.2184, 1.251]
    goal: [0.681, 4.4313]
  human:
    start: [-0.6866, 4.3439]
    goal: [-4.6353, 0.9452]
    delay: 0.2
    speed: 1.127
  conflict: true
