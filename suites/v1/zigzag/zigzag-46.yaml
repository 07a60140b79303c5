# aif scene random --family zigzag --seed 46 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0344; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.218, 2.87]
object: [5.28, 1.199]
obstacles:
  - {center: [2.168, 2.579], size: [0.12, 5.238], height: 0.5, yaw_deg: 0.0}
  - {center: [4.1, 3.456], size: [0.12, 5.168], height: 0.5, yaw_deg: 0.0}
