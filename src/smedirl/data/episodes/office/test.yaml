format: smedirl-episodes
version: 1
scene: office
episodes:
- id: test-01
  robot:
    start: [8.3155, 2.7416]
    goal: [19.0035, 13.8149]
  human:
    start: [16.8567, 11.5681]
    goal: [8.9996, 2.1492]
    delay: 7.21
    speed: 1.124
  conflict: true
- id: test-02
  robot:
    start: [2.5729, 12.1053]
    goal: [2.7366, 2.9633]
  human:
    start: [3.5796, 1.7094]
    goal: [1.0487, 13.7988]
    delay: 3.97
    speed: 0.921
  conflict: false
- id: test-03
  robot:
    start: [14.9527, 12.4107]
    goal: [14.1181, 2.969]
  human:
    start: [11.3096, 1.2816]
    goal: [16.1663, 11.775]
    delay: 2.07
    speed: 1.021
  conflict: true
- id: test-04
  robot:
    start: [11.4639, 1.7186]
    goal: [5.3429, 13.33]
  human:
    start: [3.6166, 13.7887]
    goal: [13.3237, 2.2932]
    delay: 6.38
    speed: 1.115
  conflict: true
- id: test-05
  robot:
    start: [18.834, 12.2309]
    goal: [6.5334, 2.3416]
  human:
    start: [7.9007, 2.588]
    goal: [13.9332, 12.3942]
    delay: 8.03
    speed: 1.144
  conflict: true
- id: test-06
  robot:
    start: [12.2161, 1.2594]
    goal: [3.82, 1.6905]
  human:
    start: [4.2891, 2.33]
    goal: [12.4765, 0.9767]
    delay: 12.19
    speed: 0.939
  conflict: false
- id: test-07
  robot:
    start: [17.4732, 12.1848]
    goal: [13.6592, 0.7434]
  human:
    start: [11.9758, 1.5203]
    goal: [14.6417, 13.2233]
    delay: 2.91
    speed: 1.2
  conflict: true
- id: test-08
  robot:
    start: [17.3683, 12.0761]
    goal: [12.2806, 2.3307]
  human:
    start: [12.1837, 1.9432]
    goal: [16.7333, 13.4693]
    delay: 7.87
    speed: 1.194
  conflict: false
- id: test-09
  robot:
    start: [2.8814, 3.0489]
    goal: [7.2649, 2.0723]
  human:
    start: [8.5502, 2.2019]
    goal: [2.3477, 0.8874]
    delay: 2.46
    speed: 1.113
  conflict: true
- id: test-10
  robot:
    start: [13.8377, 0.7551]
    goal: [16.8048, 11.7338]
  human:
    start: [17.4492, 11.6113]
    goal: [12.8066, 2.0172]
    delay: 4.19
    speed: 1.006
  conflict: true
- id: test-11
  robot:
    start: [13.603, 14.1873]
    goal: [11.2033, 2.2773]
  human:
    start: [13.3355, 1.9756]
    goal: [18.2464, 13.1514]
    delay: 5.36
    speed: 1.183
  conflict: true
- id: test-12
  robot:
    start: [8.5784, 2.7697]
    goal: [8.2044, 13.9117]
  human:
    start: [12.2847, 12.0708]
    goal: [8.4677, 1.1107]
    delay: 1.6
    speed: 1.122
  conflict: true
- id: test-13
  robot:
    start: [3.1213, 11.8904]
    goal: [9.381, 1.0592]
  human:
    start: [6.2075, 3.2498]
    goal: [5.9026, 12.2937]
    delay: 2.79
    speed: 0.965
  conflict: true
