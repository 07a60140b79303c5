# aif scene random --family house --seed 50 --min-gap 0.8 --min-separation 3
# floor covered 0.0749; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 12.0, height: 9.58, wall_thickness: 0.1, wall_height: 0.5}
home: [8.44, 8.81]
object: [0.718, 2.849]
obstacles:
  - {center: [3.146, 0.315], size: [0.094, 0.71], height: 0.5, yaw_deg: 0.0}
  - {center: [3.146, 3.09], size: [0.094, 3.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.146, 6.971], size: [0.094, 2.714], height: 0.5, yaw_deg: 0.0}
  - {center: [3.146, 9.386], size: [0.094, 0.468], height: 0.5, yaw_deg: 0.0}
  - {center: [6.039, 2.335], size: [0.094, 4.75], height: 0.5, yaw_deg: 0.0}
  - {center: [6.039, 6.253], size: [0.094, 1.43], height: 0.5, yaw_deg: 0.0}
  - {center: [6.039, 8.786], size: [0.094, 1.668], height: 0.5, yaw_deg: 0.0}
  - {center: [9.189, 0.699], size: [0.094, 1.478], height: 0.5, yaw_deg: 0.0}
  - {center: [9.189, 3.714], size: [0.094, 2.756], height: 0.5, yaw_deg: 0.0}
  - {center: [9.189, 6.297], size: [0.094, 0.858], height: 0.5, yaw_deg: 0.0}
  - {center: [9.189, 8.665], size: [0.094, 1.91], height: 0.5, yaw_deg: 0.0}
  - {center: [2.251, 3.428], size: [4.582, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [5.956, 3.428], size: [1.296, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.664, 3.428], size: [2.376, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [11.353, 3.428], size: [1.374, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.386, 6.331], size: [0.852, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [3.054, 6.331], size: [2.912, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.77, 6.331], size: [6.54, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [1.74, 1.25], size: [1.018, 0.536], height: 0.72, yaw_deg: 17.0}
  - {center: [4.577, 1.73], size: [1.064, 0.392], height: 0.44, yaw_deg: 122.0}
  - {center: [10.658, 1.477], size: [0.672, 1.142], height: 0.66, yaw_deg: 24.2}
  - {center: [4.636, 5.215], size: [0.992, 0.484], height: 0.74, yaw_deg: 0.9}
  - {center: [7.914, 4.81], size: [0.762, 0.456], height: 0.76, yaw_deg: 111.0}
  - {center: [10.644, 4.974], size: [0.448, 0.856], height: 0.8, yaw_deg: 94.7}
  - {center: [0.555, 7.877], size: [1.11, 0.586], height: 0.67, yaw_deg: 0.0}
  - {center: [4.807, 9.225], size: [0.76, 0.71], height: 0.66, yaw_deg: 0.0}
  - {center: [10.597, 7.876], size: [0.914, 0.598], height: 0.85, yaw_deg: 120.6}
