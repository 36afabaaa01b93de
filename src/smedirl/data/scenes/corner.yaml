# An L-shaped blind corner: a 1.2 m leg east from the west room turns north into a 1.2 m leg to the
# north room. Two agents cannot pass in a leg; the walls hide one from the other until the corner.
# Drawn by scripts/draw_scenes.py from its free-space rectangles; edit those, not this file.
format: smedirl-scene
version: 1
name: corner
resolution: 0.1
bounds: [-6.0, 3.0, -3.0, 6.0]
floor_color: [0.86, 0.83, 0.76]
robot_radius: 0.3
human_radius: 0.3
passages:
- name: corner
  center: [0.0, 0.0]
  width: 1.697
  wall_direction: [0.7071, -0.7071]
lookouts:
- name: west_mouth
  center: [-3.0, 0.0]
- name: north_mouth
  center: [0.0, 3.0]
regions:
- name: west
  polygon:
  - [-5.6, -1.8]
  - [-4.2, -1.8]
  - [-4.2, 1.8]
  - [-5.6, 1.8]
- name: north
  polygon:
  - [-2.3, 4.2]
  - [2.3, 4.2]
  - [2.3, 5.6]
  - [-2.3, 5.6]
obstacles:
- name: wall1
  kind: wall
  color: &id001 [0.3, 0.3, 0.32]
  polygon:
  - [-6.0, -3.0]
  - [3.0, -3.0]
  - [3.0, -2.0]
  - [-6.0, -2.0]
- name: wall2
  kind: wall
  color: *id001
  polygon:
  - [-6.0, -2.0]
  - [-5.8, -2.0]
  - [-5.8, 2.0]
  - [-6.0, 2.0]
- name: wall3
  kind: wall
  color: *id001
  polygon:
  - [-3.0, -2.0]
  - [3.0, -2.0]
  - [3.0, -0.6]
  - [-3.0, -0.6]
- name: wall4
  kind: wall
  color: *id001
  polygon:
  - [0.6, -0.6]
  - [3.0, -0.6]
  - [3.0, 3.0]
  - [0.6, 3.0]
- name: wall5
  kind: wall
  color: *id001
  polygon:
  - [-3.0, 0.6]
  - [-0.6, 0.6]
  - [-0.6, 2.0]
  - [-3.0, 2.0]
- name: wall6
  kind: wall
  color: *id001
  polygon:
  - [-6.0, 2.0]
  - [-0.6, 2.0]
  - [-0.6, 3.0]
  - [-6.0, 3.0]
- name: wall7
  kind: wall
  color: *id001
  polygon:
  - [-6.0, 3.0]
  - [-2.5, 3.0]
  - [-2.5, 5.8]
  - [-6.0, 5.8]
- name: wall8
  kind: wall
  color: *id001
  polygon:
  - [2.5, 3.0]
  - [3.0, 3.0]
  - [3.0, 5.8]
  - [2.5, 5.8]
- name: wall9
  kind: wall
  color: *id001
  polygon:
  - [-6.0, 5.8]
  - [3.0, 5.8]
  - [3.0, 6.0]
  - [-6.0, 6.0]
