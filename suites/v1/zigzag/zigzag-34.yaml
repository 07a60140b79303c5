# aif scene random --family zigzag --seed 34 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0509; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.39, 5.185]
object: [4.474, 0.58]
obstacles:
  - {center: [2.495, 1.473], size: [5.07, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.452, 2.9], size: [5.176, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [2.518, 4.379], size: [5.116, 0.118], height: 0.5, yaw_deg: 0.0}
