format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: val-01
  robot:
    start: [2.699, 0.2215]
    goal: [-2.4393, -0.0162]
  human:
    start: [-1.5679, 0.282]
    goal: [1.6353, 0.1738]
    delay: 0.53
    speed: 0.985
  conflict: true
- id: val-02
  robot:
    start: [-1.4604, -0.6986]
    goal: [1.7071, -1.4876]
  human:
    start: [1.4276, 0.0047]
    goal: [-1.716, 0.0773]
    delay: 0.04
    speed: 1.09
  conflict: true
- id: val-03
  robot:
    start: [2.7127, -0.2756]
    goal: [-2.1599, 0.466]
  human:
    start: [-1.969, -0.5167]
    goal: [2.1635, -0.5662]
    delay: 0.16
    speed: 1.079
  conflict: true
- id: val-04
  robot:
    start: [-2.3157, 0.1021]
    goal: [2.6845, -0.804]
  human:
    start: [2.1774, 0.3297]
    goal: [-2.2399, -0.153]
    delay: 0.05
    speed: 1.169
  conflict: true
- id: val-05
  robot:
    start: [-2.5078, -0.4064]
    goal: [2.608, -1.094]
  human:
    start: [1.4892, 0.515]
    goal: [-2.7696, 1.0187]
    delay: 5.34
    speed: 1.12
  conflict: false
- id: val-06
  robot:
    start: [-2.4474, 0.0187]
    goal: [2.3387, 0.4068]
  human:
    start: [1.5908, -0.5289]
    goal: [-1.7348, 1.3126]
    delay: 0.21
    speed: 1.091
  conflict: true
- id: val-07
  robot:
    start: [-2.4389, -0.5748]
    goal: [2.6448, 0.6492]
  human:
    start: [1.559, -0.347]
    goal: [-2.4791, -0.0537]
    delay: 0.59
    speed: 1.018
  conflict: true
- id: val-08
  robot:
    start: [-1.6388, -0.6218]
    goal: [2.0174, 0.8356]
  human:
    start: [2.7869, -0.466]
    goal: [-1.966, 0.3282]
    delay: 3.08
    speed: 1.13
  conflict: false
- id: val-09
  robot:
    start: [2.3056, -0.5364]
    goal: [-1.7699, -0.2306]
  human:
    start: [-1.439, -0.1108]
    goal: [2.3446, 0.388]
    delay: 0.62
    speed: 1.125
  conflict: true
- id: val-10
  robot:
    start: [-1.7912, -0.6502]
    goal: [1.6217, -0.9485]
  human:
    start: [1.4951, 0.1556]
    goal: [-2.5799, 0.9582]
    delay: 0.46
    speed: 1.107
  conflict: true
