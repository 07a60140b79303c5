# aif scene random --family house --seed 36 --min-gap 0.8 --min-separation 3
# floor covered 0.0769; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.06, height: 10.52, wall_thickness: 0.1, wall_height: 0.5}
home: [8.644, 7.499]
object: [1.96, 4.988]
obstacles:
  - {center: [3.471, 0.959], size: [0.08, 1.998], height: 0.5, yaw_deg: 0.0}
  - {center: [3.471, 4.164], size: [0.08, 2.532], height: 0.5, yaw_deg: 0.0}
  - {center: [3.471, 8.407], size: [0.08, 4.306], height: 0.5, yaw_deg: 0.0}
  - {center: [6.702, 2.107], size: [0.08, 4.294], height: 0.5, yaw_deg: 0.0}
  - {center: [6.702, 6.734], size: [0.08, 3.144], height: 0.5, yaw_deg: 0.0}
  - {center: [6.702, 9.872], size: [0.08, 1.376], height: 0.5, yaw_deg: 0.0}
  - {center: [0.949, 3.685], size: [1.978, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [3.961, 3.685], size: [2.082, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [6.731, 3.685], size: [1.466, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [9.199, 3.685], size: [1.802, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [1.017, 6.915], size: [2.114, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [3.62, 6.915], size: [1.304, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [6.87, 6.915], size: [3.508, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [9.801, 6.915], size: [0.598, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [1.593, 1.714], size: [1.168, 0.58], height: 0.73, yaw_deg: 88.2}
  - {center: [4.898, 2.272], size: [0.742, 0.584], height: 0.84, yaw_deg: 130.8}
  - {center: [4.997, 0.226], size: [1.19, 0.452], height: 0.82, yaw_deg: 0.0}
  - {center: [9.533, 2.547], size: [1.054, 0.552], height: 0.48, yaw_deg: 0.0}
  - {center: [0.633, 5.065], size: [1.266, 0.524], height: 0.72, yaw_deg: 0.0}
  - {center: [4.991, 5.564], size: [0.762, 0.526], height: 0.54, yaw_deg: 116.1}
  - {center: [0.418, 8.939], size: [0.836, 0.464], height: 0.69, yaw_deg: 0.0}
  - {center: [5.184, 8.402], size: [0.652, 1.182], height: 0.61, yaw_deg: 67.5}
  - {center: [8.658, 10.053], size: [0.454, 0.934], height: 0.77, yaw_deg: 0.0}
  - {center: [9.405, 8.364], size: [1.31, 0.548], height: 0.68, yaw_deg: 0.0}
