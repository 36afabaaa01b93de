format: smedirl-episodes
version: 1
scene: office
episodes:
- id: val-01
  robot:
    start: [3.6041, 14.0314]
    goal: [8.4557, 11.8753]
  human:
    start: [9.9678, 11.5101]
    goal: [3.6872, 13.969]
    delay: 6.34
    speed: 1.049
  conflict: true
- id: val-02
  robot:
    start: [8.4941, 1.8539]
    goal: [6.3844, 12.9387]
  human:
    start: [2.6158, 12.6498]
    goal: [6.0881, 2.7709]
    delay: 2.98
    speed: 1.137
  conflict: true
- id: val-03
  robot:
    start: [8.4206, 12.08]
    goal: [6.1148, 14.0927]
  human:
    start: [3.869, 12.21]
    goal: [11.6927, 13.5587]
    delay: 5.15
    speed: 1.092
  conflict: true
- id: val-04
  robot:
    start: [6.2066, 12.035]
    goal: [3.6724, 3.0761]
  human:
    start: [1.4664, 3.2055]
    goal: [5.5381, 13.6737]
    delay: 2.35
    speed: 1.006
  conflict: true
- id: val-05
  robot:
    start: [5.4006, 14.0402]
    goal: [3.6095, 2.6521]
  human:
    start: [1.2879, 0.967]
    goal: [4.5367, 14.0072]
    delay: 4.93
    speed: 0.969
  conflict: false
- id: val-06
  robot:
    start: [13.6068, 1.2348]
    goal: [11.6321, 11.9427]
  human:
    start: [12.2783, 13.7914]
    goal: [10.8421, 2.913]
    delay: 0.94
    speed: 1.12
  conflict: true
- id: val-07
  robot:
    start: [2.5369, 12.1374]
    goal: [12.416, 1.5521]
  human:
    start: [13.4888, 1.944]
    goal: [3.9145, 13.7477]
    delay: 6.41
    speed: 0.987
  conflict: true
- id: val-08
  robot:
    start: [4.0289, 0.8987]
    goal: [2.3572, 13.4392]
  human:
    start: [2.7523, 13.1381]
    goal: [1.3993, 1.032]
    delay: 6.22
    speed: 1.083
  conflict: false
- id: val-09
  robot:
    start: [18.3915, 12.0741]
    goal: [9.2494, 11.5363]
  human:
    start: [8.1683, 12.1098]
    goal: [17.174, 13.7082]
    delay: 4.26
    speed: 1.046
  conflict: true
- id: val-10
  robot:
    start: [13.2697, 1.3542]
    goal: [2.052, 1.3132]
  human:
    start: [2.9518, 2.8434]
    goal: [12.2929, 1.8917]
    delay: 8.78
    speed: 1.079
  conflict: true
