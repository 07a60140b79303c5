# aif scene random --family utrap --seed 35 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0331; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.26, 1.425]
object: [4.944, 2.63]
obstacles:
  - {center: [3.967, 2.369], size: [0.124, 2.204], height: 0.5, yaw_deg: -167.4}
  - {center: [3.375, 1.171], size: [1.678, 0.124], height: 0.5, yaw_deg: -167.4}
  - {center: [2.921, 3.201], size: [1.678, 0.124], height: 0.5, yaw_deg: -167.4}
  - {center: [0.482, 2.623], size: [0.964, 0.542], height: 0.46, yaw_deg: 0.0}
