# aif scene random --family house --seed 19 --min-gap 0.8 --min-separation 3
# floor covered 0.0638; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.88, height: 9.54, wall_thickness: 0.1, wall_height: 0.5}
home: [1.311, 8.228]
object: [10.914, 4.248]
obstacles:
  - {center: [3.594, 2.167], size: [0.12, 4.414], height: 0.5, yaw_deg: 0.0}
  - {center: [3.594, 6.673], size: [0.12, 3.002], height: 0.5, yaw_deg: 0.0}
  - {center: [3.594, 9.261], size: [0.12, 0.638], height: 0.5, yaw_deg: 0.0}
  - {center: [8.038, 0.833], size: [0.12, 1.746], height: 0.5, yaw_deg: 0.0}
  - {center: [8.038, 3.5], size: [0.12, 2.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.038, 7.466], size: [0.12, 4.228], height: 0.5, yaw_deg: 0.0}
  - {center: [0.568, 3.417], size: [1.216, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [3.902, 3.417], size: [3.628, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [8.449, 3.417], size: [3.814, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [11.604, 3.417], size: [0.632, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [0.371, 6.484], size: [0.822, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [3.541, 6.484], size: [3.786, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [7.482, 6.484], size: [2.564, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [10.727, 6.484], size: [2.386, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [0.476, 1.049], size: [0.952, 0.404], height: 0.81, yaw_deg: 0.0}
  - {center: [2.296, 0.809], size: [0.55, 1.618], height: 0.72, yaw_deg: 0.0}
  - {center: [6.257, 2.027], size: [0.714, 0.538], height: 0.57, yaw_deg: 10.0}
  - {center: [1.723, 5.007], size: [0.672, 1.068], height: 0.69, yaw_deg: 49.5}
  - {center: [6.497, 9.258], size: [1.284, 0.564], height: 0.53, yaw_deg: 0.0}
