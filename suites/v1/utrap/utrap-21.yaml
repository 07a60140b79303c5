# aif scene random --family utrap --seed 21 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0305; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.777, 5.213]
object: [2.233, 2.551]
obstacles:
  - {center: [3.025, 3.051], size: [0.12, 2.474], height: 0.5, yaw_deg: 46.6}
  - {center: [2.727, 4.449], size: [1.622, 0.12], height: 0.5, yaw_deg: 46.6}
  - {center: [4.438, 2.832], size: [1.622, 0.12], height: 0.5, yaw_deg: 46.6}
  - {center: [5.616, 2.128], size: [0.768, 0.56], height: 0.64, yaw_deg: 0.0}
