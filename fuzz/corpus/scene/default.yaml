# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.8, 0.8]
object: [4.8, 4.8]
obstacles:
  - {center: [2.8, 2.9], size: [1.4, 0.8], height: 0.75, yaw_deg: 30.0}
  - {center: [1.8, 5.8], size: [1.8, 0.4], height: 0.9, yaw_deg: 0.0}
  - {center: [4.4, 1.6], size: [1.6, 0.8], height: 0.45, yaw_deg: 0.0}
  - {center: [0.3, 3.2], size: [0.6, 0.5], height: 0.8, yaw_deg: 0.0}
  - {center: [3.7, 4.9], size: [0.5, 0.5], height: 0.4, yaw_deg: 0.0}
