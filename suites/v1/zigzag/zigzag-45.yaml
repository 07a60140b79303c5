# aif scene random --family zigzag --seed 45 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0226; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.608, 3.083]
object: [5.169, 5.05]
obstacles:
  - {center: [1.976, 2.523], size: [0.088, 5.126], height: 0.5, yaw_deg: 0.0}
  - {center: [3.824, 3.47], size: [0.088, 5.14], height: 0.5, yaw_deg: 0.0}
