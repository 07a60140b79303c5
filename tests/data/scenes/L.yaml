room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.8, 0.8]
object: [3.1, 3.1]
obstacles:
  - {center: [3.0, 2.5], size: [2.0, 1.0], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 3.5], size: [1.0, 1.0], height: 0.5, yaw_deg: 0.0}
