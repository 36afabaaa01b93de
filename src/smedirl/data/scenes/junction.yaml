# A T-intersection: a 1.4 m corridor from the west room to the east room, with a 1.4 m stem south
# from its middle to the south room. Episodes start and end at least 1.2 m inside a room.
# Drawn by scripts/draw_scenes.py from its free-space rectangles; edit those, not this file.
format: smedirl-scene
version: 1
name: junction
resolution: 0.1
bounds: [-7.0, 7.0, -6.5, 3.0]
floor_color: [0.86, 0.83, 0.76]
robot_radius: 0.3
human_radius: 0.3
passages:
- name: junction
  center: [0.0, 0.0]
  width: 1.4
  wall_direction: [0.0, 1.0]
lookouts:
- name: west_mouth
  center: [-4.0, 0.0]
- name: east_mouth
  center: [4.0, 0.0]
- name: south_mouth
  center: [0.0, -3.5]
regions:
- name: west
  polygon:
  - [-6.6, -2.1]
  - [-5.2, -2.1]
  - [-5.2, 2.1]
  - [-6.6, 2.1]
- name: east
  polygon:
  - [5.2, -2.1]
  - [6.6, -2.1]
  - [6.6, 2.1]
  - [5.2, 2.1]
- name: south
  polygon:
  - [-2.0, -6.1]
  - [2.0, -6.1]
  - [2.0, -4.7]
  - [-2.0, -4.7]
obstacles:
- name: wall1
  kind: wall
  color: &id001 [0.3, 0.3, 0.32]
  polygon:
  - [-7.0, -6.5]
  - [7.0, -6.5]
  - [7.0, -6.3]
  - [-7.0, -6.3]
- name: wall2
  kind: wall
  color: *id001
  polygon:
  - [-7.0, -6.3]
  - [-2.2, -6.3]
  - [-2.2, -3.5]
  - [-7.0, -3.5]
- name: wall3
  kind: wall
  color: *id001
  polygon:
  - [2.2, -6.3]
  - [7.0, -6.3]
  - [7.0, -3.5]
  - [2.2, -3.5]
- name: wall4
  kind: wall
  color: *id001
  polygon:
  - [-7.0, -3.5]
  - [-0.7, -3.5]
  - [-0.7, -2.3]
  - [-7.0, -2.3]
- name: wall5
  kind: wall
  color: *id001
  polygon:
  - [0.7, -3.5]
  - [7.0, -3.5]
  - [7.0, -2.3]
  - [0.7, -2.3]
- name: wall6
  kind: wall
  color: *id001
  polygon:
  - [-7.0, -2.3]
  - [-6.8, -2.3]
  - [-6.8, 2.3]
  - [-7.0, 2.3]
- name: wall7
  kind: wall
  color: *id001
  polygon:
  - [-4.0, -2.3]
  - [-0.7, -2.3]
  - [-0.7, -0.7]
  - [-4.0, -0.7]
- name: wall8
  kind: wall
  color: *id001
  polygon:
  - [0.7, -2.3]
  - [4.0, -2.3]
  - [4.0, -0.7]
  - [0.7, -0.7]
- name: wall9
  kind: wall
  color: *id001
  polygon:
  - [6.8, -2.3]
  - [7.0, -2.3]
  - [7.0, 2.3]
  - [6.8, 2.3]
- name: wall10
  kind: wall
  color: *id001
  polygon:
  - [-4.0, 0.7]
  - [4.0, 0.7]
  - [4.0, 2.3]
  - [-4.0, 2.3]
- name: wall11
  kind: wall
  color: *id001
  polygon:
  - [-7.0, 2.3]
  - [7.0, 2.3]
  - [7.0, 3.0]
  - [-7.0, 3.0]
