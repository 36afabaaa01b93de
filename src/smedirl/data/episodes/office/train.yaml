format: smedirl-episodes
version: 1
scene: office
episodes:
- id: train-01
  robot:
    start: [18.9108, 2.1628]
    goal: [17.3162, 12.4717]
  human:
    start: [16.4932, 12.5386]
    goal: [17.0441, 1.6044]
    delay: 0.13
    speed: 0.917
  conflict: true
- id: train-02
  robot:
    start: [3.8116, 2.7863]
    goal: [14.2854, 2.8427]
  human:
    start: [11.5313, 2.1472]
    goal: [3.1691, 1.9]
    delay: 7.42
    speed: 1.187
  conflict: true
- id: train-03
  robot:
    start: [11.4703, 0.9375]
    goal: [4.685, 12.0017]
  human:
    start: [3.9398, 13.1873]
    goal: [10.9469, 1.2504]
    delay: 7.71
    speed: 1.19
  conflict: true
- id: train-04
  robot:
    start: [10.7326, 2.3437]
    goal: [11.9567, 11.9362]
  human:
    start: [10.8412, 11.5708]
    goal: [14.3252, 0.8208]
    delay: 1.8
    speed: 0.918
  conflict: true
- id: train-05
  robot:
    start: [17.8575, 12.5042]
    goal: [4.37, 1.279]
  human:
    start: [3.9204, 1.9163]
    goal: [18.8749, 13.8866]
    delay: 15.41
    speed: 1.053
  conflict: false
- id: train-06
  robot:
    start: [10.6862, 3.0192]
    goal: [3.433, 13.1612]
  human:
    start: [2.3473, 13.8195]
    goal: [14.0991, 3.1952]
    delay: 4.68
    speed: 1.075
  conflict: true
- id: train-07
  robot:
    start: [11.1429, 2.5722]
    goal: [1.07, 1.5327]
  human:
    start: [3.7997, 2.8006]
    goal: [14.1681, 1.5842]
    delay: 7.0
    speed: 0.97
  conflict: true
