# aif scene random --family corridor --seed 25 --min-gap 0.8 --min-separation 3
# floor covered 0.0492; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.326, height: 8.02, wall_thickness: 0.1, wall_height: 0.5}
home: [1.738, 0.597]
object: [1.716, 7.399]
obstacles:
  - {center: [1.163, 0.163], size: [0.094, 0.406], height: 0.5, yaw_deg: 0.0}
  - {center: [1.163, 1.843], size: [0.094, 1.206], height: 0.5, yaw_deg: 0.0}
  - {center: [1.163, 4.032], size: [0.094, 1.204], height: 0.5, yaw_deg: 0.0}
  - {center: [1.163, 6.127], size: [0.094, 1.19], height: 0.5, yaw_deg: 0.0}
  - {center: [1.163, 7.819], size: [0.094, 0.482], height: 0.5, yaw_deg: 0.0}
  - {center: [2.305, 0.142], size: [0.094, 0.364], height: 0.5, yaw_deg: 0.0}
  - {center: [2.305, 1.865], size: [0.094, 1.322], height: 0.5, yaw_deg: 0.0}
  - {center: [2.305, 4.106], size: [0.094, 1.196], height: 0.5, yaw_deg: 0.0}
  - {center: [2.305, 6.023], size: [0.094, 0.802], height: 0.5, yaw_deg: 0.0}
  - {center: [2.305, 7.672], size: [0.094, 0.776], height: 0.5, yaw_deg: 0.0}
  - {center: [0.585, 1.704], size: [1.25, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.585, 3.966], size: [1.25, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.585, 5.86], size: [1.25, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.812, 1.872], size: [1.108, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.812, 4.244], size: [1.108, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.812, 6.024], size: [1.108, 0.094], height: 0.5, yaw_deg: 0.0}
