# aif scene random --family corridor --seed 36 --min-gap 0.8 --min-separation 3
# floor covered 0.0542; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.7, height: 3.476, wall_thickness: 0.1, wall_height: 0.5}
home: [0.635, 1.571]
object: [7.814, 1.657]
obstacles:
  - {center: [0.242, 0.954], size: [0.564, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.791, 0.954], size: [0.746, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.948, 0.954], size: [1.72, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [6.193, 0.954], size: [0.962, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [8.124, 0.954], size: [1.232, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.504, 2.256], size: [1.088, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.559, 2.256], size: [1.302, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [4.72, 2.256], size: [1.024, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [6.584, 2.256], size: [0.9, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [8.35, 2.256], size: [0.78, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.888, 0.482], size: [0.1, 1.044], height: 0.5, yaw_deg: 0.0}
  - {center: [3.6559999999999997, 0.482], size: [0.1, 1.044], height: 0.5, yaw_deg: 0.0}
  - {center: [6.044, 0.482], size: [0.1, 1.044], height: 0.5, yaw_deg: 0.0}
  - {center: [2.34, 2.861], size: [0.1, 1.31], height: 0.5, yaw_deg: 0.0}
  - {center: [4.646, 2.861], size: [0.1, 1.31], height: 0.5, yaw_deg: 0.0}
  - {center: [6.704, 2.861], size: [0.1, 1.31], height: 0.5, yaw_deg: 0.0}
