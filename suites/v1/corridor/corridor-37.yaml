# aif scene random --family corridor --seed 37 --min-gap 0.8 --min-separation 3
# floor covered 0.0482; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.2, height: 3.408, wall_thickness: 0.1, wall_height: 0.5}
home: [8.538, 1.881]
object: [0.72, 1.816]
obstacles:
  - {center: [0.243, 1.124], size: [0.566, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.811, 1.124], size: [0.882, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.519, 1.124], size: [0.842, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [5.204, 1.124], size: [0.828, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [7.191, 1.124], size: [1.238, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.968, 1.124], size: [0.544, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.336, 2.458], size: [0.752, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.318, 2.458], size: [1.24, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [4.263, 2.458], size: [0.678, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.706, 2.458], size: [2.24, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.938, 2.458], size: [0.604, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.678, 0.564], size: [0.088, 1.208], height: 0.5, yaw_deg: 0.0}
  - {center: [3.516, 0.564], size: [0.088, 1.208], height: 0.5, yaw_deg: 0.0}
  - {center: [5.1240000000000006, 0.564], size: [0.088, 1.208], height: 0.5, yaw_deg: 0.0}
  - {center: [7.0840000000000005, 0.564], size: [0.088, 1.208], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 2.931], size: [0.088, 1.034], height: 0.5, yaw_deg: 0.0}
  - {center: [4.21, 2.931], size: [0.088, 1.034], height: 0.5, yaw_deg: 0.0}
  - {center: [6.298, 2.931], size: [0.088, 1.034], height: 0.5, yaw_deg: 0.0}
