format: smedirl-episodes
version: 2
scene: doorway
episodes:
- id: crowd-01
  robot:
    start: [-1.8876, -0.3513]
    goal: [2.3033, 0.6972]
  humans:
  - start: [1.4629, 0.3057]
    goal: [-1.7198, 0.6662]
    delay: 0.26
    speed: 1.155
  - start: [2.1578, -0.2003]
    goal: [-2.495, 1.5437]
    delay: 0.83
    speed: 1.112
  - start: [2.5901, -0.6809]
    goal: [-1.7463, -0.3985]
    delay: 1.6
    speed: 1.184
  conflict: true
- id: crowd-02
  robot:
    start: [-2.7098, -0.3416]
    goal: [2.0823, 0.4527]
  humans:
  - start: [2.2996, -0.6942]
    goal: [-2.3546, -0.4061]
    delay: 0.15
    speed: 0.967
  - start: [2.2851, 0.3647]
    goal: [-1.6182, 0.794]
    delay: 1.37
    speed: 1.046
  conflict: true
- id: crowd-03
  robot:
    start: [-2.6452, 0.6484]
    goal: [2.5466, 0.1553]
  humans:
  - start: [1.78, 0.4852]
    goal: [-2.5876, 1.4633]
    delay: 0.63
    speed: 1.022
  - start: [1.9361, -0.5644]
    goal: [-2.0756, -0.5439]
    delay: 1.88
    speed: 1.038
  - start: [2.4424, 0.0221]
    goal: [-1.6359, 1.0549]
    delay: 1.05
    speed: 1.196
  - start: [2.7568, 0.6894]
    goal: [-2.6607, 0.3324]
    delay: 2.55
    speed: 0.919
  conflict: true
- id: crowd-04
  robot:
    start: [-1.555, -0.3579]
    goal: [1.9244, -0.189]
  humans:
  - start: [1.8249, -0.0945]
    goal: [-1.9345, 0.2679]
    delay: 0.03
    speed: 1.037
  - start: [2.461, 0.1399]
    goal: [-2.4334, -0.6656]
    delay: 1.06
    speed: 1.086
  - start: [2.154, -0.6777]
    goal: [-2.6613, 1.2817]
    delay: 2.1
    speed: 1.178
  conflict: true
- id: crowd-05
  robot:
    start: [-2.7901, 0.6372]
    goal: [2.3387, 0.5521]
  humans:
  - start: [2.0541, -0.4903]
    goal: [-2.4612, 0.2445]
    delay: 0.32
    speed: 0.994
  - start: [2.0791, 0.2967]
    goal: [-2.6169, 1.5885]
    delay: 2.1
    speed: 1.141
  conflict: true
- id: crowd-06
  robot:
    start: [-2.7381, 0.0597]
    goal: [2.7949, 0.7323]
  humans:
  - start: [1.4823, 0.2115]
    goal: [-1.6554, 0.2329]
    delay: 5.46
    speed: 0.963
  - start: [2.1942, -0.6249]
    goal: [-1.7403, 1.2889]
    delay: 0.68
    speed: 1.126
  - start: [2.5806, 0.6616]
    goal: [-2.6008, -0.4874]
    delay: 0.77
    speed: 1.172
  - start: [1.4105, -0.6209]
    goal: [-2.757, 1.152]
    delay: 1.09
    speed: 1.071
  conflict: false
- id: crowd-07
  robot:
    start: [-2.6991, 0.205]
    goal: [1.791, -0.8144]
  humans:
  - start: [2.5535, -0.459]
    goal: [-2.6761, 1.1635]
    delay: 3.64
    speed: 0.911
  - start: [1.5576, -0.0686]
    goal: [-2.3662, -0.5211]
    delay: 0.64
    speed: 1.181
  - start: [2.2508, 0.2819]
    goal: [-1.6298, 0.7675]
    delay: 1.41
    speed: 1.134
  conflict: false
- id: crowd-08
  robot:
    start: [-2.7055, -0.5912]
    goal: [1.6782, 0.0099]
  humans:
  - start: [1.4115, 0.1289]
    goal: [-1.6551, -0.3322]
    delay: 1.26
    speed: 1.128
  - start: [2.1885, -0.5067]
    goal: [-1.6743, 1.353]
    delay: 2.08
    speed: 0.938
  conflict: true
