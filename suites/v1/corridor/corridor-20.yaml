# aif scene random --family corridor --seed 20 --min-gap 0.8 --min-separation 3
# floor covered 0.0607; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.82, height: 3.706, wall_thickness: 0.1, wall_height: 0.5}
home: [0.658, 2.126]
object: [8.875, 1.941]
obstacles:
  - {center: [0.199, 1.228], size: [0.478, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [1.801, 1.228], size: [1.074, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.639, 1.228], size: [0.67, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [5.31, 1.228], size: [0.912, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [7.076, 1.228], size: [0.9, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.165, 1.228], size: [1.39, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.226, 2.696], size: [0.532, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.302, 2.696], size: [1.932, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [4.543, 2.696], size: [0.898, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.413, 2.696], size: [1.026, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [8.099, 2.696], size: [0.73, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.653, 2.696], size: [0.414, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.074, 0.623], size: [0.116, 1.326], height: 0.5, yaw_deg: 0.0}
  - {center: [3.6799999999999997, 0.623], size: [0.116, 1.326], height: 0.5, yaw_deg: 0.0}
  - {center: [5.314, 0.623], size: [0.116, 1.326], height: 0.5, yaw_deg: 0.0}
  - {center: [7.168, 0.623], size: [0.116, 1.326], height: 0.5, yaw_deg: 0.0}
  - {center: [2.398, 3.192], size: [0.116, 1.108], height: 0.5, yaw_deg: 0.0}
  - {center: [4.384, 3.192], size: [0.116, 1.108], height: 0.5, yaw_deg: 0.0}
  - {center: [6.3580000000000005, 3.192], size: [0.116, 1.108], height: 0.5, yaw_deg: 0.0}
  - {center: [8.032, 3.192], size: [0.116, 1.108], height: 0.5, yaw_deg: 0.0}
