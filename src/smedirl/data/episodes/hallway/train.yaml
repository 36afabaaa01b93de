format: smedirl-episodes
version: 1
scene: hallway
episodes:
- id: train-01
  robot:
    start: [6.296, 0.8413]
    goal: [-5.8607, -0.0943]
  human:
    start: [-5.2684, -0.2381]
    goal: [6.1092, -1.0724]
    delay: 0.25
    speed: 1.124
  conflict: true
- id: train-02
  robot:
    start: [-6.1146, -2.08]
    goal: [6.3533, -1.3814]
  human:
    start: [5.4169, -0.0235]
    goal: [-6.1428, 1.7563]
    delay: 0.37
    speed: 0.996
  conflict: true
- id: train-03
  robot:
    start: [6.3365, -2.2602]
    goal: [-5.3599, 0.9067]
  human:
    start: [-5.2251, 0.944]
    goal: [5.9954, 0.0928]
    delay: 0.36
    speed: 1.0
  conflict: true
- id: train-04
  robot:
    start: [-5.5453, -2.3766]
    goal: [5.4529, -1.4088]
  human:
    start: [5.261, 1.7795]
    goal: [-5.5623, 0.0042]
    delay: 0.02
    speed: 1.079
  conflict: true
- id: train-05
  robot:
    start: [5.9841, 1.2194]
    goal: [-5.8742, 1.5831]
  human:
    start: [-5.773, -0.8776]
    goal: [5.2137, -1.3553]
    delay: 4.31
    speed: 0.975
  conflict: false
- id: train-06
  robot:
    start: [5.7816, -2.2637]
    goal: [-5.7609, 0.8659]
  human:
    start: [-5.2409, 0.3924]
    goal: [6.1673, -0.8596]
    delay: 0.76
    speed: 1.093
  conflict: true
- id: train-07
  robot:
    start: [-6.3494, 1.4148]
    goal: [5.519, -1.989]
  human:
    start: [5.6018, 0.7074]
    goal: [-5.5412, -0.4967]
    delay: 0.38
    speed: 1.149
  conflict: true
