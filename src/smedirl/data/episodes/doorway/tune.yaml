# A val-like tuning suite, four times val's size, for choices that val's 10 episodes cannot tell apart
# (README, Manners). Never test. Drawn by: smedirl episodes --count 40 --conflicts 32 --seed 606
# --prefix tune --exclude train --exclude val --exclude test --out tune.yaml
format: smedirl-episodes
version: 2
scene: doorway
episodes:
- id: tune-01
  robot:
    start: [-1.9986, 0.4257]
    goal: [1.8774, -0.0404]
  humans:
  - start: [1.6473, -0.309]
    goal: [-2.2718, -0.281]
    delay: 0.14
    speed: 1.093
  conflict: true
- id: tune-02
  robot:
    start: [2.2606, 0.6313]
    goal: [-2.7472, 1.2846]
  humans:
  - start: [-1.4019, 0.1932]
    goal: [1.8673, -0.4898]
    delay: 0.46
    speed: 1.089
  conflict: true
- id: tune-03
  robot:
    start: [-1.6046, 0.3685]
    goal: [2.62, -0.9953]
  humans:
  - start: [1.4962, 0.4913]
    goal: [-2.2546, 1.2036]
    delay: 0.27
    speed: 1.109
  conflict: true
- id: tune-04
  robot:
    start: [2.4562, -0.0015]
    goal: [-1.8081, 0.0814]
  humans:
  - start: [-2.3883, 0.3724]
    goal: [2.1201, 0.0571]
    delay: 5.54
    speed: 1.198
  conflict: false
- id: tune-05
  robot:
    start: [-2.7866, -0.6854]
    goal: [2.4769, -0.0084]
  humans:
  - start: [1.6829, 0.0307]
    goal: [-2.3287, 0.6027]
    delay: 0.87
    speed: 0.952
  conflict: true
- id: tune-06
  robot:
    start: [-2.7653, 0.1581]
    goal: [2.6878, 0.5882]
  humans:
  - start: [2.0216, -0.4648]
    goal: [-2.1696, 1.5346]
    delay: 0.11
    speed: 1.084
  conflict: true
- id: tune-07
  robot:
    start: [-2.7018, 0.5279]
    goal: [2.7394, -0.9194]
  humans:
  - start: [1.6926, -0.0018]
    goal: [-2.0668, 0.0129]
    delay: 0.62
    speed: 0.946
  conflict: true
- id: tune-08
  robot:
    start: [-2.2166, -0.5844]
    goal: [2.3414, 0.7501]
  humans:
  - start: [2.2427, -0.0463]
    goal: [-1.9694, 0.9801]
    delay: 0.28
    speed: 1.038
  conflict: true
- id: tune-09
  robot:
    start: [2.2605, -0.5207]
    goal: [-1.7339, 0.5151]
  humans:
  - start: [-1.7203, -0.3677]
    goal: [2.6135, 0.6844]
    delay: 0.16
    speed: 1.091
  conflict: true
- id: tune-10
  robot:
    start: [2.4946, 0.2565]
    goal: [-2.1364, 0.9034]
  humans:
  - start: [-1.7198, 0.0497]
    goal: [1.9843, 0.1186]
    delay: 0.7
    speed: 1.088
  conflict: true
- id: tune-11
  robot:
    start: [-2.05, 0.2605]
    goal: [1.7674, -0.274]
  humans:
  - start: [1.9649, 0.261]
    goal: [-2.0184, -0.2928]
    delay: 0.11
    speed: 1.114
  conflict: true
- id: tune-12
  robot:
    start: [-2.6348, 0.4197]
    goal: [1.7617, -1.1885]
  humans:
  - start: [1.9525, 0.3862]
    goal: [-2.2158, 0.1292]
    delay: 0.39
    speed: 1.055
  conflict: true
- id: tune-13
  robot:
    start: [-2.1475, 0.1603]
    goal: [2.6964, 0.1421]
  humans:
  - start: [1.9649, 0.0789]
    goal: [-2.4642, 0.6369]
    delay: 0.23
    speed: 1.113
  conflict: true
- id: tune-14
  robot:
    start: [2.3669, -0.4055]
    goal: [-2.3081, 0.5732]
  humans:
  - start: [-2.4224, -0.6019]
    goal: [1.8238, -1.1316]
    delay: 3.23
    speed: 0.915
  conflict: false
- id: tune-15
  robot:
    start: [2.7748, -0.244]
    goal: [-1.9413, 0.3845]
  humans:
  - start: [-1.6075, -0.3682]
    goal: [2.0531, -0.5563]
    delay: 0.24
    speed: 0.918
  conflict: true
- id: tune-16
  robot:
    start: [-1.4516, -0.4138]
    goal: [1.7482, -0.8567]
  humans:
  - start: [2.6062, -0.3475]
    goal: [-1.8, 1.0238]
    delay: 3.09
    speed: 1.0
  conflict: false
- id: tune-17
  robot:
    start: [-1.7721, 0.578]
    goal: [2.0102, -0.1572]
  humans:
  - start: [1.6032, -0.2964]
    goal: [-2.6727, 0.5094]
    delay: 0.17
    speed: 1.116
  conflict: true
- id: tune-18
  robot:
    start: [-2.7703, -0.6171]
    goal: [1.7703, -0.8777]
  humans:
  - start: [1.5611, 0.6613]
    goal: [-1.6249, -0.0204]
    delay: 0.75
    speed: 0.968
  conflict: true
- id: tune-19
  robot:
    start: [-2.5279, 0.2376]
    goal: [2.119, 0.7344]
  humans:
  - start: [1.5988, 0.357]
    goal: [-2.0469, -0.1274]
    delay: 1.1
    speed: 1.151
  conflict: true
- id: tune-20
  robot:
    start: [-1.9974, 0.6967]
    goal: [1.7274, 0.077]
  humans:
  - start: [1.4844, -0.2324]
    goal: [-2.7361, 0.8879]
    delay: 0.55
    speed: 1.095
  conflict: true
- id: tune-21
  robot:
    start: [2.5745, 0.5712]
    goal: [-1.7385, 1.2811]
  humans:
  - start: [-2.2028, -0.5118]
    goal: [2.7855, 0.2464]
    delay: 3.95
    speed: 1.094
  conflict: false
- id: tune-22
  robot:
    start: [-2.3253, 0.0651]
    goal: [2.5202, 0.899]
  humans:
  - start: [1.5774, 0.6532]
    goal: [-1.8843, 0.7729]
    delay: 0.12
    speed: 1.009
  conflict: true
- id: tune-23
  robot:
    start: [-2.1527, -0.6415]
    goal: [1.7566, 0.6746]
  humans:
  - start: [1.8531, 0.1863]
    goal: [-1.6507, 1.4565]
    delay: 0.35
    speed: 1.07
  conflict: true
- id: tune-24
  robot:
    start: [-1.6342, -0.1057]
    goal: [2.3433, 0.2473]
  humans:
  - start: [2.2926, 0.1667]
    goal: [-2.7609, 1.4999]
    delay: 3.9
    speed: 0.91
  conflict: false
- id: tune-25
  robot:
    start: [2.7867, 0.4148]
    goal: [-2.2074, 0.9187]
  humans:
  - start: [-1.8213, 0.2287]
    goal: [1.7685, -0.5952]
    delay: 0.13
    speed: 1.053
  conflict: true
- id: tune-26
  robot:
    start: [2.1768, -0.5967]
    goal: [-2.706, 0.4315]
  humans:
  - start: [-2.0335, -0.0706]
    goal: [2.2728, -0.1272]
    delay: 5.52
    speed: 1.083
  conflict: false
- id: tune-27
  robot:
    start: [2.5222, 0.4922]
    goal: [-1.9676, 1.1443]
  humans:
  - start: [-1.7614, -0.3518]
    goal: [2.7886, -0.6413]
    delay: 0.76
    speed: 1.163
  conflict: true
- id: tune-28
  robot:
    start: [2.6491, 0.2557]
    goal: [-2.3614, 0.5431]
  humans:
  - start: [-2.1074, 0.3683]
    goal: [1.6575, 0.8758]
    delay: 0.11
    speed: 1.028
  conflict: true
- id: tune-29
  robot:
    start: [2.7953, -0.1568]
    goal: [-1.8844, 1.4381]
  humans:
  - start: [-2.2987, 0.3664]
    goal: [2.044, -0.601]
    delay: 0.03
    speed: 1.186
  conflict: true
- id: tune-30
  robot:
    start: [2.2511, -0.6287]
    goal: [-2.1133, 0.9851]
  humans:
  - start: [-1.703, -0.5578]
    goal: [1.6422, -0.6732]
    delay: 0.42
    speed: 1.152
  conflict: true
- id: tune-31
  robot:
    start: [-2.5855, -0.6586]
    goal: [2.6358, -0.6668]
  humans:
  - start: [1.9353, 0.3341]
    goal: [-2.4205, -0.2988]
    delay: 0.53
    speed: 1.177
  conflict: true
- id: tune-32
  robot:
    start: [2.6258, -0.5616]
    goal: [-1.9337, 1.0948]
  humans:
  - start: [-1.8267, -0.4789]
    goal: [2.4458, 0.8324]
    delay: 0.3
    speed: 1.169
  conflict: true
- id: tune-33
  robot:
    start: [2.6851, 0.6464]
    goal: [-2.499, 0.8924]
  humans:
  - start: [-1.5528, 0.6332]
    goal: [1.8795, -1.0396]
    delay: 0.37
    speed: 1.005
  conflict: true
- id: tune-34
  robot:
    start: [-2.5206, 0.6318]
    goal: [1.8146, 0.3898]
  humans:
  - start: [1.5932, 0.231]
    goal: [-2.0408, 1.362]
    delay: 0.54
    speed: 0.95
  conflict: true
- id: tune-35
  robot:
    start: [-2.2486, 0.0841]
    goal: [2.4387, -0.5878]
  humans:
  - start: [1.6741, -0.469]
    goal: [-2.6895, -0.5816]
    delay: 0.32
    speed: 1.081
  conflict: true
- id: tune-36
  robot:
    start: [2.4629, 0.4004]
    goal: [-2.1951, 0.589]
  humans:
  - start: [-2.0892, 0.5987]
    goal: [2.2021, 0.6508]
    delay: 0.09
    speed: 1.104
  conflict: true
- id: tune-37
  robot:
    start: [2.5122, 0.5254]
    goal: [-2.4615, 1.317]
  humans:
  - start: [-1.521, -0.1275]
    goal: [2.0905, -0.8173]
    delay: 0.99
    speed: 1.15
  conflict: true
- id: tune-38
  robot:
    start: [2.0307, -0.6568]
    goal: [-2.3042, 0.4211]
  humans:
  - start: [-1.5499, -0.6621]
    goal: [1.7563, -0.632]
    delay: 0.15
    speed: 1.049
  conflict: true
- id: tune-39
  robot:
    start: [1.8869, 0.4451]
    goal: [-2.2976, -0.4203]
  humans:
  - start: [-2.5734, 0.2587]
    goal: [2.5867, 0.6032]
    delay: 3.22
    speed: 1.068
  conflict: false
- id: tune-40
  robot:
    start: [-2.1695, -0.328]
    goal: [1.7321, 0.5067]
  humans:
  - start: [2.3622, 0.3125]
    goal: [-2.0625, 1.1544]
    delay: 4.5
    speed: 0.936
  conflict: false
