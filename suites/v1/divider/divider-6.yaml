# aif scene random --family divider --seed 6 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0565; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.155, 1.47]
object: [5.178, 4.707]
obstacles:
  - {center: [0.349, 3.514], size: [0.778, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.87, 3.514], size: [4.34, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [4.521, 1.874], size: [1.182, 0.564], height: 0.82, yaw_deg: 137.7}
  - {center: [2.803, 5.386], size: [0.484, 1.228], height: 0.62, yaw_deg: 0.0}
  - {center: [0.409, 4.713], size: [0.818, 0.468], height: 0.46, yaw_deg: 0.0}
