# aif scene random --family zigzag --seed 3 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0226; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.058, 0.852]
object: [1.687, 4.712]
obstacles:
  - {center: [2.572, 1.896], size: [5.224, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.517, 4.006], size: [5.046, 0.082], height: 0.5, yaw_deg: 0.0}
