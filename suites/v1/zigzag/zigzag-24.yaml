# aif scene random --family zigzag --seed 24 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0285; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.512, 4.832]
object: [2.308, 0.69]
obstacles:
  - {center: [3.485, 2.053], size: [5.11, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.574, 4.193], size: [5.228, 0.088], height: 0.5, yaw_deg: 0.0}
