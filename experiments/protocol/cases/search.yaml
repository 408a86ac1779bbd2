# The real-world test protocol's search cases (30), in the paper's 5 x 5 m space: every position an episode
# depends on is recorded here (furniture, the robot's start, targets, people, the route). Drawn once by
#   python -m scenes.protocol.generate
# (deterministic: rerunning writes this file again); run them with experiments/protocol/*.yaml.
kind: search
room: [5.0, 5.0]
cases:
- id: search-000
  kind: search
  seed: 227031335
  instruction: find the purple table and wait next to it
  start: [-1.893, 1.503, 1.8233]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.043, -1.985]
    yaw: 1.5708
    half: [0.445, 0.94, 0.421]
  - category: armchair
    color: red
    centre: [2.014, 1.389]
    yaw: 3.1416
    half: [0.416, 0.442, 0.442]
  - category: table
    color: purple
    centre: [0.679, -0.071]
    yaw: 4.4803
    half: [0.407, 0.611, 0.382]
  - category: tv stand
    color: orange
    centre: [-2.208, -0.723]
    half: [0.222, 0.691, 0.518]
  target: 2
- id: search-001
  kind: search
  seed: 1097756164
  instruction: look for the brown sofa
  start: [1.465, 1.378, -1.1691]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.158, -2.016]
    yaw: 1.5708
    half: [0.414, 0.874, 0.391]
  - category: table
    color: red
    centre: [-1.189, 1.287]
    yaw: 4.9559
    half: [0.429, 0.643, 0.402]
  - category: plant
    color: green
    centre: [-1.847, 2.191]
    yaw: -1.5708
    half: [0.239, 0.239, 0.532]
  - category: tv stand
    color: black
    centre: [2.212, -1.614]
    yaw: 3.1416
    half: [0.218, 0.677, 0.508]
  - category: bookshelf
    color: red
    centre: [-2.252, 0.75]
    half: [0.178, 0.458, 0.916]
  target: 0
- id: search-002
  kind: search
  seed: 10833273
  instruction: find the brown plant
  start: [-1.153, 1.888, 0.2096]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.853, 2.015]
    yaw: -1.5708
    half: [0.415, 0.877, 0.392]
  - category: table
    color: blue
    centre: [1.445, -0.678]
    yaw: 2.7748
    half: [0.389, 0.584, 0.365]
  - category: bookshelf
    color: black
    centre: [-2.249, 1.457]
    half: [0.181, 0.467, 0.933]
  - category: plant
    color: brown
    centre: [-1.887, -1.242]
    yaw: 1.5154
    half: [0.223, 0.223, 0.495]
  - category: tv stand
    color: white
    centre: [-1.279, -2.222]
    yaw: 1.5708
    half: [0.208, 0.649, 0.486]
  target: 3
- id: search-003
  kind: search
  seed: 1060415952
  instruction: go to the white tv stand
  start: [1.773, 1.312, 0.5102]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.002, 0.498]
    half: [0.428, 0.903, 0.404]
  - category: table
    color: orange
    centre: [-0.386, 0.403]
    yaw: 1.5527
    half: [0.397, 0.596, 0.372]
  - category: armchair
    color: yellow
    centre: [1.621, -0.824]
    yaw: -0.2462
    half: [0.438, 0.466, 0.466]
  - category: tv stand
    color: white
    centre: [0.091, -2.205]
    yaw: 1.5708
    half: [0.225, 0.7, 0.525]
  - category: lamp
    color: orange
    centre: [1.102, 2.234]
    yaw: -1.5708
    half: [0.196, 0.196, 0.784]
  target: 3
- id: search-004
  kind: search
  seed: 1456889033
  instruction: look for the grey plant
  start: [0.534, 0.275, -1.5653]
  obstacles:
  - category: sofa
    color: white
    centre: [1.957, -0.821]
    yaw: 3.1416
    half: [0.473, 0.998, 0.447]
  - category: plant
    color: grey
    centre: [-1.973, 1.739]
    yaw: 4.4579
    half: [0.206, 0.206, 0.458]
  - category: lamp
    color: red
    centre: [-1.021, 0.549]
    yaw: 5.0209
    half: [0.195, 0.195, 0.78]
  - category: tv stand
    color: black
    centre: [-1.61, -2.208]
    yaw: 1.5708
    half: [0.222, 0.692, 0.519]
  - category: armchair
    color: yellow
    centre: [0.711, -0.784]
    yaw: 3.3812
    half: [0.41, 0.435, 0.435]
  - category: table
    color: yellow
    centre: [1.519, 1.849]
    yaw: 1.6266
    half: [0.404, 0.605, 0.378]
  target: 1
- id: search-005
  kind: search
  seed: 1199307879
  instruction: there is the green tv somewhere; find it
  start: [1.129, -0.689, -2.0614]
  obstacles:
  - category: sofa
    color: red
    centre: [0.923, -2.014]
    yaw: 1.5708
    half: [0.416, 0.879, 0.393]
  - category: tv stand
    color: green
    centre: [0.077, 2.2]
    yaw: -1.5708
    half: [0.23, 0.717, 0.537]
  - category: table
    color: brown
    centre: [-1.556, -1.274]
    yaw: 1.4959
    half: [0.418, 0.627, 0.392]
  - category: plant
    color: purple
    centre: [2.152, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.468]
  - category: lamp
    color: white
    centre: [-0.369, 1.098]
    yaw: 1.2115
    half: [0.191, 0.191, 0.764]
  target: 1
- id: search-006
  kind: search
  seed: 126684431
  instruction: search for the orange bookshelf
  start: [-1.017, -1.22, 1.7186]
  obstacles:
  - category: sofa
    color: black
    centre: [0.718, -1.991]
    yaw: 1.5708
    half: [0.439, 0.927, 0.415]
  - category: armchair
    color: orange
    centre: [-2.022, -1.57]
    half: [0.408, 0.434, 0.434]
  - category: bookshelf
    color: orange
    centre: [2.253, 0.712]
    yaw: 3.1416
    half: [0.177, 0.455, 0.911]
  - category: lamp
    color: grey
    centre: [-2.212, 1.325]
    half: [0.218, 0.218, 0.872]
  target: 2
- id: search-007
  kind: search
  seed: 1260534819
  instruction: search for the green easy chair
  start: [-0.298, 1.263, 2.8708]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.02, 0.724]
    half: [0.41, 0.866, 0.387]
  - category: lamp
    color: black
    centre: [0.561, 1.132]
    yaw: 1.2225
    half: [0.219, 0.219, 0.875]
  - category: table
    color: white
    centre: [0.394, 0.115]
    yaw: 4.9182
    half: [0.423, 0.634, 0.396]
  - category: tv stand
    color: yellow
    centre: [-0.26, -2.219]
    yaw: 1.5708
    half: [0.211, 0.655, 0.491]
  - category: armchair
    color: green
    centre: [1.403, -0.914]
    yaw: 1.5839
    half: [0.425, 0.452, 0.452]
  target: 4
- id: search-008
  kind: search
  seed: 179206231
  instruction: search for the yellow sofa
  start: [0.549, -1.577, -2.5734]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.367, 1.951]
    yaw: -1.5708
    half: [0.479, 1.012, 0.453]
  - category: table
    color: black
    centre: [1.365, -0.368]
    yaw: -0.0103
    half: [0.401, 0.601, 0.375]
  - category: armchair
    color: green
    centre: [-0.655, -2.003]
    yaw: 1.5708
    half: [0.427, 0.454, 0.454]
  - category: plant
    color: yellow
    centre: [0.008, 0.355]
    yaw: 0.1277
    half: [0.243, 0.243, 0.541]
  target: 0
- id: search-009
  kind: search
  seed: 1385689302
  instruction: look for the red bookcase
  start: [0.553, -1.654, 2.4212]
  obstacles:
  - category: sofa
    color: white
    centre: [0.787, 1.961]
    yaw: -1.5708
    half: [0.469, 0.991, 0.443]
  - category: plant
    color: yellow
    centre: [-1.639, 0.423]
    yaw: -0.1154
    half: [0.24, 0.24, 0.533]
  - category: bookshelf
    color: red
    centre: [2.256, 0.011]
    yaw: 3.1416
    half: [0.174, 0.448, 0.896]
  - category: lamp
    color: purple
    centre: [-0.652, -1.895]
    yaw: 0.0734
    half: [0.209, 0.209, 0.837]
  - category: armchair
    color: yellow
    centre: [-2.041, -1.791]
    half: [0.389, 0.413, 0.413]
  target: 2
- id: search-010
  kind: search
  seed: 795541939
  instruction: search for the red potted plant
  start: [0.407, -0.268, -0.9654]
  obstacles:
  - category: sofa
    color: white
    centre: [1.994, -0.517]
    yaw: 3.1416
    half: [0.436, 0.921, 0.412]
  - category: lamp
    color: blue
    centre: [0.599, -1.4]
    yaw: 0.1069
    half: [0.199, 0.199, 0.795]
  - category: plant
    color: red
    centre: [-0.998, -2.196]
    yaw: 1.5708
    half: [0.234, 0.234, 0.519]
  - category: bookshelf
    color: black
    centre: [-2.245, 1.388]
    half: [0.185, 0.476, 0.951]
  - category: tv stand
    color: white
    centre: [-2.208, 0.034]
    half: [0.222, 0.69, 0.518]
  target: 2
- id: search-011
  kind: search
  seed: 1597387013
  instruction: find the black sofa
  start: [0.517, -1.366, -0.8153]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.012, -1.058]
    half: [0.418, 0.883, 0.395]
  - category: bookshelf
    color: green
    centre: [-0.853, 2.249]
    yaw: -1.5708
    half: [0.181, 0.465, 0.93]
  - category: armchair
    color: blue
    centre: [0.974, -0.34]
    yaw: -0.3872
    half: [0.389, 0.413, 0.413]
  - category: plant
    color: brown
    centre: [-1.399, 0.845]
    yaw: -0.2907
    half: [0.216, 0.216, 0.48]
  target: 0
- id: search-012
  kind: search
  seed: 102395895
  instruction: find the grey table
  start: [-1.853, -0.976, 2.579]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.948, 1.213]
    half: [0.482, 1.017, 0.455]
  - category: table
    color: grey
    centre: [0.301, 0.417]
    yaw: 1.6103
    half: [0.389, 0.583, 0.364]
  - category: tv stand
    color: orange
    centre: [2.187, -1.567]
    yaw: 3.1416
    half: [0.243, 0.755, 0.566]
  - category: plant
    color: blue
    centre: [-1.471, -2.187]
    yaw: 1.5708
    half: [0.243, 0.243, 0.539]
  target: 1
- id: search-013
  kind: search
  seed: 896020734
  instruction: locate the gray table and stop next to it
  start: [1.291, 1.066, 2.4105]
  obstacles:
  - category: sofa
    color: grey
    centre: [-2.009, 0.652]
    half: [0.421, 0.889, 0.398]
  - category: armchair
    color: purple
    centre: [0.27, 0.963]
    yaw: 3.2417
    half: [0.409, 0.435, 0.435]
  - category: table
    color: grey
    centre: [0.653, -1.609]
    yaw: 4.798
    half: [0.395, 0.592, 0.37]
  - category: plant
    color: orange
    centre: [-1.34, 2.203]
    yaw: -1.5708
    half: [0.227, 0.227, 0.504]
  target: 2
- id: search-014
  kind: search
  seed: 1237750741
  instruction: there is the green couch somewhere; find it
  start: [1.69, 1.036, 2.795]
  obstacles:
  - category: sofa
    color: green
    centre: [0.822, -1.936]
    yaw: 1.5708
    half: [0.494, 1.043, 0.467]
  - category: lamp
    color: white
    centre: [2.211, -0.081]
    yaw: 3.1416
    half: [0.219, 0.219, 0.877]
  - category: table
    color: orange
    centre: [0.569, 0.518]
    yaw: -0.0333
    half: [0.383, 0.574, 0.359]
  - category: tv stand
    color: purple
    centre: [-1.606, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  target: 0
- id: search-015
  kind: search
  seed: 44313614
  instruction: locate the yellow floor lamp and stop next to it
  start: [1.046, 0.43, 0.4854]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.99, 1.229]
    half: [0.44, 0.93, 0.416]
  - category: plant
    color: blue
    centre: [1.896, 2.225]
    yaw: -1.5708
    half: [0.205, 0.205, 0.455]
  - category: lamp
    color: yellow
    centre: [0.117, -1.995]
    yaw: 1.2148
    half: [0.211, 0.211, 0.844]
  - category: table
    color: orange
    centre: [-1.269, -1.125]
    yaw: 3.3983
    half: [0.373, 0.559, 0.35]
  - category: tv stand
    color: orange
    centre: [-1.458, -2.211]
    yaw: 1.5708
    half: [0.219, 0.683, 0.512]
  - category: bookshelf
    color: blue
    centre: [1.177, -2.252]
    yaw: 1.5708
    half: [0.178, 0.458, 0.917]
  target: 2
- id: search-016
  kind: search
  seed: 348437232
  instruction: look for the green floor lamp
  start: [-1.076, -0.179, 1.9961]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.317, -1.952]
    yaw: 1.5708
    half: [0.478, 1.009, 0.451]
  - category: armchair
    color: blue
    centre: [-2.033, 0.717]
    half: [0.397, 0.421, 0.421]
  - category: bookshelf
    color: yellow
    centre: [0.637, -2.267]
    yaw: 1.5708
    half: [0.163, 0.42, 0.839]
  - category: table
    color: yellow
    centre: [0.401, 0.611]
    yaw: 2.8752
    half: [0.402, 0.603, 0.377]
  - category: lamp
    color: green
    centre: [1.096, -0.644]
    yaw: -0.1029
    half: [0.202, 0.202, 0.807]
  - category: tv stand
    color: grey
    centre: [2.198, 0.413]
    yaw: 3.1416
    half: [0.232, 0.723, 0.542]
  target: 4
- id: search-017
  kind: search
  seed: 1540787656
  instruction: find the red sofa and wait next to it
  start: [-1.328, -0.657, -2.3954]
  obstacles:
  - category: sofa
    color: red
    centre: [0.561, 2.017]
    yaw: -1.5708
    half: [0.413, 0.871, 0.39]
  - category: bookshelf
    color: orange
    centre: [1.537, -2.252]
    yaw: 1.5708
    half: [0.178, 0.458, 0.916]
  - category: tv stand
    color: black
    centre: [-2.183, 0.584]
    half: [0.247, 0.769, 0.576]
  - category: armchair
    color: red
    centre: [0.87, -1.577]
    yaw: 0.1823
    half: [0.366, 0.389, 0.389]
  target: 0
- id: search-018
  kind: search
  seed: 895126725
  instruction: find the violet television and wait next to it
  start: [0.907, 1.368, 1.8431]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.967, 0.095]
    yaw: 3.1416
    half: [0.463, 0.978, 0.438]
  - category: lamp
    color: grey
    centre: [-0.454, 2.25]
    yaw: -1.5708
    half: [0.18, 0.18, 0.72]
  - category: tv stand
    color: purple
    centre: [-2.199, -1.094]
    half: [0.231, 0.718, 0.539]
  - category: plant
    color: red
    centre: [1.695, 2.187]
    yaw: -1.5708
    half: [0.243, 0.243, 0.541]
  - category: armchair
    color: black
    centre: [-0.27, 0.944]
    yaw: 4.7933
    half: [0.43, 0.457, 0.457]
  target: 2
- id: search-019
  kind: search
  seed: 1095243654
  instruction: find the green easy chair
  start: [-0.424, 1.075, 1.8612]
  obstacles:
  - category: sofa
    color: red
    centre: [0.15, -1.954]
    yaw: 1.5708
    half: [0.476, 1.005, 0.45]
  - category: armchair
    color: green
    centre: [2.014, 1.149]
    yaw: 3.1416
    half: [0.416, 0.442, 0.442]
  - category: tv stand
    color: yellow
    centre: [1.562, 2.199]
    yaw: -1.5708
    half: [0.231, 0.72, 0.54]
  - category: bookshelf
    color: blue
    centre: [-0.788, 2.259]
    yaw: -1.5708
    half: [0.171, 0.44, 0.88]
  target: 1
- id: search-020
  kind: search
  seed: 2064508405
  instruction: find the blue sofa and wait next to it
  start: [1.316, 1.516, -0.6571]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.436, -1.966]
    yaw: 1.5708
    half: [0.464, 0.979, 0.438]
  - category: armchair
    color: red
    centre: [-0.451, 1.406]
    yaw: 4.5954
    half: [0.396, 0.421, 0.421]
  - category: lamp
    color: red
    centre: [-2.233, 0.984]
    half: [0.197, 0.197, 0.786]
  - category: tv stand
    color: green
    centre: [-2.2, -1.533]
    half: [0.23, 0.715, 0.536]
  - category: bookshelf
    color: orange
    centre: [-2.244, 1.932]
    half: [0.186, 0.479, 0.958]
  target: 0
- id: search-021
  kind: search
  seed: 1742309220
  instruction: find the orange floor lamp and wait next to it
  start: [0.635, 1.008, 1.2203]
  obstacles:
  - category: sofa
    color: orange
    centre: [2.003, -0.627]
    yaw: 3.1416
    half: [0.427, 0.902, 0.403]
  - category: table
    color: yellow
    centre: [-0.57, 0.506]
    yaw: -0.3554
    half: [0.432, 0.647, 0.405]
  - category: plant
    color: yellow
    centre: [-2.205, 1.075]
    half: [0.225, 0.225, 0.499]
  - category: lamp
    color: orange
    centre: [-1.83, -0.82]
    yaw: 4.9194
    half: [0.198, 0.198, 0.793]
  - category: bookshelf
    color: yellow
    centre: [1.488, -2.242]
    yaw: 1.5708
    half: [0.188, 0.483, 0.966]
  target: 3
- id: search-022
  kind: search
  seed: 21578358
  instruction: look for the yellow floor lamp
  start: [0.924, 0.92, 3.1219]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.009, -1.478]
    yaw: 3.1416
    half: [0.421, 0.888, 0.397]
  - category: armchair
    color: black
    centre: [-2.04, 0.629]
    half: [0.39, 0.414, 0.414]
  - category: tv stand
    color: green
    centre: [-1.292, 2.19]
    yaw: -1.5708
    half: [0.24, 0.748, 0.561]
  - category: plant
    color: white
    centre: [2.143, 2.194]
    yaw: -1.5708
    half: [0.236, 0.236, 0.524]
  - category: lamp
    color: yellow
    centre: [-0.626, -1.479]
    yaw: 4.8803
    half: [0.211, 0.211, 0.843]
  target: 4
- id: search-023
  kind: search
  seed: 1360052169
  instruction: locate the violet table and stop next to it
  start: [0.536, -0.836, -2.5791]
  obstacles:
  - category: sofa
    color: red
    centre: [1.991, -1.357]
    yaw: 3.1416
    half: [0.439, 0.928, 0.415]
  - category: armchair
    color: black
    centre: [0.226, 1.065]
    yaw: -0.1507
    half: [0.368, 0.391, 0.391]
  - category: plant
    color: brown
    centre: [-1.356, -1.365]
    yaw: 0.3978
    half: [0.229, 0.229, 0.508]
  - category: table
    color: purple
    centre: [-1.677, 0.313]
    yaw: 4.5406
    half: [0.362, 0.543, 0.339]
  - category: tv stand
    color: red
    centre: [-1.475, -2.186]
    yaw: 1.5708
    half: [0.244, 0.758, 0.569]
  - category: bookshelf
    color: purple
    centre: [-0.332, 2.261]
    yaw: -1.5708
    half: [0.169, 0.434, 0.867]
  target: 3
- id: search-024
  kind: search
  seed: 309340943
  instruction: search for the blue couch
  start: [-1.123, 0.281, 2.228]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.987, -1.219]
    yaw: 3.1416
    half: [0.443, 0.936, 0.419]
  - category: lamp
    color: green
    centre: [-1.881, 1.5]
    yaw: 3.3016
    half: [0.185, 0.185, 0.74]
  - category: tv stand
    color: yellow
    centre: [-2.205, -0.816]
    half: [0.225, 0.701, 0.525]
  - category: bookshelf
    color: grey
    centre: [-0.362, -2.259]
    yaw: 1.5708
    half: [0.171, 0.44, 0.881]
  target: 0
- id: search-025
  kind: search
  seed: 261002353
  instruction: there is the green shelf somewhere; find it
  start: [-0.661, 0.871, 2.1494]
  obstacles:
  - category: sofa
    color: white
    centre: [0.018, 2.004]
    yaw: -1.5708
    half: [0.426, 0.899, 0.402]
  - category: bookshelf
    color: green
    centre: [2.264, 1.059]
    yaw: 3.1416
    half: [0.166, 0.426, 0.852]
  - category: table
    color: grey
    centre: [-1.175, -0.639]
    yaw: 4.4475
    half: [0.422, 0.633, 0.395]
  - category: lamp
    color: black
    centre: [0.553, -2.051]
    yaw: -0.1507
    half: [0.186, 0.186, 0.744]
  target: 1
- id: search-026
  kind: search
  seed: 1262710412
  instruction: look for the red table
  start: [1.701, 0.812, 0.7939]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.618, 1.959]
    yaw: -1.5708
    half: [0.471, 0.994, 0.445]
  - category: table
    color: red
    centre: [-1.25, -1.277]
    yaw: 4.9893
    half: [0.424, 0.636, 0.398]
  - category: armchair
    color: brown
    centre: [-1.504, 2.002]
    yaw: -1.5708
    half: [0.428, 0.455, 0.455]
  - category: lamp
    color: purple
    centre: [-0.85, -1.956]
    yaw: 1.8921
    half: [0.22, 0.22, 0.879]
  - category: tv stand
    color: yellow
    centre: [2.198, -1.231]
    yaw: 3.1416
    half: [0.232, 0.723, 0.542]
  - category: plant
    color: purple
    centre: [-2.219, 1.194]
    half: [0.211, 0.211, 0.469]
  target: 1
- id: search-027
  kind: search
  seed: 2065351870
  instruction: look for the blue easy chair
  start: [0.835, 1.787, 2.5061]
  obstacles:
  - category: sofa
    color: white
    centre: [1.166, -1.985]
    yaw: 1.5708
    half: [0.445, 0.939, 0.42]
  - category: tv stand
    color: yellow
    centre: [-2.213, -0.39]
    half: [0.217, 0.674, 0.505]
  - category: plant
    color: green
    centre: [0.076, -0.9]
    yaw: -0.0357
    half: [0.235, 0.235, 0.522]
  - category: armchair
    color: blue
    centre: [-1.609, -2.033]
    yaw: 1.5708
    half: [0.397, 0.421, 0.421]
  - category: bookshelf
    color: black
    centre: [2.249, -0.262]
    yaw: 3.1416
    half: [0.181, 0.466, 0.932]
  target: 3
- id: search-028
  kind: search
  seed: 816910684
  instruction: look for the blue table
  start: [-0.872, -0.152, -1.9396]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.025, -0.175]
    half: [0.405, 0.856, 0.383]
  - category: table
    color: blue
    centre: [1.263, 1.202]
    yaw: 0.2945
    half: [0.364, 0.546, 0.341]
  - category: armchair
    color: brown
    centre: [-0.154, 0.893]
    yaw: 1.211
    half: [0.394, 0.419, 0.419]
  - category: tv stand
    color: white
    centre: [2.216, 0.356]
    yaw: 3.1416
    half: [0.214, 0.667, 0.5]
  - category: lamp
    color: red
    centre: [-1.267, 0.581]
    yaw: 4.8101
    half: [0.208, 0.208, 0.831]
  target: 1
- id: search-029
  kind: search
  seed: 266283318
  instruction: search for the white armchair
  start: [1.269, 0.624, 1.0138]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.442, -2.016]
    yaw: 1.5708
    half: [0.414, 0.873, 0.391]
  - category: armchair
    color: white
    centre: [2.015, -1.906]
    yaw: 3.1416
    half: [0.415, 0.441, 0.441]
  - category: plant
    color: yellow
    centre: [0.271, 1.059]
    yaw: 3.3125
    half: [0.232, 0.232, 0.516]
  - category: tv stand
    color: yellow
    centre: [2.218, 0.971]
    yaw: 3.1416
    half: [0.212, 0.66, 0.495]
  - category: lamp
    color: orange
    centre: [-0.033, 2.233]
    yaw: -1.5708
    half: [0.197, 0.197, 0.788]
  target: 1
