# aif scene random --family house --seed 3 --min-gap 0.8 --min-separation 3
# floor covered 0.0662; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.32, height: 10.28, wall_thickness: 0.1, wall_height: 0.5}
home: [7.901, 5.661]
object: [1.79, 8.827]
obstacles:
  - {center: [3.427, 0.573], size: [0.082, 1.226], height: 0.5, yaw_deg: 0.0}
  - {center: [3.427, 2.906], size: [0.082, 1.612], height: 0.5, yaw_deg: 0.0}
  - {center: [3.427, 6.611], size: [0.082, 3.994], height: 0.5, yaw_deg: 0.0}
  - {center: [3.427, 9.928], size: [0.082, 0.784], height: 0.5, yaw_deg: 0.0}
  - {center: [6.7, 0.624], size: [0.082, 1.328], height: 0.5, yaw_deg: 0.0}
  - {center: [6.7, 3.821], size: [0.082, 3.158], height: 0.5, yaw_deg: 0.0}
  - {center: [6.7, 8.283], size: [0.082, 4.074], height: 0.5, yaw_deg: 0.0}
  - {center: [2.07, 3.136], size: [4.22, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.815, 3.136], size: [3.658, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.978, 3.136], size: [0.764, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.391, 6.864], size: [0.862, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.161, 6.864], size: [2.746, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.7, 6.864], size: [2.8, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.625, 6.864], size: [1.47, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.642, 1.829], size: [1.334, 0.574], height: 0.67, yaw_deg: 10.3}
  - {center: [4.788, 0.262], size: [1.022, 0.524], height: 0.48, yaw_deg: 0.0}
  - {center: [9.861, 1.457], size: [0.918, 0.486], height: 0.76, yaw_deg: 0.0}
  - {center: [0.259, 5.148], size: [0.518, 0.742], height: 0.51, yaw_deg: 0.0}
  - {center: [4.72, 4.829], size: [1.358, 0.608], height: 0.54, yaw_deg: 71.2}
  - {center: [0.453, 8.315], size: [0.906, 0.628], height: 0.71, yaw_deg: 0.0}
  - {center: [1.386, 9.963], size: [1.026, 0.634], height: 0.41, yaw_deg: 0.0}
  - {center: [5.376, 8.502], size: [0.856, 0.354], height: 0.79, yaw_deg: 34.5}
