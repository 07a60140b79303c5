# aif scene random --family zigzag --seed 15 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0284; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.385, 3.265]
object: [0.696, 2.03]
obstacles:
  - {center: [1.875, 2.541], size: [0.108, 5.162], height: 0.5, yaw_deg: 0.0}
  - {center: [4.108, 3.47], size: [0.108, 5.14], height: 0.5, yaw_deg: 0.0}
