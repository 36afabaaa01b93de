# The default scene: two rooms joined by a 1.0 m door in a wall along the y axis.
# Two agents of radius 0.3 m cannot pass each other inside the door (0.6 + 0.6 > 1.0).
# Furniture near the door makes geometry matter: north of the door in the west room a
# bookshelf leaves no room to step aside, while the wall south of the door leaves a clear
# 1.3 m alcove; in the east room a cabinet flanks the door to the south.
format: smedirl-scene
version: 1
name: doorway
resolution: 0.1
bounds: [-5.0, 5.0, -4.0, 4.0]
floor_color: [0.86, 0.83, 0.76]
robot_radius: 0.3
human_radius: 0.3
door: {center: [0.0, 0.0], width: 1.0, wall_direction: [0.0, 1.0]}
obstacles:
  - {name: outer_west,  kind: wall, color: [0.30, 0.30, 0.32], polygon: [[-5.0, -4.0], [-4.8, -4.0], [-4.8, 4.0], [-5.0, 4.0]]}
  - {name: outer_east,  kind: wall, color: [0.30, 0.30, 0.32], polygon: [[4.8, -4.0], [5.0, -4.0], [5.0, 4.0], [4.8, 4.0]]}
  - {name: outer_south, kind: wall, color: [0.30, 0.30, 0.32], polygon: [[-4.8, -4.0], [4.8, -4.0], [4.8, -3.8], [-4.8, -3.8]]}
  - {name: outer_north, kind: wall, color: [0.30, 0.30, 0.32], polygon: [[-4.8, 3.8], [4.8, 3.8], [4.8, 4.0], [-4.8, 4.0]]}
  - {name: wall_north,  kind: wall, color: [0.30, 0.30, 0.32], polygon: [[-0.2, 0.5], [0.2, 0.5], [0.2, 3.8], [-0.2, 3.8]]}
  - {name: wall_south,  kind: wall, color: [0.30, 0.30, 0.32], polygon: [[-0.2, -3.8], [0.2, -3.8], [0.2, -0.5], [-0.2, -0.5]]}
  - {name: bookshelf,   kind: furniture, color: [0.55, 0.35, 0.18], polygon: [[-0.6, 0.9], [-0.1, 0.9], [-0.1, 2.2], [-0.6, 2.2]]}
  - {name: table,       kind: furniture, color: [0.72, 0.52, 0.30], polygon: [[-2.4, -1.9], [-1.4, -1.9], [-1.4, -1.1], [-2.4, -1.1]]}
  - {name: plant_box,   kind: furniture, color: [0.25, 0.55, 0.25], polygon: [[-0.6, -2.6], [-0.1, -2.6], [-0.1, -1.8], [-0.6, -1.8]]}
  - {name: sofa,        kind: furniture, color: [0.25, 0.40, 0.62], polygon: [[1.2, 1.3], [2.8, 1.3], [2.8, 2.1], [1.2, 2.1]]}
  - {name: cabinet,     kind: furniture, color: [0.50, 0.50, 0.56], polygon: [[0.1, -1.6], [0.7, -1.6], [0.7, -0.9], [0.1, -0.9]]}
  - {name: armchair,    kind: furniture, color: [0.62, 0.25, 0.25], polygon: [[2.2, -2.2], [2.9, -2.2], [2.9, -1.5], [2.2, -1.5]]}
