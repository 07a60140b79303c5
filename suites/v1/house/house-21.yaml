# aif scene random --family house --seed 21 --min-gap 0.8 --min-separation 3
# floor covered 0.0666; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.9, height: 11.38, wall_thickness: 0.1, wall_height: 0.5}
home: [8.156, 0.87]
object: [1.469, 1.111]
obstacles:
  - {center: [3.732, 0.968], size: [0.106, 2.016], height: 0.5, yaw_deg: 0.0}
  - {center: [3.732, 3.996], size: [0.106, 2.144], height: 0.5, yaw_deg: 0.0}
  - {center: [3.732, 7.537], size: [0.106, 3.182], height: 0.5, yaw_deg: 0.0}
  - {center: [3.732, 10.768], size: [0.106, 1.304], height: 0.5, yaw_deg: 0.0}
  - {center: [7.375, 4.04], size: [0.106, 8.16], height: 0.5, yaw_deg: 0.0}
  - {center: [7.375, 10.157], size: [0.106, 2.526], height: 0.5, yaw_deg: 0.0}
  - {center: [0.199, 3.796], size: [0.478, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [3.5, 3.796], size: [4.548, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [7.299, 3.796], size: [1.442, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [9.894, 3.796], size: [2.092, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [1.163, 7.732], size: [2.406, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [4.321, 7.732], size: [2.054, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [7.074, 7.732], size: [1.464, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [9.79, 7.732], size: [2.3, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.326, 1.815], size: [0.652, 1.206], height: 0.71, yaw_deg: 0.0}
  - {center: [2.026, 2.12], size: [0.658, 0.768], height: 0.84, yaw_deg: 54.9}
  - {center: [5.0, 1.54], size: [0.408, 1.082], height: 0.85, yaw_deg: 162.3}
  - {center: [8.972, 1.476], size: [0.978, 0.456], height: 0.54, yaw_deg: 109.3}
  - {center: [5.813, 5.905], size: [1.062, 0.56], height: 0.76, yaw_deg: 128.1}
  - {center: [9.549, 5.403], size: [0.948, 0.408], height: 0.69, yaw_deg: 14.2}
  - {center: [1.671, 9.706], size: [0.722, 1.092], height: 0.84, yaw_deg: 76.3}
  - {center: [8.84, 9.696], size: [0.744, 0.492], height: 0.59, yaw_deg: 85.6}
  - {center: [10.436, 9.222], size: [0.928, 0.442], height: 0.78, yaw_deg: 0.0}
