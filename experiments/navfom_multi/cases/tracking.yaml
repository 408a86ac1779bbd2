# Training cases of kind tracking (200), drawn like the test cases but from seed 31000: the
# same 5 x 5 m room, furniture rules and task samplers, none of the 110 test cases. Drawn by
#   python -m scenes.protocol.generate --seed 31000 --count 200 --kind tracking --out DIR
kind: tracking
room: [5.0, 5.0]
cases:
- id: tracking-s31000-0000
  kind: tracking
  seed: 204573394
  instruction: track the person wearing a black top
  start: [-0.529, 1.891, -1.5129]
  obstacles:
  - category: sofa
    color: green
    centre: [1.96, 0.151]
    yaw: 3.1416
    half: [0.47, 0.992, 0.444]
  - category: tv stand
    color: blue
    centre: [-2.21, -1.165]
    half: [0.22, 0.685, 0.514]
  - category: plant
    color: purple
    centre: [-0.085, -1.43]
    yaw: 0.1639
    half: [0.206, 0.206, 0.458]
  - category: bookshelf
    color: yellow
    centre: [-2.254, 1.079]
    half: [0.176, 0.452, 0.905]
  - category: lamp
    color: orange
    centre: [0.674, 1.023]
    yaw: 5.1085
    half: [0.183, 0.183, 0.733]
  person:
    start: [-0.396, -0.097]
    heading: -1.5041
    shirt: black
    speed: 0.468
  distractors:
  - start: [0.738, -1.934]
    heading: 0.9855
    shirt: red
  walk_points:
  - [-0.228, 0.441]
  - [-1.284, -1.605]
  - [1.018, -1.882]
  - [1.48, 1.721]
- id: tracking-s31000-0001
  kind: tracking
  seed: 50786578
  instruction: stay behind the person in the purple shirt and follow them
  start: [1.833, -1.911, 2.207]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.815, 1.945]
    yaw: -1.5708
    half: [0.485, 1.023, 0.458]
  - category: armchair
    color: black
    centre: [-0.796, -0.948]
    yaw: 5.036
    half: [0.436, 0.464, 0.464]
  - category: tv stand
    color: yellow
    centre: [-2.209, 1.631]
    half: [0.221, 0.686, 0.515]
  - category: bookshelf
    color: black
    centre: [-0.066, -2.256]
    yaw: 1.5708
    half: [0.174, 0.449, 0.897]
  - category: lamp
    color: white
    centre: [-1.647, 0.46]
    yaw: 4.7031
    half: [0.217, 0.217, 0.868]
  person:
    start: [0.93, -0.521]
    heading: 2.1472
    shirt: purple
    speed: 0.492
  distractors:
  - start: [1.921, 1.588]
    heading: 1.9625
    shirt: black
    speed: 0.486
  - start: [-0.283, 0.937]
    heading: 2.8995
    shirt: green
    speed: 0.418
  walk_points:
  - [1.835, -0.541]
  - [-0.841, 0.126]
  - [1.81, 1.886]
- id: tracking-s31000-0002
  kind: tracking
  seed: 245485838
  instruction: stay behind the person in the brown shirt and follow them
  start: [1.265, 1.199, -3.0469]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.984, 1.998]
    yaw: -1.5708
    half: [0.432, 0.913, 0.408]
  - category: bookshelf
    color: purple
    centre: [0.683, -2.263]
    yaw: 1.5708
    half: [0.167, 0.43, 0.86]
  - category: plant
    color: grey
    centre: [-2.215, 0.528]
    half: [0.215, 0.215, 0.477]
  - category: armchair
    color: grey
    centre: [-0.538, -0.618]
    yaw: 1.1832
    half: [0.439, 0.467, 0.467]
  - category: table
    color: black
    centre: [0.609, -0.206]
    yaw: 2.9835
    half: [0.391, 0.586, 0.367]
  - category: tv stand
    color: purple
    centre: [2.222, 0.872]
    yaw: 3.1416
    half: [0.208, 0.646, 0.484]
  person:
    start: [-0.878, 0.756]
    heading: -2.9376
    shirt: brown
    speed: 0.492
  distractors:
  - start: [-1.786, -1.157]
    heading: 1.2971
    shirt: red
    speed: 0.499
  walk_points:
  - [1.185, 0.939]
  - [-1.451, 0.132]
  - [-0.772, -1.859]
- id: tracking-s31000-0003
  kind: tracking
  seed: 1900356175
  instruction: follow the person wearing the red shirt
  start: [-1.341, 1.643, -1.4098]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.006, -0.504]
    half: [0.424, 0.895, 0.401]
  - category: lamp
    color: brown
    centre: [-2.241, -2.038]
    half: [0.189, 0.189, 0.755]
  - category: plant
    color: grey
    centre: [-0.011, -0.972]
    yaw: 4.6173
    half: [0.21, 0.21, 0.467]
  - category: table
    color: blue
    centre: [0.732, 0.365]
    yaw: 3.5399
    half: [0.431, 0.646, 0.404]
  person:
    start: [-0.835, -0.009]
    heading: -1.2737
    shirt: red
    speed: 0.456
  distractors:
  - start: [1.94, -1.146]
    heading: 1.773
    shirt: blue
    speed: 0.488
  walk_points:
  - [-1.721, 1.327]
  - [1.487, -1.482]
  - [-0.763, -1.851]
  - [1.795, 1.459]
- id: tracking-s31000-0004
  kind: tracking
  seed: 1968676130
  instruction: follow the person in the green shirt
  start: [-1.17, -0.527, 0.5208]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.002, 1.955]
    yaw: -1.5708
    half: [0.475, 1.003, 0.449]
  - category: armchair
    color: blue
    centre: [-1.597, -2.06]
    yaw: 1.5708
    half: [0.37, 0.393, 0.393]
  - category: lamp
    color: brown
    centre: [0.9, 2.25]
    yaw: -1.5708
    half: [0.18, 0.18, 0.722]
  - category: tv stand
    color: white
    centre: [2.198, -0.272]
    yaw: 3.1416
    half: [0.232, 0.723, 0.542]
  person:
    start: [0.407, 0.286]
    heading: 0.476
    shirt: green
    speed: 0.5
  distractors:
  - start: [1.738, 1.739]
    heading: 2.2079
    shirt: red
    speed: 0.412
  - start: [1.166, -1.896]
    heading: 1.1518
    shirt: yellow
    speed: 0.435
  walk_points:
  - [-0.093, -0.08]
  - [1.556, -1.664]
  - [1.844, 1.635]
- id: tracking-s31000-0005
  kind: tracking
  seed: 1575484395
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [1.872, -1.245, -3.2164]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.083, 1.941]
    yaw: -1.5708
    half: [0.489, 1.033, 0.462]
  - category: lamp
    color: brown
    centre: [-2.224, 0.804]
    half: [0.206, 0.206, 0.824]
  - category: table
    color: blue
    centre: [-0.162, 0.343]
    yaw: 0.3101
    half: [0.384, 0.576, 0.36]
  - category: tv stand
    color: yellow
    centre: [2.215, 1.185]
    yaw: 3.1416
    half: [0.215, 0.669, 0.501]
  person:
    start: [0.205, -1.298]
    heading: -3.11
    shirt: yellow
    speed: 0.471
  distractors:
  - start: [-1.653, -0.688]
    heading: -2.5626
    shirt: green
    speed: 0.41
  - start: [-1.784, 1.717]
    heading: -2.3885
    shirt: orange
    speed: 0.485
  walk_points:
  - [-1.659, -0.019]
  - [1.518, -1.839]
  - [1.442, 0.643]
- id: tracking-s31000-0006
  kind: tracking
  seed: 1365778440
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [0.459, 1.651, -1.9777]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.418, -2.009]
    yaw: 1.5708
    half: [0.421, 0.889, 0.398]
  - category: armchair
    color: black
    centre: [1.724, 0.068]
    yaw: 1.3989
    half: [0.396, 0.42, 0.42]
  - category: plant
    color: white
    centre: [-2.223, 1.603]
    half: [0.207, 0.207, 0.46]
  - category: lamp
    color: purple
    centre: [-0.333, 2.073]
    yaw: 4.6949
    half: [0.195, 0.195, 0.779]
  person:
    start: [-0.24, -0.106]
    heading: -1.9495
    shirt: yellow
    speed: 0.41
  distractors:
  - start: [-1.844, -0.516]
    heading: 3.0061
    shirt: grey
    speed: 0.415
  - start: [1.768, -1.294]
    heading: 0.8935
    shirt: brown
    speed: 0.461
  walk_points:
  - [-0.948, 0.965]
  - [-1.151, -1.234]
  - [1.434, 1.428]
- id: tracking-s31000-0007
  kind: tracking
  seed: 996279387
  instruction: go after the person in the black shirt and keep them in sight
  start: [1.29, 1.733, -2.0479]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.19, -1.986]
    yaw: 1.5708
    half: [0.444, 0.938, 0.42]
  - category: bookshelf
    color: red
    centre: [-2.245, 0.943]
    half: [0.185, 0.475, 0.949]
  - category: table
    color: white
    centre: [-1.202, 0.676]
    yaw: 3.1429
    half: [0.434, 0.651, 0.407]
  - category: plant
    color: grey
    centre: [-2.109, 2.204]
    yaw: -1.5708
    half: [0.226, 0.226, 0.503]
  - category: armchair
    color: yellow
    centre: [1.589, -0.465]
    yaw: 4.5835
    half: [0.363, 0.386, 0.386]
  person:
    start: [0.553, -0.136]
    heading: -1.9463
    shirt: black
    speed: 0.493
  distractors:
  - start: [-1.122, -0.813]
    heading: 1.7835
    shirt: blue
    speed: 0.434
  walk_points:
  - [-0.098, -0.612]
  - [1.459, 1.794]
  - [1.789, -1.679]
- id: tracking-s31000-0008
  kind: tracking
  seed: 221153274
  instruction: go after the person in the grey shirt and keep them in sight
  start: [-0.667, -1.619, 1.4209]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.941, -1.105]
    half: [0.489, 1.032, 0.462]
  - category: lamp
    color: purple
    centre: [1.228, 0.366]
    yaw: 4.938
    half: [0.211, 0.211, 0.843]
  - category: tv stand
    color: white
    centre: [1.675, 2.227]
    yaw: -1.5708
    half: [0.203, 0.633, 0.475]
  - category: plant
    color: red
    centre: [0.077, 0.638]
    yaw: 4.3514
    half: [0.241, 0.241, 0.535]
  person:
    start: [-0.712, 0.199]
    heading: 1.5956
    shirt: grey
    speed: 0.446
  distractors:
  - start: [0.961, -1.135]
    heading: 1.9103
    shirt: orange
    speed: 0.492
  walk_points:
  - [1.845, -1.631]
  - [-1.647, 1.895]
  - [1.717, 1.427]
- id: tracking-s31000-0009
  kind: tracking
  seed: 907539366
  instruction: go after the person in the grey shirt and keep them in sight
  start: [-1.514, -1.569, 1.0998]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.019, 2.022]
    yaw: -1.5708
    half: [0.408, 0.862, 0.386]
  - category: tv stand
    color: orange
    centre: [-2.208, -0.32]
    half: [0.222, 0.69, 0.517]
  - category: plant
    color: red
    centre: [-2.186, 1.318]
    half: [0.244, 0.244, 0.543]
  - category: lamp
    color: green
    centre: [1.532, -0.878]
    yaw: 5.0485
    half: [0.216, 0.216, 0.865]
  - category: table
    color: white
    centre: [1.584, 0.213]
    yaw: 5.0492
    half: [0.38, 0.57, 0.356]
  - category: bookshelf
    color: yellow
    centre: [0.084, -2.267]
    yaw: 1.5708
    half: [0.163, 0.419, 0.838]
  person:
    start: [-1.014, 0.129]
    heading: 1.2847
    shirt: grey
    speed: 0.472
  distractors:
  - start: [0.521, -1.018]
    heading: -3.0647
    shirt: green
    speed: 0.446
  - start: [1.945, 1.768]
    heading: 2.9082
    shirt: red
    speed: 0.419
  walk_points:
  - [-0.255, 0.886]
  - [1.801, 1.793]
  - [0.588, -1.451]
- id: tracking-s31000-0010
  kind: tracking
  seed: 1256182854
  instruction: follow the person in the blue shirt
  start: [-1.208, 1.416, -1.0793]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.998, 0.821]
    yaw: 3.1416
    half: [0.432, 0.912, 0.408]
  - category: armchair
    color: green
    centre: [0.038, -1.376]
    yaw: 3.2187
    half: [0.398, 0.423, 0.423]
  - category: tv stand
    color: red
    centre: [-1.408, -2.225]
    yaw: 1.5708
    half: [0.205, 0.638, 0.478]
  - category: lamp
    color: orange
    centre: [-2.233, -0.307]
    half: [0.197, 0.197, 0.787]
  - category: table
    color: green
    centre: [0.604, 1.366]
    yaw: 4.816
    half: [0.372, 0.558, 0.348]
  - category: bookshelf
    color: brown
    centre: [0.605, 2.248]
    yaw: -1.5708
    half: [0.182, 0.467, 0.934]
  person:
    start: [-0.234, 0.062]
    heading: -0.9469
    shirt: blue
    speed: 0.402
  distractors:
  - start: [1.908, -0.911]
    heading: 1.9671
    shirt: red
    speed: 0.434
  - start: [-1.095, -1.264]
    heading: -0.7181
    shirt: purple
    speed: 0.464
  walk_points:
  - [-0.307, 0.111]
  - [1.719, -0.676]
  - [-1.701, 1.747]
- id: tracking-s31000-0011
  kind: tracking
  seed: 1344450189
  instruction: track the person wearing a yellow top
  start: [-1.51, 0.795, 0.2252]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.526, -1.978]
    yaw: 1.5708
    half: [0.452, 0.954, 0.427]
  - category: armchair
    color: black
    centre: [0.472, 0.353]
    yaw: 0.3377
    half: [0.376, 0.399, 0.399]
  - category: lamp
    color: blue
    centre: [-2.225, 1.98]
    half: [0.205, 0.205, 0.818]
  - category: plant
    color: black
    centre: [0.887, -2.184]
    yaw: 1.5708
    half: [0.246, 0.246, 0.547]
  person:
    start: [0.272, 1.283]
    heading: 0.2675
    shirt: yellow
  distractors:
  - start: [1.799, -1.229]
    heading: 2.1448
    shirt: brown
    speed: 0.401
  walk_points:
  - [-1.164, 0.733]
  - [1.832, 1.849]
  - [1.635, -0.512]
- id: tracking-s31000-0012
  kind: tracking
  seed: 779040347
  instruction: track the person wearing a orange top
  start: [-0.394, -1.875, 1.3226]
  obstacles:
  - category: sofa
    color: blue
    centre: [2.01, 0.527]
    yaw: 3.1416
    half: [0.42, 0.886, 0.396]
  - category: armchair
    color: brown
    centre: [-1.1, 1.011]
    yaw: 4.8922
    half: [0.425, 0.451, 0.451]
  - category: plant
    color: yellow
    centre: [0.175, 2.221]
    yaw: -1.5708
    half: [0.209, 0.209, 0.464]
  - category: lamp
    color: white
    centre: [0.316, -2.234]
    yaw: 1.5708
    half: [0.196, 0.196, 0.783]
  - category: tv stand
    color: grey
    centre: [-1.453, 2.205]
    yaw: -1.5708
    half: [0.225, 0.7, 0.525]
  person:
    start: [-0.204, 0.012]
    heading: 1.4707
    shirt: orange
    speed: 0.426
  distractors:
  - start: [-1.945, -1.528]
    heading: 3.0801
    shirt: green
    speed: 0.452
  - start: [1.725, -1.867]
    heading: -1.3969
    shirt: red
    speed: 0.425
  walk_points:
  - [0.251, 0.153]
  - [-1.648, -0.937]
  - [1.875, -1.288]
- id: tracking-s31000-0013
  kind: tracking
  seed: 400279378
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [-0.633, -1.903, 1.5812]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.986, -1.109]
    half: [0.444, 0.937, 0.419]
  - category: tv stand
    color: green
    centre: [2.194, -1.258]
    yaw: 3.1416
    half: [0.236, 0.736, 0.552]
  - category: plant
    color: green
    centre: [2.221, 1.504]
    yaw: 3.1416
    half: [0.209, 0.209, 0.465]
  - category: bookshelf
    color: green
    centre: [0.784, 2.251]
    yaw: -1.5708
    half: [0.179, 0.461, 0.921]
  - category: lamp
    color: green
    centre: [1.014, -1.439]
    yaw: 3.2466
    half: [0.194, 0.194, 0.774]
  - category: table
    color: purple
    centre: [1.169, 0.727]
    yaw: 4.4801
    half: [0.417, 0.626, 0.391]
  person:
    start: [-0.657, -0.135]
    heading: 1.5843
    shirt: yellow
    speed: 0.403
  distractors:
  - start: [-0.751, 1.712]
    heading: -2.7011
    shirt: grey
    speed: 0.436
  walk_points:
  - [-0.823, -0.216]
  - [-1.769, 1.838]
  - [1.406, -0.395]
- id: tracking-s31000-0014
  kind: tracking
  seed: 2127307987
  instruction: follow the person wearing the orange shirt
  start: [-1.653, 1.023, -0.5556]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.682, -1.995]
    yaw: 1.5708
    half: [0.435, 0.918, 0.411]
  - category: lamp
    color: purple
    centre: [2.214, -2.126]
    yaw: 3.1416
    half: [0.216, 0.216, 0.863]
  - category: armchair
    color: red
    centre: [0.88, 1.063]
    yaw: 1.2312
    half: [0.417, 0.443, 0.443]
  - category: plant
    color: purple
    centre: [0.618, -0.985]
    yaw: 3.5201
    half: [0.233, 0.233, 0.518]
  - category: bookshelf
    color: red
    centre: [-0.381, 2.248]
    yaw: -1.5708
    half: [0.182, 0.468, 0.936]
  person:
    start: [-0.082, 0.436]
    heading: -0.3577
    shirt: orange
    speed: 0.457
  distractors:
  - start: [1.899, 0.028]
    heading: -0.6395
    shirt: purple
    speed: 0.437
  - start: [0.82, -1.899]
    heading: -1.8766
    shirt: grey
    speed: 0.471
  walk_points:
  - [-0.814, -0.752]
  - [-1.507, 1.361]
  - [1.638, -0.611]
- id: tracking-s31000-0015
  kind: tracking
  seed: 984284643
  instruction: follow the person wearing the grey shirt
  start: [-1.793, 0.935, -0.187]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.293, 1.941]
    yaw: -1.5708
    half: [0.489, 1.031, 0.461]
  - category: lamp
    color: red
    centre: [0.283, -1.686]
    yaw: 5.0031
    half: [0.187, 0.187, 0.747]
  - category: bookshelf
    color: red
    centre: [2.272, 0.034]
    yaw: 3.1416
    half: [0.158, 0.405, 0.811]
  - category: plant
    color: brown
    centre: [-1.003, -0.902]
    yaw: -0.0788
    half: [0.204, 0.204, 0.452]
  - category: armchair
    color: yellow
    centre: [2.03, 1.543]
    yaw: 3.1416
    half: [0.4, 0.425, 0.425]
  person:
    start: [-0.041, 0.243]
    heading: -0.3758
    shirt: grey
    speed: 0.414
  distractors:
  - start: [-0.454, -1.703]
    heading: -0.3602
    shirt: black
    speed: 0.419
  - start: [1.539, -0.163]
    heading: -1.4151
    shirt: green
    speed: 0.455
  walk_points:
  - [0.827, 0.756]
  - [-1.418, 0.251]
  - [-0.478, -1.848]
- id: tracking-s31000-0016
  kind: tracking
  seed: 504437142
  instruction: go after the person in the white shirt and keep them in sight
  start: [-1.286, -1.666, 0.3558]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.102, 1.966]
    yaw: -1.5708
    half: [0.464, 0.979, 0.438]
  - category: plant
    color: black
    centre: [2.225, -0.489]
    yaw: 3.1416
    half: [0.205, 0.205, 0.455]
  - category: armchair
    color: white
    centre: [-0.692, -0.321]
    yaw: 0.1107
    half: [0.394, 0.419, 0.419]
  - category: bookshelf
    color: red
    centre: [0.734, 2.246]
    yaw: -1.5708
    half: [0.184, 0.472, 0.944]
  person:
    start: [0.604, -0.924]
    heading: 0.3743
    shirt: white
    speed: 0.472
  distractors:
  - start: [0.643, 1.327]
    heading: 2.895
    shirt: orange
    speed: 0.418
  walk_points:
  - [-0.813, 0.739]
  - [-0.811, -1.426]
  - [1.286, -1.688]
- id: tracking-s31000-0017
  kind: tracking
  seed: 845491457
  instruction: follow the person wearing the black shirt
  start: [-1.815, 0.524, -0.2535]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-2.002, -1.05]
    half: [0.428, 0.904, 0.404]
  - category: plant
    color: grey
    centre: [1.384, 1.148]
    yaw: 1.754
    half: [0.211, 0.211, 0.469]
  - category: bookshelf
    color: white
    centre: [2.246, 0.44]
    yaw: 3.1416
    half: [0.184, 0.473, 0.947]
  - category: armchair
    color: green
    centre: [2.063, 1.855]
    yaw: 3.1416
    half: [0.367, 0.39, 0.39]
  - category: lamp
    color: purple
    centre: [1.312, -2.235]
    yaw: 1.5708
    half: [0.195, 0.195, 0.781]
  person:
    start: [-0.152, -0.041]
    heading: -0.3272
    shirt: black
    speed: 0.422
  distractors:
  - start: [1.027, -1.044]
    heading: 2.7651
    shirt: blue
    speed: 0.458
  walk_points:
  - [-0.602, -0.471]
  - [1.606, -0.849]
  - [0.53, 1.305]
  - [-1.675, 1.749]
- id: tracking-s31000-0018
  kind: tracking
  seed: 1070430184
  instruction: stay behind the person in the brown shirt and follow them
  start: [1.092, -1.88, 2.855]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.512, 2.022]
    yaw: -1.5708
    half: [0.408, 0.861, 0.385]
  - category: lamp
    color: red
    centre: [-0.818, 0.293]
    yaw: 4.9866
    half: [0.183, 0.183, 0.73]
  - category: armchair
    color: black
    centre: [0.307, -0.109]
    yaw: 1.5875
    half: [0.394, 0.419, 0.419]
  - category: table
    color: yellow
    centre: [1.673, -0.12]
    yaw: 0.3669
    half: [0.424, 0.636, 0.398]
  person:
    start: [-0.439, -1.355]
    heading: 2.8113
    shirt: brown
    speed: 0.472
  distractors:
  - start: [-1.715, 0.673]
    heading: 0.0005
    shirt: grey
    speed: 0.485
  - start: [1.067, 1.654]
    heading: -2.1918
    shirt: red
    speed: 0.417
  walk_points:
  - [-1.087, -1.113]
  - [1.371, -1.824]
  - [-1.851, 1.274]
- id: tracking-s31000-0019
  kind: tracking
  seed: 613888215
  instruction: keep following the person in brown
  start: [1.446, 1.786, -2.7748]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.019, -0.497]
    yaw: 3.1416
    half: [0.411, 0.867, 0.388]
  - category: lamp
    color: blue
    centre: [0.397, -2.048]
    yaw: 1.4509
    half: [0.216, 0.216, 0.866]
  - category: plant
    color: brown
    centre: [-0.822, -0.495]
    yaw: 4.5556
    half: [0.214, 0.214, 0.475]
  - category: bookshelf
    color: blue
    centre: [-1.92, 2.266]
    yaw: -1.5708
    half: [0.164, 0.421, 0.841]
  person:
    start: [-0.485, 0.739]
    heading: -2.6448
    shirt: brown
    speed: 0.439
  distractors:
  - start: [1.068, -0.055]
    heading: 2.9124
    shirt: grey
    speed: 0.467
  - start: [-0.535, -1.243]
    heading: 1.9858
    shirt: white
    speed: 0.425
  walk_points:
  - [-1.035, 1.363]
  - [0.715, -0.839]
  - [1.261, 1.792]
  - [-1.447, -1.895]
- id: tracking-s31000-0020
  kind: tracking
  seed: 1284486507
  instruction: keep following the person in yellow
  start: [-0.614, 1.658, -0.7498]
  obstacles:
  - category: sofa
    color: black
    centre: [0.233, -2.01]
    yaw: 1.5708
    half: [0.42, 0.886, 0.396]
  - category: tv stand
    color: purple
    centre: [-2.209, -0.517]
    half: [0.221, 0.689, 0.517]
  - category: table
    color: yellow
    centre: [-0.765, -0.649]
    yaw: 1.4449
    half: [0.378, 0.568, 0.355]
  - category: lamp
    color: brown
    centre: [0.918, 1.858]
    yaw: -0.1059
    half: [0.199, 0.199, 0.798]
  - category: bookshelf
    color: green
    centre: [-1.842, 2.264]
    yaw: -1.5708
    half: [0.166, 0.426, 0.852]
  person:
    start: [0.729, 0.499]
    heading: -0.7115
    shirt: yellow
    speed: 0.498
  distractors:
  - start: [1.594, -0.903]
    heading: -0.1812
    shirt: purple
    speed: 0.453
  walk_points:
  - [1.111, 0.693]
  - [-1.347, 1.399]
  - [1.852, -1.701]
- id: tracking-s31000-0021
  kind: tracking
  seed: 1574386772
  instruction: stay behind the person in the orange shirt and follow them
  start: [-1.315, -1.345, 1.63]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.993, 0.519]
    yaw: 3.1416
    half: [0.437, 0.922, 0.413]
  - category: tv stand
    color: white
    centre: [-2.218, -1.253]
    half: [0.212, 0.66, 0.495]
  - category: plant
    color: yellow
    centre: [-0.091, -0.894]
    yaw: 1.8866
    half: [0.204, 0.204, 0.453]
  - category: bookshelf
    color: green
    centre: [-2.253, 0.552]
    half: [0.177, 0.455, 0.91]
  - category: table
    color: orange
    centre: [0.756, 0.275]
    yaw: 3.06
    half: [0.371, 0.556, 0.348]
  - category: lamp
    color: yellow
    centre: [-0.116, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.841]
  person:
    start: [-1.112, 0.528]
    heading: 1.4625
    shirt: orange
    speed: 0.423
  distractors:
  - start: [0.686, -1.47]
    heading: 0.8973
    shirt: red
    speed: 0.474
  - start: [0.814, 1.462]
    heading: -2.0444
    shirt: black
    speed: 0.419
  walk_points:
  - [-1.194, -1.323]
  - [-0.127, 0.995]
  - [1.675, -1.798]
- id: tracking-s31000-0022
  kind: tracking
  seed: 904973252
  instruction: track the person wearing a white top
  start: [1.39, -1.936, 1.8318]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.198, -2.001]
    yaw: 1.5708
    half: [0.429, 0.905, 0.405]
  - category: armchair
    color: white
    centre: [-2.013, 1.257]
    half: [0.417, 0.443, 0.443]
  - category: plant
    color: grey
    centre: [-1.282, 0.257]
    yaw: 4.4247
    half: [0.22, 0.22, 0.488]
  - category: tv stand
    color: red
    centre: [2.227, -1.554]
    yaw: 3.1416
    half: [0.203, 0.633, 0.474]
  - category: lamp
    color: white
    centre: [-0.193, -0.266]
    yaw: 1.6801
    half: [0.198, 0.198, 0.791]
  person:
    start: [0.887, -0.328]
    heading: 1.8741
    shirt: white
    speed: 0.445
  distractors:
  - start: [-1.943, -1.298]
    heading: -2.4771
    shirt: grey
    speed: 0.465
  walk_points:
  - [1.007, -0.597]
  - [-0.483, 1.74]
  - [1.841, 1.551]
- id: tracking-s31000-0023
  kind: tracking
  seed: 812446327
  instruction: follow the person in the red shirt
  start: [1.21, -1.777, 1.9253]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.707, 2.009]
    yaw: -1.5708
    half: [0.421, 0.888, 0.397]
  - category: bookshelf
    color: brown
    centre: [2.254, 0.473]
    yaw: 3.1416
    half: [0.176, 0.453, 0.907]
  - category: table
    color: red
    centre: [-0.296, -0.357]
    yaw: 3.3471
    half: [0.4, 0.6, 0.375]
  - category: armchair
    color: white
    centre: [-2.064, 0.459]
    half: [0.366, 0.389, 0.389]
  - category: tv stand
    color: orange
    centre: [-2.223, -0.908]
    half: [0.207, 0.643, 0.482]
  person:
    start: [0.701, -0.239]
    heading: 1.8904
    shirt: red
    speed: 0.434
  distractors:
  - start: [-1.176, 1.441]
    heading: -1.0248
    shirt: grey
    speed: 0.417
  - start: [-1.305, -0.819]
    heading: 0.4698
    shirt: purple
    speed: 0.461
  walk_points:
  - [1.358, -1.457]
  - [-1.868, 1.678]
  - [0.451, 0.841]
- id: tracking-s31000-0024
  kind: tracking
  seed: 294819962
  instruction: track the person wearing a red top
  start: [-0.919, -1.259, 1.6652]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.018, -0.526]
    half: [0.412, 0.869, 0.389]
  - category: lamp
    color: white
    centre: [0.21, 1.062]
    yaw: 1.5374
    half: [0.212, 0.212, 0.848]
  - category: bookshelf
    color: grey
    centre: [0.819, -2.269]
    yaw: 1.5708
    half: [0.161, 0.414, 0.829]
  - category: armchair
    color: orange
    centre: [-1.722, 2.011]
    yaw: -1.5708
    half: [0.419, 0.445, 0.445]
  - category: tv stand
    color: yellow
    centre: [2.21, 0.097]
    yaw: 3.1416
    half: [0.22, 0.684, 0.513]
  person:
    start: [-0.744, 0.676]
    heading: 1.4804
    shirt: red
    speed: 0.449
  distractors:
  - start: [1.159, -0.039]
    heading: 0.8202
    shirt: orange
    speed: 0.435
  - start: [1.893, 1.934]
    heading: -1.6044
    shirt: green
    speed: 0.447
  walk_points:
  - [-0.998, -1.553]
  - [0.874, 0.094]
  - [-1.391, 0.965]
- id: tracking-s31000-0025
  kind: tracking
  seed: 1436998532
  instruction: stay behind the person in the black shirt and follow them
  start: [1.548, 0.78, -2.828]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.067, 1.953]
    yaw: -1.5708
    half: [0.477, 1.007, 0.45]
  - category: lamp
    color: brown
    centre: [0.798, -2.221]
    yaw: 1.5708
    half: [0.209, 0.209, 0.834]
  - category: bookshelf
    color: blue
    centre: [2.264, 0.35]
    yaw: 3.1416
    half: [0.166, 0.426, 0.852]
  - category: armchair
    color: brown
    centre: [-2.069, 0.121]
    half: [0.361, 0.383, 0.383]
  person:
    start: [-0.127, 0.244]
    heading: -2.8322
    shirt: black
    speed: 0.454
  distractors:
  - start: [-1.837, -1.065]
    heading: -0.6602
    shirt: blue
    speed: 0.453
  walk_points:
  - [0.497, -0.36]
  - [1.66, 1.891]
  - [-1.424, -1.468]
  - [-1.279, 0.89]
- id: tracking-s31000-0026
  kind: tracking
  seed: 912676760
  instruction: keep following the person in black
  start: [1.678, 1.724, -2.2791]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.233, 2.008]
    yaw: -1.5708
    half: [0.422, 0.89, 0.398]
  - category: bookshelf
    color: purple
    centre: [2.261, -1.845]
    yaw: 3.1416
    half: [0.169, 0.436, 0.871]
  - category: armchair
    color: orange
    centre: [-1.252, 0.128]
    yaw: 2.8144
    half: [0.406, 0.431, 0.431]
  - category: tv stand
    color: green
    centre: [2.204, 0.521]
    yaw: 3.1416
    half: [0.226, 0.703, 0.527]
  - category: lamp
    color: yellow
    centre: [-2.012, -2.224]
    yaw: 1.5708
    half: [0.206, 0.206, 0.825]
  person:
    start: [0.324, 0.534]
    heading: -2.4205
    shirt: black
    speed: 0.497
  distractors:
  - start: [-1.126, -1.002]
    heading: -0.0653
    shirt: purple
    speed: 0.491
  walk_points:
  - [-0.061, 0.395]
  - [-1.894, -1.408]
  - [1.504, -1.229]
- id: tracking-s31000-0027
  kind: tracking
  seed: 1558534730
  instruction: track the person wearing a red top
  start: [1.901, 1.676, -1.8629]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.992, -0.516]
    half: [0.438, 0.925, 0.414]
  - category: armchair
    color: brown
    centre: [-0.285, 0.699]
    yaw: 4.5419
    half: [0.404, 0.429, 0.429]
  - category: table
    color: blue
    centre: [-0.573, 1.774]
    yaw: 4.8643
    half: [0.414, 0.622, 0.389]
  - category: plant
    color: yellow
    centre: [0.926, 2.201]
    yaw: -1.5708
    half: [0.229, 0.229, 0.509]
  person:
    start: [1.631, -0.341]
    heading: -1.7043
    shirt: red
    speed: 0.461
  distractors:
  - start: [-0.103, -1.464]
    heading: 2.0919
    shirt: blue
    speed: 0.438
  walk_points:
  - [1.867, -1.547]
  - [1.599, 0.836]
  - [-0.983, -0.725]
- id: tracking-s31000-0028
  kind: tracking
  seed: 2066893607
  instruction: track the person wearing a yellow top
  start: [1.468, 0.93, -2.3297]
  obstacles:
  - category: sofa
    color: white
    centre: [1.38, -1.961]
    yaw: 1.5708
    half: [0.469, 0.991, 0.443]
  - category: table
    color: black
    centre: [-1.226, 0.334]
    yaw: -0.1518
    half: [0.437, 0.656, 0.41]
  - category: bookshelf
    color: purple
    centre: [-2.265, 1.458]
    half: [0.165, 0.424, 0.849]
  - category: lamp
    color: black
    centre: [-0.939, -1.69]
    yaw: 2.8233
    half: [0.183, 0.183, 0.733]
  - category: armchair
    color: orange
    centre: [-0.098, 1.542]
    yaw: 4.7398
    half: [0.391, 0.416, 0.416]
  person:
    start: [0.345, -0.301]
    heading: -2.3104
    shirt: yellow
    speed: 0.413
  distractors:
  - start: [1.83, -0.778]
    heading: 2.5066
    shirt: brown
    speed: 0.482
  - start: [-1.136, -0.874]
    heading: -2.1777
    shirt: grey
    speed: 0.492
  walk_points:
  - [1.861, -0.506]
  - [-0.58, -0.909]
  - [1.368, 1.874]
- id: tracking-s31000-0029
  kind: tracking
  seed: 256848120
  instruction: go after the person in the orange shirt and keep them in sight
  start: [-0.612, 1.391, -1.3369]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.938, -0.882]
    half: [0.492, 1.039, 0.465]
  - category: armchair
    color: brown
    centre: [-1.783, 0.894]
    yaw: 4.6585
    half: [0.398, 0.423, 0.423]
  - category: table
    color: brown
    centre: [1.184, 0.378]
    yaw: 1.7581
    half: [0.375, 0.563, 0.352]
  - category: bookshelf
    color: white
    centre: [2.238, -0.076]
    yaw: 3.1416
    half: [0.192, 0.494, 0.988]
  - category: lamp
    color: grey
    centre: [-2.237, 2.136]
    half: [0.193, 0.193, 0.772]
  person:
    start: [-0.102, -0.354]
    heading: -1.2866
    shirt: orange
    speed: 0.413
  distractors:
  - start: [1.863, -1.504]
    heading: 2.6228
    shirt: yellow
    speed: 0.488
  walk_points:
  - [-0.673, 0.627]
  - [-0.353, -1.656]
  - [1.846, -1.738]
  - [1.083, 1.822]
- id: tracking-s31000-0030
  kind: tracking
  seed: 1041217436
  instruction: track the person wearing a red top
  start: [-0.831, -1.736, 0.5454]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.966, 0.034]
    half: [0.464, 0.979, 0.438]
  - category: bookshelf
    color: purple
    centre: [0.807, -2.238]
    yaw: 1.5708
    half: [0.192, 0.494, 0.987]
  - category: armchair
    color: brown
    centre: [2.045, 1.281]
    yaw: 3.1416
    half: [0.385, 0.409, 0.409]
  - category: table
    color: purple
    centre: [-0.861, 0.264]
    yaw: 0.1491
    half: [0.413, 0.619, 0.387]
  - category: tv stand
    color: yellow
    centre: [2.204, -0.969]
    yaw: 3.1416
    half: [0.226, 0.704, 0.528]
  - category: plant
    color: purple
    centre: [-2.224, 2.014]
    half: [0.206, 0.206, 0.457]
  person:
    start: [0.599, -0.664]
    heading: 0.6436
    shirt: red
    speed: 0.48
  distractors:
  - start: [-0.406, 1.629]
    heading: 1.426
    shirt: yellow
    speed: 0.444
  - start: [1.073, 1.026]
    heading: -0.5288
    shirt: blue
    speed: 0.419
  walk_points:
  - [-0.823, 1.826]
  - [-0.658, -1.215]
  - [1.336, -0.476]
- id: tracking-s31000-0031
  kind: tracking
  seed: 1068333188
  instruction: follow the person in the purple shirt
  start: [1.736, -0.924, 2.3839]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.988, -0.123]
    half: [0.442, 0.933, 0.417]
  - category: tv stand
    color: purple
    centre: [0.013, 2.227]
    yaw: -1.5708
    half: [0.203, 0.631, 0.473]
  - category: armchair
    color: green
    centre: [-0.199, -2.016]
    yaw: 1.5708
    half: [0.414, 0.439, 0.439]
  - category: plant
    color: grey
    centre: [1.857, 0.466]
    yaw: 4.9101
    half: [0.212, 0.212, 0.471]
  person:
    start: [0.493, 0.582]
    heading: 2.2611
    shirt: purple
    speed: 0.486
  distractors:
  - start: [-0.963, -0.399]
    heading: -0.5009
    shirt: blue
    speed: 0.458
  - start: [1.787, 1.463]
    heading: -0.8419
    shirt: white
    speed: 0.405
  walk_points:
  - [-0.142, 0.049]
  - [1.431, 1.727]
  - [1.851, -1.54]
- id: tracking-s31000-0032
  kind: tracking
  seed: 1371564944
  instruction: follow the person wearing the orange shirt
  start: [-1.732, -1.313, 0.9588]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.324, 1.948]
    yaw: -1.5708
    half: [0.482, 1.017, 0.455]
  - category: tv stand
    color: green
    centre: [2.21, 0.151]
    yaw: 3.1416
    half: [0.22, 0.684, 0.513]
  - category: bookshelf
    color: red
    centre: [2.241, 1.764]
    yaw: 3.1416
    half: [0.189, 0.486, 0.972]
  - category: table
    color: white
    centre: [-0.347, -1.585]
    yaw: 4.4971
    half: [0.385, 0.578, 0.361]
  person:
    start: [-0.966, 0.418]
    heading: 1.1546
    shirt: orange
    speed: 0.456
  distractors:
  - start: [0.853, -1.352]
    heading: -0.7225
    shirt: green
    speed: 0.444
  walk_points:
  - [-0.481, -0.045]
  - [1.723, -1.068]
  - [1.283, 1.547]
  - [-1.715, -1.892]
- id: tracking-s31000-0033
  kind: tracking
  seed: 383293986
  instruction: track the person wearing a orange top
  start: [-1.325, 0.547, -0.6573]
  obstacles:
  - category: sofa
    color: black
    centre: [2.019, -0.032]
    yaw: 3.1416
    half: [0.411, 0.868, 0.389]
  - category: armchair
    color: white
    centre: [0.82, 0.814]
    yaw: -0.2443
    half: [0.417, 0.443, 0.443]
  - category: tv stand
    color: white
    centre: [-2.217, 1.16]
    half: [0.213, 0.661, 0.496]
  - category: table
    color: purple
    centre: [-1.705, -1.432]
    yaw: 2.9241
    half: [0.383, 0.574, 0.359]
  person:
    start: [0.113, -0.32]
    heading: -0.5427
    shirt: orange
    speed: 0.428
  distractors:
  - start: [1.768, -1.646]
    heading: -3.0122
    shirt: black
    speed: 0.468
  - start: [1.436, 1.912]
    heading: 0.7011
    shirt: white
    speed: 0.418
  walk_points:
  - [-0.622, 1.777]
  - [-0.536, -0.805]
  - [1.425, -1.806]
- id: tracking-s31000-0034
  kind: tracking
  seed: 1528884325
  instruction: stay behind the person in the yellow shirt and follow them
  start: [1.39, 1.804, -2.5455]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.97, -0.157]
    yaw: 3.1416
    half: [0.46, 0.972, 0.435]
  - category: lamp
    color: brown
    centre: [-0.716, 1.045]
    yaw: 3.4802
    half: [0.183, 0.183, 0.733]
  - category: tv stand
    color: green
    centre: [-0.943, 2.218]
    yaw: -1.5708
    half: [0.212, 0.659, 0.494]
  - category: bookshelf
    color: white
    centre: [-2.257, -1.183]
    half: [0.173, 0.446, 0.892]
  - category: plant
    color: orange
    centre: [0.192, -1.941]
    yaw: 4.4752
    half: [0.235, 0.235, 0.521]
  person:
    start: [0.021, 0.455]
    heading: -2.3634
    shirt: yellow
    speed: 0.417
  distractors:
  - start: [-1.64, 0.44]
    heading: -0.1547
    shirt: grey
    speed: 0.406
  walk_points:
  - [-0.16, -0.673]
  - [1.538, 1.73]
  - [1.704, -1.801]
- id: tracking-s31000-0035
  kind: tracking
  seed: 339439862
  instruction: follow the person wearing the purple shirt
  start: [-0.881, 1.008, -0.5418]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.944, -0.486]
    half: [0.486, 1.026, 0.459]
  - category: armchair
    color: orange
    centre: [-2.054, 1.239]
    half: [0.376, 0.4, 0.4]
  - category: tv stand
    color: white
    centre: [0.199, 2.193]
    yaw: -1.5708
    half: [0.237, 0.738, 0.554]
  - category: plant
    color: orange
    centre: [0.372, -0.469]
    yaw: 4.9925
    half: [0.223, 0.223, 0.496]
  - category: table
    color: orange
    centre: [-0.616, -0.519]
    yaw: 4.8481
    half: [0.409, 0.613, 0.383]
  person:
    start: [0.954, 0.234]
    heading: -0.3991
    shirt: purple
    speed: 0.424
  distractors:
  - start: [0.424, -1.706]
    heading: 2.2854
    shirt: orange
    speed: 0.419
  - start: [1.941, -1.876]
    heading: -2.2021
    shirt: grey
    speed: 0.472
  walk_points:
  - [0.302, -1.304]
  - [1.784, 1.027]
  - [-0.919, 1.416]
- id: tracking-s31000-0036
  kind: tracking
  seed: 182412294
  instruction: stay behind the person in the orange shirt and follow them
  start: [-0.496, 1.428, -1.4465]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.993, 1.328]
    yaw: 3.1416
    half: [0.437, 0.922, 0.413]
  - category: armchair
    color: purple
    centre: [0.526, 2.027]
    yaw: -1.5708
    half: [0.403, 0.428, 0.428]
  - category: tv stand
    color: green
    centre: [2.217, -1.473]
    yaw: 3.1416
    half: [0.213, 0.664, 0.498]
  - category: plant
    color: black
    centre: [-0.923, -0.432]
    yaw: 0.1199
    half: [0.247, 0.247, 0.549]
  - category: lamp
    color: white
    centre: [-2.235, -0.182]
    half: [0.195, 0.195, 0.779]
  - category: bookshelf
    color: yellow
    centre: [-1.011, 2.241]
    yaw: -1.5708
    half: [0.189, 0.487, 0.974]
  person:
    start: [0.02, -0.199]
    heading: -1.2635
    shirt: orange
    speed: 0.419
  distractors:
  - start: [-0.774, -1.81]
    heading: -0.8445
    shirt: green
    speed: 0.409
  - start: [1.135, -1.421]
    heading: -2.8955
    shirt: grey
    speed: 0.414
  walk_points:
  - [0.376, -1.38]
  - [-1.389, 1.329]
  - [-1.751, -1.885]
  - [0.695, 0.721]
- id: tracking-s31000-0037
  kind: tracking
  seed: 436152718
  instruction: follow the person in the orange shirt
  start: [-1.426, -1.612, 0.6472]
  obstacles:
  - category: sofa
    color: orange
    centre: [2.02, -1.389]
    yaw: 3.1416
    half: [0.41, 0.867, 0.388]
  - category: lamp
    color: white
    centre: [2.239, 1.468]
    yaw: 3.1416
    half: [0.191, 0.191, 0.764]
  - category: tv stand
    color: purple
    centre: [-2.219, 0.527]
    half: [0.211, 0.657, 0.493]
  - category: armchair
    color: yellow
    centre: [2.04, 0.462]
    yaw: 3.1416
    half: [0.39, 0.415, 0.415]
  - category: bookshelf
    color: orange
    centre: [-2.261, -1.276]
    half: [0.169, 0.434, 0.867]
  person:
    start: [-0.111, -0.181]
    heading: 0.828
    shirt: orange
    speed: 0.443
  distractors:
  - start: [-0.865, 1.788]
    heading: -1.5743
    shirt: green
    speed: 0.487
  - start: [0.588, -1.564]
    heading: -0.4566
    shirt: white
    speed: 0.459
  walk_points:
  - [0.779, -1.551]
  - [1.235, 1.895]
  - [-0.638, 0.743]
  - [-1.324, -1.477]
- id: tracking-s31000-0038
  kind: tracking
  seed: 1087717975
  instruction: follow the person wearing the orange shirt
  start: [-1.489, 0.549, -0.7839]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.998, -0.122]
    yaw: 3.1416
    half: [0.432, 0.911, 0.408]
  - category: plant
    color: yellow
    centre: [-2.189, -0.023]
    half: [0.241, 0.241, 0.535]
  - category: tv stand
    color: yellow
    centre: [-1.322, 2.2]
    yaw: -1.5708
    half: [0.23, 0.714, 0.536]
  - category: bookshelf
    color: purple
    centre: [-2.266, -1.141]
    half: [0.164, 0.421, 0.843]
  person:
    start: [-0.347, -0.693]
    heading: -0.8276
    shirt: orange
    speed: 0.47
  distractors:
  - start: [-0.127, 1.643]
    heading: 1.2805
    shirt: black
    speed: 0.441
  - start: [1.896, 1.787]
    heading: -1.2651
    shirt: white
    speed: 0.452
  walk_points:
  - [-0.649, 1.278]
  - [1.576, 1.594]
  - [-0.886, -1.004]
  - [1.657, -1.752]
- id: tracking-s31000-0039
  kind: tracking
  seed: 228906330
  instruction: go after the person in the grey shirt and keep them in sight
  start: [-1.176, -1.16, 0.4739]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.102, 1.968]
    yaw: -1.5708
    half: [0.462, 0.975, 0.436]
  - category: lamp
    color: grey
    centre: [2.215, -0.429]
    yaw: 3.1416
    half: [0.215, 0.215, 0.862]
  - category: armchair
    color: orange
    centre: [0.068, -2.066]
    yaw: 1.5708
    half: [0.364, 0.387, 0.387]
  - category: table
    color: red
    centre: [-0.32, 0.388]
    yaw: -0.1387
    half: [0.392, 0.588, 0.367]
  person:
    start: [0.428, -0.704]
    heading: 0.2773
    shirt: grey
    speed: 0.494
  distractors:
  - start: [-1.47, 0.353]
    heading: 2.5257
    shirt: black
    speed: 0.463
  - start: [1.857, 1.508]
    heading: -2.4433
    shirt: orange
    speed: 0.412
  walk_points:
  - [-1.89, 1.548]
  - [1.466, -0.765]
  - [-1.759, -1.107]
- id: tracking-s31000-0040
  kind: tracking
  seed: 153417551
  instruction: track the person wearing a grey top
  start: [1.007, 0.658, -2.1301]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.986, 1.264]
    half: [0.444, 0.937, 0.419]
  - category: plant
    color: white
    centre: [2.224, -0.566]
    yaw: 3.1416
    half: [0.206, 0.206, 0.458]
  - category: bookshelf
    color: green
    centre: [-0.011, -2.266]
    yaw: 1.5708
    half: [0.164, 0.423, 0.846]
  - category: tv stand
    color: grey
    centre: [-0.679, 2.197]
    yaw: -1.5708
    half: [0.233, 0.724, 0.543]
  person:
    start: [0.296, -0.831]
    heading: -2.0166
    shirt: grey
    speed: 0.441
  distractors:
  - start: [-0.988, 0.763]
    heading: -2.2101
    shirt: orange
    speed: 0.495
  - start: [-1.698, -1.664]
    heading: -2.2963
    shirt: black
    speed: 0.445
  walk_points:
  - [-0.246, 1.234]
  - [1.692, 0.14]
  - [-1.273, -0.723]
- id: tracking-s31000-0041
  kind: tracking
  seed: 1333359388
  instruction: stay behind the person in the blue shirt and follow them
  start: [-0.334, 1.651, -1.1084]
  obstacles:
  - category: sofa
    color: red
    centre: [2.02, -0.056]
    yaw: 3.1416
    half: [0.41, 0.865, 0.387]
  - category: table
    color: black
    centre: [-0.638, -0.174]
    yaw: -0.1459
    half: [0.368, 0.552, 0.345]
  - category: tv stand
    color: brown
    centre: [-2.203, 1.077]
    half: [0.227, 0.707, 0.53]
  - category: plant
    color: green
    centre: [0.208, -1.182]
    yaw: 1.7438
    half: [0.207, 0.207, 0.46]
  - category: lamp
    color: orange
    centre: [0.487, 2.236]
    yaw: -1.5708
    half: [0.194, 0.194, 0.777]
  person:
    start: [0.597, 0.254]
    heading: -0.9827
    shirt: blue
    speed: 0.488
  distractors:
  - start: [1.364, 1.871]
    heading: 1.1059
    shirt: purple
    speed: 0.47
  - start: [1.216, -1.859]
    heading: -1.2687
    shirt: brown
    speed: 0.441
  walk_points:
  - [0.871, 0.459]
  - [-1.222, 1.552]
  - [0.823, -1.872]
- id: tracking-s31000-0042
  kind: tracking
  seed: 571473561
  instruction: stay behind the person in the white shirt and follow them
  start: [-1.934, 1.445, 0.1095]
  obstacles:
  - category: sofa
    color: brown
    centre: [-2.024, -0.646]
    half: [0.406, 0.857, 0.384]
  - category: bookshelf
    color: green
    centre: [1.302, 2.249]
    yaw: -1.5708
    half: [0.181, 0.466, 0.933]
  - category: table
    color: white
    centre: [-0.201, 0.226]
    yaw: 5.0857
    half: [0.366, 0.548, 0.343]
  - category: tv stand
    color: red
    centre: [0.867, -2.207]
    yaw: 1.5708
    half: [0.223, 0.694, 0.52]
  person:
    start: [-0.105, 1.425]
    heading: -0.0105
    shirt: white
    speed: 0.447
  distractors:
  - start: [1.638, 0.062]
    heading: 2.2372
    shirt: brown
    speed: 0.439
  walk_points:
  - [-0.505, 1.669]
  - [1.813, -0.614]
  - [-0.386, -0.869]
- id: tracking-s31000-0043
  kind: tracking
  seed: 1214645763
  instruction: follow the person wearing the red shirt
  start: [1.787, -0.436, -2.9943]
  obstacles:
  - category: sofa
    color: black
    centre: [0.695, -1.989]
    yaw: 1.5708
    half: [0.441, 0.932, 0.417]
  - category: plant
    color: black
    centre: [2.129, -2.196]
    yaw: 1.5708
    half: [0.234, 0.234, 0.521]
  - category: armchair
    color: orange
    centre: [2.017, 2.054]
    yaw: -1.5708
    half: [0.376, 0.4, 0.4]
  - category: lamp
    color: green
    centre: [2.234, 1.076]
    yaw: 3.1416
    half: [0.196, 0.196, 0.784]
  - category: tv stand
    color: blue
    centre: [-2.192, 0.635]
    half: [0.238, 0.74, 0.555]
  - category: table
    color: purple
    centre: [-0.859, 0.577]
    yaw: 4.8073
    half: [0.436, 0.655, 0.409]
  person:
    start: [-0.142, -0.583]
    heading: -3.0652
    shirt: red
    speed: 0.448
  distractors:
  - start: [-1.698, -0.785]
    heading: -0.6988
    shirt: white
    speed: 0.472
  walk_points:
  - [1.187, -0.18]
  - [-1.657, -0.726]
  - [-1.139, 1.754]
- id: tracking-s31000-0044
  kind: tracking
  seed: 1460047227
  instruction: follow the person in the red shirt
  start: [1.8, -1.548, 2.5899]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.954, 0.574]
    yaw: 3.1416
    half: [0.476, 1.004, 0.449]
  - category: armchair
    color: purple
    centre: [-1.048, -0.563]
    yaw: 4.45
    half: [0.419, 0.445, 0.445]
  - category: plant
    color: green
    centre: [-2.192, -1.06]
    half: [0.238, 0.238, 0.529]
  - category: tv stand
    color: grey
    centre: [-1.167, 2.184]
    yaw: -1.5708
    half: [0.246, 0.765, 0.574]
  person:
    start: [0.594, -0.493]
    heading: 2.4228
    shirt: red
    speed: 0.478
  distractors:
  - start: [-0.691, -1.744]
    heading: -1.1793
    shirt: grey
    speed: 0.493
  - start: [0.165, 1.501]
    heading: 1.0608
    shirt: green
    speed: 0.421
  walk_points:
  - [0.421, 0.925]
  - [-1.328, -1.87]
  - [1.64, -1.36]
  - [-1.88, 0.294]
- id: tracking-s31000-0045
  kind: tracking
  seed: 305175494
  instruction: follow the person in the grey shirt
  start: [-1.084, 1.697, -1.2852]
  obstacles:
  - category: sofa
    color: green
    centre: [1.971, -0.351]
    yaw: 3.1416
    half: [0.459, 0.968, 0.433]
  - category: lamp
    color: blue
    centre: [-2.238, -2.176]
    half: [0.192, 0.192, 0.767]
  - category: armchair
    color: blue
    centre: [-0.3, -1.531]
    yaw: 0.2621
    half: [0.411, 0.437, 0.437]
  - category: tv stand
    color: white
    centre: [-2.212, 0.635]
    half: [0.218, 0.678, 0.508]
  - category: plant
    color: red
    centre: [-2.186, -0.679]
    half: [0.244, 0.244, 0.543]
  - category: bookshelf
    color: green
    centre: [1.215, 2.26]
    yaw: -1.5708
    half: [0.17, 0.438, 0.875]
  person:
    start: [-0.459, -0.093]
    heading: -1.2349
    shirt: grey
    speed: 0.453
  distractors:
  - start: [0.775, -1.815]
    heading: 2.0121
    shirt: purple
    speed: 0.464
  walk_points:
  - [-1.148, 1.045]
  - [0.736, -0.459]
  - [-1.529, -1.323]
  - [1.818, 1.473]
- id: tracking-s31000-0046
  kind: tracking
  seed: 1768921917
  instruction: keep following the person in brown
  start: [1.499, -1.869, 2.223]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.967, -1.998]
    yaw: 1.5708
    half: [0.432, 0.912, 0.408]
  - category: tv stand
    color: green
    centre: [2.187, 0.287]
    yaw: 3.1416
    half: [0.243, 0.755, 0.567]
  - category: armchair
    color: black
    centre: [0.546, 0.802]
    yaw: 4.4834
    half: [0.371, 0.395, 0.395]
  - category: bookshelf
    color: grey
    centre: [2.262, 1.654]
    yaw: 3.1416
    half: [0.168, 0.433, 0.866]
  - category: lamp
    color: red
    centre: [-2.237, 1.198]
    half: [0.193, 0.193, 0.771]
  - category: plant
    color: white
    centre: [-1.181, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.468]
  person:
    start: [0.409, -0.689]
    heading: 2.3166
    shirt: brown
    speed: 0.42
  distractors:
  - start: [-1.937, -0.807]
    heading: 2.8753
    shirt: grey
    speed: 0.479
  walk_points:
  - [1.135, -1.045]
  - [-0.556, 0.471]
  - [1.243, 1.63]
- id: tracking-s31000-0047
  kind: tracking
  seed: 1344273513
  instruction: go after the person in the orange shirt and keep them in sight
  start: [-1.202, 0.286, 0.1157]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.27, 1.994]
    yaw: -1.5708
    half: [0.436, 0.92, 0.412]
  - category: plant
    color: black
    centre: [1.946, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.48]
  - category: table
    color: orange
    centre: [0.909, -0.37]
    yaw: 3.2915
    half: [0.399, 0.599, 0.375]
  - category: tv stand
    color: purple
    centre: [-2.217, -1.323]
    half: [0.213, 0.662, 0.496]
  person:
    start: [0.681, 0.843]
    heading: 0.2879
    shirt: orange
    speed: 0.482
  distractors:
  - start: [-1.102, -1.652]
    heading: 1.4211
    shirt: red
    speed: 0.422
  - start: [1.899, -0.279]
    heading: 2.9141
    shirt: blue
    speed: 0.493
  walk_points:
  - [-0.405, -0.307]
  - [1.893, 0.309]
  - [1.155, -1.853]
  - [0.238, 1.832]
- id: tracking-s31000-0048
  kind: tracking
  seed: 1131103251
  instruction: keep following the person in grey
  start: [-0.946, -1.918, 0.6593]
  obstacles:
  - category: sofa
    color: green
    centre: [2.018, -0.125]
    yaw: 3.1416
    half: [0.412, 0.87, 0.389]
  - category: lamp
    color: black
    centre: [-0.037, -0.09]
    yaw: 5.0815
    half: [0.21, 0.21, 0.842]
  - category: plant
    color: grey
    centre: [1.418, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.467]
  - category: bookshelf
    color: orange
    centre: [-2.243, -0.552]
    half: [0.187, 0.48, 0.959]
  person:
    start: [0.654, -0.743]
    heading: 0.6338
    shirt: grey
    speed: 0.477
  distractors:
  - start: [-1.586, 0.529]
    heading: 0.0443
    shirt: green
    speed: 0.495
  walk_points:
  - [0.209, 1.258]
  - [0.14, -1.595]
  - [-1.812, 0.481]
- id: tracking-s31000-0049
  kind: tracking
  seed: 1604771532
  instruction: track the person wearing a orange top
  start: [1.068, -1.101, 2.7861]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.967, -0.705]
    half: [0.463, 0.977, 0.437]
  - category: lamp
    color: green
    centre: [1.082, 0.987]
    yaw: -0.1586
    half: [0.189, 0.189, 0.754]
  - category: bookshelf
    color: brown
    centre: [2.255, 1.384]
    yaw: 3.1416
    half: [0.175, 0.45, 0.9]
  - category: armchair
    color: white
    centre: [-0.437, 2.004]
    yaw: -1.5708
    half: [0.426, 0.453, 0.453]
  - category: tv stand
    color: yellow
    centre: [0.191, -2.192]
    yaw: 1.5708
    half: [0.238, 0.741, 0.556]
  person:
    start: [-0.587, -0.132]
    heading: 2.612
    shirt: orange
    speed: 0.411
  distractors:
  - start: [1.771, 0.275]
    heading: 2.4773
    shirt: yellow
    speed: 0.495
  walk_points:
  - [-0.637, 0.778]
  - [1.518, -0.301]
  - [-0.694, -1.351]
- id: tracking-s31000-0050
  kind: tracking
  seed: 1832822144
  instruction: follow the person in the orange shirt
  start: [1.151, -1.249, 2.8409]
  obstacles:
  - category: sofa
    color: brown
    centre: [-2.021, -0.575]
    half: [0.409, 0.864, 0.387]
  - category: plant
    color: grey
    centre: [-2.221, 1.956]
    half: [0.209, 0.209, 0.465]
  - category: bookshelf
    color: red
    centre: [-0.428, 2.246]
    yaw: -1.5708
    half: [0.184, 0.474, 0.949]
  - category: lamp
    color: blue
    centre: [0.344, -2.234]
    yaw: 1.5708
    half: [0.196, 0.196, 0.786]
  person:
    start: [-0.678, -0.434]
    heading: 2.7224
    shirt: orange
    speed: 0.493
  distractors:
  - start: [-1.237, 1.368]
    heading: -1.7658
    shirt: yellow
    speed: 0.454
  - start: [1.639, 1.579]
    heading: 1.8411
    shirt: grey
    speed: 0.464
  walk_points:
  - [1.032, -0.238]
  - [-1.075, 0.738]
  - [-0.929, -1.503]
  - [1.538, 1.836]
- id: tracking-s31000-0051
  kind: tracking
  seed: 1071203923
  instruction: keep following the person in black
  start: [1.468, -1.71, 2.3747]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.537, 1.948]
    yaw: -1.5708
    half: [0.482, 1.018, 0.455]
  - category: armchair
    color: white
    centre: [-2.015, 1.365]
    half: [0.415, 0.441, 0.441]
  - category: lamp
    color: blue
    centre: [-0.294, -1.738]
    yaw: -0.0733
    half: [0.182, 0.182, 0.727]
  - category: plant
    color: orange
    centre: [2.21, 0.804]
    yaw: 3.1416
    half: [0.22, 0.22, 0.488]
  person:
    start: [0.393, -0.517]
    heading: 2.3039
    shirt: black
    speed: 0.483
  distractors:
  - start: [-1.329, -0.313]
    heading: -3.0794
    shirt: green
    speed: 0.427
  walk_points:
  - [1.419, -0.149]
  - [-1.544, -1.485]
  - [-0.972, 1.109]
- id: tracking-s31000-0052
  kind: tracking
  seed: 1134147857
  instruction: follow the person wearing the purple shirt
  start: [-1.781, 1.485, 0.183]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.006, -0.922]
    half: [0.424, 0.896, 0.401]
  - category: plant
    color: blue
    centre: [1.895, -2.188]
    yaw: 1.5708
    half: [0.242, 0.242, 0.539]
  - category: armchair
    color: green
    centre: [1.994, -0.196]
    yaw: 3.1416
    half: [0.436, 0.463, 0.463]
  - category: bookshelf
    color: green
    centre: [0.995, -2.255]
    yaw: 1.5708
    half: [0.175, 0.45, 0.899]
  - category: table
    color: blue
    centre: [0.725, -0.279]
    yaw: 3.0042
    half: [0.403, 0.604, 0.378]
  person:
    start: [-0.069, 1.662]
    heading: 0.1029
    shirt: purple
    speed: 0.483
  distractors:
  - start: [1.308, 0.808]
    heading: 2.4523
    shirt: yellow
    speed: 0.458
  - start: [-1.044, 0.053]
    heading: -2.0085
    shirt: orange
    speed: 0.448
  walk_points:
  - [-0.544, 1.48]
  - [-0.817, -1.643]
  - [1.855, 1.51]
- id: tracking-s31000-0053
  kind: tracking
  seed: 1827113497
  instruction: go after the person in the blue shirt and keep them in sight
  start: [1.766, 1.873, -1.8797]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.938, -2.022]
    yaw: 1.5708
    half: [0.408, 0.862, 0.386]
  - category: lamp
    color: green
    centre: [0.471, 0.929]
    yaw: 3.1934
    half: [0.219, 0.219, 0.877]
  - category: tv stand
    color: white
    centre: [-0.942, 2.209]
    yaw: -1.5708
    half: [0.221, 0.686, 0.515]
  - category: table
    color: orange
    centre: [-0.639, 0.994]
    yaw: 0.2439
    half: [0.4, 0.6, 0.375]
  person:
    start: [1.207, 0.258]
    heading: -1.9041
    shirt: blue
    speed: 0.472
  distractors:
  - start: [0.247, 1.808]
    heading: -2.8862
    shirt: orange
    speed: 0.443
  walk_points:
  - [-0.27, -0.173]
  - [1.782, -0.931]
  - [1.843, 1.884]
  - [-1.74, -1.691]
- id: tracking-s31000-0054
  kind: tracking
  seed: 930128708
  instruction: follow the person in the yellow shirt
  start: [-1.23, 1.283, -1.099]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.998, -0.322]
    half: [0.432, 0.912, 0.408]
  - category: bookshelf
    color: green
    centre: [-0.15, 2.265]
    yaw: -1.5708
    half: [0.165, 0.423, 0.847]
  - category: lamp
    color: grey
    centre: [0.332, -2.239]
    yaw: 1.5708
    half: [0.191, 0.191, 0.763]
  - category: table
    color: orange
    centre: [0.685, -0.047]
    yaw: -0.1264
    half: [0.39, 0.585, 0.365]
  - category: plant
    color: red
    centre: [0.139, 1.0]
    yaw: 4.5178
    half: [0.225, 0.225, 0.5]
  person:
    start: [-0.516, -0.415]
    heading: -1.1729
    shirt: yellow
    speed: 0.472
  distractors:
  - start: [1.813, 0.811]
    heading: -2.222
    shirt: grey
    speed: 0.433
  - start: [-1.21, -1.848]
    heading: 1.6713
    shirt: brown
    speed: 0.412
  walk_points:
  - [-0.46, -0.075]
  - [1.137, -1.52]
  - [0.874, 1.836]
  - [-1.885, 1.714]
- id: tracking-s31000-0055
  kind: tracking
  seed: 12375989
  instruction: follow the person in the blue shirt
  start: [1.666, 0.702, 2.9643]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.474, 2.009]
    yaw: -1.5708
    half: [0.421, 0.889, 0.398]
  - category: armchair
    color: grey
    centre: [0.747, 2.04]
    yaw: -1.5708
    half: [0.39, 0.414, 0.414]
  - category: bookshelf
    color: brown
    centre: [0.084, -2.257]
    yaw: 1.5708
    half: [0.173, 0.444, 0.887]
  - category: table
    color: green
    centre: [-0.279, -0.176]
    yaw: 4.4369
    half: [0.361, 0.541, 0.338]
  person:
    start: [-0.178, 0.916]
    heading: 3.0259
    shirt: blue
    speed: 0.452
  distractors:
  - start: [-1.068, -1.315]
    heading: -2.5996
    shirt: brown
    speed: 0.486
  - start: [1.391, -1.876]
    heading: -1.4023
    shirt: red
    speed: 0.459
  walk_points:
  - [1.611, 0.402]
  - [-1.578, -1.737]
  - [-0.502, 0.853]
- id: tracking-s31000-0056
  kind: tracking
  seed: 3793768
  instruction: follow the person in the orange shirt
  start: [1.32, 1.677, -2.4685]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.954, 0.793]
    half: [0.476, 1.004, 0.449]
  - category: armchair
    color: orange
    centre: [-0.89, -2.032]
    yaw: 1.5708
    half: [0.398, 0.423, 0.423]
  - category: bookshelf
    color: orange
    centre: [2.259, -0.581]
    yaw: 3.1416
    half: [0.171, 0.439, 0.878]
  - category: plant
    color: white
    centre: [0.461, -0.598]
    yaw: 1.7869
    half: [0.244, 0.244, 0.542]
  person:
    start: [0.09, 0.592]
    heading: -2.4185
    shirt: orange
    speed: 0.479
  distractors:
  - start: [1.914, -1.797]
    heading: 2.2845
    shirt: yellow
    speed: 0.461
  walk_points:
  - [1.564, 1.296]
  - [1.207, -1.606]
  - [-0.782, 0.51]
- id: tracking-s31000-0057
  kind: tracking
  seed: 328987110
  instruction: stay behind the person in the purple shirt and follow them
  start: [-1.337, -1.796, 0.4939]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.941, -2.003]
    yaw: 1.5708
    half: [0.427, 0.902, 0.403]
  - category: bookshelf
    color: brown
    centre: [2.268, 1.262]
    yaw: 3.1416
    half: [0.162, 0.418, 0.835]
  - category: tv stand
    color: blue
    centre: [2.19, -1.138]
    yaw: 3.1416
    half: [0.24, 0.747, 0.561]
  - category: plant
    color: grey
    centre: [-2.216, 1.429]
    half: [0.214, 0.214, 0.475]
  person:
    start: [-0.046, -0.747]
    heading: 0.6825
    shirt: purple
    speed: 0.409
  distractors:
  - start: [1.381, 0.776]
    heading: 2.2636
    shirt: black
    speed: 0.467
  walk_points:
  - [-1.11, -0.206]
  - [-0.022, 1.828]
  - [1.286, -0.445]
- id: tracking-s31000-0058
  kind: tracking
  seed: 607340464
  instruction: follow the person in the red shirt
  start: [-1.317, -1.417, 0.6356]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.294, 2.004]
    yaw: -1.5708
    half: [0.426, 0.899, 0.402]
  - category: lamp
    color: brown
    centre: [-2.214, 0.203]
    half: [0.216, 0.216, 0.864]
  - category: tv stand
    color: brown
    centre: [2.205, -0.366]
    yaw: 3.1416
    half: [0.225, 0.699, 0.524]
  - category: bookshelf
    color: blue
    centre: [-0.666, 2.261]
    yaw: -1.5708
    half: [0.169, 0.434, 0.868]
  - category: armchair
    color: grey
    centre: [-1.374, 1.374]
    yaw: 5.017
    half: [0.411, 0.437, 0.437]
  - category: plant
    color: black
    centre: [2.098, -2.212]
    yaw: 1.5708
    half: [0.218, 0.218, 0.485]
  person:
    start: [0.04, -0.537]
    heading: 0.5751
    shirt: red
    speed: 0.489
  distractors:
  - start: [1.139, 0.791]
    heading: -0.5296
    shirt: green
    speed: 0.468
  walk_points:
  - [0.369, -0.685]
  - [-1.808, -0.775]
  - [1.833, 0.992]
- id: tracking-s31000-0059
  kind: tracking
  seed: 1332413482
  instruction: stay behind the person in the red shirt and follow them
  start: [-1.429, 0.701, -0.2543]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.986, 1.311]
    yaw: 3.1416
    half: [0.444, 0.938, 0.42]
  - category: lamp
    color: white
    centre: [-2.238, -0.604]
    half: [0.192, 0.192, 0.769]
  - category: tv stand
    color: black
    centre: [-1.535, 2.207]
    yaw: -1.5708
    half: [0.223, 0.693, 0.52]
  - category: bookshelf
    color: orange
    centre: [-1.599, -2.265]
    yaw: 1.5708
    half: [0.165, 0.424, 0.849]
  person:
    start: [0.285, 0.111]
    heading: -0.3313
    shirt: red
    speed: 0.441
  distractors:
  - start: [1.91, -0.768]
    heading: -2.8378
    shirt: purple
    speed: 0.458
  - start: [-0.799, -1.728]
    heading: -1.7732
    shirt: green
    speed: 0.42
  walk_points:
  - [-0.068, 1.546]
  - [1.242, -0.553]
  - [-0.527, -1.776]
- id: tracking-s31000-0060
  kind: tracking
  seed: 790691040
  instruction: track the person wearing a orange top
  start: [-1.668, 0.722, -0.0825]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.088, -1.947]
    yaw: 1.5708
    half: [0.483, 1.019, 0.456]
  - category: lamp
    color: red
    centre: [1.509, -2.026]
    yaw: 4.4351
    half: [0.194, 0.194, 0.777]
  - category: armchair
    color: blue
    centre: [-0.948, 1.74]
    yaw: 3.0824
    half: [0.412, 0.438, 0.438]
  - category: table
    color: green
    centre: [1.444, 1.126]
    yaw: 1.448
    half: [0.377, 0.566, 0.354]
  person:
    start: [-0.119, 0.286]
    heading: -0.2749
    shirt: orange
    speed: 0.428
  distractors:
  - start: [-1.588, -0.869]
    heading: 2.9845
    shirt: purple
    speed: 0.436
  - start: [1.319, -0.544]
    heading: 0.9843
    shirt: blue
    speed: 0.468
  walk_points:
  - [-0.441, -0.164]
  - [1.659, -0.644]
  - [0.114, 1.877]
- id: tracking-s31000-0061
  kind: tracking
  seed: 944610943
  instruction: follow the person wearing the green shirt
  start: [-1.001, 1.273, -0.7185]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.954, -0.914]
    half: [0.476, 1.005, 0.45]
  - category: plant
    color: red
    centre: [0.935, -1.746]
    yaw: -0.2786
    half: [0.237, 0.237, 0.528]
  - category: bookshelf
    color: red
    centre: [-1.456, 2.253]
    yaw: -1.5708
    half: [0.177, 0.454, 0.909]
  - category: tv stand
    color: yellow
    centre: [2.205, 1.362]
    yaw: 3.1416
    half: [0.225, 0.701, 0.525]
  person:
    start: [0.419, 0.028]
    heading: -0.7199
    shirt: green
    speed: 0.422
  distractors:
  - start: [1.876, -0.639]
    heading: 2.3733
    shirt: purple
    speed: 0.49
  - start: [-0.73, -1.67]
    heading: 1.6397
    shirt: white
    speed: 0.476
  walk_points:
  - [1.701, -0.693]
  - [-1.749, 1.348]
  - [-0.31, -1.878]
- id: tracking-s31000-0062
  kind: tracking
  seed: 1109903113
  instruction: follow the person wearing the purple shirt
  start: [1.545, -1.231, 2.3087]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.217, -2.002]
    yaw: 1.5708
    half: [0.428, 0.903, 0.404]
  - category: bookshelf
    color: blue
    centre: [-2.268, -1.029]
    half: [0.162, 0.416, 0.832]
  - category: table
    color: blue
    centre: [1.441, 1.196]
    yaw: 3.0359
    half: [0.379, 0.569, 0.356]
  - category: lamp
    color: blue
    centre: [-0.361, -0.312]
    yaw: 4.6518
    half: [0.193, 0.193, 0.773]
  person:
    start: [0.552, 0.166]
    heading: 2.1888
    shirt: purple
    speed: 0.491
  distractors:
  - start: [-1.497, -0.706]
    heading: 3.0243
    shirt: grey
    speed: 0.451
  - start: [-1.248, 1.217]
    heading: -2.1664
    shirt: red
    speed: 0.427
  walk_points:
  - [0.112, 0.866]
  - [1.605, -0.697]
  - [-1.442, -1.261]
  - [-1.837, 1.829]
- id: tracking-s31000-0063
  kind: tracking
  seed: 1876377500
  instruction: stay behind the person in the red shirt and follow them
  start: [1.925, 0.724, -1.6965]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.412, 1.986]
    yaw: -1.5708
    half: [0.444, 0.936, 0.419]
  - category: table
    color: red
    centre: [-0.448, 1.124]
    yaw: 4.8317
    half: [0.376, 0.564, 0.353]
  - category: bookshelf
    color: black
    centre: [-2.24, 0.103]
    half: [0.19, 0.488, 0.976]
  - category: lamp
    color: white
    centre: [-1.667, -2.231]
    yaw: 1.5708
    half: [0.199, 0.199, 0.797]
  - category: armchair
    color: blue
    centre: [0.085, -0.71]
    yaw: 3.3327
    half: [0.429, 0.456, 0.456]
  person:
    start: [1.437, -1.04]
    heading: -1.8407
    shirt: red
    speed: 0.421
  distractors:
  - start: [-1.367, -1.287]
    heading: 0.3909
    shirt: white
    speed: 0.478
  - start: [-0.452, 0.184]
    heading: 0.8698
    shirt: brown
    speed: 0.403
  walk_points:
  - [1.627, -1.617]
  - [-1.058, -0.868]
  - [0.861, 0.574]
- id: tracking-s31000-0064
  kind: tracking
  seed: 482021683
  instruction: track the person wearing a white top
  start: [-1.065, 1.436, -2.1304]
  obstacles:
  - category: sofa
    color: black
    centre: [1.331, -1.999]
    yaw: 1.5708
    half: [0.431, 0.91, 0.407]
  - category: bookshelf
    color: grey
    centre: [-2.242, 1.147]
    half: [0.188, 0.483, 0.966]
  - category: tv stand
    color: orange
    centre: [-0.03, 2.211]
    yaw: -1.5708
    half: [0.219, 0.68, 0.51]
  - category: armchair
    color: purple
    centre: [1.765, 0.554]
    yaw: 4.5933
    half: [0.373, 0.397, 0.397]
  - category: lamp
    color: brown
    centre: [-1.049, -0.387]
    yaw: -0.3659
    half: [0.202, 0.202, 0.806]
  person:
    start: [-1.81, -0.121]
    heading: -2.0172
    shirt: white
    speed: 0.488
  distractors:
  - start: [-1.454, -1.704]
    heading: -0.2308
    shirt: orange
    speed: 0.473
  walk_points:
  - [1.748, -0.765]
  - [0.798, 1.312]
  - [-1.496, 1.71]
- id: tracking-s31000-0065
  kind: tracking
  seed: 907289636
  instruction: follow the person in the red shirt
  start: [1.641, -1.772, 1.7062]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.452, -1.964]
    yaw: 1.5708
    half: [0.466, 0.983, 0.44]
  - category: tv stand
    color: orange
    centre: [-1.181, 2.183]
    yaw: -1.5708
    half: [0.247, 0.77, 0.577]
  - category: lamp
    color: red
    centre: [-2.236, 0.734]
    half: [0.194, 0.194, 0.777]
  - category: table
    color: blue
    centre: [0.256, 0.414]
    yaw: 3.4559
    half: [0.388, 0.582, 0.364]
  person:
    start: [1.705, -0.168]
    heading: 1.531
    shirt: red
    speed: 0.492
  distractors:
  - start: [-0.335, 1.414]
    heading: -1.2385
    shirt: black
    speed: 0.425
  walk_points:
  - [1.048, -0.652]
  - [0.903, 1.603]
  - [-1.234, 1.198]
- id: tracking-s31000-0066
  kind: tracking
  seed: 414532093
  instruction: go after the person in the purple shirt and keep them in sight
  start: [1.907, -1.579, 2.9767]
  obstacles:
  - category: sofa
    color: grey
    centre: [-2.021, -1.206]
    half: [0.409, 0.864, 0.387]
  - category: lamp
    color: black
    centre: [0.499, -0.413]
    yaw: 2.9746
    half: [0.217, 0.217, 0.867]
  - category: tv stand
    color: grey
    centre: [-2.208, 0.929]
    half: [0.222, 0.692, 0.519]
  - category: table
    color: black
    centre: [-1.098, 1.031]
    yaw: 1.3395
    half: [0.381, 0.571, 0.357]
  - category: bookshelf
    color: red
    centre: [-0.951, -2.267]
    yaw: 1.5708
    half: [0.163, 0.419, 0.837]
  - category: plant
    color: orange
    centre: [1.139, 1.716]
    yaw: 1.6641
    half: [0.243, 0.243, 0.54]
  person:
    start: [0.09, -1.074]
    heading: 2.8708
    shirt: purple
    speed: 0.437
  distractors:
  - start: [-0.795, 1.88]
    heading: -0.9848
    shirt: yellow
    speed: 0.496
  walk_points:
  - [-0.691, -0.277]
  - [1.292, -1.277]
  - [1.669, 0.92]
  - [-0.39, 1.833]
- id: tracking-s31000-0067
  kind: tracking
  seed: 1816776906
  instruction: track the person wearing a brown top
  start: [1.153, -1.499, 1.3173]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.922, -1.991]
    yaw: 1.5708
    half: [0.439, 0.926, 0.414]
  - category: armchair
    color: orange
    centre: [0.605, 0.764]
    yaw: 5.055
    half: [0.394, 0.419, 0.419]
  - category: bookshelf
    color: white
    centre: [-2.245, -1.536]
    half: [0.185, 0.476, 0.952]
  - category: plant
    color: yellow
    centre: [-0.986, 1.517]
    yaw: 1.961
    half: [0.238, 0.238, 0.529]
  - category: tv stand
    color: green
    centre: [-2.188, 0.092]
    half: [0.242, 0.752, 0.564]
  person:
    start: [1.425, 0.098]
    heading: 1.4022
    shirt: brown
    speed: 0.449
  distractors:
  - start: [-0.506, 0.589]
    heading: -1.3769
    shirt: white
    speed: 0.442
  walk_points:
  - [-0.429, -0.681]
  - [1.503, -1.522]
  - [1.678, 1.56]
- id: tracking-s31000-0068
  kind: tracking
  seed: 2112750089
  instruction: follow the person wearing the white shirt
  start: [-1.206, 1.493, -0.5987]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.593, 2.004]
    yaw: -1.5708
    half: [0.426, 0.898, 0.402]
  - category: table
    color: brown
    centre: [0.31, -0.776]
    yaw: 0.1511
    half: [0.427, 0.641, 0.401]
  - category: plant
    color: blue
    centre: [-1.607, -0.763]
    yaw: 4.7229
    half: [0.232, 0.232, 0.515]
  - category: lamp
    color: white
    centre: [-2.018, -1.421]
    yaw: 3.4886
    half: [0.218, 0.218, 0.874]
  - category: tv stand
    color: green
    centre: [2.201, -0.301]
    yaw: 3.1416
    half: [0.229, 0.712, 0.534]
  person:
    start: [0.231, 0.459]
    heading: -0.6237
    shirt: white
    speed: 0.431
  distractors:
  - start: [1.656, 0.993]
    heading: -2.8027
    shirt: grey
    speed: 0.421
  walk_points:
  - [0.647, 0.727]
  - [-0.704, -1.565]
  - [1.459, -1.515]
  - [-1.531, 0.382]
- id: tracking-s31000-0069
  kind: tracking
  seed: 1333514987
  instruction: track the person wearing a white top
  start: [-0.83, -1.074, 1.1505]
  obstacles:
  - category: sofa
    color: red
    centre: [1.129, -1.993]
    yaw: 1.5708
    half: [0.437, 0.924, 0.413]
  - category: bookshelf
    color: red
    centre: [-2.256, -1.61]
    half: [0.174, 0.446, 0.892]
  - category: table
    color: yellow
    centre: [1.164, 0.436]
    yaw: 3.476
    half: [0.439, 0.659, 0.412]
  - category: armchair
    color: brown
    centre: [2.015, -0.765]
    yaw: 3.1416
    half: [0.415, 0.44, 0.44]
  person:
    start: [-0.055, 0.583]
    heading: 1.1332
    shirt: white
    speed: 0.486
  distractors:
  - start: [1.735, 1.825]
    heading: 1.7134
    shirt: grey
    speed: 0.418
  walk_points:
  - [-0.392, 1.669]
  - [-1.409, -1.463]
  - [0.834, -0.896]
- id: tracking-s31000-0070
  kind: tracking
  seed: 933101221
  instruction: stay behind the person in the blue shirt and follow them
  start: [1.02, 1.156, -2.4232]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.982, -0.667]
    yaw: 3.1416
    half: [0.448, 0.947, 0.423]
  - category: table
    color: brown
    centre: [-0.982, 0.907]
    yaw: 3.5277
    half: [0.406, 0.608, 0.38]
  - category: tv stand
    color: orange
    centre: [-2.195, 1.49]
    half: [0.235, 0.731, 0.548]
  - category: armchair
    color: grey
    centre: [2.049, 1.851]
    yaw: 3.1416
    half: [0.381, 0.405, 0.405]
  - category: plant
    color: red
    centre: [0.516, -0.878]
    yaw: -0.0233
    half: [0.244, 0.244, 0.542]
  - category: bookshelf
    color: grey
    centre: [-2.269, 0.022]
    half: [0.161, 0.414, 0.828]
  person:
    start: [-0.165, -0.159]
    heading: -2.304
    shirt: blue
    speed: 0.466
  distractors:
  - start: [0.182, -1.688]
    heading: 2.6755
    shirt: yellow
    speed: 0.457
  - start: [-1.781, -1.269]
    heading: 0.5148
    shirt: red
    speed: 0.449
  walk_points:
  - [-1.242, -1.115]
  - [0.77, 1.681]
  - [0.768, -1.747]
- id: tracking-s31000-0071
  kind: tracking
  seed: 474100120
  instruction: follow the person in the white shirt
  start: [0.9, -0.409, 2.0045]
  obstacles:
  - category: sofa
    color: green
    centre: [2.011, -1.163]
    yaw: 3.1416
    half: [0.419, 0.884, 0.395]
  - category: table
    color: blue
    centre: [-0.604, -0.774]
    yaw: 1.2341
    half: [0.403, 0.605, 0.378]
  - category: armchair
    color: green
    centre: [-2.057, -0.492]
    half: [0.373, 0.396, 0.396]
  - category: plant
    color: yellow
    centre: [0.97, 2.193]
    yaw: -1.5708
    half: [0.237, 0.237, 0.526]
  - category: lamp
    color: black
    centre: [-0.485, 0.06]
    yaw: 4.4393
    half: [0.213, 0.213, 0.854]
  person:
    start: [0.225, 1.224]
    heading: 1.9628
    shirt: white
    speed: 0.455
  distractors:
  - start: [-1.314, 1.154]
    heading: 2.5595
    shirt: grey
    speed: 0.401
  - start: [-0.808, -1.741]
    heading: 2.3952
    shirt: red
    speed: 0.453
  walk_points:
  - [0.933, -1.411]
  - [1.843, 1.071]
  - [-1.189, 1.164]
- id: tracking-s31000-0072
  kind: tracking
  seed: 261505282
  instruction: go after the person in the red shirt and keep them in sight
  start: [-1.229, 1.753, -1.2438]
  obstacles:
  - category: sofa
    color: black
    centre: [0.498, -1.998]
    yaw: 1.5708
    half: [0.432, 0.912, 0.408]
  - category: plant
    color: brown
    centre: [-1.705, 0.035]
    yaw: 1.5981
    half: [0.239, 0.239, 0.532]
  - category: tv stand
    color: red
    centre: [2.189, -1.504]
    yaw: 3.1416
    half: [0.241, 0.749, 0.561]
  - category: table
    color: yellow
    centre: [0.343, 0.758]
    yaw: 4.7904
    half: [0.379, 0.568, 0.355]
  - category: bookshelf
    color: white
    centre: [2.241, 1.122]
    yaw: 3.1416
    half: [0.189, 0.485, 0.97]
  - category: armchair
    color: blue
    centre: [-1.291, -2.055]
    yaw: 1.5708
    half: [0.375, 0.399, 0.399]
  person:
    start: [-0.908, 0.167]
    heading: -1.3709
    shirt: red
    speed: 0.436
  distractors:
  - start: [1.082, -0.291]
    heading: 2.8947
    shirt: white
    speed: 0.403
  - start: [1.356, 1.636]
    heading: 2.6954
    shirt: black
    speed: 0.455
  walk_points:
  - [1.339, -0.873]
  - [-1.182, 1.59]
  - [1.315, 1.509]
- id: tracking-s31000-0073
  kind: tracking
  seed: 218989550
  instruction: go after the person in the black shirt and keep them in sight
  start: [-1.184, 1.354, -0.9938]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.956, 1.373]
    yaw: 3.1416
    half: [0.474, 1.001, 0.448]
  - category: bookshelf
    color: black
    centre: [-2.263, 1.628]
    half: [0.167, 0.428, 0.857]
  - category: plant
    color: white
    centre: [-1.095, -0.812]
    yaw: 4.7715
    half: [0.227, 0.227, 0.505]
  - category: lamp
    color: purple
    centre: [-1.086, -1.697]
    yaw: 2.8736
    half: [0.218, 0.218, 0.871]
  - category: tv stand
    color: brown
    centre: [-2.206, -1.54]
    half: [0.224, 0.698, 0.523]
  - category: table
    color: brown
    centre: [0.287, 1.589]
    yaw: 3.3035
    half: [0.427, 0.64, 0.4]
  person:
    start: [-0.277, -0.025]
    heading: -0.989
    shirt: black
    speed: 0.477
  distractors:
  - start: [1.52, -1.242]
    heading: 0.4052
    shirt: red
    speed: 0.417
  walk_points:
  - [-1.896, 0.656]
  - [0.282, 0.281]
  - [1.561, -1.809]
- id: tracking-s31000-0074
  kind: tracking
  seed: 1853558346
  instruction: keep following the person in brown
  start: [1.769, 1.834, -1.9401]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.025, -0.401]
    half: [0.405, 0.856, 0.383]
  - category: plant
    color: red
    centre: [-0.152, -0.498]
    yaw: 3.4308
    half: [0.219, 0.219, 0.486]
  - category: lamp
    color: white
    centre: [-1.567, -2.244]
    yaw: 1.5708
    half: [0.186, 0.186, 0.743]
  - category: tv stand
    color: green
    centre: [0.856, -2.189]
    yaw: 1.5708
    half: [0.241, 0.75, 0.563]
  person:
    start: [1.005, 0.057]
    heading: -1.9767
    shirt: brown
    speed: 0.486
  distractors:
  - start: [-0.496, -1.446]
    heading: -0.1197
    shirt: yellow
    speed: 0.416
  walk_points:
  - [-1.21, 1.849]
  - [1.739, 0.291]
  - [-0.961, -1.249]
- id: tracking-s31000-0075
  kind: tracking
  seed: 860138297
  instruction: stay behind the person in the brown shirt and follow them
  start: [-1.399, 0.368, 0.0383]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.417, 1.968]
    yaw: -1.5708
    half: [0.462, 0.976, 0.436]
  - category: armchair
    color: white
    centre: [-1.426, -2.027]
    yaw: 1.5708
    half: [0.403, 0.428, 0.428]
  - category: tv stand
    color: brown
    centre: [0.095, -2.203]
    yaw: 1.5708
    half: [0.227, 0.708, 0.531]
  - category: plant
    color: purple
    centre: [0.513, -0.632]
    yaw: 2.9358
    half: [0.223, 0.223, 0.495]
  person:
    start: [0.591, 0.456]
    heading: 0.0443
    shirt: brown
    speed: 0.478
  distractors:
  - start: [-0.306, -0.786]
    heading: 1.8503
    shirt: green
    speed: 0.437
  - start: [-1.934, -1.148]
    heading: 1.004
    shirt: orange
    speed: 0.472
  walk_points:
  - [-1.367, -0.566]
  - [1.568, -1.286]
  - [1.255, 0.908]
- id: tracking-s31000-0076
  kind: tracking
  seed: 1449346538
  instruction: follow the person in the yellow shirt
  start: [1.007, -1.539, 1.5169]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.204, 1.985]
    yaw: -1.5708
    half: [0.445, 0.939, 0.42]
  - category: tv stand
    color: brown
    centre: [2.225, 0.239]
    yaw: 3.1416
    half: [0.205, 0.639, 0.479]
  - category: armchair
    color: brown
    centre: [-1.999, 1.972]
    half: [0.431, 0.458, 0.458]
  - category: plant
    color: red
    centre: [-2.224, 1.171]
    half: [0.206, 0.206, 0.458]
  - category: table
    color: green
    centre: [-0.814, -0.086]
    yaw: -0.0347
    half: [0.422, 0.633, 0.396]
  - category: lamp
    color: red
    centre: [-2.213, 0.151]
    half: [0.217, 0.217, 0.867]
  person:
    start: [0.826, 0.102]
    heading: 1.6811
    shirt: yellow
    speed: 0.496
  distractors:
  - start: [-1.292, -1.653]
    heading: -1.3428
    shirt: red
    speed: 0.446
  - start: [-0.326, 1.282]
    heading: -2.0763
    shirt: black
    speed: 0.401
  walk_points:
  - [1.344, -0.28]
  - [-0.498, 1.353]
  - [-1.863, -0.998]
- id: tracking-s31000-0077
  kind: tracking
  seed: 439807548
  instruction: keep following the person in blue
  start: [-1.643, 1.399, -1.043]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.348, 1.939]
    yaw: -1.5708
    half: [0.491, 1.036, 0.464]
  - category: table
    color: green
    centre: [0.87, 0.032]
    yaw: 3.5269
    half: [0.414, 0.621, 0.388]
  - category: plant
    color: black
    centre: [-0.324, 1.003]
    yaw: 4.7616
    half: [0.224, 0.224, 0.498]
  - category: lamp
    color: blue
    centre: [0.223, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.844]
  - category: bookshelf
    color: brown
    centre: [2.256, 1.433]
    yaw: 3.1416
    half: [0.174, 0.448, 0.896]
  person:
    start: [-0.833, -0.525]
    heading: -1.1725
    shirt: blue
    speed: 0.426
  distractors:
  - start: [1.406, -1.313]
    heading: -2.0523
    shirt: red
    speed: 0.446
  walk_points:
  - [-1.385, 0.359]
  - [-1.194, -1.77]
  - [1.624, -1.618]
- id: tracking-s31000-0078
  kind: tracking
  seed: 1726504177
  instruction: follow the person in the black shirt
  start: [-0.675, 0.674, -1.5201]
  obstacles:
  - category: sofa
    color: black
    centre: [1.993, 0.759]
    yaw: 3.1416
    half: [0.437, 0.922, 0.412]
  - category: lamp
    color: green
    centre: [-0.1, -2.218]
    yaw: 1.5708
    half: [0.212, 0.212, 0.846]
  - category: tv stand
    color: purple
    centre: [-2.217, -0.396]
    half: [0.213, 0.663, 0.497]
  - category: plant
    color: green
    centre: [-1.572, 1.795]
    yaw: 3.3547
    half: [0.216, 0.216, 0.479]
  person:
    start: [-0.483, -0.929]
    heading: -1.4518
    shirt: black
    speed: 0.408
  distractors:
  - start: [0.976, 1.433]
    heading: -2.9822
    shirt: white
    speed: 0.424
  walk_points:
  - [0.988, 1.672]
  - [-1.247, 0.635]
  - [-1.366, -1.492]
- id: tracking-s31000-0079
  kind: tracking
  seed: 275139112
  instruction: follow the person in the orange shirt
  start: [1.448, -1.909, 2.5039]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.948, 0.435]
    half: [0.482, 1.017, 0.455]
  - category: bookshelf
    color: orange
    centre: [-1.725, 2.267]
    yaw: -1.5708
    half: [0.163, 0.42, 0.84]
  - category: plant
    color: black
    centre: [0.129, 0.963]
    yaw: 1.3448
    half: [0.203, 0.203, 0.451]
  - category: table
    color: black
    centre: [1.557, 0.407]
    yaw: 0.3034
    half: [0.363, 0.545, 0.34]
  - category: lamp
    color: brown
    centre: [0.495, 2.213]
    yaw: -1.5708
    half: [0.217, 0.217, 0.87]
  person:
    start: [-0.252, -0.663]
    heading: 2.509
    shirt: orange
    speed: 0.429
  distractors:
  - start: [-1.834, -1.923]
    heading: -0.5762
    shirt: yellow
    speed: 0.427
  - start: [-0.509, 1.645]
    heading: -0.3972
    shirt: brown
    speed: 0.408
  walk_points:
  - [0.733, -0.689]
  - [-0.711, 1.839]
  - [-1.825, -1.301]
- id: tracking-s31000-0080
  kind: tracking
  seed: 1439664274
  instruction: stay behind the person in the brown shirt and follow them
  start: [1.747, -1.291, -2.9597]
  obstacles:
  - category: sofa
    color: green
    centre: [0.704, 2.012]
    yaw: -1.5708
    half: [0.418, 0.882, 0.395]
  - category: lamp
    color: brown
    centre: [-0.586, -0.105]
    yaw: 3.1205
    half: [0.197, 0.197, 0.789]
  - category: armchair
    color: yellow
    centre: [0.685, -0.038]
    yaw: 3.3574
    half: [0.439, 0.466, 0.466]
  - category: plant
    color: red
    centre: [0.091, -2.208]
    yaw: 1.5708
    half: [0.222, 0.222, 0.494]
  person:
    start: [-0.192, -1.373]
    heading: -3.0993
    shirt: brown
    speed: 0.48
  distractors:
  - start: [-1.041, 0.57]
    heading: 3.0453
    shirt: yellow
    speed: 0.431
  - start: [-1.902, -1.566]
    heading: -1.5219
    shirt: white
    speed: 0.446
  walk_points:
  - [0.982, -1.587]
  - [-1.287, -1.866]
  - [-0.851, 0.845]
  - [1.582, 0.892]
- id: tracking-s31000-0081
  kind: tracking
  seed: 1222021470
  instruction: keep following the person in orange
  start: [-0.763, 1.729, -0.5321]
  obstacles:
  - category: sofa
    color: white
    centre: [2.004, -1.323]
    yaw: 3.1416
    half: [0.426, 0.898, 0.402]
  - category: lamp
    color: brown
    centre: [2.226, 1.379]
    yaw: 3.1416
    half: [0.204, 0.204, 0.817]
  - category: armchair
    color: black
    centre: [-1.052, -2.04]
    yaw: 1.5708
    half: [0.39, 0.414, 0.414]
  - category: plant
    color: orange
    centre: [-2.206, 2.019]
    half: [0.224, 0.224, 0.499]
  - category: bookshelf
    color: black
    centre: [0.453, 2.238]
    yaw: -1.5708
    half: [0.192, 0.493, 0.986]
  person:
    start: [0.516, 0.715]
    heading: -0.6707
    shirt: orange
    speed: 0.499
  distractors:
  - start: [1.547, 1.864]
    heading: 1.8382
    shirt: blue
    speed: 0.407
  - start: [-1.259, -1.133]
    heading: 0.0939
    shirt: white
    speed: 0.477
  walk_points:
  - [1.677, 0.603]
  - [-1.59, -0.756]
  - [0.888, -1.758]
- id: tracking-s31000-0082
  kind: tracking
  seed: 2138886094
  instruction: keep following the person in purple
  start: [0.427, -1.834, 2.4394]
  obstacles:
  - category: sofa
    color: red
    centre: [1.321, 2.013]
    yaw: -1.5708
    half: [0.417, 0.88, 0.393]
  - category: bookshelf
    color: orange
    centre: [1.888, -2.241]
    yaw: 1.5708
    half: [0.189, 0.486, 0.972]
  - category: table
    color: orange
    centre: [0.65, 0.692]
    yaw: 0.1303
    half: [0.401, 0.602, 0.376]
  - category: armchair
    color: green
    centre: [-1.412, -2.041]
    yaw: 1.5708
    half: [0.389, 0.413, 0.413]
  - category: lamp
    color: green
    centre: [-2.239, 0.17]
    half: [0.191, 0.191, 0.762]
  - category: tv stand
    color: orange
    centre: [-2.212, -1.198]
    half: [0.218, 0.677, 0.508]
  person:
    start: [-0.872, -0.652]
    heading: 2.4033
    shirt: purple
    speed: 0.451
  distractors:
  - start: [-0.848, 1.799]
    heading: -2.8861
    shirt: yellow
    speed: 0.447
  - start: [1.685, -0.123]
    heading: -0.5818
    shirt: red
    speed: 0.425
  walk_points:
  - [-1.362, 0.084]
  - [1.455, -0.785]
  - [-0.241, 1.865]
  - [-0.363, -1.881]
- id: tracking-s31000-0083
  kind: tracking
  seed: 933458382
  instruction: follow the person in the grey shirt
  start: [-1.807, 1.286, -0.7633]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.235, 2.0]
    yaw: -1.5708
    half: [0.43, 0.907, 0.406]
  - category: table
    color: blue
    centre: [0.24, -1.036]
    yaw: 1.8462
    half: [0.39, 0.584, 0.365]
  - category: tv stand
    color: grey
    centre: [-2.21, -0.942]
    half: [0.22, 0.686, 0.514]
  - category: lamp
    color: grey
    centre: [2.246, -1.513]
    yaw: 3.1416
    half: [0.184, 0.184, 0.735]
  - category: armchair
    color: grey
    centre: [-0.21, -2.058]
    yaw: 1.5708
    half: [0.372, 0.395, 0.395]
  person:
    start: [-0.572, 0.266]
    heading: -0.6904
    shirt: grey
    speed: 0.427
  distractors:
  - start: [-1.196, -1.238]
    heading: -1.5732
    shirt: black
    speed: 0.495
  walk_points:
  - [0.267, 0.285]
  - [-1.892, 1.096]
  - [1.402, -1.56]
- id: tracking-s31000-0084
  kind: tracking
  seed: 656841494
  instruction: keep following the person in brown
  start: [1.177, 1.054, -2.9313]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.759, -2.004]
    yaw: 1.5708
    half: [0.426, 0.9, 0.402]
  - category: tv stand
    color: green
    centre: [2.195, 1.699]
    yaw: 3.1416
    half: [0.235, 0.731, 0.548]
  - category: plant
    color: white
    centre: [-0.249, 2.193]
    yaw: -1.5708
    half: [0.237, 0.237, 0.526]
  - category: table
    color: brown
    centre: [-0.593, -0.818]
    yaw: 1.3769
    half: [0.431, 0.646, 0.404]
  - category: lamp
    color: orange
    centre: [1.878, 0.283]
    yaw: 3.0819
    half: [0.218, 0.218, 0.874]
  - category: bookshelf
    color: orange
    centre: [2.257, -1.927]
    yaw: 3.1416
    half: [0.173, 0.445, 0.89]
  person:
    start: [-0.657, 0.722]
    heading: -2.963
    shirt: brown
    speed: 0.457
  distractors:
  - start: [-1.663, -1.805]
    heading: 1.5094
    shirt: red
    speed: 0.492
  - start: [0.939, -0.592]
    heading: 1.2773
    shirt: orange
    speed: 0.405
  walk_points:
  - [-1.058, 1.064]
  - [1.191, -0.666]
  - [1.079, 1.512]
- id: tracking-s31000-0085
  kind: tracking
  seed: 911699574
  instruction: stay behind the person in the red shirt and follow them
  start: [0.032, -1.606, 1.5214]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.951, 0.897]
    yaw: 3.1416
    half: [0.479, 1.011, 0.452]
  - category: tv stand
    color: orange
    centre: [-2.222, -0.451]
    half: [0.208, 0.648, 0.486]
  - category: table
    color: red
    centre: [-1.162, -0.471]
    yaw: 3.1061
    half: [0.432, 0.647, 0.405]
  - category: lamp
    color: white
    centre: [-2.059, 2.222]
    yaw: -1.5708
    half: [0.208, 0.208, 0.832]
  - category: plant
    color: brown
    centre: [-0.342, 2.201]
    yaw: -1.5708
    half: [0.229, 0.229, 0.51]
  - category: bookshelf
    color: yellow
    centre: [1.556, 2.27]
    yaw: -1.5708
    half: [0.16, 0.411, 0.823]
  person:
    start: [-0.017, 0.211]
    heading: 1.5976
    shirt: red
    speed: 0.472
  distractors:
  - start: [0.427, 1.82]
    heading: -0.8551
    shirt: yellow
    speed: 0.449
  - start: [1.936, -1.224]
    heading: 0.6772
    shirt: purple
    speed: 0.413
  walk_points:
  - [1.413, -1.18]
  - [-1.206, 1.464]
  - [-1.255, -1.747]
  - [0.893, 0.872]
- id: tracking-s31000-0086
  kind: tracking
  seed: 267774738
  instruction: keep following the person in brown
  start: [-0.458, -1.879, 1.0087]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.983, 1.147]
    half: [0.447, 0.944, 0.422]
  - category: lamp
    color: purple
    centre: [1.573, -1.005]
    yaw: 1.7219
    half: [0.215, 0.215, 0.86]
  - category: armchair
    color: blue
    centre: [-2.004, -1.741]
    half: [0.426, 0.453, 0.453]
  - category: tv stand
    color: brown
    centre: [2.196, 1.212]
    yaw: 3.1416
    half: [0.234, 0.729, 0.547]
  - category: table
    color: white
    centre: [-0.867, 0.982]
    yaw: 2.975
    half: [0.389, 0.584, 0.365]
  - category: bookshelf
    color: grey
    centre: [2.25, -0.553]
    yaw: 3.1416
    half: [0.18, 0.463, 0.926]
  person:
    start: [0.365, -0.299]
    heading: 1.0905
    shirt: brown
    speed: 0.463
  distractors:
  - start: [-1.684, -0.528]
    heading: -2.3393
    shirt: orange
    speed: 0.411
  walk_points:
  - [-0.816, -0.275]
  - [1.459, -0.064]
  - [0.298, 1.706]
- id: tracking-s31000-0087
  kind: tracking
  seed: 258964828
  instruction: follow the person wearing the orange shirt
  start: [1.86, 0.537, -3.143]
  obstacles:
  - category: sofa
    color: black
    centre: [1.993, -1.023]
    yaw: 3.1416
    half: [0.437, 0.923, 0.413]
  - category: armchair
    color: blue
    centre: [-1.787, -2.003]
    yaw: 1.5708
    half: [0.427, 0.454, 0.454]
  - category: table
    color: grey
    centre: [-0.091, -1.02]
    yaw: 3.4952
    half: [0.432, 0.648, 0.405]
  - category: bookshelf
    color: yellow
    centre: [0.397, 2.268]
    yaw: -1.5708
    half: [0.162, 0.416, 0.832]
  - category: tv stand
    color: white
    centre: [-0.139, -2.218]
    yaw: 1.5708
    half: [0.212, 0.659, 0.495]
  - category: plant
    color: green
    centre: [0.043, 1.458]
    yaw: 0.3036
    half: [0.232, 0.232, 0.515]
  person:
    start: [0.194, 0.284]
    heading: -2.9912
    shirt: orange
    speed: 0.471
  distractors:
  - start: [-1.391, -0.396]
    heading: 0.9991
    shirt: yellow
    speed: 0.428
  walk_points:
  - [-0.775, 1.072]
  - [0.967, -1.004]
  - [-1.728, -0.947]
  - [1.388, 1.172]
- id: tracking-s31000-0088
  kind: tracking
  seed: 737233870
  instruction: track the person wearing a red top
  start: [1.02, -1.23, 2.1344]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.97, 0.159]
    yaw: 3.1416
    half: [0.46, 0.97, 0.434]
  - category: plant
    color: black
    centre: [1.203, 1.681]
    yaw: 3.1232
    half: [0.239, 0.239, 0.531]
  - category: armchair
    color: yellow
    centre: [-1.589, 0.15]
    yaw: 1.4252
    half: [0.392, 0.417, 0.417]
  - category: tv stand
    color: red
    centre: [1.618, -2.214]
    yaw: 1.5708
    half: [0.216, 0.672, 0.504]
  - category: bookshelf
    color: grey
    centre: [-2.239, 1.385]
    half: [0.191, 0.491, 0.983]
  person:
    start: [0.246, 0.538]
    heading: 1.9836
    shirt: red
    speed: 0.427
  distractors:
  - start: [-1.353, -1.266]
    heading: 0.7349
    shirt: white
    speed: 0.466
  walk_points:
  - [-1.04, -1.153]
  - [0.625, 0.297]
  - [-1.408, 1.312]
- id: tracking-s31000-0089
  kind: tracking
  seed: 1471233627
  instruction: stay behind the person in the brown shirt and follow them
  start: [1.93, 1.475, -3.0293]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.777, -1.989]
    yaw: 1.5708
    half: [0.441, 0.93, 0.416]
  - category: tv stand
    color: white
    centre: [0.692, 2.204]
    yaw: -1.5708
    half: [0.226, 0.703, 0.528]
  - category: plant
    color: blue
    centre: [-0.603, -0.154]
    yaw: -0.1173
    half: [0.229, 0.229, 0.508]
  - category: bookshelf
    color: green
    centre: [-2.27, -0.998]
    half: [0.16, 0.412, 0.824]
  - category: lamp
    color: grey
    centre: [-1.423, 2.232]
    yaw: -1.5708
    half: [0.198, 0.198, 0.794]
  person:
    start: [0.065, 1.06]
    heading: -2.9227
    shirt: brown
    speed: 0.463
  distractors:
  - start: [-1.42, -0.758]
    heading: -2.0613
    shirt: purple
    speed: 0.459
  - start: [1.309, -0.105]
    heading: 1.5812
    shirt: grey
    speed: 0.431
  walk_points:
  - [1.587, -0.117]
  - [0.02, 1.336]
  - [-1.567, -0.121]
- id: tracking-s31000-0090
  kind: tracking
  seed: 977402062
  instruction: follow the person wearing the red shirt
  start: [1.423, 0.309, -2.4641]
  obstacles:
  - category: sofa
    color: green
    centre: [-2.016, -0.303]
    half: [0.414, 0.874, 0.391]
  - category: armchair
    color: blue
    centre: [-1.241, 2.018]
    yaw: -1.5708
    half: [0.412, 0.438, 0.438]
  - category: table
    color: red
    centre: [-0.045, 1.063]
    yaw: 0.3758
    half: [0.373, 0.559, 0.349]
  - category: lamp
    color: blue
    centre: [-0.018, 2.247]
    yaw: -1.5708
    half: [0.183, 0.183, 0.731]
  - category: plant
    color: red
    centre: [2.212, 1.944]
    yaw: 3.1416
    half: [0.218, 0.218, 0.485]
  person:
    start: [0.14, -0.742]
    heading: -2.4553
    shirt: red
    speed: 0.484
  distractors:
  - start: [-0.999, -1.755]
    heading: 2.2296
    shirt: green
    speed: 0.433
  walk_points:
  - [1.638, -0.136]
  - [-1.168, -1.706]
  - [-0.815, 0.37]
  - [0.835, 1.824]
- id: tracking-s31000-0091
  kind: tracking
  seed: 1459868662
  instruction: stay behind the person in the grey shirt and follow them
  start: [-1.937, 0.811, -0.9329]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.208, 1.948]
    yaw: -1.5708
    half: [0.482, 1.018, 0.456]
  - category: bookshelf
    color: grey
    centre: [-2.259, -0.464]
    half: [0.171, 0.44, 0.879]
  - category: plant
    color: white
    centre: [-0.178, 0.352]
    yaw: 0.3223
    half: [0.244, 0.244, 0.543]
  - category: tv stand
    color: blue
    centre: [-0.852, -2.183]
    yaw: 1.5708
    half: [0.247, 0.768, 0.576]
  - category: armchair
    color: red
    centre: [2.032, 0.629]
    yaw: 3.1416
    half: [0.398, 0.423, 0.423]
  person:
    start: [-0.984, -0.626]
    heading: -0.9852
    shirt: grey
    speed: 0.411
  distractors:
  - start: [1.052, 1.749]
    heading: 1.786
    shirt: black
    speed: 0.418
  walk_points:
  - [-0.116, -1.114]
  - [0.43, 1.381]
  - [-1.835, 0.563]
  - [1.859, -1.886]
- id: tracking-s31000-0092
  kind: tracking
  seed: 1196538228
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [1.61, -0.739, 2.5846]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.69, -1.951]
    yaw: 1.5708
    half: [0.479, 1.012, 0.453]
  - category: table
    color: purple
    centre: [-1.548, -0.33]
    yaw: 4.6088
    half: [0.407, 0.611, 0.382]
  - category: armchair
    color: brown
    centre: [0.792, 2.008]
    yaw: -1.5708
    half: [0.422, 0.448, 0.448]
  - category: bookshelf
    color: purple
    centre: [-1.362, 2.271]
    yaw: -1.5708
    half: [0.159, 0.408, 0.816]
  person:
    start: [-0.152, 0.038]
    heading: 2.7261
    shirt: yellow
    speed: 0.432
  distractors:
  - start: [-1.484, 1.106]
    heading: 1.3817
    shirt: orange
    speed: 0.486
  - start: [1.876, 0.861]
    heading: 0.2867
    shirt: red
    speed: 0.463
  walk_points:
  - [1.667, 0.939]
  - [-1.188, 0.892]
  - [0.409, -0.862]
- id: tracking-s31000-0093
  kind: tracking
  seed: 301849652
  instruction: keep following the person in black
  start: [1.735, 1.704, -2.8269]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.021, 2.005]
    yaw: -1.5708
    half: [0.425, 0.897, 0.401]
  - category: lamp
    color: green
    centre: [-1.786, -1.604]
    yaw: 2.8958
    half: [0.212, 0.212, 0.849]
  - category: bookshelf
    color: white
    centre: [0.599, -2.258]
    yaw: 1.5708
    half: [0.172, 0.441, 0.882]
  - category: table
    color: red
    centre: [0.001, -0.21]
    yaw: 1.8371
    half: [0.413, 0.62, 0.387]
  - category: tv stand
    color: brown
    centre: [2.22, -0.765]
    yaw: 3.1416
    half: [0.21, 0.652, 0.489]
  - category: armchair
    color: white
    centre: [-0.887, -2.052]
    yaw: 1.5708
    half: [0.378, 0.402, 0.402]
  person:
    start: [0.008, 1.019]
    heading: -2.7641
    shirt: black
    speed: 0.457
  distractors:
  - start: [-1.387, 0.093]
    heading: -3.1129
    shirt: yellow
    speed: 0.413
  walk_points:
  - [-1.741, 0.843]
  - [0.473, -1.381]
  - [1.339, 0.674]
- id: tracking-s31000-0094
  kind: tracking
  seed: 1616144273
  instruction: stay behind the person in the purple shirt and follow them
  start: [-1.782, 0.256, 0.0903]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.193, 1.946]
    yaw: -1.5708
    half: [0.484, 1.022, 0.457]
  - category: bookshelf
    color: white
    centre: [0.931, -2.266]
    yaw: 1.5708
    half: [0.164, 0.421, 0.842]
  - category: plant
    color: white
    centre: [-2.188, -1.441]
    half: [0.242, 0.242, 0.537]
  - category: table
    color: black
    centre: [0.076, -1.132]
    yaw: 0.3473
    half: [0.383, 0.575, 0.359]
  - category: lamp
    color: purple
    centre: [2.237, 1.214]
    yaw: 3.1416
    half: [0.193, 0.193, 0.77]
  - category: armchair
    color: blue
    centre: [-1.517, 2.017]
    yaw: -1.5708
    half: [0.413, 0.438, 0.438]
  person:
    start: [0.228, 0.304]
    heading: 0.024
    shirt: purple
    speed: 0.466
  distractors:
  - start: [1.459, -1.384]
    heading: 2.3744
    shirt: blue
    speed: 0.401
  walk_points:
  - [-1.172, -1.267]
  - [1.19, 0.453]
  - [-1.789, 0.887]
- id: tracking-s31000-0095
  kind: tracking
  seed: 400518783
  instruction: follow the person in the black shirt
  start: [-1.122, 1.047, 0.0375]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.036, 1.999]
    yaw: -1.5708
    half: [0.431, 0.909, 0.407]
  - category: armchair
    color: black
    centre: [-0.14, -1.617]
    yaw: 4.8335
    half: [0.437, 0.465, 0.465]
  - category: plant
    color: black
    centre: [0.609, -0.046]
    yaw: -0.0068
    half: [0.219, 0.219, 0.487]
  - category: tv stand
    color: yellow
    centre: [-1.105, 2.218]
    yaw: -1.5708
    half: [0.212, 0.661, 0.496]
  - category: bookshelf
    color: yellow
    centre: [-2.261, -1.399]
    half: [0.169, 0.435, 0.871]
  - category: lamp
    color: orange
    centre: [2.225, 1.189]
    yaw: 3.1416
    half: [0.205, 0.205, 0.821]
  person:
    start: [0.723, 0.898]
    heading: -0.0806
    shirt: black
    speed: 0.461
  distractors:
  - start: [1.576, -1.507]
    heading: 2.3581
    shirt: white
    speed: 0.489
  - start: [-1.352, -0.602]
    heading: 0.0903
    shirt: brown
    speed: 0.431
  walk_points:
  - [-1.876, 1.336]
  - [1.196, -1.647]
  - [0.551, 0.772]
- id: tracking-s31000-0096
  kind: tracking
  seed: 499947274
  instruction: follow the person in the blue shirt
  start: [-1.065, -1.859, 1.4922]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.962, -0.088]
    half: [0.468, 0.988, 0.442]
  - category: table
    color: black
    centre: [1.13, -1.706]
    yaw: 4.5101
    half: [0.385, 0.577, 0.361]
  - category: lamp
    color: green
    centre: [1.595, 0.347]
    yaw: 1.4603
    half: [0.182, 0.182, 0.728]
  - category: tv stand
    color: green
    centre: [0.067, 2.225]
    yaw: -1.5708
    half: [0.205, 0.638, 0.479]
  - category: plant
    color: green
    centre: [1.311, -0.919]
    yaw: -0.0387
    half: [0.235, 0.235, 0.522]
  person:
    start: [-0.636, -0.293]
    heading: 1.3035
    shirt: blue
    speed: 0.453
  distractors:
  - start: [1.231, 1.611]
    heading: 2.3867
    shirt: brown
    speed: 0.432
  - start: [-0.866, 1.519]
    heading: 1.7857
    shirt: orange
    speed: 0.414
  walk_points:
  - [-0.213, 0.105]
  - [-1.163, -1.881]
  - [1.884, 1.204]
  - [-1.632, 1.677]
- id: tracking-s31000-0097
  kind: tracking
  seed: 1550295117
  instruction: go after the person in the white shirt and keep them in sight
  start: [1.615, -0.965, 2.5836]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.991, 0.878]
    half: [0.439, 0.926, 0.414]
  - category: bookshelf
    color: red
    centre: [0.213, 2.25]
    yaw: -1.5708
    half: [0.18, 0.463, 0.926]
  - category: lamp
    color: yellow
    centre: [-2.233, -1.757]
    half: [0.197, 0.197, 0.786]
  - category: tv stand
    color: black
    centre: [0.177, -2.186]
    yaw: 1.5708
    half: [0.244, 0.759, 0.57]
  person:
    start: [0.104, -0.273]
    heading: 2.7119
    shirt: white
    speed: 0.479
  distractors:
  - start: [0.956, 0.971]
    heading: -0.8393
    shirt: purple
    speed: 0.461
  - start: [-1.57, -0.568]
    heading: 1.6181
    shirt: yellow
    speed: 0.424
  walk_points:
  - [1.832, -1.091]
  - [-0.707, -0.541]
  - [1.276, 1.315]
  - [-0.855, 1.66]
- id: tracking-s31000-0098
  kind: tracking
  seed: 1448022187
  instruction: go after the person in the red shirt and keep them in sight
  start: [-1.204, 1.537, -0.0377]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.968, -0.304]
    half: [0.462, 0.975, 0.436]
  - category: tv stand
    color: black
    centre: [2.206, -0.115]
    yaw: 3.1416
    half: [0.224, 0.697, 0.523]
  - category: plant
    color: orange
    centre: [-1.075, -2.226]
    yaw: 1.5708
    half: [0.204, 0.204, 0.453]
  - category: table
    color: yellow
    centre: [-0.16, -1.258]
    yaw: 3.4351
    half: [0.384, 0.576, 0.36]
  - category: armchair
    color: brown
    centre: [-0.007, 0.33]
    yaw: 2.7599
    half: [0.424, 0.45, 0.45]
  - category: lamp
    color: brown
    centre: [2.247, -2.232]
    yaw: 3.1416
    half: [0.183, 0.183, 0.73]
  person:
    start: [0.638, 1.42]
    heading: -0.0632
    shirt: red
    speed: 0.491
  distractors:
  - start: [1.814, -1.443]
    heading: 2.4339
    shirt: grey
    speed: 0.465
  walk_points:
  - [1.465, 1.026]
  - [1.166, -1.434]
  - [-1.321, 1.817]
- id: tracking-s31000-0099
  kind: tracking
  seed: 368178464
  instruction: follow the person in the yellow shirt
  start: [-1.611, 0.143, 0.8943]
  obstacles:
  - category: sofa
    color: red
    centre: [0.233, -1.996]
    yaw: 1.5708
    half: [0.434, 0.916, 0.41]
  - category: plant
    color: black
    centre: [-2.209, 0.818]
    half: [0.221, 0.221, 0.492]
  - category: table
    color: orange
    centre: [1.531, 0.146]
    yaw: 1.637
    half: [0.432, 0.648, 0.405]
  - category: lamp
    color: grey
    centre: [-0.37, 2.227]
    yaw: -1.5708
    half: [0.203, 0.203, 0.811]
  - category: bookshelf
    color: purple
    centre: [1.091, 2.272]
    yaw: -1.5708
    half: [0.158, 0.405, 0.81]
  - category: tv stand
    color: blue
    centre: [-2.22, -1.615]
    half: [0.21, 0.653, 0.49]
  person:
    start: [-0.483, 1.329]
    heading: 0.8107
    shirt: yellow
    speed: 0.441
  distractors:
  - start: [1.018, 1.538]
    heading: -2.2715
    shirt: green
    speed: 0.496
  - start: [-0.293, -0.606]
    heading: 2.8164
    shirt: brown
    speed: 0.463
  walk_points:
  - [-0.296, 0.635]
  - [1.666, -1.16]
  - [-1.241, -1.303]
  - [1.732, 1.58]
- id: tracking-s31000-0100
  kind: tracking
  seed: 1820651915
  instruction: stay behind the person in the yellow shirt and follow them
  start: [-0.945, -1.524, 0.9082]
  obstacles:
  - category: sofa
    color: white
    centre: [1.392, -1.952]
    yaw: 1.5708
    half: [0.478, 1.01, 0.452]
  - category: table
    color: purple
    centre: [-1.367, 0.654]
    yaw: 4.8332
    half: [0.425, 0.637, 0.398]
  - category: tv stand
    color: brown
    centre: [-2.225, -1.567]
    half: [0.205, 0.638, 0.478]
  - category: armchair
    color: orange
    centre: [-0.146, 1.999]
    yaw: -1.5708
    half: [0.431, 0.457, 0.457]
  person:
    start: [0.235, -0.23]
    heading: 0.8313
    shirt: yellow
    speed: 0.44
  distractors:
  - start: [1.802, 0.97]
    heading: 0.3923
    shirt: purple
    speed: 0.426
  walk_points:
  - [-0.601, -0.587]
  - [1.597, -0.773]
  - [1.559, 1.765]
- id: tracking-s31000-0101
  kind: tracking
  seed: 784282909
  instruction: stay behind the person in the purple shirt and follow them
  start: [1.546, 1.284, -2.6837]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.018, -0.26]
    yaw: 3.1416
    half: [0.412, 0.869, 0.389]
  - category: bookshelf
    color: yellow
    centre: [1.246, 2.271]
    yaw: -1.5708
    half: [0.159, 0.408, 0.816]
  - category: tv stand
    color: grey
    centre: [-2.212, 1.752]
    half: [0.218, 0.678, 0.508]
  - category: plant
    color: brown
    centre: [-2.199, -0.952]
    half: [0.231, 0.231, 0.513]
  - category: armchair
    color: orange
    centre: [-1.997, 0.11]
    half: [0.433, 0.46, 0.46]
  - category: table
    color: white
    centre: [0.242, -1.192]
    yaw: 3.4733
    half: [0.393, 0.589, 0.368]
  person:
    start: [-0.021, 0.387]
    heading: -2.6218
    shirt: purple
    speed: 0.492
  distractors:
  - start: [-1.368, 1.791]
    heading: -0.6691
    shirt: brown
    speed: 0.439
  walk_points:
  - [1.812, 1.465]
  - [-0.585, 0.002]
  - [-1.879, -1.716]
- id: tracking-s31000-0102
  kind: tracking
  seed: 1534113607
  instruction: follow the person in the green shirt
  start: [-1.333, -1.247, 0.6612]
  obstacles:
  - category: sofa
    color: black
    centre: [1.938, -1.078]
    yaw: 3.1416
    half: [0.492, 1.038, 0.464]
  - category: table
    color: yellow
    centre: [-0.319, 1.667]
    yaw: 5.0497
    half: [0.415, 0.622, 0.389]
  - category: bookshelf
    color: blue
    centre: [0.559, -2.253]
    yaw: 1.5708
    half: [0.177, 0.456, 0.912]
  - category: lamp
    color: grey
    centre: [1.992, 0.503]
    yaw: 1.226
    half: [0.217, 0.217, 0.869]
  - category: tv stand
    color: black
    centre: [-2.187, -0.105]
    half: [0.243, 0.757, 0.568]
  person:
    start: [-0.075, 0.178]
    heading: 0.8474
    shirt: green
    speed: 0.437
  distractors:
  - start: [1.475, 1.252]
    heading: 3.0813
    shirt: white
    speed: 0.499
  - start: [-1.889, 1.397]
    heading: -0.3509
    shirt: orange
    speed: 0.431
  walk_points:
  - [0.207, 0.413]
  - [1.896, 1.858]
  - [-1.679, -1.628]
- id: tracking-s31000-0103
  kind: tracking
  seed: 1185640246
  instruction: stay behind the person in the purple shirt and follow them
  start: [0.996, -1.542, 1.9884]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.992, -1.24]
    half: [0.438, 0.924, 0.413]
  - category: plant
    color: purple
    centre: [-2.222, 1.917]
    half: [0.208, 0.208, 0.463]
  - category: bookshelf
    color: green
    centre: [-0.5, 2.239]
    yaw: -1.5708
    half: [0.191, 0.491, 0.982]
  - category: armchair
    color: brown
    centre: [1.562, 2.001]
    yaw: -1.5708
    half: [0.429, 0.456, 0.456]
  person:
    start: [0.235, 0.382]
    heading: 1.9475
    shirt: purple
    speed: 0.476
  distractors:
  - start: [-1.877, 0.866]
    heading: 2.9048
    shirt: grey
    speed: 0.465
  walk_points:
  - [-0.189, 0.275]
  - [1.855, 0.806]
  - [1.811, -1.524]
  - [-0.812, -1.807]
- id: tracking-s31000-0104
  kind: tracking
  seed: 874828471
  instruction: follow the person in the green shirt
  start: [0.332, 1.198, -2.6175]
  obstacles:
  - category: sofa
    color: white
    centre: [1.98, -0.114]
    yaw: 3.1416
    half: [0.45, 0.951, 0.425]
  - category: lamp
    color: orange
    centre: [1.695, 2.236]
    yaw: -1.5708
    half: [0.194, 0.194, 0.776]
  - category: armchair
    color: white
    centre: [1.156, -1.811]
    yaw: 3.3491
    half: [0.382, 0.406, 0.406]
  - category: tv stand
    color: green
    centre: [-2.223, -0.801]
    half: [0.207, 0.644, 0.483]
  - category: table
    color: black
    centre: [-0.019, -1.058]
    yaw: 2.9104
    half: [0.364, 0.545, 0.341]
  person:
    start: [-0.965, 0.228]
    heading: -2.4994
    shirt: green
    speed: 0.4
  distractors:
  - start: [-1.727, 1.934]
    heading: -2.2068
    shirt: white
    speed: 0.448
  walk_points:
  - [-1.476, 0.774]
  - [-1.205, -1.635]
  - [1.147, 1.643]
- id: tracking-s31000-0105
  kind: tracking
  seed: 856312091
  instruction: go after the person in the black shirt and keep them in sight
  start: [1.662, -0.411, 2.4426]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.157, 2.024]
    yaw: -1.5708
    half: [0.406, 0.857, 0.383]
  - category: tv stand
    color: orange
    centre: [-2.216, 0.479]
    half: [0.214, 0.667, 0.5]
  - category: lamp
    color: white
    centre: [-0.228, -1.398]
    yaw: 3.2827
    half: [0.184, 0.184, 0.734]
  - category: table
    color: white
    centre: [-1.133, -1.35]
    yaw: -0.3809
    half: [0.381, 0.571, 0.357]
  - category: bookshelf
    color: grey
    centre: [1.999, 2.269]
    yaw: -1.5708
    half: [0.161, 0.413, 0.826]
  - category: plant
    color: orange
    centre: [2.2, 0.561]
    yaw: 3.1416
    half: [0.23, 0.23, 0.511]
  person:
    start: [0.569, 0.861]
    heading: 2.2805
    shirt: black
    speed: 0.456
  distractors:
  - start: [0.491, -1.748]
    heading: -0.1658
    shirt: yellow
    speed: 0.452
  walk_points:
  - [1.403, 1.553]
  - [-1.058, 1.045]
  - [1.696, -1.591]
- id: tracking-s31000-0106
  kind: tracking
  seed: 894630827
  instruction: go after the person in the brown shirt and keep them in sight
  start: [1.592, -0.58, 2.6789]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.05, 2.006]
    yaw: -1.5708
    half: [0.424, 0.896, 0.401]
  - category: table
    color: blue
    centre: [-0.872, 0.048]
    yaw: 0.2078
    half: [0.374, 0.561, 0.351]
  - category: lamp
    color: blue
    centre: [-1.578, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.857]
  - category: bookshelf
    color: black
    centre: [-2.257, 0.531]
    half: [0.173, 0.445, 0.89]
  person:
    start: [0.035, 0.299]
    heading: 2.6279
    shirt: brown
    speed: 0.428
  distractors:
  - start: [-1.672, -1.053]
    heading: -3.1131
    shirt: green
    speed: 0.489
  walk_points:
  - [0.239, 0.437]
  - [-0.27, -1.86]
  - [1.891, -1.528]
  - [-1.592, 1.578]
- id: tracking-s31000-0107
  kind: tracking
  seed: 121587198
  instruction: go after the person in the red shirt and keep them in sight
  start: [1.863, 0.389, -2.039]
  obstacles:
  - category: sofa
    color: green
    centre: [-2.012, 0.128]
    half: [0.418, 0.883, 0.395]
  - category: plant
    color: brown
    centre: [0.69, 0.865]
    yaw: 3.2948
    half: [0.212, 0.212, 0.471]
  - category: table
    color: red
    centre: [-0.562, -0.391]
    yaw: 0.1252
    half: [0.432, 0.647, 0.405]
  - category: bookshelf
    color: red
    centre: [-0.581, 2.265]
    yaw: -1.5708
    half: [0.165, 0.423, 0.847]
  person:
    start: [0.914, -1.475]
    heading: -2.0417
    shirt: red
    speed: 0.472
  distractors:
  - start: [-0.285, 1.245]
    heading: -3.0163
    shirt: white
    speed: 0.463
  walk_points:
  - [1.556, 0.835]
  - [-0.872, 0.876]
  - [0.454, -1.485]
- id: tracking-s31000-0108
  kind: tracking
  seed: 1581977769
  instruction: keep following the person in black
  start: [-1.217, -1.767, 1.0503]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.019, -0.035]
    half: [0.411, 0.867, 0.388]
  - category: tv stand
    color: purple
    centre: [2.203, -0.658]
    yaw: 3.1416
    half: [0.227, 0.706, 0.529]
  - category: lamp
    color: brown
    centre: [1.123, -0.09]
    yaw: -0.3319
    half: [0.183, 0.183, 0.73]
  - category: bookshelf
    color: purple
    centre: [2.242, 1.012]
    yaw: 3.1416
    half: [0.188, 0.483, 0.967]
  - category: armchair
    color: black
    centre: [-0.735, 2.023]
    yaw: -1.5708
    half: [0.407, 0.432, 0.432]
  person:
    start: [-0.422, -0.221]
    heading: 1.0959
    shirt: black
    speed: 0.41
  distractors:
  - start: [1.17, -1.092]
    heading: -1.5831
    shirt: blue
    speed: 0.445
  - start: [0.627, 1.83]
    heading: -1.291
    shirt: brown
    speed: 0.443
  walk_points:
  - [1.292, 1.487]
  - [-0.885, -1.361]
  - [1.295, -1.03]
  - [-0.932, 0.772]
- id: tracking-s31000-0109
  kind: tracking
  seed: 285215735
  instruction: go after the person in the brown shirt and keep them in sight
  start: [1.752, -0.403, 3.1104]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.411, -2.004]
    yaw: 1.5708
    half: [0.426, 0.899, 0.402]
  - category: plant
    color: blue
    centre: [-2.199, -0.605]
    half: [0.231, 0.231, 0.512]
  - category: bookshelf
    color: yellow
    centre: [-1.524, 2.242]
    yaw: -1.5708
    half: [0.188, 0.484, 0.967]
  - category: table
    color: red
    centre: [1.131, 1.139]
    yaw: 2.859
    half: [0.423, 0.634, 0.396]
  - category: lamp
    color: brown
    centre: [0.862, -1.106]
    yaw: 1.4916
    half: [0.184, 0.184, 0.736]
  - category: tv stand
    color: purple
    centre: [1.227, 2.21]
    yaw: -1.5708
    half: [0.22, 0.684, 0.513]
  person:
    start: [-0.338, -0.139]
    heading: 3.0159
    shirt: brown
    speed: 0.448
  distractors:
  - start: [-1.101, -1.632]
    heading: -1.017
    shirt: white
    speed: 0.486
  walk_points:
  - [-0.631, 1.013]
  - [1.822, -0.06]
  - [-0.886, -1.421]
- id: tracking-s31000-0110
  kind: tracking
  seed: 2038441667
  instruction: go after the person in the black shirt and keep them in sight
  start: [-1.312, 1.737, -0.6445]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.769, -2.016]
    yaw: 1.5708
    half: [0.414, 0.875, 0.391]
  - category: tv stand
    color: yellow
    centre: [-2.201, 0.69]
    half: [0.229, 0.712, 0.534]
  - category: bookshelf
    color: black
    centre: [1.951, -2.248]
    yaw: 1.5708
    half: [0.182, 0.467, 0.935]
  - category: plant
    color: yellow
    centre: [-0.284, 2.192]
    yaw: -1.5708
    half: [0.238, 0.238, 0.53]
  - category: lamp
    color: black
    centre: [-2.212, -1.353]
    half: [0.218, 0.218, 0.87]
  person:
    start: [0.161, 0.497]
    heading: -0.6997
    shirt: black
    speed: 0.494
  distractors:
  - start: [1.437, -1.168]
    heading: 0.4422
    shirt: green
    speed: 0.414
  - start: [1.678, 1.661]
    heading: 2.5442
    shirt: yellow
    speed: 0.444
  walk_points:
  - [0.644, -0.513]
  - [-1.387, 1.544]
  - [1.814, 1.853]
  - [-1.476, -0.862]
- id: tracking-s31000-0111
  kind: tracking
  seed: 1011194679
  instruction: follow the person wearing the brown shirt
  start: [-1.317, 1.494, -1.0625]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.301, 1.945]
    yaw: -1.5708
    half: [0.485, 1.024, 0.458]
  - category: plant
    color: blue
    centre: [0.866, -2.225]
    yaw: 1.5708
    half: [0.205, 0.205, 0.456]
  - category: tv stand
    color: blue
    centre: [-0.611, 2.22]
    yaw: -1.5708
    half: [0.21, 0.653, 0.49]
  - category: bookshelf
    color: white
    centre: [2.238, -0.687]
    yaw: 3.1416
    half: [0.192, 0.493, 0.985]
  person:
    start: [-0.476, -0.254]
    heading: -1.1223
    shirt: brown
    speed: 0.481
  distractors:
  - start: [0.724, 0.763]
    heading: 0.1556
    shirt: red
    speed: 0.403
  walk_points:
  - [-1.229, -1.677]
  - [-1.005, 0.865]
  - [1.783, -1.724]
- id: tracking-s31000-0112
  kind: tracking
  seed: 113175371
  instruction: follow the person wearing the yellow shirt
  start: [-1.598, 0.646, -0.4631]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.403, -1.953]
    yaw: 1.5708
    half: [0.477, 1.007, 0.451]
  - category: table
    color: white
    centre: [0.67, 1.558]
    yaw: 3.4259
    half: [0.429, 0.643, 0.402]
  - category: plant
    color: green
    centre: [2.192, 0.61]
    yaw: 3.1416
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: blue
    centre: [-1.659, 2.252]
    yaw: -1.5708
    half: [0.178, 0.458, 0.916]
  person:
    start: [-0.004, -0.326]
    heading: -0.5479
    shirt: yellow
    speed: 0.487
  distractors:
  - start: [1.778, -0.369]
    heading: -1.5702
    shirt: black
    speed: 0.499
  walk_points:
  - [0.326, -0.133]
  - [1.626, -1.838]
  - [-1.853, 0.622]
- id: tracking-s31000-0113
  kind: tracking
  seed: 900490278
  instruction: keep following the person in purple
  start: [1.361, -1.651, 3.0794]
  obstacles:
  - category: sofa
    color: black
    centre: [2.006, -0.242]
    yaw: 3.1416
    half: [0.424, 0.895, 0.401]
  - category: table
    color: red
    centre: [-1.736, -0.374]
    yaw: 2.8651
    half: [0.384, 0.576, 0.36]
  - category: bookshelf
    color: red
    centre: [-1.618, 2.262]
    yaw: -1.5708
    half: [0.168, 0.431, 0.863]
  - category: lamp
    color: brown
    centre: [0.18, -0.306]
    yaw: 4.3589
    half: [0.219, 0.219, 0.875]
  person:
    start: [-0.228, -1.36]
    heading: 2.9607
    shirt: purple
    speed: 0.484
  distractors:
  - start: [0.328, 1.553]
    heading: 2.4748
    shirt: blue
    speed: 0.41
  - start: [-0.469, 0.26]
    heading: -1.0446
    shirt: grey
    speed: 0.472
  walk_points:
  - [1.093, 1.847]
  - [0.395, -1.618]
  - [-1.422, 1.192]
  - [-1.788, -1.668]
- id: tracking-s31000-0114
  kind: tracking
  seed: 1230586738
  instruction: track the person wearing a white top
  start: [-0.943, -0.24, -0.3649]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.983, 0.766]
    half: [0.447, 0.944, 0.422]
  - category: armchair
    color: red
    centre: [0.481, 0.337]
    yaw: 1.3336
    half: [0.417, 0.443, 0.443]
  - category: plant
    color: white
    centre: [2.041, -2.209]
    yaw: 1.5708
    half: [0.221, 0.221, 0.49]
  - category: bookshelf
    color: purple
    centre: [2.261, -0.787]
    yaw: 3.1416
    half: [0.169, 0.435, 0.869]
  person:
    start: [0.566, -0.83]
    heading: -0.3732
    shirt: white
    speed: 0.419
  distractors:
  - start: [1.485, 1.108]
    heading: -2.8517
    shirt: grey
    speed: 0.441
  - start: [-1.854, -1.824]
    heading: 0.8199
    shirt: purple
    speed: 0.429
  walk_points:
  - [1.14, -1.233]
  - [1.748, 1.537]
  - [-0.623, 1.69]
- id: tracking-s31000-0115
  kind: tracking
  seed: 1522277928
  instruction: go after the person in the orange shirt and keep them in sight
  start: [1.92, -0.226, 2.7077]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.4, -2.019]
    yaw: 1.5708
    half: [0.411, 0.867, 0.388]
  - category: table
    color: blue
    centre: [-0.761, -0.826]
    yaw: 2.7586
    half: [0.401, 0.601, 0.376]
  - category: plant
    color: grey
    centre: [-1.106, -2.205]
    yaw: 1.5708
    half: [0.225, 0.225, 0.501]
  - category: tv stand
    color: purple
    centre: [0.385, 2.201]
    yaw: -1.5708
    half: [0.229, 0.713, 0.535]
  - category: lamp
    color: red
    centre: [2.244, 1.449]
    yaw: 3.1416
    half: [0.186, 0.186, 0.744]
  person:
    start: [0.023, 0.722]
    heading: 2.6783
    shirt: orange
    speed: 0.444
  distractors:
  - start: [1.53, 1.428]
    heading: -2.0362
    shirt: red
    speed: 0.5
  walk_points:
  - [-0.852, 1.715]
  - [1.521, -0.643]
  - [1.483, 1.539]
  - [-1.87, -0.767]
- id: tracking-s31000-0116
  kind: tracking
  seed: 2046335496
  instruction: follow the person in the yellow shirt
  start: [1.385, -1.514, 2.4687]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.971, 1.452]
    yaw: 3.1416
    half: [0.459, 0.97, 0.434]
  - category: table
    color: green
    centre: [-1.138, -1.532]
    yaw: 0.3225
    half: [0.406, 0.608, 0.38]
  - category: plant
    color: grey
    centre: [-1.444, 0.809]
    yaw: -0.125
    half: [0.208, 0.208, 0.462]
  - category: bookshelf
    color: blue
    centre: [-2.258, 0.455]
    half: [0.172, 0.442, 0.885]
  person:
    start: [-0.274, -0.107]
    heading: 2.4384
    shirt: yellow
    speed: 0.431
  distractors:
  - start: [0.249, 1.622]
    heading: 0.5782
    shirt: blue
    speed: 0.456
  - start: [-1.623, 1.558]
    heading: 2.9471
    shirt: black
    speed: 0.491
  walk_points:
  - [1.319, -0.354]
  - [0.551, 1.645]
  - [-0.801, -0.185]
  - [-1.593, 1.763]
- id: tracking-s31000-0117
  kind: tracking
  seed: 1196041193
  instruction: track the person wearing a yellow top
  start: [-0.52, -1.519, 1.2701]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.959, 0.236]
    half: [0.471, 0.994, 0.445]
  - category: plant
    color: purple
    centre: [-2.208, -1.746]
    half: [0.222, 0.222, 0.493]
  - category: table
    color: blue
    centre: [0.849, 1.309]
    yaw: 3.5317
    half: [0.402, 0.603, 0.377]
  - category: lamp
    color: yellow
    centre: [-1.08, 1.105]
    yaw: 2.8352
    half: [0.188, 0.188, 0.754]
  person:
    start: [-0.128, 0.229]
    heading: 1.3499
    shirt: yellow
    speed: 0.485
  distractors:
  - start: [1.426, -1.323]
    heading: -2.3042
    shirt: purple
    speed: 0.456
  - start: [-1.418, 1.901]
    heading: 2.2891
    shirt: green
    speed: 0.445
  walk_points:
  - [0.582, -0.591]
  - [-1.366, -1.781]
  - [-0.834, 1.89]
- id: tracking-s31000-0118
  kind: tracking
  seed: 2008063207
  instruction: track the person wearing a white top
  start: [-1.654, 0.79, -0.1763]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.245, -1.964]
    yaw: 1.5708
    half: [0.466, 0.983, 0.44]
  - category: armchair
    color: purple
    centre: [-2.035, 1.99]
    half: [0.395, 0.42, 0.42]
  - category: bookshelf
    color: yellow
    centre: [-2.239, -0.854]
    half: [0.191, 0.492, 0.984]
  - category: plant
    color: blue
    centre: [0.111, 2.186]
    yaw: -1.5708
    half: [0.244, 0.244, 0.542]
  - category: tv stand
    color: orange
    centre: [1.344, 2.227]
    yaw: -1.5708
    half: [0.203, 0.633, 0.474]
  - category: lamp
    color: blue
    centre: [0.953, -1.839]
    yaw: -0.2076
    half: [0.218, 0.218, 0.874]
  person:
    start: [0.013, 0.271]
    heading: -0.3015
    shirt: white
    speed: 0.497
  distractors:
  - start: [-1.099, -0.834]
    heading: 2.0573
    shirt: brown
    speed: 0.406
  walk_points:
  - [1.364, 1.103]
  - [-0.741, 0.148]
  - [1.89, -1.751]
- id: tracking-s31000-0119
  kind: tracking
  seed: 55346681
  instruction: follow the person in the orange shirt
  start: [-1.842, -1.889, 0.3752]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.524, 2.02]
    yaw: -1.5708
    half: [0.41, 0.866, 0.388]
  - category: lamp
    color: purple
    centre: [-0.653, -2.21]
    yaw: 1.5708
    half: [0.22, 0.22, 0.879]
  - category: plant
    color: black
    centre: [2.207, -0.174]
    yaw: 3.1416
    half: [0.223, 0.223, 0.495]
  - category: tv stand
    color: purple
    centre: [-2.188, -0.262]
    half: [0.242, 0.751, 0.564]
  - category: table
    color: orange
    centre: [0.197, 0.94]
    yaw: 3.0468
    half: [0.438, 0.657, 0.411]
  person:
    start: [-0.238, -1.017]
    heading: 0.4978
    shirt: orange
    speed: 0.417
  distractors:
  - start: [1.304, -0.215]
    heading: -3.0438
    shirt: white
    speed: 0.444
  walk_points:
  - [-1.052, 0.543]
  - [1.314, -1.475]
  - [1.564, 0.825]
- id: tracking-s31000-0120
  kind: tracking
  seed: 1408040145
  instruction: keep following the person in yellow
  start: [-1.159, 1.515, -1.2466]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.535, -1.99]
    yaw: 1.5708
    half: [0.44, 0.929, 0.415]
  - category: bookshelf
    color: red
    centre: [0.541, 2.243]
    yaw: -1.5708
    half: [0.187, 0.48, 0.96]
  - category: plant
    color: black
    centre: [-0.391, 2.208]
    yaw: -1.5708
    half: [0.222, 0.222, 0.494]
  - category: lamp
    color: blue
    centre: [2.212, 1.557]
    yaw: 3.1416
    half: [0.218, 0.218, 0.872]
  person:
    start: [-0.445, -0.008]
    heading: -1.1328
    shirt: yellow
    speed: 0.445
  distractors:
  - start: [1.701, 0.239]
    heading: 2.2265
    shirt: green
    speed: 0.452
  walk_points:
  - [1.137, 1.146]
  - [-1.375, 0.838]
  - [1.598, -1.316]
- id: tracking-s31000-0121
  kind: tracking
  seed: 222340612
  instruction: stay behind the person in the white shirt and follow them
  start: [-1.368, 0.498, -1.0283]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.961, 1.033]
    yaw: 3.1416
    half: [0.469, 0.991, 0.443]
  - category: tv stand
    color: yellow
    centre: [1.359, -2.192]
    yaw: 1.5708
    half: [0.238, 0.74, 0.555]
  - category: plant
    color: brown
    centre: [-0.218, -2.193]
    yaw: 1.5708
    half: [0.237, 0.237, 0.526]
  - category: lamp
    color: yellow
    centre: [-2.222, 1.027]
    half: [0.208, 0.208, 0.833]
  person:
    start: [-0.379, -1.153]
    heading: -1.0311
    shirt: white
    speed: 0.438
  distractors:
  - start: [1.799, -1.434]
    heading: -0.1484
    shirt: orange
    speed: 0.416
  - start: [0.559, 1.314]
    heading: 1.8437
    shirt: brown
    speed: 0.475
  walk_points:
  - [-1.523, 0.311]
  - [0.707, 0.699]
  - [1.684, -1.218]
- id: tracking-s31000-0122
  kind: tracking
  seed: 1682536802
  instruction: go after the person in the green shirt and keep them in sight
  start: [-0.762, -0.593, 0.1462]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.351, -2.013]
    yaw: 1.5708
    half: [0.417, 0.881, 0.394]
  - category: plant
    color: brown
    centre: [-2.214, -2.065]
    half: [0.216, 0.216, 0.48]
  - category: armchair
    color: brown
    centre: [-1.998, 0.727]
    half: [0.432, 0.459, 0.459]
  - category: tv stand
    color: red
    centre: [-1.363, 2.184]
    yaw: -1.5708
    half: [0.246, 0.764, 0.573]
  person:
    start: [1.084, -0.134]
    heading: 0.2438
    shirt: green
    speed: 0.468
  distractors:
  - start: [1.654, -1.523]
    heading: -1.6565
    shirt: white
    speed: 0.429
  walk_points:
  - [0.689, -0.988]
  - [0.409, 1.355]
  - [-1.445, -0.458]
- id: tracking-s31000-0123
  kind: tracking
  seed: 828397086
  instruction: stay behind the person in the brown shirt and follow them
  start: [-1.361, -1.264, 1.172]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.956, 1.942]
    yaw: -1.5708
    half: [0.488, 1.029, 0.461]
  - category: lamp
    color: black
    centre: [-0.364, -1.679]
    yaw: 2.7747
    half: [0.2, 0.2, 0.799]
  - category: bookshelf
    color: brown
    centre: [-0.913, -2.272]
    yaw: 1.5708
    half: [0.158, 0.408, 0.815]
  - category: plant
    color: green
    centre: [1.977, -1.46]
    yaw: 4.551
    half: [0.225, 0.225, 0.501]
  person:
    start: [-0.38, 0.252]
    heading: 0.9968
    shirt: brown
    speed: 0.494
  distractors:
  - start: [1.598, -0.431]
    heading: 2.8818
    shirt: white
    speed: 0.462
  - start: [1.826, 1.077]
    heading: 2.3817
    shirt: blue
    speed: 0.468
  walk_points:
  - [1.587, 0.83]
  - [-1.418, 0.661]
  - [0.703, -1.469]
  - [-1.876, -1.555]
- id: tracking-s31000-0124
  kind: tracking
  seed: 89632432
  instruction: go after the person in the black shirt and keep them in sight
  start: [1.721, 1.412, -1.6736]
  obstacles:
  - category: sofa
    color: white
    centre: [0.021, 1.94]
    yaw: -1.5708
    half: [0.49, 1.034, 0.463]
  - category: table
    color: orange
    centre: [0.648, -0.833]
    yaw: 4.7682
    half: [0.371, 0.556, 0.348]
  - category: bookshelf
    color: green
    centre: [-1.704, 2.271]
    yaw: -1.5708
    half: [0.159, 0.408, 0.817]
  - category: armchair
    color: purple
    centre: [-2.052, 0.93]
    half: [0.378, 0.401, 0.401]
  - category: lamp
    color: orange
    centre: [-2.242, -1.102]
    half: [0.188, 0.188, 0.751]
  person:
    start: [1.727, -0.418]
    heading: -1.5673
    shirt: black
    speed: 0.429
  distractors:
  - start: [-1.61, -0.328]
    heading: 3.0659
    shirt: yellow
    speed: 0.447
  - start: [-0.141, 0.167]
    heading: -1.6126
    shirt: brown
    speed: 0.478
  walk_points:
  - [-0.236, 0.148]
  - [1.892, -0.083]
  - [-1.256, -1.717]
- id: tracking-s31000-0125
  kind: tracking
  seed: 1174830875
  instruction: keep following the person in green
  start: [1.323, -1.308, 2.6616]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.399, -1.964]
    yaw: 1.5708
    half: [0.466, 0.984, 0.44]
  - category: table
    color: blue
    centre: [1.543, 0.368]
    yaw: 4.3452
    half: [0.392, 0.588, 0.367]
  - category: plant
    color: orange
    centre: [-2.195, 1.266]
    half: [0.235, 0.235, 0.522]
  - category: tv stand
    color: purple
    centre: [-1.036, 2.207]
    yaw: -1.5708
    half: [0.223, 0.693, 0.52]
  - category: bookshelf
    color: grey
    centre: [1.371, 2.26]
    yaw: -1.5708
    half: [0.17, 0.438, 0.875]
  person:
    start: [-0.548, -0.735]
    heading: 2.8446
    shirt: green
    speed: 0.465
  distractors:
  - start: [-0.956, 0.973]
    heading: 1.5588
    shirt: purple
    speed: 0.461
  walk_points:
  - [-1.511, -0.454]
  - [1.379, -0.614]
  - [0.351, 1.833]
- id: tracking-s31000-0126
  kind: tracking
  seed: 896870501
  instruction: follow the person in the purple shirt
  start: [-1.922, 0.508, -1.0664]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.23, 2.022]
    yaw: -1.5708
    half: [0.408, 0.861, 0.385]
  - category: bookshelf
    color: purple
    centre: [-1.45, -2.264]
    yaw: 1.5708
    half: [0.166, 0.426, 0.851]
  - category: table
    color: green
    centre: [-0.113, -0.357]
    yaw: 3.2827
    half: [0.411, 0.616, 0.385]
  - category: armchair
    color: purple
    centre: [1.181, 0.167]
    yaw: 3.2931
    half: [0.393, 0.418, 0.418]
  person:
    start: [-1.129, -1.29]
    heading: -1.1553
    shirt: purple
    speed: 0.44
  distractors:
  - start: [1.303, 1.54]
    heading: -0.8329
    shirt: red
    speed: 0.44
  - start: [1.132, -1.746]
    heading: 0.7376
    shirt: white
    speed: 0.485
  walk_points:
  - [1.627, -1.439]
  - [-1.69, 1.687]
  - [-1.057, -1.346]
- id: tracking-s31000-0127
  kind: tracking
  seed: 600084380
  instruction: keep following the person in red
  start: [-1.28, -0.808, 0.5122]
  obstacles:
  - category: sofa
    color: green
    centre: [0.571, -1.95]
    yaw: 1.5708
    half: [0.48, 1.014, 0.454]
  - category: plant
    color: brown
    centre: [-2.185, -1.578]
    half: [0.245, 0.245, 0.543]
  - category: table
    color: orange
    centre: [-0.599, 1.424]
    yaw: 4.9478
    half: [0.413, 0.62, 0.387]
  - category: bookshelf
    color: yellow
    centre: [-1.068, -2.238]
    yaw: 1.5708
    half: [0.192, 0.493, 0.985]
  person:
    start: [0.664, -0.086]
    heading: 0.3556
    shirt: red
    speed: 0.495
  distractors:
  - start: [1.346, 1.908]
    heading: -0.7455
    shirt: blue
    speed: 0.405
  - start: [-1.919, 1.207]
    heading: -3.1164
    shirt: orange
    speed: 0.458
  walk_points:
  - [-0.543, -0.781]
  - [0.968, 1.582]
  - [1.782, -0.621]
  - [-1.815, 1.374]
- id: tracking-s31000-0128
  kind: tracking
  seed: 894951211
  instruction: keep following the person in blue
  start: [1.69, 0.374, -2.7281]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.407, 2.021]
    yaw: -1.5708
    half: [0.409, 0.864, 0.386]
  - category: tv stand
    color: yellow
    centre: [-1.19, -2.217]
    yaw: 1.5708
    half: [0.213, 0.662, 0.496]
  - category: lamp
    color: orange
    centre: [0.796, -1.577]
    yaw: 1.2856
    half: [0.208, 0.208, 0.832]
  - category: plant
    color: orange
    centre: [-1.379, -0.201]
    yaw: 1.2564
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: black
    centre: [1.531, -2.267]
    yaw: 1.5708
    half: [0.163, 0.42, 0.84]
  - category: table
    color: green
    centre: [0.271, 1.89]
    yaw: 4.7506
    half: [0.365, 0.548, 0.342]
  person:
    start: [0.072, -0.277]
    heading: -2.7595
    shirt: blue
    speed: 0.476
  distractors:
  - start: [1.766, -1.24]
    heading: 1.4506
    shirt: yellow
    speed: 0.426
  - start: [-0.805, 1.093]
    heading: -1.1494
    shirt: orange
    speed: 0.482
  walk_points:
  - [0.901, -0.44]
  - [-1.846, -1.143]
  - [1.882, 1.642]
  - [-0.982, 0.828]
- id: tracking-s31000-0129
  kind: tracking
  seed: 500618606
  instruction: keep following the person in purple
  start: [0.475, -1.426, 1.7936]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.14, -1.964]
    yaw: 1.5708
    half: [0.466, 0.984, 0.44]
  - category: armchair
    color: yellow
    centre: [-1.162, 0.611]
    yaw: 3.4688
    half: [0.423, 0.45, 0.45]
  - category: bookshelf
    color: white
    centre: [1.541, -2.266]
    yaw: 1.5708
    half: [0.164, 0.421, 0.842]
  - category: lamp
    color: green
    centre: [1.245, -0.016]
    yaw: 4.9151
    half: [0.196, 0.196, 0.783]
  person:
    start: [0.365, 0.226]
    heading: 1.6372
    shirt: purple
    speed: 0.426
  distractors:
  - start: [1.853, 1.329]
    heading: 2.7752
    shirt: blue
    speed: 0.438
  walk_points:
  - [1.113, 0.829]
  - [-1.42, 1.653]
  - [-0.695, -0.867]
  - [1.318, -1.494]
- id: tracking-s31000-0130
  kind: tracking
  seed: 1529149563
  instruction: keep following the person in grey
  start: [1.949, -0.06, -2.8556]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.042, 2.01]
    yaw: -1.5708
    half: [0.42, 0.887, 0.397]
  - category: tv stand
    color: grey
    centre: [1.747, 2.214]
    yaw: -1.5708
    half: [0.216, 0.673, 0.505]
  - category: table
    color: grey
    centre: [-1.608, 1.013]
    yaw: 0.3835
    half: [0.37, 0.555, 0.347]
  - category: bookshelf
    color: orange
    centre: [1.659, -2.239]
    yaw: 1.5708
    half: [0.191, 0.492, 0.984]
  - category: armchair
    color: purple
    centre: [-0.962, -1.42]
    yaw: -0.1777
    half: [0.37, 0.393, 0.393]
  person:
    start: [0.389, -0.643]
    heading: -2.7842
    shirt: grey
    speed: 0.432
  distractors:
  - start: [0.644, 1.047]
    heading: -0.5162
    shirt: blue
    speed: 0.458
  walk_points:
  - [0.758, 0.229]
  - [0.142, -1.865]
  - [-1.82, -0.732]
- id: tracking-s31000-0131
  kind: tracking
  seed: 1025566006
  instruction: follow the person in the green shirt
  start: [1.413, -0.632, 3.0298]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.942, -0.53]
    half: [0.488, 1.031, 0.461]
  - category: armchair
    color: grey
    centre: [0.23, 0.406]
    yaw: -0.08
    half: [0.426, 0.453, 0.453]
  - category: table
    color: white
    centre: [1.413, 1.432]
    yaw: 3.3323
    half: [0.376, 0.564, 0.353]
  - category: tv stand
    color: black
    centre: [-0.079, -2.188]
    yaw: 1.5708
    half: [0.242, 0.752, 0.564]
  - category: lamp
    color: orange
    centre: [2.25, -1.914]
    yaw: 3.1416
    half: [0.18, 0.18, 0.721]
  person:
    start: [-0.229, -0.632]
    heading: 3.1411
    shirt: green
    speed: 0.449
  distractors:
  - start: [-1.258, 1.248]
    heading: 0.2679
    shirt: blue
    speed: 0.484
  walk_points:
  - [-0.798, -0.707]
  - [-1.038, 1.866]
  - [1.483, -1.475]
- id: tracking-s31000-0132
  kind: tracking
  seed: 1581875335
  instruction: follow the person in the grey shirt
  start: [1.31, -0.475, 2.7072]
  obstacles:
  - category: sofa
    color: white
    centre: [0.302, 1.984]
    yaw: -1.5708
    half: [0.446, 0.941, 0.421]
  - category: plant
    color: blue
    centre: [-0.609, -0.531]
    yaw: 1.9464
    half: [0.241, 0.241, 0.535]
  - category: bookshelf
    color: yellow
    centre: [2.253, -1.243]
    yaw: 3.1416
    half: [0.177, 0.455, 0.91]
  - category: tv stand
    color: black
    centre: [2.204, 1.492]
    yaw: 3.1416
    half: [0.226, 0.702, 0.526]
  - category: table
    color: grey
    centre: [0.463, -1.372]
    yaw: 0.2857
    half: [0.388, 0.581, 0.363]
  - category: armchair
    color: red
    centre: [-0.507, -2.031]
    yaw: 1.5708
    half: [0.399, 0.424, 0.424]
  person:
    start: [-0.267, 0.382]
    heading: 2.6442
    shirt: grey
    speed: 0.403
  distractors:
  - start: [-1.785, 1.908]
    heading: -1.066
    shirt: green
    speed: 0.484
  - start: [-1.552, -0.649]
    heading: -2.1562
    shirt: yellow
    speed: 0.497
  walk_points:
  - [-1.66, 0.478]
  - [1.696, -0.309]
  - [-1.693, -1.711]
- id: tracking-s31000-0133
  kind: tracking
  seed: 287864065
  instruction: stay behind the person in the white shirt and follow them
  start: [1.061, 1.923, -1.9149]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.956, -0.576]
    half: [0.474, 1.002, 0.448]
  - category: plant
    color: yellow
    centre: [-2.19, 1.649]
    half: [0.24, 0.24, 0.534]
  - category: table
    color: red
    centre: [-0.85, 1.592]
    yaw: 4.7833
    half: [0.394, 0.591, 0.369]
  - category: tv stand
    color: white
    centre: [2.205, 0.731]
    yaw: 3.1416
    half: [0.225, 0.701, 0.525]
  - category: lamp
    color: purple
    centre: [0.182, -1.314]
    yaw: 3.2417
    half: [0.183, 0.183, 0.73]
  person:
    start: [0.386, 0.382]
    heading: -1.9834
    shirt: white
    speed: 0.471
  distractors:
  - start: [1.823, -1.045]
    heading: -2.6056
    shirt: purple
    speed: 0.411
  - start: [-0.579, -1.049]
    heading: 1.9889
    shirt: red
    speed: 0.407
  walk_points:
  - [1.412, -0.542]
  - [-0.542, 0.473]
  - [-0.84, -1.765]
- id: tracking-s31000-0134
  kind: tracking
  seed: 972582838
  instruction: keep following the person in yellow
  start: [0.422, -1.566, 2.3778]
  obstacles:
  - category: sofa
    color: white
    centre: [2.003, -1.349]
    yaw: 3.1416
    half: [0.427, 0.902, 0.403]
  - category: plant
    color: brown
    centre: [-2.215, 0.762]
    half: [0.215, 0.215, 0.477]
  - category: bookshelf
    color: green
    centre: [-2.261, -0.693]
    half: [0.169, 0.436, 0.871]
  - category: tv stand
    color: green
    centre: [-1.571, -2.194]
    yaw: 1.5708
    half: [0.236, 0.734, 0.551]
  - category: armchair
    color: orange
    centre: [1.287, 2.028]
    yaw: -1.5708
    half: [0.402, 0.427, 0.427]
  person:
    start: [-0.881, -0.36]
    heading: 2.3953
    shirt: yellow
    speed: 0.463
  distractors:
  - start: [1.29, 0.848]
    heading: 2.4571
    shirt: green
    speed: 0.428
  walk_points:
  - [-1.164, -0.826]
  - [0.564, 0.414]
  - [-1.376, 1.517]
  - [0.821, -1.789]
- id: tracking-s31000-0135
  kind: tracking
  seed: 111474807
  instruction: follow the person in the blue shirt
  start: [-1.768, -1.402, 1.1028]
  obstacles:
  - category: sofa
    color: red
    centre: [2.021, -1.162]
    yaw: 3.1416
    half: [0.409, 0.863, 0.386]
  - category: tv stand
    color: black
    centre: [0.151, 2.208]
    yaw: -1.5708
    half: [0.222, 0.692, 0.519]
  - category: plant
    color: orange
    centre: [1.596, 0.491]
    yaw: 0.324
    half: [0.246, 0.246, 0.546]
  - category: bookshelf
    color: red
    centre: [1.588, 2.254]
    yaw: -1.5708
    half: [0.176, 0.452, 0.904]
  - category: lamp
    color: white
    centre: [-0.858, -1.809]
    yaw: 4.8497
    half: [0.185, 0.185, 0.739]
  - category: table
    color: orange
    centre: [0.631, -0.306]
    yaw: -0.3887
    half: [0.37, 0.555, 0.347]
  person:
    start: [-1.021, 0.641]
    heading: 1.22
    shirt: blue
    speed: 0.453
  distractors:
  - start: [1.572, 1.433]
    heading: 1.3948
    shirt: black
    speed: 0.447
  - start: [-0.157, -1.441]
    heading: 0.5036
    shirt: green
    speed: 0.469
  walk_points:
  - [-1.347, -0.694]
  - [-1.043, 1.617]
  - [0.879, -1.619]
  - [1.511, 1.388]
- id: tracking-s31000-0136
  kind: tracking
  seed: 231208253
  instruction: follow the person in the brown shirt
  start: [-1.232, 1.752, -1.1259]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.007, -0.584]
    half: [0.423, 0.894, 0.4]
  - category: lamp
    color: blue
    centre: [-2.229, -1.854]
    half: [0.201, 0.201, 0.804]
  - category: plant
    color: grey
    centre: [2.204, -0.763]
    yaw: 3.1416
    half: [0.226, 0.226, 0.502]
  - category: armchair
    color: orange
    centre: [2.064, 0.4]
    yaw: 3.1416
    half: [0.366, 0.389, 0.389]
  - category: table
    color: brown
    centre: [0.763, 0.85]
    yaw: 4.8208
    half: [0.409, 0.613, 0.383]
  - category: tv stand
    color: orange
    centre: [-0.292, -2.184]
    yaw: 1.5708
    half: [0.246, 0.766, 0.575]
  person:
    start: [-0.405, -0.016]
    heading: -1.1328
    shirt: brown
    speed: 0.467
  distractors:
  - start: [0.651, 1.829]
    heading: 1.1858
    shirt: red
    speed: 0.448
  walk_points:
  - [0.195, -0.322]
  - [0.364, 1.803]
  - [-1.899, 1.206]
  - [1.855, -1.738]
- id: tracking-s31000-0137
  kind: tracking
  seed: 516792787
  instruction: follow the person wearing the brown shirt
  start: [-1.436, 0.323, 0.1412]
  obstacles:
  - category: sofa
    color: black
    centre: [0.224, -1.967]
    yaw: 1.5708
    half: [0.463, 0.977, 0.437]
  - category: armchair
    color: green
    centre: [2.051, 0.122]
    yaw: 3.1416
    half: [0.379, 0.403, 0.403]
  - category: tv stand
    color: red
    centre: [-1.657, 2.184]
    yaw: -1.5708
    half: [0.246, 0.766, 0.574]
  - category: lamp
    color: purple
    centre: [-0.301, 2.023]
    yaw: 1.455
    half: [0.197, 0.197, 0.788]
  - category: bookshelf
    color: purple
    centre: [-2.245, 0.243]
    half: [0.185, 0.475, 0.95]
  person:
    start: [0.188, 0.383]
    heading: 0.0372
    shirt: brown
    speed: 0.41
  distractors:
  - start: [-1.397, -1.339]
    heading: 2.2503
    shirt: purple
    speed: 0.453
  walk_points:
  - [0.367, 1.524]
  - [-0.99, -0.875]
  - [1.898, -1.516]
- id: tracking-s31000-0138
  kind: tracking
  seed: 667212550
  instruction: follow the person in the grey shirt
  start: [1.046, -1.729, 2.8201]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.998, -1.257]
    half: [0.432, 0.912, 0.408]
  - category: armchair
    color: brown
    centre: [0.144, 0.126]
    yaw: 4.3491
    half: [0.427, 0.454, 0.454]
  - category: tv stand
    color: purple
    centre: [2.216, -0.331]
    yaw: 3.1416
    half: [0.214, 0.666, 0.499]
  - category: bookshelf
    color: yellow
    centre: [-0.207, 2.261]
    yaw: -1.5708
    half: [0.169, 0.434, 0.869]
  - category: lamp
    color: purple
    centre: [1.985, -2.243]
    yaw: 1.5708
    half: [0.187, 0.187, 0.75]
  person:
    start: [-0.429, -0.906]
    heading: 2.6324
    shirt: grey
    speed: 0.461
  distractors:
  - start: [-0.998, 0.842]
    heading: -2.4458
    shirt: orange
    speed: 0.411
  - start: [0.51, 1.385]
    heading: 1.9199
    shirt: green
    speed: 0.452
  walk_points:
  - [-0.546, -1.312]
  - [0.983, 1.442]
  - [-1.612, 1.363]
- id: tracking-s31000-0139
  kind: tracking
  seed: 71245191
  instruction: stay behind the person in the yellow shirt and follow them
  start: [1.569, 1.368, -2.8481]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.33, -1.983]
    yaw: 1.5708
    half: [0.447, 0.943, 0.422]
  - category: armchair
    color: yellow
    centre: [-2.06, -0.406]
    half: [0.37, 0.393, 0.393]
  - category: tv stand
    color: orange
    centre: [-1.355, 2.212]
    yaw: -1.5708
    half: [0.218, 0.679, 0.509]
  - category: bookshelf
    color: orange
    centre: [-2.238, 0.89]
    half: [0.192, 0.493, 0.986]
  person:
    start: [-0.039, 1.199]
    heading: -3.037
    shirt: yellow
    speed: 0.498
  distractors:
  - start: [1.774, -0.375]
    heading: 0.2649
    shirt: white
    speed: 0.444
  walk_points:
  - [-0.442, -0.001]
  - [1.365, -1.562]
  - [1.565, 0.964]
- id: tracking-s31000-0140
  kind: tracking
  seed: 174457679
  instruction: stay behind the person in the yellow shirt and follow them
  start: [-1.314, 1.772, -1.099]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.943, -0.674]
    half: [0.487, 1.029, 0.46]
  - category: armchair
    color: blue
    centre: [0.998, 0.049]
    yaw: -0.0228
    half: [0.434, 0.461, 0.461]
  - category: tv stand
    color: grey
    centre: [0.622, 2.211]
    yaw: -1.5708
    half: [0.219, 0.683, 0.512]
  - category: lamp
    color: white
    centre: [2.201, -2.242]
    yaw: 1.5708
    half: [0.188, 0.188, 0.75]
  - category: bookshelf
    color: yellow
    centre: [-2.253, 1.59]
    half: [0.177, 0.455, 0.909]
  person:
    start: [-0.435, -0.069]
    heading: -1.1255
    shirt: yellow
    speed: 0.41
  distractors:
  - start: [1.738, -1.36]
    heading: -2.0882
    shirt: orange
    speed: 0.472
  walk_points:
  - [0.621, -1.808]
  - [-0.393, 0.584]
  - [1.772, 1.386]
- id: tracking-s31000-0141
  kind: tracking
  seed: 1548484660
  instruction: keep following the person in green
  start: [1.463, 1.169, -1.6283]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.857, 2.023]
    yaw: -1.5708
    half: [0.407, 0.86, 0.385]
  - category: table
    color: white
    centre: [-0.354, -0.184]
    yaw: 0.3993
    half: [0.425, 0.638, 0.399]
  - category: lamp
    color: green
    centre: [-0.157, 1.197]
    yaw: 3.069
    half: [0.193, 0.193, 0.773]
  - category: bookshelf
    color: white
    centre: [0.85, -2.271]
    yaw: 1.5708
    half: [0.159, 0.408, 0.815]
  - category: plant
    color: white
    centre: [-2.225, 1.778]
    half: [0.205, 0.205, 0.456]
  - category: armchair
    color: purple
    centre: [-2.051, 0.285]
    half: [0.379, 0.402, 0.402]
  person:
    start: [1.362, -0.691]
    heading: -1.625
    shirt: green
    speed: 0.412
  distractors:
  - start: [0.113, -1.698]
    heading: 2.9365
    shirt: red
    speed: 0.444
  walk_points:
  - [1.707, -1.325]
  - [-1.509, -0.811]
  - [1.302, 1.354]
- id: tracking-s31000-0142
  kind: tracking
  seed: 1394770774
  instruction: keep following the person in red
  start: [1.205, -1.014, 2.647]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.938, -0.853]
    half: [0.492, 1.038, 0.465]
  - category: lamp
    color: blue
    centre: [-2.249, 2.096]
    half: [0.181, 0.181, 0.722]
  - category: plant
    color: orange
    centre: [-0.544, -1.508]
    yaw: 1.8734
    half: [0.245, 0.245, 0.544]
  - category: bookshelf
    color: yellow
    centre: [-0.549, 2.269]
    yaw: -1.5708
    half: [0.161, 0.413, 0.827]
  - category: tv stand
    color: green
    centre: [0.592, -2.208]
    yaw: 1.5708
    half: [0.222, 0.691, 0.518]
  - category: armchair
    color: orange
    centre: [1.373, 0.573]
    yaw: 0.0433
    half: [0.396, 0.42, 0.42]
  person:
    start: [-0.267, -0.109]
    heading: 2.5903
    shirt: red
    speed: 0.4
  distractors:
  - start: [-1.286, 1.623]
    heading: -1.1602
    shirt: brown
    speed: 0.428
  walk_points:
  - [-0.962, 1.496]
  - [1.882, 1.638]
  - [1.727, -0.783]
  - [-0.704, -0.667]
- id: tracking-s31000-0143
  kind: tracking
  seed: 1169745874
  instruction: go after the person in the purple shirt and keep them in sight
  start: [-1.778, -0.356, 0.0679]
  obstacles:
  - category: sofa
    color: green
    centre: [0.62, 1.95]
    yaw: -1.5708
    half: [0.48, 1.013, 0.453]
  - category: tv stand
    color: green
    centre: [-1.768, -2.219]
    yaw: 1.5708
    half: [0.211, 0.657, 0.493]
  - category: plant
    color: black
    centre: [-2.206, 1.15]
    half: [0.224, 0.224, 0.499]
  - category: armchair
    color: white
    centre: [1.85, -2.008]
    yaw: 1.5708
    half: [0.422, 0.448, 0.448]
  person:
    start: [0.148, -0.403]
    heading: -0.0248
    shirt: purple
    speed: 0.5
  distractors:
  - start: [-0.924, 1.03]
    heading: 2.1426
    shirt: blue
    speed: 0.445
  - start: [1.625, 0.839]
    heading: 2.2595
    shirt: red
    speed: 0.401
  walk_points:
  - [-0.293, -0.254]
  - [1.882, -0.985]
  - [-1.527, 1.751]
- id: tracking-s31000-0144
  kind: tracking
  seed: 2078471403
  instruction: go after the person in the red shirt and keep them in sight
  start: [-1.786, -1.326, 0.6392]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.979, 1.391]
    half: [0.451, 0.952, 0.426]
  - category: armchair
    color: green
    centre: [-0.534, 0.995]
    yaw: 3.4377
    half: [0.395, 0.419, 0.419]
  - category: plant
    color: blue
    centre: [0.651, 0.58]
    yaw: 4.6303
    half: [0.243, 0.243, 0.54]
  - category: lamp
    color: purple
    centre: [-1.276, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.724]
  - category: tv stand
    color: yellow
    centre: [-0.513, 2.203]
    yaw: -1.5708
    half: [0.227, 0.706, 0.529]
  person:
    start: [-0.224, -0.282]
    heading: 0.5895
    shirt: red
    speed: 0.484
  distractors:
  - start: [1.551, 0.579]
    heading: -2.9424
    shirt: blue
    speed: 0.425
  walk_points:
  - [1.257, 1.454]
  - [-1.218, -0.177]
  - [1.734, -1.72]
- id: tracking-s31000-0145
  kind: tracking
  seed: 280197112
  instruction: keep following the person in red
  start: [1.749, 1.602, -1.4734]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.433, 2.019]
    yaw: -1.5708
    half: [0.411, 0.868, 0.388]
  - category: table
    color: orange
    centre: [-0.783, 0.199]
    yaw: 0.3981
    half: [0.386, 0.579, 0.362]
  - category: bookshelf
    color: brown
    centre: [-2.252, -1.212]
    half: [0.178, 0.458, 0.915]
  - category: armchair
    color: purple
    centre: [0.701, -0.673]
    yaw: 3.1847
    half: [0.423, 0.45, 0.45]
  person:
    start: [1.876, -0.479]
    heading: -1.51
    shirt: red
    speed: 0.479
  distractors:
  - start: [-0.288, -0.846]
    heading: -1.7259
    shirt: green
  - start: [-1.782, -0.308]
    heading: 1.0127
    shirt: yellow
    speed: 0.471
  walk_points:
  - [1.757, 0.159]
  - [-0.266, -1.711]
  - [0.027, 1.618]
  - [-1.844, -0.071]
- id: tracking-s31000-0146
  kind: tracking
  seed: 1347772422
  instruction: go after the person in the orange shirt and keep them in sight
  start: [-0.764, -1.87, 1.2083]
  obstacles:
  - category: sofa
    color: black
    centre: [1.38, -1.961]
    yaw: 1.5708
    half: [0.469, 0.99, 0.443]
  - category: tv stand
    color: purple
    centre: [0.123, 2.193]
    yaw: -1.5708
    half: [0.237, 0.736, 0.552]
  - category: bookshelf
    color: yellow
    centre: [-2.239, 1.253]
    half: [0.191, 0.492, 0.984]
  - category: armchair
    color: brown
    centre: [-0.585, 0.842]
    yaw: 1.9207
    half: [0.375, 0.399, 0.399]
  person:
    start: [0.053, -0.401]
    heading: 1.063
    shirt: orange
    speed: 0.496
  distractors:
  - start: [-1.701, -0.134]
    heading: 3.0317
    shirt: green
    speed: 0.456
  - start: [1.485, 1.097]
    heading: -0.8789
    shirt: yellow
    speed: 0.461
  walk_points:
  - [-0.908, -1.843]
  - [1.105, -0.536]
  - [1.843, 1.611]
  - [-1.737, 0.186]
- id: tracking-s31000-0147
  kind: tracking
  seed: 2074993277
  instruction: follow the person in the brown shirt
  start: [-1.274, 1.256, -1.1956]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.016, -0.954]
    half: [0.414, 0.873, 0.391]
  - category: armchair
    color: orange
    centre: [0.056, -0.376]
    yaw: 0.3415
    half: [0.38, 0.404, 0.404]
  - category: lamp
    color: purple
    centre: [0.221, 1.698]
    yaw: 1.4174
    half: [0.201, 0.201, 0.804]
  - category: plant
    color: white
    centre: [-0.938, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.466]
  - category: tv stand
    color: white
    centre: [0.269, -2.222]
    yaw: 1.5708
    half: [0.208, 0.646, 0.485]
  person:
    start: [-0.821, -0.879]
    heading: -1.3617
    shirt: brown
    speed: 0.408
  distractors:
  - start: [1.431, -1.66]
    heading: 2.359
    shirt: green
    speed: 0.416
  - start: [0.439, 0.989]
    heading: -1.8028
    shirt: black
    speed: 0.458
  walk_points:
  - [0.729, 0.509]
  - [-1.453, 1.591]
  - [-0.525, -1.385]
- id: tracking-s31000-0148
  kind: tracking
  seed: 1340158467
  instruction: track the person wearing a brown top
  start: [1.225, 1.12, -2.0024]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.978, -0.747]
    yaw: 3.1416
    half: [0.452, 0.954, 0.427]
  - category: tv stand
    color: black
    centre: [1.637, 2.187]
    yaw: -1.5708
    half: [0.243, 0.755, 0.566]
  - category: table
    color: orange
    centre: [-1.216, 0.154]
    yaw: 4.3709
    half: [0.404, 0.606, 0.379]
  - category: lamp
    color: yellow
    centre: [2.222, 1.183]
    yaw: 3.1416
    half: [0.208, 0.208, 0.831]
  person:
    start: [0.394, -0.856]
    heading: -1.9687
    shirt: brown
  distractors:
  - start: [-1.153, 1.241]
    heading: -1.7509
    shirt: grey
    speed: 0.485
  walk_points:
  - [-0.689, 1.046]
  - [-1.883, -1.165]
  - [1.463, 0.923]
- id: tracking-s31000-0149
  kind: tracking
  seed: 243595935
  instruction: stay behind the person in the black shirt and follow them
  start: [1.816, 1.598, -2.8025]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.021, -1.353]
    yaw: 3.1416
    half: [0.409, 0.863, 0.386]
  - category: lamp
    color: black
    centre: [-0.307, -2.242]
    yaw: 1.5708
    half: [0.188, 0.188, 0.752]
  - category: table
    color: grey
    centre: [-1.256, -1.392]
    yaw: 4.7892
    half: [0.434, 0.651, 0.407]
  - category: plant
    color: orange
    centre: [0.221, 0.244]
    yaw: 1.8211
    half: [0.231, 0.231, 0.512]
  person:
    start: [0.232, 1.081]
    heading: -2.826
    shirt: black
    speed: 0.42
  distractors:
  - start: [-0.197, -0.608]
    heading: -3.1026
    shirt: brown
    speed: 0.451
  - start: [-1.375, 1.763]
    heading: 2.81
    shirt: red
    speed: 0.441
  walk_points:
  - [-0.448, 1.574]
  - [0.658, -1.387]
  - [-1.814, -0.154]
- id: tracking-s31000-0150
  kind: tracking
  seed: 1612637640
  instruction: follow the person wearing the grey shirt
  start: [-1.078, -1.563, 0.4618]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.0, 0.623]
    yaw: 3.1416
    half: [0.43, 0.907, 0.406]
  - category: tv stand
    color: orange
    centre: [-2.193, -0.696]
    half: [0.237, 0.736, 0.552]
  - category: bookshelf
    color: purple
    centre: [-1.305, 2.248]
    yaw: -1.5708
    half: [0.182, 0.467, 0.935]
  - category: lamp
    color: orange
    centre: [2.22, 2.249]
    yaw: -1.5708
    half: [0.181, 0.181, 0.723]
  person:
    start: [0.506, -0.469]
    heading: 0.6042
    shirt: grey
    speed: 0.463
  distractors:
  - start: [-1.248, 0.184]
    heading: 2.8887
    shirt: brown
    speed: 0.42
  - start: [1.653, -1.631]
    heading: 0.7248
    shirt: orange
    speed: 0.482
  walk_points:
  - [1.047, -0.31]
  - [-1.069, 1.211]
  - [-0.869, -1.73]
- id: tracking-s31000-0151
  kind: tracking
  seed: 1643335111
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [1.044, -0.776, 2.9058]
  obstacles:
  - category: sofa
    color: black
    centre: [1.972, 0.892]
    yaw: 3.1416
    half: [0.458, 0.966, 0.432]
  - category: table
    color: brown
    centre: [0.142, 0.699]
    yaw: 4.5702
    half: [0.429, 0.643, 0.402]
  - category: plant
    color: blue
    centre: [-2.226, -0.862]
    half: [0.204, 0.204, 0.453]
  - category: bookshelf
    color: grey
    centre: [1.918, -2.244]
    yaw: 1.5708
    half: [0.186, 0.478, 0.955]
  - category: armchair
    color: red
    centre: [2.063, -1.497]
    yaw: 3.1416
    half: [0.367, 0.39, 0.39]
  person:
    start: [-0.59, -0.307]
    heading: 2.8622
    shirt: yellow
    speed: 0.46
  distractors:
  - start: [-1.26, 1.418]
    heading: -0.9578
    shirt: purple
    speed: 0.465
  - start: [0.783, 1.831]
    heading: 1.5102
    shirt: green
    speed: 0.417
  walk_points:
  - [-1.292, 1.043]
  - [0.24, -1.125]
  - [0.696, 1.894]
- id: tracking-s31000-0152
  kind: tracking
  seed: 526713877
  instruction: follow the person wearing the red shirt
  start: [1.51, -0.04, 2.0818]
  obstacles:
  - category: sofa
    color: orange
    centre: [-2.02, -0.479]
    half: [0.41, 0.865, 0.387]
  - category: lamp
    color: green
    centre: [0.629, -2.245]
    yaw: 1.5708
    half: [0.185, 0.185, 0.74]
  - category: table
    color: orange
    centre: [0.15, -0.72]
    yaw: 3.2217
    half: [0.375, 0.562, 0.351]
  - category: tv stand
    color: black
    centre: [0.647, 2.19]
    yaw: -1.5708
    half: [0.24, 0.746, 0.56]
  - category: armchair
    color: black
    centre: [-1.502, -1.999]
    yaw: 1.5708
    half: [0.431, 0.458, 0.458]
  - category: bookshelf
    color: green
    centre: [2.272, -1.442]
    yaw: 3.1416
    half: [0.158, 0.406, 0.812]
  person:
    start: [0.375, 1.33]
    heading: 2.2625
    shirt: red
    speed: 0.462
  distractors:
  - start: [1.334, -1.72]
    heading: -0.99
    shirt: yellow
    speed: 0.488
  - start: [-1.828, 1.799]
    heading: 1.1146
    shirt: white
    speed: 0.461
  walk_points:
  - [-0.879, -0.829]
  - [-1.496, 1.87]
  - [0.623, 0.725]
- id: tracking-s31000-0153
  kind: tracking
  seed: 2095943430
  instruction: follow the person in the orange shirt
  start: [1.021, 1.498, -2.8757]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.055, -1.97]
    yaw: 1.5708
    half: [0.46, 0.971, 0.434]
  - category: table
    color: purple
    centre: [0.034, 0.067]
    yaw: 1.3957
    half: [0.436, 0.654, 0.409]
  - category: bookshelf
    color: black
    centre: [2.262, -1.764]
    yaw: 3.1416
    half: [0.168, 0.432, 0.863]
  - category: lamp
    color: orange
    centre: [-1.05, -1.073]
    yaw: 0.1332
    half: [0.212, 0.212, 0.847]
  person:
    start: [-0.867, 1.268]
    heading: -3.0201
    shirt: orange
    speed: 0.47
  distractors:
  - start: [-1.769, -1.849]
    heading: -1.2043
    shirt: white
    speed: 0.44
  - start: [1.608, -0.935]
    heading: -2.082
    shirt: purple
    speed: 0.448
  walk_points:
  - [1.371, 1.673]
  - [-1.178, 0.846]
  - [1.232, -0.842]
  - [-1.838, -1.504]
- id: tracking-s31000-0154
  kind: tracking
  seed: 1747980903
  instruction: track the person wearing a brown top
  start: [-1.039, -1.522, 1.5263]
  obstacles:
  - category: sofa
    color: orange
    centre: [2.017, 1.259]
    yaw: 3.1416
    half: [0.413, 0.871, 0.39]
  - category: tv stand
    color: red
    centre: [0.146, 2.22]
    yaw: -1.5708
    half: [0.21, 0.652, 0.489]
  - category: bookshelf
    color: green
    centre: [-2.261, 1.618]
    half: [0.169, 0.435, 0.869]
  - category: lamp
    color: green
    centre: [2.246, -0.218]
    yaw: 3.1416
    half: [0.184, 0.184, 0.737]
  - category: plant
    color: white
    centre: [-2.185, -0.575]
    half: [0.245, 0.245, 0.545]
  - category: table
    color: black
    centre: [1.494, -1.189]
    yaw: 1.396
    half: [0.384, 0.576, 0.36]
  person:
    start: [-0.977, 0.172]
    heading: 1.5342
    shirt: brown
    speed: 0.473
  distractors:
  - start: [0.62, 1.217]
    heading: 1.099
    shirt: orange
    speed: 0.458
  walk_points:
  - [-1.475, 0.593]
  - [0.78, 1.229]
  - [-1.214, -1.601]
- id: tracking-s31000-0155
  kind: tracking
  seed: 1501355926
  instruction: follow the person in the grey shirt
  start: [-1.919, 0.292, -0.0845]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.117, -1.952]
    yaw: 1.5708
    half: [0.478, 1.01, 0.452]
  - category: plant
    color: grey
    centre: [-1.094, 1.262]
    yaw: 2.8088
    half: [0.232, 0.232, 0.516]
  - category: armchair
    color: white
    centre: [1.776, 1.436]
    yaw: -0.2747
    half: [0.371, 0.394, 0.394]
  - category: lamp
    color: red
    centre: [0.877, 1.846]
    yaw: 4.4018
    half: [0.2, 0.2, 0.8]
  person:
    start: [-0.369, -0.147]
    heading: -0.2764
    shirt: grey
    speed: 0.46
  distractors:
  - start: [1.534, -0.508]
    heading: -1.0792
    shirt: white
    speed: 0.449
  walk_points:
  - [-1.734, -0.649]
  - [1.474, -1.83]
  - [-0.022, 1.138]
- id: tracking-s31000-0156
  kind: tracking
  seed: 385103628
  instruction: stay behind the person in the yellow shirt and follow them
  start: [-1.687, 1.72, -1.8345]
  obstacles:
  - category: sofa
    color: black
    centre: [1.954, 0.545]
    yaw: 3.1416
    half: [0.476, 1.005, 0.449]
  - category: tv stand
    color: purple
    centre: [-0.069, 2.216]
    yaw: -1.5708
    half: [0.214, 0.667, 0.5]
  - category: bookshelf
    color: purple
    centre: [2.247, -1.176]
    yaw: 3.1416
    half: [0.183, 0.471, 0.942]
  - category: lamp
    color: white
    centre: [-0.349, -0.675]
    yaw: 1.4011
    half: [0.2, 0.2, 0.802]
  - category: table
    color: black
    centre: [-0.604, 0.222]
    yaw: 1.8714
    half: [0.405, 0.608, 0.38]
  - category: plant
    color: brown
    centre: [1.257, 2.226]
    yaw: -1.5708
    half: [0.204, 0.204, 0.454]
  person:
    start: [-1.867, -0.073]
    heading: -1.6705
    shirt: yellow
    speed: 0.474
  distractors:
  - start: [-0.623, -1.777]
    heading: -1.7856
    shirt: green
    speed: 0.475
  walk_points:
  - [-1.196, 1.287]
  - [1.278, -1.751]
  - [-0.846, -1.718]
- id: tracking-s31000-0157
  kind: tracking
  seed: 1169369363
  instruction: go after the person in the yellow shirt and keep them in sight
  start: [-0.952, 1.265, -1.0556]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.981, 0.753]
    half: [0.449, 0.948, 0.424]
  - category: bookshelf
    color: red
    centre: [2.269, 0.805]
    yaw: 3.1416
    half: [0.161, 0.415, 0.829]
  - category: table
    color: green
    centre: [0.861, 0.328]
    yaw: 3.0104
    half: [0.377, 0.566, 0.354]
  - category: tv stand
    color: purple
    centre: [1.652, 2.183]
    yaw: -1.5708
    half: [0.247, 0.768, 0.576]
  person:
    start: [-0.138, -0.357]
    heading: -1.1056
    shirt: yellow
    speed: 0.484
  distractors:
  - start: [-1.63, -0.936]
    heading: -2.9987
    shirt: grey
    speed: 0.467
  - start: [1.827, -1.331]
    heading: 2.0364
    shirt: brown
  walk_points:
  - [0.132, 1.373]
  - [1.879, -0.108]
  - [-1.698, -0.915]
  - [0.507, -1.858]
- id: tracking-s31000-0158
  kind: tracking
  seed: 1144181864
  instruction: keep following the person in black
  start: [-1.02, -1.558, 0.9648]
  obstacles:
  - category: sofa
    color: grey
    centre: [-2.02, 1.044]
    half: [0.41, 0.866, 0.387]
  - category: lamp
    color: grey
    centre: [0.701, 2.25]
    yaw: -1.5708
    half: [0.18, 0.18, 0.721]
  - category: armchair
    color: blue
    centre: [-0.537, 0.58]
    yaw: 1.7131
    half: [0.416, 0.442, 0.442]
  - category: bookshelf
    color: yellow
    centre: [-1.537, -2.264]
    yaw: 1.5708
    half: [0.166, 0.427, 0.853]
  person:
    start: [0.06, -0.339]
    heading: 0.8459
    shirt: black
    speed: 0.414
  distractors:
  - start: [0.964, -1.824]
    heading: 2.1425
    shirt: orange
    speed: 0.453
  walk_points:
  - [0.702, 1.256]
  - [-0.463, -1.598]
  - [1.818, -1.752]
- id: tracking-s31000-0159
  kind: tracking
  seed: 552078384
  instruction: go after the person in the orange shirt and keep them in sight
  start: [1.919, 1.617, -1.7855]
  obstacles:
  - category: sofa
    color: white
    centre: [0.879, -1.952]
    yaw: 1.5708
    half: [0.478, 1.009, 0.451]
  - category: plant
    color: green
    centre: [2.222, -1.305]
    yaw: 3.1416
    half: [0.208, 0.208, 0.463]
  - category: table
    color: brown
    centre: [-1.741, -0.153]
    yaw: 0.3155
    half: [0.393, 0.59, 0.369]
  - category: bookshelf
    color: green
    centre: [-1.738, -2.249]
    yaw: 1.5708
    half: [0.181, 0.466, 0.931]
  person:
    start: [1.865, -0.006]
    heading: -1.6036
    shirt: orange
    speed: 0.425
  distractors:
  - start: [-0.075, 0.355]
    heading: 0.7757
    shirt: green
    speed: 0.416
  - start: [-0.676, -1.501]
    heading: -2.7829
    shirt: yellow
    speed: 0.424
  walk_points:
  - [-0.394, -0.834]
  - [0.405, 1.235]
  - [1.789, -0.53]
- id: tracking-s31000-0160
  kind: tracking
  seed: 1355403706
  instruction: track the person wearing a brown top
  start: [0.428, 1.783, -1.4082]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.958, -1.046]
    yaw: 3.1416
    half: [0.472, 0.997, 0.446]
  - category: lamp
    color: purple
    centre: [-2.232, 2.023]
    half: [0.198, 0.198, 0.79]
  - category: table
    color: yellow
    centre: [-0.599, 0.138]
    yaw: 1.7061
    half: [0.389, 0.584, 0.365]
  - category: armchair
    color: black
    centre: [-2.057, -1.587]
    half: [0.373, 0.396, 0.396]
  person:
    start: [0.585, -0.083]
    heading: -1.4873
    shirt: brown
    speed: 0.419
  distractors:
  - start: [-0.876, 1.037]
    heading: 2.0111
    shirt: orange
    speed: 0.464
  walk_points:
  - [-0.382, -1.116]
  - [0.924, 1.572]
  - [-1.739, 1.052]
- id: tracking-s31000-0161
  kind: tracking
  seed: 747007292
  instruction: keep following the person in red
  start: [0.953, -1.824, 2.235]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.978, -0.237]
    half: [0.452, 0.954, 0.427]
  - category: tv stand
    color: grey
    centre: [2.219, -1.525]
    yaw: 3.1416
    half: [0.211, 0.656, 0.492]
  - category: armchair
    color: black
    centre: [1.03, 1.571]
    yaw: 3.4115
    half: [0.362, 0.385, 0.385]
  - category: table
    color: grey
    centre: [0.708, 0.439]
    yaw: 1.927
    half: [0.41, 0.616, 0.385]
  person:
    start: [-0.115, -0.522]
    heading: 2.2577
    shirt: red
    speed: 0.408
  distractors:
  - start: [-1.06, 1.365]
    heading: -2.8987
    shirt: purple
    speed: 0.475
  walk_points:
  - [0.374, -1.834]
  - [-1.193, 1.895]
  - [-1.806, -1.805]
  - [1.82, -0.188]
- id: tracking-s31000-0162
  kind: tracking
  seed: 58608890
  instruction: track the person wearing a yellow top
  start: [1.467, 1.415, -2.203]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.964, -1.265]
    yaw: 3.1416
    half: [0.466, 0.983, 0.44]
  - category: table
    color: black
    centre: [-0.456, 1.589]
    yaw: -0.1086
    half: [0.364, 0.546, 0.341]
  - category: bookshelf
    color: red
    centre: [2.261, 1.943]
    yaw: 3.1416
    half: [0.169, 0.434, 0.868]
  - category: lamp
    color: green
    centre: [-1.899, 2.244]
    yaw: -1.5708
    half: [0.186, 0.186, 0.744]
  person:
    start: [0.438, 0.072]
    heading: -2.2247
    shirt: yellow
    speed: 0.481
  distractors:
  - start: [-1.02, -1.281]
    heading: -1.2032
    shirt: black
    speed: 0.484
  - start: [-0.982, 0.599]
    heading: -2.6487
    shirt: white
    speed: 0.486
  walk_points:
  - [-1.488, 1.063]
  - [-0.16, -1.374]
  - [1.591, 0.694]
- id: tracking-s31000-0163
  kind: tracking
  seed: 390191670
  instruction: stay behind the person in the brown shirt and follow them
  start: [1.676, 0.801, -2.449]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.99, -1.057]
    yaw: 3.1416
    half: [0.44, 0.929, 0.416]
  - category: tv stand
    color: yellow
    centre: [-2.201, 1.321]
    half: [0.229, 0.713, 0.535]
  - category: table
    color: yellow
    centre: [-1.101, 0.785]
    yaw: 4.8361
    half: [0.368, 0.551, 0.345]
  - category: lamp
    color: orange
    centre: [1.066, -2.217]
    yaw: 1.5708
    half: [0.213, 0.213, 0.851]
  person:
    start: [0.137, -0.57]
    heading: -2.4138
    shirt: brown
    speed: 0.483
  distractors:
  - start: [-0.98, -1.594]
    heading: -1.3824
    shirt: purple
    speed: 0.432
  walk_points:
  - [-0.283, -1.514]
  - [1.587, 0.614]
  - [-1.175, 1.733]
- id: tracking-s31000-0164
  kind: tracking
  seed: 866227862
  instruction: keep following the person in orange
  start: [-1.47, -1.459, 0.496]
  obstacles:
  - category: sofa
    color: white
    centre: [2.005, -0.555]
    yaw: 3.1416
    half: [0.425, 0.897, 0.401]
  - category: plant
    color: white
    centre: [0.148, 1.214]
    yaw: 1.6175
    half: [0.231, 0.231, 0.514]
  - category: armchair
    color: black
    centre: [-0.397, 2.049]
    yaw: -1.5708
    half: [0.381, 0.405, 0.405]
  - category: bookshelf
    color: blue
    centre: [1.656, 2.241]
    yaw: -1.5708
    half: [0.189, 0.485, 0.969]
  - category: table
    color: purple
    centre: [-1.466, 0.391]
    yaw: 0.3752
    half: [0.419, 0.629, 0.393]
  person:
    start: [-0.085, -0.651]
    heading: 0.5278
    shirt: orange
    speed: 0.405
  distractors:
  - start: [1.624, 1.475]
    heading: -0.7306
    shirt: grey
    speed: 0.429
  - start: [-0.719, 1.056]
    heading: 2.6013
    shirt: yellow
    speed: 0.479
  walk_points:
  - [-0.106, 0.111]
  - [1.664, 1.304]
  - [-1.218, -1.872]
- id: tracking-s31000-0165
  kind: tracking
  seed: 69024448
  instruction: follow the person in the orange shirt
  start: [-1.813, 1.634, -0.3498]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.966, 1.17]
    yaw: 3.1416
    half: [0.464, 0.979, 0.438]
  - category: lamp
    color: grey
    centre: [0.371, -0.624]
    yaw: 1.8516
    half: [0.208, 0.208, 0.83]
  - category: plant
    color: white
    centre: [2.204, -2.197]
    yaw: 3.1416
    half: [0.226, 0.226, 0.502]
  - category: table
    color: brown
    centre: [0.246, -1.639]
    yaw: 1.9387
    half: [0.436, 0.654, 0.409]
  - category: tv stand
    color: grey
    centre: [-2.188, -0.825]
    half: [0.242, 0.753, 0.565]
  person:
    start: [-0.015, 0.582]
    heading: -0.5297
    shirt: orange
    speed: 0.435
  distractors:
  - start: [-1.243, -1.756]
    heading: -0.3596
    shirt: grey
    speed: 0.482
  walk_points:
  - [-1.103, -0.198]
  - [0.566, 1.582]
  - [-1.641, 1.893]
- id: tracking-s31000-0166
  kind: tracking
  seed: 427317836
  instruction: follow the person in the purple shirt
  start: [0.836, -1.845, 1.8967]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.014, 0.649]
    yaw: 3.1416
    half: [0.416, 0.878, 0.393]
  - category: plant
    color: purple
    centre: [-1.966, 1.404]
    yaw: 4.4453
    half: [0.229, 0.229, 0.509]
  - category: armchair
    color: orange
    centre: [-2.018, -0.475]
    half: [0.412, 0.438, 0.438]
  - category: bookshelf
    color: orange
    centre: [-2.262, -1.791]
    half: [0.168, 0.433, 0.866]
  person:
    start: [-0.084, -0.143]
    heading: 2.0667
    shirt: purple
    speed: 0.459
  distractors:
  - start: [-1.002, 1.386]
    heading: -1.1811
    shirt: orange
    speed: 0.402
  walk_points:
  - [0.629, 0.96]
  - [-0.476, -1.068]
  - [1.74, -1.018]
- id: tracking-s31000-0167
  kind: tracking
  seed: 1766837961
  instruction: track the person wearing a red top
  start: [1.665, -1.548, 2.6083]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.608, 1.952]
    yaw: -1.5708
    half: [0.478, 1.009, 0.451]
  - category: plant
    color: green
    centre: [-1.086, 0.898]
    yaw: 3.4932
    half: [0.206, 0.206, 0.458]
  - category: bookshelf
    color: green
    centre: [-2.259, -1.818]
    half: [0.171, 0.439, 0.877]
  - category: lamp
    color: brown
    centre: [-2.221, 2.239]
    yaw: -1.5708
    half: [0.191, 0.191, 0.764]
  person:
    start: [0.18, -0.291]
    heading: 2.4395
    shirt: red
    speed: 0.489
  distractors:
  - start: [1.451, 1.446]
    heading: 3.108
    shirt: green
    speed: 0.401
  - start: [-1.26, -1.928]
    heading: -2.8116
    shirt: black
    speed: 0.476
  walk_points:
  - [1.03, 1.655]
  - [1.665, -0.763]
  - [-1.084, -1.488]
- id: tracking-s31000-0168
  kind: tracking
  seed: 1284107476
  instruction: follow the person wearing the brown shirt
  start: [1.663, -0.505, 2.4886]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.461, 2.024]
    yaw: -1.5708
    half: [0.406, 0.857, 0.383]
  - category: lamp
    color: black
    centre: [0.943, -2.231]
    yaw: 1.5708
    half: [0.199, 0.199, 0.797]
  - category: tv stand
    color: brown
    centre: [-2.2, -1.579]
    half: [0.23, 0.715, 0.536]
  - category: armchair
    color: black
    centre: [-1.079, -2.028]
    yaw: 1.5708
    half: [0.402, 0.427, 0.427]
  - category: bookshelf
    color: orange
    centre: [-2.271, -0.216]
    half: [0.159, 0.408, 0.816]
  - category: table
    color: red
    centre: [-0.375, -0.675]
    yaw: 1.8795
    half: [0.429, 0.643, 0.402]
  person:
    start: [0.052, 0.758]
    heading: 2.4767
    shirt: brown
    speed: 0.403
  distractors:
  - start: [-1.61, 0.897]
    heading: 0.5755
    shirt: white
    speed: 0.419
  walk_points:
  - [1.822, 0.74]
  - [-1.042, 1.706]
  - [1.291, -1.468]
- id: tracking-s31000-0169
  kind: tracking
  seed: 1543265052
  instruction: follow the person in the white shirt
  start: [0.431, -1.478, 1.4119]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.359, -2.014]
    yaw: 1.5708
    half: [0.416, 0.879, 0.393]
  - category: tv stand
    color: grey
    centre: [1.485, -2.196]
    yaw: 1.5708
    half: [0.234, 0.726, 0.545]
  - category: table
    color: brown
    centre: [-0.701, 0.088]
    yaw: 3.3444
    half: [0.38, 0.57, 0.356]
  - category: bookshelf
    color: yellow
    centre: [1.069, 2.264]
    yaw: -1.5708
    half: [0.166, 0.427, 0.853]
  - category: armchair
    color: purple
    centre: [1.995, -0.373]
    yaw: 3.1416
    half: [0.435, 0.462, 0.462]
  person:
    start: [0.359, 0.634]
    heading: 1.6051
    shirt: white
    speed: 0.419
  distractors:
  - start: [-1.504, 1.136]
    heading: -1.0597
    shirt: black
    speed: 0.44
  walk_points:
  - [0.627, -0.074]
  - [-1.716, -0.053]
  - [-0.469, 1.727]
  - [1.897, 1.679]
- id: tracking-s31000-0170
  kind: tracking
  seed: 343987793
  instruction: go after the person in the blue shirt and keep them in sight
  start: [-1.707, -1.787, 1.2471]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.384, 1.99]
    yaw: -1.5708
    half: [0.44, 0.929, 0.415]
  - category: armchair
    color: white
    centre: [2.021, 1.974]
    yaw: 3.1416
    half: [0.409, 0.434, 0.434]
  - category: tv stand
    color: brown
    centre: [-2.212, 0.082]
    half: [0.218, 0.677, 0.508]
  - category: lamp
    color: black
    centre: [1.539, -1.943]
    yaw: -0.3406
    half: [0.21, 0.21, 0.841]
  - category: bookshelf
    color: orange
    centre: [0.597, -2.245]
    yaw: 1.5708
    half: [0.185, 0.476, 0.953]
  - category: table
    color: green
    centre: [0.506, -0.982]
    yaw: 3.117
    half: [0.378, 0.567, 0.355]
  person:
    start: [-0.954, -0.093]
    heading: 1.1526
    shirt: blue
    speed: 0.438
  distractors:
  - start: [0.637, 1.94]
    heading: 1.6854
    shirt: purple
    speed: 0.462
  walk_points:
  - [-1.243, 0.156]
  - [1.771, 0.928]
  - [-1.842, -1.89]
- id: tracking-s31000-0171
  kind: tracking
  seed: 957797902
  instruction: follow the person wearing the white shirt
  start: [-1.758, -0.811, 0.8093]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.011, -1.966]
    yaw: 1.5708
    half: [0.464, 0.979, 0.438]
  - category: tv stand
    color: grey
    centre: [2.183, 0.545]
    yaw: 3.1416
    half: [0.247, 0.768, 0.576]
  - category: armchair
    color: purple
    centre: [2.029, -1.42]
    yaw: 3.1416
    half: [0.401, 0.426, 0.426]
  - category: lamp
    color: brown
    centre: [0.842, 1.453]
    yaw: 1.8184
    half: [0.2, 0.2, 0.8]
  - category: plant
    color: red
    centre: [-1.419, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.468]
  person:
    start: [-0.817, 0.591]
    heading: 0.9797
    shirt: white
    speed: 0.49
  distractors:
  - start: [0.966, -0.146]
    heading: -2.8667
    shirt: red
    speed: 0.458
  walk_points:
  - [-0.097, 0.379]
  - [-1.529, -1.279]
  - [-1.884, 1.533]
- id: tracking-s31000-0172
  kind: tracking
  seed: 151010724
  instruction: follow the person wearing the blue shirt
  start: [-1.146, 0.996, -1.0623]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.952, -1.971]
    yaw: 1.5708
    half: [0.459, 0.968, 0.433]
  - category: bookshelf
    color: brown
    centre: [0.348, 2.256]
    yaw: -1.5708
    half: [0.174, 0.446, 0.892]
  - category: armchair
    color: purple
    centre: [1.57, -2.009]
    yaw: 1.5708
    half: [0.421, 0.447, 0.447]
  - category: plant
    color: orange
    centre: [-1.766, 1.73]
    yaw: 0.0174
    half: [0.211, 0.211, 0.468]
  - category: table
    color: yellow
    centre: [1.348, 0.169]
    yaw: 1.6975
    half: [0.375, 0.563, 0.352]
  - category: tv stand
    color: yellow
    centre: [2.227, 1.545]
    yaw: 3.1416
    half: [0.203, 0.63, 0.473]
  person:
    start: [-0.453, -0.604]
    heading: -1.1623
    shirt: blue
    speed: 0.485
  distractors:
  - start: [1.469, -0.926]
    heading: -2.1322
    shirt: orange
    speed: 0.409
  - start: [1.253, 1.289]
    heading: 2.9028
    shirt: brown
    speed: 0.452
  walk_points:
  - [1.237, 1.173]
  - [-1.518, 0.874]
  - [1.863, -0.969]
- id: tracking-s31000-0173
  kind: tracking
  seed: 1736974945
  instruction: follow the person wearing the orange shirt
  start: [1.534, 0.401, 2.6425]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.97, -1.079]
    half: [0.46, 0.971, 0.434]
  - category: armchair
    color: grey
    centre: [-0.882, -0.191]
    yaw: 3.2705
    half: [0.385, 0.409, 0.409]
  - category: table
    color: black
    centre: [1.542, -0.888]
    yaw: 1.801
    half: [0.375, 0.562, 0.352]
  - category: tv stand
    color: red
    centre: [-0.091, -2.203]
    yaw: 1.5708
    half: [0.227, 0.707, 0.53]
  - category: lamp
    color: black
    centre: [1.867, 1.209]
    yaw: -0.3826
    half: [0.189, 0.189, 0.757]
  - category: bookshelf
    color: yellow
    centre: [-0.604, 2.238]
    yaw: -1.5708
    half: [0.192, 0.492, 0.985]
  person:
    start: [0.144, 1.319]
    heading: 2.5579
    shirt: orange
    speed: 0.411
  distractors:
  - start: [-1.766, 0.83]
    heading: -0.3359
    shirt: grey
    speed: 0.458
  walk_points:
  - [1.228, 0.148]
  - [-0.587, -1.151]
  - [-1.573, 0.76]
- id: tracking-s31000-0174
  kind: tracking
  seed: 107992362
  instruction: keep following the person in green
  start: [-0.738, 1.878, -1.3434]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.022, -0.726]
    half: [0.408, 0.861, 0.385]
  - category: bookshelf
    color: black
    centre: [2.252, 0.27]
    yaw: 3.1416
    half: [0.178, 0.458, 0.915]
  - category: plant
    color: green
    centre: [1.179, 0.482]
    yaw: 0.205
    half: [0.246, 0.246, 0.547]
  - category: lamp
    color: red
    centre: [0.705, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.865]
  - category: tv stand
    color: yellow
    centre: [-2.224, 1.754]
    half: [0.206, 0.642, 0.482]
  person:
    start: [-0.084, 0.36]
    heading: -1.1643
    shirt: green
    speed: 0.488
  distractors:
  - start: [1.87, 1.613]
    heading: -2.6937
    shirt: white
    speed: 0.434
  walk_points:
  - [0.938, -1.069]
  - [-0.933, 1.353]
  - [1.715, 1.602]
  - [-1.049, -1.779]
- id: tracking-s31000-0175
  kind: tracking
  seed: 790444435
  instruction: go after the person in the brown shirt and keep them in sight
  start: [-0.623, 1.36, -1.1547]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.958, -0.969]
    half: [0.472, 0.996, 0.446]
  - category: plant
    color: white
    centre: [2.214, -0.085]
    yaw: 3.1416
    half: [0.216, 0.216, 0.481]
  - category: armchair
    color: brown
    centre: [-2.056, 1.244]
    half: [0.374, 0.397, 0.397]
  - category: bookshelf
    color: grey
    centre: [1.868, -2.249]
    yaw: 1.5708
    half: [0.181, 0.466, 0.932]
  - category: lamp
    color: red
    centre: [-1.016, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.722]
  person:
    start: [0.107, -0.147]
    heading: -1.1193
    shirt: brown
    speed: 0.456
  distractors:
  - start: [1.586, -1.541]
    heading: 2.3963
    shirt: grey
    speed: 0.49
  walk_points:
  - [-0.416, -0.812]
  - [1.607, -1.397]
  - [-0.826, 1.439]
  - [1.568, 1.372]
- id: tracking-s31000-0176
  kind: tracking
  seed: 2130528984
  instruction: keep following the person in green
  start: [0.375, 0.973, -2.6571]
  obstacles:
  - category: sofa
    color: black
    centre: [1.936, -0.34]
    yaw: 3.1416
    half: [0.494, 1.043, 0.467]
  - category: bookshelf
    color: grey
    centre: [-2.262, 0.177]
    half: [0.168, 0.432, 0.863]
  - category: armchair
    color: green
    centre: [-0.549, -0.806]
    yaw: 3.2116
    half: [0.426, 0.453, 0.453]
  - category: table
    color: orange
    centre: [1.416, 1.737]
    yaw: 4.5242
    half: [0.401, 0.601, 0.376]
  - category: lamp
    color: yellow
    centre: [-2.244, -1.457]
    half: [0.186, 0.186, 0.743]
  person:
    start: [-1.236, 0.404]
    heading: -2.8017
    shirt: green
    speed: 0.421
  distractors:
  - start: [-1.933, 1.794]
    heading: -1.8257
    shirt: black
    speed: 0.487
  walk_points:
  - [-1.042, 1.748]
  - [0.765, -1.408]
  - [-1.468, -1.462]
- id: tracking-s31000-0177
  kind: tracking
  seed: 288440774
  instruction: follow the person wearing the yellow shirt
  start: [-1.946, 1.362, -1.1951]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.941, 0.756]
    yaw: 3.1416
    half: [0.489, 1.033, 0.462]
  - category: bookshelf
    color: white
    centre: [2.254, -1.922]
    yaw: 3.1416
    half: [0.176, 0.452, 0.904]
  - category: table
    color: yellow
    centre: [-0.486, 0.967]
    yaw: 1.9075
    half: [0.422, 0.633, 0.396]
  - category: tv stand
    color: orange
    centre: [-0.657, 2.219]
    yaw: -1.5708
    half: [0.211, 0.655, 0.491]
  person:
    start: [-1.388, -0.551]
    heading: -1.2871
    shirt: yellow
    speed: 0.474
  distractors:
  - start: [1.483, -0.811]
    heading: 0.9618
    shirt: brown
    speed: 0.405
  walk_points:
  - [0.646, 1.82]
  - [-1.745, 0.694]
  - [0.081, -0.454]
- id: tracking-s31000-0178
  kind: tracking
  seed: 771942696
  instruction: follow the person in the red shirt
  start: [-1.604, -1.888, 0.3278]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.972, 1.103]
    yaw: 3.1416
    half: [0.458, 0.966, 0.432]
  - category: bookshelf
    color: yellow
    centre: [0.717, 2.267]
    yaw: -1.5708
    half: [0.163, 0.42, 0.84]
  - category: armchair
    color: brown
    centre: [-0.523, 0.034]
    yaw: 4.5983
    half: [0.364, 0.387, 0.387]
  - category: tv stand
    color: brown
    centre: [1.486, -2.187]
    yaw: 1.5708
    half: [0.243, 0.757, 0.568]
  - category: lamp
    color: grey
    centre: [2.211, -0.847]
    yaw: 3.1416
    half: [0.219, 0.219, 0.877]
  person:
    start: [0.073, -1.404]
    heading: 0.2814
    shirt: red
    speed: 0.435
  distractors:
  - start: [-1.002, 1.935]
    heading: 0.8865
    shirt: green
    speed: 0.408
  walk_points:
  - [-0.148, -1.431]
  - [0.754, 0.817]
  - [-1.898, 0.308]
- id: tracking-s31000-0179
  kind: tracking
  seed: 2055689698
  instruction: follow the person in the red shirt
  start: [1.654, -1.237, 2.5418]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.038, 1.973]
    yaw: -1.5708
    half: [0.457, 0.966, 0.432]
  - category: tv stand
    color: black
    centre: [-2.219, -0.677]
    half: [0.211, 0.656, 0.492]
  - category: lamp
    color: white
    centre: [1.244, -2.228]
    yaw: 1.5708
    half: [0.202, 0.202, 0.807]
  - category: bookshelf
    color: yellow
    centre: [2.266, -0.385]
    yaw: 3.1416
    half: [0.164, 0.421, 0.842]
  person:
    start: [-0.234, -0.211]
    heading: 2.6437
    shirt: red
    speed: 0.466
  distractors:
  - start: [-0.908, 1.785]
    heading: -0.189
    shirt: blue
    speed: 0.418
  walk_points:
  - [1.167, -0.537]
  - [-1.776, 1.191]
  - [-1.512, -1.723]
- id: tracking-s31000-0180
  kind: tracking
  seed: 1262321624
  instruction: follow the person in the grey shirt
  start: [1.083, -0.996, 2.9199]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.242, -2.01]
    yaw: 1.5708
    half: [0.42, 0.886, 0.397]
  - category: table
    color: blue
    centre: [0.026, 0.545]
    yaw: -0.1799
    half: [0.408, 0.612, 0.382]
  - category: tv stand
    color: black
    centre: [-2.212, -0.792]
    half: [0.218, 0.679, 0.51]
  - category: lamp
    color: green
    centre: [2.224, -1.241]
    yaw: 3.1416
    half: [0.206, 0.206, 0.824]
  - category: bookshelf
    color: white
    centre: [1.904, -2.262]
    yaw: 1.5708
    half: [0.168, 0.433, 0.866]
  - category: plant
    color: blue
    centre: [-1.943, 0.735]
    yaw: 4.9804
    half: [0.246, 0.246, 0.547]
  person:
    start: [-0.629, -0.683]
    heading: 2.9608
    shirt: grey
    speed: 0.456
  distractors:
  - start: [-0.079, 1.903]
    heading: -2.3707
    shirt: brown
    speed: 0.465
  walk_points:
  - [-1.197, -0.945]
  - [1.318, -1.457]
  - [-0.429, 1.863]
  - [1.879, 1.692]
- id: tracking-s31000-0181
  kind: tracking
  seed: 2023094452
  instruction: track the person wearing a white top
  start: [1.765, -0.647, -2.2999]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.251, 2.003]
    yaw: -1.5708
    half: [0.427, 0.902, 0.404]
  - category: tv stand
    color: purple
    centre: [2.198, 0.595]
    yaw: 3.1416
    half: [0.232, 0.722, 0.541]
  - category: bookshelf
    color: yellow
    centre: [0.541, 2.258]
    yaw: -1.5708
    half: [0.172, 0.443, 0.887]
  - category: lamp
    color: grey
    centre: [-2.219, 0.993]
    half: [0.211, 0.211, 0.845]
  - category: table
    color: white
    centre: [-0.647, 0.016]
    yaw: 2.775
    half: [0.398, 0.597, 0.373]
  person:
    start: [0.277, -1.853]
    heading: -2.4605
    shirt: white
    speed: 0.479
  distractors:
  - start: [-1.767, -1.088]
    heading: -0.3879
    shirt: green
    speed: 0.498
  - start: [0.804, 1.343]
    heading: 0.0772
    shirt: red
    speed: 0.429
  walk_points:
  - [-1.897, -0.703]
  - [1.281, -1.029]
  - [0.897, 1.339]
- id: tracking-s31000-0182
  kind: tracking
  seed: 980085922
  instruction: track the person wearing a red top
  start: [-0.705, -1.626, 0.582]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.955, -0.399]
    half: [0.475, 1.002, 0.448]
  - category: lamp
    color: green
    centre: [0.623, 0.578]
    yaw: 3.1734
    half: [0.188, 0.188, 0.754]
  - category: armchair
    color: blue
    centre: [-2.064, 1.104]
    half: [0.366, 0.389, 0.389]
  - category: tv stand
    color: white
    centre: [-1.494, 2.221]
    yaw: -1.5708
    half: [0.209, 0.651, 0.488]
  - category: plant
    color: green
    centre: [2.212, 0.172]
    yaw: 3.1416
    half: [0.218, 0.218, 0.483]
  person:
    start: [0.723, -0.835]
    heading: 0.5058
    shirt: red
    speed: 0.435
  distractors:
  - start: [-0.289, 0.456]
    heading: -0.9883
    shirt: grey
    speed: 0.452
  - start: [1.813, 0.964]
    heading: -0.4436
    shirt: purple
    speed: 0.474
  walk_points:
  - [-0.539, -1.366]
  - [1.696, 1.42]
  - [1.794, -1.016]
- id: tracking-s31000-0183
  kind: tracking
  seed: 20285423
  instruction: follow the person wearing the brown shirt
  start: [-1.677, -1.536, 0.0173]
  obstacles:
  - category: sofa
    color: green
    centre: [2.016, -1.143]
    yaw: 3.1416
    half: [0.414, 0.874, 0.391]
  - category: tv stand
    color: yellow
    centre: [2.227, 1.445]
    yaw: 3.1416
    half: [0.203, 0.633, 0.475]
  - category: bookshelf
    color: purple
    centre: [0.276, -2.266]
    yaw: 1.5708
    half: [0.164, 0.421, 0.841]
  - category: lamp
    color: blue
    centre: [-2.219, 1.441]
    half: [0.211, 0.211, 0.845]
  - category: plant
    color: purple
    centre: [-1.678, 2.191]
    yaw: -1.5708
    half: [0.239, 0.239, 0.532]
  - category: table
    color: blue
    centre: [-0.432, 0.42]
    yaw: 1.5883
    half: [0.428, 0.641, 0.401]
  person:
    start: [0.32, -1.235]
    heading: 0.1494
    shirt: brown
    speed: 0.486
  distractors:
  - start: [0.195, 1.584]
    heading: 2.0813
    shirt: black
    speed: 0.442
  - start: [-1.815, 0.596]
    heading: 0.9367
    shirt: yellow
    speed: 0.453
  walk_points:
  - [0.649, -0.411]
  - [0.523, 1.886]
  - [-1.427, -1.596]
  - [-1.733, 0.719]
- id: tracking-s31000-0184
  kind: tracking
  seed: 1238169870
  instruction: go after the person in the brown shirt and keep them in sight
  start: [-0.583, -1.725, 0.8777]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.943, -0.976]
    half: [0.487, 1.029, 0.46]
  - category: table
    color: brown
    centre: [-0.579, 0.033]
    yaw: -0.2978
    half: [0.41, 0.615, 0.384]
  - category: bookshelf
    color: black
    centre: [2.266, 0.45]
    yaw: 3.1416
    half: [0.164, 0.423, 0.845]
  - category: lamp
    color: black
    centre: [1.803, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.845]
  person:
    start: [0.641, -0.346]
    heading: 0.8451
    shirt: brown
    speed: 0.493
  distractors:
  - start: [-1.005, 1.173]
    heading: -0.4437
    shirt: orange
    speed: 0.464
  - start: [1.923, 1.787]
    heading: -2.1919
    shirt: blue
    speed: 0.493
  walk_points:
  - [1.174, -0.407]
  - [-0.953, 1.735]
  - [-0.645, -1.591]
- id: tracking-s31000-0185
  kind: tracking
  seed: 1599884022
  instruction: follow the person in the red shirt
  start: [-1.934, -1.272, 0.0738]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.953, 0.557]
    half: [0.477, 1.007, 0.451]
  - category: plant
    color: brown
    centre: [2.12, 2.226]
    yaw: -1.5708
    half: [0.204, 0.204, 0.453]
  - category: bookshelf
    color: blue
    centre: [0.358, 2.241]
    yaw: -1.5708
    half: [0.189, 0.486, 0.971]
  - category: armchair
    color: green
    centre: [0.235, -0.232]
    yaw: 2.946
    half: [0.425, 0.452, 0.452]
  person:
    start: [-0.235, -1.346]
    heading: -0.0433
    shirt: red
    speed: 0.413
  distractors:
  - start: [1.172, 0.58]
    heading: -0.9189
    shirt: blue
    speed: 0.454
  - start: [1.306, -1.642]
    heading: -0.366
    shirt: black
    speed: 0.406
  walk_points:
  - [1.772, 0.831]
  - [-1.384, -1.693]
  - [-0.717, 1.636]
- id: tracking-s31000-0186
  kind: tracking
  seed: 1309962452
  instruction: track the person wearing a black top
  start: [-1.333, 1.94, -0.463]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.975, -1.405]
    half: [0.455, 0.961, 0.43]
  - category: armchair
    color: orange
    centre: [0.417, -0.438]
    yaw: 0.2923
    half: [0.435, 0.462, 0.462]
  - category: lamp
    color: purple
    centre: [2.234, 1.293]
    yaw: 3.1416
    half: [0.196, 0.196, 0.786]
  - category: bookshelf
    color: yellow
    centre: [0.108, -2.244]
    yaw: 1.5708
    half: [0.186, 0.479, 0.958]
  person:
    start: [0.082, 1.045]
    heading: -0.5638
    shirt: black
    speed: 0.4
  distractors:
  - start: [-1.481, 0.111]
    heading: 2.7374
    shirt: white
    speed: 0.443
  walk_points:
  - [0.344, 0.762]
  - [1.648, -1.498]
  - [-1.879, 0.606]
- id: tracking-s31000-0187
  kind: tracking
  seed: 2066750811
  instruction: track the person wearing a red top
  start: [1.242, 1.921, -2.059]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.975, -0.093]
    yaw: 3.1416
    half: [0.455, 0.961, 0.43]
  - category: tv stand
    color: blue
    centre: [-2.184, -0.388]
    half: [0.246, 0.767, 0.575]
  - category: armchair
    color: yellow
    centre: [1.021, -1.301]
    yaw: 3.2388
    half: [0.362, 0.385, 0.385]
  - category: bookshelf
    color: grey
    centre: [-0.492, -2.265]
    yaw: 1.5708
    half: [0.165, 0.424, 0.849]
  - category: lamp
    color: grey
    centre: [-1.53, 0.876]
    yaw: 0.2254
    half: [0.216, 0.216, 0.862]
  person:
    start: [0.414, 0.167]
    heading: -2.0117
    shirt: red
    speed: 0.447
  distractors:
  - start: [-1.002, -1.402]
    heading: 2.9717
    shirt: white
    speed: 0.467
  - start: [-0.92, 1.41]
    heading: 0.9635
    shirt: blue
    speed: 0.496
  walk_points:
  - [-0.628, -1.39]
  - [1.561, 1.678]
  - [-1.496, 1.795]
- id: tracking-s31000-0188
  kind: tracking
  seed: 495527128
  instruction: keep following the person in grey
  start: [-1.769, -0.475, 0.6021]
  obstacles:
  - category: sofa
    color: red
    centre: [1.994, -1.488]
    yaw: 3.1416
    half: [0.436, 0.921, 0.412]
  - category: tv stand
    color: orange
    centre: [-2.214, 1.056]
    half: [0.216, 0.671, 0.503]
  - category: armchair
    color: black
    centre: [-0.615, 2.024]
    yaw: -1.5708
    half: [0.406, 0.431, 0.431]
  - category: table
    color: brown
    centre: [0.353, -0.757]
    yaw: 4.9051
    half: [0.403, 0.604, 0.377]
  - category: plant
    color: yellow
    centre: [-1.835, -2.22]
    yaw: 1.5708
    half: [0.21, 0.21, 0.467]
  person:
    start: [-0.288, 0.249]
    heading: 0.4545
    shirt: grey
    speed: 0.409
  distractors:
  - start: [1.754, 0.077]
    heading: -2.9809
    shirt: blue
    speed: 0.415
  walk_points:
  - [-0.14, 0.483]
  - [-1.838, -1.352]
  - [0.931, -1.886]
- id: tracking-s31000-0189
  kind: tracking
  seed: 1489661125
  instruction: follow the person in the grey shirt
  start: [-1.277, 1.679, -1.3951]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.986, -1.399]
    half: [0.444, 0.937, 0.419]
  - category: bookshelf
    color: yellow
    centre: [1.916, 2.242]
    yaw: -1.5708
    half: [0.188, 0.484, 0.967]
  - category: tv stand
    color: black
    centre: [-2.224, 1.551]
    half: [0.206, 0.641, 0.481]
  - category: armchair
    color: brown
    centre: [0.213, -2.019]
    yaw: 1.5708
    half: [0.411, 0.436, 0.436]
  - category: plant
    color: red
    centre: [0.791, -0.085]
    yaw: 0.2512
    half: [0.213, 0.213, 0.473]
  person:
    start: [-0.652, -0.261]
    heading: -1.2589
    shirt: grey
    speed: 0.454
  distractors:
  - start: [0.646, 1.748]
    heading: -2.6339
    shirt: orange
    speed: 0.409
  walk_points:
  - [0.717, 1.618]
  - [-0.935, -0.968]
  - [1.551, -0.552]
  - [-1.442, 1.254]
- id: tracking-s31000-0190
  kind: tracking
  seed: 771070956
  instruction: stay behind the person in the black shirt and follow them
  start: [1.497, 1.129, -2.0834]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.224, -1.961]
    yaw: 1.5708
    half: [0.469, 0.989, 0.443]
  - category: lamp
    color: black
    centre: [-2.246, 1.634]
    half: [0.184, 0.184, 0.735]
  - category: bookshelf
    color: black
    centre: [2.268, 1.487]
    yaw: 3.1416
    half: [0.162, 0.415, 0.831]
  - category: armchair
    color: orange
    centre: [-1.177, 2.02]
    yaw: -1.5708
    half: [0.41, 0.436, 0.436]
  - category: tv stand
    color: red
    centre: [0.456, 2.194]
    yaw: -1.5708
    half: [0.236, 0.735, 0.551]
  - category: table
    color: green
    centre: [1.798, -1.698]
    yaw: 3.1935
    half: [0.364, 0.546, 0.341]
  person:
    start: [0.411, -0.243]
    heading: -2.2402
    shirt: black
    speed: 0.426
  distractors:
  - start: [-1.661, -1.802]
    heading: -0.8145
    shirt: grey
    speed: 0.421
  walk_points:
  - [-1.605, 0.91]
  - [-1.521, -1.748]
  - [0.337, -0.268]
- id: tracking-s31000-0191
  kind: tracking
  seed: 717993555
  instruction: follow the person wearing the brown shirt
  start: [1.914, -0.462, 2.9024]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.489, -1.953]
    yaw: 1.5708
    half: [0.477, 1.007, 0.451]
  - category: armchair
    color: purple
    centre: [-0.643, 0.853]
    yaw: 0.1222
    half: [0.384, 0.408, 0.408]
  - category: tv stand
    color: grey
    centre: [-2.204, -1.027]
    half: [0.226, 0.704, 0.528]
  - category: table
    color: green
    centre: [1.0, 0.896]
    yaw: 4.5749
    half: [0.415, 0.623, 0.389]
  - category: bookshelf
    color: red
    centre: [-0.544, 2.25]
    yaw: -1.5708
    half: [0.18, 0.463, 0.925]
  person:
    start: [0.313, -0.256]
    heading: 3.0139
    shirt: brown
    speed: 0.456
  distractors:
  - start: [-1.288, -0.169]
    heading: 1.5221
    shirt: red
    speed: 0.489
  walk_points:
  - [-1.568, 1.891]
  - [1.441, -0.378]
  - [-1.39, -1.038]
- id: tracking-s31000-0192
  kind: tracking
  seed: 2130590568
  instruction: stay behind the person in the black shirt and follow them
  start: [-1.666, 1.37, -0.6942]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.454, 1.98]
    yaw: -1.5708
    half: [0.45, 0.951, 0.425]
  - category: tv stand
    color: brown
    centre: [1.063, -2.195]
    yaw: 1.5708
    half: [0.235, 0.73, 0.548]
  - category: lamp
    color: blue
    centre: [-0.643, 2.008]
    yaw: 2.9236
    half: [0.211, 0.211, 0.846]
  - category: plant
    color: brown
    centre: [-1.027, -1.195]
    yaw: 3.4972
    half: [0.234, 0.234, 0.519]
  - category: bookshelf
    color: yellow
    centre: [2.246, -1.796]
    yaw: 3.1416
    half: [0.184, 0.473, 0.947]
  person:
    start: [-0.335, 0.012]
    heading: -0.7956
    shirt: black
    speed: 0.478
  distractors:
  - start: [-1.903, -0.683]
    heading: -2.7799
    shirt: green
    speed: 0.414
  walk_points:
  - [-1.432, -0.384]
  - [0.734, 0.637]
  - [-1.736, 1.809]
- id: tracking-s31000-0193
  kind: tracking
  seed: 1230691609
  instruction: keep following the person in brown
  start: [-1.757, 0.151, 0.1219]
  obstacles:
  - category: sofa
    color: red
    centre: [2.0, 1.358]
    yaw: 3.1416
    half: [0.43, 0.908, 0.406]
  - category: plant
    color: white
    centre: [-0.963, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.466]
  - category: tv stand
    color: red
    centre: [0.332, 2.197]
    yaw: -1.5708
    half: [0.233, 0.726, 0.544]
  - category: armchair
    color: white
    centre: [-2.028, -1.058]
    half: [0.402, 0.427, 0.427]
  - category: lamp
    color: white
    centre: [-1.233, 1.022]
    yaw: 4.5
    half: [0.195, 0.195, 0.78]
  - category: table
    color: blue
    centre: [-0.338, -0.848]
    yaw: 1.4483
    half: [0.364, 0.546, 0.341]
  person:
    start: [0.047, 0.216]
    heading: 0.0363
    shirt: brown
    speed: 0.427
  distractors:
  - start: [1.237, -0.747]
    heading: -2.3102
    shirt: grey
    speed: 0.485
  - start: [-0.96, -1.736]
    heading: -0.8025
    shirt: red
    speed: 0.495
  walk_points:
  - [1.023, -1.29]
  - [-0.226, 1.29]
  - [-1.08, -1.725]
- id: tracking-s31000-0194
  kind: tracking
  seed: 1383790683
  instruction: stay behind the person in the white shirt and follow them
  start: [-1.408, 1.519, -0.8501]
  obstacles:
  - category: sofa
    color: green
    centre: [1.208, -2.001]
    yaw: 1.5708
    half: [0.429, 0.905, 0.405]
  - category: table
    color: orange
    centre: [1.069, 0.77]
    yaw: 1.4234
    half: [0.423, 0.634, 0.396]
  - category: armchair
    color: purple
    centre: [-1.608, -0.514]
    yaw: -0.3033
    half: [0.433, 0.46, 0.46]
  - category: tv stand
    color: grey
    centre: [-1.611, -2.219]
    yaw: 1.5708
    half: [0.211, 0.655, 0.491]
  person:
    start: [-0.292, 0.056]
    heading: -0.9194
    shirt: white
    speed: 0.475
  distractors:
  - start: [1.919, -0.267]
    heading: 1.6391
    shirt: purple
    speed: 0.404
  - start: [-0.392, -1.54]
    heading: 0.5069
    shirt: black
    speed: 0.42
  walk_points:
  - [1.541, -0.507]
  - [-1.384, 0.556]
  - [1.82, 1.663]
  - [-0.572, -1.512]
- id: tracking-s31000-0195
  kind: tracking
  seed: 266958224
  instruction: follow the person wearing the blue shirt
  start: [0.966, -1.537, 2.5853]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.959, -0.551]
    half: [0.471, 0.994, 0.445]
  - category: plant
    color: blue
    centre: [-1.205, -1.87]
    yaw: 1.1951
    half: [0.243, 0.243, 0.54]
  - category: lamp
    color: purple
    centre: [0.215, -2.245]
    yaw: 1.5708
    half: [0.185, 0.185, 0.74]
  - category: armchair
    color: black
    centre: [0.402, 1.011]
    yaw: -0.1504
    half: [0.399, 0.424, 0.424]
  - category: bookshelf
    color: orange
    centre: [1.718, -2.243]
    yaw: 1.5708
    half: [0.187, 0.482, 0.964]
  person:
    start: [-0.432, -0.586]
    heading: 2.5444
    shirt: blue
    speed: 0.449
  distractors:
  - start: [1.879, 1.032]
    heading: -1.8896
    shirt: purple
    speed: 0.449
  - start: [-0.312, 1.863]
    heading: -1.9192
    shirt: black
    speed: 0.446
  walk_points:
  - [-0.473, 1.672]
  - [0.976, -0.59]
  - [1.806, 1.425]
- id: tracking-s31000-0196
  kind: tracking
  seed: 1286124105
  instruction: track the person wearing a white top
  start: [0.219, -0.835, 2.6282]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.962, -1.337]
    yaw: 3.1416
    half: [0.468, 0.987, 0.442]
  - category: plant
    color: white
    centre: [2.183, 1.93]
    yaw: 3.1416
    half: [0.247, 0.247, 0.549]
  - category: tv stand
    color: green
    centre: [2.203, 0.828]
    yaw: 3.1416
    half: [0.227, 0.707, 0.53]
  - category: bookshelf
    color: yellow
    centre: [-1.613, -2.246]
    yaw: 1.5708
    half: [0.184, 0.474, 0.948]
  - category: table
    color: blue
    centre: [-0.577, 0.751]
    yaw: 1.252
    half: [0.429, 0.644, 0.402]
  person:
    start: [-1.306, -0.105]
    heading: 2.6951
    shirt: white
    speed: 0.475
  distractors:
  - start: [1.208, 1.924]
    heading: -1.9817
    shirt: grey
    speed: 0.418
  - start: [-1.915, 1.631]
    heading: -1.9599
    shirt: purple
    speed: 0.411
  walk_points:
  - [1.231, 1.798]
  - [0.764, -0.882]
  - [-1.707, 0.021]
- id: tracking-s31000-0197
  kind: tracking
  seed: 393542103
  instruction: keep following the person in green
  start: [-0.889, -1.372, 1.5256]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.995, -0.21]
    half: [0.435, 0.919, 0.411]
  - category: table
    color: black
    centre: [0.921, 0.531]
    yaw: 2.9624
    half: [0.377, 0.566, 0.354]
  - category: plant
    color: purple
    centre: [1.355, -2.189]
    yaw: 1.5708
    half: [0.241, 0.241, 0.535]
  - category: bookshelf
    color: orange
    centre: [2.255, -1.158]
    yaw: 3.1416
    half: [0.175, 0.449, 0.899]
  person:
    start: [-0.503, 0.361]
    heading: 1.3513
    shirt: green
    speed: 0.497
  distractors:
  - start: [0.883, 1.863]
    heading: 1.3524
    shirt: red
    speed: 0.426
  walk_points:
  - [0.582, -1.815]
  - [-1.395, 1.294]
  - [1.286, 1.631]
  - [-1.874, -1.782]
- id: tracking-s31000-0198
  kind: tracking
  seed: 659270482
  instruction: track the person wearing a red top
  start: [1.282, 0.8, -2.0041]
  obstacles:
  - category: sofa
    color: black
    centre: [0.901, -1.98]
    yaw: 1.5708
    half: [0.45, 0.95, 0.425]
  - category: table
    color: white
    centre: [-0.369, 0.442]
    yaw: 3.3709
    half: [0.42, 0.63, 0.393]
  - category: tv stand
    color: green
    centre: [0.805, 2.196]
    yaw: -1.5708
    half: [0.234, 0.728, 0.546]
  - category: plant
    color: orange
    centre: [-1.622, -0.572]
    yaw: 3.245
    half: [0.23, 0.23, 0.511]
  - category: armchair
    color: orange
    centre: [2.006, -0.328]
    yaw: 3.1416
    half: [0.424, 0.45, 0.45]
  - category: lamp
    color: red
    centre: [-1.329, 2.228]
    yaw: -1.5708
    half: [0.202, 0.202, 0.809]
  person:
    start: [0.57, -0.634]
    heading: -2.0319
    shirt: red
    speed: 0.421
  distractors:
  - start: [-1.172, -1.765]
    heading: 1.204
    shirt: blue
    speed: 0.497
  - start: [0.526, 1.089]
    heading: -0.2386
    shirt: orange
    speed: 0.42
  walk_points:
  - [1.731, 1.099]
  - [-1.82, -1.452]
  - [0.936, -0.945]
- id: tracking-s31000-0199
  kind: tracking
  seed: 943262904
  instruction: follow the person in the red shirt
  start: [1.304, -1.607, 2.5916]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.972, -0.893]
    half: [0.458, 0.968, 0.433]
  - category: armchair
    color: orange
    centre: [1.812, 2.012]
    yaw: -1.5708
    half: [0.418, 0.445, 0.445]
  - category: table
    color: brown
    centre: [-0.781, 1.667]
    yaw: 5.0817
    half: [0.396, 0.593, 0.371]
  - category: plant
    color: orange
    centre: [2.221, 0.341]
    yaw: 3.1416
    half: [0.209, 0.209, 0.465]
  person:
    start: [-0.242, -0.77]
    heading: 2.6452
    shirt: red
    speed: 0.484
  distractors:
  - start: [0.73, 0.519]
    heading: -2.3299
    shirt: white
    speed: 0.47
  walk_points:
  - [1.325, -1.469]
  - [-0.602, -0.164]
  - [0.846, 1.531]
