# aif scene random --family zigzag --seed 38 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0253; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.484, 2.559]
object: [1.392, 1.361]
obstacles:
  - {center: [2.09, 2.51], size: [0.086, 5.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.827, 3.478], size: [0.086, 5.124], height: 0.5, yaw_deg: 0.0}
