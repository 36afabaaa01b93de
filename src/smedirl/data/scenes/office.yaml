# An office floor, 20 m x 15 m: a 1.5 m corridor, four rooms south of it and three north, each
# with a 1.0 m door. The map is a plain ROS map_server map (office_map.yaml + .pgm); this file
# adds its doors (passages) and the rooms' far halves (regions). Drawn by scripts/draw_office.py.
format: smedirl-scene
version: 1
name: office
resolution: 0.1
robot_radius: 0.3
human_radius: 0.3
ros_map: office_map.yaml
passages:
- name: south1_door
  center: [2.55, 6.4]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: south2_door
  center: [7.5, 6.4]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: south3_door
  center: [12.5, 6.4]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: south4_door
  center: [17.45, 6.4]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: north1_door
  center: [3.55, 8.1]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: north2_door
  center: [10.0, 8.1]
  width: 1.0
  wall_direction: [1.0, 0.0]
- name: north3_door
  center: [16.45, 8.1]
  width: 1.0
  wall_direction: [1.0, 0.0]
regions:
- name: south1
  polygon:
  - [0.7, 0.7]
  - [4.4, 0.7]
  - [4.4, 3.25]
  - [0.7, 3.25]
- name: south2
  polygon:
  - [5.6, 0.7]
  - [9.4, 0.7]
  - [9.4, 3.25]
  - [5.6, 3.25]
- name: south3
  polygon:
  - [10.6, 0.7]
  - [14.4, 0.7]
  - [14.4, 3.25]
  - [10.6, 3.25]
- name: south4
  polygon:
  - [15.6, 0.7]
  - [19.3, 0.7]
  - [19.3, 3.25]
  - [15.6, 3.25]
- name: north1
  polygon:
  - [0.7, 11.5]
  - [6.4, 11.5]
  - [6.4, 14.3]
  - [0.7, 14.3]
- name: north2
  polygon:
  - [7.6, 11.5]
  - [12.4, 11.5]
  - [12.4, 14.3]
  - [7.6, 14.3]
- name: north3
  polygon:
  - [13.6, 11.5]
  - [19.3, 11.5]
  - [19.3, 14.3]
  - [13.6, 14.3]
