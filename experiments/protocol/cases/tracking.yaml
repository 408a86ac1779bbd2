# The real-world test protocol's tracking cases (30), in the paper's 5 x 5 m space: every position an episode
# depends on is recorded here (furniture, the robot's start, targets, people, the route). Drawn once by
#   python -m scenes.protocol.generate
# (deterministic: rerunning writes this file again); run them with experiments/protocol/*.yaml.
kind: tracking
room: [5.0, 5.0]
cases:
- id: tracking-000
  kind: tracking
  seed: 377470696
  instruction: stay behind the person in the white shirt and follow them
  start: [-0.813, 1.595, -0.6376]
  obstacles:
  - category: sofa
    color: white
    centre: [2.024, 0.784]
    yaw: 3.1416
    half: [0.406, 0.858, 0.384]
  - category: table
    color: orange
    centre: [-0.775, -0.778]
    yaw: 3.3378
    half: [0.428, 0.642, 0.402]
  - category: bookshelf
    color: black
    centre: [2.261, -1.955]
    yaw: 3.1416
    half: [0.169, 0.433, 0.867]
  - category: tv stand
    color: green
    centre: [-2.215, 0.937]
    half: [0.215, 0.668, 0.501]
  - category: lamp
    color: grey
    centre: [-2.211, -1.552]
    half: [0.219, 0.219, 0.876]
  person:
    start: [0.819, 0.255]
    heading: -0.6874
    shirt: white
    speed: 0.438
  distractors:
  - start: [0.887, -1.437]
    heading: -1.0637
    shirt: black
    speed: 0.409
  - start: [0.947, 1.896]
    heading: 0.0224
    shirt: purple
    speed: 0.412
  walk_points:
  - [0.247, 1.835]
  - [1.353, -0.757]
  - [-1.446, 0.474]
- id: tracking-001
  kind: tracking
  seed: 33744668
  instruction: follow the person wearing the black shirt
  start: [1.029, -1.557, 2.3555]
  obstacles:
  - category: sofa
    color: white
    centre: [1.998, -1.507]
    yaw: 3.1416
    half: [0.432, 0.911, 0.408]
  - category: plant
    color: white
    centre: [-0.231, -1.834]
    yaw: 0.2794
    half: [0.232, 0.232, 0.516]
  - category: lamp
    color: blue
    centre: [-1.449, -1.392]
    yaw: 0.3329
    half: [0.18, 0.18, 0.721]
  - category: bookshelf
    color: purple
    centre: [0.967, 2.264]
    yaw: -1.5708
    half: [0.166, 0.428, 0.856]
  - category: tv stand
    color: black
    centre: [-2.184, -1.273]
    half: [0.246, 0.764, 0.573]
  person:
    start: [-0.787, -0.315]
    heading: 2.5415
    shirt: black
    speed: 0.476
  distractors:
  - start: [1.081, 0.859]
    heading: 1.4102
    shirt: orange
    speed: 0.49
  walk_points:
  - [0.54, 1.089]
  - [0.868, -1.655]
  - [-1.222, -0.592]
- id: tracking-002
  kind: tracking
  seed: 1911836675
  instruction: follow the person wearing the red shirt
  start: [1.215, 1.306, -2.0778]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.34, -1.955]
    yaw: 1.5708
    half: [0.475, 1.002, 0.448]
  - category: bookshelf
    color: orange
    centre: [2.249, -1.763]
    yaw: 3.1416
    half: [0.181, 0.465, 0.929]
  - category: lamp
    color: purple
    centre: [-2.234, 1.701]
    half: [0.196, 0.196, 0.785]
  - category: table
    color: white
    centre: [-0.763, 1.424]
    yaw: 5.0601
    half: [0.386, 0.579, 0.362]
  - category: armchair
    color: orange
    centre: [2.055, 0.701]
    yaw: 3.1416
    half: [0.375, 0.398, 0.398]
  person:
    start: [0.196, -0.204]
    heading: -2.1645
    shirt: red
    speed: 0.486
  distractors:
  - start: [-1.589, -0.656]
    heading: 2.6288
    shirt: brown
    speed: 0.403
  - start: [1.776, -0.719]
    heading: -2.2429
    shirt: black
    speed: 0.413
  walk_points:
  - [0.327, 0.464]
  - [-1.471, -1.586]
  - [-1.846, 0.954]
- id: tracking-003
  kind: tracking
  seed: 1302317049
  instruction: stay behind the person in the purple shirt and follow them
  start: [-1.155, -1.105, 1.0819]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.968, 0.762]
    half: [0.462, 0.976, 0.437]
  - category: table
    color: black
    centre: [0.667, -1.157]
    yaw: -0.1984
    half: [0.425, 0.638, 0.399]
  - category: armchair
    color: brown
    centre: [1.262, 0.054]
    yaw: 3.2017
    half: [0.37, 0.394, 0.394]
  - category: plant
    color: blue
    centre: [2.054, -1.845]
    yaw: 3.1236
    half: [0.208, 0.208, 0.463]
  - category: bookshelf
    color: grey
    centre: [2.252, -0.456]
    yaw: 3.1416
    half: [0.178, 0.459, 0.917]
  - category: tv stand
    color: orange
    centre: [-1.177, 2.189]
    yaw: -1.5708
    half: [0.241, 0.75, 0.563]
  person:
    start: [-0.14, 0.232]
    heading: 0.9217
    shirt: purple
    speed: 0.403
  distractors:
  - start: [0.891, 1.475]
    heading: 2.0523
    shirt: red
    speed: 0.466
  - start: [-0.812, 0.848]
    heading: -0.2971
    shirt: orange
    speed: 0.454
  walk_points:
  - [0.121, 0.366]
  - [-0.885, -1.683]
  - [1.82, 1.802]
- id: tracking-004
  kind: tracking
  seed: 384706463
  instruction: keep following the person in yellow
  start: [-0.211, -1.771, 0.7843]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.405, 1.959]
    yaw: -1.5708
    half: [0.471, 0.994, 0.445]
  - category: table
    color: brown
    centre: [0.122, 1.024]
    yaw: 1.675
    half: [0.415, 0.622, 0.389]
  - category: lamp
    color: grey
    centre: [-1.023, -0.813]
    yaw: 0.3806
    half: [0.186, 0.186, 0.743]
  - category: plant
    color: purple
    centre: [2.184, -1.061]
    yaw: 3.1416
    half: [0.246, 0.246, 0.546]
  person:
    start: [1.097, -0.648]
    heading: 0.7095
    shirt: yellow
    speed: 0.406
  distractors:
  - start: [-1.924, 0.458]
    heading: -1.7843
    shirt: white
    speed: 0.405
  walk_points:
  - [0.886, -0.093]
  - [-1.409, 0.84]
  - [-1.226, -1.649]
- id: tracking-005
  kind: tracking
  seed: 2123507387
  instruction: stay behind the person in the black shirt and follow them
  start: [-0.787, 1.421, -1.3859]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.401, -1.974]
    yaw: 1.5708
    half: [0.456, 0.962, 0.43]
  - category: tv stand
    color: brown
    centre: [0.037, 2.2]
    yaw: -1.5708
    half: [0.23, 0.716, 0.537]
  - category: armchair
    color: white
    centre: [2.053, 1.289]
    yaw: 3.1416
    half: [0.377, 0.4, 0.4]
  - category: lamp
    color: black
    centre: [0.35, 0.578]
    yaw: -0.0352
    half: [0.184, 0.184, 0.735]
  - category: plant
    color: red
    centre: [-2.217, 0.75]
    half: [0.213, 0.213, 0.474]
  person:
    start: [-0.192, -0.222]
    heading: -1.2233
    shirt: black
    speed: 0.405
  distractors:
  - start: [-1.664, -0.829]
    heading: 0.2156
    shirt: blue
    speed: 0.453
  - start: [1.672, -1.803]
    heading: 1.335
    shirt: white
    speed: 0.491
  walk_points:
  - [-1.12, -0.609]
  - [1.285, 0.315]
  - [-1.606, 1.454]
  - [1.638, -1.886]
- id: tracking-006
  kind: tracking
  seed: 1679592676
  instruction: follow the person in the blue shirt
  start: [-1.335, 1.442, -0.4556]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.005, 0.014]
    half: [0.425, 0.896, 0.401]
  - category: lamp
    color: brown
    centre: [0.873, -2.235]
    yaw: 1.5708
    half: [0.195, 0.195, 0.782]
  - category: table
    color: purple
    centre: [-0.362, -0.009]
    yaw: 1.3468
    half: [0.38, 0.569, 0.356]
  - category: plant
    color: white
    centre: [-0.382, 2.017]
    yaw: 0.061
    half: [0.241, 0.241, 0.535]
  - category: armchair
    color: purple
    centre: [0.922, 2.026]
    yaw: -1.5708
    half: [0.404, 0.429, 0.429]
  - category: tv stand
    color: yellow
    centre: [2.227, 0.89]
    yaw: 3.1416
    half: [0.203, 0.631, 0.473]
  person:
    start: [0.293, 0.969]
    heading: -0.2826
    shirt: blue
    speed: 0.437
  distractors:
  - start: [-0.718, -1.401]
    heading: -2.3429
    shirt: yellow
    speed: 0.464
  walk_points:
  - [1.229, -0.528]
  - [-1.416, -1.79]
  - [-1.001, 1.147]
- id: tracking-007
  kind: tracking
  seed: 1968308880
  instruction: stay behind the person in the orange shirt and follow them
  start: [1.088, -0.941, 2.1026]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.995, 0.119]
    yaw: 3.1416
    half: [0.435, 0.919, 0.411]
  - category: armchair
    color: grey
    centre: [-0.386, -2.039]
    yaw: 1.5708
    half: [0.391, 0.415, 0.415]
  - category: tv stand
    color: black
    centre: [1.333, 2.203]
    yaw: -1.5708
    half: [0.227, 0.707, 0.53]
  - category: bookshelf
    color: purple
    centre: [-2.24, -0.022]
    half: [0.19, 0.488, 0.976]
  - category: plant
    color: grey
    centre: [-0.438, -0.149]
    yaw: 1.9608
    half: [0.238, 0.238, 0.529]
  person:
    start: [0.097, 0.601]
    heading: 2.1418
    shirt: orange
    speed: 0.411
  distractors:
  - start: [-1.316, -0.729]
    heading: 2.9693
    shirt: blue
    speed: 0.416
  walk_points:
  - [0.505, 0.84]
  - [1.139, -1.33]
  - [-1.554, 1.899]
- id: tracking-008
  kind: tracking
  seed: 1941418058
  instruction: track the person wearing a green top
  start: [1.823, 1.528, -2.8273]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.222, -1.938]
    yaw: 1.5708
    half: [0.492, 1.039, 0.465]
  - category: bookshelf
    color: black
    centre: [-2.251, -0.412]
    half: [0.179, 0.46, 0.921]
  - category: lamp
    color: orange
    centre: [1.369, -1.173]
    yaw: 1.446
    half: [0.184, 0.184, 0.736]
  - category: armchair
    color: black
    centre: [0.601, -0.161]
    yaw: 0.3306
    half: [0.374, 0.398, 0.398]
  - category: tv stand
    color: orange
    centre: [-0.424, 2.208]
    yaw: -1.5708
    half: [0.222, 0.692, 0.519]
  - category: table
    color: yellow
    centre: [-1.664, 0.639]
    yaw: 0.1861
    half: [0.387, 0.581, 0.363]
  person:
    start: [0.071, 1.176]
    heading: -2.9434
    shirt: green
    speed: 0.445
  distractors:
  - start: [-0.351, -0.775]
    heading: -2.7973
    shirt: black
    speed: 0.478
  walk_points:
  - [1.559, 0.078]
  - [-0.508, -0.778]
  - [-0.308, 1.352]
- id: tracking-009
  kind: tracking
  seed: 1741819435
  instruction: go after the person in the blue shirt and keep them in sight
  start: [-1.809, -1.552, 0.7849]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.943, 1.399]
    half: [0.487, 1.029, 0.46]
  - category: plant
    color: black
    centre: [-0.529, 1.017]
    yaw: 0.1931
    half: [0.228, 0.228, 0.506]
  - category: bookshelf
    color: orange
    centre: [2.245, 0.781]
    yaw: 3.1416
    half: [0.185, 0.475, 0.95]
  - category: armchair
    color: black
    centre: [1.416, -0.086]
    yaw: 4.8722
    half: [0.395, 0.42, 0.42]
  person:
    start: [-0.617, 0.214]
    heading: 0.9768
    shirt: blue
    speed: 0.417
  distractors:
  - start: [0.879, -1.006]
    heading: 1.774
    shirt: red
    speed: 0.459
  walk_points:
  - [1.656, -1.362]
  - [1.515, 1.349]
  - [-0.906, -1.08]
- id: tracking-010
  kind: tracking
  seed: 504568703
  instruction: keep following the person in brown
  start: [-1.697, 0.848, -0.2205]
  obstacles:
  - category: sofa
    color: red
    centre: [1.965, -0.406]
    yaw: 3.1416
    half: [0.465, 0.981, 0.439]
  - category: table
    color: blue
    centre: [-0.328, -1.256]
    yaw: -0.0815
    half: [0.437, 0.655, 0.41]
  - category: plant
    color: brown
    centre: [-2.197, -1.859]
    half: [0.233, 0.233, 0.518]
  - category: bookshelf
    color: blue
    centre: [2.251, 1.857]
    yaw: 3.1416
    half: [0.179, 0.461, 0.922]
  - category: tv stand
    color: red
    centre: [-0.598, 2.212]
    yaw: -1.5708
    half: [0.218, 0.679, 0.51]
  person:
    start: [-0.022, 0.494]
    heading: -0.2084
    shirt: brown
    speed: 0.463
  distractors:
  - start: [-1.625, -0.985]
    heading: 2.5806
    shirt: purple
    speed: 0.43
  - start: [0.91, -1.549]
    heading: 2.8963
    shirt: white
    speed: 0.435
  walk_points:
  - [0.697, -0.246]
  - [-1.84, -0.732]
  - [0.973, 1.877]
- id: tracking-011
  kind: tracking
  seed: 276899257
  instruction: track the person wearing a yellow top
  start: [1.834, -1.068, 2.9048]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.137, -1.95]
    yaw: 1.5708
    half: [0.48, 1.013, 0.453]
  - category: bookshelf
    color: purple
    centre: [0.817, 2.259]
    yaw: -1.5708
    half: [0.171, 0.44, 0.881]
  - category: lamp
    color: brown
    centre: [-2.236, 1.275]
    half: [0.194, 0.194, 0.777]
  - category: armchair
    color: brown
    centre: [2.022, 0.102]
    yaw: 3.1416
    half: [0.408, 0.434, 0.434]
  - category: table
    color: red
    centre: [0.082, 0.847]
    yaw: 1.6034
    half: [0.361, 0.541, 0.338]
  - category: tv stand
    color: grey
    centre: [-2.212, 0.061]
    half: [0.218, 0.678, 0.508]
  person:
    start: [-0.099, -0.238]
    heading: 2.736
    shirt: yellow
    speed: 0.415
  distractors:
  - start: [-0.796, 1.839]
    heading: -2.0331
    shirt: black
    speed: 0.466
  walk_points:
  - [0.16, -0.747]
  - [-1.149, 1.313]
  - [-1.864, -1.587]
- id: tracking-012
  kind: tracking
  seed: 1612205262
  instruction: track the person wearing a orange top
  start: [-1.856, 1.536, -0.6011]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.96, -1.005]
    yaw: 3.1416
    half: [0.47, 0.992, 0.444]
  - category: plant
    color: blue
    centre: [-0.505, -0.545]
    yaw: 0.0108
    half: [0.222, 0.222, 0.494]
  - category: bookshelf
    color: purple
    centre: [-2.267, -1.739]
    half: [0.163, 0.42, 0.841]
  - category: tv stand
    color: white
    centre: [-2.211, -0.333]
    half: [0.219, 0.681, 0.511]
  - category: armchair
    color: black
    centre: [1.216, 0.502]
    yaw: 3.1482
    half: [0.369, 0.392, 0.392]
  person:
    start: [-0.647, 0.354]
    heading: -0.7747
    shirt: orange
    speed: 0.403
  distractors:
  - start: [-1.164, -1.586]
    heading: -1.5649
    shirt: grey
    speed: 0.408
  walk_points:
  - [-1.104, 1.609]
  - [1.161, 1.531]
  - [0.699, -0.583]
- id: tracking-013
  kind: tracking
  seed: 1611174615
  instruction: stay behind the person in the grey shirt and follow them
  start: [-0.468, 1.865, -0.9619]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.177, -2.002]
    yaw: 1.5708
    half: [0.428, 0.904, 0.404]
  - category: plant
    color: brown
    centre: [-0.046, -1.217]
    yaw: 4.6375
    half: [0.229, 0.229, 0.509]
  - category: lamp
    color: yellow
    centre: [-2.211, 0.087]
    half: [0.219, 0.219, 0.876]
  - category: tv stand
    color: brown
    centre: [2.224, 0.227]
    yaw: 3.1416
    half: [0.206, 0.641, 0.481]
  - category: bookshelf
    color: purple
    centre: [-2.263, 1.005]
    half: [0.167, 0.43, 0.86]
  - category: armchair
    color: yellow
    centre: [1.939, 2.016]
    yaw: -1.5708
    half: [0.414, 0.439, 0.439]
  person:
    start: [0.587, 0.577]
    heading: -0.8848
    shirt: grey
    speed: 0.486
  distractors:
  - start: [-1.331, -0.154]
    heading: 1.3526
    shirt: brown
    speed: 0.47
  - start: [1.925, -1.863]
    heading: 0.4396
    shirt: red
    speed: 0.425
  walk_points:
  - [-0.91, -0.921]
  - [0.472, 1.249]
  - [1.699, -1.239]
- id: tracking-014
  kind: tracking
  seed: 194212104
  instruction: track the person wearing a purple top
  start: [1.728, -1.905, 2.4022]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.262, 1.994]
    yaw: -1.5708
    half: [0.436, 0.921, 0.412]
  - category: bookshelf
    color: grey
    centre: [2.272, -0.967]
    yaw: 3.1416
    half: [0.158, 0.407, 0.814]
  - category: lamp
    color: yellow
    centre: [-0.227, 1.08]
    yaw: 1.6428
    half: [0.215, 0.215, 0.86]
  - category: tv stand
    color: brown
    centre: [-0.678, -2.192]
    yaw: 1.5708
    half: [0.238, 0.741, 0.556]
  - category: plant
    color: white
    centre: [-0.59, -0.571]
    yaw: 3.3186
    half: [0.217, 0.217, 0.482]
  person:
    start: [0.499, -0.801]
    heading: 2.4101
    shirt: purple
    speed: 0.418
  distractors:
  - start: [-1.734, -0.962]
    heading: 0.3132
    shirt: white
    speed: 0.46
  walk_points:
  - [0.73, 0.965]
  - [-1.822, 0.306]
  - [0.675, -1.365]
- id: tracking-015
  kind: tracking
  seed: 1682713036
  instruction: follow the person wearing the yellow shirt
  start: [-0.329, -1.645, 1.5313]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.997, 0.95]
    half: [0.433, 0.914, 0.409]
  - category: table
    color: red
    centre: [0.829, 0.35]
    yaw: 1.4765
    half: [0.423, 0.634, 0.397]
  - category: tv stand
    color: yellow
    centre: [2.219, -1.653]
    yaw: 3.1416
    half: [0.211, 0.656, 0.492]
  - category: plant
    color: blue
    centre: [1.653, -2.006]
    yaw: -0.237
    half: [0.205, 0.205, 0.455]
  person:
    start: [-0.393, 0.238]
    heading: 1.6045
    shirt: yellow
    speed: 0.441
  distractors:
  - start: [0.327, 1.941]
    heading: -1.4415
    shirt: red
    speed: 0.406
  walk_points:
  - [-0.838, -1.232]
  - [-0.919, 1.076]
  - [1.628, 1.51]
  - [1.396, -0.921]
- id: tracking-016
  kind: tracking
  seed: 1580539881
  instruction: keep following the person in green
  start: [-1.922, -0.784, 0.0807]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.339, -1.955]
    yaw: 1.5708
    half: [0.475, 1.003, 0.449]
  - category: plant
    color: brown
    centre: [2.024, 2.205]
    yaw: -1.5708
    half: [0.225, 0.225, 0.5]
  - category: table
    color: purple
    centre: [-0.358, 1.67]
    yaw: 4.6828
    half: [0.427, 0.64, 0.4]
  - category: lamp
    color: orange
    centre: [0.355, -2.247]
    yaw: 1.5708
    half: [0.183, 0.183, 0.731]
  - category: tv stand
    color: red
    centre: [2.218, -1.752]
    yaw: 3.1416
    half: [0.212, 0.659, 0.494]
  person:
    start: [0.235, -0.375]
    heading: 0.1873
    shirt: green
    speed: 0.46
  distractors:
  - start: [-1.617, 0.771]
    heading: 1.5413
    shirt: white
    speed: 0.44
  - start: [1.753, 1.203]
    heading: 1.1996
    shirt: orange
    speed: 0.403
  walk_points:
  - [0.425, 0.677]
  - [1.222, -1.706]
  - [-1.839, 1.844]
- id: tracking-017
  kind: tracking
  seed: 1682642380
  instruction: track the person wearing a purple top
  start: [-1.642, 0.986, -0.8786]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.88, -1.999]
    yaw: 1.5708
    half: [0.431, 0.911, 0.407]
  - category: lamp
    color: purple
    centre: [-1.076, -1.157]
    yaw: 4.7164
    half: [0.187, 0.187, 0.748]
  - category: armchair
    color: white
    centre: [1.214, -0.087]
    yaw: 1.6833
    half: [0.425, 0.452, 0.452]
  - category: tv stand
    color: blue
    centre: [2.186, 1.123]
    yaw: 3.1416
    half: [0.244, 0.76, 0.57]
  - category: plant
    color: white
    centre: [-0.673, 1.509]
    yaw: 3.0847
    half: [0.229, 0.229, 0.51]
  person:
    start: [-0.511, -0.157]
    heading: -0.7908
    shirt: purple
    speed: 0.445
  distractors:
  - start: [0.72, 0.921]
    heading: 1.8666
    shirt: blue
    speed: 0.462
  walk_points:
  - [-1.568, 1.323]
  - [1.23, 1.116]
  - [0.26, -0.94]
- id: tracking-018
  kind: tracking
  seed: 1361091161
  instruction: stay behind the person in the purple shirt and follow them
  start: [-1.49, 1.295, -0.9761]
  obstacles:
  - category: sofa
    color: red
    centre: [-2.016, -0.374]
    half: [0.414, 0.875, 0.391]
  - category: lamp
    color: orange
    centre: [1.934, -0.533]
    yaw: 2.9424
    half: [0.208, 0.208, 0.833]
  - category: plant
    color: red
    centre: [-1.007, -1.005]
    yaw: 0.0738
    half: [0.217, 0.217, 0.482]
  - category: bookshelf
    color: grey
    centre: [-0.219, 2.246]
    yaw: -1.5708
    half: [0.184, 0.472, 0.944]
  - category: table
    color: green
    centre: [0.718, 1.605]
    yaw: 2.7453
    half: [0.38, 0.57, 0.357]
  person:
    start: [-0.448, 0.019]
    heading: -0.886
    shirt: purple
    speed: 0.437
  distractors:
  - start: [0.497, -1.843]
    heading: 1.5878
    shirt: red
    speed: 0.492
  - start: [1.696, 0.294]
    heading: -1.1594
    shirt: white
    speed: 0.477
  walk_points:
  - [-0.156, -0.821]
  - [-0.785, 1.504]
  - [1.78, 1.501]
  - [1.869, -1.774]
- id: tracking-019
  kind: tracking
  seed: 176832539
  instruction: keep following the person in grey
  start: [1.811, 0.127, 2.5998]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.834, -1.993]
    yaw: 1.5708
    half: [0.437, 0.922, 0.413]
  - category: plant
    color: black
    centre: [-2.195, -0.906]
    half: [0.235, 0.235, 0.522]
  - category: tv stand
    color: brown
    centre: [1.539, -2.214]
    yaw: 1.5708
    half: [0.216, 0.672, 0.504]
  - category: lamp
    color: grey
    centre: [-1.258, -0.38]
    yaw: 4.5126
    half: [0.192, 0.192, 0.769]
  person:
    start: [0.327, 0.789]
    heading: 2.7227
    shirt: grey
    speed: 0.469
  distractors:
  - start: [0.482, -0.729]
    heading: 1.2765
    shirt: orange
    speed: 0.493
  walk_points:
  - [-1.395, 1.382]
  - [1.514, 1.532]
  - [-0.413, -0.503]
  - [1.837, -1.02]
- id: tracking-020
  kind: tracking
  seed: 988725259
  instruction: follow the person wearing the red shirt
  start: [-1.544, -0.255, 1.1176]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.854, -1.97]
    yaw: 1.5708
    half: [0.46, 0.97, 0.434]
  - category: lamp
    color: yellow
    centre: [-0.254, -0.418]
    yaw: 1.7185
    half: [0.186, 0.186, 0.745]
  - category: table
    color: brown
    centre: [1.339, 0.159]
    yaw: -0.0103
    half: [0.432, 0.648, 0.405]
  - category: tv stand
    color: blue
    centre: [-0.396, 2.203]
    yaw: -1.5708
    half: [0.227, 0.708, 0.531]
  person:
    start: [-0.51, 1.221]
    heading: 0.9599
    shirt: red
    speed: 0.478
  distractors:
  - start: [1.644, 1.76]
    heading: 1.1643
    shirt: grey
    speed: 0.464
  walk_points:
  - [-1.813, 1.345]
  - [1.403, 1.536]
  - [-1.505, -0.757]
- id: tracking-021
  kind: tracking
  seed: 1019582169
  instruction: follow the person wearing the grey shirt
  start: [1.836, 1.943, -2.7936]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.95, 1.125]
    half: [0.48, 1.014, 0.453]
  - category: plant
    color: red
    centre: [2.192, -1.301]
    yaw: 3.1416
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: purple
    centre: [-1.32, -2.239]
    yaw: 1.5708
    half: [0.191, 0.491, 0.982]
  - category: armchair
    color: green
    centre: [2.017, -0.058]
    yaw: 3.1416
    half: [0.413, 0.438, 0.438]
  - category: lamp
    color: purple
    centre: [-1.755, -1.645]
    yaw: 1.1746
    half: [0.189, 0.189, 0.757]
  - category: table
    color: purple
    centre: [0.357, -0.268]
    yaw: 1.1773
    half: [0.397, 0.596, 0.372]
  person:
    start: [0.288, 1.051]
    heading: -2.6189
    shirt: grey
    speed: 0.445
  distractors:
  - start: [-0.382, -1.425]
    heading: -1.1822
    shirt: orange
    speed: 0.48
  walk_points:
  - [0.201, 1.479]
  - [-0.785, -0.922]
  - [1.308, -1.17]
- id: tracking-022
  kind: tracking
  seed: 703468307
  instruction: follow the person wearing the purple shirt
  start: [1.741, -1.072, 2.8716]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.996, 0.747]
    yaw: 3.1416
    half: [0.434, 0.916, 0.41]
  - category: table
    color: red
    centre: [-0.193, 1.464]
    yaw: 1.8145
    half: [0.416, 0.624, 0.39]
  - category: plant
    color: yellow
    centre: [-1.464, -0.491]
    yaw: -0.0647
    half: [0.243, 0.243, 0.541]
  - category: armchair
    color: blue
    centre: [-0.559, -2.039]
    yaw: 1.5708
    half: [0.391, 0.416, 0.416]
  person:
    start: [0.012, -0.809]
    heading: 2.9906
    shirt: purple
    speed: 0.408
  distractors:
  - start: [-1.238, 0.599]
    heading: -2.2208
    shirt: blue
    speed: 0.418
  walk_points:
  - [0.168, -0.17]
  - [-1.863, 1.659]
  - [1.854, -1.457]
- id: tracking-023
  kind: tracking
  seed: 177829128
  instruction: stay behind the person in the green shirt and follow them
  start: [1.533, -1.557, 2.1715]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.856, -1.956]
    yaw: 1.5708
    half: [0.474, 1.0, 0.447]
  - category: armchair
    color: grey
    centre: [-0.215, 1.012]
    yaw: 0.1875
    half: [0.382, 0.406, 0.406]
  - category: tv stand
    color: white
    centre: [2.219, -0.53]
    yaw: 3.1416
    half: [0.211, 0.657, 0.493]
  - category: table
    color: grey
    centre: [0.673, 1.575]
    yaw: 0.2299
    half: [0.408, 0.612, 0.382]
  - category: bookshelf
    color: white
    centre: [-2.244, -0.135]
    half: [0.186, 0.478, 0.956]
  person:
    start: [0.409, -0.384]
    heading: 2.3344
    shirt: green
    speed: 0.43
  distractors:
  - start: [-1.379, 0.825]
    heading: 1.6632
    shirt: blue
    speed: 0.422
  - start: [-1.56, -0.737]
    heading: -1.1516
    shirt: yellow
    speed: 0.487
  walk_points:
  - [0.604, -0.34]
  - [-1.46, -0.807]
  - [1.666, 1.777]
  - [-1.613, 1.535]
- id: tracking-024
  kind: tracking
  seed: 1864046086
  instruction: stay behind the person in the blue shirt and follow them
  start: [0.89, 0.633, -3.0683]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.259, -1.942]
    yaw: 1.5708
    half: [0.488, 1.031, 0.461]
  - category: armchair
    color: brown
    centre: [-2.066, 0.786]
    half: [0.364, 0.387, 0.387]
  - category: tv stand
    color: orange
    centre: [1.505, 2.212]
    yaw: -1.5708
    half: [0.218, 0.679, 0.51]
  - category: lamp
    color: orange
    centre: [2.002, 0.873]
    yaw: -0.2017
    half: [0.189, 0.189, 0.755]
  - category: bookshelf
    color: orange
    centre: [-1.884, 2.261]
    yaw: -1.5708
    half: [0.169, 0.433, 0.867]
  person:
    start: [-1.054, 0.165]
    heading: -2.9055
    shirt: blue
    speed: 0.481
  distractors:
  - start: [1.835, -1.783]
    heading: -3.0701
    shirt: white
    speed: 0.461
  walk_points:
  - [-0.667, 1.174]
  - [1.743, -0.68]
  - [-1.253, -1.041]
- id: tracking-025
  kind: tracking
  seed: 276509716
  instruction: keep following the person in orange
  start: [-1.467, 0.833, -0.1022]
  obstacles:
  - category: sofa
    color: green
    centre: [0.111, -1.987]
    yaw: 1.5708
    half: [0.443, 0.935, 0.418]
  - category: table
    color: yellow
    centre: [-0.496, -0.634]
    yaw: 4.8948
    half: [0.363, 0.545, 0.341]
  - category: lamp
    color: blue
    centre: [1.068, -0.399]
    yaw: 4.9261
    half: [0.189, 0.189, 0.757]
  - category: tv stand
    color: red
    centre: [-1.752, 2.224]
    yaw: -1.5708
    half: [0.206, 0.641, 0.481]
  - category: bookshelf
    color: red
    centre: [-2.246, -1.336]
    half: [0.184, 0.472, 0.944]
  person:
    start: [0.664, 0.702]
    heading: -0.0614
    shirt: orange
    speed: 0.471
  distractors:
  - start: [1.688, -1.775]
    heading: -1.8183
    shirt: white
    speed: 0.492
  - start: [1.925, 1.925]
    heading: -2.5976
    shirt: purple
    speed: 0.428
  walk_points:
  - [-1.763, 1.361]
  - [1.883, -1.553]
  - [1.411, 1.677]
- id: tracking-026
  kind: tracking
  seed: 2145452741
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [1.034, -1.708, 2.1652]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.557, 1.936]
    yaw: -1.5708
    half: [0.494, 1.043, 0.467]
  - category: armchair
    color: green
    centre: [-1.551, -0.562]
    yaw: 4.7654
    half: [0.437, 0.465, 0.465]
  - category: plant
    color: orange
    centre: [-2.22, 2.096]
    half: [0.21, 0.21, 0.466]
  - category: lamp
    color: blue
    centre: [-1.5, -2.236]
    yaw: 1.5708
    half: [0.194, 0.194, 0.776]
  person:
    start: [-0.253, -0.159]
    heading: 2.2645
    shirt: yellow
    speed: 0.439
  distractors:
  - start: [1.818, -0.07]
    heading: 0.1379
    shirt: grey
    speed: 0.497
  - start: [-1.923, 0.408]
    heading: -2.5815
    shirt: black
    speed: 0.439
  walk_points:
  - [0.56, -1.056]
  - [-1.429, 0.498]
  - [1.81, 0.852]
- id: tracking-027
  kind: tracking
  seed: 1091624849
  instruction: track the person wearing a white top
  start: [-1.375, -1.223, 1.2622]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.023, 0.686]
    half: [0.407, 0.859, 0.384]
  - category: tv stand
    color: yellow
    centre: [2.22, -1.7]
    yaw: 3.1416
    half: [0.21, 0.653, 0.49]
  - category: table
    color: white
    centre: [1.175, -0.785]
    yaw: 4.6599
    half: [0.43, 0.645, 0.403]
  - category: lamp
    color: purple
    centre: [0.551, 0.81]
    yaw: 1.5815
    half: [0.205, 0.205, 0.82]
  person:
    start: [-0.804, 0.787]
    heading: 1.2939
    shirt: white
    speed: 0.448
  distractors:
  - start: [1.729, 0.307]
    heading: 2.0128
    shirt: grey
    speed: 0.428
  walk_points:
  - [0.843, -1.777]
  - [0.913, 1.778]
  - [-1.653, -1.578]
  - [-1.038, 0.528]
- id: tracking-028
  kind: tracking
  seed: 1467329749
  instruction: follow the person in the green shirt
  start: [-1.418, -1.463, 1.0366]
  obstacles:
  - category: sofa
    color: green
    centre: [0.416, -1.993]
    yaw: 1.5708
    half: [0.437, 0.923, 0.413]
  - category: table
    color: purple
    centre: [1.406, 0.137]
    yaw: 1.2626
    half: [0.389, 0.584, 0.365]
  - category: tv stand
    color: grey
    centre: [-2.213, -1.128]
    half: [0.217, 0.674, 0.506]
  - category: lamp
    color: green
    centre: [-1.959, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.833]
  person:
    start: [-0.83, 0.194]
    heading: 1.2298
    shirt: green
    speed: 0.487
  distractors:
  - start: [1.377, 1.433]
    heading: -0.7527
    shirt: brown
    speed: 0.464
  walk_points:
  - [-0.541, 1.622]
  - [0.413, -0.578]
  - [1.643, 1.873]
- id: tracking-029
  kind: tracking
  seed: 385116249
  instruction: stay behind the person in the black shirt and follow them
  start: [-1.551, 1.115, -0.8279]
  obstacles:
  - category: sofa
    color: red
    centre: [2.001, -0.126]
    yaw: 3.1416
    half: [0.429, 0.906, 0.405]
  - category: plant
    color: orange
    centre: [0.263, -2.218]
    yaw: 1.5708
    half: [0.212, 0.212, 0.471]
  - category: bookshelf
    color: yellow
    centre: [-2.25, -1.902]
    half: [0.18, 0.464, 0.927]
  - category: table
    color: black
    centre: [0.553, 1.206]
    yaw: 2.7648
    half: [0.36, 0.541, 0.338]
  person:
    start: [-0.468, -0.395]
    heading: -0.9491
    shirt: black
    speed: 0.48
  distractors:
  - start: [-0.894, -1.92]
    heading: -0.6859
    shirt: purple
    speed: 0.475
  - start: [0.882, -1.267]
    heading: 2.7733
    shirt: grey
    speed: 0.406
  walk_points:
  - [1.828, -1.852]
  - [-0.567, 0.265]
  - [-0.931, -1.843]
