room: {width: 6.0, height: 6.0}
home: [0.8, 0.8]
object: [4.8, 4.8]
obstacles:
  - {center: [2.0, 2.5], size: [1.2, 0.4], height: 0.6, yaw_deg: 45}
