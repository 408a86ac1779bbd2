# The real-world test protocol's vln cases (50), in the paper's 5 x 5 m space: every position an episode
# depends on is recorded here (furniture, the robot's start, targets, people, the route). Drawn once by
#   python -m scenes.protocol.generate
# (deterministic: rerunning writes this file again); run them with experiments/protocol/*.yaml.
kind: vln
room: [5.0, 5.0]
cases:
- id: vln-000
  kind: vln
  seed: 617049467
  instruction: pass the grey sofa and wait next to the white bookshelf
  start: [1.463, 1.078, 2.9193]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.052, -1.96]
    yaw: 1.5708
    half: [0.47, 0.993, 0.444]
  - category: table
    color: orange
    centre: [-1.37, -0.704]
    yaw: 1.2971
    half: [0.43, 0.646, 0.403]
  - category: plant
    color: black
    centre: [2.215, -0.263]
    yaw: 3.1416
    half: [0.215, 0.215, 0.478]
  - category: tv stand
    color: red
    centre: [0.627, 2.214]
    yaw: -1.5708
    half: [0.216, 0.673, 0.505]
  - category: lamp
    color: red
    centre: [-0.02, -0.376]
    yaw: 1.5469
    half: [0.207, 0.207, 0.828]
  - category: bookshelf
    color: white
    centre: [-2.253, 1.806]
    half: [0.177, 0.456, 0.912]
  target: 5
  via: 0
  route:
  - [1.463, 1.078]
  - [0.825, -1.525]
  - [-1.675, 0.825]
- id: vln-001
  kind: vln
  seed: 1717344014
  instruction: go past the grey lamp and stop next to the orange sofa
  start: [-1.249, 1.274, 0.1992]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.965, -0.845]
    yaw: 3.1416
    half: [0.465, 0.981, 0.439]
  - category: armchair
    color: orange
    centre: [1.021, 2.053]
    yaw: -1.5708
    half: [0.377, 0.401, 0.401]
  - category: bookshelf
    color: yellow
    centre: [-2.268, -0.34]
    half: [0.162, 0.416, 0.832]
  - category: lamp
    color: grey
    centre: [-1.035, 2.243]
    yaw: -1.5708
    half: [0.187, 0.187, 0.748]
  - category: table
    color: green
    centre: [-0.586, 0.157]
    yaw: 4.486
    half: [0.366, 0.549, 0.343]
  - category: tv stand
    color: white
    centre: [-1.033, -2.202]
    yaw: 1.5708
    half: [0.228, 0.708, 0.531]
  target: 0
  via: 3
  route:
  - [-1.249, 1.274]
  - [-0.025, 1.925]
  - [0.925, -0.425]
- id: vln-002
  kind: vln
  seed: 2071311650
  instruction: go past the black armchair and stop next to the red sofa
  start: [-1.475, 1.637, 1.7169]
  obstacles:
  - category: sofa
    color: red
    centre: [1.942, -1.09]
    yaw: 3.1416
    half: [0.488, 1.031, 0.461]
  - category: bookshelf
    color: brown
    centre: [1.451, 2.258]
    yaw: -1.5708
    half: [0.172, 0.442, 0.883]
  - category: armchair
    color: black
    centre: [-2.045, -0.173]
    half: [0.385, 0.409, 0.409]
  - category: table
    color: grey
    centre: [-0.761, -1.294]
    yaw: -0.2791
    half: [0.362, 0.543, 0.339]
  - category: tv stand
    color: brown
    centre: [-0.265, 2.195]
    yaw: -1.5708
    half: [0.235, 0.733, 0.549]
  - category: lamp
    color: brown
    centre: [0.567, 1.372]
    yaw: 2.9143
    half: [0.187, 0.187, 0.747]
  target: 0
  via: 2
  route:
  - [-1.475, 1.637]
  - [-1.125, 0.375]
  - [1.275, 0.575]
- id: vln-003
  kind: vln
  seed: 1543769111
  instruction: head past the brown bookshelf and stop near the red plant
  start: [1.865, -1.553, 0.6428]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.685, 1.964]
    yaw: -1.5708
    half: [0.466, 0.984, 0.44]
  - category: table
    color: purple
    centre: [-0.98, -1.194]
    yaw: 4.5568
    half: [0.423, 0.634, 0.396]
  - category: bookshelf
    color: brown
    centre: [-1.014, -2.25]
    yaw: 1.5708
    half: [0.18, 0.462, 0.925]
  - category: plant
    color: red
    centre: [-1.972, 2.223]
    yaw: -1.5708
    half: [0.207, 0.207, 0.459]
  - category: armchair
    color: black
    centre: [-1.017, 0.804]
    yaw: 0.2024
    half: [0.364, 0.386, 0.386]
  target: 3
  via: 2
  route:
  - [1.865, -1.553]
  - [0.125, -1.825]
  - [-1.175, 1.725]
- id: vln-004
  kind: vln
  seed: 151516791
  instruction: walk by the white armchair, then stop at the red sofa
  start: [0.993, 1.604, -0.3105]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.964, -0.517]
    half: [0.466, 0.984, 0.44]
  - category: table
    color: green
    centre: [1.274, -0.465]
    yaw: 0.3018
    half: [0.436, 0.654, 0.409]
  - category: plant
    color: green
    centre: [0.688, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.462]
  - category: bookshelf
    color: black
    centre: [0.121, 2.24]
    yaw: -1.5708
    half: [0.19, 0.487, 0.975]
  - category: tv stand
    color: white
    centre: [2.202, 1.242]
    yaw: 3.1416
    half: [0.228, 0.71, 0.533]
  - category: armchair
    color: white
    centre: [-1.674, 2.058]
    yaw: -1.5708
    half: [0.372, 0.395, 0.395]
  target: 0
  via: 5
  route:
  - [0.993, 1.604]
  - [-0.725, 1.225]
  - [-0.875, -0.625]
- id: vln-005
  kind: vln
  seed: 1103868147
  instruction: go around the brown lamp and stop beside the blue tv stand
  start: [-1.279, -1.854, -0.8687]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.937, -0.34]
    half: [0.493, 1.041, 0.465]
  - category: bookshelf
    color: green
    centre: [2.25, 0.306]
    yaw: 3.1416
    half: [0.18, 0.464, 0.928]
  - category: lamp
    color: brown
    centre: [0.484, -1.081]
    yaw: 1.7896
    half: [0.198, 0.198, 0.791]
  - category: plant
    color: yellow
    centre: [1.162, -2.197]
    yaw: 1.5708
    half: [0.233, 0.233, 0.519]
  - category: armchair
    color: yellow
    centre: [0.582, 0.285]
    yaw: -0.1209
    half: [0.42, 0.446, 0.446]
  - category: tv stand
    color: blue
    centre: [-0.38, 2.206]
    yaw: -1.5708
    half: [0.224, 0.697, 0.523]
  target: 5
  via: 2
  route:
  - [-1.279, -1.854]
  - [-0.425, -0.525]
  - [0.675, 1.575]
- id: vln-006
  kind: vln
  seed: 222956649
  instruction: go around the white lamp and stop beside the white armchair
  start: [1.394, -1.195, 2.0104]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.962, -0.81]
    half: [0.468, 0.988, 0.442]
  - category: tv stand
    color: black
    centre: [0.425, -2.199]
    yaw: 1.5708
    half: [0.231, 0.719, 0.539]
  - category: armchair
    color: white
    centre: [1.047, 1.996]
    yaw: -1.5708
    half: [0.434, 0.461, 0.461]
  - category: lamp
    color: white
    centre: [0.845, 1.12]
    yaw: 4.9415
    half: [0.204, 0.204, 0.814]
  - category: plant
    color: green
    centre: [-1.894, 1.516]
    yaw: 3.233
    half: [0.209, 0.209, 0.464]
  target: 2
  via: 3
  route:
  - [1.394, -1.195]
  - [0.025, 0.875]
  - [0.075, 1.425]
- id: vln-007
  kind: vln
  seed: 1214578004
  instruction: pass the white table and wait next to the blue plant
  start: [0.852, 0.653, -1.2696]
  obstacles:
  - category: sofa
    color: green
    centre: [2.012, -0.829]
    yaw: 3.1416
    half: [0.418, 0.883, 0.395]
  - category: bookshelf
    color: green
    centre: [-2.265, -0.125]
    half: [0.165, 0.424, 0.848]
  - category: table
    color: white
    centre: [0.209, -1.153]
    yaw: 4.5833
    half: [0.437, 0.656, 0.41]
  - category: plant
    color: blue
    centre: [-1.849, 1.026]
    yaw: 4.4737
    half: [0.226, 0.226, 0.501]
  - category: lamp
    color: red
    centre: [1.024, 2.237]
    yaw: -1.5708
    half: [0.193, 0.193, 0.771]
  target: 3
  via: 2
  route:
  - [0.852, 0.653]
  - [-1.025, -1.025]
  - [-0.925, 1.175]
- id: vln-008
  kind: vln
  seed: 1539499602
  instruction: walk by the white table, then stop at the white armchair
  start: [-1.759, 1.912, -2.8476]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.034, -1.968]
    yaw: 1.5708
    half: [0.462, 0.976, 0.437]
  - category: plant
    color: grey
    centre: [1.903, -1.897]
    yaw: 0.3276
    half: [0.207, 0.207, 0.461]
  - category: bookshelf
    color: red
    centre: [-2.264, 1.005]
    half: [0.166, 0.428, 0.856]
  - category: table
    color: white
    centre: [-0.814, -0.187]
    yaw: 4.5188
    half: [0.377, 0.566, 0.354]
  - category: tv stand
    color: brown
    centre: [2.225, 1.639]
    yaw: 3.1416
    half: [0.205, 0.639, 0.479]
  - category: armchair
    color: white
    centre: [1.146, 0.901]
    yaw: 1.9705
    half: [0.437, 0.465, 0.465]
  target: 5
  via: 3
  route:
  - [-1.759, 1.912]
  - [-1.175, 1.025]
  - [0.925, -0.375]
- id: vln-009
  kind: vln
  seed: 1707086983
  instruction: walk by the grey plant, then stop at the black sofa
  start: [0.701, 1.727, -3.0375]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.999, -0.25]
    half: [0.431, 0.91, 0.407]
  - category: plant
    color: grey
    centre: [2.211, 0.579]
    yaw: 3.1416
    half: [0.219, 0.219, 0.487]
  - category: lamp
    color: black
    centre: [-0.597, -2.215]
    yaw: 1.5708
    half: [0.215, 0.215, 0.859]
  - category: table
    color: blue
    centre: [-0.104, -0.284]
    yaw: 1.4664
    half: [0.42, 0.63, 0.394]
  - category: bookshelf
    color: black
    centre: [-1.584, -2.248]
    yaw: 1.5708
    half: [0.182, 0.467, 0.934]
  target: 0
  via: 1
  route:
  - [0.701, 1.727]
  - [1.625, 1.275]
  - [-1.125, 0.925]
- id: vln-010
  kind: vln
  seed: 1697097
  instruction: walk by the blue tv stand, then stop at the red sofa
  start: [1.484, -0.599, 1.0451]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.973, -1.393]
    half: [0.457, 0.964, 0.431]
  - category: lamp
    color: white
    centre: [1.212, -1.36]
    yaw: 5.029
    half: [0.198, 0.198, 0.791]
  - category: table
    color: purple
    centre: [1.065, 0.793]
    yaw: -0.2038
    half: [0.434, 0.651, 0.407]
  - category: bookshelf
    color: purple
    centre: [1.193, -2.265]
    yaw: 1.5708
    half: [0.165, 0.425, 0.85]
  - category: tv stand
    color: blue
    centre: [1.118, 2.196]
    yaw: -1.5708
    half: [0.234, 0.728, 0.546]
  target: 0
  via: 4
  route:
  - [1.484, -0.599]
  - [-0.075, 1.275]
  - [-0.825, -0.375]
- id: vln-011
  kind: vln
  seed: 1872101838
  instruction: go around the yellow sofa and stop beside the black armchair
  start: [-1.445, 1.754, 0.9014]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.247, 1.957]
    yaw: -1.5708
    half: [0.473, 0.998, 0.447]
  - category: armchair
    color: black
    centre: [1.044, -1.372]
    yaw: 5.0428
    half: [0.416, 0.442, 0.442]
  - category: plant
    color: white
    centre: [-2.199, 0.863]
    half: [0.231, 0.231, 0.514]
  - category: bookshelf
    color: yellow
    centre: [2.257, -0.086]
    yaw: 3.1416
    half: [0.173, 0.445, 0.889]
  - category: table
    color: grey
    centre: [1.047, 0.241]
    yaw: 1.4337
    half: [0.392, 0.588, 0.367]
  target: 1
  via: 0
  route:
  - [-1.445, 1.754]
  - [-0.325, 1.675]
  - [0.075, -1.825]
- id: vln-012
  kind: vln
  seed: 15996031
  instruction: pass the orange tv stand and wait next to the red sofa
  start: [1.785, -1.855, 0.1353]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.11, 1.952]
    yaw: -1.5708
    half: [0.478, 1.009, 0.451]
  - category: armchair
    color: green
    centre: [-2.005, -1.197]
    half: [0.425, 0.451, 0.451]
  - category: bookshelf
    color: yellow
    centre: [2.255, -0.203]
    yaw: 3.1416
    half: [0.175, 0.451, 0.902]
  - category: lamp
    color: orange
    centre: [2.24, 1.056]
    yaw: 3.1416
    half: [0.19, 0.19, 0.76]
  - category: plant
    color: yellow
    centre: [-1.443, 0.754]
    yaw: 0.1826
    half: [0.242, 0.242, 0.539]
  - category: tv stand
    color: orange
    centre: [0.211, -2.192]
    yaw: 1.5708
    half: [0.238, 0.74, 0.555]
  target: 0
  via: 5
  route:
  - [1.785, -1.855]
  - [0.175, -1.125]
  - [-0.675, 0.775]
- id: vln-013
  kind: vln
  seed: 817068998
  instruction: go around the black sofa and stop beside the brown tv stand
  start: [-1.915, 0.739, -2.6906]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.78, 2.002]
    yaw: -1.5708
    half: [0.428, 0.903, 0.404]
  - category: table
    color: grey
    centre: [-1.803, -1.44]
    yaw: 0.1546
    half: [0.391, 0.586, 0.366]
  - category: tv stand
    color: brown
    centre: [2.204, 0.903]
    yaw: 3.1416
    half: [0.226, 0.703, 0.527]
  - category: armchair
    color: grey
    centre: [0.024, 0.335]
    yaw: -0.2451
    half: [0.428, 0.454, 0.454]
  - category: bookshelf
    color: purple
    centre: [0.578, -2.268]
    yaw: 1.5708
    half: [0.162, 0.416, 0.831]
  - category: plant
    color: orange
    centre: [0.587, -1.735]
    yaw: 1.7263
    half: [0.23, 0.23, 0.511]
  target: 2
  via: 0
  route:
  - [-1.915, 0.739]
  - [0.725, 1.625]
  - [1.625, -0.325]
- id: vln-014
  kind: vln
  seed: 1455675285
  instruction: head past the purple sofa and stop near the white bookshelf
  start: [-1.102, 0.606, 2.3405]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.19, -1.969]
    yaw: 1.5708
    half: [0.461, 0.974, 0.436]
  - category: armchair
    color: yellow
    centre: [1.734, 0.387]
    yaw: 0.0158
    half: [0.401, 0.426, 0.426]
  - category: lamp
    color: purple
    centre: [1.762, -2.221]
    yaw: 1.5708
    half: [0.209, 0.209, 0.838]
  - category: bookshelf
    color: white
    centre: [2.261, -1.703]
    yaw: 3.1416
    half: [0.169, 0.434, 0.868]
  - category: plant
    color: purple
    centre: [1.105, 2.191]
    yaw: -1.5708
    half: [0.239, 0.239, 0.532]
  - category: tv stand
    color: red
    centre: [-0.541, 2.194]
    yaw: -1.5708
    half: [0.236, 0.733, 0.55]
  target: 3
  via: 0
  route:
  - [-1.102, 0.606]
  - [-1.425, -0.925]
  - [1.775, -0.825]
- id: vln-015
  kind: vln
  seed: 1731009227
  instruction: pass the yellow tv stand and wait next to the blue lamp
  start: [-1.045, 1.756, -2.4]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.953, 1.365]
    yaw: 3.1416
    half: [0.477, 1.008, 0.451]
  - category: lamp
    color: blue
    centre: [-0.299, -1.759]
    yaw: 4.9552
    half: [0.211, 0.211, 0.844]
  - category: armchair
    color: orange
    centre: [2.025, -0.29]
    yaw: 3.1416
    half: [0.405, 0.43, 0.43]
  - category: plant
    color: green
    centre: [-1.963, -1.337]
    yaw: 0.2736
    half: [0.232, 0.232, 0.515]
  - category: tv stand
    color: yellow
    centre: [0.192, 2.214]
    yaw: -1.5708
    half: [0.216, 0.672, 0.504]
  - category: bookshelf
    color: orange
    centre: [1.183, -2.238]
    yaw: 1.5708
    half: [0.192, 0.494, 0.988]
  target: 1
  via: 4
  route:
  - [-1.045, 1.756]
  - [0.175, 1.425]
  - [0.325, -1.175]
- id: vln-016
  kind: vln
  seed: 1403911836
  instruction: pass the green plant and wait next to the blue tv stand
  start: [-1.597, 1.586, -2.2963]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.139, 2.011]
    yaw: -1.5708
    half: [0.419, 0.885, 0.396]
  - category: bookshelf
    color: brown
    centre: [2.251, -1.283]
    yaw: 3.1416
    half: [0.179, 0.46, 0.919]
  - category: tv stand
    color: blue
    centre: [0.427, -2.226]
    yaw: 1.5708
    half: [0.204, 0.634, 0.475]
  - category: armchair
    color: yellow
    centre: [0.013, -1.359]
    yaw: 4.9828
    half: [0.382, 0.406, 0.406]
  - category: plant
    color: green
    centre: [1.594, -0.264]
    yaw: 1.9585
    half: [0.208, 0.208, 0.462]
  target: 2
  via: 4
  route:
  - [-1.597, 1.586]
  - [1.625, 0.625]
  - [1.225, -1.525]
- id: vln-017
  kind: vln
  seed: 1510130252
  instruction: go past the black table and stop next to the black lamp
  start: [-1.793, 1.489, 2.5887]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.963, 0.442]
    yaw: 3.1416
    half: [0.467, 0.986, 0.441]
  - category: tv stand
    color: orange
    centre: [-2.206, -0.68]
    half: [0.224, 0.698, 0.523]
  - category: table
    color: black
    centre: [-0.286, 1.113]
    yaw: 3.0744
    half: [0.385, 0.578, 0.361]
  - category: lamp
    color: black
    centre: [-0.127, -2.212]
    yaw: 1.5708
    half: [0.218, 0.218, 0.873]
  target: 3
  via: 2
  route:
  - [-1.793, 1.489]
  - [-0.625, -0.075]
  - [-0.875, -1.875]
- id: vln-018
  kind: vln
  seed: 533857052
  instruction: pass the brown bookshelf and wait next to the yellow plant
  start: [-0.458, -0.082, 1.9501]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.984, -1.32]
    yaw: 3.1416
    half: [0.446, 0.941, 0.421]
  - category: lamp
    color: green
    centre: [0.389, -1.643]
    yaw: 2.9248
    half: [0.215, 0.215, 0.861]
  - category: plant
    color: yellow
    centre: [1.193, 2.189]
    yaw: -1.5708
    half: [0.241, 0.241, 0.535]
  - category: bookshelf
    color: brown
    centre: [-0.45, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.968]
  target: 2
  via: 3
  route:
  - [-0.458, -0.082]
  - [-0.375, -1.175]
  - [1.825, 1.475]
- id: vln-019
  kind: vln
  seed: 1718500476
  instruction: head past the black plant and stop near the brown sofa
  start: [1.358, 1.861, 1.9499]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.142, -1.973]
    yaw: 1.5708
    half: [0.457, 0.964, 0.431]
  - category: bookshelf
    color: red
    centre: [2.243, -1.41]
    yaw: 3.1416
    half: [0.187, 0.482, 0.964]
  - category: table
    color: yellow
    centre: [0.345, 0.785]
    yaw: 1.8268
    half: [0.399, 0.598, 0.374]
  - category: armchair
    color: brown
    centre: [2.012, 0.006]
    yaw: 3.1416
    half: [0.418, 0.444, 0.444]
  - category: plant
    color: black
    centre: [-2.189, 0.551]
    half: [0.241, 0.241, 0.536]
  target: 0
  via: 4
  route:
  - [1.358, 1.861]
  - [-1.775, 1.525]
  - [1.475, -1.475]
- id: vln-020
  kind: vln
  seed: 1139348057
  instruction: head past the purple sofa and stop near the grey lamp
  start: [1.383, -1.948, -0.148]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.945, 0.127]
    half: [0.485, 1.025, 0.458]
  - category: lamp
    color: grey
    centre: [-0.376, 1.978]
    yaw: 1.2986
    half: [0.188, 0.188, 0.752]
  - category: armchair
    color: red
    centre: [2.012, 0.85]
    yaw: 3.1416
    half: [0.418, 0.444, 0.444]
  - category: plant
    color: orange
    centre: [2.201, -0.263]
    yaw: 3.1416
    half: [0.229, 0.229, 0.508]
  target: 1
  via: 0
  route:
  - [1.383, -1.948]
  - [-0.825, -0.075]
  - [-0.175, 1.125]
- id: vln-021
  kind: vln
  seed: 1419565660
  instruction: head past the white lamp and stop near the black bookshelf
  start: [1.017, 1.475, -0.8241]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.049, -2.012]
    yaw: 1.5708
    half: [0.418, 0.883, 0.395]
  - category: bookshelf
    color: black
    centre: [-2.265, 0.43]
    half: [0.165, 0.424, 0.848]
  - category: table
    color: brown
    centre: [0.803, 0.193]
    yaw: 3.2657
    half: [0.398, 0.597, 0.373]
  - category: lamp
    color: white
    centre: [0.53, -0.827]
    yaw: 4.6545
    half: [0.218, 0.218, 0.871]
  - category: plant
    color: grey
    centre: [-0.807, 0.926]
    yaw: 4.7007
    half: [0.236, 0.236, 0.523]
  target: 1
  via: 3
  route:
  - [1.017, 1.475]
  - [-0.325, -0.175]
  - [-1.575, 0.975]
- id: vln-022
  kind: vln
  seed: 2145784813
  instruction: go around the grey lamp and stop beside the green sofa
  start: [0.742, 1.001, -0.7511]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.732, -1.992]
    yaw: 1.5708
    half: [0.438, 0.925, 0.414]
  - category: lamp
    color: grey
    centre: [2.228, -0.355]
    yaw: 3.1416
    half: [0.202, 0.202, 0.807]
  - category: bookshelf
    color: red
    centre: [2.266, -1.108]
    yaw: 3.1416
    half: [0.164, 0.421, 0.842]
  - category: tv stand
    color: yellow
    centre: [-0.199, 2.223]
    yaw: -1.5708
    half: [0.207, 0.645, 0.483]
  - category: armchair
    color: blue
    centre: [-1.0, 0.799]
    yaw: 0.3514
    half: [0.389, 0.413, 0.413]
  - category: table
    color: grey
    centre: [1.828, 1.194]
    yaw: 3.2432
    half: [0.363, 0.544, 0.34]
  target: 0
  via: 1
  route:
  - [0.742, 1.001]
  - [1.375, -0.375]
  - [0.575, -1.075]
- id: vln-023
  kind: vln
  seed: 1704101159
  instruction: walk by the red table, then stop at the red sofa
  start: [-0.146, 1.361, 2.6569]
  obstacles:
  - category: sofa
    color: red
    centre: [1.277, -1.949]
    yaw: 1.5708
    half: [0.481, 1.015, 0.454]
  - category: table
    color: red
    centre: [-1.215, 0.538]
    yaw: 0.0469
    half: [0.38, 0.569, 0.356]
  - category: armchair
    color: green
    centre: [0.211, 0.425]
    yaw: 1.6481
    half: [0.365, 0.388, 0.388]
  - category: tv stand
    color: grey
    centre: [-0.056, 2.215]
    yaw: -1.5708
    half: [0.215, 0.67, 0.502]
  - category: bookshelf
    color: grey
    centre: [2.249, 1.562]
    yaw: 3.1416
    half: [0.181, 0.466, 0.932]
  - category: plant
    color: white
    centre: [-1.882, 2.205]
    yaw: -1.5708
    half: [0.225, 0.225, 0.5]
  target: 0
  via: 1
  route:
  - [-0.146, 1.361]
  - [-0.425, -0.425]
  - [-0.275, -1.525]
- id: vln-024
  kind: vln
  seed: 2128708612
  instruction: walk by the brown tv stand, then stop at the brown plant
  start: [1.363, -1.713, 0.94]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.936, 0.438]
    yaw: 3.1416
    half: [0.494, 1.043, 0.467]
  - category: plant
    color: brown
    centre: [-0.054, 1.979]
    yaw: 1.9357
    half: [0.223, 0.223, 0.496]
  - category: tv stand
    color: brown
    centre: [-2.214, -1.652]
    half: [0.216, 0.672, 0.504]
  - category: bookshelf
    color: brown
    centre: [-1.012, 2.256]
    yaw: -1.5708
    half: [0.174, 0.448, 0.896]
  - category: table
    color: orange
    centre: [-0.044, -0.319]
    yaw: 2.8178
    half: [0.422, 0.634, 0.396]
  target: 1
  via: 2
  route:
  - [1.363, -1.713]
  - [-1.375, -1.125]
  - [-0.725, 1.275]
- id: vln-025
  kind: vln
  seed: 2122234731
  instruction: go around the black lamp and stop beside the white armchair
  start: [0.21, -1.339, -2.8343]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.993, 1.316]
    yaw: 3.1416
    half: [0.437, 0.924, 0.413]
  - category: lamp
    color: black
    centre: [-1.342, -1.87]
    yaw: 3.1666
    half: [0.218, 0.218, 0.871]
  - category: plant
    color: grey
    centre: [1.941, -1.614]
    yaw: 1.7607
    half: [0.247, 0.247, 0.549]
  - category: table
    color: blue
    centre: [0.415, -0.323]
    yaw: 1.7406
    half: [0.409, 0.614, 0.384]
  - category: armchair
    color: white
    centre: [-1.739, 1.333]
    yaw: 4.6309
    half: [0.411, 0.437, 0.437]
  - category: tv stand
    color: red
    centre: [0.635, -2.21]
    yaw: 1.5708
    half: [0.22, 0.685, 0.514]
  target: 4
  via: 1
  route:
  - [0.21, -1.339]
  - [-0.875, -1.125]
  - [-0.625, 1.325]
- id: vln-026
  kind: vln
  seed: 2022698324
  instruction: head past the purple table and stop near the blue bookshelf
  start: [1.022, 1.531, -1.2879]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.989, -1.266]
    half: [0.441, 0.93, 0.416]
  - category: tv stand
    color: green
    centre: [-0.762, -2.219]
    yaw: 1.5708
    half: [0.211, 0.655, 0.491]
  - category: bookshelf
    color: blue
    centre: [-2.265, 1.325]
    half: [0.165, 0.424, 0.848]
  - category: table
    color: purple
    centre: [0.725, -1.231]
    yaw: 4.3541
    half: [0.39, 0.585, 0.366]
  target: 2
  via: 3
  route:
  - [1.022, 1.531]
  - [0.875, 0.075]
  - [-1.425, 0.725]
- id: vln-027
  kind: vln
  seed: 716387893
  instruction: pass the black sofa and wait next to the black plant
  start: [-1.091, 1.101, 3.1009]
  obstacles:
  - category: sofa
    color: black
    centre: [0.065, 2.016]
    yaw: -1.5708
    half: [0.414, 0.874, 0.391]
  - category: plant
    color: black
    centre: [-1.555, -2.192]
    yaw: 1.5708
    half: [0.238, 0.238, 0.53]
  - category: lamp
    color: purple
    centre: [-2.212, -0.878]
    half: [0.218, 0.218, 0.872]
  - category: tv stand
    color: blue
    centre: [-2.22, 0.679]
    half: [0.21, 0.653, 0.49]
  - category: table
    color: white
    centre: [1.307, -0.197]
    yaw: 3.4629
    half: [0.382, 0.572, 0.358]
  - category: bookshelf
    color: brown
    centre: [1.563, 2.255]
    yaw: -1.5708
    half: [0.175, 0.449, 0.898]
  target: 1
  via: 0
  route:
  - [-1.091, 1.101]
  - [1.525, 1.175]
  - [-1.425, -1.325]
- id: vln-028
  kind: vln
  seed: 1939617169
  instruction: walk by the green sofa, then stop at the blue armchair
  start: [-0.031, -1.848, 0.5811]
  obstacles:
  - category: sofa
    color: green
    centre: [-2.016, -0.647]
    half: [0.414, 0.874, 0.391]
  - category: armchair
    color: blue
    centre: [-0.698, 1.999]
    yaw: -1.5708
    half: [0.431, 0.458, 0.458]
  - category: tv stand
    color: blue
    centre: [2.184, -0.223]
    yaw: 3.1416
    half: [0.246, 0.767, 0.575]
  - category: bookshelf
    color: purple
    centre: [-1.19, -2.268]
    yaw: 1.5708
    half: [0.162, 0.418, 0.835]
  target: 1
  via: 0
  route:
  - [-0.031, -1.848]
  - [-0.925, -1.125]
  - [-1.775, 1.675]
- id: vln-029
  kind: vln
  seed: 1448481112
  instruction: head past the purple sofa and stop near the green lamp
  start: [0.987, 0.191, -1.5981]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.945, -1.345]
    yaw: 3.1416
    half: [0.485, 1.023, 0.458]
  - category: armchair
    color: yellow
    centre: [1.55, 1.718]
    yaw: 4.4458
    half: [0.363, 0.386, 0.386]
  - category: bookshelf
    color: black
    centre: [0.122, 2.247]
    yaw: -1.5708
    half: [0.183, 0.47, 0.94]
  - category: lamp
    color: green
    centre: [-2.227, 1.005]
    half: [0.203, 0.203, 0.814]
  - category: table
    color: blue
    centre: [-1.276, -1.693]
    yaw: 4.8948
    half: [0.383, 0.574, 0.359]
  target: 3
  via: 0
  route:
  - [0.987, 0.191]
  - [0.875, -1.175]
  - [-1.425, 1.525]
- id: vln-030
  kind: vln
  seed: 814133117
  instruction: go around the black bookshelf and stop beside the yellow sofa
  start: [-1.319, -1.062, 2.301]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.489, 1.999]
    yaw: -1.5708
    half: [0.431, 0.91, 0.407]
  - category: plant
    color: green
    centre: [-0.259, -0.915]
    yaw: 5.0309
    half: [0.21, 0.21, 0.466]
  - category: table
    color: green
    centre: [0.62, -1.251]
    yaw: 3.4095
    half: [0.429, 0.643, 0.402]
  - category: bookshelf
    color: black
    centre: [2.242, -1.675]
    yaw: 3.1416
    half: [0.188, 0.484, 0.969]
  target: 0
  via: 3
  route:
  - [-1.319, -1.062]
  - [1.825, -0.425]
  - [-1.075, 1.675]
- id: vln-031
  kind: vln
  seed: 1159192026
  instruction: pass the blue plant and wait next to the red armchair
  start: [-1.038, -1.474, -1.1799]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.01, -1.997]
    yaw: 1.5708
    half: [0.433, 0.915, 0.409]
  - category: armchair
    color: red
    centre: [-2.021, 1.532]
    half: [0.409, 0.435, 0.435]
  - category: plant
    color: blue
    centre: [1.257, -0.932]
    yaw: 1.8072
    half: [0.23, 0.23, 0.511]
  - category: tv stand
    color: black
    centre: [0.213, 2.212]
    yaw: -1.5708
    half: [0.218, 0.679, 0.509]
  - category: lamp
    color: grey
    centre: [-0.588, 0.314]
    yaw: -0.2586
    half: [0.219, 0.219, 0.876]
  - category: table
    color: brown
    centre: [0.815, 0.761]
    yaw: 4.3654
    half: [0.379, 0.569, 0.356]
  target: 1
  via: 2
  route:
  - [-1.038, -1.474]
  - [0.175, -0.975]
  - [-0.925, 1.725]
- id: vln-032
  kind: vln
  seed: 1824802985
  instruction: go past the green sofa and stop next to the brown armchair
  start: [-1.566, 1.469, 0.3367]
  obstacles:
  - category: sofa
    color: green
    centre: [1.978, 0.707]
    yaw: 3.1416
    half: [0.452, 0.953, 0.426]
  - category: lamp
    color: brown
    centre: [1.218, -0.491]
    yaw: 0.152
    half: [0.203, 0.203, 0.811]
  - category: table
    color: brown
    centre: [-0.945, 0.136]
    yaw: -0.3339
    half: [0.403, 0.604, 0.377]
  - category: armchair
    color: brown
    centre: [0.063, -2.002]
    yaw: 1.5708
    half: [0.428, 0.455, 0.455]
  - category: tv stand
    color: brown
    centre: [-2.222, -1.769]
    half: [0.208, 0.648, 0.486]
  target: 3
  via: 0
  route:
  - [-1.566, 1.469]
  - [0.675, 0.475]
  - [0.525, -0.975]
- id: vln-033
  kind: vln
  seed: 1412377158
  instruction: go around the red tv stand and stop beside the grey armchair
  start: [-0.942, 1.388, 2.882]
  obstacles:
  - category: sofa
    color: white
    centre: [1.941, 0.537]
    yaw: 3.1416
    half: [0.489, 1.032, 0.462]
  - category: table
    color: orange
    centre: [-1.302, -0.897]
    yaw: 4.542
    half: [0.425, 0.638, 0.399]
  - category: tv stand
    color: red
    centre: [1.722, 2.216]
    yaw: -1.5708
    half: [0.214, 0.665, 0.499]
  - category: bookshelf
    color: purple
    centre: [0.742, -2.255]
    yaw: 1.5708
    half: [0.175, 0.45, 0.9]
  - category: armchair
    color: grey
    centre: [2.065, -1.382]
    yaw: 3.1416
    half: [0.365, 0.388, 0.388]
  target: 4
  via: 2
  route:
  - [-0.942, 1.388]
  - [0.475, 1.325]
  - [1.125, -1.025]
- id: vln-034
  kind: vln
  seed: 389756598
  instruction: go around the black plant and stop beside the black tv stand
  start: [-1.878, -0.853, -0.5086]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.92, -1.997]
    yaw: 1.5708
    half: [0.433, 0.913, 0.409]
  - category: bookshelf
    color: white
    centre: [2.259, 0.117]
    yaw: 3.1416
    half: [0.171, 0.44, 0.881]
  - category: table
    color: white
    centre: [0.54, 1.368]
    yaw: 3.2269
    half: [0.432, 0.648, 0.405]
  - category: plant
    color: black
    centre: [2.194, 1.696]
    yaw: 3.1416
    half: [0.236, 0.236, 0.525]
  - category: tv stand
    color: black
    centre: [-1.316, 2.201]
    yaw: -1.5708
    half: [0.229, 0.711, 0.533]
  - category: lamp
    color: red
    centre: [1.907, -2.237]
    yaw: 1.5708
    half: [0.193, 0.193, 0.772]
  target: 4
  via: 3
  route:
  - [-1.878, -0.853]
  - [1.525, 1.075]
  - [-1.325, 1.375]
- id: vln-035
  kind: vln
  seed: 1517752924
  instruction: walk by the white table, then stop at the green sofa
  start: [-1.444, -1.325, 2.8729]
  obstacles:
  - category: sofa
    color: green
    centre: [0.929, 1.971]
    yaw: -1.5708
    half: [0.459, 0.97, 0.434]
  - category: bookshelf
    color: yellow
    centre: [1.766, -2.255]
    yaw: 1.5708
    half: [0.175, 0.45, 0.901]
  - category: lamp
    color: red
    centre: [-1.77, 2.212]
    yaw: -1.5708
    half: [0.218, 0.218, 0.87]
  - category: table
    color: white
    centre: [-1.484, 1.17]
    yaw: 1.5215
    half: [0.379, 0.568, 0.355]
  - category: tv stand
    color: black
    centre: [-2.213, -0.883]
    half: [0.217, 0.676, 0.507]
  - category: armchair
    color: red
    centre: [0.584, -2.007]
    yaw: 1.5708
    half: [0.423, 0.449, 0.449]
  target: 0
  via: 3
  route:
  - [-1.444, -1.325]
  - [-0.375, 0.325]
  - [1.725, 0.875]
- id: vln-036
  kind: vln
  seed: 79255125
  instruction: go past the brown table and stop next to the grey tv stand
  start: [-1.933, -0.07, -3.0955]
  obstacles:
  - category: sofa
    color: white
    centre: [1.967, -0.389]
    yaw: 3.1416
    half: [0.463, 0.977, 0.437]
  - category: plant
    color: purple
    centre: [1.333, 2.197]
    yaw: -1.5708
    half: [0.233, 0.233, 0.517]
  - category: tv stand
    color: grey
    centre: [-0.144, 2.199]
    yaw: -1.5708
    half: [0.231, 0.719, 0.539]
  - category: bookshelf
    color: orange
    centre: [-2.246, -1.83]
    half: [0.184, 0.474, 0.947]
  - category: table
    color: brown
    centre: [-0.866, 0.829]
    yaw: -0.2647
    half: [0.413, 0.619, 0.387]
  - category: armchair
    color: black
    centre: [0.809, -2.052]
    yaw: 1.5708
    half: [0.378, 0.402, 0.402]
  target: 2
  via: 4
  route:
  - [-1.933, -0.07]
  - [-0.375, -0.725]
  - [0.725, 1.375]
- id: vln-037
  kind: vln
  seed: 1548532686
  instruction: go around the orange lamp and stop beside the orange bookshelf
  start: [-1.22, 0.936, 2.9285]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.26, 1.965]
    yaw: -1.5708
    half: [0.465, 0.982, 0.439]
  - category: lamp
    color: orange
    centre: [2.241, -1.707]
    yaw: 3.1416
    half: [0.189, 0.189, 0.757]
  - category: bookshelf
    color: orange
    centre: [-0.437, -2.239]
    yaw: 1.5708
    half: [0.191, 0.492, 0.984]
  - category: table
    color: grey
    centre: [1.525, -0.571]
    yaw: 4.3491
    half: [0.422, 0.633, 0.395]
  - category: plant
    color: red
    centre: [0.712, -2.184]
    yaw: 1.5708
    half: [0.246, 0.246, 0.547]
  - category: armchair
    color: red
    centre: [-2.058, -0.547]
    half: [0.372, 0.395, 0.395]
  target: 2
  via: 1
  route:
  - [-1.22, 0.936]
  - [1.425, -1.575]
  - [-1.125, -1.525]
- id: vln-038
  kind: vln
  seed: 1886953535
  instruction: go past the yellow armchair and stop next to the black plant
  start: [1.738, 1.646, -1.0517]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.18, -1.984]
    yaw: 1.5708
    half: [0.446, 0.942, 0.422]
  - category: armchair
    color: yellow
    centre: [0.093, -0.563]
    yaw: 3.0529
    half: [0.4, 0.425, 0.425]
  - category: plant
    color: black
    centre: [-2.206, 1.569]
    half: [0.224, 0.224, 0.499]
  - category: bookshelf
    color: red
    centre: [-1.717, -2.256]
    yaw: 1.5708
    half: [0.174, 0.448, 0.896]
  - category: table
    color: grey
    centre: [0.625, 0.726]
    yaw: 3.4462
    half: [0.384, 0.575, 0.36]
  target: 2
  via: 1
  route:
  - [1.738, 1.646]
  - [-1.025, -0.475]
  - [-1.375, 1.325]
- id: vln-039
  kind: vln
  seed: 37165306
  instruction: walk by the brown bookshelf, then stop at the grey sofa
  start: [1.376, -0.314, -3.0428]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.945, -0.779]
    half: [0.485, 1.025, 0.458]
  - category: bookshelf
    color: brown
    centre: [2.24, 1.571]
    yaw: 3.1416
    half: [0.19, 0.488, 0.976]
  - category: plant
    color: black
    centre: [0.448, -0.098]
    yaw: 0.1776
    half: [0.205, 0.205, 0.455]
  - category: armchair
    color: grey
    centre: [0.019, 2.051]
    yaw: -1.5708
    half: [0.379, 0.402, 0.402]
  - category: table
    color: purple
    centre: [-0.582, 0.324]
    yaw: 0.17
    half: [0.395, 0.592, 0.37]
  - category: lamp
    color: grey
    centre: [-1.589, 2.212]
    yaw: -1.5708
    half: [0.218, 0.218, 0.871]
  target: 0
  via: 1
  route:
  - [1.376, -0.314]
  - [1.225, 0.825]
  - [-0.775, -1.275]
- id: vln-040
  kind: vln
  seed: 1443138050
  instruction: head past the yellow sofa and stop near the green bookshelf
  start: [-0.218, -1.493, 1.7982]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.996, -0.015]
    half: [0.434, 0.917, 0.41]
  - category: tv stand
    color: black
    centre: [1.195, 2.216]
    yaw: -1.5708
    half: [0.214, 0.664, 0.498]
  - category: lamp
    color: orange
    centre: [-1.554, 1.528]
    yaw: 4.4491
    half: [0.187, 0.187, 0.747]
  - category: bookshelf
    color: green
    centre: [2.266, 0.905]
    yaw: 3.1416
    half: [0.164, 0.423, 0.845]
  target: 3
  via: 0
  route:
  - [-0.218, -1.493]
  - [-1.925, -1.625]
  - [1.425, 0.775]
- id: vln-041
  kind: vln
  seed: 392486668
  instruction: pass the red sofa and wait next to the grey bookshelf
  start: [-1.793, -0.31, -0.9974]
  obstacles:
  - category: sofa
    color: red
    centre: [2.004, -0.515]
    yaw: 3.1416
    half: [0.426, 0.9, 0.403]
  - category: table
    color: grey
    centre: [-1.699, 1.76]
    yaw: 4.6953
    half: [0.379, 0.568, 0.355]
  - category: bookshelf
    color: grey
    centre: [0.915, -2.252]
    yaw: 1.5708
    half: [0.178, 0.457, 0.914]
  - category: plant
    color: green
    centre: [0.813, -1.162]
    yaw: 0.2981
    half: [0.205, 0.205, 0.456]
  target: 2
  via: 0
  route:
  - [-1.793, -0.31]
  - [0.825, 0.625]
  - [0.075, -1.675]
- id: vln-042
  kind: vln
  seed: 1163385252
  instruction: walk by the grey bookshelf, then stop at the black plant
  start: [0.428, 0.186, -0.0778]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.989, 1.299]
    yaw: 3.1416
    half: [0.441, 0.931, 0.416]
  - category: armchair
    color: green
    centre: [-1.526, -1.849]
    yaw: 3.0904
    half: [0.381, 0.405, 0.405]
  - category: plant
    color: black
    centre: [2.035, -2.193]
    yaw: 1.5708
    half: [0.237, 0.237, 0.527]
  - category: bookshelf
    color: grey
    centre: [-0.25, 2.25]
    yaw: -1.5708
    half: [0.18, 0.463, 0.926]
  - category: tv stand
    color: blue
    centre: [2.22, -0.841]
    yaw: 3.1416
    half: [0.21, 0.653, 0.49]
  target: 2
  via: 3
  route:
  - [0.428, 0.186]
  - [0.275, 1.475]
  - [1.375, -1.425]
- id: vln-043
  kind: vln
  seed: 1596994533
  instruction: go around the blue lamp and stop beside the green sofa
  start: [-1.495, -1.729, 0.8817]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.981, 1.964]
    yaw: -1.5708
    half: [0.466, 0.983, 0.44]
  - category: lamp
    color: blue
    centre: [-0.522, -1.165]
    yaw: 3.4437
    half: [0.214, 0.214, 0.857]
  - category: table
    color: grey
    centre: [0.997, -0.518]
    yaw: -0.391
    half: [0.41, 0.615, 0.384]
  - category: bookshelf
    color: black
    centre: [-2.269, -1.608]
    half: [0.161, 0.415, 0.83]
  - category: tv stand
    color: blue
    centre: [0.92, -2.203]
    yaw: 1.5708
    half: [0.227, 0.707, 0.531]
  - category: plant
    color: blue
    centre: [-2.194, 0.876]
    half: [0.236, 0.236, 0.524]
  target: 0
  via: 1
  route:
  - [-1.495, -1.729]
  - [-0.275, -0.225]
  - [0.425, 0.975]
- id: vln-044
  kind: vln
  seed: 812549590
  instruction: go around the green armchair and stop beside the purple table
  start: [0.769, 0.864, -1.6837]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.339, 2.001]
    yaw: -1.5708
    half: [0.429, 0.906, 0.405]
  - category: bookshelf
    color: black
    centre: [-0.367, -2.267]
    yaw: 1.5708
    half: [0.163, 0.42, 0.841]
  - category: table
    color: purple
    centre: [-0.826, -1.192]
    yaw: 3.3656
    half: [0.384, 0.576, 0.36]
  - category: lamp
    color: brown
    centre: [-0.257, -0.162]
    yaw: 3.1274
    half: [0.217, 0.217, 0.87]
  - category: tv stand
    color: brown
    centre: [-2.227, 0.688]
    half: [0.203, 0.632, 0.474]
  - category: armchair
    color: green
    centre: [1.693, -1.991]
    yaw: 1.5708
    half: [0.439, 0.466, 0.466]
  target: 2
  via: 5
  route:
  - [0.769, 0.864]
  - [0.575, -0.975]
  - [-1.375, -0.125]
- id: vln-045
  kind: vln
  seed: 1978623696
  instruction: head past the grey armchair and stop near the black sofa
  start: [-1.674, 0.471, -0.4262]
  obstacles:
  - category: sofa
    color: black
    centre: [1.948, 0.562]
    yaw: 3.1416
    half: [0.482, 1.017, 0.455]
  - category: armchair
    color: grey
    centre: [-1.416, -2.049]
    yaw: 1.5708
    half: [0.381, 0.405, 0.405]
  - category: lamp
    color: red
    centre: [-0.467, -0.689]
    yaw: 4.4732
    half: [0.184, 0.184, 0.738]
  - category: tv stand
    color: grey
    centre: [-1.208, 2.201]
    yaw: -1.5708
    half: [0.229, 0.711, 0.533]
  - category: bookshelf
    color: orange
    centre: [-2.244, -1.078]
    half: [0.186, 0.478, 0.957]
  - category: table
    color: red
    centre: [-0.497, 0.241]
    yaw: 4.4251
    half: [0.435, 0.652, 0.408]
  target: 0
  via: 1
  route:
  - [-1.674, 0.471]
  - [-0.125, -1.575]
  - [0.825, 0.375]
- id: vln-046
  kind: vln
  seed: 97103104
  instruction: go around the orange sofa and stop beside the yellow table
  start: [1.919, -1.562, -0.5369]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.449, -1.976]
    yaw: 1.5708
    half: [0.454, 0.959, 0.429]
  - category: armchair
    color: blue
    centre: [1.212, 1.121]
    yaw: 2.7778
    half: [0.419, 0.445, 0.445]
  - category: bookshelf
    color: brown
    centre: [-2.27, 0.192]
    half: [0.16, 0.41, 0.821]
  - category: table
    color: yellow
    centre: [-1.163, 0.494]
    yaw: 4.5258
    half: [0.399, 0.598, 0.374]
  target: 3
  via: 0
  route:
  - [1.919, -1.562]
  - [0.325, -1.225]
  - [-0.425, 1.325]
- id: vln-047
  kind: vln
  seed: 1585654578
  instruction: go past the blue plant and stop next to the orange sofa
  start: [-0.515, 0.729, -0.5596]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.328, -1.97]
    yaw: 1.5708
    half: [0.46, 0.97, 0.434]
  - category: tv stand
    color: grey
    centre: [2.192, 1.091]
    yaw: 3.1416
    half: [0.238, 0.739, 0.554]
  - category: table
    color: grey
    centre: [-0.64, -0.412]
    yaw: 3.0591
    half: [0.391, 0.587, 0.367]
  - category: plant
    color: blue
    centre: [-1.457, 1.261]
    yaw: 2.9059
    half: [0.242, 0.242, 0.538]
  target: 0
  via: 3
  route:
  - [-0.515, 0.729]
  - [-0.675, 1.775]
  - [1.875, -1.425]
- id: vln-048
  kind: vln
  seed: 864001787
  instruction: pass the purple tv stand and wait next to the purple armchair
  start: [-1.377, -1.399, 0.6522]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.972, 0.103]
    half: [0.458, 0.967, 0.432]
  - category: armchair
    color: purple
    centre: [-0.108, 1.186]
    yaw: -0.208
    half: [0.422, 0.448, 0.448]
  - category: lamp
    color: green
    centre: [-1.569, 2.245]
    yaw: -1.5708
    half: [0.185, 0.185, 0.741]
  - category: tv stand
    color: purple
    centre: [2.213, 1.21]
    yaw: 3.1416
    half: [0.217, 0.675, 0.507]
  target: 1
  via: 3
  route:
  - [-1.377, -1.399]
  - [1.225, 0.075]
  - [0.925, 1.675]
- id: vln-049
  kind: vln
  seed: 464060673
  instruction: pass the green armchair and wait next to the purple plant
  start: [-0.504, -0.54, 0.9809]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.448, 2.007]
    yaw: -1.5708
    half: [0.423, 0.893, 0.399]
  - category: bookshelf
    color: blue
    centre: [-0.218, -2.247]
    yaw: 1.5708
    half: [0.183, 0.47, 0.94]
  - category: armchair
    color: green
    centre: [-0.812, 0.868]
    yaw: 0.391
    half: [0.372, 0.395, 0.395]
  - category: plant
    color: purple
    centre: [2.211, 0.013]
    yaw: 3.1416
    half: [0.219, 0.219, 0.486]
  target: 3
  via: 2
  route:
  - [-0.504, -0.54]
  - [0.225, 0.225]
  - [1.475, -0.425]
