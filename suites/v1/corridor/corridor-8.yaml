# aif scene random --family corridor --seed 8 --min-gap 0.8 --min-separation 3
# floor covered 0.0441; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.18, height: 3.848, wall_thickness: 0.1, wall_height: 0.5}
home: [0.966, 1.978]
object: [7.42, 1.887]
obstacles:
  - {center: [0.243, 1.33], size: [0.566, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [1.942, 1.33], size: [1.212, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.107, 1.33], size: [1.386, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [6.245, 1.33], size: [0.906, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [7.865, 1.33], size: [0.71, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.236, 2.632], size: [0.552, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [1.696, 2.632], size: [0.604, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.373, 2.632], size: [0.894, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [5.418, 2.632], size: [1.556, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [7.653, 2.632], size: [1.134, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [2.106, 0.666], size: [0.084, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [4.077999999999999, 0.666], size: [0.084, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [6.369999999999999, 0.666], size: [0.084, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [1.732, 3.239], size: [0.084, 1.298], height: 0.5, yaw_deg: 0.0}
  - {center: [3.464, 3.239], size: [0.084, 1.298], height: 0.5, yaw_deg: 0.0}
  - {center: [5.3919999999999995, 3.239], size: [0.084, 1.298], height: 0.5, yaw_deg: 0.0}
