# aif scene random --family house --seed 31 --min-gap 0.8 --min-separation 3
# floor covered 0.0700; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.92, height: 10.86, wall_thickness: 0.1, wall_height: 0.5}
home: [0.608, 2.181]
object: [6.754, 9.429]
obstacles:
  - {center: [3.287, 0.353], size: [0.118, 0.786], height: 0.5, yaw_deg: 0.0}
  - {center: [3.287, 3.522], size: [0.118, 3.912], height: 0.5, yaw_deg: 0.0}
  - {center: [3.287, 7.584], size: [0.118, 2.612], height: 0.5, yaw_deg: 0.0}
  - {center: [3.287, 10.377], size: [0.118, 1.046], height: 0.5, yaw_deg: 0.0}
  - {center: [7.322, 1.006], size: [0.118, 2.092], height: 0.5, yaw_deg: 0.0}
  - {center: [7.322, 3.946], size: [0.118, 2.164], height: 0.5, yaw_deg: 0.0}
  - {center: [7.322, 6.831], size: [0.118, 2.05], height: 0.5, yaw_deg: 0.0}
  - {center: [7.322, 9.835], size: [0.118, 2.13], height: 0.5, yaw_deg: 0.0}
  - {center: [0.606, 3.3], size: [1.292, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [5.0, 3.3], size: [5.872, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [9.865, 3.3], size: [2.19, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.961, 7.162], size: [2.002, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [5.464, 7.162], size: [5.448, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [10.011, 7.162], size: [1.898, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [1.469, 0.238], size: [0.772, 0.476], height: 0.76, yaw_deg: 0.0}
  - {center: [4.947, 1.631], size: [1.466, 0.57], height: 0.67, yaw_deg: 56.7}
  - {center: [9.848, 1.451], size: [0.41, 0.952], height: 0.43, yaw_deg: 3.2}
  - {center: [10.167, 4.634], size: [1.506, 0.57], height: 0.72, yaw_deg: 0.0}
  - {center: [0.638, 8.714], size: [1.276, 0.704], height: 0.84, yaw_deg: 0.0}
  - {center: [5.251, 9.328], size: [1.372, 0.564], height: 0.55, yaw_deg: 29.3}
