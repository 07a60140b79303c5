# aif scene random --family corridor --seed 18 --min-gap 0.8 --min-separation 3
# floor covered 0.0541; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.36, height: 3.608, wall_thickness: 0.1, wall_height: 0.5}
home: [0.524, 1.818]
object: [8.828, 1.833]
obstacles:
  - {center: [0.211, 1.152], size: [0.502, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [1.688, 1.152], size: [0.724, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [3.473, 1.152], size: [0.958, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [5.31, 1.152], size: [0.812, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [7.104, 1.152], size: [0.812, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [8.928, 1.152], size: [0.944, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [0.143, 2.496], size: [0.366, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [2.006, 2.496], size: [1.48, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [4.218, 2.496], size: [1.152, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [6.457, 2.496], size: [1.478, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [8.74, 2.496], size: [1.32, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [1.758, 0.583], size: [0.108, 1.246], height: 0.5, yaw_deg: 0.0}
  - {center: [3.49, 0.583], size: [0.108, 1.246], height: 0.5, yaw_deg: 0.0}
  - {center: [5.406000000000001, 0.583], size: [0.108, 1.246], height: 0.5, yaw_deg: 0.0}
  - {center: [7.032, 0.583], size: [0.108, 1.246], height: 0.5, yaw_deg: 0.0}
  - {center: [1.774, 3.045], size: [0.108, 1.206], height: 0.5, yaw_deg: 0.0}
  - {center: [4.096, 3.045], size: [0.108, 1.206], height: 0.5, yaw_deg: 0.0}
  - {center: [6.432, 3.045], size: [0.108, 1.206], height: 0.5, yaw_deg: 0.0}
