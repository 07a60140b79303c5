# aif scene random --family zigzag --seed 31 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0485; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.711, 4.563]
object: [5.446, 4.602]
obstacles:
  - {center: [1.517, 2.574], size: [0.118, 5.228], height: 0.5, yaw_deg: 0.0}
  - {center: [2.967, 3.488], size: [0.118, 5.104], height: 0.5, yaw_deg: 0.0}
  - {center: [4.449, 2.565], size: [0.118, 5.21], height: 0.5, yaw_deg: 0.0}
