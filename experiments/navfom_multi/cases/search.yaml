# Training cases of kind search (200), drawn like the test cases but from seed 31000: the
# same 5 x 5 m room, furniture rules and task samplers, none of the 110 test cases. Drawn by
#   python -m scenes.protocol.generate --seed 31000 --count 200 --kind search --out DIR
kind: search
room: [5.0, 5.0]
cases:
- id: search-s31000-0000
  kind: search
  seed: 1391359146
  instruction: find the grey armchair
  start: [-0.063, -1.041, -1.481]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.126, 1.936]
    yaw: -1.5708
    half: [0.494, 1.043, 0.467]
  - category: bookshelf
    color: grey
    centre: [0.777, -2.262]
    yaw: 1.5708
    half: [0.168, 0.432, 0.863]
  - category: plant
    color: white
    centre: [-2.19, -0.591]
    half: [0.24, 0.24, 0.534]
  - category: table
    color: white
    centre: [-0.612, 0.309]
    yaw: 1.8306
    half: [0.417, 0.625, 0.391]
  - category: lamp
    color: blue
    centre: [0.32, 2.229]
    yaw: -1.5708
    half: [0.201, 0.201, 0.803]
  - category: armchair
    color: grey
    centre: [2.021, 0.397]
    yaw: 3.1416
    half: [0.409, 0.435, 0.435]
  target: 5
- id: search-s31000-0001
  kind: search
  seed: 2128022053
  instruction: locate the brown plant and stop next to it
  start: [-1.005, 1.219, -0.998]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.42, -1.969]
    yaw: 1.5708
    half: [0.461, 0.972, 0.435]
  - category: lamp
    color: orange
    centre: [1.903, 2.221]
    yaw: -1.5708
    half: [0.209, 0.209, 0.836]
  - category: plant
    color: brown
    centre: [1.66, 1.026]
    yaw: 1.3158
    half: [0.209, 0.209, 0.465]
  - category: bookshelf
    color: red
    centre: [2.26, 1.08]
    yaw: 3.1416
    half: [0.17, 0.437, 0.874]
  target: 2
- id: search-s31000-0002
  kind: search
  seed: 1637751687
  instruction: there is the yellow lamp somewhere; find it
  start: [0.555, 1.055, 0.8103]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.976, -0.19]
    yaw: 3.1416
    half: [0.454, 0.959, 0.429]
  - category: lamp
    color: yellow
    centre: [0.321, -2.223]
    yaw: 1.5708
    half: [0.207, 0.207, 0.828]
  - category: tv stand
    color: blue
    centre: [-2.202, 0.108]
    half: [0.228, 0.708, 0.531]
  - category: table
    color: red
    centre: [0.075, -0.447]
    yaw: 0.322
    half: [0.422, 0.634, 0.396]
  target: 1
- id: search-s31000-0003
  kind: search
  seed: 939453643
  instruction: there is the yellow armchair somewhere; find it
  start: [1.733, 0.319, 1.8877]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.251, 1.98]
    yaw: -1.5708
    half: [0.45, 0.95, 0.425]
  - category: bookshelf
    color: purple
    centre: [2.256, 1.764]
    yaw: 3.1416
    half: [0.174, 0.447, 0.894]
  - category: armchair
    color: yellow
    centre: [-0.785, -0.874]
    yaw: 4.5981
    half: [0.437, 0.464, 0.464]
  - category: tv stand
    color: red
    centre: [-0.724, -2.216]
    yaw: 1.5708
    half: [0.214, 0.665, 0.498]
  - category: table
    color: green
    centre: [-0.49, 0.506]
    yaw: 0.3628
    half: [0.401, 0.602, 0.376]
  - category: lamp
    color: white
    centre: [0.806, 1.172]
    yaw: 3.1196
    half: [0.215, 0.215, 0.858]
  target: 2
- id: search-s31000-0004
  kind: search
  seed: 74147219
  instruction: go to the violet settee
  start: [1.402, 0.726, 0.3351]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.948, 0.399]
    half: [0.482, 1.017, 0.455]
  - category: bookshelf
    color: brown
    centre: [1.218, 2.257]
    yaw: -1.5708
    half: [0.173, 0.445, 0.89]
  - category: tv stand
    color: green
    centre: [-0.344, 2.204]
    yaw: -1.5708
    half: [0.226, 0.703, 0.527]
  - category: table
    color: brown
    centre: [1.112, -0.576]
    yaw: 4.7417
    half: [0.369, 0.553, 0.346]
  - category: lamp
    color: purple
    centre: [0.627, -2.03]
    yaw: 4.5665
    half: [0.199, 0.199, 0.796]
  target: 0
- id: search-s31000-0005
  kind: search
  seed: 1094094275
  instruction: find the black settee
  start: [1.534, 1.71, 0.7008]
  obstacles:
  - category: sofa
    color: black
    centre: [1.083, -1.953]
    yaw: 1.5708
    half: [0.477, 1.006, 0.45]
  - category: plant
    color: purple
    centre: [2.204, 0.653]
    yaw: 3.1416
    half: [0.226, 0.226, 0.501]
  - category: table
    color: orange
    centre: [-0.821, 0.894]
    yaw: 3.1406
    half: [0.366, 0.55, 0.344]
  - category: lamp
    color: purple
    centre: [0.648, 2.216]
    yaw: -1.5708
    half: [0.214, 0.214, 0.856]
  - category: armchair
    color: grey
    centre: [-2.037, 0.829]
    half: [0.393, 0.418, 0.418]
  - category: tv stand
    color: white
    centre: [-0.876, 2.221]
    yaw: -1.5708
    half: [0.209, 0.65, 0.488]
  target: 0
- id: search-s31000-0006
  kind: search
  seed: 1455413510
  instruction: look for the white couch
  start: [-0.937, -1.548, -2.6379]
  obstacles:
  - category: sofa
    color: white
    centre: [1.961, -0.535]
    yaw: 3.1416
    half: [0.469, 0.99, 0.443]
  - category: plant
    color: orange
    centre: [-0.226, -0.192]
    yaw: 3.1941
    half: [0.211, 0.211, 0.468]
  - category: armchair
    color: blue
    centre: [0.809, 0.616]
    yaw: -0.1401
    half: [0.428, 0.455, 0.455]
  - category: lamp
    color: red
    centre: [-1.244, -0.638]
    yaw: 4.782
    half: [0.183, 0.183, 0.73]
  - category: table
    color: orange
    centre: [-1.465, 0.435]
    yaw: 2.8775
    half: [0.397, 0.596, 0.372]
  - category: bookshelf
    color: brown
    centre: [-1.003, 2.241]
    yaw: -1.5708
    half: [0.189, 0.485, 0.971]
  target: 0
- id: search-s31000-0007
  kind: search
  seed: 118537126
  instruction: find the blue settee
  start: [-1.659, -1.338, -1.3766]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.222, -1.969]
    yaw: 1.5708
    half: [0.461, 0.974, 0.436]
  - category: tv stand
    color: blue
    centre: [-0.834, -2.197]
    yaw: 1.5708
    half: [0.233, 0.725, 0.544]
  - category: table
    color: white
    centre: [-0.582, 1.422]
    yaw: 1.8736
    half: [0.407, 0.611, 0.382]
  - category: armchair
    color: orange
    centre: [0.984, 1.591]
    yaw: 4.9608
    half: [0.44, 0.467, 0.467]
  - category: plant
    color: grey
    centre: [-1.779, 1.218]
    yaw: 1.4495
    half: [0.235, 0.235, 0.522]
  target: 0
- id: search-s31000-0008
  kind: search
  seed: 710025231
  instruction: find the orange houseplant
  start: [-0.189, -0.411, -2.9699]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.765, -1.978]
    yaw: 1.5708
    half: [0.452, 0.954, 0.427]
  - category: plant
    color: orange
    centre: [2.197, -0.806]
    yaw: 3.1416
    half: [0.233, 0.233, 0.518]
  - category: bookshelf
    color: green
    centre: [2.244, 1.107]
    yaw: 3.1416
    half: [0.186, 0.477, 0.955]
  - category: tv stand
    color: purple
    centre: [1.405, 2.202]
    yaw: -1.5708
    half: [0.228, 0.71, 0.533]
  - category: lamp
    color: orange
    centre: [-1.879, 2.23]
    yaw: -1.5708
    half: [0.2, 0.2, 0.802]
  - category: armchair
    color: red
    centre: [-0.275, 0.951]
    yaw: 1.346
    half: [0.426, 0.452, 0.452]
  target: 1
- id: search-s31000-0009
  kind: search
  seed: 666599710
  instruction: look for the purple armchair
  start: [-0.058, 0.766, -1.608]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.958, 0.758]
    yaw: 3.1416
    half: [0.472, 0.996, 0.446]
  - category: plant
    color: purple
    centre: [1.073, 2.204]
    yaw: -1.5708
    half: [0.226, 0.226, 0.502]
  - category: table
    color: grey
    centre: [-0.815, -0.061]
    yaw: 1.3537
    half: [0.406, 0.609, 0.381]
  - category: armchair
    color: purple
    centre: [1.998, -0.961]
    yaw: 3.1416
    half: [0.432, 0.459, 0.459]
  - category: lamp
    color: grey
    centre: [0.069, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.79]
  target: 3
- id: search-s31000-0010
  kind: search
  seed: 2123003992
  instruction: there is the orange lamp somewhere; find it
  start: [-1.58, 1.261, 2.1076]
  obstacles:
  - category: sofa
    color: red
    centre: [1.282, -2.008]
    yaw: 1.5708
    half: [0.422, 0.89, 0.398]
  - category: armchair
    color: red
    centre: [2.001, -0.874]
    yaw: 3.1416
    half: [0.429, 0.455, 0.455]
  - category: plant
    color: orange
    centre: [0.609, -0.842]
    yaw: 2.8154
    half: [0.243, 0.243, 0.54]
  - category: lamp
    color: orange
    centre: [1.836, 0.454]
    yaw: -0.0766
    half: [0.213, 0.213, 0.853]
  - category: bookshelf
    color: yellow
    centre: [-0.995, -2.243]
    yaw: 1.5708
    half: [0.187, 0.48, 0.961]
  target: 3
- id: search-s31000-0011
  kind: search
  seed: 372139474
  instruction: locate the yellow television and stop next to it
  start: [0.731, -0.24, 1.1359]
  obstacles:
  - category: sofa
    color: black
    centre: [0.148, -1.941]
    yaw: 1.5708
    half: [0.489, 1.032, 0.462]
  - category: tv stand
    color: yellow
    centre: [-2.221, 1.599]
    half: [0.209, 0.65, 0.487]
  - category: table
    color: purple
    centre: [1.004, 1.35]
    yaw: 4.8558
    half: [0.427, 0.641, 0.401]
  - category: armchair
    color: black
    centre: [-1.447, -0.817]
    yaw: 4.3478
    half: [0.44, 0.467, 0.467]
  target: 1
- id: search-s31000-0012
  kind: search
  seed: 2122314758
  instruction: look for the blue sofa
  start: [0.747, 0.752, -0.5932]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.807, -1.994]
    yaw: 1.5708
    half: [0.436, 0.92, 0.412]
  - category: table
    color: black
    centre: [-1.282, 0.486]
    yaw: 4.347
    half: [0.396, 0.594, 0.371]
  - category: armchair
    color: purple
    centre: [1.99, 1.829]
    yaw: 3.1416
    half: [0.44, 0.467, 0.467]
  - category: bookshelf
    color: grey
    centre: [0.269, 2.253]
    yaw: -1.5708
    half: [0.177, 0.456, 0.913]
  - category: tv stand
    color: grey
    centre: [-2.194, -1.298]
    half: [0.236, 0.735, 0.551]
  - category: lamp
    color: orange
    centre: [1.569, -0.924]
    yaw: 3.1209
    half: [0.186, 0.186, 0.745]
  target: 0
- id: search-s31000-0013
  kind: search
  seed: 1738143855
  instruction: locate the black television and stop next to it
  start: [1.804, 0.328, 0.0144]
  obstacles:
  - category: sofa
    color: black
    centre: [1.385, 1.955]
    yaw: -1.5708
    half: [0.475, 1.002, 0.448]
  - category: lamp
    color: white
    centre: [0.924, -0.643]
    yaw: 4.6846
    half: [0.188, 0.188, 0.753]
  - category: tv stand
    color: black
    centre: [-0.779, -2.193]
    yaw: 1.5708
    half: [0.237, 0.737, 0.553]
  - category: plant
    color: brown
    centre: [-0.348, -1.015]
    yaw: 1.5234
    half: [0.219, 0.219, 0.487]
  - category: bookshelf
    color: black
    centre: [-2.269, -0.328]
    half: [0.161, 0.413, 0.827]
  target: 2
- id: search-s31000-0014
  kind: search
  seed: 2004477482
  instruction: there is the yellow tv somewhere; find it
  start: [-1.683, 0.728, 2.7528]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.985, -0.628]
    yaw: 3.1416
    half: [0.445, 0.939, 0.42]
  - category: bookshelf
    color: brown
    centre: [-2.26, -0.746]
    half: [0.17, 0.437, 0.874]
  - category: armchair
    color: purple
    centre: [-2.007, -1.896]
    half: [0.423, 0.45, 0.45]
  - category: lamp
    color: red
    centre: [0.619, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.786]
  - category: tv stand
    color: yellow
    centre: [0.77, 2.195]
    yaw: -1.5708
    half: [0.235, 0.732, 0.549]
  target: 4
- id: search-s31000-0015
  kind: search
  seed: 969738049
  instruction: look for the red settee
  start: [-0.245, -0.884, -0.5918]
  obstacles:
  - category: sofa
    color: red
    centre: [0.059, 2.004]
    yaw: -1.5708
    half: [0.426, 0.9, 0.403]
  - category: table
    color: black
    centre: [-0.914, 0.023]
    yaw: 4.928
    half: [0.386, 0.579, 0.362]
  - category: bookshelf
    color: brown
    centre: [-0.448, -2.258]
    yaw: 1.5708
    half: [0.172, 0.441, 0.882]
  - category: lamp
    color: grey
    centre: [2.235, 0.247]
    yaw: 3.1416
    half: [0.195, 0.195, 0.779]
  - category: armchair
    color: red
    centre: [1.9, -2.062]
    yaw: 1.5708
    half: [0.368, 0.391, 0.391]
  - category: tv stand
    color: red
    centre: [2.224, 1.434]
    yaw: 3.1416
    half: [0.206, 0.64, 0.48]
  target: 0
- id: search-s31000-0016
  kind: search
  seed: 1381534763
  instruction: look for the blue table
  start: [-1.78, -0.859, -1.8362]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.431, 2.0]
    yaw: -1.5708
    half: [0.43, 0.908, 0.406]
  - category: tv stand
    color: white
    centre: [-2.214, 1.384]
    half: [0.216, 0.671, 0.504]
  - category: armchair
    color: red
    centre: [-1.439, -2.003]
    yaw: 1.5708
    half: [0.427, 0.454, 0.454]
  - category: lamp
    color: yellow
    centre: [-1.279, 0.55]
    yaw: 3.0271
    half: [0.217, 0.217, 0.867]
  - category: bookshelf
    color: green
    centre: [0.752, -2.26]
    yaw: 1.5708
    half: [0.17, 0.438, 0.876]
  - category: table
    color: blue
    centre: [0.716, 0.564]
    yaw: 1.9336
    half: [0.437, 0.655, 0.409]
  target: 5
- id: search-s31000-0017
  kind: search
  seed: 1021788070
  instruction: find the green sofa
  start: [0.256, 1.213, 2.0368]
  obstacles:
  - category: sofa
    color: green
    centre: [0.526, -2.008]
    yaw: 1.5708
    half: [0.422, 0.891, 0.398]
  - category: bookshelf
    color: purple
    centre: [-2.266, -0.614]
    half: [0.164, 0.422, 0.843]
  - category: armchair
    color: yellow
    centre: [1.772, 1.699]
    yaw: 1.6236
    half: [0.37, 0.393, 0.393]
  - category: plant
    color: green
    centre: [1.531, -0.638]
    yaw: 0.1425
    half: [0.22, 0.22, 0.49]
  - category: table
    color: red
    centre: [-1.571, -0.4]
    yaw: 0.0009
    half: [0.406, 0.608, 0.38]
  target: 0
- id: search-s31000-0018
  kind: search
  seed: 118606622
  instruction: locate the red easy chair and stop next to it
  start: [-1.162, -0.908, 1.4456]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.135, 1.985]
    yaw: -1.5708
    half: [0.445, 0.939, 0.42]
  - category: plant
    color: grey
    centre: [-1.927, 1.52]
    yaw: 1.557
    half: [0.216, 0.216, 0.48]
  - category: bookshelf
    color: blue
    centre: [1.855, 2.271]
    yaw: -1.5708
    half: [0.159, 0.408, 0.815]
  - category: table
    color: blue
    centre: [-0.293, 0.447]
    yaw: 4.8951
    half: [0.386, 0.58, 0.362]
  - category: lamp
    color: blue
    centre: [1.28, -2.239]
    yaw: 1.5708
    half: [0.191, 0.191, 0.763]
  - category: armchair
    color: red
    centre: [1.404, -1.065]
    yaw: 3.5006
    half: [0.372, 0.395, 0.395]
  target: 5
- id: search-s31000-0019
  kind: search
  seed: 1600584339
  instruction: look for the green tv
  start: [-0.787, 0.063, 1.6329]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.954, 0.277]
    half: [0.476, 1.005, 0.449]
  - category: table
    color: white
    centre: [0.575, -0.981]
    yaw: 1.8623
    half: [0.4, 0.601, 0.375]
  - category: armchair
    color: green
    centre: [-1.993, -2.063]
    yaw: 1.5708
    half: [0.367, 0.39, 0.39]
  - category: plant
    color: grey
    centre: [2.213, 1.254]
    yaw: 3.1416
    half: [0.217, 0.217, 0.482]
  - category: bookshelf
    color: yellow
    centre: [0.974, -2.268]
    yaw: 1.5708
    half: [0.162, 0.417, 0.833]
  - category: tv stand
    color: green
    centre: [2.187, -0.484]
    yaw: 3.1416
    half: [0.243, 0.756, 0.567]
  target: 5
- id: search-s31000-0020
  kind: search
  seed: 1942728323
  instruction: go to the black floor lamp
  start: [-0.914, -1.518, -1.424]
  obstacles:
  - category: sofa
    color: blue
    centre: [0.816, -1.982]
    yaw: 1.5708
    half: [0.448, 0.945, 0.423]
  - category: tv stand
    color: black
    centre: [-1.673, 2.224]
    yaw: -1.5708
    half: [0.206, 0.641, 0.481]
  - category: armchair
    color: white
    centre: [2.064, 1.585]
    yaw: 3.1416
    half: [0.366, 0.388, 0.388]
  - category: lamp
    color: black
    centre: [0.893, -0.056]
    yaw: 0.0382
    half: [0.22, 0.22, 0.879]
  - category: bookshelf
    color: white
    centre: [-2.268, -0.98]
    half: [0.162, 0.415, 0.831]
  - category: table
    color: grey
    centre: [-1.504, 0.46]
    yaw: 1.8952
    half: [0.368, 0.552, 0.345]
  target: 3
- id: search-s31000-0021
  kind: search
  seed: 745077359
  instruction: look for the violet table
  start: [-1.262, 0.916, 1.8525]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.335, -1.985]
    yaw: 1.5708
    half: [0.445, 0.94, 0.421]
  - category: tv stand
    color: purple
    centre: [0.401, 2.219]
    yaw: -1.5708
    half: [0.211, 0.656, 0.492]
  - category: lamp
    color: grey
    centre: [-0.35, 0.585]
    yaw: 0.1526
    half: [0.198, 0.198, 0.793]
  - category: table
    color: purple
    centre: [1.412, -0.941]
    yaw: -0.2237
    half: [0.414, 0.621, 0.388]
  - category: plant
    color: green
    centre: [1.624, 1.567]
    yaw: 2.9242
    half: [0.241, 0.241, 0.535]
  target: 3
- id: search-s31000-0022
  kind: search
  seed: 1686728317
  instruction: look for the yellow settee
  start: [1.177, 1.691, 2.5279]
  obstacles:
  - category: sofa
    color: yellow
    centre: [2.022, -1.177]
    yaw: 3.1416
    half: [0.408, 0.861, 0.385]
  - category: tv stand
    color: white
    centre: [-0.679, 2.205]
    yaw: -1.5708
    half: [0.225, 0.7, 0.525]
  - category: plant
    color: grey
    centre: [-0.402, 0.701]
    yaw: 1.3548
    half: [0.242, 0.242, 0.539]
  - category: lamp
    color: blue
    centre: [-1.274, 0.093]
    yaw: 5.0163
    half: [0.199, 0.199, 0.795]
  - category: bookshelf
    color: red
    centre: [2.249, 0.276]
    yaw: 3.1416
    half: [0.181, 0.465, 0.93]
  target: 0
- id: search-s31000-0023
  kind: search
  seed: 238428498
  instruction: go to the orange tv
  start: [1.214, -0.67, -1.35]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.352, -2.021]
    yaw: 1.5708
    half: [0.409, 0.862, 0.386]
  - category: armchair
    color: purple
    centre: [-1.235, -0.87]
    yaw: 3.1794
    half: [0.39, 0.415, 0.415]
  - category: lamp
    color: green
    centre: [-1.044, 2.237]
    yaw: -1.5708
    half: [0.193, 0.193, 0.774]
  - category: table
    color: black
    centre: [-0.09, -0.762]
    yaw: 1.7505
    half: [0.383, 0.575, 0.359]
  - category: bookshelf
    color: blue
    centre: [-2.27, 0.226]
    half: [0.16, 0.412, 0.824]
  - category: tv stand
    color: orange
    centre: [0.452, 2.221]
    yaw: -1.5708
    half: [0.209, 0.649, 0.487]
  target: 5
- id: search-s31000-0024
  kind: search
  seed: 1057867242
  instruction: look for the purple bookcase
  start: [0.259, -0.152, 0.7248]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.784, -1.992]
    yaw: 1.5708
    half: [0.438, 0.924, 0.413]
  - category: plant
    color: black
    centre: [1.594, 1.565]
    yaw: 2.8096
    half: [0.224, 0.224, 0.498]
  - category: table
    color: yellow
    centre: [-1.546, 1.199]
    yaw: 1.5174
    half: [0.416, 0.625, 0.39]
  - category: bookshelf
    color: purple
    centre: [2.249, -1.501]
    yaw: 3.1416
    half: [0.181, 0.465, 0.93]
  target: 3
- id: search-s31000-0025
  kind: search
  seed: 1468488783
  instruction: search for the purple armchair
  start: [-1.785, 1.801, 2.8503]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.056, 1.938]
    yaw: -1.5708
    half: [0.492, 1.039, 0.465]
  - category: plant
    color: purple
    centre: [-2.184, -2.094]
    half: [0.246, 0.246, 0.547]
  - category: armchair
    color: purple
    centre: [0.406, -0.035]
    yaw: 5.099
    half: [0.363, 0.386, 0.386]
  - category: lamp
    color: blue
    centre: [0.213, 0.786]
    yaw: 3.0558
    half: [0.181, 0.181, 0.725]
  target: 2
- id: search-s31000-0026
  kind: search
  seed: 906195050
  instruction: there is the violet table somewhere; find it
  start: [-1.547, -1.287, -1.2365]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.333, 1.943]
    yaw: -1.5708
    half: [0.487, 1.028, 0.46]
  - category: tv stand
    color: brown
    centre: [0.306, -2.195]
    yaw: 1.5708
    half: [0.235, 0.73, 0.548]
  - category: armchair
    color: white
    centre: [2.027, -0.476]
    yaw: 3.1416
    half: [0.403, 0.428, 0.428]
  - category: bookshelf
    color: green
    centre: [-2.252, 0.141]
    half: [0.178, 0.459, 0.918]
  - category: table
    color: purple
    centre: [1.037, -0.244]
    yaw: 3.0692
    half: [0.426, 0.639, 0.399]
  - category: plant
    color: black
    centre: [2.188, 1.34]
    yaw: 3.1416
    half: [0.242, 0.242, 0.538]
  target: 4
- id: search-s31000-0027
  kind: search
  seed: 825734779
  instruction: search for the brown floor lamp
  start: [0.265, -0.738, -1.14]
  obstacles:
  - category: sofa
    color: green
    centre: [0.822, -1.98]
    yaw: 1.5708
    half: [0.45, 0.95, 0.425]
  - category: lamp
    color: brown
    centre: [0.163, 1.503]
    yaw: -0.0725
    half: [0.181, 0.181, 0.725]
  - category: tv stand
    color: yellow
    centre: [-0.724, 2.227]
    yaw: -1.5708
    half: [0.203, 0.632, 0.474]
  - category: table
    color: grey
    centre: [-1.07, -0.45]
    yaw: 4.4762
    half: [0.391, 0.587, 0.367]
  - category: plant
    color: yellow
    centre: [-2.222, -0.783]
    half: [0.208, 0.208, 0.463]
  target: 1
- id: search-s31000-0028
  kind: search
  seed: 72275715
  instruction: find the white armchair and wait next to it
  start: [1.106, 1.233, -3.1273]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.341, -2.018]
    yaw: 1.5708
    half: [0.412, 0.869, 0.389]
  - category: plant
    color: purple
    centre: [-0.723, 0.377]
    yaw: 1.4598
    half: [0.238, 0.238, 0.529]
  - category: lamp
    color: purple
    centre: [0.79, 2.229]
    yaw: -1.5708
    half: [0.201, 0.201, 0.803]
  - category: armchair
    color: white
    centre: [-0.317, -0.687]
    yaw: 2.8388
    half: [0.388, 0.413, 0.413]
  - category: bookshelf
    color: brown
    centre: [2.259, 0.879]
    yaw: 3.1416
    half: [0.171, 0.44, 0.88]
  target: 3
- id: search-s31000-0029
  kind: search
  seed: 2121596881
  instruction: find the orange floor lamp and wait next to it
  start: [-0.639, -0.69, -0.0192]
  obstacles:
  - category: sofa
    color: green
    centre: [0.697, 1.964]
    yaw: -1.5708
    half: [0.466, 0.984, 0.44]
  - category: armchair
    color: blue
    centre: [2.06, -1.216]
    yaw: 3.1416
    half: [0.37, 0.393, 0.393]
  - category: bookshelf
    color: brown
    centre: [-2.25, 0.117]
    half: [0.18, 0.463, 0.926]
  - category: tv stand
    color: black
    centre: [-0.026, -2.185]
    yaw: 1.5708
    half: [0.245, 0.764, 0.573]
  - category: plant
    color: red
    centre: [0.866, 0.162]
    yaw: 4.5453
    half: [0.229, 0.229, 0.509]
  - category: lamp
    color: orange
    centre: [-2.226, 1.729]
    half: [0.204, 0.204, 0.818]
  target: 5
- id: search-s31000-0030
  kind: search
  seed: 1739194835
  instruction: go to the green couch
  start: [-0.355, -1.654, -1.2863]
  obstacles:
  - category: sofa
    color: green
    centre: [1.968, 0.797]
    yaw: 3.1416
    half: [0.462, 0.975, 0.436]
  - category: tv stand
    color: blue
    centre: [1.107, -2.192]
    yaw: 1.5708
    half: [0.238, 0.74, 0.555]
  - category: table
    color: green
    centre: [-1.263, -0.236]
    yaw: 1.6516
    half: [0.407, 0.611, 0.382]
  - category: plant
    color: white
    centre: [2.209, -1.537]
    yaw: 3.1416
    half: [0.221, 0.221, 0.491]
  - category: lamp
    color: white
    centre: [-1.899, 2.248]
    yaw: -1.5708
    half: [0.182, 0.182, 0.729]
  target: 0
- id: search-s31000-0031
  kind: search
  seed: 1679024827
  instruction: look for the yellow bookshelf
  start: [0.498, 1.855, 0.5253]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.007, -0.129]
    half: [0.423, 0.892, 0.399]
  - category: armchair
    color: blue
    centre: [1.561, -2.005]
    yaw: 1.5708
    half: [0.425, 0.452, 0.452]
  - category: lamp
    color: red
    centre: [1.302, -0.527]
    yaw: 2.842
    half: [0.219, 0.219, 0.874]
  - category: bookshelf
    color: yellow
    centre: [2.26, -0.435]
    yaw: 3.1416
    half: [0.17, 0.437, 0.874]
  target: 3
- id: search-s31000-0032
  kind: search
  seed: 819967440
  instruction: find the blue lamp and wait next to it
  start: [0.937, 1.795, 2.3382]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.95, -0.599]
    yaw: 3.1416
    half: [0.48, 1.013, 0.453]
  - category: lamp
    color: blue
    centre: [-1.59, -1.377]
    yaw: -0.2893
    half: [0.18, 0.18, 0.721]
  - category: bookshelf
    color: purple
    centre: [-0.536, 2.261]
    yaw: -1.5708
    half: [0.169, 0.434, 0.868]
  - category: armchair
    color: red
    centre: [-0.815, -1.552]
    yaw: -0.2571
    half: [0.425, 0.451, 0.451]
  target: 1
- id: search-s31000-0033
  kind: search
  seed: 1512544117
  instruction: find the green tv stand and wait next to it
  start: [0.855, 0.773, 3.0761]
  obstacles:
  - category: sofa
    color: white
    centre: [0.095, 2.021]
    yaw: -1.5708
    half: [0.409, 0.864, 0.386]
  - category: bookshelf
    color: yellow
    centre: [2.261, 0.51]
    yaw: 3.1416
    half: [0.169, 0.434, 0.867]
  - category: tv stand
    color: green
    centre: [-0.79, -2.199]
    yaw: 1.5708
    half: [0.231, 0.718, 0.539]
  - category: lamp
    color: blue
    centre: [-0.608, 0.33]
    yaw: 1.2543
    half: [0.216, 0.216, 0.866]
  target: 2
- id: search-s31000-0034
  kind: search
  seed: 1895634900
  instruction: search for the orange floor lamp
  start: [1.809, -1.56, -0.4156]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.002, -0.732]
    half: [0.428, 0.904, 0.405]
  - category: lamp
    color: orange
    centre: [-0.078, 1.443]
    yaw: 0.3227
    half: [0.181, 0.181, 0.725]
  - category: tv stand
    color: purple
    centre: [0.741, 2.214]
    yaw: -1.5708
    half: [0.216, 0.673, 0.505]
  - category: armchair
    color: black
    centre: [-0.901, 0.172]
    yaw: 0.3159
    half: [0.429, 0.456, 0.456]
  target: 1
- id: search-s31000-0035
  kind: search
  seed: 1795562013
  instruction: find the red settee
  start: [1.416, -0.71, -2.2068]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.938, 1.336]
    half: [0.492, 1.04, 0.465]
  - category: lamp
    color: blue
    centre: [-1.407, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.789]
  - category: bookshelf
    color: red
    centre: [2.256, -1.377]
    yaw: 3.1416
    half: [0.174, 0.449, 0.897]
  - category: tv stand
    color: purple
    centre: [-2.2, -1.274]
    half: [0.23, 0.717, 0.537]
  - category: table
    color: grey
    centre: [-0.063, -0.081]
    yaw: 1.6644
    half: [0.431, 0.646, 0.404]
  target: 0
- id: search-s31000-0036
  kind: search
  seed: 652506662
  instruction: locate the orange floor lamp and stop next to it
  start: [-0.306, 0.559, -2.9626]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.95, -1.407]
    half: [0.48, 1.013, 0.453]
  - category: plant
    color: red
    centre: [-1.127, -1.489]
    yaw: -0.1342
    half: [0.215, 0.215, 0.477]
  - category: lamp
    color: orange
    centre: [1.373, -1.017]
    yaw: 1.4885
    half: [0.205, 0.205, 0.82]
  - category: table
    color: red
    centre: [1.324, 0.779]
    yaw: -0.0315
    half: [0.395, 0.592, 0.37]
  target: 2
- id: search-s31000-0037
  kind: search
  seed: 1051272640
  instruction: locate the red television and stop next to it
  start: [-1.693, 1.063, -2.7441]
  obstacles:
  - category: sofa
    color: black
    centre: [1.985, 1.305]
    yaw: 3.1416
    half: [0.445, 0.94, 0.421]
  - category: table
    color: purple
    centre: [0.396, -0.478]
    yaw: 4.5438
    half: [0.377, 0.566, 0.354]
  - category: tv stand
    color: red
    centre: [2.216, -0.563]
    yaw: 3.1416
    half: [0.214, 0.664, 0.498]
  - category: bookshelf
    color: red
    centre: [0.974, 2.268]
    yaw: -1.5708
    half: [0.162, 0.415, 0.831]
  - category: lamp
    color: white
    centre: [-0.314, 1.112]
    yaw: 1.4776
    half: [0.203, 0.203, 0.812]
  target: 2
- id: search-s31000-0038
  kind: search
  seed: 1298193249
  instruction: search for the red table
  start: [-0.759, -1.109, -0.3164]
  obstacles:
  - category: sofa
    color: green
    centre: [1.944, 0.455]
    yaw: 3.1416
    half: [0.486, 1.026, 0.459]
  - category: bookshelf
    color: brown
    centre: [-0.832, -2.255]
    yaw: 1.5708
    half: [0.175, 0.45, 0.9]
  - category: table
    color: red
    centre: [-0.84, 1.564]
    yaw: 4.4818
    half: [0.395, 0.593, 0.371]
  - category: armchair
    color: green
    centre: [0.537, -0.947]
    yaw: -0.17
    half: [0.431, 0.458, 0.458]
  target: 2
- id: search-s31000-0039
  kind: search
  seed: 423094835
  instruction: go to the yellow potted plant
  start: [0.956, 0.309, 1.1979]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.951, 2.004]
    yaw: -1.5708
    half: [0.426, 0.9, 0.403]
  - category: armchair
    color: orange
    centre: [-1.369, 0.939]
    yaw: 1.4789
    half: [0.421, 0.447, 0.447]
  - category: lamp
    color: brown
    centre: [-2.222, 1.393]
    half: [0.208, 0.208, 0.834]
  - category: plant
    color: yellow
    centre: [2.191, -2.083]
    yaw: 3.1416
    half: [0.239, 0.239, 0.531]
  target: 3
- id: search-s31000-0040
  kind: search
  seed: 2135503238
  instruction: find the blue lamp and wait next to it
  start: [0.561, 1.453, -1.7478]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.996, 0.094]
    half: [0.434, 0.916, 0.41]
  - category: lamp
    color: blue
    centre: [2.225, -0.475]
    yaw: 3.1416
    half: [0.205, 0.205, 0.819]
  - category: armchair
    color: green
    centre: [-1.949, 2.011]
    yaw: -1.5708
    half: [0.419, 0.445, 0.445]
  - category: plant
    color: purple
    centre: [-2.118, -2.226]
    yaw: 1.5708
    half: [0.204, 0.204, 0.454]
  - category: bookshelf
    color: green
    centre: [-0.619, 2.241]
    yaw: -1.5708
    half: [0.189, 0.486, 0.971]
  target: 1
- id: search-s31000-0041
  kind: search
  seed: 1733844836
  instruction: locate the green table and stop next to it
  start: [-1.806, 0.752, -1.9151]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.97, -1.233]
    yaw: 3.1416
    half: [0.46, 0.971, 0.434]
  - category: table
    color: green
    centre: [1.398, 0.96]
    yaw: 1.2622
    half: [0.416, 0.624, 0.39]
  - category: bookshelf
    color: black
    centre: [-1.927, -2.242]
    yaw: 1.5708
    half: [0.188, 0.482, 0.964]
  - category: lamp
    color: orange
    centre: [-0.769, 0.663]
    yaw: 1.7631
    half: [0.189, 0.189, 0.755]
  - category: armchair
    color: green
    centre: [-0.91, -1.499]
    yaw: 3.3148
    half: [0.394, 0.419, 0.419]
  - category: plant
    color: green
    centre: [2.216, 1.947]
    yaw: 3.1416
    half: [0.214, 0.214, 0.476]
  target: 1
- id: search-s31000-0042
  kind: search
  seed: 752938455
  instruction: go to the orange potted plant
  start: [-1.359, -1.29, 2.2966]
  obstacles:
  - category: sofa
    color: white
    centre: [1.954, 0.524]
    yaw: 3.1416
    half: [0.476, 1.005, 0.45]
  - category: bookshelf
    color: purple
    centre: [-0.943, 2.245]
    yaw: -1.5708
    half: [0.185, 0.476, 0.952]
  - category: plant
    color: orange
    centre: [0.333, 1.823]
    yaw: 1.7079
    half: [0.226, 0.226, 0.502]
  - category: armchair
    color: blue
    centre: [-1.992, 1.565]
    half: [0.438, 0.466, 0.466]
  target: 2
- id: search-s31000-0043
  kind: search
  seed: 1640975417
  instruction: there is the blue settee somewhere; find it
  start: [-1.115, -0.001, 2.0514]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.259, 1.959]
    yaw: -1.5708
    half: [0.471, 0.994, 0.445]
  - category: lamp
    color: brown
    centre: [-2.226, -2.126]
    half: [0.204, 0.204, 0.815]
  - category: bookshelf
    color: blue
    centre: [2.263, -0.35]
    yaw: 3.1416
    half: [0.167, 0.43, 0.861]
  - category: plant
    color: yellow
    centre: [-0.965, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.469]
  target: 0
- id: search-s31000-0044
  kind: search
  seed: 695438625
  instruction: find the orange shelf and wait next to it
  start: [-0.559, -1.843, -2.794]
  obstacles:
  - category: sofa
    color: white
    centre: [0.485, 1.966]
    yaw: -1.5708
    half: [0.464, 0.979, 0.438]
  - category: lamp
    color: white
    centre: [-1.369, 1.186]
    yaw: 5.0785
    half: [0.214, 0.214, 0.857]
  - category: bookshelf
    color: orange
    centre: [2.271, 0.598]
    yaw: 3.1416
    half: [0.159, 0.41, 0.82]
  - category: table
    color: black
    centre: [-0.7, 0.166]
    yaw: 4.8778
    half: [0.409, 0.613, 0.383]
  - category: tv stand
    color: red
    centre: [-2.212, -1.463]
    half: [0.218, 0.679, 0.509]
  - category: armchair
    color: red
    centre: [-1.105, 2.032]
    yaw: -1.5708
    half: [0.398, 0.423, 0.423]
  target: 2
- id: search-s31000-0045
  kind: search
  seed: 1597551209
  instruction: search for the purple lamp
  start: [-0.868, 0.946, 2.2455]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.938, -1.106]
    yaw: 3.1416
    half: [0.492, 1.038, 0.465]
  - category: lamp
    color: purple
    centre: [0.459, -1.782]
    yaw: 0.2774
    half: [0.184, 0.184, 0.734]
  - category: bookshelf
    color: purple
    centre: [-2.249, 0.865]
    half: [0.181, 0.465, 0.93]
  - category: tv stand
    color: orange
    centre: [0.916, 2.21]
    yaw: -1.5708
    half: [0.22, 0.685, 0.514]
  - category: armchair
    color: orange
    centre: [1.534, 0.611]
    yaw: -0.1131
    half: [0.4, 0.425, 0.425]
  target: 1
- id: search-s31000-0046
  kind: search
  seed: 1071410720
  instruction: there is the brown table somewhere; find it
  start: [0.723, 1.438, 0.5378]
  obstacles:
  - category: sofa
    color: black
    centre: [1.937, 1.165]
    yaw: 3.1416
    half: [0.493, 1.04, 0.465]
  - category: table
    color: brown
    centre: [-0.384, -1.089]
    yaw: 3.4923
    half: [0.42, 0.63, 0.394]
  - category: tv stand
    color: grey
    centre: [-1.472, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  - category: plant
    color: red
    centre: [2.007, -0.591]
    yaw: 4.9067
    half: [0.243, 0.243, 0.541]
  target: 1
- id: search-s31000-0047
  kind: search
  seed: 1331872726
  instruction: go to the black armchair
  start: [-0.941, 1.391, 0.3373]
  obstacles:
  - category: sofa
    color: white
    centre: [1.499, 2.017]
    yaw: -1.5708
    half: [0.413, 0.872, 0.39]
  - category: armchair
    color: black
    centre: [0.96, -2.046]
    yaw: 1.5708
    half: [0.384, 0.408, 0.408]
  - category: table
    color: orange
    centre: [-0.705, -0.484]
    yaw: 1.8698
    half: [0.432, 0.648, 0.405]
  - category: tv stand
    color: grey
    centre: [-0.694, -2.184]
    yaw: 1.5708
    half: [0.246, 0.766, 0.574]
  target: 1
- id: search-s31000-0048
  kind: search
  seed: 618444740
  instruction: there is the blue easy chair somewhere; find it
  start: [-1.583, 0.555, 1.2734]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.434, 2.007]
    yaw: -1.5708
    half: [0.423, 0.892, 0.399]
  - category: bookshelf
    color: blue
    centre: [-1.499, 2.243]
    yaw: -1.5708
    half: [0.187, 0.48, 0.96]
  - category: table
    color: grey
    centre: [-0.494, 0.761]
    yaw: -0.1418
    half: [0.39, 0.585, 0.366]
  - category: armchair
    color: blue
    centre: [1.289, -1.999]
    yaw: 1.5708
    half: [0.431, 0.458, 0.458]
  target: 3
- id: search-s31000-0049
  kind: search
  seed: 1764398140
  instruction: look for the violet sofa
  start: [-0.648, -0.822, 1.29]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.979, -0.333]
    yaw: 3.1416
    half: [0.451, 0.951, 0.426]
  - category: lamp
    color: purple
    centre: [0.649, 1.466]
    yaw: 2.9526
    half: [0.187, 0.187, 0.747]
  - category: plant
    color: purple
    centre: [0.702, -2.215]
    yaw: 1.5708
    half: [0.215, 0.215, 0.477]
  - category: armchair
    color: white
    centre: [-2.07, 0.219]
    half: [0.36, 0.383, 0.383]
  target: 0
- id: search-s31000-0050
  kind: search
  seed: 659591202
  instruction: search for the orange floor lamp
  start: [1.135, -1.04, -2.0075]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.999, 0.465]
    half: [0.431, 0.91, 0.407]
  - category: lamp
    color: orange
    centre: [-2.199, 2.216]
    yaw: -1.5708
    half: [0.214, 0.214, 0.855]
  - category: armchair
    color: green
    centre: [0.86, 2.049]
    yaw: -1.5708
    half: [0.381, 0.405, 0.405]
  - category: table
    color: purple
    centre: [-0.239, -0.215]
    yaw: 1.183
    half: [0.429, 0.644, 0.402]
  - category: tv stand
    color: black
    centre: [2.216, 1.712]
    yaw: 3.1416
    half: [0.214, 0.664, 0.498]
  - category: plant
    color: blue
    centre: [2.224, 0.52]
    yaw: 3.1416
    half: [0.206, 0.206, 0.458]
  target: 1
- id: search-s31000-0051
  kind: search
  seed: 926825116
  instruction: locate the red bookshelf and stop next to it
  start: [-0.279, -1.281, 0.1769]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.065, 1.962]
    yaw: -1.5708
    half: [0.468, 0.987, 0.442]
  - category: bookshelf
    color: red
    centre: [-2.266, 1.006]
    half: [0.164, 0.422, 0.844]
  - category: tv stand
    color: yellow
    centre: [-1.478, -2.209]
    yaw: 1.5708
    half: [0.221, 0.687, 0.515]
  - category: lamp
    color: white
    centre: [-2.247, -1.305]
    half: [0.183, 0.183, 0.73]
  target: 1
- id: search-s31000-0052
  kind: search
  seed: 2109366544
  instruction: find the black table
  start: [0.088, -1.463, -2.5429]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.988, 0.693]
    half: [0.442, 0.934, 0.418]
  - category: lamp
    color: yellow
    centre: [-1.54, -2.242]
    yaw: 1.5708
    half: [0.188, 0.188, 0.75]
  - category: table
    color: black
    centre: [1.472, 0.746]
    yaw: -0.3166
    half: [0.411, 0.616, 0.385]
  - category: plant
    color: red
    centre: [-2.213, -1.25]
    half: [0.217, 0.217, 0.482]
  target: 2
- id: search-s31000-0053
  kind: search
  seed: 1544316040
  instruction: find the white settee
  start: [1.001, 0.692, -0.4233]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.007, 0.766]
    half: [0.423, 0.892, 0.399]
  - category: plant
    color: red
    centre: [-0.493, -1.465]
    yaw: 4.9396
    half: [0.219, 0.219, 0.486]
  - category: lamp
    color: brown
    centre: [0.743, -0.56]
    yaw: 3.2531
    half: [0.219, 0.219, 0.878]
  - category: bookshelf
    color: yellow
    centre: [1.714, 2.266]
    yaw: -1.5708
    half: [0.164, 0.421, 0.841]
  - category: armchair
    color: brown
    centre: [2.054, -0.219]
    yaw: 3.1416
    half: [0.376, 0.4, 0.4]
  - category: table
    color: brown
    centre: [-0.268, 0.145]
    yaw: 1.2608
    half: [0.429, 0.644, 0.403]
  target: 0
- id: search-s31000-0054
  kind: search
  seed: 802618943
  instruction: look for the white armchair
  start: [1.879, -1.102, -2.1288]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.47, -2.014]
    yaw: 1.5708
    half: [0.416, 0.878, 0.393]
  - category: tv stand
    color: orange
    centre: [-1.13, 2.22]
    yaw: -1.5708
    half: [0.21, 0.653, 0.489]
  - category: armchair
    color: white
    centre: [-1.694, -0.372]
    yaw: 2.9878
    half: [0.368, 0.39, 0.39]
  - category: table
    color: black
    centre: [0.73, 0.412]
    yaw: 1.7608
    half: [0.438, 0.656, 0.41]
  target: 2
- id: search-s31000-0055
  kind: search
  seed: 1490301829
  instruction: look for the gray easy chair
  start: [0.61, -0.968, -1.541]
  obstacles:
  - category: sofa
    color: blue
    centre: [2.023, -0.895]
    yaw: 3.1416
    half: [0.407, 0.86, 0.385]
  - category: plant
    color: purple
    centre: [-0.876, -2.223]
    yaw: 1.5708
    half: [0.207, 0.207, 0.461]
  - category: table
    color: white
    centre: [0.383, 0.817]
    yaw: 3.202
    half: [0.435, 0.652, 0.408]
  - category: armchair
    color: grey
    centre: [-1.991, -0.953]
    half: [0.439, 0.467, 0.467]
  - category: lamp
    color: orange
    centre: [0.317, -1.964]
    yaw: 1.7933
    half: [0.211, 0.211, 0.844]
  target: 3
- id: search-s31000-0056
  kind: search
  seed: 1153993035
  instruction: go to the brown shelf
  start: [0.707, -0.038, 0.243]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.972, -0.378]
    half: [0.458, 0.966, 0.432]
  - category: bookshelf
    color: brown
    centre: [-2.259, -1.962]
    half: [0.171, 0.439, 0.878]
  - category: tv stand
    color: white
    centre: [1.326, -2.194]
    yaw: 1.5708
    half: [0.236, 0.734, 0.551]
  - category: lamp
    color: blue
    centre: [1.286, -1.495]
    yaw: 4.4829
    half: [0.193, 0.193, 0.774]
  - category: armchair
    color: purple
    centre: [0.209, 1.038]
    yaw: 3.522
    half: [0.426, 0.453, 0.453]
  target: 1
- id: search-s31000-0057
  kind: search
  seed: 634512369
  instruction: find the white bookcase
  start: [-1.746, 0.539, -1.2294]
  obstacles:
  - category: sofa
    color: white
    centre: [-2.014, -1.311]
    half: [0.416, 0.879, 0.393]
  - category: armchair
    color: brown
    centre: [1.467, -1.654]
    yaw: 0.0193
    half: [0.36, 0.383, 0.383]
  - category: lamp
    color: black
    centre: [1.374, 2.211]
    yaw: -1.5708
    half: [0.219, 0.219, 0.876]
  - category: bookshelf
    color: white
    centre: [2.255, 0.783]
    yaw: 3.1416
    half: [0.175, 0.45, 0.9]
  target: 3
- id: search-s31000-0058
  kind: search
  seed: 173906486
  instruction: locate the orange couch and stop next to it
  start: [1.419, 1.092, -0.2995]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.984, -0.396]
    half: [0.446, 0.941, 0.421]
  - category: armchair
    color: blue
    centre: [-0.274, -0.088]
    yaw: 4.3522
    half: [0.406, 0.432, 0.432]
  - category: plant
    color: grey
    centre: [2.225, 2.017]
    yaw: 3.1416
    half: [0.205, 0.205, 0.456]
  - category: table
    color: red
    centre: [0.651, -1.181]
    yaw: 3.4854
    half: [0.371, 0.557, 0.348]
  - category: tv stand
    color: purple
    centre: [1.112, 2.2]
    yaw: -1.5708
    half: [0.23, 0.715, 0.536]
  - category: lamp
    color: grey
    centre: [2.112, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.724]
  target: 0
- id: search-s31000-0059
  kind: search
  seed: 2104458891
  instruction: look for the brown easy chair
  start: [1.509, -0.787, 1.3281]
  obstacles:
  - category: sofa
    color: black
    centre: [2.014, 1.358]
    yaw: 3.1416
    half: [0.416, 0.878, 0.393]
  - category: armchair
    color: brown
    centre: [-2.036, -0.945]
    half: [0.394, 0.419, 0.419]
  - category: plant
    color: brown
    centre: [0.685, -1.758]
    yaw: 4.7697
    half: [0.234, 0.234, 0.521]
  - category: tv stand
    color: green
    centre: [-1.278, 2.194]
    yaw: -1.5708
    half: [0.236, 0.736, 0.552]
  - category: table
    color: yellow
    centre: [0.644, 0.793]
    yaw: 4.4113
    half: [0.384, 0.576, 0.36]
  target: 1
- id: search-s31000-0060
  kind: search
  seed: 1733987327
  instruction: find the brown plant and wait next to it
  start: [-0.937, -0.989, 1.0083]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.964, 0.345]
    half: [0.466, 0.984, 0.44]
  - category: bookshelf
    color: blue
    centre: [1.044, 2.271]
    yaw: -1.5708
    half: [0.159, 0.408, 0.816]
  - category: armchair
    color: white
    centre: [0.064, 1.265]
    yaw: 3.3085
    half: [0.39, 0.415, 0.415]
  - category: plant
    color: brown
    centre: [-2.214, 1.914]
    half: [0.216, 0.216, 0.479]
  - category: table
    color: brown
    centre: [0.618, -1.377]
    yaw: 1.3039
    half: [0.41, 0.615, 0.385]
  - category: lamp
    color: blue
    centre: [2.235, -0.314]
    yaw: 3.1416
    half: [0.195, 0.195, 0.779]
  target: 3
- id: search-s31000-0061
  kind: search
  seed: 703690100
  instruction: look for the purple lamp
  start: [0.302, -1.457, 1.2476]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.992, 0.678]
    half: [0.438, 0.926, 0.414]
  - category: lamp
    color: purple
    centre: [-0.796, 0.432]
    yaw: 0.2253
    half: [0.181, 0.181, 0.722]
  - category: armchair
    color: orange
    centre: [0.796, 1.644]
    yaw: -0.3776
    half: [0.42, 0.447, 0.447]
  - category: tv stand
    color: white
    centre: [2.205, -0.95]
    yaw: 3.1416
    half: [0.225, 0.699, 0.524]
  - category: plant
    color: orange
    centre: [2.194, 1.395]
    yaw: 3.1416
    half: [0.236, 0.236, 0.524]
  - category: bookshelf
    color: grey
    centre: [1.612, 2.27]
    yaw: -1.5708
    half: [0.16, 0.412, 0.824]
  target: 1
- id: search-s31000-0062
  kind: search
  seed: 504658087
  instruction: search for the black couch
  start: [-1.875, 0.318, -0.9117]
  obstacles:
  - category: sofa
    color: black
    centre: [1.959, 0.598]
    yaw: 3.1416
    half: [0.471, 0.994, 0.445]
  - category: tv stand
    color: green
    centre: [-2.199, -1.437]
    half: [0.231, 0.719, 0.539]
  - category: bookshelf
    color: white
    centre: [2.265, -1.764]
    yaw: 3.1416
    half: [0.165, 0.424, 0.849]
  - category: table
    color: green
    centre: [0.768, -1.48]
    yaw: 1.7099
    half: [0.429, 0.644, 0.403]
  - category: lamp
    color: blue
    centre: [-1.85, 1.566]
    yaw: 4.9488
    half: [0.197, 0.197, 0.789]
  target: 0
- id: search-s31000-0063
  kind: search
  seed: 1665224825
  instruction: find the yellow easy chair
  start: [-0.11, 0.391, 0.3925]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.969, -0.526]
    yaw: 3.1416
    half: [0.461, 0.972, 0.435]
  - category: armchair
    color: yellow
    centre: [-2.015, -0.968]
    half: [0.415, 0.441, 0.441]
  - category: table
    color: green
    centre: [-1.171, 0.561]
    yaw: -0.34
    half: [0.374, 0.561, 0.351]
  - category: bookshelf
    color: blue
    centre: [-0.405, 2.238]
    yaw: -1.5708
    half: [0.192, 0.494, 0.988]
  - category: plant
    color: white
    centre: [-0.263, -1.315]
    yaw: 0.1931
    half: [0.215, 0.215, 0.479]
  target: 1
- id: search-s31000-0064
  kind: search
  seed: 92141407
  instruction: there is the orange settee somewhere; find it
  start: [1.47, 1.687, 2.6328]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.957, 0.09]
    half: [0.473, 0.998, 0.447]
  - category: lamp
    color: grey
    centre: [2.229, 1.241]
    yaw: 3.1416
    half: [0.201, 0.201, 0.806]
  - category: armchair
    color: white
    centre: [0.108, -2.048]
    yaw: 1.5708
    half: [0.382, 0.405, 0.405]
  - category: table
    color: blue
    centre: [1.002, -0.388]
    yaw: 4.7869
    half: [0.388, 0.581, 0.363]
  - category: tv stand
    color: orange
    centre: [0.126, 2.183]
    yaw: -1.5708
    half: [0.247, 0.77, 0.577]
  - category: bookshelf
    color: white
    centre: [-2.263, -1.651]
    half: [0.167, 0.429, 0.859]
  target: 0
- id: search-s31000-0065
  kind: search
  seed: 1852846634
  instruction: locate the black sofa and stop next to it
  start: [-1.413, -0.209, -0.5656]
  obstacles:
  - category: sofa
    color: black
    centre: [0.966, 1.947]
    yaw: -1.5708
    half: [0.483, 1.02, 0.456]
  - category: armchair
    color: orange
    centre: [-1.472, -2.039]
    yaw: 1.5708
    half: [0.391, 0.416, 0.416]
  - category: lamp
    color: orange
    centre: [-0.649, -1.771]
    yaw: 3.1404
    half: [0.203, 0.203, 0.814]
  - category: table
    color: green
    centre: [0.958, -0.99]
    yaw: 5.1049
    half: [0.421, 0.632, 0.395]
  target: 0
- id: search-s31000-0066
  kind: search
  seed: 1441952814
  instruction: look for the white floor lamp
  start: [0.919, 1.479, 1.0768]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.958, -0.407]
    yaw: 3.1416
    half: [0.472, 0.996, 0.446]
  - category: bookshelf
    color: blue
    centre: [-0.642, 2.262]
    yaw: -1.5708
    half: [0.168, 0.433, 0.866]
  - category: plant
    color: yellow
    centre: [1.352, -1.964]
    yaw: 1.3072
    half: [0.232, 0.232, 0.516]
  - category: tv stand
    color: yellow
    centre: [2.202, 1.715]
    yaw: 3.1416
    half: [0.228, 0.71, 0.532]
  - category: lamp
    color: white
    centre: [-1.228, -0.797]
    yaw: 3.0607
    half: [0.192, 0.192, 0.767]
  target: 4
- id: search-s31000-0067
  kind: search
  seed: 44936633
  instruction: look for the orange bookshelf
  start: [0.248, 1.415, 2.6812]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.97, -0.464]
    half: [0.46, 0.97, 0.434]
  - category: lamp
    color: red
    centre: [-1.669, 1.315]
    yaw: 3.0262
    half: [0.194, 0.194, 0.774]
  - category: armchair
    color: white
    centre: [2.007, -1.438]
    yaw: 3.1416
    half: [0.423, 0.45, 0.45]
  - category: bookshelf
    color: orange
    centre: [1.901, -2.249]
    yaw: 1.5708
    half: [0.181, 0.464, 0.929]
  target: 3
- id: search-s31000-0068
  kind: search
  seed: 768646130
  instruction: locate the white shelf and stop next to it
  start: [-1.38, 0.014, -1.3644]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.982, 0.818]
    yaw: 3.1416
    half: [0.448, 0.945, 0.423]
  - category: tv stand
    color: orange
    centre: [0.812, 2.195]
    yaw: -1.5708
    half: [0.235, 0.733, 0.549]
  - category: bookshelf
    color: white
    centre: [2.254, -0.938]
    yaw: 3.1416
    half: [0.176, 0.452, 0.904]
  - category: lamp
    color: yellow
    centre: [-1.118, -2.218]
    yaw: 1.5708
    half: [0.212, 0.212, 0.85]
  target: 2
- id: search-s31000-0069
  kind: search
  seed: 1652632970
  instruction: there is the yellow floor lamp somewhere; find it
  start: [0.994, -0.168, 1.5724]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.004, 1.998]
    yaw: -1.5708
    half: [0.432, 0.913, 0.408]
  - category: lamp
    color: yellow
    centre: [-1.659, -0.933]
    yaw: 4.7241
    half: [0.181, 0.181, 0.722]
  - category: tv stand
    color: white
    centre: [-2.201, -0.376]
    half: [0.229, 0.713, 0.534]
  - category: bookshelf
    color: purple
    centre: [2.246, -0.42]
    yaw: 3.1416
    half: [0.184, 0.472, 0.944]
  target: 1
- id: search-s31000-0070
  kind: search
  seed: 1355483825
  instruction: go to the black plant
  start: [0.054, -0.751, -1.3274]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.971, 0.907]
    half: [0.459, 0.969, 0.433]
  - category: table
    color: blue
    centre: [0.819, 0.374]
    yaw: 1.3362
    half: [0.39, 0.585, 0.366]
  - category: plant
    color: black
    centre: [0.07, 2.214]
    yaw: -1.5708
    half: [0.216, 0.216, 0.479]
  - category: bookshelf
    color: purple
    centre: [-1.772, -2.256]
    yaw: 1.5708
    half: [0.174, 0.447, 0.893]
  target: 2
- id: search-s31000-0071
  kind: search
  seed: 124913788
  instruction: find the brown bookshelf and wait next to it
  start: [1.432, -0.339, -1.2964]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.465, 2.016]
    yaw: -1.5708
    half: [0.414, 0.873, 0.391]
  - category: plant
    color: black
    centre: [0.592, 2.19]
    yaw: -1.5708
    half: [0.24, 0.24, 0.533]
  - category: bookshelf
    color: brown
    centre: [-2.264, 0.733]
    half: [0.166, 0.426, 0.851]
  - category: lamp
    color: yellow
    centre: [1.389, 1.071]
    yaw: 3.194
    half: [0.209, 0.209, 0.836]
  - category: armchair
    color: brown
    centre: [-1.741, -1.054]
    yaw: 4.7158
    half: [0.427, 0.453, 0.453]
  - category: table
    color: brown
    centre: [0.463, 0.92]
    yaw: 3.053
    half: [0.43, 0.645, 0.403]
  target: 2
- id: search-s31000-0072
  kind: search
  seed: 736095753
  instruction: there is the violet table somewhere; find it
  start: [-1.693, 0.002, 2.5625]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.983, 0.689]
    yaw: 3.1416
    half: [0.447, 0.943, 0.422]
  - category: plant
    color: yellow
    centre: [1.219, -2.186]
    yaw: 1.5708
    half: [0.244, 0.244, 0.542]
  - category: tv stand
    color: green
    centre: [-0.255, 2.227]
    yaw: -1.5708
    half: [0.203, 0.631, 0.473]
  - category: table
    color: purple
    centre: [1.191, -1.159]
    yaw: 4.5452
    half: [0.419, 0.628, 0.392]
  - category: bookshelf
    color: yellow
    centre: [-0.685, -2.246]
    yaw: 1.5708
    half: [0.184, 0.474, 0.949]
  target: 3
- id: search-s31000-0073
  kind: search
  seed: 31165319
  instruction: there is the white lamp somewhere; find it
  start: [0.874, -1.623, -0.9777]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.527, 1.956]
    yaw: -1.5708
    half: [0.474, 1.001, 0.448]
  - category: lamp
    color: white
    centre: [-1.152, 0.094]
    yaw: 0.2477
    half: [0.184, 0.184, 0.738]
  - category: tv stand
    color: orange
    centre: [2.205, 0.444]
    yaw: 3.1416
    half: [0.225, 0.701, 0.525]
  - category: plant
    color: grey
    centre: [1.979, -0.807]
    yaw: 3.1195
    half: [0.204, 0.204, 0.454]
  target: 1
- id: search-s31000-0074
  kind: search
  seed: 100484363
  instruction: search for the yellow sofa
  start: [0.747, 0.846, 0.7843]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.937, -0.524]
    half: [0.493, 1.04, 0.465]
  - category: lamp
    color: grey
    centre: [-0.238, -2.238]
    yaw: 1.5708
    half: [0.192, 0.192, 0.768]
  - category: bookshelf
    color: yellow
    centre: [1.418, 2.255]
    yaw: -1.5708
    half: [0.175, 0.451, 0.901]
  - category: table
    color: blue
    centre: [0.441, -0.973]
    yaw: 5.1056
    half: [0.41, 0.616, 0.385]
  - category: tv stand
    color: red
    centre: [-0.172, 2.203]
    yaw: -1.5708
    half: [0.227, 0.707, 0.53]
  - category: plant
    color: red
    centre: [0.327, -0.184]
    yaw: 5.1073
    half: [0.209, 0.209, 0.464]
  target: 0
- id: search-s31000-0075
  kind: search
  seed: 334289555
  instruction: go to the grey tv stand
  start: [1.326, 1.132, -0.8994]
  obstacles:
  - category: sofa
    color: white
    centre: [1.967, -1.066]
    yaw: 3.1416
    half: [0.463, 0.978, 0.437]
  - category: tv stand
    color: grey
    centre: [-2.184, 0.802]
    half: [0.246, 0.764, 0.573]
  - category: bookshelf
    color: black
    centre: [0.104, -2.26]
    yaw: 1.5708
    half: [0.17, 0.438, 0.877]
  - category: table
    color: purple
    centre: [0.557, -0.197]
    yaw: -0.1488
    half: [0.387, 0.58, 0.363]
  target: 1
- id: search-s31000-0076
  kind: search
  seed: 382994596
  instruction: search for the white lamp
  start: [1.352, -1.734, 1.0271]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.96, 1.079]
    half: [0.47, 0.992, 0.444]
  - category: lamp
    color: white
    centre: [-0.569, 0.236]
    yaw: 3.474
    half: [0.212, 0.212, 0.846]
  - category: armchair
    color: brown
    centre: [1.219, -0.455]
    yaw: 0.2185
    half: [0.439, 0.467, 0.467]
  - category: plant
    color: grey
    centre: [-0.064, 1.37]
    yaw: -0.2958
    half: [0.241, 0.241, 0.536]
  target: 1
- id: search-s31000-0077
  kind: search
  seed: 1392407283
  instruction: there is the orange tv stand somewhere; find it
  start: [-0.932, 0.608, 1.7654]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.897, -2.006]
    yaw: 1.5708
    half: [0.424, 0.895, 0.4]
  - category: plant
    color: black
    centre: [1.898, -0.379]
    yaw: 1.3528
    half: [0.225, 0.225, 0.499]
  - category: tv stand
    color: orange
    centre: [-0.885, -2.191]
    yaw: 1.5708
    half: [0.239, 0.742, 0.557]
  - category: lamp
    color: blue
    centre: [1.635, 2.222]
    yaw: -1.5708
    half: [0.208, 0.208, 0.833]
  - category: table
    color: red
    centre: [0.967, -0.54]
    yaw: 2.9774
    half: [0.432, 0.648, 0.405]
  target: 2
- id: search-s31000-0078
  kind: search
  seed: 734940448
  instruction: locate the yellow tv stand and stop next to it
  start: [-0.066, 1.118, -0.4756]
  obstacles:
  - category: sofa
    color: black
    centre: [0.154, -1.97]
    yaw: 1.5708
    half: [0.46, 0.971, 0.434]
  - category: armchair
    color: grey
    centre: [-2.067, -1.613]
    half: [0.363, 0.386, 0.386]
  - category: plant
    color: grey
    centre: [-1.914, 2.205]
    yaw: -1.5708
    half: [0.225, 0.225, 0.499]
  - category: lamp
    color: white
    centre: [-0.959, 1.525]
    yaw: 5.075
    half: [0.21, 0.21, 0.839]
  - category: tv stand
    color: yellow
    centre: [-2.185, 0.145]
    half: [0.245, 0.762, 0.571]
  - category: bookshelf
    color: green
    centre: [2.243, 1.08]
    yaw: 3.1416
    half: [0.187, 0.48, 0.96]
  target: 4
- id: search-s31000-0079
  kind: search
  seed: 317183370
  instruction: locate the black table and stop next to it
  start: [0.693, -0.389, 2.258]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.965, 0.536]
    half: [0.465, 0.981, 0.439]
  - category: table
    color: black
    centre: [-1.617, -1.498]
    yaw: -0.0843
    half: [0.388, 0.583, 0.364]
  - category: tv stand
    color: yellow
    centre: [2.185, -0.456]
    yaw: 3.1416
    half: [0.245, 0.763, 0.572]
  - category: lamp
    color: black
    centre: [-0.667, -2.219]
    yaw: 1.5708
    half: [0.211, 0.211, 0.845]
  - category: plant
    color: red
    centre: [2.21, -1.601]
    yaw: 3.1416
    half: [0.22, 0.22, 0.49]
  target: 1
- id: search-s31000-0080
  kind: search
  seed: 772109196
  instruction: find the red bookshelf and wait next to it
  start: [1.555, 1.213, 2.496]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.003, 0.254]
    half: [0.427, 0.901, 0.403]
  - category: plant
    color: black
    centre: [-0.37, 2.193]
    yaw: -1.5708
    half: [0.237, 0.237, 0.526]
  - category: lamp
    color: yellow
    centre: [1.008, -2.244]
    yaw: 1.5708
    half: [0.186, 0.186, 0.743]
  - category: tv stand
    color: black
    centre: [-1.62, 2.201]
    yaw: -1.5708
    half: [0.229, 0.713, 0.535]
  - category: bookshelf
    color: red
    centre: [-1.822, -2.241]
    yaw: 1.5708
    half: [0.189, 0.487, 0.974]
  - category: armchair
    color: white
    centre: [2.03, -1.141]
    yaw: 3.1416
    half: [0.4, 0.425, 0.425]
  target: 4
- id: search-s31000-0081
  kind: search
  seed: 1240721193
  instruction: there is the purple houseplant somewhere; find it
  start: [-1.108, -1.694, -2.0051]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.946, -1.339]
    yaw: 3.1416
    half: [0.484, 1.022, 0.457]
  - category: tv stand
    color: green
    centre: [0.155, 2.208]
    yaw: -1.5708
    half: [0.222, 0.69, 0.518]
  - category: plant
    color: purple
    centre: [1.401, 2.205]
    yaw: -1.5708
    half: [0.225, 0.225, 0.5]
  - category: bookshelf
    color: yellow
    centre: [-2.246, 1.95]
    half: [0.184, 0.472, 0.945]
  target: 2
- id: search-s31000-0082
  kind: search
  seed: 999466716
  instruction: find the red lamp and wait next to it
  start: [-0.98, 1.295, 2.557]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.952, 0.476]
    yaw: 3.1416
    half: [0.478, 1.009, 0.452]
  - category: armchair
    color: brown
    centre: [-0.844, 0.152]
    yaw: 4.7207
    half: [0.43, 0.457, 0.457]
  - category: lamp
    color: red
    centre: [1.923, -2.226]
    yaw: 1.5708
    half: [0.204, 0.204, 0.816]
  - category: bookshelf
    color: yellow
    centre: [0.821, 2.258]
    yaw: -1.5708
    half: [0.172, 0.442, 0.884]
  - category: table
    color: grey
    centre: [-0.629, -1.238]
    yaw: 4.8166
    half: [0.425, 0.638, 0.399]
  - category: plant
    color: black
    centre: [2.189, -1.018]
    yaw: 3.1416
    half: [0.241, 0.241, 0.535]
  target: 2
- id: search-s31000-0083
  kind: search
  seed: 2008394001
  instruction: locate the purple lamp and stop next to it
  start: [-1.104, 1.581, 1.0478]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.947, -0.63]
    yaw: 3.1416
    half: [0.483, 1.019, 0.456]
  - category: lamp
    color: purple
    centre: [-0.843, -0.661]
    yaw: 4.3858
    half: [0.188, 0.188, 0.75]
  - category: bookshelf
    color: orange
    centre: [1.424, -2.26]
    yaw: 1.5708
    half: [0.17, 0.436, 0.873]
  - category: tv stand
    color: brown
    centre: [-2.221, -0.663]
    half: [0.209, 0.65, 0.487]
  - category: plant
    color: orange
    centre: [-0.1, -2.224]
    yaw: 1.5708
    half: [0.206, 0.206, 0.459]
  - category: table
    color: black
    centre: [1.271, 1.662]
    yaw: 4.5225
    half: [0.372, 0.558, 0.349]
  target: 1
- id: search-s31000-0084
  kind: search
  seed: 2062874208
  instruction: locate the black table and stop next to it
  start: [-1.305, -1.873, -1.3928]
  obstacles:
  - category: sofa
    color: red
    centre: [-2.002, 0.72]
    half: [0.428, 0.904, 0.404]
  - category: armchair
    color: white
    centre: [1.599, -1.16]
    yaw: 3.1001
    half: [0.377, 0.4, 0.4]
  - category: table
    color: black
    centre: [0.798, -0.17]
    yaw: 1.7146
    half: [0.418, 0.628, 0.392]
  - category: lamp
    color: black
    centre: [1.069, -2.228]
    yaw: 1.5708
    half: [0.202, 0.202, 0.808]
  target: 2
- id: search-s31000-0085
  kind: search
  seed: 673460615
  instruction: look for the grey sofa
  start: [-0.506, 0.704, 1.7823]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.989, 0.128]
    yaw: 3.1416
    half: [0.441, 0.932, 0.417]
  - category: lamp
    color: brown
    centre: [-0.923, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.866]
  - category: armchair
    color: red
    centre: [1.333, -2.06]
    yaw: 1.5708
    half: [0.37, 0.393, 0.393]
  - category: tv stand
    color: grey
    centre: [-2.216, -1.07]
    half: [0.214, 0.665, 0.499]
  target: 0
- id: search-s31000-0086
  kind: search
  seed: 891941572
  instruction: go to the green television
  start: [-0.149, -1.845, 3.0314]
  obstacles:
  - category: sofa
    color: red
    centre: [0.637, 1.984]
    yaw: -1.5708
    half: [0.446, 0.941, 0.421]
  - category: tv stand
    color: green
    centre: [2.186, -0.793]
    yaw: 3.1416
    half: [0.244, 0.759, 0.569]
  - category: lamp
    color: red
    centre: [-0.668, 2.248]
    yaw: -1.5708
    half: [0.182, 0.182, 0.729]
  - category: plant
    color: yellow
    centre: [0.925, -1.091]
    yaw: 0.2224
    half: [0.217, 0.217, 0.482]
  - category: armchair
    color: orange
    centre: [-0.033, -0.184]
    yaw: -0.1504
    half: [0.425, 0.452, 0.452]
  target: 1
- id: search-s31000-0087
  kind: search
  seed: 1629862205
  instruction: locate the gray easy chair and stop next to it
  start: [1.824, 0.872, 1.3105]
  obstacles:
  - category: sofa
    color: black
    centre: [-2.012, -0.576]
    half: [0.418, 0.883, 0.395]
  - category: bookshelf
    color: white
    centre: [-1.302, -2.263]
    yaw: 1.5708
    half: [0.167, 0.429, 0.857]
  - category: tv stand
    color: blue
    centre: [2.189, -0.727]
    yaw: 3.1416
    half: [0.241, 0.75, 0.563]
  - category: armchair
    color: grey
    centre: [-0.594, 0.708]
    yaw: -0.0217
    half: [0.426, 0.453, 0.453]
  - category: lamp
    color: purple
    centre: [-1.901, 2.223]
    yaw: -1.5708
    half: [0.207, 0.207, 0.828]
  - category: table
    color: yellow
    centre: [-0.819, -0.818]
    yaw: 2.8182
    half: [0.417, 0.626, 0.391]
  target: 3
- id: search-s31000-0088
  kind: search
  seed: 99517540
  instruction: go to the white bookcase
  start: [0.678, -1.728, -0.961]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.168, 1.94]
    yaw: -1.5708
    half: [0.49, 1.034, 0.463]
  - category: lamp
    color: blue
    centre: [1.085, 0.819]
    yaw: -0.333
    half: [0.195, 0.195, 0.782]
  - category: plant
    color: brown
    centre: [-0.58, -2.187]
    yaw: 1.5708
    half: [0.243, 0.243, 0.539]
  - category: bookshelf
    color: white
    centre: [1.582, 2.246]
    yaw: -1.5708
    half: [0.184, 0.473, 0.947]
  - category: armchair
    color: red
    centre: [-2.03, 0.994]
    half: [0.4, 0.425, 0.425]
  - category: tv stand
    color: purple
    centre: [2.198, -1.156]
    yaw: 3.1416
    half: [0.232, 0.721, 0.541]
  target: 3
- id: search-s31000-0089
  kind: search
  seed: 541966877
  instruction: search for the violet houseplant
  start: [-0.673, -0.471, -2.5354]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.942, -0.466]
    yaw: 3.1416
    half: [0.488, 1.031, 0.461]
  - category: lamp
    color: orange
    centre: [0.511, -1.563]
    yaw: 0.3672
    half: [0.218, 0.218, 0.872]
  - category: plant
    color: purple
    centre: [-0.306, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.469]
  - category: bookshelf
    color: grey
    centre: [2.24, 1.623]
    yaw: 3.1416
    half: [0.19, 0.488, 0.975]
  - category: tv stand
    color: brown
    centre: [-2.218, -1.185]
    half: [0.212, 0.659, 0.494]
  - category: table
    color: yellow
    centre: [0.547, 0.171]
    yaw: 3.2301
    half: [0.379, 0.569, 0.355]
  target: 2
- id: search-s31000-0090
  kind: search
  seed: 160014152
  instruction: locate the violet bookshelf and stop next to it
  start: [-0.955, 1.339, -0.7772]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.972, -0.723]
    yaw: 3.1416
    half: [0.458, 0.968, 0.433]
  - category: plant
    color: blue
    centre: [-0.899, -0.007]
    yaw: -0.2246
    half: [0.233, 0.233, 0.517]
  - category: table
    color: blue
    centre: [0.705, 0.32]
    yaw: 2.8433
    half: [0.412, 0.619, 0.387]
  - category: bookshelf
    color: purple
    centre: [1.701, 2.259]
    yaw: -1.5708
    half: [0.171, 0.439, 0.879]
  target: 3
- id: search-s31000-0091
  kind: search
  seed: 1778594666
  instruction: find the blue sofa
  start: [1.017, -0.416, 0.6975]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.186, 2.019]
    yaw: -1.5708
    half: [0.411, 0.867, 0.388]
  - category: lamp
    color: brown
    centre: [1.398, -1.514]
    yaw: 1.7656
    half: [0.191, 0.191, 0.763]
  - category: plant
    color: grey
    centre: [-0.949, -2.192]
    yaw: 1.5708
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: blue
    centre: [-2.268, -1.723]
    half: [0.162, 0.418, 0.835]
  target: 0
- id: search-s31000-0092
  kind: search
  seed: 1891493374
  instruction: search for the white settee
  start: [-1.025, -0.567, -0.2089]
  obstacles:
  - category: sofa
    color: white
    centre: [-1.497, 1.995]
    yaw: -1.5708
    half: [0.435, 0.919, 0.411]
  - category: lamp
    color: white
    centre: [0.404, -2.214]
    yaw: 1.5708
    half: [0.216, 0.216, 0.866]
  - category: table
    color: purple
    centre: [0.142, -0.135]
    yaw: -0.3083
    half: [0.428, 0.641, 0.401]
  - category: tv stand
    color: grey
    centre: [2.192, 0.835]
    yaw: 3.1416
    half: [0.238, 0.742, 0.556]
  target: 0
- id: search-s31000-0093
  kind: search
  seed: 1806880911
  instruction: locate the blue table and stop next to it
  start: [1.22, 1.718, 2.9506]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.999, 0.65]
    half: [0.431, 0.909, 0.407]
  - category: lamp
    color: red
    centre: [2.241, 1.607]
    yaw: 3.1416
    half: [0.189, 0.189, 0.757]
  - category: table
    color: blue
    centre: [0.529, -0.944]
    yaw: 2.7703
    half: [0.43, 0.645, 0.403]
  - category: tv stand
    color: purple
    centre: [-1.315, -2.22]
    yaw: 1.5708
    half: [0.21, 0.653, 0.49]
  - category: bookshelf
    color: brown
    centre: [1.641, -2.27]
    yaw: 1.5708
    half: [0.16, 0.412, 0.823]
  target: 2
- id: search-s31000-0094
  kind: search
  seed: 514656228
  instruction: go to the blue table
  start: [-1.678, -1.385, -2.8369]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.952, -1.358]
    yaw: 3.1416
    half: [0.478, 1.009, 0.451]
  - category: lamp
    color: black
    centre: [-2.01, -2.225]
    yaw: 1.5708
    half: [0.205, 0.205, 0.821]
  - category: table
    color: blue
    centre: [-1.402, 1.608]
    yaw: 3.0395
    half: [0.424, 0.636, 0.397]
  - category: plant
    color: yellow
    centre: [0.728, 1.907]
    yaw: 1.5302
    half: [0.239, 0.239, 0.531]
  - category: armchair
    color: white
    centre: [-2.052, -0.078]
    half: [0.378, 0.402, 0.402]
  target: 2
- id: search-s31000-0095
  kind: search
  seed: 1956315444
  instruction: there is the orange sofa somewhere; find it
  start: [-1.572, 1.831, -2.6628]
  obstacles:
  - category: sofa
    color: orange
    centre: [-1.992, -0.934]
    half: [0.438, 0.924, 0.413]
  - category: table
    color: yellow
    centre: [1.194, 0.294]
    yaw: 0.16
    half: [0.383, 0.574, 0.359]
  - category: tv stand
    color: purple
    centre: [-1.369, -2.198]
    yaw: 1.5708
    half: [0.232, 0.721, 0.541]
  - category: plant
    color: green
    centre: [0.729, -0.921]
    yaw: 3.2753
    half: [0.23, 0.23, 0.512]
  - category: lamp
    color: black
    centre: [-2.069, 0.685]
    yaw: 3.0343
    half: [0.18, 0.18, 0.721]
  - category: bookshelf
    color: red
    centre: [-0.062, -2.27]
    yaw: 1.5708
    half: [0.16, 0.412, 0.825]
  target: 0
- id: search-s31000-0096
  kind: search
  seed: 1522149323
  instruction: go to the white plant
  start: [0.189, -1.876, -2.0989]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.955, 0.139]
    half: [0.475, 1.003, 0.449]
  - category: armchair
    color: grey
    centre: [1.538, -1.99]
    yaw: 1.5708
    half: [0.44, 0.467, 0.467]
  - category: plant
    color: white
    centre: [-1.171, 2.225]
    yaw: -1.5708
    half: [0.205, 0.205, 0.456]
  - category: tv stand
    color: red
    centre: [-1.48, -2.192]
    yaw: 1.5708
    half: [0.238, 0.741, 0.556]
  - category: table
    color: grey
    centre: [0.742, -0.155]
    yaw: -0.2825
    half: [0.407, 0.611, 0.382]
  target: 2
- id: search-s31000-0097
  kind: search
  seed: 246090219
  instruction: locate the white easy chair and stop next to it
  start: [1.892, 1.089, 1.5341]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.074, -1.968]
    yaw: 1.5708
    half: [0.462, 0.976, 0.437]
  - category: lamp
    color: orange
    centre: [0.583, 0.34]
    yaw: 0.3552
    half: [0.19, 0.19, 0.76]
  - category: armchair
    color: white
    centre: [2.067, -1.812]
    yaw: 3.1416
    half: [0.363, 0.385, 0.385]
  - category: plant
    color: green
    centre: [-1.257, 1.898]
    yaw: 1.5942
    half: [0.241, 0.241, 0.535]
  - category: table
    color: brown
    centre: [-0.26, 1.309]
    yaw: 1.3335
    half: [0.429, 0.643, 0.402]
  target: 2
- id: search-s31000-0098
  kind: search
  seed: 1554428875
  instruction: look for the red potted plant
  start: [-0.687, 0.604, 1.9305]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.26, -1.979]
    yaw: 1.5708
    half: [0.451, 0.952, 0.426]
  - category: plant
    color: red
    centre: [0.969, -0.766]
    yaw: 4.538
    half: [0.236, 0.236, 0.523]
  - category: table
    color: green
    centre: [-0.526, -0.658]
    yaw: 4.7045
    half: [0.377, 0.566, 0.354]
  - category: lamp
    color: yellow
    centre: [2.228, -1.925]
    yaw: 3.1416
    half: [0.202, 0.202, 0.807]
  - category: tv stand
    color: purple
    centre: [-2.211, 1.722]
    half: [0.219, 0.68, 0.51]
  - category: armchair
    color: grey
    centre: [-2.05, -1.016]
    half: [0.38, 0.404, 0.404]
  target: 1
- id: search-s31000-0099
  kind: search
  seed: 1922184570
  instruction: locate the white easy chair and stop next to it
  start: [-1.738, 1.887, 2.2391]
  obstacles:
  - category: sofa
    color: red
    centre: [1.964, 1.367]
    yaw: 3.1416
    half: [0.466, 0.983, 0.44]
  - category: tv stand
    color: brown
    centre: [-0.29, -2.193]
    yaw: 1.5708
    half: [0.237, 0.737, 0.553]
  - category: bookshelf
    color: blue
    centre: [2.269, -1.331]
    yaw: 3.1416
    half: [0.161, 0.415, 0.83]
  - category: armchair
    color: white
    centre: [0.389, -0.274]
    yaw: 1.9668
    half: [0.369, 0.393, 0.393]
  - category: lamp
    color: white
    centre: [1.581, 0.013]
    yaw: 1.2379
    half: [0.207, 0.207, 0.829]
  - category: plant
    color: yellow
    centre: [-0.686, 2.187]
    yaw: -1.5708
    half: [0.243, 0.243, 0.54]
  target: 3
- id: search-s31000-0100
  kind: search
  seed: 336071979
  instruction: find the green couch and wait next to it
  start: [0.425, 1.027, -2.9985]
  obstacles:
  - category: sofa
    color: green
    centre: [0.584, -1.955]
    yaw: 1.5708
    half: [0.475, 1.002, 0.448]
  - category: plant
    color: brown
    centre: [-2.183, 0.993]
    half: [0.247, 0.247, 0.549]
  - category: armchair
    color: blue
    centre: [-0.03, 2.02]
    yaw: -1.5708
    half: [0.41, 0.436, 0.436]
  - category: tv stand
    color: brown
    centre: [-2.219, -1.183]
    half: [0.211, 0.657, 0.493]
  target: 0
- id: search-s31000-0101
  kind: search
  seed: 1097215596
  instruction: go to the orange settee
  start: [0.418, 1.897, 0.9566]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.986, -0.604]
    yaw: 3.1416
    half: [0.444, 0.937, 0.419]
  - category: bookshelf
    color: green
    centre: [1.825, 2.242]
    yaw: -1.5708
    half: [0.188, 0.483, 0.966]
  - category: lamp
    color: green
    centre: [2.221, 0.662]
    yaw: 3.1416
    half: [0.209, 0.209, 0.835]
  - category: armchair
    color: yellow
    centre: [0.634, -0.837]
    yaw: 0.3197
    half: [0.361, 0.383, 0.383]
  - category: table
    color: black
    centre: [-0.798, 0.417]
    yaw: -0.284
    half: [0.438, 0.657, 0.411]
  target: 0
- id: search-s31000-0102
  kind: search
  seed: 34406265
  instruction: locate the grey table and stop next to it
  start: [-1.77, 1.599, 2.0989]
  obstacles:
  - category: sofa
    color: white
    centre: [1.965, -0.574]
    yaw: 3.1416
    half: [0.465, 0.981, 0.439]
  - category: plant
    color: blue
    centre: [0.498, 1.307]
    yaw: 3.5187
    half: [0.217, 0.217, 0.482]
  - category: bookshelf
    color: yellow
    centre: [-0.359, 2.259]
    yaw: -1.5708
    half: [0.171, 0.439, 0.878]
  - category: table
    color: grey
    centre: [0.481, -0.471]
    yaw: 1.5774
    half: [0.389, 0.583, 0.364]
  - category: tv stand
    color: white
    centre: [-0.944, -2.221]
    yaw: 1.5708
    half: [0.209, 0.65, 0.488]
  - category: armchair
    color: white
    centre: [-1.582, 0.118]
    yaw: 3.1185
    half: [0.389, 0.413, 0.413]
  target: 3
- id: search-s31000-0103
  kind: search
  seed: 1106392501
  instruction: search for the white bookcase
  start: [-1.879, 1.084, 2.7639]
  obstacles:
  - category: sofa
    color: red
    centre: [1.983, -0.236]
    yaw: 3.1416
    half: [0.447, 0.944, 0.422]
  - category: bookshelf
    color: white
    centre: [0.418, 2.248]
    yaw: -1.5708
    half: [0.182, 0.469, 0.938]
  - category: armchair
    color: yellow
    centre: [-1.091, 2.058]
    yaw: -1.5708
    half: [0.372, 0.395, 0.395]
  - category: lamp
    color: red
    centre: [-2.225, -0.211]
    half: [0.205, 0.205, 0.821]
  target: 1
- id: search-s31000-0104
  kind: search
  seed: 1469874277
  instruction: locate the orange easy chair and stop next to it
  start: [1.673, -1.857, -3.0941]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.62, -1.968]
    yaw: 1.5708
    half: [0.462, 0.976, 0.437]
  - category: bookshelf
    color: orange
    centre: [-2.24, -1.112]
    half: [0.19, 0.488, 0.977]
  - category: table
    color: yellow
    centre: [0.833, 0.983]
    yaw: 4.3965
    half: [0.368, 0.552, 0.345]
  - category: armchair
    color: orange
    centre: [-1.479, 1.992]
    yaw: -1.5708
    half: [0.438, 0.466, 0.466]
  - category: lamp
    color: blue
    centre: [2.226, 1.777]
    yaw: 3.1416
    half: [0.204, 0.204, 0.817]
  - category: plant
    color: white
    centre: [2.214, 0.141]
    yaw: 3.1416
    half: [0.216, 0.216, 0.479]
  target: 3
- id: search-s31000-0105
  kind: search
  seed: 526233485
  instruction: look for the grey plant
  start: [-1.757, -1.69, -2.95]
  obstacles:
  - category: sofa
    color: brown
    centre: [2.008, -0.505]
    yaw: 3.1416
    half: [0.422, 0.89, 0.398]
  - category: armchair
    color: black
    centre: [-0.423, -2.05]
    yaw: 1.5708
    half: [0.38, 0.403, 0.403]
  - category: plant
    color: grey
    centre: [0.352, -0.866]
    yaw: 1.4404
    half: [0.218, 0.218, 0.484]
  - category: table
    color: red
    centre: [0.626, 1.646]
    yaw: 1.3949
    half: [0.412, 0.618, 0.386]
  - category: lamp
    color: purple
    centre: [-1.11, 1.339]
    yaw: 5.1037
    half: [0.204, 0.204, 0.816]
  target: 2
- id: search-s31000-0106
  kind: search
  seed: 881700076
  instruction: there is the green table somewhere; find it
  start: [-1.674, 0.908, -2.2937]
  obstacles:
  - category: sofa
    color: brown
    centre: [0.158, -1.978]
    yaw: 1.5708
    half: [0.452, 0.954, 0.427]
  - category: tv stand
    color: purple
    centre: [-1.213, 2.203]
    yaw: -1.5708
    half: [0.227, 0.705, 0.529]
  - category: plant
    color: green
    centre: [1.362, -0.399]
    yaw: -0.336
    half: [0.207, 0.207, 0.459]
  - category: bookshelf
    color: blue
    centre: [2.252, -1.598]
    yaw: 3.1416
    half: [0.178, 0.457, 0.913]
  - category: table
    color: green
    centre: [0.41, -0.697]
    yaw: 0.2008
    half: [0.407, 0.61, 0.381]
  - category: lamp
    color: grey
    centre: [1.495, -2.227]
    yaw: 1.5708
    half: [0.203, 0.203, 0.81]
  target: 4
- id: search-s31000-0107
  kind: search
  seed: 390726683
  instruction: there is the brown floor lamp somewhere; find it
  start: [1.177, 0.648, -0.0214]
  obstacles:
  - category: sofa
    color: purple
    centre: [0.409, 2.003]
    yaw: -1.5708
    half: [0.427, 0.902, 0.404]
  - category: tv stand
    color: green
    centre: [-2.205, -1.609]
    half: [0.225, 0.7, 0.525]
  - category: bookshelf
    color: brown
    centre: [2.257, 0.077]
    yaw: 3.1416
    half: [0.173, 0.446, 0.891]
  - category: plant
    color: blue
    centre: [1.347, -0.954]
    yaw: 3.4659
    half: [0.227, 0.227, 0.504]
  - category: lamp
    color: brown
    centre: [0.605, -1.518]
    yaw: -0.0432
    half: [0.19, 0.19, 0.761]
  target: 4
- id: search-s31000-0108
  kind: search
  seed: 2007028806
  instruction: look for the white table
  start: [0.853, -1.821, 0.4078]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.296, -1.977]
    yaw: 1.5708
    half: [0.453, 0.956, 0.427]
  - category: armchair
    color: red
    centre: [-1.736, 0.214]
    yaw: -0.0827
    half: [0.417, 0.443, 0.443]
  - category: bookshelf
    color: yellow
    centre: [2.251, -1.72]
    yaw: 3.1416
    half: [0.179, 0.46, 0.921]
  - category: tv stand
    color: black
    centre: [2.2, 0.905]
    yaw: 3.1416
    half: [0.23, 0.716, 0.537]
  - category: table
    color: white
    centre: [0.067, 0.713]
    yaw: 4.427
    half: [0.427, 0.641, 0.401]
  target: 4
- id: search-s31000-0109
  kind: search
  seed: 1417618433
  instruction: go to the violet bookshelf
  start: [0.648, -0.772, -0.6453]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.681, -2.013]
    yaw: 1.5708
    half: [0.417, 0.88, 0.394]
  - category: lamp
    color: grey
    centre: [2.226, 1.669]
    yaw: 3.1416
    half: [0.204, 0.204, 0.817]
  - category: tv stand
    color: black
    centre: [1.614, -2.212]
    yaw: 1.5708
    half: [0.218, 0.679, 0.509]
  - category: armchair
    color: red
    centre: [2.026, 0.537]
    yaw: 3.1416
    half: [0.404, 0.429, 0.429]
  - category: plant
    color: orange
    centre: [-2.203, 0.12]
    half: [0.227, 0.227, 0.505]
  - category: bookshelf
    color: purple
    centre: [-2.245, -0.888]
    half: [0.185, 0.475, 0.951]
  target: 5
- id: search-s31000-0110
  kind: search
  seed: 24240660
  instruction: search for the gray potted plant
  start: [1.524, 0.374, 2.0644]
  obstacles:
  - category: sofa
    color: blue
    centre: [-1.947, -0.689]
    half: [0.483, 1.02, 0.456]
  - category: plant
    color: grey
    centre: [-0.708, 0.144]
    yaw: 4.761
    half: [0.232, 0.232, 0.516]
  - category: lamp
    color: white
    centre: [0.885, 2.242]
    yaw: -1.5708
    half: [0.188, 0.188, 0.753]
  - category: armchair
    color: green
    centre: [0.622, -1.249]
    yaw: 4.9958
    half: [0.376, 0.399, 0.399]
  - category: tv stand
    color: brown
    centre: [1.004, -2.219]
    yaw: 1.5708
    half: [0.211, 0.656, 0.492]
  target: 1
- id: search-s31000-0111
  kind: search
  seed: 1782158792
  instruction: look for the blue television
  start: [0.089, 1.398, 2.186]
  obstacles:
  - category: sofa
    color: grey
    centre: [-1.998, -0.332]
    half: [0.432, 0.912, 0.408]
  - category: lamp
    color: orange
    centre: [1.77, 2.248]
    yaw: -1.5708
    half: [0.182, 0.182, 0.729]
  - category: tv stand
    color: blue
    centre: [1.035, -2.207]
    yaw: 1.5708
    half: [0.223, 0.695, 0.521]
  - category: bookshelf
    color: white
    centre: [-0.341, -2.271]
    yaw: 1.5708
    half: [0.159, 0.408, 0.816]
  - category: armchair
    color: white
    centre: [-1.181, 1.365]
    yaw: 4.65
    half: [0.371, 0.395, 0.395]
  - category: table
    color: purple
    centre: [0.746, -0.044]
    yaw: 3.3228
    half: [0.396, 0.595, 0.372]
  target: 2
- id: search-s31000-0112
  kind: search
  seed: 744684412
  instruction: locate the blue tv and stop next to it
  start: [0.362, 0.875, 2.2458]
  obstacles:
  - category: sofa
    color: white
    centre: [1.937, -0.756]
    yaw: 3.1416
    half: [0.493, 1.041, 0.466]
  - category: bookshelf
    color: white
    centre: [1.655, -2.259]
    yaw: 1.5708
    half: [0.171, 0.439, 0.878]
  - category: plant
    color: blue
    centre: [-2.216, -0.434]
    half: [0.214, 0.214, 0.476]
  - category: table
    color: purple
    centre: [-1.36, 1.139]
    yaw: 4.8882
    half: [0.434, 0.652, 0.407]
  - category: armchair
    color: brown
    centre: [1.115, 1.801]
    yaw: 4.6474
    half: [0.438, 0.466, 0.466]
  - category: tv stand
    color: blue
    centre: [-1.37, -2.198]
    yaw: 1.5708
    half: [0.232, 0.722, 0.541]
  target: 5
- id: search-s31000-0113
  kind: search
  seed: 1613393280
  instruction: look for the blue couch
  start: [1.495, 1.47, -0.1904]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.261, -1.979]
    yaw: 1.5708
    half: [0.451, 0.952, 0.426]
  - category: table
    color: brown
    centre: [-0.566, 0.945]
    yaw: 4.618
    half: [0.419, 0.629, 0.393]
  - category: bookshelf
    color: black
    centre: [-2.271, 1.961]
    half: [0.159, 0.408, 0.816]
  - category: lamp
    color: yellow
    centre: [1.406, -1.349]
    yaw: 1.5865
    half: [0.195, 0.195, 0.781]
  - category: tv stand
    color: green
    centre: [-2.196, -0.425]
    half: [0.234, 0.727, 0.545]
  - category: armchair
    color: green
    centre: [-0.687, -0.366]
    yaw: 4.7847
    half: [0.365, 0.388, 0.388]
  target: 0
- id: search-s31000-0114
  kind: search
  seed: 1090382991
  instruction: go to the orange easy chair
  start: [0.399, -0.794, -1.7374]
  obstacles:
  - category: sofa
    color: blue
    centre: [2.002, 1.513]
    yaw: 3.1416
    half: [0.428, 0.903, 0.404]
  - category: plant
    color: red
    centre: [-1.877, 2.188]
    yaw: -1.5708
    half: [0.242, 0.242, 0.538]
  - category: table
    color: orange
    centre: [-1.101, 0.954]
    yaw: 4.8694
    half: [0.416, 0.624, 0.39]
  - category: bookshelf
    color: blue
    centre: [2.27, -1.505]
    yaw: 3.1416
    half: [0.16, 0.41, 0.821]
  - category: tv stand
    color: red
    centre: [2.193, -0.25]
    yaw: 3.1416
    half: [0.237, 0.737, 0.553]
  - category: armchair
    color: orange
    centre: [-2.027, -1.27]
    half: [0.403, 0.428, 0.428]
  target: 5
- id: search-s31000-0115
  kind: search
  seed: 293158097
  instruction: search for the white bookshelf
  start: [0.57, 1.275, -0.1176]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.969, 1.025]
    yaw: 3.1416
    half: [0.461, 0.974, 0.436]
  - category: plant
    color: blue
    centre: [-0.581, 1.176]
    yaw: -0.3698
    half: [0.21, 0.21, 0.466]
  - category: armchair
    color: purple
    centre: [-2.018, 0.653]
    half: [0.412, 0.438, 0.438]
  - category: bookshelf
    color: white
    centre: [2.266, -1.189]
    yaw: 3.1416
    half: [0.164, 0.421, 0.842]
  - category: tv stand
    color: orange
    centre: [-0.96, 2.189]
    yaw: -1.5708
    half: [0.241, 0.75, 0.562]
  - category: table
    color: red
    centre: [-1.304, -0.439]
    yaw: 3.4093
    half: [0.364, 0.546, 0.342]
  target: 3
- id: search-s31000-0116
  kind: search
  seed: 113144133
  instruction: look for the brown table
  start: [1.307, 1.566, -0.9837]
  obstacles:
  - category: sofa
    color: white
    centre: [2.006, -0.236]
    yaw: 3.1416
    half: [0.424, 0.896, 0.401]
  - category: table
    color: brown
    centre: [-0.484, -0.354]
    yaw: 1.5988
    half: [0.397, 0.596, 0.372]
  - category: armchair
    color: yellow
    centre: [-2.039, 0.908]
    half: [0.391, 0.415, 0.415]
  - category: lamp
    color: black
    centre: [-0.476, -2.054]
    yaw: 0.027
    half: [0.219, 0.219, 0.875]
  target: 1
- id: search-s31000-0117
  kind: search
  seed: 575403246
  instruction: search for the white tv
  start: [1.227, -0.502, -2.7502]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.999, -0.251]
    half: [0.431, 0.911, 0.407]
  - category: armchair
    color: grey
    centre: [-0.129, -0.326]
    yaw: 1.9344
    half: [0.422, 0.448, 0.448]
  - category: plant
    color: yellow
    centre: [-1.287, -1.829]
    yaw: 5.0675
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: grey
    centre: [-1.387, 2.254]
    yaw: -1.5708
    half: [0.176, 0.452, 0.905]
  - category: lamp
    color: orange
    centre: [-0.746, 0.831]
    yaw: -0.0627
    half: [0.191, 0.191, 0.765]
  - category: tv stand
    color: white
    centre: [0.178, 2.211]
    yaw: -1.5708
    half: [0.219, 0.682, 0.511]
  target: 5
- id: search-s31000-0118
  kind: search
  seed: 648964424
  instruction: find the orange sofa
  start: [-1.456, 1.781, 1.3377]
  obstacles:
  - category: sofa
    color: orange
    centre: [2.019, -1.072]
    yaw: 3.1416
    half: [0.411, 0.867, 0.388]
  - category: plant
    color: grey
    centre: [-1.169, -2.2]
    yaw: 1.5708
    half: [0.23, 0.23, 0.51]
  - category: armchair
    color: white
    centre: [1.67, 0.888]
    yaw: 4.4331
    half: [0.415, 0.441, 0.441]
  - category: table
    color: black
    centre: [0.006, 1.188]
    yaw: 0.325
    half: [0.412, 0.618, 0.386]
  - category: bookshelf
    color: red
    centre: [1.798, 2.261]
    yaw: -1.5708
    half: [0.169, 0.435, 0.869]
  - category: tv stand
    color: brown
    centre: [0.725, -2.19]
    yaw: 1.5708
    half: [0.24, 0.747, 0.56]
  target: 0
- id: search-s31000-0119
  kind: search
  seed: 1487991474
  instruction: search for the blue bookshelf
  start: [1.824, -0.803, -0.8103]
  obstacles:
  - category: sofa
    color: red
    centre: [0.524, 1.945]
    yaw: -1.5708
    half: [0.485, 1.024, 0.458]
  - category: plant
    color: purple
    centre: [-2.195, -0.738]
    half: [0.235, 0.235, 0.522]
  - category: bookshelf
    color: blue
    centre: [-1.987, 2.264]
    yaw: -1.5708
    half: [0.166, 0.426, 0.852]
  - category: tv stand
    color: purple
    centre: [0.596, -2.226]
    yaw: 1.5708
    half: [0.204, 0.635, 0.476]
  - category: armchair
    color: yellow
    centre: [-2.037, 0.177]
    half: [0.393, 0.417, 0.417]
  target: 2
- id: search-s31000-0120
  kind: search
  seed: 2029041166
  instruction: look for the orange table
  start: [1.549, -0.185, 0.5256]
  obstacles:
  - category: sofa
    color: red
    centre: [1.998, 1.303]
    yaw: 3.1416
    half: [0.432, 0.912, 0.408]
  - category: table
    color: orange
    centre: [-1.339, 0.179]
    yaw: 0.2239
    half: [0.391, 0.587, 0.367]
  - category: armchair
    color: yellow
    centre: [-1.177, -1.994]
    yaw: 1.5708
    half: [0.436, 0.464, 0.464]
  - category: bookshelf
    color: purple
    centre: [2.259, -1.132]
    yaw: 3.1416
    half: [0.171, 0.439, 0.878]
  - category: plant
    color: green
    centre: [0.662, 0.944]
    yaw: 3.2613
    half: [0.225, 0.225, 0.5]
  - category: lamp
    color: black
    centre: [1.763, -1.495]
    yaw: 1.481
    half: [0.192, 0.192, 0.768]
  target: 1
- id: search-s31000-0121
  kind: search
  seed: 278441802
  instruction: there is the yellow houseplant somewhere; find it
  start: [0.686, 1.816, -1.0183]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.986, -1.292]
    half: [0.444, 0.937, 0.419]
  - category: tv stand
    color: red
    centre: [-0.61, 2.203]
    yaw: -1.5708
    half: [0.227, 0.706, 0.529]
  - category: lamp
    color: grey
    centre: [1.906, -1.655]
    yaw: 4.6886
    half: [0.209, 0.209, 0.835]
  - category: plant
    color: yellow
    centre: [-0.799, -0.205]
    yaw: 0.03
    half: [0.211, 0.211, 0.47]
  target: 3
- id: search-s31000-0122
  kind: search
  seed: 33077129
  instruction: search for the grey armchair
  start: [0.743, 1.402, 1.64]
  obstacles:
  - category: sofa
    color: white
    centre: [1.969, 0.875]
    yaw: 3.1416
    half: [0.461, 0.974, 0.436]
  - category: armchair
    color: grey
    centre: [-0.796, -1.404]
    yaw: 4.8666
    half: [0.388, 0.413, 0.413]
  - category: table
    color: purple
    centre: [0.183, 0.012]
    yaw: 1.2759
    half: [0.434, 0.652, 0.407]
  - category: tv stand
    color: black
    centre: [0.189, -2.195]
    yaw: 1.5708
    half: [0.235, 0.73, 0.547]
  - category: bookshelf
    color: white
    centre: [-1.154, -2.254]
    yaw: 1.5708
    half: [0.176, 0.452, 0.904]
  target: 1
- id: search-s31000-0123
  kind: search
  seed: 826941433
  instruction: go to the violet tv
  start: [0.51, 1.142, 2.8953]
  obstacles:
  - category: sofa
    color: black
    centre: [1.993, -0.032]
    yaw: 3.1416
    half: [0.437, 0.922, 0.412]
  - category: bookshelf
    color: white
    centre: [0.551, 2.253]
    yaw: -1.5708
    half: [0.177, 0.456, 0.912]
  - category: tv stand
    color: purple
    centre: [-1.694, -2.212]
    yaw: 1.5708
    half: [0.218, 0.679, 0.509]
  - category: table
    color: grey
    centre: [-0.69, 1.033]
    yaw: 4.826
    half: [0.372, 0.558, 0.349]
  - category: armchair
    color: grey
    centre: [-2.008, 1.69]
    half: [0.422, 0.448, 0.448]
  - category: lamp
    color: black
    centre: [0.711, -0.92]
    yaw: 1.4365
    half: [0.181, 0.181, 0.722]
  target: 2
- id: search-s31000-0124
  kind: search
  seed: 1280116879
  instruction: search for the purple settee
  start: [-0.304, -1.76, -2.3794]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.981, -0.26]
    yaw: 3.1416
    half: [0.449, 0.947, 0.424]
  - category: plant
    color: white
    centre: [-0.007, 0.494]
    yaw: 1.2763
    half: [0.21, 0.21, 0.467]
  - category: armchair
    color: black
    centre: [-2.059, 0.264]
    half: [0.371, 0.394, 0.394]
  - category: table
    color: grey
    centre: [0.815, 1.418]
    yaw: 2.8177
    half: [0.4, 0.6, 0.375]
  target: 0
- id: search-s31000-0125
  kind: search
  seed: 2055115372
  instruction: search for the green easy chair
  start: [1.075, -0.38, -2.9688]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.97, -0.023]
    half: [0.46, 0.971, 0.434]
  - category: armchair
    color: green
    centre: [-0.724, 2.014]
    yaw: -1.5708
    half: [0.416, 0.442, 0.442]
  - category: plant
    color: white
    centre: [1.625, 1.933]
    yaw: 1.4167
    half: [0.218, 0.218, 0.485]
  - category: lamp
    color: orange
    centre: [-2.249, -2.195]
    half: [0.181, 0.181, 0.722]
  - category: tv stand
    color: yellow
    centre: [-1.154, -2.223]
    yaw: 1.5708
    half: [0.207, 0.645, 0.483]
  - category: table
    color: blue
    centre: [-0.502, -0.487]
    yaw: 4.783
    half: [0.422, 0.633, 0.396]
  target: 1
- id: search-s31000-0126
  kind: search
  seed: 1562507196
  instruction: look for the blue floor lamp
  start: [-1.049, 1.887, 0.0479]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-2.005, 0.565]
    half: [0.425, 0.898, 0.402]
  - category: armchair
    color: yellow
    centre: [1.642, 1.998]
    yaw: -1.5708
    half: [0.432, 0.459, 0.459]
  - category: bookshelf
    color: purple
    centre: [-0.516, -2.253]
    yaw: 1.5708
    half: [0.177, 0.456, 0.912]
  - category: tv stand
    color: purple
    centre: [2.192, 0.136]
    yaw: 3.1416
    half: [0.238, 0.74, 0.555]
  - category: table
    color: red
    centre: [-0.162, 0.526]
    yaw: 3.3889
    half: [0.377, 0.565, 0.353]
  - category: lamp
    color: blue
    centre: [-0.696, -1.115]
    yaw: 4.9671
    half: [0.21, 0.21, 0.839]
  target: 5
- id: search-s31000-0127
  kind: search
  seed: 500091460
  instruction: locate the brown armchair and stop next to it
  start: [1.08, -1.53, -1.5417]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.199, 1.999]
    yaw: -1.5708
    half: [0.431, 0.911, 0.407]
  - category: tv stand
    color: yellow
    centre: [-2.193, 0.325]
    half: [0.237, 0.738, 0.554]
  - category: plant
    color: white
    centre: [1.865, -0.813]
    yaw: 5.0319
    half: [0.209, 0.209, 0.465]
  - category: armchair
    color: brown
    centre: [-2.039, -1.137]
    half: [0.391, 0.415, 0.415]
  - category: bookshelf
    color: black
    centre: [2.272, -1.837]
    yaw: 3.1416
    half: [0.158, 0.408, 0.815]
  target: 3
- id: search-s31000-0128
  kind: search
  seed: 872595004
  instruction: search for the brown sofa
  start: [0.279, 1.035, 2.8668]
  obstacles:
  - category: sofa
    color: brown
    centre: [-2.018, -1.239]
    half: [0.412, 0.87, 0.389]
  - category: armchair
    color: purple
    centre: [1.289, -0.898]
    yaw: 3.387
    half: [0.438, 0.465, 0.465]
  - category: bookshelf
    color: brown
    centre: [0.617, -2.247]
    yaw: 1.5708
    half: [0.183, 0.471, 0.943]
  - category: plant
    color: white
    centre: [1.334, 1.826]
    yaw: 5.0649
    half: [0.23, 0.23, 0.512]
  - category: tv stand
    color: blue
    centre: [-2.214, 0.622]
    half: [0.216, 0.672, 0.504]
  - category: lamp
    color: brown
    centre: [-1.035, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.723]
  target: 0
- id: search-s31000-0129
  kind: search
  seed: 1755249972
  instruction: find the white couch
  start: [-1.076, -0.96, 2.7673]
  obstacles:
  - category: sofa
    color: white
    centre: [-0.935, 1.978]
    yaw: -1.5708
    half: [0.452, 0.955, 0.427]
  - category: plant
    color: grey
    centre: [-2.215, -0.508]
    half: [0.215, 0.215, 0.479]
  - category: lamp
    color: red
    centre: [1.254, 2.219]
    yaw: -1.5708
    half: [0.211, 0.211, 0.843]
  - category: table
    color: brown
    centre: [0.072, 0.911]
    yaw: 4.5413
    half: [0.397, 0.596, 0.372]
  - category: tv stand
    color: purple
    centre: [-2.211, 0.91]
    half: [0.219, 0.682, 0.511]
  - category: armchair
    color: black
    centre: [2.066, -1.559]
    yaw: 3.1416
    half: [0.364, 0.387, 0.387]
  target: 0
- id: search-s31000-0130
  kind: search
  seed: 54502211
  instruction: find the red easy chair
  start: [1.006, -0.225, -1.1112]
  obstacles:
  - category: sofa
    color: red
    centre: [0.233, 2.003]
    yaw: -1.5708
    half: [0.427, 0.901, 0.403]
  - category: bookshelf
    color: black
    centre: [-0.786, -2.269]
    yaw: 1.5708
    half: [0.161, 0.415, 0.83]
  - category: tv stand
    color: blue
    centre: [-2.211, -0.924]
    half: [0.219, 0.681, 0.51]
  - category: table
    color: black
    centre: [-1.569, 0.768]
    yaw: 1.6611
    half: [0.426, 0.639, 0.399]
  - category: armchair
    color: red
    centre: [-1.311, -1.292]
    yaw: 2.8077
    half: [0.396, 0.421, 0.421]
  - category: plant
    color: orange
    centre: [-1.754, -2.19]
    yaw: 1.5708
    half: [0.24, 0.24, 0.533]
  target: 4
- id: search-s31000-0131
  kind: search
  seed: 891548627
  instruction: go to the brown floor lamp
  start: [0.219, -0.827, -1.6291]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.935, -0.937]
    half: [0.495, 1.045, 0.467]
  - category: bookshelf
    color: brown
    centre: [0.396, -2.239]
    yaw: 1.5708
    half: [0.191, 0.49, 0.981]
  - category: lamp
    color: brown
    centre: [-1.302, 1.027]
    yaw: 1.6576
    half: [0.206, 0.206, 0.824]
  - category: tv stand
    color: yellow
    centre: [2.202, 1.194]
    yaw: 3.1416
    half: [0.228, 0.708, 0.531]
  target: 2
- id: search-s31000-0132
  kind: search
  seed: 1688838336
  instruction: find the yellow settee and wait next to it
  start: [-0.889, -0.557, -2.9733]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.959, 1.956]
    yaw: -1.5708
    half: [0.474, 1.001, 0.448]
  - category: plant
    color: yellow
    centre: [1.802, 1.419]
    yaw: -0.1849
    half: [0.235, 0.235, 0.522]
  - category: bookshelf
    color: red
    centre: [1.409, 2.272]
    yaw: -1.5708
    half: [0.158, 0.408, 0.815]
  - category: lamp
    color: yellow
    centre: [0.496, 1.026]
    yaw: 4.3167
    half: [0.186, 0.186, 0.743]
  - category: table
    color: purple
    centre: [0.725, -1.346]
    yaw: 1.8899
    half: [0.378, 0.566, 0.354]
  target: 0
- id: search-s31000-0133
  kind: search
  seed: 1476240937
  instruction: search for the yellow tv
  start: [-1.824, 1.319, 2.56]
  obstacles:
  - category: sofa
    color: black
    centre: [0.402, 1.973]
    yaw: -1.5708
    half: [0.457, 0.965, 0.432]
  - category: lamp
    color: orange
    centre: [0.202, 1.167]
    yaw: 4.5524
    half: [0.18, 0.18, 0.722]
  - category: tv stand
    color: yellow
    centre: [2.211, -0.061]
    yaw: 3.1416
    half: [0.219, 0.682, 0.511]
  - category: armchair
    color: green
    centre: [-1.998, -0.987]
    half: [0.432, 0.459, 0.459]
  - category: plant
    color: orange
    centre: [1.507, 1.073]
    yaw: 4.4377
    half: [0.21, 0.21, 0.466]
  - category: table
    color: brown
    centre: [0.408, 0.014]
    yaw: 1.8948
    half: [0.426, 0.638, 0.399]
  target: 2
- id: search-s31000-0134
  kind: search
  seed: 1835653248
  instruction: there is the yellow lamp somewhere; find it
  start: [0.402, -0.183, -1.0695]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.397, -1.942]
    yaw: 1.5708
    half: [0.488, 1.031, 0.461]
  - category: plant
    color: purple
    centre: [2.204, 0.617]
    yaw: 3.1416
    half: [0.226, 0.226, 0.502]
  - category: bookshelf
    color: orange
    centre: [2.269, -1.277]
    yaw: 3.1416
    half: [0.161, 0.414, 0.828]
  - category: lamp
    color: yellow
    centre: [0.556, 2.247]
    yaw: -1.5708
    half: [0.183, 0.183, 0.73]
  - category: table
    color: grey
    centre: [-0.879, 0.591]
    yaw: 3.2449
    half: [0.39, 0.585, 0.366]
  - category: tv stand
    color: black
    centre: [-2.204, -0.118]
    half: [0.226, 0.704, 0.528]
  target: 3
- id: search-s31000-0135
  kind: search
  seed: 1391103762
  instruction: search for the black shelf
  start: [1.815, 0.032, 0.7547]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.482, -1.983]
    yaw: 1.5708
    half: [0.447, 0.944, 0.422]
  - category: lamp
    color: blue
    centre: [2.219, -0.963]
    yaw: 3.1416
    half: [0.211, 0.211, 0.845]
  - category: bookshelf
    color: black
    centre: [-2.252, 1.293]
    half: [0.178, 0.457, 0.915]
  - category: tv stand
    color: grey
    centre: [0.939, 2.192]
    yaw: -1.5708
    half: [0.238, 0.741, 0.556]
  - category: armchair
    color: blue
    centre: [-1.113, 0.535]
    yaw: 2.7516
    half: [0.393, 0.418, 0.418]
  target: 2
- id: search-s31000-0136
  kind: search
  seed: 1205235868
  instruction: look for the blue lamp
  start: [-0.067, -1.422, 2.3868]
  obstacles:
  - category: sofa
    color: orange
    centre: [-2.013, -0.282]
    half: [0.417, 0.88, 0.394]
  - category: bookshelf
    color: orange
    centre: [2.261, -0.506]
    yaw: 3.1416
    half: [0.169, 0.434, 0.869]
  - category: table
    color: purple
    centre: [1.482, 1.615]
    yaw: 1.3371
    half: [0.422, 0.633, 0.395]
  - category: lamp
    color: blue
    centre: [2.219, -2.198]
    yaw: 3.1416
    half: [0.211, 0.211, 0.846]
  - category: tv stand
    color: brown
    centre: [-1.599, 2.2]
    yaw: -1.5708
    half: [0.23, 0.715, 0.536]
  target: 3
- id: search-s31000-0137
  kind: search
  seed: 1469604984
  instruction: search for the orange easy chair
  start: [-1.559, -1.575, -1.649]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.972, 0.208]
    yaw: 3.1416
    half: [0.458, 0.966, 0.432]
  - category: tv stand
    color: yellow
    centre: [0.552, -2.195]
    yaw: 1.5708
    half: [0.235, 0.732, 0.549]
  - category: armchair
    color: orange
    centre: [0.182, 1.83]
    yaw: 1.6671
    half: [0.397, 0.422, 0.422]
  - category: bookshelf
    color: white
    centre: [-2.24, 1.845]
    half: [0.19, 0.488, 0.976]
  - category: plant
    color: grey
    centre: [0.063, -1.208]
    yaw: 0.3681
    half: [0.216, 0.216, 0.479]
  - category: lamp
    color: black
    centre: [-1.582, -0.087]
    yaw: 2.8566
    half: [0.218, 0.218, 0.874]
  target: 2
- id: search-s31000-0138
  kind: search
  seed: 1223508637
  instruction: find the green tv and wait next to it
  start: [-1.32, -1.401, 2.0627]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.126, 1.941]
    yaw: -1.5708
    half: [0.489, 1.031, 0.461]
  - category: tv stand
    color: green
    centre: [1.554, -2.187]
    yaw: 1.5708
    half: [0.243, 0.755, 0.566]
  - category: bookshelf
    color: purple
    centre: [2.252, -1.264]
    yaw: 3.1416
    half: [0.178, 0.457, 0.914]
  - category: lamp
    color: brown
    centre: [-2.106, -2.229]
    yaw: 1.5708
    half: [0.201, 0.201, 0.802]
  - category: table
    color: white
    centre: [-1.096, -0.182]
    yaw: -0.269
    half: [0.416, 0.624, 0.39]
  target: 1
- id: search-s31000-0139
  kind: search
  seed: 1116850856
  instruction: go to the black potted plant
  start: [-1.652, -0.966, 0.0288]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.035, -1.992]
    yaw: 1.5708
    half: [0.438, 0.925, 0.414]
  - category: table
    color: blue
    centre: [0.288, -0.016]
    yaw: 5.1041
    half: [0.437, 0.655, 0.409]
  - category: bookshelf
    color: white
    centre: [-2.266, 1.807]
    half: [0.164, 0.423, 0.846]
  - category: plant
    color: black
    centre: [0.474, 1.639]
    yaw: 1.4178
    half: [0.203, 0.203, 0.452]
  target: 3
- id: search-s31000-0140
  kind: search
  seed: 1952779619
  instruction: look for the red lamp
  start: [1.527, -1.305, -2.3892]
  obstacles:
  - category: sofa
    color: brown
    centre: [-0.692, 2.006]
    yaw: -1.5708
    half: [0.424, 0.895, 0.401]
  - category: tv stand
    color: white
    centre: [-2.208, -0.828]
    half: [0.222, 0.69, 0.517]
  - category: plant
    color: brown
    centre: [1.162, 0.559]
    yaw: 0.2015
    half: [0.224, 0.224, 0.497]
  - category: armchair
    color: black
    centre: [-2.062, 0.642]
    half: [0.368, 0.391, 0.391]
  - category: bookshelf
    color: black
    centre: [2.27, -1.101]
    yaw: 3.1416
    half: [0.16, 0.411, 0.821]
  - category: lamp
    color: red
    centre: [-0.346, -0.129]
    yaw: 3.0964
    half: [0.185, 0.185, 0.742]
  target: 5
- id: search-s31000-0141
  kind: search
  seed: 1437070223
  instruction: find the blue table and wait next to it
  start: [-0.821, 1.367, 0.3599]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.199, -1.981]
    yaw: 1.5708
    half: [0.449, 0.948, 0.424]
  - category: bookshelf
    color: orange
    centre: [2.258, 1.38]
    yaw: 3.1416
    half: [0.172, 0.443, 0.887]
  - category: lamp
    color: orange
    centre: [-2.211, 2.087]
    half: [0.219, 0.219, 0.874]
  - category: table
    color: blue
    centre: [1.651, -0.382]
    yaw: 0.072
    half: [0.391, 0.586, 0.366]
  target: 3
- id: search-s31000-0142
  kind: search
  seed: 97754594
  instruction: find the brown armchair and wait next to it
  start: [-1.784, 1.118, 2.8925]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.015, -1.979]
    yaw: 1.5708
    half: [0.451, 0.952, 0.426]
  - category: armchair
    color: brown
    centre: [0.365, -0.601]
    yaw: -0.2996
    half: [0.399, 0.424, 0.424]
  - category: lamp
    color: brown
    centre: [0.615, 2.247]
    yaw: -1.5708
    half: [0.183, 0.183, 0.733]
  - category: plant
    color: yellow
    centre: [-1.229, -0.608]
    yaw: 2.9878
    half: [0.243, 0.243, 0.541]
  target: 1
- id: search-s31000-0143
  kind: search
  seed: 1648476019
  instruction: locate the black tv stand and stop next to it
  start: [0.786, -0.94, 0.0511]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.94, -1.988]
    yaw: 1.5708
    half: [0.442, 0.933, 0.417]
  - category: armchair
    color: brown
    centre: [-1.395, 0.084]
    yaw: 1.7767
    half: [0.383, 0.407, 0.407]
  - category: plant
    color: yellow
    centre: [2.196, 1.156]
    yaw: 3.1416
    half: [0.234, 0.234, 0.521]
  - category: table
    color: red
    centre: [-0.393, -0.736]
    yaw: 0.3726
    half: [0.362, 0.543, 0.339]
  - category: tv stand
    color: black
    centre: [-1.433, 2.197]
    yaw: -1.5708
    half: [0.233, 0.726, 0.545]
  target: 4
- id: search-s31000-0144
  kind: search
  seed: 49450817
  instruction: locate the black table and stop next to it
  start: [-0.778, 1.128, 2.1357]
  obstacles:
  - category: sofa
    color: green
    centre: [-1.962, 0.284]
    half: [0.468, 0.987, 0.442]
  - category: table
    color: black
    centre: [1.593, -0.408]
    yaw: 3.529
    half: [0.432, 0.647, 0.405]
  - category: plant
    color: purple
    centre: [-0.79, -1.671]
    yaw: 3.1756
    half: [0.211, 0.211, 0.468]
  - category: bookshelf
    color: green
    centre: [0.774, 2.238]
    yaw: -1.5708
    half: [0.192, 0.493, 0.986]
  - category: armchair
    color: purple
    centre: [-0.18, -0.136]
    yaw: 4.5848
    half: [0.391, 0.415, 0.415]
  target: 1
- id: search-s31000-0145
  kind: search
  seed: 1315347544
  instruction: find the green couch and wait next to it
  start: [-0.538, 0.759, 1.2168]
  obstacles:
  - category: sofa
    color: green
    centre: [0.256, -2.005]
    yaw: 1.5708
    half: [0.425, 0.896, 0.401]
  - category: tv stand
    color: green
    centre: [-2.219, 0.668]
    half: [0.211, 0.657, 0.493]
  - category: lamp
    color: black
    centre: [1.301, 2.213]
    yaw: -1.5708
    half: [0.217, 0.217, 0.867]
  - category: plant
    color: white
    centre: [-1.721, 2.196]
    yaw: -1.5708
    half: [0.234, 0.234, 0.519]
  target: 0
- id: search-s31000-0146
  kind: search
  seed: 2084149433
  instruction: there is the blue settee somewhere; find it
  start: [-0.759, 1.675, 1.4384]
  obstacles:
  - category: sofa
    color: blue
    centre: [-2.013, -1.519]
    half: [0.417, 0.88, 0.394]
  - category: lamp
    color: purple
    centre: [2.223, -0.626]
    yaw: 3.1416
    half: [0.207, 0.207, 0.829]
  - category: tv stand
    color: white
    centre: [0.919, 2.223]
    yaw: -1.5708
    half: [0.207, 0.643, 0.482]
  - category: table
    color: brown
    centre: [0.713, 1.437]
    yaw: 1.7649
    half: [0.369, 0.554, 0.346]
  - category: armchair
    color: brown
    centre: [1.31, -0.233]
    yaw: -0.2045
    half: [0.426, 0.452, 0.452]
  - category: bookshelf
    color: yellow
    centre: [2.259, -1.709]
    yaw: 3.1416
    half: [0.171, 0.439, 0.879]
  target: 0
- id: search-s31000-0147
  kind: search
  seed: 1059944236
  instruction: go to the green bookcase
  start: [-0.92, -0.145, 1.9071]
  obstacles:
  - category: sofa
    color: grey
    centre: [-0.83, 1.97]
    yaw: -1.5708
    half: [0.46, 0.971, 0.434]
  - category: bookshelf
    color: green
    centre: [1.073, -2.257]
    yaw: 1.5708
    half: [0.173, 0.445, 0.89]
  - category: plant
    color: red
    centre: [1.685, -0.029]
    yaw: -0.1042
    half: [0.246, 0.246, 0.548]
  - category: lamp
    color: yellow
    centre: [1.404, 0.957]
    yaw: 2.9776
    half: [0.183, 0.183, 0.734]
  target: 1
- id: search-s31000-0148
  kind: search
  seed: 1690285618
  instruction: there is the yellow potted plant somewhere; find it
  start: [1.37, -1.38, -1.7581]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.343, -1.982]
    yaw: 1.5708
    half: [0.448, 0.947, 0.424]
  - category: bookshelf
    color: brown
    centre: [-2.268, 1.019]
    half: [0.162, 0.417, 0.835]
  - category: tv stand
    color: yellow
    centre: [-2.22, -1.233]
    half: [0.21, 0.654, 0.491]
  - category: plant
    color: yellow
    centre: [0.006, 1.089]
    yaw: 2.7522
    half: [0.205, 0.205, 0.456]
  - category: lamp
    color: purple
    centre: [-0.947, 0.719]
    yaw: -0.1868
    half: [0.212, 0.212, 0.85]
  target: 3
- id: search-s31000-0149
  kind: search
  seed: 2023783295
  instruction: go to the red easy chair
  start: [-1.465, -0.321, -1.4379]
  obstacles:
  - category: sofa
    color: brown
    centre: [-1.025, -1.94]
    yaw: 1.5708
    half: [0.49, 1.034, 0.463]
  - category: armchair
    color: red
    centre: [2.05, -0.714]
    yaw: 3.1416
    half: [0.38, 0.404, 0.404]
  - category: bookshelf
    color: purple
    centre: [-2.253, 1.309]
    half: [0.177, 0.454, 0.909]
  - category: plant
    color: blue
    centre: [-1.052, 0.466]
    yaw: 0.1456
    half: [0.221, 0.221, 0.49]
  - category: tv stand
    color: brown
    centre: [-1.056, 2.184]
    yaw: -1.5708
    half: [0.246, 0.764, 0.573]
  target: 1
- id: search-s31000-0150
  kind: search
  seed: 1746928024
  instruction: there is the black bookcase somewhere; find it
  start: [0.956, -0.634, -1.8984]
  obstacles:
  - category: sofa
    color: blue
    centre: [1.261, -1.961]
    yaw: 1.5708
    half: [0.469, 0.99, 0.443]
  - category: tv stand
    color: purple
    centre: [2.184, 1.284]
    yaw: 3.1416
    half: [0.246, 0.765, 0.574]
  - category: bookshelf
    color: black
    centre: [-0.987, 2.268]
    yaw: -1.5708
    half: [0.162, 0.417, 0.835]
  - category: armchair
    color: brown
    centre: [-0.841, -1.253]
    yaw: 3.4427
    half: [0.387, 0.411, 0.411]
  - category: plant
    color: black
    centre: [1.241, 0.16]
    yaw: 0.0229
    half: [0.203, 0.203, 0.45]
  target: 2
- id: search-s31000-0151
  kind: search
  seed: 1231534565
  instruction: locate the orange settee and stop next to it
  start: [-0.11, 0.899, -0.2402]
  obstacles:
  - category: sofa
    color: orange
    centre: [0.781, -1.974]
    yaw: 1.5708
    half: [0.456, 0.962, 0.43]
  - category: plant
    color: black
    centre: [-0.135, 1.699]
    yaw: 1.6472
    half: [0.238, 0.238, 0.528]
  - category: armchair
    color: white
    centre: [-1.54, -2.027]
    yaw: 1.5708
    half: [0.403, 0.428, 0.428]
  - category: tv stand
    color: yellow
    centre: [2.227, 1.39]
    yaw: 3.1416
    half: [0.203, 0.633, 0.475]
  target: 0
- id: search-s31000-0152
  kind: search
  seed: 1610006433
  instruction: there is the purple houseplant somewhere; find it
  start: [-1.414, 1.081, 1.0113]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.205, -1.989]
    yaw: 1.5708
    half: [0.441, 0.932, 0.417]
  - category: plant
    color: purple
    centre: [-1.656, -2.215]
    yaw: 1.5708
    half: [0.215, 0.215, 0.478]
  - category: table
    color: yellow
    centre: [1.283, 0.057]
    yaw: 3.5291
    half: [0.411, 0.616, 0.385]
  - category: tv stand
    color: purple
    centre: [-0.846, 2.209]
    yaw: -1.5708
    half: [0.221, 0.688, 0.516]
  - category: bookshelf
    color: orange
    centre: [0.78, 2.265]
    yaw: -1.5708
    half: [0.165, 0.424, 0.847]
  - category: lamp
    color: yellow
    centre: [1.595, -1.482]
    yaw: 1.257
    half: [0.202, 0.202, 0.808]
  target: 1
- id: search-s31000-0153
  kind: search
  seed: 819709692
  instruction: go to the black couch
  start: [0.178, 1.855, -0.1162]
  obstacles:
  - category: sofa
    color: black
    centre: [0.279, -1.995]
    yaw: 1.5708
    half: [0.435, 0.919, 0.411]
  - category: bookshelf
    color: purple
    centre: [-2.266, 0.862]
    half: [0.164, 0.422, 0.845]
  - category: lamp
    color: blue
    centre: [1.873, -1.78]
    yaw: 1.7069
    half: [0.218, 0.218, 0.873]
  - category: armchair
    color: green
    centre: [-1.084, 1.198]
    yaw: 2.9382
    half: [0.363, 0.386, 0.386]
  - category: plant
    color: brown
    centre: [1.972, 1.224]
    yaw: 1.7525
    half: [0.224, 0.224, 0.498]
  target: 0
- id: search-s31000-0154
  kind: search
  seed: 1722116964
  instruction: look for the purple settee
  start: [1.092, 0.784, -1.3049]
  obstacles:
  - category: sofa
    color: purple
    centre: [-2.001, -1.112]
    half: [0.429, 0.905, 0.405]
  - category: plant
    color: red
    centre: [-1.078, -1.48]
    yaw: 1.8554
    half: [0.215, 0.215, 0.479]
  - category: lamp
    color: red
    centre: [1.324, -0.7]
    yaw: 1.3321
    half: [0.213, 0.213, 0.851]
  - category: table
    color: red
    centre: [-0.808, -0.381]
    yaw: 2.8645
    half: [0.432, 0.648, 0.405]
  - category: tv stand
    color: grey
    centre: [0.186, -2.183]
    yaw: 1.5708
    half: [0.247, 0.767, 0.575]
  - category: armchair
    color: grey
    centre: [2.003, -2.031]
    yaw: 1.5708
    half: [0.399, 0.424, 0.424]
  target: 0
- id: search-s31000-0155
  kind: search
  seed: 835136284
  instruction: locate the yellow lamp and stop next to it
  start: [-1.57, 1.301, 0.3775]
  obstacles:
  - category: sofa
    color: black
    centre: [2.0, 0.788]
    yaw: 3.1416
    half: [0.43, 0.907, 0.406]
  - category: plant
    color: white
    centre: [-2.192, 0.338]
    half: [0.238, 0.238, 0.529]
  - category: bookshelf
    color: orange
    centre: [-1.156, 2.268]
    yaw: -1.5708
    half: [0.162, 0.416, 0.832]
  - category: lamp
    color: yellow
    centre: [0.26, -0.384]
    yaw: 0.3445
    half: [0.211, 0.211, 0.844]
  - category: table
    color: purple
    centre: [0.772, -1.453]
    yaw: 1.5777
    half: [0.365, 0.548, 0.342]
  - category: armchair
    color: brown
    centre: [1.995, -1.761]
    yaw: 3.1416
    half: [0.435, 0.462, 0.462]
  target: 3
- id: search-s31000-0156
  kind: search
  seed: 1018988414
  instruction: look for the black easy chair
  start: [-0.655, -0.251, 1.9345]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.25, -1.984]
    yaw: 1.5708
    half: [0.446, 0.941, 0.421]
  - category: table
    color: blue
    centre: [0.31, -0.366]
    yaw: 3.0431
    half: [0.395, 0.593, 0.371]
  - category: tv stand
    color: orange
    centre: [2.208, -0.258]
    yaw: 3.1416
    half: [0.222, 0.691, 0.518]
  - category: armchair
    color: black
    centre: [1.056, 1.515]
    yaw: 5.0704
    half: [0.385, 0.409, 0.409]
  - category: plant
    color: yellow
    centre: [-2.21, -0.175]
    half: [0.22, 0.22, 0.49]
  target: 3
- id: search-s31000-0157
  kind: search
  seed: 1680408145
  instruction: search for the blue floor lamp
  start: [-1.385, 1.257, -2.7791]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.95, 0.761]
    yaw: 3.1416
    half: [0.48, 1.013, 0.453]
  - category: table
    color: red
    centre: [-0.07, 0.686]
    yaw: 1.9542
    half: [0.395, 0.593, 0.371]
  - category: armchair
    color: white
    centre: [0.853, -1.097]
    yaw: 0.2556
    half: [0.37, 0.393, 0.393]
  - category: lamp
    color: blue
    centre: [0.168, -1.838]
    yaw: 0.3105
    half: [0.186, 0.186, 0.744]
  - category: bookshelf
    color: yellow
    centre: [-1.597, 2.248]
    yaw: -1.5708
    half: [0.182, 0.467, 0.935]
  target: 3
- id: search-s31000-0158
  kind: search
  seed: 1003237212
  instruction: locate the brown floor lamp and stop next to it
  start: [-0.964, -0.573, 1.9274]
  obstacles:
  - category: sofa
    color: blue
    centre: [-0.623, -2.023]
    yaw: 1.5708
    half: [0.407, 0.859, 0.384]
  - category: tv stand
    color: grey
    centre: [0.118, 2.202]
    yaw: -1.5708
    half: [0.228, 0.711, 0.533]
  - category: table
    color: red
    centre: [-1.69, 1.467]
    yaw: 2.911
    half: [0.388, 0.583, 0.364]
  - category: lamp
    color: brown
    centre: [2.242, -1.26]
    yaw: 3.1416
    half: [0.188, 0.188, 0.754]
  - category: armchair
    color: grey
    centre: [2.028, -0.072]
    yaw: 3.1416
    half: [0.402, 0.427, 0.427]
  target: 3
- id: search-s31000-0159
  kind: search
  seed: 1283557422
  instruction: locate the yellow couch and stop next to it
  start: [-1.877, -0.687, -2.1952]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.35, 1.978]
    yaw: -1.5708
    half: [0.452, 0.955, 0.427]
  - category: tv stand
    color: brown
    centre: [-0.011, -2.201]
    yaw: 1.5708
    half: [0.229, 0.713, 0.535]
  - category: lamp
    color: purple
    centre: [-1.793, 1.516]
    yaw: 1.6403
    half: [0.203, 0.203, 0.81]
  - category: armchair
    color: black
    centre: [2.051, -1.21]
    yaw: 3.1416
    half: [0.379, 0.403, 0.403]
  - category: plant
    color: green
    centre: [-1.73, 0.449]
    yaw: 0.2581
    half: [0.24, 0.24, 0.533]
  target: 0
- id: search-s31000-0160
  kind: search
  seed: 1677530695
  instruction: look for the gray sofa
  start: [-1.426, 1.046, 1.3172]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.614, -1.943]
    yaw: 1.5708
    half: [0.487, 1.028, 0.46]
  - category: armchair
    color: grey
    centre: [1.16, 0.528]
    yaw: 3.3692
    half: [0.38, 0.404, 0.404]
  - category: table
    color: blue
    centre: [-0.943, -0.459]
    yaw: 0.0237
    half: [0.428, 0.642, 0.401]
  - category: plant
    color: blue
    centre: [-2.194, 0.729]
    half: [0.236, 0.236, 0.524]
  - category: tv stand
    color: red
    centre: [2.204, -0.556]
    yaw: 3.1416
    half: [0.226, 0.702, 0.526]
  target: 0
- id: search-s31000-0161
  kind: search
  seed: 1703046479
  instruction: locate the yellow armchair and stop next to it
  start: [1.314, -0.917, 0.8471]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.28, 2.003]
    yaw: -1.5708
    half: [0.427, 0.901, 0.403]
  - category: tv stand
    color: yellow
    centre: [-2.225, 0.294]
    half: [0.205, 0.639, 0.479]
  - category: plant
    color: black
    centre: [-1.474, -2.188]
    yaw: 1.5708
    half: [0.242, 0.242, 0.538]
  - category: armchair
    color: yellow
    centre: [-1.07, -0.102]
    yaw: 4.3382
    half: [0.435, 0.462, 0.462]
  - category: bookshelf
    color: white
    centre: [2.271, 1.476]
    yaw: 3.1416
    half: [0.159, 0.409, 0.819]
  target: 3
- id: search-s31000-0162
  kind: search
  seed: 1019069050
  instruction: there is the grey table somewhere; find it
  start: [1.159, 0.53, 1.1556]
  obstacles:
  - category: sofa
    color: grey
    centre: [1.943, -1.34]
    yaw: 3.1416
    half: [0.487, 1.027, 0.46]
  - category: plant
    color: brown
    centre: [1.619, 1.972]
    yaw: -0.0643
    half: [0.239, 0.239, 0.53]
  - category: table
    color: grey
    centre: [-0.971, -0.516]
    yaw: 3.3529
    half: [0.377, 0.566, 0.354]
  - category: tv stand
    color: yellow
    centre: [-0.973, 2.225]
    yaw: -1.5708
    half: [0.205, 0.636, 0.477]
  - category: lamp
    color: grey
    centre: [-2.12, -2.249]
    yaw: 1.5708
    half: [0.181, 0.181, 0.726]
  - category: armchair
    color: red
    centre: [0.741, 2.039]
    yaw: -1.5708
    half: [0.391, 0.415, 0.415]
  target: 2
- id: search-s31000-0163
  kind: search
  seed: 1911191279
  instruction: find the blue table and wait next to it
  start: [0.879, 1.894, -2.4728]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.937, -0.768]
    half: [0.493, 1.04, 0.465]
  - category: bookshelf
    color: blue
    centre: [2.243, -0.976]
    yaw: 3.1416
    half: [0.187, 0.482, 0.963]
  - category: table
    color: blue
    centre: [1.036, -0.862]
    yaw: 3.3095
    half: [0.434, 0.651, 0.407]
  - category: plant
    color: brown
    centre: [-1.079, 1.429]
    yaw: 1.1942
    half: [0.232, 0.232, 0.516]
  - category: lamp
    color: purple
    centre: [2.243, 0.968]
    yaw: 3.1416
    half: [0.187, 0.187, 0.748]
  - category: armchair
    color: green
    centre: [-0.696, -2.044]
    yaw: 1.5708
    half: [0.386, 0.41, 0.41]
  target: 2
- id: search-s31000-0164
  kind: search
  seed: 548164793
  instruction: find the grey armchair
  start: [-1.086, 1.892, -3.0182]
  obstacles:
  - category: sofa
    color: red
    centre: [1.991, -1.223]
    yaw: 3.1416
    half: [0.439, 0.928, 0.415]
  - category: armchair
    color: grey
    centre: [-1.789, -0.69]
    yaw: 4.4592
    half: [0.395, 0.42, 0.42]
  - category: lamp
    color: brown
    centre: [-1.949, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.788]
  - category: bookshelf
    color: orange
    centre: [-2.26, 1.217]
    half: [0.17, 0.437, 0.873]
  - category: plant
    color: blue
    centre: [1.137, -1.56]
    yaw: 3.119
    half: [0.217, 0.217, 0.482]
  target: 1
- id: search-s31000-0165
  kind: search
  seed: 549281249
  instruction: find the brown tv stand
  start: [0.231, 1.878, 2.7456]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-0.596, -1.983]
    yaw: 1.5708
    half: [0.447, 0.944, 0.422]
  - category: bookshelf
    color: blue
    centre: [1.305, 2.272]
    yaw: -1.5708
    half: [0.158, 0.407, 0.815]
  - category: armchair
    color: purple
    centre: [-2.018, -0.977]
    half: [0.412, 0.438, 0.438]
  - category: lamp
    color: grey
    centre: [-1.507, 1.948]
    yaw: 5.0035
    half: [0.206, 0.206, 0.823]
  - category: tv stand
    color: brown
    centre: [2.215, -0.08]
    yaw: 3.1416
    half: [0.215, 0.668, 0.501]
  - category: table
    color: white
    centre: [-0.628, 0.182]
    yaw: 4.6078
    half: [0.379, 0.569, 0.355]
  target: 4
- id: search-s31000-0166
  kind: search
  seed: 1509797217
  instruction: there is the black sofa somewhere; find it
  start: [-0.74, -0.248, 2.9863]
  obstacles:
  - category: sofa
    color: black
    centre: [2.016, 0.822]
    yaw: 3.1416
    half: [0.414, 0.874, 0.391]
  - category: armchair
    color: black
    centre: [-0.352, -1.449]
    yaw: 2.7935
    half: [0.426, 0.452, 0.452]
  - category: plant
    color: red
    centre: [-0.969, 2.192]
    yaw: -1.5708
    half: [0.238, 0.238, 0.529]
  - category: tv stand
    color: grey
    centre: [1.48, -2.212]
    yaw: 1.5708
    half: [0.218, 0.679, 0.509]
  target: 0
- id: search-s31000-0167
  kind: search
  seed: 601506627
  instruction: find the brown easy chair and wait next to it
  start: [-1.841, 1.623, 1.9626]
  obstacles:
  - category: sofa
    color: yellow
    centre: [1.989, 1.48]
    yaw: 3.1416
    half: [0.441, 0.931, 0.417]
  - category: bookshelf
    color: red
    centre: [-0.874, 2.241]
    yaw: -1.5708
    half: [0.189, 0.485, 0.971]
  - category: tv stand
    color: green
    centre: [2.183, -1.271]
    yaw: 3.1416
    half: [0.247, 0.768, 0.576]
  - category: armchair
    color: brown
    centre: [0.113, 0.077]
    yaw: 2.8691
    half: [0.423, 0.45, 0.45]
  - category: table
    color: blue
    centre: [-1.172, -0.657]
    yaw: 4.4287
    half: [0.412, 0.617, 0.386]
  target: 3
- id: search-s31000-0168
  kind: search
  seed: 497315499
  instruction: search for the violet sofa
  start: [0.809, -0.412, 0.8671]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.986, 0.558]
    half: [0.444, 0.937, 0.419]
  - category: tv stand
    color: blue
    centre: [-2.186, -1.606]
    half: [0.244, 0.759, 0.57]
  - category: plant
    color: black
    centre: [-0.518, 0.884]
    yaw: 1.8798
    half: [0.232, 0.232, 0.515]
  - category: bookshelf
    color: orange
    centre: [0.875, -2.248]
    yaw: 1.5708
    half: [0.182, 0.467, 0.935]
  target: 0
- id: search-s31000-0169
  kind: search
  seed: 1565614995
  instruction: search for the yellow sofa
  start: [-0.056, 1.859, -0.6606]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.957, -1.305]
    half: [0.473, 0.999, 0.447]
  - category: tv stand
    color: white
    centre: [-2.211, 1.291]
    half: [0.219, 0.68, 0.51]
  - category: lamp
    color: brown
    centre: [-0.832, 0.261]
    yaw: -0.27
    half: [0.18, 0.18, 0.721]
  - category: armchair
    color: white
    centre: [1.907, -2.017]
    yaw: 1.5708
    half: [0.413, 0.439, 0.439]
  - category: table
    color: blue
    centre: [0.481, 0.356]
    yaw: 0.1565
    half: [0.385, 0.577, 0.361]
  - category: bookshelf
    color: white
    centre: [2.263, -0.523]
    yaw: 3.1416
    half: [0.167, 0.428, 0.857]
  target: 0
- id: search-s31000-0170
  kind: search
  seed: 1502124314
  instruction: look for the yellow tv stand
  start: [-1.518, 1.685, -0.8516]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.671, -1.991]
    yaw: 1.5708
    half: [0.439, 0.927, 0.415]
  - category: armchair
    color: blue
    centre: [0.13, 2.057]
    yaw: -1.5708
    half: [0.373, 0.396, 0.396]
  - category: bookshelf
    color: blue
    centre: [-2.255, 0.549]
    half: [0.175, 0.451, 0.902]
  - category: plant
    color: purple
    centre: [1.29, -1.037]
    yaw: 1.3866
    half: [0.241, 0.241, 0.535]
  - category: tv stand
    color: yellow
    centre: [-2.212, -0.958]
    half: [0.218, 0.678, 0.508]
  - category: lamp
    color: orange
    centre: [2.23, -0.561]
    yaw: 3.1416
    half: [0.2, 0.2, 0.801]
  target: 4
- id: search-s31000-0171
  kind: search
  seed: 1258279910
  instruction: locate the black plant and stop next to it
  start: [0.314, 0.381, -0.0754]
  obstacles:
  - category: sofa
    color: red
    centre: [1.995, -1.32]
    yaw: 3.1416
    half: [0.435, 0.919, 0.411]
  - category: lamp
    color: brown
    centre: [-1.46, -2.233]
    yaw: 1.5708
    half: [0.197, 0.197, 0.789]
  - category: bookshelf
    color: black
    centre: [-0.672, -2.27]
    yaw: 1.5708
    half: [0.16, 0.411, 0.822]
  - category: plant
    color: black
    centre: [-1.567, -1.113]
    yaw: 0.2323
    half: [0.243, 0.243, 0.54]
  - category: table
    color: black
    centre: [-0.3, 1.71]
    yaw: 1.9657
    half: [0.362, 0.543, 0.34]
  target: 3
- id: search-s31000-0172
  kind: search
  seed: 1871256499
  instruction: look for the black settee
  start: [-1.454, 1.59, 0.4802]
  obstacles:
  - category: sofa
    color: black
    centre: [1.088, -1.949]
    yaw: 1.5708
    half: [0.481, 1.015, 0.454]
  - category: bookshelf
    color: white
    centre: [-2.27, -1.836]
    half: [0.16, 0.411, 0.822]
  - category: table
    color: purple
    centre: [-0.732, -0.253]
    yaw: 3.2295
    half: [0.371, 0.557, 0.348]
  - category: lamp
    color: red
    centre: [0.657, 2.229]
    yaw: -1.5708
    half: [0.201, 0.201, 0.804]
  target: 0
- id: search-s31000-0173
  kind: search
  seed: 1007799930
  instruction: go to the violet easy chair
  start: [0.671, 1.678, 1.4593]
  obstacles:
  - category: sofa
    color: black
    centre: [2.016, 0.724]
    yaw: 3.1416
    half: [0.414, 0.875, 0.391]
  - category: armchair
    color: purple
    centre: [2.051, -1.746]
    yaw: 3.1416
    half: [0.379, 0.403, 0.403]
  - category: table
    color: orange
    centre: [-1.144, -0.673]
    yaw: -0.3829
    half: [0.393, 0.59, 0.369]
  - category: plant
    color: brown
    centre: [1.628, -0.791]
    yaw: 4.3211
    half: [0.227, 0.227, 0.505]
  target: 1
- id: search-s31000-0174
  kind: search
  seed: 1518174881
  instruction: search for the blue tv stand
  start: [-0.004, 0.632, -1.6097]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.963, 0.432]
    yaw: 3.1416
    half: [0.467, 0.986, 0.441]
  - category: tv stand
    color: blue
    centre: [-2.224, -0.968]
    half: [0.206, 0.641, 0.481]
  - category: table
    color: blue
    centre: [0.44, -1.273]
    yaw: 0.1564
    half: [0.371, 0.557, 0.348]
  - category: plant
    color: red
    centre: [1.082, 0.425]
    yaw: 2.8109
    half: [0.24, 0.24, 0.534]
  target: 1
- id: search-s31000-0175
  kind: search
  seed: 250400134
  instruction: search for the white bookcase
  start: [0.739, 0.402, -1.7528]
  obstacles:
  - category: sofa
    color: black
    centre: [1.356, 2.015]
    yaw: -1.5708
    half: [0.415, 0.876, 0.392]
  - category: bookshelf
    color: white
    centre: [-1.808, 2.257]
    yaw: -1.5708
    half: [0.173, 0.445, 0.89]
  - category: armchair
    color: yellow
    centre: [-2.009, -0.629]
    half: [0.421, 0.447, 0.447]
  - category: table
    color: grey
    centre: [1.482, -0.867]
    yaw: 4.946
    half: [0.387, 0.58, 0.363]
  - category: plant
    color: white
    centre: [1.685, 0.909]
    yaw: 4.9674
    half: [0.219, 0.219, 0.486]
  target: 1
- id: search-s31000-0176
  kind: search
  seed: 932535430
  instruction: search for the red bookshelf
  start: [-0.094, 0.167, -2.6784]
  obstacles:
  - category: sofa
    color: orange
    centre: [-0.413, -1.979]
    yaw: 1.5708
    half: [0.451, 0.952, 0.426]
  - category: table
    color: purple
    centre: [1.028, -0.356]
    yaw: -0.0373
    half: [0.364, 0.546, 0.341]
  - category: tv stand
    color: white
    centre: [1.437, 2.195]
    yaw: -1.5708
    half: [0.235, 0.732, 0.549]
  - category: bookshelf
    color: red
    centre: [-2.238, 1.859]
    half: [0.192, 0.493, 0.986]
  - category: lamp
    color: grey
    centre: [-0.877, -0.123]
    yaw: 3.3813
    half: [0.191, 0.191, 0.763]
  - category: armchair
    color: blue
    centre: [2.016, 0.145]
    yaw: 3.1416
    half: [0.414, 0.439, 0.439]
  target: 3
- id: search-s31000-0177
  kind: search
  seed: 1030509258
  instruction: search for the orange easy chair
  start: [-1.057, 1.459, 1.7407]
  obstacles:
  - category: sofa
    color: orange
    centre: [1.037, 2.016]
    yaw: -1.5708
    half: [0.414, 0.874, 0.391]
  - category: lamp
    color: grey
    centre: [-2.231, -0.373]
    half: [0.199, 0.199, 0.797]
  - category: armchair
    color: orange
    centre: [0.132, -1.232]
    yaw: 1.4858
    half: [0.396, 0.421, 0.421]
  - category: plant
    color: brown
    centre: [2.227, -2.047]
    yaw: 3.1416
    half: [0.203, 0.203, 0.452]
  - category: tv stand
    color: purple
    centre: [-2.192, -1.689]
    half: [0.238, 0.74, 0.555]
  target: 2
- id: search-s31000-0178
  kind: search
  seed: 6944878
  instruction: find the red sofa and wait next to it
  start: [0.714, 0.825, -3.1363]
  obstacles:
  - category: sofa
    color: red
    centre: [0.807, -1.957]
    yaw: 1.5708
    half: [0.473, 0.999, 0.447]
  - category: lamp
    color: blue
    centre: [2.247, -1.151]
    yaw: 3.1416
    half: [0.183, 0.183, 0.733]
  - category: bookshelf
    color: orange
    centre: [-2.27, 1.658]
    half: [0.16, 0.411, 0.822]
  - category: table
    color: white
    centre: [-0.221, 1.635]
    yaw: 3.0862
    half: [0.364, 0.545, 0.341]
  - category: plant
    color: brown
    centre: [2.22, 0.195]
    yaw: 3.1416
    half: [0.21, 0.21, 0.466]
  - category: tv stand
    color: black
    centre: [-2.19, -0.79]
    half: [0.24, 0.746, 0.56]
  target: 0
- id: search-s31000-0179
  kind: search
  seed: 1901961481
  instruction: there is the orange television somewhere; find it
  start: [-1.876, 0.041, -2.8997]
  obstacles:
  - category: sofa
    color: brown
    centre: [1.954, 0.992]
    yaw: 3.1416
    half: [0.476, 1.006, 0.45]
  - category: tv stand
    color: orange
    centre: [-1.232, -2.199]
    yaw: 1.5708
    half: [0.231, 0.72, 0.54]
  - category: plant
    color: white
    centre: [1.808, -2.21]
    yaw: 1.5708
    half: [0.22, 0.22, 0.49]
  - category: armchair
    color: yellow
    centre: [-0.076, 1.553]
    yaw: -0.2387
    half: [0.393, 0.418, 0.418]
  - category: bookshelf
    color: grey
    centre: [0.916, 2.261]
    yaw: -1.5708
    half: [0.169, 0.435, 0.87]
  target: 1
- id: search-s31000-0180
  kind: search
  seed: 1991200711
  instruction: find the red bookshelf and wait next to it
  start: [-0.033, -0.653, -2.3056]
  obstacles:
  - category: sofa
    color: green
    centre: [1.423, -1.956]
    yaw: 1.5708
    half: [0.474, 1.001, 0.448]
  - category: table
    color: green
    centre: [-1.781, -0.156]
    yaw: -0.1473
    half: [0.369, 0.554, 0.346]
  - category: bookshelf
    color: red
    centre: [2.272, 0.233]
    yaw: 3.1416
    half: [0.158, 0.406, 0.811]
  - category: plant
    color: yellow
    centre: [-2.187, -1.451]
    half: [0.243, 0.243, 0.541]
  target: 2
- id: search-s31000-0181
  kind: search
  seed: 1462462909
  instruction: there is the red houseplant somewhere; find it
  start: [-1.475, -1.721, -0.7192]
  obstacles:
  - category: sofa
    color: grey
    centre: [2.0, -0.205]
    yaw: 3.1416
    half: [0.43, 0.907, 0.406]
  - category: plant
    color: red
    centre: [-0.001, 0.385]
    yaw: 4.6753
    half: [0.223, 0.223, 0.495]
  - category: armchair
    color: blue
    centre: [-2.026, -0.531]
    half: [0.404, 0.429, 0.429]
  - category: bookshelf
    color: red
    centre: [0.03, -2.249]
    yaw: 1.5708
    half: [0.181, 0.464, 0.929]
  target: 1
- id: search-s31000-0182
  kind: search
  seed: 2095447205
  instruction: find the blue armchair and wait next to it
  start: [-0.529, -0.705, 2.6579]
  obstacles:
  - category: sofa
    color: green
    centre: [0.639, -1.968]
    yaw: 1.5708
    half: [0.462, 0.975, 0.436]
  - category: tv stand
    color: black
    centre: [-2.214, -1.69]
    half: [0.216, 0.673, 0.505]
  - category: armchair
    color: blue
    centre: [1.307, 2.031]
    yaw: -1.5708
    half: [0.399, 0.424, 0.424]
  - category: lamp
    color: grey
    centre: [-1.249, 2.237]
    yaw: -1.5708
    half: [0.193, 0.193, 0.77]
  target: 2
- id: search-s31000-0183
  kind: search
  seed: 1002214625
  instruction: find the brown bookcase and wait next to it
  start: [0.862, 1.433, -0.1793]
  obstacles:
  - category: sofa
    color: yellow
    centre: [-1.952, 0.601]
    half: [0.478, 1.01, 0.452]
  - category: bookshelf
    color: brown
    centre: [-2.267, -1.598]
    half: [0.163, 0.419, 0.839]
  - category: table
    color: yellow
    centre: [0.907, -0.037]
    yaw: 4.4232
    half: [0.418, 0.627, 0.392]
  - category: plant
    color: purple
    centre: [0.016, 2.188]
    yaw: -1.5708
    half: [0.242, 0.242, 0.537]
  - category: tv stand
    color: black
    centre: [-1.109, -2.188]
    yaw: 1.5708
    half: [0.242, 0.754, 0.565]
  - category: armchair
    color: grey
    centre: [-0.023, -1.299]
    yaw: 2.8338
    half: [0.385, 0.409, 0.409]
  target: 1
- id: search-s31000-0184
  kind: search
  seed: 1514026895
  instruction: locate the yellow television and stop next to it
  start: [0.806, -1.056, -0.5272]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.094, -1.938]
    yaw: 1.5708
    half: [0.492, 1.039, 0.465]
  - category: tv stand
    color: yellow
    centre: [-2.184, 0.022]
    half: [0.246, 0.766, 0.575]
  - category: lamp
    color: red
    centre: [2.215, 0.727]
    yaw: 3.1416
    half: [0.215, 0.215, 0.86]
  - category: bookshelf
    color: yellow
    centre: [2.25, 1.96]
    yaw: 3.1416
    half: [0.18, 0.463, 0.925]
  target: 1
- id: search-s31000-0185
  kind: search
  seed: 1425554839
  instruction: there is the orange table somewhere; find it
  start: [-1.279, -1.333, 2.4966]
  obstacles:
  - category: sofa
    color: yellow
    centre: [0.461, -2.018]
    yaw: 1.5708
    half: [0.412, 0.871, 0.39]
  - category: lamp
    color: green
    centre: [-0.362, 0.283]
    yaw: 0.3199
    half: [0.197, 0.197, 0.787]
  - category: tv stand
    color: brown
    centre: [2.223, -1.038]
    yaw: 3.1416
    half: [0.207, 0.644, 0.483]
  - category: table
    color: orange
    centre: [-0.813, 1.236]
    yaw: 4.6902
    half: [0.43, 0.645, 0.403]
  - category: armchair
    color: orange
    centre: [-2.041, -0.362]
    half: [0.389, 0.413, 0.413]
  - category: bookshelf
    color: grey
    centre: [2.252, 0.339]
    yaw: 3.1416
    half: [0.178, 0.457, 0.913]
  target: 3
- id: search-s31000-0186
  kind: search
  seed: 1204365158
  instruction: look for the black floor lamp
  start: [0.911, 0.705, 1.9721]
  obstacles:
  - category: sofa
    color: black
    centre: [-0.832, 1.958]
    yaw: -1.5708
    half: [0.472, 0.997, 0.446]
  - category: lamp
    color: black
    centre: [-1.247, 0.405]
    yaw: 1.4926
    half: [0.194, 0.194, 0.775]
  - category: bookshelf
    color: blue
    centre: [2.255, 0.082]
    yaw: 3.1416
    half: [0.175, 0.451, 0.901]
  - category: plant
    color: brown
    centre: [1.45, 2.194]
    yaw: -1.5708
    half: [0.236, 0.236, 0.524]
  - category: table
    color: yellow
    centre: [-0.835, -1.642]
    yaw: 5.0606
    half: [0.384, 0.577, 0.36]
  target: 1
- id: search-s31000-0187
  kind: search
  seed: 782349933
  instruction: look for the brown table
  start: [0.666, -0.971, -2.3848]
  obstacles:
  - category: sofa
    color: black
    centre: [-1.281, 2.016]
    yaw: -1.5708
    half: [0.414, 0.875, 0.391]
  - category: table
    color: brown
    centre: [-1.544, 0.406]
    yaw: 3.3443
    half: [0.413, 0.62, 0.387]
  - category: bookshelf
    color: red
    centre: [-0.234, -2.267]
    yaw: 1.5708
    half: [0.163, 0.419, 0.838]
  - category: armchair
    color: grey
    centre: [-0.868, -0.884]
    yaw: 5.1002
    half: [0.432, 0.459, 0.459]
  - category: lamp
    color: grey
    centre: [0.859, 2.24]
    yaw: -1.5708
    half: [0.19, 0.19, 0.76]
  - category: plant
    color: green
    centre: [1.68, -2.186]
    yaw: 1.5708
    half: [0.244, 0.244, 0.542]
  target: 1
- id: search-s31000-0188
  kind: search
  seed: 981923084
  instruction: find the grey bookcase
  start: [1.897, 0.434, 1.6925]
  obstacles:
  - category: sofa
    color: black
    centre: [1.067, 1.955]
    yaw: -1.5708
    half: [0.475, 1.003, 0.449]
  - category: bookshelf
    color: grey
    centre: [-1.58, -2.262]
    yaw: 1.5708
    half: [0.168, 0.433, 0.866]
  - category: plant
    color: purple
    centre: [-0.537, 2.203]
    yaw: -1.5708
    half: [0.227, 0.227, 0.505]
  - category: lamp
    color: red
    centre: [0.98, -0.831]
    yaw: 4.4258
    half: [0.184, 0.184, 0.737]
  target: 1
- id: search-s31000-0189
  kind: search
  seed: 379204170
  instruction: find the gray bookcase and wait next to it
  start: [-0.361, 0.015, -0.4761]
  obstacles:
  - category: sofa
    color: purple
    centre: [-1.941, 0.292]
    half: [0.489, 1.032, 0.462]
  - category: tv stand
    color: brown
    centre: [2.207, 0.73]
    yaw: 3.1416
    half: [0.223, 0.694, 0.52]
  - category: table
    color: red
    centre: [0.31, -1.479]
    yaw: 3.3166
    half: [0.379, 0.568, 0.355]
  - category: bookshelf
    color: grey
    centre: [-0.813, -2.262]
    yaw: 1.5708
    half: [0.168, 0.432, 0.864]
  - category: armchair
    color: red
    centre: [1.092, 1.99]
    yaw: -1.5708
    half: [0.44, 0.467, 0.467]
  - category: plant
    color: blue
    centre: [-1.591, -2.222]
    yaw: 1.5708
    half: [0.208, 0.208, 0.462]
  target: 3
- id: search-s31000-0190
  kind: search
  seed: 808373309
  instruction: find the brown tv stand and wait next to it
  start: [-0.753, -1.638, -2.8736]
  obstacles:
  - category: sofa
    color: grey
    centre: [0.496, 1.997]
    yaw: -1.5708
    half: [0.433, 0.914, 0.409]
  - category: tv stand
    color: brown
    centre: [2.198, -0.576]
    yaw: 3.1416
    half: [0.232, 0.721, 0.541]
  - category: table
    color: orange
    centre: [0.586, 1.041]
    yaw: 1.6468
    half: [0.376, 0.564, 0.353]
  - category: bookshelf
    color: red
    centre: [-1.314, 2.247]
    yaw: -1.5708
    half: [0.183, 0.472, 0.943]
  - category: plant
    color: orange
    centre: [1.266, -0.82]
    yaw: 4.773
    half: [0.231, 0.231, 0.513]
  target: 1
- id: search-s31000-0191
  kind: search
  seed: 928085830
  instruction: find the brown houseplant and wait next to it
  start: [-1.862, 0.119, 2.9078]
  obstacles:
  - category: sofa
    color: green
    centre: [2.013, -0.088]
    yaw: 3.1416
    half: [0.417, 0.88, 0.394]
  - category: bookshelf
    color: white
    centre: [-1.533, 2.266]
    yaw: -1.5708
    half: [0.164, 0.422, 0.844]
  - category: lamp
    color: orange
    centre: [1.072, 2.222]
    yaw: -1.5708
    half: [0.208, 0.208, 0.83]
  - category: plant
    color: brown
    centre: [-1.877, -2.216]
    yaw: 1.5708
    half: [0.214, 0.214, 0.476]
  - category: armchair
    color: brown
    centre: [-0.638, -0.352]
    yaw: 3.0806
    half: [0.361, 0.384, 0.384]
  target: 3
- id: search-s31000-0192
  kind: search
  seed: 837156576
  instruction: find the red settee
  start: [0.906, -0.893, 1.0002]
  obstacles:
  - category: sofa
    color: red
    centre: [-1.982, 0.408]
    half: [0.448, 0.946, 0.423]
  - category: bookshelf
    color: red
    centre: [-0.659, 2.263]
    yaw: -1.5708
    half: [0.167, 0.431, 0.861]
  - category: plant
    color: purple
    centre: [-0.563, -0.306]
    yaw: 1.8263
    half: [0.243, 0.243, 0.539]
  - category: table
    color: orange
    centre: [-1.42, -1.24]
    yaw: 4.4672
    half: [0.411, 0.617, 0.385]
  - category: tv stand
    color: green
    centre: [2.205, 1.598]
    yaw: 3.1416
    half: [0.225, 0.699, 0.524]
  - category: lamp
    color: red
    centre: [-1.041, 0.595]
    yaw: 4.3358
    half: [0.216, 0.216, 0.865]
  target: 0
- id: search-s31000-0193
  kind: search
  seed: 1374589854
  instruction: there is the black easy chair somewhere; find it
  start: [1.339, -0.244, -1.7714]
  obstacles:
  - category: sofa
    color: red
    centre: [2.023, 1.247]
    yaw: 3.1416
    half: [0.407, 0.86, 0.385]
  - category: lamp
    color: green
    centre: [0.19, 2.22]
    yaw: -1.5708
    half: [0.21, 0.21, 0.841]
  - category: table
    color: purple
    centre: [-0.192, -0.23]
    yaw: 2.7523
    half: [0.436, 0.654, 0.409]
  - category: bookshelf
    color: grey
    centre: [1.812, -2.248]
    yaw: 1.5708
    half: [0.182, 0.469, 0.938]
  - category: armchair
    color: black
    centre: [-2.039, -0.666]
    half: [0.391, 0.416, 0.416]
  target: 4
- id: search-s31000-0194
  kind: search
  seed: 1531573771
  instruction: locate the grey easy chair and stop next to it
  start: [-0.266, 1.737, 1.7314]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.026, -1.979]
    yaw: 1.5708
    half: [0.451, 0.953, 0.426]
  - category: plant
    color: green
    centre: [1.488, 0.747]
    yaw: 3.4339
    half: [0.222, 0.222, 0.494]
  - category: bookshelf
    color: yellow
    centre: [0.653, 2.269]
    yaw: -1.5708
    half: [0.161, 0.413, 0.826]
  - category: lamp
    color: grey
    centre: [2.246, 1.837]
    yaw: 3.1416
    half: [0.184, 0.184, 0.736]
  - category: tv stand
    color: purple
    centre: [-2.222, 1.127]
    half: [0.208, 0.648, 0.486]
  - category: armchair
    color: grey
    centre: [1.998, -0.873]
    yaw: 3.1416
    half: [0.432, 0.459, 0.459]
  target: 5
- id: search-s31000-0195
  kind: search
  seed: 285593028
  instruction: find the grey bookshelf
  start: [0.564, 0.328, 3.0617]
  obstacles:
  - category: sofa
    color: white
    centre: [2.006, -0.733]
    yaw: 3.1416
    half: [0.424, 0.895, 0.4]
  - category: bookshelf
    color: grey
    centre: [1.813, 2.252]
    yaw: -1.5708
    half: [0.178, 0.458, 0.915]
  - category: lamp
    color: blue
    centre: [-0.191, 2.232]
    yaw: -1.5708
    half: [0.198, 0.198, 0.793]
  - category: armchair
    color: brown
    centre: [-1.468, 0.129]
    yaw: 4.6766
    half: [0.373, 0.396, 0.396]
  - category: table
    color: purple
    centre: [0.222, -1.076]
    yaw: 0.0963
    half: [0.382, 0.574, 0.358]
  - category: plant
    color: grey
    centre: [0.264, 1.209]
    yaw: 2.8849
    half: [0.238, 0.238, 0.529]
  target: 1
- id: search-s31000-0196
  kind: search
  seed: 1377739516
  instruction: search for the white bookshelf
  start: [-0.986, 0.183, -1.6538]
  obstacles:
  - category: sofa
    color: red
    centre: [-2.014, 0.914]
    half: [0.416, 0.879, 0.393]
  - category: plant
    color: black
    centre: [-0.17, 1.51]
    yaw: 4.5221
    half: [0.241, 0.241, 0.535]
  - category: bookshelf
    color: white
    centre: [2.269, 1.99]
    yaw: 3.1416
    half: [0.161, 0.413, 0.827]
  - category: lamp
    color: purple
    centre: [0.408, -1.904]
    yaw: 3.5197
    half: [0.19, 0.19, 0.761]
  target: 2
- id: search-s31000-0197
  kind: search
  seed: 2133508666
  instruction: find the purple couch and wait next to it
  start: [-0.576, 0.255, 3.0624]
  obstacles:
  - category: sofa
    color: purple
    centre: [1.938, -0.644]
    yaw: 3.1416
    half: [0.492, 1.04, 0.465]
  - category: tv stand
    color: purple
    centre: [-1.46, -2.202]
    yaw: 1.5708
    half: [0.228, 0.708, 0.531]
  - category: table
    color: grey
    centre: [-0.759, -1.227]
    yaw: 5.0043
    half: [0.406, 0.609, 0.38]
  - category: plant
    color: black
    centre: [-0.097, 2.211]
    yaw: -1.5708
    half: [0.219, 0.219, 0.487]
  - category: armchair
    color: red
    centre: [-1.018, 2.059]
    yaw: -1.5708
    half: [0.371, 0.394, 0.394]
  target: 0
- id: search-s31000-0198
  kind: search
  seed: 587901714
  instruction: go to the yellow lamp
  start: [-1.307, -1.144, -3.055]
  obstacles:
  - category: sofa
    color: red
    centre: [-0.584, 2.004]
    yaw: -1.5708
    half: [0.426, 0.9, 0.403]
  - category: lamp
    color: yellow
    centre: [0.795, -0.132]
    yaw: 1.3241
    half: [0.19, 0.19, 0.761]
  - category: tv stand
    color: brown
    centre: [-2.211, -1.153]
    half: [0.219, 0.682, 0.511]
  - category: plant
    color: brown
    centre: [2.198, -0.544]
    yaw: 3.1416
    half: [0.232, 0.232, 0.515]
  target: 1
- id: search-s31000-0199
  kind: search
  seed: 1839049216
  instruction: find the black television and wait next to it
  start: [1.028, -1.693, 0.6827]
  obstacles:
  - category: sofa
    color: purple
    centre: [-0.857, 1.977]
    yaw: -1.5708
    half: [0.453, 0.956, 0.428]
  - category: armchair
    color: black
    centre: [1.263, 1.505]
    yaw: 3.5041
    half: [0.412, 0.437, 0.437]
  - category: lamp
    color: purple
    centre: [-2.213, 0.922]
    half: [0.217, 0.217, 0.869]
  - category: tv stand
    color: black
    centre: [-2.191, -1.447]
    half: [0.239, 0.745, 0.559]
  - category: plant
    color: yellow
    centre: [-2.225, 1.465]
    half: [0.205, 0.205, 0.456]
  - category: bookshelf
    color: yellow
    centre: [0.647, 2.266]
    yaw: -1.5708
    half: [0.164, 0.421, 0.842]
  target: 3
