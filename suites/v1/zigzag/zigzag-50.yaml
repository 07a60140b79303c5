# aif scene random --family zigzag --seed 50 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0224; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.576, 4.467]
object: [5.406, 1.523]
obstacles:
  - {center: [2.097, 2.524], size: [0.084, 5.128], height: 0.5, yaw_deg: 0.0}
  - {center: [4.126, 3.507], size: [0.084, 5.066], height: 0.5, yaw_deg: 0.0}
