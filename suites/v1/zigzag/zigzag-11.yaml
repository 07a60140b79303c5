# aif scene random --family zigzag --seed 11 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0228; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.147, 1.728]
object: [5.433, 5.176]
obstacles:
  - {center: [2.066, 2.57], size: [0.084, 5.22], height: 0.5, yaw_deg: 0.0}
  - {center: [3.821, 3.472], size: [0.084, 5.136], height: 0.5, yaw_deg: 0.0}
