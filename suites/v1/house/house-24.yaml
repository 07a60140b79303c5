# aif scene random --family house --seed 24 --min-gap 0.8 --min-separation 3
# floor covered 0.0654; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.56, height: 9.4, wall_thickness: 0.1, wall_height: 0.5}
home: [4.572, 8.376]
object: [5.666, 0.776]
obstacles:
  - {center: [3.492, 2.364], size: [0.088, 4.808], height: 0.5, yaw_deg: 0.0}
  - {center: [3.492, 6.709], size: [0.088, 2.214], height: 0.5, yaw_deg: 0.0}
  - {center: [3.492, 9.124], size: [0.088, 0.632], height: 0.5, yaw_deg: 0.0}
  - {center: [6.458, 0.186], size: [0.088, 0.452], height: 0.5, yaw_deg: 0.0}
  - {center: [6.458, 2.898], size: [0.088, 3.104], height: 0.5, yaw_deg: 0.0}
  - {center: [6.458, 6.137], size: [0.088, 1.73], height: 0.5, yaw_deg: 0.0}
  - {center: [6.458, 8.672], size: [0.088, 1.536], height: 0.5, yaw_deg: 0.0}
  - {center: [0.181, 3.229], size: [0.442, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.824, 3.229], size: [3.3, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.136, 3.229], size: [1.76, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.789, 3.229], size: [1.622, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.019, 6.569], size: [4.118, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.534, 6.569], size: [3.032, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.292, 6.569], size: [0.616, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [4.696, 0.301], size: [0.522, 0.602], height: 0.58, yaw_deg: 0.0}
  - {center: [8.458, 0.463], size: [0.598, 0.926], height: 0.5, yaw_deg: 0.0}
  - {center: [1.644, 4.763], size: [1.136, 0.486], height: 0.81, yaw_deg: 126.9}
  - {center: [4.954, 5.251], size: [0.484, 0.602], height: 0.58, yaw_deg: 78.2}
  - {center: [9.367, 4.949], size: [0.386, 1.142], height: 0.75, yaw_deg: 0.0}
  - {center: [7.918, 4.569], size: [0.578, 0.536], height: 0.83, yaw_deg: 38.9}
  - {center: [2.139, 8.784], size: [0.574, 1.232], height: 0.45, yaw_deg: 0.0}
