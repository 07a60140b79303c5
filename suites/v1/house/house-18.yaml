# aif scene random --family house --seed 18 --min-gap 0.8 --min-separation 3
# floor covered 0.0776; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.04, height: 10.76, wall_thickness: 0.1, wall_height: 0.5}
home: [6.234, 4.355]
object: [10.138, 0.672]
obstacles:
  - {center: [3.604, 0.525], size: [0.1, 1.13], height: 0.5, yaw_deg: 0.0}
  - {center: [3.604, 3.613], size: [0.1, 3.378], height: 0.5, yaw_deg: 0.0}
  - {center: [3.604, 7.288], size: [0.1, 2.264], height: 0.5, yaw_deg: 0.0}
  - {center: [3.604, 9.991], size: [0.1, 1.618], height: 0.5, yaw_deg: 0.0}
  - {center: [7.515, 0.808], size: [0.1, 1.696], height: 0.5, yaw_deg: 0.0}
  - {center: [7.515, 3.54], size: [0.1, 1.876], height: 0.5, yaw_deg: 0.0}
  - {center: [7.515, 7.277], size: [0.1, 3.97], height: 0.5, yaw_deg: 0.0}
  - {center: [7.515, 10.519], size: [0.1, 0.562], height: 0.5, yaw_deg: 0.0}
  - {center: [2.444, 3.761], size: [4.968, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [8.441, 3.761], size: [5.278, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.899, 6.956], size: [1.878, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.891, 6.956], size: [2.526, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [7.484, 6.956], size: [2.692, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [10.358, 6.956], size: [1.444, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.998, 0.321], size: [0.626, 0.642], height: 0.73, yaw_deg: 0.0}
  - {center: [10.739, 2.013], size: [0.602, 1.22], height: 0.84, yaw_deg: 0.0}
  - {center: [2.089, 5.619], size: [1.304, 0.446], height: 0.63, yaw_deg: 19.5}
  - {center: [0.284, 5.169], size: [0.568, 0.702], height: 0.78, yaw_deg: 0.0}
  - {center: [5.789, 5.406], size: [0.636, 1.018], height: 0.42, yaw_deg: 143.5}
  - {center: [2.082, 10.169], size: [0.652, 1.182], height: 0.41, yaw_deg: 0.0}
  - {center: [5.387, 10.172], size: [0.562, 1.176], height: 0.44, yaw_deg: 0.0}
  - {center: [10.724, 8.636], size: [0.632, 1.38], height: 0.82, yaw_deg: 0.0}
  - {center: [8.885, 8.285], size: [0.848, 0.822], height: 0.52, yaw_deg: 4.1}
