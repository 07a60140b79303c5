# aif scene random --family utrap --seed 39 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0216; 7 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.052, 2.763]
object: [4.41, 1.637]
obstacles:
  - {center: [3.517, 2.313], size: [0.084, 1.794], height: 0.5, yaw_deg: 163.8}
  - {center: [2.622, 1.683], size: [1.368, 0.084], height: 0.5, yaw_deg: 163.8}
  - {center: [3.099, 3.325], size: [1.368, 0.084], height: 0.5, yaw_deg: 163.8}
  - {center: [4.551, 0.527], size: [0.37, 1.054], height: 0.57, yaw_deg: 0.0}
