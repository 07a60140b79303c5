# aif scene random --family corridor --seed 13 --min-gap 0.8 --min-separation 3
# floor covered 0.0461; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.58, height: 3.43, wall_thickness: 0.1, wall_height: 0.5}
home: [8.034, 1.761]
object: [0.751, 1.738]
obstacles:
  - {center: [0.116, 1.181], size: [0.312, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.953, 1.181], size: [1.582, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [4.268, 1.181], size: [1.176, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.275, 1.181], size: [1.09, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [8.197, 1.181], size: [0.846, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.162, 2.311], size: [0.404, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.901, 2.311], size: [1.198, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.78, 2.311], size: [0.764, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.235, 2.311], size: [2.15, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [8.403, 2.311], size: [0.434, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.86, 0.591], size: [0.082, 1.262], height: 0.5, yaw_deg: 0.0}
  - {center: [4.258, 0.591], size: [0.082, 1.262], height: 0.5, yaw_deg: 0.0}
  - {center: [6.05, 0.591], size: [0.082, 1.262], height: 0.5, yaw_deg: 0.0}
  - {center: [1.702, 2.87], size: [0.082, 1.2], height: 0.5, yaw_deg: 0.0}
  - {center: [3.69, 2.87], size: [0.082, 1.2], height: 0.5, yaw_deg: 0.0}
  - {center: [5.946, 2.87], size: [0.082, 1.2], height: 0.5, yaw_deg: 0.0}
