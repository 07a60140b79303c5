# aif scene random --family house --seed 14 --min-gap 0.8 --min-separation 3
# floor covered 0.0939; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.94, height: 11.44, wall_thickness: 0.1, wall_height: 0.5}
home: [9.404, 9.57]
object: [5.096, 0.615]
obstacles:
  - {center: [3.184, 0.722], size: [0.116, 1.524], height: 0.5, yaw_deg: 0.0}
  - {center: [3.184, 3.24], size: [0.116, 1.596], height: 0.5, yaw_deg: 0.0}
  - {center: [3.184, 5.362], size: [0.116, 1.004], height: 0.5, yaw_deg: 0.0}
  - {center: [3.184, 8.493], size: [0.116, 3.282], height: 0.5, yaw_deg: 0.0}
  - {center: [3.184, 11.184], size: [0.116, 0.592], height: 0.5, yaw_deg: 0.0}
  - {center: [6.44, 1.956], size: [0.116, 3.992], height: 0.5, yaw_deg: 0.0}
  - {center: [6.44, 7.317], size: [0.116, 4.93], height: 0.5, yaw_deg: 0.0}
  - {center: [6.44, 11.069], size: [0.116, 0.822], height: 0.5, yaw_deg: 0.0}
  - {center: [1.987, 2.987], size: [4.054, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.27, 2.987], size: [2.936, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.266, 2.987], size: [1.428, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [1.796, 5.464], size: [3.672, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.356, 5.464], size: [3.696, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.559, 5.464], size: [0.842, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.502, 8.751], size: [1.084, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.03, 8.751], size: [2.096, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.508, 8.751], size: [3.164, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.514, 8.751], size: [0.932, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [1.605, 0.325], size: [0.722, 0.65], height: 0.61, yaw_deg: 0.0}
  - {center: [0.188, 1.334], size: [0.376, 0.874], height: 0.47, yaw_deg: 0.0}
  - {center: [4.629, 1.789], size: [0.686, 0.534], height: 0.69, yaw_deg: 162.6}
  - {center: [8.046, 0.586], size: [0.672, 1.172], height: 0.61, yaw_deg: 0.0}
  - {center: [0.493, 7.102], size: [0.986, 0.514], height: 0.55, yaw_deg: 0.0}
  - {center: [4.887, 7.4], size: [0.57, 0.816], height: 0.72, yaw_deg: 172.4}
  - {center: [8.081, 7.239], size: [1.098, 0.718], height: 0.68, yaw_deg: 74.8}
  - {center: [2.019, 10.864], size: [0.546, 1.152], height: 0.76, yaw_deg: 0.0}
  - {center: [0.379, 10.174], size: [0.758, 0.656], height: 0.79, yaw_deg: 0.0}
  - {center: [4.719, 10.947], size: [0.398, 0.986], height: 0.46, yaw_deg: 0.0}
  - {center: [8.386, 11.07], size: [0.908, 0.74], height: 0.69, yaw_deg: 0.0}
