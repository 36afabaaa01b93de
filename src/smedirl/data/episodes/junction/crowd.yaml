format: smedirl-episodes
version: 2
scene: junction
episodes:
- id: crowd-01
  robot:
    start: [-5.6491, 1.743]
    goal: [-1.1737, -5.4548]
  humans:
  - start: [0.5057, -5.0161]
    goal: [-6.2074, -1.0821]
    delay: 0.58
    speed: 1.198
  - start: [-0.3857, -5.8345]
    goal: [-6.3308, 0.6927]
    delay: 0.12
    speed: 1.12
  - start: [-0.6748, -4.8284]
    goal: [-5.9726, 1.6808]
    delay: 1.27
    speed: 1.002
  conflict: true
- id: crowd-02
  robot:
    start: [-5.902, 0.1252]
    goal: [-1.2278, -5.0521]
  humans:
  - start: [-0.4467, -4.8288]
    goal: [-6.3654, 0.8818]
    delay: 0.64
    speed: 1.141
  - start: [0.0902, -5.3058]
    goal: [-5.9035, -0.8382]
    delay: 1.44
    speed: 1.026
  - start: [-1.6281, -5.3062]
    goal: [-6.3606, -1.8993]
    delay: 1.06
    speed: 1.038
  conflict: true
- id: crowd-03
  robot:
    start: [6.2843, -0.7669]
    goal: [0.914, -5.5001]
  humans:
  - start: [0.1396, -4.7146]
    goal: [6.055, -0.1655]
    delay: 0.93
    speed: 1.141
  - start: [1.051, -5.4462]
    goal: [5.3828, 1.5123]
    delay: 1.6
    speed: 1.068
  - start: [-1.1489, -5.2836]
    goal: [5.9625, -1.3344]
    delay: 1.69
    speed: 0.964
  - start: [-1.7861, -4.8376]
    goal: [6.3147, 0.8397]
    delay: 0.94
    speed: 1.105
  conflict: true
- id: crowd-04
  robot:
    start: [6.2377, 1.6671]
    goal: [0.4814, -5.3817]
  humans:
  - start: [0.9436, -5.4107]
    goal: [5.5972, -1.0799]
    delay: 0.56
    speed: 1.15
  - start: [-0.3154, -5.5486]
    goal: [5.6647, 1.0162]
    delay: 2.23
    speed: 0.931
  - start: [1.7556, -5.1941]
    goal: [5.4268, 0.0025]
    delay: 0.19
    speed: 0.986
  conflict: true
- id: crowd-05
  robot:
    start: [-6.319, 1.6301]
    goal: [-0.8637, -5.2979]
  humans:
  - start: [-0.3587, -4.8611]
    goal: [-5.6035, 1.8867]
    delay: 1.01
    speed: 1.164
  - start: [-0.8133, -5.5472]
    goal: [-6.1877, 0.4798]
    delay: 1.53
    speed: 0.949
  - start: [0.2955, -5.1509]
    goal: [-6.3915, -1.4414]
    delay: 2.4
    speed: 1.05
  - start: [1.162, -5.556]
    goal: [-5.3151, -1.6424]
    delay: 1.09
    speed: 1.081
  conflict: true
- id: crowd-06
  robot:
    start: [5.3195, 0.526]
    goal: [-5.5065, -0.1977]
  humans:
  - start: [-5.2614, 1.6503]
    goal: [5.3484, -1.7561]
    delay: 2.94
    speed: 1.074
  - start: [-5.6989, 0.6866]
    goal: [5.5853, 0.556]
    delay: 1.41
    speed: 1.172
  - start: [-6.2368, 0.9954]
    goal: [5.8875, -0.6992]
    delay: 1.17
    speed: 0.938
  - start: [-5.2604, -1.2667]
    goal: [5.7581, 1.5794]
    delay: 2.37
    speed: 1.102
  conflict: false
- id: crowd-07
  robot:
    start: [-6.1412, -1.6694]
    goal: [6.0636, 1.109]
  humans:
  - start: [5.5455, 1.1915]
    goal: [-6.2951, -1.3614]
    delay: 5.49
    speed: 1.09
  - start: [5.2207, 1.7984]
    goal: [-5.6266, 1.0567]
    delay: 0.18
    speed: 0.904
  - start: [6.2077, -0.5795]
    goal: [-5.2436, -0.212]
    delay: 2.81
    speed: 0.981
  - start: [5.3296, -1.0709]
    goal: [-6.3075, -0.0397]
    delay: 1.07
    speed: 1.031
  conflict: false
- id: crowd-08
  robot:
    start: [6.2576, 1.2143]
    goal: [0.7609, -5.0953]
  humans:
  - start: [1.254, -4.7338]
    goal: [5.4042, -0.7774]
    delay: 0.21
    speed: 1.042
  - start: [1.0253, -5.4122]
    goal: [6.3748, -1.1383]
    delay: 2.04
    speed: 0.97
  - start: [0.045, -5.6799]
    goal: [6.2685, 1.6241]
    delay: 1.52
    speed: 1.151
  conflict: true
