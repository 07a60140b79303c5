room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.8, 0.8]
object: [3.0, 3.0]
obstacles:
  - {center: [3.0, 3.175], size: [0.4, 0.05], height: 0.5, yaw_deg: 0.0}
  - {center: [3.0, 2.825], size: [0.4, 0.05], height: 0.5, yaw_deg: 0.0}
  - {center: [3.175, 3.0], size: [0.05, 0.4], height: 0.5, yaw_deg: 0.0}
  - {center: [2.825, 3.0], size: [0.05, 0.4], height: 0.5, yaw_deg: 0.0}
