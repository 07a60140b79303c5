# aif scene random --family corridor --seed 27 --min-gap 0.8 --min-separation 3
# floor covered 0.0489; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.7, height: 3.282, wall_thickness: 0.1, wall_height: 0.5}
home: [0.677, 1.511]
object: [8.152, 1.533]
obstacles:
  - {center: [0.199, 0.957], size: [0.478, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.001, 0.957], size: [1.198, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.863, 0.957], size: [0.698, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [6.082, 0.957], size: [1.96, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [8.349, 0.957], size: [0.782, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.11, 2.081], size: [0.3, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [1.58, 2.081], size: [0.72, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.29, 2.081], size: [0.832, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [5.438, 2.081], size: [1.864, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [7.962, 2.081], size: [1.556, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.186, 0.481], size: [0.09, 1.042], height: 0.5, yaw_deg: 0.0}
  - {center: [3.852, 0.481], size: [0.09, 1.042], height: 0.5, yaw_deg: 0.0}
  - {center: [6.0920000000000005, 0.481], size: [0.09, 1.042], height: 0.5, yaw_deg: 0.0}
  - {center: [1.604, 2.679], size: [0.09, 1.286], height: 0.5, yaw_deg: 0.0}
  - {center: [3.292, 2.679], size: [0.09, 1.286], height: 0.5, yaw_deg: 0.0}
  - {center: [5.02, 2.679], size: [0.09, 1.286], height: 0.5, yaw_deg: 0.0}
