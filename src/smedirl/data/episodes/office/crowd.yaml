format: smedirl-episodes
version: 2
scene: office
episodes:
- id: crowd-01
  robot:
    start: [12.5434, 2.0595]
    goal: [7.9428, 13.5435]
  humans:
  - start: [9.6953, 14.0151]
    goal: [14.2037, 1.8463]
    delay: 0.1
    speed: 1.183
  - start: [8.6237, 14.2471]
    goal: [10.9328, 0.8402]
    delay: 0.61
    speed: 0.911
  - start: [10.7364, 11.75]
    goal: [13.0822, 1.9596]
    delay: 1.3
    speed: 0.99
  conflict: true
- id: crowd-02
  robot:
    start: [16.7283, 13.7737]
    goal: [11.7849, 1.3857]
  humans:
  - start: [11.0631, 0.9006]
    goal: [15.6086, 14.2945]
    delay: 2.45
    speed: 1.046
  - start: [13.9524, 2.855]
    goal: [18.9681, 13.9691]
    delay: 2.82
    speed: 1.097
  - start: [13.4327, 2.3454]
    goal: [15.8186, 12.1887]
    delay: 2.52
    speed: 1.105
  conflict: true
- id: crowd-03
  robot:
    start: [4.8957, 11.9274]
    goal: [12.2983, 2.3561]
  humans:
  - start: [12.7666, 1.1689]
    goal: [3.0796, 11.7309]
    delay: 5.41
    speed: 0.96
  - start: [13.1165, 1.9387]
    goal: [5.3809, 14.1689]
    delay: 0.18
    speed: 1.051
  - start: [10.7219, 2.333]
    goal: [3.6892, 13.3685]
    delay: 2.34
    speed: 1.006
  conflict: true
- id: crowd-04
  robot:
    start: [3.1231, 13.371]
    goal: [17.4479, 13.1737]
  humans:
  - start: [17.4695, 14.2032]
    goal: [2.5388, 12.5648]
    delay: 9.13
    speed: 1.186
  - start: [13.606, 13.0722]
    goal: [3.0824, 13.5013]
    delay: 1.63
    speed: 0.914
  - start: [16.1106, 13.291]
    goal: [6.0187, 13.0445]
    delay: 2.27
    speed: 1.175
  - start: [18.5102, 12.7529]
    goal: [4.7168, 13.9432]
    delay: 1.5
    speed: 0.917
  conflict: true
- id: crowd-05
  robot:
    start: [12.2637, 12.573]
    goal: [9.1375, 1.0416]
  humans:
  - start: [9.1797, 2.5168]
    goal: [12.1492, 11.9484]
    delay: 2.08
    speed: 0.949
  - start: [8.1706, 1.4309]
    goal: [8.7253, 12.4311]
    delay: 2.46
    speed: 0.902
  conflict: true
- id: crowd-06
  robot:
    start: [7.6899, 12.6922]
    goal: [2.0293, 13.1677]
  humans:
  - start: [5.665, 12.3495]
    goal: [11.2955, 12.8986]
    delay: 8.84
    speed: 1.033
  - start: [0.9424, 13.5049]
    goal: [11.1005, 13.8938]
    delay: 1.52
    speed: 0.992
  - start: [4.0784, 13.5715]
    goal: [12.2713, 13.3936]
    delay: 1.88
    speed: 1.148
  conflict: false
- id: crowd-07
  robot:
    start: [14.2375, 2.0478]
    goal: [16.417, 13.307]
  humans:
  - start: [16.4321, 13.8979]
    goal: [11.4911, 0.8099]
    delay: 7.76
    speed: 1.168
  - start: [13.8242, 12.1738]
    goal: [13.7616, 2.1885]
    delay: 0.28
    speed: 1.121
  - start: [17.2026, 13.5493]
    goal: [13.6806, 0.8104]
    delay: 1.92
    speed: 0.923
  - start: [15.7176, 13.3887]
    goal: [11.0988, 1.9294]
    delay: 2.21
    speed: 0.95
  conflict: false
- id: crowd-08
  robot:
    start: [17.0842, 12.1177]
    goal: [13.7707, 2.3309]
  humans:
  - start: [14.2025, 3.0785]
    goal: [16.1091, 13.401]
    delay: 2.34
    speed: 0.908
  - start: [10.9402, 1.5094]
    goal: [17.3247, 12.6298]
    delay: 1.79
    speed: 0.991
  - start: [13.4929, 1.6109]
    goal: [13.7241, 13.7343]
    delay: 2.79
    speed: 1.025
  conflict: true
