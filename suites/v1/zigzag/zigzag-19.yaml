# aif scene random --family zigzag --seed 19 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0310; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.735, 2.622]
object: [0.709, 2.441]
obstacles:
  - {center: [1.815, 3.485], size: [0.116, 5.11], height: 0.5, yaw_deg: 0.0}
  - {center: [4.149, 2.51], size: [0.116, 5.1], height: 0.5, yaw_deg: 0.0}
