# aif scene random --family zigzag --seed 29 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0288; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.582, 0.914]
object: [4.783, 5.155]
obstacles:
  - {center: [3.426, 1.932], size: [5.228, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.575, 4.033], size: [5.23, 0.098], height: 0.5, yaw_deg: 0.0}
