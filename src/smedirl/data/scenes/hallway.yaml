# A 1.4 m corridor, 8 m long, between two rooms: two agents of radius 0.3 m pass only if both keep
# to their side. A 1.2 m x 0.8 m niche on its north side, 0.6 m east of its middle, leaves room to step aside.
# Episodes start and end at least 1.2 m inside a room.
# Drawn by scripts/draw_scenes.py from its free-space rectangles; edit those, not this file.
format: smedirl-scene
version: 1
name: hallway
resolution: 0.1
bounds: [-7.0, 7.0, -3.0, 3.0]
floor_color: [0.86, 0.83, 0.76]
robot_radius: 0.3
human_radius: 0.3
passages:
- name: waist
  center: [0.0, 0.0]
  width: 1.4
  wall_direction: [0.0, 1.0]
lookouts:
- name: west_mouth
  center: [-4.0, 0.0]
- name: east_mouth
  center: [4.0, 0.0]
regions:
- name: west
  polygon:
  - [-6.6, -2.6]
  - [-5.2, -2.6]
  - [-5.2, 2.6]
  - [-6.6, 2.6]
- name: east
  polygon:
  - [5.2, -2.6]
  - [6.6, -2.6]
  - [6.6, 2.6]
  - [5.2, 2.6]
obstacles:
- name: wall1
  kind: wall
  color: &id001 [0.3, 0.3, 0.32]
  polygon:
  - [-7.0, -3.0]
  - [7.0, -3.0]
  - [7.0, -2.8]
  - [-7.0, -2.8]
- name: wall2
  kind: wall
  color: *id001
  polygon:
  - [-7.0, -2.8]
  - [-6.8, -2.8]
  - [-6.8, 2.8]
  - [-7.0, 2.8]
- name: wall3
  kind: wall
  color: *id001
  polygon:
  - [-4.0, -2.8]
  - [4.0, -2.8]
  - [4.0, -0.7]
  - [-4.0, -0.7]
- name: wall4
  kind: wall
  color: *id001
  polygon:
  - [6.8, -2.8]
  - [7.0, -2.8]
  - [7.0, 2.8]
  - [6.8, 2.8]
- name: wall5
  kind: wall
  color: *id001
  polygon:
  - [-4.0, 0.7]
  - [0.6, 0.7]
  - [0.6, 1.5]
  - [-4.0, 1.5]
- name: wall6
  kind: wall
  color: *id001
  polygon:
  - [1.8, 0.7]
  - [4.0, 0.7]
  - [4.0, 1.5]
  - [1.8, 1.5]
- name: wall7
  kind: wall
  color: *id001
  polygon:
  - [-4.0, 1.5]
  - [4.0, 1.5]
  - [4.0, 2.8]
  - [-4.0, 2.8]
- name: wall8
  kind: wall
  color: *id001
  polygon:
  - [-7.0, 2.8]
  - [7.0, 2.8]
  - [7.0, 3.0]
  - [-7.0, 3.0]
