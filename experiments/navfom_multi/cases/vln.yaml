# Training cases of kind vln (300), drawn like the test cases but from seed 31000: the
# same 5 x 5 m room, furniture rules and task samplers, none of the 110 test cases. Drawn by
#   python -m scenes.protocol.generate --seed 31000 --count 300 --kind vln --out DIR
kind: vln
room: [5.0, 5.0]
cases:
- id: vln-s31000-0000
  kind: vln
  seed: 1258930975
  instruction: pass the brown lamp and wait next to the grey plant
  start: [1.315, -0.704, 1.0571]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.313, -1.958]
    yaw: 1.5708
    half: [0.472, 0.997, 0.446]
  - category: bookshelf
    color: purple
    centre: [1.755, -2.264]
    yaw: 1.5708
    half: [0.166, 0.427, 0.854]
  - category: table
    color: purple
    centre: [-0.282, 0.577]
    yaw: 4.9448
    half: [0.426, 0.639, 0.399]
  - category: lamp
    color: brown
    centre: [2.228, 0.788]
    yaw: 3.1416
    half: [0.202, 0.202, 0.809]
  - category: plant
    color: grey
    centre: [-0.451, 1.534]
    yaw: -0.3812
    half: [0.228, 0.228, 0.506]
  target: 4
  via: 3
  route:
  - [1.315, -0.704]
  - [1.575, 1.325]
  - [-1.325, 1.575]
- id: vln-s31000-0001
  kind: vln
  seed: 1227217634
  instruction: walk by the brown tv stand, then stop at the black lamp
  start: [1.782, 0.174, -0.7189]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.971, 0.371]
    half: [0.459, 0.969, 0.433]
  - category: tv stand
    color: brown
    centre: [1.537, 2.227]
    yaw: -1.5708
    half: [0.203, 0.63, 0.473]
  - category: armchair
    color: green
    centre: [0.646, 1.198]
    yaw: 4.9924
    half: [0.36, 0.383, 0.383]
  - category: table
    color: green
    centre: [-0.533, 0.643]
    yaw: 3.4013
    half: [0.377, 0.566, 0.354]
  - category: lamp
    color: black
    centre: [-0.701, -0.713]
    yaw: 3.0897
    half: [0.194, 0.194, 0.775]
  target: 4
  via: 1
  route:
  - [1.782, 0.174]
  - [1.825, 1.425]
  - [-0.525, -1.575]
- id: vln-s31000-0002
  kind: vln
  seed: 1084823455
  instruction: pass the green sofa and wait next to the black armchair
  start: [1.907, 1.64, -0.7201]
  obstacles:
  - category: sofa
    color: green
    centre: [0.655, -1.952]
    yaw: 1.5708
    half: [0.478, 1.01, 0.452]
  - category: tv stand
    color: black
    centre: [-0.175, 2.204]
    yaw: -1.5708
    half: [0.226, 0.702, 0.527]
  - category: armchair
    color: black
    centre: [-2.018, 0.453]
    half: [0.412, 0.438, 0.438]
  - category: plant
    color: brown
    centre: [1.359, 0.188]
    yaw: 0.3644
    half: [0.208, 0.208, 0.462]
  - category: lamp
    color: orange
    centre: [2.233, 0.321]
    yaw: 3.1416
    half: [0.197, 0.197, 0.789]
  target: 2
  via: 0
  route:
  - [1.907, 1.64]
  - [-1.025, -1.725]
  - [-0.975, 1.175]
- id: vln-s31000-0003
  kind: vln
  seed: 218562819
  instruction: go past the blue armchair and stop next to the green lamp
  start: [-1.472, 1.554, -1.9031]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.341, -1.972]
    yaw: 1.5708
    half: [0.458, 0.967, 0.432]
  - category: bookshelf
    color: green
    centre: [0.334, 2.266]
    yaw: -1.5708
    half: [0.164, 0.421, 0.842]
  - category: plant
    color: grey
    centre: [-2.226, -1.793]
    half: [0.204, 0.204, 0.454]
  - category: lamp
    color: green
    centre: [-0.408, -2.211]
    yaw: 1.5708
    half: [0.219, 0.219, 0.875]
  - category: armchair
    color: blue
    centre: [1.534, -0.79]
    yaw: 4.4892
    half: [0.425, 0.451, 0.451]
  - category: table
    color: green
    centre: [0.469, 0.942]
    yaw: 1.3449
    half: [0.364, 0.546, 0.341]
  target: 3
  via: 4
  route:
  - [-1.472, 1.554]
  - [0.175, -0.875]
  - [-1.225, -1.775]
- id: vln-s31000-0004
  kind: vln
  seed: 961091518
  instruction: go past the purple table and stop next to the purple bookshelf
  start: [0.945, -1.573, 2.0108]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.983, 1.428]
    half: [0.447, 0.943, 0.422]
  - category: table
    color: purple
    centre: [-0.929, -0.28]
    yaw: -0.3479
    half: [0.419, 0.629, 0.393]
  - category: plant
    color: brown
    centre: [-0.096, 1.26]
    yaw: 2.9579
    half: [0.221, 0.221, 0.49]
  - category: tv stand
    color: red
    centre: [0.157, 2.212]
    yaw: -1.5708
    half: [0.218, 0.677, 0.508]
  - category: bookshelf
    color: purple
    centre: [1.525, 2.24]
    yaw: -1.5708
    half: [0.19, 0.487, 0.975]
  target: 4
  via: 1
  route:
  - [0.945, -1.573]
  - [0.025, -1.125]
  - [0.725, 1.425]
- id: vln-s31000-0005
  kind: vln
  seed: 632094806
  instruction: go past the yellow tv stand and stop next to the green armchair
  start: [-1.928, -0.285, 0.3878]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.995, -1.487]
    yaw: 3.1416
    half: [0.435, 0.918, 0.411]
  - category: lamp
    color: orange
    centre: [-1.204, -1.206]
    yaw: 4.6046
    half: [0.181, 0.181, 0.724]
  - category: armchair
    color: green
    centre: [1.256, 0.465]
    yaw: 1.5735
    half: [0.383, 0.407, 0.407]
  - category: plant
    color: red
    centre: [-2.19, -1.497]
    half: [0.24, 0.24, 0.533]
  - category: table
    color: white
    centre: [-0.455, 1.556]
    yaw: 1.2615
    half: [0.438, 0.657, 0.411]
  - category: tv stand
    color: yellow
    centre: [-2.201, 1.705]
    half: [0.229, 0.713, 0.535]
  target: 2
  via: 5
  route:
  - [-1.928, -0.285]
  - [-1.275, 0.525]
  - [0.175, 0.425]
- id: vln-s31000-0006
  kind: vln
  seed: 2131789025
  instruction: walk by the grey lamp, then stop at the purple bookshelf
  start: [1.431, -1.204, 1.0762]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.172, 1.999]
    yaw: -1.5708
    half: [0.431, 0.909, 0.407]
  - category: bookshelf
    color: purple
    centre: [-2.239, -1.119]
    half: [0.191, 0.491, 0.983]
  - category: tv stand
    color: green
    centre: [1.596, -2.191]
    yaw: 1.5708
    half: [0.239, 0.742, 0.557]
  - category: lamp
    color: grey
    centre: [0.645, -0.855]
    yaw: 2.8207
    half: [0.188, 0.188, 0.752]
  - category: plant
    color: red
    centre: [-2.128, 2.213]
    yaw: -1.5708
    half: [0.217, 0.217, 0.482]
  target: 1
  via: 3
  route:
  - [1.431, -1.204]
  - [0.925, -0.025]
  - [-1.375, -1.125]
- id: vln-s31000-0007
  kind: vln
  seed: 496962488
  instruction: go past the red armchair and stop next to the black plant
  start: [-0.916, 1.401, -1.6402]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.957, 0.223]
    half: [0.473, 0.999, 0.447]
  - category: plant
    color: black
    centre: [-1.631, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.469]
  - category: armchair
    color: red
    centre: [-0.311, -0.447]
    yaw: 3.314
    half: [0.422, 0.448, 0.448]
  - category: lamp
    color: brown
    centre: [-0.479, 0.665]
    yaw: 3.5095
    half: [0.186, 0.186, 0.744]
  - category: tv stand
    color: grey
    centre: [2.221, -0.872]
    yaw: 3.1416
    half: [0.209, 0.65, 0.487]
  target: 1
  via: 2
  route:
  - [-0.916, 1.401]
  - [0.425, 0.525]
  - [-1.225, -1.425]
- id: vln-s31000-0008
  kind: vln
  seed: 251394318
  instruction: walk by the orange armchair, then stop at the orange sofa
  start: [1.238, 0.757, -2.3048]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.92, -1.972]
    yaw: 1.5708
    half: [0.458, 0.968, 0.433]
  - category: plant
    color: brown
    centre: [-1.929, 2.184]
    yaw: -1.5708
    half: [0.246, 0.246, 0.547]
  - category: armchair
    color: orange
    centre: [-0.362, 1.998]
    yaw: -1.5708
    half: [0.432, 0.459, 0.459]
  - category: tv stand
    color: brown
    centre: [-2.22, -0.482]
    half: [0.21, 0.654, 0.491]
  target: 0
  via: 2
  route:
  - [1.238, 0.757]
  - [-1.525, 1.375]
  - [0.275, -0.875]
- id: vln-s31000-0009
  kind: vln
  seed: 1289064160
  instruction: pass the black armchair and wait next to the purple sofa
  start: [-1.609, 0.372, 2.4073]
  obstacles:
  - category: sofa
    color: purple
    centre: [2.015, 1.503]
    yaw: 3.1416
    half: [0.415, 0.876, 0.392]
  - category: tv stand
    color: green
    centre: [-0.102, -2.226]
    yaw: 1.5708
    half: [0.204, 0.634, 0.476]
  - category: plant
    color: green
    centre: [2.2, 0.185]
    yaw: 3.1416
    half: [0.23, 0.23, 0.511]
  - category: bookshelf
    color: green
    centre: [1.573, -2.261]
    yaw: 1.5708
    half: [0.169, 0.435, 0.87]
  - category: armchair
    color: black
    centre: [0.642, -1.414]
    yaw: 0.0837
    half: [0.364, 0.386, 0.386]
  - category: lamp
    color: white
    centre: [1.184, 0.418]
    yaw: 1.4925
    half: [0.213, 0.213, 0.854]
  target: 0
  via: 4
  route:
  - [-1.609, 0.372]
  - [1.775, -1.025]
  - [0.925, 1.875]
- id: vln-s31000-0010
  kind: vln
  seed: 253323628
  instruction: pass the purple lamp and wait next to the brown sofa
  start: [-0.968, -0.423, 2.7115]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.432, 2.003]
    yaw: -1.5708
    half: [0.427, 0.901, 0.403]
  - category: tv stand
    color: yellow
    centre: [2.205, -0.035]
    yaw: 3.1416
    half: [0.225, 0.701, 0.526]
  - category: plant
    color: red
    centre: [-1.929, -1.374]
    yaw: -0.3034
    half: [0.23, 0.23, 0.512]
  - category: lamp
    color: purple
    centre: [-0.41, -1.277]
    yaw: 0.3129
    half: [0.218, 0.218, 0.872]
  target: 0
  via: 3
  route:
  - [-0.968, -0.423]
  - [0.375, -1.775]
  - [0.375, 1.025]
- id: vln-s31000-0011
  kind: vln
  seed: 689829190
  instruction: go around the red plant and stop beside the yellow armchair
  start: [-0.963, 1.167, -1.4701]
  obstacles:
  - category: sofa
    color: white
    centre: [1.971, 0.627]
    yaw: 3.1416
    half: [0.459, 0.97, 0.434]
  - category: table
    color: blue
    centre: [0.521, 0.631]
    yaw: 4.4771
    half: [0.414, 0.622, 0.389]
  - category: armchair
    color: yellow
    centre: [2.039, -1.085]
    yaw: 3.1416
    half: [0.391, 0.416, 0.416]
  - category: plant
    color: red
    centre: [-1.347, -1.319]
    yaw: 1.4181
    half: [0.244, 0.244, 0.542]
  target: 2
  via: 3
  route:
  - [-0.963, 1.167]
  - [-1.675, -0.475]
  - [0.975, -0.525]
- id: vln-s31000-0012
  kind: vln
  seed: 14468901
  instruction: walk by the purple table, then stop at the green tv stand
  start: [0.753, -0.123, -2.1908]
  obstacles:
  - category: sofa
    color: green
    centre: [1.974, 0.98]
    yaw: 3.1416
    half: [0.456, 0.962, 0.43]
  - category: lamp
    color: blue
    centre: [2.23, -0.835]
    yaw: 3.1416
    half: [0.2, 0.2, 0.799]
  - category: tv stand
    color: green
    centre: [-2.21, -1.406]
    half: [0.22, 0.683, 0.513]
  - category: table
    color: purple
    centre: [-0.406, 0.542]
    yaw: 5.0673
    half: [0.379, 0.568, 0.355]
  - category: plant
    color: brown
    centre: [-1.931, 2.192]
    yaw: -1.5708
    half: [0.238, 0.238, 0.53]
  target: 2
  via: 3
  route:
  - [0.753, -0.123]
  - [-0.875, 1.675]
  - [-1.425, -0.975]
- id: vln-s31000-0013
  kind: vln
  seed: 1998495618
  instruction: head past the green lamp and stop near the purple armchair
  start: [-1.091, -0.443, -2.2923]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.048, -1.997]
    yaw: 1.5708
    half: [0.433, 0.914, 0.409]
  - category: armchair
    color: purple
    centre: [1.98, -2.045]
    yaw: 1.5708
    half: [0.385, 0.409, 0.409]
  - category: lamp
    color: green
    centre: [2.237, -0.948]
    yaw: 3.1416
    half: [0.193, 0.193, 0.774]
  - category: plant
    color: blue
    centre: [0.536, 2.207]
    yaw: -1.5708
    half: [0.223, 0.223, 0.497]
  - category: tv stand
    color: blue
    centre: [2.19, 0.107]
    yaw: 3.1416
    half: [0.24, 0.747, 0.56]
  - category: table
    color: red
    centre: [-0.447, 1.631]
    yaw: -0.186
    half: [0.389, 0.584, 0.365]
  target: 1
  via: 2
  route:
  - [-1.091, -0.443]
  - [1.275, -0.725]
  - [1.525, -1.175]
- id: vln-s31000-0014
  kind: vln
  seed: 345009915
  instruction: head past the green armchair and stop near the blue lamp
  start: [1.419, -1.694, -2.8937]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.99, 1.398]
    yaw: 3.1416
    half: [0.44, 0.928, 0.415]
  - category: bookshelf
    color: brown
    centre: [0.443, -2.255]
    yaw: 1.5708
    half: [0.175, 0.449, 0.898]
  - category: armchair
    color: green
    centre: [-0.766, 0.192]
    yaw: -0.3939
    half: [0.417, 0.443, 0.443]
  - category: lamp
    color: blue
    centre: [-2.241, -1.199]
    half: [0.189, 0.189, 0.757]
  target: 3
  via: 2
  route:
  - [1.419, -1.694]
  - [-0.975, -1.025]
  - [-1.625, -1.775]
- id: vln-s31000-0015
  kind: vln
  seed: 1810287571
  instruction: go past the white bookshelf and stop next to the blue tv stand
  start: [-1.085, 1.525, -1.0861]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.008, -0.282]
    half: [0.422, 0.89, 0.398]
  - category: bookshelf
    color: white
    centre: [0.242, -2.246]
    yaw: 1.5708
    half: [0.184, 0.472, 0.944]
  - category: plant
    color: white
    centre: [-1.942, 2.217]
    yaw: -1.5708
    half: [0.213, 0.213, 0.474]
  - category: tv stand
    color: blue
    centre: [2.22, 0.582]
    yaw: 3.1416
    half: [0.21, 0.654, 0.49]
  target: 3
  via: 1
  route:
  - [-1.085, 1.525]
  - [0.125, -1.225]
  - [1.425, 0.175]
- id: vln-s31000-0016
  kind: vln
  seed: 1627508274
  instruction: walk by the purple sofa, then stop at the grey tv stand
  start: [1.932, 1.697, -1.4448]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.146, -1.975]
    yaw: 1.5708
    half: [0.455, 0.96, 0.429]
  - category: tv stand
    color: grey
    centre: [0.723, -2.219]
    yaw: 1.5708
    half: [0.211, 0.656, 0.492]
  - category: plant
    color: green
    centre: [-1.148, 2.201]
    yaw: -1.5708
    half: [0.229, 0.229, 0.51]
  - category: armchair
    color: brown
    centre: [-0.276, -0.608]
    yaw: 0.1262
    half: [0.44, 0.467, 0.467]
  - category: lamp
    color: black
    centre: [2.248, 0.906]
    yaw: 3.1416
    half: [0.182, 0.182, 0.727]
  - category: bookshelf
    color: blue
    centre: [-2.248, 1.337]
    half: [0.182, 0.468, 0.936]
  target: 1
  via: 0
  route:
  - [1.932, 1.697]
  - [-1.475, -0.725]
  - [1.625, -1.575]
- id: vln-s31000-0017
  kind: vln
  seed: 799844281
  instruction: go past the green armchair and stop next to the white lamp
  start: [0.58, -0.129, 0.971]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.939, 0.909]
    yaw: 3.1416
    half: [0.491, 1.037, 0.464]
  - category: plant
    color: yellow
    centre: [-0.204, -2.183]
    yaw: 1.5708
    half: [0.247, 0.247, 0.55]
  - category: bookshelf
    color: yellow
    centre: [-1.074, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.969]
  - category: table
    color: green
    centre: [-0.906, 0.788]
    yaw: 4.3749
    half: [0.374, 0.562, 0.351]
  - category: armchair
    color: green
    centre: [-1.994, -0.617]
    half: [0.436, 0.463, 0.463]
  - category: lamp
    color: white
    centre: [-1.504, 2.231]
    yaw: -1.5708
    half: [0.199, 0.199, 0.795]
  target: 5
  via: 4
  route:
  - [0.58, -0.129]
  - [-1.025, -1.475]
  - [-0.725, 1.675]
- id: vln-s31000-0018
  kind: vln
  seed: 1029780304
  instruction: head past the black table and stop near the purple armchair
  start: [0.721, -1.248, 0.6987]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.168, 1.973]
    yaw: -1.5708
    half: [0.457, 0.965, 0.432]
  - category: table
    color: black
    centre: [-1.712, -1.481]
    yaw: 4.7197
    half: [0.367, 0.551, 0.344]
  - category: lamp
    color: blue
    centre: [2.242, 1.087]
    yaw: 3.1416
    half: [0.188, 0.188, 0.752]
  - category: bookshelf
    color: white
    centre: [-1.628, -2.255]
    yaw: 1.5708
    half: [0.175, 0.449, 0.898]
  - category: armchair
    color: purple
    centre: [-2.028, -0.38]
    half: [0.402, 0.427, 0.427]
  target: 4
  via: 1
  route:
  - [0.721, -1.248]
  - [-0.475, -1.325]
  - [-1.875, 0.575]
- id: vln-s31000-0019
  kind: vln
  seed: 29760257
  instruction: walk by the grey lamp, then stop at the green tv stand
  start: [0.132, -0.101, 0.6051]
  obstacles:
  - category: sofa
    color: green
    centre: [1.955, 0.814]
    yaw: 3.1416
    half: [0.475, 1.002, 0.448]
  - category: lamp
    color: grey
    centre: [0.883, -0.074]
    yaw: 0.0369
    half: [0.215, 0.215, 0.859]
  - category: table
    color: grey
    centre: [-1.468, 0.76]
    yaw: 4.4571
    half: [0.436, 0.655, 0.409]
  - category: tv stand
    color: green
    centre: [-1.518, 2.226]
    yaw: -1.5708
    half: [0.204, 0.633, 0.475]
  target: 3
  via: 1
  route:
  - [0.132, -0.101]
  - [1.275, -0.925]
  - [-0.425, 1.525]
- id: vln-s31000-0020
  kind: vln
  seed: 985442381
  instruction: walk by the purple tv stand, then stop at the grey table
  start: [1.73, -1.404, 1.9874]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.958, -0.521]
    half: [0.472, 0.996, 0.446]
  - category: lamp
    color: white
    centre: [2.217, 0.938]
    yaw: 3.1416
    half: [0.213, 0.213, 0.852]
  - category: table
    color: grey
    centre: [-0.636, 0.891]
    yaw: -0.0646
    half: [0.405, 0.608, 0.38]
  - category: armchair
    color: purple
    centre: [0.926, 1.383]
    yaw: 1.2049
    half: [0.437, 0.464, 0.464]
  - category: tv stand
    color: purple
    centre: [-1.522, -2.224]
    yaw: 1.5708
    half: [0.206, 0.641, 0.481]
  target: 2
  via: 4
  route:
  - [1.73, -1.404]
  - [-0.825, -1.375]
  - [-0.275, -0.325]
- id: vln-s31000-0021
  kind: vln
  seed: 446148661
  instruction: head past the blue table and stop near the orange sofa
  start: [1.47, -1.531, -2.5808]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.984, -0.216]
    half: [0.446, 0.941, 0.421]
  - category: bookshelf
    color: white
    centre: [1.454, -2.262]
    yaw: 1.5708
    half: [0.168, 0.432, 0.865]
  - category: tv stand
    color: purple
    centre: [-1.451, 2.183]
    yaw: -1.5708
    half: [0.247, 0.769, 0.577]
  - category: lamp
    color: purple
    centre: [0.143, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.831]
  - category: table
    color: blue
    centre: [1.36, 0.434]
    yaw: 4.6601
    half: [0.402, 0.604, 0.377]
  target: 0
  via: 4
  route:
  - [1.47, -1.531]
  - [0.375, -0.675]
  - [-0.975, -0.275]
- id: vln-s31000-0022
  kind: vln
  seed: 1381159978
  instruction: pass the yellow tv stand and wait next to the purple bookshelf
  start: [1.208, -0.797, 0.5704]
  obstacles:
  - category: sofa
    color: green
    centre: [1.992, 1.12]
    yaw: 3.1416
    half: [0.438, 0.925, 0.414]
  - category: bookshelf
    color: purple
    centre: [-2.272, -1.772]
    half: [0.158, 0.406, 0.812]
  - category: armchair
    color: green
    centre: [0.417, 0.653]
    yaw: 3.1312
    half: [0.421, 0.447, 0.447]
  - category: tv stand
    color: yellow
    centre: [-1.092, 2.217]
    yaw: -1.5708
    half: [0.213, 0.664, 0.498]
  target: 1
  via: 3
  route:
  - [1.208, -0.797]
  - [-1.675, 1.225]
  - [-1.575, -1.075]
- id: vln-s31000-0023
  kind: vln
  seed: 434391538
  instruction: go past the green bookshelf and stop next to the purple sofa
  start: [0.954, 1.009, -1.8084]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.205, -1.937]
    yaw: 1.5708
    half: [0.493, 1.041, 0.466]
  - category: armchair
    color: red
    centre: [0.674, 2.023]
    yaw: -1.5708
    half: [0.407, 0.433, 0.433]
  - category: table
    color: blue
    centre: [0.36, -0.419]
    yaw: 4.586
    half: [0.394, 0.591, 0.369]
  - category: plant
    color: blue
    centre: [2.188, 0.928]
    yaw: 3.1416
    half: [0.242, 0.242, 0.539]
  - category: bookshelf
    color: green
    centre: [-2.239, 1.624]
    half: [0.191, 0.492, 0.985]
  target: 0
  via: 4
  route:
  - [0.954, 1.009]
  - [-1.725, 0.525]
  - [-1.075, -0.975]
- id: vln-s31000-0024
  kind: vln
  seed: 1690653723
  instruction: head past the white table and stop near the black tv stand
  start: [-0.883, -0.755, 2.4699]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.993, 0.906]
    yaw: 3.1416
    half: [0.437, 0.923, 0.413]
  - category: tv stand
    color: black
    centre: [1.219, 2.22]
    yaw: -1.5708
    half: [0.21, 0.654, 0.491]
  - category: armchair
    color: purple
    centre: [-0.895, -2.056]
    yaw: 1.5708
    half: [0.374, 0.397, 0.397]
  - category: bookshelf
    color: black
    centre: [-2.243, -1.117]
    half: [0.187, 0.481, 0.962]
  - category: table
    color: white
    centre: [0.886, 0.945]
    yaw: 3.3052
    half: [0.363, 0.544, 0.34]
  target: 1
  via: 4
  route:
  - [-0.883, -0.755]
  - [-0.025, 0.725]
  - [-0.125, 1.925]
- id: vln-s31000-0025
  kind: vln
  seed: 1813018256
  instruction: walk by the purple bookshelf, then stop at the brown plant
  start: [-1.766, 0.656, 2.2477]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.229, 1.963]
    yaw: -1.5708
    half: [0.467, 0.985, 0.441]
  - category: tv stand
    color: white
    centre: [2.188, 1.132]
    yaw: 3.1416
    half: [0.242, 0.754, 0.566]
  - category: bookshelf
    color: purple
    centre: [1.726, -2.243]
    yaw: 1.5708
    half: [0.187, 0.481, 0.963]
  - category: lamp
    color: orange
    centre: [-2.226, 1.398]
    half: [0.204, 0.204, 0.815]
  - category: plant
    color: brown
    centre: [0.431, -1.883]
    yaw: 5.0703
    half: [0.22, 0.22, 0.488]
  target: 4
  via: 2
  route:
  - [-1.766, 0.656]
  - [1.925, -1.475]
  - [-0.275, -1.375]
- id: vln-s31000-0026
  kind: vln
  seed: 43001410
  instruction: go past the grey table and stop next to the grey lamp
  start: [0.702, -0.326, 1.4622]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.415, 2.019]
    yaw: -1.5708
    half: [0.411, 0.868, 0.388]
  - category: table
    color: grey
    centre: [1.242, -1.405]
    yaw: 1.523
    half: [0.37, 0.555, 0.347]
  - category: armchair
    color: yellow
    centre: [-0.192, 1.648]
    yaw: 2.748
    half: [0.42, 0.447, 0.447]
  - category: lamp
    color: grey
    centre: [-1.798, 1.61]
    yaw: 1.6269
    half: [0.21, 0.21, 0.84]
  target: 3
  via: 1
  route:
  - [0.702, -0.326]
  - [-0.175, -1.775]
  - [-1.175, 1.075]
- id: vln-s31000-0027
  kind: vln
  seed: 647600855
  instruction: pass the brown lamp and wait next to the red table
  start: [1.755, 1.751, -2.2064]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.288, 1.978]
    yaw: -1.5708
    half: [0.452, 0.955, 0.427]
  - category: bookshelf
    color: grey
    centre: [-2.248, 0.153]
    half: [0.182, 0.468, 0.937]
  - category: tv stand
    color: green
    centre: [2.205, -0.472]
    yaw: 3.1416
    half: [0.225, 0.699, 0.524]
  - category: table
    color: red
    centre: [0.061, -0.944]
    yaw: 2.7866
    half: [0.388, 0.582, 0.364]
  - category: lamp
    color: brown
    centre: [-2.241, 1.389]
    half: [0.189, 0.189, 0.755]
  - category: plant
    color: brown
    centre: [2.199, -1.518]
    yaw: 3.1416
    half: [0.231, 0.231, 0.513]
  target: 3
  via: 4
  route:
  - [1.755, 1.751]
  - [-1.375, 1.575]
  - [-1.075, -1.725]
- id: vln-s31000-0028
  kind: vln
  seed: 352930805
  instruction: pass the white plant and wait next to the purple bookshelf
  start: [1.402, 1.759, -0.8375]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.764, -1.947]
    yaw: 1.5708
    half: [0.483, 1.019, 0.456]
  - category: plant
    color: white
    centre: [-1.873, 0.385]
    yaw: -0.1338
    half: [0.214, 0.214, 0.475]
  - category: table
    color: white
    centre: [0.255, 0.538]
    yaw: 1.4841
    half: [0.433, 0.649, 0.406]
  - category: bookshelf
    color: purple
    centre: [-1.669, 2.244]
    yaw: -1.5708
    half: [0.186, 0.479, 0.958]
  target: 3
  via: 1
  route:
  - [1.402, 1.759]
  - [-1.025, 0.425]
  - [-0.825, 1.675]
- id: vln-s31000-0029
  kind: vln
  seed: 1523775893
  instruction: go around the grey sofa and stop beside the orange table
  start: [-1.877, 1.563, -1.4788]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.98, -0.617]
    half: [0.45, 0.95, 0.425]
  - category: tv stand
    color: red
    centre: [2.227, -0.775]
    yaw: 3.1416
    half: [0.203, 0.633, 0.475]
  - category: table
    color: orange
    centre: [1.1, 0.036]
    yaw: 0.0037
    half: [0.427, 0.641, 0.401]
  - category: armchair
    color: purple
    centre: [2.058, 1.246]
    yaw: 3.1416
    half: [0.372, 0.395, 0.395]
  - category: plant
    color: black
    centre: [1.289, -1.707]
    yaw: 1.6994
    half: [0.207, 0.207, 0.461]
  target: 2
  via: 0
  route:
  - [-1.877, 1.563]
  - [-0.775, 0.425]
  - [0.475, -1.125]
- id: vln-s31000-0030
  kind: vln
  seed: 1454285778
  instruction: walk by the purple bookshelf, then stop at the brown plant
  start: [-1.94, 1.831, 2.0209]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.937, -0.391]
    half: [0.493, 1.04, 0.465]
  - category: bookshelf
    color: purple
    centre: [2.259, -1.366]
    yaw: 3.1416
    half: [0.171, 0.441, 0.882]
  - category: plant
    color: brown
    centre: [0.575, 0.919]
    yaw: 3.0444
    half: [0.229, 0.229, 0.509]
  - category: tv stand
    color: purple
    centre: [-0.365, -2.19]
    yaw: 1.5708
    half: [0.24, 0.746, 0.559]
  target: 2
  via: 1
  route:
  - [-1.94, 1.831]
  - [1.275, -1.225]
  - [-0.175, 1.175]
- id: vln-s31000-0031
  kind: vln
  seed: 266133557
  instruction: go past the blue plant and stop next to the blue armchair
  start: [1.565, -1.17, 3.0909]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.988, 0.326]
    half: [0.442, 0.933, 0.417]
  - category: plant
    color: blue
    centre: [-0.392, -2.194]
    yaw: 1.5708
    half: [0.236, 0.236, 0.524]
  - category: armchair
    color: blue
    centre: [0.538, 1.145]
    yaw: 3.0404
    half: [0.434, 0.461, 0.461]
  - category: bookshelf
    color: purple
    centre: [0.968, -2.245]
    yaw: 1.5708
    half: [0.185, 0.476, 0.952]
  - category: table
    color: white
    centre: [-0.778, -1.478]
    yaw: 4.8713
    half: [0.363, 0.545, 0.34]
  - category: lamp
    color: blue
    centre: [1.238, -0.082]
    yaw: 1.8385
    half: [0.205, 0.205, 0.82]
  target: 2
  via: 1
  route:
  - [1.565, -1.17]
  - [0.475, -1.525]
  - [-0.425, 1.775]
- id: vln-s31000-0032
  kind: vln
  seed: 1899953252
  instruction: go past the white table and stop next to the white sofa
  start: [0.341, -1.64, 2.3744]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.64, 1.982]
    yaw: -1.5708
    half: [0.448, 0.945, 0.423]
  - category: lamp
    color: grey
    centre: [-1.873, -1.749]
    yaw: 1.2073
    half: [0.18, 0.18, 0.721]
  - category: armchair
    color: grey
    centre: [-0.746, -1.996]
    yaw: 1.5708
    half: [0.434, 0.462, 0.462]
  - category: table
    color: white
    centre: [1.409, -0.921]
    yaw: 3.2191
    half: [0.433, 0.65, 0.406]
  - category: bookshelf
    color: brown
    centre: [-2.269, -0.768]
    half: [0.161, 0.415, 0.83]
  target: 0
  via: 3
  route:
  - [0.341, -1.64]
  - [0.075, -0.275]
  - [0.625, 0.975]
- id: vln-s31000-0033
  kind: vln
  seed: 1691648966
  instruction: pass the black tv stand and wait next to the blue sofa
  start: [0.824, 1.467, -2.6371]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.022, -1.383]
    half: [0.408, 0.861, 0.385]
  - category: table
    color: white
    centre: [0.136, 0.174]
    yaw: 3.4896
    half: [0.363, 0.544, 0.34]
  - category: tv stand
    color: black
    centre: [0.478, -2.215]
    yaw: 1.5708
    half: [0.215, 0.669, 0.502]
  - category: lamp
    color: red
    centre: [1.343, -0.716]
    yaw: 1.2554
    half: [0.192, 0.192, 0.768]
  - category: bookshelf
    color: yellow
    centre: [-2.257, 1.286]
    half: [0.173, 0.446, 0.892]
  target: 0
  via: 2
  route:
  - [0.824, 1.467]
  - [1.625, -1.675]
  - [-1.025, -1.625]
- id: vln-s31000-0034
  kind: vln
  seed: 1288234095
  instruction: go past the white bookshelf and stop next to the blue tv stand
  start: [-0.457, 1.796, 0.2342]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.957, 0.417]
    yaw: 3.1416
    half: [0.473, 0.999, 0.447]
  - category: bookshelf
    color: white
    centre: [-2.247, 0.264]
    half: [0.183, 0.471, 0.942]
  - category: tv stand
    color: blue
    centre: [-1.519, -2.208]
    yaw: 1.5708
    half: [0.222, 0.692, 0.519]
  - category: armchair
    color: black
    centre: [-0.535, -1.021]
    yaw: 3.0632
    half: [0.42, 0.446, 0.446]
  - category: lamp
    color: yellow
    centre: [-0.567, 0.893]
    yaw: 1.7533
    half: [0.208, 0.208, 0.832]
  target: 2
  via: 1
  route:
  - [-0.457, 1.796]
  - [-1.375, -0.175]
  - [-1.825, -1.375]
- id: vln-s31000-0035
  kind: vln
  seed: 1635442488
  instruction: head past the orange bookshelf and stop near the blue sofa
  start: [-1.192, -0.776, 3.037]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.967, -1.402]
    yaw: 3.1416
    half: [0.463, 0.978, 0.437]
  - category: bookshelf
    color: orange
    centre: [-2.254, 0.079]
    half: [0.176, 0.452, 0.904]
  - category: table
    color: brown
    centre: [-0.701, -1.74]
    yaw: 1.7053
    half: [0.435, 0.653, 0.408]
  - category: tv stand
    color: brown
    centre: [1.501, 2.191]
    yaw: -1.5708
    half: [0.239, 0.743, 0.557]
  target: 0
  via: 1
  route:
  - [-1.192, -0.776]
  - [-1.275, 0.675]
  - [0.925, -0.125]
- id: vln-s31000-0036
  kind: vln
  seed: 1468856748
  instruction: head past the orange plant and stop near the black lamp
  start: [-0.112, -0.062, -1.9897]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.01, 0.55]
    yaw: 3.1416
    half: [0.42, 0.887, 0.397]
  - category: bookshelf
    color: green
    centre: [2.251, -1.766]
    yaw: 3.1416
    half: [0.179, 0.459, 0.919]
  - category: tv stand
    color: white
    centre: [-2.187, 1.216]
    half: [0.243, 0.755, 0.566]
  - category: plant
    color: orange
    centre: [0.246, -1.674]
    yaw: 0.1698
    half: [0.211, 0.211, 0.469]
  - category: armchair
    color: yellow
    centre: [-1.327, 2.019]
    yaw: -1.5708
    half: [0.411, 0.437, 0.437]
  - category: lamp
    color: black
    centre: [-2.247, -1.904]
    half: [0.183, 0.183, 0.73]
  target: 5
  via: 3
  route:
  - [-0.112, -0.062]
  - [1.275, -1.925]
  - [-1.425, -1.475]
- id: vln-s31000-0037
  kind: vln
  seed: 1418929746
  instruction: pass the white table and wait next to the red lamp
  start: [-1.897, 0.761, 2.4575]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.99, -0.62]
    yaw: 3.1416
    half: [0.44, 0.928, 0.415]
  - category: plant
    color: green
    centre: [-2.218, 2.154]
    half: [0.212, 0.212, 0.47]
  - category: lamp
    color: red
    centre: [0.859, -0.956]
    yaw: 1.5086
    half: [0.183, 0.183, 0.731]
  - category: table
    color: white
    centre: [-1.226, -0.589]
    yaw: 3.101
    half: [0.439, 0.658, 0.411]
  target: 2
  via: 3
  route:
  - [-1.897, 0.761]
  - [-0.175, 0.075]
  - [0.525, -1.725]
- id: vln-s31000-0038
  kind: vln
  seed: 1040180555
  instruction: head past the brown lamp and stop near the blue plant
  start: [1.398, -0.457, 1.7838]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.942, -0.887]
    half: [0.488, 1.031, 0.461]
  - category: lamp
    color: brown
    centre: [-0.703, -2.23]
    yaw: 1.5708
    half: [0.2, 0.2, 0.801]
  - category: plant
    color: blue
    centre: [0.107, 2.198]
    yaw: -1.5708
    half: [0.232, 0.232, 0.516]
  - category: tv stand
    color: white
    centre: [2.192, -0.808]
    yaw: 3.1416
    half: [0.238, 0.742, 0.556]
  target: 2
  via: 1
  route:
  - [1.398, -0.457]
  - [-0.075, -1.375]
  - [0.725, 1.575]
- id: vln-s31000-0039
  kind: vln
  seed: 2024045654
  instruction: pass the red sofa and wait next to the black armchair
  start: [0.741, -1.722, 0.5333]
  obstacles:
  - category: sofa
    color: red
    centre: [1.973, 0.421]
    yaw: 3.1416
    half: [0.457, 0.965, 0.432]
  - category: bookshelf
    color: purple
    centre: [1.995, 2.264]
    yaw: -1.5708
    half: [0.166, 0.428, 0.856]
  - category: table
    color: purple
    centre: [-0.784, -1.317]
    yaw: 3.4539
    half: [0.433, 0.649, 0.406]
  - category: tv stand
    color: green
    centre: [-2.204, 0.837]
    half: [0.226, 0.704, 0.528]
  - category: lamp
    color: red
    centre: [1.064, 0.905]
    yaw: 5.0793
    half: [0.189, 0.189, 0.755]
  - category: armchair
    color: black
    centre: [-0.71, 1.344]
    yaw: 1.3794
    half: [0.44, 0.467, 0.467]
  target: 5
  via: 0
  route:
  - [0.741, -1.722]
  - [0.625, 0.225]
  - [-0.525, 0.225]
- id: vln-s31000-0040
  kind: vln
  seed: 1933863015
  instruction: go past the brown bookshelf and stop next to the red plant
  start: [1.061, 1.164, -1.5101]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.501, 2.023]
    yaw: -1.5708
    half: [0.407, 0.859, 0.384]
  - category: bookshelf
    color: brown
    centre: [1.016, -2.258]
    yaw: 1.5708
    half: [0.172, 0.443, 0.887]
  - category: plant
    color: red
    centre: [-1.922, 0.255]
    yaw: 3.54
    half: [0.221, 0.221, 0.492]
  - category: table
    color: white
    centre: [-0.088, -0.421]
    yaw: 1.4735
    half: [0.362, 0.542, 0.339]
  target: 2
  via: 1
  route:
  - [1.061, 1.164]
  - [1.275, -1.375]
  - [-1.825, -0.575]
- id: vln-s31000-0041
  kind: vln
  seed: 2096865249
  instruction: pass the blue sofa and wait next to the blue plant
  start: [-1.015, 0.604, 3.0416]
  obstacles:
  - category: sofa
    color: blue
    centre: [2.003, 0.082]
    yaw: 3.1416
    half: [0.427, 0.901, 0.403]
  - category: bookshelf
    color: blue
    centre: [0.765, 2.254]
    yaw: -1.5708
    half: [0.176, 0.453, 0.906]
  - category: plant
    color: blue
    centre: [1.815, -1.74]
    yaw: 4.5283
    half: [0.226, 0.226, 0.503]
  - category: tv stand
    color: purple
    centre: [0.312, -2.21]
    yaw: 1.5708
    half: [0.22, 0.685, 0.514]
  target: 2
  via: 0
  route:
  - [-1.015, 0.604]
  - [1.025, 0.925]
  - [1.125, -1.175]
- id: vln-s31000-0042
  kind: vln
  seed: 484997152
  instruction: pass the yellow plant and wait next to the blue lamp
  start: [1.414, -1.475, 2.583]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.021, 0.94]
    half: [0.409, 0.864, 0.386]
  - category: lamp
    color: blue
    centre: [-0.734, 2.243]
    yaw: -1.5708
    half: [0.187, 0.187, 0.748]
  - category: plant
    color: yellow
    centre: [0.669, -2.206]
    yaw: 1.5708
    half: [0.224, 0.224, 0.498]
  - category: armchair
    color: purple
    centre: [0.167, 1.035]
    yaw: -0.0978
    half: [0.379, 0.403, 0.403]
  - category: bookshelf
    color: purple
    centre: [2.258, -1.826]
    yaw: 3.1416
    half: [0.172, 0.441, 0.882]
  - category: table
    color: blue
    centre: [-1.269, -1.298]
    yaw: 3.4576
    half: [0.398, 0.597, 0.373]
  target: 1
  via: 2
  route:
  - [1.414, -1.475]
  - [-0.125, -1.875]
  - [-0.725, 1.375]
- id: vln-s31000-0043
  kind: vln
  seed: 621983167
  instruction: walk by the black plant, then stop at the grey table
  start: [-1.765, -0.99, -2.2619]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.438, -1.983]
    yaw: 1.5708
    half: [0.447, 0.944, 0.422]
  - category: bookshelf
    color: blue
    centre: [1.901, -2.27]
    yaw: 1.5708
    half: [0.16, 0.41, 0.821]
  - category: table
    color: grey
    centre: [0.644, 1.177]
    yaw: -0.0135
    half: [0.437, 0.655, 0.409]
  - category: tv stand
    color: green
    centre: [1.17, 2.187]
    yaw: -1.5708
    half: [0.243, 0.757, 0.567]
  - category: lamp
    color: purple
    centre: [-0.8, 1.429]
    yaw: 1.4216
    half: [0.217, 0.217, 0.867]
  - category: plant
    color: black
    centre: [-2.191, 0.856]
    half: [0.239, 0.239, 0.532]
  target: 2
  via: 5
  route:
  - [-1.765, -0.99]
  - [-1.275, 0.775]
  - [1.125, -0.175]
- id: vln-s31000-0044
  kind: vln
  seed: 1962455614
  instruction: head past the grey bookshelf and stop near the red table
  start: [-0.671, -1.442, 1.385]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.962, 0.232]
    half: [0.468, 0.988, 0.442]
  - category: table
    color: red
    centre: [0.183, 1.244]
    yaw: 1.2605
    half: [0.397, 0.596, 0.373]
  - category: bookshelf
    color: grey
    centre: [0.3, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.969]
  - category: tv stand
    color: red
    centre: [1.411, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  target: 1
  via: 2
  route:
  - [-0.671, -1.442]
  - [1.275, -1.475]
  - [-0.925, 1.625]
- id: vln-s31000-0045
  kind: vln
  seed: 1434246426
  instruction: walk by the grey sofa, then stop at the orange plant
  start: [-0.092, -1.213, 0.3166]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.985, -0.809]
    half: [0.445, 0.939, 0.42]
  - category: table
    color: purple
    centre: [0.841, -0.385]
    yaw: 4.5147
    half: [0.44, 0.66, 0.412]
  - category: tv stand
    color: green
    centre: [1.284, 2.191]
    yaw: -1.5708
    half: [0.239, 0.744, 0.558]
  - category: plant
    color: orange
    centre: [2.194, 1.367]
    yaw: 3.1416
    half: [0.236, 0.236, 0.524]
  target: 3
  via: 0
  route:
  - [-0.092, -1.213]
  - [-1.025, 0.475]
  - [1.275, 1.375]
- id: vln-s31000-0046
  kind: vln
  seed: 262447201
  instruction: walk by the purple tv stand, then stop at the red sofa
  start: [-0.268, -1.749, 1.4572]
  obstacles:
  - category: sofa
    color: red
    centre: [1.975, 1.42]
    yaw: 3.1416
    half: [0.455, 0.96, 0.429]
  - category: tv stand
    color: purple
    centre: [-0.529, 2.189]
    yaw: -1.5708
    half: [0.241, 0.751, 0.563]
  - category: lamp
    color: white
    centre: [1.379, -2.232]
    yaw: 1.5708
    half: [0.198, 0.198, 0.792]
  - category: bookshelf
    color: black
    centre: [-2.252, -0.141]
    half: [0.178, 0.457, 0.913]
  target: 0
  via: 1
  route:
  - [-0.268, -1.749]
  - [-1.325, 1.325]
  - [1.625, -0.175]
- id: vln-s31000-0047
  kind: vln
  seed: 802293218
  instruction: head past the orange sofa and stop near the white tv stand
  start: [0.716, -0.084, -2.6178]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.569, 1.951]
    yaw: -1.5708
    half: [0.479, 1.01, 0.452]
  - category: bookshelf
    color: black
    centre: [2.256, 0.598]
    yaw: 3.1416
    half: [0.174, 0.449, 0.897]
  - category: plant
    color: brown
    centre: [0.626, -1.6]
    yaw: 1.3322
    half: [0.214, 0.214, 0.476]
  - category: tv stand
    color: white
    centre: [-2.227, -0.149]
    half: [0.203, 0.633, 0.475]
  target: 3
  via: 0
  route:
  - [0.716, -0.084]
  - [1.425, 0.725]
  - [-1.775, 1.125]
- id: vln-s31000-0048
  kind: vln
  seed: 499452590
  instruction: pass the purple armchair and wait next to the brown plant
  start: [0.249, 1.173, 1.8906]
  obstacles:
  - category: sofa
    color: yellow
    centre: [2.02, 0.368]
    yaw: 3.1416
    half: [0.41, 0.867, 0.388]
  - category: armchair
    color: purple
    centre: [-1.619, 0.169]
    yaw: 3.0114
    half: [0.434, 0.461, 0.461]
  - category: plant
    color: brown
    centre: [1.274, -1.43]
    yaw: 0.0692
    half: [0.228, 0.228, 0.506]
  - category: tv stand
    color: brown
    centre: [1.02, -2.21]
    yaw: 1.5708
    half: [0.22, 0.685, 0.514]
  target: 2
  via: 1
  route:
  - [0.249, 1.173]
  - [-1.525, -1.175]
  - [1.075, -0.525]
- id: vln-s31000-0049
  kind: vln
  seed: 746874779
  instruction: head past the red plant and stop near the red table
  start: [1.804, -1.761, 0.766]
  obstacles:
  - category: sofa
    color: black
    centre: [2.01, 0.769]
    yaw: 3.1416
    half: [0.42, 0.887, 0.397]
  - category: plant
    color: red
    centre: [-1.958, -0.698]
    yaw: 4.5795
    half: [0.231, 0.231, 0.513]
  - category: tv stand
    color: white
    centre: [-2.188, 0.976]
    half: [0.242, 0.753, 0.565]
  - category: lamp
    color: black
    centre: [-1.091, -2.23]
    yaw: 1.5708
    half: [0.2, 0.2, 0.799]
  - category: table
    color: red
    centre: [0.068, 0.807]
    yaw: 4.4563
    half: [0.414, 0.62, 0.388]
  - category: bookshelf
    color: green
    centre: [-0.862, 2.245]
    yaw: -1.5708
    half: [0.185, 0.476, 0.952]
  target: 4
  via: 1
  route:
  - [1.804, -1.761]
  - [-1.075, -0.475]
  - [-0.025, -0.275]
- id: vln-s31000-0050
  kind: vln
  seed: 960211517
  instruction: walk by the black lamp, then stop at the black sofa
  start: [0.851, -1.223, 2.1294]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.902, 1.943]
    yaw: -1.5708
    half: [0.487, 1.029, 0.46]
  - category: tv stand
    color: white
    centre: [-0.562, -2.191]
    yaw: 1.5708
    half: [0.239, 0.744, 0.558]
  - category: plant
    color: blue
    centre: [-2.189, 0.025]
    half: [0.241, 0.241, 0.536]
  - category: armchair
    color: black
    centre: [-2.002, -1.662]
    half: [0.428, 0.455, 0.455]
  - category: lamp
    color: black
    centre: [1.792, -1.271]
    yaw: 1.6883
    half: [0.204, 0.204, 0.817]
  target: 0
  via: 4
  route:
  - [0.851, -1.223]
  - [1.525, -0.275]
  - [-1.125, 0.775]
- id: vln-s31000-0051
  kind: vln
  seed: 740925219
  instruction: walk by the orange armchair, then stop at the brown sofa
  start: [-1.946, 0.945, -0.7217]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.016, -0.619]
    yaw: 3.1416
    half: [0.414, 0.873, 0.391]
  - category: lamp
    color: green
    centre: [0.413, 0.123]
    yaw: 5.0857
    half: [0.189, 0.189, 0.755]
  - category: plant
    color: white
    centre: [0.15, -2.202]
    yaw: 1.5708
    half: [0.228, 0.228, 0.507]
  - category: bookshelf
    color: yellow
    centre: [-2.256, -1.081]
    half: [0.174, 0.447, 0.894]
  - category: armchair
    color: orange
    centre: [-0.362, -0.15]
    yaw: 4.916
    half: [0.391, 0.416, 0.416]
  target: 0
  via: 4
  route:
  - [-1.946, 0.945]
  - [-0.225, 1.075]
  - [1.225, 0.625]
- id: vln-s31000-0052
  kind: vln
  seed: 21379281
  instruction: go past the blue plant and stop next to the white bookshelf
  start: [-1.584, -0.393, -1.8567]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.196, 1.989]
    yaw: -1.5708
    half: [0.441, 0.93, 0.416]
  - category: plant
    color: blue
    centre: [1.825, 2.199]
    yaw: -1.5708
    half: [0.231, 0.231, 0.513]
  - category: lamp
    color: grey
    centre: [-2.244, 0.087]
    half: [0.186, 0.186, 0.744]
  - category: bookshelf
    color: white
    centre: [2.25, -0.525]
    yaw: 3.1416
    half: [0.18, 0.463, 0.927]
  target: 3
  via: 1
  route:
  - [-1.584, -0.393]
  - [1.325, 1.375]
  - [1.525, -0.825]
- id: vln-s31000-0053
  kind: vln
  seed: 151587748
  instruction: go around the orange bookshelf and stop beside the white tv stand
  start: [1.173, 1.857, 1.0793]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.651, 1.941]
    yaw: -1.5708
    half: [0.489, 1.031, 0.461]
  - category: bookshelf
    color: orange
    centre: [-2.268, 1.338]
    half: [0.162, 0.416, 0.833]
  - category: armchair
    color: brown
    centre: [1.413, -1.163]
    yaw: 5.0415
    half: [0.402, 0.427, 0.427]
  - category: tv stand
    color: white
    centre: [-0.016, -2.213]
    yaw: 1.5708
    half: [0.217, 0.674, 0.505]
  - category: table
    color: purple
    centre: [1.73, 0.024]
    yaw: 4.7114
    half: [0.375, 0.562, 0.351]
  target: 3
  via: 1
  route:
  - [1.173, 1.857]
  - [-1.775, 0.475]
  - [-0.925, -1.525]
- id: vln-s31000-0054
  kind: vln
  seed: 1365940501
  instruction: go past the red sofa and stop next to the brown tv stand
  start: [-0.214, 1.492, -0.0792]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.86, -1.982]
    yaw: 1.5708
    half: [0.448, 0.945, 0.423]
  - category: lamp
    color: yellow
    centre: [-0.928, 1.835]
    yaw: 5.0056
    half: [0.182, 0.182, 0.728]
  - category: armchair
    color: orange
    centre: [-1.555, 0.409]
    yaw: 4.7756
    half: [0.413, 0.439, 0.439]
  - category: plant
    color: red
    centre: [-2.21, 2.024]
    half: [0.22, 0.22, 0.49]
  - category: tv stand
    color: brown
    centre: [2.218, -0.891]
    yaw: 3.1416
    half: [0.212, 0.659, 0.494]
  target: 4
  via: 0
  route:
  - [-0.214, 1.492]
  - [-0.725, -0.975]
  - [1.325, -0.325]
- id: vln-s31000-0055
  kind: vln
  seed: 1355790327
  instruction: pass the grey tv stand and wait next to the white lamp
  start: [-0.307, 1.366, -0.552]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.399, -1.954]
    yaw: 1.5708
    half: [0.476, 1.005, 0.45]
  - category: lamp
    color: white
    centre: [2.214, 0.636]
    yaw: 3.1416
    half: [0.216, 0.216, 0.863]
  - category: table
    color: red
    centre: [-1.585, -0.275]
    yaw: 1.9068
    half: [0.405, 0.608, 0.38]
  - category: tv stand
    color: grey
    centre: [-1.428, 2.183]
    yaw: -1.5708
    half: [0.247, 0.77, 0.577]
  - category: armchair
    color: grey
    centre: [1.504, 2.06]
    yaw: -1.5708
    half: [0.37, 0.393, 0.393]
  - category: plant
    color: orange
    centre: [-0.663, -1.213]
    yaw: 3.152
    half: [0.245, 0.245, 0.545]
  target: 1
  via: 3
  route:
  - [-0.307, 1.366]
  - [-1.375, 1.125]
  - [1.575, -0.075]
- id: vln-s31000-0056
  kind: vln
  seed: 676404967
  instruction: pass the grey tv stand and wait next to the brown sofa
  start: [-1.042, -0.833, 2.6684]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.726, 1.966]
    yaw: -1.5708
    half: [0.464, 0.981, 0.439]
  - category: tv stand
    color: grey
    centre: [-2.21, -1.518]
    half: [0.22, 0.685, 0.514]
  - category: armchair
    color: green
    centre: [0.256, 0.013]
    yaw: 1.6652
    half: [0.392, 0.417, 0.417]
  - category: plant
    color: green
    centre: [2.223, 0.386]
    yaw: 3.1416
    half: [0.207, 0.207, 0.46]
  target: 0
  via: 1
  route:
  - [-1.042, -0.833]
  - [-1.775, -0.125]
  - [-0.425, 1.025]
- id: vln-s31000-0057
  kind: vln
  seed: 1248427156
  instruction: go around the green sofa and stop beside the orange armchair
  start: [1.424, 0.451, 2.7995]
  obstacles:
  - category: sofa
    color: green
    centre: [0.517, -2.019]
    yaw: 1.5708
    half: [0.411, 0.868, 0.388]
  - category: armchair
    color: orange
    centre: [-1.659, -0.646]
    yaw: 4.5325
    half: [0.398, 0.423, 0.423]
  - category: bookshelf
    color: blue
    centre: [2.252, 0.072]
    yaw: 3.1416
    half: [0.178, 0.458, 0.916]
  - category: table
    color: white
    centre: [1.376, 1.707]
    yaw: 4.8881
    half: [0.395, 0.592, 0.37]
  target: 1
  via: 0
  route:
  - [1.424, 0.451]
  - [1.625, -0.825]
  - [-0.575, -0.225]
- id: vln-s31000-0058
  kind: vln
  seed: 248617911
  instruction: head past the white lamp and stop near the grey armchair
  start: [-1.946, 1.795, 0.0963]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.95, 0.379]
    yaw: 3.1416
    half: [0.48, 1.014, 0.454]
  - category: tv stand
    color: white
    centre: [1.73, 2.219]
    yaw: -1.5708
    half: [0.211, 0.656, 0.492]
  - category: plant
    color: red
    centre: [-1.199, 2.203]
    yaw: -1.5708
    half: [0.227, 0.227, 0.504]
  - category: table
    color: orange
    centre: [-0.285, 1.087]
    yaw: 1.5173
    half: [0.371, 0.557, 0.348]
  - category: lamp
    color: white
    centre: [1.855, -1.475]
    yaw: 4.7116
    half: [0.199, 0.199, 0.796]
  - category: armchair
    color: grey
    centre: [0.082, -0.007]
    yaw: 4.8771
    half: [0.399, 0.424, 0.424]
  target: 5
  via: 4
  route:
  - [-1.946, 1.795]
  - [0.925, -1.225]
  - [-0.875, -0.325]
- id: vln-s31000-0059
  kind: vln
  seed: 1621118162
  instruction: pass the red sofa and wait next to the grey bookshelf
  start: [1.753, 0.659, 1.7558]
  obstacles:
  - category: sofa
    color: red
    centre: [1.969, -1.084]
    yaw: 3.1416
    half: [0.461, 0.972, 0.435]
  - category: tv stand
    color: purple
    centre: [0.227, 2.215]
    yaw: -1.5708
    half: [0.215, 0.667, 0.501]
  - category: table
    color: brown
    centre: [0.136, -1.309]
    yaw: 3.0789
    half: [0.405, 0.608, 0.38]
  - category: bookshelf
    color: grey
    centre: [-2.264, 1.84]
    half: [0.166, 0.426, 0.852]
  target: 3
  via: 0
  route:
  - [1.753, 0.659]
  - [0.925, -0.325]
  - [-1.725, 0.975]
- id: vln-s31000-0060
  kind: vln
  seed: 472724420
  instruction: go around the purple tv stand and stop beside the grey table
  start: [-1.858, -1.764, -2.5676]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.334, 1.952]
    yaw: -1.5708
    half: [0.478, 1.01, 0.452]
  - category: tv stand
    color: purple
    centre: [0.684, -2.21]
    yaw: 1.5708
    half: [0.22, 0.685, 0.514]
  - category: table
    color: grey
    centre: [0.426, 0.464]
    yaw: 2.9997
    half: [0.392, 0.588, 0.368]
  - category: armchair
    color: black
    centre: [2.046, 1.796]
    yaw: 3.1416
    half: [0.384, 0.408, 0.408]
  - category: lamp
    color: green
    centre: [-1.122, -1.792]
    yaw: 4.6663
    half: [0.196, 0.196, 0.784]
  - category: plant
    color: yellow
    centre: [-2.193, 2.187]
    half: [0.237, 0.237, 0.526]
  target: 2
  via: 1
  route:
  - [-1.858, -1.764]
  - [1.725, -1.375]
  - [-0.125, -0.725]
- id: vln-s31000-0061
  kind: vln
  seed: 220202356
  instruction: go around the red armchair and stop beside the brown sofa
  start: [-1.104, -1.891, -2.921]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.337, 1.96]
    yaw: -1.5708
    half: [0.47, 0.993, 0.444]
  - category: bookshelf
    color: brown
    centre: [-2.26, -0.009]
    half: [0.17, 0.438, 0.876]
  - category: table
    color: brown
    centre: [-0.034, 0.643]
    yaw: 4.6682
    half: [0.415, 0.623, 0.389]
  - category: armchair
    color: red
    centre: [0.509, -1.997]
    yaw: 1.5708
    half: [0.433, 0.46, 0.46]
  target: 0
  via: 3
  route:
  - [-1.104, -1.891]
  - [0.625, -0.925]
  - [-1.675, 0.925]
- id: vln-s31000-0062
  kind: vln
  seed: 257835970
  instruction: go around the orange tv stand and stop beside the green bookshelf
  start: [-1.231, -1.095, -0.7028]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.976, 1.328]
    half: [0.454, 0.958, 0.428]
  - category: plant
    color: white
    centre: [-0.206, 2.214]
    yaw: -1.5708
    half: [0.216, 0.216, 0.479]
  - category: lamp
    color: black
    centre: [-2.235, -0.51]
    half: [0.195, 0.195, 0.781]
  - category: tv stand
    color: orange
    centre: [2.207, 0.768]
    yaw: 3.1416
    half: [0.223, 0.695, 0.521]
  - category: table
    color: purple
    centre: [0.504, -1.234]
    yaw: 1.7529
    half: [0.37, 0.555, 0.347]
  - category: bookshelf
    color: green
    centre: [1.233, -2.262]
    yaw: 1.5708
    half: [0.168, 0.431, 0.862]
  target: 5
  via: 3
  route:
  - [-1.231, -1.095]
  - [1.225, 1.825]
  - [1.675, -1.425]
- id: vln-s31000-0063
  kind: vln
  seed: 1673651808
  instruction: walk by the white sofa, then stop at the grey table
  start: [-1.606, -1.779, 2.754]
  obstacles:
  - category: sofa
    color: white
    centre: [0.858, -2.01]
    yaw: 1.5708
    half: [0.42, 0.887, 0.397]
  - category: armchair
    color: purple
    centre: [2.008, -0.526]
    yaw: 3.1416
    half: [0.422, 0.449, 0.449]
  - category: table
    color: grey
    centre: [0.037, 0.621]
    yaw: 1.1973
    half: [0.362, 0.544, 0.34]
  - category: plant
    color: blue
    centre: [-0.454, -2.187]
    yaw: 1.5708
    half: [0.243, 0.243, 0.541]
  target: 2
  via: 0
  route:
  - [-1.606, -1.779]
  - [-0.125, -0.975]
  - [0.575, -0.425]
- id: vln-s31000-0064
  kind: vln
  seed: 1020144459
  instruction: go past the white sofa and stop next to the yellow bookshelf
  start: [0.574, 1.829, 2.5273]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.985, 0.981]
    half: [0.445, 0.94, 0.421]
  - category: bookshelf
    color: yellow
    centre: [-0.21, -2.26]
    yaw: 1.5708
    half: [0.17, 0.436, 0.872]
  - category: armchair
    color: brown
    centre: [2.002, 0.768]
    yaw: 3.1416
    half: [0.428, 0.454, 0.454]
  - category: lamp
    color: green
    centre: [-0.813, 0.097]
    yaw: 0.3726
    half: [0.189, 0.189, 0.758]
  - category: plant
    color: red
    centre: [-0.079, -1.723]
    yaw: 1.8486
    half: [0.207, 0.207, 0.46]
  target: 1
  via: 0
  route:
  - [0.574, 1.829]
  - [-0.775, 1.825]
  - [-1.175, -1.875]
- id: vln-s31000-0065
  kind: vln
  seed: 119359960
  instruction: head past the blue tv stand and stop near the orange plant
  start: [-0.083, 1.28, 0.8249]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.944, -0.02]
    half: [0.486, 1.025, 0.459]
  - category: tv stand
    color: blue
    centre: [0.194, 2.206]
    yaw: -1.5708
    half: [0.224, 0.698, 0.524]
  - category: plant
    color: orange
    centre: [1.099, -2.212]
    yaw: 1.5708
    half: [0.218, 0.218, 0.484]
  - category: lamp
    color: red
    centre: [-0.922, -1.318]
    yaw: 0.3675
    half: [0.204, 0.204, 0.814]
  target: 2
  via: 1
  route:
  - [-0.083, 1.28]
  - [1.375, 1.425]
  - [0.325, -1.575]
- id: vln-s31000-0066
  kind: vln
  seed: 138689737
  instruction: head past the red table and stop near the grey sofa
  start: [1.106, -0.563, 1.9723]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.936, 0.954]
    half: [0.494, 1.043, 0.466]
  - category: armchair
    color: green
    centre: [1.7, -1.857]
    yaw: 4.7648
    half: [0.378, 0.401, 0.401]
  - category: table
    color: red
    centre: [0.449, -1.63]
    yaw: 1.7117
    half: [0.428, 0.643, 0.402]
  - category: lamp
    color: grey
    centre: [2.238, 1.098]
    yaw: 3.1416
    half: [0.192, 0.192, 0.768]
  - category: bookshelf
    color: red
    centre: [0.027, 2.257]
    yaw: -1.5708
    half: [0.173, 0.446, 0.892]
  - category: plant
    color: green
    centre: [1.918, 0.136]
    yaw: 2.8339
    half: [0.243, 0.243, 0.539]
  target: 0
  via: 2
  route:
  - [1.106, -0.563]
  - [-0.575, -0.775]
  - [-1.425, -0.775]
- id: vln-s31000-0067
  kind: vln
  seed: 1760714388
  instruction: go past the green bookshelf and stop next to the blue lamp
  start: [0.98, 1.724, 2.2869]
  obstacles:
  - category: sofa
    color: green
    centre: [1.982, 1.447]
    yaw: 3.1416
    half: [0.448, 0.945, 0.423]
  - category: plant
    color: purple
    centre: [-0.449, 1.158]
    yaw: 3.0478
    half: [0.205, 0.205, 0.455]
  - category: armchair
    color: white
    centre: [-1.996, -1.822]
    half: [0.434, 0.461, 0.461]
  - category: lamp
    color: blue
    centre: [-0.06, -0.809]
    yaw: -0.3369
    half: [0.219, 0.219, 0.876]
  - category: bookshelf
    color: green
    centre: [2.254, -1.853]
    yaw: 3.1416
    half: [0.176, 0.452, 0.904]
  - category: table
    color: green
    centre: [1.243, -0.409]
    yaw: 1.581
    half: [0.412, 0.618, 0.386]
  target: 3
  via: 4
  route:
  - [0.98, 1.724]
  - [1.425, -1.775]
  - [-0.675, -1.375]
- id: vln-s31000-0068
  kind: vln
  seed: 948792813
  instruction: go around the grey tv stand and stop beside the blue plant
  start: [0.743, 1.22, 2.8256]
  obstacles:
  - category: sofa
    color: blue
    centre: [2.007, 0.719]
    yaw: 3.1416
    half: [0.423, 0.893, 0.4]
  - category: lamp
    color: white
    centre: [-0.59, 0.188]
    yaw: 3.2584
    half: [0.22, 0.22, 0.879]
  - category: bookshelf
    color: purple
    centre: [1.653, -2.241]
    yaw: 1.5708
    half: [0.189, 0.485, 0.971]
  - category: tv stand
    color: grey
    centre: [0.276, -2.225]
    yaw: 1.5708
    half: [0.205, 0.636, 0.477]
  - category: plant
    color: blue
    centre: [-2.223, -0.739]
    half: [0.207, 0.207, 0.459]
  target: 4
  via: 3
  route:
  - [0.743, 1.22]
  - [0.325, -1.275]
  - [-1.325, -0.425]
- id: vln-s31000-0069
  kind: vln
  seed: 312665684
  instruction: pass the brown sofa and wait next to the brown bookshelf
  start: [-1.344, -1.609, 2.1754]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.944, 0.8]
    half: [0.486, 1.026, 0.459]
  - category: lamp
    color: orange
    centre: [-0.469, -1.287]
    yaw: 4.5304
    half: [0.192, 0.192, 0.769]
  - category: table
    color: brown
    centre: [-0.399, 1.376]
    yaw: -0.1852
    half: [0.42, 0.629, 0.393]
  - category: bookshelf
    color: brown
    centre: [1.731, 2.263]
    yaw: -1.5708
    half: [0.167, 0.428, 0.857]
  target: 3
  via: 0
  route:
  - [-1.344, -1.609]
  - [-0.725, -0.475]
  - [0.925, 1.525]
- id: vln-s31000-0070
  kind: vln
  seed: 748452480
  instruction: walk by the orange lamp, then stop at the purple sofa
  start: [-1.362, 0.324, -1.2767]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.366, -2.009]
    yaw: 1.5708
    half: [0.421, 0.889, 0.398]
  - category: plant
    color: brown
    centre: [-2.198, 0.128]
    half: [0.232, 0.232, 0.516]
  - category: bookshelf
    color: grey
    centre: [-0.514, -2.255]
    yaw: 1.5708
    half: [0.175, 0.451, 0.902]
  - category: armchair
    color: orange
    centre: [2.054, 1.616]
    yaw: 3.1416
    half: [0.376, 0.4, 0.4]
  - category: lamp
    color: orange
    centre: [-1.232, -1.828]
    yaw: 5.0512
    half: [0.187, 0.187, 0.748]
  - category: table
    color: black
    centre: [1.293, 0.18]
    yaw: 0.1364
    half: [0.423, 0.635, 0.397]
  target: 0
  via: 4
  route:
  - [-1.362, 0.324]
  - [-1.375, -1.075]
  - [1.025, -1.025]
- id: vln-s31000-0071
  kind: vln
  seed: 87755935
  instruction: go past the white armchair and stop next to the green tv stand
  start: [1.892, -1.668, -2.1094]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.313, -2.019]
    yaw: 1.5708
    half: [0.411, 0.868, 0.388]
  - category: tv stand
    color: green
    centre: [-2.205, -0.051]
    half: [0.225, 0.699, 0.524]
  - category: plant
    color: grey
    centre: [0.272, -1.192]
    yaw: 4.3676
    half: [0.244, 0.244, 0.543]
  - category: armchair
    color: white
    centre: [2.06, 0.387]
    yaw: 3.1416
    half: [0.37, 0.393, 0.393]
  target: 1
  via: 3
  route:
  - [1.892, -1.668]
  - [1.275, -0.425]
  - [-1.525, -1.075]
- id: vln-s31000-0072
  kind: vln
  seed: 1807475576
  instruction: walk by the brown sofa, then stop at the yellow table
  start: [0.055, -1.351, 2.7198]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.943, 0.151]
    yaw: 3.1416
    half: [0.487, 1.027, 0.46]
  - category: plant
    color: green
    centre: [1.758, 1.835]
    yaw: -0.1218
    half: [0.239, 0.239, 0.532]
  - category: armchair
    color: purple
    centre: [-1.986, 2.069]
    yaw: -1.5708
    half: [0.361, 0.383, 0.383]
  - category: table
    color: yellow
    centre: [-0.74, 1.315]
    yaw: 4.9778
    half: [0.361, 0.542, 0.339]
  - category: lamp
    color: white
    centre: [0.837, -1.676]
    yaw: 4.9989
    half: [0.211, 0.211, 0.845]
  target: 3
  via: 0
  route:
  - [0.055, -1.351]
  - [0.875, 1.175]
  - [0.425, 0.925]
- id: vln-s31000-0073
  kind: vln
  seed: 1056464231
  instruction: head past the grey table and stop near the black sofa
  start: [0.331, -1.465, -0.977]
  obstacles:
  - category: sofa
    color: black
    centre: [1.112, 2.023]
    yaw: -1.5708
    half: [0.407, 0.86, 0.385]
  - category: table
    color: grey
    centre: [1.323, 0.574]
    yaw: 2.8822
    half: [0.395, 0.593, 0.37]
  - category: lamp
    color: green
    centre: [2.224, 0.041]
    yaw: 3.1416
    half: [0.206, 0.206, 0.824]
  - category: plant
    color: green
    centre: [-1.222, 2.214]
    yaw: -1.5708
    half: [0.216, 0.216, 0.48]
  target: 0
  via: 1
  route:
  - [0.331, -1.465]
  - [-0.075, 0.125]
  - [-0.275, 1.875]
- id: vln-s31000-0074
  kind: vln
  seed: 848795258
  instruction: go around the red table and stop beside the brown sofa
  start: [-0.998, 1.661, -0.1275]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.213, -2.011]
    yaw: 1.5708
    half: [0.419, 0.885, 0.396]
  - category: plant
    color: blue
    centre: [2.207, -2.127]
    yaw: 3.1416
    half: [0.223, 0.223, 0.495]
  - category: armchair
    color: white
    centre: [-1.418, 0.534]
    yaw: 1.2242
    half: [0.404, 0.43, 0.43]
  - category: table
    color: red
    centre: [1.246, 0.864]
    yaw: 1.7086
    half: [0.43, 0.645, 0.403]
  - category: tv stand
    color: white
    centre: [-2.184, -1.342]
    half: [0.246, 0.766, 0.574]
  target: 0
  via: 3
  route:
  - [-0.998, 1.661]
  - [0.925, -0.325]
  - [-1.175, -1.525]
- id: vln-s31000-0075
  kind: vln
  seed: 2127754784
  instruction: head past the purple plant and stop near the red sofa
  start: [0.699, -1.12, -0.1964]
  obstacles:
  - category: sofa
    color: red
    centre: [0.993, 1.97]
    yaw: -1.5708
    half: [0.46, 0.972, 0.435]
  - category: bookshelf
    color: purple
    centre: [-2.26, 0.221]
    half: [0.17, 0.437, 0.874]
  - category: tv stand
    color: orange
    centre: [-1.325, -2.192]
    yaw: 1.5708
    half: [0.238, 0.74, 0.555]
  - category: plant
    color: purple
    centre: [1.829, 0.788]
    yaw: 0.059
    half: [0.206, 0.206, 0.458]
  - category: table
    color: green
    centre: [-0.626, -0.436]
    yaw: -0.1043
    half: [0.435, 0.652, 0.408]
  - category: lamp
    color: purple
    centre: [-2.227, -1.443]
    half: [0.203, 0.203, 0.811]
  target: 0
  via: 3
  route:
  - [0.699, -1.12]
  - [1.675, -0.325]
  - [0.925, 0.925]
- id: vln-s31000-0076
  kind: vln
  seed: 765705974
  instruction: head past the white armchair and stop near the red plant
  start: [1.421, 1.705, 0.3167]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.006, -0.636]
    yaw: 3.1416
    half: [0.424, 0.895, 0.401]
  - category: armchair
    color: white
    centre: [-0.015, 1.169]
    yaw: 5.0175
    half: [0.372, 0.396, 0.396]
  - category: plant
    color: red
    centre: [0.04, -0.897]
    yaw: 3.089
    half: [0.228, 0.228, 0.507]
  - category: bookshelf
    color: blue
    centre: [-2.249, -1.061]
    half: [0.181, 0.464, 0.928]
  - category: tv stand
    color: green
    centre: [-0.135, 2.224]
    yaw: -1.5708
    half: [0.206, 0.642, 0.482]
  - category: table
    color: purple
    centre: [-0.795, -0.254]
    yaw: 2.9288
    half: [0.389, 0.584, 0.365]
  target: 2
  via: 1
  route:
  - [1.421, 1.705]
  - [1.025, 0.425]
  - [0.575, -0.225]
- id: vln-s31000-0077
  kind: vln
  seed: 1786645320
  instruction: walk by the purple plant, then stop at the green sofa
  start: [1.706, 0.917, -1.7185]
  obstacles:
  - category: sofa
    color: green
    centre: [0.825, -1.983]
    yaw: 1.5708
    half: [0.447, 0.943, 0.422]
  - category: armchair
    color: brown
    centre: [2.057, -0.866]
    yaw: 3.1416
    half: [0.373, 0.396, 0.396]
  - category: bookshelf
    color: yellow
    centre: [0.27, 2.24]
    yaw: -1.5708
    half: [0.19, 0.488, 0.977]
  - category: plant
    color: purple
    centre: [0.003, -0.101]
    yaw: 0.0256
    half: [0.226, 0.226, 0.502]
  target: 0
  via: 3
  route:
  - [1.706, 0.917]
  - [-0.425, 0.675]
  - [-0.675, -1.875]
- id: vln-s31000-0078
  kind: vln
  seed: 2024677698
  instruction: walk by the orange tv stand, then stop at the red plant
  start: [1.635, -1.264, -2.4194]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.013, -0.959]
    half: [0.417, 0.88, 0.394]
  - category: tv stand
    color: orange
    centre: [2.21, 0.13]
    yaw: 3.1416
    half: [0.22, 0.686, 0.514]
  - category: plant
    color: red
    centre: [-1.389, -2.204]
    yaw: 1.5708
    half: [0.226, 0.226, 0.503]
  - category: table
    color: brown
    centre: [1.054, 0.524]
    yaw: 1.5883
    half: [0.381, 0.571, 0.357]
  - category: lamp
    color: green
    centre: [1.641, -2.236]
    yaw: 1.5708
    half: [0.194, 0.194, 0.778]
  target: 2
  via: 1
  route:
  - [1.635, -1.264]
  - [1.675, 1.575]
  - [-0.625, -1.925]
- id: vln-s31000-0079
  kind: vln
  seed: 1028716866
  instruction: walk by the red armchair, then stop at the red plant
  start: [0.931, 0.155, -0.7521]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.952, 0.568]
    half: [0.478, 1.01, 0.452]
  - category: armchair
    color: red
    centre: [-0.843, 0.417]
    yaw: 4.9248
    half: [0.419, 0.445, 0.445]
  - category: plant
    color: red
    centre: [-1.543, 2.217]
    yaw: -1.5708
    half: [0.213, 0.213, 0.473]
  - category: bookshelf
    color: purple
    centre: [-0.537, 2.248]
    yaw: -1.5708
    half: [0.182, 0.468, 0.936]
  target: 2
  via: 1
  route:
  - [0.931, 0.155]
  - [-1.025, -0.725]
  - [-0.875, 1.475]
- id: vln-s31000-0080
  kind: vln
  seed: 2052736069
  instruction: walk by the red tv stand, then stop at the blue lamp
  start: [-0.163, -0.506, 1.5747]
  obstacles:
  - category: sofa
    color: yellow
    centre: [2.023, -0.933]
    yaw: 3.1416
    half: [0.407, 0.859, 0.384]
  - category: tv stand
    color: red
    centre: [0.703, 2.202]
    yaw: -1.5708
    half: [0.228, 0.711, 0.533]
  - category: bookshelf
    color: red
    centre: [-2.24, -0.537]
    half: [0.19, 0.489, 0.978]
  - category: lamp
    color: blue
    centre: [2.237, 1.048]
    yaw: 3.1416
    half: [0.193, 0.193, 0.773]
  target: 3
  via: 1
  route:
  - [-0.163, -0.506]
  - [-0.225, 1.125]
  - [1.375, 0.725]
- id: vln-s31000-0081
  kind: vln
  seed: 161832559
  instruction: head past the white armchair and stop near the black bookshelf
  start: [0.346, -0.048, 3.1239]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.175, -1.999]
    yaw: 1.5708
    half: [0.431, 0.91, 0.407]
  - category: bookshelf
    color: black
    centre: [-2.254, -1.624]
    half: [0.176, 0.453, 0.906]
  - category: armchair
    color: white
    centre: [2.009, 1.101]
    yaw: 3.1416
    half: [0.421, 0.447, 0.447]
  - category: tv stand
    color: black
    centre: [-1.015, 2.184]
    yaw: -1.5708
    half: [0.246, 0.765, 0.573]
  target: 1
  via: 2
  route:
  - [0.346, -0.048]
  - [0.725, 1.275]
  - [-1.725, -0.575]
- id: vln-s31000-0082
  kind: vln
  seed: 1111438120
  instruction: go past the orange table and stop next to the blue bookshelf
  start: [1.132, 0.956, -0.7469]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.253, -2.022]
    yaw: 1.5708
    half: [0.408, 0.862, 0.386]
  - category: table
    color: orange
    centre: [1.556, -1.507]
    yaw: 2.9972
    half: [0.405, 0.608, 0.38]
  - category: tv stand
    color: red
    centre: [-2.204, 0.786]
    half: [0.226, 0.705, 0.528]
  - category: armchair
    color: purple
    centre: [-0.659, 0.043]
    yaw: 0.0988
    half: [0.383, 0.407, 0.407]
  - category: bookshelf
    color: blue
    centre: [-2.25, -0.909]
    half: [0.18, 0.462, 0.924]
  - category: plant
    color: brown
    centre: [0.426, 2.206]
    yaw: -1.5708
    half: [0.224, 0.224, 0.498]
  target: 4
  via: 1
  route:
  - [1.132, 0.956]
  - [0.875, -0.375]
  - [-1.475, -1.025]
- id: vln-s31000-0083
  kind: vln
  seed: 1723186809
  instruction: go past the orange armchair and stop next to the blue sofa
  start: [0.935, -1.442, 2.3772]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.094, 1.959]
    yaw: -1.5708
    half: [0.471, 0.995, 0.445]
  - category: armchair
    color: orange
    centre: [-0.353, -1.211]
    yaw: 0.2489
    half: [0.383, 0.407, 0.407]
  - category: table
    color: purple
    centre: [1.758, 0.213]
    yaw: 3.0243
    half: [0.43, 0.644, 0.403]
  - category: bookshelf
    color: purple
    centre: [-2.264, 1.157]
    half: [0.166, 0.427, 0.854]
  - category: lamp
    color: yellow
    centre: [-2.224, 2.188]
    half: [0.206, 0.206, 0.825]
  target: 0
  via: 1
  route:
  - [0.935, -1.442]
  - [-1.075, -0.325]
  - [-1.175, 0.925]
- id: vln-s31000-0084
  kind: vln
  seed: 1952188406
  instruction: head past the grey table and stop near the orange tv stand
  start: [1.595, 0.669, 2.9579]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.028, -1.935]
    yaw: 1.5708
    half: [0.495, 1.045, 0.467]
  - category: tv stand
    color: orange
    centre: [-1.719, 2.205]
    yaw: -1.5708
    half: [0.225, 0.701, 0.526]
  - category: armchair
    color: orange
    centre: [-1.668, 0.019]
    yaw: 3.149
    half: [0.395, 0.419, 0.419]
  - category: table
    color: grey
    centre: [0.447, 1.051]
    yaw: 1.3803
    half: [0.429, 0.644, 0.403]
  target: 1
  via: 3
  route:
  - [1.595, 0.669]
  - [0.825, -0.025]
  - [-1.475, 1.375]
- id: vln-s31000-0085
  kind: vln
  seed: 1766545565
  instruction: head past the yellow armchair and stop near the white sofa
  start: [0.801, -1.924, 2.8099]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.021, 0.035]
    half: [0.409, 0.863, 0.386]
  - category: bookshelf
    color: black
    centre: [-1.986, 2.271]
    yaw: -1.5708
    half: [0.159, 0.409, 0.818]
  - category: armchair
    color: yellow
    centre: [0.916, 0.838]
    yaw: 1.336
    half: [0.432, 0.459, 0.459]
  - category: lamp
    color: red
    centre: [1.227, 2.217]
    yaw: -1.5708
    half: [0.213, 0.213, 0.854]
  target: 0
  via: 2
  route:
  - [0.801, -1.924]
  - [1.575, -0.175]
  - [-1.525, 1.575]
- id: vln-s31000-0086
  kind: vln
  seed: 362181158
  instruction: pass the orange sofa and wait next to the green table
  start: [1.888, 1.757, -1.6154]
  obstacles:
  - category: sofa
    color: orange
    centre: [2.013, 0.275]
    yaw: 3.1416
    half: [0.417, 0.881, 0.394]
  - category: lamp
    color: black
    centre: [-2.219, -0.855]
    half: [0.211, 0.211, 0.845]
  - category: bookshelf
    color: purple
    centre: [-1.225, 2.243]
    yaw: -1.5708
    half: [0.187, 0.48, 0.959]
  - category: table
    color: green
    centre: [-0.29, -0.426]
    yaw: -0.0219
    half: [0.437, 0.656, 0.41]
  target: 3
  via: 0
  route:
  - [1.888, 1.757]
  - [0.725, 1.275]
  - [0.025, 0.875]
- id: vln-s31000-0087
  kind: vln
  seed: 1992034005
  instruction: walk by the brown armchair, then stop at the blue bookshelf
  start: [-0.284, 0.239, 1.5088]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.015, -1.134]
    yaw: 3.1416
    half: [0.415, 0.875, 0.392]
  - category: armchair
    color: brown
    centre: [-0.393, -1.717]
    yaw: 1.3112
    half: [0.408, 0.433, 0.433]
  - category: table
    color: brown
    centre: [-1.845, 1.518]
    yaw: 3.1469
    half: [0.389, 0.583, 0.364]
  - category: plant
    color: orange
    centre: [-1.574, -0.142]
    yaw: 3.313
    half: [0.245, 0.245, 0.545]
  - category: lamp
    color: black
    centre: [1.208, -2.215]
    yaw: 1.5708
    half: [0.215, 0.215, 0.861]
  - category: bookshelf
    color: blue
    centre: [1.562, 2.272]
    yaw: -1.5708
    half: [0.158, 0.405, 0.81]
  target: 5
  via: 1
  route:
  - [-0.284, 0.239]
  - [0.925, -1.525]
  - [0.925, 1.525]
- id: vln-s31000-0088
  kind: vln
  seed: 1718721227
  instruction: head past the grey tv stand and stop near the black plant
  start: [1.22, -1.085, -0.4252]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.354, -1.97]
    yaw: 1.5708
    half: [0.46, 0.971, 0.434]
  - category: lamp
    color: red
    centre: [1.03, -2.238]
    yaw: 1.5708
    half: [0.192, 0.192, 0.766]
  - category: tv stand
    color: grey
    centre: [-2.193, 1.503]
    half: [0.237, 0.738, 0.553]
  - category: plant
    color: black
    centre: [-0.969, 1.263]
    yaw: 4.3383
    half: [0.233, 0.233, 0.518]
  - category: table
    color: black
    centre: [0.27, -1.31]
    yaw: 3.4928
    half: [0.426, 0.639, 0.399]
  - category: armchair
    color: yellow
    centre: [2.033, -0.177]
    yaw: 3.1416
    half: [0.397, 0.422, 0.422]
  target: 3
  via: 2
  route:
  - [1.22, -1.085]
  - [-1.575, 0.225]
  - [-0.425, 0.575]
- id: vln-s31000-0089
  kind: vln
  seed: 1169749600
  instruction: walk by the black plant, then stop at the white armchair
  start: [-1.008, -1.465, 0.2471]
  obstacles:
  - category: sofa
    color: yellow
    centre: [2.011, -1.243]
    yaw: 3.1416
    half: [0.419, 0.884, 0.396]
  - category: plant
    color: black
    centre: [0.803, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.463]
  - category: bookshelf
    color: purple
    centre: [-1.6, 2.247]
    yaw: -1.5708
    half: [0.183, 0.471, 0.941]
  - category: armchair
    color: white
    centre: [-0.044, 2.002]
    yaw: -1.5708
    half: [0.428, 0.455, 0.455]
  - category: table
    color: blue
    centre: [-0.758, -0.273]
    yaw: 4.8653
    half: [0.405, 0.607, 0.38]
  target: 3
  via: 1
  route:
  - [-1.008, -1.465]
  - [0.575, -1.225]
  - [0.375, 0.975]
- id: vln-s31000-0090
  kind: vln
  seed: 1951465329
  instruction: pass the white sofa and wait next to the orange bookshelf
  start: [-1.628, 1.153, 0.632]
  obstacles:
  - category: sofa
    color: white
    centre: [1.313, 1.976]
    yaw: -1.5708
    half: [0.454, 0.959, 0.429]
  - category: bookshelf
    color: orange
    centre: [-2.259, -1.752]
    half: [0.171, 0.441, 0.881]
  - category: table
    color: yellow
    centre: [0.729, -0.939]
    yaw: 1.3672
    half: [0.432, 0.648, 0.405]
  - category: lamp
    color: yellow
    centre: [-0.425, -0.407]
    yaw: 0.2017
    half: [0.21, 0.21, 0.84]
  - category: tv stand
    color: black
    centre: [-0.483, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  target: 1
  via: 0
  route:
  - [-1.628, 1.153]
  - [0.925, 0.875]
  - [-1.525, -1.875]
- id: vln-s31000-0091
  kind: vln
  seed: 1413813340
  instruction: head past the yellow table and stop near the black plant
  start: [1.058, -0.006, -2.1341]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.842, -1.991]
    yaw: 1.5708
    half: [0.439, 0.927, 0.415]
  - category: tv stand
    color: grey
    centre: [-2.199, 1.318]
    half: [0.231, 0.718, 0.539]
  - category: plant
    color: black
    centre: [-0.963, 1.989]
    yaw: 1.2661
    half: [0.219, 0.219, 0.486]
  - category: table
    color: yellow
    centre: [-0.702, -0.22]
    yaw: 2.7872
    half: [0.421, 0.631, 0.395]
  target: 2
  via: 3
  route:
  - [1.058, -0.006]
  - [-0.175, 0.875]
  - [-0.525, 1.275]
- id: vln-s31000-0092
  kind: vln
  seed: 1470458993
  instruction: pass the red lamp and wait next to the green armchair
  start: [-1.178, -1.93, -2.3036]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.984, 1.408]
    half: [0.446, 0.942, 0.421]
  - category: lamp
    color: red
    centre: [-0.018, 0.986]
    yaw: 1.5754
    half: [0.209, 0.209, 0.837]
  - category: tv stand
    color: red
    centre: [-2.219, -0.922]
    half: [0.211, 0.656, 0.492]
  - category: armchair
    color: green
    centre: [1.533, -0.471]
    yaw: 1.7743
    half: [0.385, 0.409, 0.409]
  - category: plant
    color: red
    centre: [2.204, 1.919]
    yaw: 3.1416
    half: [0.226, 0.226, 0.503]
  target: 3
  via: 1
  route:
  - [-1.178, -1.93]
  - [-0.625, 1.875]
  - [0.675, 0.275]
- id: vln-s31000-0093
  kind: vln
  seed: 782759102
  instruction: head past the red armchair and stop near the brown tv stand
  start: [-0.873, -0.029, -0.1511]
  obstacles:
  - category: sofa
    color: orange
    centre: [-2.014, -0.464]
    half: [0.416, 0.878, 0.393]
  - category: tv stand
    color: brown
    centre: [2.219, 0.487]
    yaw: 3.1416
    half: [0.211, 0.657, 0.493]
  - category: bookshelf
    color: black
    centre: [-1.036, -2.253]
    yaw: 1.5708
    half: [0.177, 0.456, 0.912]
  - category: plant
    color: blue
    centre: [-0.198, -2.021]
    yaw: 1.4445
    half: [0.226, 0.226, 0.502]
  - category: armchair
    color: red
    centre: [-2.024, 1.988]
    half: [0.406, 0.432, 0.432]
  target: 1
  via: 4
  route:
  - [-0.873, -0.029]
  - [-0.825, 1.375]
  - [1.325, 0.325]
- id: vln-s31000-0094
  kind: vln
  seed: 830203233
  instruction: head past the black sofa and stop near the grey lamp
  start: [-0.94, 0.278, 2.7842]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.255, 1.981]
    yaw: -1.5708
    half: [0.449, 0.947, 0.424]
  - category: armchair
    color: white
    centre: [1.409, 2.008]
    yaw: -1.5708
    half: [0.422, 0.448, 0.448]
  - category: table
    color: white
    centre: [1.41, -1.049]
    yaw: 3.5407
    half: [0.372, 0.559, 0.349]
  - category: bookshelf
    color: blue
    centre: [2.257, -1.111]
    yaw: 3.1416
    half: [0.173, 0.446, 0.892]
  - category: plant
    color: grey
    centre: [-0.863, -0.702]
    yaw: 0.1592
    half: [0.231, 0.231, 0.513]
  - category: lamp
    color: grey
    centre: [-2.237, -2.033]
    half: [0.193, 0.193, 0.771]
  target: 5
  via: 0
  route:
  - [-0.94, 0.278]
  - [0.375, 1.325]
  - [-1.475, -1.525]
- id: vln-s31000-0095
  kind: vln
  seed: 154881892
  instruction: go around the yellow plant and stop beside the grey tv stand
  start: [1.271, -0.029, -3.0369]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.943, 0.696]
    half: [0.487, 1.028, 0.46]
  - category: plant
    color: yellow
    centre: [0.186, -1.216]
    yaw: -0.0759
    half: [0.218, 0.218, 0.485]
  - category: tv stand
    color: grey
    centre: [-1.119, 2.218]
    yaw: -1.5708
    half: [0.212, 0.659, 0.494]
  - category: armchair
    color: white
    centre: [0.803, 1.811]
    yaw: 4.7794
    half: [0.433, 0.46, 0.46]
  - category: bookshelf
    color: red
    centre: [2.242, 1.139]
    yaw: 3.1416
    half: [0.188, 0.484, 0.967]
  target: 2
  via: 1
  route:
  - [1.271, -0.029]
  - [-0.725, -1.325]
  - [-0.675, 1.425]
- id: vln-s31000-0096
  kind: vln
  seed: 403002480
  instruction: pass the orange table and wait next to the white plant
  start: [-0.89, 0.983, 2.108]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.263, -1.981]
    yaw: 1.5708
    half: [0.449, 0.947, 0.424]
  - category: tv stand
    color: black
    centre: [-2.205, -0.84]
    half: [0.225, 0.699, 0.524]
  - category: table
    color: orange
    centre: [1.528, 1.147]
    yaw: -0.0642
    half: [0.436, 0.654, 0.409]
  - category: bookshelf
    color: orange
    centre: [1.505, 2.253]
    yaw: -1.5708
    half: [0.177, 0.455, 0.91]
  - category: plant
    color: white
    centre: [-0.226, -2.223]
    yaw: 1.5708
    half: [0.207, 0.207, 0.46]
  - category: lamp
    color: yellow
    centre: [2.212, 0.099]
    yaw: 3.1416
    half: [0.218, 0.218, 0.873]
  target: 4
  via: 2
  route:
  - [-0.89, 0.983]
  - [0.325, 0.075]
  - [-0.675, -1.375]
- id: vln-s31000-0097
  kind: vln
  seed: 483397088
  instruction: walk by the orange sofa, then stop at the grey plant
  start: [-1.942, -1.173, 1.9988]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.183, 1.958]
    yaw: -1.5708
    half: [0.472, 0.997, 0.446]
  - category: bookshelf
    color: red
    centre: [1.006, 2.242]
    yaw: -1.5708
    half: [0.188, 0.483, 0.965]
  - category: table
    color: purple
    centre: [-0.241, -1.096]
    yaw: 1.3432
    half: [0.436, 0.655, 0.409]
  - category: armchair
    color: purple
    centre: [1.261, -1.64]
    yaw: 2.7515
    half: [0.409, 0.435, 0.435]
  - category: plant
    color: grey
    centre: [0.329, 0.755]
    yaw: 4.9376
    half: [0.232, 0.232, 0.515]
  - category: lamp
    color: brown
    centre: [2.236, -0.005]
    yaw: 3.1416
    half: [0.194, 0.194, 0.777]
  target: 4
  via: 0
  route:
  - [-1.942, -1.173]
  - [-1.475, 0.725]
  - [0.625, -0.025]
- id: vln-s31000-0098
  kind: vln
  seed: 1007016532
  instruction: head past the grey bookshelf and stop near the yellow sofa
  start: [1.859, -1.342, 2.6813]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.885, 1.963]
    yaw: -1.5708
    half: [0.467, 0.987, 0.441]
  - category: lamp
    color: blue
    centre: [2.232, 1.423]
    yaw: 3.1416
    half: [0.198, 0.198, 0.79]
  - category: armchair
    color: blue
    centre: [0.498, -1.063]
    yaw: 4.5784
    half: [0.372, 0.395, 0.395]
  - category: tv stand
    color: yellow
    centre: [-1.083, -2.208]
    yaw: 1.5708
    half: [0.222, 0.692, 0.519]
  - category: table
    color: brown
    centre: [-0.866, -0.348]
    yaw: 3.528
    half: [0.393, 0.589, 0.368]
  - category: bookshelf
    color: grey
    centre: [1.859, 2.246]
    yaw: -1.5708
    half: [0.184, 0.473, 0.947]
  target: 0
  via: 5
  route:
  - [1.859, -1.342]
  - [1.375, 1.425]
  - [-1.475, 0.875]
- id: vln-s31000-0099
  kind: vln
  seed: 1728110706
  instruction: walk by the brown lamp, then stop at the orange bookshelf
  start: [1.884, -0.338, -3.1224]
  obstacles:
  - category: sofa
    color: black
    centre: [1.025, -1.961]
    yaw: 1.5708
    half: [0.469, 0.991, 0.443]
  - category: bookshelf
    color: orange
    centre: [-2.243, -0.326]
    half: [0.187, 0.48, 0.96]
  - category: table
    color: black
    centre: [0.643, 0.066]
    yaw: 1.4636
    half: [0.362, 0.543, 0.34]
  - category: plant
    color: orange
    centre: [-0.402, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.469]
  - category: lamp
    color: brown
    centre: [1.312, 1.031]
    yaw: 1.5515
    half: [0.183, 0.183, 0.731]
  target: 1
  via: 4
  route:
  - [1.884, -0.338]
  - [0.525, 1.725]
  - [-1.475, -0.775]
- id: vln-s31000-0100
  kind: vln
  seed: 711776723
  instruction: go around the red table and stop beside the orange tv stand
  start: [-0.747, 0.882, 0.8334]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.781, 1.967]
    yaw: -1.5708
    half: [0.463, 0.977, 0.437]
  - category: lamp
    color: green
    centre: [2.249, 0.517]
    yaw: 3.1416
    half: [0.181, 0.181, 0.723]
  - category: table
    color: red
    centre: [0.295, -0.328]
    yaw: 3.4683
    half: [0.42, 0.63, 0.394]
  - category: tv stand
    color: orange
    centre: [2.207, -1.39]
    yaw: 3.1416
    half: [0.223, 0.695, 0.521]
  - category: plant
    color: black
    centre: [-1.762, -2.188]
    yaw: 1.5708
    half: [0.242, 0.242, 0.537]
  target: 3
  via: 2
  route:
  - [-0.747, 0.882]
  - [0.775, -1.625]
  - [1.375, -0.875]
- id: vln-s31000-0101
  kind: vln
  seed: 788302426
  instruction: pass the red sofa and wait next to the white table
  start: [0.561, -1.937, 1.478]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.974, -1.298]
    half: [0.456, 0.962, 0.43]
  - category: armchair
    color: purple
    centre: [1.783, -1.995]
    yaw: 1.5708
    half: [0.435, 0.462, 0.462]
  - category: table
    color: white
    centre: [0.223, 1.261]
    yaw: 0.3694
    half: [0.382, 0.573, 0.358]
  - category: tv stand
    color: orange
    centre: [2.193, 1.651]
    yaw: 3.1416
    half: [0.237, 0.738, 0.554]
  - category: bookshelf
    color: red
    centre: [-0.758, -2.251]
    yaw: 1.5708
    half: [0.179, 0.461, 0.922]
  target: 2
  via: 0
  route:
  - [0.561, -1.937]
  - [-0.675, -0.125]
  - [-0.825, 1.425]
- id: vln-s31000-0102
  kind: vln
  seed: 426331712
  instruction: pass the blue bookshelf and wait next to the blue tv stand
  start: [0.897, 1.802, 2.5612]
  obstacles:
  - category: sofa
    color: purple
    centre: [2.023, 0.653]
    yaw: 3.1416
    half: [0.407, 0.859, 0.384]
  - category: armchair
    color: black
    centre: [-0.949, -2.011]
    yaw: 1.5708
    half: [0.419, 0.445, 0.445]
  - category: bookshelf
    color: blue
    centre: [0.093, -2.251]
    yaw: 1.5708
    half: [0.179, 0.461, 0.923]
  - category: plant
    color: brown
    centre: [1.263, -0.547]
    yaw: 0.3853
    half: [0.241, 0.241, 0.535]
  - category: tv stand
    color: blue
    centre: [-2.216, 0.228]
    half: [0.214, 0.667, 0.5]
  target: 4
  via: 2
  route:
  - [0.897, 1.802]
  - [0.925, -1.425]
  - [-1.475, -0.675]
- id: vln-s31000-0103
  kind: vln
  seed: 1692131881
  instruction: pass the brown sofa and wait next to the red lamp
  start: [0.005, 0.155, 2.8532]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.617, 1.99]
    yaw: -1.5708
    half: [0.44, 0.929, 0.415]
  - category: bookshelf
    color: grey
    centre: [2.244, 0.0]
    yaw: 3.1416
    half: [0.186, 0.479, 0.958]
  - category: lamp
    color: red
    centre: [-1.408, -2.245]
    yaw: 1.5708
    half: [0.185, 0.185, 0.741]
  - category: tv stand
    color: red
    centre: [-0.301, -2.183]
    yaw: 1.5708
    half: [0.247, 0.769, 0.577]
  target: 2
  via: 0
  route:
  - [0.005, 0.155]
  - [-1.075, 1.825]
  - [-1.575, -1.475]
- id: vln-s31000-0104
  kind: vln
  seed: 757920210
  instruction: walk by the yellow lamp, then stop at the green plant
  start: [1.565, 1.194, -1.1139]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.491, 2.012]
    yaw: -1.5708
    half: [0.418, 0.883, 0.395]
  - category: lamp
    color: yellow
    centre: [-2.219, 0.386]
    half: [0.211, 0.211, 0.844]
  - category: table
    color: brown
    centre: [-1.087, -1.154]
    yaw: 1.232
    half: [0.378, 0.567, 0.355]
  - category: tv stand
    color: red
    centre: [1.002, -2.221]
    yaw: 1.5708
    half: [0.209, 0.65, 0.488]
  - category: plant
    color: green
    centre: [1.254, -1.516]
    yaw: 0.0933
    half: [0.204, 0.204, 0.453]
  target: 4
  via: 1
  route:
  - [1.565, 1.194]
  - [-1.825, 1.125]
  - [1.075, -0.675]
- id: vln-s31000-0105
  kind: vln
  seed: 1022426033
  instruction: go past the red lamp and stop next to the yellow plant
  start: [1.049, 1.788, 0.0838]
  obstacles:
  - category: sofa
    color: green
    centre: [1.957, -0.907]
    yaw: 3.1416
    half: [0.473, 0.999, 0.447]
  - category: plant
    color: yellow
    centre: [-0.819, -0.39]
    yaw: 1.4924
    half: [0.209, 0.209, 0.465]
  - category: tv stand
    color: purple
    centre: [-0.887, -2.218]
    yaw: 1.5708
    half: [0.212, 0.658, 0.494]
  - category: bookshelf
    color: orange
    centre: [0.489, -2.27]
    yaw: 1.5708
    half: [0.16, 0.41, 0.82]
  - category: lamp
    color: red
    centre: [-0.787, 1.871]
    yaw: 0.1942
    half: [0.211, 0.211, 0.844]
  target: 1
  via: 4
  route:
  - [1.049, 1.788]
  - [-0.575, 1.125]
  - [-0.825, -1.225]
- id: vln-s31000-0106
  kind: vln
  seed: 1783809045
  instruction: go past the grey sofa and stop next to the orange plant
  start: [-1.112, -0.892, 1.3104]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.507, -1.974]
    yaw: 1.5708
    half: [0.456, 0.963, 0.431]
  - category: armchair
    color: black
    centre: [1.012, 0.911]
    yaw: 3.5054
    half: [0.419, 0.445, 0.445]
  - category: plant
    color: orange
    centre: [-0.596, 2.227]
    yaw: -1.5708
    half: [0.203, 0.203, 0.45]
  - category: lamp
    color: yellow
    centre: [-2.212, -0.619]
    half: [0.218, 0.218, 0.873]
  - category: table
    color: green
    centre: [1.805, -1.33]
    yaw: 0.1922
    half: [0.37, 0.555, 0.347]
  target: 2
  via: 0
  route:
  - [-1.112, -0.892]
  - [0.375, -0.675]
  - [-0.425, 1.475]
- id: vln-s31000-0107
  kind: vln
  seed: 682744223
  instruction: head past the black table and stop near the red tv stand
  start: [-0.625, -0.735, -0.1543]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.949, 0.915]
    half: [0.481, 1.016, 0.455]
  - category: table
    color: black
    centre: [-0.342, 1.484]
    yaw: -0.1651
    half: [0.366, 0.549, 0.343]
  - category: plant
    color: white
    centre: [2.212, -1.508]
    yaw: 3.1416
    half: [0.218, 0.218, 0.483]
  - category: bookshelf
    color: blue
    centre: [2.248, 1.777]
    yaw: 3.1416
    half: [0.182, 0.467, 0.934]
  - category: armchair
    color: green
    centre: [-0.55, -2.064]
    yaw: 1.5708
    half: [0.366, 0.389, 0.389]
  - category: tv stand
    color: red
    centre: [1.268, 2.207]
    yaw: -1.5708
    half: [0.223, 0.694, 0.521]
  target: 5
  via: 1
  route:
  - [-0.625, -0.735]
  - [0.725, 0.475]
  - [0.875, 1.325]
- id: vln-s31000-0108
  kind: vln
  seed: 1730642013
  instruction: go around the white bookshelf and stop beside the black sofa
  start: [-1.579, -0.494, 0.5602]
  obstacles:
  - category: sofa
    color: black
    centre: [2.002, 0.721]
    yaw: 3.1416
    half: [0.428, 0.903, 0.404]
  - category: lamp
    color: brown
    centre: [0.648, -1.394]
    yaw: 1.7735
    half: [0.183, 0.183, 0.731]
  - category: bookshelf
    color: white
    centre: [-0.541, -2.268]
    yaw: 1.5708
    half: [0.162, 0.415, 0.831]
  - category: plant
    color: orange
    centre: [0.862, -0.831]
    yaw: 0.1736
    half: [0.227, 0.227, 0.504]
  - category: armchair
    color: brown
    centre: [1.676, -1.409]
    yaw: 4.693
    half: [0.374, 0.397, 0.397]
  - category: table
    color: grey
    centre: [-0.824, 1.248]
    yaw: 0.2216
    half: [0.437, 0.655, 0.41]
  target: 0
  via: 2
  route:
  - [-1.579, -0.494]
  - [-0.525, -1.225]
  - [1.025, 1.875]
- id: vln-s31000-0109
  kind: vln
  seed: 1466060490
  instruction: pass the white sofa and wait next to the yellow lamp
  start: [-0.717, -1.866, -1.7107]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.005, -0.225]
    half: [0.425, 0.898, 0.402]
  - category: lamp
    color: yellow
    centre: [1.872, -0.155]
    yaw: 3.2136
    half: [0.19, 0.19, 0.759]
  - category: plant
    color: green
    centre: [-2.004, -2.205]
    yaw: 1.5708
    half: [0.225, 0.225, 0.501]
  - category: armchair
    color: grey
    centre: [0.958, 2.064]
    yaw: -1.5708
    half: [0.366, 0.389, 0.389]
  target: 1
  via: 0
  route:
  - [-0.717, -1.866]
  - [-1.025, 0.375]
  - [1.025, -0.225]
- id: vln-s31000-0110
  kind: vln
  seed: 793688356
  instruction: head past the black sofa and stop near the blue bookshelf
  start: [0.98, -1.405, -0.6708]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.006, -0.601]
    half: [0.424, 0.895, 0.4]
  - category: bookshelf
    color: blue
    centre: [2.256, 1.292]
    yaw: 3.1416
    half: [0.174, 0.446, 0.892]
  - category: armchair
    color: blue
    centre: [1.356, 2.033]
    yaw: -1.5708
    half: [0.397, 0.421, 0.421]
  - category: plant
    color: purple
    centre: [0.143, -2.22]
    yaw: 1.5708
    half: [0.21, 0.21, 0.467]
  - category: tv stand
    color: purple
    centre: [2.184, -1.286]
    yaw: 3.1416
    half: [0.246, 0.765, 0.574]
  target: 1
  via: 0
  route:
  - [0.98, -1.405]
  - [-1.075, 1.025]
  - [1.725, 0.275]
- id: vln-s31000-0111
  kind: vln
  seed: 1405546064
  instruction: pass the red armchair and wait next to the brown tv stand
  start: [-1.882, 0.511, -1.8524]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.244, 1.949]
    yaw: -1.5708
    half: [0.481, 1.015, 0.454]
  - category: armchair
    color: red
    centre: [-0.143, 0.331]
    yaw: 3.4955
    half: [0.432, 0.459, 0.459]
  - category: tv stand
    color: brown
    centre: [2.204, 0.167]
    yaw: 3.1416
    half: [0.226, 0.702, 0.527]
  - category: lamp
    color: grey
    centre: [2.221, -1.925]
    yaw: 3.1416
    half: [0.209, 0.209, 0.834]
  - category: bookshelf
    color: blue
    centre: [-2.239, -1.019]
    half: [0.191, 0.49, 0.98]
  target: 2
  via: 1
  route:
  - [-1.882, 0.511]
  - [0.675, -0.575]
  - [1.825, 1.475]
- id: vln-s31000-0112
  kind: vln
  seed: 1829770804
  instruction: walk by the orange sofa, then stop at the brown tv stand
  start: [1.387, -1.325, 2.7453]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.27, 1.964]
    yaw: -1.5708
    half: [0.466, 0.983, 0.44]
  - category: bookshelf
    color: blue
    centre: [-1.66, -2.263]
    yaw: 1.5708
    half: [0.167, 0.429, 0.857]
  - category: tv stand
    color: brown
    centre: [-2.203, -0.689]
    half: [0.227, 0.706, 0.529]
  - category: armchair
    color: blue
    centre: [0.372, -2.014]
    yaw: 1.5708
    half: [0.416, 0.442, 0.442]
  - category: plant
    color: white
    centre: [0.236, 2.212]
    yaw: -1.5708
    half: [0.218, 0.218, 0.485]
  target: 2
  via: 0
  route:
  - [1.387, -1.325]
  - [0.325, 1.275]
  - [-1.425, -0.275]
- id: vln-s31000-0113
  kind: vln
  seed: 1262507954
  instruction: pass the purple armchair and wait next to the brown plant
  start: [1.766, -1.671, 1.8154]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.362, -1.967]
    yaw: 1.5708
    half: [0.463, 0.977, 0.437]
  - category: armchair
    color: purple
    centre: [1.3, -0.037]
    yaw: 1.967
    half: [0.392, 0.417, 0.417]
  - category: lamp
    color: yellow
    centre: [-2.25, 1.705]
    half: [0.18, 0.18, 0.72]
  - category: plant
    color: brown
    centre: [-2.195, 0.112]
    half: [0.235, 0.235, 0.522]
  - category: bookshelf
    color: purple
    centre: [0.232, -2.246]
    yaw: 1.5708
    half: [0.184, 0.474, 0.948]
  target: 3
  via: 1
  route:
  - [1.766, -1.671]
  - [1.725, 1.225]
  - [-1.925, -0.625]
- id: vln-s31000-0114
  kind: vln
  seed: 1768614654
  instruction: head past the red table and stop near the brown sofa
  start: [1.822, -0.59, -2.1856]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.958, -0.654]
    half: [0.472, 0.997, 0.446]
  - category: armchair
    color: white
    centre: [0.517, 1.216]
    yaw: -0.0313
    half: [0.366, 0.389, 0.389]
  - category: tv stand
    color: blue
    centre: [-1.312, 2.184]
    yaw: -1.5708
    half: [0.246, 0.765, 0.574]
  - category: table
    color: red
    centre: [0.341, -1.46]
    yaw: 5.0138
    half: [0.39, 0.585, 0.366]
  - category: lamp
    color: brown
    centre: [-1.063, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.856]
  target: 0
  via: 3
  route:
  - [1.822, -0.59]
  - [1.825, -1.875]
  - [-1.025, 0.575]
- id: vln-s31000-0115
  kind: vln
  seed: 1876186635
  instruction: go past the yellow bookshelf and stop next to the white armchair
  start: [-1.66, 1.742, -1.1633]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.976, 0.634]
    yaw: 3.1416
    half: [0.454, 0.958, 0.429]
  - category: tv stand
    color: yellow
    centre: [-2.208, 0.264]
    half: [0.222, 0.689, 0.517]
  - category: lamp
    color: grey
    centre: [1.776, -0.835]
    yaw: 3.2357
    half: [0.209, 0.209, 0.836]
  - category: bookshelf
    color: yellow
    centre: [1.742, 2.268]
    yaw: -1.5708
    half: [0.162, 0.417, 0.833]
  - category: armchair
    color: white
    centre: [0.238, -2.046]
    yaw: 1.5708
    half: [0.384, 0.408, 0.408]
  - category: table
    color: black
    centre: [-0.885, 0.638]
    yaw: 1.2624
    half: [0.364, 0.546, 0.341]
  target: 4
  via: 3
  route:
  - [-1.66, 1.742]
  - [0.825, 1.425]
  - [0.525, -0.975]
- id: vln-s31000-0116
  kind: vln
  seed: 53250818
  instruction: head past the orange table and stop near the purple armchair
  start: [1.689, 1.038, 0.9044]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.863, 2.008]
    yaw: -1.5708
    half: [0.422, 0.891, 0.398]
  - category: lamp
    color: purple
    centre: [-0.9, 1.488]
    yaw: 0.2717
    half: [0.186, 0.186, 0.743]
  - category: table
    color: orange
    centre: [-1.31, -1.533]
    yaw: 1.8821
    half: [0.414, 0.622, 0.389]
  - category: plant
    color: orange
    centre: [-2.221, 2.048]
    half: [0.209, 0.209, 0.465]
  - category: armchair
    color: purple
    centre: [-1.331, 0.202]
    yaw: -0.0428
    half: [0.425, 0.452, 0.452]
  target: 4
  via: 2
  route:
  - [1.689, 1.038]
  - [0.275, -1.625]
  - [-0.375, -0.225]
- id: vln-s31000-0117
  kind: vln
  seed: 502655744
  instruction: head past the grey sofa and stop near the grey table
  start: [-1.688, -1.833, 0.3768]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.947, 1.342]
    yaw: 3.1416
    half: [0.483, 1.02, 0.456]
  - category: table
    color: grey
    centre: [0.318, 1.492]
    yaw: 4.9636
    half: [0.411, 0.616, 0.385]
  - category: armchair
    color: blue
    centre: [-2.015, -0.816]
    half: [0.415, 0.441, 0.441]
  - category: lamp
    color: brown
    centre: [-0.506, -2.243]
    yaw: 1.5708
    half: [0.187, 0.187, 0.749]
  target: 1
  via: 0
  route:
  - [-1.688, -1.833]
  - [1.725, -0.375]
  - [0.375, 0.525]
- id: vln-s31000-0118
  kind: vln
  seed: 2093654338
  instruction: go past the red armchair and stop next to the green bookshelf
  start: [-0.088, 1.431, -2.9551]
  obstacles:
  - category: sofa
    color: green
    centre: [1.987, -0.545]
    yaw: 3.1416
    half: [0.443, 0.935, 0.418]
  - category: tv stand
    color: black
    centre: [0.155, -2.191]
    yaw: 1.5708
    half: [0.239, 0.745, 0.559]
  - category: bookshelf
    color: green
    centre: [-2.269, -0.369]
    half: [0.161, 0.413, 0.827]
  - category: lamp
    color: green
    centre: [0.049, 2.226]
    yaw: -1.5708
    half: [0.204, 0.204, 0.816]
  - category: plant
    color: green
    centre: [-1.686, -2.2]
    yaw: 1.5708
    half: [0.23, 0.23, 0.511]
  - category: armchair
    color: red
    centre: [1.401, 2.009]
    yaw: -1.5708
    half: [0.421, 0.448, 0.448]
  target: 2
  via: 5
  route:
  - [-0.088, 1.431]
  - [1.675, 0.925]
  - [-1.575, -0.275]
- id: vln-s31000-0119
  kind: vln
  seed: 916095188
  instruction: go around the orange armchair and stop beside the red plant
  start: [-0.612, -1.345, -0.9129]
  obstacles:
  - category: sofa
    color: white
    centre: [1.945, 1.03]
    yaw: 3.1416
    half: [0.485, 1.023, 0.458]
  - category: table
    color: red
    centre: [-0.934, 1.39]
    yaw: 0.031
    half: [0.386, 0.579, 0.362]
  - category: bookshelf
    color: black
    centre: [-1.31, 2.255]
    yaw: -1.5708
    half: [0.175, 0.45, 0.899]
  - category: armchair
    color: orange
    centre: [0.164, -0.689]
    yaw: 0.3615
    half: [0.361, 0.384, 0.384]
  - category: plant
    color: red
    centre: [-2.194, 0.875]
    half: [0.236, 0.236, 0.524]
  target: 4
  via: 3
  route:
  - [-0.612, -1.345]
  - [0.475, 0.625]
  - [-1.625, 0.225]
- id: vln-s31000-0120
  kind: vln
  seed: 1023409731
  instruction: go past the yellow lamp and stop next to the blue tv stand
  start: [0.112, -1.839, -0.4647]
  obstacles:
  - category: sofa
    color: red
    centre: [2.017, -1.015]
    yaw: 3.1416
    half: [0.413, 0.873, 0.391]
  - category: table
    color: blue
    centre: [0.708, 1.753]
    yaw: 4.8799
    half: [0.396, 0.593, 0.371]
  - category: bookshelf
    color: purple
    centre: [-2.258, -1.612]
    half: [0.172, 0.442, 0.885]
  - category: lamp
    color: yellow
    centre: [2.247, 1.614]
    yaw: 3.1416
    half: [0.183, 0.183, 0.734]
  - category: tv stand
    color: blue
    centre: [-2.185, 0.198]
    half: [0.245, 0.762, 0.571]
  - category: plant
    color: green
    centre: [-1.888, 1.898]
    yaw: 4.6714
    half: [0.22, 0.22, 0.49]
  target: 4
  via: 3
  route:
  - [0.112, -1.839]
  - [1.575, 0.975]
  - [-1.325, 0.525]
- id: vln-s31000-0121
  kind: vln
  seed: 2123041618
  instruction: go past the purple table and stop next to the green bookshelf
  start: [-0.771, -0.655, 0.8571]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.988, 1.276]
    half: [0.442, 0.934, 0.418]
  - category: plant
    color: blue
    centre: [-2.208, -2.118]
    half: [0.222, 0.222, 0.493]
  - category: table
    color: purple
    centre: [0.313, 1.454]
    yaw: 4.423
    half: [0.379, 0.568, 0.355]
  - category: tv stand
    color: red
    centre: [2.183, -0.641]
    yaw: 3.1416
    half: [0.247, 0.769, 0.577]
  - category: bookshelf
    color: green
    centre: [-0.927, 2.241]
    yaw: -1.5708
    half: [0.189, 0.487, 0.974]
  - category: armchair
    color: green
    centre: [-1.752, -1.183]
    yaw: -0.0655
    half: [0.363, 0.386, 0.386]
  target: 4
  via: 2
  route:
  - [-0.771, -0.655]
  - [0.725, 0.275]
  - [-0.975, 1.525]
- id: vln-s31000-0122
  kind: vln
  seed: 1207638795
  instruction: walk by the green sofa, then stop at the white bookshelf
  start: [1.079, -1.803, -0.6474]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.977, 1.952]
    yaw: -1.5708
    half: [0.478, 1.009, 0.452]
  - category: table
    color: brown
    centre: [-0.005, -1.001]
    yaw: 3.3798
    half: [0.416, 0.623, 0.39]
  - category: tv stand
    color: red
    centre: [-2.212, -0.576]
    half: [0.218, 0.678, 0.509]
  - category: bookshelf
    color: white
    centre: [2.24, 1.117]
    yaw: 3.1416
    half: [0.19, 0.489, 0.978]
  target: 3
  via: 0
  route:
  - [1.079, -1.803]
  - [-0.725, 0.675]
  - [1.425, 1.425]
- id: vln-s31000-0123
  kind: vln
  seed: 1069249451
  instruction: go past the purple plant and stop next to the blue sofa
  start: [-1.949, -0.96, -0.26]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.645, 2.012]
    yaw: -1.5708
    half: [0.418, 0.882, 0.394]
  - category: plant
    color: purple
    centre: [1.823, -1.855]
    yaw: -0.0746
    half: [0.247, 0.247, 0.548]
  - category: lamp
    color: red
    centre: [-2.204, 2.247]
    yaw: -1.5708
    half: [0.183, 0.183, 0.733]
  - category: armchair
    color: blue
    centre: [-0.408, -1.702]
    yaw: -0.1917
    half: [0.398, 0.423, 0.423]
  target: 0
  via: 1
  route:
  - [-1.949, -0.96]
  - [0.975, -1.675]
  - [-0.875, 1.575]
- id: vln-s31000-0124
  kind: vln
  seed: 343969895
  instruction: go around the white table and stop beside the yellow bookshelf
  start: [1.437, -0.964, 2.2208]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.887, 1.954]
    yaw: -1.5708
    half: [0.476, 1.004, 0.449]
  - category: tv stand
    color: grey
    centre: [-0.781, -2.221]
    yaw: 1.5708
    half: [0.209, 0.649, 0.487]
  - category: bookshelf
    color: yellow
    centre: [1.588, 2.269]
    yaw: -1.5708
    half: [0.161, 0.413, 0.826]
  - category: table
    color: white
    centre: [-1.491, 0.315]
    yaw: 4.8299
    half: [0.366, 0.549, 0.343]
  - category: lamp
    color: blue
    centre: [0.865, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.864]
  target: 2
  via: 3
  route:
  - [1.437, -0.964]
  - [-0.425, -0.425]
  - [0.825, 1.575]
- id: vln-s31000-0125
  kind: vln
  seed: 1564482598
  instruction: pass the red armchair and wait next to the blue bookshelf
  start: [0.901, -1.533, -1.1792]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.944, -0.373]
    yaw: 3.1416
    half: [0.486, 1.026, 0.459]
  - category: plant
    color: grey
    centre: [1.837, 2.215]
    yaw: -1.5708
    half: [0.215, 0.215, 0.477]
  - category: bookshelf
    color: blue
    centre: [-2.239, 0.655]
    half: [0.191, 0.492, 0.984]
  - category: armchair
    color: red
    centre: [0.648, 2.038]
    yaw: -1.5708
    half: [0.392, 0.416, 0.416]
  - category: tv stand
    color: blue
    centre: [-1.001, 2.201]
    yaw: -1.5708
    half: [0.229, 0.712, 0.534]
  target: 2
  via: 3
  route:
  - [0.901, -1.533]
  - [0.575, 0.875]
  - [-1.475, 1.025]
- id: vln-s31000-0126
  kind: vln
  seed: 330719184
  instruction: head past the white lamp and stop near the white sofa
  start: [-1.87, 1.699, -1.9505]
  obstacles:
  - category: sofa
    color: white
    centre: [1.936, 0.758]
    yaw: 3.1416
    half: [0.494, 1.042, 0.466]
  - category: tv stand
    color: green
    centre: [0.909, 2.221]
    yaw: -1.5708
    half: [0.209, 0.651, 0.488]
  - category: bookshelf
    color: yellow
    centre: [2.261, -1.328]
    yaw: 3.1416
    half: [0.169, 0.434, 0.869]
  - category: lamp
    color: white
    centre: [0.867, -1.991]
    yaw: 2.925
    half: [0.188, 0.188, 0.753]
  - category: plant
    color: brown
    centre: [-0.43, 2.209]
    yaw: -1.5708
    half: [0.221, 0.221, 0.491]
  - category: armchair
    color: black
    centre: [-1.041, -0.881]
    yaw: 1.548
    half: [0.402, 0.427, 0.427]
  target: 0
  via: 3
  route:
  - [-1.87, 1.699]
  - [0.275, -1.225]
  - [0.825, 1.175]
- id: vln-s31000-0127
  kind: vln
  seed: 1091815652
  instruction: walk by the blue sofa, then stop at the purple plant
  start: [-1.532, -1.846, -1.426]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.757, 1.985]
    yaw: -1.5708
    half: [0.445, 0.94, 0.42]
  - category: tv stand
    color: yellow
    centre: [2.22, 1.583]
    yaw: 3.1416
    half: [0.21, 0.655, 0.491]
  - category: plant
    color: purple
    centre: [2.216, 0.308]
    yaw: 3.1416
    half: [0.214, 0.214, 0.476]
  - category: table
    color: orange
    centre: [-0.12, -0.376]
    yaw: -0.2983
    half: [0.365, 0.547, 0.342]
  target: 2
  via: 0
  route:
  - [-1.532, -1.846]
  - [-0.825, 0.925]
  - [1.775, -0.375]
- id: vln-s31000-0128
  kind: vln
  seed: 1694404286
  instruction: head past the purple plant and stop near the yellow tv stand
  start: [0.443, -0.927, 2.1841]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.435, -1.985]
    yaw: 1.5708
    half: [0.445, 0.939, 0.42]
  - category: tv stand
    color: yellow
    centre: [-2.222, 0.907]
    half: [0.208, 0.647, 0.485]
  - category: plant
    color: purple
    centre: [2.213, 0.519]
    yaw: 3.1416
    half: [0.217, 0.217, 0.483]
  - category: armchair
    color: white
    centre: [-1.047, 1.421]
    yaw: 3.5124
    half: [0.37, 0.393, 0.393]
  target: 1
  via: 2
  route:
  - [0.443, -0.927]
  - [1.225, 1.175]
  - [-1.475, 0.025]
- id: vln-s31000-0129
  kind: vln
  seed: 151165721
  instruction: walk by the blue sofa, then stop at the orange plant
  start: [1.088, -0.985, 2.3475]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.42, 1.963]
    yaw: -1.5708
    half: [0.467, 0.987, 0.442]
  - category: plant
    color: orange
    centre: [-1.801, 0.005]
    yaw: -0.1286
    half: [0.246, 0.246, 0.548]
  - category: bookshelf
    color: red
    centre: [0.895, -2.253]
    yaw: 1.5708
    half: [0.177, 0.454, 0.909]
  - category: tv stand
    color: green
    centre: [2.224, -1.534]
    yaw: 3.1416
    half: [0.206, 0.64, 0.48]
  target: 1
  via: 0
  route:
  - [1.088, -0.985]
  - [1.725, 0.825]
  - [-1.775, -0.925]
- id: vln-s31000-0130
  kind: vln
  seed: 819752491
  instruction: walk by the orange sofa, then stop at the black plant
  start: [-1.694, 0.274, 0.9827]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.474, 1.985]
    yaw: -1.5708
    half: [0.445, 0.94, 0.421]
  - category: table
    color: white
    centre: [-0.289, 0.987]
    yaw: 4.5311
    half: [0.425, 0.637, 0.398]
  - category: bookshelf
    color: yellow
    centre: [-2.239, 1.21]
    half: [0.191, 0.492, 0.984]
  - category: plant
    color: black
    centre: [0.55, -1.101]
    yaw: 1.5545
    half: [0.204, 0.204, 0.454]
  - category: tv stand
    color: blue
    centre: [-0.257, -2.197]
    yaw: 1.5708
    half: [0.233, 0.726, 0.545]
  - category: lamp
    color: green
    centre: [-2.184, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.788]
  target: 3
  via: 0
  route:
  - [-1.694, 0.274]
  - [1.725, 0.975]
  - [1.225, -0.575]
- id: vln-s31000-0131
  kind: vln
  seed: 4116669
  instruction: go around the red lamp and stop beside the red sofa
  start: [1.603, -0.809, 2.4436]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.479, 1.971]
    yaw: -1.5708
    half: [0.459, 0.968, 0.433]
  - category: lamp
    color: red
    centre: [-0.745, -2.22]
    yaw: 1.5708
    half: [0.21, 0.21, 0.842]
  - category: plant
    color: green
    centre: [-2.226, 1.55]
    half: [0.204, 0.204, 0.454]
  - category: table
    color: blue
    centre: [-1.377, -1.425]
    yaw: 1.8657
    half: [0.383, 0.575, 0.359]
  target: 0
  via: 1
  route:
  - [1.603, -0.809]
  - [0.325, -1.875]
  - [-0.275, 0.875]
- id: vln-s31000-0132
  kind: vln
  seed: 1938442761
  instruction: pass the yellow table and wait next to the yellow armchair
  start: [-0.808, -0.611, 2.3214]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.963, -1.015]
    half: [0.467, 0.985, 0.441]
  - category: lamp
    color: black
    centre: [-0.3, 0.194]
    yaw: 3.1004
    half: [0.186, 0.186, 0.746]
  - category: armchair
    color: yellow
    centre: [2.061, -1.248]
    yaw: 3.1416
    half: [0.369, 0.392, 0.392]
  - category: table
    color: yellow
    centre: [1.277, 1.184]
    yaw: 5.0776
    half: [0.396, 0.594, 0.371]
  - category: plant
    color: brown
    centre: [-0.456, -2.185]
    yaw: 1.5708
    half: [0.245, 0.245, 0.543]
  - category: bookshelf
    color: purple
    centre: [0.897, -2.272]
    yaw: 1.5708
    half: [0.158, 0.406, 0.812]
  target: 2
  via: 3
  route:
  - [-0.808, -0.611]
  - [1.725, 0.225]
  - [1.175, -0.525]
- id: vln-s31000-0133
  kind: vln
  seed: 308341726
  instruction: pass the white sofa and wait next to the purple lamp
  start: [-1.522, 1.59, 1.822]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.95, -0.218]
    half: [0.48, 1.013, 0.453]
  - category: tv stand
    color: blue
    centre: [-0.439, -2.207]
    yaw: 1.5708
    half: [0.223, 0.694, 0.52]
  - category: lamp
    color: purple
    centre: [-0.228, -1.2]
    yaw: 4.3778
    half: [0.198, 0.198, 0.792]
  - category: bookshelf
    color: green
    centre: [0.154, 2.252]
    yaw: -1.5708
    half: [0.178, 0.457, 0.914]
  target: 2
  via: 0
  route:
  - [-1.522, 1.59]
  - [-0.825, 0.475]
  - [0.625, -0.925]
- id: vln-s31000-0134
  kind: vln
  seed: 2117985760
  instruction: walk by the purple lamp, then stop at the purple sofa
  start: [1.659, 1.357, -1.6869]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.146, -2.006]
    yaw: 1.5708
    half: [0.424, 0.895, 0.4]
  - category: armchair
    color: black
    centre: [1.406, -0.018]
    yaw: 1.9424
    half: [0.375, 0.399, 0.399]
  - category: bookshelf
    color: purple
    centre: [0.669, 2.248]
    yaw: -1.5708
    half: [0.182, 0.469, 0.938]
  - category: plant
    color: green
    centre: [-0.007, 1.513]
    yaw: 1.5424
    half: [0.213, 0.213, 0.473]
  - category: lamp
    color: purple
    centre: [-0.811, -1.26]
    yaw: 4.876
    half: [0.187, 0.187, 0.747]
  - category: tv stand
    color: blue
    centre: [-0.984, 2.209]
    yaw: -1.5708
    half: [0.221, 0.687, 0.515]
  target: 0
  via: 4
  route:
  - [1.659, 1.357]
  - [-1.525, -0.775]
  - [0.325, -0.925]
- id: vln-s31000-0135
  kind: vln
  seed: 1251601409
  instruction: head past the white table and stop near the red bookshelf
  start: [1.243, 1.005, -1.589]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.004, -0.806]
    half: [0.426, 0.9, 0.403]
  - category: table
    color: white
    centre: [-0.5, 1.422]
    yaw: 1.6401
    half: [0.423, 0.635, 0.397]
  - category: bookshelf
    color: red
    centre: [-1.645, -2.239]
    yaw: 1.5708
    half: [0.191, 0.492, 0.984]
  - category: armchair
    color: orange
    centre: [0.655, 2.053]
    yaw: -1.5708
    half: [0.377, 0.401, 0.401]
  target: 2
  via: 1
  route:
  - [1.243, 1.005]
  - [-1.725, 1.125]
  - [-0.825, -1.525]
- id: vln-s31000-0136
  kind: vln
  seed: 1419650899
  instruction: head past the red armchair and stop near the green tv stand
  start: [-1.613, -0.48, 0.6361]
  obstacles:
  - category: sofa
    color: red
    centre: [1.255, -2.011]
    yaw: 1.5708
    half: [0.419, 0.884, 0.395]
  - category: bookshelf
    color: grey
    centre: [-2.25, -1.748]
    half: [0.18, 0.463, 0.926]
  - category: lamp
    color: red
    centre: [0.905, -0.135]
    yaw: 3.0817
    half: [0.205, 0.205, 0.82]
  - category: armchair
    color: red
    centre: [0.748, 0.82]
    yaw: 0.0016
    half: [0.387, 0.412, 0.412]
  - category: tv stand
    color: green
    centre: [2.19, 1.318]
    yaw: 3.1416
    half: [0.24, 0.747, 0.56]
  target: 4
  via: 3
  route:
  - [-1.613, -0.48]
  - [-0.075, -0.375]
  - [1.925, -0.025]
- id: vln-s31000-0137
  kind: vln
  seed: 48984129
  instruction: go around the red bookshelf and stop beside the red sofa
  start: [0.272, -1.094, -2.5287]
  obstacles:
  - category: sofa
    color: red
    centre: [1.053, 1.981]
    yaw: -1.5708
    half: [0.449, 0.947, 0.424]
  - category: tv stand
    color: red
    centre: [2.19, 0.542]
    yaw: 3.1416
    half: [0.24, 0.746, 0.559]
  - category: bookshelf
    color: red
    centre: [-0.571, -2.247]
    yaw: 1.5708
    half: [0.183, 0.471, 0.942]
  - category: plant
    color: brown
    centre: [2.084, -2.185]
    yaw: 1.5708
    half: [0.245, 0.245, 0.545]
  - category: table
    color: brown
    centre: [-1.173, 1.369]
    yaw: 2.8673
    half: [0.367, 0.551, 0.344]
  - category: lamp
    color: purple
    centre: [-0.568, 0.45]
    yaw: 3.2374
    half: [0.202, 0.202, 0.807]
  target: 0
  via: 2
  route:
  - [0.272, -1.094]
  - [-0.975, -1.275]
  - [0.325, 0.925]
- id: vln-s31000-0138
  kind: vln
  seed: 596299342
  instruction: head past the black sofa and stop near the red plant
  start: [1.628, -0.33, -0.7983]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.33, 2.014]
    yaw: -1.5708
    half: [0.416, 0.879, 0.393]
  - category: plant
    color: red
    centre: [-1.677, 0.364]
    yaw: 1.6143
    half: [0.244, 0.244, 0.542]
  - category: bookshelf
    color: yellow
    centre: [0.941, -2.238]
    yaw: 1.5708
    half: [0.192, 0.494, 0.987]
  - category: armchair
    color: purple
    centre: [-0.72, -2.029]
    yaw: 1.5708
    half: [0.401, 0.426, 0.426]
  target: 1
  via: 0
  route:
  - [1.628, -0.33]
  - [-0.025, 1.025]
  - [-1.175, -0.375]
- id: vln-s31000-0139
  kind: vln
  seed: 1138133173
  instruction: head past the green armchair and stop near the red bookshelf
  start: [-1.878, 0.889, 3.0037]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.727, -1.981]
    yaw: 1.5708
    half: [0.449, 0.947, 0.424]
  - category: tv stand
    color: purple
    centre: [2.219, -1.397]
    yaw: 3.1416
    half: [0.211, 0.657, 0.493]
  - category: table
    color: green
    centre: [0.47, 0.056]
    yaw: 2.7867
    half: [0.371, 0.557, 0.348]
  - category: bookshelf
    color: red
    centre: [0.733, 2.251]
    yaw: -1.5708
    half: [0.179, 0.461, 0.922]
  - category: armchair
    color: green
    centre: [-0.674, -0.723]
    yaw: 4.8824
    half: [0.406, 0.431, 0.431]
  - category: plant
    color: orange
    centre: [2.212, 1.267]
    yaw: 3.1416
    half: [0.218, 0.218, 0.484]
  target: 3
  via: 4
  route:
  - [-1.878, 0.889]
  - [-1.375, -1.675]
  - [0.575, 1.525]
- id: vln-s31000-0140
  kind: vln
  seed: 984585128
  instruction: go around the yellow armchair and stop beside the orange sofa
  start: [-1.153, -1.698, 2.7328]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.248, 1.937]
    yaw: -1.5708
    half: [0.493, 1.041, 0.466]
  - category: lamp
    color: brown
    centre: [2.223, 1.977]
    yaw: 3.1416
    half: [0.207, 0.207, 0.827]
  - category: tv stand
    color: yellow
    centre: [2.208, -1.013]
    yaw: 3.1416
    half: [0.222, 0.689, 0.517]
  - category: armchair
    color: yellow
    centre: [1.023, -2.011]
    yaw: 1.5708
    half: [0.419, 0.445, 0.445]
  - category: table
    color: grey
    centre: [-0.744, 0.121]
    yaw: -0.3146
    half: [0.409, 0.613, 0.383]
  - category: bookshelf
    color: brown
    centre: [2.238, 0.415]
    yaw: 3.1416
    half: [0.192, 0.493, 0.985]
  target: 0
  via: 3
  route:
  - [-1.153, -1.698]
  - [0.025, -1.025]
  - [-1.825, 0.775]
- id: vln-s31000-0141
  kind: vln
  seed: 1392183235
  instruction: go past the green bookshelf and stop next to the purple tv stand
  start: [0.993, 0.836, -2.2183]
  obstacles:
  - category: sofa
    color: white
    centre: [0.619, 2.018]
    yaw: -1.5708
    half: [0.412, 0.87, 0.389]
  - category: lamp
    color: purple
    centre: [-1.786, 2.227]
    yaw: -1.5708
    half: [0.203, 0.203, 0.813]
  - category: bookshelf
    color: green
    centre: [-2.252, -1.213]
    half: [0.178, 0.457, 0.913]
  - category: tv stand
    color: purple
    centre: [-0.376, -2.194]
    yaw: 1.5708
    half: [0.236, 0.733, 0.55]
  target: 3
  via: 2
  route:
  - [0.993, 0.836]
  - [-1.525, -0.125]
  - [0.875, -1.925]
- id: vln-s31000-0142
  kind: vln
  seed: 521983690
  instruction: go past the red plant and stop next to the orange armchair
  start: [-0.99, 1.854, -2.7725]
  obstacles:
  - category: sofa
    color: grey
    centre: [-2.022, -1.204]
    half: [0.408, 0.862, 0.386]
  - category: tv stand
    color: purple
    centre: [-2.225, 0.441]
    half: [0.205, 0.636, 0.477]
  - category: armchair
    color: orange
    centre: [0.775, -2.0]
    yaw: 1.5708
    half: [0.43, 0.457, 0.457]
  - category: table
    color: blue
    centre: [1.523, 1.615]
    yaw: 3.3882
    half: [0.397, 0.596, 0.372]
  - category: lamp
    color: white
    centre: [1.635, -0.936]
    yaw: -0.1047
    half: [0.184, 0.184, 0.736]
  - category: plant
    color: red
    centre: [-0.761, -0.238]
    yaw: 0.0781
    half: [0.223, 0.223, 0.496]
  target: 2
  via: 5
  route:
  - [-0.99, 1.854]
  - [-0.825, 0.725]
  - [-0.325, -1.625]
- id: vln-s31000-0143
  kind: vln
  seed: 1369434070
  instruction: walk by the grey plant, then stop at the red sofa
  start: [-1.581, -1.397, -3.028]
  obstacles:
  - category: sofa
    color: red
    centre: [1.962, 0.428]
    yaw: 3.1416
    half: [0.468, 0.988, 0.442]
  - category: armchair
    color: red
    centre: [0.09, 1.402]
    yaw: 0.0911
    half: [0.396, 0.421, 0.421]
  - category: lamp
    color: brown
    centre: [2.141, 2.21]
    yaw: -1.5708
    half: [0.22, 0.22, 0.879]
  - category: plant
    color: grey
    centre: [-1.128, -0.287]
    yaw: -0.0008
    half: [0.203, 0.203, 0.451]
  target: 0
  via: 3
  route:
  - [-1.581, -1.397]
  - [-0.325, -0.525]
  - [0.875, -0.625]
- id: vln-s31000-0144
  kind: vln
  seed: 703965260
  instruction: go around the yellow armchair and stop beside the red lamp
  start: [-1.855, -1.018, 0.029]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.342, -2.02]
    yaw: 1.5708
    half: [0.41, 0.866, 0.387]
  - category: lamp
    color: red
    centre: [1.551, 0.064]
    yaw: 4.5418
    half: [0.205, 0.205, 0.818]
  - category: armchair
    color: yellow
    centre: [-1.991, 1.685]
    half: [0.439, 0.466, 0.466]
  - category: plant
    color: purple
    centre: [2.209, -2.03]
    yaw: 3.1416
    half: [0.221, 0.221, 0.491]
  - category: table
    color: red
    centre: [-1.072, 0.091]
    yaw: 1.6039
    half: [0.439, 0.659, 0.412]
  - category: tv stand
    color: white
    centre: [0.787, 2.205]
    yaw: -1.5708
    half: [0.225, 0.701, 0.526]
  target: 1
  via: 2
  route:
  - [-1.855, -1.018]
  - [-0.675, 1.425]
  - [0.775, 0.375]
- id: vln-s31000-0145
  kind: vln
  seed: 336109793
  instruction: go around the grey sofa and stop beside the brown tv stand
  start: [0.013, 1.816, 2.569]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.422, -2.015]
    yaw: 1.5708
    half: [0.415, 0.876, 0.392]
  - category: bookshelf
    color: purple
    centre: [2.241, 0.148]
    yaw: 3.1416
    half: [0.189, 0.487, 0.974]
  - category: plant
    color: white
    centre: [-0.019, -2.183]
    yaw: 1.5708
    half: [0.247, 0.247, 0.548]
  - category: armchair
    color: white
    centre: [-2.034, 0.705]
    half: [0.396, 0.421, 0.421]
  - category: tv stand
    color: brown
    centre: [2.205, -1.674]
    yaw: 3.1416
    half: [0.225, 0.699, 0.524]
  target: 4
  via: 0
  route:
  - [0.013, 1.816]
  - [-0.625, -0.975]
  - [1.425, -1.175]
- id: vln-s31000-0146
  kind: vln
  seed: 1283850008
  instruction: walk by the orange sofa, then stop at the purple armchair
  start: [0.711, -1.444, 2.1373]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.943, 0.008]
    half: [0.487, 1.027, 0.459]
  - category: lamp
    color: white
    centre: [1.598, -1.152]
    yaw: 1.6455
    half: [0.218, 0.218, 0.873]
  - category: bookshelf
    color: black
    centre: [1.717, -2.243]
    yaw: 1.5708
    half: [0.187, 0.482, 0.964]
  - category: armchair
    color: purple
    centre: [0.188, 1.401]
    yaw: 1.9087
    half: [0.434, 0.461, 0.461]
  target: 3
  via: 0
  route:
  - [0.711, -1.444]
  - [-0.625, -0.725]
  - [-0.075, 0.225]
- id: vln-s31000-0147
  kind: vln
  seed: 1549671179
  instruction: go past the green bookshelf and stop next to the blue lamp
  start: [0.902, 0.804, -2.7773]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.445, 2.006]
    yaw: -1.5708
    half: [0.424, 0.894, 0.4]
  - category: lamp
    color: blue
    centre: [0.864, -2.225]
    yaw: 1.5708
    half: [0.205, 0.205, 0.822]
  - category: tv stand
    color: orange
    centre: [-0.415, 2.221]
    yaw: -1.5708
    half: [0.209, 0.651, 0.488]
  - category: armchair
    color: purple
    centre: [-1.709, -0.324]
    yaw: 4.9805
    half: [0.39, 0.415, 0.415]
  - category: bookshelf
    color: green
    centre: [-2.243, 1.801]
    half: [0.187, 0.481, 0.962]
  target: 1
  via: 4
  route:
  - [0.902, 0.804]
  - [-1.275, 1.075]
  - [0.975, -1.425]
- id: vln-s31000-0148
  kind: vln
  seed: 174878159
  instruction: go around the yellow armchair and stop beside the green sofa
  start: [-1.483, -1.824, 2.2799]
  obstacles:
  - category: sofa
    color: green
    centre: [1.994, 0.764]
    yaw: 3.1416
    half: [0.436, 0.921, 0.412]
  - category: plant
    color: purple
    centre: [0.992, -1.255]
    yaw: 0.2019
    half: [0.234, 0.234, 0.519]
  - category: armchair
    color: yellow
    centre: [-0.948, -0.426]
    yaw: 3.04
    half: [0.38, 0.403, 0.403]
  - category: tv stand
    color: red
    centre: [-2.218, 1.46]
    half: [0.212, 0.659, 0.494]
  - category: table
    color: white
    centre: [-0.516, 1.323]
    yaw: 1.6536
    half: [0.395, 0.592, 0.37]
  target: 0
  via: 2
  route:
  - [-1.483, -1.824]
  - [-1.575, 0.575]
  - [0.875, 0.975]
- id: vln-s31000-0149
  kind: vln
  seed: 498590765
  instruction: go past the orange sofa and stop next to the yellow armchair
  start: [-0.941, -1.817, 2.9131]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.971, -0.442]
    half: [0.459, 0.969, 0.434]
  - category: armchair
    color: yellow
    centre: [2.01, -1.518]
    yaw: 3.1416
    half: [0.42, 0.446, 0.446]
  - category: tv stand
    color: brown
    centre: [-2.192, 1.535]
    half: [0.238, 0.739, 0.555]
  - category: lamp
    color: purple
    centre: [0.65, 1.945]
    yaw: 1.6345
    half: [0.196, 0.196, 0.782]
  - category: bookshelf
    color: blue
    centre: [0.714, -2.241]
    yaw: 1.5708
    half: [0.189, 0.486, 0.971]
  target: 1
  via: 0
  route:
  - [-0.941, -1.817]
  - [-0.975, 0.975]
  - [0.975, -1.225]
- id: vln-s31000-0150
  kind: vln
  seed: 1424834424
  instruction: go around the yellow plant and stop beside the orange tv stand
  start: [0.312, -1.186, 0.6782]
  obstacles:
  - category: sofa
    color: black
    centre: [1.977, 0.867]
    yaw: 3.1416
    half: [0.453, 0.957, 0.428]
  - category: lamp
    color: green
    centre: [-2.224, -1.077]
    half: [0.206, 0.206, 0.826]
  - category: plant
    color: yellow
    centre: [-2.192, -1.955]
    half: [0.238, 0.238, 0.529]
  - category: tv stand
    color: orange
    centre: [-1.342, 2.217]
    yaw: -1.5708
    half: [0.213, 0.662, 0.496]
  - category: bookshelf
    color: brown
    centre: [2.265, -1.517]
    yaw: 3.1416
    half: [0.165, 0.425, 0.85]
  - category: armchair
    color: yellow
    centre: [-0.733, -0.223]
    yaw: 1.2307
    half: [0.361, 0.383, 0.383]
  target: 3
  via: 2
  route:
  - [0.312, -1.186]
  - [-1.325, -1.725]
  - [-1.575, 1.375]
- id: vln-s31000-0151
  kind: vln
  seed: 1275204162
  instruction: head past the brown bookshelf and stop near the purple armchair
  start: [1.013, -1.792, -1.5477]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.958, -1.382]
    half: [0.472, 0.996, 0.446]
  - category: bookshelf
    color: brown
    centre: [0.011, -2.25]
    yaw: 1.5708
    half: [0.18, 0.462, 0.924]
  - category: armchair
    color: purple
    centre: [-2.043, 1.4]
    half: [0.387, 0.411, 0.411]
  - category: plant
    color: black
    centre: [-1.037, -1.768]
    yaw: 2.9562
    half: [0.244, 0.244, 0.541]
  target: 2
  via: 1
  route:
  - [1.013, -1.792]
  - [-0.375, -1.225]
  - [-1.175, 0.575]
- id: vln-s31000-0152
  kind: vln
  seed: 256283268
  instruction: head past the purple plant and stop near the black sofa
  start: [1.085, -0.985, 1.6964]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.999, 1.131]
    half: [0.431, 0.911, 0.407]
  - category: plant
    color: purple
    centre: [0.875, 2.185]
    yaw: -1.5708
    half: [0.245, 0.245, 0.544]
  - category: lamp
    color: orange
    centre: [1.955, -2.231]
    yaw: 1.5708
    half: [0.199, 0.199, 0.795]
  - category: bookshelf
    color: orange
    centre: [-2.248, -1.081]
    half: [0.182, 0.467, 0.934]
  - category: table
    color: grey
    centre: [-0.573, -1.271]
    yaw: 1.2907
    half: [0.437, 0.655, 0.409]
  - category: armchair
    color: red
    centre: [-0.09, 1.486]
    yaw: 4.5786
    half: [0.405, 0.43, 0.43]
  target: 0
  via: 1
  route:
  - [1.085, -0.985]
  - [1.325, 1.375]
  - [-1.625, -0.375]
- id: vln-s31000-0153
  kind: vln
  seed: 1281510519
  instruction: go around the orange plant and stop beside the grey lamp
  start: [1.632, 1.114, -0.3502]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.281, -1.969]
    yaw: 1.5708
    half: [0.461, 0.973, 0.435]
  - category: bookshelf
    color: yellow
    centre: [-0.755, 2.24]
    yaw: -1.5708
    half: [0.19, 0.488, 0.975]
  - category: plant
    color: orange
    centre: [0.779, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.466]
  - category: table
    color: red
    centre: [-0.205, 0.261]
    yaw: 4.9165
    half: [0.402, 0.603, 0.377]
  - category: lamp
    color: grey
    centre: [-2.218, -0.604]
    half: [0.212, 0.212, 0.849]
  target: 4
  via: 2
  route:
  - [1.632, 1.114]
  - [0.025, 1.575]
  - [-1.475, -0.575]
- id: vln-s31000-0154
  kind: vln
  seed: 285455631
  instruction: walk by the black table, then stop at the red sofa
  start: [0.822, 1.21, -2.7647]
  obstacles:
  - category: sofa
    color: red
    centre: [0.403, -1.941]
    yaw: 1.5708
    half: [0.489, 1.033, 0.462]
  - category: tv stand
    color: purple
    centre: [-2.19, -0.177]
    half: [0.24, 0.747, 0.56]
  - category: lamp
    color: orange
    centre: [1.781, 1.502]
    yaw: 5.0221
    half: [0.215, 0.215, 0.858]
  - category: table
    color: black
    centre: [-0.273, 0.809]
    yaw: 2.8749
    half: [0.4, 0.6, 0.375]
  target: 0
  via: 3
  route:
  - [0.822, 1.21]
  - [-1.375, -0.175]
  - [-0.025, -0.925]
- id: vln-s31000-0155
  kind: vln
  seed: 399680888
  instruction: walk by the white sofa, then stop at the red armchair
  start: [0.947, 0.148, -0.0531]
  obstacles:
  - category: sofa
    color: white
    centre: [0.773, -1.952]
    yaw: 1.5708
    half: [0.478, 1.009, 0.451]
  - category: armchair
    color: red
    centre: [-2.02, 0.443]
    half: [0.41, 0.435, 0.435]
  - category: plant
    color: blue
    centre: [2.22, 1.932]
    yaw: 3.1416
    half: [0.21, 0.21, 0.466]
  - category: bookshelf
    color: black
    centre: [2.266, -0.731]
    yaw: 3.1416
    half: [0.164, 0.421, 0.843]
  target: 1
  via: 0
  route:
  - [0.947, 0.148]
  - [-0.275, -0.925]
  - [-1.225, -0.575]
- id: vln-s31000-0156
  kind: vln
  seed: 1465424015
  instruction: head past the green table and stop near the black tv stand
  start: [1.661, 1.632, 3.0122]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.839, -1.971]
    yaw: 1.5708
    half: [0.459, 0.97, 0.434]
  - category: plant
    color: black
    centre: [0.239, 0.718]
    yaw: 4.8902
    half: [0.245, 0.245, 0.544]
  - category: tv stand
    color: black
    centre: [-2.197, 1.3]
    half: [0.233, 0.724, 0.543]
  - category: table
    color: green
    centre: [1.579, -1.019]
    yaw: -0.1317
    half: [0.4, 0.6, 0.375]
  - category: bookshelf
    color: brown
    centre: [-2.268, -1.299]
    half: [0.162, 0.416, 0.831]
  target: 2
  via: 3
  route:
  - [1.661, 1.632]
  - [1.625, 0.225]
  - [-1.375, 1.525]
- id: vln-s31000-0157
  kind: vln
  seed: 762014087
  instruction: head past the purple armchair and stop near the grey table
  start: [1.463, 1.681, -1.2807]
  obstacles:
  - category: sofa
    color: brown
    centre: [-2.02, 0.493]
    half: [0.41, 0.865, 0.387]
  - category: armchair
    color: purple
    centre: [2.052, -1.905]
    yaw: 3.1416
    half: [0.378, 0.402, 0.402]
  - category: tv stand
    color: green
    centre: [-1.298, -2.202]
    yaw: 1.5708
    half: [0.228, 0.708, 0.531]
  - category: table
    color: grey
    centre: [-0.925, -1.183]
    yaw: 3.1213
    half: [0.409, 0.613, 0.383]
  - category: plant
    color: green
    centre: [0.283, 1.941]
    yaw: 4.8981
    half: [0.229, 0.229, 0.509]
  target: 3
  via: 1
  route:
  - [1.463, 1.681]
  - [0.825, -1.925]
  - [0.175, -0.675]
- id: vln-s31000-0158
  kind: vln
  seed: 930598158
  instruction: head past the brown tv stand and stop near the grey sofa
  start: [-1.747, 1.903, 0.9548]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.905, -1.94]
    yaw: 1.5708
    half: [0.49, 1.034, 0.463]
  - category: bookshelf
    color: purple
    centre: [2.258, 0.704]
    yaw: 3.1416
    half: [0.172, 0.442, 0.884]
  - category: tv stand
    color: brown
    centre: [0.686, 2.183]
    yaw: -1.5708
    half: [0.247, 0.768, 0.576]
  - category: table
    color: purple
    centre: [-0.108, -0.257]
    yaw: 0.161
    half: [0.429, 0.643, 0.402]
  - category: plant
    color: blue
    centre: [1.623, 0.264]
    yaw: 0.1685
    half: [0.203, 0.203, 0.451]
  target: 0
  via: 2
  route:
  - [-1.747, 1.903]
  - [1.025, 1.175]
  - [-0.675, -1.425]
- id: vln-s31000-0159
  kind: vln
  seed: 1863950712
  instruction: pass the orange armchair and wait next to the green plant
  start: [1.502, 0.983, -0.805]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.001, 0.157]
    half: [0.429, 0.905, 0.405]
  - category: lamp
    color: black
    centre: [0.442, -0.23]
    yaw: 2.7761
    half: [0.204, 0.204, 0.814]
  - category: bookshelf
    color: orange
    centre: [-1.082, -2.256]
    yaw: 1.5708
    half: [0.174, 0.448, 0.895]
  - category: plant
    color: green
    centre: [1.084, -1.882]
    yaw: 4.8841
    half: [0.208, 0.208, 0.463]
  - category: armchair
    color: orange
    centre: [0.825, 2.053]
    yaw: -1.5708
    half: [0.377, 0.401, 0.401]
  target: 3
  via: 4
  route:
  - [1.502, 0.983]
  - [-0.275, 1.525]
  - [1.725, -1.325]
- id: vln-s31000-0160
  kind: vln
  seed: 891108788
  instruction: pass the purple armchair and wait next to the purple lamp
  start: [0.738, -0.953, 3.0532]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.028, -2.012]
    yaw: 1.5708
    half: [0.418, 0.883, 0.395]
  - category: armchair
    color: purple
    centre: [0.189, 1.564]
    yaw: 1.41
    half: [0.42, 0.447, 0.447]
  - category: tv stand
    color: purple
    centre: [-2.188, 0.152]
    half: [0.242, 0.753, 0.565]
  - category: lamp
    color: purple
    centre: [1.881, 1.895]
    yaw: 4.7587
    half: [0.212, 0.212, 0.847]
  - category: plant
    color: yellow
    centre: [-0.139, -1.117]
    yaw: 1.4628
    half: [0.227, 0.227, 0.505]
  target: 3
  via: 1
  route:
  - [0.738, -0.953]
  - [-0.825, 0.625]
  - [1.325, 1.125]
- id: vln-s31000-0161
  kind: vln
  seed: 1425044978
  instruction: go past the yellow armchair and stop next to the brown sofa
  start: [-1.247, -1.932, -0.7969]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.002, 0.827]
    yaw: 3.1416
    half: [0.428, 0.903, 0.404]
  - category: armchair
    color: yellow
    centre: [-1.67, 0.005]
    yaw: 1.414
    half: [0.408, 0.434, 0.434]
  - category: bookshelf
    color: grey
    centre: [0.911, -2.264]
    yaw: 1.5708
    half: [0.166, 0.427, 0.854]
  - category: table
    color: blue
    centre: [-0.584, 0.695]
    yaw: 1.2395
    half: [0.427, 0.64, 0.4]
  target: 0
  via: 1
  route:
  - [-1.247, -1.932]
  - [-0.925, -0.975]
  - [0.925, -0.125]
- id: vln-s31000-0162
  kind: vln
  seed: 1136078994
  instruction: pass the blue armchair and wait next to the blue table
  start: [-1.92, 0.192, -1.3777]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.017, -0.524]
    yaw: 3.1416
    half: [0.413, 0.872, 0.39]
  - category: table
    color: blue
    centre: [0.772, 1.473]
    yaw: 5.03
    half: [0.414, 0.621, 0.388]
  - category: tv stand
    color: yellow
    centre: [-0.365, 2.192]
    yaw: -1.5708
    half: [0.238, 0.74, 0.555]
  - category: armchair
    color: blue
    centre: [-0.079, -0.785]
    yaw: 4.8328
    half: [0.434, 0.461, 0.461]
  - category: plant
    color: yellow
    centre: [2.186, 1.86]
    yaw: 3.1416
    half: [0.244, 0.244, 0.542]
  target: 1
  via: 3
  route:
  - [-1.92, 0.192]
  - [-1.325, -1.325]
  - [0.775, 0.425]
- id: vln-s31000-0163
  kind: vln
  seed: 1931649447
  instruction: walk by the blue lamp, then stop at the purple armchair
  start: [-0.819, -0.971, -2.5144]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-2.009, -0.392]
    half: [0.421, 0.888, 0.397]
  - category: tv stand
    color: purple
    centre: [0.441, -2.186]
    yaw: 1.5708
    half: [0.244, 0.759, 0.569]
  - category: lamp
    color: blue
    centre: [0.327, -1.164]
    yaw: 0.3787
    half: [0.192, 0.192, 0.767]
  - category: armchair
    color: purple
    centre: [2.044, -0.274]
    yaw: 3.1416
    half: [0.386, 0.41, 0.41]
  - category: bookshelf
    color: brown
    centre: [2.268, 0.824]
    yaw: 3.1416
    half: [0.162, 0.417, 0.834]
  target: 3
  via: 2
  route:
  - [-0.819, -0.971]
  - [-0.125, -0.175]
  - [1.925, -1.225]
- id: vln-s31000-0164
  kind: vln
  seed: 1623727981
  instruction: walk by the white bookshelf, then stop at the black lamp
  start: [-1.013, 0.795, 1.5688]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.991, -1.082]
    yaw: 3.1416
    half: [0.439, 0.928, 0.415]
  - category: lamp
    color: black
    centre: [0.651, -2.21]
    yaw: 1.5708
    half: [0.22, 0.22, 0.878]
  - category: armchair
    color: green
    centre: [0.622, 0.253]
    yaw: 1.3802
    half: [0.437, 0.465, 0.465]
  - category: bookshelf
    color: white
    centre: [2.239, 1.672]
    yaw: 3.1416
    half: [0.191, 0.491, 0.982]
  - category: tv stand
    color: black
    centre: [0.95, 2.185]
    yaw: -1.5708
    half: [0.245, 0.762, 0.571]
  target: 1
  via: 3
  route:
  - [-1.013, 0.795]
  - [1.525, 0.975]
  - [0.175, -1.475]
- id: vln-s31000-0165
  kind: vln
  seed: 1450149790
  instruction: walk by the blue plant, then stop at the purple lamp
  start: [0.735, -1.094, 2.854]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.804, -1.97]
    yaw: 1.5708
    half: [0.46, 0.97, 0.434]
  - category: plant
    color: blue
    centre: [-1.562, 1.121]
    yaw: 2.7623
    half: [0.211, 0.211, 0.469]
  - category: tv stand
    color: red
    centre: [2.196, -0.735]
    yaw: 3.1416
    half: [0.234, 0.727, 0.545]
  - category: bookshelf
    color: red
    centre: [0.101, 2.259]
    yaw: -1.5708
    half: [0.171, 0.44, 0.88]
  - category: lamp
    color: purple
    centre: [-2.237, 1.169]
    half: [0.193, 0.193, 0.774]
  - category: armchair
    color: red
    centre: [-2.062, -0.656]
    half: [0.368, 0.391, 0.391]
  target: 4
  via: 1
  route:
  - [0.735, -1.094]
  - [-0.875, 1.625]
  - [-1.725, 0.375]
- id: vln-s31000-0166
  kind: vln
  seed: 1266281278
  instruction: go around the red plant and stop beside the yellow bookshelf
  start: [-1.909, -1.051, -1.8971]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.46, -1.983]
    yaw: 1.5708
    half: [0.447, 0.943, 0.422]
  - category: bookshelf
    color: yellow
    centre: [-0.988, 2.247]
    yaw: -1.5708
    half: [0.183, 0.472, 0.943]
  - category: plant
    color: red
    centre: [-2.222, -2.132]
    half: [0.208, 0.208, 0.463]
  - category: tv stand
    color: grey
    centre: [2.214, -0.643]
    yaw: 3.1416
    half: [0.216, 0.673, 0.504]
  - category: table
    color: brown
    centre: [-0.817, 0.326]
    yaw: 0.2762
    half: [0.369, 0.554, 0.346]
  target: 1
  via: 2
  route:
  - [-1.909, -1.051]
  - [-1.125, -1.875]
  - [-1.925, 1.725]
- id: vln-s31000-0167
  kind: vln
  seed: 1750287248
  instruction: walk by the grey plant, then stop at the brown armchair
  start: [-1.577, 1.416, -1.7801]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.96, -1.401]
    half: [0.47, 0.991, 0.443]
  - category: armchair
    color: brown
    centre: [1.659, 0.52]
    yaw: 1.4747
    half: [0.413, 0.439, 0.439]
  - category: bookshelf
    color: green
    centre: [-2.251, 0.894]
    half: [0.179, 0.46, 0.921]
  - category: plant
    color: grey
    centre: [0.648, 2.215]
    yaw: -1.5708
    half: [0.215, 0.215, 0.478]
  target: 1
  via: 3
  route:
  - [-1.577, 1.416]
  - [0.225, 1.125]
  - [0.675, 1.275]
- id: vln-s31000-0168
  kind: vln
  seed: 870526132
  instruction: head past the grey table and stop near the brown bookshelf
  start: [0.422, -0.854, 2.0741]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.201, -1.943]
    yaw: 1.5708
    half: [0.487, 1.027, 0.46]
  - category: plant
    color: purple
    centre: [2.193, 0.094]
    yaw: 3.1416
    half: [0.237, 0.237, 0.526]
  - category: bookshelf
    color: brown
    centre: [-2.251, -1.41]
    half: [0.179, 0.46, 0.92]
  - category: table
    color: grey
    centre: [-0.268, 0.491]
    yaw: 4.5431
    half: [0.431, 0.646, 0.404]
  - category: armchair
    color: purple
    centre: [1.998, 1.889]
    yaw: 3.1416
    half: [0.432, 0.459, 0.459]
  target: 2
  via: 3
  route:
  - [0.422, -0.854]
  - [0.225, 1.725]
  - [-1.425, -0.775]
- id: vln-s31000-0169
  kind: vln
  seed: 963142545
  instruction: head past the black lamp and stop near the red armchair
  start: [-0.534, 0.277, -0.6489]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.936, 0.344]
    half: [0.494, 1.042, 0.466]
  - category: plant
    color: blue
    centre: [-1.093, -1.305]
    yaw: 0.1854
    half: [0.233, 0.233, 0.518]
  - category: lamp
    color: black
    centre: [1.842, 1.004]
    yaw: 3.0135
    half: [0.184, 0.184, 0.736]
  - category: armchair
    color: red
    centre: [2.059, -1.721]
    yaw: 3.1416
    half: [0.371, 0.394, 0.394]
  target: 3
  via: 2
  route:
  - [-0.534, 0.277]
  - [1.075, 1.725]
  - [1.025, -1.775]
- id: vln-s31000-0170
  kind: vln
  seed: 1567008735
  instruction: go around the grey plant and stop beside the orange armchair
  start: [0.202, 1.357, 2.0786]
  obstacles:
  - category: sofa
    color: green
    centre: [1.967, -1.384]
    yaw: 3.1416
    half: [0.463, 0.977, 0.437]
  - category: plant
    color: grey
    centre: [-2.184, -1.364]
    half: [0.246, 0.246, 0.548]
  - category: table
    color: green
    centre: [-1.325, 0.065]
    yaw: 3.5296
    half: [0.404, 0.607, 0.379]
  - category: lamp
    color: orange
    centre: [1.627, 0.001]
    yaw: -0.3823
    half: [0.194, 0.194, 0.776]
  - category: tv stand
    color: blue
    centre: [1.565, 2.215]
    yaw: -1.5708
    half: [0.215, 0.67, 0.502]
  - category: armchair
    color: orange
    centre: [0.903, -1.554]
    yaw: -0.1795
    half: [0.409, 0.435, 0.435]
  target: 5
  via: 1
  route:
  - [0.202, 1.357]
  - [-1.375, -1.925]
  - [0.425, -0.525]
- id: vln-s31000-0171
  kind: vln
  seed: 319029651
  instruction: go past the yellow tv stand and stop next to the blue bookshelf
  start: [-0.864, 0.502, 2.6665]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.993, 1.178]
    half: [0.437, 0.924, 0.413]
  - category: tv stand
    color: yellow
    centre: [2.185, 0.75]
    yaw: 3.1416
    half: [0.245, 0.761, 0.571]
  - category: armchair
    color: orange
    centre: [0.23, 2.034]
    yaw: -1.5708
    half: [0.396, 0.42, 0.42]
  - category: bookshelf
    color: blue
    centre: [0.343, -2.252]
    yaw: 1.5708
    half: [0.178, 0.457, 0.914]
  target: 3
  via: 1
  route:
  - [-0.864, 0.502]
  - [1.275, 1.025]
  - [-0.375, -1.425]
- id: vln-s31000-0172
  kind: vln
  seed: 934864155
  instruction: pass the red sofa and wait next to the red armchair
  start: [1.491, -1.918, 2.9978]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.979, -0.999]
    half: [0.451, 0.953, 0.426]
  - category: plant
    color: brown
    centre: [-0.201, -0.995]
    yaw: 3.1825
    half: [0.227, 0.227, 0.504]
  - category: bookshelf
    color: blue
    centre: [1.585, 2.26]
    yaw: -1.5708
    half: [0.17, 0.438, 0.877]
  - category: armchair
    color: red
    centre: [-0.562, 0.838]
    yaw: 1.8125
    half: [0.433, 0.46, 0.46]
  target: 3
  via: 0
  route:
  - [1.491, -1.918]
  - [-0.925, -1.675]
  - [-1.725, 0.825]
- id: vln-s31000-0173
  kind: vln
  seed: 1356537550
  instruction: go past the white table and stop next to the orange lamp
  start: [1.184, -1.908, 2.522]
  obstacles:
  - category: sofa
    color: green
    centre: [1.984, 0.012]
    yaw: 3.1416
    half: [0.446, 0.943, 0.422]
  - category: armchair
    color: blue
    centre: [-0.322, -1.997]
    yaw: 1.5708
    half: [0.433, 0.46, 0.46]
  - category: tv stand
    color: yellow
    centre: [-0.778, 2.189]
    yaw: -1.5708
    half: [0.241, 0.751, 0.563]
  - category: lamp
    color: orange
    centre: [1.556, 2.224]
    yaw: -1.5708
    half: [0.206, 0.206, 0.825]
  - category: table
    color: white
    centre: [-1.452, 0.462]
    yaw: 1.5853
    half: [0.435, 0.653, 0.408]
  - category: bookshelf
    color: purple
    centre: [-2.259, -0.795]
    half: [0.171, 0.439, 0.877]
  target: 3
  via: 4
  route:
  - [1.184, -1.908]
  - [-0.025, 1.125]
  - [0.875, 1.725]
- id: vln-s31000-0174
  kind: vln
  seed: 818631594
  instruction: head past the yellow sofa and stop near the black bookshelf
  start: [1.948, -1.271, -2.324]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.048, -1.943]
    yaw: 1.5708
    half: [0.487, 1.027, 0.46]
  - category: table
    color: green
    centre: [-0.295, 0.916]
    yaw: 3.0234
    half: [0.375, 0.562, 0.351]
  - category: bookshelf
    color: black
    centre: [0.436, 2.252]
    yaw: -1.5708
    half: [0.178, 0.459, 0.918]
  - category: tv stand
    color: red
    centre: [2.207, 0.454]
    yaw: 3.1416
    half: [0.223, 0.693, 0.52]
  - category: plant
    color: orange
    centre: [0.16, -0.112]
    yaw: 4.7811
    half: [0.205, 0.205, 0.456]
  target: 2
  via: 0
  route:
  - [1.948, -1.271]
  - [-1.425, -1.025]
  - [0.675, 1.475]
- id: vln-s31000-0175
  kind: vln
  seed: 2146043313
  instruction: go past the yellow table and stop next to the green sofa
  start: [1.828, 1.097, -2.6681]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.972, 0.106]
    half: [0.458, 0.966, 0.432]
  - category: armchair
    color: yellow
    centre: [-1.769, -2.068]
    yaw: 1.5708
    half: [0.362, 0.385, 0.385]
  - category: tv stand
    color: grey
    centre: [1.599, -2.218]
    yaw: 1.5708
    half: [0.212, 0.659, 0.495]
  - category: table
    color: yellow
    centre: [-0.339, 0.243]
    yaw: -0.2117
    half: [0.372, 0.557, 0.348]
  - category: lamp
    color: yellow
    centre: [-2.22, 2.153]
    half: [0.21, 0.21, 0.841]
  target: 0
  via: 3
  route:
  - [1.828, 1.097]
  - [0.775, -0.525]
  - [-1.075, -1.125]
- id: vln-s31000-0176
  kind: vln
  seed: 2040855535
  instruction: head past the red armchair and stop near the brown table
  start: [0.649, -1.862, 2.4903]
  obstacles:
  - category: sofa
    color: purple
    centre: [2.011, -0.484]
    yaw: 3.1416
    half: [0.419, 0.885, 0.396]
  - category: table
    color: brown
    centre: [-1.294, 0.771]
    yaw: 4.5768
    half: [0.407, 0.61, 0.381]
  - category: armchair
    color: red
    centre: [1.544, 1.279]
    yaw: 2.9485
    half: [0.385, 0.409, 0.409]
  - category: tv stand
    color: white
    centre: [1.633, 2.19]
    yaw: -1.5708
    half: [0.24, 0.746, 0.559]
  - category: lamp
    color: orange
    centre: [-0.116, -1.185]
    yaw: 4.6701
    half: [0.201, 0.201, 0.803]
  - category: plant
    color: white
    centre: [-1.712, -0.078]
    yaw: 2.7901
    half: [0.209, 0.209, 0.465]
  target: 1
  via: 2
  route:
  - [0.649, -1.862]
  - [0.475, 1.375]
  - [-0.225, -0.025]
- id: vln-s31000-0177
  kind: vln
  seed: 1468336987
  instruction: head past the brown plant and stop near the grey tv stand
  start: [-1.683, -0.364, 0.3368]
  obstacles:
  - category: sofa
    color: green
    centre: [0.422, 1.957]
    yaw: -1.5708
    half: [0.473, 0.999, 0.447]
  - category: tv stand
    color: grey
    centre: [0.854, -2.189]
    yaw: 1.5708
    half: [0.241, 0.749, 0.562]
  - category: table
    color: green
    centre: [-0.646, -0.239]
    yaw: 2.9776
    half: [0.397, 0.596, 0.373]
  - category: plant
    color: brown
    centre: [-2.211, 1.861]
    half: [0.219, 0.219, 0.487]
  target: 1
  via: 3
  route:
  - [-1.683, -0.364]
  - [-1.225, 1.725]
  - [-0.525, -1.925]
- id: vln-s31000-0178
  kind: vln
  seed: 284584804
  instruction: head past the orange tv stand and stop near the white plant
  start: [-0.942, 1.475, 0.8026]
  obstacles:
  - category: sofa
    color: green
    centre: [2.015, -1.033]
    yaw: 3.1416
    half: [0.415, 0.875, 0.392]
  - category: table
    color: grey
    centre: [-1.403, 0.252]
    yaw: -0.27
    half: [0.416, 0.623, 0.39]
  - category: lamp
    color: grey
    centre: [1.238, -1.064]
    yaw: -0.2764
    half: [0.189, 0.189, 0.755]
  - category: tv stand
    color: orange
    centre: [-0.875, -2.217]
    yaw: 1.5708
    half: [0.213, 0.661, 0.496]
  - category: plant
    color: white
    centre: [0.129, -0.954]
    yaw: -0.2784
    half: [0.236, 0.236, 0.525]
  target: 4
  via: 3
  route:
  - [-0.942, 1.475]
  - [-1.475, -1.225]
  - [-0.675, -1.175]
- id: vln-s31000-0179
  kind: vln
  seed: 825248861
  instruction: go around the orange sofa and stop beside the white tv stand
  start: [1.686, -0.099, 0.6354]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.121, 1.979]
    yaw: -1.5708
    half: [0.451, 0.952, 0.426]
  - category: armchair
    color: black
    centre: [-1.25, -2.04]
    yaw: 1.5708
    half: [0.39, 0.414, 0.414]
  - category: table
    color: white
    centre: [1.026, -1.359]
    yaw: -0.2874
    half: [0.434, 0.652, 0.407]
  - category: tv stand
    color: white
    centre: [-2.188, -1.494]
    half: [0.242, 0.753, 0.565]
  target: 3
  via: 0
  route:
  - [1.686, -0.099]
  - [0.975, 0.875]
  - [-1.725, -0.225]
- id: vln-s31000-0180
  kind: vln
  seed: 1953124225
  instruction: walk by the red sofa, then stop at the purple plant
  start: [0.981, -1.341, -0.7543]
  obstacles:
  - category: sofa
    color: red
    centre: [2.002, -0.941]
    yaw: 3.1416
    half: [0.428, 0.904, 0.405]
  - category: plant
    color: purple
    centre: [-1.759, -0.485]
    yaw: 1.3524
    half: [0.208, 0.208, 0.463]
  - category: tv stand
    color: blue
    centre: [-1.493, 2.218]
    yaw: -1.5708
    half: [0.212, 0.661, 0.496]
  - category: lamp
    color: red
    centre: [2.221, 2.182]
    yaw: 3.1416
    half: [0.209, 0.209, 0.836]
  target: 1
  via: 0
  route:
  - [0.981, -1.341]
  - [1.475, 0.575]
  - [-1.825, -1.275]
- id: vln-s31000-0181
  kind: vln
  seed: 1454459376
  instruction: go around the grey table and stop beside the brown sofa
  start: [1.21, -0.917, 0.85]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.978, -0.221]
    half: [0.452, 0.955, 0.427]
  - category: lamp
    color: white
    centre: [-1.221, 2.238]
    yaw: -1.5708
    half: [0.192, 0.192, 0.767]
  - category: armchair
    color: blue
    centre: [2.069, -1.975]
    yaw: 3.1416
    half: [0.361, 0.384, 0.384]
  - category: table
    color: grey
    centre: [0.505, 0.845]
    yaw: 1.7805
    half: [0.396, 0.593, 0.371]
  target: 0
  via: 3
  route:
  - [1.21, -0.917]
  - [-0.725, 1.575]
  - [-1.575, -1.775]
- id: vln-s31000-0182
  kind: vln
  seed: 867922333
  instruction: head past the blue armchair and stop near the purple sofa
  start: [-1.357, 1.82, -2.8068]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.952, 0.611]
    yaw: 3.1416
    half: [0.478, 1.009, 0.451]
  - category: armchair
    color: blue
    centre: [-2.053, -0.461]
    half: [0.377, 0.401, 0.401]
  - category: table
    color: yellow
    centre: [-0.307, 0.119]
    yaw: 4.857
    half: [0.415, 0.622, 0.389]
  - category: bookshelf
    color: purple
    centre: [0.123, 2.258]
    yaw: -1.5708
    half: [0.172, 0.443, 0.886]
  target: 0
  via: 1
  route:
  - [-1.357, 1.82]
  - [-1.375, 0.775]
  - [0.925, -0.825]
- id: vln-s31000-0183
  kind: vln
  seed: 676774532
  instruction: go around the blue sofa and stop beside the purple lamp
  start: [-1.894, -1.872, 0.5533]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.397, 1.978]
    yaw: -1.5708
    half: [0.452, 0.955, 0.427]
  - category: armchair
    color: grey
    centre: [0.86, -0.137]
    yaw: 1.3517
    half: [0.415, 0.441, 0.441]
  - category: table
    color: green
    centre: [-0.178, 1.405]
    yaw: -0.3248
    half: [0.361, 0.542, 0.338]
  - category: lamp
    color: purple
    centre: [-0.827, 2.237]
    yaw: -1.5708
    half: [0.193, 0.193, 0.773]
  target: 3
  via: 0
  route:
  - [-1.894, -1.872]
  - [1.425, 0.825]
  - [-1.475, 1.675]
- id: vln-s31000-0184
  kind: vln
  seed: 1767028180
  instruction: head past the green sofa and stop near the white armchair
  start: [0.649, -1.031, -2.7632]
  obstacles:
  - category: sofa
    color: green
    centre: [2.004, -0.176]
    yaw: 3.1416
    half: [0.426, 0.899, 0.402]
  - category: armchair
    color: white
    centre: [-1.009, 2.053]
    yaw: -1.5708
    half: [0.377, 0.401, 0.401]
  - category: table
    color: white
    centre: [1.098, 1.109]
    yaw: 3.1249
    half: [0.374, 0.56, 0.35]
  - category: bookshelf
    color: blue
    centre: [2.242, 1.447]
    yaw: 3.1416
    half: [0.188, 0.483, 0.965]
  - category: plant
    color: red
    centre: [-2.19, -1.747]
    half: [0.24, 0.24, 0.534]
  target: 1
  via: 0
  route:
  - [0.649, -1.031]
  - [1.725, -1.725]
  - [-1.775, 1.125]
- id: vln-s31000-0185
  kind: vln
  seed: 609828927
  instruction: pass the blue armchair and wait next to the white tv stand
  start: [1.263, -1.629, 1.7937]
  obstacles:
  - category: sofa
    color: red
    centre: [0.05, 1.989]
    yaw: -1.5708
    half: [0.441, 0.93, 0.416]
  - category: plant
    color: green
    centre: [-0.695, -2.192]
    yaw: 1.5708
    half: [0.238, 0.238, 0.53]
  - category: armchair
    color: blue
    centre: [1.88, 2.046]
    yaw: -1.5708
    half: [0.384, 0.408, 0.408]
  - category: tv stand
    color: white
    centre: [-2.184, -1.662]
    half: [0.246, 0.766, 0.575]
  - category: table
    color: blue
    centre: [-0.813, -0.498]
    yaw: 1.3592
    half: [0.402, 0.603, 0.377]
  target: 3
  via: 2
  route:
  - [1.263, -1.629]
  - [1.175, 0.975]
  - [-1.325, -1.625]
- id: vln-s31000-0186
  kind: vln
  seed: 1960623394
  instruction: walk by the blue lamp, then stop at the yellow armchair
  start: [1.568, 1.883, -1.2066]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.21, -2.001]
    yaw: 1.5708
    half: [0.429, 0.905, 0.405]
  - category: tv stand
    color: black
    centre: [2.207, 0.196]
    yaw: 3.1416
    half: [0.223, 0.693, 0.52]
  - category: lamp
    color: blue
    centre: [2.234, -1.72]
    yaw: 3.1416
    half: [0.196, 0.196, 0.783]
  - category: plant
    color: black
    centre: [-1.195, -2.221]
    yaw: 1.5708
    half: [0.209, 0.209, 0.464]
  - category: bookshelf
    color: grey
    centre: [1.834, -2.267]
    yaw: 1.5708
    half: [0.163, 0.42, 0.839]
  - category: armchair
    color: yellow
    centre: [-2.051, -0.143]
    half: [0.379, 0.403, 0.403]
  target: 5
  via: 2
  route:
  - [1.568, 1.883]
  - [1.475, -0.875]
  - [-1.075, -0.375]
- id: vln-s31000-0187
  kind: vln
  seed: 661028696
  instruction: pass the yellow plant and wait next to the purple bookshelf
  start: [-0.939, 1.775, -0.3274]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-2.024, 1.285]
    half: [0.406, 0.858, 0.384]
  - category: lamp
    color: white
    centre: [-0.064, -1.391]
    yaw: 4.6407
    half: [0.218, 0.218, 0.874]
  - category: bookshelf
    color: purple
    centre: [2.251, 1.504]
    yaw: 3.1416
    half: [0.179, 0.46, 0.92]
  - category: armchair
    color: grey
    centre: [-1.236, -1.668]
    yaw: 4.5648
    half: [0.421, 0.447, 0.447]
  - category: plant
    color: yellow
    centre: [-2.194, -0.742]
    half: [0.236, 0.236, 0.524]
  target: 2
  via: 4
  route:
  - [-0.939, 1.775]
  - [-1.125, -0.575]
  - [1.475, 1.775]
- id: vln-s31000-0188
  kind: vln
  seed: 1666674217
  instruction: walk by the blue tv stand, then stop at the red sofa
  start: [-0.975, 1.319, 0.4501]
  obstacles:
  - category: sofa
    color: red
    centre: [1.971, -1.254]
    yaw: 3.1416
    half: [0.459, 0.969, 0.433]
  - category: plant
    color: grey
    centre: [0.997, -2.048]
    yaw: 1.6662
    half: [0.228, 0.228, 0.507]
  - category: tv stand
    color: blue
    centre: [-2.194, -1.58]
    half: [0.236, 0.735, 0.552]
  - category: bookshelf
    color: grey
    centre: [-2.263, 1.618]
    half: [0.167, 0.428, 0.857]
  - category: table
    color: brown
    centre: [-0.233, 0.291]
    yaw: 4.94
    half: [0.387, 0.581, 0.363]
  target: 0
  via: 2
  route:
  - [-0.975, 1.319]
  - [-1.275, -0.875]
  - [1.025, 0.125]
- id: vln-s31000-0189
  kind: vln
  seed: 1504910523
  instruction: go around the white sofa and stop beside the black plant
  start: [1.881, -0.536, -1.3335]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.758, 1.979]
    yaw: -1.5708
    half: [0.451, 0.951, 0.426]
  - category: armchair
    color: purple
    centre: [-0.856, 0.167]
    yaw: 2.8546
    half: [0.419, 0.446, 0.446]
  - category: bookshelf
    color: white
    centre: [-1.925, -2.268]
    yaw: 1.5708
    half: [0.162, 0.417, 0.834]
  - category: table
    color: green
    centre: [1.445, 1.498]
    yaw: 3.1138
    half: [0.419, 0.629, 0.393]
  - category: plant
    color: black
    centre: [-0.518, -2.22]
    yaw: 1.5708
    half: [0.21, 0.21, 0.466]
  - category: lamp
    color: green
    centre: [-2.222, 0.961]
    half: [0.208, 0.208, 0.834]
  target: 4
  via: 0
  route:
  - [1.881, -0.536]
  - [0.025, 0.975]
  - [0.125, -1.625]
- id: vln-s31000-0190
  kind: vln
  seed: 644686465
  instruction: walk by the blue sofa, then stop at the brown plant
  start: [0.889, 1.227, -1.6892]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.587, 1.981]
    yaw: -1.5708
    half: [0.449, 0.947, 0.424]
  - category: lamp
    color: green
    centre: [0.489, -2.228]
    yaw: 1.5708
    half: [0.202, 0.202, 0.808]
  - category: armchair
    color: purple
    centre: [-1.213, -2.015]
    yaw: 1.5708
    half: [0.415, 0.441, 0.441]
  - category: plant
    color: brown
    centre: [0.122, -1.606]
    yaw: 1.5726
    half: [0.213, 0.213, 0.473]
  target: 3
  via: 0
  route:
  - [0.889, 1.227]
  - [-0.025, 0.725]
  - [0.875, -1.475]
- id: vln-s31000-0191
  kind: vln
  seed: 1657635303
  instruction: go past the black sofa and stop next to the red table
  start: [-1.454, 0.755, 1.8796]
  obstacles:
  - category: sofa
    color: black
    centre: [0.532, -1.935]
    yaw: 1.5708
    half: [0.495, 1.044, 0.467]
  - category: lamp
    color: green
    centre: [0.982, 2.232]
    yaw: -1.5708
    half: [0.198, 0.198, 0.792]
  - category: table
    color: red
    centre: [1.61, -0.595]
    yaw: 3.2561
    half: [0.43, 0.644, 0.403]
  - category: bookshelf
    color: black
    centre: [-2.254, -1.902]
    half: [0.176, 0.453, 0.907]
  - category: armchair
    color: grey
    centre: [-1.716, 1.722]
    yaw: 0.2445
    half: [0.427, 0.454, 0.454]
  target: 2
  via: 0
  route:
  - [-1.454, 0.755]
  - [-1.125, -1.475]
  - [0.625, -0.625]
- id: vln-s31000-0192
  kind: vln
  seed: 2080595769
  instruction: pass the orange bookshelf and wait next to the white armchair
  start: [0.987, 1.41, 0.3149]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.947, -1.06]
    half: [0.483, 1.02, 0.456]
  - category: bookshelf
    color: orange
    centre: [2.246, -1.272]
    yaw: 3.1416
    half: [0.184, 0.473, 0.945]
  - category: plant
    color: white
    centre: [1.261, -1.484]
    yaw: 0.1381
    half: [0.242, 0.242, 0.538]
  - category: armchair
    color: white
    centre: [-2.045, 1.24]
    half: [0.385, 0.409, 0.409]
  target: 3
  via: 1
  route:
  - [0.987, 1.41]
  - [1.625, -0.325]
  - [-1.125, 1.175]
- id: vln-s31000-0193
  kind: vln
  seed: 1885108520
  instruction: pass the blue table and wait next to the black bookshelf
  start: [-1.775, -0.349, 1.2216]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.825, -1.996]
    yaw: 1.5708
    half: [0.434, 0.917, 0.41]
  - category: lamp
    color: white
    centre: [1.18, -0.867]
    yaw: 3.4049
    half: [0.185, 0.185, 0.739]
  - category: table
    color: blue
    centre: [-0.157, 0.999]
    yaw: 4.9659
    half: [0.393, 0.59, 0.369]
  - category: bookshelf
    color: black
    centre: [-0.613, 2.241]
    yaw: -1.5708
    half: [0.189, 0.487, 0.974]
  - category: armchair
    color: blue
    centre: [1.246, 0.751]
    yaw: 3.3911
    half: [0.4, 0.425, 0.425]
  target: 3
  via: 2
  route:
  - [-1.775, -0.349]
  - [-1.625, 0.775]
  - [-1.425, 1.575]
- id: vln-s31000-0194
  kind: vln
  seed: 1989785937
  instruction: head past the green sofa and stop near the brown lamp
  start: [1.559, 0.143, -1.6645]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.889, 1.97]
    yaw: -1.5708
    half: [0.46, 0.971, 0.434]
  - category: tv stand
    color: purple
    centre: [2.191, 1.201]
    yaw: 3.1416
    half: [0.239, 0.744, 0.558]
  - category: lamp
    color: brown
    centre: [-0.542, -1.46]
    yaw: 3.4789
    half: [0.194, 0.194, 0.775]
  - category: plant
    color: brown
    centre: [-0.706, -2.208]
    yaw: 1.5708
    half: [0.222, 0.222, 0.493]
  target: 2
  via: 0
  route:
  - [1.559, 0.143]
  - [0.725, 0.975]
  - [-1.325, -1.575]
- id: vln-s31000-0195
  kind: vln
  seed: 309543495
  instruction: walk by the grey lamp, then stop at the orange bookshelf
  start: [-0.803, 0.169, -2.5257]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.942, -0.788]
    half: [0.488, 1.031, 0.461]
  - category: table
    color: brown
    centre: [0.68, -1.426]
    yaw: 0.2774
    half: [0.411, 0.617, 0.386]
  - category: bookshelf
    color: orange
    centre: [2.27, -0.162]
    yaw: 3.1416
    half: [0.16, 0.411, 0.821]
  - category: lamp
    color: grey
    centre: [-1.88, 1.821]
    yaw: 1.4098
    half: [0.186, 0.186, 0.744]
  target: 2
  via: 3
  route:
  - [-0.803, 0.169]
  - [-1.075, 1.825]
  - [1.575, -0.175]
- id: vln-s31000-0196
  kind: vln
  seed: 1858202477
  instruction: pass the grey bookshelf and wait next to the yellow lamp
  start: [-0.246, -0.723, -1.2015]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.706, 1.949]
    yaw: -1.5708
    half: [0.481, 1.016, 0.455]
  - category: tv stand
    color: blue
    centre: [-2.2, 0.433]
    half: [0.23, 0.716, 0.537]
  - category: armchair
    color: orange
    centre: [0.811, -1.562]
    yaw: 4.5625
    half: [0.372, 0.396, 0.396]
  - category: bookshelf
    color: grey
    centre: [-2.238, -1.21]
    half: [0.192, 0.494, 0.988]
  - category: plant
    color: white
    centre: [1.746, 0.561]
    yaw: 0.3132
    half: [0.235, 0.235, 0.523]
  - category: lamp
    color: yellow
    centre: [2.241, 1.877]
    yaw: 3.1416
    half: [0.189, 0.189, 0.756]
  target: 5
  via: 3
  route:
  - [-0.246, -0.723]
  - [-1.375, -0.975]
  - [1.525, 1.475]
- id: vln-s31000-0197
  kind: vln
  seed: 129895751
  instruction: pass the red sofa and wait next to the grey bookshelf
  start: [-0.78, -1.129, 2.958]
  obstacles:
  - category: sofa
    color: red
    centre: [0.978, -1.954]
    yaw: 1.5708
    half: [0.476, 1.005, 0.45]
  - category: table
    color: white
    centre: [0.868, 0.141]
    yaw: 1.8465
    half: [0.421, 0.631, 0.394]
  - category: bookshelf
    color: grey
    centre: [-0.615, 2.245]
    yaw: -1.5708
    half: [0.185, 0.476, 0.952]
  - category: plant
    color: purple
    centre: [-2.224, 0.31]
    half: [0.206, 0.206, 0.458]
  - category: tv stand
    color: brown
    centre: [-2.213, -1.338]
    half: [0.217, 0.674, 0.506]
  target: 2
  via: 0
  route:
  - [-0.78, -1.129]
  - [1.575, -0.925]
  - [-0.425, 1.375]
- id: vln-s31000-0198
  kind: vln
  seed: 73411538
  instruction: pass the orange lamp and wait next to the orange table
  start: [-1.759, -1.785, 1.3331]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.533, 1.992]
    yaw: -1.5708
    half: [0.438, 0.924, 0.414]
  - category: lamp
    color: orange
    centre: [-0.796, -1.82]
    yaw: 0.0903
    half: [0.206, 0.206, 0.823]
  - category: bookshelf
    color: brown
    centre: [0.754, -2.266]
    yaw: 1.5708
    half: [0.164, 0.422, 0.845]
  - category: table
    color: orange
    centre: [0.689, -0.253]
    yaw: 3.2742
    half: [0.418, 0.627, 0.392]
  target: 3
  via: 1
  route:
  - [-1.759, -1.785]
  - [-1.025, -1.075]
  - [1.525, 0.825]
- id: vln-s31000-0199
  kind: vln
  seed: 527090825
  instruction: walk by the black bookshelf, then stop at the blue tv stand
  start: [-0.672, -1.922, -1.0027]
  obstacles:
  - category: sofa
    color: white
    centre: [1.935, 0.277]
    yaw: 3.1416
    half: [0.495, 1.045, 0.467]
  - category: tv stand
    color: blue
    centre: [-0.339, 2.211]
    yaw: -1.5708
    half: [0.219, 0.682, 0.512]
  - category: table
    color: blue
    centre: [-1.632, -0.73]
    yaw: 3.0862
    half: [0.387, 0.581, 0.363]
  - category: plant
    color: orange
    centre: [0.74, -0.692]
    yaw: 0.1046
    half: [0.224, 0.224, 0.499]
  - category: bookshelf
    color: black
    centre: [-2.258, 1.622]
    half: [0.172, 0.441, 0.883]
  - category: lamp
    color: yellow
    centre: [1.477, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.857]
  target: 1
  via: 4
  route:
  - [-0.672, -1.922]
  - [-1.475, 0.575]
  - [0.875, 1.825]
- id: vln-s31000-0200
  kind: vln
  seed: 1114267667
  instruction: walk by the white bookshelf, then stop at the orange sofa
  start: [0.527, -1.491, 2.9871]
  obstacles:
  - category: sofa
    color: orange
    centre: [-2.001, 1.255]
    half: [0.429, 0.905, 0.405]
  - category: table
    color: grey
    centre: [-0.485, -1.595]
    yaw: 0.0382
    half: [0.386, 0.579, 0.362]
  - category: armchair
    color: red
    centre: [2.064, 0.705]
    yaw: 3.1416
    half: [0.366, 0.388, 0.388]
  - category: bookshelf
    color: white
    centre: [2.271, -0.214]
    yaw: 3.1416
    half: [0.159, 0.408, 0.816]
  target: 0
  via: 3
  route:
  - [0.527, -1.491]
  - [1.575, -1.225]
  - [-1.275, -0.075]
- id: vln-s31000-0201
  kind: vln
  seed: 395719090
  instruction: pass the purple tv stand and wait next to the red plant
  start: [0.916, -1.729, 1.4132]
  obstacles:
  - category: sofa
    color: red
    centre: [1.955, 0.994]
    yaw: 3.1416
    half: [0.475, 1.003, 0.449]
  - category: bookshelf
    color: green
    centre: [-0.427, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.969]
  - category: table
    color: yellow
    centre: [0.436, 1.535]
    yaw: 4.7945
    half: [0.381, 0.572, 0.358]
  - category: tv stand
    color: purple
    centre: [-1.128, 2.215]
    yaw: -1.5708
    half: [0.215, 0.669, 0.502]
  - category: plant
    color: red
    centre: [-1.761, -0.607]
    yaw: -0.062
    half: [0.223, 0.223, 0.496]
  target: 4
  via: 3
  route:
  - [0.916, -1.729]
  - [-1.275, 1.225]
  - [-1.175, -1.325]
- id: vln-s31000-0202
  kind: vln
  seed: 1780911370
  instruction: head past the yellow lamp and stop near the blue sofa
  start: [0.545, -1.928, 2.4707]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.002, -0.237]
    half: [0.428, 0.904, 0.405]
  - category: plant
    color: brown
    centre: [2.21, -1.197]
    yaw: 3.1416
    half: [0.22, 0.22, 0.489]
  - category: lamp
    color: yellow
    centre: [-1.213, -1.367]
    yaw: 1.9085
    half: [0.215, 0.215, 0.859]
  - category: tv stand
    color: red
    centre: [1.277, 2.211]
    yaw: -1.5708
    half: [0.219, 0.683, 0.512]
  target: 0
  via: 2
  route:
  - [0.545, -1.928]
  - [-0.275, -0.875]
  - [-0.925, -0.575]
- id: vln-s31000-0203
  kind: vln
  seed: 450235427
  instruction: go around the black sofa and stop beside the yellow tv stand
  start: [1.636, -1.02, -2.5767]
  obstacles:
  - category: sofa
    color: black
    centre: [1.169, 1.955]
    yaw: -1.5708
    half: [0.475, 1.002, 0.448]
  - category: bookshelf
    color: purple
    centre: [-0.179, -2.269]
    yaw: 1.5708
    half: [0.161, 0.413, 0.826]
  - category: tv stand
    color: yellow
    centre: [-2.223, 1.503]
    half: [0.207, 0.644, 0.483]
  - category: lamp
    color: yellow
    centre: [-0.34, 2.245]
    yaw: -1.5708
    half: [0.185, 0.185, 0.739]
  target: 2
  via: 0
  route:
  - [1.636, -1.02]
  - [1.675, 0.825]
  - [-1.375, 1.375]
- id: vln-s31000-0204
  kind: vln
  seed: 1725139456
  instruction: walk by the grey tv stand, then stop at the blue bookshelf
  start: [1.33, 0.533, -0.9309]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.337, 1.948]
    yaw: -1.5708
    half: [0.482, 1.018, 0.455]
  - category: tv stand
    color: grey
    centre: [2.226, -1.509]
    yaw: 3.1416
    half: [0.204, 0.636, 0.477]
  - category: table
    color: blue
    centre: [1.082, -0.646]
    yaw: 1.6877
    half: [0.44, 0.659, 0.412]
  - category: bookshelf
    color: blue
    centre: [-2.246, -0.923]
    half: [0.184, 0.474, 0.947]
  target: 3
  via: 1
  route:
  - [1.33, 0.533]
  - [1.175, -1.825]
  - [-1.475, -0.075]
- id: vln-s31000-0205
  kind: vln
  seed: 1795151370
  instruction: walk by the blue plant, then stop at the white tv stand
  start: [0.548, -1.444, -1.7503]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.021, -0.479]
    half: [0.409, 0.863, 0.386]
  - category: tv stand
    color: white
    centre: [0.989, 2.207]
    yaw: -1.5708
    half: [0.223, 0.695, 0.521]
  - category: armchair
    color: yellow
    centre: [-1.342, -2.019]
    yaw: 1.5708
    half: [0.411, 0.436, 0.436]
  - category: table
    color: brown
    centre: [1.59, -1.121]
    yaw: 2.827
    half: [0.415, 0.623, 0.389]
  - category: lamp
    color: purple
    centre: [-1.977, 1.524]
    yaw: 2.8588
    half: [0.197, 0.197, 0.788]
  - category: plant
    color: blue
    centre: [-1.377, 2.203]
    yaw: -1.5708
    half: [0.227, 0.227, 0.504]
  target: 1
  via: 5
  route:
  - [0.548, -1.444]
  - [-0.625, 1.575]
  - [-0.175, 1.575]
- id: vln-s31000-0206
  kind: vln
  seed: 1722955133
  instruction: head past the white sofa and stop near the brown plant
  start: [-1.711, -0.894, -1.1668]
  obstacles:
  - category: sofa
    color: white
    centre: [1.989, 0.618]
    yaw: 3.1416
    half: [0.441, 0.93, 0.416]
  - category: plant
    color: brown
    centre: [1.15, -0.058]
    yaw: 1.6404
    half: [0.228, 0.228, 0.507]
  - category: tv stand
    color: brown
    centre: [-0.959, -2.204]
    yaw: 1.5708
    half: [0.226, 0.704, 0.528]
  - category: bookshelf
    color: brown
    centre: [-1.656, 2.257]
    yaw: -1.5708
    half: [0.173, 0.444, 0.887]
  target: 1
  via: 0
  route:
  - [-1.711, -0.894]
  - [0.975, 1.475]
  - [0.375, 0.575]
- id: vln-s31000-0207
  kind: vln
  seed: 996092499
  instruction: go past the orange table and stop next to the grey sofa
  start: [-1.027, -1.09, -1.1015]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.348, 1.979]
    yaw: -1.5708
    half: [0.451, 0.953, 0.426]
  - category: bookshelf
    color: purple
    centre: [-1.895, -2.253]
    yaw: 1.5708
    half: [0.177, 0.456, 0.912]
  - category: plant
    color: brown
    centre: [-2.188, -1.156]
    half: [0.242, 0.242, 0.537]
  - category: tv stand
    color: yellow
    centre: [2.214, -1.552]
    yaw: 3.1416
    half: [0.216, 0.673, 0.505]
  - category: table
    color: orange
    centre: [-1.346, 0.296]
    yaw: 0.3846
    half: [0.386, 0.579, 0.362]
  target: 0
  via: 4
  route:
  - [-1.027, -1.09]
  - [0.075, -0.325]
  - [0.725, 1.025]
- id: vln-s31000-0208
  kind: vln
  seed: 1391303104
  instruction: go around the grey plant and stop beside the brown tv stand
  start: [-1.383, 1.405, 2.5399]
  obstacles:
  - category: sofa
    color: black
    centre: [1.971, -1.137]
    yaw: 3.1416
    half: [0.459, 0.968, 0.433]
  - category: bookshelf
    color: green
    centre: [-2.239, -0.075]
    half: [0.191, 0.49, 0.98]
  - category: tv stand
    color: brown
    centre: [0.056, -2.216]
    yaw: 1.5708
    half: [0.214, 0.665, 0.499]
  - category: table
    color: purple
    centre: [-0.15, 1.76]
    yaw: 4.919
    half: [0.364, 0.546, 0.341]
  - category: plant
    color: grey
    centre: [2.188, 0.544]
    yaw: 3.1416
    half: [0.242, 0.242, 0.538]
  target: 2
  via: 4
  route:
  - [-1.383, 1.405]
  - [1.125, 0.775]
  - [0.175, -1.425]
- id: vln-s31000-0209
  kind: vln
  seed: 350310007
  instruction: go past the purple bookshelf and stop next to the orange lamp
  start: [1.606, -1.449, 2.1274]
  obstacles:
  - category: sofa
    color: red
    centre: [1.971, 0.084]
    yaw: 3.1416
    half: [0.459, 0.968, 0.433]
  - category: bookshelf
    color: purple
    centre: [0.19, 2.25]
    yaw: -1.5708
    half: [0.18, 0.462, 0.924]
  - category: tv stand
    color: black
    centre: [-2.199, -0.621]
    half: [0.231, 0.719, 0.54]
  - category: plant
    color: white
    centre: [-1.318, -2.196]
    yaw: 1.5708
    half: [0.234, 0.234, 0.521]
  - category: lamp
    color: orange
    centre: [-1.233, 1.596]
    yaw: -0.288
    half: [0.182, 0.182, 0.729]
  target: 4
  via: 1
  route:
  - [1.606, -1.449]
  - [0.225, 1.225]
  - [-1.475, 0.875]
- id: vln-s31000-0210
  kind: vln
  seed: 1551865514
  instruction: walk by the black table, then stop at the blue armchair
  start: [-1.448, -1.884, -0.427]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.994, 0.541]
    yaw: 3.1416
    half: [0.436, 0.921, 0.412]
  - category: lamp
    color: yellow
    centre: [-0.497, 1.483]
    yaw: 0.2278
    half: [0.201, 0.201, 0.803]
  - category: armchair
    color: blue
    centre: [0.659, 0.081]
    yaw: 4.3316
    half: [0.415, 0.441, 0.441]
  - category: table
    color: black
    centre: [-0.673, -0.727]
    yaw: 3.4602
    half: [0.408, 0.612, 0.382]
  target: 2
  via: 3
  route:
  - [-1.448, -1.884]
  - [-0.975, 0.525]
  - [0.375, 1.175]
- id: vln-s31000-0211
  kind: vln
  seed: 814849188
  instruction: head past the white lamp and stop near the brown tv stand
  start: [-0.345, 1.766, 2.4831]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.948, 0.426]
    half: [0.482, 1.017, 0.455]
  - category: tv stand
    color: brown
    centre: [1.29, -2.226]
    yaw: 1.5708
    half: [0.204, 0.635, 0.476]
  - category: bookshelf
    color: purple
    centre: [-1.271, 2.25]
    yaw: -1.5708
    half: [0.18, 0.463, 0.927]
  - category: lamp
    color: white
    centre: [1.641, 2.218]
    yaw: -1.5708
    half: [0.212, 0.212, 0.85]
  target: 1
  via: 3
  route:
  - [-0.345, 1.766]
  - [1.425, 1.225]
  - [0.525, -1.475]
- id: vln-s31000-0212
  kind: vln
  seed: 855233865
  instruction: go past the brown sofa and stop next to the white bookshelf
  start: [0.634, 0.077, -1.4928]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.614, 1.962]
    yaw: -1.5708
    half: [0.468, 0.987, 0.442]
  - category: tv stand
    color: green
    centre: [2.211, 0.677]
    yaw: 3.1416
    half: [0.219, 0.681, 0.51]
  - category: bookshelf
    color: white
    centre: [-2.263, 0.534]
    half: [0.167, 0.431, 0.861]
  - category: lamp
    color: white
    centre: [0.036, -2.244]
    yaw: 1.5708
    half: [0.186, 0.186, 0.745]
  target: 2
  via: 0
  route:
  - [0.634, 0.077]
  - [-0.825, 0.725]
  - [-1.525, 0.825]
- id: vln-s31000-0213
  kind: vln
  seed: 857923468
  instruction: pass the purple table and wait next to the blue bookshelf
  start: [-0.738, -0.241, 0.1768]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.014, -0.135]
    half: [0.416, 0.878, 0.393]
  - category: armchair
    color: red
    centre: [-0.851, -1.32]
    yaw: 4.443
    half: [0.429, 0.456, 0.456]
  - category: bookshelf
    color: blue
    centre: [2.24, -0.918]
    yaw: 3.1416
    half: [0.19, 0.487, 0.975]
  - category: lamp
    color: red
    centre: [1.629, -1.888]
    yaw: 1.902
    half: [0.192, 0.192, 0.768]
  - category: tv stand
    color: red
    centre: [-0.603, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  - category: table
    color: purple
    centre: [-0.421, 1.042]
    yaw: 4.9147
    half: [0.414, 0.62, 0.388]
  target: 2
  via: 5
  route:
  - [-0.738, -0.241]
  - [0.675, 0.025]
  - [1.525, -0.375]
- id: vln-s31000-0214
  kind: vln
  seed: 1478076607
  instruction: go around the purple bookshelf and stop beside the green tv stand
  start: [-0.711, -0.37, -1.4381]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.038, -1.954]
    yaw: 1.5708
    half: [0.476, 1.004, 0.449]
  - category: tv stand
    color: green
    centre: [2.19, -1.352]
    yaw: 3.1416
    half: [0.24, 0.748, 0.561]
  - category: bookshelf
    color: purple
    centre: [2.264, 0.324]
    yaw: 3.1416
    half: [0.166, 0.428, 0.855]
  - category: armchair
    color: grey
    centre: [1.537, 0.008]
    yaw: 4.8033
    half: [0.39, 0.414, 0.414]
  - category: lamp
    color: orange
    centre: [1.505, -1.95]
    yaw: -0.1207
    half: [0.187, 0.187, 0.748]
  target: 1
  via: 2
  route:
  - [-0.711, -0.37]
  - [1.775, 1.575]
  - [1.375, -1.025]
- id: vln-s31000-0215
  kind: vln
  seed: 327769644
  instruction: walk by the green bookshelf, then stop at the brown sofa
  start: [0.343, -1.395, -0.4119]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.145, 1.938]
    yaw: -1.5708
    half: [0.492, 1.038, 0.464]
  - category: lamp
    color: white
    centre: [0.751, -0.353]
    yaw: 5.0322
    half: [0.216, 0.216, 0.864]
  - category: plant
    color: purple
    centre: [2.185, 1.943]
    yaw: 3.1416
    half: [0.245, 0.245, 0.544]
  - category: tv stand
    color: white
    centre: [-2.214, 0.038]
    half: [0.216, 0.672, 0.504]
  - category: bookshelf
    color: green
    centre: [2.259, -0.574]
    yaw: 3.1416
    half: [0.171, 0.441, 0.882]
  target: 0
  via: 4
  route:
  - [0.343, -1.395]
  - [1.675, 0.275]
  - [0.325, 1.175]
- id: vln-s31000-0216
  kind: vln
  seed: 187693026
  instruction: head past the green lamp and stop near the grey tv stand
  start: [0.053, -1.796, -1.8098]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.996, 0.043]
    half: [0.434, 0.917, 0.41]
  - category: tv stand
    color: grey
    centre: [1.061, 2.187]
    yaw: -1.5708
    half: [0.243, 0.755, 0.566]
  - category: armchair
    color: blue
    centre: [-0.972, 0.565]
    yaw: 0.0403
    half: [0.392, 0.417, 0.417]
  - category: plant
    color: grey
    centre: [2.145, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.463]
  - category: lamp
    color: green
    centre: [-1.908, 1.395]
    yaw: 4.5999
    half: [0.19, 0.19, 0.76]
  target: 1
  via: 4
  route:
  - [0.053, -1.796]
  - [-0.925, 1.725]
  - [0.775, 1.375]
- id: vln-s31000-0217
  kind: vln
  seed: 646654274
  instruction: pass the brown bookshelf and wait next to the orange tv stand
  start: [0.555, 0.359, -0.8576]
  obstacles:
  - category: sofa
    color: red
    centre: [1.962, 0.846]
    yaw: 3.1416
    half: [0.468, 0.987, 0.442]
  - category: bookshelf
    color: brown
    centre: [-1.87, 2.238]
    yaw: -1.5708
    half: [0.192, 0.494, 0.988]
  - category: tv stand
    color: orange
    centre: [-0.519, -2.207]
    yaw: 1.5708
    half: [0.223, 0.694, 0.521]
  - category: lamp
    color: grey
    centre: [-2.225, 0.48]
    half: [0.205, 0.205, 0.818]
  - category: table
    color: orange
    centre: [-0.4, 1.417]
    yaw: 4.6986
    half: [0.432, 0.648, 0.405]
  target: 2
  via: 1
  route:
  - [0.555, 0.359]
  - [-1.925, 1.225]
  - [0.725, -1.875]
- id: vln-s31000-0218
  kind: vln
  seed: 1065700138
  instruction: pass the green sofa and wait next to the black tv stand
  start: [1.114, -0.43, 1.3802]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.726, -2.011]
    yaw: 1.5708
    half: [0.419, 0.885, 0.396]
  - category: plant
    color: brown
    centre: [-0.925, 1.181]
    yaw: 4.9038
    half: [0.215, 0.215, 0.479]
  - category: tv stand
    color: black
    centre: [-2.216, -0.306]
    half: [0.214, 0.666, 0.499]
  - category: table
    color: blue
    centre: [0.344, 0.822]
    yaw: -0.1375
    half: [0.364, 0.546, 0.341]
  target: 2
  via: 0
  route:
  - [1.114, -0.43]
  - [0.775, -1.825]
  - [-1.875, 0.875]
- id: vln-s31000-0219
  kind: vln
  seed: 777725856
  instruction: pass the black plant and wait next to the white sofa
  start: [0.979, 1.143, -2.9898]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.963, 0.27]
    half: [0.467, 0.985, 0.441]
  - category: bookshelf
    color: blue
    centre: [-1.424, 2.244]
    yaw: -1.5708
    half: [0.186, 0.48, 0.959]
  - category: armchair
    color: red
    centre: [0.018, 0.366]
    yaw: 3.4547
    half: [0.439, 0.466, 0.466]
  - category: lamp
    color: purple
    centre: [2.231, 1.555]
    yaw: 3.1416
    half: [0.199, 0.199, 0.796]
  - category: plant
    color: black
    centre: [1.994, -0.716]
    yaw: 0.3141
    half: [0.215, 0.215, 0.478]
  - category: tv stand
    color: black
    centre: [1.039, 2.206]
    yaw: -1.5708
    half: [0.224, 0.696, 0.522]
  target: 0
  via: 4
  route:
  - [0.979, 1.143]
  - [1.875, -1.675]
  - [-1.825, -1.275]
- id: vln-s31000-0220
  kind: vln
  seed: 1319174163
  instruction: walk by the grey sofa, then stop at the white lamp
  start: [-1.33, -0.955, -2.5633]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.986, 1.389]
    yaw: 3.1416
    half: [0.444, 0.937, 0.419]
  - category: table
    color: black
    centre: [-1.807, 0.655]
    yaw: 3.0384
    half: [0.392, 0.588, 0.367]
  - category: plant
    color: black
    centre: [0.333, 1.472]
    yaw: 3.5166
    half: [0.245, 0.245, 0.544]
  - category: lamp
    color: white
    centre: [2.001, -2.226]
    yaw: 1.5708
    half: [0.204, 0.204, 0.815]
  - category: tv stand
    color: orange
    centre: [-0.904, -2.183]
    yaw: 1.5708
    half: [0.247, 0.767, 0.575]
  target: 3
  via: 0
  route:
  - [-1.33, -0.955]
  - [0.775, 0.725]
  - [1.425, -1.475]
- id: vln-s31000-0221
  kind: vln
  seed: 732903085
  instruction: pass the purple table and wait next to the purple sofa
  start: [1.337, -1.106, 2.9087]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.406, 1.951]
    yaw: -1.5708
    half: [0.479, 1.011, 0.452]
  - category: table
    color: purple
    centre: [-0.903, -1.339]
    yaw: 4.5554
    half: [0.384, 0.576, 0.36]
  - category: plant
    color: green
    centre: [-0.593, -0.094]
    yaw: -0.3083
    half: [0.235, 0.235, 0.523]
  - category: bookshelf
    color: red
    centre: [2.243, -0.808]
    yaw: 3.1416
    half: [0.187, 0.48, 0.96]
  target: 0
  via: 1
  route:
  - [1.337, -1.106]
  - [-1.425, -0.025]
  - [-1.375, 0.825]
- id: vln-s31000-0222
  kind: vln
  seed: 361953962
  instruction: go past the grey lamp and stop next to the black table
  start: [0.214, 1.857, 1.3473]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.941, 0.641]
    yaw: 3.1416
    half: [0.489, 1.032, 0.462]
  - category: lamp
    color: grey
    centre: [-0.892, -0.088]
    yaw: 0.2334
    half: [0.191, 0.191, 0.765]
  - category: table
    color: black
    centre: [0.206, -1.65]
    yaw: 4.4755
    half: [0.398, 0.597, 0.373]
  - category: plant
    color: yellow
    centre: [1.62, 2.19]
    yaw: -1.5708
    half: [0.24, 0.24, 0.534]
  - category: tv stand
    color: orange
    centre: [-2.211, 0.812]
    half: [0.219, 0.68, 0.51]
  - category: armchair
    color: yellow
    centre: [-1.619, -1.76]
    yaw: 4.7848
    half: [0.368, 0.392, 0.392]
  target: 2
  via: 1
  route:
  - [0.214, 1.857]
  - [-1.325, 0.825]
  - [0.375, -0.725]
- id: vln-s31000-0223
  kind: vln
  seed: 484541584
  instruction: go past the white tv stand and stop next to the yellow sofa
  start: [0.098, 1.032, 1.5199]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.19, -2.004]
    yaw: 1.5708
    half: [0.426, 0.899, 0.402]
  - category: tv stand
    color: white
    centre: [-0.546, 2.196]
    yaw: -1.5708
    half: [0.234, 0.727, 0.545]
  - category: armchair
    color: green
    centre: [2.056, -2.032]
    yaw: 3.1416
    half: [0.374, 0.398, 0.398]
  - category: bookshelf
    color: white
    centre: [2.239, 0.311]
    yaw: 3.1416
    half: [0.191, 0.492, 0.984]
  - category: plant
    color: white
    centre: [0.949, 1.597]
    yaw: 5.0518
    half: [0.233, 0.233, 0.518]
  target: 0
  via: 1
  route:
  - [0.098, 1.032]
  - [-0.875, 1.325]
  - [-1.625, -1.225]
- id: vln-s31000-0224
  kind: vln
  seed: 2004175846
  instruction: walk by the grey tv stand, then stop at the white plant
  start: [-0.121, 0.96, 0.9236]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.487, 1.966]
    yaw: -1.5708
    half: [0.464, 0.981, 0.439]
  - category: armchair
    color: black
    centre: [0.923, -1.498]
    yaw: 4.6943
    half: [0.415, 0.441, 0.441]
  - category: tv stand
    color: grey
    centre: [2.219, 1.57]
    yaw: 3.1416
    half: [0.211, 0.656, 0.492]
  - category: plant
    color: white
    centre: [-1.627, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.475]
  target: 3
  via: 2
  route:
  - [-0.121, 0.96]
  - [1.275, 1.925]
  - [-0.975, -1.575]
- id: vln-s31000-0225
  kind: vln
  seed: 1910733850
  instruction: walk by the red lamp, then stop at the orange table
  start: [-1.727, 1.106, -0.7601]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.159, -1.978]
    yaw: 1.5708
    half: [0.452, 0.955, 0.427]
  - category: bookshelf
    color: orange
    centre: [-1.911, 2.259]
    yaw: -1.5708
    half: [0.171, 0.44, 0.881]
  - category: armchair
    color: white
    centre: [1.788, -2.042]
    yaw: 1.5708
    half: [0.388, 0.412, 0.412]
  - category: lamp
    color: red
    centre: [-0.103, 2.228]
    yaw: -1.5708
    half: [0.202, 0.202, 0.809]
  - category: plant
    color: black
    centre: [-2.212, -0.64]
    half: [0.218, 0.218, 0.485]
  - category: table
    color: orange
    centre: [0.797, -0.803]
    yaw: 5.1098
    half: [0.399, 0.599, 0.375]
  target: 5
  via: 3
  route:
  - [-1.727, 1.106]
  - [-0.675, 1.475]
  - [-0.225, -0.225]
- id: vln-s31000-0226
  kind: vln
  seed: 1227257218
  instruction: pass the black plant and wait next to the orange armchair
  start: [-0.979, -1.035, 2.05]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.99, -1.271]
    half: [0.44, 0.93, 0.416]
  - category: table
    color: black
    centre: [-1.661, 0.978]
    yaw: -0.2439
    half: [0.384, 0.576, 0.36]
  - category: armchair
    color: orange
    centre: [2.049, 0.433]
    yaw: 3.1416
    half: [0.381, 0.405, 0.405]
  - category: plant
    color: black
    centre: [0.398, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.469]
  target: 2
  via: 3
  route:
  - [-0.979, -1.035]
  - [0.875, 1.325]
  - [1.125, 0.925]
- id: vln-s31000-0227
  kind: vln
  seed: 1053140849
  instruction: go past the black lamp and stop next to the orange table
  start: [-0.436, -1.659, -0.7454]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.362, -2.011]
    yaw: 1.5708
    half: [0.419, 0.884, 0.396]
  - category: armchair
    color: red
    centre: [-2.028, -0.658]
    half: [0.402, 0.428, 0.428]
  - category: plant
    color: purple
    centre: [-2.207, 0.507]
    half: [0.223, 0.223, 0.496]
  - category: tv stand
    color: black
    centre: [1.498, 2.19]
    yaw: -1.5708
    half: [0.24, 0.747, 0.56]
  - category: lamp
    color: black
    centre: [1.96, 0.51]
    yaw: 4.6393
    half: [0.182, 0.182, 0.727]
  - category: table
    color: orange
    centre: [-0.106, 1.512]
    yaw: 4.8258
    half: [0.428, 0.642, 0.401]
  target: 5
  via: 4
  route:
  - [-0.436, -1.659]
  - [1.425, -0.125]
  - [-1.325, 1.675]
- id: vln-s31000-0228
  kind: vln
  seed: 1877926488
  instruction: go around the green sofa and stop beside the brown tv stand
  start: [1.466, -1.56, -0.7867]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.537, 1.968]
    yaw: -1.5708
    half: [0.462, 0.975, 0.436]
  - category: table
    color: red
    centre: [0.986, -0.0]
    yaw: 3.4539
    half: [0.372, 0.558, 0.349]
  - category: bookshelf
    color: brown
    centre: [2.263, -1.919]
    yaw: 3.1416
    half: [0.167, 0.429, 0.859]
  - category: lamp
    color: grey
    centre: [2.116, 2.215]
    yaw: -1.5708
    half: [0.215, 0.215, 0.858]
  - category: tv stand
    color: brown
    centre: [-2.225, 0.045]
    half: [0.205, 0.637, 0.478]
  - category: plant
    color: green
    centre: [-2.222, 1.594]
    half: [0.208, 0.208, 0.461]
  target: 4
  via: 0
  route:
  - [1.466, -1.56]
  - [-0.925, 0.625]
  - [-1.425, 0.625]
- id: vln-s31000-0229
  kind: vln
  seed: 1487561112
  instruction: go past the green sofa and stop next to the blue bookshelf
  start: [-1.381, 1.369, 1.4279]
  obstacles:
  - category: sofa
    color: green
    centre: [1.059, -1.978]
    yaw: 1.5708
    half: [0.452, 0.955, 0.427]
  - category: table
    color: brown
    centre: [-1.377, 0.141]
    yaw: 4.4784
    half: [0.436, 0.655, 0.409]
  - category: tv stand
    color: brown
    centre: [-1.097, 2.211]
    yaw: -1.5708
    half: [0.219, 0.68, 0.51]
  - category: bookshelf
    color: blue
    centre: [2.247, -0.789]
    yaw: 3.1416
    half: [0.183, 0.47, 0.941]
  - category: lamp
    color: orange
    centre: [0.724, 1.775]
    yaw: 1.9616
    half: [0.213, 0.213, 0.852]
  target: 3
  via: 0
  route:
  - [-1.381, 1.369]
  - [-0.525, -1.425]
  - [1.625, -0.025]
- id: vln-s31000-0230
  kind: vln
  seed: 90945233
  instruction: pass the red bookshelf and wait next to the blue tv stand
  start: [-1.236, -0.06, 3.0231]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.798, -1.941]
    yaw: 1.5708
    half: [0.489, 1.032, 0.462]
  - category: bookshelf
    color: red
    centre: [2.239, 0.533]
    yaw: 3.1416
    half: [0.191, 0.491, 0.982]
  - category: armchair
    color: grey
    centre: [-0.34, 1.993]
    yaw: -1.5708
    half: [0.437, 0.464, 0.464]
  - category: lamp
    color: black
    centre: [2.033, 2.239]
    yaw: -1.5708
    half: [0.191, 0.191, 0.763]
  - category: tv stand
    color: blue
    centre: [2.199, -0.878]
    yaw: 3.1416
    half: [0.231, 0.718, 0.539]
  target: 4
  via: 1
  route:
  - [-1.236, -0.06]
  - [1.475, 1.575]
  - [1.325, -1.025]
- id: vln-s31000-0231
  kind: vln
  seed: 204436535
  instruction: walk by the blue lamp, then stop at the red armchair
  start: [-0.561, -1.281, -1.4135]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-2.004, -1.398]
    half: [0.426, 0.9, 0.403]
  - category: tv stand
    color: yellow
    centre: [-0.252, 2.193]
    yaw: -1.5708
    half: [0.237, 0.737, 0.553]
  - category: lamp
    color: blue
    centre: [-2.24, 1.633]
    half: [0.19, 0.19, 0.761]
  - category: armchair
    color: red
    centre: [1.766, 0.782]
    yaw: 2.9134
    half: [0.383, 0.407, 0.407]
  - category: bookshelf
    color: white
    centre: [-0.906, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.969]
  target: 3
  via: 2
  route:
  - [-0.561, -1.281]
  - [-1.225, 1.225]
  - [0.775, 0.825]
- id: vln-s31000-0232
  kind: vln
  seed: 1201668555
  instruction: head past the yellow plant and stop near the black lamp
  start: [-0.876, -0.518, -1.984]
  obstacles:
  - category: sofa
    color: red
    centre: [1.305, -1.986]
    yaw: 1.5708
    half: [0.444, 0.938, 0.42]
  - category: armchair
    color: green
    centre: [0.912, 0.232]
    yaw: 2.8156
    half: [0.404, 0.429, 0.429]
  - category: tv stand
    color: white
    centre: [1.571, 2.183]
    yaw: -1.5708
    half: [0.247, 0.769, 0.577]
  - category: bookshelf
    color: red
    centre: [-1.184, 2.25]
    yaw: -1.5708
    half: [0.18, 0.462, 0.925]
  - category: plant
    color: yellow
    centre: [-0.209, 0.265]
    yaw: 4.6
    half: [0.203, 0.203, 0.451]
  - category: lamp
    color: black
    centre: [1.178, 1.039]
    yaw: 4.9257
    half: [0.2, 0.2, 0.801]
  target: 5
  via: 4
  route:
  - [-0.876, -0.518]
  - [-1.125, 0.575]
  - [1.925, 1.025]
- id: vln-s31000-0233
  kind: vln
  seed: 1806354181
  instruction: pass the orange lamp and wait next to the grey bookshelf
  start: [-1.835, -1.914, -0.2886]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.434, 1.965]
    yaw: -1.5708
    half: [0.465, 0.982, 0.439]
  - category: armchair
    color: purple
    centre: [-0.439, 0.418]
    yaw: -0.2622
    half: [0.377, 0.401, 0.401]
  - category: tv stand
    color: yellow
    centre: [-2.225, -0.655]
    half: [0.205, 0.637, 0.478]
  - category: lamp
    color: orange
    centre: [0.18, -1.15]
    yaw: -0.0504
    half: [0.199, 0.199, 0.797]
  - category: table
    color: black
    centre: [1.537, -0.894]
    yaw: 1.6978
    half: [0.417, 0.626, 0.391]
  - category: bookshelf
    color: grey
    centre: [-1.338, 2.254]
    yaw: -1.5708
    half: [0.176, 0.452, 0.905]
  target: 5
  via: 3
  route:
  - [-1.835, -1.914]
  - [-0.825, -1.225]
  - [-1.675, 1.425]
- id: vln-s31000-0234
  kind: vln
  seed: 532335550
  instruction: go around the white plant and stop beside the white table
  start: [-1.34, -1.852, -0.2689]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.282, 1.978]
    yaw: -1.5708
    half: [0.452, 0.954, 0.427]
  - category: plant
    color: white
    centre: [-0.344, 2.204]
    yaw: -1.5708
    half: [0.226, 0.226, 0.501]
  - category: bookshelf
    color: white
    centre: [-1.203, 2.245]
    yaw: -1.5708
    half: [0.185, 0.476, 0.953]
  - category: tv stand
    color: brown
    centre: [1.14, -2.214]
    yaw: 1.5708
    half: [0.216, 0.671, 0.503]
  - category: table
    color: white
    centre: [0.287, 0.661]
    yaw: 1.5855
    half: [0.393, 0.59, 0.369]
  target: 4
  via: 1
  route:
  - [-1.34, -1.852]
  - [-1.225, 1.475]
  - [0.325, -0.425]
- id: vln-s31000-0235
  kind: vln
  seed: 1540889347
  instruction: go around the orange tv stand and stop beside the yellow bookshelf
  start: [-1.891, -0.927, 1.6365]
  obstacles:
  - category: sofa
    color: white
    centre: [1.968, -0.794]
    yaw: 3.1416
    half: [0.462, 0.975, 0.436]
  - category: armchair
    color: yellow
    centre: [-0.892, 0.676]
    yaw: 4.3141
    half: [0.384, 0.408, 0.408]
  - category: bookshelf
    color: yellow
    centre: [2.267, 1.622]
    yaw: 3.1416
    half: [0.163, 0.418, 0.836]
  - category: tv stand
    color: orange
    centre: [0.793, 2.225]
    yaw: -1.5708
    half: [0.205, 0.637, 0.477]
  target: 2
  via: 3
  route:
  - [-1.891, -0.927]
  - [-0.275, 1.675]
  - [1.575, 1.075]
- id: vln-s31000-0236
  kind: vln
  seed: 49129631
  instruction: head past the red armchair and stop near the blue tv stand
  start: [-0.752, 0.549, -0.0844]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.062, 1.969]
    yaw: -1.5708
    half: [0.461, 0.974, 0.436]
  - category: armchair
    color: red
    centre: [-1.847, -0.674]
    yaw: 3.075
    half: [0.403, 0.428, 0.428]
  - category: plant
    color: green
    centre: [0.263, -1.314]
    yaw: 2.9844
    half: [0.21, 0.21, 0.466]
  - category: table
    color: black
    centre: [1.106, -0.652]
    yaw: 4.9879
    half: [0.404, 0.607, 0.379]
  - category: tv stand
    color: blue
    centre: [2.211, 1.14]
    yaw: 3.1416
    half: [0.219, 0.681, 0.511]
  - category: lamp
    color: brown
    centre: [1.183, 1.094]
    yaw: 5.0758
    half: [0.184, 0.184, 0.737]
  target: 4
  via: 1
  route:
  - [-0.752, 0.549]
  - [-0.675, -1.175]
  - [1.475, 1.925]
- id: vln-s31000-0237
  kind: vln
  seed: 1681519595
  instruction: go past the black table and stop next to the purple armchair
  start: [1.858, 1.946, -0.791]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.981, 0.271]
    half: [0.449, 0.949, 0.425]
  - category: table
    color: black
    centre: [1.147, -0.486]
    yaw: 4.8093
    half: [0.412, 0.617, 0.386]
  - category: armchair
    color: purple
    centre: [-0.939, 0.641]
    yaw: 0.2814
    half: [0.387, 0.411, 0.411]
  - category: bookshelf
    color: red
    centre: [-0.619, -2.263]
    yaw: 1.5708
    half: [0.167, 0.428, 0.857]
  - category: plant
    color: brown
    centre: [-2.215, 1.548]
    half: [0.215, 0.215, 0.478]
  target: 2
  via: 1
  route:
  - [1.858, 1.946]
  - [-0.175, -1.425]
  - [-0.175, -0.275]
- id: vln-s31000-0238
  kind: vln
  seed: 1538941775
  instruction: walk by the orange sofa, then stop at the blue lamp
  start: [0.66, 1.47, -0.0507]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.939, -0.891]
    yaw: 3.1416
    half: [0.491, 1.037, 0.464]
  - category: lamp
    color: blue
    centre: [-2.215, -0.387]
    half: [0.215, 0.215, 0.861]
  - category: plant
    color: grey
    centre: [-1.142, -0.32]
    yaw: 1.7512
    half: [0.226, 0.226, 0.502]
  - category: armchair
    color: white
    centre: [-0.36, -2.068]
    yaw: 1.5708
    half: [0.362, 0.384, 0.384]
  - category: table
    color: red
    centre: [-0.902, -1.005]
    yaw: 1.8024
    half: [0.368, 0.553, 0.345]
  - category: bookshelf
    color: brown
    centre: [1.349, -2.267]
    yaw: 1.5708
    half: [0.163, 0.42, 0.84]
  target: 1
  via: 0
  route:
  - [0.66, 1.47]
  - [0.575, -0.025]
  - [-1.825, 0.425]
- id: vln-s31000-0239
  kind: vln
  seed: 1925933004
  instruction: go around the black sofa and stop beside the black bookshelf
  start: [1.047, 1.015, 1.1413]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.961, -0.825]
    half: [0.469, 0.99, 0.443]
  - category: bookshelf
    color: black
    centre: [0.701, -2.238]
    yaw: 1.5708
    half: [0.192, 0.494, 0.989]
  - category: table
    color: yellow
    centre: [-0.646, 0.784]
    yaw: 5.0834
    half: [0.386, 0.579, 0.362]
  - category: armchair
    color: red
    centre: [2.034, 0.505]
    yaw: 3.1416
    half: [0.396, 0.421, 0.421]
  - category: tv stand
    color: blue
    centre: [0.306, 2.217]
    yaw: -1.5708
    half: [0.213, 0.664, 0.498]
  target: 1
  via: 0
  route:
  - [1.047, 1.015]
  - [-0.725, -1.025]
  - [1.675, -1.675]
- id: vln-s31000-0240
  kind: vln
  seed: 1948699031
  instruction: go around the green bookshelf and stop beside the black plant
  start: [1.927, 0.49, 1.5625]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.954, -0.437]
    half: [0.476, 1.005, 0.45]
  - category: plant
    color: black
    centre: [0.287, -1.729]
    yaw: 1.7762
    half: [0.212, 0.212, 0.471]
  - category: table
    color: yellow
    centre: [-0.78, 0.809]
    yaw: 3.4585
    half: [0.431, 0.646, 0.404]
  - category: tv stand
    color: green
    centre: [-0.952, 2.204]
    yaw: -1.5708
    half: [0.226, 0.704, 0.528]
  - category: bookshelf
    color: green
    centre: [-0.591, -2.256]
    yaw: 1.5708
    half: [0.174, 0.447, 0.894]
  target: 1
  via: 4
  route:
  - [1.927, 0.49]
  - [-0.925, -1.425]
  - [-0.375, -1.175]
- id: vln-s31000-0241
  kind: vln
  seed: 746078771
  instruction: head past the orange sofa and stop near the red armchair
  start: [-1.451, 0.963, 2.2955]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.518, 2.021]
    yaw: -1.5708
    half: [0.409, 0.864, 0.387]
  - category: bookshelf
    color: yellow
    centre: [2.263, -0.355]
    yaw: 3.1416
    half: [0.167, 0.43, 0.86]
  - category: lamp
    color: brown
    centre: [-1.996, 2.25]
    yaw: -1.5708
    half: [0.18, 0.18, 0.721]
  - category: table
    color: grey
    centre: [-1.392, -1.085]
    yaw: 3.0624
    half: [0.426, 0.638, 0.399]
  - category: armchair
    color: red
    centre: [1.231, -1.044]
    yaw: 5.1075
    half: [0.37, 0.393, 0.393]
  target: 4
  via: 0
  route:
  - [-1.451, 0.963]
  - [0.075, 1.075]
  - [0.425, -0.325]
- id: vln-s31000-0242
  kind: vln
  seed: 536857347
  instruction: pass the green sofa and wait next to the orange plant
  start: [1.758, -1.024, -2.5866]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.718, -1.988]
    yaw: 1.5708
    half: [0.442, 0.934, 0.418]
  - category: tv stand
    color: black
    centre: [2.224, 1.612]
    yaw: 3.1416
    half: [0.206, 0.641, 0.481]
  - category: plant
    color: orange
    centre: [-0.291, 0.823]
    yaw: 1.3984
    half: [0.233, 0.233, 0.518]
  - category: bookshelf
    color: brown
    centre: [-2.243, 0.482]
    half: [0.187, 0.482, 0.963]
  target: 2
  via: 0
  route:
  - [1.758, -1.024]
  - [0.925, -1.625]
  - [-0.975, 1.475]
- id: vln-s31000-0243
  kind: vln
  seed: 1153359845
  instruction: walk by the brown lamp, then stop at the white sofa
  start: [1.069, 1.93, 1.5563]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.953, -1.278]
    half: [0.477, 1.006, 0.45]
  - category: tv stand
    color: purple
    centre: [1.52, -2.218]
    yaw: 1.5708
    half: [0.212, 0.659, 0.495]
  - category: lamp
    color: brown
    centre: [2.217, -1.11]
    yaw: 3.1416
    half: [0.213, 0.213, 0.85]
  - category: bookshelf
    color: black
    centre: [-0.161, -2.258]
    yaw: 1.5708
    half: [0.172, 0.442, 0.885]
  target: 0
  via: 2
  route:
  - [1.069, 1.93]
  - [1.425, -1.325]
  - [-1.575, 0.275]
- id: vln-s31000-0244
  kind: vln
  seed: 1905490054
  instruction: walk by the white table, then stop at the green bookshelf
  start: [1.873, -1.279, 0.634]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.98, -0.322]
    half: [0.45, 0.951, 0.425]
  - category: armchair
    color: grey
    centre: [1.831, 1.571]
    yaw: -0.0829
    half: [0.375, 0.399, 0.399]
  - category: bookshelf
    color: green
    centre: [0.662, 2.239]
    yaw: -1.5708
    half: [0.191, 0.492, 0.984]
  - category: plant
    color: orange
    centre: [1.543, 0.57]
    yaw: 1.7341
    half: [0.221, 0.221, 0.492]
  - category: lamp
    color: grey
    centre: [0.936, -1.174]
    yaw: 0.3102
    half: [0.193, 0.193, 0.773]
  - category: table
    color: white
    centre: [-0.452, -1.124]
    yaw: 0.0079
    half: [0.364, 0.546, 0.341]
  target: 2
  via: 5
  route:
  - [1.873, -1.279]
  - [0.625, -0.475]
  - [-0.325, 1.875]
- id: vln-s31000-0245
  kind: vln
  seed: 1706612713
  instruction: pass the purple tv stand and wait next to the black armchair
  start: [-0.239, 0.442, -1.5333]
  obstacles:
  - category: sofa
    color: black
    centre: [1.959, 0.889]
    yaw: 3.1416
    half: [0.471, 0.994, 0.445]
  - category: bookshelf
    color: blue
    centre: [-2.238, -1.526]
    half: [0.192, 0.493, 0.987]
  - category: plant
    color: black
    centre: [2.205, -0.851]
    yaw: 3.1416
    half: [0.225, 0.225, 0.499]
  - category: armchair
    color: black
    centre: [1.712, -2.033]
    yaw: 1.5708
    half: [0.397, 0.422, 0.422]
  - category: table
    color: yellow
    centre: [-1.196, 1.35]
    yaw: 1.5472
    half: [0.368, 0.552, 0.345]
  - category: tv stand
    color: purple
    centre: [0.161, 2.216]
    yaw: -1.5708
    half: [0.214, 0.667, 0.5]
  target: 3
  via: 5
  route:
  - [-0.239, 0.442]
  - [0.725, 1.375]
  - [0.675, -1.325]
- id: vln-s31000-0246
  kind: vln
  seed: 1553336633
  instruction: head past the brown tv stand and stop near the green sofa
  start: [-0.568, -1.519, 0.9212]
  obstacles:
  - category: sofa
    color: green
    centre: [-0.606, 1.986]
    yaw: -1.5708
    half: [0.444, 0.938, 0.419]
  - category: tv stand
    color: brown
    centre: [-2.216, 1.473]
    half: [0.214, 0.664, 0.498]
  - category: bookshelf
    color: blue
    centre: [2.246, 0.236]
    yaw: 3.1416
    half: [0.184, 0.474, 0.948]
  - category: table
    color: green
    centre: [0.438, 0.74]
    yaw: 4.9446
    half: [0.431, 0.647, 0.404]
  target: 0
  via: 1
  route:
  - [-0.568, -1.519]
  - [-1.325, 0.525]
  - [-0.875, 0.925]
- id: vln-s31000-0247
  kind: vln
  seed: 62582929
  instruction: walk by the blue tv stand, then stop at the orange plant
  start: [-0.156, 1.396, -0.9936]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.543, -2.02]
    yaw: 1.5708
    half: [0.41, 0.865, 0.387]
  - category: table
    color: grey
    centre: [-0.703, 0.057]
    yaw: 1.6687
    half: [0.416, 0.624, 0.39]
  - category: tv stand
    color: blue
    centre: [0.308, -2.198]
    yaw: 1.5708
    half: [0.232, 0.722, 0.542]
  - category: plant
    color: orange
    centre: [0.518, -1.156]
    yaw: 0.3101
    half: [0.239, 0.239, 0.531]
  target: 3
  via: 2
  route:
  - [-0.156, 1.396]
  - [1.825, -1.875]
  - [1.375, -1.425]
- id: vln-s31000-0248
  kind: vln
  seed: 300128957
  instruction: walk by the purple sofa, then stop at the brown lamp
  start: [-0.114, -1.546, 0.4718]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.019, 0.786]
    half: [0.411, 0.867, 0.388]
  - category: tv stand
    color: brown
    centre: [2.201, -0.133]
    yaw: 3.1416
    half: [0.229, 0.714, 0.535]
  - category: lamp
    color: brown
    centre: [0.584, 2.222]
    yaw: -1.5708
    half: [0.208, 0.208, 0.832]
  - category: table
    color: black
    centre: [-1.73, -1.31]
    yaw: 3.3319
    half: [0.437, 0.656, 0.41]
  - category: bookshelf
    color: white
    centre: [0.83, -2.255]
    yaw: 1.5708
    half: [0.175, 0.449, 0.899]
  target: 2
  via: 0
  route:
  - [-0.114, -1.546]
  - [-0.725, 0.025]
  - [0.075, 1.525]
- id: vln-s31000-0249
  kind: vln
  seed: 1505285879
  instruction: head past the blue table and stop near the orange plant
  start: [-0.279, 1.841, -2.3265]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.972, 1.063]
    yaw: 3.1416
    half: [0.458, 0.966, 0.432]
  - category: armchair
    color: black
    centre: [-2.053, -0.382]
    half: [0.377, 0.401, 0.401]
  - category: tv stand
    color: red
    centre: [-1.719, 2.201]
    yaw: -1.5708
    half: [0.229, 0.711, 0.534]
  - category: plant
    color: orange
    centre: [1.735, -1.843]
    yaw: 1.7555
    half: [0.205, 0.205, 0.455]
  - category: table
    color: blue
    centre: [0.634, 0.664]
    yaw: 4.4844
    half: [0.378, 0.567, 0.354]
  target: 3
  via: 4
  route:
  - [-0.279, 1.841]
  - [-0.575, 0.525]
  - [1.275, -1.175]
- id: vln-s31000-0250
  kind: vln
  seed: 1471182129
  instruction: go around the blue sofa and stop beside the grey table
  start: [-0.791, 1.564, 0.0694]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.072, 1.954]
    yaw: -1.5708
    half: [0.476, 1.005, 0.45]
  - category: plant
    color: green
    centre: [-1.487, 2.205]
    yaw: -1.5708
    half: [0.225, 0.225, 0.5]
  - category: lamp
    color: brown
    centre: [-1.066, 0.281]
    yaw: 4.932
    half: [0.198, 0.198, 0.793]
  - category: tv stand
    color: yellow
    centre: [0.661, -2.202]
    yaw: 1.5708
    half: [0.228, 0.708, 0.531]
  - category: table
    color: grey
    centre: [-0.937, -1.515]
    yaw: 2.8335
    half: [0.42, 0.63, 0.394]
  - category: bookshelf
    color: orange
    centre: [-2.26, -0.96]
    half: [0.17, 0.436, 0.873]
  target: 4
  via: 0
  route:
  - [-0.791, 1.564]
  - [1.525, 0.925]
  - [0.225, -0.825]
- id: vln-s31000-0251
  kind: vln
  seed: 795556398
  instruction: go around the purple plant and stop beside the purple sofa
  start: [-0.517, 1.129, 0.6454]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.18, -1.95]
    yaw: 1.5708
    half: [0.48, 1.013, 0.453]
  - category: lamp
    color: orange
    centre: [-0.019, 0.391]
    yaw: 0.1334
    half: [0.194, 0.194, 0.777]
  - category: bookshelf
    color: purple
    centre: [2.258, 1.464]
    yaw: 3.1416
    half: [0.172, 0.441, 0.883]
  - category: armchair
    color: purple
    centre: [0.341, -0.803]
    yaw: 1.2062
    half: [0.385, 0.409, 0.409]
  - category: plant
    color: purple
    centre: [0.625, -2.224]
    yaw: 1.5708
    half: [0.206, 0.206, 0.457]
  target: 0
  via: 4
  route:
  - [-0.517, 1.129]
  - [1.575, -1.875]
  - [-1.525, -0.825]
- id: vln-s31000-0252
  kind: vln
  seed: 1030673390
  instruction: go around the purple lamp and stop beside the red bookshelf
  start: [1.911, 0.909, -1.8763]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.948, 0.491]
    half: [0.482, 1.017, 0.455]
  - category: armchair
    color: purple
    centre: [1.553, -1.637]
    yaw: 1.9529
    half: [0.42, 0.446, 0.446]
  - category: lamp
    color: purple
    centre: [-1.47, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.722]
  - category: plant
    color: brown
    centre: [0.485, -2.215]
    yaw: 1.5708
    half: [0.215, 0.215, 0.478]
  - category: bookshelf
    color: red
    centre: [-0.848, 2.254]
    yaw: -1.5708
    half: [0.176, 0.452, 0.905]
  - category: tv stand
    color: white
    centre: [1.162, 2.195]
    yaw: -1.5708
    half: [0.235, 0.733, 0.549]
  target: 4
  via: 2
  route:
  - [1.911, 0.909]
  - [-0.675, -1.625]
  - [-0.875, 1.425]
- id: vln-s31000-0253
  kind: vln
  seed: 1928326358
  instruction: pass the grey armchair and wait next to the grey bookshelf
  start: [0.801, -1.118, -1.0186]
  obstacles:
  - category: sofa
    color: green
    centre: [1.989, -1.282]
    yaw: 3.1416
    half: [0.441, 0.93, 0.416]
  - category: bookshelf
    color: grey
    centre: [-2.262, -0.894]
    half: [0.168, 0.431, 0.862]
  - category: tv stand
    color: white
    centre: [-0.691, -2.216]
    yaw: 1.5708
    half: [0.214, 0.666, 0.5]
  - category: armchair
    color: grey
    centre: [2.01, 2.06]
    yaw: -1.5708
    half: [0.37, 0.393, 0.393]
  - category: lamp
    color: blue
    centre: [0.465, 1.294]
    yaw: 3.1632
    half: [0.187, 0.187, 0.748]
  - category: plant
    color: blue
    centre: [-1.778, -2.211]
    yaw: 1.5708
    half: [0.219, 0.219, 0.487]
  target: 1
  via: 3
  route:
  - [0.801, -1.118]
  - [1.825, 0.975]
  - [-1.525, -0.275]
- id: vln-s31000-0254
  kind: vln
  seed: 644628607
  instruction: walk by the blue bookshelf, then stop at the white lamp
  start: [0.184, 1.875, -0.441]
  obstacles:
  - category: sofa
    color: purple
    centre: [2.001, 1.231]
    yaw: 3.1416
    half: [0.429, 0.906, 0.405]
  - category: plant
    color: black
    centre: [-2.2, -0.886]
    half: [0.23, 0.23, 0.512]
  - category: bookshelf
    color: blue
    centre: [-2.26, -1.702]
    half: [0.17, 0.437, 0.874]
  - category: lamp
    color: white
    centre: [1.259, -1.454]
    yaw: 2.8733
    half: [0.216, 0.216, 0.863]
  target: 3
  via: 2
  route:
  - [0.184, 1.875]
  - [-1.525, -1.725]
  - [0.475, -1.675]
- id: vln-s31000-0255
  kind: vln
  seed: 467624423
  instruction: pass the purple tv stand and wait next to the yellow lamp
  start: [1.164, -1.309, 0.4587]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.974, 0.533]
    half: [0.456, 0.964, 0.431]
  - category: tv stand
    color: purple
    centre: [2.213, -1.217]
    yaw: 3.1416
    half: [0.217, 0.675, 0.506]
  - category: armchair
    color: yellow
    centre: [-0.195, -1.191]
    yaw: 3.0171
    half: [0.385, 0.409, 0.409]
  - category: lamp
    color: yellow
    centre: [-0.129, 2.225]
    yaw: -1.5708
    half: [0.205, 0.205, 0.818]
  - category: bookshelf
    color: black
    centre: [-1.273, -2.253]
    yaw: 1.5708
    half: [0.177, 0.455, 0.91]
  target: 3
  via: 1
  route:
  - [1.164, -1.309]
  - [1.775, 0.275]
  - [-0.675, 1.475]
- id: vln-s31000-0256
  kind: vln
  seed: 690120054
  instruction: go around the blue plant and stop beside the green armchair
  start: [-1.803, -1.68, -1.4912]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.96, -0.022]
    half: [0.47, 0.993, 0.444]
  - category: plant
    color: blue
    centre: [-1.06, 0.045]
    yaw: 1.4254
    half: [0.225, 0.225, 0.501]
  - category: bookshelf
    color: grey
    centre: [-0.106, -2.242]
    yaw: 1.5708
    half: [0.188, 0.484, 0.967]
  - category: armchair
    color: green
    centre: [1.373, 1.243]
    yaw: 3.2141
    half: [0.413, 0.439, 0.439]
  target: 3
  via: 1
  route:
  - [-1.803, -1.68]
  - [-0.925, 1.075]
  - [0.425, 0.725]
- id: vln-s31000-0257
  kind: vln
  seed: 1355876461
  instruction: go around the brown sofa and stop beside the brown plant
  start: [1.146, 1.865, -1.6387]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.255, -2.008]
    yaw: 1.5708
    half: [0.422, 0.89, 0.398]
  - category: tv stand
    color: blue
    centre: [-2.205, 0.222]
    half: [0.225, 0.7, 0.525]
  - category: bookshelf
    color: green
    centre: [2.27, 1.993]
    yaw: 3.1416
    half: [0.16, 0.411, 0.823]
  - category: plant
    color: brown
    centre: [2.218, -1.697]
    yaw: 3.1416
    half: [0.212, 0.212, 0.472]
  target: 3
  via: 0
  route:
  - [1.146, 1.865]
  - [1.125, -0.975]
  - [1.425, -1.875]
- id: vln-s31000-0258
  kind: vln
  seed: 1989653938
  instruction: walk by the blue table, then stop at the black bookshelf
  start: [-0.79, 0.668, -0.5907]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.39, 1.94]
    yaw: -1.5708
    half: [0.49, 1.034, 0.463]
  - category: armchair
    color: black
    centre: [0.402, -2.004]
    yaw: 1.5708
    half: [0.426, 0.452, 0.452]
  - category: table
    color: blue
    centre: [1.737, -1.054]
    yaw: 2.9809
    half: [0.41, 0.615, 0.384]
  - category: bookshelf
    color: black
    centre: [1.982, 2.262]
    yaw: -1.5708
    half: [0.168, 0.431, 0.862]
  - category: lamp
    color: white
    centre: [0.552, 0.838]
    yaw: 4.8565
    half: [0.208, 0.208, 0.834]
  target: 3
  via: 2
  route:
  - [-0.79, 0.668]
  - [0.575, -0.925]
  - [1.775, 1.475]
- id: vln-s31000-0259
  kind: vln
  seed: 1113436858
  instruction: walk by the brown armchair, then stop at the green sofa
  start: [1.794, 0.149, 0.1397]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.942, -1.082]
    half: [0.488, 1.029, 0.461]
  - category: bookshelf
    color: black
    centre: [2.265, -1.265]
    yaw: 3.1416
    half: [0.165, 0.425, 0.849]
  - category: table
    color: white
    centre: [0.674, 1.247]
    yaw: 1.964
    half: [0.378, 0.567, 0.354]
  - category: armchair
    color: brown
    centre: [0.906, -1.531]
    yaw: 4.7995
    half: [0.392, 0.417, 0.417]
  target: 0
  via: 3
  route:
  - [1.794, 0.149]
  - [-0.225, -1.525]
  - [-0.875, -0.425]
- id: vln-s31000-0260
  kind: vln
  seed: 404666438
  instruction: pass the grey bookshelf and wait next to the orange table
  start: [1.282, -1.787, -0.6567]
  obstacles:
  - category: sofa
    color: black
    centre: [1.983, 0.748]
    yaw: 3.1416
    half: [0.447, 0.944, 0.422]
  - category: table
    color: orange
    centre: [-0.95, 1.509]
    yaw: 2.9368
    half: [0.411, 0.616, 0.385]
  - category: lamp
    color: black
    centre: [-1.092, -2.21]
    yaw: 1.5708
    half: [0.22, 0.22, 0.879]
  - category: bookshelf
    color: grey
    centre: [-2.257, -1.19]
    half: [0.173, 0.444, 0.889]
  target: 1
  via: 3
  route:
  - [1.282, -1.787]
  - [-1.275, -1.425]
  - [-1.075, 0.375]
- id: vln-s31000-0261
  kind: vln
  seed: 983924746
  instruction: pass the yellow plant and wait next to the red sofa
  start: [-1.773, -0.673, -2.1454]
  obstacles:
  - category: sofa
    color: red
    centre: [1.954, -0.68]
    yaw: 3.1416
    half: [0.476, 1.004, 0.449]
  - category: plant
    color: yellow
    centre: [-1.496, -1.403]
    yaw: 1.3066
    half: [0.209, 0.209, 0.463]
  - category: armchair
    color: purple
    centre: [-1.772, 2.036]
    yaw: -1.5708
    half: [0.394, 0.419, 0.419]
  - category: bookshelf
    color: white
    centre: [-0.561, -2.266]
    yaw: 1.5708
    half: [0.164, 0.422, 0.844]
  - category: lamp
    color: yellow
    centre: [1.788, 1.361]
    yaw: 5.0073
    half: [0.214, 0.214, 0.856]
  target: 0
  via: 1
  route:
  - [-1.773, -0.673]
  - [-0.375, -1.025]
  - [0.875, -1.475]
- id: vln-s31000-0262
  kind: vln
  seed: 863713203
  instruction: head past the orange lamp and stop near the orange bookshelf
  start: [0.978, -0.506, 1.6516]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.505, -2.019]
    yaw: 1.5708
    half: [0.411, 0.867, 0.388]
  - category: table
    color: grey
    centre: [0.657, 0.829]
    yaw: -0.0118
    half: [0.422, 0.634, 0.396]
  - category: bookshelf
    color: orange
    centre: [-2.271, -0.734]
    half: [0.159, 0.409, 0.817]
  - category: plant
    color: green
    centre: [-0.784, -2.207]
    yaw: 1.5708
    half: [0.223, 0.223, 0.495]
  - category: tv stand
    color: white
    centre: [2.226, 1.46]
    yaw: 3.1416
    half: [0.204, 0.635, 0.476]
  - category: lamp
    color: orange
    centre: [-2.212, 2.247]
    yaw: -1.5708
    half: [0.183, 0.183, 0.731]
  target: 2
  via: 5
  route:
  - [0.978, -0.506]
  - [-1.225, 1.825]
  - [-1.875, 0.275]
- id: vln-s31000-0263
  kind: vln
  seed: 713432930
  instruction: head past the green lamp and stop near the white plant
  start: [1.266, -0.178, -1.4901]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.206, 2.015]
    yaw: -1.5708
    half: [0.415, 0.876, 0.392]
  - category: bookshelf
    color: yellow
    centre: [-2.244, -0.732]
    half: [0.186, 0.479, 0.957]
  - category: lamp
    color: green
    centre: [1.301, 1.7]
    yaw: 1.7231
    half: [0.201, 0.201, 0.803]
  - category: plant
    color: white
    centre: [-1.812, -1.459]
    yaw: 4.3885
    half: [0.208, 0.208, 0.462]
  - category: tv stand
    color: white
    centre: [2.191, 0.801]
    yaw: 3.1416
    half: [0.239, 0.744, 0.558]
  - category: armchair
    color: red
    centre: [1.479, -2.066]
    yaw: 1.5708
    half: [0.364, 0.386, 0.386]
  target: 3
  via: 2
  route:
  - [1.266, -0.178]
  - [1.325, 0.925]
  - [-0.975, -1.725]
- id: vln-s31000-0264
  kind: vln
  seed: 860382499
  instruction: go past the blue plant and stop next to the white tv stand
  start: [-1.302, -0.393, -2.7031]
  obstacles:
  - category: sofa
    color: black
    centre: [1.972, 0.635]
    yaw: 3.1416
    half: [0.458, 0.967, 0.433]
  - category: plant
    color: blue
    centre: [0.866, 2.184]
    yaw: -1.5708
    half: [0.246, 0.246, 0.547]
  - category: table
    color: yellow
    centre: [0.526, 0.334]
    yaw: 4.44
    half: [0.367, 0.55, 0.344]
  - category: bookshelf
    color: white
    centre: [-1.678, -2.246]
    yaw: 1.5708
    half: [0.184, 0.474, 0.949]
  - category: tv stand
    color: white
    centre: [1.257, -2.205]
    yaw: 1.5708
    half: [0.225, 0.699, 0.525]
  target: 4
  via: 1
  route:
  - [-1.302, -0.393]
  - [-0.075, 1.775]
  - [1.725, -1.425]
- id: vln-s31000-0265
  kind: vln
  seed: 347130723
  instruction: go past the white lamp and stop next to the purple plant
  start: [-0.935, -1.011, -1.4543]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.962, 0.719]
    yaw: 3.1416
    half: [0.468, 0.987, 0.442]
  - category: plant
    color: purple
    centre: [-0.387, 1.626]
    yaw: 4.6647
    half: [0.221, 0.221, 0.49]
  - category: lamp
    color: white
    centre: [0.124, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.862]
  - category: tv stand
    color: yellow
    centre: [1.278, 2.216]
    yaw: -1.5708
    half: [0.214, 0.667, 0.5]
  - category: bookshelf
    color: grey
    centre: [-2.243, 0.068]
    half: [0.187, 0.481, 0.963]
  - category: table
    color: orange
    centre: [0.703, 1.075]
    yaw: 4.4761
    half: [0.403, 0.605, 0.378]
  target: 1
  via: 2
  route:
  - [-0.935, -1.011]
  - [0.525, -1.275]
  - [-1.275, 1.625]
- id: vln-s31000-0266
  kind: vln
  seed: 1637395740
  instruction: go around the black plant and stop beside the orange sofa
  start: [1.259, 0.338, -2.2119]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.941, -0.379]
    half: [0.489, 1.033, 0.462]
  - category: lamp
    color: brown
    centre: [2.247, 1.86]
    yaw: 3.1416
    half: [0.183, 0.183, 0.731]
  - category: tv stand
    color: blue
    centre: [2.201, 0.783]
    yaw: 3.1416
    half: [0.229, 0.711, 0.533]
  - category: plant
    color: black
    centre: [0.535, 1.242]
    yaw: 1.6615
    half: [0.245, 0.245, 0.543]
  target: 0
  via: 3
  route:
  - [1.259, 0.338]
  - [-0.075, 0.275]
  - [-0.825, -1.525]
- id: vln-s31000-0267
  kind: vln
  seed: 804788914
  instruction: walk by the purple lamp, then stop at the purple armchair
  start: [-0.606, 1.413, 2.5259]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.87, -1.967]
    yaw: 1.5708
    half: [0.463, 0.978, 0.438]
  - category: lamp
    color: purple
    centre: [1.661, 2.242]
    yaw: -1.5708
    half: [0.188, 0.188, 0.754]
  - category: tv stand
    color: grey
    centre: [2.2, -0.731]
    yaw: 3.1416
    half: [0.23, 0.715, 0.536]
  - category: armchair
    color: purple
    centre: [1.365, -0.884]
    yaw: 0.0697
    half: [0.428, 0.455, 0.455]
  target: 3
  via: 1
  route:
  - [-0.606, 1.413]
  - [1.275, 1.325]
  - [0.425, -0.275]
- id: vln-s31000-0268
  kind: vln
  seed: 426830586
  instruction: pass the grey sofa and wait next to the brown bookshelf
  start: [-1.949, -1.324, -0.138]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.959, 0.246]
    half: [0.471, 0.994, 0.445]
  - category: table
    color: brown
    centre: [0.248, -0.477]
    yaw: 2.8173
    half: [0.362, 0.542, 0.339]
  - category: armchair
    color: white
    centre: [0.811, -1.994]
    yaw: 1.5708
    half: [0.436, 0.464, 0.464]
  - category: bookshelf
    color: brown
    centre: [2.26, 0.476]
    yaw: 3.1416
    half: [0.17, 0.436, 0.872]
  - category: lamp
    color: yellow
    centre: [1.569, 1.051]
    yaw: 4.375
    half: [0.218, 0.218, 0.873]
  target: 3
  via: 0
  route:
  - [-1.949, -1.324]
  - [-0.675, 0.975]
  - [1.725, -0.525]
- id: vln-s31000-0269
  kind: vln
  seed: 1210226619
  instruction: head past the yellow sofa and stop near the white plant
  start: [1.707, 0.464, 1.5533]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.175, -1.961]
    yaw: 1.5708
    half: [0.469, 0.989, 0.443]
  - category: table
    color: orange
    centre: [-1.051, 1.148]
    yaw: 1.5274
    half: [0.436, 0.654, 0.409]
  - category: plant
    color: white
    centre: [-2.215, 0.524]
    half: [0.215, 0.215, 0.479]
  - category: bookshelf
    color: black
    centre: [1.161, 2.246]
    yaw: -1.5708
    half: [0.184, 0.474, 0.948]
  - category: lamp
    color: green
    centre: [0.829, -0.568]
    yaw: 1.1806
    half: [0.193, 0.193, 0.77]
  target: 2
  via: 0
  route:
  - [1.707, 0.464]
  - [-1.075, -0.875]
  - [-1.725, -0.275]
- id: vln-s31000-0270
  kind: vln
  seed: 530352047
  instruction: walk by the yellow plant, then stop at the brown sofa
  start: [-1.161, -1.877, 1.8665]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.368, 1.96]
    yaw: -1.5708
    half: [0.47, 0.992, 0.444]
  - category: armchair
    color: white
    centre: [-1.078, 0.161]
    yaw: 1.3153
    half: [0.377, 0.4, 0.4]
  - category: bookshelf
    color: blue
    centre: [-2.258, 0.551]
    half: [0.172, 0.441, 0.883]
  - category: tv stand
    color: orange
    centre: [1.098, -2.214]
    yaw: 1.5708
    half: [0.216, 0.672, 0.504]
  - category: plant
    color: yellow
    centre: [-0.178, 1.017]
    yaw: -0.2613
    half: [0.236, 0.236, 0.523]
  - category: table
    color: blue
    centre: [1.237, -1.365]
    yaw: 1.337
    half: [0.393, 0.59, 0.369]
  target: 0
  via: 4
  route:
  - [-1.161, -1.877]
  - [0.575, 0.125]
  - [1.825, 0.925]
- id: vln-s31000-0271
  kind: vln
  seed: 270246226
  instruction: head past the grey sofa and stop near the grey lamp
  start: [0.189, 1.77, 1.2213]
  obstacles:
  - category: sofa
    color: grey
    centre: [-2.0, 1.326]
    half: [0.43, 0.907, 0.406]
  - category: bookshelf
    color: yellow
    centre: [-2.249, -1.059]
    half: [0.181, 0.466, 0.932]
  - category: lamp
    color: grey
    centre: [-1.554, -0.882]
    yaw: -0.089
    half: [0.21, 0.21, 0.842]
  - category: table
    color: yellow
    centre: [1.797, 0.587]
    yaw: 3.1536
    half: [0.419, 0.628, 0.393]
  - category: plant
    color: grey
    centre: [1.013, -2.207]
    yaw: 1.5708
    half: [0.223, 0.223, 0.495]
  target: 2
  via: 0
  route:
  - [0.189, 1.77]
  - [-0.725, 1.175]
  - [-0.825, -1.125]
- id: vln-s31000-0272
  kind: vln
  seed: 444957045
  instruction: head past the white tv stand and stop near the red armchair
  start: [-0.513, -1.694, 1.2485]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.999, 0.729]
    yaw: 3.1416
    half: [0.431, 0.91, 0.407]
  - category: plant
    color: red
    centre: [0.004, 1.639]
    yaw: 1.2429
    half: [0.247, 0.247, 0.549]
  - category: armchair
    color: red
    centre: [-2.02, 1.847]
    half: [0.41, 0.436, 0.436]
  - category: table
    color: brown
    centre: [0.683, -1.083]
    yaw: 3.4048
    half: [0.438, 0.657, 0.41]
  - category: lamp
    color: brown
    centre: [-1.768, 1.113]
    yaw: 4.7712
    half: [0.184, 0.184, 0.736]
  - category: tv stand
    color: white
    centre: [1.492, 2.22]
    yaw: -1.5708
    half: [0.21, 0.654, 0.49]
  target: 2
  via: 5
  route:
  - [-0.513, -1.694]
  - [0.925, 1.375]
  - [-1.075, 1.425]
- id: vln-s31000-0273
  kind: vln
  seed: 1497222897
  instruction: head past the yellow lamp and stop near the blue armchair
  start: [-1.471, 1.392, -2.5793]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.972, -0.799]
    yaw: 3.1416
    half: [0.458, 0.967, 0.433]
  - category: armchair
    color: blue
    centre: [-0.609, -1.636]
    yaw: 5.0816
    half: [0.36, 0.383, 0.383]
  - category: tv stand
    color: green
    centre: [-0.556, 2.217]
    yaw: -1.5708
    half: [0.213, 0.664, 0.498]
  - category: lamp
    color: yellow
    centre: [-0.476, 0.09]
    yaw: 1.6356
    half: [0.202, 0.202, 0.809]
  target: 1
  via: 3
  route:
  - [-1.471, 1.392]
  - [-1.475, -0.025]
  - [-1.025, -0.825]
- id: vln-s31000-0274
  kind: vln
  seed: 1470298067
  instruction: pass the yellow bookshelf and wait next to the purple sofa
  start: [1.024, 0.312, 0.1004]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.017, 0.79]
    half: [0.413, 0.872, 0.39]
  - category: armchair
    color: red
    centre: [-0.667, -0.61]
    yaw: 3.0779
    half: [0.431, 0.458, 0.458]
  - category: bookshelf
    color: yellow
    centre: [1.489, 2.242]
    yaw: -1.5708
    half: [0.188, 0.484, 0.969]
  - category: lamp
    color: brown
    centre: [0.946, -2.217]
    yaw: 1.5708
    half: [0.213, 0.213, 0.85]
  target: 0
  via: 2
  route:
  - [1.024, 0.312]
  - [0.425, 1.825]
  - [-0.925, 0.975]
- id: vln-s31000-0275
  kind: vln
  seed: 1383768646
  instruction: walk by the orange lamp, then stop at the purple plant
  start: [-1.843, -1.917, 1.9887]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.968, -1.11]
    yaw: 3.1416
    half: [0.462, 0.975, 0.436]
  - category: bookshelf
    color: white
    centre: [-2.255, -0.982]
    half: [0.175, 0.449, 0.898]
  - category: lamp
    color: orange
    centre: [-0.479, 0.069]
    yaw: 3.1297
    half: [0.205, 0.205, 0.819]
  - category: tv stand
    color: blue
    centre: [-2.205, 1.717]
    half: [0.225, 0.701, 0.526]
  - category: table
    color: red
    centre: [-0.752, 1.005]
    yaw: 4.4969
    half: [0.391, 0.586, 0.366]
  - category: plant
    color: purple
    centre: [1.705, 1.645]
    yaw: 1.6875
    half: [0.203, 0.203, 0.451]
  target: 5
  via: 2
  route:
  - [-1.843, -1.917]
  - [-0.525, -0.775]
  - [1.325, 0.775]
- id: vln-s31000-0276
  kind: vln
  seed: 536418890
  instruction: pass the black sofa and wait next to the orange table
  start: [-1.265, 1.015, -1.0367]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.941, -0.89]
    half: [0.489, 1.031, 0.461]
  - category: lamp
    color: orange
    centre: [0.709, 1.075]
    yaw: -0.2718
    half: [0.215, 0.215, 0.861]
  - category: table
    color: orange
    centre: [1.411, 0.221]
    yaw: 0.0299
    half: [0.376, 0.564, 0.352]
  - category: bookshelf
    color: yellow
    centre: [1.943, 2.248]
    yaw: -1.5708
    half: [0.182, 0.468, 0.937]
  - category: plant
    color: red
    centre: [-1.229, 1.914]
    yaw: 3.3394
    half: [0.221, 0.221, 0.491]
  target: 2
  via: 0
  route:
  - [-1.265, 1.015]
  - [-0.825, -0.925]
  - [1.475, 1.325]
- id: vln-s31000-0277
  kind: vln
  seed: 119252837
  instruction: pass the blue table and wait next to the white tv stand
  start: [1.064, -0.917, -0.4778]
  obstacles:
  - category: sofa
    color: yellow
    centre: [2.02, 0.378]
    yaw: 3.1416
    half: [0.41, 0.865, 0.387]
  - category: tv stand
    color: white
    centre: [-1.196, 2.214]
    yaw: -1.5708
    half: [0.216, 0.672, 0.504]
  - category: lamp
    color: red
    centre: [-1.974, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.831]
  - category: bookshelf
    color: grey
    centre: [1.39, 2.238]
    yaw: -1.5708
    half: [0.192, 0.493, 0.987]
  - category: table
    color: blue
    centre: [-1.522, -0.389]
    yaw: 0.0267
    half: [0.395, 0.592, 0.37]
  target: 1
  via: 4
  route:
  - [1.064, -0.917]
  - [-0.425, -1.275]
  - [-0.175, 1.425]
- id: vln-s31000-0278
  kind: vln
  seed: 1254840410
  instruction: go around the orange sofa and stop beside the yellow table
  start: [0.342, 1.714, 0.0908]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.988, 1.269]
    half: [0.442, 0.934, 0.418]
  - category: tv stand
    color: purple
    centre: [-2.186, -1.257]
    half: [0.244, 0.759, 0.569]
  - category: table
    color: yellow
    centre: [-0.899, -1.059]
    yaw: 1.2488
    half: [0.374, 0.561, 0.351]
  - category: armchair
    color: brown
    centre: [2.005, -0.874]
    yaw: 3.1416
    half: [0.425, 0.451, 0.451]
  - category: lamp
    color: black
    centre: [-0.262, -2.242]
    yaw: 1.5708
    half: [0.188, 0.188, 0.751]
  target: 2
  via: 0
  route:
  - [0.342, 1.714]
  - [-0.775, 0.575]
  - [0.275, -0.425]
- id: vln-s31000-0279
  kind: vln
  seed: 1398406910
  instruction: walk by the brown sofa, then stop at the purple lamp
  start: [-0.623, -1.052, 2.9883]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.948, 2.01]
    yaw: -1.5708
    half: [0.42, 0.887, 0.397]
  - category: table
    color: yellow
    centre: [-1.403, 1.15]
    yaw: 4.5737
    half: [0.428, 0.642, 0.401]
  - category: bookshelf
    color: black
    centre: [-0.445, -2.259]
    yaw: 1.5708
    half: [0.171, 0.44, 0.88]
  - category: lamp
    color: purple
    centre: [2.248, -0.098]
    yaw: 3.1416
    half: [0.182, 0.182, 0.728]
  target: 3
  via: 0
  route:
  - [-0.623, -1.052]
  - [0.975, 0.875]
  - [1.425, 0.075]
- id: vln-s31000-0280
  kind: vln
  seed: 953951803
  instruction: go around the green lamp and stop beside the yellow plant
  start: [1.158, 0.869, -0.9229]
  obstacles:
  - category: sofa
    color: red
    centre: [0.774, 1.94]
    yaw: -1.5708
    half: [0.49, 1.035, 0.463]
  - category: plant
    color: yellow
    centre: [-2.192, -1.986]
    half: [0.238, 0.238, 0.53]
  - category: table
    color: red
    centre: [-0.71, 0.176]
    yaw: 1.2596
    half: [0.403, 0.604, 0.378]
  - category: lamp
    color: green
    centre: [1.444, -2.228]
    yaw: 1.5708
    half: [0.202, 0.202, 0.809]
  target: 1
  via: 3
  route:
  - [1.158, 0.869]
  - [1.675, -1.475]
  - [-1.525, -1.475]
- id: vln-s31000-0281
  kind: vln
  seed: 457708367
  instruction: go past the purple armchair and stop next to the yellow sofa
  start: [1.203, -1.127, 1.9556]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.248, 1.986]
    yaw: -1.5708
    half: [0.444, 0.938, 0.42]
  - category: table
    color: black
    centre: [-1.548, 0.686]
    yaw: 0.0134
    half: [0.387, 0.58, 0.362]
  - category: armchair
    color: purple
    centre: [0.105, 0.533]
    yaw: -0.2346
    half: [0.392, 0.416, 0.416]
  - category: bookshelf
    color: white
    centre: [-2.261, 0.095]
    half: [0.169, 0.434, 0.867]
  target: 0
  via: 2
  route:
  - [1.203, -1.127]
  - [-0.125, -0.625]
  - [1.325, 0.975]
- id: vln-s31000-0282
  kind: vln
  seed: 430518770
  instruction: head past the green table and stop near the green tv stand
  start: [-1.712, -0.273, -0.6059]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.797, 1.961]
    yaw: -1.5708
    half: [0.469, 0.99, 0.443]
  - category: table
    color: green
    centre: [1.648, 1.058]
    yaw: 2.7902
    half: [0.44, 0.659, 0.412]
  - category: tv stand
    color: green
    centre: [2.224, -0.838]
    yaw: 3.1416
    half: [0.206, 0.64, 0.48]
  - category: plant
    color: blue
    centre: [-0.855, 0.676]
    yaw: 3.3253
    half: [0.22, 0.22, 0.489]
  target: 2
  via: 1
  route:
  - [-1.712, -0.273]
  - [0.825, -0.175]
  - [1.375, -0.525]
- id: vln-s31000-0283
  kind: vln
  seed: 1381873179
  instruction: walk by the white armchair, then stop at the purple tv stand
  start: [0.296, -0.96, 0.0867]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.995, 0.19]
    half: [0.435, 0.919, 0.411]
  - category: lamp
    color: red
    centre: [-2.213, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.857]
  - category: bookshelf
    color: orange
    centre: [-2.267, -1.261]
    half: [0.163, 0.42, 0.839]
  - category: plant
    color: black
    centre: [1.748, -1.302]
    yaw: 1.2339
    half: [0.211, 0.211, 0.468]
  - category: tv stand
    color: purple
    centre: [1.573, 2.197]
    yaw: -1.5708
    half: [0.233, 0.724, 0.543]
  - category: armchair
    color: white
    centre: [-2.044, 1.911]
    half: [0.386, 0.41, 0.41]
  target: 4
  via: 5
  route:
  - [0.296, -0.96]
  - [-1.025, 1.475]
  - [1.725, 1.375]
- id: vln-s31000-0284
  kind: vln
  seed: 234341672
  instruction: go around the blue lamp and stop beside the blue tv stand
  start: [0.862, 1.756, 0.0617]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.393, -1.994]
    yaw: 1.5708
    half: [0.436, 0.92, 0.412]
  - category: tv stand
    color: blue
    centre: [-2.206, 0.41]
    half: [0.224, 0.696, 0.522]
  - category: plant
    color: yellow
    centre: [-0.444, 2.221]
    yaw: -1.5708
    half: [0.209, 0.209, 0.463]
  - category: armchair
    color: red
    centre: [2.058, 0.986]
    yaw: 3.1416
    half: [0.372, 0.395, 0.395]
  - category: lamp
    color: blue
    centre: [2.212, -0.142]
    yaw: 3.1416
    half: [0.218, 0.218, 0.873]
  - category: bookshelf
    color: brown
    centre: [-1.154, -2.258]
    yaw: 1.5708
    half: [0.172, 0.443, 0.887]
  target: 1
  via: 4
  route:
  - [0.862, 1.756]
  - [1.575, -0.875]
  - [-1.375, 0.875]
- id: vln-s31000-0285
  kind: vln
  seed: 1931743635
  instruction: head past the brown tv stand and stop near the green plant
  start: [0.572, 1.677, 0.1402]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.256, -1.957]
    yaw: 1.5708
    half: [0.473, 0.999, 0.447]
  - category: bookshelf
    color: blue
    centre: [-2.243, 1.002]
    half: [0.187, 0.481, 0.963]
  - category: plant
    color: green
    centre: [-1.374, -1.552]
    yaw: 1.7493
    half: [0.212, 0.212, 0.472]
  - category: tv stand
    color: brown
    centre: [2.216, -0.361]
    yaw: 3.1416
    half: [0.214, 0.665, 0.499]
  - category: table
    color: brown
    centre: [-0.631, 0.817]
    yaw: 3.2002
    half: [0.404, 0.606, 0.379]
  target: 2
  via: 3
  route:
  - [0.572, 1.677]
  - [1.725, 1.075]
  - [-0.975, -0.775]
- id: vln-s31000-0286
  kind: vln
  seed: 1448391107
  instruction: go past the purple plant and stop next to the green bookshelf
  start: [-1.751, -1.529, -2.1418]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.174, -2.019]
    yaw: 1.5708
    half: [0.411, 0.868, 0.388]
  - category: plant
    color: purple
    centre: [-0.754, 0.852]
    yaw: 5.032
    half: [0.229, 0.229, 0.51]
  - category: table
    color: yellow
    centre: [1.6, -1.106]
    yaw: 3.3026
    half: [0.421, 0.631, 0.395]
  - category: bookshelf
    color: green
    centre: [2.27, 0.308]
    yaw: 3.1416
    half: [0.16, 0.412, 0.824]
  - category: armchair
    color: black
    centre: [-1.361, 2.064]
    yaw: -1.5708
    half: [0.366, 0.389, 0.389]
  - category: tv stand
    color: green
    centre: [-2.217, 1.536]
    half: [0.213, 0.663, 0.497]
  target: 3
  via: 1
  route:
  - [-1.751, -1.529]
  - [-0.675, -0.075]
  - [1.775, 1.175]
- id: vln-s31000-0287
  kind: vln
  seed: 1246329051
  instruction: walk by the black plant, then stop at the brown armchair
  start: [0.677, 0.91, 1.5598]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.976, 1.124]
    yaw: 3.1416
    half: [0.454, 0.958, 0.429]
  - category: plant
    color: black
    centre: [2.199, -0.244]
    yaw: 3.1416
    half: [0.231, 0.231, 0.512]
  - category: armchair
    color: brown
    centre: [-1.439, -2.06]
    yaw: 1.5708
    half: [0.37, 0.393, 0.393]
  - category: lamp
    color: grey
    centre: [-1.477, -1.248]
    yaw: 3.3078
    half: [0.217, 0.217, 0.867]
  - category: tv stand
    color: white
    centre: [-1.738, 2.219]
    yaw: -1.5708
    half: [0.211, 0.655, 0.492]
  target: 2
  via: 1
  route:
  - [0.677, 0.91]
  - [1.225, -0.975]
  - [-0.525, -1.275]
- id: vln-s31000-0288
  kind: vln
  seed: 457492948
  instruction: head past the grey sofa and stop near the grey lamp
  start: [-1.441, 0.69, -2.4011]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.299, 1.994]
    yaw: -1.5708
    half: [0.436, 0.921, 0.412]
  - category: bookshelf
    color: purple
    centre: [-2.256, 1.003]
    half: [0.174, 0.448, 0.895]
  - category: armchair
    color: white
    centre: [-0.245, 2.003]
    yaw: -1.5708
    half: [0.427, 0.454, 0.454]
  - category: lamp
    color: grey
    centre: [-2.201, -2.229]
    yaw: 1.5708
    half: [0.201, 0.201, 0.804]
  target: 3
  via: 0
  route:
  - [-1.441, 0.69]
  - [0.275, 0.725]
  - [-1.425, -1.875]
- id: vln-s31000-0289
  kind: vln
  seed: 870211694
  instruction: go past the grey tv stand and stop next to the purple bookshelf
  start: [-1.081, 1.934, 2.8112]
  obstacles:
  - category: sofa
    color: white
    centre: [1.389, 1.978]
    yaw: -1.5708
    half: [0.452, 0.955, 0.427]
  - category: bookshelf
    color: purple
    centre: [-1.27, -2.242]
    yaw: 1.5708
    half: [0.188, 0.482, 0.965]
  - category: table
    color: grey
    centre: [1.138, -0.207]
    yaw: 0.0638
    half: [0.426, 0.639, 0.4]
  - category: plant
    color: purple
    centre: [2.189, -0.83]
    yaw: 3.1416
    half: [0.241, 0.241, 0.535]
  - category: tv stand
    color: grey
    centre: [-2.217, 1.726]
    half: [0.213, 0.662, 0.497]
  target: 1
  via: 4
  route:
  - [-1.081, 1.934]
  - [-1.325, 0.725]
  - [-0.375, -1.725]
- id: vln-s31000-0290
  kind: vln
  seed: 65923683
  instruction: walk by the black tv stand, then stop at the grey plant
  start: [1.863, 0.905, 0.8167]
  obstacles:
  - category: sofa
    color: red
    centre: [-2.011, -0.852]
    half: [0.419, 0.885, 0.396]
  - category: plant
    color: grey
    centre: [-1.171, 0.945]
    yaw: 4.5085
    half: [0.247, 0.247, 0.548]
  - category: tv stand
    color: black
    centre: [-0.164, -2.189]
    yaw: 1.5708
    half: [0.241, 0.751, 0.563]
  - category: table
    color: purple
    centre: [1.665, -0.294]
    yaw: 4.5478
    half: [0.366, 0.548, 0.343]
  target: 1
  via: 2
  route:
  - [1.863, 0.905]
  - [1.175, -1.925]
  - [-1.075, 0.125]
- id: vln-s31000-0291
  kind: vln
  seed: 1854232062
  instruction: pass the purple lamp and wait next to the yellow bookshelf
  start: [0.838, -0.889, -0.6918]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.956, -1.35]
    half: [0.474, 1.001, 0.448]
  - category: bookshelf
    color: yellow
    centre: [2.249, 1.729]
    yaw: 3.1416
    half: [0.181, 0.466, 0.931]
  - category: tv stand
    color: yellow
    centre: [-1.029, 2.217]
    yaw: -1.5708
    half: [0.213, 0.664, 0.498]
  - category: lamp
    color: purple
    centre: [-0.863, -1.319]
    yaw: 4.5055
    half: [0.193, 0.193, 0.772]
  - category: plant
    color: orange
    centre: [1.221, 2.203]
    yaw: -1.5708
    half: [0.227, 0.227, 0.505]
  target: 1
  via: 3
  route:
  - [0.838, -0.889]
  - [-0.925, -0.275]
  - [1.525, 1.275]
- id: vln-s31000-0292
  kind: vln
  seed: 559645404
  instruction: go past the green sofa and stop next to the brown plant
  start: [-0.003, -1.581, 1.5054]
  obstacles:
  - category: sofa
    color: green
    centre: [1.957, -1.407]
    yaw: 3.1416
    half: [0.473, 0.999, 0.447]
  - category: plant
    color: brown
    centre: [-1.047, 1.185]
    yaw: 3.31
    half: [0.222, 0.222, 0.494]
  - category: lamp
    color: white
    centre: [-2.222, 1.937]
    half: [0.208, 0.208, 0.833]
  - category: tv stand
    color: blue
    centre: [-2.19, 0.157]
    half: [0.24, 0.746, 0.56]
  - category: armchair
    color: red
    centre: [-0.133, -0.191]
    yaw: 0.224
    half: [0.432, 0.459, 0.459]
  - category: table
    color: red
    centre: [-1.287, -1.387]
    yaw: 4.6939
    half: [0.363, 0.545, 0.341]
  target: 1
  via: 0
  route:
  - [-0.003, -1.581]
  - [0.875, -0.275]
  - [-0.425, 1.875]
- id: vln-s31000-0293
  kind: vln
  seed: 1088822694
  instruction: head past the black table and stop near the black armchair
  start: [1.497, 0.064, 2.466]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.965, 1.955]
    yaw: -1.5708
    half: [0.475, 1.002, 0.448]
  - category: lamp
    color: yellow
    centre: [1.652, 0.873]
    yaw: 4.818
    half: [0.202, 0.202, 0.809]
  - category: bookshelf
    color: brown
    centre: [-0.992, 2.265]
    yaw: -1.5708
    half: [0.165, 0.424, 0.848]
  - category: table
    color: black
    centre: [-0.122, -1.358]
    yaw: -0.0703
    half: [0.368, 0.552, 0.345]
  - category: plant
    color: brown
    centre: [2.221, -0.128]
    yaw: 3.1416
    half: [0.209, 0.209, 0.464]
  - category: armchair
    color: black
    centre: [-1.35, -1.218]
    yaw: 0.0102
    half: [0.433, 0.46, 0.46]
  target: 5
  via: 3
  route:
  - [1.497, 0.064]
  - [1.025, -1.125]
  - [-1.775, -0.175]
- id: vln-s31000-0294
  kind: vln
  seed: 1900369370
  instruction: walk by the grey table, then stop at the orange lamp
  start: [-1.594, -0.764, 2.8699]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.967, -1.938]
    yaw: 1.5708
    half: [0.492, 1.039, 0.465]
  - category: table
    color: grey
    centre: [1.648, -1.657]
    yaw: 1.5808
    half: [0.371, 0.557, 0.348]
  - category: armchair
    color: black
    centre: [-0.97, 0.677]
    yaw: -0.3449
    half: [0.382, 0.406, 0.406]
  - category: tv stand
    color: purple
    centre: [2.21, -0.2]
    yaw: 3.1416
    half: [0.22, 0.685, 0.514]
  - category: lamp
    color: orange
    centre: [2.221, 1.708]
    yaw: 3.1416
    half: [0.209, 0.209, 0.837]
  target: 4
  via: 1
  route:
  - [-1.594, -0.764]
  - [0.475, -0.975]
  - [1.875, 0.975]
- id: vln-s31000-0295
  kind: vln
  seed: 313147749
  instruction: head past the purple sofa and stop near the orange bookshelf
  start: [1.436, -1.471, -1.2641]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.002, 1.305]
    half: [0.428, 0.903, 0.404]
  - category: bookshelf
    color: orange
    centre: [0.504, 2.242]
    yaw: -1.5708
    half: [0.188, 0.483, 0.966]
  - category: table
    color: purple
    centre: [0.647, -0.082]
    yaw: 0.3752
    half: [0.395, 0.593, 0.371]
  - category: plant
    color: black
    centre: [2.183, 0.913]
    yaw: 3.1416
    half: [0.247, 0.247, 0.55]
  - category: lamp
    color: yellow
    centre: [-2.249, -0.011]
    half: [0.181, 0.181, 0.724]
  target: 1
  via: 0
  route:
  - [1.436, -1.471]
  - [-0.975, 0.175]
  - [1.575, 1.925]
- id: vln-s31000-0296
  kind: vln
  seed: 1981669436
  instruction: walk by the yellow bookshelf, then stop at the black table
  start: [-1.387, -1.438, -2.2179]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.387, 1.997]
    yaw: -1.5708
    half: [0.433, 0.914, 0.409]
  - category: table
    color: black
    centre: [1.642, 0.123]
    yaw: -0.2548
    half: [0.432, 0.648, 0.405]
  - category: bookshelf
    color: yellow
    centre: [1.432, 2.256]
    yaw: -1.5708
    half: [0.174, 0.447, 0.894]
  - category: tv stand
    color: blue
    centre: [1.505, -2.19]
    yaw: 1.5708
    half: [0.24, 0.747, 0.56]
  target: 1
  via: 2
  route:
  - [-1.387, -1.438]
  - [0.425, 1.425]
  - [1.725, 1.325]
- id: vln-s31000-0297
  kind: vln
  seed: 859467283
  instruction: head past the white lamp and stop near the blue tv stand
  start: [-0.534, 0.148, 0.9087]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.89, 1.95]
    yaw: -1.5708
    half: [0.48, 1.013, 0.453]
  - category: lamp
    color: white
    centre: [-0.113, -1.008]
    yaw: 1.953
    half: [0.204, 0.204, 0.817]
  - category: table
    color: red
    centre: [1.588, -0.694]
    yaw: 4.3208
    half: [0.397, 0.595, 0.372]
  - category: plant
    color: orange
    centre: [2.199, 1.642]
    yaw: 3.1416
    half: [0.231, 0.231, 0.512]
  - category: bookshelf
    color: green
    centre: [-2.241, 1.777]
    half: [0.189, 0.486, 0.973]
  - category: tv stand
    color: blue
    centre: [1.689, 2.214]
    yaw: -1.5708
    half: [0.216, 0.672, 0.504]
  target: 5
  via: 1
  route:
  - [-0.534, 0.148]
  - [0.225, -1.825]
  - [1.275, 1.425]
- id: vln-s31000-0298
  kind: vln
  seed: 1200449311
  instruction: go past the orange sofa and stop next to the purple table
  start: [1.713, -0.558, -1.1735]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.822, 1.952]
    yaw: -1.5708
    half: [0.478, 1.01, 0.452]
  - category: plant
    color: orange
    centre: [1.702, -2.186]
    yaw: 1.5708
    half: [0.244, 0.244, 0.543]
  - category: table
    color: purple
    centre: [-1.125, -1.146]
    yaw: 3.3487
    half: [0.431, 0.647, 0.404]
  - category: lamp
    color: purple
    centre: [-2.234, 1.202]
    half: [0.196, 0.196, 0.783]
  - category: armchair
    color: green
    centre: [-2.028, 0.394]
    half: [0.402, 0.427, 0.427]
  target: 2
  via: 0
  route:
  - [1.713, -0.558]
  - [-0.925, 1.775]
  - [0.025, -1.475]
- id: vln-s31000-0299
  kind: vln
  seed: 2105089032
  instruction: head past the yellow table and stop near the grey tv stand
  start: [0.885, 0.115, 0.3477]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.46, 1.985]
    yaw: -1.5708
    half: [0.445, 0.939, 0.42]
  - category: bookshelf
    color: white
    centre: [2.249, 1.109]
    yaw: 3.1416
    half: [0.181, 0.466, 0.931]
  - category: tv stand
    color: grey
    centre: [-2.221, -0.098]
    half: [0.209, 0.651, 0.488]
  - category: table
    color: yellow
    centre: [0.631, -1.116]
    yaw: 2.8665
    half: [0.425, 0.637, 0.398]
  - category: lamp
    color: blue
    centre: [1.11, -2.24]
    yaw: 1.5708
    half: [0.19, 0.19, 0.758]
  target: 2
  via: 3
  route:
  - [0.885, 0.115]
  - [-0.525, -0.825]
  - [-1.425, -1.125]
