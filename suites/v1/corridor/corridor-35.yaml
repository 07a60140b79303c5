# aif scene random --family corridor --seed 35 --min-gap 0.8 --min-separation 3
# floor covered 0.0618; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.876, height: 8.14, wall_thickness: 0.1, wall_height: 0.5}
home: [1.883, 0.632]
object: [1.969, 7.61]
obstacles:
  - {center: [1.32, 0.237], size: [0.116, 0.554], height: 0.5, yaw_deg: 0.0}
  - {center: [1.32, 1.9], size: [0.116, 0.868], height: 0.5, yaw_deg: 0.0}
  - {center: [1.32, 4.065], size: [0.116, 1.586], height: 0.5, yaw_deg: 0.0}
  - {center: [1.32, 6.354], size: [0.116, 1.18], height: 0.5, yaw_deg: 0.0}
  - {center: [1.32, 8.015], size: [0.116, 0.33], height: 0.5, yaw_deg: 0.0}
  - {center: [2.558, 0.141], size: [0.116, 0.362], height: 0.5, yaw_deg: 0.0}
  - {center: [2.558, 1.776], size: [0.116, 1.152], height: 0.5, yaw_deg: 0.0}
  - {center: [2.558, 3.924], size: [0.116, 1.144], height: 0.5, yaw_deg: 0.0}
  - {center: [2.558, 6.034], size: [0.116, 1.284], height: 0.5, yaw_deg: 0.0}
  - {center: [2.558, 7.868], size: [0.116, 0.624], height: 0.5, yaw_deg: 0.0}
  - {center: [0.669, 2.046], size: [1.418, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.669, 4.374], size: [1.418, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.669, 6.518], size: [1.418, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.208, 1.93], size: [1.416, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.208, 3.896], size: [1.416, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.208, 5.92], size: [1.416, 0.116], height: 0.5, yaw_deg: 0.0}
