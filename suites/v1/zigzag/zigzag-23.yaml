# aif scene random --family zigzag --seed 23 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0225; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.855, 3.747]
object: [1.128, 4.518]
obstacles:
  - {center: [1.888, 3.494], size: [0.08, 5.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.82, 2.516], size: [0.08, 5.112], height: 0.5, yaw_deg: 0.0}
